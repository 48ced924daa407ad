//! The `facegear` binary end to end: the files `run` and `geometry` write, and the
//! failures that must leave no output behind.

mod common;
use common::facegear;
use facegear::io::stl::{is_closed_manifold, signed_volume};
use nalgebra::Point3;
use std::path::Path;

fn read_stl(path: &Path) -> Vec<[Point3<f64>; 3]> {
    let mut f = std::fs::File::open(path).unwrap();
    let mesh = stl_io::read_stl(&mut f).unwrap();
    mesh.faces
        .iter()
        .map(|face| {
            face.vertices.map(|i| {
                let v = mesh.vertices[i];
                Point3::new(f64::from(v[0]), f64::from(v[1]), f64::from(v[2]))
            })
        })
        .collect()
}

#[test]
fn run_on_the_default_pair_writes_every_output() {
    let dir = tempfile::tempdir().unwrap();
    let root = dir.path().join("run");
    let o = facegear(&["run", "--out", root.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let out = root.join("geometry");

    // The merged summary carries every stage's keys.
    let merged: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(root.join("summary.json")).unwrap()).unwrap();
    for key in [
        "l1_mm",
        "l2_mm",
        "te_max_abs_arcsec",
        "hertz_pmax_mpa",
        "edge_contact",
        "km_mean_n_per_m",
        "worn_km_mean_n_per_m",
        "fourier_k0_n_per_m",
    ] {
        assert!(merged.get(key).is_some(), "merged summary lacks {key}");
    }
    assert!(root.join("stiffness").join("stiffness.csv").exists());
    assert!(root.join("tca").join("tca.csv").exists());
    assert!(root.join("wear").join("wear.csv").exists());
    assert!(root.join("mesh").join("mesh.inp").exists());
    assert!(root.join("dynamics").join("dynamics_spectrum.csv").exists());

    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let num = |k: &str| {
        summary[k]
            .as_f64()
            .unwrap_or_else(|| panic!("summary key {k}"))
    };
    // Litvin's limits scale with the module (3 here): L1 u_s = 3 * 72.9 (real shaper
    // with its tip round, slightly inside the sharp-tip 72.914), L2 = 3 * 89.658.
    assert!((num("l2_mm") / 3.0 - 89.658).abs() < 0.2e-2 * 89.658);
    assert!(num("l1_shaper_axial_mm") / 3.0 < 72.914);
    assert!((num("l1_shaper_axial_mm") / 3.0 - 72.914).abs() < 0.2e-2 * 72.914);
    assert_eq!(num("r_p2_mm"), 240.0);
    assert_eq!(num("inner_radius_mm"), 222.0);
    assert_eq!(num("outer_radius_mm"), 266.0);
    assert!(num("max_meshing_residual") < 1e-10);

    for (file, frame_radius) in [("face_gear_flank.csv", 240.0), ("pinion_flank.csv", 37.5)] {
        let text = std::fs::read_to_string(out.join(file)).unwrap();
        let mut lines = text.lines();
        assert_eq!(lines.next(), Some("x_mm,y_mm,z_mm,nx,ny,nz,region"));
        let mut regions = std::collections::BTreeSet::new();
        let mut count = 0;
        for line in lines {
            let cols: Vec<&str> = line.split(',').collect();
            assert_eq!(cols.len(), 7, "{line}");
            let v: Vec<f64> = cols[..6].iter().map(|c| c.parse().unwrap()).collect();
            let n = (v[3] * v[3] + v[4] * v[4] + v[5] * v[5]).sqrt();
            assert!((n - 1.0).abs() < 1e-12, "normal not unit in {file}: {line}");
            // Points lie at the scale of their member.
            let r = v[0].hypot(v[1]);
            assert!(
                r > 0.8 * frame_radius && r < 1.2 * frame_radius,
                "{file}: {line}"
            );
            regions.insert(cols[6].to_string());
            count += 1;
        }
        assert!(count > 1000, "{file}: {count} rows");
        assert_eq!(regions.into_iter().collect::<Vec<_>>(), ["fillet", "flank"]);
    }

    for (file, min_volume) in [
        ("face_gear_tooth.stl", 44.0 * 10.0),
        ("pinion_tooth.stl", 50.0 * 10.0),
    ] {
        let tris = read_stl(&out.join(file));
        assert!(is_closed_manifold(&tris, 1e-4), "{file} is not closed");
        // Tooth on its rim: more than face width x (tooth + rim area ~ 10 mm^2 at m = 3).
        let v = signed_volume(&tris);
        assert!(v > min_volume, "{file}: volume {v}");
    }
    let png = std::fs::read(out.join("face_gear_sections.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
}

#[test]
fn geometry_reads_a_pair_file() {
    let dir = tempfile::tempdir().unwrap();
    let pair = dir.path().join("pair.toml");
    let text = facegear::gear_data::DEFAULT_PAIR_TOML
        .replace("inner_radius_mm = 222.0", "inner_radius_mm = 230.0");
    std::fs::write(&pair, text).unwrap();
    let out = dir.path().join("geo");
    let o = facegear(&[
        "geometry",
        pair.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--across",
        "5",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["inner_radius_mm"].as_f64(), Some(230.0));
}

fn assert_rejected(toml: &str, expected: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let pair = dir.path().join("bad.toml");
    std::fs::write(&pair, toml).unwrap();
    let out = dir.path().join("out");
    let o = facegear(&[
        "geometry",
        pair.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!err.contains("panicked"), "{err}");
    for e in expected {
        assert!(err.contains(e), "stderr lacks {e:?}: {err}");
    }
    assert!(!out.exists(), "a failed run left {}", out.display());
}

#[test]
fn malformed_toml_fails_with_line_and_key_and_no_output() {
    let text = facegear::gear_data::DEFAULT_PAIR_TOML.replace("teeth = 25", "teeth = \"25\"");
    let line = text
        .lines()
        .position(|l| l.contains("teeth = \"25\""))
        .unwrap()
        + 1;
    assert_rejected(&text, &["bad.toml", &format!(":{line}:"), "teeth"]);
}

#[test]
fn inner_radius_below_l1_fails_with_the_limit_and_no_output() {
    let text = facegear::gear_data::DEFAULT_PAIR_TOML
        .replace("inner_radius_mm = 222.0", "inner_radius_mm = 210.0");
    assert_rejected(&text, &["face_gear.inner_radius_mm", "L1 = 219.6"]);
}

#[test]
fn missing_pair_file_fails_cleanly() {
    let dir = tempfile::tempdir().unwrap();
    let o = facegear(&[
        "geometry",
        "/nonexistent/pair.toml",
        "--out",
        dir.path().join("o").to_str().unwrap(),
    ]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("/nonexistent/pair.toml"));
}

#[test]
fn tca_writes_summary_table_and_plots() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("tca");
    let o = facegear(&[
        "tca",
        "--out",
        out.to_str().unwrap(),
        "--dq",
        "0.15",
        "--positions",
        "21",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    for key in [
        "te_max_abs_arcsec",
        "contact_radius_mean_mm",
        "contact_radius_min_mm",
        "contact_radius_max_mm",
        "ellipse_major_mm",
        "ellipse_minor_mm",
        "hertz_a_mm",
        "hertz_b_mm",
        "hertz_pmax_mpa",
    ] {
        assert!(s[key].as_f64().is_some_and(f64::is_finite), "{key}");
    }
    assert_eq!(s["edge_contact"].as_bool(), Some(false));
    assert_eq!(s["dq_mm"].as_f64(), Some(0.15));
    // dq = 0.05 m moves the contact outward by about 2.7 m (reference worked case).
    let r = s["contact_radius_mean_mm"].as_f64().unwrap();
    assert!((r - 3.0 * 82.7).abs() < 0.5, "contact radius {r}");
    let table = std::fs::read_to_string(out.join("tca.csv")).unwrap();
    assert_eq!(table.lines().count(), 1 + 21);
    assert!(table.starts_with("phi1_deg,te_arcsec,x2_mm,y2_mm,z2_mm,radius_mm,height_mm"));
    for png in ["tca_contact_pattern.png", "tca_transmission_error.png"] {
        assert_eq!(&std::fs::read(out.join(png)).unwrap()[..4], b"\x89PNG");
    }
}

#[test]
fn tca_rejects_bad_options_without_output() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("tca");
    let o = facegear(&["tca", "--out", out.to_str().unwrap(), "--positions", "1"]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("positions"));
    assert!(!out.exists());
    // A misalignment so large that the contact leaves the flank at the pitch position.
    let o = facegear(&["tca", "--out", out.to_str().unwrap(), "--dq", "-40"]);
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("TCA") && !err.contains("panicked"), "{err}");
    assert!(!out.exists());
}

#[test]
fn wear_writes_lists_per_cycles_and_a_torque_sweep() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("wear");
    let o = facegear(&[
        "wear",
        "--out",
        out.to_str().unwrap(),
        "--cycles",
        "1e6,2e6",
        "--torque-nm",
        "100,200",
        "--grid",
        "15",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let list = |k: &str| -> Vec<f64> {
        s[k].as_array()
            .unwrap_or_else(|| panic!("{k}"))
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect()
    };
    assert_eq!(list("cycles"), vec![1e6, 2e6]);
    let (p, g) = (list("pinion_wear_max_um"), list("face_gear_wear_max_um"));
    assert!(p[1] > p[0] && p[0] > 0.0 && g[1] > g[0] && g[0] > 0.0);
    assert!(p[0] > g[0]);
    assert_eq!(list("pinion_wear_at_pitch_um").len(), 2);
    // Stages do not end at the requested states: 2e6 cycles stay within the first
    // stage's threshold, so the rates are those of the new flanks throughout and the
    // wear at 1e6 cycles is exactly half of that at 2e6 (Archard, constant pressure).
    assert_eq!(s["stages"].as_u64(), Some(1));
    assert!((p[1] - 2.0 * p[0]).abs() < 1e-9 * p[1], "{p:?}");
    assert!((g[1] - 2.0 * g[0]).abs() < 1e-9 * g[1], "{g:?}");
    let sweep = list("torque_sweep_pinion_wear_max_um");
    assert_eq!(list("torque_sweep_nm"), vec![100.0, 200.0]);
    assert!(sweep[1] > sweep[0]);
    for f in [
        "wear.csv",
        "wear_ellipses.csv",
        "wear_map_pinion.png",
        "wear_map_face_gear.png",
        "wear_vs_cycles.png",
        "wear_vs_torque.png",
        "worn_flank_pinion.csv",
        "worn_flank_face_gear.csv",
        "worn_flank_pinion.stl",
        "worn_flank_face_gear.stl",
    ] {
        assert!(out.join(f).exists(), "{f}");
    }
    let table = std::fs::read_to_string(out.join("wear.csv")).unwrap();
    assert!(
        table
            .lines()
            .next()
            .unwrap()
            .contains("pinion_wear_um_at_1e6")
    );
}

#[test]
fn wear_rejects_descending_cycles_without_output() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("wear");
    let o = facegear(&[
        "wear",
        "--out",
        out.to_str().unwrap(),
        "--cycles",
        "2e6,1e6",
    ]);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("cycles"));
    assert!(!out.exists());
}

#[test]
fn dynamics_writes_per_state_lists_and_signals() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("dyn");
    let o = facegear(&[
        "dynamics",
        "--out",
        out.to_str().unwrap(),
        "--worn-cycles",
        "0,5e6",
        "--torque-nm",
        "5,200",
        "--seconds",
        "0.05",
        "--transient-seconds",
        "0.05",
        "--section-revolutions",
        "8",
        "--section-transient-revolutions",
        "8",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(s["mesh_frequency_hz"].as_f64(), Some(750.0));
    assert_eq!(s["pinion_rotation_hz"].as_f64(), Some(30.0));
    assert_eq!(s["face_gear_rotation_hz"].as_f64(), Some(4.6875));
    for key in [
        "rms_mesh_force_n",
        "rms_accel_m_s2",
        "kurtosis",
        "crest_factor",
        "shape_factor",
        "impulse_factor",
        "dynamic_factor",
        "contact_loss_fraction",
        "mesh_order_3_amplitude_m_s2",
        "motion_class",
        "lle_per_s",
        "poincare_points",
        "poincare_revolutions",
        "torque_sweep_motion_class",
        "torque_sweep_lle_per_s",
    ] {
        assert_eq!(s[key].as_array().map(Vec::len), Some(2), "{key}");
    }
    eprintln!(
        "motion {} / {}, LLE {} / {} per s",
        s["motion_class"],
        s["torque_sweep_motion_class"],
        s["lle_per_s"],
        s["torque_sweep_lle_per_s"]
    );
    // At the pair's torque the mesh stays in contact: a linear, stable, revolution-
    // periodic system, so period-1 with one section point.
    assert_eq!(s["motion_class"][0], "period-1");
    assert_eq!(s["torque_sweep_motion_class"][1], "period-1");
    assert_eq!(s["poincare_revolutions"][0], 8);
    let section = std::fs::read_to_string(out.join("dynamics_poincare.csv")).unwrap();
    assert_eq!(section.lines().count(), 1 + 4 * 8);
    // The light torque of the sweep loses contact, the pair's torque does not.
    let loss = s["torque_sweep_contact_loss_fraction"].as_array().unwrap();
    assert!(loss[0].as_f64().unwrap() > 0.0);
    for f in [
        "dynamics_time.csv",
        "dynamics_spectrum.csv",
        "dynamics_accel_time.png",
        "dynamics_spectrum.png",
        "dynamics_envelope_spectrum.png",
        "dynamics_cepstrum.png",
    ] {
        assert!(out.join(f).exists(), "{f}");
    }
}

#[test]
fn stiffness_writes_the_curve_its_fit_and_the_model_figures() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("st");
    let o = facegear(&[
        "stiffness",
        "--out",
        out.to_str().unwrap(),
        "--density",
        "6x10x2",
        "--positions",
        "10",
        "--fourier-order",
        "3",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let num = |k: &str| s[k].as_f64().unwrap_or_else(|| panic!("summary key {k}"));
    assert_eq!(num("positions"), 10.0);
    assert_eq!(num("fourier_order"), 3.0);
    let (mean, lo, hi) = (
        num("km_mean_n_per_m"),
        num("km_min_n_per_m"),
        num("km_max_n_per_m"),
    );
    assert!(lo > 0.0 && lo <= mean && mean <= hi);
    // The fit's mean is the samples' mean (equally spaced samples over one cycle).
    assert!((num("fourier_k0_n_per_m") - mean).abs() < 1e-9 * mean);
    for k in [
        "fourier_fit_rms_rel",
        "factor_seconds",
        "solve_seconds",
        "nnz_l",
        "factor_peak_memory_mb",
        "condensation_peak_memory_mb",
        "contact_peak_memory_mb",
        "peak_memory_mb",
    ] {
        assert!(num(k) >= 0.0, "{k}");
    }
    // The phases are parts of the curve's wall time.
    let phases = num("factor_seconds") + num("solve_seconds") + num("contact_seconds");
    assert!(phases > 0.0 && phases <= num("curve_seconds"), "{phases}");
    // Each member factored once, condensed, released before the other's factorization.
    assert_eq!(num("factorizations"), 2.0);
    assert!(num("compliance_nodes") > 0.0);
    let csv = std::fs::read_to_string(out.join("stiffness.csv")).unwrap();
    assert_eq!(csv.lines().count(), 11);
    assert!(csv.starts_with("position,t_over_tm,km_n_per_m,fit_n_per_m"));
    let png = std::fs::read(out.join("stiffness.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
}

#[test]
fn stiffness_rejects_bad_options_without_output() {
    let dir = tempfile::tempdir().unwrap();
    for (args, expect) in [
        (vec!["--density", "6x10"], "density"),
        (vec!["--positions", "1"], "positions"),
        (
            vec!["--positions", "6", "--fourier-order", "3"],
            "--fourier-order",
        ),
        (vec!["--worn-cycles=-1"], "--worn-cycles"),
    ] {
        let out = dir.path().join("bad");
        let mut a = vec!["stiffness", "--out", out.to_str().unwrap()];
        a.extend(args.iter());
        let o = facegear(&a);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(
            !o.status.success() && err.contains(expect),
            "{args:?}: {err}"
        );
        assert!(!out.exists(), "{args:?} left output behind");
    }
}
