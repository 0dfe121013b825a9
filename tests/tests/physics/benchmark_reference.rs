//! The generated Whipple evaluator against the published benchmark (Meijaard et al. 2007):
//! canonical matrices, the eigenvalue table for v = 0…10 m/s and the critical speeds.

use bikedyn::analysis::CharacteristicPolynomial;
use bikedyn::params::library;
use bikedyn::{CanonicalForm, models};
use bikedyn_tests::appendix_a::CanonicalMatrices;
use serde_json::Value;

fn published() -> Value {
    serde_json::from_str(include_str!("../../data/meijaard2007.json")).expect("the reference file is JSON")
}

fn generated_benchmark() -> CanonicalForm {
    let model = models::find("whipple").expect("the Whipple model is generated");
    models::canonical_form(model, &library::benchmark()).expect("the benchmark has every parameter")
}

#[test]
fn canonical_matrices_match_the_published_values_to_1e_12() {
    let form = generated_benchmark();
    let reference = CanonicalMatrices::meijaard2007().expect("published matrices");
    for (name, published) in reference.named() {
        let got = match name {
            "M" => &form.m,
            "C1" => &form.c1,
            "K0" => &form.k0,
            "K2" => &form.k2,
            other => panic!("unexpected matrix {other}"),
        };
        for i in 0..2 {
            for j in 0..2 {
                let (g, p) = (got[(i, j)], published[i][j]);
                let scaled = (g - p).abs() / p.abs().max(1.0);
                assert!(
                    scaled <= 1e-12,
                    "{name}[{i}][{j}] = {g:.16e}, published {p:.16e} (scaled difference {scaled:.2e})"
                );
            }
        }
    }
    assert!(
        form.c0.iter().chain(form.ks.iter()).all(|&x| x == 0.0),
        "the Whipple model has no joint springs or dampers"
    );
}

#[test]
fn eigenvalues_match_the_published_table_to_1e_11() {
    let polynomial = CharacteristicPolynomial::new(&generated_benchmark()).expect("a valid canonical form");
    let table = published()["eigenvalue_table_v0_to_10"]["table"].as_array().expect("the table").clone();
    assert_eq!(table.len(), 11);
    for row in table {
        let v = row["v"].as_f64().expect("speed");
        let mut want: Vec<(f64, f64)> = row["eigenvalues_re_im"]
            .as_array()
            .expect("eigenvalues")
            .iter()
            .map(|e| (e[0].as_f64().expect("re"), e[1].as_f64().expect("im")))
            .collect();
        want.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
        let got = polynomial.eigenvalues(v);
        assert_eq!(got.len(), want.len());
        for (g, w) in got.iter().zip(&want) {
            let error = (g.0 - w.0).abs().max((g.1 - w.1).abs());
            assert!(error <= 1e-11, "v = {v} m/s: eigenvalue {g:?}, published {w:?} (error {error:.2e})");
        }
    }
}

#[test]
fn critical_speeds_match_the_published_values() {
    let critical = &published()["critical_speeds"];
    let s = CharacteristicPolynomial::new(&generated_benchmark()).and_then(|p| p.stability(20.0)).expect("analysable");
    let close = |got: Option<f64>, key: &str, tolerance: f64| {
        let want = critical[key].as_f64().expect("published speed");
        let got = got.unwrap_or_else(|| panic!("{key}: none found"));
        assert!((got - want).abs() <= tolerance, "{key}: {got:.15} m/s, published {want:.14} m/s");
    };
    close(s.weave_speed, "weave_speed_vw", 1e-11);
    close(s.capsize_speed, "capsize_speed_vc", 1e-11);
    close(s.weave_birth_speed, "bifurcation_speed_vd", 1e-10);
    assert_eq!(s.stable_range, Some((s.weave_speed.unwrap(), s.capsize_speed)));
    assert_eq!(s.stable_intervals.len(), 1);
}
