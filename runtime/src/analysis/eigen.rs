//! Eigenvalues of the state matrix A(v) as the roots of the characteristic polynomial.
//!
//! The roots of the real polynomial `p(s) = det(M s² + C(v) s + K(v))` are found by the
//! Aberth–Ehrlich simultaneous iteration (cubically convergent), started on the circles that
//! the Newton polygon of the coefficients predicts (Bini 1996, "Numerical computation of
//! polynomial zeros by means of Aberth's method"). Each root is accepted once `|p(z)|` is at
//! the rounding level of its Horner evaluation or its correction is below its last bit, so
//! every eigenvalue is as accurate as the coefficients allow. Roots within their own error
//! bound of the real axis are returned as real, the others as exact conjugate pairs.

use std::f64::consts::TAU;
use std::ops::{Add, Mul, Sub};

use nalgebra::Complex;

use crate::CanonicalForm;

use super::{AnalysisError, CharacteristicPolynomial, MAX_SPEED};

/// An eigenvalue `(re, im)` in 1/s.
pub type Eigenvalue = (f64, f64);

/// Aberth iterations allowed before the current approximations are returned; well-separated
/// roots converge in well under ten, a double root linearly in a few dozen.
const MAX_ITERATIONS: usize = 80;

/// Newton iterations a warm-started root may take before the Aberth iteration takes over:
/// from a start extrapolated along a fine grid two or three suffice.
const NEWTON_ITERATIONS: usize = 6;

/// The 2n eigenvalues of A(v) at forward speed `v` (m/s), sorted by real part, then
/// imaginary part.
pub fn eigenvalues(form: &CanonicalForm, v: f64) -> Result<Vec<Eigenvalue>, AnalysisError> {
    check_speed(v)?;
    Ok(CharacteristicPolynomial::new(form)?.eigenvalues(v))
}

/// The eigenvalues at each of `speeds` (m/s), each set sorted as by [`eigenvalues`].
pub fn eigenvalue_sweep(form: &CanonicalForm, speeds: &[f64]) -> Result<Vec<Vec<Eigenvalue>>, AnalysisError> {
    speeds.iter().try_for_each(|&v| check_speed(v))?;
    Ok(CharacteristicPolynomial::new(form)?.sweep(speeds))
}

pub(crate) fn check_speed(v: f64) -> Result<(), AnalysisError> {
    if !v.is_finite() {
        Err(AnalysisError::InvalidSpeed { what: "speed", expected: "finite", value: v })
    } else if v.abs() > MAX_SPEED {
        Err(AnalysisError::SpeedAboveLimit { what: "speed", value: v })
    } else {
        Ok(())
    }
}

/// Speeds a sweep warm-starts in a row: each run of this many starts afresh, so that runs
/// can go to different cores and every sweep of the same speeds gives the same eigenvalues,
/// however it is split.
pub const SWEEP_RUN: usize = 1024;

impl CharacteristicPolynomial {
    /// The 2n eigenvalues at forward speed `v` (m/s), sorted by real part, then imaginary part.
    pub fn eigenvalues(&self, v: f64) -> Vec<Eigenvalue> {
        let mut coefficients = vec![0.0; self.degree() + 1];
        self.coefficients_at(v, &mut coefficients);
        let mut finder = RootFinder::default();
        finder.solve(&coefficients);
        finder.sorted_pairs().to_vec()
    }

    /// The eigenvalues at each of `speeds` (m/s), as by [`Self::eigenvalues`]; within each run
    /// of [`SWEEP_RUN`] speeds each set starts the iteration for the next, which saves about
    /// half the work on a fine grid.
    pub fn sweep(&self, speeds: &[f64]) -> Vec<Vec<Eigenvalue>> {
        let mut rows = Vec::with_capacity(speeds.len());
        self.sweep_with(speeds, |_, row| rows.push(row.to_vec()));
        rows
    }

    /// [`Self::sweep`] on all cores, run by run; the same eigenvalues.
    pub fn par_sweep(&self, speeds: &[f64]) -> Vec<Vec<Eigenvalue>> {
        use rayon::prelude::*;
        let runs: Vec<Vec<Vec<Eigenvalue>>> = speeds.par_chunks(SWEEP_RUN).map(|run| self.sweep(run)).collect();
        runs.into_iter().flatten().collect()
    }

    /// Calls `visit(i, eigenvalues)` for each of `speeds` in order, with the eigenvalues of
    /// [`Self::sweep`], without allocating a set per speed.
    pub fn sweep_with(&self, speeds: &[f64], mut visit: impl FnMut(usize, &[Eigenvalue])) {
        let mut coefficients = vec![0.0; self.degree() + 1];
        let mut finder = RootFinder::default();
        for (i, &v) in speeds.iter().enumerate() {
            if i % SWEEP_RUN == 0 {
                finder.forget();
            }
            // Each root moves about as far as it moved over the last step, scaled by the steps.
            let stride = if i >= 2 { (v - speeds[i - 1]) / (speeds[i - 1] - speeds[i - 2]) } else { 0.0 };
            self.coefficients_at(v, &mut coefficients);
            finder.solve_next(&coefficients, if stride.is_finite() { stride } else { 0.0 });
            visit(i, finder.sorted_pairs());
        }
    }
}

/// Roots of one real polynomial after another, with its buffers allocated once; each
/// iteration starts from the previous roots when there are as many and none is zero.
#[derive(Default)]
struct RootFinder {
    /// The roots of the last polynomial solved.
    z: Vec<Complex<f64>>,
    /// The roots of the polynomial before, in the order of `z`, when it had as many.
    before: Vec<Complex<f64>>,
    /// Where [`Self::solve_next`] starts Newton's method.
    start: Vec<Complex<f64>>,
    converged: Vec<bool>,
    /// Radius of a disc about each converged `z[i]` known to contain a root.
    uncertainty: Vec<f64>,
    sorted: Vec<Eigenvalue>,
    /// The factors [`nudge`] moves each previous root by before the next iteration.
    nudges: Vec<Complex<f64>>,
}

impl RootFinder {
    /// Starts the next polynomial afresh, not from the last one's roots.
    fn forget(&mut self) {
        self.z.clear();
        self.before.clear();
    }

    /// [`Self::solve`] for the next polynomial of a family whose roots move smoothly: each
    /// previous root, moved on by `stride` times its last move, starts Newton's method on its
    /// own. The result is kept only when every root's inclusion disc is disjoint from the
    /// others', which proves that each holds a root of its own, so that no root is found twice
    /// or missed; otherwise (a pair about to split or merge) the Aberth iteration takes over.
    fn solve_next(&mut self, c: &[f64], stride: f64) -> &[Complex<f64>] {
        let degree = c.len() - 1;
        let warm = self.z.len() == degree && c[0] != 0.0 && self.z.iter().all(|z| z.norm_sqr() > 0.0);
        if !warm {
            self.before.clear();
            return self.solve(c);
        }
        self.start.clear();
        if self.before.len() == degree {
            self.start.extend(self.z.iter().zip(&self.before).map(|(&z, &before)| z + (z - before) * stride));
        } else {
            self.start.extend_from_slice(&self.z);
        }
        std::mem::swap(&mut self.before, &mut self.z);
        self.uncertainty.clear();
        self.uncertainty.resize(degree, f64::INFINITY);
        // The polynomial is real: a start that is the exact conjugate of an earlier one ends
        // at the conjugate of where that one ended.
        let origin = &mut self.z;
        origin.clone_from(&self.start);
        let start = &mut self.start;
        let radii = &mut self.uncertainty;
        let mut found = true;
        for i in 0..degree {
            if let Some(j) = (0..i).find(|&j| origin[i].im < 0.0 && origin[j] == origin[i].conj()) {
                (start[i], radii[i]) = (start[j].conj(), radii[j]);
            } else if !newton(c, &mut start[i], &mut radii[i]) {
                found = false;
                break;
            }
        }
        let separated = |i: usize, j: usize| (start[i] - start[j]).norm_sqr().sqrt() > radii[i] + radii[j];
        if found && (0..degree).all(|i| (i + 1..degree).all(|j| separated(i, j))) {
            make_conjugate_symmetric(start, radii);
            std::mem::swap(&mut self.z, start);
        } else {
            self.z.clone_from(&self.before);
            self.solve(c);
        }
        &self.z
    }

    /// Roots of the real polynomial `Σ c[k] s^k` (`c` constant term first, last entry
    /// non-zero): real roots with a zero imaginary part, complex ones as exact conjugate pairs.
    fn solve(&mut self, c: &[f64]) -> &[Complex<f64>] {
        // Exact zero roots (a coordinate without stiffness) are split off: the Newton polygon
        // needs a non-zero constant term.
        let zero_roots = c.iter().take_while(|&&a| a == 0.0).count();
        let c = &c[zero_roots..];
        let degree = c.len() - 1;
        let z = &mut self.z;
        if z.len() == degree && z.iter().all(|z| z.norm_sqr() > 0.0) {
            if self.nudges.len() != degree {
                self.nudges = nudges(degree);
            }
            z.iter_mut().zip(&self.nudges).for_each(|(z, nudge)| *z *= nudge);
        } else {
            *z = newton_polygon_guesses(c);
        }
        let converged = &mut self.converged;
        converged.clear();
        converged.resize(degree, false);
        let uncertainty = &mut self.uncertainty;
        uncertainty.clear();
        uncertainty.resize(degree, f64::INFINITY);
        for _ in 0..MAX_ITERATIONS {
            let mut moved = false;
            for i in 0..degree {
                if converged[i] {
                    continue;
                }
                let horner = Horner::at(c, z[i]);
                let Some(step) = aberth_step(&horner, z, i) else {
                    converged[i] = true;
                    uncertainty[i] = horner.inclusion_radius(degree);
                    continue;
                };
                z[i] -= step;
                moved = true;
                // A step below the last bit of z cannot be improved on.
                if step.norm_sqr() <= (f64::EPSILON * f64::EPSILON) * z[i].norm_sqr() {
                    converged[i] = true;
                    uncertainty[i] = horner.inclusion_radius(degree) + step.norm_sqr().sqrt();
                }
            }
            if !moved {
                break;
            }
        }
        for i in (0..degree).filter(|&i| !converged[i]) {
            uncertainty[i] = Horner::at(c, z[i]).inclusion_radius(degree);
        }
        make_conjugate_symmetric(z, uncertainty);
        z.extend(std::iter::repeat_n(Complex::new(0.0, 0.0), zero_roots));
        z
    }

    /// The last roots as eigenvalues sorted by real part, then imaginary part.
    fn sorted_pairs(&mut self) -> &[Eigenvalue] {
        self.sorted.clear();
        self.sorted.extend(self.z.iter().map(|z| (z.re, z.im)));
        self.sorted.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
        &self.sorted
    }
}

/// Roots of the real polynomial `Σ c[k] s^k` (`c` constant term first, last entry non-zero):
/// real roots with a zero imaginary part, complex ones as exact conjugate pairs.
pub(crate) fn polynomial_roots(c: &[f64]) -> Vec<Complex<f64>> {
    RootFinder::default().solve(c).to_vec()
}

/// Polishes `z` towards a root of `Σ c[k] s^k` by Newton's method, with the acceptance test
/// of the Aberth iteration; sets `radius` to that of a disc about the result that contains a
/// root. `false` when it does not converge within [`NEWTON_ITERATIONS`]. A real start stays
/// real, so it is iterated in real arithmetic, a quarter of the work.
fn newton(c: &[f64], z: &mut Complex<f64>, radius: &mut f64) -> bool {
    if z.im == 0.0 {
        let mut x = z.re;
        let found = newton_in(c, &mut x, radius);
        z.re = x;
        found
    } else {
        newton_in(c, z, radius)
    }
}

fn newton_in<T: Point>(c: &[f64], z: &mut T, radius: &mut f64) -> bool {
    let degree = c.len() - 1;
    for _ in 0..NEWTON_ITERATIONS {
        let horner = Horner::at(c, *z);
        if horner.at_rounding_level() {
            *radius = horner.inclusion_radius(degree);
            return true;
        }
        if horner.derivative.modulus_squared() == 0.0 {
            return false;
        }
        let step = horner.value.over(horner.derivative);
        *z = *z - step;
        if step.modulus_squared() <= (f64::EPSILON * f64::EPSILON) * z.modulus_squared() {
            *radius = horner.inclusion_radius(degree) + step.modulus_squared().sqrt();
            return true;
        }
    }
    false
}

/// A point at which a real polynomial is evaluated: a real number or a complex one.
trait Point: Copy + Add<Output = Self> + Add<f64, Output = Self> + Sub<Output = Self> + Mul<Output = Self> {
    fn from_real(x: f64) -> Self;
    fn modulus_squared(self) -> f64;
    /// `self / divisor`, `divisor` not zero.
    fn over(self, divisor: Self) -> Self;
}

impl Point for f64 {
    fn from_real(x: f64) -> Self {
        x
    }

    fn modulus_squared(self) -> f64 {
        self * self
    }

    fn over(self, divisor: Self) -> Self {
        self / divisor
    }
}

impl Point for Complex<f64> {
    fn from_real(x: f64) -> Self {
        Complex::new(x, 0.0)
    }

    fn modulus_squared(self) -> f64 {
        self.norm_sqr()
    }

    fn over(self, divisor: Self) -> Self {
        self * reciprocal(divisor)
    }
}

/// The correction to `z[i]`, from `p` and `p'` there: Newton's step `p / p'` corrected for
/// the other approximations, `p / (p' - p Σ_j 1/(z_i - z_j))`. `None` when `p(z_i)` is at the
/// rounding level, or at a stationary point where there is no direction to move in.
fn aberth_step(horner: &Horner, z: &[Complex<f64>], i: usize) -> Option<Complex<f64>> {
    if horner.at_rounding_level() {
        return None;
    }
    let repulsion: Complex<f64> = (0..z.len()).filter(|&j| j != i).map(|j| reciprocal(z[i] - z[j])).sum();
    let denominator = horner.derivative - horner.value * repulsion;
    (denominator != Complex::new(0.0, 0.0)).then(|| horner.value * reciprocal(denominator))
}

/// `1 / z` with one division (the library's takes two).
fn reciprocal(z: Complex<f64>) -> Complex<f64> {
    let scale = 1.0 / z.norm_sqr();
    Complex::new(z.re * scale, -z.im * scale)
}

/// `p(z)`, `p'(z)` and a bound on the rounding error of the computed `p(z)`.
struct Horner<T = Complex<f64>> {
    value: T,
    derivative: T,
    error_bound: f64,
}

impl<T: Point> Horner<T> {
    fn at(c: &[f64], z: T) -> Self {
        let degree = c.len() - 1;
        let modulus = z.modulus_squared().sqrt();
        let mut value = T::from_real(c[degree]);
        let mut derivative = T::from_real(0.0);
        let mut magnitude = c[degree].abs();
        for &a in c[..degree].iter().rev() {
            derivative = derivative * z + value;
            value = value * z + a;
            magnitude = magnitude * modulus + a.abs();
        }
        // Horner's rounding error is below about 2·degree·ε·Σ|c_k||z|^k (Higham, §5.1); the
        // factor 2 more covers complex multiplication.
        let error_bound = 4.0 * degree as f64 * f64::EPSILON * magnitude;
        Self { value, derivative, error_bound }
    }

    fn at_rounding_level(&self) -> bool {
        self.value.modulus_squared() <= self.error_bound * self.error_bound
    }

    /// Radius of a disc about `z` that contains a root: degree · |p/p'| (with p inflated by
    /// its rounding error).
    fn inclusion_radius(&self, degree: usize) -> f64 {
        degree as f64 * (self.value.modulus_squared().sqrt() + self.error_bound)
            / self.derivative.modulus_squared().sqrt()
    }
}

/// Starting points on the circles whose radii the upper convex hull of `(k, ln|c_k|)` gives:
/// an edge from `k0` to `k1` stands for `k1 - k0` roots of modulus `(|c_k0| / |c_k1|)^(1/(k1-k0))`.
/// The angles are offset so that no start is real and the set is not conjugate-symmetric;
/// a symmetric start would stay symmetric and could not split a pair into two real roots.
fn newton_polygon_guesses(c: &[f64]) -> Vec<Complex<f64>> {
    let degree = c.len() - 1;
    let mut hull: Vec<(f64, f64)> = Vec::with_capacity(c.len());
    for (k, a) in c.iter().enumerate().filter(|(_, a)| **a != 0.0) {
        let point = (k as f64, a.abs().ln());
        while let [.., before, last] = hull[..] {
            let cross = (last.0 - before.0) * (point.1 - before.1) - (last.1 - before.1) * (point.0 - before.0);
            if cross < 0.0 {
                break;
            }
            hull.pop();
        }
        hull.push(point);
    }
    const OFFSET: f64 = 0.7;
    let mut guesses = Vec::with_capacity(degree);
    for edge in hull.windows(2) {
        let ((k0, ln0), (k1, ln1)) = (edge[0], edge[1]);
        let count = (k1 - k0) as usize;
        let radius = ((ln0 - ln1) / (k1 - k0)).exp();
        for j in 0..count {
            let angle = TAU * (j as f64 / count as f64 + k0 / degree as f64) + OFFSET;
            guesses.push(Complex::from_polar(radius, angle));
        }
    }
    guesses
}

/// Factors that move the previous roots by 0.1 % in distinct directions (multiples of the
/// golden angle): exactly conjugate or coincident starts would stay so, and could not follow
/// a pair that splits.
fn nudges(count: usize) -> Vec<Complex<f64>> {
    const GOLDEN_ANGLE: f64 = 2.399_963_229_728_653;
    (1..=count).map(|k| 1.0 + Complex::from_polar(1e-3, GOLDEN_ANGLE * k as f64)).collect()
}

/// Makes the converged approximations of a real polynomial's roots exactly
/// conjugate-symmetric: roots within their `uncertainty` of the real axis become real, and
/// each lower member of a pair is replaced by the conjugate of the upper one.
fn make_conjugate_symmetric(z: &mut Vec<Complex<f64>>, uncertainty: &[f64]) {
    for (root, &radius) in z.iter_mut().zip(uncertainty) {
        if root.im.abs() <= radius {
            root.im = 0.0;
        }
    }
    // A member of a pair whose partner was judged real is real too: take the ones nearest
    // the axis on the side with more members.
    let count = |z: &[Complex<f64>], sign: f64| z.iter().filter(|r| r.im * sign > 0.0).count();
    while count(z, 1.0) != count(z, -1.0) {
        let sign = if count(z, 1.0) > count(z, -1.0) { 1.0 } else { -1.0 };
        if let Some(nearest) =
            z.iter_mut().filter(|r| r.im * sign > 0.0).min_by(|a, b| a.im.abs().total_cmp(&b.im.abs()))
        {
            nearest.im = 0.0;
        }
    }
    z.retain(|root| root.im >= 0.0);
    for i in 0..z.len() {
        if z[i].im > 0.0 {
            z.push(z[i].conj());
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::test_data::{benchmark_form, published, with_extra_coordinate};

    fn sorted(mut values: Vec<Eigenvalue>) -> Vec<Eigenvalue> {
        values.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
        values
    }

    fn max_distance(a: &[Eigenvalue], b: &[Eigenvalue]) -> f64 {
        assert_eq!(a.len(), b.len());
        a.iter().zip(b).map(|(x, y)| (x.0 - y.0).hypot(x.1 - y.1)).fold(0.0, f64::max)
    }

    /// The published table: (speed, eigenvalues), each set sorted like ours.
    fn published_table() -> Vec<(f64, Vec<Eigenvalue>)> {
        published()["eigenvalue_table_v0_to_10"]["table"]
            .as_array()
            .unwrap()
            .iter()
            .map(|row| {
                let values = row["eigenvalues_re_im"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|pair| (pair[0].as_f64().unwrap(), pair[1].as_f64().unwrap()))
                    .collect();
                (row["v"].as_f64().unwrap(), sorted(values))
            })
            .collect()
    }

    #[test]
    fn matches_published_eigenvalue_table() {
        let form = benchmark_form();
        let table = published_table();
        assert_eq!(table.len(), 11);
        for (v, expected) in &table {
            let got = eigenvalues(&form, *v).unwrap();
            let error = max_distance(&got, expected);
            assert!(error <= 1e-11, "v = {v}: {got:?} vs {expected:?} (error {error:e})");
        }
        let speeds: Vec<f64> = table.iter().map(|(v, _)| *v).collect();
        for (got, (_, expected)) in eigenvalue_sweep(&form, &speeds).unwrap().iter().zip(&table) {
            assert!(max_distance(got, expected) <= 1e-11);
        }
    }

    #[test]
    fn sweep_matches_independent_solutions() {
        let polynomial = CharacteristicPolynomial::new(&benchmark_form()).unwrap();
        let birth = published()["critical_speeds"]["bifurcation_speed_vd"].as_f64().unwrap();
        let speeds: Vec<f64> = (0..=1000).map(|i| 0.01 * i as f64).collect();
        for (&v, swept) in speeds.iter().zip(polynomial.sweep(&speeds)) {
            // Next to the double root both are only accurate to about √ε.
            let tolerance = if (v - birth).abs() < 0.05 { 1e-6 } else { 1e-12 };
            let error = max_distance(&swept, &polynomial.eigenvalues(v));
            assert!(error <= tolerance, "v = {v}: error {error:e}");
        }
    }

    #[test]
    fn a_fine_sweep_follows_pairs_that_split_and_merge() {
        // Across the weave pair's birth (0.684 m/s) both ways, with and without a coupled third
        // coordinate, on a grid fine enough that the extrapolated starts are excellent.
        let forms = [benchmark_form(), with_extra_coordinate(benchmark_form(), 0.3)];
        for form in forms {
            let polynomial = CharacteristicPolynomial::new(&form).unwrap();
            let rising: Vec<f64> = (0..40_000).map(|i| 0.6 + 2.5e-5 * i as f64).collect();
            let falling: Vec<f64> = rising.iter().rev().copied().collect();
            for (&v, swept) in rising
                .iter()
                .chain(&falling)
                .zip(polynomial.sweep(&rising).into_iter().chain(polynomial.sweep(&falling)))
            {
                let alone = polynomial.eigenvalues(v);
                let complex = |values: &[Eigenvalue]| values.iter().filter(|e| e.1 != 0.0).count();
                assert_eq!(complex(&swept), complex(&alone), "v = {v}: {swept:?} against {alone:?}");
                let scale = alone.iter().map(|e| e.0.hypot(e.1)).fold(1.0, f64::max);
                let error = max_distance(&swept, &alone);
                assert!(error <= 1e-6 * scale, "v = {v}: error {error:e}");
            }
        }
    }

    #[test]
    fn warm_starts_that_find_one_root_twice_are_solved_afresh() {
        // Both starts lie next to the root 1 of (s - 1)(s - 2): Newton's method alone would
        // find it twice and miss 2.
        let mut finder =
            RootFinder { z: vec![Complex::new(1.0, 0.0), Complex::new(1.0 + 1e-7, 0.0)], ..Default::default() };
        finder.solve_next(&[2.0, -3.0, 1.0], 0.0);
        assert!(max_distance(finder.sorted_pairs(), &[(1.0, 0.0), (2.0, 0.0)]) <= 1e-15, "{:?}", finder.sorted_pairs());
    }

    #[test]
    fn a_sweep_on_all_cores_is_the_sweep_on_one() {
        let polynomial = CharacteristicPolynomial::new(&benchmark_form()).unwrap();
        let speeds: Vec<f64> = (0..5 * SWEEP_RUN + 17).map(|i| 0.003 * i as f64).collect();
        let one = polynomial.sweep(&speeds);
        assert_eq!(polynomial.par_sweep(&speeds), one);
        let mut visited = Vec::new();
        polynomial.sweep_with(&speeds, |i, row| visited.push((i, row.to_vec())));
        assert!(visited.iter().enumerate().all(|(k, (i, row))| k == *i && *row == one[k]));
    }

    #[test]
    fn real_eigenvalues_are_exactly_real_and_pairs_exactly_conjugate() {
        let polynomial = CharacteristicPolynomial::new(&benchmark_form()).unwrap();
        for v in [0.0, 0.5, 1.0, 4.3, 6.0, 10.0] {
            let values = polynomial.eigenvalues(v);
            let complex: Vec<_> = values.iter().filter(|e| e.1 != 0.0).collect();
            assert_eq!(complex.len(), if v < 0.68 { 0 } else { 2 }, "v = {v}: {values:?}");
            if let [a, b] = complex[..] {
                assert_eq!((a.0, -a.1), (b.0, b.1));
            }
        }
    }

    #[test]
    fn matches_state_matrix_eigenvalues_with_a_coupled_third_coordinate() {
        let form = with_extra_coordinate(benchmark_form(), 0.3);
        for v in [0.0, 2.0, 5.0, 9.0] {
            let got = eigenvalues(&form, v).unwrap();
            let expected: Vec<Eigenvalue> =
                form.state_matrix(v).unwrap().complex_eigenvalues().iter().map(|z| (z.re, z.im)).collect();
            let error = max_distance(&got, &sorted(expected));
            assert!(error <= 1e-9, "v = {v}: {got:?} (error {error:e})");
        }
    }

    #[test]
    fn decoupled_third_coordinate_adds_its_own_roots() {
        let benchmark = benchmark_form();
        let form = with_extra_coordinate(benchmark.clone(), 0.0);
        // The extra coordinate alone: m s² + c s + k with the values `with_extra_coordinate` uses.
        let (m, c, k) = (form.m[(2, 2)], form.c0[(2, 2)], form.ks[(2, 2)]);
        let (re, im) = (-c / (2.0 * m), (4.0 * m * k - c * c).sqrt() / (2.0 * m));
        for v in [0.0, 3.0, 8.0] {
            let mut expected = eigenvalues(&benchmark, v).unwrap();
            expected.extend([(re, -im), (re, im)]);
            let got = eigenvalues(&form, v).unwrap();
            assert!(max_distance(&got, &sorted(expected)) <= 1e-11, "v = {v}: {got:?}");
        }
    }

    #[test]
    fn exact_zero_roots_are_split_off() {
        // s²(s - 1)(s² + 2s + 5) = s⁵ + s⁴ + 3s³ - 5s²
        let roots = polynomial_roots(&[0.0, 0.0, -5.0, 3.0, 1.0, 1.0]);
        let got = sorted(roots.iter().map(|z| (z.re, z.im)).collect());
        let expected = [(-1.0, -2.0), (-1.0, 2.0), (0.0, 0.0), (0.0, 0.0), (1.0, 0.0)];
        assert!(max_distance(&got, &expected) <= 1e-14, "{got:?}");
    }

    #[test]
    fn double_root_is_found_to_square_root_accuracy() {
        // (s - 2)²(s + 3)
        let roots = polynomial_roots(&[12.0, -8.0, -1.0, 1.0]);
        let got = sorted(roots.iter().map(|z| (z.re, z.im)).collect());
        assert!(max_distance(&got, &[(-3.0, 0.0), (2.0, 0.0), (2.0, 0.0)]) <= 1e-7, "{got:?}");
    }

    #[test]
    fn rejects_non_finite_and_too_high_speeds() {
        let error = eigenvalues(&benchmark_form(), f64::NAN).unwrap_err();
        assert!(matches!(error, AnalysisError::InvalidSpeed { what: "speed", .. }));
        let error = eigenvalue_sweep(&benchmark_form(), &[0.0, -2.0 * MAX_SPEED]).unwrap_err();
        assert_eq!(error, AnalysisError::SpeedAboveLimit { what: "speed", value: -2.0 * MAX_SPEED });
    }

    #[test]
    fn matches_state_matrix_eigenvalues_up_to_the_highest_speed() {
        let form = benchmark_form();
        for v in [-MAX_SPEED, MAX_SPEED] {
            let got = eigenvalues(&form, v).unwrap();
            let expected: Vec<Eigenvalue> =
                form.state_matrix(v).unwrap().complex_eigenvalues().iter().map(|z| (z.re, z.im)).collect();
            // The coefficients span many orders of magnitude at this speed (powers of v):
            // both routes lose digits, and agree to about 1e-9 of the largest modulus.
            let scale = expected.iter().map(|e| e.0.hypot(e.1)).fold(0.0, f64::max);
            let error = max_distance(&got, &sorted(expected));
            assert!(error <= 1e-8 * scale, "v = {v}: {got:?} (error {error:e})");
        }
    }
}
