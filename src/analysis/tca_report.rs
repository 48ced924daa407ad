//! The TCA step: `facegear tca` and the TCA part of `facegear run`.
//!
//! Files: `summary.json`, `tca.csv` (one row per position), `tca_contact_pattern.png`
//! (path and unloaded ellipses over the face-gear flank, radius x height, from L1 to
//! L2) and `tca_transmission_error.png`.

use super::AnalysisError;
use crate::geometry::FaceGearDrive;
use crate::geometry::face_gear::radius_of;
use crate::io::csv_table::{CsvCell, CsvTable};
use crate::io::plot::{Series, plot_lines_png};
use crate::io::summary::Summary;
use crate::math::SeriesStats;
use crate::tca::TcaOptions;
use crate::tca::path::{EdgeContact, TcaResult};
use crate::tca::placement::MeshPlacement;
use std::f64::consts::PI;
use std::path::Path;

use crate::math::ARCSEC_PER_RAD;

/// The position whose contact ellipse the summary reports: the middle one, or where it
/// is edge contact at a face-gear edge (a sharp edge has no Hertz ellipse,
/// [`crate::tca::edge_contact`]) the surface contact nearest it (the earlier of two
/// as near); `None` when the whole path is edge contact, and the summary's ellipse
/// keys are then absent rather than 0.
fn ellipse_position(pos: &[crate::tca::path::TcaPosition]) -> Option<usize> {
    let middle = pos.len() / 2;
    let surface = |k: &usize| {
        !matches!(
            pos[*k].edge,
            Some(EdgeContact::FaceGearInner | EdgeContact::FaceGearOuter)
        )
    };
    (0..pos.len())
        .filter(surface)
        .min_by_key(|k| (k.abs_diff(middle), *k))
}

/// The TCA of a drive with the data for its files.
#[derive(Debug, Clone)]
pub struct TcaReport {
    pub drive: FaceGearDrive,
    pub result: TcaResult,
}

/// The TCA of `drive` (its pinion modifications applied) after the options' ranges and
/// the memory budget are checked: the one entry of [`TcaReport::compute`] and
/// [`super::FaceGearAnalysis::tca`].
pub(crate) fn checked_tca(
    drive: &FaceGearDrive,
    options: &TcaOptions,
) -> Result<TcaResult, AnalysisError> {
    options.validate(drive)?;
    super::budget::check_tca_memory(options.positions)?;
    Ok(super::modified_tca(drive, options)?)
}

impl TcaReport {
    /// Runs the TCA.
    pub fn compute(drive: &FaceGearDrive, options: &TcaOptions) -> Result<Self, AnalysisError> {
        Ok(Self {
            drive: drive.clone(),
            result: checked_tca(drive, options)?,
        })
    }

    /// Height of a face-gear point above the pitch surface (toward the tooth tip), mm.
    fn height(&self, p: &nalgebra::Point3<f64>) -> f64 {
        self.drive.shaper.pitch_radius
            - crate::geometry::face_gear::height_of(p, self.drive.motion.shaft_angle)
    }

    /// The summary keys.
    pub fn summary(&self) -> Result<Summary, AnalysisError> {
        let r = &self.result;
        let pos = &r.positions;
        let te: Vec<f64> = pos
            .iter()
            .map(|p| p.transmission_error * ARCSEC_PER_RAD)
            .collect();
        let radii: Vec<f64> = pos.iter().map(|p| p.state.face_gear_radius).collect();
        let mid = ellipse_position(pos).map(|k| &pos[k].state);
        let fold = |v: &[f64], f: fn(f64, f64) -> f64, init: f64| v.iter().copied().fold(init, f);
        let (te_stats, radius) = (SeriesStats::of(&te), SeriesStats::of(&radii));
        let m = &r.options.misalignment;
        let mut s = Summary::new();
        s.set_bool("edge_contact", r.edge_contact)
            .set_u64("positions", pos.len() as u64)
            .set_str("path_start_limit", r.start_limit.name())
            .set_str("path_end_limit", r.end_limit.name())
            .set_str(
                "flank_side",
                match r.options.side {
                    crate::geometry::curve::Side::PlusX => "plus_x",
                    crate::geometry::curve::Side::MinusX => "minus_x",
                },
            );
        for (k, v) in [
            ("te_max_abs_arcsec", fold(&te, |a, b| a.max(b.abs()), 0.0)),
            ("te_peak_to_peak_arcsec", te_stats.peak_to_peak()),
            ("contact_radius_mean_mm", radius.mean),
            ("contact_radius_min_mm", radius.min),
            ("contact_radius_max_mm", radius.max),
            ("contact_ratio", r.contact_ratio),
            ("phi1_start_deg", r.phi1_start.to_degrees()),
            ("phi1_end_deg", r.phi1_end.to_degrees()),
            (
                "sliding_speed_max_mm_s",
                pos.iter()
                    .map(|p| p.state.sliding_speed)
                    .fold(0.0, f64::max),
            ),
            ("de_mm", m.offset),
            ("dq_mm", m.face_gear_axial),
            ("dgamma_deg", m.shaft_angle.to_degrees()),
            ("pinion_axial_shift_mm", m.pinion_axial),
            ("approach_mm", r.options.approach),
        ] {
            s.set_f64(k, v)?;
        }
        if let Some(mid) = mid {
            for (k, v) in [
                ("ellipse_major_mm", mid.unloaded_major),
                ("ellipse_minor_mm", mid.unloaded_minor),
                ("hertz_a_mm", mid.hertz.a),
                ("hertz_b_mm", mid.hertz.b),
                ("hertz_pmax_mpa", mid.hertz.p_max),
                ("normal_force_n", mid.normal_force),
                ("relative_curvature_1_per_mm", mid.relative_curvatures.0),
                ("relative_curvature_2_per_mm", mid.relative_curvatures.1),
            ] {
                s.set_f64(k, v)?;
            }
        }
        Ok(s)
    }

    pub fn table(&self) -> CsvTable {
        let mut t = CsvTable::new([
            "phi1_deg",
            "te_arcsec",
            "x2_mm",
            "y2_mm",
            "z2_mm",
            "radius_mm",
            "height_mm",
            "x1_mm",
            "y1_mm",
            "z1_mm",
            "ellipse_major_mm",
            "ellipse_minor_mm",
            "hertz_a_mm",
            "hertz_b_mm",
            "hertz_pmax_mpa",
            "normal_force_n",
            "sliding_speed_mm_s",
            "rolling_speed_mm_s",
            "relative_curvature_1_per_mm",
            "relative_curvature_2_per_mm",
            "edge",
        ]);
        for p in &self.result.positions {
            let s = &p.state;
            let mut row: Vec<CsvCell> = [
                s.solution.phi1.to_degrees(),
                p.transmission_error * ARCSEC_PER_RAD,
                s.point_s2.x,
                s.point_s2.y,
                s.point_s2.z,
                s.face_gear_radius,
                self.height(&s.point_s2),
                s.point_s1.x,
                s.point_s1.y,
                s.point_s1.z,
                s.unloaded_major,
                s.unloaded_minor,
                s.hertz.a,
                s.hertz.b,
                s.hertz.p_max,
                s.normal_force,
                s.sliding_speed,
                s.rolling_speed,
                s.relative_curvatures.0,
                s.relative_curvatures.1,
            ]
            .into_iter()
            .map(CsvCell::Num)
            .collect();
            row.push(CsvCell::Text(
                p.edge.map_or("none", EdgeContact::name).into(),
            ));
            t.push_row(row);
        }
        t
    }

    /// Contact pattern: flank outline (radius x height) and the path with ellipses.
    fn pattern_series(&self) -> Result<Vec<Series>, AnalysisError> {
        let d = &self.drive;
        let side = self.result.options.side;
        let pl = MeshPlacement::new(d, &self.result.options.misalignment);
        let (l1, l2) = (d.l1.radius, d.l2.radius * (1.0 - 1e-9));
        let top = d.shaper.pitch_radius - d.top_land_height();
        // Lower edge of the working flank: the end of the shaper's working involute.
        let involute = d.face_gear_involute(side);
        let mut lower = Vec::new();
        for i in 0..=40 {
            let r = l1 + (l2 - l1) * f64::from(i) / 40.0;
            let u = d.axial_at_radius(&involute, r, d.shaper.theta_junction, r)?;
            let p = involute.generate(u, d.shaper.theta_junction)?.surface.point;
            lower.push((radius_of(&p), self.height(&p)));
        }
        let mut outline = lower.clone();
        outline.push((l2, top));
        outline.push((l1, top));
        outline.push(lower[0]);
        let fg = &d.pair.face_gear;
        let mut series = vec![
            Series::new("working flank, L1 to L2", outline).with_colour(7),
            Series::new(
                "face width",
                vec![
                    (fg.inner_radius_mm, lower[0].1),
                    (fg.inner_radius_mm, top),
                    (fg.outer_radius_mm, top),
                    (fg.outer_radius_mm, lower[lower.len() - 1].1),
                ],
            )
            .with_colour(0),
        ];
        let path: Vec<(f64, f64)> = self
            .result
            .positions
            .iter()
            .map(|p| (p.state.face_gear_radius, self.height(&p.state.point_s2)))
            .collect();
        series.push(Series::new("path of contact", path).with_colour(3));
        let step = (self.result.positions.len() / 10).max(1);
        for (k, p) in self.result.positions.iter().step_by(step).enumerate() {
            let s = &p.state;
            let (a, b) = (s.unloaded_major / 2.0, s.unloaded_minor / 2.0);
            let pts = (0..=48)
                .map(|i| {
                    let t = 2.0 * PI * f64::from(i) / 48.0;
                    let q = s.solution.point
                        + s.major_axis * (a * t.cos())
                        + s.minor_axis * (b * t.sin());
                    let q2 = pl.fixed_to_face_gear(&q, s.solution.phi2());
                    (radius_of(&q2), self.height(&q2))
                })
                .collect();
            let label = if k == 0 {
                format!(
                    "unloaded ellipses (approach {} mm)",
                    self.result.options.approach
                )
            } else {
                String::new()
            };
            series.push(Series::new(label, pts).with_colour(1));
        }
        Ok(series)
    }

    /// Writes every file into `out` (which must exist).
    pub fn write(&self, out: &Path) -> Result<(), AnalysisError> {
        let summary = self.summary()?;
        let table = self.table();
        let pattern = self.pattern_series()?;
        table.write(&out.join("tca.csv"))?;
        let name = &self.drive.pair.name;
        plot_lines_png(
            &out.join("tca_contact_pattern.png"),
            &format!("{name}: contact pattern on the face-gear flank"),
            "face-gear radius (mm)",
            "height above the pitch plane (mm)",
            &pattern,
            false,
        )?;
        let path_te: Vec<(f64, f64)> = self
            .result
            .positions
            .iter()
            .map(|p| {
                (
                    p.state.solution.phi1.to_degrees(),
                    p.transmission_error * ARCSEC_PER_RAD,
                )
            })
            .collect();
        let cycle: Vec<(f64, f64)> = self
            .result
            .cycle_te
            .iter()
            .map(|(phi, te)| (phi.to_degrees(), te * ARCSEC_PER_RAD))
            .collect();
        plot_lines_png(
            &out.join("tca_transmission_error.png"),
            &format!("{name}: transmission error"),
            "pinion angle (deg)",
            "transmission error (arcsec)",
            &[
                Series::new("reference tooth pair", path_te),
                Series::new("mesh cycle (pair in contact)", cycle),
            ],
            false,
        )?;
        summary.write(&out.join("summary.json"))?;
        Ok(())
    }
}
