//! One frame: primary rays per pixel through the pixel centres, tiles shaded on threads, per-tile batches of
//! the pixels that see the same primitive (the interpreter's grid), displacement before surface, and the
//! framebuffer of Ci/Oi, depth and AOVs. Deterministic: tiles are independent and merged in tile order, so any
//! thread count gives the same image.

use std::time::{Duration, Instant};

use interp::{Globals, Grid, Lanes, Neighbours, ShadeCall, Value};
use rayon::prelude::*;
use smol_str::SmolStr;

use crate::env::{RenderEnv, to_m44};
use crate::prepare::Prepared;

/// Tiles are `TILE × TILE` pixels.
pub const TILE: u32 = 16;

/// The result of a render: per-pixel planes, row-major, top row first.
#[derive(Debug, Clone, PartialEq)]
pub struct Framebuffer {
    pub width: u32,
    pub height: u32,
    pub ci: Vec<[f32; 3]>,
    pub oi: Vec<[f32; 3]>,
    /// Camera-space depth of the visible surface (`f32::INFINITY` where nothing is hit).
    pub z: Vec<f32>,
    /// The attribute set (material) index of the visible primitive + 1, 0 where nothing is hit.
    pub material: Vec<u32>,
    /// The visible primitive + 1 (0: nothing), and its pixel grid: ∂(u,v)/∂(x,y) and the orientation sign — what
    /// a re-render needs to batch pixels and take derivatives as this frame did.
    pub prim: Vec<u32>,
    pub uv_jacobian: Vec<[f32; 4]>,
    pub orientation: Vec<f32>,
    /// AOV planes in the order of `Prepared::aovs`, each `components` floats per pixel.
    pub aovs: Vec<(SmolStr, usize, Vec<f32>)>,
    /// The deep framebuffer's cache channels, `Prepared::cache.channels` floats per pixel (empty unless
    /// `Prepared::collect_cache`).
    pub cache: Vec<f32>,
    pub stats: FrameStats,
}

/// Where the time went (summed over threads).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct FrameStats {
    pub visibility: Duration,
    pub shading: Duration,
    pub wall: Duration,
    pub shaded_points: u64,
    pub batches: u64,
}

/// A runtime error with the pixel where it happened; `shader` says which compiled shader, for locating it.
#[derive(Debug, Clone)]
pub struct ShadeError {
    pub pixel: (u32, u32),
    pub error: interp::RuntimeError,
    pub shader: std::sync::Arc<crate::shaders::CompiledShader>,
}

/// Renders every pixel. `threads`: `None` uses rayon's default pool. `progress` is called after each tile with
/// (tiles done, tiles total) from the calling thread's perspective (the caller draws a bar).
pub fn render_frame(
    prepared: &Prepared,
    scene: &rib::Scene,
    threads: Option<usize>,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Framebuffer, ShadeError> {
    let start = Instant::now();
    let camera = prepared.trace.camera();
    let (width, height) = (camera.xres(), camera.yres());
    let tiles_x = width.div_ceil(TILE);
    let tiles_y = height.div_ceil(TILE);
    let total = (tiles_x * tiles_y) as usize;
    let done = std::sync::atomic::AtomicUsize::new(0);
    let run = |t: u32| {
        let r = render_tile(prepared, scene, t % tiles_x * TILE, t / tiles_x * TILE);
        let d = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
        progress(d, total);
        r
    };
    let results: Vec<Result<TileResult, ShadeError>> = match threads {
        Some(n) => {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(n.max(1)).build().expect("a thread pool");
            pool.install(|| (0..total as u32).into_par_iter().map(run).collect())
        }
        None => (0..total as u32).into_par_iter().map(run).collect(),
    };
    let n = (width * height) as usize;
    let mut fb = Framebuffer {
        width,
        height,
        ci: vec![[0.0; 3]; n],
        oi: vec![[0.0; 3]; n],
        z: vec![f32::INFINITY; n],
        material: vec![0; n],
        prim: vec![0; n],
        uv_jacobian: vec![[0.0; 4]; n],
        orientation: vec![1.0; n],
        aovs: prepared.aovs.iter().map(|(name, c)| (name.clone(), *c, vec![0.0; n * c])).collect(),
        cache: if prepared.collect_cache { vec![0.0; n * prepared.cache.channels] } else { Vec::new() },
        stats: FrameStats::default(),
    };
    for r in results {
        let tile = r?;
        fb.stats.visibility += tile.visibility;
        fb.stats.shading += tile.shading;
        fb.stats.shaded_points += tile.pixels.len() as u64;
        fb.stats.batches += tile.batches;
        for px in tile.pixels {
            let i = (px.y * width + px.x) as usize;
            fb.ci[i] = px.ci;
            fb.oi[i] = px.oi;
            fb.z[i] = px.z;
            fb.material[i] = px.material;
            fb.prim[i] = px.prim;
            fb.uv_jacobian[i] = px.uv_jacobian;
            fb.orientation[i] = px.orientation;
            for (k, (_, c, plane)) in fb.aovs.iter_mut().enumerate() {
                plane[i * *c..(i + 1) * *c].copy_from_slice(&px.aovs[k * 3..k * 3 + *c]);
            }
            if !px.cache.is_empty() {
                let c = prepared.cache.channels;
                fb.cache[i * c..(i + 1) * c].copy_from_slice(&px.cache);
            }
        }
    }
    fb.stats.wall = start.elapsed();
    Ok(fb)
}

struct PixelOut {
    x: u32,
    y: u32,
    ci: [f32; 3],
    oi: [f32; 3],
    z: f32,
    material: u32,
    prim: u32,
    uv_jacobian: [f32; 4],
    orientation: f32,
    /// Three floats per AOV (the first `components` used).
    aovs: Vec<f32>,
    /// The cache channels (empty unless collected).
    cache: Vec<f32>,
}

struct TileResult {
    pixels: Vec<PixelOut>,
    visibility: Duration,
    shading: Duration,
    batches: u64,
}

fn render_tile(prepared: &Prepared, scene: &rib::Scene, x0: u32, y0: u32) -> Result<TileResult, ShadeError> {
    let camera = prepared.trace.camera();
    let (x1, y1) = ((x0 + TILE).min(camera.xres()), (y0 + TILE).min(camera.yres()));
    let t0 = Instant::now();
    // Visibility: the nearest hit per pixel.
    let mut hits: Vec<(u32, u32, trace::SurfaceSample)> = Vec::new();
    for y in y0..y1 {
        for x in x0..x1 {
            let ray = camera.pixel_ray(x, y);
            if let Some(hit) = prepared.trace.intersect(&ray.ray) {
                hits.push((x, y, prepared.trace.sample(&hit, &ray)));
            }
        }
    }
    let visibility = t0.elapsed();
    let t1 = Instant::now();
    // One batch per primitive, in primitive order (deterministic).
    let mut order: Vec<usize> = (0..hits.len()).collect();
    order.sort_by_key(|&i| (hits[i].2.prim, i));
    let mut pixels = Vec::with_capacity(hits.len());
    let mut batches = 0;
    let mut start = 0;
    while start < order.len() {
        let prim = hits[order[start]].2.prim;
        let end = start + order[start..].iter().take_while(|&&i| hits[i].2.prim == prim).count();
        let members: Vec<&(u32, u32, trace::SurfaceSample)> = order[start..end].iter().map(|&i| &hits[i]).collect();
        shade_batch(prepared, scene, prim as usize, &members, &mut pixels)?;
        batches += 1;
        start = end;
    }
    Ok(TileResult { pixels, visibility, shading: t1.elapsed(), batches })
}

/// The grid of a batch: for each member, the members at the neighbouring pixels.
fn batch_grid(members: &[&(u32, u32, trace::SurfaceSample)]) -> Grid {
    let index: rustc_hash::FxHashMap<(u32, u32), u32> =
        members.iter().enumerate().map(|(i, m)| ((m.0, m.1), i as u32)).collect();
    let find = |x: Option<u32>, y: Option<u32>| match (x, y) {
        (Some(x), Some(y)) => index.get(&(x, y)).copied().unwrap_or(interp::grid::NONE),
        _ => interp::grid::NONE,
    };
    let neighbours = members
        .iter()
        .map(|m| Neighbours {
            left: find(m.0.checked_sub(1), Some(m.1)),
            right: find(m.0.checked_add(1), Some(m.1)),
            up: find(Some(m.0), m.1.checked_sub(1)),
            down: find(Some(m.0), m.1.checked_add(1)),
        })
        .collect();
    let uv_jacobian = members
        .iter()
        .map(|m| {
            let s = &m.2;
            [s.dudx as f32, s.dudy as f32, s.dvdx as f32, s.dvdy as f32]
        })
        .collect();
    // calculatenormal(P) must agree with Ng on an undisplaced surface: the sign of (dPdu × dPdv)·Ng per point.
    let orientation =
        members.iter().map(|m| if m.2.dpdu.cross(m.2.dpdv).dot(m.2.ng) < 0.0 { -1.0 } else { 1.0 }).collect();
    Grid { neighbours, uv_jacobian, orientation }
}

fn triples(members: &[&(u32, u32, trace::SurfaceSample)], f: impl Fn(&trace::SurfaceSample) -> trace::Vec3) -> Value {
    Value::Triple(Lanes::Varying(members.iter().map(|m| f(&m.2).to_array().map(|x| x as f32)).collect()))
}

fn floats(members: &[&(u32, u32, trace::SurfaceSample)], f: impl Fn(&trace::SurfaceSample) -> f64) -> Value {
    Value::Float(Lanes::Varying(members.iter().map(|m| f(&m.2) as f32).collect()))
}

fn shade_batch(
    prepared: &Prepared,
    scene: &rib::Scene,
    prim: usize,
    members: &[&(u32, u32, trace::SurfaceSample)],
    out: &mut Vec<PixelOut>,
) -> Result<(), ShadeError> {
    let n = members.len();
    let primitive = &scene.primitives[prim];
    let material_index = primitive.attributes.0 as usize;
    let material = &prepared.materials[material_index];
    let attributes = scene.attributes_of(primitive);
    let grid = batch_grid(members);
    let seeds: Vec<u32> = members.iter().map(|m| m.1 * prepared.trace.camera().xres() + m.0).collect();
    let env = RenderEnv {
        spaces: &prepared.spaces,
        attributes,
        options: &scene.options,
        maps: &prepared.maps,
        resolution: [prepared.trace.camera().xres(), prepared.trace.camera().yres()],
        clipping: prepared.trace.camera().clipping().map(|c| c as f32),
    };
    let object_to_current = to_m44(&(primitive.to_world * prepared.trace.camera().world_to_camera()));
    let mut g = Globals::new(n);
    g.set("P", triples(members, |s| s.p));
    g.set("N", triples(members, |s| s.n));
    g.set("Ng", triples(members, |s| s.ng));
    g.set("I", triples(members, |s| s.i));
    g.set("E", Value::triple(members[0].2.e.to_array().map(|x| x as f32)));
    g.set("dPdu", triples(members, |s| s.dpdu));
    g.set("dPdv", triples(members, |s| s.dpdv));
    g.set("Cs", triples(members, |s| trace::Vec3::from_array(s.cs)));
    g.set("Os", triples(members, |s| trace::Vec3::from_array(s.os)));
    g.set("s", floats(members, |s| s.s));
    g.set("t", floats(members, |s| s.t));
    g.set("u", floats(members, |s| s.u));
    g.set("v", floats(members, |s| s.v));
    g.set("du", Value::Float(Lanes::Varying((0..n).map(|i| grid.du(i)).collect())));
    g.set("dv", Value::Float(Lanes::Varying((0..n).map(|i| grid.dv(i)).collect())));
    g.set("Ci", Value::triple([0.0; 3]));
    g.set("Oi", Value::triple([1.0; 3]));
    let fail = |shader: &std::sync::Arc<crate::shaders::CompiledShader>, error: interp::RuntimeError| {
        let i = error.point.unwrap_or(0).min(n - 1);
        ShadeError { pixel: (members[i].0, members[i].1), error, shader: shader.clone() }
    };
    let mut displacement_params = None;
    if let Some((shader, inst)) = &material.displacement {
        let inst = with_primvars(inst, members);
        let call = ShadeCall { object_to_current, ..ShadeCall::new(&env, &grid, &seeds) };
        let run = interp::run(&inst, &mut g, &call).map_err(|e| fail(shader, e))?;
        displacement_params = Some(run.params);
    }
    let mut params = Vec::new();
    if let Some((shader, inst)) = &material.surface {
        let inst = with_primvars(inst, members);
        let call = ShadeCall {
            object_to_current,
            lights: &material.lights,
            displacement_params: displacement_params.as_deref(),
            ..ShadeCall::new(&env, &grid, &seeds)
        };
        params = interp::run(&inst, &mut g, &call).map_err(|e| fail(shader, e))?.params;
    } else {
        // No surface shader: Ci = Cs, Oi = Os (a constant surface), documented in runtime/render/README.md.
        let cs = g.get("Cs").cloned().unwrap_or(Value::triple([1.0; 3]));
        let os = g.get("Os").cloned().unwrap_or(Value::triple([1.0; 3]));
        g.set("Ci", cs);
        g.set("Oi", os);
    }
    let ci = lanes3(g.get("Ci"), n);
    let oi = lanes3(g.get("Oi"), n);
    let aov_values: Vec<Vec<[f32; 3]>> = prepared
        .aovs
        .iter()
        .map(|(name, _)| {
            let v = params.iter().find(|(p, _)| p == name).map(|(_, v)| v).or_else(|| g.get(name));
            lanes_any(v, n)
        })
        .collect();
    let slots = &prepared.cache.materials[material_index];
    let cache_values: Vec<(usize, usize, Vec<f32>)> = if prepared.collect_cache {
        slots
            .iter()
            .map(|s| {
                let v = params.iter().find(|(p, _)| *p == s.param).map(|(_, v)| v);
                (s.channel, s.components, lanes_flat(v, n, s.components))
            })
            .collect()
    } else {
        Vec::new()
    };
    for (i, m) in members.iter().enumerate() {
        let mut cache = if prepared.collect_cache { vec![0.0; prepared.cache.channels] } else { Vec::new() };
        for (channel, components, values) in &cache_values {
            cache[*channel..channel + components].copy_from_slice(&values[i * components..(i + 1) * components]);
        }
        out.push(PixelOut {
            x: m.0,
            y: m.1,
            ci: ci[i],
            oi: oi[i],
            z: m.2.p.z as f32,
            material: material_index as u32 + 1,
            prim: prim as u32 + 1,
            uv_jacobian: grid.uv_jacobian[i],
            orientation: grid.orientation[i],
            aovs: aov_values.iter().flat_map(|a| a[i]).collect(),
            cache,
        });
    }
    Ok(())
}

/// The instance with the primitive's user variables bound to parameters of the same name (per point).
fn with_primvars(inst: &interp::Instance, members: &[&(u32, u32, trace::SurfaceSample)]) -> interp::Instance {
    let names: Vec<String> = members[0].2.primvars().map(|v| v.name.to_owned()).collect();
    if names.is_empty() {
        return inst.clone();
    }
    let mut inst = inst.clone();
    for name in names {
        let Some(param) = inst.program.param(&name) else { continue };
        let floats = |m: &trace::SurfaceSample, c: usize| -> f32 {
            match m.primvar(&name).map(|v| v.data) {
                Some(trace::PrimvarData::Floats(f)) => f.get(c).copied().unwrap_or(0.0) as f32,
                _ => 0.0,
            }
        };
        let value = match param.ty.base {
            hir::BaseType::Float if !param.ty.is_array() => {
                Value::Float(Lanes::Varying(members.iter().map(|m| floats(&m.2, 0)).collect()))
            }
            b if (b.is_triple() || b == hir::BaseType::Color) && !param.ty.is_array() => {
                Value::Triple(Lanes::Varying(members.iter().map(|m| [0, 1, 2].map(|c| floats(&m.2, c))).collect()))
            }
            // Strings and arrays stay as the shader instance binds them.
            _ => continue,
        };
        inst.set_param(&name, value);
    }
    inst
}

fn lanes3(v: Option<&Value>, n: usize) -> Vec<[f32; 3]> {
    match v {
        Some(Value::Triple(l)) => l.to_varying(n),
        Some(Value::Float(l)) => l.to_varying(n).into_iter().map(|x| [x, x, x]).collect(),
        _ => vec![[0.0; 3]; n],
    }
}

/// `components` floats per lane (1 float, 3 triple, 16 matrix), lane after lane; zeros for a missing value.
fn lanes_flat(v: Option<&Value>, n: usize, components: usize) -> Vec<f32> {
    match v {
        Some(Value::Matrix(l)) if components == 16 => l.to_varying(n).into_iter().flatten().collect(),
        Some(Value::Float(l)) if components == 1 => l.to_varying(n),
        _ if components == 1 || components == 3 => {
            lanes_any(v, n).into_iter().flat_map(|t| t[..components].to_vec()).collect()
        }
        _ => vec![0.0; n * components],
    }
}

fn lanes_any(v: Option<&Value>, n: usize) -> Vec<[f32; 3]> {
    match v {
        Some(Value::Float(l)) => l.to_varying(n).into_iter().map(|x| [x, 0.0, 0.0]).collect(),
        other => lanes3(other, n),
    }
}
