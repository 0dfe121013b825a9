//! Timing of the stability analysis on the published benchmark bicycle (n = 2) and on a
//! three-coordinate variant.

use std::hint::black_box;

use bikedyn::CanonicalForm;
use bikedyn::analysis::{CharacteristicPolynomial, DEFAULT_MAX_SPEED, eigenvalues};
use criterion::{Criterion, criterion_group, criterion_main};

#[path = "../src/analysis/test_data.rs"]
mod test_data;

fn eigenvalue_benches(c: &mut Criterion) {
    let benchmark = test_data::benchmark_form();
    let polynomial = CharacteristicPolynomial::new(&benchmark).unwrap();
    c.bench_function("eigenvalues at 5 m/s, prepared polynomial (n = 2)", |b| {
        b.iter(|| polynomial.eigenvalues(black_box(5.0)))
    });
    c.bench_function("eigenvalues at 5 m/s from the canonical form (n = 2)", |b| {
        b.iter(|| eigenvalues(black_box(&benchmark), black_box(5.0)))
    });
    let speeds: Vec<f64> = (0..1000).map(|i| 0.01 * i as f64).collect();
    c.bench_function("eigenvalues at 1000 speeds, 0 to 10 m/s, each alone (n = 2)", |b| {
        b.iter(|| speeds.iter().map(|&v| polynomial.eigenvalues(v)).collect::<Vec<_>>())
    });
    c.bench_function("eigenvalues at 1000 speeds, 0 to 10 m/s, as a sweep (n = 2)", |b| {
        b.iter(|| polynomial.sweep(black_box(&speeds)))
    });

    let extended = CharacteristicPolynomial::new(&test_data::with_extra_coordinate(benchmark, 0.3)).unwrap();
    c.bench_function("eigenvalues at 5 m/s, prepared polynomial (n = 3)", |b| {
        b.iter(|| extended.eigenvalues(black_box(5.0)))
    });
}

fn stability_benches(c: &mut Criterion) {
    let benchmark = test_data::benchmark_form();
    c.bench_function("stability on 0 to 20 m/s from the canonical form (n = 2)", |b| {
        b.iter(|| bikedyn::analysis::stability(black_box(&benchmark), DEFAULT_MAX_SPEED))
    });
    let extended = test_data::with_extra_coordinate(benchmark, 0.3);
    c.bench_function("stability on 0 to 20 m/s from the canonical form (n = 3)", |b| {
        b.iter(|| bikedyn::analysis::stability(black_box(&extended), DEFAULT_MAX_SPEED))
    });
}

/// The one entry point: validation against the model's description, the canonical form and
/// the characteristic polynomial, and with the critical speeds, what each point of a sweep
/// or of an inverse design costs.
fn design_benches(c: &mut Criterion) {
    let model = bikedyn::models::find(bikedyn::models::DEFAULT_MODEL).unwrap();
    let set = bikedyn::params::library::benchmark();
    c.bench_function("Design::new: validate, canonical form, polynomial (Whipple)", |b| {
        b.iter(|| bikedyn::Design::new(model, black_box(set.clone())).unwrap())
    });
    c.bench_function("Design::new and stability on 0 to 20 m/s (Whipple)", |b| {
        b.iter(|| bikedyn::Design::new(model, black_box(set.clone())).unwrap().stability(DEFAULT_MAX_SPEED).unwrap())
    });
    c.bench_function("params::validate alone (Whipple)", |b| {
        b.iter(|| bikedyn::params::validate(model, black_box(&set), bikedyn::params::Strictness::Lenient).unwrap())
    });
}

criterion_group!(benches, eigenvalue_benches, stability_benches, design_benches);
criterion_main!(benches);
