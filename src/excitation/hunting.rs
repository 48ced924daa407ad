//! Hunting-tooth analysis of a gear pair: which teeth meet which, and the frequencies
//! at which the meeting pattern repeats (seeds 000/001; Flodin & Andersson's tooth-pair
//! bookkeeping).
//!
//! With $z_1$ teeth on the driving gear turning at $n_1$ rpm and $z_2$ on the driven:
//! - shaft frequencies $f_{s1} = n_1/60$, $f_{s2} = f_{s1} z_1 / z_2$;
//! - mesh frequency $f_m = z_1 f_{s1} = z_2 f_{s2}$ (one tooth pair enters per mesh);
//! - assembly phase number $N_{ap} = \gcd(z_1, z_2)$: the teeth of each gear fall into
//!   $N_{ap}$ classes, driving tooth $i$ only ever meets driven teeth $j \equiv i
//!   \pmod{N_{ap}}$ (counting meshes, tooth $i$ meets tooth $j$ at mesh $m$ iff
//!   $m \equiv i \pmod{z_1}$ and $m \equiv j \pmod{z_2}$, solvable iff
//!   $N_{ap} \mid i - j$);
//! - hunting-tooth period $T_{ht} = \operatorname{lcm}(z_1, z_2)\,T_m
//!   = \frac{z_1 z_2}{N_{ap}} T_m$: after $\operatorname{lcm}$ meshes both gears have
//!   made whole revolutions ($\operatorname{lcm}/z_1$ and $\operatorname{lcm}/z_2$), so
//!   the same two teeth meet again; hence $f_{ht} = f_m N_{ap} / (z_1 z_2)$
//!   (seed 001 eq. for $T_{ht}$);
//! - assembly phase frequency $f_{ap} = f_m / N_{ap}$: the classes come into mesh in
//!   turn, one each mesh, so the class pattern repeats every $N_{ap}$ meshes;
//! - hunting-tooth coefficient $c_{ht} = N_{ap} / \max(z_1, z_2)$ (seed 000 table 3):
//!   the share of the larger gear's teeth that one tooth of the other ever meets.
//!
//! For 28/56: $N_{ap} = 28$, $f_{ht} = f_{s1} N_{ap}/z_2 = f_{s2}$ and
//! $f_{ap} = z_1 f_{s1}/N_{ap} = f_{s1}$ (seed 000, section 3.2). Note that
//! $f_{ht} = \gcd \cdot n/60$ (a formula found in one web glossary) is wrong.

use crate::excitation::ExcitationError;

/// Greatest common divisor (Euclid).
pub fn gcd(a: u64, b: u64) -> u64 {
    let (mut a, mut b) = (a, b);
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

/// The hunting-tooth figures of one pair at one speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HuntingTooth {
    /// Teeth of the driving gear.
    pub z1: u32,
    /// Teeth of the driven gear.
    pub z2: u32,
    /// Assembly phase number $N_{ap} = \gcd(z_1, z_2)$.
    pub n_ap: u32,
    /// $\operatorname{lcm}(z_1, z_2)$: meshes in one hunting-tooth period.
    pub meshes_per_period: u64,
    /// Hunting-tooth coefficient $N_{ap}/\max(z_1, z_2)$.
    pub c_ht: f64,
    /// Driving shaft frequency, Hz.
    pub f_s1_hz: f64,
    /// Driven shaft frequency, Hz.
    pub f_s2_hz: f64,
    /// Mesh frequency, Hz.
    pub f_m_hz: f64,
    /// Assembly phase frequency, Hz.
    pub f_ap_hz: f64,
    /// Hunting-tooth frequency, Hz.
    pub f_ht_hz: f64,
}

impl HuntingTooth {
    /// The figures for `z1`/`z2` teeth with the driving gear at `rpm`.
    ///
    /// # Errors
    /// [`ExcitationError::Invalid`] naming the field when a tooth number is zero or the speed is not
    /// a positive finite number at most [`crate::gear_data::MAX_SPEED_RPM`].
    pub fn new(z1: u32, z2: u32, rpm: f64) -> Result<Self, ExcitationError> {
        let invalid = |field, value, expected| {
            ExcitationError::Invalid(crate::math::InvalidValue {
                part: "hunting-tooth analysis",
                field,
                value,
                expected,
            })
        };
        for (field, z) in [("z1", z1), ("z2", z2)] {
            if z == 0 {
                return Err(invalid(field, 0.0, "a positive tooth number"));
            }
        }
        if !(rpm.is_finite() && rpm > 0.0 && rpm <= crate::gear_data::MAX_SPEED_RPM) {
            let expected = "above 0 and at most 1e6 rpm (the pair files' speed limit)";
            return Err(invalid("rpm", rpm, expected));
        }
        let n_ap = gcd(u64::from(z1), u64::from(z2));
        let lcm = u64::from(z1) * u64::from(z2) / n_ap;
        let f_s1 = rpm / 60.0;
        let f_m = f64::from(z1) * f_s1;
        Ok(Self {
            z1,
            z2,
            n_ap: n_ap as u32,
            meshes_per_period: lcm,
            c_ht: n_ap as f64 / f64::from(z1.max(z2)),
            f_s1_hz: f_s1,
            f_s2_hz: f_s1 * f64::from(z1) / f64::from(z2),
            f_m_hz: f_m,
            f_ap_hz: f_m / n_ap as f64,
            f_ht_hz: f_m / lcm as f64,
        })
    }

    /// Whether driving tooth `i` ever meets driven tooth `j` (teeth counted from 0 at
    /// the same mesh): iff $i \equiv j \pmod{N_{ap}}$.
    pub fn teeth_meet(&self, i: u32, j: u32) -> bool {
        i % self.n_ap == j % self.n_ap
    }
}
