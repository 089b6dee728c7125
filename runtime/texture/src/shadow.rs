//! Shadow depth maps: `shadow(name, P)` with percentage-closer filtering (RI Spec 3.2 §15.7), and the writer
//! for the maps the renderer makes from a light's point of view.
//!
//! A depth map is an OpenEXR file with a float channel `z` (`Z` is accepted too: OpenEXR's name for depth)
//! holding camera-space depth (distance along the light camera's +z axis; `+inf` where nothing was hit) and
//! the standard `m44f` attributes `worldToCamera` and `worldToNDC`, both in the row-vector convention
//! `p' = [p 1] · M` used throughout relit. NDC is RenderMan's: x right, y down, (0, 0) the top-left and
//! (1, 1) the bottom-right of the map, after the homogeneous divide.

use std::path::Path;

use crate::error::TextureError;
use crate::footprint::{Footprint, V3};
use crate::image::{AttrValue, Image};
use crate::io::exr::{ExrOptions, write_exr};
use crate::map::TextureMap;
use crate::options::TextureOptions;

/// A 4×4 matrix, row-major, row-vector convention (as `shadeops::M44`).
pub type M44 = [f32; 16];

/// What a shadow lookup needs from a map, checked once.
#[derive(Debug, Clone)]
pub(crate) struct ShadowInfo {
    z: usize,
    world_to_camera: M44,
    world_to_ndc: M44,
}

/// `[p 1] · m`, homogeneous result.
fn transform(p: V3, m: &M44) -> [f32; 4] {
    let mut r = [0.0f32; 4];
    for (j, v) in r.iter_mut().enumerate() {
        *v = p[0] * m[j] + p[1] * m[4 + j] + p[2] * m[8 + j] + m[12 + j];
    }
    r
}

/// R2 low-discrepancy steps (1/g, 1/g², g the plastic number): well-spread sample sets of any size.
const R2: [f32; 2] = [0.754_877_7, 0.569_840_3];

fn hash(mut h: u32) -> u32 {
    h ^= h >> 16;
    h = h.wrapping_mul(0x7FEB_352D);
    h ^= h >> 15;
    h = h.wrapping_mul(0x846C_A68B);
    h ^= h >> 16;
    h
}

fn unit(h: u32) -> f32 {
    (h >> 8) as f32 * (1.0 / 16_777_216.0)
}

impl TextureMap {
    /// Whether this map has what a shadow lookup needs.
    pub fn is_shadow_map(&self) -> bool {
        self.shadow_info().is_ok()
    }

    pub(crate) fn shadow_info(&self) -> Result<&ShadowInfo, TextureError> {
        let info = self.shadow.get_or_init(|| {
            let image = self.image();
            let z = image.channel_index("z").or_else(|| image.channel_index("Z")).ok_or_else(|| {
                format!(
                    "is not a shadow map: it has no depth channel \"z\" (its channels are {}); \
                     make it with texture::write_shadow_map",
                    crate::image::quoted_list(&image.channel_names())
                )
            })?;
            let matrix = |name: &str| {
                image.matrix_attribute(name).ok_or_else(|| {
                    format!("is not a shadow map: it has no m44f attribute \"{name}\"; make it with texture::write_shadow_map")
                })
            };
            Ok(ShadowInfo { z, world_to_camera: matrix("worldToCamera")?, world_to_ndc: matrix("worldToNDC")? })
        });
        info.as_ref().map_err(|reason| TextureError::lookup(self.path(), reason.clone()))
    }

    /// The index of the depth channel (`z`, or `Z`), if this is a shadow map.
    pub fn shadow_depth_channel(&self) -> Option<usize> {
        self.shadow_info().ok().map(|i| i.z)
    }

    /// The light camera's `worldToCamera` matrix, if this is a shadow map.
    pub fn world_to_camera(&self) -> Option<M44> {
        self.shadow_info().ok().map(|i| i.world_to_camera)
    }

    /// The light camera's `worldToNDC` matrix, if this is a shadow map.
    pub fn world_to_ndc(&self) -> Option<M44> {
        self.shadow_info().ok().map(|i| i.world_to_ndc)
    }

    /// `shadow(name, P1, P2, P3, P4, options…)`: the fraction of the footprint in shadow — 0 lit, 1 fully
    /// shadowed. Points are in world space; pass the same point four times (or the corners from
    /// [`crate::corners3_from_derivatives`]) for the one-point form.
    ///
    /// The footprint is the NDC bounding rectangle of the projected points (widened by `"width"`/`"blur"`, at
    /// least one texel); `"samples"` depth tests are spread over it by an R2 sequence rotated by a hash of the
    /// footprint (deterministic, no per-thread state). Each compares the centre point's camera depth against the
    /// nearest stored depth plus `"bias"`. Points behind the light, and samples off the map, are lit.
    pub fn shadow(&self, channel: u32, points: &[V3; 4], options: &TextureOptions) -> Result<f32, TextureError> {
        options.check()?;
        let info = self.shadow_info()?;
        if channel != 0 {
            return Err(TextureError::lookup(
                self.path(),
                format!("shadow maps have one depth channel; channel {channel} was selected (use 0)"),
            ));
        }
        if points.iter().flatten().any(|v| !v.is_finite()) {
            return Ok(f32::NAN);
        }
        let mut centre = [0.0f32; 3];
        for p in points {
            for k in 0..3 {
                centre[k] += 0.25 * p[k];
            }
        }
        let camera = transform(centre, &info.world_to_camera);
        let depth = camera[2] / camera[3];
        let ndc_of = |p: V3| {
            let q = transform(p, &info.world_to_ndc);
            (q[3] > 0.0).then(|| [q[0] / q[3], q[1] / q[3]])
        };
        let Some(centre_ndc) = ndc_of(centre) else { return Ok(0.0) };
        let corners = points.map(|p| ndc_of(p).unwrap_or(centre_ndc));
        let fp = Footprint::from_corners(corners).widened(options);
        let (w, h) = (self.width(), self.height());
        let ds = fp.ds.max(0.5 / w as f32);
        let dt = fp.dt.max(0.5 / h as f32);

        let z = &self.image().channels()[info.z].data;
        let n = options.samples.round() as u32;
        let seed = hash(fp.s.to_bits() ^ hash(fp.t.to_bits() ^ hash(n)));
        let (ox, oy) = (unit(seed), unit(hash(seed)));
        let mut shadowed = 0u32;
        for k in 0..n {
            let u = (ox + (k as f32 + 0.5) * R2[0]).fract();
            let v = (oy + (k as f32 + 0.5) * R2[1]).fract();
            let x = ((fp.s + (2.0 * u - 1.0) * ds) * w as f32).floor();
            let y = ((fp.t + (2.0 * v - 1.0) * dt) * h as f32).floor();
            // Off the map (or not a number): lit.
            if !(x >= 0.0 && y >= 0.0 && x < w as f32 && y < h as f32) {
                continue;
            }
            let stored = z[y as usize * w + x as usize];
            if depth > stored + options.bias {
                shadowed += 1;
            }
        }
        Ok(shadowed as f32 / n as f32)
    }
}

/// The in-memory depth map: channel `z` (`width × height`, row 0 at the top), `worldToCamera`, `worldToNDC`.
pub fn shadow_map_image(
    width: usize,
    height: usize,
    depth: Vec<f32>,
    world_to_camera: M44,
    world_to_ndc: M44,
) -> Result<Image, TextureError> {
    Ok(Image::new(width, height, vec![("z".to_string(), depth)])?
        .with_attribute("worldToCamera", AttrValue::M44(world_to_camera))
        .with_attribute("worldToNDC", AttrValue::M44(world_to_ndc)))
}

/// Writes a depth map as a float OpenEXR file that [`TextureMap::shadow`] reads.
pub fn write_shadow_map(
    path: &Path,
    width: usize,
    height: usize,
    depth: Vec<f32>,
    world_to_camera: M44,
    world_to_ndc: M44,
) -> Result<(), TextureError> {
    let image = shadow_map_image(width, height, depth, world_to_camera, world_to_ndc)
        .map_err(|e| TextureError::write(path, e.to_string()))?;
    write_exr(path, &image, &ExrOptions::default())
}
