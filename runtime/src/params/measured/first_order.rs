//! First-order uncertainty arithmetic: a value with its gradient over the independent
//! measured inputs (forward mode, dense over a block of inputs), so that quantities derived
//! from shared measurements stay correlated. [`Real`] lets Moore's method run on it and on
//! plain `f64` (for Monte Carlo samples) from one source.

use std::ops::{Add, Div, Mul, Neg, Sub};

/// The arithmetic Moore's method needs, on `f64` and on [`FirstOrder`].
pub(crate) trait Real:
    Clone
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + for<'a> Add<&'a Self, Output = Self>
    + for<'a> Sub<&'a Self, Output = Self>
    + for<'a> Mul<&'a Self, Output = Self>
    + for<'a> Div<&'a Self, Output = Self>
    + Neg<Output = Self>
    + Add<f64, Output = Self>
    + Sub<f64, Output = Self>
    + Mul<f64, Output = Self>
    + Div<f64, Output = Self>
{
    /// A quantity that depends on no measurement.
    fn constant(value: f64) -> Self;
    /// An input at `value`, its derivative carried in `lane` (a constant without one).
    fn input(value: f64, lane: Option<usize>) -> Self;
    /// The value, without its derivatives.
    fn value(&self) -> f64;
    /// The sine.
    fn sin(&self) -> Self;
    /// The cosine.
    fn cos(&self) -> Self;
    /// The tangent.
    fn tan(&self) -> Self;
    /// The arcsine.
    fn asin(&self) -> Self;
    /// The square root.
    fn sqrt(&self) -> Self;
    /// The square.
    fn squared(&self) -> Self {
        self.clone() * self.clone()
    }
}

impl Real for f64 {
    fn constant(value: f64) -> Self {
        value
    }
    fn input(value: f64, _lane: Option<usize>) -> Self {
        value
    }
    fn value(&self) -> f64 {
        *self
    }
    fn sin(&self) -> Self {
        f64::sin(*self)
    }
    fn cos(&self) -> Self {
        f64::cos(*self)
    }
    fn tan(&self) -> Self {
        f64::tan(*self)
    }
    fn asin(&self) -> Self {
        f64::asin(*self)
    }
    fn sqrt(&self) -> Self {
        f64::sqrt(*self)
    }
}

/// Derivatives carried at once. An estimate seeds the inputs Moore's method reads this many
/// at a time, one evaluation a block: a file whose method reads up to 48 readings (Browser
/// reads 42 of its 50) is one evaluation, and the gradients live on the stack, so the
/// arithmetic allocates nothing.
pub(crate) const LANES: usize = 48;

/// A value and its derivatives with respect to one block of the independent inputs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct FirstOrder {
    pub value: f64,
    /// ∂value/∂input for the block's inputs, one lane each (zeros past the block's end).
    pub gradient: [f64; LANES],
}

impl FirstOrder {
    /// f(self) where f′(self) = `slope`.
    fn chain(&self, value: f64, slope: f64) -> Self {
        let mut gradient = self.gradient;
        gradient.iter_mut().for_each(|d| *d *= slope);
        Self { value, gradient }
    }

    /// The quantity of `value` whose gradient is `da`·∇a + `db`·∇b.
    fn combine(a: &Self, b: &Self, value: f64, da: f64, db: f64) -> Self {
        let mut gradient = a.gradient;
        gradient.iter_mut().zip(&b.gradient).for_each(|(x, y)| *x = da * *x + db * y);
        Self { value, gradient }
    }
}

/// The standard uncertainty of a quantity with `gradient` over independent inputs of
/// standard uncertainties `stds`: √Σ (∂/∂xᵢ · σᵢ)².
pub(crate) fn standard_uncertainty(gradient: &[f64], stds: &[f64]) -> f64 {
    gradient.iter().zip(stds).map(|(d, s)| (d * s) * (d * s)).sum::<f64>().sqrt()
}

/// `impl $trait for FirstOrder` with a borrowed and an owned right-hand side: the value and
/// the two partial derivatives of the operation.
macro_rules! binary_operation {
    ($trait:ident, $method:ident, |$a:ident, $b:ident| $value:expr, $da:expr, $db:expr) => {
        impl<'r> $trait<&'r FirstOrder> for FirstOrder {
            type Output = FirstOrder;
            fn $method(self, rhs: &'r FirstOrder) -> FirstOrder {
                let ($a, $b) = (self.value, rhs.value);
                FirstOrder::combine(&self, rhs, $value, $da, $db)
            }
        }

        impl $trait for FirstOrder {
            type Output = FirstOrder;
            fn $method(self, rhs: FirstOrder) -> FirstOrder {
                self.$method(&rhs)
            }
        }
    };
}

binary_operation!(Add, add, |a, b| a + b, 1.0, 1.0);
binary_operation!(Sub, sub, |a, b| a - b, 1.0, -1.0);
binary_operation!(Mul, mul, |a, b| a * b, b, a);
binary_operation!(Div, div, |a, b| a / b, 1.0 / b, -a / (b * b));

impl Neg for FirstOrder {
    type Output = Self;
    fn neg(self) -> Self {
        self.chain(-self.value, -1.0)
    }
}

impl Add<f64> for FirstOrder {
    type Output = Self;
    fn add(self, rhs: f64) -> Self {
        Self { value: self.value + rhs, ..self }
    }
}

impl Sub<f64> for FirstOrder {
    type Output = Self;
    fn sub(self, rhs: f64) -> Self {
        Self { value: self.value - rhs, ..self }
    }
}

impl Mul<f64> for FirstOrder {
    type Output = Self;
    fn mul(self, rhs: f64) -> Self {
        self.chain(self.value * rhs, rhs)
    }
}

impl Div<f64> for FirstOrder {
    type Output = Self;
    fn div(self, rhs: f64) -> Self {
        self.chain(self.value / rhs, 1.0 / rhs)
    }
}

impl Real for FirstOrder {
    fn constant(value: f64) -> Self {
        Self { value, gradient: [0.0; LANES] }
    }
    fn input(value: f64, lane: Option<usize>) -> Self {
        let mut input = Self::constant(value);
        if let Some(lane) = lane {
            input.gradient[lane] = 1.0;
        }
        input
    }
    fn value(&self) -> f64 {
        self.value
    }
    fn sin(&self) -> Self {
        self.chain(self.value.sin(), self.value.cos())
    }
    fn cos(&self) -> Self {
        self.chain(self.value.cos(), -self.value.sin())
    }
    fn tan(&self) -> Self {
        let tan = self.value.tan();
        self.chain(tan, 1.0 + tan * tan)
    }
    fn asin(&self) -> Self {
        self.chain(self.value.asin(), 1.0 / (1.0 - self.value * self.value).sqrt())
    }
    fn sqrt(&self) -> Self {
        let root = self.value.sqrt();
        self.chain(root, 0.5 / root)
    }
    fn squared(&self) -> Self {
        self.chain(self.value * self.value, 2.0 * self.value)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A function of two inputs written once, evaluated on both arithmetics.
    fn f<R: Real>(x: R, y: R) -> R {
        (x.clone() * y.clone() / (y.clone() + 2.0) + x.sin()).sqrt() * x.tan() + y.cos().squared() - (x / 4.0).asin()
    }

    #[test]
    fn derivatives_agree_with_central_differences() {
        let (x, y) = (0.7, 1.3);
        let exact = f(FirstOrder::input(x, Some(0)), FirstOrder::input(y, Some(1)));
        assert_eq!(exact.value, f(x, y));
        assert!(exact.gradient[2..].iter().all(|&d| d == 0.0));
        let h = 1e-6;
        let dx = (f(x + h, y) - f(x - h, y)) / (2.0 * h);
        let dy = (f(x, y + h) - f(x, y - h)) / (2.0 * h);
        assert!((exact.gradient[0] - dx).abs() < 1e-8 * dx.abs(), "{} {dx}", exact.gradient[0]);
        assert!((exact.gradient[1] - dy).abs() < 1e-8 * dy.abs(), "{} {dy}", exact.gradient[1]);
    }

    #[test]
    fn shared_inputs_stay_correlated() {
        // x − x is exactly 0, with no uncertainty, whatever x's.
        let x = FirstOrder::input(2.0, Some(0));
        let zero = x - x;
        assert_eq!(standard_uncertainty(&zero.gradient, &[0.3]), 0.0);
        assert_eq!(standard_uncertainty(&(x * 2.0).gradient, &[0.3]), 0.6);
        // An input outside the block is a constant of this evaluation.
        let outside = FirstOrder::input(2.0, None) * x;
        assert_eq!(outside.gradient[0], 2.0);
    }
}
