//! `atan2` and `acos` computed as the WGSL prelude computes them (`rsl_atan2`, `rsl_acos` in
//! `compiler/wgsl/src/prelude/transcendental.wgsl`), operation for operation, for the lat-long coordinates of
//! environment lookups: with libm's functions on the CPU and the prelude's on the GPU (each within 1–3 ulp, but
//! not the same ulp), a direction could land on either side of a texel edge and a sharp map's lookup differ by
//! 1e-5; with one algorithm on both sides the coordinates are the same bits.

const PIO2_HI: f32 = std::f32::consts::FRAC_PI_2;
const PIO2_LO: f32 = -4.371_139e-8;
const PIO4_HI: f32 = std::f32::consts::FRAC_PI_4;
const PIO4_LO: f32 = -2.185_569_4e-8;
const PI_HI: f32 = std::f32::consts::PI;
const PI_LO: f32 = -8.742_278e-8;

/// atan of t in [0, 1]: above tan(π/8), π/4 + atan((t − 1) / (t + 1)); the odd series to u²³.
fn atan_unit(t: f32) -> f32 {
    let shifted = t > 0.414_213_57;
    let u = if shifted { (t - 1.0) / (t + 1.0) } else { t };
    let u2 = u * u;
    let mut p = -1.0f32 / 23.0;
    for k in [21.0f32, -19.0, 17.0, -15.0, 13.0, -11.0, 9.0, -7.0, 5.0, -3.0] {
        p = 1.0 / k + u2 * p;
    }
    let a = u + u * (u2 * p);
    if shifted { PIO4_HI + (a + PIO4_LO) } else { a }
}

/// C's `atan2`, special cases included (signed zeros, infinities).
pub(crate) fn atan2(y: f32, x: f32) -> f32 {
    if x.is_nan() || y.is_nan() {
        return f32::NAN;
    }
    let (ay, ax) = (y.abs(), x.abs());
    let negx = x.is_sign_negative();
    let r = if ay == 0.0 {
        if negx { PI_HI } else { 0.0 }
    } else if ay.is_infinite() && ax.is_infinite() {
        if negx { 3.0 * PIO4_HI } else { PIO4_HI }
    } else if ay.is_infinite() || ax == 0.0 {
        PIO2_HI
    } else if ax.is_infinite() {
        if negx { PI_HI } else { 0.0 }
    } else {
        let a = if ay > ax { PIO2_HI - (atan_unit(ax / ay) - PIO2_LO) } else { atan_unit(ay / ax) };
        if negx { PI_HI - (a - PI_LO) } else { a }
    };
    if y.is_sign_negative() { -r } else { r }
}

/// `acos` through `atan2` with √(1 − x²) as (1 − x)(1 + x).
pub(crate) fn acos(x: f32) -> f32 {
    if x.is_nan() || x.abs() > 1.0 {
        return f32::NAN;
    }
    atan2(((1.0 - x) * (1.0 + x)).sqrt(), x)
}

#[cfg(test)]
mod tests {
    /// Within a few ulp of libm over [-1, 1] and the plane (the prelude's own test bounds the GPU's).
    #[test]
    fn close_to_libm() {
        let mut rng = fastrand::Rng::with_seed(3);
        for _ in 0..20_000 {
            let (y, x) = (4.0 * rng.f32() - 2.0, 4.0 * rng.f32() - 2.0);
            let (ours, libm) = (super::atan2(y, x), y.atan2(x));
            assert!((ours - libm).abs() <= 4.0 * f32::EPSILON * libm.abs().max(1e-30), "atan2({y}, {x})");
            let z = 2.0 * rng.f32() - 1.0;
            let (ours, libm) = (super::acos(z), z.acos());
            assert!((ours - libm).abs() <= 4.0 * f32::EPSILON * libm.abs(), "acos({z}): {ours} vs {libm}");
        }
        assert_eq!(super::atan2(0.0, -1.0), std::f32::consts::PI);
        assert_eq!(super::atan2(-0.0, 1.0).to_bits(), (-0.0f32).to_bits());
        assert!(super::acos(1.5).is_nan());
        // The prelude's constants (RSL_PIO2_HI = 1.5707964f, RSL_PIO4_HI = 0.7853982f) are these bits.
        assert_eq!((super::PIO2_HI.to_bits(), super::PIO4_HI.to_bits()), (0x3fc9_0fdb, 0x3f49_0fdb));
    }
}
