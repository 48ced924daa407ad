//! Plain results of the loaded contact analysis: per point, per tooth pair, per
//! position and over the mesh cycle.

use nalgebra::{Point3, Vector2};

use super::edge::EdgeSet;

/// A grid point that was a candidate at a position, with its load.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadedPoint {
    /// Index into the position's grid points.
    pub index: usize,
    pub band: usize,
    pub col: usize,
    pub row: i32,
    /// Normal force (N) and mean pressure over the point's cell (MPa).
    pub force: f64,
    pub pressure: f64,
    /// Unloaded separation (mm) and the lever of the pinion rotation (mm).
    pub gap0: f64,
    pub lever: f64,
    /// Speed of sliding of the two flanks there (mm/s).
    pub sliding_speed: f64,
    /// The opposing face-gear point's surface parameters $(u_s, \theta_s)$.
    pub face_gear_params: Vector2<f64>,
    /// The pinion point in Sf.
    pub point: Point3<f64>,
    /// The flank edges beside the point (empty inside the flanks; [`super::edge`]).
    pub edges: EdgeSet,
    /// Whether the point lies farther than [`super::edge::INTERIOR_EXCLUSION`] Hertz
    /// semi-axes from every edge (its pressure counts for the interior peak).
    pub interior: bool,
}

/// The load carried by one tooth pair.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairShare {
    pub pinion_tooth: i32,
    /// Phase of the pair on the reference path (rad).
    pub phase: f64,
    /// Normal force (N), loaded area (mm^2), largest pressure (MPa).
    pub force: f64,
    pub contact_area: f64,
    pub max_pressure: f64,
    /// The largest pressure of the loaded points away from the flank edges (MPa,
    /// farther than [`super::edge::INTERIOR_EXCLUSION`] $b$): the figure to read where
    /// `max_pressure` sits at an edge ([`super::edge`]).
    pub interior_max_pressure: f64,
    /// The flank edges the loaded contact reaches and the force of the loaded points
    /// beside them (N, within a cell of an edge).
    pub edges: EdgeSet,
    pub edge_force: f64,
}

/// The loaded contact at one position.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadedPosition {
    pub phi1: f64,
    pub phi2: f64,
    /// Rigid pinion rotation to first contact, and under the torque (rad).
    pub theta0: f64,
    pub theta: f64,
    /// $\sum F_i$ (N) and the force-weighted lever $T/\sum F_i$ (mm).
    pub total_force: f64,
    pub lever: f64,
    pub max_pressure: f64,
    /// The largest pressure away from the flank edges (MPa), the edges reached by any
    /// pair and the force beside them (N).
    pub interior_max_pressure: f64,
    pub edges: EdgeSet,
    pub edge_force: f64,
    /// Loaded area (mm^2).
    pub contact_area: f64,
    pub pairs: Vec<PairShare>,
    pub points: Vec<LoadedPoint>,
    /// Per pair (as `pairs`) and column, the face-gear parameters $(u_s, \theta_s)$ of
    /// the centre-row point (`None` where the column faces no face-gear flank).
    pub centre_lines: Vec<Vec<Option<Vector2<f64>>>>,
    pub iterations: usize,
}

impl LoadedPosition {
    /// Mesh stiffness along the line of action, $k_m = T/(\bar h^2(\theta - \theta_0))$
    /// (N/mm; [`crate::stiffness::curve`]).
    pub fn mesh_stiffness(&self, torque: f64) -> f64 {
        torque / (self.lever * self.lever * (self.theta - self.theta0))
    }

    /// Elastic approach along the line of action, $\bar h(\theta - \theta_0)$ (mm).
    pub fn approach(&self) -> f64 {
        self.lever * (self.theta - self.theta0)
    }
}

/// The loaded contact over one mesh cycle.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadedCycle {
    /// Pinion torque (N mm) and $N_1/N_2$.
    pub torque: f64,
    pub ratio: f64,
    pub positions: Vec<LoadedPosition>,
    pub solve_seconds: f64,
}

impl LoadedCycle {
    /// Loaded transmission error at each position as face-gear rotation (rad): the
    /// face gear lags its kinematic position by $(N_1/N_2)\,\theta$ when the pinion
    /// must turn $\theta$ past it to carry the torque (the placement includes the new
    /// flanks' unloaded TE).
    pub fn loaded_te(&self) -> Vec<f64> {
        self.positions
            .iter()
            .map(|p| -self.ratio * p.theta)
            .collect()
    }

    /// Peak-to-peak of [`Self::loaded_te`] (rad).
    pub fn loaded_te_peak_to_peak(&self) -> f64 {
        crate::math::SeriesStats::of(&self.loaded_te()).peak_to_peak()
    }

    /// $k_m$ at each position (N/mm).
    pub fn mesh_stiffness(&self) -> Vec<f64> {
        self.positions
            .iter()
            .map(|p| p.mesh_stiffness(self.torque))
            .collect()
    }

    /// Mean, smallest and largest $k_m$ over the cycle (N/mm).
    pub fn mesh_stiffness_stats(&self) -> crate::math::SeriesStats {
        crate::math::SeriesStats::of(&self.mesh_stiffness())
    }

    /// Largest pressure (MPa) and largest loaded area (mm^2) over the cycle.
    pub fn max_pressure(&self) -> f64 {
        self.positions
            .iter()
            .map(|p| p.max_pressure)
            .fold(0.0, f64::max)
    }

    /// Largest pressure away from the flank edges over the cycle (MPa).
    pub fn max_interior_pressure(&self) -> f64 {
        self.positions
            .iter()
            .map(|p| p.interior_max_pressure)
            .fold(0.0, f64::max)
    }

    /// The largest share of a position's normal force carried within a cell of a
    /// flank edge, over the cycle.
    pub fn max_edge_force_fraction(&self) -> f64 {
        self.positions
            .iter()
            .map(|p| p.edge_force / p.total_force)
            .fold(0.0, f64::max)
    }

    /// The positions whose loaded contact reaches a flank edge.
    pub fn edge_positions(&self) -> usize {
        self.positions
            .iter()
            .filter(|p| !p.edges.is_empty())
            .count()
    }

    pub fn max_contact_area(&self) -> f64 {
        self.positions
            .iter()
            .map(|p| p.contact_area)
            .fold(0.0, f64::max)
    }
}
