//! The scalar types the generic evaluators run on: `f64`, and dual numbers for exact
//! derivatives.

use std::ops::{Add, Div, Mul, Neg, Sub};

/// What the generated generic evaluators need of a number: field operations, constants,
/// square roots, sines and cosines.
pub trait Scalar:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Div<Output = Self> + Neg<Output = Self>
{
    /// The constant `value`.
    fn constant(value: f64) -> Self;
    /// The square root.
    fn sqrt(self) -> Self;
    /// The sine and the cosine.
    fn sin_cos(self) -> (Self, Self);
}

impl Scalar for f64 {
    #[inline(always)]
    fn constant(value: f64) -> Self {
        value
    }

    #[inline(always)]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }

    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        f64::sin_cos(self)
    }
}

/// A dual number `value + derivative·ε` with ε² = 0: evaluating a function on
/// `x + ε·d` gives its value and its exact directional derivative along d (forward-mode
/// automatic differentiation), with no step size and no truncation error.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Dual {
    /// The value.
    pub value: f64,
    /// The derivative along the direction seeded.
    pub derivative: f64,
}

impl Dual {
    /// `value + derivative·ε`.
    pub fn new(value: f64, derivative: f64) -> Self {
        Dual { value, derivative }
    }
}

impl Add for Dual {
    type Output = Dual;
    #[inline]
    fn add(self, b: Dual) -> Dual {
        Dual::new(self.value + b.value, self.derivative + b.derivative)
    }
}

impl Sub for Dual {
    type Output = Dual;
    #[inline]
    fn sub(self, b: Dual) -> Dual {
        Dual::new(self.value - b.value, self.derivative - b.derivative)
    }
}

impl Mul for Dual {
    type Output = Dual;
    #[inline]
    fn mul(self, b: Dual) -> Dual {
        Dual::new(self.value * b.value, self.derivative * b.value + self.value * b.derivative)
    }
}

impl Div for Dual {
    type Output = Dual;
    #[inline]
    fn div(self, b: Dual) -> Dual {
        let quotient = self.value / b.value;
        Dual::new(quotient, (self.derivative - quotient * b.derivative) / b.value)
    }
}

impl Neg for Dual {
    type Output = Dual;
    #[inline]
    fn neg(self) -> Dual {
        Dual::new(-self.value, -self.derivative)
    }
}

impl Scalar for Dual {
    #[inline]
    fn constant(value: f64) -> Self {
        Dual::new(value, 0.0)
    }

    #[inline]
    fn sqrt(self) -> Self {
        let root = self.value.sqrt();
        Dual::new(root, 0.5 * self.derivative / root)
    }

    #[inline]
    fn sin_cos(self) -> (Self, Self) {
        let (sin, cos) = self.value.sin_cos();
        (Dual::new(sin, self.derivative * cos), Dual::new(cos, -self.derivative * sin))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dual_numbers_carry_exact_derivatives() {
        // f(x) = sin(x) · sqrt(x) / (1 + x²) − x, f'(x) by hand.
        let f = |x: Dual| {
            let (sin, _) = x.sin_cos();
            sin * x.sqrt() / (Dual::constant(1.0) + x * x) - x
        };
        let x = 0.7_f64;
        let y = f(Dual::new(x, 1.0));
        let (s, c, r, d) = (x.sin(), x.cos(), x.sqrt(), 1.0 + x * x);
        let expected = (c * r + s * 0.5 / r) / d - s * r * 2.0 * x / (d * d) - 1.0;
        assert_eq!(y.value, s * r / d - x);
        assert!((y.derivative - expected).abs() <= 1e-15, "{} vs {expected}", y.derivative);
    }
}
