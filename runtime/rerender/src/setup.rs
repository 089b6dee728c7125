//! Setting the engine up from a deep framebuffer: binding recorded shader instances to compiled programs as the
//! host renderer binds them, checking each re-render program against the cache layout it will read, and building
//! the batches (their grids, seeds, bound cache slots and globals) the engine shades.

use std::sync::Arc;

use hir::{BaseType, VarKind};
use interp::{Globals, Grid, Instance, Lanes, Neighbours, Program, Value};
use render::env::to_m44;
use rustc_hash::FxHashMap;
use smol_str::SmolStr;

use crate::Error;
use crate::engine::Batch;
use crate::scene::SceneDesc;

/// A channel of the deep framebuffer by name.
pub(crate) fn channel<'a>(image: &'a texture::Image, name: &str) -> Option<&'a [f32]> {
    image.channel(name).map(|c| c.data.as_slice())
}

/// Binds a RIB shader instance to a program as the host renderer does (points in shader space to camera space);
/// a parameter the program does not have is an error.
pub(crate) fn bind(program: &Arc<Program>, s: &rib::ShaderInstance, w2c: &rib::Mat4) -> Result<Instance, Error> {
    let to_current = to_m44(&(s.to_world * *w2c));
    let mut inst = Instance::new(program.clone(), to_current);
    for p in &s.params {
        let Some(info) = program.param(&p.name) else {
            return Err(Error::new(
                "unknown-shader-parameter",
                format!("shader `{}` has no parameter \"{}\" (the deep framebuffer records it)", s.name, p.name),
            ));
        };
        let value = render::bind::rib_to_value(p, info.ty, &to_current)
            .map_err(|m| Error::new("bad-shader-parameter", format!("shader `{}`: {m}", s.name)))?;
        inst.set_param(&p.name, value);
    }
    Ok(inst)
}

/// The material's surface parameters bound to its re-render program, which has the original's parameters; the
/// recorded surface may be the precompute shader, whose extra `output` cache parameters are skipped.
pub(crate) fn bind_known(program: &Arc<Program>, s: &rib::ShaderInstance, w2c: &rib::Mat4) -> Result<Instance, Error> {
    let mut s = s.clone();
    s.params.retain(|p| !p.name.starts_with("__cache_"));
    bind(program, &s, w2c).map_err(|e| {
        Error::new(e.code, format!("{} — the re-render program must have the surface's parameters", e.message))
    })
}

/// The program reads nothing the engine cannot give: every `__cache_N` parameter has channels, of its type; every
/// global it names is a light-loop global, `Ci`/`Oi`, `E`, a constant, or mapped to a cache slot.
pub(crate) fn check_program(
    program: &Program,
    m: &crate::scene::MaterialDesc,
    globals: &[(SmolStr, SmolStr)],
) -> Result<(), Error> {
    let err = |message: String| Error::new("rerender-program", message);
    let name = program.name();
    for p in &program.params {
        if !p.name.starts_with("__cache_") {
            continue;
        }
        let Some(slot) = m.cache.iter().find(|s| s.param == p.name) else {
            return Err(err(format!(
                "the re-render program `{name}` reads `{}`, which the deep framebuffer does not cache",
                p.name
            )));
        };
        let want = match p.ty.base {
            BaseType::Float => 1,
            BaseType::Matrix => 16,
            b if b.is_triple() || b == BaseType::Color => 3,
            _ => 0,
        };
        if p.ty.is_array() || want != slot.components {
            return Err(err(format!(
                "`{}` of the re-render program `{name}` is a {}, but the deep framebuffer caches {} channel(s) for it",
                p.name, p.ty, slot.components
            )));
        }
    }
    for (global, param) in globals {
        if !m.cache.iter().any(|s| &s.param == param) {
            return Err(err(format!(
                "the global `{global}` of `{name}` maps to `{param}`, which the deep framebuffer does not cache"
            )));
        }
    }
    for (g, &var) in &program.globals {
        let v = &program.body().vars[var];
        let allowed = matches!(v.kind, VarKind::Constant)
            || matches!(g.as_str(), "L" | "Cl" | "Ol" | "Ci" | "Oi" | "E")
            || globals.iter().any(|(k, _)| k == g);
        if !allowed {
            return Err(err(format!(
                "the re-render program `{name}` reads the global `{g}`, which the deep framebuffer does not give it \
                 (a re-render program reads static values from `__cache_N` slots; map the global in \
                 `rerender.globals`)"
            )));
        }
    }
    Ok(())
}

/// A built-in that differentiates with respect to u and v (through the grid's Jacobian), if the program calls one.
pub(crate) fn uv_derivative_call(program: &Program) -> Option<&'static str> {
    program.body().exprs.iter().find_map(|(_, e)| match e {
        hir::Expr::Call { callee: hir::Callee::Builtin { name, .. }, .. }
            if matches!(*name, "Du" | "Dv" | "Deriv" | "area" | "calculatenormal" | "filterstep") =>
        {
            Some(*name)
        }
        _ => None,
    })
}

pub(crate) fn slot_value(
    image: &texture::Image,
    slot: &render::dfb::CacheSlot,
    pixels: &[u32],
) -> Result<Value, Error> {
    let chan = |c: usize| {
        let name = format!("cache.{:03}", slot.channel + c);
        channel(image, &name).ok_or_else(|| {
            Error::new("bad-dfb", format!("the deep framebuffer has no `{name}` channel (slot `{}`)", slot.param))
        })
    };
    Ok(if slot.components == 1 {
        let c = chan(0)?;
        Value::Float(Lanes::Varying(pixels.iter().map(|&p| c[p as usize]).collect()))
    } else if slot.components == 16 {
        let c: Vec<&[f32]> = (0..16).map(chan).collect::<Result<_, _>>()?;
        Value::Matrix(Lanes::Varying(pixels.iter().map(|&p| std::array::from_fn(|k| c[k][p as usize])).collect()))
    } else {
        let (a, b, c) = (chan(0)?, chan(1)?, chan(2)?);
        Value::Triple(Lanes::Varying(pixels.iter().map(|&p| [a[p as usize], b[p as usize], c[p as usize]]).collect()))
    })
}

#[allow(clippy::too_many_arguments)]
pub(crate) fn make_batch(
    image: &texture::Image,
    scene: &SceneDesc,
    material: usize,
    base: &Instance,
    pixels: Vec<u32>,
    width: u32,
    jacobian: &[Option<&[f32]>; 4],
    orientation: Option<&[f32]>,
) -> Result<Batch, Error> {
    let m = &scene.materials[material];
    let n = pixels.len();
    let mut instance = base.clone();
    let mut values: FxHashMap<SmolStr, Value> = FxHashMap::default();
    for slot in &m.cache {
        if instance.program.param(&slot.param).is_some()
            || m.rerender.as_ref().is_some_and(|r| r.globals.iter().any(|(_, p)| p == &slot.param))
        {
            values.insert(slot.param.clone(), slot_value(image, slot, &pixels)?);
        }
    }
    for slot in &m.cache {
        if instance.program.param(&slot.param).is_some() {
            instance.set_param(&slot.param, values[&slot.param].clone());
        }
    }
    let mut globals = Globals::new(n);
    globals.set("E", Value::triple([0.0; 3]));
    globals.set("Ci", Value::triple([0.0; 3]));
    globals.set("Oi", Value::triple([1.0; 3]));
    for (g, param) in m.rerender.iter().flat_map(|r| r.globals.iter()) {
        globals.set(g, values[param].clone());
    }
    // The grid: pixel neighbours inside the batch, ∂(u,v)/∂(x,y) and orientation where recorded.
    let index: FxHashMap<u32, u32> = pixels.iter().enumerate().map(|(i, &p)| (p, i as u32)).collect();
    let find = |x: i64, y: i64| -> u32 {
        if x < 0 || y < 0 || x >= width as i64 {
            return interp::grid::NONE;
        }
        index.get(&((y as u32) * width + x as u32)).copied().unwrap_or(interp::grid::NONE)
    };
    let neighbours = pixels
        .iter()
        .map(|&p| {
            let (x, y) = ((p % width) as i64, (p / width) as i64);
            Neighbours { left: find(x - 1, y), right: find(x + 1, y), up: find(x, y - 1), down: find(x, y + 1) }
        })
        .collect();
    let uv_jacobian = pixels.iter().map(|&p| jacobian.map(|c| c.map_or(0.0, |c| c[p as usize]))).collect();
    let orientation = pixels.iter().map(|&p| orientation.map_or(1.0, |o| o[p as usize])).collect();
    let seeds = pixels.clone();
    Ok(Batch { material, pixels, grid: Grid { neighbours, uv_jacobian, orientation }, seeds, instance, globals })
}

pub(crate) fn lanes3(v: Option<&Value>, n: usize) -> Vec<[f32; 3]> {
    match v {
        Some(Value::Triple(l)) => l.to_varying(n),
        Some(Value::Float(l)) => l.to_varying(n).into_iter().map(|x| [x, x, x]).collect(),
        _ => vec![[0.0; 3]; n],
    }
}
