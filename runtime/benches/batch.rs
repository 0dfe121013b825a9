//! One design of a `stability --batch` row after its cells are parsed: from a parameter
//! vector (validation by index, the canonical form into reused buffers, the characteristic
//! polynomial) to the critical speeds, beside the same through a parameter set and
//! `Design::new`; and from a geometry row (wheelbase and trail overriding the nominal
//! bicycle's) to the benchmark parameters and to the critical speeds. 64 designs a
//! iteration, the benchmark's parameters each scaled by a factor in [0.9, 1.1] as the batch
//! figures' random files are.

use std::hint::black_box;

use bikedyn::analysis::DEFAULT_MAX_SPEED;
use bikedyn::design::ParameterVectors;
use bikedyn::params::{Strictness, library};
use bikedyn::{Design, ParameterSet, geometry, models};
use criterion::{Criterion, criterion_group, criterion_main};

const DESIGNS: usize = 64;

/// A reproducible factor in [0.9, 1.1] for entry `k` (a multiplicative hash, no generator
/// state).
fn factor(k: usize) -> f64 {
    let hash = (k as u64 + 1).wrapping_mul(0x9E37_79B9_7F4A_7C15) >> 11;
    0.9 + 0.2 * (hash as f64 / (1u64 << 53) as f64)
}

fn batch_benches(c: &mut Criterion) {
    let model = models::find(models::DEFAULT_MODEL).unwrap();
    let benchmark = models::parameter_vector(model, &library::benchmark()).unwrap();
    let gravity = model.parameters.iter().position(|p| p.name == model.gravity).unwrap();
    let vectors: Vec<Vec<f64>> = (0..DESIGNS)
        .map(|d| {
            let n = benchmark.len();
            benchmark.iter().enumerate().map(|(k, &v)| if k == gravity { v } else { v * factor(d * n + k) }).collect()
        })
        .collect();
    let sets: Vec<ParameterSet> = vectors
        .iter()
        .map(|values| {
            let mut set = ParameterSet::new("the row");
            model.parameters.iter().zip(values).for_each(|(p, &v)| set.set_static(p.name, v));
            set
        })
        .collect();
    let mut designs = ParameterVectors::new(model, Strictness::Lenient, Default::default());

    let mut group = c.benchmark_group("batch");
    group.bench_function("64 parameter vectors to critical speeds (ParameterVectors)", |b| {
        b.iter(|| {
            vectors
                .iter()
                .filter_map(|values| {
                    let design = designs.design(black_box(values), "the row").ok()?;
                    design.polynomial.stability(DEFAULT_MAX_SPEED).ok()?.weave_speed
                })
                .sum::<f64>()
        })
    });
    group.bench_function("64 parameter vectors validated and their polynomials (ParameterVectors)", |b| {
        b.iter(|| vectors.iter().filter(|values| designs.design(black_box(values), "the row").is_ok()).count())
    });
    group.bench_function("64 parameter sets to critical speeds (Design::new)", |b| {
        b.iter(|| {
            sets.iter()
                .filter_map(|set| {
                    Design::new(model, black_box(set).clone()).ok()?.stability(DEFAULT_MAX_SPEED).ok()?.weave_speed
                })
                .sum::<f64>()
        })
    });

    let overrides = geometry::nominal().overrides(&["frame.wheelbase", "frame.trail"]).unwrap();
    let rows: Vec<[f64; 2]> = (0..DESIGNS)
        .map(|d| [0.95 + 0.15 * (factor(2 * d) - 0.9) / 0.2, 0.04 + 0.05 * (factor(2 * d + 1) - 0.9) / 0.2])
        .collect();
    group.bench_function("64 geometry rows to benchmark parameters (Overrides)", |b| {
        b.iter(|| rows.iter().filter(|row| overrides.benchmark_parameters(black_box(&row[..])).is_ok()).count())
    });
    group.bench_function("64 geometry rows to critical speeds", |b| {
        b.iter(|| {
            rows.iter()
                .filter_map(|row| {
                    let (values, _) = overrides.benchmark_parameters(black_box(&row[..])).ok()?;
                    let design = designs.design(&values, "the row").ok()?;
                    design.polynomial.stability(DEFAULT_MAX_SPEED).ok()?.weave_speed
                })
                .sum::<f64>()
        })
    });
    group.finish();
}

criterion_group!(benches, batch_benches);
criterion_main!(benches);
