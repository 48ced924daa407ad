//! The node adjacency of a finite-element mesh (two nodes adjacent when they share an
//! element), in compressed sparse form: shared by the assembly's matrix pattern
//! ([`super::assembly`]) and the nested dissection ([`super::ordering`]).

use super::FeError;

/// The node graph of a mesh in compressed form: the neighbours of node `i` (nodes
/// sharing an element with it, sorted) are `adj[ptr[i]..ptr[i + 1]]`.
pub(crate) struct NodeGraph {
    ptr: Vec<usize>,
    adj: Vec<usize>,
}

impl NodeGraph {
    /// The graph of `nodes` nodes joined by `elements` (any node count per element);
    /// [`FeError::NodeOutOfRange`] when an element names a missing node.
    pub(crate) fn new<const N: usize>(
        nodes: usize,
        elements: &[[usize; N]],
    ) -> Result<Self, FeError> {
        let mut count = vec![0usize; nodes + 1];
        for e in elements {
            if let Some(&node) = e.iter().find(|&&n| n >= nodes) {
                return Err(FeError::NodeOutOfRange {
                    what: "an element",
                    node,
                    nodes,
                });
            }
            for &a in e {
                count[a + 1] += N - 1;
            }
        }
        for i in 0..nodes {
            count[i + 1] += count[i];
        }
        let mut fill = count.clone();
        let mut adj = vec![0usize; count[nodes]];
        for e in elements {
            for &a in e {
                for &b in e {
                    if a != b {
                        adj[fill[a]] = b;
                        fill[a] += 1;
                    }
                }
            }
        }
        // Sort and dedup each list in place, compacting.
        let mut ptr = vec![0usize; nodes + 1];
        let mut out = 0;
        for i in 0..nodes {
            let (lo, hi) = (count[i], fill[i]);
            adj[lo..hi].sort_unstable();
            let mut last = usize::MAX;
            for k in lo..hi {
                let b = adj[k];
                if b != last {
                    adj[out] = b;
                    out += 1;
                    last = b;
                }
            }
            ptr[i + 1] = out;
        }
        adj.truncate(out);
        Ok(Self { ptr, adj })
    }

    /// The nodes sharing an element with node `i`, ascending (`i` itself excluded).
    pub(crate) fn neighbours(&self, i: usize) -> &[usize] {
        &self.adj[self.ptr[i]..self.ptr[i + 1]]
    }
}
