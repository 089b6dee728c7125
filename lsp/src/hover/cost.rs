//! The instruction cost of one expression under the profiles' cost model (`analysis::profile`, the rules in
//! docs/profiles.md), and counts in words.
//!
//! The model's per-expression costs are private to `analysis`, so the expression is profiled as a shader of its
//! own: a copy of the body whose only statement evaluates it, read from the Complete column (which counts
//! everything, the bodies of the user functions it calls included, and nothing around it).

use analysis::{Analysis, Counts};
use hir::{ExprId, Stmt, TypedShader};

/// What evaluating `expr` once costs, its operands and the user functions it calls included.
pub(crate) fn expr_cost(typed: &TypedShader, expr: ExprId) -> Counts {
    if u32::from(expr.into_raw()) as usize >= typed.body.exprs.len() {
        return Counts::default();
    }
    let mut body = typed.body.clone();
    let stmt = body.stmts.alloc(Stmt::Expr(expr));
    body.shader.body = body.stmts.alloc(Stmt::Block(Box::new([stmt])));
    body.shader.params.clear();
    let alone = TypedShader { body, inference: typed.inference.clone(), diagnostics: Vec::new() };
    // The analyses only matter for the Varying and Dynamic columns, which are not read.
    let none = Analysis::default();
    analysis::profile(&alone, &none, &none).complete
}

/// "6 instructions (5 arithmetic, 1 texture lookup)"; "no instructions" when free.
pub(crate) fn describe(counts: &Counts) -> String {
    let plural = |n: u32, one: &str, many: &str| format!("{n} {}", if n == 1 { one } else { many });
    if counts.instructions == 0 {
        return "no instructions".to_string();
    }
    let mut parts = Vec::new();
    if counts.arithmetic > 0 {
        let mut part = format!("{} arithmetic", counts.arithmetic);
        if counts.unhandled > 0 {
            part.push_str(&format!(" ({} with no GPU equivalent)", counts.unhandled));
        }
        parts.push(part);
    }
    if counts.texture > 0 {
        parts.push(plural(counts.texture, "texture lookup", "texture lookups"));
    }
    if counts.conditionals > 0 {
        parts.push(plural(counts.conditionals, "conditional", "conditionals"));
    }
    if counts.loops > 0 {
        parts.push(plural(counts.loops, "loop", "loops"));
    }
    for (name, &n) in &counts.message_passing {
        parts.push(format!("{} `{name}`", plural(n, "message-passing call", "message-passing calls")));
    }
    if counts.dso > 0 {
        parts.push(plural(counts.dso, "DSO shadeop", "DSO shadeops"));
    }
    format!("{} ({})", plural(counts.instructions, "instruction", "instructions"), parts.join(", "))
}
