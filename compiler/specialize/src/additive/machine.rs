//! The state of the additivity proof's abstract interpreter: one value per variable, the control the current code
//! runs under, the loops and function being interpreted, and the `illuminance` loop being visited; with the
//! assignments that every rule shares.

use std::rc::Rc;

use hir::{Body, Expr, ExprId, FunctionId, StmtId, VarId, VarKind};
use rustc_hash::FxHashMap;
use smol_str::SmolStr;

use super::SurfaceReads;
use super::scan::{Scan, Update};
use super::value::{Broken, Value, join_envs};

/// An answer that ends the proof at once (a construct it refuses).
pub(super) type Outcome<T> = Result<T, Broken>;

pub(super) fn index(v: VarId) -> usize {
    u32::from(v.into_raw()) as usize
}

/// A loop of the function being interpreted, for `break`, `continue` and the control after them.
pub(super) struct LoopFrame {
    pub is_light_loop: bool,
    /// The join of the controls of the jumps to this loop: later code of its body runs only where none jumped.
    pub raised: Value,
    pub breaks: Vec<Vec<Value>>,
    pub continues: Vec<Vec<Value>>,
}

impl LoopFrame {
    pub fn new(is_light_loop: bool) -> LoopFrame {
        LoopFrame { is_light_loop, raised: Value::Free, breaks: Vec::new(), continues: Vec::new() }
    }
}

/// The function (or shader body) being interpreted.
#[derive(Default)]
pub(super) struct FunctionFrame {
    pub loops: Vec<LoopFrame>,
    /// The join of the controls of the `return`s so far: later code runs only where none returned.
    pub returned: Value,
    pub result: Value,
    /// The variables at each `return`.
    pub return_envs: Vec<Vec<Value>>,
}

/// The `illuminance` loop whose body is being interpreted.
pub(super) struct LightFrame {
    pub stmt: StmtId,
    pub accumulators: Vec<VarId>,
    pub updates: FxHashMap<ExprId, Update>,
    /// Per accumulator: why one of its updates does not add a per-light term.
    pub broken: Vec<Option<Rc<Broken>>>,
    /// How many calls deep the loop is (a `return` at that depth leaves it).
    pub depth: usize,
}

pub(super) struct Machine<'a> {
    pub body: &'a Body,
    pub scan: Scan<'a>,
    pub env: Vec<Value>,
    /// The join of the conditions the current code runs under (in this function and at the calls to it).
    pub ctl: Value,
    pub frame: FunctionFrame,
    pub light: Option<LightFrame>,
    /// The user functions being called, innermost last.
    pub active: Vec<FunctionId>,
    /// The parameters the lights may read with `surface()`.
    pub reads: &'a SurfaceReads,
    /// `L`, `Cl`, `Ol`: each light loop sets them for each light.
    pub light_vars: Vec<VarId>,
}

impl<'a> Machine<'a> {
    pub fn new(body: &'a Body, reads: &'a SurfaceReads) -> Machine<'a> {
        let light_vars = ["L", "Cl", "Ol"].iter().filter_map(|n| global(body, n)).collect();
        Machine {
            body,
            scan: Scan::new(body),
            env: vec![Value::Free; body.vars.len()],
            ctl: Value::Free,
            frame: FunctionFrame::default(),
            light: None,
            active: Vec::new(),
            reads,
            light_vars,
        }
    }

    /// Interprets the shader: the final values of `Ci` and `Oi`.
    pub fn outputs(mut self) -> Outcome<[(&'static str, Value); 2]> {
        let body = self.body;
        for p in &body.shader.params {
            if let Some(d) = p.default {
                let v = self.expr(d)?;
                self.env[index(p.var)] = v;
            }
        }
        self.stmt(body.shader.body)?;
        for env in std::mem::take(&mut self.frame.return_envs) {
            join_envs(&mut self.env, &env);
        }
        Ok(["Ci", "Oi"].map(|name| (name, global(body, name).map_or(Value::Free, |v| self.env[index(v)].clone()))))
    }

    pub fn name(&self, v: VarId) -> &SmolStr {
        &self.body.vars[v].name
    }

    /// The control an assignment runs under now: the enclosing conditions and every jump that may have left.
    pub fn effective(&self) -> Value {
        let ctl = self.ctl.clone().join(&self.frame.returned);
        self.frame.loops.iter().fold(ctl, |c, l| c.join(&l.raised))
    }

    /// Stores `value` into the place `target` (a variable or an array element) under the current control.
    pub fn assign(&mut self, target: ExprId, value: Value) -> Outcome<()> {
        let stored = value.under(&self.effective());
        match self.body.exprs[target] {
            Expr::Var(v) => self.env[index(v)] = stored,
            Expr::Index { index: i, .. } => {
                let at = self.expr(i)?.index(i);
                if let Some(v) = self.body.place_var(target) {
                    let old = std::mem::take(&mut self.env[index(v)]);
                    self.env[index(v)] = old.join(&stored).join(&at.under(&self.effective()));
                }
            }
            _ => {}
        }
        Ok(())
    }

    /// Stores `value` where `target` may or may not be written (a built-in's output, which a failed query leaves).
    pub fn assign_weak(&mut self, target: ExprId, value: Value) -> Outcome<()> {
        if let Some(v) = self.body.place_var(target) {
            let old = self.env[index(v)].clone();
            self.assign(target, value)?;
            let new = std::mem::take(&mut self.env[index(v)]);
            self.env[index(v)] = new.join(&old);
        }
        Ok(())
    }

    pub fn check_light_free(&self, what: &str, value: &Value, at: impl Fn(String) -> Broken) -> Outcome<()> {
        if value.is_free() {
            return Ok(());
        }
        Err(at(format!("{what} depends on the lights, so each light's result would depend on the others")))
    }

    /// The lights run for `construct` at `position`: everything they see of the surface must be free.
    pub fn check_light_inputs(&self, construct: &str, position: &Value, at: impl Fn(String) -> Broken) -> Outcome<()> {
        self.check_light_free(&format!("the point {construct} runs the lights at"), position, &at)?;
        for name in ["N", "E"] {
            if let Some(v) = global(self.body, name) {
                self.check_light_free(
                    &format!("`{name}`, which the lights of {construct} see,"),
                    &self.env[index(v)],
                    &at,
                )?;
            }
        }
        for p in self.body.shader.params.iter().filter(|p| self.reads.may_read(self.name(p.var))) {
            let what = format!(
                "the parameter `{}`, which a light of {construct} may read with `surface()`,",
                self.name(p.var)
            );
            self.check_light_free(&what, &self.env[index(p.var)], &at)?;
        }
        Ok(())
    }
}

/// The shader kind's global variable `name`, if the body has it.
pub(super) fn global(body: &Body, name: &str) -> Option<VarId> {
    body.vars.iter().find(|(_, v)| v.name == name && matches!(v.kind, VarKind::Global { .. })).map(|(id, _)| id)
}
