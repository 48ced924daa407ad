//! Loaded tooth contact and time-varying mesh stiffness of the face-gear drive by
//! influence coefficients on the native FE models.
//!
//! - [`candidates`]: candidate contact points (pinion flank nodes over face-gear flank
//!   faces) and their unloaded gaps, on the exact or the faceted surface.
//! - [`active_set`]: the unilateral contact problem (forces $\ge 0$, gaps $\ge 0$,
//!   complementarity, moment = torque) by a primal active-set method.
//! - [`loaded`]: both members factored once; compliance at the candidate points by
//!   condensation onto the flank nodes (forward substitutions over the
//!   elimination-tree reach, [`crate::fe::condensation`]); the loaded contact of one
//!   position; peak memory per phase.
//! - [`curve`]: $k_m(t)$ over a mesh cycle and its Fourier series.
//! - [`penalty`]: the same position on the coupled model with penalty springs (a
//!   cross-check of the influence coefficients).
//! - [`tooth_stress`]: each body re-solved under a position's contact forces, its
//!   stresses recovered and the tension-side fillet stress of each tooth.
//! - [`calculix`]: the same position solved by CalculiX from the deck, for comparison.
//!
//! Units: mm, N, MPa, rad; stiffness N/mm inside, N/m at the edges.

pub mod active_set;
pub mod calculix;
pub mod candidates;
pub mod curve;
mod error;
pub mod face_intersections;
pub mod loaded;
pub mod penalty;
pub mod tooth_stress;

pub use active_set::{ContactSolution, solve_contact};
pub use candidates::{ContactGeometry, ContactPoint, ContactSampling, GapGeometry};
pub use curve::{StiffnessCurve, StiffnessOptions, mesh_stiffness_curve};
pub use error::StiffnessError;
pub use loaded::{
    ComplianceMethod, ContactModel, ContactOptions, FactorRetention, LoadedPosition,
    LocalCompliance, Member, PairLoad,
};
