//! A loaded scene made ready to shade: the ray-casting scene, shader instances with their RIB parameters bound
//! (one per attribute set and per light), the frame's coordinate systems, the maps, and what the displays ask
//! for. Built once per frame, shared by every tile thread.

use std::sync::Arc;

use hir::ShaderKind;
use interp::{Instance, Program};
use smol_str::SmolStr;

use crate::bind::rib_to_value;
use crate::env::{FrameSpaces, to_m44};
use crate::load::LoadedScene;
use crate::maps::SceneMaps;
use crate::shaders::CompiledShader;

/// A problem that stops a render before any pixel, with the RIB location where there is one.
#[derive(Debug, Clone, PartialEq)]
pub struct SetupError {
    /// A stable kebab-case name of the problem (`unknown-shader-parameter`, `wrong-shader-kind`, …).
    pub code: &'static str,
    pub location: Option<rib::Location>,
    pub message: String,
    pub help: Option<String>,
}

impl SetupError {
    fn new(code: &'static str, location: Option<rib::Location>, message: String, help: &str) -> SetupError {
        SetupError { code, location, message, help: (!help.is_empty()).then(|| help.to_string()) }
    }
}

impl std::fmt::Display for SetupError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match &self.location {
            Some(l) => write!(f, "{l}: error[{}]: {}", self.code, self.message)?,
            None => write!(f, "error[{}]: {}", self.code, self.message)?,
        }
        if let Some(help) = &self.help {
            write!(f, "\n  help: {help}")?;
        }
        Ok(())
    }
}

/// The shaders of one attribute set.
#[derive(Debug, Clone)]
pub struct Material {
    pub surface: Option<(Arc<CompiledShader>, Instance)>,
    pub displacement: Option<(Arc<CompiledShader>, Instance)>,
    /// The lights on for this attribute set, as light instances (scene order).
    pub lights: Vec<Instance>,
    /// For each entry of `lights`, the index of the scene light.
    pub light_ids: Vec<u32>,
}

/// Everything a tile needs, immutable during the frame.
pub struct Prepared {
    pub trace: trace::TraceScene,
    pub spaces: FrameSpaces,
    pub maps: SceneMaps,
    /// One per `scene.attributes` entry.
    pub materials: Vec<Material>,
    /// The compiled light shaders by scene light index.
    pub light_shaders: Vec<Arc<CompiledShader>>,
    /// Output variables the displays ask for besides `rgba`/`z` (AOVs), with their component counts.
    pub aovs: Vec<(SmolStr, usize)>,
    /// Where each material's cache outputs go in the deep framebuffer.
    pub cache: crate::dfb::CacheLayout,
    /// Collect the cache outputs while rendering (for a deep framebuffer).
    pub collect_cache: bool,
    /// Per material, its re-render program after `precompute::specialize_materials` (else empty).
    pub rerender: Vec<Option<crate::precompute::Rerender>>,
    /// The deep framebuffer stores the pixel grid (a re-render program or light takes derivatives).
    pub needs_grid: bool,
}

impl Prepared {
    /// Prepares the frame; every problem found on the way is reported (not only the first).
    pub fn new(loaded: &mut LoadedScene) -> Result<Prepared, Vec<SetupError>> {
        let scene = &loaded.scene;
        let trace = trace::TraceScene::new(scene).map_err(|e| {
            vec![SetupError::new("bad-camera", None, e.to_string(), "check Format, Projection and ScreenWindow")]
        })?;
        let w2c = trace.camera().world_to_camera();
        let spaces = FrameSpaces::new(trace.camera(), scene);
        let mut errors = Vec::new();
        let mut instance = |s: &rib::ShaderInstance, kind: ShaderKind, request: &str| {
            let shader = match loaded.shaders.get(&s.name) {
                Ok(shader) => shader,
                Err(e) => {
                    errors.push(SetupError::new("shader", Some(s.location.clone()), e.to_string(), ""));
                    return None;
                }
            };
            if shader.program.kind() != kind {
                errors.push(SetupError::new(
                    "wrong-shader-kind",
                    Some(s.location.clone()),
                    format!(
                        "`{request}` names `{}`, which is a {} shader, not a {} shader",
                        s.name,
                        shader.program.kind().name(),
                        kind.name()
                    ),
                    &format!(
                        "name a {} shader here, or use the request for a {} shader",
                        kind.name(),
                        shader.program.kind().name()
                    ),
                ));
                return None;
            }
            let to_current = to_m44(&(s.to_world * w2c));
            match bind(&shader.program, s, to_current) {
                Ok(inst) => Some((shader, inst)),
                Err(mut e) => {
                    errors.append(&mut e);
                    None
                }
            }
        };
        let mut light_shaders = Vec::with_capacity(scene.lights.len());
        let mut light_instances = Vec::with_capacity(scene.lights.len());
        for light in &scene.lights {
            if let Some((shader, inst)) = instance(&light.shader, ShaderKind::Light, "LightSource") {
                light_instances.push(Some(inst));
                light_shaders.push(Some(shader));
            } else {
                light_instances.push(None);
                light_shaders.push(None);
            }
        }
        let mut materials = Vec::with_capacity(scene.attributes.len());
        for attrs in &scene.attributes {
            let surface = attrs.surface.as_ref().and_then(|s| instance(s, ShaderKind::Surface, "Surface"));
            let displacement =
                attrs.displacement.as_ref().and_then(|s| instance(s, ShaderKind::Displacement, "Displacement"));
            let light_ids: Vec<u32> = attrs.lights.iter().map(|l| l.0).collect();
            let lights = light_ids.iter().filter_map(|&l| light_instances[l as usize].clone()).collect();
            materials.push(Material { surface, displacement, lights, light_ids });
        }
        if !errors.is_empty() {
            // One report per problem: a shader used by several attribute sets is reported once.
            errors.dedup();
            return Err(errors);
        }
        let light_shaders = light_shaders.into_iter().map(|s| s.expect("no errors")).collect();
        let aovs = display_aovs(scene, &materials);
        let maps = SceneMaps::new(loaded.texture_path.clone());
        let cache = crate::dfb::CacheLayout::new(&materials);
        Ok(Prepared {
            trace,
            spaces,
            maps,
            materials,
            light_shaders,
            aovs,
            cache,
            collect_cache: false,
            rerender: Vec::new(),
            needs_grid: false,
        })
    }
}

/// Binds a RIB shader instance's parameters to the program's parameters. Parameters the shader does not have
/// are errors (PRMan warns and drops them; here a misspelt parameter must not pass silently), all of them.
fn bind(
    program: &Arc<Program>,
    rib: &rib::ShaderInstance,
    to_current: shadeops::M44,
) -> Result<Instance, Vec<SetupError>> {
    let mut inst = Instance::new(program.clone(), to_current);
    let mut errors = Vec::new();
    for p in &rib.params {
        let Some(info) = program.param(&p.name) else {
            let known: Vec<&str> = program.params.iter().map(|q| q.name.as_str()).collect();
            errors.push(SetupError::new(
                "unknown-shader-parameter",
                Some(rib.location.clone()),
                format!("shader `{}` has no parameter \"{}\"", rib.name, p.name),
                &format!("its parameters are: {}", known.join(", ")),
            ));
            continue;
        };
        match rib_to_value(p, info.ty, &to_current) {
            Ok(value) => inst.set_param(&p.name, value),
            Err(m) => errors.push(SetupError::new(
                "bad-shader-parameter",
                Some(rib.location.clone()),
                format!("shader `{}`: {m}", rib.name),
                "",
            )),
        }
    }
    if errors.is_empty() { Ok(inst) } else { Err(errors) }
}

/// The AOVs of the displays: every mode that is not a combination of `rgb`, `a` and `z`.
fn display_aovs(scene: &rib::Scene, materials: &[Material]) -> Vec<(SmolStr, usize)> {
    let mut out: Vec<(SmolStr, usize)> = Vec::new();
    for d in &scene.displays {
        let mode = aov_name(&d.mode);
        if is_builtin_mode(mode) || out.iter().any(|(n, _)| n == mode) {
            continue;
        }
        let comps = aov_components(mode, materials);
        out.push((SmolStr::new(mode), comps));
    }
    out
}

/// The output variable a display mode names: `"color Cd"` (an inline declaration) names `Cd`.
pub fn aov_name(mode: &str) -> &str {
    mode.rsplit(' ').next().unwrap_or(mode)
}

/// `rgb`, `rgba`, `rgbz`, `rgbaz`, `a`, `z`, `az`.
pub fn is_builtin_mode(mode: &str) -> bool {
    matches!(mode, "rgb" | "rgba" | "rgbz" | "rgbaz" | "a" | "z" | "az")
}

/// The number of components of an output variable: the standard globals by their type, otherwise the first
/// surface shader that declares it.
fn aov_components(name: &str, materials: &[Material]) -> usize {
    match name {
        "Ci" | "Oi" | "Cs" | "Os" | "P" | "N" | "Ng" | "I" | "E" | "dPdu" | "dPdv" => return 3,
        "s" | "t" | "u" | "v" | "du" | "dv" => return 1,
        _ => {}
    }
    for m in materials {
        if let Some((_, inst)) = &m.surface
            && let Some(p) = inst.program.param(name)
        {
            return match p.ty.base {
                hir::BaseType::Float => 1,
                _ => 3,
            };
        }
    }
    3
}
