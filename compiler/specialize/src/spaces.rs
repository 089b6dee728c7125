//! Coordinate systems in light-dependent code (thesis §4.3.3): `transform("object", L)` in the re-render would
//! ask the engine for the material's object space, but a material's primitives each have their own (one `Surface`
//! for several transformed primitives). So a dynamic transform or space cast whose space may be `"object"` is
//! rewritten to go through a matrix slot the precompute writes on entry, per pixel: `transform(__cache_4, L)` with
//! `__cache_4 = 1 / (matrix "object" 1)`. The other named spaces (`"world"`, `"shader"`, `CoordinateSystem`s…)
//! are the same at every pixel of a material and stay as written.
//!
//! Only the literal `"object"` is rewritten (`matrix "object" 1` needs the name as a literal). A space named by a
//! string parameter or variable stays as written, and is right only when it names a space that is the same
//! across the material (the engine resolves `"object"` to the material's shader space).

use hir::{BaseType, Body, Callee, Expr, ExprId, InferenceResult, Literal};

/// How a rewritten expression reads in the re-render, around its slot.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SpaceUse {
    /// The RSL matrix the precompute writes into the slot on entry.
    pub matrix: String,
    /// `transform`, `vtransform` or `ntransform`.
    pub function: &'static str,
    /// The operand: a point/vector/normal expression (calls), or the cast's operand(s).
    pub operands: Vec<ExprId>,
    /// `Some("point")`: the operands are wrapped in that cast or constructor (space casts).
    pub wrap: Option<&'static str>,
}

/// The rewrite of `e`, if it is a transform or a space cast through a space that may be `"object"`.
pub fn space_use(body: &Body, info: &InferenceResult, e: ExprId) -> Option<SpaceUse> {
    let name = |s: ExprId| space_name(body, s);
    match &body.exprs[e] {
        Expr::Call { callee: Callee::Builtin { name: f @ ("transform" | "vtransform" | "ntransform"), .. }, args } => {
            let is_string = |a: ExprId| info.type_of(a).0.base == BaseType::String;
            let matrix = match args.len() {
                2 if is_string(args[0]) => {
                    let (to, object) = name(args[0])?;
                    object.then(|| format!("1 / (matrix {to} 1)"))?
                }
                3 if is_string(args[0]) && is_string(args[1]) => {
                    let ((from, a), (to, b)) = (name(args[0])?, name(args[1])?);
                    if !(a || b) {
                        return None;
                    }
                    // The same matrix as the two-argument forms' when one side is "current" (one slot for both).
                    match (from.as_str(), to.as_str()) {
                        ("\"current\"", _) => format!("1 / (matrix {to} 1)"),
                        (_, "\"current\"") => format!("matrix {from} 1"),
                        _ => format!("(matrix {from} 1) / (matrix {to} 1)"),
                    }
                }
                _ => return None,
            };
            Some(SpaceUse { matrix, function: f, operands: vec![*args.last()?], wrap: None })
        }
        Expr::Cast { to, space: Some(s), expr, .. } => {
            let (space, object) = name(*s)?;
            let (function, wrap) = triple_form(to.base)?;
            object.then(|| SpaceUse {
                matrix: format!("matrix {space} 1"),
                function,
                operands: vec![*expr],
                wrap: Some(wrap),
            })
        }
        Expr::Construct { to, space: Some(s), args } => {
            let (space, object) = name(*s)?;
            let (function, wrap) = triple_form(*to)?;
            object.then(|| SpaceUse {
                matrix: format!("matrix {space} 1"),
                function,
                operands: args.to_vec(),
                wrap: Some(wrap),
            })
        }
        _ => None,
    }
}

fn triple_form(base: BaseType) -> Option<(&'static str, &'static str)> {
    Some(match base {
        BaseType::Point => ("transform", "point"),
        BaseType::Vector => ("vtransform", "vector"),
        BaseType::Normal => ("ntransform", "normal"),
        _ => return None,
    })
}

/// A space argument written as a literal, as RSL text, and whether it is `"object"`.
fn space_name(body: &Body, s: ExprId) -> Option<(String, bool)> {
    match &body.exprs[s] {
        Expr::Literal(Literal::String(name)) => Some((format!("{name:?}"), name == "object")),
        Expr::Cast { expr, implicit: true, .. } => space_name(body, *expr),
        _ => None,
    }
}

impl SpaceUse {
    /// The re-render's text: `transform(SLOT, operand)` (operands printed by `print`).
    pub fn rerender_text(&self, slot: &str, mut print: impl FnMut(ExprId) -> String) -> String {
        let operands: Vec<String> = self.operands.iter().map(|&o| print(o)).collect();
        let operand = match self.wrap {
            Some(ty) => format!("{ty} ({})", operands.join(", ")),
            None => operands.join(", "),
        };
        format!("{}({slot}, {operand})", self.function)
    }
}
