//! The specializer end to end on the corpus, by execution: for every usable surface shader,
//! 1. the printer's round trip (`specialize::print_shader`) compiles without errors and renders the same values;
//! 2. the precompute and re-render shaders compile without errors;
//! 3. the precompute shader gives the original's `Ci`/`Oi` (it only adds slot writes), and
//! 4. the re-render shader, given only the slots the precompute wrote (and the renderer's `Ci`/`Oi` start values),
//!    gives the full shader's `Ci`/`Oi` under **different** lights — light edits, moves included — to ≤ 1e-5.
//!
//! Shaders the specializer refuses are counted with their reasons; a floor keeps the coverage honest.

// Shared with the soundness test; this test does not use every helper.
#[allow(dead_code)]
#[path = "soundness_exec/corpus.rs"]
mod corpus;
#[allow(dead_code)]
#[path = "soundness_exec/scene.rs"]
mod scene;

use std::sync::Arc;

use analysis::{Options, SeedSet};
use corpus::Corpus;
use hir::ShaderKind;
use interp::{Globals, Instance, Program, ShadeCall, Value};
use scene::{Batch, LightPrograms, TestEnv, triples};
use specialize::SlotSource;

/// At least this many corpus surfaces must go through all four checks.
const MIN_SPECIALIZED: usize = 45;

fn compile(name: &str, text: &str) -> Result<Arc<Program>, String> {
    match corpus::check_text(name, text) {
        Ok(typed) => Ok(Arc::new(Program::new(Arc::new(typed)))),
        Err(errors) => Err(format!("{}\n{text}", errors.join("\n"))),
    }
}

fn run(
    inst: &Instance,
    globals: &mut Globals,
    batch: &Batch,
    lights: &[Instance],
) -> Result<Vec<(smol_str::SmolStr, Value)>, String> {
    let call = ShadeCall {
        object_to_current: batch.object_to_current,
        lights,
        ..ShadeCall::new(&TestEnv, &batch.grid, &batch.seeds)
    };
    interp::run(inst, globals, &call).map(|r| r.params).map_err(|e| e.to_string())
}

/// The largest error between two colour planes: absolute, relative above 1; NaN against NaN is no error.
fn max_error(a: &[[f32; 3]], b: &[[f32; 3]]) -> f32 {
    let mut worst = 0.0f32;
    for (x, y) in a.iter().zip(b) {
        for k in 0..3 {
            let (p, q) = (x[k], y[k]);
            if p.is_nan() && q.is_nan() {
                continue;
            }
            let e = (p - q).abs() / q.abs().max(1.0);
            worst = worst.max(if e.is_nan() { f32::INFINITY } else { e });
        }
    }
    worst
}

#[test]
fn specialized_shaders_rerender_what_the_full_shader_renders() {
    let corpus = Corpus::load();
    let programs = LightPrograms::from_corpus(&corpus);
    let mut passed = Vec::new();
    let mut refused: Vec<String> = Vec::new();
    let mut failures: Vec<String> = Vec::new();
    for (k, shader) in corpus.shaders.iter().enumerate() {
        if shader.kind != ShaderKind::Surface || shader.unusable.is_some() {
            continue;
        }
        let seed = 1000 + k as u64;
        let batch = scene::batch(seed);
        // The precompute sees only a narrow spot, which leaves most points unlit: the slots the re-render reads
        // inside light loops must still hold values there (the precompute writes them before the loop).
        let mut lights0 = scene::lights(&programs, &batch, seed, 0);
        lights0.retain(|l| l.program.name() == "spotlight");
        for l in &mut lights0 {
            l.set_param("coneangle", Value::float(0.03));
            l.set_param("conedeltaangle", Value::float(0.01));
        }
        let lights1 = scene::lights(&programs, &batch, seed, 1);
        let original = Instance::new(shader.program.clone(), batch.surface_to_current);
        let mut g_full0 = batch.globals.clone();
        let mut g_full1 = batch.globals.clone();
        let full0 = run(&original, &mut g_full0, &batch, &lights0);
        let full1 = run(&original, &mut g_full1, &batch, &lights1);
        if let Err(e) = full0.and(full1) {
            refused.push(format!("{}: the original does not run here: {e}", shader.name));
            continue;
        }
        // 1. The printer's round trip.
        let printed = specialize::print_shader(&shader.typed);
        let reprinted = match compile(&shader.name, &printed) {
            Ok(p) => p,
            Err(e) => {
                failures.push(format!("{}: the printed shader does not compile: {e}", shader.name));
                continue;
            }
        };
        let mut g = batch.globals.clone();
        if let Err(e) = run(&Instance::new(reprinted, batch.surface_to_current), &mut g, &batch, &lights0) {
            failures.push(format!("{}: the printed shader fails: {e}", shader.name));
            continue;
        }
        let err = max_error(&triples(&g, "Ci"), &triples(&g_full0, "Ci"));
        if err > 0.0 {
            failures.push(format!("{}: the printed shader renders differently (error {err})", shader.name));
            continue;
        }
        // 2. Specialize and compile both shaders.
        let analysis = analysis::analyze(&shader.typed, &SeedSet::lighting(), Options::default());
        let spec = match specialize::specialize(&shader.typed, &analysis) {
            Ok(s) => s,
            Err(e) => {
                refused.push(format!("{}: {e}", shader.name));
                continue;
            }
        };
        let (pre, re) =
            match (compile(&spec.precompute_name, &spec.precompute), compile(&spec.rerender_name, &spec.rerender)) {
                (Ok(a), Ok(b)) => (a, b),
                (Err(e), _) | (_, Err(e)) => {
                    failures.push(format!("{}: a specialized shader does not compile: {e}", shader.name));
                    continue;
                }
            };
        // 3. The precompute renders the original and fills the slots.
        let mut g_pre = batch.globals.clone();
        let slots = match run(&Instance::new(pre, batch.surface_to_current), &mut g_pre, &batch, &lights0) {
            Ok(p) => p,
            Err(e) => {
                failures.push(format!("{}: the precompute fails: {e}", shader.name));
                continue;
            }
        };
        let err = max_error(&triples(&g_pre, "Ci"), &triples(&g_full0, "Ci"))
            .max(max_error(&triples(&g_pre, "Oi"), &triples(&g_full0, "Oi")));
        if err > 1e-6 {
            failures.push(format!("{}: the precompute changes the image (error {err})", shader.name));
            continue;
        }
        // 4. The re-render from the slots alone, under the other lights.
        let mut re_inst = Instance::new(re, batch.surface_to_current);
        let mut g_re = Globals::new(batch.globals.n);
        for name in ["Ci", "Oi"] {
            if let Some(v) = batch.globals.get(name) {
                g_re.set(name, v.clone());
            }
        }
        for slot in &spec.slots {
            let value = slots.iter().find(|(n, _)| *n == slot.name()).map(|(_, v)| v.clone());
            let Some(value) = value else {
                failures.push(format!("{}: slot {} was not written", shader.name, slot.name()));
                continue;
            };
            match &slot.source {
                SlotSource::Global(g) => g_re.set(g, value),
                SlotSource::Expr { .. } | SlotSource::Space { .. } => re_inst.set_param(&slot.name(), value),
            }
        }
        if let Err(e) = run(&re_inst, &mut g_re, &batch, &lights1) {
            failures.push(format!("{}: the re-render fails: {e}\n{}", shader.name, spec.rerender));
            continue;
        }
        let err = max_error(&triples(&g_re, "Ci"), &triples(&g_full1, "Ci"))
            .max(max_error(&triples(&g_re, "Oi"), &triples(&g_full1, "Oi")));
        if err > 1e-5 {
            failures.push(format!(
                "{}: the re-render differs from the full render by {err}\n{}",
                shader.name, spec.rerender
            ));
            continue;
        }
        passed.push((shader.name.clone(), spec.slots.len()));
    }
    eprintln!("specialized and re-rendered exactly: {} surfaces", passed.len());
    for (name, slots) in &passed {
        eprintln!("  {name}: {slots} slots");
    }
    eprintln!("refused ({}):", refused.len());
    for r in &refused {
        eprintln!("  {r}");
    }
    assert!(failures.is_empty(), "{} failures:\n{}", failures.len(), failures.join("\n\n"));
    assert!(passed.len() >= MIN_SPECIALIZED, "only {} surfaces specialized", passed.len());
}

/// Snapshots of what a compiler developer reads: for every corpus surface the specializer takes, the slot layout,
/// the precompute shader and the re-render shader, and (`…__wgsl`) the WGSL module of the re-render shader lit by
/// a point light and an ambient light as the GPU runs it, or the back end's refusals with their reasons
/// (`INSTA_UPDATE=always cargo test --test specialize_exec` after reading the diff).
#[test]
fn snapshots_of_every_specialized_corpus_surface() {
    let corpus = Corpus::load();
    let lights: Vec<&hir::TypedShader> =
        ["pointlight", "ambientlight"].iter().map(|n| &*corpus.find(n).expect("standard light").typed).collect();
    let mut count = 0;
    for shader in &corpus.shaders {
        if shader.kind != ShaderKind::Surface || shader.unusable.is_some() {
            continue;
        }
        let analysis = analysis::analyze(&shader.typed, &SeedSet::lighting(), Options::default());
        let Ok(spec) = specialize::specialize(&shader.typed, &analysis) else { continue };
        let layout: Vec<String> = spec
            .slots
            .iter()
            .map(|s| match &s.source {
                SlotSource::Global(g) => format!("{}: {} = {g} on entry", s.name(), s.ty),
                SlotSource::Expr { .. } => format!("{}: {}", s.name(), s.ty),
                SlotSource::Space { matrix, .. } => format!("{}: {} = {matrix} on entry", s.name(), s.ty),
            })
            .collect();
        let text = format!(
            "// slots\n{}\n\n// precompute\n{}\n// re-render\n{}",
            layout.join("\n"),
            spec.precompute,
            spec.rerender
        );
        let stem = shader.path.trim_start_matches("corpus/shaders/").trim_end_matches(".sl").replace('/', "__");
        let name = if stem.ends_with(&shader.name) { stem } else { format!("{stem}__{}", shader.name) };
        insta::assert_snapshot!(name.clone(), text);
        let rerender = corpus::check_text(&spec.rerender_name, &spec.rerender)
            .unwrap_or_else(|e| panic!("{name}: the re-render shader does not check: {e:?}"));
        insta::assert_snapshot!(format!("{name}__wgsl"), wgsl_text(&rerender, &lights));
        count += 1;
    }
    assert!(count >= MIN_SPECIALIZED, "{count} snapshots");
}

/// The shader part of the WGSL module for `shader` lit by `lights` (the prelude is the same in every module), or
/// the back end's refusals, one per line.
fn wgsl_text(shader: &hir::TypedShader, lights: &[&hir::TypedShader]) -> String {
    match wgsl::generate(shader, lights, &wgsl::Options::default()) {
        Ok(module) => {
            let prelude = wgsl::prelude();
            module.source.strip_prefix(prelude.as_str()).expect("modules start with the prelude").to_string()
        }
        Err(items) => {
            let lines: Vec<String> = items.iter().map(|u| format!("refused: {}", u.reason)).collect();
            format!("// not on the GPU:\n{}\n", lines.join("\n"))
        }
    }
}
