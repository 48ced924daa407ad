//! The explicit Runge-Kutta pair of Dormand and Prince, order 5(4), with FSAL, the
//! standard step-size control, Hairer's 4th-order continuous extension, event location
//! and output on a uniform grid. Coefficients as in Hairer, Norsett & Wanner, *Solving
//! Ordinary Differential Equations I*, 2nd ed. (1993): Table II.5.2 (method) and
//! sec. II.6, eq. (6.12) with the coefficients of the code DOPRI5 (dense output).

use super::events::{EventState, g_k, location_tol};
use super::{Observer, OdeError, OdeSystem, Solution, Stats};
use crate::math::brent;
use nalgebra::SVector;

const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
// 5th-order weights b_i = a_7i (FSAL).
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
// e_i = b_i - bhat_i (5th minus embedded 4th order).
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
// Dense output (Hairer's DOPRI5, after Shampine 1986).
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// Consecutive non-finite trial steps (each shrinking `h` by `fac_min`) before
/// [`OdeError::NonFinite`].
const MAX_NON_FINITE_TRIALS: usize = 20;
/// Cap on consecutive events without progress in `t`.
const MAX_EVENTS_AT_ONE_POINT: usize = 1000;

/// Parameters of [`dopri5`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dopri5Params {
    /// Relative tolerance of the local error test.
    pub rtol: f64,
    /// Absolute tolerance, in the units of every state (scale the states alike).
    pub atol: f64,
    /// First trial step; `None`: Hairer's starting-step algorithm (sec. II.4).
    pub h0: Option<f64>,
    /// Largest step.
    pub h_max: f64,
    /// Smallest step before [`OdeError::StepSizeTooSmall`] (besides the resolution of
    /// `t`, $16\,\varepsilon |t|$).
    pub h_min: f64,
    /// Budget of steps, accepted plus rejected.
    pub max_steps: usize,
    /// Output grid $t_0 + i\,\Delta t_{out}$ (from the dense output); `None`: a sample
    /// at $t_0$ and at every step end.
    pub dt_out: Option<f64>,
    /// Safety factor of the step-size controller.
    pub safety: f64,
    /// Smallest factor of a step-size change.
    pub fac_min: f64,
    /// Largest factor of a step-size change (1 right after a rejection).
    pub fac_max: f64,
    /// Locate events on the method's own steps (root of $g(\Phi_s(y_n))$, a DOPRI5
    /// step of length $s$), starting from the root on the dense output; `false`:
    /// the root on the dense output only (cheaper, error of the dense output).
    pub refine_events: bool,
}

impl Default for Dopri5Params {
    fn default() -> Self {
        Self {
            rtol: 1e-8,
            atol: 1e-10,
            h0: None,
            h_max: f64::INFINITY,
            h_min: 0.0,
            max_steps: 1_000_000,
            dt_out: None,
            safety: 0.9,
            fac_min: 0.2,
            fac_max: 10.0,
            refine_events: true,
        }
    }
}

impl Dopri5Params {
    fn validate(&self) -> Result<(), OdeError> {
        let positive = [
            ("rtol", self.rtol),
            ("atol", self.atol),
            ("h_max", self.h_max),
            ("safety", self.safety),
            ("fac_min", self.fac_min),
        ];
        for (name, value) in positive {
            if value.is_nan() || value <= 0.0 {
                return Err(OdeError::InvalidParameter { name, value });
            }
        }
        if let Some(h0) = self.h0
            && (!h0.is_finite() || h0 <= 0.0)
        {
            return Err(OdeError::InvalidParameter {
                name: "h0",
                value: h0,
            });
        }
        if let Some(dt) = self.dt_out
            && (!dt.is_finite() || dt <= 0.0)
        {
            return Err(OdeError::InvalidParameter {
                name: "dt_out",
                value: dt,
            });
        }
        if !self.h_min.is_finite() || self.h_min < 0.0 {
            return Err(OdeError::InvalidParameter {
                name: "h_min",
                value: self.h_min,
            });
        }
        if self.safety >= 1.0 {
            return Err(OdeError::InvalidParameter {
                name: "safety",
                value: self.safety,
            });
        }
        if self.fac_min >= 1.0 {
            return Err(OdeError::InvalidParameter {
                name: "fac_min",
                value: self.fac_min,
            });
        }
        if self.fac_max.is_nan() || self.fac_max <= 1.0 {
            return Err(OdeError::InvalidParameter {
                name: "fac_max",
                value: self.fac_max,
            });
        }
        Ok(())
    }
}

/// The continuous extension of one accepted step $[t_n, t_n + h]$:
/// $u(t_n + \theta h) = r_1 + \theta\,(r_2 + (1-\theta)\,(r_3 + \theta\,(r_4 +
/// (1-\theta)\, r_5)))$, of order 4, equal to $y_n$ at $\theta = 0$ and to $y_{n+1}$
/// at $\theta = 1$ (Hairer, Norsett & Wanner I, sec. II.6; code DOPRI5, CONTD5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DenseOutput<const N: usize> {
    t_old: f64,
    t_new: f64,
    h: f64,
    r: [SVector<f64, N>; 5],
}

impl<const N: usize> DenseOutput<N> {
    /// From the step $(t, y) \to (t_{new}, y_1)$ of length `h` and its stages
    /// $k_1, \dots, k_7$ ($k_7 = f(t + h, y_1)$).
    fn new(
        t: f64,
        t_new: f64,
        h: f64,
        y: &SVector<f64, N>,
        y1: &SVector<f64, N>,
        k: &[SVector<f64, N>; 7],
    ) -> Self {
        let ydiff = y1 - y;
        let bspl = k[0] * h - ydiff;
        let r4 = ydiff - k[6] * h - bspl;
        let r5 = (k[0] * D1 + k[2] * D3 + k[3] * D4 + k[4] * D5 + k[5] * D6 + k[6] * D7) * h;
        Self {
            t_old: t,
            t_new,
            h,
            r: [*y, ydiff, bspl, r4, r5],
        }
    }

    /// Start of the step.
    pub fn t_start(&self) -> f64 {
        self.t_old
    }

    /// End of the step.
    pub fn t_end(&self) -> f64 {
        self.t_new
    }

    /// The interpolated state at `t` (meant for $t$ in the step; a polynomial outside).
    pub fn eval(&self, t: f64) -> SVector<f64, N> {
        let theta = (t - self.t_old) / self.h;
        let theta1 = 1.0 - theta;
        let [r1, r2, r3, r4, r5] = &self.r;
        r1 + (r2 + (r3 + (r4 + r5 * theta1) * theta) * theta1) * theta
    }
}

/// Stages $k_2, \dots, k_6$ of a step of length `h` from $(t, y)$, $k_1 =$ `k[0]`
/// given; returns the 5th-order result $y_1$ (5 evaluations of $f$).
fn stages<S: OdeSystem<N> + ?Sized, const N: usize>(
    system: &S,
    t: f64,
    y: &SVector<f64, N>,
    h: f64,
    k: &mut [SVector<f64, N>; 7],
    evals: &mut usize,
) -> SVector<f64, N> {
    k[1] = system.rhs(t + C2 * h, &(y + k[0] * (h * A21)));
    k[2] = system.rhs(t + C3 * h, &(y + (k[0] * A31 + k[1] * A32) * h));
    k[3] = system.rhs(
        t + C4 * h,
        &(y + (k[0] * A41 + k[1] * A42 + k[2] * A43) * h),
    );
    k[4] = system.rhs(
        t + C5 * h,
        &(y + (k[0] * A51 + k[1] * A52 + k[2] * A53 + k[3] * A54) * h),
    );
    k[5] = system.rhs(
        t + h,
        &(y + (k[0] * A61 + k[1] * A62 + k[2] * A63 + k[3] * A64 + k[4] * A65) * h),
    );
    *evals += 5;
    y + (k[0] * A71 + k[2] * A73 + k[3] * A74 + k[4] * A75 + k[5] * A76) * h
}

/// Scaled RMS norm $\sqrt{\frac1N \sum_i (v_i / sc_i)^2}$, $sc_i = atol + rtol
/// \max(|y_i|, |y_{1,i}|)$ (Hairer I, eq. (4.11)).
fn scaled_norm<const N: usize>(
    v: &SVector<f64, N>,
    y: &SVector<f64, N>,
    y1: &SVector<f64, N>,
    p: &Dopri5Params,
) -> f64 {
    let mut sum = 0.0;
    for i in 0..N {
        let sc = p.atol + p.rtol * y[i].abs().max(y1[i].abs());
        sum += (v[i] / sc).powi(2);
    }
    (sum / N.max(1) as f64).sqrt()
}

/// Hairer's starting step (sec. II.4, "Starting step size", (a)-(f)) for order 5.
fn initial_step<S: OdeSystem<N> + ?Sized, const N: usize>(
    system: &S,
    t0: f64,
    y0: &SVector<f64, N>,
    f0: &SVector<f64, N>,
    p: &Dopri5Params,
    evals: &mut usize,
) -> f64 {
    let d0 = scaled_norm(y0, y0, y0, p);
    let d1 = scaled_norm(f0, y0, y0, p);
    let h0 = if d0 < 1e-5 || d1 < 1e-5 {
        1e-6
    } else {
        0.01 * d0 / d1
    };
    let y1 = y0 + f0 * h0;
    let f1 = system.rhs(t0 + h0, &y1);
    *evals += 1;
    let d2 = scaled_norm(&(f1 - f0), y0, y0, p) / h0;
    let dmax = d1.max(d2);
    let h1 = if dmax <= 1e-15 {
        (h0 * 1e-3).max(1e-6)
    } else {
        (0.01 / dmax).powf(0.2)
    };
    let h = (100.0 * h0).min(h1);
    if h.is_finite() && h > 0.0 { h } else { h0 }
}

fn finite<const N: usize>(y: &SVector<f64, N>) -> bool {
    y.iter().all(|v| v.is_finite())
}

/// Integrates $y' = f(t, y)$ from $(t_0, y_0)$ to `t_end` with the Dormand-Prince
/// 5(4) pair (local extrapolation, FSAL) and the standard step-size control
/// $h_{new} = h \min(fac_{max}, \max(fac_{min}, safety\cdot err^{-1/5}))$ on the scaled
/// RMS norm of the embedded error estimate (Hairer I, sec. II.4).
///
/// Output: the observer receives $(t_0, y_0)$, then the points of the grid
/// $t_0 + i\,\Delta t_{out} \le t_{end}$ from the dense output (or every step end when
/// `dt_out` is `None`), the located events and every accepted step's
/// [`DenseOutput`]. Events: an accepted step across a sign change of some $g_k$ is
/// replaced by a step ending at the root $t^*$ (first by Brent's method on the dense
/// output, then, with `refine_events`, on $g_k(\Phi_{t-t_n}(y_n))$ in a bracket around
/// it, $\Phi_s$ the DOPRI5 step of length $s$); the event is reported and the
/// integration restarts at $t^*$.
pub fn dopri5<S, O, const N: usize>(
    system: &S,
    t0: f64,
    y0: SVector<f64, N>,
    t_end: f64,
    params: &Dopri5Params,
    observer: &mut O,
) -> Result<Solution<N>, OdeError>
where
    S: OdeSystem<N> + ?Sized,
    O: Observer<N> + ?Sized,
{
    let p = params;
    p.validate()?;
    super::error::check_interval(t0, t_end)?;
    if !finite(&y0) {
        return Err(OdeError::NonFinite { t: t0 });
    }
    let events = EventState::new(system, t0, &y0)?;
    let mut stats = Stats::default();
    let zero = SVector::<f64, N>::zeros();
    let mut k = [zero; 7];
    k[0] = system.rhs(t0, &y0);
    stats.rhs_evals += 1;
    if !finite(&k[0]) {
        return Err(OdeError::NonFinite { t: t0 });
    }
    observer.sample(t0, &y0);
    if t_end == t0 {
        return Ok(Solution {
            t: t0,
            y: y0,
            stats,
        });
    }
    let h = match p.h0 {
        Some(h0) => h0,
        None => initial_step(system, t0, &y0, &k[0], p, &mut stats.rhs_evals),
    };
    let run = Dopri5Run {
        system,
        observer,
        p,
        events,
        stats,
        t0,
        t_end,
        t: t0,
        y: y0,
        k,
        kt: [zero; 7],
        h,
        next_out: 1,
        rejected_last: false,
        non_finite: 0,
        stalled_events: 0,
    };
    run.integrate()
}

/// The state of a [`dopri5`] integration between steps.
struct Dopri5Run<'a, S: ?Sized, O: ?Sized, const N: usize> {
    system: &'a S,
    observer: &'a mut O,
    p: &'a Dopri5Params,
    events: EventState,
    stats: Stats,
    t0: f64,
    t_end: f64,
    /// The current point $(t_n, y_n)$.
    t: f64,
    y: SVector<f64, N>,
    /// The stages of the current step ($k_1 = f(t_n, y_n)$ on entry).
    k: [SVector<f64, N>; 7],
    /// The stages of a step shortened to an event.
    kt: [SVector<f64, N>; 7],
    /// The step to try next.
    h: f64,
    /// Index of the next point of the output grid.
    next_out: u64,
    rejected_last: bool,
    /// Consecutive non-finite trial steps.
    non_finite: usize,
    /// Consecutive events without progress in `t`.
    stalled_events: usize,
}

/// Where a step ends once the events in it are handled.
enum StepEnd<const N: usize> {
    /// An event at the step's start was reported: the step is tried again from there.
    Retry,
    /// The step ends at $(t, y)$; `fired` when it stops at an event.
    At {
        t: f64,
        y: SVector<f64, N>,
        fired: bool,
    },
}

impl<S, O, const N: usize> Dopri5Run<'_, S, O, N>
where
    S: OdeSystem<N> + ?Sized,
    O: Observer<N> + ?Sized,
{
    /// Steps until `t_end`.
    fn integrate(mut self) -> Result<Solution<N>, OdeError> {
        while self.t < self.t_end {
            let t_full = self.next_step_end()?;
            let Some((y1, h_next)) = self.trial(t_full)? else {
                continue;
            };
            let StepEnd::At { t, y, fired } = self.handle_events(t_full, y1)? else {
                continue;
            };
            self.accept(t, y)?;
            self.advance(t, y, fired, h_next);
        }
        Ok(Solution {
            t: self.t,
            y: self.y,
            stats: self.stats,
        })
    }

    /// Checks the step budget and the step size (capped at `h_max`, stretched to
    /// `t_end` when close); returns the end of the trial step.
    fn next_step_end(&mut self) -> Result<f64, OdeError> {
        let p = self.p;
        let (t, t_end) = (self.t, self.t_end);
        if self.stats.accepted + self.stats.rejected >= p.max_steps {
            return Err(OdeError::TooManySteps {
                t,
                steps: self.stats.accepted + self.stats.rejected,
            });
        }
        self.h = self.h.min(p.h_max);
        if self.h < p.h_min || self.h <= 16.0 * f64::EPSILON * t.abs() {
            return Err(OdeError::StepSizeTooSmall { t, h: self.h });
        }
        // As in Hairer's DOPRI5: no sliver of a last step (the last step may exceed
        // `h_max` by 1%).
        let last = t + 1.01 * self.h >= t_end;
        if last {
            self.h = t_end - t;
        }
        Ok(if last { t_end } else { t + self.h })
    }

    /// One trial step to `t_full` and its error test. Accepted: the 5th-order result
    /// $y_1$ and the step size to try next; rejected: `None`, `h` shrunk.
    fn trial(&mut self, t_full: f64) -> Result<Option<(SVector<f64, N>, f64)>, OdeError> {
        let (p, t, h) = (self.p, self.t, self.h);
        let k = &mut self.k;
        let y1 = stages(self.system, t, &self.y, h, k, &mut self.stats.rhs_evals);
        k[6] = self.system.rhs(t_full, &y1);
        self.stats.rhs_evals += 1;
        let err_vec = (k[0] * E1 + k[2] * E3 + k[3] * E4 + k[4] * E5 + k[5] * E6 + k[6] * E7) * h;
        let err = scaled_norm(&err_vec, &self.y, &y1, p);
        if !err.is_finite() {
            self.non_finite += 1;
            if self.non_finite > MAX_NON_FINITE_TRIALS {
                return Err(OdeError::NonFinite { t: t_full });
            }
            self.stats.rejected += 1;
            self.rejected_last = true;
            self.h *= p.fac_min;
            return Ok(None);
        }
        self.non_finite = 0;
        if err > 1.0 {
            self.stats.rejected += 1;
            self.rejected_last = true;
            self.h *= p.fac_min.max(p.safety * err.powf(-0.2));
            return Ok(None);
        }
        // Accepted; the next step size follows from this step's error.
        let fac_max = if self.rejected_last { 1.0 } else { p.fac_max };
        let h_next = if err == 0.0 {
            h * fac_max
        } else {
            h * fac_max.min(p.fac_min.max(p.safety * err.powf(-0.2)))
        };
        self.rejected_last = false;
        Ok(Some((y1, h_next)))
    }

    /// Cuts the accepted step $(t_n, y_n) \to (t_{full}, y_1)$ at the earliest event
    /// in it, reports the event and returns where the step ends.
    fn handle_events(&mut self, t_full: f64, y1: SVector<f64, N>) -> Result<StepEnd<N>, OdeError> {
        let t = self.t;
        let mut end = StepEnd::At {
            t: t_full,
            y: y1,
            fired: false,
        };
        if self.events.detect(self.system, t_full, &y1)? {
            let dense = DenseOutput::new(t, t_full, self.h, &self.y, &y1, &self.k);
            if let Some((t_star, k_ev)) =
                locate_on_dense(self.system, &mut self.events, &dense, t, t_full)?
            {
                let (t_star, y_star, kt_valid) = self.root_state(t_star, k_ev, t_full, &y1)?;
                if t_star <= t {
                    self.event_at_step_start(k_ev)?;
                    return Ok(StepEnd::Retry);
                }
                if kt_valid {
                    self.kt[6] = self.system.rhs(t_star, &y_star);
                    self.stats.rhs_evals += 1;
                    self.k = self.kt;
                    self.h = t_star - t;
                }
                self.stats.events +=
                    self.events
                        .fire(self.system, &mut *self.observer, k_ev, t_star, &y_star)?;
                end = StepEnd::At {
                    t: t_star,
                    y: y_star,
                    fired: true,
                };
            } else {
                self.events.accept();
            }
        } else {
            self.events.accept();
        }
        self.stalled_events = 0;
        Ok(end)
    }

    /// The event time and state from the dense-output root `t_star` (refined on the
    /// method's steps with `refine_events`), and whether `kt` holds the stages of the
    /// step to it.
    fn root_state(
        &mut self,
        t_star: f64,
        k_ev: usize,
        t_full: f64,
        y1: &SVector<f64, N>,
    ) -> Result<(f64, SVector<f64, N>, bool), OdeError> {
        let t = self.t;
        if self.p.refine_events {
            refine(
                self.system,
                &mut self.events,
                k_ev,
                t_star,
                t,
                &self.y,
                &self.k,
                &mut self.kt,
                t_full,
                y1,
                &mut self.stats,
            )
        } else if t_star > t && t_star < t_full {
            self.kt[0] = self.k[0];
            let ys = stages(
                self.system,
                t,
                &self.y,
                t_star - t,
                &mut self.kt,
                &mut self.stats.rhs_evals,
            );
            Ok((t_star, ys, true))
        } else {
            Ok((t_star, if t_star <= t { self.y } else { *y1 }, false))
        }
    }

    /// The root is the start of the step: reports it without advancing and evaluates
    /// the first stage anew; fails after too many such events in a row.
    fn event_at_step_start(&mut self, k_ev: usize) -> Result<(), OdeError> {
        let (t, y) = (self.t, self.y);
        self.stats.events += self
            .events
            .fire(self.system, &mut *self.observer, k_ev, t, &y)?;
        self.k[0] = self.system.rhs(t, &y);
        self.stats.rhs_evals += 1;
        self.stalled_events += 1;
        if self.stalled_events > MAX_EVENTS_AT_ONE_POINT {
            return Err(OdeError::TooManyEvents {
                t,
                count: self.stalled_events,
            });
        }
        Ok(())
    }

    /// Counts the accepted step to $(t_{new}, y_{new})$ and hands its output samples
    /// and its dense output to the observer.
    fn accept(&mut self, t_new: f64, y_new: SVector<f64, N>) -> Result<(), OdeError> {
        if !finite(&self.k[6]) {
            return Err(OdeError::NonFinite { t: t_new });
        }
        let dense = DenseOutput::new(self.t, t_new, self.h, &self.y, &y_new, &self.k);
        self.stats.accepted += 1;
        match self.p.dt_out {
            Some(dt) => self.sample_grid(dt, &dense, t_new, &y_new),
            None => self.observer.sample(t_new, &y_new),
        }
        self.observer.accepted_step(&dense);
        Ok(())
    }

    /// The points $t_0 + i\,\Delta t_{out}$ of the output grid in the step ending at
    /// `t_new` (the last step also takes a point within $10^{-9}\,\Delta t_{out}$
    /// past `t_end`).
    fn sample_grid(
        &mut self,
        dt: f64,
        dense: &DenseOutput<N>,
        t_new: f64,
        y_new: &SVector<f64, N>,
    ) {
        loop {
            let t_out = self.t0 + self.next_out as f64 * dt;
            let inside = t_out <= t_new || (t_new >= self.t_end && t_out <= self.t_end + 1e-9 * dt);
            if !inside {
                break;
            }
            if t_out == t_new {
                self.observer.sample(t_out, y_new);
            } else {
                self.observer.sample(t_out, &dense.eval(t_out));
            }
            self.next_out += 1;
        }
    }

    /// Moves to the step's end and sets up the next step's first stage and size.
    fn advance(&mut self, t_new: f64, y_new: SVector<f64, N>, fired: bool, h_next: f64) {
        self.t = t_new;
        self.y = y_new;
        if fired {
            // After an event the first stage is evaluated anew (not FSAL): a model
            // whose right-hand side has a mode switched by its observer at the event
            // sees the new mode from the first stage of the next step on.
            self.k[0] = self.system.rhs(self.t, &self.y);
            self.stats.rhs_evals += 1;
        } else {
            self.k[0] = self.k[6];
        }
        self.h = h_next;
    }
}

/// Earliest root of the crossed switching functions on the dense output of the step
/// $[t_a, t_b]$.
fn locate_on_dense<S: OdeSystem<N> + ?Sized, const N: usize>(
    system: &S,
    events: &mut EventState,
    dense: &DenseOutput<N>,
    t_a: f64,
    t_b: f64,
) -> Result<Option<(f64, usize)>, OdeError> {
    let tol = location_tol(t_a, t_b);
    let mut best: Option<(f64, usize)> = None;
    for k in 0..events.side.len() {
        if !events.crossed(k) {
            continue;
        }
        let (ga, gb) = (events.g_start[k], events.g_end[k]);
        let scratch = &mut events.scratch;
        let root = brent(
            "ode::dopri5 event (dense output)",
            |tt| {
                if tt <= t_a {
                    ga
                } else if tt >= t_b {
                    gb
                } else {
                    g_k(system, tt, &dense.eval(tt), scratch, k)
                }
            },
            t_a,
            t_b,
            tol,
        )
        .map_err(|source| OdeError::EventLocation { t: t_a, k, source })?;
        if best.is_none_or(|(t_best, _)| root < t_best) {
            best = Some((root, k));
        }
    }
    Ok(best)
}

/// The root of $\varphi(t) = g_k(\Phi_{t - t_a}(y_a))$ near the dense-output root
/// `t_dense`, and the state there. Returns whether `kt` holds the stages of the step
/// to the root (false when the root is an end of the step).
#[allow(clippy::too_many_arguments)]
fn refine<S: OdeSystem<N> + ?Sized, const N: usize>(
    system: &S,
    events: &mut EventState,
    k_ev: usize,
    t_dense: f64,
    t_a: f64,
    y_a: &SVector<f64, N>,
    k: &[SVector<f64, N>; 7],
    kt: &mut [SVector<f64, N>; 7],
    t_b: f64,
    y_b: &SVector<f64, N>,
    stats: &mut Stats,
) -> Result<(f64, SVector<f64, N>, bool), OdeError> {
    let tol = location_tol(t_a, t_b);
    let old_side = events.side[k_ev];
    let evals = &mut stats.rhs_evals;
    kt[0] = k[0];
    let mut phi = |tt: f64, kt: &mut [SVector<f64, N>; 7], scratch: &mut [f64]| {
        let ys = stages(system, t_a, y_a, tt - t_a, kt, evals);
        (g_k(system, tt, &ys, scratch, k_ev), ys)
    };
    // Bracket of the method's root around the dense-output root.
    let (mut lo, mut f_lo) = (t_a, events.g_start[k_ev]);
    let (mut hi, mut f_hi) = (t_b, events.g_end[k_ev]);
    let delta = (1e-6 * (t_b - t_a)).max(tol);
    let a = t_dense - delta;
    if a > lo {
        let (g, _) = phi(a, kt, &mut events.scratch);
        if g * old_side > 0.0 {
            (lo, f_lo) = (a, g);
        } else {
            (hi, f_hi) = (a, g);
        }
    }
    let b = t_dense + delta;
    if b > lo && b < hi {
        let (g, _) = phi(b, kt, &mut events.scratch);
        if g * old_side > 0.0 {
            (lo, f_lo) = (b, g);
        } else {
            (hi, f_hi) = (b, g);
        }
    }
    let scratch = &mut events.scratch;
    let mut t_star = brent(
        "ode::dopri5 event (method steps)",
        |tt| {
            if tt == lo {
                f_lo
            } else if tt == hi {
                f_hi
            } else {
                phi(tt, kt, scratch).0
            }
        },
        lo,
        hi,
        tol,
    )
    .map_err(|source| OdeError::EventLocation {
        t: t_a,
        k: k_ev,
        source,
    })?;
    if t_star <= t_a {
        return Ok((t_a, *y_a, false));
    }
    // Brent returns one end of its last bracket: make sure the state is on the new
    // side of the surface (or on it), so the side bookkeeping stays consistent.
    let mut nudge = tol;
    for _ in 0..4 {
        if t_star >= t_b {
            break;
        }
        let (g, ys) = phi(t_star, kt, scratch);
        if g * old_side <= 0.0 {
            return Ok((t_star, ys, true));
        }
        t_star = (t_star + nudge).min(t_b);
        nudge *= 2.0;
    }
    if t_star >= t_b {
        // The root is the end of the trial step: `k` holds its stages.
        return Ok((t_b, *y_b, false));
    }
    let (_, ys) = phi(t_star, kt, scratch);
    Ok((t_star, ys, true))
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector1;

    const C: [f64; 7] = [0.0, C2, C3, C4, C5, 1.0, 1.0];

    /// Row sums $\sum_j a_{ij} = c_i$, the order conditions of the 5th-order weights up
    /// to $\sum b_i c_i^4 = 1/5$, and $\sum_i e_i = 0$ (both weights consistent).
    #[test]
    fn tableau_satisfies_order_conditions() {
        let rows: [&[f64]; 6] = [
            &[A21],
            &[A31, A32],
            &[A41, A42, A43],
            &[A51, A52, A53, A54],
            &[A61, A62, A63, A64, A65],
            &[A71, 0.0, A73, A74, A75, A76],
        ];
        for (i, row) in rows.iter().enumerate() {
            let sum: f64 = row.iter().sum();
            assert!((sum - C[i + 1]).abs() < 1e-14, "row {i}: {sum}");
        }
        let b = [A71, 0.0, A73, A74, A75, A76, 0.0];
        for q in 0..5 {
            let s: f64 = b.iter().zip(&C).map(|(b, c)| b * c.powi(q)).sum();
            assert!((s - 1.0 / (q + 1) as f64).abs() < 1e-14, "q {q}: {s}");
        }
        let e = [E1, 0.0, E3, E4, E5, E6, E7];
        assert!(e.iter().sum::<f64>().abs() < 1e-15);
        // The embedded weights b - e are 4th order: sum (b-e) c^3 = 1/4.
        let s: f64 = (0..7).map(|i| (b[i] - e[i]) * C[i].powi(3)).sum();
        assert!((s - 0.25).abs() < 1e-14);
    }

    struct Logistic;
    impl OdeSystem<1> for Logistic {
        fn rhs(&self, _t: f64, y: &Vector1<f64>) -> Vector1<f64> {
            Vector1::new(y[0] * (1.0 - y[0]))
        }
    }

    /// The continuous extension interpolates the values and the slopes $k_1$, $k_7$ at
    /// both ends of the step.
    #[test]
    fn dense_output_interpolates_values_and_slopes() {
        let (t, h) = (0.3, 0.5);
        let y = Vector1::new(0.2);
        let mut k = [Vector1::zeros(); 7];
        k[0] = Logistic.rhs(t, &y);
        let mut evals = 0;
        let y1 = stages(&Logistic, t, &y, h, &mut k, &mut evals);
        k[6] = Logistic.rhs(t + h, &y1);
        let d = DenseOutput::new(t, t + h, h, &y, &y1, &k);
        assert_eq!(d.eval(t), y);
        assert!((d.eval(t + h) - y1).amax() < 1e-16);
        let eps = 1e-5;
        let slope = |s: f64| (d.eval(s + eps) - d.eval(s - eps)) / (2.0 * eps);
        assert!((slope(t) - k[0]).amax() < 1e-9);
        assert!((slope(t + h) - k[6]).amax() < 1e-9);
        // Exact logistic solution y = 1 / (1 + 4 e^{-(s - t)}) at the midpoint.
        let exact = 1.0 / (1.0 + 4.0 * (-0.5 * h).exp());
        assert!((d.eval(t + 0.5 * h)[0] - exact).abs() < 1e-5);
        assert_eq!(evals, 5);
    }

    /// $y' = m$ with a mode $m = 1$ switched to $2$ by the observer at the event
    /// $y = 1$: $y = t$ up to $t = 1$, then $y = 2t - 1$. Every step is exact (linear
    /// solution) only if the first stage after the event sees the new mode; a reused
    /// (FSAL) stage of the old mode would fail the error test and be rejected.
    #[test]
    fn first_stage_after_an_event_sees_the_mode_set_by_the_observer() {
        use std::cell::Cell;
        struct Switched(Cell<f64>);
        impl OdeSystem<1> for Switched {
            fn rhs(&self, _t: f64, _y: &Vector1<f64>) -> Vector1<f64> {
                Vector1::new(self.0.get())
            }
            fn event_count(&self) -> usize {
                1
            }
            fn events(&self, _t: f64, y: &Vector1<f64>, out: &mut [f64]) {
                out[0] = y[0] - 1.0;
            }
        }
        struct Flip<'a>(&'a Cell<f64>);
        impl Observer<1> for Flip<'_> {
            fn sample(&mut self, _t: f64, _y: &Vector1<f64>) {}
            fn event(&mut self, _t: f64, _k: usize, _y: &Vector1<f64>) {
                self.0.set(2.0);
            }
        }
        let system = Switched(Cell::new(1.0));
        let p = Dopri5Params {
            h0: Some(0.3),
            h_max: 0.3,
            ..Default::default()
        };
        let sol = dopri5(
            &system,
            0.0,
            Vector1::new(0.0),
            3.0,
            &p,
            &mut Flip(&system.0),
        )
        .unwrap();
        assert!((sol.y[0] - 5.0).abs() < 1e-12, "y(3) = {}", sol.y[0]);
        assert_eq!((sol.stats.events, sol.stats.rejected), (1, 0));
    }

    #[test]
    fn default_parameters_are_valid() {
        assert!(Dopri5Params::default().validate().is_ok());
        let p = Dopri5Params {
            fac_max: 1.0,
            ..Dopri5Params::default()
        };
        assert!(matches!(
            p.validate(),
            Err(OdeError::InvalidParameter {
                name: "fac_max",
                ..
            })
        ));
    }
}
