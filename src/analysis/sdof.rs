//! The SDOF stage's inputs ([`SdofSettings`]), their ranges ([`SdofSettings::validate`])
//! and its facade entry ([`sdof`]): the dimensionless backlash model of
//! [`crate::dynamics::sdof`] (Kahraman & Singh, JSV 142 (1990) 49-75 and JSV 146 (1991)
//! 135-156),
//!
//! $$ x'' + 2\zeta x' + K(\tau) f(x) = F_m + F_h(\tau), $$
//!
//! with $K(\tau) = k_0 + \sum_r k_r \cos(r\omega\tau)$ (the public set's, the
//! `stiffness` series, or a cylindrical pair's potential-energy stiffness over the new
//! pair's mean, [`super::pair_stiffness_series`]) and $F_h = \sum_r F_r (r\omega)^2
//! \cos(r\omega\tau)$, run at one point, from several starts, over a basin grid or over
//! a sweep of $\omega$ or $F_m$ ([`super::SdofReport::compute`]).
//!
//! # Ranges
//! The model's length unit is the nominal length of $x$ and its time unit $1/\omega_n$,
//! so the public set (Kahraman & Singh 1991: $\zeta = 0.05$, $F_m = 0.1$, $b = 1$,
//! $k_0 = 1$, $F_r \le 0.01$; the seeds' $b = 0.5$, $f_h = 0.1$) sits well inside each
//! range; a value outside has no use and makes the integration fail or lose every digit
//! ($f(x) = x - b$ of $b = 10^{12}$):
//!
//! | field | range |
//! |---|---|
//! | `model.zeta` | 0 to 1 ([`ZETA_RANGE`]: undamped to critically damped) |
//! | `model.load` | -10 to 10 ([`LOAD_RANGE`], 100 x the public set) |
//! | `model.backlash` | 0 to 100 ([`BACKLASH_RANGE`]) |
//! | `model.omega` (and an omega sweep's ends) | 0.01 to 100 ([`OMEGA_RANGE`]) |
//! | `model.stiffness` | 1 to [`MAX_LIST`] values, $k_0$ in [`K0_RANGE`], $\sum_{r\ge1} \lvert k_r\rvert < k_0$ |
//! | `model.ste` | at most [`MAX_LIST`] values, each within [`STE_RANGE`] |
//! | `worn_cycles` | 0 to [`MAX_WEAR_CYCLES`], a pair needed above 0 |
//! | `initial` | each coordinate within [`INITIAL_RANGE`] |
//! | `periods`, `transient_periods` | 1 (0) to [`MAX_SDOF_PERIODS`]; at most [`MAX_SDOF_TOTAL_PERIODS`] over all runs |
//! | `sweep` | 1 to [`MAX_SDOF_SWEEP`] values inside the swept parameter's range |
//! | `starts` | 1 to [`MAX_STARTS`] |
//! | `basin` | axes 2 to [`MAX_BASIN_AXIS`](crate::dynamics::attractors::MAX_BASIN_AXIS), at most [`MAX_BASIN_POINTS`](crate::dynamics::attractors::MAX_BASIN_POINTS) cells |
//! | `jump_threshold` | 0.001 to 0.999 ([`JUMP_THRESHOLD_RANGE`]) |
//!
//! Every refusal ([`SdofSettingError`]) names the field, its value and the limit, and
//! comes before any work (the pair's stiffness, the first run).

use super::limits::{MAX_LIST, MAX_WEAR_CYCLES, SettingError, check_count, check_list, check_real};
use super::{AnalysisError, SdofMode, SdofReport, StiffnessSource, pair_stiffness_series};
use crate::dynamics::attractors::{
    BasinGrid, Direction, MAX_STARTS, StartBox, StartDesign, start_points,
};
use crate::dynamics::bifurcation::{Sweep, SweepParameter};
use crate::dynamics::lyapunov::SdofOptions;
use crate::dynamics::sdof::{SdofError, SdofParams};
use crate::gear_data::CylindricalPair;

/// Most recorded or transient periods of one run.
pub const MAX_SDOF_PERIODS: usize = 1_000_000;
/// Most values of a sweep.
pub const MAX_SDOF_SWEEP: usize = 10_000;
/// Most forcing periods (recorded plus transient) over all runs of one stage.
pub const MAX_SDOF_TOTAL_PERIODS: f64 = 5e7;
/// Damping ratio $\zeta$.
pub const ZETA_RANGE: (f64, f64) = (0.0, 1.0);
/// Mean load $F_m$.
pub const LOAD_RANGE: (f64, f64) = (-10.0, 10.0);
/// Backlash half-width $b$.
pub const BACKLASH_RANGE: (f64, f64) = (0.0, 100.0);
/// Forcing frequency $\omega$ (over $\omega_n$).
pub const OMEGA_RANGE: (f64, f64) = (0.01, 100.0);
/// Mean stiffness $k_0$ (over the nominal $K_m$).
pub const K0_RANGE: (f64, f64) = (0.01, 100.0);
/// Each STE harmonic $F_r$.
pub const STE_RANGE: (f64, f64) = (-10.0, 10.0);
/// Each coordinate of an initial state $(x_0, v_0)$.
pub const INITIAL_RANGE: (f64, f64) = (-1e6, 1e6);
/// Relative amplitude change of a continuation marked as a jump.
pub const JUMP_THRESHOLD_RANGE: (f64, f64) = (0.001, 0.999);

/// Transient and recorded periods of each start of a basin map (no exponent per
/// start; each attractor's representative is rerun with the full defaults).
const BASIN_PERIODS: (usize, usize) = (300, 64);
/// Transient and recorded periods of each value of a sweep.
const SWEEP_PERIODS: (usize, usize) = (300, 200);

/// The model's parameters; `None` series take the public set's (the pair's
/// stiffness when [`sdof`] is given a pair).
#[derive(Debug, Clone, PartialEq)]
pub struct SdofModel {
    /// Damping ratio $\zeta$.
    pub zeta: f64,
    /// Mean load $F_m$.
    pub load: f64,
    /// Backlash half-width $b$.
    pub backlash: f64,
    /// Forcing (mesh) frequency $\omega$.
    pub omega: f64,
    /// $k_0, k_1, \dots$ of $K(\tau)$.
    pub stiffness: Option<Vec<f64>>,
    /// $F_1, F_2, \dots$ of $F_h(\tau)$.
    pub ste: Option<Vec<f64>>,
}

impl Default for SdofModel {
    /// The public parameter set ([`SdofParams::public`]) at $\omega = 1$.
    fn default() -> Self {
        let p = SdofParams::public(1.0);
        Self {
            zeta: p.zeta,
            load: p.load,
            backlash: p.backlash,
            omega: p.omega,
            stiffness: None,
            ste: None,
        }
    }
}

/// Everything the SDOF stage runs: the model, the mode (one point, `starts`, `basin`
/// or `sweep` with its `continuation`; at most one of the three) and the periods
/// (`None`: the mode's defaults, 400 + 1000 at one point and per start, 300 + 200 a
/// sweep value, 300 + 64 a basin cell).
#[derive(Debug, Clone, PartialEq)]
pub struct SdofSettings {
    pub model: SdofModel,
    /// Wear cycles of the pair's flanks (0: new; needs a pair).
    pub worn_cycles: f64,
    pub transient_periods: Option<usize>,
    pub periods: Option<usize>,
    /// Initial state $(x, v)$ at $\tau = 0$ (`None`: the static deflection at rest).
    pub initial: Option<[f64; 2]>,
    pub sweep: Option<Sweep>,
    pub continuation: Option<Direction>,
    pub jump_threshold: f64,
    pub starts: Option<usize>,
    /// The box of the starts (`None`: [`StartBox::default_for`]).
    pub start_box: Option<StartBox>,
    pub design: StartDesign,
    pub basin: Option<BasinGrid>,
}

impl Default for SdofSettings {
    /// One point of the public set from the static deflection.
    fn default() -> Self {
        Self {
            model: SdofModel::default(),
            worn_cycles: 0.0,
            transient_periods: None,
            periods: None,
            initial: None,
            sweep: None,
            continuation: None,
            jump_threshold: 0.25,
            starts: None,
            start_box: None,
            design: StartDesign::LatinHypercube { seed: 1 },
            basin: None,
        }
    }
}

/// A refusal of [`SdofSettings::validate`]; the fields are named as the settings name
/// them (`model.backlash`, `start_box`) or as [`SdofSettingError::renamed`] made them.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SdofSettingError {
    /// A value outside its range.
    #[error(transparent)]
    Limit(#[from] SettingError),
    /// A parse or model check of [`crate::dynamics`] (its `name` the option's).
    #[error(transparent)]
    Model(#[from] SdofError),
    /// Two settings that exclude each other.
    #[error("{first} and {second} both given: use one")]
    Conflict {
        first: &'static str,
        second: &'static str,
    },
    /// A setting given without the one it needs (`needed`, a field or `pair`).
    #[error("{field} needs {needed}")]
    Needs {
        field: &'static str,
        needed: &'static str,
    },
    /// The periods over all runs above [`MAX_SDOF_TOTAL_PERIODS`].
    #[error(
        "{periods} {periods_value} + {transient} {transient_value} over {runs} run(s) (sweep \
         values, starts or basin cells) is {total:.3e} forcing periods, above the cap of {cap:.0e}"
    )]
    TotalPeriods {
        periods: &'static str,
        periods_value: usize,
        transient: &'static str,
        transient_value: usize,
        runs: usize,
        total: f64,
        cap: f64,
    },
}

impl SdofSettingError {
    /// The same error with every field name passed through `name`; a model error's
    /// `name` too.
    pub fn renamed(self, name: impl Fn(&'static str) -> &'static str) -> Self {
        use SdofSettingError::*;
        match self {
            Limit(e) => Limit(e.renamed(name)),
            Model(SdofError::Invalid { name: n, fault }) => Model(SdofError::Invalid {
                name: name(n),
                fault,
            }),
            Model(e) => Model(e),
            Conflict { first, second } => Conflict {
                first: name(first),
                second: name(second),
            },
            Needs { field, needed } => Needs {
                field: name(field),
                needed: name(needed),
            },
            TotalPeriods {
                periods,
                periods_value,
                transient,
                transient_value,
                runs,
                total,
                cap,
            } => TotalPeriods {
                periods: name(periods),
                periods_value,
                transient: name(transient),
                transient_value,
                runs,
                total,
                cap,
            },
        }
    }
}

impl SdofModel {
    /// The ranges of the module doc (`model.*` fields).
    fn validate(&self) -> Result<(), SdofSettingError> {
        check_real("model.zeta", self.zeta, ZETA_RANGE, "")?;
        check_real("model.load", self.load, LOAD_RANGE, "")?;
        check_real("model.backlash", self.backlash, BACKLASH_RANGE, "")?;
        check_real("model.omega", self.omega, OMEGA_RANGE, "")?;
        if let Some(k) = &self.stiffness {
            check_count("model.stiffness", k.len(), 1, MAX_LIST)?;
            check_real("model.stiffness", k[0], K0_RANGE, " (k0)")?;
            // The model's own check of the series (finite, K(tau) > 0).
            let series = SdofParams {
                stiffness: k.clone(),
                ..SdofParams::public(1.0)
            };
            series.validate().map_err(|e| match e {
                SdofError::Invalid { fault, .. } => SdofError::Invalid {
                    name: "model.stiffness",
                    fault,
                },
                e => e,
            })?;
        }
        if let Some(f) = &self.ste {
            check_list("model.ste", f.len())?;
            for v in f {
                check_real("model.ste", *v, STE_RANGE, "")?;
            }
        }
        Ok(())
    }
}

impl SdofSettings {
    /// Checks every setting against its range (module doc) and the mode's settings
    /// against each other; `with_pair`: K(tau) comes from a pair.
    pub fn validate(&self, with_pair: bool) -> Result<(), SdofSettingError> {
        self.model.validate()?;
        if with_pair && self.model.stiffness.is_some() {
            return Err(SdofSettingError::Conflict {
                first: "model.stiffness",
                second: "pair",
            });
        }
        check_real(
            "worn_cycles",
            self.worn_cycles,
            (0.0, MAX_WEAR_CYCLES),
            " cycles",
        )?;
        if !with_pair && self.worn_cycles != 0.0 {
            return Err(SdofSettingError::Needs {
                field: "worn_cycles",
                needed: "pair",
            });
        }
        if let Some(y0) = self.initial {
            for c in y0 {
                check_real("initial", c, INITIAL_RANGE, "")?;
            }
        }
        check_real(
            "jump_threshold",
            self.jump_threshold,
            JUMP_THRESHOLD_RANGE,
            "",
        )?;
        self.check_mode()?;
        self.check_periods()
    }

    /// At most one of `sweep`, `starts`, `basin`; their own checks; `continuation`
    /// with a sweep, `start_box` with starts, `initial` with neither starts nor basin.
    fn check_mode(&self) -> Result<(), SdofSettingError> {
        let given = [
            ("sweep", self.sweep.is_some()),
            ("starts", self.starts.is_some()),
            ("basin", self.basin.is_some()),
        ];
        let modes: Vec<&'static str> = given.iter().filter(|g| g.1).map(|g| g.0).collect();
        if let [first, second, ..] = modes[..] {
            return Err(SdofSettingError::Conflict { first, second });
        }
        if self.continuation.is_some() && self.sweep.is_none() {
            return Err(SdofSettingError::Needs {
                field: "continuation",
                needed: "sweep",
            });
        }
        if self.start_box.is_some() && self.starts.is_none() {
            return Err(SdofSettingError::Needs {
                field: "start_box",
                needed: "starts",
            });
        }
        if let (Some(_), [mode]) = (self.initial, &modes[..])
            && *mode != "sweep"
        {
            return Err(SdofSettingError::Conflict {
                first: "initial",
                second: mode,
            });
        }
        if let Some(s) = &self.sweep {
            check_sweep(s)?;
        }
        if let Some(n) = self.starts {
            check_count("starts", n, 1, MAX_STARTS)?;
        }
        if let Some(b) = &self.start_box {
            b.validate()?;
        }
        if let Some(g) = &self.basin {
            g.validate()?;
        }
        Ok(())
    }

    /// Runs of the mode: sweep values (twice for `both`), starts, basin cells or 1.
    pub fn runs(&self) -> usize {
        if let Some(s) = &self.sweep {
            s.count
                * if self.continuation == Some(Direction::Both) {
                    2
                } else {
                    1
                }
        } else if let Some(n) = self.starts {
            n
        } else if let Some(g) = &self.basin {
            g.nx * g.nv
        } else {
            1
        }
    }

    /// Transient and recorded periods of each run: the settings' or the mode's.
    fn periods_of_mode(&self) -> (usize, usize) {
        let d = SdofOptions::default();
        let (transient, periods) = if self.sweep.is_some() {
            SWEEP_PERIODS
        } else if self.basin.is_some() {
            BASIN_PERIODS
        } else {
            (d.transient_periods, d.periods)
        };
        (
            self.transient_periods.unwrap_or(transient),
            self.periods.unwrap_or(periods),
        )
    }

    /// Each run's periods within [`MAX_SDOF_PERIODS`], all runs' within
    /// [`MAX_SDOF_TOTAL_PERIODS`].
    fn check_periods(&self) -> Result<(), SdofSettingError> {
        let (transient, periods) = self.periods_of_mode();
        check_count("periods", periods, 1, MAX_SDOF_PERIODS)?;
        check_count("transient_periods", transient, 0, MAX_SDOF_PERIODS)?;
        let runs = self.runs();
        let total = (periods + transient) as f64 * runs as f64;
        if total > MAX_SDOF_TOTAL_PERIODS {
            return Err(SdofSettingError::TotalPeriods {
                periods: "periods",
                periods_value: periods,
                transient: "transient_periods",
                transient_value: transient,
                runs,
                total,
                cap: MAX_SDOF_TOTAL_PERIODS,
            });
        }
        Ok(())
    }

    /// The run options of the mode (its periods, the history of a single point, no
    /// exponent per basin cell).
    fn run_options(&self) -> SdofOptions {
        let (transient_periods, periods) = self.periods_of_mode();
        let d = SdofOptions::default();
        let one_point = self.sweep.is_none() && self.starts.is_none() && self.basin.is_none();
        SdofOptions {
            transient_periods,
            periods,
            history_periods: if one_point { d.history_periods } else { 0 },
            initial: self.initial,
            lyapunov: self.basin.is_none(),
            ..d
        }
    }

    /// The mode to run on `params` (the starts laid out in their box).
    fn mode(&self, params: &SdofParams) -> Result<SdofMode, SdofError> {
        Ok(if let Some(n) = self.starts {
            let start_box = self
                .start_box
                .unwrap_or_else(|| StartBox::default_for(params));
            SdofMode::Starts {
                starts: start_points(&start_box, n, self.design)?,
                start_box,
                design: self.design,
            }
        } else if let Some(g) = self.basin {
            SdofMode::Basin(g)
        } else if let Some(s) = self.sweep {
            SdofMode::Sweep(s, self.continuation)
        } else {
            SdofMode::Point
        })
    }
}

/// A sweep's count (1 to [`MAX_SDOF_SWEEP`]) and both ends inside the swept
/// parameter's range (field `sweep`).
fn check_sweep(s: &Sweep) -> Result<(), SettingError> {
    check_count("sweep", s.count, 1, MAX_SDOF_SWEEP)?;
    let range = match s.parameter {
        SweepParameter::Omega => OMEGA_RANGE,
        SweepParameter::Load => LOAD_RANGE,
    };
    for end in [s.from, s.to] {
        check_real("sweep", end, range, "")?;
    }
    Ok(())
}

/// K(tau) of the settings: the pair's (worn after `worn_cycles`), the series given,
/// or the public set's.
fn stiffness_series(
    settings: &SdofSettings,
    pair: Option<&CylindricalPair>,
) -> Result<(Vec<f64>, Vec<f64>, StiffnessSource), AnalysisError> {
    let source = |label| StiffnessSource {
        label,
        km_mean_n_per_m: None,
        fit_rms_rel: None,
    };
    Ok(match (pair, &settings.model.stiffness) {
        (Some(p), _) => pair_stiffness_series(p, settings.worn_cycles)?,
        (None, Some(k)) => (k.clone(), Vec::new(), source("command line")),
        (None, None) => (
            SdofParams::public(1.0).stiffness,
            Vec::new(),
            source("public set"),
        ),
    })
}

/// The SDOF stage: checks `settings` ([`SdofSettings::validate`]) before any work,
/// takes K(tau) from `pair` if given, runs the mode and returns the report (its
/// `summary()` and `write()` are the command line's). `progress(n)` adds `n` finished
/// runs of [`SdofSettings::runs`].
pub fn sdof(
    settings: &SdofSettings,
    pair: Option<&CylindricalPair>,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<SdofReport, AnalysisError> {
    settings.validate(pair.is_some())?;
    let (stiffness, stiffness_sin, source) = stiffness_series(settings, pair)?;
    let m = &settings.model;
    let params = SdofParams {
        zeta: m.zeta,
        load: m.load,
        backlash: m.backlash,
        omega: m.omega,
        stiffness,
        stiffness_sin,
        ste: m.ste.clone().unwrap_or_else(|| SdofParams::public(1.0).ste),
    };
    params.validate()?;
    let mode = settings.mode(&params)?;
    SdofReport::compute(
        &params,
        &settings.run_options(),
        source,
        mode,
        settings.jump_threshold,
        progress,
    )
}
