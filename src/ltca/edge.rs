//! Edge contact: whether the loaded contact of a tooth pair reaches a boundary of the
//! active flanks, which one, and what load lies within a cell of it.
//!
//! A grid point lies on the band lattice of its pair at (column, row): columns across
//! the face width (the pinion axial coordinate, which grows with the face-gear radius,
//! [`crate::gear_data::GearPair::pinion_axial_of_radius`]), rows along the profile
//! (the pinion roll angle). A loaded point is an **edge point** when one of its four
//! lattice neighbours lies inside the band but off the flanks:
//! - across the face width, the neighbour's column falls off the pinion's face width
//!   or faces no face-gear flank: the **inner** (toward L1) or **outer** (toward L2)
//!   end of the face width;
//! - along the profile, the neighbour's row falls off the pinion's active profile: the
//!   **pinion tip** or its **form limit**; or it faces no face-gear flank: the face
//!   gear's **fillet limit** (beside the pinion's tip side, which meets the face gear's
//!   dedendum) or its **top land** (beside the pinion's root side).
//!
//! A neighbour outside the band itself is not an edge (a band too narrow for the load
//! is an error of its own, [`super::LtcaError::BandTooNarrow`]).
//!
//! Why it matters: a flank that ends under load carries a pressure that is singular at
//! the end (the indentation of an elastic body by a flat punch's corner, Johnson,
//! *Contact Mechanics*, 1985, sec. 5.2: $p \propto r^{-1/2}$ at the edge), so the
//! largest pressure of a cell there grows as the grid is refined and is no result:
//! it is reported apart from the largest pressure inside the flank (farther than
//! [`INTERIOR_EXCLUSION`] Hertz semi-axes from every edge), with the load of the edge
//! points as the measure of how much of the contact the edge carries. A load at an edge says the flank wants relief (tip relief, crowning, end
//! relief) or that the misalignment has walked the pattern off the flank.

use std::collections::HashSet;

/// The largest pressure "inside the flank" leaves out the points nearer an edge than
/// this fraction of the path's largest Hertz semi-axis $b$ (along the profile and
/// across the face width; at least one cell). One cell is not enough: with $p \propto
/// r^{-1/2}$ the cell next to the edge grows with the grid too (default pair, grids
/// 21x31 to 45x81: the peak one cell in grew from 847 to 1248 MPa while the edge cell
/// grew from 1878 to 3244 MPa and $k_m$ stayed within 0.4 %).
pub const INTERIOR_EXCLUSION: f64 = 0.5;

use super::grid::{GridPoint, PositionGrid};

/// A boundary of the active flanks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FlankEdge {
    /// The pinion's tip (the upper end of its active profile).
    PinionTip,
    /// The pinion's form limit (the lower end of its active profile).
    PinionFormLimit,
    /// The face gear's top land (faced by the pinion's root side).
    FaceGearTopLand,
    /// The face gear's fillet limit (faced by the pinion's tip side).
    FaceGearFilletLimit,
    /// The inner end of the face width (toward L1).
    InnerEnd,
    /// The outer end of the face width (toward L2).
    OuterEnd,
}

impl FlankEdge {
    /// Every edge, in the order of [`EdgeSet::names`].
    pub const ALL: [FlankEdge; 6] = [
        FlankEdge::PinionTip,
        FlankEdge::PinionFormLimit,
        FlankEdge::FaceGearTopLand,
        FlankEdge::FaceGearFilletLimit,
        FlankEdge::InnerEnd,
        FlankEdge::OuterEnd,
    ];

    /// The name used in summaries and tables.
    pub fn name(self) -> &'static str {
        match self {
            FlankEdge::PinionTip => "pinion_tip",
            FlankEdge::PinionFormLimit => "pinion_form_limit",
            FlankEdge::FaceGearTopLand => "face_gear_top_land",
            FlankEdge::FaceGearFilletLimit => "face_gear_fillet_limit",
            FlankEdge::InnerEnd => "inner_end",
            FlankEdge::OuterEnd => "outer_end",
        }
    }

    fn bit(self) -> u8 {
        1 << (self as u8)
    }
}

/// A set of [`FlankEdge`]s.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct EdgeSet(u8);

impl EdgeSet {
    /// Adds `edge`.
    pub fn insert(&mut self, edge: FlankEdge) {
        self.0 |= edge.bit();
    }

    /// Whether `edge` is in the set.
    pub fn contains(self, edge: FlankEdge) -> bool {
        self.0 & edge.bit() != 0
    }

    /// Whether the set holds no edge.
    pub fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// The edges of both sets.
    pub fn union(self, other: EdgeSet) -> EdgeSet {
        EdgeSet(self.0 | other.0)
    }

    /// The edges' names joined by `+`, or `none`.
    pub fn names(self) -> String {
        let names: Vec<&str> = FlankEdge::ALL
            .iter()
            .filter(|e| self.contains(**e))
            .map(|e| e.name())
            .collect();
        if names.is_empty() {
            "none".to_string()
        } else {
            names.join("+")
        }
    }
}

/// The lattice of one position's valid grid points (those with a separation), to
/// find the edges of its loaded points.
pub(crate) struct EdgeLattice<'g> {
    grid: &'g PositionGrid,
    valid: HashSet<(usize, usize, i32)>,
    columns: usize,
    half_rows: i32,
    /// Whether a larger row is nearer the pinion's tip.
    tip_up: bool,
}

impl<'g> EdgeLattice<'g> {
    /// The lattice of `grid`, where `valid[i]` says whether point `i` has a separation.
    pub(crate) fn new(
        grid: &'g PositionGrid,
        valid: impl Fn(usize) -> bool,
        columns: usize,
        half_rows: i32,
        tip_up: bool,
    ) -> Self {
        let valid = grid
            .points
            .iter()
            .enumerate()
            .filter(|(i, _)| valid(*i))
            .map(|(_, p)| (p.band, p.col, p.row))
            .collect();
        Self {
            grid,
            valid,
            columns,
            half_rows,
            tip_up,
        }
    }

    /// Whether `(col, row)` lies within band `b`'s lattice.
    fn in_band(&self, b: usize, col: usize, row: i32) -> bool {
        (row - self.grid.bands[b].column_centre[col]).abs() <= self.half_rows
    }

    /// Whether the lattice cell `(col, row)` of band `b` lies inside the band but off
    /// the flanks (off the face width or the pinion's profile, or with no face-gear
    /// flank opposite); `None` outside the band.
    fn off_flank(&self, b: usize, col: i64, row: i32) -> Option<bool> {
        if col < 0 || col >= self.columns as i64 {
            return Some(true);
        }
        let col = col as usize;
        if !self.in_band(b, col, row) {
            return None;
        }
        let on_profile = self.grid.bands[b].row_params.iter().any(|r| r.0 == row);
        Some(!on_profile || !self.valid.contains(&(b, col, row)))
    }

    /// Whether a cell off the flanks lies within `reach` = (columns, rows) cells of `p`
    /// along its column or its row ([`INTERIOR_EXCLUSION`]).
    pub(crate) fn near_edge(&self, p: &GridPoint, reach: (usize, i32)) -> bool {
        let along = |steps: i64, dc: i64, dr: i32| {
            (1..=steps).any(|s| {
                [-1i64, 1].iter().any(|&sign| {
                    let col = p.col as i64 + sign * s * dc;
                    let row = p.row + (sign * s) as i32 * dr;
                    self.off_flank(p.band, col, row) == Some(true)
                })
            })
        };
        along(reach.0 as i64, 1, 0) || along(i64::from(reach.1), 0, 1)
    }

    /// The flank edges beside point `p` (see the module doc).
    pub(crate) fn edges_of(&self, p: &GridPoint) -> EdgeSet {
        let mut edges = EdgeSet::default();
        let band = &self.grid.bands[p.band];
        for (step, edge) in [(-1i64, FlankEdge::InnerEnd), (1, FlankEdge::OuterEnd)] {
            let c = p.col as i64 + step;
            if c < 0 || c >= self.columns as i64 {
                edges.insert(edge);
                continue;
            }
            let c = c as usize;
            if self.in_band(p.band, c, p.row) && !self.valid.contains(&(p.band, c, p.row)) {
                edges.insert(edge);
            }
        }
        for step in [-1i32, 1] {
            let row = p.row + step;
            if !self.in_band(p.band, p.col, row) {
                continue;
            }
            let toward_tip = (step > 0) == self.tip_up;
            if !band.row_params.iter().any(|r| r.0 == row) {
                edges.insert(if toward_tip {
                    FlankEdge::PinionTip
                } else {
                    FlankEdge::PinionFormLimit
                });
            } else if !self.valid.contains(&(p.band, p.col, row)) {
                edges.insert(if toward_tip {
                    FlankEdge::FaceGearFilletLimit
                } else {
                    FlankEdge::FaceGearTopLand
                });
            }
        }
        edges
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ltca::grid::Band;
    use nalgebra::{Point3, Vector2, Vector3};

    fn point(band: usize, col: usize, row: i32) -> GridPoint {
        GridPoint {
            band,
            col,
            row,
            u: 0.0,
            t: 0.0,
            area: 1.0,
            pinion_nodes: [0; 4],
            pinion_weights: [0.25; 4],
            face_gear_nodes: [0; 4],
            face_gear_weights: [0.25; 4],
            face_gear_tooth: 0,
            face_gear_flank: 0,
            face_gear_start: Vector2::zeros(),
        }
    }

    /// A band of 5 columns, rows -3..=3 on the flank (the pinion's profile ends
    /// there), centre row 0, half width 2 rows; every cell a point except those
    /// `missing`.
    fn grid(missing: &[(usize, i32)]) -> PositionGrid {
        let band = Band {
            pinion_tooth: 0,
            pinion_flank: 0,
            phase: 0.0,
            t_centre: 0.0,
            origin: Point3::origin(),
            e_xi: Vector3::x(),
            e_eta: Vector3::y(),
            column_centre: vec![0; 5],
            row_params: (-3..=3).map(|r| (r, f64::from(r))).collect(),
            clipped: (true, true),
        };
        let points = (0..5)
            .flat_map(|c| (-2..=2).map(move |r| (c, r)))
            .filter(|cell| !missing.contains(cell))
            .map(|(c, r)| point(0, c, r))
            .collect();
        PositionGrid {
            phi1: 0.0,
            phi2: 0.0,
            bands: vec![band],
            points,
        }
    }

    #[test]
    fn interior_points_have_no_edge_and_face_width_ends_are_found() {
        let g = grid(&[]);
        let lattice = EdgeLattice::new(&g, |_| true, 5, 2, true);
        // Rows -2..=2 lie inside the band; rows +-3 are on the flank but outside the
        // band: no edge along the profile.
        assert!(lattice.edges_of(&point(0, 2, 0)).is_empty());
        assert!(lattice.edges_of(&point(0, 2, 2)).is_empty());
        assert_eq!(lattice.edges_of(&point(0, 0, 0)).names(), "inner_end");
        assert_eq!(lattice.edges_of(&point(0, 4, 1)).names(), "outer_end");
    }

    #[test]
    fn near_edge_looks_as_far_as_its_reach() {
        let g = grid(&[]);
        let lattice = EdgeLattice::new(&g, |_| true, 5, 2, true);
        // Column 2 is two cells from either end of the face width; rows stay inside
        // the band (half width 2) and on the profile (rows -3..=3).
        assert!(!lattice.near_edge(&point(0, 2, 0), (2, 2)));
        assert!(lattice.near_edge(&point(0, 2, 0), (3, 1)));
        assert!(lattice.near_edge(&point(0, 1, 0), (2, 1)));
        // A missing face-gear point two rows up is reached by a row reach of 2 only.
        let g = grid(&[(2, 2)]);
        let lattice = EdgeLattice::new(&g, |_| true, 5, 2, true);
        assert!(!lattice.near_edge(&point(0, 2, 0), (1, 1)));
        assert!(lattice.near_edge(&point(0, 2, 0), (1, 2)));
    }

    #[test]
    fn missing_face_gear_points_and_profile_ends_are_classed_by_side() {
        // Column 3 faces no face-gear flank at row 1 (a face-gear end across the
        // width); column 1 has none above row 0 (the face gear's fillet limit when a
        // larger row is nearer the pinion's tip).
        let g = grid(&[(3, 1), (1, 1), (1, 2)]);
        let up = EdgeLattice::new(&g, |_| true, 5, 2, true);
        // Both neighbours of (2, 1) across the width face no flank.
        assert_eq!(up.edges_of(&point(0, 2, 1)).names(), "inner_end+outer_end");
        assert_eq!(up.edges_of(&point(0, 4, 1)).names(), "inner_end+outer_end");
        assert_eq!(
            up.edges_of(&point(0, 1, 0)).names(),
            "face_gear_fillet_limit"
        );
        let down = EdgeLattice::new(&g, |_| true, 5, 2, false);
        assert_eq!(down.edges_of(&point(0, 1, 0)).names(), "face_gear_top_land");
        // A point without a separation counts as missing.
        let invalid = EdgeLattice::new(
            &g,
            |i| g.points[i].col != 2 || g.points[i].row != 0,
            5,
            2,
            true,
        );
        assert!(
            invalid
                .edges_of(&point(0, 2, 1))
                .contains(FlankEdge::FaceGearTopLand)
        );
    }

    #[test]
    fn rows_off_the_pinion_profile_are_its_tip_and_form_limit() {
        let mut g = grid(&[]);
        // The profile ends at rows -1 and 1.
        g.bands[0].row_params.retain(|r| r.0.abs() <= 1);
        g.points.retain(|p| p.row.abs() <= 1);
        let up = EdgeLattice::new(&g, |_| true, 5, 2, true);
        assert_eq!(up.edges_of(&point(0, 2, 1)).names(), "pinion_tip");
        assert_eq!(up.edges_of(&point(0, 2, -1)).names(), "pinion_form_limit");
        let down = EdgeLattice::new(&g, |_| true, 5, 2, false);
        assert_eq!(down.edges_of(&point(0, 2, 1)).names(), "pinion_form_limit");
    }
}
