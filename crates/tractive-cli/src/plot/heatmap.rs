//! Heat maps of a study over two varied parameters: one cell per case at its two values,
//! coloured by a key metric, with a colour bar; a case without the metric is a grey cell.

use std::path::{Path, PathBuf};

use plotters::prelude::*;
use tractive::study::{Study, StudyTable};

use super::draw::FONT_FAMILY;
use super::range::{finite_bounds, y_range};
use super::study::{chart, write_metrics, StudyPlot};
use super::PlotError;

/// Size of a heat map in pixels, and the width of its colour bar.
pub(super) const SIZE: (u32, u32) = (900, 600);
pub(super) const BAR_WIDTH: u32 = 130;

/// Anchors of the colour map from the lowest to the highest value (viridis, sampled).
const ANCHORS: [(u8, u8, u8); 5] = [
    (68, 1, 84),
    (59, 82, 139),
    (33, 145, 140),
    (94, 201, 98),
    (253, 231, 37),
];

/// Colour of a case without the metric.
const MISSING: RGBColor = RGBColor(200, 200, 200);

/// Slices of the colour bar.
const BAR_SLICES: usize = 64;

/// The cells of one figure: x and y of each case and its value.
pub(super) struct Cells<'a> {
    x: &'a [f64],
    y: &'a [f64],
    values: Vec<Option<f64>>,
}

/// Write `heatmap_<metric>.svg` and `.png` for each key metric into `out_dir` when the study
/// varies exactly two dimensions whose first paths are numeric in every case; return the paths.
pub fn write_heat_maps(
    study: &Study,
    table: &StudyTable,
    out_dir: &Path,
) -> Result<Vec<PathBuf>, PlotError> {
    let [first, second] = &study.dimensions[..] else {
        return Ok(Vec::new());
    };
    let (x_name, y_name) = (first.paths[0].as_str(), second.paths[0].as_str());
    let numeric = |name: &str| -> Option<Vec<f64>> { table.numbers(name)?.into_iter().collect() };
    let (Some(x), Some(y)) = (numeric(x_name), numeric(y_name)) else {
        return Ok(Vec::new());
    };
    write_metrics(
        table,
        &study.metrics,
        out_dir,
        "heatmap_",
        |heading, values| StudyPlot::HeatMap {
            title: heat_map_title(heading, x_name, y_name),
            axes: (x_name, y_name, heading),
            cells: Cells {
                x: &x,
                y: &y,
                values,
            },
        },
    )
}

/// Title of the heat map of the metric headed `heading` over the varied parameters `x_name` and
/// `y_name`.
pub fn heat_map_title(heading: &str, x_name: &str, y_name: &str) -> String {
    format!("{heading} over {x_name} and {y_name}")
}

/// The colour of fraction t ∈ [0, 1] of the value range: linear between the two anchors
/// around it (t clamped).
pub(super) fn colour(t: f64) -> RGBColor {
    let scaled = t.clamp(0.0, 1.0) * (ANCHORS.len() - 1) as f64;
    let k = (scaled.floor() as usize).min(ANCHORS.len() - 2);
    let f = scaled - k as f64;
    let mix = |a: u8, b: u8| (f64::from(a) + f * (f64::from(b) - f64::from(a))).round() as u8;
    let (a, b) = (ANCHORS[k], ANCHORS[k + 1]);
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// The edges of the cells centred on the distinct values: halfway between neighbours, the
/// ends as far out as the nearest neighbour is (±½ for a single value); (value, low, high).
fn cell_edges(values: &[f64]) -> Vec<(f64, f64, f64)> {
    let mut distinct: Vec<f64> = values.to_vec();
    distinct.sort_by(f64::total_cmp);
    distinct.dedup();
    let n = distinct.len();
    (0..n)
        .map(|i| {
            let v = distinct[i];
            let below = (i > 0).then(|| 0.5 * (distinct[i - 1] + v));
            let above = (i + 1 < n).then(|| 0.5 * (v + distinct[i + 1]));
            let low = below.unwrap_or_else(|| above.map_or(v - 0.5, |a| 2.0 * v - a));
            let high = above.unwrap_or_else(|| below.map_or(v + 0.5, |b| 2.0 * v - b));
            (v, low, high)
        })
        .collect()
}

/// The cell (low, high) of `value` among `edges`.
fn cell_of(edges: &[(f64, f64, f64)], value: f64) -> (f64, f64) {
    edges
        .iter()
        .find(|(v, _, _)| *v == value)
        .map_or((value, value), |&(_, low, high)| (low, high))
}

/// Draws a heat map with its colour bar onto `root`.
pub(super) fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    title: &str,
    (x_caption, y_caption, value_caption): (&str, &str, &str),
    cells: &Cells<'_>,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&WHITE)?;
    let (map_area, bar_area) = root.split_horizontally(SIZE.0 - BAR_WIDTH);
    let (x_edges, y_edges) = (cell_edges(cells.x), cell_edges(cells.y));
    let span = |edges: &[(f64, f64, f64)]| {
        (
            edges.first().map_or(0.0, |e| e.1),
            edges.last().map_or(1.0, |e| e.2),
        )
    };
    let ((x_lo, x_hi), (y_lo, y_hi)) = (span(&x_edges), span(&y_edges));
    let bounds = finite_bounds(cells.values.iter().flatten().copied());
    let (v_lo, v_hi) = y_range(bounds);
    let fraction = |v: f64| (v - v_lo) / (v_hi - v_lo);
    let ranges = (x_lo..x_hi, y_lo..y_hi);
    let mut chart = chart(
        &map_area,
        (title, 22),
        ranges,
        (x_caption, y_caption),
        false,
    )?;
    chart.draw_series(cells.x.iter().zip(cells.y).zip(&cells.values).map(
        |((&x, &y), value)| {
            let (x0, x1) = cell_of(&x_edges, x);
            let (y0, y1) = cell_of(&y_edges, y);
            let fill = value.map_or(MISSING, |v| colour(fraction(v)));
            Rectangle::new([(x0, y0), (x1, y1)], fill.filled())
        },
    ))?;
    colour_bar(&bar_area, value_caption, (v_lo, v_hi))?;
    root.present()
}

/// Draws the colour bar of the values `v_lo` to `v_hi` onto `area`, captioned above.
pub(super) fn colour_bar<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    caption: &str,
    (v_lo, v_hi): (f64, f64),
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let fraction = |v: f64| (v - v_lo) / (v_hi - v_lo);
    let mut bar = ChartBuilder::on(area)
        .margin_top(60)
        .margin_bottom(65)
        .margin_right(10)
        .y_label_area_size(70)
        .caption(caption, (FONT_FAMILY, 15))
        .build_cartesian_2d(0.0..1.0, v_lo..v_hi)?;
    bar.configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .label_style((FONT_FAMILY, 14))
        .draw()?;
    let step = (v_hi - v_lo) / BAR_SLICES as f64;
    bar.draw_series((0..BAR_SLICES).map(|k| {
        let v0 = v_lo + k as f64 * step;
        Rectangle::new(
            [(0.0, v0), (1.0, v0 + step)],
            colour(fraction(v0 + 0.5 * step)).filled(),
        )
    }))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_colour_map_runs_from_its_first_to_its_last_anchor() {
        assert_eq!(colour(0.0), RGBColor(68, 1, 84));
        assert_eq!(colour(1.0), RGBColor(253, 231, 37));
        assert_eq!(colour(0.5), RGBColor(33, 145, 140));
        assert_eq!(colour(-3.0), colour(0.0));
        // Halfway between the first two anchors.
        assert_eq!(colour(0.125), RGBColor(64, 42, 112));
    }

    #[test]
    fn cells_meet_halfway_between_values_and_the_ends_mirror_their_neighbours() {
        let edges = cell_edges(&[4.0, 5.0, 4.0, 5.5, 5.0]);
        assert_eq!(
            edges,
            [(4.0, 3.5, 4.5), (5.0, 4.5, 5.25), (5.5, 5.25, 5.75)]
        );
        assert_eq!(cell_edges(&[2.0]), [(2.0, 1.5, 2.5)]);
        assert_eq!(cell_of(&edges, 5.0), (4.5, 5.25));
    }
}
