//! The WGSL prelude's `rsl_environment` against the CPU's `TextureMap::environment`, lookup by lookup: random
//! directions with footprints from a point to a large patch, footprints straddling the seam (s = 0 / 1) and
//! around the poles, the zero direction (NaN), blur: the same bits (the lat-long conversion uses one atan2 and
//! acos on both sides, `runtime/texture/src/arc.rs`; the filter keeps the driver from simplifying the footprint's
//! extent). Also the run-time checks of what
//! only a map knows: a `shadow()` of a plain map (error bit 32), an `environment()` of a cube-face map (bit 64),
//! a lookup whose name chosen at run time is no map (bit 128). Without an adapter the tests print why and pass.

mod common;

use common::context;
use gpu::GpuContext;
use texture::{AttrValue, Image, TextureMap, TextureOptions};

/// A 64 × 32 lat-long map: hard-edged tiles in R (the worst case for round-off), a smooth gradient in G, a
/// bright band in B.
fn env_map() -> TextureMap {
    let (w, h) = (64, 32);
    let mut channels: Vec<(String, Vec<f32>)> = ["R", "G", "B"].iter().map(|c| (c.to_string(), Vec::new())).collect();
    for y in 0..h {
        for x in 0..w {
            channels[0].1.push(if (x / 8 + y / 4) % 2 == 0 { 1.0 } else { 0.1 });
            channels[1].1.push(x as f32 / w as f32 + 0.5 * y as f32 / h as f32);
            channels[2].1.push(if (12..16).contains(&y) { 6.0 } else { 0.2 });
        }
    }
    TextureMap::new("env.exr", Image::new(w, h, channels).expect("an image")).expect("a map")
}

fn normalize(v: [f32; 3]) -> [f32; 3] {
    let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    v.map(|x| x / l)
}

/// Four directions per lookup: a direction and a patch of size `r` around it.
fn lookups(seed: u64, n: usize) -> Vec<[[f32; 3]; 4]> {
    let mut rng = fastrand::Rng::with_seed(seed);
    let mut out: Vec<[[f32; 3]; 4]> = (0..n)
        .map(|i| {
            let d = match i % 5 {
                // Straddling the seam: +x with a small ±y.
                0 => [1.0, 0.02 * (2.0 * rng.f32() - 1.0), 2.0 * rng.f32() - 1.0],
                // Near a pole.
                1 => [
                    0.05 * (2.0 * rng.f32() - 1.0),
                    0.05 * (2.0 * rng.f32() - 1.0),
                    if i % 2 == 0 { 1.0 } else { -1.0 },
                ],
                _ => [2.0 * rng.f32() - 1.0, 2.0 * rng.f32() - 1.0, 2.0 * rng.f32() - 1.0],
            };
            let d = normalize(d);
            let r = [0.0, 0.001, 0.03, 0.4][i % 4];
            let (a, b) = ([r, 0.0, 0.0], [0.0, r, r * 0.5]);
            let add = |p: [f32; 3], q: [f32; 3]| [p[0] + q[0], p[1] + q[1], p[2] + q[2]];
            [d, add(d, a), add(add(d, a), b), add(d, b)]
        })
        .collect();
    out.push([[0.0; 3]; 4]);
    out.push([[0.0, 0.0, 2.0]; 4]);
    out
}

/// Runs `rsl_environment` over `dirs` on the GPU: three outputs per lookup.
fn environment_on_gpu(ctx: &GpuContext, map: &TextureMap, dirs: &[[[f32; 3]; 4]], o: &TextureOptions) -> Vec<f32> {
    let src = common::kernel_source(&format!(
        "    let j = i / 3u;\n    var d: array<vec3f, 4>;\n    for (var k = 0u; k < 4u; k++) {{\n        \
         d[k] = vec3f(rsl_in[12u * j + 3u * k], rsl_in[12u * j + 3u * k + 1u], rsl_in[12u * j + 3u * k + 2u]);\n    }}\n    \
         let bw = vec4f({:?}f, {:?}f, {:?}f, {:?}f);\n    \
         rsl_out[i] = rsl_environment(0u, 0u, 3u, d[0], d[1], d[2], d[3], bw, 0.0f)[i % 3u];\n",
        o.sblur, o.tblur, o.swidth, o.twidth
    ));
    let flat: Vec<f32> = dirs.iter().flatten().flatten().copied().collect();
    common::run(ctx, &src, &flat, Some(&gpu::pack_maps(&[map])), 3 * dirs.len())
}

#[test]
fn environment_lookups_match_the_cpu() {
    let Some(ctx) = context() else { return };
    let map = env_map();
    let dirs = lookups(7, 4000);
    let option_sets = [
        TextureOptions::default(),
        TextureOptions { sblur: 0.02, tblur: 0.05, ..TextureOptions::default() },
        TextureOptions { swidth: 4.0, twidth: 0.5, ..TextureOptions::default() },
    ];
    for options in &option_sets {
        let gpu = environment_on_gpu(ctx, &map, &dirs, options);
        for (k, d) in dirs.iter().enumerate() {
            let mut cpu = [0.0f32; 3];
            map.environment(0, d, options, &mut cpu).expect("a lookup");
            for c in 0..3 {
                let g = gpu[3 * k + c];
                assert!(
                    common::same_bits(g, cpu[c]),
                    "directions {d:?}, options {options:?}, channel {c}: GPU {g}, CPU {}",
                    cpu[c]
                );
            }
        }
        println!("{options:?}: {} lookups, GPU = CPU", dirs.len());
    }
}

/// One lookup on the GPU with the error word as its output.
fn error_bits(ctx: &GpuContext, call: &str, maps: &[&TextureMap]) -> u32 {
    let src = common::kernel_source(&format!(
        "    let p = vec3f(0.1f, 0.2f, 1.0f + rsl_in[0]);\n    let bw = vec4f(0.0f, 0.0f, 1.0f, 1.0f);\n    \
         let fsb = vec3f(0.0f, 4.0f, 0.0f);\n    rsl_err = 0u;\n    let v = {call};\n    \
         rsl_out[i] = f32(rsl_err) + 0.0f * v;\n"
    ));
    common::run(ctx, &src, &[0.0], Some(&gpu::pack_maps(maps)), 1)[0] as u32
}

#[test]
fn what_only_the_map_knows_is_checked_at_run_time() {
    let Some(ctx) = context() else { return };
    let plain = env_map();
    let cube =
        TextureMap::new("cube.exr", plain.image().clone().with_attribute("envmap", AttrValue::String("cube".into())))
            .expect("a cube-face map");
    let shadow = "rsl_shadow(0u, p, p, p, p, bw, fsb)";
    let environment = "rsl_environment(0u, 0u, 3u, p, p, p, p, bw, 0.0f).x";
    assert_eq!(error_bits(ctx, shadow, &[&plain]), 32, "a shadow lookup of a plain map");
    assert_eq!(error_bits(ctx, environment, &[&cube]), 64, "an environment lookup of a cube-face map");
    assert_eq!(error_bits(ctx, environment, &[&plain]), 0, "a lat-long map is fine");
    let no_map = "rsl_shadow(RSL_NO_MAP, p, p, p, p, bw, fsb)";
    assert_eq!(error_bits(ctx, no_map, &[&plain]), 128, "a name chosen at run time that is no map");
}

/// The lat-long coordinates of directions are the same bits on the GPU (`rsl_latlong`) and the CPU
/// (`texture::latlong_coordinates`): one algorithm for atan2 and acos on both sides.
#[test]
fn lat_long_coordinates_are_the_same_bits() {
    let Some(ctx) = context() else { return };
    // Unit and non-unit directions (the corners of `lookups`' patches).
    let dirs: Vec<[f32; 3]> = lookups(11, 5_000).into_iter().flatten().collect();
    let src = common::kernel_source(
        "    let j = i / 2u;\n    let d = vec3f(rsl_in[3u * j], rsl_in[3u * j + 1u], rsl_in[3u * j + 2u]);\n    \
         rsl_out[i] = rsl_latlong(d)[i % 2u];\n",
    );
    let flat: Vec<f32> = dirs.iter().flatten().copied().collect();
    let gpu = common::run(ctx, &src, &flat, None, 2 * dirs.len());
    let mut differ = Vec::new();
    for (k, d) in dirs.iter().enumerate() {
        let cpu = texture::latlong_coordinates(*d);
        for c in 0..2 {
            if !common::same_bits(gpu[2 * k + c], cpu[c]) {
                differ.push((*d, c, cpu[c], gpu[2 * k + c]));
            }
        }
    }
    assert!(
        differ.is_empty(),
        "{} of {} differ, e.g. {:?}",
        differ.len(),
        2 * dirs.len(),
        &differ[..differ.len().min(5)]
    );
}
