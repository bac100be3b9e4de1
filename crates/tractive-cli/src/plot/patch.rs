//! Figures of the contact patches of one wheelset state (`tractive contact point --plot`): each
//! wheel and its rail in the track cross-section with the patches marked, and per patch plan
//! views of the pressure, of FASTSIM's traction and of its stick and slip zones.

use std::ops::Range;
use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::prelude::*;

use super::draw::FONT_FAMILY;
use super::heatmap::{colour, colour_bar, BAR_WIDTH};
use super::output::{Drawing, Format};
use super::range::{finite_bounds, y_range};
use super::study::{chart, Chart};
use super::{prepare, write_drawing, PlotError};

/// Size of a profile or map figure in pixels.
const SIZE: (u32, u32) = (900, 640);
/// Size of the stick–slip figure (map above, the strip through p_max below) in pixels.
const STICK_SLIP_SIZE: (u32, u32) = (900, 960);
/// Height of the stick–slip map within its figure in pixels.
const STICK_SLIP_MAP: u32 = 600;
/// Pixels that [`chart`] keeps for its margins, axis labels and title, horizontally and
/// vertically, less than the plotting area of the drawing area.
const CHART_FRAME: (f64, f64) = (100.0, 115.0);
/// Colours of the patches in turn, and of the wheel and the rail.
const PATCH_COLOURS: [RGBColor; 3] = [
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
];
const WHEEL: RGBColor = RGBColor(31, 119, 180);
const RAIL: RGBColor = RGBColor(90, 90, 90);
/// Colours of elements in adhesion and in slip.
const STICK: RGBColor = RGBColor(66, 146, 198);
const SLIP: RGBColor = RGBColor(253, 141, 60);

/// A patch marked on the track cross-section: legend, contact point and lateral extent along
/// the surface (track y, z in mm).
pub struct PatchMark {
    /// Legend entry.
    pub label: String,
    /// The contact point (mm).
    pub point: (f64, f64),
    /// The patch's extent along the surface (mm).
    pub extent: Vec<(f64, f64)>,
}

/// A wheel and its rail in the track cross-section around the contact (track y, z in mm).
pub struct ProfileView {
    /// Figure title.
    pub title: String,
    /// The wheel's surface points.
    pub wheel: Vec<(f64, f64)>,
    /// The rail's surface points.
    pub rail: Vec<(f64, f64)>,
    /// The patches.
    pub patches: Vec<PatchMark>,
}

/// One element of a plan view: its rectangle x0..x1, y0..y1 (mm) and value.
#[derive(Debug, Clone, Copy)]
pub struct Cell<T> {
    /// Extent along x (mm).
    pub x: (f64, f64),
    /// Extent along y (mm).
    pub y: (f64, f64),
    /// Value of the element.
    pub value: T,
}

/// A plan view of a patch coloured by a value, with a colour bar and a marked point.
pub struct PlanMap {
    /// Figure title.
    pub title: String,
    /// Colour-bar caption with unit.
    pub value_caption: String,
    /// The elements and their values.
    pub cells: Vec<Cell<f64>>,
    /// A marked point (mm) and its label, e.g. where p_max is.
    pub mark: Option<((f64, f64), String)>,
}

/// Traction and its bound along one strip: x (mm), |q| and μp (MPa).
pub struct StripTraction {
    /// Panel title.
    pub title: String,
    /// (x, |q|, μp) of the strip's elements from the leading edge.
    pub points: Vec<(f64, f64, f64)>,
}

/// A plan view of the stick (false) and slip (true) elements, and one strip's traction.
pub struct StickSlipMap {
    /// Figure title.
    pub title: String,
    /// The elements, true where slipping.
    pub cells: Vec<Cell<bool>>,
    /// The traction along the strip through p_max.
    pub strip: StripTraction,
}

/// A figure of `tractive contact point --plot`.
pub enum PatchPlot {
    /// A wheel and its rail with the patches.
    Profiles(ProfileView),
    /// A plan view coloured by a value.
    Map(PlanMap),
    /// Stick and slip zones.
    StickSlip(StickSlipMap),
}

/// Writes each `(stem, figure)` as `<stem>.svg` and `<stem>.png` into `out_dir` (created if
/// needed) and returns the paths in order.
pub fn write_patch_figures(
    figures: &[(String, PatchPlot)],
    out_dir: &Path,
) -> Result<Vec<PathBuf>, PlotError> {
    prepare(out_dir)?;
    let mut written = Vec::new();
    for (stem, figure) in figures {
        written.extend(write_drawing(figure, out_dir, stem)?);
    }
    Ok(written)
}

impl Drawing for PatchPlot {
    /// Size of the figure in pixels.
    fn size(&self) -> (u32, u32) {
        match self {
            PatchPlot::StickSlip(_) => STICK_SLIP_SIZE,
            PatchPlot::Profiles(_) | PatchPlot::Map(_) => SIZE,
        }
    }

    /// Draws the figure, the same in both formats.
    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        _format: Format,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        root.fill(&WHITE)?;
        match self {
            PatchPlot::Profiles(view) => draw_profiles(root, view)?,
            PatchPlot::Map(map) => draw_map(root, map)?,
            PatchPlot::StickSlip(map) => draw_stick_slip(root, map)?,
        }
        root.present()
    }
}

/// Ranges centred on `x` and `y` (lo, hi), the shorter widened so that a unit spans as many
/// pixels along both axes of a plotting area of `pixels` (w, h), with 8 % room around.
fn equal_aspect(x: (f64, f64), y: (f64, f64), pixels: (f64, f64)) -> (Range<f64>, Range<f64>) {
    let (x, y, _) = plan_ranges(x, y, pixels, 0.0);
    (x, y)
}

/// Like [`equal_aspect`], but y is stretched when the data would fill less than `min_fill` of
/// the height; returns the ranges and the stretch of y against x (1 when to scale).
fn plan_ranges(
    x: (f64, f64),
    y: (f64, f64),
    (w, h): (f64, f64),
    min_fill: f64,
) -> (Range<f64>, Range<f64>, f64) {
    let span = |(lo, hi): (f64, f64)| (hi - lo).max(1e-6);
    let per_pixel = 1.08 * (span(x) / w).max(span(y) / h);
    let per_pixel_y = per_pixel.min(span(y) / (min_fill * h)).max(1e-12);
    let around = |(lo, hi): (f64, f64), per_pixel: f64, pixels: f64| {
        let (mid, half) = (0.5 * (lo + hi), 0.5 * per_pixel * pixels);
        mid - half..mid + half
    };
    (
        around(x, per_pixel, w),
        around(y, per_pixel_y, h),
        per_pixel / per_pixel_y,
    )
}

/// A plan view's chart on `area`, y stretched for a slender patch: axes to scale unless the
/// patch would fill less than [`MIN_FILL`] of the height, and then the y caption says so.
fn plan_chart<'a, DB: DrawingBackend, T>(
    area: &'a DrawingArea<DB, Shift>,
    title: &str,
    cells: &[Cell<T>],
) -> Result<Chart<'a, DB>, DrawingAreaErrorKind<DB::ErrorType>> {
    let (x, y) = cell_bounds(cells);
    let (x, y, stretch) = plan_ranges(x, y, plotting_pixels(area), MIN_FILL);
    let lateral = "y, lateral in the contact plane [mm]";
    let y_caption = if stretch > 1.0 + 1e-9 {
        format!("{lateral}, drawn ×{stretch:.1}")
    } else {
        lateral.to_string()
    };
    let captions = ("x, rolling direction [mm]", y_caption.as_str());
    chart(area, (title, 20), (x, y), captions, false)
}

/// Least fraction of a plan view's height a patch fills; a more slender one is stretched.
const MIN_FILL: f64 = 0.3;

/// The pixel size of the plotting area [`chart`] leaves on `area`.
fn plotting_pixels<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>) -> (f64, f64) {
    let (w, h) = area.dim_in_pixel();
    (
        (f64::from(w) - CHART_FRAME.0).max(1.0),
        (f64::from(h) - CHART_FRAME.1).max(1.0),
    )
}

/// Smallest and largest of `values`, (0, 1) without any.
fn bounds(values: impl IntoIterator<Item = f64>) -> (f64, f64) {
    finite_bounds(values).unwrap_or((0.0, 1.0))
}

/// The x and y bounds of the rectangles of `cells` (mm).
fn cell_bounds<T>(cells: &[Cell<T>]) -> ((f64, f64), (f64, f64)) {
    (
        bounds(cells.iter().flat_map(|c| [c.x.0, c.x.1])),
        bounds(cells.iter().flat_map(|c| [c.y.0, c.y.1])),
    )
}

/// Draws the wheel, the rail and the marked patches, to scale.
fn draw_profiles<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    view: &ProfileView,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let marks = view
        .patches
        .iter()
        .flat_map(|p| p.extent.iter().chain([&p.point]));
    let y = bounds(marks.clone().map(|m| m.0));
    let z = bounds(marks.map(|m| m.1));
    // Room around the patches to see the shape of both profiles there.
    let (y, z) = ((y.0 - 20.0, y.1 + 20.0), (z.0 - 6.0, z.1 + 10.0));
    let ranges = equal_aspect(y, z, plotting_pixels(root));
    let captions = ("Track y, + to the left [mm]", "Track z, up [mm]");
    let mut chart = chart(root, (&view.title, 22), ranges.clone(), captions, true)?;
    let inside = |p: &&(f64, f64)| ranges.0.contains(&p.0) && ranges.1.contains(&p.1);
    let line = |points: &[(f64, f64)], colour: RGBColor, width: u32| {
        let style = colour.stroke_width(width);
        let kept: Vec<(f64, f64)> = points.iter().filter(inside).copied().collect();
        (PathElement::new(kept, style), style)
    };
    for (points, colour, label) in [(&view.wheel, WHEEL, "wheel"), (&view.rail, RAIL, "rail")] {
        let (path, style) = line(points, colour, 2);
        chart
            .draw_series([path])?
            .label(label)
            .legend(line_sample(style));
    }
    for (k, patch) in view.patches.iter().enumerate() {
        let colour = PATCH_COLOURS[k % PATCH_COLOURS.len()];
        let (path, style) = line(&patch.extent, colour, 6);
        chart
            .draw_series([path])?
            .label(patch.label.as_str())
            .legend(line_sample(style));
        chart.draw_series([Circle::new(patch.point, 5, BLACK.filled())])?;
    }
    legend(&mut chart, SeriesLabelPosition::UpperLeft)?;
    Ok(())
}

/// Draws a plan view coloured by value with its colour bar and mark, to scale.
fn draw_map<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    map: &PlanMap,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let (width, _) = root.dim_in_pixel();
    let (map_area, bar_area) = root.split_horizontally(width.saturating_sub(BAR_WIDTH));
    let mut chart = plan_chart(&map_area, &map.title, &map.cells)?;
    let (v_lo, v_hi) = y_range(finite_bounds(map.cells.iter().map(|c| c.value)));
    let fraction = |v: f64| (v - v_lo) / (v_hi - v_lo);
    chart.draw_series(map.cells.iter().map(|c| {
        Rectangle::new(
            [(c.x.0, c.y.0), (c.x.1, c.y.1)],
            colour(fraction(c.value)).filled(),
        )
    }))?;
    if let Some((point, label)) = &map.mark {
        chart.draw_series([
            Cross::new(*point, 8, WHITE.stroke_width(5)),
            Cross::new(*point, 8, BLACK.stroke_width(2)),
        ])?;
        chart
            .draw_series([Circle::new(*point, 0, BLACK)])?
            .label(label.as_str())
            .legend(|(x, y)| Cross::new((x + 10, y), 6, BLACK.stroke_width(2)));
        legend(&mut chart, SeriesLabelPosition::UpperRight)?;
    }
    colour_bar(&bar_area, &map.value_caption, (v_lo, v_hi))
}

/// Draws the legend of `chart`'s labelled series at `position`.
fn legend<'a, DB: DrawingBackend + 'a>(
    chart: &mut Chart<'a, DB>,
    position: SeriesLabelPosition,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    chart
        .configure_series_labels()
        .position(position)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font((FONT_FAMILY, 15))
        .draw()
}

/// A legend's sample of a line drawn in `style`.
fn line_sample(style: ShapeStyle) -> impl Fn((i32, i32)) -> PathElement<(i32, i32)> {
    move |(x, y)| PathElement::new([(x, y), (x + 24, y)], style)
}

/// Draws the stick and slip elements above and the strip's traction and bound below.
fn draw_stick_slip<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    map: &StickSlipMap,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let (top, bottom) = root.split_vertically(STICK_SLIP_MAP);
    let mut upper = plan_chart(&top, &map.title, &map.cells)?;
    for (slipping, colour, label) in [(false, STICK, "stick"), (true, SLIP, "slip")] {
        upper
            .draw_series(
                map.cells
                    .iter()
                    .filter(|c| c.value == slipping)
                    .map(|c| Rectangle::new([(c.x.0, c.y.0), (c.x.1, c.y.1)], colour.filled())),
            )?
            .label(label)
            .legend(move |(x, y)| Rectangle::new([(x, y - 6), (x + 16, y + 6)], colour.filled()));
    }
    legend(&mut upper, SeriesLabelPosition::UpperRight)?;

    let strip = &map.strip;
    let x = bounds(strip.points.iter().map(|p| p.0));
    let v = y_range(Some(bounds(
        strip.points.iter().flat_map(|p| [0.0, p.1, p.2]),
    )));
    let captions = ("x, rolling direction [mm]", "Traction [MPa]");
    let mut lower = chart(
        &bottom,
        (&strip.title, 18),
        (x.0..x.1, v.0..v.1),
        captions,
        true,
    )?;
    let along = |value: fn(&(f64, f64, f64)) -> f64| -> Vec<(f64, f64)> {
        strip.points.iter().map(|p| (p.0, value(p))).collect()
    };
    let curves = [
        (along(|p| p.2), RAIL, "traction bound μp"),
        (along(|p| p.1), PATCH_COLOURS[0], "|q|"),
    ];
    for (points, colour, label) in curves {
        let style = colour.stroke_width(2);
        lower
            .draw_series([PathElement::new(points, style)])?
            .label(label)
            .legend(line_sample(style));
    }
    legend(&mut lower, SeriesLabelPosition::UpperLeft)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equal_aspect_keeps_the_same_scale_on_both_axes() {
        let (x, y) = equal_aspect((0.0, 10.0), (-1.0, 1.0), (800.0, 400.0));
        let per_pixel = |r: &Range<f64>, px: f64| (r.end - r.start) / px;
        assert!((per_pixel(&x, 800.0) - per_pixel(&y, 400.0)).abs() < 1e-12);
        assert!(x.start < 0.0 && x.end > 10.0 && y.start < -1.0 && y.end > 1.0);
        assert!((0.5 * (y.start + y.end)).abs() < 1e-12);
        // A slender patch is stretched to fill 30 % of the height, and says by how much.
        let (x, y, stretch) = plan_ranges((0.0, 10.0), (-0.1, 0.1), (800.0, 400.0), 0.3);
        assert!(((y.end - y.start) - 0.2 / 0.3).abs() < 1e-12);
        let ratio = per_pixel(&x, 800.0) / per_pixel(&y, 400.0);
        assert!((stretch - ratio).abs() < 1e-9 && stretch > 1.0);
    }
}
