//! The specializer (thesis §4.3.2): from a surface shader's typed HIR and its static/dynamic analysis, the
//! **precompute** shader — the original, also writing every static value the light-dependent code reads into
//! cache slots (`output varying` parameters `__cache_N`, which the host renderer stores in the deep framebuffer)
//! — and the **re-render** shader — only the light-dependent code, reading the slots instead (`varying` input
//! parameters). Both are RSL text that our own front end reads back; slot numbering is deterministic and shared.
//!
//! How code is kept, cached or recomputed is in `plan.rs`; function clones per call path in `paths.rs`; the text
//! in `emit.rs` over the HIR printer `print.rs`.
//!
//! Invariants: no salsa, no files; a pure function of a `hir::TypedShader` and an `analysis::Analysis` (which must
//! be context-sensitive, so that every call path has exact statuses).

pub mod additive;
mod emit;
pub mod paths;
pub mod plan;
pub mod print;
mod spaces;

use hir::{Callee, Expr, ShaderKind, Stmt, TypedShader};
use smol_str::SmolStr;

pub use additive::{Additivity, SurfaceReads, light_additivity, light_additivity_with};
pub use plan::{Slot, SlotSource};

/// A specialized surface shader.
#[derive(Debug, Clone, PartialEq)]
pub struct Specialized {
    pub shader: SmolStr,
    pub precompute_name: String,
    pub rerender_name: String,
    /// RSL text of the precompute shader (the original name + `__precompute`).
    pub precompute: String,
    /// RSL text of the re-render shader (the original name + `__rerender`).
    pub rerender: String,
    pub slots: Vec<Slot>,
}

/// Specializes a surface shader; an `Err` says what the specializer does not handle (and where).
pub fn specialize(typed: &TypedShader, analysis: &analysis::Analysis) -> Result<Specialized, String> {
    let body = &typed.body;
    if body.shader.kind != ShaderKind::Surface {
        return Err(format!(
            "only surface shaders are specialized (`{}` is a {} shader: lights run whole in the re-render, other kinds \
             only in the precompute)",
            body.shader.name,
            body.shader.kind.name()
        ));
    }
    check_supported(typed)?;
    let plan = plan::plan(body, &typed.inference, analysis)?;
    let precompute_name = format!("{}__precompute", body.shader.name);
    let rerender_name = format!("{}__rerender", body.shader.name);
    let precompute = emit::emit(body, &typed.inference, &plan, emit::Side::Precompute, &precompute_name);
    let rerender = emit::emit(body, &typed.inference, &plan, emit::Side::Rerender, &rerender_name);
    Ok(Specialized {
        shader: body.shader.name.clone(),
        precompute_name,
        rerender_name,
        precompute,
        rerender,
        slots: plan.slots,
    })
}

/// The shader as RSL text, unchanged (functions printed once each): the printer's round trip.
pub fn print_shader(typed: &TypedShader) -> String {
    let body = &typed.body;
    let mut printer = print::Printer::new(body, &typed.inference);
    let mut out = String::new();
    for (f, function) in body.functions.iter() {
        if function.nested {
            continue;
        }
        let name = function.name.to_string();
        out.push_str(&printer.function(f, &name, &[], &[], &|_| true, function.body, &mut print::Identity));
        out.push('\n');
    }
    let head = printer.shader_head(&body.shader.name, &[], &mut print::Identity);
    out.push_str(&head);
    out.push_str("\n{\n");
    printer.block_contents(body.shader.body, 1, &mut print::Identity, &mut out);
    out.push_str("}\n");
    out
}

/// Constructs the specializer refuses, with the reason.
fn check_supported(typed: &TypedShader) -> Result<(), String> {
    let body = &typed.body;
    for (_, s) in body.stmts.iter() {
        if let Stmt::Gather { .. } = s {
            return Err("`gather` needs ray tracing, which relit does not do".into());
        }
    }
    for (_, e) in body.exprs.iter() {
        if let Expr::MethodCall { .. } = e {
            return Err("RSL 2.0 method calls are not supported".into());
        }
    }
    for p in &body.shader.params {
        if let Some(d) = p.default
            && calls_user(body, d)
        {
            return Err(format!(
                "the default of parameter `{}` calls a user function, which the specializer does not clone",
                body.vars[p.var].name
            ));
        }
    }
    Ok(())
}

fn calls_user(body: &hir::Body, e: hir::ExprId) -> bool {
    matches!(body.exprs[e], Expr::Call { callee: Callee::User(_), .. })
        || body.children(e).iter().any(|&c| calls_user(body, c))
}
