//! Issue 30 item 4: the worn state at 15e7 cycles (default pair, loaded wear life)
//! against its discretisation: the wear grid (41, 81, 161 nodes a side), the LTCA's
//! contact grid (31x41, 45x61, 45x81), the stage threshold (2, 1, 0.5 um) and the FE
//! density (12x21x3, 16x28x4). Quantities: worn k_m mean and relative amplitude, the
//! largest jump of k_m between neighbouring positions, the interior peak pressure
//! (farther than half a Hertz semi-axis from the flank edges), the peak with the edges,
//! the largest wear of both members and the pinion's wear at its pitch circle.
//!
//! The study (`worn_state_convergence_study`, ignored: about five minutes on two
//! cores) writes `tests/reference/worn_state_convergence.json`. The normal test reruns
//! the base case, checks that it equals the committed one (the JSON is this code's),
//! and checks the study's findings, change at the finest step of each sequence:
//!
//! | quantity | stage threshold 1 -> 0.5 um | FE density 12x21x3 -> 16x28x4 | LTCA grid 45x61 -> 45x81 | wear grid 81 -> 161 |
//! |---|---|---|---|---|
//! | k_m mean | 0.05 % | 1.6 % | 0.03 % | **2.8 %** |
//! | k_m amplitude | 0.00 % | 0.04 % | **4.7 %** | **4.8 %** |
//! | interior peak | 0.01 % | 0.2 % | 0.4 % | **6.9 %** |
//! | pinion max wear | 0.1 % | **7.2 %** | **4.4 %** | **3.4 %** |
//! | face-gear max wear | 0.5 % | **12 %** | 0.6 % | **13 %** |
//! | pinion wear at pitch | 0.01 % | 0.3 % | **6.7 %** | **5.2 %** |
//!
//! The worn state converges with the stage threshold, and k_m and the interior peak
//! pressure with the FE density and the LTCA grid, but not the wear (bold: over 2 %).
//! The reason is the flanks' edges: unrelieved flanks carry load at the pinion's tip
//! and form limit and the face gear's top land (`tests/ltca_edges.rs`), where the
//! pressure is singular and so is Archard's wear rate, k p |v|. The deepest wear (20 um
//! on the pinion at 15e7 cycles, against 0.85 um at its pitch circle) sits in the edge
//! cells and deepens or shifts as the grids resolve them; the edge peak itself grows
//! with the LTCA grid (3915, 5842, 6518 MPa) while the interior peak settles (1150,
//! 1506, 1512 MPa). The wear depth between the grid nodes is shape-preserving
//! (`wear::pchip`); with the natural cubic spline it replaced, whose ripples beside the
//! steep worn edges reached the interior, the interior peak grew with the LTCA grid too
//! (1240, 2701, 3032 MPa). A converged worn state needs flanks that do not bear on
//! their edges: tip relief and crowning. Nor is the worn k_m(t) smooth: its largest
//! jump between neighbouring positions is 17 to 23 % of the mean in every case, between
//! positions 6 and 7 in 8 of the 11 cases (there, in the base case, the entering pair
//! moves from the face gear's top land onto the pinion's form limit, `ltca_pairs.csv`
//! of `facegear ltca --worn-cycles 15e7`), elsewhere (8-9, 11-12) on the finer LTCA and
//! wear grids: the jumps come with the edge contact, and where they fall depends on how
//! the grids resolve the worn edges.
//!
//! The normal test asserts both columns of the table: the converged entries under 2 %,
//! the bold ones over 2 % (so this account must change when the model does).

use facegear::analysis::{WearLifeOptions, wear_life};
use facegear::geometry::FaceGearDrive;
use facegear::math::SeriesStats;
use facegear::mesh::MeshDensity;
use serde_json::{Value, json};
use std::path::PathBuf;

const CYCLES: f64 = 15e7;

fn reference_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/reference/worn_state_convergence.json")
}

/// One discretisation: wear grid nodes a side, LTCA grid, stage threshold (mm), FE
/// density.
#[derive(Clone, Copy)]
struct Case {
    wear_grid: usize,
    ltca_grid: (usize, usize),
    threshold: f64,
    density: (usize, usize, usize),
}

const BASE: Case = Case {
    wear_grid: 41,
    ltca_grid: (31, 41),
    threshold: 2e-3,
    density: (12, 21, 3),
};

/// The figures of the worn state.
fn run(drive: &FaceGearDrive, c: Case) -> Value {
    let mut o = WearLifeOptions::at_cycles(vec![CYCLES]);
    o.wear.grid = (c.wear_grid, c.wear_grid);
    o.wear.stage_threshold = c.threshold;
    o.loaded.ltca.grid = c.ltca_grid;
    o.loaded.mesh.density = MeshDensity {
        width: c.density.0,
        height: c.density.1,
        thickness: c.density.2,
    };
    let clock = std::time::Instant::now();
    let life = wear_life(drive, &o, &mut |_, _| {}).unwrap();
    let seconds = clock.elapsed().as_secs_f64();
    let snap = &life.snapshots[0];
    let report = snap.report.as_ref().unwrap();
    let km = &report.mesh_stiffness;
    let stats = SeriesStats::of(km);
    let jump = km
        .iter()
        .zip(km.iter().cycle().skip(1))
        .map(|(a, b)| (b - a).abs())
        .fold(0.0, f64::max)
        / stats.mean;
    // The pinion's wear at the new path's point nearest its pitch circle.
    let rp = drive.pinion.pitch_radius;
    let pitch = life
        .new_tca
        .positions
        .iter()
        .min_by(|a, b| {
            let d = |p: &facegear::tca::path::TcaPosition| {
                (p.state.point_s1.x.hypot(p.state.point_s1.y) - rp).abs()
            };
            d(a).total_cmp(&d(b))
        })
        .map(|p| {
            let x = &p.state.solution.params;
            snap.map.pinion.eval(x[0], x[1]).v
        })
        .unwrap();
    json!({
        "wear_grid": c.wear_grid,
        "ltca_grid": [c.ltca_grid.0, c.ltca_grid.1],
        "stage_threshold_um": c.threshold * 1e3,
        "density": [c.density.0, c.density.1, c.density.2],
        "stages": life.stages,
        "seconds": seconds,
        "km_mean_n_per_mm": stats.mean,
        "km_amplitude_rel": stats.relative_peak_to_peak(),
        "km_largest_jump_rel": jump,
        "km_n_per_mm": km,
        "interior_max_pressure_mpa": report.max_interior_pressure,
        "max_pressure_with_edges_mpa": report.max_pressure,
        "pinion_wear_max_um": snap.map.pinion.max_depth() * 1e3,
        "face_gear_wear_max_um": snap.map.face_gear.max_depth() * 1e3,
        "pinion_wear_at_pitch_um": pitch * 1e3,
    })
}

/// The sequences of the study: each refines one parameter from the base case.
fn sequences() -> Vec<(&'static str, Vec<Case>)> {
    let with = |f: &dyn Fn(&mut Case)| {
        let mut c = BASE;
        f(&mut c);
        c
    };
    vec![
        (
            "wear_grid",
            vec![
                BASE,
                with(&|c| c.wear_grid = 81),
                with(&|c| c.wear_grid = 161),
            ],
        ),
        (
            "ltca_grid",
            vec![
                BASE,
                with(&|c| c.ltca_grid = (45, 61)),
                with(&|c| c.ltca_grid = (45, 81)),
            ],
        ),
        (
            "stage_threshold",
            vec![
                BASE,
                with(&|c| c.threshold = 1e-3),
                with(&|c| c.threshold = 5e-4),
            ],
        ),
        ("fe_density", vec![BASE, with(&|c| c.density = (16, 28, 4))]),
    ]
}

/// The quantities of the study.
const QUANTITIES: [&str; 6] = [
    "km_mean_n_per_mm",
    "km_amplitude_rel",
    "interior_max_pressure_mpa",
    "pinion_wear_max_um",
    "face_gear_wear_max_um",
    "pinion_wear_at_pitch_um",
];

/// Per sequence, which quantities change by less than 2 % at the finest step (the
/// table of the module doc), in the order of [`QUANTITIES`].
const CONVERGED: [(&str, [bool; 6]); 4] = [
    ("stage_threshold", [true, true, true, true, true, true]),
    ("fe_density", [true, true, true, false, false, true]),
    ("ltca_grid", [true, false, true, false, true, false]),
    ("wear_grid", [false, false, false, false, false, false]),
];

fn drive() -> FaceGearDrive {
    facegear::samples::face_gear_drive()
}

#[test]
#[ignore = "about five minutes: writes tests/reference/worn_state_convergence.json"]
fn worn_state_convergence_study() {
    let drive = drive();
    let mut out = serde_json::Map::new();
    for (name, cases) in sequences() {
        let runs: Vec<Value> = cases
            .iter()
            .map(|c| {
                let r = run(&drive, *c);
                eprintln!("{name}: {r}");
                r
            })
            .collect();
        out.insert(name.to_string(), Value::Array(runs));
    }
    let text = serde_json::to_string_pretty(&Value::Object(out)).unwrap();
    std::fs::write(reference_path(), text + "\n").unwrap();
}

/// The change of `key` from the next-to-last to the last case of a sequence, relative.
fn last_change(runs: &[Value], key: &str) -> f64 {
    let v = |r: &Value| r[key].as_f64().unwrap();
    let (a, b) = (v(&runs[runs.len() - 2]), v(&runs[runs.len() - 1]));
    (b - a).abs() / b.abs()
}

#[test]
fn the_worn_state_converges_where_the_study_says() {
    let study: Value =
        serde_json::from_str(&std::fs::read_to_string(reference_path()).unwrap()).unwrap();
    // The committed study is this code's: the base case again, to 1e-6.
    let base = run(&drive(), BASE);
    for key in QUANTITIES {
        let (a, b) = (
            base[key].as_f64().unwrap(),
            study["wear_grid"][0][key].as_f64().unwrap(),
        );
        assert!(
            (a - b).abs() <= 1e-6 * b.abs(),
            "{key}: {a} vs committed {b}"
        );
    }
    for (name, converged) in CONVERGED {
        let runs = study[name].as_array().unwrap();
        for (key, ok) in QUANTITIES.iter().zip(converged) {
            let change = last_change(runs, key);
            eprintln!(
                "{name}: {key} changes by {:.2} % at the finest step",
                100.0 * change
            );
            assert_eq!(change < 0.02, ok, "{name}: {key} changes by {change}");
        }
    }
    // The worn k_m's largest jump between neighbouring positions: 17 to 23 % of the
    // mean in every case (the edge contact; see the module doc).
    for (name, _) in CONVERGED {
        for r in study[name].as_array().unwrap() {
            let jump = r["km_largest_jump_rel"].as_f64().unwrap();
            assert!((0.15..0.25).contains(&jump), "{name}: jump {jump}");
        }
    }
    // The edge peak is no result: it grows with the contact grid.
    let runs = study["ltca_grid"].as_array().unwrap();
    let edge = |i: usize| runs[i]["max_pressure_with_edges_mpa"].as_f64().unwrap();
    assert!(edge(2) > 1.2 * edge(0), "{} -> {}", edge(0), edge(2));
}
