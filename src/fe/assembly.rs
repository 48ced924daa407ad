//! Global stiffness assembly (direct stiffness method, Hughes ch. 1-2) into a faer sparse
//! matrix, with Dirichlet constraints by **elimination**.
//!
//! Global dof of node $n$, component $c$ is $3n + c$. Constrained dofs are removed: the
//! free dofs get consecutive equation numbers in dof order, the assembled matrix is
//! $K_{ff}$ only, and prescribed values $u_p$ move to the right-hand side as the lifting
//! term $-K_{fp} u_p$: $K_{ff} u_f = f_f - K_{fp} u_p$. (Elimination keeps the system SPD
//! and well conditioned, unlike a penalty.) Forces applied to constrained dofs are taken
//! by the supports and do not enter the system.
//!
//! Only the **upper triangle** (row <= column) of the symmetric $K_{ff}$ is stored, which
//! is what the Cholesky of [`super::solve`] reads ([`faer::Side::Upper`]);
//! [`LinearSystem::multiply`] applies the full symmetric matrix.
//!
//! The pattern of $K_{ff}$ comes from the node adjacency of the elements
//! (`upper_pattern`); element matrices are computed in parallel (rayon) over
//! contiguous chunks of elements, each entry's place in the pattern found by binary
//! search, and the entries are summed in element order, so the result is bitwise
//! independent of the thread count (and no triplet list of the whole mesh is held or
//! sorted).

use faer::Mat;
use faer::sparse::{SparseColMat, SymbolicSparseColMat};
use nalgebra::{Point3, Vector3};
use rayon::prelude::*;

use super::node_graph::NodeGraph;
use super::{ElementKind, FeError, IsotropicElastic};

/// A prescribed displacement: `component` (0 = x, 1 = y, 2 = z) of `node` equals `value` (mm).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dirichlet {
    pub node: usize,
    pub component: usize,
    pub value: f64,
}

impl Dirichlet {
    /// All three components of `node` held at zero.
    pub fn fix_node(node: usize) -> [Dirichlet; 3] {
        [0, 1, 2].map(|component| Dirichlet {
            node,
            component,
            value: 0.0,
        })
    }
}

/// A concentrated force (N) at a node.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NodalLoad {
    pub node: usize,
    pub force: Vector3<f64>,
}

/// The reduced system $K_{ff} u_f = f_f - K_{fp} u_p$ of one body.
#[derive(Debug, Clone)]
pub struct LinearSystem {
    /// Upper triangle of $K_{ff}$ (free equations only), N/mm.
    pub stiffness: SparseColMat<usize, f64>,
    /// Equation number of each global dof (3 node + component), `None` when constrained.
    pub equation: Vec<Option<usize>>,
    /// Prescribed value of each global dof (0 for free dofs), mm.
    pub prescribed: Vec<f64>,
    /// $-K_{fp} u_p$ (length = free equations), N.
    pub lifting: Vec<f64>,
}

/// Elements per rayon task: large enough to amortize, small enough to balance.
const CHUNK: usize = 64;

/// Upper-triangle entries held at once before they are summed: 16 bytes each, so the
/// parallel element matrices take at most 64 MB (13,333 C3D8 or 2,185 C3D20 elements).
const BLOCK_ENTRIES: usize = 4_000_000;

/// The upper-triangle pattern of $K_{ff}$: column $c_j$ (the free dof of node $b$)
/// holds the free rows $r_i \le c_j$ of every node sharing an element with $b$ (and
/// $b$'s own), ascending (equations are numbered in dof order). Returns the column
/// pointers and row indices.
fn upper_pattern<const N: usize>(
    n_nodes: usize,
    elements: &[[usize; N]],
    equation: &[Option<usize>],
) -> Result<(Vec<usize>, Vec<usize>), FeError> {
    let graph = NodeGraph::new(n_nodes, elements)?;
    let mut col_ptr = vec![0usize];
    let mut row_idx = Vec::new();
    for b in 0..n_nodes {
        let neighbours = graph.neighbours(b);
        let at = neighbours.partition_point(|&a| a < b);
        let near = neighbours[..at].iter().chain([&b]).chain(&neighbours[at..]);
        let rows: Vec<usize> = near
            .flat_map(|&a| (0..3).filter_map(move |c| equation[3 * a + c]))
            .collect();
        for c in 0..3 {
            if let Some(cj) = equation[3 * b + c] {
                row_idx.extend(rows.iter().copied().filter(|&ri| ri <= cj));
                col_ptr.push(row_idx.len());
            }
        }
    }
    Ok((col_ptr, row_idx))
}

/// Assembles the reduced stiffness of the mesh `nodes`/`elements` (C3D8 corner order).
pub fn assemble(
    nodes: &[Point3<f64>],
    elements: &[[usize; 8]],
    material: &IsotropicElastic,
    kind: ElementKind,
    constraints: &[Dirichlet],
) -> Result<LinearSystem, FeError> {
    assemble_with(nodes, elements, material, constraints, |x, d, e| {
        kind.stiffness(x, d, e)
    })
}

/// Assembles 20-node quadratic hexahedra (ccx C3D20R node order, see [`super::hex20`])
/// with reduced (2x2x2) or full (3x3x3) integration.
pub fn assemble_hex20(
    nodes: &[Point3<f64>],
    elements: &[[usize; 20]],
    material: &IsotropicElastic,
    integration: super::hex20::Integration,
    constraints: &[Dirichlet],
) -> Result<LinearSystem, FeError> {
    assemble_with(nodes, elements, material, constraints, |x, d, e| {
        super::hex20::stiffness(x, d, integration, e)
    })
}

/// The assembly of any `N`-node element whose stiffness `element` gives (a $3N \times
/// 3N$ matrix, dofs node by node).
fn assemble_with<const N: usize, K, F>(
    nodes: &[Point3<f64>],
    elements: &[[usize; N]],
    material: &IsotropicElastic,
    constraints: &[Dirichlet],
    element: F,
) -> Result<LinearSystem, FeError>
where
    K: std::ops::Index<(usize, usize), Output = f64>,
    F: Fn(&[Point3<f64>; N], &nalgebra::Matrix6<f64>, usize) -> Result<K, FeError> + Sync,
{
    let n_nodes = nodes.len();
    let mut prescribed = vec![0.0; 3 * n_nodes];
    let mut fixed = vec![false; 3 * n_nodes];
    for c in constraints {
        if c.node >= n_nodes {
            return Err(FeError::NodeOutOfRange {
                what: "a constraint",
                node: c.node,
                nodes: n_nodes,
            });
        }
        if c.component > 2 {
            return Err(FeError::InvalidComponent {
                what: "a constraint",
                component: c.component,
            });
        }
        fixed[3 * c.node + c.component] = true;
        prescribed[3 * c.node + c.component] = c.value;
    }
    let mut equation = vec![None; 3 * n_nodes];
    let mut n_free = 0;
    for (dof, eq) in equation.iter_mut().enumerate() {
        if !fixed[dof] {
            *eq = Some(n_free);
            n_free += 1;
        }
    }
    if n_free == 0 {
        return Err(FeError::NoFreeDofs);
    }
    for e in elements {
        if let Some(&node) = e.iter().find(|&&n| n >= n_nodes) {
            return Err(FeError::NodeOutOfRange {
                what: "an element",
                node,
                nodes: n_nodes,
            });
        }
    }
    let d = material.d_matrix();
    let any_prescribed = prescribed.iter().any(|&v| v != 0.0);

    let (col_ptr, row_idx) = upper_pattern(n_nodes, elements, &equation)?;
    let mut values = vec![0.0; row_idx.len()];
    let mut lifting = vec![0.0; n_free];
    let slot = |ri: usize, cj: usize| {
        let rows = &row_idx[col_ptr[cj]..col_ptr[cj + 1]];
        // Present by construction: the pattern holds every pair of an element's dofs.
        col_ptr[cj]
            + rows
                .binary_search(&ri)
                .unwrap_or_else(|i| i.min(rows.len() - 1))
    };
    type Chunk = (Vec<(usize, f64)>, Vec<(usize, f64)>);
    let block_len = (BLOCK_ENTRIES / ((3 * N) * (3 * N + 1) / 2)).max(CHUNK);
    for (b, block) in elements.chunks(block_len).enumerate() {
        let chunks: Vec<Chunk> = block
            .par_chunks(CHUNK)
            .enumerate()
            .map(|(c, chunk)| -> Result<Chunk, FeError> {
                let mut entries = Vec::with_capacity(chunk.len() * (3 * N) * (3 * N + 1) / 2);
                let mut lift = Vec::new();
                for (k, conn) in chunk.iter().enumerate() {
                    let x = conn.map(|n| nodes[n]);
                    let ke = element(&x, &d, b * block_len + c * CHUNK + k)?;
                    let dofs: Vec<usize> = (0..3 * N).map(|i| 3 * conn[i / 3] + i % 3).collect();
                    for (j, &dj) in dofs.iter().enumerate() {
                        match equation[dj] {
                            Some(cj) => {
                                for (i, &di) in dofs.iter().enumerate() {
                                    if let Some(ri) = equation[di]
                                        && ri <= cj
                                    {
                                        entries.push((slot(ri, cj), ke[(i, j)]));
                                    }
                                }
                            }
                            None if any_prescribed && prescribed[dj] != 0.0 => {
                                for (i, &di) in dofs.iter().enumerate() {
                                    if let Some(ri) = equation[di] {
                                        lift.push((ri, -ke[(i, j)] * prescribed[dj]));
                                    }
                                }
                            }
                            None => {}
                        }
                    }
                }
                Ok((entries, lift))
            })
            .collect::<Result<_, _>>()?;
        // Summed in element order, whatever the thread count.
        for (entries, lift) in chunks {
            for (at, v) in entries {
                values[at] += v;
            }
            for (r, v) in lift {
                lifting[r] += v;
            }
        }
    }
    let symbolic = SymbolicSparseColMat::new_checked(n_free, n_free, col_ptr, None, row_idx);
    let stiffness = SparseColMat::new(symbolic, values);
    Ok(LinearSystem {
        stiffness,
        equation,
        prescribed,
        lifting,
    })
}

impl LinearSystem {
    /// Number of free equations.
    pub fn equations(&self) -> usize {
        self.lifting.len()
    }

    /// Number of mesh nodes.
    pub fn nodes(&self) -> usize {
        self.equation.len() / 3
    }

    /// Right-hand side $f_f - K_{fp} u_p$ for one set of nodal forces.
    pub fn load_vector(&self, loads: &[NodalLoad]) -> Result<Vec<f64>, FeError> {
        let mut f = self.lifting.clone();
        for l in loads {
            if l.node >= self.nodes() {
                return Err(FeError::NodeOutOfRange {
                    what: "a load",
                    node: l.node,
                    nodes: self.nodes(),
                });
            }
            for c in 0..3 {
                if let Some(r) = self.equation[3 * l.node + c] {
                    f[r] += l.force[c];
                }
            }
        }
        Ok(f)
    }

    /// One right-hand-side column per load case (for [`super::Cholesky::solve_in_place`]).
    pub fn load_matrix(&self, cases: &[Vec<NodalLoad>]) -> Result<Mat<f64>, FeError> {
        let mut m = Mat::<f64>::zeros(self.equations(), cases.len());
        for (j, case) in cases.iter().enumerate() {
            let f = self.load_vector(case)?;
            for (i, v) in f.into_iter().enumerate() {
                m[(i, j)] = v;
            }
        }
        Ok(m)
    }

    /// Nodal displacements (mm) from a reduced solution, prescribed values filled in.
    pub fn displacements(&self, reduced: &[f64]) -> Result<Vec<Vector3<f64>>, FeError> {
        if reduced.len() != self.equations() {
            return Err(FeError::DimensionMismatch {
                what: "reduced solution",
                expected: self.equations(),
                found: reduced.len(),
            });
        }
        let value = |dof: usize| match self.equation[dof] {
            Some(r) => reduced[r],
            None => self.prescribed[dof],
        };
        Ok((0..self.nodes())
            .map(|n| Vector3::new(value(3 * n), value(3 * n + 1), value(3 * n + 2)))
            .collect())
    }

    /// $K_{ff}\,x$ with the full symmetric matrix (from the stored upper triangle).
    pub fn multiply(&self, x: &[f64]) -> Result<Vec<f64>, FeError> {
        let n = self.equations();
        if x.len() != n {
            return Err(FeError::DimensionMismatch {
                what: "multiply",
                expected: n,
                found: x.len(),
            });
        }
        let k = self.stiffness.as_ref();
        let mut y = vec![0.0; n];
        for j in 0..n {
            for (&i, &v) in k.row_idx_of_col_raw(j).iter().zip(k.val_of_col(j)) {
                y[i] += v * x[j];
                if i != j {
                    y[j] += v * x[i];
                }
            }
        }
        Ok(y)
    }
}
