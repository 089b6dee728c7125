//! Expressions: operators by operand shape (the checker made both operands of an arithmetic operator the same
//! type), casts and constructors with coordinate systems and color spaces, assignments and places. RSL
//! relations are floats (1 or 0); in conditions they stay WGSL `bool`s.

use hir::{ArrayLen, BaseType, BinaryOp, Expr, ExprId, Literal, Type, UnaryOp, VarKind};

use super::Emitter;
use crate::At;
use crate::types::{float_lit, is_triple, wgsl_type, zero};

impl Emitter<'_, '_> {
    /// WGSL text for the value of `e` (statements for its effects are emitted first).
    pub fn expr(&mut self, e: ExprId) -> String {
        let typed = self.typed();
        match &typed.body.exprs[e] {
            Expr::Missing | Expr::Unresolved(_) | Expr::Tuple(_) => {
                self.unsupported(At::Expr(e), "this expression has an error the checker reported");
                zero(self.ty(e))
            }
            Expr::MethodCall { method, .. } => {
                self.unsupported(At::Expr(e), format!("RSL 2.0 method calls (`->{method}`) are not supported"));
                zero(self.ty(e))
            }
            Expr::Literal(Literal::Float(bits)) => float_lit(f64::from_bits(*bits) as f32),
            Expr::Literal(Literal::String(s)) => format!("{}u", self.sh.intern(s)),
            Expr::Var(v) => {
                let var = &typed.body.vars[*v];
                if var.kind == VarKind::Constant {
                    return float_lit(std::f32::consts::PI);
                }
                if wgsl_type(self.info().var_type(*v)).is_none() {
                    self.unsupported(
                        At::Expr(e),
                        format!("`{}` has type {}, which has no WGSL form", var.name, var.ty),
                    );
                }
                self.info().var(*v)
            }
            &Expr::Unary { op, expr } => {
                let x = self.expr(expr);
                match (op, self.ty(expr).base) {
                    (UnaryOp::Plus, _) => x,
                    (UnaryOp::Neg, BaseType::Matrix) => format!("({x} * -1.0f)"),
                    (UnaryOp::Neg, _) => format!("(-{x})"),
                    (UnaryOp::Not, _) => format!("rsl_bool({x} == 0.0f)"),
                }
            }
            &Expr::Binary { op, lhs, rhs } => {
                if op.is_relational() || op.is_logical() {
                    let c = self.cond(e);
                    return format!("rsl_bool({c})");
                }
                let v = self.operands(&[lhs, rhs]);
                let (a, b) = (&v[0], &v[1]);
                let base = self.ty(lhs).base;
                self.arith(e, op, base, a, b)
            }
            &Expr::Assign { op, target, value } => self.assign(op, target, value, true),
            &Expr::IncDec { increment, prefix, expr } => {
                if self.ty(expr) != Type::FLOAT {
                    self.unsupported(At::Expr(e), "`++`/`--` apply to floats only (the interpreter refuses others)");
                    return zero(self.ty(e));
                }
                let place = self.place(expr);
                let old = self.fresh();
                self.line(&format!("let {old} = {place};"));
                let new = format!("({old} {} 1.0f)", if increment { "+" } else { "-" });
                let new = self.bind(new);
                self.line(&format!("{place} = {new};"));
                if prefix { new } else { old }
            }
            &Expr::Ternary { cond, then_expr, else_expr } => {
                if let Some(c) = self.const_cond(cond) {
                    self.index_checks(cond);
                    return self.expr(if c { then_expr } else { else_expr });
                }
                let c = self.cond(cond);
                let c = self.bind(c);
                let (a, sa) = self.capture(|w| {
                    w.indent += 1;
                    let a = w.expr(then_expr);
                    w.indent -= 1;
                    a
                });
                let (b, sb) = self.capture(|w| {
                    w.indent += 1;
                    let b = w.expr(else_expr);
                    w.indent -= 1;
                    b
                });
                let ty = self.ty(e);
                let selectable = ty.array.is_none() && ty.base != BaseType::Matrix;
                if sa.is_empty() && sb.is_empty() && selectable {
                    return format!("select({b}, {a}, {c})");
                }
                let t = self.fresh();
                let wty = wgsl_type(ty).unwrap_or_else(|| "f32".into());
                self.line(&format!("var {t}: {wty};"));
                self.line(&format!("if ({c}) {{"));
                self.buf.push_str(&sa);
                self.line(&format!("    {t} = {a};"));
                self.line("} else {");
                self.buf.push_str(&sb);
                self.line(&format!("    {t} = {b};"));
                self.line("}");
                t
            }
            Expr::Call { callee, args } => self.call(e, callee, args),
            &Expr::Index { base, index } => {
                let v = self.operands(&[base, index]);
                match self.ty(base).array {
                    Some(ArrayLen::Fixed(n)) => format!("{}[rsl_index({}, {n}u)]", v[0], v[1]),
                    _ => {
                        let len = self.array_len(base);
                        format!("{}[rsl_index({}, {len}u)]", v[0], v[1])
                    }
                }
            }
            Expr::Channel { .. } => {
                self.unsupported(At::Expr(e), "channel selection of a map (`name[k]`) is not in the GPU path yet");
                zero(self.ty(e))
            }
            &Expr::Cast { to, space, expr, .. } => {
                let v = self.expr(expr);
                let from = self.ty(expr).base;
                let converted = match (from, to.base) {
                    (BaseType::Float, b) if is_triple(b) => format!("vec3f({v})"),
                    (BaseType::Float, BaseType::Matrix) => format!("rsl_diag({v})"),
                    _ => v,
                };
                match space {
                    Some(s) => self.in_space(e, to, &converted, s),
                    None => converted,
                }
            }
            Expr::Construct { to, space, args } => {
                let parts = self.operands(args);
                let value = match (to, parts.len()) {
                    (b, 3) if is_triple(*b) => format!("vec3f({}, {}, {})", parts[0], parts[1], parts[2]),
                    (b, 1) if is_triple(*b) => format!("vec3f({})", parts[0]),
                    (BaseType::Matrix, 16) => format!("mat4x4f({})", parts.join(", ")),
                    (BaseType::Matrix, 1) => format!("rsl_diag({})", parts[0]),
                    (BaseType::Float, 1) => parts[0].clone(),
                    (to, k) => {
                        self.unsupported(At::Expr(e), format!("cannot build a {} from {k} floats", to.name()));
                        return zero(Type::scalar(*to));
                    }
                };
                match space {
                    Some(s) => self.in_space(e, Type::scalar(*to), &value, *s),
                    None => value,
                }
            }
            Expr::Array(items) => {
                let parts = self.operands(items);
                let ty = wgsl_type(self.ty(e)).unwrap_or_else(|| "array<f32, 1>".into());
                format!("{ty}({})", parts.join(", "))
            }
        }
    }

    /// The length of an array-valued expression whose static type is an open array (a formal resolved from its
    /// call sites).
    pub fn array_len(&self, e: ExprId) -> u32 {
        let typed = self.typed();
        if let Some(v) = typed.body.place_var(e)
            && let Some(ArrayLen::Fixed(n)) = self.info().var_type(v).array
        {
            return n;
        }
        match self.ty(e).array {
            Some(ArrayLen::Fixed(n)) => n,
            _ => 0,
        }
    }

    /// Evaluates operands left to right; an earlier operand is bound to a `let` when a later one has effects.
    pub fn operands(&mut self, es: &[ExprId]) -> Vec<String> {
        let mut out: Vec<String> = Vec::with_capacity(es.len());
        for &e in es {
            let (s, stmts) = self.capture(|w| w.expr(e));
            if !stmts.is_empty() {
                for prev in out.iter_mut() {
                    *prev = self.bind(std::mem::take(prev));
                }
                self.buf.push_str(&stmts);
            }
            out.push(s);
        }
        out
    }

    pub fn arith(&mut self, e: ExprId, op: BinaryOp, base: BaseType, a: &str, b: &str) -> String {
        use BinaryOp::*;
        match (base, op) {
            (BaseType::Float, Mod) => format!("rsl_mod({a}, {b})"),
            (BaseType::Float, Add | Sub | Mul | Div) => format!("({a} {} {b})", op.symbol()),
            (b3, Add | Sub | Mul | Div) if is_triple(b3) => format!("({a} {} {b})", op.symbol()),
            (b3, Dot) if is_triple(b3) => format!("rsl_dot({a}, {b})"),
            (b3, Cross) if is_triple(b3) => format!("rsl_cross({a}, {b})"),
            (BaseType::Matrix, Add | Sub) => format!("({a} {} {b})", op.symbol()),
            (BaseType::Matrix, Mul) => format!("rsl_mmul({a}, {b})"),
            (BaseType::Matrix, Div) => format!("rsl_mmul({a}, rsl_inverse({b}))"),
            _ => {
                self.unsupported(
                    At::Expr(e),
                    format!("operator `{}` on {} values (the interpreter refuses it too)", op.symbol(), base.name()),
                );
                zero(self.ty(e))
            }
        }
    }

    /// A WGSL `bool` for a condition.
    pub fn cond(&mut self, e: ExprId) -> String {
        if let Some(c) = self.const_cond(e) {
            self.index_checks(e);
            return c.to_string();
        }
        let typed = self.typed();
        match typed.body.exprs[e] {
            Expr::Binary { op, lhs, rhs } if op.is_relational() => {
                let v = self.operands(&[lhs, rhs]);
                let (a, b) = (&v[0], &v[1]);
                let sym = op.symbol();
                match self.ty(lhs).base {
                    BaseType::Float | BaseType::String => format!("({a} {sym} {b})"),
                    BaseType::Matrix if op == BinaryOp::Eq => format!("rsl_meq({a}, {b})"),
                    BaseType::Matrix if op == BinaryOp::Ne => format!("!rsl_meq({a}, {b})"),
                    t if is_triple(t) && op == BinaryOp::Eq => format!("all({a} == {b})"),
                    t if is_triple(t) && op == BinaryOp::Ne => format!("any({a} != {b})"),
                    t => {
                        self.unsupported(At::Expr(e), format!("`{sym}` on {} values", t.name()));
                        "false".into()
                    }
                }
            }
            Expr::Binary { op: op @ (BinaryOp::And | BinaryOp::Or), lhs, rhs } => {
                let a = self.cond(lhs);
                let (b, stmts) = self.capture(|w| {
                    w.indent += 1;
                    let b = w.cond(rhs);
                    w.indent -= 1;
                    b
                });
                let sym = if op == BinaryOp::And { "&&" } else { "||" };
                if stmts.is_empty() {
                    return format!("({a} {sym} {b})");
                }
                let t = self.fresh();
                self.line(&format!("var {t} = {a};"));
                self.line(&format!("if ({}{t}) {{", if op == BinaryOp::And { "" } else { "!" }));
                self.buf.push_str(&stmts);
                self.line(&format!("    {t} = {b};"));
                self.line("}");
                t
            }
            Expr::Unary { op: UnaryOp::Not, expr } => {
                let c = self.cond(expr);
                format!("!{c}")
            }
            _ => {
                let x = self.expr(e);
                format!("({x} != 0.0f)")
            }
        }
    }

    /// An assignable place: a variable or an element of one.
    pub fn place(&mut self, target: ExprId) -> String {
        let typed = self.typed();
        match &typed.body.exprs[target] {
            Expr::Var(v) => self.info().var(*v),
            &Expr::Index { base, index } => {
                let b = self.place(base);
                let i = self.expr(index);
                let len = self.array_len(base);
                format!("{b}[rsl_index({i}, {len}u)]")
            }
            _ => {
                self.unsupported(At::Expr(target), "only variables and their elements can be assigned");
                let t = self.fresh();
                let ty = wgsl_type(self.ty(target)).unwrap_or_else(|| "f32".into());
                self.line(&format!("var {t}: {ty};"));
                t
            }
        }
    }

    /// `target = value` or `target op= value`: the value first, then the old value, as the interpreter does.
    pub fn assign(&mut self, op: Option<BinaryOp>, target: ExprId, value: ExprId, want: bool) -> String {
        let mut v = self.expr(value);
        if let Some(op) = op {
            v = self.bind(v);
            let old = self.expr(target);
            let base = self.ty(target).base;
            v = self.arith(target, op, base, &old, &v);
        }
        if want {
            v = self.bind(v);
        }
        let place = self.place(target);
        self.line(&format!("{place} = {v};"));
        v
    }

    /// A value written in the named coordinate system (or color space) converted to "current" (or RGB).
    pub fn in_space(&mut self, _e: ExprId, ty: Type, v: &str, space: ExprId) -> String {
        let Some(name) = self.const_str(space) else {
            self.unsupported(
                At::Expr(space),
                "the coordinate-system or color-space name must be known when the shader is compiled",
            );
            return v.to_string();
        };
        match ty.base {
            BaseType::Color => match color_space(&name) {
                Some(id) => format!("rsl_to_rgb({id}u, {v})"),
                None => {
                    self.unsupported(At::Expr(space), format!("unknown color space \"{name}\""));
                    v.to_string()
                }
            },
            BaseType::Point => {
                let (to, _) = self.space(&name);
                format!("rsl_xform_point({to}, {v})")
            }
            BaseType::Vector => {
                let (to, _) = self.space(&name);
                format!("rsl_xform_vector({to}, {v})")
            }
            BaseType::Normal => {
                let (_, from) = self.space(&name);
                format!("rsl_xform_normal_inv({from}, {v})")
            }
            BaseType::Matrix => {
                let (to, _) = self.space(&name);
                format!("rsl_mmul({v}, {to})")
            }
            _ => v.to_string(),
        }
    }

    /// The matrices of a coordinate system: (to "current", from "current").
    pub fn space(&mut self, name: &str) -> (String, String) {
        if name == "current" {
            return ("RSL_IDENTITY".into(), "RSL_IDENTITY".into());
        }
        let role = self.info().role;
        // A light's "object" space is its "shader" space (the interpreter runs lights with the light's matrix as
        // the object-to-current matrix).
        let (owner, name) = match (name, role) {
            ("shader" | "object", crate::ShaderRef::Light(_)) => (Some(role), "shader"),
            ("shader" | "object", crate::ShaderRef::Surface) => (Some(role), name),
            _ => (None, name),
        };
        let o = self.sh.space(owner, name);
        (format!("rsl_uni_m({o}u)"), format!("rsl_uni_m({}u)", o + 16))
    }
}

/// The prelude's id of a color space (names case-insensitive, as shadeops).
pub(crate) fn color_space(name: &str) -> Option<u32> {
    Some(match name.to_ascii_lowercase().as_str() {
        "rgb" => 0,
        "hsv" => 1,
        "hsl" => 2,
        "xyz" => 3,
        "xyy" => 4,
        "yiq" => 5,
        _ => return None,
    })
}
