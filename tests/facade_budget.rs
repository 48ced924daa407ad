//! Issues 31 and 33: a Rust caller of `FaceGearAnalysis` is held to the same budget
//! and ranges as the command line, refused before any work with the same message (the
//! command line only renames the field to its option).

use facegear::analysis::budget::set_max_memory_gb;
use facegear::analysis::{
    AnalysisError, CylindricalStiffnessReport, FaceGearAnalysis, GeometryOptions,
    LoadedContactOptions, SettingError, StiffnessMethod,
};
use facegear::gear_data::CylindricalPair;
use facegear::tca::TcaOptions;
use std::time::{Duration, Instant};

fn cli_error(args: &[&str]) -> String {
    let dir = tempfile::tempdir().unwrap();
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_facegear"))
        .args(args)
        .arg("--out")
        .arg(dir.path().join("out"))
        .output()
        .unwrap();
    assert!(!o.status.success());
    String::from_utf8_lossy(&o.stderr).trim().to_string()
}

/// One test, in order: the budget is the process's.
#[test]
fn the_facade_refuses_as_the_command_line_before_any_work() {
    let a = FaceGearAnalysis::default_pair().unwrap();
    // A torque past the line-load cap (4950 N m on the seed).
    let mut o = LoadedContactOptions::default();
    o.ltca.torque = 1e15;
    let t = Instant::now();
    let e = a.loaded_contact(&o).unwrap_err();
    assert!(t.elapsed() < Duration::from_secs(2), "{:?}", t.elapsed());
    let AnalysisError::Setting(SettingError::Real { field, max, .. }) = &e else {
        panic!("{e}");
    };
    assert_eq!((*field, *max), ("ltca.torque", 4950.0));
    let cli = cli_error(&["ltca", "--torque-nm", "1e12"]);
    let library = e.to_string().replace("ltca.torque", "--torque-nm");
    assert_eq!(cli, format!("error: {library}"));

    // The memory budget: 10 MB holds no 3-tooth 12x21x3 LTCA (112 MB).
    set_max_memory_gb(Some(0.01)).unwrap();
    let t = Instant::now();
    let e = a
        .loaded_contact(&LoadedContactOptions::default())
        .unwrap_err();
    assert!(t.elapsed() < Duration::from_secs(2), "{:?}", t.elapsed());
    assert!(
        matches!(&e, AnalysisError::Setting(SettingError::Memory { .. })),
        "{e}"
    );
    let m = e.to_string();
    assert!(m.contains("10.0 MB") && m.contains("max_memory_gb"), "{m}");
    let cli = cli_error(&["ltca", "--max-memory-gb", "0.01"]);
    let library = m
        .replace("`mesh.density`", "--density")
        .replace("`mesh.teeth`", "--teeth")
        .replace("max_memory_gb", "--max-memory-gb");
    assert_eq!(cli, format!("error: command line: {library}"));

    // The stages without FE meshes have estimates too (issue 33): a geometry grid of
    // 401 x (321 + 128 + 6) points (1500 bytes each, 274 MB), a 2001-position TCA (2500
    // bytes each, 5.0 MB against 1 MB) and 100,000 K(t) samples of 2 spur wear states
    // (160 bytes each, 32 MB).
    let mut g = GeometryOptions::default();
    (g.density.across, g.density.flank, g.density.fillet) = (401, 321, 128);
    let t = Instant::now();
    let e = a.geometry(&g).unwrap_err();
    assert!(t.elapsed() < Duration::from_secs(1), "{:?}", t.elapsed());
    let m = e.to_string();
    assert!(m.contains("274 MB") && m.contains("10.0 MB"), "{m}");
    let cli = cli_error(&[
        "geometry",
        "--across",
        "401",
        "--flank-points",
        "321",
        "--fillet-points",
        "128",
        "--max-memory-gb",
        "0.01",
    ]);
    assert!(
        cli.contains("274 MB") && cli.contains("--max-memory-gb"),
        "{cli}"
    );
    let pair = CylindricalPair::default_pair().unwrap();
    let method = StiffnessMethod::PotentialEnergy;
    let e = CylindricalStiffnessReport::compute(&pair, method, &[0.0, 1e6], 100_000).unwrap_err();
    assert!(e.to_string().contains("32.0 MB"), "{e}");
    set_max_memory_gb(Some(0.001)).unwrap();
    let tca = TcaOptions {
        positions: 2001,
        ..Default::default()
    };
    let e = a.tca(&tca).unwrap_err();
    let m = e.to_string();
    assert!(m.contains("5.00 MB") && m.contains("1.00 MB"), "{m}");
    set_max_memory_gb(None).unwrap();
    // Within the default budget the same TCA runs.
    assert_eq!(a.tca(&tca).unwrap().positions.len(), 2001);
}
