//! The 6-DOF lumped model of a spur pinion and a face gear (seed 002; Wang & Zhao,
//! JVE 2020, for the face-gear form).
//!
//! DOFs $q = (x_p, z_p, \theta_p, x_g, z_g, \theta_g)$: pinion translations along $x_f$
//! and $y_f$ (bending), pinion rotation about its axis, face-gear translation along
//! $x_f$ (bending) and along its axis $a_2$ (axial), face-gear rotation about $a_2$. With
//! the contact normal $n$ (out of the pinion) and the contact point $P$ of the TCA at the
//! pitch position, the mesh deflection along the line of action is
//! $$\delta = v\cdot q - e(t),\quad v = (n_x, n_y, r_p, -n_x, -n\cdot a_2, -r_g),$$
//! $r_p = n\cdot(z_f\times(P - c_1))$, $r_g = n\cdot(a_2\times(P - c_2))$ (the seed's
//! $(x_p - x_g)\cos\alpha_n + (z_p - z_g)\sin\alpha_n + r_p\theta_p - r_g\theta_g - e$,
//! with the direction cosines taken from the real normal). The mesh force is
//! $F = k(t) f(\delta) + c_m\dot\delta$ in contact ($|\delta| > b$), zero in the
//! backlash, $f$ the dead zone $f(\delta) = \delta \mp b$; $c_m = 2\zeta_m
//! \sqrt{k_0 m_e}$, $m_e = I_p I_g/(I_p r_g^2 + I_g r_p^2)$. Equations
//! $M\ddot q + C_s\dot q + K_s q = T - F v$ with supports on the four translations,
//! $T = (0, 0, T_p, 0, 0, -T_g)$, $T_g = T_p r_g/r_p$ (balanced on average).
//! Units: t, mm, s, N (so mass in t, inertia in t mm^2).

use crate::excitation::{FourierStiffness, Uste};
use nalgebra::{SMatrix, SVector};

/// The model's constant parameters (t, t mm^2, N/mm, N s/mm, mm, N mm).
#[derive(Debug, Clone, PartialEq)]
pub struct LumpedParameters {
    /// Diagonal of the mass matrix (m_p, m_p, I_p, m_g, m_g, I_g).
    pub mass: [f64; 6],
    /// Support stiffness and damping on every DOF (zero on the rotations).
    pub support_stiffness: [f64; 6],
    pub support_damping: [f64; 6],
    /// Coupling vector $v$.
    pub coupling: [f64; 6],
    /// Half backlash $b$ (mm).
    pub backlash_half: f64,
    /// Mesh damping $c_m$ (N s/mm).
    pub mesh_damping: f64,
    /// External torques on the two rotations: $T_p$, $-T_g$ (N mm).
    pub torque: [f64; 6],
}

impl LumpedParameters {
    /// Equivalent torsional mass along the line of action $m_e$ (t).
    pub fn equivalent_mass(&self) -> f64 {
        let (ip, ig) = (self.mass[2], self.mass[5]);
        let (rp, rg) = (self.coupling[2], self.coupling[5]);
        ip * ig / (ip * rg * rg + ig * rp * rp)
    }

    /// Static mesh force $T_p / r_p$ (N).
    pub fn static_mesh_force(&self) -> f64 {
        self.torque[2] / self.coupling[2]
    }
}

/// The model: parameters, stiffness and USTE.
#[derive(Debug, Clone, PartialEq)]
pub struct FaceGearDynamics {
    pub params: LumpedParameters,
    pub stiffness: FourierStiffness,
    pub uste: Uste,
}

/// State: $(q, \dot q)$.
pub type State = SVector<f64, 12>;

/// The regions of the backlash: in contact on the drive side ($\delta > b$), apart
/// ($|\delta| \le b$), in contact on the back side ($\delta < -b$).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BacklashRegion {
    Drive,
    Apart,
    Back,
}

impl BacklashRegion {
    /// The region named by the sides of the switching functions $(\delta - b,
    /// \delta + b)$ ([`FaceGearDynamics::switching`]), `None` on a surface.
    pub fn of_sides(side: &[f64]) -> Option<Self> {
        match side {
            [s0, _] if *s0 > 0.0 => Some(Self::Drive),
            [_, s1] if *s1 < 0.0 => Some(Self::Back),
            [s0, s1] if *s0 < 0.0 && *s1 > 0.0 => Some(Self::Apart),
            _ => None,
        }
    }
}

impl FaceGearDynamics {
    /// The model with the mesh stiffness `stiffness` instead of its own; the mesh
    /// damping $c_m = 2\zeta_m\sqrt{k_0 m_e}$ follows the new $k_0$.
    pub fn with_stiffness(mut self, stiffness: FourierStiffness) -> Self {
        if self.stiffness.k0 > 0.0 {
            self.params.mesh_damping *= (stiffness.k0 / self.stiffness.k0).sqrt();
        }
        self.stiffness = stiffness;
        self
    }

    /// Mesh deflection $\delta$ and its rate at time `t`.
    pub fn deflection(&self, t: f64, y: &State) -> (f64, f64) {
        let v = &self.params.coupling;
        let (e, de) = self.uste.value_and_rate(t);
        let mut d = -e;
        let mut dd = -de;
        for i in 0..6 {
            d += v[i] * y[i];
            dd += v[i] * y[6 + i];
        }
        (d, dd)
    }

    /// Dead-zone function of the deflection.
    pub fn dead_zone(&self, d: f64) -> f64 {
        let b = self.params.backlash_half;
        if d > b {
            d - b
        } else if d < -b {
            d + b
        } else {
            0.0
        }
    }

    /// Mesh force (N) at time `t`.
    pub fn mesh_force(&self, t: f64, y: &State) -> f64 {
        let (d, dd) = self.deflection(t, y);
        if d.abs() > self.params.backlash_half {
            self.stiffness.at(t) * self.dead_zone(d) + self.params.mesh_damping * dd
        } else {
            0.0
        }
    }

    /// Mesh force (N) with the law of the backlash region `region`, continued past
    /// its boundary: $k(t)(\delta - b) + c_m\dot\delta$ on the drive side,
    /// $k(t)(\delta + b) + c_m\dot\delta$ on the back side, 0 apart.
    pub fn mesh_force_in(&self, t: f64, y: &State, region: BacklashRegion) -> f64 {
        let (d, dd) = self.deflection(t, y);
        let b = self.params.backlash_half;
        let shift = match region {
            BacklashRegion::Apart => return 0.0,
            BacklashRegion::Drive => -b,
            BacklashRegion::Back => b,
        };
        self.stiffness.at(t) * (d + shift) + self.params.mesh_damping * dd
    }

    /// Right-hand side of the first-order system.
    pub fn rhs(&self, t: f64, y: &State) -> State {
        self.rhs_with_force(y, self.mesh_force(t, y))
    }

    /// Right-hand side with the mesh law of `region` ([`Self::mesh_force_in`]).
    pub fn rhs_in_region(&self, t: f64, y: &State, region: BacklashRegion) -> State {
        self.rhs_with_force(y, self.mesh_force_in(t, y, region))
    }

    fn rhs_with_force(&self, y: &State, f: f64) -> State {
        let p = &self.params;
        let mut out = State::zeros();
        for i in 0..6 {
            out[i] = y[6 + i];
            let force = p.torque[i]
                - p.support_stiffness[i] * y[i]
                - p.support_damping[i] * y[6 + i]
                - f * p.coupling[i];
            out[6 + i] = force / p.mass[i];
        }
        out
    }

    /// Switching functions of the backlash: $\delta - b$ and $\delta + b$.
    pub fn switching(&self, t: f64, y: &State) -> [f64; 2] {
        let (d, _) = self.deflection(t, y);
        [d - self.params.backlash_half, d + self.params.backlash_half]
    }

    /// Linear stiffness matrix with the mesh at constant `k` (supports + $k v v^T$).
    pub fn linear_stiffness(&self, k: f64) -> SMatrix<f64, 6, 6> {
        let v = SVector::<f64, 6>::from_row_slice(&self.params.coupling);
        let mut m = v * v.transpose() * k;
        for i in 0..6 {
            m[(i, i)] += self.params.support_stiffness[i];
        }
        m
    }

    /// Static equilibrium under the torques with constant stiffness `k` in contact on
    /// the drive side (least-squares solve: the common rotation of both gears is free).
    pub fn static_state(&self, k: f64) -> State {
        let v = SVector::<f64, 6>::from_row_slice(&self.params.coupling);
        let rhs = SVector::<f64, 6>::from_row_slice(&self.params.torque)
            + v * (k * self.params.backlash_half);
        let q = self
            .linear_stiffness(k)
            .svd(true, true)
            .solve(&rhs, 1e-12)
            .unwrap_or_else(|_| SVector::zeros());
        let mut y = State::zeros();
        y.fixed_rows_mut::<6>(0).copy_from(&q);
        y
    }
}
