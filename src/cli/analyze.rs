//! `relit analyze`: the static/dynamic analysis of each shader in a file, printed as the source with dynamic regions
//! and cache points marked (also the snapshot format), or as JSON. `relit profile`: the thesis-style instruction
//! profile table (Complete / Varying / Dynamic) per shader, or JSON.

use std::fmt::Write as _;
use std::path::PathBuf;

use db::{AnnotatedExpr, RootDatabase};
use serde_json::json;

use super::load::load_one;

pub struct AnalyzeOptions {
    pub include_paths: Vec<PathBuf>,
    pub file: PathBuf,
    pub shader: Option<String>,
    pub editable: Vec<String>,
    pub fixed: Vec<String>,
    pub context_insensitive: bool,
    pub json: bool,
    /// After the annotated source, say why each line's outermost dynamic expression is dynamic.
    pub why: bool,
}

/// Says so when the file has errors (the analysis covers what could be checked) or defines no shader.
fn warn_about_errors(db: &RootDatabase, file: db::SourceFile) {
    let errors = db::file_diagnostics(db, file).iter().filter(|d| d.severity == syntax::Severity::Error).count();
    let path = file.path(db).display();
    if errors > 0 {
        let plural = if errors == 1 { "error" } else { "errors" };
        eprintln!(
            "warning: {path} has {errors} {plural} (see `relit check {path}`); the analysis covers what could be checked"
        );
    }
    if db::shaders(db, file).is_empty() {
        eprintln!("note: {path} defines no shader: nothing to analyse");
    }
}

/// The shaders of the file to report on: all, or the one named (an error naming the ones there otherwise).
fn selected<'db>(
    db: &'db RootDatabase,
    file: db::SourceFile,
    name: Option<&str>,
) -> Result<Vec<(db::ShaderLoc<'db>, String, &'static str)>, i32> {
    let tree = db::file_item_tree(db, file);
    let all: Vec<_> = db::shaders(db, file)
        .iter()
        .zip(&tree.shaders)
        .map(|(&loc, sig)| (loc, sig.name.to_string(), sig.kind.name()))
        .collect();
    match name {
        None => Ok(all),
        Some(name) => {
            let found: Vec<_> = all.iter().filter(|(_, n, _)| n == name).cloned().collect();
            if found.is_empty() {
                let names: Vec<_> = all.iter().map(|(_, n, _)| n.as_str()).collect();
                eprintln!(
                    "error: no shader `{name}` in {} (it defines: {})",
                    file.path(db).display(),
                    names.join(", ")
                );
                return Err(2);
            }
            Ok(found)
        }
    }
}

pub fn run_analyze(options: AnalyzeOptions) -> i32 {
    let (mut db, file) = match load_one(&options.include_paths, &options.file, true) {
        Ok(loaded) => loaded,
        Err(code) => return code,
    };
    warn_about_errors(&db, file);
    let names: Vec<String> = match selected(&db, file, options.shader.as_deref()) {
        Ok(list) => list.into_iter().map(|(_, n, _)| n).collect(),
        Err(code) => return code,
    };
    // Apply the editable/fixed changes to every selected shader (unknown names are reported, not ignored).
    for name in &names {
        let params: Vec<String> = db::file_item_tree(&db, file)
            .shaders
            .iter()
            .find(|s| s.name == *name)
            .map(|s| s.params.iter().map(|p| p.name.to_string()).collect())
            .unwrap_or_default();
        for (param, editable) in
            options.editable.iter().map(|p| (p, true)).chain(options.fixed.iter().map(|p| (p, false)))
        {
            if !params.contains(param) {
                eprintln!("error: shader `{name}` has no parameter `{param}` (its parameters: {})", params.join(", "));
                return 2;
            }
            db.set_editable(file, name, param, editable);
        }
    }
    let mut out = String::new();
    for name in &names {
        let loc = shader_by_name(&db, file, name);
        let request = db.analysis_request(loc, !options.context_insensitive);
        let analysis = db::shader_analysis(&db, request);
        let exprs = db::annotated_exprs(&db, request);
        if options.json {
            let nodes: Vec<_> = exprs
                .iter()
                .map(|e| {
                    let (line, _) = line_col(&db, e);
                    let mut node = json!({
                        "start": u32::from(e.range.range.start()), "end": u32::from(e.range.range.end()), "line": line,
                        "status": if e.dynamic { "dynamic" } else { "static" }, "cache": e.cache,
                    });
                    if e.range.file != *file.id(&db) {
                        node["file"] = json!(db.file(e.range.file).map(|f| f.path(&db).display().to_string()));
                    }
                    node
                })
                .collect();
            let line = json!({"shader": name, "nodes": nodes, "cache_points": analysis.cache_points.len()});
            let _ = writeln!(out, "{line}");
        } else {
            let variant = if options.context_insensitive { "context-insensitive" } else { "context-sensitive" };
            let _ = writeln!(
                out,
                "== {name}: {} dynamic expressions, {} cache points ({variant}; `~` dynamic, `c` cached)",
                analysis.stats.dynamic_exprs,
                analysis.cache_points.len()
            );
            out.push_str(&annotate(&db, exprs));
            if options.why {
                out.push_str(&explain(&db, loc, analysis, exprs));
            }
        }
    }
    print!("{out}");
    0
}

fn shader_by_name<'db>(db: &'db RootDatabase, file: db::SourceFile, name: &str) -> db::ShaderLoc<'db> {
    let tree = db::file_item_tree(db, file);
    let index = tree.shaders.iter().position(|s| s.name == name).unwrap_or(0);
    db::shaders(db, file)[index]
}

fn line_col(db: &RootDatabase, e: &AnnotatedExpr) -> (u32, u32) {
    let Some(file) = db.file(e.range.file) else { return (0, 0) };
    let lc = db::line_index(db, file).line_col(&file.text(db).text, e.range.range.start());
    (lc.line + 1, lc.col + 1)
}

/// The text of every file that has marks, each line followed by a marker line: `~` under dynamic expressions, `c`
/// under cache points (which sit inside the dynamic expressions that read them).
fn annotate(db: &RootDatabase, exprs: &[AnnotatedExpr]) -> String {
    let mut out = String::new();
    let mut files: Vec<syntax::FileId> = exprs.iter().filter(|e| e.dynamic || e.cache).map(|e| e.range.file).collect();
    files.dedup();
    files.sort();
    files.dedup();
    for id in files {
        let Some(file) = db.file(id) else { continue };
        let text = &file.text(db).text;
        let mut marks = vec![b' '; text.len()];
        for e in exprs.iter().filter(|e| e.range.file == id) {
            let range = usize::from(e.range.range.start())..usize::from(e.range.range.end()).min(text.len());
            let mark = if e.cache {
                b'c'
            } else if e.dynamic {
                b'~'
            } else {
                continue;
            };
            for m in &mut marks[range] {
                if *m != b'c' {
                    *m = mark;
                }
            }
        }
        let _ = writeln!(out, "-- {}", file.path(db).display());
        let index = db::line_index(db, file);
        for line in 0..index.line_count() {
            let start = usize::from(index.line_start(line).unwrap_or_default());
            let end = index.line_start(line + 1).map_or(text.len(), usize::from);
            let source = text[start..end].trim_end_matches(['\n', '\r']);
            let _ = writeln!(out, "{:4} | {source}", line + 1);
            let under: String = source
                .char_indices()
                .map(|(i, c)| match marks[start + i] {
                    b' ' if c == '\t' => '\t',
                    m => m as char,
                })
                .collect();
            if !under.trim().is_empty() {
                let _ = writeln!(out, "     | {}", under.trim_end());
            }
        }
    }
    out
}

/// For each line holding dynamic code, the witness of its widest dynamic expression.
fn explain(
    db: &RootDatabase,
    loc: db::ShaderLoc<'_>,
    analysis: &analysis::Analysis,
    exprs: &[AnnotatedExpr],
) -> String {
    let body = &db::check_shader(db, loc).body;
    let mut widest: std::collections::BTreeMap<(syntax::FileId, u32), &AnnotatedExpr> = Default::default();
    for e in exprs.iter().filter(|e| e.dynamic) {
        let (line, _) = line_col(db, e);
        let slot = widest.entry((e.range.file, line)).or_insert(e);
        if e.range.range.len() > slot.range.range.len() {
            *slot = e;
        }
    }
    let mut out = String::from("why:\n");
    for ((file, line), e) in widest {
        let Some(witness) = analysis.witnesses.get(e.expr) else { continue };
        let path = db.file(file).map(|f| f.path(db).display().to_string()).unwrap_or_default();
        let _ = writeln!(out, "  {path}:{line}: {}", witness.explain(body));
    }
    out
}

pub fn run_profile(
    include_paths: Vec<PathBuf>,
    file: PathBuf,
    shader: Option<String>,
    json: bool,
    callees: analysis::CalleeBodies,
) -> i32 {
    let (db, source) = match load_one(&include_paths, &file, true) {
        Ok(loaded) => loaded,
        Err(code) => return code,
    };
    warn_about_errors(&db, source);
    let list = match selected(&db, source, shader.as_deref()) {
        Ok(list) => list,
        Err(code) => return code,
    };
    for (loc, name, kind) in list {
        let request = db.profile_request(loc);
        let skipped;
        let profile = match callees {
            analysis::CalleeBodies::Counted => db::shader_profile(&db, request),
            analysis::CalleeBodies::Skipped => {
                let varying = db::shader_analysis(&db, *request.varying(&db));
                let lighting = db::shader_analysis(&db, *request.lighting(&db));
                skipped = analysis::profile_with(db::check_shader(&db, loc), varying, lighting, callees);
                &skipped
            }
        };
        if json {
            println!("{}", serde_json::to_string(&profile_json(&name, profile)).unwrap_or_default());
        } else {
            println!("{kind} {name}\n{}", profile.table());
        }
    }
    0
}

fn counts_json(c: &analysis::Counts) -> serde_json::Value {
    json!({
        "instructions": c.instructions, "arithmetic": c.arithmetic, "unhandled": c.unhandled, "texture": c.texture,
        "conditionals": c.conditionals, "conditionals_data_dependent": c.conditionals_data_dependent,
        "loops": c.loops, "loops_data_dependent": c.loops_data_dependent,
        "message_passing": c.message_passing, "dso": c.dso,
    })
}

fn profile_json(name: &str, p: &analysis::Profile) -> serde_json::Value {
    json!({"shader": name, "complete": counts_json(&p.complete), "varying": counts_json(&p.varying), "dynamic": counts_json(&p.dynamic)})
}
