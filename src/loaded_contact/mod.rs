//! The loaded-contact layer shared by the three loaded models (the face-gear mesh
//! stiffness of [`crate::stiffness`], the face-gear LTCA of [`crate::ltca`], the spur
//! LTCA of [`crate::cylindrical`]), on top of the one contact kernel
//! [`crate::contact::solve_contact`].
//!
//! - candidates and their gaps (`candidates`): the flank nodes of a member mesh
//!   ([`FlankSet`]), the candidate contact points of a face-gear mesh position on the
//!   exact or the faceted surfaces ([`ContactGeometry`], [`ContactPoint`]), the
//!   Gauss-Legendre face quadrature and the bilinear face weights, and the cap on the
//!   points of one position ([`MAX_CONTACT_POINTS`]);
//! - the opposing-face search (`proximity`): a hash grid over the flank nodes or
//!   parry3d's BVH over the triangulated flank faces ([`FaceSearch`]);
//! - the face intersections (`face_intersections`): the points where CalculiX's
//!   face-to-face contact samples a slave face, for the comparison with its decks;
//! - compliance (`compliance_pool`): a member's FE compliance at its flank nodes,
//!   condensed once per node and kept across positions ([`ComplianceMethod`]);
//! - Vijayakar's half-space correction of the FE compliance of a contact grid
//!   (`half_space_correction`): the node patches, Love-rectangle grid influence and
//!   the $C - cB$ member coupling, on the face-gear LTCA's grid and the spur LTCA's;
//! - the bodies under the solved forces (`tooth_stress`): nodal loads from the face
//!   forces, the stresses of each body and the root stress of each tooth
//!   ([`FaceForce`], [`RootStress`]).
//!
//! Each model keeps what is its own: the face-gear stiffness its FE factor management
//! and the CalculiX comparison, the LTCA its path grid and tangent planes, the
//! spur LTCA its involute line of action.

mod candidates;
mod compliance_pool;
mod error;
mod face_intersections;
pub(crate) mod half_space_correction;
mod proximity;
mod tooth_stress;

pub use candidates::{
    ContactGeometry, ContactPoint, ContactSampling, FlankNode, FlankSet, GapGeometry,
    MAX_CONTACT_POINTS, check_contact_points,
};
pub(crate) use candidates::{bilinear_weights, gauss_legendre, project_on_surface};
pub use compliance_pool::ComplianceMethod;
pub(crate) use compliance_pool::CompliancePool;
pub use error::LoadedContactError;
pub use proximity::FaceSearch;
pub use tooth_stress::{
    FaceForce, RootStress, body_stresses, field_stresses, fillet_nodes, nodal_loads, root_stresses,
};
