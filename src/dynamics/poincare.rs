//! The motion class of an SDOF run from its Poincare section (once per forcing
//! period) and its largest Lyapunov exponent.
//!
//! **Distinct points.** Two section points $p_i$, $p_j$ are the same point when
//! $\max(|x_i - x_j|, |v_i - v_j|) \le \varepsilon$ with
//! $\varepsilon = \max(\varepsilon_{rel} S, \varepsilon_{abs})$, $S$ the extent of the
//! orbit (the larger of the ranges of $x$ and $v$ over the section and the time
//! history), $\varepsilon_{rel} = 10^{-4}$, $\varepsilon_{abs} = 10^{-9}$ by default:
//! well above the integration error of a settled orbit (tolerance $10^{-9}$) and well
//! below the spacing of the points of a period-$n$ orbit. The points are clustered
//! greedily in order (a point joins the first cluster whose first point is within
//! $\varepsilon$).
//!
//! **Period.** The section is period-$n$ when $n \le n_{max}$ is the smallest shift
//! with $|p_{i+n} - p_i| \le \varepsilon$ for every $i$ (Parker & Chua, *Practical
//! Numerical Algorithms for Chaotic Systems*, 1989: a period-$n$ subharmonic shows
//! $n$ points on the stroboscopic section).
//!
//! **Class** (Parker & Chua; Wolf et al., Physica D 16 (1985) 285-317): a periodic
//! section is `period-n`; otherwise $\lambda_1 > \lambda_{tol}$ is `chaotic`,
//! $|\lambda_1| \le \lambda_{tol}$ is `quasi-periodic` (a torus: points on closed
//! curves, $\lambda_1 = 0$), and $\lambda_1 < -\lambda_{tol}$ with no period up to
//! $n_{max}$ is `unsettled` (a long transient or a period above $n_{max}$). The
//! default $\lambda_{tol} = 0.005$ is a tenth of the usual damping ratio and well above
//! the bias bound $\ln\kappa/(MT)$ of the Benettin average over 1000 recorded periods
//! (about $2\cdot 10^{-4}$ for $\kappa \approx 3$, $T = 2\pi$).

use nalgebra::Vector2;

/// Tolerances of the classification.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SectionTolerances {
    pub relative: f64,
    pub absolute: f64,
    /// Largest period looked for.
    pub max_period: usize,
    /// $\lambda_{tol}$.
    pub lle: f64,
}

impl Default for SectionTolerances {
    fn default() -> Self {
        Self {
            relative: 1e-4,
            absolute: 1e-9,
            max_period: 64,
            lle: 0.005,
        }
    }
}

/// The motion class.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Motion {
    Period(usize),
    QuasiPeriodic,
    Chaotic,
    Unsettled,
}

impl std::fmt::Display for Motion {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Motion::Period(n) => write!(f, "period-{n}"),
            Motion::QuasiPeriodic => write!(f, "quasi-periodic"),
            Motion::Chaotic => write!(f, "chaotic"),
            Motion::Unsettled => write!(f, "unsettled"),
        }
    }
}

/// What the section shows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SectionAnalysis {
    /// Distinct points (clusters at tolerance `tol`).
    pub distinct: usize,
    /// The period, when the section repeats with $n \le n_{max}$.
    pub period: Option<usize>,
    /// The point tolerance $\varepsilon$ used.
    pub tol: f64,
    pub motion: Motion,
}

fn close(a: &Vector2<f64>, b: &Vector2<f64>, tol: f64) -> bool {
    (a - b).amax() <= tol
}

fn range(values: impl Iterator<Item = f64>) -> f64 {
    let s = crate::math::SeriesStats::of(&values.collect::<Vec<f64>>());
    if s.max >= s.min {
        s.peak_to_peak()
    } else {
        0.0
    }
}

/// Classifies a section `points` (in time order) with the orbit extent taken from the
/// section and from the history ranges `x_range`, `v_range`, and the exponent `lle`
/// (`None`: the class from the section alone, non-periodic sections `unsettled`).
pub fn analyse_section(
    points: &[Vector2<f64>],
    x_range: f64,
    v_range: f64,
    lle: Option<f64>,
    tol: &SectionTolerances,
) -> SectionAnalysis {
    let extent = range(points.iter().map(|p| p[0]))
        .max(range(points.iter().map(|p| p[1])))
        .max(x_range)
        .max(v_range);
    let eps = (tol.relative * extent).max(tol.absolute);
    let mut reps: Vec<Vector2<f64>> = Vec::new();
    for p in points {
        if !reps.iter().any(|r| close(r, p, eps)) {
            reps.push(*p);
        }
    }
    let period = (1..=tol.max_period.min(points.len().saturating_sub(1))).find(|&n| {
        points
            .iter()
            .zip(&points[n..])
            .all(|(a, b)| close(a, b, eps))
    });
    let motion = match (period, lle) {
        (Some(n), _) => Motion::Period(n),
        (None, Some(l)) if l > tol.lle => Motion::Chaotic,
        (None, Some(l)) if l >= -tol.lle => Motion::QuasiPeriodic,
        _ => Motion::Unsettled,
    };
    SectionAnalysis {
        distinct: reps.len(),
        period,
        tol: eps,
        motion,
    }
}

/// [`analyse_section`] of a run.
pub fn classify(run: &super::lyapunov::SdofRun, tol: &SectionTolerances) -> SectionAnalysis {
    analyse_section(
        &run.poincare,
        run.x_max - run.x_min,
        run.v_max - run.v_min,
        run.lle,
        tol,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn period_three_and_a_circle() {
        let pts: Vec<Vector2<f64>> = (0..30)
            .map(|i| {
                let k = (i % 3) as f64;
                Vector2::new(k, -k) + Vector2::new(1e-7, 0.0) * ((i / 3) as f64).sin()
            })
            .collect();
        let a = analyse_section(&pts, 2.0, 2.0, Some(-0.05), &SectionTolerances::default());
        assert_eq!(
            (a.distinct, a.period, a.motion),
            (3, Some(3), Motion::Period(3))
        );
        // Points on a circle with an irrational rotation: no period, as many points as
        // samples, a zero exponent: quasi-periodic.
        let rot = 2.0 * std::f64::consts::PI * (5f64.sqrt() - 1.0) / 2.0;
        let circle: Vec<Vector2<f64>> = (0..200)
            .map(|i| Vector2::new((rot * i as f64).cos(), (rot * i as f64).sin()))
            .collect();
        let a = analyse_section(&circle, 2.0, 2.0, Some(1e-4), &SectionTolerances::default());
        assert_eq!((a.distinct, a.period), (200, None));
        assert_eq!(a.motion, Motion::QuasiPeriodic);
        let a = analyse_section(&circle, 2.0, 2.0, Some(0.08), &SectionTolerances::default());
        assert_eq!(a.motion, Motion::Chaotic);
        assert_eq!(Motion::Period(2).to_string(), "period-2");
    }
}
