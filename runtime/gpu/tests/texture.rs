//! The WGSL prelude's `rsl_texture` (the box filter over summed-area tables, `gpu::pack_maps`) against the CPU's
//! `TextureMap::texture`, lookup by lookup and bit for bit, in the four wrap modes: footprints from a point to
//! most of the map, inside, straddling the edges and far outside, blur and width, fill for channels the map
//! lacks, NaN for a NaN coordinate. Without an adapter the test prints why and passes.

mod common;

use common::context;
use gpu::GpuContext;
use texture::{AttrValue, Footprint, Image, TextureMap, TextureOptions};

/// A 40 × 24 two-channel map with hard edges and a gradient, wrapped as `wrap` says.
fn map(wrap: &str) -> TextureMap {
    let (w, h) = (40, 24);
    let mut a = Vec::with_capacity(w * h);
    let mut b = Vec::with_capacity(w * h);
    for y in 0..h {
        for x in 0..w {
            a.push(if (x / 5 + y / 3) % 2 == 0 { 1.0 } else { 0.05 });
            b.push(3.0 * x as f32 / w as f32 - y as f32 / h as f32);
        }
    }
    let image = Image::new(w, h, vec![("a".into(), a), ("b".into(), b)])
        .expect("an image")
        .with_attribute("wrapmodes", AttrValue::String(wrap.into()));
    TextureMap::new(format!("{wrap}.exr"), image).expect("a map")
}

/// Footprints (s, t, ds, dt).
fn footprints(seed: u64, n: usize) -> Vec<Footprint> {
    let mut rng = fastrand::Rng::with_seed(seed);
    let mut out: Vec<Footprint> = (0..n)
        .map(|i| {
            let (s, t) = match i % 4 {
                0 => (rng.f32(), rng.f32()),
                1 => (0.02 * (2.0 * rng.f32() - 1.0), rng.f32()),
                2 => (rng.f32(), 1.0 + 0.03 * (2.0 * rng.f32() - 1.0)),
                _ => (6.0 * rng.f32() - 3.0, 6.0 * rng.f32() - 3.0),
            };
            let size = [0.0, 0.004, 0.05, 0.3, 0.7][i % 5];
            Footprint { s, t, ds: size * rng.f32(), dt: size * rng.f32() }
        })
        .collect();
    out.push(Footprint { s: f32::NAN, t: 0.5, ds: 0.0, dt: 0.0 });
    out
}

/// `rsl_texture` over `fps` on the GPU: three channels (the third missing: fill) per lookup.
fn texture_on_gpu(ctx: &GpuContext, map: &TextureMap, fps: &[Footprint], o: &TextureOptions) -> Vec<f32> {
    let src = common::kernel_source(&format!(
        "    let j = i / 3u;\n    let fp = vec4f(rsl_in[4u * j], rsl_in[4u * j + 1u], rsl_in[4u * j + 2u], rsl_in[4u * j + 3u]);\n    \
         let bw = vec4f({:?}f, {:?}f, {:?}f, {:?}f);\n    \
         rsl_out[i] = rsl_texture(0u, 0u, 3u, fp, bw, {:?}f)[i % 3u];\n",
        o.sblur, o.tblur, o.swidth, o.twidth, o.fill
    ));
    let flat: Vec<f32> = fps.iter().flat_map(|f| [f.s, f.t, f.ds, f.dt]).collect();
    common::run(ctx, &src, &flat, Some(&gpu::pack_maps(&[map])), 3 * fps.len())
}

#[test]
fn texture_lookups_match_the_cpu_in_every_wrap_mode() {
    let Some(ctx) = context() else { return };
    let fps = footprints(9, 3000);
    let option_sets = [
        TextureOptions { fill: 0.25, ..TextureOptions::default() },
        TextureOptions { sblur: 0.03, tblur: 0.01, swidth: 2.0, twidth: 0.5, ..TextureOptions::default() },
    ];
    for wrap in ["black", "clamp", "periodic", "mirror"] {
        let map = map(wrap);
        for options in &option_sets {
            let gpu = texture_on_gpu(ctx, &map, &fps, options);
            for (k, fp) in fps.iter().enumerate() {
                let mut cpu = [0.0f32; 3];
                map.texture(0, fp, options, &mut cpu).expect("a lookup");
                for c in 0..3 {
                    let g = gpu[3 * k + c];
                    assert!(
                        common::same_bits(g, cpu[c]),
                        "{wrap}, footprint {fp:?}, {options:?}, channel {c}: GPU {g}, CPU {}",
                        cpu[c]
                    );
                }
            }
            println!("{wrap}: {} lookups, GPU = CPU", fps.len());
        }
    }
}
