//! The deep framebuffer (shared/DESIGN.md): one OpenEXR file per shot holding, per pixel, the material (shader
//! instance) id, the cache slots written by the surface shaders' `output varying` parameters, and the reference
//! beauty `Ci`/`Oi`; and in its header, as JSON, the scene description the re-render engine needs — materials
//! with their shaders and parameters, the cache layout, lights with transforms and parameters, the camera.
//!
//! Cache layout (thesis §4.1): each surface shader's `output varying` parameters take cache channels in
//! declaration order (a float one, a triple three), starting at channel 0 for every material, so the slot space
//! is shared by all shaders and sized by the largest. Only those channels exist: a scene whose shaders write no
//! cache outputs has none.
//!
//! Channels: `id` (0 where nothing is visible, else material index + 1), `Ci.R/G/B`, `Oi.R/G/B`, `prim` (the
//! visible primitive + 1, so a re-render batches pixels as the frame did), `grid.dudx/dudy/dvdx/dvdy` and
//! `grid.orientation` only when a re-render program or light takes derivatives or filtered lookups, and
//! `cache.000` … . Header attribute `relit:scene` (string, JSON, `"format": "relit-dfb"`, version 1).

use std::path::Path;

use interp::Program;
use serde_json::{Value as Json, json};
use smol_str::SmolStr;

use crate::frame::Framebuffer;
use crate::load::LoadedScene;
use crate::prepare::{Material, Prepared};

/// The header attribute that holds the scene description.
pub const SCENE_ATTRIBUTE: &str = "relit:scene";

/// One cache output of a material's surface shader.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CacheSlot {
    pub param: SmolStr,
    /// The first cache channel.
    pub channel: usize,
    pub components: usize,
}

/// The cache layout of every material, and the number of cache channels.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct CacheLayout {
    pub materials: Vec<Vec<CacheSlot>>,
    pub channels: usize,
}

impl CacheLayout {
    pub fn new(materials: &[Material]) -> CacheLayout {
        let mut layout = CacheLayout::default();
        for m in materials {
            let slots = match &m.surface {
                Some((_, inst)) => slots_of(&inst.program),
                None => Vec::new(),
            };
            layout.channels = layout.channels.max(slots.iter().map(|s| s.channel + s.components).max().unwrap_or(0));
            layout.materials.push(slots);
        }
        layout
    }
}

fn slots_of(program: &Program) -> Vec<CacheSlot> {
    let mut channel = 0;
    let mut out = Vec::new();
    for p in &program.params {
        let varying = program.body().vars[p.var].detail() == hir::Detail::Varying;
        let components = p.ty.image_channels();
        if !p.output || !varying || components == 0 {
            continue;
        }
        out.push(CacheSlot { param: p.name.clone(), channel, components });
        channel += components;
    }
    out
}

/// Writes the deep framebuffer of a rendered frame.
pub fn write_dfb(path: &Path, loaded: &LoadedScene, prepared: &Prepared, fb: &Framebuffer) -> Result<(), String> {
    let n = (fb.width * fb.height) as usize;
    let mut channels: Vec<(String, Vec<f32>)> = Vec::new();
    channels.push(("id".into(), fb.material.iter().map(|&m| m as f32).collect()));
    for (k, c) in ["R", "G", "B"].iter().enumerate() {
        channels.push((format!("Ci.{c}"), fb.ci.iter().map(|v| v[k]).collect()));
        channels.push((format!("Oi.{c}"), fb.oi.iter().map(|v| v[k]).collect()));
    }
    channels.push(("prim".into(), fb.prim.iter().map(|&p| p as f32).collect()));
    if prepared.needs_grid {
        for (k, name) in ["grid.dudx", "grid.dudy", "grid.dvdx", "grid.dvdy"].iter().enumerate() {
            channels.push((name.to_string(), fb.uv_jacobian.iter().map(|j| j[k]).collect()));
        }
        channels.push(("grid.orientation".into(), fb.orientation.clone()));
    }
    let layout = &prepared.cache;
    for c in 0..layout.channels {
        channels.push((format!("cache.{c:03}"), (0..n).map(|i| fb.cache[i * layout.channels + c]).collect()));
    }
    let image = texture::Image::new(fb.width as usize, fb.height as usize, channels)
        .map_err(|e| e.to_string())?
        .with_attribute(SCENE_ATTRIBUTE, texture::AttrValue::String(scene_json(loaded, prepared).to_string()));
    texture::write_exr(path, &image, &texture::ExrOptions::default()).map_err(|e| e.to_string())
}

/// The scene description of the header.
pub fn scene_json(loaded: &LoadedScene, prepared: &Prepared) -> Json {
    let scene = &loaded.scene;
    let camera = prepared.trace.camera();
    let projection = match camera.projection() {
        rib::Projection::Perspective { fov } => json!({"type": "perspective", "fov": fov}),
        rib::Projection::Orthographic => json!({"type": "orthographic"}),
    };
    let materials: Vec<Json> = prepared
        .materials
        .iter()
        .enumerate()
        .map(|(i, m)| {
            let attrs = &scene.attributes[i];
            json!({
                "id": i + 1,
                "surface": attrs.surface.as_ref().map(shader_json),
                "displacement": attrs.displacement.as_ref().map(shader_json),
                "lights": m.light_ids,
                "color": attrs.color,
                "opacity": attrs.opacity,
                "cache": prepared.cache.materials[i].iter().map(|s| json!({
                    "param": s.param.as_str(), "channel": s.channel, "components": s.components
                })).collect::<Vec<_>>(),
                "rerender": prepared.rerender.get(i).and_then(|r| r.as_ref()).map(rerender_json),
            })
        })
        .collect();
    let lights: Vec<Json> = scene
        .lights
        .iter()
        .map(|l| {
            let handle = match &l.handle {
                rib::LightHandle::Number(n) => json!(n),
                rib::LightHandle::Name(s) => json!(s.as_str()),
            };
            json!({"handle": handle, "shader": shader_json(&l.shader)})
        })
        .collect();
    let coordinate_systems: Vec<Json> = scene
        .coordinate_systems
        .iter()
        .map(|c| json!({"name": c.name.as_str(), "to_world": c.to_world.to_row_major()}))
        .collect();
    let paths = |v: &[std::path::PathBuf]| v.iter().map(|p| p.display().to_string()).collect::<Vec<_>>();
    json!({
        "format": "relit-dfb",
        "version": 1,
        "rib": loaded.path.display().to_string(),
        "search_path": paths(loaded.shaders.search_path()),
        "texture_path": paths(&loaded.texture_path),
        "coordinate_systems": coordinate_systems,
        "resolution": [camera.xres(), camera.yres()],
        "camera": {
            "world_to_camera": camera.world_to_camera().to_row_major(),
            "projection": projection,
            "screen_window": camera.screen_window(),
            // JSON has no infinity: RenderMan's RI_INFINITY far plane is written as the largest f32.
            "clipping": camera.clipping().map(|c| if c.is_finite() { c } else { f32::MAX as f64 }),
        },
        "cache_channels": prepared.cache.channels,
        "materials": materials,
        "lights": lights,
    })
}

/// A material's re-render program: its shader text and what each cache slot holds (a global's value on entry is
/// marked with the global's name: the engine sets that global from the slot's channels).
fn rerender_json(r: &crate::precompute::Rerender) -> Json {
    let slots: Vec<Json> = r
        .slots
        .iter()
        .map(|s| {
            let global = match &s.source {
                specialize::SlotSource::Global(g) => Some(g.as_str()),
                specialize::SlotSource::Expr { .. } | specialize::SlotSource::Space { .. } => None,
            };
            json!({"name": s.name(), "type": s.ty.base.name(), "components": s.components(), "global": global})
        })
        .collect();
    let globals: serde_json::Map<String, Json> = r
        .slots
        .iter()
        .filter_map(|s| match &s.source {
            specialize::SlotSource::Global(g) => Some((g.to_string(), json!(s.name()))),
            specialize::SlotSource::Expr { .. } | specialize::SlotSource::Space { .. } => None,
        })
        .collect();
    json!({"shader": r.rerender_name, "source": r.source, "slots": slots, "globals": globals, "precompute": r.precompute})
}

fn shader_json(s: &rib::ShaderInstance) -> Json {
    let params: serde_json::Map<String, Json> = s
        .params
        .iter()
        .map(|p| {
            let value = match &p.value {
                rib::ParamValue::Float(v) => json!(v),
                rib::ParamValue::Int(v) => json!(v),
                rib::ParamValue::String(v) => json!(v.iter().map(|s| s.as_str()).collect::<Vec<_>>()),
            };
            (p.name.to_string(), json!({"type": p.ty.base.as_str(), "value": value}))
        })
        .collect();
    json!({"name": s.name.as_str(), "params": params, "to_world": s.to_world.to_row_major()})
}
