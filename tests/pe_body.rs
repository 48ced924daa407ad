//! The potential-energy gear-body (fillet-foundation) compliance of Sainsot et al.
//! (2004) against the bore (issue 23): its domain refused by name at load, the
//! direction of $K_m$ against the bore, and the compliance against the native FE of the
//! same body.
//!
//! **Direction.** The fit is the compliance of a body clamped at its bore. A body with
//! a larger bore is the smaller-bore body with the ring between the two bores held
//! fixed; added constraints cannot soften a linear elastic body (minimum potential
//! energy), so the tooth's body compliance can only fall, and $K_m$ only rise, as the
//! bore grows. That is the independent reference of [`km_does_not_fall_as_the_bore_grows`].
//!
//! **FE.** `tests/reference/pe_body_fe.json` holds the native FE body compliance
//! (C3D8I, the whole gear but one tooth so that the rim is a ring, clamped at the bore;
//! a unit line load along the line of action on the flank node row nearest the pitch
//! point of the middle tooth, uniform over the face width, one element through it; the
//! body compliance is the deflection there, work-conjugate to the load, with the bore
//! clamped less the same with every node at or inside the root circle clamped, which
//! also cancels the FE's local indentation under the nodal line load). The file also
//! records the body's cross compliance to the next tooth, which the potential-energy
//! $K(t)$, a sum of independent pairs, leaves out (recorded, not a check).
//! [`pe_body_compliance_matches_the_recorded_fe`] recomputes the potential-energy side
//! and checks it within 10 % of the recorded FE where the fit's domain holds;
//! [`fe_body_compliance_regenerates_the_reference`] (ignored, about 30 s) recomputes the
//! FE, checks it against the file and rewrites the file with `PE_BODY_FE_WRITE=1`.

use facegear::cylindrical::foundation::{H_F_RANGE, THETA_F_RANGE, annulus_torsion_compliance};
use facegear::cylindrical::potential_energy::{Elastic, root_half_angle, tooth_compliance};
use facegear::cylindrical::{CylindricalGearing, FoundationConvention, mesh_stiffness};
use facegear::fe::member_model::MemberModel;
use facegear::fe::{ElementKind, IsotropicElastic, NodalLoad};
use facegear::gear_data::CylindricalPair;
use facegear::geometry::curve::Side;
use facegear::geometry::deviation::NewFlanks;
use facegear::geometry::sampling::Region;
use facegear::mesh::{MeshDensity, MeshOptions, mesh_spur_gear};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// Issue 23's spur pair: 19/48, m 3.2 mm, b 16 mm, E 206.8 GPa, 20 deg, rack tip
/// radius 0.38 m. Gear 1's bore is not in the issue: 13.2 mm ($h_f$ 2) reproduces its
/// table (K_m 3.425e8 / 3.329e8 / 3.022e8 / 2.697e8 N/m at gear 2 bores 36.4 / 30 / 20 /
/// 15 mm).
const ISSUE_23: &str = r#"
name = "issue-23-19-48"
[pair]
module_mm = 3.2
pressure_angle_deg = 20.0
face_width_mm = 16.0
[gear1]
teeth = 19
addendum_coefficient = 1.0
dedendum_coefficient = 1.25
rack_tip_radius_coefficient = 0.38
bore_radius_mm = 13.2
[gear2]
teeth = 48
addendum_coefficient = 1.0
dedendum_coefficient = 1.25
rack_tip_radius_coefficient = 0.38
bore_radius_mm = 36.4
[material]
youngs_modulus_mpa = 206800.0
poisson_ratio = 0.3
[operating]
at = "gear1"
speed_rpm = 1000.0
torque_nm = 100.0
"#;

fn hcr_text() -> String {
    std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("geometry/hcr-32-25-seed.toml"),
    )
    .unwrap()
}

fn reference_path() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/reference/pe_body_fe.json")
}

/// `text` with the bore of gear `gear` (1 or 2), written `bore_line` in it, set to `bore`.
fn with_bore(text: &str, gear: usize, bore_line: &str, bore: f64) -> String {
    let table = format!("[gear{gear}]");
    let at = text.find(&table).unwrap();
    let rel = text[at..].find(bore_line).unwrap();
    let mut out = text.to_string();
    out.replace_range(
        at + rel..at + rel + bore_line.len(),
        &format!("bore_radius_mm = {bore}"),
    );
    out
}

#[test]
fn km_does_not_fall_as_the_bore_grows() {
    let hcr = hcr_text();
    let cases = [
        (
            "issue 23, gear 2",
            ISSUE_23.to_string(),
            2,
            "bore_radius_mm = 36.4",
        ),
        ("HCR seed, gear 1", hcr.clone(), 1, "bore_radius_mm = 20.0"),
        ("HCR seed, gear 2", hcr, 2, "bore_radius_mm = 17.5"),
    ];
    for (name, text, gear, line) in cases {
        let base = CylindricalPair::from_toml_str(&text, name).unwrap();
        let rf = CylindricalGearing::try_new(&base).unwrap().gears[gear - 1]
            .profile
            .root_radius;
        let field = format!("gear{gear}.bore_radius_mm");
        let (mut accepted, mut refused_thin, mut refused_thick) = (Vec::new(), 0, 0);
        for i in 0..=16 {
            let frac = 0.1 + 0.05 * f64::from(i);
            let bore = frac * rf;
            let h = rf / bore;
            let edited = with_bore(&text, gear, line, bore);
            match CylindricalPair::from_toml_str(&edited, name) {
                Ok(pair) => {
                    assert!(
                        (H_F_RANGE.0..=H_F_RANGE.1).contains(&h),
                        "{name}: bore {bore:.3} (h_f {h:.3}) accepted outside the domain"
                    );
                    let g = CylindricalGearing::try_new(&pair).unwrap();
                    let gr = &g.gears[gear - 1];
                    let theta = g.operating_pressure_angle.tan();
                    let c = tooth_compliance(
                        gr,
                        &Elastic::of(&g),
                        theta,
                        None,
                        FoundationConvention::Sainsot,
                    );
                    let km = mesh_stiffness(&g, [None, None], 100).stats().mean * 1e3;
                    eprintln!(
                        "{name}: bore {bore:7.3} mm (h_f {h:.3}): body 1/k_f {:.4e} mm/N, K_m {km:.5e} N/m",
                        c.foundation
                    );
                    accepted.push((bore, c.foundation, km));
                }
                Err(e) => {
                    let e = e.to_string();
                    eprintln!("{name}: bore {bore:7.3} mm (h_f {h:.3}): refused");
                    assert!(e.contains(&field), "{e}");
                    assert!(e.contains(&format!("{bore}")), "the value: {e}");
                    if h < H_F_RANGE.0 {
                        let limit = format!("at most {:.4} mm", rf / H_F_RANGE.0);
                        assert!(e.contains(&limit), "the limit {limit}: {e}");
                        refused_thin += 1;
                    } else {
                        assert!(
                            h > H_F_RANGE.1,
                            "{name}: bore {bore} (h_f {h}) refused: {e}"
                        );
                        let limit = format!("at least {:.4} mm", rf / H_F_RANGE.1);
                        assert!(e.contains(&limit), "the limit {limit}: {e}");
                        refused_thick += 1;
                    }
                }
            }
        }
        assert!(
            accepted.len() >= 8,
            "{name}: {} bores accepted",
            accepted.len()
        );
        assert!(
            refused_thin >= 1 && refused_thick >= 1,
            "{name}: both limits exercised"
        );
        for w in accepted.windows(2) {
            let ((b0, c0, k0), (b1, c1, k1)) = (w[0], w[1]);
            assert!(
                c1 < c0,
                "{name}: body compliance rose from {c0:e} to {c1:e} as the bore grew {b0} -> {b1}"
            );
            assert!(
                k1 > k0,
                "{name}: K_m fell from {k0:e} to {k1:e} N/m as the bore grew {b0} -> {b1}"
            );
        }
    }
}

#[test]
fn thin_and_thick_bodies_are_refused_naming_field_value_and_limit() {
    // Gear 2 of the 19/48 pair, root radius 72.8 mm: the domain is 10.4 <= bore <= 52.0.
    let cases = [
        (60.0, "at most 52.0000 mm", "rim at least 20.8000 mm deep"),
        (10.0, "at least 10.4000 mm", "root radius 72.8000 mm"),
    ];
    for (bore, limit, more) in cases {
        let text = with_bore(ISSUE_23, 2, "bore_radius_mm = 36.4", bore);
        let e = CylindricalPair::from_toml_str(&text, "t")
            .unwrap_err()
            .to_string();
        eprintln!("{e}");
        assert!(
            e.contains(&format!("`gear2.bore_radius_mm` = {bore}")),
            "{e}"
        );
        assert!(e.contains(limit) && e.contains(more), "{e}");
    }
    // Both ends of the domain are accepted.
    for bore in [52.0, 10.4] {
        CylindricalPair::from_toml_str(&with_bore(ISSUE_23, 2, "bore_radius_mm = 36.4", bore), "t")
            .unwrap();
    }
    // Gear 1 is checked as well (root radius 26.4 mm).
    let text = with_bore(ISSUE_23, 1, "bore_radius_mm = 13.2", 20.0);
    let e = CylindricalPair::from_toml_str(&text, "t")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("`gear1.bore_radius_mm` = 20") && e.contains("at most 18.8571 mm"),
        "{e}"
    );
}

/// One recorded FE case.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct FeCase {
    /// 1 or 2.
    gear: usize,
    teeth: u32,
    bore_mm: f64,
    h_f: f64,
    theta_f: f64,
    /// Inside both ranges of the fit.
    in_domain: bool,
    /// Roll angle of the loaded node row (rad).
    load_roll_angle: f64,
    /// Mesh density (width x height x thickness elements) and meshed teeth.
    density: [usize; 3],
    meshed_teeth: usize,
    /// Deflections (mm/N): bore clamped, root circle clamped, and their difference.
    fe_bore_clamped: f64,
    fe_root_clamped: f64,
    fe_body: f64,
    /// The same body compliance on the finer 1x32x6 mesh (mesh sensitivity).
    fe_body_fine: Option<f64>,
    /// Body cross compliance (mm/N): the loaded row's deflection under the same load on
    /// the next tooth, which the potential-energy sum over the pairs in contact leaves out.
    fe_body_cross_next_tooth: f64,
    /// The potential-energy side when the file was written (mm/N): Sainsot's 1/k_f, and
    /// the annulus torsion about the bore.
    pe_body: f64,
    annulus_torsion: f64,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
struct FeReference {
    description: String,
    pair: String,
    cases: Vec<FeCase>,
}

/// The pair with gear `gear`'s bore at `frac` of its root radius, built in code so that
/// bores outside the fit's domain (refused at load) can be computed for the record.
fn gearing_at(gear: usize, bore: f64) -> CylindricalGearing {
    let mut pair = CylindricalPair::from_toml_str(ISSUE_23, "issue 23").unwrap();
    if gear == 1 {
        pair.gear1.bore_radius_mm = bore;
    } else {
        pair.gear2.bore_radius_mm = bore;
    }
    CylindricalGearing::try_new(&pair).unwrap()
}

fn pe_side(g: &CylindricalGearing, gear: usize, theta: f64) -> (f64, f64) {
    let gr = &g.gears[gear - 1];
    let el = Elastic::of(g);
    let c = tooth_compliance(gr, &el, theta, None, FoundationConvention::Sainsot);
    let p = &gr.profile;
    (
        c.foundation,
        annulus_torsion_compliance(p.base_radius, p.root_radius, gr.bore_radius, &el),
    )
}

/// FE deflections (bore clamped, root clamped), the loaded row's roll angle, and the
/// body cross compliance: the deflection of that row under the same load on the next
/// tooth (bore clamped less root clamped).
fn fe_body(g: &CylindricalGearing, gear: usize, density: [usize; 3]) -> (f64, f64, f64, f64) {
    let gr = &g.gears[gear - 1];
    let p = &gr.profile;
    let side = Side::MinusX;
    let options = MeshOptions {
        teeth: gr.teeth as usize - 1,
        density: MeshDensity {
            width: density[0],
            height: density[1],
            thickness: density[2],
        },
        side,
        face_gear_rim_depth_mm: None,
        pinion_bore_radius_mm: Some(gr.bore_radius),
        rim_growth: 1.25,
    };
    let mesh = mesh_spur_gear(p, (0.0, g.face_width), &options, &NewFlanks).unwrap();
    mesh.check_jacobians().unwrap();
    let material = IsotropicElastic::new(g.youngs_modulus, g.poisson_ratio).unwrap();
    let theta_pitch = g.operating_pressure_angle.tan();
    // The unit line load on the row of tooth `tooth`'s flank nearest the pitch point.
    let row_load = |tooth: i32| -> (Vec<NodalLoad>, f64) {
        let flank: Vec<_> = mesh
            .profile_nodes
            .iter()
            .filter(|n| n.tooth == tooth && n.side == side && n.region == Region::Flank)
            .collect();
        let theta = flank
            .iter()
            .map(|n| n.t)
            .min_by(|a, b| (a - theta_pitch).abs().total_cmp(&(b - theta_pitch).abs()))
            .unwrap();
        let mut row: Vec<_> = flank
            .into_iter()
            .filter(|n| (n.t - theta).abs() < 1e-9)
            .collect();
        row.sort_by(|a, b| a.u.total_cmp(&b.u));
        row.dedup_by(|a, b| a.node == b.node);
        assert_eq!(row.len(), density[0] + 1, "one node per face-width station");
        // A uniform line load of 1 N in total: trapezoidal weights along the face width.
        let mut w = vec![0.0; row.len()];
        for k in 0..row.len() - 1 {
            let h = row[k + 1].u - row[k].u;
            w[k] += 0.5 * h;
            w[k + 1] += 0.5 * h;
        }
        let total: f64 = w.iter().sum();
        let loads = row
            .iter()
            .zip(&w)
            .map(|(n, wk)| NodalLoad {
                node: n.node,
                force: -n.normal * (wk / total),
            })
            .collect();
        (loads, theta)
    };
    let (loads, theta) = row_load(0);
    let (next, _) = row_load(1);
    // The deflection of tooth 0's row (work-conjugate to its load) under `load`.
    let deflection_under = |model: &MemberModel, load: &Vec<NodalLoad>| {
        let u = &model.solve_cases(std::slice::from_ref(load)).unwrap()[0];
        loads.iter().map(|l| u[l.node].dot(&l.force)).sum::<f64>()
    };
    let deflection = |model: &MemberModel| deflection_under(model, &loads);
    let bore_clamped = MemberModel::from_mesh(&mesh, &material, ElementKind::C3D8I).unwrap();
    let rf = p.root_radius;
    let inside: Vec<usize> = (0..mesh.nodes.len())
        .filter(|&k| {
            let q = mesh.nodes[k];
            q.x.hypot(q.y) <= rf * (1.0 + 1e-9)
        })
        .collect();
    let root_clamped = MemberModel::new(
        mesh.nodes.clone(),
        mesh.elements.clone(),
        &material,
        ElementKind::C3D8I,
        &inside,
    )
    .unwrap();
    let cross = deflection_under(&bore_clamped, &next) - deflection_under(&root_clamped, &next);
    (
        deflection(&bore_clamped),
        deflection(&root_clamped),
        theta,
        cross,
    )
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b) / b
}

#[test]
fn pe_body_compliance_matches_the_recorded_fe() {
    let text = std::fs::read_to_string(reference_path()).unwrap();
    let r: FeReference = serde_json::from_str(&text).unwrap();
    assert!(r.cases.iter().filter(|c| c.in_domain).count() >= 3);
    for c in &r.cases {
        let g = gearing_at(c.gear, c.bore_mm);
        let gr = &g.gears[c.gear - 1];
        let theta_f = root_half_angle(gr, FoundationConvention::Sainsot);
        let h = gr.profile.root_radius / gr.bore_radius;
        assert!((h - c.h_f).abs() < 1e-9 && (theta_f - c.theta_f).abs() < 1e-9);
        let in_domain = (H_F_RANGE.0..=H_F_RANGE.1).contains(&h)
            && (THETA_F_RANGE.0..=THETA_F_RANGE.1).contains(&theta_f);
        assert_eq!(in_domain, c.in_domain);
        let (pe, torsion) = pe_side(&g, c.gear, c.load_roll_angle);
        let e = rel(pe, c.fe_body);
        eprintln!(
            "gear {} (z {}), bore {:.3} mm, h_f {:.3}, theta_f {:.4}: PE {pe:.4e}, FE {:.4e} ({:+.1} %), \
             FE fine {:?}, torsion {torsion:.4e}, FE cross to the next tooth {:.4e}{}",
            c.gear,
            c.teeth,
            c.bore_mm,
            h,
            theta_f,
            c.fe_body,
            100.0 * e,
            c.fe_body_fine,
            c.fe_body_cross_next_tooth,
            if in_domain {
                ""
            } else {
                " (outside the fit's domain)"
            }
        );
        // Drift: the potential-energy side is the one the file was written with.
        assert!(
            rel(pe, c.pe_body).abs() < 1e-9,
            "PE drifted: {pe} vs {}",
            c.pe_body
        );
        assert!(rel(torsion, c.annulus_torsion).abs() < 1e-12);
        if in_domain {
            assert!(
                e.abs() < 0.10,
                "PE {pe:e} vs FE {:e}: {:+.1} %",
                c.fe_body,
                100.0 * e
            );
        }
        // The FE body is softer than the annulus torsion alone (the torsion is part of it).
        assert!(c.fe_body > torsion);
    }
}

#[test]
#[ignore = "native FE of ten gear bodies, about 30 s"]
fn fe_body_compliance_regenerates_the_reference() {
    const COARSE: [usize; 3] = [1, 24, 4];
    const FINE: [usize; 3] = [1, 32, 6];
    // (gear, h_f, with the fine mesh too)
    let plan: [(usize, f64, bool); 8] = [
        (2, 5.0 / 3.0, true),
        (2, 2.5, true),
        (2, 5.0, true),
        (2, 7.0, false),
        (2, 10.0, false),
        (1, 5.0 / 3.0, false),
        (1, 2.5, false),
        (1, 5.0, false),
    ];
    let mut cases = Vec::new();
    for (gear, h, fine) in plan {
        let rf = gearing_at(gear, 10.0).gears[gear - 1].profile.root_radius;
        let bore = rf / h;
        let g = gearing_at(gear, bore);
        let gr = &g.gears[gear - 1];
        let theta_f = root_half_angle(gr, FoundationConvention::Sainsot);
        let (b, r, theta, cross) = fe_body(&g, gear, COARSE);
        let fe_body_fine = fine.then(|| {
            let (b, r, _, _) = fe_body(&g, gear, FINE);
            b - r
        });
        let (pe, torsion) = pe_side(&g, gear, theta);
        let in_domain = (H_F_RANGE.0..=H_F_RANGE.1).contains(&h)
            && (THETA_F_RANGE.0..=THETA_F_RANGE.1).contains(&theta_f);
        eprintln!(
            "gear {gear}, h_f {h:.3}: FE body {:.4e} (fine {fe_body_fine:?}), PE {pe:.4e} ({:+.1} %), \
             FE cross to the next tooth {cross:.4e}, annulus torsion {torsion:.4e}",
            b - r,
            100.0 * rel(pe, b - r)
        );
        cases.push(FeCase {
            gear,
            teeth: gr.teeth,
            bore_mm: bore,
            h_f: h,
            theta_f,
            in_domain,
            load_roll_angle: theta,
            density: COARSE,
            meshed_teeth: gr.teeth as usize - 1,
            fe_bore_clamped: b,
            fe_root_clamped: r,
            fe_body: b - r,
            fe_body_fine,
            fe_body_cross_next_tooth: cross,
            pe_body: pe,
            annulus_torsion: torsion,
        });
    }
    // The mesh is fine enough: the finer mesh moves the body compliance by under 3 %.
    for c in &cases {
        if let Some(f) = c.fe_body_fine {
            assert!(rel(f, c.fe_body).abs() < 0.03, "{c:?}");
        }
        if c.in_domain {
            assert!(rel(c.pe_body, c.fe_body).abs() < 0.10, "{c:?}");
        }
    }
    let reference = FeReference {
        description: "Native FE body (fillet-foundation) compliance, mm/N, of the gears of issue 23's \
                      19/48 pair (tests/pe_body.rs): C3D8I, every tooth but one meshed (a ring), \
                      clamped at the bore, unit line load along the line of action on the flank node \
                      row nearest the pitch point of the middle tooth, uniform over the face width; \
                      fe_body = deflection with the bore clamped less that with the root circle \
                      clamped; pe_body = Sainsot et al. (2004) 1/k_f at the same load point."
            .into(),
        pair: ISSUE_23.trim().into(),
        cases,
    };
    let path = reference_path();
    if std::env::var_os("PE_BODY_FE_WRITE").is_some() {
        let mut text = serde_json::to_string_pretty(&reference).unwrap();
        text.push('\n');
        std::fs::write(&path, text).unwrap();
        eprintln!("wrote {}", path.display());
        return;
    }
    let recorded: FeReference =
        serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    assert_eq!(recorded.cases.len(), reference.cases.len());
    for (a, b) in recorded.cases.iter().zip(&reference.cases) {
        for (x, y) in [
            (a.fe_bore_clamped, b.fe_bore_clamped),
            (a.fe_root_clamped, b.fe_root_clamped),
            (a.fe_body, b.fe_body),
            (a.fe_body_cross_next_tooth, b.fe_body_cross_next_tooth),
        ] {
            assert!(
                rel(y, x).abs() < 1e-6,
                "FE changed: {b:?} against the file's {a:?}"
            );
        }
        assert!((a.load_roll_angle - b.load_roll_angle).abs() < 1e-12);
    }
}
