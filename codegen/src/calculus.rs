//! Derivatives with respect to coordinates and time, through the sine/cosine symbols, the
//! coordinate values, the kept inverse roots and the speeds.

use model_spec::ir::{Model, Role};
use symbolica::atom::{Atom, AtomCore};

use crate::algebra::*;
use crate::kinematics::InverseRoot;
use crate::symbols::Symbols;

/// How one non-ignorable coordinate enters expressions.
struct CoordinateSymbols {
    name: String,
    value: Symbol,
    trig: Option<Trig>,
    rate: Symbol,
}

pub struct Calculus<'a> {
    algebra: &'a Algebra,
    coordinates: Vec<CoordinateSymbols>,
    inverse_roots: &'a [InverseRoot],
    /// (speed, its time derivative)
    speeds: Vec<(Symbol, Symbol)>,
}

impl<'a> Calculus<'a> {
    pub fn new(model: &Model, symbols: &Symbols, algebra: &'a Algebra, inverse_roots: &'a [InverseRoot]) -> Self {
        let coordinates = model
            .coordinates
            .iter()
            .filter(|c| c.role != Role::Ignorable)
            .map(|c| CoordinateSymbols {
                name: c.name.clone(),
                value: symbols.coordinate[&c.name],
                trig: symbols.trig.get(&c.name).copied(),
                rate: symbols.speed[&c.speed],
            })
            .collect();
        let speeds = model
            .independent_speeds
            .iter()
            .chain(&model.dependent_speeds)
            .map(|s| (symbols.speed[s], symbols.acceleration[s]))
            .collect();
        Self { algebra, coordinates, inverse_roots, speeds }
    }

    /// ∂e/∂q for the coordinate `name`.
    pub fn d_dq(&self, e: &Atom, name: &str) -> Atom {
        let c = self.coordinates.iter().find(|c| c.name == name).expect("a non-ignorable coordinate");
        self.algebra.reduce(&self.partial_q(e, c))
    }

    /// ∂e/∂q for the coordinate `name`, not multiplied out: for a value that is substituted
    /// (and simplified) next, where expanding the whole derivative first would be wasted work.
    pub fn d_dq_unexpanded(&self, e: &Atom, name: &str) -> Atom {
        let c = self.coordinates.iter().find(|c| c.name == name).expect("a non-ignorable coordinate");
        self.partial_q(e, c)
    }

    fn partial_q(&self, e: &Atom, c: &CoordinateSymbols) -> Atom {
        let mut d = e.derivative(c.value);
        if let Some(t) = c.trig {
            d = d + e.derivative(t.sin) * var(t.cos) - e.derivative(t.cos) * var(t.sin);
        }
        for root in self.inverse_roots {
            let de = e.derivative(root.symbol);
            if !de.is_zero() {
                // ∂(r^(-1/2))/∂q = −½ r^(-3/2) ∂r/∂q
                let dr = self.partial_q(&root.radicand, c);
                d -= de * var(root.symbol).pow(int(3)) * dr * Atom::num((1, 2));
            }
        }
        d
    }

    /// de/dt, with every coordinate's rate its speed and every speed's rate its acceleration.
    pub fn d_dt(&self, e: &Atom) -> Atom {
        self.algebra.reduce(&self.d_dt_unexpanded(e))
    }

    /// [`Calculus::d_dt`] not multiplied out, for a term of a sum that is.
    fn d_dt_unexpanded(&self, e: &Atom) -> Atom {
        let mut d = int(0);
        for c in &self.coordinates {
            d += self.partial_q(e, c) * var(c.rate);
        }
        for &(speed, acceleration) in &self.speeds {
            d += e.derivative(speed) * var(acceleration);
        }
        d
    }

    pub fn d_dt_vector(&self, v: &Vector) -> Vector {
        [0, 1, 2].map(|i| self.d_dt(&v[i]))
    }

    /// [`Calculus::d_dt_vector`] not multiplied out, for a term of a sum that is.
    pub fn d_dt_vector_unexpanded(&self, v: &Vector) -> Vector {
        [0, 1, 2].map(|i| self.d_dt_unexpanded(&v[i]))
    }
}
