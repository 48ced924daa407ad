//! Gear-pair data: the TOML file format, its parsing and the checks of every field.
//!
//! A pair file describes the spur pinion, the shaper that generates the face gear,
//! the face gear, the material, the operating point and the wear data. Lengths are in
//! mm, angles in degrees, speeds in rpm and torques in N m *in the file only*; the
//! accessors on [`GearPair`] return the crate's internal units (mm, N, MPa, s, rad).
//! Tooth proportions are coefficients of the module (`addendum_coefficient = 1.0`
//! means an addendum of one module).
//!
//! Checks here are those that need no geometry (counts, signs, ranges). Limits that
//! come from the generated surfaces (undercut L1, pointing L2) are checked by
//! [`crate::geometry`].

pub mod cylindrical;
mod dynamics_data;
mod error;
mod pair;
mod validate;

pub use cylindrical::CylindricalPair;
pub use dynamics_data::{DynamicsData, MeshStiffnessSeries};
pub use error::PairError;
pub use pair::{
    FaceGearData, GearPair, MaterialData, OperatingData, PairData, PinionData, PinionModifications,
    ReliefShape, ShaperData, WearData,
};
/// The pair ranges of the torques and the spur face width (`validate`'s docs give the
/// reasons).
pub use validate::{
    MAX_FACE_WIDTH_OVER_DIAMETER, MAX_LINE_LOAD_N_PER_MM, MAX_SPEED_RPM, MIN_LINE_LOAD_N_PER_MM,
    max_torque_nm, torque_range_nm,
};

/// The default pair (`geometry/face-gear-seed.toml`), embedded in the binary.
pub const DEFAULT_PAIR_TOML: &str = include_str!("../../geometry/face-gear-seed.toml");

/// Where a pair came from, for messages.
pub const DEFAULT_PAIR_NAME: &str = "embedded default pair (geometry/face-gear-seed.toml)";

/// Parses TOML text into a pair structure; `origin` names the source in errors.
pub(crate) fn parse_toml<T: serde::de::DeserializeOwned>(
    text: &str,
    origin: &str,
) -> Result<T, PairError> {
    toml::from_str(text).map_err(|e| PairError::parse(origin, text, &e))
}

/// Largest pair file (bytes): a pair takes a few kB, pitch errors of 1000 teeth some
/// 20 kB.
pub const MAX_PAIR_FILE_BYTES: u64 = 1 << 20;
/// Longest `name` of a pair (characters).
pub const MAX_NAME_CHARS: usize = 200;

/// Reads a pair file's text (at most [`MAX_PAIR_FILE_BYTES`]).
///
/// The size a file reports is not trusted: a character device (`/dev/zero`), a FIFO or
/// a file growing while it is read reports 0 or less than it gives. The text is read
/// through `Read::take(MAX_PAIR_FILE_BYTES + 1)`, so reading stops one byte past the
/// limit and the file is refused naming the bytes read and the limit.
pub(crate) fn read_pair_file(path: &std::path::Path) -> Result<String, PairError> {
    use std::io::Read;
    let read = |reason: String| PairError::Read {
        path: path.display().to_string(),
        reason,
    };
    let too_large = |what: String| {
        read(format!(
            "{what}, above the limit of {MAX_PAIR_FILE_BYTES} bytes for a pair file"
        ))
    };
    let file = std::fs::File::open(path).map_err(|e| read(e.to_string()))?;
    if let Ok(meta) = file.metadata() {
        if meta.is_dir() {
            return Err(read("is a directory".into()));
        }
        if meta.len() > MAX_PAIR_FILE_BYTES {
            return Err(too_large(format!("{} bytes", meta.len())));
        }
    }
    let mut bytes = Vec::new();
    file.take(MAX_PAIR_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| read(e.to_string()))?;
    if bytes.len() as u64 > MAX_PAIR_FILE_BYTES {
        return Err(too_large(format!(
            "reading stopped at {} bytes",
            bytes.len()
        )));
    }
    String::from_utf8(bytes).map_err(|e| {
        read(format!(
            "not UTF-8 text (invalid byte at offset {})",
            e.utf8_error().valid_up_to()
        ))
    })
}

/// `name`: not empty, at most [`MAX_NAME_CHARS`] characters, no control characters
/// (it is printed and, sanitised, becomes `mesh`'s default folder).
pub(crate) fn check_name(name: &str) -> Result<(), PairError> {
    let n = name.chars().count();
    let shown: String = name.chars().take(40).collect();
    if name.trim().is_empty() {
        return Err(PairError::invalid("name", "\"\"", "must not be empty"));
    }
    if n > MAX_NAME_CHARS {
        return Err(PairError::invalid(
            "name",
            format!("\"{shown}...\""),
            format!("{n} characters, at most {MAX_NAME_CHARS}"),
        ));
    }
    if name.chars().any(char::is_control) {
        return Err(PairError::invalid(
            "name",
            format!("{shown:?}"),
            "must not contain control characters (newlines, tabs, ...)",
        ));
    }
    Ok(())
}

impl GearPair {
    /// Parses and checks a pair from TOML text; `origin` names the source in errors.
    ///
    /// # Example
    /// ```
    /// use facegear::gear_data::{DEFAULT_PAIR_TOML, GearPair};
    ///
    /// let pair = GearPair::from_toml_str(DEFAULT_PAIR_TOML, "default")?;
    /// assert_eq!(pair.face_gear.teeth, 160);
    /// // A value out of its range is refused by field name, with its value.
    /// let bad = DEFAULT_PAIR_TOML.replace("pinion_torque_nm = 200.0", "pinion_torque_nm = 0.0");
    /// let err = GearPair::from_toml_str(&bad, "edited").unwrap_err().to_string();
    /// assert!(err.contains("operating.pinion_torque_nm"), "{err}");
    /// # Ok::<(), facegear::gear_data::PairError>(())
    /// ```
    pub fn from_toml_str(text: &str, origin: &str) -> Result<Self, PairError> {
        let pair: GearPair = parse_toml(text, origin)?;
        check_name(&pair.name)?;
        pair.validate()?;
        // Every command loads the pair at its torque (TCA placement, wear, FE decks,
        // Hertz): a zero torque fails deep inside, so it is refused here.
        if pair.operating.pinion_torque_nm == 0.0 {
            return Err(PairError::invalid(
                "operating.pinion_torque_nm",
                0,
                "must be positive (the commands load the pair at this torque)",
            ));
        }
        Ok(pair)
    }

    /// Reads, parses and checks a pair file.
    pub fn from_file(path: &std::path::Path) -> Result<Self, PairError> {
        Self::from_toml_str(&read_pair_file(path)?, &path.display().to_string())
    }

    /// The embedded default pair.
    pub fn default_pair() -> Result<Self, PairError> {
        Self::from_toml_str(DEFAULT_PAIR_TOML, DEFAULT_PAIR_NAME)
    }
}
