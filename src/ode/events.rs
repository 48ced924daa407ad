//! Bookkeeping of the switching functions shared by the integrators: the side of each
//! switching surface the trajectory is on, sign-change detection at the end of a trial
//! step, and the hand-over at a located event.
//!
//! Invariant: `side[k]` is the sign ($\pm 1$, or 0 while $g_k$ has only been zero) of
//! the region the trajectory is in. A trial step *crosses* surface $k$ when
//! $g_k(t_{n+1}) \cdot \mathrm{side}_k < 0$ while $g_k(t_n)$ is on that side (or zero).
//! At an event the side is flipped, so the root itself, where the located $g_k$ is
//! zero to rounding, is never found twice.

use super::{Observer, OdeError, OdeSystem};
use nalgebra::SVector;

/// Events are located to this relative accuracy in $t$ (of $\max(|t|, h)$); the
/// absolute floor is [`crate::math::tolerance::ROOT_TOL`] of the root finder
/// ($10^{-13}$, which governs beyond 0.1 s). It was $10^{-12}$: 3e-12 s late in a
/// face-gear record, where the mesh damping force jumps by $c_m\dot\delta$ at a
/// backlash surface, that error kicked the Lyapunov neighbour by half its distance at
/// every event and made a period-2 motion look chaotic (`tests/dynamics_chaos_check.rs`).
pub const EVENT_RTOL: f64 = 1e-15;

/// Sign of `g`: +1, -1, or 0 for zero.
pub(crate) fn sign(g: f64) -> f64 {
    if g > 0.0 {
        1.0
    } else if g < 0.0 {
        -1.0
    } else {
        0.0
    }
}

pub(crate) struct EventState {
    pub side: Vec<f64>,
    /// $g$ at the start of the current step.
    pub g_start: Vec<f64>,
    /// $g$ at the end of the last trial step.
    pub g_end: Vec<f64>,
    /// Work space for location.
    pub scratch: Vec<f64>,
}

impl EventState {
    /// Allocates the buffers once per integration and evaluates $g$ at $(t_0, y_0)$.
    pub fn new<S: OdeSystem<N> + ?Sized, const N: usize>(
        system: &S,
        t0: f64,
        y0: &SVector<f64, N>,
    ) -> Result<Self, OdeError> {
        let n = system.event_count();
        let mut state = Self {
            side: vec![0.0; n],
            g_start: vec![0.0; n],
            g_end: vec![0.0; n],
            scratch: vec![0.0; n],
        };
        if n > 0 {
            system.events(t0, y0, &mut state.g_start);
            if state.g_start.iter().any(|g| !g.is_finite()) {
                return Err(OdeError::NonFinite { t: t0 });
            }
            for (s, g) in state.side.iter_mut().zip(&state.g_start) {
                *s = sign(*g);
            }
        }
        Ok(state)
    }

    /// Evaluates $g$ at the end $(t, y)$ of a trial step; true if a surface is crossed.
    pub fn detect<S: OdeSystem<N> + ?Sized, const N: usize>(
        &mut self,
        system: &S,
        t: f64,
        y: &SVector<f64, N>,
    ) -> Result<bool, OdeError> {
        if self.side.is_empty() {
            return Ok(false);
        }
        system.events(t, y, &mut self.g_end);
        if self.g_end.iter().any(|g| !g.is_finite()) {
            return Err(OdeError::NonFinite { t });
        }
        Ok((0..self.side.len()).any(|k| self.crossed(k)))
    }

    /// Surface `k` is crossed by the last trial step.
    pub fn crossed(&self, k: usize) -> bool {
        let s = self.side[k];
        s != 0.0 && self.g_end[k] * s < 0.0 && self.g_start[k] * s >= 0.0
    }

    /// The trial step is taken without event: its end becomes the next start.
    pub fn accept(&mut self) {
        for k in 0..self.side.len() {
            self.g_start[k] = self.g_end[k];
            let s = sign(self.g_end[k]);
            if s != 0.0 {
                self.side[k] = s;
            }
        }
    }

    /// The step has been ended at the located root $t^*$ of surface `primary`:
    /// reports the event of `primary`, and of every other surface crossed by the trial
    /// step whose $g$ at $(t^*, y^*)$ is already on the new side (or zero), to the
    /// observer, flips their sides and returns how many there were.
    pub fn fire<S: OdeSystem<N> + ?Sized, O: Observer<N> + ?Sized, const N: usize>(
        &mut self,
        system: &S,
        observer: &mut O,
        primary: usize,
        t: f64,
        y: &SVector<f64, N>,
    ) -> Result<usize, OdeError> {
        system.events(t, y, &mut self.scratch);
        if self.scratch.iter().any(|g| !g.is_finite()) {
            return Err(OdeError::NonFinite { t });
        }
        let mut fired = 0;
        for k in 0..self.side.len() {
            let s = self.side[k];
            let g = self.scratch[k];
            if k == primary || (self.crossed(k) && g * s <= 0.0) {
                self.side[k] = -s;
                observer.event(t, k, y);
                fired += 1;
            } else if s == 0.0 {
                self.side[k] = sign(g);
            }
        }
        self.g_start.copy_from_slice(&self.scratch);
        Ok(fired)
    }
}

/// $g_k(t, y)$ through the work space.
pub(crate) fn g_k<S: OdeSystem<N> + ?Sized, const N: usize>(
    system: &S,
    t: f64,
    y: &SVector<f64, N>,
    scratch: &mut [f64],
    k: usize,
) -> f64 {
    system.events(t, y, scratch);
    scratch[k]
}

/// Location tolerance in $t$ for a step $[t_a, t_b]$.
pub(crate) fn location_tol(t_a: f64, t_b: f64) -> f64 {
    EVENT_RTOL * t_b.abs().max(t_a.abs()).max(t_b - t_a)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector1;

    struct Line;
    impl OdeSystem<1> for Line {
        fn rhs(&self, _t: f64, _y: &Vector1<f64>) -> Vector1<f64> {
            Vector1::new(-1.0)
        }
        fn event_count(&self) -> usize {
            2
        }
        fn events(&self, _t: f64, y: &Vector1<f64>, out: &mut [f64]) {
            out[0] = y[0];
            out[1] = y[0] - 5.0;
        }
    }

    #[test]
    fn sign_of_zero_is_zero() {
        assert_eq!(sign(0.0), 0.0);
        assert_eq!(sign(-0.0), 0.0);
        assert_eq!(sign(2.0), 1.0);
        assert_eq!(sign(-1e-300), -1.0);
    }

    #[test]
    fn crossing_detected_once_and_sides_flip() {
        let mut s = EventState::new(&Line, 0.0, &Vector1::new(1.0)).unwrap();
        assert_eq!(s.side, vec![1.0, -1.0]);
        assert!(!s.detect(&Line, 0.5, &Vector1::new(0.5)).unwrap());
        s.accept();
        assert!(s.detect(&Line, 1.5, &Vector1::new(-0.5)).unwrap());
        assert!(s.crossed(0) && !s.crossed(1));
        let mut n = 0;
        struct Count<'a>(&'a mut usize);
        impl Observer<1> for Count<'_> {
            fn sample(&mut self, _t: f64, _y: &Vector1<f64>) {}
            fn event(&mut self, _t: f64, k: usize, _y: &Vector1<f64>) {
                assert_eq!(k, 0);
                *self.0 += 1;
            }
        }
        // The located point sits on the surface (g = +1e-17, rounding): still fired once.
        let fired = s
            .fire(&Line, &mut Count(&mut n), 0, 1.0, &Vector1::new(1e-17))
            .unwrap();
        assert_eq!((fired, n), (1, 1));
        assert_eq!(s.side[0], -1.0);
        // Continuing below the surface: no second event.
        assert!(!s.detect(&Line, 1.5, &Vector1::new(-0.5)).unwrap());
    }
}
