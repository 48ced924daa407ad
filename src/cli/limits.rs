//! Resource limits checked before any large allocation.
//!
//! Two kinds: a memory budget (`--max-memory-gb`, default [`DEFAULT_MEMORY_FRACTION`]
//! of the physical memory in `/proc/meminfo`) against an estimate of what a command
//! will hold (mesh nodes and elements, the factor of the stiffness matrix, stored
//! time samples), and caps on counts that have no use beyond a bound. Every refusal
//! names the option as typed, the value, the estimate and the limit.

use crate::analysis::options::MeshDensity;
use crate::error::Error;
use std::sync::OnceLock;

/// Fraction of the physical memory a command may plan to use by default.
pub const DEFAULT_MEMORY_FRACTION: f64 = 0.5;
/// Budget when `/proc/meminfo` cannot be read (GB).
pub const FALLBACK_MEMORY_GB: f64 = 4.0;
/// Largest `--max-memory-gb`.
pub const MAX_MEMORY_GB: f64 = 4096.0;

/// `tca --positions` (and the TCA flags of `wear`, `mesh`): positions along the path.
pub const MAX_TCA_POSITIONS: usize = 2001;
/// `stiffness --positions`: positions over a mesh cycle (as `ltca`).
pub const MAX_STIFFNESS_POSITIONS: usize = crate::analysis::options::MAX_LTCA_POSITIONS;
/// `stiffness --fourier-order`.
pub const MAX_FOURIER_ORDER: usize = 64;
/// `--teeth` of the FE meshes (per member).
pub const MAX_MESH_TEETH: usize = 15;
/// Elements per tooth in any direction of `--density`.
pub const MAX_DENSITY_PER_DIRECTION: usize = 1000;
/// `dynamics --seconds` and `--transient-seconds` (s).
pub const MAX_DYNAMICS_SECONDS: f64 = 10.0;
/// `dynamics --section-revolutions` and `--section-transient-revolutions`.
pub const MAX_SECTION_REVOLUTIONS: usize = 10_000;
/// `dynamics --steps-per-mesh`.
pub const MAX_STEPS_PER_MESH: usize = 5000;
/// Integration steps of one dynamics state (recorded + transient).
pub const MAX_DYNAMICS_STEPS: f64 = 2e7;
/// `sdof --periods` and `--transient-periods`.
pub const MAX_SDOF_PERIODS: usize = 1_000_000;
/// `sdof --sweep ...:COUNT`.
pub const MAX_SDOF_SWEEP: usize = 10_000;
/// Periods times sweep values of one `sdof` run.
pub const MAX_SDOF_TOTAL_PERIODS: f64 = 5e7;
/// `wear --cycles` (pinion revolutions).
pub const MAX_WEAR_CYCLES: f64 = 1e11;
/// `wear --grid` (nodes per flank in each direction).
pub const MAX_WEAR_GRID: usize = 401;
/// `wear --path-points`, `--major-points`.
pub const MAX_TABLE_POINTS: usize = 1000;
/// `geometry --across`, `--flank-points`, `--fillet-points`.
pub const MAX_GEOMETRY_POINTS: usize = 2001;
/// `cylindrical stiffness --samples`, `cylindrical rotor --samples-per-mesh`.
pub const MAX_SAMPLES: usize = 100_000;
/// Values of a comma-separated list (`--worn-cycles`, `--torque-nm`, `--cycles`).
pub const MAX_LIST: usize = 100;

/// Bytes per node of the `mesh` command (members, assembly, deck, VTU and STL text;
/// measured: the default 5-tooth 51x81x4 mesh, 333,112 nodes, peaks at 306 MB, 920
/// bytes per node; kept with a margin).
const MESH_BYTES_PER_NODE: f64 = 1500.0;

static BUDGET_BYTES: OnceLock<f64> = OnceLock::new();

/// Physical memory (bytes) from `/proc/meminfo`'s `MemTotal`.
pub fn physical_memory_bytes() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = text.lines().find(|l| l.starts_with("MemTotal:"))?;
    let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024.0)
}

/// Sets the budget from `--max-memory-gb` (once, at start-up).
pub fn set_budget(max_memory_gb: Option<f64>) -> Result<(), Error> {
    let bytes = match max_memory_gb {
        Some(gb) => {
            if !(gb.is_finite() && gb > 0.0 && gb <= MAX_MEMORY_GB) {
                return Err(command_line(format!(
                    "--max-memory-gb must be positive and at most {MAX_MEMORY_GB}, got {gb}"
                )));
            }
            gb * 1e9
        }
        None => default_budget_bytes(),
    };
    let _ = BUDGET_BYTES.set(bytes);
    Ok(())
}

fn default_budget_bytes() -> f64 {
    physical_memory_bytes().map_or(FALLBACK_MEMORY_GB * 1e9, |b| b * DEFAULT_MEMORY_FRACTION)
}

/// The memory budget (bytes).
pub fn budget_bytes() -> f64 {
    *BUDGET_BYTES.get_or_init(default_budget_bytes)
}

fn gb(bytes: f64) -> String {
    if bytes >= 1e12 {
        format!("{:.2e} GB", bytes / 1e9)
    } else {
        format!("{:.2} GB", bytes / 1e9)
    }
}

pub(crate) fn command_line(reason: String) -> Error {
    Error::Check {
        step: "command line",
        reason,
    }
}

/// Refuses `estimate` bytes above the budget; `what` says what was estimated from
/// which options.
pub fn check_memory(what: &str, estimate: f64) -> Result<(), Error> {
    let budget = budget_bytes();
    if estimate.is_nan() || estimate > budget {
        return Err(command_line(format!(
            "{what} needs about {} of memory, above the limit of {} (--max-memory-gb; \
             default {:.0} % of the physical memory); use a coarser setting or raise \
             --max-memory-gb",
            gb(estimate),
            gb(budget),
            DEFAULT_MEMORY_FRACTION * 100.0
        )));
    }
    Ok(())
}

/// `min <= value <= max` for a count option.
pub fn count(option: &str, value: usize, min: usize, max: usize) -> Result<(), Error> {
    if value < min || value > max {
        return Err(command_line(format!(
            "{option} must be between {min} and {max}, got {value}"
        )));
    }
    Ok(())
}

/// `min <= value <= max` (finite) for a real option; `unit` follows the numbers.
pub fn real(option: &str, value: f64, min: f64, max: f64, unit: &str) -> Result<(), Error> {
    if !(value.is_finite() && value >= min && value <= max) {
        return Err(command_line(format!(
            "{option} must be a finite number between {} and {}{unit}, got {value}",
            plain(min),
            plain(max)
        )));
    }
    Ok(())
}

/// A limit as a user writes it: `0`, `400`, `0.5`, `1e11`.
fn plain(x: f64) -> String {
    if x == 0.0 || (1e-3..1e6).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// At most [`MAX_LIST`] values.
pub fn list_len(option: &str, len: usize) -> Result<(), Error> {
    if len > MAX_LIST {
        return Err(command_line(format!(
            "{option}: at most {MAX_LIST} values, got {len}"
        )));
    }
    Ok(())
}

/// Estimated size of the two members' FE meshes.
#[derive(Debug, Clone, Copy)]
pub struct MeshEstimate {
    pub elements: f64,
    pub nodes: f64,
}

impl MeshEstimate {
    /// Both members, `teeth` teeth of `density` each plus their rims (the rim adds
    /// about half the tooth elements; nodes about equal the elements of a hex mesh).
    pub fn new(teeth: usize, d: MeshDensity) -> Self {
        let tooth = d.width as f64 * d.height as f64 * d.thickness as f64;
        let elements = 2.0 * teeth as f64 * tooth * 1.5;
        let nodes = 2.0
            * teeth as f64
            * (d.width as f64 + 1.0)
            * (d.height as f64 + 1.0)
            * (d.thickness as f64 + 1.0)
            * 1.5;
        Self { elements, nodes }
    }
    /// Equations of the FE models (3 per node).
    pub fn equations(&self) -> f64 {
        3.0 * self.nodes
    }
    /// Memory of meshing and exporting (the `mesh` command).
    pub fn mesh_bytes(&self) -> f64 {
        self.nodes * MESH_BYTES_PER_NODE
    }
    /// Memory of factoring and solving with both factors held (the `stress` and `ltca`
    /// commands).
    pub fn factor_bytes(&self) -> f64 {
        self.mesh_bytes() + crate::fe::memory::solve_bytes_estimate(self.equations())
    }
    /// Memory of factoring and condensing one member after the other (the `stiffness`
    /// command without `--compare-ccx`).
    pub fn released_factor_bytes(&self) -> f64 {
        self.mesh_bytes() + crate::fe::memory::released_solve_bytes_estimate(self.equations())
    }
}

/// Checks `--teeth` and `--density` of an FE mesh and the memory of `bytes(estimate)`.
pub fn check_mesh(
    command: &str,
    teeth: usize,
    density: MeshDensity,
    bytes: impl Fn(&MeshEstimate) -> f64,
) -> Result<MeshEstimate, Error> {
    count("--teeth", teeth, 1, MAX_MESH_TEETH)?;
    for (dir, v) in [
        ("width", density.width),
        ("height", density.height),
        ("thickness", density.thickness),
    ] {
        if v > MAX_DENSITY_PER_DIRECTION {
            return Err(command_line(format!(
                "--density {}x{}x{}: {v} elements in the {dir} direction, above the cap of \
                 {MAX_DENSITY_PER_DIRECTION}",
                density.width, density.height, density.thickness
            )));
        }
    }
    let e = MeshEstimate::new(teeth, density);
    check_memory(
        &format!(
            "{command} --density {}x{}x{} --teeth {teeth} (about {:.3e} elements, {:.3e} nodes)",
            density.width, density.height, density.thickness, e.elements, e.nodes
        ),
        bytes(&e),
    )?;
    Ok(e)
}

/// Parses `--density` as typed (`WxHxT`), naming the option in errors.
pub fn parse_density(s: &str) -> Result<MeshDensity, Error> {
    s.parse::<MeshDensity>()
        .map_err(|e| command_line(format!("--density {s}: {e}")))
}

/// `--teeth` of a loaded-contact command (`stiffness`, `ltca`, `cylindrical ltca`,
/// `wear`, `rotor`): odd, so that the observed pair is in the middle, and at least 3,
/// so that the neighbouring pairs that share the load are meshed (1 tooth gives a
/// single-pair k_m); 0 means the command's automatic count where `zero_is_auto`.
pub fn loaded_teeth(teeth: usize, zero_is_auto: bool) -> Result<(), Error> {
    if zero_is_auto && teeth == 0 {
        return Ok(());
    }
    if teeth < 3 || teeth.is_multiple_of(2) || teeth > MAX_MESH_TEETH {
        return Err(command_line(format!(
            "--teeth must be odd, from 3 to {MAX_MESH_TEETH} (the load-sharing neighbours of \
             the middle pair are meshed){}, got {teeth}",
            if zero_is_auto {
                ", or 0 (automatic)"
            } else {
                ""
            }
        )));
    }
    Ok(())
}
