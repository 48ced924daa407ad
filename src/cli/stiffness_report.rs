//! `facegear stiffness`: its options; the stage and its files are
//! [`crate::analysis::FaceGearStiffness`].

use super::{create_dir, load_pair};
use crate::analysis::options::FaceGearDrive;
use crate::error::Error;
use std::path::PathBuf;

/// Arguments of `stiffness`.
#[derive(Debug, clap::Args)]
pub struct StiffnessArgs {
    /// Gear-pair file (TOML); the embedded default pair when left out.
    pub pair: Option<PathBuf>,
    /// Output folder (created if missing).
    #[arg(long, default_value = "out/stiffness")]
    pub out: PathBuf,
    /// Mesh positions across one mesh cycle.
    #[arg(long, default_value_t = 20)]
    pub positions: usize,
    /// Wear cycles of the worn flanks compared with the new ones (0: new only).
    #[arg(long = "worn-cycles", default_value_t = 0.0)]
    pub worn_cycles: f64,
    /// Consecutive teeth per member.
    #[arg(long, default_value_t = 5)]
    pub teeth: usize,
    /// Elements per tooth: face width x tooth height x tooth thickness (seed: 51x81x4).
    #[arg(long, default_value = "51x81x4")]
    pub density: String,
    /// Fourier order of the k_m(t) fit.
    #[arg(long = "fourier-order", default_value_t = 4)]
    pub fourier_order: usize,
    /// Also solve position 0 with CalculiX (`ccx` on PATH) and compare.
    #[arg(long = "compare-ccx")]
    pub compare_ccx: bool,
    /// Wall-time limit of the ccx run, s (it is stopped beyond).
    #[arg(long = "ccx-timeout-s", default_value_t = crate::analysis::options::DEFAULT_CCX_TIMEOUT_S)]
    pub ccx_timeout_s: f64,
}

pub use crate::analysis::{FaceGearStiffness as StiffnessReport, StiffnessSettings};

/// `facegear stiffness`.
pub fn run_stiffness(args: &StiffnessArgs) -> Result<(), Error> {
    use super::limits;
    let density = limits::parse_density(&args.density)?;
    limits::count(
        "--positions",
        args.positions,
        2,
        limits::MAX_STIFFNESS_POSITIONS,
    )?;
    limits::count(
        "--fourier-order",
        args.fourier_order,
        0,
        limits::MAX_FOURIER_ORDER,
    )?;
    if 2 * args.fourier_order + 1 > args.positions {
        return Err(limits::command_line(format!(
            "--fourier-order {} needs at least {} --positions (2 x order + 1), got {}",
            args.fourier_order,
            2 * args.fourier_order + 1,
            args.positions
        )));
    }
    limits::real(
        "--worn-cycles",
        args.worn_cycles,
        0.0,
        limits::MAX_WEAR_CYCLES,
        " cycles",
    )?;
    limits::real(
        "--ccx-timeout-s",
        args.ccx_timeout_s,
        1.0,
        7.0 * 86400.0,
        " s",
    )?;
    limits::loaded_teeth(args.teeth, false)?;
    limits::check_mesh("stiffness", args.teeth, density, |e| e.factor_bytes())?;
    let pair = load_pair(args.pair.as_deref())?;
    let drive = FaceGearDrive::try_new(&pair)?;
    let mut settings = StiffnessSettings::new(&drive);
    settings.mesh.teeth = args.teeth;
    settings.mesh.density = density;
    settings.ccx_timeout_s = args.ccx_timeout_s;
    settings.options.positions = args.positions;
    settings.options.fourier_order = args.fourier_order;
    settings.worn_cycles = args.worn_cycles;
    settings.compare_ccx = args.compare_ccx;
    let report = super::with_progress("stiffness", |progress| {
        StiffnessReport::compute(&drive, &settings, None, progress)
    })?;
    create_dir(&args.out)?;
    report.write(&args.out)?;
    let km = report.new.curve.stats();
    eprintln!(
        "facegear: stiffness of '{}' written to {} (k_m {:.4e} N/m mean, {:.4e} to {:.4e}; factor {:.1} s, solve {:.1} s)",
        pair.name,
        crate::cli::shown(&args.out),
        km.mean * 1e3,
        km.min * 1e3,
        km.max * 1e3,
        report.new.factor_seconds,
        report.new.solve_seconds
    );
    Ok(())
}
