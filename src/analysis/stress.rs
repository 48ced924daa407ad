//! The tooth-stress stage of the face-gear drive: the loaded contact of the stiffness
//! stage ([`super::stiffness`]: both members meshed and factored, the contact solved
//! by influence coefficients at `positions` over a mesh cycle, new flanks and worn after
//! `worn_cycles` of the wear life), and at every position each member re-solved under
//! its contact forces and its stresses recovered ([`crate::stiffness::tooth_stress`]);
//! one member's factor is in memory at a time (the curve releases each member's after
//! its condensation). For its stresses a member whose teeth are copies of one sector is
//! solved on its sector factor and interface matrix, built again (one tooth's factor:
//! [`crate::fe::sectors::SectorCondenser::solve_loads`]); any other member is factored
//! whole; each is released after.
//!
//! Per position and member: the **root stress** of every meshed tooth, the largest
//! nodal maximum principal stress $\sigma_1$ on the tension-side fillet (below the
//! loaded flank) and its node, with the load of the tooth pairs on that tooth from the
//! contact solve; the **contact pressure** maximum $\max_i F_i/A_i$ of the contact
//! solve (the penalty law's pressure over the flank area a candidate point integrates).
//!
//! **Subsurface stress.** The contact model puts each force on the four nodes of one
//! flank face and the gaps are closed by a penalty law over that face's area, so the
//! pressure under a contact is an element-scale average: the Hertzian field below the
//! flank (maximum von Mises at about $0.78\,b$ under a line contact of half-width $b$,
//! Johnson, *Contact Mechanics*, sec. 4.2) is resolved only when the flank faces are a
//! small fraction of $b$, a few tenths of a millimetre at most for these drives. The
//! stage reports the largest flank-face edge of the meshes (`flank_face_edge_max_mm`)
//! and does not report a subsurface maximum (`subsurface_resolved = false`).
//!
//! Writes (into `--out`): `summary.json` (`root_stress_max_mpa_pinion`,
//! `root_stress_max_mpa_face_gear`, `contact_pressure_max_mpa`, the positions, flanks
//! and places of the maxima, the same with the `worn_` prefix), `stress.csv` (a row per
//! state, position, member and tooth), `root_stress_pinion.png` and
//! `root_stress_face_gear.png` (root stress over the cycle, a line per tooth, new and
//! worn), and VTU files of each member's nodal
//! stress field (`sigma1`, `von_mises`, the six components) at the position of its
//! largest root stress (`pinion_new.vtu`, `face_gear_new.vtu`, and `_worn`).
//!
//! Units: mm, N, MPa.

use std::path::Path;

use super::stiffness::{new_and_worn, with_curve};
use super::{AnalysisError, StiffnessSettings, peak_memory_mb};
use crate::fe::NodalLoad;
use crate::fe::stress::{NodalStresses, principal, von_mises};
use crate::geometry::FaceGearDrive;
use crate::geometry::deviation::FlankDeviation;
use crate::io::atomic::write_atomic;
use crate::io::csv_table::{CsvCell, CsvTable};
use crate::io::plot::{Series, plot_lines_png};
use crate::io::summary::Summary;
use crate::io::vtu::render_hex_fields;
use crate::loaded_contact::{
    FaceForce, LoadedContactError, RootStress, body_stresses, field_stresses, nodal_loads,
    root_stresses,
};
use crate::mesh::MemberMesh;
use crate::stiffness::{ContactModel, FactorRetention, LoadedPosition, Member, StiffnessCurve};
use crate::tca::TcaResult;
use crate::wear::WearResult;

/// One member's stresses over the cycle.
#[derive(Debug, Clone)]
pub struct MemberStress {
    /// `pinion` or `face_gear`.
    pub name: &'static str,
    /// Root stress of every meshed tooth at each position.
    pub roots: Vec<Vec<RootStress>>,
    /// Load carried by each tooth at each position (N), in the order of `roots`.
    pub tooth_force: Vec<Vec<f64>>,
    /// Position of the largest root stress and the nodal stresses there.
    pub peak_position: usize,
    pub peak_field: NodalStresses,
    pub mesh: MemberMesh,
}

impl MemberStress {
    /// The largest root stress over positions and teeth, with its position.
    pub fn max(&self) -> Option<(usize, RootStress)> {
        self.roots
            .iter()
            .enumerate()
            .flat_map(|(k, r)| r.iter().map(move |x| (k, *x)))
            .max_by(|a, b| a.1.sigma1.total_cmp(&b.1.sigma1))
    }
}

/// One flank state (new or worn) over the cycle.
#[derive(Debug, Clone)]
pub struct StressRun {
    pub label: String,
    pub curve: StiffnessCurve,
    pub pinion: MemberStress,
    pub face_gear: MemberStress,
    /// Largest flank-face edge of both meshes (mm).
    pub flank_face_edge_max_mm: f64,
}

impl StressRun {
    /// The largest contact pressure over the cycle (MPa) and its position.
    pub fn max_pressure(&self) -> (usize, f64) {
        self.curve
            .positions
            .iter()
            .map(|p| p.max_pressure)
            .enumerate()
            .fold((0, f64::NEG_INFINITY), |a, b| if b.1 > a.1 { b } else { a })
    }
}

/// The stress stage: new (and worn) runs.
#[derive(Debug, Clone)]
pub struct FaceGearStress {
    pub name: String,
    pub settings: StiffnessSettings,
    pub new: StressRun,
    pub worn: Option<StressRun>,
    pub peak_memory_mb: f64,
}

/// The contact forces of one position on one member, and the load per tooth (flank
/// index, N).
type PositionForces = (Vec<FaceForce>, Vec<(i32, f64)>);

/// The contact forces of every position on one member, and the load per tooth.
fn member_forces(positions: &[LoadedPosition], pinion: bool) -> Vec<PositionForces> {
    positions
        .iter()
        .map(|p| {
            let forces = p
                .points
                .iter()
                .zip(&p.solution.forces)
                .map(|(c, &force)| FaceForce {
                    nodes: if pinion {
                        c.pinion_nodes
                    } else {
                        c.face_gear_nodes
                    },
                    weights: if pinion {
                        c.pinion_weights
                    } else {
                        c.face_gear_weights
                    },
                    force,
                })
                .collect();
            let teeth = p
                .pairs
                .iter()
                .map(|q| {
                    let t = if pinion {
                        q.pinion_flank
                    } else {
                        q.face_gear_tooth
                    };
                    (t, q.force)
                })
                .collect();
            (forces, teeth)
        })
        .collect()
}

/// Stresses of one member over the positions of `curve`.
fn member_stress(
    model: &mut ContactModel<'_>,
    mesh: &MemberMesh,
    curve: &StiffnessCurve,
    pinion: bool,
) -> Result<MemberStress, AnalysisError> {
    let member = if pinion {
        Member::Pinion
    } else {
        Member::FaceGear
    };
    // Released: the member is solved on its sectors (one tooth's factor and the
    // interface matrix) when its teeth are copies of one sector; kept, or when they are
    // not, on its whole factor.
    let by_sectors =
        model.retention() == FactorRetention::Release && model.prepare_sectors(member)?;
    if !by_sectors {
        model.member_model(member)?;
    }
    let stresses = member_stress_with_factor(model, (member, by_sectors), mesh, curve);
    if model.retention() == FactorRetention::Release {
        model.release_model(member);
    }
    stresses
}

/// [`member_stress`] on the sectors (`by_sectors`) or the whole factor `model` holds
/// for `member`.
fn member_stress_with_factor(
    model: &ContactModel<'_>,
    (member, by_sectors): (Member, bool),
    mesh: &MemberMesh,
    curve: &StiffnessCurve,
) -> Result<MemberStress, AnalysisError> {
    let pinion = member == Member::Pinion;
    let (material, kind) = model.material_and_element();
    let solve = |chunk: &[Vec<NodalLoad>]| -> Result<Vec<NodalStresses>, AnalysisError> {
        if let Some(sectors) = model.held_sectors(member).filter(|_| by_sectors) {
            let fields = sectors
                .solve_loads(chunk)
                .map_err(LoadedContactError::from)?;
            return Ok(field_stresses(
                (&mesh.nodes, &mesh.elements),
                material,
                kind,
                &fields,
            )?);
        }
        let fe = model.held_model(member).ok_or(AnalysisError::Empty {
            stage: "stress",
            what: "factored member model",
        })?;
        Ok(body_stresses(fe, chunk)?)
    };
    let flanks = if pinion {
        &model.geometry.pinion_flanks
    } else {
        &model.geometry.face_gear_flanks
    };
    let inward = |n: usize| {
        flanks
            .index
            .get(&n)
            .map_or_else(Default::default, |&i| flanks.nodes[i].inward)
    };
    let per_position = member_forces(&curve.positions, pinion);
    let cases: Vec<_> = per_position
        .iter()
        .map(|(f, _)| nodal_loads(f, inward))
        .collect();
    let side = model.geometry.side;
    let mut roots = Vec::with_capacity(cases.len());
    let mut peak: Option<(f64, usize, NodalStresses)> = None;
    // A few positions per substitution keep the nodal fields of all positions out of
    // memory at once.
    for (chunk_index, chunk) in cases.chunks(4).enumerate() {
        for (j, field) in solve(chunk)?.into_iter().enumerate() {
            let k = 4 * chunk_index + j;
            let r = root_stresses(mesh, &field, side)?;
            let top = r.iter().map(|x| x.sigma1).fold(f64::NEG_INFINITY, f64::max);
            if peak.as_ref().is_none_or(|p| top > p.0) {
                peak = Some((top, k, field));
            }
            roots.push(r);
        }
    }
    let (_, peak_position, peak_field) = peak.ok_or(AnalysisError::Empty {
        stage: "stress",
        what: "mesh position",
    })?;
    let tooth_force = roots
        .iter()
        .zip(&per_position)
        .map(|(r, (_, teeth))| {
            r.iter()
                .map(|x| {
                    teeth
                        .iter()
                        .filter(|(t, _)| *t == x.flank)
                        .map(|(_, f)| f)
                        .sum()
                })
                .collect()
        })
        .collect();
    Ok(MemberStress {
        name: if pinion { "pinion" } else { "face_gear" },
        roots,
        tooth_force,
        peak_position,
        peak_field,
        mesh: mesh.clone(),
    })
}

fn run_state(
    drive: &FaceGearDrive,
    tca: &TcaResult,
    (settings, retention): (&StiffnessSettings, FactorRetention),
    deviation: &dyn FlankDeviation,
    label: &str,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<StressRun, AnalysisError> {
    with_curve(
        drive,
        tca,
        settings,
        deviation,
        retention,
        progress,
        |_| Ok(()),
        |model, (p, g), curve| {
            let pinion = member_stress(model, p, &curve, true)?;
            let face_gear = member_stress(model, g, &curve, false)?;
            let edge = model
                .geometry
                .pinion_flanks
                .max_edge
                .max(model.geometry.face_gear_flanks.max_edge);
            Ok(StressRun {
                label: label.to_string(),
                curve,
                pinion,
                face_gear,
                flank_face_edge_max_mm: edge,
            })
        },
    )
}

/// Wear cycles of the worn flanks of the stress stage by default.
pub const STRESS_WORN_CYCLES: f64 = 15e7;

impl FaceGearStress {
    /// The stage's settings for a drive: the stiffness stage's
    /// ([`StiffnessSettings::new`]) with the worn flanks after [`STRESS_WORN_CYCLES`].
    pub fn settings(drive: &FaceGearDrive) -> StiffnessSettings {
        StiffnessSettings {
            worn_cycles: STRESS_WORN_CYCLES,
            ..StiffnessSettings::new(drive)
        }
    }

    /// Checks `settings` as the stage uses them: the Fourier order lowered to what the
    /// positions carry (the stage reports no fit), the counts of
    /// [`StiffnessSettings::validate`], then the memory of one member's factor at a time
    /// ([`Self::compute`]).
    pub fn validate(settings: &StiffnessSettings) -> Result<(), super::SettingError> {
        Self::validate_retaining(settings, FactorRetention::Release)
    }

    /// [`Self::validate`] for [`Self::compute_retaining`]: both factors' memory with
    /// [`FactorRetention::Keep`].
    pub fn validate_retaining(
        settings: &StiffnessSettings,
        retention: FactorRetention,
    ) -> Result<(), super::SettingError> {
        use super::budget::FeWork;
        let settings = settings.with_fit_order_of_positions();
        settings.validate_counts()?;
        let fields = ("mesh.teeth", "mesh.density");
        let work = match retention {
            FactorRetention::Keep => FeWork::Factor,
            FactorRetention::Release => FeWork::ReleasedFactor,
        };
        super::budget::check_fe_memory("stress", fields, &settings.mesh, work).map(|_| ())
    }

    /// The new (and worn, when `settings.worn_cycles > 0`) runs; `wear` reuses a wear
    /// run whose last snapshot is at `settings.worn_cycles`. The Fourier order of the
    /// curve is lowered to what the positions carry
    /// ([`StiffnessSettings::with_fit_order_of_positions`]).
    pub fn compute(
        drive: &FaceGearDrive,
        settings: &StiffnessSettings,
        wear: Option<&WearResult>,
        progress: &mut dyn FnMut(usize, usize),
    ) -> Result<Self, AnalysisError> {
        Self::compute_retaining(drive, settings, wear, FactorRetention::Release, progress)
    }

    /// [`Self::compute`] with the members' factors handled as `retention` says:
    /// [`FactorRetention::Release`] (the stage's own: one member's sectors or factor in
    /// memory at a time; the curve releases each after its condensation, then each
    /// member is solved for its stresses on its sectors built again, or factored whole
    /// when its teeth differ, and released), or [`FactorRetention::Keep`] (the curve's
    /// factors kept, and both members factored whole for the stresses and held: the
    /// monolithic reference of `tests/face_gear_stress.rs`, with both whole factors'
    /// memory).
    pub fn compute_retaining(
        drive: &FaceGearDrive,
        settings: &StiffnessSettings,
        wear: Option<&WearResult>,
        retention: FactorRetention,
        progress: &mut dyn FnMut(usize, usize),
    ) -> Result<Self, AnalysisError> {
        Self::validate_retaining(settings, retention)?;
        let settings = &settings.with_fit_order_of_positions();
        let (new, worn) = new_and_worn(
            drive,
            settings,
            wear,
            "stress",
            progress,
            |tca, deviation, label, _, progress| {
                run_state(
                    drive,
                    tca,
                    (settings, retention),
                    deviation,
                    label,
                    progress,
                )
            },
        )?;
        Ok(Self {
            name: drive.pair.name.clone(),
            settings: settings.clone(),
            new,
            worn,
            peak_memory_mb: peak_memory_mb(),
        })
    }

    fn runs(&self) -> Vec<(&'static str, &StressRun)> {
        std::iter::once(("", &self.new))
            .chain(self.worn.as_ref().map(|w| ("worn_", w)))
            .collect()
    }

    /// The summary keys (see the module doc).
    pub fn summary(&self) -> Result<Summary, AnalysisError> {
        let mut s = Summary::new();
        let o = &self.settings;
        s.set_u64("positions", o.options.positions as u64);
        s.set_u64("stress_teeth", o.mesh.teeth as u64);
        let d = o.mesh.density;
        s.set_str(
            "stress_density",
            format!("{}x{}x{}", d.width, d.height, d.thickness),
        );
        s.set_str("element", o.element.name());
        s.set_f64("torque_nm", o.options.contact.torque * 1e-3)?;
        if self.worn.is_some() {
            s.set_f64("worn_cycles", o.worn_cycles)?;
        }
        for (prefix, run) in self.runs() {
            for m in [&run.pinion, &run.face_gear] {
                let (k, r) = m.max().ok_or(AnalysisError::Empty {
                    stage: "stress",
                    what: "fillet node",
                })?;
                let key = |what: &str| format!("{prefix}root_stress_max_{what}_{}", m.name);
                s.set_f64(format!("{prefix}root_stress_max_mpa_{}", m.name), r.sigma1)?;
                s.set_u64(key("position"), k as u64);
                s.set_f64(key("t_over_tm"), k as f64 / o.options.positions as f64)?;
                s.set_value(key("flank"), r.flank.into());
                s.set_f64_list(key("point_mm"), &[r.point.x, r.point.y, r.point.z])?;
            }
            let (k, p) = run.max_pressure();
            s.set_f64(format!("{prefix}contact_pressure_max_mpa"), p)?;
            s.set_u64(format!("{prefix}contact_pressure_max_position"), k as u64);
            s.set_f64(
                format!("{prefix}flank_face_edge_max_mm"),
                run.flank_face_edge_max_mm,
            )?;
        }
        s.set_bool("subsurface_resolved", false);
        s.set_f64("peak_memory_mb", self.peak_memory_mb)?;
        Ok(s)
    }

    /// The per-position table (see the module doc).
    pub fn table(&self) -> CsvTable {
        let mut t = CsvTable::new([
            "state",
            "position",
            "t_over_tm",
            "member",
            "flank",
            "tooth",
            "root_sigma1_mpa",
            "x_mm",
            "y_mm",
            "z_mm",
            "tooth_force_n",
            "contact_pressure_max_mpa",
        ]);
        let k_total = self.settings.options.positions as f64;
        for (_, run) in self.runs() {
            for m in [&run.pinion, &run.face_gear] {
                for (k, (roots, forces)) in m.roots.iter().zip(&m.tooth_force).enumerate() {
                    for (r, f) in roots.iter().zip(forces) {
                        t.push_row(vec![
                            CsvCell::from(run.label.as_str()),
                            (k as f64).into(),
                            (k as f64 / k_total).into(),
                            m.name.into(),
                            f64::from(r.flank).into(),
                            f64::from(r.tooth).into(),
                            r.sigma1.into(),
                            r.point.x.into(),
                            r.point.y.into(),
                            r.point.z.into(),
                            (*f).into(),
                            run.curve.positions[k].max_pressure.into(),
                        ]);
                    }
                }
            }
        }
        t
    }

    /// Root stress of `member` over the cycle, a line per tooth and state.
    fn series(&self, member: &str) -> Vec<Series> {
        let k_total = self.settings.options.positions;
        let mut out = Vec::new();
        for (j, (_, run)) in self.runs().into_iter().enumerate() {
            let m = if member == "pinion" {
                &run.pinion
            } else {
                &run.face_gear
            };
            let mut flanks: Vec<i32> = m.roots.iter().flatten().map(|r| r.flank).collect();
            flanks.sort_unstable();
            flanks.dedup();
            for (i, f) in flanks.into_iter().enumerate() {
                let pts: Vec<(f64, f64)> = m
                    .roots
                    .iter()
                    .enumerate()
                    .filter_map(|(k, r)| {
                        let x = r.iter().find(|x| x.flank == f)?;
                        Some((k as f64 / k_total as f64, x.sigma1))
                    })
                    .collect();
                let label = format!("{}, tooth {f}", run.label);
                out.push(Series::new(label, pts).with_colour(2 * i + j));
            }
        }
        out
    }

    /// Writes `summary.json`, `stress.csv`, the root-stress PNGs and the VTU files into
    /// `out` (the command's staging folder).
    pub fn write(&self, out: &Path) -> Result<(), AnalysisError> {
        self.table().write(&out.join("stress.csv"))?;
        for member in ["pinion", "face_gear"] {
            plot_lines_png(
                &out.join(format!("root_stress_{member}.png")),
                &format!(
                    "{}: {} tooth-root stress over a mesh cycle",
                    self.name,
                    member.replace('_', " ")
                ),
                "t / T_m",
                "max principal stress on the tension fillet (MPa)",
                &self.series(member),
                false,
            )?;
        }
        for (_, run) in self.runs() {
            let state = if run.label == "new" { "new" } else { "worn" };
            for m in [&run.pinion, &run.face_gear] {
                let text = stress_vtu(&m.mesh, &m.peak_field)?;
                write_atomic(
                    &out.join(format!("{}_{state}.vtu", m.name)),
                    text.as_bytes(),
                )?;
            }
        }
        self.summary()?.write(&out.join("summary.json"))?;
        Ok(())
    }
}

/// The .vtu of one member's nodal stress field.
fn stress_vtu(mesh: &MemberMesh, field: &NodalStresses) -> Result<String, AnalysisError> {
    let names = ["s_xx", "s_yy", "s_zz", "s_xy", "s_yz", "s_zx"];
    let mut fields: Vec<(&str, Vec<f64>)> = vec![
        (
            "sigma1",
            field
                .stress
                .iter()
                .map(|s| principal(s).values[0])
                .collect(),
        ),
        ("von_mises", field.stress.iter().map(von_mises).collect()),
    ];
    for (c, name) in names.iter().enumerate() {
        fields.push((name, field.stress.iter().map(|s| s[c]).collect()));
    }
    Ok(render_hex_fields(
        &mesh.nodes,
        &mesh.elements,
        &mesh.element_tooth,
        &fields,
    )?)
}
