//! The figure of where a multibody run's wheels touched their rails: the wheel profile and the
//! rail profile, each in its own profile coordinates, with the positions on it that the loaded
//! wheels ran on (signals `wheel_y_…`, `rail_y_…` where the wheel load `Q_…` is positive, in
//! the plots' thinned copy of the run).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use tractive::contact::profile::Profile;
use tractive::vehicle::multibody::build::WheelRailProfiles;

use super::spec::{markers, panel, solid, Axis, FigureSpec};
use super::{write_figure_set, PlotError};
use crate::table::SignalTable;

/// Points drawn along each profile curve.
const PROFILE_POINTS: usize = 600;
/// Width of the bins of lateral position in which one visited point is kept (mm).
const BIN_MM: f64 = 0.1;

/// The groups of wheels marked apart: the column suffix, whether the bogies' leading
/// wheelsets (drawn over the others: they are the ones that flange), the side.
const GROUPS: [(&str, bool, char); 4] = [
    ("other_L", false, 'L'),
    ("other_R", false, 'R'),
    ("leading_L", true, 'L'),
    ("leading_R", true, 'R'),
];

/// Legend of the wheel profile's curve, saying what its z is.
const WHEEL_PROFILE: &str = "wheel profile (z: radius over the tape circle's)";
/// Legend of the rail profile's curve, saying what its z is.
const RAIL_PROFILE: &str = "rail profile, upright (z: up from the crown)";

/// The contact-positions figure, drawn from the table of the profiles and the visited points.
pub const CONTACT_POSITION_FIGURES: &[FigureSpec] = &[FigureSpec {
    stem: "contact_positions",
    title: "Contact positions on the wheel and rail profiles",
    x_signal: "wheel_profile_y",
    x: Axis::plain(
        "Profile y: wheel's from the tape circle, rail's from the head centre, + to the field side",
        "mm",
    ),
    panels: &[
        panel(
            Axis::plain("Left wheels, profile z", "mm"),
            &[
                solid("wheel_profile_z").named(WHEEL_PROFILE),
                markers("wheel_z_other_L")
                    .against("wheel_y_other_L")
                    .named("other wheelsets"),
                markers("wheel_z_leading_L")
                    .against("wheel_y_leading_L")
                    .named("each bogie's leading wheelset"),
            ],
        ),
        panel(
            Axis::plain("Right wheels, profile z", "mm"),
            &[
                solid("wheel_profile_z").named(WHEEL_PROFILE),
                markers("wheel_z_other_R")
                    .against("wheel_y_other_R")
                    .named("other wheelsets"),
                markers("wheel_z_leading_R")
                    .against("wheel_y_leading_R")
                    .named("each bogie's leading wheelset"),
            ],
        ),
        panel(
            Axis::plain("Left rail, profile z", "mm"),
            &[
                solid("rail_profile_z")
                    .against("rail_profile_y")
                    .named(RAIL_PROFILE),
                markers("rail_z_other_L")
                    .against("rail_y_other_L")
                    .named("under other wheelsets"),
                markers("rail_z_leading_L")
                    .against("rail_y_leading_L")
                    .named("under each bogie's leading wheelset"),
            ],
        ),
        panel(
            Axis::plain("Right rail, profile z", "mm"),
            &[
                solid("rail_profile_z")
                    .against("rail_profile_y")
                    .named(RAIL_PROFILE),
                markers("rail_z_other_R")
                    .against("rail_y_other_R")
                    .named("under other wheelsets"),
                markers("rail_z_leading_R")
                    .against("rail_y_leading_R")
                    .named("under each bogie's leading wheelset"),
            ],
        ),
    ],
}];

/// Writes the contact-positions figure of `run` into `out_dir`, if the run recorded contact
/// positions, and returns the written paths.
pub fn write_contact_positions(
    label: &str,
    run: &SignalTable,
    profiles: &WheelRailProfiles,
    wheelsets_per_bogie: usize,
    out_dir: &Path,
) -> Result<Vec<PathBuf>, PlotError> {
    match contact_position_table(run, profiles, wheelsets_per_bogie) {
        Some(table) => write_figure_set(CONTACT_POSITION_FIGURES, &[(label, &table)], out_dir),
        None => Ok(Vec::new()),
    }
}

/// The profiles and the visited contact points of `run` in mm, columns padded with NaN to
/// equal length; `None` when the run recorded no contact positions.
fn contact_position_table(
    run: &SignalTable,
    profiles: &WheelRailProfiles,
    wheelsets_per_bogie: usize,
) -> Option<SignalTable> {
    run.column("wheel_y_1L")?;
    let mut columns = Vec::new();
    for (kind, profile) in [("wheel", &profiles.wheel), ("rail", &profiles.rail)] {
        let (y, z) = profile_curve(profile);
        columns.push((format!("{kind}_profile_y"), y));
        columns.push((format!("{kind}_profile_z"), z));
        for (suffix, leading, side) in GROUPS {
            let wheels = wheels_of_group(run, kind, leading, side, wheelsets_per_bogie);
            let (y, z) = visited_points(&wheels, profile);
            if !y.is_empty() {
                columns.push((format!("{kind}_y_{suffix}"), y));
                columns.push((format!("{kind}_z_{suffix}"), z));
            }
        }
    }
    let rows = columns.iter().map(|c| c.1.len()).max().unwrap_or(0);
    let mut table = SignalTable {
        names: Vec::new(),
        units: Vec::new(),
        columns: Vec::new(),
    };
    for (name, mut values) in columns {
        values.resize(rows, f64::NAN);
        table.names.push(name);
        table.units.push("mm".to_string());
        table.columns.push(values);
    }
    Some(table)
}

/// The profile's curve over its whole lateral range, y and z in mm.
fn profile_curve(profile: &Profile) -> (Vec<f64>, Vec<f64>) {
    let (lo, hi) = profile.y_range();
    (0..PROFILE_POINTS)
        .map(|i| {
            let y = lo + (hi - lo) * i as f64 / (PROFILE_POINTS - 1) as f64;
            (y * 1e3, profile.value(y) * 1e3)
        })
        .unzip()
}

/// The contact positions (mm) and wheel loads (N) on the `kind` ("wheel" or "rail") profile
/// of the wheels on `side` of the bogies' leading wheelsets (`leading`) or of the others.
fn wheels_of_group<'a>(
    run: &'a SignalTable,
    kind: &str,
    leading: bool,
    side: char,
    wheelsets_per_bogie: usize,
) -> Vec<(&'a [f64], &'a [f64])> {
    (1..)
        .map_while(|n| {
            let positions = run.column(&format!("{kind}_y_{n}{side}"))?;
            let loads = run.column(&format!("Q_{n}{side}"))?;
            Some((n, positions, loads))
        })
        .filter(|(n, _, _)| ((n - 1) % wheelsets_per_bogie.max(1) == 0) == leading)
        .map(|(_, positions, loads)| (positions, loads))
        .collect()
}

/// The distinct points of `profile` (y, z in mm) at the positions (mm) of the samples whose
/// wheel load (N) is positive, one per [`BIN_MM`] of y, in increasing y.
fn visited_points(wheels: &[(&[f64], &[f64])], profile: &Profile) -> (Vec<f64>, Vec<f64>) {
    let mut bins = BTreeMap::new();
    for (positions, loads) in wheels.iter().copied() {
        for (&y, _) in positions
            .iter()
            .zip(loads)
            .filter(|(y, load)| y.is_finite() && **load > 0.0)
        {
            bins.entry((y / BIN_MM).round() as i64).or_insert(y);
        }
    }
    bins.values()
        .map(|&y| (y, profile.value(y * 1e-3) * 1e3))
        .unzip()
}

#[cfg(test)]
mod tests {
    use super::*;
    use tractive::vehicle::multibody::build::wheel_rail_profiles;

    #[test]
    fn a_visited_position_lands_on_the_profile_at_its_height() {
        let profiles = wheel_rail_profiles().unwrap();
        let positions = [-32.0, 3.0, 3.04, 5.5, f64::NAN, 7.0];
        let loads = [60e3, 90e3, 90e3, 0.0, 90e3, 80e3];
        let (y, z) = visited_points(&[(&positions, &loads)], &profiles.wheel);
        // The unloaded sample (5.5 mm) and the NaN are left out; 3.04 shares 3.0's bin.
        assert_eq!(y, vec![-32.0, 3.0, 7.0]);
        for (y, z) in y.iter().zip(&z) {
            assert_eq!(*z, profiles.wheel.value(y * 1e-3) * 1e3);
        }
        // At the flange root, 32 mm inside the tape circle, the radius is millimetres larger.
        assert!(z[0] > 4.0 && z[1].abs() < 1.0, "{z:?}");
        // On the rail the crown is the profile's top, at z = 0.
        let (_, crown) = visited_points(&[(&[0.0], &[90e3])], &profiles.rail);
        assert!(crown[0].abs() < 1e-9, "{crown:?}");
    }

    #[test]
    fn the_leading_wheelsets_of_the_bogies_are_grouped_apart() {
        let names = [
            "wheel_y_1L",
            "Q_1L",
            "wheel_y_2L",
            "Q_2L",
            "wheel_y_3L",
            "Q_3L",
        ];
        let run = SignalTable {
            names: names.iter().map(|n| n.to_string()).collect(),
            units: names.iter().map(|_| "mm".to_string()).collect(),
            columns: (1..=6).map(|k| vec![f64::from(k)]).collect(),
        };
        let positions = |leading| -> Vec<f64> {
            wheels_of_group(&run, "wheel", leading, 'L', 2)
                .iter()
                .map(|(y, _)| y[0])
                .collect()
        };
        assert_eq!(positions(true), vec![1.0, 5.0]);
        assert_eq!(positions(false), vec![3.0]);
        assert!(wheels_of_group(&run, "wheel", true, 'R', 2).is_empty());
    }

    #[test]
    fn a_run_without_contact_positions_has_no_figure() {
        let profiles = wheel_rail_profiles().unwrap();
        let run = SignalTable {
            names: vec!["t".into()],
            units: vec!["s".into()],
            columns: vec![vec![0.0]],
        };
        assert!(contact_position_table(&run, &profiles, 2).is_none());
    }
}
