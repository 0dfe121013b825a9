//! From geometry to stability: the benchmark parameters of the nominal bicycle of Moore &
//! Hubbard (2008), its stable speed range, and the four one-input sweeps of the paper's
//! trends (100 points each, on all cores as `bikedyn sweep` runs them).

use std::hint::black_box;

use bikedyn::analysis::DEFAULT_MAX_SPEED;
use bikedyn::inverse_design::geometry_stability;
use bikedyn::study::{Baseline, Study, Sweep};
use bikedyn::{geometry, models};
use criterion::{Criterion, criterion_group, criterion_main};

fn geometry_benches(c: &mut Criterion) {
    let model = models::find(models::DEFAULT_MODEL).unwrap();
    let nominal = geometry::nominal();
    c.bench_function("geometry to benchmark parameters (nominal bicycle)", |b| {
        b.iter(|| black_box(&nominal).benchmark_parameters().unwrap())
    });
    c.bench_function("geometry to stable range on 0 to 20 m/s (nominal bicycle)", |b| {
        b.iter(|| geometry_stability(model, black_box(&nominal)).unwrap())
    });

    // The ranges of docs/nominal-range.md.
    let sweeps = [
        ("frame.front_wheel_diameter", 0.40, 0.90),
        ("frame.head_tube_angle_deg", 65.0, 72.0),
        ("frame.trail", 0.005, 0.12),
        ("frame.wheelbase", 0.90, 1.30),
    ];
    let studies: Vec<(Study, Sweep)> = sweeps
        .iter()
        .map(|&(input, from, to)| {
            let study = Study::new(model, Baseline::Geometry(Box::new(nominal.clone())), input).unwrap();
            (study, Sweep::evenly_spaced(from, to, 100, DEFAULT_MAX_SPEED).unwrap())
        })
        .collect();
    c.bench_function("the four 100-point geometry sweeps (front wheel, head tube, trail, wheelbase)", |b| {
        b.iter(|| studies.iter().map(|(study, sweep)| study.run(sweep, || {}).len()).sum::<usize>())
    });
}

criterion_group!(benches, geometry_benches);
criterion_main!(benches);
