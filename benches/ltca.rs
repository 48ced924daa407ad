//! Face-gear LTCA: the model's set-up (FE factorization, grids, compliances), one
//! position after the model is built, new flanks and
//! with the pinion modified (`[pinion.modifications]`), and the whole
//! 15e7-cycle wear life on the default pair at the `run` density, beside the Hertz
//! wear life as the baseline of the same go.

use criterion::{Criterion, criterion_group, criterion_main};
use facegear::gear_data::{DEFAULT_PAIR_TOML, GearPair};
use facegear::geometry::FaceGearDrive;
use facegear::geometry::deviation::NewFlanks;
use facegear::geometry::modification::PinionModification;
use facegear::ltca::{LoadedLifeSettings, LtcaModel, run_loaded_wear};
use facegear::mesh::{mesh_face_gear, mesh_pinion};
use facegear::samples;
use facegear::tca::{TcaOptions, run_tca};
use facegear::wear::{WearOptions, run_wear};

/// Tip relief 10 um from 33 deg, root relief 10 um from 18 deg, lead crowning 10 um,
/// end relief 5 um over 4 mm.
const MODIFICATIONS: &str = "[pinion.modifications]
tip_relief_um = 10.0
tip_relief_start_roll_deg = 33.0
root_relief_um = 10.0
root_relief_start_roll_deg = 18.0
lead_crowning_um = 10.0
end_relief_um = 5.0
end_relief_length_mm = 4.0
";

fn bench(c: &mut Criterion) {
    let drive = samples::face_gear_drive();
    let settings = LoadedLifeSettings::default();
    let tca = run_tca(&drive, &TcaOptions::default()).unwrap();
    let pinion = mesh_pinion(&drive, &settings.mesh, &NewFlanks).unwrap();
    let face_gear = mesh_face_gear(&drive, &settings.mesh, &NewFlanks).unwrap();
    let mut options = settings.ltca;
    options.torque = drive.pair.pinion_torque();
    let model = LtcaModel::new(&drive, &tca, &pinion, &face_gear, &options).unwrap();
    let mut g = c.benchmark_group("ltca");
    g.sample_size(10);
    // The set-up: FE assembly and factorization of both members, the grids, the FE
    // compliance at their nodes; the half-space correction's entries are computed by
    // the first solve that uses them, so `one_position` below (after its first
    // iteration) times the solve alone.
    g.bench_function("setup", |b| {
        b.iter(|| LtcaModel::new(&drive, &tca, &pinion, &face_gear, &options).unwrap())
    });
    g.bench_function("one_position", |b| {
        b.iter(|| model.solve_position(0, &NewFlanks).unwrap())
    });
    // The same position with the pinion modified (tip and root relief, lead crowning,
    // end relief: every term of the deviation evaluated at every grid point): the
    // modification is only a deviation of the separations, so it must cost within
    // 10 % of the unmodified position.
    let modified = FaceGearDrive::try_new(
        &GearPair::from_toml_str(&format!("{DEFAULT_PAIR_TOML}\n{MODIFICATIONS}"), "modified")
            .unwrap(),
    )
    .unwrap();
    let modification = PinionModification::new(&modified);
    g.bench_function("one_position_modified", |b| {
        b.iter(|| model.solve_position(0, &modification).unwrap())
    });
    let wear = WearOptions::default();
    g.bench_function("wear_life_hertz_baseline", |b| {
        b.iter(|| run_wear(&drive, &wear, &mut |_, _| {}).unwrap())
    });
    g.bench_function("wear_life_loaded", |b| {
        b.iter(|| run_loaded_wear(&drive, &wear, &settings, &mut |_, _| {}).unwrap())
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
