//! `facegear sdof`: the SDOF backlash model (`facegear::dynamics::sdof`) at one operating
//! point, or a bifurcation diagram with `--sweep omega=FROM:TO:COUNT` (or `load=`).
//!
//! One point: `summary.json` (`poincare_points` = distinct section points, `lle`,
//! `motion`, `x_min`, `x_max` and the parameters), `sdof_time.csv` (last recorded
//! periods), `sdof_poincare.csv`, `sdof_spectrum.csv`, and PNGs of the time history,
//! phase portrait, Poincare map and amplitude spectrum of $x$ (frequency in units of
//! $\omega$). Sweep: `sdof_bifurcation.csv` (every section point),
//! `sdof_bifurcation_summary.csv` (a row per value: LLE, class, distinct points),
//! `sdof_bifurcation.png`, `sdof_bifurcation_lle.png` and `summary.json`.
//!
//! $K(\tau)$ comes from `--stiffness` (default: the public parameter set); the path
//! from a cylindrical pair's potential-energy stiffness (`[PAIR]`, `--worn-cycles`)
//! is [`crate::analysis::pair_stiffness_series`].

use super::limits::{self, command_line};
use crate::analysis::options::{BasinGrid, Direction, SdofError, StartBox, StartDesign, Sweep};
use crate::analysis::{
    AnalysisError, SdofModel, SdofOutcome, SdofSettingError, SdofSettings, attractor_list, sdof,
};
use crate::cli::CliError;
use crate::cli::progress::{bar, say};
use std::path::PathBuf;

/// Arguments of `sdof`.
#[derive(Debug, clap::Args)]
pub struct SdofArgs {
    /// Cylindrical pair file (TOML): K(tau) from its potential-energy mesh stiffness
    /// (new, or worn after --worn-cycles), normalized by the new pair's mean. Without it
    /// and without --stiffness: the public parameter set.
    pub pair: Option<PathBuf>,
    /// Wear cycles of the pair's flanks (seed 003's Archard wear; 0: new).
    #[arg(
        long = "worn-cycles",
        default_value_t = 0.0,
        allow_hyphen_values = true
    )]
    pub worn_cycles: f64,
    /// Output folder (created if missing).
    #[arg(long, default_value = "out")]
    pub out: PathBuf,
    /// Damping ratio zeta.
    #[arg(long, default_value_t = 0.05, allow_hyphen_values = true)]
    pub zeta: f64,
    /// Mean load F_m (dimensionless).
    #[arg(long, default_value_t = 0.1, allow_hyphen_values = true)]
    pub load: f64,
    /// Backlash half-width b (dimensionless).
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    pub backlash: f64,
    /// Forcing (mesh) frequency omega.
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    pub omega: f64,
    /// STE amplitude f_h of F_h = f_h omega^2 cos(omega tau) (the seeds' form; the same
    /// as --ste FH).
    #[arg(long = "ste-amplitude", allow_hyphen_values = true)]
    pub ste_amplitude: Option<f64>,
    /// k0,k1,k2,... of K(tau) = k0 + sum k_r cos(r omega tau) (default: the public set
    /// 1,-0.2,-0.1,-0.05, or the pair's when a pair file is given).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub stiffness: Vec<f64>,
    /// F1,F2,... of F_h(tau) = sum F_r (r omega)^2 cos(r omega tau).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub ste: Vec<f64>,
    /// Bifurcation diagram: omega=FROM:TO:COUNT or load=FROM:TO:COUNT.
    #[arg(long)]
    pub sweep: Option<String>,
    /// Forcing periods discarded as transient (default 400; 300 in a sweep).
    #[arg(long = "transient-periods")]
    pub transient_periods: Option<usize>,
    /// Recorded periods: section points and Lyapunov average (default 1000; 200 in a
    /// sweep; 64 per start of a basin map).
    #[arg(long)]
    pub periods: Option<usize>,
    /// Initial state X,V at tau = 0 (default: the static deflection b + F_m/k0 at
    /// rest); in a sweep, the start of every value (of the first with --continuation).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub initial: Vec<f64>,
    /// Runs N starts over --box (at most 4096) and lists every distinct attractor.
    #[arg(long)]
    pub starts: Option<usize>,
    /// The box of the --starts: x=A:B,v=C:D (default |x| <= 2 x_s, |v| <= 2 x_s
    /// omega with x_s = b + |F_m|/k0).
    #[arg(long = "box", allow_hyphen_values = true)]
    pub start_box: Option<String>,
    /// Layout of the --starts in the box: `lhs` (Latin hypercube from --seed) or
    /// `grid` (cell centres, ceil(sqrt N) columns).
    #[arg(long, default_value = "lhs")]
    pub design: String,
    /// Seed of the Latin hypercube.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Basin map over a grid of starts: x=A:B:N,v=C:D:M (counts 2..=512, N M at most
    /// 65536), classified in parallel; CSV and PNG coloured by attractor.
    #[arg(long, allow_hyphen_values = true)]
    pub basin: Option<String>,
    /// Continuation of --sweep: `up`, `down` or `both`, each value starting from the
    /// previous value's end state.
    #[arg(long)]
    pub continuation: Option<String>,
    /// Relative change of the peak-to-peak amplitude between neighbouring values
    /// marked as a jump (and the branch difference counted as hysteresis).
    #[arg(
        long = "jump-threshold",
        default_value_t = 0.25,
        allow_hyphen_values = true
    )]
    pub jump_threshold: f64,
}

/// A settings refusal of the library as the command line's, its fields named as the
/// flags ([`limits::option_name`]).
fn setting_error(e: SdofSettingError) -> CliError {
    match e.renamed(limits::option_name) {
        SdofSettingError::Model(SdofError::Invalid { name, fault }) => {
            command_line(format!("{name}: {fault}"))
        }
        e => command_line(e.to_string()),
    }
}

/// A parse or model refusal of the SDOF model ([`SdofError`]) naming its option.
fn option_error(e: SdofError) -> CliError {
    setting_error(SdofSettingError::Model(e))
}

/// A parsed text option (`--sweep`, `--box`, `--basin`, `--continuation`).
fn parsed<T>(
    text: &Option<String>,
    parse: fn(&str) -> Result<T, SdofError>,
) -> Result<Option<T>, CliError> {
    text.as_deref().map(parse).transpose().map_err(option_error)
}

impl SdofArgs {
    /// The library's settings of the flags: the texts parsed, every range left to
    /// [`SdofSettings::validate`] (run by [`sdof`] before any work).
    pub fn settings(&self) -> Result<SdofSettings, CliError> {
        Ok(SdofSettings {
            model: SdofModel {
                zeta: self.zeta,
                load: self.load,
                backlash: self.backlash,
                omega: self.omega,
                stiffness: (!self.stiffness.is_empty()).then(|| self.stiffness.clone()),
                ste: self.ste_harmonics()?,
            },
            worn_cycles: self.worn_cycles,
            transient_periods: self.transient_periods,
            periods: self.periods,
            initial: self.initial_state()?,
            sweep: parsed(&self.sweep, Sweep::parse)?,
            continuation: parsed(&self.continuation, Direction::parse)?,
            jump_threshold: self.jump_threshold,
            starts: self.starts,
            start_box: parsed(&self.start_box, StartBox::parse)?,
            design: self.start_design()?,
            basin: parsed(&self.basin, BasinGrid::parse)?,
        })
    }

    /// The STE harmonics from `--ste-amplitude` or `--ste` (`None`: the public set).
    fn ste_harmonics(&self) -> Result<Option<Vec<f64>>, CliError> {
        Ok(match (self.ste_amplitude, self.ste.is_empty()) {
            (Some(_), false) => {
                return Err(command_line(
                    "--ste-amplitude and --ste both given: use one".into(),
                ));
            }
            (Some(f), true) => Some(vec![f]),
            (None, false) => Some(self.ste.clone()),
            (None, true) => None,
        })
    }

    /// The `--initial` state X,V, if given.
    fn initial_state(&self) -> Result<Option<[f64; 2]>, CliError> {
        match self.initial.as_slice() {
            [] => Ok(None),
            [x, v] if x.is_finite() && v.is_finite() => Ok(Some([*x, *v])),
            [x, v] => Err(command_line(format!(
                "--initial: the state ({x}, {v}) is not finite"
            ))),
            other => Err(command_line(format!(
                "--initial: needs X,V (two numbers), got {} values",
                other.len()
            ))),
        }
    }

    /// The `--design` of the starts.
    fn start_design(&self) -> Result<StartDesign, CliError> {
        match self.design.trim() {
            "lhs" => Ok(StartDesign::LatinHypercube { seed: self.seed }),
            "grid" => Ok(StartDesign::Grid),
            other => Err(command_line(format!(
                "--design: `{other}`: expected lhs or grid"
            ))),
        }
    }
}

/// Runs `facegear sdof`.
pub fn run_sdof(args: &SdofArgs) -> Result<(), CliError> {
    let settings = args.settings()?;
    let pair = match &args.pair {
        Some(p) => Some(crate::gear_data::CylindricalPair::from_file(p)?),
        None => None,
    };
    let runs = settings.runs();
    let runs_bar = bar(runs as u64, "sdof {bar:40} {pos}/{len} runs");
    let report = sdof(&settings, pair.as_ref(), &|n| runs_bar.inc(n as u64));
    runs_bar.finish_and_clear();
    let report = report.map_err(|e| match e {
        AnalysisError::SdofSetting(e) => setting_error(e),
        AnalysisError::Sdof(e @ SdofError::Invalid { .. }) => option_error(e),
        AnalysisError::Sdof(e) => CliError::Check {
            step: "sdof",
            reason: e.to_string(),
        },
        e => e.into(),
    })?;
    let params = &report.params;
    super::create_dir(&args.out)?;
    let loop_range = report.write(&args.out)?;
    let out = crate::cli::shown(&args.out);
    match &report.outcome {
        SdofOutcome::Point { run, section } => say!(
            "facegear: sdof at omega {} written to {out}: {}, LLE {:.5}",
            params.omega,
            section.motion,
            run.lle.unwrap_or(f64::NAN)
        ),
        SdofOutcome::Starts { set, .. } => say!(
            "facegear: sdof from {runs} starts written to {out}: {} attractor(s): {}",
            set.attractors.len(),
            attractor_list(set)
        ),
        SdofOutcome::Basin { map, .. } => say!(
            "facegear: sdof basin map of {} x {} starts written to {out}: {}",
            map.grid.nx,
            map.grid.nv,
            attractor_list(&map.set)
        ),
        SdofOutcome::Sweep { sweep, .. } => say!(
            "facegear: sdof bifurcation over {} ({} values) written to {out}",
            sweep.parameter.name(),
            sweep.count,
        ),
        SdofOutcome::Continuation {
            sweep,
            direction,
            branches,
            ..
        } => {
            let jumps: Vec<String> = branches
                .iter()
                .map(|b| format!("{} jump(s) {}", b.jumps.len(), b.direction.name()))
                .collect();
            say!(
                "facegear: sdof continuation over {} ({} values, {}) written to {out}: {}{}",
                sweep.parameter.name(),
                sweep.count,
                direction.name(),
                jumps.join(", "),
                loop_range
                    .map(|[a, b]| format!(", widest hysteresis range {a}..{b}"))
                    .unwrap_or_default()
            );
        }
    }
    Ok(())
}
