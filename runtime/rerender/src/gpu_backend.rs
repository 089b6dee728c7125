//! The GPU path of the engine (issue 5, "WGSL via naga … run with wgpu compute over the deep framebuffer"):
//! per material, its re-render program and the material's lights become one WGSL module
//! (`wgsl::generate`, string and string-array parameters as compile-time constants), compiled once into a
//! [`gpu::Kernel`] per (material, string bindings, values of the float switches the module assumed —
//! `wgsl::Module::assumed`, e.g. a light's `debug` or `raytraceshadows` that decided a branch the GPU cannot
//! run), and run over **all of the material's pixels in one dispatch**. An edit of any other float parameter
//! only binds a new uniform value.
//!
//! Inputs of a dispatch: the material's cache slots (`__cache_N`, per pixel), the globals the specializer
//! fills from slots (`rerender.globals`, per pixel), `E` at the camera origin, `Ci` 0 and `Oi` 1 as the CPU path
//! starts them; the material's uniform parameters as recorded; each light's parameters as bound for this frame
//! (the edited values for an edited light; points already in "current" space, as the CPU binds them) and its
//! shader space; the scene's named spaces.
//!
//! Contribution caching on the GPU (as `contributions.rs` on the CPU): for a material whose re-render program
//! is a proven sum of per-light terms (`MaterialRt::additivity`), the kernel keeps the downloaded outputs of
//! the dispatch with **no light** and with **each light alone** (the module's light mask,
//! `gpu::Inputs::set_lights`), each tagged with the uniform words that light reads (its parameters, their
//! bound flags and its spaces: exactly what the dispatch depended on). A frame dispatches only the lights whose
//! words changed (an edit: the edited light alone) and combines `out(∅) + Σₖ (out({k}) − out(∅))` in f64 with
//! `contributions::combine`; where a kept output is not finite it dispatches every light at once instead. A
//! new module (other string bindings, other assumed switches) starts with nothing kept. Other materials, and
//! every material with [`Engine::set_gpu_contribution_cache`] off, run one dispatch with every light. The
//! frame's `lights_run` counts lights dispatched (a dispatch with every light counts each), `lights_cached` the
//! kept contributions used. Kept outputs are tagged by the words a light reads rather than by the engine's
//! light versions, so [`Engine::invalidate`] does not force a GPU re-run (it would give the same bits).
//!
//! A material the WGSL back end refuses (an [`wgsl::Unsupported`]: derivatives of varying values, texture
//! lookups, string processing, …) is rendered on the CPU path — never silently: [`Engine::gpu_fallbacks`]
//! lists each such material with every refused construct, its source line in the re-render program (or light)
//! and the reason, and the frame's [`FrameStats::cpu_fallback_materials`](crate::FrameStats) counts them.

use std::fmt;
use std::sync::Arc;
use std::time::Instant;

use interp::{ErrorAt, Value};
use rustc_hash::FxHashMap;
use smol_str::SmolStr;
use wgsl::{At, Options, ShaderRef, SlotKind};

use crate::contributions::{Outputs, combine};
use crate::edit::Edit;
use crate::engine::{Engine, Frame};
use crate::{Error, compile};

pub use gpu::{GpuContext, NoAdapter};

/// A material the GPU path renders on the CPU, and why.
#[derive(Debug, Clone, PartialEq)]
pub struct Fallback {
    /// The material's index (its id in the `id` channel is this + 1).
    pub material: usize,
    /// The re-render program's name.
    pub shader: SmolStr,
    /// One line per refused construct: `FILE:LINE: in `SHADER`: `SOURCE LINE`: REASON`.
    pub reasons: Vec<String>,
}

impl fmt::Display for Fallback {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "material {} (`{}`) is rendered on the CPU: the GPU back end cannot run it ({} construct{}):",
            self.material + 1,
            self.shader,
            self.reasons.len(),
            if self.reasons.len() == 1 { "" } else { "s" }
        )?;
        for r in &self.reasons {
            write!(f, "\n  - {r}")?;
        }
        Ok(())
    }
}

/// String bindings of a module: (shader, parameter, value), and those of string arrays.
#[derive(Debug, Clone, PartialEq, Eq, Hash, Default)]
struct StringKey {
    strings: Vec<(ShaderRef, SmolStr, SmolStr)>,
    arrays: Vec<(ShaderRef, SmolStr, Vec<SmolStr>)>,
}

/// Float parameter values: (shader, parameter, value).
type FloatValues = Vec<(ShaderRef, SmolStr, f32)>;

/// A generated module (or its refusal) and the float parameter values it was generated for.
struct Built {
    assumed: Assumed,
    result: Result<GpuKernel, Fallback>,
}

enum Assumed {
    /// The parameters the module assumed (`wgsl::Module::assumed`: branches they decided) with their bound
    /// values as bits (`None`: not bound, the module used the default).
    Some(Vec<(ShaderRef, SmolStr, Option<u32>)>),
    /// A refusal may depend on any of them (and is cheap to generate again): all of them.
    All(FloatValues),
}

fn bound_bits(values: &FloatValues, r: ShaderRef, name: &str) -> Option<u32> {
    values.iter().find(|(r2, n, _)| *r2 == r && n == name).map(|(_, _, x)| x.to_bits())
}

impl Built {
    fn fits(&self, current: &FloatValues) -> bool {
        match &self.assumed {
            Assumed::Some(items) => items.iter().all(|(r, n, bits)| bound_bits(current, *r, n) == *bits),
            Assumed::All(values) => {
                values.len() == current.len()
                    && values
                        .iter()
                        .zip(current)
                        .all(|(a, b)| a.0 == b.0 && a.1 == b.1 && a.2.to_bits() == b.2.to_bits())
            }
        }
    }
}

pub(crate) struct GpuState {
    ctx: Arc<GpuContext>,
    /// Per material with a program and pixels: what its dispatch reads per pixel.
    points: Vec<Option<PointData>>,
    kernels: FxHashMap<(usize, StringKey), Vec<Built>>,
    /// The materials the last GPU frame rendered on the CPU.
    fallbacks: Vec<Fallback>,
    /// Whether additive materials keep their lights' contributions on the GPU path.
    contribution_cache: bool,
    /// The materials whose last GPU frame was combined from kept contributions.
    contribution_materials: Vec<usize>,
}

struct PointData {
    /// The material's pixels, in batch order.
    pixels: Vec<u32>,
    /// Globals filled from cache slots: name, `n × words` values.
    globals: Vec<(SmolStr, Vec<f32>)>,
    /// The `__cache_N` parameters: name, `n × words` values.
    params: Vec<(SmolStr, Vec<f32>)>,
    /// The batch grid's neighbours (`wgsl::NEIGHBOUR_INPUTS`: index + 1 in `pixels`, 0 for none), for the
    /// footprints of one-point texture lookups in lights.
    neighbours: [Vec<f32>; 4],
}

struct GpuKernel {
    kernel: gpu::Kernel,
    inputs: gpu::Inputs,
    /// The uniforms with the surface's parameters and the scene's spaces bound, the lights' not.
    base_uniforms: Vec<f32>,
    ci: (usize, usize),
    oi: (usize, usize),
    error: Option<usize>,
    /// Contribution caching (additive materials): the outputs with no light and with each light alone.
    kept: Kept,
}

/// The kept dispatches of one kernel: `out(∅)` and, per light of the module, the words the light read and
/// `out({k})`.
#[derive(Default)]
struct Kept {
    base: Option<Outputs>,
    alone: Vec<Option<(Vec<u32>, Outputs)>>,
}

/// The words of a uniform value (`false` for strings, which are compile-time constants).
fn uniform_words(v: &Value, out: &mut Vec<f32>) -> bool {
    match v {
        Value::Float(l) => out.push(*l.at(0)),
        Value::Triple(l) => out.extend_from_slice(l.at(0)),
        Value::Matrix(l) => out.extend_from_slice(l.at(0)),
        Value::Array(items) => return items.iter().all(|x| uniform_words(x, out)),
        Value::Str(_) | Value::Void => return false,
    }
    true
}

/// The uniform words light `k` of a module reads (its parameters with their bound flags, its spaces), as bits:
/// what a dispatch of the light alone depends on besides the surface's fixed uniforms.
fn light_words(inputs: &gpu::Inputs, k: usize) -> Vec<u32> {
    let mut words = Vec::new();
    for s in &inputs.layout().uniforms {
        if s.kind == SlotKind::Param(ShaderRef::Light(k)) || s.kind == SlotKind::Space(Some(ShaderRef::Light(k))) {
            let (o, w) = (s.offset as usize, s.words as usize);
            words.extend(inputs.uniforms[o..o + w].iter().map(|x| x.to_bits()));
            words.extend(s.flag.map(|f| inputs.uniforms[f as usize].to_bits()));
        }
    }
    words
}

/// The words of a value at `n` points, point after point.
fn point_words(v: &Value, n: usize, out: &mut Vec<f32>) {
    for i in 0..n {
        match v {
            Value::Float(l) => out.push(*l.at(i)),
            Value::Triple(l) => out.extend_from_slice(l.at(i)),
            Value::Matrix(l) => out.extend_from_slice(l.at(i)),
            _ => {}
        }
    }
}

fn string_value(v: &Value) -> Option<SmolStr> {
    match v {
        Value::Str(l) => Some(l.at(0).clone()),
        _ => None,
    }
}

fn string_array(v: &Value) -> Option<Vec<SmolStr>> {
    match v {
        Value::Array(items) => items.iter().map(string_value).collect(),
        _ => None,
    }
}

fn uniform_float(v: &Value) -> Option<f32> {
    match v {
        Value::Float(interp::Lanes::Uniform(x)) => Some(*x),
        _ => None,
    }
}

impl Engine {
    /// Attaches the GPU path: [`Engine::render_gpu`] then shades each material in one dispatch.
    pub fn attach_gpu(&mut self, ctx: Arc<GpuContext>) {
        let mut points: Vec<Option<PointData>> = (0..self.materials.len()).map(|_| None).collect();
        for (material, m) in self.materials.iter().enumerate() {
            let Some(program) = &m.program else { continue };
            let batches: Vec<_> = self.batches.iter().filter(|b| b.material == material).collect();
            if batches.is_empty() {
                continue;
            }
            let pixels: Vec<u32> = batches.iter().flat_map(|b| b.pixels.iter().copied()).collect();
            let mut globals = Vec::new();
            for (g, _) in self.scene.materials[material].rerender.iter().flat_map(|r| r.globals.iter()) {
                let mut values = Vec::new();
                for b in &batches {
                    if let Some(v) = b.globals.get(g) {
                        point_words(v, b.pixels.len(), &mut values);
                    }
                }
                globals.push((g.clone(), values));
            }
            let mut params = Vec::new();
            for p in program.params.iter().filter(|p| p.name.starts_with("__cache_")) {
                let mut values = Vec::new();
                for b in &batches {
                    if let Some(v) = b.instance.param(&p.name) {
                        point_words(v, b.pixels.len(), &mut values);
                    }
                }
                params.push((p.name.clone(), values));
            }
            // The renderer's grid (engine.rs `batch`): neighbours are pixels of the same batch.
            let width = self.width;
            let mut nb = Vec::with_capacity(pixels.len());
            let mut offset = 0u32;
            for b in &batches {
                let index: FxHashMap<u32, u32> =
                    b.pixels.iter().enumerate().map(|(i, &p)| (p, offset + i as u32)).collect();
                let find = |x: i64, y: i64| -> Option<u32> {
                    if x < 0 || y < 0 || x >= width as i64 {
                        return None;
                    }
                    index.get(&((y as u32) * width + x as u32)).copied()
                };
                for &p in &b.pixels {
                    let (x, y) = ((p % width) as i64, (p / width) as i64);
                    nb.push([find(x - 1, y), find(x + 1, y), find(x, y - 1), find(x, y + 1)]);
                }
                offset += b.pixels.len() as u32;
            }
            let neighbours = gpu::neighbour_inputs(nb);
            points[material] = Some(PointData { pixels, globals, params, neighbours });
        }
        self.gpu = Some(GpuState {
            ctx,
            points,
            kernels: FxHashMap::default(),
            fallbacks: Vec::new(),
            contribution_cache: true,
            contribution_materials: Vec::new(),
        });
    }

    /// With `false`, every GPU frame shades each material in one dispatch with all its lights; with `true` (the
    /// default) additive materials keep each light's contribution and dispatch only the lights that changed.
    /// (`Engine::set_light_cache(false)` and `set_contribution_cache(false)` turn it off too, as on the CPU.)
    pub fn set_gpu_contribution_cache(&mut self, on: bool) {
        if let Some(g) = &mut self.gpu {
            g.contribution_cache = on;
        }
    }

    /// Bytes the GPU path's kept dispatches hold (for [`Engine::light_cache_bytes`]).
    pub(crate) fn gpu_kept_bytes(&self) -> usize {
        let size = |o: &Outputs| (o.ci.len() + o.oi.len()) * 12;
        let Some(g) = &self.gpu else { return 0 };
        g.kernels
            .values()
            .flatten()
            .filter_map(|b| b.result.as_ref().ok())
            .map(|k| {
                k.kept.base.as_ref().map_or(0, size)
                    + k.kept.alone.iter().flatten().map(|(_, o)| size(o)).sum::<usize>()
            })
            .sum()
    }

    /// The materials (indices) whose last [`Engine::render_gpu`] frame was combined from kept per-light
    /// contributions on the GPU.
    pub fn gpu_contribution_materials(&self) -> &[usize] {
        self.gpu.as_ref().map_or(&[], |g| &g.contribution_materials)
    }

    /// The adapter of the attached GPU path.
    pub fn gpu_adapter(&self) -> Option<&str> {
        self.gpu.as_ref().map(|g| g.ctx.adapter.as_str())
    }

    /// The materials the last [`Engine::render_gpu`] frame rendered on the CPU, with every reason.
    pub fn gpu_fallbacks(&self) -> &[Fallback] {
        self.gpu.as_ref().map_or(&[], |g| &g.fallbacks)
    }

    /// [`Engine::render`] on the GPU: one dispatch per material, materials the WGSL back end refuses on the CPU
    /// path (listed by [`Engine::gpu_fallbacks`]). The first frame of a material (or of new string bindings of
    /// its lights) generates and compiles its module.
    pub fn render_gpu(&mut self, edits: &[Edit]) -> Result<Frame, Error> {
        let Some(mut state) = self.gpu.take() else {
            return Err(Error::new("no-gpu", "the engine has no GPU attached (`Engine::attach_gpu`)"));
        };
        let result = self.render_gpu_with(&mut state, edits);
        self.gpu = Some(state);
        result
    }

    fn render_gpu_with(&mut self, state: &mut GpuState, edits: &[Edit]) -> Result<Frame, Error> {
        self.apply_edits(edits)?;
        let start = Instant::now();
        let mut frame = self.base_frame();
        let mut on_cpu = vec![false; self.materials.len()];
        let GpuState { ctx, points, kernels, fallbacks, contribution_cache, contribution_materials } = state;
        fallbacks.clear();
        contribution_materials.clear();
        for (material, points) in points.iter().enumerate() {
            let Some(points) = points else { continue };
            let key = (material, self.string_key(material));
            let floats = self.float_values(material);
            let entries = kernels.entry(key.clone()).or_default();
            let at = match entries.iter().position(|b| b.fits(&floats)) {
                Some(at) => at,
                None => {
                    let result = self.build_kernel(ctx, material, &key.1, &floats, points);
                    let assumed = match &result {
                        Ok((_, assumed)) => Assumed::Some(
                            assumed.iter().map(|(r, n, _)| (*r, n.clone(), bound_bits(&floats, *r, n))).collect(),
                        ),
                        Err(_) => Assumed::All(floats.clone()),
                    };
                    // A refusal is kept for its exact values only: drop the one of earlier values.
                    entries.retain(|b| b.result.is_ok());
                    entries.push(Built { assumed, result: result.map(|(k, _)| k) });
                    entries.len() - 1
                }
            };
            match &mut entries[at].result {
                Err(fallback) => {
                    on_cpu[material] = true;
                    fallbacks.push(fallback.clone());
                }
                Ok(k) => {
                    let additive = self.materials[material].additivity == specialize::Additivity::Additive;
                    // The engine's switches govern both paths: light caching off evaluates every light.
                    let keep = additive && *contribution_cache && self.light_cache && self.contribution_cache;
                    if self.shade_material(ctx, material, k, points, keep, &mut frame)? {
                        contribution_materials.push(material);
                    }
                    frame.stats.gpu_materials += 1;
                }
            }
        }
        frame.stats.cpu_fallback_materials = state.fallbacks.len() as u64;
        if on_cpu.iter().any(|&c| c) {
            self.run_cpu(Some(&on_cpu), &mut frame)?;
        }
        frame.stats.wall = start.elapsed();
        Ok(frame)
    }

    /// The parameters of the material's surface and of its lights as bound this frame: (shader, name, value).
    fn bound_params(&self, material: usize) -> impl Iterator<Item = (ShaderRef, &SmolStr, &Value)> {
        let m = &self.materials[material];
        let surface = m.instance.iter().flat_map(|i| i.params.iter()).map(|(n, v)| (ShaderRef::Surface, n, v));
        let lights = m.lights.iter().enumerate().flat_map(move |(k, &l)| {
            self.lights[l].instance.params.iter().map(move |(n, v)| (ShaderRef::Light(k), n, v))
        });
        surface.chain(lights)
    }

    /// The string (and string-array) parameters of the material's surface and of its lights as bound this frame.
    fn string_key(&self, material: usize) -> StringKey {
        let mut key = StringKey::default();
        for (r, name, v) in self.bound_params(material) {
            if let Some(s) = string_value(v) {
                key.strings.push((r, name.clone(), s));
            } else if let Some(items) = string_array(v) {
                key.arrays.push((r, name.clone(), items));
            }
        }
        key
    }

    /// The uniform float parameters as bound this frame (a module may assume some: `wgsl::Module::assumed`).
    fn float_values(&self, material: usize) -> FloatValues {
        self.bound_params(material)
            .filter(|(_, name, _)| !name.starts_with("__cache_"))
            .filter_map(|(r, name, v)| uniform_float(v).map(|x| (r, name.clone(), x)))
            .collect()
    }

    fn build_kernel(
        &self,
        ctx: &GpuContext,
        material: usize,
        strings: &StringKey,
        floats: &FloatValues,
        points: &PointData,
    ) -> Result<(GpuKernel, FloatValues), Fallback> {
        let m = &self.materials[material];
        let program = m.program.as_ref().expect("a material with pixels has a program");
        let instance = m.instance.as_ref().expect("and an instance");
        let fallback = |reasons: Vec<String>| Fallback { material, shader: SmolStr::new(program.name()), reasons };
        let lights: Vec<&hir::TypedShader> = m.lights.iter().map(|&l| &*self.lights[l].shader.program.typed).collect();
        let mut options = Options { texture_lookups: Options::texture_lookups_from_env(), ..Options::default() };
        for (r, name, value) in &strings.strings {
            options = options.with_string(*r, name, value);
        }
        options.string_array_params = strings.arrays.clone();
        options.float_params = floats.clone();
        let module = wgsl::generate(&program.typed, &lights, &options)
            .map_err(|items| fallback(items.iter().map(|u| self.describe(material, u)).collect()))?;
        let n = points.pixels.len();
        let mut inputs = gpu::Inputs::new(&module.layout, n);
        let mut missing = Vec::new();
        for (owner, name) in inputs.spaces() {
            match owner {
                None => match self.spaces.get(&name) {
                    Some(m) => inputs.set_space(None, &name, &m),
                    None => missing.push(format!(
                        "in `{}`: the coordinate system \"{name}\" is not defined in the scene (the CPU path stops \
                         where it is used)",
                        program.name()
                    )),
                },
                Some(ShaderRef::Surface) => inputs.set_space(owner, &name, &instance.shader_to_current),
                Some(ShaderRef::Light(_)) => {}
            }
        }
        if !missing.is_empty() {
            return Err(fallback(missing));
        }
        for (g, values) in &points.globals {
            inputs.set_global_points(g, values);
        }
        for (name, values) in wgsl::NEIGHBOUR_INPUTS.iter().zip(&points.neighbours) {
            inputs.set_global_points(name, values);
        }
        if !module.textures.is_empty() {
            let cache = texture::TextureCache::new();
            let mut maps = Vec::new();
            let mut problems = Vec::new();
            for name in &module.textures {
                match cache.get(name, &self.scene.texture_path) {
                    Ok(m) => maps.push(m),
                    Err(e) => problems.push(format!(
                        "in `{}`: texture map \"{name}\": {e} (the CPU path stops where it is used)",
                        program.name()
                    )),
                }
            }
            if !problems.is_empty() {
                return Err(fallback(problems));
            }
            let refs: Vec<&texture::TextureMap> = maps.iter().map(|m| &**m).collect();
            inputs.textures = gpu::pack_maps(&refs);
        }
        for (p, values) in &points.params {
            inputs.bind_param(ShaderRef::Surface, p, values);
        }
        for (name, v) in &instance.params {
            let mut words = Vec::new();
            if !name.starts_with("__cache_") && uniform_words(v, &mut words) {
                inputs.bind_param(ShaderRef::Surface, name, &words);
            }
        }
        let kernel =
            gpu::Kernel::new(ctx, &module).map_err(|e| fallback(vec![format!("in `{}`: {e}", program.name())]))?;
        let slot = |name: &str| module.layout.output(name).map(|s| (s.offset as usize, s.words as usize));
        let ci = slot("Ci").unwrap_or((usize::MAX, 0));
        let oi = slot("Oi").unwrap_or((usize::MAX, 0));
        let error = module.layout.outputs.iter().find(|s| s.kind == SlotKind::Error).map(|s| s.offset as usize);
        let base_uniforms = inputs.uniforms.clone();
        Ok((GpuKernel { kernel, inputs, base_uniforms, ci, oi, error, kept: Kept::default() }, module.assumed))
    }

    /// Shades the material's pixels into `frame`: with `contributions`, from the kept dispatches with no light and
    /// each light alone (dispatching those whose words changed); else (or when a kept output is not finite) one
    /// dispatch with every light. Returns whether the kept contributions made the frame.
    fn shade_material(
        &self,
        ctx: &GpuContext,
        material: usize,
        k: &mut GpuKernel,
        points: &PointData,
        contributions: bool,
        frame: &mut Frame,
    ) -> Result<bool, Error> {
        self.bind_lights(material, k);
        let lights = self.materials[material].lights.len();
        let mut outputs = None;
        if contributions {
            k.inputs.set_lights(Some(&[]));
            if k.kept.base.is_none() {
                k.kept.base = Some(self.dispatch(ctx, material, k, points)?);
            }
            k.kept.alone.resize_with(lights, || None);
            for light in 0..lights {
                let words = light_words(&k.inputs, light);
                if k.kept.alone[light].as_ref().is_some_and(|(w, _)| *w == words) {
                    frame.stats.lights_cached += 1;
                    continue;
                }
                k.inputs.set_lights(Some(&[light]));
                let out = self.dispatch(ctx, material, k, points)?;
                k.kept.alone[light] = Some((words, out));
                frame.stats.lights_run += 1;
            }
            let base = k.kept.base.as_ref().expect("set above");
            let alone: Vec<&Outputs> = k.kept.alone.iter().flatten().map(|(_, o)| o).collect();
            outputs = combine(base, &alone);
        }
        let combined = outputs.is_some();
        let outputs = match outputs {
            Some(o) => o,
            None => {
                k.inputs.set_lights(None);
                frame.stats.lights_run += lights as u64;
                self.dispatch(ctx, material, k, points)?
            }
        };
        for (i, &p) in points.pixels.iter().enumerate() {
            frame.ci[p as usize] = outputs.ci[i];
            frame.oi[p as usize] = outputs.oi[i];
        }
        Ok(combined)
    }

    /// Binds this frame's light parameters and spaces (every light on).
    fn bind_lights(&self, material: usize, k: &mut GpuKernel) {
        let m = &self.materials[material];
        k.inputs.uniforms.copy_from_slice(&k.base_uniforms);
        for (idx, &l) in m.lights.iter().enumerate() {
            let light = &self.lights[l].instance;
            for (name, v) in &light.params {
                let mut words = Vec::new();
                if uniform_words(v, &mut words) {
                    k.inputs.bind_param(ShaderRef::Light(idx), name, &words);
                }
            }
            for (owner, name) in k.inputs.spaces() {
                if owner == Some(ShaderRef::Light(idx)) {
                    k.inputs.set_space(owner, &name, &light.shader_to_current);
                }
            }
        }
    }

    /// Runs the dispatch as bound and downloads the material's `Ci`/`Oi` per pixel (in `points` order); a
    /// point with error bits is the interpreter's runtime error.
    fn dispatch(&self, ctx: &GpuContext, material: usize, k: &GpuKernel, points: &PointData) -> Result<Outputs, Error> {
        let m = &self.materials[material];
        let out = k
            .kernel
            .run(ctx, &k.inputs)
            .map_err(|e| Error::new("gpu", format!("the GPU dispatch of material {} failed: {e}", material + 1)))?;
        let n = points.pixels.len();
        let read = |(o, w): (usize, usize), i: usize| -> [f32; 3] {
            if w < 3 { [0.0; 3] } else { [out.data[o * n + i], out.data[(o + 1) * n + i], out.data[(o + 2) * n + i]] }
        };
        let mut outputs = Outputs { ci: Vec::with_capacity(n), oi: Vec::with_capacity(n) };
        for (i, &p) in points.pixels.iter().enumerate() {
            if let Some(e) = k.error {
                let bits = out.data[e * n + i] as u32;
                if bits != 0 {
                    let what: Vec<&str> =
                        wgsl::ERROR_BITS.iter().filter(|(b, _)| bits & b != 0).map(|(_, w)| *w).collect();
                    return Err(Error::new(
                        "runtime",
                        format!(
                            "at pixel ({}, {}): `{}` on the GPU: {} (the interpreter stops here)",
                            p % self.width,
                            p / self.width,
                            m.program.as_ref().map_or("?", |p| p.name()),
                            what.join(", ")
                        ),
                    ));
                }
            }
            outputs.ci.push(read(k.ci, i));
            outputs.oi.push(read(k.oi, i));
        }
        Ok(outputs)
    }

    /// One refused construct: where (file:line and the line's text, in the re-render program or a light), in
    /// which shader, and why.
    fn describe(&self, material: usize, u: &wgsl::Unsupported) -> String {
        let at = match u.at {
            At::Expr(e) => ErrorAt::Expr(e),
            At::Stmt(s) => ErrorAt::Stmt(s),
            At::Shader => ErrorAt::Shader,
        };
        let m = &self.materials[material];
        let place = if m.program.as_ref().is_some_and(|p| p.name() == u.shader) {
            self.compiler.locate(&m.virtual_path, at)
        } else {
            m.lights
                .iter()
                .map(|&l| &self.lights[l].shader)
                .find(|s| s.program.name() == u.shader)
                .and_then(|s| self.library.locate(s, at))
                .and_then(|r| compile::place(self.library.database(), r))
        };
        match place {
            Some(p) => format!("{}:{}: in `{}`: `{}`: {}", p.path, p.line, u.shader, p.text, u.reason),
            None => format!("in `{}`: {}", u.shader, u.reason),
        }
    }
}
