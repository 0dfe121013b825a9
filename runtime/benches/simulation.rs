//! The nonlinear equations of motion: one right-hand side (generated evaluators and the
//! constraint elimination) and a whole simulation.

use std::hint::black_box;

use bikedyn::models;
use bikedyn::params::library;
use bikedyn::simulation::{Equations, Loads, Settings, Start, simulate};
use criterion::{Criterion, criterion_group, criterion_main};

fn equations() -> Equations {
    Equations::new(models::find("whipple").expect("generated"), &library::benchmark()).expect("Whipple equations")
}

/// A leaned, steered, moving state away from every symmetry.
fn state(equations: &mut Equations) -> (Vec<f64>, Vec<f64>) {
    let start = Start {
        speed: 5.0,
        coordinates: vec![("lean".into(), 0.1), ("steer".into(), 0.05)],
        speeds: vec![("lean_rate".into(), 0.3), ("steer_rate".into(), -0.2)],
    };
    let s = start.state(equations).expect("reachable");
    (s.coordinates, s.speeds)
}

fn right_hand_side(c: &mut Criterion) {
    let mut eq = equations();
    let (q, u) = state(&mut eq);
    let inputs = [0.0, 0.0];
    c.bench_function("whipple nonlinear right-hand side (constraints, dynamics, elimination)", |b| {
        b.iter(|| eq.rates(black_box(&q), black_box(&u), black_box(&inputs)).expect("regular").accelerations[0])
    });
    let p: [f64; 26] = eq.parameters().try_into().expect("26 parameters");
    let q: [f64; 6] = q.as_slice().try_into().expect("6 coordinates");
    let all_speeds = eq.rates(&q, &u, &inputs).expect("regular").speeds.clone();
    let u6: [f64; 6] = all_speeds.as_slice().try_into().expect("6 speeds");
    c.bench_function("whipple generated velocity constraints A(q)", |b| {
        b.iter(|| generated::whipple::velocity_constraints(black_box(&p), black_box(&q)))
    });
    c.bench_function("whipple generated dynamics M, f, b, contact velocity", |b| {
        b.iter(|| generated::whipple::dynamics(black_box(&p), black_box(&q), black_box(&u6), black_box(&inputs)))
    });
    // The right-hand side's generated part alone: the dependent speeds handed back as known.
    let independent: [f64; 3] = u.as_slice().try_into().expect("3 independent speeds");
    let dependent: [f64; 3] = all_speeds[3..].try_into().expect("3 dependent speeds");
    c.bench_function("whipple generated constraints and dynamics in one pass", |b| {
        b.iter(|| {
            generated::whipple::motion(
                black_box(&p),
                black_box(&q),
                black_box(&independent),
                black_box(&inputs),
                |_| Some(black_box(dependent)),
            )
        })
    });
}

fn ten_seconds(c: &mut Criterion) {
    let mut eq = equations();
    let start = Start { speed: 5.0, coordinates: vec![], speeds: vec![("lean_rate".into(), 0.5)] };
    let settings = Settings::new(10.0, 0.01);
    c.bench_function("whipple 10 s simulation at 5 m/s, output every 0.01 s (default tolerances)", |b| {
        b.iter(|| simulate(&mut eq, black_box(&start), &Loads::default(), &settings).expect("runs").summary.end_time)
    });
}

criterion_group!(benches, right_hand_side, ten_seconds);
criterion_main!(benches);
