//! The GPU path of the engine (`Engine::render_gpu`) on the corpus scenes, with the real specializer standing in
//! for `relit precompute`: every standard and hard-case scene × random light edits (moves included), the GPU
//! preview against the host renderer's full render of the edited scene and against the CPU preview, both
//! ≤ 1e-5 (relative above 1), no NaN/Inf where the reference has none. The production scene runs every material
//! on the GPU, its gel-slide texture lookups included.
//! Constant strings and `printf` in a light run on the GPU; a string only known at run time is refused.
//! Contribution caching on the GPU: a sequence of single-light edits dispatches the edited light alone per
//! material and still equals the CPU preview, the full render and the all-lights dispatch.
//! Shadow and environment maps: `gpu_maps.rs`.
//! Without an adapter the tests print why and pass (install lavapipe: mesa-vulkan-drivers, libvulkan1).

mod common;

use std::sync::Arc;

use common::gpu::{context, light_scene, verify_scene};
use rerender::GpuContext;

fn verify(
    folder: &str,
    name: &str,
    edits: usize,
    ctx: &Arc<GpuContext>,
) -> Result<rerender::verify::VerifyReport, String> {
    let root = common::root();
    let dir = common::temp_dir(&format!("gpu-{name}"));
    let options = rerender::verify::VerifyOptions {
        scene: root.join(format!("corpus/scenes/{folder}/{name}.rib")),
        include_paths: vec![],
        edits,
        seed: 11,
        threads: None,
        dfb: Some(dir.join(format!("{name}.dfb.exr"))),
        gpu: Some(ctx.clone()),
    };
    let r = rerender::verify::run(&options, &common::specializer_precompute).map_err(|e| format!("{name}: {e}"));
    let _ = std::fs::remove_dir_all(&dir);
    r
}

#[test]
fn gpu_previews_equal_full_renders_and_the_cpu() {
    let Some(ctx) = context() else { return };
    let (standard, hard) = (common::corpus_scenes("standard"), common::corpus_scenes("hard"));
    let mut failures = Vec::new();
    let (mut on_gpu, mut scenes) = (0, 0);
    // Two edits per standard scene, one per hard case (the CPU path's own test runs four of each).
    let scenes_and_edits = standard.iter().map(|n| ("standard", n, 2)).chain(hard.iter().map(|n| ("hard", n, 1)));
    for (folder, name, edits) in scenes_and_edits {
        let r = match verify(folder, name, edits, &ctx) {
            Ok(r) => r,
            Err(e) => {
                failures.push(e);
                continue;
            }
        };
        scenes += 1;
        let (vs_cpu, vs_cpu_abs) = r.gpu_vs_cpu();
        let gpu_materials: u64 =
            r.reports.iter().filter_map(|e| e.gpu.as_ref()).map(|g| g.gpu_materials).max().unwrap_or(0);
        println!(
            "{name:>18}: GPU max error {:.3e} (CPU {:.3e}), GPU vs CPU {:.3e} (abs {:.3e}); {} material(s) on the GPU, {} on the CPU; frame GPU {:.2} ms, CPU {:.2} ms",
            r.gpu_max_abs_error(),
            r.max_abs_error(),
            vs_cpu,
            vs_cpu_abs,
            gpu_materials,
            r.gpu_fallbacks.len(),
            r.gpu_frame_ms_median(),
            r.frame_ms_median()
        );
        for f in &r.gpu_fallbacks {
            println!("    {f}");
        }
        if gpu_materials > 0 {
            on_gpu += 1;
        }
        let within = |x: f64| x <= 1e-5;
        if !within(r.gpu_max_abs_error()) || !within(vs_cpu) {
            failures.push(format!("{name}: GPU error {} vs CPU {vs_cpu}", r.gpu_max_abs_error()));
        }
    }
    println!("{on_gpu} of {scenes} scenes shaded on the GPU");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    // The standard shaders all have WGSL: a GPU path that fell back everywhere would prove nothing.
    assert!(on_gpu * 4 >= scenes * 3, "only {on_gpu} of {scenes} scenes ran on the GPU");
}

/// Every production material runs on the GPU, the key light's gel slide (`texture()` with screen differences
/// from the neighbouring pixels) included; `RELIT_GPU_TEXTURES=0` would send them to the CPU.
#[test]
fn production_scene_runs_on_the_gpu() {
    let Some(ctx) = context() else { return };
    let r = verify("production", "production_small", 1, &ctx).unwrap_or_else(|e| panic!("{e}"));
    println!(
        "production_small: GPU max error {:.3e} (CPU {:.3e}), GPU vs CPU {:?}; frame GPU {:.2} ms, CPU {:.2} ms, full render {:.1} ms",
        r.gpu_max_abs_error(),
        r.max_abs_error(),
        r.gpu_vs_cpu(),
        r.gpu_frame_ms_median(),
        r.frame_ms_median(),
        r.reference_ms_median()
    );
    let fallbacks: Vec<String> = r.gpu_fallbacks.iter().map(|f| f.to_string()).collect();
    if wgsl::Options::texture_lookups_from_env() {
        assert!(fallbacks.is_empty(), "materials fell back to the CPU:\n{}", fallbacks.join("\n"));
    } else {
        println!("RELIT_GPU_TEXTURES=0: {} material(s) on the CPU", fallbacks.len());
    }
    assert!(r.gpu_max_abs_error() <= 1e-5 && r.gpu_vs_cpu().0 <= 1e-5, "{:?}", r.reports);
}

/// A key light with the corpus uberlight's constructs: a `printf` (nothing on the GPU; the CPU prints), a
/// `match` and a `concat` of compile-time strings (`__category`, a string parameter), and a ray-traced shadow
/// behind a float switch that is off. Runs on the GPU without a fallback and equals the CPU preview.
const SWITCHED_LIGHT: &str = r#"
light switchedlight(float intensity = 1; color lightcolor = 1; point from = point "shader" (0, 0, 0);
                    string mode = "soft"; uniform float raytraceshadows = 0; uniform float debug = 0;
                    string __category = "shadowkey";)
{
    float k = 1;
    printf("switchedlight: %f at %p\n", intensity, Ps);
    if (match("^shadow", __category) != 0)
        k = 0.5;
    if (concat(mode, "er") == "softer" && match("^s.ft$", mode) != 0)
        k *= 3;
    if (debug != 0) {
        string who = "";
        attribute("identifier:name", who);
        printf("%s\n", who);
    }
    if (raytraceshadows != 0)
        k *= 1 - shadow("raytrace", Ps, "samples", 4);
    illuminate(from) {
        Cl = k * intensity * lightcolor / (L . L);
    }
}
"#;

/// The same light with a string the generator cannot know (two different stores): its `match` is refused.
const VARYING_STRING_LIGHT: &str = r#"
light stringlight(float intensity = 1; color lightcolor = 1; point from = point "shader" (0, 0, 0);)
{
    string who = "cold";
    if (intensity > 1)
        who = "hot";
    float k = match("^h", who) != 0 ? 2 : 1;
    illuminate(from) {
        Cl = k * intensity * lightcolor / (L . L);
    }
}
"#;

/// A small scene: one plastic sphere lit by `light` (and an ambient light), 24 × 18 pixels.

#[test]
fn printf_and_constant_strings_run_on_the_gpu() {
    let Some(ctx) = context() else { return };
    let (scene, dir) = light_scene("switched", SWITCHED_LIGHT, "switchedlight");
    let r = verify_scene(&scene, &dir, &ctx);
    let _ = std::fs::remove_dir_all(&dir);
    for f in &r.gpu_fallbacks {
        println!("{f}");
    }
    assert!(r.gpu_fallbacks.is_empty(), "the light should run on the GPU");
    let gpu_materials: u64 =
        r.reports.iter().filter_map(|e| e.gpu.as_ref()).map(|g| g.gpu_materials).max().unwrap_or(0);
    assert_eq!(gpu_materials, 1);
    let (vs_cpu, abs) = r.gpu_vs_cpu();
    println!("switchedlight: GPU vs CPU {vs_cpu:.3e} (abs {abs:.3e}), GPU max error {:.3e}", r.gpu_max_abs_error());
    assert!(vs_cpu <= 1e-5 && r.gpu_max_abs_error() <= 1e-5, "{:?}", r.reports);
}

#[test]
fn a_string_not_known_at_generation_is_refused() {
    let Some(ctx) = context() else { return };
    let (scene, dir) = light_scene("stringlight", VARYING_STRING_LIGHT, "stringlight");
    let r = verify_scene(&scene, &dir, &ctx);
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(r.gpu_fallbacks.len(), 1, "{:?}", r.gpu_fallbacks);
    let reasons = r.gpu_fallbacks[0].reasons.join("\n");
    println!("{reasons}");
    assert!(reasons.contains("`match` cannot run on the GPU") && reasons.contains("not known"), "{reasons}");
    // Rendered on the CPU instead: still the right image.
    assert!(r.gpu_vs_cpu().0 <= 1e-5);
}

/// Two materials (plastic, matte) under an ambient, a point and a distant light, 32 × 24 pixels.
const CONTRIBUTION_SCENE: &str = r#"Option "searchpath" "shader" ["SEARCH"]
Format 32 24 1
PixelSamples 1 1
Projection "perspective" "fov" [40]
Translate 0 0 5
WorldBegin
  LightSource "ambientlight" 1 "intensity" [0.05]
  LightSource "pointlight" 2 "intensity" [30] "from" [2 2 -5]
  LightSource "distantlight" 3 "intensity" [0.3] "from" [0 1 0] "to" [0 0 0]
  AttributeBegin
    Surface "plastic" "roughness" [0.1]
    Color [0.8 0.1 0.08]
    Sphere 1 -1 1 360
  AttributeEnd
  AttributeBegin
    Surface "matte" "Kd" [0.7]
    Color [0.5 0.5 0.5]
    Polygon "P" [-6 -1 -3  -6 -1 12  6 -1 12  6 -1 -3]
  AttributeEnd
WorldEnd
"#;

#[test]
fn contribution_caching_on_the_gpu_runs_the_edited_light_alone() {
    use rerender::verify::{compare, reference_render};
    use rerender::{Edit, Engine, EngineOptions};
    let Some(ctx) = context() else { return };
    let dir = common::temp_dir("gpu-contributions");
    let search: Vec<String> = common::standard_shader_path().iter().map(|p| p.to_string_lossy().into_owned()).collect();
    let scene = dir.join("contributions.rib");
    std::fs::write(&scene, CONTRIBUTION_SCENE.replace("SEARCH", &search.join(":"))).expect("scene written");
    let dfb = dir.join("contributions.dfb.exr");
    common::specializer_precompute(&scene, &[], &dfb).unwrap_or_else(|e| panic!("{e}"));
    let mut loaded = render::load_scene(&scene, &[]).expect("scene loads");
    let include_paths = loaded.shaders.search_path().to_vec();
    let mut engine = Engine::open(&dfb, &EngineOptions { include_paths, threads: None }).expect("engine opens");
    engine.attach_gpu(ctx);
    let first = engine.render_gpu(&[]).expect("first GPU frame");
    let cached_materials = engine.gpu_contribution_materials().len() as u64;
    assert_eq!(first.stats.cpu_fallback_materials, 0, "{:?}", engine.gpu_fallbacks());
    assert_eq!(cached_materials, 2, "both materials are additive and keep their contributions");
    assert_eq!(first.stats.lights_run, 3 * cached_materials, "the first frame runs every light alone");
    // Each frame changes one light against the frame before.
    let sequence: [&[&str]; 4] = [
        &["2.intensity=12"],
        &["2.intensity=20"],
        &["2.intensity=20", "3.intensity=0.8"],
        &["2.intensity=20", "3.intensity=0.8", "1.lightcolor=[0.2 0.3 1]"],
    ];
    let mut worst = (0.0f64, 0.0f64, 0.0f64);
    for texts in sequence {
        let edits: Vec<Edit> = texts.iter().map(|t| Edit::parse(t).expect("edit")).collect();
        let gpu = engine.render_gpu(&edits).expect("GPU frame");
        assert_eq!(engine.gpu_contribution_materials().len() as u64, cached_materials);
        assert_eq!(
            (gpu.stats.lights_run, gpu.stats.lights_cached),
            (cached_materials, 2 * cached_materials),
            "{texts:?}: one light per material runs"
        );
        let cpu = engine.render(&edits).expect("CPU frame");
        let (ci, oi, _) = reference_render(&mut loaded, &edits, None).expect("full render");
        engine.set_gpu_contribution_cache(false);
        let all = engine.render_gpu(&edits).expect("all-lights GPU frame");
        engine.set_gpu_contribution_cache(true);
        assert!(engine.gpu_contribution_materials().is_empty());
        assert_eq!(all.stats.lights_run, 3 * cached_materials);
        let vs_cpu = compare(&gpu, &cpu.ci, &cpu.oi).0;
        let vs_full = compare(&gpu, &ci, &oi).0;
        let vs_all = compare(&gpu, &all.ci, &all.oi).0;
        println!(
            "{texts:?}: GPU + cache vs CPU {vs_cpu:.3e}, vs full render {vs_full:.3e}, vs all-lights dispatch {vs_all:.3e}"
        );
        assert!(vs_cpu <= 1e-5 && vs_full <= 1e-5, "{texts:?}: {vs_cpu} {vs_full}");
        assert!(vs_all <= 1e-6, "{texts:?}: the sum differs from the all-lights dispatch by {vs_all}");
        worst = (worst.0.max(vs_cpu), worst.1.max(vs_full), worst.2.max(vs_all));
    }
    // Back to the recorded scene: the three edited lights run again, nothing else.
    let back = engine.render_gpu(&[]).expect("GPU frame");
    assert_eq!(back.stats.lights_run, 3 * cached_materials);
    let again = engine.render_gpu(&[]).expect("GPU frame");
    assert_eq!((again.stats.lights_run, again.stats.lights_cached), (0, 3 * cached_materials));
    assert_eq!(again.ci, back.ci);
    println!("worst: vs CPU {:.3e}, vs full {:.3e}, vs all lights {:.3e}", worst.0, worst.1, worst.2);
    let _ = std::fs::remove_dir_all(&dir);
}
