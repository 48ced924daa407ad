//! The payload of an input constant out of its range, shared by the errors of the
//! modules that check model constants ([`crate::cylindrical::CylindricalError`],
//! [`crate::rotor::RotorError`]): which part, which field, its value and what it must
//! be.

/// An input constant out of its range.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("{part}: {field} must be {expected}, got {}", super::short_number(*.value))]
pub struct InvalidValue {
    /// The part of the model (`lubrication`, `shaft element`, `bearing`).
    pub part: &'static str,
    /// The field as the part names it.
    pub field: &'static str,
    pub value: f64,
    /// What the field must be (`positive and finite`).
    pub expected: &'static str,
}
