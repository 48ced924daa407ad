//! Loaded contact and mesh stiffness of the face-gear drive by influence coefficients
//! (`facegear::stiffness`): torque balance and complementarity, the same position
//! against CalculiX's full contact solve of the same deck (within 3 %), the stiffness
//! curve over a mesh cycle.

mod common_stiffness;

use common_stiffness::{ccx_like, contact_model, drive, exact_gaps, members, mesh_options};
use facegear::geometry::FaceGearDrive;
use facegear::io::inp::DeckOptions;
use facegear::mesh::{MeshDensity, MeshOptions, MeshPosition};
use facegear::stiffness::calculix::run_calculix;
use facegear::stiffness::{StiffnessOptions, mesh_stiffness_curve};
use facegear::tca::{MeshPlacement, TcaOptions, run_tca};
use std::time::Instant;

fn coarse_model_parts(
    teeth: usize,
) -> (
    FaceGearDrive,
    MeshOptions,
    facegear::mesh::MemberMesh,
    facegear::mesh::MemberMesh,
) {
    let d = drive();
    let o = mesh_options(
        teeth,
        MeshDensity {
            width: 8,
            height: 14,
            thickness: 2,
        },
    );
    let (pinion, face) = members(&d, &o);
    (d, o, pinion, face)
}

#[test]
#[ignore = "runs CalculiX (ccx)"]
fn influence_coefficients_match_calculix_on_the_same_deck() {
    let (d, o, pinion, face) = coarse_model_parts(3);
    let tca = run_tca(&d, &TcaOptions::default()).expect("tca");
    let t = Instant::now();
    let mut model = contact_model(&d, &o, &pinion, &face);
    let position = MeshPosition { k: 0, of: 20 };
    let (phi1, phi2) = facegear::mesh::assembly::mesh_angles(&d, &tca, position).expect("angles");
    let placement = MeshPlacement::new(&d, &tca.options.misalignment);
    let opts = ccx_like(&d);
    let native = model
        .solve_position(&placement, phi1, phi2, &opts, 0)
        .expect("solve");
    let native_s = t.elapsed().as_secs_f64();
    let dir = tempfile::tempdir().expect("tmp");
    let mut deck = DeckOptions::new(
        d.pair.material.youngs_modulus_mpa,
        d.pair.material.poisson_ratio,
        opts.torque,
    );
    deck.penalty = 10.0 * d.pair.material.youngs_modulus_mpa;
    let ccx = run_calculix(&d, &tca, &pinion, &face, position, &deck, dir.path(), 2).expect("ccx");
    let km_native = native.mesh_stiffness(opts.torque);
    let km_ccx = opts.torque / (native.lever * native.lever * (ccx.theta - native.theta0));
    eprintln!(
        "native: theta {:.6e} theta0 {:.3e} rad, {} candidates, {} active, pairs {:?}, \
         lever {:.4} mm, max p {:.0} MPa, km {:.4e} N/mm, {native_s:.2} s",
        native.theta,
        native.theta0,
        native.points.len(),
        native.solution.active(),
        native.pairs,
        native.lever,
        native.max_pressure,
        km_native
    );
    eprintln!(
        "ccx: theta {:.6e} rad, km {:.4e} N/mm, {:.2} s ({} nodes)",
        ccx.theta, km_ccx, ccx.seconds, ccx.nodes
    );
    // The loaded relative rotation from the same assembled position: within 3 %.
    let rel = (native.theta - ccx.theta).abs() / ccx.theta;
    assert!(
        rel < 0.03,
        "rotation native {} vs ccx {}: {rel}",
        native.theta,
        ccx.theta
    );
    // k_m subtracts the rigid first-contact rotation of the faceted geometry (the same
    // theta0 for both), which magnifies the difference on this coarse mesh.
    let rel_km = (km_native - km_ccx).abs() / km_ccx;
    eprintln!("relative difference: rotation {rel:.4}, k_m {rel_km:.4}");
    assert!(
        rel_km < 0.05,
        "k_m native {km_native} vs ccx {km_ccx}: {rel_km}"
    );
}

/// Over a mesh cycle: the moment of the contact forces is the torque at every position,
/// forces and gaps are complementary, the lever is the pinion base radius (involute
/// normals) within 1 %, and the load passes from one tooth pair to the next.
#[test]
fn stiffness_curve_balances_the_torque_and_hands_the_load_over() {
    let (d, o, pinion, face) = coarse_model_parts(5);
    let tca = run_tca(&d, &TcaOptions::default()).expect("tca");
    let mut model = contact_model(&d, &o, &pinion, &face);
    let opts = exact_gaps(&d);
    let so = StiffnessOptions {
        positions: 20,
        contact: opts,
        fourier_order: 4,
    };
    let mut calls = 0;
    let curve =
        mesh_stiffness_curve(&mut model, &d, &tca, &so, &mut |_, _| calls += 1).expect("curve");
    assert_eq!(calls, 20);
    let rb1 = d.pinion.base_radius;
    for (k, p) in curve.positions.iter().enumerate() {
        let moment: f64 = p
            .points
            .iter()
            .zip(&p.solution.forces)
            .map(|(pt, f)| pt.lever * f)
            .sum();
        assert!(
            (moment - opts.torque).abs() < 1e-8 * opts.torque,
            "position {k}: moment {moment}"
        );
        for (f, g) in p.solution.forces.iter().zip(&p.solution.gaps) {
            assert!(
                *f >= 0.0 && *g > -1e-9 && (f * g).abs() < 1e-7,
                "position {k}: F {f} g {g}"
            );
        }
        // r_b1 exactly where the pinion's involute touches; a point on the pinion's tip
        // edge pushes along the face gear's normal, which leans out of the transverse
        // plane.
        assert!(
            (p.lever - rb1).abs() < 1e-2 * rb1,
            "position {k}: lever {} vs r_b1 {rb1}",
            p.lever
        );
        let share: f64 = p.pairs.iter().map(|q| q.force).sum();
        assert!((share - p.total_force).abs() < 1e-9 * p.total_force);
    }
    let facegear::math::SeriesStats {
        mean,
        min: lo,
        max: hi,
    } = curve.stats();
    eprintln!(
        "k_m over the cycle: mean {mean:.4e}, min {lo:.4e}, max {hi:.4e} N/mm; fit k0 {:.4e}, rms rel {:.3e}; \
         solve {:.2} s, factor {:.2} s",
        curve.fit.mean,
        curve.fit.residual_rms_rel,
        model.solve_seconds(),
        model.factor_seconds()
    );
    for (k, p) in curve.positions.iter().enumerate() {
        eprintln!(
            "  {k:2}: k_m {:.4e} N/mm, {} points, {} active, pairs {:?}",
            curve.km[k],
            p.points.len(),
            p.solution.active(),
            p.pairs
                .iter()
                .map(|q| (
                    q.pinion_flank,
                    (q.force / p.total_force * 1e3).round() / 1e3
                ))
                .collect::<Vec<_>>()
        );
    }
    assert!((curve.fit.mean - mean).abs() < 1e-9 * mean);
    // The load moves from the pair behind (flank -1) to the pair ahead (flank +1) over
    // the cycle: the observed pair 0 carries most of it at the pitch-point position.
    let share0 = |p: &facegear::stiffness::LoadedPosition| {
        p.pairs
            .iter()
            .filter(|q| q.pinion_flank == 0)
            .map(|q| q.force)
            .sum::<f64>()
            / p.total_force
    };
    assert!(share0(&curve.positions[0]) > 0.5);
}

/// The coupled full model with penalty springs at the loaded points, the pinion held at
/// the influence-coefficient rotation, carries the same forces and so the torque. The
/// influence coefficients take each node's own normal, the coupled model the contact
/// normal: on this coarse mesh that moves the forces by up to 0.6 % of the total and
/// the moment by 0.1 %.
#[test]
fn coupled_penalty_model_reproduces_the_influence_coefficient_solution() {
    let (d, o, pinion, face) = coarse_model_parts(3);
    let tca = run_tca(&d, &TcaOptions::default()).expect("tca");
    let mut model = contact_model(&d, &o, &pinion, &face);
    let opts = exact_gaps(&d);
    let placement = MeshPlacement::new(&d, &tca.options.misalignment);
    for k in [0, 7] {
        let (phi1, phi2) =
            facegear::mesh::assembly::mesh_angles(&d, &tca, MeshPosition { k, of: 20 })
                .expect("angles");
        let ic = model
            .solve_position(&placement, phi1, phi2, &opts, k)
            .expect("solve");
        let check = facegear::stiffness::penalty::penalty_cross_check(
            &mut model, &placement, &ic, opts.local, opts.gaps,
        )
        .expect("penalty");
        let ic_forces: Vec<f64> = ic
            .solution
            .forces
            .iter()
            .copied()
            .filter(|f| *f > 0.0)
            .collect();
        let worst = ic_forces
            .iter()
            .zip(&check.forces)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max)
            / ic.total_force;
        eprintln!(
            "position {k}: {} loaded points, coupled model {} equations, moment {:.6} of {:.6} N mm, \
             largest force difference {worst:.2e} of the total",
            ic_forces.len(),
            check.equations,
            check.moment,
            opts.torque
        );
        assert!((check.moment - opts.torque).abs() < 1e-3 * opts.torque);
        assert!(worst < 1e-2, "forces differ by {worst} of the total");
    }
}
