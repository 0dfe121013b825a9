//! Two independent derivations agree: the generated evaluator (Kane's method on the model
//! spec) and the closed-form expressions of Meijaard et al. (2007) Appendix A, on 1000
//! random, physically valid parameter sets around the benchmark bicycle.

use bikedyn::{ParameterSet, models};
use bikedyn_tests::appendix_a::{BenchmarkParameters, CanonicalMatrices, canonical_matrices};
use bikedyn_tests::random_parameters::draws;

#[test]
fn generated_code_equals_appendix_a_on_1000_random_bicycles() {
    let model = models::find("whipple").expect("generated");
    let base = BenchmarkParameters::meijaard2007().expect("benchmark parameters");
    let sets = draws(&base, 1000, 0x5eed_2007).expect("valid base");
    let mut worst = 0.0_f64;
    for (k, p) in sets.iter().enumerate() {
        let mut set = ParameterSet::new(format!("random set {k}"));
        for (name, value) in p.to_pairs() {
            set.set(name, value);
        }
        let form = models::canonical_form(model, &set).expect("all parameters present");
        let matrix = |m: &nalgebra::DMatrix<f64>| [[m[(0, 0)], m[(0, 1)]], [m[(1, 0)], m[(1, 1)]]];
        let generated =
            CanonicalMatrices { m: matrix(&form.m), c1: matrix(&form.c1), k0: matrix(&form.k0), k2: matrix(&form.k2) };
        let difference = generated.worst_difference(&canonical_matrices(p));
        assert!(difference.scaled() <= 1e-10, "random set {k}: {difference}");
        worst = worst.max(difference.scaled());
    }
    eprintln!("worst scaled difference over 1000 sets: {worst:.2e}");
}
