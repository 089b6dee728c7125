//! Typing of expressions: operators, casts and constructors, tuples and array literals, variables, indexing and
//! assignment, with the implicit conversions inserted as cast nodes and uniform/varying joined bottom-up.
//!
//! `infer(expr, expected)` takes the type the context wants (a declaration's type, the other operand of an
//! arithmetic operator, a cast's target), which picks the result of context-polymorphic calls (`noise`,
//! `texture`) and gives parenthesised tuples their type.

use crate::body::{BinaryOp, Callee, Expr, ExprId, Literal, UnaryOp, VarId, VarKind};
use crate::builtins::{self, Ret};
use crate::ty::{ArrayLen, BaseType, Coercion, Detail, ShaderKind, Type, coercion};

use super::Checker;
use super::ops;

impl Checker<'_> {
    pub(crate) fn infer(&mut self, e: ExprId, expected: Option<Type>) -> (Type, Detail) {
        let expr = self.body.exprs[e].clone();
        match expr {
            Expr::Missing | Expr::Unresolved(_) => self.record(e, Type::ERROR, Detail::Uniform),
            Expr::Literal(Literal::Float(_)) => self.record(e, Type::FLOAT, Detail::Uniform),
            Expr::Literal(Literal::String(_)) => self.record(e, Type::STRING, Detail::Uniform),
            Expr::Var(var) => self.infer_var(e, var),
            Expr::Unary { op, expr } => {
                let hint = if op == UnaryOp::Not { Some(Type::FLOAT) } else { expected };
                let (ty, detail) = self.infer(expr, hint);
                match ops::unary(op, ty) {
                    Some(result) => self.record(e, result, detail),
                    None => {
                        let range = self.range(e);
                        self.error(
                            "type-mismatch",
                            range,
                            format!("operator `{}` does not apply to `{ty}`", op.symbol()),
                        );
                        self.record(e, Type::ERROR, detail)
                    }
                }
            }
            Expr::Binary { op, lhs, rhs } => self.infer_binary(e, op, lhs, rhs, expected),
            Expr::Assign { op, target, value } => self.infer_assign(e, op, target, value),
            Expr::IncDec { expr, .. } => {
                let (ty, detail) = self.check_place(expr);
                if !ty.is_error() && ty != Type::FLOAT {
                    let range = self.range(e);
                    self.error("type-mismatch", range, format!("`++` and `--` apply to floats, not `{ty}`"));
                }
                self.record(e, ty, detail)
            }
            Expr::Ternary { cond, then_expr, else_expr } => {
                let cond_detail = self.check_condition(cond);
                let (a, da) = self.infer(then_expr, expected);
                let (b, db) = self.infer(else_expr, expected.or(Some(a)));
                let detail = cond_detail.join(da).join(db);
                match ops::unify_branches(a, b) {
                    Some(ty) => {
                        let then_expr = self.coerce(then_expr, ty);
                        let else_expr = self.coerce(else_expr, ty);
                        self.body.exprs[e] = Expr::Ternary { cond, then_expr, else_expr };
                        self.record(e, ty, detail)
                    }
                    None => {
                        let range = self.range(e);
                        self.error("type-mismatch", range, format!("the branches of `?:` have types `{a}` and `{b}`"));
                        self.record(e, Type::ERROR, detail)
                    }
                }
            }
            Expr::Call { callee, args } => self.infer_call(e, callee, args, expected),
            Expr::MethodCall { receiver, args, .. } => {
                self.infer(receiver, None);
                for arg in args.iter() {
                    self.infer(*arg, None);
                }
                self.report_rsl2(e);
                self.record(e, Type::ERROR, Detail::Varying)
            }
            Expr::Index { base, index } => {
                let (base_ty, base_detail) = self.infer(base, None);
                let (index, index_detail) = self.check_index(index);
                self.body.exprs[e] = Expr::Index { base, index };
                let element = self.element_of(e, base_ty);
                self.record(e, element, base_detail.join(index_detail))
            }
            Expr::Channel { map, channel } => {
                let (_, map_detail) = self.infer(map, Some(Type::STRING));
                let (channel, channel_detail) = self.check_index(channel);
                self.body.exprs[e] = Expr::Channel { map, channel };
                self.record(e, Type::STRING, map_detail.join(channel_detail))
            }
            Expr::Cast { to, space, expr, implicit } => {
                let (from, detail) = self.infer(expr, Some(to));
                let space_detail = self.check_space(space, to);
                if !ops::explicit_cast_ok(from, to) {
                    let range = self.range(e);
                    let help = if to == Type::FLOAT && (from.base.is_triple() || from.base == BaseType::Color) {
                        "take one component with `comp(x, i)` (or `xcomp`, `ycomp`, `zcomp`)".to_string()
                    } else {
                        format!("a `{from}` cannot become a `{to}`")
                    };
                    self.error("invalid-cast", range, format!("cannot cast `{from}` to `{to}`")).help = Some(help);
                }
                self.body.exprs[e] = Expr::Cast { to, space, expr, implicit };
                self.record(e, to, detail.join(space_detail))
            }
            Expr::Construct { to, space, args } => self.infer_construct(e, to, space, &args),
            Expr::Tuple(items) => match expected {
                Some(ty)
                    if !ty.is_array()
                        && (ty.base.is_triple() || matches!(ty.base, BaseType::Color | BaseType::Matrix)) =>
                {
                    self.infer_construct(e, ty.base, None, &items)
                }
                _ => {
                    for item in items.iter() {
                        self.infer(*item, None);
                    }
                    let range = self.range(e);
                    self.error(
                        "untyped-tuple",
                        range,
                        format!("a parenthesised list of {} values has no type here", items.len()),
                    )
                    .help = Some("write its type in front: `point (x, y, z)`, `color (r, g, b)`".into());
                    self.record(e, Type::ERROR, Detail::Uniform)
                }
            },
            Expr::Array(items) => self.infer_array(e, &items, expected),
        }
    }

    /// Converts `e` (already typed) to `to`, inserting an implicit cast node; reports a mismatch when no implicit
    /// conversion exists. Returns the expression to use in `e`'s place.
    pub(crate) fn coerce(&mut self, e: ExprId, to: Type) -> ExprId {
        self.coerce_for(e, to, "").0
    }

    /// `coerce` with a phrase for the mismatch message ("argument 2 of `mix`"); also answers whether it fitted.
    pub(crate) fn coerce_for(&mut self, e: ExprId, to: Type, what: &str) -> (ExprId, bool) {
        let (from, detail) = self.type_of(e);
        match coercion(from, to) {
            Coercion::Identity => (e, true),
            Coercion::Implicit => {
                let cast = self.body.exprs.alloc(Expr::Cast { to, space: None, expr: e, implicit: true });
                self.record(cast, to, detail);
                (cast, true)
            }
            Coercion::Incompatible => {
                let range = self.range(e);
                let place = if what.is_empty() { String::new() } else { format!(" for {what}") };
                self.error("type-mismatch", range, format!("expected `{to}`{place}, found `{from}`"));
                (e, false)
            }
        }
    }

    /// A condition (`if`, loops, `?:`, `&&`): a float or a comparison. Answers its storage class.
    pub(crate) fn check_condition(&mut self, cond: ExprId) -> Detail {
        let (ty, detail) = self.infer(cond, Some(Type::FLOAT));
        if !ty.is_error() && ty != Type::FLOAT {
            let range = self.range(cond);
            self.error("type-mismatch", range, format!("a condition must be a float or a comparison, found `{ty}`"));
        }
        detail
    }

    fn check_index(&mut self, index: ExprId) -> (ExprId, Detail) {
        let (_, detail) = self.infer(index, Some(Type::FLOAT));
        let (index, _) = self.coerce_for(index, Type::FLOAT, "an array index");
        (index, detail)
    }

    /// The type of `base[i]`: an array's element, or (PRMan 13 and later) one float component of a point, vector,
    /// normal or color, which reads and assigns like `comp`/`setcomp`.
    fn element_of(&mut self, e: ExprId, base_ty: Type) -> Type {
        if base_ty.is_error() || base_ty.is_array() {
            return base_ty.element();
        }
        if base_ty.base.is_triple() || base_ty.base == BaseType::Color {
            return Type::FLOAT;
        }
        let range = self.range(e);
        let d = self.error("not-an-array", range, format!("cannot index a value of type `{base_ty}`"));
        if base_ty == Type::STRING {
            d.help =
                Some("channel selection `\"map\"[i]` works only in the name of texture, environment or shadow".into());
        }
        Type::ERROR
    }

    /// The coordinate-system name of a cast or constructor: a string, only for types that have spaces.
    fn check_space(&mut self, space: Option<ExprId>, to: Type) -> Detail {
        let Some(space) = space else { return Detail::Uniform };
        let (ty, detail) = self.infer(space, Some(Type::STRING));
        if !ty.is_error() && ty != Type::STRING {
            let range = self.range(space);
            self.error("type-mismatch", range, format!("a coordinate system name must be a string, found `{ty}`"));
        }
        let spaced = to.base.is_triple() || matches!(to.base, BaseType::Color | BaseType::Matrix | BaseType::Error);
        if !spaced || to.is_array() {
            let range = self.range(space);
            self.error("invalid-cast", range, format!("`{to}` has no coordinate systems"));
        }
        detail
    }

    fn infer_var(&mut self, e: ExprId, var: VarId) -> (Type, Detail) {
        let v = &self.body.vars[var];
        let (ty, detail) = (v.ty, self.var_detail(var));
        let light_only = matches!(v.kind, VarKind::Global { light_loops_only: true, .. });
        if light_only && self.frame.function.is_none() && self.frame.light_depth == 0 {
            let name = v.name.clone();
            let range = self.range(e);
            if self.kind == ShaderKind::Light {
                self.warning(
                    "light-variable-outside-loop",
                    range,
                    format!("`{name}` is only meaningful inside `illuminate` or `solar`"),
                );
            } else {
                self.error(
                    "light-variable-outside-loop",
                    range,
                    format!("`{name}` is only defined inside an `illuminance` loop"),
                )
                .help = Some(format!("read `{name}` in the body of `illuminance (P, N, PI/2) {{ ... }}`"));
            }
        }
        self.record(e, ty, detail)
    }

    fn infer_binary(
        &mut self,
        e: ExprId,
        op: BinaryOp,
        lhs: ExprId,
        rhs: ExprId,
        expected: Option<Type>,
    ) -> (Type, Detail) {
        let arithmetic = matches!(op, BinaryOp::Add | BinaryOp::Sub | BinaryOp::Mul | BinaryOp::Div | BinaryOp::Mod);
        let outer = if arithmetic {
            expected
        } else if op.is_logical() {
            Some(Type::FLOAT)
        } else {
            None
        };
        let rhs_first = self.context_typed(lhs) && !self.context_typed(rhs);
        let (first, second) = if rhs_first { (rhs, lhs) } else { (lhs, rhs) };
        let (t1, d1) = self.infer(first, outer);
        let hint = if t1.is_error() || (t1 == Type::FLOAT && arithmetic) { outer } else { Some(t1) };
        let hint = match op {
            BinaryOp::Dot | BinaryOp::Cross if !t1.base.is_triple() => Some(Type::VECTOR),
            _ => hint,
        };
        let (t2, d2) = self.infer(second, hint);
        let ((lt, _), (rt, _)) = if rhs_first { ((t2, d2), (t1, d1)) } else { ((t1, d1), (t2, d2)) };
        let detail = d1.join(d2);
        match ops::binary(op, lt, rt) {
            Some(typing) => {
                let lhs = self.coerce(lhs, typing.lhs);
                let rhs = self.coerce(rhs, typing.rhs);
                self.body.exprs[e] = Expr::Binary { op, lhs, rhs };
                self.record(e, typing.result, detail)
            }
            None => {
                let range = self.range(e);
                let message = format!("operator `{}` cannot combine `{lt}` and `{rt}`", op.symbol());
                let d = self.error("type-mismatch", range, message);
                if lt == Type::STRING || rt == Type::STRING {
                    d.help = Some("strings can only be compared, assigned and passed to functions".into());
                }
                self.record(e, if op.is_relational() || op.is_logical() { Type::FLOAT } else { Type::ERROR }, detail)
            }
        }
    }

    /// Whether the type of `e` comes from its context (so its sibling should be typed first).
    fn context_typed(&self, e: ExprId) -> bool {
        match &self.body.exprs[e] {
            Expr::Call { callee: Callee::Unresolved { name, candidates }, .. } if candidates.is_empty() => {
                match builtins::lookup(name) {
                    Some(b) => b.overloads.iter().any(|s| matches!(s.ret, Ret::FromContext(_))),
                    None => true,
                }
            }
            Expr::Tuple(_) => true,
            Expr::Ternary { then_expr, else_expr, .. } => {
                self.context_typed(*then_expr) || self.context_typed(*else_expr)
            }
            Expr::Unary { expr, .. } => self.context_typed(*expr),
            Expr::Binary { op: BinaryOp::Add | BinaryOp::Sub | BinaryOp::Mul | BinaryOp::Div, lhs, rhs } => {
                self.context_typed(*lhs) && self.context_typed(*rhs)
            }
            _ => false,
        }
    }

    fn infer_assign(&mut self, e: ExprId, op: Option<BinaryOp>, target: ExprId, value: ExprId) -> (Type, Detail) {
        let (target_ty, place_detail) = self.check_place(target);
        let (value_ty, value_detail) = self.infer(value, Some(target_ty).filter(|t| !t.is_error()));
        if let Some(op) = op
            && !target_ty.is_error()
            && !value_ty.is_error()
            && ops::binary(op, target_ty, target_ty).is_none()
        {
            let range = self.range(e);
            self.error("type-mismatch", range, format!("operator `{}=` does not apply to `{target_ty}`", op.symbol()));
        }
        let (value, _) = self.coerce_for(value, target_ty, "the assigned value");
        self.body.exprs[e] = Expr::Assign { op, target, value };
        let uniform_target = self.body.place_var(target).is_some_and(|v| self.stores_uniform(v));
        let value_detail = if uniform_target { self.in_uniform_context(value) } else { value_detail };
        let range = self.range(e);
        self.check_store(target, value_detail.join(place_detail), range);
        let var_detail = self.body.place_var(target).map_or(Detail::Uniform, |v| self.var_detail(v));
        self.record(e, target_ty, var_detail.join(value_detail))
    }

    /// A declaration's initializer or a parameter's default: typed with the variable's type as context.
    pub(crate) fn check_init(&mut self, var: VarId, init: ExprId) -> ExprId {
        let ty = self.body.vars[var].ty;
        let (_, detail) = self.infer(init, Some(ty));
        let (init, _) = self.coerce_for(init, ty, "the initial value");
        let detail = if self.stores_uniform(var) { self.in_uniform_context(init) } else { detail };
        if self.inferred(var) {
            self.observe(var, detail);
            return init;
        }
        let v = &self.body.vars[var];
        let adaptable = v.declared.is_none() && matches!(v.kind, VarKind::Formal { .. });
        if !adaptable && v.detail() == Detail::Uniform && detail == Detail::Varying {
            let name = v.name.clone();
            let range = self.range(init);
            self.error(
                "varying-to-uniform",
                range,
                format!("cannot initialise uniform `{name}` with a varying value"),
            )
            .help = Some(format!("declare `{name}` as `varying`"));
        }
        init
    }

    fn infer_construct(&mut self, e: ExprId, to: BaseType, space: Option<ExprId>, args: &[ExprId]) -> (Type, Detail) {
        let ty = Type::scalar(to);
        let space_detail = self.check_space(space, ty);
        let wanted: &[usize] = match to {
            BaseType::Matrix => &[16],
            b if b.is_triple() || b == BaseType::Color => &[3],
            _ => &[],
        };
        let mut detail = space_detail;
        let mut new_args = Vec::with_capacity(args.len());
        for &arg in args.iter() {
            let (_, d) = self.infer(arg, Some(Type::FLOAT));
            detail = detail.join(d);
            new_args.push(self.coerce_for(arg, Type::FLOAT, &format!("a component of `{ty}`")).0);
        }
        self.body.exprs[e] = Expr::Construct { to, space, args: new_args.into() };
        if !wanted.contains(&args.len()) {
            let range = self.range(e);
            let message = match wanted.first() {
                Some(n) => format!("a `{ty}` is built from {n} floats, not {}", args.len()),
                None => format!("a `{ty}` cannot be built from a list of values"),
            };
            self.error("wrong-component-count", range, message);
            return self.record(e, if wanted.is_empty() { Type::ERROR } else { ty }, detail);
        }
        self.record(e, ty, detail)
    }

    fn infer_array(&mut self, e: ExprId, items: &[ExprId], expected: Option<Type>) -> (Type, Detail) {
        let count = u32::try_from(items.len()).unwrap_or(u32::MAX);
        let element = match expected {
            Some(ty) if ty.is_array() => Some(ty.element()),
            Some(ty) if !ty.is_error() => {
                let range = self.range(e);
                self.error("type-mismatch", range, format!("an array literal `{{...}}` cannot be a `{ty}`"));
                None
            }
            _ => None,
        };
        let mut detail = Detail::Uniform;
        let mut new_items = Vec::with_capacity(items.len());
        let mut element_ty = element;
        for &item in items.iter() {
            let (ty, d) = self.infer(item, element_ty);
            detail = detail.join(d);
            let target = *element_ty.get_or_insert(ty.element());
            new_items.push(self.coerce_for(item, target, "an array element").0);
        }
        self.body.exprs[e] = Expr::Array(new_items.into());
        if let (Some(ty), Some(ArrayLen::Fixed(n))) = (expected, expected.and_then(|t| t.array))
            && n != count
        {
            let range = self.range(e);
            self.error("array-length-mismatch", range, format!("`{ty}` needs {n} elements, the literal has {count}"));
        }
        let base = element_ty.map_or(BaseType::Error, |t| t.base);
        match expected {
            // A wrong length is reported above; typing the literal as expected avoids a second report.
            Some(ty) if ty.is_array() && ty.base == base => self.record(e, ty, detail),
            _ => self.record(e, Type::array_of(base, ArrayLen::Fixed(count)), detail),
        }
    }

    /// Types an assignable place (`x`, `a[i]`) and reports stores the language forbids. Answers the type and the
    /// storage class of the indices (a varying index makes the store varying).
    pub(crate) fn check_place(&mut self, place: ExprId) -> (Type, Detail) {
        match self.body.exprs[place].clone() {
            Expr::Var(var) => {
                let v = self.body.vars[var].clone();
                let range = self.range(place);
                match v.kind {
                    VarKind::Global { writable: false, .. } => {
                        let kind = self.kind.name();
                        self.error("read-only-global", range, format!("`{}` is read-only in {kind} shaders", v.name));
                    }
                    VarKind::Constant => {
                        self.error("read-only-global", range, format!("`{}` is a constant", v.name));
                    }
                    VarKind::Formal { output: false, .. } => {
                        self.error(
                            "assign-to-input",
                            range,
                            format!("cannot assign to `{}`: it is not an `output` formal", v.name),
                        )
                        .help = Some(format!("declare the formal as `output {} {}`", v.ty, v.name));
                    }
                    _ => {}
                }
                let detail = self.var_detail(var);
                self.record(place, v.ty, detail);
                (v.ty, Detail::Uniform)
            }
            Expr::Index { base, index } => {
                let (base_ty, base_detail) = self.check_place(base);
                let (index, index_detail) = self.check_index(index);
                self.body.exprs[place] = Expr::Index { base, index };
                let element = self.element_of(place, base_ty);
                let var_detail = self.body.place_var(place).map_or(Detail::Uniform, |v| self.var_detail(v));
                self.record(place, element, var_detail.join(index_detail));
                (element, base_detail.join(index_detail))
            }
            Expr::Missing | Expr::Unresolved(_) => {
                self.record(place, Type::ERROR, Detail::Uniform);
                (Type::ERROR, Detail::Uniform)
            }
            _ => {
                let ty = self.infer(place, None).0;
                if !ty.is_error() {
                    let range = self.range(place);
                    self.error("not-assignable", range, "this expression cannot be assigned to");
                }
                (Type::ERROR, Detail::Uniform)
            }
        }
    }

    pub(crate) fn report_rsl2(&mut self, e: ExprId) {
        if !self.reported_rsl2 {
            self.reported_rsl2 = true;
            let range = self.range(e);
            self.warning("rsl2-unsupported", range, "RSL 2.0 method calls are parsed but not yet analysed");
        }
    }
}
