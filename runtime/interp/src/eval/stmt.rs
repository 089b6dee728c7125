//! Statements under a mask: blocks, declarations, varying `if`, loops until no point is left in them,
//! `break n`/`continue n`/`return` taking points out of the flow, and the light statements (in `lights.rs`).

use hir::{ExprId, Stmt, StmtId};

use super::{ErrorAt, LoopFlow, Machine, Result};
use crate::value::{Lanes, Mask, Value};

/// The most iterations one loop may run before the shader is stopped with an error (a shader that never
/// terminates must not hang the renderer).
pub(crate) const MAX_LOOP_ITERATIONS: u64 = 10_000_000;

impl Machine<'_> {
    pub(crate) fn exec(&mut self, s: StmtId, mask: &Mask) -> Result<()> {
        let mask = self.live(mask);
        if mask.none() {
            return Ok(());
        }
        match self.program.body().stmts[s].clone() {
            Stmt::Missing => Err(self.error(ErrorAt::Stmt(s), "this statement has an error the checker reported")),
            Stmt::Expr(e) => self.eval(e, &mask).map(drop),
            Stmt::Decl(declarators) => {
                for d in declarators.iter() {
                    match d.init {
                        Some(init) => {
                            let v = self.eval(init, &mask)?;
                            let slot = self
                                .vars
                                .entry(d.var)
                                .or_insert_with(|| crate::program::zero_of(self.program.body().vars[d.var].ty));
                            slot.assign(v, &mask);
                        }
                        None => {
                            if self.vars.get(d.var).is_none() {
                                self.vars.insert(d.var, crate::program::zero_of(self.program.body().vars[d.var].ty));
                            }
                        }
                    }
                }
                Ok(())
            }
            Stmt::Block(stmts) => {
                for st in stmts.iter() {
                    let live = self.live(&mask);
                    if live.none() {
                        break;
                    }
                    self.exec(*st, &live)?;
                }
                Ok(())
            }
            Stmt::If { cond, then_branch, else_branch } => {
                let c = self.condition(cond, &mask)?;
                if let Lanes::Uniform(x) = c {
                    return match (x != 0.0, else_branch) {
                        (true, _) => self.exec(then_branch, &mask),
                        (false, Some(other)) => self.exec(other, &mask),
                        (false, None) => Ok(()),
                    };
                }
                self.exec(then_branch, &mask.and_cond(&c, false))?;
                if let Some(other) = else_branch {
                    self.exec(other, &mask.and_cond(&c, true))?;
                }
                Ok(())
            }
            Stmt::While { cond, body } => self.run_loop(s, None, Some(cond), None, body, &mask),
            Stmt::For { init, cond, step, body } => self.run_loop(s, init, cond, step, body, &mask),
            Stmt::Break { levels } => self.leave_loops(s, levels, &mask, false),
            Stmt::Continue { levels } => self.leave_loops(s, levels, &mask, true),
            Stmt::Return(value) => {
                if self.active_functions.is_empty() {
                    return Err(self.error(ErrorAt::Stmt(s), "`return` outside a function"));
                }
                if let Some(e) = value {
                    let v = self.eval(e, &mask)?;
                    match &mut self.flow.ret {
                        Some(slot) => slot.assign(v, &mask),
                        slot @ None => *slot = Some(v),
                    }
                }
                for i in 0..self.n {
                    if mask.on(i) {
                        self.flow.returned[i] = true;
                        self.flow.exits[i] = true;
                    }
                }
                self.flow.any_exit = true;
                Ok(())
            }
            Stmt::LightLoop { kind, category, args, body } => self.light_loop(s, kind, category, &args, body, &mask),
            Stmt::Gather { .. } => Err(self.error(
                ErrorAt::Stmt(s),
                "`gather` needs ray tracing, which the host renderer does not do (it casts primary rays only)",
            )),
            // Nested function definitions run when called.
            Stmt::Function(_) => Ok(()),
        }
    }

    /// A condition's value (a float per point).
    pub(crate) fn condition(&mut self, cond: ExprId, mask: &Mask) -> Result<Lanes<f32>> {
        match self.eval(cond, mask)? {
            Value::Float(c) => Ok(c),
            _ => Err(self.error(ErrorAt::Expr(cond), "a condition must be a float")),
        }
    }

    fn run_loop(
        &mut self,
        s: StmtId,
        init: Option<ExprId>,
        cond: Option<ExprId>,
        step: Option<ExprId>,
        body: StmtId,
        mask: &Mask,
    ) -> Result<()> {
        if let Some(init) = init {
            self.eval(init, mask)?;
        }
        self.flow.loops.push(LoopFlow { broke: vec![false; self.n], continued: vec![false; self.n] });
        let mut live = mask.clone();
        let mut iterations = 0u64;
        let result = loop {
            if let Some(cond) = cond {
                match self.condition(cond, &live) {
                    Ok(c) => live = live.and_cond(&c, false),
                    Err(err) => break Err(err),
                }
            }
            if live.none() {
                break Ok(());
            }
            if let Err(err) = self.exec(body, &live) {
                break Err(err);
            }
            self.resume_continued();
            live = self.live(&live);
            if live.none() {
                break Ok(());
            }
            if let Some(step) = step
                && let Err(err) = self.eval(step, &live)
            {
                break Err(err);
            }
            iterations += 1;
            if iterations > MAX_LOOP_ITERATIONS {
                break Err(self.error(
                    ErrorAt::Stmt(s),
                    format!("the loop ran more than {MAX_LOOP_ITERATIONS} iterations; it probably never ends"),
                ));
            }
        };
        self.end_loop();
        result
    }

    /// Points that executed `continue` for the innermost loop run its next iteration.
    pub(crate) fn resume_continued(&mut self) {
        let Some(top) = self.flow.loops.last_mut() else { return };
        for i in 0..self.n {
            if top.continued[i] {
                top.continued[i] = false;
                self.flow.exits[i] = false;
            }
        }
        self.flow.any_exit = self.flow.exits.iter().any(|b| *b);
    }

    /// Leaves the innermost loop: the points that broke out of it run the statements after it.
    pub(crate) fn end_loop(&mut self) {
        if let Some(top) = self.flow.loops.pop() {
            for i in 0..self.n {
                if top.broke[i] {
                    self.flow.exits[i] = false;
                }
            }
            self.flow.any_exit = self.flow.exits.iter().any(|b| *b);
        }
    }

    fn leave_loops(&mut self, s: StmtId, levels: u32, mask: &Mask, continuing: bool) -> Result<()> {
        let depth = self.flow.loops.len();
        let levels = levels.max(1) as usize;
        if levels > depth {
            let what = if continuing { "continue" } else { "break" };
            return Err(self.error(ErrorAt::Stmt(s), format!("`{what} {levels}` is not inside {levels} loops")));
        }
        let target = depth - levels;
        for i in 0..self.n {
            if !mask.on(i) {
                continue;
            }
            self.flow.exits[i] = true;
            // The loops inside the target are left; the target itself is left (break) or resumed (continue).
            for inner in &mut self.flow.loops[target + 1..] {
                inner.broke[i] = false;
            }
            if continuing {
                self.flow.loops[target].continued[i] = true;
            } else {
                self.flow.loops[target].broke[i] = true;
            }
        }
        self.flow.any_exit = true;
        Ok(())
    }
}
