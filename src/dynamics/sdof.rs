//! The single-degree-of-freedom gear pair with backlash (seeds 003/004; Kahraman &
//! Singh, "Non-linear dynamics of a spur gear pair", JSV 142 (1990) 49-75, and
//! "Interactions between time-varying mesh stiffness and clearance non-linearities in
//! a geared system", JSV 146 (1991) 135-156), dimensionless:
//!
//! $$ x'' + 2\zeta x' + K(\tau) f(x) = F_m + F_h(\tau), $$
//!
//! $\tau = \omega_n t$, $\omega_n = \sqrt{K_m/m_e}$, $x$ the dynamic transmission error
//! over a nominal length, with the dead zone of half-width $b$
//!
//! $$ f(x) = x - b \ (x > b), \quad 0 \ (|x| \le b), \quad x + b \ (x < -b), $$
//!
//! the mesh stiffness as a cosine series in the forcing (mesh) frequency $\omega$,
//! $K(\tau) = k_0 + \sum_{r \ge 1} k_r \cos(r\omega\tau)$, and the internal excitation
//! of the static transmission error with harmonics $F_r$ (Kahraman & Singh 1991) as
//! $F_h(\tau) = \sum_{r \ge 1} F_r (r\omega)^2 \cos(r\omega\tau)$. The seeds' form
//! $F_h = f_h \omega_h^2 \cos(\omega_h\tau)$ is the one-term series $F_1 = f_h$,
//! $\omega = \omega_h$. The forcing period is $T = 2\pi/\omega$.
//!
//! ## State and tangent equations
//! With $y = (x, v)$, $y' = F(\tau, y) = (v,\ F_m + F_h - 2\zeta v - K f(x))$. The
//! variational (tangent) equation of a perturbation $\delta = (\delta x, \delta v)$ is
//! $\delta' = J\delta$, $J = \begin{pmatrix} 0 & 1 \\ -K(\tau) f'(x) & -2\zeta
//! \end{pmatrix}$, with $f' = 1$ in contact ($|x| > b$) and $f' = 0$ inside the
//! clearance. The kinks $g_0 = x - b = 0$ and $g_1 = x + b = 0$ are switching
//! functions of the integrators ([`crate::ode`]): no step straddles one. The region
//! that selects $f'$ is a mode of the model, switched by the observer when an event
//! is reported, so the stages of a step ending on a kink use the old $f'$ and those of
//! the next step the new one (the state on the surface, $|x| = b$, does not tell the
//! two apart).
//!
//! **Jump of the tangent at a kink.** Crossing a surface $g(y) = 0$ transversally, a
//! perturbation is mapped by the saltation matrix
//! $S = I + (F^+ - F^-)\, n^T / (n^T F^-)$, $n = \nabla g$ (Müller, "Calculation of
//! Lyapunov exponents for dynamic systems with discontinuities", Chaos, Solitons &
//! Fractals 5 (1995) 1671-1681; Leine & Nijmeijer, *Dynamics and Bifurcations of
//! Non-Smooth Mechanical Systems*, 2004, sec. 3.3). Here $F^+ - F^- = (0, -K(\tau)
//! [f^+(\pm b) - f^-(\pm b)]) = 0$ since $f$ is continuous ($f(\pm b) = 0$ from both
//! sides): $S = I$, the tangent is continuous and only $J$ jumps. The tests check the
//! integrated tangent against finite differences of the flow across contact losses.
//!
//! **Liouville.** $\mathrm{tr} J = -2\zeta$, so $\det \Phi(T) = e^{-2\zeta T}$ for the
//! tangent map over any interval; a periodic orbit whose two multipliers are complex
//! conjugate has $|\mu| = e^{-\zeta T}$, i.e. the largest Lyapunov exponent $-\zeta$.

use crate::math::short_number;
use crate::ode::{Observer, OdeSystem};
use nalgebra::{SVector, Vector2, Vector4};
use std::cell::Cell;
use std::f64::consts::PI;

/// Errors of the SDOF analyses.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SdofError {
    /// A parameter or option is out of range; `name` is the option's name, `fault` what
    /// is wrong with its value.
    #[error("sdof: invalid `{name}`: {fault}")]
    Invalid {
        name: &'static str,
        fault: SdofFault,
    },
    /// A value of a sweep failed.
    #[error("sdof: at {parameter} = {value}: {source}")]
    AtValue {
        parameter: &'static str,
        value: f64,
        #[source]
        source: Box<SdofError>,
    },
    /// The time integration failed.
    #[error("sdof: time integration failed at period {period}: {source}")]
    Ode {
        period: usize,
        #[source]
        source: crate::ode::OdeError,
    },
}

/// What is wrong with the value of an SDOF parameter or option (the `name` of
/// [`SdofError::Invalid`] says which): the value and its limit as data. The message
/// follows the option's name (`zeta: must be finite and >= 0, got -1`).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SdofFault {
    /// A value out of its range.
    #[error("must be {expected}, got {}", short_number(*.value))]
    Value { value: f64, expected: &'static str },
    /// A count below its minimum.
    #[error("must be at least {min}, got {got}")]
    CountBelow { got: usize, min: usize },
    /// A count outside `min..=max`.
    #[error("must be between {min} and {max}, got {got}")]
    CountRange { got: usize, min: usize, max: usize },
    /// A count that must be a positive multiple of another setting.
    #[error("must be a positive multiple of {of} ({multiple_of}), got {got}")]
    NotMultiple {
        got: usize,
        of: &'static str,
        multiple_of: usize,
    },
    /// A series without its first coefficient.
    #[error("needs at least {first}")]
    NoCoefficients { first: &'static str },
    /// A named coefficient out of its range.
    #[error("{coefficient} must be {expected}, got {}", short_number(*.value))]
    Coefficient {
        coefficient: &'static str,
        value: f64,
        expected: &'static str,
    },
    /// A non-finite coefficient of a series.
    #[error("non-finite coefficient {}", short_number(*.value))]
    NonFiniteCoefficient { value: f64 },
    /// A stiffness series whose variation reaches its mean: $K(\tau)$ would not stay
    /// positive.
    #[error(
        "sum |k_r| = {} >= k0 = {}: K(tau) would not stay positive",
        short_number(*.variation),
        short_number(*.k0)
    )]
    StiffnessNotPositive { variation: f64, k0: f64 },
    /// A non-finite state $(x, v)$.
    #[error("non-finite state ({}, {})", short_number(*.x), short_number(*.v))]
    NonFiniteState { x: f64, v: f64 },
    /// A tangent vector that is zero or not finite.
    #[error("must be finite and non-zero, got ({}, {})", short_number(*.a), short_number(*.b))]
    Tangent { a: f64, b: f64 },
    /// Integration tolerances that are not positive and finite.
    #[error(
        "rtol and atol must be > 0, got {}, {}",
        short_number(*.rtol),
        short_number(*.atol)
    )]
    Tolerances { rtol: f64, atol: f64 },
    /// A range of the `axis` coordinate with a non-finite end.
    #[error("{axis} range {}:{} is not finite", short_number(*.from), short_number(*.to))]
    RangeNotFinite {
        axis: &'static str,
        from: f64,
        to: f64,
    },
    /// A range of the `axis` coordinate that is empty or reversed.
    #[error(
        "empty box: {axis} range {a}:{b} needs {a} < {b}",
        a = short_number(*.from),
        b = short_number(*.to)
    )]
    EmptyRange {
        axis: &'static str,
        from: f64,
        to: f64,
    },
    /// The count of a grid axis outside `min..=max`.
    #[error("{axis} count {got} out of {min}..={max}")]
    AxisCount {
        axis: &'static str,
        got: usize,
        min: usize,
        max: usize,
    },
    /// A grid of more points than the limit.
    #[error("{nx} x {nv} = {total} starts exceeds the limit of {max}")]
    TooManyPoints {
        nx: usize,
        nv: usize,
        total: usize,
        max: usize,
    },
    /// An empty list of starts.
    #[error("no starts")]
    NoStarts,
    /// A word that is none of the choices.
    #[error("`{text}`: expected {choices}")]
    UnknownChoice { text: String, choices: &'static str },
    /// A text option that does not parse: the text as given, the fault and the form it
    /// must have.
    #[error("`{text}`: {fault} (expected {form})")]
    Syntax {
        text: String,
        fault: SyntaxFault,
        form: &'static str,
    },
}

/// Why a text option (`omega=FROM:TO:COUNT`, `x=A:B,v=C:D`) does not parse; the pieces
/// of the text at fault.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SyntaxFault {
    /// No `=` (in `part`, the comma-separated piece, where the form has several).
    #[error("no `=`{}", .part.as_ref().map(|p| format!(" in `{p}`")).unwrap_or_default())]
    NoEquals { part: Option<String> },
    /// A key that is none of the form's (`what`: parameter, coordinate).
    #[error("unknown {what} `{key}`")]
    UnknownKey { what: &'static str, key: String },
    /// A key given twice.
    #[error("`{key}` given twice")]
    Twice { key: String },
    /// One of the two keys of the form missing.
    #[error("needs both {first} and {second}")]
    NeedsBoth {
        first: &'static str,
        second: &'static str,
    },
    /// The wrong number of `:`-separated fields after the `=` (of `part`, the
    /// comma-separated piece, where the form has several).
    #[error("{}", fields_text(.part.as_deref(), *.got, *.need))]
    Fields {
        part: Option<String>,
        got: usize,
        need: usize,
    },
    /// A field that is not a finite number.
    #[error("`{token}` is not a finite number")]
    NotANumber { token: String },
    /// A field that is not a count (at least `min`, where the form says so).
    #[error(
        "`{token}` is not a count{}",
        if *.min > 0 { format!(" >= {min}") } else { String::new() }
    )]
    NotACount { token: String, min: usize },
    /// A frequency sweep that reaches zero or below.
    #[error("omega must stay > 0, got {}:{}", short_number(*.from), short_number(*.to))]
    OmegaNotPositive { from: f64, to: f64 },
}

fn fields_text(part: Option<&str>, got: usize, need: usize) -> String {
    match part {
        Some(p) => format!("`{p}` has {got} fields, need {need}"),
        None => format!("{got} fields after `=`, need {need}"),
    }
}

pub(crate) fn invalid(name: &'static str, fault: SdofFault) -> SdofError {
    SdofError::Invalid { name, fault }
}

/// The dimensionless parameters of the model (see the module equations).
#[derive(Debug, Clone, PartialEq)]
pub struct SdofParams {
    /// Damping ratio $\zeta \ge 0$.
    pub zeta: f64,
    /// Mean load $F_m$.
    pub load: f64,
    /// Backlash half-width $b \ge 0$.
    pub backlash: f64,
    /// Forcing (mesh) frequency $\omega > 0$.
    pub omega: f64,
    /// $k_0, k_1, \dots$ of $K(\tau) = k_0 + \sum_r [k_r\cos(r\omega\tau) +
    /// s_r\sin(r\omega\tau)]$.
    pub stiffness: Vec<f64>,
    /// $s_1, s_2, \dots$ (empty for the even series of the command line and the seeds).
    pub stiffness_sin: Vec<f64>,
    /// $F_1, F_2, \dots$ of $F_h(\tau) = \sum_r F_r (r\omega)^2\cos(r\omega\tau)$.
    pub ste: Vec<f64>,
}

impl SdofParams {
    /// The public parameter set (after Kahraman & Singh 1991, in
    /// `shared/reference/dynamics-and-signals.md`) at forcing frequency `omega`:
    /// $\zeta = 0.05$, $F_m = 0.1$, $b = 1$,
    /// $K = 1 - 0.2\cos\omega\tau - 0.1\cos 2\omega\tau - 0.05\cos 3\omega\tau$,
    /// $F_r = 0.01, 0.004, 0.002$.
    pub fn public(omega: f64) -> Self {
        Self {
            zeta: 0.05,
            load: 0.1,
            backlash: 1.0,
            omega,
            stiffness: vec![1.0, -0.2, -0.1, -0.05],
            stiffness_sin: Vec::new(),
            ste: vec![0.01, 0.004, 0.002],
        }
    }

    /// The seeds' case (seed 004): $\zeta = 0.05$, $b = 0.5$, $F_h = f_h\omega^2
    /// \cos\omega\tau$ with $f_h = 0.1$, $\omega = \omega_h = 1$, mean load `load`
    /// (0.04 light, 0.08 heavy) and the stiffness series `stiffness`.
    pub fn seed(load: f64, stiffness: Vec<f64>) -> Self {
        Self {
            zeta: 0.05,
            load,
            backlash: 0.5,
            omega: 1.0,
            stiffness,
            stiffness_sin: Vec::new(),
            ste: vec![0.1],
        }
    }

    /// Checks every parameter; the error names it.
    pub fn validate(&self) -> Result<(), SdofError> {
        let finite_nonneg = [("zeta", self.zeta), ("backlash", self.backlash)];
        for (name, v) in finite_nonneg {
            if !(v.is_finite() && v >= 0.0) {
                return Err(invalid(
                    name,
                    SdofFault::Value {
                        value: v,
                        expected: "finite and >= 0",
                    },
                ));
            }
        }
        if !self.load.is_finite() {
            return Err(invalid(
                "load",
                SdofFault::Value {
                    value: self.load,
                    expected: "finite",
                },
            ));
        }
        if !(self.omega.is_finite() && self.omega > 0.0) {
            return Err(invalid(
                "omega",
                SdofFault::Value {
                    value: self.omega,
                    expected: "finite and > 0",
                },
            ));
        }
        match self.stiffness.first() {
            None => {
                return Err(invalid(
                    "stiffness",
                    SdofFault::NoCoefficients { first: "k0" },
                ));
            }
            Some(k0) if !(k0.is_finite() && *k0 > 0.0) => {
                return Err(invalid(
                    "stiffness",
                    SdofFault::Coefficient {
                        coefficient: "k0",
                        value: *k0,
                        expected: "> 0",
                    },
                ));
            }
            _ => {}
        }
        if let Some(k) = self
            .stiffness
            .iter()
            .chain(&self.stiffness_sin)
            .find(|k| !k.is_finite())
        {
            return Err(invalid(
                "stiffness",
                SdofFault::NonFiniteCoefficient { value: *k },
            ));
        }
        let variation: f64 = self.stiffness[1..]
            .iter()
            .chain(&self.stiffness_sin)
            .map(|k| k.abs())
            .sum();
        if variation >= self.stiffness[0] {
            return Err(invalid(
                "stiffness",
                SdofFault::StiffnessNotPositive {
                    variation,
                    k0: self.stiffness[0],
                },
            ));
        }
        if let Some(f) = self.ste.iter().find(|f| !f.is_finite()) {
            return Err(invalid(
                "ste",
                SdofFault::NonFiniteCoefficient { value: *f },
            ));
        }
        Ok(())
    }

    /// The forcing period $T = 2\pi/\omega$.
    pub fn period(&self) -> f64 {
        2.0 * PI / self.omega
    }

    /// $K(\tau)$.
    pub fn stiffness_at(&self, tau: f64) -> f64 {
        let w = self.omega * tau;
        self.stiffness
            .iter()
            .enumerate()
            .map(|(r, k)| k * (r as f64 * w).cos())
            .sum::<f64>()
            + self
                .stiffness_sin
                .iter()
                .enumerate()
                .map(|(r, k)| k * ((r + 1) as f64 * w).sin())
                .sum::<f64>()
    }

    /// $F_m + F_h(\tau)$.
    pub fn force_at(&self, tau: f64) -> f64 {
        let w = self.omega * tau;
        self.load
            + self
                .ste
                .iter()
                .enumerate()
                .map(|(i, f)| {
                    let r = (i + 1) as f64;
                    f * (r * self.omega).powi(2) * (r * w).cos()
                })
                .sum::<f64>()
    }

    /// The dead-zone function $f(x)$.
    pub fn dead_zone(&self, x: f64) -> f64 {
        let b = self.backlash;
        if x > b {
            x - b
        } else if x < -b {
            x + b
        } else {
            0.0
        }
    }

    /// The region of `x`: +1 ($x > b$), 0 (clearance), -1 ($x < -b$); on a kink the
    /// side the velocity `v` moves into.
    pub fn region(&self, x: f64, v: f64) -> i8 {
        let b = self.backlash;
        let side = |g: f64| if g != 0.0 { g } else { v };
        if b == 0.0 {
            // No clearance: always in contact on one side.
            return if side(x) < 0.0 { -1 } else { 1 };
        }
        if side(x - b) > 0.0 {
            1
        } else if side(x + b) < 0.0 {
            -1
        } else {
            0
        }
    }

    /// The static deflection in contact, $x_s = b + F_m/k_0$ (for $F_m > 0$).
    pub fn static_deflection(&self) -> f64 {
        self.backlash + self.load / self.stiffness[0]
    }
}

/// $F(\tau, y)$ of the state equations.
fn state_rhs(p: &SdofParams, tau: f64, y: &Vector2<f64>) -> Vector2<f64> {
    Vector2::new(
        y[1],
        p.force_at(tau) - 2.0 * p.zeta * y[1] - p.stiffness_at(tau) * p.dead_zone(y[0]),
    )
}

fn kinks(p: &SdofParams, x: f64, out: &mut [f64]) {
    out[0] = x - p.backlash;
    out[1] = x + p.backlash;
}

/// The state equations $y' = F(\tau, y)$, $y = (x, v)$, with the kinks as events.
#[derive(Debug, Clone)]
pub struct SdofSystem<'a>(pub &'a SdofParams);

impl OdeSystem<2> for SdofSystem<'_> {
    fn rhs(&self, tau: f64, y: &Vector2<f64>) -> Vector2<f64> {
        state_rhs(self.0, tau, y)
    }
    fn event_count(&self) -> usize {
        2
    }
    fn events(&self, _tau: f64, y: &Vector2<f64>, out: &mut [f64]) {
        kinks(self.0, y[0], out);
    }
}

/// The state and tangent equations together, $Y = (x, v, \delta x, \delta v)$,
/// with the contact region as a mode (see the module docs).
#[derive(Debug)]
pub struct TangentSystem<'a> {
    pub params: &'a SdofParams,
    /// +1, 0, -1: the region whose $f'$ the tangent equation uses.
    pub region: Cell<i8>,
}

impl<'a> TangentSystem<'a> {
    /// With the region of the state `(x, v)`.
    pub fn new(params: &'a SdofParams, x: f64, v: f64) -> Self {
        Self {
            params,
            region: Cell::new(params.region(x, v)),
        }
    }

    /// The region after crossing kink `k` (0: $x = b$, 1: $x = -b$) with velocity `v`
    /// from the present one: between contact and clearance on that side (as the
    /// integrator flips its side of the surface); with $b = 0$ (both kinks at
    /// $x = 0$, reported together) the side the velocity points to.
    pub fn cross(&self, k: usize, v: f64) {
        let r = self.region.get();
        let new = if self.params.backlash == 0.0 {
            if v < 0.0 { -1 } else { 1 }
        } else {
            match (k, r) {
                (0, 1) => 0,
                (0, _) => 1,
                (_, -1) => 0,
                _ => -1,
            }
        };
        self.region.set(new);
    }
}

impl OdeSystem<4> for TangentSystem<'_> {
    fn rhs(&self, tau: f64, y: &Vector4<f64>) -> Vector4<f64> {
        let p = self.params;
        let s = state_rhs(p, tau, &Vector2::new(y[0], y[1]));
        let df = if self.region.get() == 0 { 0.0 } else { 1.0 };
        Vector4::new(
            s[0],
            s[1],
            y[3],
            -p.stiffness_at(tau) * df * y[2] - 2.0 * p.zeta * y[3],
        )
    }
    fn event_count(&self) -> usize {
        2
    }
    fn events(&self, _tau: f64, y: &Vector4<f64>, out: &mut [f64]) {
        kinks(self.params, y[0], out);
    }
}

/// An observer that switches the tangent system's region at every kink and passes
/// the samples on.
pub struct RegionSwitch<'s, 'a, O> {
    pub system: &'s TangentSystem<'a>,
    pub inner: O,
}

impl<O: Observer<4>> Observer<4> for RegionSwitch<'_, '_, O> {
    fn sample(&mut self, t: f64, y: &SVector<f64, 4>) {
        self.inner.sample(t, y);
    }
    fn event(&mut self, t: f64, k: usize, y: &SVector<f64, 4>) {
        self.system.cross(k, y[1]);
        self.inner.event(t, k, y);
    }
    fn accepted_step(&mut self, dense: &crate::ode::DenseOutput<4>) {
        self.inner.accepted_step(dense);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dead_zone_and_regions() {
        let p = SdofParams::seed(0.04, vec![1.0, 0.1]);
        assert_eq!(p.dead_zone(0.7), 0.7 - 0.5);
        assert_eq!(p.dead_zone(0.3), 0.0);
        assert_eq!(p.dead_zone(-0.9), -0.9 + 0.5);
        assert_eq!(p.region(0.5, 1.0), 1);
        assert_eq!(p.region(0.5, -1.0), 0);
        assert_eq!(p.region(-0.5, -1.0), -1);
        assert_eq!(p.region(-0.5, 1.0), 0);
        let s = TangentSystem::new(&p, 0.0, 0.0);
        s.cross(0, 1.0);
        assert_eq!(s.region.get(), 1);
        s.cross(0, -1.0);
        assert_eq!(s.region.get(), 0);
        s.cross(1, -1.0);
        assert_eq!(s.region.get(), -1);
        // No clearance: both kinks at 0, the velocity decides.
        let mut q = p.clone();
        q.backlash = 0.0;
        assert_eq!(q.region(0.0, 0.0), 1);
        assert_eq!(q.region(0.0, -1.0), -1);
        let s = TangentSystem::new(&q, 0.1, -1.0);
        s.cross(0, -1.0);
        s.cross(1, -1.0);
        assert_eq!(s.region.get(), -1);
    }

    #[test]
    fn series_values() {
        let p = SdofParams::public(2.0);
        // tau = 0: K = 1 - 0.35, F = 0.1 + 0.01*4 + 0.004*16 + 0.002*36.
        assert!((p.stiffness_at(0.0) - 0.65).abs() < 1e-15);
        assert!((p.force_at(0.0) - (0.1 + 0.04 + 0.064 + 0.072)).abs() < 1e-15);
        // Quarter period of the fundamental: cos(pi/2) = 0, cos(pi) = -1, cos(3pi/2) = 0.
        let q = p.period() / 4.0;
        assert!((p.stiffness_at(q) - 1.1).abs() < 1e-12);
    }

    #[test]
    fn validation_names_the_option() {
        let mut p = SdofParams::public(1.0);
        p.zeta = -0.1;
        assert!(matches!(
            p.validate(),
            Err(SdofError::Invalid { name: "zeta", .. })
        ));
        let mut p = SdofParams::public(1.0);
        p.stiffness = vec![1.0, 0.7, 0.4];
        assert!(matches!(
            p.validate(),
            Err(SdofError::Invalid {
                name: "stiffness",
                ..
            })
        ));
        let mut p = SdofParams::public(1.0);
        p.omega = 0.0;
        assert!(matches!(
            p.validate(),
            Err(SdofError::Invalid { name: "omega", .. })
        ));
    }

    /// The faults carry the value and the limit; their messages read after the name.
    #[test]
    fn faults_carry_the_value_and_the_limit() {
        let mut p = SdofParams::public(1.0);
        p.zeta = -0.05;
        let e = p.validate().unwrap_err();
        assert_eq!(
            e,
            SdofError::Invalid {
                name: "zeta",
                fault: SdofFault::Value {
                    value: -0.05,
                    expected: "finite and >= 0"
                }
            }
        );
        assert_eq!(
            e.to_string(),
            "sdof: invalid `zeta`: must be finite and >= 0, got -0.05"
        );
        p.zeta = 0.05;
        p.stiffness = vec![1.0, 0.7, 0.4];
        let SdofError::Invalid { fault, .. } = p.validate().unwrap_err() else {
            panic!("not an input error");
        };
        assert_eq!(
            fault.to_string(),
            "sum |k_r| = 1.1 >= k0 = 1: K(tau) would not stay positive"
        );
        let text = |s: &str| match crate::dynamics::bifurcation::Sweep::parse(s) {
            Err(SdofError::Invalid { fault, .. }) => fault.to_string(),
            other => panic!("{s}: {other:?}"),
        };
        let form = "(expected omega=FROM:TO:COUNT or load=FROM:TO:COUNT)";
        assert_eq!(
            text("omega=1:2"),
            format!("`omega=1:2`: 2 fields after `=`, need 3 {form}")
        );
        assert_eq!(
            text("omega=1:2:0"),
            format!("`omega=1:2:0`: `0` is not a count >= 1 {form}")
        );
        assert_eq!(
            text("omega=-1:2:3"),
            format!("`omega=-1:2:3`: omega must stay > 0, got -1:2 {form}")
        );
        let e = crate::dynamics::attractors::StartBox::parse("x=0:1:2,v=0:1").unwrap_err();
        assert_eq!(
            e.to_string(),
            "sdof: invalid `box`: `x=0:1:2,v=0:1`: `0:1:2` has 3 fields, need 2 (expected \
             x=A:B,v=C:D with A < B, C < D)"
        );
    }
}
