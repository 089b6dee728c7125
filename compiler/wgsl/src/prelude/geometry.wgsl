// ---- RSL prelude: geometry (ports of runtime/shadeops/src/geometry.rs) ----------------------------------------------

// The RSL `.`: a0 b0 + a1 b1 + a2 b2, in that order (WGSL's dot leaves the order open).
fn rsl_dot(a: vec3f, b: vec3f) -> f32 {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
fn rsl_cross(a: vec3f, b: vec3f) -> vec3f {
    return vec3f(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}

// Safe from overflow and underflow: scaled by the largest component when v.v is not a normal float.
fn rsl_length(v: vec3f) -> f32 {
    let sq = rsl_dot(v, v);
    if (rsl_isnormal(sq)) {
        return sqrt(sq);
    }
    if (rsl_isnan(sq)) {
        return sq;
    }
    let m = rsl_max(rsl_max(abs(v.x), abs(v.y)), abs(v.z));
    if (m == 0.0f || rsl_isinf(m)) {
        return m;
    }
    let s = vec3f(v.x / m, v.y / m, v.z / m);
    return m * sqrt(rsl_dot(s, s));
}

fn rsl_signum(c: f32) -> f32 {
    return select(1.0f, -1.0f, bitcast<u32>(c) >= 0x80000000u);
}

fn rsl_normalize(v: vec3f) -> vec3f {
    let len = rsl_length(v);
    if (len == 0.0f) {
        return vec3f(0.0f);
    }
    if (rsl_isinf(len)) {
        let inf = vec3f(
            select(0.0f, rsl_signum(v.x), rsl_isinf(v.x)),
            select(0.0f, rsl_signum(v.y), rsl_isinf(v.y)),
            select(0.0f, rsl_signum(v.z), rsl_isinf(v.z)),
        );
        let k = 1.0f / rsl_length(inf);
        return vec3f(inf.x * k, inf.y * k, inf.z * k);
    }
    return vec3f(v.x / len, v.y / len, v.z / len);
}

fn rsl_distance(p: vec3f, q: vec3f) -> f32 {
    return rsl_length(p - q);
}

fn rsl_ptlined(p0: vec3f, p1: vec3f, q: vec3f) -> f32 {
    let d = p1 - p0;
    let dd = rsl_dot(d, d);
    var t = 0.0f;
    if (dd > 0.0f) {
        t = rsl_clamp(rsl_dot(q - p0, d) / dd, 0.0f, 1.0f);
    }
    return rsl_distance(q, p0 + d * t);
}

fn rsl_faceforward(n: vec3f, i: vec3f, nref: vec3f) -> vec3f {
    if (rsl_dot(i, nref) > 0.0f) {
        return -n;
    }
    return n;
}

fn rsl_reflect(i: vec3f, n: vec3f) -> vec3f {
    return i - n * (2.0f * rsl_dot(i, n));
}

fn rsl_refract(i: vec3f, n: vec3f, eta: f32) -> vec3f {
    let idotn = rsl_dot(i, n);
    let k = 1.0f - eta * eta * (1.0f - idotn * idotn);
    if (k < 0.0f) {
        return vec3f(0.0f);
    }
    return i * eta - n * (eta * idotn + sqrt(k));
}

struct RslFresnel {
    kr: f32,
    kt: f32,
    r: vec3f,
    t: vec3f,
}

fn rsl_fresnel(i: vec3f, n: vec3f, eta: f32) -> RslFresnel {
    let r = rsl_reflect(i, n);
    let t = rsl_refract(i, n, eta);
    let c = rsl_min(abs(rsl_dot(rsl_normalize(i), rsl_normalize(n))), 1.0f);
    let sin2_t = eta * eta * (1.0f - c * c);
    var kr = 1.0f;
    if (!(sin2_t >= 1.0f || c == 0.0f)) {
        let ct = sqrt(1.0f - sin2_t);
        let rs = (eta * c - ct) / (eta * c + ct);
        let rp = (c - eta * ct) / (c + eta * ct);
        kr = 0.5f * (rs * rs + rp * rp);
    }
    if (!rsl_isnan(kr)) {
        kr = min(max(kr, 0.0f), 1.0f);
    }
    return RslFresnel(kr, 1.0f - kr, r, t);
}

fn rsl_rotate_point(q: vec3f, angle: f32, p0: vec3f, p1: vec3f) -> vec3f {
    let m = rsl_rotation(angle, p1 - p0);
    return rsl_xform_vector(m, q - p0) + p0;
}

// `illuminate`/`illuminance` cones (runtime/interp/src/eval/lights.rs `in_cone`).
fn rsl_in_cone(d: vec3f, axis: vec3f, angle: f32) -> bool {
    if (angle >= RSL_PI) {
        return true;
    }
    let denom = rsl_length(d) * rsl_length(axis);
    return denom > 0.0f && rsl_dot(d, axis) >= rsl_cos(angle) * denom;
}

// `specularbrdf` (runtime/interp/src/builtins/shading.rs): f32::max maps a NaN N.H to 0.
fn rsl_specularbrdf(l: vec3f, n: vec3f, v: vec3f, roughness: f32) -> f32 {
    let h = rsl_normalize(l + v);
    let nh = rsl_dot(n, h);
    return rsl_pow(select(0.0f, nh, nh > 0.0f), 1.0f / roughness);
}

// The weight of one light in `phong`.
fn rsl_phong_weight(ln: vec3f, n: vec3f, v: vec3f, size: f32) -> f32 {
    let r = rsl_reflect(-rsl_normalize(v), rsl_normalize(n));
    let rl = rsl_dot(r, ln);
    return rsl_pow(select(0.0f, rl, rl > 0.0f), size);
}

// A cone test whose cosine was folded when the shader was compiled (the angle is below pi).
fn rsl_in_cone_cos(d: vec3f, axis: vec3f, cos_angle: f32) -> bool {
    let denom = rsl_length(d) * rsl_length(axis);
    return denom > 0.0f && rsl_dot(d, axis) >= cos_angle * denom;
}
