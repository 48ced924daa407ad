//! TCA of a whole path of contact (200 positions) with misalignment, against a
//! baseline run in the same go: one face-gear surface point generated with its second
//! derivatives (the unit of work inside every Newton iteration). The same path at 41
//! and 2001 positions gives the cost of an added position, (t2001 - t41) / 1960
//! (issue 34: under 5 us, goal 2 us).

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use facegear::geometry::curve::Side;
use facegear::samples;
use facegear::tca::{Misalignment, TcaOptions, run_tca};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let drive = samples::face_gear_drive();
    let options = TcaOptions {
        misalignment: Misalignment {
            offset: 0.06,
            face_gear_axial: 0.15,
            shaft_angle: 0.05f64.to_radians(),
            pinion_axial: 0.0,
        },
        positions: 200,
        ..Default::default()
    };
    let mut g = c.benchmark_group("tca_cycle");
    g.throughput(Throughput::Elements(200));
    g.bench_function("misaligned_path_200_positions", |b| {
        b.iter(|| black_box(run_tca(&drive, &options).unwrap()))
    });
    for positions in [41, 2001] {
        let options = TcaOptions {
            positions,
            ..options
        };
        g.throughput(Throughput::Elements(positions as u64));
        g.bench_function(format!("misaligned_path_{positions}_positions"), |b| {
            b.iter(|| black_box(run_tca(&drive, &options).unwrap()))
        });
    }
    g.throughput(Throughput::Elements(1));
    let face = drive.face_gear_involute(Side::MinusX);
    g.bench_function("baseline_one_face_gear_point", |b| {
        b.iter(|| black_box(face.generate(black_box(241.0), black_box(0.47)).unwrap()))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
