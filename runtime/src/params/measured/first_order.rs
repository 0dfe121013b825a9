//! First-order uncertainty arithmetic: a value with its gradient over the independent
//! measured inputs (forward mode, dense), so that quantities derived from shared
//! measurements stay correlated. [`Real`] lets Moore's method run on it and on plain `f64`
//! (for Monte Carlo samples) from one source.

use std::cell::RefCell;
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

/// A value and its derivatives with respect to every independent input. An empty gradient
/// stands for zeros, so constants allocate nothing.
#[derive(Debug, PartialEq)]
pub(crate) struct FirstOrder {
    pub value: f64,
    pub gradient: Vec<f64>,
}

/// Most spare gradient buffers kept per thread.
const MOST_SPARE_BUFFERS: usize = 256;

thread_local! {
    /// Gradient buffers of dropped quantities, for the next ones: an estimate makes about a
    /// thousand short-lived gradients of one length, and taking them from the allocator was
    /// most of its time.
    static SPARE_BUFFERS: RefCell<Vec<Vec<f64>>> = const { RefCell::new(Vec::new()) };
}

/// An empty buffer, a spare one when there is one.
fn buffer() -> Vec<f64> {
    SPARE_BUFFERS.with_borrow_mut(Vec::pop).unwrap_or_default()
}

impl Drop for FirstOrder {
    fn drop(&mut self) {
        if self.gradient.capacity() > 0 {
            let mut gradient = std::mem::take(&mut self.gradient);
            gradient.clear();
            SPARE_BUFFERS.with_borrow_mut(|spare| {
                if spare.len() < MOST_SPARE_BUFFERS {
                    spare.push(gradient);
                }
            });
        }
    }
}

impl Clone for FirstOrder {
    fn clone(&self) -> Self {
        let mut gradient = buffer();
        gradient.extend_from_slice(&self.gradient);
        Self { value: self.value, gradient }
    }
}

impl FirstOrder {
    /// Input `index` of `count`, at `value`: its derivative is 1 with respect to itself.
    pub fn input(value: f64, index: usize, count: usize) -> Self {
        let mut gradient = buffer();
        gradient.resize(count, 0.0);
        gradient[index] = 1.0;
        Self { value, gradient }
    }

    /// ∂self/∂input `index`.
    #[cfg(test)]
    pub fn derivative(&self, index: usize) -> f64 {
        self.gradient.get(index).copied().unwrap_or(0.0)
    }

    /// The standard uncertainty of the value when the inputs are independent with
    /// standard uncertainties `stds`: √Σ (∂/∂xᵢ · σᵢ)².
    pub fn std(&self, stds: &[f64]) -> f64 {
        self.gradient.iter().zip(stds).map(|(d, s)| (d * s) * (d * s)).sum::<f64>().sqrt()
    }

    /// f(self) where f′(self) = `slope`.
    fn chain(&self, value: f64, slope: f64) -> Self {
        let mut gradient = buffer();
        gradient.extend(self.gradient.iter().map(|d| d * slope));
        Self { value, gradient }
    }

    /// The quantity of `value` whose gradient is `da`·∇a + `db`·∇b, on the buffer of an
    /// operand (the dense gradients have one length, the inputs' count).
    fn combine(mut a: Self, b: &Self, value: f64, da: f64, db: f64) -> Self {
        let gradient = match (a.gradient.is_empty(), b.gradient.is_empty()) {
            (_, true) => scaled(std::mem::take(&mut a.gradient), da),
            (true, false) => {
                let mut gradient = buffer();
                gradient.extend(b.gradient.iter().map(|y| db * y));
                gradient
            }
            (false, false) => {
                let mut gradient = std::mem::take(&mut a.gradient);
                gradient.iter_mut().zip(&b.gradient).for_each(|(x, y)| *x = da * *x + db * y);
                gradient
            }
        };
        Self { value, gradient }
    }

    /// The gradient, moved out (`self` is left a constant).
    pub fn take_gradient(&mut self) -> Vec<f64> {
        std::mem::take(&mut self.gradient)
    }
}

fn scaled(mut gradient: Vec<f64>, factor: f64) -> Vec<f64> {
    if factor != 1.0 {
        gradient.iter_mut().for_each(|x| *x *= factor);
    }
    gradient
}

/// `impl $trait for FirstOrder` with a borrowed and an owned right-hand side: the value and
/// the two partial derivatives of the operation.
macro_rules! binary_operation {
    ($trait:ident, $method:ident, |$a:ident, $b:ident| $value:expr, $da:expr, $db:expr) => {
        impl<'r> $trait<&'r FirstOrder> for FirstOrder {
            type Output = FirstOrder;
            fn $method(self, rhs: &'r FirstOrder) -> FirstOrder {
                let ($a, $b) = (self.value, rhs.value);
                FirstOrder::combine(self, rhs, $value, $da, $db)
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
    fn neg(mut self) -> Self {
        Self { value: -self.value, gradient: scaled(self.take_gradient(), -1.0) }
    }
}

impl Add<f64> for FirstOrder {
    type Output = Self;
    fn add(mut self, rhs: f64) -> Self {
        Self { value: self.value + rhs, gradient: self.take_gradient() }
    }
}

impl Sub<f64> for FirstOrder {
    type Output = Self;
    fn sub(mut self, rhs: f64) -> Self {
        Self { value: self.value - rhs, gradient: self.take_gradient() }
    }
}

impl Mul<f64> for FirstOrder {
    type Output = Self;
    fn mul(mut self, rhs: f64) -> Self {
        Self { value: self.value * rhs, gradient: scaled(self.take_gradient(), rhs) }
    }
}

impl Div<f64> for FirstOrder {
    type Output = Self;
    fn div(mut self, rhs: f64) -> Self {
        Self { value: self.value / rhs, gradient: scaled(self.take_gradient(), 1.0 / rhs) }
    }
}

impl Real for FirstOrder {
    fn constant(value: f64) -> Self {
        Self { value, gradient: Vec::new() }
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
        let exact = f(FirstOrder::input(x, 0, 2), FirstOrder::input(y, 1, 2));
        assert_eq!(exact.value, f(x, y));
        let h = 1e-6;
        let dx = (f(x + h, y) - f(x - h, y)) / (2.0 * h);
        let dy = (f(x, y + h) - f(x, y - h)) / (2.0 * h);
        assert!((exact.derivative(0) - dx).abs() < 1e-8 * dx.abs(), "{} {dx}", exact.derivative(0));
        assert!((exact.derivative(1) - dy).abs() < 1e-8 * dy.abs(), "{} {dy}", exact.derivative(1));
    }

    #[test]
    fn shared_inputs_stay_correlated() {
        // x − x is exactly 0, with no uncertainty, whatever x's.
        let x = FirstOrder::input(2.0, 0, 1);
        let zero = x.clone() - x;
        assert_eq!(zero.std(&[0.3]), 0.0);
        let constant = FirstOrder::constant(1.0) * FirstOrder::constant(3.0);
        assert!(constant.gradient.is_empty());
        assert_eq!(constant.derivative(0), 0.0);
    }
}
