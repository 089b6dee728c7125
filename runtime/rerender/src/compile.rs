//! Re-render programs compiled from the text the deep framebuffer carries, through the same front end as
//! `relit check` and the host renderer (the salsa database): the source is a virtual file (it exists on no disk),
//! its `#include`s are found on the include path, and it must define a surface shader of the recorded name.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use db::RootDatabase;
use interp::Program;
use syntax::Severity;

use crate::Error;

/// A database for the re-render programs of one deep framebuffer.
pub struct TextCompiler {
    db: RootDatabase,
    /// Every program compiled: its virtual path, file and index among the file's shaders (for [`locate`]).
    ///
    /// [`locate`]: TextCompiler::locate
    compiled: Vec<(PathBuf, db::SourceFile, usize)>,
}

/// A place in a shader's source, for diagnostics: the file, the 1-based line and that line's text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Place {
    pub path: String,
    pub line: usize,
    pub text: String,
}

impl std::fmt::Display for Place {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}:{}: `{}`", self.path, self.line, self.text)
    }
}

/// The place of a range of a file of `db`.
pub fn place(db: &RootDatabase, range: syntax::FileRange) -> Option<Place> {
    let file = db.file(range.file)?;
    let lines = db::line_index(db, file);
    let line = lines.line_of(range.range.start());
    let text = &file.text(db).text;
    let start = usize::from(lines.line_start(line)?);
    let end = text[start..].find(['\n', '\r']).map_or(text.len(), |k| start + k);
    let mut snippet = text[start..end].trim().to_string();
    if snippet.chars().count() > 100 {
        snippet = snippet.chars().take(97).collect::<String>() + "...";
    }
    Some(Place { path: file.path(db).display().to_string(), line: line + 1, text: snippet })
}

/// Where `at` of a shader (file and index among its shaders) is, in the user's text.
pub fn locate_in(db: &RootDatabase, file: db::SourceFile, index: usize, at: interp::ErrorAt) -> Option<Place> {
    let loc = *db::shaders(db, file).get(index)?;
    let lowered = db::lower_shader(db, loc);
    let typed = db::check_shader(db, loc);
    let range = match at {
        interp::ErrorAt::Expr(e) => lowered.source_map.expr_range(&typed.body, e),
        interp::ErrorAt::Stmt(s) => lowered.source_map.stmt_range(s),
        interp::ErrorAt::Shader => return None,
    };
    let parsed = db::shader_offsets(db, loc).to_parsed(range);
    place(db, db::preprocessed(db, file).expansion.source_map().to_file_range(parsed))
}

impl TextCompiler {
    pub fn new(include_paths: &[PathBuf]) -> TextCompiler {
        let mut db = RootDatabase::default();
        db.set_include_paths(include_paths.iter().map(|p| db::normalize(p)).collect());
        TextCompiler { db, compiled: Vec::new() }
    }

    /// Compiles `text` (named `virtual_path` in messages) and returns the shader `shader` it defines.
    pub fn compile(&mut self, virtual_path: &Path, text: &str, shader: &str) -> Result<Arc<Program>, Error> {
        let file = self.db.set_file(virtual_path, text.as_bytes());
        db::load_missing_headers(
            &mut self.db,
            &[file],
            |p: &Path| if p.is_file() { std::fs::read(p).ok() } else { None },
        );
        let lines = db::line_index(&self.db, file);
        let errors: Vec<String> = db::file_diagnostics(&self.db, file)
            .iter()
            .filter(|d| d.severity == Severity::Error)
            .map(|d| {
                let line = if self.db.file(d.range.file) == Some(file) {
                    format!("{}:{}", virtual_path.display(), lines.line_of(d.range.range.start()) + 1)
                } else {
                    match self.db.file(d.range.file) {
                        Some(f) => f.path(&self.db).display().to_string(),
                        None => virtual_path.display().to_string(),
                    }
                };
                format!("{line}: error[{}]: {}", d.code, d.message)
            })
            .collect();
        if !errors.is_empty() {
            return Err(Error::new(
                "rerender-compile",
                format!("the re-render program `{shader}` does not compile:\n  {}", errors.join("\n  ")),
            ));
        }
        let tree = db::file_item_tree(&self.db, file);
        let Some(index) = tree.shaders.iter().position(|s| s.name == shader) else {
            let defined: Vec<&str> = tree.shaders.iter().map(|s| s.name.as_str()).collect();
            return Err(Error::new(
                "rerender-compile",
                format!(
                    "the re-render source `{}` defines no shader `{shader}` (it defines: {})",
                    virtual_path.display(),
                    defined.join(", ")
                ),
            ));
        };
        let loc = db::shaders(&self.db, file)[index];
        self.compiled.push((virtual_path.to_path_buf(), file, index));
        let program = Program::new(db::check_shader(&self.db, loc).clone());
        if program.kind() != hir::ShaderKind::Surface {
            return Err(Error::new(
                "rerender-compile",
                format!(
                    "the re-render program `{shader}` is a {} shader; it must be a surface shader",
                    program.kind().name()
                ),
            ));
        }
        Ok(Arc::new(program))
    }

    /// Whether the program compiled from `virtual_path` is a proven sum of per-light terms, lit by lights that
    /// read `reads` of its parameters with `surface()`.
    pub fn additivity(&self, virtual_path: &Path, reads: &specialize::SurfaceReads) -> specialize::Additivity {
        let Some((_, file, index)) = self.compiled.iter().rev().find(|(p, _, _)| p == virtual_path) else {
            return specialize::Additivity::NotAdditive {
                reason: "the program was not compiled".to_string(),
                expr: None,
                stmt: None,
            };
        };
        let loc = db::shaders(&self.db, *file)[*index];
        specialize::light_additivity_with(db::check_shader(&self.db, loc), reads)
    }

    /// Where `at` of the program compiled from `virtual_path` is in its text.
    pub fn locate(&self, virtual_path: &Path, at: interp::ErrorAt) -> Option<Place> {
        let (_, file, index) = self.compiled.iter().rev().find(|(p, _, _)| p == virtual_path)?;
        locate_in(&self.db, *file, *index, at)
    }
}
