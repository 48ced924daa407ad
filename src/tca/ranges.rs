//! The documented ranges of the misalignments a TCA accepts.
//!
//! A misalignment moves the bearing contact over the flanks, the drive stays nearly
//! conjugate (the TE of a face-gear drive with a spur pinion hardly changes, Litvin et
//! al., NASA/CR-2000-209909, sec. 7): on the default pair (module 3 mm, face width
//! 44 mm) the path of contact moves about 14 mm along the face width per mm of offset
//! $\Delta E$, 53 mm per mm of face-gear axial shift $\Delta q$ and 330 mm per degree of
//! shaft-angle error $\Delta\gamma$. Past the ends of the face width, the pinion tip
//! and the face-gear top land the contact goes on as edge contact, which holds
//! while the edge still touches the mating flank. The ranges below keep the contact within that model, and beyond them a value
//! is not a misalignment but another assembly:
//! - $|\Delta E| \le$ [`MAX_OFFSET_MODULES`] $m$ (0.5 m: the bearing moves half the
//!   face width; an offset of a module is a crossed-axes design, not an error);
//! - $|\Delta q| \le$ [`MAX_FACE_GEAR_AXIAL_MODULES`] $m$ (0.25 m: the most sensitive
//!   one, the bearing moves about the face width and down the profile toward the
//!   fillet; a quarter module changes the backlash like a tooth thickness does);
//! - $|\Delta\gamma| \le$ [`MAX_SHAFT_ANGLE_ERROR_DEG`] (0.25 deg: the bearing moves
//!   about twice the face width, and the edge contact spans the whole path);
//! - $|\Delta z_1| \le$ [`MAX_PINION_AXIAL_MODULES`] $m$ (1 m: the pinion teeth
//!   overhang the face width by a module at each end by default, so within this shift
//!   they still cover it; the spur pinion's flank is a cylinder, a shift along it moves
//!   only its ends).

use super::error::TcaError;
use super::placement::Misalignment;
use crate::geometry::FaceGearDrive;

/// Largest offset of the pinion axis, $|\Delta E|$, in modules.
pub const MAX_OFFSET_MODULES: f64 = 0.5;
/// Largest axial shift of the face gear, $|\Delta q|$, in modules.
pub const MAX_FACE_GEAR_AXIAL_MODULES: f64 = 0.25;
/// Largest shaft-angle error $|\Delta\gamma|$ (deg).
pub const MAX_SHAFT_ANGLE_ERROR_DEG: f64 = 0.25;
/// Largest axial shift of the pinion, $|\Delta z_1|$, in modules.
pub const MAX_PINION_AXIAL_MODULES: f64 = 1.0;

/// One misalignment's field name, value, limit and unit (lengths mm, the angle deg).
struct Range {
    field: &'static str,
    value: f64,
    limit: f64,
    unit: &'static str,
    why: &'static str,
}

fn ranges(drive: &FaceGearDrive, m: &Misalignment) -> [Range; 4] {
    let module = drive.pair.module();
    [
        Range {
            field: "misalignment.offset",
            value: m.offset,
            limit: MAX_OFFSET_MODULES * module,
            unit: "mm",
            why: "0.5 module: a larger offset is a crossed-axes design, not a misalignment",
        },
        Range {
            field: "misalignment.face_gear_axial",
            value: m.face_gear_axial,
            limit: MAX_FACE_GEAR_AXIAL_MODULES * module,
            unit: "mm",
            why: "0.25 module: the contact moves about the face width and into the fillet",
        },
        Range {
            field: "misalignment.shaft_angle",
            value: m.shaft_angle.to_degrees(),
            limit: MAX_SHAFT_ANGLE_ERROR_DEG,
            unit: "deg",
            why: "the contact moves about twice the face width, all of it edge contact",
        },
        Range {
            field: "misalignment.pinion_axial",
            value: m.pinion_axial,
            limit: MAX_PINION_AXIAL_MODULES * module,
            unit: "mm",
            why: "1 module: beyond it the pinion's end enters the face width",
        },
    ]
}

/// Refuses a misalignment that is not finite or lies outside its documented range
/// ([`TcaError::OutOfRange`] names the field, the value and the limit).
pub fn check_misalignment(drive: &FaceGearDrive, m: &Misalignment) -> Result<(), TcaError> {
    for r in ranges(drive, m) {
        if !r.value.is_finite() {
            return Err(TcaError::NotFinite {
                field: r.field,
                value: r.value,
            });
        }
        if r.value.abs() > r.limit {
            return Err(TcaError::OutOfRange {
                field: r.field,
                value: r.value,
                limit: r.limit,
                unit: r.unit,
                why: r.why,
            });
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gear_data::GearPair;

    #[test]
    fn each_range_refuses_just_beyond_its_limit() {
        let drive = FaceGearDrive::try_new(&GearPair::default_pair().unwrap()).unwrap();
        let module = drive.pair.module();
        let just = 1.0 + 1e-9;
        let cases = [
            (
                "misalignment.offset",
                Misalignment {
                    offset: -MAX_OFFSET_MODULES * module * just,
                    ..Default::default()
                },
            ),
            (
                "misalignment.face_gear_axial",
                Misalignment {
                    face_gear_axial: MAX_FACE_GEAR_AXIAL_MODULES * module * just,
                    ..Default::default()
                },
            ),
            (
                "misalignment.shaft_angle",
                Misalignment {
                    shaft_angle: (MAX_SHAFT_ANGLE_ERROR_DEG * just).to_radians(),
                    ..Default::default()
                },
            ),
            (
                "misalignment.pinion_axial",
                Misalignment {
                    pinion_axial: MAX_PINION_AXIAL_MODULES * module * just,
                    ..Default::default()
                },
            ),
        ];
        for (field, m) in cases {
            match check_misalignment(&drive, &m) {
                Err(TcaError::OutOfRange {
                    field: f,
                    value,
                    limit,
                    ..
                }) => {
                    assert_eq!(f, field);
                    assert!(value.abs() > limit);
                }
                other => panic!("{field}: {other:?}"),
            }
            assert!(check_misalignment(&drive, &m.scaled(1.0 / just)).is_ok());
        }
    }

    /// A non-finite misalignment, positions and an approach out of range: the refusal
    /// carries the field and the value, the message the limit.
    #[test]
    fn option_refusals_carry_the_value() {
        let drive = FaceGearDrive::try_new(&GearPair::default_pair().unwrap()).unwrap();
        let m = Misalignment {
            shaft_angle: f64::NAN,
            ..Default::default()
        };
        let e = check_misalignment(&drive, &m).unwrap_err();
        assert!(matches!(
            e,
            TcaError::NotFinite {
                field: "misalignment.shaft_angle",
                ..
            }
        ));
        let run = |options| {
            crate::tca::run_tca(&drive, &options)
                .unwrap_err()
                .to_string()
        };
        let base = crate::tca::TcaOptions::default();
        let e = run(crate::tca::TcaOptions {
            positions: 1,
            ..base
        });
        assert_eq!(
            e,
            format!(
                "TCA: invalid option `positions`: must be between 2 and {}, got 1",
                crate::tca::path::MAX_POSITIONS
            )
        );
        let e = run(crate::tca::TcaOptions {
            approach: 2.0,
            ..base
        });
        assert_eq!(
            e,
            "TCA: invalid option `approach`: must be positive and at most 1 mm, got 2"
        );
    }
}
