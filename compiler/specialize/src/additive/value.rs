//! The abstract values of the additivity proof — how a value depends on the set of lights — and the rules of
//! the operators on them.

use std::rc::Rc;

use hir::{BinaryOp, ExprId, StmtId};

/// Why something is not proven additive, and where.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(super) struct Broken {
    pub reason: String,
    pub expr: Option<ExprId>,
    pub stmt: Option<StmtId>,
}

impl Broken {
    pub fn at_expr(e: ExprId, reason: impl Into<String>) -> Broken {
        Broken { reason: reason.into(), expr: Some(e), stmt: None }
    }

    pub fn at_stmt(s: StmtId, reason: impl Into<String>) -> Broken {
        Broken { reason: reason.into(), expr: None, stmt: Some(s) }
    }
}

/// How a value depends on the set `S` of lights the surface is lit by.
#[derive(Debug, Clone, Default)]
pub(super) enum Value {
    /// The same for every `S`.
    #[default]
    Free,
    /// Inside an `illuminance` body: a function of the light being visited (and of free values) only.
    PerLight,
    /// `v(S) = v(∅) + Σ_{k∈S} (v({k}) − v(∅))`.
    Affine,
    /// Depends on `S` in a way the proof does not cover.
    Broken(Rc<Broken>),
}

impl Value {
    pub fn broken_at(e: ExprId, reason: impl Into<String>) -> Value {
        Value::Broken(Rc::new(Broken::at_expr(e, reason)))
    }

    pub fn broken_at_stmt(s: StmtId, reason: impl Into<String>) -> Value {
        Value::Broken(Rc::new(Broken::at_stmt(s, reason)))
    }

    pub fn is_free(&self) -> bool {
        matches!(self, Value::Free)
    }

    pub fn is_affine(&self) -> bool {
        matches!(self, Value::Affine)
    }

    /// Why the value is broken, if it is.
    pub fn broken(&self) -> Option<Broken> {
        match self {
            Value::Broken(b) => Some((**b).clone()),
            Value::PerLight => {
                Some(Broken { reason: "a per-light value outside its light loop".into(), expr: None, stmt: None })
            }
            Value::Free | Value::Affine => None,
        }
    }

    /// The same kind of value (reasons aside): the test of a fixed point.
    pub fn same_kind(&self, other: &Value) -> bool {
        std::mem::discriminant(self) == std::mem::discriminant(other)
    }

    /// The value on either of two paths (or either of two parts of a linear combination); the first reason wins.
    pub fn join(self, other: &Value) -> Value {
        match (self, other) {
            (b @ Value::Broken(_), _) => b,
            (_, b @ Value::Broken(_)) => b.clone(),
            (Value::Free, v) => v.clone(),
            (v, Value::Free) => v,
            (Value::PerLight, Value::PerLight) => Value::PerLight,
            (Value::Affine, Value::Affine) => Value::Affine,
            (Value::PerLight, Value::Affine) | (Value::Affine, Value::PerLight) => Value::Broken(Rc::new(Broken {
                reason: "a per-light value is combined with a sum over the lights".into(),
                expr: None,
                stmt: None,
            })),
        }
    }

    /// The join of linear parts.
    pub fn join_all<'v>(parts: impl IntoIterator<Item = &'v Value>) -> Value {
        parts.into_iter().fold(Value::Free, |acc, v| acc.join(v))
    }

    /// The result of an operation that is not affine in its arguments (`what`, e.g. "`clamp`", applied at `e`).
    pub fn nonlinear<'v>(parts: impl IntoIterator<Item = &'v Value>, e: ExprId, what: &str) -> Value {
        let parts: Vec<&Value> = parts.into_iter().collect();
        if let Some(b) = parts.iter().find(|v| matches!(v, Value::Broken(_))) {
            return (*b).clone();
        }
        if parts.iter().any(|v| v.is_affine()) {
            return Value::broken_at(e, format!("{what} of a light sum is not affine in the lights"));
        }
        Value::join_all(parts)
    }

    /// A product-like operation (`*`, `.`, `^`, a `mix` weight): affine when at most one side is.
    pub fn bilinear(a: &Value, b: &Value, e: ExprId, what: &str) -> Value {
        if a.is_affine() && b.is_affine() {
            return Value::broken_at(e, format!("{what} of two light sums is not affine in the lights"));
        }
        a.clone().join(b)
    }

    /// `a op b` for the binary operators (`&&` and `||` are `nonlinear`).
    pub fn binary(op: BinaryOp, a: &Value, b: &Value, e: ExprId) -> Value {
        match op {
            BinaryOp::Add | BinaryOp::Sub => a.clone().join(b),
            BinaryOp::Mul | BinaryOp::Dot | BinaryOp::Cross => {
                Value::bilinear(a, b, e, &format!("the product `{}`", op.symbol()))
            }
            BinaryOp::Div if b.is_affine() => {
                Value::broken_at(e, "division by a light sum is not affine in the lights")
            }
            BinaryOp::Div => a.clone().join(b),
            BinaryOp::Mod => Value::nonlinear([a, b], e, "`%`"),
            _ => Value::nonlinear([a, b], e, &format!("the comparison `{}`", op.symbol())),
        }
    }

    /// The value used as a condition (of `construct`, e.g. "an `if`") at `e`: an affine condition is broken.
    pub fn condition(self, e: ExprId, construct: &str) -> Value {
        match self {
            Value::Affine => Value::broken_at(e, format!("{construct} condition on a light sum")),
            v => v,
        }
    }

    /// The value used as an array index or component number at `e`.
    pub fn index(self, e: ExprId) -> Value {
        match self {
            Value::Affine => Value::broken_at(e, "an index that is a light sum"),
            v => v,
        }
    }

    /// What an assignment of this value stores under control `ctl` (the join of the conditions it runs under).
    pub fn under(self, ctl: &Value) -> Value {
        match (self, ctl) {
            (b @ Value::Broken(_), _) | (b, Value::Free) => b,
            (_, Value::Broken(c)) => Value::Broken(c.clone()),
            (v, Value::PerLight) => v.join(&Value::PerLight),
            (_, Value::Affine) => Value::Broken(Rc::new(Broken {
                reason: "assigned under a condition on a light sum".into(),
                expr: None,
                stmt: None,
            })),
        }
    }
}

/// The join of two environments, variable by variable.
pub(super) fn join_envs(a: &mut [Value], b: &[Value]) {
    for (x, y) in a.iter_mut().zip(b) {
        if !x.same_kind(y) {
            *x = std::mem::replace(x, Value::Free).join(y);
        }
    }
}

/// Whether two environments hold the same kinds of values.
pub(super) fn same_envs(a: &[Value], b: &[Value]) -> bool {
    a.iter().zip(b).all(|(x, y)| x.same_kind(y))
}
