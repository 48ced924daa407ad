//! Carlson's symmetric elliptic integrals $R_F$, $R_D$ and the complete Legendre
//! integrals $K(m)$, $E(m)$ built from them.
//!
//! ## Definitions (NIST DLMF §19.16(i))
//! For $x, y, z \ge 0$ with at most one of them zero,
//! $$R_F(x,y,z) = \tfrac12 \int_0^\infty \frac{dt}{\sqrt{(t+x)(t+y)(t+z)}},$$
//! and for $x, y \ge 0$ with at most one of them zero and $z > 0$,
//! $$R_D(x,y,z) = \tfrac32 \int_0^\infty \frac{dt}{\sqrt{(t+x)(t+y)}\,(t+z)^{3/2}}.$$
//!
//! ## Complete integrals (DLMF §19.25(i))
//! With the *parameter* $m = k^2$ (DLMF notation, $k$ the modulus, $k'^2 = 1 - m$):
//! $$K(m) = R_F(0, 1-m, 1), \qquad
//!   K(m) - E(m) = \tfrac{m}{3} R_D(0, 1-m, 1),$$
//! so $E(m) = R_F(0,1-m,1) - \tfrac{m}{3} R_D(0,1-m,1)$. Both hold for $0 \le m < 1$;
//! because $1 - m$ enters directly (no $\sqrt{1-m}$ is formed and nothing cancels),
//! they stay accurate as $m \to 1$, where $K \sim \ln(4/\sqrt{1-m})$ and $E \to 1$
//! (the subtraction in $E$ costs at most a factor $K/E$ in relative error, about
//! $3\times10^{-15}$ at $1 - m = 10^{-10}$).
//!
//! ## Algorithm: duplication (B. C. Carlson, *Numerical computation of real or complex
//! elliptic integrals*, Numer. Algorithms 10 (1995) 13-26; DLMF §19.36(i))
//! Each step replaces the arguments by
//! $x \leftarrow (x+\lambda)/4$ (same for $y$, $z$) with
//! $\lambda = \sqrt{x}\sqrt{y} + \sqrt{y}\sqrt{z} + \sqrt{z}\sqrt{x}$, which leaves
//! $R_F$ unchanged and changes $R_D$ by the known term
//! $R_D(x,y,z) = 2R_D(x_1,y_1,z_1) + 3/(\sqrt z (z+\lambda))$. The mean
//! $A = (x+y+z)/3$ for $R_F$, $A = (x+y+3z)/5$ for $R_D$, follows the same rule. The
//! iteration stops at step $n$ once $4^{-n} Q < |A_n|$ with
//! $Q = (3r)^{-1/6}\max_i|A_0 - x_i|$ for $R_F$ and $Q = (r/4)^{-1/6}\max_i|A_0 - x_i|$
//! for $R_D$, $r$ the target relative error (here the machine epsilon). Then, with
//! $X = (A_0 - x)/(4^n A_n)$, $Y = (A_0 - y)/(4^n A_n)$:
//!
//! * $R_F$ (DLMF 19.36.1): $Z = -(X+Y)$, $E_2 = XY - Z^2$, $E_3 = XYZ$,
//!   $$R_F = A_n^{-1/2}\Bigl(1 - \tfrac{E_2}{10} + \tfrac{E_3}{14} + \tfrac{E_2^2}{24}
//!   - \tfrac{3E_2E_3}{44} - \tfrac{5E_2^3}{208} + \tfrac{3E_3^2}{104}
//!   + \tfrac{E_2^2E_3}{16}\Bigr);$$
//! * $R_D$ (Carlson 1995, eqs. 2.28-2.34; DLMF 19.36.2): $Z = -(X+Y)/3$,
//!   $E_2 = XY - 6Z^2$, $E_3 = (3XY - 8Z^2)Z$, $E_4 = 3(XY - Z^2)Z^2$, $E_5 = XYZ^3$,
//!   $$R_D = 4^{-n}A_n^{-3/2}\Bigl(1 - \tfrac{3E_2}{14} + \tfrac{E_3}{6}
//!   + \tfrac{9E_2^2}{88} - \tfrac{3E_4}{22} - \tfrac{9E_2E_3}{52} + \tfrac{3E_5}{26}
//!   - \tfrac{E_2^3}{16} + \tfrac{3E_3^2}{40} + \tfrac{3E_2E_4}{20}
//!   + \tfrac{45E_2^2E_3}{272} - \tfrac{9(E_3E_4 + E_2E_5)}{68}\Bigr)
//!   + 3\sum_{j=0}^{n-1} \frac{4^{-j}}{\sqrt{z_j}\,(z_j + \lambda_j)}.$$
//!
//! Carlson's stopping rule bounds the truncation error of the fifth-order series by $r$;
//! the series is carried to seventh order (the extra terms as in DLMF 19.36.1 and
//! Boost.Math `ellint_rd`), which only adds margin. The series coefficients were checked
//! against two independent implementations (Boost.Math, GeographicLib) and the results
//! against Carlson's published check values and mpmath.
//!
//! ## Complete integrals by the AGM (DLMF §19.8(i))
//! For the complementary modulus $k' = \sqrt{1-m}$ given directly (the Hertz ellipse's
//! axis ratio $b/a$), [`complete_integrals_of_complement`] runs the arithmetic-geometric
//! mean $a_0 = 1$, $b_0 = k'$, $a_{n+1} = (a_n + b_n)/2$, $b_{n+1} = \sqrt{a_n b_n}$,
//! $c_{n+1} = (a_n - b_n)/2 = c_n^2/(4a_{n+1})$, $c_0^2 = m$: $K = \pi/(2a_N)$
//! (DLMF 19.8.5) and $E = K\,(1 - \sum_{n\ge0} 2^{n-1}c_n^2)$ (DLMF 19.8.6). It
//! returns $D = (K - E)/m = R_D(0, k'^2, 1)/3$ summed as
//! $D = K(\tfrac12 + \sum_{n\ge1} 2^{n-1} w_n)$ with $w_n = c_n^2/m$,
//! $w_1 = (1-k')/(4(1+k'))$, $w_{n+1} = w_n c_n^2/(16a_{n+1}^2)$, so that nothing
//! cancels as $m \to 0$. The iteration converges quadratically (7 steps at
//! $k' = 0.02$, against about 12 duplications for each of $R_F$ and $R_D$).

use super::roots::RootError;
use super::tolerance::MAX_ITERATIONS;

/// Target relative error $r$ of the duplication algorithm.
const CARLSON_TOL: f64 = f64::EPSILON;

/// Carlson's symmetric integral of the first kind $R_F(x, y, z)$.
///
/// Requires finite $x, y, z \ge 0$ with at most one of them zero; otherwise
/// [`RootError::InvalidInput`]. Accurate to a few units in the last place.
pub fn carlson_rf(x: f64, y: f64, z: f64) -> Result<f64, RootError> {
    const STEP: &str = "Carlson R_F";
    check_arguments(STEP, [x, y, z], 1)?;
    let a0 = (x + y + z) / 3.0;
    let q = (3.0 * CARLSON_TOL).powf(-1.0 / 6.0) * spread(a0, [x, y, z]);
    let (mut xn, mut yn, mut zn, mut an) = (x, y, z, a0);
    let mut scale = 1.0; // 4^{-n}
    let mut iters = 0;
    while scale * q >= an.abs() {
        if iters == MAX_ITERATIONS {
            return Err(RootError::NoConvergence {
                step: STEP,
                iters,
                residual: scale * q / an.abs(),
            });
        }
        let (sx, sy, sz) = (xn.sqrt(), yn.sqrt(), zn.sqrt());
        let lambda = sx * sy + sy * sz + sz * sx;
        xn = 0.25 * (xn + lambda);
        yn = 0.25 * (yn + lambda);
        zn = 0.25 * (zn + lambda);
        an = 0.25 * (an + lambda);
        scale *= 0.25;
        iters += 1;
    }
    let xx = scale * (a0 - x) / an;
    let yy = scale * (a0 - y) / an;
    let zz = -(xx + yy);
    let e2 = xx * yy - zz * zz;
    let e3 = xx * yy * zz;
    let series = 1.0 - e2 / 10.0 + e3 / 14.0 + e2 * e2 / 24.0
        - 3.0 * e2 * e3 / 44.0
        - 5.0 * e2 * e2 * e2 / 208.0
        + 3.0 * e3 * e3 / 104.0
        + e2 * e2 * e3 / 16.0;
    Ok(series / an.sqrt())
}

/// Carlson's symmetric integral of the second kind $R_D(x, y, z)$.
///
/// Requires finite $x, y \ge 0$ with at most one of them zero and finite $z > 0$;
/// otherwise [`RootError::InvalidInput`].
pub fn carlson_rd(x: f64, y: f64, z: f64) -> Result<f64, RootError> {
    const STEP: &str = "Carlson R_D";
    check_arguments(STEP, [x, y, z], 1)?;
    if z == 0.0 {
        return Err(RootError::InvalidInput {
            step: STEP,
            reason: "the third argument z must be positive".to_string(),
        });
    }
    let a0 = (x + y + 3.0 * z) / 5.0;
    let q = (CARLSON_TOL / 4.0).powf(-1.0 / 6.0) * spread(a0, [x, y, z]);
    let (mut xn, mut yn, mut zn, mut an) = (x, y, z, a0);
    let mut scale = 1.0; // 4^{-n}
    let mut sum = 0.0;
    let mut iters = 0;
    while scale * q >= an.abs() {
        if iters == MAX_ITERATIONS {
            return Err(RootError::NoConvergence {
                step: STEP,
                iters,
                residual: scale * q / an.abs(),
            });
        }
        let (sx, sy, sz) = (xn.sqrt(), yn.sqrt(), zn.sqrt());
        let lambda = sx * sy + sy * sz + sz * sx;
        sum += scale / (sz * (zn + lambda));
        xn = 0.25 * (xn + lambda);
        yn = 0.25 * (yn + lambda);
        zn = 0.25 * (zn + lambda);
        an = 0.25 * (an + lambda);
        scale *= 0.25;
        iters += 1;
    }
    let xx = scale * (a0 - x) / an;
    let yy = scale * (a0 - y) / an;
    let zz = -(xx + yy) / 3.0;
    let xy = xx * yy;
    let z2 = zz * zz;
    let e2 = xy - 6.0 * z2;
    let e3 = (3.0 * xy - 8.0 * z2) * zz;
    let e4 = 3.0 * (xy - z2) * z2;
    let e5 = xy * z2 * zz;
    let series = 1.0 - 3.0 * e2 / 14.0 + e3 / 6.0 + 9.0 * e2 * e2 / 88.0
        - 3.0 * e4 / 22.0
        - 9.0 * e2 * e3 / 52.0
        + 3.0 * e5 / 26.0
        - e2 * e2 * e2 / 16.0
        + 3.0 * e3 * e3 / 40.0
        + 3.0 * e2 * e4 / 20.0
        + 45.0 * e2 * e2 * e3 / 272.0
        - 9.0 * (e3 * e4 + e2 * e5) / 68.0;
    Ok(scale * series / (an * an.sqrt()) + 3.0 * sum)
}

/// Complete elliptic integral of the first kind $K(m) = R_F(0, 1-m, 1)$, parameter
/// $m = k^2$ with $0 \le m < 1$.
///
/// # Example
/// ```
/// use facegear::math::elliptic::{ellip_e, ellip_k};
///
/// // Abramowitz & Stegun, table 17.1 at m = 0.5; K(0) = E(0) = pi / 2.
/// assert!((ellip_k(0.5)? - 1.854_074_677_301_372).abs() < 1e-14);
/// assert!((ellip_e(0.5)? - 1.350_643_881_047_675).abs() < 1e-14);
/// assert!((ellip_k(0.0)? - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
/// # Ok::<(), facegear::math::roots::RootError>(())
/// ```
pub fn ellip_k(m: f64) -> Result<f64, RootError> {
    check_parameter("complete elliptic integral K(m)", m)?;
    carlson_rf(0.0, 1.0 - m, 1.0)
}

/// Complete elliptic integral of the second kind
/// $E(m) = R_F(0,1-m,1) - \tfrac{m}{3} R_D(0,1-m,1)$, parameter $m = k^2$ with
/// $0 \le m < 1$.
pub fn ellip_e(m: f64) -> Result<f64, RootError> {
    check_parameter("complete elliptic integral E(m)", m)?;
    let y = 1.0 - m;
    Ok(carlson_rf(0.0, y, 1.0)? - m / 3.0 * carlson_rd(0.0, y, 1.0)?)
}

/// $(K, D)$ of the complete integrals for the complementary modulus $k' = $ `k_c`
/// ($m = 1 - k'^2$, $0 < k' \le 1$): $K = R_F(0, k'^2, 1)$ and
/// $D = (K - E)/m = R_D(0, k'^2, 1)/3$, by the AGM (module documentation). Accurate to
/// a few units in the last place; no validation (a `k_c` outside $(0, 1]$ gives a
/// meaningless or non-finite result).
///
/// # Example
/// ```
/// use facegear::math::elliptic::{carlson_rd, carlson_rf, complete_integrals_of_complement};
///
/// let k_c = 0.3_f64;
/// let (k, d) = complete_integrals_of_complement(k_c);
/// let y = k_c * k_c;
/// assert!((k / carlson_rf(0.0, y, 1.0)? - 1.0).abs() < 1e-14);
/// assert!((d / (carlson_rd(0.0, y, 1.0)? / 3.0) - 1.0).abs() < 1e-14);
/// # Ok::<(), facegear::math::roots::RootError>(())
/// ```
pub fn complete_integrals_of_complement(k_c: f64) -> (f64, f64) {
    let (mut a, mut b) = (1.0, k_c);
    // c_1 and w_1 = c_1^2 / m, m = (1 - k')(1 + k').
    let mut c = 0.5 * (1.0 - k_c);
    let mut w = (1.0 - k_c) / (4.0 * (1.0 + k_c));
    let mut weight = 1.0; // 2^{n-1} for n = 1
    let mut sum = 0.5; // the n = 0 term 2^{-1} c_0^2 / m
    for _ in 0..MAX_ITERATIONS {
        sum += weight * w;
        let a_next = 0.5 * (a + b);
        b = (a * b).sqrt();
        a = a_next;
        if weight * w <= 0.25 * f64::EPSILON * sum {
            break;
        }
        // c_{n+1} = c_n^2 / (4 a_{n+1}) = c_n^2 / (2 (a_n + b_n)),
        // w_{n+1} = w_n c_n^2 / (4 (a_n + b_n)^2).
        let s = a + b;
        w *= c * c / (4.0 * s * s);
        c = c * c / (2.0 * s);
        weight *= 2.0;
    }
    let k = std::f64::consts::FRAC_PI_2 / a;
    (k, k * sum)
}

/// $\max_i |A_0 - x_i|$.
fn spread(a0: f64, args: [f64; 3]) -> f64 {
    args.iter().map(|v| (a0 - v).abs()).fold(0.0, f64::max)
}

/// Finite, non-negative arguments with at most `max_zeros` of them zero.
fn check_arguments(step: &'static str, args: [f64; 3], max_zeros: usize) -> Result<(), RootError> {
    if let Some(v) = args.iter().find(|v| !(v.is_finite() && **v >= 0.0)) {
        return Err(RootError::InvalidInput {
            step,
            reason: format!(
                "arguments must be finite and non-negative, got {v} in ({}, {}, {})",
                args[0], args[1], args[2]
            ),
        });
    }
    let zeros = args.iter().filter(|v| **v == 0.0).count();
    if zeros > max_zeros {
        return Err(RootError::InvalidInput {
            step,
            reason: format!(
                "at most {max_zeros} argument may be zero, got ({}, {}, {})",
                args[0], args[1], args[2]
            ),
        });
    }
    Ok(())
}

/// $0 \le m < 1$.
fn check_parameter(step: &'static str, m: f64) -> Result<(), RootError> {
    if !(0.0..1.0).contains(&m) {
        return Err(RootError::InvalidInput {
            step,
            reason: format!("the parameter m = k^2 must satisfy 0 <= m < 1, got {m}"),
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{FRAC_PI_2, PI};

    #[test]
    fn carlson_check_values() {
        // Carlson (1995), sec. 3 "Numerical checks"; confirmed with mpmath 1.3.0
        // (elliprf, elliprd at 25 digits).
        crate::assert_near!(
            carlson_rf(1.0, 2.0, 0.0).unwrap(),
            1.311_028_777_146_06,
            rel = 2e-15
        );
        crate::assert_near!(
            carlson_rf(2.0, 3.0, 4.0).unwrap(),
            0.584_082_841_677_151_7,
            rel = 2e-15
        );
        crate::assert_near!(
            carlson_rf(0.5, 1.0, 0.0).unwrap(),
            1.854_074_677_301_372,
            rel = 2e-15
        );
        crate::assert_near!(
            carlson_rd(0.0, 2.0, 1.0).unwrap(),
            1.797_210_352_103_388,
            rel = 2e-15
        );
        crate::assert_near!(
            carlson_rd(2.0, 3.0, 4.0).unwrap(),
            0.165_105_272_942_610_5,
            rel = 2e-15
        );
        // Strongly unbalanced arguments (mpmath): R_F(0, 1e-20, 1), R_D(0, 1e-20, 1).
        crate::assert_near!(
            carlson_rf(0.0, 1e-20, 1.0).unwrap(),
            24.412_145_291_060_35,
            rel = 4e-15
        );
        crate::assert_near!(
            carlson_rd(0.0, 1e-20, 1.0).unwrap(),
            70.236_435_873_181_04,
            rel = 4e-15
        );
    }

    #[test]
    fn carlson_closed_forms() {
        // R_F(x, x, x) = x^{-1/2}, R_D(x, x, x) = x^{-3/2} (DLMF 19.20.1, 19.20.18).
        crate::assert_near!(carlson_rf(4.0, 4.0, 4.0).unwrap(), 0.5, rel = 1e-15);
        crate::assert_near!(carlson_rd(4.0, 4.0, 4.0).unwrap(), 0.125, rel = 1e-15);
        // R_F(0, y, y) = pi / (2 sqrt y), R_D(0, y, y) = 3 pi / (4 y^{3/2}).
        crate::assert_near!(carlson_rf(0.0, 9.0, 9.0).unwrap(), PI / 6.0, rel = 1e-15);
        crate::assert_near!(carlson_rd(0.0, 9.0, 9.0).unwrap(), PI / 36.0, rel = 1e-15);
        // Symmetry of R_D in its first two arguments and homogeneity of degree -1/2.
        crate::assert_near!(
            carlson_rd(3.0, 0.5, 2.0).unwrap(),
            carlson_rd(0.5, 3.0, 2.0).unwrap(),
            rel = 1e-15
        );
        crate::assert_near!(
            carlson_rf(2.0, 6.0, 10.0).unwrap(),
            carlson_rf(1.0, 3.0, 5.0).unwrap() / 2f64.sqrt(),
            rel = 1e-15
        );
    }

    #[test]
    fn carlson_rejects_invalid_arguments() {
        for r in [
            carlson_rf(-1.0, 1.0, 1.0),
            carlson_rf(0.0, 0.0, 1.0),
            carlson_rf(f64::NAN, 1.0, 1.0),
            carlson_rd(1.0, 1.0, 0.0),
            carlson_rd(0.0, 0.0, 1.0),
            carlson_rd(1.0, f64::INFINITY, 1.0),
        ] {
            let e = r.unwrap_err();
            assert!(matches!(e, RootError::InvalidInput { .. }), "{e}");
        }
        let e = ellip_k(1.0).unwrap_err();
        assert!(e.to_string().contains("0 <= m < 1"), "{e}");
        assert!(ellip_e(-0.1).is_err());
        assert!(ellip_e(f64::NAN).is_err());
    }

    #[test]
    fn complete_integrals_at_zero_and_one_half() {
        crate::assert_near!(ellip_k(0.0).unwrap(), FRAC_PI_2, rel = 1e-15);
        crate::assert_near!(ellip_e(0.0).unwrap(), FRAC_PI_2, rel = 1e-15);
        // DLMF / Abramowitz & Stegun table 17.1 values at m = 1/2.
        crate::assert_near!(ellip_k(0.5).unwrap(), 1.854_074_677_301_372, rel = 2e-15);
        crate::assert_near!(ellip_e(0.5).unwrap(), 1.350_643_881_047_675, rel = 2e-15);
    }

    #[test]
    fn agm_integrals_match_carlson() {
        // The AGM against the duplication algorithm, K = R_F(0, k'^2, 1) and
        // D = R_D(0, k'^2, 1) / 3, from nearly degenerate to circular.
        for k_c in [
            1e-10,
            1e-4,
            3.459e-4,
            0.021_774,
            0.3,
            0.5,
            0.9,
            1.0 - 1e-6,
            1.0 - 1e-12,
            1.0,
        ] {
            let (k, d) = complete_integrals_of_complement(k_c);
            let y = k_c * k_c;
            crate::assert_near!(k, carlson_rf(0.0, y, 1.0).unwrap(), rel = 4e-15);
            crate::assert_near!(d, carlson_rd(0.0, y, 1.0).unwrap() / 3.0, rel = 4e-15);
        }
        // Circular limit K = pi/2, D = pi/4 (R_D(0, 1, 1) = 3 pi / 4).
        let (k, d) = complete_integrals_of_complement(1.0);
        crate::assert_near!(k, FRAC_PI_2, rel = 1e-16);
        crate::assert_near!(d, PI / 4.0, rel = 1e-16);
        // Legendre's relation with E = K - m D (DLMF 19.7.1), on the AGM alone.
        for k_c in [0.01_f64, 0.3, 0.7] {
            let kp = (1.0 - k_c * k_c).sqrt();
            let ((k, d), (kc, dc)) = (
                complete_integrals_of_complement(k_c),
                complete_integrals_of_complement(kp),
            );
            let (e, ec) = (k - (1.0 - k_c * k_c) * d, kc - k_c * k_c * dc);
            crate::assert_near!(e * kc + ec * k - k * kc, FRAC_PI_2, rel = 5e-15);
        }
    }

    #[test]
    fn agm_integrals_match_tabulated_values() {
        // Abramowitz & Stegun Table 17.1 (K(m), E(m) at m = 0.1, 0.5, 0.9, 0.99, checked
        // with mpmath 1.3.0 at 30 digits), from k' = sqrt(1 - m): E = K - m D.
        for (m, k_ref, e_ref) in [
            (0.1, 1.612_441_348_720_219_4, 1.530_757_636_897_763_2),
            (0.5, 1.854_074_677_301_371_9, 1.350_643_881_047_675_5),
            (0.9, 2.578_092_113_348_173_2, 1.104_774_732_704_073_3),
            (0.99, 3.695_637_362_989_874_7, 1.015_993_545_025_224),
        ] {
            let (k, d) = complete_integrals_of_complement((1.0_f64 - m).sqrt());
            crate::assert_near!(k, k_ref, rel = 4e-15);
            crate::assert_near!(k - m * d, e_ref, rel = 4e-15);
        }
    }

    #[test]
    fn legendre_relation() {
        // E(m) K(1-m) + E(1-m) K(m) - K(m) K(1-m) = pi/2 (DLMF 19.7.1).
        for m in [1e-6, 0.01, 0.1, 0.25, 0.5, 0.7, 0.9, 0.999, 1.0 - 1e-9] {
            let (k, e) = (ellip_k(m).unwrap(), ellip_e(m).unwrap());
            let (kc, ec) = (ellip_k(1.0 - m).unwrap(), ellip_e(1.0 - m).unwrap());
            crate::assert_near!(e * kc + ec * k - k * kc, FRAC_PI_2, rel = 5e-15);
        }
    }

    #[test]
    fn logarithmic_limit_near_one() {
        // K ~ ln(4/k') + (k'^2/4)(ln(4/k') - 1), E ~ 1 + (k'^2/2)(ln(4/k') - 1/2)
        // (Abramowitz & Stegun 17.3.26, 17.3.36), k'^2 = 1 - m.
        for m1 in [1e-8_f64, 1e-10, 1e-14] {
            let m = 1.0 - m1;
            let l = (4.0 / (1.0 - m).sqrt()).ln();
            let k = ellip_k(m).unwrap();
            let e = ellip_e(m).unwrap();
            crate::assert_near!(k, l, rel = 1e-6);
            crate::assert_near!(k, l + (1.0 - m) / 4.0 * (l - 1.0), rel = 1e-14);
            crate::assert_near!(e, 1.0 + (1.0 - m) / 2.0 * (l - 0.5), rel = 1e-14);
        }
        // mpmath 1.3.0 (30 digits) at the exactly representable 1 - m = 2^-33 = 1.164e-10:
        // K = 12.8232228407030893, E = 1.00000000071730598. E = R_F - (m/3) R_D cancels
        // about K/E in relative terms, so its error is a few K ulp here.
        let m = 1.0 - 2f64.powi(-33);
        crate::assert_near!(ellip_k(m).unwrap(), 12.823_222_840_703_089, rel = 2e-15);
        crate::assert_near!(ellip_e(m).unwrap(), 1.000_000_000_717_306, rel = 6e-15);
    }
}
