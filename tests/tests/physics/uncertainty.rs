//! The uncertainty of the critical speeds from raw measurements: the first order against a
//! Monte Carlo run of the raw readings for every measured bicycle, and the derivative chain
//! raw measurement → benchmark parameters → critical speed against finite differences.

use bikedyn::analysis::{DEFAULT_MAX_SPEED, stability};
use bikedyn::params::measured::Measurements;
use bikedyn::uncertainty::{MonteCarlo, UncertainInputs};
use bikedyn::{Design, models};

fn measured(name: &str) -> Result<UncertainInputs, String> {
    let path = format!(
        "{}/../runtime/data/bicycleparameters/bicycles/{name}/RawData/{name}Measured.txt",
        env!("CARGO_MANIFEST_DIR")
    );
    Measurements::from_file(std::path::Path::new(&path))
        .and_then(UncertainInputs::from_measurements)
        .map_err(|e| e.to_string())
}

fn whipple() -> &'static models::Model {
    models::find("whipple").unwrap()
}

/// The first-order standard uncertainties and the Monte Carlo statistics of one bicycle:
/// (speed, first-order std, sampled mean, sampled std) for weave and capsize.
struct Comparison {
    weave: (f64, f64, f64, f64),
    capsize: Option<(f64, f64, f64, f64)>,
    no_stable_range: f64,
    no_capsize: f64,
}

fn compare(name: &str, samples: usize) -> Comparison {
    let inputs = measured(name).unwrap();
    let design = Design::new(whipple(), inputs.nominal().clone()).unwrap();
    let first = design.critical_speed_uncertainty(&inputs.covariance(), DEFAULT_MAX_SPEED).unwrap();
    let sampled = design.monte_carlo(&inputs, MonteCarlo { samples, seed: 2007 }, DEFAULT_MAX_SPEED, &|| {}).unwrap();
    assert_eq!(sampled.invalid_fraction, 0.0, "{name}");
    let weave = (first.weave.as_ref().unwrap(), sampled.weave_speed.unwrap());
    let capsize = first.capsize.as_ref().zip(sampled.capsize_speed);
    let row = |(first, sampled): (&bikedyn::uncertainty::SpeedUncertainty, bikedyn::uncertainty::SampleStatistics)| {
        (first.speed, first.std, sampled.mean, sampled.std)
    };
    let comparison = Comparison {
        weave: row(weave),
        capsize: capsize.map(row),
        no_stable_range: sampled.no_stable_range_fraction,
        no_capsize: sampled.no_capsize_fraction,
    };
    let show = |what: &str, (speed, std, mean, sampled_std): (f64, f64, f64, f64)| {
        eprintln!(
            "{name:>15} {what:>7}: {speed:.4} ± {std:.4} m/s first order, {mean:.4} ± {sampled_std:.4} m/s sampled \
             ({:+.1} % std, mean off by {:+.2} std)",
            100.0 * (sampled_std / std - 1.0),
            (mean - speed) / std
        )
    };
    show("weave", comparison.weave);
    comparison.capsize.inspect(|&c| show("capsize", c));
    eprintln!(
        "{name:>15}          no stable range in {:.2} %, no capsize speed below 20 m/s in {:.2} % of the samples",
        100.0 * comparison.no_stable_range,
        100.0 * comparison.no_capsize
    );
    comparison
}

#[test]
fn first_order_agrees_with_monte_carlo_of_the_raw_measurements() {
    let bicycles =
        ["Browser", "Browserins", "Crescendo", "Fisher", "Gyro", "Pista", "Rigid", "Rigidcl", "Stratos", "Yellow"];
    for name in bicycles {
        let comparison = compare(name, 2000);
        let Some(capsize) = comparison.capsize else { panic!("{name}: no capsize speed") };
        for (what, (speed, std, mean, sampled_std)) in [("weave", comparison.weave), ("capsize", capsize)] {
            assert!(
                (sampled_std / std - 1.0).abs() <= 0.05,
                "{name} {what}: ±{std} first order, ±{sampled_std} sampled"
            );
            assert!((mean - speed).abs() <= 0.2 * std, "{name} {what}: {speed} first order, mean {mean} sampled");
        }
        // Browser's stable range is 0.15 m/s wide: a few samples lose it.
        assert!(comparison.no_stable_range <= 0.005 && comparison.no_capsize == 0.0, "{name}");
    }
}

#[test]
fn the_bicycles_the_first_order_cannot_describe() {
    // Balanceassistv1: its steer axis tilt is so uncertain (its stored λ ± 0.05 rad) that the
    // speeds are visibly nonlinear in it and some samples have no stable range.
    let balance = compare("Balanceassistv1", 2000);
    let (_, std, _, sampled_std) = balance.weave;
    assert!((sampled_std / std - 1.0).abs() > 0.05, "±{std} first order, ±{sampled_std} sampled");
    assert!(balance.no_stable_range > 0.01, "{}", balance.no_stable_range);
    // Yellowrev: its stable range reaches past 20 m/s, so it has no capsize speed to give.
    let yellowrev = compare("Yellowrev", 2000);
    assert!(yellowrev.capsize.is_none() && yellowrev.no_capsize > 0.99, "{}", yellowrev.no_capsize);
    // Silver: its raw data holds no pendulum measurements.
    let silver = measured("Silver").unwrap_err();
    assert!(silver.contains("no pendulum periods"), "{silver}");
}

/// ∂speed/∂reading for every reading of a raw file against central differences through
/// Moore's method and the critical speeds.
fn check_the_derivative_chain(name: &str) {
    let inputs = measured(name).unwrap();
    let design = Design::new(whipple(), inputs.nominal().clone()).unwrap();
    let first = design.critical_speed_uncertainty(&inputs.covariance(), DEFAULT_MAX_SPEED).unwrap();
    let (weave, capsize) = (first.weave.unwrap(), first.capsize.unwrap());
    let nominal: Vec<f64> = inputs.inputs().iter().map(|input| input.value).collect();
    let speeds = |values: &[f64]| {
        let form = models::canonical_form(whipple(), &inputs.parameters_at(values).unwrap()).unwrap();
        let result = stability(&form, DEFAULT_MAX_SPEED).unwrap();
        (result.weave_speed.unwrap(), result.capsize_speed.unwrap())
    };
    let mut largest: f64 = 0.0;
    for (k, input) in inputs.inputs().iter().enumerate() {
        // Central differences at h and h/2, extrapolated (Richardson): O(h⁴), since some
        // readings (a hanging angle in degrees) enter strongly nonlinearly.
        let step = 1e-4 * input.value.abs().max(1e-2);
        let at = |offset: f64| {
            let mut values = nominal.clone();
            values[k] += offset;
            speeds(&values)
        };
        let central = |h: f64| {
            let (up, down) = (at(h), at(-h));
            ((up.0 - down.0) / (2.0 * h), (up.1 - down.1) / (2.0 * h))
        };
        let (coarse, fine) = (central(step), central(step / 2.0));
        let extrapolated = ((4.0 * fine.0 - coarse.0) / 3.0, (4.0 * fine.1 - coarse.1) / 3.0);
        for (what, exact, difference) in
            [("weave", weave.gradient[k], extrapolated.0), ("capsize", capsize.gradient[k], extrapolated.1)]
        {
            let error = (exact - difference).abs() / exact.abs().max(1e-3);
            largest = largest.max(error);
            assert!(
                error <= 1e-6,
                "{name} {what} ∂/∂{}: exact {exact:e}, central differences {difference:e}",
                input.name
            );
        }
    }
    eprintln!("{name}: {} readings, largest relative difference {largest:.1e}", inputs.inputs().len());
}

#[test]
fn the_derivative_chain_from_a_raw_reading_to_the_speeds_matches_finite_differences() {
    // Browser: wheelbase, head tube angle and fork offset; Rigid: the steer axis tilt solved
    // from table heights.
    check_the_derivative_chain("Browser");
    check_the_derivative_chain("Rigid");
}
