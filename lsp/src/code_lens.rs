//! Code lenses above every shader parameter: "Make editable" on a fixed one, "Make fixed" on an editable one. The
//! lens runs `relit.toggleEditable` with `[uri, shader, parameter, editable]` (see `commands`).

use db::{RootDatabase, SourceFile};
use hir::ShaderKind;
use lsp_types::{CodeLens, Command};
use syntax::ast;

use crate::context::FileCtx;

/// The command a lens runs.
pub const TOGGLE_COMMAND: &str = "relit.toggleEditable";

/// Whether parameter `param` of shader `shader` (of `kind`) is currently a seed of its analysis: a light's
/// parameters are, unless made fixed; a surface's are not, unless made editable.
pub fn is_editable(db: &RootDatabase, file: SourceFile, shader: &str, kind: ShaderKind, param: &str) -> bool {
    let seeds = db.seeds(file, shader, false);
    let seeds = seeds.seeds(db);
    match kind {
        ShaderKind::Light => !seeds.fixed.contains(param) || seeds.editable.contains(param),
        _ => seeds.editable.contains(param),
    }
}

pub fn code_lenses(ctx: &FileCtx<'_>) -> Vec<CodeLens> {
    let tree = db::file_item_tree(ctx.db, ctx.file);
    let lines = ctx.lines();
    let mut out = Vec::new();
    let parse = db::file_syntax(ctx.db, ctx.file);
    for item in parse.tree().items() {
        let ast::Item::Shader(def) = item else { continue };
        let Some(name) = def.name().map(|n| n.text()) else { continue };
        // The item tree (of the preprocessed text) knows the shader's kind and which parameters are outputs.
        let Some(sig) = tree.shaders.iter().find(|s| s.name == name) else { continue };
        for group in def.param_list().iter().flat_map(|list| list.params()) {
            for declarator in group.declarators() {
                let Some(ident) = declarator.name().and_then(|n| n.ident()) else { continue };
                let param_name = smol_str::SmolStr::new(ident.text());
                if sig.params.iter().any(|p| p.name == param_name && p.output) {
                    continue;
                }
                let editable = is_editable(ctx.db, ctx.file, &name, sig.kind, &param_name);
                let title = if editable { "Make fixed" } else { "Make editable" };
                let arguments = vec![
                    serde_json::json!(ctx.uri.as_str()),
                    serde_json::json!(name.as_str()),
                    serde_json::json!(param_name.as_str()),
                    serde_json::json!(!editable),
                ];
                out.push(CodeLens {
                    range: lines.range(ident.text_range()),
                    command: Some(Command {
                        title: title.to_string(),
                        command: TOGGLE_COMMAND.to_string(),
                        arguments: Some(arguments),
                    }),
                    data: None,
                });
            }
        }
    }
    out
}
