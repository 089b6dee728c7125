//! The proof behind light caching by contribution (issue 5, item 3): whether a surface's `Ci` and `Oi` are affine
//! in its per-light terms, so that the re-render engine may keep each light's contribution per pixel and run only
//! an edited light again. Writing `out(S)` for an output rendered with the set `S` of the scene's lights, the claim
//! is `out(S) = out(∅) + Σ_{k∈S} (out({k}) − out(∅))` in exact arithmetic.
//!
//! The proof is an abstract interpretation of the checked body (user functions analysed at each call with the
//! values of their arguments) over four values (`value.rs`): **free** of the lights, **per-light** (inside an
//! `illuminance` body: a function of the light being visited only), **affine** (a sum over the lights of
//! per-light terms, plus a free value) and **broken** (anything else, with the reason and the place). The rules:
//!
//! - `ambient()`, `diffuse()`, `specular()`, `phong()` are affine when the lights run at free `P`, `N`, `E` with
//!   free arguments; inside a light loop they are a nested loop over the lights, which is refused.
//! - An `illuminance` loop adds per-light terms to its **accumulators**: variables declared outside the body that
//!   the body writes only as `acc += e`, `acc -= e`, `acc = acc + e`, `acc = e + acc`, `acc = acc - e`,
//!   `acc[i] += e` or `acc++`, with `e` and `i` free or per-light and not reading an accumulator, under per-light
//!   control; after the loop an accumulator is its value before the loop plus an affine sum. Every other variable
//!   the body writes (through the functions it calls too) holds, at the head of the body, what a previous light
//!   left, and after the loop what the last light left: both broken. `L`, `Cl`, `Ol` are per-light inside the
//!   body and broken after it. A `break` or `return` out of the loop, reading an accumulator inside it, a nested
//!   light loop, `random()` (its sequence counts the lights before) and derivatives of per-light values
//!   (neighbouring points the light does not reach hold other lights' values) are refused.
//! - Affine values stay affine through `+`, `-`, negation, products and `.`/`^` with a free side, division by a
//!   free value, casts, constructors, array elements at free indices, `comp`/`xcomp`/…/`setcomp`, `mix` with a free
//!   weight (or free ends), `?:` and `if` on free conditions. Any other operation on an affine value is broken,
//!   and so is anything computed or assigned under a condition that is not free (after a `break`, `continue` or
//!   `return` under such a condition too).
//! - A `for` or `while` loop is analysed to a fixed point over these values (each round joins the values at its
//!   head), light loops and light sums inside it included: its condition must be free, and what it carries from
//!   one round to the next stays affine only through the operations above (`c = 0.5 * c + diffuse(Nf)` does,
//!   `c *= c` does not). `gather` (ray tracing) is refused.
//! - The lights see the surface's `P`, `N`, `E` and the parameters they may read with `surface()` (every
//!   parameter unless the scene's lights are known: [`SurfaceReads`]): all must be free wherever the lights run.
//!
//! The verdict is additive iff the final `Ci` and `Oi` are free or affine on every path.

mod exprs;
mod machine;
mod scan;
mod stmts;
mod value;

use hir::{Callee, Expr, ExprId, Literal, StmtId, TypedShader};
use rustc_hash::FxHashSet;
use smol_str::SmolStr;

/// Whether a surface's outputs `Ci` and `Oi` are affine in its per-light terms.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Additivity {
    /// For every set S of the scene's lights, in exact arithmetic: out(S) = out(∅) + Σ_{k∈S} (out({k}) − out(∅)),
    /// for out = Ci and Oi.
    Additive,
    /// Why not: a sentence for diagnostics naming the construct, and the expression or statement of the body
    /// that breaks it.
    NotAdditive { reason: String, expr: Option<ExprId>, stmt: Option<StmtId> },
}

/// Which surface parameters the lights may read with `surface("name", v)`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum SurfaceReads {
    /// Any of them (the lights are not known, or one names the parameter with a string computed at run time).
    Any,
    /// Only these.
    Names(FxHashSet<SmolStr>),
}

impl SurfaceReads {
    /// What the lights `lights` may read: the names of their `surface()` calls, anywhere in their bodies and
    /// functions; `Any` when one is not a string literal.
    pub fn of_lights<'a>(lights: impl IntoIterator<Item = &'a TypedShader>) -> SurfaceReads {
        let mut names = FxHashSet::default();
        for light in lights {
            let body = &light.body;
            for (_, e) in body.exprs.iter() {
                let Expr::Call { callee: Callee::Builtin { name: "surface", .. }, args } = e else { continue };
                match args.first().map(|&a| &body.exprs[a]) {
                    Some(Expr::Literal(Literal::String(s))) => {
                        names.insert(s.clone());
                    }
                    _ => return SurfaceReads::Any,
                }
            }
        }
        SurfaceReads::Names(names)
    }

    pub fn may_read(&self, name: &str) -> bool {
        match self {
            SurfaceReads::Any => true,
            SurfaceReads::Names(names) => names.contains(name),
        }
    }
}

/// Proves (or refutes, conservatively) that light caching by contribution is exact for `shader`, whatever its
/// lights read of it.
pub fn light_additivity(shader: &TypedShader) -> Additivity {
    light_additivity_with(shader, &SurfaceReads::Any)
}

/// The proof for `shader` lit by lights that read only `reads` of its parameters with `surface()`.
pub fn light_additivity_with(shader: &TypedShader, reads: &SurfaceReads) -> Additivity {
    let broken = match machine::Machine::new(&shader.body, reads).outputs() {
        Ok(outputs) => {
            outputs.into_iter().find_map(|(name, value)| value.broken().map(|b| (name, b))).map(|(name, b)| {
                value::Broken { reason: format!("`{name}` is not a sum of per-light terms: {}", b.reason), ..b }
            })
        }
        Err(b) => Some(b),
    };
    match broken {
        None => Additivity::Additive,
        Some(b) => Additivity::NotAdditive { reason: b.reason, expr: b.expr, stmt: b.stmt },
    }
}
