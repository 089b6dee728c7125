//! Lights, as `runtime/interp/src/eval/lights.rs` runs them. Each light shader is a function `l{k}_run(Ps, Ns,
//! E)` that resets its variables (the interpreter runs a light in a fresh machine), binds its parameters and
//! leaves `Cl`, `Ol`, `L`, whether `illuminate`/`solar` ran (not ambient) and whether it lit the point in its
//! private variables; `rsl_eval_lights(P, N, E)` runs every light when the light-loop point changes. In the
//! surface, `illuminance` is one WGSL loop over the lights whose category matches (known at compile time), with
//! the cone test; `ambient`, `diffuse`, `specular` and `phong` add the lights' terms in the interpreter's order;
//! `lightsource("p", v)` reads parameter `p` of the light the loop is visiting. Each of them skips a light the
//! dispatch's light mask leaves out (`rsl_light_on(k)`, see `module.rs`): the module then computes what it
//! would without that light in the scene.

use hir::{BaseType, ExprId, LightLoopKind, StmtId, Type, VarId};
use smol_str::SmolStr;

use super::{Emitter, ShaderInfo};
use crate::At;
use crate::types::{float_lit, is_triple, zero};

/// The light a `lightsource()` call reads: none outside `illuminance`.
pub(crate) const NO_LIGHT: &str = "0xffffffffu";

impl<'s, 'a> Emitter<'s, 'a> {
    fn lights(&self) -> &'s [ShaderInfo<'a>] {
        &self.infos[1..]
    }

    /// `rsl_eval_lights(p, N, E)` with the surface's current `N` and `E`.
    fn eval_lights(&mut self, p: &str) {
        let n = self.global("N");
        let e = self.global("E");
        self.line(&format!("rsl_eval_lights({p}, {n}, {e});"));
    }

    pub fn illuminance(&mut self, s: StmtId, category: Option<ExprId>, args: &[ExprId], body: StmtId) {
        if self.me != 0 {
            self.unsupported(At::Stmt(s), "`illuminance` outside a surface shader");
            return;
        }
        let v = self.operands(args);
        let v: Vec<String> = v.into_iter().map(|x| self.bind(x)).collect();
        let wanted = match category {
            Some(c) => match self.const_str(c) {
                Some(c) => c,
                None => {
                    self.unsupported(At::Expr(c), "the light category must be known when the shader is compiled");
                    return;
                }
            },
            None => SmolStr::default(),
        };
        self.eval_lights(&v[0]);
        let lights: Vec<usize> = (0..self.lights().len())
            .filter(|&k| category_matches(&light_categories(&self.lights()[k]), &wanted))
            .collect();
        if lights.is_empty() {
            return;
        }
        let cone = (v.len() >= 3).then(|| self.cone(args[2], &v[1], &v[2]));
        let (sl, scl, sol) = (self.named_global("L"), self.named_global("Cl"), self.named_global("Ol"));
        let saved = self.fresh();
        let k = self.fresh();
        self.line(&format!("let {saved} = rsl_cur_light;"));
        self.line(&format!("var {k} = 0u;"));
        self.line("loop {");
        self.indent += 1;
        let ok = self.fresh();
        self.line(&format!("var {ok} = false;"));
        for (i, &light) in lights.iter().enumerate() {
            let info = &self.lights()[light];
            let (l, cl, ol) = (info.global(self.sh, "L"), info.global(self.sh, "Cl"), info.global(self.sh, "Ol"));
            let lit = format!("rsl_light_on({light}u) && {}_g_lit", info.prefix);
            let keyword = if i == 0 { "if" } else { "} else if" };
            self.line(&format!("{keyword} ({k} == {i}u) {{"));
            self.indent += 1;
            let test = match &cone {
                Some(c) => format!("{lit} && {}", c(&format!("(-{l})"))),
                None => lit,
            };
            self.line(&format!("if ({test}) {{"));
            self.line(&format!("    {ok} = true;"));
            self.line(&format!("    rsl_cur_light = {light}u;"));
            for (name, value) in [(&sl, format!("(-{l})")), (&scl, cl), (&sol, ol)] {
                if let Some(name) = name {
                    self.line(&format!("    {name} = {value};"));
                }
            }
            self.line("}");
            self.indent -= 1;
        }
        self.line("}");
        self.line(&format!("if ({ok}) {{"));
        self.block(body);
        self.line("}");
        self.line("continuing {");
        self.line(&format!("    {k} = {k} + 1u;"));
        self.line(&format!("    break if {k} >= {}u;", lights.len()));
        self.line("}");
        self.indent -= 1;
        self.line("}");
        self.line(&format!("rsl_cur_light = {saved};"));
    }

    /// The surface's own variable of a global, if it names it.
    fn named_global(&self, name: &str) -> Option<String> {
        self.info().globals.get(name).map(|&v| self.info().var(v))
    }

    /// A cone test `d within angle of axis`, with the cosine folded when the angle is a constant.
    fn cone(&mut self, angle_expr: ExprId, axis: &str, angle: &str) -> Box<dyn Fn(&str) -> String> {
        let axis = axis.to_string();
        match crate::consts::const_float(self.typed(), angle_expr) {
            Some(a) if a >= std::f32::consts::PI => Box::new(|_| "true".to_string()),
            Some(a) => {
                let c = float_lit(a.cos());
                Box::new(move |d| format!("rsl_in_cone_cos({d}, {axis}, {c})"))
            }
            None => {
                let angle = angle.to_string();
                Box::new(move |d| format!("rsl_in_cone({d}, {axis}, {angle})"))
            }
        }
    }

    /// `illuminate(from [, axis, angle])` and `solar([axis, angle])` in a light.
    pub fn illuminate(&mut self, s: StmtId, kind: LightLoopKind, args: &[ExprId], body: StmtId) {
        if self.me == 0 {
            self.unsupported(At::Stmt(s), format!("`{}` outside a light shader", kind.name()));
            return;
        }
        let v = self.operands(args);
        let v: Vec<String> = v.into_iter().map(|x| self.bind(x)).collect();
        let l_var = self.global("L");
        let prefix = self.info().prefix.clone();
        let (l, lit) = if kind == LightLoopKind::Illuminate {
            let ps = self.global("Ps");
            let l = self.bind(format!("({ps} - {})", v[0]));
            let lit = if v.len() >= 3 { self.cone(args[2], &v[1], &v[2])(&l) } else { "true".to_string() };
            (l, lit)
        } else if v.len() >= 2 {
            (v[0].clone(), "true".to_string())
        } else {
            ("vec3f(0.0f)".to_string(), "true".to_string())
        };
        let lit = self.bind(lit);
        self.line(&format!("{l_var} = {l};"));
        self.line(&format!("{prefix}_g_executed = true;"));
        self.line(&format!("{prefix}_g_lit = {prefix}_g_lit || {lit};"));
        self.line(&format!("if ({lit}) {{"));
        self.block(body);
        self.line("}");
    }

    /// The built-ins that read the lights or another shader.
    pub fn light_builtin(&mut self, e: ExprId, name: &str, args: &[ExprId]) -> String {
        match name {
            "atmosphere" | "incident" | "opposite" => {
                let _ = self.operands(args);
                "0.0f".into()
            }
            "displacement" => {
                self.unsupported(
                    At::Expr(e),
                    "`displacement()` reads the displacement shader's parameters, which the GPU executor does not run",
                );
                "0.0f".into()
            }
            "lightsource" | "surface" => self.message(e, name, args),
            _ if self.me != 0 => {
                self.unsupported(At::Expr(e), format!("`{name}` outside a surface shader"));
                zero(self.ty(e))
            }
            "ambient" => {
                let p = self.global("P");
                self.eval_lights(&p);
                let acc = self.fresh();
                self.line(&format!("var {acc} = vec3f(0.0f);"));
                for k in 0..self.lights().len() {
                    let info = &self.lights()[k];
                    let cl = info.global(self.sh, "Cl");
                    self.line(&format!("if (rsl_light_on({k}u) && !{}_g_executed) {{", info.prefix));
                    self.line(&format!("    {acc} = {acc} + {cl};"));
                    self.line("}");
                }
                acc
            }
            _ => {
                // diffuse(N), specular(N, V, roughness), phong(N, V, size)
                let v = self.operands(args);
                let v: Vec<String> = v.into_iter().map(|x| self.bind(x)).collect();
                let p = self.global("P");
                self.eval_lights(&p);
                let acc = self.fresh();
                self.line(&format!("var {acc} = vec3f(0.0f);"));
                let flag = if name == "diffuse" { "__nondiffuse" } else { "__nonspecular" };
                let cos = float_lit(std::f32::consts::FRAC_PI_2.cos());
                for k in 0..self.lights().len() {
                    let info = &self.lights()[k];
                    let (l, cl) = (info.global(self.sh, "L"), info.global(self.sh, "Cl"));
                    let mut test = format!("rsl_light_on({k}u) && {}_g_lit", info.prefix);
                    if let Some(var) = uniform_float_param(info, flag) {
                        test = format!("{test} && !({} != 0.0f)", info.var(var));
                    }
                    self.line(&format!("if ({test}) {{"));
                    self.indent += 1;
                    let ln = self.fresh();
                    self.line(&format!("let {ln} = rsl_normalize(-{l});"));
                    let n = &v[0];
                    let weight = match name {
                        "diffuse" => format!("rsl_dot({ln}, {n})"),
                        "specular" => format!("rsl_specularbrdf({ln}, {n}, {}, {})", v[1], v[2]),
                        _ => format!("rsl_phong_weight({ln}, {n}, {}, {})", v[1], v[2]),
                    };
                    self.line(&format!("if (rsl_in_cone_cos({ln}, {n}, {cos})) {{"));
                    self.line(&format!("    {acc} = {acc} + {cl} * {weight};"));
                    self.line("}");
                    self.indent -= 1;
                    self.line("}");
                }
                acc
            }
        }
    }

    /// `lightsource("name", v)` in a surface's light loop, `surface("name", v)` in a light: 1 and `v` written
    /// when the other shader has a parameter of that name and shape, else 0.
    fn message(&mut self, e: ExprId, name: &str, args: &[ExprId]) -> String {
        let Some(param) = self.const_str(args[0]) else {
            self.unsupported(
                At::Expr(args[0]),
                format!("`{name}`: the parameter name must be known when the shader is compiled"),
            );
            return "0.0f".into();
        };
        let target_ty = self.ty(args[1]);
        let found = self.fresh();
        self.line(&format!("var {found} = 0.0f;"));
        let sources: Vec<(Option<usize>, String)> = if name == "lightsource" {
            if self.me != 0 {
                self.unsupported(At::Expr(e), "`lightsource` outside a surface shader");
                return "0.0f".into();
            }
            (0..self.lights().len())
                .filter_map(|k| {
                    param_var(&self.lights()[k], &param, target_ty).map(|v| (Some(k), self.lights()[k].var(v)))
                })
                .collect()
        } else {
            if self.me == 0 {
                // A surface reading itself: the interpreter gives surfaces no surface parameters.
                return "0.0f".into();
            }
            param_var(&self.infos[0], &param, target_ty).map(|v| (None, self.infos[0].var(v))).into_iter().collect()
        };
        for (light, var) in sources {
            let place = self.place(args[1]);
            match light {
                Some(k) => self.line(&format!("if (rsl_cur_light == {k}u) {{")),
                None => self.line("{"),
            }
            self.line(&format!("    {place} = {var};"));
            self.line(&format!("    {found} = 1.0f;"));
            self.line("}");
        }
        found
    }
}

/// A parameter of `info` called `name` whose value has the shape of `target` (the interpreter's `same_shape`).
fn param_var(info: &ShaderInfo<'_>, name: &str, target: Type) -> Option<VarId> {
    let body = &info.typed.body;
    body.shader.params.iter().map(|p| p.var).find(|&v| {
        let ty = info.var_type(v);
        body.vars[v].name == name
            && match (ty.array, target.array) {
                (Some(_), Some(_)) => {
                    ty == target
                        || (ty.base == target.base || (is_triple(ty.base) && is_triple(target.base)))
                            && ty.array == target.array
                }
                (None, None) => ty.base == target.base || (is_triple(ty.base) && is_triple(target.base)),
                _ => false,
            }
    })
}

/// `__nondiffuse`/`__nonspecular` as the interpreter reads them: a uniform float parameter.
fn uniform_float_param(info: &ShaderInfo<'_>, name: &str) -> Option<VarId> {
    let body = &info.typed.body;
    body.shader.params.iter().map(|p| p.var).find(|&v| {
        body.vars[v].name == name
            && body.vars[v].ty == Type::FLOAT
            && info.typed.inference.var_details.get(v).copied() != Some(hir::Detail::Varying)
    })
}

/// The categories of a light: its `__category` parameter, known at compile time.
fn light_categories(info: &ShaderInfo<'_>) -> Vec<SmolStr> {
    let body = &info.typed.body;
    let var = body
        .shader
        .params
        .iter()
        .map(|p| p.var)
        .find(|&v| body.vars[v].name == "__category" && body.vars[v].ty.base == BaseType::String);
    match var.and_then(|v| info.consts.strings.get(&v)) {
        Some(c) => c.split(',').map(|s| SmolStr::new(s.trim())).collect(),
        None => Vec::new(),
    }
}

/// `illuminance("name", …)` visits lights whose `__category` lists the name; `"-name"` those that do not.
fn category_matches(categories: &[SmolStr], wanted: &str) -> bool {
    if wanted.is_empty() {
        return true;
    }
    match wanted.strip_prefix('-') {
        Some(not) => !categories.iter().any(|c| c == not),
        None => categories.iter().any(|c| c == wanted),
    }
}
