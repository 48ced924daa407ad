//! The 20-node hexahedron (ccx C3D20R / C3D20, `facegear::fe::hex20`): constant-strain
//! patch test, a cantilever against Timoshenko's beam deflection, and the same
//! cantilever solved by CalculiX with C3D20R (`#[ignore]`d, runs ccx).

mod common_ccx;

use common_ccx::{E, H, L, NU, P, timoshenko};

use facegear::fe::hex20::{Integration, node_coordinates};
use facegear::fe::{Dirichlet, IsotropicElastic, NodalLoad, SymbolicCholesky, assemble_hex20};
use nalgebra::{Point3, Vector3};
use std::collections::HashMap;

/// A box of n hexahedra per direction with 20-node connectivity (ccx order); nodes are
/// the points of the half-step grid that some element uses.
struct Box20 {
    nodes: Vec<Point3<f64>>,
    elements: Vec<[usize; 20]>,
    /// Half-step grid index of each node.
    grid: Vec<[usize; 3]>,
}

fn box20(l: [f64; 3], n: [usize; 3]) -> Box20 {
    let local = node_coordinates();
    let mut id: HashMap<[usize; 3], usize> = HashMap::new();
    let (mut nodes, mut grid, mut elements) = (Vec::new(), Vec::new(), Vec::new());
    for k in 0..n[2] {
        for j in 0..n[1] {
            for i in 0..n[0] {
                let e: [usize; 20] = std::array::from_fn(|a| {
                    let p = local[a];
                    let g = [
                        2 * i + (p[0] + 1.0) as usize,
                        2 * j + (p[1] + 1.0) as usize,
                        2 * k + (p[2] + 1.0) as usize,
                    ];
                    *id.entry(g).or_insert_with(|| {
                        nodes.push(Point3::new(
                            l[0] * g[0] as f64 / (2 * n[0]) as f64,
                            l[1] * g[1] as f64 / (2 * n[1]) as f64,
                            l[2] * g[2] as f64 / (2 * n[2]) as f64,
                        ));
                        grid.push(g);
                        nodes.len() - 1
                    })
                });
                elements.push(e);
            }
        }
    }
    Box20 {
        nodes,
        elements,
        grid,
    }
}

fn material() -> IsotropicElastic {
    IsotropicElastic::new(E, NU).expect("material")
}

/// A linear displacement field imposed on the boundary of a box is reproduced inside.
#[test]
fn hex20_passes_the_patch_test() {
    let mut b = box20([2.0, 3.0, 1.5], [2, 2, 2]);
    // Distort the interior nodes (the patch test must hold on curved elements too).
    for (p, g) in b.nodes.iter_mut().zip(&b.grid) {
        if g.iter().zip([4, 4, 4]).all(|(a, m)| *a > 0 && *a < m) {
            p.x += 0.07 * (g[1] as f64 - 2.0);
            p.y -= 0.05 * (g[2] as f64 - 1.5);
        }
    }
    let field = |p: &Point3<f64>| {
        Vector3::new(
            1e-3 * p.x + 2e-4 * p.y,
            -5e-4 * p.y + 3e-4 * p.z,
            4e-4 * p.x - 2e-4 * p.z,
        )
    };
    let mut bc = Vec::new();
    for (i, (p, g)) in b.nodes.iter().zip(&b.grid).enumerate() {
        if g.iter().zip([4, 4, 4]).any(|(a, m)| *a == 0 || *a == m) {
            let u = field(p);
            for c in 0..3 {
                bc.push(Dirichlet {
                    node: i,
                    component: c,
                    value: u[c],
                });
            }
        }
    }
    for rule in [Integration::Reduced, Integration::Full] {
        let sys = assemble_hex20(&b.nodes, &b.elements, &material(), rule, &bc).expect("asm");
        let chol = SymbolicCholesky::analyze(&sys.stiffness)
            .and_then(|s| s.factor(&sys.stiffness))
            .expect("factor");
        let x = chol.solve(&sys.lifting).expect("solve");
        let u = sys.displacements(&x).expect("u");
        let err = b
            .nodes
            .iter()
            .zip(&u)
            .map(|(p, v)| (v - field(p)).norm())
            .fold(0.0, f64::max);
        assert!(err < 1e-12, "{rule:?}: patch error {err:e}");
    }
}

struct Cantilever {
    mesh: Box20,
    clamp: Vec<Dirichlet>,
    tip: Vec<NodalLoad>,
}

/// 100 x 10 x 10 mm, clamped at x = 0, P in -z on the tip face as consistent nodal loads
/// of a uniform traction (the 8-node face's weights: corners -1/12, mid-edges 1/3 of
/// each face's share).
fn cantilever(n: [usize; 3]) -> Cantilever {
    let mesh = box20([L, H, H], n);
    let nx = 2 * n[0];
    let mut clamp = Vec::new();
    let mut load: HashMap<usize, f64> = HashMap::new();
    let index: HashMap<[usize; 3], usize> =
        mesh.grid.iter().enumerate().map(|(i, g)| (*g, i)).collect();
    for (i, g) in mesh.grid.iter().enumerate() {
        if g[0] == 0 {
            clamp.extend(Dirichlet::fix_node(i));
        }
    }
    let face = P / (n[1] * n[2]) as f64;
    for k in 0..n[2] {
        for j in 0..n[1] {
            let (gj, gk) = (2 * j, 2 * k);
            for (dj, dk, w) in [
                (0, 0, -1.0 / 12.0),
                (2, 0, -1.0 / 12.0),
                (2, 2, -1.0 / 12.0),
                (0, 2, -1.0 / 12.0),
                (1, 0, 1.0 / 3.0),
                (2, 1, 1.0 / 3.0),
                (1, 2, 1.0 / 3.0),
                (0, 1, 1.0 / 3.0),
            ] {
                let node = index[&[nx, gj + dj, gk + dk]];
                *load.entry(node).or_default() += w * face;
            }
        }
    }
    let mut tip: Vec<NodalLoad> = load
        .into_iter()
        .map(|(node, f)| NodalLoad {
            node,
            force: Vector3::new(0.0, 0.0, -f),
        })
        .collect();
    tip.sort_by_key(|l| l.node);
    Cantilever { mesh, clamp, tip }
}

/// Mean -u_z over the tip-face corner nodes of the elements.
fn tip(c: &Cantilever, u: &[Vector3<f64>]) -> f64 {
    let nx = c.mesh.grid.iter().map(|g| g[0]).max().unwrap_or(0);
    let pts: Vec<usize> = (0..c.mesh.nodes.len())
        .filter(|&i| c.mesh.grid[i][0] == nx)
        .collect();
    -pts.iter().map(|&i| u[i].z).sum::<f64>() / pts.len() as f64
}

fn native(c: &Cantilever, rule: Integration) -> (f64, Vec<Vector3<f64>>) {
    let sys = assemble_hex20(&c.mesh.nodes, &c.mesh.elements, &material(), rule, &c.clamp)
        .expect("assembly");
    let chol = SymbolicCholesky::analyze(&sys.stiffness)
        .and_then(|s| s.factor(&sys.stiffness))
        .expect("factor");
    let x = chol
        .solve(&sys.load_vector(&c.tip).expect("rhs"))
        .expect("solve");
    let u = sys.displacements(&x).expect("u");
    (tip(c, &u), u)
}

/// With 2 elements through the depth the quadratic element bends without locking.
#[test]
fn hex20_cantilever_matches_timoshenko_with_two_elements_through_the_depth() {
    let c = cantilever([10, 2, 2]);
    let t = timoshenko();
    for rule in [Integration::Reduced, Integration::Full] {
        let (d, _) = native(&c, rule);
        eprintln!(
            "{rule:?}: tip {d:.6e} mm, Timoshenko {t:.6e} mm, ratio {:.4}",
            d / t
        );
        assert!((d / t - 1.0).abs() < 0.02, "{rule:?}: {d} vs {t}");
    }
}

#[test]
#[ignore = "runs CalculiX (ccx)"]
fn hex20_cantilever_matches_calculix_c3d20r() {
    use std::fmt::Write as _;
    let c = cantilever([10, 2, 2]);
    let (_, u) = native(&c, Integration::Reduced);
    let mut s = String::from("*HEADING\nC3D20R cross-check\n*NODE, NSET=NALL\n");
    for (i, p) in c.mesh.nodes.iter().enumerate() {
        writeln!(s, "{}, {:.15e}, {:.15e}, {:.15e}", i + 1, p.x, p.y, p.z).expect("write");
    }
    s.push_str("*ELEMENT, TYPE=C3D20R, ELSET=EALL\n");
    for (i, e) in c.mesh.elements.iter().enumerate() {
        let ids: Vec<String> = e.iter().map(|n| (n + 1).to_string()).collect();
        // ccx reads at most 16 entries per line: continue on the next.
        writeln!(
            s,
            "{}, {},\n{}",
            i + 1,
            ids[..15].join(", "),
            ids[15..].join(", ")
        )
        .expect("write");
    }
    common_ccx::write_cantilever_tail(&mut s, &c.tip, &c.clamp, (E, NU), 15);
    let dat = common_ccx::run_ccx(&s);
    let block = facegear::io::ccx_dat::last_node_block(&dat, "displacements", "TIP");
    assert_eq!(block.len(), c.tip.len(), "{dat}");
    let mut worst = 0.0f64;
    for (id, v) in &block {
        let n = u[id - 1];
        worst = worst.max((n.z - v[2]).abs() / v[2].abs());
    }
    eprintln!("C3D20R tip nodes: largest relative difference to ccx {worst:.2e}");
    assert!(worst < 1e-4, "native vs ccx: {worst}");
}
