//! Archard wear of the pinion and face-gear flanks over load cycles, with the worn flanks
//! rebuilt and fed back into the TCA.
//!
//! - [`pchip`]: shape-preserving $C^1$ interpolation of nodal wear depths;
//! - [`map`]: wear depth over a grid on each flank, a [`crate::geometry::deviation::FlankDeviation`];
//! - [`archard`]: wear per mesh pass from the loaded contact ellipses of a TCA, and the
//!   seed's discretized ellipses;
//! - [`staged`]: wear over N cycles in stages, rebuilding the flanks between stages.
//!
//! The lubrication regime of the cylindrical pairs' wear is
//! [`crate::cylindrical::lubrication`].
//!
//! Law (Archard; seed 002 eq. (2)): $dh = k\,p\,ds$, $k$ the dimensional wear
//! coefficient (mm^2/N inside the code).

pub mod archard;
pub mod error;
pub mod map;
pub mod pchip;
pub mod staged;

pub use error::WearError;
pub use map::{FlankWearGrid, WearMap};
pub use staged::{
    ContactReport, HertzWear, PressureMap, StageContact, WearContact, WearOptions, WearRates,
    WearResult, run_modified_wear, run_modified_wear_with, run_wear, run_wear_with,
};
