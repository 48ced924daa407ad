//! What the integrators need from a model ([`OdeSystem`]) and give back to the caller
//! ([`Observer`], [`Recorder`], [`Stats`], [`Solution`]).

use nalgebra::SVector;

/// A first-order system $y' = f(t, y)$ with $N$ states and optional switching functions.
///
/// The switching functions $g_k(t, y)$, $k = 0, \dots,$ [`event_count`](Self::event_count)
/// $- 1$, mark the kinks (or jumps) of the right-hand side, e.g. $g = x - b$ and
/// $g = x + b$ for a backlash $|x| = b$. The integrators never accept a step across a
/// sign change of any $g_k$: they locate the root, end the step there, report the
/// event and restart.
pub trait OdeSystem<const N: usize> {
    /// The right-hand side $f(t, y)$.
    fn rhs(&self, t: f64, y: &SVector<f64, N>) -> SVector<f64, N>;

    /// Number of switching functions (the length of the `out` slice of
    /// [`events`](Self::events)). Must not change during an integration.
    fn event_count(&self) -> usize {
        0
    }

    /// Writes $g_k(t, y)$ into `out[k]` for every `k < event_count()`.
    fn events(&self, _t: f64, _y: &SVector<f64, N>, _out: &mut [f64]) {}

    /// The right-hand side of the region that `side` names (`side[k]` the sign of
    /// $g_k$ on the trajectory's side of surface $k$, 0 while on it). A piecewise-smooth
    /// system returns the law of that region continued past its boundary, so that no
    /// stage of a step samples the other law: the step is smooth up to the located
    /// event, where the side flips (event-driven integration; Hairer, Norsett & Wanner,
    /// *Solving ODEs I*, 2nd ed., sec. II.6, "discontinuous equations"). By default
    /// the sides are ignored: [`rhs`](Self::rhs).
    fn rhs_in(&self, t: f64, y: &SVector<f64, N>, side: &[f64]) -> SVector<f64, N> {
        let _ = side;
        self.rhs(t, y)
    }
}

/// Receives the output of an integration.
pub trait Observer<const N: usize> {
    /// A sample of the solution: every grid point of [`rk4`](fn@super::rk4), the output
    /// grid of [`dopri5`](fn@super::dopri5) (or its step ends when no grid is asked for).
    fn sample(&mut self, t: f64, y: &SVector<f64, N>);

    /// Switching function `k` changed sign at `t`, where the state is `y`.
    fn event(&mut self, _t: f64, _k: usize, _y: &SVector<f64, N>) {}

    /// An accepted [`dopri5`](fn@super::dopri5) step with its continuous extension (for
    /// observers that want values at their own times).
    fn accepted_step(&mut self, _dense: &super::DenseOutput<N>) {}
}

/// Discards everything (when only the final state matters).
impl<const N: usize> Observer<N> for () {
    fn sample(&mut self, _t: f64, _y: &SVector<f64, N>) {}
}

/// A borrowed observer observes (so that one can be lent to a wrapping observer).
impl<O: Observer<N> + ?Sized, const N: usize> Observer<N> for &mut O {
    fn sample(&mut self, t: f64, y: &SVector<f64, N>) {
        (**self).sample(t, y);
    }
    fn event(&mut self, t: f64, k: usize, y: &SVector<f64, N>) {
        (**self).event(t, k, y);
    }
    fn accepted_step(&mut self, dense: &super::DenseOutput<N>) {
        (**self).accepted_step(dense);
    }
}

/// One located event.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EventRecord<const N: usize> {
    pub t: f64,
    /// Index of the switching function.
    pub k: usize,
    pub y: SVector<f64, N>,
}

/// An [`Observer`] that stores the samples and the events.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Recorder<const N: usize> {
    pub t: Vec<f64>,
    pub y: Vec<SVector<f64, N>>,
    pub events: Vec<EventRecord<N>>,
}

impl<const N: usize> Recorder<N> {
    pub fn new() -> Self {
        Self {
            t: Vec::new(),
            y: Vec::new(),
            events: Vec::new(),
        }
    }

    /// Pre-sized for `samples` samples (no reallocation while recording that many).
    pub fn with_capacity(samples: usize) -> Self {
        Self {
            t: Vec::with_capacity(samples),
            y: Vec::with_capacity(samples),
            events: Vec::new(),
        }
    }

    /// Component `i` of every sample.
    pub fn component(&self, i: usize) -> Vec<f64> {
        self.y.iter().map(|y| y[i]).collect()
    }
}

impl<const N: usize> Observer<N> for Recorder<N> {
    fn sample(&mut self, t: f64, y: &SVector<f64, N>) {
        self.t.push(t);
        self.y.push(*y);
    }

    fn event(&mut self, t: f64, k: usize, y: &SVector<f64, N>) {
        self.events.push(EventRecord { t, k, y: *y });
    }
}

/// Work counters of an integration.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Stats {
    /// Steps taken (a step ended at an event counts once; the trial step across the
    /// event that it replaces does not count).
    pub accepted: usize,
    /// Steps rejected by the error test (adaptive methods only).
    pub rejected: usize,
    /// Evaluations of the right-hand side, including those of event location.
    pub rhs_evals: usize,
    /// Events located.
    pub events: usize,
}

/// The state at the end of an integration and the work done.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Solution<const N: usize> {
    /// Final time (`t_end`).
    pub t: f64,
    /// Final state.
    pub y: SVector<f64, N>,
    pub stats: Stats,
}
