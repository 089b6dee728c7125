//! Image files and filtered map lookups for the host renderer: OpenEXR, PNG and TIFF reading and writing into
//! one in-memory [`Image`], and the RSL `texture`, `environment` and `shadow` lookups (RI Spec 3.2 §15.7) over
//! [`TextureMap`]s shared through a [`TextureCache`].
//!
//! # Why it exists
//! The renderer reads texture, environment and shadow maps while shading, and writes beauty images, previews,
//! AOVs and shadow maps. Keeping files and filtering here means the interpreter and the renderer never see a
//! file format, and the WGSL back end has one `f32` reference for every lookup to agree with.
//!
//! # Public API
//! - [`Image`], [`Channel`], [`AttrValue`], [`channel_order`]: the in-memory form (width, height, named `f32`
//!   channels in the fixed order R, G, B, Y, A then the rest alphabetically; header attributes).
//! - [`read_image`] (format by signature), [`write_exr`] ([`ExrOptions`]: float/half, compression, tiles),
//!   [`write_png`] (8-bit, [`Quantize`]), [`write_tiff`] ([`TiffSamples`]: 8-bit quantized or float);
//!   [`io::exr::read_exr`], [`io::png::read_png`], [`io::tiff::read_tiff`] for a known format.
//! - [`TextureMap`]: [`TextureMap::texture`], [`TextureMap::environment`], [`TextureMap::shadow`], plus
//!   `channel_index`, `map_type`, `world_to_camera`/`world_to_ndc` for `textureinfo`.
//! - [`Footprint`] (four-corner and derivative forms), [`corners3_from_derivatives`], [`TextureOptions`]
//!   (with [`OptionValue`] and [`Filter`]), [`Wrap`]/[`WrapModes`].
//! - [`TextureCache`]: search-path resolution and one load per file.
//! - [`write_shadow_map`], [`shadow_map_image`]; [`latlong_coordinates`], [`latlong_direction`].
//! - [`TextureError`]: every failure, naming the file or option and what to do.
//!
//! # Conventions
//! - **Values as stored.** 8/16-bit integer samples read as code/255 or code/65535, with no gamma or sRGB
//!   decoding (RenderMan textures are looked up as stored); EXR half/float as is, EXR uint as its integer value.
//! - **Texture space.** s to the right, t down: (0, 0) is the top-left of the first row, (1, 1) the bottom-right
//!   corner; texel (i, j) covers [i/W, (i+1)/W] × [j/H, (j+1)/H].
//! - **Wrap modes** come from the map's `wrapmodes` string attribute (OpenEXR's standard attribute; in PNG a
//!   text chunk of that name): `black` (the default, as `txmake` makes maps), `clamp`, `periodic`, `mirror`,
//!   or `"s,t"`. Lat-long environment maps always repeat in s and clamp in t.
//! - **Footprints** are axis-aligned rectangles in (s, t): the bounding box of the spec's four corners, or of
//!   the parallelogram a point's derivatives span; `"width"` multiplies the width, `"blur"` adds to it (in
//!   texture coordinates, so blur 1 averages the whole map in). Every footprint covers at least one texel
//!   per axis, so a point lookup is bilinear interpolation; with a repeating mode at most one map.
//! - **Filters.** `"box"` (the spec's default): the exact area average of the footprint over the map's
//!   piecewise-constant texels, by summed-area tables (two-`f32` entries; blocks of ≤ 8×8 texels summed
//!   directly). `"gaussian"`: `exp(-2u²)` over 7×7 bilinear taps on the mip level where the footprint spans
//!   about three texels, blended with the next level. Other names are an error. `"samples"` drives only the
//!   shadow lookup; texture and environment filters are exact and ignore it.
//! - **Channels.** `"map"[k]` selects channels k, k+1, …; channels beyond the map read as `"fill"`
//!   (Table 15.1). A lookup returns 1 to 4 values.
//! - **Lat-long** (RiMakeLatLongEnvironment): +z up (t = 0), longitude from +x (s = 0) towards +y (s = ¼).
//! - **Shadow maps**: EXR, channel `z` = camera-space depth, `worldToCamera`/`worldToNDC` `m44f` attributes in
//!   the row-vector convention `p' = [p 1] · M`; `shadow` returns the fraction in shadow (0 lit, 1 shadowed).
//! - **Quantize** (RiQuantize): `round(value·one + dither·random())` clamped to [min, max], random uniform in
//!   [-1, 1) from a hash of (x, y, channel, seed); PNG previews default to 255/0/255/0.5 ([`Quantize::EIGHT_BIT`]).
//! - **Attributes.** EXR keeps string, float, double, int, m44f, v2f, v3f, string-vector attributes and
//!   `envmap` (as the string "latlong"/"cube"); other types (chromaticities, time codes, boxes, …) are not
//!   read. PNG carries text chunks, TIFF the text tags ImageDescription/Software/Artist/DateTime; other
//!   attributes are not written to those formats.
//!
//! # Invariants
//! - No global state: the only shared state is a [`TextureCache`] the caller owns. No renderer knowledge: no
//!   scenes, shading grids or coordinate systems beyond the matrices a shadow map carries.
//! - Never panics on bad files, names or values; every error is a [`TextureError`] value. NaN or infinite
//!   lookup coordinates give NaN results (they propagate, as in `shadeops`).
//! - Lookups are `f32` with fixed loop bounds (≤ 36 blocks of ≤ 64 texels for the box, 2 × 49 bilinear taps
//!   for the gaussian, ≤ 256 shadow samples), deterministic, and independent of thread count.

mod arc;
mod cache;
mod environment;
mod error;
mod footprint;
mod image;
pub mod io;
mod map;
mod mip;
mod options;
mod quantize;
mod sat;
mod shadow;
mod wrap;

pub use cache::TextureCache;
pub use environment::{latlong_coordinates, latlong_direction};
pub use error::TextureError;
pub use footprint::{Footprint, V3, corners3_from_derivatives};
pub use image::{AttrValue, Channel, Image, MAX_CHANNELS, MAX_DIMENSION, channel_order};
pub use io::exr::{ExrCompression, ExrOptions, Precision, write_exr};
pub use io::png::write_png;
pub use io::tiff::{TiffSamples, write_tiff};
pub use io::{FileFormat, read_image};
pub use map::{MAX_LOOKUP_CHANNELS, TextureMap};
pub use options::{Filter, MAX_SAMPLES, OptionValue, TextureOptions};
pub use quantize::{Quantize, dither_noise};
pub use shadow::{M44, shadow_map_image, write_shadow_map};
pub use wrap::{Wrap, WrapModes};

impl TextureMap {
    /// What `textureinfo(name, "type", …)` reports: `"shadow"` for a depth map, `"environment"` for a map
    /// whose `envmap` attribute is set, `"texture"` otherwise.
    pub fn map_type(&self) -> &'static str {
        if self.is_shadow_map() {
            "shadow"
        } else if self.image().attribute("envmap").is_some() {
            "environment"
        } else {
            "texture"
        }
    }
}
