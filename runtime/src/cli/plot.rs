//! SVG plots: the eigenvalues against speed (Meijaard et al. 2007, Fig. 3), the mode shapes
//! against speed, and the critical speeds of a parametric study (Moore & Hubbard 2008,
//! Figs. 6–9).
//!
//! Text is written as SVG `<text>` elements in a generic sans-serif family, so drawing needs
//! no fonts; label widths are estimated from their length.

use std::ops::Range;
use std::path::Path;

use bikedyn::analysis::{Mode, ModeName, ModeShape, Stability};
use bikedyn::simulation::Trajectory;
use bikedyn::study::{Study, StudyPoint};
use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// Size of every plot with one chart (px).
const SIZE: (u32, u32) = (960, 620);
/// Size of the mode shape plot, two charts one above the other (px).
const TWO_CHART_SIZE: (u32, u32) = (960, 1000);
/// Height of a legend drawn as a row above charts (px).
const LEGEND_ROW: u32 = 36;
/// Estimated width of a character of a 15 px label (px).
const LABEL_CHAR_WIDTH: f64 = 7.5;
const FONT: &str = "sans-serif";

const WEAVE: RGBColor = RGBColor(31, 119, 180);
const CAPSIZE: RGBColor = RGBColor(214, 39, 40);
const CASTER: RGBColor = RGBColor(148, 103, 189);
const OTHER_MODE: RGBColor = RGBColor(127, 127, 127);
/// The self-stable speeds, shaded.
const STABLE: RGBColor = RGBColor(44, 160, 44);
const NOMINAL: RGBColor = RGBColor(90, 90, 90);

/// Draws the eigenvalues against speed: real parts solid and imaginary parts (the positive
/// one of each pair) dashed, one colour per mode, the self-stable intervals shaded and the
/// weave and capsize speeds marked. `modes[i]` are the modes at `speeds[i]` (m/s,
/// increasing). Real parts far below the others (the caster at speed) leave the plot at
/// the bottom, as in the paper's figure.
pub fn eigenvalues(
    path: &Path,
    title: &str,
    speeds: &[f64],
    modes: &[Vec<Mode>],
    stability: &Stability,
) -> Result<(), String> {
    let (Some(&first), Some(&last)) = (speeds.first(), speeds.last()) else {
        return Err("nothing to plot: no speeds".to_string());
    };
    let mut real_parts = Tracks::collect(speeds, modes, |mode| {
        (mode.name, mode.eigenvalues.iter().enumerate().map(|(k, &(re, _))| (k, re)).collect())
    });
    let mut imaginary_parts = Tracks::collect(speeds, modes, |mode| {
        (mode.name, mode.eigenvalues.iter().filter(|&&(_, im)| im > 0.0).map(|&(_, im)| (0, im)).collect())
    });
    let top = real_parts.values().chain(imaginary_parts.values()).fold(0.0_f64, f64::max);
    // Symmetric about zero: crossings of the axis are what the figure is about.
    let y_range = padded(-top.max(1.0), top.max(1.0));
    // Plotters would flatten the parts beyond the axes onto them.
    real_parts.clip(&y_range);
    imaginary_parts.clip(&y_range);

    draw(path, |root| {
        let axes =
            Axes { x: first..last, y: y_range.clone(), x_desc: "forward speed v (m/s)", y_desc: "eigenvalue (1/s)" };
        let mut chart = chart(root, title, axes)?;
        for &(lower, upper) in &stability.stable_intervals {
            let (lower, upper) = (lower.max(first), upper.min(last));
            if lower < upper {
                chart.draw_series([Rectangle::new([(lower, y_range.start), (upper, y_range.end)], stable_shade())])?;
            }
        }
        chart.draw_series([PathElement::new([(first, 0.0), (last, 0.0)], BLACK.stroke_width(1))])?;

        let marks = [("weave", stability.weave_speed), ("capsize", stability.capsize_speed)];
        for (name, speed) in marks {
            let Some(speed) = speed.filter(|v| (first..=last).contains(v)) else { continue };
            vertical_line(&mut chart, speed, &y_range, BLACK.mix(0.7))?;
            label_at(&mut chart, (speed, y_range.end), format!("{name} {speed:.2} m/s"))?;
        }

        for track in &imaginary_parts.0 {
            for segment in &track.segments {
                chart.draw_series(DashedLineSeries::new(
                    segment.iter().copied(),
                    7,
                    5,
                    mode_colour(track.mode).stroke_width(2),
                ))?;
            }
        }
        let mut labelled = Vec::new();
        for track in &real_parts.0 {
            let colour = mode_colour(track.mode);
            for segment in &track.segments {
                let series = chart.draw_series(LineSeries::new(segment.iter().copied(), colour.stroke_width(2)))?;
                if !labelled.contains(&track.mode) {
                    labelled.push(track.mode);
                    series
                        .label(track.mode.to_string())
                        .legend(move |(x, y)| PathElement::new([(x, y), (x + 24, y)], colour.stroke_width(2)));
                }
            }
        }
        chart
            .draw_series(std::iter::empty::<PathElement<(f64, f64)>>())?
            .label("imaginary parts (dashed)")
            .legend(|(x, y)| DashedPathElement::new([(x, y), (x + 24, y)], 7, 5, BLACK.stroke_width(2)));
        legend(&mut chart, SeriesLabelPosition::UpperLeft)
    })
}

/// Draws the mode shapes against speed: above, the modulus and below, the phase (degrees) of
/// the amplitudes of the two coordinates `shown` (index in [`ModeShape::amplitudes`] and
/// name; the first solid, the second dashed) in the weave, capsize and caster, one colour
/// per mode. `modes[i]` are the modes at `speeds[i]` (m/s, increasing), each with the shape
/// of each of its eigenvalues; of a conjugate pair the upper one is drawn (the lower one's
/// phases are the negatives). Phases break where they jump: the largest coordinate, which
/// has phase 0, changes, a phase wraps past ±180°, or a real mode's amplitude changes sign.
pub fn mode_shapes(
    path: &Path,
    title: &str,
    speeds: &[f64],
    modes: &[Vec<(ModeName, Vec<ModeShape>)>],
    shown: [(usize, &str); 2],
) -> Result<(), String> {
    let (Some(&first), Some(&last)) = (speeds.first(), speeds.last()) else {
        return Err("nothing to plot: no speeds".to_string());
    };
    // Tracks of `value` of coordinate `index`, per mode and eigenvalue.
    let tracks = |index: usize, value: fn(&ModeShape, usize) -> Option<f64>| {
        Tracks::collect(speeds, modes, |(name, shapes)| {
            let points = match name {
                ModeName::Other { .. } => Vec::new(),
                _ => shapes
                    .iter()
                    .enumerate()
                    .filter(|(_, shape)| shape.eigenvalue.1 >= 0.0)
                    .filter_map(|(k, shape)| Some((k, value(shape, index)?)))
                    .collect(),
            };
            (*name, points)
        })
    };
    let moduli = shown.map(|(index, _)| tracks(index, ModeShape::modulus));
    let phases = shown.map(|(index, _)| {
        let mut phases = tracks(index, ModeShape::phase_degrees);
        // Continuous changes over one step of the plotted speeds stay well below this.
        phases.split_at_jumps(90.0);
        phases
    });

    // Every mode that has a curve, in the order of the first speed's modes.
    let mut names: Vec<ModeName> = Vec::new();
    for track in moduli.iter().flat_map(|tracks| &tracks.0) {
        if !names.contains(&track.mode) {
            names.push(track.mode);
        }
    }
    let [(_, solid), (_, dashed)] = shown;
    let entries: Vec<(String, ShapeStyle, bool)> = names
        .iter()
        .map(|&name| (name.to_string(), mode_colour(name).stroke_width(2), false))
        .chain([(format!("{solid} (solid)"), BLACK.stroke_width(2), false)])
        .chain([(format!("{dashed} (dashed)"), BLACK.stroke_width(2), true)])
        .collect();

    draw_sized(path, TWO_CHART_SIZE, |root| {
        let root = root.titled(title, (FONT, 22))?;
        // The legend goes in a row of its own: the curves fill both charts.
        let (legend, charts) = root.split_vertically(LEGEND_ROW);
        legend_row(&legend, &entries)?;
        let panels = charts.split_evenly((2, 1));
        let charts = [
            (&panels[0], "modulus (largest coordinate 1)", "modulus", padded(0.0, 1.0), &moduli),
            (&panels[1], "phase relative to the largest coordinate", "phase (°)", padded(-180.0, 180.0), &phases),
        ];
        for (area, caption, y_desc, y_range, coordinates) in charts {
            let axes = Axes { x: first..last, y: y_range, x_desc: "forward speed v (m/s)", y_desc };
            let mut chart = chart(area, caption, axes)?;
            for (k, tracks) in coordinates.iter().enumerate() {
                for track in &tracks.0 {
                    let style = mode_colour(track.mode).stroke_width(2);
                    for segment in &track.segments {
                        let points = segment.iter().copied();
                        if k == 0 {
                            chart.draw_series(LineSeries::new(points, style))?;
                        } else {
                            chart.draw_series(DashedLineSeries::new(points, 7, 5, style))?;
                        }
                    }
                }
            }
        }
        Ok(())
    })
}

/// Draws a legend in one row across `area`: per entry a line sample, dashed or not, and its
/// label.
fn legend_row(area: &DrawingArea<SVGBackend, Shift>, entries: &[(String, ShapeStyle, bool)]) -> DrawResult {
    let style = TextStyle::from((FONT, 15)).pos(Pos::new(HPos::Left, VPos::Center));
    let y = area.dim_in_pixel().1 as i32 / 2;
    // From the left edge of the charts' plotting areas.
    let mut x = 90;
    for (label, line, dashed) in entries {
        let ends = [(x, y), (x + 24, y)];
        if *dashed {
            area.draw(&DashedPathElement::new(ends, 7, 5, *line))?;
        } else {
            area.draw(&PathElement::new(ends, *line))?;
        }
        area.draw(&Text::new(label.clone(), (x + 32, y), style.clone()))?;
        x += 32 + (LABEL_CHAR_WIDTH * label.chars().count() as f64) as i32 + 28;
    }
    Ok(())
}

/// Draws the weave and capsize speeds against the varied quantity, the self-stable band
/// between them shaded and the baseline's value marked. Points whose design is invalid
/// leave gaps.
pub fn study(path: &Path, title: &str, study: &Study, points: &[StudyPoint], max_speed: f64) -> Result<(), String> {
    let (Some(first), Some(last)) = (points.first(), points.last()) else {
        return Err("nothing to plot: no points".to_string());
    };
    let x_range = first.value.min(last.value)..first.value.max(last.value);
    let weave: Vec<Option<(f64, f64)>> = points.iter().map(|p| p.weave_speed().map(|w| (p.value, w))).collect();
    let capsize: Vec<Option<(f64, f64)>> = points.iter().map(|p| p.capsize_speed().map(|c| (p.value, c))).collect();
    // The band runs from the weave speed to the end of the stable range: the capsize speed
    // or, where the range is open, the highest speed analysed.
    let band: Vec<Option<(f64, f64, f64)>> = points
        .iter()
        .map(|p| {
            let (lower, upper) = p.stability()?.stable_range?;
            Some((p.value, lower, upper.unwrap_or(max_speed)))
        })
        .collect();
    let top = band.iter().flatten().map(|&(_, _, upper)| upper).fold(0.0_f64, f64::max);
    let y_range = 0.0..padded(0.0, top.max(1.0)).end;
    let x_label = match study.unit() {
        "" => study.label().to_string(),
        unit => format!("{} ({unit})", study.label()),
    };

    draw(path, |root| {
        let axes = Axes { x: x_range.clone(), y: y_range.clone(), x_desc: &x_label, y_desc: "forward speed v (m/s)" };
        let mut chart = chart(root, title, axes)?;
        for segment in runs(&band) {
            let outline: Vec<(f64, f64)> = segment
                .iter()
                .map(|&(x, lower, _)| (x, lower))
                .chain(segment.iter().rev().map(|&(x, _, upper)| (x, upper)))
                .collect();
            chart.draw_series([Polygon::new(outline, stable_shade())])?;
        }
        let nominal = study.nominal_value();
        if x_range.contains(&nominal) {
            vertical_line(&mut chart, nominal, &y_range, NOMINAL)?;
            label_at(&mut chart, (nominal, y_range.end), format!("nominal {nominal} {}", study.unit()))?;
        }
        for (name, colour, curve) in [("weave speed", WEAVE, &weave), ("capsize speed", CAPSIZE, &capsize)] {
            let mut label = Some(name);
            for segment in runs(curve) {
                let line = chart.draw_series(LineSeries::new(segment.iter().copied(), colour.stroke_width(2)))?;
                if let Some(name) = label.take() {
                    line.label(name)
                        .legend(move |(x, y)| PathElement::new([(x, y), (x + 24, y)], colour.stroke_width(2)));
                }
                chart.draw_series(segment.iter().map(|&point| Circle::new(point, 3, colour.filled())))?;
            }
        }
        legend(&mut chart, SeriesLabelPosition::LowerRight)
    })
}

/// Draws the columns `angles` (the model's lean and steer) against time, the fall marked when
/// there is one.
pub fn time_series(path: &Path, title: &str, trajectory: &Trajectory, angles: &[&str]) -> Result<(), String> {
    let column = |name: &str| trajectory.column(name).ok_or_else(|| format!("nothing to plot: no `{name}` column"));
    let t = column(trajectory.time_column())?;
    let curves: Vec<(&str, &[f64])> =
        angles.iter().map(|&name| Ok((name, column(name)?))).collect::<Result<_, String>>()?;
    let (Some(&first), Some(&last)) = (t.first(), t.last()) else {
        return Err("nothing to plot: no samples".to_string());
    };
    let top = curves.iter().flat_map(|(_, values)| values.iter()).fold(1e-6_f64, |m, x| m.max(x.abs()));
    let y_range = padded(-top, top);
    let x_range = first..last.max(first + 1e-9);
    draw(path, |root| {
        let axes = Axes { x: x_range, y: y_range.clone(), x_desc: "time t (s)", y_desc: "angle (rad)" };
        let mut chart = chart(root, title, axes)?;
        chart.draw_series([PathElement::new([(first, 0.0), (last, 0.0)], BLACK.stroke_width(1))])?;
        for (&(name, values), colour) in curves.iter().zip([WEAVE, CAPSIZE].into_iter().cycle()) {
            chart
                .draw_series(LineSeries::new(t.iter().copied().zip(values.iter().copied()), colour.stroke_width(2)))?
                .label(name)
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 24, y)], colour.stroke_width(2)));
        }
        if let Some(fall) = trajectory.summary.fall_time {
            vertical_line(&mut chart, fall, &y_range, BLACK.mix(0.7))?;
            label_at(&mut chart, (fall, y_range.end), format!("fell at {fall:.2} s"))?;
        }
        series_labels(&mut chart, SeriesLabelPosition::UpperRight)
    })
}

type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;
type DrawResult<T = ()> = Result<T, DrawingAreaErrorKind<std::io::Error>>;

/// Writes an SVG of one chart drawn by `paint` to `path`.
fn draw(path: &Path, paint: impl FnOnce(&DrawingArea<SVGBackend, Shift>) -> DrawResult) -> Result<(), String> {
    draw_sized(path, SIZE, paint)
}

/// Writes an SVG of `size` (px) drawn by `paint` to `path`.
fn draw_sized(
    path: &Path,
    size: (u32, u32),
    paint: impl FnOnce(&DrawingArea<SVGBackend, Shift>) -> DrawResult,
) -> Result<(), String> {
    let root = SVGBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE)
        .and_then(|()| paint(&root))
        .and_then(|()| root.present())
        .map_err(|error| format!("{}: cannot write the plot: {error}", path.display()))
}

/// The ranges of a chart's axes and what they show.
struct Axes<'a> {
    x: Range<f64>,
    y: Range<f64>,
    x_desc: &'a str,
    y_desc: &'a str,
}

/// A chart on all of `root`: the title, the axes with their descriptions and labels, and
/// no minor grid lines.
fn chart<'a, 'b>(
    root: &'a DrawingArea<SVGBackend<'b>, Shift>,
    title: &str,
    axes: Axes<'_>,
) -> DrawResult<Chart<'a, 'b>> {
    let mut chart = ChartBuilder::on(root)
        .caption(title, (FONT, 22))
        .margin(20)
        .x_label_area_size(55)
        .y_label_area_size(70)
        .build_cartesian_2d(axes.x, axes.y)?;
    chart
        .configure_mesh()
        .x_desc(axes.x_desc)
        .y_desc(axes.y_desc)
        .axis_desc_style((FONT, 18))
        .label_style((FONT, 15))
        .light_line_style(WHITE)
        .draw()?;
    Ok(chart)
}

fn vertical_line(chart: &mut Chart<'_, '_>, x: f64, y_range: &Range<f64>, colour: impl Color) -> DrawResult {
    chart.draw_series([DashedPathElement::new(
        [(x, y_range.start), (x, y_range.end)],
        6,
        4,
        colour.stroke_width(1),
    )])?;
    Ok(())
}

/// Writes `text` just right of and below `at`, e.g. the top of a vertical line.
fn label_at(chart: &mut Chart<'_, '_>, at: (f64, f64), text: String) -> DrawResult {
    let style = TextStyle::from((FONT, 15)).pos(Pos::new(HPos::Left, VPos::Top));
    chart.draw_series([EmptyElement::at(at) + Text::new(text, (5, 5), style)])?;
    Ok(())
}

/// Draws the legend, with an entry for the shaded self-stable speeds after the series'.
fn legend<'a, 'b: 'a>(chart: &mut Chart<'a, 'b>, position: SeriesLabelPosition) -> DrawResult {
    chart
        .draw_series(std::iter::empty::<Rectangle<(f64, f64)>>())?
        .label("self-stable")
        .legend(|(x, y)| Rectangle::new([(x, y - 6), (x + 24, y + 6)], stable_shade()));
    series_labels(chart, position)
}

/// Draws the legend of the series labelled so far.
fn series_labels<'a, 'b: 'a>(chart: &mut Chart<'a, 'b>, position: SeriesLabelPosition) -> DrawResult {
    chart
        .configure_series_labels()
        .position(position)
        .label_font((FONT, 15))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK.mix(0.4))
        .draw()
}

/// `lower..upper` widened by 5% of its length at each end.
fn padded(lower: f64, upper: f64) -> Range<f64> {
    let margin = 0.05 * (upper - lower);
    lower - margin..upper + margin
}

/// The maximal runs of consecutive present entries.
fn runs<T: Copy>(entries: &[Option<T>]) -> Vec<Vec<T>> {
    entries
        .split(Option::is_none)
        .filter(|run| !run.is_empty())
        .map(|run| run.iter().flatten().copied().collect())
        .collect()
}

fn stable_shade() -> ShapeStyle {
    STABLE.mix(0.16).filled()
}

fn mode_colour(mode: ModeName) -> RGBColor {
    match mode {
        ModeName::Weave => WEAVE,
        ModeName::Capsize => CAPSIZE,
        ModeName::Caster => CASTER,
        ModeName::Other { .. } => OTHER_MODE,
    }
}

/// One eigenvalue curve of a mode against speed, in runs of consecutive speeds at which
/// the mode has it.
struct Track {
    mode: ModeName,
    /// Which of the mode's values (e.g. the lower or upper of the weave's two real
    /// eigenvalues below its birth speed).
    index: usize,
    segments: Vec<Vec<(f64, f64)>>,
    /// The speed index of the last point added.
    last_speed: usize,
}

impl Track {
    /// Adds the point at speed index `i`, starting a new run after a gap.
    fn add(&mut self, i: usize, point: (f64, f64)) {
        match self.segments.last_mut() {
            Some(segment) if self.last_speed + 1 == i => segment.push(point),
            _ => self.segments.push(vec![point]),
        }
        self.last_speed = i;
    }
}

struct Tracks(Vec<Track>);

impl Tracks {
    /// The curves that `pick` chooses from each mode at each speed: the mode's name and
    /// `(index, value)` pairs.
    fn collect<T>(speeds: &[f64], modes: &[Vec<T>], pick: impl Fn(&T) -> (ModeName, Vec<(usize, f64)>)) -> Self {
        let mut tracks: Vec<Track> = Vec::new();
        for (i, (&speed, at_speed)) in speeds.iter().zip(modes).enumerate() {
            for mode in at_speed {
                let (name, points) = pick(mode);
                for (index, value) in points {
                    let position =
                        tracks.iter().position(|t| t.mode == name && t.index == index).unwrap_or_else(|| {
                            tracks.push(Track { mode: name, index, segments: Vec::new(), last_speed: i });
                            tracks.len() - 1
                        });
                    tracks[position].add(i, (speed, value));
                }
            }
        }
        Self(tracks)
    }

    /// Cuts the curves between consecutive points whose values differ by more than
    /// `max_jump`, so that a jump is not drawn as a steep line.
    fn split_at_jumps(&mut self, max_jump: f64) {
        for track in &mut self.0 {
            track.segments = std::mem::take(&mut track.segments)
                .iter()
                .flat_map(|segment| {
                    segment.chunk_by(|a, b| (b.1 - a.1).abs() <= max_jump).map(<[_]>::to_vec).collect::<Vec<_>>()
                })
                .collect();
        }
    }

    /// Cuts the curves where they leave `y_range`, ending each part on the boundary.
    fn clip(&mut self, y_range: &Range<f64>) {
        let inside = |(_, y): (f64, f64)| y_range.contains(&y);
        let crossing = |a: (f64, f64), b: (f64, f64)| {
            let outer = if inside(a) { b } else { a };
            let bound = if outer.1 < y_range.start { y_range.start } else { y_range.end };
            let t = (bound - a.1) / (b.1 - a.1);
            (a.0 + t * (b.0 - a.0), bound)
        };
        for track in &mut self.0 {
            let mut parts: Vec<Vec<(f64, f64)>> = Vec::new();
            for segment in &track.segments {
                let mut part: Vec<(f64, f64)> = segment.first().copied().filter(|&p| inside(p)).into_iter().collect();
                for pair in segment.windows(2) {
                    let (a, b) = (pair[0], pair[1]);
                    match (inside(a), inside(b)) {
                        (true, true) => part.push(b),
                        (true, false) => {
                            part.push(crossing(a, b));
                            parts.push(std::mem::take(&mut part));
                        }
                        (false, true) => part.extend([crossing(a, b), b]),
                        (false, false) => {}
                    }
                }
                parts.push(part);
            }
            parts.retain(|part| part.len() > 1);
            track.segments = parts;
        }
    }

    fn values(&self) -> impl Iterator<Item = f64> + '_ {
        self.0.iter().flat_map(|track| track.segments.iter().flatten().map(|&(_, value)| value))
    }
}

/// Draws the least stabilising gain against speed (`gains[i]` at `speeds[i]`, absent where no
/// gain stabilises), the self-stable intervals shaded: there the least gain is 0.
pub fn least_gain(
    path: &Path,
    title: &str,
    speeds: &[f64],
    gains: &[Option<f64>],
    stability: &Stability,
    gain_label: &str,
) -> Result<(), String> {
    let (Some(&first), Some(&last)) = (speeds.first(), speeds.last()) else {
        return Err("nothing to plot: no speeds".to_string());
    };
    let present = gains.iter().flatten();
    let (low, high) = present.fold((0.0_f64, 0.0_f64), |(lo, hi), &g| (lo.min(g), hi.max(g)));
    let y_range = padded(low, high.max(low + 1e-9));
    draw(path, |root| {
        let axes = Axes {
            x: first..last.max(first + 1e-9),
            y: y_range.clone(),
            x_desc: "forward speed v (m/s)",
            y_desc: gain_label,
        };
        let mut chart = chart(root, title, axes)?;
        for &(lo, hi) in &stability.stable_intervals {
            chart.draw_series([Rectangle::new([(lo, y_range.start), (hi, y_range.end)], stable_shade())])?;
        }
        chart.draw_series([PathElement::new([(first, 0.0), (last, 0.0)], BLACK.stroke_width(1))])?;
        let curve: Vec<Option<(f64, f64)>> = speeds.iter().zip(gains).map(|(&v, g)| g.map(|g| (v, g))).collect();
        let mut label = Some("least stabilising gain");
        for segment in runs(&curve) {
            let line = chart.draw_series(LineSeries::new(segment, WEAVE.stroke_width(2)))?;
            if let Some(name) = label.take() {
                line.label(name).legend(move |(x, y)| PathElement::new([(x, y), (x + 24, y)], WEAVE.stroke_width(2)));
            }
        }
        legend(&mut chart, SeriesLabelPosition::UpperRight)
    })
}

/// Draws a Bode diagram: the magnitude (dB) above the phase (degrees), both against log₁₀ of
/// the angular frequency.
pub fn bode(
    path: &Path,
    title: &str,
    frequencies: &[f64],
    magnitude_db: &[f64],
    phase_deg: &[f64],
) -> Result<(), String> {
    let (Some(&first), Some(&last)) = (frequencies.first(), frequencies.last()) else {
        return Err("nothing to plot: no frequencies".to_string());
    };
    let x = first.log10()..last.log10().max(first.log10() + 1e-9);
    let range = |values: &[f64]| {
        let finite = values.iter().filter(|v| v.is_finite());
        let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| (lo.min(v), hi.max(v)));
        if lo.is_finite() { padded(lo, hi.max(lo + 1e-9)) } else { -1.0..1.0 }
    };
    draw_sized(path, TWO_CHART_SIZE, |root| {
        let (top, bottom) = root.split_vertically(TWO_CHART_SIZE.1 / 2);
        let panels = [
            (&top, title, "magnitude (dB)", magnitude_db, WEAVE),
            (&bottom, "", "phase (degrees)", phase_deg, CAPSIZE),
        ];
        for (area, caption, y_desc, values, colour) in panels {
            let axes = Axes { x: x.clone(), y: range(values), x_desc: "log₁₀ ω (ω in rad/s)", y_desc };
            let mut chart = chart(area, caption, axes)?;
            let points = frequencies.iter().zip(values).filter(|(_, v)| v.is_finite()).map(|(&w, &v)| (w.log10(), v));
            chart.draw_series(LineSeries::new(points, colour.stroke_width(2)))?;
        }
        Ok(())
    })
}
