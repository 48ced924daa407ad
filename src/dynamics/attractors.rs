//! Coexisting attractors of the SDOF backlash model ([`super::sdof`]): runs from many
//! initial states, grouped by their Poincare sections; basins of attraction on a grid
//! of starts; and continuation sweeps, each value starting from the previous value's
//! end state, with the jumps and the hysteresis they show.
//!
//! ## Starts
//! A [`StartBox`] $[x_a, x_b] \times [v_a, v_b]$ of initial states at $\tau = 0$
//! (forcing phase zero). Its default ([`StartBox::default_for`]) is
//! $|x| \le 2 x_s$, $|v| \le 2 x_s \omega$ with $x_s = b + |F_m|/k_0$ the static
//! deflection (1 when that is zero): it holds the static state, the state at rest
//! in the clearance and both contact sides. `N` starts are laid out
//! ([`start_points`]) either as a grid of cell centres, $n_x = \lceil\sqrt N\rceil$
//! columns in $x$ and as many rows in $v$ as needed, row by row, cut at `N`; or as a
//! Latin hypercube (McKay, Beckman & Conover, Technometrics 21 (1979) 239-245): each
//! coordinate's `N` strata used once, the strata permuted and the point placed in its
//! stratum by a SplitMix64 generator (Steele, Lea & Flood, OOPSLA 2014) seeded by the
//! user: the same seed gives the same starts on every machine.
//!
//! ## Telling attractors apart
//! Every start is run with the same options ([`super::lyapunov::simulate`]) and its
//! section classified ([`super::poincare::classify`]). Two runs are on the same
//! attractor when
//! - both sections are periodic with the same period $n$ and each of the $n$ distinct
//!   points of one lies within $\varepsilon_m$ of a point of the other
//!   ($\max$-norm, $\varepsilon_m$ = `match_factor` times the larger of the two
//!   section tolerances $\varepsilon$ of [`super::poincare`], by default
//!   $10 \times 10^{-4}$ of the orbit's extent); the order of the points (the phase
//!   of the subharmonic) does not matter;
//! - or neither is periodic, their classes agree and the bounding boxes of their
//!   sections overlap by at least `cloud_overlap` (intersection over union, default
//!   0.5): chaotic and quasi-periodic sections are clouds that two runs fill with
//!   different points, so only their extent is compared. This cannot separate two
//!   coexisting non-periodic attractors with overlapping extents.
//!
//! The runs are done in parallel (rayon) and stored at their index; the grouping then
//! goes through the starts in order (a run joins the first attractor it matches, its
//! start becomes the representative of a new one otherwise), so the attractors, their
//! numbering and the labels are the same for any thread count. The basin fraction of
//! an attractor is the share of the starts that reach it.
//!
//! ## Basins
//! [`basin`] classifies a grid of starts the same way, usually with a shorter run and
//! no Lyapunov exponent per start (`screen` options), then reruns each attractor's
//! representative start with the full options (`detail`) for its class and exponent.
//!
//! ## Continuation
//! [`continuation`] runs the values of a sweep in order, up (first to last) or down,
//! each from the previous value's state at the end of its last period (phase zero
//! again), the first from the options' initial state. A *jump* between two
//! neighbouring values is a relative change of the peak-to-peak amplitude
//! $x_{max} - x_{min}$ above `jump_threshold` (default 0.25) of the larger of the two.
//! Values where the up and down branches differ by more than the threshold are the
//! hysteresis range ([`hysteresis`]): two attractors coexist there.

use super::bifurcation::{BifurcationPoint, Sweep};
use super::lyapunov::{SdofOptions, SdofRun, simulate};
use super::poincare::{Motion, SectionAnalysis, SectionTolerances, classify};
use super::sdof::{SdofError, SdofFault, SdofParams, SyntaxFault, invalid};
use crate::math::SplitMix64;
use nalgebra::Vector2;
use rayon::prelude::*;

/// Largest `--starts`.
pub const MAX_STARTS: usize = 4096;
/// Largest count of a basin grid axis.
pub const MAX_BASIN_AXIS: usize = 512;
/// Largest number of basin grid points.
pub const MAX_BASIN_POINTS: usize = 65_536;

/// A text option of `name` that does not parse.
fn syntax(name: &'static str, text: &str, fault: SyntaxFault, form: &'static str) -> SdofError {
    invalid(
        name,
        SdofFault::Syntax {
            text: text.to_string(),
            fault,
            form,
        },
    )
}

/// A finite, non-empty range `a:b` of the `axis` coordinate of the option `name`.
fn check_range(name: &'static str, axis: &'static str, a: f64, b: f64) -> Result<(), SdofError> {
    let (from, to) = (a, b);
    if !(a.is_finite() && b.is_finite()) {
        return Err(invalid(name, SdofFault::RangeNotFinite { axis, from, to }));
    }
    if a >= b {
        return Err(invalid(name, SdofFault::EmptyRange { axis, from, to }));
    }
    Ok(())
}

/// A box of initial states $[x_a, x_b] \times [v_a, v_b]$.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StartBox {
    pub x: [f64; 2],
    pub v: [f64; 2],
}

/// Parses a finite number of the text `whole` of the form `form`.
fn number(name: &'static str, whole: &str, form: &'static str, t: &str) -> Result<f64, SdofError> {
    t.trim()
        .parse::<f64>()
        .ok()
        .filter(|v| v.is_finite())
        .ok_or_else(|| {
            let token = t.to_string();
            syntax(name, whole, SyntaxFault::NotANumber { token }, form)
        })
}

/// The `:`-separated fields of `r`, a piece of `whole`, if there are `need` of them.
fn fields<'a>(
    name: &'static str,
    whole: &str,
    form: &'static str,
    r: &'a str,
    need: usize,
) -> Result<Vec<&'a str>, SdofError> {
    let parts: Vec<&str> = r.split(':').collect();
    if parts.len() != need {
        let fault = SyntaxFault::Fields {
            part: Some(r.to_string()),
            got: parts.len(),
            need,
        };
        return Err(syntax(name, whole, fault, form));
    }
    Ok(parts)
}

/// Splits `x=...,v=...` into the two right-hand sides.
fn split_xv<'a>(
    name: &'static str,
    s: &'a str,
    form: &'static str,
) -> Result<[&'a str; 2], SdofError> {
    let bad = |fault: SyntaxFault| syntax(name, s, fault, form);
    let mut x = None;
    let mut v = None;
    for part in s.split(',') {
        let (key, rhs) = part.split_once('=').ok_or_else(|| {
            bad(SyntaxFault::NoEquals {
                part: Some(part.to_string()),
            })
        })?;
        let slot = match key.trim() {
            "x" => &mut x,
            "v" => &mut v,
            other => {
                return Err(bad(SyntaxFault::UnknownKey {
                    what: "coordinate",
                    key: other.to_string(),
                }));
            }
        };
        if slot.replace(rhs).is_some() {
            return Err(bad(SyntaxFault::Twice {
                key: key.trim().to_string(),
            }));
        }
    }
    match (x, v) {
        (Some(x), Some(v)) => Ok([x, v]),
        _ => Err(bad(SyntaxFault::NeedsBoth {
            first: "x",
            second: "v",
        })),
    }
}

impl StartBox {
    /// The default box: $|x| \le 2x_s$, $|v| \le 2x_s\omega$ (module docs).
    pub fn default_for(p: &SdofParams) -> Self {
        let xs = p.backlash + p.load.abs() / p.stiffness.first().copied().unwrap_or(1.0);
        let xs = if xs > 0.0 && xs.is_finite() { xs } else { 1.0 };
        Self {
            x: [-2.0 * xs, 2.0 * xs],
            v: [-2.0 * xs * p.omega, 2.0 * xs * p.omega],
        }
    }

    /// Parses `x=A:B,v=C:D`; errors name `box`.
    pub fn parse(s: &str) -> Result<Self, SdofError> {
        const FORM: &str = "x=A:B,v=C:D with A < B, C < D";
        let [xs, vs] = split_xv("box", s, FORM)?;
        let range = |r: &str| -> Result<[f64; 2], SdofError> {
            let parts = fields("box", s, FORM, r, 2)?;
            Ok([
                number("box", s, FORM, parts[0])?,
                number("box", s, FORM, parts[1])?,
            ])
        };
        let b = Self {
            x: range(xs)?,
            v: range(vs)?,
        };
        b.validate()?;
        Ok(b)
    }

    /// Finite, non-empty ($x_a < x_b$, $v_a < v_b$).
    pub fn validate(&self) -> Result<(), SdofError> {
        for (c, [a, b]) in [("x", self.x), ("v", self.v)] {
            check_range("box", c, a, b)?;
        }
        Ok(())
    }
}

/// How the starts are laid out in the box.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StartDesign {
    /// Cell centres of a $\lceil\sqrt N\rceil$-column grid, row by row.
    Grid,
    /// A Latin hypercube from this seed.
    LatinHypercube { seed: u64 },
}

/// `n` starts in `b` (module docs); errors name `starts` or `box`.
pub fn start_points(
    b: &StartBox,
    n: usize,
    design: StartDesign,
) -> Result<Vec<[f64; 2]>, SdofError> {
    b.validate()?;
    if n == 0 || n > MAX_STARTS {
        return Err(invalid(
            "starts",
            SdofFault::CountRange {
                got: n,
                min: 1,
                max: MAX_STARTS,
            },
        ));
    }
    let at = |r: [f64; 2], s: f64| r[0] + (r[1] - r[0]) * s;
    Ok(match design {
        StartDesign::Grid => {
            let nx = (n as f64).sqrt().ceil() as usize;
            let nv = n.div_ceil(nx);
            (0..n)
                .map(|k| {
                    let (i, j) = (k % nx, k / nx);
                    [
                        at(b.x, (i as f64 + 0.5) / nx as f64),
                        at(b.v, (j as f64 + 0.5) / nv as f64),
                    ]
                })
                .collect()
        }
        StartDesign::LatinHypercube { seed } => {
            let mut rng = SplitMix64::new(seed);
            let perm = |rng: &mut SplitMix64| {
                let mut p: Vec<usize> = (0..n).collect();
                for i in (1..n).rev() {
                    p.swap(i, rng.below(i + 1));
                }
                p
            };
            let px = perm(&mut rng);
            let pv = perm(&mut rng);
            (0..n)
                .map(|k| {
                    let ux = rng.next_f64();
                    let uv = rng.next_f64();
                    [
                        at(b.x, (px[k] as f64 + ux) / n as f64),
                        at(b.v, (pv[k] as f64 + uv) / n as f64),
                    ]
                })
                .collect()
        }
    })
}

/// A grid of starts for a basin map: `nx` values of $x$ from `x[0]` to `x[1]` and
/// `nv` of $v$ (both ends included).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BasinGrid {
    pub x: [f64; 2],
    pub nx: usize,
    pub v: [f64; 2],
    pub nv: usize,
}

impl BasinGrid {
    /// Parses `x=A:B:N,v=C:D:M`; errors name `basin`. Each count in
    /// $2..=$ [`MAX_BASIN_AXIS`], $NM \le$ [`MAX_BASIN_POINTS`].
    pub fn parse(s: &str) -> Result<Self, SdofError> {
        const FORM: &str = "x=A:B:N,v=C:D:M with A < B, C < D, counts >= 2";
        let [xs, vs] = split_xv("basin", s, FORM)?;
        let axis = |r: &str| -> Result<([f64; 2], usize), SdofError> {
            let parts = fields("basin", s, FORM, r, 3)?;
            let count: usize = parts[2].trim().parse().map_err(|_| {
                let token = parts[2].to_string();
                syntax("basin", s, SyntaxFault::NotACount { token, min: 0 }, FORM)
            })?;
            Ok((
                [
                    number("basin", s, FORM, parts[0])?,
                    number("basin", s, FORM, parts[1])?,
                ],
                count,
            ))
        };
        let ((x, nx), (v, nv)) = (axis(xs)?, axis(vs)?);
        let g = Self { x, nx, v, nv };
        g.validate()?;
        Ok(g)
    }

    pub fn validate(&self) -> Result<(), SdofError> {
        for (c, [a, b], n) in [("x", self.x, self.nx), ("v", self.v, self.nv)] {
            check_range("basin", c, a, b)?;
            if !(2..=MAX_BASIN_AXIS).contains(&n) {
                return Err(invalid(
                    "basin",
                    SdofFault::AxisCount {
                        axis: c,
                        got: n,
                        min: 2,
                        max: MAX_BASIN_AXIS,
                    },
                ));
            }
        }
        let total = self.nx.saturating_mul(self.nv);
        if total > MAX_BASIN_POINTS {
            return Err(invalid(
                "basin",
                SdofFault::TooManyPoints {
                    nx: self.nx,
                    nv: self.nv,
                    total,
                    max: MAX_BASIN_POINTS,
                },
            ));
        }
        Ok(())
    }

    /// $x_i$.
    pub fn x_at(&self, i: usize) -> f64 {
        self.x[0] + (self.x[1] - self.x[0]) * i as f64 / (self.nx - 1) as f64
    }
    /// $v_j$.
    pub fn v_at(&self, j: usize) -> f64 {
        self.v[0] + (self.v[1] - self.v[0]) * j as f64 / (self.nv - 1) as f64
    }
    /// The starts, $x$ fastest: index $j n_x + i$.
    pub fn points(&self) -> Vec<[f64; 2]> {
        (0..self.nv)
            .flat_map(|j| (0..self.nx).map(move |i| [self.x_at(i), self.v_at(j)]))
            .collect()
    }
}

/// How runs are grouped into attractors (module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MatchTolerances {
    pub section: SectionTolerances,
    /// Periodic point sets match within this many section tolerances.
    pub match_factor: f64,
    /// Non-periodic sections: least intersection over union of the bounding boxes.
    pub cloud_overlap: f64,
}

impl Default for MatchTolerances {
    fn default() -> Self {
        Self {
            section: SectionTolerances::default(),
            match_factor: 10.0,
            cloud_overlap: 0.5,
        }
    }
}

/// The outcome of one start.
#[derive(Debug, Clone, PartialEq)]
pub struct StartOutcome {
    pub start: [f64; 2],
    pub section: SectionAnalysis,
    pub lle: Option<f64>,
    /// One cycle of the section (periodic: its $n$ points), else every recorded point.
    pub points: Vec<Vector2<f64>>,
    /// The state at the end of the run.
    pub end: Vector2<f64>,
    pub x_min: f64,
    pub x_max: f64,
}

impl StartOutcome {
    fn new(start: [f64; 2], run: &SdofRun, tol: &SectionTolerances) -> Self {
        let section = classify(run, tol);
        let points = match section.period {
            Some(n) => run.poincare[..n].to_vec(),
            None => run.poincare.clone(),
        };
        Self {
            start,
            section,
            lle: run.lle,
            points,
            end: *run.poincare.last().expect("at least one recorded period"),
            x_min: run.x_min,
            x_max: run.x_max,
        }
    }
}

fn bounding_box(p: &[Vector2<f64>]) -> [f64; 4] {
    p.iter().fold(
        [
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ],
        |b, q| {
            [
                b[0].min(q[0]),
                b[1].max(q[0]),
                b[2].min(q[1]),
                b[3].max(q[1]),
            ]
        },
    )
}

/// Intersection over union of two boxes (degenerate sides count as a width of
/// `floor`).
fn box_iou(a: [f64; 4], b: [f64; 4], floor: f64) -> f64 {
    let side = |lo: f64, hi: f64| (hi - lo).max(floor);
    let inter = |l0: f64, h0: f64, l1: f64, h1: f64| {
        let (lo, hi) = (l0.max(l1), h0.min(h1));
        if hi + floor < lo { 0.0 } else { side(lo, hi) }
    };
    let i = inter(a[0], a[1], b[0], b[1]) * inter(a[2], a[3], b[2], b[3]);
    let u = side(a[0], a[1]) * side(a[2], a[3]) + side(b[0], b[1]) * side(b[2], b[3]) - i;
    if u > 0.0 { i / u } else { 0.0 }
}

/// Whether two outcomes are on the same attractor (module docs).
pub fn same_attractor(a: &StartOutcome, b: &StartOutcome, tol: &MatchTolerances) -> bool {
    match (a.section.period, b.section.period) {
        (Some(n), Some(m)) if n == m => {
            let eps = tol.match_factor * a.section.tol.max(b.section.tol);
            let within =
                |p: &Vector2<f64>, set: &[Vector2<f64>]| set.iter().any(|q| (p - q).amax() <= eps);
            a.points.iter().all(|p| within(p, &b.points))
                && b.points.iter().all(|p| within(p, &a.points))
        }
        (None, None) => {
            a.section.motion == b.section.motion
                && box_iou(
                    bounding_box(&a.points),
                    bounding_box(&b.points),
                    a.section.tol.max(b.section.tol),
                ) >= tol.cloud_overlap
        }
        _ => false,
    }
}

/// One attractor found.
#[derive(Debug, Clone, PartialEq)]
pub struct Attractor {
    pub motion: Motion,
    /// Distinct section points of the representative run.
    pub poincare_points: usize,
    /// One cycle of the representative's section (or its whole record).
    pub section: Vec<Vector2<f64>>,
    /// $\lambda_1$ of the representative run.
    pub lle: Option<f64>,
    /// Least and largest $\lambda_1$ over the starts that reached it.
    pub lle_range: Option<[f64; 2]>,
    /// The first start (in order) that reached it.
    pub representative: [f64; 2],
    /// Starts that reached it, and their share of all starts.
    pub starts: usize,
    pub basin_fraction: f64,
    pub x_min: f64,
    pub x_max: f64,
}

/// Attractors and the label of every start.
#[derive(Debug, Clone, PartialEq)]
pub struct AttractorSet {
    pub attractors: Vec<Attractor>,
    /// Index into `attractors` per start, in the order of the starts.
    pub labels: Vec<usize>,
    pub outcomes: Vec<StartOutcome>,
}

/// Runs every start (in parallel, `batch` starts a task; `progress(n)` after each
/// batch) and groups the outcomes (module docs).
///
/// # Errors
/// Bad parameters or options (naming them), `initial` for a non-finite start, or
/// the first failing start's integration error.
pub fn find_attractors(
    params: &SdofParams,
    starts: &[[f64; 2]],
    options: &SdofOptions,
    tol: &MatchTolerances,
    batch: usize,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<AttractorSet, SdofError> {
    params.validate()?;
    if starts.is_empty() {
        return Err(invalid("starts", SdofFault::NoStarts));
    }
    if let Some(s) = starts
        .iter()
        .find(|s| !(s[0].is_finite() && s[1].is_finite()))
    {
        return Err(invalid(
            "initial",
            SdofFault::NonFiniteState { x: s[0], v: s[1] },
        ));
    }
    let outcomes: Vec<Result<StartOutcome, SdofError>> = starts
        .par_chunks(batch.max(1))
        .map(|chunk| {
            let out: Vec<_> = chunk
                .iter()
                .map(|s| {
                    let o = SdofOptions {
                        initial: Some(*s),
                        ..options.clone()
                    };
                    simulate(params, &o).map(|run| StartOutcome::new(*s, &run, &tol.section))
                })
                .collect();
            progress(chunk.len());
            out
        })
        .collect::<Vec<_>>()
        .into_iter()
        .flatten()
        .collect();
    let outcomes: Vec<StartOutcome> = outcomes.into_iter().collect::<Result<_, _>>()?;
    Ok(group(outcomes, tol))
}

/// Groups outcomes in order.
fn group(outcomes: Vec<StartOutcome>, tol: &MatchTolerances) -> AttractorSet {
    let mut reps: Vec<usize> = Vec::new();
    let mut labels = Vec::with_capacity(outcomes.len());
    for (k, o) in outcomes.iter().enumerate() {
        match reps
            .iter()
            .position(|&r| same_attractor(&outcomes[r], o, tol))
        {
            Some(a) => labels.push(a),
            None => {
                labels.push(reps.len());
                reps.push(k);
            }
        }
    }
    let total = outcomes.len() as f64;
    let attractors = reps
        .iter()
        .enumerate()
        .map(|(a, &r)| {
            let rep = &outcomes[r];
            let members: Vec<&StartOutcome> = labels
                .iter()
                .zip(&outcomes)
                .filter(|(l, _)| **l == a)
                .map(|(_, o)| o)
                .collect();
            let lles: Vec<f64> = members.iter().filter_map(|o| o.lle).collect();
            let lle_range = (!lles.is_empty()).then(|| {
                [
                    lles.iter().copied().fold(f64::INFINITY, f64::min),
                    lles.iter().copied().fold(f64::NEG_INFINITY, f64::max),
                ]
            });
            Attractor {
                motion: rep.section.motion,
                poincare_points: rep.section.distinct,
                section: rep.points.clone(),
                lle: rep.lle,
                lle_range,
                representative: rep.start,
                starts: members.len(),
                basin_fraction: members.len() as f64 / total,
                x_min: rep.x_min,
                x_max: rep.x_max,
            }
        })
        .collect();
    AttractorSet {
        attractors,
        labels,
        outcomes,
    }
}

/// A basin map.
#[derive(Debug, Clone, PartialEq)]
pub struct Basin {
    pub grid: BasinGrid,
    /// Attractors (class and exponent from the `detail` rerun of the
    /// representative) and the label of each grid point ($j n_x + i$).
    pub set: AttractorSet,
}

/// Classifies every start of `grid` with `screen` options, then reruns each
/// attractor's representative with `detail` for its class, distinct points and
/// $\lambda_1$ (module docs). The output does not depend on the thread count.
pub fn basin(
    params: &SdofParams,
    grid: &BasinGrid,
    screen: &SdofOptions,
    detail: &SdofOptions,
    tol: &MatchTolerances,
    batch: usize,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<Basin, SdofError> {
    grid.validate()?;
    let mut set = find_attractors(params, &grid.points(), screen, tol, batch, progress)?;
    let refined: Vec<Result<StartOutcome, SdofError>> = set
        .attractors
        .par_iter()
        .map(|a| {
            let o = SdofOptions {
                initial: Some(a.representative),
                ..detail.clone()
            };
            simulate(params, &o).map(|run| StartOutcome::new(a.representative, &run, &tol.section))
        })
        .collect();
    for (a, r) in set.attractors.iter_mut().zip(refined) {
        let r = r?;
        a.motion = r.section.motion;
        a.poincare_points = r.section.distinct;
        a.section = r.points;
        a.lle = r.lle;
        a.x_min = r.x_min;
        a.x_max = r.x_max;
    }
    Ok(Basin { grid: *grid, set })
}

/// The direction of a continuation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Direction {
    Up,
    Down,
    Both,
}

impl Direction {
    /// Parses `up`, `down` or `both`; errors name `continuation`.
    pub fn parse(s: &str) -> Result<Self, SdofError> {
        match s.trim() {
            "up" => Ok(Self::Up),
            "down" => Ok(Self::Down),
            "both" => Ok(Self::Both),
            other => Err(invalid(
                "continuation",
                SdofFault::UnknownChoice {
                    text: other.to_string(),
                    choices: "up, down or both",
                },
            )),
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            Self::Up => "up",
            Self::Down => "down",
            Self::Both => "both",
        }
    }
}

/// One branch of a continuation, in the order it was run.
#[derive(Debug, Clone, PartialEq)]
pub struct Branch {
    /// `Up` or `Down`.
    pub direction: Direction,
    pub points: Vec<BifurcationPoint>,
    /// `k` such that the jump lies between `points[k - 1]` and `points[k]`.
    pub jumps: Vec<usize>,
}

/// Whether the peak-to-peak amplitudes of two runs differ by more than `threshold`
/// of the larger one.
pub fn amplitudes_differ(a: &SdofRun, b: &SdofRun, threshold: f64) -> bool {
    let (pa, pb) = (a.x_max - a.x_min, b.x_max - b.x_min);
    (pa - pb).abs() > threshold * pa.max(pb)
}

fn branch(
    base: &SdofParams,
    sweep: &Sweep,
    options: &SdofOptions,
    tol: &SectionTolerances,
    direction: Direction,
    jump_threshold: f64,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<Branch, SdofError> {
    let order: Vec<usize> = match direction {
        Direction::Down => (0..sweep.count).rev().collect(),
        _ => (0..sweep.count).collect(),
    };
    let mut state = options.initial;
    let mut points: Vec<BifurcationPoint> = Vec::with_capacity(order.len());
    for i in order {
        let p = sweep.params(base, i);
        let o = SdofOptions {
            initial: state,
            ..options.clone()
        };
        let run = simulate(&p, &o).map_err(|e| SdofError::AtValue {
            parameter: sweep.parameter.name(),
            value: sweep.value(i),
            source: Box::new(e),
        })?;
        let end = *run.poincare.last().expect("at least one recorded period");
        state = Some([end[0], end[1]]);
        let section = classify(&run, tol);
        points.push(BifurcationPoint {
            value: sweep.value(i),
            run,
            section,
        });
        progress(1);
    }
    let jumps = (1..points.len())
        .filter(|&k| amplitudes_differ(&points[k - 1].run, &points[k].run, jump_threshold))
        .collect();
    Ok(Branch {
        direction,
        points,
        jumps,
    })
}

/// Continuation over `sweep` (module docs): one branch for `Up` or `Down`, the up
/// and then the down branch for `Both` (run side by side).
///
/// # Errors
/// Bad parameters or options, `jump_threshold` for a bad threshold, or the first
/// failing value with its value in the message.
pub fn continuation(
    base: &SdofParams,
    sweep: &Sweep,
    options: &SdofOptions,
    tol: &SectionTolerances,
    direction: Direction,
    jump_threshold: f64,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<Vec<Branch>, SdofError> {
    if !(jump_threshold.is_finite() && jump_threshold > 0.0 && jump_threshold < 1.0) {
        return Err(invalid(
            "jump_threshold",
            SdofFault::Value {
                value: jump_threshold,
                expected: "in (0, 1)",
            },
        ));
    }
    base.validate()?;
    let run = |d| branch(base, sweep, options, tol, d, jump_threshold, progress);
    match direction {
        Direction::Both => {
            let (up, down) = rayon::join(|| run(Direction::Up), || run(Direction::Down));
            Ok(vec![up?, down?])
        }
        d => Ok(vec![run(d)?]),
    }
}

/// The intervals of sweep values over which an up and a down branch of the same
/// sweep disagree (peak-to-peak amplitudes differing by more than `threshold`):
/// runs of neighbouring disagreeing values, as `[first, last]`, ascending.
pub fn hysteresis(up: &Branch, down: &Branch, threshold: f64) -> Vec<[f64; 2]> {
    let mut pairs: Vec<(f64, bool)> = up
        .points
        .iter()
        .filter_map(|a| {
            down.points
                .iter()
                .find(|b| b.value == a.value)
                .map(|b| (a.value, amplitudes_differ(&a.run, &b.run, threshold)))
        })
        .collect();
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut out: Vec<[f64; 2]> = Vec::new();
    let mut open = false;
    for (v, differ) in pairs {
        match (differ, open) {
            (true, true) => out.last_mut().expect("open interval")[1] = v,
            (true, false) => out.push([v, v]),
            _ => {}
        }
        open = differ;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parsing_and_limits_name_the_option() {
        let b = StartBox::parse("x=-1:2,v=-0.5:0.5").unwrap();
        assert_eq!(b.x, [-1.0, 2.0]);
        assert_eq!(b.v, [-0.5, 0.5]);
        for s in [
            "x=1:1,v=0:1",
            "x=0:1",
            "x=0:1,v=0:nan",
            "y=0:1,v=0:1",
            "x=0:1:2,v=0:1",
        ] {
            let e = StartBox::parse(s).unwrap_err();
            assert!(
                matches!(e, SdofError::Invalid { name: "box", .. }),
                "{s}: {e}"
            );
        }
        assert!(
            StartBox::parse("x=2:1,v=0:1")
                .unwrap_err()
                .to_string()
                .contains("empty")
        );
        let g = BasinGrid::parse("x=-1:1:3,v=0:1:2").unwrap();
        assert_eq!(g.points().len(), 6);
        assert_eq!(g.points()[4], [0.0, 1.0]);
        for s in [
            "x=-1:1:1,v=0:1:2",
            "x=-1:1:600,v=0:1:2",
            "x=-1:1:300,v=0:1:300",
            "x=1:-1:3,v=0:1:3",
        ] {
            let e = BasinGrid::parse(s).unwrap_err();
            assert!(
                matches!(e, SdofError::Invalid { name: "basin", .. }),
                "{s}: {e}"
            );
        }
        let e = start_points(&b, MAX_STARTS + 1, StartDesign::Grid).unwrap_err();
        assert!(matches!(e, SdofError::Invalid { name: "starts", .. }));
        assert!(Direction::parse("sideways").is_err());
    }

    #[test]
    fn designs_are_reproducible_and_stratified() {
        let b = StartBox {
            x: [0.0, 1.0],
            v: [-2.0, 2.0],
        };
        let n = 17;
        let a = start_points(&b, n, StartDesign::LatinHypercube { seed: 7 }).unwrap();
        assert_eq!(
            a,
            start_points(&b, n, StartDesign::LatinHypercube { seed: 7 }).unwrap()
        );
        assert_ne!(
            a,
            start_points(&b, n, StartDesign::LatinHypercube { seed: 8 }).unwrap()
        );
        // Every stratum of each coordinate is used once.
        let mut sx: Vec<usize> = a.iter().map(|p| (p[0] * n as f64) as usize).collect();
        let mut sv: Vec<usize> = a
            .iter()
            .map(|p| ((p[1] + 2.0) / 4.0 * n as f64) as usize)
            .collect();
        sx.sort();
        sv.sort();
        assert_eq!(sx, (0..n).collect::<Vec<_>>());
        assert_eq!(sv, (0..n).collect::<Vec<_>>());
        let g = start_points(&b, 6, StartDesign::Grid).unwrap();
        assert_eq!(g.len(), 6);
        assert_eq!(g[0], [1.0 / 6.0, -2.0 + 4.0 / 4.0]);
    }

    #[test]
    fn boxes_overlap() {
        let a = [0.0, 1.0, 0.0, 1.0];
        assert!((box_iou(a, a, 1e-9) - 1.0).abs() < 1e-6);
        assert!(box_iou(a, [2.0, 3.0, 0.0, 1.0], 1e-9) == 0.0);
        assert!((box_iou(a, [0.5, 1.5, 0.0, 1.0], 1e-9) - 1.0 / 3.0).abs() < 1e-6);
    }
}
