//! Linearisation about the steady, upright, straight-ahead motion, and the canonical form
//! M q̈ + (v C1 + C0) q̇ + (g K0 + v² K2 + Ks) q = T.
//!
//! Every quantity is taken as its equilibrium value plus a first-order variation in the
//! independent coordinates, speeds and accelerations. The dependent coordinates follow from
//! the holonomic constraints, the dependent speeds from the velocity constraints
//! u_d = B(q) u_i with B = −A_d⁻¹ A_i. The constrained equations are
//! F̃_r = G_r + Σ_d B_dr G_d; their variation keeps δB · G_d at equilibrium, which is not
//! zero: the dependent coordinates' generalized forces (gravity's pitch moment) are carried
//! by the constraints.

use std::collections::HashMap;

use model_spec::ir::{Model, Role};
use symbolica::atom::{Atom, AtomCore};

use crate::GenerateError;
use crate::algebra::*;
use crate::calculus::Calculus;
use crate::expression::parse_expression;
use crate::kane::Dynamics;
use crate::kinematics::Kinematics;
use crate::symbols::Symbols;

type Mat = Vec<Vec<Atom>>;

/// The canonical matrices as expressions in the parameters (n×n each).
pub struct CanonicalForm {
    pub m: Mat,
    pub c0: Mat,
    pub c1: Mat,
    pub k0: Mat,
    pub k2: Mat,
    pub ks: Mat,
}

/// A first-order variation: coefficients over the perturbation basis.
type Variation = Vec<Atom>;

fn zeros(n: usize) -> Variation {
    vec![int(0); n]
}

fn axpy(acc: &mut Variation, a: &Atom, x: &Variation) {
    for (y, xi) in acc.iter_mut().zip(x) {
        *y = &*y + a * xi;
    }
}

/// a·b, where b has `columns` columns (it may have no rows).
fn matmul(a: &Mat, b: &Mat, columns: usize) -> Mat {
    let sum = |terms: Vec<Atom>| Atom::add_many(terms.iter());
    a.iter()
        .map(|row| (0..columns).map(|j| sum((0..b.len()).map(|k| &row[k] * &b[k][j]).collect())).collect())
        .collect()
}

/// Symbolic inverse by Gauss–Jordan elimination, entries brought to lowest terms.
fn inverse(a: &Mat, algebra: &Algebra) -> Option<Mat> {
    let n = a.len();
    let mut m: Mat = a.iter().map(|r| r.iter().map(|e| algebra.reduce(e)).collect()).collect();
    let mut inv: Mat = (0..n).map(|i| (0..n).map(|j| int((i == j) as i64)).collect()).collect();
    for col in 0..n {
        // Prefer the simplest non-zero pivot: fewer terms keep the inverse small.
        let pivot = (col..n).filter(|&r| !m[r][col].is_zero()).min_by_key(|&r| m[r][col].nterms())?;
        m.swap(col, pivot);
        inv.swap(col, pivot);
        let p = m[col][col].clone();
        for j in 0..n {
            m[col][j] = (&m[col][j] / &p).cancel();
            inv[col][j] = (&inv[col][j] / &p).cancel();
        }
        for r in 0..n {
            if r == col || m[r][col].is_zero() {
                continue;
            }
            let f = m[r][col].clone();
            for j in 0..n {
                m[r][j] = (&m[r][j] - &f * &m[col][j]).cancel();
                inv[r][j] = (&inv[r][j] - &f * &inv[col][j]).cancel();
            }
        }
    }
    Some(inv)
}

pub fn linearise(
    model: &Model,
    symbols: &Symbols,
    algebra: &Algebra,
    kin: &Kinematics,
    calculus: &Calculus,
    dynamics: &Dynamics,
) -> Result<CanonicalForm, GenerateError> {
    let fail = |m: String| GenerateError::new(model, m);
    let simplify = |e: &Atom| algebra.reduce(&e.together().cancel());

    // The reference configuration: every coordinate zero, accelerations and inputs zero.
    let mut at_rest: HashMap<Symbol, Atom> = HashMap::new();
    let coordinates: Vec<usize> =
        (0..model.coordinates.len()).filter(|&c| model.coordinates[c].role != Role::Ignorable).collect();
    for &c in &coordinates {
        let name = &model.coordinates[c].name;
        at_rest.insert(symbols.coordinate[name], int(0));
        if let Some(t) = symbols.trig.get(name) {
            at_rest.insert(t.sin, int(0));
            at_rest.insert(t.cos, int(1));
        }
    }
    for root in &kin.inverse_roots {
        let r0 = algebra.reduce(&substitute(&root.radicand, &at_rest));
        at_rest.insert(root.symbol, r0.pow(Atom::num((-1, 2))));
    }
    for a in symbols.acceleration.values().chain(symbols.input.values()) {
        at_rest.insert(*a, int(0));
    }
    let at_rest_value = |e: &Atom| simplify(&substitute(e, &at_rest));

    let independent = &model.independent_speeds;
    let dependent = &model.dependent_speeds;
    let (ni, nd) = (independent.len(), dependent.len());

    // Velocity constraints A_i u_i + A_d u_d = 0 (exactly linear in the speeds).
    let constraint_matrix = |speeds: &[String], rows: &[Atom]| -> Mat {
        rows.iter().map(|row| speeds.iter().map(|s| row.derivative(symbols.speed[s])).collect()).collect()
    };
    let a_i = constraint_matrix(independent, &dynamics.velocity_constraints);
    let a_d = constraint_matrix(dependent, &dynamics.velocity_constraints);
    let a_d0: Mat = a_d.iter().map(|r| r.iter().map(at_rest_value).collect()).collect();
    let a_i0: Mat = a_i.iter().map(|r| r.iter().map(at_rest_value).collect()).collect();
    let a_d0_inv = inverse(&a_d0, algebra).ok_or_else(|| {
        fail("the velocity constraints cannot be solved for the dependent speeds in the reference configuration".into())
    })?;
    let b0: Mat = matmul(&a_d0_inv, &a_i0, ni).iter().map(|r| r.iter().map(|e| simplify(&-e)).collect()).collect();

    // The steady motion's speeds.
    let mut u_i0 = Vec::new();
    for s in independent {
        let value = match model.linearisation.equilibrium_speeds.iter().find(|(name, _)| name == s) {
            Some((_, e)) => {
                parse_expression(&e.text, symbols).map_err(|m| fail(format!("equilibrium speed `{s}`: {m}")))?
            }
            None => int(0),
        };
        u_i0.push(value);
    }
    let u_d0: Vec<Atom> = (0..nd)
        .map(|d| simplify(&Atom::add_many((0..ni).map(|i| &b0[d][i] * &u_i0[i]).collect::<Vec<_>>().iter())))
        .collect();
    let mut steady = at_rest.clone();
    for (s, v) in independent.iter().zip(&u_i0).chain(dependent.iter().zip(&u_d0)) {
        steady.insert(symbols.speed[s], v.clone());
    }
    let steady_value = |e: &Atom| simplify(&substitute(e, &steady));

    for (k, f) in dynamics.holonomic.iter().enumerate() {
        if !at_rest_value(f).is_zero() {
            return Err(fail(format!(
                "constrained wheel {} is not on the ground in the reference configuration (all coordinates zero)",
                k + 1
            )));
        }
    }

    // Generalized forces and their Jacobians in the steady motion.
    let g0: Vec<Atom> = dynamics.generalized_forces.iter().map(steady_value).collect();
    let speed_index = |s: &str| dynamics.speeds.iter().position(|x| x == s).expect("a speed");
    for (i, s) in independent.iter().enumerate() {
        let mut balance = g0[speed_index(s)].clone();
        for (d, ds) in dependent.iter().enumerate() {
            balance += &b0[d][i] * &g0[speed_index(ds)];
        }
        if !simplify(&balance).is_zero() {
            return Err(fail(format!(
                "the steady motion is not an equilibrium: the generalized force for `{s}` does not vanish"
            )));
        }
    }

    // Perturbation basis: independent non-ignorable coordinates, then independent speeds, then
    // their accelerations.
    let free: Vec<usize> =
        coordinates.iter().copied().filter(|&c| model.coordinates[c].role == Role::Independent).collect();
    let nx = free.len() + 2 * ni;
    let basis = |k: usize| {
        let mut v = zeros(nx);
        v[k] = int(1);
        v
    };

    // δq: free coordinates from the basis, dependent ones from the holonomic constraints.
    let mut delta_q: HashMap<usize, Variation> = free.iter().enumerate().map(|(k, &c)| (c, basis(k))).collect();
    let held: Vec<usize> =
        coordinates.iter().copied().filter(|&c| model.coordinates[c].role == Role::Dependent).collect();
    if !held.is_empty() {
        let grad = |cs: &[usize]| -> Mat {
            dynamics
                .holonomic
                .iter()
                .map(|f| {
                    cs.iter()
                        .map(|&c| at_rest_value(&calculus.d_dq_unexpanded(f, &model.coordinates[c].name)))
                        .collect()
                })
                .collect()
        };
        let f_held_inv = inverse(&grad(&held), algebra)
            .ok_or_else(|| fail("the holonomic constraints do not determine the dependent coordinates".into()))?;
        let solved = matmul(&f_held_inv, &grad(&free), free.len());
        for (h, &c) in held.iter().enumerate() {
            let mut v = zeros(nx);
            for k in 0..free.len() {
                v[k] = simplify(&-&solved[h][k]);
            }
            delta_q.insert(c, v);
        }
    }

    // ∂B/∂q_k = −A_d⁻¹ (∂A_d/∂q_k B + ∂A_i/∂q_k), in the reference configuration.
    let mut db_u0: HashMap<usize, Vec<Atom>> = HashMap::new(); // (∂B/∂q_k) u_i*
    let mut db: HashMap<usize, Mat> = HashMap::new();
    for &c in &coordinates {
        let name = &model.coordinates[c].name;
        let d = |m: &Mat| -> Mat {
            m.iter().map(|r| r.iter().map(|e| at_rest_value(&calculus.d_dq_unexpanded(e, name))).collect()).collect()
        };
        let inner: Mat = matmul(&d(&a_d), &b0, ni)
            .iter()
            .zip(d(&a_i))
            .map(|(x, y)| x.iter().zip(y).map(|(p, q)| p + q).collect())
            .collect();
        let dbk: Mat =
            matmul(&a_d0_inv, &inner, ni).iter().map(|r| r.iter().map(|e| simplify(&-e)).collect()).collect();
        db_u0.insert(
            c,
            (0..nd)
                .map(|d| simplify(&Atom::add_many((0..ni).map(|i| &dbk[d][i] * &u_i0[i]).collect::<Vec<_>>().iter())))
                .collect(),
        );
        db.insert(c, dbk);
    }

    // δu and δu̇ for every speed.
    let mut delta_u: Vec<Variation> = (0..ni).map(|i| basis(free.len() + i)).collect();
    let delta_du_i: Vec<Variation> = (0..ni).map(|i| basis(free.len() + ni + i)).collect();
    for d in 0..nd {
        let mut v = zeros(nx);
        for i in 0..ni {
            axpy(&mut v, &b0[d][i], &delta_u[i].clone());
        }
        for &c in &coordinates {
            axpy(&mut v, &db_u0[&c][d], &delta_q[&c]);
        }
        delta_u.push(v);
    }
    let speed_of = |c: usize| -> usize {
        let s = &model.coordinates[c].speed;
        independent.iter().chain(dependent).position(|x| x == s).expect("a speed")
    };
    let delta_qdot: HashMap<usize, Variation> =
        coordinates.iter().map(|&c| (c, delta_u[speed_of(c)].clone())).collect();
    let mut delta_du = delta_du_i.clone();
    for d in 0..nd {
        let mut v = zeros(nx);
        for i in 0..ni {
            axpy(&mut v, &b0[d][i], &delta_du_i[i]);
        }
        for &c in &coordinates {
            axpy(&mut v, &db_u0[&c][d], &delta_qdot[&c]);
        }
        delta_du.push(v);
    }

    // δG_r for every speed, in the order of `dynamics.speeds` (independent, then dependent).
    let all_speeds: Vec<&String> = independent.iter().chain(dependent).collect();
    let delta_g: Vec<Variation> = dynamics
        .generalized_forces
        .iter()
        .map(|g| {
            let mut v = zeros(nx);
            for &c in &coordinates {
                axpy(&mut v, &steady_value(&calculus.d_dq_unexpanded(g, &model.coordinates[c].name)), &delta_q[&c]);
            }
            for (s, name) in all_speeds.iter().enumerate() {
                axpy(&mut v, &steady_value(&g.derivative(symbols.speed[*name])), &delta_u[s]);
                axpy(&mut v, &steady_value(&g.derivative(symbols.acceleration[*name])), &delta_du[s]);
            }
            v
        })
        .collect();

    // δF̃_r = δG_r + Σ_d (B_dr δG_d + δB_dr G_d).
    let constrained = |r: usize| -> Variation {
        let mut v = delta_g[r].clone();
        for d in 0..nd {
            axpy(&mut v, &b0[d][r], &delta_g[ni + d]);
            for &c in &coordinates {
                axpy(&mut v, &(&db[&c][d][r] * &g0[ni + d]), &delta_q[&c]);
            }
        }
        v.iter().map(simplify).collect()
    };

    // Canonical rows and columns: the linearisation coordinates and their speeds.
    let q = &model.linearisation.coordinates;
    let column_of_coordinate =
        |c: usize| free.iter().position(|&f| f == c).expect("canonical coordinates are independent");
    let speed_column = |c: usize| {
        independent.iter().position(|s| *s == model.coordinates[c].speed).expect("validated: independent speed")
    };
    let v = var(symbols.forward_speed);
    let g = var(symbols.parameter[&model.gravity]);
    let n = q.len();
    let mut m = vec![vec![int(0); n]; n];
    let (mut c0, mut c1, mut k0, mut k2, mut ks) = (m.clone(), m.clone(), m.clone(), m.clone(), m.clone());
    for (i, &row_coordinate) in q.iter().enumerate() {
        // E = −F̃ gives M q̈ + … = T with the benchmark's signs.
        let e: Variation = constrained(speed_column(row_coordinate)).iter().map(|x| simplify(&-x)).collect();
        let mut used = vec![false; nx];
        for (j, &col) in q.iter().enumerate() {
            // An ignorable canonical coordinate (a heading) enters through its rate only.
            let kq = (model.coordinates[col].role != Role::Ignorable).then(|| column_of_coordinate(col));
            let (ku, ka) = (free.len() + speed_column(col), free.len() + ni + speed_column(col));
            for k in [Some(ku), Some(ka), kq].into_iter().flatten() {
                used[k] = true;
            }
            let stiffness = kq.map(|k| e[k].clone()).unwrap_or_else(|| int(0));
            let at_v0 = |x: &Atom| simplify(&substitute(x, &HashMap::from([(symbols.forward_speed, int(0))])));
            let d_dv = |x: &Atom| x.derivative(symbols.forward_speed);
            m[i][j] = e[ka].clone();
            if !d_dv(&m[i][j]).is_zero() {
                return Err(fail(format!("the mass matrix entry ({i}, {j}) depends on the forward speed")));
            }
            c0[i][j] = at_v0(&e[ku]);
            c1[i][j] = at_v0(&d_dv(&e[ku]));
            if !simplify(&d_dv(&d_dv(&e[ku]))).is_zero() {
                return Err(fail(format!("the damping entry ({i}, {j}) is not linear in the forward speed")));
            }
            let k_rest = at_v0(&stiffness);
            k0[i][j] = simplify(&k_rest.derivative(symbols.parameter[&model.gravity]));
            ks[i][j] = simplify(&substitute(&k_rest, &HashMap::from([(symbols.parameter[&model.gravity], int(0))])));
            if !simplify(&(&k_rest - &g * &k0[i][j] - &ks[i][j])).is_zero() {
                return Err(fail(format!("the stiffness entry ({i}, {j}) is not linear in g")));
            }
            if !at_v0(&d_dv(&stiffness)).is_zero() {
                return Err(fail(format!("the stiffness entry ({i}, {j}) has a term linear in the forward speed")));
            }
            k2[i][j] = simplify(&(at_v0(&d_dv(&d_dv(&stiffness))) * Atom::num((1, 2))));
            let rest = simplify(&(&stiffness - &k_rest - &k2[i][j] * v.pow(int(2))));
            if !rest.is_zero() {
                return Err(fail(format!("the stiffness entry ({i}, {j}) is not of the form g K0 + v² K2 + Ks")));
            }
        }
        for (k, coefficient) in e.iter().enumerate() {
            if !used[k] && !coefficient.is_zero() {
                return Err(fail(format!(
                    "the equation for `{}` does not decouple from the non-canonical perturbation {k}",
                    model.coordinates[row_coordinate].name
                )));
            }
        }
    }
    Ok(CanonicalForm { m, c0, c1, k0, k2, ks })
}
