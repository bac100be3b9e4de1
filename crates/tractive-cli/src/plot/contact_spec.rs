//! Figures of the contact tools: wheelset geometry functions (`tractive contact geometry`) and
//! creep curves (`tractive contact creep`). Column names are those the commands write.

use super::spec::{dashed, markers, panel, solid, Axis, FigureSpec, Trace};

const LATERAL: Axis = Axis::milli("Lateral displacement y", "m", "mm");

/// Figures of `tractive contact geometry`, from `geometry.csv`, `conicity.csv` and the profile
/// table (profiles and contact point loci of the left wheel and rail in track axes).
pub const CONTACT_GEOMETRY_FIGURES: &[FigureSpec] = &[
    FigureSpec {
        stem: "rolling_radius_difference",
        title: "Rolling-radius difference and roll angle",
        x_signal: "y",
        x: LATERAL,
        panels: &[
            panel(
                Axis::milli("Rolling-radius difference Δr = rL − rR", "m", "mm"),
                &[solid("delta_r")],
            ),
            panel(Axis::milli("Roll angle", "rad", "mrad"), &[solid("roll")]),
        ],
    },
    FigureSpec {
        stem: "contact_angles",
        title: "Contact angles",
        x_signal: "y",
        x: LATERAL,
        panels: &[
            panel(
                Axis::plain("Contact-angle difference δL − δR", "rad"),
                &[solid("contact_angle_diff")],
            ),
            panel(
                Axis::plain("Contact angle", "rad"),
                &[
                    solid("contact_angle_left").named("left wheel"),
                    dashed("contact_angle_right").named("right wheel"),
                ],
            ),
        ],
    },
    FigureSpec {
        stem: "equivalent_conicity",
        title: "Equivalent conicity (EN 15302 harmonic linearisation)",
        x_signal: "amplitude",
        x: Axis::milli("Amplitude ŷ", "m", "mm"),
        panels: &[panel(
            Axis::plain("Equivalent conicity tan γe", "-"),
            &[solid("conicity")],
        )],
    },
    FigureSpec {
        stem: "contact_points",
        title: "Contact points, left wheel and rail (track axes, centred wheelset)",
        x_signal: "wheel_track_y",
        x: Axis::milli("Track y", "m", "mm"),
        panels: &[panel(
            Axis::milli("Track z", "m", "mm"),
            &[
                solid("wheel_track_z").named("wheel"),
                solid("rail_track_z").against("rail_track_y").named("rail"),
                markers("locus_wheel_z")
                    .against("locus_wheel_y")
                    .named("contact points on the wheel"),
                markers("locus_rail_z")
                    .against("locus_rail_y")
                    .named("contact points on the rail"),
            ],
        )],
    },
];

/// Creep-force traces, one per model (columns `F_<model>` in N).
const FORCE_TRACES: &[Trace] = &[
    solid("F_polach_dry").named("polach-dry"),
    solid("F_polach_wet").named("polach-wet"),
    solid("F_polach_wet_fit").named("polach-wet-fit"),
    dashed("F_kalker").named("kalker (linear)"),
    solid("F_fastsim").named("fastsim"),
    dashed("F_exact").named("exact (Kalker's complete theory)"),
];

/// Traction-coefficient traces F/N, one per model (columns `f_<model>`).
const COEFFICIENT_TRACES: &[Trace] = &[
    solid("f_polach_dry").named("polach-dry"),
    solid("f_polach_wet").named("polach-wet"),
    solid("f_polach_wet_fit").named("polach-wet-fit"),
    dashed("f_kalker").named("kalker (linear)"),
    solid("f_fastsim").named("fastsim"),
    dashed("f_exact").named("exact (Kalker's complete theory)"),
];

/// Figures of `tractive contact creep`, from `creep.csv` (x column `xi` or `eta`).
pub const CREEP_FIGURES: &[FigureSpec] = &[
    FigureSpec {
        stem: "creep_curves",
        title: "Longitudinal creep force against creepage",
        x_signal: "xi",
        x: Axis::plain("Longitudinal creepage ξ", "-"),
        panels: &[
            panel(Axis::kilo("Creep force −Fx", "N", "kN"), FORCE_TRACES),
            panel(
                Axis::plain("Traction coefficient −Fx/N", "-"),
                COEFFICIENT_TRACES,
            ),
        ],
    },
    FigureSpec {
        stem: "creep_curves",
        title: "Lateral creep force against creepage",
        x_signal: "eta",
        x: Axis::plain("Lateral creepage η", "-"),
        panels: &[
            panel(Axis::kilo("Creep force −Fy", "N", "kN"), FORCE_TRACES),
            panel(
                Axis::plain("Traction coefficient −Fy/N", "-"),
                COEFFICIENT_TRACES,
            ),
        ],
    },
];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plot::write_figure_set;
    use crate::table::SignalTable;

    fn table(columns: &[(&str, &str, Vec<f64>)]) -> SignalTable {
        SignalTable {
            names: columns.iter().map(|c| c.0.to_string()).collect(),
            units: columns.iter().map(|c| c.1.to_string()).collect(),
            columns: columns.iter().map(|c| c.2.clone()).collect(),
        }
    }

    #[test]
    fn profile_figure_draws_parametric_curves_and_markers_from_padded_columns() {
        let n = 50;
        let t: Vec<f64> = (0..n).map(|i| i as f64 / (n - 1) as f64).collect();
        let pad = |mut v: Vec<f64>| {
            v.resize(n, f64::NAN);
            v
        };
        let profiles = table(&[
            (
                "wheel_track_y",
                "m",
                t.iter().map(|s| 0.70 + 0.1 * s).collect(),
            ),
            (
                "wheel_track_z",
                "m",
                t.iter().map(|s| 0.01 * s * s).collect(),
            ),
            // The rail is a closed-looking arch: x not monotone, fewer points (NaN padding).
            (
                "rail_track_y",
                "m",
                pad((0..20).map(|i| 0.72 + 0.003 * i as f64).collect()),
            ),
            (
                "rail_track_z",
                "m",
                pad((0..20)
                    .map(|i| -0.0001 * (i as f64 - 10.0).powi(2))
                    .collect()),
            ),
            ("locus_wheel_y", "m", pad(vec![0.74, 0.75, 0.76])),
            ("locus_wheel_z", "m", pad(vec![0.0, 0.0001, 0.0002])),
            ("locus_rail_y", "m", pad(vec![0.74, 0.75])),
            ("locus_rail_z", "m", pad(vec![0.0, 0.0])),
        ]);
        let dir = tempfile::tempdir().unwrap();
        let written = write_figure_set(
            CONTACT_GEOMETRY_FIGURES,
            &[("geometry", &profiles)],
            dir.path(),
        )
        .unwrap();
        // Only the profile figure has its columns here.
        assert_eq!(written.len(), 2);
        let svg = std::fs::read_to_string(dir.path().join("contact_points.svg")).unwrap();
        let labels: Vec<&str> = svg
            .split("<text")
            .skip(1)
            .filter_map(|e| Some(e[e.find('>')? + 1..e.find("</text>")?].trim()))
            .collect();
        for label in [
            "wheel",
            "rail",
            "contact points on the wheel",
            "contact points on the rail",
            "Track y [mm]",
            "Track z [mm]",
        ] {
            assert!(labels.contains(&label), "{label} not in {labels:?}");
        }
        // Five markers (3 + 2) plus the two legend samples.
        assert_eq!(svg.matches("<circle").count(), 7);
    }

    #[test]
    fn creep_figure_follows_the_swept_creepage() {
        let s: Vec<f64> = (0..10).map(|i| 0.001 * i as f64).collect();
        let f: Vec<f64> = s.iter().map(|x| 1e5 * x).collect();
        let dir = tempfile::tempdir().unwrap();
        for (x, title) in [
            ("xi", "Longitudinal creepage ξ [-]"),
            ("eta", "Lateral creepage η [-]"),
        ] {
            let t = table(&[
                (x, "-", s.clone()),
                ("F_fastsim", "N", f.clone()),
                ("f_fastsim", "-", f.iter().map(|v| v / 1e5).collect()),
            ]);
            let written = write_figure_set(CREEP_FIGURES, &[("creep", &t)], dir.path()).unwrap();
            assert_eq!(written.len(), 2, "one figure for {x}");
            let svg = std::fs::read_to_string(dir.path().join("creep_curves.svg")).unwrap();
            assert!(svg.contains(title), "{x}: no x caption {title}");
            assert!(svg.contains("Creep force"));
        }
    }
}
