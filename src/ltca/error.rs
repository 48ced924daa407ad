//! Errors of the face-gear loaded contact analysis.

use crate::contact::ContactSolveError;
use crate::fe::FeError;
use crate::loaded_contact::LoadedContactError;
use crate::math::short_number;
use crate::mesh::MeshError;
use crate::tca::TcaError;
use crate::wear::WearError;

/// Why a loaded contact analysis failed.
#[derive(Debug, thiserror::Error)]
pub enum LtcaError {
    /// A real option out of its range: the option, its value (in `unit`, empty for a
    /// number without one) and what it must be.
    #[error(
        "ltca: invalid option `{field}`: must be {expected}, got {}{}{unit}",
        short_number(*.value),
        if unit.is_empty() { "" } else { " " }
    )]
    Value {
        field: &'static str,
        value: f64,
        unit: &'static str,
        expected: &'static str,
    },
    /// Positions per mesh cycle outside `min..=max`.
    #[error(
        "ltca: invalid option `positions`: need {min} to {max} positions per mesh cycle, got {got}"
    )]
    Positions { got: usize, min: usize, max: usize },
    /// A grid (points across, along the profile) below its least size or above the
    /// points per pair.
    #[error(
        "ltca: invalid option `grid`: need at least {min_across} across and {min_along} along \
         the profile, and at most {max_points} points per pair, got {}x{}",
        .grid.0,
        .grid.1
    )]
    Grid {
        grid: (usize, usize),
        min_across: usize,
        min_along: usize,
        max_points: usize,
    },
    /// An unloaded path with fewer positions than the LTCA needs.
    #[error("ltca: invalid option `tca`: the unloaded path has {positions} positions, need {min}")]
    ShortPath { positions: usize, min: usize },
    /// The band derived from the path's Hertz semi-axes is not positive and finite.
    #[error(
        "ltca: invalid option `band`: the band from the path's Hertz semi-axes is {} mm, \
         must be positive and finite: give it explicitly",
        short_number(*.band_mm)
    )]
    DerivedBand { band_mm: f64 },
    /// No grid point faces the face gear at a position.
    #[error("ltca: position {position}: no pinion grid point faces a face-gear flank")]
    NoCandidates { position: usize },
    /// The contact grows past the band of grid rows even after widening it.
    #[error(
        "ltca: position {position}: the loaded contact reaches the edge of the {half_width_mm:.3} mm grid band; lower the torque `ltca.torque` or raise the LTCA option `band` (the profile half-width of the grid)"
    )]
    BandTooNarrow { position: usize, half_width_mm: f64 },
    /// The loaded approach reaches the candidate cut-off even after doubling it.
    #[error(
        "ltca: position {position}: loaded approach {approach_mm:.3e} mm reaches the gap cut-off {cutoff_mm:.3e} mm; lower the torque `ltca.torque`"
    )]
    CutoffTooSmall {
        position: usize,
        approach_mm: f64,
        cutoff_mm: f64,
    },
    /// The discrete contact problem of a position was not solved.
    #[error("ltca: position {position}: {source}")]
    Solve {
        position: usize,
        #[source]
        source: ContactSolveError,
    },
    #[error(transparent)]
    Tca(#[from] TcaError),
    #[error(transparent)]
    Mesh(#[from] MeshError),
    #[error(transparent)]
    Fe(#[from] FeError),
    #[error(transparent)]
    LoadedContact(#[from] LoadedContactError),
    #[error(transparent)]
    Wear(#[from] WearError),
}

impl LtcaError {
    /// The option a refusal of the options names (`torque`, `grid`, `positions`), if
    /// the error is one.
    pub fn option(&self) -> Option<&'static str> {
        match self {
            LtcaError::Value { field, .. } => Some(field),
            LtcaError::Positions { .. } => Some("positions"),
            LtcaError::Grid { .. } => Some("grid"),
            LtcaError::ShortPath { .. } => Some("tca"),
            LtcaError::DerivedBand { .. } => Some("band"),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::LtcaError;
    use crate::ltca::LtcaOptions;

    /// The refusals of the options name the option, the value with its unit and the
    /// limit.
    #[test]
    fn option_refusals_carry_the_value_and_the_limit() {
        let refusal = |o: LtcaOptions| o.validate().unwrap_err();
        let base = LtcaOptions::default();
        let e = refusal(LtcaOptions {
            torque: -1.0,
            ..base
        });
        assert_eq!(e.option(), Some("torque"));
        assert_eq!(
            e.to_string(),
            "ltca: invalid option `torque`: must be positive and finite, got -1 N mm"
        );
        let e = refusal(LtcaOptions {
            grid: (2, 41),
            ..base
        });
        assert!(matches!(e, LtcaError::Grid { grid: (2, 41), .. }));
        assert_eq!(
            e.to_string(),
            "ltca: invalid option `grid`: need at least 3 across and 5 along the profile, and \
             at most 4000 points per pair, got 2x41"
        );
        let e = refusal(LtcaOptions {
            phase_margin: 2.0,
            ..base
        });
        assert_eq!(
            e.to_string(),
            "ltca: invalid option `phase_margin`: must be in [0, 1] (a fraction of the pitch), \
             got 2"
        );
        let e = refusal(LtcaOptions {
            positions: 1,
            ..base
        });
        assert_eq!(
            e.to_string(),
            "ltca: invalid option `positions`: need 2 to 400 positions per mesh cycle, got 1"
        );
    }
}
