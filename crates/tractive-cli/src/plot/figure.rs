//! Matching figure specs against the runs' tables: which curves a figure gets, their labels,
//! colours and display scaling.

use plotters::style::RGBColor;

use super::decimate::{decimate, staircase};
use super::range::{finite_bounds, x_range, y_range};
use super::spec::{Axis, FigureSpec, Pattern, Trace};
use crate::table::SignalTable;

/// Distinct line colours, used in turn (per run when comparing, otherwise per signal).
const PALETTE: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(23, 190, 207),
];

/// Width of a rendered figure in pixels.
const WIDTH: u32 = 1000;
/// Height of a one-panel figure in pixels.
const HEIGHT_ONE_PANEL: u32 = 640;
/// Extra height per additional stacked panel in pixels.
const HEIGHT_PER_EXTRA_PANEL: u32 = 300;

/// One signal of one run, ready to draw.
pub struct Curve<'a> {
    /// Legend entry; `None` when the panel needs no legend.
    pub legend: Option<String>,
    /// Line colour.
    pub colour: RGBColor,
    /// Line pattern.
    pub pattern: Pattern,
    x: &'a [f64],
    y: &'a [f64],
    x_factor: f64,
    y_factor: f64,
}

impl Curve<'_> {
    /// Samples in display units.
    fn points(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.x
            .iter()
            .zip(self.y)
            .map(|(&x, &y)| (x * self.x_factor, y * self.y_factor))
    }

    /// Display points reduced to what `columns` pixel columns over `x_range` can show.
    pub fn decimated(&self, x_range: (f64, f64), columns: usize) -> Vec<(f64, f64)> {
        match self.pattern {
            Pattern::Step => {
                let samples: Vec<(f64, f64)> = self.points().collect();
                decimate(staircase(&samples), x_range, columns)
            }
            Pattern::Solid | Pattern::Dashed | Pattern::Markers => {
                decimate(self.points(), x_range, columns)
            }
        }
    }
}

/// One panel's axis and curves.
pub struct PanelCurves<'a> {
    /// The y axis.
    pub axis: &'static Axis,
    /// Curves present in the runs.
    pub curves: Vec<Curve<'a>>,
}

impl PanelCurves<'_> {
    /// The y range covering every curve of the panel.
    pub fn y_range(&self) -> (f64, f64) {
        y_range(finite_bounds(
            self.curves.iter().flat_map(|c| c.points().map(|p| p.1)),
        ))
    }

    /// Whether any curve carries a legend entry.
    pub fn has_legend(&self) -> bool {
        self.curves.iter().any(|c| c.legend.is_some())
    }
}

/// A figure with the data it shows; only panels with at least one curve are kept.
pub struct Figure<'a> {
    /// What the figure shows.
    pub spec: &'static FigureSpec,
    /// Panels from top to bottom.
    pub panels: Vec<PanelCurves<'a>>,
}

impl<'a> Figure<'a> {
    /// Collects the curves `spec` asks for from `runs`; `None` if no run has any of them.
    pub fn gather(spec: &'static FigureSpec, runs: &[(&str, &'a SignalTable)]) -> Option<Self> {
        let comparing = runs.len() > 1;
        let panels: Vec<PanelCurves<'a>> = spec
            .panels
            .iter()
            .map(|panel| {
                let several_traces = panel.traces.len() > 1;
                let mut curves = Vec::new();
                for (run_index, (label, table)) in runs.iter().enumerate() {
                    for (trace_index, trace) in panel.traces.iter().enumerate() {
                        let Some(series) = Series::find(table, spec, &panel.y, trace) else {
                            continue;
                        };
                        let name = trace.legend.unwrap_or(trace.signal);
                        let legend = match (comparing, several_traces) {
                            (true, true) => Some(format!("{label}: {name}")),
                            (true, false) => Some((*label).to_string()),
                            (false, true) => Some(name.to_string()),
                            (false, false) => None,
                        };
                        let colour_index = if comparing { run_index } else { trace_index };
                        curves.push(Curve {
                            legend,
                            colour: PALETTE[colour_index % PALETTE.len()],
                            pattern: trace.pattern,
                            x: series.x,
                            y: series.y,
                            x_factor: series.x_factor,
                            y_factor: series.y_factor,
                        });
                    }
                }
                PanelCurves {
                    axis: &panel.y,
                    curves,
                }
            })
            .filter(|panel| !panel.curves.is_empty())
            .collect();
        (!panels.is_empty()).then_some(Figure { spec, panels })
    }

    /// The x range shared by all panels.
    pub fn x_range(&self) -> (f64, f64) {
        x_range(finite_bounds(self.panels.iter().flat_map(|panel| {
            panel.curves.iter().flat_map(|c| c.points().map(|p| p.0))
        })))
    }

    /// Size of the rendered figure in pixels.
    pub fn size(&self) -> (u32, u32) {
        let extra = u32::try_from(self.panels.len().saturating_sub(1)).unwrap_or(u32::MAX);
        (
            WIDTH,
            HEIGHT_ONE_PANEL.saturating_add(HEIGHT_PER_EXTRA_PANEL.saturating_mul(extra)),
        )
    }
}

/// The x and y columns of one trace in one table, with their display factors.
struct Series<'a> {
    x: &'a [f64],
    y: &'a [f64],
    x_factor: f64,
    y_factor: f64,
}

impl<'a> Series<'a> {
    /// Finds the columns; `None` if either is missing or stored in a unit the axis cannot show.
    fn find(
        table: &'a SignalTable,
        spec: &FigureSpec,
        y_axis: &Axis,
        trace: &Trace,
    ) -> Option<Self> {
        let x_signal = trace.x_signal.unwrap_or(spec.x_signal);
        let x_factor = spec.x.factor_for(table.unit(x_signal)?)?;
        let y_factor = y_axis.factor_for(table.unit(trace.signal)?)?;
        Some(Series {
            x: table.column(x_signal)?,
            y: table.column(trace.signal)?,
            x_factor,
            y_factor,
        })
    }
}
