//! Statements of the additivity proof: blocks, `if` merges, jumps and the control they leave behind, `for`/`while`
//! loops (refused around light values, else interpreted to a fixed point), `illuminance` loops with their
//! accumulators, and calls of user functions (their formals, outputs and the outer variables they write).

use hir::{ExprId, FunctionId, LightLoopKind, Stmt, StmtId};

use super::machine::{LightFrame, LoopFrame, Machine, Outcome, index};
use super::value::{Broken, Value, join_envs, same_envs};

/// More rounds than any loop needs to settle (each round raises some variable's value, and values rise twice).
const MAX_ROUNDS: usize = 64;

impl Machine<'_> {
    pub fn stmt(&mut self, s: StmtId) -> Outcome<()> {
        let body = self.body;
        match &body.stmts[s] {
            Stmt::Missing | Stmt::Function(_) => {}
            Stmt::Expr(e) => {
                self.expr(*e)?;
            }
            Stmt::Decl(decls) => {
                for d in decls.iter() {
                    if let Some(init) = d.init {
                        let v = self.expr(init)?.under(&self.effective());
                        self.env[index(d.var)] = v;
                    }
                }
            }
            Stmt::Block(items) => {
                for &item in items.iter() {
                    self.stmt(item)?;
                }
            }
            &Stmt::If { cond, then_branch, else_branch } => {
                let c = self.expr(cond)?.condition(cond, "an `if`");
                let before = self.env.clone();
                self.conditionally(&c, |m| m.stmt(then_branch))?;
                let after_then = std::mem::replace(&mut self.env, before);
                if let Some(e) = else_branch {
                    self.conditionally(&c, |m| m.stmt(e))?;
                }
                join_envs(&mut self.env, &after_then);
            }
            &Stmt::While { cond, body: b } => self.plain_loop(s, Some(cond), None, b)?,
            &Stmt::For { init, cond, step, body: b } => {
                if let Some(i) = init {
                    self.expr(i)?;
                }
                self.plain_loop(s, cond, step, b)?;
            }
            &Stmt::Break { levels } => self.jump(s, levels, true)?,
            &Stmt::Continue { levels } => self.jump(s, levels, false)?,
            &Stmt::Return(value) => self.ret(s, value)?,
            &Stmt::LightLoop { kind, category, ref args, body: b } => self.light_loop(s, kind, category, args, b)?,
            Stmt::Gather { .. } => {
                return Err(Broken::at_stmt(s, "`gather` traces rays, which the proof of additivity does not cover"));
            }
        }
        Ok(())
    }

    fn jump(&mut self, s: StmtId, levels: u32, is_break: bool) -> Outcome<()> {
        let n = self.frame.loops.len();
        if levels == 0 || levels as usize > n {
            return Ok(());
        }
        let target = n - levels as usize;
        let leaves_light_loop = (target..n).any(|i| self.frame.loops[i].is_light_loop && (is_break || i > target));
        if leaves_light_loop {
            let keyword = if is_break { "break" } else { "continue" };
            return Err(Broken::at_stmt(
                s,
                format!("`{keyword}` out of an `illuminance` loop skips the lights after the one it is visiting"),
            ));
        }
        let snapshot = self.env.clone();
        let ctl = self.effective();
        let frame = &mut self.frame.loops[target];
        if is_break {
            frame.breaks.push(snapshot)
        } else {
            frame.continues.push(snapshot)
        }
        frame.raised = std::mem::take(&mut frame.raised).join(&ctl);
        Ok(())
    }

    fn ret(&mut self, s: StmtId, value: Option<ExprId>) -> Outcome<()> {
        if self.light.as_ref().is_some_and(|l| l.depth == self.active.len()) {
            return Err(Broken::at_stmt(
                s,
                "`return` inside an `illuminance` loop skips the lights after the one it is visiting",
            ));
        }
        let v = value.map(|v| self.expr(v)).transpose()?.unwrap_or(Value::Free);
        let ctl = self.effective();
        let result = std::mem::take(&mut self.frame.result);
        self.frame.result = result.join(&v.under(&ctl));
        self.frame.return_envs.push(self.env.clone());
        self.frame.returned = std::mem::take(&mut self.frame.returned).join(&ctl);
        Ok(())
    }

    /// A `for` or `while` loop: interpreted until the values at its head settle (light loops and light sums in
    /// it included; its condition must be free).
    fn plain_loop(&mut self, s: StmtId, cond: Option<ExprId>, step: Option<ExprId>, b: StmtId) -> Outcome<()> {
        let keyword = if matches!(self.body.stmts[s], Stmt::While { .. }) { "while" } else { "for" };
        self.frame.loops.push(LoopFrame::new(false));
        let saved = self.ctl.clone();
        let result = self.loop_rounds(s, keyword, cond, step, b, &saved);
        self.ctl = saved;
        self.frame.loops.pop();
        result
    }

    fn loop_rounds(
        &mut self,
        s: StmtId,
        keyword: &str,
        cond: Option<ExprId>,
        step: Option<ExprId>,
        b: StmtId,
        outer: &Value,
    ) -> Outcome<()> {
        for _ in 0..MAX_ROUNDS {
            let head = self.env.clone();
            let raised = self.frame.loops.last().map_or(Value::Free, |l| l.raised.clone());
            let c = match cond {
                Some(c) => self.expr(c)?.condition(c, &format!("a `{keyword}`")),
                None => Value::Free,
            };
            let exit = self.env.clone();
            if let Some(frame) = self.frame.loops.last_mut() {
                frame.breaks.clear();
                frame.continues.clear();
            }
            self.ctl = outer.clone().join(&c);
            self.stmt(b)?;
            let frame = self.frame.loops.last_mut();
            let (breaks, continues) =
                frame.map(|f| (std::mem::take(&mut f.breaks), std::mem::take(&mut f.continues))).unwrap_or_default();
            for env in &continues {
                join_envs(&mut self.env, env);
            }
            if let Some(st) = step {
                self.expr(st)?;
            }
            self.ctl = outer.clone();
            join_envs(&mut self.env, &head);
            let settled =
                same_envs(&self.env, &head) && self.frame.loops.last().is_none_or(|l| l.raised.same_kind(&raised));
            if settled {
                self.env = exit;
                for env in &breaks {
                    join_envs(&mut self.env, env);
                }
                return Ok(());
            }
        }
        Err(Broken::at_stmt(s, format!("the values of a `{keyword}` loop did not settle")))
    }

    /// An `illuminance` loop: its accumulators gain an affine sum; what else it writes is broken after it.
    fn light_loop(
        &mut self,
        s: StmtId,
        kind: LightLoopKind,
        category: Option<ExprId>,
        args: &[ExprId],
        b: StmtId,
    ) -> Outcome<()> {
        if kind != LightLoopKind::Illuminance {
            return Err(Broken::at_stmt(
                s,
                format!("`{}` emits light: only a surface's `illuminance` loops have per-light terms", kind.name()),
            ));
        }
        if self.light.is_some() {
            return Err(Broken::at_stmt(s, "an `illuminance` loop inside another light loop"));
        }
        let mut bounds = Vec::new();
        for &a in category.iter().chain(args) {
            bounds.push(self.expr(a)?);
        }
        let at = |reason| Broken::at_stmt(s, reason);
        for v in &bounds {
            self.check_light_free(
                "an argument of the `illuminance` loop (its category, position, axis, angle or options)",
                v,
                at,
            )?;
        }
        let position = bounds.get(usize::from(category.is_some())).cloned().unwrap_or_default();
        self.check_light_inputs("the `illuminance` loop", &position, at)?;

        let light_vars = self.light_vars.clone();
        let scan = self.scan.light_loop(b, &light_vars);
        let entry: Vec<Value> = scan.accumulators.iter().map(|&v| self.env[index(v)].clone()).collect();
        for &(v, _) in &scan.carried {
            let name = self.name(v);
            self.env[index(v)] = Value::broken_at_stmt(
                s,
                format!(
                    "`{name}` is assigned in an `illuminance` loop (not as an accumulation `{name} += …`) and read \
                     before the loop assigns it again, so it holds what a previous light left"
                ),
            );
        }
        for &v in &light_vars {
            self.env[index(v)] = Value::PerLight;
        }
        self.light = Some(LightFrame {
            stmt: s,
            broken: vec![None; scan.accumulators.len()],
            accumulators: scan.accumulators.clone(),
            updates: scan.updates,
            depth: self.active.len(),
        });
        self.frame.loops.push(LoopFrame::new(true));
        let body_ctl = self.effective().join(&Value::PerLight);
        let saved = std::mem::replace(&mut self.ctl, body_ctl);
        let run = self.stmt(b);
        self.ctl = saved;
        self.frame.loops.pop();
        let frame = self.light.take();
        run?;

        let broken = frame.map(|f| f.broken).unwrap_or_default();
        for ((&v, before), why) in scan.accumulators.iter().zip(entry).zip(broken) {
            self.env[index(v)] = match why {
                Some(b) => Value::Broken(b),
                None => before.join(&Value::Affine),
            };
        }
        for &(v, first_write) in &scan.carried {
            if matches!(self.env[index(v)], Value::Broken(_)) {
                continue;
            }
            let name = self.name(v);
            let reason = format!(
                "`{name}` is assigned in an `illuminance` loop other than by accumulation (`{name} += …`), so after \
                 the loop it holds what the last light left"
            );
            self.env[index(v)] = match first_write {
                Some(e) => Value::broken_at(e, reason),
                None => Value::broken_at_stmt(s, reason),
            };
        }
        for &v in &light_vars {
            let name = self.name(v);
            self.env[index(v)] =
                Value::broken_at_stmt(s, format!("`{name}` after an `illuminance` loop holds the last light's value"));
        }
        Ok(())
    }

    /// A call of a user function, interpreted with the values of its arguments: the formals are bound, the
    /// function's outer variables are the caller's, outputs are written back.
    pub fn call_user(&mut self, e: ExprId, f: FunctionId, args: &[ExprId]) -> Outcome<Value> {
        let body = self.body;
        let function = &body.functions[f];
        if self.active.contains(&f) {
            return Err(Broken::at_expr(e, format!("`{}` calls itself", function.name)));
        }
        let mut values = Vec::with_capacity(args.len());
        for &a in args {
            values.push(self.expr(a)?);
        }
        for (p, v) in function.params.iter().zip(values) {
            self.env[index(p.var)] = v;
        }
        let caller_ctl = self.effective();
        let saved_ctl = std::mem::replace(&mut self.ctl, caller_ctl);
        let caller = std::mem::take(&mut self.frame);
        self.active.push(f);
        let run = self.stmt(function.body);
        self.active.pop();
        let callee = std::mem::replace(&mut self.frame, caller);
        self.ctl = saved_ctl;
        run?;
        for env in &callee.return_envs {
            join_envs(&mut self.env, env);
        }
        for (p, &a) in function.params.iter().zip(args) {
            if body.vars[p.var].is_output() {
                let v = self.env[index(p.var)].clone();
                self.assign(a, v)?;
            }
        }
        Ok(callee.result)
    }
}
