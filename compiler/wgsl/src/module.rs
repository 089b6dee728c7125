//! One module from a surface and its lights: the lights' run functions, the light cache, the surface's run
//! function, and the `main` entry point that reads one point's inputs, shades it and writes its outputs.

use hir::{BaseType, Detail, ShaderKind, Type, TypedShader, VarKind};
use syntax::Severity;

use crate::emit::{Emitter, ShaderInfo, Shared};
use crate::layout::{ShaderRef, SlotKind};
use crate::types::{float_lit, wgsl_type, words, zero};
use crate::{At, Module, Options, Unsupported, WORKGROUP_SIZE};

/// The globals a renderer gives a surface (runtime/render/src/frame.rs); every other global starts at the
/// interpreter's default.
const INPUT_GLOBALS: &[&str] =
    &["P", "N", "Ng", "I", "E", "dPdu", "dPdv", "Cs", "Os", "s", "t", "u", "v", "du", "dv", "Ci", "Oi"];

/// Generates and validates the module for `surface` run with `lights` (in scene order).
pub fn generate(surface: &TypedShader, lights: &[&TypedShader], options: &Options) -> Result<Module, Vec<Unsupported>> {
    let mut problems = Vec::new();
    let mut check = |typed: &TypedShader, kind: ShaderKind| {
        let name = typed.body.shader.name.clone();
        if typed.body.shader.kind != kind {
            problems.push(Unsupported {
                shader: name.clone(),
                at: At::Shader,
                reason: format!("expected a {} shader", kind.name()),
            });
        }
        if let Some(d) = typed.diagnostics.iter().find(|d| d.severity == Severity::Error) {
            problems.push(Unsupported {
                shader: name,
                at: At::Shader,
                reason: format!("the shader has errors: {}", d.message),
            });
        }
    };
    check(surface, ShaderKind::Surface);
    for l in lights {
        check(l, ShaderKind::Light);
    }
    if !problems.is_empty() {
        return Err(problems);
    }
    let bindings = |r: ShaderRef| crate::consts::Bindings {
        strings: options
            .string_params
            .iter()
            .filter(|(s, _, _)| *s == r)
            .map(|(_, n, v)| (n.clone(), v.clone()))
            .collect(),
        arrays: options
            .string_array_params
            .iter()
            .filter(|(s, _, _)| *s == r)
            .map(|(_, n, v)| (n.clone(), v.clone()))
            .collect(),
        floats: options.float_params.iter().filter(|(s, _, _)| *s == r).map(|(_, n, v)| (n.clone(), *v)).collect(),
    };
    let mut infos = vec![ShaderInfo::new(surface, ShaderRef::Surface, &bindings(ShaderRef::Surface))];
    for (k, l) in lights.iter().enumerate() {
        infos.push(ShaderInfo::new(l, ShaderRef::Light(k), &bindings(ShaderRef::Light(k))));
    }
    let mut sh = Shared::new();
    sh.texture_lookups = options.texture_lookups;
    for k in 1..infos.len() {
        emit_shader(&mut sh, &infos, k);
    }
    emit_eval_lights(&mut sh, &infos);
    emit_shader(&mut sh, &infos, 0);
    let entry = emit_entry(&mut sh, &infos);
    emit_light_mask(&mut sh, infos.len() - 1);
    if !sh.tex_lights.is_empty() {
        emit_capture_wrappers(&mut sh, &infos);
    }
    if !sh.unsupported.is_empty() {
        return Err(sh.unsupported);
    }
    let mut source = crate::prelude::text();
    source.push_str(
        "\n// ---- shader variables ----------------------------------------------------------------------\n\n",
    );
    source.push_str(
        "var<private> rsl_lights_valid: bool;\nvar<private> rsl_lights_at: vec3f;\nvar<private> rsl_cur_light: u32;\n",
    );
    for (name, ty) in &sh.privates {
        source.push_str(&format!("var<private> {name}: {ty};\n"));
    }
    if !sh.tex_lights.is_empty() {
        source.push_str(&crate::emit::capture_support(sh.tex_sites));
    }
    source.push_str(
        "\n// ---- shader functions ----------------------------------------------------------------------\n\n",
    );
    source.push_str(&sh.fns);
    source.push_str(&entry);
    if let Err(e) = crate::validate(&source) {
        return Err(vec![Unsupported {
            shader: surface.body.shader.name.clone(),
            at: At::Shader,
            reason: format!("internal error: the generated WGSL does not validate:\n{e}"),
        }]);
    }
    Ok(Module { source, layout: sh.layout, strings: sh.strings, textures: sh.textures, assumed: sh.assumed })
}

/// The user functions of shader `me` and its run function (`s_run()` or `l{k}_run(ps, ns, e)`).
fn emit_shader(sh: &mut Shared, infos: &[ShaderInfo<'_>], me: usize) {
    let info = &infos[me];
    let body = &info.typed.body;
    for (id, v) in body.vars.iter() {
        if v.kind == VarKind::Constant {
            continue;
        }
        if let Some(ty) = wgsl_type(info.var_type(id)) {
            sh.private(&info.var(id), &ty);
        }
    }
    // User functions are emitted at their first call (`Emitter::user_call`).
    let mut em = Emitter::new(sh, infos, me);
    em.buf.clear();
    em.indent = 1;
    let is_light = me != 0;
    if is_light {
        let prefix = &info.prefix;
        em.line("// A fresh machine: every variable back to its zero value.");
        for (id, v) in body.vars.iter() {
            if v.kind == VarKind::Constant {
                continue;
            }
            let ty = info.var_type(id);
            if wgsl_type(ty).is_some() {
                em.line(&format!("{} = {};", info.var(id), zero(ty)));
            }
        }
        em.line(&format!("{prefix}_g_executed = false;"));
        em.line(&format!("{prefix}_g_lit = false;"));
        em.sh.private(&format!("{prefix}_g_executed"), "bool");
        em.sh.private(&format!("{prefix}_g_lit"), "bool");
        let origin = {
            let (to, _) = em.space("shader");
            format!("rsl_xform_point({to}, vec3f(0.0f))")
        };
        for (name, value) in [
            ("Ps", "ps".to_string()),
            ("Ns", "ns".to_string()),
            ("N", "ns".to_string()),
            ("E", "e".to_string()),
            ("P", origin),
            ("Cl", "vec3f(0.0f)".to_string()),
            ("Ol", "vec3f(1.0f)".to_string()),
            ("L", "vec3f(0.0f)".to_string()),
        ] {
            let var = em.global(name);
            em.line(&format!("{var} = {value};"));
        }
        for (name, &v) in &info.globals {
            if !matches!(name.as_str(), "Ps" | "Ns" | "N" | "E" | "P" | "Cl" | "Ol" | "L") {
                em.line(&format!("{} = {};", info.var(v), default_global(name, body.vars[v].ty)));
            }
        }
    }
    bind_params(&mut em, info);
    em.stmt(body.shader.body);
    let text = std::mem::take(&mut em.buf);
    let header = if is_light {
        // With one-point lookups, `_run` (emit_capture_wrappers) runs this at the neighbours first.
        let suffix = if em.sh.tex_lights.contains(&me) { "body" } else { "run" };
        format!("fn {}_{suffix}(ps: vec3f, ns: vec3f, e: vec3f) {{\n", info.prefix)
    } else {
        "fn s_run() {\n".to_string()
    };
    em.sh.fns.push_str(&format!(
        "// The {} shader `{}`.\n{header}{text}}}\n\n",
        if is_light { "light" } else { "surface" },
        info.name()
    ));
}

/// Parameters: the bound value when the flag says so, else the default, in declaration order.
fn bind_params(em: &mut Emitter<'_, '_>, info: &ShaderInfo<'_>) {
    let body = &info.typed.body;
    for p in &body.shader.params {
        let var = &body.vars[p.var];
        let name = info.var(p.var);
        let ty = info.var_type(p.var);
        let default = |em: &mut Emitter<'_, '_>| match p.default {
            Some(d) => {
                let v = em.expr(d);
                em.line(&format!("{name} = {v};"));
            }
            None => em.line(&format!("{name} = {};", zero(ty))),
        };
        if ty.base == BaseType::String {
            match (info.consts.strings.get(&p.var), info.consts.arrays.get(&p.var)) {
                (Some(s), _) => {
                    let id = em.sh.intern(s);
                    em.line(&format!("{name} = {id}u;"));
                }
                (None, Some(items)) if wgsl_type(ty).is_some() => {
                    let ids: Vec<String> = items.iter().map(|s| format!("{}u", em.sh.intern(s))).collect();
                    let wty = wgsl_type(ty).expect("checked");
                    em.line(&format!("{name} = {wty}({});", ids.join(", ")));
                }
                _ => default(em),
            }
            continue;
        }
        if wgsl_type(ty).is_none() {
            em.unsupported(
                At::Shader,
                format!("the parameter `{}` has type {}, which has no fixed size", var.name, var.ty),
            );
            continue;
        }
        let per_point = info.role == ShaderRef::Surface
            && info.typed.inference.var_details.get(p.var).copied() == Some(Detail::Varying);
        let flag = em.sh.layout.add_flag();
        let kind = SlotKind::Param(info.role);
        let read = if per_point {
            let o = em.sh.layout.add_point(kind, &var.name, ty);
            em.sh.layout.point_inputs.last_mut().expect("just added").flag = Some(flag);
            read_value(ty, o, true)
        } else {
            let o = em.sh.layout.add_uniform(kind, &var.name, ty, words(ty));
            em.sh.layout.uniforms.last_mut().expect("just added").flag = Some(flag);
            read_value(ty, o, false)
        };
        em.line(&format!("if (rsl_uni[{flag}u] != 0.0f) {{"));
        em.line(&format!("    {name} = {read};"));
        em.line("} else {");
        em.indent += 1;
        default(em);
        em.indent -= 1;
        em.line("}");
    }
}

/// WGSL reading a value of `ty` at word `o` of the per-point or uniform buffer.
fn read_value(ty: Type, o: u32, per_point: bool) -> String {
    let one = |o: u32| match (ty.base, per_point) {
        (BaseType::Float, true) => format!("rsl_in_f({o}u)"),
        (BaseType::Float, false) => format!("rsl_uni[{o}u]"),
        (BaseType::Matrix, true) => format!("rsl_in_m({o}u)"),
        (BaseType::Matrix, false) => format!("rsl_uni_m({o}u)"),
        (_, true) => format!("rsl_in_v({o}u)"),
        (_, false) => format!("rsl_uni_v({o}u)"),
    };
    match ty.array {
        Some(hir::ArrayLen::Fixed(n)) => {
            let w = words(ty.element());
            let items: Vec<String> = (0..n).map(|k| one(o + k * w)).collect();
            format!("{}({})", wgsl_type(ty).expect("fixed array"), items.join(", "))
        }
        _ => one(o),
    }
}

/// The value of a global the renderer does not give (runtime/interp/src/eval/mod.rs `default_global`).
fn default_global(name: &str, ty: Type) -> String {
    match name {
        "ncomps" => "3.0f".into(),
        "dtime" => "1.0f".into(),
        "Os" | "Oi" | "Ol" | "Cs" => "vec3f(1.0f)".into(),
        _ => zero(ty),
    }
}

/// `rsl_eval_lights`: runs every light when the light-loop point differs from the last one.
fn emit_eval_lights(sh: &mut Shared, infos: &[ShaderInfo<'_>]) {
    let mut f = String::from(
        "// The lights at the light-loop point p (the interpreter keeps them while p does not change).\n\
         fn rsl_eval_lights(p: vec3f, n: vec3f, e: vec3f) {\n    if (rsl_lights_valid && all(p == rsl_lights_at)) {\n        return;\n    }\n",
    );
    for (k, info) in infos[1..].iter().enumerate() {
        f.push_str(&format!("    if (rsl_light_on({k}u)) {{\n        {}_run(p, n, e);\n    }}\n", info.prefix));
    }
    f.push_str("    rsl_lights_at = p;\n    rsl_lights_valid = true;\n}\n\n");
    sh.fns.push_str(&f);
}

/// The light mask, the last uniforms: `rsl_light_on(k)` is false for a light the dispatch leaves out, and every
/// place that visits the lights (`rsl_eval_lights`, `illuminance`, `ambient`, `diffuse`, `specular`, `phong`)
/// then skips it, as if it were not in the scene. All words 0 (what the executor starts with): every light.
fn emit_light_mask(sh: &mut Shared, lights: usize) {
    if lights == 0 {
        return;
    }
    let o = sh.layout.add_uniform(SlotKind::LightMask, "__lights_off", Type::FLOAT, lights as u32);
    sh.fns.push_str(&format!(
        "// Whether light k runs in this dispatch (the light mask: one uniform word per light, 0 = on).\n\
         fn rsl_light_on(k: u32) -> bool {{\n    return rsl_uni[{o}u + k] == 0.0f;\n}}\n\n"
    ));
}

/// The names of the per-point neighbour inputs (index + 1 of the neighbouring pixel, 0 for none).
pub const NEIGHBOUR_INPUTS: [&str; 4] = ["__nb_left", "__nb_right", "__nb_up", "__nb_down"];

/// `l{k}_run` for the lights with one-point texture lookups: the body at the four neighbours' `P` and `N` in
/// capture mode (see `emit/texture.rs`), then at the point itself.
fn emit_capture_wrappers(sh: &mut Shared, infos: &[ShaderInfo<'_>]) {
    let p = sh.layout.point_input("P").filter(|s| s.words == 3).map(|s| s.offset);
    let n = sh.layout.point_input("N").filter(|s| s.words == 3).map(|s| s.offset);
    let nb: Vec<u32> =
        NEIGHBOUR_INPUTS.iter().map(|name| sh.layout.add_point(SlotKind::Global, name, Type::FLOAT)).collect();
    let lights: Vec<usize> = sh.tex_lights.iter().copied().collect();
    for me in lights {
        let prefix = &infos[me].prefix;
        let mut f = format!(
            "// The light `{}` with its one-point lookups' coordinates captured at the neighbouring pixels first.\n\
             fn {prefix}_run(ps: vec3f, ns: vec3f, e: vec3f) {{\n    rsl_tex_ok = array<bool, {}>();\n    rsl_tex_bad = false;\n",
            infos[me].name(),
            (sh.tex_sites * 4).max(4)
        );
        // One call site of the body (a GPU compiler inlines it once): passes 0-3 the neighbours, pass 4 the point.
        match p {
            Some(p) => {
                let nn = match n {
                    Some(n) => format!("rsl_in_v_at({n}u, j)"),
                    None => "ns".to_string(),
                };
                let nbs: Vec<String> = nb.iter().map(|o| format!("{o}u")).collect();
                f.push_str(&format!(
                    "    var nb = array<u32, 4>({});\n    let err = rsl_err;\n    let here = all(ps == rsl_in_v({p}u));\n    \
                     rsl_tex_bad = !here;\n    for (var d = 0u; d < min(5u, rsl_n + 5u); d++) {{\n        var q = ps;\n        var qn = ns;\n        \
                     if (d < 4u) {{\n            let k = rsl_in_f(nb[d]);\n            if (!here || !(k > 0.0f)) {{\n                \
                     continue;\n            }}\n            let j = u32(k) - 1u;\n            q = rsl_in_v_at({p}u, j);\n            \
                     qn = {nn};\n            rsl_tex_mode = 1u;\n            rsl_tex_dir = d;\n        }} else {{\n            \
                     rsl_tex_mode = 0u;\n            rsl_err = err;\n        }}\n        {prefix}_body(q, qn, e);\n    }}\n}}\n\n",
                    nbs.join(", ")
                ));
            }
            None => f.push_str(&format!("    rsl_tex_bad = true;\n    {prefix}_body(ps, ns, e);\n}}\n\n")),
        }

        sh.fns.push_str(&f);
    }
}

/// `main`: one invocation per shading point.
fn emit_entry(sh: &mut Shared, infos: &[ShaderInfo<'_>]) -> String {
    let info = &infos[0];
    let mut em = Emitter::new(sh, infos, 0);
    // Ci and Oi are always outputs, so always inputs too (the interpreter writes back what the renderer gave).
    let ci = em.global("Ci");
    let oi = em.global("Oi");
    let mut globals: Vec<(String, String)> = info.globals.iter().map(|(n, &v)| (n.to_string(), info.var(v))).collect();
    for ((shader, name), var) in &em.sh.synthetic {
        if *shader == ShaderRef::Surface {
            globals.push((name.to_string(), var.clone()));
        }
    }
    globals.sort();
    globals.dedup();
    em.indent = 1;
    em.line("rsl_n = bitcast<u32>(rsl_uni[0]);");
    em.line(&format!("let i = gid.x + gid.y * nwg.x * {WORKGROUP_SIZE}u;"));
    em.line("if (i >= rsl_n) {");
    em.line("    return;");
    em.line("}");
    em.line("rsl_i = i;");
    em.line("rsl_err = 0u;");
    em.line(&format!("rsl_cur_light = {};", crate::emit::NO_LIGHT));
    em.line("rsl_lights_valid = false;");
    for (name, var) in &globals {
        let g = hir::globals::global(ShaderKind::Surface, name);
        let ty = g.map_or(Type::VECTOR, |g| g.ty);
        let value = if INPUT_GLOBALS.contains(&name.as_str()) {
            if g.is_some_and(|g| g.detail == Detail::Uniform) {
                let o = em.sh.layout.add_uniform(SlotKind::Global, name, ty, words(ty));
                read_value(ty, o, false)
            } else {
                let o = em.sh.layout.add_point(SlotKind::Global, name, ty);
                read_value(ty, o, true)
            }
        } else if name == "PI" {
            float_lit(std::f32::consts::PI)
        } else {
            default_global(name, ty)
        };
        em.line(&format!("{var} = {value};"));
    }
    em.line("s_run();");
    let mut outputs: Vec<(String, String, Type)> = vec![("Ci".into(), ci, Type::COLOR), ("Oi".into(), oi, Type::COLOR)];
    for p in &info.typed.body.shader.params {
        let v = &info.typed.body.vars[p.var];
        if v.is_output() && wgsl_type(info.var_type(p.var)).is_some() && v.ty.base != BaseType::String {
            outputs.push((v.name.to_string(), info.var(p.var), info.var_type(p.var)));
        }
    }
    for (name, var, ty) in outputs {
        let o = em.sh.layout.add_output(SlotKind::Param(ShaderRef::Surface), &name, ty);
        if name == "Ci" || name == "Oi" {
            em.sh.layout.outputs.last_mut().expect("just added").kind = SlotKind::Global;
        }
        write_value(&mut em, ty, o, &var);
    }
    let o = em.sh.layout.add_output(SlotKind::Error, "error", Type::FLOAT);
    em.line(&format!("rsl_out_f({o}u, f32(rsl_err));"));
    format!(
        "@compute @workgroup_size({WORKGROUP_SIZE})\nfn main(@builtin(global_invocation_id) gid: vec3u, @builtin(num_workgroups) nwg: vec3u) {{\n{}}}\n",
        em.buf
    )
}

fn write_value(em: &mut Emitter<'_, '_>, ty: Type, o: u32, var: &str) {
    let one = |o: u32, x: &str| match ty.base {
        BaseType::Float => format!("rsl_out_f({o}u, {x});"),
        BaseType::Matrix => format!("rsl_out_m({o}u, {x});"),
        _ => format!("rsl_out_v({o}u, {x});"),
    };
    match ty.array {
        Some(hir::ArrayLen::Fixed(n)) => {
            let w = words(ty.element());
            for k in 0..n {
                em.line(&one(o + k * w, &format!("{var}[{k}]")));
            }
        }
        _ => em.line(&one(o, var)),
    }
}
