//! Rejections of bad gear-pair files. Each test starts from the default pair's TOML
//! text (`geometry/face-gear-seed.toml`) with one textual edit, so parsing is exercised
//! too, and checks the error variant and that its message names the field and the
//! reason. Checks that need no geometry give `PairError`; the face-width limits
//! (undercut L1, pointing L2) and tool proportions give `GeometryError` from
//! `FaceGearDrive::try_new`.

use facegear::gear_data::{DEFAULT_PAIR_TOML, GearPair, PairError};
use facegear::geometry::{FaceGearDrive, GeometryError};

/// Origin given to `from_toml_str`; it appears in parse messages.
const ORIGIN: &str = "edited-pair.toml";

/// Undercut limit L1 of the default pair (face-gear radius, mm).
const L1_DEFAULT_MM: f64 = 219.62;
/// Pointing limit L2 of the default pair (face-gear radius, mm).
const L2_DEFAULT_MM: f64 = 268.97;

// ---------------------------------------------------------------- helpers

/// The default TOML with `from` (which must occur exactly once) replaced by `to`.
#[track_caller]
fn edited(from: &str, to: &str) -> String {
    assert_eq!(
        DEFAULT_PAIR_TOML.matches(from).count(),
        1,
        "the edit anchor {from:?} must occur exactly once in the default pair"
    );
    DEFAULT_PAIR_TOML.replacen(from, to, 1)
}

/// 1-based number of the only line of `text` that contains `needle`.
#[track_caller]
fn line_of(text: &str, needle: &str) -> usize {
    let hits: Vec<usize> = text
        .lines()
        .enumerate()
        .filter(|(_, l)| l.contains(needle))
        .map(|(i, _)| i + 1)
        .collect();
    assert_eq!(
        hits.len(),
        1,
        "{needle:?} must be on exactly one line, found on {hits:?}"
    );
    hits[0]
}

/// Parses `text`, which must be accepted.
#[track_caller]
fn accepted(text: &str) -> GearPair {
    match GearPair::from_toml_str(text, ORIGIN) {
        Ok(pair) => pair,
        Err(e) => panic!("expected the pair to be accepted, got: {e}"),
    }
}

/// Asserts that `text` is rejected by the field checks with `PairError::Invalid` on
/// `field`, with `value` as written back and a reason containing `reason`; also that
/// the Display message names the field, the value and the reason.
#[track_caller]
fn assert_invalid(text: &str, field: &str, value: &str, reason: &str) {
    assert_rejected(GearPair::from_toml_str(text, ORIGIN), field, value, reason);
}

/// [`assert_invalid`] on a parse result of any pair type.
#[track_caller]
fn assert_rejected<T: std::fmt::Debug>(
    parsed: Result<T, PairError>,
    field: &str,
    value: &str,
    reason: &str,
) {
    let err = match parsed {
        Err(e) => e,
        Ok(pair) => panic!("expected `{field}` to be rejected, the pair was accepted: {pair:?}"),
    };
    match &err {
        PairError::Invalid {
            field: f,
            value: v,
            reason: r,
        } => {
            assert_eq!(*f, field, "wrong field in {err}");
            assert_eq!(v, value, "wrong value in {err}");
            assert!(r.contains(reason), "reason {r:?} lacks {reason:?}");
        }
        other => panic!("expected PairError::Invalid on `{field}`, got {other:?}"),
    }
    let msg = err.to_string();
    assert!(
        msg.contains(&format!("`{field}`")),
        "message does not name `{field}`: {msg}"
    );
    assert!(
        msg.contains(&format!("= {value}")),
        "message does not give the value {value}: {msg}"
    );
    assert!(
        msg.contains(reason),
        "message does not give the reason {reason:?}: {msg}"
    );
}

/// Parses `text` (which must be accepted by the field checks) and builds the drive.
#[track_caller]
fn drive_of(text: &str) -> Result<FaceGearDrive, GeometryError> {
    FaceGearDrive::try_new(&accepted(text))
}

/// Asserts that `text` fails to parse with `PairError::Parse` at the 1-based `line`,
/// with `message` containing every one of `words`; the Display message must start with
/// `origin:line:column:`. Returns the column.
#[track_caller]
fn assert_parse_error(text: &str, line: usize, words: &[&str]) -> usize {
    let err = match GearPair::from_toml_str(text, ORIGIN) {
        Err(e) => e,
        Ok(pair) => panic!("expected a parse error, the pair was accepted: {pair:?}"),
    };
    let column = match &err {
        PairError::Parse {
            origin,
            line: l,
            column,
            message,
        } => {
            assert_eq!(origin, ORIGIN);
            assert_eq!(*l, line, "wrong line in {err}");
            assert!(*column >= 1, "column must be 1-based: {err}");
            for w in words {
                assert!(message.contains(w), "message {message:?} lacks {w:?}");
            }
            *column
        }
        other => panic!("expected PairError::Parse, got {other:?}"),
    };
    let msg = err.to_string();
    assert!(
        msg.starts_with(&format!("{ORIGIN}:{line}:{column}: ")),
        "message does not start with origin:line:column: {msg}"
    );
    column
}

// ---------------------------------------------------------------- accepted pairs

#[test]
fn default_pair_is_accepted_and_lies_within_its_limits() {
    let pair = match GearPair::default_pair() {
        Ok(p) => p,
        Err(e) => panic!("default pair rejected: {e}"),
    };
    assert_eq!(pair, accepted(DEFAULT_PAIR_TOML));
    let drive = match FaceGearDrive::try_new(&pair) {
        Ok(d) => d,
        Err(e) => panic!("default drive rejected: {e}"),
    };
    assert!(
        (drive.l1.radius - L1_DEFAULT_MM).abs() < 0.01,
        "L1 = {}",
        drive.l1.radius
    );
    assert!(
        (drive.l2.radius - L2_DEFAULT_MM).abs() < 0.01,
        "L2 = {}",
        drive.l2.radius
    );
    assert!(drive.l1.radius <= pair.face_gear.inner_radius_mm);
    assert!(pair.face_gear.outer_radius_mm <= drive.l2.radius);
}

#[test]
fn narrower_face_width_inside_the_limits_is_accepted() {
    let text = edited(
        "inner_radius_mm = 222.0\nouter_radius_mm = 266.0",
        "inner_radius_mm = 225.0\nouter_radius_mm = 260.0",
    );
    let drive = match drive_of(&text) {
        Ok(d) => d,
        Err(e) => panic!("valid pair rejected: {e}"),
    };
    assert_eq!(drive.pair.face_gear.inner_radius_mm, 225.0);
    assert_eq!(drive.pair.face_gear.outer_radius_mm, 260.0);
}

// ---------------------------------------------------------------- tooth counts

#[test]
fn pinion_teeth_equal_to_shaper_teeth_is_rejected() {
    assert_invalid(
        &edited("teeth = 25", "teeth = 28"),
        "pinion.teeth",
        "28",
        "must be less than shaper.teeth (28)",
    );
}

#[test]
fn pinion_teeth_above_shaper_teeth_is_rejected() {
    assert_invalid(
        &edited("teeth = 25", "teeth = 30"),
        "pinion.teeth",
        "30",
        "must be less than shaper.teeth (28)",
    );
}

#[test]
fn pinion_teeth_below_the_minimum_is_rejected() {
    assert_invalid(
        &edited("teeth = 25", "teeth = 7"),
        "pinion.teeth",
        "7",
        "must be at least 8",
    );
}

#[test]
fn face_gear_teeth_equal_to_shaper_teeth_is_rejected() {
    assert_invalid(
        &edited("teeth = 160", "teeth = 28"),
        "face_gear.teeth",
        "28",
        "must exceed shaper.teeth (28)",
    );
}

#[test]
fn face_gear_teeth_below_shaper_teeth_is_rejected() {
    assert_invalid(
        &edited("teeth = 160", "teeth = 20"),
        "face_gear.teeth",
        "20",
        "must exceed shaper.teeth (28)",
    );
}

// ---------------------------------------------------------------- [pair]

#[test]
fn zero_module_is_rejected() {
    assert_invalid(
        &edited("module_mm = 3.0", "module_mm = 0"),
        "pair.module_mm",
        "0",
        "positive",
    );
}

#[test]
fn negative_module_is_rejected() {
    assert_invalid(
        &edited("module_mm = 3.0", "module_mm = -3"),
        "pair.module_mm",
        "-3",
        "positive",
    );
}

#[test]
fn non_finite_module_is_rejected() {
    assert_invalid(
        &edited("module_mm = 3.0", "module_mm = nan"),
        "pair.module_mm",
        "NaN",
        "finite",
    );
    assert_invalid(
        &edited("module_mm = 3.0", "module_mm = inf"),
        "pair.module_mm",
        "inf",
        "finite",
    );
}

#[test]
fn pressure_angle_below_range_is_rejected() {
    assert_invalid(
        &edited("pressure_angle_deg = 25.0", "pressure_angle_deg = 5"),
        "pair.pressure_angle_deg",
        "5",
        "must lie in [10, 35]",
    );
}

#[test]
fn pressure_angle_above_range_is_rejected() {
    assert_invalid(
        &edited("pressure_angle_deg = 25.0", "pressure_angle_deg = 50"),
        "pair.pressure_angle_deg",
        "50",
        "must lie in [10, 35]",
    );
}

#[test]
fn shaft_angle_below_range_is_rejected() {
    assert_invalid(
        &edited("shaft_angle_deg = 90.0", "shaft_angle_deg = 20.0"),
        "pair.shaft_angle_deg",
        "20",
        "must lie in [30, 150]",
    );
}

#[test]
fn shaft_angle_above_range_is_rejected() {
    assert_invalid(
        &edited("shaft_angle_deg = 90.0", "shaft_angle_deg = 180.0"),
        "pair.shaft_angle_deg",
        "180",
        "must lie in [30, 150]",
    );
}

// ---------------------------------------------------------------- [face_gear]

#[test]
fn inner_radius_below_undercut_limit_is_rejected() {
    let err = match drive_of(&edited(
        "inner_radius_mm = 222.0",
        "inner_radius_mm = 200.0",
    )) {
        Err(e) => e,
        Ok(_) => panic!("inner radius 200 mm below L1 was accepted"),
    };
    match err {
        GeometryError::InnerRadiusBelowUndercut {
            inner_radius_mm,
            l1_mm,
        } => {
            assert_eq!(inner_radius_mm, 200.0);
            assert!((l1_mm - L1_DEFAULT_MM).abs() < 0.01, "L1 = {l1_mm}");
        }
        ref other => panic!("expected InnerRadiusBelowUndercut, got {other:?}"),
    }
    let msg = err.to_string();
    for w in [
        "`face_gear.inner_radius_mm`",
        "= 200",
        "undercut",
        "L1 = 219.6",
    ] {
        assert!(msg.contains(w), "message lacks {w:?}: {msg}");
    }
}

#[test]
fn outer_radius_above_pointing_limit_is_rejected() {
    let err = match drive_of(&edited(
        "outer_radius_mm = 266.0",
        "outer_radius_mm = 280.0",
    )) {
        Err(e) => e,
        Ok(_) => panic!("outer radius 280 mm above L2 was accepted"),
    };
    match err {
        GeometryError::OuterRadiusAbovePointing {
            outer_radius_mm,
            l2_mm,
        } => {
            assert_eq!(outer_radius_mm, 280.0);
            assert!((l2_mm - L2_DEFAULT_MM).abs() < 0.01, "L2 = {l2_mm}");
        }
        ref other => panic!("expected OuterRadiusAbovePointing, got {other:?}"),
    }
    let msg = err.to_string();
    for w in [
        "`face_gear.outer_radius_mm`",
        "= 280",
        "pointing",
        "L2 = 268.9",
    ] {
        assert!(msg.contains(w), "message lacks {w:?}: {msg}");
    }
}

#[test]
fn inner_radius_equal_to_outer_radius_is_rejected() {
    assert_invalid(
        &edited("inner_radius_mm = 222.0", "inner_radius_mm = 266.0"),
        "face_gear.outer_radius_mm",
        "266",
        "must exceed face_gear.inner_radius_mm (266)",
    );
}

#[test]
fn inner_radius_above_outer_radius_is_rejected() {
    assert_invalid(
        &edited("inner_radius_mm = 222.0", "inner_radius_mm = 270.0"),
        "face_gear.outer_radius_mm",
        "266",
        "must exceed face_gear.inner_radius_mm (270)",
    );
}

#[test]
fn face_gear_addendum_not_below_shaper_addendum_is_rejected() {
    assert_invalid(
        &edited(
            "addendum_coefficient = 1.0\ninner",
            "addendum_coefficient = 1.25\ninner",
        ),
        "face_gear.addendum_coefficient",
        "1.25",
        "must be less than shaper.addendum_coefficient (1.25)",
    );
}

// ---------------------------------------------------------------- tool proportions

#[test]
fn rack_tip_round_too_large_is_rejected() {
    let err = match drive_of(&edited(
        "rack_tip_radius_coefficient = 0.25",
        "rack_tip_radius_coefficient = 0.6",
    )) {
        Err(e) => e,
        Ok(_) => panic!("an oversized rack tip round was accepted"),
    };
    match &err {
        GeometryError::Proportions { field, reason } => {
            assert_eq!(*field, "pinion.rack_tip_radius_coefficient");
            assert!(reason.contains("does not fit"), "{reason}");
        }
        other => panic!("expected GeometryError::Proportions, got {other:?}"),
    }
    let msg = err.to_string();
    assert!(
        msg.contains("`pinion.rack_tip_radius_coefficient`"),
        "{msg}"
    );
    assert!(msg.contains("overlap"), "{msg}");
}

#[test]
fn pinion_dedendum_deeper_than_pitch_radius_is_rejected() {
    let err = match drive_of(&edited(
        "dedendum_coefficient = 1.25",
        "dedendum_coefficient = 20.0",
    )) {
        Err(e) => e,
        Ok(_) => panic!("a dedendum below the pinion axis was accepted"),
    };
    match &err {
        GeometryError::Proportions { field, reason } => {
            assert_eq!(*field, "pinion.dedendum_coefficient");
            assert!(reason.contains("not positive"), "{reason}");
        }
        other => panic!("expected GeometryError::Proportions, got {other:?}"),
    }
    assert!(
        err.to_string().contains("`pinion.dedendum_coefficient`"),
        "{err}"
    );
}

// ---------------------------------------------------------------- material, operating, wear

#[test]
fn poisson_ratio_of_one_half_is_rejected() {
    assert_invalid(
        &edited("poisson_ratio = 0.3", "poisson_ratio = 0.5"),
        "material.poisson_ratio",
        "0.5",
        "must lie in [0, 0.5)",
    );
}

#[test]
fn negative_youngs_modulus_is_rejected() {
    assert_invalid(
        &edited(
            "youngs_modulus_mpa = 210000.0",
            "youngs_modulus_mpa = -210000.0",
        ),
        "material.youngs_modulus_mpa",
        "-210000",
        "positive",
    );
}

#[test]
fn zero_density_is_rejected() {
    assert_invalid(
        &edited("density_kg_m3 = 7850.0", "density_kg_m3 = 0.0"),
        "material.density_kg_m3",
        "0",
        "positive",
    );
}

#[test]
fn zero_speed_is_rejected() {
    assert_invalid(
        &edited("pinion_speed_rpm = 1800.0", "pinion_speed_rpm = 0.0"),
        "operating.pinion_speed_rpm",
        "0",
        "positive",
    );
}

#[test]
fn negative_torque_is_rejected() {
    assert_invalid(
        &edited("pinion_torque_nm = 200.0", "pinion_torque_nm = -200.0"),
        "operating.pinion_torque_nm",
        "-200",
        "zero or a positive",
    );
}

#[test]
fn infinite_torque_is_rejected() {
    assert_invalid(
        &edited("pinion_torque_nm = 200.0", "pinion_torque_nm = inf"),
        "operating.pinion_torque_nm",
        "inf",
        "finite",
    );
}

#[test]
fn negative_wear_coefficient_is_rejected() {
    // f64's Display writes the value back in full decimal form.
    assert_invalid(
        &edited(
            "wear_coefficient_m2_per_n = 1e-18",
            "wear_coefficient_m2_per_n = -1e-18",
        ),
        "wear.wear_coefficient_m2_per_n",
        "-1e-18",
        "zero or a positive",
    );
}

// ---------------------------------------------------------------- malformed TOML

#[test]
fn unclosed_table_header_is_a_parse_error_on_its_line() {
    let text = edited("[pinion]", "[pinion");
    let line = line_of(&text, "[pinion");
    let column = assert_parse_error(&text, line, &["unclosed table", "`]`"]);
    // The error points at the end of `[pinion`.
    assert_eq!(column, "[pinion".len() + 1);
}

#[test]
fn value_of_the_wrong_type_is_a_parse_error_on_its_line() {
    let text = edited("teeth = 25", "teeth = \"25\"");
    let line = line_of(&text, "teeth = \"25\"");
    let column = assert_parse_error(&text, line, &["invalid type", "string", "u32"]);
    // The message itself does not name the key (see
    // `wrong_type_message_names_the_key`); the column points at the value.
    assert_eq!(column, "teeth = ".len() + 1);
}

#[test]
fn negative_tooth_count_is_a_parse_error_on_its_line() {
    let text = edited("teeth = 25", "teeth = -25");
    let line = line_of(&text, "teeth = -25");
    assert_parse_error(&text, line, &["-25", "u32"]);
}

#[test]
fn unknown_key_is_a_parse_error_naming_it_on_its_line() {
    let text = edited("[pinion]\n", "[pinion]\ncolour = \"red\"\n");
    let line = line_of(&text, "colour = \"red\"");
    let column = assert_parse_error(&text, line, &["unknown field", "`colour`"]);
    assert_eq!(column, 1);
}

#[test]
fn missing_key_is_a_parse_error_naming_it_at_its_table() {
    let text = edited("teeth = 160\n", "");
    // The span of a missing key is its table, so the error points at its header.
    let line = line_of(&text, "[face_gear]");
    let column = assert_parse_error(&text, line, &["missing field", "`teeth`"]);
    assert_eq!(column, 1);
}

#[test]
fn duplicate_key_is_a_parse_error_on_its_second_definition() {
    let text = edited(
        "outer_radius_mm = 266.0",
        "outer_radius_mm = 266.0\nouter_radius_mm = 260.0",
    );
    let line = line_of(&text, "outer_radius_mm = 260.0");
    assert_parse_error(&text, line, &["duplicate key"]);
}

// ---------------------------------------------------------------- files

#[test]
fn missing_file_is_a_read_error_naming_the_path() {
    let dir = match tempfile::tempdir() {
        Ok(d) => d,
        Err(e) => panic!("cannot create a temporary directory: {e}"),
    };
    let path = dir.path().join("no-such-pair.toml");
    let err = match GearPair::from_file(&path) {
        Err(e) => e,
        Ok(pair) => panic!("a missing file gave a pair: {pair:?}"),
    };
    let shown = path.display().to_string();
    match &err {
        PairError::Read { path: p, reason } => {
            assert_eq!(*p, shown);
            assert!(!reason.is_empty());
        }
        other => panic!("expected PairError::Read, got {other:?}"),
    }
    let msg = err.to_string();
    assert!(msg.contains("cannot read"), "{msg}");
    assert!(
        msg.contains(&shown),
        "message does not name the path: {msg}"
    );
}

#[test]
fn parse_error_in_a_file_names_the_file_as_origin() {
    let dir = match tempfile::tempdir() {
        Ok(d) => d,
        Err(e) => panic!("cannot create a temporary directory: {e}"),
    };
    let path = dir.path().join("bad-pair.toml");
    let text = edited("[pinion]\n", "[pinion]\ncolour = \"red\"\n");
    if let Err(e) = std::fs::write(&path, &text) {
        panic!("cannot write {}: {e}", path.display());
    }
    let shown = path.display().to_string();
    match GearPair::from_file(&path) {
        Err(PairError::Parse { origin, line, .. }) => {
            assert_eq!(origin, shown);
            assert_eq!(line, line_of(&text, "colour"));
        }
        other => panic!("expected PairError::Parse, got {other:?}"),
    }
}

// ---------------------------------------------------------------- tool proportions and messages

#[test]
fn pinion_undercut_by_the_rack_cutter_is_rejected() {
    // At 25 deg with dedendum 1.25 and rack tip round 0.25 the rack's straight flank
    // ends 1.1057 m below the pitch line, beyond r_p sin^2(alpha) for N <= 12: the
    // pinion is undercut and its involute and fillet do not meet.
    // The shaper keeps within pinion.teeth + 4 (checked at load, issue 16).
    let text = edited("teeth = 25", "teeth = 10").replacen("teeth = 28", "teeth = 12", 1);
    match drive_of(&text) {
        Err(GeometryError::Proportions { field, reason }) => {
            assert_eq!(field, "pinion.teeth");
            assert!(reason.contains("undercut"), "{reason}");
        }
        other => panic!("expected an undercut rejection on `pinion.teeth`, got {other:?}"),
    }
}

#[test]
fn wrong_type_message_names_the_key() {
    let text = edited("teeth = 25", "teeth = \"25\"");
    match GearPair::from_toml_str(&text, ORIGIN) {
        Err(e @ PairError::Parse { .. }) => {
            assert!(e.to_string().contains("teeth"), "{e}");
        }
        other => panic!("expected PairError::Parse, got {other:?}"),
    }
}

#[test]
fn shaper_tip_round_too_large_is_a_proportions_error() {
    let text = edited(
        "teeth = 28\naddendum_coefficient = 1.25\ntip_radius_coefficient = 0.25",
        "teeth = 28\naddendum_coefficient = 1.25\ntip_radius_coefficient = 3.0",
    );
    match drive_of(&text) {
        Err(GeometryError::Proportions { field, .. }) => {
            assert_eq!(field, "shaper.tip_radius_coefficient");
        }
        other => panic!("expected Proportions on `shaper.tip_radius_coefficient`, got {other:?}"),
    }
}

#[test]
fn pinion_face_width_must_cover_the_face_gear() {
    let text = edited("# face_width_mm = 50.0", "face_width_mm = 5.0");
    match GearPair::from_toml_str(&text, ORIGIN) {
        Err(
            e @ PairError::Invalid {
                field: "pinion.face_width_mm",
                ..
            },
        ) => {
            assert!(e.to_string().contains("face width"), "{e}");
        }
        other => panic!("expected Invalid on `pinion.face_width_mm`, got {other:?}"),
    }
}

#[test]
fn dynamics_table_is_optional_and_checked() {
    // Absent: defaults. Present with a bad value: the field is named.
    let pair = GearPair::from_toml_str(DEFAULT_PAIR_TOML, ORIGIN).unwrap();
    assert_eq!(pair.dynamics.mesh_error_um, 25.0);
    let text = format!("{DEFAULT_PAIR_TOML}\n[dynamics]\nbacklash_mm = -0.1\n");
    match GearPair::from_toml_str(&text, ORIGIN) {
        Err(
            e @ PairError::Invalid {
                field: "dynamics.backlash_mm",
                ..
            },
        ) => {
            assert!(e.to_string().contains("positive"), "{e}");
        }
        other => panic!("expected Invalid on dynamics.backlash_mm, got {other:?}"),
    }
    let text = format!(
        "{DEFAULT_PAIR_TOML}\n[dynamics.mesh_stiffness]\nk0_n_per_mm = 1000.0\ncos_n_per_mm = [800.0, 300.0]\n"
    );
    match GearPair::from_toml_str(&text, ORIGIN) {
        Err(
            e @ PairError::Invalid {
                field: "dynamics.mesh_stiffness",
                ..
            },
        ) => {
            assert!(e.to_string().contains("positive"), "{e}");
        }
        other => panic!("expected Invalid on dynamics.mesh_stiffness, got {other:?}"),
    }
    // Two lists of different lengths (issue 30): the second is named, with both counts.
    let text = format!(
        "{DEFAULT_PAIR_TOML}\n[dynamics.mesh_stiffness]\nk0_n_per_mm = 1000.0\ncos_n_per_mm = [80.0, 30.0]\nsin_n_per_mm = [10.0, 5.0, 1.0]\n"
    );
    match GearPair::from_toml_str(&text, ORIGIN) {
        Err(
            e @ PairError::Invalid {
                field: "dynamics.mesh_stiffness.sin_n_per_mm",
                ..
            },
        ) => {
            let m = e.to_string();
            assert!(m.contains("3 harmonics") && m.contains("(2)"), "{m}");
        }
        other => panic!("expected Invalid on dynamics.mesh_stiffness.sin_n_per_mm, got {other:?}"),
    }
    // One list omitted: a series of the other kind alone, accepted.
    let text = format!(
        "{DEFAULT_PAIR_TOML}\n[dynamics.mesh_stiffness]\nk0_n_per_mm = 1000.0\ncos_n_per_mm = [80.0, 30.0]\n"
    );
    let pair = GearPair::from_toml_str(&text, ORIGIN).unwrap();
    assert_eq!(pair.dynamics.mesh_stiffness.unwrap().cos_n_per_mm.len(), 2);
}

// ---------------------------------------------------------------- cylindrical pair file:
// pitch errors, flank modifications, lubrication, wear threshold (issue 8)

mod cylindrical_pair_data {
    use super::ORIGIN;
    use facegear::cylindrical::pair_errors::{
        ProfileModification, lubricant, modification, pair_composite_roughness, pitch_deviations,
    };
    use facegear::excitation::pitch_error::{PitchDeviations, PitchTolerance};
    use facegear::gear_data::cylindrical::{GearIndex, PitchErrorSource};
    use facegear::gear_data::{CylindricalPair, PairError};
    use std::path::Path;

    /// The spur seed pair's text (`geometry/spur-28-56-seed.toml`).
    const SPUR: &str = include_str!("../geometry/spur-28-56-seed.toml");
    /// Its gear 1 pitch-error table, as written.
    const GEAR1_PITCH: &str = "[gear1.pitch_errors]\niso_class = 6\nseed = 1\n";

    /// The spur seed text with `from` (exactly once) replaced by `to`.
    #[track_caller]
    fn edited(from: &str, to: &str) -> String {
        assert_eq!(
            SPUR.matches(from).count(),
            1,
            "the edit anchor {from:?} must occur exactly once in the spur seed pair"
        );
        SPUR.replacen(from, to, 1)
    }

    #[track_caller]
    fn accepted(text: &str) -> CylindricalPair {
        CylindricalPair::from_toml_str(text, ORIGIN)
            .unwrap_or_else(|e| panic!("expected the pair to be accepted, got: {e}"))
    }

    /// `text` must be rejected with `PairError::Invalid` on `field`, `value` written
    /// back and a reason containing `reason`, all three in the message.
    #[track_caller]
    fn assert_invalid(text: &str, field: &str, value: &str, reason: &str) {
        super::assert_rejected(
            CylindricalPair::from_toml_str(text, ORIGIN),
            field,
            value,
            reason,
        );
    }

    /// ISO 1328-1:2013, 5.2.3 rounding (µm), written out again for the test.
    fn round_um(v: f64) -> f64 {
        if v > 10.0 {
            v.round()
        } else if v >= 5.0 {
            (v * 2.0).round() / 2.0
        } else {
            (v * 10.0).round() / 10.0
        }
    }

    /// $(f_{pT}, F_{pT})$ in µm, ISO 1328-1:2013 eqs. (5), (6), rounded.
    fn iso_tolerances_um(class: i32, d: f64, m: f64) -> (f64, f64) {
        let step = 2f64.sqrt().powi(class - 5);
        (
            round_um((0.001 * d + 0.4 * m + 5.0) * step),
            round_um((0.002 * d + 0.55 * d.sqrt() + 0.7 * m + 12.0) * step),
        )
    }

    #[test]
    fn every_cylindrical_pair_file_still_parses() {
        let geometry = Path::new(env!("CARGO_MANIFEST_DIR")).join("geometry");
        for name in [
            "hcr-32-25-seed.toml",
            "ross-62-62.toml",
            "spur-28-56-seed.toml",
        ] {
            let pair = CylindricalPair::from_file(&geometry.join(name))
                .unwrap_or_else(|e| panic!("{name}: {e}"));
            for g in [GearIndex::Gear1, GearIndex::Gear2] {
                assert_eq!(modification(&pair, g), ProfileModification::default());
            }
            if name != "spur-28-56-seed.toml" {
                assert!(pair.gear1.pitch_errors.is_none() && pair.gear2.pitch_errors.is_none());
                assert!(pitch_deviations(&pair, GearIndex::Gear1).unwrap().is_none());
                assert!(pair.lubrication.is_none());
            }
        }
        CylindricalPair::default_pair().unwrap();
    }

    #[test]
    fn spur_seed_pair_reads_its_pitch_classes_lubrication_and_wear() {
        let pair = accepted(SPUR);
        assert_eq!(
            pair.pitch_error_source(GearIndex::Gear1),
            Some(PitchErrorSource::Iso1328 { class: 6, seed: 1 })
        );
        assert_eq!(
            pair.pitch_error_source(GearIndex::Gear2),
            Some(PitchErrorSource::Iso1328 { class: 6, seed: 2 })
        );
        // k_w0 = 1e-18 m^2/N = 1e-12 mm^2/N; threshold 2 um = 0.002 mm.
        let k = pair.wear_coefficient().unwrap();
        assert!((k - 1e-12).abs() <= 1e-27, "{k}");
        assert!((pair.wear_threshold() - 0.002).abs() <= 1e-18);
        // The written-out lubrication table equals the defaults.
        assert_eq!(pair.lubrication, Some(Default::default()));
        // Without the table, the seeds default per gear (1 and 2).
        let text = edited("iso_class = 6\nseed = 2\n", "iso_class = 6\n");
        assert_eq!(
            accepted(&text).pitch_error_source(GearIndex::Gear2),
            Some(PitchErrorSource::Iso1328 { class: 6, seed: 2 })
        );
    }

    #[test]
    fn spur_seed_pair_generates_deviations_within_iso_class_6() {
        let pair = accepted(SPUR);
        // z 28 / 56, m_n 4 mm, beta 0: d = 112 / 224 mm. Hand values: f_pT 9.492 ->
        // 9.5 um, F_pT 29.479 -> 29 um; f_pT 9.651 -> 9.5 um, F_pT 33.205 -> 33 um.
        for (gear, z, d, hand) in [
            (GearIndex::Gear1, 28, 112.0, (9.5, 29.0)),
            (GearIndex::Gear2, 56, 224.0, (9.5, 33.0)),
        ] {
            let (f_pt, cap_f_pt) = iso_tolerances_um(6, d, 4.0);
            assert_eq!((f_pt, cap_f_pt), hand);
            let p = pitch_deviations(&pair, gear).unwrap().unwrap();
            assert_eq!(p.teeth(), z);
            assert_eq!(p.cumulative()[0], 0.0, "tooth 0 is the datum");
            let single = p.single();
            assert!(single.iter().sum::<f64>().abs() < 1e-12, "pitches close");
            let max_single_um = single.iter().fold(0.0_f64, |m, f| m.max(f.abs())) * 1e3;
            let range_um = p.range() * 1e3;
            assert!(max_single_um <= f_pt + 1e-9, "{max_single_um} > {f_pt}");
            assert!(range_um <= cap_f_pt + 1e-9, "{range_um} > {cap_f_pt}");
            // At the limit of the class: one bound met.
            assert!(
                (max_single_um - f_pt).abs() < 1e-9 || (range_um - cap_f_pt).abs() < 1e-9,
                "neither bound reached: {max_single_um} / {range_um}"
            );
            // Reproducible, and the file's seed is the one used.
            assert_eq!(pitch_deviations(&pair, gear).unwrap().unwrap(), p);
            let tol = PitchTolerance::iso1328_2013(6, d, 4.0).unwrap();
            let seed = if gear == GearIndex::Gear1 { 1 } else { 2 };
            assert_eq!(PitchDeviations::generate(z, &tol, seed).unwrap(), p);
        }
    }

    #[test]
    fn measured_pitch_list_round_trips_in_mm_from_tooth_0() {
        let um: Vec<f64> = (0..28)
            .map(|k| 1.5 + 4.0 * (0.7 * f64::from(k)).sin())
            .collect();
        let list: Vec<String> = um.iter().map(|v| format!("{v:?}")).collect();
        let text = edited(
            GEAR1_PITCH,
            &format!(
                "[gear1.pitch_errors]\ncumulative_um = [{}]\n",
                list.join(", ")
            ),
        );
        let pair = accepted(&text);
        let p = pitch_deviations(&pair, GearIndex::Gear1).unwrap().unwrap();
        assert_eq!(p.teeth(), 28);
        for (k, (got, v)) in p.cumulative().iter().zip(&um).enumerate() {
            let want = (v - um[0]) * 1e-3;
            assert!((got - want).abs() <= 1e-15, "tooth {k}: {got} != {want}");
        }
        // Gear 2 keeps its generated set.
        assert_eq!(
            pitch_deviations(&pair, GearIndex::Gear2)
                .unwrap()
                .unwrap()
                .teeth(),
            56
        );
    }

    #[test]
    fn pitch_errors_with_both_or_neither_source_are_rejected() {
        let both = edited(
            GEAR1_PITCH,
            &format!(
                "[gear1.pitch_errors]\niso_class = 6\ncumulative_um = [{}]\n",
                ["0.0"; 28].join(", ")
            ),
        );
        assert_invalid(
            &both,
            "gear1.pitch_errors",
            "both cumulative_um and iso_class",
            "exactly one of cumulative_um",
        );
        let neither = edited("iso_class = 6\nseed = 2\n", "");
        assert_invalid(
            &neither,
            "gear2.pitch_errors",
            "neither cumulative_um nor iso_class",
            "exactly one of cumulative_um",
        );
    }

    #[test]
    fn measured_pitch_list_of_the_wrong_length_or_not_finite_is_rejected() {
        let short = edited(
            GEAR1_PITCH,
            &format!(
                "[gear1.pitch_errors]\ncumulative_um = [{}]\n",
                ["1.0"; 27].join(", ")
            ),
        );
        assert_invalid(
            &short,
            "gear1.pitch_errors.cumulative_um",
            "27 values",
            "one value per tooth, gear1.teeth = 28",
        );
        let mut values = vec!["0.5"; 28];
        values[3] = "inf";
        let infinite = edited(
            GEAR1_PITCH,
            &format!(
                "[gear1.pitch_errors]\ncumulative_um = [{}]\n",
                values.join(", ")
            ),
        );
        assert_invalid(
            &infinite,
            "gear1.pitch_errors.cumulative_um",
            "inf",
            "entry 3 (tooth 3) must be a finite number",
        );
        let with_seed = edited(
            GEAR1_PITCH,
            &format!(
                "[gear1.pitch_errors]\nseed = 4\ncumulative_um = [{}]\n",
                ["0.5"; 28].join(", ")
            ),
        );
        assert_invalid(
            &with_seed,
            "gear1.pitch_errors.seed",
            "4",
            "only used with iso_class",
        );
    }

    #[test]
    fn pitch_class_outside_1_to_11_or_the_standards_range_is_rejected() {
        for class in ["0", "12"] {
            let text = edited(
                "iso_class = 6\nseed = 2\n",
                &format!("iso_class = {class}\nseed = 2\n"),
            );
            assert_invalid(
                &text,
                "gear2.pitch_errors.iso_class",
                class,
                "ISO 1328-1:2013 flank tolerance class 1 to 11",
            );
        }
        // m_n 0.4 mm is below ISO 1328-1's 0.5 mm.
        let text = edited("module_mm = 4.0", "module_mm = 0.4");
        assert_invalid(
            &text,
            "gear1.pitch_errors.iso_class",
            "6",
            "range of application: pair.module_mm = 0.4 is outside 0.5 to 70 mm",
        );
        // An unknown key in the table is a parse error naming it.
        let text = edited(
            GEAR1_PITCH,
            "[gear1.pitch_errors]\niso_class = 6\ngrade = 6\n",
        );
        match CylindricalPair::from_toml_str(&text, ORIGIN) {
            Err(PairError::Parse { message, .. }) => {
                assert!(message.contains("grade"), "{message}")
            }
            other => panic!("expected a parse error, got {other:?}"),
        }
    }

    #[test]
    fn bad_flank_modifications_are_rejected_naming_the_field() {
        let with = |body: &str| format!("{SPUR}\n[gear2.modification]\n{body}\n");
        assert_invalid(
            &with("tip_relief_um = -1.0\ntip_relief_length_mm = 2.0"),
            "gear2.modification.tip_relief_um",
            "-1",
            "must be zero or a positive finite number",
        );
        assert_invalid(
            &with("tip_relief_um = 10.0"),
            "gear2.modification.tip_relief_length_mm",
            "missing",
            "is needed with tip_relief_um > 0",
        );
        assert_invalid(
            &with("tip_relief_um = 10.0\ntip_relief_length_mm = 0.0"),
            "gear2.modification.tip_relief_length_mm",
            "0",
            "must be a positive finite number",
        );
        assert_invalid(
            &with("crowning_um = -2.0"),
            "gear2.modification.crowning_um",
            "-2",
            "must be zero or a positive finite number",
        );
    }

    #[test]
    fn flank_modification_relief_at_hand_computed_points() {
        let text = format!(
            "{SPUR}\n[gear1.modification]\ntip_relief_um = 12.0\ntip_relief_length_mm = 3.0\ncrowning_um = 6.0\n"
        );
        let pair = accepted(&text);
        let m = modification(&pair, GearIndex::Gear1);
        assert_eq!(
            m,
            ProfileModification {
                tip_relief: 0.012,
                tip_relief_length: 3.0,
                crowning: 0.006
            }
        );
        assert_eq!(
            modification(&pair, GearIndex::Gear2),
            ProfileModification::default()
        );
        let b = pair.pair.face_width_mm; // 40 mm
        let near = |a: f64, e: f64| assert!((a - e).abs() <= 1e-15, "{a} != {e}");
        near(m.relief(0.0, 20.0, b), 0.012); // tip end, mid-face
        near(m.relief(-1.0, 20.0, b), 0.012); // clamped at d = 0
        near(m.relief(1.0, 20.0, b), 0.008); // 12 (1 - 1/3)
        near(m.relief(2.25, 20.0, b), 0.003); // 12 (1 - 0.75)
        near(m.relief(3.0, 20.0, b), 0.0);
        near(m.relief(10.0, 20.0, b), 0.0);
        near(m.relief(10.0, 0.0, b), 0.006); // face edges: C_b
        near(m.relief(10.0, 40.0, b), 0.006);
        near(m.relief(10.0, 30.0, b), 0.0015); // 6 (0.5)^2
        near(m.relief(1.5, 5.0, b), 0.006 + 0.006 * 0.5625); // 6 + 6 (0.75)^2
    }

    #[test]
    fn lubrication_defaults_in_internal_units_and_checks() {
        // hcr-32-25 has no [lubrication] table: the defaults.
        let hcr = CylindricalPair::default_pair().unwrap();
        assert!(hcr.lubrication.is_none());
        for pair in [hcr, accepted(SPUR)] {
            let (lub, rq) = lubricant(&pair);
            // 0.023 Pa s = 2.3e-8 MPa s; 20 /GPa = 0.02 /MPa; 0.4 um = 4e-4 mm.
            assert!((lub.viscosity - 2.3e-8).abs() <= 1e-22, "{}", lub.viscosity);
            assert!((lub.pressure_viscosity - 0.02).abs() <= 1e-16);
            assert!((rq[0] - 4e-4).abs() <= 1e-18 && (rq[1] - 4e-4).abs() <= 1e-18);
            let r = pair_composite_roughness(&pair);
            assert!((r - 4e-4 * 2f64.sqrt()).abs() <= 1e-18, "{r}");
            assert!((pair.wear_threshold() - 0.002).abs() <= 1e-18);
        }
        // A partial table keeps the other defaults.
        let text = edited("gear2_roughness_rq_um = 0.4\n", "");
        let text = text.replace("gear1_roughness_rq_um = 0.4", "gear1_roughness_rq_um = 0.8");
        let (_, rq) = lubricant(&accepted(&text));
        assert!((rq[0] - 8e-4).abs() <= 1e-18 && (rq[1] - 4e-4).abs() <= 1e-18);
        // Bad values name their field.
        assert_invalid(
            &edited(
                "dynamic_viscosity_pa_s = 0.023",
                "dynamic_viscosity_pa_s = 0.0",
            ),
            "lubrication.dynamic_viscosity_pa_s",
            "0",
            "must be a positive finite number",
        );
        assert_invalid(
            &edited(
                "pressure_viscosity_per_gpa = 20.0",
                "pressure_viscosity_per_gpa = -20.0",
            ),
            "lubrication.pressure_viscosity_per_gpa",
            "-20",
            "must be a positive finite number",
        );
        assert_invalid(
            &edited("gear2_roughness_rq_um = 0.4", "gear2_roughness_rq_um = nan"),
            "lubrication.gear2_roughness_rq_um",
            "NaN",
            "must be a positive finite number",
        );
        assert_invalid(
            &edited("threshold_um = 2.0", "threshold_um = 0.0"),
            "wear.threshold_um",
            "0",
            "must be a positive finite number",
        );
        // [wear] without threshold_um: the 2 um default.
        let pair = accepted(&edited("threshold_um = 2.0\n", ""));
        assert!((pair.wear_threshold() - 0.002).abs() <= 1e-18);
    }
}
