//! A dense Cholesky factor $A_{SS} = L L^\top$ of a principal submatrix of a symmetric
//! positive definite $A$, kept up to date as indices join and leave $S$.
//!
//! An active-set method changes its set by one index per step; refactoring costs
//! $n^3/3$ each time, an update $O(n^2)$ (Golub & Van Loan, *Matrix Computations*, 4th
//! ed., §6.5.4; Gill, Golub, Murray & Saunders 1974, "Methods for modifying matrix
//! factorizations", Math. Comp. 28):
//! - **append** index $j$: $L \ell = a_{S j}$ by forward substitution, then
//!   $\lambda = \sqrt{a_{jj} - \ell^\top\ell}$, and the new last row is $[\ell^\top\ \lambda]$;
//! - **remove** the $p$-th index: deleting row $p$ of $L$ leaves the rows below it with
//!   one entry right of the diagonal; Givens rotations of the column pairs
//!   $(k, k+1)$, $k = p, p+1, \dots$, applied from the right (orthogonal, so
//!   $L' L'^\top$ is unchanged), zero them, and the last column drops.
//!
//! Rows are stored one vector each (row $k$ holds $L_{k,0..=k}$). The factor is of the
//! indices in the order they joined ([`UpdatedCholesky::indices`]).

use nalgebra::DMatrix;

/// The Cholesky factor of $A_{SS}$ for a changing index set $S$.
#[derive(Debug, Clone, Default)]
pub struct UpdatedCholesky {
    indices: Vec<usize>,
    rows: Vec<Vec<f64>>,
}

impl UpdatedCholesky {
    /// The empty factor.
    pub fn new() -> Self {
        Self::default()
    }

    /// The indices of $S$ in the factor's order.
    pub fn indices(&self) -> &[usize] {
        &self.indices
    }

    /// Appends index `j` of `a` (symmetric positive definite). Returns `false` and leaves
    /// the factor unchanged when the new pivot $a_{jj} - \ell^\top\ell$ is not positive
    /// (numerically singular $A_{S \cup j}$).
    pub fn append(&mut self, a: &DMatrix<f64>, j: usize) -> bool {
        let mut row: Vec<f64> = self.indices.iter().map(|&i| a[(i, j)]).collect();
        self.forward_in_place(&mut row);
        let pivot = a[(j, j)] - row.iter().map(|v| v * v).sum::<f64>();
        if !(pivot > 0.0 && pivot.is_finite()) {
            return false;
        }
        row.push(pivot.sqrt());
        self.rows.push(row);
        self.indices.push(j);
        true
    }

    /// Removes index `j` from $S$ (no change when absent).
    pub fn remove(&mut self, j: usize) {
        let Some(p) = self.indices.iter().position(|&i| i == j) else {
            return;
        };
        self.indices.remove(p);
        self.rows.remove(p);
        // Rows p.. now hold L_{k+1, 0..=k+1}: one entry right of the diagonal.
        for k in p..self.rows.len() {
            let (c, s, r) = givens(self.rows[k][k], self.rows[k][k + 1]);
            self.rows[k][k] = r;
            self.rows[k].pop();
            for row in &mut self.rows[k + 1..] {
                let (x, y) = (row[k], row[k + 1]);
                row[k] = c * x + s * y;
                row[k + 1] = -s * x + c * y;
            }
        }
    }

    /// $L^{-1} b$ in place (`b` in the factor's order).
    fn forward_in_place(&self, b: &mut [f64]) {
        for (k, row) in self.rows.iter().enumerate() {
            let dot: f64 = row[..k].iter().zip(&b[..k]).map(|(l, x)| l * x).sum();
            b[k] = (b[k] - dot) / row[k];
        }
    }

    /// $A_{SS}^{-1} b$ in place (`b` in the factor's order).
    pub fn solve_in_place(&self, b: &mut [f64]) {
        self.forward_in_place(b);
        for k in (0..self.rows.len()).rev() {
            let row = &self.rows[k];
            b[k] /= row[k];
            let x = b[k];
            for (bi, l) in b[..k].iter_mut().zip(&row[..k]) {
                *bi -= l * x;
            }
        }
    }
}

/// The rotation $(c, s)$ with $c\,x + s\,y = r$, $-s\,x + c\,y = 0$, $r = \sqrt{x^2+y^2}$
/// ($r > 0$ when $x > 0$: the diagonal stays positive).
fn givens(x: f64, y: f64) -> (f64, f64, f64) {
    let r = x.hypot(y);
    if r == 0.0 {
        return (1.0, 0.0, 0.0);
    }
    (x / r, y / r, r)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spd(n: usize) -> DMatrix<f64> {
        let b = DMatrix::from_fn(n, n, |i, j| ((i * 7 + j * 3) % 11) as f64 / 11.0 - 0.4);
        &b * b.transpose() + DMatrix::identity(n, n) * 0.5
    }

    /// After a sequence of appends and removals the factor solves $A_{SS} x = b$ to
    /// round-off against nalgebra's fresh Cholesky of the same submatrix.
    #[test]
    fn updates_solve_like_a_fresh_factor() {
        let a = spd(12);
        let mut f = UpdatedCholesky::new();
        for j in [3, 0, 7, 11, 5, 2, 9] {
            assert!(f.append(&a, j));
        }
        f.remove(7);
        f.remove(3);
        assert!(f.append(&a, 4));
        f.remove(9);
        f.remove(42);
        let s = f.indices().to_vec();
        assert_eq!(s, vec![0, 11, 5, 2, 4]);
        let sub = DMatrix::from_fn(s.len(), s.len(), |p, q| a[(s[p], s[q])]);
        let b: Vec<f64> = (0..s.len()).map(|k| 1.0 + k as f64).collect();
        let mut x = b.clone();
        f.solve_in_place(&mut x);
        let reference = sub
            .cholesky()
            .expect("SPD")
            .solve(&nalgebra::DVector::from_column_slice(&b));
        for (u, v) in x.iter().zip(reference.iter()) {
            assert!((u - v).abs() < 1e-12 * v.abs().max(1.0), "{u} vs {v}");
        }
    }

    /// A dependent index (a repeated row of a singular matrix) is refused.
    #[test]
    fn a_singular_append_is_refused() {
        let a = DMatrix::from_row_slice(2, 2, &[1.0, 1.0, 1.0, 1.0]);
        let mut f = UpdatedCholesky::new();
        assert!(f.append(&a, 0));
        assert!(!f.append(&a, 1));
        assert_eq!(f.indices(), &[0]);
    }
}
