//! Condensation of a factored body onto its flank points: the compliance block
//! $C = B^\top K^{-1} B$ by forward substitutions restricted to the elimination-tree
//! reach of the sparse right-hand sides.
//!
//! With the factorization $P K P^\top = L L^\top$ ([`super::solve`]),
//! $$C = B^\top P^\top L^{-\top} L^{-1} P B = W^\top W,\qquad W = L^{-1} P B,$$
//! so only the forward substitution is needed (the back substitution of a full solve is
//! replaced by the inner products of $W$'s columns). Column $j$ of $PB$ has its (at most
//! three) non-zeros on the dofs of one flank node; by Gilbert's theorem (Gilbert 1994,
//! "Predicting structure in sparse matrix computations", SIAM J. Matrix Anal. Appl. 15;
//! Davis 2006, *Direct Methods for Sparse Linear Systems*, §3.2) the non-zeros of
//! $L^{-1} b$ lie in the *reach* of those rows in the elimination tree: the paths from
//! their columns to the root. In supernodal form (faer's factor: panels of columns with
//! a dense diagonal block and a shared row pattern) the reach is the set of panels on
//! the path from the node's panel to the root, each panel's parent being the panel of
//! its smallest off-diagonal row. A block of [`CONDENSE_BLOCK`] columns (nodes sorted
//! by their elimination position, so that a block's paths soon merge) is substituted
//! over the union of its paths only, held compactly (the rows of the reached panels),
//! and kept; the compliance between two blocks is $\sum_p W_{a,p}^\top W_{b,p}$ over
//! the panels $p$ both reach (the rows outside a block's reach are exactly zero).
//!
//! **Why this method.** Measured (2-core machine shared with other jobs; wall times,
//! so the ratios are the figures to read): on the 3-tooth 21x33x3 model (84,612
//! equations, nnz(L) 4.3e7) the compliance columns of 3 positions took 6.99 s by the
//! full forward and back substitutions of [`super::compliance::compliance_block`] and
//! 0.49 s by this method in the same test run (`tests/stiffness_condensation.rs`), with
//! 5.5e6 kept values of $W$ (44 MB) beside the factor; `facegear stiffness --teeth 3
//! --density 21x33x3 --positions 4` went from `solve_seconds` 20.1 to 1.2 with the
//! same k_m to 1e-15. At the seed density (972,504 equations, nnz(L) 1.1e9) the factor
//! phase peaks at 9.75 GB and the condensation adds about 1 GB of kept blocks. The
//! full substitutions walk the whole factor twice per block of columns; the reach of a
//! flank node is a small part of the tree (its tooth and the separators above), and
//! the back substitution becomes inner products over the shared upper panels. A Schur
//! complement onto the flank dofs ordered last would put every flank dof of the curve
//! into one dense front of size $3m$ ($m$ flank nodes, thousands at the seed density:
//! $(3m)^3/3$ flops and $(3m)^2$ values), more than the factor itself, and needs the
//! candidate set before the factorization.
//!
//! Memory: the kept $W$ blocks, `stored_values` (the sum over blocks of reached rows
//! times block width), beside the factor. Every substitution and product is
//! sequential inside (`Par::Seq`) and the blocks are combined in a fixed order, so the
//! result does not depend on the thread count.
//!
//! Units: mm/N (compliance), with the directions used as given.

use faer::linalg::matmul::matmul;
use faer::linalg::triangular_solve::{
    solve_lower_triangular_in_place, solve_upper_triangular_in_place,
};
use faer::sparse::linalg::cholesky::SymbolicCholeskyRaw;
use faer::sparse::linalg::cholesky::supernodal::SupernodalLltRef;
use faer::{Accum, Mat, MatMut, MatRef, Par};
use nalgebra::{DMatrix, Vector3};
use rayon::prelude::*;

use super::member_model::MemberModel;
use super::{Cholesky, FeError};

/// Columns substituted together.
pub const CONDENSE_BLOCK: usize = 64;

const NONE: usize = usize::MAX;

/// One panel of $L$: first column, width, off-diagonal rows and the dense values
/// (diagonal block on top).
struct Panel<'a> {
    start: usize,
    ncols: usize,
    pattern: &'a [usize],
    val: MatRef<'a, f64>,
}

fn panel<'a>(raw: &'a SymbolicCholeskyRaw<usize>, values: &'a [f64], p: usize) -> Panel<'a> {
    match raw {
        SymbolicCholeskyRaw::Supernodal(s) => {
            let sn = SupernodalLltRef::new(s, values).supernode(p);
            Panel {
                start: sn.start(),
                ncols: sn.val().ncols(),
                pattern: sn.pattern(),
                val: sn.val(),
            }
        }
        SymbolicCholeskyRaw::Simplicial(s) => {
            let (cp, ri) = (s.col_ptr(), s.row_idx());
            let (lo, hi) = (cp[p], cp[p + 1]);
            Panel {
                start: p,
                ncols: 1,
                pattern: &ri[lo + 1..hi],
                val: MatRef::from_column_major_slice(&values[lo..hi], hi - lo, 1),
            }
        }
    }
}

fn panel_count(raw: &SymbolicCholeskyRaw<usize>) -> usize {
    match raw {
        SymbolicCholeskyRaw::Supernodal(s) => s.n_supernodes(),
        SymbolicCholeskyRaw::Simplicial(s) => s.nrows(),
    }
}

/// The forward ($L^{-1}$, `transpose` false) or back ($L^{-\top}$) substitution of
/// dense columns in elimination order over every panel of `chol`, in place and
/// sequential inside (the same bits whatever the thread count). A full solve is the two
/// in turn; [`super::sectors::SectorCondenser::solve_loads`] changes the $\Gamma$ rows
/// between them.
pub(crate) fn substitute_dense(chol: &Cholesky, mut x: MatMut<'_, f64>, transpose: bool) {
    let sym = chol.symbolic().faer_symbolic();
    let (raw, values) = (sym.raw(), chol.values());
    let width = x.ncols();
    let mut tmp = Mat::<f64>::zeros(0, 0);
    let count = panel_count(raw);
    let order: Box<dyn Iterator<Item = usize>> = if transpose {
        Box::new((0..count).rev())
    } else {
        Box::new(0..count)
    };
    for p in order {
        let pn = panel(raw, values, p);
        let (top, rest) = pn.val.split_at_row(pn.ncols);
        tmp.resize_with(rest.nrows(), width, |_, _| 0.0);
        if transpose {
            for (idx, &r) in pn.pattern.iter().enumerate() {
                for j in 0..width {
                    tmp[(idx, j)] = x[(r, j)];
                }
            }
            let mut own = x.as_mut().subrows_mut(pn.start, pn.ncols);
            if rest.nrows() > 0 {
                matmul(
                    own.as_mut(),
                    Accum::Add,
                    rest.transpose(),
                    tmp.as_ref(),
                    -1.0,
                    Par::Seq,
                );
            }
            solve_upper_triangular_in_place(top.transpose(), own, Par::Seq);
        } else {
            let mut own = x.as_mut().subrows_mut(pn.start, pn.ncols);
            solve_lower_triangular_in_place(top, own.as_mut(), Par::Seq);
            if rest.nrows() == 0 {
                continue;
            }
            matmul(
                tmp.as_mut(),
                Accum::Replace,
                rest,
                own.as_ref(),
                1.0,
                Par::Seq,
            );
            for (idx, &r) in pn.pattern.iter().enumerate() {
                for j in 0..width {
                    x[(r, j)] -= tmp[(idx, j)];
                }
            }
        }
    }
}

/// $W = L^{-1} P B$ of one block of columns, on the panels it reaches.
#[derive(Debug, Clone)]
pub(crate) struct ReachBlock {
    /// Reached panels, ascending (children before parents).
    panels: Vec<usize>,
    /// Local row of each reached panel's first column (one more entry: the total).
    offsets: Vec<usize>,
    w: Mat<f64>,
}

impl ReachBlock {
    /// Values held (8 bytes each).
    pub(crate) fn stored_values(&self) -> usize {
        self.w.nrows() * self.w.ncols()
    }
}

/// The panel (supernode) tree of a factor: each panel's first column and parent, and
/// the panel of each column.
#[derive(Debug, Clone, Default)]
pub(crate) struct PanelTree {
    equations: usize,
    panel_start: Vec<usize>,
    parent: Vec<usize>,
    panel_of: Vec<usize>,
}

impl PanelTree {
    /// The panel tree of `chol`.
    pub(crate) fn new(chol: &Cholesky) -> Self {
        let sym = chol.symbolic().faer_symbolic();
        let (raw, values) = (sym.raw(), chol.values());
        let n = chol.equations();
        let count = panel_count(raw);
        let mut panel_start = Vec::with_capacity(count + 1);
        let mut panel_of = vec![0; n];
        for p in 0..count {
            let pn = panel(raw, values, p);
            panel_start.push(pn.start);
            panel_of[pn.start..pn.start + pn.ncols].fill(p);
        }
        panel_start.push(n);
        let parent = (0..count)
            .map(|p| {
                let pn = panel(raw, values, p);
                pn.pattern.iter().min().map_or(NONE, |&i| panel_of[i])
            })
            .collect();
        Self {
            equations: n,
            panel_start,
            parent,
            panel_of,
        }
    }

    /// The trailing block $L_{\Gamma\Gamma}$ of $L$ (rows and columns from `stop` on,
    /// elimination order), dense, lower triangle (zeros above).
    pub(crate) fn trailing_block(&self, chol: &Cholesky, stop: usize) -> Mat<f64> {
        let sym = chol.symbolic().faer_symbolic();
        let (raw, values) = (sym.raw(), chol.values());
        let n = self.equations;
        let m = n.saturating_sub(stop);
        let mut l = Mat::<f64>::zeros(m, m);
        for p in 0..self.parent.len() {
            let (s, e) = (self.panel_start[p], self.panel_start[p + 1]);
            if e <= stop {
                continue;
            }
            let pn = panel(raw, values, p);
            for c in s.max(stop)..e {
                let jc = c - s;
                for r in c..e {
                    l[(r - stop, c - stop)] = pn.val[(r - s, jc)];
                }
                for (idx, &r) in pn.pattern.iter().enumerate() {
                    l[(r - stop, c - stop)] = pn.val[(pn.ncols + idx, jc)];
                }
            }
        }
        l
    }

    /// The forward substitution of one block of sparse columns (rows in elimination
    /// order) over their reach, restricted to the columns of $L$ before `stop`: the
    /// returned block holds $W_I = L_{II}^{-1} B_I$ on the rows before `stop`, and the
    /// dense matrix the rows from `stop` on, $B_\Gamma - L_{\Gamma I} W_I$ (with `stop`
    /// the equations, the full $W = L^{-1} B$ and an empty matrix).
    pub(crate) fn substitute<'c>(
        &self,
        chol: &Cholesky,
        cols: impl Iterator<Item = &'c [(usize, f64)]> + Clone,
        stop: usize,
    ) -> (ReachBlock, Mat<f64>) {
        let sym = chol.symbolic().faer_symbolic();
        let (raw, values) = (sym.raw(), chol.values());
        let mut local = vec![NONE; self.parent.len()];
        let mut panels = Vec::new();
        for col in cols.clone() {
            for &(i, _) in col {
                let mut p = self.panel_of[i];
                while p != NONE && local[p] == NONE {
                    local[p] = 0;
                    panels.push(p);
                    p = self.parent[p];
                }
            }
        }
        panels.sort_unstable();
        let mut offsets = Vec::with_capacity(panels.len() + 1);
        let mut rows = 0;
        for &p in &panels {
            local[p] = rows;
            offsets.push(rows);
            rows += self.panel_start[p + 1] - self.panel_start[p];
        }
        offsets.push(rows);
        let width = cols.clone().count();
        let row_of = |i: usize| {
            let p = self.panel_of[i];
            local[p] + i - self.panel_start[p]
        };
        let mut w = Mat::<f64>::zeros(rows, width);
        for (j, col) in cols.enumerate() {
            for &(i, v) in col {
                w[(row_of(i), j)] += v;
            }
        }
        let mut tmp = Mat::<f64>::zeros(0, 0);
        // Local rows of the columns before `stop`.
        let mut interior_rows = 0;
        let mut interior_panels = 0;
        for &p in &panels {
            let pn = panel(raw, values, p);
            if pn.start >= stop {
                continue;
            }
            let o = local[p];
            let k = pn.ncols.min(stop - pn.start);
            interior_rows = o + k;
            interior_panels += 1;
            let (top, rest) = pn.val.subcols(0, k).split_at_row(k);
            solve_lower_triangular_in_place(top, w.as_mut().subrows_mut(o, k), Par::Seq);
            if rest.nrows() == 0 {
                continue;
            }
            tmp.resize_with(rest.nrows(), width, |_, _| 0.0);
            matmul(
                tmp.as_mut(),
                Accum::Replace,
                rest,
                w.as_ref().subrows(o, k),
                1.0,
                Par::Seq,
            );
            // The panel's own rows after the k solved ones, then its pattern.
            let own = pn.ncols - k;
            for idx in 0..rest.nrows() {
                let r = if idx < own {
                    o + k + idx
                } else {
                    row_of(pn.pattern[idx - own])
                };
                for j in 0..width {
                    w[(r, j)] -= tmp[(idx, j)];
                }
            }
        }
        let n = self.equations;
        let mut gamma = Mat::<f64>::zeros(n.saturating_sub(stop), width);
        if stop < n {
            for &p in &panels {
                let (s, e) = (self.panel_start[p], self.panel_start[p + 1]);
                for i in s.max(stop)..e {
                    for j in 0..width {
                        gamma[(i - stop, j)] = w[(local[p] + i - s, j)];
                    }
                }
            }
            panels.truncate(interior_panels);
            offsets.truncate(interior_panels);
            offsets.push(interior_rows);
            w.truncate(interior_rows, width);
        }
        (ReachBlock { panels, offsets, w }, gamma)
    }
}

/// A body's condensation onto flank nodes, grown block by block.
#[derive(Debug, Clone, Default)]
pub struct FlankCondenser {
    tree: PanelTree,
    blocks: Vec<ReachBlock>,
    /// (block, column in block) of each added column, in the order of addition.
    slots: Vec<(usize, usize)>,
}

impl FlankCondenser {
    /// The panel tree of `model`'s factor.
    pub fn new(model: &MemberModel) -> Self {
        Self::for_factor(&model.cholesky)
    }

    /// The panel tree of the factor `chol`.
    pub fn for_factor(chol: &Cholesky) -> Self {
        Self {
            tree: PanelTree::new(chol),
            blocks: Vec::new(),
            slots: Vec::new(),
        }
    }

    /// Columns added so far.
    pub fn columns(&self) -> usize {
        self.slots.len()
    }

    /// Values held in the kept blocks of $W$ (8 bytes each).
    pub fn stored_values(&self) -> usize {
        self.blocks.iter().map(ReachBlock::stored_values).sum()
    }

    /// Adds one column per node ($\mathbf n_j$ on the node's free dofs) and returns the
    /// compliance between every column (those added before, then these, in order) and
    /// the new ones (mm/N): $C_{ij} = \mathbf n_i\cdot\mathbf u_i(\mathbf n_j)$.
    pub fn add(
        &mut self,
        model: &MemberModel,
        nodes: &[usize],
        directions: &[Vector3<f64>],
    ) -> Result<DMatrix<f64>, FeError> {
        check_directions(nodes, directions)?;
        let mut cols: Vec<Vec<(usize, f64)>> = Vec::with_capacity(nodes.len());
        for (&n, d) in nodes.iter().zip(directions) {
            model.check_node("a compliance node", n)?;
            let col = (0..3)
                .filter_map(|c| model.system.equation[3 * n + c].map(|e| (e, d[c])))
                .collect();
            cols.push(col);
        }
        self.add_columns(&model.cholesky, &cols)
    }

    /// Adds the sparse columns `cols` ((equation, value) pairs, equations unpermuted)
    /// of $B$ and returns $B^\top K^{-1} B$ between every column and the new ones.
    pub fn add_columns(
        &mut self,
        chol: &Cholesky,
        cols: &[Vec<(usize, f64)>],
    ) -> Result<DMatrix<f64>, FeError> {
        if chol.equations() != self.tree.equations {
            return Err(FeError::DimensionMismatch {
                what: "condensed model equations",
                expected: self.tree.equations,
                found: chol.equations(),
            });
        }
        let sym = chol.symbolic().faer_symbolic();
        let inv = sym.perm().map(|p| p.arrays().1);
        let cols: Vec<Vec<(usize, f64)>> = cols
            .iter()
            .map(|c| {
                c.iter()
                    .map(|&(e, v)| (inv.map_or(e, |p| p[e]), v))
                    .collect()
            })
            .collect();
        // Blocks of columns close in the elimination order.
        let mut order: Vec<usize> = (0..cols.len()).collect();
        let key = |j: usize| cols[j].iter().map(|e| e.0).min().unwrap_or(NONE);
        order.sort_by_key(|&j| (key(j), j));
        let first_new_block = self.blocks.len();
        let chunks: Vec<&[usize]> = order.chunks(CONDENSE_BLOCK).collect();
        let n = self.tree.equations;
        let new_blocks: Vec<ReachBlock> = chunks
            .par_iter()
            .map(|chunk| {
                self.tree
                    .substitute(chol, chunk.iter().map(|&j| &cols[j][..]), n)
                    .0
            })
            .collect();
        let first_new_slot = self.slots.len();
        let mut new_slots = vec![(0, 0); cols.len()];
        for (b, chunk) in chunks.iter().enumerate() {
            for (k, &j) in chunk.iter().enumerate() {
                new_slots[j] = (first_new_block + b, k);
            }
        }
        self.blocks.extend(new_blocks);
        self.slots.extend(new_slots);
        Ok(compliance_to_new(
            &self.blocks,
            &self.slots,
            (first_new_block, first_new_slot),
            |_, _| true,
        ))
    }
}

/// One direction per node, or [`FeError::DimensionMismatch`].
pub(crate) fn check_directions(
    nodes: &[usize],
    directions: &[Vector3<f64>],
) -> Result<(), FeError> {
    if nodes.len() != directions.len() {
        return Err(FeError::DimensionMismatch {
            what: "compliance directions",
            expected: nodes.len(),
            found: directions.len(),
        });
    }
    Ok(())
}

/// $C$ between all columns (`slots`: block and column of each) and those from
/// `first.1` on (blocks from `first.0` on), over the block pairs that `coupled`
/// admits (the others are zero).
pub(crate) fn compliance_to_new(
    blocks: &[ReachBlock],
    slots: &[(usize, usize)],
    first: (usize, usize),
    coupled: impl Fn(usize, usize) -> bool + Sync,
) -> DMatrix<f64> {
    let (first_block, first_slot) = first;
    let pairs: Vec<(usize, usize)> = (0..blocks.len())
        .flat_map(|a| (first_block..blocks.len()).map(move |b| (a, b)))
        .filter(|&(a, b)| coupled(a, b))
        .collect();
    let grams: Vec<Mat<f64>> = pairs
        .par_iter()
        .map(|&(a, b)| gram(&blocks[a], &blocks[b]))
        .collect();
    let index: std::collections::HashMap<(usize, usize), usize> =
        pairs.iter().enumerate().map(|(k, &p)| (p, k)).collect();
    let (all, new) = (slots.len(), slots.len() - first_slot);
    DMatrix::from_fn(all, new, |i, j| {
        let (a, ka) = slots[i];
        let (b, kb) = slots[first_slot + j];
        index.get(&(a, b)).map_or(0.0, |&k| grams[k][(ka, kb)])
    })
}

/// $W_a^\top W_b$ over the panels both blocks reach (runs of panels contiguous in both
/// taken as one product).
pub(crate) fn gram(a: &ReachBlock, b: &ReachBlock) -> Mat<f64> {
    let mut c = Mat::<f64>::zeros(a.w.ncols(), b.w.ncols());
    let (mut i, mut j) = (0, 0);
    // (row in a, row in b, rows) of the current run.
    let mut run: Option<(usize, usize, usize)> = None;
    let flush = |c: &mut Mat<f64>, run: (usize, usize, usize)| {
        let (ra, rb, len) = run;
        matmul(
            c.as_mut(),
            Accum::Add,
            a.w.as_ref().subrows(ra, len).transpose(),
            b.w.as_ref().subrows(rb, len),
            1.0,
            Par::Seq,
        );
    };
    while i < a.panels.len() && j < b.panels.len() {
        match a.panels[i].cmp(&b.panels[j]) {
            std::cmp::Ordering::Less => i += 1,
            std::cmp::Ordering::Greater => j += 1,
            std::cmp::Ordering::Equal => {
                let (ra, rb) = (a.offsets[i], b.offsets[j]);
                let len = a.offsets[i + 1] - ra;
                run = match run {
                    Some((sa, sb, l)) if sa + l == ra && sb + l == rb => Some((sa, sb, l + len)),
                    Some(r) => {
                        flush(&mut c, r);
                        Some((ra, rb, len))
                    }
                    None => Some((ra, rb, len)),
                };
                i += 1;
                j += 1;
            }
        }
    }
    if let Some(r) = run {
        flush(&mut c, r);
    }
    c
}
