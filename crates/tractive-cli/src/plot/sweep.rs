//! Figures of a study: each key metric against the first varied parameter, one line per value
//! of the second varied parameter when there is one.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use plotters::prelude::*;
use tractive::study::{Study, StudyTable};

use super::draw::FONT_FAMILY;
use super::range::{finite_bounds, x_range, y_range};
use super::study::{chart, write_metrics, StudyPlot};
use super::PlotError;

/// Size of a study figure in pixels.
pub(super) const SIZE: (u32, u32) = (900, 600);
/// Line colours, one per value of the second parameter, used in turn.
const COLOURS: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
];

/// One line of a figure: its legend (the second parameter's value) and its points.
pub(super) struct Line {
    legend: Option<String>,
    points: Vec<(f64, f64)>,
}

/// Write `<metric>.svg` and `<metric>.png` for each key metric into `out_dir` and return the
/// paths; nothing is drawn when the first varied parameter is not numeric or nothing varies.
pub fn write_sweep_figures(
    study: &Study,
    table: &StudyTable,
    out_dir: &Path,
) -> Result<Vec<PathBuf>, PlotError> {
    let Some(x_name) = study.dimensions.first().map(|d| d.paths[0].as_str()) else {
        return Ok(Vec::new());
    };
    let Some(x) = table.numbers(x_name) else {
        return Ok(Vec::new());
    };
    if x.iter().any(Option::is_none) {
        return Ok(Vec::new());
    }
    let series = study
        .dimensions
        .get(1)
        .and_then(|d| column_text(table, &d.paths[0]).map(|text| (d.paths[0].as_str(), text)));
    write_metrics(table, &study.metrics, out_dir, "", |heading, y| {
        StudyPlot::Lines {
            title: sweep_title(heading, x_name),
            axes: (x_name, heading),
            lines: lines(&x, &y, series.as_ref()),
        }
    })
}

/// Title of the figure of the metric headed `heading` against the varied parameter `x_name`.
pub fn sweep_title(heading: &str, x_name: &str) -> String {
    format!("{heading} against {x_name}")
}

/// The cells of column `name` as text (the legend labels of the second parameter).
fn column_text(table: &StudyTable, name: &str) -> Option<Vec<String>> {
    let index = table.columns.iter().position(|c| c == name)?;
    Some(
        table
            .rows
            .iter()
            .map(|row| row[index].to_string())
            .collect(),
    )
}

/// Group the cases into lines by the second parameter (one line without it), sorted by x; a
/// case without the metric leaves a gap in its line.
fn lines(x: &[Option<f64>], y: &[Option<f64>], series: Option<&(&str, Vec<String>)>) -> Vec<Line> {
    let mut groups: BTreeMap<usize, (String, Vec<(f64, f64)>)> = BTreeMap::new();
    let mut order: Vec<String> = Vec::new();
    for (case, (x, y)) in x.iter().zip(y).enumerate() {
        let label = series.map_or(String::new(), |(_, labels)| labels[case].clone());
        let slot = order.iter().position(|l| *l == label).unwrap_or_else(|| {
            order.push(label.clone());
            order.len() - 1
        });
        let entry = groups.entry(slot).or_insert_with(|| (label, Vec::new()));
        if let (Some(x), Some(y)) = (x, y) {
            entry.1.push((*x, *y));
        }
    }
    groups
        .into_values()
        .map(|(label, mut points)| {
            points.sort_by(|a, b| a.0.total_cmp(&b.0));
            Line {
                legend: series.map(|(name, _)| format!("{name} = {label}")),
                points,
            }
        })
        .collect()
}

/// Draws a study figure with its lines, and their legend when they have one, onto `root`.
pub(super) fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    title: &str,
    x_caption: &str,
    y_caption: &str,
    lines: &[Line],
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&WHITE)?;
    let points = || lines.iter().flat_map(|l| l.points.iter());
    let (x_lo, x_hi) = x_range(finite_bounds(points().map(|p| p.0)));
    let (y_lo, y_hi) = y_range(finite_bounds(points().map(|p| p.1)));
    let ranges = (x_lo..x_hi, y_lo..y_hi);
    let mut chart = chart(root, (title, 24), ranges, (x_caption, y_caption), true)?;
    for (line, colour) in lines.iter().zip(COLOURS.iter().cycle()) {
        let style = colour.stroke_width(2);
        let series = chart.draw_series(LineSeries::new(line.points.iter().copied(), style))?;
        if let Some(legend) = &line.legend {
            series
                .label(legend.as_str())
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 24, y)], style));
        }
        chart.draw_series(
            line.points
                .iter()
                .map(|&p| Circle::new(p, 4, colour.filled())),
        )?;
    }
    if lines.iter().any(|l| l.legend.is_some()) {
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font((FONT_FAMILY, 15))
            .draw()?;
    }
    root.present()
}
