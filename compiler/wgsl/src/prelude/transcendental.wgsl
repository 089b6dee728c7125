// ---- RSL prelude: exp, log, the trigonometric functions and their inverses, built from +, -, *, / and sqrt -------
// The CPU (runtime/shadeops/src/math.rs) calls the platform's libm, within an ulp. GPU built-ins are far looser:
// Vulkan allows `exp` 3 + 2|x| ulp and leaves `asin`/`acos`/`atan` to `atan2`'s 4096 ulp, and lavapipe measured
// asin/acos 4e-4, atan 2e-5 relative — enough for a barn door's `degrees(atan(x))` feeding a 1.5° smoothstep, or
// Oren–Nayar's `acos`, to move a pixel by 1e-4. These use only operations Vulkan rounds correctly (lavapipe
// does) and stay within 1–3 ulp of libm for normal arguments, pow included (math.wgsl; measured on lavapipe by
// `runtime/gpu/tests/prelude_accuracy.rs`).
// Subnormal arguments may be flushed to zero by a GPU's `frexp`; sin/cos/tan reduce exactly only for
// |x| < 65536 and fall back to the built-ins beyond (where one f32 ulp of x is already a hundredth of a turn).

const RSL_LN2_HI: f32 = 0.693145751953125f; // 16 significant bits: k * hi is exact for |k| < 256
const RSL_LN2_LO: f32 = 1.4286068e-6f;
const RSL_PIO2_HI: f32 = 1.5707964f;
const RSL_PIO2_LO: f32 = -4.371139e-8f;
const RSL_PIO4_HI: f32 = 0.7853982f;
const RSL_PIO4_LO: f32 = -2.1855694e-8f;
const RSL_PI_HI: f32 = 3.1415927f;
const RSL_PI_LO: f32 = -8.742278e-8f;

// x, hidden from the driver's algebra: Mesa's NIR rewrites `(a + b) - a` to `b` on operations SPIR-V does not mark
// exact (naga marks none), which zeroes every rounding-error term below. An OR with a word the compiler cannot
// know (`rsl_n`, the point count, is never 2^32 - 1) keeps x as computed. Kernels set `rsl_n` first.
fn rsl_opaque(x: f32) -> f32 {
    return bitcast<f32>(bitcast<u32>(x) | u32(rsl_n == 0xffffffffu));
}

// a · b = p + e exactly (Dekker: Veltkamp's split at 12 bits), for |a|, |b| below 8e34. Needs products and
// sums rounded one by one (no contraction into fma), as naga emits them and lavapipe runs them.
fn rsl_split(a: f32) -> vec2f {
    let c = rsl_opaque(4097.0f * a);
    let h = c - (c - a);
    return vec2f(h, a - h);
}
fn rsl_two_prod(a: f32, b: f32) -> vec2f {
    let p = a * b;
    let x = rsl_split(a);
    let y = rsl_split(b);
    return vec2f(p, ((x.x * y.x - p) + x.x * y.y + x.y * y.x) + x.y * y.y);
}

fn rsl_sign_bit(x: f32) -> bool {
    return (bitcast<u32>(x) & 0x80000000u) != 0u;
}

// x · 2^n for any n in -300..300 (`ldexp` alone overflows its exponent argument's range on some drivers).
fn rsl_scale2(x: f32, n: i32) -> f32 {
    let h = n / 2;
    return ldexp(ldexp(x, h), n - h);
}

// e^r for |r| <= ln 2 / 2: the Taylor series to r^7 (truncation below 6e-9 relative).
fn rsl_exp_reduced(r: f32) -> f32 {
    let p = r * (1.0f / 2.0f + r * (1.0f / 6.0f + r * (1.0f / 24.0f + r * (1.0f / 120.0f
        + r * (1.0f / 720.0f + r * (1.0f / 5040.0f))))));
    return 1.0f + (r + r * p);
}

fn rsl_exp(x: f32) -> f32 {
    if (rsl_isnan(x)) {
        return x;
    }
    if (x > 89.0f) {
        return rsl_inf();
    }
    if (x < -104.0f) {
        return 0.0f;
    }
    let k = round(x * 1.442695f);
    let r = (x - k * RSL_LN2_HI) - k * RSL_LN2_LO;
    return rsl_scale2(rsl_exp_reduced(r), i32(k));
}

// 2^x: the integer part exactly, then e^(f ln 2) for the fraction f in [-1/2, 1/2].
fn rsl_exp2(x: f32) -> f32 {
    if (rsl_isnan(x)) {
        return x;
    }
    if (x > 129.0f) {
        return rsl_inf();
    }
    if (x < -150.0f) {
        return 0.0f;
    }
    let k = round(x);
    return rsl_scale2(rsl_exp_reduced((x - k) * 0.6931472f), i32(k));
}

// (e, ln m) with x = m · 2^e and m in [√½, √2), for a finite x > 0: ln m = 2 atanh(s), s = (m - 1) / (m + 1),
// |s| <= 0.172, the series to s^11 (truncation below 2e-11 relative).
fn rsl_log_parts(x: f32) -> vec2f {
    let me = rsl_mantissa(x);
    let m = me.x;
    let s = (m - 1.0f) / (m + 1.0f);
    let s2 = s * s;
    let series = s2 * (1.0f / 3.0f + s2 * (1.0f / 5.0f + s2 * (1.0f / 7.0f + s2 * (1.0f / 9.0f + s2 * (1.0f / 11.0f)))));
    return vec2f(me.y, 2.0f * s + 2.0f * s * series);
}

// (m, e) with x = m · 2^e and m in [√½, √2), for a finite x > 0.
fn rsl_mantissa(x: f32) -> vec2f {
    let fr = frexp(x);
    if (fr.fract < 0.70710677f) {
        return vec2f(fr.fract * 2.0f, f32(fr.exp) - 1.0f);
    }
    return vec2f(fr.fract, f32(fr.exp));
}

// log's special values as libm's: NaN below 0, -inf at ±0, +inf at +inf.
fn rsl_log_special(x: f32) -> vec2f {
    if (rsl_isnan(x) || x < 0.0f) {
        return vec2f(1.0f, rsl_nan());
    }
    if (x == 0.0f) {
        return vec2f(1.0f, -rsl_inf());
    }
    if (rsl_isinf(x)) {
        return vec2f(1.0f, x);
    }
    return vec2f(0.0f, 0.0f);
}

fn rsl_log(x: f32) -> f32 {
    let sp = rsl_log_special(x);
    if (sp.x != 0.0f) {
        return sp.y;
    }
    let p = rsl_log_parts(x);
    return p.x * RSL_LN2_HI + (p.y + p.x * RSL_LN2_LO);
}

fn rsl_log2(x: f32) -> f32 {
    let sp = rsl_log_special(x);
    if (sp.x != 0.0f) {
        return sp.y;
    }
    let p = rsl_log_parts(x);
    return p.x + p.y * 1.442695f;
}

fn rsl_log_base(x: f32, b: f32) -> f32 {
    return rsl_log(x) / rsl_log(b);
}

// sin and cos of r in [-π/4, π/4]: Taylor series to r^11 and r^12 (truncation below 1e-11).
fn rsl_sin_reduced(r: f32) -> f32 {
    let r2 = r * r;
    let p = r2 * (-1.0f / 6.0f + r2 * (1.0f / 120.0f + r2 * (-1.0f / 5040.0f + r2 * (1.0f / 362880.0f
        + r2 * (-1.0f / 39916800.0f)))));
    return r + r * p;
}
fn rsl_cos_reduced(r: f32) -> f32 {
    let r2 = r * r;
    let p = r2 * r2 * (1.0f / 24.0f + r2 * (-1.0f / 720.0f + r2 * (1.0f / 40320.0f + r2 * (-1.0f / 3628800.0f
        + r2 * (1.0f / 479001600.0f)))));
    return (1.0f - 0.5f * r2) + p;
}

// x = k π/2 + r, |r| <= π/4 (slightly more from rounding k), for finite |x| < 65536: π/2 in five parts of at most
// 8 significant bits (the last rounded; together within 1e-19), so each k · part is exact and the first
// subtractions are exact too.
// Returns (r, k mod 4).
fn rsl_reduce_pio2(x: f32) -> vec2f {
    let k = round(x * 0.63661975f);
    let r = ((((x - k * 1.5703125f) - k * 4.825592e-4f) - k * 1.2665987e-6f) - k * 9.895302e-10f) - k * 2.563344e-12f;
    return vec2f(r, f32(i32(k) & 3));
}

fn rsl_sin(x: f32) -> f32 {
    if (!rsl_isfinite(x)) {
        return rsl_nan();
    }
    // x itself below 2e-4 (x³/3 is under half an ulp), which also keeps the sign of -0.
    if (abs(x) < 2.0e-4f) {
        return x;
    }
    if (abs(x) >= 65536.0f) {
        return sin(x);
    }
    let rq = rsl_reduce_pio2(x);
    let q = u32(rq.y);
    var v: f32;
    if (q == 0u) {
        v = rsl_sin_reduced(rq.x);
    } else if (q == 1u) {
        v = rsl_cos_reduced(rq.x);
    } else if (q == 2u) {
        v = -rsl_sin_reduced(rq.x);
    } else {
        v = -rsl_cos_reduced(rq.x);
    }
    return v;
}

fn rsl_cos(x: f32) -> f32 {
    if (!rsl_isfinite(x)) {
        return rsl_nan();
    }
    if (abs(x) >= 65536.0f) {
        return cos(x);
    }
    let rq = rsl_reduce_pio2(x);
    let q = u32(rq.y);
    var v: f32;
    if (q == 0u) {
        v = rsl_cos_reduced(rq.x);
    } else if (q == 1u) {
        v = -rsl_sin_reduced(rq.x);
    } else if (q == 2u) {
        v = -rsl_cos_reduced(rq.x);
    } else {
        v = rsl_sin_reduced(rq.x);
    }
    return v;
}

fn rsl_tan(x: f32) -> f32 {
    if (!rsl_isfinite(x)) {
        return rsl_nan();
    }
    // x itself below 2e-4 (x³/3 is under half an ulp), which also keeps the sign of -0.
    if (abs(x) < 2.0e-4f) {
        return x;
    }
    if (abs(x) >= 65536.0f) {
        return tan(x);
    }
    let rq = rsl_reduce_pio2(x);
    let s = rsl_sin_reduced(rq.x);
    let c = rsl_cos_reduced(rq.x);
    if ((u32(rq.y) & 1u) == 0u) {
        return s / c;
    }
    return -c / s;
}

// atan of t in [0, 1]: above tan(π/8), π/4 + atan((t - 1) / (t + 1)); the series to u^23 on |u| <= tan(π/8)
// (truncation below 3e-11 relative). The constants' low parts are added first, kept from the driver's
// reassociation (`rsl_opaque`: lavapipe folded hi + lo into one constant, an ulp off in a fifth of the cases):
// runtime/texture/src/arc.rs computes these the same way on the CPU for lat-long coordinates, bit for bit.
fn rsl_atan_unit(t: f32) -> f32 {
    var u = t;
    let shifted = t > 0.41421357f;
    if (shifted) {
        u = (t - 1.0f) / (t + 1.0f);
    }
    let u2 = u * u;
    var p = -1.0f / 23.0f;
    p = 1.0f / 21.0f + u2 * p;
    p = -1.0f / 19.0f + u2 * p;
    p = 1.0f / 17.0f + u2 * p;
    p = -1.0f / 15.0f + u2 * p;
    p = 1.0f / 13.0f + u2 * p;
    p = -1.0f / 11.0f + u2 * p;
    p = 1.0f / 9.0f + u2 * p;
    p = -1.0f / 7.0f + u2 * p;
    p = 1.0f / 5.0f + u2 * p;
    p = -1.0f / 3.0f + u2 * p;
    let a = u + u * (u2 * p);
    if (shifted) {
        return RSL_PIO4_HI + rsl_opaque(a + RSL_PIO4_LO);
    }
    return a;
}

// atan of a ≥ 0 (+inf included).
fn rsl_atan_pos(a: f32) -> f32 {
    if (a > 1.0f) {
        return RSL_PIO2_HI - rsl_opaque(rsl_atan_unit(1.0f / a) - RSL_PIO2_LO);
    }
    return rsl_atan_unit(a);
}

fn rsl_atan(x: f32) -> f32 {
    if (rsl_isnan(x)) {
        return x;
    }
    let r = rsl_atan_pos(abs(x));
    return select(r, -r, rsl_sign_bit(x));
}

// C's atan2, special cases included (signed zeros, infinities).
fn rsl_atan2(y: f32, x: f32) -> f32 {
    if (rsl_isnan(x) || rsl_isnan(y)) {
        return rsl_nan();
    }
    let ay = abs(y);
    let ax = abs(x);
    let negx = rsl_sign_bit(x);
    var r: f32;
    if (ay == 0.0f) {
        r = select(0.0f, RSL_PI_HI, negx);
    } else if (rsl_isinf(ay) && rsl_isinf(ax)) {
        r = select(RSL_PIO4_HI, 3.0f * RSL_PIO4_HI, negx);
    } else if (rsl_isinf(ay) || ax == 0.0f) {
        r = RSL_PIO2_HI;
    } else if (rsl_isinf(ax)) {
        r = select(0.0f, RSL_PI_HI, negx);
    } else {
        var a: f32;
        if (ay > ax) {
            a = RSL_PIO2_HI - rsl_opaque(rsl_atan_unit(ax / ay) - RSL_PIO2_LO);
        } else {
            a = rsl_atan_unit(ay / ax);
        }
        if (negx) {
            a = RSL_PI_HI - rsl_opaque(a - RSL_PI_LO);
        }
        r = a;
    }
    return select(r, -r, rsl_sign_bit(y));
}

// asin and acos through atan2 with √(1 - x²) as (1 - x)(1 + x), exact enough near ±1.
fn rsl_asin(x: f32) -> f32 {
    if (rsl_isnan(x) || abs(x) > 1.0f) {
        return rsl_nan();
    }
    return rsl_atan2(x, sqrt((1.0f - x) * (1.0f + x)));
}

fn rsl_acos(x: f32) -> f32 {
    if (rsl_isnan(x) || abs(x) > 1.0f) {
        return rsl_nan();
    }
    return rsl_atan2(sqrt((1.0f - x) * (1.0f + x)), x);
}
