//! `texture()` lookups (`runtime/interp/src/builtins/texture.rs` over `runtime/texture`): the box filter over
//! summed-area tables in the texture buffer (`prelude/texture.wgsl`), maps named by compile-time strings or by
//! one of a few known strings chosen at run time (`Emitter::map_operand`).
//!
//! - **Four corners** `texture(name, s1, t1, …, s4, t4, …)`: the corners as given.
//! - **One point** `texture(name, s, t, …)`: the interpreter builds the corners from the screen differences of
//!   `s` and `t` over the pixel grid (central differences, one-sided at the batch's edges). Uniform coordinates
//!   have a point footprint. Varying coordinates inside a **light** (the production `studio_spot` computes its
//!   slide coordinates from `Ps`): the light's run function first runs the light body at the four neighbouring
//!   pixels' `P` and `N` in a *capture* mode in which every one-point lookup records its coordinates (and
//!   answers 0), then runs it at the pixel with the captured neighbour values as the differences. The
//!   neighbours are per-point inputs `__nb_left`, `__nb_right`, `__nb_up`, `__nb_down` (index + 1 into the
//!   dispatch's points, 0 for none), the batch grid's neighbours. This is exact when the light-loop point is the
//!   pixel's `P` (checked per point: error bit 16 otherwise) and the neighbour reaches the lookup (a neighbour
//!   that does not, e.g. behind a spot, counts as missing, where the interpreter differences against the
//!   variable's stale value there). Varying one-point coordinates in the **surface** are refused.
//! - Options: `"blur" "sblur" "tblur" "width" "swidth" "twidth" "fill" "samples" "bias"`, `"filter" "box"`
//!   (names compile-time constants; values any float expression, checked per point: error bit 8).

use hir::{BaseType, Expr, ExprId, Type};

use super::Emitter;
use crate::At;
use crate::types::zero;

/// The corner offsets of a one-point footprint, in units of the screen differences (interp's `CORNERS`).
pub(super) const CORNERS: [(&str, &str); 4] =
    [("-0.5f", "-0.5f"), ("0.5f", "-0.5f"), ("0.5f", "0.5f"), ("-0.5f", "0.5f")];

impl Emitter<'_, '_> {
    pub fn texture(&mut self, e: ExprId, overload: usize, args: &[ExprId]) -> String {
        let ty = self.ty(e);
        let nout = if ty.base == BaseType::Float { 1 } else { 3 };
        let refuse = |em: &mut Self, at: ExprId, why: String| {
            em.unsupported(At::Expr(at), format!("`texture` on the GPU: {why}"));
            zero(em.ty(e))
        };
        if overload == 0 {
            return refuse(
                self,
                e,
                "the form without coordinates (reading `s` and `t`) is not in the GPU path yet".into(),
            );
        }
        let ncoord = if overload == 1 { 2 } else { 8 };
        let first = 1 + ncoord;
        let Some((map, channel)) = self.map_operand("texture", args[0]) else { return zero(ty) };
        let v = self.operands_after_map(args);
        let Some((bw, fsb)) = self.lookup_options(args, &v, first, "texture") else { return zero(ty) };
        let pick = if nout == 1 { ".x" } else { "" };
        let lookup = |fp: &str| format!("rsl_texture({map}, {channel}, {nout}u, {fp}, {bw}, {fsb}.x){pick}");
        if overload == 2 {
            let c: Vec<String> = (0..4).map(|k| format!("vec2f({}, {})", v[1 + 2 * k], v[2 + 2 * k])).collect();
            let fp = format!("rsl_tex_corners({})", c.join(", "));
            return lookup(&fp);
        }
        let (s, t) = (self.bind(v[1].clone()), self.bind(v[2].clone()));
        if !self.varying(args[1]) && !self.varying(args[2]) {
            let c = format!("vec2f({s}, {t})");
            return lookup(&format!("rsl_tex_corners({c}, {c}, {c}, {c})"));
        }
        if self.me == 0 {
            return refuse(
                self,
                e,
                "a one-point lookup with varying coordinates in the surface needs the coordinates at the \
                 neighbouring pixels (screen-space differences), which the GPU path computes only in lights"
                    .into(),
            );
        }
        let c = self.bind(format!("vec2f({s}, {t})"));
        let (r, d) = self.begin_capture(ty, std::slice::from_ref(&c));
        let (dx, dy) = &d[0];
        let corners: Vec<String> = CORNERS.iter().map(|(a, b)| format!("{c} + {a} * {dx} + {b} * {dy}")).collect();
        let fp = format!("rsl_tex_corners({})", corners.join(", "));
        self.line(&format!("{r} = {};", lookup(&fp)));
        self.end_capture();
        r
    }

    /// The operands of a lookup after its map (`map_operand`), indexed as `args` (the name's slot empty).
    pub(super) fn operands_after_map(&mut self, args: &[ExprId]) -> Vec<String> {
        let mut v = vec![String::new()];
        v.extend(self.operands(&args[1..]));
        v
    }

    /// The map of a lookup (argument `arg`, evaluated first): its header offset and its first channel as WGSL
    /// expressions. A name known when the shader is compiled is a literal; a name chosen at run time among a
    /// few known strings ([`crate::consts::Fold::candidates`]: `maps[i]` of a known array, a formal called with
    /// such names) is matched against them, the empty name selecting `RSL_NO_MAP` (error bit 128 where a lookup
    /// reaches it, as the CPU stops there). A channel selection `name[k]` gives the first channel, checked as
    /// the CPU checks it (error bit 256). `None` when refused (reported at the argument).
    pub(super) fn map_operand(&mut self, function: &str, arg: ExprId) -> Option<(String, String)> {
        let (name_arg, channel) = match self.typed().body.exprs[arg] {
            Expr::Channel { map, channel } => (map, Some(channel)),
            _ => (arg, None),
        };
        let map = self.map_name(function, name_arg)?;
        let first = match channel {
            None => "0u".to_string(),
            Some(c) => {
                let value = self.expr(c);
                let c = self.bind(value);
                let ok = format!("{c} >= 0.0f && {c} < 65536.0f");
                self.line(&format!("if (!({ok})) {{"));
                self.line("    rsl_err |= 256u;");
                self.line("}");
                self.bind(format!("select(0u, u32({c}), {ok})"))
            }
        };
        Some((map, first))
    }

    /// The header offset of the map named by `arg` (see [`Self::map_operand`]).
    fn map_name(&mut self, function: &str, arg: ExprId) -> Option<String> {
        let refuse = |em: &mut Self, why: &str| {
            em.unsupported(At::Expr(arg), format!("`{function}` on the GPU: {why}"));
            None
        };
        if let Some(name) = self.const_str(arg) {
            if name.is_empty() {
                return refuse(self, "the map name is empty (the CPU path finds no such map)");
            }
            return Some(format!("{}u", self.sh.texture_map(&name)));
        }
        let fold = crate::consts::Fold::new(self.typed(), &self.info().consts);
        let Some(names) = fold.candidates(arg) else {
            return refuse(self, "the map name must be one of a few strings known when the shader is compiled");
        };
        let value = self.expr(arg);
        let id = self.bind(value);
        let m = self.fresh();
        self.line(&format!("var {m} = RSL_NO_MAP;"));
        for name in names.iter().filter(|n| !n.is_empty()) {
            let (k, offset) = (self.sh.intern(name), self.sh.texture_map(name));
            self.line(&format!("if ({id} == {k}u) {{"));
            self.line(&format!("    {m} = {offset}u;"));
            self.line("}");
        }
        Some(m)
    }

    /// The capture protocol of a one-point lookup with varying coordinates in a light (see the module
    /// documentation): each of `coords` (`vec2f` expressions, one capture site each) is recorded at the
    /// neighbouring pixels in capture mode. Emits the result variable (returned, of type `ty`) and opens the
    /// branch that runs at the point itself, in which the returned (∂/∂x, ∂/∂y) of each coordinate pair are
    /// defined; the caller assigns the result there and calls [`Self::end_capture`].
    pub(super) fn begin_capture(&mut self, ty: Type, coords: &[String]) -> (String, Vec<(String, String)>) {
        let first = self.sh.tex_sites * 4;
        self.sh.tex_sites += coords.len() as u32;
        self.sh.tex_lights.insert(self.me);
        let r = self.fresh();
        self.line(&format!("var {r} = {};", zero(ty)));
        self.line("if (rsl_tex_mode != 0u) {");
        for (k, c) in coords.iter().enumerate() {
            let site = first + 4 * k as u32;
            self.line(&format!("    rsl_tex_nb[{site}u + rsl_tex_dir] = {c};"));
            self.line(&format!("    rsl_tex_ok[{site}u + rsl_tex_dir] = true;"));
        }
        self.line("} else {");
        self.indent += 1;
        self.line("if (rsl_tex_bad) {");
        self.line("    rsl_err |= 16u;");
        self.line("}");
        let mut diffs = Vec::with_capacity(coords.len());
        for (k, c) in coords.iter().enumerate() {
            let site = first + 4 * k as u32;
            let (dx, dy) = (format!("{r}_dx{k}"), format!("{r}_dy{k}"));
            self.line(&format!("let {dx} = rsl_tex_diff({site}u, 0u, 1u, {c});"));
            self.line(&format!("let {dy} = rsl_tex_diff({site}u, 2u, 3u, {c});"));
            diffs.push((dx, dy));
        }
        (r, diffs)
    }

    /// Closes the branch [`Self::begin_capture`] opened.
    pub(super) fn end_capture(&mut self) {
        self.indent -= 1;
        self.line("}");
    }

    /// The options of a lookup (`args[first..]`, name-value pairs; `v` the operands as emitted): checked, then
    /// emitted as the `bw` (sblur, tblur, swidth, twidth) and `fsb` (fill, samples, bias) variables whose names
    /// are returned, with the run-time check (error bit 8). `None` when refused (reported at the argument).
    pub(super) fn lookup_options(
        &mut self,
        args: &[ExprId],
        v: &[String],
        first: usize,
        function: &str,
    ) -> Option<(String, String)> {
        let refuse = |em: &mut Self, at: ExprId, why: String| {
            em.unsupported(At::Expr(at), format!("`{function}` on the GPU: {why}"));
        };
        let mut keys = Vec::new();
        let mut i = first;
        while i < args.len() {
            let Some(key) = self.const_str(args[i]) else {
                refuse(self, args[i], "option names must be known when the shader is compiled".into());
                return None;
            };
            if i + 1 >= args.len() {
                refuse(self, args[i], format!("option \"{key}\" has no value"));
                return None;
            }
            match key.as_str() {
                "filter" => match self.const_str(args[i + 1]).as_deref() {
                    Some("box") => {}
                    Some(other) => {
                        refuse(
                            self,
                            args[i + 1],
                            format!("filter \"{other}\" is not in the GPU path (only \"box\", the default)"),
                        );
                        return None;
                    }
                    None => {
                        refuse(self, args[i + 1], "the filter name must be a constant".into());
                        return None;
                    }
                },
                "blur" | "sblur" | "tblur" | "width" | "swidth" | "twidth" | "fill" | "samples" | "bias" => {
                    if self.ty(args[i + 1]).base != BaseType::Float || self.ty(args[i + 1]).array.is_some() {
                        refuse(self, args[i + 1], format!("option \"{key}\" takes a float"));
                        return None;
                    }
                }
                other => {
                    refuse(self, args[i], format!("unknown option \"{other}\""));
                    return None;
                }
            }
            keys.push((key, i + 1));
            i += 2;
        }
        let o = self.fresh();
        let (bw, fsb) = (format!("{o}_bw"), format!("{o}_fsb"));
        self.line(&format!("var {bw} = vec4f(0.0f, 0.0f, 1.0f, 1.0f);"));
        self.line(&format!("var {fsb} = vec3f(0.0f, 16.0f, 0.0f);"));
        for (key, at) in &keys {
            if key == "filter" {
                continue;
            }
            let x = self.bind(v[*at].clone());
            let sets: &[&str] = match key.as_str() {
                "blur" => &["{bw}.x", "{bw}.y"],
                "sblur" => &["{bw}.x"],
                "tblur" => &["{bw}.y"],
                "width" => &["{bw}.z", "{bw}.w"],
                "swidth" => &["{bw}.z"],
                "twidth" => &["{bw}.w"],
                "fill" => &["{fsb}.x"],
                "samples" => &["{fsb}.y"],
                _ => &["{fsb}.z"],
            };
            for s in sets {
                let target = s.replace("{bw}", &bw).replace("{fsb}", &fsb);
                self.line(&format!("{target} = {x};"));
            }
        }
        self.line(&format!("if (!rsl_tex_options_ok({bw}, {fsb})) {{"));
        self.line("    rsl_err |= 8u;");
        self.line("}");
        Some((bw, fsb))
    }
}

/// The capture state and `rsl_tex_diff` (the interpreter's `Grid::screen_diff` over captured values), when
/// the module has one-point lookups in lights.
pub(crate) fn capture_support(sites: u32) -> String {
    let n = (sites * 4).max(4);
    format!(
        "var<private> rsl_tex_mode: u32;\nvar<private> rsl_tex_dir: u32;\nvar<private> rsl_tex_bad: bool;\n\
         var<private> rsl_tex_nb: array<vec2f, {n}>;\nvar<private> rsl_tex_ok: array<bool, {n}>;\n\n\
         fn rsl_tex_diff(base: u32, lo: u32, hi: u32, c: vec2f) -> vec2f {{\n    let a = rsl_tex_ok[base + lo];\n    \
         let b = rsl_tex_ok[base + hi];\n    if (a && b) {{\n        return (rsl_tex_nb[base + hi] - rsl_tex_nb[base + lo]) * 0.5f;\n    }}\n    \
         if (b) {{\n        return rsl_tex_nb[base + hi] - c;\n    }}\n    if (a) {{\n        return c - rsl_tex_nb[base + lo];\n    }}\n    \
         return vec2f(0.0f);\n}}\n\n"
    )
}
