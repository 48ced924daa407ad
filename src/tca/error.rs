//! Errors of the tooth contact analysis.

use crate::contact::hertz::HertzError;
use crate::geometry::GeometryError;

/// Why a TCA step failed; each variant names the pinion angle where it happened.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TcaError {
    /// Newton's method on the contact equations did not converge.
    #[error(
        "TCA: contact equations did not converge at pinion angle {phi1_deg:.6} deg after \
         {iters} iterations (residual {residual:e})"
    )]
    NoConvergence {
        phi1_deg: f64,
        iters: usize,
        residual: f64,
    },
    /// The Jacobian of the contact equations is singular (line contact or a singular
    /// surface point).
    #[error("TCA: singular contact Jacobian at pinion angle {phi1_deg:.6} deg")]
    SingularJacobian { phi1_deg: f64 },
    /// The surfaces do not touch at a point (interference or line contact).
    #[error(
        "TCA: relative normal curvatures {curvature_1:e}, {curvature_2:e} 1/mm at pinion \
         angle {phi1_deg:.6} deg: the surfaces interfere or touch along a line"
    )]
    NotPointContact {
        phi1_deg: f64,
        curvature_1: f64,
        curvature_2: f64,
    },
    /// The contact point left the domain of the generated face-gear surface.
    #[error(
        "TCA: at pinion angle {phi1_deg:.6} deg the contact left the face-gear surface: {reason}"
    )]
    OffSurface { phi1_deg: f64, reason: String },
    /// A continuation step kept jumping away from the path (its Newton correction from
    /// the predictor stayed above the bound after every step halving).
    #[error(
        "TCA: the path of contact could not be continued at pinion angle {phi1_deg:.6} deg: \
         the Newton correction {correction:e} exceeds {bound:e} (a jump to another root) at \
         the smallest continuation step"
    )]
    ContinuationJump {
        phi1_deg: f64,
        correction: f64,
        bound: f64,
    },
    /// No part of the path of contact lies on the active surfaces.
    #[error("TCA: {reason}")]
    NoPath { reason: String },
    /// An option (a misalignment) that is not a finite number.
    #[error(
        "TCA: invalid option `{field}`: must be a finite number, got {}",
        crate::math::short_number(*.value)
    )]
    NotFinite { field: &'static str, value: f64 },
    /// Positions along the path outside `min..=max`.
    #[error("TCA: invalid option `positions`: must be between {min} and {max}, got {got}")]
    Positions { got: usize, min: usize, max: usize },
    /// An approach (mm) not positive or above `max_mm`.
    #[error(
        "TCA: invalid option `approach`: must be positive and at most {} mm, got {}",
        crate::math::plain_number(*.max_mm),
        crate::math::short_number(*.value)
    )]
    Approach { value: f64, max_mm: f64 },
    /// A misalignment beyond its documented range ([`super::ranges`]).
    #[error(
        "TCA: `{field}` = {value} {unit} is outside the range the TCA models, |{field}| <= \
         {limit} {unit} ({why})"
    )]
    OutOfRange {
        field: &'static str,
        value: f64,
        limit: f64,
        unit: &'static str,
        why: &'static str,
    },
    /// The contact could not be followed for a design and misalignments within range:
    /// the stage, the pinion angle and the solver's own failure (`cause`).
    #[error(
        "TCA: {stage}: no contact of the flanks found at pinion angle {phi1_deg:.4} deg; \
         the contact there runs off the flanks' edges beyond what the TCA follows: reduce \
         the misalignments (de, dq, dgamma, pinion axial shift) or move the design's \
         bearing contact (shaper teeth, face width)"
    )]
    Unsolved {
        stage: &'static str,
        phi1_deg: f64,
        #[source]
        cause: Box<TcaError>,
    },
    #[error(transparent)]
    Geometry(#[from] GeometryError),
    #[error(transparent)]
    Hertz(#[from] HertzError),
}
