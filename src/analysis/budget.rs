//! The memory budget of the stages, checked before any large allocation.
//!
//! One budget for the process ([`set_max_memory_gb`]; by default
//! [`DEFAULT_MEMORY_FRACTION`] of the physical memory, `/proc/meminfo`'s `MemTotal`, or
//! [`FALLBACK_MEMORY_GB`] where that cannot be read), held against an estimate of what a
//! stage will hold:
//! - the FE meshes of both members ([`MeshEstimate`]): $n_t$ teeth of $w \times h
//!   \times t$ elements, the rim adding half the tooth elements, so $E = 2 \cdot 1.5\,
//!   n_t\, w h t$ elements and $N = 2 \cdot 1.5\, n_t (w+1)(h+1)(t+1)$ nodes;
//!   [`MESH_BYTES_PER_NODE`] for meshing and writing, plus the sparse factor of the
//!   $3N$ equations ([`crate::fe::memory::solve_bytes_estimate`], both members held, or
//!   [`crate::fe::memory::released_solve_bytes_estimate`], one after the other);
//! - the recorded time samples of the dynamic responses, [`DYNAMICS_BYTES_PER_SAMPLE`]
//!   each: $(T f_m n_{step})$ samples a state, $f_m = n_1 z_1 / 60$;
//! - the geometry stage's grid points, [`GEOMETRY_BYTES_PER_POINT`] each: $n_{across}
//!   (n_{flank} + n_{fillet} + n_{land})$ points;
//! - the TCA's positions, [`TCA_BYTES_PER_POSITION`] each;
//! - the cylindrical stiffness' $K(t)$ samples, [`SPUR_STIFFNESS_BYTES_PER_SAMPLE`] for
//!   each sample of each wear state.
//!
//! The hunting-tooth figures (`cylindrical hunting`) hold a fixed few hundred bytes
//! whatever their input, below the smallest budget (1 MB), so that stage has no
//! estimate.
//!
//! Every options `validate()` of a stage that meshes or integrates calls these checks,
//! so a caller of [`super::FaceGearAnalysis`] (or of the Python stages) is held to the
//! same budget as the command line. A refusal ([`SettingError::Memory`]) names the
//! field `max_memory_gb`, the estimate and the budget, in MB below 1 GB.

use super::SettingError;
use super::limits::{MAX_MESH_TEETH, check_count, check_density_cap, check_real};
use crate::mesh::{MeshDensity, MeshOptions};
use std::sync::atomic::{AtomicU64, Ordering};

/// Fraction of the physical memory a stage may plan to use by default.
pub const DEFAULT_MEMORY_FRACTION: f64 = 0.5;
/// Budget when `/proc/meminfo` cannot be read (GB).
pub const FALLBACK_MEMORY_GB: f64 = 4.0;
/// Range of a budget set by [`set_max_memory_gb`] (GB): 1 MB to 4 TB.
pub const MEMORY_RANGE_GB: (f64, f64) = (1e-3, 4096.0);
/// Bytes per node of meshing and exporting (members, assembly, deck, VTU and STL text;
/// measured: the default 5-tooth 51x81x4 mesh, 333,112 nodes, peaks at 306 MB, 920
/// bytes per node; kept with a margin).
pub const MESH_BYTES_PER_NODE: f64 = 1500.0;
/// Bytes stored per recorded sample of one dynamics state (time, force, acceleration,
/// deflection and the signal analysis' copies).
pub const DYNAMICS_BYTES_PER_SAMPLE: f64 = 160.0;

/// Bytes per grid point of the geometry stage (both members' sampled flanks, the
/// sections, the tables and the STL text; measured, sampled from /proc: 401 x 455
/// points (321 + 128 + 6 across) peaked at 187 MB, 201 x 231 at 55 MB, about 1,000
/// bytes a point above the process's 10 MB; kept with a margin).
pub const GEOMETRY_BYTES_PER_POINT: f64 = 1500.0;
/// Bytes per position of a TCA path (the contact states, ellipses, tables; measured:
/// 2001 positions peaked 3.1 MB above 41 positions, about 1,600 bytes a position).
pub const TCA_BYTES_PER_POSITION: f64 = 2500.0;
/// Bytes per $K(t)$ sample and wear state of the cylindrical stiffness (measured:
/// 100,000 samples x 10 states peaked at 111 MB, about 100 bytes each).
pub const SPUR_STIFFNESS_BYTES_PER_SAMPLE: f64 = 160.0;

/// The budget in bytes as `f64` bits; 0 until set (then the default applies).
static BUDGET_BITS: AtomicU64 = AtomicU64::new(0);

/// Physical memory (bytes) from `/proc/meminfo`'s `MemTotal`.
pub fn physical_memory_bytes() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = text.lines().find(|l| l.starts_with("MemTotal:"))?;
    let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024.0)
}

fn default_budget_bytes() -> f64 {
    physical_memory_bytes().map_or(FALLBACK_MEMORY_GB * 1e9, |b| b * DEFAULT_MEMORY_FRACTION)
}

/// Sets the budget of every later stage of the process (`None`: the default), within
/// [`MEMORY_RANGE_GB`] (field `max_memory_gb`).
pub fn set_max_memory_gb(gb: Option<f64>) -> Result<(), SettingError> {
    let bytes = match gb {
        Some(gb) => {
            check_real("max_memory_gb", gb, MEMORY_RANGE_GB, " GB")?;
            gb * 1e9
        }
        None => default_budget_bytes(),
    };
    BUDGET_BITS.store(bytes.to_bits(), Ordering::Relaxed);
    Ok(())
}

/// The memory budget (bytes).
pub fn budget_bytes() -> f64 {
    match BUDGET_BITS.load(Ordering::Relaxed) {
        0 => default_budget_bytes(),
        bits => f64::from_bits(bits),
    }
}

/// A memory size with three significant digits, in MB below 1 GB (a budget of
/// 0.01 GB reads "10.0 MB", not "0.00 GB").
pub fn shown_bytes(bytes: f64) -> String {
    if bytes >= 1e12 {
        format!("{:.2e} GB", bytes / 1e9)
    } else if bytes >= 1e9 {
        format!("{:.3} GB", bytes / 1e9)
    } else {
        let mb = bytes / 1e6;
        let decimals = if mb > 0.0 {
            (2.0 - mb.log10().floor()).clamp(0.0, 12.0) as usize
        } else {
            0
        };
        format!("{mb:.decimals$} MB")
    }
}

/// Refuses `estimate` bytes above the budget; `what` says what was estimated from
/// which fields (in backticks).
pub fn check_memory(what: String, estimate: f64) -> Result<(), SettingError> {
    let budget = budget_bytes();
    if estimate.is_nan() || estimate > budget {
        return Err(SettingError::Memory {
            field: "max_memory_gb",
            what,
            estimate,
            budget,
        });
    }
    Ok(())
}

/// The geometry stage's grid points (module doc) against the budget.
pub fn check_geometry_memory(
    d: &crate::geometry::sampling::GridDensity,
) -> Result<(), SettingError> {
    let points = d.across as f64 * (d.flank + d.fillet + d.land) as f64;
    check_memory(
        format!(
            "geometry `density.across` {} `density.flank` {} `density.fillet` {} \
             `density.land` {} ({points:.3e} grid points)",
            d.across, d.flank, d.fillet, d.land
        ),
        points * GEOMETRY_BYTES_PER_POINT,
    )
}

/// A TCA of `positions` positions against the budget (field `positions`).
pub fn check_tca_memory(positions: usize) -> Result<(), SettingError> {
    check_memory(
        format!("tca `positions` {positions}"),
        positions as f64 * TCA_BYTES_PER_POSITION,
    )
}

/// The cylindrical stiffness' `samples` of each of `states` wear states against the
/// budget.
pub fn check_spur_stiffness_memory(samples: usize, states: usize) -> Result<(), SettingError> {
    check_memory(
        format!("cylindrical stiffness `samples` {samples} x {states} wear states"),
        samples as f64 * states.max(1) as f64 * SPUR_STIFFNESS_BYTES_PER_SAMPLE,
    )
}

/// Estimated size of the two members' FE meshes (module doc).
#[derive(Debug, Clone, Copy)]
pub struct MeshEstimate {
    pub elements: f64,
    pub nodes: f64,
}

/// What a stage does with its FE meshes, which sets its memory.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FeWork {
    /// Meshing and writing (the `mesh` stage).
    Mesh,
    /// Factoring and solving with both factors held (LTCA, `stress` keeping its factors).
    Factor,
    /// Factoring and condensing one member after the other (`stress`, stiffness without the
    /// CalculiX comparison).
    ReleasedFactor,
}

impl MeshEstimate {
    /// Both members, `teeth` teeth of `d` each plus their rims.
    pub fn new(teeth: usize, d: MeshDensity) -> Self {
        let (w, h, t) = (d.width as f64, d.height as f64, d.thickness as f64);
        let teeth = teeth as f64;
        Self {
            elements: 2.0 * teeth * w * h * t * 1.5,
            nodes: 2.0 * teeth * (w + 1.0) * (h + 1.0) * (t + 1.0) * 1.5,
        }
    }
    /// Equations of the FE models (3 per node).
    pub fn equations(&self) -> f64 {
        3.0 * self.nodes
    }
    /// Memory (bytes) of `work` on these meshes.
    pub fn bytes(&self, work: FeWork) -> f64 {
        let mesh = self.nodes * MESH_BYTES_PER_NODE;
        match work {
            FeWork::Mesh => mesh,
            FeWork::Factor => mesh + crate::fe::memory::solve_bytes_estimate(self.equations()),
            FeWork::ReleasedFactor => {
                mesh + crate::fe::memory::released_solve_bytes_estimate(self.equations())
            }
        }
    }
}

/// The teeth (1 to [`MAX_MESH_TEETH`]), the density cap and the memory of `work` on the
/// meshes of `mesh`; `fields` names the teeth and density fields (e.g. `mesh.teeth`,
/// `mesh.density`), `stage` the stage in the message.
pub fn check_fe_memory(
    stage: &str,
    (teeth_field, density_field): (&'static str, &'static str),
    mesh: &MeshOptions,
    work: FeWork,
) -> Result<MeshEstimate, SettingError> {
    check_count(teeth_field, mesh.teeth, 1, MAX_MESH_TEETH)?;
    check_density_cap(density_field, mesh.density)?;
    let d = mesh.density;
    let e = MeshEstimate::new(mesh.teeth, d);
    check_memory(
        format!(
            "{stage} `{density_field}` {}x{}x{} `{teeth_field}` {} (about {:.3e} elements, \
             {:.3e} nodes)",
            d.width, d.height, d.thickness, mesh.teeth, e.elements, e.nodes
        ),
        e.bytes(work),
    )?;
    Ok(e)
}

/// The meshes of a spur LTCA (`options.teeth` per gear, 0 meaning the automatic count,
/// at most 5) held with both factors (fields `ltca.teeth`, `ltca.density`).
pub fn check_spur_memory(
    stage: &str,
    options: &crate::cylindrical::ltca::SpurLtcaOptions,
) -> Result<(), SettingError> {
    let mesh = MeshOptions {
        teeth: if options.teeth == 0 { 5 } else { options.teeth },
        density: options.density,
        ..Default::default()
    };
    check_fe_memory(stage, ("ltca.teeth", "ltca.density"), &mesh, FeWork::Factor).map(|_| ())
}

/// The memory of the recorded samples of `states` dynamic responses of `seconds` at
/// `steps_per_mesh` steps of the mesh period at `f_mesh` (Hz); the fields are named
/// `response.seconds` and `response.steps_per_mesh`.
pub fn check_samples_memory(
    stage: &str,
    seconds: f64,
    steps_per_mesh: usize,
    f_mesh: f64,
    states: usize,
) -> Result<(), SettingError> {
    let recorded = seconds * f_mesh * steps_per_mesh as f64;
    let states = states.max(1);
    check_memory(
        format!(
            "{stage} `response.seconds` {seconds} `response.steps_per_mesh` {steps_per_mesh} \
             ({recorded:.3e} samples x {states} states)"
        ),
        recorded * states as f64 * DYNAMICS_BYTES_PER_SAMPLE,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// MB below 1 GB, three significant digits; GB above.
    #[test]
    fn sizes_are_shown_in_units_that_show_them() {
        assert_eq!(shown_bytes(1e7), "10.0 MB");
        assert_eq!(shown_bytes(1.234e5), "0.123 MB");
        assert_eq!(shown_bytes(2.5e9), "2.500 GB");
    }

    /// Nodes of a 1-tooth 1x1x1 mesh: 2 members x 8 corners x 1.5 (rim).
    #[test]
    fn a_single_hex_tooth_has_24_nodes() {
        let e = MeshEstimate::new(
            1,
            MeshDensity {
                width: 1,
                height: 1,
                thickness: 1,
            },
        );
        assert_eq!(e.nodes, 24.0);
        assert_eq!(e.elements, 3.0);
        assert_eq!(e.equations(), 72.0);
    }
}
