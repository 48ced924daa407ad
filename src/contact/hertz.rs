//! Hertz theory of the elliptical contact of two elastic bodies.
//!
//! ## Geometry
//! Near the contact point the gap between the undeformed surfaces is
//! $$h = A x^2 + B y^2 = \tfrac12\left(\kappa_2 x^2 + \kappa_1 y^2\right),
//!   \qquad \kappa_1 \ge \kappa_2 > 0,$$
//! with $\kappa_{1,2}$ the principal relative curvatures (1/mm, the eigenvalues of the
//! difference of the two surfaces' curvature tensors): $A = \kappa_2/2 \le B = \kappa_1/2$.
//! The contact ellipse has its major semi-axis $a$ along $x$, the direction of the
//! *smaller* relative curvature, and its minor semi-axis $b$ along $y$.
//!
//! ## Elastic constants
//! $$\frac{1}{E^*} = \frac{1-\nu_1^2}{E_1} + \frac{1-\nu_2^2}{E_2}.$$
//!
//! ## Hertz solution (K. L. Johnson, *Contact Mechanics*, 1985, §3.5 for the ellipsoidal
//! pressure and its displacements, §4.2 for the Hertz contact of general profiles)
//! The pressure is semi-ellipsoidal,
//! $$p = p_0\sqrt{1 - x^2/a^2 - y^2/b^2}, \qquad P = \tfrac23\pi a b\, p_0,$$
//! and matching its surface displacement to $\delta - h$ inside the ellipse gives, with
//! $k = b/a$, $e^2 = 1 - k^2$ and the complete integrals $K = K(e^2)$, $E = E(e^2)$ of
//! parameter $m = e^2$,
//! $$A = \frac{p_0 b}{E^* a^2 e^2}\,\bigl[K - E\bigr], \qquad
//!   B = \frac{p_0 b}{E^* a^2 e^2}\,\Bigl[\frac{a^2}{b^2}E - K\Bigr], \qquad
//!   \delta = \frac{p_0 b}{E^*}\,K .$$
//! Their ratio fixes the shape,
//! $$\frac{B}{A} = \frac{(a/b)^2 E - K}{K - E}$$
//! (the same equation is in A. P. Boresi and R. J. Schmidt, *Advanced Mechanics of
//! Materials*, ch. "Contact stresses", table of the parameters of the elliptical
//! contact), and their sum, $A + B = p_0 E/(E^* b)$, with the load gives the size:
//! $$b = \left[\frac{3 k E P}{2\pi E^* (A+B)}\right]^{1/3}, \quad a = \frac{b}{k}, \quad
//!   p_0 = \frac{3P}{2\pi a b}, \quad \bar p = \frac{P}{\pi a b}, \quad
//!   \delta = \frac{p_0 b K}{E^*} = \frac{K}{E}\, b^2 (A+B).$$
//! In Timoshenko & Goodier's form (*Theory of Elasticity*, §140)
//! $a = m\,[3P/(4E^*(A+B))]^{1/3}$, $b = n\,[\dots]^{1/3}$ with
//! $m = (2E/(\pi k^2))^{1/3}$, $n = k\,m$, tabulated against
//! $\cos\theta = (B-A)/(B+A)$.
//!
//! ## Solving for the shape
//! With $K - E = \tfrac{e^2}{3}R_D(0,k^2,1)$ and $K = R_F(0,k^2,1)$ (DLMF §19.25(i),
//! see [`crate::math::elliptic`]) the shape equation becomes
//! $$\frac{B}{A} = \frac{3R_F(0,k^2,1)/R_D(0,k^2,1) - 1}{k^2} = \frac{K - D}{D k^2},
//!   \qquad D = \frac{K - E}{e^2},$$
//! which has no $0/0$ as $k \to 1$ and needs no $1 - k^2$ rounding as $k \to 0$.
//! $K$ and $D$ come from the arithmetic-geometric mean started at $k$ itself
//! ([`crate::math::elliptic::complete_integrals_of_complement`], 7 square roots at
//! $k = 0.02$). The equation is solved for $\ln k \in [\ln(1/(2B/A)),\, 0]$ (a sign
//! change is guaranteed there) by Newton's method with the analytic slope, started
//! from Hamrock & Brewe's fit (refined for $B/A \ge 10$ by the small-$k$ limit,
//! [`axis_ratio_guess`]) and safeguarded by bisection, to rounding: $k$ to a relative
//! accuracy of a few $10^{-16}$ for curvature ratios up to $10^9$ (face gears have
//! $B/A \approx 450$), in 3 evaluations there (5 from Hamrock & Brewe's fit alone). (Brent's method on Carlson's duplication,
//! used before, stopped at $10^{-13}$ in $\ln k$, so its results differ from these by
//! less than that; it took 65 % of `benches/tca_cycle.rs`, about 11 us a position.)
//!
//! ## Nearly circular contact
//! For $B/A - 1 \le$ [`CIRCULAR_RATIO_TOL`] the circular closed form (the limit
//! $k \to 1$, $K, E \to \pi/2$) is used:
//! $$a = b = \left(\frac{3PR}{4E^*}\right)^{1/3}, \quad R = \frac{1}{A+B}, \quad
//!   p_0 = \frac{3P}{2\pi a^2}, \quad \delta = \frac{a^2}{R}$$
//! (Johnson §4.2(a)); the elliptical branch joins it continuously.
//!
//! ## Unloaded ("geometric") ellipse
//! For a given approach $\delta$ the undeformed surfaces interpenetrate inside
//! $A x^2 + B y^2 = \delta$, whose full axes are
//! $2\sqrt{2\delta/\kappa_2}$ (major) and $2\sqrt{2\delta/\kappa_1}$ (minor), as in
//! Litvin's contact-ellipse construction: [`approach_ellipse`].

use crate::math::RootError;
use crate::math::elliptic::complete_integrals_of_complement;
use crate::math::tolerance::MAX_ITERATIONS;
use std::f64::consts::PI;

/// Curvature ratios with $B/A - 1$ at or below this are solved as circular contacts.
pub const CIRCULAR_RATIO_TOL: f64 = 1e-9;

/// Isotropic elastic constants of one body.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactMaterial {
    /// Young's modulus $E$ (MPa).
    pub youngs_modulus: f64,
    /// Poisson's ratio $\nu$.
    pub poisson_ratio: f64,
}

/// Inputs of one Hertz contact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HertzInput {
    /// Larger principal relative curvature $\kappa_1 = 2B$ (1/mm), in the direction of
    /// the minor axis.
    pub curvature_1: f64,
    /// Smaller principal relative curvature $\kappa_2 = 2A$ (1/mm),
    /// $0 < \kappa_2 \le \kappa_1$, in the direction of the major axis.
    pub curvature_2: f64,
    /// Normal load $P$ (N).
    pub load: f64,
    /// Contact modulus $E^*$ (MPa), see [`contact_modulus`].
    pub contact_modulus: f64,
}

/// The Hertz solution of one contact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HertzContact {
    /// Major semi-axis $a$ (mm), along the direction of the smaller relative curvature.
    pub a: f64,
    /// Minor semi-axis $b$ (mm).
    pub b: f64,
    /// Peak pressure $p_0 = 3P/(2\pi a b)$ (MPa).
    pub p_max: f64,
    /// Mutual approach $\delta$ of distant points of the two bodies (mm).
    pub approach: f64,
    /// Eccentricity $e = \sqrt{1 - (b/a)^2}$ of the contact ellipse.
    pub eccentricity: f64,
    /// Mean pressure $P/(\pi a b) = \tfrac23 p_0$ (MPa).
    pub mean_pressure: f64,
}

/// Why a Hertz contact could not be solved.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum HertzError {
    /// A principal relative curvature is zero, negative or not finite.
    #[error(
        "invalid Hertz input: `{field}` must be a positive, finite relative curvature (1/mm); \
         got curvature_1 = {curvature_1}, curvature_2 = {curvature_2}"
    )]
    NonPositiveCurvature {
        field: &'static str,
        curvature_1: f64,
        curvature_2: f64,
    },
    /// The curvatures are given in the wrong order.
    #[error(
        "invalid Hertz input: `curvature_1` = {curvature_1} must be the larger principal \
         relative curvature, but `curvature_2` = {curvature_2} is larger"
    )]
    CurvatureOrder { curvature_1: f64, curvature_2: f64 },
    /// The normal load is zero, negative or not finite.
    #[error("invalid Hertz input: `load` = {load} N must be positive and finite")]
    InvalidLoad { load: f64 },
    /// An elastic constant is out of range or not finite.
    #[error("invalid elastic constant: `{field}` = {value}: {reason}")]
    InvalidModulus {
        field: &'static str,
        value: f64,
        reason: &'static str,
    },
    /// The root find for the ellipse shape $b/a$ failed.
    #[error("{step}: no solution for the curvature ratio B/A = {curvature_ratio:e}: {source}")]
    NoConvergence {
        step: &'static str,
        curvature_ratio: f64,
        source: RootError,
    },
    /// A result overflowed or underflowed (inputs far outside the physical range).
    #[error(
        "Hertz result `{quantity}` = {value} is not a positive finite number: inputs out of range"
    )]
    OutOfRange { quantity: &'static str, value: f64 },
}

/// Contact modulus $E^*$ (MPa): $1/E^* = (1-\nu_1^2)/E_1 + (1-\nu_2^2)/E_2$.
///
/// No validation: invalid constants give a non-positive or non-finite value, which
/// [`hertz_elliptical`] rejects. Use [`checked_contact_modulus`] to be told which
/// constant is wrong.
pub fn contact_modulus(a: &ContactMaterial, b: &ContactMaterial) -> f64 {
    let compliance = (1.0 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus
        + (1.0 - b.poisson_ratio * b.poisson_ratio) / b.youngs_modulus;
    1.0 / compliance
}

/// [`contact_modulus`] after checking both materials: $E$ positive and finite,
/// $-1 < \nu \le 1/2$.
pub fn checked_contact_modulus(
    a: &ContactMaterial,
    b: &ContactMaterial,
) -> Result<f64, HertzError> {
    for m in [a, b] {
        if !(m.youngs_modulus.is_finite() && m.youngs_modulus > 0.0) {
            return Err(HertzError::InvalidModulus {
                field: "youngs_modulus",
                value: m.youngs_modulus,
                reason: "must be positive and finite (MPa)",
            });
        }
        if !(m.poisson_ratio > -1.0 && m.poisson_ratio <= 0.5) {
            return Err(HertzError::InvalidModulus {
                field: "poisson_ratio",
                value: m.poisson_ratio,
                reason: "must satisfy -1 < nu <= 0.5",
            });
        }
    }
    Ok(contact_modulus(a, b))
}

/// Hertz solution of an elliptical (or circular) contact, exact in the complete
/// elliptic integrals; see the module documentation for the equations.
///
/// # Example
/// A steel ball of radius R = 10 mm on a steel flat under P = 100 N: the circular
/// contact of Johnson's eq. (4.22), $a = (3PR/4E^*)^{1/3}$, $p_0 = 3P/(2\pi a^2)$,
/// $\delta = a^2/R$.
/// ```
/// use facegear::contact::{ContactMaterial, HertzInput, contact_modulus, hertz_elliptical};
///
/// let steel = ContactMaterial { youngs_modulus: 210_000.0, poisson_ratio: 0.3 };
/// let e_star = contact_modulus(&steel, &steel);
/// assert!((e_star - 210_000.0 / (2.0 * (1.0 - 0.09))).abs() < 1e-9);
/// let (r, p) = (10.0, 100.0);
/// let h = hertz_elliptical(&HertzInput {
///     curvature_1: 1.0 / r,
///     curvature_2: 1.0 / r,
///     load: p,
///     contact_modulus: e_star,
/// })?;
/// let a = (3.0 * p * r / (4.0 * e_star)).cbrt();
/// assert!((h.a / a - 1.0).abs() < 1e-9 && (h.b / a - 1.0).abs() < 1e-9);
/// assert!((h.p_max / (3.0 * p / (2.0 * std::f64::consts::PI * a * a)) - 1.0).abs() < 1e-9);
/// assert!((h.approach / (a * a / r) - 1.0).abs() < 1e-9);
/// # Ok::<(), facegear::contact::HertzError>(())
/// ```
pub fn hertz_elliptical(input: &HertzInput) -> Result<HertzContact, HertzError> {
    let &HertzInput {
        curvature_1,
        curvature_2,
        load,
        contact_modulus,
    } = input;
    for (field, c) in [("curvature_1", curvature_1), ("curvature_2", curvature_2)] {
        if !(c.is_finite() && c > 0.0) {
            return Err(HertzError::NonPositiveCurvature {
                field,
                curvature_1,
                curvature_2,
            });
        }
    }
    if curvature_1 < curvature_2 {
        return Err(HertzError::CurvatureOrder {
            curvature_1,
            curvature_2,
        });
    }
    if !(load.is_finite() && load > 0.0) {
        return Err(HertzError::InvalidLoad { load });
    }
    if !(contact_modulus.is_finite() && contact_modulus > 0.0) {
        return Err(HertzError::InvalidModulus {
            field: "contact_modulus",
            value: contact_modulus,
            reason: "must be positive and finite (MPa)",
        });
    }

    let sum = 0.5 * (curvature_1 + curvature_2); // A + B
    let ratio = curvature_1 / curvature_2; // B / A
    let contact = if ratio - 1.0 <= CIRCULAR_RATIO_TOL {
        let a = (3.0 * load / (4.0 * contact_modulus * sum)).cbrt();
        let p_max = 3.0 * load / (2.0 * PI * a * a);
        HertzContact {
            a,
            b: a,
            p_max,
            approach: a * a * sum,
            eccentricity: 0.0,
            mean_pressure: load / (PI * a * a),
        }
    } else {
        let k = axis_ratio(ratio)?;
        let (k_int, e_int) = complete_integrals_of_axis_ratio(k);
        let b = (3.0 * k * e_int * load / (2.0 * PI * contact_modulus * sum)).cbrt();
        let a = b / k;
        let p_max = 3.0 * load / (2.0 * PI * a * b);
        HertzContact {
            a,
            b,
            p_max,
            approach: p_max * b * k_int / contact_modulus,
            eccentricity: ((1.0 - k) * (1.0 + k)).sqrt(),
            mean_pressure: load / (PI * a * b),
        }
    };
    for (quantity, value) in [
        ("a", contact.a),
        ("b", contact.b),
        ("p_max", contact.p_max),
        ("approach", contact.approach),
        ("mean_pressure", contact.mean_pressure),
    ] {
        if !(value.is_finite() && value > 0.0) {
            return Err(HertzError::OutOfRange { quantity, value });
        }
    }
    Ok(contact)
}

/// Full axes (major, minor) in mm of the unloaded contact ellipse for an approach
/// $\delta$ (mm): $(2\sqrt{2\delta/\kappa_2},\ 2\sqrt{2\delta/\kappa_1})$.
///
/// Inputs are expected positive (`curvature_1 >= curvature_2 > 0`, `approach >= 0`);
/// a zero curvature gives an infinite axis (line contact), negative inputs NaN.
///
/// # Example
/// ```
/// use facegear::contact::approach_ellipse;
///
/// // The gap (k2 x^2 + k1 y^2) / 2 equals the approach on the ellipse's boundary.
/// let (k1, k2, delta) = (0.2, 0.01, 0.00635);
/// let (major, minor) = approach_ellipse(k1, k2, delta);
/// assert!((0.5 * k2 * (major / 2.0).powi(2) - delta).abs() < 1e-15);
/// assert!((0.5 * k1 * (minor / 2.0).powi(2) - delta).abs() < 1e-15);
/// // The axes' ratio is sqrt(k1 / k2).
/// assert!((major / minor - (k1 / k2).sqrt()).abs() < 1e-12);
/// ```
pub fn approach_ellipse(curvature_1: f64, curvature_2: f64, approach: f64) -> (f64, f64) {
    (
        2.0 * (2.0 * approach / curvature_2).sqrt(),
        2.0 * (2.0 * approach / curvature_1).sqrt(),
    )
}

const STEP_SHAPE: &str = "Hertz contact ellipse shape b/a";

/// $k = b/a \in (0, 1)$ solving $B/A = (3R_F(0,k^2,1)/R_D(0,k^2,1) - 1)/k^2$ for
/// `ratio` $= B/A > 1$: Newton's method in $t = \ln k$ with the analytic slope
/// ([`shape_and_slope`]), from Hamrock & Brewe's fit $a/b \approx 1.0339\,(B/A)^{0.636}$
/// (B. J. Hamrock, D. Brewe, *Simplified solution for stresses and deformations*, ASME
/// J. Lubr. Technol. 105 (1983) 171-177), safeguarded by bisection in the bracket
/// $[\ln(1/(2B/A)), 0]$ (the root lies inside it, module documentation). Converged
/// when a Newton step is below [`SHAPE_STEP_TOL`] (the error left is the square of
/// that step times a factor of order one, i.e. rounding) or the bracket is down to
/// rounding.
fn axis_ratio(ratio: f64) -> Result<f64, HertzError> {
    let (mut lo, mut hi) = ((0.5 / ratio).ln(), 0.0);
    let guess = axis_ratio_guess(ratio).ln();
    let mut t = if guess > lo && guess < hi {
        guess
    } else {
        0.5 * (lo + hi)
    };
    for _ in 0..MAX_ITERATIONS {
        let (shape, slope) = shape_and_slope(t.exp());
        let f = shape - ratio;
        if !f.is_finite() {
            return Err(HertzError::NoConvergence {
                step: STEP_SHAPE,
                curvature_ratio: ratio,
                source: RootError::InvalidInput {
                    step: STEP_SHAPE,
                    reason: format!("non-finite shape function at ln(b/a) = {t}"),
                },
            });
        }
        // B/A falls as k = b/a grows.
        if f > 0.0 {
            lo = t;
        } else if f < 0.0 {
            hi = t;
        } else {
            return Ok(t.exp());
        }
        let newton = t - f / slope;
        if newton > lo && newton < hi {
            let step = newton - t;
            t = newton;
            if step.abs() <= SHAPE_STEP_TOL {
                return Ok(t.exp());
            }
        } else if hi - lo <= 4.0 * f64::EPSILON * lo.abs().max(1.0) {
            // The bracket is down to rounding (the Newton step fell outside it).
            return Ok(t.exp());
        } else {
            t = 0.5 * (lo + hi);
        }
    }
    Err(HertzError::NoConvergence {
        step: STEP_SHAPE,
        curvature_ratio: ratio,
        source: RootError::NoConvergence {
            step: STEP_SHAPE,
            iters: MAX_ITERATIONS,
            residual: hi - lo,
        },
    })
}

/// A Newton step in $\ln(b/a)$ below this ends the shape solve: the error left after
/// a step $s$ is about $|f''/(2f')|\,s^2$, and that factor is about 0.9 (the iterates
/// at $B/A = 444$ to 600), so $10^{-16}$, rounding.
const SHAPE_STEP_TOL: f64 = 1e-8;

/// Curvature ratios from which [`axis_ratio_guess`] refines Hamrock & Brewe's fit
/// (below, the small-$k$ limit is the poorer start).
const SMALL_K_RATIO: f64 = 10.0;

/// Newton's start for $k = b/a$: Hamrock & Brewe's fit $k \approx (B/A)^{-0.636}/1.0339$,
/// and for $B/A \ge$ [`SMALL_K_RATIO`] two fixed-point steps of the shape equation's
/// small-$k$ limit. With $L = \ln(4/k)$, $K = L + O(k^2 L)$ and $E = 1 + O(k^2 L)$
/// (DLMF 19.12.1-2), so $B/A = (E/k^2 - K)/(K - E) \approx (1/k^2 - L)/(L - 1)$, i.e.
/// $k = (B/A\,(L - 1) + L)^{-1/2}$: within $6\cdot10^{-3}$ in $\ln k$ for
/// $B/A = 10^2$ to $10^9$ (Hamrock & Brewe's fit alone: 0.13 at 444).
fn axis_ratio_guess(ratio: f64) -> f64 {
    let mut k = (-0.636 * ratio.ln()).exp() / 1.0339;
    if ratio >= SMALL_K_RATIO {
        for _ in 0..2 {
            let l = (4.0 / k).ln();
            k = 1.0 / (ratio * (l - 1.0) + l).sqrt();
        }
    }
    k
}

/// $B/A$ of a contact ellipse with axis ratio $k = b/a$ and its slope
/// $d(B/A)/d\ln k$. With $K = R_F(0,k^2,1)$ and $D = R_D(0,k^2,1)/3 = (K-E)/e^2$
/// ([`complete_integrals_of_complement`]), $B/A = (K - D)/(D k^2)$, and
/// $dK/dk = -(K - D)/k$, $dD/dk = (kD - (K-D)/k)/e^2$ (from DLMF 19.4.1 with
/// $m = e^2 = 1 - k^2$).
fn shape_and_slope(k: f64) -> (f64, f64) {
    let (kk, d) = complete_integrals_of_complement(k);
    let k2 = k * k;
    let n = kk - d;
    let m = (1.0 - k) * (1.0 + k);
    let dk = -n / k;
    let dd = (k * d - n / k) / m;
    let den = d * k2;
    let ds_dk = ((dk - dd) * den - n * (dd * k2 + 2.0 * k * d)) / (den * den);
    (n / den, k * ds_dk)
}

/// $(K(e^2), E(e^2))$ for $e^2 = 1 - k^2$: $E = K - e^2 D$
/// ([`complete_integrals_of_complement`]).
fn complete_integrals_of_axis_ratio(k: f64) -> (f64, f64) {
    let (kk, d) = complete_integrals_of_complement(k);
    (kk, kk - (1.0 - k) * (1.0 + k) * d)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{ellip_e, ellip_k};

    /// $B/A$ of the axis ratio $k$ by Carlson's duplication (the former solver's
    /// shape function), the reference of the AGM's.
    fn carlson_shape(k: f64) -> f64 {
        let k2 = k * k;
        let rf = crate::math::carlson_rf(0.0, k2, 1.0).unwrap();
        let rd = crate::math::carlson_rd(0.0, k2, 1.0).unwrap();
        (3.0 * rf / rd - 1.0) / k2
    }

    #[test]
    fn shape_equation_matches_legendre_form() {
        // (K - D) / (D k^2) by the AGM against [(a/b)^2 E - K] / (K - E) with K(m), E(m)
        // by Carlson's duplication, and against (3 R_F / R_D - 1) / k^2.
        for k in [0.9, 0.5, 0.1, 0.021_774, 0.01, 3.4595e-4] {
            let m = 1.0 - k * k;
            let (kk, ee) = (ellip_k(m).unwrap(), ellip_e(m).unwrap());
            let legendre = (ee / (k * k) - kk) / (kk - ee);
            let (shape, slope) = shape_and_slope(k);
            crate::assert_near!(shape, legendre, rel = 1e-10);
            crate::assert_near!(shape, carlson_shape(k), rel = 1e-14);
            // The slope d(B/A)/d ln k against a central difference of the shape.
            let h = 1e-5_f64;
            let fd = (carlson_shape(k * h.exp()) - carlson_shape(k * (-h).exp())) / (2.0 * h);
            crate::assert_near!(slope, fd, rel = 1e-8);
        }
        crate::assert_near!(shape_and_slope(1.0).0, 1.0, 1e-15);
    }

    #[test]
    fn axis_ratio_solves_the_shape_equation_over_the_range() {
        for ratio in [
            1.0 + 2e-9,
            1.0 + 1e-6,
            1.5,
            13.928,
            444.0,
            500.0,
            1e4,
            1e6,
            1e9,
        ] {
            let k = axis_ratio(ratio).unwrap();
            assert!(k > 0.0 && k < 1.0, "ratio {ratio}: k = {k}");
            // The residual in Carlson's form: B/A is found to rounding (its slope in
            // ln k is about -2 B/A, so 1e-14 relative in B/A is 5e-15 in k).
            crate::assert_near!(carlson_shape(k), ratio, rel = 1e-13);
        }
        // The refined start lies within 6e-3 of the root in ln k on face gears' ratios.
        for ratio in [100.0, 444.0, 1e4, 1e9] {
            let err = (axis_ratio_guess(ratio) / axis_ratio(ratio).unwrap()).ln();
            assert!(err.abs() < 6e-3, "ratio {ratio}: ln error {err}");
        }
        // mpmath 1.3.0 (30 digits, bisection on the Legendre form): B/A = 500 and 1e6.
        crate::assert_near!(
            axis_ratio(500.0).unwrap(),
            0.021_774_081_019_543_5,
            rel = 1e-14
        );
        crate::assert_near!(
            axis_ratio(1e6).unwrap(),
            3.459_500_384_477_39e-4,
            rel = 1e-14
        );
    }

    #[test]
    fn face_gear_geometric_ellipse() {
        // face-gear-geometry.md, "Contact ellipse": 0.2215 and 0.000449 1/mm,
        // delta = 0.00635 mm -> 10.64 x 0.479 mm.
        let (major, minor) = approach_ellipse(0.2215, 0.000449, 0.00635);
        crate::assert_near!(major, 10.64, rel = 0.01);
        crate::assert_near!(minor, 0.479, rel = 0.01);
    }

    #[test]
    fn checked_modulus_names_the_bad_constant() {
        let steel = ContactMaterial {
            youngs_modulus: 206_000.0,
            poisson_ratio: 0.3,
        };
        let e = checked_contact_modulus(&steel, &steel).unwrap();
        crate::assert_near!(e, 206_000.0 / (2.0 * (1.0 - 0.09)), rel = 1e-15);
        crate::assert_near!(e, contact_modulus(&steel, &steel), rel = 1e-15);
        let bad = ContactMaterial {
            poisson_ratio: 0.7,
            ..steel
        };
        let err = checked_contact_modulus(&steel, &bad).unwrap_err();
        assert!(err.to_string().contains("`poisson_ratio` = 0.7"), "{err}");
        let bad = ContactMaterial {
            youngs_modulus: f64::NAN,
            ..steel
        };
        let err = checked_contact_modulus(&bad, &steel).unwrap_err();
        assert!(err.to_string().contains("`youngs_modulus`"), "{err}");
    }
}
