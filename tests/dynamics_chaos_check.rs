//! Issue 30 item 7: the motion class of the 6-DOF face-gear model at light torque,
//! checked by a second integrator written here.
//!
//! `facegear dynamics --torque-nm 5,20` on the embedded default pair classed both
//! light torques as chaotic, with largest Lyapunov exponents (LLE) of +2600/s and
//! +2800/s, from [`facegear::dynamics::motion::analyse_motion`]. This test builds the
//! model exactly as the torque sweep with the ISO source does (`run_tca` with the
//! default options, then `face_gear_dynamics(drive, &tca, None, Some(t))`), runs
//! `analyse_motion` with the `dynamics` command's default options, and computes the
//! LLE and the class again with its own integrator, which uses only the model's public
//! data (`params`, `stiffness.at(t)`, `uste.value_and_rate(t)`), not the library's
//! right-hand side, RK4, event location or Lyapunov code.
//!
//! What it found: at 20 N m the motion is period-2 with two backlash events a mesh
//! period and an LLE of -37.7/s (the decay of the slowest free mode, as at 200 N m);
//! at 5 N m it is chaotic with +976/s. The library's +2800/s at 20 N m (and its
//! 2600/s at 5 N m) came from its event handling: RK4 stages that straddled a
//! backlash surface sampled the other law, and events located to 1e-12 of $t$ (3e-12
//! s late in the record) kicked the neighbour trajectory by about half its distance
//! $d_0$ at every event (the mesh damping force jumps by $c_m\dot\delta$ there); the
//! estimate moved from 2831/s to 3128/s and 1016/s as the steps a mesh period went
//! from 200 to 800 and 3200. With every stage on the law of the step's region
//! ([`facegear::ode::OdeSystem::rhs_in`]) and events located to 1e-13 s, the two
//! integrators agree: same class, LLE within 0.2 % at both torques.
//!
//! The tests assert the same class and the two LLEs within 10 % at 5 N m (chaotic:
//! LLE well above the library's threshold $\lambda_{tol} = 20/(M T_1)$) and at 20 N m
//! (period-2, regular), and, at the pair's own torque (200 N m, new flanks), that
//! both find the motion regular with the same period and the same section points.
//!
//! ## Equations integrated (seed 002, Wang & Zhao JVE 2020 for the face-gear form)
//! $q = (x_p, z_p, \theta_p, x_g, z_g, \theta_g)$, state $y = (q, \dot q)$:
//! $$M\ddot q + C_s\dot q + K_s q = T - F v,$$
//! $M$, $C_s$, $K_s$ diagonal (`params.mass`, `support_damping`, `support_stiffness`),
//! $v$ the coupling vector, $T$ the torques, and with the mesh deflection
//! $\delta = v\cdot q - e(t)$, $\dot\delta = v\cdot\dot q - \dot e(t)$ ($e$ the USTE),
//! $$F = k(t)\,f(\delta) + c_m\dot\delta \text{ for } |\delta| > b,\qquad F = 0
//! \text{ for } |\delta| \le b,$$
//! $f(\delta) = \delta - b$ on the drive side, $\delta + b$ on the back side.
//!
//! ## The integrator
//! Classical RK4 at a fixed step, 300 steps a mesh period (the library takes 200).
//! The state carries its contact mode (drive side, backlash, back side), and every
//! step, including its four stages, uses the smooth force law of that mode alone
//! (its analytic continuation past the boundary), so no stage ever samples the
//! kink. When a step ends outside the mode's region ($\delta - b$, $b - \delta$,
//! $\delta + b$ or $-\delta - b$ negative), the crossing is located by a safeguarded
//! secant (Illinois, bisection when it stalls) on the margin $g(s)$ of the partial
//! RK4 step of length $s$ from the step's start, to a few ulps of $t$; the
//! integration restarts there, on the new side, in the new mode, and goes on to the
//! next grid point. The library continues the law of the step's region in the same
//! way ([`facegear::ode::rk4`]) and finds the crossing by Brent's method on the
//! partial RK4 step to $10^{-13}$ s.
//!
//! ## Largest Lyapunov exponent (Benettin et al., Meccanica 15 (1980) 9-30)
//! Two trajectories from the static equilibrium at $k_0$ in contact on the drive side
//! (solved here), the second displaced by $d_0 = 10^{-8} b$ along the sum of the
//! twelve unit vectors of the reduced coordinates below (the library: $10^{-9}$ of
//! the static deflection, along $x_p$). At every mesh-period end
//! $t_k = k T_m$ the separation $d_k$ is measured, $\ln(d_k/d_0)$ added after the
//! transient (36 revolutions), and the second trajectory put back at distance $d_0$
//! along the separation (in the transient too, so that it turns into the most
//! expanding direction); $\lambda_1 = \sum_k \ln(d_k/d_0)/(K T_m)$ over the $K =
//! z_1 M$ recorded mesh periods ($M = 64$ revolutions).
//!
//! The common rotation of both gears, $u = (0, 0, r_g, 0, 0, r_p)$ ($v\cdot u = 0$,
//! $T\cdot u = 0$, no support on the rotations), is a free rigid-body mode,
//! $\frac{d^2}{dt^2}(u^T M q) = 0$: a separation along it neither grows nor decays.
//! Where the other directions decay (regular motion), the renormalisation would
//! amplify whatever rounding puts along $u$ by $e^{|\lambda| T_m}$ every mesh period
//! until it dominates and the estimate tends to 0 instead of the slowest decay; it
//! would also add a linear drift of the separation. So, as in
//! `facegear::dynamics::motion`, the separation (positions and velocities) is taken
//! less its $M$-orthogonal projection on $u$. The norm is the Euclidean one of the
//! reduced state in millimetres: translations as they are, rotations times their
//! moment arms $|v_3|$, $|v_6|$, velocities over $\omega_m$.
//!
//! ## Class
//! As documented in `facegear::dynamics::motion`: the section is the reduced state
//! once a pinion revolution; with $\varepsilon = 10^{-4}$ of the orbit's extent
//! (largest range of a coordinate over the recorded mesh-period ends) the motion is
//! period-$n$ for the least $n \le 16$ with every point recurring within
//! $\varepsilon$ after $n$ revolutions; else chaotic when $\lambda_1 > \lambda_{tol}$;
//! else unsettled when the recurrence residual of the second half of the record is
//! under half the first half's, quasi-periodic otherwise.

use facegear::analysis::FaceGearAnalysis;
use facegear::dynamics::FaceGearDynamics;
use facegear::dynamics::build::{face_gear_dynamics, frequencies};
use facegear::dynamics::motion::{MotionAnalysis, MotionOptions, analyse_motion};
use facegear::dynamics::poincare::Motion;
use facegear::geometry::FaceGearDrive;
use facegear::tca::path::TcaResult;
use facegear::tca::{TcaOptions, run_tca};
use nalgebra::{SMatrix, SVector};
use std::f64::consts::TAU;
use std::sync::OnceLock;
use std::time::Instant;

pub type State = SVector<f64, 12>;

/// Steps a mesh period of the integrator here (the library's default is 200).
const STEPS_PER_MESH: usize = 300;
/// Initial separation relative to the half backlash.
const D0_OVER_B: f64 = 1e-8;
/// Largest period looked for and the point tolerance, as the library's defaults.
const MAX_PERIOD: usize = 16;
const RELATIVE: f64 = 1e-4;
/// Crossings located inside one grid interval before the run is declared stuck.
const MAX_EVENTS_PER_STEP: usize = 64;

/// The contact mode: which force law acts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// $\delta > b$: $F = k(\delta - b) + c_m\dot\delta$.
    Drive,
    /// $|\delta| \le b$: $F = 0$.
    Free,
    /// $\delta < -b$: $F = k(\delta + b) + c_m\dot\delta$.
    Back,
}

/// The two surfaces $\delta = b$ and $\delta = -b$.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Surface {
    Upper,
    Lower,
}

/// The equations of motion from the model's public data.
pub struct Eom<'a> {
    model: &'a FaceGearDynamics,
    mass: [f64; 6],
    ks: [f64; 6],
    cs: [f64; 6],
    v: [f64; 6],
    torque: [f64; 6],
    b: f64,
    cm: f64,
}

impl<'a> Eom<'a> {
    pub fn new(model: &'a FaceGearDynamics) -> Self {
        let p = &model.params;
        Self {
            model,
            mass: p.mass,
            ks: p.support_stiffness,
            cs: p.support_damping,
            v: p.coupling,
            torque: p.torque,
            b: p.backlash_half,
            cm: p.mesh_damping,
        }
    }

    /// $(\delta, \dot\delta)$.
    pub fn deflection(&self, t: f64, y: &State) -> (f64, f64) {
        let (e, de) = self.model.uste.value_and_rate(t);
        let (mut d, mut dd) = (-e, -de);
        for i in 0..6 {
            d += self.v[i] * y[i];
            dd += self.v[i] * y[6 + i];
        }
        (d, dd)
    }

    /// The mesh force of `mode`'s law (continued past its region).
    fn force(&self, mode: Mode, t: f64, y: &State) -> f64 {
        let shift = match mode {
            Mode::Free => return 0.0,
            Mode::Drive => -self.b,
            Mode::Back => self.b,
        };
        let (d, dd) = self.deflection(t, y);
        self.model.stiffness.at(t) * (d + shift) + self.cm * dd
    }

    fn rhs(&self, mode: Mode, t: f64, y: &State) -> State {
        let f = self.force(mode, t, y);
        let mut out = State::zeros();
        for i in 0..6 {
            out[i] = y[6 + i];
            out[6 + i] =
                (self.torque[i] - self.ks[i] * y[i] - self.cs[i] * y[6 + i] - f * self.v[i])
                    / self.mass[i];
        }
        out
    }

    /// One classical RK4 step of length `h` in `mode`.
    fn step(&self, mode: Mode, t: f64, y: &State, h: f64) -> State {
        let k1 = self.rhs(mode, t, y);
        let k2 = self.rhs(mode, t + 0.5 * h, &(y + k1 * (0.5 * h)));
        let k3 = self.rhs(mode, t + 0.5 * h, &(y + k2 * (0.5 * h)));
        let k4 = self.rhs(mode, t + h, &(y + k3 * h));
        y + (k1 + (k2 + k3) * 2.0 + k4) * (h / 6.0)
    }

    /// The margin of `mode`'s region at `surface`: positive inside, negative outside.
    fn margin(&self, mode: Mode, surface: Surface, t: f64, y: &State) -> f64 {
        let (d, _) = self.deflection(t, y);
        match (mode, surface) {
            (Mode::Drive, _) => d - self.b,
            (Mode::Back, _) => -d - self.b,
            (Mode::Free, Surface::Upper) => self.b - d,
            (Mode::Free, Surface::Lower) => d + self.b,
        }
    }

    /// The surface through which a state at `(t, y)` has left `mode`'s region, and
    /// the mode it enters, if it has.
    fn exit(&self, mode: Mode, t: f64, y: &State) -> Option<(Surface, Mode)> {
        let (d, _) = self.deflection(t, y);
        match mode {
            Mode::Drive => (d - self.b < 0.0).then_some((Surface::Upper, Mode::Free)),
            Mode::Back => (-d - self.b < 0.0).then_some((Surface::Lower, Mode::Free)),
            Mode::Free if self.b - d < 0.0 => Some((Surface::Upper, Mode::Drive)),
            Mode::Free if d + self.b < 0.0 => Some((Surface::Lower, Mode::Back)),
            Mode::Free => None,
        }
    }

    /// The mode of a state that has none yet (the perturbed trajectory after a
    /// renormalisation): its region, `hint` on a surface.
    fn mode_of(&self, t: f64, y: &State, hint: Mode) -> Mode {
        let (d, _) = self.deflection(t, y);
        if d > self.b {
            Mode::Drive
        } else if d < -self.b {
            Mode::Back
        } else if d == self.b || d == -self.b {
            hint
        } else {
            Mode::Free
        }
    }

    /// The crossing of `surface` by the RK4 step of length `h` in `mode` from
    /// `(t, y)`, whose end is outside: the partial step length $s^*$ at the end of
    /// the final bracket that lies on the new side, and the state there.
    fn locate(&self, mode: Mode, surface: Surface, t: f64, y: &State, h: f64) -> (f64, State) {
        let g = |s: f64, ys: &State| self.margin(mode, surface, t + s, ys);
        let (mut lo, mut g_lo) = (0.0, g(0.0, y));
        let mut y_hi = self.step(mode, t, y, h);
        let (mut hi, mut g_hi) = (h, g(h, &y_hi));
        assert!(
            g_lo >= 0.0 && g_hi < 0.0,
            "no bracket at t = {t}: {g_lo}, {g_hi}"
        );
        let tol = 4.0 * f64::EPSILON * (t + h).abs();
        let mut last_side = 0i8;
        for _ in 0..200 {
            if hi - lo <= tol {
                break;
            }
            // Illinois: the secant, halving the retained end's value after two
            // moves of the same end; bisection if the secant leaves the bracket.
            let mut s = hi - g_hi * (hi - lo) / (g_hi - g_lo);
            if !(s > lo && s < hi) {
                s = 0.5 * (lo + hi);
            }
            let ys = self.step(mode, t, y, s);
            let gs = g(s, &ys);
            if gs < 0.0 {
                (hi, g_hi, y_hi) = (s, gs, ys);
                if last_side == 1 {
                    g_lo *= 0.5;
                }
                last_side = 1;
            } else {
                (lo, g_lo) = (s, gs);
                if last_side == -1 {
                    g_hi *= 0.5;
                }
                last_side = -1;
            }
        }
        (hi, y_hi)
    }
}

/// One trajectory: time, state, mode and the crossings it has made.
#[derive(Debug, Clone, Copy)]
pub struct Trajectory {
    pub t: f64,
    pub y: State,
    pub mode: Mode,
    pub events: usize,
}

impl Eom<'_> {
    /// Integrates `tr` to `t_end` over `steps` equal grid intervals, ending a step at
    /// every crossing and restarting there in the new mode.
    pub fn advance(&self, tr: &mut Trajectory, t_end: f64, steps: usize) {
        let t0 = tr.t;
        let h = (t_end - t0) / steps as f64;
        for i in 1..=steps {
            let t_grid = if i == steps { t_end } else { t0 + i as f64 * h };
            let mut count = 0;
            while tr.t < t_grid {
                let s = t_grid - tr.t;
                let y1 = self.step(tr.mode, tr.t, &tr.y, s);
                match self.exit(tr.mode, t_grid, &y1) {
                    None => {
                        tr.t = t_grid;
                        tr.y = y1;
                    }
                    Some((surface, next)) => {
                        let (s_star, y_star) = self.locate(tr.mode, surface, tr.t, &tr.y, s);
                        tr.t += s_star;
                        tr.y = y_star;
                        tr.mode = next;
                        tr.events += 1;
                        count += 1;
                        assert!(
                            count <= MAX_EVENTS_PER_STEP,
                            "{count} crossings in one step at t = {}",
                            tr.t
                        );
                    }
                }
            }
        }
    }
}

/// The reduced coordinates (see the module docs).
struct Reduced {
    u: [f64; 6],
    mass: [f64; 6],
    umu: f64,
    scale: [f64; 12],
}

impl Reduced {
    fn new(model: &FaceGearDynamics) -> Self {
        let p = &model.params;
        let (rp, rg) = (p.coupling[2], -p.coupling[5]);
        let u = [0.0, 0.0, rg, 0.0, 0.0, rp];
        let umu = (0..6).map(|i| u[i] * u[i] * p.mass[i]).sum();
        let mut scale = [1.0; 12];
        scale[2] = rp.abs();
        scale[5] = rg.abs();
        for i in 0..6 {
            scale[6 + i] = scale[i] / model.stiffness.omega;
        }
        Self {
            u,
            mass: p.mass,
            umu,
            scale,
        }
    }

    /// The state (or a difference of states) less its rigid-body part, in mm.
    fn reduce(&self, y: &State) -> State {
        let mut z = *y;
        for half in [0, 6] {
            let s = (0..6)
                .map(|i| self.u[i] * self.mass[i] * y[half + i])
                .sum::<f64>()
                / self.umu;
            for i in 0..6 {
                z[half + i] -= s * self.u[i];
            }
        }
        for i in 0..12 {
            z[i] *= self.scale[i];
        }
        z
    }

    /// From mm back to state units.
    fn unscale(&self, z: &State) -> State {
        let mut y = *z;
        for i in 0..12 {
            y[i] /= self.scale[i];
        }
        y
    }
}

/// The static equilibrium at $k_0$ in contact on the drive side:
/// $(K_s + k_0 v v^T) q = T + k_0 b v$, the rigid mode fixed by adding $u u^T$
/// (scaled) to the singular matrix (the right-hand side is orthogonal to $u$).
pub fn static_state(model: &FaceGearDynamics) -> State {
    let p = &model.params;
    let k0 = model.stiffness.k0;
    let v = SVector::<f64, 6>::from_row_slice(&p.coupling);
    let u = SVector::<f64, 6>::from_row_slice(&[0.0, 0.0, p.coupling[5], 0.0, 0.0, -p.coupling[2]]);
    let mut a: SMatrix<f64, 6, 6> =
        v * v.transpose() * k0 + u * u.transpose() * (k0 / u.norm_squared());
    for i in 0..6 {
        a[(i, i)] += p.support_stiffness[i];
    }
    let rhs = SVector::<f64, 6>::from_row_slice(&p.torque) + v * (k0 * p.backlash_half);
    let q = a
        .lu()
        .solve(&rhs)
        .expect("static stiffness matrix is regular");
    let mut y = State::zeros();
    y.fixed_rows_mut::<6>(0).copy_from(&q);
    y
}

/// What the integrator here finds.
#[derive(Debug, Clone)]
pub struct Check {
    pub lle: f64,
    pub lle_tol: f64,
    pub motion: Motion,
    pub section: Vec<State>,
    pub eps: f64,
    pub events: usize,
}

/// Runs the two trajectories over `transient + revolutions` revolutions of `z1`
/// mesh periods each and classifies the motion.
fn check(model: &FaceGearDynamics, f1: f64, transient: usize, revolutions: usize) -> Check {
    check_settings(model, f1, transient, revolutions, STEPS_PER_MESH, D0_OVER_B)
}

fn check_settings(
    model: &FaceGearDynamics,
    f1: f64,
    transient: usize,
    revolutions: usize,
    steps_per_mesh: usize,
    d0_over_b: f64,
) -> Check {
    let eom = Eom::new(model);
    let red = Reduced::new(model);
    let tm = TAU / model.stiffness.omega;
    let z1 = (1.0 / (f1 * tm)).round() as usize;
    assert!((z1 as f64 * tm * f1 - 1.0).abs() < 1e-9);
    let y0 = static_state(model);
    let (d_static, _) = eom.deflection(0.0, &y0);
    assert!(d_static > eom.b, "static state not in drive-side contact");
    let d0 = d0_over_b * eom.b;
    let w = red.reduce(&red.unscale(&State::repeat(1.0)));
    let mut a = Trajectory {
        t: 0.0,
        y: y0,
        mode: Mode::Drive,
        events: 0,
    };
    let y_b = y0 + red.unscale(&(w * (d0 / w.norm())));
    let mut b = Trajectory {
        mode: eom.mode_of(0.0, &y_b, Mode::Drive),
        y: y_b,
        ..a
    };
    let (first, total) = (transient * z1, (transient + revolutions) * z1);
    let mut log_sum = 0.0;
    let mut ends = Vec::with_capacity(total - first);
    let mut events = 0;
    for k in 0..total {
        let t1 = (k + 1) as f64 * tm;
        let before = a.events;
        eom.advance(&mut a, t1, steps_per_mesh);
        eom.advance(&mut b, t1, steps_per_mesh);
        let sep = red.reduce(&(b.y - a.y));
        let d = sep.norm();
        assert!(d.is_finite() && d > 0.0, "separation {d} at t = {t1}");
        if k >= first {
            log_sum += (d / d0).ln();
            ends.push(red.reduce(&a.y));
            events += a.events - before;
        }
        b.y = a.y + red.unscale(&(sep * (d0 / d)));
        b.t = a.t;
        b.mode = eom.mode_of(b.t, &b.y, a.mode);
    }
    let lle = log_sum / ((total - first) as f64 * tm);
    let t1 = z1 as f64 * tm;
    let lle_tol = 20.0 / (revolutions as f64 * t1);
    let extent = (0..12)
        .map(|i| {
            let (lo, hi) = ends
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), z| {
                    (l.min(z[i]), h.max(z[i]))
                });
            hi - lo
        })
        .fold(0.0, f64::max);
    let eps = (RELATIVE * extent).max(1e-15);
    let section: Vec<State> = ends.iter().skip(z1 - 1).step_by(z1).copied().collect();
    assert_eq!(section.len(), revolutions);
    let residual = |pts: &[State], n: usize| {
        pts.iter()
            .zip(&pts[n..])
            .map(|(p, q)| (q - p).amax())
            .fold(0.0, f64::max)
    };
    let recurrence = |pts: &[State]| {
        (1..=MAX_PERIOD.min(pts.len() - 1))
            .map(|n| residual(pts, n))
            .fold(f64::INFINITY, f64::min)
    };
    let period = (1..=MAX_PERIOD.min(section.len() - 1)).find(|&n| residual(&section, n) <= eps);
    let half = section.len() / 2;
    let motion = match period {
        Some(n) => Motion::Period(n),
        None if lle > lle_tol => Motion::Chaotic,
        None if recurrence(&section[half..]) < 0.5 * recurrence(&section[..half]) => {
            Motion::Unsettled
        }
        None => Motion::QuasiPeriodic,
    };
    Check {
        lle,
        lle_tol,
        motion,
        section,
        eps,
        events,
    }
}

/// The default drive and its TCA (default options), built once.
pub fn drive_and_tca() -> &'static (FaceGearDrive, TcaResult) {
    static CELL: OnceLock<(FaceGearDrive, TcaResult)> = OnceLock::new();
    CELL.get_or_init(|| {
        let drive = FaceGearAnalysis::default_pair().unwrap().drive().clone();
        let tca = run_tca(&drive, &TcaOptions::default()).unwrap();
        (drive, tca)
    })
}

/// The library's analysis and the check here of the model at pinion torque `t_nmm`
/// (N mm), over the default transient and recorded revolutions.
fn both(t_nmm: f64) -> (MotionAnalysis, Check) {
    let (drive, tca) = drive_and_tca();
    let model = face_gear_dynamics(drive, tca, None, Some(t_nmm));
    let f1 = frequencies(drive).pinion_hz;
    let o = MotionOptions::default();
    let clock = Instant::now();
    let lib = analyse_motion(&model, f1, &o).unwrap();
    let t_lib = clock.elapsed().as_secs_f64();
    let clock = Instant::now();
    let here = check(&model, f1, o.transient_revolutions, o.revolutions);
    let t_here = clock.elapsed().as_secs_f64();
    eprintln!(
        "{} N m: library {} LLE {:.1} /s ({} backlash events, {:.1} s); here {} LLE {:.1} \
         /s ({} crossings, {:.1} s); lambda_tol {:.3} /s, relative difference {:.2} %",
        t_nmm * 1e-3,
        lib.motion,
        lib.lle_per_s,
        lib.backlash_events,
        t_lib,
        here.motion,
        here.lle,
        here.events,
        t_here,
        lib.lle_tolerance_per_s,
        100.0 * (here.lle - lib.lle_per_s) / lib.lle_per_s.abs()
    );
    approx::assert_relative_eq!(here.lle_tol, lib.lle_tolerance_per_s, max_relative = 1e-12);
    (lib, here)
}

/// Both chaotic, LLE above ten times the threshold, the LLEs within 10 %.
fn assert_chaotic_agree(t_nmm: f64) {
    let (lib, here) = both(t_nmm);
    assert_eq!(lib.motion, Motion::Chaotic);
    assert_eq!(here.motion, Motion::Chaotic);
    assert!(lib.lle_per_s > 10.0 * lib.lle_tolerance_per_s);
    assert!(here.lle > 10.0 * here.lle_tol);
    assert!(
        (here.lle - lib.lle_per_s).abs() <= 0.1 * lib.lle_per_s,
        "LLE here {} /s, library {} /s",
        here.lle,
        lib.lle_per_s
    );
}

#[test]
fn light_torque_5_nm_is_chaotic_by_both_integrators() {
    assert_chaotic_agree(5e3);
}

/// 20 N m: period-2 for both, with two backlash events a mesh period, the same
/// section points, and the LLE of a regular motion within 10 %.
#[test]
fn light_torque_20_nm_is_period_two_by_both_integrators() {
    let (lib, here) = both(20e3);
    assert_eq!(lib.motion, Motion::Period(2));
    assert_eq!(here.motion, Motion::Period(2));
    assert!(lib.lle_per_s < 0.0 && here.lle < 0.0);
    assert!(
        (here.lle - lib.lle_per_s).abs() <= 0.1 * lib.lle_per_s.abs(),
        "LLE here {} /s, library {} /s",
        here.lle,
        lib.lle_per_s
    );
    assert_eq!(here.events, lib.backlash_events);
    assert_sections_agree(&lib, &here);
}

/// The control: the pair's own torque (200 N m, new flanks) is regular for both,
/// with the same period and the same section points (within the point tolerance).
#[test]
fn own_torque_is_regular_by_both_integrators() {
    let (drive, _) = drive_and_tca();
    let (lib, here) = both(drive.pair.pinion_torque());
    assert!(lib.lle_per_s < lib.lle_tolerance_per_s);
    assert!(here.lle < here.lle_tol);
    assert_ne!(lib.motion, Motion::Chaotic);
    assert_eq!(here.motion, lib.motion);
    assert_sections_agree(&lib, &here);
}

/// The section points of both, revolution by revolution, within the point tolerance.
fn assert_sections_agree(lib: &MotionAnalysis, here: &Check) {
    let far = lib
        .section
        .iter()
        .zip(&here.section)
        .map(|(p, q)| (p - q).amax())
        .fold(0.0, f64::max);
    eprintln!(
        "section points apart by at most {far:.3e} mm (tolerance {:.3e} mm); LLE library \
         {:.2} /s, here {:.2} /s",
        here.eps, lib.lle_per_s, here.lle
    );
    assert!(far <= here.eps);
}
