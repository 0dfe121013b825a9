//! The nonlinear equations of motion against the linear model generated from the same spec:
//! central finite differences of the nonlinear evaluators about upright straight running
//! reproduce M, C1, K0 and K2. And every model's one-pass evaluator (constraints and dynamics
//! sharing their intermediates) against its separate evaluators.

use bikedyn::params::library;
use bikedyn::simulation::equations::Equations;
use bikedyn::{ParameterSet, models};
use bikedyn_tests::appendix_a::BenchmarkParameters;
use bikedyn_tests::random_parameters::draws;
use nalgebra::{DMatrix, DVector, Matrix2, Vector2};
use rand::rngs::Xoshiro256PlusPlus;
use rand::{RngExt, SeedableRng};

/// Lean and steer accelerations at lean, steer, their rates and torques, at forward speed v.
struct Accelerations {
    equations: Equations,
    lean: usize,
    steer: usize,
    lean_rate: usize,
    steer_rate: usize,
    torques: [usize; 2],
}

impl Accelerations {
    fn new(set: &ParameterSet) -> Self {
        let model = models::find("whipple").expect("generated");
        let equations = Equations::new(model, set).expect("Whipple equations");
        let find = |i: Option<usize>| i.expect("named in the Whipple spec");
        Self {
            lean: find(equations.coordinate_index("lean")),
            steer: find(equations.coordinate_index("steer")),
            lean_rate: find(equations.independent_speed_index("lean_rate")),
            steer_rate: find(equations.independent_speed_index("steer_rate")),
            torques: [find(equations.input_index("lean_torque")), find(equations.input_index("steer_torque"))],
            equations,
        }
    }

    /// x = (lean, steer, lean rate, steer rate, lean torque, steer torque).
    fn at(&mut self, v: f64, x: [f64; 6]) -> Vector2<f64> {
        let n = &self.equations.model.nonlinear;
        let mut q = vec![0.0; n.coordinates.len()];
        q[self.lean] = x[0];
        q[self.steer] = x[1];
        self.equations.solve_contact(&mut q).expect("contact near upright");
        let mut u = self.equations.steady_speeds(v);
        u[self.lean_rate] = x[2];
        u[self.steer_rate] = x[3];
        let mut inputs = vec![0.0; n.inputs.len()];
        inputs[self.torques[0]] = x[4];
        inputs[self.torques[1]] = x[5];
        let rates = self.equations.rates(&q, &u, &inputs).expect("regular near upright");
        Vector2::new(rates.accelerations[self.lean_rate], rates.accelerations[self.steer_rate])
    }

    /// ∂(lean, steer accelerations)/∂(x[k], x[k + 1]) by central differences.
    fn jacobian(&mut self, v: f64, k: usize) -> Matrix2<f64> {
        let h = 1e-5;
        let mut columns = [Vector2::zeros(); 2];
        for (j, column) in columns.iter_mut().enumerate() {
            let (mut plus, mut minus) = ([0.0; 6], [0.0; 6]);
            plus[k + j] = h;
            minus[k + j] = -h;
            *column = (self.at(v, plus) - self.at(v, minus)) / (2.0 * h);
        }
        Matrix2::from_columns(&columns)
    }
}

fn worst_scaled(got: &Matrix2<f64>, want: &nalgebra::DMatrix<f64>) -> f64 {
    let mut worst = 0.0_f64;
    for i in 0..2 {
        for j in 0..2 {
            worst = worst.max((got[(i, j)] - want[(i, j)]).abs() / want[(i, j)].abs().max(1.0));
        }
    }
    worst
}

/// The worst scaled difference between the finite-difference and the generated matrices.
fn check(set: &ParameterSet) -> f64 {
    let form = models::canonical_form(models::find("whipple").expect("generated"), set).expect("all parameters");
    let g = set.get("g").expect("g");
    let mut a = Accelerations::new(set);
    let v = 5.0;
    // q̈ = M⁻¹ (T − v C1 q̇ − (g K0 + v² K2) q).
    let mass = a.jacobian(v, 4).try_inverse().expect("invertible");
    let c1 = -mass * a.jacobian(v, 2) / v;
    let stiffness_at = |a: &mut Accelerations, speed: f64| -mass * a.jacobian(speed, 0);
    let k0 = stiffness_at(&mut a, 0.0) / g;
    let k2 = (stiffness_at(&mut a, v) - k0 * g) / (v * v);
    [(mass, &form.m), (c1, &form.c1), (k0, &form.k0), (k2, &form.k2)]
        .iter()
        .map(|(got, want)| worst_scaled(got, want))
        .fold(0.0, f64::max)
}

#[test]
fn jacobian_of_the_nonlinear_equations_is_the_linear_model_for_the_benchmark() {
    let worst = check(&library::benchmark());
    eprintln!("benchmark: worst scaled difference {worst:.2e}");
    assert!(worst <= 1e-7, "worst scaled difference {worst:.2e}");
}

#[test]
fn jacobian_of_the_nonlinear_equations_is_the_linear_model_for_random_bicycles() {
    let base = BenchmarkParameters::meijaard2007().expect("benchmark parameters");
    let mut worst = 0.0_f64;
    for (k, p) in draws(&base, 50, 0x0dd_2008).expect("valid base").iter().enumerate() {
        let mut set = ParameterSet::new(format!("random set {k}"));
        for (name, value) in p.to_pairs() {
            set.set(name, value);
        }
        let difference = check(&set);
        assert!(difference <= 1e-7, "random set {k}: worst scaled difference {difference:.2e}");
        worst = worst.max(difference);
    }
    eprintln!("50 random sets: worst scaled difference {worst:.2e}");
}

/// The one pass gives A(q) to its callback and, at the dependent speeds the callback solves,
/// the M, f, b and contact velocity that the separate evaluators give at all the speeds; the
/// kinetic energy's pass gives ½ uᵀ M u of that M, and the contact heights are the residual of
/// the contact evaluator: identities in every argument, so random values of each do (angles up
/// to 1 rad, so that the contact geometry is defined), for every model.
#[test]
fn the_one_pass_evaluators_equal_the_separate_evaluators() {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(0x0e_7a55);
    for model in models::all() {
        let n = &model.nonlinear;
        let (nq, nu, ni, nc) = (n.coordinates.len(), n.speeds.len(), n.independent_speeds, n.constraints);
        let mut worst = 0.0_f64;
        for _ in 0..200 {
            let mut draw =
                |len: usize, low: f64, high: f64| (0..len).map(|_| rng.random_range(low..high)).collect::<Vec<_>>();
            let (p, q) = (draw(model.parameters.len(), 0.1, 1.0), draw(nq, -1.0, 1.0));
            let (independent, inputs) = (draw(ni, -3.0, 3.0), draw(n.inputs.len(), -2.0, 2.0));

            let mut a = vec![0.0; nc * nu];
            (n.velocity_constraints_into)(&p, &q, &mut a);
            let (mut given, mut speeds) = (Vec::new(), independent.clone());
            let mut solve = |one_pass_a: &[f64], dependent: &mut [f64]| {
                given = one_pass_a.to_vec();
                // u_d = −A_d⁻¹ A_i u_i, solved here independently of the runtime's elimination.
                let a = DMatrix::from_row_slice(nc, nu, one_pass_a);
                let a_i_u = a.columns(0, ni) * DVector::from_column_slice(&independent);
                let u_d = a.columns(ni, nu - ni).into_owned().lu().solve(&-a_i_u).expect("regular constraints");
                dependent.copy_from_slice(u_d.as_slice());
                speeds.extend_from_slice(u_d.as_slice());
                true
            };
            let width = nu * nu + nu + nc + 3;
            let mut one_pass = vec![0.0; width];
            assert!((n.motion_into)(&p, &q, &independent, &inputs, &mut solve, &mut one_pass));
            let mut separate = vec![0.0; width];
            (n.dynamics_into)(&p, &q, &speeds, &inputs, &mut separate);
            let mass = DMatrix::from_row_slice(nu, nu, &separate[..nu * nu]);
            let u = DVector::from_column_slice(&speeds);
            let kinetic = 0.5 * u.dot(&(&mass * &u));
            let mut solve_again = |a: &[f64], dependent: &mut [f64]| {
                let same = a.iter().zip(&given).all(|(x, y)| (x - y).abs() <= 1e-12 * y.abs().max(1.0));
                assert!(same, "the same A(q) in both passes");
                dependent.copy_from_slice(&speeds[ni..]);
                true
            };
            let one_pass_kinetic = (n.kinetic_energy)(&p, &q, &independent, &mut solve_again).expect("speeds given");
            let mut contact = vec![0.0; n.holonomic * (1 + nq)];
            (n.contact_into)(&p, &q, &mut contact);
            let mut heights = vec![0.0; n.holonomic];
            (n.contact_heights_into)(&p, &q, &mut heights);
            let pairs = given.iter().zip(&a).chain(one_pass.iter().zip(&separate));
            let pairs = pairs.chain([(&one_pass_kinetic, &kinetic)]).chain(heights.iter().zip(&contact));
            for (got, want) in pairs {
                assert!(got.is_finite() && want.is_finite(), "{}: {got} against {want}", model.name);
                worst = worst.max((got - want).abs() / want.abs().max(1.0));
            }
        }
        eprintln!("{}: 200 random arguments, worst scaled difference {worst:.2e}", model.name);
        assert!(worst <= 1e-12, "{}: worst scaled difference {worst:.2e}", model.name);

        // A callback without dependent speeds ends the pass, and nothing is written.
        let (p, q) = (vec![0.5; model.parameters.len()], vec![0.1; nq]);
        let mut out = vec![f64::NAN; nu * nu + nu + nc + 3];
        let refused = (n.motion_into)(&p, &q, &vec![1.0; ni], &vec![0.0; n.inputs.len()], &mut |_, _| false, &mut out);
        assert!(!refused && out.iter().all(|x| x.is_nan()), "{}", model.name);
        assert_eq!((n.kinetic_energy)(&p, &q, &vec![1.0; ni], &mut |_, _| false), None, "{}", model.name);
    }
}
