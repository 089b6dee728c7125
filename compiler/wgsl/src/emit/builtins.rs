//! The built-in library in WGSL: each call becomes a prelude call (`rsl_*`, ports of `runtime/shadeops`) with
//! the interpreter's argument conventions (`runtime/interp/src/builtins`), or a refusal with its reason.
//! Names that select behavior (spaces, color spaces, spline bases, options) must be compile-time constants;
//! `match`, `concat` and `format` of constants are folded (`consts.rs`), `printf` generates nothing.

use hir::{BaseType, ExprId, Type};

use super::Emitter;
use super::expr::color_space;
use crate::At;
use crate::consts::Fold;
use crate::types::{float_lit, is_triple, zero};

/// Built-ins refused by name, with the reason.
fn refusal(name: &str) -> Option<&'static str> {
    Some(match name {
        "trace" | "transmission" | "occlusion" | "indirectdiffuse" | "rayinfo" => {
            "it traces rays, which a GPU re-render cannot do"
        }
        "caustic" | "photonmap" | "texture3d" | "bake3d" => "it reads or writes photon maps or point clouds",
        "getshader" | "getshaders" | "getlights" | "resize" | "push" => "it is RSL 2.0, which is out of scope",
        "format" | "match" => {
            "it processes strings that are not known when the shader is compiled (strings exist on the GPU only \
             as compile-time constants)"
        }
        "concat" => "it concatenates strings that are not known when the shader is compiled",
        "textureinfo" | "bump" => {
            "only `texture()`, `shadow()` and `environment()` lookups are in the GPU path yet (bump maps and \
             `textureinfo` are not)"
        }
        "attribute" | "option" | "rendererinfo" | "shadername" => {
            "it queries the renderer, which the GPU executor does not answer (the specializer caches such values)"
        }
        "depth" => "it needs the renderer's clipping planes, which the GPU executor does not have",
        "random" => "its sequence (per pixel and call site) is not reproduced on the GPU yet",
        _ => return None,
    })
}

impl Emitter<'_, '_> {
    pub fn builtin(&mut self, e: ExprId, name: &'static str, overload: usize, args: &[ExprId]) -> String {
        if matches!(name, "concat" | "format")
            && let Some(s) = self.const_str(e)
        {
            return format!("{}u", self.sh.intern(&s));
        }
        if name == "match"
            && let Some(x) = Fold::new(self.typed(), &self.info().consts).float(e)
        {
            return float_lit(x);
        }
        if name == "printf" {
            return self.printf(args);
        }
        if let Some(why) = refusal(name) {
            self.unsupported(At::Expr(e), format!("`{name}` cannot run on the GPU: {why}"));
            return zero(self.ty(e));
        }
        if matches!(name, "texture" | "shadow" | "environment") {
            if !self.sh.texture_lookups {
                self.unsupported(
                    At::Expr(e),
                    format!("`{name}` cannot run on the GPU: texture lookups are turned off (`RELIT_GPU_TEXTURES=0`)"),
                );
                return zero(self.ty(e));
            }
            return match name {
                "texture" => self.texture(e, overload, args),
                "shadow" => self.shadow(e, overload, args),
                _ => self.environment(e, overload, args),
            };
        }
        if matches!(name, "Du" | "Dv" | "Deriv" | "area" | "calculatenormal") {
            return self.derivative(e, name, args);
        }
        if name == "filterstep" {
            return self.filterstep(e, args);
        }
        if name == "spline" {
            return self.spline(e, overload, args);
        }
        if name == "arraylength" {
            let n = self.array_len(args[0]);
            return float_lit(n as f32);
        }
        if matches!(name, "transform" | "vtransform" | "ntransform") {
            return self.transform(e, name, overload, args);
        }
        if name == "ctransform" {
            return self.ctransform(e, overload, args);
        }
        let v = self.operands(args);
        let tys: Vec<Type> = args.iter().map(|a| self.ty(*a)).collect();
        let triple = |i: usize| tys.get(i).is_some_and(|t| is_triple(t.base));
        let float_ret = self.ty(e).base == BaseType::Float;
        let a = |i: usize| v[i].as_str();
        match name {
            "radians" | "degrees" | "pow" | "inversesqrt" | "mod" | "sign" | "round" | "erf" | "erfc" | "step"
            | "smoothstep" | "length" | "normalize" | "distance" | "ptlined" | "reflect" | "refract"
            | "determinant" | "translate" | "scale" => format!("rsl_{name}({})", v.join(", ")),
            // The prelude's own transcendental functions: GPU built-ins are too loose (prelude/transcendental.wgsl).
            "sin" | "cos" | "tan" | "asin" | "acos" | "exp" => format!("rsl_{name}({})", a(0)),
            "sqrt" | "floor" | "ceil" | "abs" => format!("{name}({})", a(0)),
            "atan" if v.len() == 1 => format!("rsl_atan({})", a(0)),
            "atan" => format!("rsl_atan2({}, {})", a(0), a(1)),
            "log" if v.len() == 1 => format!("rsl_log({})", a(0)),
            "log" => format!("rsl_log_base({}, {})", a(0), a(1)),
            "min" | "max" => {
                let f = if triple(0) { format!("rsl_{name}3") } else { format!("rsl_{name}") };
                let mut acc = v[0].clone();
                for x in &v[1..] {
                    acc = format!("{f}({acc}, {x})");
                }
                acc
            }
            "clamp" if triple(0) => format!("rsl_clamp3({})", v.join(", ")),
            "clamp" => format!("rsl_clamp({})", v.join(", ")),
            "mix" if !triple(0) && tys[0].base != BaseType::Color => format!("rsl_mix({})", v.join(", ")),
            "mix" if tys[2].base == BaseType::Float => format!("rsl_mix3({})", v.join(", ")),
            "mix" => format!("rsl_mix3c({})", v.join(", ")),
            "noise" | "pnoise" | "cellnoise" => self.noise(name, &v, &tys, float_ret),
            "xcomp" => format!("({}).x", a(0)),
            "ycomp" => format!("({}).y", a(0)),
            "zcomp" => format!("({}).z", a(0)),
            "setxcomp" | "setycomp" | "setzcomp" => {
                let place = self.place(args[0]);
                let c = &name[3..4];
                self.line(&format!("{place}.{c} = {};", a(1)));
                zero(Type::VOID)
            }
            "faceforward" if v.len() == 2 => {
                let ng = self.global("Ng");
                format!("rsl_faceforward({}, {}, {ng})", a(0), a(1))
            }
            "faceforward" => format!("rsl_faceforward({})", v.join(", ")),
            "fresnel" => {
                let fr = self.bind(format!("rsl_fresnel({}, {}, {})", a(0), a(1), a(2)));
                let fields = [(3, "kr"), (4, "kt"), (5, "r"), (6, "t")];
                for (i, field) in fields.iter().filter(|(i, _)| *i < args.len()) {
                    let place = self.place(args[*i]);
                    self.line(&format!("{place} = {fr}.{field};"));
                }
                zero(Type::VOID)
            }
            "rotate" if overload == 0 => format!("rsl_rotate_point({})", v.join(", ")),
            "rotate" => format!("rsl_rotate({})", v.join(", ")),
            "comp" if tys[0].base == BaseType::Matrix => {
                format!("{}[rsl_comp_index({}, 4u)][rsl_comp_index({}, 4u)]", a(0), a(1), a(2))
            }
            "comp" => format!("{}[rsl_comp_index({}, 3u)]", a(0), a(1)),
            "setcomp" => {
                let place = self.place(args[0]);
                if tys[0].base == BaseType::Matrix {
                    let (r, c) = (self.bind(v[1].clone()), self.bind(v[2].clone()));
                    self.line(&format!("{place}[rsl_comp_index({r}, 4u)][rsl_comp_index({c}, 4u)] = {};", a(3)));
                } else {
                    self.line(&format!("{place}[rsl_comp_index({}, 3u)] = {};", a(1), a(2)));
                }
                zero(Type::VOID)
            }
            "specularbrdf" => format!("vec3f(rsl_specularbrdf({}))", v.join(", ")),
            "raylevel" | "isshadowray" | "isindirectray" => "0.0f".into(),
            _ => {
                self.unsupported(At::Expr(e), format!("the built-in `{name}` has no WGSL translation"));
                zero(self.ty(e))
            }
        }
    }

    /// `printf` does not change the image: nothing is generated but the arguments' effects (`i++`, calls of
    /// user functions), in order. The CPU path prints.
    fn printf(&mut self, args: &[ExprId]) -> String {
        let body = &self.typed().body;
        for &a in args {
            if !crate::consts::pure(body, a) {
                let _ = self.expr(a);
            }
        }
        zero(Type::VOID)
    }

    fn noise(&mut self, name: &str, v: &[String], tys: &[Type], float_ret: bool) -> String {
        let t = |i: usize| is_triple(tys[i].base);
        let vec = |parts: Vec<String>| {
            let mut p = parts;
            while p.len() < 4 {
                p.push("0.0f".into());
            }
            format!("vec4f({})", p.join(", "))
        };
        let xyz = |s: &String| vec![format!("({s}).x"), format!("({s}).y"), format!("({s}).z")];
        // (dimensions, coordinates, periods)
        let (dims, x, per): (u32, String, Vec<String>) = match (name, v.len()) {
            ("pnoise", 2) if !t(0) => (1, vec(vec![v[0].clone()]), vec![v[1].clone()]),
            ("pnoise", 4) if !t(0) => (2, vec(vec![v[0].clone(), v[1].clone()]), vec![v[2].clone(), v[3].clone()]),
            ("pnoise", 2) => (3, vec(xyz(&v[0])), xyz(&v[1])),
            ("pnoise", _) => {
                let mut p = xyz(&v[0]);
                p.push(v[1].clone());
                let mut q = xyz(&v[2]);
                q.push(v[3].clone());
                (4, vec(p), q)
            }
            (_, 1) if !t(0) => (1, vec(vec![v[0].clone()]), vec![]),
            (_, 2) if !t(0) => (2, vec(vec![v[0].clone(), v[1].clone()]), vec![]),
            (_, 1) => (3, vec(xyz(&v[0])), vec![]),
            _ => {
                let mut p = xyz(&v[0]);
                p.push(v[1].clone());
                (4, vec(p), vec![])
            }
        };
        let x = self.bind(x);
        if name == "cellnoise" {
            return if float_ret {
                format!("rsl_cell_n({dims}u, {x}, 16u)")
            } else {
                format!("rsl_vcell_n({dims}u, {x})")
            };
        }
        let mut periods: Vec<String> = per.iter().map(|p| format!("rsl_period({p})")).collect();
        while periods.len() < 4 {
            periods.push("0u".into());
        }
        let per = format!("vec4<u32>({})", periods.join(", "));
        if float_ret {
            format!("rsl_noise_n({dims}u, {x}, {per}, 0u)")
        } else {
            format!("rsl_vnoise_n({dims}u, {x}, {per})")
        }
    }

    /// Derivatives need the values at neighbouring points: only those of uniform values (zero) run here.
    fn derivative(&mut self, e: ExprId, name: &str, args: &[ExprId]) -> String {
        let uniform = match name {
            // A uniform numerator or denominator makes Deriv zero.
            "Deriv" => !self.varying(args[0]) || !self.varying(args[1]),
            _ => !self.varying(args[0]),
        };
        if !uniform {
            self.unsupported(
                At::Expr(e),
                format!("`{name}` of a varying value needs the values at neighbouring shading points, which a per-point GPU kernel does not have"),
            );
            return zero(self.ty(e));
        }
        let _ = self.operands(args);
        zero(self.ty(e))
    }

    /// `filterstep(edge, s1 [, s2] [, "width", w] [, "filter", "box"])`.
    fn filterstep(&mut self, e: ExprId, args: &[ExprId]) -> String {
        let two = args.len() >= 3 && self.ty(args[2]) == Type::FLOAT;
        let first_pair = if two { 3 } else { 2 };
        let mut width: Option<ExprId> = None;
        let mut i = first_pair;
        while i + 1 < args.len() {
            match self.const_str(args[i]).as_deref() {
                Some("width") => width = Some(args[i + 1]),
                Some("filter") if self.const_str(args[i + 1]).as_deref() == Some("box") => {}
                Some("filter") => {
                    self.unsupported(
                        At::Expr(args[i + 1]),
                        "filterstep: only the \"box\" filter exists (as on the CPU)",
                    );
                }
                _ => self.unsupported(At::Expr(args[i]), "filterstep: unknown or non-constant option name"),
            }
            i += 2;
        }
        if !two && self.varying(args[1]) {
            self.unsupported(
                At::Expr(e),
                "`filterstep` without a second value filters over the change of its argument across the shading element, which needs neighbouring points",
            );
            return "0.0f".into();
        }
        let mut list = vec![args[0], args[1]];
        if two {
            list.push(args[2]);
        }
        list.extend(width);
        let v = self.operands(&list);
        let w = if width.is_some() { v[v.len() - 1].clone() } else { "1.0f".into() };
        if two {
            format!("rsl_filterstep_w2({}, {}, {}, {w})", v[0], v[1], v[2])
        } else {
            format!("rsl_filterstep_width({}, {}, 0.0f * {w})", v[0], v[1])
        }
    }

    /// `spline([basis,] x, k1, k2, …)` and the array forms.
    fn spline(&mut self, e: ExprId, overload: usize, args: &[ExprId]) -> String {
        let named = (5..10).contains(&overload) || (15..20).contains(&overload);
        let array = overload >= 10;
        let x_at = usize::from(named);
        let basis = if named {
            match self.const_str(args[0]).as_deref().and_then(basis_id) {
                Some(b) => b,
                None => {
                    self.unsupported(
                        At::Expr(args[0]),
                        "spline: the basis must be a known name when the shader is compiled",
                    );
                    return zero(self.ty(e));
                }
            }
        } else {
            (0, 1)
        };
        let v = self.operands(args);
        let knots: Vec<String> = v[x_at + 1..].to_vec();
        let count = if array { self.array_len(args[x_at + 1]) } else { knots.len() as u32 };
        let step = basis.1;
        if count < 4 || (count - 4) % step != 0 {
            self.unsupported(
                At::Expr(e),
                format!("spline: {count} knots do not fit the basis (the interpreter refuses them)"),
            );
            return zero(self.ty(e));
        }
        let segments = (count - 4) / step + 1;
        let ty = self.ty(e);
        let elem = if ty.base == BaseType::Float { "f32" } else { "vec3f" };
        let kn = self.fresh();
        if array {
            self.line(&format!("var {kn} = {};", knots[0]));
        } else {
            self.line(&format!("var {kn} = array<{elem}, {count}>({});", knots.join(", ")));
        }
        let sw = self.bind(format!("rsl_spline_w({}u, {}, {segments}u, {step}u)", basis.0, v[x_at]));
        format!(
            "({sw}.w.x * {kn}[{sw}.first] + {sw}.w.y * {kn}[{sw}.first + 1u] + {sw}.w.z * {kn}[{sw}.first + 2u] + {sw}.w.w * {kn}[{sw}.first + 3u])"
        )
    }

    /// `transform`, `vtransform`, `ntransform` in their four forms, with the interpreter's matrices.
    fn transform(&mut self, e: ExprId, name: &str, overload: usize, args: &[ExprId]) -> String {
        let form = overload % 4;
        let kind = match name {
            "vtransform" => 1,
            "ntransform" => 2,
            _ => overload / 4,
        };
        let names: Vec<Option<smol_str::SmolStr>> = args.iter().map(|a| self.const_str(*a)).collect();
        let need = |i: usize| names.get(i).cloned().flatten();
        let v = self.operands(args);
        let spaces = match form {
            0 => vec![need(0)],
            1 => vec![need(0), need(1)],
            3 => vec![need(0)],
            _ => vec![],
        };
        if spaces.iter().any(Option::is_none) {
            self.unsupported(
                At::Expr(e),
                format!("{name}: the coordinate-system names must be known when the shader is compiled"),
            );
            return zero(self.ty(e));
        }
        let s: Vec<(String, String)> = spaces.iter().map(|n| self.space(n.as_deref().unwrap_or("current"))).collect();
        let x = v[v.len() - 1].clone();
        let m = match (form, kind) {
            (0, 2) => s[0].0.clone(),
            (0, _) => s[0].1.clone(),
            (1, 2) => format!("rsl_mmul({}, {})", s[1].0, s[0].1),
            (1, _) => format!("rsl_mmul({}, {})", s[0].0, s[1].1),
            (2, 2) => format!("rsl_inverse({})", v[0]),
            (2, _) => v[0].clone(),
            (_, 2) => format!("rsl_inverse(rsl_mmul({}, {}))", s[0].0, v[1]),
            _ => format!("rsl_mmul({}, {})", s[0].0, v[1]),
        };
        match kind {
            0 => format!("rsl_xform_point({m}, {x})"),
            1 => format!("rsl_xform_vector({m}, {x})"),
            _ => format!("rsl_xform_normal_inv({m}, {x})"),
        }
    }

    fn ctransform(&mut self, e: ExprId, overload: usize, args: &[ExprId]) -> String {
        let (from, to, c) = if overload == 0 { (None, args[0], args[1]) } else { (Some(args[0]), args[1], args[2]) };
        let from_id = match from {
            None => Some(0),
            Some(f) => self.const_str(f).as_deref().and_then(color_space),
        };
        let to_id = self.const_str(to).as_deref().and_then(color_space);
        let v = self.operands(args);
        let (Some(f), Some(t)) = (from_id, to_id) else {
            self.unsupported(
                At::Expr(e),
                "ctransform: the color-space names must be known ones when the shader is compiled",
            );
            return zero(self.ty(e));
        };
        let _ = c;
        format!("rsl_ctransform({f}u, {t}u, {})", v[v.len() - 1])
    }
}

/// A spline basis: (prelude id, step).
fn basis_id(name: &str) -> Option<(u32, u32)> {
    Some(match name {
        "catmull-rom" | "catrom" => (0, 1),
        "bspline" | "b-spline" => (1, 1),
        "bezier" => (2, 3),
        "hermite" => (3, 2),
        "linear" => (4, 1),
        "constant" => (5, 1),
        "power" => (6, 4),
        _ => return None,
    })
}
