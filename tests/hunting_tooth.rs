//! Hunting-tooth analysis against seed 000 table 3 (n1 = 2865 rpm), and the
//! `facegear cylindrical hunting` command.

mod common;
use common::facegear;
use facegear::assert_near;
use facegear::excitation::HuntingTooth;

/// Runs `facegear cylindrical hunting --teeth TEETH --rpm RPM --out OUT`.
fn hunting(teeth: &str, rpm: &str, out: &std::path::Path) -> std::process::Output {
    facegear(&[
        "cylindrical",
        "hunting",
        "--teeth",
        teeth,
        "--rpm",
        rpm,
        "--out",
        out.to_str().unwrap(),
    ])
}

/// Seed 000 table 3 as printed: z1, z2, N_ap, f_ap (Hz), c_ht, f_ht (Hz).
const TABLE_3: [(u32, u32, u32, f64, f64, f64); 5] = [
    (27, 56, 1, 1289.25, 0.018, 0.85),
    (26, 56, 2, 620.75, 0.036, 1.71),
    (24, 56, 8, 143.25, 0.143, 6.82),
    (28, 56, 28, 47.75, 0.5, 23.88),
    (28, 28, 28, 47.75, 1.0, 47.75),
];

#[test]
fn seed_000_table_3_is_reproduced_to_its_printed_digits() {
    for (z1, z2, n_ap, f_ap, c_ht, f_ht) in TABLE_3 {
        let h = HuntingTooth::new(z1, z2, 2865.0).unwrap();
        assert_eq!(h.n_ap, n_ap, "{z1}/{z2}");
        // The table prints f_ap and f_ht to 0.01 Hz and c_ht to 0.001: half a unit of
        // the last digit.
        assert_near!(h.f_ap_hz, f_ap, 0.005 + 1e-9);
        assert_near!(h.f_ht_hz, f_ht, 0.005 + 1e-9);
        assert_near!(h.c_ht, c_ht, 0.0005 + 1e-12);
        // f_m = z1 n1 / 60.
        assert_near!(h.f_m_hz, f64::from(z1) * 2865.0 / 60.0, 1e-9);
        // One hunting-tooth period is lcm(z1, z2) meshes.
        assert_near!(h.f_m_hz / h.f_ht_hz, h.meshes_per_period as f64, 1e-9);
    }
}

#[test]
fn for_28_56_f_ht_is_the_driven_shaft_and_f_ap_the_driving_shaft_frequency() {
    let h = HuntingTooth::new(28, 56, 2865.0).unwrap();
    assert_near!(h.f_ht_hz, 2865.0 / 60.0 / 2.0, 1e-12);
    assert_near!(h.f_ht_hz, h.f_s2_hz, 1e-12);
    assert_near!(h.f_ap_hz, h.f_s1_hz, 1e-12);
    assert_near!(h.f_ap_hz, 47.75, 1e-12);
}

#[test]
fn teeth_meet_only_within_their_assembly_phase_class() {
    // Count meetings by stepping mesh by mesh over one hunting period.
    for (z1, z2) in [(28u32, 56u32), (24, 56), (27, 56), (28, 28)] {
        let h = HuntingTooth::new(z1, z2, 1000.0).unwrap();
        let mut met = vec![vec![false; z2 as usize]; z1 as usize];
        for m in 0..h.meshes_per_period {
            met[(m % u64::from(z1)) as usize][(m % u64::from(z2)) as usize] = true;
        }
        for i in 0..z1 {
            for j in 0..z2 {
                assert_eq!(
                    met[i as usize][j as usize],
                    h.teeth_meet(i, j),
                    "{z1}/{z2}: {i}, {j}"
                );
            }
            // Each driving tooth meets z2 / N_ap teeth: c_ht z2 / N_ap ... = 1/c_ht for z2 >= z1.
            let partners = met[i as usize].iter().filter(|m| **m).count();
            assert_eq!(partners as u32, z2 / h.n_ap);
        }
    }
}

#[test]
fn bad_input_is_rejected_naming_the_field() {
    let e = HuntingTooth::new(0, 56, 2865.0).unwrap_err().to_string();
    assert!(e.contains("z1"), "{e}");
    let e = HuntingTooth::new(28, 56, -1.0).unwrap_err().to_string();
    assert!(e.contains("rpm"), "{e}");
    // The pair files' speed limit holds here too: 1e6 rpm passes, anything above is refused
    // with a limit that itself passes.
    assert!(HuntingTooth::new(28, 56, 1e6).is_ok());
    let e = HuntingTooth::new(28, 56, 1e300).unwrap_err().to_string();
    assert!(
        e.contains("at most 1e6 rpm") && e.contains("got 1e300"),
        "{e}"
    );
}

#[test]
fn cli_names_the_rpm_option_for_a_speed_above_the_limit() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("h");
    let o = hunting("28/56", "2e6", &out);
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("--rpm:") && err.contains("got 2e6"), "{err}");
    assert!(!out.exists());
}

#[test]
fn cli_writes_the_summary_keys_of_row_d() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("h");
    let o = hunting("28/56", "2865", &out);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(s["n_ap"].as_u64(), Some(28));
    assert_near!(s["c_ht"].as_f64().unwrap(), 0.5, 1e-12);
    assert_near!(s["f_m_hz"].as_f64().unwrap(), 1337.0, 1e-9);
    assert_near!(s["f_ap_hz"].as_f64().unwrap(), 47.75, 1e-9);
    assert_near!(s["f_ht_hz"].as_f64().unwrap(), 23.875, 1e-9);
}

#[test]
fn cli_rejects_malformed_teeth_naming_the_option_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("h");
    for bad in ["28-56", "28/x", "0/56", "28/"] {
        let o = hunting(bad, "2865", &out);
        assert!(!o.status.success(), "{bad} accepted");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains("--teeth"), "{bad}: {err}");
        assert!(!out.exists());
    }
}
