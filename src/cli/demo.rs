//! `relit demo`: the production-like corpus scene end to end, printed in the form of the thesis' Table 6.1 — the
//! full render with all 7 lights, a re-render of all 7 lights from the deep framebuffer, and a re-render of the one
//! edited light with the others' results cached — each with its time, its speed-up over the full render and its
//! largest error against the full render of the same edit. The images land in the output folder.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use rerender::edit::Edit;
use rerender::engine::{Engine, EngineOptions, Frame};

pub struct DemoOptions {
    pub scene: PathBuf,
    pub include_paths: Vec<PathBuf>,
    pub out: PathBuf,
    pub threads: Option<usize>,
    /// Timed repetitions of each preview row (the median is shown).
    pub repeats: usize,
}

/// The edit the demo makes: the key light brighter and warmer, and moved (an artist's typical tweak).
const EDITS: &[&str] = &["key.intensity=2.2", "key.lightcolor=[1 0.85 0.7]", "key.from=[-2.2 3.8 -2.9]"];

pub fn run(options: DemoOptions) -> i32 {
    match demo(&options) {
        Ok(table) => {
            print!("{table}");
            0
        }
        Err(e) => {
            eprintln!("error: {e}");
            1
        }
    }
}

struct Row {
    name: &'static str,
    ms: f64,
    error: Option<f64>,
    note: String,
}

fn demo(options: &DemoOptions) -> Result<String, String> {
    std::fs::create_dir_all(&options.out).map_err(|e| format!("cannot create {}: {e}", options.out.display()))?;
    let dfb = options.out.join("production.dfb.exr");
    let t = Instant::now();
    super::precompute::precompute_file(&options.scene, &options.include_paths, &dfb, options.threads, true)?;
    let precompute_ms = t.elapsed().as_secs_f64() * 1e3;

    let edits: Vec<Edit> = EDITS.iter().map(|e| Edit::parse(e).map_err(|x| x.to_string())).collect::<Result<_, _>>()?;
    // The full render of the edited scene: the host renderer, all lights.
    let mut loaded = render::load_scene(&options.scene, &options.include_paths).map_err(|e| e.to_string())?;
    let (full_ci, full_oi, full_time) =
        rerender::verify::reference_render(&mut loaded, &edits, options.threads).map_err(|e| e.to_string())?;
    write_png(&options.out.join("full.png"), loaded.scene.options.format.xres, &full_ci, &full_oi)?;

    let engine_options = EngineOptions { include_paths: options.include_paths.clone(), threads: options.threads };
    let t = Instant::now();
    let mut engine = Engine::open(&dfb, &engine_options).map_err(|e| e.to_string())?;
    let open_ms = t.elapsed().as_secs_f64() * 1e3;
    let repeats = options.repeats.max(1);
    // Every timed frame is a new edit (the artist drags the key's intensity), so the edited light always runs;
    // the first is the edit of the full render, which the error is measured against.
    let time = |engine: &mut Engine, cache: bool| -> Result<(f64, Frame), String> {
        engine.set_light_cache(cache);
        let mut times = Vec::new();
        let mut first = None;
        for k in 0..repeats {
            let mut edits = edits.clone();
            if k > 0 {
                edits[0] =
                    Edit::parse(&format!("key.intensity={}", 2.2 + 0.01 * k as f64)).map_err(|e| e.to_string())?;
            }
            let frame = engine.render(&edits).map_err(|e| e.to_string())?;
            times.push(frame.stats.wall.as_secs_f64() * 1e3);
            first.get_or_insert(frame);
        }
        Ok((rerender::verify::median(times), first.expect("one repeat")))
    };
    let (all_ms, all_frame) = time(&mut engine, false)?;
    let (one_ms, one_frame) = time(&mut engine, true)?;
    write_png(&options.out.join("preview.png"), one_frame.width, &one_frame.ci, &one_frame.oi)?;
    let err = |f: &Frame| rerender::verify::compare(f, &full_ci, &full_oi).0;
    let full_ms = full_time.as_secs_f64() * 1e3;
    let rows = [
        Row { name: "full render, 7 lights (host renderer)", ms: full_ms, error: Some(0.0), note: String::new() },
        Row {
            name: "re-render, all 7 lights (CPU)",
            ms: all_ms,
            error: Some(err(&all_frame)),
            note: format!("{} light evaluations", all_frame.stats.lights_run),
        },
        Row {
            name: "one light + cache (CPU)",
            ms: one_ms,
            error: Some(err(&one_frame)),
            note: format!(
                "{} lights run, {} from the cache",
                one_frame.stats.lights_run, one_frame.stats.lights_cached
            ),
        },
        gpu_row(&mut engine, &edits, repeats, &full_ci, &full_oi),
    ];
    let mut out = String::new();
    let _ = writeln!(
        out,
        "relit demo — {} ({}×{}, {} lights)",
        options.scene.display(),
        engine.width(),
        engine.height(),
        loaded.scene.lights.len()
    );
    let _ = writeln!(out, "edit: {}", EDITS.join(", "));
    let _ = writeln!(
        out,
        "precompute (specialize + render + deep framebuffer): {precompute_ms:.0} ms; engine open (compile, first frame, light cache): {open_ms:.0} ms\n"
    );
    let _ = writeln!(out, "| | time | speed-up | max error vs full render | |\n|---|---|---|---|---|");
    for r in &rows {
        let (time, speedup) = if r.ms.is_nan() {
            ("—".to_string(), "—".to_string())
        } else {
            (format!("{:.1} ms", r.ms), format!("{:.1}×", full_ms / r.ms))
        };
        let error = r.error.map_or("—".to_string(), |e| format!("{e:.1e}"));
        let _ = writeln!(out, "| {} | {time} | {speedup} | {error} | {} |", r.name, r.note);
    }
    let (summed, others): (Vec<_>, Vec<_>) =
        engine.material_additivity().into_iter().partition(|(_, a)| *a == specialize::Additivity::Additive);
    let names = |v: &[(String, specialize::Additivity)]| v.iter().map(|(n, _)| format!("`{n}`")).collect::<Vec<_>>();
    let _ = writeln!(
        out,
        "\nOne light + cache: {} keep each light's contribution per pixel (proven sums of per-light terms), so an \
         edit runs the edited light alone",
        if summed.is_empty() { "no material".to_string() } else { names(&summed).join(", ") }
    );
    for (name, why) in &others {
        if let specialize::Additivity::NotAdditive { reason, .. } = why {
            let _ = writeln!(out, "  `{name}` keeps the lights' results instead (exact for any shader): {reason}");
        }
    }
    let _ = writeln!(
        out,
        "\nMeasured in one run on this machine ({} logical CPUs, {} build); preview times are medians of {repeats}. Images: {}",
        std::thread::available_parallelism().map_or(0, |n| n.get()),
        if cfg!(debug_assertions) { "debug" } else { "release" },
        options.out.display()
    );
    Ok(out)
}

/// The GPU row: the same edits on the GPU re-render engine (lavapipe without a GPU), saying which materials
/// ran on the CPU instead and why; "not available" with the reason where there is no adapter. Named "one light +
/// cache (GPU)" when some material's frame was combined from per-light contributions kept on the GPU (additive
/// materials: each timed edit dispatches the edited light alone).
fn gpu_row(engine: &mut Engine, edits: &[Edit], repeats: usize, full_ci: &[[f32; 3]], full_oi: &[[f32; 3]]) -> Row {
    let ctx = match gpu::GpuContext::new() {
        Ok(c) => std::sync::Arc::new(c),
        Err(e) => {
            return Row {
                name: "re-render on the GPU",
                ms: f64::NAN,
                error: None,
                note: format!("not available: {e}"),
            };
        }
    };
    engine.attach_gpu(ctx);
    let mut times = Vec::new();
    let (mut first, mut last) = (None, None);
    let mut cached_materials = 0;
    // The first frame compiles the kernels: timed frames come after it.
    for k in 0..=repeats {
        let mut edits = edits.to_vec();
        if k > 0
            && let Ok(e) = Edit::parse(&format!("key.intensity={}", 2.2 + 0.01 * k as f64))
        {
            edits[0] = e;
        }
        match engine.render_gpu(&edits) {
            Ok(frame) => {
                if k > 0 {
                    times.push(frame.stats.wall.as_secs_f64() * 1e3);
                    cached_materials = cached_materials.max(engine.gpu_contribution_materials().len());
                }
                last = Some(frame.stats);
                first.get_or_insert(frame);
            }
            Err(e) => {
                return Row { name: "re-render on the GPU", ms: f64::NAN, error: None, note: format!("failed: {e}") };
            }
        }
    }
    let frame = first.expect("one frame");
    let stats = last.expect("one frame");
    let fallbacks = engine.gpu_fallbacks();
    let adapter = engine.gpu_adapter().unwrap_or("?").to_string();
    let mut note = if fallbacks.is_empty() {
        format!("every material on the GPU ({adapter})")
    } else {
        // Materials grouped by their first refused construct (one light's lookup often refuses them all).
        let mut groups: Vec<(String, Vec<String>)> = Vec::new();
        for f in fallbacks {
            let why = f.reasons.first().cloned().unwrap_or_default();
            match groups.iter_mut().find(|(w, _)| *w == why) {
                Some((_, names)) => names.push(format!("`{}`", f.shader)),
                None => groups.push((why, vec![format!("`{}`", f.shader)])),
            }
        }
        let which: Vec<String> = groups.iter().map(|(why, names)| format!("{}: {why}", names.join(", "))).collect();
        format!(
            "{} of {} materials fell back to the CPU ({adapter}): {}",
            fallbacks.len(),
            engine.scene().materials.len(),
            which.join("; ")
        )
    };
    if cached_materials > 0 {
        note.push_str(&format!(
            "; {cached_materials} material(s) keep per-light contributions on the GPU; last frame: {} lights run, {} from the caches",
            stats.lights_run, stats.lights_cached
        ));
    }
    let all_fell_back = !fallbacks.is_empty() && stats.gpu_materials == 0;
    let name = if cached_materials > 0 {
        "one light + cache (GPU)"
    } else if all_fell_back {
        // Every material ran on the CPU path (with its caches): the row times the GPU engine, not the GPU.
        "GPU path (every material on the CPU)"
    } else {
        "re-render on the GPU, all lights"
    };
    Row {
        name,
        ms: rerender::verify::median(times),
        error: Some(rerender::verify::compare(&frame, full_ci, full_oi).0),
        note,
    }
}

fn write_png(path: &Path, width: u32, ci: &[[f32; 3]], oi: &[[f32; 3]]) -> Result<(), String> {
    let height = ci.len() as u32 / width.max(1);
    let plane = |k: usize| ci.iter().map(|c| c[k]).collect::<Vec<f32>>();
    let alpha = oi.iter().map(|o| (o[0] + o[1] + o[2]) / 3.0).collect();
    let image = texture::Image::new(
        width as usize,
        height as usize,
        vec![("R".into(), plane(0)), ("G".into(), plane(1)), ("B".into(), plane(2)), ("A".into(), alpha)],
    )
    .map_err(|e| e.to_string())?;
    texture::write_png(path, &image, &texture::Quantize::EIGHT_BIT).map_err(|e| e.to_string())
}
