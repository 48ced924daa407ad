//! Modes and whirl of a rotor model.
//!
//! - Undamped, non-rotating modes: the symmetric generalized eigenproblem
//!   $K\varphi = \omega^2 M\varphi$ by the Cholesky factor $M = LL^T$:
//!   $L^{-1} K L^{-T} \psi = \omega^2 \psi$ (symmetric), $\varphi = L^{-T}\psi$, so the
//!   modes come out mass-normalized ($\varphi^T M \varphi = 1$). Frequencies in Hz,
//!   $f = \omega/2\pi$; rigid-body modes (a free torsion of the drivetrain) give
//!   $\omega \approx 0$ and are kept.
//! - Whirl at spin speed $\Omega$ (Campbell diagram): in the undamped modal
//!   coordinates $q = \Phi\eta$ (all modes kept, so the transformation is exact),
//!   $\ddot\eta + D\dot\eta + \Omega_n^2\eta = 0$ with $D = \Phi^T(C + \Omega G)\Phi$,
//!   $\Omega_n = \operatorname{diag}(\omega_i)$, and the first-order form
//!   $\dot w = A w$, $w = (\Omega_n\eta, \dot\eta)$,
//!   $A = \begin{bmatrix} 0 & \Omega_n\\ -\Omega_n & -D\end{bmatrix}$, eigenvalues
//!   $\lambda = -\zeta\omega \pm i\omega_d$ by faer's real eigendecomposition. This
//!   scaling keeps $\|A\| \sim \omega_{max}$ (the plain $z = (q, \dot q)$ form with
//!   $M^{-1}K$ has $\|A\| \sim \omega_{max}^2$ and lost five digits on the low modes of a
//!   shaft whose axial modes are three decades higher); the shape is $q = \Phi\dot\eta/\lambda$. Each eigenvalue with $\operatorname{Im}\lambda > 0$ is one
//!   whirl; its direction from the lateral orbit of the eigenvector,
//!   $s = \sum_{nodes} [\operatorname{Im}(\bar x_k y_k) - \operatorname{Im}(\bar\theta_{yk}
//!   \theta_{xk})]$: $x = \cos\omega t$, $y = \sin\omega t$ (whirl with the spin about
//!   $+z$) is $X = 1$, $Y = -i$, so $s < 0$ is forward, $s > 0$ backward (the tilts
//!   $\theta_y = x'$, $-\theta_x = y'$ whirl the same way); modes with no lateral
//!   motion (or a planar orbit) are neither.

use crate::rotor::RotorError;
use crate::rotor::beam::{NODE_DOFS, RX, RY, X, Y};
use faer::c64;
use nalgebra::DMatrix;
use std::f64::consts::TAU;

/// Mass-normalized modes.
#[derive(Debug, Clone, PartialEq)]
pub struct Modes {
    /// Natural frequencies, Hz, ascending.
    pub frequencies_hz: Vec<f64>,
    /// Mode shapes (columns), mass-normalized.
    pub shapes: DMatrix<f64>,
}

/// Solves $K\varphi = \omega^2 M\varphi$.
///
/// # Errors
/// [`RotorError::MassNotPositiveDefinite`] when $M$ is not positive definite,
/// [`RotorError::Shapes`] when the sizes differ.
///
/// # Example
/// Two equal masses m joined to the ground and to each other by springs k: the
/// closed-form frequencies $\sqrt{k/m}$ and $\sqrt{3k/m}$ (rad/s), mass-normalized
/// shapes.
/// ```
/// use facegear::rotor::modes;
/// use nalgebra::DMatrix;
/// use std::f64::consts::TAU;
///
/// let (m, k) = (2e-3, 5e4); // t, N/mm
/// let mass = DMatrix::from_row_slice(2, 2, &[m, 0.0, 0.0, m]);
/// let stiffness = DMatrix::from_row_slice(2, 2, &[2.0 * k, -k, -k, 2.0 * k]);
/// let md = modes(&mass, &stiffness)?;
/// assert!((md.frequencies_hz[0] * TAU / (k / m).sqrt() - 1.0).abs() < 1e-12);
/// assert!((md.frequencies_hz[1] * TAU / (3.0 * k / m).sqrt() - 1.0).abs() < 1e-12);
/// let phi = &md.shapes;
/// assert!(((phi.transpose() * &mass * phi) - DMatrix::identity(2, 2)).amax() < 1e-9);
/// # Ok::<(), facegear::rotor::RotorError>(())
/// ```
pub fn modes(m: &DMatrix<f64>, k: &DMatrix<f64>) -> Result<Modes, RotorError> {
    if m.shape() != k.shape() || m.nrows() != m.ncols() {
        return Err(RotorError::Shapes {
            part: "rotor modes",
            mass: m.shape(),
            damping: None,
            stiffness: k.shape(),
        });
    }
    let chol = m
        .clone()
        .cholesky()
        .ok_or(RotorError::MassNotPositiveDefinite { dofs: m.nrows() })?;
    let l = chol.l();
    let l_inv = l.clone().try_inverse().ok_or(RotorError::Singular {
        part: "rotor modes",
        matrix: "the Cholesky factor of M",
    })?;
    let a = &l_inv * k * l_inv.transpose();
    let a = (&a + a.transpose()) * 0.5;
    let n = a.nrows();
    let eig = a.symmetric_eigen();
    let mut order: Vec<usize> = (0..eig.eigenvalues.len()).collect();
    order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
    let frequencies_hz = order
        .iter()
        .map(|&i| eig.eigenvalues[i].max(0.0).sqrt() / TAU)
        .collect();
    let psi = DMatrix::from_fn(n, n, |r, c| eig.eigenvectors[(r, order[c])]);
    Ok(Modes {
        frequencies_hz,
        shapes: l_inv.transpose() * psi,
    })
}

/// Direction of a whirl, relative to $+z$, the spin of the reference shaft: a mode of a
/// counter-rotating shaft (the driven shaft of a gear pair) whirling with its own spin
/// is `Backward` here, and its frequency rises with speed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Whirl {
    /// With the spin.
    Forward,
    /// Against the spin.
    Backward,
    /// No lateral motion (axial, torsional).
    None,
}

/// One whirl mode at one speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WhirlMode {
    /// Damped natural frequency $\operatorname{Im}\lambda/2\pi$, Hz.
    pub frequency_hz: f64,
    /// Damping ratio $-\operatorname{Re}\lambda/|\lambda|$.
    pub damping_ratio: f64,
    /// Direction.
    pub whirl: Whirl,
}

/// Whirl modes at spin speed `omega` (rad/s) of the (reduced) matrices, ascending in
/// frequency; eigenvalues with $\operatorname{Im}\lambda \le 10^{-7}\max|\lambda|$
/// (rigid-body motion, overdamped modes) are left out. `node_of_dof` maps each matrix row to its global DOF (for the whirl
/// direction); `c` is the damping matrix, if any.
///
/// # Errors
/// As [`modes`], or [`RotorError::WhirlNotConverged`] when the eigensolver fails.
pub fn whirl_modes(
    m: &DMatrix<f64>,
    k: &DMatrix<f64>,
    g: &DMatrix<f64>,
    c: Option<&DMatrix<f64>>,
    omega: f64,
    global_dof: &[usize],
) -> Result<Vec<WhirlMode>, RotorError> {
    let base = modes(m, k)?;
    let n = m.nrows();
    let phi = &base.shapes;
    let omega_n: Vec<f64> = base.frequencies_hz.iter().map(|f| f * TAU).collect();
    let mut d = g * omega;
    if let Some(c) = c {
        d += c;
    }
    let dm = phi.transpose() * d * phi;
    let a = faer::Mat::<f64>::from_fn(2 * n, 2 * n, |i, j| match (i < n, j < n) {
        (true, true) => 0.0,
        (true, false) => {
            if j - n == i {
                omega_n[i]
            } else {
                0.0
            }
        }
        (false, true) => {
            if i - n == j {
                -omega_n[j]
            } else {
                0.0
            }
        }
        (false, false) => -dm[(i - n, j - n)],
    });
    let eig = a.eigen().map_err(|e| match e {
        faer::linalg::evd::EvdError::NoConvergence => RotorError::WhirlNotConverged { size: 2 * n },
    })?;
    let (u, s) = (eig.U(), eig.S().column_vector());
    let mut out = Vec::new();
    let scale = s.iter().map(|l| l.norm()).fold(0.0, f64::max);
    for col in 0..2 * n {
        let lambda: c64 = s[col];
        if lambda.im <= 1e-7 * scale.max(1.0) {
            continue;
        }
        // Orbit sense from the translations and from the tilts (theta_y = x',
        // -theta_x = y'; rad counted as mm, so translations dominate where present).
        let mut orbit = 0.0;
        let mut lateral = 0.0;
        let mut total = 0.0;
        let row_of = |dof: usize| global_dof.iter().position(|&g| g == dof);
        let eta: Vec<c64> = (0..n).map(|j| u[(n + j, col)] / lambda).collect();
        let q: Vec<c64> = (0..n)
            .map(|r| (0..n).fold(c64::new(0.0, 0.0), |acc, j| acc + eta[j] * phi[(r, j)]))
            .collect();
        for (row, &dof) in global_dof.iter().enumerate() {
            let v = q[row];
            total += v.norm_sqr();
            let local = dof % NODE_DOFS;
            if local == X || local == Y || local == RX || local == RY {
                lateral += v.norm_sqr();
            }
            if local == X
                && let Some(r) = row_of(dof - X + Y)
            {
                orbit += (v.conj() * q[r]).im;
            } else if local == RY
                && let Some(r) = row_of(dof - RY + RX)
            {
                orbit -= (v.conj() * q[r]).im;
            }
        }
        let whirl = if lateral < 1e-6 * total {
            Whirl::None
        } else if orbit < -1e-6 * lateral {
            Whirl::Forward
        } else if orbit > 1e-6 * lateral {
            Whirl::Backward
        } else {
            Whirl::None
        };
        out.push(WhirlMode {
            frequency_hz: lambda.im / TAU,
            damping_ratio: -lambda.re / lambda.norm(),
            whirl,
        });
    }
    out.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
    Ok(out)
}

/// The Campbell diagram of `model`: its whirl modes at each spin speed of `speeds`
/// (rad/s of the reference shaft), on the free DOFs, with the damping matrix `c`
/// (full size) if given.
///
/// # Errors
/// The errors of [`RotorModel::validate`](crate::rotor::RotorModel::validate) and
/// [`whirl_modes`].
pub fn campbell(
    model: &crate::rotor::model::RotorModel,
    speeds: &[f64],
    c: Option<&DMatrix<f64>>,
) -> Result<Vec<Vec<WhirlMode>>, RotorError> {
    model.validate()?;
    let dofs = model.free_dofs();
    let m = model.reduce(&model.mass());
    let k = model.reduce(&model.stiffness());
    let g = model.reduce(&model.gyroscopic());
    let c = c.map(|c| model.reduce(c));
    speeds
        .iter()
        .map(|&omega| whirl_modes(&m, &k, &g, c.as_ref(), omega, &dofs))
        .collect()
}
