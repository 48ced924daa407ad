//! Minimum vertex cover of a bipartite graph, the separator refinement of
//! [`super::nested_dissection`].
//!
//! By König's theorem (1931) the smallest vertex cover of a bipartite graph has the size
//! of its maximum matching. The matching is Hopcroft & Karp's (1973, "An n^{5/2}
//! algorithm for maximum matchings in bipartite graphs", SIAM J. Comput. 2): BFS layers
//! from the free left vertices, then vertex-disjoint shortest augmenting paths, until no
//! augmenting path is left. The cover is then $(L \setminus Z) \cup (R \cap Z)$, $Z$ the
//! vertices reached from the free left vertices by alternating paths (non-matching edges
//! left to right, matching edges right to left). Everything runs in the vertices' index
//! order, so the result depends only on the graph.

/// A minimum vertex cover of the bipartite graph with `edges[i]` the right vertices
/// (`0..right`) of left vertex `i`: Hopcroft & Karp's maximum matching (1973, SIAM J.
/// Comput. 2) and König's construction from it (the left vertices not reached by
/// alternating paths from the unmatched left vertices, and the right vertices
/// reached). Returns the cover's left and right vertices, ascending.
pub(super) fn min_vertex_cover(edges: &[Vec<usize>], right: usize) -> (Vec<usize>, Vec<usize>) {
    const FREE: usize = usize::MAX;
    let left = edges.len();
    let (mut match_l, mut match_r) = (vec![FREE; left], vec![FREE; right]);
    let mut dist = vec![0usize; left];
    loop {
        // BFS layers from the free left vertices.
        let mut queue: Vec<usize> = (0..left).filter(|&i| match_l[i] == FREE).collect();
        for i in 0..left {
            dist[i] = if match_l[i] == FREE { 0 } else { usize::MAX };
        }
        let mut found = false;
        let mut head = 0;
        while head < queue.len() {
            let i = queue[head];
            head += 1;
            for &j in &edges[i] {
                let k = match_r[j];
                if k == FREE {
                    found = true;
                } else if dist[k] == usize::MAX {
                    dist[k] = dist[i] + 1;
                    queue.push(k);
                }
            }
        }
        if !found {
            break;
        }
        // Vertex-disjoint shortest augmenting paths by an iterative DFS.
        let mut next = vec![0usize; left];
        for root in 0..left {
            if match_l[root] != FREE {
                continue;
            }
            let mut stack = vec![root];
            while let Some(&i) = stack.last() {
                let mut advanced = false;
                while next[i] < edges[i].len() {
                    let j = edges[i][next[i]];
                    next[i] += 1;
                    let k = match_r[j];
                    if k == FREE {
                        // Augment along the stack.
                        let mut j = j;
                        while let Some(i) = stack.pop() {
                            let previous = match_l[i];
                            match_l[i] = j;
                            match_r[j] = i;
                            j = previous;
                        }
                        advanced = true;
                        break;
                    }
                    if dist[k] == dist[i] + 1 {
                        stack.push(k);
                        advanced = true;
                        break;
                    }
                }
                if !advanced {
                    dist[i] = usize::MAX;
                    stack.pop();
                }
            }
        }
    }
    // König: alternating reachability from the free left vertices.
    let mut seen_l = vec![false; left];
    let mut seen_r = vec![false; right];
    let mut queue: Vec<usize> = (0..left).filter(|&i| match_l[i] == FREE).collect();
    for &i in &queue {
        seen_l[i] = true;
    }
    while let Some(i) = queue.pop() {
        for &j in &edges[i] {
            if !seen_r[j] {
                seen_r[j] = true;
                let k = match_r[j];
                if k != FREE && !seen_l[k] {
                    seen_l[k] = true;
                    queue.push(k);
                }
            }
        }
    }
    (
        (0..left).filter(|&i| !seen_l[i]).collect(),
        (0..right).filter(|&j| seen_r[j]).collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Brute force over all subsets: the smallest set touching every edge.
    fn smallest_cover(edges: &[Vec<usize>], right: usize) -> usize {
        let (l, n) = (edges.len(), edges.len() + right);
        (0u32..1 << n)
            .filter(|mask| {
                (0..l).all(|i| {
                    edges[i]
                        .iter()
                        .all(|&j| mask & (1 << i) != 0 || mask & (1 << (l + j)) != 0)
                })
            })
            .map(u32::count_ones)
            .min()
            .unwrap_or(0) as usize
    }

    #[test]
    fn covers_are_minimal_and_cover_every_edge() {
        // Deterministic pseudo-random bipartite graphs, up to 7 + 7 vertices.
        let mut seed = 12345u64;
        let mut next = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 33) as usize
        };
        for _ in 0..300 {
            let (l, r) = (1 + next() % 7, 1 + next() % 7);
            let edges: Vec<Vec<usize>> = (0..l)
                .map(|_| {
                    let mut e: Vec<usize> = (0..r).filter(|_| next() % 3 == 0).collect();
                    e.dedup();
                    e
                })
                .collect();
            let (cl, cr) = min_vertex_cover(&edges, r);
            for (i, js) in edges.iter().enumerate() {
                for j in js {
                    assert!(cl.contains(&i) || cr.contains(j), "edge {i}-{j} uncovered");
                }
            }
            assert_eq!(cl.len() + cr.len(), smallest_cover(&edges, r), "{edges:?}");
        }
    }
}
