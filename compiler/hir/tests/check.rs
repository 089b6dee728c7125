//! Snapshot tests of the typed HIR and the semantic diagnostics, one small RSL fixture per behaviour: the dump
//! shows each expression's type (varying marked) and every implicit conversion as a `(cast …)` node.

use hir::{check_shader, dump_shader, item_tree, lower_shader};

/// Parses `src`, checks every shader in it, and renders the dumps followed by the diagnostics, each with the text
/// it points at.
fn check(src: &str) -> String {
    let parse = syntax::parse_file(src);
    let file = parse.tree();
    let mut out = String::new();
    for error in parse.errors() {
        out.push_str(&format!("syntax error: {}\n", error.message));
    }
    let tree = item_tree(&file);
    for index in 0..tree.shaders.len() {
        let typed = check_shader(&lower_shader(&file, index));
        out.push_str(&dump_shader(&typed));
        for d in &typed.diagnostics {
            let at = &src[d.range];
            let severity = match d.severity {
                syntax::Severity::Error => "error",
                syntax::Severity::Warning => "warning",
                syntax::Severity::Note => "note",
            };
            out.push_str(&format!("{severity}[{}] {} at `{at}`\n", d.code, d.message));
            if let Some(help) = &d.help {
                out.push_str(&format!("  help: {help}\n"));
            }
            for (range, message) in &d.related {
                out.push_str(&format!("  related: {message} at `{}`\n", &src[*range]));
            }
        }
    }
    out
}

macro_rules! snapshot {
    ($name:ident, $src:expr) => {
        #[test]
        fn $name() {
            insta::assert_snapshot!(stringify!($name), check($src), $src);
        }
    };
}

snapshot!(
    promotion_casts,
    r#"
surface promote(float Kd = 0.5; color tint = 1) {
    color c = 0.25;
    point p = P + 1;
    vector v = P - point (0, 0, 0);
    normal n = v;
    matrix m = 2;
    Ci = Kd * tint + c;
}
"#
);

snapshot!(
    noise_context_selects_the_result_type,
    r#"
surface noisy() {
    color c = noise(P);
    float f = noise(P * 4);
    vector v = noise(P, 1);
    Ci = Cs * noise(P) + color noise(s, t);
    Oi = 0.5 * noise(P);
}
"#
);

snapshot!(
    varying_inference,
    r#"
surface details(uniform float a = 1; varying float b = 2; float c = s) {
    uniform float u = a * 2;
    float local = u;
    uniform float bad = b;
    uniform float counter = 0;
    if (u > 1)
        counter += 1;
    if (s > 0.5)
        counter += 1;
    while (t > 0.5) {
        uniform float inner = 0;
        inner = 1;
        break;
    }
    float one = 1;
    uniform float fine = one * u;
    float acc = 0;
    if (s > 0.5)
        acc = 1;
    uniform float copy = acc;
    float i;
    for (i = 0; i < a; i += 1)
        counter += i;
    Ci = local + copy + fine;
}
"#
);

snapshot!(
    read_only_globals,
    r#"
surface paint() {
    Cs = color (1, 0, 0);
    s = 0;
    PI = 3;
    Ci = Cs;
}
light lamp() {
    P = point (0, 0, 0);
    Cl = 1;
}
"#
);

snapshot!(
    undefined_names_are_suggested,
    r#"
surface typo(float roughness = 0.1; color specularcolor = 1) {
    float r = rougness;
    color c = specularcolour;
    Ci = Cz + xyzzy + r * c;
    Oi = diffuse;
}
"#
);

snapshot!(
    unknown_functions_are_dso_shadeops,
    r#"
surface dso() {
    color c = mycolorop(P, 1);
    float f = myfloatop(s);
    myvoidop(c);
    Ci = c * f;
}
"#
);

snapshot!(
    user_overloads_and_output_arguments,
    r#"
float twice(float x) { return 2 * x; }
color twice(color x) { return 2 * x; }
void split(color c; output float r; output float g) {
    r = comp(c, 0);
    g = comp(c, 1);
}
float noret(float x) { if (x > 0) return x; }
void badformal(float x) { x = 1; }
surface calls(uniform float k = 1) {
    float r, g;
    color c = twice(Cs);
    float f = twice(0.5);
    split(c, r, g);
    split(c, 1, g);
    split(c, k, g);
    twice("text");
    badformal(noret(1));
    Ci = c * f * r * g;
}
"#
);

snapshot!(
    nested_functions_and_extern,
    r#"
surface nest(float Kd = 0.5) {
    float scale = 2;
    float helper(float x) {
        extern float Kd;
        extern float scale;
        return x * Kd * scale;
    }
    float sloppy(float x) {
        return x * scale;
    }
    float bad(float x) {
        extern float nothere;
        extern color Kd;
        return x;
    }
    Ci = helper(s) + sloppy(t) + bad(1);
}
"#
);

snapshot!(
    arrays,
    r#"
surface arrays(float weights[3] = {0.2, 0.3, 0.5}; string names[2] = {"a", "b"}) {
    float sum = 0;
    float i;
    color cs[2] = {1, color (1, 0, 0)};
    for (i = 0; i < 3; i += 1)
        sum += weights[i];
    float tooshort[3] = {1, 2};
    float notarray = 1;
    sum += notarray[0];
    cs[1] = 0.5;
    Ci = cs[0] * sum;
}
"#
);

snapshot!(
    illuminance_types_l_and_cl,
    r#"
surface lit(float Kd = 1) {
    normal Nf = faceforward(normalize(N), I);
    color C = 0;
    color early = Cl;
    illuminance (P, Nf, PI / 2) {
        vector Ln = normalize(L);
        C += Kd * Cl * (Nf . Ln);
    }
    illuminance ("specular", P) {
        C += Cl;
    }
    illuminance (P, Nf) {
    }
    Ci = C;
}
"#
);

snapshot!(
    light_shaders_illuminate_and_solar,
    r#"
light spot(float intensity = 1; color lightcolor = 1; point from = point "shader" (0, 0, 0);
           vector dir = vector "shader" (0, 0, 1); float angle = 0.5) {
    illuminate (from, dir, angle) {
        Cl = intensity * lightcolor / (L . L);
    }
    solar (dir, 0) {
        Cl = lightcolor;
    }
    solar () {
        Cl = 0;
    }
}
"#
);

snapshot!(
    break_and_continue_levels,
    r#"
surface loops() {
    float i, j;
    for (i = 0; i < 4; i += 1) {
        for (j = 0; j < 4; j += 1) {
            if (j > i) break 2;
            if (j == i) continue;
            if (j < 0) break 3;
        }
    }
    break;
    Ci = i;
}
"#
);

snapshot!(
    operators_and_casts,
    r#"
surface ops(string name = "x") {
    vector a = vector (1, 0, 0);
    vector b = vector (0, 1, 0);
    float d = a . b;
    vector x = a ^ b;
    vector e = P - P;
    point f = P + a;
    matrix m = matrix (1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);
    matrix mm = m * m / m;
    float bad = float Cs;
    color mix2 = Cs + P;
    float s2 = name + 1;
    float same = name == "x" && d != 0 || !(d < 1);
    color hsv = color "hsv" (0.5, 1, 1);
    point q = point "world" (0, 0, 0);
    point r = (1, 2, 3);
    float untyped = 1 + (1, 2, 3);
    color short = color (1, 2);
    Ci = (d > 0) ? Cs : 0.5;
}
"#
);

snapshot!(
    texture_channel_selection,
    r#"
surface tex(string map = "m.tx") {
    float r = texture(map[1], s, t);
    color c = texture(map, s, t, "blur", 0.1);
    float sh = shadow("sh.tx"[0], P);
    color e = environment(map, vector (0, 0, 1));
    float bad = map[0];
    Ci = c * r * sh + e;
}
"#
);

snapshot!(
    declarations_and_returns,
    r#"
float f(float x) { return; }
void g() { return 1; }
color h() { return "text"; }
surface decls(float a = 1; float a = 2; float nodefault) {
    float x = 1;
    float x = 2;
    {
        float x = 3;
    }
    string s2 = 1;
    return;
    g();
    Ci = f(1) + h();
}
"#
);

snapshot!(
    classes_get_one_diagnostic,
    r#"
class myclass(float Kd = 1) {
    public void surface(output color Ci, Oi) {
        Ci = Kd * this->helper(P);
    }
}
"#
);

snapshot!(
    builtin_argument_errors,
    r#"
surface builtins() {
    float a = sqrt(1, 2);
    float b = length(Cs);
    color c = mix(Cs, color (1, 0, 0), 0.5);
    float d = smoothstep(0, 1, s);
    vector n = normalize(N);
    point w = transform("world", P);
    float fr, ft;
    fresnel(normalize(I), n, 1.5, fr, ft);
    fresnel(normalize(I), n, 1.5, 1, ft);
    Ci = c * a * b * d * fr;
}
"#
);

snapshot!(
    message_passing_and_gather,
    r#"
surface messages() {
    float kd = 0;
    color hit = 0;
    illuminance (P) {
        float ok = lightsource("__kd", kd);
        lightsource("__kd", 1);
    }
    if (surface("Kd", kd) != 0)
        kd = 1;
    gather ("illuminance", P, vector (0, 0, 1), 0.5, 16, "surface:Ci", hit) {
        Ci += hit;
    } else {
        Ci += 0;
    }
    Ci = Ci * kd;
}
"#
);

snapshot!(
    half_typed_code_stays_quiet,
    r#"
surface broken(float Kd = ) {
    color c = Kd * ;
    float x = undefined_thing + 1;
    Ci = c +
}
"#
);

snapshot!(
    random_in_a_uniform_context_is_uniform,
    r#"
surface gridcolor(float Kd = 1) {
    uniform color c;
    c = color(random(), random(), random());
    uniform float r = random() * Kd;
    uniform float bad = random() + s;
    Ci = c * r * bad;
}
"#
);

snapshot!(
    light_shaders_see_ns,
    r#"
light occl(float samples = 8) {
    float o = occlusion("maps.sm", Ps, Ns, samples, "blur", 0.01);
    float o2 = occlusion(Ps, Ns, samples);
    Cl = 1 - o * o2;
}
"#
);

snapshot!(
    written_casts_between_colors_and_triples,
    r#"
surface shownormal() {
    normal Nn = normalize(N);
    Ci = (color(Nn) + 1) / 2;
    vector fromcolor = vector(Cs);
    Oi = vector noise(P);
}
"#
);

snapshot!(
    message_passing_destinations,
    r#"
light fromsurface(float intensity = 1) {
    float got = 1;
    uniform float declared = 1;
    if (surface("roughness", declared) == 1)
        intensity = declared;
    if (surface("roughness", got) == 1)
        intensity = got;
    solar() { Cl = intensity; }
}
"#
);

snapshot!(
    components_of_triples_by_index,
    r#"
surface comps() {
    color c = Cs;
    c[0] = c[1] * P[2];
    float f = 1;
    float bad = f[0];
    Ci = c;
}
"#
);

snapshot!(
    area_shadow_source_points,
    r#"
light area(string map = ""; point p1 = 0, p2 = 1, p3 = 2, p4 = 3) {
    illuminate (p1) {
        Cl = 1 - shadow(map, Ps, "source", p1, p2, p3, p4, "samples", 16);
        Cl *= 1 - shadow(map, Ps, "samples", 16, 4);
    }
}
"#
);

snapshot!(
    uniform_under_varying_control_warns_once,
    r#"
surface loops(float n = 4) {
    uniform float i;
    color c = 0;
    if (s > 0.5) {
        for (i = 0; i < n; i += 1)
            c += 1;
    }
    Ci = c;
}
"#
);

snapshot!(
    lights_may_aim_l_inside_illuminate,
    r#"
light aimed(point from = point "shader" (0, 0, 0)) {
    illuminate (from) {
        L = Ps - from;
        Cl = 1;
    }
    Ps = 0;
}
"#
);

snapshot!(
    area_lights_may_renormalize_n,
    r#"
light area(float intensity = 1) {
    N = normalize(N);
    illuminate (P, N, PI / 2) {
        Cl = intensity * (N . normalize(L)) / (L . L);
    }
    P = 0;
    Ng = N;
}
"#
);

snapshot!(
    photon_map_lookups_take_an_optional_normal,
    r#"
surface caustics(string map = "caustic.cpm") {
    normal Nn = normalize(N);
    Ci = photonmap(map, P, Nn, "estimator", 100) + photonmap(map, P, "estimator", 50);
    Ci += photonmap(map, P, Nn, 100);
}
"#
);

snapshot!(
    foreign_globals_warn_and_stay_read_only,
    r#"
surface uses_light_globals() {
    float d = length(Ps - P);
    Ps = P;
    Ci = d;
}
imager grain() {
    Ci += noise(s * 10, t * 10) * 0.1;
}
"#
);

snapshot!(
    rsl2_classes_get_one_diagnostic,
    r#"
class lamp(output varying color __extra; float intensity = 1) {
    public void light(output vector L; output color Cl) {
        Cl = intensity * undefined_name;
    }
}
"#
);

/// Every prefix of a realistic shader lowers and checks without panicking (editors check half-typed files).
#[test]
fn truncations_never_panic() {
    let src = r#"
float helper(float x; output color c) { extern point P; c = color noise(P * x); return x * 2; }
surface robust(float Kd = 0.5; string map = "m.tx"; float w[2] = {1, 2}) {
    normal Nf = faceforward(normalize(N), I);
    color c, acc = 0;
    float i;
    for (i = 0; i < 2; i += 1) { acc += helper(w[i], c) * c; if (i > 4) break 2; }
    illuminance ("cat", P, Nf, PI / 2) { acc += Cl * (normalize(L) . Nf); }
    Ci = Kd * acc * texture(map[0], s, t) + point "world" (1, 2, 3) - P;
}
"#;
    let boundaries: Vec<usize> = (0..=src.len()).filter(|&i| src.is_char_boundary(i)).collect();
    for end in boundaries {
        let text = &src[..end];
        let file = syntax::parse_file(text).tree();
        let tree = item_tree(&file);
        for index in 0..tree.shaders.len() {
            let typed = check_shader(&lower_shader(&file, index));
            let _ = dump_shader(&typed);
            for d in &typed.diagnostics {
                assert!(usize::from(d.range.end()) <= text.len(), "range out of the text at prefix {end}");
            }
        }
    }
}

/// The item tree is the firewall: editing inside a body (even adding lines) leaves it equal; editing a
/// signature changes it.
#[test]
fn item_tree_ignores_bodies_and_positions() {
    let before = "float f(float x) { return x; }\nsurface s(float Kd = 1; output varying color aov = 0) { Ci = Kd; }\n";
    let after = "float f(float x) {\n\n  return x * 2;\n}\nsurface s(float Kd = 1; output varying color aov = 0) {\n  Ci = Kd * Cs;\n}\n";
    let changed =
        "float f(color x) { return 1; }\nsurface s(float Kd = 1; output varying color aov = 0) { Ci = Kd; }\n";
    let tree = |src: &str| item_tree(&syntax::parse_file(src).tree());
    assert_eq!(tree(before), tree(after));
    assert_ne!(tree(before), tree(changed));
    let t = tree(before);
    assert_eq!(t.shaders.len(), 1);
    assert_eq!(t.shaders[0].name, "s");
    assert_eq!(t.shaders[0].kind, hir::ShaderKind::Surface);
    let names: Vec<_> = t.shaders[0].params.iter().map(|p| (p.name.as_str(), p.ty, p.output, p.has_default)).collect();
    assert_eq!(names, [("Kd", hir::Type::FLOAT, false, true), ("aov", hir::Type::COLOR, true, true)]);
    assert_eq!(t.shaders[0].params[1].shader_detail(), hir::Detail::Varying);
    assert_eq!(t.functions[0].ret, hir::Type::FLOAT);
}

/// Bodies are position-free: the same shader at another offset lowers to an equal body, while the source map
/// moves; every expression of the source maps back to its text.
#[test]
fn bodies_are_position_free_and_source_maps_point_at_the_text() {
    let src = "surface s() { Ci = Cs * 2; }";
    let shifted = format!("\n\n// moved\n{src}");
    let a = lower_shader(&syntax::parse_file(src).tree(), 0);
    let b = lower_shader(&syntax::parse_file(&shifted).tree(), 0);
    assert_eq!(a.body, b.body);
    assert_ne!(a.source_map, b.source_map);
    let texts: Vec<&str> = a.source_map.exprs.values().map(|r| &src[*r]).collect();
    assert_eq!(texts, ["Ci", "Cs", "2", "Cs * 2", "Ci = Cs * 2"]);
    let typed = check_shader(&a);
    let offset = syntax::TextSize::from(src.find("Cs").unwrap() as u32);
    let cs = a.source_map.expr_at(offset).unwrap();
    assert_eq!(typed.inference.type_of(cs), (hir::Type::COLOR, hir::Detail::Varying));
}

snapshot!(
    map_channel_or_array_element,
    r#"
surface maps(string name = "grid.tex"; string names[2] = {"a.tex", "b.tex"}; float i = 1) {
    color a = color texture(name[1], s, t);
    color b = color texture(names[i], s, t);
    float c = shadow(names[1], P);
    Ci = a + b + c;
}
"#
);

/// A file-level function defined again with the same formal types is an error at each later definition, pointing
/// at the first; other names and other formals are not compared (a call lowers every definition of its name).
#[test]
fn a_function_defined_again_points_at_the_first_definition() {
    let src = "float f(float x) { return x; }\nfloat g(float x) { return x; }\nfloat f(color c) { return 1; }\n\
               float f(float y) { return y; }\nfloat g(color c) { return 2; }\nfloat f(float z) { return z; }\n\
               surface s() { Ci = f(1) + g(2); }\n";
    let file = syntax::parse_file(src).tree();
    let typed = check_shader(&lower_shader(&file, 0));
    let duplicates: Vec<_> = typed.diagnostics.iter().filter(|d| d.code == "duplicate-definition").collect();
    // Each points at its definition's name, related to the first definition's.
    let name_of = |def: &str| u32::try_from(src.find(def).expect("in the source") + "float ".len()).unwrap();
    let at: Vec<(u32, u32)> =
        duplicates.iter().map(|d| (u32::from(d.range.start()), u32::from(d.related[0].0.start()))).collect();
    let first = name_of("float f(float x)");
    assert_eq!(at, [(name_of("float f(float y)"), first), (name_of("float f(float z)"), first)]);
}
