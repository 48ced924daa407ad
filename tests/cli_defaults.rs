//! Issue 31 item 2: the command line's defaults and limits are the library's. Each
//! face-gear command parsed from a bare command line (clap's default literals) against
//! the `Default` (or `new`) of the options the library runs with, so that a default
//! changed on one side only fails here; and an out-of-range TCA option refused by the
//! library (`FaceGearAnalysis::tca`) as by the command line, with the same limit,
//! before any work.

mod common;
use clap::Parser;
use facegear::analysis::options::TcaOptions;
use facegear::analysis::{DynamicsSettings, FaceGearAnalysis, LoadedContactOptions, WearSettings};
use facegear::cli::{Cli, Command, IntegratorArg};
use facegear::dynamics::Integrator;

fn parse(args: &[&str]) -> Command {
    Cli::try_parse_from(std::iter::once("facegear").chain(args.iter().copied()))
        .unwrap()
        .command
}

#[test]
fn tca_defaults_are_the_library_options() {
    let Command::Tca(a) = parse(&["tca"]) else {
        panic!("tca")
    };
    assert_eq!(a.tca.options().unwrap(), TcaOptions::default());
}

#[test]
fn wear_defaults_are_the_library_settings() {
    let Command::Wear(a) = parse(&["wear"]) else {
        panic!("wear")
    };
    assert_eq!(a.settings().unwrap(), WearSettings::default());
}

#[test]
fn ltca_defaults_are_the_library_options() {
    let Command::Ltca(a) = parse(&["ltca"]) else {
        panic!("ltca")
    };
    let o = LoadedContactOptions::default();
    assert_eq!(a.positions, o.ltca.positions);
    assert_eq!(a.grid, format!("{}x{}", o.ltca.grid.0, o.ltca.grid.1));
    assert_eq!(a.teeth, o.mesh.teeth);
    assert_eq!(a.density, o.mesh.density);
    assert_eq!(a.worn_cycles, o.worn_cycles);
    assert_eq!(a.torque_nm, None);
}

#[test]
fn dynamics_defaults_are_the_library_settings() {
    let Command::Dynamics(a) = parse(&["dynamics"]) else {
        panic!("dynamics")
    };
    let s = DynamicsSettings::new(&common::seed_drive());
    assert_eq!(a.worn_cycles, s.worn_cycles);
    assert!(a.torque_nm.is_empty() && s.torques.is_empty());
    assert_eq!(a.seconds, s.response.seconds);
    assert_eq!(a.transient_seconds, s.response.transient_seconds);
    assert_eq!(a.steps_per_mesh, s.response.steps_per_mesh);
    assert_eq!(a.steps_per_mesh, s.motion.steps_per_mesh);
    assert_eq!(
        (a.integrator, s.response.integrator),
        (IntegratorArg::Rk4, Integrator::Rk4)
    );
    assert_eq!(a.section_revolutions, s.motion.revolutions);
    assert_eq!(
        a.section_transient_revolutions,
        s.motion.transient_revolutions
    );
    assert_eq!(a.stiffness_source, s.stiffness_source);
    assert_eq!(a.wear_excitation, s.wear_excitation);
}

#[test]
fn the_library_refuses_the_tca_options_the_cli_refuses() {
    let analysis = FaceGearAnalysis::default_pair().unwrap();
    for (field, options, flag, value, limit) in [
        (
            "positions",
            TcaOptions {
                positions: 5000,
                ..Default::default()
            },
            "--positions",
            "5000",
            "2001",
        ),
        (
            "approach",
            TcaOptions {
                approach: 2.0,
                ..Default::default()
            },
            "--approach",
            "2",
            "1 mm",
        ),
    ] {
        let clock = std::time::Instant::now();
        let e = analysis.tca(&options).unwrap_err().to_string();
        assert!(clock.elapsed().as_secs_f64() < 0.1, "refused after work");
        assert!(e.contains(field) && e.contains(limit), "{e}");
        let tmp = tempfile::tempdir().unwrap();
        let out = tmp.path().join("tca");
        let o = common::facegear(&["tca", flag, value, "--out", out.to_str().unwrap()]);
        assert!(!o.status.success());
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(flag) && err.contains(limit), "{err}");
        assert!(!out.exists());
    }
}
