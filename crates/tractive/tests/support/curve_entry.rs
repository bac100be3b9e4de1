//! A track for the curve tests: a straight, a clothoid with its cant ramp, and a left-hand
//! curve of 1000 m.

/// `[[track.segments]]` of `straight_m` of straight track, a `clothoid_m` clothoid and 1000 m of
/// left-hand curve of `radius_m` with `cant_mm` of cant, all level.
pub fn curve_entry(straight_m: f64, clothoid_m: f64, radius_m: f64, cant_mm: f64) -> String {
    format!(
        "[[track.segments]]
length_m = {straight_m:?}
gradient_permille = 0.0
[[track.segments]]
length_m = {clothoid_m:?}
gradient_permille = 0.0
transition = \"clothoid\"
[[track.segments]]
length_m = 1000.0
gradient_permille = 0.0
curve_radius_m = {radius_m:?}
curve_hand = \"left\"
cant_mm = {cant_mm:?}
"
    )
}
