//! The texture buffer of a module (`wgsl::Module::textures`, `@binding(3)`) and the pixel-grid neighbour inputs
//! its one-point lookups in lights read (`wgsl::NEIGHBOUR_INPUTS`).

use texture::{TextureMap, Wrap};

/// The words of the texture buffer for `maps` (in the module's `textures` order): per map 8 header words
/// (u32 bits: texel offset, summed-area offset, width, height, channels, wrap s, wrap t, shadow block offset,
/// or 0, or `u32::MAX` for a cube-face environment map), then per map its texels channel by channel and per
/// channel its summed-area table as `(hi, lo)` pairs, built in `f64` exactly as `runtime/texture/src/sat.rs`
/// builds it; for a shadow map, a block of 33 words: the depth channel's index (u32 bits), `worldToCamera` and
/// `worldToNDC` (row-major, row-vector convention).
pub fn pack_maps(maps: &[&TextureMap]) -> Vec<f32> {
    let u = |x: usize| f32::from_bits(x as u32);
    let wrap = |w: Wrap| match w {
        Wrap::Black => 0,
        Wrap::Clamp => 1,
        Wrap::Periodic => 2,
        Wrap::Mirror => 3,
    };
    let mut out = vec![0.0f32; 8 * maps.len().max(1)];
    for (k, map) in maps.iter().enumerate() {
        let (w, h) = (map.width(), map.height());
        let channels = map.image().channels();
        let texels = out.len();
        for c in channels {
            out.extend_from_slice(&c.data);
        }
        let sats = out.len();
        let stride = w + 1;
        for c in channels {
            let mut table = vec![0.0f32; 2 * stride * (h + 1)];
            let mut above = vec![0.0f64; stride];
            for y in 0..h {
                let mut row = 0.0f64;
                let base = (y + 1) * stride;
                for x in 0..w {
                    row += f64::from(c.data[y * w + x]);
                    let sum = above[x + 1] + row;
                    above[x + 1] = sum;
                    let hi = sum as f32;
                    table[2 * (base + x + 1)] = hi;
                    table[2 * (base + x + 1) + 1] = (sum - f64::from(hi)) as f32;
                }
            }
            out.extend_from_slice(&table);
        }
        let shadow = match (map.shadow_depth_channel(), map.world_to_camera(), map.world_to_ndc()) {
            (Some(z), Some(to_camera), Some(to_ndc)) => {
                let at = out.len();
                out.push(u(z));
                out.extend_from_slice(&to_camera);
                out.extend_from_slice(&to_ndc);
                at
            }
            _ if map.image().string_attribute("envmap") == Some("cube") => u32::MAX as usize,
            _ => 0,
        };
        let modes = map.wrap_modes();
        let header = [texels, sats, w, h, channels.len(), wrap(modes.s), wrap(modes.t), shadow];
        for (i, v) in header.into_iter().enumerate() {
            out[8 * k + i] = u(v);
        }
    }
    out
}

/// The four neighbour inputs (left, right, up, down: index + 1 of the neighbouring point, 0 for none) of
/// `n` points, from each point's neighbours (`None` where there is none), as `n` values each.
pub fn neighbour_inputs(neighbours: impl IntoIterator<Item = [Option<u32>; 4]>) -> [Vec<f32>; 4] {
    let mut out: [Vec<f32>; 4] = Default::default();
    for nb in neighbours {
        for (d, v) in nb.into_iter().enumerate() {
            out[d].push(v.map_or(0.0, |j| (j + 1) as f32));
        }
    }
    out
}
