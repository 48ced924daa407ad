//! Displacements of the whole member from its sectors: the full solve
//! $K u = f$ on the sector factor and the interface matrix, without the member's own
//! factor (the stresses of a member after its compliance curve).
//!
//! With the notation of [`super`] (sector s in its own frame, equations interiors
//! first, $\Gamma$ last; $K^{(0)}_{II} = L_{II}L_{II}^\top$,
//! $K^{(0)}_{\Gamma I} = L_{\Gamma I}L_{II}^\top$), the substructure solve
//! (Przemieniecki 1963; Smith, Bjørstad & Gropp 1996, sec. 4.1) is
//! 1. per sector, the forward substitution of $b_s = (Q_s^\top f_I, 0)$: $y_I = W_I =
//!    L_{II}^{-1} b_I$ and $y_\Gamma = -L_{\Gamma\Gamma}^{-1}L_{\Gamma I}W_I$, so
//!    $L_{\Gamma I}W_I = -L_{\Gamma\Gamma}\,y_\Gamma$;
//! 2. the interface: $S u_\Gamma = f_\Gamma - \sum_s Q_s L_{\Gamma I}W_I$;
//! 3. per sector, the back substitution of $(W_I,\ L_{\Gamma\Gamma}^\top Q_s^\top
//!    u_\Gamma)$: its $\Gamma$ rows return $u_\Gamma$ and its interior rows
//!    $L_{II}^{-\top}(W_I - L_{\Gamma I}^\top u_\Gamma) = K_{II}^{-1}(b_I -
//!    K_{I\Gamma}u_\Gamma)$, the interior displacements.
//!
//! This is the same $K^{-1}f$ as the monolithic factor's, to round-off
//! (`member_solve_by_sectors_equals_the_monolithic_solve`). Memory: one dense
//! $L_{\Gamma\Gamma}$ and one sector vector per sector and load case beside the
//! sector's factor; the member's factor is never built.

use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, Par};
use nalgebra::Vector3;
use rayon::prelude::*;

use super::{NONE, SectorCondenser};
use crate::fe::condensation::substitute_dense;
use crate::fe::{FeError, NodalLoad};

impl SectorCondenser {
    /// The displacement of every member node (mm, member frame; zero on the clamped
    /// hub) under each load case of `cases` (N on member nodes).
    pub fn solve_loads(&self, cases: &[Vec<NodalLoad>]) -> Result<Vec<Vec<Vector3<f64>>>, FeError> {
        let width = cases.len();
        let member_nodes = self.dec.home.len();
        let n = self.chol.equations();
        let m = n - self.interior;
        let inv = self.elimination_positions();
        let at = |e: usize| inv.as_ref().map_or(e, |p| p[e]);
        let interface_eqs = self.s_chol.as_ref().map_or(0, |c| c.equations());
        let mut y: Vec<Mat<f64>> = (0..self.dec.global.len())
            .map(|_| Mat::zeros(n, width))
            .collect();
        let mut r = Mat::<f64>::zeros(interface_eqs, width);
        for (j, case) in cases.iter().enumerate() {
            for load in case {
                if load.node >= member_nodes {
                    return Err(FeError::NodeOutOfRange {
                        what: "a load node",
                        node: load.node,
                        nodes: member_nodes,
                    });
                }
                let (s, k) = self.dec.home[load.node];
                if s == NONE {
                    for c in 0..3 {
                        if let Some(e) = self.s_equation[3 * load.node + c] {
                            r[(e, j)] += load.force[c];
                        }
                    }
                    continue;
                }
                let local = self.dec.rotation[s].transpose() * load.force;
                for c in 0..3 {
                    if let Some(e) = self.equation[3 * k + c] {
                        y[s][(at(e), j)] += local[c];
                    }
                }
            }
        }
        y.par_iter_mut()
            .for_each(|ys| substitute_dense(&self.chol, ys.as_mut(), false));
        let l = self.tree.trailing_block(&self.chol, self.interior);
        // Step 2: r = f_Γ + Σ_s Q_s L_ΓΓ y_Γ, in sector order.
        let mut product = Mat::<f64>::zeros(m, width);
        for (s, ys) in y.iter().enumerate() {
            matmul(
                product.as_mut(),
                Accum::Replace,
                l.as_ref(),
                ys.as_ref().subrows(self.interior, m),
                1.0,
                Par::Seq,
            );
            self.scatter_interface(s, &product, &mut r);
        }
        if let Some(chol) = &self.s_chol {
            chol.solve_in_place_with(r.as_mut(), Par::Seq)?;
        }
        // Step 3, per sector: the Γ rows L_ΓΓ^T Q_s^T u_Γ, then the back substitution.
        y.par_iter_mut().enumerate().for_each(|(s, ys)| {
            let w = self.gather_interface(s, &r, width, m);
            matmul(
                ys.as_mut().subrows_mut(self.interior, m),
                Accum::Replace,
                l.as_ref().transpose(),
                w.as_ref(),
                1.0,
                Par::Seq,
            );
            substitute_dense(&self.chol, ys.as_mut(), true);
        });
        let mut out = vec![vec![Vector3::zeros(); member_nodes]; width];
        for (s, ys) in y.iter().enumerate() {
            let rot = &self.dec.rotation[s];
            for (k, &g) in self.dec.global[s].iter().enumerate() {
                if self.dec.on_gamma[k] {
                    continue;
                }
                for (j, u) in out.iter_mut().enumerate() {
                    let local = Vector3::from_fn(|c, _| {
                        self.equation[3 * k + c].map_or(0.0, |e| ys[(at(e), j)])
                    });
                    u[g] = rot * local;
                }
            }
        }
        for (j, u) in out.iter_mut().enumerate() {
            for (g, ug) in u.iter_mut().enumerate() {
                if self.dec.home[g].0 == NONE {
                    *ug = Vector3::from_fn(|c, _| {
                        self.s_equation[3 * g + c].map_or(0.0, |e| r[(e, j)])
                    });
                }
            }
        }
        Ok(out)
    }

    /// Adds $Q_s v$ of sector `s`'s $\Gamma$ rows `v` (elimination order less the
    /// interiors) into the interface vector `r`.
    fn scatter_interface(&self, s: usize, v: &Mat<f64>, r: &mut Mat<f64>) {
        let rot = &self.dec.rotation[s];
        for &(k, pos) in &self.gamma_nodes {
            let g = self.dec.global[s][k];
            for j in 0..v.ncols() {
                let local = Vector3::from_fn(|c, _| pos[c].map_or(0.0, |p| v[(p, j)]));
                let global = rot * local;
                for c in 0..3 {
                    if let Some(e) = self.s_equation[3 * g + c] {
                        r[(e, j)] += global[c];
                    }
                }
            }
        }
    }

    /// $Q_s^\top u_\Gamma$ on sector `s`'s $\Gamma$ rows.
    fn gather_interface(&self, s: usize, u: &Mat<f64>, width: usize, m: usize) -> Mat<f64> {
        let rot = &self.dec.rotation[s];
        let mut w = Mat::<f64>::zeros(m, width);
        for &(k, pos) in &self.gamma_nodes {
            let g = self.dec.global[s][k];
            for j in 0..width {
                let global =
                    Vector3::from_fn(|c, _| self.s_equation[3 * g + c].map_or(0.0, |e| u[(e, j)]));
                let local = rot.transpose() * global;
                for c in 0..3 {
                    if let Some(p) = pos[c] {
                        w[(p, j)] = local[c];
                    }
                }
            }
        }
        w
    }
}
