//! Vijayakar's half-space correction of the FE compliance of a contact grid
//! (Int. J. Numer. Methods Eng. 31 (1991) 525-545; `shared/reference/loaded-contact.md`),
//! the part that does not depend on which drive the grid belongs to; used by the
//! face-gear LTCA ([`crate::ltca`]) and the spur LTCA's contact grid
//! ([`crate::cylindrical::ltca`]).
//!
//! A force $F_j$ at grid point $j$ loads a member through the four nodes $a$ of its
//! flank face with the bilinear weights $v_{ja}$. The FE model alone gives the gap
//! change $\sum_j A^{FE}_{ij}F_j$, $A^{FE}_{ij} = \sum_m \sum_{ab} v^{(m)}_{ia}
//! v^{(m)}_{jb}C^{(m)}_{ab}$, which cannot resolve a contact a fraction of an element
//! wide. The correction adds the half-space response of the actual pressure cells and
//! removes the half-space response of the same load as the FE discretisation applies it:
//! $$A_{ij} = A^{FE}_{ij} + \sum_{m=1,2}\Big(c_m H_{ij} - c_m\sum_{ab} v^{(m)}_{ia}
//! v^{(m)}_{jb} B^{(m)}_{ab}\Big),\qquad c_m = \frac{1-\nu_m^2}{E_m},$$
//! where $H_{ij}$ is Love's rectangle solution at the centre of cell $i$ for a unit
//! force spread over cell $j$ ([`UniformGridInfluence`], the grid's cells
//! $\Delta\xi\times\Delta\eta$ in the band's tangent plane; Johnson, *Contact
//! Mechanics*, eq. 3.25) and $B_{ab}$ the half-space displacement at node $a$ under a
//! unit force spread over the tributary patch of node $b$: the quarters of its flank
//! faces, each taken as the rectangle between the node and the face centre in the
//! band's tangent plane. Far from the load both terms tend to $c/(\pi r)$ and cancel, so
//! the correction is local; near it the fine term resolves what the FE mesh cannot.
//! Both half-space terms act only within one band (one tooth pair: different teeth
//! interact through the FE model alone).
//!
//! Each model supplies its grid (the points' nodes, weights, band and cell indices) and
//! the projection of a node on its band's tangent plane.
//!
//! ## Entries computed when first used
//! A solve reads $D = C - c\,B$ (symmetrised, $\tfrac12(D_{ab} + D_{ba})$) only
//! between the nodes of the grid points below its cutoff, a fraction of the grid's, and
//! $B$ costs 32 inverse hyperbolic sines per node pair. [`MemberCoupling`] holds $C$ and
//! the patches, and computes an entry of $D$ (both of $D_{ab}$, $D_{ba}$) the first time
//! a solve needs it, keeping it for the solves that follow (the next wear stage's). An
//! entry is the same expression in the same order whenever it is computed, so the
//! compliance is the one computed for every pair at once, to the bit (the test keeps
//! that construction as the reference), whatever the order of the solves or the
//! thread count.

use std::collections::HashMap;
use std::sync::{Mutex, PoisonError};

use nalgebra::DMatrix;

use super::{CompliancePool, FlankSet};
use crate::contact::{UniformGridInfluence, love_rectangle};

/// One member's nodes used at a position and their corrected compliance, each entry
/// computed when a solve first needs it (module doc).
#[derive(Debug)]
pub(crate) struct MemberCoupling {
    /// Mesh node ids, local order.
    pub nodes: Vec<usize>,
    /// Each grid point's four nodes as local indices.
    pub local: Vec<[usize; 4]>,
    /// The local nodes' patches and $c$ when the correction is on.
    correction: Option<(Vec<Patch>, f64)>,
    entries: Mutex<Entries>,
}

/// The compliance over the local nodes as computed so far.
#[derive(Debug)]
struct Entries {
    /// $C$ (mm/N), each entry replaced by $D$ once computed.
    d: DMatrix<f64>,
    /// Whether entry $(a, b)$ holds $D$ (column-major, as `d`).
    done: Vec<bool>,
}

/// A node's position in its band's tangent plane and its tributary patch.
#[derive(Debug)]
struct Patch {
    band: usize,
    at: (f64, f64),
    /// Rectangles: centre, half-widths.
    quarters: Vec<((f64, f64), (f64, f64))>,
    area: f64,
}

/// One member as the correction sees it.
pub(crate) struct MemberGrid<'a> {
    pub flanks: &'a FlankSet,
    pub pool: &'a CompliancePool,
    /// Each grid point's four nodes of this member and its band.
    pub points: &'a [([usize; 4], usize)],
    /// The tangent-plane coordinates $(\xi, \eta)$ (mm) of mesh node `node` in band
    /// `band`.
    pub plane: &'a (dyn Fn(usize, usize) -> (f64, f64) + Sync),
    /// $c = (1 - \nu^2)/E$ (1/MPa).
    pub modulus: f64,
}

/// The member's FE compliance over the nodes of the grid, with $-c\,B$ when
/// `half_space` (the correction) is on, its entries computed when first used.
///
/// # Panics
/// When the pool has no column of a grid node (the caller ensures them first).
pub(crate) fn member_coupling(input: &MemberGrid<'_>, half_space: bool) -> MemberCoupling {
    let (nodes, node_band, index, local) = local_nodes(input.points);
    let n = nodes.len();
    let slots: Vec<usize> = nodes
        .iter()
        .map(|&k| {
            input
                .pool
                .slot(k)
                .expect("pool columns ensured for every grid node")
        })
        .collect();
    let d = DMatrix::from_fn(n, n, |r, c| input.pool.at(slots[r], slots[c]));
    let correction =
        half_space.then(|| (patches(input, &nodes, &node_band, &index), input.modulus));
    MemberCoupling {
        nodes,
        local,
        correction,
        entries: Mutex::new(Entries {
            d,
            done: vec![!half_space; n * n],
        }),
    }
}

/// The local nodes of the grid points in first-use order (mesh ids, bands, the index
/// of a mesh id) and each point's four nodes as local indices.
type LocalNodes = (
    Vec<usize>,
    Vec<usize>,
    HashMap<usize, usize>,
    Vec<[usize; 4]>,
);

fn local_nodes(points: &[([usize; 4], usize)]) -> LocalNodes {
    let mut index: HashMap<usize, usize> = HashMap::new();
    let mut nodes = Vec::new();
    let mut node_band = Vec::new();
    let local: Vec<[usize; 4]> = points
        .iter()
        .map(|(quad, band)| {
            quad.map(|n| {
                *index.entry(n).or_insert_with(|| {
                    nodes.push(n);
                    node_band.push(*band);
                    nodes.len() - 1
                })
            })
        })
        .collect();
    (nodes, node_band, index, local)
}

impl MemberCoupling {
    /// $D$ between the local nodes `used` (rows and columns in that order), its
    /// missing entries computed and kept.
    fn block(&self, used: &[usize]) -> DMatrix<f64> {
        let mut e = self.entries.lock().unwrap_or_else(PoisonError::into_inner);
        let n = self.nodes.len();
        if let Some((patches, modulus)) = &self.correction {
            for &b in used {
                for &a in used {
                    if !e.done[a + n * b] {
                        let x_ab = corrected(&e.d, patches, *modulus, a, b);
                        let x_ba = corrected(&e.d, patches, *modulus, b, a);
                        let s = (x_ab + x_ba) * 0.5;
                        e.d[(a, b)] = s;
                        e.d[(b, a)] = s;
                        e.done[a + n * b] = true;
                        e.done[b + n * a] = true;
                    }
                }
            }
        }
        DMatrix::from_fn(used.len(), used.len(), |p, q| e.d[(used[p], used[q])])
    }
}

/// $C_{ab} - c\,B_{ab}$ with $C_{ab}$ from `c` (not yet symmetrised): $B_{ab}$ the
/// displacement at node $a$ under a unit force spread over the patch of node $b$, in
/// the same band only.
fn corrected(c: &DMatrix<f64>, patches: &[Patch], modulus: f64, a: usize, b: usize) -> f64 {
    let (pa, pb) = (&patches[a], &patches[b]);
    let mut x = c[(a, b)];
    if pa.band == pb.band && pb.area > 0.0 {
        let w: f64 = pb
            .quarters
            .iter()
            .map(|&((cx, cy), (hx, hy))| love_rectangle(pa.at.0 - cx, pa.at.1 - cy, hx, hy))
            .sum();
        x -= modulus * w / pb.area;
    }
    x
}

/// Tangent-plane positions and tributary patches of the local nodes.
fn patches(
    input: &MemberGrid<'_>,
    nodes: &[usize],
    node_band: &[usize],
    index: &HashMap<usize, usize>,
) -> Vec<Patch> {
    let plane = input.plane;
    let mut out: Vec<Patch> = nodes
        .iter()
        .zip(node_band)
        .map(|(&k, &band)| Patch {
            band,
            at: plane(band, k),
            quarters: Vec::new(),
            area: 0.0,
        })
        .collect();
    for q in &input.flanks.faces {
        if !q.iter().any(|k| index.contains_key(k)) {
            continue;
        }
        for k in q {
            let Some(&a) = index.get(k) else { continue };
            let band = out[a].band;
            let c = q
                .iter()
                .map(|m| plane(band, *m))
                .fold((0.0, 0.0), |s, v| (s.0 + v.0 / 4.0, s.1 + v.1 / 4.0));
            let at = out[a].at;
            let half = ((c.0 - at.0).abs() / 2.0, (c.1 - at.1).abs() / 2.0);
            let centre = ((c.0 + at.0) / 2.0, (c.1 + at.1) / 2.0);
            out[a].quarters.push((centre, half));
            out[a].area += 4.0 * half.0 * half.1;
        }
    }
    out
}

/// Adds $V D V^\top$ of one member to `a` (the points `subset` of the grid, `weights`
/// giving a grid point's bilinear weights on this member), $D$ over the nodes of
/// `subset` only.
pub(crate) fn add_member(
    a: &mut DMatrix<f64>,
    cp: &MemberCoupling,
    subset: &[usize],
    weights: impl Fn(usize) -> [f64; 4],
) {
    let m = subset.len();
    // The local nodes of the subset's points, and each point's four among them.
    let mut used = Vec::new();
    let mut slot = vec![usize::MAX; cp.nodes.len()];
    let loc: Vec<[usize; 4]> = subset
        .iter()
        .map(|&p| {
            cp.local[p].map(|l| {
                if slot[l] == usize::MAX {
                    slot[l] = used.len();
                    used.push(l);
                }
                slot[l]
            })
        })
        .collect();
    let d = cp.block(&used);
    // M = D V^T over the used nodes, then A += V M.
    let nl = used.len();
    let mut mm = DMatrix::zeros(nl, m);
    for (j, &pj) in subset.iter().enumerate() {
        let w = weights(pj);
        for r in 0..nl {
            let mut s = 0.0;
            for q in 0..4 {
                s += w[q] * d[(r, loc[j][q])];
            }
            mm[(r, j)] = s;
        }
    }
    let rows: Vec<([f64; 4], [usize; 4])> = subset
        .iter()
        .zip(&loc)
        .map(|(&pi, l)| (weights(pi), *l))
        .collect();
    for j in 0..m {
        let col = mm.column(j);
        let mut out = a.column_mut(j);
        for (i, (w, loc)) in rows.iter().enumerate() {
            out[i] +=
                w[0] * col[loc[0]] + w[1] * col[loc[1]] + w[2] * col[loc[2]] + w[3] * col[loc[3]];
        }
    }
}

/// A grid point's cell: its band, column and row.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Cell {
    pub band: usize,
    pub col: isize,
    pub row: isize,
}

/// Adds $(c_1 + c_2) H_{ij}$ (`modulus_sum` $= c_1 + c_2$) between the points
/// `subset` of the same band, `cell` giving a grid point's cell.
pub(crate) fn add_grid_half_space(
    a: &mut DMatrix<f64>,
    subset: &[usize],
    cell: impl Fn(usize) -> Cell,
    table: &UniformGridInfluence,
    modulus_sum: f64,
) {
    for (j, &pj) in subset.iter().enumerate() {
        let q = cell(pj);
        for (i, &pi) in subset.iter().enumerate() {
            let p = cell(pi);
            if p.band == q.band {
                a[(i, j)] += modulus_sum * table.get(p.col - q.col, p.row - q.row);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The construction before the entries were computed when first used, kept as the
    /// reference: $C - c\,B$ over every pair of local nodes at once, then symmetrised.
    fn every_pair(input: &MemberGrid<'_>) -> (DMatrix<f64>, Vec<[usize; 4]>) {
        let (nodes, node_band, index, local) = local_nodes(input.points);
        let n = nodes.len();
        let slots: Vec<usize> = nodes.iter().map(|&k| input.pool.slot(k).unwrap()).collect();
        let mut d = DMatrix::from_fn(n, n, |r, c| input.pool.at(slots[r], slots[c]));
        let patches = patches(input, &nodes, &node_band, &index);
        for a in 0..n {
            for b in 0..n {
                let (pa, pb) = (&patches[a], &patches[b]);
                if pa.band != pb.band || pb.area <= 0.0 {
                    continue;
                }
                let w: f64 = pb
                    .quarters
                    .iter()
                    .map(|&((cx, cy), (hx, hy))| love_rectangle(pa.at.0 - cx, pa.at.1 - cy, hx, hy))
                    .sum();
                d[(a, b)] -= input.modulus * w / pb.area;
            }
        }
        let t = d.transpose();
        ((d + t) * 0.5, local)
    }

    /// The reference `add_member`: $D V^\top$ over all the local nodes, then $V$ times it.
    fn add_member_every_node(
        d: &DMatrix<f64>,
        local: &[[usize; 4]],
        subset: &[usize],
        weights: impl Fn(usize) -> [f64; 4],
    ) -> DMatrix<f64> {
        let (m, nl) = (subset.len(), d.nrows());
        let mut mm = DMatrix::zeros(nl, m);
        for (j, &pj) in subset.iter().enumerate() {
            let w = weights(pj);
            for r in 0..nl {
                mm[(r, j)] = (0..4).fold(0.0, |s, q| s + w[q] * d[(r, local[pj][q])]);
            }
        }
        let mut a = DMatrix::zeros(m, m);
        for j in 0..m {
            for (i, &pi) in subset.iter().enumerate() {
                let (w, l) = (weights(pi), local[pi]);
                a[(i, j)] += w[0] * mm[(l[0], j)]
                    + w[1] * mm[(l[1], j)]
                    + w[2] * mm[(l[2], j)]
                    + w[3] * mm[(l[3], j)];
            }
        }
        a
    }

    #[test]
    fn entries_computed_when_used_equal_every_pair_at_once() {
        // Two bands of 9 x 6 slightly distorted quads (elements 1.1 x 0.4 mm), one grid
        // point per quad; C an exponential kernel with a small asymmetry (symmetrised by
        // the correction).
        let (nx, ny) = (9, 6);
        let id = |band: usize, i: usize, j: usize| band * 1000 + i * (ny + 1) + j;
        let mut faces = Vec::new();
        let mut points = Vec::new();
        for band in 0..2 {
            for i in 0..nx {
                for j in 0..ny {
                    let q = [
                        id(band, i, j),
                        id(band, i + 1, j),
                        id(band, i + 1, j + 1),
                        id(band, i, j + 1),
                    ];
                    faces.push(q);
                    points.push((q, band));
                }
            }
        }
        let flanks = FlankSet::from_faces(faces);
        let xy = |node: usize| {
            let (i, j) = ((node % 1000) / (ny + 1), (node % 1000) % (ny + 1));
            let s = (node as f64 * 0.7).sin();
            (i as f64 * 1.1 + 0.05 * s, j as f64 * 0.4 + 0.02 * s)
        };
        let plane = |_band: usize, node: usize| xy(node);
        let all: Vec<usize> = (0..2)
            .flat_map(|b| (0..=nx).flat_map(move |i| (0..=ny).map(move |j| id(b, i, j))))
            .collect();
        let c = DMatrix::from_fn(all.len(), all.len(), |r, s| {
            let (p, q) = (xy(all[r]), xy(all[s]));
            let dist = (p.0 - q.0).hypot(p.1 - q.1)
                + if all[r] / 1000 == all[s] / 1000 {
                    0.0
                } else {
                    5.0
                };
            1e-4 * (-dist / 3.0).exp() * (1.0 + 1e-3 * ((r * 7 + s * 3) % 5) as f64)
        });
        let pool = CompliancePool::from_matrix(all, c);
        let input = MemberGrid {
            flanks: &flanks,
            pool: &pool,
            points: &points,
            plane: &plane,
            modulus: 4.4e-6,
        };
        let (reference, local) = every_pair(&input);
        let weights = |p: usize| {
            let f = (p as f64 * 0.37).fract();
            [
                0.25 + 0.1 * f,
                0.25 - 0.1 * f,
                0.3 - 0.05 * f,
                0.2 + 0.05 * f,
            ]
        };
        let cp = member_coupling(&input, true);
        assert_eq!(cp.local, local);
        // Subsets as successive solves would ask for them: growing, shifted, then all.
        let subsets: [Vec<usize>; 4] = [
            (20..40).collect(),
            (30..70).step_by(3).collect(),
            (0..points.len()).rev().step_by(2).collect(),
            (0..points.len()).collect(),
        ];
        for subset in &subsets {
            let m = subset.len();
            let mut a = DMatrix::zeros(m, m);
            add_member(&mut a, &cp, subset, weights);
            let expected = add_member_every_node(&reference, &local, subset, weights);
            assert_eq!(a, expected, "subset of {m} points");
        }
        let every = cp.block(&(0..cp.nodes.len()).collect::<Vec<_>>());
        assert_eq!(every, reference);
        // The correction off: the FE compliance as the pool holds it.
        let fe = member_coupling(&input, false);
        let every = fe.block(&(0..fe.nodes.len()).collect::<Vec<_>>());
        let slot = |k: usize| pool.slot(fe.nodes[k]).unwrap();
        for (r, s) in (0..fe.nodes.len()).flat_map(|r| (0..fe.nodes.len()).map(move |s| (r, s))) {
            assert_eq!(every[(r, s)], pool.at(slot(r), slot(s)));
        }
    }
}
