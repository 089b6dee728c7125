//! The analysis half of semantic tokens: which tokens are dynamic or cached, from `db::annotated_exprs` of every
//! shader of the file (ranges already in the text the user wrote, a macro's expansion on its invocation), and what
//! the variables that expressions name are.
//!
//! The innermost expression that contains a token decides its status (an operator belongs to its binary
//! expression; a call's name to the call; a macro's name to its invocation, dynamic when any of the expansion
//! is). Expressions written once but analysed in several shaders (the file's functions) are dynamic when any
//! shader finds them so. A token inside a cache point is `cached`.

use std::cmp::Reverse;

use hir::{Expr, VarKind};
use rustc_hash::FxHashMap;
use syntax::TextRange;

use super::{CACHED, DEFAULT_LIBRARY, DYNAMIC, Highlight, Kind, READONLY};
use crate::context::FileCtx;

/// The analysed expressions of one file.
pub(super) struct Regions {
    /// Expression ranges, equal ones merged, sorted by start and then longest first (outer before inner).
    intervals: Vec<Interval>,
    /// Whether the expression of exactly this range is dynamic.
    dynamic: FxHashMap<TextRange, bool>,
    /// What a variable reference of exactly this range names.
    variables: FxHashMap<TextRange, (Kind, u32)>,
}

#[derive(Debug, Clone, Copy)]
struct Interval {
    range: TextRange,
    dynamic: bool,
    cache: bool,
}

impl Regions {
    pub(super) fn collect(ctx: &FileCtx<'_>) -> Regions {
        let db = ctx.db;
        let file_id = *ctx.file.id(db);
        let mut intervals = Vec::new();
        let mut variables = FxHashMap::default();
        // A header opened on its own is seen through the shaders that include it.
        let shaders = ctx.seeing_files().into_iter().flat_map(|f| db::shaders(db, f).iter().copied());
        for loc in shaders {
            let body = &db::check_shader(db, loc).body;
            // Where the source map puts an expression it has no range for: not an expression's text.
            let nowhere = ctx.user_range(loc, db::lower_shader(db, loc).source_map.shader);
            let exprs = db::annotated_exprs(db, db.analysis_request(loc, true));
            let written =
                |a: &&db::AnnotatedExpr| a.range.file == file_id && !a.range.range.is_empty() && a.range != nowhere;
            for annotated in exprs.iter().filter(written) {
                let range = annotated.range.range;
                intervals.push(Interval { range, dynamic: annotated.dynamic, cache: annotated.cache });
                if let Expr::Var(var) = &body.exprs[annotated.expr] {
                    variables.entry(range).or_insert_with(|| variable(body.vars[*var].kind));
                }
            }
        }
        intervals.sort_by_key(|i| (i.range.start(), Reverse(i.range.end())));
        intervals.dedup_by(|next, kept| {
            let same = next.range == kept.range;
            if same {
                kept.dynamic |= next.dynamic;
                kept.cache |= next.cache;
            }
            same
        });
        let dynamic = intervals.iter().map(|i| (i.range, i.dynamic)).collect();
        Regions { intervals, dynamic, variables }
    }

    /// Whether an expression written at exactly `range` is dynamic.
    pub(super) fn is_dynamic(&self, range: TextRange) -> bool {
        self.dynamic.get(&range).copied().unwrap_or(false)
    }

    /// Whether any dynamic expression lies inside `range` (a statement's).
    pub(super) fn any_dynamic_within(&self, range: TextRange) -> bool {
        let first = self.intervals.partition_point(|i| i.range.start() < range.start());
        self.intervals[first..]
            .iter()
            .take_while(|i| i.range.start() < range.end())
            .any(|i| i.dynamic && range.contains_range(i.range))
    }

    /// The type and modifiers of the variable an expression written at exactly `range` reads.
    pub(super) fn variable(&self, range: TextRange) -> Option<(Kind, u32)> {
        self.variables.get(&range).copied()
    }

    /// Adds `dynamic` or `cached` to the (sorted) highlights inside expressions, by one sweep over both lists.
    pub(super) fn apply(&self, highlights: &mut [Highlight]) {
        // The expressions open at the current token, outermost first, each with whether it lies in a cache point.
        let mut open: Vec<(Interval, bool)> = Vec::new();
        let mut next = 0;
        for h in highlights.iter_mut().filter(|h| h.kind != Kind::Comment) {
            let start = h.range.start();
            while let Some(&interval) = self.intervals.get(next).filter(|i| i.range.start() <= start) {
                next += 1;
                close_before(&mut open, interval.range.start());
                let outer = open.last().filter(|(o, _)| o.range.contains_range(interval.range));
                let in_cache = interval.cache || outer.is_some_and(|&(_, in_cache)| in_cache);
                open.push((interval, in_cache));
            }
            close_before(&mut open, start);
            let Some(&(innermost, in_cache)) = open.last().filter(|(o, _)| o.range.contains_range(h.range)) else {
                continue;
            };
            if innermost.dynamic {
                h.modifiers |= DYNAMIC;
            }
            if in_cache && h.modifiers & DYNAMIC == 0 {
                h.modifiers |= CACHED;
            }
        }
    }
}

/// Drops the open expressions that end at or before `offset` (no later token lies in them).
fn close_before(open: &mut Vec<(Interval, bool)>, offset: syntax::TextSize) {
    while open.last().is_some_and(|(o, _)| o.range.end() <= offset) {
        open.pop();
    }
}

fn variable(kind: VarKind) -> (Kind, u32) {
    match kind {
        VarKind::ShaderParam { .. } | VarKind::Formal { .. } => (Kind::Parameter, 0),
        VarKind::Local => (Kind::Variable, 0),
        VarKind::Global { writable, .. } => (Kind::Variable, DEFAULT_LIBRARY | if writable { 0 } else { READONLY }),
        VarKind::Constant => (Kind::Variable, DEFAULT_LIBRARY | READONLY),
    }
}
