//! The geared-rotor module's error.

/// A failure of the geared-rotor module: an input out of range or a step that failed.
#[derive(Debug, thiserror::Error)]
pub enum RotorError {
    #[error(transparent)]
    Excitation(#[from] crate::excitation::ExcitationError),
    /// A model parameter out of its range.
    #[error(transparent)]
    Invalid(#[from] crate::math::InvalidValue),
    /// A value or a combination of values out of range, or a numerical step that
    /// failed; `step` names the part, `reason` the value and its limit.
    #[error("{step}: {reason}")]
    Failed { step: &'static str, reason: String },
}
