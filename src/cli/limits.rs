//! Resource limits checked before any large allocation.
//!
//! Two kinds: the library's memory budget ([`crate::analysis::budget`], set here from
//! `--max-memory-gb`) against an estimate of what a stage will hold, checked by the
//! stages' own `validate()`, and caps on counts that have no use beyond a bound. Every
//! refusal names the option as typed, the value and the limit; [`option_name`] is the
//! one place a library field maps to its option.

use crate::cli::CliError;

/// `cylindrical stiffness --samples`, `cylindrical rotor --samples-per-mesh`.
pub use crate::analysis::limits::MAX_SAMPLES;
/// The analysis API's limits: `stiffness --positions` (as `ltca`), `--fourier-order`,
/// `--teeth` of the FE meshes (per member), elements per tooth in any direction of
/// `--density`, `wear --cycles` and `--worn-cycles` (pinion revolutions), `dynamics
/// --seconds`, `--transient-seconds`, `--section-revolutions`, `--steps-per-mesh` and
/// its integration steps per state, the values of a comma-separated list.
pub use crate::analysis::limits::{
    MAX_DENSITY_PER_DIRECTION, MAX_DYNAMICS_SECONDS, MAX_DYNAMICS_STEPS, MAX_FOURIER_ORDER,
    MAX_LIST, MAX_MESH_TEETH, MAX_SECTION_REVOLUTIONS, MAX_STEPS_PER_MESH, MAX_STIFFNESS_POSITIONS,
    MAX_WEAR_CYCLES,
};
/// `wear --grid` (nodes per flank in each direction), `wear --path-points`,
/// `--major-points`, `geometry --across`, `--flank-points`, `--fillet-points`: the
/// library's caps.
pub use crate::analysis::limits::{MAX_GEOMETRY_POINTS, MAX_TABLE_POINTS, MAX_WEAR_GRID};
use crate::analysis::limits::{SettingError, check_count, check_real};
/// `tca --positions` (and the TCA flags of `wear`, `mesh`): positions along the path.
pub use crate::analysis::options::MAX_TCA_POSITIONS;
/// `sdof --periods` and `--transient-periods`, `--sweep ...:COUNT`, periods times
/// sweep values of one `sdof` run: the library's caps.
pub use crate::analysis::{MAX_SDOF_PERIODS, MAX_SDOF_SWEEP, MAX_SDOF_TOTAL_PERIODS};

/// Sets the library's memory budget from `--max-memory-gb` (once, at start-up;
/// [`crate::analysis::budget`] holds the model and every stage's check).
pub fn set_budget(max_memory_gb: Option<f64>) -> Result<(), CliError> {
    crate::analysis::budget::set_max_memory_gb(max_memory_gb).map_err(option_error)
}

pub(crate) fn command_line(reason: String) -> CliError {
    CliError::Check {
        step: "command line",
        reason,
    }
}

/// `min <= value <= max` for a count option.
pub fn count(option: &'static str, value: usize, min: usize, max: usize) -> Result<(), CliError> {
    check_count(option, value, min, max).map_err(refusal)
}

/// `min <= value <= max` (finite) for a real option; `unit` follows the numbers.
pub fn real(
    option: &'static str,
    value: f64,
    min: f64,
    max: f64,
    unit: &'static str,
) -> Result<(), CliError> {
    check_real(option, value, (min, max), unit).map_err(refusal)
}

/// A refusal of the analysis API whose field is already the option's name.
fn refusal(e: SettingError) -> CliError {
    command_line(e.to_string())
}

/// A settings refusal of the analysis API ([`crate::analysis::SettingError`]) as the
/// command line's, its fields named as the options (the field and those its message
/// names in backticks).
pub fn option_error(e: SettingError) -> CliError {
    command_line(option_message(e))
}

/// The message of a settings refusal with the options' names ([`option_error`]).
pub(crate) fn option_message(e: SettingError) -> String {
    flags_in(&e.renamed(option_name).to_string())
}

/// The option of a settings field (the one place the library's field names map to the
/// command line's flags): for [`SettingError::renamed`] and the fields a library message
/// names in backticks ([`flags_in`]).
pub(crate) fn option_name(field: &str) -> &str {
    match field {
        "positions" | "options.positions" | "ltca.positions" => "--positions",
        "options.fourier_order" => "--fourier-order",
        "worn_cycles" => "--worn-cycles",
        "ccx_timeout_s" => "--ccx-timeout-s",
        "mesh.teeth" => "--teeth",
        "mesh.density" => "--density",
        "torques" | "torque_sweep" | "options.tca.torque" | "ltca.torque" => "--torque-nm",
        "cycles" => "--cycles",
        "response.seconds" => "--seconds",
        "response.transient_seconds" => "--transient-seconds",
        "response.steps_per_mesh" | "motion.steps_per_mesh" => "--steps-per-mesh",
        "motion.revolutions" => "--section-revolutions",
        "motion.transient_revolutions" => "--section-transient-revolutions",
        "density.across" => "--across",
        "density.flank" => "--flank-points",
        "density.fillet" => "--fillet-points",
        "options.cycles" => "--cycles",
        "options.grid" => "--grid",
        "path_points" => "--path-points",
        "major_points" => "--major-points",
        "compare_ccx" => "--compare-ccx",
        "realizations" | "hunting_study" => "--realizations",
        "dynamic_wear" => "--dynamic-wear",
        "samples" => "--samples",
        "samples_per_mesh" => "--samples-per-mesh",
        "pitch_error_scale" => "--pitch-error-scale",
        "out" => "--out",
        "model.zeta" => "--zeta",
        "model.load" => "--load",
        "model.backlash" => "--backlash",
        "model.omega" => "--omega",
        "model.stiffness" => "--stiffness",
        "model.ste" => "--ste (or --ste-amplitude)",
        "pair" => "PAIR",
        "periods" => "--periods",
        "transient_periods" => "--transient-periods",
        "initial" => "--initial",
        "sweep" => "--sweep",
        "continuation" => "--continuation",
        "jump_threshold" => "--jump-threshold",
        "starts" => "--starts",
        "start_box" | "box" => "--box",
        "basin" => "--basin",
        "max_memory_gb" => "--max-memory-gb",
        "ltca.teeth" => "--teeth",
        "ltca.density" => "--density",
        other => other,
    }
}

/// A library message with each option field it names in backticks (`` `mesh.density` ``)
/// written as the flag that sets it (`--density`); a backticked text that names no
/// option (a value, a pair-file field) stays as it is.
pub(crate) fn flags_in(message: &str) -> String {
    let mut out = String::with_capacity(message.len());
    let mut rest = message;
    while let Some(open) = rest.find('`') {
        let Some(len) = rest[open + 1..].find('`') else {
            break;
        };
        let field = &rest[open + 1..open + 1 + len];
        let flag = option_name(field);
        out.push_str(&rest[..open]);
        if flag.starts_with("--") {
            out.push_str(flag);
        } else {
            out.push_str(&rest[open..open + len + 2]);
        }
        rest = &rest[open + len + 2..];
    }
    out.push_str(rest);
    out
}

/// At most [`MAX_LIST`] values.
pub fn list_len(option: &'static str, len: usize) -> Result<(), CliError> {
    crate::analysis::limits::check_list(option, len).map_err(refusal)
}

/// Checks `--teeth` and `--density` of a spur FE mesh and the memory of its LTCA
/// ([`crate::analysis::budget::check_spur_memory`]) before the pair is read.
pub fn check_spur_mesh(
    command: &str,
    options: &crate::analysis::options::SpurLtcaOptions,
) -> Result<(), CliError> {
    crate::analysis::budget::check_spur_memory(command, options).map_err(option_error)
}

/// `--teeth` of a loaded-contact command (`stiffness`, `ltca`, `cylindrical ltca`,
/// `wear`, `rotor`): odd, so that the observed pair is in the middle, and at least 3,
/// so that the neighbouring pairs that share the load are meshed (1 tooth gives a
/// single-pair k_m); 0 means the command's automatic count where `zero_is_auto`.
pub fn loaded_teeth(teeth: usize, zero_is_auto: bool) -> Result<(), CliError> {
    crate::analysis::limits::check_loaded_teeth("--teeth", teeth, zero_is_auto).map_err(refusal)
}

#[cfg(test)]
mod tests {
    use super::flags_in;

    /// The command line prints the flag where the library names the field, and leaves
    /// backticked text that is no option alone.
    #[test]
    fn flags_in_names_the_flags() {
        assert_eq!(
            flags_in("use a coarser `mesh.density` or fewer `mesh.teeth` (ok)"),
            "use a coarser --density or fewer --teeth (ok)"
        );
        assert_eq!(
            flags_in("invalid gear pair: `face_gear.teeth` = 3: `x"),
            "invalid gear pair: `face_gear.teeth` = 3: `x"
        );
    }
}
