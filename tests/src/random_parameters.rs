//! Random, physically valid parameter sets around a base bicycle, so that evaluators can be
//! compared over a region of parameter space rather than at the benchmark point alone.

use std::f64::consts::FRAC_PI_2;
use std::fmt;
use std::ops::RangeInclusive;

use rand::rngs::Xoshiro256PlusPlus;
use rand::{Rng, RngExt, SeedableRng};

use crate::appendix_a::BenchmarkParameters;

/// Factors on each mass, each length (w, c, rR, rF, xB, zB, xH, zH) and the steer axis
/// tilt, drawn independently.
pub const SCALAR_FACTORS: RangeInclusive<f64> = 0.8..=1.2;

/// Factors on a whole inertia tensor, one per body, so that its shape is kept.
pub const INERTIA_FACTORS: RangeInclusive<f64> = 0.5..=1.5;

/// `n` random parameter sets around `base` (see [`draw`]) from a generator seeded with
/// `seed`. xoshiro256++ is a fixed algorithm, unlike `StdRng`, so a seed gives the same sets
/// on every platform and with every version of `rand`.
pub fn draws(base: &BenchmarkParameters, n: usize, seed: u64) -> Result<Vec<BenchmarkParameters>, Unphysical> {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
    (0..n).map(|_| draw(&mut rng, base)).collect()
}

/// A random parameter set around `base`: every mass, length and the steer axis tilt scaled
/// by its own factor from [`SCALAR_FACTORS`], each body's inertia tensor by one factor from
/// [`INERTIA_FACTORS`]; g is kept.
///
/// Positive factors keep every sign, and a common factor keeps an inertia tensor positive
/// definite and within the triangle inequalities (a wheel's tensor is then scaled down where
/// its axial moment would exceed its mass times its radius squared), so a draw can only leave the physical
/// region through the steer axis tilt, for a base tilted more than 75°. Such draws are
/// redrawn; every tilt factor up to 1 is accepted, so at least half of all draws are.
///
/// Fails, without drawing, when `base` itself is not physical.
pub fn draw(rng: &mut impl Rng, base: &BenchmarkParameters) -> Result<BenchmarkParameters, Unphysical> {
    check_physical(base)?;
    loop {
        let candidate = scaled(rng, base);
        if check_physical(&candidate).is_ok() {
            return Ok(candidate);
        }
    }
}

fn scaled(rng: &mut impl Rng, base: &BenchmarkParameters) -> BenchmarkParameters {
    let mut p = *base;
    let scalars = [
        &mut p.w, &mut p.c, &mut p.lam, &mut p.rR, &mut p.rF, &mut p.xB, &mut p.zB, &mut p.xH, &mut p.zH, &mut p.mR,
        &mut p.mB, &mut p.mH, &mut p.mF,
    ];
    for scalar in scalars {
        scale_together(rng, [scalar], SCALAR_FACTORS);
    }
    scale_together(rng, [&mut p.IRxx, &mut p.IRyy], INERTIA_FACTORS);
    scale_together(rng, [&mut p.IBxx, &mut p.IByy, &mut p.IBzz, &mut p.IBxz], INERTIA_FACTORS);
    scale_together(rng, [&mut p.IHxx, &mut p.IHyy, &mut p.IHzz, &mut p.IHxz], INERTIA_FACTORS);
    scale_together(rng, [&mut p.IFxx, &mut p.IFyy], INERTIA_FACTORS);
    within_rim(&mut p.IRxx, &mut p.IRyy, p.mR, p.rR);
    within_rim(&mut p.IFxx, &mut p.IFyy, p.mF, p.rF);
    p
}

/// Scales a wheel's tensor down, keeping its shape, where its axial moment exceeds m r²,
/// the moment with all its mass at the rim, which no wheel of that mass and radius exceeds.
fn within_rim(diametral: &mut f64, axial: &mut f64, mass: f64, radius: f64) {
    let factor = (mass * radius * radius / *axial).min(1.0);
    *diametral *= factor;
    *axial *= factor;
}

fn scale_together<const N: usize>(rng: &mut impl Rng, values: [&mut f64; N], factors: RangeInclusive<f64>) {
    let factor = rng.random_range(factors);
    for value in values {
        *value *= factor;
    }
}

/// Checks that `p` describes a bicycle that can exist: positive masses, wheel radii and
/// wheelbase, a steer axis that is not horizontal, and inertia tensors that some mass
/// distribution has (positive principal moments, each at most the sum of the other two).
pub fn check_physical(p: &BenchmarkParameters) -> Result<(), Unphysical> {
    let positive = [("w", p.w), ("rR", p.rR), ("rF", p.rF), ("mR", p.mR), ("mB", p.mB), ("mH", p.mH), ("mF", p.mF)];
    if let Some((parameter, value)) = positive.into_iter().find(|&(_, value)| value.is_nan() || value <= 0.0) {
        return Err(Unphysical::NotPositive { parameter, value });
    }
    if p.lam.is_nan() || p.lam.abs() >= FRAC_PI_2 {
        return Err(Unphysical::SteerAxisTilt { lam: p.lam });
    }
    let bodies = [
        ("rear wheel R", principal_moments(p.IRxx, p.IRyy, p.IRxx, 0.0)),
        ("rear frame B", principal_moments(p.IBxx, p.IByy, p.IBzz, p.IBxz)),
        ("front frame H", principal_moments(p.IHxx, p.IHyy, p.IHzz, p.IHxz)),
        ("front wheel F", principal_moments(p.IFxx, p.IFyy, p.IFxx, 0.0)),
    ];
    for (body, moments) in bodies {
        let sum: f64 = moments.iter().sum();
        let requirement = if !moments.iter().all(|&moment| moment > 0.0) {
            InertiaRequirement::Positive
        } else if !moments.iter().all(|&moment| moment <= sum - moment) {
            InertiaRequirement::TriangleInequality
        } else {
            continue;
        };
        return Err(Unphysical::Inertia { body, principal_moments: moments, requirement });
    }
    Ok(())
}

/// Principal moments of inertia of a tensor with the bicycle's symmetry: the y axis is a
/// principal axis, the other two follow from the x–z block.
fn principal_moments(ixx: f64, iyy: f64, izz: f64, ixz: f64) -> [f64; 3] {
    let mean = (ixx + izz) / 2.0;
    let radius = ((ixx - izz) / 2.0).hypot(ixz);
    [mean + radius, iyy, mean - radius]
}

/// Why a parameter set cannot describe a real bicycle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Unphysical {
    /// A mass, wheel radius or the wheelbase is not positive.
    NotPositive { parameter: &'static str, value: f64 },
    /// The steer axis is horizontal or tilted past it.
    SteerAxisTilt { lam: f64 },
    /// No mass distribution has this body's inertia tensor.
    Inertia { body: &'static str, principal_moments: [f64; 3], requirement: InertiaRequirement },
}

/// The property of the principal moments of inertia that a tensor lacks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InertiaRequirement {
    /// All three must be positive.
    Positive,
    /// Each must be at most the sum of the other two.
    TriangleInequality,
}

impl fmt::Display for Unphysical {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Unphysical::NotPositive { parameter, value } => {
                write!(f, "benchmark parameter `{parameter}` = {value} must be positive")
            }
            Unphysical::SteerAxisTilt { lam } => {
                write!(f, "steer axis tilt `lam` = {lam} rad must lie strictly between -π/2 and π/2")
            }
            Unphysical::Inertia { body, principal_moments: [first, second, third], requirement } => {
                let requirement = match requirement {
                    InertiaRequirement::Positive => "must all be positive",
                    InertiaRequirement::TriangleInequality => "must each be at most the sum of the other two",
                };
                write!(
                    f,
                    "the principal moments of inertia of the {body}, {first}, {second} and {third} kg m², {requirement}"
                )
            }
        }
    }
}

impl std::error::Error for Unphysical {}

#[cfg(test)]
mod tests {
    use std::error::Error;

    use super::*;

    const SEED: u64 = 2007;
    const DRAWS: usize = 1000;

    /// Rounding slack when a factor is recovered as drawn / base value.
    const RATIO_ROUNDING: f64 = 1e-14;

    /// The parameters with a factor each, as the draws are specified.
    const SCALARS: [&str; 13] = ["w", "c", "lam", "rR", "rF", "xB", "zB", "xH", "zH", "mR", "mB", "mH", "mF"];

    /// The components of each body's inertia tensor, which share a factor.
    const TENSORS: [&[&str]; 4] =
        [&["IRxx", "IRyy"], &["IBxx", "IByy", "IBzz", "IBxz"], &["IHxx", "IHyy", "IHzz", "IHxz"], &["IFxx", "IFyy"]];

    fn benchmark() -> Result<BenchmarkParameters, Box<dyn Error>> {
        Ok(BenchmarkParameters::meijaard2007()?)
    }

    fn value(p: &BenchmarkParameters, name: &str) -> f64 {
        p.to_pairs()
            .into_iter()
            .find_map(|(n, v)| (n == name).then_some(v))
            .unwrap_or_else(|| panic!("no benchmark parameter `{name}`"))
    }

    /// The factor each draw applied to parameter `name`.
    fn factors(base: &BenchmarkParameters, sets: &[BenchmarkParameters], name: &str) -> Vec<f64> {
        sets.iter().map(|set| value(set, name) / value(base, name)).collect()
    }

    /// Asserts that `factors` lie in `range` and come within 1 % of the range's width to both ends.
    fn assert_spans(name: &str, factors: &[f64], range: &RangeInclusive<f64>) {
        let (low, high) = (*range.start(), *range.end());
        let near = 0.01 * (high - low);
        let min = factors.iter().copied().fold(f64::INFINITY, f64::min);
        let max = factors.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        assert!(
            min >= low - RATIO_ROUNDING && max <= high + RATIO_ROUNDING,
            "{name}: factors {min}..{max} outside {range:?}"
        );
        assert!(min < low + near && max > high - near, "{name}: factors {min}..{max} do not span {range:?}");
    }

    #[test]
    fn draws_are_physical_and_span_the_factor_ranges() -> Result<(), Box<dyn Error>> {
        let base = benchmark()?;
        let sets = draws(&base, DRAWS, SEED)?;
        assert_eq!(sets.len(), DRAWS);
        for set in &sets {
            check_physical(set)?;
            assert_eq!(set.g, base.g, "g is not scaled");
        }
        for name in SCALARS {
            assert_spans(name, &factors(&base, &sets, name), &SCALAR_FACTORS);
        }
        for components in TENSORS {
            let tensor_factors = factors(&base, &sets, components[0]);
            assert_spans(components[0], &tensor_factors, &INERTIA_FACTORS);
            for component in &components[1..] {
                for (draw, (other, first)) in factors(&base, &sets, component).iter().zip(&tensor_factors).enumerate() {
                    assert!(
                        (other - first).abs() <= RATIO_ROUNDING,
                        "draw {draw}: {component} scaled by {other}, {} by {first}",
                        components[0]
                    );
                }
            }
        }
        Ok(())
    }

    #[test]
    fn factors_are_drawn_independently() -> Result<(), Box<dyn Error>> {
        let base = benchmark()?;
        let sets = draws(&base, 1, SEED)?;
        let one_name_per_factor = SCALARS.into_iter().chain(TENSORS.map(|components| components[0]));
        let mut first_draw: Vec<f64> = one_name_per_factor.flat_map(|name| factors(&base, &sets, name)).collect();
        first_draw.sort_by(f64::total_cmp);
        assert!(
            first_draw.windows(2).all(|pair| pair[1] - pair[0] > RATIO_ROUNDING),
            "repeated factors: {first_draw:?}"
        );
        Ok(())
    }

    #[test]
    fn a_seed_reproduces_its_draws() -> Result<(), Box<dyn Error>> {
        let base = benchmark()?;
        assert_eq!(draws(&base, 10, SEED)?, draws(&base, 10, SEED)?);
        assert_ne!(draws(&base, 10, SEED)?, draws(&base, 10, SEED + 1)?);
        Ok(())
    }

    #[test]
    fn draws_past_a_horizontal_steer_axis_are_redrawn() -> Result<(), Box<dyn Error>> {
        let base = BenchmarkParameters { lam: 1.5, ..benchmark()? };
        let sets = draws(&base, DRAWS, SEED)?;
        assert!(sets.iter().all(|set| set.lam < FRAC_PI_2), "a steer axis at or past horizontal was kept");
        // Factors up to π/2 / 1.5 ≈ 1.047 are physical and must still occur.
        let tilt_factors = factors(&base, &sets, "lam");
        assert_spans("lam", &tilt_factors, &(*SCALAR_FACTORS.start()..=FRAC_PI_2 / base.lam));
        Ok(())
    }

    #[test]
    fn an_unphysical_base_is_refused() -> Result<(), Box<dyn Error>> {
        let benchmark = benchmark()?;
        let base = BenchmarkParameters { IRyy: 3.0 * benchmark.IRxx, ..benchmark };
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(SEED);
        let refused = draw(&mut rng, &base);
        assert!(
            matches!(
                refused,
                Err(Unphysical::Inertia {
                    body: "rear wheel R",
                    requirement: InertiaRequirement::TriangleInequality,
                    ..
                })
            ),
            "{refused:?}"
        );
        Ok(())
    }

    #[test]
    fn the_check_names_what_is_unphysical() -> Result<(), Box<dyn Error>> {
        let base = benchmark()?;
        check_physical(&base)?;
        assert_eq!(
            check_physical(&BenchmarkParameters { rF: -0.35, ..base }),
            Err(Unphysical::NotPositive { parameter: "rF", value: -0.35 })
        );
        assert_eq!(
            check_physical(&BenchmarkParameters { lam: FRAC_PI_2, ..base }),
            Err(Unphysical::SteerAxisTilt { lam: FRAC_PI_2 })
        );
        // |IBxz| beyond sqrt(IBxx IBzz) makes the x–z block indefinite.
        let indefinite = check_physical(&BenchmarkParameters { IBxz: 5.1, ..base });
        assert!(
            matches!(
                indefinite,
                Err(Unphysical::Inertia { body: "rear frame B", requirement: InertiaRequirement::Positive, .. })
            ),
            "{indefinite:?}"
        );
        Ok(())
    }
}
