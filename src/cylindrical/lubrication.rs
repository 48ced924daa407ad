//! Lubrication regime of a gear contact and the wear coefficient it selects (seeds
//! 000/001, after Flodin & Andersson).
//!
//! ## Film thickness: Dowson-Higginson, line contact
//! $$H_{min} = \frac{h_{min}}{R} = 2.65\, U^{0.70} G^{0.54} W^{-0.13}, \quad
//!   U = \frac{\eta_0 u}{E' R},\ G = \alpha E',\ W = \frac{w'}{E' R}$$
//! (Dowson & Higginson, *Elasto-hydrodynamic Lubrication*, Pergamon 1966/1977; as
//! quoted in Hamrock, *Fundamentals of Fluid Film Lubrication*, 1994, and in the seeds'
//! wear model). $R$ the equivalent radius of the two flanks in the transverse section,
//! $u = (u_1 + u_2)/2$ the mean entraining (rolling) speed, $\eta_0$ the dynamic viscosity
//! at inlet temperature and ambient pressure, $\alpha$ the pressure-viscosity
//! coefficient, $w'$ the normal load per unit face width, and the reduced modulus
//! $1/E' = \tfrac12\left[(1-\nu_1^2)/E_1 + (1-\nu_2^2)/E_2\right]$ (so $E' = 2E^*$ of
//! [`crate::contact::hertz`]). Written out, $h_{min} = 2.65\,\alpha^{0.54}(\eta_0
//! u)^{0.70} R^{0.43} E'^{-0.03} w'^{-0.13}$: the film hardly depends on load or modulus.
//! Hamrock-Dowson is the point-contact alternative; it is not used here.
//!
//! Units: $\eta_0$ in MPa s (1 Pa s = 1e-6 MPa s), $\alpha$ in 1/MPa (1e-8 1/Pa =
//! 0.01 1/MPa), $u$ mm/s, $R$ mm, $w'$ N/mm, $E'$ MPa; $h_{min}$ in mm.
//!
//! ## Regime
//! Composite roughness $R_{rms} = \sqrt{R_{q1}^2 + R_{q2}^2}$, film ratio
//! $\lambda = h_{min}/R_{rms}$, and (seed 001 §1.3)
//! $$k_w = \begin{cases} k_{w0} & \lambda < 0.5 \text{ (boundary)}\\
//!   2 k_{w0} (4 - \lambda)/7 & 0.5 \le \lambda \le 4 \text{ (mixed)}\\
//!   0 & \lambda > 4 \text{ (full film)}\end{cases}$$
//! continuous at both thresholds ($2(4-0.5)/7 = 1$, $2(4-4)/7 = 0$).

use super::CylindricalError;
use crate::contact::hertz::{ContactMaterial, checked_contact_modulus};
use crate::math::InvalidValue;

const STEP: &str = "lubrication";

fn positive(field: &'static str, v: f64) -> Result<f64, CylindricalError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(CylindricalError::Invalid(InvalidValue {
            part: STEP,
            field,
            value: v,
            expected: "positive and finite",
        }))
    }
}

/// Lubricant properties (mm-N-s units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lubricant {
    /// Dynamic viscosity $\eta_0$ at the inlet temperature, MPa s.
    pub viscosity: f64,
    /// Pressure-viscosity coefficient $\alpha$, 1/MPa.
    pub pressure_viscosity: f64,
}

/// One line contact for the film formula.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LineContact {
    /// Equivalent radius $R$, mm.
    pub equivalent_radius: f64,
    /// Mean entraining speed $u = (u_1 + u_2)/2$, mm/s.
    pub entraining_speed: f64,
    /// Normal load per unit face width $w'$, N/mm.
    pub load_per_width: f64,
    /// Elastic constants of the two bodies.
    pub materials: [ContactMaterial; 2],
}

/// Reduced modulus $E' = 2/[(1-\nu_1^2)/E_1 + (1-\nu_2^2)/E_2]$, MPa.
///
/// # Errors
/// [`CylindricalError::Failed`] naming the invalid constant.
pub fn reduced_modulus(a: &ContactMaterial, b: &ContactMaterial) -> Result<f64, CylindricalError> {
    checked_contact_modulus(a, b)
        .map(|e_star| 2.0 * e_star)
        .map_err(|e| CylindricalError::Failed {
            step: STEP,
            reason: e.to_string(),
        })
}

/// Dowson-Higginson minimum film thickness $h_{min}$, mm.
///
/// # Errors
/// [`CylindricalError::Failed`] naming the first input that is not positive and finite.
pub fn dowson_higginson_h_min(lub: &Lubricant, c: &LineContact) -> Result<f64, CylindricalError> {
    let eta = positive("viscosity", lub.viscosity)?;
    let alpha = positive("pressure_viscosity", lub.pressure_viscosity)?;
    let r = positive("equivalent_radius", c.equivalent_radius)?;
    let u = positive("entraining_speed", c.entraining_speed)?;
    let w = positive("load_per_width", c.load_per_width)?;
    let e = reduced_modulus(&c.materials[0], &c.materials[1])?;
    let speed = eta * u / (e * r);
    let material = alpha * e;
    let load = w / (e * r);
    Ok(r * 2.65 * speed.powf(0.70) * material.powf(0.54) * load.powf(-0.13))
}

/// Composite roughness $\sqrt{R_{q1}^2 + R_{q2}^2}$ of the two flanks (mm in, mm out).
pub fn composite_roughness(rq1: f64, rq2: f64) -> f64 {
    rq1.hypot(rq2)
}

/// The lubrication regime by film ratio.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LubricationRegime {
    /// $\lambda < 0.5$.
    Boundary,
    /// $0.5 \le \lambda \le 4$.
    Mixed,
    /// $\lambda > 4$.
    FullFilm,
}

/// Lower end of the mixed regime.
pub const MIXED_LAMBDA: f64 = 0.5;
/// Upper end of the mixed regime.
pub const FULL_FILM_LAMBDA: f64 = 4.0;

/// The film ratio $\lambda = h_{min}/R_{rms}$ and its regime.
///
/// # Errors
/// [`CylindricalError::Failed`] when the roughness is not positive or $h_{min}$ is negative.
pub fn film_ratio(h_min: f64, roughness: f64) -> Result<f64, CylindricalError> {
    let r = positive("composite roughness", roughness)?;
    if !(h_min.is_finite() && h_min >= 0.0) {
        return Err(CylindricalError::Failed {
            step: STEP,
            reason: format!("h_min must be zero or positive, got {h_min}"),
        });
    }
    Ok(h_min / r)
}

impl LubricationRegime {
    /// The regime of film ratio `lambda`.
    pub fn of(lambda: f64) -> Self {
        if lambda < MIXED_LAMBDA {
            Self::Boundary
        } else if lambda <= FULL_FILM_LAMBDA {
            Self::Mixed
        } else {
            Self::FullFilm
        }
    }
}

/// The wear coefficient $k_w$ for film ratio `lambda` from the boundary value `k_w0`
/// (any unit; returned in the same).
pub fn wear_coefficient(k_w0: f64, lambda: f64) -> f64 {
    match LubricationRegime::of(lambda) {
        LubricationRegime::Boundary => k_w0,
        LubricationRegime::Mixed => 2.0 * k_w0 * (FULL_FILM_LAMBDA - lambda) / 7.0,
        LubricationRegime::FullFilm => 0.0,
    }
}
