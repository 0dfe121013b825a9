//! The third model, `cargo_bike` (a load box fixed to the front frame, a child seat with a
//! child fixed to the rear frame), made from its spec alone: fixed bodies merged into the
//! frames they ride on by the parallel-axis theorem give the Whipple model exactly, and its
//! nonlinear motion conserves energy.

use bikedyn::params::ParamError;
use bikedyn::simulation::{Loads, Settings, Start, simulate};
use bikedyn::{Design, DesignError, ParameterSet, models};
use bikedyn_tests::appendix_a::BenchmarkParameters;
use bikedyn_tests::random_parameters::draws;
use bikedyn_tests::rigid_body::{Body, combine, tilted_box};
use rand::rngs::Xoshiro256PlusPlus;
use rand::{RngExt, SeedableRng};

const LOAD: [&str; 7] = ["mL", "xL", "zL", "ILxx", "ILyy", "ILzz", "ILxz"];
const CHILD: [&str; 7] = ["mC", "xC", "zC", "ICxx", "ICyy", "ICzz", "ICxz"];
const FRONT_FRAME: [&str; 7] = ["mH", "xH", "zH", "IHxx", "IHyy", "IHzz", "IHxz"];
const REAR_FRAME: [&str; 7] = ["mB", "xB", "zB", "IBxx", "IByy", "IBzz", "IBxz"];

fn body(set: &ParameterSet, names: [&str; 7]) -> Body {
    names.map(|name| set.get(name).unwrap_or_else(|| panic!("{name}")))
}

fn set_body(set: &mut ParameterSet, names: [&str; 7], body: Body) {
    for (name, value) in names.iter().zip(body) {
        set.set(*name, value);
    }
}

/// A random cargo bicycle: a random Whipple set plus a load box (5–60 kg, ahead of the
/// rear contact near the head tube) and a child (10–30 kg, over the rear wheel), each a
/// tilted box.
fn random_sets(n: usize, seed: u64) -> Vec<ParameterSet> {
    let base = BenchmarkParameters::meijaard2007().expect("benchmark parameters");
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
    draws(&base, n, seed)
        .expect("valid base")
        .into_iter()
        .enumerate()
        .map(|(k, whipple)| {
            let mut set = ParameterSet::new(format!("random cargo bicycle {k}"));
            for (name, value) in whipple.to_pairs() {
                set.set(name, value);
            }
            let mut solid = |mass: (f64, f64), x: (f64, f64), z: (f64, f64)| {
                let sides = [rng.random_range(0.2..0.7), rng.random_range(0.2..0.7), rng.random_range(0.2..0.7)];
                let centre = (rng.random_range(x.0..x.1), rng.random_range(z.0..z.1));
                tilted_box(rng.random_range(mass.0..mass.1), sides, centre, rng.random_range(-0.6..0.6))
            };
            let load = solid((5.0, 60.0), (0.6, 1.2), (-0.9, -0.3));
            let child = solid((10.0, 30.0), (-0.3, 0.2), (-1.3, -0.8));
            set_body(&mut set, LOAD, load);
            set_body(&mut set, CHILD, child);
            set
        })
        .collect()
}

/// The Whipple set with the load merged into the front frame and the child into the rear frame.
fn merged(set: &ParameterSet) -> ParameterSet {
    let mut whipple = set.clone();
    set_body(&mut whipple, FRONT_FRAME, combine(body(set, FRONT_FRAME), body(set, LOAD), 1.0));
    set_body(&mut whipple, REAR_FRAME, combine(body(set, REAR_FRAME), body(set, CHILD), 1.0));
    whipple
}

fn design(model: &str, set: ParameterSet) -> Result<Design, DesignError> {
    Design::new(models::find(model).expect("generated model"), set)
}

#[test]
fn merging_the_fixed_bodies_gives_the_whipple_model_on_100_random_sets() {
    let mut worst = 0.0_f64;
    for set in random_sets(100, 0xca_460) {
        let cargo = design("cargo_bike", set.clone()).expect("a valid cargo bicycle");
        let whipple = design("whipple", merged(&set)).expect("a valid merged bicycle");
        let (a, b) = (cargo.canonical(), whipple.canonical());
        for (name, x, y) in [("M", &a.m, &b.m), ("C1", &a.c1, &b.c1), ("K0", &a.k0, &b.k0), ("K2", &a.k2, &b.k2)] {
            let scale = y.abs().max().max(1.0);
            let difference = (x - y).abs().max() / scale;
            assert!(difference <= 1e-12, "{}: {name} differs by {difference:e} relative\n{x}\n{y}", set.source);
            worst = worst.max(difference);
        }
        // The added bodies really change the bicycle: the identity is not vacuous.
        let plain = design("whipple", set.clone()).expect("the set without its added bodies");
        assert!((plain.canonical().m[(0, 0)] - a.m[(0, 0)]).abs() > 1.0, "{}", set.source);
    }
    eprintln!("cargo_bike vs merged Whipple, 100 random sets: worst relative difference {worst:.2e}");
}

#[test]
fn energy_is_conserved_over_10_s() {
    let model = models::find("cargo_bike").expect("generated model");
    // The first random cargo bicycle that balances itself, pushed gently at the middle of its
    // self-stable range (a load high on the front frame narrows the range the push must stay
    // inside), so that it runs the whole 10 s.
    let (design, speed) = random_sets(20, 7)
        .into_iter()
        .find_map(|set| {
            let design = design("cargo_bike", set).expect("a valid cargo bicycle");
            let (low, high) = design.stability(20.0).expect("analysable").stable_range?;
            Some((design, 0.5 * (low + high.unwrap_or(low + 2.0))))
        })
        .expect("a self-stable cargo bicycle among 20");
    let mut equations = design.equations().expect("equations");
    let lean_rate = model.rate_of(model.roles.lean.expect("a lean role")).expect("a rate");
    let start = Start { speed, coordinates: vec![], speeds: vec![(lean_rate.to_string(), 0.1)] };
    let t = simulate(&mut equations, &start, &Loads::default(), &Settings::new(10.0, 0.01)).expect("runs");
    let drift = t.summary.relative_energy_drift.expect("it moves");
    eprintln!("{} at {speed:.3} m/s, lean rate 0.1 rad/s, 10 s: |ΔE|/KE0 = {drift:.2e}", design.source());
    assert!(!t.summary.fell_over && t.summary.end_time == 10.0, "{:?}", t.summary);
    assert!(drift <= 1e-9, "relative energy drift {drift:.3e}");
    assert!(t.summary.max_constraint_residual <= 1e-10, "{:?}", t.summary);
    // The motion is not trivial: the push leans it measurably.
    let lean = t.column(model.roles.lean.unwrap()).unwrap();
    assert!(lean.iter().fold(0.0_f64, |m, x| m.max(x.abs())) > 0.005);
}

#[test]
fn the_added_bodies_are_validated_by_their_spec_names() {
    let valid = random_sets(1, 11).remove(0);
    design("cargo_bike", valid.clone()).expect("valid");
    let refused = |name: &str, value: f64| {
        let mut set = valid.clone();
        set.set(name, value);
        match design("cargo_bike", set) {
            Err(DesignError::Parameters(ParamError::Invalid { parameter, expected, .. })) => (parameter, expected),
            other => panic!("{name} = {value}: expected a refusal, got {other:?}"),
        }
    };
    let (parameter, message) = refused("mL", -10.0);
    assert_eq!(parameter, "mL");
    assert!(message.contains("the load box mass must be > 0 kg"), "{message}");
    let ixx = valid.get("ILxx").unwrap();
    let (parameter, message) = refused("ILxz", 2.0 * ixx.max(valid.get("ILzz").unwrap()));
    assert_eq!(parameter, "ILxz");
    assert!(message.contains("the load box inertia tensor (ILxx, ILyy, ILzz, ILxz) is not positive semi-definite"));
    let (parameter, message) = refused("ICyy", -1.0);
    assert_eq!(parameter, "ICyy");
    assert!(message.contains("child and child seat inertia tensor"), "{message}");
}
