//! Stress recovery (`facegear::fe::stress`) against closed forms: the constant-stress
//! patch test on distorted C3D8 / C3D8I / C3D20(R) elements, the extrapolation matrix,
//! principal stresses and von Mises, a cantilever's root bending stress (Euler-Bernoulli
//! / Saint-Venant, $\sigma_{xx} = M c / I$) and a thick-walled cylinder under internal
//! pressure (Lamé); and the Gauss-point stresses of a distorted cantilever against
//! CalculiX's `S` on the same deck (`#[ignore]`d, runs ccx). Units mm, N, MPa.

// The deck writer and ccx runner; the shared beam constants are the test's E, nu, L, H.
#[allow(dead_code)]
mod common_ccx;

use common_ccx::{E, H, L, NU};
use facegear::element;

use facegear::fe::hex20::{self, Integration};
use facegear::fe::samples::BoxMesh;
use facegear::fe::stress::{
    self, Stress, extrapolation_matrix, hex8_gauss_stresses, hex20_corner_gauss_stresses,
    hex20_edge_corners, hex20_gauss_points, hex20_gauss_stresses, hex20_nodal_from_gauss,
    principal, von_mises,
};
use facegear::fe::{
    Dirichlet, ElementKind, IsotropicElastic, NodalLoad, SymbolicCholesky, assemble,
    assemble_hex20, hex8,
};
use nalgebra::{Matrix3, Point3, Rotation3, Vector3};
use std::collections::HashMap;

/// Patch test: relative error of a constant stress at every Gauss point / node.
const PATCH_TOL: f64 = 1e-10;
/// Closed-form algebra (extrapolation matrix, invariants).
const EXACT_TOL: f64 = 1e-12;
/// Cantilever and cylinder against the closed forms on converged meshes.
const CLOSED_FORM_TOL: f64 = 0.02;
/// Against CalculiX's `S` at the integration points, relative to the peak von Mises
/// (the issue asks 1 %; ccx prints `S` to about 7 significant digits).
const CCX_TOL: f64 = 1e-5;

fn material() -> IsotropicElastic {
    IsotropicElastic::new(E, NU).expect("material")
}

/// Deterministic pseudo-random numbers in [-1, 1] (a fixed LCG).
fn jitter(seed: &mut u64) -> f64 {
    *seed = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    ((*seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
}

/// A general displacement gradient (strain plus rotation) and its exact stress.
fn linear_field() -> (Matrix3<f64>, Vector3<f64>, Stress) {
    let a = Matrix3::new(
        1.0e-3, 0.4e-3, -0.7e-3, -0.2e-3, -0.5e-3, 0.9e-3, 0.3e-3, 0.6e-3, 0.8e-3,
    );
    let c = Vector3::new(0.01, -0.02, 0.03);
    let eps = (a + a.transpose()) * 0.5;
    let (l, g) = (material().lame_lambda(), material().shear_modulus());
    let s = eps * (2.0 * g) + Matrix3::identity() * (l * eps.trace());
    (
        a,
        c,
        Stress::new(
            s[(0, 0)],
            s[(1, 1)],
            s[(2, 2)],
            s[(0, 1)],
            s[(1, 2)],
            s[(2, 0)],
        ),
    )
}

fn rel_err(s: &Stress, exact: &Stress) -> f64 {
    (s - exact).norm() / exact.norm()
}

fn distorted_hex8(seed: u64) -> [Point3<f64>; 8] {
    let mut seed = seed;
    element::CORNERS.map(|c| {
        Point3::new(
            2.0 * c[0] + 0.4 * jitter(&mut seed),
            1.5 * c[1] + 0.3 * jitter(&mut seed),
            c[2] + 0.2 * jitter(&mut seed),
        )
    })
}

/// A distorted 20-node element: jittered corners and curved (jittered mid-edge) edges.
fn distorted_hex20(seed: u64) -> [Point3<f64>; 20] {
    let corners = distorted_hex8(seed);
    let edges = hex20_edge_corners();
    let mut s = seed + 1;
    std::array::from_fn(|i| match i {
        0..8 => corners[i],
        _ => {
            let [a, b] = edges[i - 8];
            let m = nalgebra::center(&corners[a], &corners[b]);
            m + Vector3::new(jitter(&mut s), jitter(&mut s), jitter(&mut s)) * 0.1
        }
    })
}

#[test]
fn extrapolation_matrix_inverts_the_gauss_shape_matrix() {
    let e = extrapolation_matrix();
    let m = nalgebra::SMatrix::<f64, 8, 8>::from_fn(|g, i| hex8::shape(hex8::gauss_points()[g])[i]);
    let err = (e * m - nalgebra::SMatrix::<f64, 8, 8>::identity())
        .abs()
        .max();
    println!("|E M - I|_max = {err:e}, E_00 = {}", e[(0, 0)]);
    assert!(err < EXACT_TOL);
    let diag = (1.0 + 3f64.sqrt()).powi(3) / 8.0;
    assert!((e[(0, 0)] - diag).abs() < EXACT_TOL);
    // A trilinear field sampled at the Gauss points comes back exactly at the corners.
    let f = |p: [f64; 3]| 1.0 + 2.0 * p[0] - p[1] + 0.5 * p[2] + p[0] * p[1] * p[2];
    let gauss: [Stress; 8] = hex8::gauss_points().map(|p| Stress::repeat(f(p)));
    for (i, s) in stress::extrapolate_to_corners(&gauss).iter().enumerate() {
        assert!(
            (s[0] - f(element::CORNERS[i])).abs() < EXACT_TOL,
            "corner {i}"
        );
    }
}

fn hex8_patch_error(kind: ElementKind, x: &[Point3<f64>; 8]) -> f64 {
    let (a, c, exact) = linear_field();
    let u = x.map(|p| a * p.coords + c);
    let s = hex8_gauss_stresses(kind, x, &u, &material().d_matrix(), 0).expect("stress");
    s.iter().map(|g| rel_err(g, &exact)).fold(0.0, f64::max)
}

#[test]
fn patch_test_hex8_and_hex8i_gauss_stresses_are_exact_on_distorted_elements() {
    for seed in [3, 11, 42] {
        let x = distorted_hex8(seed);
        for kind in [ElementKind::C3D8, ElementKind::C3D8I] {
            let err = hex8_patch_error(kind, &x);
            println!("seed {seed} {kind:?}: max relative Gauss-point error {err:e}");
            assert!(err < PATCH_TOL, "{kind:?} seed {seed}: {err:e}");
        }
        // CalculiX's C3D8I (no det J0 / det J factor) fails the patch test on a
        // distorted element: its modes are excited by a constant strain.
        let ccx = hex8_patch_error(ElementKind::C3D8ICalculix, &x);
        println!("seed {seed} C3D8ICalculix: {ccx:e}");
        assert!(ccx > 1e3 * PATCH_TOL, "seed {seed}: {ccx:e}");
    }
}

/// Pure bending about y with curvature kappa: u_x = k x z, u_y = -nu k y z,
/// u_z = -k x^2 / 2 + nu k (y^2 - z^2) / 2, so sigma_xx = E k z and every other
/// component is zero.
fn pure_bending(p: &Point3<f64>, k: f64) -> Vector3<f64> {
    Vector3::new(
        k * p.x * p.z,
        -NU * k * p.y * p.z,
        -0.5 * k * p.x * p.x + 0.5 * NU * k * (p.y * p.y - p.z * p.z),
    )
}

#[test]
fn pure_bending_of_a_c3d8i_brick_is_exact_through_its_recovered_modes() {
    // A rectangular brick away from the origin: the quadratic part of the field is
    // carried by the incompatible modes, which the recovery must put back.
    let (lo, size) = (Vector3::new(2.0, -1.0, 0.5), Vector3::new(4.0, 2.0, 3.0));
    let x = element::CORNERS
        .map(|c| Point3::from(lo + Vector3::from_fn(|i, _| 0.5 * (c[i] + 1.0) * size[i])));
    let kappa = 1e-4;
    let u = x.map(|p| pure_bending(&p, kappa));
    let d = material().d_matrix();
    let centre: Vector3<f64> = x.iter().map(|p| p.coords).sum::<Vector3<f64>>() / 8.0;
    let s8i = hex8_gauss_stresses(ElementKind::C3D8I, &x, &u, &d, 0).expect("C3D8I");
    let s8 = hex8_gauss_stresses(ElementKind::C3D8, &x, &u, &d, 0).expect("C3D8");
    let g = material().shear_modulus();
    let (mut err, mut parasitic): (f64, f64) = (0.0, 0.0);
    for (k, xi) in hex8::gauss_points().iter().enumerate() {
        let p: Vector3<f64> = x
            .iter()
            .zip(hex8::shape(*xi))
            .map(|(p, w)| p.coords * w)
            .sum();
        let exact = Stress::new(E * kappa * p.z, 0.0, 0.0, 0.0, 0.0, 0.0);
        err = err.max(rel_err(&s8i[k], &exact));
        // C3D8 interpolates u_z linearly in x: parasitic shear G k (x - x_c).
        let tau = g * kappa * (p.x - centre.x);
        parasitic = parasitic.max((s8[k][5] - tau).abs() / tau.abs());
    }
    println!("pure bending: C3D8I max relative error {err:e}; C3D8 parasitic shear {parasitic:e}");
    assert!(err < PATCH_TOL);
    assert!(parasitic < PATCH_TOL);
}

#[test]
fn patch_test_hex20_gauss_and_nodal_stresses_are_exact_on_a_distorted_element() {
    let (a, c, exact) = linear_field();
    let d = material().d_matrix();
    let x = distorted_hex20(5);
    let u = x.map(|p| a * p.coords + c);
    for rule in [Integration::Reduced, Integration::Full] {
        let s = hex20_gauss_stresses(rule, &x, &u, &d, 0).expect("stress");
        assert_eq!(s.len(), hex20_gauss_points(rule).len());
        let err = s.iter().map(|g| rel_err(g, &exact)).fold(0.0, f64::max);
        println!("{rule:?}: {} points, max relative error {err:e}", s.len());
        assert!(err < PATCH_TOL);
    }
    let g = hex20_corner_gauss_stresses(&x, &u, &d, 0).expect("stress");
    let nodal = hex20_nodal_from_gauss(&g);
    let err = nodal.iter().map(|s| rel_err(s, &exact)).fold(0.0, f64::max);
    println!("hex20 nodal: max relative error {err:e}");
    assert!(err < PATCH_TOL);
}

/// A 3 x 3 x 3 box of unit cubes with every node moved by up to 0.25 (distorted
/// elements).
fn jittered_box(mut seed: u64) -> BoxMesh {
    let mut m = BoxMesh::new([3.0, 3.0, 3.0], [3, 3, 3]);
    for p in m.nodes.iter_mut() {
        for c in 0..3 {
            p[c] += 0.25 * jitter(&mut seed);
        }
    }
    m
}

/// Several fields at once (the stress stage's positions): each element's blocks are
/// shared, so a linear field still gives its constant stress (the patch test, C3D8 and
/// C3D8I), twice the field twice the stress, and a non-linear field the bits of the one-field
/// recovery, for the three element kinds.
#[test]
fn nodal_stresses_of_several_fields_are_those_of_each_field() {
    let m = jittered_box(11);
    let (a, c, exact) = linear_field();
    let linear: Vec<_> = m.nodes.iter().map(|p| a * p.coords + c).collect();
    let double: Vec<_> = linear.iter().map(|u| 2.0 * u).collect();
    let bent: Vec<_> = m
        .nodes
        .iter()
        .map(|p| Vector3::new(1e-3 * p.x * p.y, -2e-3 * p.z * p.z, 5e-4 * p.x * p.z))
        .collect();
    let fields = vec![linear, double, bent.clone()];
    for kind in [
        ElementKind::C3D8,
        ElementKind::C3D8I,
        ElementKind::C3D8ICalculix,
    ] {
        let many =
            stress::nodal_stresses_of_fields(&m.nodes, &m.elements, &fields, &material(), kind)
                .expect("fields");
        // CalculiX's mode scaling does not pass the patch test on distorted elements
        // (its known defect, the reason for `ModeScaling::PatchTest`).
        if kind != ElementKind::C3D8ICalculix {
            let err = many[0]
                .stress
                .iter()
                .map(|s| rel_err(s, &exact))
                .fold(0.0, f64::max);
            assert!(err < PATCH_TOL, "{kind:?}: {err:e}");
        }
        for (s1, s2) in many[0].stress.iter().zip(&many[1].stress) {
            assert!(rel_err(&(s2 / 2.0), s1) < 1e-12, "{kind:?}: {s1:?} {s2:?}");
        }
        let one = stress::nodal_stresses(&m.nodes, &m.elements, &bent, &material(), kind)
            .expect("one field");
        assert_eq!(many[2].stress, one.stress, "{kind:?}");
    }
}

#[test]
fn patch_test_nodal_stresses_of_a_distorted_mesh_are_the_constant_stress() {
    let m = jittered_box(7);
    let (a, c, exact) = linear_field();
    let u: Vec<_> = m.nodes.iter().map(|p| a * p.coords + c).collect();
    for kind in [ElementKind::C3D8, ElementKind::C3D8I] {
        let n =
            stress::nodal_stresses(&m.nodes, &m.elements, &u, &material(), kind).expect("nodal");
        let err = n
            .stress
            .iter()
            .map(|s| rel_err(s, &exact))
            .fold(0.0, f64::max);
        println!("{kind:?} mesh nodal: max relative error {err:e}");
        assert!(err < PATCH_TOL);
        assert_eq!(n.elements[m.id(1, 1, 1)], 8);
        assert_eq!(n.elements[m.id(0, 0, 0)], 1);
    }
    let m20 = to_hex20(&m.nodes, &m.elements, |a, b| nalgebra::center(&a, &b));
    let u20: Vec<_> = m20.nodes.iter().map(|p| a * p.coords + c).collect();
    let n =
        stress::nodal_stresses_hex20(&m20.nodes, &m20.elements, &u20, &material()).expect("nodal");
    let err = n
        .stress
        .iter()
        .map(|s| rel_err(s, &exact))
        .fold(0.0, f64::max);
    println!("hex20 mesh nodal: max relative error {err:e}");
    assert!(err < PATCH_TOL);
}

#[test]
fn bad_input_is_a_typed_error() {
    use facegear::fe::FeError;
    let mut m = BoxMesh::new([1.0; 3], [1, 1, 1]);
    let u = vec![Vector3::zeros(); 3];
    let r = stress::nodal_stresses(&m.nodes, &m.elements, &u, &material(), ElementKind::C3D8);
    assert!(matches!(
        r,
        Err(FeError::DimensionMismatch {
            expected: 8,
            found: 3,
            ..
        })
    ));
    let u = vec![Vector3::zeros(); 8];
    let mut bad = m.elements.clone();
    bad[0][6] = 8;
    let r = stress::gauss_stresses(&m.nodes, &bad, &u, &material(), ElementKind::C3D8I);
    assert!(matches!(r, Err(FeError::NodeOutOfRange { node: 8, .. })));
    // Swapping the top and bottom faces inverts the element.
    let e = m.elements[0];
    m.elements[0] = [e[4], e[5], e[6], e[7], e[0], e[1], e[2], e[3]];
    for kind in [ElementKind::C3D8, ElementKind::C3D8I] {
        let r = stress::gauss_stresses(&m.nodes, &m.elements, &u, &material(), kind);
        assert!(
            matches!(r, Err(FeError::NonPositiveJacobian { element: 0, .. })),
            "{kind:?}: {r:?}"
        );
    }
}

#[test]
fn principal_stresses_and_von_mises_match_closed_forms() {
    // Uniaxial 100 MPa: sigma_1 = 100, von Mises 100.
    let uni = Stress::new(100.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    assert!((von_mises(&uni) - 100.0).abs() < EXACT_TOL * 100.0);
    assert!((principal(&uni).values[0] - 100.0).abs() < EXACT_TOL * 100.0);
    // Pure shear tau = 50 in xy: principal +-50 along (1, +-1, 0)/sqrt 2, von Mises sqrt3 tau.
    let shear = Stress::new(0.0, 0.0, 0.0, 50.0, 0.0, 0.0);
    let p = principal(&shear);
    for (v, e) in p.values.iter().zip([50.0, 0.0, -50.0]) {
        assert!((v - e).abs() < EXACT_TOL * 50.0, "{:?}", p.values);
    }
    assert!((p.directions[0].x.abs() - 0.5f64.sqrt()).abs() < EXACT_TOL);
    assert!((von_mises(&shear) - 3f64.sqrt() * 50.0).abs() < EXACT_TOL * 50.0);
    // A rotated diag(300, -120, 40): the eigenvalues come back sorted, and von Mises
    // equals its principal-stress form.
    let r = Rotation3::from_euler_angles(0.3, -0.7, 1.1).into_inner();
    let t = r * Matrix3::from_diagonal(&Vector3::new(-120.0, 300.0, 40.0)) * r.transpose();
    let s = Stress::new(
        t[(0, 0)],
        t[(1, 1)],
        t[(2, 2)],
        t[(0, 1)],
        t[(1, 2)],
        t[(2, 0)],
    );
    let p = principal(&s);
    for (v, e) in p.values.iter().zip([300.0, 40.0, -120.0]) {
        assert!((v - e).abs() < EXACT_TOL * 300.0, "{:?}", p.values);
    }
    let vm = ((420f64.powi(2) + 160f64.powi(2) + 260f64.powi(2)) / 2.0).sqrt();
    assert!((von_mises(&s) - vm).abs() < EXACT_TOL * vm);
    // Each direction is an eigenvector: T n = sigma n.
    for (v, n) in p.values.iter().zip(&p.directions) {
        assert!((stress::tensor(&s) * n - n * *v).norm() < EXACT_TOL * 300.0);
    }
}

/// A 20-node mesh from an 8-node one: a mid-edge node per edge at `mid(a, b)`.
struct Mesh20 {
    nodes: Vec<Point3<f64>>,
    elements: Vec<[usize; 20]>,
}

fn to_hex20(
    nodes: &[Point3<f64>],
    elements: &[[usize; 8]],
    mid: impl Fn(Point3<f64>, Point3<f64>) -> Point3<f64>,
) -> Mesh20 {
    let edges = hex20_edge_corners();
    let mut all = nodes.to_vec();
    let mut ids: HashMap<(usize, usize), usize> = HashMap::new();
    let elements = elements
        .iter()
        .map(|e| {
            std::array::from_fn(|i| match i {
                0..8 => e[i],
                _ => {
                    let [a, b] = edges[i - 8].map(|k| e[k]);
                    *ids.entry((a.min(b), a.max(b))).or_insert_with(|| {
                        all.push(mid(nodes[a], nodes[b]));
                        all.len() - 1
                    })
                }
            })
        })
        .collect();
    Mesh20 {
        nodes: all,
        elements,
    }
}

/// Cantilever 100 x 10 x 10 mm clamped at x = 0, tip load P in -z.
const BEAM_L: f64 = L;
const BEAM_H: f64 = H;
const BEAM_P: f64 = 1000.0;

/// Bending stress of the beam theory (Saint-Venant flexure) at section x, fibre z (from the base):
/// sigma_xx = M (z - H/2) / I, M = P (L - x) (top fibre in tension).
fn beam_sigma(x: f64, z: f64) -> f64 {
    let i = BEAM_H.powi(4) / 12.0;
    BEAM_P * (BEAM_L - x) * (z - BEAM_H / 2.0) / i
}

/// Every node at x = 0 held in all three components.
fn clamp_nodes(nodes: &[Point3<f64>]) -> Vec<Dirichlet> {
    nodes
        .iter()
        .enumerate()
        .filter(|(_, p)| p.x.abs() < 1e-9)
        .flat_map(|(n, _)| Dirichlet::fix_node(n))
        .collect()
}

/// Solves the system for `loads`, returning the nodal displacements.
fn solve(sys: &facegear::fe::LinearSystem, loads: &[NodalLoad]) -> Vec<Vector3<f64>> {
    let chol = SymbolicCholesky::analyze(&sys.stiffness)
        .and_then(|s| s.factor(&sys.stiffness))
        .expect("factor");
    let f = sys.load_vector(loads).expect("rhs");
    let x = chol.solve(&f).expect("solve");
    sys.displacements(&x).expect("expand")
}

/// Tip loads of a bilinear face (corner weights 1/4 of each face element).
fn tip_loads_hex8(m: &BoxMesh) -> Vec<NodalLoad> {
    let n = m.n;
    let mut out = Vec::new();
    for k in 0..=n[2] {
        for j in 0..=n[1] {
            let wj = if j == 0 || j == n[1] { 0.5 } else { 1.0 } / n[1] as f64;
            let wk = if k == 0 || k == n[2] { 0.5 } else { 1.0 } / n[2] as f64;
            out.push(NodalLoad {
                node: m.id(n[0], j, k),
                force: Vector3::new(0.0, 0.0, -BEAM_P * wj * wk),
            });
        }
    }
    out
}

/// Largest error of the nodal sigma_xx on the top and bottom fibres at mid-span
/// (x = L/2) against M c / I, relative to M c / I.
fn midspan_fibre_error(nodes: &[Point3<f64>], s: &stress::NodalStresses) -> (f64, f64) {
    let x = BEAM_L / 2.0;
    let peak = beam_sigma(x, BEAM_H);
    let mut worst: f64 = 0.0;
    let mut worst_vm: f64 = 0.0;
    let mut seen = 0;
    for (p, sn) in nodes.iter().zip(&s.stress) {
        let fibre = p.z.abs() < 1e-9 || (p.z - BEAM_H).abs() < 1e-9;
        if (p.x - x).abs() < 1e-9 && fibre {
            worst = worst.max((sn[0] - beam_sigma(x, p.z)).abs() / peak);
            // Top fibre: the largest principal stress, the tension side.
            if p.z > 0.0 {
                worst = worst.max((principal(sn).values[0] - peak).abs() / peak);
            }
            worst_vm = worst_vm.max((von_mises(sn) - peak).abs() / peak);
            seen += 1;
        }
    }
    assert!(seen >= 4, "{seen} fibre nodes at mid-span");
    (worst, worst_vm)
}

/// Largest error of sigma_xx at the Gauss points of the elements whose centroid lies
/// in the middle fifth of the span, against M(x_g)(z_g - H/2)/I, relative to the
/// peak M c / I of the section x_g.
fn midspan_gauss_error(nodes: &[Point3<f64>], elements: &[[usize; 8]], g: &[[Stress; 8]]) -> f64 {
    let mut worst: f64 = 0.0;
    for (e, gs) in elements.iter().zip(g) {
        let x = e.map(|n| nodes[n]);
        let centre: f64 = x.iter().map(|p| p.x).sum::<f64>() / 8.0;
        if (centre - BEAM_L / 2.0).abs() > BEAM_L / 10.0 {
            continue;
        }
        for (xi, s) in hex8::gauss_points().iter().zip(gs) {
            let n = hex8::shape(*xi);
            let p: Vector3<f64> = x.iter().zip(n).map(|(p, w)| p.coords * w).sum();
            let peak = beam_sigma(p.x, BEAM_H);
            worst = worst.max((s[0] - beam_sigma(p.x, p.z)).abs() / peak);
        }
    }
    worst
}

#[test]
fn cantilever_c3d8i_midspan_bending_stress_is_mc_over_i() {
    let mut errors = Vec::new();
    for n in [[10, 2, 2], [20, 4, 4], [40, 6, 6]] {
        let m = BoxMesh::new([BEAM_L, BEAM_H, BEAM_H], n);
        let clamp = clamp_nodes(&m.nodes);
        let kind = ElementKind::C3D8I;
        let sys = assemble(&m.nodes, &m.elements, &material(), kind, &clamp).expect("assembly");
        let u = solve(&sys, &tip_loads_hex8(&m));
        let nodal =
            stress::nodal_stresses(&m.nodes, &m.elements, &u, &material(), kind).expect("nodal");
        let (fibre, vm) = midspan_fibre_error(&m.nodes, &nodal);
        let gauss =
            stress::gauss_stresses(&m.nodes, &m.elements, &u, &material(), kind).expect("gauss");
        let g = midspan_gauss_error(&m.nodes, &m.elements, &gauss);
        println!(
            "C3D8I {n:?}: mid-span fibre sigma_xx / sigma_1 error {:.3} %, von Mises {:.3} %, \
             Gauss points {:.3} % (M c / I = {:.1} MPa)",
            100.0 * fibre,
            100.0 * vm,
            100.0 * g,
            beam_sigma(BEAM_L / 2.0, BEAM_H)
        );
        errors.push((fibre, vm, g));
    }
    // Each measure falls with the mesh (the Gauss-point error is the element's: C3D8I
    // carries one bending moment per element, so at x_g = x_c +- h / (2 sqrt 3) it is
    // off by about h / (2 sqrt 3 (L - x))).
    for w in errors.windows(2) {
        assert!(
            w[1].0 < w[0].0 && w[1].1 < w[0].1 && w[1].2 < w[0].2,
            "{errors:?}"
        );
    }
    let (fibre, vm, g) = errors[errors.len() - 1];
    assert!(fibre < CLOSED_FORM_TOL && vm < CLOSED_FORM_TOL && g < CLOSED_FORM_TOL);
}

#[test]
fn cantilever_c3d20r_midspan_bending_stress_is_mc_over_i() {
    let n = [10, 2, 2];
    let m8 = BoxMesh::new([BEAM_L, BEAM_H, BEAM_H], n);
    let m = to_hex20(&m8.nodes, &m8.elements, |a, b| nalgebra::center(&a, &b));
    let clamp = clamp_nodes(&m.nodes);
    let sys = assemble_hex20(
        &m.nodes,
        &m.elements,
        &material(),
        Integration::Reduced,
        &clamp,
    )
    .expect("assembly");
    let u = solve(&sys, &tip_loads_hex20(&m));
    let nodal =
        stress::nodal_stresses_hex20(&m.nodes, &m.elements, &u, &material()).expect("nodal");
    let (fibre, vm) = midspan_fibre_error(&m.nodes, &nodal);
    println!(
        "C3D20R {n:?}: mid-span fibre sigma_xx / sigma_1 error {:.3} %, von Mises {:.3} %",
        100.0 * fibre,
        100.0 * vm
    );
    assert!(fibre < CLOSED_FORM_TOL && vm < CLOSED_FORM_TOL);
}

/// Consistent nodal forces of the uniform tip traction on the 20-node faces at x = L:
/// integrated with the element's own shape functions on its face xi = +1.
fn tip_loads_hex20(m: &Mesh20) -> Vec<NodalLoad> {
    let area = BEAM_H * BEAM_H;
    face_loads(
        m,
        0,
        1.0,
        |_| Vector3::new(0.0, 0.0, -BEAM_P / area),
        |p| (p.x - BEAM_L).abs() < 1e-9,
    )
}

/// Nodal forces $\int_{face} N_i\, t\, dA$ on the faces `xi[dir] = side` of the
/// elements whose face nodes all satisfy `on_face`, with traction `t(x)` (3x3 Gauss).
fn face_loads(
    m: &Mesh20,
    dir: usize,
    side: f64,
    t: impl Fn(&Point3<f64>) -> Vector3<f64>,
    on_face: impl Fn(&Point3<f64>) -> bool,
) -> Vec<NodalLoad> {
    let local = hex20::node_coordinates();
    let face: Vec<usize> = (0..20).filter(|&i| local[i][dir] == side).collect();
    let (a, b) = ((dir + 1) % 3, (dir + 2) % 3);
    let rule = hex20::gauss(Integration::Full);
    let mut forces: HashMap<usize, Vector3<f64>> = HashMap::new();
    for e in &m.elements {
        let x = e.map(|n| m.nodes[n]);
        if !face.iter().all(|&i| on_face(&x[i])) {
            continue;
        }
        for &(s, ws) in &rule {
            for &(r, wr) in &rule {
                let mut xi = [0.0; 3];
                (xi[dir], xi[a], xi[b]) = (side, s, r);
                let (n, g) = hex20::shape(xi);
                let mut pos = Vector3::zeros();
                let (mut ta, mut tb) = (Vector3::zeros(), Vector3::zeros());
                for i in 0..20 {
                    pos += x[i].coords * n[i];
                    ta += x[i].coords * g[i][a];
                    tb += x[i].coords * g[i][b];
                }
                let da = ta.cross(&tb).norm() * ws * wr;
                let f = t(&Point3::from(pos)) * da;
                for &i in &face {
                    *forces.entry(e[i]).or_insert_with(Vector3::zeros) += f * n[i];
                }
            }
        }
    }
    let mut out: Vec<NodalLoad> = forces
        .into_iter()
        .map(|(node, force)| NodalLoad { node, force })
        .collect();
    out.sort_by_key(|l| l.node);
    out
}

/// Thick-walled cylinder, inner radius a, outer b, internal pressure p, plane strain.
const CYL_A: f64 = 10.0;
const CYL_B: f64 = 20.0;
const CYL_P: f64 = 100.0;
const CYL_T: f64 = 2.0;

/// Lamé: sigma_r = A - B / r^2, sigma_theta = A + B / r^2, sigma_z = 2 nu A.
fn lame(r: f64) -> (f64, f64, f64) {
    let den = CYL_B * CYL_B - CYL_A * CYL_A;
    let a = CYL_P * CYL_A * CYL_A / den;
    let b = CYL_P * CYL_A * CYL_A * CYL_B * CYL_B / den;
    (a - b / (r * r), a + b / (r * r), 2.0 * NU * a)
}

/// A quarter annulus of `nr` x `nt` x 1 hexahedra (xi radial, eta circumferential).
fn quarter_annulus(nr: usize, nt: usize) -> Mesh20 {
    let polar = |r: f64, t: f64, z: f64| Point3::new(r * t.cos(), r * t.sin(), z);
    let id = |i: usize, j: usize, k: usize| i + (nr + 1) * (j + (nt + 1) * k);
    let mut nodes = Vec::new();
    for k in 0..=1 {
        for j in 0..=nt {
            for i in 0..=nr {
                let r = CYL_A + (CYL_B - CYL_A) * i as f64 / nr as f64;
                let t = std::f64::consts::FRAC_PI_2 * j as f64 / nt as f64;
                nodes.push(polar(r, t, CYL_T * k as f64));
            }
        }
    }
    let mut elements = Vec::new();
    for j in 0..nt {
        for i in 0..nr {
            let (a, b) = (id(i, j, 0), id(i, j, 1));
            let (c, d) = (id(i + 1, j, 0), id(i + 1, j, 1));
            let (e, f) = (id(i + 1, j + 1, 0), id(i + 1, j + 1, 1));
            let (g, h) = (id(i, j + 1, 0), id(i, j + 1, 1));
            elements.push([a, c, e, g, b, d, f, h]);
        }
    }
    // Mid-edge nodes on the true arcs: mean radius, mean angle, mean height.
    to_hex20(&nodes, &elements, |p, q| {
        let (rp, rq) = (p.coords.xy().norm(), q.coords.xy().norm());
        let (tp, tq) = (p.y.atan2(p.x), q.y.atan2(q.x));
        polar(0.5 * (rp + rq), 0.5 * (tp + tq), 0.5 * (p.z + q.z))
    })
}

/// (sigma_r, sigma_theta, sigma_z) of a stress at point `p`.
fn polar_components(p: &Point3<f64>, s: &Stress) -> (f64, f64, f64) {
    let t = stress::tensor(s);
    let er = Vector3::new(p.x, p.y, 0.0).normalize();
    let et = Vector3::new(-er.y, er.x, 0.0);
    (er.dot(&(t * er)), et.dot(&(t * et)), s[2])
}

#[test]
fn thick_cylinder_c3d20r_and_c3d20_stresses_match_lame() {
    let coarse = cylinder_errors(4, 12, Integration::Reduced);
    let fine = cylinder_errors(8, 12, Integration::Reduced);
    let full = cylinder_errors(8, 12, Integration::Full);
    // Extrapolation converges with the mesh: the nodal error at least halves.
    assert!(fine[1] < 0.5 * coarse[1], "{coarse:?} -> {fine:?}");
    for err in fine.into_iter().chain(full) {
        assert!(err < CLOSED_FORM_TOL, "{fine:?} {full:?}");
    }
}

/// [Gauss-point, nodal, bore hoop, bore radial] errors of the `nr` x `nt` quarter
/// (C3D20R for `Reduced`, C3D20 for `Full`).
fn cylinder_errors(nr: usize, nt: usize, rule: Integration) -> [f64; 4] {
    let m = quarter_annulus(nr, nt);
    let mut clamp = Vec::new();
    for (n, p) in m.nodes.iter().enumerate() {
        clamp.push(Dirichlet {
            node: n,
            component: 2,
            value: 0.0,
        });
        if p.y.abs() < 1e-9 {
            clamp.push(Dirichlet {
                node: n,
                component: 1,
                value: 0.0,
            });
        }
        if p.x.abs() < 1e-9 {
            clamp.push(Dirichlet {
                node: n,
                component: 0,
                value: 0.0,
            });
        }
    }
    let inner = |p: &Point3<f64>| (p.coords.xy().norm() - CYL_A).abs() < 1e-9;
    let loads = face_loads(
        &m,
        0,
        -1.0,
        |p| Vector3::new(p.x, p.y, 0.0).normalize() * CYL_P,
        inner,
    );
    let sys = assemble_hex20(&m.nodes, &m.elements, &material(), rule, &clamp).expect("assembly");
    let u = solve(&sys, &loads);
    let peak = lame(CYL_A).1;
    // Gauss points: each component against Lamé at the point, relative to the peak hoop.
    let gauss =
        stress::gauss_stresses_hex20(&m.nodes, &m.elements, &u, &material(), rule).expect("gauss");
    let mut gauss_err: f64 = 0.0;
    for (e, gs) in m.elements.iter().zip(&gauss) {
        for (xi, s) in hex20_gauss_points(rule).iter().zip(gs) {
            let (n, _) = hex20::shape(*xi);
            let p: Vector3<f64> = e.iter().zip(n).map(|(&k, w)| m.nodes[k].coords * w).sum();
            let p = Point3::from(p);
            let (sr, st, sz) = polar_components(&p, s);
            let (lr, lt, lz) = lame(p.coords.xy().norm());
            gauss_err =
                gauss_err.max(((sr - lr).abs().max((st - lt).abs()).max((sz - lz).abs())) / peak);
        }
    }
    // Nodes: the same, and at the bore the hoop stress (the peak) and sigma_r = -p.
    let nodal =
        stress::nodal_stresses_hex20(&m.nodes, &m.elements, &u, &material()).expect("nodal");
    let (mut nodal_err, mut bore_hoop, mut bore_radial): (f64, f64, f64) = (0.0, 0.0, 0.0);
    for (p, s) in m.nodes.iter().zip(&nodal.stress) {
        let (sr, st, sz) = polar_components(p, s);
        let (lr, lt, lz) = lame(p.coords.xy().norm());
        nodal_err =
            nodal_err.max(((sr - lr).abs().max((st - lt).abs()).max((sz - lz).abs())) / peak);
        if inner(p) {
            bore_hoop = bore_hoop.max((st - lt).abs() / lt);
            bore_radial = bore_radial.max((sr + CYL_P).abs() / CYL_P);
        }
    }
    println!(
        "cylinder {rule:?} {nr}x{nt}: sigma_theta(a) = {peak:.3} MPa; Gauss points max error {:.3} %, \
         nodes {:.3} % (of the peak); bore hoop {:.3} %, bore radial {:.3} % (of p)",
        100.0 * gauss_err,
        100.0 * nodal_err,
        100.0 * bore_hoop,
        100.0 * bore_radial
    );
    [gauss_err, nodal_err, bore_hoop, bore_radial]
}

/// A 20 x 2 x 2 cantilever (L x H x H) with its interior nodes jittered by 10 % of a
/// cell, as 8-node elements.
fn distorted_beam() -> BoxMesh {
    let n = [20, 2, 2];
    let mut m = BoxMesh::new([BEAM_L, BEAM_H, BEAM_H], n);
    let mut seed = 19;
    for node in 0..m.nodes.len() {
        let shift = Vector3::new(
            0.5 * jitter(&mut seed),
            0.5 * jitter(&mut seed),
            0.5 * jitter(&mut seed),
        );
        if !m.on_boundary(node) {
            m.nodes[node] += shift;
        }
    }
    m
}

/// Natural coordinates of ccx's 2x2x2 integration points (`gauss3d2`, xi fastest).
fn ccx_gauss_2x2x2() -> [[f64; 3]; 8] {
    let g = 1.0 / 3f64.sqrt();
    std::array::from_fn(|k| [0, 1, 2].map(|c| if (k >> c) & 1 == 1 { g } else { -g }))
}

/// The index in `ours` of each ccx integration point.
fn ccx_to_ours(ours: &[[f64; 3]]) -> [usize; 8] {
    ccx_gauss_2x2x2().map(|p| {
        ours.iter()
            .position(|q| (0..3).all(|c| (p[c] - q[c]).abs() < 1e-12))
            .expect("same points")
    })
}

/// `(element, point) -> [sxx, syy, szz, sxy, sxz, syz]` of the last `stresses` block.
fn ccx_stresses(dat: &str) -> HashMap<(usize, usize), [f64; 6]> {
    let start = dat.rfind(" stresses (elem").expect("a stress block");
    dat[start..]
        .lines()
        .skip(1)
        .map(|l| l.split_whitespace().collect::<Vec<_>>())
        .skip_while(|w| w.is_empty())
        .take_while(|w| w.len() == 8)
        .map(|w| {
            let v: Vec<f64> = w[2..].iter().map(|x| x.parse().expect("number")).collect();
            let key = (w[0].parse().expect("elem"), w[1].parse().expect("ip"));
            (key, [v[0], v[1], v[2], v[3], v[4], v[5]])
        })
        .collect()
}

/// Largest difference of any stress component at any integration point between ours
/// (`gauss[element][point]`, Voigt xy, yz, zx) and ccx's, relative to the largest
/// von Mises stress of the mesh.
fn ccx_difference(
    gauss: &[Vec<Stress>],
    map: &[usize; 8],
    ccx: &HashMap<(usize, usize), [f64; 6]>,
) -> f64 {
    assert_eq!(
        ccx.len(),
        8 * gauss.len(),
        "every integration point printed"
    );
    let peak = gauss.iter().flatten().map(von_mises).fold(0.0, f64::max);
    let mut worst: f64 = 0.0;
    for (e, gs) in gauss.iter().enumerate() {
        for (k, &ours) in map.iter().enumerate() {
            let c = ccx[&(e + 1, k + 1)];
            let s = &gs[ours];
            let theirs = Stress::new(c[0], c[1], c[2], c[3], c[5], c[4]);
            worst = worst.max((s - theirs).abs().max() / peak);
        }
    }
    worst
}

/// Writes the mesh, the clamp, the tip loads and `*EL PRINT` of `S`, runs ccx.
fn ccx_run(nodes: &[Point3<f64>], lines: &[String], kind: &str, loads: &[NodalLoad]) -> String {
    use std::fmt::Write as _;
    let mut s = String::from("*HEADING\nstress recovery cross-check\n*NODE, NSET=NALL\n");
    for (i, p) in nodes.iter().enumerate() {
        writeln!(s, "{}, {:.15e}, {:.15e}, {:.15e}", i + 1, p.x, p.y, p.z).expect("write");
    }
    writeln!(s, "*ELEMENT, TYPE={kind}, ELSET=EALL").expect("write");
    for l in lines {
        s.push_str(l);
    }
    common_ccx::write_cantilever_tail(&mut s, loads, &clamp_nodes(nodes), (E, NU), 15);
    let s = s.replace("*END STEP", "*EL PRINT, ELSET=EALL\nS\n*END STEP");
    common_ccx::run_ccx(&s)
}

#[test]
#[ignore = "runs CalculiX (ccx)"]
fn gauss_point_stresses_match_calculix_on_a_distorted_cantilever() {
    let m = distorted_beam();
    let loads = tip_loads_hex8(&m);
    let clamp = clamp_nodes(&m.nodes);
    let lines: Vec<String> = m
        .elements
        .iter()
        .enumerate()
        .map(|(i, e)| {
            let ids: Vec<String> = e.iter().map(|n| (n + 1).to_string()).collect();
            format!("{}, {}\n", i + 1, ids.join(", "))
        })
        .collect();
    let map = ccx_to_ours(&hex8::gauss_points());
    for kind in [ElementKind::C3D8, ElementKind::C3D8ICalculix] {
        let sys = assemble(&m.nodes, &m.elements, &material(), kind, &clamp).expect("assembly");
        let u = solve(&sys, &loads);
        let gauss: Vec<Vec<Stress>> =
            stress::gauss_stresses(&m.nodes, &m.elements, &u, &material(), kind)
                .expect("gauss")
                .iter()
                .map(|g| g.to_vec())
                .collect();
        let dat = ccx_run(&m.nodes, &lines, kind.name(), &loads);
        let diff = ccx_difference(&gauss, &map, &ccx_stresses(&dat));
        println!(
            "{kind:?} vs ccx {}: max difference {:.3e} of the peak von Mises",
            kind.name(),
            diff
        );
        assert!(diff < CCX_TOL, "{kind:?}: {diff}");
        if kind == ElementKind::C3D8ICalculix {
            // The patch-test C3D8I is a different element on this distorted mesh: the
            // comparison tells them apart.
            let own = ElementKind::C3D8I;
            let sys = assemble(&m.nodes, &m.elements, &material(), own, &clamp).expect("assembly");
            let u = solve(&sys, &loads);
            let gauss: Vec<Vec<Stress>> =
                stress::gauss_stresses(&m.nodes, &m.elements, &u, &material(), own)
                    .expect("gauss")
                    .iter()
                    .map(|g| g.to_vec())
                    .collect();
            let other = ccx_difference(&gauss, &map, &ccx_stresses(&dat));
            println!("C3D8I (det J0 / det J) vs ccx C3D8I: {other:.3e}");
            assert!(other > 100.0 * CCX_TOL, "{other}");
        }
    }
    let m20 = to_hex20(&m.nodes, &m.elements, |a, b| nalgebra::center(&a, &b));
    let lines: Vec<String> = m20
        .elements
        .iter()
        .enumerate()
        .map(|(i, e)| {
            let ids: Vec<String> = e.iter().map(|n| (n + 1).to_string()).collect();
            format!(
                "{}, {},\n{}\n",
                i + 1,
                ids[..15].join(", "),
                ids[15..].join(", ")
            )
        })
        .collect();
    let rule = Integration::Reduced;
    let sys = assemble_hex20(
        &m20.nodes,
        &m20.elements,
        &material(),
        rule,
        &clamp_nodes(&m20.nodes),
    )
    .expect("assembly");
    let loads20 = tip_loads_hex20(&m20);
    let u = solve(&sys, &loads20);
    let gauss = stress::gauss_stresses_hex20(&m20.nodes, &m20.elements, &u, &material(), rule)
        .expect("gauss");
    let dat = ccx_run(&m20.nodes, &lines, "C3D20R", &loads20);
    let diff = ccx_difference(
        &gauss,
        &ccx_to_ours(&hex20_gauss_points(rule)),
        &ccx_stresses(&dat),
    );
    println!(
        "C3D20R vs ccx: max difference {:.3e} of the peak von Mises",
        diff
    );
    assert!(diff < CCX_TOL, "C3D20R: {diff}");
}
