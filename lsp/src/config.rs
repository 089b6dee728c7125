//! Where headers are searched and which macros are predefined, from three sources in this order: the client's
//! `initializationOptions` (`includePaths`, `defines`), the `relit` section of `workspace/configuration` (the
//! same keys), and a `relit.toml` at the workspace root (`include_paths` or `includePaths`, `defines`). Relative
//! paths are taken from the workspace root.

use std::path::PathBuf;

use serde_json::Value;

/// One source's settings.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Settings {
    pub include_paths: Vec<PathBuf>,
    pub defines: Vec<(String, Option<String>)>,
    /// How long diagnostics wait after the last change, in milliseconds.
    pub diagnostics_delay_ms: Option<u64>,
}

/// All sources, merged on demand.
#[derive(Debug, Clone, Default)]
pub struct Config {
    pub root: Option<PathBuf>,
    pub initialization: Settings,
    pub workspace: Settings,
    pub file: Settings,
    /// A problem reading `relit.toml`, reported to the user once.
    pub file_error: Option<String>,
}

/// The default wait before diagnostics after a change.
pub const DEFAULT_DIAGNOSTICS_DELAY_MS: u64 = 40;

impl Config {
    pub fn include_paths(&self) -> Vec<PathBuf> {
        let mut out: Vec<PathBuf> = Vec::new();
        for settings in [&self.initialization, &self.workspace, &self.file] {
            for path in &settings.include_paths {
                let path = match &self.root {
                    Some(root) if path.is_relative() => root.join(path),
                    _ => path.clone(),
                };
                if !out.contains(&path) {
                    out.push(path);
                }
            }
        }
        out
    }

    pub fn defines(&self) -> Vec<(String, Option<String>)> {
        let mut out: Vec<(String, Option<String>)> = Vec::new();
        for settings in [&self.initialization, &self.workspace, &self.file] {
            for define in &settings.defines {
                if !out.iter().any(|(name, _)| *name == define.0) {
                    out.push(define.clone());
                }
            }
        }
        out
    }

    pub fn diagnostics_delay_ms(&self) -> u64 {
        [&self.initialization, &self.workspace, &self.file]
            .iter()
            .find_map(|s| s.diagnostics_delay_ms)
            .unwrap_or(DEFAULT_DIAGNOSTICS_DELAY_MS)
    }

    /// Reads `relit.toml` at the root, if there is one.
    pub fn load_file(&mut self) {
        self.file = Settings::default();
        self.file_error = None;
        let Some(root) = &self.root else { return };
        let path = root.join("relit.toml");
        let Ok(text) = std::fs::read_to_string(&path) else { return };
        match text.parse::<toml::Table>() {
            Ok(table) => {
                let value = serde_json::to_value(&table).unwrap_or(Value::Null);
                self.file = settings_from_json(&value);
            }
            Err(e) => self.file_error = Some(format!("{}: {e}", path.display())),
        }
    }
}

/// Settings from a JSON object with `includePaths`/`include_paths` (strings) and `defines` (`"NAME"`,
/// `"NAME=VALUE"`, or an object of name → value).
pub fn settings_from_json(value: &Value) -> Settings {
    let mut settings = Settings::default();
    let paths = value.get("includePaths").or_else(|| value.get("include_paths"));
    if let Some(Value::Array(paths)) = paths {
        settings.include_paths = paths.iter().filter_map(Value::as_str).map(PathBuf::from).collect();
    }
    match value.get("defines") {
        Some(Value::Array(defines)) => {
            settings.defines = defines.iter().filter_map(Value::as_str).map(parse_define).collect();
        }
        Some(Value::Object(defines)) => {
            settings.defines = defines
                .iter()
                .map(|(name, v)| (name.clone(), v.as_str().map(str::to_string).or_else(|| Some(v.to_string()))))
                .collect();
        }
        _ => {}
    }
    let delay = value.get("diagnosticsDelayMs").or_else(|| value.get("diagnostics_delay_ms"));
    settings.diagnostics_delay_ms = delay.and_then(Value::as_u64);
    settings
}

fn parse_define(text: &str) -> (String, Option<String>) {
    match text.split_once('=') {
        Some((name, value)) => (name.to_string(), Some(value.to_string())),
        None => (text.to_string(), None),
    }
}

/// The workspace root from `initialize`: the first workspace folder, else `rootUri`.
pub fn root_of(params: &lsp_types::InitializeParams) -> Option<PathBuf> {
    let folder = params.workspace_folders.as_ref().and_then(|f| f.first()).map(|f| f.uri.clone());
    #[allow(deprecated)]
    let uri = folder.or_else(|| params.root_uri.clone())?;
    Some(crate::convert::path_from_uri(&uri))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sources_merge_in_order_and_relative_paths_join_the_root() {
        let mut config = Config { root: Some(PathBuf::from("/ws")), ..Config::default() };
        config.initialization = settings_from_json(&serde_json::json!({"includePaths": ["inc", "/abs"]}));
        config.workspace =
            settings_from_json(&serde_json::json!({"includePaths": ["/abs", "more"], "defines": ["A=2"]}));
        let table: toml::Table = "include_paths = [\"from_toml\"]\ndefines = { B = \"3\" }".parse().unwrap();
        config.file = settings_from_json(&serde_json::to_value(&table).unwrap());
        let expected: Vec<PathBuf> =
            ["/ws/inc", "/abs", "/ws/more", "/ws/from_toml"].iter().map(PathBuf::from).collect();
        assert_eq!(config.include_paths(), expected);
        assert_eq!(
            config.defines(),
            vec![("A".to_string(), Some("2".to_string())), ("B".to_string(), Some("3".to_string()))]
        );
    }

    #[test]
    fn a_bad_relit_toml_is_reported_not_fatal() {
        let dir = std::env::temp_dir().join(format!("relit-lsp-config-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("relit.toml"), "include_paths = [").unwrap();
        let mut config = Config { root: Some(dir.clone()), ..Config::default() };
        config.load_file();
        assert!(config.file_error.as_deref().is_some_and(|e| e.contains("relit.toml")), "{:?}", config.file_error);
        assert!(config.include_paths().is_empty());
        std::fs::remove_dir_all(&dir).ok();
    }
}
