//! Shared by the re-render tests: a small scene of the corpus's standard lights plus two test lights and
//! surfaces, and a stand-in for the specializer — hand-written precompute and re-render shaders of `matte` and
//! of `weird` (a surface whose result is not a sum over lights: the brightest light times a product over
//! lights, a second light loop at another point, `lightsource()` of a light's output parameter, `ambient()`) —
//! with the stand-in `relit precompute` that renders them and records the re-render programs in the deep
//! framebuffer as the specializer's output will be.

#![allow(dead_code)]

pub mod gpu;

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

use serde_json::json;

pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").canonicalize().expect("the workspace root")
}

/// The scene names (file stems) of `corpus/scenes/<folder>/*.rib`, sorted: every scene the corpus ships there.
pub fn corpus_scenes(folder: &str) -> Vec<String> {
    let dir = root().join("corpus/scenes").join(folder);
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .filter_map(|e| e.ok()?.path().file_name()?.to_str()?.strip_suffix(".rib").map(str::to_string))
        .collect();
    names.sort();
    names
}

pub fn standard_shader_path() -> Vec<PathBuf> {
    let r = root();
    vec![r.join("corpus/shaders/standard"), r.join("corpus/shaders/include")]
}

pub fn temp_dir(name: &str) -> PathBuf {
    static COUNT: AtomicUsize = AtomicUsize::new(0);
    let n = COUNT.fetch_add(1, Ordering::Relaxed);
    let dir = std::env::temp_dir().join(format!("relit-rerender-test-{name}-{}-{n}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a temp folder");
    dir
}

/// A point light with an output parameter, for `lightsource()`.
pub const TAGGED: &str = r#"
light tagged(float intensity = 1; color lightcolor = 1; point from = point "shader" (0, 0, 0);
             output varying float __dist = 0;)
{
    illuminate(from) {
        __dist = length(L);
        Cl = intensity * lightcolor / (L . L);
    }
}
"#;

/// Not a sum over lights; its second light loop's point depends on the lights (so it moves with edits).
pub const WEIRD: &str = r#"
surface weird(float Kd = 1; float bias = 0.05;)
{
    normal Nf = faceforward(normalize(N), I);
    color m = 0;
    color prod = 1;
    float count = 0;
    illuminance(P, Nf, PI / 2) {
        color c = Cl * (normalize(L) . Nf);
        float d = 0;
        lightsource("__dist", d);
        if (comp(c, 0) + comp(c, 1) + comp(c, 2) > comp(m, 0) + comp(m, 1) + comp(m, 2))
            m = c;
        prod *= 1 + 0.25 * c + 0.01 * d;
        count += 1;
    }
    color rim = 0;
    illuminance(P + bias * (1 + step(0.3, comp(m, 0))) * Nf) {
        rim += 0.1 * Cl;
    }
    Oi = Os;
    Ci = Oi * Cs * (Kd * m * prod / max(count, 1) + rim + ambient());
}
"#;

pub const WEIRD_PRE: &str = r#"
surface weird_pre(float Kd = 1; float bias = 0.05;
                  output varying point __cache_0 = 0; output varying normal __cache_1 = 0;
                  output varying color __cache_2 = 0; output varying color __cache_3 = 0;
                  output varying normal __cache_4 = 0;)
{
    normal Nf = faceforward(normalize(N), I);
    __cache_0 = P; __cache_1 = Nf; __cache_2 = Cs; __cache_3 = Os; __cache_4 = N;
    color m = 0;
    color prod = 1;
    float count = 0;
    illuminance(P, Nf, PI / 2) {
        color c = Cl * (normalize(L) . Nf);
        float d = 0;
        lightsource("__dist", d);
        if (comp(c, 0) + comp(c, 1) + comp(c, 2) > comp(m, 0) + comp(m, 1) + comp(m, 2))
            m = c;
        prod *= 1 + 0.25 * c + 0.01 * d;
        count += 1;
    }
    color rim = 0;
    illuminance(P + bias * (1 + step(0.3, comp(m, 0))) * Nf) {
        rim += 0.1 * Cl;
    }
    Oi = Os;
    Ci = Oi * Cs * (Kd * m * prod / max(count, 1) + rim + ambient());
}
"#;

pub const WEIRD_RERENDER: &str = r#"
surface weird(float Kd = 1; float bias = 0.05;
              varying point __cache_0 = 0; varying normal __cache_1 = 0;
              varying color __cache_2 = 0; varying color __cache_3 = 0;
              varying normal __cache_4 = 0;)
{
    color m = 0;
    color prod = 1;
    float count = 0;
    illuminance(__cache_0, __cache_1, PI / 2) {
        color c = Cl * (normalize(L) . __cache_1);
        float d = 0;
        lightsource("__dist", d);
        if (comp(c, 0) + comp(c, 1) + comp(c, 2) > comp(m, 0) + comp(m, 1) + comp(m, 2))
            m = c;
        prod *= 1 + 0.25 * c + 0.01 * d;
        count += 1;
    }
    color rim = 0;
    illuminance(__cache_0 + bias * (1 + step(0.3, comp(m, 0))) * __cache_1) {
        rim += 0.1 * Cl;
    }
    Oi = __cache_3;
    Ci = Oi * __cache_2 * (Kd * m * prod / max(count, 1) + rim + ambient());
}
"#;

/// The corpus `matte` with its cache outputs.
pub const MATTE_PRE: &str = r#"
#include "relit.h"
surface matte_pre(float Ka = 1; float Kd = 1;
                  output varying point __cache_0 = 0; output varying normal __cache_1 = 0;
                  output varying color __cache_2 = 0; output varying color __cache_3 = 0;
                  output varying normal __cache_4 = 0;)
{
    normal Nf = RELIT_NF();
    __cache_0 = P; __cache_1 = Nf; __cache_2 = Cs; __cache_3 = Os; __cache_4 = N;
    color lit = Ka * ambient() + Kd * diffuse(Nf);
    RELIT_FINISH(Cs * lit);
}
"#;

pub const MATTE_RERENDER: &str = r#"
surface matte(float Ka = 1; float Kd = 1;
              varying point __cache_0 = 0; varying normal __cache_1 = 0;
              varying color __cache_2 = 0; varying color __cache_3 = 0;
              varying normal __cache_4 = 0;)
{
    color lit = Ka * ambient() + Kd * diffuse(__cache_1);
    Oi = __cache_3;
    Ci = Oi * (__cache_2 * lit);
}
"#;

/// The test scene: a matte sphere, a `weird` floor and a `weird` sphere under five lights (named handles).
pub fn scene(name: &str) -> (PathBuf, Vec<PathBuf>) {
    let dir = temp_dir(name);
    for (file, text) in
        [("tagged.sl", TAGGED), ("weird.sl", WEIRD), ("weird_pre.sl", WEIRD_PRE), ("matte_pre.sl", MATTE_PRE)]
    {
        std::fs::write(dir.join(file), text).expect("a shader is written");
    }
    let rib = r#"
Format 64 48 1
Projection "perspective" "fov" [40]
Clipping 0.1 100
Display "scene.exr" "openexr" "rgba"
Translate 0 0 5
WorldBegin
  LightSource "ambientlight" "amb" "intensity" [0.05]
  LightSource "distantlight" "sun" "intensity" [0.8] "from" [0 0 0] "to" [-1 -1 1]
  LightSource "pointlight" "key" "intensity" [22] "from" [-3 2 -3]
  TransformBegin
    Translate 2 3 -3
    LightSource "spotlight" "spot" "intensity" [30] "to" [-2 -3 3] "coneangle" [0.5]
  TransformEnd
  LightSource "tagged" "tag" "intensity" [10] "from" [3 -0.5 -2] "lightcolor" [0.4 0.7 1]
  AttributeBegin
    Color [0.8 0.5 0.3]
    Surface "matte"
    Sphere 1 -1 1 360
  AttributeEnd
  AttributeBegin
    Color [0.5 0.5 0.5]
    Surface "weird" "bias" [0.1]
    Polygon "P" [-6 -1 -3  -6 -1 12  6 -1 12  6 -1 -3]
  AttributeEnd
  AttributeBegin
    Color [0.3 0.6 0.9]
    Surface "weird" "Kd" [0.7]
    Translate 1.6 0.2 0.5
    Sphere 0.5 -0.5 0.5 360
  AttributeEnd
WorldEnd
"#;
    let path = dir.join(format!("{name}.rib"));
    std::fs::write(&path, rib).expect("the scene is written");
    let mut include = standard_shader_path();
    include.push(dir);
    (path, include)
}

/// The stand-in `relit precompute`: renders the scene with each surface's precompute shader (`NAME_pre`),
/// writes the deep framebuffer, and adds each material's re-render program to its JSON.
pub fn stand_in_precompute(scene: &Path, include: &[PathBuf], out: &Path) -> Result<(), String> {
    let mut loaded = render::load_scene(scene, include).map_err(|e| e.to_string())?;
    if loaded.has_errors() {
        return Err(format!("scene errors: {:?} {:?}", loaded.diagnostics, loaded.shader_errors));
    }
    let originals: Vec<Option<String>> =
        loaded.scene.attributes.iter().map(|a| a.surface.as_ref().map(|s| s.name.to_string())).collect();
    for a in &mut loaded.scene.attributes {
        if let Some(s) = &mut a.surface {
            s.name = format!("{}_pre", s.name).into();
        }
    }
    let mut prepared = render::Prepared::new(&mut loaded).map_err(|e| format!("{e:?}"))?;
    prepared.collect_cache = true;
    let fb = render::render_frame(&prepared, &loaded.scene, None, &|_, _| {}).map_err(|e| e.error.to_string())?;
    render::dfb::write_dfb(out, &loaded, &prepared, &fb)?;
    let mut image = texture::read_image(out).map_err(|e| e.to_string())?;
    let Some(texture::AttrValue::String(text)) = image.attribute(render::dfb::SCENE_ATTRIBUTE) else {
        return Err("no scene attribute".into());
    };
    let mut json: serde_json::Value = serde_json::from_str(text).map_err(|e| e.to_string())?;
    for (m, original) in json["materials"].as_array_mut().expect("materials").iter_mut().zip(&originals) {
        let source = match original.as_deref() {
            Some("matte") => MATTE_RERENDER,
            Some("weird") => WEIRD_RERENDER,
            _ => continue,
        };
        m["rerender"] = json!({
            "source": source,
            "shader": original,
            "globals": {"P": "__cache_0", "N": "__cache_4"},
        });
    }
    image.set_attribute(render::dfb::SCENE_ATTRIBUTE, texture::AttrValue::String(json.to_string()));
    texture::write_exr(out, &image, &texture::ExrOptions::default()).map_err(|e| e.to_string())
}

/// The scene precomputed into `dir/scene.dfb.exr`.
pub fn precomputed(name: &str) -> (PathBuf, Vec<PathBuf>, PathBuf) {
    let (rib, include) = scene(name);
    let dfb = rib.with_extension("dfb.exr");
    stand_in_precompute(&rib, &include, &dfb).expect("the stand-in precompute works");
    (rib, include, dfb)
}

pub fn bits(f: &rerender::Frame) -> Vec<u32> {
    f.ci.iter().chain(f.oi.iter()).flat_map(|v| v.map(f32::to_bits)).collect()
}

/// A `relit precompute` through the real specializer (`compiler/specialize`), until the lead's
/// `render::precompute` lands: each surface is analysed with the default seeds (every light parameter),
/// specialized, rendered with its precompute shader (written next to the deep framebuffer, found through the
/// search path), and its re-render program and global slots recorded in the JSON.
pub fn specializer_precompute(scene: &Path, include: &[PathBuf], out: &Path) -> Result<(), String> {
    let dir = out.parent().unwrap_or(Path::new(".")).join("precompute-shaders");
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    let mut include = include.to_vec();
    include.push(dir.clone());
    let mut loaded = render::load_scene(scene, &include).map_err(|e| e.to_string())?;
    if loaded.has_errors() {
        return Err(format!("scene errors: {:?} {:?}", loaded.diagnostics, loaded.shader_errors));
    }
    let mut specialized: Vec<Option<specialize::Specialized>> = Vec::new();
    for a in loaded.scene.attributes.clone() {
        let Some(s) = &a.surface else {
            specialized.push(None);
            continue;
        };
        let shader = loaded.shaders.get(&s.name).map_err(|e| e.to_string())?;
        let typed = &shader.program.typed;
        let analysis =
            analysis::analyze(typed, &analysis::SeedSet::lighting(), analysis::Options { context_sensitive: true });
        let spec = specialize::specialize(typed, &analysis).map_err(|e| format!("{}: {e}", s.name))?;
        std::fs::write(dir.join(format!("{}.sl", spec.precompute_name)), &spec.precompute)
            .map_err(|e| e.to_string())?;
        specialized.push(Some(spec));
    }
    for (a, spec) in loaded.scene.attributes.iter_mut().zip(&specialized) {
        if let (Some(s), Some(spec)) = (&mut a.surface, spec) {
            s.name = spec.precompute_name.clone().into();
        }
    }
    let mut prepared = render::Prepared::new(&mut loaded).map_err(|e| format!("{e:?}"))?;
    prepared.collect_cache = true;
    let fb = render::render_frame(&prepared, &loaded.scene, None, &|_, _| {}).map_err(|e| e.error.to_string())?;
    render::dfb::write_dfb(out, &loaded, &prepared, &fb)?;
    let mut image = texture::read_image(out).map_err(|e| e.to_string())?;
    let Some(texture::AttrValue::String(text)) = image.attribute(render::dfb::SCENE_ATTRIBUTE) else {
        return Err("no scene attribute".into());
    };
    let mut json: serde_json::Value = serde_json::from_str(text).map_err(|e| e.to_string())?;
    for (m, spec) in json["materials"].as_array_mut().expect("materials").iter_mut().zip(&specialized) {
        let Some(spec) = spec else { continue };
        let globals: serde_json::Map<String, serde_json::Value> = spec
            .slots
            .iter()
            .filter_map(|s| match &s.source {
                specialize::SlotSource::Global(g) => Some((g.to_string(), json!(s.name()))),
                specialize::SlotSource::Expr { .. } | specialize::SlotSource::Space { .. } => None,
            })
            .collect();
        m["rerender"] = json!({"source": spec.rerender, "shader": spec.rerender_name, "globals": globals});
    }
    json["search_path"] =
        json!(loaded.shaders.search_path().iter().map(|p| p.display().to_string()).collect::<Vec<_>>());
    image.set_attribute(render::dfb::SCENE_ATTRIBUTE, texture::AttrValue::String(json.to_string()));
    texture::write_exr(out, &image, &texture::ExrOptions::default()).map_err(|e| e.to_string())
}
