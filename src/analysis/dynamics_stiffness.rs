//! The mesh stiffness $k(t)$ and the wear excitation $e_{wear}(t)$ that each state of
//! the 6-DOF model receives ([`super::DynamicsReport`]).
//!
//! **Sources of $k(t)$** ([`MeshStiffnessSource`]):
//! - `ltca` (default): the face-gear LTCA of that state ([`crate::ltca`], FE bodies
//!   with the half-space correction, the wear life's model): $k_m(t_k) =
//!   T/(\bar h^2(\theta_k - \theta_{0,k}))$ at the $K$ positions $t_k = kT_m/K$ of the
//!   mesh cycle, new flanks and the worn flanks of each wear state, the compliance
//!   built once and only the separations changed by the wear;
//! - `penalty-fe`: the penalty FE curve of `facegear stiffness` ([`crate::stiffness`])
//!   of that state;
//! - `iso6336`: ISO 6336-1 method B single stiffness times the pairs in contact
//!   ([`crate::excitation::mesh_stiffness`]), the same for every state;
//! - `pair-file`: the pair file's `[dynamics.mesh_stiffness]` series, the same for
//!   every state. When the pair file gives one and no source is asked for, it is used.
//!
//! The samples are fitted by $k(t) = k_0 + \sum_{j\le J}[a_j\cos j\omega_m t +
//! b_j\sin j\omega_m t]$ with $J = \min(15, \lfloor(K-1)/2\rfloor)$ (the discrete
//! Fourier coefficients, [`crate::math::fit_fourier_series`]): $k_0$ is the samples'
//! mean exactly, so the 6-DOF model's mean stiffness is the LTCA's.
//!
//! **Wear excitation** ([`WearExcitationForm`]):
//! - `loaded-te` (default): the worn pair's loaded TE minus the new pair's at the same
//!   torque, along the line of action ([`crate::dynamics::build::loaded_wear_excitation`]);
//! - `deviation`: seed 002's form, $e_{wear}(t_k) = \frac{1}{n_l}\sum_{l} E_l(t_k)$
//!   over the $n_l$ pairs in contact, $E_l$ the wear depth of both flanks (pinion plus
//!   face gear, along the normal) at pair $l$'s contact, force-weighted over its
//!   loaded points ([`crate::ltca::wear_life::deviation_in_contact`]).
//!
//! Both are reported side by side whatever the choice.

use super::{
    AnalysisError, FaceGearLoadedContact, FaceGearStiffness, LoadedContactOptions,
    StiffnessSettings,
};
use crate::dynamics::build::{DEFAULT_STIFFNESS_ORDER, loaded_wear_excitation};
use crate::excitation::{FourierStiffness, MeshCycleFunction};
use crate::geometry::FaceGearDrive;
use crate::ltca::contact_report;
use crate::math::{SeriesStats, fit_fourier_series};
use crate::tca::TcaResult;
use crate::wear::{ContactReport, WearResult};
use std::f64::consts::TAU;

/// Where each state's mesh stiffness comes from (see the module doc).
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum MeshStiffnessSource {
    /// The LTCA of each state (new and worn flanks each their own k(t)).
    Ltca,
    /// The penalty FE curve of each state (`facegear stiffness`).
    PenaltyFe,
    /// ISO 6336-1 single stiffness times the pairs in contact (every state alike).
    Iso6336,
    /// The pair file's `[dynamics.mesh_stiffness]` series (every state alike).
    PairFile,
}

impl MeshStiffnessSource {
    /// The name used in summaries (as the command line spells it).
    pub fn name(self) -> &'static str {
        match self {
            MeshStiffnessSource::Ltca => "ltca",
            MeshStiffnessSource::PenaltyFe => "penalty-fe",
            MeshStiffnessSource::Iso6336 => "iso6336",
            MeshStiffnessSource::PairFile => "pair-file",
        }
    }

    /// The source asked for, else the pair file's series when it gives one, else the
    /// LTCA; the pair file's source without a series in the pair is refused.
    pub fn resolve(
        asked: Option<MeshStiffnessSource>,
        drive: &FaceGearDrive,
    ) -> Result<Self, AnalysisError> {
        let given = drive.pair.dynamics.mesh_stiffness.is_some();
        match asked {
            Some(MeshStiffnessSource::PairFile) if !given => Err(AnalysisError::Missing {
                field: "dynamics.mesh_stiffness",
                needed_by: "the pair-file mesh-stiffness source",
            }),
            Some(s) => Ok(s),
            None if given => Ok(MeshStiffnessSource::PairFile),
            None => Ok(MeshStiffnessSource::Ltca),
        }
    }
}

/// The form of the wear part of the USTE (see the module doc).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum WearExcitationForm {
    /// The worn pair's loaded TE minus the new pair's.
    #[default]
    LoadedTe,
    /// Seed 002's form: the wear depth of the pairs in contact, averaged over them.
    Deviation,
}

impl WearExcitationForm {
    /// The name used in summaries.
    pub fn name(self) -> &'static str {
        match self {
            WearExcitationForm::LoadedTe => "loaded-te",
            WearExcitationForm::Deviation => "deviation",
        }
    }
}

/// The mesh stiffness one state receives.
#[derive(Debug, Clone, PartialEq)]
pub struct StateStiffness {
    /// The series the 6-DOF model integrates (N/mm).
    pub series: FourierStiffness,
    /// The samples it was fitted to (N/mm, position $k$ at $t_k = kT_m/K$); empty for
    /// the ISO and pair-file series.
    pub samples: Vec<f64>,
    /// Peak-to-peak over the mean: of the samples, else of the series over a period.
    pub amplitude_rel: f64,
}

impl StateStiffness {
    /// The fit of `samples` (N/mm) over a mesh period of circular frequency `omega`.
    pub fn from_samples(samples: &[f64], omega: f64) -> Result<Self, AnalysisError> {
        let order = DEFAULT_STIFFNESS_ORDER.min(samples.len().saturating_sub(1) / 2);
        let fit = fit_fourier_series(samples, order).ok_or(AnalysisError::Series {
            field: "mesh stiffness samples",
            count: samples.len(),
        })?;
        let stats = SeriesStats::of(samples);
        if stats.min <= 0.0 {
            return Err(AnalysisError::NonPositiveStiffness {
                origin: "samples",
                min_n_per_mm: stats.min,
            });
        }
        Ok(Self {
            series: FourierStiffness {
                k0: fit.mean,
                cos: fit.cos,
                sin: fit.sin,
                omega,
            },
            samples: samples.to_vec(),
            amplitude_rel: stats.relative_peak_to_peak(),
        })
    }

    /// A given series, its amplitude sampled at 512 points of a period.
    pub fn from_series(series: FourierStiffness) -> Self {
        let period = TAU / series.omega;
        let values: Vec<f64> = (0..512)
            .map(|i| series.at(period * i as f64 / 512.0))
            .collect();
        Self {
            amplitude_rel: SeriesStats::of(&values).relative_peak_to_peak(),
            series,
            samples: Vec::new(),
        }
    }
}

/// The LTCA figures of every wear state (`cycles`, 0 = new) on the default loaded
/// contact, from `wear` where it holds them, else from a loaded wear life run here.
pub(crate) fn ltca_reports(
    drive: &FaceGearDrive,
    cycles: &[f64],
    wear: Option<&WearResult>,
) -> Result<Vec<ContactReport>, AnalysisError> {
    let pick = |w: &WearResult| -> Option<Vec<ContactReport>> {
        cycles
            .iter()
            .map(|&c| {
                if c > 0.0 {
                    w.snapshots
                        .iter()
                        .find(|s| s.cycles == c)
                        .and_then(|s| s.report.clone())
                } else {
                    w.new_report.clone()
                }
            })
            .collect()
    };
    if let Some(r) = wear.and_then(pick) {
        return Ok(r);
    }
    let worn: Vec<f64> = cycles.iter().copied().filter(|c| *c > 0.0).collect();
    if worn.is_empty() {
        let lc = FaceGearLoadedContact::compute(drive, &LoadedContactOptions::default())?;
        let mut r = contact_report(&lc.new);
        r.deviation_in_contact = vec![0.0; r.mesh_stiffness.len()];
        return Ok(cycles.iter().map(|_| r.clone()).collect());
    }
    let life = super::wear_life(
        drive,
        &super::WearLifeOptions::at_cycles(worn),
        &mut |_, _| {},
    )?;
    pick(&life).ok_or(AnalysisError::NoWearState {
        cycles: cycles.iter().copied().fold(0.0, f64::max),
    })
}

/// The LTCA's mesh stiffness samples of the new flanks at each torque of `torques`
/// (N mm), one model per torque (the grid band follows the torque's Hertz contact).
pub(crate) fn ltca_torque_samples(
    drive: &FaceGearDrive,
    torques: &[f64],
) -> Result<Vec<Vec<f64>>, AnalysisError> {
    torques
        .iter()
        .map(|&t| {
            let mut options = LoadedContactOptions::default();
            options.ltca.torque = t;
            Ok(FaceGearLoadedContact::compute(drive, &options)?
                .new
                .mesh_stiffness())
        })
        .collect()
}

/// The penalty FE curve's samples of each wear state (`cycles`) with `settings`, the
/// worn flanks those of `wear` (which must hold every worn state).
pub(crate) fn penalty_fe_samples(
    drive: &FaceGearDrive,
    settings: &StiffnessSettings,
    cycles: &[f64],
    wear: Option<&WearResult>,
) -> Result<Vec<Vec<f64>>, AnalysisError> {
    let mut new = None;
    let mut out = Vec::with_capacity(cycles.len());
    for &c in cycles {
        let mut s = settings.clone();
        s.worn_cycles = c;
        let truncated = wear.map(|w| {
            let mut w = w.clone();
            w.snapshots.retain(|x| x.cycles <= c);
            w
        });
        if c > 0.0 {
            let run = FaceGearStiffness::compute(drive, &s, truncated.as_ref(), &mut |_, _| {})?;
            let worn = run.worn.ok_or(AnalysisError::NoWearState { cycles: c })?;
            new.get_or_insert(run.new.curve.km);
            out.push(worn.curve.km);
        } else {
            let km = match &new {
                Some(km) => km.clone(),
                None => {
                    FaceGearStiffness::compute(drive, &s, None, &mut |_, _| {})?
                        .new
                        .curve
                        .km
                }
            };
            new = Some(km.clone());
            out.push(km);
        }
    }
    Ok(out)
}

/// The wear part of the USTE of a worn state in `form`, with the LTCA figures of the
/// new and the worn flanks.
pub(crate) fn wear_excitation_of(
    drive: &FaceGearDrive,
    tca: &TcaResult,
    form: WearExcitationForm,
    new: &ContactReport,
    worn: &ContactReport,
) -> MeshCycleFunction {
    match form {
        WearExcitationForm::LoadedTe => {
            loaded_wear_excitation(drive, tca, &new.loaded_rotation, &worn.loaded_rotation)
        }
        WearExcitationForm::Deviation => MeshCycleFunction {
            period: TAU / f64::from(drive.pinion.teeth) / drive.pair.pinion_speed(),
            values: worn.deviation_in_contact.clone(),
        },
    }
}
