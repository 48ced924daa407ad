//! Contact mechanics shared by the face-gear and the cylindrical-gear chains.
//!
//! Everything here works on the *local* description of a contact: the two principal
//! relative curvatures of the surfaces at the contact point (from the TCA or from gear
//! geometry), the normal load and the elastic constants. Nothing here knows which gear
//! drive produced them.
//!
//! - [`hertz`]: Hertz theory of the elliptical contact of two elastic bodies (semi-axes,
//!   peak and mean pressure, mutual approach), solved exactly with complete elliptic
//!   integrals, and the unloaded ("geometric") contact ellipse of a given approach.
//! - [`half_space`]: influence coefficients of the elastic half-space (Boussinesq point
//!   load, Love's uniformly loaded rectangle, the table of a uniform grid of cells).
//! - [`ContactProblem`] (`problem`): the discrete unilateral contact problem (forces,
//!   gaps, rigid approach, moment balance), its [`ContactSolution`] and
//!   [`ContactSolveError`]; the one kernel of the face-gear mesh stiffness, the
//!   face-gear LTCA and the spur LTCA.
//! - [`solve_contact`] with a [`ContactSolver`]: the primal active-set method
//!   ([`solve_active_set`]) or the constrained conjugate gradient of Polonsky & Keer
//!   polished by an exact solve on its active set ([`solve_constrained_cg`]).

mod active_set;
mod constrained_cg;
pub mod half_space;
pub mod hertz;
mod problem;
mod solver;

pub use active_set::{ActiveSetOptions, solve_active_set};
pub use constrained_cg::{
    CgOptions, POLISH_ROUNDS, solve_constrained_cg, solve_constrained_cg_from,
};
pub use half_space::{UniformGridInfluence, boussinesq, love_rectangle};
pub use hertz::{
    ContactMaterial, HertzContact, HertzError, HertzInput, approach_ellipse,
    checked_contact_modulus, contact_modulus, hertz_elliptical,
};
pub use problem::{ContactProblem, ContactSolution, ContactSolveError};
pub use solver::{ContactSolver, solve_contact, solve_contact_from};
