//! `shadow()` and `environment()`: the lookups whose coordinates are points or directions in "current" space,
//! taken to world space as the interpreter does (`runtime/interp/src/builtins/texture.rs`, `environment`), then
//! the prelude's ports of `TextureMap::shadow` and `TextureMap::environment` (`prelude/texture.wgsl`).
//!
//! - **Four corners** `shadow(name, P1, P2, P3, P4, …)`: the corners as given.
//! - **One point** `shadow(name, P, …)`: corners `P + (∂P/∂x·a + ∂P/∂y·b)` from the screen differences, in the
//!   interpreter's order of operations. A uniform point has a point footprint; a varying one in a light goes
//!   through the texture capture mode (`emit/texture.rs`), one capture site for (x, y) and one for (z, 0);
//!   varying in the surface is refused, as for `texture()`.
//! - `shadow("raytrace", …)` traces rays: refused with the wording of the refused built-ins, so that a guard
//!   (`raytraceshadows`) that switches it off is assumed (`consts.rs`).
//! - Map names as for `texture()` (`Emitter::map_operand`); the run time checks what only the map knows (error
//!   bits 32: not a shadow map; 64: a cube-face environment map).

use hir::{BaseType, ExprId};

use super::Emitter;
use super::texture::CORNERS;
use crate::At;
use crate::types::zero;

/// Which of the two lookups.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Kind {
    Shadow,
    Environment,
}

impl Kind {
    fn name(self) -> &'static str {
        match self {
            Kind::Shadow => "shadow",
            Kind::Environment => "environment",
        }
    }
}

impl Emitter<'_, '_> {
    pub fn shadow(&mut self, e: ExprId, overload: usize, args: &[ExprId]) -> String {
        self.world_lookup(Kind::Shadow, e, overload, args)
    }

    pub fn environment(&mut self, e: ExprId, overload: usize, args: &[ExprId]) -> String {
        self.world_lookup(Kind::Environment, e, overload, args)
    }

    fn world_lookup(&mut self, kind: Kind, e: ExprId, overload: usize, args: &[ExprId]) -> String {
        let ty = self.ty(e);
        let function = kind.name();
        let refuse = |em: &mut Self, at: ExprId, why: String| {
            em.unsupported(At::Expr(at), format!("`{function}` on the GPU: {why}"));
            zero(em.ty(e))
        };
        let raytrace = crate::consts::Fold::new(self.typed(), &self.info().consts)
            .candidates(args[0])
            .is_some_and(|names| names.iter().any(|n| n == "raytrace"));
        if kind == Kind::Shadow && raytrace {
            self.unsupported(
                At::Expr(e),
                "`shadow` cannot run on the GPU: the map \"raytrace\" traces shadow rays, which a GPU re-render \
                 cannot do",
            );
            return zero(ty);
        }
        let first = if overload == 0 { 2 } else { 5 };
        let Some((map, channel)) = self.map_operand(function, args[0]) else { return zero(ty) };
        if kind == Kind::Shadow && channel != "0u" {
            // TextureMap::shadow: a shadow map has one depth channel.
            self.line(&format!("if ({channel} != 0u) {{"));
            self.line("    rsl_err |= 256u;");
            self.line("}");
        }
        let v = self.operands_after_map(args);
        let Some((bw, fsb)) = self.lookup_options(args, &v, first, function) else { return zero(ty) };
        // Points go to world space with the "world" space's from-current matrix; directions without translation.
        let (_, to_world) = self.space("world");
        let world = |x: &str| match kind {
            Kind::Shadow => format!("rsl_xform_point({to_world}, {x})"),
            Kind::Environment => format!("rsl_xform_vector({to_world}, {x})"),
        };
        let nout = if ty.base == BaseType::Float { 1 } else { 3 };
        let lookup = |corners: &[String]| -> String {
            let c: Vec<String> = corners.iter().map(|c| world(c)).collect();
            match kind {
                Kind::Shadow => {
                    let value = format!("rsl_shadow({map}, {}, {bw}, {fsb})", c.join(", "));
                    if nout == 1 { value } else { format!("vec3f({value})") }
                }
                Kind::Environment => {
                    let pick = if nout == 1 { ".x" } else { "" };
                    format!("rsl_environment({map}, {channel}, {nout}u, {}, {bw}, {fsb}.x){pick}", c.join(", "))
                }
            }
        };
        if overload == 1 {
            let corners: Vec<String> = (1..5).map(|k| self.bind(v[k].clone())).collect();
            return lookup(&corners);
        }
        let x = self.bind(v[1].clone());
        if !self.varying(args[1]) {
            return lookup(&[x.clone(), x.clone(), x.clone(), x]);
        }
        if self.me == 0 {
            return refuse(
                self,
                e,
                format!(
                    "a one-point lookup with a varying {} in the surface needs it at the neighbouring pixels \
                     (screen-space differences), which the GPU path computes only in lights",
                    if kind == Kind::Shadow { "point" } else { "direction" }
                ),
            );
        }
        let coords = [format!("{x}.xy"), format!("vec2f({x}.z, 0.0f)")];
        let (r, d) = self.begin_capture(ty, &coords);
        let (dx, dy) = (format!("{r}_dx"), format!("{r}_dy"));
        self.line(&format!("let {dx} = vec3f({}, {}.x);", d[0].0, d[1].0));
        self.line(&format!("let {dy} = vec3f({}, {}.x);", d[0].1, d[1].1));
        let corners: Vec<String> =
            CORNERS.iter().map(|(a, b)| format!("rsl_corner3({x}, {dx}, {dy}, {a}, {b})")).collect();
        self.line(&format!("{r} = {};", lookup(&corners)));
        self.end_capture();
        r
    }
}
