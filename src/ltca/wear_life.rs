//! Archard wear on the loaded contact: the wear per pass of both flanks from the LTCA's
//! pressures, for the staged wear life of [`crate::wear::run_wear_with`].
//!
//! **Band integral.** A flank point crosses the loaded zone of its tooth pair once per
//! pass. If the pressure pattern $p$ of phase $\psi$ travels over flank $m$ at the
//! contact's speed $v_{c,m}$ (the speed of the contact point over that flank, from the
//! unloaded path), the point at face-width column $i$ is under pressure for the time
//! $d\eta/v_{c,m}$ per arc length of the pattern and slides $|v_{12}|$ per unit time, so
//! one pass removes (Archard, $dh = k\,p\,ds$)
//! $$\Delta h_m = \frac{k}{v_{c,m}}\int p\,|v_{12}|\,d\eta
//! \approx \frac{k}{v_{c,m}}\sum_r p_{ir}\,|v_{12}|_{ir}\,\Delta\eta,$$
//! the LTCA's form of the band form of [`crate::wear::archard`] (which it equals for a
//! Hertz pattern, $\int p\,d\eta = \tfrac{\pi}{2}p_{max}b(1 - x^2/a^2)$), with no
//! assumption on the pattern's shape: conformal worn flanks spread it, and it is
//! integrated as it is. The value belongs to the flank point where the band of phase
//! $\psi$ lies: on the pinion $(u_i, \theta_c(\psi))$, on the face gear the face-gear
//! parameters of the band's centre row. Over all positions and pairs these samples form
//! a lattice (column x phase) on each flank, interpolated bilinearly onto the wear
//! grid's nodes; nodes the lattice does not reach take no wear.

use nalgebra::Vector2;

use crate::loaded_contact::bilinear_weights;
use crate::math::bilinear::inverse_bilinear;

use super::model::LtcaModel;
use super::pressure_map::observed_pressure_map;
use super::result::LoadedCycle;
use crate::geometry::deviation::{FlankDeviation, NewFlanks};
use crate::geometry::modification::SumDeviation;
use crate::wear::{ContactReport, StageContact, WearContact, WearError, WearMap, WearRates};

static NEW_FLANKS: NewFlanks = NewFlanks;

/// The loaded contact as the contact model of a wear life.
pub struct LoadedWear<'m, 'a> {
    pub model: &'m LtcaModel<'a>,
    /// The flanks' deviation before any wear (a pinion modification), added to the
    /// wear of every stage.
    pub modification: &'m dyn FlankDeviation,
    /// The flanks and the cycle solved last (a stage and a report on the same flanks
    /// share one solve).
    pub last: Option<(WearMap, LoadedCycle)>,
}

impl<'m, 'a> LoadedWear<'m, 'a> {
    /// On unmodified flanks.
    pub fn new(model: &'m LtcaModel<'a>) -> Self {
        Self::modified(model, &NEW_FLANKS)
    }

    /// On flanks modified by `modification` before any wear.
    pub fn modified(model: &'m LtcaModel<'a>, modification: &'m dyn FlankDeviation) -> Self {
        Self {
            model,
            modification,
            last: None,
        }
    }

    /// The loaded cycle on the flanks `map`: the last one when it was solved on the
    /// same flanks (the new flanks' report and first stage, a report at a stage's end),
    /// else solved warm-started from the last one's forces (the flanks move by at most
    /// a stage's wear threshold between solves).
    fn solve(
        &mut self,
        map: &WearMap,
        stage: usize,
        cycles: f64,
    ) -> Result<&LoadedCycle, WearError> {
        if self.last.as_ref().is_some_and(|(m, _)| m == map) {
            return Ok(&self.last.as_ref().expect("checked").1);
        }
        let cycle = self
            .model
            .solve_cycle_from(
                &SumDeviation::new(self.modification, map),
                self.last.as_ref().map(|(_, c)| c),
            )
            .map_err(|e| WearError::LoadedContact {
                stage,
                cycles,
                reason: e.to_string(),
            })?;
        Ok(&self.last.insert((map.clone(), cycle)).1)
    }
}

impl WearContact for LoadedWear<'_, '_> {
    fn stage(
        &mut self,
        map: &WearMap,
        k: f64,
        stage: usize,
        cycles: f64,
    ) -> Result<StageContact, WearError> {
        let model = self.model;
        let cycle = self.solve(map, stage, cycles)?;
        Ok(StageContact::Rates(wear_per_pass(model, cycle, map, k)))
    }

    fn report(
        &mut self,
        map: &WearMap,
        stage: usize,
        cycles: f64,
    ) -> Result<Option<ContactReport>, WearError> {
        let model = self.model;
        let cycle = self.solve(map, stage, cycles)?;
        let mut report = contact_report(cycle);
        report.deviation_in_contact = deviation_in_contact(model, cycle, map);
        // Pinion tooth 0, the middle one of the meshes, is the observed pair.
        let grids: Vec<_> = (0..model.len()).map(|k| model.grid(k)).collect();
        report.pressure_map = Some(observed_pressure_map(&grids, &model.spacing, cycle, 0));
        Ok(Some(report))
    }
}

/// The figures of a loaded cycle that a wear snapshot keeps.
pub fn contact_report(cycle: &LoadedCycle) -> ContactReport {
    let km = cycle.mesh_stiffness_stats();
    ContactReport {
        mesh_stiffness_amplitude: km.relative_peak_to_peak(),
        loaded_te_peak_to_peak: cycle.loaded_te_peak_to_peak(),
        max_pressure: cycle.max_pressure(),
        max_contact_area: cycle.max_contact_area(),
        mean_mesh_stiffness: km.mean,
        loaded_rotation: cycle.positions.iter().map(|p| p.theta).collect(),
        mesh_stiffness: cycle.mesh_stiffness(),
        max_interior_pressure: cycle.max_interior_pressure(),
        max_edge_force_fraction: cycle.max_edge_force_fraction(),
        deviation_in_contact: vec![0.0; cycle.positions.len()],
        pressure_map: None,
    }
}

/// Seed 002's wear deviation at each position of `cycle` (mm): for each pair $l$ in
/// contact, $E_l$ the force-weighted mean over its loaded points of the wear depth of
/// both flanks of `map` there (pinion at the point's $(u, t)$, face gear at the opposing
/// point's $(u_s, \theta_s)$), and $e = \frac{1}{n_l}\sum_l E_l$ over the $n_l$ pairs
/// in contact.
pub fn deviation_in_contact(model: &LtcaModel<'_>, cycle: &LoadedCycle, map: &WearMap) -> Vec<f64> {
    cycle
        .positions
        .iter()
        .enumerate()
        .map(|(k, pos)| {
            let grid = model.grid(k);
            let mut per_pair = vec![(0.0f64, 0.0f64); pos.pairs.len()];
            for p in pos.points.iter().filter(|p| p.force > 0.0) {
                let g = &grid.points[p.index];
                let h = map.pinion.eval(g.u, g.t).v
                    + map
                        .face_gear
                        .eval(p.face_gear_params.x, p.face_gear_params.y)
                        .v;
                per_pair[p.band].0 += p.force * h;
                per_pair[p.band].1 += p.force;
            }
            let in_contact: Vec<f64> = per_pair
                .iter()
                .filter(|(_, f)| *f > 0.0)
                .map(|(hf, f)| hf / f)
                .collect();
            if in_contact.is_empty() {
                0.0
            } else {
                in_contact.iter().sum::<f64>() / in_contact.len() as f64
            }
        })
        .collect()
}

/// One lattice sample: its place on each flank and the wear per pass there.
#[derive(Debug, Clone, Copy)]
struct Sample {
    pinion: Vector2<f64>,
    face_gear: Option<Vector2<f64>>,
    rate_pinion: f64,
    rate_face_gear: f64,
}

/// Wear per pass on both flank grids of `map` from the loaded cycle `cycle`
/// (wear coefficient `k`, mm^2/N).
pub fn wear_per_pass(
    model: &LtcaModel<'_>,
    cycle: &LoadedCycle,
    map: &WearMap,
    k: f64,
) -> WearRates {
    let cols = model.spacing.columns;
    let d_eta = model.spacing.d_eta;
    // Lattice columns: one per (position, pair), sorted by phase.
    let mut phases: Vec<(f64, Vec<Sample>)> = Vec::new();
    for (kp, pos) in cycle.positions.iter().enumerate() {
        let grid = model.grid(kp);
        for (b, band) in grid.bands.iter().enumerate() {
            let (v1, v2) = model.path.speeds(band.phase);
            let mut w = vec![0.0; cols];
            for p in pos.points.iter().filter(|p| p.band == b && p.force > 0.0) {
                w[p.col] += p.pressure * p.sliding_speed * d_eta;
            }
            let samples = (0..cols)
                .map(|c| Sample {
                    pinion: Vector2::new(
                        model.spacing.u_first + c as f64 * model.spacing.d_xi,
                        band.centre_roll(c),
                    ),
                    face_gear: pos.centre_lines.get(b).and_then(|l| l[c]),
                    rate_pinion: if v1 > 0.0 { k * w[c] / v1 } else { 0.0 },
                    rate_face_gear: if v2 > 0.0 { k * w[c] / v2 } else { 0.0 },
                })
                .collect();
            phases.push((band.phase, samples));
        }
    }
    phases.sort_by(|a, b| a.0.total_cmp(&b.0));
    let lattice: Vec<&Vec<Sample>> = phases.iter().map(|p| &p.1).collect();
    let pinion = interpolate_lattice(
        &lattice,
        |s| Some((s.pinion, s.rate_pinion)),
        &map.pinion.u,
        &map.pinion.t,
    );
    let face_gear = interpolate_lattice(
        &lattice,
        |s| s.face_gear.map(|x| (x, s.rate_face_gear)),
        &map.face_gear.u,
        &map.face_gear.t,
    );
    (pinion, face_gear)
}

/// Bilinear interpolation over a structured lattice `columns[s][c]` of scattered
/// places in the parameter plane, at the nodes `(u[i], t[j])`: rows `[j][i]`, zero
/// where no lattice cell holds the node. Where cells overlap (bands held at a flank's
/// end by the clamp of [`super::grid`] put several phases on one place) a node takes
/// the largest of their values: independent of the cells' order and continuous in the
/// rates. (It took the last cell's value, skipping cells of all-zero rates, so a
/// node's wear jumped between a cell's value and zero when a neighbouring pair's
/// contact force crossed zero: a 1e-12 change of the torque moved 22 of the 1,681
/// pinion nodes by up to 1.7 um after one stage, and the 1.5e8-cycle wear by 5 to
/// 13 %.)
fn interpolate_lattice(
    columns: &[&Vec<Sample>],
    pick: impl Fn(&Sample) -> Option<(Vector2<f64>, f64)>,
    u: &[f64],
    t: &[f64],
) -> Vec<Vec<f64>> {
    let mut out = vec![vec![0.0f64; u.len()]; t.len()];
    for s in 1..columns.len() {
        let (a, b) = (columns[s - 1], columns[s]);
        for c in 1..a.len().min(b.len()) {
            let corners = [pick(&a[c - 1]), pick(&a[c]), pick(&b[c]), pick(&b[c - 1])];
            let Some(q) = corners.iter().copied().collect::<Option<Vec<_>>>() else {
                continue;
            };
            let x = [q[0].0, q[1].0, q[2].0, q[3].0];
            let (lo, hi) = x.iter().fold(
                (
                    Vector2::repeat(f64::INFINITY),
                    Vector2::repeat(f64::NEG_INFINITY),
                ),
                |(l, h), p| (l.inf(p), h.sup(p)),
            );
            for (j, &tj) in t.iter().enumerate() {
                if tj < lo.y || tj > hi.y {
                    continue;
                }
                for (i, &ui) in u.iter().enumerate() {
                    if ui < lo.x || ui > hi.x {
                        continue;
                    }
                    if let Some(w) = inside_weights(&x, &Vector2::new(ui, tj)) {
                        let v = w[0] * q[0].1 + w[1] * q[1].1 + w[2] * q[2].1 + w[3] * q[3].1;
                        out[j][i] = out[j][i].max(v);
                    }
                }
            }
        }
    }
    out
}

/// Bilinear weights of `p` in the quad `x` (corners in order around it), or `None`
/// when `p` lies outside.
fn inside_weights(x: &[Vector2<f64>; 4], p: &Vector2<f64>) -> Option<[f64; 4]> {
    let s = inverse_bilinear(x, p)?;
    (s.amax() <= 1.0 + 1e-9).then(|| bilinear_weights(&s))
}
