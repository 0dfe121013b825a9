//! Timing of the critical speeds' uncertainty: the first order (the budget is
//! 100 µs for both speeds) and a Monte Carlo run of 10 000 samples (1 s), for a measured
//! bicycle's `±` parameters and for its raw measurements.

use std::hint::black_box;

use bikedyn::params::library;
use bikedyn::params::measured::Measurements;
use bikedyn::uncertainty::{MonteCarlo, UncertainInputs};
use bikedyn::{Design, models};
use criterion::{Criterion, criterion_group, criterion_main};

fn uncertainty_benches(c: &mut Criterion) {
    let model = models::find(models::DEFAULT_MODEL).unwrap();
    let browser = library::bicycle("Browser").unwrap();
    let independent = UncertainInputs::from_parameter_set(model, &browser).unwrap();
    let raw =
        concat!(env!("CARGO_MANIFEST_DIR"), "/data/bicycleparameters/bicycles/Browser/RawData/BrowserMeasured.txt");
    let measured = UncertainInputs::from_measurements(Measurements::from_file(raw.as_ref()).unwrap()).unwrap();
    let design = Design::new(model, browser).unwrap();
    let mut group = c.benchmark_group("uncertainty");
    for (name, inputs) in [("± parameters", &independent), ("raw measurements", &measured)] {
        let covariance = inputs.covariance();
        group.bench_function(format!("first order, both critical speeds, {name}"), |b| {
            b.iter(|| design.critical_speed_uncertainty(black_box(&covariance), 20.0).unwrap())
        });
    }
    group.bench_function("sensitivities of both critical speeds alone (the critical speeds included)", |b| {
        b.iter(|| black_box(&design).critical_speed_sensitivities(20.0).unwrap())
    });
    group.sample_size(10);
    for (name, inputs) in [("± parameters", &independent), ("raw measurements", &measured)] {
        let plan = MonteCarlo { samples: 10_000, seed: 1 };
        group.bench_function(format!("Monte Carlo, 10 000 samples, {name}"), |b| {
            b.iter(|| design.monte_carlo(black_box(inputs), plan, 20.0, &|| {}).unwrap())
        });
    }
    group.finish();
}

criterion_group!(benches, uncertainty_benches);
criterion_main!(benches);
