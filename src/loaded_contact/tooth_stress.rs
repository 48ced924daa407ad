//! Tooth stresses from a loaded contact solution: each body re-solved under the contact
//! forces of the position, the stresses recovered, and the root (fillet) stress of each
//! tooth picked out.
//!
//! **Loads.** A contact force $F_i$ (N) acts on a body through the four nodes $a$ of the
//! flank face it lies on, with the bilinear weights $w_{ia}$ of the influence-coefficient
//! model ([`crate::stiffness::loaded`]), along each node's unit normal into the material
//! $\mathbf n_a$: the nodal load is $\mathbf f_a = \sum_i F_i\,w_{ia}\,\mathbf n_a$. These
//! are exactly the forces whose compliance the contact solve used, so the displacement
//! $u = K_{ff}^{-1} f$ of the clamped body (one sequential substitution per position
//! on the body's factor, [`MemberModel::solve_reduced_in_place`]) is the one the
//! contact solve saw.
//!
//! **Stresses.** $\sigma$ at the Gauss points and nodal values by extrapolation and
//! unweighted averaging ([`crate::fe::stress::nodal_stresses`]), principal stresses
//! $\sigma_1 \ge \sigma_2 \ge \sigma_3$.
//!
//! **Root stress.** A loaded tooth bends away from its loaded flank, so the tension side
//! of its root is the fillet below that flank: the profile nodes of regions
//! [`Region::Fillet`] and [`Region::RootLand`] on the loaded `side` with the flank's
//! deviation index ([`crate::mesh::member`] numbering), and on spur profiles the lowest
//! involute node ([`fillet_nodes`]). The root stress of the tooth is the largest
//! nodal maximum principal stress $\sigma_1$ over those nodes (at every face-width
//! station), with its node and place. ISO 6336-3 rates the same quantity, the largest
//! tensile stress at the tooth root (its 30 deg tangent point is where the fillet's
//! $\sigma_1$ peaks for hob-generated teeth).
//!
//! Units: mm, N, MPa.

use std::collections::BTreeMap;

use nalgebra::{Point3, Vector3};

use super::LoadedContactError;
use crate::fe::member_model::MemberModel;
use crate::fe::stress::{NodalStresses, nodal_stresses_of_fields, principal};
use crate::fe::{ElementKind, FeError, IsotropicElastic, NodalLoad};
use crate::geometry::curve::Side;
use crate::geometry::deviation::Member;
use crate::geometry::sampling::Region;
use crate::mesh::MemberMesh;

/// One contact force on a body: the four face nodes, their bilinear weights and the
/// force (N, compressive into the body).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FaceForce {
    pub nodes: [usize; 4],
    pub weights: [f64; 4],
    pub force: f64,
}

/// The nodal loads $\mathbf f_a = \sum_i F_i w_{ia} \mathbf n_a$ of `forces`, with
/// `inward(node)` the unit normal into the material at a flank node; zero forces are
/// skipped and loads on one node summed (sorted by node).
pub fn nodal_loads(forces: &[FaceForce], inward: impl Fn(usize) -> Vector3<f64>) -> Vec<NodalLoad> {
    let mut sum: BTreeMap<usize, Vector3<f64>> = BTreeMap::new();
    for f in forces.iter().filter(|f| f.force > 0.0) {
        for (&n, &w) in f.nodes.iter().zip(&f.weights) {
            *sum.entry(n).or_insert_with(Vector3::zeros) += inward(n) * (f.force * w);
        }
    }
    sum.into_iter()
        .map(|(node, force)| NodalLoad { node, force })
        .collect()
}

/// Nodal stresses of `model` under each load case of `cases` (one substitution each).
pub fn body_stresses(
    model: &MemberModel,
    cases: &[Vec<NodalLoad>],
) -> Result<Vec<NodalStresses>, LoadedContactError> {
    if cases.is_empty() {
        return Ok(Vec::new());
    }
    // A sequential substitution gives the same bits whatever the thread count.
    let mut x = model.system.load_matrix(cases)?;
    model.solve_reduced_in_place(x.as_mut(), faer::Par::Seq)?;
    let fields = (0..x.ncols())
        .map(|j| {
            let col: Vec<f64> = (0..x.nrows()).map(|i| x[(i, j)]).collect();
            model.system.displacements(&col)
        })
        .collect::<Result<Vec<_>, FeError>>()?;
    field_stresses(
        (&model.nodes, &model.elements),
        &model.material,
        model.kind,
        &fields,
    )
}

/// Nodal stresses of the hexahedra `elements` over `nodes` (mm) under each
/// displacement field of `fields` (mm per node).
pub fn field_stresses(
    (nodes, elements): (&[Point3<f64>], &[[usize; 8]]),
    material: &IsotropicElastic,
    kind: ElementKind,
    fields: &[Vec<Vector3<f64>>],
) -> Result<Vec<NodalStresses>, LoadedContactError> {
    Ok(nodal_stresses_of_fields(
        nodes, elements, fields, material, kind,
    )?)
}

/// The largest tension-side fillet stress of one tooth.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RootStress {
    /// Deviation index of the loaded flank whose fillet this is.
    pub flank: i32,
    /// Physical tooth index of the fillet nodes.
    pub tooth: i32,
    /// Largest nodal $\sigma_1$ (MPa).
    pub sigma1: f64,
    pub node: usize,
    /// Where (member frame, mm).
    pub point: Point3<f64>,
    /// Fillet nodes searched.
    pub nodes: usize,
}

/// The tension-side root nodes of `side` in `mesh`, by flank index (with the physical
/// tooth of each node): the fillet and root-land nodes of the flank's half profile and,
/// on a spur profile (the pinion member, whose flank parameter $t$ is the involute roll
/// angle), its lowest involute node at every station (the form circle, where the fillet
/// ends), so that a coarse half profile with no node inside the fillet keeps its root.
pub fn fillet_nodes(mesh: &MemberMesh, side: Side) -> BTreeMap<i32, Vec<(usize, i32)>> {
    let on_side: Vec<_> = mesh
        .profile_nodes
        .iter()
        .filter(|p| p.side == side)
        .collect();
    let mut form: BTreeMap<i32, f64> = BTreeMap::new();
    if mesh.member == Member::Pinion {
        for p in on_side.iter().filter(|p| p.region == Region::Flank) {
            let t = form.entry(p.flank).or_insert(f64::INFINITY);
            *t = t.min(p.t);
        }
    }
    let mut out: BTreeMap<i32, Vec<(usize, i32)>> = BTreeMap::new();
    for p in on_side {
        let root = match p.region {
            Region::Fillet | Region::RootLand => true,
            Region::Flank => form.get(&p.flank).is_some_and(|&t| p.t <= t + 1e-9),
            Region::TopLand => false,
        };
        if root {
            out.entry(p.flank).or_default().push((p.node, p.tooth));
        }
    }
    for v in out.values_mut() {
        v.sort_unstable();
        v.dedup();
    }
    out
}

/// The root stress of every tooth whose `side` fillet is meshed (by flank index).
pub fn root_stresses(
    mesh: &MemberMesh,
    stress: &NodalStresses,
    side: Side,
) -> Result<Vec<RootStress>, LoadedContactError> {
    if stress.stress.len() != mesh.nodes.len() {
        return Err(FeError::DimensionMismatch {
            what: "nodal stresses of the mesh",
            expected: mesh.nodes.len(),
            found: stress.stress.len(),
        }
        .into());
    }
    Ok(fillet_nodes(mesh, side)
        .into_iter()
        .filter_map(|(flank, nodes)| {
            let (node, tooth, sigma1) = nodes
                .iter()
                .map(|&(n, t)| (n, t, principal(&stress.stress[n]).values[0]))
                .max_by(|a, b| a.2.total_cmp(&b.2))?;
            Some(RootStress {
                flank,
                tooth,
                sigma1,
                node,
                point: mesh.nodes[node],
                nodes: nodes.len(),
            })
        })
        .collect())
}
