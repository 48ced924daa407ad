//! The native contact against CalculiX on the same deck (3 teeth, position 0 of 20, the
//! faceted gaps, the deck's penalty law and ccx's C3D8I), both `#[ignore]`d (they run
//! ccx):
//! - `calculix_comparison_matches_the_committed_reference`: at 8x14x2 and 9x13x2 the
//!   native k_m, ccx's k_m (from ccx's loaded rotation and the native first-contact
//!   rotation $\theta_0$) and their difference against
//!   `tests/reference/stiffness_calculix.json`; it fails when any drifts by more than
//!   0.5 % (regenerate with `FACEGEAR_WRITE_REFERENCE=1 cargo test --release --test
//!   stiffness_calculix_study -- --ignored calculix_comparison`).
//! - `calculix_difference_study`: where the difference comes from, printed
//!   (`--nocapture`) and checked: deck variants (NLGEOM off, the linear law's tension at
//!   large clearance) move ccx's k_m by under 1 %; at 8x14x2 the native candidate points
//!   per pinion face (1, 2, 4 per edge) move the native k_m by more than the difference.
//! - `calculix_refinement_study` (by hand, 15 min; not in `.ci/run`): the refinement
//!   family 8x14x2, 12x21x3, 16x28x4 against `tests/reference/stiffness_calculix_refinement.json`;
//!   `refinement_reference_holds_its_native_values_and_findings` (every run, no ccx)
//!   recomputes its native values and checks its findings: the difference falls from
//!   -3.1 %/-4.3 % to -2.3 % at 16x28x4 and the Richardson limits of both (observed
//!   orders 5.4 native, 1.8 ccx) differ by +1.8 %.

mod common_stiffness;

use common_stiffness::{ccx_deck, ccx_like, contact_model_with, drive, members, mesh_options};
use facegear::io::ccx_dat::last_node_block;
use facegear::io::inp::write_deck;
use facegear::mesh::{Assembly, MeshDensity, MeshPosition};
use facegear::tca::{MeshPlacement, TcaOptions, run_tca};
use serde_json::{Value, json};
use std::process::Command;

const REFERENCE: &str = "tests/reference/stiffness_calculix.json";

/// The 3-tooth model at a density, placed at position 0 of 20.
struct Setup {
    d: facegear::geometry::FaceGearDrive,
    tca: facegear::tca::TcaResult,
    o: facegear::mesh::MeshOptions,
    pinion: facegear::mesh::MemberMesh,
    face: facegear::mesh::MemberMesh,
    position: MeshPosition,
    angles: (f64, f64),
    placement: MeshPlacement,
}

impl Setup {
    fn new(w: usize, h: usize, t: usize) -> Self {
        let d = drive();
        let tca = run_tca(&d, &TcaOptions::default()).expect("tca");
        let o = mesh_options(
            3,
            MeshDensity {
                width: w,
                height: h,
                thickness: t,
            },
        );
        let (pinion, face) = members(&d, &o);
        let position = MeshPosition { k: 0, of: 20 };
        let angles = facegear::mesh::assembly::mesh_angles(&d, &tca, position).expect("angles");
        let placement = MeshPlacement::new(&d, &tca.options.misalignment);
        Self {
            d,
            tca,
            o,
            pinion,
            face,
            position,
            angles,
            placement,
        }
    }

    /// The native solve with `ppe` x `ppe` points per pinion face.
    fn native(&self, ppe: usize) -> facegear::stiffness::LoadedPosition {
        let mut model = contact_model_with(&self.d, &self.o, &self.pinion, &self.face, ppe);
        model
            .solve_position(
                &self.placement,
                self.angles.0,
                self.angles.1,
                &ccx_like(&self.d),
                0,
            )
            .expect("solve")
    }
}

fn ccx_theta(dir: &std::path::Path, text: &str, p_rot: usize, sign: f64) -> f64 {
    std::fs::write(dir.join("gears.inp"), text).expect("deck");
    let out = Command::new("ccx")
        .arg("gears")
        .current_dir(dir)
        .env("OMP_NUM_THREADS", "2")
        .output()
        .expect("ccx");
    let log = String::from_utf8_lossy(&out.stdout);
    assert!(
        log.contains("Job finished"),
        "{}",
        &log[log.len().saturating_sub(2000)..]
    );
    let dat = std::fs::read_to_string(dir.join("gears.dat")).expect("dat");
    let u = last_node_block(&dat, "displacements", "ROTNODES");
    sign * u.iter().find(|(id, _)| *id == p_rot).expect("rot").1[2]
}

#[test]
#[ignore = "runs CalculiX (ccx); a study: prints its numbers and checks its findings"]
fn calculix_difference_study() {
    let dens: Vec<(usize, usize, usize)> = std::env::var("STUDY_DENSITIES")
        .ok()
        .map(|s| {
            s.split(',')
                .map(|t| {
                    let v: Vec<usize> = t.split('x').map(|x| x.parse().unwrap()).collect();
                    (v[0], v[1], v[2])
                })
                .collect()
        })
        .unwrap_or(vec![(8, 14, 2), (9, 13, 2)]);
    for (w, h, t) in dens {
        let su = Setup::new(w, h, t);
        let opts = ccx_like(&su.d);
        let natives: Vec<_> = [1, 2, 4].map(|ppe| (ppe, su.native(ppe))).into();
        let native = &natives[1].1;
        let km = |theta: f64| opts.torque / (native.lever * native.lever * (theta - native.theta0));
        for (ppe, n) in &natives {
            eprintln!(
                "{w}x{h}x{t} native ppe {ppe}: theta {:.6e} theta0 {:.6e} km {:.5e} N/mm, {} active of {}",
                n.theta,
                n.theta0,
                n.mesh_stiffness(opts.torque),
                n.solution.active(),
                n.points.len()
            );
        }
        let dir = tempfile::tempdir().expect("tmp");
        let deck = ccx_deck(&su.d);
        let a = Assembly::new(
            &su.d,
            &su.tca,
            su.position,
            su.pinion.clone(),
            su.face.clone(),
        )
        .expect("asm");
        let (_, model) = write_deck(&dir.path().join("gears.inp"), &a, &deck).expect("deck");
        let base = std::fs::read_to_string(dir.path().join("gears.inp")).expect("read");
        let p_rot = model.nodes.len() + 2;
        let sign = if a.side == facegear::geometry::curve::Side::MinusX {
            1.0
        } else {
            -1.0
        };
        let variants: Vec<(&str, String)> = vec![
            ("deck as written", base.clone()),
            (
                "no NLGEOM",
                base.replace("*STEP, NLGEOM, INC=200", "*STEP, INC=200"),
            ),
            (
                "tension 1e-6 MPa",
                base.replace(", 0.1, 0.001", ", 1e-6, 0.001"),
            ),
        ];
        let mut ks = Vec::new();
        for (name, text) in variants {
            let theta = ccx_theta(dir.path(), &text, p_rot, sign);
            let k = km(theta);
            eprintln!(
                "{w}x{h}x{t} ccx {name}: theta {theta:.6e} km {k:.5e} N/mm, native/ccx - 1 = {:+.4}",
                native.mesh_stiffness(opts.torque) / k - 1.0
            );
            ks.push(k);
        }
        // The findings: neither NLGEOM nor the law's tension explains the difference
        // (each moves ccx's k_m by under 1 %) ...
        for (k, name) in ks[1..].iter().zip(["no NLGEOM", "tension 1e-6 MPa"]) {
            assert!(
                (k / ks[0] - 1.0).abs() < 0.01,
                "{w}x{h}x{t} {name}: {k} vs {}",
                ks[0]
            );
        }
        // ... the native contact sampling does: at 8x14x2 k_m falls as the candidate
        // points per face edge rise (1, 2, 4), by more than the native-ccx difference.
        if (w, h, t) == (8, 14, 2) {
            let k: Vec<f64> = natives
                .iter()
                .map(|(_, n)| n.mesh_stiffness(opts.torque))
                .collect();
            let diff = (k[1] / ks[0] - 1.0).abs();
            assert!(k[0] > k[1] && k[1] > k[2], "{k:?}");
            assert!((k[0] - k[2]) / k[1] > diff, "spread {k:?} against {diff}");
        }
    }
}

/// Native and ccx k_m (N/mm) and rotations (rad) at one density, position 0.
fn native_and_ccx(w: usize, h: usize, t: usize) -> [f64; 4] {
    let su = Setup::new(w, h, t);
    let opts = ccx_like(&su.d);
    let native = su.native(2);
    let dir = tempfile::tempdir().expect("tmp");
    let ccx = facegear::stiffness::calculix::run_calculix(
        &su.d,
        &su.tca,
        &su.pinion,
        &su.face,
        su.position,
        &ccx_deck(&su.d),
        dir.path(),
        2,
    )
    .expect("ccx");
    let km_ccx = opts.torque / (native.lever * native.lever * (ccx.theta - native.theta0));
    [
        native.mesh_stiffness(opts.torque),
        km_ccx,
        native.theta,
        ccx.theta,
    ]
}

#[test]
#[ignore = "runs CalculiX (ccx)"]
fn calculix_comparison_matches_the_committed_reference() {
    let densities = [(8, 14, 2), (9, 13, 2)];
    let runs: Vec<[f64; 4]> = densities
        .iter()
        .map(|&(w, h, t)| native_and_ccx(w, h, t))
        .collect();
    let col = |k: usize| runs.iter().map(|r| r[k]).collect::<Vec<f64>>();
    let rel: Vec<f64> = runs.iter().map(|r| r[0] / r[1] - 1.0).collect();
    for (r, (w, h, t)) in runs.iter().zip(densities) {
        eprintln!(
            "{w}x{h}x{t}: native k_m {:.5e}, ccx {:.5e} N/mm ({:+.4}), theta native {:.6e}              ccx {:.6e} rad",
            r[0],
            r[1],
            r[0] / r[1] - 1.0,
            r[2],
            r[3]
        );
    }
    if std::env::var_os("FACEGEAR_WRITE_REFERENCE").is_some() {
        let study = json!({
            "pair": "face-gear-seed",
            "teeth": 3,
            "position": "0 of 20",
            "element": "C3D8I (ccx formulation)",
            "gaps": "faceted mesh (as the deck)",
            "penalty_slope": "10 E",
            "gauss_points_per_edge": 2,
            "densities": densities.iter().map(|(w, h, t)| format!("{w}x{h}x{t}")).collect::<Vec<_>>(),
            "native_km_n_per_mm": col(0),
            "ccx_km_n_per_mm": col(1),
            "native_theta_rad": col(2),
            "ccx_theta_rad": col(3),
            "km_native_over_ccx_minus_1": rel,
        });
        std::fs::write(
            REFERENCE,
            serde_json::to_string_pretty(&study).unwrap() + "\n",
        )
        .expect("write reference");
        return;
    }
    let reference: Value =
        serde_json::from_str(&std::fs::read_to_string(REFERENCE).expect("reference"))
            .expect("json");
    for (k, key) in [
        "native_km_n_per_mm",
        "ccx_km_n_per_mm",
        "native_theta_rad",
        "ccx_theta_rad",
    ]
    .iter()
    .enumerate()
    {
        let then = reference[key].as_array().expect("key");
        for (i, r) in runs.iter().enumerate() {
            let v = then[i].as_f64().expect("number");
            assert!(
                (r[k] - v).abs() < 5e-3 * v.abs(),
                "{key} at {:?}: {} now, {v} committed",
                densities[i],
                r[k]
            );
        }
    }
    // The difference itself stays where it was measured (within 0.5 points).
    let then = reference["km_native_over_ccx_minus_1"]
        .as_array()
        .expect("key");
    for (i, r) in rel.iter().enumerate() {
        let v = then[i].as_f64().expect("number");
        assert!(
            (r - v).abs() < 5e-3,
            "difference at {:?}: {r} now, {v} committed",
            densities[i]
        );
    }
}

/// $f(h) = f_0 + C h^p$ through three samples $(h_i, f_i)$, $h_1 > h_2 > h_3$ (ratios
/// need not be equal): $p$ by bisection on
/// $(f_1 - f_2)/(f_2 - f_3) = (h_1^p - h_2^p)/(h_2^p - h_3^p)$, then $C$ and $f_0$
/// (Richardson extrapolation with the observed order; Roache 1998, *Verification and
/// Validation in Computational Science and Engineering*, §5.4). `None` when the
/// samples do not converge monotonically.
fn richardson(h: [f64; 3], f: [f64; 3]) -> Option<(f64, f64)> {
    let (d12, d23) = (f[0] - f[1], f[1] - f[2]);
    if d12 == 0.0 || d23 == 0.0 || d12.signum() != d23.signum() {
        return None;
    }
    let target = d12 / d23;
    let ratio = |p: f64| (h[0].powf(p) - h[1].powf(p)) / (h[1].powf(p) - h[2].powf(p));
    let (mut lo, mut hi) = (0.05, 8.0);
    if (ratio(lo) - target).signum() == (ratio(hi) - target).signum() {
        return None;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if (ratio(mid) - target).signum() == (ratio(lo) - target).signum() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let p = 0.5 * (lo + hi);
    let c = d23 / (h[1].powf(p) - h[2].powf(p));
    Some((f[2] - c * h[2].powf(p), p))
}

#[test]
fn richardson_recovers_a_known_limit() {
    // f = 3 + 2 h^1.7 at unequal ratios.
    let h: [f64; 3] = [1.0 / 8.0, 1.0 / 12.0, 1.0 / 16.0];
    let f = h.map(|x| 3.0 + 2.0 * x.powf(1.7));
    let (f0, p) = richardson(h, f).expect("converges");
    assert!(
        (f0 - 3.0).abs() < 1e-9 && (p - 1.7).abs() < 1e-6,
        "{f0} {p}"
    );
    assert!(richardson(h, [1.0, 2.0, 1.5]).is_none());
}

const REFINEMENT: &str = "tests/reference/stiffness_calculix_refinement.json";

/// The refinement family of [`REFINEMENT`]: 8x14x2, 12x21x3, 16x28x4 (every direction
/// refined by 1.5, then 4/3).
const FAMILY: [(usize, usize, usize); 3] = [(8, 14, 2), (12, 21, 3), (16, 28, 4)];

fn reference_list(v: &Value, key: &str) -> [f64; 3] {
    let a = v[key].as_array().expect(key);
    [0, 1, 2].map(|i| a[i].as_f64().expect("number"))
}

/// Native and ccx k_m at the three densities of [`FAMILY`], both extrapolated by
/// [`richardson`]; with `FACEGEAR_WRITE_REFERENCE` the numbers are printed for
/// [`REFINEMENT`], otherwise checked against it (0.5 %). Excluded from `.ci/run` (15 min
/// of ccx); its native half is checked in every run by
/// `refinement_reference_holds_its_native_values_and_findings`.
#[test]
#[ignore = "runs CalculiX (ccx) on three densities, the finest for minutes"]
fn calculix_refinement_study() {
    let reference: Value =
        serde_json::from_str(&std::fs::read_to_string(REFINEMENT).expect("reference"))
            .expect("json");
    let (then_native, then_ccx) = (
        reference_list(&reference, "native_km_n_per_mm"),
        reference_list(&reference, "ccx_km_n_per_mm"),
    );
    for (i, &(w, h, t)) in FAMILY.iter().enumerate() {
        let t0 = std::time::Instant::now();
        let r = native_and_ccx(w, h, t);
        eprintln!(
            "{w}x{h}x{t}: native {:.6e} ccx {:.6e} N/mm ({:+.4}) in {:.0} s",
            r[0],
            r[1],
            r[0] / r[1] - 1.0,
            t0.elapsed().as_secs_f64()
        );
        if std::env::var_os("FACEGEAR_WRITE_REFERENCE").is_none() {
            assert!(
                (r[0] / then_native[i] - 1.0).abs() < 5e-3,
                "native at {w}x{h}x{t}"
            );
            assert!(
                (r[1] / then_ccx[i] - 1.0).abs() < 5e-3,
                "ccx at {w}x{h}x{t}"
            );
        }
    }
}

/// The committed refinement study: the native k_m at the two coarser densities
/// recomputed (no ccx) within 0.5 %, and its findings: the native and ccx sequences
/// both fall monotonically, their difference is smallest at the finest density, and
/// the Richardson limits of both lie within 2 % of each other (1.8 %: the 1 % the
/// issue asks for is not reached; the native's observed order, 5.4 against ccx's 1.8,
/// says its sequence is not yet asymptotic).
#[test]
fn refinement_reference_holds_its_native_values_and_findings() {
    let reference: Value =
        serde_json::from_str(&std::fs::read_to_string(REFINEMENT).expect("reference"))
            .expect("json");
    let native = reference_list(&reference, "native_km_n_per_mm");
    let ccx = reference_list(&reference, "ccx_km_n_per_mm");
    for (i, &(w, h, t)) in FAMILY.iter().take(2).enumerate() {
        let su = Setup::new(w, h, t);
        let km = su.native(2).mesh_stiffness(ccx_like(&su.d).torque);
        assert!(
            (km / native[i] - 1.0).abs() < 5e-3,
            "{w}x{h}x{t}: native {km} now, {} committed",
            native[i]
        );
    }
    let diff: Vec<f64> = (0..3).map(|i| native[i] / ccx[i] - 1.0).collect();
    assert!(native[0] > native[1] && native[1] > native[2]);
    assert!(ccx[0] > ccx[1] && ccx[1] > ccx[2]);
    assert!(
        diff[2].abs() < diff[0].abs() && diff[2].abs() < diff[1].abs(),
        "{diff:?}"
    );
    let h = FAMILY.map(|(w, _, _)| 1.0 / w as f64);
    let (n0, pn) = richardson(h, native).expect("native converges");
    let (c0, pc) = richardson(h, ccx).expect("ccx converges");
    eprintln!(
        "Richardson: native {n0:.5e} (order {pn:.2}), ccx {c0:.5e} (order {pc:.2}), {:+.4}",
        n0 / c0 - 1.0
    );
    assert!((n0 / c0 - 1.0).abs() < 0.02, "{n0} vs {c0}");
}
