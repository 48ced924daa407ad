//! The structured quadrilateral template of a multi-tooth section, shared by every
//! face-width station (the hexahedra join equal quads of neighbouring stations).
//!
//! Per tooth, in developed section coordinates (a circumferential, b toward the tooth
//! top), with `below` + `above` profile elements per flank and `T` through the
//! thickness:
//! - the **tooth block**: rows across the tooth between the two flanks' nodes
//!   `below..=below+above` (straight lines in (a, b), `T` elements), its last row on
//!   the top land;
//! - the **rim block**: `2 below + T` columns whose top boundary is the left half
//!   profile from the space middle to the cut, the tooth block's first row and the
//!   right half profile back down to the next space middle; each column runs at
//!   constant a from its top node down to the hub (face-gear back face, pinion bore)
//!   in `R` layers growing geometrically.
//!
//! Neighbouring teeth share the rim column at the space middle between them, so the
//! section is conforming. Only profile nodes carry exact surface points; the others
//! are interpolated in (a, b).

/// How a template node is placed at a station.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum NodeKind {
    /// Exact node `index` of the left or right half profile of tooth slot `slot`.
    Profile {
        slot: usize,
        right: bool,
        index: usize,
    },
    /// Interpolated across the tooth between two nodes at fraction `w`.
    Across { left: usize, right: usize, w: f64 },
    /// In the rim column below node `top`, at depth fraction `w` toward the hub.
    Rim { top: usize, w: f64 },
}

/// A boundary edge of the template on a half profile (nodes `index`, `index + 1`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ProfileEdge {
    pub nodes: [usize; 2],
    pub quad: usize,
    pub slot: usize,
    pub right: bool,
    pub index: usize,
}

/// The section template.
#[derive(Debug, Clone, PartialEq)]
pub struct SectionTemplate {
    pub slots: usize,
    pub below: usize,
    pub above: usize,
    pub thickness: usize,
    pub rim_layers: usize,
    pub kinds: Vec<NodeKind>,
    /// Counter-clockwise in (a, b).
    pub quads: Vec<[usize; 4]>,
    pub quad_slot: Vec<usize>,
    pub profile_edges: Vec<ProfileEdge>,
    /// Nodes on the hub (the last rim layer).
    pub hub: Vec<usize>,
}

/// What a tooth slot shares with the next one: the node at the start of its right half
/// profile (the next slot's left profile starts there) and its last rim column.
#[derive(Debug, Default)]
struct PreviousSlot {
    right0: Option<usize>,
    last_column: Option<Vec<usize>>,
}

/// Depth fraction of rim layer boundary `r` of `r_n` toward the hub: $r/R$ for
/// uniform layers, $(g^r - 1)/(g^R - 1)$ for layers growing by $g$.
fn depth_fraction(r: usize, r_n: usize, growth: f64) -> f64 {
    if (growth - 1.0).abs() < 1e-12 {
        r as f64 / r_n as f64
    } else {
        (growth.powi(r as i32) - 1.0) / (growth.powi(r_n as i32) - 1.0)
    }
}

impl SectionTemplate {
    /// Builds the template for `slots` teeth; `growth` is the ratio of successive rim
    /// layers (1 for uniform layers).
    pub fn new(
        slots: usize,
        below: usize,
        above: usize,
        thickness: usize,
        rim_layers: usize,
        growth: f64,
    ) -> Self {
        let mut template = Self {
            slots,
            below,
            above,
            thickness,
            rim_layers: rim_layers.max(1),
            kinds: Vec::new(),
            quads: Vec::new(),
            quad_slot: Vec::new(),
            profile_edges: Vec::new(),
            hub: Vec::new(),
        };
        let mut previous = PreviousSlot::default();
        for slot in 0..slots {
            template.add_slot(slot, growth, &mut previous);
        }
        template
    }

    /// Adds the nodes, quads, profile edges and hub nodes of tooth slot `slot`.
    fn add_slot(&mut self, slot: usize, growth: f64, previous: &mut PreviousSlot) {
        let (left, right) = self.profile_nodes(slot, previous.right0);
        let tooth = self.tooth_block(&left, &right);
        let rim = self.rim_block(
            &left,
            &right,
            &tooth,
            growth,
            previous.last_column.as_deref(),
        );
        let tooth_quads = self.tooth_quads(slot, &tooth);
        let rim_top_quads = self.rim_quads(slot, &rim);
        self.add_profile_edges(slot, (&left, &right), &tooth_quads, &rim_top_quads);
        let first = usize::from(slot > 0);
        let r_n = self.rim_layers;
        self.hub.extend(rim.iter().skip(first).map(|c| c[r_n]));
        previous.right0 = Some(right[0]);
        previous.last_column = Some(rim[2 * self.below + self.thickness].clone());
    }

    fn push_node(&mut self, kind: NodeKind) -> usize {
        self.kinds.push(kind);
        self.kinds.len() - 1
    }

    fn push_quad(&mut self, q: [usize; 4], slot: usize) -> usize {
        self.quads.push(q);
        self.quad_slot.push(slot);
        self.quads.len() - 1
    }

    /// The nodes of the left and right half profiles, the left one starting at
    /// `shared` (the previous slot's right profile start) if given.
    fn profile_nodes(&mut self, slot: usize, shared: Option<usize>) -> (Vec<usize>, Vec<usize>) {
        let h = self.below + self.above;
        let mut left = vec![0usize; h + 1];
        let mut right = vec![0usize; h + 1];
        for (p, id) in left.iter_mut().enumerate() {
            *id = match (p, shared) {
                (0, Some(shared)) => shared,
                _ => self.push_node(NodeKind::Profile {
                    slot,
                    right: false,
                    index: p,
                }),
            };
        }
        for (p, id) in right.iter_mut().enumerate() {
            *id = self.push_node(NodeKind::Profile {
                slot,
                right: true,
                index: p,
            });
        }
        (left, right)
    }

    /// The tooth block: rows `below..=below+above` across the tooth between the flank
    /// nodes, `thickness` elements each.
    fn tooth_block(&mut self, left: &[usize], right: &[usize]) -> Vec<Vec<usize>> {
        let (below, thickness) = (self.below, self.thickness);
        let mut tooth = vec![vec![0usize; thickness + 1]; self.above + 1];
        for (j, row) in tooth.iter_mut().enumerate() {
            let (l, r) = (left[below + j], right[below + j]);
            row[0] = l;
            row[thickness] = r;
            for (k, id) in row.iter_mut().enumerate().take(thickness).skip(1) {
                *id = self.push_node(NodeKind::Across {
                    left: l,
                    right: r,
                    w: k as f64 / thickness as f64,
                });
            }
        }
        tooth
    }

    /// The rim block: `2 below + thickness + 1` columns from the top boundary (left
    /// half profile, the tooth block's first row, right half profile) down to the hub,
    /// the first column `shared` with the previous slot if given.
    fn rim_block(
        &mut self,
        left: &[usize],
        right: &[usize],
        tooth: &[Vec<usize>],
        growth: f64,
        shared: Option<&[usize]>,
    ) -> Vec<Vec<usize>> {
        let (below, thickness, r_n) = (self.below, self.thickness, self.rim_layers);
        let cols = 2 * below + thickness;
        let top = |i: usize| {
            if i <= below {
                left[i]
            } else if i <= below + thickness {
                tooth[0][i - below]
            } else {
                right[cols - i]
            }
        };
        let mut rim = vec![vec![0usize; r_n + 1]; cols + 1];
        for (i, column) in rim.iter_mut().enumerate() {
            column[0] = top(i);
            for (r, id) in column.iter_mut().enumerate().skip(1) {
                *id = match (i, shared) {
                    (0, Some(shared)) => shared[r],
                    _ => self.push_node(NodeKind::Rim {
                        top: top(i),
                        w: depth_fraction(r, r_n, growth),
                    }),
                };
            }
        }
        rim
    }

    /// The quads of the tooth block, `[row][element]`.
    fn tooth_quads(&mut self, slot: usize, tooth: &[Vec<usize>]) -> Vec<Vec<usize>> {
        let thickness = self.thickness;
        let mut tooth_quads = vec![vec![0usize; thickness]; self.above];
        for (j, row) in tooth_quads.iter_mut().enumerate() {
            for (k, q) in row.iter_mut().enumerate() {
                *q = self.push_quad(
                    [
                        tooth[j][k],
                        tooth[j][k + 1],
                        tooth[j + 1][k + 1],
                        tooth[j + 1][k],
                    ],
                    slot,
                );
            }
        }
        tooth_quads
    }

    /// The quads of the rim block; returns each column's top quad.
    fn rim_quads(&mut self, slot: usize, rim: &[Vec<usize>]) -> Vec<usize> {
        let cols = rim.len() - 1;
        let mut rim_top_quads = vec![0usize; cols];
        for i in 0..cols {
            for r in 0..self.rim_layers {
                let q = self.push_quad(
                    [rim[i][r + 1], rim[i + 1][r + 1], rim[i + 1][r], rim[i][r]],
                    slot,
                );
                if r == 0 {
                    rim_top_quads[i] = q;
                }
            }
        }
        rim_top_quads
    }

    /// The boundary edges of both half profiles with the quads they bound (rim top
    /// quads below the tooth block, the tooth block's outer quads above).
    fn add_profile_edges(
        &mut self,
        slot: usize,
        (left, right): (&[usize], &[usize]),
        tooth_quads: &[Vec<usize>],
        rim_top_quads: &[usize],
    ) {
        let (below, thickness) = (self.below, self.thickness);
        let cols = rim_top_quads.len();
        for p in 0..below + self.above {
            let (lq, rq) = if p < below {
                (rim_top_quads[p], rim_top_quads[cols - p - 1])
            } else {
                (
                    tooth_quads[p - below][0],
                    tooth_quads[p - below][thickness - 1],
                )
            };
            self.profile_edges.push(ProfileEdge {
                nodes: [left[p], left[p + 1]],
                quad: lq,
                slot,
                right: false,
                index: p,
            });
            self.profile_edges.push(ProfileEdge {
                nodes: [right[p], right[p + 1]],
                quad: rq,
                slot,
                right: true,
                index: p,
            });
        }
    }

    /// Number of nodes per station.
    pub fn nodes(&self) -> usize {
        self.kinds.len()
    }
}

/// Number of rim layers so that the first is about `first` thick and they grow by
/// `growth` over `depth`.
pub fn rim_layers(depth: f64, first: f64, growth: f64) -> usize {
    if !(depth > 0.0 && first > 0.0) {
        return 1;
    }
    let n = if (growth - 1.0).abs() < 1e-12 {
        depth / first
    } else {
        (1.0 + depth * (growth - 1.0) / first).ln() / growth.ln()
    };
    (n.ceil() as usize).clamp(1, 200)
}
