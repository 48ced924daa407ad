//! Cylindrical-pair stiffness: ROSS's published test values, the ISO/TR 6336-30
//! example, the HCR seed pair's contact ratio against the closed form, potential energy
//! against ISO, wear against cycles, and rejected input.

use facegear::assert_near;
use facegear::cylindrical::FoundationConvention;
use facegear::cylindrical::potential_energy::{Elastic, root_half_angle};
use facegear::cylindrical::ross::{ross_contact_ratio, ross_stiffness_range};
use facegear::cylindrical::{
    CylindricalGearing, archard_wear, iso6336_stiffness, mesh_stiffness, single_pair_path,
};
use facegear::gear_data::CylindricalPair;
use std::path::Path;

fn load(name: &str) -> CylindricalPair {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("geometry")
        .join(name);
    CylindricalPair::from_file(&path).unwrap()
}

/// Closed-form transverse contact ratio of a standard (unshifted, no chamfer) spur pair
/// from its base and tip radii (ISO 21771 eq. (150)).
fn closed_form_contact_ratio(p: &CylindricalPair) -> f64 {
    let (m, a) = (p.pair.module_mm, p.pair.pressure_angle_deg.to_radians());
    let (z1, z2) = (f64::from(p.gear1.teeth), f64::from(p.gear2.teeth));
    let arm = |z: f64, ha: f64| {
        let (ra, rb) = (m * (z / 2.0 + ha), m * z * a.cos() / 2.0);
        (ra * ra - rb * rb).sqrt()
    };
    let centre = m * (z1 + z2) / 2.0;
    (arm(z1, p.gear1.addendum_coefficient) + arm(z2, p.gear2.addendum_coefficient)
        - centre * a.sin())
        / (std::f64::consts::PI * m * a.cos())
}

#[test]
fn ross_62_62_hertz_contact_ratio_and_first_tvms_samples() {
    // petrobras/ross, ross/tests/test_gear_element.py (test_gear_tvms_params,
    // test_mesh_params).
    let pair = load("ross-62-62.toml");
    let g = CylindricalGearing::try_new(&pair).unwrap();
    let p = &g.gears[0].profile;
    assert_near!(p.base_radius, 58.260_942_488_726_32, 1e-9);
    assert_near!(p.root_radius, 59.5, 1e-12);
    assert_near!(p.tip_radius, 64.0, 1e-12);
    assert_near!(ross_contact_ratio(&g), 1.789_779_866_833_045_8, 1e-12);
    // ROSS's tooth_dict and pr_angles_dict: its root angle formula (the Ross
    // convention), its fillet constant b / r_p = the generated root half angle, and the
    // pressure angles at the form circle and the tip.
    let gear = &g.gears[0];
    assert_near!(
        root_half_angle(gear, FoundationConvention::Ross),
        0.045_658_478_734_923_5,
        1e-15
    );
    assert_near!(
        root_half_angle(gear, FoundationConvention::Sainsot),
        3.012_810_798_698_358_6 / 62.0,
        1e-13
    );
    assert_near!(p.theta_form.atan(), 0.257_738_034_525_382_4, 1e-14);
    assert_near!(
        (p.base_radius / p.tip_radius).acos(),
        0.426_722_337_743_749_57,
        1e-14
    );
    let kh = Elastic::of(&g).hertz_stiffness() * 1e3;
    assert_near!(kh, 3_555_868_607.909_326_6, rel = 1e-12);
    let k = ross_stiffness_range(&g, 1000);
    let published = [
        396_622_921.358_108_5,
        396_738_680.037_534_6,
        396_854_147.291_975_6,
        396_969_323.136_738,
        397_084_207.586_577_9,
    ];
    for (i, (ours, theirs)) in k.iter().zip(published).enumerate() {
        eprintln!(
            "ROSS sample {i}: ours {ours:.2} N/m, ROSS {theirs:.2} N/m, {:+.4} %",
            (ours / theirs - 1.0) * 100.0
        );
        // The brief asks for 0.5 %; the same integrals at ROSS's conventions agree to its
        // own test tolerance.
        assert_near!(*ours, theirs, rel = 1e-6);
    }
    // Mesh.stiffness = max(stiffness_range).
    let kmax = k.iter().copied().fold(0.0, f64::max);
    assert_near!(kmax, 419_569_438.984_019_76, rel = 1e-6);
}

#[test]
fn equal_gears_give_a_single_pair_stiffness_symmetric_about_the_pitch_point() {
    // 62/62: the pair at s_A + d is the mirror of the pair at s_E - d (the gears swap
    // roles), so k must be symmetric along the path: checks the engagement mapping.
    let g = CylindricalGearing::try_new(&load("ross-62-62.toml")).unwrap();
    assert_near!(g.s_start + g.s_end, g.line_length, 1e-12);
    let path = single_pair_path(&g, [None, None], 21);
    for i in 0..10 {
        assert_near!(path[i].1, path[20 - i].1, rel = 1e-10);
    }
    // The tooth is stiffest near the middle of the path.
    assert!(path[10].1 > path[0].1 && path[10].1 > path[20].1);
    // An ordinary ratio (1.79): K(t) alternates 2 and 1 pairs, 2 for eps - 1 of the cycle.
    let k = mesh_stiffness(&g, [None, None], 400);
    assert_eq!(*k.pairs.iter().max().unwrap(), 2);
    assert_eq!(*k.pairs.iter().min().unwrap(), 1);
    let share = k.pairs.iter().filter(|&&n| n == 2).count() as f64 / 400.0;
    assert_near!(share, g.contact_ratio() - 1.0, 1.0 / 400.0 + 1e-12);
}

#[test]
fn iso_tr_6336_30_example_1() {
    // ISO/TR 6336-30:2017 example 1: m_n 8, alpha_n 20 deg, z 17/103, b 100,
    // x 0.145/0, beta 15.8 deg, h_fP = 1.4 m_n: zn 18.905/114.543, c' 12.37047,
    // c_gamma_alpha 17.46485, c_gamma_beta 14.84512 N/(mm um). The example's
    // eps_alpha is not in our reference; 1.549089 is the value its c_gamma_alpha / c'
    // ratio implies through c_gamma_alpha = c' (0.75 eps + 0.25).
    let text = r#"
name = "iso-tr-6336-30-example-1"
[pair]
module_mm = 8.0
pressure_angle_deg = 20.0
helix_angle_deg = 15.8
face_width_mm = 100.0
[gear1]
teeth = 17
profile_shift_coefficient = 0.145
addendum_coefficient = 1.0
dedendum_coefficient = 1.4
rack_tip_radius_coefficient = 0.39
bore_radius_mm = 30.0
[gear2]
teeth = 103
addendum_coefficient = 1.0
dedendum_coefficient = 1.4
rack_tip_radius_coefficient = 0.39
bore_radius_mm = 100.0
[material]
youngs_modulus_mpa = 206000.0
poisson_ratio = 0.3
[operating]
at = "gear1"
speed_rpm = 1000.0
torque_nm = 9000.0
"#;
    let pair = CylindricalPair::from_toml_str(text, "iso example").unwrap();
    let iso = iso6336_stiffness(&pair, 1.549_089);
    assert_near!(iso.zn[0], 18.905, 5e-4);
    assert_near!(iso.zn[1], 114.543, 5e-4);
    assert_near!(iso.line_load_factor, 1.0, 0.0);
    assert_near!(iso.c_prime, 12.37047, 5e-5);
    assert_near!(iso.c_gamma_alpha, 17.46485, 5e-5);
    assert_near!(iso.c_gamma_beta, 14.84512, 5e-5);
}

#[test]
fn hcr_seed_contact_ratio_against_closed_form() {
    let pair = load("hcr-32-25-seed.toml");
    let g = CylindricalGearing::try_new(&pair).unwrap();
    let eps = g.contact_ratio();
    let closed = closed_form_contact_ratio(&pair);
    eprintln!("HCR contact ratio: {eps:.6} (closed form {closed:.6}, seeds 2.23)");
    assert_near!(eps, closed, 1e-12);
    assert!(eps > 2.0 && eps < 3.0);
    // The seeds' 2.23 is not what their table's addendum 1.35 gives at the standard
    // centre distance; we assert what the geometry gives, within 0.15 of theirs.
    assert_near!(eps, 2.23, 0.15);
    // K(t) alternates 3 and 2 pairs; the 3-pair share of the cycle is eps - 2.
    let k = mesh_stiffness(&g, [None, None], 400);
    assert_eq!(*k.pairs.iter().max().unwrap(), 3);
    assert_eq!(*k.pairs.iter().min().unwrap(), 2);
    let share = k.pairs.iter().filter(|&&n| n == 3).count() as f64 / 400.0;
    assert_near!(share, eps - 2.0, 1.0 / 400.0 + 1e-12);
}

#[test]
fn potential_energy_against_iso_within_sanity_band() {
    for name in ["hcr-32-25-seed.toml", "ross-62-62.toml"] {
        let pair = load(name);
        let g = CylindricalGearing::try_new(&pair).unwrap();
        let k = mesh_stiffness(&g, [None, None], 200);
        let single = single_pair_path(&g, [None, None], 41);
        let kmax = single.iter().map(|p| p.1).fold(0.0, f64::max);
        let iso = iso6336_stiffness(&pair, g.contact_ratio());
        let b = pair.pair.face_width_mm;
        // N/(mm um) * mm = N/um = 1e3 N/mm.
        let (iso_single, iso_mesh) = (iso.c_prime_unloaded * b * 1e3, iso.c_gamma_alpha * b * 1e3);
        let iso_mesh_unloaded = iso.c_gamma_alpha / iso.line_load_factor * b * 1e3;
        eprintln!(
            "{name}: PE K_m {:.4e} N/mm, max single pair {kmax:.4e} N/mm; ISO c' b {iso_single:.4e}, \
             c_gamma_alpha b {iso_mesh:.4e} (line-load factor {:.4}; without it {iso_mesh_unloaded:.4e})",
            k.stats().mean,
            iso.line_load_factor
        );
        let ratio = k.stats().mean / iso_mesh_unloaded;
        assert!(ratio > 0.7 && ratio < 1.3, "{name}: PE / ISO = {ratio}");
        let ratio = kmax / iso_single;
        assert!(
            ratio > 0.7 && ratio < 1.3,
            "{name}: PE / ISO single = {ratio}"
        );
    }
}

#[test]
fn wear_lowers_mean_stiffness_monotonically_and_linearly() {
    let pair = load("hcr-32-25-seed.toml");
    let g = CylindricalGearing::try_new(&pair).unwrap();
    let k0 = mesh_stiffness(&g, [None, None], 200).stats().mean;
    let mut reductions = Vec::new();
    for cycles in [2e6, 6e6, 1e7] {
        let w = archard_wear(&g, &pair, cycles, 201).unwrap();
        let k = mesh_stiffness(&g, [Some(&w.profiles[0]), Some(&w.profiles[1])], 200)
            .stats()
            .mean;
        let r = (1.0 - k / k0) * 100.0;
        eprintln!(
            "wear {cycles:e} cycles: max depth gear1 {:.3} um, gear2 {:.3} um, K_m {k:.5e} N/mm, \
             reduction {r:.4} % (seeds 0.23 / 0.72 / 1.26 %)",
            w.profiles[0].max_depth() * 1e3,
            w.profiles[1].max_depth() * 1e3
        );
        reductions.push(r);
    }
    assert!(reductions[0] > 0.0 && reductions[1] > reductions[0] && reductions[2] > reductions[1]);
    // The depth is linear in the cycles and small against the tooth, so the reduction
    // is nearly linear: 1e7 cycles give five times the 2e6 reduction.
    assert_near!(reductions[2] / reductions[0], 5.0, 0.25);
}

#[test]
fn wear_depth_matches_archard_closed_form() {
    // h_1 = k lambda_1 N_1 F_n / (L eps) at a path point, with lambda_1 = |1 - v2/v1|:
    // computed here from the pair data alone, at the start of contact (gear 1's lowest
    // contact point) and zero at the pitch point.
    let pair = load("hcr-32-25-seed.toml");
    let g = CylindricalGearing::try_new(&pair).unwrap();
    let n = 1e7;
    let w = archard_wear(&g, &pair, n, 201).unwrap();
    let (m, a) = (3.25, 20f64.to_radians());
    let (rb1, rb2) = (m * 32.0 * a.cos() / 2.0, m * 25.0 * a.cos() / 2.0);
    let ra2 = m * (25.0 / 2.0 + 1.35);
    let line = m * 57.0 / 2.0 * a.sin();
    let rho2 = (ra2 * ra2 - rb2 * rb2).sqrt();
    let rho1 = line - rho2;
    let lambda1 = (1.0 - 32.0 * rho2 / (25.0 * rho1)).abs();
    let n1 = n * 25.0 / 32.0; // gear 1 turns slower than gear 2 (600 rpm)
    let f_n = 50e3 * 32.0 / 25.0 / rb1;
    let k = 5e-17 * 1e6;
    let eps = closed_form_contact_ratio(&pair);
    let expected = k * lambda1 * n1 * f_n / (20.0 * eps);
    assert_near!(w.profiles[0].depth_at(rho1 / rb1), expected, rel = 1e-9);
    let pitch_theta = a.tan();
    assert!(w.profiles[0].depth_at(pitch_theta) < 0.02 * expected);
}

#[test]
fn bad_pair_input_names_the_field() {
    let base = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("geometry/hcr-32-25-seed.toml"),
    )
    .unwrap();
    let cases = [
        (
            "face_width_mm = 20.0",
            "face_width_mm = -1.0",
            "pair.face_width_mm",
        ),
        (
            "bore_radius_mm = 17.5",
            "bore_radius_mm = 50.0",
            "gear2.bore_radius_mm",
        ),
        (
            "poisson_ratio = 0.3",
            "poisson_ratio = 0.7",
            "material.poisson_ratio",
        ),
        ("torque_nm = 50.0", "torque_nm = 50.0\nspeed = 3.0", "speed"),
        ("at = \"gear2\"", "at = \"gear3\"", "gear3"),
    ];
    for (from, to, field) in cases {
        let text = base.replacen(from, to, 1);
        let e = CylindricalPair::from_toml_str(&text, "t")
            .unwrap_err()
            .to_string();
        assert!(e.contains(field), "`{e}` should name {field}");
    }
    // A geometric misfit: an addendum so long that the tip hits the mating fillet.
    let text = base.replacen(
        "addendum_coefficient = 1.35",
        "addendum_coefficient = 2.2",
        1,
    );
    let pair = CylindricalPair::from_toml_str(&text, "t").unwrap();
    let e = CylindricalGearing::try_new(&pair).unwrap_err().to_string();
    assert!(e.contains("gear1."), "{e}");
}

#[test]
fn tip_chamfer_shortens_the_path_of_contact_by_the_closed_form() {
    // A radial chamfer c on gear 1 moves its involute's end from r_a1 to r_a1 - c: the
    // contact ratio drops by [sqrt(r_a1^2 - r_b1^2) - sqrt((r_a1 - c)^2 - r_b1^2)] / p_b.
    let base = load("hcr-32-25-seed.toml");
    let mut chamfered = base.clone();
    chamfered.gear1.tip_chamfer_height_mm = Some(0.5);
    let (g0, g1) = (
        CylindricalGearing::try_new(&base).unwrap(),
        CylindricalGearing::try_new(&chamfered).unwrap(),
    );
    let (m, a) = (3.25, 20f64.to_radians());
    let (ra, rb) = (m * (16.0 + 1.35), m * 16.0 * a.cos());
    let pb = std::f64::consts::PI * m * a.cos();
    let drop = ((ra * ra - rb * rb).sqrt() - ((ra - 0.5).powi(2) - rb * rb).sqrt()) / pb;
    assert_near!(g0.contact_ratio() - g1.contact_ratio(), drop, 1e-12);
}

#[test]
fn cli_writes_summary_csv_and_png() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("hcr");
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_facegear"))
        .args([
            "cylindrical",
            "stiffness",
            "--method",
            "potential-energy",
            "--worn-cycles",
            "0,2e6,6e6,1e7",
            "--samples",
            "100",
            "--out",
            out.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap()).unwrap();
    let pair = load("hcr-32-25-seed.toml");
    let g = CylindricalGearing::try_new(&pair).unwrap();
    assert_near!(
        s["contact_ratio"].as_f64().unwrap(),
        g.contact_ratio(),
        1e-12
    );
    let km: Vec<f64> = s["km_mean_n_per_m"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    let red: Vec<f64> = s["km_reduction_percent"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(km.len(), 4);
    assert_near!(
        km[0],
        mesh_stiffness(&g, [None, None], 100).stats().mean * 1e3,
        rel = 1e-12
    );
    for i in 1..4 {
        assert_near!(red[i], (1.0 - km[i] / km[0]) * 100.0, 1e-9);
        assert!(km[i] < km[i - 1]);
    }
    let iso = iso6336_stiffness(&pair, g.contact_ratio());
    assert_near!(
        s["c_gamma_alpha_n_per_mm_um"].as_f64().unwrap(),
        iso.c_gamma_alpha,
        1e-12
    );
    assert!(s["single_pair_max_n_per_m"].as_f64().unwrap() > 0.0);
    let csv = std::fs::read_to_string(out.join("stiffness.csv")).unwrap();
    assert_eq!(csv.lines().count(), 101);
    assert!(std::fs::metadata(out.join("stiffness.png")).unwrap().len() > 1000);
    // wear.csv: 3 worn states x 2 gears x 201 path points, depths as in the summary.
    let wear = std::fs::read_to_string(out.join("wear.csv")).unwrap();
    assert_eq!(wear.lines().count(), 1 + 3 * 2 * 201);
    let max2 = wear
        .lines()
        .skip(1)
        .map(|l| {
            l.split(',')
                .map(|v| v.parse::<f64>().unwrap())
                .collect::<Vec<_>>()
        })
        .filter(|v| v[0] == 1e7 && v[1] == 2.0)
        .map(|v| v[4])
        .fold(0.0, f64::max);
    assert_near!(
        max2,
        s["wear_max_depth_gear2_um"][3].as_f64().unwrap(),
        1e-12
    );
    // A bad method is refused before anything is written.
    let bad = dir.path().join("bad");
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_facegear"))
        .args(["cylindrical", "stiffness", "--method", "fem", "--out"])
        .arg(&bad)
        .output()
        .unwrap();
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("--method"));
    assert!(!bad.exists());
}

#[test]
fn protuberance_undercuts_the_root_and_joins_both_curves() {
    // ROSS's 62-tooth gear cut by a rack with a protuberance (0.5 m above its tip line,
    // 15 deg; the mate's addendum shortened to 0.7 so that its tip stays above the raised
    // form circle): the fillet must join the protuberance involute with a continuous
    // tangent, that involute must end on the working involute (a corner), and the
    // tooth must be thinner at the root and softer than without it.
    use facegear::geometry::curve::{ProfileCurve, Side, normal_terms};
    let mut plain = load("ross-62-62.toml");
    plain.gear2.addendum_coefficient = 0.7;
    let mut cut = plain.clone();
    cut.gear1.protuberance_height_coefficient = Some(0.5);
    cut.gear1.protuberance_angle_deg = Some(15.0);
    let (g0, g1) = (
        CylindricalGearing::try_new(&plain).unwrap(),
        CylindricalGearing::try_new(&cut).unwrap(),
    );
    let p = &g1.gears[0].profile;
    let pr = p.protuberance_involute(Side::PlusX).unwrap();
    let fil = p.fillet(Side::PlusX);
    let (a, b) = (fil.eval(fil.phi_range.0), pr.eval(pr.theta_range.0));
    assert_near!((a.p - b.p).norm(), 0.0, 1e-9);
    let na = normal_terms(&a, fil.normal_sign()).normal;
    let nb = normal_terms(&b, pr.normal_sign()).normal;
    assert_near!((na - nb).norm(), 0.0, 1e-9);
    let inv = p.involute(Side::PlusX);
    let (c, d) = (pr.eval(pr.theta_range.1), inv.eval(p.theta_form));
    assert_near!((c.p - d.p).norm(), 0.0, 1e-9);
    assert!(p.theta_form > g0.gears[0].profile.theta_form);
    let conv = FoundationConvention::Sainsot;
    assert!(root_half_angle(&g1.gears[0], conv) < root_half_angle(&g0.gears[0], conv));
    let mid = 0.5 * (g0.s_start + g0.s_end);
    let (k0, k1) = (
        facegear::cylindrical::pair_stiffness(&g0, mid, [None, None]),
        facegear::cylindrical::pair_stiffness(&g1, mid, [None, None]),
    );
    eprintln!("protuberance: k at mid-path {k1:.6e} N/mm against {k0:.6e} N/mm without");
    assert!(k1 < k0);
    // Half of the pair present: an error names the missing field.
    let mut half = plain.clone();
    half.gear2.protuberance_angle_deg = Some(15.0);
    let e = half.validate().unwrap_err().to_string();
    assert!(e.contains("gear2.protuberance_height_coefficient"), "{e}");
}

#[test]
fn shifted_pair_meshes_without_backlash_on_its_operating_pitch_circles() {
    // Profile shifts x1 = 0.4, x2 = 0.1: the centre distance from inv(alpha_w) must make
    // the generated teeth fill the operating pitch: s_w1 + s_w2 = 2 pi r_w1 / z1, with
    // the thickness read off each generated involute, s = 2 r (pi/z - psi(r)),
    // psi(r) = theta_o + inv(acos(r_b / r)) the space half-angle.
    use facegear::geometry::curve::{ProfileCurve, Side};
    let mut pair = load("hcr-32-25-seed.toml");
    pair.gear1.profile_shift_coefficient = 0.4;
    pair.gear2.profile_shift_coefficient = 0.1;
    pair.gear1.addendum_coefficient = 1.0;
    pair.gear2.addendum_coefficient = 1.0;
    let g = CylindricalGearing::try_new(&pair).unwrap();
    let (z1, z2) = (32.0, 25.0);
    let rw1 = g.centre_distance * z1 / (z1 + z2);
    let rw2 = g.centre_distance * z2 / (z1 + z2);
    let thickness = |i: usize, r: f64, z: f64| {
        let inv = g.gears[i].profile.involute(Side::PlusX);
        let p = inv.eval(inv.roll_angle_at_radius(r)).p;
        // Polar angle from the space centre line (-y).
        let psi = p.x.atan2(-p.y);
        2.0 * r * (std::f64::consts::PI / z - psi)
    };
    let sum = thickness(0, rw1, z1) + thickness(1, rw2, z2);
    assert_near!(sum, std::f64::consts::TAU * rw1 / z1, 1e-10);
    assert!(g.centre_distance > 3.25 * 57.0 / 2.0);
}
