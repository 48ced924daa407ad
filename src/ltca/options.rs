//! Settings of the face-gear loaded contact analysis, with sourced defaults and a
//! `validate()` that names the option, its value and the limit.

use super::LtcaError;
use crate::contact::ContactSolver;

/// The local (near-contact) compliance added to the bodies' FE compliance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum LocalModel {
    /// The surface-integral/FE combination (Vijayakar 1991): the half-space response
    /// of the contact grid's pressure cells minus the half-space response of the same
    /// load as the FE discretisation applies it (see [`super::compliance`]).
    HalfSpace,
    /// The deck's linear pressure-overclosure law $p = K\delta$, $c_i = 1/(K A_i)$, with
    /// the bare FE compliance (the model of [`crate::stiffness`] and CalculiX).
    Penalty { slope: f64 },
}

/// The bodies' compliance.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BodyModel {
    /// The FE influence coefficients of both members, clamped at their hubs.
    FiniteElement,
    /// Two elastic half-spaces only (the Hertz problem; for verification).
    HalfSpaceOnly,
}

/// Which tooth pairs carry load.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PairSelection {
    /// Every pair that may touch at the position.
    All,
    /// Only the pair of the pinion's observed (middle) tooth.
    ObservedOnly,
}

/// Settings of a loaded contact analysis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LtcaOptions {
    /// Pinion torque (N mm).
    pub torque: f64,
    /// Positions across one mesh cycle.
    pub positions: usize,
    /// Grid points per tooth pair: across the pinion's face width and along the profile.
    pub grid: (usize, usize),
    /// Half-width of the grid band along the profile (mm of arc); `None`: four times
    /// the largest Hertz semi-axis $b$ along the path (the pressure vanishes at $b$; the
    /// margin lets the worn, conformal contact spread).
    pub band: Option<f64>,
    /// Fraction of an angular pitch by which a pair beyond the ends of the unloaded path
    /// is still gridded (a loaded pair starts touching before the rigid path begins).
    pub phase_margin: f64,
    pub local: LocalModel,
    pub body: BodyModel,
    pub pairs: PairSelection,
    /// Initial cut-off on the separation after the rigid approach (mm); doubled (up to
    /// four times) when the loaded approach reaches it.
    pub cutoff: f64,
    /// The contact kernel's solver ([`crate::contact::ContactSolver`]; default the
    /// constrained CG, the one that scales to the grid's thousands of points).
    pub solver: ContactSolver,
}

impl Default for LtcaOptions {
    /// 200 N m, the embedded default pair's pinion torque ([`DEFAULT_TORQUE`]; a
    /// caller with a pair file sets the pair's), 20 positions (seed 002's stiffness
    /// positions), a 31 x 41 grid per pair, the half-space local model on FE bodies, all
    /// pairs, a 0.02 mm cut-off (above the default pair's loaded approach, 0.012 mm),
    /// the constrained CG.
    fn default() -> Self {
        Self {
            torque: DEFAULT_TORQUE,
            positions: 20,
            grid: (31, 41),
            band: None,
            phase_margin: 0.4,
            local: LocalModel::HalfSpace,
            body: BodyModel::FiniteElement,
            pairs: PairSelection::All,
            cutoff: 0.02,
            solver: ContactSolver::default(),
        }
    }
}

/// The embedded default pair's pinion torque, 200 N m (N mm;
/// `geometry/face-gear-seed.toml`, `operating.pinion_torque_nm`).
pub const DEFAULT_TORQUE: f64 = 2.0e5;

/// Largest grid points per pair (the dense compliance of a position grows with their
/// square: 3 pairs of 4,000 points take 1.2 GB).
pub const MAX_GRID_POINTS_PER_PAIR: usize = 4000;
/// Largest number of positions per mesh cycle.
pub const MAX_POSITIONS: usize = 400;

impl LtcaOptions {
    /// Checks every option before any long work.
    pub fn validate(&self) -> Result<(), LtcaError> {
        let bad = |field, value, unit, expected| {
            Err(LtcaError::Value {
                field,
                value,
                unit,
                expected,
            })
        };
        const POSITIVE: &str = "positive and finite";
        if !(self.torque.is_finite() && self.torque > 0.0) {
            return bad("torque", self.torque, "N mm", POSITIVE);
        }
        if !(2..=MAX_POSITIONS).contains(&self.positions) {
            return Err(LtcaError::Positions {
                got: self.positions,
                min: 2,
                max: MAX_POSITIONS,
            });
        }
        let (nu, nt) = self.grid;
        if nu < 3 || nt < 5 || nu * nt > MAX_GRID_POINTS_PER_PAIR {
            return Err(LtcaError::Grid {
                grid: self.grid,
                min_across: 3,
                min_along: 5,
                max_points: MAX_GRID_POINTS_PER_PAIR,
            });
        }
        if let Some(b) = self.band
            && !(b.is_finite() && b > 0.0)
        {
            return bad("band", b, "mm", POSITIVE);
        }
        if !(self.phase_margin.is_finite() && (0.0..=1.0).contains(&self.phase_margin)) {
            let expected = "in [0, 1] (a fraction of the pitch)";
            return bad("phase_margin", self.phase_margin, "", expected);
        }
        if !(self.cutoff.is_finite() && self.cutoff > 0.0) {
            return bad("cutoff", self.cutoff, "mm", POSITIVE);
        }
        if let LocalModel::Penalty { slope } = self.local
            && !(slope.is_finite() && slope > 0.0)
        {
            return bad("penalty slope", slope, "MPa/mm", POSITIVE);
        }
        self.check_solver()
    }

    /// The solver's own options (a tolerance must be finite, positive for the CG and
    /// non-negative for the active set).
    fn check_solver(&self) -> Result<(), LtcaError> {
        let (field, value, ok) = match self.solver {
            ContactSolver::ConstrainedCg(o) => ("solver tolerance", o.tolerance, o.tolerance > 0.0),
            ContactSolver::ActiveSet(o) => (
                "solver gap_tolerance",
                o.gap_tolerance,
                o.gap_tolerance >= 0.0,
            ),
        };
        if !(value.is_finite() && ok) {
            return Err(LtcaError::Value {
                field,
                value,
                unit: "",
                expected: "finite and positive (non-negative for the active set)",
            });
        }
        Ok(())
    }
}
