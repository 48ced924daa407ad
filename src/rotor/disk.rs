//! Rigid disk for a gear on its shaft: an annulus of bore radius $r_i$, outer radius
//! $r_o$ and width $b$ (mm), density $\rho$ (t/mm^3; steel 7.85e-9):
//! $$m = \rho \pi (r_o^2 - r_i^2) b, \quad I_p = \tfrac12 m (r_o^2 + r_i^2), \quad
//!   I_d = \tfrac1{12} m \left[3 (r_o^2 + r_i^2) + b^2\right]$$
//! (mass in t = N s^2/mm, inertias in t mm^2 = N mm s^2). For a gear the outer radius
//! is taken as the reference radius $m_n z / (2\cos\beta)$: the teeth (addendum over,
//! dedendum under it) then count about half.
//!
//! At its node: $M = \operatorname{diag}(m, m, I_d, I_d, m, I_p)$ in the node order of
//! [`crate::rotor::beam`], and the gyroscopic block $G_{\theta_x\theta_y} = I_p$,
//! $G_{\theta_y\theta_x} = -I_p$.

use crate::rotor::RotorError;
use crate::rotor::beam::{NODE_DOFS, RX, RY, RZ, X, Y, Z};
use nalgebra::SMatrix;

/// A 6 x 6 node matrix.
pub type Mat6 = SMatrix<f64, NODE_DOFS, NODE_DOFS>;

/// Steel density, t/mm^3 (7850 kg/m^3).
pub const STEEL_DENSITY: f64 = 7.85e-9;

/// A rigid disk.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Disk {
    /// Mass, t.
    pub mass: f64,
    /// Polar moment of inertia, t mm^2.
    pub polar: f64,
    /// Diametral moment of inertia, t mm^2.
    pub diametral: f64,
}

impl Disk {
    /// The annulus `bore_radius`..`outer_radius`, `width` wide (mm), of `density`.
    ///
    /// # Errors
    /// [`RotorError::Invalid`] naming the field when a size is not positive,
    /// [`RotorError::NotInside`] when the bore is not inside the outer radius.
    pub fn annulus(
        bore_radius: f64,
        outer_radius: f64,
        width: f64,
        density: f64,
    ) -> Result<Self, RotorError> {
        for (field, v) in [
            ("outer_radius", outer_radius),
            ("width", width),
            ("density", density),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(RotorError::Invalid(crate::math::InvalidValue {
                    part: "rigid disk",
                    field,
                    value: v,
                    expected: "positive and finite",
                }));
            }
        }
        if !(bore_radius.is_finite() && (0.0..outer_radius).contains(&bore_radius)) {
            return Err(RotorError::NotInside {
                part: "rigid disk",
                field: "bore_radius",
                value: bore_radius,
                limit_field: "outer_radius",
                limit: outer_radius,
            });
        }
        let s = outer_radius.powi(2) + bore_radius.powi(2);
        let mass =
            density * std::f64::consts::PI * (outer_radius.powi(2) - bore_radius.powi(2)) * width;
        Ok(Self {
            mass,
            polar: 0.5 * mass * s,
            diametral: mass * (3.0 * s + width * width) / 12.0,
        })
    }

    /// Node mass matrix.
    pub fn mass_matrix(&self) -> Mat6 {
        let mut m = Mat6::zeros();
        for d in [X, Y, Z] {
            m[(d, d)] = self.mass;
        }
        m[(RX, RX)] = self.diametral;
        m[(RY, RY)] = self.diametral;
        m[(RZ, RZ)] = self.polar;
        m
    }

    /// Node gyroscopic matrix (per rad/s of spin).
    pub fn gyroscopic_matrix(&self) -> Mat6 {
        let mut g = Mat6::zeros();
        g[(RX, RY)] = self.polar;
        g[(RY, RX)] = -self.polar;
        g
    }
}
