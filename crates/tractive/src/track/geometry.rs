//! The track geometry a multibody vehicle runs on in its track-following frame: the layout
//! (curvature, cant, gradient, heading, position) and the irregularities of the rails at every
//! chainage, with their derivatives along it, plus the gauge and rail inclination as data.
//!
//! Conventions (see [`super::layout`] and [`super::irregularity`]): track axes x forward,
//! y left, z up; curvature positive to the left; the cant angle is the roll of the track plane
//! about x, positive lifting the left rail (a left curve with superelevation has it negative).
//! A body moving at speed v along the track sees each rate times v.
//!
//! ```
//! use tractive::scenario::Scenario;
//! use tractive::track::geometry::TrackGeometry;
//!
//! let text = r#"
//! [track]
//! segments = [
//!   { length_m = 100.0, gradient_permille = 0.0 },
//!   { length_m = 60.0, gradient_permille = 0.0, transition = "clothoid" },
//!   { length_m = 300.0, gradient_permille = 0.0, curve_radius_m = 600.0, cant_mm = 100.0 },
//! ]
//! [track.irregularities]
//! spectrum = "erri_low"
//! "#;
//! let scenario = Scenario::from_sources(Some(("example".into(), text)), &[])?;
//! let track = TrackGeometry::from_scenario(&scenario.track)?;
//! let p = track.at(130.0); // halfway along the clothoid
//! assert!((p.curvature - 0.5 / 600.0).abs() < 1e-15);
//! assert!(p.cant_angle < 0.0); // a left curve lifts the right rail
//! let v = 20.0; // m/s: the roll rate of the track frame is v·φ'
//! let roll_rate = v * p.cant_rate;
//! assert!(roll_rate < 0.0);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use super::irregularity::{Irregularities, Irregularity, IrregularityError};
use super::layout::Layout;
use crate::contact::profile::{Inclination, TrackGauge};
use crate::scenario::{self, RailInclination};

/// Why a scenario's track geometry cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TrackError {
    /// The irregularities (file or spectrum) are unusable.
    #[error("track.irregularities: {0}")]
    Irregularities(#[from] IrregularityError),
}

/// Everything the track is at one chainage.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackPoint {
    /// Curvature κ, 1/m (+ left).
    pub curvature: f64,
    /// dκ/ds, 1/m².
    pub curvature_rate: f64,
    /// Cant angle φ, rad: roll of the track plane about x (+ lifts the left rail).
    pub cant_angle: f64,
    /// dφ/ds, rad/m.
    pub cant_rate: f64,
    /// Signed superelevation u = e·sin φ, height of the left rail over the right one, m.
    pub superelevation: f64,
    /// Rise per length (positive uphill).
    pub gradient: f64,
    /// Heading θ = ∫κ ds from the start of the track, rad (planar).
    pub heading: f64,
    /// Planar X, Y of the centre line, m (the start of the track at the origin, heading along X).
    pub position: [f64; 2],
    /// Irregularities of the rails in the track frame and their d/ds; zero when none given.
    pub irregularity: Irregularity,
}

/// A run's track geometry, built once: `at(s)` is a binary search and closed forms.
#[derive(Debug, Clone, PartialEq)]
pub struct TrackGeometry {
    layout: Layout,
    irregularities: Option<Irregularities>,
    gauge: TrackGauge,
}

impl TrackGeometry {
    /// The geometry of a scenario's `[track]`: reads the irregularity file or draws the
    /// spectrum over the track's chainages.
    pub fn from_scenario(track: &scenario::Track) -> Result<TrackGeometry, TrackError> {
        let layout = Layout::from_scenario(track);
        let irregularities = track
            .irregularities
            .as_ref()
            .map(|source| {
                Irregularities::from_source(
                    source,
                    layout.start_m(),
                    layout.end_m(),
                    layout.rail_centre_distance(),
                )
            })
            .transpose()?;
        let inclination = match track.rail_inclination {
            RailInclination::OneIn40 => Inclination::OneIn40,
            RailInclination::OneIn20 => Inclination::OneIn20,
            RailInclination::Upright => Inclination::None,
        };
        let gauge = TrackGauge {
            gauge: track.gauge_mm / 1000.0,
            inclination,
            ..TrackGauge::default()
        };
        Ok(TrackGeometry {
            layout,
            irregularities,
            gauge,
        })
    }

    /// The track at chainage `s`, m.
    pub fn at(&self, s: f64) -> TrackPoint {
        let p = self.layout.at(s);
        TrackPoint {
            curvature: p.curvature,
            curvature_rate: p.curvature_rate,
            cant_angle: p.cant_angle,
            cant_rate: p.cant_rate,
            superelevation: p.superelevation,
            gradient: p.gradient,
            heading: p.heading,
            position: p.position,
            irregularity: self
                .irregularities
                .as_ref()
                .map_or_else(Irregularity::default, |i| i.at(s)),
        }
    }

    /// The layout alone.
    pub fn layout(&self) -> &Layout {
        &self.layout
    }

    /// The irregularity samples, when the scenario has any (to write them with
    /// [`super::irregularity::csv::write`]).
    pub fn irregularities(&self) -> Option<&Irregularities> {
        self.irregularities.as_ref()
    }

    /// Gauge, its measuring depth and the rail inclination, as the contact code takes them.
    pub fn gauge(&self) -> TrackGauge {
        self.gauge
    }

    /// Distance between the rail centres, over which cant and cross-level are measured, m.
    pub fn rail_centre_distance(&self) -> f64 {
        self.layout.rail_centre_distance()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::Scenario;

    fn geometry(text: &str) -> TrackGeometry {
        let s = Scenario::from_sources(Some(("t".into(), text)), &[]).unwrap();
        TrackGeometry::from_scenario(&s.track).unwrap()
    }

    #[test]
    fn the_geometry_joins_layout_irregularities_and_rail_data() {
        let g = geometry(
            r#"
[track]
start_m = 20.0
rail_inclination = "1:20"
segments = [
  { length_m = 100.0, gradient_permille = 4.0 },
  { length_m = 60.0, gradient_permille = 4.0, transition = "clothoid" },
  { length_m = 200.0, gradient_permille = 4.0, curve_radius_m = 600.0, cant_mm = 100.0 },
]
[track.irregularities]
spectrum = "erri_low"
seed = 5
"#,
        );
        let p = g.at(250.0);
        assert!((p.curvature - 1.0 / 600.0).abs() < 1e-15);
        assert!(
            (p.cant_angle + (0.1_f64 / 1.5).asin()).abs() < 1e-15,
            "left curve: negative"
        );
        assert!((p.superelevation + 0.1).abs() < 1e-15);
        assert_eq!(p.gradient, 0.004);
        assert_ne!(p.irregularity, Irregularity::default());
        assert_eq!(g.gauge().inclination, Inclination::OneIn20);
        assert_eq!(g.gauge().gauge, 1.435);
        assert_eq!(g.rail_centre_distance(), 1.5);
        // The drawn samples cover the whole track.
        let irr = g.irregularities().unwrap();
        assert_eq!(irr.chainage()[0], 20.0);
        assert!(*irr.chainage().last().unwrap() >= 380.0);
        // Without irregularities they are zero.
        let flat = geometry("[track]\nstart_m = 0.0");
        assert_eq!(flat.at(5.0).irregularity, Irregularity::default());
        assert!(flat.irregularities().is_none());
    }

    #[test]
    fn a_geometry_is_shared_between_threads() {
        fn shareable<T: Send + Sync + Clone + std::fmt::Debug>() {}
        shareable::<TrackGeometry>();
        let mut track = Scenario::eu07_default().unwrap().track;
        track.irregularities = Some(scenario::IrregularitySource {
            file: Some("/nonexistent/irr.csv".into()),
            spectrum: None,
            seed: None,
            wavelength_min_m: None,
            wavelength_max_m: None,
            step_m: None,
        });
        let e = TrackGeometry::from_scenario(&track)
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("track.irregularities: irregularity file /nonexistent/irr.csv"),
            "{e}"
        );
    }
}
