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
];

/// Traction-coefficient traces F/N, one per model (columns `f_<model>`).
const COEFFICIENT_TRACES: &[Trace] = &[
    solid("f_polach_dry").named("polach-dry"),
    solid("f_polach_wet").named("polach-wet"),
    solid("f_polach_wet_fit").named("polach-wet-fit"),
    dashed("f_kalker").named("kalker (linear)"),
    solid("f_fastsim").named("fastsim"),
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
