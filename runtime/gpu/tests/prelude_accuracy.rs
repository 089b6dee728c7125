//! The WGSL prelude's transcendental functions against the CPU's (`runtime/shadeops`, the platform libm) on
//! the GPU, argument by argument: within a few ulp for normal results, and libm's special values (NaN, signed
//! zeros and infinities) exactly. GPU built-ins are much looser (lavapipe's `asin`/`acos` were 4e-4 off), and
//! a shader that amplifies the difference (a smoothstep over a degree of `atan`) moved pixels by 1e-4; this is
//! what keeps the re-render on the GPU within 1e-5 of the CPU. Without an adapter the test prints why and passes.

mod common;

use common::context;
use gpu::GpuContext;

/// A function under test: its WGSL call on `a` (and `b`), the CPU reference, and the ulp it may be off.
struct Case {
    name: &'static str,
    wgsl: &'static str,
    cpu: fn(f32, f32) -> f32,
    max_ulp: u32,
    args: Vec<(f32, f32)>,
}

/// Runs `call` (an expression of `a` and `b`) over every argument pair in one dispatch.
fn run_on_gpu(ctx: &GpuContext, call: &str, args: &[(f32, f32)]) -> Vec<f32> {
    let src = common::kernel_source(&format!(
        "    let a = rsl_in[2u * i];\n    let b = rsl_in[2u * i + 1u];\n    rsl_out[i] = {call};\n"
    ));
    let input: Vec<f32> = args.iter().flat_map(|&(a, b)| [a, b]).collect();
    common::run(ctx, &src, &input, None, args.len())
}

/// The distance in ulp between two finite floats (through the ordered integer line, across zero).
fn ulps(a: f32, b: f32) -> u64 {
    let key = |x: f32| {
        let bits = x.to_bits() as i64;
        if bits < 0x8000_0000 { bits } else { 0x8000_0000 - bits }
    };
    (key(a) - key(b)).unsigned_abs()
}

/// Why `gpu` does not stand for `cpu`, if it does not.
fn mismatch(gpu: f32, cpu: f32, max_ulp: u32) -> Option<String> {
    if cpu.is_nan() {
        return (!gpu.is_nan()).then(|| "NaN expected".to_string());
    }
    if cpu.is_infinite() || cpu == 0.0 {
        return (gpu.to_bits() != cpu.to_bits()).then(|| "special value expected exactly".to_string());
    }
    if !gpu.is_finite() {
        return Some("not finite".into());
    }
    // Subnormal results: compare absolutely (a GPU may flush them).
    if cpu.abs() < f32::MIN_POSITIVE {
        return ((gpu - cpu).abs() > f32::MIN_POSITIVE).then(|| "subnormal result too far".to_string());
    }
    let d = ulps(gpu, cpu);
    (d > max_ulp as u64).then(|| format!("{d} ulp"))
}

fn specials() -> Vec<f32> {
    vec![0.0, -0.0, 1.0, -1.0, f32::INFINITY, f32::NEG_INFINITY, f32::NAN, f32::MAX, -f32::MAX, f32::MIN_POSITIVE]
}

/// `n` values log-uniform in magnitude between `lo` and `hi`, both signs.
fn log_spread(rng: &mut fastrand::Rng, n: usize, lo: f32, hi: f32) -> Vec<f32> {
    let (l, h) = (lo.ln(), hi.ln());
    (0..n).map(|_| (l + (h - l) * rng.f32()).exp() * if rng.bool() { 1.0 } else { -1.0 }).collect()
}

fn uniform(rng: &mut fastrand::Rng, n: usize, lo: f32, hi: f32) -> Vec<f32> {
    (0..n).map(|_| lo + (hi - lo) * rng.f32()).collect()
}

fn unary(values: Vec<f32>) -> Vec<(f32, f32)> {
    values.into_iter().map(|a| (a, 0.0)).collect()
}

fn cases() -> Vec<Case> {
    let mut rng = fastrand::Rng::with_seed(11);
    let r = &mut rng;
    let n = 20_000;
    let angles = || -> Vec<f32> {
        let mut rng = fastrand::Rng::with_seed(12);
        let mut v = uniform(&mut rng, n, -10.0, 10.0);
        v.extend(log_spread(&mut rng, n, 1e-30, 60_000.0));
        // Near the multiples of π/2, where the reduction cancels.
        v.extend((1..2000).map(|k| k as f32 * std::f32::consts::FRAC_PI_2));
        v.extend((1..2000).map(|k| -(k as f32) * std::f32::consts::PI));
        // Reduced exactly below 65536 only (see prelude/transcendental.wgsl; `huge_angles_stay_in_range`).
        v.extend(specials().into_iter().filter(|x| !(x.abs() >= 65536.0 && x.is_finite())));
        v
    };
    let unit = |rng: &mut fastrand::Rng| -> Vec<f32> {
        let mut v = uniform(rng, n, -1.0, 1.0);
        // Near ±1 (acos' steep end: Oren–Nayar's θ) and near 0.
        v.extend(log_spread(rng, n, 1e-8, 1.0).iter().map(|d| d.signum() * (1.0 - d.abs())));
        v.extend(log_spread(rng, n / 4, 1e-30, 1e-2));
        v.extend([1.5, -1.5]);
        v.extend(specials());
        v
    };
    let mut atan2_args = Vec::new();
    for _ in 0..n {
        let m = log_spread(r, 2, 1e-20, 1e20);
        atan2_args.push((m[0], m[1]));
    }
    for &y in &specials() {
        for &x in &specials() {
            atan2_args.push((y, x));
        }
    }
    let mut pow_args = Vec::new();
    for _ in 0..n {
        // Specular lobes (cosines near 1 to large exponents), and general magnitudes.
        pow_args.push((1.0 - 0.2 * r.f32(), 1.0 + 1000.0 * r.f32()));
        pow_args.push((log_spread(r, 1, 1e-10, 1e10)[0].abs(), -40.0 + 80.0 * r.f32()));
    }
    pow_args.extend([(0.0, 2.0), (-0.0, 3.0), (-2.0, 3.0), (-2.0, 0.5), (0.0, -1.0), (f32::NAN, 0.0)]);
    let mut exp_args = uniform(r, n, -103.0, 88.7);
    exp_args.extend(log_spread(r, n, 1e-30, 1e-2));
    exp_args.extend(specials());
    let mut log_args = log_spread(r, n, 1e-37, 3e38).iter().map(|x| x.abs()).collect::<Vec<_>>();
    log_args.extend(log_spread(r, n, 1e-7, 1e-2).iter().map(|d| 1.0 + d));
    log_args.extend([-1.0, 0.5]);
    log_args.extend(specials());
    let mut atan_args = log_spread(r, n, 1e-30, 1e30);
    atan_args.extend(uniform(r, n, -3.0, 3.0));
    atan_args.extend(specials());
    vec![
        Case { name: "sin", wgsl: "rsl_sin(a)", cpu: |a, _| shadeops::math::sin(a), max_ulp: 2, args: unary(angles()) },
        Case { name: "cos", wgsl: "rsl_cos(a)", cpu: |a, _| shadeops::math::cos(a), max_ulp: 2, args: unary(angles()) },
        Case { name: "tan", wgsl: "rsl_tan(a)", cpu: |a, _| shadeops::math::tan(a), max_ulp: 3, args: unary(angles()) },
        Case {
            name: "asin",
            wgsl: "rsl_asin(a)",
            cpu: |a, _| shadeops::math::asin(a),
            max_ulp: 3,
            args: unary(unit(r)),
        },
        Case {
            name: "acos",
            wgsl: "rsl_acos(a)",
            cpu: |a, _| shadeops::math::acos(a),
            max_ulp: 3,
            args: unary(unit(r)),
        },
        Case {
            name: "atan",
            wgsl: "rsl_atan(a)",
            cpu: |a, _| shadeops::math::atan(a),
            max_ulp: 2,
            args: unary(atan_args),
        },
        Case { name: "atan2", wgsl: "rsl_atan2(a, b)", cpu: shadeops::math::atan2, max_ulp: 3, args: atan2_args },
        Case { name: "exp", wgsl: "rsl_exp(a)", cpu: |a, _| shadeops::math::exp(a), max_ulp: 2, args: unary(exp_args) },
        Case { name: "log", wgsl: "rsl_log(a)", cpu: |a, _| shadeops::math::log(a), max_ulp: 2, args: unary(log_args) },
        Case { name: "pow", wgsl: "rsl_pow(a, b)", cpu: shadeops::math::pow, max_ulp: 4, args: pow_args },
    ]
}

#[test]
fn transcendental_functions_match_the_cpu() {
    let Some(ctx) = context() else { return };
    let mut failures = Vec::new();
    for case in cases() {
        let got = run_on_gpu(ctx, case.wgsl, &case.args);
        let mut worst = 0u64;
        let mut bad = 0usize;
        for (&(a, b), &g) in case.args.iter().zip(&got) {
            let c = (case.cpu)(a, b);
            if c.is_finite() && c.abs() >= f32::MIN_POSITIVE && g.is_finite() {
                worst = worst.max(ulps(g, c));
            }
            if let Some(why) = mismatch(g, c, case.max_ulp) {
                if bad < 5 {
                    failures.push(format!("{}({a:e}, {b:e}): GPU {g:e}, CPU {c:e}: {why}", case.name));
                }
                bad += 1;
            }
        }
        println!(
            "{:>6}: {} arguments, worst {worst} ulp (allowed {}), {bad} off",
            case.name,
            case.args.len(),
            case.max_ulp
        );
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Beyond |x| = 65536 sin/cos fall back to the GPU's built-ins (an f32 ulp of x is then 1/100 of a turn and
/// more): not libm's value, but finite and in [-1, 1].
#[test]
fn huge_angles_stay_in_range() {
    let Some(ctx) = context() else { return };
    let mut rng = fastrand::Rng::with_seed(13);
    let mut args = unary(log_spread(&mut rng, 2000, 65536.0, f32::MAX));
    args.extend([(f32::MAX, 0.0), (-f32::MAX, 0.0)]);
    for call in ["rsl_sin(a)", "rsl_cos(a)"] {
        let got = run_on_gpu(ctx, call, &args);
        for (&(a, _), &g) in args.iter().zip(&got) {
            assert!(g.is_finite() && g.abs() <= 1.0, "{call} at {a:e}: {g:e}");
        }
    }
}
