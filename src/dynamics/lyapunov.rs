//! The steady response of the SDOF backlash model ([`super::sdof`]) period by period:
//! the Poincare section once per forcing period, the time history, and the largest
//! Lyapunov exponent by Benettin's algorithm on the variational equation.
//!
//! ## Largest Lyapunov exponent (Benettin et al., Meccanica 15 (1980) 9-30; Skokos,
//! "The Lyapunov characteristic exponents and their computation", Lect. Notes Phys.
//! 790 (2010) 63-135, sec. 4)
//! The state $y$ and a tangent vector $\delta$ are integrated together
//! ($\delta' = J(\tau, y)\delta$, [`super::sdof::TangentSystem`]). At the end of every
//! forcing period $\tau_n = nT$ the tangent is renormalised,
//! $d_n = |\delta(\tau_n)|$, $\delta \leftarrow \delta / d_n$, and after the transient
//! (during which the tangent is renormalised too, so that it has turned into the most
//! expanding direction)
//!
//! $$ \lambda_1 \approx \frac{1}{M T} \sum_{n=1}^{M} \ln d_n $$
//!
//! over $M$ recorded periods. For a linear periodic system the estimate differs from
//! the Floquet exponent by at most $\ln\kappa / (MT)$, $\kappa$ the condition number of
//! the monodromy's eigenvector basis. Renormalising every period keeps
//! $|\delta| = O(1)$, so the integrator's absolute tolerance applies to the tangent
//! as to the state (both are in the error norm).
//!
//! The Poincare section is the state $y(\tau_n)$ at the same instants (forcing phase
//! zero). The time history is sampled at `samples_per_period` points a period
//! (DOPRI5's dense output, or every `steps_per_period / samples_per_period`-th RK4
//! grid point); $x_{min}$, $x_{max}$ are taken over every recorded sample, refined by
//! the vertex of the parabola through a discrete extremum and its two neighbours
//! (error $O(\Delta\tau^4)$ on a smooth extremum).

use super::sdof::{
    RegionSwitch, SdofError, SdofFault, SdofParams, SdofSystem, TangentSystem, invalid,
};
use crate::ode::{Dopri5Params, Observer, OdeError, OdeSystem, Stats, dopri5, rk4};
use nalgebra::{Matrix2, SVector, Vector2, Vector4};

/// The integrator of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Method {
    /// Dormand-Prince 5(4), adaptive, with these tolerances.
    Dopri5 { rtol: f64, atol: f64 },
    /// Classical RK4 with this many steps a forcing period.
    Rk4 { steps_per_period: usize },
}

/// Options of a run.
#[derive(Debug, Clone, PartialEq)]
pub struct SdofOptions {
    /// Forcing periods discarded as transient.
    pub transient_periods: usize,
    /// Recorded periods: Poincare points and the Lyapunov average.
    pub periods: usize,
    /// The last periods of the record kept as time history.
    pub history_periods: usize,
    /// Time-history samples a period.
    pub samples_per_period: usize,
    /// Initial state $(x_0, v_0)$ at $\tau = 0$; `None`: the static deflection
    /// $b + F_m/k_0$ at rest.
    pub initial: Option<[f64; 2]>,
    /// Initial tangent direction (normalised before use).
    pub initial_tangent: [f64; 2],
    /// Integrate the variational equation and estimate $\lambda_1$.
    pub lyapunov: bool,
    pub method: Method,
}

impl Default for SdofOptions {
    /// 400 transient and 1000 recorded periods, the last 128 as history at 64 samples
    /// a period, DOPRI5 with rtol 1e-9, atol 1e-11.
    fn default() -> Self {
        Self {
            transient_periods: 400,
            periods: 1000,
            history_periods: 128,
            samples_per_period: 64,
            initial: None,
            initial_tangent: [1.0, 0.0],
            lyapunov: true,
            method: Method::Dopri5 {
                rtol: 1e-9,
                atol: 1e-11,
            },
        }
    }
}

impl SdofOptions {
    fn validate(&self) -> Result<(), SdofError> {
        if self.periods == 0 {
            return Err(invalid("periods", SdofFault::CountBelow { got: 0, min: 1 }));
        }
        if self.samples_per_period < 4 {
            return Err(invalid(
                "samples_per_period",
                SdofFault::CountBelow {
                    got: self.samples_per_period,
                    min: 4,
                },
            ));
        }
        if let Some([x, v]) = self.initial
            && !(x.is_finite() && v.is_finite())
        {
            return Err(invalid("initial", SdofFault::NonFiniteState { x, v }));
        }
        let [a, b] = self.initial_tangent;
        if !(a.is_finite() && b.is_finite()) || a.hypot(b) == 0.0 {
            return Err(invalid("initial_tangent", SdofFault::Tangent { a, b }));
        }
        match self.method {
            Method::Dopri5 { rtol, atol } => {
                if !(rtol > 0.0 && atol > 0.0 && rtol.is_finite() && atol.is_finite()) {
                    return Err(invalid("tolerance", SdofFault::Tolerances { rtol, atol }));
                }
            }
            Method::Rk4 { steps_per_period } => {
                if steps_per_period == 0 || steps_per_period % self.samples_per_period != 0 {
                    return Err(invalid(
                        "steps_per_period",
                        SdofFault::NotMultiple {
                            got: steps_per_period,
                            of: "samples_per_period",
                            multiple_of: self.samples_per_period,
                        },
                    ));
                }
            }
        }
        Ok(())
    }
}

/// The result of a run.
#[derive(Debug, Clone, PartialEq)]
pub struct SdofRun {
    /// $y(\tau_n)$, $\tau_n = nT$, for the recorded periods (`periods` points).
    pub poincare: Vec<Vector2<f64>>,
    /// $\tau_n$ of the Poincare points.
    pub poincare_tau: Vec<f64>,
    /// $\lambda_1$ (when asked for).
    pub lle: Option<f64>,
    /// Time history of the last `history_periods` periods.
    pub tau: Vec<f64>,
    pub x: Vec<f64>,
    pub v: Vec<f64>,
    /// Extremes of $x$ over the recorded periods.
    pub x_min: f64,
    pub x_max: f64,
    /// Extremes of the sampled $v$ over the recorded periods.
    pub v_min: f64,
    pub v_max: f64,
    /// Time-history sample rate, samples per unit $\tau$.
    pub sample_rate: f64,
    /// Work of the whole run.
    pub stats: Stats,
}

/// Collects the time history and the extremes of $x$ (component 0).
struct History {
    keep: bool,
    record: bool,
    stride: usize,
    count: usize,
    skip_first: bool,
    tau: Vec<f64>,
    x: Vec<f64>,
    v: Vec<f64>,
    last: [(f64, f64); 2],
    seen: usize,
    x_min: f64,
    x_max: f64,
    v_min: f64,
    v_max: f64,
}

impl History {
    fn new(stride: usize) -> Self {
        Self {
            keep: false,
            record: false,
            stride,
            count: 0,
            skip_first: true,
            tau: Vec::new(),
            x: Vec::new(),
            v: Vec::new(),
            last: [(0.0, 0.0); 2],
            seen: 0,
            x_min: f64::INFINITY,
            x_max: f64::NEG_INFINITY,
            v_min: f64::INFINITY,
            v_max: f64::NEG_INFINITY,
        }
    }

    fn push(&mut self, t: f64, x: f64, v: f64) {
        if !self.record {
            return;
        }
        self.x_min = self.x_min.min(x);
        self.x_max = self.x_max.max(x);
        self.v_min = self.v_min.min(v);
        self.v_max = self.v_max.max(v);
        if self.seen >= 2 {
            let [(t0, x0), (t1, x1)] = self.last;
            let is_max = x1 >= x0 && x1 >= x;
            let is_min = x1 <= x0 && x1 <= x;
            if is_max || is_min {
                // Vertex of the parabola through the three samples (uniform spacing).
                let curv = x0 - 2.0 * x1 + x;
                if curv != 0.0 && (t - t1 - (t1 - t0)).abs() <= 1e-9 * (t - t0) {
                    let vertex = x1 - (x - x0).powi(2) / (8.0 * curv);
                    if is_max {
                        self.x_max = self.x_max.max(vertex);
                    } else {
                        self.x_min = self.x_min.min(vertex);
                    }
                }
            }
        }
        self.last = [self.last[1], (t, x)];
        self.seen += 1;
        if self.keep {
            self.tau.push(t);
            self.x.push(x);
            self.v.push(v);
        }
    }

    fn sample(&mut self, t: f64, x: f64, v: f64) {
        if self.skip_first {
            self.skip_first = false;
            return;
        }
        self.count += 1;
        if self.count.is_multiple_of(self.stride) {
            self.push(t, x, v);
        }
    }

    /// Before the integration of the next period.
    fn next_period(&mut self, record: bool, keep: bool) {
        self.skip_first = true;
        self.count = 0;
        self.record = record;
        self.keep = keep;
        if !record {
            self.seen = 0;
        }
    }
}

impl Observer<2> for History {
    fn sample(&mut self, t: f64, y: &SVector<f64, 2>) {
        History::sample(self, t, y[0], y[1]);
    }
}

impl Observer<4> for History {
    fn sample(&mut self, t: f64, y: &SVector<f64, 4>) {
        History::sample(self, t, y[0], y[1]);
    }
}

/// How one interval is integrated: its length, the output spacing, the largest step
/// and the method.
#[derive(Debug, Clone, Copy)]
struct Grid {
    span: f64,
    dt_out: f64,
    h_max: f64,
    method: Method,
}

impl Grid {
    /// One DOPRI5 interval of length `span` with output at its end only.
    fn single(params: &SdofParams, span: f64, rtol: f64, atol: f64) -> Self {
        Self {
            span,
            dt_out: span,
            h_max: largest_step(params),
            method: Method::Dopri5 { rtol, atol },
        }
    }
}

/// Integrates `system` over $[\tau_0, \tau_0 + $ `span`$]$ with the run's method.
fn integrate<S, O, const N: usize>(
    system: &S,
    tau0: f64,
    y0: SVector<f64, N>,
    g: &Grid,
    observer: &mut O,
) -> Result<crate::ode::Solution<N>, OdeError>
where
    S: OdeSystem<N>,
    O: Observer<N>,
{
    match g.method {
        Method::Dopri5 { rtol, atol } => {
            let p = Dopri5Params {
                rtol,
                atol,
                h_max: g.h_max,
                dt_out: Some(g.dt_out),
                ..Default::default()
            };
            dopri5(system, tau0, y0, tau0 + g.span, &p, observer)
        }
        Method::Rk4 { steps_per_period } => rk4(
            system,
            tau0,
            y0,
            tau0 + g.span,
            g.span / steps_per_period as f64,
            observer,
        ),
    }
}

/// Largest step: a 16th of the shorter of the forcing period and the shortest
/// natural period in contact $2\pi/\sqrt{\max K}$, so that the kinks between two
/// contact changes are seen.
fn largest_step(p: &SdofParams) -> f64 {
    let k_max: f64 = p.stiffness.iter().map(|k| k.abs()).sum();
    p.period().min(2.0 * std::f64::consts::PI / k_max.sqrt()) / 16.0
}

fn add(total: &mut Stats, s: &Stats) {
    total.accepted += s.accepted;
    total.rejected += s.rejected;
    total.rhs_evals += s.rhs_evals;
    total.events += s.events;
}

/// Runs the model: transient, then the recorded periods (see the module docs).
///
/// # Errors
/// [`SdofError::Invalid`] naming a bad parameter or option; [`SdofError::Ode`] with
/// the period at which the integration failed.
///
/// # Example
/// With the clearance closed ($b = 0$) and a constant stiffness $k_0$ the model is the
/// linear oscillator $x'' + 2\zeta x' + k_0 x = F_m + F_1\omega^2\cos\omega\tau$: its
/// steady amplitude is $F_1\omega^2/\sqrt{(k_0 - \omega^2)^2 + (2\zeta\omega)^2}$ and
/// its largest Lyapunov exponent $-\zeta$ (complex Floquet multipliers).
/// ```
/// use facegear::dynamics::lyapunov::{SdofOptions, simulate};
/// use facegear::dynamics::sdof::SdofParams;
///
/// let w = 0.8;
/// let p = SdofParams {
///     backlash: 0.0,
///     stiffness: vec![1.0],
///     ste: vec![0.01],
///     ..facegear::samples::sdof_public(w)
/// };
/// let o = SdofOptions { transient_periods: 200, periods: 200, ..Default::default() };
/// let run = simulate(&p, &o)?;
/// let amplitude = p.ste[0] * w * w / ((1.0 - w * w).powi(2) + (2.0 * p.zeta * w).powi(2)).sqrt();
/// assert!(((run.x_max - run.x_min) / (2.0 * amplitude) - 1.0).abs() < 1e-4);
/// let mean = 0.5 * (run.x_max + run.x_min);
/// assert!((mean - p.load).abs() < 1e-6); // F_m / k_0
/// assert!((run.lle.unwrap() + p.zeta).abs() < 5e-3);
/// # Ok::<(), facegear::dynamics::sdof::SdofError>(())
/// ```
pub fn simulate(params: &SdofParams, options: &SdofOptions) -> Result<SdofRun, SdofError> {
    params.validate()?;
    options.validate()?;
    let o = options;
    let period = params.period();
    let spp = o.samples_per_period;
    let dt_out = period / spp as f64;
    let stride = match o.method {
        Method::Dopri5 { .. } => 1,
        Method::Rk4 { steps_per_period } => steps_per_period / spp,
    };
    let grid = Grid {
        span: period,
        dt_out,
        h_max: largest_step(params),
        method: o.method,
    };
    let [x0, v0] = o.initial.unwrap_or([params.static_deflection(), 0.0]);
    let mut y = Vector2::new(x0, v0);
    let t = Vector2::from(o.initial_tangent);
    let mut delta = t / t.norm();
    let mut history = History::new(stride);
    let total = o.transient_periods + o.periods;
    let keep_from = total - o.history_periods.min(o.periods);
    let mut stats = Stats::default();
    let mut log_sum = 0.0;
    let mut poincare = Vec::with_capacity(o.periods);
    let mut poincare_tau = Vec::with_capacity(o.periods);
    let ode_err = |n: usize| move |source| SdofError::Ode { period: n, source };
    for n in 0..total {
        let tau0 = n as f64 * period;
        let recorded = n >= o.transient_periods;
        history.next_period(recorded, n >= keep_from);
        if o.lyapunov {
            let system = TangentSystem::new(params, y[0], y[1]);
            let mut obs = RegionSwitch {
                system: &system,
                inner: &mut history,
            };
            let y4 = Vector4::new(y[0], y[1], delta[0], delta[1]);
            let sol = integrate(&system, tau0, y4, &grid, &mut obs).map_err(ode_err(n))?;
            add(&mut stats, &sol.stats);
            y = Vector2::new(sol.y[0], sol.y[1]);
            let d = Vector2::new(sol.y[2], sol.y[3]);
            let norm = d.norm();
            if !(norm.is_finite() && norm > 0.0) {
                return Err(SdofError::Ode {
                    period: n,
                    source: OdeError::NonFinite { t: tau0 + period },
                });
            }
            if recorded {
                log_sum += norm.ln();
            }
            delta = d / norm;
        } else {
            let system = SdofSystem(params);
            let sol = integrate(&system, tau0, y, &grid, &mut history).map_err(ode_err(n))?;
            add(&mut stats, &sol.stats);
            y = sol.y;
        }
        if recorded {
            poincare.push(y);
            poincare_tau.push(tau0 + period);
        }
    }
    let lle = o.lyapunov.then(|| log_sum / (o.periods as f64 * period));
    Ok(SdofRun {
        poincare,
        poincare_tau,
        lle,
        tau: history.tau,
        x: history.x,
        v: history.v,
        x_min: history.x_min,
        x_max: history.x_max,
        v_min: history.v_min,
        v_max: history.v_max,
        sample_rate: 1.0 / dt_out,
        stats,
    })
}

/// The flow map $y(\tau_0) \mapsto y(\tau_0 + s)$, $s$ = `span`, by DOPRI5 with `rtol`,
/// `atol`; with `tangent`, also its derivative $\partial y(\tau_0 + s)/\partial
/// y(\tau_0)$ from the variational equation (two tangent integrations, columns
/// $e_1$, $e_2$); without, the state equations alone.
pub fn flow(
    params: &SdofParams,
    tau0: f64,
    y0: Vector2<f64>,
    span: f64,
    rtol: f64,
    atol: f64,
    tangent: bool,
) -> Result<(Vector2<f64>, Option<Matrix2<f64>>), SdofError> {
    params.validate()?;
    let grid = Grid::single(params, span, rtol, atol);
    let fail = |source| SdofError::Ode { period: 0, source };
    if !tangent {
        let sol = integrate(&SdofSystem(params), tau0, y0, &grid, &mut ()).map_err(fail)?;
        return Ok((sol.y, None));
    }
    let mut m = Matrix2::zeros();
    let mut end = y0;
    for c in 0..2 {
        let system = TangentSystem::new(params, y0[0], y0[1]);
        let mut obs = RegionSwitch {
            system: &system,
            inner: (),
        };
        let mut y4 = Vector4::new(y0[0], y0[1], 0.0, 0.0);
        y4[2 + c] = 1.0;
        let sol = integrate(&system, tau0, y4, &grid, &mut obs).map_err(fail)?;
        m[(0, c)] = sol.y[2];
        m[(1, c)] = sol.y[3];
        end = Vector2::new(sol.y[0], sol.y[1]);
    }
    Ok((end, Some(m)))
}
