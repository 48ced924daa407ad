//! The mesh-stiffness stage: both members meshed (new flanks, and worn after
//! `worn_cycles` of the loaded wear life), factored once, and the loaded contact solved
//! by influence coefficients at `positions` over a mesh cycle ([`crate::stiffness`]):
//! $k_m = T / (h^2 (\theta - \theta_0))$ with the lever $h$, the loaded rotation
//! $\theta$ and the unloaded one $\theta_0$, and its Fourier series.
//!
//! With `compare_ccx` position 0 is also solved by CalculiX from the deck of the same
//! meshes (in a staging work folder), and natively on the same model: the faceted
//! gaps, the deck's penalty law, ccx's C3D8I and ccx's contact integration points
//! ([`crate::stiffness::ContactSampling::FaceIntersections`]; a model whose position 0
//! would need more than [`crate::loaded_contact::MAX_CONTACT_POINTS`] of them is
//! refused before any FE work). The curve itself uses the exact flank surfaces for the
//! gaps.

use super::{AnalysisError, WearLifeOptions, wear_life};
use crate::fe::ElementKind;
use crate::geometry::FaceGearDrive;
use crate::geometry::deviation::{FlankDeviation, NewFlanks};
use crate::geometry::modification::{PinionModification, SumDeviation};
use crate::io::inp::DeckOptions;
use crate::mesh::assembly::mesh_angles;
use crate::mesh::{MemberMesh, MeshOptions, MeshPosition, mesh_face_gear, mesh_pinion};
use crate::stiffness::calculix::run_calculix_with_timeout;
use crate::stiffness::{
    ComplianceMethod, ContactModel, ContactOptions, ContactSampling, FactorRetention, GapGeometry,
    LocalCompliance, StiffnessCurve, StiffnessOptions, mesh_stiffness_curve,
};
use crate::tca::{MeshPlacement, TcaOptions, TcaResult, run_tca};
use crate::wear::{WearMap, WearOptions, WearResult};

/// Settings of the stiffness step.
#[derive(Debug, Clone, PartialEq)]
pub struct StiffnessSettings {
    pub mesh: MeshOptions,
    pub options: StiffnessOptions,
    pub worn_cycles: f64,
    pub compare_ccx: bool,
    /// Wall-time limit of the ccx run (s).
    pub ccx_timeout_s: f64,
    /// Gauss points per pinion face edge.
    pub points_per_edge: usize,
    pub element: ElementKind,
}

impl StiffnessSettings {
    /// Defaults for a drive: seed density, 20 positions, the pair's torque, penalty 10 E
    /// (as the deck), exact gaps, ccx's C3D8I.
    pub fn new(drive: &FaceGearDrive) -> Self {
        Self {
            mesh: MeshOptions::default(),
            options: StiffnessOptions {
                positions: 20,
                contact: ContactOptions {
                    torque: drive.pair.pinion_torque(),
                    gaps: GapGeometry::Exact,
                    local: LocalCompliance::Penalty {
                        slope: 10.0 * drive.pair.material.youngs_modulus_mpa,
                    },
                    cutoff: 0.02,
                },
                fourier_order: 4,
            },
            worn_cycles: 0.0,
            compare_ccx: false,
            ccx_timeout_s: crate::stiffness::calculix::DEFAULT_CCX_TIMEOUT_S,
            points_per_edge: 2,
            element: ElementKind::C3D8ICalculix,
        }
    }
}

/// One flank state's curve with its model figures.
#[derive(Debug, Clone)]
pub struct CurveRun {
    pub label: String,
    pub curve: StiffnessCurve,
    /// Assembly, ordering and numeric factorization of both members (s).
    pub factor_seconds: f64,
    /// The condensation onto the flank nodes (s).
    pub solve_seconds: f64,
    /// The positions' contact solves: influence matrices and active sets (s).
    pub contact_seconds: f64,
    /// Wall time of the whole curve: meshing, candidates, the phases above (s).
    pub curve_seconds: f64,
    pub nnz_l: usize,
    pub equations: usize,
    /// Factorizations of both members (2 unless a released member was needed again).
    pub factorizations: usize,
    /// Flank nodes condensed, both members.
    pub compliance_nodes: usize,
    /// Peak resident memory per phase (factor, condensation, contact).
    pub memory: crate::fe::memory::PhasePeaks,
}

/// CalculiX's solve of position 0 beside the native solve of the same model.
#[derive(Debug, Clone, Copy)]
pub struct CcxComparison {
    pub km_native: f64,
    pub km_ccx: f64,
    pub theta_native: f64,
    pub theta_ccx: f64,
    pub seconds: f64,
}

/// The mesh-stiffness stage: the new (and worn) curves with their model figures.
pub struct FaceGearStiffness {
    pub name: String,
    pub settings: StiffnessSettings,
    pub new: CurveRun,
    pub worn: Option<CurveRun>,
    pub ccx: Option<CcxComparison>,
    /// The same comparison on the worn flanks' meshes (the deck of the worn teeth).
    pub worn_ccx: Option<CcxComparison>,
    pub peak_memory_mb: f64,
}

/// Peak resident memory of the process (MB): [`crate::fe::memory::peak_mb`].
pub fn peak_memory_mb() -> f64 {
    crate::fe::memory::peak_mb()
}

#[allow(clippy::too_many_arguments)]
fn run_curve(
    drive: &FaceGearDrive,
    tca: &TcaResult,
    settings: &StiffnessSettings,
    deviation: &dyn FlankDeviation,
    label: &str,
    compare: bool,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<(CurveRun, Option<CcxComparison>), AnalysisError> {
    // The CalculiX comparison solves position 0 again with the deck's faceted gaps
    // (other candidate nodes): the factors stay for it.
    let started = std::time::Instant::now();
    let retention = if compare {
        FactorRetention::Keep
    } else {
        FactorRetention::Release
    };
    with_curve(
        drive,
        tca,
        settings,
        deviation,
        retention,
        progress,
        |model| {
            if compare {
                check_comparison_points(drive, tca, settings, model)?;
            }
            Ok(())
        },
        |model, members, curve| {
            let curve_seconds = started.elapsed().as_secs_f64();
            let ccx = if compare {
                Some(compare_ccx(drive, tca, settings, model, members)?)
            } else {
                None
            };
            Ok((
                CurveRun {
                    label: label.to_string(),
                    curve,
                    factor_seconds: model.factor_seconds(),
                    solve_seconds: model.solve_seconds(),
                    contact_seconds: model.contact_seconds,
                    curve_seconds,
                    nnz_l: model.nnz_l(),
                    equations: model.equations(),
                    factorizations: {
                        let (p, g) = model.factorizations();
                        p + g
                    },
                    compliance_nodes: {
                        let (p, g) = model.compliance_nodes();
                        p + g
                    },
                    memory: model.memory(),
                },
                ccx,
            ))
        },
    )
}

/// Meshes both members with `deviation`, checks the model with `before_curve` (no FE
/// work done yet), factors them (keeping the factors or not by `retention`), solves the
/// loaded contact over the cycle and hands the model, the meshes and the curve to
/// `then`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn with_curve<R>(
    drive: &FaceGearDrive,
    tca: &TcaResult,
    settings: &StiffnessSettings,
    deviation: &dyn FlankDeviation,
    retention: FactorRetention,
    progress: &mut dyn FnMut(usize, usize),
    before_curve: impl FnOnce(&mut ContactModel<'_>) -> Result<(), AnalysisError>,
    then: impl FnOnce(
        &mut ContactModel<'_>,
        (&MemberMesh, &MemberMesh),
        StiffnessCurve,
    ) -> Result<R, AnalysisError>,
) -> Result<R, AnalysisError> {
    let pinion = mesh_pinion(drive, &settings.mesh, deviation)?;
    let face_gear = mesh_face_gear(drive, &settings.mesh, deviation)?;
    let mut model = ContactModel::new(
        drive,
        &pinion,
        &face_gear,
        settings.mesh.side,
        deviation,
        settings.element,
        settings.points_per_edge,
    )?;
    model.set_factor_retention(retention);
    if retention == FactorRetention::Keep {
        // The kept member factors serve the stresses: the condensation reuses them
        // instead of factoring the sectors as well.
        model.set_compliance_method(ComplianceMethod::Condensation);
    }
    before_curve(&mut model)?;
    let curve = mesh_stiffness_curve(&mut model, drive, tca, &settings.options, progress)?;
    then(&mut model, (&pinion, &face_gear), curve)
}

/// The native half of the comparison: position 0 with the faceted gaps and ccx's
/// sampling of the contact (seven points per triangle of each pinion face's overlap
/// with the face-gear faces, `crate::loaded_contact` (`face_intersections`)), so that both
/// solvers integrate the same gaps at the same points.
fn comparison_options(
    drive: &FaceGearDrive,
    tca: &TcaResult,
    settings: &StiffnessSettings,
) -> Result<(ContactOptions, MeshPlacement, f64, f64), AnalysisError> {
    let position = MeshPosition {
        k: 0,
        of: settings.options.positions,
    };
    let (phi1, phi2) = mesh_angles(drive, tca, position)?;
    let mut same = settings.options.contact;
    same.gaps = GapGeometry::Mesh;
    Ok((
        same,
        MeshPlacement::new(drive, &tca.options.misalignment),
        phi1,
        phi2,
    ))
}

/// Refuses, before any FE work, a comparison whose native half would hold more than
/// [`crate::loaded_contact::MAX_CONTACT_POINTS`] points.
fn check_comparison_points(
    drive: &FaceGearDrive,
    tca: &TcaResult,
    settings: &StiffnessSettings,
    model: &mut ContactModel<'_>,
) -> Result<(), AnalysisError> {
    let (same, placement, phi1, phi2) = comparison_options(drive, tca, settings)?;
    let sampling = std::mem::replace(
        &mut model.geometry.sampling,
        ContactSampling::FaceIntersections,
    );
    let points = model
        .geometry
        .candidates(&placement, phi1, phi2, same.gaps, same.cutoff, 0);
    model.geometry.sampling = sampling;
    crate::loaded_contact::check_contact_points(0, points?.0.len())
        .map_err(crate::stiffness::StiffnessError::from)?;
    Ok(())
}

/// Position 0 solved by CalculiX from the deck of the meshes and natively on the same
/// model (faceted gaps, the deck's penalty law, ccx's integration points).
fn compare_ccx(
    drive: &FaceGearDrive,
    tca: &TcaResult,
    settings: &StiffnessSettings,
    model: &mut ContactModel<'_>,
    (pinion, face_gear): (&MemberMesh, &MemberMesh),
) -> Result<CcxComparison, AnalysisError> {
    let position = MeshPosition {
        k: 0,
        of: settings.options.positions,
    };
    let (same, placement, phi1, phi2) = comparison_options(drive, tca, settings)?;
    let sampling = std::mem::replace(
        &mut model.geometry.sampling,
        ContactSampling::FaceIntersections,
    );
    let native = model.solve_position(&placement, phi1, phi2, &same, 0);
    model.geometry.sampling = sampling;
    let native = native?;
    let mut deck = DeckOptions::new(
        drive.pair.material.youngs_modulus_mpa,
        drive.pair.material.poisson_ratio,
        same.torque,
    );
    if let LocalCompliance::Penalty { slope } = same.local {
        deck.penalty = slope;
    }
    // Inside the staging folder (removed with it on any failure or interrupt).
    let dir = crate::io::staging::work_dir("ccx")?;
    let r = run_calculix_with_timeout(
        drive,
        tca,
        pinion,
        face_gear,
        position,
        &deck,
        &dir,
        2,
        std::time::Duration::from_secs_f64(settings.ccx_timeout_s),
    );
    crate::io::staging::remove_work_dir(&dir);
    let r = r?;
    let h2 = native.lever * native.lever;
    Ok(CcxComparison {
        km_native: native.mesh_stiffness(same.torque),
        km_ccx: same.torque / (h2 * (r.theta - native.theta0)),
        theta_native: native.theta,
        theta_ccx: r.theta,
        seconds: r.seconds,
    })
}

/// Checks `settings` (`stage` names it in errors) and runs the unloaded TCA of the new
/// flanks on the meshed side.
fn checked_tca(
    drive: &FaceGearDrive,
    settings: &StiffnessSettings,
    stage: &'static str,
) -> Result<(TcaOptions, TcaResult), AnalysisError> {
    if !(settings.worn_cycles.is_finite() && settings.worn_cycles >= 0.0) {
        return Err(AnalysisError::Option {
            stage,
            option: "worn_cycles",
            value: settings.worn_cycles,
            reason: "must be zero or positive",
        });
    }
    settings.mesh.density.check()?;
    settings.options.check()?;
    let tca_options = TcaOptions {
        side: settings.mesh.side,
        ..Default::default()
    };
    let tca = run_tca(drive, &tca_options)?;
    Ok((tca_options, tca))
}

/// The wear map after `worn_cycles`: the last snapshot of `wear` when it is at those
/// cycles, otherwise of a wear run made here (kept in `owned`).
fn worn_map<'a>(
    drive: &FaceGearDrive,
    worn_cycles: f64,
    tca: TcaOptions,
    wear: Option<&'a WearResult>,
    owned: &'a mut Option<WearResult>,
) -> Result<&'a WearMap, AnalysisError> {
    let result = match wear {
        Some(w) if w.snapshots.last().is_some_and(|s| s.cycles == worn_cycles) => w,
        _ => {
            let o = WearOptions {
                cycles: vec![worn_cycles],
                tca,
                ..Default::default()
            };
            let run = wear_life(
                drive,
                &WearLifeOptions {
                    wear: o,
                    ..Default::default()
                },
                &mut |_, _| {},
            )?;
            owned.insert(run)
        }
    };
    Ok(&result
        .snapshots
        .last()
        .ok_or(AnalysisError::Empty {
            stage: "stiffness",
            what: "snapshot in the wear run",
        })?
        .map)
}

/// Runs `run(tca, deviation, label, worn, progress)` on the new flanks and, when
/// `settings.worn_cycles > 0`, on the worn ones (from `wear`, or a wear run here), with
/// `progress(done, total)` over both: the unloaded TCA of the new flanks places the
/// members for both; the worn gaps come from the worn surfaces (their first-contact
/// rotation theta0 is the wear's unloaded transmission error). `stage` names the
/// stage in errors.
pub(crate) fn new_and_worn<R>(
    drive: &FaceGearDrive,
    settings: &StiffnessSettings,
    wear: Option<&WearResult>,
    stage: &'static str,
    progress: &mut dyn FnMut(usize, usize),
    mut run: impl FnMut(
        &TcaResult,
        &dyn FlankDeviation,
        &str,
        bool,
        &mut dyn FnMut(usize, usize),
    ) -> Result<R, AnalysisError>,
) -> Result<(R, Option<R>), AnalysisError> {
    let (tca_options, tca) = checked_tca(drive, settings, stage)?;
    let k = settings.options.positions;
    let total = if settings.worn_cycles > 0.0 { 2 * k } else { k };
    // The pinion's modification on the new flanks, the wear added to it on the worn.
    let modification = PinionModification::new(drive);
    let new = run(
        &tca,
        &SumDeviation::new(&modification, &NewFlanks),
        "new",
        false,
        &mut |d, _| progress(d, total),
    )?;
    let worn = if settings.worn_cycles > 0.0 {
        let mut owned = None;
        let map = worn_map(drive, settings.worn_cycles, tca_options, wear, &mut owned)?;
        let label = format!("worn {:e} cycles", settings.worn_cycles);
        Some(run(
            &tca,
            &SumDeviation::new(&modification, map),
            &label,
            true,
            &mut |d, _| progress(k + d, total),
        )?)
    } else {
        None
    };
    Ok((new, worn))
}

impl FaceGearStiffness {
    /// The new (and worn) curves; `wear` reuses a wear run whose last snapshot is at
    /// `settings.worn_cycles`, otherwise the wear model is run here.
    pub fn compute(
        drive: &FaceGearDrive,
        settings: &StiffnessSettings,
        wear: Option<&WearResult>,
        progress: &mut dyn FnMut(usize, usize),
    ) -> Result<Self, AnalysisError> {
        settings.validate()?;
        let ((new, ccx), worn) = new_and_worn(
            drive,
            settings,
            wear,
            "stiffness",
            progress,
            |tca, deviation, label, _worn, progress| {
                run_curve(
                    drive,
                    tca,
                    settings,
                    deviation,
                    label,
                    settings.compare_ccx,
                    progress,
                )
            },
        )?;
        let (worn, worn_ccx) = match worn {
            Some((run, ccx)) => (Some(run), ccx),
            None => (None, None),
        };
        let peak_memory_mb =
            (worn.iter().chain([&new])).fold(peak_memory_mb(), |m, r| m.max(r.memory.max_mb()));
        Ok(Self {
            name: drive.pair.name.clone(),
            settings: settings.clone(),
            new,
            worn,
            ccx,
            worn_ccx,
            peak_memory_mb,
        })
    }
}
