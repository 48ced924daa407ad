//! The choice of solver for the contact problem of [`super::problem`].
//!
//! Both solve the same strictly convex programme to its one solution, so they agree to
//! their tolerances (a test of [`super::constrained_cg`] checks it on random problems):
//! - [`ContactSolver::ActiveSet`]: exact on the final set, one point per step, an
//!   updated dense factor of the loaded set; the choice for a few hundred candidates
//!   of which most carry load (the FE mesh-stiffness curve, the spur LTCA).
//! - [`ContactSolver::ConstrainedCg`]: two products with $A$ per iteration and an exact
//!   polish; the choice for thousands of grid points (the face-gear LTCA), where the
//!   active set's one-point steps would be thousands of factor updates.

use super::active_set::{ActiveSetOptions, solve_active_set};
use super::constrained_cg::{CgOptions, solve_constrained_cg, solve_constrained_cg_from};
use super::problem::{ContactProblem, ContactSolution, ContactSolveError};

/// Which algorithm solves the contact problem, with its options.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ContactSolver {
    /// The primal active-set method ([`super::active_set`]).
    ActiveSet(ActiveSetOptions),
    /// Polonsky & Keer's constrained conjugate gradient ([`super::constrained_cg`]).
    ConstrainedCg(CgOptions),
}

impl Default for ContactSolver {
    /// The constrained CG with its default options: it scales to the grid sizes of the
    /// loaded contact and returns the exact active-set answer after its polish.
    fn default() -> Self {
        Self::ConstrainedCg(CgOptions::default())
    }
}

/// Solves `problem` with `solver`.
///
/// # Example
/// A uniform interference of 0.01 mm over 8 uncoupled springs of compliance
/// $c = 10^{-3}$ mm/N under 80 N: each carries 10 N, by either solver.
/// ```
/// use facegear::contact::{ActiveSetOptions, ContactProblem, ContactSolver, solve_contact};
/// use nalgebra::DMatrix;
///
/// let a = DMatrix::identity(8, 8) * 1e-3;
/// let (gaps, levers) = (vec![-0.01; 8], vec![1.0; 8]);
/// let problem = ContactProblem { compliance: &a, gaps: &gaps, levers: &levers, moment: 80.0 };
/// for solver in [ContactSolver::default(), ContactSolver::ActiveSet(ActiveSetOptions::default())] {
///     let s = solve_contact(&problem, &solver).unwrap();
///     assert!(s.forces.iter().all(|f| (f - 10.0).abs() < 1e-9));
/// }
/// ```
pub fn solve_contact(
    problem: &ContactProblem<'_>,
    solver: &ContactSolver,
) -> Result<ContactSolution, ContactSolveError> {
    match solver {
        ContactSolver::ActiveSet(options) => solve_active_set(problem, options),
        ContactSolver::ConstrainedCg(options) => solve_constrained_cg(problem, options),
    }
}

/// [`solve_contact`] warm-started from the forces `start` (one per point) of a
/// neighbouring problem: the constrained CG's polish from their support
/// ([`solve_constrained_cg_from`]); the active set ignores them. `None`: the cold start.
pub fn solve_contact_from(
    problem: &ContactProblem<'_>,
    solver: &ContactSolver,
    start: Option<&[f64]>,
) -> Result<ContactSolution, ContactSolveError> {
    match (solver, start) {
        (ContactSolver::ConstrainedCg(options), Some(start)) => {
            solve_constrained_cg_from(problem, options, start)
        }
        _ => solve_contact(problem, solver),
    }
}
