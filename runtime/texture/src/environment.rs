//! Lat-long environment maps: `environment(name, R)` (RI Spec 3.2 §15.7). The direction ↔ (s, t) convention is
//! the spec's `RiMakeLatLongEnvironment`: longitude 0° at the left edge (s = 0) to 360° at the right (s = 1),
//! latitude +90° at the top (t = 0) to −90° at the bottom; the direction of (longitude φ, latitude θ) is
//! (cos φ cos θ, sin φ cos θ, sin θ) — **+z is up** (the north pole, t = 0), +x is s = 0, +y is s = ¼.
//! Directions are in whatever space the caller chose (RenderMan shaders usually pass world space).

use crate::error::TextureError;
use crate::footprint::{Footprint, V3};
use crate::map::TextureMap;
use crate::options::TextureOptions;
use crate::wrap::{Wrap, WrapModes};

/// The (s, t) of a direction (need not be unit length). The zero vector gives NaN.
pub fn latlong_coordinates(dir: V3) -> [f32; 2] {
    let [x, y, z] = dir;
    let len = (x * x + y * y + z * z).sqrt();
    // The prelude's atan2 and acos (`arc.rs`), so that the GPU computes the same coordinates.
    let mut s = crate::arc::atan2(y, x) * (0.5 / std::f32::consts::PI);
    if s < 0.0 {
        s += 1.0;
    }
    let t = crate::arc::acos((z / len).clamp(-1.0, 1.0)) * std::f32::consts::FRAC_1_PI;
    [s, if len > 0.0 { t } else { f32::NAN }]
}

/// The unit direction at (s, t): the inverse of [`latlong_coordinates`].
pub fn latlong_direction(s: f32, t: f32) -> V3 {
    let phi = s * 2.0 * std::f32::consts::PI;
    let theta = (0.5 - t) * std::f32::consts::PI;
    [phi.cos() * theta.cos(), phi.sin() * theta.cos(), theta.sin()]
}

/// Lat-long maps repeat around the longitude and stop at the poles, whatever their `wrapmodes` say.
const LATLONG_WRAP: WrapModes = WrapModes { s: Wrap::Periodic, t: Wrap::Clamp };

impl TextureMap {
    /// `environment(name[channel], R1, R2, R3, R4, options…)`: the filtered value over the footprint spanned by
    /// four directions (all equal, or from [`crate::corners3_from_derivatives`], for the one-direction form).
    /// The footprint is the bounding rectangle of the four (s, t) with s unwrapped across the seam, so it
    /// widens in s towards the poles as the map's texels do.
    pub fn environment(
        &self,
        channel: u32,
        dirs: &[V3; 4],
        options: &TextureOptions,
        out: &mut [f32],
    ) -> Result<(), TextureError> {
        self.check_out(out)?;
        options.check()?;
        if self.image().string_attribute("envmap") == Some("cube") {
            return Err(TextureError::lookup(
                self.path(),
                "is a cube-face environment map; this renderer reads lat-long maps only (convert it)",
            ));
        }
        let mut corners = dirs.map(latlong_coordinates);
        let s0 = corners[0][0];
        for c in &mut corners[1..] {
            if c[0] - s0 > 0.5 {
                c[0] -= 1.0;
            } else if s0 - c[0] > 0.5 {
                c[0] += 1.0;
            }
        }
        let footprint = Footprint::from_corners(corners).widened(options);
        self.filter(channel as usize, &footprint, LATLONG_WRAP, options, out);
        Ok(())
    }
}
