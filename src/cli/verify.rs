//! `relit verify SCENE.rib [-I DIR]... [--edits N] [--seed S] [--backend cpu|gpu|both] [--json]`: precomputes the
//! scene once, then for N random light edits compares the preview from the cache with the host renderer's full
//! render of the edited scene (`rerender::verify`). The last line with `--json` is
//! `{"scene": PATH, "edits": N, "backends": {"cpu": {"max_abs_error": X, "rmse": X, "frame_ms_median": T}, "gpu": {…}}}`
//! with the backends asked for; `gpu` adds the adapter, `cpu_fallback_materials` (materials the WGSL back end
//! refused, rendered on the CPU; each is also printed with its reasons) and `vs_cpu_max_abs_diff` (GPU against
//! CPU previews). The CPU preview always runs: it is what the GPU one is compared with.

use std::path::{Path, PathBuf};

use clap::ValueEnum;
use serde_json::json;

use super::rerender::{gpu_context, print_fallbacks};

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum VerifyBackend {
    Cpu,
    Gpu,
    Both,
}

pub struct VerifyOptions {
    pub scene: PathBuf,
    pub include_paths: Vec<PathBuf>,
    pub edits: usize,
    pub seed: u64,
    pub backend: VerifyBackend,
    pub json: bool,
    pub threads: Option<usize>,
}

/// `relit precompute`'s work: the deep framebuffer of `scene` rendered with each material's precompute shader.
fn precompute(scene: &Path, include_paths: &[PathBuf], out: &Path) -> Result<(), String> {
    super::precompute::precompute_file(scene, include_paths, out, None, true).map(drop)
}

pub fn run(options: VerifyOptions) -> i32 {
    let gpu = if matches!(options.backend, VerifyBackend::Gpu | VerifyBackend::Both) {
        match gpu_context() {
            Ok(ctx) => Some(ctx),
            Err(e) => {
                eprintln!("{e}");
                return 1;
            }
        }
    } else {
        None
    };
    let verify = rerender::verify::VerifyOptions {
        scene: options.scene.clone(),
        include_paths: options.include_paths.clone(),
        edits: options.edits,
        seed: options.seed,
        threads: options.threads,
        dfb: None,
        gpu,
    };
    let report = match rerender::verify::run(&verify, &precompute) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("{e}");
            return 1;
        }
    };
    print_fallbacks(&report.gpu_fallbacks);
    print_report(&report, options.backend);
    if options.json {
        println!("{}", summary_json(&report, options.edits, options.backend));
    }
    0
}

fn print_report(report: &rerender::verify::VerifyReport, backend: VerifyBackend) {
    println!(
        "{}: precompute {:.1} ms, engine open {:.1} ms",
        report.scene.display(),
        report.precompute.as_secs_f64() * 1e3,
        report.open.as_secs_f64() * 1e3
    );
    for (i, r) in report.reports.iter().enumerate() {
        let edits: Vec<String> = r.edits.iter().map(short_edit).collect();
        println!(
            "edit {:>3}: max error {:.3e}, rmse {:.3e}; preview {:.2} ms (all lights {:.2} ms, cache vs all lights {:.1e}), full render {:.1} ms — {}",
            i + 1,
            r.max_abs_error,
            r.rmse,
            r.frame.as_secs_f64() * 1e3,
            r.frame_all_lights.as_secs_f64() * 1e3,
            r.cache_error,
            r.reference.as_secs_f64() * 1e3,
            edits.join(" ")
        );
        if let Some(g) = &r.gpu {
            println!(
                "          gpu: max error {:.3e}, rmse {:.3e}; preview {:.2} ms; against the CPU preview {:.3e} (abs {:.3e})",
                g.max_abs_error,
                g.rmse,
                g.frame.as_secs_f64() * 1e3,
                g.vs_cpu,
                g.vs_cpu_abs
            );
        }
    }
    println!(
        "cpu: max error {:.3e}, rmse {:.3e}, median frame {:.2} ms with the light cache, {:.2} ms evaluating every light, full render {:.1} ms",
        report.max_abs_error(),
        report.rmse(),
        report.frame_ms_median(),
        report.all_lights_ms_median(),
        report.reference_ms_median()
    );
    if backend != VerifyBackend::Cpu {
        let (vs, abs) = report.gpu_vs_cpu();
        println!(
            "gpu ({}): max error {:.3e}, rmse {:.3e}, median frame {:.2} ms (one light + cache for additive materials; first frame with \
             module compilation {:.1} ms), {} material(s) on the CPU; against the CPU preview {:.3e} (max abs {:.3e})",
            report.gpu_adapter.as_deref().unwrap_or("?"),
            report.gpu_max_abs_error(),
            report.gpu_rmse(),
            report.gpu_frame_ms_median(),
            report.gpu_first_frame.map_or(0.0, |d| d.as_secs_f64() * 1e3),
            report.gpu_fallbacks.len(),
            vs,
            abs
        );
    }
}

/// A move prints as `LIGHT.transform=…` (sixteen numbers are noise in a report).
fn short_edit(e: &rerender::Edit) -> String {
    if e.is_transform() { format!("{}.transform=…", rerender::edit::handle_text(&e.light)) } else { e.to_text() }
}

fn summary_json(report: &rerender::verify::VerifyReport, edits: usize, backend: VerifyBackend) -> serde_json::Value {
    let mut backends = serde_json::Map::new();
    if backend != VerifyBackend::Gpu {
        backends.insert(
            "cpu".into(),
            json!({
                "max_abs_error": finite(report.max_abs_error()),
                "rmse": finite(report.rmse()),
                "frame_ms_median": report.frame_ms_median(),
            }),
        );
    }
    if backend != VerifyBackend::Cpu {
        let (vs, abs) = report.gpu_vs_cpu();
        backends.insert(
            "gpu".into(),
            json!({
                "max_abs_error": finite(report.gpu_max_abs_error()),
                "rmse": finite(report.gpu_rmse()),
                "frame_ms_median": report.gpu_frame_ms_median(),
                "adapter": report.gpu_adapter,
                "cpu_fallback_materials": report.gpu_fallbacks.len(),
                "vs_cpu_max_error": finite(vs),
                "vs_cpu_max_abs_diff": finite(abs),
            }),
        );
    }
    json!({
        "scene": report.scene.display().to_string(),
        "edits": edits,
        "backends": backends,
    })
}

/// JSON has no infinity: an infinite error (NaN where the reference is finite) is written as a string.
fn finite(x: f64) -> serde_json::Value {
    if x.is_finite() { json!(x) } else { json!(x.to_string()) }
}
