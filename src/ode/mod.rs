//! Integrators of first-order systems $y' = f(t, y)$, $y \in \mathbb{R}^N$ (fixed-size
//! `nalgebra` vectors), shared by the dynamic models (face-gear 6-DOF with 12 states,
//! SDOF backlash with 2, ...), with location of the kinks of $f$ and uniform output
//! for spectra.
//!
//! - [`system`]: the model interface [`OdeSystem`] (right-hand side and switching
//!   functions $g_k(t, y)$), the [`Observer`] of samples and events, [`Recorder`],
//!   [`Stats`], [`Solution`];
//! - [`rk4`](mod@rk4): classical Runge-Kutta of order 4 on a fixed grid;
//! - [`dopri5`](mod@dopri5): Dormand-Prince 5(4), adaptive, with dense output;
//! - [`steady`]: the start of the periodic steady state in a sampled record;
//! - [`events`]: the switching-function bookkeeping of both integrators.
//!
//! ## Classical RK4
//! $k_1 = f(t_n, y_n)$, $k_2 = f(t_n + h/2, y_n + h k_1/2)$,
//! $k_3 = f(t_n + h/2, y_n + h k_2/2)$, $k_4 = f(t_n + h, y_n + h k_3)$,
//! $y_{n+1} = y_n + \frac h6 (k_1 + 2k_2 + 2k_3 + k_4)$ (Hairer, Norsett & Wanner,
//! *Solving Ordinary Differential Equations I*, 2nd ed., 1993, sec. II.1, Table 1.2,
//! left). Global error $O(h^4)$; on $y' = \lambda y$ one step multiplies by
//! $R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24$, $z = h\lambda$.
//!
//! ## Dormand-Prince 5(4)
//! Seven stages $k_i = f(t_n + c_i h, y_n + h\sum_{j<i} a_{ij} k_j)$ with the
//! coefficients of Dormand & Prince (1980) (Hairer I, sec. II.5, Table 5.2); the
//! solution is continued with the 5th-order weights $b_i = a_{7i}$, so that
//! $k_7 = f(t_{n+1}, y_{n+1})$ is the next step's $k_1$ (FSAL: 6 evaluations per
//! step). The embedded 4th-order result gives the error estimate
//! $e = h\sum_i (b_i - \hat b_i) k_i$.
//!
//! **Step-size control** (Hairer I, sec. II.4, eqs. (4.10)-(4.13)):
//! $err = \sqrt{\frac1N\sum_i (e_i / sc_i)^2}$ with
//! $sc_i = atol + rtol\max(|y_{n,i}|, |y_{n+1,i}|)$; the step is accepted when
//! $err \le 1$, and the next (or retried) step is
//! $h_{new} = h\,\min(fac_{max}, \max(fac_{min}, 0.9\, err^{-1/5}))$ with
//! $fac_{min} = 0.2$, $fac_{max} = 10$ ($fac_{max} = 1$ right after a rejection). The
//! starting step, when not given, is the algorithm of sec. II.4 ("Starting step
//! size"). Tolerance proportionality: the global error is roughly proportional to
//! $rtol$.
//!
//! **Dense output** (Hairer I, sec. II.6, the continuous extension of order 4 of the
//! code DOPRI5, after Shampine 1986): for $t = t_n + \theta h$,
//! $u(\theta) = r_1 + \theta(r_2 + (1-\theta)(r_3 + \theta(r_4 + (1-\theta) r_5)))$,
//! $r_1 = y_n$, $r_2 = y_{n+1} - y_n$, $r_3 = h k_1 - r_2$, $r_4 = r_2 - h k_7 - r_3$,
//! $r_5 = h\sum_i d_i k_i$ with $d_1 = -12715105075/11282082432$,
//! $d_3 = 87487479700/32700410799$, $d_4 = -10690763975/1880347072$,
//! $d_5 = 701980252875/199316789632$, $d_6 = -1453857185/822651844$,
//! $d_7 = 69997945/29380423$. It interpolates $y_n$, $y_{n+1}$ and $f$ at both ends;
//! its local error is $O(h^5)$ inside the step (order 4). It gives the uniform
//! output grid $t_0 + i\,\Delta t_{out}$ (for FFT) and the first estimate of event
//! times.
//!
//! ## Events (kinks of the right-hand side)
//! Methods of order $p$ lose their order on a step across a discontinuity of $f$ or
//! of its derivatives (Hairer I, sec. II.6, "Discontinuous solutions"; Shampine &
//! Thompson, "Event location for ordinary differential equations", Comput. Math.
//! Appl. 39 (2000) 43-54). The integrators therefore check the signs of the switching
//! functions $g_k(t, y)$ at the end of every (accepted) step; on a change they locate
//! the earliest root $t^*$ by Brent's method ([`crate::math::brent`]), to
//! [`events::EVENT_RTOL`] $= 10^{-15}$ relative in $t$ (floored at the root finder's
//! $10^{-13}$), end the step at $t^*$, report the event and restart there:
//! - RK4 solves $g_k(\Phi_{t - t_n}(y_n)) = 0$, $\Phi_s$ the RK4 step of length $s$
//!   with every stage on the law of the region the step starts in
//!   ([`OdeSystem::rhs_in`], continued past the surface), so the located state is
//!   exactly the method's on one smooth law, and then steps on to the next point of
//!   its regular grid;
//! - DOPRI5 first solves $g_k(u(t)) = 0$ on the dense output $u$ of the step across
//!   the kink, then (by default, [`Dopri5Params::refine_events`]) the same equation
//!   on the method's own step $\Phi_{t - t_n}(y_n)$ in a bracket around that root:
//!   the dense output of a step across the kink carries the step's loss of order,
//!   the step ending at the root does not.
//!
//! Both integrators report an event to the observer before they evaluate
//! $f(t^*, y^*)$ for the next step (DOPRI5 does not reuse its FSAL stage there), so a
//! model may carry a mode that its observer switches at the event, e.g. the region
//! of a piecewise Jacobian in a variational equation: every stage of the step ending
//! at $t^*$ sees the old mode, every stage after it the new one.
//!
//! An even number of sign changes inside one step is not seen (choose `h_max` below
//! the shortest interval between kinks); sliding modes on a surface are not
//! supported ([`OdeError::TooManyEvents`]).
//!
//! ## Allocation
//! Nothing is allocated per step: the states and stages are fixed-size vectors on the
//! stack; the switching-function buffers (length `event_count()`) are allocated once
//! per integration; the observer decides what it stores.
//!
//! ## Steady state
//! [`periodic_steady_state`] finds the first sample after which a uniformly sampled
//! record repeats with a period of $P$ samples,
//! $\max_c |y_c(t + P) - y_c(t)| \le rtol \cdot range_c$, so that the transient can be
//! discarded before spectra or averages.

pub mod dopri5;
pub mod error;
pub mod events;
pub mod rk4;
pub mod steady;
pub mod system;

pub use dopri5::{DenseOutput, Dopri5Params, dopri5};
pub use error::OdeError;
pub use events::EVENT_RTOL;
pub use rk4::rk4;
pub use steady::{SteadyState, periodic_steady_state, periodic_steady_state_scalar};
pub use system::{EventRecord, Observer, OdeSystem, Recorder, Solution, Stats};
