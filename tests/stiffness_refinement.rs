//! Mesh refinement of the face-gear mesh stiffness (fenris-style reference test): k_m at
//! the pitch-point position and the mean over four positions of a mesh cycle, at three
//! mesh densities (element counts per tooth doubled in face width and height from the
//! coarsest), compared with the committed study `tests/reference/stiffness_refinement.json`
//! (fails on a drift above 1 %), and the convergence of the sequence (the change from
//! the middle to the finest density smaller than from the coarsest to the middle).
//!
//! Regenerate the reference with `FACEGEAR_WRITE_REFERENCE=1 cargo test --release --test
//! stiffness_refinement` after a deliberate change, and say why in the commit.

mod common_stiffness;

use common_stiffness::{contact_model, drive, exact_gaps, members, mesh_options};
use facegear::geometry::FaceGearDrive;
use facegear::mesh::MeshDensity;
use facegear::stiffness::{StiffnessOptions, mesh_stiffness_curve};
use facegear::tca::{TcaOptions, run_tca};
use serde_json::{Value, json};
use std::path::Path;

const REFERENCE: &str = "tests/reference/stiffness_refinement.json";

/// Densities of the study (width x height x thickness per tooth).
const DENSITIES: [(usize, usize, usize); 3] = [(6, 10, 2), (12, 20, 3), (24, 40, 4)];

/// k_m (N/mm) at the 4 positions k/4 of a mesh cycle for one density, 3 teeth.
fn km_at(d: &FaceGearDrive, density: (usize, usize, usize)) -> Vec<f64> {
    let o = mesh_options(
        3,
        MeshDensity {
            width: density.0,
            height: density.1,
            thickness: density.2,
        },
    );
    let (pinion, face) = members(d, &o);
    let tca = run_tca(d, &TcaOptions::default()).expect("tca");
    let mut model = contact_model(d, &o, &pinion, &face);
    let so = StiffnessOptions {
        positions: 4,
        contact: exact_gaps(d),
        fourier_order: 1,
    };
    let curve = mesh_stiffness_curve(&mut model, d, &tca, &so, &mut |_, _| {}).expect("curve");
    eprintln!(
        "{density:?}: {} equations, factor {:.2} s, solve {:.2} s, k_m {:?}",
        model.equations(),
        model.factor_seconds(),
        model.solve_seconds(),
        curve.km
    );
    curve.km
}

#[test]
fn face_gear_mesh_stiffness_converges_and_matches_the_committed_study() {
    let d = drive();
    let runs: Vec<Vec<f64>> = DENSITIES.iter().map(|&x| km_at(&d, x)).collect();
    let pitch: Vec<f64> = runs.iter().map(|r| r[0]).collect();
    let mean: Vec<f64> = runs
        .iter()
        .map(|r| r.iter().sum::<f64>() / r.len() as f64)
        .collect();
    let study = json!({
        "pair": d.pair.name,
        "teeth": 3,
        "element": "C3D8I (ccx formulation)",
        "gauss_points_per_edge": 2,
        "torque_nm": d.pair.operating.pinion_torque_nm,
        "densities": DENSITIES.iter().map(|x| format!("{}x{}x{}", x.0, x.1, x.2)).collect::<Vec<_>>(),
        "km_pitch_position_n_per_m": pitch.iter().map(|v| v * 1e3).collect::<Vec<_>>(),
        "km_mean_4_positions_n_per_m": mean.iter().map(|v| v * 1e3).collect::<Vec<_>>(),
    });
    if std::env::var_os("FACEGEAR_WRITE_REFERENCE").is_some() {
        std::fs::write(
            REFERENCE,
            serde_json::to_string_pretty(&study).unwrap() + "\n",
        )
        .expect("write reference");
    }
    eprintln!("study: {study}");
    // Convergence: successive changes shrink.
    for (what, v) in [("pitch position", &pitch), ("mean", &mean)] {
        let (d1, d2) = ((v[1] - v[0]).abs(), (v[2] - v[1]).abs());
        eprintln!(
            "{what}: changes {:.3} % then {:.3} %",
            d1 / v[1] * 100.0,
            d2 / v[2] * 100.0
        );
        assert!(d2 < d1, "{what}: k_m does not converge: {v:?}");
    }
    let reference: Value = serde_json::from_str(
        &std::fs::read_to_string(Path::new(REFERENCE)).expect("committed study"),
    )
    .expect("json");
    for key in ["km_pitch_position_n_per_m", "km_mean_4_positions_n_per_m"] {
        let now = study[key].as_array().unwrap();
        let then = reference[key].as_array().expect("key in the reference");
        assert_eq!(now.len(), then.len());
        for (a, b) in now.iter().zip(then) {
            let (a, b) = (a.as_f64().unwrap(), b.as_f64().unwrap());
            assert!(
                (a - b).abs() < 0.01 * b,
                "{key}: {a} drifted from the committed {b}"
            );
        }
    }
}
