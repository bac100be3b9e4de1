//! What the figures of a study (key metrics as lines or heat maps) share: how they are drawn for
//! the output files and how their charts are laid out.

use std::ops::Range;
use std::path::{Path, PathBuf};

use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use tractive::study::StudyTable;

use super::draw::FONT_FAMILY;
use super::output::{Drawing, Format};
use super::{heatmap, prepare, sweep, write_drawing, PlotError};
use crate::commands::sweep::heading;

/// A study chart with f64 axes.
pub(super) type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// A figure of a study, of one size and drawn the same in both formats.
pub(super) enum StudyPlot<'a> {
    /// A key metric against the first varied parameter: title, (x, y) captions and lines.
    Lines {
        title: String,
        axes: (&'a str, &'a str),
        lines: Vec<sweep::Line>,
    },
    /// A key metric over two varied parameters: title, (x, y, value) captions and cells.
    HeatMap {
        title: String,
        axes: (&'a str, &'a str, &'a str),
        cells: heatmap::Cells<'a>,
    },
}

impl Drawing for StudyPlot<'_> {
    /// Size of the figure in pixels, as its module sets it.
    fn size(&self) -> (u32, u32) {
        match self {
            StudyPlot::Lines { .. } => sweep::SIZE,
            StudyPlot::HeatMap { .. } => heatmap::SIZE,
        }
    }

    /// Draws the figure by its module's routine, whatever the format.
    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        _format: Format,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        match self {
            StudyPlot::Lines { title, axes, lines } => {
                sweep::draw(root, title, axes.0, axes.1, lines)
            }
            StudyPlot::HeatMap { title, axes, cells } => heatmap::draw(root, title, *axes, cells),
        }
    }
}

/// Write `<prefix><metric>.svg` and `.png` of `plot`'s figure of each of `metrics` into
/// `out_dir`.
pub(super) fn write_metrics<'a>(
    table: &StudyTable,
    metrics: &'a [String],
    out_dir: &Path,
    prefix: &str,
    plot: impl Fn(&'a str, Vec<Option<f64>>) -> StudyPlot<'a>,
) -> Result<Vec<PathBuf>, PlotError> {
    prepare(out_dir)?;
    let mut written = Vec::new();
    for metric in metrics {
        let Some(values) = table.numbers(metric) else {
            continue;
        };
        let stem = format!("{prefix}{metric}");
        written.extend(write_drawing(
            &plot(heading(metric), values),
            out_dir,
            &stem,
        )?);
    }
    Ok(written)
}

/// A chart on `area`: title (and its size) above, axes over the ranges with captions, grid or not.
pub(super) fn chart<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    (title, title_size): (&str, u32),
    (x, y): (Range<f64>, Range<f64>),
    (x_caption, y_caption): (&str, &str),
    grid: bool,
) -> Result<Chart<'a, DB>, DrawingAreaErrorKind<DB::ErrorType>> {
    let mut chart = ChartBuilder::on(area)
        .caption(title, (FONT_FAMILY, title_size))
        .margin(15)
        .x_label_area_size(50)
        .y_label_area_size(70)
        .build_cartesian_2d(x, y)?;
    let mut mesh = chart.configure_mesh();
    if !grid {
        mesh.disable_mesh();
    }
    mesh.x_desc(x_caption)
        .y_desc(y_caption)
        .axis_desc_style((FONT_FAMILY, 18))
        .label_style((FONT_FAMILY, 15))
        .draw()?;
    Ok(chart)
}
