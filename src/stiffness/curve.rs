//! Time-varying mesh stiffness over one mesh cycle and its Fourier series.
//!
//! Position $k$ of $K$ puts the pinion at $\phi_1 = \phi_1^c + (k/K)\,2\pi/N_1$ and the
//! face gear where the unloaded TCA puts it ([`crate::mesh::assembly::mesh_angles`]), so
//! $t_k = kT_m/K$ with $T_m$ the mesh period. At each, the loaded contact
//! ([`super::loaded`]) gives the pinion's rotation beyond the rigid first contact,
//! $\Delta\theta = \theta - \theta_0$ (the loaded minus the unloaded transmission error,
//! with the face gear held), and the normal force $F_n = \sum F_i$.
//!
//! **Deformation along the line of action.** Seed 002 combines the face-gear rotation
//! $\theta_g$ and the pinion rotation $\theta_p$ into $\delta_n = R_{bg}(\theta_g +
//! (z_1/z_2)\theta_p)$ (its formula text is garbled; this is the form that is
//! dimensionally and kinematically consistent). With the face gear held, $\theta_g = 0$
//! and the pinion rotation is $\Delta\theta$; the normal forces act with the lever
//! $\bar h$ about the pinion axis ($\bar h = T/F_n$, equal to the pinion base radius
//! $r_{b1}$ for the involute pinion, whose contact normals are tangent to its base
//! cylinder), and $R_{bg} = \bar h\,z_2/z_1$ on the face-gear side. So
//! $$\delta_n = \bar h\,\Delta\theta,\qquad F_n = T/\bar h = T_g/R_{bg},\qquad
//! k_m = \frac{F_n}{\delta_n} = \frac{T}{\bar h^2\,\Delta\theta}.$$
//! On a spur pair the same reduction is ISO 6336's mesh stiffness: the force along the
//! line of action over the approach of the base circles ($c_\gamma b$).
//!
//! The samples $k_m(t_k)$ are fitted by $k(t) = k_0 + \sum_j [a_j\cos(j\omega_m t) +
//! b_j\sin(j\omega_m t)]$, $\omega_m = 2\pi/T_m$ ([`crate::math::fit_fourier_series`]).

use super::StiffnessError;
use super::loaded::{ContactModel, ContactOptions, LoadedPosition};
use crate::geometry::FaceGearDrive;
use crate::math::SeriesStats;
use crate::math::{FourierFit, fit_fourier_series};
use crate::mesh::MeshPosition;
use crate::mesh::assembly::mesh_angles;
use crate::tca::{MeshPlacement, TcaResult};

/// Settings of the stiffness curve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StiffnessOptions {
    /// Positions across one mesh cycle (seed 002: 20).
    pub positions: usize,
    pub contact: ContactOptions,
    /// Fourier order $J$ (below half the positions).
    pub fourier_order: usize,
}

impl StiffnessOptions {
    /// Checks the counts (at least 2 positions, Fourier order below half of them) and
    /// the contact settings.
    pub fn check(&self) -> Result<(), StiffnessError> {
        if self.positions < 2 {
            return Err(StiffnessError::Positions {
                got: self.positions,
                min: 2,
            });
        }
        if 2 * self.fourier_order >= self.positions {
            return Err(StiffnessError::FourierOrder {
                order: self.fourier_order,
                positions: self.positions,
            });
        }
        self.contact.check()
    }
}

/// $k_m$ over the mesh cycle.
#[derive(Debug, Clone, PartialEq)]
pub struct StiffnessCurve {
    pub positions: Vec<LoadedPosition>,
    /// $k_m(t_k)$ (N/mm).
    pub km: Vec<f64>,
    pub fit: FourierFit,
}

impl StiffnessCurve {
    /// Mean, smallest and largest sample (N/mm).
    pub fn stats(&self) -> SeriesStats {
        SeriesStats::of(&self.km)
    }

    /// Peak-to-peak of the samples over their mean.
    pub fn relative_amplitude(&self) -> f64 {
        self.stats().relative_peak_to_peak()
    }
}

/// The mesh stiffness over one cycle of the drive whose unloaded TCA is `tca` (run with
/// the flanks the model was meshed with); `progress(done, total)` after each position.
/// The members are condensed onto the flank nodes of all positions' candidates first
/// ([`ContactModel::condense_for`]), then the positions are solved.
pub fn mesh_stiffness_curve(
    model: &mut ContactModel<'_>,
    drive: &FaceGearDrive,
    tca: &TcaResult,
    options: &StiffnessOptions,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<StiffnessCurve, StiffnessError> {
    options.check()?;
    let k_total = options.positions;
    let placement = MeshPlacement::new(drive, &tca.options.misalignment);
    let angles = (0..k_total)
        .map(|k| mesh_angles(drive, tca, MeshPosition { k, of: k_total }))
        .collect::<Result<Vec<_>, _>>()?;
    model.condense_for(&placement, &angles, &options.contact)?;
    let mut positions = Vec::with_capacity(k_total);
    for (k, &(phi1, phi2)) in angles.iter().enumerate() {
        positions.push(model.solve_position(&placement, phi1, phi2, &options.contact, k)?);
        progress(k + 1, k_total);
    }
    let km: Vec<f64> = positions
        .iter()
        .map(|p| p.mesh_stiffness(options.contact.torque))
        .collect();
    // `None` only for a non-finite sample: the order was checked against the count.
    let fit = fit_fourier_series(&km, options.fourier_order).ok_or_else(|| {
        let index = km.iter().position(|k| !k.is_finite()).unwrap_or(0);
        StiffnessError::NonFiniteSample {
            index,
            count: km.len(),
            value: km.get(index).copied().unwrap_or(f64::NAN),
        }
    })?;
    Ok(StiffnessCurve { positions, km, fit })
}
