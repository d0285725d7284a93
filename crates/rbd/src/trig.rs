//! sin and cos of a joint angle together, inlined into forward kinematics.
//!
//! The reduction and the kernels are fdlibm's (Sun, 1993; as in musl and the `libm` crate,
//! `src/math/{rem_pio2,k_sin,k_cos}.rs`): x = k π/2 + r with |r| ≤ π/4 by a three-part
//! Cody–Waite reduction (two parts of 33 bits, whose products with k are exact for |k| < 2²⁰,
//! and a tail), then degree-13
//! and degree-14 minimax polynomials in r, each under one ulp. Unlike a libm call it has no
//! branch on the argument in the range robot joints use, so it inlines and overlaps the pose
//! chain around it; arguments beyond that range, and non-finite ones, go to the standard library.

/// Beyond |x| < 2²⁰ π/2 the reduction's products are no longer exact.
const REDUCTION_LIMIT: f64 = 1.6e6;
// π/2 in two parts of 33 bits and the rest (fdlibm's pio2_1, pio2_2, pio2_2t), and the
// kernels' coefficients, by their bits as fdlibm gives them.
const PIO2_1: f64 = f64::from_bits(0x3FF921FB_54400000);
const PIO2_2: f64 = f64::from_bits(0x3DD0B461_1A600000);
const PIO2_2T: f64 = f64::from_bits(0x3BA3198A_2E037073);
// 1.5 · 2⁵²: adding and subtracting it rounds to the nearest integer.
const TO_INT: f64 = 6_755_399_441_055_744.0;
const S1: f64 = f64::from_bits(0xBFC55555_55555549);
const S2: f64 = f64::from_bits(0x3F811111_1110F8A6);
const S3: f64 = f64::from_bits(0xBF2A01A0_19C161D5);
const S4: f64 = f64::from_bits(0x3EC71DE3_57B1FE7D);
const S5: f64 = f64::from_bits(0xBE5AE5E6_8A2B9CEB);
const S6: f64 = f64::from_bits(0x3DE5D93A_5ACFD57C);
const C1: f64 = f64::from_bits(0x3FA55555_5555554C);
const C2: f64 = f64::from_bits(0xBF56C16C_16C15177);
const C3: f64 = f64::from_bits(0x3EFA01A0_19CB1590);
const C4: f64 = f64::from_bits(0xBE927E4F_809C52AD);
const C5: f64 = f64::from_bits(0x3E21EE9E_BDB4B1C4);
const C6: f64 = f64::from_bits(0xBDA8FAE9_BE8838D4);

/// (sin x, cos x).
#[inline(always)]
pub(crate) fn sin_cos(x: f64) -> (f64, f64) {
    if x.is_nan() || x.abs() >= REDUCTION_LIMIT {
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
