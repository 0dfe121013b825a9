//! The closed form of Appendix A reproduces the canonical matrices that Meijaard et al. (2007)
//! print for the benchmark bicycle, which validates the transcription itself.

use std::error::Error;

use bikedyn_tests::appendix_a::{BenchmarkParameters, CanonicalMatrices, canonical_matrices};

/// The paper prints 14 decimals: a difference of 1e-12 (relative above 1, absolute below)
/// is far more than the print's rounding and the arithmetic's, and far less than any error
/// in a term of the closed form.
const TOLERANCE: f64 = 1e-12;

#[test]
fn closed_form_reproduces_the_published_benchmark_matrices() -> Result<(), Box<dyn Error>> {
    let closed_form = canonical_matrices(&BenchmarkParameters::meijaard2007()?);
    let published = CanonicalMatrices::meijaard2007()?;
    let worst = closed_form.worst_difference(&published);
    assert!(worst.scaled() <= TOLERANCE, "closed form differs from the published matrices: {worst}");
    Ok(())
}
