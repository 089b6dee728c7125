//! Soundness of the static/dynamic analysis by execution (issue 3): every corpus surface shader runs twice in the
//! interpreter on the same random shading points, with different values of the inputs the analysis is told are
//! editable; every expression it marks static must produce the same values in both runs.
//!
//! - **Shaders**: every surface shader of the corpus that checks clean; RSL 2.0 classes, shaders with compile
//!   errors and shaders the host renderer refuses at run time (ray tracing, DSO shadeops) are skipped with their
//!   reason and counted. Maps and named coordinate systems are answered by a synthetic environment
//!   (`soundness_exec/scene.rs`), so textured shaders run: string parameters whose default is `""` (map names)
//!   are bound to synthetic map names, falling back to the defaults if the shader then fails.
//! - **Points**: one batch of 8 × 8 points on a smooth random patch per shader (seeded, deterministic).
//! - **Variants**: *lights* — the default seeds (`SeedSet::lighting()`), the two runs differing in every light's
//!   parameters and transform (ambientlight, pointlight, distantlight, spotlight and production studio_spot);
//!   *edit P* — for each numeric input parameter `P` of the surface, `P` made editable and its value changed
//!   between the runs, the lights the same.
//! - **Comparison** (`soundness_exec/record.rs`): per expression of the surface (the lights' own expressions
//!   are not what this analysis classifies), per user-call path, per point, the k-th value of one run against
//!   the k-th of the other, f32 bit patterns, NaN equal to NaN. Different evaluation counts at a point (a static
//!   expression under a dynamic condition, loop or light loop: the analysis marks the definitions such a region
//!   makes, not the expressions in it) are reported as control dependences, not failures.
//! - **Fixtures**: small inline shaders for paths the corpus rarely takes, checked the same way.
//! - **Sanity**: a dynamic expression (matte's `diffuse(Nf)`) does change between the runs, and the check finds
//!   the static-marked expressions that change when an input the analysis was not told about changes.

#[path = "soundness_exec/corpus.rs"]
mod corpus;
#[path = "soundness_exec/record.rs"]
mod record;
#[path = "soundness_exec/scene.rs"]
mod scene;

use std::time::Instant;

use analysis::{Options, SeedSet, ShaderGraph};
use corpus::{Corpus, Shader};
use hir::{BaseType, Callee, Expr, ExprId, ShaderKind};
use interp::{Instance, Lanes, ShadeCall, Value};
use record::{Compared, Recorder, Recording, compare, index};
use scene::{Batch, LightPrograms, POINTS, TestEnv};

/// Static-marked expressions known to change between the runs: unsoundness found by this test and not fixed yet,
/// as (shader, variant, a part of the expression's location as `Corpus::describe` prints it). Each entry must
/// still fail (the tests say when one can be removed); every other expression is enforced.
const EXPECTED_UNSOUND: &[(&str, &str, &str)] = &[
    // Empty: the three unsoundnesses this test found are fixed and stay covered by the fixtures —
    // read-modify-write built-ins now read their destination (`setcomp`; compiler/analysis/src/graph/calls.rs),
    // derivatives and filtered lookups inside light loops and dynamic regions depend on the region's control and
    // lights, and `random()` draws from (pixel, call site, that point's count of the site) in the interpreter.
];

/// How many surface shaders must be covered (run in both runs of the lights variant).
const MIN_COVERED_SURFACES: usize = 58;

/// A deterministic seed per shader.
fn seed_of(name: &str) -> u64 {
    name.bytes().fold(0x5eed_u64, |h, b| (h ^ u64::from(b)).wrapping_mul(0x100_0000_01b3))
}

/// Checks surface shaders under the corpus lights.
struct Checker<'a> {
    lights: &'a LightPrograms,
}

/// One run of a surface instance over the batch with the given lights, recorded.
fn run(
    shader: &Shader,
    inst: &Instance,
    lights: &[Instance],
    batch: &Batch,
    capture: Vec<ExprId>,
) -> Result<Recording, String> {
    let recorder = Recorder::new(&shader.name, &shader.typed.body, POINTS, capture);
    let mut globals = batch.globals.clone();
    let call = ShadeCall {
        object_to_current: batch.object_to_current,
        lights,
        observer: Some(&recorder),
        ..ShadeCall::new(&TestEnv, &batch.grid, &batch.seeds)
    };
    interp::run(inst, &mut globals, &call).map_err(|e| e.to_string())?;
    Ok(recorder.finish())
}

/// A changed value of a parameter for the *edit* variants (every component differs, magnitudes stay plausible).
fn perturb(v: &Value) -> Option<Value> {
    let f = |x: f32| {
        if x == 0.0 {
            0.35
        } else if x == 1.0 {
            0.6
        } else {
            x * 0.55 + 0.05 * x.signum()
        }
    };
    Some(match v {
        Value::Float(l) => Value::Float(l.map(|x| f(*x))),
        Value::Triple(l) => Value::Triple(l.map(|c| [f(c[0]), f(c[1]) + 0.1, f(c[2]) + 0.2])),
        Value::Matrix(l) => Value::Matrix(l.map(|m| {
            let mut m = *m;
            m[12] += 0.5;
            m[13] -= 0.25;
            m
        })),
        Value::Array(items) => Value::Array(items.iter().map(perturb).collect::<Option<Vec<_>>>()?),
        Value::Str(_) | Value::Void => return None,
    })
}

/// The result of comparing one variant of one shader.
#[derive(Default)]
struct VariantReport {
    name: String,
    /// Static expressions evaluated in both runs, of all the static expressions.
    statics: usize,
    static_total: usize,
    /// Of those, the ones evaluated a different number of times at some point (control dependences), with the
    /// first different value seen at such a point, if any.
    control: Vec<(ExprId, Option<String>)>,
    /// Static expressions whose value changed: (expression, first point, evaluation, values).
    violations: Vec<(ExprId, String)>,
    /// Dynamic expressions evaluated in both runs, and how many changed.
    dynamics: usize,
    dynamic_changed: usize,
}

fn compare_runs(
    name: String,
    shader: &Shader,
    graph: &ShaderGraph,
    seeds: &SeedSet,
    a: &Recording,
    b: &Recording,
) -> VariantReport {
    let analysis = analysis::solve(graph, &shader.typed, seeds, Options::default());
    let mut report = VariantReport { name, ..VariantReport::default() };
    for (e, _) in shader.typed.body.exprs.iter() {
        let result = compare(a, b, index(e));
        if !analysis.is_dynamic(e) {
            report.static_total += 1;
        }
        if result == Compared::NotCovered {
            continue;
        }
        if analysis.is_dynamic(e) {
            report.dynamics += 1;
            if result != Compared::Same {
                report.dynamic_changed += 1;
            }
            continue;
        }
        report.statics += 1;
        match result {
            Compared::Control { example, .. } => report.control.push((e, example)),
            Compared::Differs { point, nth, first, second, points } => report
                .violations
                .push((e, format!("point {point} (of {points} differing), evaluation {nth}: {first} vs {second}"))),
            _ => {}
        }
    }
    report
}

/// What happened to one surface shader.
struct ShaderReport<'a> {
    shader: &'a Shader,
    skipped: Option<String>,
    /// Notes (a variant that could not run, the fallback to default map names).
    notes: Vec<String>,
    variants: Vec<VariantReport>,
    exprs: usize,
    millis: u128,
}

impl Checker<'_> {
    /// Runs every variant of `shader`: the skip reason if it cannot run, notes, and the comparison of each variant.
    fn check(&self, shader: &Shader) -> (Option<String>, Vec<String>, Vec<VariantReport>) {
        let mut notes = Vec::new();
        let batch = scene::batch(seed_of(&shader.name));
        let seed = seed_of(&shader.name);
        let lights_a = scene::lights(self.lights, &batch, seed, 0);
        let lights_b = scene::lights(self.lights, &batch, seed, 1);
        let body = &shader.typed.body;
        let defaults: Vec<ExprId> = body.shader.params.iter().filter_map(|p| p.default).collect();

        // Map-name parameters bound to synthetic maps, so the textured paths run too.
        let plain = Instance::new(shader.program.clone(), batch.surface_to_current);
        let mut mapped = plain.clone();
        for p in &body.shader.params {
            let var = &body.vars[p.var];
            let empty_default = p.default.is_some_and(|d| empty_string(body, d));
            if var.ty.base == BaseType::String && var.ty.array.is_none() && !var.is_output() && empty_default {
                mapped.set_param(&var.name, Value::string(&format!("synthetic_{}.tex", var.name)));
            }
        }
        let (base, first) = match run(shader, &mapped, &lights_a, &batch, defaults.clone()) {
            Ok(rec) => (mapped, rec),
            Err(with_maps) => match run(shader, &plain, &lights_a, &batch, defaults.clone()) {
                Ok(rec) => {
                    notes.push(format!("default map names kept (with synthetic maps: {with_maps})"));
                    (plain, rec)
                }
                Err(e) => return (Some(e), notes, Vec::new()),
            },
        };
        let second = match run(shader, &base, &lights_b, &batch, Vec::new()) {
            Ok(rec) => rec,
            Err(e) => return (Some(format!("fails with the second lights: {e}")), notes, Vec::new()),
        };
        let graph = analysis::build(&shader.typed);
        let mut variants = vec![compare_runs("lights".into(), shader, &graph, &SeedSet::lighting(), &first, &second)];

        for p in &body.shader.params {
            let var = &body.vars[p.var];
            if var.is_output() || base.param(&var.name).is_some() {
                continue;
            }
            let Some(default) = p.default.and_then(|d| first.captured.get(&d)) else { continue };
            let Some(changed) = perturb(default) else { continue };
            let edited = base.clone().with_param(&var.name, changed);
            match run(shader, &edited, &lights_a, &batch, Vec::new()) {
                Ok(rec) => {
                    let seeds = SeedSet { editable: [var.name.clone()].into_iter().collect(), ..SeedSet::lighting() };
                    variants.push(compare_runs(format!("edit {}", var.name), shader, &graph, &seeds, &first, &rec));
                }
                Err(e) => notes.push(format!("edit {}: does not run with the changed value: {e}", var.name)),
            }
        }
        (None, notes, variants)
    }
}

fn empty_string(body: &hir::Body, e: ExprId) -> bool {
    match &body.exprs[e] {
        Expr::Literal(hir::Literal::String(s)) => s.is_empty(),
        Expr::Cast { expr, .. } => empty_string(body, *expr),
        _ => false,
    }
}

/// Whether a violation is on the expected list.
fn expected(shader: &str, variant: &str, place: &str) -> Option<usize> {
    EXPECTED_UNSOUND.iter().position(|(s, v, p)| *s == shader && *v == variant && place.contains(p))
}

#[test]
fn static_expressions_keep_their_values_when_editable_inputs_change() {
    let start = Instant::now();
    let corpus = Corpus::load();
    let loaded = start.elapsed();
    let lights = LightPrograms::from_corpus(&corpus);
    let checker = Checker { lights: &lights };
    // Surfaces, and the RSL 2.0 classes (which may be surfaces; listed as skipped).
    let surfaces: Vec<&Shader> =
        corpus.shaders.iter().filter(|s| matches!(s.kind, ShaderKind::Surface | ShaderKind::Class)).collect();

    // Shaders are independent: check them on threads, report in corpus order.
    let threads = std::thread::available_parallelism().map_or(4, |n| n.get()).min(16);
    let mut reports: Vec<Option<ShaderReport>> = (0..surfaces.len()).map(|_| None).collect();
    let next = std::sync::atomic::AtomicUsize::new(0);
    std::thread::scope(|scope| {
        let handles: Vec<_> = (0..threads)
            .map(|_| {
                scope.spawn(|| {
                    let mut done = Vec::new();
                    loop {
                        let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                        let Some(shader) = surfaces.get(i) else { break };
                        let t = Instant::now();
                        let (skipped, notes, variants) = match &shader.unusable {
                            Some(why) => (Some(why.clone()), Vec::new(), Vec::new()),
                            None => checker.check(shader),
                        };
                        let exprs = shader.typed.body.exprs.len();
                        done.push((
                            i,
                            ShaderReport { shader, skipped, notes, variants, exprs, millis: t.elapsed().as_millis() },
                        ));
                    }
                    done
                })
            })
            .collect();
        for h in handles {
            for (i, r) in h.join().expect("a checking thread panicked") {
                reports[i] = Some(r);
            }
        }
    });
    let reports: Vec<ShaderReport> = reports.into_iter().map(|r| r.expect("every shader checked")).collect();

    let mut covered = 0;
    let mut skipped = Vec::new();
    let (mut variants, mut statics, mut control, mut dynamics, mut dynamic_changed) = (0, 0, 0, 0, 0);
    let (mut lights_statics, mut lights_static_total) = (0, 0);
    let mut failures = Vec::new();
    let mut still_failing = vec![false; EXPECTED_UNSOUND.len()];
    let mut control_examples = Vec::new();
    let mut control_values = Vec::new();
    println!("shader                          exprs variants  static(control)  dynamic(changed)   ms");
    for r in &reports {
        let s = r.shader;
        if let Some(why) = &r.skipped {
            skipped.push(format!("{} ({}): {why}", s.name, s.path));
            continue;
        }
        covered += 1;
        let st: usize = r.variants.iter().map(|v| v.statics).sum();
        let ct: usize = r.variants.iter().map(|v| v.control.len()).sum();
        let dy: usize = r.variants.iter().map(|v| v.dynamics).sum();
        let dc: usize = r.variants.iter().map(|v| v.dynamic_changed).sum();
        println!(
            "{:<30} {:>6} {:>8} {:>9}({:>5}) {:>10}({:>5}) {:>5}",
            s.name,
            r.exprs,
            r.variants.len(),
            st,
            ct,
            dy,
            dc,
            r.millis
        );
        for note in &r.notes {
            println!("    note: {note}");
        }
        variants += r.variants.len();
        lights_statics += r.variants[0].statics;
        lights_static_total += r.variants[0].static_total;
        statics += st;
        control += ct;
        dynamics += dy;
        dynamic_changed += dc;
        for v in &r.variants {
            for (e, example) in &v.control {
                if let Some(example) = example {
                    control_values.push(format!("{} [{}]: {}: {example}", s.name, v.name, corpus.describe(s, *e)));
                } else if control_examples.len() < 12
                    && !control_examples.iter().any(|c: &String| c.starts_with(&s.name))
                {
                    control_examples.push(format!("{} [{}]: {}", s.name, v.name, corpus.describe(s, *e)));
                }
            }
            for (e, detail) in &v.violations {
                let place = corpus.describe(s, *e);
                let line = format!("{} [{}]: static {place} changed: {detail}", s.name, v.name);
                match expected(&s.name, &v.name, &place) {
                    Some(k) => {
                        still_failing[k] = true;
                        println!("    expected failure: {line}");
                    }
                    None => failures.push(line),
                }
            }
        }
    }
    println!(
        "\n{} surface shaders and classes: {covered} covered, {} skipped; {variants} variants; {statics} static expression \
         comparisons ({control} evaluated a different number of times at some point: control dependences), \
         {dynamics} dynamic ({dynamic_changed} changed); in the lights variant {lights_statics} of the \
         {lights_static_total} static expressions of the covered shaders ran in both runs; corpus loaded in \
         {loaded:?}, total {:?}, shader time {} ms",
        reports.len(),
        skipped.len(),
        start.elapsed(),
        reports.iter().map(|r| r.millis).sum::<u128>()
    );
    println!("skipped:");
    for s in &skipped {
        println!("    {s}");
    }
    println!("control dependences (examples):");
    for c in &control_examples {
        println!("    {c}");
    }
    println!("control dependences where an evaluation both runs made differs ({}):", control_values.len());
    for c in &control_values {
        println!("    {c}");
    }
    assert!(failures.is_empty(), "{} static expression(s) changed:\n{}", failures.len(), failures.join("\n"));
    let fixed: Vec<_> = EXPECTED_UNSOUND
        .iter()
        .zip(&still_failing)
        .filter(|((s, _, _), f)| !s.starts_with("fx_") && !**f)
        .map(|(e, _)| e)
        .collect();
    assert!(fixed.is_empty(), "expected failures that no longer fail (remove them from EXPECTED_UNSOUND): {fixed:?}");
    assert!(covered >= MIN_COVERED_SURFACES, "only {covered} surface shaders covered");
    // The recording works: most static code ran in both runs, and the lights change most dynamic values.
    assert!(lights_statics * 10 >= lights_static_total * 6, "{lights_statics} of {lights_static_total} ran");
    assert!(dynamic_changed * 4 >= dynamics, "{dynamic_changed} of {dynamics} dynamic expressions changed");
}

/// The expressions of `shader` calling the built-in `name`.
fn builtin_calls(shader: &Shader, name: &str) -> Vec<ExprId> {
    shader
        .typed
        .body
        .exprs
        .iter()
        .filter(|(_, e)| matches!(e, Expr::Call { callee: Callee::Builtin { name: n, .. }, .. } if *n == name))
        .map(|(id, _)| id)
        .collect()
}

#[test]
fn dynamic_expressions_do_change_and_unseeded_edits_are_caught() {
    let corpus = Corpus::load();
    let lights = LightPrograms::from_corpus(&corpus);
    let matte = corpus.find("matte").expect("matte");
    let batch = scene::batch(7);
    let inst = Instance::new(matte.program.clone(), batch.surface_to_current);
    let a = run(matte, &inst, &scene::lights(&lights, &batch, 7, 0), &batch, Vec::new()).unwrap();
    let b = run(matte, &inst, &scene::lights(&lights, &batch, 7, 1), &batch, Vec::new()).unwrap();
    let analysis = analysis::analyze(&matte.typed, &SeedSet::lighting(), Options::default());
    let diffuse = builtin_calls(matte, "diffuse");
    assert_eq!(diffuse.len(), 1);
    assert!(analysis.is_dynamic(diffuse[0]), "diffuse(Nf) reads the lights");
    assert!(
        matches!(compare(&a, &b, index(diffuse[0])), Compared::Differs { .. }),
        "diffuse(Nf) changes when the lights change: {:?}",
        compare(&a, &b, index(diffuse[0]))
    );
    let faceforward = builtin_calls(matte, "faceforward");
    assert!(!analysis.is_dynamic(faceforward[0]));
    assert_eq!(compare(&a, &b, index(faceforward[0])), Compared::Same, "Nf does not depend on the lights");

    // Kd changed while the analysis is not told: the check must see static-marked expressions change.
    let edited = inst.clone().with_param("Kd", Value::Float(Lanes::Uniform(0.25)));
    let lights_a = scene::lights(&lights, &batch, 7, 0);
    let c = run(matte, &edited, &lights_a, &batch, Vec::new()).unwrap();
    let graph = analysis::build(&matte.typed);
    let unseeded = compare_runs("edit Kd, not seeded".into(), matte, &graph, &SeedSet::lighting(), &a, &c);
    let changed: Vec<String> = unseeded.violations.iter().map(|(e, _)| corpus.describe(matte, *e)).collect();
    assert!(changed.iter().any(|p| p.contains("`Kd`")), "the reads of Kd change: {changed:?}");
    let seeded = SeedSet { editable: ["Kd".into()].into_iter().collect(), ..SeedSet::lighting() };
    let told = compare_runs("edit Kd".into(), matte, &graph, &seeded, &a, &c);
    assert!(told.violations.is_empty() && told.dynamic_changed > 0);
}

/// Small shaders for paths the corpus exercises rarely or not at all, checked like the corpus (the same lights,
/// the same variants). `EXPECTED_UNSOUND` lists the static-marked expressions known to change.
const FIXTURES: &str = r#"
surface fx_setcomp(matrix texspace = 1; float Kd = 1) {
    matrix m = texspace * 2;
    setcomp(m, 3, 3, 1);
    Ci = Kd * comp(m, 0, 0) * diffuse(faceforward(normalize(N), I));
}
surface fx_derivative_in_light_loop() {
    normal Nf = faceforward(normalize(N), I);
    float a = 0, d = 0;
    illuminance(P, Nf, PI / 8) {
        a = s * s;
        d += Du(a);
    }
    Ci = d;
}
surface fx_random_after_branch(float Kd = 1) {
    float x = 0;
    if (Kd > 0.8)
        x = abs(s);
    Ci = random() + x;
}
surface fx_counts_in_loops(float Kd = 1; float n = 3) {
    normal Nf = faceforward(normalize(N), I);
    float i, k = 0, lit = 0;
    for (i = 0; i < n; i += 1)
        k += i * 2;
    illuminance(P, Nf, PI / 2) {
        lit += 1;
        if (lit > 1)
            continue;
        k += 1;
    }
    Ci = Kd * (k + lit);
}
"#;

#[test]
fn fixtures_for_rare_paths() {
    let corpus = Corpus::load();
    let lights = LightPrograms::from_corpus(&corpus);
    let checker = Checker { lights: &lights };
    let fixtures = Corpus::inline("fixtures", FIXTURES);
    let mut failures = Vec::new();
    let mut still_failing = vec![false; EXPECTED_UNSOUND.len()];
    for shader in &fixtures.shaders {
        assert!(shader.unusable.is_none(), "{}: {:?}", shader.name, shader.unusable);
        let (skipped, notes, variants) = checker.check(shader);
        assert!(skipped.is_none() && notes.is_empty(), "{}: {skipped:?} {notes:?}", shader.name);
        for v in &variants {
            for (e, detail) in &v.violations {
                let place = fixtures.describe(shader, *e);
                let line = format!("{} [{}]: static {place} changed: {detail}", shader.name, v.name);
                match expected(&shader.name, &v.name, &place) {
                    Some(k) => {
                        still_failing[k] = true;
                        println!("expected failure: {line}");
                    }
                    None => failures.push(line),
                }
            }
        }
    }
    assert!(failures.is_empty(), "{} static expression(s) changed:\n{}", failures.len(), failures.join("\n"));
    let fixed: Vec<_> = EXPECTED_UNSOUND
        .iter()
        .zip(&still_failing)
        .filter(|((s, _, _), f)| s.starts_with("fx_") && !**f)
        .map(|(e, _)| e)
        .collect();
    assert!(fixed.is_empty(), "expected failures that no longer fail (remove them from EXPECTED_UNSOUND): {fixed:?}");
}
