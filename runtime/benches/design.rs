//! Timing of the inverse design on the nominal geometry: four inputs varied (the issue's
//! budget is one second), and one.

use std::hint::black_box;

use bikedyn::inverse_design::{DesignInput, Target, design};
use bikedyn::{geometry, models};
use criterion::{Criterion, criterion_group, criterion_main};

fn design_benches(c: &mut Criterion) {
    let model = models::find(models::DEFAULT_MODEL).unwrap();
    let nominal = geometry::nominal();
    let mut group = c.benchmark_group("design");
    // Each search takes a large fraction of a second: few samples suffice.
    group.sample_size(10);
    let cases = [
        ("four inputs, weave below 3.4 m/s", &DesignInput::ALL[..], Target::new(3.4, None)),
        ("four inputs, stable from 3.3 m/s to 5 m/s", &DesignInput::ALL[..], Target::new(3.3, Some(5.0))),
        ("four inputs, impossible (weave below 1 m/s)", &DesignInput::ALL[..], Target::new(1.0, None)),
        ("trail only, weave below 3.4 m/s", &[DesignInput::Trail][..], Target::new(3.4, None)),
    ];
    for (name, inputs, target) in cases {
        let target = target.unwrap();
        group.bench_function(name, |b| b.iter(|| design(model, black_box(&nominal), inputs, &target)));
    }
    group.finish();
}

criterion_group!(benches, design_benches);
criterion_main!(benches);
