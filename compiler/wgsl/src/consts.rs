//! Compile-time values. Strings never exist on the GPU as text: every string variable whose stores all agree on
//! one constant (literals, parameter values from `Options` or defaults, the same constant passed at every call
//! site of a formal) is known here, as are string-array parameters whose elements are all known, so
//! coordinate-system, color-space and basis names, light categories, string comparisons and the string
//! functions (`match`, `concat`, `format`, folded with `runtime/shadeops`' own functions, as the interpreter
//! computes them) are resolved when the module is generated, and dead branches (`if (shadowname != "")` with an
//! empty name) are not generated at all. Float constants fold literal arithmetic, in f32 as the interpreter
//! computes it.
//!
//! *Guards*: uniform float parameters the shader never assigns have a value for this module too
//! (`Options::float_params`), but they are uniforms a light edit changes without a new module, so they decide a
//! branch only on request ([`Fold::with_params`]) — when the branch holds a construct the GPU cannot run —
//! and the module then lists them in `Module::assumed`.

use std::cell::RefCell;

use hir::{
    BaseType, BinaryOp, Callee, Detail, Expr, ExprId, Literal, Stmt, Type, TypedShader, UnaryOp, VarId, VarKind,
};
use rustc_hash::{FxHashMap, FxHashSet};
use shadeops::format::FmtArg;
use smol_str::SmolStr;

/// The compile-time values of one shader's variables.
#[derive(Debug, Default)]
pub(crate) struct Consts {
    /// String variables with one constant value.
    pub strings: FxHashMap<VarId, SmolStr>,
    /// String-array parameters whose elements are all known (never stored into).
    pub arrays: FxHashMap<VarId, Vec<SmolStr>>,
    /// Uniform float parameters the shader never stores into, with their value for this module (the bound one,
    /// else a literal default). Only [`Fold::with_params`] reads them.
    pub params: FxHashMap<VarId, f32>,
    /// String variables without one constant value whose every store is one of a few known strings (a formal
    /// called with `maps[i]` and `name`): the values they can hold at run time, for map names.
    pub candidates: FxHashMap<VarId, Vec<SmolStr>>,
}

/// The most values [`Fold::candidates`] lists for one expression.
const MAX_CANDIDATES: usize = 16;

/// A value stored into a string variable.
enum Store {
    Value(ExprId),
    /// A declaration without a value: the zero value, "".
    Empty,
    /// A store we cannot follow (an output argument, an element, a compound assignment).
    Unknown,
}

/// A shader's bindings for this module: string parameters, string-array parameters, float parameters.
pub(crate) struct Bindings {
    pub strings: Vec<(SmolStr, SmolStr)>,
    pub arrays: Vec<(SmolStr, Vec<SmolStr>)>,
    pub floats: Vec<(SmolStr, f32)>,
}

pub(crate) fn consts(typed: &TypedShader, bindings: &Bindings) -> Consts {
    let body = &typed.body;
    let is_string = |v: VarId| body.vars[v].ty.base == BaseType::String && body.vars[v].ty.array.is_none();
    let mut stores: FxHashMap<VarId, Vec<Store>> = FxHashMap::default();
    // Every variable something stores into (any type), for the arrays and the float parameters.
    let mut stored: FxHashSet<VarId> = FxHashSet::default();
    let mut consts = Consts::default();
    for p in &body.shader.params {
        if !is_string(p.var) {
            continue;
        }
        let name = &body.vars[p.var].name;
        match bindings.strings.iter().find(|(n, _)| n == name) {
            Some((_, value)) => {
                consts.strings.insert(p.var, value.clone());
            }
            None => stores.entry(p.var).or_default().push(p.default.map_or(Store::Empty, Store::Value)),
        }
    }
    for (_, stmt) in body.stmts.iter() {
        if let Stmt::Decl(decls) = stmt {
            for d in decls.iter().filter(|d| is_string(d.var)) {
                stores.entry(d.var).or_default().push(d.init.map_or(Store::Empty, Store::Value));
            }
        }
    }
    for (_, expr) in body.exprs.iter() {
        match expr {
            Expr::Assign { op, target, value } => {
                stored.extend(body.place_var(*target));
                if let Some(v) = body.place_var(*target).filter(|v| is_string(*v)) {
                    let whole = matches!(body.exprs[*target], Expr::Var(_));
                    stores.entry(v).or_default().push(if op.is_none() && whole {
                        Store::Value(*value)
                    } else {
                        Store::Unknown
                    });
                }
            }
            Expr::IncDec { expr, .. } => stored.extend(body.place_var(*expr)),
            Expr::Call { callee: Callee::User(f), args } => {
                for (p, a) in body.functions[*f].params.iter().zip(args.iter()) {
                    if is_string(p.var) {
                        stores.entry(p.var).or_default().push(Store::Value(*a));
                    }
                    // An output formal writes its argument back.
                    if body.vars[p.var].is_output() {
                        stored.extend(body.place_var(*a));
                        if let Some(v) = body.place_var(*a).filter(|v| is_string(*v)) {
                            stores.entry(v).or_default().push(Store::Unknown);
                        }
                    }
                }
            }
            Expr::Call { callee: Callee::Builtin { name, overload }, args } => {
                let Some(sig) = hir::builtins::lookup(name).and_then(|b| b.overloads.get(*overload)) else { continue };
                for (i, a) in args.iter().enumerate() {
                    if sig.params.get(i).is_some_and(|p| p.output) {
                        stored.extend(body.place_var(*a));
                        if let Some(v) = body.place_var(*a).filter(|v| is_string(*v)) {
                            stores.entry(v).or_default().push(Store::Unknown);
                        }
                    }
                }
            }
            _ => {}
        }
    }
    settle(typed, &stores, &mut consts, Settle::Constants);
    arrays_and_params(typed, bindings, &stored, &mut consts);
    // The candidates, after the arrays (an element of a known array is one of its items).
    settle(typed, &stores, &mut consts, Settle::Candidates);
    consts
}

/// What [`settle`] records.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Settle {
    /// [`Consts::strings`]: variables whose every store is the same constant.
    Constants,
    /// [`Consts::candidates`]: variables whose every store is one of a few known strings.
    Candidates,
}

/// Follows the stores of the string variables not yet constant until nothing changes (8 rounds at most; a
/// store may read a variable settled in the same round).
fn settle(typed: &TypedShader, stores: &FxHashMap<VarId, Vec<Store>>, consts: &mut Consts, what: Settle) {
    for _ in 0..8 {
        let mut changed = false;
        for (&var, values) in stores {
            if consts.strings.contains_key(&var) || values.is_empty() {
                continue;
            }
            let Some(found) = stored_values(&Fold::new(typed, consts), values, what) else { continue };
            changed |= match what {
                Settle::Constants if found.len() == 1 => {
                    consts.strings.insert(var, found[0].clone());
                    true
                }
                Settle::Constants => false,
                Settle::Candidates => consts.candidates.insert(var, found.clone()).as_ref() != Some(&found),
            };
        }
        if !changed {
            break;
        }
    }
}

/// The strings a variable's `stores` can leave in it, when every store is known (at most
/// [`MAX_CANDIDATES`]).
fn stored_values(fold: &Fold<'_>, stores: &[Store], what: Settle) -> Option<Vec<SmolStr>> {
    let mut found = Vec::new();
    for store in stores {
        let values = match store {
            Store::Value(e) if what == Settle::Constants => vec![fold.str(*e)?],
            Store::Value(e) => fold.candidates(*e)?,
            Store::Empty => vec![SmolStr::default()],
            Store::Unknown => return None,
        };
        union(&mut found, values);
        if found.len() > MAX_CANDIDATES || (what == Settle::Constants && found.len() > 1) {
            return None;
        }
    }
    Some(found)
}

/// Adds the values of `more` that `to` lacks, in order.
fn union(to: &mut Vec<SmolStr>, more: Vec<SmolStr>) {
    for s in more {
        if !to.contains(&s) {
            to.push(s);
        }
    }
}

/// The string-array parameters whose elements are all known and the guard parameters (see [`Consts`]).
fn arrays_and_params(typed: &TypedShader, bindings: &Bindings, stored: &FxHashSet<VarId>, consts: &mut Consts) {
    let body = &typed.body;
    for p in &body.shader.params {
        let var = &body.vars[p.var];
        if stored.contains(&p.var) {
            continue;
        }
        if var.ty.base == BaseType::String && var.ty.array.is_some() {
            let elements = match bindings.arrays.iter().find(|(n, _)| *n == var.name) {
                Some((_, values)) => Some(values.clone()),
                None => match p.default.map(|d| &body.exprs[d]) {
                    Some(Expr::Array(items)) => {
                        let fold = Fold::new(typed, consts);
                        items.iter().map(|i| fold.str(*i)).collect::<Option<Vec<_>>>()
                    }
                    _ => None,
                },
            };
            if let Some(elements) = elements {
                consts.arrays.insert(p.var, elements);
            }
        }
        let uniform = typed.inference.var_details.get(p.var).copied() != Some(Detail::Varying);
        if var.ty == Type::FLOAT && uniform {
            let value = match bindings.floats.iter().find(|(n, _)| *n == var.name) {
                Some((_, x)) => Some(*x),
                None => p.default.and_then(|d| Fold::new(typed, consts).float(d)),
            };
            if let Some(x) = value {
                consts.params.insert(p.var, x);
            }
        }
    }
}

/// Folding of one shader's expressions over its [`Consts`].
pub(crate) struct Fold<'a> {
    typed: &'a TypedShader,
    consts: &'a Consts,
    /// Whether guard parameters count as constants; those read are recorded in `used`.
    params: bool,
    pub used: RefCell<Vec<VarId>>,
}

impl<'a> Fold<'a> {
    pub fn new(typed: &'a TypedShader, consts: &'a Consts) -> Fold<'a> {
        Fold { typed, consts, params: false, used: RefCell::new(Vec::new()) }
    }

    /// Also reads the uniform float parameters (recorded in `used`).
    pub fn with_params(typed: &'a TypedShader, consts: &'a Consts) -> Fold<'a> {
        Fold { params: true, ..Fold::new(typed, consts) }
    }

    fn ty(&self, e: ExprId) -> Type {
        self.typed.inference.type_of(e).0
    }

    /// The compile-time value of a string expression.
    pub fn str(&self, e: ExprId) -> Option<SmolStr> {
        let body = &self.typed.body;
        match &body.exprs[e] {
            Expr::Literal(Literal::String(s)) => Some(s.clone()),
            Expr::Var(v) => self.consts.strings.get(v).cloned(),
            // An element of a known array: the same at every index, or a literal index. (The index is still
            // checked at run time: `Emitter::index_checks`.)
            Expr::Index { base, index } => {
                let Expr::Var(array) = body.exprs[*base] else { return None };
                let items = self.consts.arrays.get(&array)?;
                if !pure(body, *index) {
                    return None;
                }
                match self.float(*index) {
                    Some(k) => (k >= 0.0 && (k as usize) < items.len()).then(|| items[k as usize].clone()),
                    None => match items.split_first() {
                        Some((first, rest)) if rest.iter().all(|x| x == first) => Some(first.clone()),
                        _ => None,
                    },
                }
            }
            Expr::Call { callee: Callee::Builtin { name: "concat", .. }, args } => {
                let parts = args.iter().map(|a| self.str(*a)).collect::<Option<Vec<_>>>()?;
                let parts: Vec<&str> = parts.iter().map(SmolStr::as_str).collect();
                Some(SmolStr::new(shadeops::format::concat(&parts)))
            }
            Expr::Call { callee: Callee::Builtin { name: "format", .. }, args } => {
                let pattern = self.str(*args.first()?)?;
                enum Arg {
                    F(f32),
                    S(SmolStr),
                }
                let mut values = Vec::new();
                for a in &args[1..] {
                    values.push(match self.ty(*a) {
                        Type::FLOAT => Arg::F(self.float(*a)?),
                        Type::STRING => Arg::S(self.str(*a)?),
                        _ => return None,
                    });
                }
                let fmt: Vec<FmtArg<'_>> = values
                    .iter()
                    .map(|v| match v {
                        Arg::F(x) => FmtArg::Float(*x),
                        Arg::S(s) => FmtArg::Str(s.as_str()),
                    })
                    .collect();
                // A pattern that does not fit is the interpreter's runtime error: not folded (refused).
                shadeops::format::format(&pattern, &fmt).ok().map(SmolStr::from)
            }
            Expr::Ternary { cond, then_expr, else_expr } => match self.cond(*cond)? {
                true => self.str(*then_expr),
                false => self.str(*else_expr),
            },
            _ => None,
        }
    }

    /// The strings a string expression can evaluate to, when they are few and known: its constant value, an
    /// element of a known array at any index, a variable's [`Consts::candidates`], either side of a `?:`.
    pub fn candidates(&self, e: ExprId) -> Option<Vec<SmolStr>> {
        if let Some(s) = self.str(e) {
            return Some(vec![s]);
        }
        let body = &self.typed.body;
        let found = match &body.exprs[e] {
            Expr::Var(v) => self.consts.candidates.get(v)?.clone(),
            Expr::Index { base, .. } => {
                let Expr::Var(array) = body.exprs[*base] else { return None };
                let mut found = Vec::new();
                union(&mut found, self.consts.arrays.get(&array)?.clone());
                found
            }
            Expr::Ternary { then_expr, else_expr, .. } => {
                let mut found = self.candidates(*then_expr)?;
                union(&mut found, self.candidates(*else_expr)?);
                found
            }
            _ => return None,
        };
        (found.len() <= MAX_CANDIDATES).then_some(found)
    }

    /// The compile-time truth of a condition, when strings or literals (or, with parameters, guards) decide it.
    pub fn cond(&self, e: ExprId) -> Option<bool> {
        let body = &self.typed.body;
        match &body.exprs[e] {
            Expr::Binary { op: op @ (BinaryOp::Eq | BinaryOp::Ne), lhs, rhs } if self.ty(*lhs) == Type::STRING => {
                let (a, b) = (self.str(*lhs)?, self.str(*rhs)?);
                Some((a == b) == (*op == BinaryOp::Eq))
            }
            Expr::Binary { op, lhs, rhs } if op.is_relational() && self.ty(*lhs) == Type::FLOAT => {
                let (a, b) = (self.float(*lhs)?, self.float(*rhs)?);
                Some(match op {
                    BinaryOp::Eq => a == b,
                    BinaryOp::Ne => a != b,
                    BinaryOp::Lt => a < b,
                    BinaryOp::Le => a <= b,
                    BinaryOp::Gt => a > b,
                    BinaryOp::Ge => a >= b,
                    _ => return None,
                })
            }
            Expr::Binary { op: BinaryOp::And, lhs, rhs } => match self.cond(*lhs)? {
                false => Some(false),
                true => self.cond(*rhs),
            },
            Expr::Binary { op: BinaryOp::Or, lhs, rhs } => match self.cond(*lhs)? {
                true => Some(true),
                false => self.cond(*rhs),
            },
            Expr::Binary { op, .. } if op.is_relational() => None,
            Expr::Unary { op: UnaryOp::Not, expr } => self.cond(*expr).map(|b| !b),
            _ if self.ty(e) == Type::FLOAT => self.float(e).map(|x| x != 0.0),
            _ => None,
        }
    }

    /// The compile-time value of a float expression: literals, `match` of constant strings, relations of
    /// constants, f32 arithmetic as the interpreter does it (and guard parameters when asked).
    pub fn float(&self, e: ExprId) -> Option<f32> {
        let body = &self.typed.body;
        match &body.exprs[e] {
            Expr::Literal(Literal::Float(bits)) => Some(f64::from_bits(*bits) as f32),
            Expr::Var(v) if body.vars[*v].kind == VarKind::Constant && body.vars[*v].name == "PI" => {
                Some(std::f32::consts::PI)
            }
            Expr::Var(v) if self.params => {
                let x = *self.consts.params.get(v)?;
                self.used.borrow_mut().push(*v);
                Some(x)
            }
            Expr::Unary { op: UnaryOp::Neg, expr } => self.float(*expr).map(|x| -x),
            Expr::Unary { op: UnaryOp::Plus, expr } => self.float(*expr),
            Expr::Unary { op: UnaryOp::Not, .. } => self.cond(e).map(|b| if b { 1.0 } else { 0.0 }),
            Expr::Binary { op, .. } if op.is_relational() || op.is_logical() => {
                self.cond(e).map(|b| if b { 1.0 } else { 0.0 })
            }
            Expr::Binary { op, lhs, rhs } if self.ty(e) == Type::FLOAT => {
                let (a, b) = (self.float(*lhs)?, self.float(*rhs)?);
                match op {
                    BinaryOp::Add => Some(a + b),
                    BinaryOp::Sub => Some(a - b),
                    BinaryOp::Mul => Some(a * b),
                    BinaryOp::Div => Some(a / b),
                    _ => None,
                }
            }
            Expr::Cast { to, space: None, expr, .. } if *to == Type::FLOAT && self.ty(*expr) == Type::FLOAT => {
                self.float(*expr)
            }
            // The interpreter's own matcher; a bad pattern is its runtime error: not folded (refused).
            Expr::Call { callee: Callee::Builtin { name: "match", .. }, args } if args.len() == 2 => {
                let (pattern, subject) = (self.str(args[0])?, self.str(args[1])?);
                shadeops::regex::rsl_match(&pattern, &subject).ok()
            }
            _ => None,
        }
    }
}

/// Whether evaluating `e` has no effects (no stores, no calls of user functions or of built-ins that write).
pub(crate) fn pure(body: &hir::Body, e: ExprId) -> bool {
    let here = match &body.exprs[e] {
        Expr::Assign { .. } | Expr::IncDec { .. } | Expr::MethodCall { .. } => false,
        Expr::Call { callee: Callee::Builtin { name, overload }, .. } => {
            *name != "printf"
                && hir::builtins::lookup(name)
                    .and_then(|b| b.overloads.get(*overload))
                    .is_some_and(|sig| sig.params.iter().all(|p| !p.output))
        }
        Expr::Call { .. } => false,
        _ => true,
    };
    here && body.children(e).into_iter().all(|c| pure(body, c))
}

/// The compile-time value of a float expression of literals (f32 arithmetic, as the interpreter computes it).
pub(crate) fn const_float(typed: &TypedShader, e: ExprId) -> Option<f32> {
    Fold::new(typed, &Consts::default()).float(e)
}
