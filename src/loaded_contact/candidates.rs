//! Candidate contact points of a mesh position and their unloaded gaps.
//!
//! The candidate points are the Gauss points ($n \times n$ per face, $\xi, \eta$ at the
//! Gauss-Legendre abscissae) of the pinion's working-flank faces: the slave side, as in
//! a surface-to-surface contact pair, so that a contact pressure is integrated over the
//! faces rather than lumped at nodes. A point carries the force $F_i = p_i A_i$
//! ($A_i$ its Gauss weight times $|X_\xi \times X_\eta|$) and spreads it over the face's
//! four nodes with the bilinear weights $N_a(\xi,\eta)$. For a comparison with
//! CalculiX on the faceted gaps the points can instead be ccx's own
//! ([`ContactSampling::FaceIntersections`], [`super::face_intersections`]): on coarse
//! facets the first-contact rotation is the minimum of the sampled gaps, and four
//! Gauss points per face find it at several times ccx's. Placed in Sf at $\phi_1$ and
//! taken into the face-gear frame S2 at $\phi_2$, its opposing point is found in two
//! stages:
//! 1. on the face gear's **mesh**: the nearest face-gear flank node (a uniform grid of
//!    cell size one face edge), then the closest point $X(\xi,\eta)$ on the bilinear
//!    flank faces around it (Newton on $|X - p|^2$), which gives the face and the
//!    weights that spread the reaction over its four nodes, and the faceted gap
//!    $g_{mesh} = (p - X)\cdot n_{face}$ of the faceted pinion point (the geometry a
//!    contact solver on the mesh sees);
//! 2. on the **exact** (new or worn, $R - h\,n$) surfaces: the pinion point is the
//!    exact pinion surface at the bilinear interpolation of the face nodes' surface
//!    parameters, and its projection on the exact face-gear surface $S(u,t)$ solves
//!    $(S - q)\cdot S_u = (S - q)\cdot S_t = 0$ by Newton from the interpolated
//!    parameters of the opposing face, $q$ the point turned back onto the reference
//!    tooth, giving the gap $g = (q - S)\cdot n$, $n$ the face gear's unit normal out of
//!    its material.
//!
//! The pinion's rigid rotation $\theta$ about its axis $(O_1, a_1)$, in the driving
//! sense, moves the point by $\theta\, a_1 \times (P - O_1)$ and so closes the gap by
//! $\theta h$, $h = -(a_1 \times (P - O_1))\cdot n$ (for the involute pinion
//! $|h| = r_{b1}$: its normals are perpendicular to its axis and tangent to the base
//! cylinder); the sense of $a_1$ is chosen so that $h > 0$. The rigid rotation to first
//! contact is $\theta_0 = \min_i g_i/h_i$, and points with $g_i - \theta_0 h_i$ above a
//! cut-off are left out (they cannot touch while the loaded approach stays below it).

use std::collections::HashMap;

use nalgebra::{Matrix2, Point3, Rotation3, Vector2, Vector3};
use rayon::prelude::*;

use super::LoadedContactError;
use super::proximity::{FaceSearch, FlankBvh};
use crate::element::FACES;
use crate::geometry::FaceGearDrive;
use crate::geometry::curve::{InvoluteCurve, Side};
use crate::geometry::deviation::{DeviatedSurface, FlankDeviation, Member};
use crate::geometry::extruded::ExtrudedSurface;
use crate::geometry::face_gear::FaceGearSurface;
use crate::geometry::sampling::Region;
use crate::geometry::surface::ParametricSurface;
use crate::math::bilinear::{INVERSE_BILINEAR_RESIDUAL, point_and_tangents};
use crate::mesh::MemberMesh;
use crate::tca::MeshPlacement;

/// Which geometry gives the unloaded gaps.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum GapGeometry {
    /// The exact (new or worn) face-gear surface.
    #[default]
    Exact,
    /// The faceted face-gear mesh (bilinear faces), as a contact solver on the mesh sees it.
    Mesh,
}

/// How the candidate points sample the pinion's flank faces.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ContactSampling {
    /// `points_per_edge` x `points_per_edge` Gauss points per face.
    #[default]
    Gauss,
    /// CalculiX's surface-to-surface points: seven per triangle of each face's overlap
    /// with the opposing face-gear faces ([`super::face_intersections`]).
    FaceIntersections,
}

/// One candidate contact point at a mesh position.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactPoint {
    /// The pinion face's nodes and the bilinear weights of the point.
    pub pinion_nodes: [usize; 4],
    pub pinion_weights: [f64; 4],
    /// Deviation index of the pinion flank.
    pub pinion_flank: i32,
    /// Physical face-gear tooth.
    pub face_gear_tooth: i32,
    /// The face-gear face's nodes and the bilinear weights of the opposing point.
    pub face_gear_nodes: [usize; 4],
    pub face_gear_weights: [f64; 4],
    /// Gap between the exact surfaces and between the faceted meshes (mm, positive open).
    pub gap_exact: f64,
    pub gap_mesh: f64,
    /// $h$ (mm): gap closed per radian of pinion rotation.
    pub lever: f64,
    /// Flank area the point integrates (mm^2).
    pub area: f64,
    /// The exact pinion point in Sf and the face gear's unit normal there (Sf, out of
    /// the face gear, toward the pinion).
    pub point: Point3<f64>,
    pub normal: Vector3<f64>,
}

impl ContactPoint {
    /// The gap of the chosen geometry.
    pub fn gap(&self, geometry: GapGeometry) -> f64 {
        match geometry {
            GapGeometry::Exact => self.gap_exact,
            GapGeometry::Mesh => self.gap_mesh,
        }
    }
}

/// A working-flank node of a member, with its unit normal into the material and its
/// tributary area (a quarter of each flank face it belongs to).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlankNode {
    pub node: usize,
    pub tooth: i32,
    pub flank: i32,
    pub u: f64,
    pub t: f64,
    pub inward: Vector3<f64>,
    pub area: f64,
}

/// The working flanks (one side) of a member mesh: nodes, faces (corner order of the
/// face label) and node-to-face incidence.
#[derive(Debug, Clone)]
pub struct FlankSet {
    pub nodes: Vec<FlankNode>,
    /// Mesh node -> index into `nodes`.
    pub index: HashMap<usize, usize>,
    pub faces: Vec<[usize; 4]>,
    pub face_tooth: Vec<i32>,
    node_faces: HashMap<usize, Vec<usize>>,
    /// Longest face edge (mm).
    pub max_edge: f64,
}

#[cfg(test)]
impl FlankSet {
    /// The flanks of the faces `faces` alone, without their nodes' data (the tests of
    /// the half-space correction, which reads only the faces).
    pub(crate) fn from_faces(faces: Vec<[usize; 4]>) -> Self {
        Self {
            nodes: Vec::new(),
            index: HashMap::new(),
            face_tooth: vec![0; faces.len()],
            faces,
            node_faces: HashMap::new(),
            max_edge: 0.0,
        }
    }
}

impl FlankSet {
    /// The working flanks of `side`.
    pub fn new(mesh: &MemberMesh, side: Side) -> Self {
        let mut nodes = Vec::new();
        let mut index = HashMap::new();
        for p in &mesh.profile_nodes {
            if p.side == side && p.region == Region::Flank && !index.contains_key(&p.node) {
                index.insert(p.node, nodes.len());
                nodes.push(FlankNode {
                    node: p.node,
                    tooth: p.tooth,
                    flank: p.flank,
                    u: p.u,
                    t: p.t,
                    inward: -p.normal.normalize(),
                    area: 0.0,
                });
            }
        }
        let mut faces = Vec::new();
        let mut face_tooth = Vec::new();
        let mut node_faces: HashMap<usize, Vec<usize>> = HashMap::new();
        let mut max_edge = 0.0f64;
        for f in &mesh.profile_faces {
            if !(f.on_flank && f.side == side) {
                continue;
            }
            let el = &mesh.elements[f.element];
            let q = FACES[usize::from(f.face) - 1].map(|c| el[c]);
            if q.iter().any(|n| !index.contains_key(n)) {
                continue;
            }
            let x = q.map(|n| mesh.nodes[n]);
            let area = 0.5
                * ((x[1] - x[0]).cross(&(x[2] - x[0])).norm()
                    + (x[2] - x[0]).cross(&(x[3] - x[0])).norm());
            for k in 0..4 {
                max_edge = max_edge.max((x[(k + 1) % 4] - x[k]).norm());
                let i = index[&q[k]];
                nodes[i].area += area / 4.0;
                node_faces.entry(q[k]).or_default().push(faces.len());
            }
            faces.push(q);
            face_tooth.push(f.tooth);
        }
        Self {
            nodes,
            index,
            faces,
            face_tooth,
            node_faces,
            max_edge,
        }
    }
}

/// Closest point on the bilinear face with corners `x`: $(\xi, \eta)$, the point and
/// the distance; `None` when Newton does not settle.
///
/// Newton on the gradient of the squared distance stops when the offset $X - p$ has
/// no component along either tangent beyond [`INVERSE_BILINEAR_RESIDUAL`] times the
/// face's longer diagonal, the residual test of
/// [`crate::math::bilinear::inverse_bilinear`]. (A bound on the step, 1e-13 in
/// $(\xi, \eta)$, could not be met on thin faces far from the origin: on a 0.01 mm wide
/// face 300 mm out, the coordinates' round-off alone, 6e-14 mm, moves $\xi$ by 1e-11.)
pub(crate) fn bilinear_closest(
    x: &[Point3<f64>; 4],
    p: &Point3<f64>,
) -> Option<(Vector2<f64>, Point3<f64>)> {
    let size = (x[2] - x[0]).norm().max((x[3] - x[1]).norm());
    let tol = INVERSE_BILINEAR_RESIDUAL * size;
    let dxe = (x[0].coords - x[1].coords + x[2].coords - x[3].coords) / 4.0;
    let mut s = Vector2::zeros();
    for _ in 0..30 {
        let (pt, dx, de) = point_and_tangents(x, &s);
        let r = pt - p;
        let g = Vector2::new(dx.dot(&r), de.dot(&r));
        if g.x.abs() <= tol * dx.norm() && g.y.abs() <= tol * de.norm() {
            return Some((s, pt));
        }
        let hm = Matrix2::new(
            dx.dot(&dx),
            dx.dot(&de) + r.dot(&dxe),
            dx.dot(&de) + r.dot(&dxe),
            de.dot(&de),
        );
        s -= hm.try_inverse()? * g;
        s = s.map(|v| v.clamp(-2.0, 2.0));
    }
    None
}

/// Bilinear weights of the four corners at $(\xi, \eta)$.
pub(crate) fn bilinear_weights(s: &Vector2<f64>) -> [f64; 4] {
    [
        (1.0 - s.x) * (1.0 - s.y) / 4.0,
        (1.0 + s.x) * (1.0 - s.y) / 4.0,
        (1.0 + s.x) * (1.0 + s.y) / 4.0,
        (1.0 - s.x) * (1.0 + s.y) / 4.0,
    ]
}

/// The exact working surface of a member's reference tooth (tooth 0 of the deviation
/// index), and the rotation about the member axis ($z$ of its frame) that carries it
/// onto each meshed tooth.
pub(crate) struct ToothSurfaces<S: ParametricSurface> {
    pub(crate) base: S,
    member: Member,
    pub(crate) angle: HashMap<i32, f64>,
}

impl<S: ParametricSurface> ToothSurfaces<S> {
    fn new(
        base: S,
        member: Member,
        mesh: &MemberMesh,
        side: Side,
    ) -> Result<Self, LoadedContactError> {
        let mut angle = HashMap::new();
        for p in &mesh.profile_nodes {
            if p.side != side || p.region != Region::Flank || angle.contains_key(&p.tooth) {
                continue;
            }
            let s = base.subs(p.u, p.t)?;
            let a = p.new_point.y.atan2(p.new_point.x) - s.y.atan2(s.x);
            let miss = (Rotation3::from_axis_angle(&Vector3::z_axis(), a) * s - p.new_point).norm();
            if miss > 1e-6 {
                return Err(LoadedContactError::InvalidOption {
                    field: "mesh",
                    reason: format!(
                        "{} tooth {} is not the reference surface turned about the axis (miss {miss:e} mm)",
                        mesh.member_name(),
                        p.tooth
                    ),
                });
            }
            angle.insert(p.tooth, a);
        }
        Ok(Self {
            base,
            member,
            angle,
        })
    }

    pub(crate) fn rotation(&self, tooth: i32) -> Rotation3<f64> {
        Rotation3::from_axis_angle(
            &Vector3::z_axis(),
            self.angle.get(&tooth).copied().unwrap_or(0.0),
        )
    }

    pub(crate) fn surface<'s>(
        &'s self,
        deviation: &'s dyn FlankDeviation,
        flank: i32,
        side: Side,
    ) -> DeviatedSurface<'s> {
        DeviatedSurface {
            base: &self.base,
            deviation,
            member: self.member,
            tooth: flank,
            side,
        }
    }
}

/// Everything about the two meshes and the flank surfaces that does not change with
/// the mesh position.
pub struct ContactGeometry<'a> {
    pub pinion: &'a MemberMesh,
    pub face_gear: &'a MemberMesh,
    pub pinion_flanks: FlankSet,
    pub face_gear_flanks: FlankSet,
    pub side: Side,
    /// Gauss points per face edge (with [`ContactSampling::Gauss`]).
    pub points_per_edge: usize,
    /// How the pinion faces are sampled.
    pub sampling: ContactSampling,
    deviation: &'a dyn FlankDeviation,
    /// The BVH of the face-gear flank faces, when [`FaceSearch::Bvh`] is chosen.
    bvh: Option<FlankBvh>,
    pub(crate) pinion_surfaces: ToothSurfaces<ExtrudedSurface<InvoluteCurve>>,
    pub(crate) face_gear_surfaces: ToothSurfaces<FaceGearSurface>,
    grid: HashMap<[i64; 3], Vec<usize>>,
    cell: f64,
}

/// Gauss-Legendre abscissae and weights on $[-1, 1]$ for 1 to 4 points.
pub(crate) fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    match n {
        1 => vec![(0.0, 2.0)],
        2 => {
            let a = 1.0 / 3f64.sqrt();
            vec![(-a, 1.0), (a, 1.0)]
        }
        3 => {
            let a = 0.6f64.sqrt();
            vec![(-a, 5.0 / 9.0), (0.0, 8.0 / 9.0), (a, 5.0 / 9.0)]
        }
        _ => {
            let r = (6.0 / 5.0f64).sqrt() * 2.0;
            let (a, b) = (((3.0 - r) / 7.0f64).sqrt(), ((3.0 + r) / 7.0f64).sqrt());
            let wa = (18.0 + 30f64.sqrt()) / 36.0;
            let wb = (18.0 - 30f64.sqrt()) / 36.0;
            vec![(-b, wb), (-a, wa), (a, wa), (b, wb)]
        }
    }
}

/// Newton for the point of `surface` closest to `q` from `start`: its parameters and
/// derivatives; `None` when it leaves the surface or does not settle.
pub(crate) fn project_on_surface(
    surface: &dyn ParametricSurface,
    q: &Point3<f64>,
    start: Vector2<f64>,
) -> Option<(Vector2<f64>, crate::geometry::surface::SurfaceDerivatives)> {
    let mut uv = start;
    for _ in 0..30 {
        let d = surface.derivatives(uv.x, uv.y).ok()?;
        let r = d.point - q;
        let g = Vector2::new(r.dot(&d.r_u), r.dot(&d.r_v));
        let j = Matrix2::new(
            d.r_u.dot(&d.r_u) + r.dot(&d.r_uu),
            d.r_u.dot(&d.r_v) + r.dot(&d.r_uv),
            d.r_u.dot(&d.r_v) + r.dot(&d.r_uv),
            d.r_v.dot(&d.r_v) + r.dot(&d.r_vv),
        );
        let step = j.try_inverse()? * g;
        uv -= step;
        if step.norm() < 1e-12 * (1.0 + uv.norm()) {
            return surface.derivatives(uv.x, uv.y).ok().map(|d| (uv, d));
        }
    }
    None
}

impl<'a> ContactGeometry<'a> {
    /// The flank sets, exact surfaces and the face-gear search grid of two meshes of
    /// `drive` whose flanks deviate by `deviation` (the deviation the meshes were built
    /// with); `points_per_edge` (1 to 4) Gauss points per pinion face edge.
    pub fn new(
        drive: &FaceGearDrive,
        pinion: &'a MemberMesh,
        face_gear: &'a MemberMesh,
        side: Side,
        deviation: &'a dyn FlankDeviation,
        points_per_edge: usize,
    ) -> Result<Self, LoadedContactError> {
        if !(1..=4).contains(&points_per_edge) {
            return Err(LoadedContactError::InvalidOption {
                field: "points_per_edge",
                reason: format!("need 1 to 4 Gauss points per face edge, got {points_per_edge}"),
            });
        }
        let pinion_flanks = FlankSet::new(pinion, side);
        let face_gear_flanks = FlankSet::new(face_gear, side);
        if pinion_flanks.faces.is_empty() || face_gear_flanks.faces.is_empty() {
            return Err(LoadedContactError::InvalidOption {
                field: "mesh",
                reason: "a member mesh has no working-flank faces".into(),
            });
        }
        let pinion_surfaces = ToothSurfaces::new(
            drive.pinion_involute_surface(side),
            Member::Pinion,
            pinion,
            side,
        )?;
        let face_gear_surfaces = ToothSurfaces::new(
            drive.face_gear_involute(side),
            Member::FaceGear,
            face_gear,
            side,
        )?;
        let cell = face_gear_flanks.max_edge.max(1e-3);
        let mut grid: HashMap<[i64; 3], Vec<usize>> = HashMap::new();
        for (i, n) in face_gear_flanks.nodes.iter().enumerate() {
            grid.entry(cell_of(&face_gear.nodes[n.node], cell))
                .or_default()
                .push(i);
        }
        Ok(Self {
            pinion,
            face_gear,
            pinion_flanks,
            face_gear_flanks,
            side,
            points_per_edge,
            sampling: ContactSampling::default(),
            deviation,
            bvh: None,
            pinion_surfaces,
            face_gear_surfaces,
            grid,
            cell,
        })
    }

    /// The nearest face-gear flank node (index into the flank set) within the 27 cells
    /// around `p` (S2).
    fn nearest_face_gear_node(&self, p: &Point3<f64>) -> Option<usize> {
        let c = cell_of(p, self.cell);
        let mut best: Option<(f64, usize)> = None;
        for dx in -1..=1 {
            for dy in -1..=1 {
                for dz in -1..=1 {
                    let Some(v) = self.grid.get(&[c[0] + dx, c[1] + dy, c[2] + dz]) else {
                        continue;
                    };
                    for &i in v {
                        let d = (self.face_gear.nodes[self.face_gear_flanks.nodes[i].node] - p)
                            .norm_squared();
                        if best.is_none_or(|(b, j)| d < b || (d == b && i < j)) {
                            best = Some((d, i));
                        }
                    }
                }
            }
        }
        best.map(|b| b.1)
    }

    /// Chooses how the face opposite a candidate point is found
    /// ([`super::proximity`]); the BVH is built here when chosen.
    pub fn set_face_search(&mut self, search: FaceSearch) -> Result<(), LoadedContactError> {
        self.bvh = match search {
            FaceSearch::HashGrid => None,
            FaceSearch::Bvh => Some(FlankBvh::new(
                &self.face_gear_flanks,
                &self.face_gear.nodes,
                self.cell,
            )?),
        };
        Ok(())
    }

    /// The search chosen by [`Self::set_face_search`].
    pub fn face_search(&self) -> FaceSearch {
        match self.bvh {
            None => FaceSearch::HashGrid,
            Some(_) => FaceSearch::Bvh,
        }
    }

    /// The face-gear face opposite `p2` (S2): face index, $(\xi, \eta)$ and the point.
    /// The faces tried are those around the nearest flank node (the grid) or around
    /// the nodes of the face the BVH names ([`super::proximity`]).
    pub(crate) fn opposing_face(
        &self,
        p2: &Point3<f64>,
    ) -> Option<(usize, Vector2<f64>, Point3<f64>)> {
        let fs = &self.face_gear_flanks;
        match &self.bvh {
            None => {
                let near = self.nearest_face_gear_node(p2)?;
                // A flank node on no all-flank face (the flank's edge next to the
                // fillet) has no face to offer.
                let faces = fs.node_faces.get(&fs.nodes[near].node)?;
                self.closest_face(faces.iter().copied(), p2)
            }
            Some(bvh) => {
                let face = bvh.nearest_face(p2)?;
                let mut faces: Vec<usize> = fs.faces[face]
                    .iter()
                    .flat_map(|n| fs.node_faces[n].iter().copied())
                    .collect();
                faces.sort_unstable();
                faces.dedup();
                self.closest_face(faces.into_iter(), p2)
            }
        }
    }

    /// Of `faces`, the one whose bilinear surface holds the point closest to `p2`
    /// within the face: face index, $(\xi, \eta)$ and the point.
    fn closest_face(
        &self,
        faces: impl Iterator<Item = usize>,
        p2: &Point3<f64>,
    ) -> Option<(usize, Vector2<f64>, Point3<f64>)> {
        let mut best: Option<(f64, usize, Vector2<f64>, Point3<f64>)> = None;
        for f in faces {
            let x = self.face_gear_flanks.faces[f].map(|n| self.face_gear.nodes[n]);
            let Some((s, pt)) = bilinear_closest(&x, p2) else {
                continue;
            };
            if s.amax() > 1.0 + 1e-9 {
                continue;
            }
            let d = (pt - p2).norm();
            if best.is_none_or(|b| d < b.0) {
                best = Some((d, f, s, pt));
            }
        }
        best.map(|b| (b.1, b.2, b.3))
    }

    /// The candidate point at Gauss point $(\xi, \eta)$ (weight `w`) of pinion flank face
    /// `face`, or `None` when it does not lie over a face-gear flank face.
    #[allow(clippy::too_many_arguments)]
    fn point(
        &self,
        placement: &MeshPlacement,
        phi1: f64,
        phi2: f64,
        pinion_axis: (Point3<f64>, Vector3<f64>),
        face: usize,
        xi: Vector2<f64>,
        w: f64,
    ) -> Option<ContactPoint> {
        let pf = &self.pinion_flanks;
        let quad = pf.faces[face];
        let x = quad.map(|n| self.pinion.nodes[n]);
        let (p_mesh, dx, de) = point_and_tangents(&x, &xi);
        let pw = bilinear_weights(&xi);
        let pn = quad.map(|n| &pf.nodes[pf.index[&n]]);
        // Exact pinion point at the interpolated surface parameters.
        let uv = Vector2::new(
            (0..4).map(|a| pw[a] * pn[a].u).sum(),
            (0..4).map(|a| pw[a] * pn[a].t).sum(),
        );
        let tooth = pf.face_tooth[face];
        let ps = self
            .pinion_surfaces
            .surface(self.deviation, pn[0].flank, self.side);
        let p_exact = self.pinion_surfaces.rotation(tooth) * ps.subs(uv.x, uv.y).ok()?;
        let to_s2 = |p: &Point3<f64>| {
            placement.fixed_to_face_gear(&placement.pinion_to_fixed(p, phi1), phi2)
        };
        let (q_mesh, q_exact) = (to_s2(&p_mesh), to_s2(&p_exact));
        let (f, s, pt) = self.opposing_face(&q_mesh)?;
        let gf = &self.face_gear_flanks;
        let fquad = gf.faces[f];
        let fw = bilinear_weights(&s);
        let fnodes = fquad.map(|n| &gf.nodes[gf.index[&n]]);
        // Faceted normal, out of the face gear (against the nodes' inward normals).
        let y = fquad.map(|n| self.face_gear.nodes[n]);
        let mut n_face = (y[2] - y[0]).cross(&(y[3] - y[1])).normalize();
        let inward: Vector3<f64> = fnodes.iter().map(|n| n.inward).sum();
        if n_face.dot(&inward) > 0.0 {
            n_face = -n_face;
        }
        let gap_mesh = (q_mesh - pt).dot(&n_face);
        // Exact face-gear surface: back onto the reference tooth.
        let fg_tooth = gf.face_tooth[f];
        let rot = self.face_gear_surfaces.rotation(fg_tooth);
        let q = rot.inverse() * q_exact;
        let surface = self
            .face_gear_surfaces
            .surface(self.deviation, fnodes[0].flank, self.side);
        let start = Vector2::new(
            (0..4).map(|a| fw[a] * fnodes[a].u).sum(),
            (0..4).map(|a| fw[a] * fnodes[a].t).sum(),
        );
        let (_, d) = project_on_surface(&surface, &q, start)?;
        let gap_exact = (q - d.point).dot(&d.normal);
        let normal = placement.face_gear_rotation(phi2).0 * (rot * d.normal);
        let p_f = placement.pinion_to_fixed(&p_exact, phi1);
        let (o1, a1) = pinion_axis;
        Some(ContactPoint {
            pinion_nodes: quad,
            pinion_weights: pw,
            pinion_flank: pn[0].flank,
            face_gear_tooth: fg_tooth,
            face_gear_nodes: fquad,
            face_gear_weights: fw,
            gap_exact,
            gap_mesh,
            lever: -(a1.cross(&(p_f - o1))).dot(&normal),
            area: w * dx.cross(&de).norm(),
            point: p_f,
            normal,
        })
    }

    /// The face-gear flank faces near the placed pinion face with corners `slave` (S2):
    /// those with a node in the grid cells around it and their centre within one face
    /// edge of its centre along their normal, as corners and unit normals out of the
    /// face gear.
    fn faces_near(&self, slave: &[Point3<f64>; 4]) -> Vec<([Point3<f64>; 4], Vector3<f64>)> {
        let lo = slave.iter().fold([i64::MAX; 3], |m, p| {
            let c = cell_of(p, self.cell);
            [m[0].min(c[0]), m[1].min(c[1]), m[2].min(c[2])]
        });
        let hi = slave.iter().fold([i64::MIN; 3], |m, p| {
            let c = cell_of(p, self.cell);
            [m[0].max(c[0]), m[1].max(c[1]), m[2].max(c[2])]
        });
        let fs = &self.face_gear_flanks;
        let mut faces = std::collections::BTreeSet::new();
        for i in lo[0] - 1..=hi[0] + 1 {
            for j in lo[1] - 1..=hi[1] + 1 {
                for k in lo[2] - 1..=hi[2] + 1 {
                    for &n in self.grid.get(&[i, j, k]).into_iter().flatten() {
                        if let Some(f) = fs.node_faces.get(&fs.nodes[n].node) {
                            faces.extend(f.iter().copied());
                        }
                    }
                }
            }
        }
        let centre = slave.iter().map(|p| p.coords).sum::<Vector3<f64>>() / 4.0;
        faces
            .into_iter()
            .filter_map(|f| {
                let quad = fs.faces[f];
                let y = quad.map(|n| self.face_gear.nodes[n]);
                let mut normal = (y[2] - y[0]).cross(&(y[3] - y[1])).normalize();
                let inward: Vector3<f64> = quad.iter().map(|n| fs.nodes[fs.index[n]].inward).sum();
                if normal.dot(&inward) > 0.0 {
                    normal = -normal;
                }
                let mid = y.iter().map(|p| p.coords).sum::<Vector3<f64>>() / 4.0;
                ((centre - mid).dot(&normal).abs() < self.cell).then_some((y, normal))
            })
            .collect()
    }

    /// CalculiX's integration points $(\xi, \eta)$ and reference weights of pinion face
    /// `face` at $(\phi_1, \phi_2)$ ([`super::face_intersections`]).
    fn intersection_points(
        &self,
        placement: &MeshPlacement,
        phi1: f64,
        phi2: f64,
        face: usize,
    ) -> Vec<(Vector2<f64>, f64)> {
        let pf = &self.pinion_flanks;
        let quad = pf.faces[face];
        let to_s2 = |p: &Point3<f64>| {
            placement.fixed_to_face_gear(&placement.pinion_to_fixed(p, phi1), phi2)
        };
        let slave = quad.map(|n| to_s2(&self.pinion.nodes[n]));
        // Out of the pinion's material, toward the face gear.
        let c = self.pinion.nodes[quad[0]];
        let out: Vector3<f64> = -quad
            .iter()
            .map(|n| pf.nodes[pf.index[n]].inward)
            .sum::<Vector3<f64>>();
        let toward = to_s2(&(c + out)) - to_s2(&c);
        super::face_intersections::slave_face_points(&slave, &toward, &self.faces_near(&slave))
    }

    /// The candidate points at $(\phi_1, \phi_2)$ (position `position`, for messages):
    /// every pinion flank Gauss point facing a face-gear flank with
    /// $g - \theta_0 h <$ `cutoff`, and $\theta_0$. The pinion axis sense is the one
    /// that makes the levers positive.
    pub fn candidates(
        &self,
        placement: &MeshPlacement,
        phi1: f64,
        phi2: f64,
        geometry: GapGeometry,
        cutoff: f64,
        position: usize,
    ) -> Result<(Vec<ContactPoint>, f64), LoadedContactError> {
        let o1 = placement.pinion_to_fixed(&self.pinion.axis_point, phi1);
        let a1 = placement.pinion_rotation(phi1) * self.pinion.axis;
        let all: Vec<Option<ContactPoint>> = match self.sampling {
            ContactSampling::Gauss => {
                let gauss = gauss_legendre(self.points_per_edge);
                let per_face = gauss.len() * gauss.len();
                (0..self.pinion_flanks.faces.len() * per_face)
                    .into_par_iter()
                    .map(|k| {
                        let (face, g) = (k / per_face, k % per_face);
                        let ((a, wa), (b, wb)) = (gauss[g / gauss.len()], gauss[g % gauss.len()]);
                        self.point(
                            placement,
                            phi1,
                            phi2,
                            (o1, a1),
                            face,
                            Vector2::new(a, b),
                            wa * wb,
                        )
                    })
                    .collect()
            }
            ContactSampling::FaceIntersections => (0..self.pinion_flanks.faces.len())
                .into_par_iter()
                .flat_map_iter(|face| {
                    self.intersection_points(placement, phi1, phi2, face)
                        .into_iter()
                        .map(move |(xi, w)| {
                            self.point(placement, phi1, phi2, (o1, a1), face, xi, w)
                        })
                })
                .collect(),
        };
        let mut pts: Vec<ContactPoint> = all.into_iter().flatten().collect();
        // Keep only the points that face the face gear closely (one face edge).
        pts.retain(|p| p.gap(geometry).abs() < self.cell);
        let lever_sum: f64 = pts.iter().map(|p| p.lever).sum();
        if lever_sum < 0.0 {
            for p in &mut pts {
                p.lever = -p.lever;
            }
        }
        pts.retain(|p| p.lever > 0.0);
        let theta0 = pts
            .iter()
            .map(|p| p.gap(geometry) / p.lever)
            .fold(f64::INFINITY, f64::min);
        if !theta0.is_finite() {
            return Err(LoadedContactError::NoCandidates { position });
        }
        pts.retain(|p| p.gap(geometry) - theta0 * p.lever < cutoff);
        Ok((pts, theta0))
    }
}

fn cell_of(p: &Point3<f64>, cell: f64) -> [i64; 3] {
    [
        (p.x / cell).floor() as i64,
        (p.y / cell).floor() as i64,
        (p.z / cell).floor() as i64,
    ]
}

/// Most candidate points of one position: their dense influence matrix (8 bytes per
/// entry) stays within 8.6 GB.
pub const MAX_CONTACT_POINTS: usize = 32_768;

/// Refuses more than [`MAX_CONTACT_POINTS`] candidate points at `position`.
pub fn check_contact_points(position: usize, points: usize) -> Result<(), LoadedContactError> {
    if points > MAX_CONTACT_POINTS {
        return Err(LoadedContactError::TooManyContactPoints {
            position,
            points,
            limit: MAX_CONTACT_POINTS,
            matrix_gb: 8.0 * (points as f64).powi(2) / 1e9,
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 0.01 mm x 2 mm plane face 300 mm from the origin, tilted out of the axes, and a
    /// point 0.02 mm off it: the closest point is the projection, $\xi = 0.3$,
    /// $\eta = -0.7$ in closed form. The former step bound (1e-13 in $\xi$) was below
    /// the round-off of $\xi$ on this face (about 1e-11).
    #[test]
    fn closest_point_on_a_thin_face_far_from_the_origin() {
        let rot = Rotation3::from_euler_angles(0.3, -0.7, 1.1);
        let (a, b) = (rot * Vector3::x() * 0.005, rot * Vector3::y() * 1.0);
        let n = rot * Vector3::z();
        let c = Point3::<f64>::new(240.0, 150.0, 96.0);
        assert!((c.coords.norm() - 299.0).abs() < 1.0);
        let x = [c - a - b, c + a - b, c + a + b, c - a + b];
        let (xi, eta) = (0.3, -0.7);
        let exact = c + a * xi + b * eta;
        for off in [0.0, 0.02, -0.5] {
            let p = exact + n * off;
            let (s, q) = bilinear_closest(&x, &p).expect("settles");
            assert!((s.x - xi).abs() < 1e-8, "xi {} (off {off})", s.x);
            assert!((s.y - eta).abs() < 1e-10, "eta {} (off {off})", s.y);
            assert!((q - exact).norm() < 1e-10, "miss {:e}", (q - exact).norm());
        }
    }

    #[test]
    fn bilinear_projection_of_a_warped_face() {
        let x = [
            Point3::new(0.0, 0.0, 0.0),
            Point3::new(2.0, 0.0, 0.1),
            Point3::new(2.0, 1.0, -0.1),
            Point3::new(0.0, 1.0, 0.05),
        ];
        // A point on the face (xi, eta) = (0.3, -0.4), lifted off it along the normal.
        let s0 = Vector2::new(0.3, -0.4);
        let w = bilinear_weights(&s0);
        let on: Vector3<f64> = (0..4).map(|k| x[k].coords * w[k]).sum();
        let (s, pt) = bilinear_closest(&x, &Point3::from(on)).unwrap();
        assert!((s - s0).norm() < 1e-12 && (pt.coords - on).norm() < 1e-12);
        assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-15);
    }
}
