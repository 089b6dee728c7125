//! Statements. A varying `if` of the interpreter (both branches under complementary masks) is a plain `if` for
//! one point; loops are `loop { cond; if (!c) { break; } body; continuing { step } }` so that conditions with
//! effects run every iteration and `continue` reaches the step, as in the interpreter. Conditions that strings
//! decide at compile time drop the dead branch, and so do conditions on guard parameters where the dead branch
//! holds a construct the GPU cannot run (`consts.rs`). Statements after a `break`/`continue`/`return` are not
//! generated.

use hir::{ExprId, LightLoopKind, Stmt, StmtId};

use super::Emitter;
use crate::At;

impl Emitter<'_, '_> {
    pub fn stmt(&mut self, s: StmtId) {
        let typed = self.typed();
        match &typed.body.stmts[s] {
            Stmt::Missing => self.unsupported(At::Stmt(s), "this statement has an error the checker reported"),
            Stmt::Expr(e) => self.effect(*e),
            Stmt::Decl(decls) => {
                for d in decls.iter() {
                    if let Some(init) = d.init {
                        let v = self.expr(init);
                        let name = self.info().var(d.var);
                        self.line(&format!("{name} = {v};"));
                    }
                }
            }
            Stmt::Block(items) => {
                for item in items.iter() {
                    self.stmt(*item);
                    // What follows a `break`/`continue`/`return` never runs (nor is it generated).
                    if self.always_jumps(*item) {
                        break;
                    }
                }
            }
            Stmt::If { cond, then_branch, else_branch } => match self.const_cond(*cond) {
                Some(c) => {
                    self.index_checks(*cond);
                    self.taken(c, *then_branch, *else_branch);
                }
                None => match self.guard_cond(*cond) {
                    // Tried as a run-time `if` first; when a branch holds something the GPU cannot run, the
                    // guard parameters decide it instead (and the module assumes their values).
                    Some((c, used)) => {
                        let saved = self.sh.clone();
                        let before = self.sh.unsupported.len();
                        let ((), text) = self.capture(|w| w.runtime_if(*cond, *then_branch, *else_branch));
                        if self.sh.unsupported.len() == before {
                            self.buf.push_str(&text);
                        } else {
                            *self.sh = saved;
                            for u in used {
                                if !self.sh.assumed.contains(&u) {
                                    self.sh.assumed.push(u);
                                }
                            }
                            self.taken(c, *then_branch, *else_branch);
                        }
                    }
                    None => self.runtime_if(*cond, *then_branch, *else_branch),
                },
            },
            Stmt::While { cond, body } => self.looping(Some(*cond), None, *body),
            Stmt::For { init, cond, step, body } => {
                if let Some(init) = init {
                    self.effect(*init);
                }
                self.looping(*cond, *step, *body);
            }
            Stmt::Break { levels } | Stmt::Continue { levels } if *levels > 1 => self.unsupported(
                At::Stmt(s),
                format!("`break`/`continue` out of {levels} loops has no WGSL translation yet (one level only)"),
            ),
            Stmt::Break { .. } => self.line("break;"),
            Stmt::Continue { .. } => self.line("continue;"),
            Stmt::Return(value) => {
                let Some(_) = self.function else {
                    self.unsupported(At::Stmt(s), "`return` outside a function (the interpreter stops here)");
                    return;
                };
                match value {
                    Some(e) => {
                        let v = self.expr(*e);
                        self.line(&format!("return {v};"));
                    }
                    None => self.line("return;"),
                }
            }
            Stmt::LightLoop { kind: LightLoopKind::Illuminance, category, args, body } => {
                self.illuminance(s, *category, args, *body)
            }
            Stmt::LightLoop { kind, args, body, .. } => self.illuminate(s, *kind, args, *body),
            Stmt::Gather { .. } => {
                self.unsupported(At::Stmt(s), "`gather` traces rays, which a GPU re-render cannot do")
            }
            Stmt::Function(_) => {}
        }
    }

    fn runtime_if(&mut self, cond: ExprId, then_branch: StmtId, else_branch: Option<StmtId>) {
        let c = self.cond(cond);
        self.line(&format!("if ({c}) {{"));
        self.block(then_branch);
        if let Some(other) = else_branch {
            self.line("} else {");
            self.block(other);
        }
        self.line("}");
    }

    /// The branch of an `if` that a compile-time condition takes.
    fn taken(&mut self, c: bool, then_branch: StmtId, else_branch: Option<StmtId>) {
        match (c, else_branch) {
            (true, _) => self.stmt(then_branch),
            (false, Some(other)) => self.stmt(other),
            (false, None) => {}
        }
    }

    /// Whether a statement always leaves its block (`break`, `continue`, `return`, also through branches that
    /// compile-time conditions decide).
    fn always_jumps(&self, s: StmtId) -> bool {
        let typed = self.typed();
        match &typed.body.stmts[s] {
            Stmt::Break { .. } | Stmt::Continue { .. } | Stmt::Return(_) => true,
            Stmt::Block(items) => items.iter().any(|i| self.always_jumps(*i)),
            Stmt::If { cond, then_branch, else_branch } => match self.const_cond(*cond) {
                Some(true) => self.always_jumps(*then_branch),
                Some(false) => else_branch.is_some_and(|e| self.always_jumps(e)),
                None => self.always_jumps(*then_branch) && else_branch.is_some_and(|e| self.always_jumps(e)),
            },
            _ => false,
        }
    }

    /// A statement as the body of a WGSL block.
    pub fn block(&mut self, s: StmtId) {
        self.indent += 1;
        self.stmt(s);
        self.indent -= 1;
    }

    fn looping(&mut self, cond: Option<ExprId>, step: Option<ExprId>, body: StmtId) {
        self.line("loop {");
        self.indent += 1;
        if let Some(cond) = cond {
            let c = self.cond(cond);
            self.line(&format!("if (!({c})) {{"));
            self.line("    break;");
            self.line("}");
        }
        self.stmt(body);
        if let Some(step) = step {
            self.line("continuing {");
            self.indent += 1;
            self.effect(step);
            self.indent -= 1;
            self.line("}");
        }
        self.indent -= 1;
        self.line("}");
    }

    /// An expression evaluated for its effects only.
    pub fn effect(&mut self, e: ExprId) {
        let typed = self.typed();
        match &typed.body.exprs[e] {
            hir::Expr::Assign { op, target, value } => {
                self.assign(*op, *target, *value, false);
            }
            _ => {
                let _ = self.expr(e);
            }
        }
    }
}
