//! The corpus as the soundness test sees it: every shader of every corpus group, compiled through the salsa
//! database with its group's include folders (as `relit check -I …` would), and the user-written text of any
//! expression of a shader's typed HIR (for reports).

use std::path::{Path, PathBuf};
use std::sync::Arc;

use db::{RootDatabase, SourceFile};
use hir::{ExprId, ShaderKind, TypedShader};
use interp::Program;
use syntax::Severity;

/// Each corpus group (searched recursively for `.sl` files, `include` folders excepted) and its include folders,
/// as in `corpus/README.md`. The fixtures' quoted includes are relative to the including file.
pub const GROUPS: &[(&str, &[&str])] = &[
    ("corpus/shaders/standard", &["corpus/shaders/include"]),
    ("corpus/shaders/library/studio_a", &["corpus/shaders/library/studio_a/include", "corpus/shaders/include"]),
    ("corpus/shaders/library/studio_b", &["corpus/shaders/library/studio_b/include"]),
    ("corpus/shaders/library/oldschool", &["corpus/shaders/library/oldschool/include"]),
    ("corpus/shaders/library/public_style", &["corpus/shaders/library/public_style/include"]),
    ("corpus/shaders/production", &["corpus/shaders/production/include", "corpus/shaders/include"]),
    ("corpus/shaders/rsl2", &[]),
    ("corpus/shaders/fixtures", &["corpus/shaders/fixtures/include"]),
];

/// One shader of a corpus file.
pub struct Shader {
    pub name: String,
    /// The file, relative to the repository root.
    pub path: String,
    pub kind: ShaderKind,
    /// Why the shader cannot be used (compile errors, an RSL 2.0 class), if so.
    pub unusable: Option<String>,
    pub typed: Arc<TypedShader>,
    pub program: Arc<Program>,
    group: usize,
    file: SourceFile,
    index: usize,
}

/// Every corpus shader, with the databases that compiled them (for source locations).
pub struct Corpus {
    dbs: Vec<RootDatabase>,
    pub shaders: Vec<Shader>,
}

/// Parses and checks shader `name` of RSL `text` (no preprocessing: the specializer's outputs and printer round
/// trips are self-contained): the typed shader, or each syntax or type error with the text it covers.
#[allow(dead_code)] // the specialize and additivity tests use it, not the soundness test
pub fn check_text(name: &str, text: &str) -> Result<TypedShader, Vec<String>> {
    let parse = syntax::parse_file(text);
    if let Some(e) = parse.errors().first() {
        return Err(vec![format!("{name}: syntax error {e:?}")]);
    }
    let tree = parse.tree();
    let Some(index) = hir::item_tree(&tree).shaders.iter().position(|s| s.name == name) else {
        return Err(vec![format!("{name}: no such shader")]);
    };
    let typed = hir::check_shader(&hir::lower_shader(&tree, index));
    let errors: Vec<String> = typed
        .diagnostics
        .iter()
        .filter(|d| d.severity == Severity::Error)
        .map(|d| format!("{name}: {} at {:?}: `{}`", d.message, d.range, &text[d.range]))
        .collect();
    if errors.is_empty() { Ok(typed) } else { Err(errors) }
}

pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn sl_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<PathBuf> =
        std::fs::read_dir(dir).expect("corpus folder").filter_map(|e| e.ok().map(|e| e.path())).collect();
    entries.sort();
    for path in entries {
        if path.is_dir() {
            if path.file_name().is_some_and(|n| n != "include") {
                sl_files(&path, out);
            }
        } else if path.extension().is_some_and(|e| e == "sl") {
            out.push(path);
        }
    }
}

fn read(path: &Path) -> Option<Vec<u8>> {
    if path.is_file() { std::fs::read(path).ok() } else { None }
}

/// Adds one file to `db` and its shaders to `shaders`.
fn add_file(db: &mut RootDatabase, group: usize, path: &Path, bytes: &[u8], shaders: &mut Vec<Shader>) {
    let file = db.set_file(path, bytes);
    db::load_missing_headers(db, &[file], read);
    let errors: Vec<String> = db::file_diagnostics(db, file)
        .iter()
        .filter(|d| d.severity == Severity::Error)
        .map(|d| format!("{}: {}", d.code, d.message))
        .collect();
    let root = root();
    let rel = path.strip_prefix(&root).unwrap_or(path).to_string_lossy().into_owned();
    let tree = db::file_item_tree(db, file);
    for (index, sig) in tree.shaders.iter().enumerate() {
        let loc = db::shaders(db, file)[index];
        let typed = db::check_shader(db, loc).clone();
        let unusable = if sig.kind == ShaderKind::Class {
            Some("an RSL 2.0 class (out of scope)".to_string())
        } else {
            errors.first().map(|first| format!("fails to check ({} errors; first: {first})", errors.len()))
        };
        shaders.push(Shader {
            name: sig.name.to_string(),
            path: rel.clone(),
            kind: sig.kind,
            unusable,
            program: Arc::new(Program::new(typed.clone())),
            typed,
            group,
            file,
            index,
        });
    }
}

impl Corpus {
    pub fn load() -> Corpus {
        let root = root();
        let mut dbs = Vec::new();
        let mut shaders = Vec::new();
        for (group, (dir, includes)) in GROUPS.iter().enumerate() {
            let mut db = RootDatabase::default();
            db.set_include_paths(includes.iter().map(|i| db::normalize(&root.join(i))).collect());
            let mut files = Vec::new();
            sl_files(&root.join(dir), &mut files);
            for path in files {
                let path = db::normalize(&path);
                let bytes = std::fs::read(&path).expect("readable corpus file");
                add_file(&mut db, group, &path, &bytes, &mut shaders);
            }
            dbs.push(db);
        }
        Corpus { dbs, shaders }
    }

    /// A corpus of one file given as text (fixtures of the tests), with the corpus' common include folder.
    pub fn inline(name: &str, text: &str) -> Corpus {
        let mut db = RootDatabase::default();
        db.set_include_paths(vec![db::normalize(&root().join("corpus/shaders/include"))]);
        let mut shaders = Vec::new();
        add_file(&mut db, 0, &root().join(format!("tests/soundness_exec/{name}.sl")), text.as_bytes(), &mut shaders);
        Corpus { dbs: vec![db], shaders }
    }

    /// The usable shader called `name` (the first in corpus order).
    pub fn find(&self, name: &str) -> Option<&Shader> {
        self.shaders.iter().find(|s| s.name == name && s.unusable.is_none())
    }

    /// `file:line: text` of an expression of `shader`, as the user wrote it (a macro's output shows as its
    /// invocation).
    pub fn describe(&self, shader: &Shader, e: ExprId) -> String {
        let db = &self.dbs[shader.group];
        let loc = db::shaders(db, shader.file)[shader.index];
        let lowered = db::lower_shader(db, loc);
        let typed = db::check_shader(db, loc);
        let range = lowered.source_map.expr_range(&typed.body, e);
        let parsed = db::shader_offsets(db, loc).to_parsed(range);
        let at = db::preprocessed(db, shader.file).expansion.source_map().to_file_range(parsed);
        let Some(file) = db.file(at.file) else { return format!("{}: <expression {e:?}>", shader.path) };
        let text = &file.text(db).text;
        let line = db::line_index(db, file).line_col(text, at.range.start()).line + 1;
        let snippet = text.get(usize::from(at.range.start())..usize::from(at.range.end())).unwrap_or("?");
        let snippet: String = snippet.split_whitespace().collect::<Vec<_>>().join(" ");
        let shown = if snippet.chars().count() > 100 {
            format!("{}…", snippet.chars().take(100).collect::<String>())
        } else {
            snippet
        };
        let path = file.path(db);
        let path = path.strip_prefix(root()).unwrap_or(path);
        format!("{}:{line}: `{shown}`", path.display())
    }
}
