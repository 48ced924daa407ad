//! Compliance at flank nodes of a member made of identical tooth sectors, by one
//! sector's factor and the Schur complement on the sector interfaces (a substructuring
//! or domain decomposition: Przemieniecki 1963, "Matrix structural analysis of
//! substructures", AIAA J. 1; Smith, Bjørstad & Gropp 1996, *Domain Decomposition*,
//! ch. 4).
//!
//! **Sectors.** A member mesh of N teeth is N sectors (each tooth with its piece of
//! rim, as the gear mesher builds it) joined on the rim columns at the space middles. Each
//! is the reference sector turned about the member axis ($+z$ through the origin) by
//! $\alpha_s$; [`Decomposition::new`] checks it node by node (coordinates to
//! $10^{-9}$ of the model size, the same elements with the same corner order, the same
//! clamped hub nodes) and fails with [`FeError::SectorMismatch`] otherwise. In the
//! sector's own frame ($u = Q_s u_{loc}$, $Q_s$ the block rotation) every sector has
//! the reference stiffness $K^{(0)}$, so one assembly and one factorization serve all.
//!
//! **Interfaces.** $\Gamma$ is the set of nodes shared by two sectors (and their images
//! on the free cut faces of the end sectors, so that every sector has the same
//! $\Gamma$); $I_s$ are the other nodes of sector s. The reference sector (hub
//! clamped, $\Gamma$ free) is factored with the $\Gamma$ equations last,
//! $$P K^{(0)} P^\top = \begin{pmatrix} L_{II} & 0\\ L_{\Gamma I} & L_{\Gamma\Gamma}
//! \end{pmatrix}\begin{pmatrix} L_{II} & 0\\ L_{\Gamma I} & L_{\Gamma\Gamma}
//! \end{pmatrix}^\top,$$
//! so $L_{\Gamma\Gamma}L_{\Gamma\Gamma}^\top = S^{(0)} = K_{\Gamma\Gamma} -
//! K_{\Gamma I}K_{II}^{-1}K_{I\Gamma}$, the sector's Schur complement (its
//! superelement on $\Gamma$). The member's interface matrix is the assembly
//! $S = \sum_s Q_s S^{(0)} Q_s^\top$ over the global interface dofs, factored by
//! [`SymbolicCholesky`] (AMD).
//!
//! **Compliance.** With the member's equations ordered interiors first, its factor is
//! $\operatorname{diag}(L_{II}) $ over the interiors, $L_{\Gamma I}$ per sector and
//! $L_S$ with $L_S L_S^\top = S$; so for a column $b$ ($\mathbf n$ on a flank node)
//! $W = L^{-1}b$ is $W_I = L_{II}^{-1}Q_s^\top b_I$ on its own sector and
//! $L_S^{-1} r$ on $\Gamma$, $r = b_\Gamma - \sum_s Q_s L_{\Gamma I} W_I$, and
//! $$C_{ij} = b_i^\top K^{-1} b_j = \delta_{s_i s_j}\,W_{I,i}^\top W_{I,j} +
//! r_i^\top S^{-1} r_j.$$
//! $W_I$ and $-L_{\Gamma I}W_I$ come from one forward substitution over the sector
//! factor's elimination-tree reach stopped at $\Gamma$
//! ([`super::condensation`]); the second term is the condensation of
//! [`FlankCondenser`] on $S$'s factor with the columns $r$. This is exact (the same
//! $K^{-1}$ as the monolithic factor, to round-off): only the cost changes, one
//! sector's factor instead of N, and the dense $\Gamma$ fronts once.
//!
//! Units: mm/N (compliance), N/mm (stiffness).

use std::collections::HashMap;

use faer::linalg::matmul::triangular::{BlockStructure, matmul as tri_matmul};
use faer::sparse::{SparseColMat, SymbolicSparseColMat};
use faer::{Accum, Mat, get_global_parallelism};
use nalgebra::{DMatrix, Matrix3, Point3, Vector3};
use rayon::prelude::*;

use super::condensation::{
    CONDENSE_BLOCK, FlankCondenser, PanelTree, ReachBlock, check_directions, compliance_to_new,
};
use super::ordering::{NestedDissectionParams, nested_dissection};
use super::{
    Cholesky, Dirichlet, ElementKind, FeError, FillPermutation, IsotropicElastic, Ordering,
    SymbolicCholesky, assemble,
};
use crate::math::rotation_about;

const NONE: usize = usize::MAX;

mod solve;

/// The sector of each element and each sector's rotation about the member axis.
#[derive(Debug, Clone, PartialEq)]
pub struct SectorLayout {
    pub element_sector: Vec<usize>,
    /// $\alpha_s$ (rad) about $+z$ through the origin.
    pub rotation: Vec<f64>,
}

impl SectorLayout {
    /// One sector per tooth index of `element_tooth`, tooth n turned by n `pitch`.
    pub fn from_teeth(element_tooth: &[i32], pitch: f64) -> Self {
        let mut teeth: Vec<i32> = element_tooth.to_vec();
        teeth.sort_unstable();
        teeth.dedup();
        let index: HashMap<i32, usize> = teeth.iter().enumerate().map(|(k, &t)| (t, k)).collect();
        Self {
            element_sector: element_tooth.iter().map(|t| index[t]).collect(),
            rotation: teeth.iter().map(|&t| f64::from(t) * pitch).collect(),
        }
    }
}

/// The mesh split into copies of the reference sector.
#[derive(Debug, Clone)]
struct Decomposition {
    /// The reference sector: nodes (member frame), elements (local ids), clamped nodes.
    nodes: Vec<Point3<f64>>,
    elements: Vec<[usize; 8]>,
    fixed: Vec<usize>,
    /// Global node of each local node, per sector.
    global: Vec<Vec<usize>>,
    /// $R_s$: sector s's frame relative to the reference.
    rotation: Vec<Matrix3<f64>>,
    /// Whether a local node is on $\Gamma$.
    on_gamma: Vec<bool>,
    /// Per global node: (sector, local node) off $\Gamma$, `(NONE, NONE)` on it.
    home: Vec<(usize, usize)>,
}

fn mismatch(sector: usize, reason: String) -> FeError {
    FeError::SectorMismatch { sector, reason }
}

/// Nodes by their coordinates, to `tol`.
struct PointIndex {
    tol: f64,
    cells: HashMap<[i64; 3], Vec<usize>>,
    points: Vec<Point3<f64>>,
}

impl PointIndex {
    fn new(points: Vec<Point3<f64>>, tol: f64) -> Self {
        let mut cells: HashMap<[i64; 3], Vec<usize>> = HashMap::new();
        for (k, p) in points.iter().enumerate() {
            cells.entry(Self::key(p, tol)).or_default().push(k);
        }
        Self { tol, cells, points }
    }

    fn key(p: &Point3<f64>, tol: f64) -> [i64; 3] {
        [p.x, p.y, p.z].map(|v| (v / tol).floor() as i64)
    }

    fn find(&self, p: &Point3<f64>) -> Option<usize> {
        let [i, j, k] = Self::key(p, self.tol);
        for di in -1..=1 {
            for dj in -1..=1 {
                for dk in -1..=1 {
                    let Some(list) = self.cells.get(&[i + di, j + dj, k + dk]) else {
                        continue;
                    };
                    if let Some(&n) = list
                        .iter()
                        .find(|&&n| (self.points[n] - p).norm() <= self.tol)
                    {
                        return Some(n);
                    }
                }
            }
        }
        None
    }
}

/// Nodes of `elements` in the order of first appearance.
fn nodes_of(elements: &[[usize; 8]], mark: &mut [usize], tag: usize) -> Vec<usize> {
    let mut out = Vec::new();
    for e in elements {
        for &n in e {
            if mark[n] != tag {
                mark[n] = tag;
                out.push(n);
            }
        }
    }
    out
}

impl Decomposition {
    /// Splits the mesh and checks that every sector is the reference one turned.
    fn new(
        nodes: &[Point3<f64>],
        elements: &[[usize; 8]],
        fixed: &[usize],
        layout: &SectorLayout,
    ) -> Result<Self, FeError> {
        let count = layout.rotation.len();
        if layout.element_sector.len() != elements.len() {
            return Err(FeError::DimensionMismatch {
                what: "element sectors",
                expected: elements.len(),
                found: layout.element_sector.len(),
            });
        }
        let mut by_sector: Vec<Vec<[usize; 8]>> = vec![Vec::new(); count];
        for (e, &s) in elements.iter().zip(&layout.element_sector) {
            if s >= count {
                return Err(mismatch(s, format!("only {count} sectors have a rotation")));
            }
            by_sector[s].push(*e);
        }
        let reference = (0..count)
            .min_by(|&a, &b| {
                layout.rotation[a]
                    .abs()
                    .total_cmp(&layout.rotation[b].abs())
            })
            .ok_or_else(|| mismatch(0, "no sectors".into()))?;
        let mut mark = vec![NONE; nodes.len()];
        let mut sector_nodes = Vec::with_capacity(count);
        let mut shared = vec![0u8; nodes.len()];
        for (s, els) in by_sector.iter().enumerate() {
            let list = nodes_of(els, &mut mark, s);
            for &n in &list {
                shared[n] = shared[n].saturating_add(1);
            }
            sector_nodes.push(list);
        }
        let ref_global = &sector_nodes[reference];
        let scale = nodes.iter().fold(1.0f64, |m, p| m.max(p.coords.amax()));
        let index = PointIndex::new(ref_global.iter().map(|&g| nodes[g]).collect(), 1e-9 * scale);
        let mut local_of = vec![NONE; nodes.len()];
        for (k, &g) in ref_global.iter().enumerate() {
            local_of[g] = k;
        }
        let ref_elements: Vec<[usize; 8]> = by_sector[reference]
            .iter()
            .map(|e| e.map(|n| local_of[n]))
            .collect();
        let is_fixed = {
            let mut f = vec![false; nodes.len()];
            for &n in fixed {
                if n >= nodes.len() {
                    return Err(FeError::NodeOutOfRange {
                        what: "a fixed node",
                        node: n,
                        nodes: nodes.len(),
                    });
                }
                f[n] = true;
            }
            f
        };
        let element_set: std::collections::HashSet<[usize; 8]> =
            ref_elements.iter().copied().collect();
        let az = Vector3::z();
        let rotation: Vec<Matrix3<f64>> = layout
            .rotation
            .iter()
            .map(|a| rotation_about(&az, a - layout.rotation[reference]))
            .collect();
        let global: Vec<Vec<usize>> = (0..count)
            .into_par_iter()
            .map(|s| {
                let mut map = vec![NONE; ref_global.len()];
                let mut local = HashMap::with_capacity(sector_nodes[s].len());
                if sector_nodes[s].len() != ref_global.len() {
                    return Err(mismatch(
                        s,
                        format!(
                            "{} nodes against the reference's {}",
                            sector_nodes[s].len(),
                            ref_global.len()
                        ),
                    ));
                }
                for &g in &sector_nodes[s] {
                    let p = Point3::from(rotation[s].transpose() * nodes[g].coords);
                    let k = index
                        .find(&p)
                        .filter(|&k| map[k] == NONE)
                        .ok_or_else(|| mismatch(s, format!("node {g} has no image")))?;
                    if is_fixed[g] != is_fixed[ref_global[k]] {
                        return Err(mismatch(s, format!("node {g} is clamped differently")));
                    }
                    map[k] = g;
                    local.insert(g, k);
                }
                for e in &by_sector[s] {
                    if !element_set.contains(&e.map(|n| local[&n])) {
                        return Err(mismatch(s, format!("element {e:?} has no image")));
                    }
                }
                Ok(map)
            })
            .collect::<Result<_, _>>()?;
        let on_gamma: Vec<bool> = (0..ref_global.len())
            .map(|k| global.iter().any(|m| shared[m[k]] > 1))
            .collect();
        let mut home = vec![(NONE, NONE); nodes.len()];
        for (s, map) in global.iter().enumerate() {
            for (k, &g) in map.iter().enumerate() {
                if !on_gamma[k] {
                    home[g] = (s, k);
                }
            }
        }
        Ok(Self {
            nodes: ref_global.iter().map(|&g| nodes[g]).collect(),
            elements: ref_elements,
            fixed: ref_global
                .iter()
                .enumerate()
                .filter(|&(_, &g)| is_fixed[g])
                .map(|(k, _)| k)
                .collect(),
            global,
            rotation,
            on_gamma,
            home,
        })
    }
}

/// The reference sector's factor with $\Gamma$ last and the member's interface matrix.
pub struct SectorCondenser {
    dec: Decomposition,
    /// Equation of each reference dof (3 per local node), `None` when clamped.
    equation: Vec<Option<usize>>,
    chol: Cholesky,
    tree: PanelTree,
    /// Interior equations: the elimination positions before $\Gamma$'s.
    interior: usize,
    /// $\Gamma$ nodes (local) with the elimination positions (less `interior`) of their
    /// components.
    gamma_nodes: Vec<(usize, [Option<usize>; 3])>,
    /// Equation of $S$ of each global dof on $\Gamma$.
    s_equation: Vec<Option<usize>>,
    s_chol: Option<Cholesky>,
    s_condenser: FlankCondenser,
    blocks: Vec<ReachBlock>,
    block_sector: Vec<usize>,
    slots: Vec<(usize, usize)>,
    /// Free equations of the whole member.
    member_equations: usize,
}

impl SectorCondenser {
    /// Assembles and factors the reference sector of the member (`nodes`, `elements`
    /// clamped at `fixed`, split by `layout`) and its interface matrix.
    pub fn new(
        nodes: &[Point3<f64>],
        elements: &[[usize; 8]],
        fixed: &[usize],
        layout: &SectorLayout,
        material: &IsotropicElastic,
        kind: ElementKind,
    ) -> Result<Self, FeError> {
        let dec = Decomposition::new(nodes, elements, fixed, layout)?;
        let constraints: Vec<Dirichlet> = dec
            .fixed
            .iter()
            .flat_map(|&n| Dirichlet::fix_node(n))
            .collect();
        let system = assemble(&dec.nodes, &dec.elements, material, kind, &constraints)?;
        let order =
            nested_dissection(&dec.nodes, &dec.elements, NestedDissectionParams::default())?;
        let (inner, gamma): (Vec<usize>, Vec<usize>) =
            order.iter().partition(|&&k| !dec.on_gamma[k]);
        let node_order: Vec<usize> = inner.iter().chain(&gamma).copied().collect();
        let perm = FillPermutation::from_node_order(&node_order, &system.equation)?;
        let free = |k: &usize| {
            (0..3)
                .filter(|c| system.equation[3 * k + c].is_some())
                .count()
        };
        let n = system.equations();
        let interior = n - gamma.iter().map(free).sum::<usize>();
        let chol = SymbolicCholesky::analyze_with(&system.stiffness, Ordering::Custom(&perm))?
            .factor(&system.stiffness)?;
        let equation = system.equation;
        drop(system.stiffness);
        let tree = PanelTree::new(&chol);
        let inv = perm.inverse();
        let gamma_nodes: Vec<(usize, [Option<usize>; 3])> = gamma
            .iter()
            .map(|&k| {
                (
                    k,
                    [0, 1, 2].map(|c| equation[3 * k + c].map(|e| inv[e] - interior)),
                )
            })
            .collect();
        let fixed_count = {
            let mut f = vec![false; nodes.len()];
            fixed.iter().for_each(|&n| f[n] = true);
            f.iter().filter(|&&x| x).count()
        };
        let mut out = Self {
            s_equation: Vec::new(),
            s_chol: None,
            s_condenser: FlankCondenser::default(),
            blocks: Vec::new(),
            block_sector: Vec::new(),
            slots: Vec::new(),
            member_equations: 3 * (nodes.len() - fixed_count),
            dec,
            equation,
            chol,
            tree,
            interior,
            gamma_nodes,
        };
        out.interface(nodes.len())?;
        Ok(out)
    }

    /// Numbers the global $\Gamma$ dofs, assembles $S = \sum_s Q_s S^{(0)} Q_s^\top$ and
    /// factors it.
    fn interface(&mut self, member_nodes: usize) -> Result<(), FeError> {
        let mut s_equation = vec![None; 3 * member_nodes];
        let mut next = 0;
        // Per sector: the S equation of each (gamma node, component).
        let mut sector_eq: Vec<Vec<[Option<usize>; 3]>> = Vec::new();
        for map in &self.dec.global {
            let eqs = self
                .gamma_nodes
                .iter()
                .map(|&(k, pos)| {
                    let g = map[k];
                    [0, 1, 2].map(|c| {
                        pos[c].map(|_| {
                            *s_equation[3 * g + c].get_or_insert_with(|| {
                                next += 1;
                                next - 1
                            })
                        })
                    })
                })
                .collect();
            sector_eq.push(eqs);
        }
        self.s_equation = s_equation;
        if next == 0 {
            return Ok(());
        }
        let ng = self.chol.equations() - self.interior;
        let l = self.tree.trailing_block(&self.chol, self.interior);
        let mut s0 = Mat::<f64>::zeros(ng, ng);
        tri_matmul(
            s0.as_mut(),
            BlockStructure::TriangularLower,
            Accum::Replace,
            l.as_ref(),
            BlockStructure::TriangularLower,
            l.as_ref().transpose(),
            BlockStructure::TriangularUpper,
            1.0,
            get_global_parallelism(),
        );
        drop(l);
        let s0_at = |i: usize, j: usize| if i >= j { s0[(i, j)] } else { s0[(j, i)] };
        // Upper pattern: column j holds the rows <= j of every sector clique holding j.
        let mut cliques_of: Vec<Vec<usize>> = vec![Vec::new(); next];
        let mut clique_rows: Vec<Vec<usize>> = Vec::new();
        for (s, eqs) in sector_eq.iter().enumerate() {
            let mut rows: Vec<usize> = eqs.iter().flatten().flatten().copied().collect();
            rows.sort_unstable();
            for &e in &rows {
                cliques_of[e].push(s);
            }
            clique_rows.push(rows);
        }
        let mut col_ptr = vec![0usize];
        let mut row_idx = Vec::new();
        for (j, cl) in cliques_of.iter().enumerate() {
            let mut rows: Vec<usize> = cl
                .iter()
                .flat_map(|&s| clique_rows[s].iter().copied().take_while(|&r| r <= j))
                .collect();
            rows.sort_unstable();
            rows.dedup();
            row_idx.extend(rows);
            col_ptr.push(row_idx.len());
        }
        let mut values = vec![0.0; row_idx.len()];
        let position = |i: usize, j: usize| {
            let (lo, hi) = (col_ptr[j], col_ptr[j + 1]);
            lo + row_idx[lo..hi].partition_point(|&r| r < i)
        };
        for (s, eqs) in sector_eq.iter().enumerate() {
            let r = &self.dec.rotation[s];
            for (b, eb) in eqs.iter().enumerate() {
                let pb = self.gamma_nodes[b].1;
                for (a, ea) in eqs.iter().enumerate() {
                    let pa = self.gamma_nodes[a].1;
                    let mut block = Matrix3::zeros();
                    for (x, px) in pa.iter().enumerate() {
                        for (y, py) in pb.iter().enumerate() {
                            if let (Some(i), Some(k)) = (px, py) {
                                block[(x, y)] = s0_at(*i, *k);
                            }
                        }
                    }
                    let rot = r * block * r.transpose();
                    for (y, j) in eb.iter().enumerate() {
                        let Some(j) = *j else { continue };
                        for (x, i) in ea.iter().enumerate() {
                            if let Some(i) = *i
                                && i <= j
                            {
                                values[position(i, j)] += rot[(x, y)];
                            }
                        }
                    }
                }
            }
        }
        drop(s0);
        let symbolic = SymbolicSparseColMat::new_checked(next, next, col_ptr, None, row_idx);
        let s = SparseColMat::new(symbolic, values);
        let chol = SymbolicCholesky::analyze(&s)?.factor(&s)?;
        self.s_condenser = FlankCondenser::for_factor(&chol);
        self.s_chol = Some(chol);
        Ok(())
    }

    /// The elimination position of each sector equation (`None`: no permutation).
    fn elimination_positions(&self) -> Option<Vec<usize>> {
        self.chol
            .symbolic()
            .faer_symbolic()
            .perm()
            .map(|p| p.arrays().1.to_vec())
    }

    /// Free equations of the whole member (the monolithic model's).
    pub fn member_equations(&self) -> usize {
        self.member_equations
    }

    /// Stored entries of the sector's and the interface's factors.
    pub fn nnz_l(&self) -> usize {
        self.chol.nnz_l() + self.s_chol.as_ref().map_or(0, Cholesky::nnz_l)
    }

    /// Values held in the kept blocks of $W$ (both parts; 8 bytes each).
    pub fn stored_values(&self) -> usize {
        self.blocks
            .iter()
            .map(ReachBlock::stored_values)
            .sum::<usize>()
            + self.s_condenser.stored_values()
    }

    /// Adds one column per node ($\mathbf n_j$ on the node's free dofs; `nodes` of the
    /// member mesh) and returns the compliance between every column (those added
    /// before, then these) and the new ones (mm/N), as
    /// [`FlankCondenser::add`] on the monolithic model.
    pub fn add(
        &mut self,
        nodes: &[usize],
        directions: &[Vector3<f64>],
    ) -> Result<DMatrix<f64>, FeError> {
        check_directions(nodes, directions)?;
        let member_nodes = self.dec.home.len();
        let inv = self.elimination_positions();
        // Interior columns (sector, elimination-ordered entries), Γ columns NONE.
        let mut cols: Vec<(usize, Vec<(usize, f64)>)> = Vec::with_capacity(nodes.len());
        for (&g, d) in nodes.iter().zip(directions) {
            if g >= member_nodes {
                return Err(FeError::NodeOutOfRange {
                    what: "a compliance node",
                    node: g,
                    nodes: member_nodes,
                });
            }
            let (s, k) = self.dec.home[g];
            if s == NONE {
                cols.push((NONE, Vec::new()));
                continue;
            }
            let dl = self.dec.rotation[s].transpose() * d;
            let col = (0..3)
                .filter_map(|c| {
                    self.equation[3 * k + c].map(|e| (inv.as_ref().map_or(e, |p| p[e]), dl[c]))
                })
                .collect();
            cols.push((s, col));
        }
        let mut order: Vec<usize> = (0..cols.len()).collect();
        let key = |j: usize| {
            let (s, c) = &cols[j];
            (*s, c.iter().map(|e| e.0).min().unwrap_or(NONE), j)
        };
        order.sort_by_key(|&j| key(j));
        let mut chunks: Vec<&[usize]> = Vec::new();
        for group in order.chunk_by(|&a, &b| cols[a].0 == cols[b].0) {
            chunks.extend(group.chunks(CONDENSE_BLOCK));
        }
        let results: Vec<(ReachBlock, Mat<f64>)> = chunks
            .par_iter()
            .map(|chunk| {
                self.tree.substitute(
                    &self.chol,
                    chunk.iter().map(|&j| &cols[j].1[..]),
                    self.interior,
                )
            })
            .collect();
        let first_block = self.blocks.len();
        let first_slot = self.slots.len();
        let mut new_slots = vec![(0, 0); nodes.len()];
        let mut r_cols: Vec<Vec<(usize, f64)>> = vec![Vec::new(); nodes.len()];
        for (b, (chunk, (block, gamma))) in chunks.iter().zip(results).enumerate() {
            for (q, &j) in chunk.iter().enumerate() {
                new_slots[j] = (first_block + b, q);
                r_cols[j] = self.interface_column(cols[j].0, &gamma, q, nodes[j], &directions[j]);
            }
            self.block_sector.push(cols[chunk[0]].0);
            self.blocks.push(block);
        }
        self.slots.extend(new_slots);
        let sector = &self.block_sector;
        let mut c = compliance_to_new(
            &self.blocks,
            &self.slots,
            (first_block, first_slot),
            |a, b| sector[a] == sector[b] && sector[a] != NONE,
        );
        if let Some(s_chol) = &self.s_chol {
            c += self.s_condenser.add_columns(s_chol, &r_cols)?;
        }
        Ok(c)
    }

    /// $r = b_\Gamma - Q_s L_{\Gamma I} W_I$ of column `q` of a block of sector `s`
    /// (`gamma` the substitution's $\Gamma$ rows, $-L_{\Gamma I}W_I$), as $S$ equations;
    /// for a node on $\Gamma$ (`s` = NONE) the direction on its own dofs.
    fn interface_column(
        &self,
        s: usize,
        gamma: &Mat<f64>,
        q: usize,
        node: usize,
        direction: &Vector3<f64>,
    ) -> Vec<(usize, f64)> {
        let eq = |g: usize, c: usize| self.s_equation.get(3 * g + c).copied().flatten();
        if s == NONE {
            return (0..3)
                .filter_map(|c| eq(node, c).map(|e| (e, direction[c])))
                .collect();
        }
        let r = &self.dec.rotation[s];
        let mut out = Vec::with_capacity(3 * self.gamma_nodes.len());
        for &(k, pos) in &self.gamma_nodes {
            let v = Vector3::from_fn(|c, _| pos[c].map_or(0.0, |p| gamma[(p, q)]));
            let v = r * v;
            let g = self.dec.global[s][k];
            for c in 0..3 {
                if let Some(e) = eq(g, c) {
                    out.push((e, v[c]));
                }
            }
        }
        out
    }
}
