//! GPU results against the interpreter (`interp::run`, the reference semantics) on the same random shading
//! points: the standard surfaces under several light setups, and the production shaders with `studio_spot`.
//! Max abs error ≤ 1e-5 (relative above 1), and no NaN/Inf where the CPU has none. Without an adapter the tests
//! print why and pass (install lavapipe: mesa-vulkan-drivers, libvulkan1).

// The corpus loader of the WGSL back end's tests (this crate uses some of it).
#[allow(dead_code)]
#[path = "../../../compiler/wgsl/tests/common/mod.rs"]
mod common;

use std::sync::{Arc, OnceLock};

use common::Corpus;
use gpu::{GpuContext, Inputs, Kernel};
use interp::{EmptyEnv, Globals, Grid, Instance, Lanes, Maps, Program, ShadeCall, ShadingEnv, Value};
use shadeops::{M44, matrix};
use wgsl::{Options, ShaderRef};

fn context() -> Option<&'static GpuContext> {
    static CTX: OnceLock<Option<GpuContext>> = OnceLock::new();
    CTX.get_or_init(|| match GpuContext::new() {
        Ok(ctx) => {
            println!("GPU adapter: {}", ctx.adapter);
            Some(ctx)
        }
        Err(e) => {
            println!("skipped: {e}");
            None
        }
    })
    .as_ref()
}

fn corpus() -> &'static Corpus {
    static CORPUS: OnceLock<Corpus> = OnceLock::new();
    CORPUS.get_or_init(Corpus::load)
}

/// World and camera differ from "current" so the space transforms are exercised.
struct TestEnv;

fn world() -> M44 {
    matrix::multiply(&matrix::rotation(0.3, [0.2, 1.0, 0.1]), &matrix::translation([0.5, -1.0, 4.0]))
}

impl ShadingEnv for TestEnv {
    fn space_to_current(&self, name: &str) -> Option<M44> {
        match name {
            "world" => Some(world()),
            "camera" => Some(matrix::IDENTITY),
            _ => None,
        }
    }
    fn maps(&self) -> &dyn Maps {
        &EmptyEnv
    }
    fn attribute(&self, _: &str) -> Option<Value> {
        None
    }
    fn option(&self, _: &str) -> Option<Value> {
        None
    }
    fn renderer_info(&self, _: &str) -> Option<Value> {
        None
    }
    fn print(&self, _: &str) {}
}

/// A parameter binding for both sides.
#[derive(Clone)]
enum P {
    F(f32),
    C([f32; 3]),
}

impl P {
    fn value(&self) -> Value {
        match self {
            P::F(x) => Value::float(*x),
            P::C(c) => Value::triple(*c),
        }
    }
    fn words(&self) -> Vec<f32> {
        match self {
            P::F(x) => vec![*x],
            P::C(c) => c.to_vec(),
        }
    }
}

struct LightSetup {
    name: &'static str,
    params: Vec<(&'static str, P)>,
    shader_to_current: M44,
}

fn light(name: &'static str, params: Vec<(&'static str, P)>, at: [f32; 3]) -> LightSetup {
    LightSetup { name, params, shader_to_current: matrix::translation(at) }
}

/// The setups every standard surface runs under.
fn setups() -> Vec<Vec<LightSetup>> {
    vec![
        vec![
            light("pointlight", vec![("intensity", P::F(6.0)), ("from", P::C([1.0, 2.0, -1.0]))], [0.0; 3]),
            light("distantlight", vec![("intensity", P::F(0.8)), ("lightcolor", P::C([1.0, 0.9, 0.7]))], [0.0; 3]),
            light("ambientlight", vec![("intensity", P::F(0.1))], [0.0; 3]),
        ],
        vec![
            light(
                "spotlight",
                vec![
                    ("intensity", P::F(9.0)),
                    ("from", P::C([0.0, 3.0, 0.0])),
                    ("to", P::C([0.0, 0.0, 0.5])),
                    ("coneangle", P::F(0.6)),
                    ("conedeltaangle", P::F(0.15)),
                ],
                [0.0; 3],
            ),
            light("pointlight", vec![("lightcolor", P::C([0.2, 0.4, 1.0]))], [-2.0, 1.0, 0.0]),
        ],
        vec![
            light("pointlight", vec![], [1.5, 1.5, -2.0]),
            light("distantlight", vec![], [0.0, 0.0, -5.0]),
            light("spotlight", vec![], [0.0, 0.0, -3.0]),
            light("ambientlight", vec![("lightcolor", P::C([0.3, 0.2, 0.1]))], [0.0; 3]),
        ],
    ]
}

/// Random shading points on a patch in front of the camera, as the renderer would give them.
struct Points {
    globals: Vec<(&'static str, Vec<Vec<f32>>)>,
    e: [f32; 3],
}

fn unit(rng: &mut fastrand::Rng) -> [f32; 3] {
    let v = [rng.f32() * 2.0 - 1.0, rng.f32() * 2.0 - 1.0, rng.f32() * 2.0 - 1.0];
    let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt().max(1e-3);
    v.map(|c| c / l)
}

fn points(n: usize, seed: u64) -> Points {
    let mut rng = fastrand::Rng::with_seed(seed);
    let mut g: Vec<(&'static str, Vec<Vec<f32>>)> = Vec::new();
    let mut col = |name: &'static str, f: &mut dyn FnMut(&mut fastrand::Rng) -> Vec<f32>| {
        let v: Vec<Vec<f32>> = (0..n).map(|_| f(&mut rng)).collect();
        g.push((name, v));
    };
    col("P", &mut |r| vec![r.f32() * 4.0 - 2.0, r.f32() * 4.0 - 2.0, 2.0 + r.f32() * 6.0]);
    col("N", &mut |r| {
        let mut v = unit(r);
        v[2] = -v[2].abs() - 0.2;
        v.to_vec()
    });
    col("Ng", &mut |r| unit(r).to_vec());
    col("Cs", &mut |r| vec![r.f32(), r.f32(), r.f32()]);
    col("Os", &mut |r| vec![0.5 + 0.5 * r.f32(), 0.5 + 0.5 * r.f32(), 1.0]);
    for name in ["s", "t", "u", "v"] {
        col(name, &mut |r| vec![r.f32()]);
    }
    for name in ["du", "dv"] {
        col(name, &mut |r| vec![0.001 + 0.01 * r.f32()]);
    }
    col("dPdu", &mut |r| unit(r).to_vec());
    col("dPdv", &mut |r| unit(r).to_vec());
    col("Ci", &mut |_| vec![0.0; 3]);
    col("Oi", &mut |_| vec![1.0; 3]);
    let p = g[0].1.clone();
    // I from the eye at the origin.
    g.push(("I", p));
    Points { globals: g, e: [0.0; 3] }
}

fn program(name: &str) -> Arc<Program> {
    let s = corpus().find(name).unwrap_or_else(|| panic!("corpus shader {name}"));
    Arc::new(Program::new(s.typed.clone()))
}

/// Runs the surface with the lights on the CPU and the GPU; returns the max error and the number of points.
fn compare(
    surface: &str,
    surface_params: &[(&str, P)],
    lights: &[LightSetup],
    options: &Options,
    n: usize,
    seed: u64,
) -> f32 {
    compare_masked(surface, surface_params, lights, None, options, n, seed)
}

/// `compare` where the GPU module has every light of `lights` but its light mask runs only those of `only`, and
/// the CPU runs with only those lights in the scene.
fn compare_masked(
    surface: &str,
    surface_params: &[(&str, P)],
    lights: &[LightSetup],
    only: Option<&[usize]>,
    options: &Options,
    n: usize,
    seed: u64,
) -> f32 {
    let Some(ctx) = context() else { return 0.0 };
    let kept = |k: usize| only.is_none_or(|ks| ks.contains(&k));
    let pts = points(n, seed);
    // ---- CPU
    let mut instance = Instance::new(program(surface), matrix::translation([0.1, 0.2, 0.3]));
    for (name, p) in surface_params {
        instance.set_param(name, p.value());
    }
    let light_instances: Vec<Instance> = lights
        .iter()
        .map(|l| {
            let mut i = Instance::new(program(l.name), l.shader_to_current);
            for (name, p) in &l.params {
                i.set_param(name, p.value());
            }
            i
        })
        .collect();
    let mut globals = Globals::new(n);
    for (name, values) in &pts.globals {
        let value = if values[0].len() == 1 {
            Value::Float(Lanes::Varying(values.iter().map(|v| v[0]).collect()))
        } else {
            Value::Triple(Lanes::Varying(values.iter().map(|v| [v[0], v[1], v[2]]).collect()))
        };
        globals.set(name, value);
    }
    globals.set("E", Value::triple(pts.e));
    let seeds: Vec<u32> = (0..n as u32).collect();
    let grid = Grid::isolated(n);
    let object = matrix::translation([0.0, 0.5, 1.0]);
    let scene_lights: Vec<Instance> =
        light_instances.iter().enumerate().filter(|(k, _)| kept(*k)).map(|(_, l)| l.clone()).collect();
    let call = ShadeCall {
        env: &TestEnv,
        grid: &grid,
        seeds: &seeds,
        object_to_current: object,
        lights: &scene_lights,
        displacement_params: None,
        surface_params: None,
        observer: None,
        light_cache: None,
    };
    let cpu_start = std::time::Instant::now();
    interp::run(&instance, &mut globals, &call).unwrap_or_else(|e| panic!("{surface}: the interpreter failed: {e}"));
    let cpu_time = cpu_start.elapsed();
    // ---- GPU
    let typed_lights: Vec<&hir::TypedShader> = light_instances.iter().map(|l| &*l.program.typed).collect();
    let gen_start = std::time::Instant::now();
    let module = wgsl::generate(&instance.program.typed, &typed_lights, options)
        .unwrap_or_else(|e| panic!("{surface}: {:?}", e.iter().map(|u| &u.reason).collect::<Vec<_>>()));
    let gen_time = gen_start.elapsed();
    let kernel = Kernel::new(ctx, &module).unwrap_or_else(|e| panic!("{surface}: {e}"));
    let mut inputs = Inputs::new(&module.layout, n);
    for (name, values) in &pts.globals {
        for (i, v) in values.iter().enumerate() {
            inputs.set_global(name, i, v);
        }
    }
    for i in 0..n {
        inputs.set_global("E", i, &pts.e);
    }
    for (name, p) in surface_params {
        inputs.bind_param(ShaderRef::Surface, name, &p.words());
    }
    for (k, l) in lights.iter().enumerate() {
        for (name, p) in &l.params {
            assert!(inputs.bind_param(ShaderRef::Light(k), name, &p.words()), "{}: no parameter {name}", l.name);
        }
    }
    for (owner, name) in inputs.spaces() {
        let m = match (owner, name.as_str()) {
            (Some(ShaderRef::Surface), "shader") => instance.shader_to_current,
            (Some(ShaderRef::Surface), "object") => object,
            (Some(ShaderRef::Light(k)), _) => lights[k].shader_to_current,
            (None, other) => TestEnv.space_to_current(other).unwrap_or_else(|| panic!("unknown space {other}")),
            (Some(_), other) => panic!("unexpected space {other}"),
        };
        inputs.set_space(owner, &name, &m);
    }
    inputs.set_lights(only);
    let gpu_start = std::time::Instant::now();
    let out = kernel.run(ctx, &inputs).unwrap_or_else(|e| panic!("{surface}: {e}"));
    let gpu_time = gpu_start.elapsed();
    let warm_start = std::time::Instant::now();
    kernel.run(ctx, &inputs).expect("second run");
    let warm_time = warm_start.elapsed();
    // ---- compare
    let mut worst = 0.0f32;
    let mut lit = 0;
    for name in ["Ci", "Oi"] {
        let Some(Value::Triple(cpu)) = globals.get(name) else { panic!("{surface}: no {name} from the CPU") };
        for i in 0..n {
            let c = cpu.at(i);
            let g = out.get(name, i).expect("output");
            assert_eq!(out.error(i), 0, "{surface}: error bits at point {i}");
            if name == "Ci" && c.iter().any(|x| *x > 1e-4) {
                lit += 1;
            }
            for k in 0..3 {
                let (c, g) = (c[k], g[k]);
                if c.is_finite() {
                    assert!(g.is_finite(), "{surface} {name}[{i}][{k}]: GPU {g}, CPU {c}");
                    let err = (g - c).abs() / c.abs().max(1.0);
                    worst = worst.max(err);
                    assert!(
                        err <= 1e-5,
                        "{surface} {name}[{i}][{k}]: GPU {g} vs CPU {c} (error {err:e}); lights {:?}",
                        lights.iter().map(|l| l.name).collect::<Vec<_>>()
                    );
                }
            }
        }
    }
    // A comparison of black images proves nothing: most points must be lit.
    assert!(lit * 4 >= n, "{surface}: only {lit} of {n} points are lit");
    println!(
        "{surface:>16} × {:<48} n={n}: max error {worst:.2e}, {lit} lit; generate {:.1} ms, GPU first run {:.1} ms, again {:.1} ms, CPU {:.1} ms",
        lights.iter().map(|l| l.name).collect::<Vec<_>>().join("+"),
        gen_time.as_secs_f64() * 1e3,
        gpu_time.as_secs_f64() * 1e3,
        warm_time.as_secs_f64() * 1e3,
        cpu_time.as_secs_f64() * 1e3
    );
    worst
}

#[test]
fn standard_surfaces_match_the_interpreter() {
    for (k, setup) in setups().iter().enumerate() {
        compare("matte", &[], setup, &Options::default(), 2000, 10 + k as u64);
        compare(
            "plastic",
            &[("roughness", P::F(0.2)), ("specularcolor", P::C([1.0, 0.8, 0.6]))],
            setup,
            &Options::default(),
            2000,
            20 + k as u64,
        );
        compare("metal", &[], setup, &Options::default(), 2000, 30 + k as u64);
    }
}

/// The light mask: a module generated with every light, run with some of them masked out, equals the interpreter
/// with only the kept lights in the scene (none, each alone, a pair) — ambient, diffuse and specular included.
#[test]
fn a_masked_light_is_as_if_absent() {
    let setup = &setups()[0];
    let params = [("roughness", P::F(0.2)), ("specularcolor", P::C([1.0, 0.8, 0.6]))];
    for only in [vec![0], vec![1], vec![2], vec![0, 2]] {
        compare_masked("plastic", &params, setup, Some(&only), &Options::default(), 500, 40);
    }
}

#[test]
fn production_shaders_with_studio_spot() {
    let spot = || {
        vec![light(
            "studio_spot",
            vec![
                ("intensity", P::F(4.0)),
                ("from", P::C([0.5, 3.0, 0.0])),
                ("to", P::C([0.0, 0.0, 5.0])),
                ("shapewidth", P::F(1.5)),
                ("shapeheight", P::F(1.2)),
                ("noiseamp", P::F(0.3)),
                ("falloff", P::F(2.0)),
                ("barndoors", P::F(1.0)),
                ("barnleft", P::F(40.0)),
            ],
            [0.0; 3],
        )]
    };
    let mut lights = spot();
    lights.push(light("ambientlight", vec![("intensity", P::F(0.05))], [0.0; 3]));
    compare("plastic", &[], &lights, &Options::default(), 2000, 40);
    for name in ["creature_shell", "parquet_floor"] {
        let typed = &corpus().find(name).expect("production shader").typed;
        let spot_typed = &corpus().find("studio_spot").expect("studio_spot").typed;
        match wgsl::generate(typed, &[spot_typed], &Options::default()) {
            Ok(_) => {
                compare(name, &[], &lights, &Options::default(), 2000, 50);
            }
            Err(items) => {
                println!("{name} does not run on the GPU: {} item(s), first: {}", items.len(), items[0].reason)
            }
        }
    }
    // The light-type selector as a compile-time string.
    let mut omni = spot();
    omni[0].params.retain(|(n, _)| *n != "barndoors");
    compare("matte", &[], &omni, &Options::default().with_string(ShaderRef::Light(0), "lighttype", "omni"), 2000, 60);
}
