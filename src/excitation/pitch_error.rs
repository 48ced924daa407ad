//! Cumulative pitch deviations of one gear, measured or generated from an ISO 1328-1
//! flank tolerance class, and their conversion to the flank normal (seed 001 §1.1).
//!
//! ## Tolerances (ISO 1328-1:2013, clause 5.2)
//! For flank tolerance class $A$ (1 to 11), reference diameter $d$ and normal module
//! $m_n$ (mm; tolerances in µm):
//! $$f_{pT} = (0.001\,d + 0.4\,m_n + 5)\,\sqrt2^{\,A-5}, \qquad
//!   F_{pT} = (0.002\,d + 0.55\sqrt d + 0.7\,m_n + 12)\,\sqrt2^{\,A-5}$$
//! (eqs. (5) and (6), the step factor $\sqrt 2$ of 5.2.2), rounded by 5.2.3: above
//! 10 µm to the whole µm, from 5 to 10 µm to 0.5 µm, below 5 µm to 0.1 µm. Range of
//! application (clause 1): $5 \le z \le 1000$, $5 \le d \le 15000$ mm,
//! $0.5 \le m_n \le 70$ mm. The 1995 edition (grades 0-12) has other formulas.
//!
//! ## Deviations
//! Teeth $k = 0, \dots, z-1$, tooth 0 the datum: $F_{p0} = 0$, $F_{pk}$ the cumulative
//! pitch deviation of tooth $k$, $f_{pk} = F_{pk} - F_{p,k-1}$ the single pitch
//! deviation of the pitch ending at tooth $k$, with $F_{p,-1} \equiv F_{p,z-1}$ (the
//! pitches close around the gear: $\sum_k f_{pk} = 0$, $F_{pz} = F_{p0} = 0$). A set
//! within tolerance has $|f_{pk}| \le f_{pT}$ and $\max_k F_{pk} - \min_k F_{pk} \le
//! F_{pT}$. Positive deviation: the tooth is ahead of its nominal place (a thicker tooth
//! before it, seed 000 figure 1).
//!
//! ## Generated sets
//! Reproducible from a seed with SplitMix64 (Steele, Lea & Flood, OOPSLA 2014; the
//! generator of `java.util.SplittableRandom`): a once-per-revolution (eccentricity)
//! part $\tfrac14 F_{pT}[\sin(2\pi k/z + \varphi) - \sin\varphi]$ plus a closed random
//! walk of single pitches drawn uniformly in $[-f_{pT}, f_{pT}]$ with their mean
//! removed; the sum is then scaled by the largest factor $s$ that keeps both
//! tolerances, so one of the two bounds is met with equality: a gear at the limit of
//! its class.
//!
//! ## Normal direction
//! The LTCA works along the flank normal: $E_{pt} = f_{pt} \cos\alpha_t \cos\beta_b$
//! (seed 001), $\alpha_t$ the transverse pressure angle, $\beta_b$ the base helix angle,
//! $\tan\alpha_t = \tan\alpha_n / \cos\beta$, $\tan\beta_b = \tan\beta\cos\alpha_t$.

use crate::excitation::ExcitationError;
use std::f64::consts::TAU;

const STEP: &str = "pitch deviations";

/// `field` with `value` outside what it must be (`expected`).
fn invalid(field: &'static str, value: f64, expected: &'static str) -> ExcitationError {
    ExcitationError::Invalid(crate::math::InvalidValue {
        part: STEP,
        field,
        value,
        expected,
    })
}

/// Rounds a tolerance in µm by ISO 1328-1:2013, 5.2.3.
pub fn iso1328_round_um(v: f64) -> f64 {
    if v > 10.0 {
        v.round()
    } else if v >= 5.0 {
        (v * 2.0).round() / 2.0
    } else {
        (v * 10.0).round() / 10.0
    }
}

/// Single and cumulative pitch tolerances of one gear (ISO 1328-1:2013).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PitchTolerance {
    /// Flank tolerance class $A$ (1 to 11).
    pub class: u32,
    /// Single pitch tolerance $f_{pT}$, rounded, mm.
    pub single: f64,
    /// Cumulative pitch tolerance $F_{pT}$, rounded, mm.
    pub cumulative: f64,
    /// $f_{pT}$ before rounding, mm.
    pub single_unrounded: f64,
    /// $F_{pT}$ before rounding, mm.
    pub cumulative_unrounded: f64,
}

impl PitchTolerance {
    /// Tolerances for class `class`, reference diameter `d` (mm) and normal module `m_n`
    /// (mm), eqs. (5) and (6) of ISO 1328-1:2013.
    ///
    /// # Errors
    /// [`ExcitationError::Invalid`] naming the value outside the standard's range of
    /// application.
    pub fn iso1328_2013(class: u32, d: f64, m_n: f64) -> Result<Self, ExcitationError> {
        if !(1..=11).contains(&class) {
            let expected = "1 to 11 (ISO 1328-1:2013)";
            return Err(invalid("tolerance class", f64::from(class), expected));
        }
        if !(d.is_finite() && (5.0..=15000.0).contains(&d)) {
            let expected = "5 to 15000 mm (ISO 1328-1:2013)";
            return Err(invalid("reference diameter", d, expected));
        }
        if !(m_n.is_finite() && (0.5..=70.0).contains(&m_n)) {
            let expected = "0.5 to 70 mm (ISO 1328-1:2013)";
            return Err(invalid("normal module", m_n, expected));
        }
        let step = std::f64::consts::SQRT_2.powi(class as i32 - 5);
        let f_pt = (0.001 * d + 0.4 * m_n + 5.0) * step;
        let cap_f_p = (0.002 * d + 0.55 * d.sqrt() + 0.7 * m_n + 12.0) * step;
        Ok(Self {
            class,
            single: iso1328_round_um(f_pt) * 1e-3,
            cumulative: iso1328_round_um(cap_f_p) * 1e-3,
            single_unrounded: f_pt * 1e-3,
            cumulative_unrounded: cap_f_p * 1e-3,
        })
    }
}

pub use crate::math::SplitMix64;

/// Cumulative pitch deviations $F_{pk}$ (mm) of the teeth of one gear.
#[derive(Debug, Clone, PartialEq)]
pub struct PitchDeviations {
    cumulative: Vec<f64>,
}

impl PitchDeviations {
    /// A measured set: $F_{pk}$ in mm for teeth $k = 0..z-1$, taken relative to tooth 0
    /// (the first value is subtracted from all, so $F_{p0} = 0$).
    ///
    /// # Errors
    /// [`ExcitationError::TooFew`] when fewer than 3 teeth are given,
    /// [`ExcitationError::NotFinite`] when a value is not finite.
    pub fn from_measured(cumulative: &[f64]) -> Result<Self, ExcitationError> {
        if cumulative.len() < 3 {
            return Err(ExcitationError::TooFew {
                part: STEP,
                field: "F_pk (one per tooth)",
                got: cumulative.len(),
                min: 3,
            });
        }
        if let Some(k) = cumulative.iter().position(|v| !v.is_finite()) {
            return Err(ExcitationError::NotFinite {
                part: STEP,
                field: "F_pk (one per tooth)",
                index: k,
            });
        }
        let datum = cumulative[0];
        Ok(Self {
            cumulative: cumulative.iter().map(|v| v - datum).collect(),
        })
    }

    /// A set for `teeth` teeth generated from `seed` within `tolerance` (see the module
    /// documentation).
    ///
    /// # Errors
    /// [`ExcitationError::TooFew`] when `teeth` < 3, [`ExcitationError::Invalid`] when a
    /// tolerance is not positive.
    pub fn generate(
        teeth: usize,
        tolerance: &PitchTolerance,
        seed: u64,
    ) -> Result<Self, ExcitationError> {
        if teeth < 3 {
            return Err(ExcitationError::TooFew {
                part: STEP,
                field: "teeth",
                got: teeth,
                min: 3,
            });
        }
        let (f_pt, cap_f_p) = (tolerance.single, tolerance.cumulative);
        for (field, v) in [("f_pT (mm)", f_pt), ("F_pT (mm)", cap_f_p)] {
            if !(v > 0.0 && v.is_finite()) {
                return Err(invalid(field, v, "positive and finite"));
            }
        }
        let mut rng = SplitMix64::new(seed);
        let phase = TAU * rng.next_f64();
        let z = teeth as f64;
        let mut single: Vec<f64> = (0..teeth)
            .map(|_| f_pt * (2.0 * rng.next_f64() - 1.0))
            .collect();
        let mean = single.iter().sum::<f64>() / z;
        single.iter_mut().for_each(|f| *f -= mean);
        let mut cumulative = Vec::with_capacity(teeth);
        let mut walk = 0.0;
        for (k, f) in single.iter().enumerate() {
            let ecc = 0.25 * cap_f_p * ((TAU * k as f64 / z + phase).sin() - phase.sin());
            cumulative.push(ecc + walk);
            walk += f;
        }
        let mut set = Self { cumulative };
        let max_single = set.single().iter().fold(0.0_f64, |m, f| m.max(f.abs()));
        let scale = (f_pt / max_single).min(cap_f_p / set.range());
        set.cumulative.iter_mut().for_each(|v| *v *= scale);
        Ok(set)
    }

    /// Number of teeth.
    pub fn teeth(&self) -> usize {
        self.cumulative.len()
    }

    /// $F_{pk}$, mm, tooth 0 first.
    pub fn cumulative(&self) -> &[f64] {
        &self.cumulative
    }

    /// Single pitch deviations $f_{pk} = F_{pk} - F_{p,k-1}$ (closing: $k = 0$ takes
    /// $F_{p,z-1}$), mm.
    pub fn single(&self) -> Vec<f64> {
        let z = self.cumulative.len();
        (0..z)
            .map(|k| self.cumulative[k] - self.cumulative[(k + z - 1) % z])
            .collect()
    }

    /// $\max_k F_{pk} - \min_k F_{pk}$ (the total cumulative pitch deviation $F_p$), mm.
    pub fn range(&self) -> f64 {
        crate::math::SeriesStats::of(&self.cumulative).peak_to_peak()
    }

    /// The deviations along the flank normal, $F_{pk} \cos\alpha_t \cos\beta_b$, mm.
    pub fn normal(&self, alpha_t: f64, beta_b: f64) -> Vec<f64> {
        let c = normal_factor(alpha_t, beta_b);
        self.cumulative.iter().map(|v| v * c).collect()
    }
}

/// The pitch deviations of the driving gear and of the driven gear as gaps of their
/// loaded flanks along the line of action (mm, per tooth), times `scale`:
/// $e_1(k) = -s F_{pk,1}\cos\alpha_t\cos\beta_b$, $e_2(k) = +s F_{pk,2}\cos\alpha_t
/// \cos\beta_b$. A tooth ahead of its nominal place in its own sense of rotation
/// ($F_{pk} > 0$) brings the driving gear's loaded flank into the mate (less gap) and
/// takes the driven gear's loaded flank away from it (more gap).
pub fn mesh_gaps(
    driving: &PitchDeviations,
    driven: &PitchDeviations,
    alpha_t: f64,
    beta_b: f64,
    scale: f64,
) -> [Vec<f64>; 2] {
    let c = scale * normal_factor(alpha_t, beta_b);
    [(driving, -c), (driven, c)].map(|(set, c)| set.cumulative().iter().map(|f| c * f).collect())
}

/// $\cos\alpha_t \cos\beta_b$: a pitch deviation on the transverse circle to the flank
/// normal.
pub fn normal_factor(alpha_t: f64, beta_b: f64) -> f64 {
    alpha_t.cos() * beta_b.cos()
}

/// Transverse pressure angle and base helix angle $(\alpha_t, \beta_b)$ from the normal
/// pressure angle and the helix angle (rad).
pub fn transverse_angles(alpha_n: f64, beta: f64) -> (f64, f64) {
    let alpha_t = (alpha_n.tan() / beta.cos()).atan();
    let beta_b = (beta.tan() * alpha_t.cos()).atan();
    (alpha_t, beta_b)
}
