//! The compliance of a position's contact grid: FE bodies plus the half-space
//! correction of the surface-integral/FE method, whose member-independent part is
//! `loaded_contact::half_space_correction`; this file supplies the grid's
//! points, bands and tangent planes.
//!
//! A force $F_j$ at grid point $j$ loads the pinion through the four nodes $a$ of its
//! face with the bilinear weights $v_{ja}$ and the face gear through the nodes of the
//! opposing face with weights $w_{ja}$. The FE model alone gives the gap change
//! $\sum_j A^{FE}_{ij}F_j$, $A^{FE}_{ij} = \sum_{ab} v_{ia}v_{jb}C^{(1)}_{ab} +
//! \sum_{ab} w_{ia}w_{jb}C^{(2)}_{ab}$ ([`crate::stiffness::loaded`]), which cannot
//! resolve a contact a fraction of an element wide. Vijayakar's correction (Int. J.
//! Numer. Methods Eng. 31 (1991) 525-545; `shared/reference/loaded-contact.md`) adds
//! the half-space response of the actual pressure cells and removes the half-space
//! response of the same load as the FE discretisation applies it:
//! $$A_{ij} = A^{FE}_{ij} + \sum_{m=1,2}\Big(c_m H_{ij} - c_m\sum_{ab} v^{(m)}_{ia}
//! v^{(m)}_{jb} B^{(m)}_{ab}\Big),\qquad c_m = \frac{1-\nu_m^2}{E_m},$$
//! where $H_{ij}$ is Love's rectangle solution at the centre of cell $i$ for a unit
//! force spread over cell $j$ ([`crate::contact::UniformGridInfluence`], the grid's
//! cells $\Delta\xi\times\Delta\eta$ in the band's tangent plane) and $B_{ab}$ the
//! half-space displacement at node $a$ under a unit force spread over the tributary
//! patch of node $b$: the quarters of its flank faces, each taken as the rectangle
//! between the node and the face centre in the band's tangent plane. Far from the
//! load both terms tend to $c/(\pi r)$ and cancel, so the correction is local; near it
//! the fine term resolves what the FE mesh cannot. Both half-space terms act only
//! within one tooth pair (different teeth interact through the FE model alone).
//!
//! With [`LocalModel::Penalty`] the correction is replaced by the deck's
//! pressure-overclosure law, $c_i = 1/(K A_i)$ on the diagonal (the model of
//! [`crate::stiffness`]); with [`BodyModel::HalfSpaceOnly`] only $(c_1 + c_2) H$ is
//! kept (two half-spaces: Hertz's problem).

use nalgebra::{DMatrix, Point3};

use super::grid::{GridPoint, PositionGrid};
use super::options::{BodyModel, LocalModel};
use crate::contact::UniformGridInfluence;
use crate::loaded_contact::half_space_correction::{
    Cell, MemberCoupling, MemberGrid, add_grid_half_space, add_member,
};
use crate::loaded_contact::{CompliancePool, FlankSet};

/// The compliance data of one position.
#[derive(Debug)]
pub(crate) struct PositionCompliance {
    pub pinion: Option<MemberCoupling>,
    pub face_gear: Option<MemberCoupling>,
}

/// Inputs shared by both members.
pub(crate) struct MemberInput<'a> {
    pub flanks: &'a FlankSet,
    pub pool: &'a CompliancePool,
    /// Member-frame node coordinates.
    pub coords: &'a [Point3<f64>],
    /// Member frame -> pinion frame S1 at the position.
    pub to_s1: &'a (dyn Fn(&Point3<f64>) -> Point3<f64> + Sync),
    pub pick: fn(&GridPoint) -> ([usize; 4], [f64; 4]),
    /// $c = (1 - \nu^2)/E$ (1/MPa).
    pub modulus: f64,
}

pub(crate) fn member_coupling(
    grid: &PositionGrid,
    input: &MemberInput<'_>,
    local_model: LocalModel,
) -> MemberCoupling {
    let points: Vec<([usize; 4], usize)> = grid
        .points
        .iter()
        .map(|p| ((input.pick)(p).0, p.band))
        .collect();
    let plane = |band: usize, k: usize| {
        let b = &grid.bands[band];
        let p = (input.to_s1)(&input.coords[k]) - b.origin;
        (p.dot(&b.e_xi), p.dot(&b.e_eta))
    };
    crate::loaded_contact::half_space_correction::member_coupling(
        &MemberGrid {
            flanks: input.flanks,
            pool: input.pool,
            points: &points,
            plane: &plane,
            modulus: input.modulus,
        },
        local_model == LocalModel::HalfSpace,
    )
}

/// The dense compliance of the grid points `subset` (mm/N).
pub(crate) fn assemble(
    grid: &PositionGrid,
    data: &PositionCompliance,
    subset: &[usize],
    table: &UniformGridInfluence,
    local: LocalModel,
    body: BodyModel,
    modulus_sum: f64,
) -> DMatrix<f64> {
    let m = subset.len();
    let mut a = DMatrix::zeros(m, m);
    if body == BodyModel::FiniteElement {
        let members = [
            (
                &data.pinion,
                (|p: &GridPoint| p.pinion_weights) as fn(&_) -> [f64; 4],
            ),
            (&data.face_gear, |p: &GridPoint| p.face_gear_weights),
        ];
        for (coupling, weights) in members {
            let Some(cp) = coupling else { continue };
            add_member(&mut a, cp, subset, |k| weights(&grid.points[k]));
        }
    }
    match local {
        LocalModel::HalfSpace => {
            let cell = |k: usize| {
                let p = &grid.points[k];
                Cell {
                    band: p.band,
                    col: p.col as isize,
                    row: p.row as isize,
                }
            };
            add_grid_half_space(&mut a, subset, cell, table, modulus_sum);
        }
        LocalModel::Penalty { slope } => {
            for (i, &pi) in subset.iter().enumerate() {
                a[(i, i)] += 1.0 / (slope * grid.points[pi].area);
            }
        }
    }
    // Exact symmetry for the solver.
    let t = a.transpose();
    (a + t) * 0.5
}
