//! What the shaders run on: a batch of shading points on a smooth random patch in front of the camera (an 8 × 8
//! pixel grid, so derivatives and filter widths are those of a real surface), a renderer environment that answers
//! every coordinate system and every map with deterministic synthetic values (so shaders with textures, shadow
//! maps and named spaces run instead of being refused), and the lights of the two runs: the same corpus light
//! shaders with different parameter values and different transforms.

use std::sync::Arc;

use interp::{Globals, Grid, Instance, Lanes, Maps, Program, ShadingEnv, TextureOptions, Value};
use shadeops::matrix::{self, IDENTITY};
use shadeops::{M44, V3};

pub const WIDTH: usize = 8;
pub const HEIGHT: usize = 8;
pub const POINTS: usize = WIDTH * HEIGHT;

/// One batch: the globals before the run, the pixel grid, the seeds of `random()` and the object's transform.
pub struct Batch {
    pub globals: Globals,
    pub grid: Grid,
    pub seeds: Vec<u32>,
    pub object_to_current: M44,
    pub surface_to_current: M44,
    /// The patch's centre (lights aim at it).
    pub center: V3,
}

fn add(a: V3, b: V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

fn scale(a: V3, k: f32) -> V3 {
    [a[0] * k, a[1] * k, a[2] * k]
}

fn cross(a: V3, b: V3) -> V3 {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

fn normalize(a: V3) -> V3 {
    let l = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
    if l > 0.0 { scale(a, 1.0 / l) } else { a }
}

fn range(rng: &mut fastrand::Rng, lo: f32, hi: f32) -> f32 {
    lo + (hi - lo) * rng.f32()
}

fn color(rng: &mut fastrand::Rng, lo: f32, hi: f32) -> V3 {
    [range(rng, lo, hi), range(rng, lo, hi), range(rng, lo, hi)]
}

/// A random rigid transform (a rotation of up to `angle` radians about a random axis, then a translation).
fn rigid(rng: &mut fastrand::Rng, angle: f32, offset: V3) -> M44 {
    let axis = [range(rng, -1.0, 1.0), range(rng, -1.0, 1.0), range(rng, -1.0, 1.0)];
    matrix::multiply(&matrix::rotation(range(rng, -angle, angle), axis), &matrix::translation(offset))
}

/// A batch on a random gently curved patch: `P(u, v) = O + a(u−uc)X + b(v−vc)Y + k((u−uc)² + (v−vc)²)Z` in a
/// frame tilted at random from the one facing the camera (`Z = X ^ Y` points back at the eye), with the matching
/// `dPdu`, `dPdv` and `Ng`, a shading normal `N` perturbed at random around `Ng`, random colours and opacities,
/// and `s`, `t` an affine function of `u`, `v`.
pub fn batch(seed: u64) -> Batch {
    let mut rng = fastrand::Rng::with_seed(seed);
    let tilt = rigid(&mut rng, 0.5, [0.0; 3]);
    let x = matrix::transform_vector(&tilt, [1.0, 0.0, 0.0]);
    // v runs down the screen, so `Ng = dPdu ^ dPdv` faces the eye (camera space: x right, y up, z forward).
    let y = matrix::transform_vector(&tilt, [0.0, -1.0, 0.0]);
    let z = cross(x, y);
    let origin = [range(&mut rng, -0.8, 0.8), range(&mut rng, -0.8, 0.8), range(&mut rng, 4.0, 6.0)];
    let (a, b, k) = (range(&mut rng, 1.0, 3.0), range(&mut rng, 1.0, 3.0), range(&mut rng, -0.5, 0.5));
    let du = range(&mut rng, 0.01, 0.05);
    let dv = range(&mut rng, 0.01, 0.05);
    let (u0, v0) = (range(&mut rng, 0.0, 0.6), range(&mut rng, 0.0, 0.6));
    let (uc, vc) = (u0 + du * WIDTH as f32 / 2.0, v0 + dv * HEIGHT as f32 / 2.0);
    let (ss, so, ts, to) =
        (range(&mut rng, 0.5, 2.0), range(&mut rng, 0.0, 1.0), range(&mut rng, 0.5, 2.0), range(&mut rng, 0.0, 1.0));
    let base = color(&mut rng, 0.2, 0.9);
    let mut cols: [Vec<V3>; 8] = Default::default();
    let [p, n, ng, dpdu, dpdv, i, cs, os] = &mut cols;
    let (mut s, mut t, mut u, mut v) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for py in 0..HEIGHT {
        for px in 0..WIDTH {
            let (uu, vv) = (u0 + du * px as f32, v0 + dv * py as f32);
            let (fu, fv) = (uu - uc, vv - vc);
            let pp = add(add(origin, scale(x, a * fu)), add(scale(y, b * fv), scale(z, k * (fu * fu + fv * fv))));
            let tu = add(scale(x, a), scale(z, 2.0 * k * fu));
            let tv = add(scale(y, b), scale(z, 2.0 * k * fv));
            let g = normalize(cross(tu, tv));
            let jitter = [range(&mut rng, -0.2, 0.2), range(&mut rng, -0.2, 0.2), range(&mut rng, -0.2, 0.2)];
            p.push(pp);
            ng.push(g);
            n.push(normalize(add(g, jitter)));
            dpdu.push(tu);
            dpdv.push(tv);
            i.push(pp);
            cs.push(add(base, color(&mut rng, -0.15, 0.15)));
            os.push(color(&mut rng, 0.7, 1.0));
            s.push(uu * ss + so);
            t.push(vv * ts + to);
            u.push(uu);
            v.push(vv);
        }
    }
    let grid = Grid::rectangle(WIDTH, HEIGHT, [du, 0.0, 0.0, dv]);
    let mut g = Globals::new(POINTS);
    for (name, col) in ["P", "N", "Ng", "dPdu", "dPdv", "I", "Cs", "Os"].iter().zip(cols) {
        g.set(name, Value::Triple(Lanes::Varying(col)));
    }
    for (name, col) in [("s", s), ("t", t), ("u", u), ("v", v)] {
        g.set(name, Value::Float(Lanes::Varying(col)));
    }
    g.set("du", Value::Float(Lanes::Varying((0..POINTS).map(|i| grid.du(i)).collect())));
    g.set("dv", Value::Float(Lanes::Varying((0..POINTS).map(|i| grid.dv(i)).collect())));
    g.set("E", Value::triple([0.0; 3]));
    g.set("Ci", Value::triple([0.0; 3]));
    g.set("Oi", Value::triple([1.0; 3]));
    let object_to_current = rigid(&mut rng, 1.0, origin);
    let surface_to_current = rigid(&mut rng, 1.0, add(origin, [0.3, -0.2, 0.1]));
    let seeds = (0..POINTS as u32).map(|i| i.wrapping_mul(2_654_435_761) ^ seed as u32).collect();
    Batch { globals: g, grid, seeds, object_to_current, surface_to_current, center: origin }
}

/// A deterministic hash of a name, for the synthetic spaces and maps.
fn name_hash(name: &str) -> u32 {
    name.bytes().fold(2_166_136_261u32, |h, b| (h ^ u32::from(b)).wrapping_mul(16_777_619))
}

fn unit(h: u32, k: u32) -> f32 {
    let x = (h ^ k.wrapping_mul(0x9E37_79B9)).wrapping_mul(0x85EB_CA6B);
    (x >> 8) as f32 / (1u32 << 24) as f32
}

/// The renderer's answers: every space name is known (a rigid transform derived from the name; "camera" is
/// "current"), every map exists with smooth synthetic content, and `printf` prints nothing.
pub struct TestEnv;

impl ShadingEnv for TestEnv {
    fn space_to_current(&self, name: &str) -> Option<M44> {
        if name == "camera" {
            return Some(IDENTITY);
        }
        let h = name_hash(name);
        let axis = [unit(h, 1) - 0.5, unit(h, 2) - 0.5, unit(h, 3) - 0.5];
        let offset = [unit(h, 4) * 2.0 - 1.0, unit(h, 5) * 2.0 - 1.0, unit(h, 6) * 4.0];
        let m = matrix::multiply(&matrix::rotation(unit(h, 7) * 2.0, axis), &matrix::translation(offset));
        Some(matrix::multiply(&matrix::scaling([1.0 + unit(h, 8); 3]), &m))
    }

    fn maps(&self) -> &dyn Maps {
        self
    }

    fn attribute(&self, _: &str) -> Option<Value> {
        None
    }

    fn option(&self, name: &str) -> Option<Value> {
        match name {
            "Format" => Some(Value::Array(vec![Value::float(640.0), Value::float(480.0), Value::float(1.0)])),
            "Clipping" => Some(Value::Array(vec![Value::float(0.1), Value::float(100.0)])),
            _ => None,
        }
    }

    fn renderer_info(&self, name: &str) -> Option<Value> {
        (name == "renderer").then(|| Value::string("relit"))
    }

    fn print(&self, _: &str) {}
}

impl Maps for TestEnv {
    fn texture(
        &self,
        name: &str,
        channel: u32,
        c: [[f32; 2]; 4],
        _: &TextureOptions,
        out: &mut [f32],
    ) -> Result<(), String> {
        let h = name_hash(name);
        let (s, t) = ((c[0][0] + c[1][0] + c[2][0] + c[3][0]) / 4.0, (c[0][1] + c[1][1] + c[2][1] + c[3][1]) / 4.0);
        for (k, o) in out.iter_mut().enumerate() {
            let k = channel + k as u32;
            *o = 0.5 + 0.45 * (7.3 * s * (1.0 + unit(h, k)) + 5.1 * t + 6.0 * unit(h, k + 10)).sin();
        }
        Ok(())
    }

    fn environment(
        &self,
        name: &str,
        channel: u32,
        d: [V3; 4],
        _: &TextureOptions,
        out: &mut [f32],
    ) -> Result<(), String> {
        let h = name_hash(name);
        let dir = normalize(add(add(d[0], d[1]), add(d[2], d[3])));
        for (k, o) in out.iter_mut().enumerate() {
            let k = channel + k as u32;
            *o = 0.5 + 0.45 * (3.0 * dir[0] + 2.0 * dir[1] * unit(h, k) + dir[2] + 6.0 * unit(h, k + 10)).sin();
        }
        Ok(())
    }

    fn shadow(&self, name: &str, _: u32, p: [V3; 4], _: &TextureOptions) -> Result<f32, String> {
        let h = name_hash(name);
        let c = scale(add(add(p[0], p[1]), add(p[2], p[3])), 0.25);
        Ok((0.5 + 0.7 * (2.1 * c[0] + 1.3 * c[1] + 0.7 * c[2] + 6.0 * unit(h, 1)).sin()).clamp(0.0, 1.0))
    }

    fn texture_info(&self, name: &str, query: &str) -> Option<Value> {
        match query {
            "resolution" => Some(Value::Array(vec![Value::float(256.0), Value::float(256.0)])),
            "channels" => Some(Value::float(3.0)),
            "type" => Some(Value::string(if name.contains("shad") {
                "shadow"
            } else if name.contains("env") || name.contains("refl") {
                "environment"
            } else {
                "texture"
            })),
            "viewingmatrix" | "projectionmatrix" => Some(Value::Matrix(Lanes::Uniform(self.space_to_current(name)?))),
            _ => None,
        }
    }
}

/// The corpus light shaders the surfaces are lit by.
pub struct LightPrograms {
    pub ambient: Arc<Program>,
    pub point: Arc<Program>,
    pub distant: Arc<Program>,
    pub spot: Arc<Program>,
    pub studio: Option<Arc<Program>>,
}

impl LightPrograms {
    /// The standard lights of the corpus, and `studio_spot` when the corpus has it.
    pub fn from_corpus(corpus: &crate::corpus::Corpus) -> LightPrograms {
        let get = |name: &str| corpus.find(name).unwrap_or_else(|| panic!("corpus light `{name}`")).program.clone();
        LightPrograms {
            ambient: get("ambientlight"),
            point: get("pointlight"),
            distant: get("distantlight"),
            spot: get("spotlight"),
            studio: corpus.find("studio_spot").map(|s| s.program.clone()),
        }
    }
}

/// A colour or point output of a run, per point (zeros when the run left it unset).
#[allow(dead_code)] // the specializer and additivity tests read outputs this way, not the soundness test
pub fn triples(g: &Globals, name: &str) -> Vec<[f32; 3]> {
    match g.get(name) {
        Some(Value::Triple(l)) => l.to_varying(g.n),
        _ => vec![[0.0; 3]; g.n],
    }
}

/// `from` around the patch's centre: above and to one side, mostly in front of it but sometimes level with or a
/// little behind it (so some points face away from the light).
fn position_near(rng: &mut fastrand::Rng, center: V3) -> V3 {
    let side = if rng.bool() { 1.0 } else { -1.0 };
    add(center, [side * range(rng, 0.5, 4.0), range(rng, 0.0, 3.0), range(rng, -4.0, 0.5)])
}

fn point(p: V3) -> Value {
    Value::triple(p)
}

/// The lights of one run. `run` 0 and 1 draw different values for every light parameter set here and different
/// light transforms; everything else (the shaders, their order) is the same.
pub fn lights(programs: &LightPrograms, batch: &Batch, seed: u64, run: u64) -> Vec<Instance> {
    let mut rng = fastrand::Rng::with_seed(seed.wrapping_mul(31).wrapping_add(run + 1));
    let c = batch.center;
    let mut out = Vec::new();

    let ambient = Instance::new(programs.ambient.clone(), rigid(&mut rng, 3.0, c))
        .with_param("intensity", Value::float(range(&mut rng, 0.05, 0.4)))
        .with_param("lightcolor", Value::triple(color(&mut rng, 0.5, 1.0)));
    out.push(ambient);

    // A point light placed by its transform (its `from` stays `point "shader" (0, 0, 0)`).
    let at = position_near(&mut rng, c);
    let point_light = Instance::new(programs.point.clone(), rigid(&mut rng, 3.0, at))
        .with_param("intensity", Value::float(range(&mut rng, 5.0, 40.0)))
        .with_param("lightcolor", Value::triple(color(&mut rng, 0.5, 1.0)));
    out.push(point_light);

    // A distant light aimed by its transform: "shader" +z turned at random from the view direction.
    let distant = Instance::new(programs.distant.clone(), rigid(&mut rng, 0.8, [0.0; 3]))
        .with_param("intensity", Value::float(range(&mut rng, 0.5, 1.5)))
        .with_param("lightcolor", Value::triple(color(&mut rng, 0.5, 1.0)));
    out.push(distant);

    // A spotlight aimed by its parameters, with a transform that moves its "shader" space as well.
    let from = position_near(&mut rng, c);
    let to = add(c, [range(&mut rng, -0.5, 0.5), range(&mut rng, -0.5, 0.5), range(&mut rng, -0.5, 0.5)]);
    let spot = Instance::new(programs.spot.clone(), rigid(&mut rng, 3.0, from))
        .with_param("intensity", Value::float(range(&mut rng, 10.0, 40.0)))
        .with_param("lightcolor", Value::triple(color(&mut rng, 0.5, 1.0)))
        .with_param("from", point(from))
        .with_param("to", point(to))
        .with_param("coneangle", Value::float(range(&mut rng, 0.08, 0.4)))
        .with_param("conedeltaangle", Value::float(range(&mut rng, 0.01, 0.06)))
        .with_param("beamdistribution", Value::float(range(&mut rng, 1.0, 4.0)));
    out.push(spot);

    // The production spotlight with most of its controls on: shaping, barn doors, a blocker, a slide, noise,
    // falloff, a shadow map and a category.
    if let Some(studio) = &programs.studio {
        let from = position_near(&mut rng, c);
        let to = add(c, [range(&mut rng, -0.3, 0.3), range(&mut rng, -0.3, 0.3), 0.0]);
        let studio = Instance::new(studio.clone(), rigid(&mut rng, 3.0, from))
            .with_param("lighttype", Value::string(if run == 0 { "spot" } else { "omni" }))
            .with_param("intensity", Value::float(range(&mut rng, 5.0, 30.0)))
            .with_param("lightcolor", Value::triple(color(&mut rng, 0.5, 1.0)))
            .with_param("from", point(from))
            .with_param("to", point(to))
            .with_param("shapewidth", Value::float(range(&mut rng, 0.2, 0.8)))
            .with_param("shapeheight", Value::float(range(&mut rng, 0.2, 0.8)))
            .with_param("widthedge", Value::float(range(&mut rng, 0.05, 0.3)))
            .with_param("heightedge", Value::float(range(&mut rng, 0.05, 0.3)))
            .with_param("roundness", Value::float(range(&mut rng, 0.3, 1.0)))
            .with_param("beamdistribution", Value::float(range(&mut rng, 0.0, 2.0)))
            .with_param("falloff", Value::float(range(&mut rng, 0.0, 2.0)))
            .with_param("falloffdist", Value::float(range(&mut rng, 2.0, 6.0)))
            .with_param("barndoors", Value::float(run as f32))
            .with_param("barnleft", Value::float(range(&mut rng, 10.0, 40.0)))
            .with_param("blocker1coords", Value::string("blocker1"))
            .with_param("blocker1width", Value::float(range(&mut rng, 0.2, 2.0)))
            .with_param("slidename", Value::string(if run == 0 { "gel_a.tex" } else { "gel_b.tex" }))
            .with_param("noiseamp", Value::float(range(&mut rng, 0.0, 0.5)))
            .with_param("shadowname", Value::string("key.shad"))
            .with_param("shadowblur", Value::float(range(&mut rng, 0.0, 0.05)))
            .with_param("__category", Value::string(if run == 0 { "key,specular" } else { "rim" }));
        out.push(studio);
    }
    out
}
