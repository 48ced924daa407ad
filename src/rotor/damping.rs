//! Proportional (Rayleigh) damping $C = \alpha M + \beta K$ fitted to two modes: with
//! mass-normalized modes, the modal damping ratio is
//! $\zeta_i = \alpha/(2\omega_i) + \beta\omega_i/2$, so two targets
//! $(\omega_1, \zeta_1)$, $(\omega_2, \zeta_2)$ give
//! $$\beta = \frac{2(\zeta_2\omega_2 - \zeta_1\omega_1)}{\omega_2^2 - \omega_1^2},\qquad
//!   \alpha = 2\omega_1\zeta_1 - \beta\omega_1^2.$$

use crate::rotor::RotorError;

/// Rayleigh coefficients.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rayleigh {
    /// Mass coefficient $\alpha$, 1/s.
    pub alpha: f64,
    /// Stiffness coefficient $\beta$, s.
    pub beta: f64,
}

impl Rayleigh {
    /// Fitted to damping ratios `zeta1`, `zeta2` at circular frequencies `omega1`,
    /// `omega2` (rad/s).
    ///
    /// # Errors
    /// [`RotorError::Invalid`] when a frequency is not positive,
    /// [`RotorError::EqualFrequencies`] when both are equal.
    pub fn fit(omega1: f64, zeta1: f64, omega2: f64, zeta2: f64) -> Result<Self, RotorError> {
        for (field, value) in [("omega1", omega1), ("omega2", omega2)] {
            if !(value > 0.0 && value.is_finite()) {
                return Err(RotorError::Invalid(crate::math::InvalidValue {
                    part: "Rayleigh damping",
                    field,
                    value,
                    expected: "positive and finite",
                }));
            }
        }
        if (omega2 - omega1).abs() <= 1e-12 * omega1.max(omega2) {
            return Err(RotorError::EqualFrequencies { omega: omega1 });
        }
        let beta = 2.0 * (zeta2 * omega2 - zeta1 * omega1) / (omega2 * omega2 - omega1 * omega1);
        Ok(Self {
            alpha: 2.0 * omega1 * zeta1 - beta * omega1 * omega1,
            beta,
        })
    }

    /// The damping ratio this gives at circular frequency `omega`.
    pub fn ratio(&self, omega: f64) -> f64 {
        self.alpha / (2.0 * omega) + self.beta * omega / 2.0
    }
}
