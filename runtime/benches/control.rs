//! Timing of rider feedback, frequency response and steady turns on the benchmark bicycle.

use std::hint::black_box;

use bikedyn::control::{FeedbackPath, log_spaced};
use bikedyn::params::library;
use bikedyn::{Design, models};
use criterion::{Criterion, criterion_group, criterion_main};

fn control_benches(c: &mut Criterion) {
    let model = models::find(models::DEFAULT_MODEL).unwrap();
    let design = Design::new(model, library::benchmark()).unwrap();
    let path = FeedbackPath::parse(model, "steer_torque/lean_rate").unwrap();
    c.bench_function("control: stabilising steer_torque/lean_rate gains at 10 km/h", |b| {
        b.iter(|| design.stabilising_gains(black_box(10.0 / 3.6), path))
    });
    let (lean, steer) = (model.lean_index().unwrap(), model.steer_index().unwrap());
    let frequencies = log_spaced(0.1, 100.0, 200).unwrap();
    c.bench_function("bode: steer torque to lean at 5 m/s, 200 frequencies", |b| {
        b.iter(|| design.transfer_function(black_box(5.0), steer, lean).unwrap().response(black_box(&frequencies)))
    });
    c.bench_function("turn: steady turn at lean 0.1, steer 0.05 with its eigenvalues", |b| {
        b.iter(|| design.steady_turn(black_box(0.1), black_box(0.05)).unwrap())
    });
}

criterion_group!(benches, control_benches);
criterion_main!(benches);
