//! Displays: the framebuffer's planes written as the RIB's `Display` requests say — the primary image and
//! every `+name` display of an output variable (AOV) — as OpenEXR (float unless the mode is quantized), PNG or
//! TIFF (8-bit with the mode's `Quantize`, RenderMan's default `255 0 255 0.5` when none is given), plus an
//! optional PNG preview of the beauty image.
//!
//! File names are relative to the current directory. With `-o`, the primary display goes to that path and the
//! additional displays beside it (same folder, their own file names).

use std::path::{Path, PathBuf};

use texture::{ExrOptions, Image, Quantize, TiffSamples};

use crate::frame::Framebuffer;
use crate::prepare::{aov_name, is_builtin_mode};

/// One file written.
#[derive(Debug, Clone, PartialEq)]
pub struct Written {
    pub path: PathBuf,
    pub mode: String,
}

/// Writes every display of the scene. `primary_override` replaces the primary display's file name.
pub fn write_displays(
    scene: &rib::Scene,
    camera: &trace::Camera,
    fb: &Framebuffer,
    primary_override: Option<&Path>,
) -> Result<Vec<Written>, String> {
    let mut written = Vec::new();
    let folder = primary_override.and_then(Path::parent).map(Path::to_path_buf);
    for d in &scene.displays {
        let path = match (d.primary, primary_override, &folder) {
            (true, Some(p), _) => p.to_path_buf(),
            (false, Some(_), Some(dir)) => dir.join(Path::new(d.name.as_str()).file_name().unwrap_or_default()),
            _ => PathBuf::from(d.name.as_str()),
        };
        if d.kind == rib::DisplayType::Shadow {
            write_shadow(&path, camera, fb, &d.mode).map_err(|e| format!("{}: {e}", d.location))?;
            written.push(Written { path, mode: d.mode.to_string() });
            continue;
        }
        let image = display_image(fb, &d.mode)?;
        let quantize = scene.options.quantize_for(&d.mode).map(|q| Quantize {
            one: q.one as f32,
            min: q.min as f32,
            max: q.max as f32,
            dither: q.dither as f32,
            seed: 0,
        });
        write_image(&path, d.kind, &image, quantize).map_err(|e| format!("{}: {e}", d.location))?;
        written.push(Written { path, mode: d.mode.to_string() });
    }
    if let Some(path) = primary_override
        && !scene.displays.iter().any(|d| d.primary)
    {
        let path = path.to_path_buf();
        let image = display_image(fb, "rgba")?;
        write_image(&path, rib::DisplayType::Exr, &image, None).map_err(|e| e.to_string())?;
        written.push(Written { path, mode: "rgba".into() });
    }
    Ok(written)
}

/// A shadow map: the camera-space depth of the nearest surface per pixel (+∞ where nothing is hit) with the
/// camera's `worldToCamera` and `worldToNDC`, as `shadow()` reads it. The mode must be `"z"`.
fn write_shadow(path: &Path, camera: &trace::Camera, fb: &Framebuffer, mode: &str) -> Result<(), String> {
    if mode != "z" {
        return Err(format!("a \"shadow\" display stores depth: its mode must be \"z\", not \"{mode}\""));
    }
    let w2c = camera.world_to_camera();
    let w2ndc = w2c * camera.camera_to_ndc();
    texture::write_shadow_map(
        path,
        fb.width as usize,
        fb.height as usize,
        fb.z.clone(),
        crate::env::to_m44(&w2c),
        crate::env::to_m44(&w2ndc),
    )
    .map_err(|e| e.to_string())
}

/// The beauty image as an 8-bit PNG preview (RenderMan's default quantization, with dither).
pub fn write_png_preview(fb: &Framebuffer, path: &Path) -> Result<(), String> {
    let image = display_image(fb, "rgba")?;
    texture::write_png(path, &image, &Quantize::EIGHT_BIT).map_err(|e| e.to_string())
}

fn write_image(path: &Path, kind: rib::DisplayType, image: &Image, quantize: Option<Quantize>) -> Result<(), String> {
    match kind {
        rib::DisplayType::Exr => {
            let image = match quantize.filter(|q| q.one != 0.0) {
                // Quantized EXR: the integer codes, stored as floats divided by `one` (so 1.0 still means white).
                Some(q) => quantized(image, &q)?,
                None => image.clone(),
            };
            texture::write_exr(path, &image, &ExrOptions::default()).map_err(|e| e.to_string())
        }
        rib::DisplayType::Png => {
            let q = quantize.filter(|q| q.one != 0.0).unwrap_or(Quantize::EIGHT_BIT);
            texture::write_png(path, image, &q).map_err(|e| e.to_string())
        }
        rib::DisplayType::Shadow => Err("internal: shadow displays are written by write_shadow".into()),
        rib::DisplayType::Tiff => {
            let samples = match quantize {
                Some(q) if q.one == 0.0 => TiffSamples::Float,
                Some(q) => TiffSamples::Eight(q),
                None => TiffSamples::Eight(Quantize::EIGHT_BIT),
            };
            texture::write_tiff(path, image, samples).map_err(|e| e.to_string())
        }
    }
}

fn quantized(image: &Image, q: &Quantize) -> Result<Image, String> {
    let w = image.width();
    let channels = image
        .channels()
        .iter()
        .enumerate()
        .map(|(c, ch)| {
            let data = ch
                .data
                .iter()
                .enumerate()
                .map(|(i, &v)| q.code(v, (i % w) as u32, (i / w) as u32, c as u32) / q.one)
                .collect();
            (ch.name.clone(), data)
        })
        .collect();
    let mut out = Image::new(w, image.height(), channels).map_err(|e| e.to_string())?;
    for (k, v) in image.attributes() {
        out.set_attribute(k, v.clone());
    }
    Ok(out)
}

/// The planes of one display mode: `rgb`, `rgba`, `z`, … or an output variable's components.
pub fn display_image(fb: &Framebuffer, mode: &str) -> Result<Image, String> {
    let (w, h) = (fb.width as usize, fb.height as usize);
    let comp = |k: usize| fb.ci.iter().map(|c| c[k]).collect::<Vec<f32>>();
    let alpha = || fb.oi.iter().map(|o| (o[0] + o[1] + o[2]) / 3.0).collect::<Vec<f32>>();
    let mut channels: Vec<(String, Vec<f32>)> = Vec::new();
    if is_builtin_mode(mode) {
        if mode.starts_with("rgb") {
            channels.push(("R".into(), comp(0)));
            channels.push(("G".into(), comp(1)));
            channels.push(("B".into(), comp(2)));
        }
        if mode.contains('a') {
            channels.push(("A".into(), alpha()));
        }
        if mode.contains('z') {
            channels.push(("Z".into(), fb.z.clone()));
        }
    } else {
        let name = aov_name(mode);
        let Some((_, c, plane)) = fb.aovs.iter().find(|(n, _, _)| n == name) else {
            return Err(format!("no output variable \"{name}\" was collected"));
        };
        let names: &[&str] = if *c == 1 { &[name] } else { &["R", "G", "B"] };
        for (k, n) in names.iter().enumerate().take(*c) {
            channels.push((n.to_string(), plane.iter().skip(k).step_by(*c).copied().collect()));
        }
    }
    let image = Image::new(w, h, channels).map_err(|e| e.to_string())?;
    Ok(image.with_attribute("software", texture::AttrValue::String(format!("relit {}", env!("CARGO_PKG_VERSION")))))
}
