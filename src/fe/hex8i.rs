//! The incompatible-mode hexahedron (ccx C3D8I; Wilson, Taylor, Doherty & Ghaboussi 1973,
//! Taylor, Beresford & Wilson 1976; Simo & Rifai 1990 for the enhanced-strain view).
//!
//! The trilinear displacement of [`super::hex8`] is enriched with 9 internal modes
//! $u_a = \sum_{k=1}^{3} P_k(\xi)\,\alpha_k$, $P_1 = 1-\xi^2$, $P_2 = 1-\eta^2$,
//! $P_3 = 1-\zeta^2$, one $\alpha_k \in \mathbb R^3$ per mode (a bubble in each
//! direction per displacement component). Their strains use the centroid Jacobian
//! $J_0 = J(0,0,0)$ (Taylor, Beresford & Wilson):
//! $\nabla_x P_k = \frac{\det J_0}{\det J}\, J_0^{-\top} \nabla_\xi P_k$, so that
//! $\int_\Omega G\, d\Omega = \det J_0\, J_0^{-\top} \int_{[-1,1]^3} \nabla_\xi P_k\, d\xi = 0$
//! and a constant stress does no work on the modes: the element passes the patch test on
//! distorted meshes. With $B$ the compatible and $G$ (6 x 9) the incompatible
//! strain-displacement matrices, 2x2x2 Gauss integration gives
//! $K_{uu} = \int B^\top D B$, $K_{ua} = \int B^\top D G$, $K_{aa} = \int G^\top D G$,
//! and the modes are condensed statically (they carry no external load):
//! $K = K_{uu} - K_{ua} K_{aa}^{-1} K_{au}$ (24 x 24).

use nalgebra::{Cholesky, Const, Matrix6, Point3, SMatrix, SVector, Vector3};

use super::hex8::{b_matrix, gauss_points, jacobian, put_gradient, shape_gradients, symmetrize};
use super::{ElementStiffness, FeError};

/// How the incompatible-mode gradients are scaled at a Gauss point.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModeScaling {
    /// $\det J_0/\det J$ (Taylor, Beresford & Wilson): passes the patch test on any
    /// hexahedron.
    PatchTest,
    /// No factor: CalculiX 2.20's C3D8I (`shape8hu.f` uses $J_0^{-1}$ alone). Identical
    /// to [`ModeScaling::PatchTest`] on parallelepipeds; on curved gear meshes it is
    /// 0.3-2 % stiffer, and it is the element a ccx deck naming C3D8I solves.
    Calculix,
}

/// The C3D8I stiffness (24 x 24) of the hexahedron with corners `x` (C3D8 order),
/// with the Taylor-Beresford-Wilson scaling (see [`stiffness_with`]).
/// A non-positive det J at the centroid is reported as Gauss point 8.
pub fn stiffness(
    x: &[Point3<f64>; 8],
    d: &Matrix6<f64>,
    element: usize,
) -> Result<ElementStiffness, FeError> {
    stiffness_with(x, d, element, ModeScaling::PatchTest)
}

/// The blocks of the incompatible-mode element before condensation: $K_{uu}$,
/// $K_{ua}$, the Cholesky factor of $K_{aa}$, and the compatible $B$ and incompatible
/// $G$ strain-displacement matrices at the 2x2x2 Gauss points (in
/// [`gauss_points`] order).
pub struct ModeBlocks {
    pub kuu: ElementStiffness,
    pub kua: SMatrix<f64, 24, 9>,
    pub kaa: Cholesky<f64, Const<9>>,
    pub b: [SMatrix<f64, 6, 24>; 8],
    pub g: [SMatrix<f64, 6, 9>; 8],
}

impl ModeBlocks {
    /// The condensed internal dofs $\alpha = -K_{aa}^{-1} K_{au} u$ of the nodal
    /// displacements `u` (24, node by node).
    pub fn modes(&self, u: &SVector<f64, 24>) -> SVector<f64, 9> {
        -self.kaa.solve(&(self.kua.transpose() * u))
    }
}

/// The C3D8I stiffness with the chosen scaling of the incompatible modes.
pub fn stiffness_with(
    x: &[Point3<f64>; 8],
    d: &Matrix6<f64>,
    element: usize,
    scaling: ModeScaling,
) -> Result<ElementStiffness, FeError> {
    let m = mode_blocks(x, d, element, scaling)?;
    let x_au = m.kaa.solve(&m.kua.transpose());
    Ok(symmetrize(m.kuu - m.kua * x_au))
}

/// The uncondensed blocks of the element (see [`ModeBlocks`]).
pub fn mode_blocks(
    x: &[Point3<f64>; 8],
    d: &Matrix6<f64>,
    element: usize,
    scaling: ModeScaling,
) -> Result<ModeBlocks, FeError> {
    blocks(x, d, element, scaling, true)
}

/// [`mode_blocks`] without $K_{uu}$ (left zero): what the stress recovery needs, the
/// mode coupling and the strain operators, at about half the cost.
pub fn recovery_blocks(
    x: &[Point3<f64>; 8],
    d: &Matrix6<f64>,
    element: usize,
    scaling: ModeScaling,
) -> Result<ModeBlocks, FeError> {
    blocks(x, d, element, scaling, false)
}

fn blocks(
    x: &[Point3<f64>; 8],
    d: &Matrix6<f64>,
    element: usize,
    scaling: ModeScaling,
    with_kuu: bool,
) -> Result<ModeBlocks, FeError> {
    let j0 = jacobian(x, &shape_gradients([0.0; 3]));
    let det0 = j0.determinant();
    if det0.is_nan() || det0 <= 0.0 {
        return Err(FeError::NonPositiveJacobian {
            element,
            point: 8,
            det: det0,
        });
    }
    let j0it = j0
        .try_inverse()
        .ok_or(FeError::NonPositiveJacobian {
            element,
            point: 8,
            det: det0,
        })?
        .transpose();
    let mut kuu = ElementStiffness::zeros();
    let mut kua = SMatrix::<f64, 24, 9>::zeros();
    let mut kaa = SMatrix::<f64, 9, 9>::zeros();
    let mut bs = [SMatrix::<f64, 6, 24>::zeros(); 8];
    let mut gs = [SMatrix::<f64, 6, 9>::zeros(); 8];
    for (p, xi) in gauss_points().into_iter().enumerate() {
        let (b, det) = b_matrix(x, xi, element, p)?;
        let mut g = SMatrix::<f64, 6, 9>::zeros();
        let scale = match scaling {
            ModeScaling::PatchTest => det0 / det,
            ModeScaling::Calculix => 1.0,
        };
        for k in 0..3 {
            let mut dp = Vector3::zeros();
            dp[k] = -2.0 * xi[k];
            put_gradient(&mut g, 3 * k, &(j0it * dp * scale));
        }
        let dg = d * g * det;
        if with_kuu {
            kuu += b.transpose() * (d * b * det);
        }
        kua += b.transpose() * dg;
        kaa += g.transpose() * dg;
        bs[p] = b;
        gs[p] = g;
    }
    let kaa = (kaa + kaa.transpose()) * 0.5;
    let kaa = kaa
        .cholesky()
        .ok_or(FeError::SingularIncompatibleModes { element })?;
    Ok(ModeBlocks {
        kuu,
        kua,
        kaa,
        b: bs,
        g: gs,
    })
}
