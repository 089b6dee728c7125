//! Expressions of the additivity proof: operators, assignments (accumulations in `illuminance` bodies among them)
//! and built-in calls, each giving the abstract value of its result.

use hir::{BinaryOp, Callee, Expr, ExprId, UnaryOp, VarId};

use super::machine::{Machine, Outcome, global, index};
use super::value::{Broken, Value, join_envs};
use crate::plan::is_output_arg;

/// Globals a built-in reads without naming them (the interpreter's contract): `faceforward(N, I)` faces against
/// `Ng`; `texture(name)` and `bump(name, …)` read `s` and `t`.
fn implicit_globals(name: &str, overload: usize, arity: usize) -> &'static [&'static str] {
    match (name, overload) {
        ("faceforward", 0) if arity == 2 => &["Ng"],
        ("texture" | "bump", 0) => &["s", "t"],
        _ => &[],
    }
}

impl Machine<'_> {
    pub fn expr(&mut self, e: ExprId) -> Outcome<Value> {
        let body = self.body;
        Ok(match &body.exprs[e] {
            Expr::Missing | Expr::Unresolved(_) => Value::broken_at(e, "an expression with an error"),
            Expr::MethodCall { .. } => Value::broken_at(e, "an RSL 2.0 method call"),
            Expr::Literal(_) => Value::Free,
            Expr::Var(v) => self.read(e, *v)?,
            Expr::Unary { op, expr } => {
                let v = self.expr(*expr)?;
                match op {
                    UnaryOp::Neg | UnaryOp::Plus => v,
                    UnaryOp::Not => Value::nonlinear([&v], e, "`!`"),
                }
            }
            &Expr::Binary { op: op @ (BinaryOp::And | BinaryOp::Or), lhs, rhs } => {
                let a = self.expr(lhs)?;
                let c = a.clone().condition(lhs, &format!("an `{}`", op.symbol()));
                let b = self.conditionally(&c, |m| m.expr(rhs))?;
                Value::nonlinear([&a, &b], e, &format!("`{}`", op.symbol()))
            }
            &Expr::Binary { op, lhs, rhs } => {
                let a = self.expr(lhs)?;
                let b = self.expr(rhs)?;
                Value::binary(op, &a, &b, e)
            }
            &Expr::Assign { op, target, value } => self.assignment(e, op, target, value)?,
            &Expr::IncDec { expr, .. } => {
                if self.update(e).is_some() {
                    return self.accumulate(e);
                }
                let v = self.expr(expr)?;
                self.assign(expr, v.clone())?;
                v
            }
            &Expr::Ternary { cond, then_expr, else_expr } => {
                let c = self.expr(cond)?.condition(cond, "a `?:`");
                let before = self.env.clone();
                let t = self.conditionally(&c, |m| m.expr(then_expr))?;
                let after_then = std::mem::replace(&mut self.env, before);
                let f = self.conditionally(&c, |m| m.expr(else_expr))?;
                join_envs(&mut self.env, &after_then);
                c.join(&t).join(&f)
            }
            Expr::Call { callee, args } => self.call(e, callee, args)?,
            &Expr::Index { base, index: i } => {
                let b = self.expr(base)?;
                b.join(&self.expr(i)?.index(i))
            }
            &Expr::Channel { map, channel } => {
                let m = self.expr(map)?;
                m.join(&self.expr(channel)?.index(channel))
            }
            Expr::Cast { space, expr, .. } => {
                let s = space.map(|s| self.expr(s)).transpose()?.unwrap_or(Value::Free);
                s.join(&self.expr(*expr)?)
            }
            Expr::Construct { space, args, .. } => {
                let mut v = space.map(|s| self.expr(s)).transpose()?.unwrap_or(Value::Free);
                for &a in args.iter() {
                    v = v.join(&self.expr(a)?);
                }
                v
            }
            Expr::Tuple(args) | Expr::Array(args) => {
                let mut v = Value::Free;
                for &a in args.iter() {
                    v = v.join(&self.expr(a)?);
                }
                v
            }
        })
    }

    /// Runs `f` under the extra condition `c` (the control of a branch).
    pub fn conditionally<T>(&mut self, c: &Value, f: impl FnOnce(&mut Self) -> Outcome<T>) -> Outcome<T> {
        let branch = self.effective().join(c);
        let saved = std::mem::replace(&mut self.ctl, branch);
        let result = f(self);
        self.ctl = saved;
        result
    }

    fn read(&mut self, e: ExprId, v: VarId) -> Outcome<Value> {
        if self.light.as_ref().is_some_and(|l| l.accumulators.contains(&v)) {
            let name = self.name(v);
            return Err(Broken::at_expr(
                e,
                format!(
                    "the accumulator `{name}` of an `illuminance` loop is read inside the loop (only `{name} += …` may \
                     use it there)"
                ),
            ));
        }
        let value = self.env[index(v)].clone();
        if let (Value::Broken(b), Some(light)) = (&value, &self.light)
            && b.expr.is_none()
            && b.stmt == Some(light.stmt)
        {
            // What a previous light left: point at the read.
            return Ok(Value::broken_at(e, b.reason.clone()));
        }
        if !value.is_affine() {
            return Ok(value);
        }
        let name = self.name(v);
        if self.light.is_some() {
            return Ok(Value::broken_at(
                e,
                format!(
                    "the light sum `{name}` is read inside an `illuminance` loop, so each light's term would depend \
                     on the other lights"
                ),
            ));
        }
        Ok(value)
    }

    /// The accumulation `e` is, in the `illuminance` body being interpreted.
    fn update(&self, e: ExprId) -> Option<super::scan::Update> {
        self.light.as_ref().and_then(|l| l.updates.get(&e).copied())
    }

    fn assignment(&mut self, e: ExprId, op: Option<BinaryOp>, target: ExprId, value: ExprId) -> Outcome<Value> {
        if self.update(e).is_some() {
            return self.accumulate(e);
        }
        let v = match op {
            None => self.expr(value)?,
            Some(op) => {
                let old = self.expr(target)?;
                let rhs = self.expr(value)?;
                Value::binary(op, &old, &rhs, e)
            }
        };
        self.assign(target, v.clone())?;
        Ok(v)
    }

    /// An accumulation into an accumulator of the `illuminance` loop being visited: its term (and element index)
    /// must be free or per-light, under per-light control; otherwise the accumulator is broken after the loop.
    fn accumulate(&mut self, e: ExprId) -> Outcome<Value> {
        let Some(update) = self.update(e) else { return Ok(Value::Free) };
        let mut parts = Vec::new();
        if let Some(i) = update.index {
            parts.push(self.expr(i)?);
        }
        if let Some(t) = update.term {
            parts.push(self.expr(t)?);
        }
        parts.push(self.effective());
        let bad = parts.into_iter().find_map(|p| match p {
            Value::Free | Value::PerLight => None,
            Value::Broken(b) => Some(b),
            Value::Affine => Some(std::rc::Rc::new(Broken::at_expr(e, "a light sum is added for every light"))),
        });
        if let Some(light) = &mut self.light
            && let Some(b) = bad
            && let Some(k) = light.accumulators.iter().position(|&a| a == update.acc)
        {
            light.broken[k].get_or_insert(b);
        }
        Ok(Value::broken_at(e, "the value of an accumulation inside its `illuminance` loop"))
    }

    fn call(&mut self, e: ExprId, callee: &Callee, args: &[ExprId]) -> Outcome<Value> {
        match callee {
            Callee::User(f) => self.call_user(e, *f, args),
            &Callee::Builtin { name, overload } => self.call_builtin(e, name, overload, args),
            Callee::Dso(name) => {
                let mut inputs = Vec::new();
                for &a in args {
                    inputs.push(self.expr(a)?);
                }
                Ok(Value::nonlinear(&inputs, e, &format!("the shadeop `{name}`")))
            }
            Callee::Unresolved { .. } | Callee::Error(_) => {
                Ok(Value::broken_at(e, "a call the checker could not resolve"))
            }
        }
    }

    fn call_builtin(&mut self, e: ExprId, name: &'static str, overload: usize, args: &[ExprId]) -> Outcome<Value> {
        let callee = Callee::Builtin { name, overload };
        let effects = hir::builtins::lookup(name).map(|b| b.effects).unwrap_or_default();
        if effects.reads_lights {
            return self.light_sum(e, name, args);
        }
        let read_modify_write = matches!(name, "setcomp" | "setxcomp" | "setycomp" | "setzcomp");
        let outputs: Vec<usize> = (0..args.len()).filter(|&i| is_output_arg(self.body, &callee, i)).collect();
        // The component numbers of `comp(c, i)`, `comp(m, r, c)`, `setcomp(c, i, x)`, `setcomp(m, r, c, x)`.
        let is_index = |i: usize| match name {
            "comp" => i > 0,
            "setcomp" => i > 0 && i + 1 < args.len(),
            _ => false,
        };
        let mut inputs = Vec::new();
        for (i, &a) in args.iter().enumerate() {
            if read_modify_write || !outputs.contains(&i) {
                let v = self.expr(a)?;
                inputs.push(if is_index(i) { v.index(a) } else { v });
            }
        }
        for g in implicit_globals(name, overload, args.len()) {
            if let Some(v) = global(self.body, g) {
                inputs.push(self.env[index(v)].clone());
            }
        }
        let in_light_loop = self.light.is_some();
        let result = match name {
            "lightsource" if in_light_loop => Value::PerLight,
            "lightsource" => Value::broken_at(e, "`lightsource` outside an `illuminance` loop"),
            // Component access and replacement are linear (the component number must be free).
            "comp" | "xcomp" | "ycomp" | "zcomp" | "setcomp" | "setxcomp" | "setycomp" | "setzcomp" => {
                Value::join_all(&inputs)
            }
            // mix(a, b, w) = a + (b − a)·w: linear in (a, b) for a fixed w and in w for fixed ends.
            "mix" if inputs.len() == 3 => {
                let ends = inputs[0].clone().join(&inputs[1]);
                Value::bilinear(&ends, &inputs[2], e, "`mix` with a weight")
            }
            "random" if in_light_loop => Value::broken_at(
                e,
                "`random` inside an `illuminance` loop: its sequence depends on how many lights ran before",
            ),
            // The neighbours the light does not reach hold what another light (or none) left there.
            _ if in_light_loop && effects.uses_derivatives => Value::broken_at(
                e,
                format!(
                    "`{name}` inside an `illuminance` loop reads neighbouring points, which may hold another light's \
                     values"
                ),
            ),
            _ => Value::nonlinear(&inputs, e, &format!("`{name}`")),
        };
        for &i in &outputs {
            if name == "fresnel" {
                self.assign(args[i], result.clone())?;
            } else {
                self.assign_weak(args[i], result.clone())?;
            }
        }
        Ok(if read_modify_write { Value::Free } else { result })
    }

    /// `ambient()`, `diffuse()`, `specular()`, `phong()`: each a sum over the lights of its own per-light terms.
    fn light_sum(&mut self, e: ExprId, name: &str, args: &[ExprId]) -> Outcome<Value> {
        if self.light.is_some() {
            return Err(Broken::at_expr(
                e,
                format!("`{name}` inside an `illuminance` loop is itself a loop over the lights"),
            ));
        }
        let mut inputs = Vec::new();
        for &a in args {
            inputs.push(self.expr(a)?);
        }
        let position = global(self.body, "P").map_or(Value::Free, |p| self.env[index(p)].clone());
        self.check_light_inputs(&format!("`{name}`"), &position, |reason| Broken::at_expr(e, reason))?;
        if let Some(b) = inputs.iter().find(|v| matches!(v, Value::Broken(_))) {
            return Ok(b.clone());
        }
        if inputs.iter().any(|v| !v.is_free()) {
            return Ok(Value::broken_at(e, format!("`{name}` of an argument that depends on the lights")));
        }
        Ok(Value::Affine)
    }
}
