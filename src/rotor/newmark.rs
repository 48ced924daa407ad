//! Periodic steady state of a linear system with one time-varying rank-one stiffness
//! (a gear mesh) by Newmark's average-acceleration method (Newmark, *J. Eng. Mech. Div.
//! ASCE* 85, 1959; $\gamma = 1/2$, $\beta = 1/4$: unconditionally stable, no numerical
//! damping, second order).
//!
//! ## System
//! $$M\ddot x + C\dot x + [K_0 + \kappa(t)\,v^T v]\,x = f_0 + s(t)\,b,$$
//! $v$ a row (the mesh projection $V_m$), $\kappa$, $s$ periodic, sampled at $N$ uniform
//! steps $h = T/N$ of the period $T$ ($\kappa_n = \kappa(nh)$, $n$ taken modulo $N$).
//!
//! ## Step $n \to n+1$
//! With $a_0 = 4/h^2$, $a_1 = 2/h$ and $A_0 = K_0 + a_0 M + a_1 C$:
//! $$[A_0 + \kappa_{n+1} v^T v]\,x_{n+1} = f_{n+1} +
//!   M(a_0 x_n + \tfrac4h \dot x_n + \ddot x_n) + C(a_1 x_n + \dot x_n),$$
//! $\ddot x_{n+1} = a_0(x_{n+1} - x_n) - \tfrac4h\dot x_n - \ddot x_n$,
//! $\dot x_{n+1} = \dot x_n + \tfrac h2(\ddot x_n + \ddot x_{n+1})$. $A_0$ is factored
//! once (LU, as $C$ may hold the skew gyroscopic matrix); the rank-one term by
//! Sherman-Morrison: with $y = A_0^{-1}r$, $u = A_0^{-1}v^T$,
//! $x_{n+1} = y - u\,\kappa(v y)/(1 + \kappa\,v u)$. The start is the static solution
//! under the mean load and stiffness, $\dot x = 0$,
//! $\ddot x_0 = M^{-1}(f_0 - K(0)x_0)$.
//!
//! ## Steady state
//! Periods are repeated until the state at the period's start changes by less than the
//! tolerance:
//! $\max(\|\Delta x\|_\infty/\|x\|_\infty,\ \|\Delta\dot x\|_\infty/\max(\|\dot x\|_\infty,
//! \tfrac{2\pi}{T}\|x\|_\infty)) < \text{tol}$; the last period is returned.

use crate::rotor::RotorError;
use nalgebra::{DMatrix, DVector};

/// The periodic linear system (see the module documentation).
#[derive(Debug, Clone, PartialEq)]
pub struct PeriodicSystem {
    /// $M$.
    pub mass: DMatrix<f64>,
    /// $C$ (may be non-symmetric).
    pub damping: DMatrix<f64>,
    /// $K_0$.
    pub stiffness: DMatrix<f64>,
    /// The row $v$.
    pub mesh_row: DVector<f64>,
    /// $\kappa_n$, one per step of the period.
    pub mesh_stiffness: Vec<f64>,
    /// $f_0$.
    pub constant_load: DVector<f64>,
    /// $b$.
    pub load_shape: DVector<f64>,
    /// $s_n$, one per step of the period.
    pub load: Vec<f64>,
    /// The period $T$, s.
    pub period: f64,
}

/// Settings of the steady-state search.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SteadySettings {
    /// Relative change of the start state that counts as periodic.
    pub tolerance: f64,
    /// Periods run at most.
    pub max_periods: usize,
}

impl Default for SteadySettings {
    fn default() -> Self {
        Self {
            tolerance: 1e-9,
            max_periods: 200,
        }
    }
}

/// The steady period.
#[derive(Debug, Clone, PartialEq)]
pub struct PeriodicSolution {
    /// $x_n$ at the steps $n = 0..N-1$ of the steady period.
    pub displacements: Vec<DVector<f64>>,
    /// Periods run (transient included).
    pub periods: usize,
    /// The last change of the start state (the convergence measure).
    pub residual: f64,
}

const PART: &str = "Newmark steady state";

const A0_SINGULAR: RotorError = RotorError::Singular {
    part: PART,
    matrix: "the effective stiffness A_0",
};

impl PeriodicSystem {
    fn validate(&self) -> Result<usize, RotorError> {
        let n = self.mass.nrows();
        let square = |m: &DMatrix<f64>| m.nrows() == n && m.ncols() == n;
        if n == 0 || !square(&self.mass) || !square(&self.damping) || !square(&self.stiffness) {
            return Err(RotorError::Shapes {
                part: PART,
                mass: self.mass.shape(),
                damping: Some(self.damping.shape()),
                stiffness: self.stiffness.shape(),
            });
        }
        for (field, len) in [
            ("mesh_row", self.mesh_row.len()),
            ("constant_load", self.constant_load.len()),
            ("load_shape", self.load_shape.len()),
        ] {
            if len != n {
                return Err(RotorError::Length {
                    part: PART,
                    field,
                    got: len,
                    other: "mass",
                    expected: n,
                });
            }
        }
        let steps = self.load.len();
        if steps < 2 {
            return Err(RotorError::TooFew {
                part: PART,
                field: "load",
                got: steps,
                min: 2,
            });
        }
        if self.mesh_stiffness.len() != steps {
            return Err(RotorError::Length {
                part: PART,
                field: "mesh_stiffness",
                got: self.mesh_stiffness.len(),
                other: "load",
                expected: steps,
            });
        }
        if !(self.period.is_finite() && self.period > 0.0) {
            return Err(RotorError::Invalid(crate::math::InvalidValue {
                part: PART,
                field: "period",
                value: self.period,
                expected: "positive and finite",
            }));
        }
        for (field, values) in [
            ("mass", self.mass.as_slice()),
            ("damping", self.damping.as_slice()),
            ("stiffness", self.stiffness.as_slice()),
            ("mesh_row", self.mesh_row.as_slice()),
            ("mesh_stiffness", &self.mesh_stiffness),
            ("constant_load", self.constant_load.as_slice()),
            ("load_shape", self.load_shape.as_slice()),
            ("load", &self.load),
        ] {
            if let Some(index) = values.iter().position(|v| !v.is_finite()) {
                return Err(RotorError::NotFinite {
                    part: PART,
                    field,
                    index,
                });
            }
        }
        Ok(steps)
    }

    fn force(&self, n: usize) -> DVector<f64> {
        &self.constant_load + &self.load_shape * self.load[n % self.load.len()]
    }

    /// Runs periods to the periodic steady state.
    ///
    /// # Errors
    /// [`RotorError::Shapes`], [`RotorError::Length`], [`RotorError::TooFew`],
    /// [`RotorError::NotFinite`] or [`RotorError::Invalid`] for inconsistent sizes or
    /// values (of the system or the settings), [`RotorError::Singular`] for a singular
    /// $M$ or $A_0$, [`RotorError::SingularStep`] for a vanishing Sherman-Morrison
    /// denominator, [`RotorError::Diverged`] for a response that is not finite, or
    /// [`RotorError::NotConverged`] for no steady state within `settings.max_periods`.
    pub fn steady_state(&self, settings: SteadySettings) -> Result<PeriodicSolution, RotorError> {
        let steps = self.validate()?;
        if !(settings.tolerance.is_finite() && settings.tolerance > 0.0) {
            return Err(RotorError::Invalid(crate::math::InvalidValue {
                part: PART,
                field: "tolerance",
                value: settings.tolerance,
                expected: "positive and finite",
            }));
        }
        if settings.max_periods == 0 {
            return Err(RotorError::CountBelow {
                part: PART,
                field: "max_periods",
                got: 0,
                min: 1,
            });
        }
        let h = self.period / steps as f64;
        let (a0, a1) = (4.0 / (h * h), 2.0 / h);
        let (m, c, v) = (&self.mass, &self.damping, &self.mesh_row);
        let a_eff = &self.stiffness + m * a0 + c * a1;
        let lu = a_eff.lu();
        let u = lu.solve(v).ok_or(A0_SINGULAR)?;
        let vu = v.dot(&u);
        let mass_lu = m.clone().lu();
        let k_of = |kappa: f64| &self.stiffness + v * v.transpose() * kappa;

        // Static start under the mean load and stiffness.
        let mean = |s: &[f64]| crate::math::SeriesStats::of(s).mean;
        let f_mean = &self.constant_load + &self.load_shape * mean(&self.load);
        let mut x = k_of(mean(&self.mesh_stiffness))
            .lu()
            .solve(&f_mean)
            .unwrap_or_else(|| DVector::zeros(v.len()));
        let mut xd = DVector::zeros(v.len());
        let mut xdd = mass_lu
            .solve(&(self.force(0) - k_of(self.mesh_stiffness[0]) * &x))
            .ok_or(RotorError::Singular {
                part: PART,
                matrix: "the mass matrix",
            })?;

        let omega = std::f64::consts::TAU / self.period;
        let mut record = Vec::with_capacity(steps);
        let mut residual = f64::INFINITY;
        for period in 1..=settings.max_periods {
            let (x_start, xd_start) = (x.clone(), xd.clone());
            record.clear();
            for n in 0..steps {
                record.push(x.clone());
                let kappa = self.mesh_stiffness[(n + 1) % steps];
                let r = self.force(n + 1)
                    + m * (&x * a0 + &xd * (4.0 / h) + &xdd)
                    + c * (&x * a1 + &xd);
                let y = lu.solve(&r).ok_or(A0_SINGULAR)?;
                let denom = 1.0 + kappa * vu;
                if denom.abs() <= 1e-12 {
                    return Err(RotorError::SingularStep {
                        mesh_stiffness: kappa,
                    });
                }
                let x_new = &y - &u * (kappa * v.dot(&y) / denom);
                let xdd_new = (&x_new - &x) * a0 - &xd * (4.0 / h) - &xdd;
                xd += (&xdd + &xdd_new) * (0.5 * h);
                x = x_new;
                xdd = xdd_new;
            }
            let x_scale = x.amax().max(f64::MIN_POSITIVE);
            let v_scale = xd.amax().max(omega * x_scale).max(f64::MIN_POSITIVE);
            residual = ((&x - &x_start).amax() / x_scale).max((&xd - &xd_start).amax() / v_scale);
            if !residual.is_finite() {
                return Err(RotorError::Diverged { period });
            }
            if residual < settings.tolerance {
                return Ok(PeriodicSolution {
                    displacements: record,
                    periods: period,
                    residual,
                });
            }
        }
        Err(RotorError::NotConverged {
            periods: settings.max_periods,
            residual,
            tolerance: settings.tolerance,
        })
    }
}
