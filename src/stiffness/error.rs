//! Errors of the loaded contact and mesh-stiffness analysis.

use crate::fe::FeError;
use crate::geometry::GeometryError;
use crate::io::IoError;
use crate::mesh::MeshError;
use crate::tca::TcaError;

/// A failure of the loaded contact solve, naming the step and the position.
#[derive(Debug, thiserror::Error)]
pub enum StiffnessError {
    #[error("stiffness FE model: {0}")]
    Fe(#[from] FeError),
    #[error("stiffness mesh: {0}")]
    Mesh(#[from] MeshError),
    #[error("stiffness geometry: {0}")]
    Geometry(#[from] GeometryError),
    #[error("stiffness TCA: {0}")]
    Tca(#[from] TcaError),
    #[error("stiffness CalculiX comparison: {0}")]
    Io(#[from] IoError),
    /// An option out of range.
    #[error("stiffness option `{field}`: {reason}")]
    InvalidOption { field: &'static str, reason: String },
    /// No pinion flank node lies over a face-gear flank at a position.
    #[error(
        "mesh position {position}: no candidate contact point (the flanks do not face each other)"
    )]
    NoCandidates { position: usize },
    /// The loaded approach reached the candidate cut-off: points left out could touch.
    #[error(
        "mesh position {position}: the loaded approach {approach_mm:.3e} mm reaches the candidate \
         gap cut-off {cutoff_mm:.3e} mm; raise the cut-off"
    )]
    CutoffTooSmall {
        position: usize,
        approach_mm: f64,
        cutoff_mm: f64,
    },
    /// More candidate points than the dense influence matrix may hold.
    #[error(
        "mesh position {position}: {points} candidate contact points, above the limit of {limit} \
         (their dense influence matrix would need {matrix_gb:.1} GB); use a coarser --density or \
         fewer --teeth (the CalculiX comparison samples ccx's face intersections, about 25 \
         points per Gauss point)"
    )]
    TooManyContactPoints {
        position: usize,
        points: usize,
        limit: usize,
        matrix_gb: f64,
    },
    /// The active-set iteration did not settle.
    #[error(
        "contact active set did not converge in {iterations} iterations ({active} active points, \
         largest penetration {penetration_mm:.3e} mm)"
    )]
    NoConvergence {
        iterations: usize,
        active: usize,
        penetration_mm: f64,
    },
    /// The contact system of the active points is singular.
    #[error("contact system of {active} active points is singular")]
    Singular { active: usize },
    /// CalculiX could not be run or its output not read.
    #[error("CalculiX: {0}")]
    Calculix(String),
}
