// ---- RSL prelude: matrices (ports of runtime/shadeops/src/matrix.rs) ------------------------------------------------
// An RSL matrix (row-major, row vectors) is a mat4x4f whose WGSL column i holds RSL row i: m[i][j] is RSL (i, j).

const RSL_IDENTITY: mat4x4f = mat4x4f(1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 1.0f);

fn rsl_diag(x: f32) -> mat4x4f {
    return mat4x4f(x, 0.0f, 0.0f, 0.0f, 0.0f, x, 0.0f, 0.0f, 0.0f, 0.0f, x, 0.0f, 0.0f, 0.0f, 0.0f, x);
}

// a . b: apply a, then b.
fn rsl_mmul(a: mat4x4f, b: mat4x4f) -> mat4x4f {
    var c: mat4x4f;
    for (var i = 0u; i < 4u; i++) {
        for (var j = 0u; j < 4u; j++) {
            c[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j] + a[i][3] * b[3][j];
        }
    }
    return c;
}

fn rsl_meq(a: mat4x4f, b: mat4x4f) -> bool {
    return all(a[0] == b[0]) && all(a[1] == b[1]) && all(a[2] == b[2]) && all(a[3] == b[3]);
}

fn rsl_xform_point(m: mat4x4f, p: vec3f) -> vec3f {
    let x = p.x * m[0][0] + p.y * m[1][0] + p.z * m[2][0] + m[3][0];
    let y = p.x * m[0][1] + p.y * m[1][1] + p.z * m[2][1] + m[3][1];
    let z = p.x * m[0][2] + p.y * m[1][2] + p.z * m[2][2] + m[3][2];
    let w = p.x * m[0][3] + p.y * m[1][3] + p.z * m[2][3] + m[3][3];
    if (w == 1.0f) {
        return vec3f(x, y, z);
    }
    return vec3f(x / w, y / w, z / w);
}
fn rsl_xform_vector(m: mat4x4f, v: vec3f) -> vec3f {
    return vec3f(
        v.x * m[0][0] + v.y * m[1][0] + v.z * m[2][0],
        v.x * m[0][1] + v.y * m[1][1] + v.z * m[2][1],
        v.x * m[0][2] + v.y * m[1][2] + v.z * m[2][2],
    );
}
// n . (m^-1)^T given m^-1: row j of the inverse dotted with n.
fn rsl_xform_normal_inv(mi: mat4x4f, n: vec3f) -> vec3f {
    return vec3f(
        n.x * mi[0][0] + n.y * mi[0][1] + n.z * mi[0][2],
        n.x * mi[1][0] + n.y * mi[1][1] + n.z * mi[1][2],
        n.x * mi[2][0] + n.y * mi[2][1] + n.z * mi[2][2],
    );
}

struct RslInverse {
    m: mat4x4f,
    det: f32,
    ok: bool,
}

// Gauss-Jordan with partial pivoting, as shadeops, but in f32 (WGSL has no f64): matrices the GPU inverts are
// user matrices only; named spaces arrive with their inverses computed on the host in f64.
fn rsl_eliminate(m: mat4x4f) -> RslInverse {
    var a = m;
    var inv = RSL_IDENTITY;
    var big = 0.0f;
    for (var i = 0u; i < 4u; i++) {
        for (var j = 0u; j < 4u; j++) {
            if (abs(a[i][j]) > big) {
                big = abs(a[i][j]);
            }
        }
    }
    let tiny = big * 1e-12f;
    var det = 1.0f;
    for (var col = 0u; col < 4u; col++) {
        var pivot = col;
        for (var row = col + 1u; row < 4u; row++) {
            if (abs(a[row][col]) > abs(a[pivot][col])) {
                pivot = row;
            }
        }
        let magnitude = abs(a[pivot][col]);
        if (rsl_isnan(magnitude) || magnitude <= tiny) {
            return RslInverse(inv, select(0.0f, rsl_nan(), rsl_isnan(a[pivot][col])), false);
        }
        if (pivot != col) {
            let t = a[pivot];
            a[pivot] = a[col];
            a[col] = t;
            let u = inv[pivot];
            inv[pivot] = inv[col];
            inv[col] = u;
            det = -det;
        }
        let p = a[col][col];
        det = det * p;
        for (var j = 0u; j < 4u; j++) {
            a[col][j] = a[col][j] / p;
            inv[col][j] = inv[col][j] / p;
        }
        for (var row = 0u; row < 4u; row++) {
            if (row != col) {
                let f = a[row][col];
                if (f != 0.0f) {
                    for (var j = 0u; j < 4u; j++) {
                        a[row][j] = a[row][j] - f * a[col][j];
                        inv[row][j] = inv[row][j] - f * inv[col][j];
                    }
                }
            }
        }
    }
    var finite = true;
    for (var i = 0u; i < 4u; i++) {
        for (var j = 0u; j < 4u; j++) {
            finite = finite && rsl_isfinite(inv[i][j]);
        }
    }
    return RslInverse(inv, det, finite);
}

fn rsl_determinant(m: mat4x4f) -> f32 {
    return rsl_eliminate(m).det;
}

// The inverse, or the point's error flag (the interpreter stops with "the matrix is singular").
fn rsl_inverse(m: mat4x4f) -> mat4x4f {
    let r = rsl_eliminate(m);
    if (!r.ok) {
        rsl_err = rsl_err | 2u;
    }
    return r.m;
}

fn rsl_translation(t: vec3f) -> mat4x4f {
    var m = RSL_IDENTITY;
    m[3][0] = t.x;
    m[3][1] = t.y;
    m[3][2] = t.z;
    return m;
}
fn rsl_scaling(s: vec3f) -> mat4x4f {
    var m = RSL_IDENTITY;
    m[0][0] = s.x;
    m[1][1] = s.y;
    m[2][2] = s.z;
    return m;
}
fn rsl_rotation(angle: f32, axis: vec3f) -> mat4x4f {
    let len = rsl_length(axis);
    if (len == 0.0f) {
        return RSL_IDENTITY;
    }
    let x = axis.x / len;
    let y = axis.y / len;
    let z = axis.z / len;
    let s = rsl_sin(angle);
    let c = rsl_cos(angle);
    let t = 1.0f - c;
    return mat4x4f(
        t * x * x + c, t * x * y + s * z, t * x * z - s * y, 0.0f,
        t * x * y - s * z, t * y * y + c, t * y * z + s * x, 0.0f,
        t * x * z + s * y, t * y * z - s * x, t * z * z + c, 0.0f,
        0.0f, 0.0f, 0.0f, 1.0f,
    );
}
fn rsl_translate(m: mat4x4f, t: vec3f) -> mat4x4f {
    return rsl_mmul(rsl_translation(t), m);
}
fn rsl_rotate(m: mat4x4f, angle: f32, axis: vec3f) -> mat4x4f {
    return rsl_mmul(rsl_rotation(angle, axis), m);
}
fn rsl_scale(m: mat4x4f, s: vec3f) -> mat4x4f {
    return rsl_mmul(rsl_scaling(s), m);
}

// comp/setcomp indices: the truncation must be in 0..len, else the point's error flag.
fn rsl_comp_index(i: f32, len: u32) -> u32 {
    let t = trunc(i);
    if (t >= 0.0f && t < f32(len)) {
        return u32(t);
    }
    rsl_err = rsl_err | 4u;
    return 0u;
}
