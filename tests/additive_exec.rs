//! Light caching by contribution is exact for the corpus surfaces `specialize::light_additivity_with` proves
//! additive for the test's lights (which read no surface parameter with `surface()`),
//! by execution: each such surface — and its re-render program, run from the slots its precompute wrote, which is
//! what the re-render engine analyses — rendered with all the lights gives what its render with no lights plus,
//! for every light, its render with that light alone minus the unlit one gives (`Ci` and `Oi`, to 1e-4, relative
//! above 1), under two different sets of lights.
//!
//! The test prints how many surfaces are additive and why the others are not, and how many of those refused
//! measurably break the sum here (the proof is conservative: the others are refusals it could not avoid).

// Shared with the soundness test; this test does not use every helper.
#[allow(dead_code)]
#[path = "soundness_exec/corpus.rs"]
mod corpus;
#[allow(dead_code)]
#[path = "soundness_exec/scene.rs"]
mod scene;

use std::collections::BTreeMap;
use std::sync::Arc;

use analysis::{Options, SeedSet};
use corpus::Corpus;
use hir::{ShaderKind, TypedShader};
use interp::{Globals, Instance, Program, ShadeCall, Value};
use scene::{Batch, LightPrograms, TestEnv, triples};
use specialize::{Additivity, SlotSource, SurfaceReads};

/// Largest error of `all` against `none + Σ (single − none)`, relative above 1.
const TOLERANCE: f32 = 1e-4;
/// At least this many corpus surfaces must be proven additive (and pass).
const MIN_ADDITIVE: usize = 40;

fn compile(name: &str, text: &str) -> Result<Arc<TypedShader>, String> {
    corpus::check_text(name, text).map(Arc::new).map_err(|errors| errors.join("\n"))
}

/// `Ci` and `Oi` of one run.
#[derive(Clone)]
struct Outputs([Vec<[f32; 3]>; 2]);

/// Runs `inst` from the globals `start` with `lights`: its outputs, and its parameters after the run.
fn run(
    inst: &Instance,
    start: &Globals,
    batch: &Batch,
    lights: &[Instance],
) -> Result<(Outputs, Vec<(smol_str::SmolStr, Value)>), String> {
    let call = ShadeCall {
        object_to_current: batch.object_to_current,
        lights,
        ..ShadeCall::new(&TestEnv, &batch.grid, &batch.seeds)
    };
    let mut g = start.clone();
    let params = interp::run(inst, &mut g, &call).map_err(|e| e.to_string())?.params;
    Ok((Outputs([triples(&g, "Ci"), triples(&g, "Oi")]), params))
}

/// The largest error between the render with all `lights` and the sum of the single-light contributions.
fn additivity_error(
    shade: &dyn Fn(&[Instance]) -> Result<Outputs, String>,
    lights: &[Instance],
) -> Result<f32, String> {
    let all = shade(lights)?;
    let none = shade(&[])?;
    let mut predicted = none.clone();
    for light in lights {
        let single = shade(std::slice::from_ref(light))?;
        for ((p, s), n) in predicted.0.iter_mut().zip(&single.0).zip(&none.0) {
            for ((p, s), n) in p.iter_mut().zip(s).zip(n) {
                for k in 0..3 {
                    p[k] += s[k] - n[k];
                }
            }
        }
    }
    let mut worst = 0.0f32;
    for (p, a) in predicted.0.iter().zip(&all.0) {
        for (p, a) in p.iter().zip(a) {
            for k in 0..3 {
                if p[k].is_nan() && a[k].is_nan() {
                    continue;
                }
                let e = (p[k] - a[k]).abs() / a[k].abs().max(1.0);
                worst = worst.max(if e.is_nan() { f32::INFINITY } else { e });
            }
        }
    }
    Ok(worst)
}

/// The re-render program of a surface and how to shade with it from the slots its precompute wrote.
struct Rerender {
    typed: Arc<TypedShader>,
    instance: Instance,
    start: Globals,
}

/// Specializes `typed`, runs the precompute with `lights` and binds the slots to the re-render program.
fn rerender(typed: &TypedShader, batch: &Batch, lights: &[Instance]) -> Result<Option<Rerender>, String> {
    let analysis = analysis::analyze(typed, &SeedSet::lighting(), Options::default());
    let Ok(spec) = specialize::specialize(typed, &analysis) else { return Ok(None) };
    let pre = Instance::new(
        Arc::new(Program::new(compile(&spec.precompute_name, &spec.precompute)?)),
        batch.surface_to_current,
    );
    let re_typed = compile(&spec.rerender_name, &spec.rerender)?;
    let (_, slots) = run(&pre, &batch.globals, batch, lights)?;
    let mut instance = Instance::new(Arc::new(Program::new(re_typed.clone())), batch.surface_to_current);
    let mut start = Globals::new(batch.globals.n);
    for name in ["Ci", "Oi"] {
        if let Some(v) = batch.globals.get(name) {
            start.set(name, v.clone());
        }
    }
    for slot in &spec.slots {
        let value = slots.iter().find(|(n, _)| *n == slot.name()).map(|(_, v)| v.clone());
        let value = value.ok_or_else(|| format!("slot {} was not written", slot.name()))?;
        match &slot.source {
            SlotSource::Global(g) => start.set(g, value),
            SlotSource::Expr { .. } | SlotSource::Space { .. } => instance.set_param(&slot.name(), value),
        }
    }
    Ok(Some(Rerender { typed: re_typed, instance, start }))
}

fn reason(verdict: &Additivity) -> Option<&str> {
    match verdict {
        Additivity::Additive => None,
        Additivity::NotAdditive { reason, .. } => Some(reason),
    }
}

#[test]
fn additive_surfaces_render_the_sum_of_their_single_light_contributions() {
    let corpus = Corpus::load();
    let programs = LightPrograms::from_corpus(&corpus);
    let mut additive: Vec<String> = Vec::new();
    let mut refused: BTreeMap<String, Vec<String>> = BTreeMap::new();
    let mut refused_and_broken = 0;
    let mut rerender_counts = (0, 0);
    let mut disagreements: Vec<String> = Vec::new();
    let mut failures: Vec<String> = Vec::new();
    let mut skipped: Vec<String> = Vec::new();
    // What the test's lights read of the surfaces with `surface()`, as the engine asks of a scene's lights.
    let reads = SurfaceReads::of_lights(
        [&programs.ambient, &programs.point, &programs.distant, &programs.spot]
            .into_iter()
            .chain(&programs.studio)
            .map(|p| &*p.typed),
    );
    for (k, shader) in corpus.shaders.iter().enumerate() {
        if shader.kind != ShaderKind::Surface || shader.unusable.is_some() {
            continue;
        }
        let seed = 2000 + k as u64;
        let batch = scene::batch(seed);
        let light_sets = [scene::lights(&programs, &batch, seed, 0), scene::lights(&programs, &batch, seed, 1)];
        let original = Instance::new(shader.program.clone(), batch.surface_to_current);
        let shade = |lights: &[Instance]| run(&original, &batch.globals, &batch, lights).map(|(o, _)| o);
        let verdict = specialize::light_additivity_with(&shader.typed, &reads);
        let mut errors = Vec::new();
        for lights in &light_sets {
            match additivity_error(&shade, lights) {
                Ok(e) => errors.push(e),
                Err(e) => {
                    skipped.push(format!("{}: does not run here: {e}", shader.name));
                    break;
                }
            }
        }
        if errors.len() < light_sets.len() {
            continue;
        }
        let worst = errors.iter().copied().fold(0.0, f32::max);
        match &verdict {
            Additivity::Additive if worst > TOLERANCE => failures.push(format!(
                "{} ({}): proven additive, but all lights differ from the sum of single lights by {worst}",
                shader.name, shader.path
            )),
            Additivity::Additive => additive.push(shader.name.clone()),
            Additivity::NotAdditive { reason, expr, .. } => {
                let at = expr.map(|e| format!(" [{}]", corpus.describe(shader, e))).unwrap_or_default();
                let breaks = if worst > TOLERANCE {
                    refused_and_broken += 1;
                    format!(" (breaks the sum by {worst:.3})")
                } else {
                    String::new()
                };
                refused.entry(reason.clone()).or_default().push(format!("{}{at}{breaks}", shader.name));
            }
        }

        // The re-render program, as the engine analyses it, shaded from its slots.
        let re = match rerender(&shader.typed, &batch, &light_sets[1]) {
            Ok(Some(re)) => re,
            Ok(None) => continue,
            Err(e) => {
                failures.push(format!("{}: the specialized shaders do not run: {e}", shader.name));
                continue;
            }
        };
        let re_verdict = specialize::light_additivity_with(&re.typed, &reads);
        if reason(&verdict).is_some() != reason(&re_verdict).is_some() {
            disagreements.push(format!(
                "{}: the surface is {}, its re-render program {}",
                shader.name,
                reason(&verdict).unwrap_or("additive"),
                reason(&re_verdict).unwrap_or("additive")
            ));
        }
        if re_verdict != Additivity::Additive {
            rerender_counts.1 += 1;
            continue;
        }
        rerender_counts.0 += 1;
        let shade_re = |lights: &[Instance]| run(&re.instance, &re.start, &batch, lights).map(|(o, _)| o);
        for lights in &light_sets {
            match additivity_error(&shade_re, lights) {
                Ok(e) if e > TOLERANCE => failures.push(format!(
                    "{}: the re-render program is proven additive, but all lights differ from the sum of single \
                     lights by {e}",
                    shader.name
                )),
                Ok(_) => {}
                Err(e) => failures.push(format!("{}: the re-render program fails: {e}", shader.name)),
            }
        }
    }
    let refused_count: usize = refused.values().map(Vec::len).sum();
    eprintln!("additive surfaces: {} (sums checked under two light sets)", additive.len());
    eprintln!("  {}", additive.join(", "));
    eprintln!("not additive: {refused_count} ({refused_and_broken} of them measurably break the sum here)");
    for (why, names) in &refused {
        eprintln!("  {} × {why}\n      {}", names.len(), names.join("\n      "));
    }
    eprintln!("re-render programs: {} additive, {} not", rerender_counts.0, rerender_counts.1);
    for d in &disagreements {
        eprintln!("  {d}");
    }
    for s in &skipped {
        eprintln!("skipped: {s}");
    }
    assert!(failures.is_empty(), "{} failures:\n{}", failures.len(), failures.join("\n"));
    assert!(additive.len() >= MIN_ADDITIVE, "only {} surfaces proven additive", additive.len());
}
