//! The GPU tests' shared pieces: the adapter (once per test binary; `None`, printed, without one), a one-light
//! scene around a test light, and `relit verify` of a scene on both backends.

use std::path::{Path, PathBuf};
use std::sync::{Arc, OnceLock};

use rerender::GpuContext;

pub fn context() -> Option<Arc<GpuContext>> {
    static CTX: OnceLock<Option<Arc<GpuContext>>> = OnceLock::new();
    CTX.get_or_init(|| match GpuContext::new() {
        Ok(ctx) => {
            println!("GPU adapter: {}", ctx.adapter);
            Some(Arc::new(ctx))
        }
        Err(e) => {
            println!("skipped: {e}");
            None
        }
    })
    .clone()
}

/// A sphere lit by an ambient light and the test light `light_name` (source `light`, written to a fresh folder
/// on the search path): the scene file and its folder.
pub fn light_scene(name: &str, light: &str, light_name: &str) -> (PathBuf, PathBuf) {
    let dir = super::temp_dir(&format!("gpu-{name}"));
    std::fs::write(dir.join(format!("{light_name}.sl")), light).expect("light written");
    let search: Vec<String> = std::iter::once(dir.clone())
        .chain(super::standard_shader_path())
        .map(|p| p.to_string_lossy().into_owned())
        .collect();
    let rib = format!(
        r#"Option "searchpath" "shader" ["{}"]
Format 24 18 1
PixelSamples 1 1
Projection "perspective" "fov" [40]
Translate 0 0 4
WorldBegin
  LightSource "ambientlight" 1 "intensity" [0.05]
  LightSource "{light_name}" 2 "intensity" [6] "from" [-2 2 -3]
  Surface "plastic" "roughness" [0.2]
  Color [0.8 0.5 0.3]
  Sphere 1 -1 1 360
WorldEnd
"#,
        search.join(":")
    );
    let scene = dir.join(format!("{name}.rib"));
    std::fs::write(&scene, rib).expect("scene written");
    (scene, dir)
}

/// `relit verify` of `scene` (two random edits, seed 5) on the CPU and on `ctx`, the deep framebuffer in `dir`.
pub fn verify_scene(scene: &Path, dir: &Path, ctx: &Arc<GpuContext>) -> rerender::verify::VerifyReport {
    let options = rerender::verify::VerifyOptions {
        scene: scene.to_path_buf(),
        include_paths: vec![],
        edits: 2,
        seed: 5,
        threads: None,
        dfb: Some(dir.join("scene.dfb.exr")),
        gpu: Some(ctx.clone()),
    };
    rerender::verify::run(&options, &super::specializer_precompute).unwrap_or_else(|e| panic!("{e}"))
}
