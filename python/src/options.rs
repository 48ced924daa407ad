//! The Python keywords of every stage as the library's options structs, in one place.
//!
//! Each builder takes the keywords a stage method takes (`None`: the command line's
//! default, which is the library's) and returns the Rust options. The ranges are the
//! library's: the options structs' `validate()` where the library has one
//! ([`LoadedContactOptions::validate`], [`StiffnessSettings::validate`],
//! [`DynamicsSettings::validate`]), else its checks
//! ([`facegear::analysis::limits::check_count`], `check_real`, `check_list`). A refusal
//! is an [`OptionError`](crate::errors::OptionError) naming the Python keyword: the
//! settings' field names are mapped by [`keyword`].

use crate::errors::OptionError;
use facegear::analysis::limits::{
    MAX_STIFFNESS_POSITIONS, SettingError, check_count, check_list, check_loaded_teeth, check_real,
};
use facegear::analysis::options::{
    DEFAULT_APPROACH, DEFAULT_CCX_TIMEOUT_S, ExcitationError, GridDensity, HuntingTooth,
    Integrator, LocalContact, MeshDensity, Misalignment, SpurLtcaOptions, TcaOptions, WearOptions,
    check_cycles,
};
use facegear::analysis::{
    ContactKind, CylindricalWearOptions, DynamicsSettings, GeometryOptions, LoadedContactOptions,
    MeshStiffnessSource, RotorOptions, RotorStiffness, StiffnessMethod, StiffnessSettings,
    WearExcitationForm, WearSettings,
};
use facegear::geometry::FaceGearDrive;
use pyo3::prelude::*;

/// Most TCA positions along the path (the library's).
const MAX_TCA_POSITIONS: usize = facegear::tca::path::MAX_POSITIONS;

/// The Python keyword of a settings field (the library's name, e.g. `ltca.positions`).
pub fn keyword(field: &'static str) -> &'static str {
    match field {
        "options.positions" | "ltca.positions" => "positions",
        "options.fourier_order" => "fourier_order",
        "mesh.teeth" => "teeth",
        "mesh.density" => "density",
        "torques" => "torque_nm",
        "response.seconds" => "seconds",
        "response.transient_seconds" => "transient_seconds",
        "response.steps_per_mesh" | "motion.steps_per_mesh" => "steps_per_mesh",
        "motion.revolutions" => "section_revolutions",
        "motion.transient_revolutions" => "section_transient_revolutions",
        "model.zeta" => "zeta",
        "model.load" => "load",
        "model.backlash" => "backlash",
        "model.omega" => "omega",
        "model.stiffness" => "stiffness",
        "model.ste" => "ste (or ste_amplitude)",
        "start_box" => "box",
        "density.across" => "across",
        "density.flank" => "flank_points",
        "density.fillet" => "fillet_points",
        "options.cycles" => "cycles",
        "options.grid" => "grid",
        "torque_sweep" | "options.tca.torque" | "ltca.torque" => "torque_nm",
        "hunting_study" => "realizations",
        "ltca.teeth" => "teeth",
        "ltca.density" => "density",
        other => other,
    }
}

/// A settings refusal as an `OptionError` naming the Python keywords.
pub fn refusal(e: SettingError) -> PyErr {
    OptionError::new_err(e.renamed(keyword).to_string())
}

/// An `OptionError` with `message` (naming the keyword).
fn refuse<T>(message: String) -> PyResult<T> {
    Err(OptionError::new_err(message))
}

fn finite(keyword: &str, v: f64) -> PyResult<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        refuse(format!("{keyword} must be a finite number, got {v}"))
    }
}

/// `"WxHxT"` elements per tooth.
fn density(keyword: &str, text: &str) -> PyResult<MeshDensity> {
    text.parse()
        .or_else(|e| refuse(format!("{keyword}: {e} (expected WxHxT, e.g. 12x21x3)")))
}

/// `"AxB"` grid points.
fn grid(keyword: &str, text: &str) -> PyResult<(usize, usize)> {
    let bad = || {
        OptionError::new_err(format!(
            "{keyword}: expected AxB (e.g. 31x41), got `{text}`"
        ))
    };
    let (a, b) = text.split_once(['x', 'X']).ok_or_else(bad)?;
    Ok((
        a.trim().parse().map_err(|_| bad())?,
        b.trim().parse().map_err(|_| bad())?,
    ))
}

/// The TCA keywords (`de`, `dq`, `dgamma_deg`, `pinion_axial`, `positions`, `approach`).
#[derive(Debug, Clone, Copy, Default)]
pub struct TcaKeywords {
    pub de: Option<f64>,
    pub dq: Option<f64>,
    pub dgamma_deg: Option<f64>,
    pub pinion_axial: Option<f64>,
    pub positions: Option<usize>,
    pub approach: Option<f64>,
}

impl TcaKeywords {
    pub fn options(&self) -> PyResult<TcaOptions> {
        let de = finite("de", self.de.unwrap_or(0.0))?;
        let dq = finite("dq", self.dq.unwrap_or(0.0))?;
        let dgamma_deg = finite("dgamma_deg", self.dgamma_deg.unwrap_or(0.0))?;
        let pinion_axial = finite("pinion_axial", self.pinion_axial.unwrap_or(0.0))?;
        let positions = self.positions.unwrap_or(41);
        check_count("positions", positions, 2, MAX_TCA_POSITIONS).map_err(refusal)?;
        let approach = finite("approach", self.approach.unwrap_or(DEFAULT_APPROACH))?;
        if !(approach > 0.0 && approach <= 1.0) {
            return refuse(format!(
                "approach must be positive and at most 1 mm, got {approach}"
            ));
        }
        Ok(TcaOptions {
            misalignment: Misalignment {
                offset: de,
                face_gear_axial: dq,
                shaft_angle: dgamma_deg.to_radians(),
                pinion_axial,
            },
            positions,
            approach,
            ..Default::default()
        })
    }
}

/// `geometry`: `across`, `flank_points`, `fillet_points`.
pub fn geometry(
    across: Option<usize>,
    flank_points: Option<usize>,
    fillet_points: Option<usize>,
) -> PyResult<GeometryOptions> {
    let across = across.unwrap_or(51);
    let flank = flank_points.unwrap_or(41);
    let fillet = fillet_points.unwrap_or(16);
    let options = GeometryOptions {
        density: GridDensity {
            across,
            flank,
            fillet,
            ..Default::default()
        },
    };
    options.validate().map_err(refusal)?;
    Ok(options)
}

/// The face-gear wear keywords besides the TCA's.
#[derive(Debug, Clone, Default)]
pub struct WearKeywords {
    pub cycles: Option<Vec<f64>>,
    pub torque_nm: Option<Vec<f64>>,
    pub linear: Option<bool>,
    pub contact: Option<String>,
    pub stage_threshold_um: Option<f64>,
    pub grid: Option<usize>,
    pub path_points: Option<usize>,
    pub major_points: Option<usize>,
}

fn contact_kind(text: &str) -> PyResult<ContactKind> {
    match text {
        "loaded" => Ok(ContactKind::Loaded),
        "hertz" => Ok(ContactKind::Hertz),
        other => refuse(format!(
            "invalid value '{other}' for contact (possible values: loaded, hertz)"
        )),
    }
}

impl WearKeywords {
    pub fn settings(&self, tca: &TcaKeywords) -> PyResult<WearSettings> {
        let mut tca = tca.options()?;
        let cycles = self.cycles.clone().unwrap_or_else(|| vec![5e7, 10e7, 15e7]);
        let torque_nm = self.torque_nm.clone().unwrap_or_default();
        check_list("torque_nm", torque_nm.len()).map_err(refusal)?;
        // The threshold's keyword is in um, the library's field in mm: checked here.
        let threshold = self.stage_threshold_um.unwrap_or(2.0);
        check_real("stage_threshold_um", threshold, (0.01, 1000.0), " um").map_err(refusal)?;
        let grid = self.grid.unwrap_or(41);
        let path_points = self.path_points.unwrap_or(12);
        let major_points = self.major_points.unwrap_or(11);
        let torques: Vec<f64> = torque_nm.iter().map(|t| t * 1e3).collect();
        if torques.iter().any(|t| !(t.is_finite() && *t > 0.0)) {
            return refuse(format!(
                "torque_nm values must be positive, got {torque_nm:?}"
            ));
        }
        tca.torque = torques.first().copied();
        let settings = WearSettings {
            options: WearOptions {
                cycles,
                stage_threshold: threshold * 1e-3,
                update_geometry: !self.linear.unwrap_or(false),
                grid: (grid, grid),
                tca,
                wear_coefficient: None,
            },
            torque_sweep: if torques.len() > 1 {
                torques
            } else {
                Vec::new()
            },
            path_points,
            major_points,
            contact: contact_kind(self.contact.as_deref().unwrap_or("loaded"))?,
        };
        // Cycles (1 to 1e11, ascending), grid, table points, the library's ranges.
        settings.validate().map_err(refusal)?;
        Ok(settings)
    }
}

/// The face-gear `ltca` keywords; the misalignment as the TCA's keywords (`de`, `dq`,
/// `dgamma_deg`, `pinion_axial`).
#[derive(Debug, Clone, Default)]
pub struct LtcaKeywords {
    pub positions: Option<usize>,
    pub worn_cycles: Option<f64>,
    pub torque_nm: Option<f64>,
    pub grid: Option<String>,
    pub teeth: Option<usize>,
    pub density: Option<String>,
    pub misalignment: TcaKeywords,
}

impl LtcaKeywords {
    pub fn options(&self, drive: &FaceGearDrive) -> PyResult<LoadedContactOptions> {
        let torque = match self.torque_nm {
            Some(t) if !(t.is_finite() && t > 0.0) => {
                return refuse(format!("torque_nm {t}: must be positive and finite"));
            }
            Some(t) => t * 1e3,
            None => drive.pair.pinion_torque(),
        };
        let misalignment = self.misalignment.options()?.misalignment;
        facegear::tca::ranges::check_misalignment(drive, &misalignment)
            .map_err(|e| OptionError::new_err(misalignment_keyword(&e.to_string())))?;
        let mut options = LoadedContactOptions {
            worn_cycles: self.worn_cycles.unwrap_or(0.0),
            misalignment,
            ..Default::default()
        };
        options.ltca.torque = torque;
        options.ltca.positions = self.positions.unwrap_or(20);
        options.ltca.grid = grid("grid", self.grid.as_deref().unwrap_or("31x41"))?;
        options.mesh.teeth = self.teeth.unwrap_or(3);
        options.mesh.density = density("density", self.density.as_deref().unwrap_or("12x21x3"))?;
        options.validate().map_err(refusal)?;
        Ok(options)
    }
}

/// A misalignment refusal of the library with the Python keyword for its field.
fn misalignment_keyword(message: &str) -> String {
    [
        ("misalignment.offset", "de"),
        ("misalignment.face_gear_axial", "dq"),
        ("misalignment.shaft_angle", "dgamma_deg"),
        ("misalignment.pinion_axial", "pinion_axial"),
    ]
    .iter()
    .fold(message.to_string(), |m, (field, key)| m.replace(field, key))
}

/// A value of a keyword taking one of the command line's names (`"iso6336"`).
pub fn choice<T: clap::ValueEnum>(keyword: &str, text: &str) -> PyResult<T> {
    T::from_str(text, false).or_else(|_| {
        let names: Vec<String> = T::value_variants()
            .iter()
            .filter_map(|v| v.to_possible_value().map(|p| p.get_name().to_string()))
            .collect();
        refuse(format!(
            "invalid value '{text}' for {keyword} (possible values: {})",
            names.join(", ")
        ))
    })
}

/// The face-gear `stiffness` keywords.
#[derive(Debug, Clone, Default)]
pub struct StiffnessKeywords {
    pub positions: Option<usize>,
    pub worn_cycles: Option<f64>,
    pub teeth: Option<usize>,
    pub density: Option<String>,
    pub fourier_order: Option<usize>,
    pub compare_ccx: Option<bool>,
    pub ccx_timeout_s: Option<f64>,
}

impl StiffnessKeywords {
    pub fn settings(&self, drive: &FaceGearDrive) -> PyResult<StiffnessSettings> {
        let mut s = StiffnessSettings::new(drive);
        s.options.positions = self.positions.unwrap_or(20);
        if let Some(c) = self.worn_cycles {
            s.worn_cycles = c;
        }
        s.mesh.teeth = self.teeth.unwrap_or(5);
        s.mesh.density = density("density", self.density.as_deref().unwrap_or("51x81x4"))?;
        s.ccx_timeout_s = self.ccx_timeout_s.unwrap_or(DEFAULT_CCX_TIMEOUT_S);
        s.options.fourier_order = self.fourier_order.unwrap_or(4);
        s.compare_ccx = self.compare_ccx.unwrap_or(false);
        s.validate().map_err(refusal)?;
        Ok(s)
    }
}

/// The `dynamics` keywords.
#[derive(Debug, Clone, Default)]
pub struct DynamicsKeywords {
    pub worn_cycles: Option<Vec<f64>>,
    pub torque_nm: Option<Vec<f64>>,
    pub seconds: Option<f64>,
    pub transient_seconds: Option<f64>,
    pub steps_per_mesh: Option<usize>,
    pub integrator: Option<String>,
    pub section_revolutions: Option<usize>,
    pub section_transient_revolutions: Option<usize>,
    pub stiffness_source: Option<String>,
    pub wear_excitation: Option<String>,
}

impl DynamicsKeywords {
    pub fn settings(&self, drive: &FaceGearDrive) -> PyResult<DynamicsSettings> {
        let mut s = DynamicsSettings::new(drive);
        s.worn_cycles = self
            .worn_cycles
            .clone()
            .unwrap_or_else(|| vec![0.0, 5e7, 15e7]);
        let torque_nm = self.torque_nm.clone().unwrap_or_default();
        s.torques = torque_nm.iter().map(|t| t * 1e3).collect();
        s.response.seconds = self.seconds.unwrap_or(0.2);
        s.response.transient_seconds = self.transient_seconds.unwrap_or(0.1);
        let steps = self.steps_per_mesh.unwrap_or(200);
        s.response.steps_per_mesh = steps;
        s.motion.steps_per_mesh = steps;
        s.motion.revolutions = self.section_revolutions.unwrap_or(64);
        s.motion.transient_revolutions = self.section_transient_revolutions.unwrap_or(36);
        s.stiffness_source = self
            .stiffness_source
            .as_deref()
            .map(|t| choice::<MeshStiffnessSource>("stiffness_source", t))
            .transpose()?;
        s.wear_excitation = match &self.wear_excitation {
            Some(t) => choice::<WearExcitationForm>("wear_excitation", t)?,
            None => WearExcitationForm::LoadedTe,
        };
        s.validate(drive).map_err(refusal)?;
        if torque_nm.iter().any(|t| !(t.is_finite() && *t > 0.0)) {
            return refuse(format!(
                "torque_nm values must be positive, got {torque_nm:?}"
            ));
        }
        s.response.integrator = match self.integrator.as_deref().unwrap_or("rk4") {
            "rk4" => Integrator::Rk4,
            "dopri5" => Integrator::Dopri5,
            other => {
                return refuse(format!(
                    "invalid value '{other}' for integrator (possible values: rk4, dopri5)"
                ));
            }
        };
        Ok(s)
    }
}

/// The spur LTCA model's keywords (`density`, `teeth`, `local`) as its options;
/// `positions` checked.
pub fn spur_ltca(
    positions: Option<usize>,
    density_text: Option<&str>,
    teeth: Option<usize>,
    local: Option<&str>,
) -> PyResult<(usize, SpurLtcaOptions)> {
    let positions = positions.unwrap_or(20);
    check_count("positions", positions, 2, MAX_STIFFNESS_POSITIONS).map_err(refusal)?;
    let teeth = teeth.unwrap_or(0);
    check_loaded_teeth("teeth", teeth, true).map_err(refusal)?;
    let local = match local.unwrap_or("none") {
        "none" => LocalContact::None,
        "seed001" => LocalContact::Seed001,
        other => {
            return refuse(format!(
                "invalid value '{other}' for local (possible values: none, seed001)"
            ));
        }
    };
    Ok((
        positions,
        SpurLtcaOptions {
            teeth,
            density: density("density", density_text.unwrap_or("8x16x3"))?,
            local,
            ..SpurLtcaOptions::default()
        },
    ))
}

pub fn pitch_error_scale(scale: Option<f64>) -> PyResult<f64> {
    let scale = scale.unwrap_or(1.0);
    facegear::analysis::limits::check_pitch_error_scale(scale).map_err(refusal)?;
    Ok(scale)
}

/// `cylindrical stiffness`: (method, worn cycles, samples).
pub fn cylindrical_stiffness(
    method: Option<&str>,
    worn_cycles: Option<Vec<f64>>,
    samples: Option<usize>,
) -> PyResult<(StiffnessMethod, Vec<f64>, usize)> {
    // The range of `samples` and its memory are the library's checks.
    let samples = samples.unwrap_or(400);
    let worn = worn_cycles.unwrap_or_else(|| vec![0.0]);
    facegear::analysis::limits::check_worn_states(&worn).map_err(refusal)?;
    let method = match method {
        Some(t) => choice::<StiffnessMethod>("method", t)?,
        None => StiffnessMethod::PotentialEnergy,
    };
    Ok((method, worn, samples))
}

/// `rotor`.
#[derive(Debug, Clone, Default)]
pub struct RotorKeywords {
    pub pitch_error_scale: Option<f64>,
    pub cycles: Option<Vec<f64>>,
    pub stiffness: Option<String>,
    pub samples_per_mesh: Option<usize>,
    pub density: Option<String>,
    pub dynamic_wear: Option<bool>,
}

impl RotorKeywords {
    pub fn options(&self) -> PyResult<RotorOptions> {
        let scale = pitch_error_scale(self.pitch_error_scale)?;
        // The range of `samples_per_mesh` is the library's check.
        let samples = self.samples_per_mesh.unwrap_or(32);
        let cycles = self.cycles.clone().unwrap_or_default();
        check_list("cycles", cycles.len()).map_err(refusal)?;
        let stiffness = match &self.stiffness {
            Some(t) => choice::<RotorStiffness>("stiffness", t)?,
            None => RotorStiffness::Ltca,
        };
        let dynamic_wear = self.dynamic_wear.unwrap_or(false);
        if dynamic_wear && cycles.is_empty() {
            return refuse("dynamic_wear needs cycles".into());
        }
        if !cycles.is_empty() {
            if stiffness != RotorStiffness::Ltca {
                return refuse(
                    "cycles needs stiffness=\"ltca\" (the wear life runs on the LTCA)".into(),
                );
            }
            check_cycles(&cycles).or_else(|e| refuse(e.to_string()))?;
        }
        let (_, ltca) = spur_ltca(None, self.density.as_deref(), Some(0), None)?;
        Ok(RotorOptions {
            pitch_error_scale: scale,
            cycles,
            stiffness,
            samples_per_mesh: samples,
            ltca,
            dynamic_wear,
        })
    }
}

/// `cylindrical wear`.
#[derive(Debug, Clone, Default)]
pub struct CylindricalWearKeywords {
    pub cycles: Option<Vec<f64>>,
    pub no_pitch_error: Option<bool>,
    pub positions: Option<usize>,
    pub density: Option<String>,
    pub teeth: Option<usize>,
    pub hunting_study: Option<bool>,
    pub realizations: Option<usize>,
}

impl CylindricalWearKeywords {
    pub fn options(&self) -> PyResult<CylindricalWearOptions> {
        let cycles = self.cycles.clone().unwrap_or_else(|| vec![1e8, 2e8, 4e8]);
        check_cycles(&cycles).or_else(|e| refuse(e.to_string()))?;
        let study = self.hunting_study.unwrap_or(false);
        let realizations = self.realizations.unwrap_or(4);
        let (positions, ltca) =
            spur_ltca(self.positions, self.density.as_deref(), self.teeth, None)?;
        let options = CylindricalWearOptions {
            ltca,
            positions,
            cycles,
            pitch_errors: !self.no_pitch_error.unwrap_or(false),
            hunting_study: study.then_some(realizations),
        };
        // The realizations (1 to 100), the library's range.
        options.validate().map_err(refusal)?;
        Ok(options)
    }
}

/// `hunting`: `"Z1/Z2"` and the rpm.
pub fn hunting(teeth: &str, rpm: f64) -> PyResult<HuntingTooth> {
    let bad = |reason: String| OptionError::new_err(format!("teeth: {reason}"));
    let (a, b) = teeth
        .split_once('/')
        .ok_or_else(|| bad(format!("expected Z1/Z2 (e.g. 28/56), got `{teeth}`")))?;
    let z = |t: &str| match t.trim().parse::<u32>() {
        Ok(z) if z > 0 => Ok(z),
        _ => Err(bad(format!(
            "tooth numbers must be positive integers, got `{t}` in `{teeth}`"
        ))),
    };
    let (z1, z2) = (z(a)?, z(b)?);
    HuntingTooth::new(z1, z2, rpm).map_err(|e| {
        let keyword = match &e {
            ExcitationError::Invalid(v) if v.field == "rpm" => "rpm",
            _ => "teeth",
        };
        OptionError::new_err(format!("{keyword}: {e}"))
    })
}
