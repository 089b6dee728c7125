//! `relit specialize FILE [--shader NAME] [--editable P]... [--fixed P]... --emit precompute|rerender|layout`:
//! the specializer's output for each surface shader of a file — the precompute shader (the original plus its
//! cache-slot writes), the re-render shader (the light-dependent code reading the slots), or the slot layout as
//! JSON, or the re-render program in WGSL (with `--light` shaders; validated by naga). Both RSL shaders are text
//! that `relit check` accepts.

use std::path::PathBuf;

use serde_json::json;

use super::load::load_one;

/// What `relit specialize` prints.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Emit {
    Precompute,
    Rerender,
    /// The WGSL re-render program (the GPU back end).
    RerenderWgsl,
    Layout,
}

pub struct SpecializeOptions {
    pub include_paths: Vec<PathBuf>,
    pub file: PathBuf,
    pub shader: Option<String>,
    pub editable: Vec<String>,
    pub fixed: Vec<String>,
    pub emit: Emit,
    pub out: Option<PathBuf>,
    /// Light shader files the WGSL re-render program is generated with (`--emit rerender-wgsl`).
    pub lights: Vec<PathBuf>,
}

pub fn run(options: SpecializeOptions) -> i32 {
    let (mut db, file) = match load_one(&options.include_paths, &options.file, true) {
        Ok(loaded) => loaded,
        Err(code) => return code,
    };
    let errors = db::file_diagnostics(&db, file).iter().filter(|d| d.severity == syntax::Severity::Error).count();
    if errors > 0 {
        eprintln!("error: {} has {errors} error(s); run `relit check` on it first", options.file.display());
        return 1;
    }
    let tree = db::file_item_tree(&db, file).clone();
    let wanted: Vec<(usize, String)> = tree
        .shaders
        .iter()
        .enumerate()
        .filter(|(_, s)| s.kind == hir::ShaderKind::Surface)
        .filter(|(_, s)| options.shader.as_deref().is_none_or(|n| n == s.name))
        .map(|(i, s)| (i, s.name.to_string()))
        .collect();
    if wanted.is_empty() {
        eprintln!(
            "error: {} defines no surface shader{}",
            options.file.display(),
            match &options.shader {
                Some(n) => format!(" named `{n}`"),
                None => String::new(),
            }
        );
        return 1;
    }
    for (_, name) in &wanted {
        for p in &options.editable {
            db.set_editable(file, name, p, true);
        }
        for p in &options.fixed {
            db.set_editable(file, name, p, false);
        }
    }
    let mut out = String::new();
    let mut code = 0;
    for (index, name) in &wanted {
        let loc = db::shaders(&db, file)[*index];
        let request = db.analysis_request(loc, true);
        let spec = match db::shader_specialization(&db, request) {
            Ok(s) => s,
            Err(e) => {
                eprintln!("error: cannot specialize `{name}`: {e}");
                code = 1;
                continue;
            }
        };
        match options.emit {
            Emit::Precompute => out.push_str(&spec.precompute),
            Emit::Rerender => out.push_str(&spec.rerender),
            Emit::RerenderWgsl => match rerender_wgsl(spec, &options) {
                Ok(text) => out.push_str(&text),
                Err(e) => {
                    eprintln!("error: the re-render program of `{name}` cannot run on a GPU:\n{e}");
                    code = 1;
                }
            },
            Emit::Layout => {
                let slots: Vec<_> = spec
                    .slots
                    .iter()
                    .map(|s| {
                        let source = match &s.source {
                            specialize::SlotSource::Global(g) => json!({"global": g.as_str()}),
                            specialize::SlotSource::Expr { .. } => json!({"expression": true}),
                            specialize::SlotSource::Space { matrix, .. } => json!({"space_matrix": matrix}),
                        };
                        json!({"slot": s.index, "name": s.name(), "type": s.ty.base.name(), "components": s.components(), "source": source})
                    })
                    .collect();
                let channels: usize = spec.slots.iter().map(|s| s.components()).sum();
                let value = json!({"shader": name, "precompute": spec.precompute_name, "rerender": spec.rerender_name, "channels": channels, "slots": slots});
                out.push_str(&value.to_string());
                out.push('\n');
            }
        }
    }
    match &options.out {
        Some(path) => {
            if let Err(e) = std::fs::write(path, &out) {
                eprintln!("error: cannot write {}: {e}", path.display());
                return 1;
            }
        }
        None => print!("{out}"),
    }
    code
}

/// The WGSL of the re-render program with the given light shaders (validated by naga), or why it cannot run on a
/// GPU (each construct with its reason).
fn rerender_wgsl(spec: &specialize::Specialized, options: &SpecializeOptions) -> Result<String, String> {
    let parse = syntax::parse_file(&spec.rerender);
    let tree = parse.tree();
    let index =
        hir::item_tree(&tree).shaders.iter().position(|s| s.name == spec.rerender_name).ok_or("no re-render shader")?;
    let surface = hir::check_shader(&hir::lower_shader(&tree, index));
    let mut lights = Vec::new();
    for path in &options.lights {
        let (db, file) =
            load_one(&options.include_paths, path, true).map_err(|_| format!("cannot read {}", path.display()))?;
        let tree = db::file_item_tree(&db, file);
        let Some(i) = tree.shaders.iter().position(|s| s.kind == hir::ShaderKind::Light) else {
            return Err(format!("{} defines no light shader", path.display()));
        };
        let loc = db::shaders(&db, file)[i];
        lights.push(db::check_shader(&db, loc).clone());
    }
    let refs: Vec<&hir::TypedShader> = lights.iter().map(|l| &**l).collect();
    match wgsl::generate(&surface, &refs, &wgsl::Options::default()) {
        Ok(module) => Ok(module.source),
        Err(problems) => {
            Err(problems.iter().map(|p| format!("  `{}`: {}", p.shader, p.reason)).collect::<Vec<_>>().join("\n"))
        }
    }
}
