//! Native linear-elastic finite elements for the gear bodies: the same hexahedral mesh
//! the deck writer sends to CalculiX (node coordinates and 8-node connectivity in the
//! C3D8 / VTK_HEXAHEDRON corner order), solved in-process.
//!
//! - [`material`]: isotropic elasticity matrix $D$ (Voigt order xx, yy, zz, xy, yz, zx,
//!   engineering shear, as ccx).
//! - [`hex8`]: trilinear hexahedron, 2x2x2 Gauss (C3D8).
//! - [`hex8i`]: the incompatible-mode hexahedron (C3D8I), 9 condensed bubble modes.
//! - [`assembly`]: rayon-parallel assembly into a faer sparse matrix with Dirichlet
//!   constraints by elimination, nodal load vectors.
//! - [`ordering`]: geometric nested dissection (George; Lipton, Rose & Tarjan) as a
//!   fill-reducing ordering passed to faer.
//! - [`stress`]: stresses at the Gauss points, nodal stresses by extrapolation and
//!   averaging, principal stresses and von Mises.
//! - [`condensation`]: compliance at flank nodes by forward substitutions restricted
//!   to the elimination-tree reach, $C = W^\top W$, $W = L^{-1}PB$.
//! - [`sectors`]: the same compliance for a member of identical tooth sectors, from
//!   one sector's factor and the Schur complement on the sector interfaces.
//! - [`memory`]: resident-memory peaks of the phases of a solve.
//! - [`solve`]: sparse Cholesky ($LL^\top$, faer) with a reusable symbolic analysis and
//!   multi-right-hand-side solves.
//!
//! Units: mm, N, MPa.

pub mod assembly;
pub mod compliance;
pub mod condensation;
pub mod error;
pub mod hex20;
pub mod hex8;
pub mod hex8i;
pub mod material;
pub mod member_model;
pub mod memory;
mod node_graph;
pub mod ordering;
pub mod samples;
pub mod sectors;
pub mod solve;
pub mod stress;

pub use assembly::{Dirichlet, LinearSystem, NodalLoad, assemble, assemble_hex20};
pub use error::{FeError, SparseFailure};
pub use material::IsotropicElastic;
pub use ordering::{FillPermutation, NestedDissectionParams};
pub use solve::{Cholesky, Ordering, SymbolicCholesky};

use nalgebra::{Matrix6, Point3, SMatrix};

/// 24 x 24 element stiffness (dofs ordered node by node: u_x, u_y, u_z).
pub type ElementStiffness = SMatrix<f64, 24, 24>;

/// The hexahedron formulation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ElementKind {
    /// Trilinear hexahedron with full 2x2x2 integration (ccx C3D8): locks in bending.
    C3D8,
    /// Trilinear hexahedron with 9 incompatible modes condensed out, scaled to pass
    /// the patch test on distorted elements (Taylor, Beresford & Wilson).
    C3D8I,
    /// The incompatible-mode hexahedron exactly as CalculiX 2.20 builds it (no
    /// $\det J_0/\det J$ factor, [`hex8i::ModeScaling::Calculix`]): the element a deck
    /// naming C3D8I is solved with by ccx.
    C3D8ICalculix,
}

impl ElementKind {
    /// The element's stiffness; `element` only names the element in errors.
    pub fn stiffness(
        self,
        x: &[Point3<f64>; 8],
        d: &Matrix6<f64>,
        element: usize,
    ) -> Result<ElementStiffness, FeError> {
        match self {
            ElementKind::C3D8 => hex8::stiffness(x, d, element),
            ElementKind::C3D8I => hex8i::stiffness(x, d, element),
            ElementKind::C3D8ICalculix => {
                hex8i::stiffness_with(x, d, element, hex8i::ModeScaling::Calculix)
            }
        }
    }

    /// The ccx element type name.
    pub fn name(self) -> &'static str {
        match self {
            ElementKind::C3D8 => "C3D8",
            ElementKind::C3D8I | ElementKind::C3D8ICalculix => "C3D8I",
        }
    }
}
