//! Errors of the face-gear mesh-stiffness analysis: those of the loaded-contact layer it
//! stands on, and the CalculiX comparison's own.

use crate::contact::ContactSolveError;
use crate::fe::FeError;
use crate::geometry::GeometryError;
use crate::io::IoError;
use crate::loaded_contact::LoadedContactError;
use crate::mesh::MeshError;
use crate::tca::TcaError;

/// A failure of the mesh-stiffness analysis.
#[derive(Debug, thiserror::Error)]
pub enum StiffnessError {
    #[error("stiffness: {0}")]
    Loaded(#[from] LoadedContactError),
    #[error("stiffness CalculiX comparison: {0}")]
    Io(#[from] IoError),
    /// A real option (`torque`, `cutoff`, `penalty slope`) not positive and finite.
    #[error(
        "stiffness option `{field}`: must be positive and finite, got {}",
        crate::math::short_number(*.value)
    )]
    NotPositive { field: &'static str, value: f64 },
    /// Fewer positions per mesh cycle than the curve needs.
    #[error(
        "stiffness option `positions`: need at least {min} positions per mesh cycle, got {got}"
    )]
    Positions { got: usize, min: usize },
    /// A Fourier order the positions cannot resolve (it needs more than `2 order`).
    #[error(
        "stiffness option `fourier_order`: order {order} needs more than {} positions, got \
         {positions}",
        2 * .order
    )]
    FourierOrder { order: usize, positions: usize },
    /// A mesh-stiffness sample of the curve that is not finite (`index` of `count`).
    #[error("stiffness: mesh stiffness sample {index} of {count} is not finite ({value})")]
    NonFiniteSample {
        index: usize,
        count: usize,
        value: f64,
    },
    /// The penalty cross-check run with a local compliance other than the penalty law.
    #[error("stiffness option `local compliance`: the penalty cross-check needs the penalty law")]
    NeedsPenaltyLaw,
    /// The coupled model of the penalty cross-check (`size` equations) could not be
    /// assembled; faer's error.
    #[error("stiffness penalty cross-check: the coupled model of {size} equations: {source}")]
    CoupledModel {
        size: usize,
        #[source]
        source: faer::sparse::CreationError,
    },
    /// A CalculiX deck of an element type the comparison does not solve.
    #[error(
        "stiffness option `deck element`: the comparison solves {solved:?} decks, got {element:?}"
    )]
    DeckElement {
        element: crate::io::inp::ElementType,
        solved: crate::io::inp::ElementType,
    },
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
    /// CalculiX could not be run or its output not read.
    #[error("CalculiX: {0}")]
    Calculix(String),
}

/// The failures of the layers below reach the stiffness error through the
/// loaded-contact layer's.
macro_rules! through_loaded_contact {
    ($($source:ty),*) => {$(
        impl From<$source> for StiffnessError {
            fn from(e: $source) -> Self {
                Self::Loaded(LoadedContactError::from(e))
            }
        }
    )*};
}
through_loaded_contact!(
    FeError,
    MeshError,
    GeometryError,
    TcaError,
    ContactSolveError
);

#[cfg(test)]
mod tests {
    use crate::stiffness::{ContactOptions, GapGeometry, LocalCompliance, StiffnessOptions};

    /// The option refusals carry the counts and values they print.
    #[test]
    fn option_refusals_name_the_value_and_the_limit() {
        let contact = ContactOptions {
            torque: 2e5,
            gaps: GapGeometry::Exact,
            local: LocalCompliance::None,
            cutoff: 0.05,
        };
        let options = |positions, fourier_order, torque| StiffnessOptions {
            positions,
            fourier_order,
            contact: ContactOptions { torque, ..contact },
        };
        let text = |o: StiffnessOptions| o.check().unwrap_err().to_string();
        assert_eq!(
            text(options(1, 0, 2e5)),
            "stiffness option `positions`: need at least 2 positions per mesh cycle, got 1"
        );
        assert_eq!(
            text(options(8, 4, 2e5)),
            "stiffness option `fourier_order`: order 4 needs more than 8 positions, got 8"
        );
        assert_eq!(
            text(options(8, 2, f64::NAN)),
            "stiffness option `torque`: must be positive and finite, got NaN"
        );
    }
}
