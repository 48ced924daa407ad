//! Fill-reducing orderings for the sparse Cholesky of [`super::solve`]: geometric
//! nested dissection on the node coordinates, passed to faer as a custom permutation.
//!
//! faer 0.24 offers AMD, the identity or a caller's permutation. AMD is a local greedy
//! rule; on 3-D solid meshes the *nested dissection* of George (1973, "Nested
//! dissection of a regular finite element mesh", SIAM J. Numer. Anal. 10) and its
//! generalisation to graphs with small separators by Lipton, Rose & Tarjan (1979,
//! "Generalized nested dissection", SIAM J. Numer. Anal. 16) gives much less fill and
//! fewer flops: eliminating a separator *last* keeps the two halves it splits from ever
//! filling into each other, and applying this recursively gives
//! $O(n^{4/3})$ fill and $O(n^2)$ work on a 3-D grid of $n$ nodes.
//!
//! The algorithm ([`nested_dissection`]), on the node graph (two nodes adjacent when they
//! share an element):
//! 1. A set $S$ of at most `leaf_size` nodes is a leaf: its nodes are ordered by faer's
//!    approximate minimum degree (Amestoy, Davis & Duff 1996) on the node graph induced
//!    by $S$ (the usual hybrid: dissection above, minimum degree in the leaves).
//! 2. Otherwise $S$ is cut in the order of one of five coordinates: $x$, $y$, $z$ (ties
//!    broken by the other two, by decreasing extent, then the node index), the arc
//!    length about the $z$ axis (the angle from the mesh's mean direction times the
//!    mean radius) and the radius from it. Both members' axes are $z$ in their own
//!    frames, so the last two cut between teeth and across the rim, where a plane of a
//!    curved sector crosses whole sections. For each coordinate every cut position
//!    leaving at least `MIN_SHARE` (30 %) of $S$ on either side is scored at once
//!    (difference arrays over the ranks of each node's neighbours) by $s/(4f(1-f))^2$,
//!    $s$ the smaller one-sided boundary and $f$ the lower share; the best is kept.
//! 3. That cut's separator $C$ is the minimum vertex cover of the bipartite graph of the
//!    edges between the two halves $A$ and $B$ (`vertex_cover`: Hopcroft-Karp and
//!    König, the edge-to-vertex separator step of graph partitioners such as METIS),
//!    never larger than either one-sided boundary and thinner where the cut runs
//!    obliquely through the hexahedra. Removing $C$ leaves no edge between
//!    $A \setminus C$ and $B \setminus C$. Of the five coordinates the one whose
//!    refined separator costs least is used.
//! 4. The order of $S$ is the order of $A \setminus C$, then of $B \setminus C$ (both
//!    recursively, the two in parallel with `rayon::join`), then $C$ (lexicographic).
//!
//! On the seed meshes (5 teeth, 51 x 81 x 4, `examples/ordering_seed_density.rs`) steps
//! 2-3 cut the Cholesky flops from $7.96\cdot10^{12}$ (pinion, median cuts of $x, y, z$
//! with one-sided separators; AMD $1.32\cdot10^{12}$) to $8.8\cdot10^{11}$ and from
//! $1.30\cdot10^{12}$ (face gear; AMD $3.15\cdot10^{12}$) to $9.0\cdot10^{11}$, nnz(L)
//! from $5.5\cdot10^8$ (the better of AMD and the old dissection, each member) to
//! $4.5\cdot10^8$ each.
//!
//! The node order is expanded to an equation order ([`FillPermutation::from_node_order`]):
//! the free dofs of each node, in component order, through the
//! [`super::LinearSystem::equation`] numbering (constrained dofs are skipped). The result
//! depends only on the mesh: the parallel halves never share nodes and their orders are
//! concatenated in a fixed order, so it is the same for every thread count.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::sparse::SymbolicSparseColMatRef;
use faer::sparse::linalg::amd;
use nalgebra::Point3;
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering as AtomicOrdering};

use super::FeError;
use super::node_graph::NodeGraph;

mod vertex_cover;
use vertex_cover::min_vertex_cover;

/// Parameters of [`nested_dissection`] (faer style: `Default` gives the tuned values).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct NestedDissectionParams {
    /// Node sets of at most this many nodes are not split further (at least 1).
    pub leaf_size: usize,
    /// Node sets of at least this many nodes split their two halves in parallel.
    pub parallel_threshold: usize,
}

impl Default for NestedDissectionParams {
    fn default() -> Self {
        Self {
            leaf_size: 256,
            parallel_threshold: 4096,
        }
    }
}

/// An elimination order of the equations: `forward[k]` is the equation eliminated
/// `k`-th, `inverse[forward[k]] == k` (faer's `Perm` arrays).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FillPermutation {
    forward: Vec<usize>,
    inverse: Vec<usize>,
}

impl FillPermutation {
    /// The permutation whose `k`-th eliminated equation is `forward[k]`; fails with
    /// [`FeError::InvalidPermutation`] unless `forward` holds each of `0..len` once.
    pub fn new(forward: Vec<usize>) -> Result<Self, FeError> {
        let n = forward.len();
        let mut inverse = vec![usize::MAX; n];
        for (k, &e) in forward.iter().enumerate() {
            if e >= n || inverse[e] != usize::MAX {
                return Err(FeError::InvalidPermutation {
                    len: n,
                    entry: e,
                    position: k,
                });
            }
            inverse[e] = k;
        }
        Ok(Self { forward, inverse })
    }

    /// Expands a node elimination order to the equations: the free dofs of each node
    /// (components x, y, z) through `equation` (`equation[3 node + c]`, `None` when
    /// constrained). Every node must appear once in `node_order` and the free dofs must
    /// be numbered `0..equations` ([`FeError::InvalidPermutation`] otherwise).
    pub fn from_node_order(
        node_order: &[usize],
        equation: &[Option<usize>],
    ) -> Result<Self, FeError> {
        let nodes = equation.len() / 3;
        let mut forward = Vec::with_capacity(equation.len());
        let mut seen = vec![false; nodes];
        for (position, &n) in node_order.iter().enumerate() {
            if n >= nodes || seen[n] {
                return Err(FeError::InvalidPermutation {
                    len: nodes,
                    entry: n,
                    position,
                });
            }
            seen[n] = true;
            forward.extend((0..3).filter_map(|c| equation[3 * n + c]));
        }
        if let Some(n) = seen.iter().position(|s| !s) {
            return Err(FeError::InvalidPermutation {
                len: nodes,
                entry: n,
                position: node_order.len(),
            });
        }
        Self::new(forward)
    }

    /// Number of equations.
    pub fn len(&self) -> usize {
        self.forward.len()
    }

    /// Whether there are no equations.
    pub fn is_empty(&self) -> bool {
        self.forward.is_empty()
    }

    /// `forward[k]`: the equation eliminated `k`-th.
    pub fn forward(&self) -> &[usize] {
        &self.forward
    }

    /// `inverse[e]`: the elimination step of equation `e`.
    pub fn inverse(&self) -> &[usize] {
        &self.inverse
    }
}

struct Dissection {
    /// Per node: x, y, z, the arc length about the z axis (angle from the mesh's mean
    /// direction times the mean radius) and the radius from the z axis (mm).
    keys: Vec<[f64; 5]>,
    graph: NodeGraph,
    /// Id of the tree set a node was last assigned to (heap numbering: the root is 1,
    /// the halves of set `r` are `2r` and `2r + 1`). Only the task owning a node writes
    /// its label; ids are unique, so a neighbour outside the current set never matches.
    label: Vec<AtomicU64>,
    /// A node's rank in the order of the cut being scored (written by its set's task).
    rank: Vec<AtomicUsize>,
    params: NestedDissectionParams,
}

impl Dissection {
    /// The cut coordinates of `set`: the cartesian axes by decreasing extent, then the
    /// arc length (3) and the radius (4).
    fn axes(&self, set: &[usize]) -> [usize; 5] {
        let mut lo = [f64::INFINITY; 5];
        let mut hi = [f64::NEG_INFINITY; 5];
        for &n in set {
            let p = self.keys[n];
            for c in 0..5 {
                lo[c] = lo[c].min(p[c]);
                hi[c] = hi[c].max(p[c]);
            }
        }
        let ext = |c: usize| {
            let e = hi[c] - lo[c];
            if e.is_finite() { e } else { 0.0 }
        };
        let mut cart = [0, 1, 2];
        cart.sort_by(|&a, &b| ext(b).total_cmp(&ext(a)).then(a.cmp(&b)));
        [cart[0], cart[1], cart[2], 3, 4]
    }

    /// Order by coordinate `primary`, ties by the cartesian axes `cart`, then index.
    fn key_cmp(&self, primary: usize, cart: [usize; 3], a: usize, b: usize) -> std::cmp::Ordering {
        let (p, q) = (&self.keys[a], &self.keys[b]);
        p[primary]
            .total_cmp(&q[primary])
            .then(p[cart[0]].total_cmp(&q[cart[0]]))
            .then(p[cart[1]].total_cmp(&q[cart[1]]))
            .then(p[cart[2]].total_cmp(&q[cart[2]]))
            .then(a.cmp(&b))
    }

    fn sorted(&self, mut set: Vec<usize>) -> Vec<usize> {
        let a = self.axes(&set);
        let cart = [a[0], a[1], a[2]];
        set.sort_unstable_by(|&x, &y| self.key_cmp(cart[0], cart, x, y));
        set
    }

    /// A leaf: faer's AMD on the node graph induced by `set` (lexicographic order if
    /// AMD fails, e.g. out of memory).
    fn leaf(&self, set: Vec<usize>) -> Vec<usize> {
        let set = self.sorted(set);
        let n = set.len();
        let mut by_node: Vec<(usize, usize)> =
            set.iter().enumerate().map(|(i, &v)| (v, i)).collect();
        by_node.sort_unstable();
        let local = |v: usize| {
            by_node
                .binary_search_by(|&(w, _)| w.cmp(&v))
                .ok()
                .map(|k| by_node[k].1)
        };
        let mut col_ptr = Vec::with_capacity(n + 1);
        let mut row_idx = Vec::new();
        col_ptr.push(0);
        for &v in &set {
            let j = local(v).unwrap_or(0);
            let mut rows: Vec<usize> = self
                .graph
                .neighbours(v)
                .iter()
                .filter_map(|&w| local(w))
                .filter(|&i| i < j)
                .collect();
            rows.sort_unstable();
            row_idx.extend(rows);
            col_ptr.push(row_idx.len());
        }
        // Valid by construction: column pointers nondecreasing, rows sorted and < n.
        let pattern = SymbolicSparseColMatRef::new_checked(n, n, &col_ptr, None, &row_idx);
        let (mut perm, mut perm_inv) = (vec![0usize; n], vec![0usize; n]);
        let Ok(mut mem) = MemBuffer::try_new(amd::order_scratch::<usize>(n, row_idx.len())) else {
            return set;
        };
        match amd::order(
            &mut perm,
            &mut perm_inv,
            pattern,
            amd::Control::default(),
            MemStack::new(&mut mem),
        ) {
            Ok(_) => perm.iter().map(|&k| set[k]).collect(),
            Err(_) => set,
        }
    }

    /// The best cut of `set` (all labelled `id`) in the order of coordinate `primary`:
    /// the split position among the middle [`MIN_SHARE`]..`1 - MIN_SHARE` of the order
    /// with the smallest cost $s/(4f(1-f))^2$, $s$ the smaller one-sided boundary (the
    /// nodes of one half with a neighbour in the other) and $f$ the lower half's share.
    /// All positions are scored at once: node $v$ of rank $r$ whose neighbours in the set
    /// reach ranks $lo..hi$ is on the lower boundary for the cuts $r < mid \le hi$ and on
    /// the upper one for $lo < mid \le r$ (difference arrays over $mid$).
    fn cut_along(&self, set: &[usize], id: u64, key: (usize, [usize; 3])) -> Cut {
        let (primary, cart) = key;
        let mut order = set.to_vec();
        order.sort_unstable_by(|&a, &b| self.key_cmp(primary, cart, a, b));
        for (r, &v) in order.iter().enumerate() {
            self.rank[v].store(r, AtomicOrdering::Relaxed);
        }
        let n = order.len();
        let (mut lower, mut upper) = (vec![0i64; n + 2], vec![0i64; n + 2]);
        for (r, &v) in order.iter().enumerate() {
            let (mut lo, mut hi) = (r, r);
            for &w in self.graph.neighbours(v) {
                if self.label[w].load(AtomicOrdering::Relaxed) == id {
                    let q = self.rank[w].load(AtomicOrdering::Relaxed);
                    lo = lo.min(q);
                    hi = hi.max(q);
                }
            }
            if hi > r {
                lower[r + 1] += 1;
                lower[hi + 1] -= 1;
            }
            if lo < r {
                upper[lo + 1] += 1;
                upper[r + 1] -= 1;
            }
        }
        let first = ((n as f64 * MIN_SHARE).ceil() as usize).clamp(1, n - 1);
        let last = ((n as f64 * (1.0 - MIN_SHARE)).floor() as usize).clamp(first, n - 1);
        let (mut on_lower, mut on_upper) = (0i64, 0i64);
        let mut best = (f64::INFINITY, first);
        for mid in 1..=last {
            on_lower += lower[mid];
            on_upper += upper[mid];
            if mid >= first {
                let cost = cut_cost(on_lower.min(on_upper) as usize, mid, n);
                if cost < best.0 {
                    best = (cost, mid);
                }
            }
        }
        Cut { order, mid: best.1 }
    }

    /// Labels the halves of `cut` `lo_id` and `hi_id` and returns its separator: the
    /// smallest set of nodes covering every edge between the halves
    /// ([`min_vertex_cover`] of the boundary's bipartite graph), never larger than
    /// either half's boundary layer, ascending.
    fn separator(&self, cut: &Cut, lo_id: u64, hi_id: u64) -> Vec<usize> {
        self.label_halves(cut, lo_id, hi_id);
        let (lower, upper) = cut.order.split_at(cut.mid);
        let across = |n: usize, other: u64| {
            self.graph
                .neighbours(n)
                .iter()
                .copied()
                .filter(move |&m| self.label[m].load(AtomicOrdering::Relaxed) == other)
        };
        let boundary = |half: &[usize], other: u64| {
            let mut b: Vec<usize> = half
                .iter()
                .copied()
                .filter(|&n| across(n, other).next().is_some())
                .collect();
            b.sort_unstable();
            b
        };
        let (left, right) = (boundary(lower, hi_id), boundary(upper, lo_id));
        let edges: Vec<Vec<usize>> = left
            .iter()
            .map(|&n| {
                across(n, hi_id)
                    .filter_map(|m| right.binary_search(&m).ok())
                    .collect()
            })
            .collect();
        let (cover_left, cover_right) = min_vertex_cover(&edges, right.len());
        let mut separator: Vec<usize> = cover_left.into_iter().map(|i| left[i]).collect();
        separator.extend(cover_right.into_iter().map(|j| right[j]));
        separator.sort_unstable();
        separator
    }

    /// Labels the lower half of `cut` `lo_id` and the upper half `hi_id`.
    fn label_halves(&self, cut: &Cut, lo_id: u64, hi_id: u64) {
        let (lower, upper) = cut.order.split_at(cut.mid);
        for &n in lower {
            self.label[n].store(lo_id, AtomicOrdering::Relaxed);
        }
        for &n in upper {
            self.label[n].store(hi_id, AtomicOrdering::Relaxed);
        }
    }

    /// The elimination order of `set` (tree id `id`, its nodes labelled `id`).
    fn order(&self, set: Vec<usize>, id: u64) -> Vec<usize> {
        if set.len() <= self.params.leaf_size.max(1) || id >= 1 << 62 {
            return self.leaf(set);
        }
        // Each coordinate's best cut, refined to its smallest separator; the one of
        // least cost is kept (on thin curved bodies the longest axis of the bounding box
        // can run along the body, and its cut crosses a whole section).
        let axes = self.axes(&set);
        let (lo_id, hi_id) = (2 * id, 2 * id + 1);
        let mut best: Option<(f64, Cut, Vec<usize>)> = None;
        for k in 0..5 {
            let key = if k < 3 {
                (axes[k], [axes[k], axes[(k + 1) % 3], axes[(k + 2) % 3]])
            } else {
                (axes[k], [axes[0], axes[1], axes[2]])
            };
            let cut = self.cut_along(&set, id, key);
            let separator = self.separator(&cut, lo_id, hi_id);
            let cost = cut_cost(separator.len(), cut.mid, set.len());
            for &n in &set {
                self.label[n].store(id, AtomicOrdering::Relaxed);
            }
            if best.as_ref().is_none_or(|(c, _, _)| cost < *c) {
                best = Some((cost, cut, separator));
            }
        }
        let Some((_, cut, separator)) = best else {
            return self.leaf(set);
        };
        self.label_halves(&cut, lo_id, hi_id);
        for &n in &separator {
            self.label[n].store(SEPARATED, AtomicOrdering::Relaxed);
        }
        let in_separator = |n: &usize| separator.binary_search(n).is_ok();
        let (lower, upper) = cut.order.split_at(cut.mid);
        let lower: Vec<usize> = lower.iter().copied().filter(|n| !in_separator(n)).collect();
        let upper: Vec<usize> = upper.iter().copied().filter(|n| !in_separator(n)).collect();
        let (a, b) = if lower.len() + upper.len() >= self.params.parallel_threshold {
            rayon::join(|| self.order(lower, lo_id), || self.order(upper, hi_id))
        } else {
            (self.order(lower, lo_id), self.order(upper, hi_id))
        };
        let mut out = a;
        out.extend(b);
        out.extend(self.sorted(separator));
        out
    }
}

/// The label of separator nodes: no set has it (the root set is 1).
const SEPARATED: u64 = 0;

/// The smallest share of a set either half of a cut may take.
const MIN_SHARE: f64 = 0.3;

/// The cost of a cut with a separator of `size` nodes at position `mid` of `n`:
/// $s/(4f(1-f))^2$, $f = mid/n$. Unbalanced cuts deepen the dissection tree; the squared
/// balance factor gave the fewest factorization flops of the forms tried on the seed
/// meshes ($s/(4f(1-f))$, $s/(2\min(f, 1-f))$, $s/\sqrt{4f(1-f)}$).
fn cut_cost(size: usize, mid: usize, n: usize) -> f64 {
    let f = mid as f64 / n as f64;
    size as f64 / (4.0 * f * (1.0 - f)).powi(2)
}

/// A candidate cut: the set in one coordinate's order, split before `mid`.
struct Cut {
    order: Vec<usize>,
    mid: usize,
}

/// Geometric nested dissection of a hexahedral mesh (see the module doc): the node
/// elimination order, a permutation of `0..nodes.len()`.
///
/// Fails with [`FeError::NodeOutOfRange`] when an element names a missing node.
pub fn nested_dissection(
    nodes: &[Point3<f64>],
    elements: &[[usize; 8]],
    params: NestedDissectionParams,
) -> Result<Vec<usize>, FeError> {
    let graph = NodeGraph::new(nodes.len(), elements)?;
    let (mut cx, mut cy, mut rbar) = (0.0, 0.0, 0.0);
    for p in nodes {
        cx += p.x;
        cy += p.y;
        rbar += p.x.hypot(p.y);
    }
    let count = nodes.len().max(1) as f64;
    rbar /= count;
    let phi0 = cy.atan2(cx);
    let keys = nodes
        .iter()
        .map(|p| {
            let r = p.x.hypot(p.y);
            let mut a = p.y.atan2(p.x) - phi0;
            a = (a + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI;
            [p.x, p.y, p.z, a * rbar, r]
        })
        .collect();
    let d = Dissection {
        keys,
        graph,
        label: (0..nodes.len()).map(|_| AtomicU64::new(1)).collect(),
        rank: (0..nodes.len()).map(|_| AtomicUsize::new(0)).collect(),
        params,
    };
    Ok(d.order((0..nodes.len()).collect(), 1))
}

/// Nested dissection of the mesh expanded to the free equations of `equation`
/// ([`super::LinearSystem::equation`]): the permutation to pass to
/// [`super::SymbolicCholesky::analyze_with`].
pub fn nested_dissection_permutation(
    nodes: &[Point3<f64>],
    elements: &[[usize; 8]],
    equation: &[Option<usize>],
    params: NestedDissectionParams,
) -> Result<FillPermutation, FeError> {
    if equation.len() != 3 * nodes.len() {
        return Err(FeError::DimensionMismatch {
            what: "dof numbering (3 per node)",
            expected: 3 * nodes.len(),
            found: equation.len(),
        });
    }
    let order = nested_dissection(nodes, elements, params)?;
    FillPermutation::from_node_order(&order, equation)
}
