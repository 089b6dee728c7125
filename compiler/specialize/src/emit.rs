//! The two shaders of a plan as RSL text: the **precompute** shader (the original, with every slot written where
//! its value is computed — `(__cache_3 = expr)` — or just before the region it is read in, and the global slots
//! and the coordinate-system matrices (`spaces.rs`) written on entry) and the **re-render** shader (the kept code only, reading the slots). Functions are printed
//! once per call path (`name__7`), with the slots of their calls as extra formals passed down by name.

use std::fmt::Write as _;

use hir::{Body, ExprId, FunctionId, InferenceResult, StmtId, VarId, VarKind};

use crate::paths::PathId;
use crate::plan::{Plan, SlotSource};
use crate::print::{Printer, Rewrite};

#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Side {
    Precompute,
    Rerender,
}

/// Prints one side of the plan as a complete file: function clones, then the shader.
pub fn emit(body: &Body, info: &InferenceResult, plan: &Plan, side: Side, name: &str) -> String {
    let mut printer = Printer::new(body, info);
    let mut out = String::new();
    for p in 1..plan.paths.all.len() {
        let f = plan.paths.all[p].function.expect("a function path");
        if body.functions[f].nested || !included(plan, side, p) {
            continue;
        }
        out.push_str(&clone(&mut printer, plan, side, p));
        out.push('\n');
    }
    let mut rw = Emit { body, info, plan, side, path: 0 };
    let extra: Vec<String> = plan
        .slots
        .iter()
        .filter(|s| side == Side::Precompute || !matches!(s.source, SlotSource::Global(_)))
        .map(|s| slot_param(s, side))
        .collect();
    let head = printer.shader_head(name, &extra, &mut rw);
    let _ = writeln!(out, "{head}\n{{");
    if side == Side::Precompute {
        for s in &plan.slots {
            match &s.source {
                SlotSource::Global(g) => {
                    let _ = writeln!(out, "    {} = {g};", s.name());
                }
                SlotSource::Space { matrix, .. } => {
                    let _ = writeln!(out, "    {} = {matrix};", s.name());
                }
                SlotSource::Expr { .. } => {}
            }
        }
    }
    printer.block_contents(body.shader.body, 1, &mut rw, &mut out);
    let _ = writeln!(out, "}}");
    out
}

fn included(plan: &Plan, side: Side, p: PathId) -> bool {
    side == Side::Precompute || plan.plans[p].used
}

fn slot_decl(s: &crate::plan::Slot, side: Side) -> String {
    let dir = if side == Side::Precompute { "output " } else { "" };
    format!("{dir}varying {} {}", s.ty.base.name(), s.name())
}

/// A slot as a shader parameter (parameters need a default).
fn slot_param(s: &crate::plan::Slot, side: Side) -> String {
    format!("{} = 0", slot_decl(s, side))
}

/// The clone of path `p`'s function.
fn clone(printer: &mut Printer<'_>, plan: &Plan, side: Side, p: PathId) -> String {
    let f = plan.paths.all[p].function.expect("a function path");
    let body_stmt = printer.body.functions[f].body;
    let extra: Vec<String> = subtree_slots(plan, p).into_iter().map(|k| slot_decl(&plan.slots[k], side)).collect();
    let body = printer.body;
    let mut rw = Emit { body, info: printer.info, plan, side, path: p };
    let extern_ok = |v: VarId| match side {
        Side::Precompute => true,
        Side::Rerender => declared_in_rerender(body, plan, p, v),
    };
    printer.function(f, &clone_name(body, plan, p), &extra, &[], &extern_ok, body_stmt, &mut rw)
}

/// Whether the re-render keeps the declaration of outer variable `v` seen from path `p`.
fn declared_in_rerender(body: &Body, plan: &Plan, p: PathId, v: VarId) -> bool {
    if matches!(body.vars[v].kind, VarKind::ShaderParam { .. } | VarKind::Global { .. } | VarKind::Constant) {
        return true;
    }
    let mut at = plan.paths.all[p].parent;
    while let Some(q) = at {
        if plan.kept_vars.contains(&(q, v)) {
            return true;
        }
        at = plan.paths.all[q].parent;
    }
    false
}

fn clone_name(body: &Body, plan: &Plan, p: PathId) -> String {
    let f = plan.paths.all[p].function.expect("a function path");
    format!("{}__{p}", body.functions[f].name)
}

/// The expression slots of path `p` and every path it calls, in slot order.
fn subtree_slots(plan: &Plan, p: PathId) -> Vec<usize> {
    let mut inside = vec![false; plan.paths.all.len()];
    let mut stack = vec![p];
    while let Some(q) = stack.pop() {
        inside[q] = true;
        stack.extend(plan.paths.all[q].calls.values().copied());
    }
    plan.slots
        .iter()
        .filter(|s| matches!(s.source, SlotSource::Expr { path, .. } | SlotSource::Space { path, .. } if inside[path]))
        .map(|s| s.index)
        .collect()
}

struct Emit<'a> {
    body: &'a Body,
    info: &'a InferenceResult,
    plan: &'a Plan,
    side: Side,
    path: PathId,
}

impl Rewrite for Emit<'_> {
    fn expr(&mut self, p: &mut Printer<'_>, e: ExprId) -> Option<String> {
        if self.side == Side::Rerender
            && let Some((slot, space)) = self.plan.plans[self.path].spaces.get(&e)
        {
            let name = self.plan.slots[*slot].name();
            return Some(space.rerender_text(&name, |o| p.expr(o, self)));
        }
        let slot = *self.plan.plans[self.path].cache.get(&e)?;
        let name = self.plan.slots[slot].name();
        Some(match self.side {
            Side::Rerender => name,
            Side::Precompute => {
                let text = p.expr_as_written(e, self);
                format!("({name} = {text})")
            }
        })
    }

    fn keep(&mut self, s: StmtId) -> bool {
        self.side == Side::Precompute || self.plan.plans[self.path].kept.contains(&s)
    }

    fn before(&mut self, s: StmtId) -> Vec<String> {
        if self.side == Side::Rerender {
            return Vec::new();
        }
        let Some(hoisted) = self.plan.plans[self.path].hoist.get(&s) else { return Vec::new() };
        // Printed with a rewrite that writes no slots: the expression itself, as written.
        hoisted.iter().map(|&(slot, e)| format!("{} = {};", self.plan.slots[slot].name(), self.written(e))).collect()
    }

    fn call(&mut self, call: ExprId, _: FunctionId) -> (String, Vec<String>) {
        let Some(&child) = self.plan.paths.all[self.path].calls.get(&call) else { return (String::new(), Vec::new()) };
        let body = self.body;
        let args = subtree_slots(self.plan, child).into_iter().map(|k| self.plan.slots[k].name()).collect();
        (clone_name(body, self.plan, child), args)
    }

    fn nested_function(&mut self, p: &mut Printer<'_>, f: FunctionId) -> String {
        let mut out = String::new();
        for q in 1..self.plan.paths.all.len() {
            if self.plan.paths.all[q].function != Some(f) || !included(self.plan, self.side, q) {
                continue;
            }
            if lexical_owner(p.body, self.plan, q) == self.path {
                out.push_str(&clone(p, self.plan, self.side, q));
            }
        }
        out
    }
}

impl Emit<'_> {
    /// `e` as the original shader writes it (hoisted slots hold pure expressions: no user calls, no writes).
    fn written(&self, e: ExprId) -> String {
        Printer::new(self.body, self.info).expr(e, &mut crate::print::Identity)
    }
}

/// The path whose clone lexically contains the clone of path `q` (nested functions are printed inside the
/// clone of the function — or the shader body — they are defined in).
fn lexical_owner(body: &Body, plan: &Plan, q: PathId) -> PathId {
    let f = plan.paths.all[q].function.expect("a function path");
    let scope = body.functions[f].parent;
    let mut at = plan.paths.all[q].parent;
    while let Some(a) = at {
        if plan.paths.all[a].function == scope {
            return a;
        }
        at = plan.paths.all[a].parent;
    }
    0
}
