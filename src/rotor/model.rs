//! Assembly of a rotor model: shaft elements between nodes, rigid disks, bearings to
//! ground and gear meshes between nodes, each node with the 6 DOFs of
//! [`crate::rotor::beam`] (global DOF $6 i + d$). Dense matrices (a geared two-shaft
//! rotor has a few hundred DOFs):
//! $$M \ddot q + (C + \Omega G)\dot q + K q = F,$$
//! $\Omega$ the spin speed of the reference shaft; each shaft's gyroscopic matrix is
//! scaled by its own speed ratio (for a gear pair, $-z_1/z_2$ on the driven shaft, as
//! it turns the other way).

use crate::rotor::RotorError;
use crate::rotor::beam::{Mat12, NODE_DOFS, ShaftElement};
use crate::rotor::bearing::Bearing;
use crate::rotor::disk::{Disk, Mat6};
use crate::rotor::mesh::MeshGeometry;
use nalgebra::DMatrix;

/// A shaft element placed between nodes `left` and `left + 1`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlacedElement {
    /// First node.
    pub left: usize,
    /// The element.
    pub element: ShaftElement,
    /// Spin speed of this element relative to the reference speed $\Omega$.
    pub speed_ratio: f64,
}

/// A rigid disk at a node.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlacedDisk {
    /// Node.
    pub node: usize,
    /// The disk.
    pub disk: Disk,
    /// Spin speed relative to $\Omega$.
    pub speed_ratio: f64,
}

/// A gear mesh between two nodes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlacedMesh {
    /// Pinion node.
    pub pinion: usize,
    /// Gear node.
    pub gear: usize,
    /// Geometry of the line of action.
    pub geometry: MeshGeometry,
    /// Mesh stiffness $k_m$, N/mm.
    pub stiffness: f64,
}

/// A rotor model.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RotorModel {
    /// Number of nodes.
    pub nodes: usize,
    /// Shaft elements.
    pub elements: Vec<PlacedElement>,
    /// Disks.
    pub disks: Vec<PlacedDisk>,
    /// Bearings `(node, bearing)`.
    pub bearings: Vec<(usize, Bearing)>,
    /// Gear meshes.
    pub meshes: Vec<PlacedMesh>,
    /// Global DOFs held at zero (boundary conditions of test structures).
    pub fixed: Vec<usize>,
}

fn add12(target: &mut DMatrix<f64>, nodes: [usize; 2], m: &Mat12, scale: f64) {
    for (a, na) in nodes.iter().enumerate() {
        for (b, nb) in nodes.iter().enumerate() {
            for i in 0..NODE_DOFS {
                for j in 0..NODE_DOFS {
                    target[(na * NODE_DOFS + i, nb * NODE_DOFS + j)] +=
                        scale * m[(a * NODE_DOFS + i, b * NODE_DOFS + j)];
                }
            }
        }
    }
}

fn add6(target: &mut DMatrix<f64>, node: usize, m: &Mat6, scale: f64) {
    for i in 0..NODE_DOFS {
        for j in 0..NODE_DOFS {
            target[(node * NODE_DOFS + i, node * NODE_DOFS + j)] += scale * m[(i, j)];
        }
    }
}

impl RotorModel {
    /// Number of DOFs.
    pub fn dofs(&self) -> usize {
        self.nodes * NODE_DOFS
    }

    /// Checks that every item refers to an existing node and DOF.
    ///
    /// # Errors
    /// [`RotorError::NoNodes`], [`RotorError::NodeOutOfRange`],
    /// [`RotorError::MeshOnOneNode`] or [`RotorError::DofOutOfRange`] naming the first
    /// item out of range.
    pub fn validate(&self) -> Result<(), RotorError> {
        let nodes = self.nodes;
        if nodes == 0 {
            return Err(RotorError::NoNodes);
        }
        let out = |item, index, node| RotorError::NodeOutOfRange {
            item,
            index,
            node,
            nodes,
        };
        for (i, e) in self.elements.iter().enumerate() {
            if e.left + 1 >= nodes {
                return Err(out("shaft element", i, e.left + 1));
            }
        }
        for (i, d) in self.disks.iter().enumerate() {
            if d.node >= nodes {
                return Err(out("disk", i, d.node));
            }
        }
        for (i, (n, _)) in self.bearings.iter().enumerate() {
            if *n >= nodes {
                return Err(out("bearing", i, *n));
            }
        }
        for (i, m) in self.meshes.iter().enumerate() {
            if let Some(node) = [m.pinion, m.gear].into_iter().find(|n| *n >= nodes) {
                return Err(out("mesh", i, node));
            }
            if m.pinion == m.gear {
                return Err(RotorError::MeshOnOneNode {
                    index: i,
                    node: m.pinion,
                });
            }
        }
        if let Some(d) = self.fixed.iter().find(|d| **d >= self.dofs()) {
            return Err(RotorError::DofOutOfRange {
                dof: *d,
                dofs: self.dofs(),
            });
        }
        Ok(())
    }

    /// Global mass matrix.
    pub fn mass(&self) -> DMatrix<f64> {
        let mut m = DMatrix::zeros(self.dofs(), self.dofs());
        for e in &self.elements {
            add12(&mut m, [e.left, e.left + 1], &e.element.mass(), 1.0);
        }
        for d in &self.disks {
            add6(&mut m, d.node, &d.disk.mass_matrix(), 1.0);
        }
        m
    }

    /// Global stiffness matrix (shafts, bearings, meshes).
    pub fn stiffness(&self) -> DMatrix<f64> {
        let mut k = DMatrix::zeros(self.dofs(), self.dofs());
        for e in &self.elements {
            add12(&mut k, [e.left, e.left + 1], &e.element.stiffness(), 1.0);
        }
        for (n, b) in &self.bearings {
            add6(&mut k, *n, &b.stiffness_matrix(), 1.0);
        }
        for m in &self.meshes {
            add12(
                &mut k,
                [m.pinion, m.gear],
                &m.geometry.stiffness(m.stiffness),
                1.0,
            );
        }
        k
    }

    /// Global gyroscopic matrix per rad/s of the reference speed (skew-symmetric).
    pub fn gyroscopic(&self) -> DMatrix<f64> {
        let mut g = DMatrix::zeros(self.dofs(), self.dofs());
        for e in &self.elements {
            add12(
                &mut g,
                [e.left, e.left + 1],
                &e.element.gyroscopic(),
                e.speed_ratio,
            );
        }
        for d in &self.disks {
            add6(&mut g, d.node, &d.disk.gyroscopic_matrix(), d.speed_ratio);
        }
        g
    }

    /// The DOFs not held fixed, ascending.
    pub fn free_dofs(&self) -> Vec<usize> {
        (0..self.dofs())
            .filter(|d| !self.fixed.contains(d))
            .collect()
    }

    /// `a` restricted to the free DOFs.
    pub fn reduce(&self, a: &DMatrix<f64>) -> DMatrix<f64> {
        let free = self.free_dofs();
        DMatrix::from_fn(free.len(), free.len(), |i, j| a[(free[i], free[j])])
    }
}
