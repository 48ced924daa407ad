//! Gear dynamics: the 6-DOF lumped model of the spur pinion and face gear (seed 002),
//! and the SDOF backlash model with Poincare sections, Lyapunov exponents and
//! bifurcation diagrams (seeds 003/004).

pub mod attractors;
pub mod bifurcation;
pub mod build;
pub mod face_gear_model;
pub mod lyapunov;
pub mod motion;
pub mod poincare;
pub mod response;
pub mod sdof;

pub use face_gear_model::{BacklashRegion, FaceGearDynamics, LumpedParameters};
pub use response::{DynamicResponse, DynamicsError, Integrator, ResponseOptions, simulate};
