//! Every RIB scene under `corpus/scenes/`: it reads with zero errors through `rib::parse` (archives loaded relative
//! to the file that names them, shader parameter types from the shaders' own parameter lists), every shader it names
//! is a `NAME.sl` of the right kind on the scene's shader search path (relative entries resolve against the RIB's
//! directory), every shader parameter it sets exists in that shader, every map it names exists, and `relit check`
//! reports no errors in the shaders it uses (with the search path as `-I`).
//!
//! A `.rib` that another scene pulls in with `ReadArchive` is an archive, not a scene: it is checked as part of the
//! scenes that read it.

use std::cell::RefCell;
use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::path::{Path, PathBuf};
use std::process::Command;

use db::RootDatabase;
use rib::{BaseType, Class, DisplayType, ParamType, Parsed, Scene, Severity, ShaderInstance};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn scenes_dir() -> PathBuf {
    root().join("corpus/scenes")
}

fn rib_files() -> Vec<PathBuf> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        let mut entries: Vec<PathBuf> =
            std::fs::read_dir(dir).expect("readable folder").filter_map(|e| e.ok().map(|e| e.path())).collect();
        entries.sort();
        for path in entries {
            if path.is_dir() {
                walk(&path, out);
            } else if path.extension().is_some_and(|e| e == "rib") {
                out.push(path.canonicalize().expect("a RIB file canonicalizes"));
            }
        }
    }
    let mut files = Vec::new();
    walk(&scenes_dir(), &mut files);
    files
}

fn rel(path: &Path) -> String {
    let root = root().canonicalize().unwrap();
    path.strip_prefix(&root).unwrap_or(path).display().to_string()
}

/// `ReadArchive` from disk: a relative name resolves against the directory of the RIB file that names it.
#[derive(Default)]
struct DiskFiles {
    loaded: RefCell<BTreeSet<PathBuf>>,
}

impl rib::FileLoader for DiskFiles {
    fn load(&self, name: &str, including_file: &str) -> Result<rib::LoadedFile, String> {
        let base = Path::new(including_file).parent().unwrap_or(Path::new("."));
        let path = base.join(name);
        let path = path.canonicalize().map_err(|e| format!("cannot open `{}`: {e}", path.display()))?;
        let bytes = std::fs::read(&path).map_err(|e| format!("cannot read `{}`: {e}", path.display()))?;
        self.loaded.borrow_mut().insert(path.clone());
        Ok(rib::LoadedFile { name: path.display().to_string().into(), bytes })
    }
}

/// What the test needs of one shader found on the search path.
#[derive(Debug, Clone)]
struct ShaderInfo {
    path: PathBuf,
    kind: hir::ShaderKind,
    params: BTreeMap<String, Option<ParamType>>,
}

/// Shader parameter types from the shaders' own parameter lists (as PRMan reads them from the compiled shader),
/// looked up as `NAME.sl` in the search path folders.
struct SearchPathShaders {
    dirs: Vec<PathBuf>,
    found: RefCell<HashMap<String, Option<ShaderInfo>>>,
}

impl SearchPathShaders {
    fn new(dirs: Vec<PathBuf>) -> SearchPathShaders {
        SearchPathShaders { dirs, found: RefCell::new(HashMap::new()) }
    }

    fn shader(&self, name: &str) -> Option<ShaderInfo> {
        if let Some(found) = self.found.borrow().get(name) {
            return found.clone();
        }
        let info = self.dirs.iter().map(|d| d.join(format!("{name}.sl"))).find(|p| p.is_file()).and_then(|path| {
            let mut db = RootDatabase::default();
            db.set_include_paths(self.dirs.iter().map(|d| db::normalize(d)).collect());
            let file = db.set_file(db::normalize(&path), &std::fs::read(&path).ok()?);
            // Headers on demand, as the driver loads them, until nothing new is missing.
            let mut tried = BTreeSet::new();
            loop {
                let missing: Vec<PathBuf> = db::preprocessed(&db, file)
                    .missing
                    .iter()
                    .filter(|p| p.is_file() && tried.insert((*p).clone()))
                    .cloned()
                    .collect();
                if missing.is_empty() {
                    break;
                }
                for header in missing {
                    let bytes = std::fs::read(&header).ok()?;
                    db.set_file(&header, &bytes);
                }
            }
            let tree = db::file_item_tree(&db, file);
            let sig = tree.shaders.iter().find(|s| s.name == name)?;
            let params = sig.params.iter().map(|p| (p.name.to_string(), rib_type(p))).collect();
            Some(ShaderInfo { path, kind: sig.kind, params })
        });
        self.found.borrow_mut().insert(name.to_owned(), info.clone());
        info
    }
}

impl rib::ShaderParams for SearchPathShaders {
    fn param_type(&self, shader: &str, param: &str) -> Option<ParamType> {
        self.shader(shader)?.params.get(param).copied().flatten()
    }
}

/// An RSL parameter's type as a RIB declaration: uniform unless declared varying.
fn rib_type(p: &hir::ParamSig) -> Option<ParamType> {
    let base = match p.ty.base {
        hir::BaseType::Float => BaseType::Float,
        hir::BaseType::Point => BaseType::Point,
        hir::BaseType::Vector => BaseType::Vector,
        hir::BaseType::Normal => BaseType::Normal,
        hir::BaseType::Color => BaseType::Color,
        hir::BaseType::Matrix => BaseType::Matrix,
        hir::BaseType::String => BaseType::String,
        _ => return None,
    };
    let class = match p.shader_detail() {
        hir::Detail::Varying => Class::Varying,
        hir::Detail::Uniform => Class::Uniform,
    };
    let ty = ParamType::new(class, base);
    match p.ty.array {
        None => Some(ty),
        Some(hir::ArrayLen::Fixed(n)) => Some(ty.with_array(n)),
        Some(hir::ArrayLen::Open) => None,
    }
}

fn parse(path: &Path, files: &DiskFiles, shaders: &dyn rib::ShaderParams) -> Parsed {
    let bytes = std::fs::read(path).expect("readable RIB");
    rib::parse(&path.display().to_string(), &bytes, files, shaders)
}

fn report(parsed: &Parsed) -> String {
    parsed.diagnostics.iter().map(|d| format!("  {d:?}")).collect::<Vec<_>>().join("\n")
}

/// The shader search path of a scene as folders: relative entries against the RIB file's directory.
fn search_dirs(scene: &Scene, rib: &Path) -> Vec<PathBuf> {
    let base = rib.parent().unwrap();
    scene
        .options
        .shader_searchpath
        .iter()
        .filter(|d| d.as_str() != "@")
        .map(|d| {
            let p = base.join(d);
            p.canonicalize().unwrap_or_else(|e| panic!("{}: search path entry `{d}`: {e}", rel(rib)))
        })
        .collect()
}

/// Every shader instance of the scene with the request that named it.
fn shader_uses(scene: &Scene) -> Vec<(&'static str, &ShaderInstance)> {
    let mut uses = Vec::new();
    for light in &scene.lights {
        uses.push(("LightSource", &light.shader));
    }
    for attrs in &scene.attributes {
        if let Some(s) = &attrs.surface {
            uses.push(("Surface", s));
        }
        if let Some(s) = &attrs.displacement {
            uses.push(("Displacement", s));
        }
    }
    uses
}

const MAP_EXTENSIONS: &[&str] = &["png", "exr", "tif", "tiff", "tx", "tex"];

/// Everything one top-level scene must satisfy; returns the shader files it uses.
fn check_scene(rib: &Path) -> (Vec<PathBuf>, Vec<PathBuf>) {
    let name = rel(rib);
    let text = std::fs::read_to_string(rib).expect("a scene is UTF-8");
    assert!(text.starts_with('#'), "{name}: a scene starts with a comment saying what it shows or tests");

    // First pass: the search path (parameter types may be missing here).
    let first = parse(rib, &DiskFiles::default(), &rib::NoShaderParams);
    let dirs = search_dirs(&first.scene, rib);
    assert!(!dirs.is_empty(), "{name}: needs `Option \"searchpath\" \"shader\"`");

    // Second pass, with the shaders' own parameter lists: zero errors.
    let shaders = SearchPathShaders::new(dirs.clone());
    let files = DiskFiles::default();
    let parsed = parse(rib, &files, &shaders);
    let errors: Vec<_> = parsed.errors().collect();
    assert!(errors.is_empty(), "{name}: {} RIB error(s):\n{}", errors.len(), report(&parsed));
    let scene = &parsed.scene;

    let display = scene.primary_display().unwrap_or_else(|| panic!("{name}: no primary Display"));
    let stem = rib.file_stem().unwrap().to_string_lossy();
    if display.kind == DisplayType::Shadow {
        // A depth pass (`tools/`): its map, named after it, is one a scene reads.
        assert_eq!(display.mode, "z", "{name}: a shadow map stores depth");
        assert_eq!(display.name, format!("{stem}.shd"), "{name}: the map is named after its depth pass");
        let map = root().join("corpus/textures").join(display.name.as_str());
        assert!(map.is_file(), "{name}: its map {} is in corpus/textures", map.display());
    } else {
        assert_eq!(display.kind, DisplayType::Exr, "{name}: the primary display is OpenEXR");
        assert_eq!(display.mode, "rgba", "{name}: the primary display is rgba");
        assert_eq!(display.name, format!("{stem}.exr"), "{name}: the primary display is named after the scene");
    }
    assert!(!scene.primitives.is_empty(), "{name}: has geometry");
    assert!(matches!(scene.camera.projection, rib::Projection::Perspective { .. }), "{name}: perspective camera");

    let mut used = BTreeSet::new();
    for (request, instance) in shader_uses(scene) {
        let file = rel(Path::new(instance.location.file.as_str()));
        let at = format!("{name}: `{request} \"{}\"` ({file}:{})", instance.name, instance.location.line);
        let info = shaders
            .shader(&instance.name)
            .unwrap_or_else(|| panic!("{at}: no {}.sl on the search path {dirs:?}", instance.name));
        let kind = match request {
            "Surface" => hir::ShaderKind::Surface,
            "Displacement" => hir::ShaderKind::Displacement,
            _ => hir::ShaderKind::Light,
        };
        assert_eq!(info.kind, kind, "{at}: {} is a {} shader", info.path.display(), info.kind.name());
        for param in &instance.params {
            assert!(
                info.params.contains_key(param.name.as_str()),
                "{at}: `{}` is not a parameter of {} (it has {:?})",
                param.name,
                instance.name,
                info.params.keys().collect::<Vec<_>>()
            );
            // Maps are named relative to the directory of the RIB file that names the shader.
            for value in param.value.strings().unwrap_or_default() {
                let is_map = Path::new(value.as_str())
                    .extension()
                    .is_some_and(|e| MAP_EXTENSIONS.contains(&e.to_string_lossy().as_ref()));
                if is_map {
                    let base = Path::new(instance.location.file.as_str()).parent().unwrap();
                    assert!(base.join(value.as_str()).is_file(), "{at}: map `{value}` is not at {}", base.display());
                }
            }
        }
        used.insert(info.path.canonicalize().unwrap());
    }
    let warnings: Vec<_> = parsed.diagnostics.iter().filter(|d| d.severity != Severity::Error).collect();
    println!(
        "checked {name}: {}x{}, {} light(s), {} primitive(s), shaders {:?}{}",
        scene.options.format.xres,
        scene.options.format.yres,
        scene.lights.len(),
        scene.primitives.len(),
        used.iter().map(|p| p.file_stem().unwrap().to_string_lossy().into_owned()).collect::<Vec<_>>(),
        if warnings.is_empty() { String::new() } else { format!(", {} note(s)/warning(s)", warnings.len()) }
    );
    (used.into_iter().collect(), dirs)
}

/// `relit check -I DIR... FILE...` with zero errors in every file.
fn relit_check(scene: &str, files: &[PathBuf], includes: &[PathBuf]) {
    let mut args: Vec<String> = vec!["check".into(), "--json".into(), "-q".into()];
    for dir in includes {
        args.push("-I".into());
        args.push(dir.display().to_string());
    }
    args.extend(files.iter().map(|f| f.display().to_string()));
    let output = Command::new(env!("CARGO_BIN_EXE_relit"))
        .args(&args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("the relit binary runs");
    let stdout = String::from_utf8_lossy(&output.stdout);
    let lines: Vec<serde_json::Value> =
        stdout.lines().map(|l| serde_json::from_str(l).expect("one JSON object per line")).collect();
    assert_eq!(lines.len(), files.len(), "{scene}: one report per shader: {stdout}");
    for line in &lines {
        assert_eq!(line["errors"], 0, "{scene}: `relit {}` reports errors: {line}", args.join(" "));
    }
    assert!(output.status.success(), "{scene}: relit check failed: {}", String::from_utf8_lossy(&output.stderr));
}

#[test]
fn every_scene_reads_cleanly_and_its_shaders_check() {
    let all = rib_files();
    // Archives: every file some scene reads through ReadArchive.
    let archives = DiskFiles::default();
    for rib in &all {
        let _ = parse(rib, &archives, &rib::NoShaderParams);
    }
    let archives = archives.loaded.into_inner();
    let scenes: Vec<&PathBuf> = all.iter().filter(|p| !archives.contains(*p)).collect();
    for archive in &archives {
        assert!(archive.starts_with(scenes_dir().canonicalize().unwrap()), "archive {} is in the corpus", rel(archive));
    }

    let mut shaders_checked = BTreeSet::new();
    for rib in &scenes {
        let (used, dirs) = check_scene(rib);
        relit_check(&rel(rib), &used, &dirs);
        shaders_checked.extend(used);
    }
    println!(
        "{} scenes, {} archive(s) ({}), {} distinct shaders checked",
        scenes.len(),
        archives.len(),
        archives.iter().map(|a| rel(a)).collect::<Vec<_>>().join(", "),
        shaders_checked.len()
    );

    // Coverage: one scene per standard shader (the volume shaders aside: the subset has no Atmosphere).
    let standard = root().join("corpus/shaders/standard").canonicalize().unwrap();
    const STANDARD: [&str; 11] = [
        "constant",
        "matte",
        "metal",
        "shinymetal",
        "plastic",
        "paintedplastic",
        "bumpy",
        "ambientlight",
        "distantlight",
        "pointlight",
        "spotlight",
    ];
    for shader in STANDARD {
        let path = standard.join(format!("{shader}.sl"));
        assert!(shaders_checked.contains(&path), "no scene uses the standard shader {shader}");
        assert!(scenes_dir().join(format!("standard/{shader}.rib")).is_file(), "standard/{shader}.rib exists");
    }
    assert!(scenes.len() >= 11 + 10 + 2, "{} scenes", scenes.len());
}

#[test]
fn the_production_scene_matches_the_thesis_setup() {
    let dir = scenes_dir().join("production");
    let read = |file: &str| {
        let path = dir.join(file).canonicalize().unwrap();
        let first = parse(&path, &DiskFiles::default(), &rib::NoShaderParams);
        let shaders = SearchPathShaders::new(search_dirs(&first.scene, &path));
        let parsed = parse(&path, &DiskFiles::default(), &shaders);
        assert!(!parsed.has_errors(), "{file}:\n{}", report(&parsed));
        parsed.scene
    };
    let full = read("production.rib");
    let small = read("production_small.rib");
    assert_eq!((full.options.format.xres, full.options.format.yres), (768, 768));
    assert_eq!((small.options.format.xres, small.options.format.yres), (192, 192));

    // 7 lights: the studio_spot key, a distant fill and five point lights.
    let names: Vec<&str> = full.lights.iter().map(|l| l.shader.name.as_str()).collect();
    assert_eq!(names.len(), 7, "{names:?}");
    assert_eq!(names.iter().filter(|n| **n == "studio_spot").count(), 1, "{names:?}");
    assert_eq!(names.iter().filter(|n| **n == "distantlight").count(), 1, "{names:?}");
    assert_eq!(names.iter().filter(|n| **n == "pointlight").count(), 5, "{names:?}");

    // The same content at both sizes: both read the world from one archive.
    assert!(full.lights == small.lights, "the same lights");
    assert!(full.primitives == small.primitives, "the same geometry");
    assert_eq!(full.camera, small.camera);

    // The creature: the bunny mesh, displaced by creature_wounds and shaded by creature_shell, with smooth normals.
    let bunny = full
        .primitives
        .iter()
        .find(|p| full.attributes_of(p).surface.as_ref().is_some_and(|s| s.name == "creature_shell"))
        .expect("a creature_shell primitive");
    let attrs = full.attributes_of(bunny);
    assert_eq!(attrs.displacement.as_ref().map(|d| d.name.as_str()), Some("creature_wounds"));
    let rib::Geometry::PointsPolygons { nverts, verts } = &bunny.geometry else {
        panic!("the bunny is PointsPolygons")
    };
    assert!(nverts.len() > 3000 && nverts.iter().all(|&n| n == 3), "{} triangles", nverts.len());
    let points = bunny.primvar("P").unwrap().items();
    assert_eq!(bunny.primvar("N").unwrap().items(), points, "one N per vertex");
    assert_eq!(verts.iter().max().map(|&m| m as usize + 1), Some(points));
    let n = bunny.primvar("N").unwrap().value.floats().unwrap();
    for v in n.chunks(3) {
        let len = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        assert!((len - 1.0).abs() < 1e-3, "unit vertex normals, found length {len}");
    }
    // The floor and the back plane.
    let surfaces: Vec<&str> = full
        .primitives
        .iter()
        .filter_map(|p| full.attributes_of(p).surface.as_ref().map(|s| s.name.as_str()))
        .collect();
    assert_eq!(surfaces, ["creature_shell", "parquet_floor", "matte"]);
}
