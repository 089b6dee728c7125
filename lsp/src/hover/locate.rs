//! What the cursor is on: the shader whose analysis answers for an offset of the file, and the HIR expression or
//! variable declaration there, in user-written text (an expression from a macro expansion sits on the invocation).
//!
//! A file may define several shaders; the functions it defines belong to each shader that calls them. An offset in a
//! shader's definition is answered by that shader; one elsewhere (a function body) by the first shader, in source
//! order, whose body holds an expression or declaration there.

use db::{AnnotatedExpr, ShaderLoc};
use hir::{Expr, ExprId, VarId};
use rustc_hash::FxHashSet;
use syntax::ast::AstNode;
use syntax::{SyntaxKind, TextRange, TextSize};

use crate::context::FileCtx;

/// A shader of the file and the user-text range of its definition, when the definition is written in this file
/// (`None`: it comes from a header, or its range could not be mapped).
pub(crate) struct ShaderDef<'db> {
    pub loc: ShaderLoc<'db>,
    pub range: Option<TextRange>,
}

impl ShaderDef<'_> {
    pub fn contains(&self, range: TextRange) -> bool {
        self.range.is_some_and(|def| def.contains_range(range))
    }
}

/// The shaders of the file with their definitions' ranges, in source order (for a header opened on its own, the
/// shaders of the files that include it).
pub(crate) fn shader_defs<'db>(ctx: &FileCtx<'db>) -> Vec<ShaderDef<'db>> {
    let file_id = *ctx.file.id(ctx.db);
    ctx.seeing_files()
        .into_iter()
        .flat_map(|file| db::shaders(ctx.db, file).iter().copied())
        .map(|loc| {
            // The shader's source is a synthetic file of its definition and the file's functions.
            let source = db::shader_source(ctx.db, loc).tree();
            let def = source
                .syntax()
                .children()
                .find(|node| matches!(node.kind(), SyntaxKind::SHADER_DEF | SyntaxKind::CLASS_DEF));
            let range = def.map(|node| ctx.user_range(loc, node.text_range())).filter(|r| r.file == file_id);
            ShaderDef { loc, range: range.map(|r| r.range) }
        })
        .collect()
}

/// What a hover is about.
pub(crate) enum Target {
    /// The innermost expressions at the offset: every expression with that user range (an implicit conversion
    /// shares its operand's range, a macro's whole expansion the invocation's).
    Expr {
        range: TextRange,
        group: Vec<ExprId>,
        /// The outermost expression of the group.
        root: ExprId,
        /// The expression as written: the root with the checker's implicit conversions peeled off.
        written: ExprId,
    },
    /// The name in a variable's declaration (a parameter, formal or local).
    Decl { range: TextRange, var: VarId },
}

impl Target {
    pub fn range(&self) -> TextRange {
        match self {
            Target::Expr { range, .. } | Target::Decl { range, .. } => *range,
        }
    }
}

/// The shader that answers for `offset` and what is there.
pub(crate) fn target_at<'db>(ctx: &FileCtx<'db>, offset: TextSize) -> Option<(ShaderLoc<'db>, Target)> {
    let defs = shader_defs(ctx);
    let point = TextRange::empty(offset);
    if let Some(def) = defs.iter().find(|d| d.range.is_some_and(|r| r.contains_inclusive(offset))) {
        return target_in(ctx, def.loc, offset).map(|t| (def.loc, t));
    }
    // A function body (or text between items): the first shader that reaches code there.
    defs.iter().filter(|d| !d.contains(point)).find_map(|d| target_in(ctx, d.loc, offset).map(|t| (d.loc, t)))
}

/// What is at `offset` in shader `loc`'s body: a declared name, else the innermost expression.
fn target_in(ctx: &FileCtx<'_>, loc: ShaderLoc<'_>, offset: TextSize) -> Option<Target> {
    let file_id = *ctx.file.id(ctx.db);
    let lowered = db::lower_shader(ctx.db, loc);
    let typed = db::check_shader(ctx.db, loc);
    let known = |var: VarId| (u32::from(var.into_raw()) as usize) < typed.body.vars.len();
    let decl = lowered.source_map.vars.iter().filter(|&(var, _)| known(var)).find_map(|(var, &range)| {
        let user = ctx.user_range(loc, range);
        (user.file == file_id && !user.range.is_empty() && user.range.contains_inclusive(offset))
            .then_some(Target::Decl { range: user.range, var })
    });
    if decl.is_some() {
        return decl;
    }
    let exprs = db::annotated_exprs(ctx.db, ctx.db.analysis_request(loc, true));
    innermost(&typed.body, exprs, file_id, offset)
}

/// The innermost expressions containing `offset` (one just before it when none contains it: the cursor at the end
/// of a name).
fn innermost(body: &hir::Body, exprs: &[AnnotatedExpr], file: syntax::FileId, offset: TextSize) -> Option<Target> {
    let in_file = || exprs.iter().filter(|e| e.range.file == file && !e.range.range.is_empty());
    let smallest = |inclusive: bool| {
        in_file()
            .filter(|e| e.range.range.contains(offset) || (inclusive && e.range.range.end() == offset))
            .min_by_key(|e| e.range.range.len())
            .map(|e| e.range.range)
    };
    let range = smallest(false).or_else(|| smallest(true))?;
    let group: Vec<ExprId> = in_file().filter(|e| e.range.range == range).map(|e| e.expr).collect();
    let in_body = |e: ExprId| (u32::from(e.into_raw()) as usize) < body.exprs.len();
    let children: FxHashSet<ExprId> = group.iter().filter(|&&e| in_body(e)).flat_map(|&e| body.children(e)).collect();
    let root = group.iter().copied().find(|e| !children.contains(e)).unwrap_or(group[0]);
    let mut written = root;
    while in_body(written)
        && let Expr::Cast { expr, implicit: true, .. } = body.exprs[written]
        && group.contains(&expr)
    {
        written = expr;
    }
    Some(Target::Expr { range, group, root, written })
}
