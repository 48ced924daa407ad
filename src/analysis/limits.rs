//! Checks of a stage's settings made before any work ([`StiffnessSettings::validate`],
//! [`super::FaceGearStress::validate`], [`LoadedContactOptions::validate`],
//! [`DynamicsSettings::validate`]): counts, reals and list lengths inside the ranges
//! that have a use, the Fourier order carried by the positions ($2J + 1 \le K$), an odd
//! number of loaded teeth (the observed pair in the middle with its load-sharing
//! neighbours), the elements per tooth under a cap per direction, and the integration
//! steps of one dynamics state (recorded plus transient time at the mesh frequency
//! $f_m = n_1 z_1 / 60$, or revolutions times $z_1$ mesh periods, times the steps a
//! mesh period) under a cap. Every refusal ([`SettingError`]) names the field, its value
//! and the limit.

use super::budget::{FeWork, check_fe_memory, check_samples_memory};
use super::{
    CylindricalWearOptions, DynamicsSettings, GeometryOptions, LoadedContactOptions,
    StiffnessSettings, WearSettings,
};
use crate::geometry::FaceGearDrive;
use crate::math::{plain_number as plain, short_number as shortened};
use crate::mesh::{MeshDensity, MeshOptions};

/// Most positions over a mesh cycle of the loaded-contact stages.
pub const MAX_STIFFNESS_POSITIONS: usize = crate::ltca::options::MAX_POSITIONS;
/// Largest Fourier order of the $k_m(t)$ fit.
pub const MAX_FOURIER_ORDER: usize = 64;
/// Most teeth per member of an FE mesh.
pub const MAX_MESH_TEETH: usize = 15;
/// Most elements per tooth in any direction of a mesh density.
pub const MAX_DENSITY_PER_DIRECTION: usize = 1000;
/// Most wear cycles (pinion revolutions).
pub const MAX_WEAR_CYCLES: f64 = 1e11;
/// Most values of a list setting (wear states, torques).
pub const MAX_LIST: usize = 100;
/// Longest recorded and transient time of a dynamic response (s).
pub const MAX_DYNAMICS_SECONDS: f64 = 10.0;
/// Most recorded or transient revolutions of the motion analysis.
pub const MAX_SECTION_REVOLUTIONS: usize = 10_000;
/// Most integration steps a mesh period.
pub const MAX_STEPS_PER_MESH: usize = 5000;
/// Most integration steps of one dynamics state (recorded + transient).
pub const MAX_DYNAMICS_STEPS: f64 = 2e7;
/// Most samples of a cylindrical stiffness curve (`samples`) or of a geared-rotor mesh
/// period (`samples_per_mesh`).
pub const MAX_SAMPLES: usize = 100_000;
/// Most grid points of the geometry stage in any direction of a flank grid (stations
/// across the face width, points on the flank, the fillet, the land): 2001 puts a
/// point every 0.1 µm of a 0.2 mm fillet, past any use, and keeps the grids (9 numbers
/// a point) of both members under 0.5 GB.
pub const MAX_GEOMETRY_POINTS: usize = 2001;
/// Most wear-grid nodes per flank direction (the wear map is $n^2$ nodes a flank; 401
/// resolves a 1 mm Hertz band on a 60 mm flank with 6 nodes).
pub const MAX_WEAR_GRID: usize = 401;
/// Most points of the seed's discretized ellipse table (path and major-axis points).
pub const MAX_TABLE_POINTS: usize = 1000;
/// Range of the wear stage threshold (mm): 0.01 µm to 1 mm.
pub const STAGE_THRESHOLD_RANGE: (f64, f64) = (1e-5, 1.0);

/// Most pitch-error realizations per design of the cylindrical hunting-tooth study
/// ([`super::CylindricalWearOptions::hunting_study`]): each is one wear life of each of
/// the five seed designs; 100 puts the standard error of the mean at a tenth of the
/// spread, past any use of the study.
pub const MAX_REALIZATIONS: usize = 100;

/// Range of the pitch-error scale of the spur LTCA stages: 0 (no errors) to 100 times
/// the pair file's errors, 13 ISO 1328-1 classes coarser (a step factor of sqrt 2 a
/// class, sqrt(2)^13 = 90): from any class past class 11, the coarsest, so no gear the
/// standard grades lies beyond.
pub const PITCH_ERROR_SCALE_RANGE: (f64, f64) = (0.0, 100.0);

/// The pitch-error scale (field `pitch_error_scale`) in [`PITCH_ERROR_SCALE_RANGE`].
pub fn check_pitch_error_scale(scale: f64) -> Result<(), SettingError> {
    check_real("pitch_error_scale", scale, PITCH_ERROR_SCALE_RANGE, "")
}

/// Wear states of a spur stiffness run (field `worn_cycles`): 1 to [`MAX_LIST`]
/// values, each 0 to [`MAX_WEAR_CYCLES`], strictly ascending.
pub fn check_worn_states(cycles: &[f64]) -> Result<(), SettingError> {
    check_count("worn_cycles", cycles.len(), 1, MAX_LIST)?;
    for c in cycles {
        check_real("worn_cycles", *c, (0.0, MAX_WEAR_CYCLES), " cycles")?;
    }
    if cycles.windows(2).any(|w| w[1] <= w[0]) {
        return Err(SettingError::NotAscending {
            field: "worn_cycles",
            values: cycles.to_vec(),
        });
    }
    Ok(())
}

/// Range of the wall-time limit of a CalculiX run (s): one second to a week.
pub const CCX_TIMEOUT_RANGE_S: (f64, f64) = (1.0, 7.0 * 86400.0);

/// A setting outside its limit; `field` names it as the settings do
/// (`options.positions`, `mesh.teeth`, ...) or as [`SettingError::renamed`] made it.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SettingError {
    /// A count outside `min..=max`.
    #[error("{field} must be between {min} and {max}, got {value}")]
    Count {
        field: &'static str,
        value: usize,
        min: usize,
        max: usize,
    },
    /// A real outside `min..=max` or not finite; `unit` follows the numbers.
    #[error(
        "{field} must be a finite number between {} and {}{unit}, got {}",
        plain(*min),
        plain(*max),
        shortened(*value)
    )]
    Real {
        field: &'static str,
        value: f64,
        min: f64,
        max: f64,
        unit: &'static str,
    },
    /// Loaded teeth that are even, fewer than 3 or more than `max` (and not 0 where
    /// `zero_is_auto`: 0 asks for the stage's automatic count).
    #[error(
        "{field} must be odd, from 3 to {max} (the load-sharing neighbours of the middle \
         pair are meshed){}, got {value}",
        if *zero_is_auto { ", or 0 (automatic)" } else { "" }
    )]
    LoadedTeeth {
        field: &'static str,
        value: usize,
        max: usize,
        zero_is_auto: bool,
    },
    /// A Fourier order `value` that the `got` positions (field `positions`) do not
    /// carry: it needs `needed` = 2 x order + 1.
    #[error("{field} {value} needs at least {needed} {positions} (2 x order + 1), got {got}")]
    FourierOrder {
        field: &'static str,
        value: usize,
        positions: &'static str,
        needed: usize,
        got: usize,
    },
    /// A list with more than `max` values.
    #[error("{field}: at most {max} values, got {len}")]
    ListLength {
        field: &'static str,
        len: usize,
        max: usize,
    },
    /// A run of `steps` integration steps per state, above `cap`: `recorded` plus
    /// `transient` (fields, with their values) at `steps_per_mesh` steps a mesh period
    /// (`detail`: how the steps follow from them).
    #[error(
        "{recorded} {recorded_value} + {transient} {transient_value} at \
         {steps_per_mesh_value} {steps_per_mesh} ({detail}) is {steps:.3e} integration \
         steps per state, above the cap of {cap:.0e}"
    )]
    IntegrationSteps {
        recorded: &'static str,
        recorded_value: f64,
        transient: &'static str,
        transient_value: f64,
        steps_per_mesh: &'static str,
        steps_per_mesh_value: usize,
        detail: String,
        steps: f64,
        cap: f64,
    },
    /// A list whose values must rise strictly.
    #[error("{field} must be ascending, got {values:?}")]
    NotAscending {
        field: &'static str,
        values: Vec<f64>,
    },
    /// A mesh density with `value` elements in `direction`, above `max`.
    #[error(
        "{field} {}x{}x{}: {value} elements in the {direction} direction, above the cap \
         of {max}",
        density.width,
        density.height,
        density.thickness
    )]
    DensityCap {
        field: &'static str,
        density: MeshDensity,
        direction: &'static str,
        value: usize,
        max: usize,
    },
    /// A stage whose memory estimate (bytes) is above the budget (bytes) of `field`
    /// ([`super::budget`]); `what` names the stage and the fields the estimate follows.
    #[error(
        "{what} needs about {} of memory, above the limit of {} ({field}; default {:.0} % \
         of the physical memory); use a coarser setting or raise {field}",
        super::budget::shown_bytes(*estimate),
        super::budget::shown_bytes(*budget),
        super::budget::DEFAULT_MEMORY_FRACTION * 100.0
    )]
    Memory {
        field: &'static str,
        what: String,
        estimate: f64,
        budget: f64,
    },
}

impl SettingError {
    /// The same error with every field name passed through `name` (a caller's names
    /// for the settings, e.g. the command line's options).
    pub fn renamed(self, name: impl Fn(&'static str) -> &'static str) -> Self {
        use SettingError::*;
        match self {
            Count {
                field,
                value,
                min,
                max,
            } => Count {
                field: name(field),
                value,
                min,
                max,
            },
            Real {
                field,
                value,
                min,
                max,
                unit,
            } => Real {
                field: name(field),
                value,
                min,
                max,
                unit,
            },
            LoadedTeeth {
                field,
                value,
                max,
                zero_is_auto,
            } => LoadedTeeth {
                field: name(field),
                value,
                max,
                zero_is_auto,
            },
            FourierOrder {
                field,
                value,
                positions,
                needed,
                got,
            } => FourierOrder {
                field: name(field),
                value,
                positions: name(positions),
                needed,
                got,
            },
            ListLength { field, len, max } => ListLength {
                field: name(field),
                len,
                max,
            },
            IntegrationSteps {
                recorded,
                recorded_value,
                transient,
                transient_value,
                steps_per_mesh,
                steps_per_mesh_value,
                detail,
                steps,
                cap,
            } => IntegrationSteps {
                recorded: name(recorded),
                recorded_value,
                transient: name(transient),
                transient_value,
                steps_per_mesh: name(steps_per_mesh),
                steps_per_mesh_value,
                detail,
                steps,
                cap,
            },
            NotAscending { field, values } => NotAscending {
                field: name(field),
                values,
            },
            DensityCap {
                field,
                density,
                direction,
                value,
                max,
            } => DensityCap {
                field: name(field),
                density,
                direction,
                value,
                max,
            },
            Memory {
                field,
                what,
                estimate,
                budget,
            } => Memory {
                field: name(field),
                what,
                estimate,
                budget,
            },
        }
    }
}

/// `min <= value <= max` for a count.
pub fn check_count(
    field: &'static str,
    value: usize,
    min: usize,
    max: usize,
) -> Result<(), SettingError> {
    if value < min || value > max {
        return Err(SettingError::Count {
            field,
            value,
            min,
            max,
        });
    }
    Ok(())
}

/// `min <= value <= max` (finite) for a real; `unit` follows the numbers in the
/// message.
pub fn check_real(
    field: &'static str,
    value: f64,
    (min, max): (f64, f64),
    unit: &'static str,
) -> Result<(), SettingError> {
    if !(value.is_finite() && value >= min && value <= max) {
        return Err(SettingError::Real {
            field,
            value,
            min,
            max,
            unit,
        });
    }
    Ok(())
}

/// Loaded teeth: odd, from 3 to [`MAX_MESH_TEETH`], so that the observed pair is in
/// the middle and the neighbouring pairs that share the load are meshed (1 tooth gives
/// a single-pair $k_m$); 0 passes where `zero_is_auto` (the stage's automatic count).
pub fn check_loaded_teeth(
    field: &'static str,
    teeth: usize,
    zero_is_auto: bool,
) -> Result<(), SettingError> {
    if zero_is_auto && teeth == 0 {
        return Ok(());
    }
    if teeth < 3 || teeth.is_multiple_of(2) || teeth > MAX_MESH_TEETH {
        return Err(SettingError::LoadedTeeth {
            field,
            value: teeth,
            max: MAX_MESH_TEETH,
            zero_is_auto,
        });
    }
    Ok(())
}

/// At most [`MAX_DENSITY_PER_DIRECTION`] elements per tooth in each direction.
pub fn check_density_cap(field: &'static str, density: MeshDensity) -> Result<(), SettingError> {
    for (direction, value) in [
        ("width", density.width),
        ("height", density.height),
        ("thickness", density.thickness),
    ] {
        if value > MAX_DENSITY_PER_DIRECTION {
            return Err(SettingError::DensityCap {
                field,
                density,
                direction,
                value,
                max: MAX_DENSITY_PER_DIRECTION,
            });
        }
    }
    Ok(())
}

/// A pinion torque option (N mm) of the loaded face-gear stages within the range of
/// the drive's line load ([`crate::gear_data::torque_range_nm`]: 0.01 to
/// 3000 N/mm over the face gear's face width at the pinion's pitch radius), refused
/// in N m.
pub fn check_face_torque(
    field: &'static str,
    torque: f64,
    drive: &FaceGearDrive,
) -> Result<(), SettingError> {
    let (r, b) = drive.pair.pinion_line();
    let range = crate::gear_data::torque_range_nm(r, b);
    check_real(field, torque / 1e3, range, " N m")
}

/// The teeth and density fields of a stage's FE meshes, as the memory refusal names
/// them.
const MESH_FIELDS: (&str, &str) = ("mesh.teeth", "mesh.density");

impl StiffnessSettings {
    /// Checks the settings against their limits (module doc), in the order positions,
    /// Fourier order, ccx time limit, worn cycles, teeth, density, then the memory of
    /// the FE meshes and their factors ([`super::budget`]: both factors held with the
    /// CalculiX comparison, one after the other without).
    pub fn validate(&self) -> Result<(), SettingError> {
        self.validate_counts()?;
        let work = if self.compare_ccx {
            FeWork::Factor
        } else {
            FeWork::ReleasedFactor
        };
        check_fe_memory("stiffness", MESH_FIELDS, &self.mesh, work).map(|_| ())
    }

    /// [`Self::validate`] without the memory estimate.
    pub(crate) fn validate_counts(&self) -> Result<(), SettingError> {
        let positions = self.options.positions;
        let order = self.options.fourier_order;
        check_count("options.positions", positions, 2, MAX_STIFFNESS_POSITIONS)?;
        check_count("options.fourier_order", order, 0, MAX_FOURIER_ORDER)?;
        if 2 * order + 1 > positions {
            return Err(SettingError::FourierOrder {
                field: "options.fourier_order",
                value: order,
                positions: "options.positions",
                needed: 2 * order + 1,
                got: positions,
            });
        }
        check_real(
            "ccx_timeout_s",
            self.ccx_timeout_s,
            CCX_TIMEOUT_RANGE_S,
            " s",
        )?;
        check_worn_mesh(self.worn_cycles, &self.mesh)
    }

    /// The same settings with the Fourier order lowered to the largest the positions
    /// carry, $(K - 1)/2$ (for a stage that reports no fit).
    pub fn with_fit_order_of_positions(&self) -> Self {
        let mut s = self.clone();
        let carried = s.options.positions.saturating_sub(1) / 2;
        s.options.fourier_order = s.options.fourier_order.min(carried);
        s
    }
}

/// The worn cycles (0 to [`MAX_WEAR_CYCLES`]), the loaded teeth and the density cap of
/// a loaded-mesh stage (fields `worn_cycles`, `mesh.teeth`, `mesh.density`).
fn check_worn_mesh(worn_cycles: f64, mesh: &MeshOptions) -> Result<(), SettingError> {
    check_real(
        "worn_cycles",
        worn_cycles,
        (0.0, MAX_WEAR_CYCLES),
        " cycles",
    )?;
    check_loaded_teeth("mesh.teeth", mesh.teeth, false)?;
    check_density_cap("mesh.density", mesh.density)
}

/// At most [`MAX_LIST`] values.
pub fn check_list(field: &'static str, len: usize) -> Result<(), SettingError> {
    if len > MAX_LIST {
        return Err(SettingError::ListLength {
            field,
            len,
            max: MAX_LIST,
        });
    }
    Ok(())
}

impl GeometryOptions {
    /// Checks the grid counts (2 to [`MAX_GEOMETRY_POINTS`] in each direction) and
    /// the points' memory ([`super::budget::check_geometry_memory`]).
    pub fn validate(&self) -> Result<(), SettingError> {
        let d = &self.density;
        for (field, value) in [
            ("density.across", d.across),
            ("density.flank", d.flank),
            ("density.fillet", d.fillet),
            ("density.land", d.land),
        ] {
            check_count(field, value, 2, MAX_GEOMETRY_POINTS)?;
        }
        super::budget::check_geometry_memory(d)
    }
}

impl WearSettings {
    /// Checks the cycles (1 to [`MAX_LIST`] values, each 1 to [`MAX_WEAR_CYCLES`],
    /// ascending), the stage threshold ([`STAGE_THRESHOLD_RANGE`]), the wear grid (4 to
    /// [`MAX_WEAR_GRID`]), the seed table's points (2 to [`MAX_TABLE_POINTS`]) and the
    /// torque sweep (at most [`MAX_LIST`] positive torques).
    pub fn validate(&self) -> Result<(), SettingError> {
        let o = &self.options;
        check_list("options.cycles", o.cycles.len())?;
        check_count("options.cycles", o.cycles.len(), 1, MAX_LIST)?;
        for c in &o.cycles {
            check_real("options.cycles", *c, (1.0, MAX_WEAR_CYCLES), " cycles")?;
        }
        if o.cycles.windows(2).any(|w| w[1] <= w[0]) {
            return Err(SettingError::NotAscending {
                field: "options.cycles",
                values: o.cycles.clone(),
            });
        }
        check_real(
            "options.stage_threshold",
            o.stage_threshold,
            STAGE_THRESHOLD_RANGE,
            " mm",
        )?;
        check_count("options.grid", o.grid.0, 4, MAX_WEAR_GRID)?;
        check_count("options.grid", o.grid.1, 4, MAX_WEAR_GRID)?;
        check_count("path_points", self.path_points, 2, MAX_TABLE_POINTS)?;
        check_count("major_points", self.major_points, 2, MAX_TABLE_POINTS)?;
        check_list("torque_sweep", self.torque_sweep.len())?;
        for t in &self.torque_sweep {
            check_real("torque_sweep", *t, (f64::MIN_POSITIVE, f64::MAX), " N mm")?;
        }
        self.life(self.options.clone()).validate()
    }

    /// [`Self::validate`] and the torques against the drive's range
    /// ([`check_face_torque`]).
    pub fn validate_for(&self, drive: &FaceGearDrive) -> Result<(), SettingError> {
        self.validate()?;
        if let Some(t) = self.options.tca.torque {
            check_face_torque("options.tca.torque", t, drive)?;
        }
        for t in &self.torque_sweep {
            check_face_torque("torque_sweep", *t, drive)?;
        }
        Ok(())
    }
}

/// The fields of the loaded wear life's FE meshes (no stage option sets them).
const LIFE_MESH_FIELDS: (&str, &str) = ("loaded.mesh.teeth", "loaded.mesh.density");

impl super::WearLifeOptions {
    /// The memory of the loaded contact's FE meshes and factors (for
    /// [`super::ContactKind::Loaded`]; the Hertz contact holds no FE model).
    pub fn validate(&self) -> Result<(), SettingError> {
        if self.contact == super::ContactKind::Loaded {
            check_fe_memory(
                "wear (its loaded contact)",
                LIFE_MESH_FIELDS,
                &self.loaded.mesh,
                FeWork::Factor,
            )?;
        }
        Ok(())
    }
}

impl CylindricalWearOptions {
    /// Checks the realizations of the hunting-tooth study (1 to [`MAX_REALIZATIONS`],
    /// field `hunting_study`).
    pub fn validate(&self) -> Result<(), SettingError> {
        if let Some(realizations) = self.hunting_study {
            check_count("hunting_study", realizations, 1, MAX_REALIZATIONS)?;
        }
        Ok(())
    }
}

impl LoadedContactOptions {
    /// Checks the positions, the worn cycles, the loaded teeth and the density cap
    /// (module doc).
    pub fn validate(&self) -> Result<(), SettingError> {
        check_count(
            "ltca.positions",
            self.ltca.positions,
            2,
            MAX_STIFFNESS_POSITIONS,
        )?;
        check_worn_mesh(self.worn_cycles, &self.mesh)?;
        check_fe_memory("ltca", MESH_FIELDS, &self.mesh, FeWork::Factor).map(|_| ())
    }
}

impl DynamicsSettings {
    /// Checks the lists, times, step counts and revolutions, and the integration steps
    /// per state at the mesh frequency of `drive` (the motion analysis runs two
    /// trajectories, Benettin's method, over its revolutions).
    pub fn validate(&self, drive: &FaceGearDrive) -> Result<(), SettingError> {
        let (r, m) = (&self.response, &self.motion);
        check_list("worn_cycles", self.worn_cycles.len())?;
        check_list("torques", self.torques.len())?;
        for t in &self.torques {
            check_face_torque("torques", *t, drive)?;
        }
        let seconds = (1e-3, MAX_DYNAMICS_SECONDS);
        check_real("response.seconds", r.seconds, seconds, " s")?;
        let transient = (0.0, MAX_DYNAMICS_SECONDS);
        check_real(
            "response.transient_seconds",
            r.transient_seconds,
            transient,
            " s",
        )?;
        check_count(
            "response.steps_per_mesh",
            r.steps_per_mesh,
            8,
            MAX_STEPS_PER_MESH,
        )?;
        check_count(
            "motion.steps_per_mesh",
            m.steps_per_mesh,
            8,
            MAX_STEPS_PER_MESH,
        )?;
        for c in &self.worn_cycles {
            check_real("worn_cycles", *c, (0.0, MAX_WEAR_CYCLES), " cycles")?;
        }
        let revolutions = MAX_SECTION_REVOLUTIONS;
        check_count("motion.revolutions", m.revolutions, 4, revolutions)?;
        check_count(
            "motion.transient_revolutions",
            m.transient_revolutions,
            0,
            revolutions,
        )?;
        let pair = &drive.pair;
        type Field<T> = (&'static str, T);
        let steps =
            |recorded: Field<f64>, transient: Field<f64>, per_mesh: Field<usize>, detail, n| {
                if n > MAX_DYNAMICS_STEPS {
                    return Err(SettingError::IntegrationSteps {
                        recorded: recorded.0,
                        recorded_value: recorded.1,
                        transient: transient.0,
                        transient_value: transient.1,
                        steps_per_mesh: per_mesh.0,
                        steps_per_mesh_value: per_mesh.1,
                        detail,
                        steps: n,
                        cap: MAX_DYNAMICS_STEPS,
                    });
                }
                Ok(())
            };
        let section_steps = 2.0
            * (m.revolutions + m.transient_revolutions) as f64
            * f64::from(pair.pinion.teeth)
            * m.steps_per_mesh as f64;
        steps(
            ("motion.revolutions", m.revolutions as f64),
            (
                "motion.transient_revolutions",
                m.transient_revolutions as f64,
            ),
            ("motion.steps_per_mesh", m.steps_per_mesh),
            format!(
                "{} mesh periods a revolution, two trajectories",
                pair.pinion.teeth
            ),
            section_steps,
        )?;
        let f_mesh = pair.operating.pinion_speed_rpm / 60.0 * f64::from(pair.pinion.teeth);
        let per_state = (r.seconds + r.transient_seconds) * f_mesh * r.steps_per_mesh as f64;
        steps(
            ("response.seconds", r.seconds),
            ("response.transient_seconds", r.transient_seconds),
            ("response.steps_per_mesh", r.steps_per_mesh),
            format!("{f_mesh:.0} Hz mesh frequency"),
            per_state,
        )?;
        self.validate_memory(f_mesh)
    }

    /// The recorded samples of every state, and the FE meshes of the k(t) source: the
    /// penalty FE curve's, or the LTCA's of the loaded wear life (which also gives the
    /// loaded-TE excitation, so it is checked for every source).
    fn validate_memory(&self, f_mesh: f64) -> Result<(), SettingError> {
        let r = &self.response;
        let states = self.worn_cycles.len() + self.torques.len();
        check_samples_memory("dynamics", r.seconds, r.steps_per_mesh, f_mesh, states)?;
        if self.stiffness_source == Some(super::MeshStiffnessSource::PenaltyFe) {
            check_fe_memory(
                "dynamics (its penalty FE k(t))",
                ("penalty_fe.mesh.teeth", "penalty_fe.mesh.density"),
                &self.penalty_fe.mesh,
                FeWork::ReleasedFactor,
            )?;
        }
        let ltca = crate::ltca::LoadedLifeSettings::default();
        check_fe_memory(
            "dynamics (its LTCA k(t))",
            LIFE_MESH_FIELDS,
            &ltca.mesh,
            FeWork::Factor,
        )
        .map(|_| ())
    }
}
