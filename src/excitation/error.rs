//! The excitation module's error.

use crate::math::InvalidValue;

/// A failure of the excitation module: an input out of its range.
#[derive(Debug, thiserror::Error)]
pub enum ExcitationError {
    /// A value out of its range: the part, the field, its value and what it must be.
    #[error(transparent)]
    Invalid(#[from] InvalidValue),
    /// A list with fewer entries than the model needs.
    #[error("{part}: {field} needs at least {min} entries, got {got}")]
    TooFew {
        part: &'static str,
        field: &'static str,
        got: usize,
        min: usize,
    },
    /// A non-finite entry of a list.
    #[error("{part}: entry {index} of {field} is not a finite number")]
    NotFinite {
        part: &'static str,
        field: &'static str,
        index: usize,
    },
}
