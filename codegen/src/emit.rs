//! Rust source for the generated crate, built as token trees and formatted with prettyplease.

use std::collections::{BTreeSet, HashMap};

use model_spec::Model;
use model_spec::ir::Role;
use proc_macro2::{Ident, Span, TokenStream};
use quote::quote;
use symbolica::atom::{Atom, AtomCore};

use crate::algebra::{Symbol, symbol};
use crate::cse::{Dag, OperationCount};
use crate::linearise::CanonicalForm;
use crate::symbols::Symbols;
use crate::{Derived, GenerateError};

/// The command that regenerates the files, as named in their headers.
pub const REGENERATE: &str = "cargo run -p bikedyn-codegen --release";

fn ident(name: &str) -> Ident {
    Ident::new(name, Span::call_site())
}

fn header(lines: &[String]) -> TokenStream {
    let docs = lines.iter().map(|l| format!(" {l}"));
    quote!(#(#![doc = #docs])*)
}

fn format(tokens: TokenStream) -> Result<String, String> {
    let file: syn::File = syn::parse2(tokens.clone()).map_err(|e| {
        format!("emitted code does not parse: {e}: {}", tokens.to_string().chars().take(4000).collect::<String>())
    })?;
    Ok(prettyplease::unparse(&file))
}

/// Where an evaluator's inputs come from.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Argument {
    /// `p`: the parameters in spec order.
    Parameters,
    /// `q`: every coordinate in spec order.
    Coordinates,
    /// `u`: every speed, independent then dependent.
    Speeds,
    /// `independent_speeds`: the independent speeds.
    IndependentSpeeds,
    /// The dependent speeds, bound by the evaluator itself between its stages (to
    /// [`Body::dependent_speeds`]).
    DependentSpeeds,
    /// `inputs`: the inputs in spec order.
    Inputs,
    /// `v`: the forward speed.
    ForwardSpeed,
}

/// The statements and result expressions of one evaluator.
struct Body {
    /// The arguments' bindings, the sines and cosines, and the first stage's shared values.
    statements: TokenStream,
    /// The first stage's results.
    results: Vec<TokenStream>,
    /// Each later stage's shared values and results.
    later: Vec<(TokenStream, Vec<TokenStream>)>,
    /// `[a, _, c]`: the names of the dependent speeds (`_` where unread), for an evaluator
    /// taking [`Argument::DependentSpeeds`].
    dependent_speeds: TokenStream,
    count: OperationCount,
    trig_calls: usize,
}

/// Symbols of `roots` and of the definitions they reach, and those definitions in order.
fn reach<'d>(roots: &[Atom], definitions: &'d [(Symbol, Atom)]) -> (BTreeSet<Symbol>, Vec<&'d (Symbol, Atom)>) {
    let mut used: BTreeSet<Symbol> = roots.iter().flat_map(|r| r.get_all_symbols(false)).collect();
    let mut needed = vec![false; definitions.len()];
    for (k, (s, value)) in definitions.iter().enumerate().rev() {
        if used.contains(s) {
            needed[k] = true;
            used.extend(value.get_all_symbols(false));
        }
    }
    let reached = definitions.iter().zip(needed).filter(|(_, n)| *n).map(|(d, _)| d).collect();
    (used, reached)
}

fn body(
    model: &Model,
    symbols: &Symbols,
    speeds: &[String],
    definitions: &[(Symbol, Atom)],
    stages: &[Vec<Atom>],
    arguments: &[Argument],
    generic: bool,
) -> Result<Body, String> {
    let roots: Vec<Atom> = stages.concat();
    let (used, reached) = reach(&roots, definitions);
    let mut dag = Dag::default();
    // Horner-like nesting of common factors: fewer multiplications than the expanded form.
    let nested = |e: &Atom| e.collect_horner(None::<&[Symbol]>);
    for (s, value) in &reached {
        dag.define(*s, &nested(value))?;
    }
    let stage_ids = stages
        .iter()
        .map(|roots| roots.iter().map(|r| dag.add(&nested(r))).collect::<Result<Vec<_>, _>>())
        .collect::<Result<Vec<_>, _>>()?;

    let mut names: HashMap<Symbol, Ident> = HashMap::new();
    for (s, _) in &reached {
        names.insert(*s, ident("_"));
    }
    let mut statements = TokenStream::new();
    let mut dependent_speeds = TokenStream::new();
    // `[a, b, _, …]`, a name where the evaluator reads the value.
    let pattern = |entries: Vec<(String, Vec<Symbol>)>, names: &mut HashMap<Symbol, Ident>| {
        let slots = entries.iter().map(|(name, reads)| {
            let read = reads.iter().any(|s| used.contains(s));
            if read { ident(name) } else { ident("_") }
        });
        let slots: Vec<Ident> = slots.collect();
        for ((name, reads), _) in entries.iter().zip(&slots) {
            if let Some(first) = reads.first() {
                names.insert(*first, ident(name));
            }
        }
        quote!([#(#slots),*])
    };
    // Binds `let [a, b, _, …] = *arg;`.
    let mut bind = |arg: &str, entries: Vec<(String, Vec<Symbol>)>, names: &mut HashMap<Symbol, Ident>| {
        let (arg, slots) = (ident(arg), pattern(entries, names));
        statements.extend(quote!(let #slots = *#arg;));
    };
    let speed_entries =
        |speeds: &[String]| speeds.iter().map(|s| (s.clone(), vec![symbols.speed[s]])).collect::<Vec<_>>();
    let trig_reads = |name: &str| symbols.trig.get(name).map(|t| vec![t.sin, t.cos]).unwrap_or_default();
    let mut bound_angles = BTreeSet::new();
    for argument in arguments {
        match argument {
            Argument::Parameters => {
                let entries = model
                    .parameters
                    .iter()
                    .map(|p| {
                        bound_angles.insert(p.name.clone());
                        let mut reads = vec![symbols.parameter[&p.name]];
                        reads.extend(trig_reads(&p.name));
                        (p.name.clone(), reads)
                    })
                    .collect();
                bind("p", entries, &mut names);
            }
            Argument::Coordinates => {
                let entries = model
                    .coordinates
                    .iter()
                    .map(|c| {
                        bound_angles.insert(c.name.clone());
                        let mut reads: Vec<Symbol> = symbols.coordinate.get(&c.name).copied().into_iter().collect();
                        if reads.is_empty() {
                            // An ignorable coordinate enters only through its sine and cosine;
                            // this placeholder keeps the value's name free.
                            reads.push(symbol(&format!("unused_value_{}", c.name)));
                        }
                        reads.extend(trig_reads(&c.name));
                        (c.name.clone(), reads)
                    })
                    .collect();
                bind("q", entries, &mut names);
            }
            Argument::Speeds => bind("u", speed_entries(speeds), &mut names),
            Argument::IndependentSpeeds => {
                bind("independent_speeds", speed_entries(&model.independent_speeds), &mut names);
            }
            Argument::DependentSpeeds => dependent_speeds = pattern(speed_entries(&model.dependent_speeds), &mut names),
            Argument::Inputs => {
                let entries = model.inputs.iter().map(|i| (i.name.clone(), vec![symbols.input[&i.name]])).collect();
                bind("inputs", entries, &mut names);
            }
            Argument::ForwardSpeed => {
                names.insert(symbols.forward_speed, ident("v"));
            }
        }
    }
    let mut trig_calls = 0;
    for (angle, t) in symbols.trig.iter().collect::<std::collections::BTreeMap<_, _>>() {
        if !(used.contains(&t.sin) || used.contains(&t.cos)) {
            continue;
        }
        if !bound_angles.contains(angle) {
            return Err(format!("the evaluator depends on the angle `{angle}`, which it does not take"));
        }
        let (sin, cos, a) = (ident(&format!("sin_{angle}")), ident(&format!("cos_{angle}")), ident(angle));
        names.insert(t.sin, sin.clone());
        names.insert(t.cos, cos.clone());
        statements.extend(quote!(let (#sin, #cos) = #a.sin_cos();));
        trig_calls += 2;
    }
    if let Some(s) = used.iter().find(|s| !names.contains_key(s)) {
        return Err(format!("the evaluator depends on `{}`, which it does not take", s.get_name()));
    }
    let stage_ids: Vec<&[usize]> = stage_ids.iter().map(Vec::as_slice).collect();
    let (stages, count) = dag.emit(&stage_ids, &names, generic);
    let mut stages = stages.into_iter();
    let (lets, results) = stages.next().unwrap_or_default();
    statements.extend(lets);
    Ok(Body { statements, results, later: stages.collect(), dependent_speeds, count, trig_calls })
}

/// `[[…], …]` of `rows` rows from row-major expressions.
fn matrix(entries: &[TokenStream], rows: usize) -> TokenStream {
    let columns = entries.len().checked_div(rows).unwrap_or(0);
    let rows = entries.chunks(columns.max(1)).take(rows).map(|row| quote!([#(#row),*]));
    quote!([#(#rows),*])
}

fn describe(what: &str, body: &Body) -> String {
    format!("{what}: {}, {} trigonometric calls", body.count, body.trig_calls)
}

/// The module of one model: its parameters, coordinates and evaluators.
pub fn model_module(
    model: &Model,
    derived: &Derived,
    spec_hash: &str,
    spec_path: &str,
) -> Result<String, GenerateError> {
    let fail = |m: String| GenerateError::new(model, m);
    let (symbols, canonical, nonlinear) = (&derived.symbols, &derived.canonical, &derived.nonlinear);
    let speeds: Vec<String> = model.independent_speeds.iter().chain(&model.dependent_speeds).cloned().collect();
    // Generic evaluators (over `S: Scalar`) run on f64 and on dual numbers, which give the
    // exact derivatives that linearise the nonlinear equations about any motion.
    let staged_evaluator = |stages: &[Vec<Atom>], arguments: &[Argument], generic: bool| {
        body(model, symbols, &speeds, &nonlinear.definitions, stages, arguments, generic).map_err(fail)
    };
    let evaluator =
        |roots: Vec<Atom>, arguments: &[Argument], generic: bool| staged_evaluator(&[roots], arguments, generic);
    use Argument::*;

    let blocks = [&canonical.m, &canonical.c0, &canonical.c1, &canonical.k0, &canonical.k2, &canonical.ks];
    let n = canonical.m.len();
    let linear = evaluator(blocks.iter().flat_map(|b| b.iter().flatten().cloned()).collect(), &[Parameters], true)?;
    let (m, c0, c1, k0, k2, ks) = {
        let e = &linear.results;
        let block = |k: usize| matrix(&e[k * n * n..(k + 1) * n * n], n);
        (block(0), block(1), block(2), block(3), block(4), block(5))
    };

    let (u, c, h, nq, ni) = (
        speeds.len(),
        nonlinear.constraint_matrix.len(),
        nonlinear.holonomic.len(),
        model.coordinates.len(),
        model.independent_speeds.len(),
    );
    let constraints =
        evaluator(nonlinear.constraint_matrix.iter().flatten().cloned().collect(), &[Parameters, Coordinates], true)?;
    let constraint_matrix = matrix(&constraints.results, c);
    let motion_roots: Vec<Atom> = nonlinear
        .mass_matrix
        .iter()
        .flatten()
        .chain(&nonlinear.forcing)
        .chain(&nonlinear.constraint_bias)
        .chain(&nonlinear.contact_velocity)
        .cloned()
        .collect();
    let motion = evaluator(motion_roots.clone(), &[Parameters, Coordinates, Speeds, Inputs], true)?;
    // `Dynamics { … }` of M (row-major), f, b and the contact velocity.
    let dynamics_value = |e: &[TokenStream]| {
        let mass_matrix = matrix(&e[..u * u], u);
        let (forcing, rest) = e[u * u..].split_at(u);
        let (bias, velocity) = rest.split_at(c);
        quote! {
            Dynamics {
                mass_matrix: #mass_matrix,
                forcing: [#(#forcing),*],
                constraint_bias: [#(#bias),*],
                contact_velocity: [#(#velocity),*],
            }
        }
    };
    let motion_value = dynamics_value(&motion.results);
    // The simulation's right-hand side: the constraints and the motion in one pass (f64),
    // sharing their sines, cosines and intermediates.
    let one_pass = staged_evaluator(
        &[nonlinear.constraint_matrix.iter().flatten().cloned().collect(), motion_roots],
        &[Parameters, Coordinates, IndependentSpeeds, Inputs, DependentSpeeds],
        false,
    )?;
    let one_pass_constraints = matrix(&one_pass.results, c);
    let (one_pass_later_lets, one_pass_value) = match one_pass.later.as_slice() {
        [(lets, results)] => (lets, dynamics_value(results)),
        _ => unreachable!("two stages in, two out"),
    };
    let one_pass_lets = &one_pass.statements;
    let one_pass_dependent = &one_pass.dependent_speeds;
    // The kinetic energy at the simulation's samples, the same way: A, the dependent speeds, T.
    let kinetic = staged_evaluator(
        &[nonlinear.constraint_matrix.iter().flatten().cloned().collect(), vec![nonlinear.kinetic_energy.clone()]],
        &[Parameters, Coordinates, IndependentSpeeds, DependentSpeeds],
        false,
    )?;
    let kinetic_constraints = matrix(&kinetic.results, c);
    let (kinetic_later_lets, kinetic_energy) = match kinetic.later.as_slice() {
        [(lets, results)] => (lets, &results[0]),
        _ => unreachable!("two stages in, two out"),
    };
    let kinetic_lets = &kinetic.statements;
    let kinetic_dependent = &kinetic.dependent_speeds;
    let nd = model.dependent_speeds.len();
    let contact = evaluator(
        nonlinear.holonomic.iter().chain(nonlinear.holonomic_jacobian.iter().flatten()).cloned().collect(),
        &[Parameters, Coordinates],
        false,
    )?;
    let (residual, jacobian) = (&contact.results[..h], matrix(&contact.results[h..], h));
    let heights = evaluator(nonlinear.holonomic.clone(), &[Parameters, Coordinates], false)?;
    let height_values = &heights.results;
    let potential = evaluator(vec![nonlinear.potential_energy.clone()], &[Parameters, Coordinates], false)?;
    let potential_energy = &potential.results[0];
    let steady = evaluator(nonlinear.steady_speeds.clone(), &[Parameters, ForwardSpeed], false)?;
    let steady_speeds = &steady.results;
    let located = nonlinear.positions.len();
    let positions =
        evaluator(nonlinear.positions.iter().flatten().cloned().collect(), &[Parameters, Coordinates], false)?;
    let position_rows = matrix(&positions.results, located);
    let down = model.down.index();
    let statements = [
        &linear.statements,
        &constraints.statements,
        &motion.statements,
        &contact.statements,
        &potential.statements,
        &steady.statements,
        &positions.statements,
    ];
    let [linear_lets, constraint_lets, motion_lets, contact_lets, potential_lets, steady_lets, position_lets] =
        statements;
    let height_lets = &heights.statements;

    let p = model.parameters.len();
    let inputs = model.inputs.len();
    let name = &model.name;
    let description = &model.description;
    let optional = |value: Option<f64>| match value {
        Some(v) => quote!(Some(#v)),
        None => quote!(None),
    };
    let params = model.parameters.iter().map(|x| {
        let (n, u, m) = (&x.name, &x.unit, &x.meaning);
        let (above, below) = (optional(x.above), optional(x.below));
        let plausible = match x.plausible {
            Some((low, high)) => quote!(Some((#low, #high))),
            None => quote!(None),
        };
        quote!(Parameter { name: #n, unit: #u, meaning: #m, above: #above, below: #below, plausible: #plausible })
    });
    let declared = description_items(model);
    let typed = typed_parameters(model, n);
    let canonical_coordinates = model.linearisation.coordinates.iter().map(|&c| model.coordinates[c].name.as_str());
    let coordinates = model.coordinates.iter().enumerate().map(|(k, x)| {
        let (n, m) = (&x.name, &x.meaning);
        let wheel = model.wheels.iter().any(|w| w.angle == k);
        let role = match x.role {
            Role::Independent => quote!(Role::Independent),
            Role::Dependent => quote!(Role::Dependent),
            Role::Ignorable => quote!(Role::Ignorable),
        };
        let speed = speeds.iter().position(|s| *s == x.speed).expect("validated: every coordinate has a speed");
        quote!(Coordinate { name: #n, meaning: #m, role: #role, speed: #speed, wheel: #wheel })
    });
    let input_entries = model.inputs.iter().map(|x| {
        let (n, u, m) = (&x.name, &x.unit, &x.meaning);
        let coordinate = &model.coordinates[x.coordinate].name;
        quote!(Input { name: #n, unit: #u, meaning: #m, coordinate: #coordinate })
    });
    let head = header(&[
        format!("The `{name}` model's evaluators, generated from `{spec_path}`. Do not edit by hand."),
        String::new(),
        format!("Regenerate with `{REGENERATE}`."),
        String::new(),
        format!("{}{spec_hash}", model_spec::HASH_LABEL),
        String::new(),
        describe("canonical form", &linear),
        String::new(),
        describe("velocity constraints", &constraints),
        String::new(),
        describe("mass matrix, forcing, constraint rate, contact velocity", &motion),
        String::new(),
        describe("velocity constraints and motion in one pass", &one_pass),
        String::new(),
        describe("velocity constraints and kinetic energy in one pass", &kinetic),
        String::new(),
        describe("contact heights and their Jacobian", &contact),
        String::new(),
        describe("contact heights", &heights),
        String::new(),
        describe("potential energy", &potential),
        String::new(),
        describe("positions", &positions),
    ]);
    let tokens = quote! {
        #head
        use crate::{
            Body, Canonical, Contact, Coordinate, Dual, Dynamics, Input, JointSpring, MissingParameter, Nonlinear,
            Parameter, ParameterSource, Role, Roles, Scalar, Wheel, fixed_size_speeds,
        };

        pub const NAME: &str = #name;
        pub const DESCRIPTION: &str = #description;
        /// Parameters in the order the evaluators take them (`p`).
        // Declared bounds are the spec's decimals, e.g. π/2 as 1.5707963267948966.
        #[allow(clippy::approx_constant)]
        pub const PARAMETERS: [Parameter; #p] = [#(#params),*];
        /// The canonical coordinates q, in matrix order.
        pub const CANONICAL_COORDINATES: [&str; #n] = [#(#canonical_coordinates),*];
        /// Every coordinate, in the order the nonlinear evaluators take them (`q`).
        pub const COORDINATES: [Coordinate; #nq] = [#(#coordinates),*];
        /// Every speed, independent then dependent (`u`).
        pub const SPEEDS: [&str; #u] = [#(#speeds),*];
        /// The inputs (`inputs`).
        pub const INPUTS: [Input; #inputs] = [#(#input_entries),*];
        #declared
        #typed

        /// The canonical matrices M, C0, C1, K0, K2, Ks for one parameter set, on f64 or dual
        /// numbers.
        #[allow(non_snake_case, clippy::all)]
        pub fn canonical<S: Scalar>(p: &[S; #p]) -> Canonical<#n, S> {
            #linear_lets
            Canonical { m: #m, c0: #c0, c1: #c1, k0: #k0, k2: #k2, ks: #ks }
        }

        /// The velocity constraints' matrix A(q): A u = 0, on f64 or dual numbers.
        #[allow(non_snake_case, clippy::all)]
        pub fn velocity_constraints<S: Scalar>(p: &[S; #p], q: &[S; #nq]) -> [[S; #u]; #c] {
            #constraint_lets
            #constraint_matrix
        }

        /// The unconstrained equations M u̇ = f, the constraints' rate term and the root contact
        /// velocity, on f64 or dual numbers.
        #[allow(non_snake_case, clippy::all)]
        pub fn dynamics<S: Scalar>(
            p: &[S; #p],
            q: &[S; #nq],
            u: &[S; #u],
            inputs: &[S; #inputs],
        ) -> Dynamics<#u, #c, S> {
            #motion_lets
            #motion_value
        }

        /// The velocity constraints and the unconstrained equations in one pass, sharing their
        /// sines, cosines and intermediates: A(q), then the dependent speeds that
        /// `dependent_speeds` gives for it (`None` ends the evaluation with `None`), then M, f,
        /// b and the root contact velocity as [`dynamics`] gives them at all the speeds.
        #[allow(non_snake_case, clippy::all)]
        pub fn motion(
            p: &[f64; #p],
            q: &[f64; #nq],
            independent_speeds: &[f64; #ni],
            inputs: &[f64; #inputs],
            dependent_speeds: impl FnOnce(&[[f64; #u]; #c]) -> Option<[f64; #nd]>,
        ) -> Option<Dynamics<#u, #c>> {
            #one_pass_lets
            let #one_pass_dependent = dependent_speeds(&#one_pass_constraints)?;
            #one_pass_later_lets
            Some(#one_pass_value)
        }

        /// The kinetic energy ½ uᵀ M u (J) in one pass with the velocity constraints: A(q),
        /// then the dependent speeds that `dependent_speeds` gives for it (`None` ends the
        /// evaluation with `None`), then the energy at all the speeds.
        #[allow(non_snake_case, clippy::all)]
        pub fn kinetic_energy(
            p: &[f64; #p],
            q: &[f64; #nq],
            independent_speeds: &[f64; #ni],
            dependent_speeds: impl FnOnce(&[[f64; #u]; #c]) -> Option<[f64; #nd]>,
        ) -> Option<f64> {
            #kinetic_lets
            let #kinetic_dependent = dependent_speeds(&#kinetic_constraints)?;
            #kinetic_later_lets
            Some(#kinetic_energy)
        }

        /// The constrained wheels' contact heights (m), zero in contact.
        #[allow(non_snake_case, clippy::all)]
        pub fn contact_heights(p: &[f64; #p], q: &[f64; #nq]) -> [f64; #h] {
            #height_lets
            [#(#height_values),*]
        }

        /// The constrained wheels' contact heights and their Jacobian in q.
        #[allow(non_snake_case, clippy::all)]
        pub fn contact(p: &[f64; #p], q: &[f64; #nq]) -> Contact<#h, #nq> {
            #contact_lets
            Contact { residual: [#(#residual),*], jacobian: #jacobian }
        }

        /// The potential energy of gravity and the joint springs (J).
        #[allow(non_snake_case, clippy::all)]
        pub fn potential_energy(p: &[f64; #p], q: &[f64; #nq]) -> f64 {
            #potential_lets
            #potential_energy
        }

        /// The independent speeds of the steady motion at forward speed `v`.
        #[allow(non_snake_case, clippy::all)]
        pub fn steady_speeds(p: &[f64; #p], v: f64) -> [f64; #ni] {
            #steady_lets
            [#(#steady_speeds),*]
        }

        /// Every body's mass centre, then every wheel's centre, relative to the root wheel's
        /// contact point in heading axes (m).
        #[allow(non_snake_case, clippy::all)]
        pub fn positions(p: &[f64; #p], q: &[f64; #nq]) -> [[f64; 3]; #located] {
            #position_lets
            #position_rows
        }

        fn canonical_into<S: Scalar>(p: &[S], out: &mut [S]) {
            canonical::<S>(p.try_into().expect("one value per parameter")).write_row_major(out);
        }

        fn velocity_constraints_into<S: Scalar>(p: &[S], q: &[S], out: &mut [S]) {
            let a = velocity_constraints::<S>(p.try_into().expect("one value per parameter"), q.try_into().expect("one value per coordinate"));
            out[..#c * #u].copy_from_slice(a.as_flattened());
        }

        fn dynamics_into<S: Scalar>(p: &[S], q: &[S], u: &[S], inputs: &[S], out: &mut [S]) {
            dynamics::<S>(
                p.try_into().expect("one value per parameter"),
                q.try_into().expect("one value per coordinate"),
                u.try_into().expect("one value per speed"),
                inputs.try_into().expect("one value per input"),
            )
            .write_into(out);
        }

        fn motion_into(
            p: &[f64],
            q: &[f64],
            independent_speeds: &[f64],
            inputs: &[f64],
            dependent_speeds: &mut dyn FnMut(&[f64], &mut [f64]) -> bool,
            out: &mut [f64],
        ) -> bool {
            let solved = motion(
                p.try_into().expect("one value per parameter"),
                q.try_into().expect("one value per coordinate"),
                independent_speeds.try_into().expect("one value per independent speed"),
                inputs.try_into().expect("one value per input"),
                fixed_size_speeds(dependent_speeds),
            );
            solved.map(|d| d.write_into(out)).is_some()
        }

        fn kinetic_energy_of(
            p: &[f64],
            q: &[f64],
            independent_speeds: &[f64],
            dependent_speeds: &mut dyn FnMut(&[f64], &mut [f64]) -> bool,
        ) -> Option<f64> {
            kinetic_energy(
                p.try_into().expect("one value per parameter"),
                q.try_into().expect("one value per coordinate"),
                independent_speeds.try_into().expect("one value per independent speed"),
                fixed_size_speeds(dependent_speeds),
            )
        }

        fn contact_heights_into(p: &[f64], q: &[f64], out: &mut [f64]) {
            let heights = contact_heights(p.try_into().expect("one value per parameter"), q.try_into().expect("one value per coordinate"));
            out[..#h].copy_from_slice(&heights);
        }

        fn contact_into(p: &[f64], q: &[f64], out: &mut [f64]) {
            contact(p.try_into().expect("one value per parameter"), q.try_into().expect("one value per coordinate")).write_into(out);
        }

        fn potential_energy_of(p: &[f64], q: &[f64]) -> f64 {
            potential_energy(p.try_into().expect("one value per parameter"), q.try_into().expect("one value per coordinate"))
        }

        fn positions_into(p: &[f64], q: &[f64], out: &mut [f64]) {
            let x = positions(p.try_into().expect("one value per parameter"), q.try_into().expect("one value per coordinate"));
            for (slot, value) in out.iter_mut().zip(x.iter().flatten()) {
                *slot = *value;
            }
        }

        fn steady_speeds_into(p: &[f64], v: f64, out: &mut [f64]) {
            for (slot, value) in out.iter_mut().zip(steady_speeds(p.try_into().expect("one value per parameter"), v)) {
                *slot = value;
            }
        }

        /// This model's entry in [`crate::MODELS`].
        pub const MODEL: crate::Model = crate::Model {
            name: NAME,
            description: DESCRIPTION,
            parameters: &PARAMETERS,
            gravity: GRAVITY,
            bodies: &BODIES,
            wheels: &WHEELS,
            joint_springs: &JOINT_SPRINGS,
            roles: ROLES,
            coordinates: &CANONICAL_COORDINATES,
            canonical_into: canonical_into::<f64>,
            canonical_dual_into: canonical_into::<Dual>,
            nonlinear: Nonlinear {
                coordinates: &COORDINATES,
                speeds: &SPEEDS,
                independent_speeds: #ni,
                inputs: &INPUTS,
                constraints: #c,
                holonomic: #h,
                velocity_constraints_into: velocity_constraints_into::<f64>,
                dynamics_into: dynamics_into::<f64>,
                velocity_constraints_dual_into: velocity_constraints_into::<Dual>,
                dynamics_dual_into: dynamics_into::<Dual>,
                motion_into,
                kinetic_energy: kinetic_energy_of,
                contact_heights_into,
                contact_into,
                potential_energy: potential_energy_of,
                steady_speeds_into,
                positions_into,
                down: #down,
            },
        };
    };
    format(tokens).map_err(fail)
}

/// The crate root: the shared description types (hand-written, in `bikedyn-model-description`),
/// the model modules and the registry.
pub fn library(models: &[&Model], spec_hash: &str) -> Result<String, String> {
    let modules: Vec<Ident> = models.iter().map(|m| ident(&m.name)).collect();
    let head = header(&[
        "Evaluators generated from the model specifications in `model-spec/models/`. Do not edit by hand.".into(),
        String::new(),
        format!("Regenerate with `{REGENERATE}`."),
        String::new(),
        format!("{}{spec_hash}", model_spec::HASH_LABEL),
    ]);
    let tokens = quote! {
        #head

        pub use model_description::*;

        #(pub mod #modules;)*

        /// Every generated model, in spec-file order.
        pub static MODELS: &[Model] = &[#(#modules::MODEL),*];
    };
    format(tokens)
}

/// The model's gravity, bodies, wheels, joint springs and roles as constants.
fn description_items(model: &Model) -> TokenStream {
    let gravity = &model.gravity;
    let bodies = model.bodies.iter().map(|b| {
        let (name, meaning, mass) = (&b.name, &b.meaning, &b.mass);
        let point = &model.points[b.mass_centre];
        let centre = &point.name;
        let mut centre_parameters: Vec<&String> = point.offset.iter().flat_map(|e| &e.names).collect();
        let mut seen = BTreeSet::new();
        centre_parameters.retain(|n| seen.insert(*n));
        let entry = |i: usize, j: usize| match &b.inertia[i][j] {
            Some(p) => quote!(Some(#p)),
            None => quote!(None),
        };
        let moment = |i: usize| b.inertia[i][i].as_deref().unwrap_or_default().to_string();
        let (xx, yy, zz) = (moment(0), moment(1), moment(2));
        let (xy, xz, yz) = (entry(0, 1), entry(0, 2), entry(1, 2));
        quote!(Body {
            name: #name,
            meaning: #meaning,
            mass: #mass,
            mass_centre: #centre,
            mass_centre_parameters: &[#(#centre_parameters),*],
            inertia: crate::Inertia { xx: #xx, yy: #yy, zz: #zz, xy: #xy, xz: #xz, yz: #yz },
        })
    });
    let wheels = model.wheels.iter().map(|w| {
        let (name, meaning, radius, mass) = (&w.name, &w.meaning, &w.radius, &w.mass);
        let (axial, diametral) = (&w.axial_inertia, &w.diametral_inertia);
        let contact = match w.contact {
            model_spec::ir::Contact::Root => quote!(crate::WheelContact::Root),
            model_spec::ir::Contact::Constrained => quote!(crate::WheelContact::Constrained),
        };
        quote!(Wheel {
            name: #name,
            meaning: #meaning,
            radius: #radius,
            mass: #mass,
            axial_inertia: #axial,
            diametral_inertia: #diametral,
            contact: #contact,
        })
    });
    let springs = model.joint_springs.iter().map(|s| {
        let (coordinate, stiffness, damping) = (&model.coordinates[s.coordinate].name, &s.stiffness, &s.damping);
        quote!(JointSpring { coordinate: #coordinate, stiffness: #stiffness, damping: #damping })
    });
    let role = |index: Option<usize>| match index {
        Some(k) => {
            let name = &model.coordinates[k].name;
            quote!(Some(#name))
        }
        None => quote!(None),
    };
    let (lean, steer) = (role(model.roles.lean), role(model.roles.steer));
    let (nb, nw, ns) = (model.bodies.len(), model.wheels.len(), model.joint_springs.len());
    quote! {
        /// The parameter holding the gravitational acceleration.
        pub const GRAVITY: &str = #gravity;
        /// The rigid bodies other than the wheels.
        pub const BODIES: [Body; #nb] = [#(#bodies),*];
        /// The rolling wheels.
        pub const WHEELS: [Wheel; #nw] = [#(#wheels),*];
        /// The torsional springs and dampers on joints.
        pub const JOINT_SPRINGS: [JointSpring; #ns] = [#(#springs),*];
        /// The canonical coordinates the analyses give a meaning.
        pub const ROLES: Roles = Roles { lean: #lean, steer: #steer };
    }
}

/// `Parameters`: the model's parameters as a struct of named fields, beside the slice API.
fn typed_parameters(model: &Model, n: usize) -> TokenStream {
    let p = model.parameters.len();
    let fields: Vec<Ident> = model.parameters.iter().map(|x| ident(&x.name)).collect();
    let names: Vec<&String> = model.parameters.iter().map(|x| &x.name).collect();
    let docs = model.parameters.iter().map(|x| format!(" {} ({})", x.meaning, x.unit));
    let indices = 0..p;
    quote! {
        /// The parameters by name, in SI units; [`Parameters::to_array`] gives the `p` the
        /// evaluators take.
        #[derive(Debug, Clone, Copy, PartialEq)]
        #[allow(non_snake_case)]
        pub struct Parameters {
            #(#[doc = #docs] pub #fields: f64,)*
        }

        impl Parameters {
            /// From values in [`PARAMETERS`] order.
            pub fn from_array(p: &[f64; #p]) -> Self {
                Parameters { #(#fields: p[#indices],)* }
            }

            /// The values in [`PARAMETERS`] order.
            pub fn to_array(&self) -> [f64; #p] {
                [#(self.#fields),*]
            }

            /// From any source of named values; the first parameter it lacks is the error.
            pub fn from_set(set: &impl ParameterSource) -> Result<Self, MissingParameter> {
                let get = |name: &'static str| set.parameter(name).ok_or(MissingParameter { model: NAME, name });
                Ok(Parameters { #(#fields: get(#names)?,)* })
            }

            /// The canonical matrices for these parameters.
            pub fn canonical(&self) -> Canonical<#n> {
                canonical(&self.to_array())
            }
        }
    }
}

/// Number of terms of each canonical entry, for reports.
pub fn term_count(canonical: &CanonicalForm) -> usize {
    [&canonical.m, &canonical.c0, &canonical.c1, &canonical.k0, &canonical.k2, &canonical.ks]
        .iter()
        .flat_map(|b| b.iter().flatten())
        .map(|e: &Atom| e.nterms())
        .sum()
}
