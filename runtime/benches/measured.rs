//! Raw measurements to benchmark parameters (Moore's method): reading and estimating with
//! first-order uncertainties Browser's raw file, and the plain values at other inputs that a
//! Monte Carlo sample needs.

use std::hint::black_box;

use bikedyn::params::measured::Measurements;
use criterion::{Criterion, criterion_group, criterion_main};

const BROWSER: &str = include_str!("../data/bicycleparameters/bicycles/Browser/RawData/BrowserMeasured.txt");
const RIGIDCL: &str = include_str!("../data/bicycleparameters/bicycles/Rigidcl/RawData/RigidclMeasured.txt");

fn measured_benches(c: &mut Criterion) {
    c.bench_function("raw measurements to parameters with uncertainties (Browser: parse and estimate)", |b| {
        b.iter(|| Measurements::parse(black_box(BROWSER), "BrowserMeasured.txt").unwrap().estimate().unwrap())
    });
    c.bench_function("raw measurements to parameters with uncertainties (Rigidcl: split fork, table heights)", |b| {
        b.iter(|| Measurements::parse(black_box(RIGIDCL), "RigidclMeasured.txt").unwrap().estimate().unwrap())
    });
    let browser = Measurements::parse(BROWSER, "BrowserMeasured.txt").unwrap();
    let values: Vec<f64> = browser.inputs().iter().map(|input| input.value).collect();
    c.bench_function("estimate alone (Browser, parsed)", |b| b.iter(|| black_box(&browser).estimate().unwrap()));
    c.bench_function("parameters_at: one Monte Carlo sample's parameters (Browser)", |b| {
        b.iter(|| browser.parameters_at(black_box(&values)).unwrap())
    });
}

criterion_group!(benches, measured_benches);
criterion_main!(benches);
