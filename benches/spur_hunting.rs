//! The spur LTCA over the hunting-tooth period and a staged wear life (seed 000's 28/56
//! pair from `geometry/spur-28-56-seed.toml`, 3 + 3 teeth 8x16x3 C3D8I, 20 positions a
//! mesh cycle, class-6 pitch errors; issue 8), against a baseline in the same run: one
//! mesh cycle of the single-cycle LTCA (`mesh_cycle`, 20 positions) on the same model.
//! - `hunting_period_ltca`: the 56 x 20 contact solves of one hunting period, the
//!   compliance matrices already assembled (`HuntingSetup`).
//! - `wear_life_1e8`: the wear life to 1e8 cycles (7 stages, an LTCA of the period
//!   each).
//! - `model_and_setup`: meshing, assembly, factorization of both gears and the 20
//!   compliance matrices.

use criterion::{Criterion, criterion_group, criterion_main};
use facegear::cylindrical::ltca::SpurLtcaOptions;
use facegear::cylindrical::spur_life::SpurLife;
use facegear::gear_data::CylindricalPair;
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let pair = CylindricalPair::spur_seed_pair().unwrap();
    let options = SpurLtcaOptions::default();
    let mut life = SpurLife::new(&pair, &options, 20, 1.0).unwrap();
    let stages = life.life(&pair, &[1e8], |_| {}).unwrap().reports[0].stages;
    println!("wear life to 1e8 cycles: {stages} stages");
    let mut g = c.benchmark_group("spur_hunting");
    g.sample_size(10);
    g.bench_function("baseline_single_cycle_ltca", |b| {
        b.iter(|| black_box(life.model.mesh_cycle(20).unwrap()))
    });
    g.bench_function("hunting_period_ltca", |b| {
        b.iter(|| {
            black_box(
                life.setup
                    .solve(&life.model, &life.gaps, life.setup.meshes)
                    .unwrap(),
            )
        })
    });
    g.bench_function("wear_life_1e8", |b| {
        b.iter(|| black_box(life.life(&pair, &[1e8], |_| {}).unwrap()))
    });
    g.bench_function("model_and_setup", |b| {
        b.iter(|| {
            black_box(
                SpurLife::new(&pair, &options, 20, 1.0)
                    .unwrap()
                    .setup
                    .meshes,
            )
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
