//! Shadow and environment maps on the GPU (`compiler/wgsl/src/emit/world_lookups.rs`): a depth pass writes a
//! shadow map that a light reads with the one-point form — by a constant name, and chosen at run time from a
//! string array inside a helper function, as production lights do — and a light coloured by a lat-long
//! environment map. Every material runs on the GPU, and the previews of light edits (moves included) equal the
//! full renders and the CPU previews (≤ 1e-5). Without an adapter the tests print why and pass.

mod common;

use common::gpu::{context, light_scene, verify_scene};

/// A spot light that reads a shadow map with the one-point form (`shadow(name, Ps)`, its footprint from the
/// neighbouring pixels), as production lights do.
const SHADOW_LIGHT: &str = r#"
light shadowkey(float intensity = 1; color lightcolor = 1; point from = point "shader" (0, 0, 0);
                point to = point "shader" (0, 0, 1); float coneangle = 0.7; string shadowname = "";
                float samples = 16; float blur = 0.01; float bias = 0.02;)
{
    uniform vector A = normalize(to - from);
    illuminate(from, A, coneangle) {
        float s = 0;
        if (shadowname != "")
            s = shadow(shadowname, Ps, "samples", samples, "blur", blur, "bias", bias);
        Cl = (1 - s) * intensity * lightcolor / (L . L);
    }
}
"#;

/// The same light with its lookup in a helper function, the map chosen at run time: `shadowed(maps[i], Ps, …)`
/// over a string array (the name is one of the array's strings; the empty one is skipped), as the corpus's
/// `uberlight_big` reads `shadowmaps[]` through `sa_shadow`. Inside the function the point is the formal `p`.
const SHADOW_ARRAY_LIGHT: &str = r#"
float shadowed(string map; point p; float samples, blur, bias)
{
    float s = 0;
    if (map != "")
        s = shadow(map, p, "samples", samples, "blur", blur, "bias", bias);
    return s;
}

light shadowarray(float intensity = 1; color lightcolor = 1; point from = point "shader" (0, 0, 0);
                  point to = point "shader" (0, 0, 1); float coneangle = 0.7; string maps[2] = { "", "" };
                  float samples = 16; float blur = 0.01; float bias = 0.02;)
{
    uniform vector A = normalize(to - from);
    illuminate(from, A, coneangle) {
        float s = 0, i;
        for (i = 0; i < 2; i += 1)
            s = max(s, shadowed(maps[i], Ps, samples, blur, bias));
        Cl = (1 - s) * intensity * lightcolor / (L . L);
    }
}
"#;

const SHADOW_WORLD: &str = r#"
WorldBegin
  LightSource "ambientlight" 1 "intensity" [0.05]
  LightSource "LIGHT" 2 "intensity" [30] "from" [0 5 0] "to" [0 0 0] BINDING
  Surface "plastic" "roughness" [0.2]
  AttributeBegin
    Translate 0 1 0
    Sphere 0.5 -0.5 0.5 360
  AttributeEnd
  Polygon "P" [-4 0 -4  -4 0 4  4 0 4  4 0 -4]
WorldEnd
"#;

/// A depth pass from the light writes `key.shd`; the beauty scene's light `light_name` (source `light`) reads it
/// through `binding` (a RIB parameter with `MAP` for the map's name). Checks that the map visibly darkens the
/// floor, that every material runs on the GPU, and that the previews of light edits equal the full renders and
/// the CPU previews.
fn check_shadowed_scene(light: &str, light_name: &str, binding: &str) {
    let Some(ctx) = context() else { return };
    let dir = common::temp_dir(&format!("gpu-{light_name}"));
    std::fs::write(dir.join(format!("{light_name}.sl")), light).expect("light written");
    let search: Vec<std::path::PathBuf> = std::iter::once(dir.clone()).chain(common::standard_shader_path()).collect();
    let search_text: Vec<String> = search.iter().map(|p| p.to_string_lossy().into_owned()).collect();
    let header = |view: &str| format!("Option \"searchpath\" \"shader\" [\"{}\"]\n{view}", search_text.join(":"));
    let render = |name: &str, view: &str, map: &str| {
        let rib = dir.join(format!("{name}.rib"));
        let world = SHADOW_WORLD.replace("LIGHT", light_name).replace("BINDING", &binding.replace("MAP", map));
        std::fs::write(&rib, format!("{}{world}", header(view))).expect("rib");
        let mut loaded = render::load_scene(&rib, &search).expect("scene");
        assert!(!loaded.has_errors(), "{:?} {:?}", loaded.diagnostics, loaded.shader_errors);
        let prepared = render::Prepared::new(&mut loaded).expect("prepared");
        let fb = render::render_frame(&prepared, &loaded.scene, Some(1), &|_, _| {}).expect("rendered");
        let out = dir.join(if name == "depth" { "key.shd".to_string() } else { format!("{name}.exr") });
        render::output::write_displays(&loaded.scene, prepared.trace.camera(), &fb, Some(&out)).expect("written");
        (rib, fb)
    };
    // The light's view, looking down from (0, 5, 0).
    let light_view = "Format 96 96 1\nProjection \"perspective\" \"fov\" [70]\n\
        Transform [1 0 0 0  0 0 -1 0  0 1 0 0  0 0 5 1]\nDisplay \"key.shd\" \"shadow\" \"z\"\n";
    render("depth", light_view, "");
    let beauty = "Format 40 30 1\nPixelSamples 1 1\nProjection \"perspective\" \"fov\" [40]\n\
        Transform [1 0 0 0  0 0 -1 0  0 1 0 0  0 0 6 1]\nDisplay \"beauty.exr\" \"openexr\" \"rgba\"\n";
    let (_, unshadowed) = render("unshadowed", beauty, "");
    let (scene, shadowed) = render("shadowed", beauty, "key.shd");
    let darker: f32 = unshadowed.ci.iter().zip(&shadowed.ci).map(|(a, b)| a[0] - b[0]).sum();
    assert!(darker > 1.0, "the shadow map should darken the floor (total {darker})");
    let r = verify_scene(&scene, &dir, &ctx);
    let _ = std::fs::remove_dir_all(&dir);
    for f in &r.gpu_fallbacks {
        println!("{f}");
    }
    assert!(r.gpu_fallbacks.is_empty(), "every material should run on the GPU");
    let (vs_cpu, abs) = r.gpu_vs_cpu();
    println!(
        "{light_name}: GPU max error {:.3e} (CPU {:.3e}), GPU vs CPU {vs_cpu:.3e} (abs {abs:.3e})",
        r.gpu_max_abs_error(),
        r.max_abs_error()
    );
    assert!(r.max_abs_error() <= 1e-5 && r.gpu_max_abs_error() <= 1e-5 && vs_cpu <= 1e-5, "{:?}", r.reports);
}

/// `shadow(shadowname, Ps)` with the name a constant of the module. The sphere's self-shadowing test is
/// borderline (bias 0.02), where a one-ulp difference in a footprint corner changes the hashed sample pattern:
/// this is the test of the one-point corners being computed in the interpreter's order of operations.
#[test]
fn shadow_maps_run_on_the_gpu() {
    check_shadowed_scene(SHADOW_LIGHT, "shadowkey", "\"shadowname\" [\"MAP\"]");
}

/// The map chosen at run time from a string array, inside a helper function (see `SHADOW_ARRAY_LIGHT`).
#[test]
fn shadow_maps_chosen_at_run_time_in_a_function() {
    check_shadowed_scene(SHADOW_ARRAY_LIGHT, "shadowarray", "\"maps\" [\"\" \"MAP\"]");
}

/// A light that colours its light by a lat-long environment map looked up along `L` (one-direction form, the
/// footprint from the neighbouring pixels' directions) and along `-L` in a float context, channel 2 selected
/// (`envname[2]`: the blue channel).
const ENVIRONMENT_LIGHT: &str = r#"
light envkey(float intensity = 1; point from = point "shader" (0, 0, 0); string envname = "ENVMAP"; float blur = 0;)
{
    illuminate(from) {
        color e = 0;
        float a = 0;
        if (envname != "") {
            e = color environment(envname, L, "blur", blur);
            a = environment(envname[2], -L);
        }
        Cl = intensity * (e + a) / (L . L);
    }
}
"#;

/// Environment maps on the GPU: the light's lookups run on the GPU (no fallback), and the previews of its edits
/// (moves included, which change every direction) equal the full renders and the CPU previews.
#[test]
fn environment_maps_run_on_the_gpu() {
    let Some(ctx) = context() else { return };
    let map = common::root().join("corpus/textures/studio_env.exr");
    let light = ENVIRONMENT_LIGHT.replace("ENVMAP", &map.to_string_lossy());
    let (scene, dir) = light_scene("environment", &light, "envkey");
    let r = verify_scene(&scene, &dir, &ctx);
    let _ = std::fs::remove_dir_all(&dir);
    for f in &r.gpu_fallbacks {
        println!("{f}");
    }
    assert!(r.gpu_fallbacks.is_empty(), "the light should run on the GPU");
    let (vs_cpu, abs) = r.gpu_vs_cpu();
    let change = r.reports.iter().map(|e| e.change).fold(0.0f64, f64::max);
    assert!(change > 0.05, "the edits should visibly change the image (largest change {change})");
    println!(
        "envkey: largest change {change:.3}, GPU max error {:.3e} (CPU {:.3e}), GPU vs CPU {vs_cpu:.3e} (abs {abs:.3e})",
        r.gpu_max_abs_error(),
        r.max_abs_error()
    );
    assert!(r.max_abs_error() <= 1e-5 && r.gpu_max_abs_error() <= 1e-5 && vs_cpu <= 1e-5, "{:?}", r.reports);
}
