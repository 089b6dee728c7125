//! `workspace/executeCommand`: `relit.toggleEditable [uri, shader, parameter, editable]` sets the shader's seeds
//! input (only that shader's analysis re-runs) and reports its new Complete/Varying/Dynamic counts, which the
//! server also sends as the `relit/profile` notification.

use db::RootDatabase;
use serde_json::{Value, json};

use crate::code_lens::TOGGLE_COMMAND;
use crate::convert::path_from_uri;

/// The custom notification carrying a shader's profile after a toggle.
pub const PROFILE_NOTIFICATION: &str = "relit/profile";

/// A parsed toggle: which shader parameter, and what it becomes.
#[derive(Debug, Clone)]
pub struct Toggle {
    pub uri: String,
    pub shader: String,
    pub parameter: String,
    pub editable: bool,
}

pub fn parse_toggle(command: &str, arguments: &[Value]) -> Result<Toggle, String> {
    if command != TOGGLE_COMMAND {
        return Err(format!("unknown command `{command}` (relit offers `{TOGGLE_COMMAND}`)"));
    }
    let text = |i: usize, what: &str| -> Result<String, String> {
        arguments.get(i).and_then(Value::as_str).map(str::to_string).ok_or_else(|| {
            format!("`{TOGGLE_COMMAND}` takes [uri, shader, parameter, editable]; argument {i} ({what}) is missing")
        })
    };
    let (uri, shader, parameter) = (text(0, "uri")?, text(1, "shader")?, text(2, "parameter")?);
    let editable = arguments.get(3).and_then(Value::as_bool).ok_or_else(|| {
        format!(
            "`{TOGGLE_COMMAND}` takes [uri, shader, parameter, editable]; argument 3 (editable) must be true or false"
        )
    })?;
    Ok(Toggle { uri, shader, parameter, editable })
}

/// Applies a toggle to the database and returns the shader's profile report.
pub fn apply_toggle(db: &mut RootDatabase, toggle: &Toggle) -> Result<Value, String> {
    let uri: lsp_types::Uri = toggle.uri.parse().map_err(|_| format!("`{}` is not a URI", toggle.uri))?;
    let path = path_from_uri(&uri);
    let file = db.file_by_path(&path).ok_or_else(|| format!("{} is not open", toggle.uri))?;
    let tree = db::file_item_tree(db, file);
    let Some(sig) = tree.shaders.iter().find(|s| s.name == toggle.shader) else {
        return Err(format!("no shader `{}` in {}", toggle.shader, toggle.uri));
    };
    if !sig.params.iter().any(|p| p.name == toggle.parameter) {
        return Err(format!("shader `{}` has no parameter `{}`", toggle.shader, toggle.parameter));
    }
    db.set_editable(file, &toggle.shader, &toggle.parameter, toggle.editable);
    let mut report = profile_report(db, file, &toggle.shader).unwrap_or_else(|| json!({}));
    report["uri"] = json!(toggle.uri);
    report["parameter"] = json!(toggle.parameter);
    report["editable"] = json!(toggle.editable);
    Ok(report)
}

/// The profile of shader `name` of `file` as JSON: `{shader, complete, varying, dynamic}`.
pub fn profile_report(db: &RootDatabase, file: db::SourceFile, name: &str) -> Option<Value> {
    let tree = db::file_item_tree(db, file);
    let index = tree.shaders.iter().position(|s| s.name == name)?;
    let loc = *db::shaders(db, file).get(index)?;
    let profile = db::shader_profile(db, db.profile_request(loc));
    Some(json!({
        "shader": name,
        "complete": counts_json(&profile.complete),
        "varying": counts_json(&profile.varying),
        "dynamic": counts_json(&profile.dynamic),
    }))
}

pub fn counts_json(c: &analysis::Counts) -> Value {
    json!({
        "instructions": c.instructions,
        "arithmetic": c.arithmetic,
        "unhandled": c.unhandled,
        "texture": c.texture,
        "conditionals": c.conditionals,
        "conditionalsDataDependent": c.conditionals_data_dependent,
        "loops": c.loops,
        "loopsDataDependent": c.loops_data_dependent,
        "messagePassing": c.message_passing,
        "dso": c.dso,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const TWO_SHADERS: &str =
        "light spot(float intensity = 1) { illuminate(point \"shader\" (0, 0, 0)) { Cl = intensity; } }
surface shell(float Kd = 1) { color base = Kd * Cs; Ci = base * diffuse(normalize(N)); }
";

    #[test]
    fn a_toggle_re_runs_that_shader_s_analysis_only_and_reports_its_profile() {
        let mut db = RootDatabase::default();
        let path = std::path::Path::new("/t/two.sl");
        let file = db.set_file(path, TWO_SHADERS.as_bytes());
        let uri = crate::convert::uri_from_path(path).as_str().to_string();
        let analyse_all = |db: &RootDatabase| {
            for &loc in db::shaders(db, file) {
                db::shader_analysis(db, db.analysis_request(loc, true));
            }
        };
        analyse_all(&db);
        let before = profile_report(&db, file, "shell").expect("a profile");
        db.start_logging();
        let toggle = parse_toggle(TOGGLE_COMMAND, &[json!(uri), json!("shell"), json!("Kd"), json!(true)]).unwrap();
        let report = apply_toggle(&mut db, &toggle).expect("the toggle applies");
        analyse_all(&db);
        let log = db.take_log();
        let analyses: Vec<&String> = log.iter().filter(|q| q.starts_with("shader_analysis(")).collect();
        // The toggled surface's two analyses (its seeds and the profile's), never the light's; no front-end query.
        assert!(!analyses.is_empty(), "{log:?}");
        let shell = db::shaders(&db, file)[1];
        let shell_request = format!("{:?}", salsa::plumbing::AsId::as_id(&db.analysis_request(shell, true)));
        assert!(analyses.iter().any(|q| q.contains(&shell_request)), "{log:?}");
        let light = db::shaders(&db, file)[0];
        let light_request = format!("{:?}", salsa::plumbing::AsId::as_id(&db.analysis_request(light, true)));
        assert!(!log.iter().any(|q| q.contains(&light_request)), "{log:?}");
        assert!(!log.iter().any(|q| q.starts_with("parsed(") || q.starts_with("check_shader(")), "{log:?}");
        // Kd is now a seed: the dynamic portion grows.
        let dynamic = |r: &Value| r["dynamic"]["instructions"].as_u64().unwrap();
        assert!(dynamic(&report) > dynamic(&before), "{before} → {report}");
        assert_eq!(report["parameter"], "Kd");
    }

    #[test]
    fn bad_arguments_say_what_the_command_takes() {
        let error = parse_toggle(TOGGLE_COMMAND, &[json!("file:///x.sl")]).unwrap_err();
        assert!(error.contains("[uri, shader, parameter, editable]"), "{error}");
        assert!(parse_toggle("other", &[]).unwrap_err().contains("unknown command"));
        let mut db = RootDatabase::default();
        db.set_file("/t/two.sl", TWO_SHADERS.as_bytes());
        let toggle =
            parse_toggle(TOGGLE_COMMAND, &[json!("file:///t/two.sl"), json!("shell"), json!("Ks"), json!(true)]);
        let error = apply_toggle(&mut db, &toggle.unwrap()).unwrap_err();
        assert!(error.contains("no parameter `Ks`"), "{error}");
    }
}
