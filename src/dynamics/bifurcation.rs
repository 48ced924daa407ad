//! Bifurcation diagrams of the SDOF backlash model: the Poincare section and the
//! largest Lyapunov exponent over a range of the forcing frequency $\omega$ or of the
//! mean load $F_m$.
//!
//! Every value starts from the same initial state (the options' `initial`, or the
//! static deflection), not from the previous value's attractor: the values are
//! independent, so they run in parallel (rayon) and each result is stored at its
//! index. The output is therefore the same whatever the number of threads (each run
//! is a deterministic sequence of floating-point operations). Where several
//! attractors coexist, the diagram shows the one reached from that state.

use super::lyapunov::{SdofOptions, SdofRun, simulate};
use super::poincare::{SectionAnalysis, SectionTolerances, classify};
use super::sdof::{SdofError, SdofFault, SdofParams, SyntaxFault, invalid};
use rayon::prelude::*;

/// The swept parameter.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SweepParameter {
    Omega,
    Load,
}

impl SweepParameter {
    pub fn name(self) -> &'static str {
        match self {
            SweepParameter::Omega => "omega",
            SweepParameter::Load => "load",
        }
    }
}

/// `count` values from `from` to `to` (both included; one value: `from`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sweep {
    pub parameter: SweepParameter,
    pub from: f64,
    pub to: f64,
    pub count: usize,
}

impl Sweep {
    /// Parses `NAME=FROM:TO:COUNT`, NAME `omega` or `load`.
    pub fn parse(s: &str) -> Result<Self, SdofError> {
        let bad = |fault: SyntaxFault| {
            invalid(
                "sweep",
                SdofFault::Syntax {
                    text: s.to_string(),
                    fault,
                    form: "omega=FROM:TO:COUNT or load=FROM:TO:COUNT",
                },
            )
        };
        let (name, range) = s
            .split_once('=')
            .ok_or_else(|| bad(SyntaxFault::NoEquals { part: None }))?;
        let parameter = match name.trim() {
            "omega" => SweepParameter::Omega,
            "load" => SweepParameter::Load,
            other => {
                return Err(bad(SyntaxFault::UnknownKey {
                    what: "parameter",
                    key: other.to_string(),
                }));
            }
        };
        let parts: Vec<&str> = range.split(':').collect();
        if parts.len() != 3 {
            return Err(bad(SyntaxFault::Fields {
                part: None,
                got: parts.len(),
                need: 3,
            }));
        }
        let num = |t: &str| {
            t.trim()
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    bad(SyntaxFault::NotANumber {
                        token: t.to_string(),
                    })
                })
        };
        let (from, to) = (num(parts[0])?, num(parts[1])?);
        let count: usize = parts[2]
            .trim()
            .parse()
            .ok()
            .filter(|c| *c >= 1)
            .ok_or_else(|| {
                bad(SyntaxFault::NotACount {
                    token: parts[2].to_string(),
                    min: 1,
                })
            })?;
        let sweep = Sweep {
            parameter,
            from,
            to,
            count,
        };
        if parameter == SweepParameter::Omega && from.min(to) <= 0.0 {
            return Err(bad(SyntaxFault::OmegaNotPositive { from, to }));
        }
        Ok(sweep)
    }

    /// Value `i` of the sweep.
    pub fn value(&self, i: usize) -> f64 {
        if self.count <= 1 {
            self.from
        } else {
            self.from + (self.to - self.from) * i as f64 / (self.count - 1) as f64
        }
    }

    /// The parameters at value `i`.
    pub fn params(&self, base: &SdofParams, i: usize) -> SdofParams {
        let mut p = base.clone();
        match self.parameter {
            SweepParameter::Omega => p.omega = self.value(i),
            SweepParameter::Load => p.load = self.value(i),
        }
        p
    }
}

/// One value of a diagram.
#[derive(Debug, Clone, PartialEq)]
pub struct BifurcationPoint {
    pub value: f64,
    pub run: SdofRun,
    pub section: SectionAnalysis,
}

/// Runs the sweep in parallel in the current rayon pool, `batch` values a task;
/// `progress(n)` is called with the number of values of each finished batch (from
/// the worker threads).
///
/// # Example
/// The seed's heavy load (period two at omega = 1) swept over three frequencies: each
/// value is its own run, so the sweep equals single runs at those values.
/// ```
/// use facegear::dynamics::bifurcation::{Sweep, bifurcation};
/// use facegear::dynamics::lyapunov::{SdofOptions, simulate};
/// use facegear::dynamics::poincare::SectionTolerances;
/// use facegear::samples;
///
/// let base = samples::sdof_seed_heavy();
/// let sweep = Sweep::parse("omega=0.9:1.1:3")?;
/// let o = SdofOptions { transient_periods: 100, periods: 50, lyapunov: false, ..Default::default() };
/// let points = bifurcation(&base, &sweep, &o, &SectionTolerances::default(), 1, &|_| {})?;
/// assert_eq!(points.len(), 3);
/// assert!((points[1].value - 1.0).abs() < 1e-15);
/// let single = simulate(&sweep.params(&base, 2), &o)?;
/// assert_eq!(points[2].run.poincare, single.poincare);
/// # Ok::<(), facegear::dynamics::sdof::SdofError>(())
/// ```
///
/// # Errors
/// The first failing value's error (by index), with the value in the message.
pub fn bifurcation(
    base: &SdofParams,
    sweep: &Sweep,
    options: &SdofOptions,
    tol: &SectionTolerances,
    batch: usize,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<Vec<BifurcationPoint>, SdofError> {
    let indices: Vec<usize> = (0..sweep.count).collect();
    let chunks: Vec<Vec<Result<BifurcationPoint, SdofError>>> = indices
        .par_chunks(batch.max(1))
        .map(|chunk| {
            let out = chunk
                .iter()
                .map(|&i| {
                    let p = sweep.params(base, i);
                    let run = simulate(&p, options).map_err(|e| SdofError::AtValue {
                        parameter: sweep.parameter.name(),
                        value: sweep.value(i),
                        source: Box::new(e),
                    })?;
                    let section = classify(&run, tol);
                    Ok(BifurcationPoint {
                        value: sweep.value(i),
                        run,
                        section,
                    })
                })
                .collect();
            progress(chunk.len());
            out
        })
        .collect();
    chunks.into_iter().flatten().collect()
}
