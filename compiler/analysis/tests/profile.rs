//! Instruction profiles of small RSL fixtures against hand-made analyses (everything static, everything dynamic,
//! or the expressions inside chosen pieces of text dynamic), asserting the exact count of every row, and the
//! rendered table as a snapshot. The counting rules under test are the ones `docs/profiles.md` states.

use std::collections::BTreeMap;

use analysis::{Analysis, Counts, Status, expr_cost, profile};
use hir::{BodySourceMap, ExprId, TypedShader, check_shader, lower_shader};
use la_arena::ArenaMap;

/// A checked fixture with its source, so analyses can be written in terms of its text.
struct Fixture {
    src: String,
    typed: TypedShader,
    map: BodySourceMap,
}

fn fixture(src: &str) -> Fixture {
    let parse = syntax::parse_file(src);
    assert!(parse.errors().is_empty(), "syntax errors in fixture: {:?}", parse.errors());
    let lowered = lower_shader(&parse.tree(), 0);
    let typed = check_shader(&lowered);
    let errors: Vec<_> = typed.diagnostics.iter().filter(|d| d.severity == syntax::Severity::Error).collect();
    assert!(errors.is_empty(), "type errors in fixture: {errors:?}");
    Fixture { src: src.to_string(), typed, map: lowered.source_map }
}

impl Fixture {
    fn exprs(&self) -> impl Iterator<Item = ExprId> + '_ {
        self.typed.body.exprs.iter().map(|(id, _)| id)
    }

    /// Statuses: dynamic for every expression whose text lies inside an occurrence of one of `texts`.
    fn statuses(&self, texts: &[&str]) -> ArenaMap<ExprId, Status> {
        let spans: Vec<(usize, usize)> = texts
            .iter()
            .flat_map(|t| {
                let found: Vec<(usize, usize)> = self.src.match_indices(t).map(|(i, m)| (i, i + m.len())).collect();
                assert!(!found.is_empty(), "`{t}` is not in the fixture");
                found
            })
            .collect();
        self.exprs()
            .map(|e| {
                let range = self.map.expr_range(&self.typed.body, e);
                let (start, end) = (usize::from(range.start()), usize::from(range.end()));
                let inside = spans.iter().any(|&(s, t)| s <= start && end <= t);
                (e, if inside { Status::Dynamic } else { Status::Static })
            })
            .collect()
    }

    /// The call expression whose text is exactly `text` (first occurrence).
    fn call(&self, text: &str) -> ExprId {
        let at = self.src.find(text).unwrap_or_else(|| panic!("`{text}` is not in the fixture"));
        self.exprs()
            .find(|&e| {
                let range = self.map.expr_range(&self.typed.body, e);
                usize::from(range.start()) == at
                    && usize::from(range.end()) == at + text.len()
                    && matches!(self.typed.body.exprs[e], hir::Expr::Call { .. })
            })
            .unwrap_or_else(|| panic!("no call `{text}`"))
    }

    fn analysis(&self, texts: &[&str]) -> Analysis {
        analysis_of(self.statuses(texts))
    }

    fn all_dynamic(&self) -> Analysis {
        analysis_of(self.exprs().map(|e| (e, Status::Dynamic)).collect())
    }
}

fn analysis_of(exprs: ArenaMap<ExprId, Status>) -> Analysis {
    Analysis { exprs, ..Analysis::default() }
}

fn none() -> Analysis {
    analysis_of(ArenaMap::default())
}

/// Counts with the given rows; `instructions` is filled in as the sum the rules define.
#[derive(Default)]
struct Expect {
    arithmetic: u32,
    unhandled: u32,
    texture: u32,
    conditionals: u32,
    conditionals_dd: u32,
    loops: u32,
    loops_dd: u32,
    messages: &'static [(&'static str, u32)],
    dso: u32,
}

impl Expect {
    fn counts(&self) -> Counts {
        let message_passing: BTreeMap<String, u32> = self.messages.iter().map(|&(k, n)| (k.to_string(), n)).collect();
        let instructions = self.arithmetic
            + self.texture
            + self.conditionals
            + self.loops
            + message_passing.values().sum::<u32>()
            + self.dso;
        Counts {
            instructions,
            arithmetic: self.arithmetic,
            unhandled: self.unhandled,
            texture: self.texture,
            conditionals: self.conditionals,
            conditionals_data_dependent: self.conditionals_dd,
            loops: self.loops,
            loops_data_dependent: self.loops_dd,
            message_passing,
            dso: self.dso,
        }
    }
}

#[test]
fn operators_cost_one_and_values_moves_and_promotions_are_free() {
    let f = fixture(
        r#"
surface ops(float Kd = 0.5) {
    float a = Kd * 2 + 1;
    a += 3;
    float b = -a;
    color c = a;
    c = color(a, b, 1);
    Ci = c * Cs;
}
"#,
    );
    let p = profile(&f.typed, &none(), &none());
    assert_eq!(p.shader, "ops");
    // `*`, `+`, `+=`, unary `-`, `*`; the promotion of `a` to a color, the constructor and the moves are free.
    assert_eq!(p.complete, Expect { arithmetic: 5, ..Expect::default() }.counts());
    assert_eq!(p.varying, Counts::default());
    assert_eq!(p.dynamic, Counts::default());
    // With everything dynamic, only per-point work counts: `Kd * 2 + 1`, `+=` and `-a` read only the uniform `Kd`
    // (setup that runs once per batch), `c * Cs` reads the varying `Cs`.
    let all = f.all_dynamic();
    let p = profile(&f.typed, &all, &all);
    assert_eq!(p.varying, Expect { arithmetic: 1, ..Expect::default() }.counts());
    assert_eq!(p.dynamic, p.varying);
}

#[test]
fn one_expression_costs_its_operands_and_the_functions_it_calls() {
    let f = fixture(
        r#"
float twice(float x) { return x * 2 + x; }
surface one(float Kd = 0.5) {
    Ci = Cs * twice(Kd * 3);
}
"#,
    );
    // `Kd * 3`, then the body of `twice`: `*` and `+`.
    assert_eq!(expr_cost(&f.typed, f.call("twice(Kd * 3)")), Expect { arithmetic: 3, ..Expect::default() }.counts());
    // The whole shader adds `Cs * …`.
    assert_eq!(profile(&f.typed, &none(), &none()).complete, Expect { arithmetic: 4, ..Expect::default() }.counts());
}

#[test]
fn builtins_are_costed_by_simple_implementations() {
    let f = fixture(
        r#"
surface lib(string map = "") {
    normal Nf = normalize(N);
    float n = noise(P);
    color c = noise(P);
    color tex = texture(map, s, t);
    Ci = c * tex * diffuse(Nf) + n;
}
"#,
    );
    let p = profile(&f.typed, &none(), &f.analysis(&["diffuse(Nf)"]));
    // normalize 3, float noise of a point 70, color noise 3 × 70, diffuse 6, and `*`, `*`, `+`.
    assert_eq!(p.complete, Expect { arithmetic: 3 + 70 + 210 + 6 + 3, texture: 1, ..Expect::default() }.counts());
    // Only the call is dynamic here: its operand `Nf` is a variable read.
    assert_eq!(p.dynamic, Expect { arithmetic: 6, ..Expect::default() }.counts());
}

#[test]
fn unhandled_is_the_subset_of_arithmetic_the_gpu_cannot_run() {
    let f = fixture(
        r#"
surface odd(float period = 4) {
    float i = mod(s * 10, period);
    float j = i % 2;
    string name = concat("a", "b");
    printf("%f %s\n", j, format("%d", i));
    Ci = j + random();
}
"#,
    );
    let all = f.all_dynamic();
    let p = profile(&f.typed, &f.analysis(&["i % 2", "random()"]), &all);
    // `*`, mod, `%`, concat, printf, format, `+`, random: everything but `*` and `+` is unhandled.
    assert_eq!(p.complete, Expect { arithmetic: 8, unhandled: 6, ..Expect::default() }.counts());
    // Everything dynamic: all but `concat("a", "b")` (uniform setup) is per-point work; the `void` `printf` counts
    // because what it prints varies.
    assert_eq!(p.dynamic, Expect { arithmetic: 7, unhandled: 5, ..Expect::default() }.counts());
    assert_eq!(p.varying, Expect { arithmetic: 2, unhandled: 2, ..Expect::default() }.counts());
}

#[test]
fn conditionals_count_ifs_and_ternaries_and_data_dependence_follows_varying_conditions() {
    let f = fixture(
        r#"
surface cond(float Kd = 0.5) {
    color c = 0;
    if (Kd > 0.5)
        c = Cs;
    if (s > 0.5) {
        c = c * 2;
    } else {
        c = 1;
    }
    float w = t > 0.5 ? 1 : 0;
    Ci = c * w;
}
"#,
    );
    let p = profile(&f.typed, &none(), &none());
    // `>` three times, `*` twice; the uniform `Kd > 0.5` is not data-dependent, `s > 0.5` and `t > 0.5` are.
    assert_eq!(p.complete, Expect { arithmetic: 5, conditionals: 3, conditionals_dd: 2, ..Expect::default() }.counts());
    // A conditional belongs to a portion that computes something under it, even with a static condition.
    let p = profile(&f.typed, &f.analysis(&["c = c * 2"]), &f.analysis(&["c = Cs", "t > 0.5 ? 1 : 0"]));
    assert_eq!(p.varying, Expect { arithmetic: 1, conditionals: 1, conditionals_dd: 1, ..Expect::default() }.counts());
    assert_eq!(p.dynamic, Expect { arithmetic: 1, conditionals: 2, conditionals_dd: 1, ..Expect::default() }.counts());
}

#[test]
fn loops_count_their_body_once() {
    let f = fixture(
        r#"
surface loops(float octaves = 4) {
    float sum = 0;
    float i;
    for (i = 0; i < octaves; i += 1)
        sum += noise(P * i);
    float x = s;
    while (x < 1)
        x = x * 2;
    color c = 0;
    illuminance(P, N, PI / 2) {
        c += Cl;
    }
    Ci = c * sum * x;
}
"#,
    );
    let p = profile(&f.typed, &none(), &f.analysis(&["c += Cl", "Ci = c * sum * x"]));
    // for: `<`, `+=`, `+=`, `*`, noise 70; while: `<`, `*`; illuminance: `/`, `+=`; then `*`, `*`.
    assert_eq!(
        p.complete,
        Expect { arithmetic: 4 + 70 + 2 + 2 + 2, loops: 3, loops_dd: 1, ..Expect::default() }.counts()
    );
    // Only the light loop holds dynamic work; it is never data-dependent.
    assert_eq!(p.dynamic, Expect { arithmetic: 3, loops: 1, ..Expect::default() }.counts());
}

#[test]
fn message_passing_is_counted_by_kind() {
    let f = fixture(
        r#"
surface messages() {
    float wound = 0;
    displacement("wound", wound);
    float rate = 1;
    attribute("ShadingRate", rate);
    color c = 0;
    illuminance(P) {
        float k = 1;
        lightsource("intensity", k);
        c += k * Cl;
    }
    Ci = c * wound;
}
"#,
    );
    let p = profile(&f.typed, &none(), &f.analysis(&["lightsource(\"intensity\", k)", "c += k * Cl"]));
    let messages = &[("attribute", 1), ("displacement", 1), ("lightsource", 1)];
    assert_eq!(p.complete, Expect { arithmetic: 3, loops: 1, messages, ..Expect::default() }.counts());
    assert_eq!(
        p.dynamic,
        Expect { arithmetic: 2, loops: 1, messages: &[("lightsource", 1)], ..Expect::default() }.counts()
    );
}

#[test]
fn light_shaders_query_surfaces_and_dso_shadeops_count_apart() {
    let f = fixture(
        r#"
light spot(float intensity = 1) {
    float k = 1;
    surface("Kd", k);
    float blur = my_blur(Ps, 2);
    illuminate(point "shader" (0, 0, 0)) {
        Cl = intensity * k * blur;
    }
}
"#,
    );
    let all = f.all_dynamic();
    let p = profile(&f.typed, &all, &f.analysis(&["intensity * k * blur"]));
    // The point in the "shader" space is a transform (4); then `*` twice.
    assert_eq!(
        p.complete,
        Expect { arithmetic: 6, loops: 1, messages: &[("surface", 1)], dso: 1, ..Expect::default() }.counts()
    );
    // Everything dynamic: the uniform point in "shader" space is setup; `surface()` fills `k` per point (the
    // surface's parameter may be varying), so `intensity * k` and `* blur` are per-point work, and so is the DSO
    // call on `Ps`.
    assert_eq!(
        p.varying,
        Expect { arithmetic: 2, loops: 1, messages: &[("surface", 1)], dso: 1, ..Expect::default() }.counts()
    );
    assert_eq!(p.dynamic, Expect { arithmetic: 2, loops: 1, ..Expect::default() }.counts());
}

const TWO_CALLS: &str = r#"
float bias(float x; float b) {
    float r = x;
    if (x > b)
        r = pow(x, log(b) / log(0.5));
    return r;
}

surface twice(float Kb = 0.3; float Kd = 0.5) {
    float a = bias(s, Kb);
    float d = bias(Kd, 0.5);
    Ci = Cs * (a + d);
}
"#;

#[test]
fn a_function_called_twice_is_counted_twice() {
    let f = fixture(TWO_CALLS);
    let p = profile(&f.typed, &none(), &none());
    // Per call: `>`, pow, log, log, `/`; then `+` and `*` in the shader. The condition varies at the call with `s`
    // only (the checker reads formals as uniform; the profile follows the argument).
    assert_eq!(
        p.complete,
        Expect { arithmetic: 2 * 5 + 2, conditionals: 2, conditionals_dd: 1, ..Expect::default() }.counts()
    );
}

#[test]
fn each_call_reads_its_own_context() {
    // Both calls pass a varying `x`, so the callee's per-point work is the same at both; `b` is uniform at both.
    let f = fixture(&TWO_CALLS.replace("bias(Kd, 0.5)", "bias(t, 0.5)"));
    let callee_body = ["r = pow(x, log(b) / log(0.5))"];
    // Dynamic in the body of `bias` only when entered from the first call.
    let mut dynamic = f.analysis(&[]);
    dynamic.call_contexts.insert(f.call("bias(s, Kb)"), f.statuses(&callee_body));
    dynamic.call_contexts.insert(f.call("bias(t, 0.5)"), f.statuses(&[]));
    // Without call contexts the joined statuses count at every call.
    let joined = f.analysis(&callee_body);
    let p = profile(&f.typed, &joined, &dynamic);
    // Per call: `pow` of the varying `x`; `log(b) / log(0.5)` reads only the uniform `b` (setup, not counted).
    assert_eq!(p.dynamic, Expect { arithmetic: 1, conditionals: 1, conditionals_dd: 1, ..Expect::default() }.counts());
    assert_eq!(p.varying, Expect { arithmetic: 2, conditionals: 2, conditionals_dd: 2, ..Expect::default() }.counts());
}

#[test]
fn every_column_sums_to_its_instruction_count() {
    let f = fixture(TWO_CALLS);
    let all = f.all_dynamic();
    let p = profile(&f.typed, &all, &all);
    for c in [&p.complete, &p.varying, &p.dynamic] {
        let sum = c.arithmetic + c.texture + c.conditionals + c.loops + c.message_passing_total() + c.dso;
        assert_eq!(c.instructions, sum);
    }
}

#[test]
fn table_renders_the_thesis_rows() {
    let f = fixture(
        r#"
surface furry(float Kd = 0.5; string map = "") {
    float stripes = mod(floor(s * 20), 2);
    float dirt = fur_dirt(P);
    color base = texture(map, s, t);
    if (stripes > 0)
        base = base * 0.5;
    color c = 0;
    illuminance(P, N, PI / 2) {
        float k = 1;
        lightsource("__nonspecular", k);
        c += Cl * k * max(0, normalize(L) . N);
    }
    Ci = Kd * base * c * (1 - dirt);
}
"#,
    );
    let varying = f.analysis(&[
        "mod(floor(s * 20), 2)",
        "fur_dirt(P)",
        "texture(map, s, t)",
        "base = base * 0.5",
        "lightsource(\"__nonspecular\", k)",
        "c += Cl * k * max(0, normalize(L) . N)",
        "Kd * base * c * (1 - dirt)",
    ]);
    let dynamic = f.analysis(&["lightsource(\"__nonspecular\", k)", "c += Cl * k * max(0, normalize(L) . N)", "Ci"]);
    insta::assert_snapshot!(profile(&f.typed, &varying, &dynamic).table());
}

#[test]
fn the_documentation_costs_every_builtin() {
    let docs = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/profiles.md"))
        .expect("docs/profiles.md exists");
    let missing: Vec<&str> =
        hir::builtins::all().iter().map(|b| b.name).filter(|name| !docs.contains(&format!("`{name}`"))).collect();
    assert!(missing.is_empty(), "docs/profiles.md does not cost {missing:?}");
}

#[test]
fn gather_is_a_data_dependent_loop_that_casts_rays() {
    let f = fixture(
        r#"
surface occluded(float samples = 16) {
    color hit = 0, sum = 0;
    gather("illuminance", P, N, PI / 2, samples, "surface:Ci", hit) {
        sum += hit;
    } else {
        sum += 1;
    }
    Ci = sum / samples;
}
"#,
    );
    let p = profile(&f.typed, &none(), &f.analysis(&["sum += 1"]));
    // `/` and the two `+=` in the bodies, then `/`; the rays are one unhandled instruction.
    assert_eq!(p.complete, Expect { arithmetic: 5, unhandled: 1, loops: 1, loops_dd: 1, ..Expect::default() }.counts());
    assert_eq!(p.dynamic, Expect { arithmetic: 2, unhandled: 1, loops: 1, loops_dd: 1, ..Expect::default() }.counts());
}

#[test]
fn a_static_call_still_counts_the_dynamic_work_in_its_callee() {
    let f = fixture(
        r#"
float shade(normal Nf) {
    Ci = diffuse(Nf);
    return 1;
}

surface side(float Kd = 0.5) {
    if (Kd > 0)
        Oi = shade(normalize(N));
}
"#,
    );
    // The call's value is static; what it stores into `Ci` is dynamic.
    let p = profile(&f.typed, &none(), &f.analysis(&["Ci = diffuse(Nf)"]));
    assert_eq!(p.dynamic, Expect { arithmetic: 6, conditionals: 1, ..Expect::default() }.counts());
    assert_eq!(p.complete, Expect { arithmetic: 1 + 3 + 6, conditionals: 1, ..Expect::default() }.counts());
}

/// The profile of a corpus shader with the real analyses (the file must need no headers).
fn corpus_profile(path: &str) -> analysis::Profile {
    let src = std::fs::read_to_string(format!("{}/../../corpus/shaders/{path}", env!("CARGO_MANIFEST_DIR")))
        .expect("corpus shader");
    real_profile(&src)
}

/// The profile of `src` with the real analyses: `SeedSet::varying()` and `SeedSet::lighting()`.
fn real_profile(src: &str) -> analysis::Profile {
    let f = fixture(src);
    let options = analysis::Options::default();
    let varying = analysis::analyze(&f.typed, &analysis::SeedSet::varying(), options);
    let lighting = analysis::analyze(&f.typed, &analysis::SeedSet::lighting(), options);
    profile(&f.typed, &varying, &lighting)
}

#[test]
fn paintedplastic_with_the_real_analyses() {
    let p = corpus_profile("standard/paintedplastic.sl");
    // Nf: faceforward 3 + normalize 3; V: normalize 3 + `-`; `!=`; `*=` and the texture; then in `Ci`: eight
    // operators, ambient 1, diffuse 6, specular 13.
    assert_eq!(
        p.complete,
        Expect { arithmetic: 6 + 4 + 1 + 1 + 8 + 20, texture: 1, conditionals: 1, ..Expect::default() }.counts()
    );
    // Every parameter and varying global seeded: everything is dynamic, and all but the uniform setup
    // (`texturename != ""`, `specularcolor * Ks`) is per-point work.
    assert_eq!(
        p.varying,
        Expect { arithmetic: 6 + 4 + 1 + 8 - 1 + 20, texture: 1, conditionals: 1, ..Expect::default() }.counts()
    );
    // The three light-reading built-ins and the operators above them; `specularcolor * Ks` and the texturing stay
    // static (cache points), and so does the `if` with everything under it.
    assert_eq!(p.dynamic, Expect { arithmetic: 7 + 20, ..Expect::default() }.counts());
}

/// Every row as a list, message-passing kinds included, for comparisons row by row.
fn rows(c: &Counts) -> Vec<(String, u32)> {
    let mut rows = vec![
        ("instructions".to_string(), c.instructions),
        ("arithmetic".to_string(), c.arithmetic),
        ("unhandled".to_string(), c.unhandled),
        ("texture".to_string(), c.texture),
        ("conditionals".to_string(), c.conditionals),
        ("conditionals_data_dependent".to_string(), c.conditionals_data_dependent),
        ("loops".to_string(), c.loops),
        ("loops_data_dependent".to_string(), c.loops_data_dependent),
        ("dso".to_string(), c.dso),
    ];
    rows.extend(c.message_passing.iter().map(|(k, &n)| (k.clone(), n)));
    rows
}

fn at_most(part: &Counts, whole: &Counts) -> bool {
    let whole: BTreeMap<String, u32> = rows(whole).into_iter().collect();
    rows(part).iter().all(|(k, n)| whole.get(k).is_some_and(|w| n <= w))
}

#[test]
fn header_free_corpus_shaders_profile_consistently() {
    let root = format!("{}/../../corpus/shaders", env!("CARGO_MANIFEST_DIR"));
    let mut files: Vec<std::path::PathBuf> = ["standard", "library/public_style", "library/oldschool"]
        .iter()
        .flat_map(|dir| std::fs::read_dir(format!("{root}/{dir}")).expect("corpus folder").map(|e| e.unwrap().path()))
        .filter(|p| p.extension().is_some_and(|e| e == "sl"))
        .collect();
    files.sort();
    let mut profiled = 0;
    for path in files {
        // Latin-1 files and files with directives need the driver's decoding and preprocessing.
        let Ok(src) = std::fs::read_to_string(&path) else { continue };
        if src.lines().any(|line| line.trim_start().starts_with('#')) {
            continue;
        }
        let f = fixture(&src);
        let sensitive = analysis::Options::default();
        let insensitive = analysis::Options { context_sensitive: false };
        let varying = analysis::analyze(&f.typed, &analysis::SeedSet::varying(), sensitive);
        let lighting = analysis::analyze(&f.typed, &analysis::SeedSet::lighting(), sensitive);
        let lighting_ci = analysis::analyze(&f.typed, &analysis::SeedSet::lighting(), insensitive);
        let p = profile(&f.typed, &varying, &lighting);
        let ci = profile(&f.typed, &varying, &lighting_ci);
        let name = path.display();
        assert!(at_most(&p.varying, &p.complete), "{name}: Varying exceeds Complete");
        assert!(at_most(&p.dynamic, &p.complete), "{name}: Dynamic exceeds Complete");
        assert!(at_most(&p.dynamic, &ci.dynamic), "{name}: context sensitivity made something dynamic");
        assert_eq!(p.complete, ci.complete);
        profiled += 1;
    }
    assert!(profiled >= 20, "only {profiled} corpus shaders profiled");
}

#[test]
fn calls_work_per_point_when_what_they_read_or_write_varies() {
    // `fresnel` is `void` and `lightsource` returns a uniform success flag, so neither call has a varying value of
    // its own; but `fresnel` reads the varying `I` and `N`, and `lightsource` fills `ns` with what the light holds
    // at this point. Both are per-point work in the Varying and Dynamic columns.
    let f = fixture(
        r#"
surface varnish(float eta = 1.5) {
    float Kr, Kt;
    vector R, T;
    fresnel(normalize(I), normalize(N), 1 / eta, Kr, Kt, R, T);
    color c = 0;
    illuminance(P) {
        float ns = 0;
        lightsource("__nonspecular", ns);
        c += (1 - ns) * Cl;
    }
    Ci = Kr * c;
}
"#,
    );
    let all = f.all_dynamic();
    let p = profile(&f.typed, &all, &all);
    // normalize twice (6), `1 / eta`, fresnel with `R` and `T` (34); in the loop `-`, `*`, `+=`; then `*`.
    let messages = &[("lightsource", 1)];
    assert_eq!(p.complete, Expect { arithmetic: 6 + 1 + 34 + 3 + 1, loops: 1, messages, ..Expect::default() }.counts());
    // Only `1 / eta` (uniform setup) drops out.
    assert_eq!(p.dynamic, Expect { arithmetic: 6 + 34 + 3 + 1, loops: 1, messages, ..Expect::default() }.counts());
    assert_eq!(p.varying, p.dynamic);
}

#[test]
fn the_naive_column_seeds_every_message_passing_query() {
    // `displacement()` reads a value the displacement shader computed at this point: an input of the shader like
    // any varying global, so the naive (Varying) analysis seeds it, while the lighting analysis keeps it static.
    let p = real_profile(
        r#"
surface wounded(float Kd = 0.5) {
    float wound = 0;
    displacement("wound", wound);
    color base = mix(Cs, color(0.5, 0, 0), wound);
    Ci = base * Kd * diffuse(normalize(N));
}
"#,
    );
    let messages = &[("displacement", 1)];
    // mix 3; `*`, `*`, diffuse 6, normalize 3.
    assert_eq!(p.complete, Expect { arithmetic: 3 + 2 + 6 + 3, messages, ..Expect::default() }.counts());
    assert_eq!(p.varying, p.complete);
    // `base * Kd` is a cache point; diffuse and the `*` above it are dynamic.
    assert_eq!(p.dynamic, Expect { arithmetic: 6 + 1, ..Expect::default() }.counts());
}
