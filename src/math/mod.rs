//! Numerical building blocks shared by every later stage: tolerances, root finders,
//! rotations, the bilinear quadrilateral, Gauss-Legendre quadrature and the involute function, and the payload of
//! an input constant out of its range ([`InvalidValue`]), and the mean, min and max of
//! a series ([`SeriesStats`]), the SplitMix64 generator ([`SplitMix64`]),
//! [`ARCSEC_PER_RAD`] and numbers as messages print them ([`short_number`]).
//!
//! Nothing here knows about gears beyond the involute function
//! $\operatorname{inv}\alpha = \tan\alpha - \alpha$.

pub mod bilinear;
pub mod elliptic;
pub mod fourier;
pub mod invalid;
pub mod involute_fn;
pub mod linspace;
mod number_text;
pub mod quadrature;
pub mod random;
pub mod roots;
pub mod rotation;
pub mod stats;
pub mod tolerance;
pub mod updated_cholesky;

pub use elliptic::{carlson_rd, carlson_rf, ellip_e, ellip_k};
pub use fourier::{FourierFit, fit_fourier_series};
pub use invalid::InvalidValue;
pub use involute_fn::{inv, inv_inverse};
pub use linspace::linspace;
pub use number_text::{plain_number, short_number};
pub use random::SplitMix64;
pub use roots::{RootError, brent, newton2};
pub use rotation::{rotation_about, rotation_derivative_complex_step, skew};
pub use stats::SeriesStats;
pub use updated_cholesky::UpdatedCholesky;

/// Arcseconds in a radian (angles in rad inside the code; arcsec only in outputs).
pub const ARCSEC_PER_RAD: f64 = 180.0 / std::f64::consts::PI * 3600.0;
