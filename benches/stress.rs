//! The face-gear stress stage (`facegear stress`, new flanks only): the curve, then each
//! member solved for its stresses at 20 positions, one member at a time on its sectors
//! (the stage's default, `FactorRetention::Release`), against both members factored
//! whole and kept (`FactorRetention::Keep`, the monolithic route, as the baseline of the
//! same go). Five teeth per member at the density `FACEGEAR_BENCH_DENSITY` (default
//! 12x21x3; at the seed's 51x81x4 one iteration takes minutes, see the README's figures
//! measured with `benches/peak_memory.py`).

use criterion::{Criterion, criterion_group, criterion_main};
use facegear::analysis::FaceGearStress;
use facegear::mesh::MeshDensity;
use facegear::samples;
use facegear::stiffness::FactorRetention;
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let drive = samples::face_gear_drive();
    let density = std::env::var("FACEGEAR_BENCH_DENSITY").unwrap_or_else(|_| "12x21x3".into());
    let Ok(density) = density.parse::<MeshDensity>() else {
        return;
    };
    let mut settings = FaceGearStress::settings(&drive);
    settings.mesh.density = density;
    settings.worn_cycles = 0.0;
    let mut g = c.benchmark_group("stress");
    g.sample_size(10);
    for (name, retention) in [
        ("baseline_whole_factors_kept", FactorRetention::Keep),
        ("sectors_one_member_at_a_time", FactorRetention::Release),
    ] {
        g.bench_function(name, |b| {
            b.iter(|| {
                black_box(
                    FaceGearStress::compute_retaining(
                        &drive,
                        &settings,
                        None,
                        retention,
                        &mut |_, _| {},
                    )
                    .ok(),
                )
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
