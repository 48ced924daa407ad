//! The classical fixed-step Runge-Kutta method of order 4 on a uniform grid, with
//! event location exact with respect to the method.

use super::events::{EventState, g_k, location_tol};
use super::{Observer, OdeError, OdeSystem, Solution, Stats};
use crate::math::brent;
use nalgebra::SVector;

/// Cap on the events inside one grid interval (a sliding mode would never end).
pub const MAX_EVENTS_PER_STEP: usize = 1000;

/// One classical RK4 step of length `h` from $(t, y)$ with $k_1 = f(t, y)$ given
/// (3 new evaluations of $f$), every stage in the region of `side`
/// ([`OdeSystem::rhs_in`]).
fn step<S: OdeSystem<N> + ?Sized, const N: usize>(
    system: &S,
    t: f64,
    y: &SVector<f64, N>,
    k1: &SVector<f64, N>,
    h: f64,
    side: &[f64],
    evals: &mut usize,
) -> SVector<f64, N> {
    let half = 0.5 * h;
    let k2 = system.rhs_in(t + half, &(y + k1 * half), side);
    let k3 = system.rhs_in(t + half, &(y + k2 * half), side);
    let k4 = system.rhs_in(t + h, &(y + k3 * h), side);
    *evals += 3;
    y + (k1 + (k2 + k3) * 2.0 + k4) * (h / 6.0)
}

fn finite<const N: usize>(y: &SVector<f64, N>) -> bool {
    y.iter().all(|v| v.is_finite())
}

/// Integrates $y' = f(t, y)$ from $(t_0, y_0)$ to `t_end` with the classical RK4 method
/// on the grid $t_i = t_0 + i h$ (the last interval ends exactly at `t_end`; it is
/// shorter than `h` unless `t_end - t0` is a multiple of `h`, to $10^{-9} h$).
///
/// The observer receives $(t_0, y_0)$ and every grid point. When a step changes the
/// sign of a switching function, the event time $t^*$ is the root of
/// $g_k(\Phi_{t - t_n}(y_n))$ on $[t_n, t_{n+1}]$ by Brent's method, $\Phi_s$ being the
/// RK4 step of length $s$ (so the located point is exactly what the method gives);
/// the step is ended at $t^*$, the event reported, and the integration continues
/// from $t^*$ to the next grid point. Every stage evaluates the law of the region the
/// step starts in ([`OdeSystem::rhs_in`] with the current sides), continued past the
/// surface while the event is located, so no stage straddles a discontinuity of a
/// piecewise-smooth system.
pub fn rk4<S, O, const N: usize>(
    system: &S,
    t0: f64,
    y0: SVector<f64, N>,
    t_end: f64,
    h: f64,
    observer: &mut O,
) -> Result<Solution<N>, OdeError>
where
    S: OdeSystem<N> + ?Sized,
    O: Observer<N> + ?Sized,
{
    super::error::check_interval(t0, t_end)?;
    if !h.is_finite() || h <= 0.0 {
        return Err(OdeError::InvalidParameter {
            name: "h",
            value: h,
        });
    }
    if !finite(&y0) {
        return Err(OdeError::NonFinite { t: t0 });
    }
    let mut events = EventState::new(system, t0, &y0)?;
    let mut stats = Stats::default();
    let (mut t, mut y) = (t0, y0);
    let mut k1 = system.rhs_in(t, &y, &events.side);
    stats.rhs_evals += 1;
    if !finite(&k1) {
        return Err(OdeError::NonFinite { t });
    }
    observer.sample(t, &y);

    let span = t_end - t0;
    let n = if span > 0.0 {
        (span / h - 1e-9).ceil().max(1.0) as usize
    } else {
        0
    };
    for i in 1..=n {
        let t_grid = if i == n { t_end } else { t0 + i as f64 * h };
        let mut count = 0;
        loop {
            let y1 = step(
                system,
                t,
                &y,
                &k1,
                t_grid - t,
                &events.side,
                &mut stats.rhs_evals,
            );
            if !finite(&y1) {
                return Err(OdeError::NonFinite { t: t_grid });
            }
            let located = if events.detect(system, t_grid, &y1)? {
                locate(system, &mut events, t, &y, &k1, t_grid, &y1, &mut stats)?
            } else {
                None
            };
            match located {
                Some((t_star, y_star, k)) => {
                    stats.events += events.fire(system, observer, k, t_star, &y_star)?;
                    t = t_star;
                    y = y_star;
                }
                None => {
                    events.accept();
                    t = t_grid;
                    y = y1;
                }
            }
            stats.accepted += 1;
            k1 = system.rhs_in(t, &y, &events.side);
            stats.rhs_evals += 1;
            if !finite(&k1) {
                return Err(OdeError::NonFinite { t });
            }
            if t >= t_grid {
                break;
            }
            count += 1;
            if count > MAX_EVENTS_PER_STEP {
                return Err(OdeError::TooManyEvents { t, count });
            }
        }
        observer.sample(t, &y);
    }
    Ok(Solution { t, y, stats })
}

/// Earliest event of the crossing step $[t_a, t_b]$: its time, the state there and
/// the index of the switching function.
#[allow(clippy::too_many_arguments)]
fn locate<S: OdeSystem<N> + ?Sized, const N: usize>(
    system: &S,
    events: &mut EventState,
    t_a: f64,
    y_a: &SVector<f64, N>,
    k1: &SVector<f64, N>,
    t_b: f64,
    y_b: &SVector<f64, N>,
    stats: &mut Stats,
) -> Result<Option<(f64, SVector<f64, N>, usize)>, OdeError> {
    let tol = location_tol(t_a, t_b);
    let evals = &mut stats.rhs_evals;
    // The partial steps continue the law of the step's region past the surface.
    let side = &events.side;
    let state_at = |tt: f64, evals: &mut usize| {
        if tt <= t_a {
            *y_a
        } else if tt >= t_b {
            *y_b
        } else {
            step(system, t_a, y_a, k1, tt - t_a, side, evals)
        }
    };
    let mut best: Option<(f64, usize)> = None;
    for k in 0..events.side.len() {
        if !events.crossed(k) {
            continue;
        }
        let (ga, gb) = (events.g_start[k], events.g_end[k]);
        let scratch = &mut events.scratch;
        let root = brent(
            "ode::rk4 event",
            |tt| {
                if tt <= t_a {
                    ga
                } else if tt >= t_b {
                    gb
                } else {
                    let yy = state_at(tt, evals);
                    g_k(system, tt, &yy, scratch, k)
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
    let Some((mut t_star, k)) = best else {
        return Ok(None);
    };
    // Brent returns one end of its last bracket: make sure the state is on the new
    // side of the surface (or on it), so the side bookkeeping stays consistent.
    let old_side = events.side[k];
    let mut y_star = state_at(t_star, evals);
    let mut nudge = tol;
    for _ in 0..4 {
        let g = g_k(system, t_star, &y_star, &mut events.scratch, k);
        if g * old_side <= 0.0 || t_star >= t_b {
            break;
        }
        t_star = (t_star + nudge).min(t_b);
        y_star = state_at(t_star, evals);
        nudge *= 2.0;
    }
    Ok(Some((t_star, y_star, k)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector1;

    struct Cubic;
    impl OdeSystem<1> for Cubic {
        fn rhs(&self, t: f64, _y: &Vector1<f64>) -> Vector1<f64> {
            Vector1::new(4.0 * t * t * t - 3.0 * t * t + 1.0)
        }
    }

    /// On $y' = p(t)$ RK4 is Simpson's rule: exact for cubics, $y = t^4 - t^3 + t$.
    #[test]
    fn exact_for_cubic_quadrature() {
        let sol = rk4(&Cubic, 0.0, Vector1::new(0.0), 2.0, 0.5, &mut ()).unwrap();
        assert!((sol.y[0] - (16.0 - 8.0 + 2.0)).abs() < 1e-13);
        assert_eq!(sol.stats.accepted, 4);
    }

    /// A span that is not a multiple of `h` ends with a shorter step at `t_end`.
    #[test]
    fn last_step_ends_at_t_end() {
        let mut t_last = 0.0;
        struct Last<'a>(&'a mut f64);
        impl Observer<1> for Last<'_> {
            fn sample(&mut self, t: f64, _y: &Vector1<f64>) {
                *self.0 = t;
            }
        }
        let sol = rk4(
            &Cubic,
            0.0,
            Vector1::new(0.0),
            1.25,
            0.5,
            &mut Last(&mut t_last),
        )
        .unwrap();
        assert_eq!(t_last, 1.25);
        assert_eq!(sol.stats.accepted, 3);
        let exact = 1.25f64.powi(4) - 1.25f64.powi(3) + 1.25;
        assert!((sol.y[0] - exact).abs() < 1e-13);
    }
}
