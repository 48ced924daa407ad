//! Linear bearing: springs from a shaft node to ground,
//! $K = \operatorname{diag}(k_{xx}, k_{yy}, k_{\theta_x}, k_{\theta_y}, k_{zz}, 0)$
//! (no torsional restraint), optional viscous damping of the same pattern. Inside the
//! code in N/mm and N mm/rad; [`Bearing::from_si`] converts from N/m and N m/rad
//! (1 N/m = 1e-3 N/mm, 1 N m/rad = 1e3 N mm/rad).

use crate::rotor::RotorError;
use crate::rotor::beam::{RX, RY, X, Y, Z};
use crate::rotor::disk::Mat6;

/// A linear bearing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bearing {
    /// $k_{xx}$, N/mm.
    pub kxx: f64,
    /// $k_{yy}$, N/mm.
    pub kyy: f64,
    /// $k_{zz}$ (axial), N/mm.
    pub kzz: f64,
    /// $k_{\theta_x}$, N mm/rad.
    pub k_theta_x: f64,
    /// $k_{\theta_y}$, N mm/rad.
    pub k_theta_y: f64,
}

impl Bearing {
    /// From N/m (`kxx`, `kyy`, `kzz`) and N m/rad (`k_theta_x`, `k_theta_y`).
    ///
    /// # Errors
    /// [`RotorError::Invalid`] naming a negative or non-finite stiffness.
    pub fn from_si(
        kxx: f64,
        kyy: f64,
        kzz: f64,
        k_theta_x: f64,
        k_theta_y: f64,
    ) -> Result<Self, RotorError> {
        for (field, v) in [
            ("kxx", kxx),
            ("kyy", kyy),
            ("kzz", kzz),
            ("k_theta_x", k_theta_x),
            ("k_theta_y", k_theta_y),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(RotorError::Invalid(crate::math::InvalidValue {
                    part: "bearing",
                    field,
                    value: v,
                    expected: "zero or positive",
                }));
            }
        }
        Ok(Self {
            kxx: kxx * 1e-3,
            kyy: kyy * 1e-3,
            kzz: kzz * 1e-3,
            k_theta_x: k_theta_x * 1e3,
            k_theta_y: k_theta_y * 1e3,
        })
    }

    /// Seed 000 table 2: 1.7e8, 1.7e8, 7.6e7 N/m and 1e6, 1e6 N m/rad.
    pub fn seed_000() -> Self {
        Self {
            kxx: 1.7e5,
            kyy: 1.7e5,
            kzz: 7.6e4,
            k_theta_x: 1e9,
            k_theta_y: 1e9,
        }
    }

    /// Node stiffness matrix.
    pub fn stiffness_matrix(&self) -> Mat6 {
        let mut k = Mat6::zeros();
        k[(X, X)] = self.kxx;
        k[(Y, Y)] = self.kyy;
        k[(Z, Z)] = self.kzz;
        k[(RX, RX)] = self.k_theta_x;
        k[(RY, RY)] = self.k_theta_y;
        k
    }
}
