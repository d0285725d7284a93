//! sin and cos of a joint angle together, inlined into forward kinematics.
//!
//! The reduction and the kernels are fdlibm's (Sun, 1993; as in musl and the `libm` crate,
//! `src/math/{rem_pio2,k_sin,k_cos}.rs`): x = k π/2 + r with |r| ≤ π/4 by a three-part
//! Cody–Waite reduction (each part 33 bits, so k·part is exact for |k| < 2²⁰), then degree-13
//! and degree-14 minimax polynomials in r, each under one ulp. Unlike a libm call it has no
//! branch on the argument in the range robot joints use, so it inlines and overlaps the pose
//! chain around it; arguments beyond that range, and non-finite ones, go to the standard library.

/// Beyond |x| < 2²⁰ π/2 the reduction's products are no longer exact.
const REDUCTION_LIMIT: f64 = 1.6e6;
// π/2 in three parts of 33 bits and the rest (fdlibm's pio2_1, pio2_2, pio2_2t).
const PIO2_1: f64 = 1.570_796_326_734_125_614_17e+00;
const PIO2_2: f64 = 6.077_100_506_303_965_976_60e-11;
const PIO2_2T: f64 = 2.022_266_248_795_950_631_54e-21;
// 1.5 · 2⁵²: adding and subtracting it rounds to the nearest integer.
const TO_INT: f64 = 6_755_399_441_055_744.0;
const S1: f64 = -1.666_666_666_666_663_243_48e-01;
const S2: f64 = 8.333_333_333_322_489_461_24e-03;
const S3: f64 = -1.984_126_982_985_794_931_34e-04;
const S4: f64 = 2.755_731_370_707_006_767_89e-06;
const S5: f64 = -2.505_076_025_340_686_341_95e-08;
const S6: f64 = 1.589_690_995_211_550_102_21e-10;
const C1: f64 = 4.166_666_666_666_660_190_37e-02;
const C2: f64 = -1.388_888_888_887_410_957_49e-03;
const C3: f64 = 2.480_158_728_947_672_941_78e-05;
const C4: f64 = -2.755_731_435_139_066_330_35e-07;
const C5: f64 = 2.087_572_321_298_174_827_90e-09;
const C6: f64 = -1.135_964_755_778_819_482_65e-11;

/// (sin x, cos x).
#[inline(always)]
pub(crate) fn sin_cos(x: f64) -> (f64, f64) {
    // `!(a < b)` is also true for NaN.
    if !(x.abs() < REDUCTION_LIMIT) {
        return x.sin_cos();
    }
    let k = (x * std::f64::consts::FRAC_2_PI + TO_INT) - TO_INT;
    let r = ((x - k * PIO2_1) - k * PIO2_2) - k * PIO2_2T;
    let z = r * r;
    let s = r + z * r * (S1 + z * (S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)))));
    let w = z * z;
    let p = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    let hz = 0.5 * z;
    let one_minus = 1.0 - hz;
    let c = one_minus + (((1.0 - one_minus) - hz) + z * p);
    match (k as i64) & 3 {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

#[cfg(test)]
mod tests {
    use super::sin_cos;

    #[test]
    fn within_one_ulp_of_the_standard_library() {
        // Dense over the joints' range and beyond, plus the quadrant boundaries and zero.
        let ulp = |a: f64, b: f64| ((a - b) / f64::EPSILON / b.abs().max(f64::MIN_POSITIVE)).abs();
        let mut worst: f64 = 0.0;
        for i in -200_000..=200_000 {
            let x = i as f64 * 1.3e-4;
            let (s, c) = sin_cos(x);
            let (s0, c0) = x.sin_cos();
            // Near a zero of sin or cos the relative error is of the reduction, not the kernel:
            // compare absolutely there.
            worst = worst.max(if s0.abs() > 1e-3 {
                ulp(s, s0)
            } else {
                (s - s0).abs() / f64::EPSILON
            });
            worst = worst.max(if c0.abs() > 1e-3 {
                ulp(c, c0)
            } else {
                (c - c0).abs() / f64::EPSILON
            });
        }
        assert!(worst <= 1.0, "worst {worst} ulp");
        for k in -8..=8 {
            let x = k as f64 * std::f64::consts::FRAC_PI_2;
            let (s, c) = sin_cos(x);
            assert!(
                (s - x.sin()).abs() < 1e-15 && (c - x.cos()).abs() < 1e-15,
                "x = {x}"
            );
        }
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
    }

    #[test]
    fn large_and_non_finite_arguments_fall_back() {
        for x in [2e6, -1e10, 1e300] {
            assert_eq!(sin_cos(x), x.sin_cos());
        }
        let (s, c) = sin_cos(f64::NAN);
        assert!(s.is_nan() && c.is_nan());
        let (s, c) = sin_cos(f64::INFINITY);
        assert!(s.is_nan() && c.is_nan());
    }
}
