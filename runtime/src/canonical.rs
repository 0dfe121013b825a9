//! The linearised equations of motion in canonical form.
//!
//! `M q̈ + (v C1 + C0) q̇ + (g K0 + v² K2 + Ks) q = T`, with `q` the model's canonical
//! coordinates (lean φ and steer δ for the Whipple model, then any extra ones).
//! For the Whipple model C0 and Ks are zero and this is Meijaard et al. (2007), eq. (5.3).

use nalgebra::DMatrix;

/// Canonical matrices of one model for one parameter set.
#[derive(Debug, Clone, PartialEq)]
pub struct CanonicalForm {
    /// Names of the canonical coordinates, in matrix order.
    pub coordinates: Vec<&'static str>,
    /// Indices of the coordinates that carry the weave, capsize and caster modes: the lean
    /// and the steer, as the model's roles declare them (empty when it declares neither).
    pub mode_coordinates: Vec<usize>,
    /// Mass matrix M (kg·m², …).
    pub m: DMatrix<f64>,
    /// Speed-independent damping C0 (joint dampers).
    pub c0: DMatrix<f64>,
    /// Velocity-proportional damping-like matrix C1 (multiplied by v).
    pub c1: DMatrix<f64>,
    /// Gravity stiffness K0 (multiplied by g).
    pub k0: DMatrix<f64>,
    /// Velocity-squared stiffness K2 (multiplied by v²).
    pub k2: DMatrix<f64>,
    /// Speed-independent stiffness Ks (joint springs).
    pub ks: DMatrix<f64>,
    /// Gravitational acceleration g (m/s²) of the parameter set.
    pub g: f64,
}

impl CanonicalForm {
    /// Number of degrees of freedom n (the state has 2n entries).
    pub fn dof(&self) -> usize {
        self.m.nrows()
    }

    /// Damping matrix at forward speed `v` (m/s): v C1 + C0.
    pub fn damping(&self, v: f64) -> DMatrix<f64> {
        &self.c1 * v + &self.c0
    }

    /// Stiffness matrix at forward speed `v` (m/s): g K0 + v² K2 + Ks.
    pub fn stiffness(&self, v: f64) -> DMatrix<f64> {
        &self.k0 * self.g + &self.k2 * (v * v) + &self.ks
    }

    /// First-order state matrix A(v) for the state (q, q̇):
    /// `[[0, I], [-M⁻¹ K(v), -M⁻¹ C(v)]]`. `None` when M is singular.
    pub fn state_matrix(&self, v: f64) -> Option<DMatrix<f64>> {
        let n = self.dof();
        let lu = self.m.clone().lu();
        let minv_k = lu.solve(&self.stiffness(v))?;
        let minv_c = lu.solve(&self.damping(v))?;
        let mut a = DMatrix::zeros(2 * n, 2 * n);
        a.view_mut((0, n), (n, n)).fill_with_identity();
        a.view_mut((n, 0), (n, n)).copy_from(&(-minv_k));
        a.view_mut((n, n), (n, n)).copy_from(&(-minv_c));
        Some(a)
    }
}
