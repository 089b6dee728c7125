//! The emitter: one shader's typed HIR to WGSL statements. Every RSL variable (globals, parameters, formals,
//! locals) is one module-scope `var<private>`, named `{shader}_{name}_{id}`: the interpreter keeps one slot per
//! HIR variable for the whole run (a declaration without a value keeps the slot's earlier value, a call binds the
//! formals and copies `output` formals back), and private variables give exactly that per invocation. A user
//! function is a WGSL function without parameters over those variables.
//!
//! Expressions become WGSL expression text; what has effects (assignments, calls, short-circuit operands with
//! statements) is emitted as statements before it, and earlier operands are bound to `let`s first when a later
//! operand has effects, so evaluation order is the interpreter's (left to right).

mod builtins;
mod calls;
mod expr;
mod lights;
mod stmt;
mod texture;
mod world_lookups;

pub(crate) use lights::NO_LIGHT;
pub(crate) use texture::capture_support;

use std::collections::BTreeMap;

use hir::{ArrayLen, Callee, Expr, FunctionId, ShaderKind, Type, TypedShader, VarId, VarKind};
use rustc_hash::FxHashMap;
use smol_str::SmolStr;

use crate::consts::{Bindings, Consts, Fold};
use crate::layout::{Layout, ShaderRef};
use crate::{At, Unsupported};

/// A guard parameter's value a module assumes: (shader, parameter, value).
pub(crate) type Assumption = (ShaderRef, SmolStr, f32);

/// State shared by the emitters of all shaders of one module. (Cloned to try a branch a guard may drop.)
#[derive(Clone)]
pub(crate) struct Shared {
    pub strings: Vec<SmolStr>,
    pub layout: Layout,
    pub unsupported: Vec<Unsupported>,
    /// Generated functions, in order.
    pub fns: String,
    /// Module-scope private variables: name → WGSL type.
    pub privates: BTreeMap<String, String>,
    /// Coordinate systems: (owner, name) → uniform offset of the 32 words.
    pub spaces: BTreeMap<(Option<ShaderRef>, SmolStr), u32>,
    /// Globals a shader does not name but the module reads (`P` for `diffuse`, …): (shader, name) → variable.
    pub synthetic: BTreeMap<(ShaderRef, SmolStr), String>,
    /// Texture maps the module reads, in buffer order.
    pub textures: Vec<SmolStr>,
    /// One-point lookups with varying coordinates in lights: how many (each captures its coordinates at the
    /// four neighbouring pixels), and the lights (emitter indices) that have one.
    pub tex_sites: u32,
    pub tex_lights: std::collections::BTreeSet<usize>,
    /// `Options::texture_lookups`.
    pub texture_lookups: bool,
    /// User functions emitted so far: (shader index, function). A function is emitted at its first call, so
    /// one that is never called (or called only from dead code) is not generated at all.
    pub emitted_fns: Vec<(usize, FunctionId)>,
    /// Guard parameters that decided a branch: (shader, parameter, value) (`Module::assumed`).
    pub assumed: Vec<Assumption>,
}

impl Shared {
    pub fn new() -> Shared {
        Shared {
            strings: vec![SmolStr::default()],
            layout: Layout::new(),
            unsupported: Vec::new(),
            fns: String::new(),
            privates: BTreeMap::new(),
            spaces: BTreeMap::new(),
            synthetic: BTreeMap::new(),
            textures: Vec::new(),
            tex_sites: 0,
            tex_lights: std::collections::BTreeSet::new(),
            texture_lookups: false,
            emitted_fns: Vec::new(),
            assumed: Vec::new(),
        }
    }

    pub fn intern(&mut self, s: &str) -> u32 {
        match self.strings.iter().position(|x| x == s) {
            Some(i) => i as u32,
            None => {
                self.strings.push(SmolStr::new(s));
                self.strings.len() as u32 - 1
            }
        }
    }

    pub fn private(&mut self, name: &str, ty: &str) {
        self.privates.entry(name.to_string()).or_insert_with(|| ty.to_string());
    }

    /// The header word of a texture map in the texture buffer.
    pub fn texture_map(&mut self, name: &str) -> u32 {
        let k = match self.textures.iter().position(|x| x == name) {
            Some(k) => k,
            None => {
                self.textures.push(SmolStr::new(name));
                self.textures.len() - 1
            }
        };
        8 * k as u32
    }

    /// The uniform offset of a coordinate system's matrices.
    pub fn space(&mut self, owner: Option<ShaderRef>, name: &str) -> u32 {
        let key = (owner, SmolStr::new(name));
        if let Some(&o) = self.spaces.get(&key) {
            return o;
        }
        let o = self.layout.add_uniform(crate::SlotKind::Space(owner), name, Type::MATRIX, 32);
        self.spaces.insert(key, o);
        o
    }
}

/// What the emitters know about one shader of the module.
pub(crate) struct ShaderInfo<'a> {
    pub typed: &'a TypedShader,
    /// `s` for the surface, `l0`, `l1`, … for the lights.
    pub prefix: String,
    pub role: ShaderRef,
    pub consts: Consts,
    /// The shader kind's globals the shader names.
    pub globals: FxHashMap<SmolStr, VarId>,
    /// Lengths of open-array formals, from their call sites.
    pub open_lens: FxHashMap<VarId, u32>,
}

impl<'a> ShaderInfo<'a> {
    pub fn new(typed: &'a TypedShader, role: ShaderRef, bindings: &Bindings) -> ShaderInfo<'a> {
        let prefix = match role {
            ShaderRef::Surface => "s".to_string(),
            ShaderRef::Light(k) => format!("l{k}"),
        };
        let body = &typed.body;
        let globals = body
            .vars
            .iter()
            .filter(|(_, v)| matches!(v.kind, VarKind::Global { .. }))
            .map(|(id, v)| (v.name.clone(), id))
            .collect();
        let mut open_lens: FxHashMap<VarId, Option<u32>> = FxHashMap::default();
        for (_, e) in body.exprs.iter() {
            if let Expr::Call { callee: Callee::User(f), args } = e {
                for (p, a) in body.functions[*f].params.iter().zip(args.iter()) {
                    if body.vars[p.var].ty.array == Some(ArrayLen::Open) {
                        let len = match typed.inference.type_of(*a).0.array {
                            Some(ArrayLen::Fixed(n)) => Some(n),
                            _ => None,
                        };
                        let slot = open_lens.entry(p.var).or_insert(len);
                        if *slot != len {
                            *slot = None;
                        }
                    }
                }
            }
        }
        ShaderInfo {
            typed,
            prefix,
            role,
            consts: crate::consts::consts(typed, bindings),
            globals,
            open_lens: open_lens.into_iter().filter_map(|(v, n)| n.map(|n| (v, n))).collect(),
        }
    }

    pub fn name(&self) -> &SmolStr {
        &self.typed.body.shader.name
    }

    /// The WGSL name of a variable.
    pub fn var(&self, v: VarId) -> String {
        let raw: u32 = v.into_raw().into_u32();
        format!("{}_{}_{raw}", self.prefix, self.typed.body.vars[v].name)
    }

    /// A variable's type, with open-array formals resolved from their call sites.
    pub fn var_type(&self, v: VarId) -> Type {
        let ty = self.typed.body.vars[v].ty;
        match (ty.array, self.open_lens.get(&v)) {
            (Some(ArrayLen::Open), Some(&n)) => Type::array_of(ty.base, ArrayLen::Fixed(n)),
            _ => ty,
        }
    }

    /// The variable holding the global `name`: the shader's own if it names it, else a synthetic one.
    pub fn global(&self, sh: &mut Shared, name: &str) -> String {
        if let Some(&v) = self.globals.get(name) {
            return self.var(v);
        }
        let var = format!("{}_g_{name}", self.prefix);
        let kind = match self.role {
            ShaderRef::Surface => ShaderKind::Surface,
            ShaderRef::Light(_) => ShaderKind::Light,
        };
        let ty = hir::globals::global(kind, name).map_or(Type::VECTOR, |g| g.ty);
        sh.private(&var, &crate::types::wgsl_type(ty).unwrap_or_else(|| "vec3f".into()));
        sh.synthetic.insert((self.role, SmolStr::new(name)), var.clone());
        var
    }

    pub fn function_name(&self, f: FunctionId) -> String {
        let raw: u32 = f.into_raw().into_u32();
        format!("{}_fn_{}_{raw}", self.prefix, self.typed.body.functions[f].name)
    }
}

/// Writes the WGSL of one shader's statements and expressions into a buffer.
pub(crate) struct Emitter<'s, 'a> {
    pub sh: &'s mut Shared,
    pub infos: &'s [ShaderInfo<'a>],
    /// The index of the shader being emitted in `infos` (0 is the surface).
    pub me: usize,
    pub buf: String,
    pub indent: usize,
    tmp: u32,
    /// The user function being emitted (`None`: the shader body or parameter defaults).
    pub function: Option<FunctionId>,
}

impl<'s, 'a> Emitter<'s, 'a> {
    pub fn new(sh: &'s mut Shared, infos: &'s [ShaderInfo<'a>], me: usize) -> Emitter<'s, 'a> {
        Emitter { sh, infos, me, buf: String::new(), indent: 1, tmp: 0, function: None }
    }

    pub fn info(&self) -> &'s ShaderInfo<'a> {
        &self.infos[self.me]
    }

    pub fn typed(&self) -> &'a TypedShader {
        self.infos[self.me].typed
    }

    pub fn line(&mut self, text: &str) {
        for _ in 0..self.indent {
            self.buf.push_str("    ");
        }
        self.buf.push_str(text);
        self.buf.push('\n');
    }

    /// Runs `f` with an empty buffer; gives its result and the statements it emitted.
    pub fn capture<R>(&mut self, f: impl FnOnce(&mut Self) -> R) -> (R, String) {
        let saved = std::mem::take(&mut self.buf);
        let r = f(self);
        let emitted = std::mem::replace(&mut self.buf, saved);
        (r, emitted)
    }

    pub fn fresh(&mut self) -> String {
        self.tmp += 1;
        format!("t{}", self.tmp)
    }

    /// Binds an expression to a `let` unless it is a name or a literal already.
    pub fn bind(&mut self, expr: String) -> String {
        let simple = expr.chars().all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '.')
            && !expr.starts_with(|c: char| c.is_ascii_digit());
        if simple {
            return expr;
        }
        let t = self.fresh();
        self.line(&format!("let {t} = {expr};"));
        t
    }

    pub fn unsupported(&mut self, at: At, reason: impl Into<String>) {
        let shader = self.info().name().clone();
        self.sh.unsupported.push(Unsupported { shader, at, reason: reason.into() });
    }

    pub fn ty(&self, e: hir::ExprId) -> Type {
        self.typed().inference.type_of(e).0
    }

    /// Whether `e` may differ from point to point of the grid (what screen differences and derivatives of it
    /// need). The checker types a user function once for all its call sites, its formals uniform unless
    /// declared, so inside a function anything that reads a variable counts as varying: `sa_shadow(map, Ps)`
    /// gets `Ps` as its formal `p`.
    pub fn varying(&self, e: hir::ExprId) -> bool {
        let typed = self.typed();
        typed.inference.type_of(e).1 == hir::Detail::Varying
            || (self.function.is_some() && reads_variables(&typed.body, e))
    }

    pub fn global(&mut self, name: &str) -> String {
        let info = self.info();
        info.global(self.sh, name)
    }

    pub fn const_str(&self, e: hir::ExprId) -> Option<SmolStr> {
        Fold::new(self.typed(), &self.info().consts).str(e)
    }

    pub fn const_cond(&self, e: hir::ExprId) -> Option<bool> {
        Fold::new(self.typed(), &self.info().consts).cond(e)
    }

    /// The truth of a condition that guard parameters (uniform float parameters the shader never assigns,
    /// with this module's values) decide, and the (shader, parameter, value) triples it read.
    pub fn guard_cond(&self, e: hir::ExprId) -> Option<(bool, Vec<Assumption>)> {
        let info = self.info();
        let fold = Fold::with_params(info.typed, &info.consts);
        let c = fold.cond(e)?;
        let used = fold
            .used
            .borrow()
            .iter()
            .map(|v| (info.role, info.typed.body.vars[*v].name.clone(), info.consts.params[v]))
            .collect();
        Some((c, used))
    }

    /// Where a folded condition indexes a known string array with a run-time index, the interpreter still
    /// checks the index: `_ = rsl_index(…)` sets the error bit as it would stop. (Operands a short circuit or
    /// a `?:` may skip are not checked.)
    pub fn index_checks(&mut self, e: hir::ExprId) {
        let typed = self.typed();
        let body = &typed.body;
        match &body.exprs[e] {
            &Expr::Index { base, index } => {
                if let Expr::Var(v) = body.exprs[base]
                    && let Some(items) = self.info().consts.arrays.get(&v)
                    && crate::consts::const_float(typed, index).is_none()
                {
                    let n = items.len();
                    let i = self.expr(index);
                    self.line(&format!("_ = rsl_index({i}, {n}u);"));
                }
            }
            Expr::Binary { op: hir::BinaryOp::And | hir::BinaryOp::Or, lhs, .. } => self.index_checks(*lhs),
            Expr::Ternary { cond, .. } => self.index_checks(*cond),
            _ => {
                for c in body.children(e) {
                    self.index_checks(c);
                }
            }
        }
    }
}

/// Whether evaluating `e` reads a variable (other than the constant `PI`).
fn reads_variables(body: &hir::Body, e: hir::ExprId) -> bool {
    match body.exprs[e] {
        Expr::Var(v) => body.vars[v].kind != VarKind::Constant,
        _ => body.children(e).into_iter().any(|c| reads_variables(body, c)),
    }
}
