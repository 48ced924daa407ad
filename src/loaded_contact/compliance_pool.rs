//! A member's compliance at its flank nodes along their inward normals, grown column by
//! column as positions reach new nodes, and shared by every loaded-contact model.
//!
//! $C_{ab} = d_a^\top K^{-1} d_b$ for flank nodes $a, b$ with unit directions $d$ (the
//! member's stiffness $K$ clamped at its hub): by the condensation of
//! [`crate::fe::condensation`] ($C = W^\top W$, $W = L^{-1}PB$ over the
//! elimination-tree reach) or by the full substitutions of [`compliance_block`]. The
//! pool keeps $C$ symmetric as it grows (new rows are the transposed new columns, by
//! Maxwell-Betti reciprocity), so that a point spread over four nodes with weights $w$
//! has the influence $\sum_{a,b} w_a w_b C_{ab}$ on another ([`CompliancePool::between`]).

use std::collections::HashMap;

use nalgebra::{DMatrix, Vector3};

use super::LoadedContactError;
use crate::fe::compliance::compliance_block;
use crate::fe::condensation::FlankCondenser;
use crate::fe::member_model::MemberModel;
use crate::fe::sectors::SectorCondenser;

/// How a member's flank compliance is computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ComplianceMethod {
    /// Forward substitutions over the elimination-tree reach, $C = W^\top W$
    /// ([`crate::fe::condensation`]).
    #[default]
    Condensation,
    /// Full forward and back substitutions per column ([`compliance_block`]): the
    /// reference method.
    Substitution,
    /// One tooth sector's factor and the interface Schur complement
    /// ([`crate::fe::sectors`]), for a member of identical sectors: the same $C$ as
    /// [`ComplianceMethod::Condensation`] without the member's factor. A caller without
    /// a sector layout uses the condensation.
    Sectors,
}

/// A member's flank compliance, grown column by column as positions need new nodes.
#[derive(Debug, Clone, Default)]
pub(crate) struct CompliancePool {
    method: ComplianceMethod,
    condenser: Option<FlankCondenser>,
    nodes: Vec<usize>,
    dirs: Vec<Vector3<f64>>,
    index: HashMap<usize, usize>,
    c: DMatrix<f64>,
}

#[cfg(test)]
impl CompliancePool {
    /// A pool holding the compliance `c` between the nodes `nodes` (slot order).
    pub(crate) fn from_matrix(nodes: Vec<usize>, c: DMatrix<f64>) -> Self {
        let index = nodes.iter().enumerate().map(|(s, &n)| (n, s)).collect();
        Self {
            dirs: vec![Vector3::zeros(); nodes.len()],
            index,
            c,
            nodes,
            ..Self::default()
        }
    }
}

impl CompliancePool {
    /// An empty pool computing its columns by `method`.
    pub(crate) fn with_method(method: ComplianceMethod) -> Self {
        Self {
            method,
            ..Self::default()
        }
    }

    pub(crate) fn method(&self) -> ComplianceMethod {
        self.method
    }

    /// Nodes held.
    pub(crate) fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Whether no node is held yet.
    pub(crate) fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// Drops the condenser (its factor reach), keeping the computed columns.
    pub(crate) fn release_condenser(&mut self) {
        self.condenser = None;
    }

    /// Numbers held: the matrix and the condenser's stored values.
    pub(crate) fn stored_values(&self) -> usize {
        self.c.len() + self.condenser.as_ref().map_or(0, |c| c.stored_values())
    }

    /// The held columns, and the condenser.
    fn parts(&mut self) -> (PoolParts<'_>, &mut Option<FlankCondenser>) {
        (
            (
                &mut self.nodes,
                &mut self.dirs,
                &mut self.index,
                &mut self.c,
            ),
            &mut self.condenser,
        )
    }

    /// Adds the `wanted` nodes not held yet, their columns from `model`'s factor.
    pub(crate) fn ensure(
        &mut self,
        model: &MemberModel,
        wanted: impl IntoIterator<Item = (usize, Vector3<f64>)>,
    ) -> Result<(), LoadedContactError> {
        let method = self.method;
        let (parts, condenser) = self.parts();
        grow(parts, wanted, |all, new| match method {
            ComplianceMethod::Substitution => compliance_block(model, all, new),
            ComplianceMethod::Condensation | ComplianceMethod::Sectors => condenser
                .get_or_insert_with(|| FlankCondenser::new(model))
                .add(model, new.0, new.1),
        })
    }

    /// [`Self::ensure`] with the columns from the sector condensation `sectors` (which
    /// must have held every column of this pool, in order).
    pub(crate) fn ensure_sectors(
        &mut self,
        sectors: &mut SectorCondenser,
        wanted: impl IntoIterator<Item = (usize, Vector3<f64>)>,
    ) -> Result<(), LoadedContactError> {
        grow(self.parts().0, wanted, |_, new| sectors.add(new.0, new.1))
    }

    /// The held nodes with their directions, in the pool's order.
    pub(crate) fn held(&self) -> Vec<(usize, Vector3<f64>)> {
        self.nodes
            .iter()
            .copied()
            .zip(self.dirs.iter().copied())
            .collect()
    }

    /// Row (and column) of `node` in the pool's matrix, once [`Self::ensure`]d.
    pub(crate) fn slot(&self, node: usize) -> Option<usize> {
        self.index.get(&node).copied()
    }

    /// The compliance between two slots (mm/N).
    pub(crate) fn at(&self, r: usize, c: usize) -> f64 {
        self.c[(r, c)]
    }

    /// The slots of a point's four nodes (all [`Self::ensure`]d), looked up once per
    /// point so that the $m^2$ pairs of an influence matrix index the pool directly.
    pub(crate) fn slots(&self, nodes: &[usize; 4]) -> [usize; 4] {
        nodes.map(|n| self.index[&n])
    }

    /// $\sum_{a,b} w_a w_b C_{ab}$ between two points spread over the nodes in the
    /// slots `i.0` and `j.0` ([`Self::slots`]) with the weights `i.1`, `j.1`.
    pub(crate) fn between(&self, i: (&[usize; 4], &[f64; 4]), j: (&[usize; 4], &[f64; 4])) -> f64 {
        let mut v = 0.0;
        for (&r, wa) in i.0.iter().zip(i.1) {
            for (&c, wb) in j.0.iter().zip(j.1) {
                v += wa * wb * self.c[(r, c)];
            }
        }
        v
    }
}

type PoolParts<'a> = (
    &'a mut Vec<usize>,
    &'a mut Vec<Vector3<f64>>,
    &'a mut HashMap<usize, usize>,
    &'a mut DMatrix<f64>,
);

/// Nodes and directions: all held (with the new ones), and the new ones.
type Columns<'a> = (&'a [usize], &'a [Vector3<f64>]);

/// Appends the new nodes of `wanted` and grows $C$ by the columns `compute(all, new)`
/// (all rows, the new columns), keeping it symmetric.
fn grow(
    (nodes, dirs, index, c): PoolParts<'_>,
    wanted: impl IntoIterator<Item = (usize, Vector3<f64>)>,
    compute: impl FnOnce(Columns<'_>, Columns<'_>) -> Result<DMatrix<f64>, crate::fe::FeError>,
) -> Result<(), LoadedContactError> {
    let mut new_nodes = Vec::new();
    let mut new_dirs = Vec::new();
    for (n, d) in wanted {
        if let std::collections::hash_map::Entry::Vacant(e) = index.entry(n) {
            e.insert(nodes.len() + new_nodes.len());
            new_nodes.push(n);
            new_dirs.push(d);
        }
    }
    if new_nodes.is_empty() {
        return Ok(());
    }
    let old = nodes.len();
    nodes.extend_from_slice(&new_nodes);
    dirs.extend_from_slice(&new_dirs);
    let cols = compute((nodes, dirs), (&new_nodes, &new_dirs))?;
    if old == 0 {
        *c = cols;
        return Ok(());
    }
    let all = nodes.len();
    let mut grown = DMatrix::zeros(all, all);
    grown.view_mut((0, 0), (old, old)).copy_from(c);
    grown
        .view_mut((0, old), (all, new_nodes.len()))
        .copy_from(&cols);
    grown
        .view_mut((old, 0), (new_nodes.len(), old))
        .copy_from(&cols.view((0, 0), (old, new_nodes.len())).transpose());
    *c = grown;
    Ok(())
}
