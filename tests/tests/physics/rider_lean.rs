//! The extended model `rider_lean` (the Whipple bicycle with a rider upper body leaning
//! about a hip roll axis, on a torsional spring and damper) against the Whipple model.

use bikedyn::analysis::CharacteristicPolynomial;
use bikedyn::params::library;
use bikedyn::{CanonicalForm, Design, ParameterSet, models};
use bikedyn_tests::rigid_body::combine;

/// The rider's upper body, split off the benchmark's rear frame B (mB = 85 kg at
/// (0.3, −0.9) m): 30 kg at (0.3, −1.2) m with its own inertia, hip axis at zP = −0.9 m.
struct UpperBody {
    m: f64,
    x: f64,
    z: f64,
    ixx: f64,
    iyy: f64,
    izz: f64,
    ixz: f64,
}

const UPPER: UpperBody = UpperBody { m: 30.0, x: 0.3, z: -1.2, ixx: 1.2, iyy: 1.2, izz: 0.4, ixz: 0.1 };
const HIP_HEIGHT: f64 = -0.9;

fn body_b(set: &ParameterSet) -> [f64; 7] {
    ["mB", "xB", "zB", "IBxx", "IByy", "IBzz", "IBxz"].map(|k| set.get(k).expect("benchmark parameter"))
}

fn set_body_b(set: &mut ParameterSet, b: [f64; 7]) {
    for (k, v) in ["mB", "xB", "zB", "IBxx", "IByy", "IBzz", "IBxz"].iter().zip(b) {
        set.set(*k, v);
    }
}

fn upper_array(u: &UpperBody, scale: f64) -> [f64; 7] {
    [u.m * scale, u.x, u.z, u.ixx * scale, u.iyy * scale, u.izz * scale, u.ixz * scale]
}

/// Parameters of the extended model: `lower` is the rear frame body B without the upper body.
fn extended(lower: [f64; 7], upper: [f64; 7], stiffness: f64, damping: f64) -> ParameterSet {
    let mut set = library::benchmark();
    set.source = "rider_lean test set".into();
    set_body_b(&mut set, lower);
    for (k, v) in ["mU", "xU", "zU", "IUxx", "IUyy", "IUzz", "IUxz"].iter().zip(upper) {
        set.set(*k, v);
    }
    set.set("zP", HIP_HEIGHT);
    set.set("kP", stiffness);
    set.set("cP", damping);
    set
}

fn form(model: &str, set: &ParameterSet) -> CanonicalForm {
    let model = models::find(model).expect("generated model");
    Design::new(model, set.clone()).expect("a physically valid, complete set").canonical().clone()
}

fn critical(form: &CanonicalForm) -> (f64, f64) {
    let s = CharacteristicPolynomial::new(form).and_then(|p| p.stability(20.0)).expect("analysable");
    (s.weave_speed.expect("a weave speed"), s.capsize_speed.expect("a capsize speed"))
}

#[test]
fn a_stiff_hip_converges_to_the_rigid_rider_like_one_over_k() {
    let benchmark = library::benchmark();
    let lower = combine(body_b(&benchmark), upper_array(&UPPER, 1.0), -1.0);
    let (weave, capsize) = critical(&form("whipple", &benchmark));
    let mut scaled_errors = Vec::new();
    for exponent in 3..=10 {
        let k = 10f64.powi(exponent);
        let (w, c) = critical(&form("rider_lean", &extended(lower, upper_array(&UPPER, 1.0), k, 50.0)));
        let error = (w - weave).abs().max((c - capsize).abs());
        eprintln!(
            "k = 1e{exponent} N m/rad: weave {w:.12} capsize {c:.12} m/s, |Δv| = {error:.3e}, k|Δv| = {:.6}",
            k * error
        );
        scaled_errors.push(k * error);
        if exponent == 10 {
            assert!(error <= 1e-6, "at k = 1e10 the critical speeds differ from the rigid rider's by {error:e} m/s");
        }
    }
    let last = &scaled_errors[scaled_errors.len() - 4..];
    let (lo, hi) = last.iter().fold((f64::MAX, f64::MIN), |(lo, hi), &x| (lo.min(x), hi.max(x)));
    assert!(hi / lo - 1.0 <= 0.05, "k·|Δv| over the last three decades varies by more than 5%: {last:?}");
}

#[test]
fn a_soft_hip_cannot_hold_the_upper_body_up() {
    let benchmark = library::benchmark();
    let lower = combine(body_b(&benchmark), upper_array(&UPPER, 1.0), -1.0);
    // Gravity's toppling stiffness of the upper body about the hip, m g h. Somewhat below it
    // the moving bicycle can still catch the upper body (steering into the fall), so the
    // check is well below it.
    let toppling = UPPER.m * benchmark.get("g").unwrap() * (HIP_HEIGHT - UPPER.z);
    let s = CharacteristicPolynomial::new(&form(
        "rider_lean",
        &extended(lower, upper_array(&UPPER, 1.0), 0.5 * toppling, 50.0),
    ))
    .and_then(|p| p.stability(20.0))
    .expect("analysable");
    assert!(
        s.stable_intervals.is_empty(),
        "with k = m g h / 2 = {:.1} N m/rad nothing is stable, got {:?}",
        0.5 * toppling,
        s.stable_intervals
    );
    let s = CharacteristicPolynomial::new(&form(
        "rider_lean",
        &extended(lower, upper_array(&UPPER, 1.0), 1.5 * toppling, 50.0),
    ))
    .and_then(|p| p.stability(20.0))
    .expect("analysable");
    assert!(!s.stable_intervals.is_empty(), "with k above m g h a stable range exists");
}

#[test]
fn a_vanishing_upper_body_leaves_the_whipple_eigenvalues_and_the_hip_mode() {
    let benchmark = library::benchmark();
    let epsilon = 1e-6;
    let upper = upper_array(&UPPER, epsilon);
    let (k, c) = (1.0, 1e-4);
    let rigid = {
        let mut set = benchmark.clone();
        set_body_b(&mut set, combine(body_b(&benchmark), upper, 1.0));
        form("whipple", &set)
    };
    let flexible = form("rider_lean", &extended(body_b(&benchmark), upper, k, c));
    // The hip joint alone: I λ² + c λ + (k − m g h) = 0, I about the hip axis.
    let h = HIP_HEIGHT - UPPER.z;
    let inertia = upper[3] + upper[0] * h * h;
    let stiffness = k - upper[0] * benchmark.get("g").unwrap() * h;
    let (re, im) = (-c / (2.0 * inertia), (stiffness / inertia - (c / (2.0 * inertia)).powi(2)).sqrt());
    for v in [0.0, 2.0, 4.29, 5.0, 8.0] {
        let whipple = CharacteristicPolynomial::new(&rigid).unwrap().eigenvalues(v);
        let mut all = CharacteristicPolynomial::new(&flexible).unwrap().eigenvalues(v);
        // The hip pair is the one with the largest imaginary part.
        all.sort_by(|a, b| a.1.abs().total_cmp(&b.1.abs()));
        let hip: Vec<_> = all.split_off(all.len() - 2);
        all.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
        for (g, w) in all.iter().zip(&whipple) {
            let error = (g.0 - w.0).abs().max((g.1 - w.1).abs());
            assert!(error <= 1e-8, "v = {v}: eigenvalue {g:?} vs Whipple {w:?} (error {error:.2e})");
        }
        for (hr, hi) in hip {
            assert!(
                (hr - re).abs() <= 1e-4 * im && (hi.abs() - im).abs() <= 1e-4 * im,
                "v = {v}: hip eigenvalue ({hr}, {hi}) vs the hip alone ({re}, ±{im})"
            );
        }
    }
}

/// A nonlinear simulation of `model` at 5 m/s from a 0.5 rad/s lean rate.
fn simulate(model: &str, set: &ParameterSet, duration: f64) -> bikedyn::simulation::Trajectory {
    use bikedyn::simulation::{Equations, Loads, Settings, Start};
    let mut equations = Equations::new(models::find(model).expect("generated"), set).expect("equations");
    let start = Start { speed: 5.0, coordinates: vec![], speeds: vec![("lean_rate".into(), 0.5)] };
    bikedyn::simulation::simulate(&mut equations, &start, &Loads::default(), &Settings::new(duration, 0.01))
        .expect("the simulation runs")
}

#[test]
fn the_nonlinear_hip_conserves_energy_without_damping_and_dissipates_it_with() {
    let lower = combine(body_b(&library::benchmark()), upper_array(&UPPER, 1.0), -1.0);
    let free = simulate("rider_lean", &extended(lower, upper_array(&UPPER, 1.0), 1000.0, 0.0), 5.0);
    let s = &free.summary;
    let drift = s.relative_energy_drift.expect("it moves");
    eprintln!("undamped hip: |ΔE|/KE0 = {:.2e}, contact height ≤ {:.1e} m", drift, s.max_constraint_residual);
    assert!(drift <= 1e-9, "{drift:.3e}");
    let hip = free.column("rider_lean").expect("the hip angle is a column");
    assert!(hip.iter().fold(0.0_f64, |m, x| m.max(x.abs())) > 1e-4, "the hip moves");

    let damped = simulate("rider_lean", &extended(lower, upper_array(&UPPER, 1.0), 1000.0, 50.0), 5.0);
    let energy = damped.column("energy").expect("energy");
    // The damper only takes energy out, so E never rises (beyond the integration error).
    let rise = energy.windows(2).map(|w| w[1] - w[0]).fold(f64::MIN, f64::max);
    assert!(rise <= 1e-7, "energy rose by {rise:.3e} J");
    let lost = energy[0] - energy.last().expect("samples");
    eprintln!("damped hip: energy lost over 5 s {lost:.4} J");
    assert!(lost > 1e-3, "lost {lost:.3e} J");
}

#[test]
fn a_stiff_nonlinear_hip_moves_like_the_rigid_rider() {
    let benchmark = library::benchmark();
    let lower = combine(body_b(&benchmark), upper_array(&UPPER, 1.0), -1.0);
    let rigid = simulate("whipple", &benchmark, 3.0);
    let mut previous = f64::INFINITY;
    for k in [1e4, 1e5, 1e6] {
        let stiff = simulate("rider_lean", &extended(lower, upper_array(&UPPER, 1.0), k, 0.0), 3.0);
        let (a, b) = (rigid.column("lean").expect("lean"), stiff.column("lean").expect("lean"));
        let peak = a.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        let worst = a.iter().zip(b).fold(0.0_f64, |m, (x, y)| m.max((x - y).abs())) / peak;
        eprintln!("k = {k:e} N·m/rad: max |lean − rigid lean| / peak = {worst:.2e}");
        // The hip's give scales like 1/k.
        assert!(worst < 0.2 * previous, "k = {k}: {worst:.3e} after {previous:.3e}");
        previous = worst;
    }
    assert!(previous < 1e-3, "{previous:.3e}");
}
