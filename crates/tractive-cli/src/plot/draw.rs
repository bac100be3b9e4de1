//! The one drawing routine shared by every figure and both output formats.

use plotters::coord::Shift;
use plotters::element::{DashedPathElement, MultiLineText};
use plotters::prelude::*;

use super::figure::{Figure, PanelCurves};
use super::legend::{place_legend, PixelMap};
use super::spec::Pattern;
use super::stroke::{dashes, pieces, Joins};

/// Font family under which the embedded DejaVu Sans is registered.
pub const FONT_FAMILY: &str = "sans-serif";
const TITLE_SIZE: f64 = 26.0;
const AXIS_CAPTION_SIZE: f64 = 18.0;
const TICK_LABEL_SIZE: f64 = 15.0;
const LEGEND_SIZE: f64 = 16.0;
const LINE_WIDTH: u32 = 2;
/// Radius of a marker in pixels.
const MARKER_RADIUS: i32 = 3;
/// Dash and gap lengths of dashed curves in pixels.
const DASH: (f64, f64) = (12.0, 7.0);
/// Dash and gap lengths of a dashed legend sample in pixels.
const LEGEND_DASH: (i32, i32) = (8, 5);
/// Length of the line sample in a legend entry in pixels.
const LEGEND_LINE: i32 = 28;
/// Width reserved for the line sample, including the gap before the text, in pixels.
const LEGEND_AREA: i32 = LEGEND_LINE + 14;
/// Padding inside the legend box in pixels.
const LEGEND_PADDING: i32 = 10;

/// Draws `figure` onto `root`: title, stacked panels sharing the x range, legends; curves are
/// handed to the backend as `joins` says.
pub fn draw_figure<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    figure: &Figure<'_>,
    joins: Joins,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&WHITE)?;
    let title_font = FontDesc::new(FontFamily::SansSerif, TITLE_SIZE, FontStyle::Bold);
    let body = root.titled(figure.spec.title, title_font)?;
    let areas = body.split_evenly((figure.panels.len(), 1));
    let x_range = figure.x_range();
    let x_caption = figure.spec.x.caption();
    for (area, panel) in areas.iter().zip(&figure.panels) {
        draw_panel(area, panel, x_range, &x_caption, joins)?;
    }
    root.present()
}

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: &PanelCurves<'_>,
    x_range: (f64, f64),
    x_caption: &str,
    joins: Joins,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let y_range = panel.y_range();
    let mut chart = ChartBuilder::on(area)
        .margin(10)
        .margin_right(30)
        .x_label_area_size(55)
        .y_label_area_size(90)
        .build_cartesian_2d(x_range.0..x_range.1, y_range.0..y_range.1)?;
    chart
        .configure_mesh()
        .x_desc(x_caption)
        .y_desc(panel.axis.caption())
        .label_style((FONT_FAMILY, TICK_LABEL_SIZE))
        .axis_desc_style((FONT_FAMILY, AXIS_CAPTION_SIZE))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()?;

    let (width, height) = chart.plotting_area().dim_in_pixel();
    let map = PixelMap {
        x_range,
        y_range,
        size: (
            i32::try_from(width).unwrap_or(i32::MAX),
            i32::try_from(height).unwrap_or(i32::MAX),
        ),
    };
    let columns = usize::try_from(width).unwrap_or(1);
    let drawn: Vec<Vec<(f64, f64)>> = panel
        .curves
        .iter()
        .map(|curve| curve.decimated(x_range, columns))
        .collect();
    for (curve, points) in panel.curves.iter().zip(&drawn) {
        let style = ShapeStyle {
            color: curve.colour.to_rgba(),
            filled: false,
            stroke_width: LINE_WIDTH,
        };
        if curve.pattern == Pattern::Markers {
            let marker = ShapeStyle {
                filled: true,
                ..style
            };
            let annotation = chart.draw_series(
                points
                    .iter()
                    .map(|&p| Circle::new(p, MARKER_RADIUS, marker)),
            )?;
            if let Some(legend) = &curve.legend {
                annotation.label(legend.as_str()).legend(move |(x, y)| {
                    Circle::new((x + LEGEND_LINE / 2, y), MARKER_RADIUS, marker)
                });
            }
            continue;
        }
        let dashed = curve.pattern == Pattern::Dashed;
        let strokes = if dashed {
            dashes(points, map, DASH.0, DASH.1)
        } else {
            vec![points.clone()]
        };
        let elements = pieces(strokes, joins)
            .into_iter()
            .map(|piece| PathElement::new(piece, style));
        let annotation = chart.draw_series(elements)?;
        if let Some(legend) = &curve.legend {
            let entry = annotation.label(legend.as_str());
            if dashed {
                // A straight sample line has no folds, so plotters' own dashing is safe here.
                entry.legend(move |(x, y)| {
                    let line = [(x, y), (x + LEGEND_LINE, y)];
                    DashedPathElement::new(line, LEGEND_DASH.0, LEGEND_DASH.1, style)
                });
            } else {
                entry.legend(move |(x, y)| PathElement::new([(x, y), (x + LEGEND_LINE, y)], style));
            }
        }
    }
    if panel.has_legend() {
        let font: TextStyle = (FONT_FAMILY, LEGEND_SIZE).into();
        let mut text = MultiLineText::<_, &str>::new((0, 0), &font);
        let mut longest = 0;
        for legend in panel.curves.iter().filter_map(|c| c.legend.as_deref()) {
            text.push_line(legend);
            longest = longest.max(legend.chars().count());
        }
        // The font is embedded, so measuring cannot fail in practice; should it, a generous
        // estimate only affects where the legend goes, not what is drawn.
        let lines = panel.curves.len();
        let rough = (
            i32::try_from(longest).unwrap_or(i32::MAX / 2) * LEGEND_SIZE as i32,
            i32::try_from(lines).unwrap_or(i32::MAX / 2) * 2 * LEGEND_SIZE as i32,
        );
        let (text_w, text_h) = text.estimate_dimension().unwrap_or(rough);
        let box_size = (
            text_w + LEGEND_AREA + 2 * LEGEND_PADDING,
            text_h + 2 * LEGEND_PADDING,
        );
        let (x, y) = place_legend(map, box_size, &drawn);
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::Coordinate(x, y))
            .margin(LEGEND_PADDING as u32)
            .legend_area_size(LEGEND_AREA as u32)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(font.clone())
            .draw()?;
    }
    Ok(())
}
