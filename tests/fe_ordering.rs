//! Geometric nested dissection (`facegear::fe::ordering`) as the fill-reducing ordering
//! of the native sparse Cholesky: a valid permutation of the free dofs, the same
//! solution as with AMD (to 1e-10 relative) on a box cantilever and on a face-gear
//! member mesh, less fill than AMD on a 20^3 box and on both gear members over a sweep
//! of densities, and the same order for 1 and 2 rayon threads.

mod common;
use common::seed_drive as drive;
use facegear::fe::member_model::{FillOrdering, MemberModel};
use facegear::fe::ordering::{nested_dissection, nested_dissection_permutation};
use facegear::fe::samples::BoxMesh;
use facegear::fe::{
    Dirichlet, ElementKind, FeError, FillPermutation, IsotropicElastic, LinearSystem,
    NestedDissectionParams, NodalLoad, Ordering, SymbolicCholesky, assemble,
};
use facegear::geometry::FaceGearDrive;
use facegear::geometry::deviation::NewFlanks;
use facegear::mesh::{MemberMesh, MeshDensity, MeshOptions, mesh_face_gear, mesh_pinion};
use nalgebra::Vector3;
use std::time::Instant;

fn steel() -> IsotropicElastic {
    IsotropicElastic::new(210_000.0, 0.3).expect("material")
}

/// The box `n` elements per direction, `x = 0` face clamped, assembled with C3D8I.
fn cantilever(n: [usize; 3], l: [f64; 3]) -> (BoxMesh, LinearSystem) {
    let m = BoxMesh::new(l, n);
    let mut clamp = Vec::new();
    for k in 0..=n[2] {
        for j in 0..=n[1] {
            clamp.extend(Dirichlet::fix_node(m.id(0, j, k)));
        }
    }
    let sys =
        assemble(&m.nodes, &m.elements, &steel(), ElementKind::C3D8I, &clamp).expect("assembly");
    (m, sys)
}

fn nd(m: &BoxMesh, sys: &LinearSystem) -> FillPermutation {
    nested_dissection_permutation(
        &m.nodes,
        &m.elements,
        &sys.equation,
        NestedDissectionParams::default(),
    )
    .expect("nested dissection")
}

fn max_rel_diff(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().fold(0.0f64, |s, v| s.max(v.abs()));
    a.iter()
        .zip(b)
        .fold(0.0f64, |s, (x, y)| s.max((x - y).abs()))
        / scale
}

fn check_permutation(p: &FillPermutation, n: usize) {
    assert_eq!(p.len(), n);
    let mut f = p.forward().to_vec();
    f.sort_unstable();
    assert!(f.iter().enumerate().all(|(i, &e)| i == e), "not 0..{n}");
    for (k, &e) in p.forward().iter().enumerate() {
        assert_eq!(p.inverse()[e], k);
    }
}

#[test]
fn nested_dissection_is_a_permutation_of_the_free_dofs_node_by_node() {
    let (m, sys) = cantilever([12, 5, 4], [60.0, 10.0, 8.0]);
    let p = nd(&m, &sys);
    check_permutation(&p, sys.equations());
    // The free dofs of a node are eliminated together, in component order.
    let order = nested_dissection(&m.nodes, &m.elements, NestedDissectionParams::default())
        .expect("node order");
    let mut seen = vec![false; m.nodes.len()];
    let mut k = 0;
    for &n in &order {
        assert!(!seen[n], "node {n} twice");
        seen[n] = true;
        for c in 0..3 {
            if let Some(e) = sys.equation[3 * n + c] {
                assert_eq!(p.forward()[k], e);
                k += 1;
            }
        }
    }
    assert!(seen.iter().all(|&s| s));
    assert_eq!(k, sys.equations());
}

#[test]
fn box_cantilever_solution_with_nested_dissection_equals_amd() {
    let (m, sys) = cantilever([30, 6, 6], [100.0, 10.0, 10.0]);
    let tip = m.id(30, 3, 3);
    let f = sys
        .load_vector(&[NodalLoad {
            node: tip,
            force: Vector3::new(10.0, -100.0, 30.0),
        }])
        .expect("load");
    let amd = SymbolicCholesky::analyze(&sys.stiffness).expect("amd");
    let p = nd(&m, &sys);
    let nds = SymbolicCholesky::analyze_with(&sys.stiffness, Ordering::Custom(&p)).expect("nd");
    let ua = amd
        .factor(&sys.stiffness)
        .expect("factor")
        .solve(&f)
        .expect("solve");
    let un = nds
        .factor(&sys.stiffness)
        .expect("factor")
        .solve(&f)
        .expect("solve");
    let rel = max_rel_diff(&un, &ua);
    eprintln!(
        "box 30x6x6: {} equations, nnz(L) AMD {} ND {}, max rel diff {rel:.2e}",
        sys.equations(),
        amd.nnz_l(),
        nds.nnz_l()
    );
    assert!(rel < 1e-10, "ND vs AMD: {rel}");
}

#[test]
fn nested_dissection_has_less_fill_than_amd_on_a_20_cube() {
    let (m, sys) = cantilever([20, 20, 20], [20.0, 20.0, 20.0]);
    let t = Instant::now();
    let amd = SymbolicCholesky::analyze(&sys.stiffness).expect("amd");
    let t_amd = t.elapsed().as_secs_f64();
    let t = Instant::now();
    let p = nd(&m, &sys);
    let nds = SymbolicCholesky::analyze_with(&sys.stiffness, Ordering::Custom(&p)).expect("nd");
    let t_nd = t.elapsed().as_secs_f64();
    eprintln!(
        "box 20^3: {} equations, nnz(L) AMD {} ({t_amd:.3} s analysis), ND {} ({t_nd:.3} s \
         ordering + analysis), ratio {:.3}",
        sys.equations(),
        amd.nnz_l(),
        nds.nnz_l(),
        nds.nnz_l() as f64 / amd.nnz_l() as f64
    );
    assert!(
        nds.nnz_l() < amd.nnz_l(),
        "ND {} vs AMD {}",
        nds.nnz_l(),
        amd.nnz_l()
    );
}

#[test]
fn nested_dissection_is_the_same_for_1_and_2_threads() {
    let m = BoxMesh::new([30.0, 20.0, 20.0], [30, 20, 20]);
    let params = NestedDissectionParams {
        parallel_threshold: 256,
        ..Default::default()
    };
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("pool")
            .install(|| nested_dissection(&m.nodes, &m.elements, params).expect("order"))
    };
    let one = run(1);
    let two = run(2);
    assert_eq!(one.len(), m.nodes.len());
    assert!(one == two, "orders differ between 1 and 2 threads");
}

#[test]
fn bad_orderings_are_typed_errors() {
    assert!(matches!(
        FillPermutation::new(vec![0, 2, 2]),
        Err(FeError::InvalidPermutation { .. })
    ));
    assert!(matches!(
        FillPermutation::new(vec![0, 3, 1]),
        Err(FeError::InvalidPermutation { .. })
    ));
    let (m, sys) = cantilever([3, 2, 2], [3.0, 2.0, 2.0]);
    let short = FillPermutation::new(vec![1, 0]).expect("perm");
    assert!(matches!(
        SymbolicCholesky::analyze_with(&sys.stiffness, Ordering::Custom(&short)),
        Err(FeError::DimensionMismatch { .. })
    ));
    let mut bad = m.elements.clone();
    bad[0][3] = m.nodes.len();
    assert!(matches!(
        nested_dissection(&m.nodes, &bad, NestedDissectionParams::default()),
        Err(FeError::NodeOutOfRange { .. })
    ));
    assert!(matches!(
        nested_dissection_permutation(
            &m.nodes,
            &m.elements,
            &sys.equation[1..],
            NestedDissectionParams::default()
        ),
        Err(FeError::DimensionMismatch { .. })
    ));
    assert!(matches!(
        FillPermutation::from_node_order(&[0, 1], &sys.equation),
        Err(FeError::InvalidPermutation { .. })
    ));
    // Degenerate parameters still give an order.
    let tiny = NestedDissectionParams {
        leaf_size: 0,
        parallel_threshold: 0,
    };
    let o = nested_dissection(&m.nodes, &m.elements, tiny).expect("order");
    assert_eq!(o.len(), m.nodes.len());
}

fn gear_options() -> MeshOptions {
    MeshOptions {
        teeth: 3,
        density: MeshDensity {
            width: 8,
            height: 14,
            thickness: 2,
        },
        ..Default::default()
    }
}

fn models(d: &FaceGearDrive, mesh: &MemberMesh) -> (MemberModel, MemberModel) {
    let mat = IsotropicElastic::new(
        d.pair.material.youngs_modulus_mpa,
        d.pair.material.poisson_ratio,
    )
    .expect("material");
    let build = |o: FillOrdering| {
        let t = Instant::now();
        let m = MemberModel::from_mesh_with(mesh, &mat, ElementKind::C3D8I, o).expect("model");
        (m, t.elapsed().as_secs_f64())
    };
    let (amd, t_amd) = build(FillOrdering::Amd);
    let (nd, t_nd) = build(FillOrdering::NestedDissection(Default::default()));
    let (best, _) = build(FillOrdering::default());
    assert_eq!(
        best.cholesky.nnz_l(),
        amd.cholesky.nnz_l().min(nd.cholesky.nnz_l())
    );
    eprintln!(
        "{} 3 teeth 8x14x2: {} equations, nnz(L) AMD {} ({t_amd:.3} s assembly + factor), \
         ND {} ({t_nd:.3} s), ratio {:.3}",
        mesh.member_name(),
        amd.equations(),
        amd.cholesky.nnz_l(),
        nd.cholesky.nnz_l(),
        nd.cholesky.nnz_l() as f64 / amd.cholesky.nnz_l() as f64
    );
    (amd, nd)
}

#[test]
fn gear_member_solutions_with_nested_dissection_equal_amd() {
    let d = drive();
    let o = gear_options();
    let pinion = mesh_pinion(&d, &o, &NewFlanks).expect("pinion mesh");
    let face = mesh_face_gear(&d, &o, &NewFlanks).expect("face-gear mesh");
    for mesh in [&pinion, &face] {
        let (amd, nd) = models(&d, mesh);
        // Three load cases on flank nodes spread along the face width.
        let flank: Vec<usize> = mesh
            .profile_nodes
            .iter()
            .map(|p| p.node)
            .filter(|&n| !mesh.hub_nodes.contains(&n))
            .collect();
        assert!(flank.len() > 3);
        let cases: Vec<Vec<NodalLoad>> = [0, flank.len() / 2, flank.len() - 1]
            .iter()
            .map(|&k| {
                vec![NodalLoad {
                    node: flank[k],
                    force: Vector3::new(0.3, -1.0, 0.5),
                }]
            })
            .collect();
        let ua = amd.solve_cases(&cases).expect("solve");
        let un = nd.solve_cases(&cases).expect("solve");
        for (a, n) in ua.iter().zip(&un) {
            let fa: Vec<f64> = a.iter().flat_map(|v| [v.x, v.y, v.z]).collect();
            let fnd: Vec<f64> = n.iter().flat_map(|v| [v.x, v.y, v.z]).collect();
            let rel = max_rel_diff(&fnd, &fa);
            eprintln!("{}: ND vs AMD max rel diff {rel:.2e}", mesh.member_name());
            assert!(rel < 1e-10, "{}: {rel}", mesh.member_name());
        }
    }
}

/// Over a sweep of gear densities, nested dissection (five cut coordinates, vertex-cover
/// separators) leaves less fill than AMD on both members: symbolic analyses only.
#[test]
fn nested_dissection_has_less_fill_than_amd_on_gear_members_over_densities() {
    let d = drive();
    let mat = steel();
    for (teeth, width, height, thickness) in [(3, 12, 21, 3), (5, 20, 33, 3), (5, 30, 50, 4)] {
        let o = MeshOptions {
            teeth,
            density: MeshDensity {
                width,
                height,
                thickness,
            },
            ..Default::default()
        };
        for mesh in [
            mesh_pinion(&d, &o, &NewFlanks).expect("pinion mesh"),
            mesh_face_gear(&d, &o, &NewFlanks).expect("face-gear mesh"),
        ] {
            let bc: Vec<Dirichlet> = mesh
                .hub_nodes
                .iter()
                .flat_map(|&h| Dirichlet::fix_node(h))
                .collect();
            let sys = assemble(&mesh.nodes, &mesh.elements, &mat, ElementKind::C3D8I, &bc)
                .expect("assembly");
            let amd = SymbolicCholesky::analyze(&sys.stiffness).expect("AMD");
            let p = nested_dissection_permutation(
                &mesh.nodes,
                &mesh.elements,
                &sys.equation,
                NestedDissectionParams::default(),
            )
            .expect("ND");
            let nd = SymbolicCholesky::analyze_with(&sys.stiffness, Ordering::Custom(&p))
                .expect("ND symbolic");
            let ratio = nd.nnz_l() as f64 / amd.nnz_l() as f64;
            eprintln!(
                "{} {teeth} teeth {width}x{height}x{thickness}: nnz(L) ND/AMD {ratio:.3}",
                mesh.member_name()
            );
            assert!(ratio < 1.0, "{}: {ratio}", mesh.member_name());
        }
    }
}
