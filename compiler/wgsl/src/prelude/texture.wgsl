// ---- texture lookups: ports of runtime/texture (map.rs, footprint.rs, wrap.rs, sat.rs) -------------------
// rsl_tex holds every map the module names: 8 header words per map (u32 bits: texel offset, SAT offset,
// width, height, channels, wrap s, wrap t, shadow block offset or 0 or RSL_CUBE_MAP), the texels channel by channel, and per channel the summed-area
// table of (width + 1) × (height + 1) corner sums as (hi, lo) f32 pairs. Wrap: 0 black, 1 clamp, 2 periodic,
// 3 mirror.

// The map of a lookup whose name, chosen at run time, is none of the module's maps (the empty name): the CPU
// finds no such map and stops, error bit 128.
const RSL_NO_MAP: u32 = 0xfffffff0u;
fn rsl_no_map(m: u32) -> bool {
    if (m == RSL_NO_MAP) {
        rsl_err |= 128u;
        return true;
    }
    return false;
}

fn rsl_tex_u(o: u32) -> u32 {
    return bitcast<u32>(rsl_tex[o]);
}

struct RslRuns {
    n: u32,
    a: array<u32, 6>,
    b: array<u32, 6>,
    w: array<f32, 6>,
}

fn rsl_runs_push(r: ptr<function, RslRuns>, a: u32, b: u32, w: f32) {
    if (w > 0.0f && a < b && (*r).n < 6u) {
        let k = (*r).n;
        (*r).a[k] = a;
        (*r).b[k] = b;
        (*r).w[k] = w;
        (*r).n = k + 1u;
    }
}

// Runs::interval: [lo, hi] clamped to [0, n] as a partial texel, whole texels, a partial texel.
fn rsl_runs_interval(r: ptr<function, RslRuns>, lo0: f32, hi0: f32, n: u32) {
    let nf = f32(n);
    let lo = clamp(lo0, 0.0f, nf);
    let hi = clamp(hi0, 0.0f, nf);
    if (hi <= lo) {
        return;
    }
    let i0 = min(u32(floor(lo)), n - 1u);
    let i1 = min(u32(floor(hi)), n);
    if (i1 <= i0) {
        rsl_runs_push(r, i0, i0 + 1u, hi - lo);
        return;
    }
    rsl_runs_push(r, i0, i0 + 1u, f32(i0 + 1u) - lo);
    rsl_runs_push(r, i0 + 1u, i1, 1.0f);
    if (i1 < n) {
        rsl_runs_push(r, i1, i1 + 1u, hi - f32(i1));
    }
}

// Runs::decompose.
fn rsl_runs(x0: f32, x1: f32, n: u32, wrap: u32) -> RslRuns {
    var r: RslRuns;
    r.n = 0u;
    let nf = f32(n);
    if (wrap == 0u) {
        rsl_runs_interval(&r, x0, x1, n);
    } else if (wrap == 1u) {
        let below = min(x1, 0.0f) - x0;
        if (below > 0.0f) {
            rsl_runs_push(&r, 0u, 1u, below);
        }
        rsl_runs_interval(&r, x0, x1, n);
        let above = x1 - max(x0, nf);
        if (above > 0.0f) {
            rsl_runs_push(&r, n - 1u, n, above);
        }
    } else if (wrap == 2u) {
        let shift = floor(x0 / nf) * nf;
        let lo = clamp(x0 - shift, 0.0f, nf);
        let hi = lo + (x1 - x0);
        rsl_runs_interval(&r, lo, min(hi, nf), n);
        if (hi > nf) {
            rsl_runs_interval(&r, 0.0f, hi - nf, n);
        }
    } else {
        let period = 2.0f * nf;
        let shift = floor(x0 / period) * period;
        let lo = clamp(x0 - shift, 0.0f, period);
        let hi = lo + (x1 - x0);
        rsl_runs_interval(&r, lo, min(hi, nf), n);
        if (hi > nf && lo < period) {
            let a = max(lo, nf);
            let b = min(hi, period);
            rsl_runs_interval(&r, period - b, period - a, n);
        }
        if (hi > period) {
            rsl_runs_interval(&r, 0.0f, hi - period, n);
        }
    }
    return r;
}

fn rsl_sat_at(base: u32, w: u32, x: u32, y: u32) -> vec2f {
    let o = base + 2u * (y * (w + 1u) + x);
    return vec2f(rsl_tex[o], rsl_tex[o + 1u]);
}

// TextureMap::block_sum: Σ of channel c over columns a..b, rows c0..d.
fn rsl_tex_block(m: u32, c: u32, a: u32, b: u32, c0: u32, d: u32) -> f32 {
    let w = rsl_tex_u(m + 2u);
    let h = rsl_tex_u(m + 3u);
    if (b - a <= 8u && d - c0 <= 8u) {
        let base = rsl_tex_u(m) + c * w * h;
        var sum = 0.0f;
        for (var y = c0; y < d; y++) {
            for (var x = a; x < b; x++) {
                sum += rsl_tex[base + y * w + x];
            }
        }
        return sum;
    }
    let sb = rsl_tex_u(m + 1u) + c * 2u * (w + 1u) * (h + 1u);
    var first: vec2f;
    var second: vec2f;
    if (w * (d - c0) <= h * (b - a)) {
        first = rsl_sat_at(sb, w, b, d) - rsl_sat_at(sb, w, b, c0);
        second = rsl_sat_at(sb, w, a, d) - rsl_sat_at(sb, w, a, c0);
    } else {
        first = rsl_sat_at(sb, w, b, d) - rsl_sat_at(sb, w, a, d);
        second = rsl_sat_at(sb, w, b, c0) - rsl_sat_at(sb, w, a, c0);
    }
    return (first.x - second.x) + (first.y - second.y);
}

// Footprint::from_corners: (s, t, ds, dt) of the corners' bounding rectangle; NaN in, NaN out.
fn rsl_tex_corners(c0: vec2f, c1: vec2f, c2: vec2f, c3: vec2f) -> vec4f {
    if (rsl_isnan(c0.x) || rsl_isnan(c0.y) || rsl_isnan(c1.x) || rsl_isnan(c1.y) || rsl_isnan(c2.x)
        || rsl_isnan(c2.y) || rsl_isnan(c3.x) || rsl_isnan(c3.y)) {
        return vec4f(rsl_nan(), rsl_nan(), 0.0f, 0.0f);
    }
    var lo = c0;
    var hi = c0;
    lo = min(lo, c1);
    hi = max(hi, c1);
    lo = min(lo, c2);
    hi = max(hi, c2);
    lo = min(lo, c3);
    hi = max(hi, c3);
    return vec4f(0.5f * (lo.x + hi.x), 0.5f * (lo.y + hi.y), 0.5f * (hi.x - lo.x), 0.5f * (hi.y - lo.y));
}

// TextureOptions::check for (sblur, tblur, swidth, twidth) and (fill, samples, bias).
fn rsl_tex_options_ok(bw: vec4f, fsb: vec3f) -> bool {
    for (var k = 0u; k < 4u; k++) {
        if (!rsl_isfinite(bw[k]) || bw[k] < 0.0f) {
            return false;
        }
    }
    if (rsl_isnan(fsb.y) || !(fsb.y >= 1.0f && fsb.y <= 256.0f)) {
        return false;
    }
    return rsl_isfinite(fsb.z);
}

// TextureMap::texture with the box filter: channels first .. first + nout of map m (header word) over the
// footprint fp = (s, t, ds, dt) widened by bw = (sblur, tblur, swidth, twidth); missing channels read fill.
fn rsl_texture(m: u32, first: u32, nout: u32, fp0: vec4f, bw: vec4f, fill: f32) -> vec3f {
    return rsl_texture_wrapped(m, first, nout, fp0, bw, fill, rsl_tex_u(m + 5u), rsl_tex_u(m + 6u));
}

// rsl_texture with the wrap modes ws, wt (the map's own, or an environment map's fixed ones).
fn rsl_texture_wrapped(m: u32, first: u32, nout: u32, fp0: vec4f, bw: vec4f, fill: f32, ws: u32, wt: u32) -> vec3f {
    if (rsl_no_map(m)) {
        return vec3f(0.0f);
    }
    var out = vec3f(fill);
    let nch = rsl_tex_u(m + 4u);
    var present = 0u;
    if (nch > first) {
        present = min(nch - first, nout);
    }
    if (present == 0u) {
        return out;
    }
    let fp = vec4f(fp0.x, fp0.y, fp0.z * bw.z + 0.5f * bw.x, fp0.w * bw.w + 0.5f * bw.y);
    if (!(rsl_isfinite(fp.x) && rsl_isfinite(fp.y) && rsl_isfinite(fp.z) && rsl_isfinite(fp.w))) {
        for (var k = 0u; k < present; k++) {
            out[k] = rsl_nan();
        }
        return out;
    }
    let w = rsl_tex_u(m + 2u);
    let h = rsl_tex_u(m + 3u);
    let wf = f32(w);
    let hf = f32(h);
    var ds = max(fp.z, 0.5f / wf);
    if (ws >= 2u) {
        ds = min(ds, 0.5f);
    }
    var dt = max(fp.w, 0.5f / hf);
    if (wt >= 2u) {
        dt = min(dt, 0.5f);
    }
    // Opaque to the driver's algebra, which would otherwise simplify x1 - x0 = (s + ds)·w - (s - ds)·w (the
    // area, the repeating modes' interval) to 2·ds·w, rounded differently from the CPU.
    let x0 = rsl_opaque((fp.x - ds) * wf);
    let x1 = rsl_opaque((fp.x + ds) * wf);
    let y0 = rsl_opaque((fp.y - dt) * hf);
    let y1 = rsl_opaque((fp.y + dt) * hf);
    var rx = rsl_runs(x0, x1, w, ws);
    var ry = rsl_runs(y0, y1, h, wt);
    let area = (x1 - x0) * (y1 - y0);
    for (var k = 0u; k < present; k++) {
        let c = first + k;
        var sum = 0.0f;
        for (var j = 0u; j < ry.n; j++) {
            for (var i = 0u; i < rx.n; i++) {
                let block = rsl_tex_block(m, c, rx.a[i], rx.b[i], ry.a[j], ry.b[j]);
                sum += rx.w[i] * ry.w[j] * block;
            }
        }
        out[k] = sum / area;
    }
    return out;
}

// ---- shadow maps: a port of TextureMap::shadow (runtime/texture/src/shadow.rs) -------------------------------
// Map m's header word 7 is its shadow block: the depth channel's index, worldToCamera, worldToNDC (16 words each,
// row-major, p' = [p 1] · M). Points in world space; 0 lit, 1 shadowed; NaN for a non-finite point.

// c + (dx·a + dy·b), the interpreter's one-point corner of a point or direction, rounded step by step: the sum
// is hidden from the driver's algebra (rsl_opaque), which would otherwise fold it with c.
fn rsl_corner3(c: vec3f, dx: vec3f, dy: vec3f, a: f32, b: f32) -> vec3f {
    let o = dx * a + dy * b;
    return c + vec3f(rsl_opaque(o.x), rsl_opaque(o.y), rsl_opaque(o.z));
}

// [p 1] · M with M at word o, in the CPU's order of operations.
fn rsl_shadow_xform(p: vec3f, o: u32) -> vec4f {
    var r: vec4f;
    for (var j = 0u; j < 4u; j++) {
        r[j] = p.x * rsl_tex[o + j] + p.y * rsl_tex[o + 4u + j] + p.z * rsl_tex[o + 8u + j] + rsl_tex[o + 12u + j];
    }
    return r;
}

fn rsl_shadow_hash(h0: u32) -> u32 {
    var h = h0;
    h ^= h >> 16u;
    h *= 0x7FEB352Du;
    h ^= h >> 15u;
    h *= 0x846CA68Bu;
    h ^= h >> 16u;
    return h;
}

fn rsl_shadow_unit(h: u32) -> f32 {
    return f32(h >> 8u) * (1.0f / 16777216.0f);
}

// NDC of p, and whether it is in front of the light (w > 0).
fn rsl_shadow_ndc(p: vec3f, o: u32) -> vec3f {
    let q = rsl_shadow_xform(p, o);
    return vec3f(q.x / q.w, q.y / q.w, select(0.0f, 1.0f, q.w > 0.0f));
}

fn rsl_shadow(m: u32, p0: vec3f, p1: vec3f, p2: vec3f, p3: vec3f, bw: vec4f, fsb: vec3f) -> f32 {
    if (rsl_no_map(m)) {
        return 0.0f;
    }
    let sb = rsl_tex_u(m + 7u);
    if (sb == 0u || sb == RSL_CUBE_MAP) {
        rsl_err |= 32u;
        return 0.0f;
    }
    let ps = array<vec3f, 4>(p0, p1, p2, p3);
    var centre = vec3f(0.0f);
    for (var k = 0u; k < 4u; k++) {
        let p = ps[k];
        if (!(rsl_isfinite(p.x) && rsl_isfinite(p.y) && rsl_isfinite(p.z))) {
            return rsl_nan();
        }
        centre = centre + 0.25f * p;
    }
    let camera = rsl_shadow_xform(centre, sb + 1u);
    let depth = camera.z / camera.w;
    let c = rsl_shadow_ndc(centre, sb + 17u);
    if (c.z == 0.0f) {
        return 0.0f;
    }
    var corners: array<vec2f, 4>;
    for (var k = 0u; k < 4u; k++) {
        let q = rsl_shadow_ndc(ps[k], sb + 17u);
        corners[k] = select(c.xy, q.xy, q.z != 0.0f);
    }
    let fp0 = rsl_tex_corners(corners[0], corners[1], corners[2], corners[3]);
    let fp = vec4f(fp0.x, fp0.y, fp0.z * bw.z + 0.5f * bw.x, fp0.w * bw.w + 0.5f * bw.y);
    let w = rsl_tex_u(m + 2u);
    let h = rsl_tex_u(m + 3u);
    let wf = f32(w);
    let hf = f32(h);
    let ds = max(fp.z, 0.5f / wf);
    let dt = max(fp.w, 0.5f / hf);
    let z = rsl_tex_u(m) + rsl_tex_u(sb) * w * h;
    // Rust's round: half away from zero (samples is checked to lie in 1 ..= 256).
    let n = u32(floor(fsb.y + 0.5f));
    let seed = rsl_shadow_hash(bitcast<u32>(fp.x) ^ rsl_shadow_hash(bitcast<u32>(fp.y) ^ rsl_shadow_hash(n)));
    let ox = rsl_shadow_unit(seed);
    let oy = rsl_shadow_unit(rsl_shadow_hash(seed));
    var shadowed = 0u;
    for (var k = 0u; k < n; k++) {
        let u = fract(ox + (f32(k) + 0.5f) * 0.7548777f);
        let v = fract(oy + (f32(k) + 0.5f) * 0.5698403f);
        let x = floor((fp.x + (2.0f * u - 1.0f) * ds) * wf);
        let y = floor((fp.y + (2.0f * v - 1.0f) * dt) * hf);
        if (!(x >= 0.0f && y >= 0.0f && x < wf && y < hf)) {
            continue;
        }
        let stored = rsl_tex[z + u32(y) * w + u32(x)];
        if (depth > stored + fsb.z) {
            shadowed += 1u;
        }
    }
    return f32(shadowed) / f32(n);
}

// ---- environment maps: a port of TextureMap::environment (runtime/texture/src/environment.rs) ---------------
// Lat-long maps only: header word 7 is RSL_CUBE_MAP for a cube-face map, which the CPU refuses (error bit 64).
const RSL_CUBE_MAP: u32 = 0xffffffffu;

// latlong_coordinates: the (s, t) of a direction; t is NaN for the zero vector.
fn rsl_latlong(d: vec3f) -> vec2f {
    let len = sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    // 0.5 / PI and 1 / PI as the CPU's f32 constants.
    var s = rsl_atan2(d.y, d.x) * bitcast<f32>(1042479491u);
    if (s < 0.0f) {
        s += 1.0f;
    }
    let t = rsl_acos(clamp(d.z / len, -1.0f, 1.0f)) * bitcast<f32>(1050868099u);
    return vec2f(s, select(rsl_nan(), t, len > 0.0f));
}

// environment(map, D0..D3): channels first .. first + nout of map m over the footprint of the four directions'
// (s, t), s unwrapped across the seam, filtered with s periodic and t clamped.
fn rsl_environment(m: u32, first: u32, nout: u32, d0: vec3f, d1: vec3f, d2: vec3f, d3: vec3f, bw: vec4f, fill: f32) -> vec3f {
    if (rsl_no_map(m)) {
        return vec3f(0.0f);
    }
    if (rsl_tex_u(m + 7u) == RSL_CUBE_MAP) {
        rsl_err |= 64u;
        return vec3f(0.0f);
    }
    var c = array<vec2f, 4>(rsl_latlong(d0), rsl_latlong(d1), rsl_latlong(d2), rsl_latlong(d3));
    let s0 = c[0].x;
    for (var k = 1u; k < 4u; k++) {
        if (c[k].x - s0 > 0.5f) {
            c[k].x -= 1.0f;
        } else if (s0 - c[k].x > 0.5f) {
            c[k].x += 1.0f;
        }
    }
    let fp = rsl_tex_corners(c[0], c[1], c[2], c[3]);
    return rsl_texture_wrapped(m, first, nout, fp, bw, fill, 2u, 1u);
}
