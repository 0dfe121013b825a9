//! Moore's method (Moore 2012, as BicycleParameters' `calculate_benchmark_from_measured`
//! implements it): the benchmark parameters from the raw measurements, on any [`Real`] —
//! plain values for Monte Carlo samples, [`FirstOrder`](super::first_order::FirstOrder)
//! for their first-order uncertainties.
//!
//! Wheel radii from the rolled distance; the wheelbase, steer axis tilt and fork offset from
//! the head tube (wheelbase, head tube angle, fork offset) or from the table-height
//! measurements; the mass centres of frame and fork as the mean of the pairwise
//! intersections of the lines they hang on; moments about the pendulum axes from compound
//! and torsional periods, the torsional stiffness from the calibration rod; the in-plane
//! inertias by least squares over the orientations.

use std::f64::consts::PI;
use std::fmt;
use std::marker::PhantomData;
use std::ops::Range;

use super::first_order::Real;
use super::reader::{KeyName, Readings};
use crate::params::{BENCHMARK_PARAMETERS, ParamError};

/// How the frame's fundamental geometry was measured.
#[derive(Debug, Clone, Copy, PartialEq)]
enum GeometryStyle {
    /// Wheelbase `w`, head tube angle `gamma` (deg) and fork offset `f`.
    HeadTube,
    /// The perpendicular distances from the table of `h1`–`h5`, `d1`–`d4` and `d`.
    TableHeights,
}

/// One hanging orientation of a part: the keys of its angle, distance and period.
#[derive(Debug, Clone)]
struct Orientation {
    alpha: KeyName,
    distance: KeyName,
    period: KeyName,
}

/// A part hung as a pendulum: `B` (rear frame), `H` (fork and handlebar), or, for a split
/// fork, `S` (fork) and `G` (handlebar).
#[derive(Debug, Clone)]
struct Part {
    letter: char,
    /// The keys of its mass and compound pendulum period.
    mass: KeyName,
    compound_period: KeyName,
    orientations: Vec<Orientation>,
}

/// What a file measured, checked once when it is read.
#[derive(Debug, Clone)]
pub(super) struct Plan {
    geometry: GeometryStyle,
    split_fork: bool,
    flywheel: bool,
    clamp: bool,
    parts: Vec<Part>,
    /// By input: its rank among the inputs the method reads, whose derivatives an estimate
    /// carries; `None` for readings it does not use (their derivatives are exact zeros).
    pub ranks: Vec<Option<usize>>,
}

/// The benchmark parameters (in [`BENCHMARK_PARAMETERS`] order) and the quantities of parts
/// that are not bodies of the Whipple model.
pub(super) struct Derived<R> {
    pub benchmark: Vec<R>,
    pub extra: Vec<(&'static str, R)>,
}

const PART_NAMES: [(char, &str); 4] =
    [('B', "the rear frame"), ('H', "the fork and handlebar"), ('S', "the fork"), ('G', "the handlebar")];

fn part_name(letter: char) -> &'static str {
    PART_NAMES.iter().find(|(l, _)| *l == letter).map_or("the part", |(_, name)| name)
}

/// Keys every file needs, with what they are.
const ALWAYS: [(&str, &str); 18] = [
    ("dF", "the distance the front wheel rolled (m)"),
    ("nF", "the front wheel's revolutions over dF"),
    ("dR", "the distance the rear wheel rolled (m)"),
    ("nR", "the rear wheel's revolutions over dR"),
    ("mB", "the rear frame's mass (kg)"),
    ("mF", "the front wheel's mass (kg)"),
    ("mR", "the rear wheel's mass (kg)"),
    ("g", "the acceleration of gravity (m/s^2)"),
    ("lF", "the front wheel's pendulum length, axle to pivot (m)"),
    ("lR", "the rear wheel's pendulum length, axle to pivot (m)"),
    ("TcF1", "the front wheel's compound pendulum period (s)"),
    ("TcR1", "the rear wheel's compound pendulum period (s)"),
    ("TcB1", "the rear frame's compound pendulum period (s)"),
    ("TtF1", "the front wheel's torsional pendulum period (s)"),
    ("TtR1", "the rear wheel's torsional pendulum period (s)"),
    ("mP", "the calibration rod's mass (kg)"),
    ("lP", "the calibration rod's length (m)"),
    ("dP", "the calibration rod's diameter (m)"),
];
const ROD_PERIOD: (&str, &str) = ("TtP1", "the calibration rod's torsional period (s)");
const HEAD_TUBE: [(&str, &str); 3] =
    [("w", "the wheelbase (m)"), ("gamma", "the head tube angle (deg)"), ("f", "the fork offset (m)")];
const TABLE_HEIGHTS: [(&str, &str); 10] = [
    ("h1", "the height of the top of the rear axle above the table (m)"),
    ("h2", "the height of the bottom of the head tube gauge above the rear axle (m)"),
    ("h3", "the height of the rear axle gauge (m)"),
    ("h4", "the height of the front axle gauge (m)"),
    ("h5", "the height of the fork gauge (m)"),
    ("d1", "the diameter of the head tube gauge (m)"),
    ("d2", "the diameter of the rear axle (m)"),
    ("d3", "the diameter of the front axle (m)"),
    ("d4", "the diameter of the fork gauge (m)"),
    ("d", "the outer distance between the axles (m)"),
];
const WHOLE_FORK: [(&str, &str); 2] =
    [("mH", "the fork and handlebar's mass (kg)"), ("TcH1", "the fork and handlebar's compound period (s)")];
const SPLIT_FORK: [(&str, &str); 9] = [
    ("mS", "the fork's mass (kg)"),
    ("mG", "the handlebar's mass (kg)"),
    ("TcS1", "the fork's compound pendulum period (s)"),
    ("TcG1", "the handlebar's compound pendulum period (s)"),
    ("h6", "the height of the top of the front axle above the table (m)"),
    ("h7", "the height of the top of the handlebar reference circle (m)"),
    ("d5", "the diameter of the front axle (m)"),
    ("d6", "the diameter of the handlebar reference circle (m)"),
    ("l", "the outer distance from the front axle to the handlebar reference circle (m)"),
];
const FLYWHEEL: [(&str, &str); 2] = [
    ("TcD1", "the compound period of the front wheel with its flywheel (s)"),
    ("TtD1", "the torsional period of the front wheel with its flywheel (s)"),
];
const CLAMP: [(&str, &str); 2] =
    [("xcl", "the lateral force clamp's x position (m)"), ("zcl", "the lateral force clamp's z position (m)")];

/// The least number of orientations that determines a part's in-plane inertia.
const LEAST_ORIENTATIONS: usize = 3;

fn measurement_error(readings: &Readings, line: Option<usize>, message: String) -> ParamError {
    ParamError::Measurements { source: readings.source.clone(), line, message }
}

impl Plan {
    pub fn new(readings: &Readings) -> Result<Self, ParamError> {
        if !readings.keys.keys().any(|key| key.as_bytes().starts_with(b"Tc") || key.as_bytes().starts_with(b"Tt")) {
            return Err(measurement_error(
                readings,
                None,
                "no pendulum periods (keys TcXn and TtXn, e.g. `TcB1 = 1.7173+/-0.00001`): give the periods \
                 of the compound and torsional pendulum oscillations in the file; fitting them to raw \
                 oscillation recordings is out of scope"
                    .to_string(),
            ));
        }
        let parts = orientations(readings)?;
        let split_fork = parts.iter().any(|(letter, _)| matches!(letter, 'S' | 'G'))
            || readings.key("mS").is_some()
            || readings.key("mG").is_some();
        let letters: &[char] = if split_fork { &['B', 'S', 'G'] } else { &['B', 'H'] };
        for (letter, orientations) in &parts {
            if !letters.contains(letter) {
                let (line, key) = &orientations[0];
                let expected = if split_fork {
                    "the fork is measured split (mS, mG): the parts are B, S (fork) and G (handlebar)"
                } else {
                    "the parts are B (rear frame) and H (fork and handlebar), or B, S and G for a split fork"
                };
                return Err(measurement_error(
                    readings,
                    Some(*line),
                    format!("`{key}`: no part `{letter}`; {expected}"),
                ));
            }
        }
        let mut required: Vec<(&str, &str)> = ALWAYS.to_vec();
        required.push(ROD_PERIOD);
        let geometry = if readings.key("w").is_some() { GeometryStyle::HeadTube } else { GeometryStyle::TableHeights };
        required.extend(if geometry == GeometryStyle::HeadTube { &HEAD_TUBE[..] } else { &TABLE_HEIGHTS[..] });
        required.extend(if split_fork { &SPLIT_FORK[..] } else { &WHOLE_FORK[..] });
        let flywheel = readings.key("mD").is_some();
        if flywheel {
            required.extend(FLYWHEEL);
        }
        let clamp = CLAMP.iter().any(|(key, _)| readings.key(*key).is_some());
        if clamp {
            required.extend(CLAMP);
        }
        if let Some((key, what)) = required.iter().find(|(key, _)| readings.key(*key).is_none()) {
            return Err(measurement_error(readings, None, format!("missing `{key}`, {what}")));
        }
        let mut planned = Vec::new();
        for &letter in letters {
            let hung = parts.iter().find(|(hung, _)| *hung == letter).map_or(&[][..], |(_, keys)| keys);
            if hung.len() < LEAST_ORIENTATIONS {
                let keys: Vec<&str> = hung.iter().map(|(_, key)| key.as_str()).collect();
                return Err(measurement_error(
                    readings,
                    hung.first().map(|(line, _)| *line),
                    format!(
                        "{} (part {letter}) hangs in {} orientation(s) ({}); its mass centre and in-plane inertia \
                         need at least {LEAST_ORIENTATIONS}, each an `alpha{letter}n` angle (deg) with its \
                         `a{letter}n` distance (m) and `Tt{letter}n` period (s)",
                        part_name(letter),
                        hung.len(),
                        if keys.is_empty() { "none".to_string() } else { keys.join(", ") }
                    ),
                ));
            }
            let mut buffer = [0; 4];
            let letter_text: &str = letter.encode_utf8(&mut buffer);
            let mut part = Part {
                letter,
                mass: KeyName::joined(&["m", letter_text]),
                compound_period: KeyName::joined(&["Tc", letter_text, "1"]),
                orientations: Vec::with_capacity(hung.len()),
            };
            for (line, alpha) in hung {
                let suffix = &alpha["alpha".len()..];
                let orientation = Orientation {
                    alpha: alpha.clone(),
                    distance: KeyName::joined(&["a", suffix]),
                    period: KeyName::joined(&["Tt", suffix]),
                };
                for (key, what) in [
                    (
                        &orientation.distance,
                        "the distance from the pendulum axis to the wheel centre in that orientation (m)",
                    ),
                    (&orientation.period, "the torsional pendulum period in that orientation (s)"),
                ] {
                    if readings.key(key).is_none() {
                        return Err(measurement_error(
                            readings,
                            Some(*line),
                            format!("`{alpha}` is given but not `{key}`, {what}"),
                        ));
                    }
                }
                part.orientations.push(orientation);
            }
            planned.push(part);
        }
        let orientation_keys = planned.iter().flat_map(|part| &part.orientations).flat_map(|orientation| {
            [orientation.alpha.as_str(), orientation.distance.as_str(), orientation.period.as_str()]
        });
        let flywheel_mass = flywheel.then_some("mD");
        let mut ranks = vec![None; readings.values.len()];
        for key in required.iter().map(|(key, _)| *key).chain(orientation_keys).chain(flywheel_mass) {
            let entry = readings.key(key).expect("a required key");
            ranks[entry.first..entry.first + entry.count].fill(Some(0));
        }
        for (read, rank) in ranks.iter_mut().flatten().enumerate() {
            *rank = read;
        }
        Ok(Self { geometry, split_fork, flywheel, clamp, parts: planned, ranks })
    }
}

/// The orientation angles of a part: their lines and keys.
type HungKeys = Vec<(usize, KeyName)>;

/// The `alphaXn` keys by part letter (in letter order), each part's in the order of n, with
/// their lines.
fn orientations(readings: &Readings) -> Result<Vec<(char, HungKeys)>, ParamError> {
    let mut angles: Vec<(char, u32, usize, &KeyName)> = Vec::new();
    for (key, entry) in readings.keys.iter().filter(|(key, _)| key.as_bytes().starts_with(b"alpha")) {
        let rest = &key["alpha".len()..];
        let mut chars = rest.chars();
        let letter = chars.next().filter(char::is_ascii_uppercase);
        let number = chars.as_str().parse::<u32>().ok();
        let (Some(letter), Some(number)) = (letter, number) else {
            return Err(measurement_error(
                readings,
                Some(entry.line),
                format!("`{key}`: an orientation angle is named `alpha` + part letter + number, e.g. `alphaB1`"),
            ));
        };
        angles.push((letter, number, entry.line, key));
    }
    angles.sort_unstable_by_key(|&(letter, number, ..)| (letter, number));
    let mut parts: Vec<(char, HungKeys)> = Vec::new();
    for (letter, _, line, key) in angles {
        match parts.last_mut() {
            Some((last, keys)) if *last == letter => keys.push((line, key.clone())),
            _ => parts.push((letter, vec![(line, key.clone())])),
        }
    }
    Ok(parts)
}

/// The readings of a file as values of one arithmetic: a key's quantity is the mean of its
/// readings, each an input whose derivative is carried in a lane when its rank among the
/// inputs the plan reads is one of `lanes`.
pub(super) struct Quantities<'a, R> {
    readings: &'a Readings,
    values: &'a [f64],
    ranks: &'a [Option<usize>],
    lanes: Range<usize>,
    arithmetic: PhantomData<R>,
}

impl<'a, R: Real> Quantities<'a, R> {
    /// The readings at `values` (in file order), without derivatives.
    pub fn values(readings: &'a Readings, values: &'a [f64]) -> Self {
        Self { readings, values, ranks: &[], lanes: 0..0, arithmetic: PhantomData }
    }

    /// The readings at their measured values, with the derivatives of the inputs of `plan`'s
    /// ranks `lanes`.
    pub fn with_derivatives(readings: &'a Readings, plan: &'a Plan, lanes: Range<usize>) -> Self {
        Self { readings, values: &readings.values, ranks: &plan.ranks, lanes, arithmetic: PhantomData }
    }

    fn get(&self, key: &(impl AsRef<[u8]> + fmt::Display + ?Sized)) -> Result<R, ParamError> {
        let entry =
            self.readings.key(key).ok_or_else(|| measurement_error(self.readings, None, format!("missing `{key}`")))?;
        let input = |i: usize| {
            let lane = match self.ranks.get(i) {
                Some(Some(rank)) => self.lanes.contains(rank).then(|| rank - self.lanes.start),
                // Carrying derivatives, every input read must have a rank.
                Some(None) => return Err(self.error(format!("`{key}` is read but was not planned"))),
                None => None,
            };
            Ok(R::input(self.values[i], lane))
        };
        if entry.count == 1 {
            return input(entry.first);
        }
        let mut sum = input(entry.first)?;
        for i in entry.first + 1..entry.first + entry.count {
            sum = sum + input(i)?;
        }
        Ok(sum / entry.count as f64)
    }

    fn error(&self, message: String) -> ParamError {
        measurement_error(self.readings, None, message)
    }

    fn line_error(&self, key: &str, message: String) -> ParamError {
        measurement_error(self.readings, self.readings.key(key).map(|entry| entry.line), message)
    }
}

/// The moment of inertia about its mass centre (the axis parallel to the pivot's) of a
/// body of mass `m` whose mass centre hangs `l` below the pivot, oscillating with period `t`
/// as a compound pendulum.
fn compound_pendulum_inertia<R: Real>(m: &R, g: &R, l: &R, t: &R) -> R {
    t.squared() * m * g * l / (4.0 * PI * PI) - l.squared() * m
}

/// The moment of inertia of a body on a torsional pendulum of stiffness `k`, period `t`.
fn torsional_pendulum_inertia<R: Real>(k: &R, t: &R) -> R {
    t.squared() * k / (4.0 * PI * PI)
}

/// The line through a part's mass centre in one orientation, in benchmark axes.
struct Line<R> {
    slope: R,
    intercept: R,
    /// The angle from the bicycle's x axis to the pendulum's.
    beta: R,
}

/// The wheel radii, the steer axis tilt and the wheelbase.
struct Frame<R> {
    r_f: R,
    r_r: R,
    lam: R,
    w: R,
}

pub(super) fn derive<R: Real>(plan: &Plan, q: &Quantities<R>) -> Result<Derived<R>, ParamError> {
    let r_f = q.get("dF")? / q.get("nF")? / (2.0 * PI);
    let r_r = q.get("dR")? / q.get("nR")? / (2.0 * PI);
    let (lam, w, fork_offset) = match plan.geometry {
        GeometryStyle::HeadTube => ((-q.get("gamma")? + 90.0) * (PI / 180.0), q.get("w")?, q.get("f")?),
        GeometryStyle::TableHeights => table_geometry(q, &r_f, &r_r)?,
    };
    let trail = (r_f.clone() * lam.sin() - fork_offset) / lam.cos();
    let frame = Frame { r_f, r_r, lam, w };

    // The handlebar's reference point relative to the front wheel centre, perpendicular to
    // (l1) and along (l2) the steer axis, and in benchmark axes (u1, u2).
    let handlebar_reference = if plan.split_fork {
        let (r5, r6) = (q.get("d5")? / 2.0, q.get("d6")? / 2.0);
        let l1 = q.get("h7")? - q.get("h6")? + &r5 - &r6;
        let l0 = q.get("l")? - r5 - r6;
        let ratio = l1.clone() / &l0;
        if ratio.value().abs() > 1.0 {
            return Err(
                q.line_error("l", "the handlebar reference circle is farther above the axle than `l` reaches".into())
            );
        }
        let l2 = l0 * ratio.asin().cos();
        let u1 = l2 * frame.lam.sin() - frame.lam.cos() * &l1;
        let u2 = u1.clone() / frame.lam.tan() + l1 / frame.lam.sin();
        Some((u1, u2))
    } else {
        None
    };

    let g = q.get("g")?;
    // By part, in the plan's order.
    let mut centres: Vec<(R, R)> = Vec::with_capacity(plan.parts.len());
    let mut part_lines: Vec<Vec<Line<R>>> = Vec::with_capacity(plan.parts.len());
    for part in &plan.parts {
        let lines = pendulum_lines(q, part, &frame, handlebar_reference.as_ref())?;
        centres.push(mass_centre(q, part, &lines)?);
        part_lines.push(lines);
    }
    let index = |letter: char| plan.parts.iter().position(|part| part.letter == letter).expect("a planned part");
    let centre = |letter: char| centres[index(letter)].clone();

    // The torsional stiffness from the calibration rod, a solid cylinder about a diameter.
    let (m_p, l_p, radius_p) = (q.get("mP")?, q.get("lP")?, q.get("dP")? / 2.0);
    let rod_inertia = m_p / 12.0 * (radius_p.squared() * 3.0 + l_p.squared());
    let stiffness = rod_inertia * (4.0 * PI * PI) / q.get("TtP1")?.squared();

    let (m_f, m_r, m_b) = (q.get("mF")?, q.get("mR")?, q.get("mB")?);
    let i_fyy = compound_pendulum_inertia(&m_f, &g, &q.get("lF")?, &q.get("TcF1")?);
    let i_ryy = compound_pendulum_inertia(&m_r, &g, &q.get("lR")?, &q.get("TcR1")?);
    let i_fxx = torsional_pendulum_inertia(&stiffness, &q.get("TtF1")?);
    let i_rxx = torsional_pendulum_inertia(&stiffness, &q.get("TtR1")?);

    let mut inertias: Vec<[R; 4]> = Vec::with_capacity(plan.parts.len()); // xx, yy, zz, xz, by part
    for (part, lines) in plan.parts.iter().zip(&part_lines) {
        let (x, z) = centre(part.letter);
        // The pivot, on the wheel axle (or, for the handlebar, its reference point), to the
        // mass centre.
        let (dx, dz) = match (part.letter, &handlebar_reference) {
            ('B', _) => (x, z + &frame.r_r),
            ('G', Some((u1, u2))) => (x - &frame.w + u1, z + &frame.r_f + u2),
            _ => (x - &frame.w, z + &frame.r_f),
        };
        let pivot_distance = (dx.squared() + dz.squared()).sqrt();
        let i_yy = compound_pendulum_inertia(&q.get(&part.mass)?, &g, &pivot_distance, &q.get(&part.compound_period)?);
        let moments: Vec<R> = part
            .orientations
            .iter()
            .map(|orientation| Ok(torsional_pendulum_inertia(&stiffness, &q.get(&orientation.period)?)))
            .collect::<Result<_, ParamError>>()?;
        let [i_xx, i_xz, i_zz] = in_plane_inertia(q, part, &moments, lines)?;
        inertias.push([i_xx, i_yy, i_zz, i_xz]);
    }

    let mut extra: Vec<(&'static str, R)> = Vec::new();
    let (m_h, (x_h, z_h), i_h) = if plan.split_fork {
        let (m_s, m_g) = (q.get("mS")?, q.get("mG")?);
        let ((x_s, z_s), (x_g, z_g)) = (centre('S'), centre('G'));
        let m_h = m_s.clone() + &m_g;
        let x_h = (m_s.clone() * &x_s + m_g.clone() * &x_g) / &m_h;
        let z_h = (m_s.clone() * &z_s + m_g.clone() * &z_g) / &m_h;
        let shifted = |letter: char, m: &R, x: &R, z: &R| {
            let [xx, yy, zz, xz] = inertias[index(letter)].clone();
            let (dx, dz) = (x.clone() - &x_h, z.clone() - &z_h);
            [xx + dz.squared() * m, yy + (dx.squared() + dz.squared()) * m, zz + dx.squared() * m, xz - dx * &dz * m]
        };
        let [sxx, syy, szz, sxz] = shifted('S', &m_s, &x_s, &z_s);
        let [gxx, gyy, gzz, gxz] = shifted('G', &m_g, &x_g, &z_g);
        let i_h = [sxx + gxx, syy + gyy, szz + gzz, sxz + gxz];
        for (letter, m, x, z) in [('S', m_s, x_s, z_s), ('G', m_g, x_g, z_g)] {
            let [xx, yy, zz, xz] = inertias[index(letter)].clone();
            let names: [&'static str; 7] = if letter == 'S' {
                ["mS", "xS", "zS", "ISxx", "ISyy", "ISzz", "ISxz"]
            } else {
                ["mG", "xG", "zG", "IGxx", "IGyy", "IGzz", "IGxz"]
            };
            extra.extend(names.into_iter().zip([m, x, z, xx, yy, zz, xz]));
        }
        (m_h, (x_h, z_h), i_h)
    } else {
        (q.get("mH")?, centre('H'), inertias[index('H')].clone())
    };
    if plan.flywheel {
        // The flywheel was measured inside the front wheel: the wheel's share is removed.
        let m_d = q.get("mD")?;
        let with_wheel_yy = compound_pendulum_inertia(&m_d, &g, &q.get("lF")?, &q.get("TcD1")?);
        let with_wheel_xx = torsional_pendulum_inertia(&stiffness, &q.get("TtD1")?);
        extra.push(("mD", m_d - &m_f));
        extra.push(("IDxx", with_wheel_xx - &i_fxx));
        extra.push(("IDyy", with_wheel_yy - &i_fyy));
    }
    if plan.clamp {
        extra.push(("xcl", q.get("xcl")?));
        extra.push(("zcl", q.get("zcl")?));
    }

    let (x_b, z_b) = centre('B');
    let [i_bxx, i_byy, i_bzz, i_bxz] = inertias[index('B')].clone();
    let [i_hxx, i_hyy, i_hzz, i_hxz] = i_h;
    let Frame { r_f, r_r, lam, w } = frame;
    let benchmark = vec![
        w, trail, lam, r_r, r_f, m_r, i_rxx, i_ryy, x_b, z_b, m_b, i_bxx, i_byy, i_bzz, i_bxz, x_h, z_h, m_h, i_hxx,
        i_hyy, i_hzz, i_hxz, m_f, i_fxx, i_fyy, g,
    ];
    debug_assert_eq!(benchmark.len(), BENCHMARK_PARAMETERS.len());
    let names = BENCHMARK_PARAMETERS.iter().copied().zip(&benchmark).chain(extra.iter().map(|(name, x)| (*name, x)));
    for (name, value) in names {
        if !value.value().is_finite() {
            return Err(
                q.error(format!("the measurements give {name} = {}: they do not describe a bicycle", value.value()))
            );
        }
    }
    Ok(Derived { benchmark, extra })
}

/// The steer axis tilt, wheelbase and fork offset from the table-height measurements: the
/// perpendicular distances a (rear wheel to steer axis), b (front wheel, the fork offset)
/// and c (along the steer axis), and λ solving sin λ = (rF − rR + c cos λ) / (a + b).
///
/// λ is solved on the values by Newton's method and carried to the derivatives by the
/// implicit-function theorem, dλ = −∂F/∂p dp / (∂F/∂λ): a function of the measurements, not
/// an independent quantity.
fn table_geometry<R: Real>(q: &Quantities<R>, r_f: &R, r_r: &R) -> Result<(R, R, R), ParamError> {
    let [h1, h2, h3, h4, h5] = ["h1", "h2", "h3", "h4", "h5"].map(|key| q.get(key));
    let [d1, d2, d3, d4, d] = ["d1", "d2", "d3", "d4", "d"].map(|key| q.get(key));
    let (d2, d3) = (d2?, d3?);
    let a = h1? + h2? - h3? + (d1? - &d2) * 0.5;
    let b = h4? - h5? + (d4? - &d3) * 0.5;
    let span = (d? + (d2 + d3) * 0.5).squared() - (a.clone() - &b).squared();
    if span.value() <= 0.0 {
        return Err(q.line_error(
            "d",
            "the axles are closer than the offsets from the steer axis allow (d too small for a − b)".into(),
        ));
    }
    let c = span.sqrt();
    let sum = a.clone() + &b;
    let residual = |lam: f64| sum.value() * lam.sin() - (r_f.value() - r_r.value() + c.value() * lam.cos());
    let slope = |lam: f64| sum.value() * lam.cos() + c.value() * lam.sin();
    let mut lam = (c.value() / sum.value()).atan();
    let mut converged = false;
    for _ in 0..50 {
        let step = residual(lam) / slope(lam);
        lam -= step;
        if step.abs() <= 1e-15 * lam.abs().max(1.0) {
            converged = true;
            break;
        }
    }
    if !converged || !lam.is_finite() || residual(lam).abs() > 1e-12 * (sum.value().abs() + c.value().abs()) {
        return Err(q.line_error("h1", "the table-height measurements give no steer axis tilt".into()));
    }
    let at_lam = sum.clone() * lam.sin() - (r_f.clone() - r_r + c.clone() * lam.cos());
    let lam = (at_lam.clone() - at_lam.value()) * (-1.0 / slope(lam)) + lam;
    let w = sum * lam.cos() + c * lam.sin();
    Ok((lam, w, b))
}

/// The line through a part's mass centre in each of its orientations.
fn pendulum_lines<R: Real>(
    q: &Quantities<R>,
    part: &Part,
    frame: &Frame<R>,
    handlebar_reference: Option<&(R, R)>,
) -> Result<Vec<Line<R>>, ParamError> {
    let mut lines = Vec::with_capacity(part.orientations.len());
    for orientation in &part.orientations {
        let beta = frame.lam.clone() - q.get(&orientation.alpha)? * (PI / 180.0);
        let offset = -(q.get(&orientation.distance)? / beta.cos());
        let intercept = match (part.letter, handlebar_reference) {
            ('B', _) => offset - &frame.r_r,
            ('G', Some((u1, u2))) => offset - (frame.r_f.clone() + u2) + (frame.w.clone() - u1) * beta.tan(),
            _ => offset - &frame.r_f + frame.w.clone() * beta.tan(),
        };
        lines.push(Line { slope: -beta.tan(), intercept, beta });
    }
    Ok(lines)
}

/// The mean of the pairwise intersections of a part's lines.
fn mass_centre<R: Real>(q: &Quantities<R>, part: &Part, lines: &[Line<R>]) -> Result<(R, R), ParamError> {
    let n = lines.len();
    let (mut x_sum, mut z_sum) = (R::constant(0.0), R::constant(0.0));
    for i in 0..n {
        for j in i + 1..n {
            let (m_i, m_j) = (&lines[i].slope, &lines[j].slope);
            let spread = m_j.clone() - m_i;
            if spread.value().abs() <= 1e-9 * (1.0 + m_i.value().abs().max(m_j.value().abs())) {
                let (first, second) = (&part.orientations[i].alpha, &part.orientations[j].alpha);
                return Err(q.line_error(
                    second,
                    format!(
                        "`{first}` and `{second}` hang {} along parallel lines, which do not locate its mass centre",
                        part_name(part.letter)
                    ),
                ));
            }
            let x = (lines[i].intercept.clone() - &lines[j].intercept) / spread;
            z_sum = z_sum + &lines[i].intercept + m_i.clone() * &x;
            x_sum = x_sum + x;
        }
    }
    let pairs = (n * (n - 1) / 2) as f64;
    Ok((x_sum / pairs, z_sum / pairs))
}

/// Ixx, Ixz, Izz of a part from its moments J about the pendulum axes at angles β, by least
/// squares on J = Ixx cos²β − 2 Ixz sin β cos β + Izz sin²β (exact for three orientations).
///
/// The normal equations AᵀA x = AᵀJ are solved on the values; the derivatives follow from
/// the implicit-function theorem on F(x) = Aᵀ(A x − J) = 0, dx = −(AᵀA)⁻¹ dF, with dF the
/// gradient of F evaluated at the solution (a third of the operations of solving in `R`).
fn in_plane_inertia<R: Real>(
    q: &Quantities<R>,
    part: &Part,
    moments: &[R],
    lines: &[Line<R>],
) -> Result<[R; 3], ParamError> {
    let rows: Vec<[R; 3]> = lines
        .iter()
        .map(|line| {
            let (s, c) = (line.beta.sin(), line.beta.cos());
            [c.squared(), s.clone() * &c * -2.0, s.squared()]
        })
        .collect();
    let mut normal = [[0.0; 3]; 3];
    let mut projected = [0.0; 3];
    for (row, moment) in rows.iter().zip(moments) {
        for i in 0..3 {
            projected[i] += row[i].value() * moment.value();
            for j in 0..3 {
                normal[i][j] += row[i].value() * row[j].value();
            }
        }
    }
    let Some(inverse) = inverse(&normal) else {
        let keys: Vec<&str> = part.orientations.iter().map(|o| o.alpha.as_str()).collect();
        return Err(q.line_error(
            keys[0],
            format!(
                "the orientations of {} ({}) do not determine its in-plane inertia: hang it at more distinct angles",
                part_name(part.letter),
                keys.join(", ")
            ),
        ));
    };
    let solution: [f64; 3] = std::array::from_fn(|i| (0..3).map(|j| inverse[i][j] * projected[j]).sum());
    let mut residual: [R; 3] = std::array::from_fn(|_| R::constant(0.0));
    for (row, moment) in rows.iter().zip(moments) {
        let misfit =
            row[0].clone() * solution[0] + row[1].clone() * solution[1] + row[2].clone() * solution[2] - moment;
        for (sum, entry) in residual.iter_mut().zip(row) {
            *sum = std::mem::replace(sum, R::constant(0.0)) + entry.clone() * &misfit;
        }
    }
    let change: Vec<R> = residual
        .into_iter()
        .map(|sum| {
            let value = sum.value();
            sum - value
        })
        .collect();
    Ok(std::array::from_fn(|i| (0..3).fold(R::constant(solution[i]), |x, j| x - change[j].clone() * inverse[i][j])))
}

/// The inverse of a symmetric positive semi-definite 3×3 matrix, unless it is singular to
/// working precision.
fn inverse(m: &[[f64; 3]; 3]) -> Option<[[f64; 3]; 3]> {
    let cofactor = |i: usize, j: usize| {
        let (r0, r1) = ((i + 1) % 3, (i + 2) % 3);
        let (c0, c1) = ((j + 1) % 3, (j + 2) % 3);
        m[r0][c0] * m[r1][c1] - m[r0][c1] * m[r1][c0]
    };
    let det = m[0][0] * cofactor(0, 0) + m[0][1] * cofactor(0, 1) + m[0][2] * cofactor(0, 2);
    let scale = m.iter().flatten().fold(0.0_f64, |largest, x| largest.max(x.abs()));
    if !det.is_finite() || det.abs() <= 1e-12 * scale.powi(3) {
        return None;
    }
    // The adjugate's (i, j) entry is the cofactor of (j, i).
    Some(std::array::from_fn(|i| std::array::from_fn(|j| cofactor(j, i) / det)))
}
