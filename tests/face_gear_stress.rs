//! Tooth stresses of the face-gear drive over a mesh cycle (`analysis::FaceGearStress`)
//! on a coarse mesh: the tooth loads add up to the contact solve's total force, the
//! root stress follows the load (the largest is on a loaded tooth, a tooth out of mesh
//! has less than a third of it), the pinion's peak lies in the root of the loaded flank (between the
//! root circle and the form circle of the involute), and the files of `facegear stress`.

use facegear::analysis::{FaceGearStress, StiffnessSettings};
use facegear::gear_data::GearPair;
use facegear::geometry::FaceGearDrive;
use facegear::mesh::MeshDensity;

fn drive() -> FaceGearDrive {
    FaceGearDrive::try_new(&GearPair::default_pair().expect("pair")).expect("drive")
}

fn settings(d: &FaceGearDrive) -> StiffnessSettings {
    let mut s = StiffnessSettings::new(d);
    s.mesh.teeth = 3;
    s.mesh.density = MeshDensity {
        width: 6,
        height: 16,
        thickness: 2,
    };
    s.options.positions = 3;
    s.options.fourier_order = 1;
    s
}

#[test]
fn root_stress_follows_the_tooth_load() {
    let d = drive();
    let r = FaceGearStress::compute(&d, &settings(&d), None, &mut |_, _| {}).expect("stress");
    for (k, p) in r.new.curve.positions.iter().enumerate() {
        for m in [&r.new.pinion, &r.new.face_gear] {
            let load: f64 = m.tooth_force[k].iter().sum();
            assert!(
                (load - p.total_force).abs() < 1e-6 * p.total_force,
                "{} position {k}: tooth loads {load} vs total {}",
                m.name,
                p.total_force
            );
            let roots = &m.roots[k];
            eprintln!(
                "{} position {k}: {roots:?} loads {:?}",
                m.name, m.tooth_force[k]
            );
            // The largest root stress of the position is on a loaded tooth; a tooth
            // out of mesh carries less than a third of it (what it has comes from the
            // rim's bending under its loaded neighbours).
            let (top, top_force) = roots
                .iter()
                .zip(&m.tooth_force[k])
                .map(|(x, &f)| (x.sigma1, f))
                .fold(
                    (f64::NEG_INFINITY, 0.0),
                    |a, b| if b.0 > a.0 { b } else { a },
                );
            assert!(
                top > 20.0 && top_force > 0.0,
                "{} position {k}: {top} {top_force}",
                m.name
            );
            for (x, &f) in roots.iter().zip(&m.tooth_force[k]) {
                if f == 0.0 {
                    assert!(x.sigma1.abs() < top / 3.0, "{} position {k}: {x:?}", m.name);
                }
            }
        }
    }
    let (_, peak) = r.new.pinion.max().expect("pinion peak");
    let radius = (peak.point.x.powi(2) + peak.point.y.powi(2)).sqrt();
    let form = d.pinion.base_radius * (1.0 + d.pinion.theta_form.powi(2)).sqrt();
    assert!(
        radius > d.pinion.root_radius - 1e-9 && radius < form + 1e-9,
        "pinion peak at r = {radius} (root {}, form {form})",
        d.pinion.root_radius
    );
}

#[test]
fn stress_command_writes_its_files() {
    let out = std::env::temp_dir().join(format!("facegear-stress-{}", std::process::id()));
    let status = std::process::Command::new(env!("CARGO_BIN_EXE_facegear"))
        .args([
            "stress",
            "--positions",
            "2",
            "--worn-cycles",
            "0",
            "--teeth",
            "3",
            "--density",
            "6x16x2",
            "--out",
        ])
        .arg(&out)
        .status()
        .expect("run facegear");
    assert!(status.success());
    for f in [
        "summary.json",
        "stress.csv",
        "root_stress_pinion.png",
        "root_stress_face_gear.png",
        "pinion_new.vtu",
        "face_gear_new.vtu",
    ] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).expect("read"))
            .expect("json");
    for key in [
        "root_stress_max_mpa_pinion",
        "root_stress_max_mpa_face_gear",
        "contact_pressure_max_mpa",
    ] {
        assert!(
            s[key].as_f64().is_some_and(|v| v > 0.0),
            "{key}: {}",
            s[key]
        );
    }
    assert_eq!(s["subsurface_resolved"], serde_json::Value::Bool(false));
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn bad_options_are_refused_by_name() {
    for (args, word) in [
        (vec!["--positions", "1"], "--positions"),
        (vec!["--worn-cycles", "-1"], "--worn-cycles"),
        (vec!["--density", "200x300x10"], "--density"),
        (vec!["--teeth", "2"], "--teeth"),
    ] {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_facegear"))
            .arg("stress")
            .args(&args)
            .args(["--out", "/nonexistent/facegear-stress-refused"])
            .output()
            .expect("run facegear");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{args:?} accepted");
        assert!(err.contains(word), "{args:?}: {err}");
    }
}

/// One member at a time (the stage's default: each member solved for its stresses on
/// its sector factor and interface matrix, built again) against both whole factors kept
/// from the curve to the stresses (the monolithic solve): the same model by two solves,
/// so the root stresses, their nodes and the peak positions agree to 1e-9 of the
/// largest, new and worn (after 15e7 cycles) at 6x16x2, new at 8x14x2.
#[test]
fn one_factor_at_a_time_gives_the_kept_factors_stresses() {
    use facegear::stiffness::FactorRetention;
    let d = drive();
    for (density, worn_cycles) in [((6, 16, 2), 15e7), ((8, 14, 2), 0.0)] {
        let mut s = settings(&d);
        s.mesh.density = MeshDensity {
            width: density.0,
            height: density.1,
            thickness: density.2,
        };
        s.worn_cycles = worn_cycles;
        let run = |retention| {
            FaceGearStress::compute_retaining(&d, &s, None, retention, &mut |_, _| {})
                .expect("stress")
        };
        let (released, kept) = (run(FactorRetention::Release), run(FactorRetention::Keep));
        let states = |r: &FaceGearStress| {
            let mut v = vec![r.new.clone()];
            v.extend(r.worn.clone());
            v
        };
        let (a, b) = (states(&released), states(&kept));
        assert_eq!(a.len(), 1 + usize::from(worn_cycles > 0.0), "{density:?}");
        for (x, y) in a.iter().zip(&b) {
            for (m, n) in [(&x.pinion, &y.pinion), (&x.face_gear, &y.face_gear)] {
                let top = n
                    .roots
                    .iter()
                    .flatten()
                    .map(|r| r.sigma1.abs())
                    .fold(0.0, f64::max);
                assert!(top > 20.0, "{density:?} {}: {top} MPa", n.name);
                assert_eq!(m.peak_position, n.peak_position, "{}", n.name);
                for (p, q) in m.roots.iter().flatten().zip(n.roots.iter().flatten()) {
                    assert_eq!((p.flank, p.node), (q.flank, q.node), "{}", n.name);
                    assert!(
                        (p.sigma1 - q.sigma1).abs() <= 1e-9 * top,
                        "{density:?} {} {}: {} vs {} MPa",
                        x.label,
                        n.name,
                        p.sigma1,
                        q.sigma1
                    );
                }
            }
        }
    }
}
