//! From the file as written to the validated [`Model`]: resolve every name, order frames and
//! points, and check the structure the generator relies on.

use std::collections::{BTreeMap, HashMap, HashSet};
use std::path::Path;

use toml::Spanned;

use crate::expr::names_in;
use crate::format::{self, File};
use crate::ir::*;
use crate::{SpecError, line_of};

/// Resolves a referenced name (with what refers to it, for the message) to its index.
type Resolve<'a> = dyn Fn(&Spanned<String>, &str) -> Result<usize, SpecError> + 'a;

struct Context<'a> {
    text: &'a str,
    path: &'a Path,
    parameters: HashSet<String>,
    used_parameters: std::cell::RefCell<HashSet<String>>,
}

impl Context<'_> {
    fn error<T>(&self, at: &Spanned<T>, message: impl Into<String>) -> SpecError {
        SpecError {
            file: self.path.to_path_buf(),
            line: Some(line_of(self.text, at.span().start)),
            message: message.into(),
        }
    }

    fn parameter(&self, name: &Spanned<String>, what: &str) -> Result<String, SpecError> {
        let n = name.get_ref();
        if !self.parameters.contains(n) {
            return Err(
                self.error(name, format!("{what} `{n}` is not a declared parameter (add it to [[parameters]])"))
            );
        }
        self.used_parameters.borrow_mut().insert(n.clone());
        Ok(n.clone())
    }

    fn expr(&self, at: &Spanned<impl Sized>, text: &str, extra: &[&str], what: &str) -> Result<Expr, SpecError> {
        let names = names_in(text).map_err(|e| self.error(at, format!("{what}: `{text}`: {e}")))?;
        for n in &names {
            if extra.contains(&n.as_str()) {
                continue;
            }
            if !self.parameters.contains(n) {
                return Err(self.error(at, format!("{what}: `{n}` in `{text}` is not a declared parameter")));
            }
            self.used_parameters.borrow_mut().insert(n.clone());
        }
        Ok(Expr { text: text.to_string(), names })
    }
}

fn axis(ctx: &Context, s: &Spanned<String>, what: &str) -> Result<Axis, SpecError> {
    match s.get_ref().as_str() {
        "x" => Ok(Axis::X),
        "y" => Ok(Axis::Y),
        "z" => Ok(Axis::Z),
        other => Err(ctx.error(s, format!("{what}: axis `{other}` must be `x`, `y` or `z`"))),
    }
}

/// Names the generated evaluators give their own arguments, values and items: a parameter,
/// coordinate, speed or input of the same name would shadow one of them (or be shadowed) in
/// the emitted code.
const RESERVED: [&str; 45] = [
    "p",
    "q",
    "u",
    "v",
    "inputs",
    "out",
    "independent_speeds",
    "dependent_speeds",
    "S",
    "Some",
    "None",
    "Ok",
    "Err",
    "Option",
    "Result",
    "Body",
    "Canonical",
    "Contact",
    "Coordinate",
    "Dual",
    "Dynamics",
    "Input",
    "JointSpring",
    "MissingParameter",
    "Nonlinear",
    "Parameter",
    "ParameterSource",
    "Parameters",
    "Role",
    "Roles",
    "Scalar",
    "Wheel",
    "NAME",
    "DESCRIPTION",
    "PARAMETERS",
    "CANONICAL_COORDINATES",
    "COORDINATES",
    "SPEEDS",
    "INPUTS",
    "GRAVITY",
    "BODIES",
    "WHEELS",
    "JOINT_SPRINGS",
    "ROLES",
    "MODEL",
];

/// Rust's keywords, which no binding may be named.
const KEYWORDS: [&str; 52] = [
    "as", "async", "await", "break", "const", "continue", "crate", "dyn", "else", "enum", "extern", "false", "fn",
    "for", "if", "impl", "in", "let", "loop", "match", "mod", "move", "mut", "pub", "ref", "return", "self", "Self",
    "static", "struct", "super", "trait", "true", "type", "unsafe", "use", "where", "while", "abstract", "become",
    "box", "do", "final", "macro", "override", "priv", "typeof", "unsized", "virtual", "yield", "try", "gen",
];

/// Checks that `name` (of a `kind`) can name a value in the generated code: a letter, then
/// letters, digits or `_`; not a keyword; none of the evaluators' own names ([`RESERVED`],
/// `t` and digits, `sin_…`, `cos_…`).
fn check_name(ctx: &Context, name: &Spanned<String>, kind: &str) -> Result<(), SpecError> {
    let text = name.get_ref().as_str();
    let mut chars = text.chars();
    let is_name =
        chars.next().is_some_and(|c| c.is_ascii_alphabetic()) && chars.all(|c| c.is_ascii_alphanumeric() || c == '_');
    if !is_name {
        return Err(ctx.error(
            name,
            format!("{kind} `{text}`: a name is a letter, then letters, digits or `_` (e.g. `rR` or `lean_rate`)"),
        ));
    }
    if KEYWORDS.contains(&text) {
        return Err(ctx.error(name, format!("{kind} `{text}`: a Rust keyword cannot name a value; rename it")));
    }
    let temporary =
        text.strip_prefix('t').is_some_and(|digits| !digits.is_empty() && digits.bytes().all(|b| b.is_ascii_digit()));
    let generated = RESERVED.contains(&text)
        || temporary
        || ["sin_", "cos_", "unused_value_"].iter().any(|prefix| text.starts_with(prefix));
    if generated {
        return Err(ctx.error(
            name,
            format!(
                "{kind} `{text}`: the name is taken by the generated evaluators (their arguments p, q, u, v, inputs, \
                 their intermediates t0, t1, …, sin_x and cos_x, their types and constants); rename it"
            ),
        ));
    }
    Ok(())
}

/// Checks that every name in `names` is unique, across the kinds that share a namespace.
fn unique<'a>(
    ctx: &Context,
    names: impl IntoIterator<Item = (&'a Spanned<String>, &'static str)>,
) -> Result<(), SpecError> {
    let mut seen: HashMap<&str, &str> = HashMap::new();
    for (name, kind) in names {
        if let Some(prev) = seen.insert(name.get_ref(), kind) {
            return Err(
                ctx.error(name, format!("`{}` is declared twice (as a {prev} and as a {kind})", name.get_ref()))
            );
        }
    }
    Ok(())
}

pub fn validate(file: File, text: &str, path: &Path) -> Result<Model, SpecError> {
    let ctx = Context {
        text,
        path,
        parameters: file.parameters.iter().map(|p| p.name.get_ref().clone()).collect(),
        used_parameters: Default::default(),
    };
    unique(
        &ctx,
        file.parameters
            .iter()
            .map(|p| (&p.name, "parameter"))
            .chain(file.coordinates.iter().map(|c| (&c.name, "coordinate"))),
    )?;
    let values = file.parameters.iter().map(|p| (&p.name, "parameter"));
    let values = values.chain(file.coordinates.iter().map(|c| (&c.name, "coordinate")));
    let values = values.chain(file.speeds.independent.iter().chain(&file.speeds.dependent).map(|s| (s, "speed")));
    for (name, kind) in values.chain(file.inputs.iter().map(|i| (&i.name, "input"))) {
        check_name(&ctx, name, kind)?;
    }

    let gravity = ctx.parameter(&file.ground.gravity, "gravity")?;
    let down = axis(&ctx, &file.ground.down, "ground.down")?;
    let coordinates = coordinates(&ctx, &file)?;
    let coordinate_index = |name: &Spanned<String>, what: &str| -> Result<usize, SpecError> {
        coordinates
            .iter()
            .position(|c| &c.name == name.get_ref())
            .ok_or_else(|| ctx.error(name, format!("{what} `{}` is not a declared coordinate", name.get_ref())))
    };

    let frames = frames(&ctx, &file, &coordinates)?;
    let frame_index = |name: &Spanned<String>, what: &str| -> Result<usize, SpecError> {
        frames
            .iter()
            .position(|f| &f.name == name.get_ref())
            .ok_or_else(|| ctx.error(name, format!("{what}: unknown frame `{}`", name.get_ref())))
    };

    let roots: Vec<&format::Wheel> = file.wheels.iter().filter(|w| w.contact.get_ref() == "root").collect();
    let [root] = roots.as_slice() else {
        let at = file.wheels.first().map(|w| &w.contact).unwrap_or(&file.model.name);
        return Err(ctx.error(at, format!("exactly one wheel must have contact = \"root\" (found {})", roots.len())));
    };
    let points = points(&ctx, &file, root, &frame_index)?;
    let point_index = |name: &Spanned<String>, what: &str| -> Result<usize, SpecError> {
        points
            .iter()
            .position(|p| &p.name == name.get_ref())
            .ok_or_else(|| ctx.error(name, format!("{what}: unknown point `{}`", name.get_ref())))
    };

    let mut bodies = Vec::new();
    for b in &file.bodies {
        bodies.push(Body {
            name: b.name.get_ref().clone(),
            meaning: meaning_or_name(&b.meaning, &b.name),
            frame: frame_index(&b.frame, &format!("body `{}`", b.name.get_ref()))?,
            mass: ctx.parameter(&b.mass, "mass")?,
            mass_centre: point_index(&b.mass_centre, &format!("body `{}`", b.name.get_ref()))?,
            inertia: inertia(&ctx, &b.inertia)?,
        });
    }

    let mut wheels = Vec::new();
    for w in &file.wheels {
        let what = format!("wheel `{}`", w.name.get_ref());
        let angle = coordinate_index(&w.angle, &what)?;
        if coordinates[angle].role != Role::Ignorable {
            return Err(ctx.error(
                &w.angle,
                format!("{what}: its angle `{}` must be an ignorable coordinate", w.angle.get_ref()),
            ));
        }
        wheels.push(Wheel {
            name: w.name.get_ref().clone(),
            meaning: meaning_or_name(&w.meaning, &w.name),
            carrier: frame_index(&w.carrier, &what)?,
            spin_axis: axis(&ctx, &w.spin_axis, &what)?,
            angle,
            centre: point_index(&w.centre, &what)?,
            radius: ctx.parameter(&w.radius, "radius")?,
            mass: ctx.parameter(&w.mass, "mass")?,
            axial_inertia: ctx.parameter(&w.axial_inertia, "axial inertia")?,
            diametral_inertia: ctx.parameter(&w.diametral_inertia, "diametral inertia")?,
            contact: match w.contact.get_ref().as_str() {
                "root" => Contact::Root,
                "constrained" => Contact::Constrained,
                other => {
                    return Err(
                        ctx.error(&w.contact, format!("{what}: contact `{other}` must be `root` or `constrained`"))
                    );
                }
            },
        });
    }
    unique(&ctx, file.bodies.iter().map(|b| (&b.name, "body")).chain(file.wheels.iter().map(|w| (&w.name, "wheel"))))?;

    let constrained = wheels.iter().filter(|w| w.contact == Contact::Constrained).count();
    let dependent_coordinates = coordinates.iter().filter(|c| c.role == Role::Dependent).count();
    if dependent_coordinates != constrained {
        return Err(ctx.error(
            &file.model.name,
            format!("{dependent_coordinates} dependent coordinate(s) but {constrained} constrained wheel(s): each constrained wheel's height condition fixes one dependent coordinate"),
        ));
    }
    if file.speeds.dependent.len() != 3 * constrained {
        let at = file.speeds.dependent.first().unwrap_or(&file.model.name);
        return Err(ctx.error(
            at,
            format!(
                "{} dependent speed(s) but {constrained} constrained wheel(s), which give 3 velocity constraints each",
                file.speeds.dependent.len()
            ),
        ));
    }

    let mut inputs = Vec::new();
    for i in &file.inputs {
        inputs.push(Input {
            name: i.name.get_ref().clone(),
            coordinate: coordinate_index(&i.coordinate, &format!("input `{}`", i.name.get_ref()))?,
            unit: i.unit.clone(),
            meaning: i.meaning.clone(),
        });
    }
    let mut joint_springs = Vec::new();
    for s in &file.joint_springs {
        joint_springs.push(JointSpring {
            coordinate: coordinate_index(&s.coordinate, "joint spring")?,
            stiffness: ctx.parameter(&s.stiffness, "stiffness")?,
            damping: ctx.parameter(&s.damping, "damping")?,
        });
    }

    let linearisation = linearisation(&ctx, &file, &coordinates, &coordinate_index)?;
    let role = |name: &Option<Spanned<String>>, what: &str| -> Result<Option<usize>, SpecError> {
        let Some(name) = name else { return Ok(None) };
        let index = coordinate_index(name, &format!("roles.{what}"))?;
        if !linearisation.coordinates.contains(&index) {
            return Err(ctx.error(
                name,
                format!(
                    "roles.{what}: `{}` must be one of the canonical coordinates in [linearisation]",
                    name.get_ref()
                ),
            ));
        }
        Ok(Some(index))
    };
    let roles = Roles { lean: role(&file.roles.lean, "lean")?, steer: role(&file.roles.steer, "steer")? };
    if roles.lean.is_some() && roles.lean == roles.steer {
        let at = file.roles.steer.as_ref().expect("steer is set when it equals lean");
        return Err(ctx.error(at, "roles: lean and steer must be different coordinates"));
    }
    let mut parameters = Vec::new();
    for p in &file.parameters {
        let bound = |b: &Option<Spanned<f64>>, what: &str| -> Result<Option<f64>, SpecError> {
            match b {
                Some(value) if !value.get_ref().is_finite() => {
                    Err(ctx.error(value, format!("parameter `{}`: `{what}` must be a finite number", p.name.get_ref())))
                }
                Some(value) => Ok(Some(*value.get_ref())),
                None => Ok(None),
            }
        };
        let (above, below) = (bound(&p.above, "above")?, bound(&p.below, "below")?);
        if let (Some(low), Some(high), Some(at)) = (above, below, &p.below)
            && low >= high
        {
            return Err(ctx
                .error(at, format!("parameter `{}`: `below` = {high} must exceed `above` = {low}", p.name.get_ref())));
        }
        let plausible = match &p.plausible {
            None => None,
            Some(range) => match range.get_ref().as_slice() {
                &[low, high] if low.is_finite() && high.is_finite() && low < high => Some((low, high)),
                _ => {
                    return Err(ctx.error(
                        range,
                        format!(
                            "parameter `{}`: `plausible` must be [lo, hi], two finite numbers with lo < hi",
                            p.name.get_ref()
                        ),
                    ));
                }
            },
        };
        parameters.push(Parameter {
            name: p.name.get_ref().clone(),
            unit: p.unit.clone(),
            meaning: p.meaning.clone(),
            above,
            below,
            plausible,
        });
    }

    let unused: Vec<&String> = file
        .parameters
        .iter()
        .map(|p| p.name.get_ref())
        .filter(|p| !ctx.used_parameters.borrow().contains(*p))
        .collect();
    if let Some(first) = unused.first() {
        let at = &file.parameters.iter().find(|p| p.name.get_ref() == *first).expect("listed from parameters").name;
        return Err(ctx.error(at, format!("parameter `{first}` is declared but never used")));
    }

    Ok(Model {
        name: file.model.name.get_ref().clone(),
        description: file.model.description.clone(),
        source: path.to_path_buf(),
        parameters,
        down,
        gravity,
        coordinates,
        independent_speeds: file.speeds.independent.iter().map(|s| s.get_ref().clone()).collect(),
        dependent_speeds: file.speeds.dependent.iter().map(|s| s.get_ref().clone()).collect(),
        frames,
        points,
        bodies,
        wheels,
        inputs,
        joint_springs,
        linearisation,
        roles,
    })
}

/// A body's or wheel's meaning as the spec gives it, or its name with spaces.
fn meaning_or_name(meaning: &Option<String>, name: &Spanned<String>) -> String {
    meaning.clone().unwrap_or_else(|| name.get_ref().replace('_', " "))
}

fn coordinates(ctx: &Context, file: &File) -> Result<Vec<Coordinate>, SpecError> {
    let mut speed_kind: BTreeMap<&str, (&Spanned<String>, bool)> = BTreeMap::new();
    for (list, independent) in [(&file.speeds.independent, true), (&file.speeds.dependent, false)] {
        for s in list {
            if speed_kind.insert(s.get_ref(), (s, independent)).is_some() {
                return Err(ctx.error(s, format!("speed `{}` is listed twice in [speeds]", s.get_ref())));
            }
        }
    }
    let mut out = Vec::new();
    let mut claimed = HashSet::new();
    for c in &file.coordinates {
        let role = match c.role.get_ref().as_str() {
            "independent" => Role::Independent,
            "dependent" => Role::Dependent,
            "ignorable" => Role::Ignorable,
            other => {
                return Err(ctx.error(
                    &c.role,
                    format!(
                        "coordinate `{}`: role `{other}` must be `independent`, `dependent` or `ignorable`",
                        c.name.get_ref()
                    ),
                ));
            }
        };
        if !speed_kind.contains_key(c.speed.get_ref().as_str()) {
            return Err(ctx.error(
                &c.speed,
                format!(
                    "coordinate `{}`: its speed `{}` is neither independent nor dependent (list it in [speeds])",
                    c.name.get_ref(),
                    c.speed.get_ref()
                ),
            ));
        }
        if !claimed.insert(c.speed.get_ref().clone()) {
            return Err(ctx.error(&c.speed, format!("speed `{}` belongs to two coordinates", c.speed.get_ref())));
        }
        out.push(Coordinate {
            name: c.name.get_ref().clone(),
            role,
            speed: c.speed.get_ref().clone(),
            meaning: c.meaning.clone(),
        });
    }
    if let Some((name, (at, _))) = speed_kind.iter().find(|(name, _)| !claimed.contains(**name)) {
        return Err(ctx.error(at, format!("speed `{name}` is not the rate of any coordinate")));
    }
    Ok(out)
}

fn frames(ctx: &Context, file: &File, coordinates: &[Coordinate]) -> Result<Vec<Frame>, SpecError> {
    let ground = file.ground.frame.get_ref();
    unique(ctx, std::iter::once((&file.ground.frame, "frame")).chain(file.frames.iter().map(|f| (&f.name, "frame"))))?;
    let declared: HashMap<&str, &format::Frame> = file.frames.iter().map(|f| (f.name.get_ref().as_str(), f)).collect();
    for f in &file.frames {
        if f.parent.get_ref() != ground && !declared.contains_key(f.parent.get_ref().as_str()) {
            return Err(ctx.error(
                &f.parent,
                format!("frame `{}`: unknown parent frame `{}`", f.name.get_ref(), f.parent.get_ref()),
            ));
        }
    }
    let mut out = vec![Frame { name: ground.clone(), parent: None, axis: Axis::Z, angle: None }];
    // Repeatedly place frames whose parent is placed; whatever is left is on a cycle.
    let mut pending: Vec<&format::Frame> = file.frames.iter().collect();
    while !pending.is_empty() {
        let before = pending.len();
        let mut rest = Vec::new();
        for f in pending {
            match out.iter().position(|o| &o.name == f.parent.get_ref()) {
                Some(parent) => {
                    let what = format!("frame `{}`", f.name.get_ref());
                    out.push(Frame {
                        name: f.name.get_ref().clone(),
                        parent: Some(parent),
                        axis: axis(ctx, &f.axis, &what)?,
                        angle: Some(angle(ctx, &f.angle, coordinates, &what)?),
                    });
                }
                None => rest.push(f),
            }
        }
        if rest.len() == before {
            let names: Vec<&str> = rest.iter().map(|f| f.name.get_ref().as_str()).collect();
            return Err(ctx.error(&rest[0].name, format!("frames form a cycle of parents: {}", names.join(" → "))));
        }
        pending = rest;
    }
    // Ignorable angles may only rotate frames directly below the ground (the heading chain).
    for f in out.iter().skip(1) {
        if let Some(Angle { source: AngleSource::Coordinate(c), .. }) = &f.angle {
            let role = coordinates.iter().find(|k| &k.name == c).map(|k| k.role);
            if role == Some(Role::Ignorable) && !chain_is_ignorable(&out, f.parent, coordinates) {
                let at = &file.frames.iter().find(|d| d.name.get_ref() == &f.name).expect("declared").angle;
                return Err(ctx.error(at, format!("frame `{}`: ignorable coordinate `{c}` may only rotate frames whose ancestors are all rotated by ignorable coordinates (the heading chain); wheel angles belong to [[wheels]]", f.name)));
            }
        }
    }
    Ok(out)
}

/// Whether `frame` and all its ancestors are the ground or rotated by ignorable coordinates.
fn chain_is_ignorable(frames: &[Frame], mut frame: Option<usize>, coordinates: &[Coordinate]) -> bool {
    while let Some(f) = frame {
        if let Some(a) = &frames[f].angle {
            match &a.source {
                AngleSource::Coordinate(c) if coordinates.iter().any(|k| &k.name == c && k.role == Role::Ignorable) => {
                }
                _ => return false,
            }
        }
        frame = frames[f].parent;
    }
    true
}

fn angle(ctx: &Context, s: &Spanned<String>, coordinates: &[Coordinate], what: &str) -> Result<Angle, SpecError> {
    let text = s.get_ref().trim();
    let (negated, name) = match text.strip_prefix('-') {
        Some(rest) => (true, rest.trim()),
        None => (false, text),
    };
    if coordinates.iter().any(|c| c.name == name) {
        return Ok(Angle { source: AngleSource::Coordinate(name.to_string()), negated });
    }
    if ctx.parameters.contains(name) {
        ctx.used_parameters.borrow_mut().insert(name.to_string());
        return Ok(Angle { source: AngleSource::Parameter(name.to_string()), negated });
    }
    Err(ctx.error(s, format!("{what}: angle `{text}` must be a coordinate or a parameter, optionally negated")))
}

fn points(ctx: &Context, file: &File, root: &format::Wheel, frame_index: &Resolve) -> Result<Vec<Point>, SpecError> {
    let zero = || Expr { text: "0".into(), names: vec![] };
    let mut out = vec![Point {
        name: root.centre.get_ref().clone(),
        from: None,
        frame: frame_index(&root.carrier, "root wheel")?,
        offset: [zero(), zero(), zero()],
    }];
    for p in &file.points {
        if p.name.get_ref() == root.centre.get_ref() {
            return Err(ctx.error(&p.name, format!("point `{}` is the root wheel's centre, where the velocity chain starts: it cannot be placed from another point", p.name.get_ref())));
        }
    }
    unique(ctx, std::iter::once((&root.centre, "point")).chain(file.points.iter().map(|p| (&p.name, "point"))))?;
    let mut pending: Vec<&format::Point> = file.points.iter().collect();
    while !pending.is_empty() {
        let before = pending.len();
        let mut rest = Vec::new();
        for p in pending {
            match out.iter().position(|o| &o.name == p.from.get_ref()) {
                Some(from) => {
                    let what = format!("point `{}`", p.name.get_ref());
                    let [x, y, z] = p.offset.get_ref();
                    out.push(Point {
                        name: p.name.get_ref().clone(),
                        from: Some(from),
                        frame: frame_index(&p.frame, &what)?,
                        offset: [
                            ctx.expr(&p.offset, x, &[], &what)?,
                            ctx.expr(&p.offset, y, &[], &what)?,
                            ctx.expr(&p.offset, z, &[], &what)?,
                        ],
                    });
                }
                None => rest.push(p),
            }
        }
        if rest.len() == before {
            let p = rest[0];
            let known = file.points.iter().any(|q| q.name.get_ref() == p.from.get_ref());
            let message = if known {
                format!("point `{}`: points placed from each other form a cycle", p.name.get_ref())
            } else {
                format!(
                    "point `{}`: unknown point `{}` (points chain from the root wheel's centre `{}`)",
                    p.name.get_ref(),
                    p.from.get_ref(),
                    root.centre.get_ref()
                )
            };
            return Err(ctx.error(&p.from, message));
        }
        pending = rest;
    }
    Ok(out)
}

fn inertia(ctx: &Context, spec: &Spanned<BTreeMap<String, String>>) -> Result<[[Option<String>; 3]; 3], SpecError> {
    let mut tensor: [[Option<String>; 3]; 3] = Default::default();
    for (key, value) in spec.get_ref() {
        let (i, j) = match key.as_str() {
            "xx" => (0, 0),
            "yy" => (1, 1),
            "zz" => (2, 2),
            "xy" => (0, 1),
            "xz" => (0, 2),
            "yz" => (1, 2),
            other => {
                return Err(ctx.error(spec, format!("inertia key `{other}` must be one of xx, yy, zz, xy, xz, yz")));
            }
        };
        let name = ctx.parameter(&Spanned::new(spec.span(), value.clone()), "inertia entry")?;
        tensor[i][j] = Some(name.clone());
        tensor[j][i] = Some(name);
    }
    for (key, (i, j)) in [("xx", (0, 0)), ("yy", (1, 1)), ("zz", (2, 2))] {
        if tensor[i][j].is_none() {
            return Err(ctx.error(spec, format!("inertia needs the moment `{key}`")));
        }
    }
    Ok(tensor)
}

fn linearisation(
    ctx: &Context,
    file: &File,
    coordinates: &[Coordinate],
    coordinate_index: &Resolve,
) -> Result<Linearisation, SpecError> {
    let lin = &file.linearisation;
    let mut q = Vec::new();
    for c in &lin.coordinates {
        let i = coordinate_index(c, "linearisation")?;
        let speed = &coordinates[i].speed;
        if coordinates[i].role == Role::Dependent || !file.speeds.independent.iter().any(|s| s.get_ref() == speed) {
            return Err(ctx.error(
                c,
                format!(
                    "linearisation: `{}` must be an independent or ignorable coordinate with an independent speed",
                    c.get_ref()
                ),
            ));
        }
        if q.contains(&i) {
            return Err(ctx.error(c, format!("linearisation: `{}` is listed twice", c.get_ref())));
        }
        q.push(i);
    }
    let forward_speed = lin.forward_speed.get_ref().clone();
    if ctx.parameters.contains(&forward_speed) {
        return Err(ctx.error(&lin.forward_speed, format!("forward speed `{forward_speed}` clashes with a parameter")));
    }
    let mut equilibrium_speeds = Vec::new();
    for (speed, value) in lin.equilibrium_speeds.get_ref() {
        if !file.speeds.independent.iter().any(|s| s.get_ref() == speed) {
            return Err(
                ctx.error(&lin.equilibrium_speeds, format!("equilibrium speed `{speed}` is not an independent speed"))
            );
        }
        let expr = ctx.expr(
            &lin.equilibrium_speeds,
            value,
            &[forward_speed.as_str()],
            &format!("equilibrium speed `{speed}`"),
        )?;
        equilibrium_speeds.push((speed.clone(), expr));
    }
    if !equilibrium_speeds.iter().any(|(_, e)| e.names.contains(&forward_speed)) {
        return Err(ctx.error(
            &lin.equilibrium_speeds,
            format!("no equilibrium speed depends on the forward speed `{forward_speed}`"),
        ));
    }
    Ok(Linearisation { coordinates: q, forward_speed, equilibrium_speeds })
}
