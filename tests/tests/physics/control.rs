//! Rider feedback, frequency response and steady turns of the benchmark bicycle, checked by
//! independent routes: determinants of the closed-loop matrices, the nonlinear simulation,
//! direct evaluation of (M s² + C s + K)⁻¹ B, the nonlinear equations at each turn and central
//! differences of them.

use bikedyn::control::{Feedback, FeedbackPath, Gain};
use bikedyn::models;
use bikedyn::params::library;
use bikedyn::simulation::{Equations, Loads, Settings, Start, motion_at, simulate};
use bikedyn::{CanonicalForm, Design};
use nalgebra::{Complex, DMatrix, DVector};

fn benchmark() -> Design {
    Design::new(models::find("whipple").expect("generated"), library::benchmark()).expect("the benchmark is valid")
}

fn closed(gains: &[&str]) -> Design {
    let design = benchmark();
    let model = design.model();
    let gains = gains.iter().map(|text| Gain::parse(model, text).expect("a gain of the model")).collect();
    design.with_feedback(Feedback::new(gains)).expect("the closed loop is analysable")
}

fn max_real_part(design: &Design, v: f64) -> f64 {
    design.eigenvalues(v).iter().fold(f64::NEG_INFINITY, |m, e| m.max(e.0))
}

/// A(s) = M s² + C(v) s + K(v) of `form` at complex s.
fn dynamic_matrix(form: &CanonicalForm, v: f64, s: Complex<f64>) -> DMatrix<Complex<f64>> {
    let complex = |m: &DMatrix<f64>| m.map(|x| Complex::new(x, 0.0));
    complex(&form.m) * (s * s) + complex(&form.damping(v)) * s + complex(&form.stiffness(v))
}

#[test]
fn zero_gains_leave_eigenvalues_and_critical_speeds_unchanged() {
    let open = benchmark();
    let zero = closed(&["steer_torque/lean_rate=0", "lean_torque/steer=0", "steer_torque/steer_rate=0"]);
    for v in [0.0, 1.0, 2.5, 4.3, 6.0, 9.0] {
        for (a, b) in open.eigenvalues(v).iter().zip(zero.eigenvalues(v)) {
            assert!((a.0 - b.0).abs() <= 1e-14 * a.0.abs().max(1.0) && (a.1 - b.1).abs() <= 1e-14 * a.1.abs().max(1.0));
        }
    }
    let (s, z) = (open.stability(20.0).unwrap(), zero.stability(20.0).unwrap());
    for (a, b) in [(s.weave_speed, z.weave_speed), (s.capsize_speed, z.capsize_speed)] {
        let (a, b) = (a.unwrap(), b.unwrap());
        assert!((a - b).abs() <= 1e-14 * a, "{a} vs {b}");
    }
}

#[test]
fn closed_loop_eigenvalues_are_roots_of_the_closed_loop_determinant() {
    let open = benchmark();
    let feedback = closed(&["steer_torque/lean_rate=-50"]);
    // The closed loop built by hand: steer torque = 50·lean rate moves to the left side as
    // −50 in C[steer][lean].
    let mut form = open.canonical().clone();
    let (lean, steer) = (open.model().lean_index().unwrap(), open.model().steer_index().unwrap());
    form.c0[(steer, lean)] -= 50.0;
    let v = 5.0;
    for &(re, im) in &feedback.eigenvalues(v) {
        let a = dynamic_matrix(&form, v, Complex::new(re, im));
        let scale: f64 = a.row_iter().map(|row| row.norm()).product();
        let residual = a.determinant().norm() / scale;
        eprintln!("λ = {re:.12} {im:+.12}i: |det A(λ)| / Π‖rows‖ = {residual:.2e}");
        assert!(residual <= 1e-10, "{re} {im}: {residual:e}");
    }
}

#[test]
fn the_nonlinear_closed_loop_follows_the_linear_one() {
    let design = closed(&["steer_torque/lean_rate=-50"]);
    let mut equations = design.equations().unwrap();
    let start = Start { speed: 2.5, coordinates: vec![], speeds: vec![("lean_rate".into(), 1e-4)] };
    let loads = Loads { feedback: design.feedback().clone(), ..Loads::default() };
    let t = simulate(&mut equations, &start, &loads, &Settings::new(4.0, 0.01)).unwrap();
    let a = design.canonical().state_matrix(2.5).unwrap();
    let x0 = DVector::from_vec(vec![0.0, 0.0, 1e-4, 0.0]);
    assert!(max_real_part(&design, 2.5) < 0.0, "the loop is closed stably at 2.5 m/s, below the weave speed");
    for (k, name) in [(0, "lean"), (1, "steer")] {
        let nonlinear = t.column(name).unwrap();
        let linear: Vec<f64> = t.column("t").unwrap().iter().map(|&time| ((&a * time).exp() * &x0)[k]).collect();
        let peak = linear.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        let worst = nonlinear.iter().zip(&linear).fold(0.0_f64, |m, (n, l)| m.max((n - l).abs()));
        eprintln!("closed loop at 2.5 m/s, {name}: max |nonlinear − linear| / max |linear| = {:.2e}", worst / peak);
        assert!(worst <= 1e-3 * peak, "{name}: {worst:e} vs {peak:e}");
    }
}

#[test]
fn the_least_gain_is_a_threshold_of_stability() {
    let open = benchmark();
    let path = FeedbackPath::parse(open.model(), "steer_torque/lean_rate").unwrap();
    for v in [1.0, 10.0 / 3.6, 3.5, 4.0] {
        let gains = open.stabilising_gains(v, path).unwrap();
        let least = gains.least_gain.expect("lean-rate feedback balances it below the weave speed");
        let at = |k: f64| closed(&[&format!("steer_torque/lean_rate={k}")]);
        let on_axis = max_real_part(&at(least), v);
        let (inside, outside) = if gains.intervals.iter().any(|&(lo, _)| lo == Some(least)) {
            (least * 1.01_f64.powf(least.signum()), least / 1.01_f64.powf(least.signum()))
        } else {
            (least / 1.01_f64.powf(least.signum()), least * 1.01_f64.powf(least.signum()))
        };
        eprintln!(
            "{v:.4} m/s: least K = {least:.15}, max re there {on_axis:.2e}, 1 % inside {:.2e}, 1 % outside {:.2e}",
            max_real_part(&at(inside), v),
            max_real_part(&at(outside), v)
        );
        assert!(on_axis.abs() <= 1e-9, "{v} m/s: max re {on_axis:e} at K = {least}");
        assert!(max_real_part(&at(inside), v) < 0.0, "{v} m/s: K = {inside} should be stable");
        assert!(max_real_part(&at(outside), v) > 0.0, "{v} m/s: K = {outside} should be unstable");
    }
    for v in [4.5, 5.0, 6.0] {
        let gains = open.stabilising_gains(v, path).unwrap();
        assert_eq!(gains.least_gain, Some(0.0), "{v} m/s is self-stable");
        assert!(gains.intervals.iter().any(|&(lo, hi)| lo.is_none_or(|l| l < 0.0) && hi.is_none_or(|h| h > 0.0)));
    }
}

#[test]
fn the_frequency_response_is_the_direct_solution_and_its_poles_the_eigenvalues() {
    for (design, v) in [(benchmark(), 5.0), (closed(&["steer_torque/lean_rate=-30"]), 2.0)] {
        let model = design.model();
        let (lean, steer) = (model.lean_index().unwrap(), model.steer_index().unwrap());
        for (input_row, output) in [(steer, lean), (steer, steer), (lean, steer)] {
            let transfer = design.transfer_function(v, input_row, output).unwrap();
            let frequencies = [0.05, 0.7, 3.0, 12.5, 80.0];
            let response = transfer.response(&frequencies);
            let form = design.canonical();
            for (k, &omega) in frequencies.iter().enumerate() {
                let a = dynamic_matrix(form, v, Complex::new(0.0, omega));
                let mut b = DVector::zeros(form.dof());
                b[input_row] = Complex::new(1.0, 0.0);
                let x = a.lu().solve(&b).unwrap()[output];
                let (magnitude, phase) = (x.norm(), x.im.atan2(x.re).to_degrees());
                let turns = (response.phase_deg[k] - phase) / 360.0;
                assert!((response.magnitude[k] - magnitude).abs() <= 1e-12 * magnitude, "|X({omega}i)|");
                assert!((turns - turns.round()).abs() * 360.0 <= 1e-12 * 180.0, "arg X({omega}i): {turns}");
            }
            for (pole, eigenvalue) in transfer.poles.iter().zip(design.eigenvalues(v)) {
                assert!((pole.0 - eigenvalue.0).abs() <= 1e-10 && (pole.1 - eigenvalue.1).abs() <= 1e-10);
            }
            let numerator =
                |z: Complex<f64>| transfer.numerator.iter().fold(Complex::new(0.0, 0.0), |sum, &a| sum * z + a);
            for &(re, im) in &transfer.zeros {
                let z = Complex::new(re, im);
                let scale =
                    transfer.numerator.iter().enumerate().map(|(k, a)| a.abs() * z.norm().powi(k as i32)).sum::<f64>();
                assert!(numerator(z).norm() <= 1e-10 * scale, "zero {re} {im}i");
            }
        }
    }
}

/// The state x = (lean, steer, u_i) of the turn linearisation, with the pitch from the contact.
fn accelerations(equations: &mut Equations, x: &[f64], torque: f64) -> Vec<f64> {
    let mut q = vec![0.0; 6];
    let (lean, steer) = (equations.coordinate_index("lean").unwrap(), equations.coordinate_index("steer").unwrap());
    q[lean] = x[0];
    q[steer] = x[1];
    equations.solve_contact(&mut q).unwrap();
    let n = &equations.model.nonlinear;
    let mut dx = vec![x[2 + n.coordinates[lean].speed], x[2 + n.coordinates[steer].speed]];
    let rates = equations.rates(&q, &x[2..], &[0.0, torque]).unwrap();
    dx.extend_from_slice(&rates.accelerations[..3]);
    dx
}

#[test]
fn steady_turns_solve_the_nonlinear_equations_and_their_eigenvalues_are_the_differences() {
    let design = benchmark();
    let mut turns: Vec<_> = [(0.1, 0.05), (-0.2, -0.03), (0.4, 0.1), (0.05, 0.3)]
        .into_iter()
        .map(|(lean, steer)| design.steady_turn(lean, steer).unwrap())
        .collect();
    turns.extend(design.hands_free_turns(0.1, 20.0).unwrap());
    let mut equations = design.equations().unwrap();
    for turn in &turns {
        let start = Start {
            speed: turn.speed,
            coordinates: vec![("lean".into(), turn.lean), ("steer".into(), turn.steer)],
            speeds: vec![],
        };
        let loads = Loads { constant: vec![("steer_torque".into(), turn.steer_torque)], ..Loads::default() };
        let motion = motion_at(&mut equations, &start, &loads).unwrap();
        let rows = motion.quantities(&equations);
        let value = |name: &str| rows.iter().find(|row| row.0 == name).unwrap().1;
        let (lean_acc, steer_acc, speed_rate) = (value("lean_acc"), value("steer_acc"), value("speed_rate"));
        eprintln!(
            "turn lean {:.4} steer {:.4}: v {:.6} m/s, T {:.6} N·m, yaw rate {:.6}, radius {:.4} m; \
             eom lean_acc {lean_acc:.1e}, steer_acc {steer_acc:.1e}, speed_rate {speed_rate:.1e}",
            turn.lean, turn.steer, turn.speed, turn.steer_torque, turn.yaw_rate, turn.radius
        );
        assert!(lean_acc.abs() <= 1e-10 && steer_acc.abs() <= 1e-10 && speed_rate.abs() <= 1e-10);
        assert!((value("yaw_rate") - turn.yaw_rate).abs() <= 1e-12);

        // The Jacobian by central differences, and its eigenvalues.
        let x: Vec<f64> = [turn.lean, turn.steer].into_iter().chain(equations.steady_speeds(turn.speed)).collect();
        let h = 1e-6;
        let mut jacobian = DMatrix::zeros(5, 5);
        for column in 0..5 {
            let (mut up, mut down) = (x.clone(), x.clone());
            up[column] += h;
            down[column] -= h;
            let (f_up, f_down) = (
                accelerations(&mut equations, &up, turn.steer_torque),
                accelerations(&mut equations, &down, turn.steer_torque),
            );
            for row in 0..5 {
                jacobian[(row, column)] = (f_up[row] - f_down[row]) / (2.0 * h);
            }
        }
        let mut differenced: Vec<(f64, f64)> = jacobian.complex_eigenvalues().iter().map(|z| (z.re, z.im)).collect();
        differenced.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
        for (exact, approximate) in turn.eigenvalues.iter().zip(&differenced) {
            let error = (exact.0 - approximate.0).hypot(exact.1 - approximate.1);
            assert!(error <= 1e-6, "{exact:?} vs {approximate:?}: {error:e}");
        }
        let smallest = turn.eigenvalues.iter().map(|e| e.0.hypot(e.1)).fold(f64::INFINITY, f64::min);
        assert!(smallest <= 1e-9, "one eigenvalue is 0 along the family of turns: {:?}", turn.eigenvalues);
    }
}

#[test]
fn turns_of_vanishing_lean_meet_straight_running_and_hands_free_ones_the_capsize_speed() {
    let design = benchmark();
    let form = design.canonical();
    let (lean, steer) = (design.model().lean_index().unwrap(), design.model().steer_index().unwrap());
    // Linear theory: a steady turn at speed v has K(v)[lean] · (φ, δ) = 0.
    for v in [2.0, 4.0, 6.0, 8.0] {
        let k = form.stiffness(v);
        let ratio = -k[(lean, lean)] / k[(lean, steer)];
        for small in [1e-3, 1e-5] {
            let turn = design.steady_turn(small, ratio * small).unwrap();
            eprintln!("lean {small:e}, steer {:.3e}: speed {:.9} m/s (linear theory {v})", ratio * small, turn.speed);
            assert!((turn.speed - v).abs() <= 20.0 * small * v, "{} vs {v}", turn.speed);
        }
    }
    let capsize = design.stability(20.0).unwrap().capsize_speed.unwrap();
    let mut previous = f64::INFINITY;
    for small in [0.1, 0.03, 0.01, 0.003, 0.001] {
        let turns = design.hands_free_turns(small, 20.0).unwrap();
        let nearest =
            turns.iter().map(|t| t.speed).min_by(|a, b| (a - capsize).abs().total_cmp(&(b - capsize).abs())).unwrap();
        let error = (nearest - capsize).abs();
        eprintln!("hands-free at lean {small}: speed {nearest:.9} m/s, capsize speed {capsize:.9}: error {error:.2e}");
        assert!(error < previous, "the hands-free speed converges to the capsize speed");
        previous = error;
    }
    assert!(previous <= 1e-5, "{previous:e}");
}
