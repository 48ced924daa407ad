//! Cross-check of the influence-coefficient solve: one position solved on the full
//! coupled model with penalty springs.
//!
//! For the points that carry load in the influence-coefficient solution, with the
//! penalty law $F_i = k_i\,\max(0, -g_i)$, $k_i = K A_i$, and the pinion's rotation
//! $\theta$ held at the solution's value, the two bodies' free displacements $u$ (both
//! members stacked) satisfy
//! $$\Big(K + \sum_i k_i\, b_i b_i^\top\Big)\,u = \sum_i k_i\,(\theta h_i - g^0_i)\, b_i,$$
//! where $b_i^\top u$ is the gap opening at point $i$ from the bodies' deformation: its
//! entries are $v_{ia}\,\mathbf d^{(1)}$ on the pinion face's nodes and
//! $w_{ia}\,\mathbf d^{(2)}$ on the face-gear face's, with $\mathbf d^{(1)} = A_1^\top
//! \mathbf n$ and $\mathbf d^{(2)} = -A_2^\top \mathbf n$ the contact normal taken into
//! each member frame (into its material). The springs then carry
//! $F_i = k_i(\theta h_i - g^0_i - b_i^\top u)$ and their moment about the pinion axis
//! must be the torque. This is one sparse factorization of the coupled stiffness, no
//! compliance columns, and the exact contact normal instead of each node's own normal:
//! it checks the assembly of $A$ (weights, frames, signs) by a second method.

use faer::sparse::{SparseColMat, Triplet};
use nalgebra::Vector3;

use super::StiffnessError;
use super::loaded::{ContactModel, LoadedPosition, LocalCompliance};
use crate::fe::SymbolicCholesky;
use crate::fe::member_model::MemberModel;
use crate::loaded_contact::GapGeometry;
use crate::tca::MeshPlacement;

/// Result of the coupled penalty solve.
#[derive(Debug, Clone, PartialEq)]
pub struct PenaltyCheck {
    /// Spring forces at the loaded points of the position (N), in their order.
    pub forces: Vec<f64>,
    /// $\sum F_i h_i$ (N mm).
    pub moment: f64,
    /// Equations of the coupled model.
    pub equations: usize,
}

fn upper_triplets(m: &MemberModel, offset: usize, out: &mut Vec<Triplet<usize, usize, f64>>) {
    let k = &m.system.stiffness;
    let (cp, ri, v) = (k.col_ptr(), k.row_idx(), k.val());
    for j in 0..k.ncols() {
        for p in cp[j]..cp[j + 1] {
            out.push(Triplet::new(ri[p] + offset, j + offset, v[p]));
        }
    }
}

/// Solves `loaded` (a solution of `model` at `placement`) again on the coupled model;
/// needs the penalty law.
pub fn penalty_cross_check(
    model: &mut ContactModel<'_>,
    placement: &MeshPlacement,
    loaded: &LoadedPosition,
    local: LocalCompliance,
    gaps: GapGeometry,
) -> Result<PenaltyCheck, StiffnessError> {
    let LocalCompliance::Penalty { slope } = local else {
        return Err(StiffnessError::NeedsPenaltyLaw);
    };
    let (pinion, face_gear) = model.models()?;
    let (np, ng) = (pinion.equations(), face_gear.equations());
    let n = np + ng;
    let a1 = placement.pinion_rotation(loaded.phi1);
    let a2 = placement.face_gear_rotation(loaded.phi2).0;
    let mut trips = Vec::new();
    upper_triplets(pinion, 0, &mut trips);
    upper_triplets(face_gear, np, &mut trips);
    let mut rhs = vec![0.0; n];
    // b_i as (equation, value) pairs, for the loaded points.
    let mut springs = Vec::new();
    for (p, f) in loaded.points.iter().zip(&loaded.solution.forces) {
        if *f <= 0.0 {
            continue;
        }
        let mut b: Vec<(usize, f64)> = Vec::with_capacity(24);
        let d1: Vector3<f64> = a1.transpose() * p.normal;
        let d2: Vector3<f64> = -(a2.transpose() * p.normal);
        for (m, off, nodes, w, d) in [
            (pinion, 0, &p.pinion_nodes, &p.pinion_weights, d1),
            (face_gear, np, &p.face_gear_nodes, &p.face_gear_weights, d2),
        ] {
            for (node, wa) in nodes.iter().zip(w) {
                for c in 0..3 {
                    if let Some(e) = m.system.equation[3 * node + c] {
                        b.push((e + off, wa * d[c]));
                    }
                }
            }
        }
        let k = slope * p.area;
        let drive = k * (loaded.theta * p.lever - p.gap(gaps));
        for &(e, v) in &b {
            rhs[e] += drive * v;
        }
        for &(r, vr) in &b {
            for &(c, vc) in &b {
                if r <= c {
                    trips.push(Triplet::new(r, c, k * vr * vc));
                }
            }
        }
        springs.push((k, b, p));
    }
    let kmat = SparseColMat::<usize, f64>::try_new_from_triplets(n, n, &trips)
        .map_err(|source| StiffnessError::CoupledModel { size: n, source })?;
    let chol = SymbolicCholesky::analyze(&kmat)?.factor(&kmat)?;
    let u = chol.solve(&rhs)?;
    let mut forces = Vec::with_capacity(springs.len());
    let mut moment = 0.0;
    for (k, b, p) in &springs {
        let open: f64 = b.iter().map(|(e, v)| v * u[*e]).sum();
        let f = k * (loaded.theta * p.lever - p.gap(gaps) - open);
        moment += f * p.lever;
        forces.push(f);
    }
    Ok(PenaltyCheck {
        forces,
        moment,
        equations: n,
    })
}
