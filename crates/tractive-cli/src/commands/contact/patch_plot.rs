//! `tractive contact point --plot DIR`: the figures of every loaded patch of the reported state —
//! each wheel on its rail with its patches, and per patch the pressure, FASTSIM's traction and
//! its stick and slip zones — gathered from the report and the library.

use std::path::{Path, PathBuf};

use tractive::contact::geometry::{ContactGeometry, PatchKind, Side, WheelsetPose};
use tractive::contact::kinematics::WheelsetVelocity;
use tractive::contact::non_elliptic::{wheelset_patches, WheelPatch};
use tractive::contact::normal::pressure_grid::{ellipse_strips, pressure_grid, PressureElement};
use tractive::contact::normal::Material;
use tractive::contact::patch::WheelsetContactModel;
use tractive::contact::point::PointReport;
use tractive::contact::report::{PatchReport, Status};
use tractive::contact::tangential::fastsim::Fastsim;
use tractive::contact::tangential::traction_grid::{TractionElement, TractionGrid};
use tractive::contact::tangential::{ContactPatch, Creepage};

use super::options::Profiles;
use crate::error::CliError;
use crate::plot::{
    write_patch_figures, Cell, PatchMark, PatchPlot, PlanMap, ProfileView, StickSlipMap,
    StripTraction,
};

/// Elements along each strip, and strips across a Hertz ellipse, of the pressure maps (odd, so
/// an ellipse's centre element carries p₀).
const PRESSURE_ELEMENTS: usize = 61;
/// Wheel profile stations drawn across the wheel, and the stations of a patch's extent.
const WHEEL_STATIONS: usize = 800;
const EXTENT_STATIONS: usize = 30;
/// Rail profile points drawn.
const RAIL_POINTS: usize = 800;

/// What the figures are made from: the profiles placed, the state reported and the models.
pub struct PlotInputs<'a> {
    /// The profiles placed on the track.
    pub geometry: &'a ContactGeometry<'a>,
    /// The wheel and rail profiles `geometry` places.
    pub profiles: &'a Profiles,
    /// The reported state.
    pub report: &'a PointReport,
    /// Strips per span of the semi-Hertzian patches, when those carry the forces.
    pub semi_hertz_strips: Option<usize>,
    /// Wheel and rail material.
    pub material: Material,
    /// Wheelset velocities and the creepages' regularisation speed (m/s).
    pub velocity: WheelsetVelocity,
    /// Regularisation speed v_reg (m/s).
    pub regularisation_speed: f64,
    /// FASTSIM, whose traction the figures show.
    pub fastsim: Fastsim,
}

/// One loaded patch ready to draw.
struct PlotPatch {
    /// Kind, tread or flange.
    kind: &'static str,
    /// The normal contact it comes from, for titles.
    model: &'static str,
    /// Contact point in track axes (y, z) (m).
    point: (f64, f64),
    /// Lateral extent along the surface, track (y, z) (m).
    extent: Vec<(f64, f64)>,
    /// Normal force (N).
    normal_force: f64,
    /// Pressure elements.
    pressure: Vec<PressureElement>,
    /// FASTSIM's traction.
    traction: TractionGrid,
}

/// Writes the figures of `inputs` into `dir` and returns the paths written.
pub fn write(inputs: &PlotInputs<'_>, dir: &Path) -> Result<Vec<PathBuf>, CliError> {
    let r = &inputs.report.wheelset;
    let pose = WheelsetPose {
        lateral: r.lateral_m,
        vertical: r.vertical_m,
        roll: r.roll_rad,
        yaw: r.yaw_rad,
    };
    let semi = match inputs.semi_hertz_strips {
        Some(strips) => Some(
            wheelset_patches(inputs.geometry, &pose, strips, &inputs.material)
                .map_err(|e| CliError::Failure(format!("--plot: semi-Hertzian patch: {e}")))?,
        ),
        None => None,
    };
    let mut figures = Vec::new();
    let wheels = [
        (Side::Left, &inputs.report.left),
        (Side::Right, &inputs.report.right),
    ];
    for (index, (side, reports)) in wheels.into_iter().enumerate() {
        let patches: Vec<PlotPatch> = match &semi {
            Some(wheels) => wheels[index]
                .iter()
                .map(|p| semi_hertz_patch(inputs, &pose, p))
                .collect(),
            None => reports
                .iter()
                .filter_map(|p| hertz_patch(&inputs.fastsim, p))
                .collect(),
        };
        figures.extend(wheel_figures(inputs, &pose, side, &patches));
    }
    write_patch_figures(&figures, dir).map_err(|e| CliError::Failure(format!("--plot: {e}")))
}

/// A loaded Hertz patch of the report: the ellipse's pressure p₀√(1 − x²/a² − y²/b²) and
/// FASTSIM on the ellipse at the patch's creepages; `None` unless it is in contact.
fn hertz_patch(fastsim: &Fastsim, p: &PatchReport) -> Option<PlotPatch> {
    let (Status::Contact, Some(a), Some(b), Some(p0)) = (
        p.status,
        p.semi_axis_a_m,
        p.semi_axis_b_m,
        p.max_pressure_pa,
    ) else {
        return None;
    };
    let creepage = Creepage::new(
        p.creepage.longitudinal,
        p.creepage.lateral,
        p.creepage.spin_per_m,
    );
    let patch = ContactPatch {
        a,
        b,
        normal_force: p.normal_force_n,
    };
    let [_, py, pz] = p.position_m;
    let [_, ey, ez] = p.contact_frame.y;
    Some(PlotPatch {
        kind: p.kind,
        model: "Hertz",
        point: (py, pz),
        extent: vec![(py - b * ey, pz - b * ez), (py + b * ey, pz + b * ez)],
        normal_force: p.normal_force_n,
        pressure: pressure_grid(
            &ellipse_strips(a, b, p0, PRESSURE_ELEMENTS),
            PRESSURE_ELEMENTS,
        ),
        traction: fastsim.traction_grid(&patch, &creepage),
    })
}

/// A semi-Hertzian patch: its strips' pressure and FASTSIM strip by strip at their creepages.
fn semi_hertz_patch(inputs: &PlotInputs<'_>, pose: &WheelsetPose, p: &WheelPatch) -> PlotPatch {
    let model = WheelsetContactModel {
        pose: *pose,
        nominal_radius: inputs.report.wheelset.nominal_radius_m,
        velocity: inputs.velocity,
        regularisation_speed: inputs.regularisation_speed,
        material: inputs.material,
        law: &inputs.fastsim,
    };
    let strips = model.patch_strips(p);
    let (from, to) = p.wheel_y_extent();
    let side = p.reference.side;
    let extent = inputs
        .geometry
        .separation(pose, side, from, to, EXTENT_STATIONS)
        .iter()
        .map(|s| (s.position[1], s.position[2]))
        .collect();
    PlotPatch {
        kind: match p.reference.kind {
            PatchKind::Tread => "tread",
            PatchKind::Flange => "flange",
        },
        model: "semi-Hertzian",
        point: (p.reference.position[1], p.reference.position[2]),
        extent,
        normal_force: p.patch.normal_force,
        pressure: pressure_grid(&strips.strips, PRESSURE_ELEMENTS),
        traction: inputs.fastsim.strip_traction_grid(&strips.as_strip_patch()),
    }
}

/// The figures of one wheel: `<side>_contact` and per patch `<side>_<kind>[_<k>]_pressure`,
/// `_traction` and `_stick_slip`; none without a loaded patch.
fn wheel_figures(
    inputs: &PlotInputs<'_>,
    pose: &WheelsetPose,
    side: Side,
    patches: &[PlotPatch],
) -> Vec<(String, PatchPlot)> {
    if patches.is_empty() {
        return Vec::new();
    }
    let wheel_name = match side {
        Side::Left => "Left",
        Side::Right => "Right",
    };
    let names: Vec<String> = patches
        .iter()
        .enumerate()
        .map(|(k, p)| {
            let same = patches.iter().filter(|q| q.kind == p.kind).count();
            let before = patches[..k].iter().filter(|q| q.kind == p.kind).count();
            if same > 1 {
                format!("{}_{}", p.kind, before + 1)
            } else {
                p.kind.to_string()
            }
        })
        .collect();
    let mm = |(y, z): (f64, f64)| (y * 1e3, z * 1e3);
    let marks = patches
        .iter()
        .zip(&names)
        .map(|(p, name)| {
            let width = p
                .extent
                .windows(2)
                .map(|w| (w[1].0 - w[0].0).hypot(w[1].1 - w[0].1))
                .sum::<f64>();
            PatchMark {
                label: format!(
                    "{} patch: N {:.1} kN, {:.1} mm wide",
                    name.replace('_', " "),
                    p.normal_force * 1e-3,
                    width * 1e3
                ),
                point: mm(p.point),
                extent: p.extent.iter().map(|&e| mm(e)).collect(),
            }
        })
        .collect();
    let (w_lo, w_hi) = inputs.profiles.wheel.y_range();
    let wheel = inputs
        .geometry
        .separation(pose, side, w_lo, w_hi, WHEEL_STATIONS)
        .iter()
        .map(|s| mm((s.position[1], s.position[2])))
        .collect();
    let (r_lo, r_hi) = inputs.profiles.rail.y_range();
    let placement = inputs.geometry.placement();
    let rail = (0..RAIL_POINTS)
        .map(|i| {
            let u = r_lo + (r_hi - r_lo) * i as f64 / (RAIL_POINTS - 1) as f64;
            let (y, z) = placement.to_track(u, inputs.profiles.rail.value(u));
            mm((side.sign() * y, z))
        })
        .collect();
    let side_name = side.to_string();
    let mut figures = vec![(
        format!("{side_name}_contact"),
        PatchPlot::Profiles(ProfileView {
            title: format!("{wheel_name} wheel and rail: contact patches (track cross-section)"),
            wheel,
            rail,
            patches: marks,
        }),
    )];
    for (p, name) in patches.iter().zip(&names) {
        let stem = format!("{side_name}_{name}");
        let title = format!("{wheel_name} wheel, {} patch", name.replace('_', " "));
        figures.extend(patch_figures(p, &stem, &title));
    }
    figures
}

/// The rectangle of an element centred at (x, y) of `length` × `width` (m), in mm.
fn cell<T>(x: f64, y: f64, length: f64, width: f64, value: T) -> Cell<T> {
    let span = |centre: f64, size: f64| (1e3 * (centre - 0.5 * size), 1e3 * (centre + 0.5 * size));
    Cell {
        x: span(x, length),
        y: span(y, width),
        value,
    }
}

/// The rectangle of a traction element (mm) with `value`.
fn element_cell<T>(e: &TractionElement, value: T) -> Cell<T> {
    cell(e.x, e.y, e.length, e.width, value)
}

/// The pressure, traction and stick–slip figures of one patch.
fn patch_figures(p: &PlotPatch, stem: &str, title: &str) -> Vec<(String, PatchPlot)> {
    let mut figures = Vec::new();
    let peak = p
        .pressure
        .iter()
        .max_by(|a, b| a.pressure.total_cmp(&b.pressure));
    figures.push((
        format!("{stem}_pressure"),
        PatchPlot::Map(PlanMap {
            title: format!(
                "{title}: pressure, {} (N {:.1} kN)",
                p.model,
                p.normal_force * 1e-3
            ),
            value_caption: "p [MPa]".to_string(),
            cells: p
                .pressure
                .iter()
                .map(|e| cell(e.x, e.y, e.length, e.width, e.pressure * 1e-6))
                .collect(),
            mark: peak.map(|e| {
                (
                    (e.x * 1e3, e.y * 1e3),
                    format!("p_max = {:.0} MPa", e.pressure * 1e-6),
                )
            }),
        }),
    ));
    let elements = &p.traction.elements;
    if elements.is_empty() {
        return figures;
    }
    let mu = p.traction.friction_coefficient;
    let fastsim = format!("FASTSIM (μ {mu})");
    let strongest = elements.iter().max_by(|a, b| a.bound.total_cmp(&b.bound));
    figures.push((
        format!("{stem}_traction"),
        PatchPlot::Map(PlanMap {
            title: format!("{title}: traction |q|, {fastsim}"),
            value_caption: "|q| [MPa]".to_string(),
            cells: elements
                .iter()
                .map(|e| element_cell(e, e.magnitude() * 1e-6))
                .collect(),
            mark: None,
        }),
    ));
    let strip_y = strongest.map_or(0.0, |e| e.y);
    let slipping = elements.iter().filter(|e| e.slipping).count();
    figures.push((
        format!("{stem}_stick_slip"),
        PatchPlot::StickSlip(StickSlipMap {
            title: format!(
                "{title}: stick and slip, {fastsim}, {} % slip",
                (100.0 * slipping as f64 / elements.len() as f64).round()
            ),
            cells: elements
                .iter()
                .map(|e| element_cell(e, e.slipping))
                .collect(),
            strip: StripTraction {
                title: format!(
                    "Along the strip through p_max (y = {:.2} mm): traction and its bound μp",
                    strip_y * 1e3
                ),
                points: elements
                    .iter()
                    .filter(|e| e.y == strip_y)
                    .map(|e| (e.x * 1e3, e.magnitude() * 1e-6, e.bound * 1e-6))
                    .collect(),
            },
        }),
    ));
    figures
}
