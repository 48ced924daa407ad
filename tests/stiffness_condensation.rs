//! The condensation of the bodies onto their flank nodes (`fe::condensation`: forward
//! substitutions over the elimination-tree reach, $C = W^\top W$) against the reference
//! method, full forward and back substitutions per column (`fe::compliance`), solved in
//! the same run: the compliance blocks agree to round-off and the k_m curve within
//! 0.1 % at every position, on a coarse and a mid density; the condensed curve is the
//! same bits for 1 and 2 threads.

mod common_stiffness;

use common_stiffness::{contact_model, drive, exact_gaps, members, mesh_options};
use facegear::fe::compliance::compliance_block;
use facegear::fe::condensation::FlankCondenser;
use facegear::fe::member_model::MemberModel;
use facegear::fe::samples::BoxMesh;
use facegear::fe::{ElementKind, IsotropicElastic};
use facegear::mesh::MeshDensity;
use facegear::stiffness::{
    ComplianceMethod, FactorRetention, Member, StiffnessCurve, StiffnessOptions,
    mesh_stiffness_curve,
};
use facegear::tca::{TcaOptions, run_tca};
use nalgebra::Vector3;
use std::time::Instant;

fn density(width: usize, height: usize, thickness: usize) -> MeshDensity {
    MeshDensity {
        width,
        height,
        thickness,
    }
}

fn curve(
    teeth: usize,
    dens: MeshDensity,
    positions: usize,
    method: ComplianceMethod,
) -> (StiffnessCurve, f64) {
    let d = drive();
    let o = mesh_options(teeth, dens);
    let (pinion, face) = members(&d, &o);
    let tca = run_tca(&d, &TcaOptions::default()).expect("tca");
    let mut model = contact_model(&d, &o, &pinion, &face);
    model.set_compliance_method(method);
    let so = StiffnessOptions {
        positions,
        contact: exact_gaps(&d),
        fourier_order: 1,
    };
    let c = mesh_stiffness_curve(&mut model, &d, &tca, &so, &mut |_, _| {}).expect("curve");
    eprintln!(
        "{method:?} {teeth} teeth {}x{}x{}: factor {:.2} s, compliance {:.2} s, nodes {:?}, \
         condensed values {}, nnz(L) {}",
        dens.width,
        dens.height,
        dens.thickness,
        model.factor_seconds(),
        model.solve_seconds(),
        model.compliance_nodes(),
        model.condensed_values(),
        model.nnz_l()
    );
    (c, model.solve_seconds())
}

fn assert_curves_agree(teeth: usize, dens: MeshDensity, positions: usize) {
    let (reference, t_ref) = curve(teeth, dens, positions, ComplianceMethod::Substitution);
    let (condensed, t_new) = curve(teeth, dens, positions, ComplianceMethod::Condensation);
    for (k, (a, b)) in reference.km.iter().zip(&condensed.km).enumerate() {
        let rel = (a - b).abs() / a;
        assert!(
            rel < 1e-3,
            "position {k}: k_m {a} (substitution) vs {b} (condensation)"
        );
    }
    eprintln!("compliance seconds: substitution {t_ref:.2}, condensation {t_new:.2}");
}

#[test]
fn condensed_curve_matches_the_substitutions_on_a_coarse_mesh() {
    assert_curves_agree(3, density(8, 14, 2), 4);
}

#[test]
fn condensed_curve_matches_the_substitutions_on_a_mid_mesh() {
    assert_curves_agree(3, density(21, 33, 3), 3);
}

/// A clamped bar (the supernodal factor of a 3-D mesh): every entry of the condensed
/// compliance equals the full substitution's to round-off, columns added in two steps.
#[test]
fn condensed_block_equals_the_full_substitution_on_a_bar() {
    let (nx, ny, nz) = (24, 6, 6);
    let bar = BoxMesh::new([48.0, 6.0, 9.0], [nx, ny, nz]);
    let idx = |i, j, k| bar.id(i, j, k);
    let fixed: Vec<usize> = (0..=nz)
        .flat_map(|k| (0..=ny).map(move |j| idx(0, j, k)))
        .collect();
    let mat = IsotropicElastic::new(206_000.0, 0.3).expect("material");
    let model = MemberModel::new(
        bar.nodes.clone(),
        bar.elements.clone(),
        &mat,
        ElementKind::C3D8I,
        &fixed,
    )
    .expect("model");
    // Top-face nodes (and one fixed node: a zero row and column).
    let flank: Vec<usize> = (0..=nx)
        .flat_map(|i| (0..=ny).map(move |j| idx(i, j, nz)))
        .collect();
    let dirs: Vec<Vector3<f64>> = flank
        .iter()
        .map(|&n| Vector3::new(0.1 * (n % 5) as f64, 0.2, -1.0).normalize())
        .collect();
    let reference = compliance_block(&model, (&flank, &dirs), (&flank, &dirs)).expect("reference");
    let mut cond = FlankCondenser::new(&model);
    let half = flank.len() / 2;
    let first = cond
        .add(&model, &flank[..half], &dirs[..half])
        .expect("first");
    let second = cond
        .add(&model, &flank[half..], &dirs[half..])
        .expect("second");
    assert_eq!(cond.columns(), flank.len());
    let scale = reference.amax();
    for i in 0..flank.len() {
        for j in 0..flank.len() {
            let got = if j < half {
                if i < half {
                    first[(i, j)]
                } else {
                    second[(j, i - half)]
                }
            } else {
                second[(i, j - half)]
            };
            assert!(
                (got - reference[(i, j)]).abs() < 1e-10 * scale,
                "C[{i},{j}] condensed {got} vs substituted {}",
                reference[(i, j)]
            );
        }
    }
    // The fixed corner node: zero compliance.
    let corner = [idx(0, 0, nz)];
    let z = cond.add(&model, &corner, &[Vector3::z()]).expect("corner");
    assert!(z.iter().all(|v| *v == 0.0));
}

/// The same bits for 1 and 2 threads (each pool built on purpose).
#[test]
fn condensed_curve_is_the_same_for_one_and_two_threads() {
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("pool");
        pool.install(|| curve(3, density(8, 14, 2), 3, ComplianceMethod::Condensation).0)
    };
    let t = Instant::now();
    let (one, two) = (run(1), run(2));
    assert_eq!(one.km, two.km);
    assert!(one.positions == two.positions, "contact forces differ");
    eprintln!("threads check {:.1} s", t.elapsed().as_secs_f64());
}

/// The curve of a model whose factors are released after the condensation against
/// the one that keeps them, on the same meshes in the same run: equal to round-off at
/// every position. With a cut-off small enough that positions double it (candidate
/// nodes outside the condensed set), the released members are factored again and
/// condensed over all their nodes, and the curve still agrees.
#[test]
fn released_factors_give_the_curve_of_kept_ones() {
    let d = drive();
    let o = mesh_options(3, density(8, 14, 2));
    let (pinion, face) = members(&d, &o);
    let tca = run_tca(&d, &TcaOptions::default()).expect("tca");
    for cutoff in [0.02, 0.0015] {
        let run = |retention: FactorRetention| {
            let mut model = contact_model(&d, &o, &pinion, &face);
            model.set_compliance_method(ComplianceMethod::Condensation);
            model.set_factor_retention(retention);
            let mut contact = exact_gaps(&d);
            contact.cutoff = cutoff;
            let so = StiffnessOptions {
                positions: 6,
                contact,
                fourier_order: 1,
            };
            let c = mesh_stiffness_curve(&mut model, &d, &tca, &so, &mut |_, _| {}).expect("curve");
            let doubled = c.positions.iter().filter(|p| p.cutoff > cutoff).count();
            (
                c.km,
                model.factorizations(),
                doubled,
                model.held_model(Member::Pinion).is_some(),
            )
        };
        let (kept, kept_f, kept_doubled, kept_held) = run(FactorRetention::Keep);
        let (released, released_f, doubled, released_held) = run(FactorRetention::Release);
        eprintln!(
            "cutoff {cutoff}: factorizations kept {kept_f:?} released {released_f:?}, \
             {doubled} positions doubled the cut-off"
        );
        assert_eq!(kept_f, (1, 1));
        assert!(kept_held && !released_held);
        assert_eq!(kept_doubled, doubled);
        if cutoff < 0.01 {
            assert!(doubled > 0, "the small cut-off was never doubled");
            assert!(
                released_f.0 + released_f.1 > 2,
                "no member was factored again"
            );
        } else {
            assert_eq!(released_f, (1, 1));
        }
        for (k, (a, b)) in kept.iter().zip(&released).enumerate() {
            assert!(
                (a - b).abs() <= 1e-10 * a,
                "position {k}: kept {a} released {b}"
            );
        }
    }
}
