//! Monte Carlo uncertainty of the critical speeds: the independent inputs sampled from
//! normal distributions, the parameters and the critical speeds recomputed for each sample.
//!
//! Each sample draws from its own generator, seeded from the run's seed and the sample's
//! index, and the statistics are taken in index order: a run is the same, bit for bit, for a
//! seed whatever the number of threads.

use rand::SeedableRng;
use rand::rngs::StdRng;
use rand_distr::{Distribution, StandardNormal};
use rayon::prelude::*;
use serde::Serialize;

use crate::Design;
use crate::control::Feedback;
use crate::models::Model;

use super::{UncertainInputs, UncertaintyError};

/// Most samples a run takes: at about 0.1 ms of one core each, a run ends within seconds,
/// and the speeds kept for the percentiles stay below 2 MB.
pub const MAX_SAMPLES: usize = 100_000;

/// How many samples, from which seed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MonteCarlo {
    /// The number of samples, 1 to [`MAX_SAMPLES`].
    pub samples: usize,
    /// The seed of the run.
    pub seed: u64,
}

/// The distribution of one critical speed over the samples that have it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SampleStatistics {
    /// How many samples have the speed.
    pub samples: usize,
    /// Mean (m/s).
    pub mean: f64,
    /// Standard deviation, with the n − 1 of an unbiased variance (m/s).
    pub std: f64,
    /// 5th percentile (m/s).
    pub p5: f64,
    /// 95th percentile (m/s).
    pub p95: f64,
}

/// The result of a Monte Carlo run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MonteCarloSummary {
    /// The number of samples drawn.
    pub samples: usize,
    /// The seed.
    pub seed: u64,
    /// The weave speed over the samples that have one.
    pub weave_speed: Option<SampleStatistics>,
    /// The capsize speed over the samples whose stable range ends at one.
    pub capsize_speed: Option<SampleStatistics>,
    /// The fraction of the valid samples with no self-stable range (no weave speed).
    pub no_stable_range_fraction: f64,
    /// The fraction of the valid samples with a weave speed whose stable range reaches the
    /// maximum speed (no capsize speed below it).
    pub no_capsize_fraction: f64,
    /// The fraction of the samples whose parameters are not physical (e.g. a negative mass
    /// drawn) or cannot be analysed; they count in no other fraction.
    pub invalid_fraction: f64,
}

/// What one sample gives: `None` when its parameters are not a valid design.
type Outcome = Option<(Option<f64>, Option<f64>)>;

/// The Monte Carlo run `plan` of `inputs` for the model and feedback of `design`, the
/// critical speeds on `[0, max_speed]`; `progress` is called once per sample done.
pub fn run(
    design: &Design,
    inputs: &UncertainInputs,
    plan: MonteCarlo,
    max_speed: f64,
    progress: &(dyn Fn() + Sync),
) -> Result<MonteCarloSummary, UncertaintyError> {
    if !(1..=MAX_SAMPLES).contains(&plan.samples) {
        return Err(UncertaintyError::SampleCount { requested: plan.samples });
    }
    // The speed range is checked on the design itself, so that a sample fails only on its
    // own parameters.
    design.stability(max_speed)?;
    let (model, feedback) = (design.model(), design.feedback());
    let outcomes: Vec<Outcome> = (0..plan.samples)
        .into_par_iter()
        .map(|index| {
            let outcome = sample(model, feedback, inputs, plan.seed, index, max_speed);
            progress();
            outcome
        })
        .collect();
    Ok(summarise(plan, &outcomes))
}

fn sample(
    model: &'static Model,
    feedback: &Feedback,
    inputs: &UncertainInputs,
    seed: u64,
    index: usize,
    max_speed: f64,
) -> Outcome {
    let mut random = StdRng::seed_from_u64(sample_seed(seed, index));
    let values: Vec<f64> = inputs
        .inputs()
        .iter()
        .map(|input| {
            let z: f64 = StandardNormal.sample(&mut random);
            input.value + input.std * z
        })
        .collect();
    let set = inputs.parameters_at(&values).ok()?;
    let mut design = Design::new(model, set).ok()?;
    if !feedback.is_empty() {
        design = design.with_feedback(feedback.clone()).ok()?;
    }
    let stability = design.stability(max_speed).ok()?;
    Some((stability.weave_speed, stability.capsize_speed))
}

/// The seed of sample `index` of a run: SplitMix64's finaliser of the two, so that
/// neighbouring indices and seeds give unrelated generators.
fn sample_seed(seed: u64, index: usize) -> u64 {
    let mut z = seed.wrapping_add((index as u64).wrapping_add(1).wrapping_mul(0x9E37_79B9_7F4A_7C15));
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

fn summarise(plan: MonteCarlo, outcomes: &[Outcome]) -> MonteCarloSummary {
    let valid: Vec<(Option<f64>, Option<f64>)> = outcomes.iter().flatten().copied().collect();
    let weave: Vec<f64> = valid.iter().filter_map(|s| s.0).collect();
    let capsize: Vec<f64> = valid.iter().filter_map(|s| s.1).collect();
    let fraction = |count: usize, of: usize| if of == 0 { 0.0 } else { count as f64 / of as f64 };
    MonteCarloSummary {
        samples: plan.samples,
        seed: plan.seed,
        weave_speed: statistics(weave.clone()),
        capsize_speed: statistics(capsize),
        no_stable_range_fraction: fraction(valid.len() - weave.len(), valid.len()),
        no_capsize_fraction: fraction(valid.iter().filter(|s| s.0.is_some() && s.1.is_none()).count(), valid.len()),
        invalid_fraction: fraction(outcomes.len() - valid.len(), outcomes.len()),
    }
}

/// Mean, standard deviation and the 5th and 95th percentiles (linear interpolation between
/// order statistics) of `values`, `None` when empty.
fn statistics(mut values: Vec<f64>) -> Option<SampleStatistics> {
    let n = values.len();
    if n == 0 {
        return None;
    }
    // Shifted by a sample, so that equal samples give their value and a zero deviation
    // exactly, and spread ones lose less to rounding.
    let shift = values[0];
    let mean = shift + values.iter().map(|x| x - shift).sum::<f64>() / n as f64;
    let std =
        if n > 1 { (values.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt() } else { 0.0 };
    values.sort_by(f64::total_cmp);
    let percentile = |q: f64| {
        let rank = q * (n - 1) as f64;
        let (below, fraction) = (rank.floor() as usize, rank.fract());
        let above = (below + 1).min(n - 1);
        values[below] + fraction * (values[above] - values[below])
    };
    Some(SampleStatistics { samples: n, mean, std, p5: percentile(0.05), p95: percentile(0.95) })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models;
    use crate::params::library;

    fn rigid() -> (Design, UncertainInputs) {
        let whipple = models::find("whipple").unwrap();
        let set = library::bicycle("Rigid").unwrap();
        let inputs = UncertainInputs::from_parameter_set(whipple, &set).unwrap();
        (Design::new(whipple, set).unwrap(), inputs)
    }

    #[test]
    fn first_order_agrees_with_monte_carlo_for_independent_parameters() {
        let (design, inputs) = rigid();
        let first = design.critical_speed_uncertainty(&inputs.covariance(), 20.0).unwrap();
        let plan = MonteCarlo { samples: 4000, seed: 7 };
        let sampled = design.monte_carlo(&inputs, plan, 20.0, &|| {}).unwrap();
        assert_eq!(sampled.invalid_fraction, 0.0);
        for (what, first, sampled) in [
            ("weave", first.weave.unwrap(), sampled.weave_speed.unwrap()),
            ("capsize", first.capsize.unwrap(), sampled.capsize_speed.unwrap()),
        ] {
            assert!(first.std > 0.0);
            let relative = (sampled.std - first.std).abs() / first.std;
            assert!(relative <= 0.05, "{what}: first order {} m/s, Monte Carlo {} m/s", first.std, sampled.std);
            assert!((sampled.mean - first.speed).abs() <= 0.2 * first.std, "{what}: {sampled:?} vs {first:?}");
            assert!(sampled.p5 < first.speed && first.speed < sampled.p95, "{what}: {sampled:?}");
        }
    }

    #[test]
    fn zero_uncertainties_give_zero_spread() {
        // The benchmark's file gives every parameter as exact (`±0`).
        let whipple = models::find("whipple").unwrap();
        let set = library::bicycle("Benchmark").unwrap();
        let inputs = UncertainInputs::from_parameter_set(whipple, &set).unwrap();
        assert!(inputs.inputs().iter().all(|input| input.std == 0.0));
        let design = Design::new(whipple, set).unwrap();
        let first = design.critical_speed_uncertainty(&inputs.covariance(), 20.0).unwrap();
        let weave = first.weave.unwrap();
        assert_eq!((weave.std, weave.contributors.len()), (0.0, 0));
        let sampled = design.monte_carlo(&inputs, MonteCarlo { samples: 50, seed: 1 }, 20.0, &|| {}).unwrap();
        let statistics = sampled.weave_speed.unwrap();
        assert_eq!((statistics.std, statistics.mean, statistics.p5), (0.0, weave.speed, weave.speed));
    }

    #[test]
    fn one_uncertain_input_takes_the_whole_variance() {
        let whipple = models::find("whipple").unwrap();
        let mut set = library::benchmark();
        set.set_uncertainty("c", 0.002);
        set.set_uncertainty("w", 0.0);
        let inputs = UncertainInputs::from_parameter_set(whipple, &set).unwrap();
        let design = Design::new(whipple, set).unwrap();
        let first = design.critical_speed_uncertainty(&inputs.covariance(), 20.0).unwrap();
        let sensitivities = design.critical_speed_sensitivities(20.0).unwrap();
        let trail = sensitivities.parameters.iter().position(|&p| p == "c").unwrap();
        let weave = first.weave.unwrap();
        assert_eq!(weave.contributors, [("c".to_string(), 1.0)]);
        assert_eq!(weave.std, (sensitivities.weave.unwrap().gradient[trail] * 0.002).abs());
    }

    #[test]
    fn a_seed_gives_the_same_run_on_any_number_of_threads() {
        let (design, inputs) = rigid();
        let plan = MonteCarlo { samples: 300, seed: 42 };
        let on = |threads: usize| {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
            pool.install(|| design.monte_carlo(&inputs, plan, 20.0, &|| {}).unwrap())
        };
        let one = on(1);
        assert_eq!(one, on(2));
        assert_eq!(one, on(3));
        assert_ne!(one, design.monte_carlo(&inputs, MonteCarlo { seed: 43, ..plan }, 20.0, &|| {}).unwrap());
    }

    #[test]
    fn sample_counts_are_capped_and_progress_is_reported() {
        let (design, inputs) = rigid();
        for samples in [0, MAX_SAMPLES + 1] {
            let error = design.monte_carlo(&inputs, MonteCarlo { samples, seed: 1 }, 20.0, &|| {}).unwrap_err();
            assert!(error.to_string().contains("expected 1 to 100000 samples"), "{error}");
        }
        let done = std::sync::atomic::AtomicUsize::new(0);
        let count = || {
            done.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        };
        design.monte_carlo(&inputs, MonteCarlo { samples: 20, seed: 1 }, 20.0, &count).unwrap();
        assert_eq!(done.into_inner(), 20);
    }

    #[test]
    fn percentiles_interpolate_between_order_statistics() {
        let statistics = statistics((0..=100).rev().map(f64::from).collect()).unwrap();
        assert_eq!((statistics.mean, statistics.p5, statistics.p95, statistics.samples), (50.0, 5.0, 95.0, 101));
        let two = statistics_of(&[1.0, 2.0]);
        assert!((two.p5 - 1.05).abs() < 1e-15 && (two.std - 0.5f64.sqrt()).abs() < 1e-15);
    }

    fn statistics_of(values: &[f64]) -> SampleStatistics {
        statistics(values.to_vec()).unwrap()
    }
}
