//! Nonlinear simulations of the benchmark bicycle: conservation of energy, the contact
//! constraint, agreement with the linear model for small motions, decay inside the stable
//! speed range and falls below it, and steady straight running as an exact solution.

use bikedyn::models;
use bikedyn::params::library;
use bikedyn::simulation::run::FallCause;
use bikedyn::simulation::{Equations, Loads, Settings, Start, Trajectory, simulate};
use nalgebra::DVector;

fn equations() -> Equations {
    Equations::new(models::find("whipple").expect("generated"), &library::benchmark()).expect("Whipple equations")
}

fn start(speed: f64, lean_rate: f64) -> Start {
    Start { speed, coordinates: vec![], speeds: vec![("lean_rate".into(), lean_rate)] }
}

fn run(speed: f64, lean_rate: f64, duration: f64, step: f64) -> Trajectory {
    simulate(&mut equations(), &start(speed, lean_rate), &Loads::default(), &Settings::new(duration, step))
        .expect("the simulation runs")
}

fn column<'a>(t: &'a Trajectory, name: &str) -> &'a [f64] {
    t.column(name).unwrap_or_else(|| panic!("column {name}"))
}

#[test]
fn energy_is_conserved_and_the_wheels_stay_on_the_ground() {
    let t = run(5.0, 0.5, 10.0, 0.01);
    let s = &t.summary;
    let drift = s.relative_energy_drift.expect("it moves");
    eprintln!(
        "5 m/s, lean rate 0.5 rad/s, 10 s at rtol {:e}, atol {:e}: |ΔE|/KE0 = {:.2e}, max contact height {:.2e} m, {} steps ({} rejected), {} evaluations",
        s.tolerances.relative,
        s.tolerances.absolute,
        drift,
        s.max_constraint_residual,
        s.statistics.accepted_steps,
        s.statistics.rejected_steps,
        s.statistics.evaluations
    );
    assert!(!s.fell_over);
    assert_eq!(column(&t, "t").len(), 1001);
    assert!(drift <= 1e-9, "relative energy drift {drift:.3e}");
    assert!(s.max_constraint_residual <= 1e-10, "contact residual {:.3e} m", s.max_constraint_residual);
    // The energy really moves between kinetic and potential: the check is not vacuous.
    let lean = column(&t, "lean");
    assert!(lean.iter().fold(0.0_f64, |m, x| m.max(x.abs())) > 0.05);
}

#[test]
fn small_motions_follow_the_linear_model() {
    let model = models::find("whipple").expect("generated");
    let form = models::canonical_form(model, &library::benchmark()).expect("parameters");
    for speed in [3.0, 5.0, 7.0] {
        let t = run(speed, 1e-4, 3.0, 0.01);
        let a = form.state_matrix(speed).expect("regular M");
        let x0 = DVector::from_vec(vec![0.0, 0.0, 1e-4, 0.0]);
        for (k, name) in [(0, "lean"), (1, "steer")] {
            let nonlinear = column(&t, name);
            let linear: Vec<f64> = column(&t, "t").iter().map(|&time| ((&a * time).exp() * &x0)[k]).collect();
            let peak = linear.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
            let worst = nonlinear.iter().zip(&linear).fold(0.0_f64, |m, (n, l)| m.max((n - l).abs()));
            eprintln!("{speed} m/s {name}: max |nonlinear − linear| / max |linear| = {:.2e}", worst / peak);
            assert!(worst <= 1e-3 * peak, "{speed} m/s {name}: {worst:.3e} vs peak {peak:.3e}");
        }
    }
}

#[test]
fn perturbations_decay_inside_the_stable_range() {
    let t = run(5.0, 0.5, 15.0, 0.01);
    assert!(!t.summary.fell_over);
    for name in ["lean", "steer", "lean_rate", "steer_rate"] {
        let values = column(&t, name);
        let peak = values.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        let last = values.last().expect("samples").abs();
        eprintln!("5 m/s {name}: peak {peak:.3e}, at 15 s {last:.3e} ({:.2} %)", 100.0 * last / peak);
        assert!(last < 0.01 * peak, "{name}: {last:.3e} at 15 s, peak {peak:.3e}");
    }
}

#[test]
fn the_bicycle_falls_well_below_the_weave_speed() {
    let t = run(3.0, 0.5, 10.0, 0.01);
    let s = &t.summary;
    eprintln!("3 m/s: fell over {} at {:?} s", s.fell_over, s.fall_time);
    assert!(s.fell_over);
    let fall = s.fall_time.expect("a fall time");
    assert!(fall < 5.0, "fell at {fall} s");
    // The series ends with the fall, and never shows a lean or steer beyond its limit.
    assert_eq!(column(&t, "t").last(), Some(&fall));
    assert_eq!(s.end_time, fall);
    assert!(column(&t, "lean").iter().all(|x| x.abs() <= s.fall_lean * (1.0 + 1e-9) && x.is_finite()));
    assert!(column(&t, "steer").iter().all(|x| x.abs() <= s.steer_limit * (1.0 + 1e-9) && x.is_finite()));
    let (lean, steer) = (column(&t, "lean").last().expect("a sample"), column(&t, "steer").last().expect("a sample"));
    let at_limit = match s.fall_cause {
        Some(FallCause::Lean) => (lean.abs() - s.fall_lean).abs(),
        Some(FallCause::Steer) => (steer.abs() - s.steer_limit).abs(),
        other => panic!("fall cause {other:?}"),
    };
    assert!(at_limit <= 1e-9, "the last sample is {at_limit:.3e} rad from the limit");
}

#[test]
fn steady_straight_running_is_an_exact_solution() {
    let speed = 4.5;
    let t = run(speed, 0.0, 10.0, 0.05);
    for name in ["lean", "steer", "pitch", "yaw", "lean_rate", "steer_rate", "y"] {
        let worst = column(&t, name).iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        assert!(worst <= 1e-12, "{name} reached {worst:.3e}");
    }
    let worst = column(&t, "speed").iter().fold(0.0_f64, |m, v| m.max((v - speed).abs()));
    assert!(worst <= 1e-12, "speed changed by {worst:.3e} m/s");
    // It moves forward at the speed.
    let x = column(&t, "x").last().expect("samples");
    assert!((x - speed * 10.0).abs() <= 1e-9, "x(10 s) = {x}");
}

#[test]
fn random_bicycles_from_random_starts_keep_energy_and_contact() {
    use bikedyn::ParameterSet;
    use bikedyn_tests::appendix_a::BenchmarkParameters;
    use bikedyn_tests::random_parameters::draws;
    use rand::rngs::Xoshiro256PlusPlus;
    use rand::{RngExt, SeedableRng};

    let base = BenchmarkParameters::meijaard2007().expect("benchmark parameters");
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(0x5111_2008);
    let (mut worst_drift, mut worst_contact, mut falls) = (0.0_f64, 0.0_f64, 0);
    for (k, p) in draws(&base, 30, 0xb1c_4c1e).expect("valid base").iter().enumerate() {
        let mut set = ParameterSet::new(format!("random set {k}"));
        for (name, value) in p.to_pairs() {
            set.set(name, value);
        }
        let start = Start {
            speed: rng.random_range(0.5..8.0),
            coordinates: vec![
                ("lean".into(), rng.random_range(-0.3..0.3)),
                ("steer".into(), rng.random_range(-0.3..0.3)),
            ],
            speeds: vec![
                ("lean_rate".into(), rng.random_range(-0.5..0.5)),
                ("steer_rate".into(), rng.random_range(-0.5..0.5)),
            ],
        };
        let mut eq = Equations::new(models::find("whipple").expect("generated"), &set).expect("equations");
        let t = simulate(&mut eq, &start, &Loads::default(), &Settings::new(4.0, 0.01))
            .unwrap_or_else(|e| panic!("random set {k} from {start:?}: {e}"));
        let s = &t.summary;
        let drift = s.relative_energy_drift.expect("it moves");
        assert!(drift <= 1e-8, "random set {k} from {start:?}: relative energy drift {drift:.3e}");
        assert!(
            s.max_constraint_residual <= 1e-10,
            "random set {k}: contact height {:.3e} m",
            s.max_constraint_residual
        );
        assert!(t.columns.iter().all(|c| c.values.iter().all(|x| x.is_finite())), "random set {k}: a non-finite value");
        worst_drift = worst_drift.max(drift);
        worst_contact = worst_contact.max(s.max_constraint_residual);
        falls += usize::from(s.fell_over);
    }
    eprintln!(
        "30 random bicycles and starts: {falls} fell; worst |ΔE|/KE0 {worst_drift:.2e}, contact height {worst_contact:.2e} m"
    );
}
