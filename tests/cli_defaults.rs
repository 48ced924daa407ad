//! Issue 31 item 2: the command line's defaults are the library's. Each face-gear
//! command parsed from a bare command line (clap's default literals) against the
//! `Default` (or `new`) of the options the library runs with, so that a default
//! changed on one side only fails here.

mod common;
use clap::Parser;
use facegear::analysis::options::TcaOptions;
use facegear::analysis::{DynamicsSettings, LoadedContactOptions, WearSettings};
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
