//! The CPU re-render engine: opens a deep framebuffer, compiles each material's re-render program, rebuilds the
//! lights from the recorded scene, and renders light edits through the interpreter, batch by batch on rayon,
//! with light caching (`contributions.rs`, `cache.rs`); binding shaders and building batches is `setup.rs`.
//!
//! Batches are the host renderer's: each 16×16 tile's pixels grouped by material (and by primitive where the
//! deep framebuffer has a `prim` channel), in pixel order, so a re-render program that takes derivatives sees
//! the same grid. Every batch is independent and its pixels are written to their own places, so any thread
//! count gives the same bits.

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::{Duration, Instant};

use hir::ShaderKind;
use interp::{Globals, Grid, Instance, Program, ShadeCall};
use rayon::prelude::*;
use render::env::{FrameSpaces, RenderEnv};
use render::maps::SceneMaps;
use render::shaders::{CompiledShader, ShaderLibrary};

use crate::Error;
use crate::cache::{BatchLights, FrameLights};
use crate::compile::TextCompiler;
use crate::contributions::{BatchContributions, FrameLight, Outputs};
use crate::edit::{Edit, EditError, handle_text};
use crate::scene::SceneDesc;
use crate::setup::{bind, bind_known, channel, check_program, lanes3, make_batch, uv_derivative_call};

/// Batches are at most `TILE × TILE` pixels of one tile, as in the host renderer.
pub const TILE: u32 = render::frame::TILE;

/// How to open a deep framebuffer.
#[derive(Debug, Clone, Default)]
pub struct EngineOptions {
    /// Folders searched for light shaders (`NAME.sl`, before the search path the deep framebuffer records) and
    /// for the `#include`s of every program.
    pub include_paths: Vec<PathBuf>,
    /// Worker threads (default: rayon's pool, one per core). The image is the same for any count.
    pub threads: Option<usize>,
}

/// A preview: `Ci`/`Oi` per pixel, row-major, top row first (0 where nothing is visible, like the renderer).
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    pub width: u32,
    pub height: u32,
    pub ci: Vec<[f32; 3]>,
    pub oi: Vec<[f32; 3]>,
    pub stats: FrameStats,
}

/// What a frame cost.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct FrameStats {
    pub wall: Duration,
    pub batches: u64,
    /// Light evaluations run by the interpreter (cache misses, or every evaluation without the cache).
    pub lights_run: u64,
    /// Light evaluations answered by the cache.
    pub lights_cached: u64,
    /// GPU frames: materials shaded on the GPU (one dispatch each).
    pub gpu_materials: u64,
    /// GPU frames: materials the WGSL back end refused, rendered on the CPU instead (see
    /// [`Engine::gpu_fallbacks`]).
    pub cpu_fallback_materials: u64,
}

impl Frame {
    /// Writes `R,G,B,A` (alpha: the mean of `Oi`, as the renderer's displays) as a float OpenEXR.
    pub fn write_exr(&self, path: &Path) -> Result<(), Error> {
        let mut channels: Vec<(String, Vec<f32>)> = Vec::new();
        for (k, c) in ["R", "G", "B"].iter().enumerate() {
            channels.push((c.to_string(), self.ci.iter().map(|v| v[k]).collect()));
        }
        channels.push(("A".into(), self.oi.iter().map(|o| (o[0] + o[1] + o[2]) / 3.0).collect()));
        let image = texture::Image::new(self.width as usize, self.height as usize, channels)
            .map_err(|e| Error::new("write-failed", e.to_string()))?;
        texture::write_exr(path, &image, &texture::ExrOptions::default())
            .map_err(|e| Error::new("write-failed", format!("cannot write `{}`: {e}", path.display())))
    }
}

pub(crate) struct MaterialRt {
    /// The re-render program; `None`: the pixels show the reference.
    pub(crate) program: Option<Arc<Program>>,
    /// The program with the material's (uniform) parameters bound, no cache slots.
    pub(crate) instance: Option<Instance>,
    /// The virtual path the program was compiled under (for diagnostics).
    pub(crate) virtual_path: PathBuf,
    /// Scene light indices on for the material (lights whose shader is known).
    pub(crate) lights: Vec<usize>,
    /// Whether the program's outputs are proven sums of per-light terms (then its lights' contributions are
    /// cached, `contributions.rs`), and why not otherwise.
    pub(crate) additivity: specialize::Additivity,
}

pub(crate) struct LightRt {
    pub(crate) handle: rib::LightHandle,
    pub(crate) shader: Arc<CompiledShader>,
    /// As the deep framebuffer records it.
    original: rib::ShaderInstance,
    /// With the edits of the last frame.
    current: rib::ShaderInstance,
    pub(crate) instance: Instance,
    version: u64,
    /// The instance and version as recorded (the reference beauty was rendered with these).
    recorded_instance: Instance,
    recorded_version: u64,
}

pub(crate) struct Batch {
    pub(crate) material: usize,
    /// Pixel indices (y · width + x).
    pub(crate) pixels: Vec<u32>,
    pub(crate) grid: Grid,
    pub(crate) seeds: Vec<u32>,
    /// The re-render program with the material's parameters and the cache slots of these pixels bound.
    pub(crate) instance: Instance,
    pub(crate) globals: Globals,
}

/// The re-render engine of one deep framebuffer.
pub struct Engine {
    pub(crate) scene: SceneDesc,
    pub(crate) width: u32,
    pub(crate) height: u32,
    pub(crate) reference_ci: Vec<[f32; 3]>,
    pub(crate) reference_oi: Vec<[f32; 3]>,
    pub(crate) materials: Vec<MaterialRt>,
    pub(crate) lights: Vec<LightRt>,
    pub(crate) batches: Vec<Batch>,
    caches: Vec<BatchLights>,
    /// Per batch: the lights' contributions, for materials proven additive.
    contributions: Vec<BatchContributions>,
    pub(crate) spaces: FrameSpaces,
    options: rib::Options,
    attributes: rib::Attributes,
    maps: SceneMaps,
    next_version: u64,
    pool: Option<rayon::ThreadPool>,
    pub(crate) light_cache: bool,
    /// Whether additive materials keep their lights' contributions (with `light_cache`).
    pub(crate) contribution_cache: bool,
    /// The frame rendered when the engine opened (every light evaluated once, the cache filled).
    warm: Option<Frame>,
    /// For runtime errors in light shaders: their source lines.
    pub(crate) library: ShaderLibrary,
    /// The re-render programs' database (their source lines, for GPU diagnostics).
    pub(crate) compiler: TextCompiler,
    /// The GPU path, once attached (`attach_gpu`).
    pub(crate) gpu: Option<crate::gpu_backend::GpuState>,
}

impl Engine {
    /// Opens a deep framebuffer written by `relit precompute` (or `relit render --dfb`), compiles its programs
    /// and lights, and renders it once with no edits (filling the light cache).
    pub fn open(path: &Path, options: &EngineOptions) -> Result<Engine, Error> {
        let image = texture::read_image(path).map_err(|e| {
            Error::new("unreadable-dfb", format!("cannot read the deep framebuffer `{}`: {e}", path.display()))
        })?;
        Engine::from_image(&image, options)
    }

    /// [`Engine::open`] for an image already read.
    pub fn from_image(image: &texture::Image, options: &EngineOptions) -> Result<Engine, Error> {
        let json = match image.attribute(render::dfb::SCENE_ATTRIBUTE) {
            Some(texture::AttrValue::String(s)) => serde_json::from_str::<serde_json::Value>(s)
                .map_err(|e| Error::new("bad-dfb", format!("the `relit:scene` header is not JSON: {e}")))?,
            _ => {
                return Err(Error::new(
                    "bad-dfb",
                    "the image has no `relit:scene` header: it is not a deep framebuffer (write one with `relit precompute`)",
                ));
            }
        };
        let scene = SceneDesc::from_json(&json)?;
        let (width, height) = (scene.camera.xres(), scene.camera.yres());
        if image.width() != width as usize || image.height() != height as usize {
            return Err(Error::new(
                "bad-dfb",
                format!(
                    "the image is {}×{} but its scene description says {width}×{height}",
                    image.width(),
                    image.height()
                ),
            ));
        }
        let need = |name: &str| {
            channel(image, name)
                .ok_or_else(|| Error::new("bad-dfb", format!("the deep framebuffer has no `{name}` channel")))
        };
        let id = need("id")?;
        let plane3 = |prefix: &str| -> Result<Vec<[f32; 3]>, Error> {
            let (r, g, b) =
                (need(&format!("{prefix}.R"))?, need(&format!("{prefix}.G"))?, need(&format!("{prefix}.B"))?);
            Ok((0..r.len()).map(|i| [r[i], g[i], b[i]]).collect())
        };
        let reference_ci = plane3("Ci")?;
        let reference_oi = plane3("Oi")?;

        // Lights: compiled from the shader search path, bound as the renderer binds them.
        let mut search_path = options.include_paths.clone();
        search_path.extend(scene.search_path.iter().cloned());
        let mut library = ShaderLibrary::new(search_path, options.include_paths.clone());
        let w2c = scene.camera.world_to_camera();
        let mut next_version = 1;
        let mut lights = Vec::with_capacity(scene.lights.len());
        for l in &scene.lights {
            let shader = library
                .get(&l.shader.name)
                .map_err(|e| Error::new("light-shader", format!("light `{}`: {e}", handle_text(&l.handle))))?;
            if shader.program.kind() != ShaderKind::Light {
                return Err(Error::new(
                    "light-shader",
                    format!(
                        "light `{}` names `{}`, which is a {} shader",
                        handle_text(&l.handle),
                        l.shader.name,
                        shader.program.kind().name()
                    ),
                ));
            }
            let instance = bind(&shader.program, &l.shader, &w2c)?;
            lights.push(LightRt {
                handle: l.handle.clone(),
                shader,
                original: l.shader.clone(),
                current: l.shader.clone(),
                instance: instance.clone(),
                version: next_version,
                recorded_instance: instance,
                recorded_version: next_version,
            });
            next_version += 1;
        }

        // Materials: each re-render program, checked against the cache layout.
        let mut compiler = TextCompiler::new(&options.include_paths);
        let mut materials = Vec::with_capacity(scene.materials.len());
        let mut instances = Vec::with_capacity(scene.materials.len());
        for (i, m) in scene.materials.iter().enumerate() {
            let light_ids: Vec<usize> = m.lights.iter().map(|&l| l as usize).filter(|&l| l < lights.len()).collect();
            let Some(rr) = &m.rerender else {
                materials.push(MaterialRt {
                    program: None,
                    instance: None,
                    virtual_path: PathBuf::new(),
                    lights: light_ids,
                    additivity: specialize::Additivity::Additive,
                });
                instances.push(None);
                continue;
            };
            let virtual_path = PathBuf::from(format!("<dfb material {}>/{}.rerender.sl", i + 1, rr.shader));
            let program = compiler.compile(&virtual_path, &rr.source, &rr.shader)?;
            check_program(&program, m, &rr.globals)?;
            let instance = match &m.surface {
                Some(s) => bind_known(&program, s, &w2c)?,
                None => Instance::new(program.clone(), shadeops::matrix::IDENTITY),
            };
            let reads =
                specialize::SurfaceReads::of_lights(light_ids.iter().map(|&l| &*lights[l].shader.program.typed));
            let additivity = compiler.additivity(&virtual_path, &reads);
            materials.push(MaterialRt {
                program: Some(program),
                instance: Some(instance.clone()),
                virtual_path,
                lights: light_ids,
                additivity,
            });
            instances.push(Some(instance));
        }

        // Batches: tiles, then material (and primitive, when recorded), in pixel order.
        let prim = channel(image, "prim");
        let jacobian = ["grid.dudx", "grid.dudy", "grid.dvdx", "grid.dvdy"].map(|c| channel(image, c));
        if jacobian.iter().any(Option::is_none) {
            // Without ∂(u,v)/∂(x,y) every uv derivative would be 0: refuse rather than preview something else.
            let programs =
                materials.iter().filter_map(|m| m.program.as_deref()).chain(lights.iter().map(|l| &*l.shader.program));
            for program in programs {
                if let Some(f) = uv_derivative_call(program) {
                    return Err(Error::new(
                        "needs-grid",
                        format!(
                            "`{}` calls `{f}`, which needs the surface's ∂(u,v)/∂(x,y) per pixel; the deep framebuffer \
                             has no `grid.dudx`, `grid.dudy`, `grid.dvdx`, `grid.dvdy` channels",
                            program.name()
                        ),
                    ));
                }
            }
        }
        let orientation = channel(image, "grid.orientation");
        let mut batches = Vec::new();
        for ty in 0..height.div_ceil(TILE) {
            for tx in 0..width.div_ceil(TILE) {
                let mut groups: Vec<((u32, u32), Vec<u32>)> = Vec::new();
                for y in ty * TILE..((ty + 1) * TILE).min(height) {
                    for x in tx * TILE..((tx + 1) * TILE).min(width) {
                        let p = y * width + x;
                        let mat = id[p as usize] as u32;
                        if mat == 0 || mat as usize > materials.len() || materials[mat as usize - 1].program.is_none() {
                            continue;
                        }
                        let key = (mat, prim.map_or(0, |c| c[p as usize] as u32));
                        match groups.iter_mut().find(|(k, _)| *k == key) {
                            Some((_, v)) => v.push(p),
                            None => groups.push((key, vec![p])),
                        }
                    }
                }
                groups.sort_by_key(|(k, _)| *k);
                for ((mat, _), pixels) in groups {
                    let material = mat as usize - 1;
                    let base = instances[material].as_ref().expect("a program");
                    batches.push(make_batch(image, &scene, material, base, pixels, width, &jacobian, orientation)?);
                }
            }
        }
        let caches = batches.iter().map(|_| BatchLights::default()).collect();
        let contributions = batches.iter().map(|_| BatchContributions::default()).collect();
        let rib_scene = rib::Scene { coordinate_systems: scene.coordinate_systems.clone(), ..Default::default() };
        let spaces = FrameSpaces::new(&scene.camera, &rib_scene);
        let maps = SceneMaps::new(scene.texture_path.clone());
        let pool = match options.threads {
            Some(n) => Some(
                rayon::ThreadPoolBuilder::new()
                    .num_threads(n.max(1))
                    .build()
                    .map_err(|e| Error::new("threads", e.to_string()))?,
            ),
            None => None,
        };
        let mut engine = Engine {
            scene,
            width,
            height,
            reference_ci,
            reference_oi,
            materials,
            lights,
            batches,
            caches,
            contributions,
            spaces,
            options: rib::Options::default(),
            attributes: rib::Attributes::default(),
            maps,
            next_version,
            pool,
            light_cache: true,
            contribution_cache: true,
            warm: None,
            library,
            compiler,
            gpu: None,
        };
        engine.warm = Some(engine.render(&[])?);
        Ok(engine)
    }

    pub fn width(&self) -> u32 {
        self.width
    }

    pub fn height(&self) -> u32 {
        self.height
    }

    pub fn scene(&self) -> &SceneDesc {
        &self.scene
    }

    /// The frame rendered when the engine opened (no edits, every light evaluated).
    pub fn warm_frame(&self) -> Option<&Frame> {
        self.warm.as_ref()
    }

    /// The reference beauty the deep framebuffer holds (`Ci`, `Oi` of the full render).
    pub fn reference(&self) -> Frame {
        Frame {
            width: self.width,
            height: self.height,
            ci: self.reference_ci.clone(),
            oi: self.reference_oi.clone(),
            stats: FrameStats::default(),
        }
    }

    /// With `false`, every frame evaluates every light (for timing and for checking the caches); the caches
    /// — light results, and the contributions of additive materials — are kept as they are.
    pub fn set_light_cache(&mut self, on: bool) {
        self.light_cache = on;
    }

    /// With `false` (and the light cache on), additive materials use light-result caching too: bit-identical to
    /// evaluating every light, at the cost of running every light loop body per frame.
    pub fn set_contribution_cache(&mut self, on: bool) {
        self.contribution_cache = on;
    }

    /// Forgets the cached results of a light: the next frame runs it again (as after an edit of it).
    pub fn invalidate(&mut self, handle: &rib::LightHandle) {
        if let Some(i) = self.scene.light_index(handle) {
            self.lights[i].version = self.next_version;
            self.next_version += 1;
        }
    }

    /// Light handles in scene order.
    pub fn light_handles(&self) -> Vec<rib::LightHandle> {
        self.lights.iter().map(|l| l.handle.clone()).collect()
    }

    /// The compiled shader of a light.
    pub fn light_program(&self, handle: &rib::LightHandle) -> Option<&Arc<Program>> {
        self.scene.light_index(handle).map(|i| &self.lights[i].shader.program)
    }

    /// Bytes the light caches hold (roughly): light results and kept contributions.
    pub fn light_cache_bytes(&self) -> usize {
        self.caches.iter().map(BatchLights::approx_bytes).sum::<usize>()
            + self.contributions.iter().map(BatchContributions::approx_bytes).sum::<usize>()
            + self.gpu_kept_bytes()
    }

    /// Per material with a re-render program: its name and whether its lights' contributions are cached (with the
    /// reason when not).
    pub fn material_additivity(&self) -> Vec<(String, specialize::Additivity)> {
        self.materials
            .iter()
            .filter_map(|m| Some((m.program.as_ref()?.name().to_string(), m.additivity.clone())))
            .collect()
    }

    /// Checks edits against the scene's lights and their shaders.
    pub fn validate(&self, edits: &[Edit]) -> Result<(), EditError> {
        for e in edits {
            let Some(i) = self.scene.light_index(&e.light) else {
                return Err(EditError::UnknownLight {
                    light: handle_text(&e.light),
                    known: self.lights.iter().map(|l| handle_text(&l.handle)).collect(),
                });
            };
            e.validate(&self.lights[i].shader.program)?;
        }
        Ok(())
    }

    /// Renders the scene with `edits` applied to the lights as the deep framebuffer recorded them (edits do not
    /// accumulate across calls: each frame is the recorded scene plus its edits). Lights whose parameters and
    /// transform are those of the previous frame come from the light cache.
    pub fn render(&mut self, edits: &[Edit]) -> Result<Frame, Error> {
        self.apply_edits(edits)?;
        let start = Instant::now();
        let mut frame = self.base_frame();
        self.run_cpu(None, &mut frame)?;
        frame.stats.wall = start.elapsed();
        Ok(frame)
    }

    /// The frame every preview starts from: the reference (pixels of no batch — background, materials without a
    /// re-render program — do not depend on the lights).
    pub(crate) fn base_frame(&self) -> Frame {
        Frame {
            width: self.width,
            height: self.height,
            ci: self.reference_ci.clone(),
            oi: self.reference_oi.clone(),
            stats: FrameStats::default(),
        }
    }

    /// The lights as the recorded scene plus `edits` (a light whose binding changed gets a new cache version; one
    /// back as recorded gets its recorded version again).
    pub(crate) fn apply_edits(&mut self, edits: &[Edit]) -> Result<(), Error> {
        self.validate(edits).map_err(|e| Error::new("bad-edit", e.to_string()))?;
        let w2c = self.scene.camera.world_to_camera();
        for i in 0..self.lights.len() {
            let mut shader = self.lights[i].original.clone();
            for e in edits.iter().filter(|e| self.scene.light_index(&e.light) == Some(i)) {
                e.apply(&mut shader, &self.lights[i].shader.program);
            }
            if shader == self.lights[i].current {
                continue;
            }
            let l = &mut self.lights[i];
            if shader == l.original {
                // Back as recorded: the reference holds it again (no run for contribution caching).
                l.instance = l.recorded_instance.clone();
                l.version = l.recorded_version;
            } else {
                l.instance = bind(&l.shader.program, &shader, &w2c)?;
                l.version = self.next_version;
                self.next_version += 1;
            }
            l.current = shader;
        }
        Ok(())
    }

    /// Runs the batches on the CPU (those of the materials `only` marks, or all) into `frame`.
    pub(crate) fn run_cpu(&mut self, only: Option<&[bool]>, frame: &mut Frame) -> Result<(), Error> {
        // Per material: its light instances and their versions, for this frame.
        let per_material: Vec<(Vec<Instance>, Vec<u64>)> = self
            .materials
            .iter()
            .map(|m| {
                (
                    m.lights.iter().map(|&l| self.lights[l].instance.clone()).collect(),
                    m.lights.iter().map(|&l| self.lights[l].version).collect(),
                )
            })
            .collect();
        let lights_rt = &self.lights;
        let materials = &self.materials;
        let (reference_ci, reference_oi) = (&self.reference_ci, &self.reference_oi);
        let env_parts = (&self.spaces, &self.attributes, &self.options, &self.maps);
        let clipping = self.scene.camera.clipping().map(|c| c as f32);
        let resolution = [self.width, self.height];
        let use_cache = self.light_cache;
        let use_contributions = self.contribution_cache;
        let batches = &self.batches;
        let additive: Vec<bool> =
            self.materials.iter().map(|m| m.additivity == specialize::Additivity::Additive).collect();
        let work = |(batch, (cache, kept)): (&Batch, (&mut BatchLights, &mut BatchContributions))|
         -> Result<Option<BatchOut>, BatchError> {
            if only.is_some_and(|o| !o[batch.material]) {
                return Ok(None);
            }
            let (lights, versions) = &per_material[batch.material];
            let env = RenderEnv {
                spaces: env_parts.0,
                attributes: env_parts.1,
                options: env_parts.2,
                maps: env_parts.3,
                resolution,
                clipping,
            };
            if use_cache && use_contributions && additive[batch.material] {
                // Each light alone, kept per version: an edit runs the edited light only.
                let n = batch.pixels.len();
                let shade = |alone: &[Instance]| -> Result<Outputs, interp::RuntimeError> {
                    let call = ShadeCall {
                        object_to_current: batch.instance.shader_to_current,
                        lights: alone,
                        ..ShadeCall::new(&env, &batch.grid, &batch.seeds)
                    };
                    let mut g = batch.globals.clone();
                    interp::run(&batch.instance, &mut g, &call)?;
                    Ok(Outputs { ci: lanes3(g.get("Ci"), n), oi: lanes3(g.get("Oi"), n) })
                };
                let frame_lights: Vec<FrameLight<'_>> = materials[batch.material]
                    .lights
                    .iter()
                    .zip(lights.iter().zip(versions))
                    .map(|(&l, (now, &version))| FrameLight {
                        now,
                        version,
                        recorded: &lights_rt[l].recorded_instance,
                        recorded_version: lights_rt[l].recorded_version,
                    })
                    .collect();
                let reference = Outputs {
                    ci: batch.pixels.iter().map(|&p| reference_ci[p as usize]).collect(),
                    oi: batch.pixels.iter().map(|&p| reference_oi[p as usize]).collect(),
                };
                if let Some(combined) =
                    kept.frame(&frame_lights, &reference, shade).map_err(|error| BatchError { error })?
                {
                    let Outputs { ci, oi } = combined.outputs;
                    return Ok(Some(BatchOut { ci, oi, run: combined.run, cached: combined.cached }));
                }
            }
            let frame_lights = FrameLights::new(cache, versions);
            let counted = CountingLights { n: std::cell::Cell::new(0) };
            let light_cache: &dyn interp::LightCache = if use_cache { &frame_lights } else { &counted };
            let call = ShadeCall {
                env: &env,
                grid: &batch.grid,
                seeds: &batch.seeds,
                object_to_current: batch.instance.shader_to_current,
                lights,
                displacement_params: None,
                surface_params: None,
                observer: None,
                light_cache: Some(light_cache),
            };
            let mut g = batch.globals.clone();
            interp::run(&batch.instance, &mut g, &call).map_err(|error| BatchError { error })?;
            let n = batch.pixels.len();
            let (run, cached) = if use_cache {
                (frame_lights.misses.get() as u64, frame_lights.hits.get() as u64)
            } else {
                (counted.n.get() as u64, 0)
            };
            Ok(Some(BatchOut { ci: lanes3(g.get("Ci"), n), oi: lanes3(g.get("Oi"), n), run, cached }))
        };
        let results: Vec<Result<Option<BatchOut>, BatchError>> = match &self.pool {
            Some(pool) => pool.install(|| {
                batches
                    .par_iter()
                    .zip(self.caches.par_iter_mut().zip(self.contributions.par_iter_mut()))
                    .map(work)
                    .collect()
            }),
            None => batches
                .par_iter()
                .zip(self.caches.par_iter_mut().zip(self.contributions.par_iter_mut()))
                .map(work)
                .collect(),
        };
        for (k, r) in results.into_iter().enumerate() {
            let Some(out) = r.map_err(|e| self.runtime_error(k, e))? else { continue };
            let batch = &self.batches[k];
            for (i, &p) in batch.pixels.iter().enumerate() {
                frame.ci[p as usize] = out.ci[i];
                frame.oi[p as usize] = out.oi[i];
            }
            frame.stats.lights_run += out.run;
            frame.stats.lights_cached += out.cached;
            frame.stats.batches += 1;
        }
        Ok(())
    }

    fn runtime_error(&self, k: usize, e: BatchError) -> Error {
        let batch = &self.batches[k];
        let point = e.error.point.unwrap_or(0).min(batch.pixels.len().saturating_sub(1));
        let p = batch.pixels.get(point).copied().unwrap_or(0);
        let (x, y) = (p % self.width, p / self.width);
        // A light shader's error has a source line in the light library.
        let place = self
            .lights
            .iter()
            .find(|l| l.shader.name == e.error.shader)
            .and_then(|l| self.library.locate(&l.shader, e.error.at))
            .and_then(|r| {
                let db = self.library.database();
                let file = db.file(r.file)?;
                let line = db::line_index(db, file).line_of(r.range.start()) + 1;
                Some(format!(" ({}:{line})", file.path(db).display()))
            })
            .unwrap_or_default();
        Error::new("runtime", format!("at pixel ({x}, {y}): {}{place}", e.error))
    }
}

/// Counts light evaluations when the cache is off (it answers nothing and stores nothing).
struct CountingLights {
    n: std::cell::Cell<u32>,
}

impl interp::LightCache for CountingLights {
    fn lookup(&self, _: usize, _: usize, _: &interp::LightInputs<'_>) -> Option<Arc<interp::LightEval>> {
        self.n.set(self.n.get() + 1);
        None
    }
    fn store(&self, _: usize, _: usize, _: &interp::LightInputs<'_>, _: &Arc<interp::LightEval>) {}
}

struct BatchOut {
    ci: Vec<[f32; 3]>,
    oi: Vec<[f32; 3]>,
    run: u64,
    cached: u64,
}

struct BatchError {
    error: interp::RuntimeError,
}
