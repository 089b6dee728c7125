//! `relit verify`: is the preview the image a full render gives? Precompute a scene once, then for N random
//! edits render the reference with the host renderer on the edited RIB scene and the preview from the cache, and
//! compare them pixel by pixel.
//!
//! An edit changes one light: some of its parameters within sensible ranges (floats the RIB gives scaled by
//! 0.5–2, angles by 0.8–1.2, an unset `intensity` set to 0.3–2, colours drawn in [0.2, 1]³) and/or a move (its
//! transform rotated by up to ±20° about a random axis through the world origin and translated by up to one unit
//! per axis). The same [`Edit`]s are applied to the RIB scene's light (parameter list and `shader.to_world`) and
//! to the engine's, so both sides bind them the same way.
//!
//! The error of a channel value is `|preview − reference|`, divided by `|reference|` where that exceeds 1 (the
//! issue's "relative for values above 1"); a NaN/Inf in the preview where the reference is finite is an infinite
//! error. `max_abs_error` is the largest over every pixel and every `Ci`/`Oi` channel of every edit, `rmse` the
//! root mean square of the plain differences.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use smol_str::SmolStr;

use crate::Error;
use crate::edit::{Edit, EditValue};
use crate::engine::{Engine, EngineOptions, Frame};
use crate::gpu_backend::GpuContext;
use std::sync::Arc;

/// What `relit verify` was asked.
#[derive(Clone, Default)]
pub struct VerifyOptions {
    pub scene: PathBuf,
    pub include_paths: Vec<PathBuf>,
    pub edits: usize,
    pub seed: u64,
    pub threads: Option<usize>,
    /// Where the deep framebuffer is written (a temporary file when `None`).
    pub dfb: Option<PathBuf>,
    /// Also preview every edit on the GPU path (`Engine::render_gpu`) and compare it with the reference and
    /// with the CPU preview.
    pub gpu: Option<Arc<GpuContext>>,
}

/// One edit's GPU preview.
#[derive(Debug, Clone)]
pub struct GpuEditReport {
    pub max_abs_error: f64,
    pub rmse: f64,
    /// A frame with the modules compiled (the second frame of the edit).
    pub frame: Duration,
    /// Against the CPU preview: the error measure of [`compare`] (relative above 1) and the plain max |GPU − CPU|.
    pub vs_cpu: f64,
    pub vs_cpu_abs: f64,
    pub gpu_materials: u64,
    pub cpu_fallback_materials: u64,
}

/// Writes the deep framebuffer of `scene` (with `include_paths`) to `out`: `relit precompute`.
pub type Precompute<'a> = &'a dyn Fn(&Path, &[PathBuf], &Path) -> Result<(), String>;

/// One edit's comparison.
#[derive(Debug, Clone)]
pub struct EditReport {
    pub edits: Vec<Edit>,
    pub max_abs_error: f64,
    pub rmse: f64,
    /// The preview (light cache on).
    pub frame: Duration,
    /// The same preview evaluating every light.
    pub frame_all_lights: Duration,
    /// Max error of the cached preview against evaluating every light (`compare`'s measure): 0 for light-result
    /// caching, round-off for contribution caching.
    pub cache_error: f64,
    pub reference: Duration,
    /// Max error between the preview and the unedited image (the edit did change something when > 0).
    pub change: f64,
    /// The GPU preview, when asked.
    pub gpu: Option<GpuEditReport>,
}

#[derive(Debug, Clone)]
pub struct VerifyReport {
    pub scene: PathBuf,
    pub reports: Vec<EditReport>,
    pub precompute: Duration,
    pub open: Duration,
    /// The GPU adapter, when the GPU path ran.
    pub gpu_adapter: Option<String>,
    /// Materials the GPU path rendered on the CPU (of the unedited frame), with the reasons.
    pub gpu_fallbacks: Vec<crate::Fallback>,
    /// The unedited scene's first GPU frame: module generation and pipeline compilation included.
    pub gpu_first_frame: Option<Duration>,
}

impl VerifyReport {
    pub fn max_abs_error(&self) -> f64 {
        self.reports.iter().map(|r| r.max_abs_error).fold(0.0, f64::max)
    }

    /// Over all edits (each edit's mean square weighted equally: every frame has the same pixels).
    pub fn rmse(&self) -> f64 {
        if self.reports.is_empty() {
            return 0.0;
        }
        (self.reports.iter().map(|r| r.rmse * r.rmse).sum::<f64>() / self.reports.len() as f64).sqrt()
    }

    pub fn frame_ms_median(&self) -> f64 {
        median(self.reports.iter().map(|r| r.frame.as_secs_f64() * 1e3).collect())
    }

    pub fn all_lights_ms_median(&self) -> f64 {
        median(self.reports.iter().map(|r| r.frame_all_lights.as_secs_f64() * 1e3).collect())
    }

    fn gpu_reports(&self) -> impl Iterator<Item = &GpuEditReport> {
        self.reports.iter().filter_map(|r| r.gpu.as_ref())
    }

    pub fn gpu_max_abs_error(&self) -> f64 {
        self.gpu_reports().map(|r| r.max_abs_error).fold(0.0, f64::max)
    }

    pub fn gpu_rmse(&self) -> f64 {
        let v: Vec<f64> = self.gpu_reports().map(|r| r.rmse * r.rmse).collect();
        if v.is_empty() { 0.0 } else { (v.iter().sum::<f64>() / v.len() as f64).sqrt() }
    }

    pub fn gpu_frame_ms_median(&self) -> f64 {
        median(self.gpu_reports().map(|r| r.frame.as_secs_f64() * 1e3).collect())
    }

    /// GPU against CPU previews: (relative above 1, plain max abs difference).
    pub fn gpu_vs_cpu(&self) -> (f64, f64) {
        (
            self.gpu_reports().map(|r| r.vs_cpu).fold(0.0, f64::max),
            self.gpu_reports().map(|r| r.vs_cpu_abs).fold(0.0, f64::max),
        )
    }

    pub fn reference_ms_median(&self) -> f64 {
        median(self.reports.iter().map(|r| r.reference.as_secs_f64() * 1e3).collect())
    }
}

pub fn median(mut v: Vec<f64>) -> f64 {
    if v.is_empty() {
        return 0.0;
    }
    v.sort_by(f64::total_cmp);
    let m = v.len() / 2;
    if v.len() % 2 == 1 { v[m] } else { (v[m - 1] + v[m]) / 2.0 }
}

/// Max error and RMSE of a preview against a reference (see the module comment).
pub fn compare(preview: &Frame, reference_ci: &[[f32; 3]], reference_oi: &[[f32; 3]]) -> (f64, f64) {
    let mut max = 0.0f64;
    let mut sum = 0.0f64;
    let mut count = 0usize;
    for (p, r) in [(&preview.ci, reference_ci), (&preview.oi, reference_oi)] {
        for (a, b) in p.iter().zip(r.iter()) {
            for k in 0..3 {
                let (a, b) = (a[k] as f64, b[k] as f64);
                let e = if a.is_finite() && b.is_finite() {
                    (a - b).abs() / b.abs().max(1.0)
                } else if a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()) {
                    0.0
                } else {
                    f64::INFINITY
                };
                max = max.max(e);
                let d = if a.is_finite() && b.is_finite() { a - b } else { 0.0 };
                sum += d * d;
                count += 1;
            }
        }
    }
    (max, if count == 0 { 0.0 } else { (sum / count as f64).sqrt() })
}

/// `n` random edits of the scene's lights (see the module comment), reproducible from `seed`.
pub fn random_edits(loaded: &mut render::LoadedScene, n: usize, seed: u64) -> Result<Vec<Vec<Edit>>, Error> {
    let mut rng = fastrand::Rng::with_seed(seed);
    let lights = loaded.scene.lights.clone();
    if lights.is_empty() {
        return Err(Error::new("no-lights", "the scene has no lights to edit"));
    }
    let mut out = Vec::with_capacity(n);
    for _ in 0..n {
        let light = &lights[rng.usize(..lights.len())];
        let program = loaded
            .shaders
            .get(&light.shader.name)
            .map_err(|e| Error::new("light-shader", e.to_string()))?
            .program
            .clone();
        let mut candidates: Vec<Edit> = Vec::new();
        let edit =
            |param: &str, value: EditValue| Edit { light: light.handle.clone(), param: SmolStr::new(param), value };
        for p in &program.params {
            if p.output || p.ty.is_array() || p.name.starts_with("__") {
                continue;
            }
            let given = light.shader.param(&p.name).and_then(|q| match &q.value {
                rib::ParamValue::Float(v) => Some(v.clone()),
                rib::ParamValue::Int(v) => Some(v.iter().map(|&x| x as f64).collect()),
                rib::ParamValue::String(_) => None,
            });
            match p.ty.base {
                hir::BaseType::Float => {
                    let lower = p.name.to_ascii_lowercase();
                    let value = match &given {
                        Some(v) if v.len() == 1 && v[0] != 0.0 => {
                            let k = if lower.contains("angle") { 0.8 + 0.4 * rng.f64() } else { 0.5 + 1.5 * rng.f64() };
                            v[0] * k
                        }
                        None if lower == "intensity" => 0.3 + 1.7 * rng.f64(),
                        _ => continue,
                    };
                    candidates.push(edit(&p.name, EditValue::Numbers(vec![value])));
                }
                hir::BaseType::Color => {
                    let c: Vec<f64> = (0..3).map(|_| 0.2 + 0.8 * rng.f64()).collect();
                    candidates.push(edit(&p.name, EditValue::Numbers(c)));
                }
                _ => {}
            }
        }
        let angle = (rng.f64() * 2.0 - 1.0) * 20.0;
        let axis = [rng.f64() - 0.5, rng.f64() - 0.5, rng.f64() - 0.5];
        let rotation = rib::Mat4::rotate(angle, axis[0], axis[1], axis[2] + 1e-3).unwrap_or(rib::Mat4::IDENTITY);
        let (dx, dy, dz) = (rng.f64() * 2.0 - 1.0, rng.f64() * 2.0 - 1.0, rng.f64() * 2.0 - 1.0);
        let moved = light.shader.to_world * rotation * rib::Mat4::translate(dx, dy, dz);
        candidates.push(edit(crate::edit::TRANSFORM, EditValue::Numbers(moved.to_row_major().to_vec())));
        let mut chosen: Vec<Edit> = candidates.iter().filter(|_| rng.bool()).cloned().collect();
        if chosen.is_empty() {
            chosen.push(candidates[rng.usize(..candidates.len())].clone());
        }
        out.push(chosen);
    }
    Ok(out)
}

/// `Ci`, `Oi` of a full render and its time.
pub type Reference = (Vec<[f32; 3]>, Vec<[f32; 3]>, Duration);

/// The host renderer's full render of the scene with `edits` applied to its lights.
pub fn reference_render(
    loaded: &mut render::LoadedScene,
    edits: &[Edit],
    threads: Option<usize>,
) -> Result<Reference, Error> {
    let original = loaded.scene.clone();
    for e in edits {
        let Some(i) = loaded.scene.lights.iter().rposition(|l| l.handle == e.light) else {
            return Err(Error::new(
                "bad-edit",
                format!("the scene has no light `{}`", crate::edit::handle_text(&e.light)),
            ));
        };
        let program = loaded
            .shaders
            .get(&loaded.scene.lights[i].shader.name)
            .map_err(|e| Error::new("light-shader", e.to_string()))?
            .program
            .clone();
        e.validate(&program).map_err(|e| Error::new("bad-edit", e.to_string()))?;
        e.apply(&mut loaded.scene.lights[i].shader, &program);
    }
    let start = Instant::now();
    let result = (|| {
        let prepared = render::Prepared::new(loaded).map_err(|errors| {
            Error::new("setup", errors.iter().map(|e| e.to_string()).collect::<Vec<_>>().join("\n"))
        })?;
        render::render_frame(&prepared, &loaded.scene, threads, &|_, _| {})
            .map_err(|e| Error::new("runtime", format!("reference render, pixel {:?}: {}", e.pixel, e.error)))
    })();
    loaded.scene = original;
    let fb = result?;
    Ok((fb.ci, fb.oi, start.elapsed()))
}

/// Runs the verification: precompute once, then per edit reference and preview.
pub fn run(options: &VerifyOptions, precompute: Precompute<'_>) -> Result<VerifyReport, Error> {
    let mut loaded = render::load_scene(&options.scene, &options.include_paths)
        .map_err(|e| Error::new("unreadable-file", format!("cannot read `{}`: {e}", options.scene.display())))?;
    if loaded.has_errors() {
        let mut problems: Vec<String> =
            loaded.diagnostics.iter().filter(|d| d.severity == rib::Severity::Error).map(|d| d.to_string()).collect();
        problems.extend(loaded.shader_errors.iter().map(|e| e.to_string()));
        return Err(Error::new("scene", format!("the scene has errors:\n{}", problems.join("\n"))));
    }
    let temp;
    let dfb = match &options.dfb {
        Some(p) => p.clone(),
        None => {
            temp = TempFile::new("verify.dfb.exr");
            temp.0.clone()
        }
    };
    let start = Instant::now();
    precompute(&options.scene, &options.include_paths, &dfb).map_err(|m| Error::new("precompute", m))?;
    let precompute_time = start.elapsed();
    let start = Instant::now();
    // The lights are found where the renderer found them: the scene's shader search path.
    let mut include_paths = options.include_paths.clone();
    include_paths.extend(loaded.shaders.search_path().iter().filter(|p| !options.include_paths.contains(p)).cloned());
    let engine_options = EngineOptions { include_paths, threads: options.threads };
    let mut engine = Engine::open(&dfb, &engine_options)?;
    let open = start.elapsed();
    let (mut gpu_fallbacks, mut gpu_first_frame) = (Vec::new(), None);
    if let Some(ctx) = &options.gpu {
        engine.attach_gpu(ctx.clone());
        let start = Instant::now();
        engine.render_gpu(&[])?;
        gpu_first_frame = Some(start.elapsed());
        gpu_fallbacks = engine.gpu_fallbacks().to_vec();
    }
    let edits = random_edits(&mut loaded, options.edits, options.seed)?;
    let unedited = engine.reference();
    let mut reports = Vec::with_capacity(edits.len());
    for e in edits {
        let (ci, oi, reference) = reference_render(&mut loaded, &e, options.threads)?;
        engine.set_light_cache(false);
        let all = engine.render(&e)?;
        engine.set_light_cache(true);
        // The first frame after switching lights also re-runs the light edited before (back to its recorded
        // state); an interactive session then edits this light frame after frame, each frame re-running it
        // alone. Time that frame: invalidate the edited light's cache entries and render again.
        engine.render(&e)?;
        for edit in &e {
            engine.invalidate(&edit.light);
        }
        let preview = engine.render(&e)?;
        let (max_abs_error, rmse) = compare(&preview, &ci, &oi);
        let (change, _) = compare(&preview, &unedited.ci, &unedited.oi);
        let gpu = match &options.gpu {
            None => None,
            Some(_) => {
                // As on the CPU, time a frame in which the edited lights change: the recorded scene, then the edit
                // again (additive materials dispatch the edited lights alone).
                engine.render_gpu(&e)?;
                engine.render_gpu(&[])?;
                let frame = engine.render_gpu(&e)?;
                let (max_abs_error, rmse) = compare(&frame, &ci, &oi);
                let (vs_cpu, _) = compare(&frame, &preview.ci, &preview.oi);
                Some(GpuEditReport {
                    max_abs_error,
                    rmse,
                    frame: frame.stats.wall,
                    vs_cpu,
                    vs_cpu_abs: max_abs_diff(&frame, &preview),
                    gpu_materials: frame.stats.gpu_materials,
                    cpu_fallback_materials: frame.stats.cpu_fallback_materials,
                })
            }
        };
        reports.push(EditReport {
            gpu,
            cache_error: compare(&preview, &all.ci, &all.oi).0,
            edits: e,
            max_abs_error,
            rmse,
            frame: preview.stats.wall,
            frame_all_lights: all.stats.wall,
            reference,
            change,
        });
    }
    Ok(VerifyReport {
        scene: options.scene.clone(),
        reports,
        precompute: precompute_time,
        open,
        gpu_adapter: engine.gpu_adapter().map(str::to_string),
        gpu_fallbacks,
        gpu_first_frame,
    })
}

/// The largest |a − b| over every `Ci`/`Oi` channel (infinite where one is finite and the other not, 0 where
/// both are the same non-finite value).
pub fn max_abs_diff(a: &Frame, b: &Frame) -> f64 {
    let mut max = 0.0f64;
    for (p, q) in [(&a.ci, &b.ci), (&a.oi, &b.oi)] {
        for (x, y) in p.iter().flatten().zip(q.iter().flatten()) {
            let (x, y) = (*x as f64, *y as f64);
            let d = if x.is_finite() && y.is_finite() {
                (x - y).abs()
            } else if x.to_bits() == y.to_bits() || (x.is_nan() && y.is_nan()) {
                0.0
            } else {
                f64::INFINITY
            };
            max = max.max(d);
        }
    }
    max
}

/// A file in the temp folder, removed on drop.
struct TempFile(PathBuf);

impl TempFile {
    fn new(name: &str) -> TempFile {
        use std::sync::atomic::{AtomicUsize, Ordering};
        static COUNT: AtomicUsize = AtomicUsize::new(0);
        let n = COUNT.fetch_add(1, Ordering::Relaxed);
        TempFile(std::env::temp_dir().join(format!("relit-{}-{n}-{name}", std::process::id())))
    }
}

impl Drop for TempFile {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.0);
    }
}
