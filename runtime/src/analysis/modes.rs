//! Names for the eigenvalues at a speed.
//!
//! The Whipple model has three modes (Meijaard et al. 2007, §6): the *weave*, an
//! oscillatory pair above the weave birth speed; the *capsize*, a slow real mode that turns
//! unstable at the capsize speed; and the *caster*, a fast, strongly damped real mode of the
//! steering. The rules, which reproduce the published labels of the benchmark at every
//! speed:
//!
//! - the weave is the complex pair with the largest real part or, below the weave birth
//!   speed where all four are real, the two largest real eigenvalues (the two that merge
//!   into the pair);
//! - of the remaining real eigenvalues the most negative is the caster, the other the
//!   capsize.
//!
//! With more than two coordinates the rules apply to the four eigenvalues whose eigenvectors
//! lie most in the lean and steer coordinates (as the model's roles declare them; a model
//! that declares neither has numbered modes only). The others, and a second complex
//! pair among the four, continue the count as `mode 4 (oscillatory)`, `mode 5 (real)`, …
//! in order of increasing real part.

use std::fmt;

use nalgebra::{Complex, DMatrix, DVector};
use serde::{Serialize, Serializer};

use crate::CanonicalForm;

use super::{AnalysisError, Eigenvalue, eigenvalues};

/// Eigenvalues given the Whipple mode names.
const WHIPPLE_EIGENVALUES: usize = 4;

/// Number of the first mode beyond weave, capsize and caster.
const FIRST_OTHER_NUMBER: usize = 4;

/// What a mode is called.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModeName {
    /// The oscillatory mode of lean and steer (or, below the weave birth speed, the two
    /// real eigenvalues that merge into it).
    Weave,
    /// The slow real mode that turns unstable at the capsize speed.
    Capsize,
    /// The fast, strongly damped real mode of the steering.
    Caster,
    /// A mode beyond the Whipple three: `number` counts on from 4 in order of increasing
    /// real part.
    Other {
        /// The mode's number, from 4.
        number: usize,
        /// Whether the mode is a complex conjugate pair rather than one real eigenvalue.
        oscillatory: bool,
    },
}

impl fmt::Display for ModeName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModeName::Weave => f.write_str("weave"),
            ModeName::Capsize => f.write_str("capsize"),
            ModeName::Caster => f.write_str("caster"),
            ModeName::Other { number, oscillatory } => {
                write!(f, "mode {number} ({})", if *oscillatory { "oscillatory" } else { "real" })
            }
        }
    }
}

impl Serialize for ModeName {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.collect_str(self)
    }
}

/// A named mode: one real eigenvalue, a conjugate pair, or (the weave below its birth
/// speed) two real eigenvalues; eigenvalues in 1/s, sorted.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Mode {
    /// What the mode is called.
    pub name: ModeName,
    /// Its eigenvalues `(re, im)` (1/s), in increasing order.
    pub eigenvalues: Vec<Eigenvalue>,
}

/// The modes of `form` at forward speed `v` (m/s): weave, capsize and caster first (those
/// present), then the others.
pub fn modes(form: &CanonicalForm, v: f64) -> Result<Vec<Mode>, AnalysisError> {
    Ok(named_modes(form, v, &eigenvalues(form, v)?))
}

/// The modes that `values`, the eigenvalues of `form` at speed `v` (m/s) as [`eigenvalues`]
/// or [`CharacteristicPolynomial::sweep`](super::CharacteristicPolynomial::sweep) give them,
/// make, as [`modes`] names them.
pub fn named_modes(form: &CanonicalForm, v: f64, values: &[Eigenvalue]) -> Vec<Mode> {
    // A real eigenvalue alone, a complex one with its conjugate.
    let mut units: Vec<Vec<Eigenvalue>> = values
        .iter()
        .filter(|e| e.1 >= 0.0)
        .map(|&(re, im)| if im == 0.0 { vec![(re, 0.0)] } else { vec![(re, -im), (re, im)] })
        .collect();

    let mut others = Vec::new();
    if form.mode_coordinates.is_empty() {
        others = std::mem::take(&mut units);
    } else if form.dof() > form.mode_coordinates.len() {
        let mut scored: Vec<(f64, Vec<Eigenvalue>)> =
            units.into_iter().map(|unit| (whipple_share(form, v, unit[unit.len() - 1]), unit)).collect();
        scored.sort_by(|a, b| b.0.total_cmp(&a.0));
        let mut whipple = Vec::new();
        let mut count = 0;
        for (_, unit) in scored {
            if count + unit.len() <= WHIPPLE_EIGENVALUES {
                count += unit.len();
                whipple.push(unit);
            } else {
                others.push(unit);
            }
        }
        units = whipple;
    }

    let (mut pairs, mut reals): (Vec<_>, Vec<_>) = units.into_iter().partition(|unit| unit.len() == 2);
    let by_real_part = |a: &Vec<Eigenvalue>, b: &Vec<Eigenvalue>| a[0].0.total_cmp(&b[0].0);
    pairs.sort_by(by_real_part);
    reals.sort_by(by_real_part);
    let weave = match pairs.pop() {
        Some(pair) => Some(pair),
        None if reals.len() >= 2 => Some(reals.split_off(reals.len() - 2).concat()),
        None => None,
    };
    let mut named: Vec<Mode> =
        weave.into_iter().map(|eigenvalues| Mode { name: ModeName::Weave, eigenvalues }).collect();
    let mut reals = reals.into_iter();
    if let (Some(caster), Some(capsize)) = (reals.next(), reals.next()) {
        named.push(Mode { name: ModeName::Capsize, eigenvalues: capsize });
        named.push(Mode { name: ModeName::Caster, eigenvalues: caster });
    }

    others.extend(pairs);
    others.extend(reals);
    others.sort_by(by_real_part);
    named.extend(others.into_iter().enumerate().map(|(i, eigenvalues)| Mode {
        name: ModeName::Other { number: FIRST_OTHER_NUMBER + i, oscillatory: eigenvalues[0].1 != 0.0 },
        eigenvalues,
    }));
    named
}

/// Fraction of the eigenvector's squared norm in the lean and steer coordinates.
fn whipple_share(form: &CanonicalForm, v: f64, (re, im): Eigenvalue) -> f64 {
    let complex = |matrix: &DMatrix<f64>| matrix.map(|x| Complex::new(x, 0.0));
    // One step of inverse iteration: P(σ)⁻¹ b with σ next to the eigenvalue is the
    // eigenvector up to a relative 1e-9, while P(σ) stays invertible.
    let shift = Complex::new(re, im) + 1e-9 * (1.0 + re.hypot(im));
    let matrix = complex(&form.m) * (shift * shift) + complex(&form.damping(v)) * shift + complex(&form.stiffness(v));
    let ones = DVector::from_element(form.dof(), Complex::new(1.0, 0.0));
    // An exactly singular P(σ) leaves the eigenvector unknown: the mode counts as extra.
    matrix.lu().solve(&ones).map_or(0.0, |vector| {
        let lean_steer: f64 = form.mode_coordinates.iter().map(|&k| vector[k].norm_sqr()).sum();
        lean_steer / vector.norm_squared()
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::test_data::{benchmark_form, published, with_extra_coordinate};

    fn mode(modes: &[Mode], name: ModeName) -> &[Eigenvalue] {
        &modes.iter().find(|m| m.name == name).unwrap_or_else(|| panic!("no {name} in {modes:?}")).eigenvalues
    }

    fn close(a: &[Eigenvalue], b: &[Eigenvalue], tolerance: f64) -> bool {
        a.len() == b.len()
            && a.iter().zip(b).all(|(x, y)| (x.0 - y.0).abs() <= tolerance && (x.1 - y.1).abs() <= tolerance)
    }

    fn published_pairs(value: &serde_json::Value) -> Vec<Eigenvalue> {
        let pairs = if value[0].is_array() { value.as_array().unwrap().clone() } else { vec![value.clone()] };
        pairs.iter().map(|p| (p[0].as_f64().unwrap(), p[1].as_f64().unwrap())).collect()
    }

    #[test]
    fn names_match_the_published_labels() {
        let form = benchmark_form();
        let table = published()["eigenvalue_table_v0_to_10"]["table"].as_array().unwrap().clone();
        let labelled: Vec<_> = table.iter().filter(|row| row["by_mode"].get("weave").is_some()).collect();
        assert_eq!(labelled.len(), 10);
        for row in labelled {
            let v = row["v"].as_f64().unwrap();
            let modes = modes(&form, v).unwrap();
            assert_eq!(modes.len(), 3);
            for (name, key) in
                [(ModeName::Weave, "weave"), (ModeName::Capsize, "capsize"), (ModeName::Caster, "castering")]
            {
                let expected = published_pairs(&row["by_mode"][key]);
                assert!(close(mode(&modes, name), &expected, 1e-11), "v = {v}, {name}: {modes:?}");
            }
        }
    }

    #[test]
    fn below_the_birth_speed_the_weave_is_the_real_pair_that_merges() {
        let form = benchmark_form();
        let birth = published()["critical_speeds"]["bifurcation_speed_vd"].as_f64().unwrap();
        let gaps: Vec<f64> = [0.0, 0.5, 0.65, birth - 1e-3]
            .iter()
            .map(|&v| {
                let modes = modes(&form, v).unwrap();
                let &[(low, 0.0), (high, 0.0)] = mode(&modes, ModeName::Weave) else { panic!("{modes:?}") };
                let capsize = mode(&modes, ModeName::Capsize)[0].0;
                assert!(mode(&modes, ModeName::Caster)[0].0 < capsize && capsize < low, "{modes:?}");
                high - low
            })
            .collect();
        assert!(gaps.windows(2).all(|pair| pair[1] < pair[0]), "{gaps:?}");
        assert!(gaps[3] < 0.1, "{gaps:?}");
    }

    #[test]
    fn extra_coordinate_gets_a_numbered_mode() {
        let benchmark = modes(&benchmark_form(), 5.0).unwrap();
        let extended = modes(&with_extra_coordinate(benchmark_form(), 0.0), 5.0).unwrap();
        assert_eq!(extended.len(), 4);
        for whipple in &benchmark {
            assert!(close(mode(&extended, whipple.name), &whipple.eigenvalues, 1e-11), "{extended:?}");
        }
        let extra = ModeName::Other { number: 4, oscillatory: true };
        assert_eq!(extra.to_string(), "mode 4 (oscillatory)");
        let [(re, im_low), (_, im_high)] = mode(&extended, extra) else { panic!("{extended:?}") };
        // m s² + c s + k = 2 s² + 30 s + 2000
        assert!((re + 7.5).abs() <= 1e-11 && (im_high - 943.75f64.sqrt()).abs() <= 1e-11 && *im_low == -im_high);
    }

    #[test]
    fn coupling_keeps_each_name_on_the_nearest_decoupled_mode() {
        for v in [1.0, 5.0, 8.0] {
            let decoupled = modes(&with_extra_coordinate(benchmark_form(), 0.0), v).unwrap();
            let coupled = modes(&with_extra_coordinate(benchmark_form(), 0.3), v).unwrap();
            assert_eq!(coupled.len(), decoupled.len());
            for named in &coupled {
                let (re, im) = named.eigenvalues[named.eigenvalues.len() - 1];
                let nearest = decoupled
                    .iter()
                    .flat_map(|m| m.eigenvalues.iter().map(move |e| (m.name, (e.0 - re).hypot(e.1 - im))))
                    .min_by(|a, b| a.1.total_cmp(&b.1))
                    .unwrap();
                assert_eq!(nearest.0, named.name, "v = {v}: {coupled:?} vs {decoupled:?}");
            }
        }
    }

    #[test]
    fn serialises_names_as_text() {
        let json = serde_json::to_value(modes(&benchmark_form(), 5.0).unwrap()).unwrap();
        let names: Vec<&str> = json.as_array().unwrap().iter().map(|m| m["name"].as_str().unwrap()).collect();
        assert_eq!(names, ["weave", "capsize", "caster"]);
        assert_eq!(ModeName::Other { number: 5, oscillatory: false }.to_string(), "mode 5 (real)");
    }
}
