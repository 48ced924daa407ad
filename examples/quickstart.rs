//! The face-gear pipeline from a program: geometry, TCA, the loaded wear life, the worn
//! meshes and the mesh stiffness, new against worn, on the embedded default pair.
//!
//! `cargo run --release --example quickstart` (about a minute).

use facegear::analysis::{FaceGearAnalysis, GeometryOptions, StiffnessSettings, WearLifeOptions};
use facegear::mesh::{mesh_face_gear, mesh_pinion};
use facegear::tca::TcaOptions;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let analysis = FaceGearAnalysis::default_pair()?;
    let d = analysis.drive();
    let geometry = analysis.geometry(&GeometryOptions::default())?;
    println!(
        "L1 {:.3} mm, L2 {:.3} mm, meshing residual {:.1e}",
        d.l1.radius, d.l2.radius, geometry.max_meshing_residual
    );

    let tca = analysis.tca(&TcaOptions::default())?;
    println!(
        "TCA: {} positions, path limits {} .. {}",
        tca.positions.len(),
        tca.start_limit.name(),
        tca.end_limit.name()
    );

    // The wear life on the loaded contact, to 1e7 pinion revolutions.
    let life = analysis.wear_life(&WearLifeOptions::at_cycles(vec![1e7]), &mut |_, _| {})?;
    let worn = &life.snapshots.last().ok_or("no wear snapshot")?.map;
    println!(
        "wear after 1e7 cycles: pinion {:.2} um, face gear {:.2} um",
        worn.pinion.max_depth() * 1e3,
        worn.face_gear.max_depth() * 1e3
    );

    // The worn members as hexahedral meshes (the FE decks and exports start here).
    let mut stiffness = StiffnessSettings::new(d);
    stiffness.mesh.density = "12x21x3".parse()?;
    stiffness.mesh.teeth = 3;
    let pinion = mesh_pinion(d, &stiffness.mesh, worn)?;
    let face_gear = mesh_face_gear(d, &stiffness.mesh, worn)?;
    println!(
        "worn meshes: {} + {} nodes",
        pinion.nodes.len(),
        face_gear.nodes.len()
    );

    // k_m(t), new against worn (the wear life above is reused).
    stiffness.worn_cycles = 1e7;
    let k = analysis.stiffness(&stiffness, Some(&life), &mut |_, _| {})?;
    for run in std::iter::once(&k.new).chain(k.worn.as_ref()) {
        let facegear::math::SeriesStats {
            mean,
            min: lo,
            max: hi,
        } = run.curve.stats();
        println!(
            "{}: k_m mean {:.3e} N/m, amplitude {:.1} %",
            run.label,
            mean * 1e3,
            (hi - lo) / mean * 100.0
        );
    }
    Ok(())
}
