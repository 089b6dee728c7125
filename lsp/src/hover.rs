//! Hover: what the analysis knows about the expression or variable under the cursor — its type and storage class,
//! static or dynamic and why (the witness path), the cache slot and deep-framebuffer channels of a cache point, what
//! it costs, and what the shader's re-render program costs — as Markdown.
//!
//! Every answer reads salsa-cached queries (the analysis, the specialization, the profile); only the expression's
//! own cost is computed here (`cost`). Locating the expression is `locate`, slots and channels `slots` (which the
//! inlay hints share).

mod cost;
pub(crate) mod locate;
pub(crate) mod slots;

use std::fmt::Write as _;

use db::ShaderLoc;
use hir::{Detail, Expr, ExprId, ShaderKind, Type, TypedShader, VarId, VarKind};
use lsp_types::{Hover, HoverContents, MarkupContent, MarkupKind, Position};
use syntax::TextRange;

use crate::context::FileCtx;
use locate::Target;

pub fn hover(ctx: &FileCtx<'_>, position: Position) -> Option<Hover> {
    let offset = ctx.lines().offset(position);
    if let Some((range, value)) = light_loop_hover(ctx, offset) {
        return Some(markdown(ctx, range, value));
    }
    let (loc, target) = locate::target_at(ctx, offset)?;
    let value = match &target {
        Target::Expr { range, group, root, written } => expr_hover(ctx, loc, *range, group, *root, *written),
        Target::Decl { var, .. } => decl_hover(ctx, loc, *var),
    };
    Some(markdown(ctx, target.range(), value))
}

fn markdown(ctx: &FileCtx<'_>, range: TextRange, value: String) -> Hover {
    Hover {
        contents: HoverContents::Markup(MarkupContent { kind: MarkupKind::Markdown, value }),
        range: Some(ctx.lines().range(range)),
    }
}

/// The hover of a light loop's keyword (`illuminance`, `illuminate`, `solar`): a statement, not an expression, so
/// it says whether anything in the loop is recomputed per light edit, and how much of the loop is.
fn light_loop_hover(ctx: &FileCtx<'_>, offset: syntax::TextSize) -> Option<(TextRange, String)> {
    use syntax::SyntaxKind::*;
    let root = db::file_syntax(ctx.db, ctx.file).syntax();
    let token = root.token_at_offset(offset).find(|t| matches!(t.kind(), ILLUMINANCE_KW | ILLUMINATE_KW | SOLAR_KW))?;
    let stmt = token.parent().filter(|p| matches!(p.kind(), ILLUMINANCE_STMT | ILLUMINATE_STMT | SOLAR_STMT))?;
    let within = stmt.text_range();
    let file_id = *ctx.file.id(ctx.db);
    let (mut inside, mut dynamic) = (0usize, 0usize);
    for loc in ctx.seeing_files().into_iter().flat_map(|f| db::shaders(ctx.db, f).iter().copied()) {
        for e in db::annotated_exprs(ctx.db, ctx.db.analysis_request(loc, true)) {
            if e.range.file == file_id && !e.range.range.is_empty() && within.contains_range(e.range.range) {
                inside += 1;
                dynamic += usize::from(e.dynamic);
            }
        }
    }
    let keyword = token.text();
    let mut out = String::new();
    code_block(&mut out, &format!("{keyword}(…) {{ … }}"));
    let status = if dynamic > 0 {
        format!(
            "**Dynamic** light loop: its body runs once per light, and {dynamic} of its {inside} expressions depend on the lights or an editable parameter, so a light edit re-runs them."
        )
    } else {
        format!(
            "**Static** light loop: none of its {inside} expressions depends on the lights or an editable parameter."
        )
    };
    paragraph(&mut out, &status);
    Some((token.text_range(), out))
}

/// The hover of an expression: a code block with the expression and its type, then one paragraph per fact.
fn expr_hover(
    ctx: &FileCtx<'_>,
    loc: ShaderLoc<'_>,
    range: TextRange,
    group: &[ExprId],
    root: ExprId,
    written: ExprId,
) -> String {
    let typed = db::check_shader(ctx.db, loc);
    let body = &typed.body;
    let request = ctx.db.analysis_request(loc, true);
    let analysis = db::shader_analysis(ctx.db, request);
    let variable = match body.exprs[written] {
        Expr::Var(var) => Some(var),
        _ => None,
    };
    let mut out = String::new();
    let (ty, detail) = typed.inference.type_of(written);
    code_block(&mut out, &format!("{}: {}", snippet(ctx.text(), range), type_text(ty, detail)));
    if root != written {
        let (to, to_detail) = typed.inference.type_of(root);
        paragraph(&mut out, &format!("Converted to `{}` where it is used.", type_text(to, to_detail)));
    }
    if let Some(var) = variable {
        paragraph(&mut out, &format!("`{}` — {}", declaration(typed, var), variable_role(ctx, typed, var)));
    }
    paragraph(&mut out, &status_line(typed, analysis, written, root));
    if let Some(line) = cache_line(ctx, loc, typed, analysis, group) {
        paragraph(&mut out, &line);
    }
    let counts = analysis::expr_cost(typed, root);
    let cost = match counts.instructions {
        0 => "Cost: no instructions.".to_string(),
        _ => format!("Cost: {} per evaluation.", cost::describe(&counts)),
    };
    paragraph(&mut out, &cost);
    paragraph(&mut out, &shader_cost_line(ctx, loc, typed));
    out
}

/// The hover of a declared name: the declaration, what the variable is, whether it is static.
fn decl_hover(ctx: &FileCtx<'_>, loc: ShaderLoc<'_>, var: VarId) -> String {
    let typed = db::check_shader(ctx.db, loc);
    let analysis = db::shader_analysis(ctx.db, ctx.db.analysis_request(loc, true));
    let mut out = String::new();
    code_block(&mut out, &declaration(typed, var));
    paragraph(&mut out, &capitalized(&variable_role(ctx, typed, var)));
    let name = &typed.body.vars[var].name;
    let dynamic = analysis.defs.iter().any(|d| d.var == var && d.status == analysis::Status::Dynamic);
    let status = if dynamic {
        format!("**Dynamic**: a value of `{name}` depends on the lights or an editable parameter.")
    } else {
        format!("**Static**: no value of `{name}` depends on the lights or an editable parameter.")
    };
    paragraph(&mut out, &status);
    paragraph(&mut out, &shader_cost_line(ctx, loc, typed));
    out
}

/// "**Dynamic** because …" (the witness), or "**Static**: …".
fn status_line(typed: &TypedShader, analysis: &analysis::Analysis, written: ExprId, root: ExprId) -> String {
    let dynamic = analysis.is_dynamic(written) || analysis.is_dynamic(root);
    if !dynamic {
        return "**Static**: no light or editable parameter reaches it; a light edit does not recompute it."
            .to_string();
    }
    let witness = analysis.witnesses.get(written).or_else(|| analysis.witnesses.get(root));
    match witness {
        Some(witness) => {
            let why = witness.explain(&typed.body);
            let rest = why.strip_prefix("dynamic ").unwrap_or(&why);
            format!("**Dynamic** {rest}.")
        }
        None => "**Dynamic**: recomputed at every light edit (in some calling context).".to_string(),
    }
}

/// The cache slots of the group's cache points, or `None` when it holds none.
fn cache_line(
    ctx: &FileCtx<'_>,
    loc: ShaderLoc<'_>,
    typed: &TypedShader,
    analysis: &analysis::Analysis,
    group: &[ExprId],
) -> Option<String> {
    let points = group.iter().any(|e| analysis.cache_points.iter().any(|c| c.expr == *e));
    let body = &typed.body;
    match slots::cache_layout(ctx, loc) {
        Ok(layout) => {
            // Global slots count only for cache points: elsewhere a global's read is not the slot's.
            let mut found: Vec<&slots::SlotPlace> = Vec::new();
            for &e in group {
                let point = analysis.cache_points.iter().any(|c| c.expr == e);
                for slot in layout.slots_of(body, e) {
                    let by_expr = slot.global.is_none();
                    if (by_expr || point) && !found.iter().any(|s| s.index == slot.index) {
                        found.push(slot);
                    }
                }
            }
            if found.is_empty() {
                return points.then(|| {
                    "**Cache point** with no slot: a static value the dynamic code reads, which the re-render \
                     recomputes (from the shader's parameters, or where the value changes inside a loop or dynamic \
                     region) instead of reading it from the deep framebuffer."
                        .to_string()
                });
            }
            let places: Vec<String> = found.iter().map(|s| s.describe()).collect();
            Some(format!(
                "**Cache point**: the precompute pass stores it in the deep framebuffer, {}.",
                places.join("; ")
            ))
        }
        Err(reason) => points
            .then(|| format!("**Cache point** of the analysis (a static value the dynamic code reads); {reason}.")),
    }
}

/// "Re-render cost of `plastic`: 35 instructions (…) per point, of 60 in the complete shader."
fn shader_cost_line(ctx: &FileCtx<'_>, loc: ShaderLoc<'_>, typed: &TypedShader) -> String {
    let profile = db::shader_profile(ctx.db, ctx.db.profile_request(loc));
    let name = &typed.body.shader.name;
    let portion = if typed.body.shader.kind == ShaderKind::Surface { "Re-render cost" } else { "Dynamic portion" };
    format!(
        "{portion} of `{name}`: {} per point, of {} in the complete shader.",
        cost::describe(&profile.dynamic),
        plural_instructions(profile.complete.instructions)
    )
}

fn plural_instructions(n: u32) -> String {
    if n == 1 { "1 instruction".to_string() } else { format!("{n} instructions") }
}

/// What a variable is: "parameter of `plastic`, fixed (…)", "local variable", ….
fn variable_role(ctx: &FileCtx<'_>, typed: &TypedShader, var: VarId) -> String {
    let body = &typed.body;
    let v = &body.vars[var];
    let shader = &body.shader;
    match v.kind {
        VarKind::ShaderParam { output: true } => format!("output parameter of `{}`", shader.name),
        VarKind::ShaderParam { output: false } => {
            let editable = crate::code_lens::is_editable(ctx.db, ctx.file, &shader.name, shader.kind, &v.name);
            let state = if editable {
                "**editable**: a seed of the analysis, so what depends on it is recomputed when it changes"
            } else {
                "**fixed**: its value is baked into the precompute pass (the code lens makes it editable)"
            };
            format!("parameter of `{}`, {state}", shader.name)
        }
        VarKind::Formal { function, output } => {
            let what = if output { "output formal" } else { "formal" };
            format!("{what} of `{}`", body.functions[function].name)
        }
        VarKind::Local => "local variable".to_string(),
        VarKind::Global { writable, .. } => {
            format!("global variable of {} shaders{}", shader.kind.name(), if writable { "" } else { " (read-only)" })
        }
        VarKind::Constant => "constant".to_string(),
    }
}

/// `[output] uniform|varying TYPE name[N]`, with the storage class the checker inferred when none is written.
fn declaration(typed: &TypedShader, var: VarId) -> String {
    let v = &typed.body.vars[var];
    let detail = v.declared.or_else(|| typed.inference.var_details.get(var).copied()).unwrap_or_else(|| v.detail());
    let output = if v.is_output() { "output " } else { "" };
    let array = match v.ty.array {
        Some(hir::ArrayLen::Fixed(n)) => format!("[{n}]"),
        Some(hir::ArrayLen::Open) => "[]".to_string(),
        None => String::new(),
    };
    format!("{output}{} {} {}{array}", detail_text(detail), base_text(v.ty), v.name)
}

/// `varying color`, `uniform float[3]`.
fn type_text(ty: Type, detail: Detail) -> String {
    if ty.is_error() {
        return "unknown type".to_string();
    }
    format!("{} {ty}", detail_text(detail))
}

fn base_text(ty: Type) -> &'static str {
    if ty.is_error() { "unknown" } else { ty.base.name() }
}

fn detail_text(detail: Detail) -> &'static str {
    match detail {
        Detail::Uniform => "uniform",
        Detail::Varying => "varying",
    }
}

/// The user's text of `range` on one line, shortened past 60 characters.
pub(crate) fn snippet(text: &str, range: TextRange) -> String {
    let raw = text.get(usize::from(range.start())..usize::from(range.end())).unwrap_or("");
    let flat: String = raw.split_whitespace().collect::<Vec<_>>().join(" ");
    if flat.chars().count() > 60 {
        let mut short: String = flat.chars().take(59).collect();
        short.push('…');
        short
    } else {
        flat
    }
}

fn capitalized(text: &str) -> String {
    let mut chars = text.chars();
    match chars.next() {
        Some(first) => first.to_uppercase().chain(chars).collect(),
        None => String::new(),
    }
}

fn code_block(out: &mut String, text: &str) {
    // A fence longer than any run of backticks in the text.
    let fence = "`".repeat(3.max(longest_backtick_run(text) + 1));
    let _ = writeln!(out, "{fence}rsl\n{text}\n{fence}");
}

fn longest_backtick_run(text: &str) -> usize {
    text.split(|c| c != '`').map(str::len).max().unwrap_or(0)
}

fn paragraph(out: &mut String, text: &str) {
    let _ = write!(out, "\n{text}\n");
}

#[cfg(test)]
mod tests;
