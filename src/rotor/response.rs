//! Steady-state forced response of the geared rotor over the hunting-tooth period
//! (seeds 000/001; Kahraman, Ozguven, Houser & Zakrajsek, *J. Mech. Des.* 114, 1992):
//! $$M\ddot q + (C + \Omega G)\dot q + [K_s + k_m(t)V_m^T V_m]\,q
//!   = F_0 + k_m(t)\,e(t)\,V_m^T,$$
//! $K_s$ the shafts and bearings, $k_m(t)$, $e(t)$ from [`crate::rotor::excitation`],
//! solved by [`crate::rotor::newmark`] to the periodic steady state.
//!
//! ## Load and boundary
//! The driving torque $T$ acts about $+z$ at the driving shaft's first node (the
//! coupling); the driven shaft is held in torsion at its last node (a load of large
//! inertia), which removes the drivetrain's free rotation. Torsional equilibrium of the
//! driving shaft, whose only other torsional link is the mesh, gives the static mesh
//! force $W = T/(r_{b1}\cos\beta_b)$ (the torsional entry of $V_m$, see
//! [`crate::rotor::mesh`]) whatever $k_m$.
//!
//! ## Damping
//! Rayleigh $C = \alpha M + \beta \bar K$ ([`crate::rotor::damping`]) with the mean mesh
//! stiffness $\bar k_m$ in $\bar K$, fitted to one damping ratio $\zeta$ at the lowest
//! mode and at the mesh mode (the mode with the largest share of its strain energy in
//! the mesh, $\bar k_m (V_m\varphi)^2/\omega^2$; the second mode when that is the
//! lowest). $\Omega G$ is the gyroscopic matrix at the driving speed.
//!
//! ## Outputs over the steady period
//! Mesh compression $\delta = V_m q$, dynamic transmission error $\mathrm{DTE} =
//! \delta - e$ (along the line of action), dynamic mesh force $F_d = k_m(\delta - e)$,
//! dynamic load coefficient $\max F_d / W$.

use crate::excitation::HuntingTooth;
use crate::rotor::RotorError;
use crate::rotor::beam::{NODE_DOFS, RZ};
use crate::rotor::damping::Rayleigh;
use crate::rotor::excitation::MeshExcitation;
use crate::rotor::geared::GearedRotor;
use crate::rotor::modes::modes;
use crate::rotor::newmark::{PeriodicSystem, SteadySettings};
use nalgebra::DVector;
use std::f64::consts::TAU;

/// Operating point and solver settings of the forced response.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ResponseSettings {
    /// Driving shaft speed, rpm.
    pub speed_rpm: f64,
    /// Driving torque, N m.
    pub torque_nm: f64,
    /// Damping ratio of the Rayleigh fit.
    pub damping_ratio: f64,
    /// Steady-state search.
    pub steady: SteadySettings,
}

impl ResponseSettings {
    /// Seed 000's operating point: 2865 rpm (seed table 3), 500 N m, $\zeta = 0.05$.
    pub fn seed_000() -> Self {
        Self {
            speed_rpm: 2865.0,
            torque_nm: 500.0,
            damping_ratio: 0.05,
            steady: SteadySettings::default(),
        }
    }
}

/// The steady forced response over one hunting-tooth period.
#[derive(Debug, Clone, PartialEq)]
pub struct ForcedResponse {
    /// Sample times from the period's start, s.
    pub time: Vec<f64>,
    /// Sample rate, Hz.
    pub sample_rate_hz: f64,
    /// $k_m$, N/mm.
    pub stiffness: Vec<f64>,
    /// $e$, mm.
    pub error: Vec<f64>,
    /// $\delta$, mm.
    pub compression: Vec<f64>,
    /// $\delta - e$, mm.
    pub dte: Vec<f64>,
    /// $F_d$, N.
    pub mesh_force: Vec<f64>,
    /// $W$, N.
    pub static_mesh_force: f64,
    /// $\max F_d / W$.
    pub dynamic_load_coefficient: f64,
    /// Natural frequencies of the model with $\bar k_m$, Hz.
    pub natural_frequencies_hz: Vec<f64>,
    /// The fitted damping.
    pub rayleigh: Rayleigh,
    /// Hunting-tooth figures at the speed.
    pub hunting: HuntingTooth,
    /// Periods run.
    pub periods: usize,
    /// Last change of the start state.
    pub residual: f64,
}

impl ForcedResponse {
    /// RMS of the DTE about its mean, mm.
    pub fn dte_rms(&self) -> f64 {
        let n = self.dte.len() as f64;
        let mean = self.dte.iter().sum::<f64>() / n;
        (self.dte.iter().map(|d| (d - mean).powi(2)).sum::<f64>() / n).sqrt()
    }
}

/// The steady forced response of `rotor` under `excitation` (see the module
/// documentation).
///
/// # Errors
/// [`RotorError::TeethMismatch`] for an excitation for other teeth,
/// [`RotorError::Invalid`] for a torque or damping ratio out of range,
/// [`RotorError::Excitation`] for a speed out of range, [`RotorError::DriveHeld`] when
/// the driving torsion is held, or the errors of [`GearedRotor::model`], [`modes`],
/// [`Rayleigh::fit`] and [`PeriodicSystem::steady_state`].
pub fn forced_response(
    rotor: &GearedRotor,
    excitation: &MeshExcitation,
    settings: &ResponseSettings,
) -> Result<ForcedResponse, RotorError> {
    if excitation.teeth != rotor.teeth {
        return Err(RotorError::TeethMismatch {
            excitation: excitation.teeth,
            rotor: rotor.teeth,
        });
    }
    for (field, value) in [
        ("torque_nm", settings.torque_nm),
        ("damping_ratio", settings.damping_ratio),
    ] {
        if !(value.is_finite() && value > 0.0) {
            return Err(RotorError::Invalid(crate::math::InvalidValue {
                part: "forced response",
                field,
                value,
                expected: "positive and finite",
            }));
        }
    }
    let hunting = HuntingTooth::new(rotor.teeth[0], rotor.teeth[1], settings.speed_rpm)?;
    let k_mean = excitation.mean_stiffness();
    let mut model = rotor.model()?;
    model.meshes[0].stiffness = k_mean;
    let last = model.nodes - 1;
    model.fixed.push(last * NODE_DOFS + RZ);
    let mesh = model.meshes[0];
    let free = model.free_dofs();

    let mass = model.reduce(&model.mass());
    let k_full = model.reduce(&model.stiffness());
    let row = mesh.geometry.projection();
    let mut v_global = DVector::zeros(model.dofs());
    for (node, base) in [(mesh.pinion, 0), (mesh.gear, NODE_DOFS)] {
        for d in 0..NODE_DOFS {
            v_global[node * NODE_DOFS + d] = row[base + d];
        }
    }
    let v = DVector::from_iterator(free.len(), free.iter().map(|&d| v_global[d]));
    let k_shafts = &k_full - &v * v.transpose() * k_mean;

    let m = modes(&mass, &k_full)?;
    let omegas: Vec<f64> = m.frequencies_hz.iter().map(|f| f * TAU).collect();
    let share = |i: usize| {
        let p = v.dot(&m.shapes.column(i));
        k_mean * p * p / (omegas[i] * omegas[i]).max(f64::MIN_POSITIVE)
    };
    let mesh_mode = (0..omegas.len())
        .max_by(|&i, &j| share(i).total_cmp(&share(j)))
        .unwrap_or(0);
    let other = if mesh_mode == 0 { 1 } else { mesh_mode };
    let zeta = settings.damping_ratio;
    let rayleigh = Rayleigh::fit(omegas[0], zeta, omegas[other.min(omegas.len() - 1)], zeta)?;
    let spin = TAU * settings.speed_rpm / 60.0;
    let gyro = model.reduce(&model.gyroscopic());
    let damping = &mass * rayleigh.alpha + &k_full * rayleigh.beta + gyro * spin;

    let torque = settings.torque_nm * 1e3;
    let drive_dof = free
        .iter()
        .position(|&d| d == RZ)
        .ok_or(RotorError::DriveHeld { dof: RZ })?;
    let mut f0 = DVector::zeros(free.len());
    f0[drive_dof] = torque;
    let n = excitation.period_samples();
    let system = PeriodicSystem {
        mass,
        damping,
        stiffness: k_shafts,
        mesh_row: v.clone(),
        mesh_stiffness: (0..n).map(|i| excitation.stiffness(i)).collect(),
        constant_load: f0,
        load_shape: v.clone(),
        load: (0..n)
            .map(|i| excitation.stiffness(i) * excitation.error(i))
            .collect(),
        period: excitation.meshes() as f64 / hunting.f_m_hz,
    };
    let solution = system.steady_state(settings.steady)?;

    let static_mesh_force = torque / row[RZ];
    let compression: Vec<f64> = solution.displacements.iter().map(|x| v.dot(x)).collect();
    let stiffness = system.mesh_stiffness;
    let error: Vec<f64> = (0..n).map(|i| excitation.error(i)).collect();
    let dte: Vec<f64> = compression.iter().zip(&error).map(|(d, e)| d - e).collect();
    let mesh_force: Vec<f64> = dte.iter().zip(&stiffness).map(|(d, k)| k * d).collect();
    let f_max = mesh_force.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let sample_rate_hz = hunting.f_m_hz * excitation.samples_per_mesh as f64;
    Ok(ForcedResponse {
        time: (0..n).map(|i| i as f64 / sample_rate_hz).collect(),
        sample_rate_hz,
        stiffness,
        error,
        compression,
        dte,
        mesh_force,
        static_mesh_force,
        dynamic_load_coefficient: f_max / static_mesh_force,
        natural_frequencies_hz: m.frequencies_hz,
        rayleigh,
        hunting,
        periods: solution.periods,
        residual: solution.residual,
    })
}
