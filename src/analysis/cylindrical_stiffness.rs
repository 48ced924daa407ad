//! The cylindrical stiffness stage, `facegear cylindrical stiffness [PAIR.toml] --method potential-energy|iso6336
//! [--worn-cycles 0,2e6,6e6,1e7] [--samples N] --out DIR`.
//!
//! For a spur pair file ([`crate::gear_data::cylindrical`]; the embedded HCR seed pair
//! when left out) it writes into `DIR`:
//! - `summary.json`: `contact_ratio`, `worn_cycles`, `km_mean_n_per_m`,
//!   `km_reduction_percent` (against the new flanks), `km_min_n_per_m`,
//!   `km_max_n_per_m`, `km_peak_to_peak_n_per_m`, `wear_max_depth_gear1_um`,
//!   `wear_max_depth_gear2_um` (lists, one entry per wear state),
//!   `single_pair_max_n_per_m`, `hertz_stiffness_n_per_m` and ISO 6336's
//!   `c_prime_n_per_mm_um`, `c_prime_unloaded_n_per_mm_um`, `iso_line_load_factor`,
//!   `c_gamma_alpha_n_per_mm_um`, `c_gamma_beta_n_per_mm_um`, `iso_km_n_per_m`
//!   ($c_{\gamma\alpha} b$) side by side;
//! - `stiffness.csv`: $K(t)$ over one mesh cycle, a column per wear state;
//! - `single_pair.csv`: the single-pair stiffness along the path of contact;
//! - `wear.csv` (with worn states): the wear depth along both profiles against the
//!   roll angle and radius;
//! - `stiffness.png`: $K(t)$ over two mesh cycles, new and worn.
//!
//! `potential-energy` is [`crate::cylindrical::potential_energy`]; `iso6336` takes
//! $K(t) = c' b\,n(t)$, $n(t)$ the pairs in contact from the real profiles (no wear
//! states). Everything is computed before anything is written.

use super::AnalysisError;
use crate::cylindrical::potential_energy::Elastic;
use crate::cylindrical::{
    CylindricalGearing, IsoStiffness, MeshStiffness, PairWearState, archard_wear,
    iso6336_stiffness, mesh_stiffness, single_pair_path,
};
use crate::gear_data::CylindricalPair;
use crate::io::csv_table::CsvTable;
use crate::io::plot::{Series, plot_lines_png};
use crate::io::summary::Summary;
use std::path::Path;

/// Points of the path of contact in `single_pair.csv` and of the wear profile.
const PATH_POINTS: usize = 201;

/// The stiffness method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum StiffnessMethod {
    /// Potential energy of the teeth (Hertz, bending, shear, compression) and the
    /// fillet foundation, per pair over the path.
    PotentialEnergy,
    /// ISO 6336-1 method B: c' per pair, c_gamma_alpha mean.
    #[value(name = "iso6336")]
    Iso6336,
}

/// One wear state's results.
#[derive(Debug, Clone)]
pub struct StiffnessState {
    pub cycles: f64,
    pub wear: Option<PairWearState>,
    pub mesh: MeshStiffness,
    /// `(s mm, k N/mm)` along the path.
    pub single: Vec<(f64, f64)>,
}

/// Everything `cylindrical stiffness` writes.
#[derive(Debug, Clone)]
pub struct CylindricalStiffnessReport {
    pub pair_name: String,
    pub method: StiffnessMethod,
    pub contact_ratio: f64,
    pub hertz_stiffness: f64,
    pub iso: IsoStiffness,
    pub face_width: f64,
    /// Mean stiffness of the new flanks (N/mm): the reference of the reductions.
    pub km_new: f64,
    /// Base radii of gear 1 and gear 2 (mm).
    pub base_radii: [f64; 2],
    pub states: Vec<StiffnessState>,
}

impl CylindricalStiffnessReport {
    /// Computes every state (nothing is written).
    pub fn compute(
        pair: &CylindricalPair,
        method: StiffnessMethod,
        worn_cycles: &[f64],
        samples: usize,
    ) -> Result<Self, AnalysisError> {
        let check = |reason: String| AnalysisError::Input {
            stage: "cylindrical stiffness",
            reason,
        };
        super::limits::check_worn_states(worn_cycles)?;
        super::limits::check_count("samples", samples, 2, super::limits::MAX_SAMPLES)?;
        super::budget::check_spur_stiffness_memory(samples, worn_cycles.len())?;
        if method == StiffnessMethod::Iso6336 && worn_cycles.iter().any(|&c| c > 0.0) {
            return Err(check(
                "`worn_cycles`: ISO 6336 has no wear states; use the potential-energy method"
                    .into(),
            ));
        }
        let gearing = CylindricalGearing::try_new(pair)?;
        let eps = gearing.contact_ratio();
        let iso = iso6336_stiffness(pair, eps);
        let b = pair.pair.face_width_mm;
        let mut states = Vec::with_capacity(worn_cycles.len());
        for &cycles in worn_cycles {
            let wear = if cycles > 0.0 {
                Some(archard_wear(&gearing, pair, cycles, PATH_POINTS)?)
            } else {
                None
            };
            let w = wear.as_ref().map(|w| &w.profiles);
            let pw = [w.map(|p| &p[0]), w.map(|p| &p[1])];
            let (mesh, single) = match method {
                StiffnessMethod::PotentialEnergy => (
                    mesh_stiffness(&gearing, pw, samples),
                    single_pair_path(&gearing, pw, PATH_POINTS),
                ),
                StiffnessMethod::Iso6336 => {
                    // c' b per pair in contact, the pair count from the geometry.
                    let single = iso.c_prime * b * 1e3;
                    let mut m = mesh_stiffness(&gearing, pw, samples);
                    m.k = m.pairs.iter().map(|&n| single * n as f64).collect();
                    let path = (0..PATH_POINTS)
                        .map(|i| {
                            let f = i as f64 / (PATH_POINTS - 1) as f64;
                            (
                                gearing.s_start + f * (gearing.s_end - gearing.s_start),
                                single,
                            )
                        })
                        .collect();
                    (m, path)
                }
            };
            states.push(StiffnessState {
                cycles,
                wear,
                mesh,
                single,
            });
        }
        let km_new = match states.iter().find(|s| s.cycles == 0.0) {
            Some(s) => s.mesh.stats().mean,
            None => mesh_stiffness(&gearing, [None, None], samples).stats().mean,
        };
        Ok(Self {
            km_new,
            base_radii: gearing.gears.each_ref().map(|g| g.profile.base_radius),
            pair_name: pair.name.clone(),
            method,
            contact_ratio: eps,
            hertz_stiffness: Elastic::of(&gearing).hertz_stiffness(),
            iso,
            face_width: b,
            states,
        })
    }

    /// The flat summary.
    pub fn summary(&self) -> Result<Summary, AnalysisError> {
        let km0 = self.km_new;
        let list = |f: &dyn Fn(&StiffnessState) -> f64| -> Vec<f64> {
            self.states.iter().map(f).collect()
        };
        let mut s = Summary::new();
        s.set_str("pair_name", self.pair_name.clone()).set_str(
            "method",
            match self.method {
                StiffnessMethod::PotentialEnergy => "potential-energy",
                StiffnessMethod::Iso6336 => "iso6336",
            },
        );
        s.set_f64("contact_ratio", self.contact_ratio)?
            .set_f64("hertz_stiffness_n_per_m", self.hertz_stiffness * 1e3)?
            .set_f64(
                "single_pair_max_n_per_m",
                self.states[0]
                    .single
                    .iter()
                    .map(|p| p.1)
                    .fold(0.0, f64::max)
                    * 1e3,
            )?
            .set_f64("c_prime_n_per_mm_um", self.iso.c_prime)?
            .set_f64("c_prime_unloaded_n_per_mm_um", self.iso.c_prime_unloaded)?
            .set_f64("iso_line_load_factor", self.iso.line_load_factor)?
            .set_f64("c_gamma_alpha_n_per_mm_um", self.iso.c_gamma_alpha)?
            .set_f64("c_gamma_beta_n_per_mm_um", self.iso.c_gamma_beta)?
            .set_f64(
                "iso_km_n_per_m",
                self.iso.c_gamma_alpha * self.face_width * 1e6,
            )?
            .set_f64_list("worn_cycles", &list(&|st| st.cycles))?
            .set_f64_list("km_mean_n_per_m", &list(&|st| st.mesh.stats().mean * 1e3))?
            .set_f64_list(
                "km_reduction_percent",
                &list(&|st| (1.0 - st.mesh.stats().mean / km0) * 100.0),
            )?
            .set_f64_list("km_min_n_per_m", &list(&|st| st.mesh.stats().min * 1e3))?
            .set_f64_list("km_max_n_per_m", &list(&|st| st.mesh.stats().max * 1e3))?
            .set_f64_list(
                "km_peak_to_peak_n_per_m",
                &list(&|st| st.mesh.stats().peak_to_peak() * 1e3),
            )?;
        for (i, key) in ["wear_max_depth_gear1_um", "wear_max_depth_gear2_um"]
            .into_iter()
            .enumerate()
        {
            s.set_f64_list(
                key,
                &list(&|st| {
                    st.wear
                        .as_ref()
                        .map_or(0.0, |w| w.profiles[i].max_depth() * 1e3)
                }),
            )?;
        }
        Ok(s)
    }

    /// Writes `summary.json`, `stiffness.csv`, `single_pair.csv` and `stiffness.png`
    /// into `dir` (which must exist).
    pub fn write(&self, dir: &Path) -> Result<(), AnalysisError> {
        let summary = self.summary()?;
        let label = |c: f64| format!("{c:e}").replace('.', "p");
        let mut header = vec!["t_mesh_cycles".to_string(), "pairs_in_contact".to_string()];
        header.extend(
            self.states
                .iter()
                .map(|s| format!("k_n_per_m_cycles_{}", label(s.cycles))),
        );
        let mut table = CsvTable::new(header);
        let first = &self.states[0].mesh;
        for (i, &t) in first.t.iter().enumerate() {
            let mut row = vec![t, first.pairs[i] as f64];
            row.extend(self.states.iter().map(|s| s.mesh.k[i] * 1e3));
            table.push_nums(&row);
        }
        let mut header = vec!["s_mm".to_string()];
        header.extend(
            self.states
                .iter()
                .map(|s| format!("k_n_per_m_cycles_{}", label(s.cycles))),
        );
        let mut single = CsvTable::new(header);
        for (i, &(s, _)) in self.states[0].single.iter().enumerate() {
            let mut row = vec![s];
            row.extend(self.states.iter().map(|st| st.single[i].1 * 1e3));
            single.push_nums(&row);
        }
        let series: Vec<Series> = self
            .states
            .iter()
            .map(|st| {
                let n = st.mesh.t.len();
                let pts = (0..2 * n)
                    .map(|j| (j as f64 / n as f64, st.mesh.k[j % n] * 1e3))
                    .collect();
                let name = if st.cycles == 0.0 {
                    "new".to_string()
                } else {
                    format!("worn, {:e} cycles", st.cycles)
                };
                Series::new(name, pts)
            })
            .collect();
        let mut wear = CsvTable::new(["cycles", "gear", "roll_angle_rad", "radius_mm", "depth_um"]);
        for st in &self.states {
            let Some(w) = &st.wear else { continue };
            for (i, prof) in w.profiles.iter().enumerate() {
                let rb = self.base_radii[i];
                for (t, h) in prof.theta.iter().zip(&prof.depth) {
                    let r = rb * (1.0 + t * t).sqrt();
                    wear.push_nums(&[st.cycles, (i + 1) as f64, *t, r, h * 1e3]);
                }
            }
        }
        summary.write(&dir.join("summary.json"))?;
        if self.states.iter().any(|s| s.wear.is_some()) {
            wear.write(&dir.join("wear.csv"))?;
        }
        table.write(&dir.join("stiffness.csv"))?;
        single.write(&dir.join("single_pair.csv"))?;
        plot_lines_png(
            &dir.join("stiffness.png"),
            &format!("Mesh stiffness K(t), {}", self.pair_name),
            "mesh cycles",
            "K (N/m)",
            &series,
            false,
        )?;
        Ok(())
    }
}
