//! The WGSL prelude's `rsl_shadow` (percentage-closer filtering over a depth map packed by `gpu::pack_maps`)
//! against the CPU's `TextureMap::shadow`, lookup by lookup: points in front of, behind and beside the light
//! camera, footprints from a point to a tenth of the map, several sample counts, blur and bias. The answers are
//! fractions of samples, so they must be equal (a sample's texel decided differently would show as 1/n).
//! Without an adapter the test prints why and passes.

mod common;

use common::context;
use gpu::GpuContext;
use texture::{TextureMap, TextureOptions};

/// A 64 × 48 depth map seen by a camera at the origin looking down +z (90° field of view): a wavy wall around
/// depth 3, a nearer box, and a hole where nothing was hit (+inf).
fn depth_map() -> TextureMap {
    let (w, h) = (64, 48);
    let mut depth = Vec::with_capacity(w * h);
    for y in 0..h {
        for x in 0..w {
            let (fx, fy) = (x as f32 / w as f32, y as f32 / h as f32);
            let d = if (0.6..0.8).contains(&fx) && (0.1..0.3).contains(&fy) {
                f32::INFINITY
            } else if (0.2..0.45).contains(&fx) && (0.4..0.7).contains(&fy) {
                1.5
            } else {
                3.0 + 0.4 * (9.0 * fx).sin() * (7.0 * fy).cos()
            };
            depth.push(d);
        }
    }
    let world_to_camera: texture::M44 =
        [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0];
    // [x y z 1] · M = (0.5 x + 0.5 z, -0.5 y + 0.5 z, z, z): NDC (0.5 + 0.5 x/z, 0.5 - 0.5 y/z).
    let world_to_ndc: texture::M44 = [0.5, 0.0, 0.0, 0.0, 0.0, -0.5, 0.0, 0.0, 0.5, 0.5, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0];
    let image = texture::shadow_map_image(w, h, depth, world_to_camera, world_to_ndc).expect("depth map");
    TextureMap::new("synthetic_shadow.exr", image).expect("a shadow map")
}

/// Four corners per lookup: a point and a square footprint of half-size `r` around it.
fn lookups(seed: u64, n: usize) -> Vec<[[f32; 3]; 4]> {
    let mut rng = fastrand::Rng::with_seed(seed);
    (0..n)
        .map(|i| {
            let z = if i % 17 == 0 { -1.0 - rng.f32() } else { 0.5 + 5.5 * rng.f32() };
            let spread = if i % 11 == 0 { 1.6 } else { 1.0 };
            let x = (2.0 * rng.f32() - 1.0) * z.abs() * spread;
            let y = (2.0 * rng.f32() - 1.0) * z.abs() * spread;
            let r = [0.0, 0.001, 0.02, 0.3][i % 4] * z.abs();
            [[x - r, y - r, z], [x + r, y - r, z], [x + r, y + r, z], [x - r, y + r, z]]
        })
        .collect()
}

/// Runs `rsl_shadow` over `points` on the GPU with the options as WGSL constants.
fn shadow_on_gpu(ctx: &GpuContext, map: &TextureMap, points: &[[[f32; 3]; 4]], o: &TextureOptions) -> Vec<f32> {
    let src = common::kernel_source(&format!(
        "    var p: array<vec3f, 4>;\n    for (var k = 0u; k < 4u; k++) {{\n        \
         p[k] = vec3f(rsl_in[12u * i + 3u * k], rsl_in[12u * i + 3u * k + 1u], rsl_in[12u * i + 3u * k + 2u]);\n    }}\n    \
         let bw = vec4f({:?}f, {:?}f, {:?}f, {:?}f);\n    let fsb = vec3f(0.0f, {:?}f, {:?}f);\n    \
         rsl_out[i] = rsl_shadow(0u, p[0], p[1], p[2], p[3], bw, fsb);\n",
        o.sblur, o.tblur, o.swidth, o.twidth, o.samples, o.bias
    ));
    let flat: Vec<f32> = points.iter().flatten().flatten().copied().collect();
    common::run(ctx, &src, &flat, Some(&gpu::pack_maps(&[map])), points.len())
}

#[test]
fn shadow_lookups_match_the_cpu() {
    let Some(ctx) = context() else { return };
    let map = depth_map();
    let points = lookups(5, 3000);
    let option_sets = [
        TextureOptions { samples: 1.0, ..TextureOptions::default() },
        TextureOptions { samples: 16.0, bias: 0.01, ..TextureOptions::default() },
        TextureOptions { samples: 33.0, bias: 0.05, sblur: 0.02, tblur: 0.01, ..TextureOptions::default() },
        TextureOptions { samples: 4.0, swidth: 3.0, twidth: 0.5, ..TextureOptions::default() },
    ];
    for options in &option_sets {
        let gpu = shadow_on_gpu(ctx, &map, &points, options);
        let (mut partial, mut lit, mut dark) = (0, 0, 0);
        for (p, g) in points.iter().zip(&gpu) {
            let cpu = map.shadow(0, p, options).expect("a shadow lookup");
            assert!(cpu == *g || (cpu.is_nan() && g.is_nan()), "points {p:?}, options {options:?}: GPU {g}, CPU {cpu}");
            match cpu {
                0.0 => lit += 1,
                1.0 => dark += 1,
                _ => partial += 1,
            }
        }
        // The cases must be there: lit, shadowed and partly shadowed lookups.
        assert!(lit > 100 && dark > 100, "lit {lit}, shadowed {dark}");
        if options.samples > 1.0 {
            assert!(partial > 20, "only {partial} partly shadowed lookups with {options:?}");
        }
        println!("samples {}: {lit} lit, {dark} shadowed, {partial} partly: GPU = CPU", options.samples);
    }
}
