//! Stress recovery: stresses at the Gauss points from the nodal displacements, nodal
//! stresses by extrapolation and averaging, principal stresses and von Mises.
//!
//! **Gauss points.** With the element's strain-displacement matrix $B$ (the same as the
//! stiffness, [`super::hex8::b_matrix`] or the 20-node gradients of [`super::hex20`]) and
//! the elasticity matrix $D$ ([`super::material`]), $\sigma_g = D\,B(\xi_g)\,u_e$. For
//! C3D8I the condensed internal dofs are recovered first,
//! $\alpha = -K_{aa}^{-1} K_{au} u_e$ (the second row of the element equations
//! $\begin{pmatrix}K_{uu} & K_{ua}\\ K_{au} & K_{aa}\end{pmatrix}
//! \begin{pmatrix}u\\ \alpha\end{pmatrix} = \begin{pmatrix}f\\ 0\end{pmatrix}$, see
//! [`super::hex8i`]), and $\sigma_g = D\,(B_g u_e + G_g \alpha)$ (Wilson et al. 1973;
//! Zienkiewicz & Taylor, *The Finite Element Method*, vol. 1, sec. on incompatible
//! modes). Stress components in Voigt order xx, yy, zz, xy, yz, zx (tensor shear
//! stresses, the values of ccx's `S`; its `.dat` prints them as xx, yy, zz, xy, xz, yz),
//! MPa.
//!
//! **Nodal values.** The stresses at the 2x2x2 Gauss points $\xi_g = c_g/\sqrt3$
//! ($c_g$ the corners, [`super::hex8::gauss_points`] order) are interpolated by the
//! trilinear field through them and evaluated at the corners: with
//! $M_{gi} = N_i(\xi_g)$ the Gauss shape matrix, the nodal values are
//! $\sigma_i = \sum_g (M^{-1})_{ig}\,\sigma_g$, and in closed form
//! $(M^{-1})_{ig} = \tfrac18 \prod_{c=1}^{3} (1 + \sqrt3\, c_{i,c}\, c_{g,c})$
//! (the trilinear functions of the Gauss-point cube at $\sqrt3\,c_i$; diagonal
//! $(1+\sqrt3)^3/8$; its 2-D analogue is $1+\sqrt3/2$). Cook, Malkus, Plesha & Witt,
//! *Concepts and Applications of Finite Element Analysis*, 4th ed., ch. 6 (stress
//! calculation in isoparametric elements, extrapolation from the Gauss points); Dhondt,
//! *The Finite Element Method for Three-Dimensional Thermomechanical Applications*,
//! sec. 2.4 (trilinear extrapolation, then the mean over the elements of a node).
//! For the 20-node element the stresses are evaluated at the same 2x2x2 points (its
//! reduced-integration points, the Barlow points of the quadratic element, whatever the
//! integration rule of the stiffness), extrapolated trilinearly to the 8 corners, and
//! each mid-edge node takes the mean of its two corners.
//! The element values at a node are then averaged **unweighted** over the elements of
//! one body that contain the node (Zienkiewicz & Taylor vol. 1, the chapter on error
//! estimates and recovery, for this simplest recovery and the superconvergent patch
//! recovery that improves on it); nodes of
//! different bodies are never averaged together because each body is recovered alone.
//!
//! **Invariants.** The principal stresses are the eigenvalues of the symmetric tensor
//! $\sigma_{ij}$ (nalgebra `SymmetricEigen`), sorted $\sigma_1 \ge \sigma_2 \ge \sigma_3$;
//! von Mises
//! $\sigma_v = \sqrt{\tfrac12[(\sigma_{xx}-\sigma_{yy})^2 + (\sigma_{yy}-\sigma_{zz})^2
//! + (\sigma_{zz}-\sigma_{xx})^2] + 3(\tau_{xy}^2+\tau_{yz}^2+\tau_{zx}^2)}$.

use nalgebra::{Matrix3, Matrix6, Point3, SMatrix, SVector, SymmetricEigen, Vector3, Vector6};
use rayon::prelude::*;

use super::hex8;
use super::hex8i::{self, ModeScaling};
use super::hex20::{self, Integration};
use super::{ElementKind, FeError, IsotropicElastic};
use crate::element::CORNERS;

/// A stress in Voigt order xx, yy, zz, xy, yz, zx (tensor shear components), MPa.
pub type Stress = Vector6<f64>;

/// Element stresses extrapolated to each node, averaged over the elements containing it.
#[derive(Debug, Clone, PartialEq)]
pub struct NodalStresses {
    /// Averaged stress at each mesh node (zero where no element uses the node).
    pub stress: Vec<Stress>,
    /// Number of elements averaged at each node.
    pub elements: Vec<usize>,
}

/// Principal stresses $\sigma_1 \ge \sigma_2 \ge \sigma_3$ (MPa) and unit directions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Principal {
    pub values: [f64; 3],
    pub directions: [Vector3<f64>; 3],
}

/// The symmetric 3 x 3 tensor of a Voigt stress.
pub fn tensor(s: &Stress) -> Matrix3<f64> {
    Matrix3::new(s[0], s[3], s[5], s[3], s[1], s[4], s[5], s[4], s[2])
}

/// Principal stresses and directions, sorted in decreasing order.
pub fn principal(s: &Stress) -> Principal {
    let eig = SymmetricEigen::new(tensor(s));
    let mut order = [0, 1, 2];
    order.sort_by(|&a, &b| eig.eigenvalues[b].total_cmp(&eig.eigenvalues[a]));
    Principal {
        values: order.map(|k| eig.eigenvalues[k]),
        directions: order.map(|k| eig.eigenvectors.column(k).into_owned()),
    }
}

/// The von Mises equivalent stress (MPa).
pub fn von_mises(s: &Stress) -> f64 {
    let normal = (s[0] - s[1]).powi(2) + (s[1] - s[2]).powi(2) + (s[2] - s[0]).powi(2);
    let shear = s[3] * s[3] + s[4] * s[4] + s[5] * s[5];
    (0.5 * normal + 3.0 * shear).sqrt()
}

/// Stacks 8 or 20 nodal displacement vectors node by node.
fn stacked<const M: usize, const N: usize>(u: &[Vector3<f64>; N]) -> SVector<f64, M> {
    SVector::from_fn(|i, _| u[i / 3][i % 3])
}

/// Stresses at the 8 Gauss points ([`hex8::gauss_points`] order) of a hexahedron with
/// corners `x` and corner displacements `u` (mm); `element` names it in errors.
pub fn hex8_gauss_stresses(
    kind: ElementKind,
    x: &[Point3<f64>; 8],
    u: &[Vector3<f64>; 8],
    d: &Matrix6<f64>,
    element: usize,
) -> Result<[Stress; 8], FeError> {
    let ue: SVector<f64, 24> = stacked(u);
    let scaling = match kind {
        ElementKind::C3D8 => return compatible_stresses(x, &ue, d, element),
        ElementKind::C3D8I => ModeScaling::PatchTest,
        ElementKind::C3D8ICalculix => ModeScaling::Calculix,
    };
    let m = hex8i::recovery_blocks(x, d, element, scaling)?;
    Ok(stresses_of(&m, &ue, d))
}

/// $D (B_g u + G_g \alpha)$ at the Gauss points, $\alpha$ the condensed modes of `ue`.
fn stresses_of(m: &hex8i::ModeBlocks, ue: &SVector<f64, 24>, d: &Matrix6<f64>) -> [Stress; 8] {
    let alpha = m.modes(ue);
    std::array::from_fn(|g| d * (m.b[g] * ue + m.g[g] * alpha))
}

/// [`hex8_gauss_stresses`] of several displacement fields of one element, its blocks
/// computed once.
fn hex8_gauss_stresses_of_fields(
    kind: ElementKind,
    x: &[Point3<f64>; 8],
    fields: &[[Vector3<f64>; 8]],
    d: &Matrix6<f64>,
    element: usize,
) -> Result<Vec<[Stress; 8]>, FeError> {
    let scaling = match kind {
        ElementKind::C3D8 => {
            return fields
                .iter()
                .map(|u| compatible_stresses(x, &stacked(u), d, element))
                .collect();
        }
        ElementKind::C3D8I => ModeScaling::PatchTest,
        ElementKind::C3D8ICalculix => ModeScaling::Calculix,
    };
    let m = hex8i::recovery_blocks(x, d, element, scaling)?;
    Ok(fields
        .iter()
        .map(|u| stresses_of(&m, &stacked(u), d))
        .collect())
}

/// $D B_g u$ at the 2x2x2 points of the trilinear element.
fn compatible_stresses(
    x: &[Point3<f64>; 8],
    ue: &SVector<f64, 24>,
    d: &Matrix6<f64>,
    element: usize,
) -> Result<[Stress; 8], FeError> {
    let mut out = [Stress::zeros(); 8];
    for (g, xi) in hex8::gauss_points().into_iter().enumerate() {
        let (b, _) = hex8::b_matrix(x, xi, element, g)?;
        out[g] = d * b * ue;
    }
    Ok(out)
}

/// The stress $D B(\xi) u$ of a 20-node element at natural point `xi`; a non-positive
/// det J is reported as Gauss point `point` of `element`.
pub fn hex20_stress_at(
    x: &[Point3<f64>; 20],
    u: &[Vector3<f64>; 20],
    d: &Matrix6<f64>,
    xi: [f64; 3],
    element: usize,
    point: usize,
) -> Result<Stress, FeError> {
    let (b, _) = hex20::b_matrix(x, xi, element, point)?;
    let ue: SVector<f64, 60> = stacked(u);
    Ok(d * b * ue)
}

/// The natural coordinates of the integration points of `rule`, numbered as in
/// [`hex20::stiffness`] (first coordinate slowest): 8 for C3D20R, 27 for C3D20.
pub fn hex20_gauss_points(rule: Integration) -> Vec<[f64; 3]> {
    let pts = hex20::gauss(rule);
    let mut out = Vec::with_capacity(pts.len().pow(3));
    for &(a, _) in &pts {
        for &(b, _) in &pts {
            for &(c, _) in &pts {
                out.push([a, b, c]);
            }
        }
    }
    out
}

/// Stresses at the integration points of `rule` ([`hex20_gauss_points`] order).
pub fn hex20_gauss_stresses(
    rule: Integration,
    x: &[Point3<f64>; 20],
    u: &[Vector3<f64>; 20],
    d: &Matrix6<f64>,
    element: usize,
) -> Result<Vec<Stress>, FeError> {
    hex20_gauss_points(rule)
        .into_iter()
        .enumerate()
        .map(|(p, xi)| hex20_stress_at(x, u, d, xi, element, p))
        .collect()
}

/// The extrapolation matrix $E = M^{-1}$ from the 2x2x2 Gauss points to the corners
/// (closed form, see the module doc): `nodal[i] = sum_g E[(i, g)] gauss[g]`.
pub fn extrapolation_matrix() -> SMatrix<f64, 8, 8> {
    let s = 3f64.sqrt();
    SMatrix::from_fn(|i, g| {
        (0..3)
            .map(|c| 1.0 + s * CORNERS[i][c] * CORNERS[g][c])
            .product::<f64>()
            / 8.0
    })
}

/// Corner values from the 8 Gauss-point values ([`hex8::gauss_points`] order).
pub fn extrapolate_to_corners(gauss: &[Stress; 8]) -> [Stress; 8] {
    let e = extrapolation_matrix();
    std::array::from_fn(|i| (0..8).map(|g| gauss[g] * e[(i, g)]).sum())
}

/// The two corners of each mid-edge node 9-20 of the 20-node element (0-based).
pub fn hex20_edge_corners() -> [[usize; 2]; 12] {
    let nodes = hex20::node_coordinates();
    std::array::from_fn(|k| {
        let p = nodes[8 + k];
        let mut ends = (0..8).filter(|&a| (0..3).all(|c| p[c] == 0.0 || CORNERS[a][c] == p[c]));
        [ends.next().unwrap_or(0), ends.next().unwrap_or(0)]
    })
}

/// The 20 nodal values of a 20-node element from its stresses at the 2x2x2 points:
/// corners by trilinear extrapolation, mid-edge nodes the mean of their corners.
pub fn hex20_nodal_from_gauss(gauss: &[Stress; 8]) -> [Stress; 20] {
    let corners = extrapolate_to_corners(gauss);
    let edges = hex20_edge_corners();
    std::array::from_fn(|i| match i {
        0..8 => corners[i],
        _ => (corners[edges[i - 8][0]] + corners[edges[i - 8][1]]) * 0.5,
    })
}

/// Checks the displacement count and the element connectivity of a mesh.
fn check_mesh<const N: usize>(
    nodes: usize,
    elements: &[[usize; N]],
    displacements: usize,
) -> Result<(), FeError> {
    if displacements != nodes {
        return Err(FeError::DimensionMismatch {
            what: "nodal displacements",
            expected: nodes,
            found: displacements,
        });
    }
    match elements.iter().flatten().find(|&&n| n >= nodes) {
        Some(&node) => Err(FeError::NodeOutOfRange {
            what: "an element",
            node,
            nodes,
        }),
        None => Ok(()),
    }
}

/// Unweighted mean over the elements containing each node of the per-element nodal
/// values `per_element` (one row per element, in its connectivity order).
pub fn average_at_nodes<const N: usize>(
    nodes: usize,
    elements: &[[usize; N]],
    per_element: &[[Stress; N]],
) -> Result<NodalStresses, FeError> {
    if per_element.len() != elements.len() {
        return Err(FeError::DimensionMismatch {
            what: "element nodal stresses",
            expected: elements.len(),
            found: per_element.len(),
        });
    }
    check_mesh(nodes, elements, nodes)?;
    let mut stress = vec![Stress::zeros(); nodes];
    let mut count = vec![0usize; nodes];
    for (conn, values) in elements.iter().zip(per_element) {
        for (&n, s) in conn.iter().zip(values) {
            stress[n] += s;
            count[n] += 1;
        }
    }
    for (s, &c) in stress.iter_mut().zip(&count) {
        if c > 0 {
            *s /= c as f64;
        }
    }
    Ok(NodalStresses {
        stress,
        elements: count,
    })
}

/// Gauss-point stresses of every 8-node element of one body.
pub fn gauss_stresses(
    nodes: &[Point3<f64>],
    elements: &[[usize; 8]],
    displacements: &[Vector3<f64>],
    material: &IsotropicElastic,
    kind: ElementKind,
) -> Result<Vec<[Stress; 8]>, FeError> {
    check_mesh(nodes.len(), elements, displacements.len())?;
    let d = material.d_matrix();
    elements
        .par_iter()
        .enumerate()
        .map(|(e, conn)| {
            let x = conn.map(|n| nodes[n]);
            let u = conn.map(|n| displacements[n]);
            hex8_gauss_stresses(kind, &x, &u, &d, e)
        })
        .collect()
}

/// [`nodal_stresses`] of several displacement fields of one body, each element's
/// strain and mode blocks computed once for all fields (the same values as field by
/// field).
pub fn nodal_stresses_of_fields(
    nodes: &[Point3<f64>],
    elements: &[[usize; 8]],
    fields: &[Vec<Vector3<f64>>],
    material: &IsotropicElastic,
    kind: ElementKind,
) -> Result<Vec<NodalStresses>, FeError> {
    for u in fields {
        check_mesh(nodes.len(), elements, u.len())?;
    }
    let d = material.d_matrix();
    let per_element: Vec<Vec<[Stress; 8]>> = elements
        .par_iter()
        .enumerate()
        .map(|(e, conn)| {
            let x = conn.map(|n| nodes[n]);
            let u: Vec<[Vector3<f64>; 8]> = fields.iter().map(|f| conn.map(|n| f[n])).collect();
            let gauss = hex8_gauss_stresses_of_fields(kind, &x, &u, &d, e)?;
            Ok(gauss.iter().map(extrapolate_to_corners).collect())
        })
        .collect::<Result<_, FeError>>()?;
    (0..fields.len())
        .map(|k| {
            let field: Vec<[Stress; 8]> = per_element.iter().map(|e| e[k]).collect();
            average_at_nodes(nodes.len(), elements, &field)
        })
        .collect()
}

/// Nodal stresses of one body of 8-node elements: extrapolation per element, then the
/// unweighted average over the elements containing each node.
pub fn nodal_stresses(
    nodes: &[Point3<f64>],
    elements: &[[usize; 8]],
    displacements: &[Vector3<f64>],
    material: &IsotropicElastic,
    kind: ElementKind,
) -> Result<NodalStresses, FeError> {
    let gauss = gauss_stresses(nodes, elements, displacements, material, kind)?;
    let per_element: Vec<[Stress; 8]> = gauss.iter().map(extrapolate_to_corners).collect();
    average_at_nodes(nodes.len(), elements, &per_element)
}

/// Integration-point stresses of every 20-node element of one body
/// ([`hex20_gauss_points`] order).
pub fn gauss_stresses_hex20(
    nodes: &[Point3<f64>],
    elements: &[[usize; 20]],
    displacements: &[Vector3<f64>],
    material: &IsotropicElastic,
    rule: Integration,
) -> Result<Vec<Vec<Stress>>, FeError> {
    check_mesh(nodes.len(), elements, displacements.len())?;
    let d = material.d_matrix();
    elements
        .par_iter()
        .enumerate()
        .map(|(e, conn)| {
            let x = conn.map(|n| nodes[n]);
            let u = conn.map(|n| displacements[n]);
            hex20_gauss_stresses(rule, &x, &u, &d, e)
        })
        .collect()
}

/// Stresses of a 20-node element at the 2x2x2 points in [`hex8::gauss_points`] order
/// (the C3D20R integration points, numbered as the corners they are nearest to).
pub fn hex20_corner_gauss_stresses(
    x: &[Point3<f64>; 20],
    u: &[Vector3<f64>; 20],
    d: &Matrix6<f64>,
    element: usize,
) -> Result<[Stress; 8], FeError> {
    let mut out = [Stress::zeros(); 8];
    for (g, xi) in hex8::gauss_points().into_iter().enumerate() {
        out[g] = hex20_stress_at(x, u, d, xi, element, g)?;
    }
    Ok(out)
}

/// Nodal stresses of one body of 20-node elements (C3D20 or C3D20R alike): the 2x2x2
/// point stresses extrapolated by [`hex20_nodal_from_gauss`], then averaged.
pub fn nodal_stresses_hex20(
    nodes: &[Point3<f64>],
    elements: &[[usize; 20]],
    displacements: &[Vector3<f64>],
    material: &IsotropicElastic,
) -> Result<NodalStresses, FeError> {
    check_mesh(nodes.len(), elements, displacements.len())?;
    let d = material.d_matrix();
    let per_element = elements
        .par_iter()
        .enumerate()
        .map(|(e, conn)| {
            let x = conn.map(|n| nodes[n]);
            let u = conn.map(|n| displacements[n]);
            hex20_corner_gauss_stresses(&x, &u, &d, e).map(|g| hex20_nodal_from_gauss(&g))
        })
        .collect::<Result<Vec<_>, _>>()?;
    average_at_nodes(nodes.len(), elements, &per_element)
}
