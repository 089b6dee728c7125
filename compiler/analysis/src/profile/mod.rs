//! Instruction profiles (thesis §6.2.1): what the Complete shader, its Varying portion (dynamic under the naive
//! "every parameter and varying global" seeds) and its Dynamic portion (dynamic under the lighting seeds) compute,
//! counted statically by kind of instruction.
//!
//! The walk visits every statement once per column, and a user function's body once per call (the thesis costs
//! calls separately at each call site), reading the callee's statuses from `Analysis::call_contexts` of that call.
//! A loop's body is counted once. The counting rules, with the cost of every built-in, are in `docs/profiles.md`.

mod costs;
mod varying;

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::rc::Rc;

use hir::{BaseType, BinaryOp, Body, Callee, Expr, ExprId, FunctionId, InferenceResult, Stmt, StmtId, UnaryOp};
use la_arena::ArenaMap;
use smol_str::SmolStr;

use crate::{Analysis, Status};
use costs::Cost;
use varying::{VaryingCache, VaryingVars, is_varying};

/// The instruction counts of one portion of a shader. `instructions` is the sum of `arithmetic`, `texture`,
/// `conditionals`, `loops`, every message-passing call and `dso`, as in the thesis' tables; `unhandled` is a subset
/// of `arithmetic`, the `_data_dependent` counts subsets of theirs.
#[derive(Debug, Clone, Default, PartialEq, Eq, Hash)]
pub struct Counts {
    pub instructions: u32,
    pub arithmetic: u32,
    pub unhandled: u32,
    pub texture: u32,
    pub conditionals: u32,
    pub conditionals_data_dependent: u32,
    pub loops: u32,
    pub loops_data_dependent: u32,
    /// Message-passing calls by the function's name (`lightsource`, `surface`, `displacement`, `attribute`, …).
    pub message_passing: BTreeMap<String, u32>,
    pub dso: u32,
}

impl Counts {
    /// Every message-passing call, of any kind.
    pub fn message_passing_total(&self) -> u32 {
        self.message_passing.values().sum()
    }

    fn finish(&mut self) {
        self.instructions =
            self.arithmetic + self.texture + self.conditionals + self.loops + self.message_passing_total() + self.dso;
    }
}

/// The three profiles of one shader.
#[derive(Debug, Clone, Default, PartialEq, Eq, Hash)]
pub struct Profile {
    pub shader: SmolStr,
    /// Everything the shader computes.
    pub complete: Counts,
    /// What is dynamic under the varying seeds (every parameter and varying global).
    pub varying: Counts,
    /// What is dynamic under the lighting seeds: the re-render program.
    pub dynamic: Counts,
}

/// How the Varying and Dynamic columns count the bodies of user functions (Complete always counts them).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum CalleeBodies {
    /// At every call, with that call's statuses: what the re-render program runs.
    #[default]
    Counted,
    /// Not at all (the call sites' arguments still count): the reading under which the thesis' uberlight and
    /// cloud tables come out (docs/profiles.md).
    Skipped,
}

/// Profiles `shader`: `varying` is its analysis with `SeedSet::varying()`, `dynamic` the one with the lighting
/// seeds. The Complete column counts everything.
pub fn profile(shader: &hir::TypedShader, varying: &Analysis, dynamic: &Analysis) -> Profile {
    profile_with(shader, varying, dynamic, CalleeBodies::Counted)
}

/// [`profile`] with the Varying and Dynamic columns counting callee bodies as `callees` says.
pub fn profile_with(
    shader: &hir::TypedShader,
    varying: &Analysis,
    dynamic: &Analysis,
    callees: CalleeBodies,
) -> Profile {
    let mut cache = VaryingCache::default();
    let mut column = |analysis: Option<&Analysis>| {
        let mut walker = Walker {
            body: &shader.body,
            info: &shader.inference,
            analysis,
            cache: &mut cache,
            counts: Counts::default(),
            touched: false,
            calls: Vec::new(),
            callees,
        };
        walker.shader();
        let mut counts = walker.counts;
        counts.finish();
        counts
    };
    let complete = column(None);
    let varying = column(Some(varying));
    let dynamic = column(Some(dynamic));
    Profile { shader: shader.body.shader.name.clone(), complete, varying, dynamic }
}

/// What evaluating `expr` once costs in the Complete column's model: its operands and the bodies of the user
/// functions it calls included (the editor's hover shows it beside the shader's profile).
pub fn expr_cost(shader: &hir::TypedShader, expr: ExprId) -> Counts {
    if u32::from(expr.into_raw()) as usize >= shader.body.exprs.len() {
        return Counts::default();
    }
    let mut cache = VaryingCache::default();
    let mut walker = Walker {
        body: &shader.body,
        info: &shader.inference,
        analysis: None,
        cache: &mut cache,
        counts: Counts::default(),
        touched: false,
        calls: Vec::new(),
        callees: CalleeBodies::Counted,
    };
    let ctx = Context { statuses: None, call_context: None, varying: Rc::default() };
    walker.expr(&ctx, expr);
    let mut counts = walker.counts;
    counts.finish();
    counts
}

impl Profile {
    /// The thesis-style table: one row per kind of instruction (subsets indented under their totals, one row per
    /// message-passing kind that occurs in any column), one column per portion.
    pub fn table(&self) -> String {
        let columns = [&self.complete, &self.varying, &self.dynamic];
        let mut rows: Vec<(String, [u32; 3])> = Vec::new();
        let mut row = |label: &str, get: &dyn Fn(&Counts) -> u32| {
            rows.push((label.to_string(), columns.map(get)));
        };
        row("Instruction Count", &|c| c.instructions);
        row("Arithmetic", &|c| c.arithmetic);
        row("  Unhandled", &|c| c.unhandled);
        row("Texture", &|c| c.texture);
        row("Conditionals", &|c| c.conditionals);
        row("  Data-dependent", &|c| c.conditionals_data_dependent);
        row("Loops", &|c| c.loops);
        row("  Data-dependent", &|c| c.loops_data_dependent);
        row("Message Passing", &|c| c.message_passing_total());
        let kinds: std::collections::BTreeSet<&String> =
            columns.iter().flat_map(|c| c.message_passing.keys()).collect();
        for kind in kinds {
            row(&format!("  {kind}"), &|c| c.message_passing.get(kind).copied().unwrap_or(0));
        }
        row("DSO shadeops", &|c| c.dso);

        let header = ["Shader Complexity", "Complete", "Varying", "Dynamic"];
        let label_width = rows.iter().map(|(l, _)| l.len()).chain([header[0].len()]).max().unwrap_or(0);
        let widths: Vec<usize> = (0..3)
            .map(|i| rows.iter().map(|(_, v)| v[i].to_string().len()).chain([header[i + 1].len()]).max().unwrap_or(0))
            .collect();
        let mut out = String::new();
        let _ = write!(out, "{:<label_width$}", header[0]);
        for (i, h) in header[1..].iter().enumerate() {
            let _ = write!(out, "  {:>w$}", h, w = widths[i]);
        }
        out.push('\n');
        for (label, values) in &rows {
            let _ = write!(out, "{label:<label_width$}");
            for (i, v) in values.iter().enumerate() {
                let _ = write!(out, "  {:>w$}", v, w = widths[i]);
            }
            out.push('\n');
        }
        out
    }
}

/// Where the walk is: the statuses of the body being walked (`None` for the Complete column, where everything
/// counts) and the variables that vary in this calling context beyond what the checker recorded.
#[derive(Clone)]
struct Context<'a> {
    statuses: Option<&'a ArenaMap<ExprId, Status>>,
    /// The calling context in the column's analysis (`None`: the shader body, or no exact context recorded).
    call_context: Option<usize>,
    varying: Rc<VaryingVars>,
}

/// One column's walk.
struct Walker<'a, 'c> {
    body: &'a Body,
    info: &'a InferenceResult,
    /// The column's analysis; `None` for Complete.
    analysis: Option<&'a Analysis>,
    cache: &'c mut VaryingCache,
    counts: Counts,
    /// Whether anything dynamic in this column was seen since the enclosing conditional or loop started.
    touched: bool,
    /// The user functions being walked (a recursive call is not entered again).
    calls: Vec<FunctionId>,
    callees: CalleeBodies,
}

impl<'a> Walker<'a, '_> {
    fn shader(&mut self) {
        let ctx = Context { statuses: self.analysis.map(|a| &a.exprs), call_context: None, varying: Rc::default() };
        let shader = &self.body.shader;
        for param in &shader.params {
            if let Some(default) = param.default {
                self.expr(&ctx, default);
            }
        }
        self.stmt(&ctx, shader.body);
    }

    /// Whether `expr` counts in this column: everything in Complete; in Varying and Dynamic, per-point work that is
    /// dynamic in the column's analysis. Uniform work runs once per shading batch (once per frame when
    /// re-rendering), which is how the thesis' uberlight is 296 instructions Complete but 114 Varying.
    fn live(&self, ctx: &Context<'_>, expr: ExprId) -> bool {
        match ctx.statuses {
            None => true,
            Some(statuses) => statuses.get(expr) == Some(&Status::Dynamic) && self.per_point(ctx, expr),
        }
    }

    /// Whether `expr` does its work once per shading point. An expression does when its value varies; a call of a
    /// built-in or DSO shadeop also does when anything it reads or writes varies, whatever its own value: the
    /// checker gives a `void` call (`fresnel`, `printf`) no class of its own, and a message-passing query's value
    /// is a uniform success flag while it fills a varying destination (`lightsource("__nonspecular", k)`).
    fn per_point(&self, ctx: &Context<'_>, expr: ExprId) -> bool {
        if self.varying(ctx, expr) {
            return true;
        }
        match &self.body.exprs[expr] {
            Expr::Call { callee: Callee::Builtin { .. } | Callee::Dso(_), args } => {
                args.iter().any(|&arg| self.varying(ctx, arg))
            }
            _ => false,
        }
    }

    fn varying(&self, ctx: &Context<'_>, expr: ExprId) -> bool {
        is_varying(self.body, self.info, &ctx.varying, expr)
    }

    fn arithmetic(&mut self, n: u32) {
        self.counts.arithmetic += n;
    }

    fn unhandled(&mut self) {
        self.counts.arithmetic += 1;
        self.counts.unhandled += 1;
    }

    /// Walks `inner` with `touched` cleared, and says whether anything dynamic was seen in it (always true in the
    /// Complete column). `touched` then covers both.
    fn region(&mut self, inner: impl FnOnce(&mut Self)) -> bool {
        let outer = std::mem::take(&mut self.touched);
        inner(self);
        let seen = self.touched || self.analysis.is_none();
        self.touched |= outer;
        seen
    }

    fn conditional(&mut self, data_dependent: bool) {
        self.counts.conditionals += 1;
        self.counts.conditionals_data_dependent += u32::from(data_dependent);
    }

    fn a_loop(&mut self, data_dependent: bool) {
        self.counts.loops += 1;
        self.counts.loops_data_dependent += u32::from(data_dependent);
    }

    fn stmt(&mut self, ctx: &Context<'a>, stmt: StmtId) {
        match &self.body.stmts[stmt] {
            Stmt::Missing | Stmt::Break { .. } | Stmt::Continue { .. } | Stmt::Return(None) | Stmt::Function(_) => {}
            Stmt::Expr(e) | Stmt::Return(Some(e)) => self.expr(ctx, *e),
            Stmt::Decl(decls) => {
                for init in decls.iter().filter_map(|d| d.init) {
                    self.expr(ctx, init);
                }
            }
            Stmt::Block(items) => {
                for &item in items.iter() {
                    self.stmt(ctx, item);
                }
            }
            Stmt::If { cond, then_branch, else_branch } => {
                let (cond, then_branch, else_branch) = (*cond, *then_branch, *else_branch);
                let counted = self.region(|w| {
                    w.expr(ctx, cond);
                    w.stmt(ctx, then_branch);
                    if let Some(e) = else_branch {
                        w.stmt(ctx, e);
                    }
                });
                if counted {
                    self.conditional(self.varying(ctx, cond));
                }
            }
            Stmt::While { cond, body } => {
                let (cond, body) = (*cond, *body);
                let counted = self.region(|w| {
                    w.expr(ctx, cond);
                    w.stmt(ctx, body);
                });
                if counted {
                    self.a_loop(self.varying(ctx, cond));
                }
            }
            Stmt::For { init, cond, step, body } => {
                let (init, cond, step, body) = (*init, *cond, *step, *body);
                if let Some(init) = init {
                    self.expr(ctx, init);
                }
                let counted = self.region(|w| {
                    for e in cond.into_iter().chain(step) {
                        w.expr(ctx, e);
                    }
                    w.stmt(ctx, body);
                });
                if counted {
                    self.a_loop(cond.is_some_and(|c| self.varying(ctx, c)));
                }
            }
            // The light list is the same at every shading point, so a light loop is never data-dependent.
            Stmt::LightLoop { category, args, body, .. } => {
                let body = *body;
                let exprs: Vec<ExprId> = category.iter().chain(args.iter()).copied().collect();
                let counted = self.region(|w| {
                    for &e in &exprs {
                        w.expr(ctx, e);
                    }
                    w.stmt(ctx, body);
                });
                if counted {
                    self.a_loop(false);
                }
            }
            // gather casts rays (one unhandled instruction) and loops over the hits, which differ per point.
            Stmt::Gather { args, body, else_branch } => {
                let (body, else_branch) = (*body, *else_branch);
                let args = args.clone();
                let counted = self.region(|w| {
                    for &e in args.iter() {
                        w.expr(ctx, e);
                    }
                    w.stmt(ctx, body);
                    if let Some(e) = else_branch {
                        w.stmt(ctx, e);
                    }
                });
                if counted {
                    self.unhandled();
                    self.a_loop(true);
                }
            }
        }
    }

    fn expr(&mut self, ctx: &Context<'a>, expr: ExprId) {
        if let Expr::Ternary { cond, .. } = &self.body.exprs[expr] {
            let cond = *cond;
            let counted = self.region(|w| w.children(ctx, expr));
            if counted || self.live(ctx, expr) {
                self.touched |= self.live(ctx, expr);
                self.conditional(self.varying(ctx, cond));
            }
            return;
        }
        self.children(ctx, expr);
        let live = self.live(ctx, expr);
        self.touched |= live;
        if let Expr::Call { callee: Callee::User(function), args } = &self.body.exprs[expr] {
            // The callee's body is walked at every call, whatever the call's own status.
            self.user_call(ctx, expr, *function, args);
            return;
        }
        if live {
            self.own_cost(expr);
        }
    }

    fn children(&mut self, ctx: &Context<'a>, expr: ExprId) {
        for child in self.body.children(expr) {
            self.expr(ctx, child);
        }
    }

    /// What `expr` itself costs, its operands aside.
    fn own_cost(&mut self, expr: ExprId) {
        match &self.body.exprs[expr] {
            // Free: values and places, moves, and operands packed into a triple or matrix.
            Expr::Missing
            | Expr::Unresolved(_)
            | Expr::Literal(_)
            | Expr::Var(_)
            | Expr::Index { .. }
            | Expr::Channel { .. }
            | Expr::Tuple(_)
            | Expr::Array(_)
            | Expr::MethodCall { .. }
            | Expr::Ternary { .. }
            | Expr::Assign { op: None, .. }
            | Expr::Unary { op: UnaryOp::Plus, .. } => {}
            Expr::Unary { op: UnaryOp::Neg | UnaryOp::Not, .. } | Expr::IncDec { .. } => self.arithmetic(1),
            Expr::Binary { op, .. } | Expr::Assign { op: Some(op), .. } => {
                if *op == BinaryOp::Mod {
                    self.unhandled();
                } else {
                    self.arithmetic(1);
                }
            }
            // A conversion between types is a register move (float→triple promotion is a swizzle); one through a
            // named space is a transform.
            Expr::Cast { to, space, .. } => {
                if space.is_some() {
                    self.arithmetic(costs::space_cast_cost(to.base == BaseType::Color));
                }
            }
            Expr::Construct { to, space, .. } => {
                if space.is_some() {
                    self.arithmetic(costs::space_cast_cost(*to == BaseType::Color));
                }
            }
            Expr::Call { callee, args } => match callee {
                Callee::Builtin { name, overload } => self.builtin_call(expr, name, *overload, args.len()),
                Callee::Dso(_) => self.counts.dso += 1,
                Callee::User(_) | Callee::Unresolved { .. } | Callee::Error(_) => {}
            },
        }
    }

    fn builtin_call(&mut self, expr: ExprId, name: &'static str, overload: usize, arity: usize) {
        let result = self.info.type_of(expr).0;
        let triple = result.base.is_triple() || result.base == BaseType::Color;
        let cost = costs::builtin_cost(name, overload, arity, triple).unwrap_or_else(|| {
            let gpu_unhandled = hir::builtins::lookup(name).is_some_and(|b| b.effects.gpu_unhandled);
            if gpu_unhandled { Cost::Unhandled } else { Cost::Arithmetic(1) }
        });
        match cost {
            Cost::Arithmetic(n) => self.arithmetic(n),
            Cost::Unhandled => self.unhandled(),
            Cost::Texture => self.counts.texture += 1,
            Cost::Message => *self.counts.message_passing.entry(name.to_string()).or_insert(0) += 1,
        }
    }

    /// Walks the body of `function` as entered from the call `call`: with that call's statuses in the Varying and
    /// Dynamic columns (the function's joined statuses when the analysis recorded none for the call), and with the
    /// formals that receive varying arguments here taken as varying.
    fn user_call(&mut self, ctx: &Context<'a>, call: ExprId, function: FunctionId, args: &[ExprId]) {
        if self.calls.contains(&function) || (self.callees == CalleeBodies::Skipped && self.analysis.is_some()) {
            return;
        }
        // `None` (the Complete column) stays `None`: everything in the callee counts. Otherwise the exact context
        // this call enters along the current call path, else the call's joined statuses, else the joined ones.
        let call_context = self.analysis.and_then(|a| a.context_of_call(ctx.call_context, call));
        let statuses = self.analysis.map(|a| match call_context {
            Some(c) => &a.contexts[c].statuses,
            None => a.call_contexts.get(&call).unwrap_or(&a.exprs),
        });
        let formals: Vec<bool> = self.body.functions[function]
            .params
            .iter()
            .enumerate()
            .map(|(i, _)| args.get(i).is_some_and(|&a| self.varying(ctx, a)))
            .collect();
        let varying = self.cache.context(self.body, self.info, function, formals);
        let inner = Context { statuses, call_context, varying };
        self.calls.push(function);
        self.stmt(&inner, self.body.functions[function].body);
        self.calls.pop();
    }
}
