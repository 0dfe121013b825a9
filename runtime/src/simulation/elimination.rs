//! Kane's constrained equations from the unconstrained ones, on stack matrices.
//!
//! With A = [A_i A_d] the velocity constraints (columns of the independent, then the
//! dependent speeds), u_d = B u_i with B = −A_d⁻¹ A_i; with the constraints' rate
//! A u̇ + b = 0, u̇ = T u̇_i + t with T = [I; B] and t = [0; t_d], t_d = −A_d⁻¹ b; and
//! (Tᵀ M T) u̇_i = Tᵀ (f − M t).
//!
//! The work is a few products and two LU factorisations of matrices with as many rows as
//! there are independent or dependent speeds. Their sizes are const generics, so every loop
//! is unrolled on stack matrices and nothing is allocated; [`for_sizes`] picks the
//! instantiation for a model's sizes when its equations are set up.

use nalgebra::{SMatrix, SVector};

use super::equations::{EquationsError, Rates};

/// Largest number of independent speeds, and of dependent ones, with an instantiation.
pub const MAX_SPEEDS: usize = 6;

/// The elimination for one model's sizes, holding what the first step leaves for the second.
pub(super) trait Elimination: Send + Sync {
    /// From the velocity constraints `a` (row-major, dependent × all speeds) and the
    /// independent speeds, every speed into `speeds`; keeps A_d's factorisation and B.
    fn dependent_speeds(
        &mut self,
        a: &[f64],
        independent_speeds: &[f64],
        speeds: &mut [f64],
    ) -> Result<(), EquationsError>;

    /// From the unconstrained equations at those speeds, `dynamics` laid out as
    /// [`generated::Dynamics::write_into`] (M row-major, f, b, …), the accelerations and the
    /// kinetic energy into `rates`.
    fn accelerations(&mut self, dynamics: &[f64], rates: &mut Rates) -> Result<(), EquationsError>;
}

/// The elimination for `independent` and `dependent` speeds; `None` when either exceeds
/// [`MAX_SPEEDS`] or is zero.
pub(super) fn for_sizes(independent: usize, dependent: usize) -> Option<Box<dyn Elimination>> {
    macro_rules! instantiate {
        ($($i:literal)*; $ds:tt) => {
            match independent {
                $($i => instantiate!(@dependent $i; $ds),)*
                _ => None,
            }
        };
        (@dependent $i:literal; [$($d:literal)*]) => {
            match dependent {
                $($d => Some(Box::new(Fixed::<$i, $d>::default()) as Box<dyn Elimination>),)*
                _ => None,
            }
        };
    }
    instantiate!(1 2 3 4 5 6; [1 2 3 4 5 6])
}

/// The elimination for `I` independent and `D` dependent speeds.
struct Fixed<const I: usize, const D: usize> {
    /// A_d, factorised by [`factorise`].
    constraint_factor: Factorised<D>,
    /// B = −A_d⁻¹ A_i.
    elimination: SMatrix<f64, D, I>,
}

impl<const I: usize, const D: usize> Default for Fixed<I, D> {
    fn default() -> Self {
        Self { constraint_factor: Factorised::default(), elimination: SMatrix::zeros() }
    }
}

impl<const I: usize, const D: usize> Elimination for Fixed<I, D> {
    fn dependent_speeds(
        &mut self,
        a: &[f64],
        independent_speeds: &[f64],
        speeds: &mut [f64],
    ) -> Result<(), EquationsError> {
        let u = I + D;
        // Sliced to its length once, so that the indexing below needs no checks.
        let a = &a[..D * u];
        let a_i = SMatrix::<f64, D, I>::from_fn(|r, c| a[r * u + c]);
        let a_d = SMatrix::<f64, D, D>::from_fn(|r, c| a[r * u + I + c]);
        self.constraint_factor =
            factorise(a_d).ok_or(EquationsError::Singular { what: "velocity constraint matrix" })?;
        self.elimination = -self.constraint_factor.solve(&a_i);
        let u_i = SVector::<f64, I>::from_column_slice(independent_speeds);
        speeds[..I].copy_from_slice(independent_speeds);
        speeds[I..].copy_from_slice((self.elimination * u_i).as_slice());
        Ok(())
    }

    fn accelerations(&mut self, dynamics: &[f64], rates: &mut Rates) -> Result<(), EquationsError> {
        let u = I + D;
        let dynamics = &dynamics[..u * u + u + D + 3];
        let mass = |row: usize, column: usize| dynamics[row * u + column];
        let m_ii = SMatrix::<f64, I, I>::from_fn(mass);
        let m_id = SMatrix::<f64, I, D>::from_fn(|r, c| mass(r, I + c));
        let m_di = SMatrix::<f64, D, I>::from_fn(|r, c| mass(I + r, c));
        let m_dd = SMatrix::<f64, D, D>::from_fn(|r, c| mass(I + r, I + c));
        let forcing = &dynamics[u * u..];
        let f_i = SVector::<f64, I>::from_column_slice(&forcing[..I]);
        let f_d = SVector::<f64, D>::from_column_slice(&forcing[I..u]);
        let bias = SVector::<f64, D>::from_column_slice(&forcing[u..u + D]);
        let b = &self.elimination;

        let offset = -self.constraint_factor.solve(&bias);
        // Tᵀ M T and Tᵀ (f − M t), with M T = [M_ii + M_id B; M_di + M_dd B].
        let (upper, lower) = (m_ii + m_id * b, m_di + m_dd * b);
        let reduced = upper + b.transpose() * lower;
        let rhs = (f_i - m_id * offset) + b.transpose() * (f_d - m_dd * offset);
        let independent =
            factorise(reduced).ok_or(EquationsError::Singular { what: "reduced mass matrix" })?.solve(&rhs);
        let dependent = offset + b * independent;
        rates.accelerations[..I].copy_from_slice(independent.as_slice());
        rates.accelerations[I..].copy_from_slice(dependent.as_slice());

        let u_i = SVector::<f64, I>::from_column_slice(&rates.speeds[..I]);
        let u_d = SVector::<f64, D>::from_column_slice(&rates.speeds[I..]);
        rates.kinetic_energy = 0.5 * (u_i.dot(&(m_ii * u_i + m_id * u_d)) + u_d.dot(&(m_di * u_i + m_dd * u_d)));
        rates.contact_velocity.copy_from_slice(&forcing[u + D..u + D + 3]);
        Ok(())
    }
}

/// An LU factorisation with partial pivoting of an `N`×`N` matrix.
struct Factorised<const N: usize> {
    /// The unit lower factor below the diagonal, the upper factor on and above it.
    lu: SMatrix<f64, N, N>,
    /// Row `k` was swapped with row `pivots[k]`.
    pivots: [usize; N],
}

impl<const N: usize> Default for Factorised<N> {
    fn default() -> Self {
        Self { lu: SMatrix::zeros(), pivots: [0; N] }
    }
}

/// The factorisation of `a`; `None` when a pivot is zero or NaN, or below the rounding level
/// ε · max |a_ij| of the matrix.
fn factorise<const N: usize>(mut lu: SMatrix<f64, N, N>) -> Option<Factorised<N>> {
    let scale = lu.amax();
    let mut pivots = [0; N];
    for k in 0..N {
        let (offset, _) = lu.view((k, k), (N - k, 1)).iamax_full();
        let best = k + offset;
        pivots[k] = best;
        lu.swap_rows(k, best);
        let head = lu[(k, k)];
        if head.is_nan() || head.abs() <= f64::EPSILON * scale {
            return None;
        }
        for row in k + 1..N {
            let factor = lu[(row, k)] / head;
            lu[(row, k)] = factor;
            for column in k + 1..N {
                lu[(row, column)] -= factor * lu[(k, column)];
            }
        }
    }
    Some(Factorised { lu, pivots })
}

impl<const N: usize> Factorised<N> {
    /// A⁻¹ x.
    fn solve<const C: usize>(&self, x: &SMatrix<f64, N, C>) -> SMatrix<f64, N, C> {
        let mut x = *x;
        for (k, &pivot) in self.pivots.iter().enumerate() {
            x.swap_rows(k, pivot);
        }
        for row in 0..N {
            for k in 0..row {
                let factor = self.lu[(row, k)];
                for column in 0..C {
                    x[(row, column)] -= factor * x[(k, column)];
                }
            }
        }
        for row in (0..N).rev() {
            for k in row + 1..N {
                let factor = self.lu[(row, k)];
                for column in 0..C {
                    x[(row, column)] -= factor * x[(k, column)];
                }
            }
            let head = self.lu[(row, row)];
            for column in 0..C {
                x[(row, column)] /= head;
            }
        }
        x
    }
}
