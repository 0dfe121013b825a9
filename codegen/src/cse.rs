//! Expressions to Rust token trees, with common subexpressions bound once.
//!
//! Identical subtrees (symbolica keeps expressions in canonical order, so equal subtrees are
//! equal atoms) become one node; nodes used more than once become `let` bindings.

use std::collections::HashMap;

use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::quote;
use symbolica::atom::{Atom, AtomView};
use symbolica::coefficient::CoefficientView;

use crate::algebra::Symbol;

#[derive(Debug, Clone, PartialEq)]
enum Node {
    Number(f64),
    Variable(Symbol),
    Sum(Vec<usize>),
    Product(Vec<usize>),
    /// base^(numerator / 2): integer powers and square roots.
    HalfPower(usize, i64),
}

/// Operation counts of emitted code.
#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
pub struct OperationCount {
    pub additions: usize,
    pub multiplications: usize,
    pub divisions: usize,
    pub square_roots: usize,
}

impl std::fmt::Display for OperationCount {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} additions, {} multiplications, {} divisions, {} square roots",
            self.additions, self.multiplications, self.divisions, self.square_roots
        )
    }
}

#[derive(Default)]
pub struct Dag {
    nodes: Vec<Node>,
    index: HashMap<Atom, usize>,
    uses: Vec<usize>,
}

impl Dag {
    /// Makes `symbol` stand for `value` in the expressions added after it: the value is
    /// emitted where first needed, and never multiplied out into its users.
    pub fn define(&mut self, symbol: Symbol, value: &Atom) -> Result<(), String> {
        let id = self.insert(value.as_view())?;
        self.index.insert(Atom::var(symbol), id);
        Ok(())
    }

    /// Adds an expression; returns its node.
    pub fn add(&mut self, e: &Atom) -> Result<usize, String> {
        let id = self.insert(e.as_view())?;
        self.uses[id] += 1;
        Ok(id)
    }

    fn intern(&mut self, key: Atom, node: Node) -> usize {
        if let Some(&id) = self.index.get(&key) {
            return id;
        }
        let children: Vec<usize> = match &node {
            Node::Sum(c) | Node::Product(c) => c.clone(),
            Node::HalfPower(b, _) => vec![*b],
            _ => vec![],
        };
        for c in children {
            self.uses[c] += 1;
        }
        self.nodes.push(node);
        self.uses.push(0);
        let id = self.nodes.len() - 1;
        self.index.insert(key, id);
        id
    }

    fn insert(&mut self, v: AtomView<'_>) -> Result<usize, String> {
        let key = v.to_owned();
        if let Some(&id) = self.index.get(&key) {
            return Ok(id);
        }
        let node = match v {
            AtomView::Num(n) => match n.get_coeff_view() {
                CoefficientView::Natural(num, den, 0, _) => Node::Number(num as f64 / den as f64),
                _ => return Err(format!("unsupported number `{key}`")),
            },
            AtomView::Var(x) => Node::Variable(x.get_symbol()),
            AtomView::Add(a) => Node::Sum(a.iter().map(|t| self.insert(t)).collect::<Result<_, _>>()?),
            AtomView::Mul(m) => Node::Product(m.iter().map(|t| self.insert(t)).collect::<Result<_, _>>()?),
            AtomView::Pow(p) => {
                let (base, exp) = p.get_base_exp();
                let half = match exp {
                    AtomView::Num(n) => match n.get_coeff_view() {
                        CoefficientView::Natural(num, 1, 0, _) => Some(2 * num),
                        CoefficientView::Natural(num, 2, 0, _) => Some(num),
                        _ => None,
                    },
                    _ => None,
                };
                let half = half.ok_or_else(|| format!("unsupported exponent in `{key}`"))?;
                Node::HalfPower(self.insert(base)?, half)
            }
            AtomView::Fun(_) => return Err(format!("unsupported function in `{key}`")),
        };
        Ok(self.intern(key, node))
    }

    /// For each stage of roots in turn, the `let` bindings for the shared nodes it reaches that
    /// no earlier stage bound, and one expression per root. A later stage reuses the bindings of
    /// the earlier ones, so an evaluator can compute a stage, act on its results and go on.
    /// With `generic`, numbers are written `S::constant(x)`, for evaluators generic over the
    /// scalar type `S: Scalar`.
    pub fn emit(
        &self,
        stages: &[&[usize]],
        names: &HashMap<Symbol, Ident>,
        generic: bool,
    ) -> (Vec<(TokenStream, Vec<TokenStream>)>, OperationCount) {
        let mut emitter = Emitter {
            dag: self,
            names,
            bound: HashMap::new(),
            lets: TokenStream::new(),
            count: OperationCount::default(),
            generic,
        };
        let stages = stages
            .iter()
            .map(|roots| {
                let exprs = roots.iter().map(|&r| emitter.expr(r)).collect();
                (std::mem::take(&mut emitter.lets), exprs)
            })
            .collect();
        (stages, emitter.count)
    }
}

struct Emitter<'a> {
    dag: &'a Dag,
    names: &'a HashMap<Symbol, Ident>,
    bound: HashMap<usize, Ident>,
    lets: TokenStream,
    count: OperationCount,
    generic: bool,
}

/// How tightly an emitted expression binds, to place parentheses only where needed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Precedence {
    Sum,
    Product,
    Operand,
}

impl Emitter<'_> {
    /// The number `x ≥ 0` as an `f64` literal, or as `S::constant(x)` in generic code.
    fn number(&self, x: f64) -> TokenStream {
        let lit = Literal::f64_unsuffixed(x);
        if self.generic { quote!(S::constant(#lit)) } else { quote!(#lit) }
    }

    /// The expression of a node, bound to a `let` when it is shared.
    fn expr(&mut self, id: usize) -> TokenStream {
        self.expression(id).0
    }

    fn expression(&mut self, id: usize) -> (TokenStream, Precedence) {
        if let Some(name) = self.bound.get(&id) {
            return (quote!(#name), Precedence::Operand);
        }
        let built = self.build(id);
        let shared = self.dag.uses[id] > 1 && !matches!(self.dag.nodes[id], Node::Number(_) | Node::Variable(_));
        if !shared {
            return built;
        }
        let name = Ident::new(&format!("t{}", self.bound.len()), Span::call_site());
        let tokens = built.0;
        self.lets.extend(quote!(let #name = #tokens;));
        self.bound.insert(id, name.clone());
        (quote!(#name), Precedence::Operand)
    }

    /// An operand of `*`: parenthesised unless it binds tighter than a product.
    fn factor(&mut self, id: usize) -> TokenStream {
        match self.expression(id) {
            (t, Precedence::Operand) => t,
            (t, _) => quote!((#t)),
        }
    }

    /// A term of a sum as (negative, magnitude), so that sums read `a - b * c`.
    fn term(&mut self, id: usize) -> (bool, TokenStream) {
        if !self.bound.contains_key(&id)
            && self.dag.uses[id] <= 1
            && let Node::Product(factors) = &self.dag.nodes[id]
            && let Some(c) = factors.iter().find_map(|&f| match self.dag.nodes[f] {
                Node::Number(x) if x < 0.0 => Some(x),
                _ => None,
            })
        {
            let rest: Vec<usize> =
                factors.iter().copied().filter(|&f| !matches!(self.dag.nodes[f], Node::Number(_))).collect();
            return (true, self.product(-c, &rest));
        }
        if let Node::Number(x) = self.dag.nodes[id] {
            return (x < 0.0, self.number(x.abs()));
        }
        (false, self.expression(id).0)
    }

    /// `c * f1 * f2 …` with the coefficient first and omitted when it is 1.
    fn product(&mut self, coefficient: f64, factors: &[usize]) -> TokenStream {
        let mut parts: Vec<TokenStream> = factors.iter().map(|&f| self.factor(f)).collect();
        if coefficient == -1.0 && !parts.is_empty() {
            let first = &parts[0];
            parts[0] = quote!(-#first);
        } else if coefficient != 1.0 || parts.is_empty() {
            let lit = self.number(coefficient.abs());
            parts.insert(0, if coefficient < 0.0 { quote!(-#lit) } else { quote!(#lit) });
        }
        self.count.multiplications += parts.len() - 1;
        self.join_product(&parts)
    }

    fn build(&mut self, id: usize) -> (TokenStream, Precedence) {
        match &self.dag.nodes[id] {
            Node::Number(x) => {
                let lit = self.number(x.abs());
                if *x < 0.0 { (quote!(-#lit), Precedence::Product) } else { (quote!(#lit), Precedence::Operand) }
            }
            Node::Variable(s) => {
                let name = &self.names[s];
                (quote!(#name), Precedence::Operand)
            }
            Node::Sum(terms) => {
                self.count.additions += terms.len() - 1;
                let terms = terms.clone();
                let mut tokens = TokenStream::new();
                for (k, &t) in terms.iter().enumerate() {
                    let (negative, magnitude) = self.term(t);
                    tokens.extend(match (k, negative) {
                        (0, false) => magnitude,
                        (0, true) => quote!(-#magnitude),
                        (_, false) => quote!(+ #magnitude),
                        (_, true) => quote!(- #magnitude),
                    });
                }
                (tokens, Precedence::Sum)
            }
            Node::Product(factors) => {
                let factors = factors.clone();
                let coefficient: f64 = factors
                    .iter()
                    .filter_map(|&f| match self.dag.nodes[f] {
                        Node::Number(x) => Some(x),
                        _ => None,
                    })
                    .product();
                let rest: Vec<usize> =
                    factors.iter().copied().filter(|&f| !matches!(self.dag.nodes[f], Node::Number(_))).collect();
                (self.product(coefficient, &rest), Precedence::Product)
            }
            Node::HalfPower(base, half) => {
                let (base, half) = (*base, *half);
                let b = self.factor(base);
                let (magnitude, root) = (half.unsigned_abs() / 2, half % 2 != 0);
                let mut factors: Vec<TokenStream> = (0..magnitude).map(|_| b.clone()).collect();
                if root {
                    self.count.square_roots += 1;
                    factors.push(quote!(#b.sqrt()));
                }
                self.count.multiplications += factors.len().saturating_sub(1);
                let power = self.join_product(&factors);
                if half < 0 {
                    self.count.divisions += 1;
                    let denominator = if factors.len() > 1 { quote!((#power)) } else { power };
                    let one = self.number(1.0);
                    (quote!(#one / #denominator), Precedence::Product)
                } else if factors.len() > 1 {
                    (power, Precedence::Product)
                } else {
                    (power, Precedence::Operand)
                }
            }
        }
    }
}

impl Emitter<'_> {
    /// `a * b * …` (the factors already parenthesised as needed).
    fn join_product(&self, factors: &[TokenStream]) -> TokenStream {
        match factors {
            [] => self.number(1.0),
            [first, rest @ ..] => quote!(#first #(* #rest)*),
        }
    }
}
