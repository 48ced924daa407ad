//! The `facegear` command line.
//!
//! `facegear geometry [PAIR.toml] --out DIR`, `facegear tca [PAIR.toml] --out DIR
//! [--de MM] [--dq MM] [--dgamma-deg DEG] [--positions N]`, `facegear sdof --out DIR
//! [--sweep omega=FROM:TO:COUNT]` (SDOF backlash dynamics) and `facegear run
//! [PAIR.toml] --out DIR` (every stage, each in its own sub-folder, with the stages'
//! summaries merged into `DIR/summary.json`; its stiffness step meshes
//! [`crate::analysis::RUN_STIFFNESS_DENSITY`]); `facegear stiffness` is in [`stiffness_report`];
//! `facegear cylindrical hunting --teeth Z1/Z2 --rpm N --out DIR` and `facegear
//! cylindrical stiffness` for spur pairs ([`cylindrical_report`]).
//! Without a pair file the embedded default pair (`geometry/face-gear-seed.toml`) is
//! used. Every command computes all its results before it writes anything, writes each
//! file atomically (temporary name, then rename) and exits non-zero with a message
//! naming the failing field or step.

mod cylindrical_report;
mod cylindrical_wear_report;
mod error;
mod face_ltca_report;
mod hunting_report;
pub mod limits;
mod loaded_mesh;
mod ltca_report;
mod mesh_report;
mod progress;
mod rotor_report;
mod sdof_report;
mod stiffness_report;
mod stress_report;

pub use crate::analysis::{CylindricalStiffnessReport, StiffnessMethod};
pub use crate::analysis::{
    DynamicsReport, DynamicsSettings, FaceGearGeometry as GeometryReport, GeometryOptions,
    TcaReport, WearReport, WearSettings,
};
pub use crate::analysis::{StiffnessSource, pair_stiffness_series as sdof_pair_stiffness_series};
pub use cylindrical_report::CylindricalStiffnessArgs;
pub use error::CliError;
pub use stiffness_report::{StiffnessReport, StiffnessSettings};

use crate::analysis::FaceGearAnalysis;
use crate::gear_data::GearPair;
use clap::{Parser, Subcommand};
use progress::{say, wear_progress, with_progress};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Face-gear tooth contact analysis.
#[derive(Debug, Parser)]
#[command(name = "facegear", version, about)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
    /// Memory a command may plan to use, GB (default: half of the physical memory).
    #[arg(long = "max-memory-gb", global = true)]
    pub max_memory_gb: Option<f64>,
    /// No progress bars and no closing line on stderr: errors and notes only (bars
    /// are drawn only when stderr is a terminal anyway).
    #[arg(long, global = true)]
    pub quiet: bool,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Generate the pinion and the face gear, compute the limits L1 and L2, and write
    /// tables, STL and a plot of the face-gear tooth sections.
    Geometry(GeometryArgs),
    /// Tooth contact analysis: path of contact, transmission error, contact ellipses.
    Tca(TcaArgs),
    /// Archard wear over load cycles, staged with the flanks rebuilt and the TCA redone.
    Wear(WearArgs),
    /// Multi-tooth hexahedral FE meshes of new or worn teeth, input decks, VTU and STL.
    Mesh(mesh_report::MeshArgs),
    /// Loaded contact by influence coefficients on the native FE models: mesh
    /// stiffness over a mesh cycle and its Fourier series, new against worn.
    Stiffness(stiffness_report::StiffnessArgs),
    /// Tooth stresses from the loaded FE contact: root stress of every tooth and
    /// contact pressure over a mesh cycle, new against worn; CSV, PNG, VTU.
    Stress(stress_report::StressArgs),
    /// Loaded contact analysis of the face gear (new and worn flanks): pressure, load
    /// sharing, contact area, loaded TE and k_m over a mesh cycle.
    Ltca(face_ltca_report::FaceLtcaArgs),
    /// USTE and the 6-DOF dynamic response, new against worn, with signal analysis.
    Dynamics(DynamicsArgs),
    /// SDOF backlash dynamics: Poincare section, Lyapunov exponent, bifurcation sweep.
    Sdof(sdof_report::SdofArgs),
    /// Run the whole pipeline (geometry, TCA, wear, FE deck, stiffness, dynamics) on a
    /// pair.
    Run(GeometryArgs),
    /// Build `report.html` in an output folder of `run` from its summary.json files,
    /// pair.toml and PNGs (the page `run` writes).
    Report(ReportArgs),
    /// Cylindrical (spur and helical) gear pairs.
    Cylindrical {
        #[command(subcommand)]
        command: CylindricalCommand,
    },
}

/// The subcommands of `cylindrical`.
#[derive(Debug, Subcommand)]
pub enum CylindricalCommand {
    /// Hunting-tooth analysis: N_ap, c_ht and f_m, f_ap, f_ht of a pair at a speed.
    Hunting(hunting_report::HuntingArgs),
    /// Mesh stiffness (potential energy or ISO 6336), new and worn: summary, CSV, PNG.
    Stiffness(CylindricalStiffnessArgs),
    /// Steady forced response of the geared rotor: DLC, DTE and its spectrum.
    Rotor(rotor_report::RotorArgs),
    /// Loaded contact on FE meshes of both gears over the hunting-tooth period: k_m,
    /// STE, load sharing.
    Ltca(ltca_report::CylindricalLtcaArgs),
    /// Tooth-by-tooth Archard wear over the life on the LTCA of the hunting-tooth
    /// period (pitch errors, lubrication regime), with the hunting-tooth study.
    Wear(cylindrical_wear_report::CylindricalWearArgs),
}

/// Arguments of `report`.
#[derive(Debug, clap::Args)]
pub struct ReportArgs {
    /// Output folder of `facegear run`; `report.html` is written into it.
    pub dir: PathBuf,
}

/// Arguments of `dynamics`.
#[derive(Debug, clap::Args)]
pub struct DynamicsArgs {
    /// Gear-pair file (TOML); the embedded default pair when left out.
    pub pair: Option<PathBuf>,
    /// Output folder (created if missing).
    #[arg(long, default_value = "out")]
    pub out: PathBuf,
    /// Wear states, cycles (0: new flanks), comma-separated.
    #[arg(long = "worn-cycles", value_delimiter = ',', default_values_t = [0.0, 5e7, 15e7])]
    pub worn_cycles: Vec<f64>,
    /// Pinion torques of a sweep (new flanks), N m, comma-separated.
    #[arg(long = "torque-nm", value_delimiter = ',')]
    pub torque_nm: Vec<f64>,
    /// Recorded seconds after the transient (rounded up to whole pinion revolutions).
    #[arg(long, default_value_t = 0.2)]
    pub seconds: f64,
    /// Discarded transient, seconds.
    #[arg(long = "transient-seconds", default_value_t = 0.1)]
    pub transient_seconds: f64,
    /// Steps per mesh period.
    #[arg(long = "steps-per-mesh", default_value_t = 200)]
    pub steps_per_mesh: usize,
    /// Integrator: fixed-step RK4 or adaptive Dormand-Prince 5(4).
    #[arg(long, value_enum, default_value_t = IntegratorArg::Rk4)]
    pub integrator: IntegratorArg,
    /// Recorded pinion revolutions of the motion analysis (Poincare section once a
    /// revolution, largest Lyapunov exponent, motion class).
    #[arg(long = "section-revolutions", default_value_t = 64)]
    pub section_revolutions: usize,
    /// Transient pinion revolutions of the motion analysis.
    #[arg(long = "section-transient-revolutions", default_value_t = 36)]
    pub section_transient_revolutions: usize,
    /// Source of each state's mesh stiffness k(t) [default: the pair file's
    /// `[dynamics.mesh_stiffness]` when it gives one, else the LTCA of each state].
    #[arg(long = "stiffness-source", value_enum)]
    pub stiffness_source: Option<crate::analysis::MeshStiffnessSource>,
    /// Form of the wear excitation e_wear the model integrates (both are reported).
    #[arg(long = "wear-excitation", value_enum, default_value_t = crate::analysis::WearExcitationForm::LoadedTe)]
    pub wear_excitation: crate::analysis::WearExcitationForm,
}

/// `--integrator`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum IntegratorArg {
    /// Classical fourth-order Runge-Kutta at the fixed step.
    Rk4,
    /// Dormand-Prince 5(4) with step-size control.
    Dopri5,
}

fn run_dynamics_command(args: &DynamicsArgs) -> Result<(), CliError> {
    let pair = load_pair(args.pair.as_deref())?;
    let drive = crate::analysis::options::FaceGearDrive::try_new(&pair)?;
    let mut s = DynamicsSettings::new(&drive);
    s.worn_cycles = args.worn_cycles.clone();
    s.torques = args.torque_nm.iter().map(|t| t * 1e3).collect();
    s.response.seconds = args.seconds;
    s.response.transient_seconds = args.transient_seconds;
    s.response.steps_per_mesh = args.steps_per_mesh;
    s.motion.steps_per_mesh = args.steps_per_mesh;
    s.motion.revolutions = args.section_revolutions;
    s.motion.transient_revolutions = args.section_transient_revolutions;
    s.stiffness_source = args.stiffness_source;
    s.wear_excitation = args.wear_excitation;
    s.validate(&drive).map_err(limits::option_error)?;
    crate::analysis::MeshStiffnessSource::resolve(s.stiffness_source, &drive)?;
    if args.torque_nm.iter().any(|t| !(t.is_finite() && *t > 0.0)) {
        return Err(CliError::Check {
            step: "command line",
            reason: format!(
                "--torque-nm values must be positive, got {:?}",
                args.torque_nm
            ),
        });
    }
    s.response.integrator = match args.integrator {
        IntegratorArg::Rk4 => crate::analysis::options::Integrator::Rk4,
        IntegratorArg::Dopri5 => crate::analysis::options::Integrator::Dopri5,
    };
    let bar = progress::bar(
        (s.worn_cycles.len() + s.torques.len()) as u64,
        "dynamics {bar:40} {pos}/{len} states",
    );
    let b = bar.clone();
    let report = DynamicsReport::compute(&drive, &s, &mut |done, _| b.set_position(done as u64));
    bar.finish_and_clear();
    let report = report?;
    create_dir(&args.out)?;
    report.write(&args.out)?;
    say!(
        "facegear: dynamics of '{}' written to {} ({} states)",
        pair.name,
        crate::cli::shown(&args.out),
        report.states.len() + report.sweep.len()
    );
    Ok(())
}

/// Arguments of `wear`.
#[derive(Debug, clap::Args)]
pub struct WearArgs {
    /// Gear-pair file (TOML); the embedded default pair when left out.
    pub pair: Option<PathBuf>,
    /// Output folder (created if missing).
    #[arg(long, default_value = "out")]
    pub out: PathBuf,
    /// Cycles (pinion revolutions) to report, comma-separated, ascending.
    #[arg(long, value_delimiter = ',', default_values_t = [5e7, 10e7, 15e7])]
    pub cycles: Vec<f64>,
    /// Pinion torque(s), N m; several values run a torque sweep (the first is the main run).
    #[arg(long = "torque-nm", value_delimiter = ',')]
    pub torque_nm: Vec<f64>,
    /// Pure linear law h = N k p s on the new flanks (no stages, no rebuilt flanks).
    #[arg(long)]
    pub linear: bool,
    /// Contact model of the wear life: the loaded contact analysis (new and worn
    /// flanks) or the point-contact TCA with Hertz ellipses.
    #[arg(long, value_enum, default_value_t = crate::analysis::ContactKind::Loaded)]
    pub contact: crate::analysis::ContactKind,
    /// Largest wear increment of a stage, um.
    #[arg(long = "stage-threshold-um", default_value_t = 2.0)]
    pub stage_threshold_um: f64,
    /// Grid nodes per flank in each direction.
    #[arg(long, default_value_t = 41)]
    pub grid: usize,
    /// Path points of the seed's discretized-ellipse table.
    #[arg(long = "path-points", default_value_t = 12)]
    pub path_points: usize,
    /// Points on the major axis in that table.
    #[arg(long = "major-points", default_value_t = 11)]
    pub major_points: usize,
    #[command(flatten)]
    pub tca: TcaFlags,
}

impl WearArgs {
    pub fn settings(&self) -> Result<WearSettings, CliError> {
        let mut tca = self.tca.options()?;
        limits::list_len("--cycles", self.cycles.len())?;
        limits::list_len("--torque-nm", self.torque_nm.len())?;
        if self.cycles.is_empty() {
            return Err(limits::command_line(
                "--cycles needs at least one value".into(),
            ));
        }
        limits::real(
            "--stage-threshold-um",
            self.stage_threshold_um,
            0.01,
            1000.0,
            " um",
        )?;
        let torques: Vec<f64> = self.torque_nm.iter().map(|t| t * 1e3).collect();
        if torques.iter().any(|t| !(t.is_finite() && *t > 0.0)) {
            return Err(CliError::Check {
                step: "command line",
                reason: format!(
                    "--torque-nm values must be positive, got {:?}",
                    self.torque_nm
                ),
            });
        }
        tca.torque = torques.first().copied();
        let settings = WearSettings {
            options: crate::analysis::options::WearOptions {
                cycles: self.cycles.clone(),
                stage_threshold: self.stage_threshold_um * 1e-3,
                update_geometry: !self.linear,
                grid: (self.grid, self.grid),
                tca,
                wear_coefficient: None,
            },
            torque_sweep: if torques.len() > 1 {
                torques
            } else {
                Vec::new()
            },
            path_points: self.path_points,
            major_points: self.major_points,
            contact: self.contact,
        };
        settings.validate().map_err(limits::option_error)?;
        Ok(settings)
    }
}

/// Arguments of `tca`.
#[derive(Debug, clap::Args)]
pub struct TcaArgs {
    /// Gear-pair file (TOML); the embedded default pair when left out.
    pub pair: Option<PathBuf>,
    /// Output folder (created if missing).
    #[arg(long, default_value = "out")]
    pub out: PathBuf,
    #[command(flatten)]
    pub tca: TcaFlags,
}

/// Misalignments and TCA settings.
#[derive(Debug, Clone, clap::Args)]
pub struct TcaFlags {
    #[command(flatten)]
    pub misalignment: MisalignmentFlags,
    /// Positions along the path of contact of one tooth pair.
    #[arg(long, default_value_t = 41)]
    pub positions: usize,
    /// Elastic approach of the unloaded contact ellipse, mm.
    #[arg(long, default_value_t = crate::analysis::options::DEFAULT_APPROACH)]
    pub approach: f64,
}

/// The misalignments of the drive (`tca`, `wear`, `mesh` and `ltca` take the same
/// group), each within its documented range (`facegear::tca::ranges`).
#[derive(Debug, Clone, Default, clap::Args)]
pub struct MisalignmentFlags {
    /// Offset of the pinion axis along x_f (crossed axes), mm.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub de: f64,
    /// Axial shift of the face gear toward the pinion, mm.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub dq: f64,
    /// Shaft-angle error, deg.
    #[arg(long = "dgamma-deg", default_value_t = 0.0, allow_hyphen_values = true)]
    pub dgamma_deg: f64,
    /// Axial shift of the pinion along its axis, mm.
    #[arg(
        long = "pinion-axial",
        default_value_t = 0.0,
        allow_hyphen_values = true
    )]
    pub pinion_axial: f64,
}

impl MisalignmentFlags {
    /// The misalignment, each value finite (not yet checked against the ranges).
    pub fn misalignment(&self) -> Result<crate::analysis::options::Misalignment, CliError> {
        for (field, v) in [
            ("--de", self.de),
            ("--dq", self.dq),
            ("--dgamma-deg", self.dgamma_deg),
            ("--pinion-axial", self.pinion_axial),
        ] {
            if !v.is_finite() {
                return Err(CliError::Check {
                    step: "command line",
                    reason: format!("{field} must be a finite number, got {v}"),
                });
            }
        }
        Ok(crate::analysis::options::Misalignment {
            offset: self.de,
            face_gear_axial: self.dq,
            shaft_angle: self.dgamma_deg.to_radians(),
            pinion_axial: self.pinion_axial,
        })
    }

    /// [`Self::misalignment`] checked against the drive's ranges
    /// (`facegear::tca::ranges`); a refusal names the option as typed, as `tca`'s.
    pub fn misalignment_for(
        &self,
        drive: &crate::analysis::options::FaceGearDrive,
    ) -> Result<crate::analysis::options::Misalignment, CliError> {
        let m = self.misalignment()?;
        crate::analysis::options::check_misalignment(drive, &m).map_err(named_tca_option)?;
        Ok(m)
    }
}

impl TcaFlags {
    pub fn options(&self) -> Result<crate::analysis::options::TcaOptions, CliError> {
        let misalignment = self.misalignment.misalignment()?;
        if !self.approach.is_finite() {
            return Err(CliError::Check {
                step: "command line",
                reason: format!("--approach must be a finite number, got {}", self.approach),
            });
        }
        limits::count("--positions", self.positions, 2, limits::MAX_TCA_POSITIONS)?;
        if !(self.approach > 0.0 && self.approach <= 1.0) {
            return Err(limits::command_line(format!(
                "--approach must be positive and at most 1 mm, got {}",
                self.approach
            )));
        }
        Ok(crate::analysis::options::TcaOptions {
            misalignment,
            positions: self.positions,
            approach: self.approach,
            ..Default::default()
        })
    }
    /// [`Self::options`] checked against the drive's misalignment ranges
    /// (`facegear::tca::ranges`); a refusal names the option as typed.
    pub fn options_for(
        &self,
        drive: &crate::analysis::options::FaceGearDrive,
    ) -> Result<crate::analysis::options::TcaOptions, CliError> {
        let options = self.options()?;
        options.validate(drive).map_err(named_tca_option)?;
        Ok(options)
    }
}

/// The command-line option of a field of the TCA options (the one place the names
/// map).
fn tca_flag(field: &str) -> Option<&'static str> {
    Some(match field {
        "misalignment.offset" => "--de",
        "misalignment.face_gear_axial" => "--dq",
        "misalignment.shaft_angle" => "--dgamma-deg",
        "misalignment.pinion_axial" => "--pinion-axial",
        "positions" => "--positions",
        "approach" => "--approach",
        _ => return None,
    })
}

/// A TCA option refused by the library, as a command-line error naming the option.
fn named_tca_option(e: crate::analysis::options::TcaError) -> CliError {
    use crate::analysis::options::TcaError;
    match &e {
        TcaError::OutOfRange {
            field,
            value,
            limit,
            unit,
            why,
        } => match tca_flag(field) {
            Some(flag) => limits::command_line(format!(
                "{flag} {value} {unit} is outside the range the TCA models, |{flag}| <= \
                 {limit} {unit} ({why})"
            )),
            None => e.into(),
        },
        TcaError::NotFinite { field, value } => match tca_flag(field) {
            Some(flag) => {
                limits::command_line(format!("{flag} must be a finite number, got {value}"))
            }
            None => e.into(),
        },
        TcaError::Positions { got, min, max } => limits::command_line(format!(
            "--positions must be between {min} and {max}, got {got}"
        )),
        TcaError::Approach { value, max_mm } => limits::command_line(format!(
            "--approach must be positive and at most {max_mm} mm, got {value}"
        )),
        _ => e.into(),
    }
}

impl Default for TcaFlags {
    fn default() -> Self {
        Self {
            misalignment: MisalignmentFlags::default(),
            positions: 41,
            approach: crate::analysis::options::DEFAULT_APPROACH,
        }
    }
}

/// Arguments of `geometry` and `run`.
#[derive(Debug, clap::Args)]
pub struct GeometryArgs {
    /// Gear-pair file (TOML); the embedded default pair when left out.
    pub pair: Option<PathBuf>,
    /// Output folder (created if missing).
    #[arg(long, default_value = "out")]
    pub out: PathBuf,
    /// Grid stations across the face width.
    #[arg(long, default_value_t = 51)]
    pub across: usize,
    /// Grid points along the working flank's profile.
    #[arg(long, default_value_t = 41)]
    pub flank_points: usize,
    /// Grid points along the fillet.
    #[arg(long, default_value_t = 16)]
    pub fillet_points: usize,
}

/// Loads the pair named on the command line, or the embedded default.
pub fn load_pair(path: Option<&Path>) -> Result<GearPair, CliError> {
    Ok(match path {
        Some(p) => GearPair::from_file(p)?,
        None => GearPair::default_pair()?,
    })
}

fn geometry_options(args: &GeometryArgs) -> Result<GeometryOptions, CliError> {
    let options = GeometryOptions {
        density: crate::analysis::options::GridDensity {
            across: args.across,
            flank: args.flank_points,
            fillet: args.fillet_points,
            ..Default::default()
        },
    };
    options.validate().map_err(limits::option_error)?;
    Ok(options)
}

fn run_geometry(args: &GeometryArgs, out: &Path) -> Result<(), CliError> {
    let pair = load_pair(args.pair.as_deref())?;
    let report = FaceGearAnalysis::new(&pair)?.geometry(&geometry_options(args)?)?;
    create_dir(out)?;
    report.write(out)?;
    say!(
        "facegear: geometry of '{}' written to {} (L1 = {:.3} mm, L2 = {:.3} mm, max meshing residual {:.2e})",
        pair.name,
        crate::cli::shown(out),
        report.drive.l1.radius,
        report.drive.l2.radius,
        report.max_meshing_residual
    );
    Ok(())
}

fn run_tca(args: &TcaArgs) -> Result<(), CliError> {
    let pair = load_pair(args.pair.as_deref())?;
    let drive = crate::analysis::options::FaceGearDrive::try_new(&pair)?;
    let report = TcaReport::compute(&drive, &args.tca.options_for(&drive)?)?;
    create_dir(&args.out)?;
    report.write(&args.out)?;
    let s = report.summary()?;
    say!(
        "facegear: TCA of '{}' written to {} (TE max {:.3e} arcsec, contact radius {:.3} mm, edge contact {})",
        pair.name,
        crate::cli::shown(&args.out),
        s.get("te_max_abs_arcsec")
            .and_then(|v| v.as_f64())
            .unwrap_or(f64::NAN),
        s.get("contact_radius_mean_mm")
            .and_then(|v| v.as_f64())
            .unwrap_or(f64::NAN),
        report.result.edge_contact
    );
    Ok(())
}

fn run_wear_command(args: &WearArgs) -> Result<(), CliError> {
    let pair = load_pair(args.pair.as_deref())?;
    let drive = crate::analysis::options::FaceGearDrive::try_new(&pair)?;
    let settings = args.settings()?;
    args.tca.options_for(&drive)?;
    let total = settings.options.cycles.last().copied().unwrap_or(1.0);
    let (bar, mut progress) = wear_progress(total);
    let report = WearReport::compute(&drive, &settings, &mut progress);
    bar.finish_and_clear();
    let report = report?;
    create_dir(&args.out)?;
    report.write(&args.out)?;
    let last = report.result.snapshots.last();
    say!(
        "facegear: wear of '{}' written to {} ({} stages; after {:e} cycles: pinion {:.3} um, face gear {:.3} um)",
        pair.name,
        crate::cli::shown(&args.out),
        report.result.stages,
        last.map_or(0.0, |s| s.cycles),
        last.map_or(0.0, |s| s.map.pinion.max_depth() * 1e3),
        last.map_or(0.0, |s| s.map.face_gear.max_depth() * 1e3),
    );
    if let Some((cycles, e)) = &report.result.update_stopped {
        eprintln!("facegear: note: the flank update stopped after {cycles:e} cycles: {e}");
    }
    Ok(())
}

/// The whole pipeline ([`crate::analysis::FaceGearPipeline`]): every stage computed
/// first, then written into its sub-folder with the merged summary.
fn run_pipeline(args: &GeometryArgs) -> Result<(), CliError> {
    let pair = load_pair(args.pair.as_deref())?;
    let analysis = FaceGearAnalysis::new(&pair)?;
    let options = crate::analysis::PipelineOptions {
        geometry: geometry_options(args)?,
        tca: TcaFlags::default().options()?,
        ..Default::default()
    };
    let mut bars = progress::PhaseBars::new("run");
    let pipeline = analysis.pipeline(&options, &mut |p| bars.update(p));
    bars.clear();
    let pipeline = pipeline?;
    bars.update(crate::analysis::Progress::start("write"));
    let written = pipeline.write(&args.out);
    bars.clear();
    written?;
    say!(
        "facegear: pipeline on '{}' written to {} (geometry/, tca/, wear/, mesh/, stiffness/, dynamics/, summary.json, pair.toml, report.html)",
        pair.name,
        crate::cli::shown(&args.out)
    );
    Ok(())
}

fn create_dir(out: &Path) -> Result<(), CliError> {
    Ok(crate::io::staging::create_dir_all(out)?)
}

/// Runs a parsed command line.
pub fn run(cli: &Cli) -> Result<(), CliError> {
    progress::set_quiet(cli.quiet);
    match &cli.command {
        Command::Geometry(args) => run_geometry(args, &args.out),
        Command::Tca(args) => run_tca(args),
        Command::Wear(args) => run_wear_command(args),
        Command::Ltca(args) => face_ltca_report::run(args),
        Command::Mesh(args) => mesh_report::run_mesh(args),
        Command::Stiffness(args) => stiffness_report::run_stiffness(args),
        Command::Stress(args) => stress_report::run(args),
        Command::Dynamics(args) => run_dynamics_command(args),
        Command::Run(args) => run_pipeline(args),
        Command::Report(args) => {
            let path = crate::analysis::write_run_report(&args.dir)?;
            say!("facegear: report written to {}", path.display());
            Ok(())
        }
        Command::Cylindrical { command } => match command {
            CylindricalCommand::Hunting(args) => hunting_report::run(args, create_dir),
            CylindricalCommand::Stiffness(args) => cylindrical_report::run_stiffness(args),
            CylindricalCommand::Rotor(args) => rotor_report::run(args),
            CylindricalCommand::Ltca(args) => ltca_report::run_ltca(args),
            CylindricalCommand::Wear(args) => cylindrical_wear_report::run(args),
        },
        Command::Sdof(args) => sdof_report::run_sdof(args),
    }
}

/// `path` as the user knows it (inside `--out`, not the staging folder).
pub fn shown(path: &Path) -> String {
    crate::io::staging::shown(path)
}

/// The `--out` folder of a command (resolved: `mesh`'s default is set here).
fn out_slot(command: &mut Command) -> Result<&mut PathBuf, CliError> {
    Ok(match command {
        Command::Geometry(a) | Command::Run(a) => &mut a.out,
        Command::Tca(a) => &mut a.out,
        Command::Wear(a) => &mut a.out,
        Command::Mesh(a) => {
            if a.out.is_none() {
                let pair = load_pair(a.pair.as_deref())?;
                a.out = Some(mesh_report::default_dir(&pair.name));
            }
            a.out.get_or_insert_with(PathBuf::new)
        }
        Command::Stiffness(a) => &mut a.out,
        Command::Stress(a) => &mut a.out,
        Command::Ltca(a) => &mut a.out,
        Command::Dynamics(a) => &mut a.out,
        Command::Sdof(a) => &mut a.out,
        Command::Report(a) => &mut a.dir,
        Command::Cylindrical { command } => match command {
            CylindricalCommand::Hunting(a) => &mut a.out,
            CylindricalCommand::Stiffness(a) => &mut a.out,
            CylindricalCommand::Rotor(a) => &mut a.out,
            CylindricalCommand::Ltca(a) => &mut a.out,
            CylindricalCommand::Wear(a) => &mut a.out,
        },
    })
}

/// Parses the command line; negative numbers are values (`--approach -1`), not
/// options, in every subcommand.
pub fn parse_args<I, T>(args: I) -> Result<Cli, clap::Error>
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    use clap::{CommandFactory, FromArgMatches};
    fn negatives(c: clap::Command) -> clap::Command {
        let c = c.allow_negative_numbers(true);
        let names: Vec<String> = c
            .get_subcommands()
            .map(|s| s.get_name().to_string())
            .collect();
        names
            .into_iter()
            .fold(c, |c, n| c.mut_subcommand(n, negatives))
    }
    let matches = negatives(Cli::command()).try_get_matches_from(args)?;
    Cli::from_arg_matches(&matches)
}

/// The message of a failed command: the error's, with the options to change where the
/// library's error names a limit the user reached through them, and the option fields a
/// library message names written as their flags ([`limits::flags_in`]).
fn message(e: &CliError) -> String {
    match e {
        CliError::Analysis(crate::analysis::AnalysisError::WearDepth { .. }) => {
            format!("{e} (--cycles, --worn-cycles)")
        }
        CliError::Analysis(crate::analysis::AnalysisError::Setting(s)) => {
            limits::option_message(s.clone())
        }
        CliError::Analysis(e) => limits::flags_in(&e.to_string()),
        e => e.to_string(),
    }
}

/// Runs a command with its outputs staged beside `--out` and moved in only when
/// every file is complete ([`crate::io::staging`]).
/// The error's message names paths inside `--out`, not the staging folder.
pub fn run_staged(mut cli: Cli) -> Result<(), String> {
    // `report` reads its folder and adds one file, written atomically: not staged.
    if matches!(cli.command, Command::Report(_)) {
        return run(&cli).map_err(|e| message(&e));
    }
    let prepare = |cli: &mut Cli| -> Result<crate::io::staging::Staging, CliError> {
        limits::set_budget(cli.max_memory_gb)?;
        let target = out_slot(&mut cli.command)?.clone();
        let staging = crate::io::staging::Staging::begin(&target)?;
        *out_slot(&mut cli.command)? = staging.dir().to_path_buf();
        Ok(staging)
    };
    let staging = prepare(&mut cli).map_err(|e| message(&e))?;
    if let Err(e) = run(&cli) {
        return Err(crate::io::staging::shown_in(&message(&e)));
    }
    staging
        .commit()
        .map_err(|e| crate::io::staging::shown_in(&e.to_string()))
}

/// Entry point of the binary: parses the arguments, runs, reports errors. SIGINT and
/// SIGTERM remove the staging folder and exit with 130.
pub fn main() -> ExitCode {
    let cli = match parse_args(std::env::args_os()) {
        Ok(c) => c,
        Err(e) => e.exit(),
    };
    let _ = ctrlc::set_handler(|| {
        crate::io::staging::interrupt();
        eprintln!("facegear: interrupted; nothing was written");
        std::process::exit(130);
    });
    match run_staged(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::FAILURE
        }
    }
}
