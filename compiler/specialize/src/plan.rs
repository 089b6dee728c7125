//! What each call path keeps in the re-render program and what it caches (thesis §4.3.2, made exact):
//!
//! - **Kept** code is every statement with a dynamic expression, every statement that writes a *kept variable*,
//!   and the structure around them (the `if`s, loops and light loops they are in, the jumps of a kept loop, the
//!   returns of a kept function). Kept variables are those with a dynamic definition, plus those the re-render
//!   must recompute (below); all their definitions are kept.
//! - In kept code, a **static** expression is read from the cache — a *slot* the precompute shader writes where the
//!   expression is computed — when that gives the re-render the same value: it is outside every loop and dynamic
//!   region, or it reads no variable that the enclosing loop or region writes (then it has one value per point;
//!   inside a dynamic region its slot is written just before the outermost region, where the precompute runs it
//!   for every point the region may later run for). Otherwise it is **recomputed**: the variables it reads become
//!   kept variables. A function called from inside a dynamic region (of any caller) recomputes everything.
//! - Globals the re-render reads come from *global slots* holding their value on entry; `Ci`, `Oi`, `L`, `Cl`,
//!   `Ol` are the renderer's. Unmodified uniform shader parameters are read directly (the re-render shader has
//!   the same parameters).

use analysis::{Analysis, Status};
use hir::{BaseType, Body, Callee, Expr, ExprId, InferenceResult, Stmt, StmtId, Type, VarId, VarKind};
use la_arena::ArenaMap;
use rustc_hash::{FxHashMap, FxHashSet};
use smol_str::SmolStr;

use crate::paths::{Part, PathId, Paths, for_each_part};

/// One cache slot: a static value the re-render reads.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Slot {
    pub index: usize,
    pub ty: Type,
    /// What fills it: an expression of a path, or a global's value on entry.
    pub source: SlotSource,
}

#[derive(Debug, Clone, PartialEq, Eq)]
pub enum SlotSource {
    Expr {
        path: PathId,
        expr: ExprId,
    },
    Global(SmolStr),
    /// A coordinate-system matrix (RSL text of literals and parameters) the precompute writes on entry, for a
    /// transform of path `path` that goes through it in the re-render (`spaces.rs`).
    Space {
        path: PathId,
        matrix: String,
    },
}

impl Slot {
    pub fn name(&self) -> String {
        format!("__cache_{}", self.index)
    }

    /// Floats per point.
    pub fn components(&self) -> usize {
        match self.ty.base {
            BaseType::Float => 1,
            BaseType::Matrix => 16,
            _ => 3,
        }
    }
}

/// The plan of one call path.
#[derive(Debug, Default, Clone)]
pub struct PathPlan {
    pub kept: FxHashSet<StmtId>,
    /// Static expressions read from a slot in the re-render (written there by the precompute).
    pub cache: FxHashMap<ExprId, usize>,
    /// Slots the precompute writes right before a region statement, and the expression each holds.
    pub hoist: FxHashMap<StmtId, Vec<(usize, ExprId)>>,
    /// Transforms and space casts the re-render does through a matrix slot (`spaces.rs`).
    pub spaces: FxHashMap<ExprId, (usize, crate::spaces::SpaceUse)>,
    /// The path is part of the re-render program.
    pub used: bool,
    /// Recompute everything (called from inside a dynamic region).
    pub full: bool,
}

pub struct Plan {
    pub paths: Paths,
    pub plans: Vec<PathPlan>,
    pub slots: Vec<Slot>,
    /// Global slots by global name.
    pub globals: FxHashMap<SmolStr, usize>,
    /// Kept variables, by the path that owns them.
    pub kept_vars: FxHashSet<(PathId, VarId)>,
    pub statuses: Vec<ArenaMap<ExprId, Status>>,
}

/// The renderer's own globals in the re-render: never read from a slot.
const RENDERER_GLOBALS: &[&str] = &["Ci", "Oi", "L", "Cl", "Ol"];

/// The most rounds of growing the kept variables (each round can only add variables; shaders need few).
const MAX_ROUNDS: usize = 64;

pub fn plan(body: &Body, info: &InferenceResult, analysis: &Analysis) -> Result<Plan, String> {
    let paths = Paths::new(body, analysis)?;
    let statuses: Vec<_> = (0..paths.all.len()).map(|p| paths.statuses(body, analysis, p)).collect();
    let owners = Owners::new(body);
    // Variables with a dynamic definition are kept on every path that owns them.
    let mut kept_vars = FxHashSet::default();
    for d in analysis.defs.iter().filter(|d| d.status == Status::Dynamic) {
        if matches!(body.vars[d.var].kind, VarKind::Global { .. }) {
            continue;
        }
        let scope = owners.scope(body, d.var);
        for (p, path) in paths.all.iter().enumerate() {
            if path.function == scope {
                kept_vars.insert((p, d.var));
            }
        }
    }
    let assigned_globals = assigned_globals(body);
    let modified = modified_vars(body);
    for _ in 0..MAX_ROUNDS {
        let mut b = Builder {
            body,
            info,
            paths: &paths,
            statuses: &statuses,
            owners: &owners,
            kept_vars: &kept_vars,
            new_vars: FxHashSet::default(),
            plans: vec![PathPlan::default(); paths.all.len()],
            slots: Vec::new(),
            globals: FxHashMap::default(),
            assigned_globals: &assigned_globals,
            modified: &modified,
        };
        b.plan_path(0, false);
        if b.new_vars.is_subset(&kept_vars) {
            let (plans, slots, globals) = (b.plans, b.slots, b.globals);
            return Ok(Plan { paths, plans, slots, globals, kept_vars, statuses });
        }
        let new = std::mem::take(&mut b.new_vars);
        kept_vars.extend(new);
    }
    Err("the kept variables did not settle".into())
}

/// Which function declares each local (`None`: the shader body).
struct Owners {
    declared_in: ArenaMap<VarId, Option<hir::FunctionId>>,
}

impl Owners {
    fn new(body: &Body) -> Owners {
        let mut declared_in = ArenaMap::default();
        let mut scan = |s: StmtId, owner: Option<hir::FunctionId>| {
            for_each_part(body, s, &mut |part| {
                if let Part::Stmt(st) = part
                    && let Stmt::Decl(ds) = &body.stmts[st]
                {
                    for d in ds.iter() {
                        declared_in.insert(d.var, owner);
                    }
                }
            });
        };
        scan(body.shader.body, None);
        for (f, function) in body.functions.iter() {
            scan(function.body, Some(f));
        }
        Owners { declared_in }
    }

    /// The function whose scope holds `var` (`None`: the shader; also for globals and parameters).
    fn scope(&self, body: &Body, var: VarId) -> Option<hir::FunctionId> {
        match body.vars[var].kind {
            VarKind::Formal { function, .. } => Some(function),
            VarKind::Local => self.declared_in.get(var).copied().flatten(),
            _ => None,
        }
    }
}

/// The enclosing loop or region of code being visited.
#[derive(Clone, Default)]
struct Env {
    /// Variables written anywhere in the outermost enclosing loop or dynamic region.
    assigned: Option<FxHashSet<VarId>>,
    /// The outermost enclosing dynamic region (where hoisted slots are written).
    region: Option<StmtId>,
    full: bool,
}

struct Builder<'a> {
    body: &'a Body,
    info: &'a InferenceResult,
    paths: &'a Paths,
    statuses: &'a [ArenaMap<ExprId, Status>],
    owners: &'a Owners,
    kept_vars: &'a FxHashSet<(PathId, VarId)>,
    new_vars: FxHashSet<(PathId, VarId)>,
    plans: Vec<PathPlan>,
    slots: Vec<Slot>,
    globals: FxHashMap<SmolStr, usize>,
    assigned_globals: &'a FxHashSet<VarId>,
    modified: &'a FxHashSet<VarId>,
}

impl Builder<'_> {
    fn status(&self, p: PathId, e: ExprId) -> Status {
        self.statuses[p].get(e).copied().unwrap_or(Status::Static)
    }

    fn dynamic_in(&self, p: PathId, e: ExprId) -> bool {
        self.status(p, e) == Status::Dynamic || self.body.children(e).iter().any(|&c| self.dynamic_in(p, c))
    }

    /// The path owning `var` as seen from path `p`: `p` itself or the nearest ancestor of its function's scope.
    fn owner(&self, p: PathId, var: VarId) -> PathId {
        let scope = self.owners.scope(self.body, var);
        let mut at = Some(p);
        while let Some(q) = at {
            if self.paths.all[q].function == scope {
                return q;
            }
            at = self.paths.all[q].parent;
        }
        0
    }

    fn kept_var(&self, p: PathId, var: VarId) -> bool {
        let key = (self.owner(p, var), var);
        self.kept_vars.contains(&key) || self.new_vars.contains(&key)
    }

    fn plan_path(&mut self, p: PathId, full: bool) {
        if self.plans[p].used && (self.plans[p].full || !full) {
            return;
        }
        self.plans[p].used = true;
        self.plans[p].full |= full;
        let full = self.plans[p].full;
        let s = match self.paths.all[p].function {
            Some(f) => self.body.functions[f].body,
            None => self.body.shader.body,
        };
        let in_function = p != 0;
        self.mark_kept(p, s, full, in_function);
        self.visit(p, s, &Env { full, ..Env::default() });
    }

    /// Computes which statements of `s` are kept; returns whether `s` is.
    fn mark_kept(&mut self, p: PathId, s: StmtId, full: bool, jumps: bool) -> bool {
        let body = self.body;
        let kept = match &body.stmts[s] {
            Stmt::Missing | Stmt::Gather { .. } => false,
            Stmt::Function(_) => true,
            Stmt::Break { .. } | Stmt::Continue { .. } => jumps || full,
            Stmt::Return(_) => p != 0 || jumps || full,
            Stmt::Expr(e) => full || self.dynamic_in(p, *e) || self.writes_kept(p, *e),
            Stmt::Decl(ds) => {
                full || ds.iter().any(|d| self.kept_var(p, d.var) || d.init.is_some_and(|i| self.dynamic_in(p, i)))
            }
            Stmt::Block(stmts) => {
                let mut any = false;
                for st in stmts.clone().iter() {
                    any |= self.mark_kept(p, *st, full, jumps);
                }
                any
            }
            Stmt::If { cond, then_branch, else_branch } => {
                let (cond, then_branch, else_branch) = (*cond, *then_branch, *else_branch);
                let mut any = full || self.dynamic_in(p, cond);
                any |= self.mark_kept(p, then_branch, full, jumps);
                if let Some(e) = else_branch {
                    any |= self.mark_kept(p, e, full, jumps);
                }
                if any {
                    self.force_block(p, then_branch);
                }
                any
            }
            Stmt::While { .. } | Stmt::For { .. } | Stmt::LightLoop { .. } => {
                let (exprs, b) = loop_parts(body, s);
                let own = full || exprs.iter().any(|&e| self.dynamic_in(p, e) || self.writes_kept(p, e));
                let inner = self.mark_kept(p, b, full, false);
                if own || inner {
                    // A kept loop keeps its jumps (and what decides them).
                    self.mark_kept(p, b, full, true);
                    self.force_block(p, b);
                    true
                } else {
                    false
                }
            }
        };
        if kept {
            self.plans[p].kept.insert(s);
        }
        kept
    }

    /// A branch that is printed at all is printed as a block.
    fn force_block(&mut self, p: PathId, s: StmtId) {
        self.plans[p].kept.insert(s);
    }

    /// The expression writes a kept variable (assignment, `++`, or an output argument).
    fn writes_kept(&self, p: PathId, e: ExprId) -> bool {
        let mut found = false;
        self.places(e, &mut |v| found |= self.kept_var(p, v) || self.is_result(v));
        found
    }

    /// `Ci` and `Oi`: the shader's results, whose every write the re-render repeats.
    fn is_result(&self, v: VarId) -> bool {
        let var = &self.body.vars[v];
        matches!(var.kind, VarKind::Global { .. }) && matches!(var.name.as_str(), "Ci" | "Oi")
    }

    /// Calls `f` with the variable of every place `e` writes.
    fn places(&self, e: ExprId, f: &mut dyn FnMut(VarId)) {
        let body = self.body;
        match &body.exprs[e] {
            Expr::Assign { target, .. } | Expr::IncDec { expr: target, .. } => {
                if let Some(v) = body.place_var(*target) {
                    f(v);
                }
            }
            Expr::Call { callee, args } => {
                for (i, &a) in args.iter().enumerate() {
                    if is_output_arg(body, callee, i)
                        && let Some(v) = body.place_var(a)
                    {
                        f(v);
                    }
                }
            }
            _ => {}
        }
        for c in body.children(e) {
            self.places(c, f);
        }
    }

    /// Visits the kept code of `s` (plans its expressions).
    fn visit(&mut self, p: PathId, s: StmtId, env: &Env) {
        if !self.plans[p].kept.contains(&s) {
            return;
        }
        let body = self.body;
        match &body.stmts[s] {
            Stmt::Expr(e) => self.value(p, *e, env),
            Stmt::Decl(ds) => {
                for d in ds.iter() {
                    if let Some(i) = d.init {
                        self.value(p, i, env);
                    }
                }
            }
            Stmt::Return(Some(e)) => self.value(p, *e, env),
            Stmt::Block(stmts) => {
                for st in stmts.iter() {
                    self.visit(p, *st, env);
                }
            }
            Stmt::If { cond, then_branch, else_branch } => {
                self.value(p, *cond, env);
                let inner = self.enter(p, s, self.dynamic_in(p, *cond), false, env);
                self.visit(p, *then_branch, &inner);
                if let Some(e) = else_branch {
                    self.visit(p, *e, &inner);
                }
            }
            Stmt::While { .. } | Stmt::For { .. } | Stmt::LightLoop { .. } => {
                if matches!(body.stmts[s], Stmt::LightLoop { .. }) {
                    // The lights run with the surface's normal and eye.
                    self.read_global_named("N");
                    self.read_global_named("E");
                }
                let (exprs, b) = loop_parts(body, s);
                let region =
                    matches!(body.stmts[s], Stmt::LightLoop { .. }) || exprs.iter().any(|&e| self.dynamic_in(p, e));
                let inner = self.enter(p, s, region, true, env);
                // The bounds of a light loop are evaluated once; the condition and step of a loop every round.
                let first = match &body.stmts[s] {
                    Stmt::For { init: Some(i), .. } => Some(*i),
                    _ => None,
                };
                for e in exprs {
                    let at =
                        if Some(e) == first || matches!(body.stmts[s], Stmt::LightLoop { .. }) { env } else { &inner };
                    self.value(p, e, at);
                }
                self.visit(p, b, &inner);
            }
            Stmt::Missing | Stmt::Gather { .. } | Stmt::Break { .. } | Stmt::Continue { .. } => {}
            Stmt::Return(None) | Stmt::Function(_) => {}
        }
    }

    /// The environment inside statement `s` (a loop, or an `if`/loop on a dynamic condition: a region).
    fn enter(&self, _p: PathId, s: StmtId, region: bool, is_loop: bool, env: &Env) -> Env {
        let mut inner = env.clone();
        if (region || is_loop) && inner.assigned.is_none() {
            inner.assigned = Some(assigned_in(self.body, s));
        }
        if region && inner.region.is_none() {
            inner.region = Some(s);
        }
        inner
    }

    /// A value in kept code.
    fn value(&mut self, p: PathId, e: ExprId, env: &Env) {
        let body = self.body;
        if self.status(p, e) == Status::Dynamic || env.full {
            self.structure(p, e, env);
            return;
        }
        match &body.exprs[e] {
            Expr::Literal(_) => return,
            Expr::Var(v) => match body.vars[*v].kind {
                VarKind::Constant => return,
                VarKind::ShaderParam { output: false } if !self.modified.contains(v) => return,
                VarKind::Global { .. } => {
                    self.read_global(p, *v);
                    return;
                }
                _ => {}
            },
            _ => {}
        }
        let reads = free_vars(body, e);
        // A value of parameters and constants alone is recomputed: the re-render shader has the same parameters,
        // and it costs no channel.
        let of_params = reads.iter().all(|v| self.is_bound_param(*v));
        let variant = env.assigned.as_ref().is_some_and(|a| reads.iter().any(|v| a.contains(v)));
        if of_params || variant || !cacheable(self.info.type_of(e).0) || has_effects(body, e) {
            self.structure(p, e, env);
            return;
        }
        let slot = self.slots.len();
        self.slots.push(Slot {
            index: slot,
            ty: self.info.type_of(e).0,
            source: SlotSource::Expr { path: p, expr: e },
        });
        self.plans[p].cache.insert(e, slot);
        if let Some(r) = env.region {
            self.plans[p].hoist.entry(r).or_default().push((slot, e));
        }
    }

    /// Keeps `e` as written: its parts are planned, its variable reads become kept, its calls enter their paths.
    fn structure(&mut self, p: PathId, e: ExprId, env: &Env) {
        let body = self.body;
        match &body.exprs[e] {
            Expr::Var(v) => {
                let var = &body.vars[*v];
                match var.kind {
                    VarKind::Global { .. } => self.read_global(p, *v),
                    VarKind::Constant => {}
                    VarKind::ShaderParam { output: false } if !self.modified.contains(v) => {}
                    _ => {
                        let key = (self.owner(p, *v), *v);
                        if !self.kept_vars.contains(&key) {
                            self.new_vars.insert(key);
                        }
                    }
                }
            }
            Expr::Assign { target, value, .. } => {
                self.place(p, *target, env);
                self.value(p, *value, env);
                if let Some(v) = body.place_var(*target) {
                    self.keep_var(p, v);
                }
            }
            Expr::IncDec { expr, .. } => {
                self.place(p, *expr, env);
                if let Some(v) = body.place_var(*expr) {
                    self.keep_var(p, v);
                }
            }
            _ if let Some(space) = crate::spaces::space_use(body, self.info, e) => {
                let slot = self.space_slot(p, &space.matrix);
                for &o in &space.operands {
                    self.value(p, o, env);
                }
                self.plans[p].spaces.insert(e, (slot, space));
            }
            Expr::Call { callee, args } => {
                for (i, &a) in args.iter().enumerate() {
                    if is_output_arg(body, callee, i) {
                        self.place(p, a, env);
                        if let Some(v) = body.place_var(a) {
                            self.keep_var(p, v);
                        }
                        if is_read_modify_write(callee) {
                            self.structure(p, a, env);
                        }
                    } else {
                        self.value(p, a, env);
                    }
                }
                for g in implicit_globals(callee, args.len()) {
                    self.read_global_named(g);
                }
                if let Callee::User(_) = callee
                    && let Some(&child) = self.paths.all[p].calls.get(&e)
                {
                    // A call made where the points it runs for depend on the lights recomputes everything.
                    let full = env.full || env.region.is_some() || self.status(p, e) == Status::Static;
                    self.plan_path(child, full);
                }
            }
            _ => {
                for c in body.children(e) {
                    self.value(p, c, env);
                }
            }
        }
    }

    /// The slot of path `p` holding `matrix` (one per path and matrix).
    fn space_slot(&mut self, p: PathId, matrix: &str) -> usize {
        let found = self
            .slots
            .iter()
            .find(|s| matches!(&s.source, SlotSource::Space { path, matrix: m } if *path == p && m == matrix));
        if let Some(s) = found {
            return s.index;
        }
        let index = self.slots.len();
        self.slots.push(Slot {
            index,
            ty: Type::scalar(BaseType::Matrix),
            source: SlotSource::Space { path: p, matrix: matrix.to_string() },
        });
        index
    }

    /// A written place: its index expressions are values.
    fn place(&mut self, p: PathId, target: ExprId, env: &Env) {
        if let Expr::Index { base, index } = &self.body.exprs[target] {
            let (base, index) = (*base, *index);
            self.place(p, base, env);
            self.value(p, index, env);
        }
    }

    /// A shader parameter the shader never writes, or a constant: the re-render reads it directly.
    fn is_bound_param(&self, v: VarId) -> bool {
        match self.body.vars[v].kind {
            VarKind::Constant => true,
            VarKind::ShaderParam { output: false } => !self.modified.contains(&v),
            _ => false,
        }
    }

    fn keep_var(&mut self, p: PathId, v: VarId) {
        if matches!(self.body.vars[v].kind, VarKind::Global { .. }) {
            return;
        }
        let key = (self.owner(p, v), v);
        if !self.kept_vars.contains(&key) {
            self.new_vars.insert(key);
        }
    }

    /// A global read in the re-render: its value on entry comes from a slot; one the shader writes is kept.
    fn read_global(&mut self, p: PathId, v: VarId) {
        let var = &self.body.vars[v];
        self.read_global_named(&var.name.clone());
        if self.assigned_globals.contains(&v) {
            let key = (0, v);
            if !self.kept_vars.contains(&key) {
                self.new_vars.insert(key);
            }
        }
        let _ = p;
    }

    /// A global the re-render needs on entry (read by the code, or by a built-in or light loop implicitly).
    fn read_global_named(&mut self, name: &str) {
        if RENDERER_GLOBALS.contains(&name) || self.globals.contains_key(name) {
            return;
        }
        let Some(g) = hir::globals(hir::ShaderKind::Surface).iter().find(|g| g.name == name) else { return };
        let slot = self.slots.len();
        self.slots.push(Slot { index: slot, ty: g.ty, source: SlotSource::Global(SmolStr::new(name)) });
        self.globals.insert(SmolStr::new(name), slot);
    }
}

/// Globals a built-in reads without naming them: the lights run at `P` with the surface's `N` and `E`;
/// `faceforward(N, I)` faces against `Ng`; `texture(name)` and `bump(name, …)` read `s` and `t`.
fn implicit_globals(callee: &Callee, arity: usize) -> &'static [&'static str] {
    match callee {
        Callee::Builtin { name: "ambient" | "diffuse" | "specular" | "phong", .. } => &["P", "N", "E"],
        Callee::Builtin { name: "faceforward", overload: 0, .. } if arity == 2 => &["Ng"],
        Callee::Builtin { name: "texture" | "bump", overload: 0, .. } => &["s", "t"],
        _ => &[],
    }
}

/// The expressions a loop statement evaluates itself (category, bounds, init, condition, step) and its body.
fn loop_parts(body: &Body, s: StmtId) -> (Vec<ExprId>, StmtId) {
    match &body.stmts[s] {
        Stmt::While { cond, body: b } => (vec![*cond], *b),
        Stmt::For { init, cond, step, body: b } => ([init, cond, step].into_iter().flatten().copied().collect(), *b),
        Stmt::LightLoop { category, args, body: b, .. } => (category.iter().chain(args.iter()).copied().collect(), *b),
        _ => (Vec::new(), s),
    }
}

/// Every variable a statement writes (declarations, assignments, `++`, output arguments).
pub fn assigned_in(body: &Body, s: StmtId) -> FxHashSet<VarId> {
    let mut out = FxHashSet::default();
    for_each_part(body, s, &mut |part| match part {
        Part::Stmt(st) => {
            if let Stmt::Decl(ds) = &body.stmts[st] {
                out.extend(ds.iter().map(|d| d.var));
            }
        }
        Part::Expr(e) => writes(body, e, &mut out),
    });
    out
}

fn writes(body: &Body, e: ExprId, out: &mut FxHashSet<VarId>) {
    match &body.exprs[e] {
        Expr::Assign { target, .. } | Expr::IncDec { expr: target, .. } => out.extend(body.place_var(*target)),
        Expr::Call { callee, args } => {
            for (i, &a) in args.iter().enumerate() {
                if is_output_arg(body, callee, i) {
                    out.extend(body.place_var(a));
                }
            }
        }
        _ => {}
    }
    for c in body.children(e) {
        writes(body, c, out);
    }
}

/// Globals the shader writes anywhere.
fn assigned_globals(body: &Body) -> FxHashSet<VarId> {
    let mut all = assigned_in(body, body.shader.body);
    for (_, f) in body.functions.iter() {
        all.extend(assigned_in(body, f.body));
    }
    all.retain(|v| matches!(body.vars[*v].kind, VarKind::Global { .. }));
    all
}

/// Shader parameters the shader writes (their values are not the bound ones).
fn modified_vars(body: &Body) -> FxHashSet<VarId> {
    let mut all = assigned_in(body, body.shader.body);
    for (_, f) in body.functions.iter() {
        all.extend(assigned_in(body, f.body));
    }
    all
}

/// The variables an expression reads.
pub fn free_vars(body: &Body, e: ExprId) -> Vec<VarId> {
    let mut out = Vec::new();
    let mut stack = vec![e];
    while let Some(x) = stack.pop() {
        if let Expr::Var(v) = body.exprs[x]
            && !out.contains(&v)
        {
            out.push(v);
        }
        stack.extend(body.children(x));
    }
    out
}

/// Types a slot can hold (channels of the deep framebuffer).
fn cacheable(ty: Type) -> bool {
    !ty.is_array()
        && matches!(
            ty.base,
            BaseType::Float
                | BaseType::Point
                | BaseType::Vector
                | BaseType::Normal
                | BaseType::Color
                | BaseType::Matrix
        )
}

/// Assignments, `++`, and calls with output arguments or user calls: evaluating them twice would change state.
fn has_effects(body: &Body, e: ExprId) -> bool {
    let effect = match &body.exprs[e] {
        Expr::Assign { .. } | Expr::IncDec { .. } => true,
        Expr::Call { callee: Callee::User(_), .. } => true,
        Expr::Call { callee, args } => (0..args.len()).any(|i| is_output_arg(body, callee, i)),
        _ => false,
    };
    effect || body.children(e).iter().any(|&c| has_effects(body, c))
}

/// `setcomp`, `setxcomp`, … read their destination as well as writing it.
fn is_read_modify_write(callee: &Callee) -> bool {
    matches!(callee, Callee::Builtin { name: "setcomp" | "setxcomp" | "setycomp" | "setzcomp", .. })
}

/// Whether argument `i` of a call is written back (`output`).
pub fn is_output_arg(body: &Body, callee: &Callee, i: usize) -> bool {
    match callee {
        Callee::User(f) => body.functions[*f].params.get(i).is_some_and(|p| body.vars[p.var].is_output()),
        Callee::Builtin { name, overload } => hir::builtins::lookup(name)
            .and_then(|b| b.overloads.get(*overload))
            .and_then(|sig| sig.params.get(i))
            .is_some_and(|p| p.output),
        _ => false,
    }
}
