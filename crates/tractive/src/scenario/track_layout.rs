//! Scenario types of the track's layout beyond gradient and radius: curve hand, cant,
//! transitions, gauge and rail inclination, and the track irregularities.

use serde::{Deserialize, Serialize};

/// Which way a curve turns, seen in the direction of increasing chainage (`curve_hand`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CurveHand {
    /// Turning left: positive curvature; the right rail is the outer one.
    #[default]
    Left,
    /// Turning right: negative curvature; the left rail is the outer one.
    Right,
}

impl CurveHand {
    /// +1 for a left curve, −1 for a right one (the sign of its curvature).
    pub fn sign(self) -> f64 {
        match self {
            CurveHand::Left => 1.0,
            CurveHand::Right => -1.0,
        }
    }

    /// Whether this is the default hand (left), which the resolved scenario leaves out.
    pub fn is_default(&self) -> bool {
        *self == CurveHand::Left
    }
}

/// A segment whose curvature and cant run between its neighbours' (`transition`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TransitionKind {
    /// Curvature and cant linear in chainage (a clothoid with a straight cant ramp).
    Clothoid,
}

/// Rail inclination towards the track centre (`track.rail_inclination`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum RailInclination {
    /// 1:40, Poland and most of Europe \[pub\].
    #[default]
    #[serde(rename = "1:40")]
    OneIn40,
    /// 1:20 \[pub\].
    #[serde(rename = "1:20")]
    OneIn20,
    /// Upright rails.
    #[serde(rename = "none")]
    Upright,
}

impl RailInclination {
    /// Whether this is the default (1:40), which the resolved scenario leaves out.
    pub fn is_default(&self) -> bool {
        *self == RailInclination::OneIn40
    }
}

/// A named spectrum of track irregularities (`track.irregularities.spectrum`), as
/// `reference/vehicle.md` gives them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum SpectrumName {
    /// ORE/ERRI B176 low level \[pub\]: all four channels.
    #[serde(rename = "erri_low")]
    ErriLow,
    /// ORE/ERRI B176 high level \[pub\]: all four channels.
    #[serde(rename = "erri_high")]
    ErriHigh,
    /// FRA class 1 (worst) \[pub\]: vertical level only.
    #[serde(rename = "fra_1")]
    Fra1,
    /// FRA class 2 \[pub\]: vertical level only.
    #[serde(rename = "fra_2")]
    Fra2,
    /// FRA class 3 \[pub\]: vertical level only.
    #[serde(rename = "fra_3")]
    Fra3,
    /// FRA class 4 \[pub\]: vertical level only.
    #[serde(rename = "fra_4")]
    Fra4,
    /// FRA class 5 \[pub\]: vertical level only.
    #[serde(rename = "fra_5")]
    Fra5,
    /// FRA class 6 (best) \[pub\]: vertical level only.
    #[serde(rename = "fra_6")]
    Fra6,
}

/// Where the track irregularities come from (`[track.irregularities]`): a measured file or a
/// spectrum; `seed`, the wavelength band and the step apply to a spectrum only.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IrregularitySource {
    /// CSV file of irregularities against chainage (format in the README); relative to the
    /// scenario file's directory (the working directory for a scenario without a file).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub file: Option<String>,
    /// A spectrum to draw irregularities from.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spectrum: Option<SpectrumName>,
    /// Seed of the random phases (default 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
    /// Shortest wavelength drawn, m (default 0.5).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wavelength_min_m: Option<f64>,
    /// Longest wavelength drawn, m (default 80).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wavelength_max_m: Option<f64>,
    /// Chainage step of the samples the irregularity is interpolated between, m (default 0.1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub step_m: Option<f64>,
}

impl IrregularitySource {
    /// Seed of the random phases when none is given.
    pub const DEFAULT_SEED: u64 = 1;
    /// Shortest wavelength when none is given, m: vehicle.md's band for ERRI B176 \[pub\].
    pub const DEFAULT_WAVELENGTH_MIN_M: f64 = 0.5;
    /// Longest wavelength when none is given, m: vehicle.md's band for ERRI B176 \[pub\].
    pub const DEFAULT_WAVELENGTH_MAX_M: f64 = 80.0;
    /// Sampling step when none is given, m: 5 samples on the shortest default wavelength.
    pub const DEFAULT_STEP_M: f64 = 0.1;
}

/// Default track gauge, mm: standard gauge \[pub\].
pub(super) fn standard_gauge_mm() -> f64 {
    1435.0
}

/// Default distance between the rail centres over which cant is measured, mm \[pub\].
pub(super) fn standard_rail_centre_distance_mm() -> f64 {
    1500.0
}

/// Whether `v` is the standard gauge (left out of the resolved scenario).
pub(super) fn is_standard_gauge(v: &f64) -> bool {
    *v == standard_gauge_mm()
}

/// Whether `v` is the standard rail-centre distance (left out of the resolved scenario).
pub(super) fn is_standard_rail_centre_distance(v: &f64) -> bool {
    *v == standard_rail_centre_distance_mm()
}

/// Whether a cant is zero (left out of the resolved scenario).
pub(super) fn is_zero(v: &f64) -> bool {
    *v == 0.0
}

#[cfg(test)]
mod tests {
    use crate::scenario::Scenario;

    fn issues_of(text: &str) -> String {
        match Scenario::from_sources(Some(("test.toml".into(), text)), &[]) {
            Ok(_) => String::new(),
            Err(e) => e.to_string(),
        }
    }

    const CURVE_WITH_TRANSITIONS: &str = r#"
[track]
segments = [
  { length_m = 100.0, gradient_permille = 0.0 },
  { length_m = 80.0, gradient_permille = 0.0, transition = "clothoid" },
  { length_m = 300.0, gradient_permille = 0.0, curve_radius_m = 600.0, curve_hand = "right", cant_mm = 100.0 },
  { length_m = 80.0, gradient_permille = 0.0, transition = "clothoid" },
  { length_m = 100.0, gradient_permille = 0.0 },
]
"#;

    #[test]
    fn a_curve_between_transitions_is_valid_and_its_resolved_form_reads_back() {
        assert_eq!(issues_of(CURVE_WITH_TRANSITIONS), "");
        let s = Scenario::from_sources(Some(("t".into(), CURVE_WITH_TRANSITIONS)), &[]).unwrap();
        let text = s.to_toml();
        assert!(text.contains("transition = \"clothoid\"") && text.contains("cant_mm = 100.0"));
        let again = Scenario::from_sources(Some(("t".into(), &text)), &[]).unwrap();
        assert_eq!(again, s);
        // Defaults are left out of the resolved scenario.
        let default = Scenario::eu07_default().unwrap().to_toml();
        for key in [
            "gauge_mm",
            "rail_centre_distance_mm",
            "curve_hand",
            "cant_mm",
            "irregularities",
        ] {
            assert!(!default.contains(key), "{key} in\n{default}");
        }
    }

    #[test]
    fn misplaced_transitions_and_cants_are_named_with_their_paths() {
        let msg = issues_of(
            r#"
[track]
segments = [
  { length_m = 50.0, gradient_permille = 0.0, transition = "clothoid" },
  { length_m = 100.0, gradient_permille = 0.0, cant_mm = 50.0, curve_hand = "right" },
  { length_m = 20.0, gradient_permille = 0.0, transition = "clothoid", curve_radius_m = 500.0 },
  { length_m = 20.0, gradient_permille = 0.0, transition = "clothoid" },
  { length_m = 300.0, gradient_permille = 0.0, curve_radius_m = 600.0, cant_mm = 250.0 },
  { length_m = 100.0, gradient_permille = 0.0, curve_radius_m = 500.0, curve_hand = "right", cant_mm = 60.0 },
  { length_m = 100.0, gradient_permille = 0.0, curve_radius_m = 500.0, cant_mm = -5.0 },
  { length_m = 10.0, gradient_permille = 0.0, transition = "clothoid" },
]
"#,
        );
        for expected in [
            "track.segments[0].transition: a transition needs a segment on both sides to run between, got clothoid",
            "track.segments[1].cant_mm: cant needs a curve (curve_radius_m), got 50",
            "track.segments[1].curve_hand: a hand needs a curve (curve_radius_m), got right",
            "track.segments[2].curve_radius_m: a transition runs between its neighbours' values; leave it out, got 500",
            "track.segments[3].transition: a transition must not follow another transition (make them one), got clothoid",
            "track.segments[4].cant_mm: cant must be in [0, 200] mm",
            "track.segments[5].cant_mm: the cant changes by 310 mm from the segment before without a transition",
            "track.segments[6].cant_mm: must be >= 0",
            "track.segments[7].transition: a transition needs a segment on both sides",
        ] {
            assert!(msg.contains(expected), "missing {expected:?} in\n{msg}");
        }
    }

    #[test]
    fn zero_or_negative_lengths_and_radii_are_named_with_their_paths() {
        let msg = issues_of(
            r#"
[track]
segments = [
  { length_m = 0.0, gradient_permille = 0.0 },
  { length_m = -5.0, gradient_permille = 0.0 },
  { length_m = 100.0, gradient_permille = 0.0, curve_radius_m = 0.0 },
  { length_m = 100.0, gradient_permille = 0.0, curve_radius_m = -300.0 },
  { length_m = nan, gradient_permille = 0.0, curve_radius_m = nan },
]
"#,
        );
        for expected in [
            "track.segments[0].length_m: must be > 0, got 0",
            "track.segments[1].length_m: must be > 0, got -5",
            "track.segments[2].curve_radius_m: must be >= 100 m (omit it for straight track), got 0",
            "track.segments[3].curve_radius_m: must be >= 100 m (omit it for straight track), got -300",
            "track.segments[4].length_m: must be a finite number, got NaN",
            "track.segments[4].curve_radius_m: must be a finite number, got NaN",
        ] {
            assert!(msg.contains(expected), "missing {expected:?} in\n{msg}");
        }
    }

    #[test]
    fn a_transition_too_short_for_its_cant_ramp_is_refused() {
        // 100 mm over 30 m is 3.3 mm/m; 1:400 needs 40 m.
        let text = CURVE_WITH_TRANSITIONS.replacen("length_m = 80.0", "length_m = 30.0", 1);
        let msg = issues_of(&text);
        assert!(
            msg.starts_with("track.segments[1].length_m: the cant changes by 100 mm along the transition: it needs at least 40 m"),
            "{msg}"
        );
        assert_eq!(
            issues_of(&CURVE_WITH_TRANSITIONS.replacen("length_m = 80.0", "length_m = 40.0", 1)),
            ""
        );
        let text = CURVE_WITH_TRANSITIONS.replacen("length_m = 80.0", "length_m = 2500.0", 1);
        let msg = issues_of(&text);
        assert!(
            msg.starts_with("track.segments[1].length_m: transition length must be in (0, 2000] m"),
            "{msg}"
        );
    }

    #[test]
    fn gauge_and_rail_centres_must_be_plausible() {
        let msg = issues_of("[track]\ngauge_mm = 3000\nrail_centre_distance_mm = 1400");
        assert!(
            msg.contains("track.gauge_mm: track gauge must be in [600, 1700] mm"),
            "{msg}"
        );
        assert!(
            msg.contains("track.rail_centre_distance_mm: must be in (3000, 3150] mm"),
            "{msg}"
        );
        assert_eq!(
            issues_of("[track]\ngauge_mm = 1520\nrail_centre_distance_mm = 1600"),
            ""
        );
    }

    #[test]
    fn irregularity_settings_are_checked() {
        let msg = issues_of("[track.irregularities]\nspectrum = \"erri_medium\"");
        assert!(
            msg.starts_with("track.irregularities.spectrum: unknown variant `erri_medium`"),
            "{msg}"
        );
        let msg = issues_of("[track.irregularities]\nspectrum = \"fra_4\"\nwavelength_min_m = 90");
        assert!(msg.contains("track.irregularities.wavelength_min_m: must be below wavelength_max_m (80 m), got 90"), "{msg}");
        let msg = issues_of("[track.irregularities]\nspectrum = \"erri_low\"\nstep_m = 0.2");
        assert!(
            msg.contains("track.irregularities.step_m: the step 0.2 m must be > 0 and at most 1/4"),
            "{msg}"
        );
        let msg = issues_of("[track.irregularities]\nseed = 3");
        assert!(
            msg.contains("track.irregularities: needs `file` or `spectrum`"),
            "{msg}"
        );
        let msg = issues_of("[track.irregularities]\nfile = \"/nonexistent/irr.csv\"\nseed = 3");
        assert!(
            msg.contains("track.irregularities.seed: applies to a spectrum only"),
            "{msg}"
        );
        assert!(
            msg.contains(
                "track.irregularities.file: irregularity file /nonexistent/irr.csv: cannot read it"
            ),
            "{msg}"
        );
        assert_eq!(
            issues_of("[track.irregularities]\nspectrum = \"erri_high\"\nseed = 7"),
            ""
        );
    }

    #[test]
    fn an_irregularity_file_is_found_beside_the_scenario_and_its_errors_name_line_and_column() {
        let dir = std::env::temp_dir().join(format!("tractive-track-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let scenario = dir.join("s.toml");
        std::fs::write(&scenario, "[track.irregularities]\nfile = \"irr.csv\"\n").unwrap();
        let csv = dir.join("irr.csv");
        let head = "chainage_m,alignment_mm,level_mm,cross_level_mm,gauge_mm\n";
        std::fs::write(&csv, format!("{head}0,0,0,0,0\n10,1,1,1,1\n")).unwrap();
        let s = Scenario::load(Some(&scenario), &[]).expect("the file beside the scenario");
        let file = s
            .track
            .irregularities
            .as_ref()
            .unwrap()
            .file
            .clone()
            .unwrap();
        assert_eq!(
            std::path::Path::new(&file),
            csv,
            "stored joined to the scenario's directory"
        );
        std::fs::write(&csv, format!("{head}0,0,0,0,0\n10,1,1,1,1\n5,1,1,1,1\n")).unwrap();
        let e = Scenario::load(Some(&scenario), &[])
            .unwrap_err()
            .to_string();
        assert!(
            e.contains(&format!(
                "{}, line 4, column 1 (chainage_m): 5 m does not increase",
                csv.display()
            )),
            "{e}"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
