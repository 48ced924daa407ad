//! The cantilever cross-checks of `fe_hex20` and `fe_native`: the beam (steel, length,
//! square section, tip load) and its Timoshenko deflection, the CalculiX deck tail after
//! the `*NODE` and `*ELEMENT` blocks, and running ccx on a deck.

use facegear::fe::{Dirichlet, NodalLoad};
use std::fmt::Write as _;

/// Young's modulus (MPa) and Poisson's ratio of the beam.
pub const E: f64 = 210_000.0;
pub const NU: f64 = 0.3;
/// Length, square section side (mm) and tip load (N).
pub const L: f64 = 100.0;
pub const H: f64 = 10.0;
pub const P: f64 = 100.0;

/// Timoshenko: P L^3 / (3 E I) + P L / (kappa G A), kappa = 10 (1 + nu) / (12 + 11 nu).
pub fn timoshenko() -> f64 {
    let i = H * H.powi(3) / 12.0;
    let g = E / (2.0 * (1.0 + NU));
    let kappa = 10.0 * (1.0 + NU) / (12.0 + 11.0 * NU);
    P * L.powi(3) / (3.0 * E * i) + P * L / (kappa * g * H * H)
}

/// Appends the cantilever deck after the mesh: the tip node set `TIP`, the elastic steel
/// on `EALL`, the clamp, the tip loads in z (written with `digits` decimals) and the
/// `*NODE PRINT` of the tip displacements.
pub fn write_cantilever_tail(
    s: &mut String,
    tip: &[NodalLoad],
    clamp: &[Dirichlet],
    (e, nu): (f64, f64),
    digits: usize,
) {
    s.push_str("*NSET, NSET=TIP\n");
    for l in tip {
        writeln!(s, "{},", l.node + 1).expect("write");
    }
    writeln!(s, "*MATERIAL, NAME=STEEL\n*ELASTIC\n{e:.6e}, {nu}").expect("write");
    s.push_str("*SOLID SECTION, ELSET=EALL, MATERIAL=STEEL\n*BOUNDARY\n");
    for b in clamp {
        writeln!(
            s,
            "{}, {}, {}",
            b.node + 1,
            b.component + 1,
            b.component + 1
        )
        .expect("write");
    }
    s.push_str("*STEP\n*STATIC\n*CLOAD\n");
    for l in tip {
        writeln!(s, "{}, 3, {:.*e}", l.node + 1, digits, l.force.z).expect("write");
    }
    s.push_str("*NODE PRINT, NSET=TIP\nU\n*END STEP\n");
}

/// Runs ccx on `deck` (as `beam.inp` in a temporary folder) and returns its `.dat`.
pub fn run_ccx(deck: &str) -> String {
    let dir = tempfile::tempdir().expect("tempdir");
    std::fs::write(dir.path().join("beam.inp"), deck).expect("deck");
    let out = std::process::Command::new("ccx")
        .arg("beam")
        .current_dir(dir.path())
        .output()
        .expect("ccx runs");
    assert!(
        out.status.success(),
        "ccx: {}",
        String::from_utf8_lossy(&out.stdout)
    );
    std::fs::read_to_string(dir.path().join("beam.dat")).expect(".dat")
}
