//! The steady forced response of seed
//! 000's two-shaft rotor ([`crate::rotor::response`]) carrying the pair's gears (teeth,
//! module, pressure and helix angle, face width, bores; shafts, bearings and damping of
//! seed 000) at the pair's operating point.
//!
//! **Excitation.** By default $k_m(t)$ and the unloaded transmission error $e(t)$ of every
//! sample of the hunting period come from the spur LTCA
//! ([`crate::rotor::MeshExcitation::from_hunting_ltca`]) with the pair file's pitch
//! errors times S (a pair file without pitch errors gets ISO 1328-1 class 6 sets,
//! SplitMix64 seeds 1 and 2; S = 0: none) and flank modifications. `--stiffness pe`
//! takes the potential-energy $K(t)$ with those pitch errors on each mesh cycle
//! (helical pairs need it: the LTCA is transverse); it has no wear life.
//!
//! **Wear life** (`--cycles`): the LTCA is redone on the teeth worn by
//! [`crate::cylindrical::wear_life`] at each count, and the response with it: the
//! dynamic load coefficient per wear state (the seed's figure 10). With
//! `--dynamic-wear` the wear of each stage takes the tooth forces times $F_d(t)/W$ of
//! that stage's response (seed 000's dynamic wear model).
//!
//! Writes `summary.json` (keys `natural_frequencies_hz` (list),
//! `dynamic_load_coefficient` and `dte_rms_um_per_state` (lists over the states: new,
//! then each count), `dte_rms_um` (of the last state, whose DTE and spectrum are
//! written), `cycles` (0 for new), `c_wear` (driving gear, per state), `periods`,
//! `static_mesh_force_n`, `f_m_hz`, `f_ht_hz`, `f_ap_hz`, `f_s1_hz`, `f_s2_hz`),
//! `states.csv` (per state), `dte.csv` (time, k_m, e, DTE, F_d of the last state),
//! `dte_spectrum.csv` and `dte.png`, `dte_spectrum.png`, `dlc.png`.

use super::AnalysisError;
use crate::cylindrical::CylindricalGearing;
use crate::cylindrical::ltca::SpurLtcaOptions;
use crate::cylindrical::spur_life::{SpurLife, with_default_pitch_errors};
use crate::cylindrical::wear_life::check_cycles;
use crate::excitation::pitch_error::transverse_angles;
use crate::gear_data::CylindricalPair;
use crate::gear_data::cylindrical::GearIndex;
use crate::io::csv_table::CsvTable;
use crate::io::plot::{Series, plot_lines_png};
use crate::io::summary::Summary;
use crate::rotor::{
    ForcedResponse, GearedRotor, MeshExcitation, ResponseSettings, forced_response,
};
use crate::signal::{Detrend, Window, amplitude_spectrum};
use std::path::Path;

/// The mesh stiffness of the geared rotor.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum RotorStiffness {
    /// The spur LTCA over the hunting period (FE influence coefficients).
    #[default]
    Ltca,
    /// The potential-energy mesh stiffness.
    Pe,
}

/// Options of the geared-rotor response; [`Default`]: the LTCA excitation at 32
/// positions per mesh cycle on 8 x 16 x 3 elements per tooth, the pair's pitch errors
/// as they are, new flanks only.
#[derive(Debug, Clone, PartialEq)]
pub struct RotorOptions {
    /// Scale of the pitch deviations (0: none).
    pub pitch_error_scale: f64,
    /// Wear states: cycle counts of the gear `operating.at`, ascending (LTCA only).
    pub cycles: Vec<f64>,
    pub stiffness: RotorStiffness,
    /// Samples per mesh cycle (LTCA positions per mesh cycle).
    pub samples_per_mesh: usize,
    /// The LTCA model (its teeth and density).
    pub ltca: SpurLtcaOptions,
    /// Wear under the dynamic mesh force of each stage's response.
    pub dynamic_wear: bool,
}

impl Default for RotorOptions {
    fn default() -> Self {
        Self {
            pitch_error_scale: 1.0,
            cycles: Vec::new(),
            stiffness: RotorStiffness::Ltca,
            samples_per_mesh: 32,
            ltca: SpurLtcaOptions::default(),
            dynamic_wear: false,
        }
    }
}

/// One wear state's response.
#[derive(Debug, Clone)]
pub struct RotorState {
    /// Cycles (0: new) and the driving gear's wear non-uniformity c_wear.
    pub cycles: f64,
    pub c_wear: f64,
    pub response: ForcedResponse,
}

/// The forced response of seed 000's geared rotor carrying a pair, per wear state.
#[derive(Debug, Clone)]
pub struct CylindricalRotorReport {
    pub pair_name: String,
    pub options: RotorOptions,
    pub states: Vec<RotorState>,
}

impl CylindricalRotorReport {
    /// Computes every state's response (nothing is written).
    pub fn compute(pair: &CylindricalPair, o: &RotorOptions) -> Result<Self, AnalysisError> {
        let ltca = o.stiffness == RotorStiffness::Ltca;
        let input = |reason: &str| AnalysisError::Input {
            stage: "cylindrical rotor",
            reason: reason.into(),
        };
        super::limits::check_pitch_error_scale(o.pitch_error_scale)?;
        super::limits::check_count(
            "samples_per_mesh",
            o.samples_per_mesh,
            4,
            super::limits::MAX_SAMPLES,
        )?;
        if ltca {
            super::budget::check_spur_memory("cylindrical rotor", &o.ltca)?;
        }
        if o.dynamic_wear && o.cycles.is_empty() {
            return Err(input(
                "the dynamic wear (`dynamic_wear`) needs wear cycles (`cycles`)",
            ));
        }
        if !o.cycles.is_empty() {
            if !ltca {
                return Err(input(
                    "wear cycles (`cycles`) need the LTCA stiffness (the wear life runs on it)",
                ));
            }
            check_cycles(&o.cycles)?;
        }
        let pair = with_default_pitch_errors(pair);
        let mut rotor = GearedRotor::seed_000();
        rotor.teeth = [pair.gear1.teeth, pair.gear2.teeth];
        rotor.normal_module = pair.module();
        rotor.pressure_angle = pair.pressure_angle();
        rotor.helix_angle = pair.helix_angle();
        rotor.face_width = pair.pair.face_width_mm;
        rotor.bore_radii = [pair.gear1.bore_radius_mm, pair.gear2.bore_radius_mm];
        let settings = ResponseSettings {
            speed_rpm: pair.speed(GearIndex::Gear1) * 60.0 / std::f64::consts::TAU,
            torque_nm: pair.torque(GearIndex::Gear1) * 1e-3,
            ..ResponseSettings::seed_000()
        };
        let mut states = Vec::new();
        if ltca {
            let options = o.ltca;
            let life = SpurLife::new(&pair, &options, o.samples_per_mesh, o.pitch_error_scale)?;
            if !o.cycles.is_empty() {
                // The wear data are checked before the first response.
                life.wear_params(&pair)?;
            }
            let new = life
                .setup
                .solve(&life.model, &life.gaps, life.setup.meshes)?;
            let response =
                forced_response(&rotor, &MeshExcitation::from_hunting_ltca(&new)?, &settings)?;
            states.push(RotorState {
                cycles: 0.0,
                c_wear: 0.0,
                response,
            });
            if !o.cycles.is_empty() {
                let worn = if o.dynamic_wear {
                    let dynamic = |l: &crate::cylindrical::ltca_hunting::HuntingLtca| {
                        let exc =
                            MeshExcitation::from_hunting_ltca(l).map_err(|e| e.to_string())?;
                        let r =
                            forced_response(&rotor, &exc, &settings).map_err(|e| e.to_string())?;
                        Ok(r.mesh_force
                            .iter()
                            .map(|f| f / r.static_mesh_force)
                            .collect())
                    };
                    life.dynamic_life(&pair, &o.cycles, dynamic, |_| {})?
                } else {
                    life.life(&pair, &o.cycles, |_| {})?
                };
                for r in &worn.reports {
                    let exc = MeshExcitation::from_hunting_ltca(&r.ltca)?;
                    states.push(RotorState {
                        cycles: r.cycles,
                        c_wear: r.c_wear[0],
                        response: forced_response(&rotor, &exc, &settings)?,
                    });
                }
            }
        } else {
            let gearing = CylindricalGearing::try_new(&pair)?;
            let mut exc = MeshExcitation::potential_energy(&gearing, o.samples_per_mesh)?;
            if o.pitch_error_scale != 0.0 {
                // `with_default_pitch_errors` gave both gears a set.
                let set = |g: GearIndex| -> Result<_, AnalysisError> {
                    crate::cylindrical::pair_errors::pitch_deviations(&pair, g)?.ok_or(
                        AnalysisError::Input {
                            stage: "pitch errors",
                            reason: format!("{g:?} has no pitch deviations"),
                        },
                    )
                };
                let (s1, s2) = (set(GearIndex::Gear1)?, set(GearIndex::Gear2)?);
                let (at, bb) = transverse_angles(rotor.pressure_angle, rotor.helix_angle);
                exc = exc.with_pitch_errors(&s1, &s2, at, bb, o.pitch_error_scale)?;
            }
            states.push(RotorState {
                cycles: 0.0,
                c_wear: 0.0,
                response: forced_response(&rotor, &exc, &settings)?,
            });
        }
        Ok(Self {
            pair_name: pair.name.clone(),
            options: o.clone(),
            states,
        })
    }

    /// The summary keys and the tables `states.csv`, `dte.csv`, `dte_spectrum.csv`.
    #[allow(clippy::type_complexity)]
    fn render(&self) -> Result<(Summary, [CsvTable; 3], crate::signal::Spectrum), AnalysisError> {
        let states = &self.states;
        let Some(last) = states.last() else {
            return Err(AnalysisError::Empty {
                stage: "rotor response",
                what: "state",
            });
        };
        let r = &last.response;
        let spec =
            amplitude_spectrum(&r.dte, r.sample_rate_hz, Window::Rectangular, Detrend::Mean)?;
        let list = |f: &dyn Fn(&RotorState) -> f64| -> Vec<f64> { states.iter().map(f).collect() };
        let mut s = Summary::new();
        s.set_f64_list("natural_frequencies_hz", &r.natural_frequencies_hz)?
            .set_f64_list(
                "dynamic_load_coefficient",
                &list(&|x| x.response.dynamic_load_coefficient),
            )?
            .set_f64("dte_rms_um", r.dte_rms() * 1e3)?
            .set_f64_list(
                "dte_rms_um_per_state",
                &list(&|x| x.response.dte_rms() * 1e3),
            )?
            .set_f64_list("cycles", &list(&|x| x.cycles))?
            .set_f64_list("c_wear", &list(&|x| x.c_wear))?
            .set_f64_list("periods", &list(&|x| x.response.periods as f64))?
            .set_f64("static_mesh_force_n", r.static_mesh_force)?
            .set_f64("f_m_hz", r.hunting.f_m_hz)?
            .set_f64("f_ht_hz", r.hunting.f_ht_hz)?
            .set_f64("f_ap_hz", r.hunting.f_ap_hz)?
            .set_f64("f_s1_hz", r.hunting.f_s1_hz)?
            .set_f64("f_s2_hz", r.hunting.f_s2_hz)?
            .set_f64("pitch_error_scale", self.options.pitch_error_scale)?;
        s.set_str(
            "stiffness",
            match self.options.stiffness {
                RotorStiffness::Ltca => "ltca",
                RotorStiffness::Pe => "pe",
            },
        );
        s.set_bool("dynamic_wear", self.options.dynamic_wear);
        let mut table_states = CsvTable::new([
            "cycles",
            "dynamic_load_coefficient",
            "dte_rms_um",
            "c_wear",
            "periods",
        ]);
        for x in states {
            table_states.push_nums(&[
                x.cycles,
                x.response.dynamic_load_coefficient,
                x.response.dte_rms() * 1e3,
                x.c_wear,
                x.response.periods as f64,
            ]);
        }
        let mut table = CsvTable::new(["t_s", "k_m_n_per_mm", "e_um", "dte_um", "f_d_n"]);
        for i in 0..r.time.len() {
            table.push_nums(&[
                r.time[i],
                r.stiffness[i],
                r.error[i] * 1e3,
                r.dte[i] * 1e3,
                r.mesh_force[i],
            ]);
        }
        let mut spectrum = CsvTable::new(["f_hz", "dte_um"]);
        for (f, a) in spec.frequencies.iter().zip(&spec.amplitudes) {
            spectrum.push_nums(&[*f, a * 1e3]);
        }
        Ok((s, [table_states, table, spectrum], spec))
    }

    /// The summary keys (see the module doc).
    pub fn summary(&self) -> Result<Summary, AnalysisError> {
        Ok(self.render()?.0)
    }

    /// Writes every file into `dir` (which must exist).
    pub fn write(&self, dir: &Path) -> Result<(), AnalysisError> {
        let (s, [table_states, table, spectrum], spec) = self.render()?;
        let states = &self.states;
        let r = &states[states.len() - 1].response;
        s.write(&dir.join("summary.json"))?;
        table_states.write(&dir.join("states.csv"))?;
        table.write(&dir.join("dte.csv"))?;
        spectrum.write(&dir.join("dte_spectrum.csv"))?;
        let pts = r
            .time
            .iter()
            .zip(&r.dte)
            .map(|(t, d)| (*t, d * 1e3))
            .collect();
        plot_lines_png(
            &dir.join("dte.png"),
            &format!("DTE over the hunting-tooth period, {}", self.pair_name),
            "t (s)",
            "DTE (um)",
            &[Series::new("DTE", pts)],
            false,
        )?;
        let f_top = 3.5 * r.hunting.f_m_hz;
        let pts = spec
            .frequencies
            .iter()
            .zip(&spec.amplitudes)
            .filter(|(f, _)| **f <= f_top)
            .map(|(f, a)| (*f, a * 1e3))
            .collect();
        let marks = (1..=3)
            .map(|k| (k as f64 * r.hunting.f_m_hz, 0.0))
            .chain([
                (r.hunting.f_s1_hz, 0.0),
                (r.hunting.f_ht_hz, 0.0),
                (r.hunting.f_ap_hz, 0.0),
            ])
            .collect();
        plot_lines_png(
            &dir.join("dte_spectrum.png"),
            &format!(
                "DTE spectrum (markers: f_ht, f_ap, f_s1, k f_m), {}",
                self.pair_name
            ),
            "f (Hz)",
            "DTE amplitude (um)",
            &[
                Series::new("DTE", pts),
                Series::new("f_ht, f_ap, f_s1, f_m, 2 f_m, 3 f_m", marks).with_markers(),
            ],
            false,
        )?;
        plot_lines_png(
            &dir.join("dlc.png"),
            &format!(
                "Dynamic load coefficient over the wear life, {}",
                self.pair_name
            ),
            "cycles",
            "max F_d / W",
            &[Series::new(
                "dynamic load coefficient",
                states
                    .iter()
                    .map(|x| (x.cycles, x.response.dynamic_load_coefficient))
                    .collect(),
            )
            .with_markers()],
            false,
        )?;
        Ok(())
    }
}
