//! Facts the additivity proof reads off the body before it interprets a loop: what a statement may write
//! (through the functions it calls too), whether it visits the lights, and which variables an `illuminance` body
//! only accumulates into.

use std::rc::Rc;

use hir::{BinaryOp, Body, Callee, Expr, ExprId, FunctionId, Stmt, StmtId, VarId};
use rustc_hash::{FxHashMap, FxHashSet};

use crate::paths::{Part, calls_in_stmt, for_each_part};
use crate::plan::{assigned_in, is_output_arg};

/// One accumulation `acc += term` (or `acc[index] += term`, `acc++`) in an `illuminance` body.
#[derive(Debug, Clone, Copy)]
pub(super) struct Update {
    pub acc: VarId,
    /// The added expression; `None` for `++`/`--`.
    pub term: Option<ExprId>,
    pub index: Option<ExprId>,
}

/// What an `illuminance` body does to the variables around it.
pub(super) struct LightLoopScan {
    /// Variables the body writes only by accumulation (declared outside it).
    pub accumulators: Vec<VarId>,
    /// The accumulations, by their expression.
    pub updates: FxHashMap<ExprId, Update>,
    /// Every other variable the body may write, with the first expression that writes it other than by accumulation
    /// (`None`: only declared there, or written by accumulation but not an accumulator).
    pub carried: Vec<(VarId, Option<ExprId>)>,
}

/// Memoized facts about the user functions.
pub(super) struct Scan<'a> {
    body: &'a Body,
    writes: FxHashMap<FunctionId, Rc<FxHashSet<VarId>>>,
}

impl<'a> Scan<'a> {
    pub fn new(body: &'a Body) -> Scan<'a> {
        Scan { body, writes: FxHashMap::default() }
    }

    /// Every variable `s` may write: declarations, assignments, `++`, output arguments, and whatever the functions
    /// it calls write (their formals and locals included: a local declared without a value keeps the last one).
    pub fn writes(&mut self, s: StmtId) -> FxHashSet<VarId> {
        let mut out = assigned_in(self.body, s);
        let mut calls = Vec::new();
        calls_in_stmt(self.body, s, &mut calls);
        for call in calls {
            if let Expr::Call { callee: Callee::User(f), .. } = self.body.exprs[call] {
                out.extend(self.function_writes(f).iter().copied());
            }
        }
        out
    }

    fn function_writes(&mut self, f: FunctionId) -> Rc<FxHashSet<VarId>> {
        if let Some(w) = self.writes.get(&f) {
            return w.clone();
        }
        // A recursive call (which the checker rejects) sees what is known so far.
        self.writes.insert(f, Rc::default());
        let function = &self.body.functions[f];
        let mut all = self.writes(function.body);
        all.extend(function.params.iter().map(|p| p.var));
        let all = Rc::new(all);
        self.writes.insert(f, all.clone());
        all
    }

    /// The accumulators of the `illuminance` body `s` and the other variables it writes. `reset` are the variables
    /// the loop itself sets for each light (`L`, `Cl`, `Ol`).
    pub fn light_loop(&mut self, s: StmtId, reset: &[VarId]) -> LightLoopScan {
        let body = self.body;
        let mut updates = FxHashMap::default();
        let mut other: FxHashMap<VarId, ExprId> = FxHashMap::default();
        let mut declared = FxHashSet::default();
        let mut exprs = Vec::new();
        for_each_part(body, s, &mut |part| match part {
            Part::Stmt(st) => {
                if let Stmt::Decl(ds) = &body.stmts[st] {
                    declared.extend(ds.iter().map(|d| d.var));
                }
            }
            Part::Expr(e) => exprs.push(e),
        });
        while let Some(e) = exprs.pop() {
            exprs.extend(body.children(e));
            if let Some(u) = update_form(body, e) {
                updates.insert(e, u);
                continue;
            }
            match &body.exprs[e] {
                Expr::Assign { target, .. } | Expr::IncDec { expr: target, .. } => {
                    if let Some(v) = body.place_var(*target) {
                        other.entry(v).or_insert(e);
                    }
                }
                Expr::Call { callee, args } => {
                    for (i, &a) in args.iter().enumerate() {
                        if is_output_arg(body, callee, i)
                            && let Some(v) = body.place_var(a)
                        {
                            other.entry(v).or_insert(e);
                        }
                    }
                    if let Callee::User(f) = callee {
                        for &v in self.function_writes(*f).iter() {
                            other.entry(v).or_insert(e);
                        }
                    }
                }
                _ => {}
            }
        }
        let is_accumulator = |v: &VarId| !other.contains_key(v) && !declared.contains(v) && !reset.contains(v);
        let mut accumulators: Vec<VarId> = updates.values().map(|u| u.acc).filter(is_accumulator).collect();
        accumulators.sort_by_key(|v| u32::from(v.into_raw()));
        accumulators.dedup();
        updates.retain(|_, u| accumulators.contains(&u.acc));
        let mut carried: Vec<(VarId, Option<ExprId>)> = self
            .writes(s)
            .into_iter()
            .filter(|v| !accumulators.contains(v) && !reset.contains(v))
            .map(|v| (v, other.get(&v).copied()))
            .collect();
        carried.sort_by_key(|(v, _)| u32::from(v.into_raw()));
        LightLoopScan { accumulators, updates, carried }
    }
}

/// `e` without the implicit casts the checker wrapped it in.
fn peel(body: &Body, mut e: ExprId) -> ExprId {
    while let Expr::Cast { expr, implicit: true, .. } = body.exprs[e] {
        e = expr;
    }
    e
}

fn is_var(body: &Body, e: ExprId, v: VarId) -> bool {
    matches!(body.exprs[peel(body, e)], Expr::Var(x) if x == v)
}

/// `e` as an accumulation, if it has one of the forms: `acc += t`, `acc -= t`, `acc = acc + t`, `acc = t + acc`,
/// `acc = acc - t`, `acc[i] += t`, `acc[i] -= t`, `acc++`, `acc--` (and `acc[i]++`).
fn update_form(body: &Body, e: ExprId) -> Option<Update> {
    let element = |target: ExprId| match body.exprs[target] {
        Expr::Var(v) => Some((v, None)),
        Expr::Index { base, index } => match body.exprs[base] {
            Expr::Var(v) => Some((v, Some(index))),
            _ => None,
        },
        _ => None,
    };
    match body.exprs[e] {
        Expr::IncDec { expr, .. } => element(expr).map(|(acc, index)| Update { acc, term: None, index }),
        Expr::Assign { op: Some(BinaryOp::Add | BinaryOp::Sub), target, value } => {
            element(target).map(|(acc, index)| Update { acc, term: Some(value), index })
        }
        Expr::Assign { op: None, target, value } => {
            let Expr::Var(acc) = body.exprs[target] else { return None };
            let term = match body.exprs[peel(body, value)] {
                Expr::Binary { op: BinaryOp::Add, lhs, rhs } if is_var(body, lhs, acc) => rhs,
                Expr::Binary { op: BinaryOp::Add, lhs, rhs } if is_var(body, rhs, acc) => lhs,
                Expr::Binary { op: BinaryOp::Sub, lhs, rhs } if is_var(body, lhs, acc) => rhs,
                _ => return None,
            };
            Some(Update { acc, term: Some(term), index: None })
        }
        _ => None,
    }
}
