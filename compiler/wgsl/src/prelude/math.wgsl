// ---- RSL prelude: math (ports of runtime/shadeops/src/math.rs, same operations in the same order) ----------------

const RSL_PI: f32 = 3.1415927f;
// bitcast is no constant expression in naga: NaN and infinity come from functions.
fn rsl_nan() -> f32 {
    return bitcast<f32>(0x7fc00000u);
}
fn rsl_inf() -> f32 {
    return bitcast<f32>(0x7f800000u);
}

// NaN and infinity tests on the bits: optimizers may fold `x != x`.
fn rsl_isnan(x: f32) -> bool {
    return (bitcast<u32>(x) & 0x7fffffffu) > 0x7f800000u;
}
fn rsl_isinf(x: f32) -> bool {
    return (bitcast<u32>(x) & 0x7fffffffu) == 0x7f800000u;
}
fn rsl_isfinite(x: f32) -> bool {
    return (bitcast<u32>(x) & 0x7fffffffu) < 0x7f800000u;
}
// f32::is_normal: neither zero, subnormal, infinite nor NaN.
fn rsl_isnormal(x: f32) -> bool {
    let b = bitcast<u32>(x) & 0x7fffffffu;
    return b >= 0x00800000u && b < 0x7f800000u;
}
fn rsl_bool(b: bool) -> f32 {
    return select(0.0f, 1.0f, b);
}

fn rsl_radians(d: f32) -> f32 {
    return d * (RSL_PI / 180.0f);
}
fn rsl_degrees(r: f32) -> f32 {
    return r * (180.0f / RSL_PI);
}

// C's pow: pow(x, 0) = 1 and pow(1, y) = 1 even for NaN; negative x needs an integer y.
fn rsl_pow(x: f32, y: f32) -> f32 {
    if (y == 0.0f || x == 1.0f) {
        return 1.0f;
    }
    if (rsl_isnan(x) || rsl_isnan(y)) {
        return rsl_nan();
    }
    let ax = abs(x);
    let y_int = floor(y) == y;
    let y_odd = y_int && abs(y) < 16777216.0f && (i32(abs(y)) & 1) == 1;
    if (rsl_isinf(y)) {
        if (ax == 1.0f) {
            return 1.0f;
        }
        return select(0.0f, rsl_inf(), (ax > 1.0f) == (y > 0.0f));
    }
    if (x == 0.0f) {
        let r = select(0.0f, rsl_inf(), y < 0.0f);
        // -0 to an odd integer power keeps the sign.
        return select(r, -r, y_odd && bitcast<u32>(x) == 0x80000000u);
    }
    if (x < 0.0f && !y_int) {
        return rsl_nan();
    }
    if (rsl_isinf(ax)) {
        let r = select(0.0f, rsl_inf(), y > 0.0f);
        return select(r, -r, x < 0.0f && y_odd);
    }
    let r = rsl_pow_pos(ax, y);
    return select(r, -r, x < 0.0f && y_odd);
}

// ax^y for a finite ax > 0, within a few ulp of libm's powf for any y. `exp2(y * log2(ax))` in f32 is not
// enough: y multiplies the error of log2 (a specular exponent of 1e4 made it 4e-4, and even an exact-to-an-ulp
// log2 is 100 ulp off at y = 500). So log2(ax) = e + log2(m), m ∈ [√½, √2), is carried as a double-f32
// (hi + lo, about 40 bits): ln m = 2 atanh(s) with s = (m - 1) / (m + 1) and its rounding error, the series
// tail in f32, the product by 1/ln 2 with its error. y times it keeps the products' errors, and the integer
// parts come out before anything is added, so the fraction left for exp2 is exact to ~2^-32. The products'
// errors come from Dekker's split (`rsl_two_prod`), not `fma`: WGSL's `fma` may be unfused (lavapipe's is).
fn rsl_pow_pos(ax: f32, y: f32) -> f32 {
    let me = rsl_mantissa(ax);
    let m = me.x;
    let e = me.y;
    // s = (m - 1) / (m + 1) + ds: m - 1 is exact, m + 1 = den + dden exactly.
    let num = m - 1.0f;
    let den = rsl_opaque(m + 1.0f);
    let dden = m - (den - 1.0f); // den - 1 is exact (Sterbenz), so is this
    let s = num / den;
    let sd = rsl_two_prod(s, den);
    let ds = (((num - sd.x) - sd.y) - s * dden) / den;
    let s2 = s * s;
    let tail = s * s2 * (2.0f / 3.0f + s2 * (2.0f / 5.0f + s2 * (2.0f / 7.0f + s2 * (2.0f / 9.0f + s2 * (2.0f / 11.0f)))));
    // ln m = 2 s + (2 ds + tail), renormalized.
    let l0 = 2.0f * s;
    let l1 = 2.0f * ds + tail;
    let lh = rsl_opaque(l0 + l1);
    let ll = l1 - (lh - l0);
    // log2 m = (lh + ll) (1/ln 2 as hi + lo).
    let pc = rsl_two_prod(lh, 1.442695f);
    let ph = pc.x;
    let pl = pc.y + (lh * 1.9259630e-8f + ll * 1.442695f);
    // t = y e + y ph + y pl, each product with its error; integer parts first.
    let t1 = rsl_two_prod(y, e);
    let t2 = rsl_two_prod(y, ph);
    let q1 = t1.x;
    let q2 = t2.x;
    if (q1 + q2 > 300.0f) {
        return rsl_inf();
    }
    if (q1 + q2 < -300.0f) {
        return 0.0f;
    }
    let err = t1.y + t2.y + y * pl;
    let n1 = round(q1);
    let n2 = round(q2);
    let f0 = ((q1 - n1) + (q2 - n2)) + err;
    let n3 = round(f0);
    let n = i32(n1) + i32(n2) + i32(n3);
    return rsl_scale2(rsl_exp_reduced((f0 - n3) * 0.6931472f), n);
}

fn rsl_inversesqrt(x: f32) -> f32 {
    return 1.0f / sqrt(x);
}

// RenderMan's floored mod: a - b * floor(a / b).
fn rsl_mod(a: f32, b: f32) -> f32 {
    return a - b * floor(a / b);
}

fn rsl_sign(x: f32) -> f32 {
    if (x > 0.0f) {
        return 1.0f;
    }
    if (x < 0.0f) {
        return -1.0f;
    }
    if (x == 0.0f) {
        return 0.0f;
    }
    return x;
}

// Halves away from zero (C's round), not WGSL's halves-to-even.
fn rsl_round(x: f32) -> f32 {
    let t = trunc(x);
    if (abs(x - t) >= 0.5f) {
        return t + rsl_sign(x);
    }
    return t;
}

fn rsl_min(a: f32, b: f32) -> f32 {
    if (rsl_isnan(a) || rsl_isnan(b)) {
        return rsl_nan();
    }
    return select(a, b, b < a);
}
fn rsl_max(a: f32, b: f32) -> f32 {
    if (rsl_isnan(a) || rsl_isnan(b)) {
        return rsl_nan();
    }
    return select(a, b, b > a);
}
fn rsl_min3(a: vec3f, b: vec3f) -> vec3f {
    return vec3f(rsl_min(a.x, b.x), rsl_min(a.y, b.y), rsl_min(a.z, b.z));
}
fn rsl_max3(a: vec3f, b: vec3f) -> vec3f {
    return vec3f(rsl_max(a.x, b.x), rsl_max(a.y, b.y), rsl_max(a.z, b.z));
}
fn rsl_clamp(a: f32, lo: f32, hi: f32) -> f32 {
    return rsl_min(rsl_max(a, lo), hi);
}
fn rsl_clamp3(a: vec3f, lo: vec3f, hi: vec3f) -> vec3f {
    return vec3f(rsl_clamp(a.x, lo.x, hi.x), rsl_clamp(a.y, lo.y, hi.y), rsl_clamp(a.z, lo.z, hi.z));
}
fn rsl_mix(x: f32, y: f32, a: f32) -> f32 {
    return x * (1.0f - a) + y * a;
}
fn rsl_mix3(x: vec3f, y: vec3f, a: f32) -> vec3f {
    return vec3f(rsl_mix(x.x, y.x, a), rsl_mix(x.y, y.y, a), rsl_mix(x.z, y.z, a));
}
fn rsl_mix3c(x: vec3f, y: vec3f, a: vec3f) -> vec3f {
    return vec3f(rsl_mix(x.x, y.x, a.x), rsl_mix(x.y, y.y, a.y), rsl_mix(x.z, y.z, a.z));
}

fn rsl_step(edge: f32, x: f32) -> f32 {
    if (rsl_isnan(edge) || rsl_isnan(x)) {
        return rsl_nan();
    }
    return select(1.0f, 0.0f, x < edge);
}

fn rsl_smoothstep(lo: f32, hi: f32, x: f32) -> f32 {
    if (rsl_isnan(lo) || rsl_isnan(hi) || rsl_isnan(x)) {
        return rsl_nan();
    }
    if (x < lo) {
        return 0.0f;
    }
    if (x >= hi) {
        return 1.0f;
    }
    let t = (x - lo) / (hi - lo);
    return t * t * (3.0f - 2.0f * t);
}

// The box-filtered step over [min(s0, s1), max(s0, s1)].
fn rsl_filterstep(edge: f32, s0: f32, s1: f32) -> f32 {
    if (rsl_isnan(edge) || rsl_isnan(s0) || rsl_isnan(s1)) {
        return rsl_nan();
    }
    let lo = select(s1, s0, s0 <= s1);
    let hi = select(s0, s1, s0 <= s1);
    let width = hi - lo;
    if (width == 0.0f) {
        return rsl_step(edge, s0);
    }
    if (rsl_isinf(width)) {
        if (rsl_isinf(edge)) {
            return rsl_step(edge, 0.0f);
        }
        return 0.5f;
    }
    return rsl_clamp((hi - edge) / width, 0.0f, 1.0f);
}
fn rsl_filterstep_width(edge: f32, s: f32, width: f32) -> f32 {
    let half = 0.5f * abs(width);
    return rsl_filterstep(edge, s - half, s + half);
}

// Abramowitz & Stegun 7.1.26, as shadeops.
fn rsl_erf(x: f32) -> f32 {
    if (rsl_isnan(x) || x == 0.0f) {
        return x;
    }
    let a = abs(x);
    let t = 1.0f / (1.0f + 0.3275911f * a);
    let poly = t * (0.2548296f + t * (-0.28449674f + t * (1.4214137f + t * (-1.4531521f + t * 1.0614054f))));
    let y = 1.0f - poly * rsl_exp(-a * a);
    return select(y, -y, x < 0.0f);
}
fn rsl_erfc(x: f32) -> f32 {
    return 1.0f - rsl_erf(x);
}

// An array index as the interpreter checks it: a float whose truncation is in 0..len; else the point's error flag.
fn rsl_index(k: f32, len: u32) -> u32 {
    if (k >= 0.0f && k < f32(len)) {
        return u32(k);
    }
    rsl_err = rsl_err | 1u;
    return 0u;
}

// filterstep(edge, s1, s2, "width", w): the box scaled about its centre when w is not 1.
fn rsl_filterstep_w2(edge: f32, lo: f32, hi: f32, w: f32) -> f32 {
    if (w == 1.0f) {
        return rsl_filterstep(edge, lo, hi);
    }
    let mid = 0.5f * (lo + hi);
    let half = 0.5f * (hi - lo) * w;
    return rsl_filterstep(edge, mid - half, mid + half);
}
