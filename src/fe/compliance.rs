//! Body compliance (influence coefficients) of a clamped member at a set of flank nodes.
//!
//! For nodes $i = 1..m$ with directions $\mathbf n_i$ (typically the unit flank normal,
//! pointing into the material as a contact pressure pushes),
//! $$C_{ij} = \mathbf n_i \cdot \mathbf u_i(\mathbf F = \mathbf n_j \text{ at node } j)$$
//! (mm/N): the displacement of node $i$ along $\mathbf n_i$ under a unit force along
//! $\mathbf n_j$ at node $j$. With $B$ the $n_{eq} \times m$ matrix whose column $j$
//! puts $\mathbf n_j$ on the free dofs of node $j$, $C = B^\top K_{ff}^{-1} B$: one
//! multi-right-hand-side solve ([`super::Cholesky::solve_many`]) on the model's factor.
//! $C$ is symmetric (Maxwell-Betti reciprocity; here exactly so up to round-off since
//! $K_{ff}$ is symmetric) and positive definite when the nodes are distinct, free and
//! the directions non-zero. A fixed (hub) node has zero rows and columns; a node
//! listed twice gives two equal rows (a singular $C$).
//!
//! The directions are used as given (not normalized): with unit vectors $C$ is in mm/N.
//! The right-hand sides are solved [`COMPLIANCE_BLOCK`] at a time, up to
//! [`CONCURRENT_BLOCKS`] blocks side by side (one substitution per thread, each
//! sequential inside: the supernodes of a 64-column substitution are too small for
//! faer's parallel kernels to keep two cores busy, and a sequential substitution gives
//! the same bits whatever the thread count), so the memory is that of the factor plus
//! $n_{eq} \times$ `COMPLIANCE_BLOCK` values per concurrent block, whatever $m$.

use faer::Mat;
use nalgebra::{DMatrix, Vector3};
use rayon::prelude::*;

use super::FeError;
use super::member_model::MemberModel;

/// Right-hand sides per substitution: wide enough for faer's blocked supernodal
/// solve, narrow enough that the dense block stays small beside the factor.
pub const COMPLIANCE_BLOCK: usize = 64;

/// Largest number of blocks substituted at once (bounds the extra memory on machines
/// with many threads).
pub const CONCURRENT_BLOCKS: usize = 4;

/// The compliance matrix $C_{ij}$ (mm/N) of `model` at `nodes` along `directions`
/// (one per node); see the module doc.
pub fn flank_compliance(
    model: &MemberModel,
    nodes: &[usize],
    directions: &[Vector3<f64>],
) -> Result<DMatrix<f64>, FeError> {
    compliance_block(model, (nodes, directions), (nodes, directions))
}

/// The block $C_{ij}$ (mm/N), $i$ over the `rows` nodes and directions, $j$ over the
/// `cols` ones: the displacement of row node $i$ along its direction under a unit force
/// along column direction $j$ at column node $j$ (one substitution per column, in
/// blocks of [`COMPLIANCE_BLOCK`]). By reciprocity the block with rows and columns
/// swapped is its transpose, which lets a caller grow a compliance matrix by columns.
pub fn compliance_block(
    model: &MemberModel,
    rows: (&[usize], &[Vector3<f64>]),
    cols: (&[usize], &[Vector3<f64>]),
) -> Result<DMatrix<f64>, FeError> {
    for (nodes, dirs) in [rows, cols] {
        if nodes.len() != dirs.len() {
            return Err(FeError::DimensionMismatch {
                what: "compliance directions",
                expected: nodes.len(),
                found: dirs.len(),
            });
        }
    }
    let n_eq = model.equations();
    // Equation numbers of the three components of each node.
    let eqs = |nodes: &[usize]| -> Result<Vec<[Option<usize>; 3]>, FeError> {
        nodes
            .iter()
            .map(|&n| {
                model.check_node("a compliance node", n)?;
                Ok([0, 1, 2].map(|c| model.system.equation[3 * n + c]))
            })
            .collect()
    };
    let (row_eqs, col_eqs) = (eqs(rows.0)?, eqs(cols.0)?);
    let (m, n) = (rows.0.len(), cols.0.len());
    let mut c = DMatrix::zeros(m, n);
    let starts: Vec<usize> = (0..n).step_by(COMPLIANCE_BLOCK).collect();
    let side_by_side = rayon::current_num_threads().clamp(1, CONCURRENT_BLOCKS);
    // Each substitution sequential inside, so that the result does not depend on the
    // thread count.
    let par = faer::Par::Seq;
    let solve_block = |start: usize| -> Result<DMatrix<f64>, FeError> {
        let width = COMPLIANCE_BLOCK.min(n - start);
        let mut rhs = Mat::<f64>::zeros(n_eq, width);
        for j in 0..width {
            let (e, d) = (&col_eqs[start + j], &cols.1[start + j]);
            for k in 0..3 {
                if let Some(r) = e[k] {
                    rhs[(r, j)] += d[k];
                }
            }
        }
        model.solve_reduced_in_place(rhs.as_mut(), par)?;
        Ok(DMatrix::from_fn(m, width, |i, j| {
            (0..3)
                .filter_map(|k| row_eqs[i][k].map(|r| rows.1[i][k] * rhs[(r, j)]))
                .sum()
        }))
    };
    for chunk in starts.chunks(side_by_side) {
        let blocks: Vec<DMatrix<f64>> = chunk
            .par_iter()
            .map(|&start| solve_block(start))
            .collect::<Result<_, _>>()?;
        for (&start, b) in chunk.iter().zip(&blocks) {
            c.columns_mut(start, b.ncols()).copy_from(b);
        }
    }
    Ok(c)
}
