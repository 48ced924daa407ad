//! Typed failures of the native finite-element solver.

/// Failure of element integration, assembly or the sparse factorization.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FeError {
    /// Material constants out of range (E > 0, -1 < nu < 0.5).
    #[error(
        "invalid material: E = {youngs_modulus} MPa, nu = {poisson_ratio} (need E > 0, -1 < nu < 0.5)"
    )]
    InvalidMaterial {
        youngs_modulus: f64,
        poisson_ratio: f64,
    },
    /// An element is inverted or degenerate at a Gauss point (or, for C3D8I, at its centroid).
    #[error(
        "element {element} has a non-positive Jacobian determinant {det:e} at Gauss point {point}"
    )]
    NonPositiveJacobian {
        element: usize,
        point: usize,
        det: f64,
    },
    /// The incompatible-mode block K_aa of an element could not be inverted.
    #[error("element {element}: the incompatible-mode stiffness K_aa is not positive definite")]
    SingularIncompatibleModes { element: usize },
    /// An element, constraint or load names a node that does not exist.
    #[error("{what} refers to node {node}, but the mesh has {nodes} nodes")]
    NodeOutOfRange {
        what: &'static str,
        node: usize,
        nodes: usize,
    },
    /// A displacement component index outside 0..3.
    #[error("{what}: component {component} is not 0, 1 or 2")]
    InvalidComponent {
        what: &'static str,
        component: usize,
    },
    /// A vector or matrix with the wrong number of rows.
    #[error("{what}: expected {expected} rows, found {found}")]
    DimensionMismatch {
        what: &'static str,
        expected: usize,
        found: usize,
    },
    /// Every degree of freedom is constrained: nothing to solve.
    #[error("no free degrees of freedom")]
    NoFreeDofs,
    /// The stiffness is singular or indefinite (e.g. a body without enough supports):
    /// a Cholesky pivot fell to or below `threshold`.
    #[error(
        "stiffness matrix ({equations} equations) is not positive definite: pivot {pivot:?} \
         (elimination order) at or below {threshold:e}; check the supports"
    )]
    NotPositiveDefinite {
        equations: usize,
        pivot: Option<usize>,
        threshold: f64,
    },
    /// A fill-reducing ordering is not a permutation: `entry` at `position` is out of
    /// range `0..len` or repeated, or (`position` = length) an index is missing.
    #[error(
        "invalid ordering of {len} entries: entry {entry} at position {position} is out of range, repeated or missing"
    )]
    InvalidPermutation {
        len: usize,
        entry: usize,
        position: usize,
    },
    /// The teeth of a member mesh are not copies of one sector turned about the axis
    /// (the sector condensation needs them identical).
    #[error("sector {sector} is not the reference sector turned about the axis: {reason}")]
    SectorMismatch { sector: usize, reason: String },
    /// The sparse library failed in `stage` for another reason (memory, index overflow).
    #[error("sparse {stage} failed: {failure}")]
    Sparse {
        stage: &'static str,
        failure: SparseFailure,
    },
}

/// What the sparse library (faer) reported.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum SparseFailure {
    /// An index exceeded the largest value of its type.
    #[error("index overflow")]
    IndexOverflow,
    /// A memory allocation failed.
    #[error("out of memory")]
    OutOfMemory,
    /// A failure of a later faer version that this one does not name.
    #[error("unnamed failure of the sparse library")]
    Unnamed,
}

impl From<faer::sparse::FaerError> for SparseFailure {
    fn from(e: faer::sparse::FaerError) -> Self {
        match e {
            faer::sparse::FaerError::IndexOverflow => Self::IndexOverflow,
            faer::sparse::FaerError::OutOfMemory => Self::OutOfMemory,
            _ => Self::Unnamed,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{FeError, SparseFailure};
    use faer::sparse::FaerError;

    /// faer's failures map to their own variants; the message names the stage and the
    /// failure in words (it was faer's Debug text, `OutOfMemory`).
    #[test]
    fn sparse_failures_keep_their_kind() {
        assert_eq!(
            SparseFailure::from(FaerError::IndexOverflow),
            SparseFailure::IndexOverflow
        );
        let e = FeError::Sparse {
            stage: "symbolic Cholesky",
            failure: SparseFailure::from(FaerError::from(faer::dyn_stack::mem::AllocError)),
        };
        assert_eq!(
            e.to_string(),
            "sparse symbolic Cholesky failed: out of memory"
        );
    }
}
