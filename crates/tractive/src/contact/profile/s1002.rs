//! S1002 wheel profile (EN 13715) generated from its piecewise definition \[pub\].
//!
//! Sections A–H of the reference sheet (`contact.md`), with y from the tape circle, positive
//! towards the field side, and z the radius increase; the definition is in mm, the profile
//! evaluates the same functions in metres exactly (no interpolation).

use super::curve::{Profile, ProfileKind};
use super::error::{Problem, ProfileError};
use super::segment::{Piecewise, Segment};

/// Millimetre in metres.
const MM: f64 = 1e-3;

/// Section bounds of the definition, increasing y (mm) \[pub\]: H|G|F|E|D|C|B|A.
pub const SECTION_BOUNDS_MM: [f64; 9] = [
    -70.0,
    -62.764705882,
    -49.662510381,
    -39.764473993,
    -38.426669071,
    -35.0,
    -26.0,
    32.15796,
    60.0,
];

/// Section B polynomial coefficients, lowest power first (mm) \[pub\].
const B_MM: [f64; 9] = [
    0.0,
    -3.358537058e-2,
    1.565681624e-3,
    -2.810427944e-5,
    5.844240864e-8,
    -1.562379023e-8,
    5.309217349e-15,
    -5.957839843e-12,
    2.646656573e-13,
];

/// Section C polynomial coefficients, lowest power first (mm) \[pub\].
const C_MM: [f64; 8] = [
    -4.320221063e3,
    -1.038384026e3,
    -1.065501873e2,
    -6.051367875,
    -2.054332446e-1,
    -4.169739389e-3,
    -4.687195829e-5,
    -2.252755540e-7,
];

/// Lateral extent of the generated S1002 (m), within the definition's −70…60 mm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct S1002Params {
    /// Flange-back end (m); the definition starts at −0.070 \[pub\].
    pub flange_back: f64,
    /// Field-side end (m); the definition ends at 0.060 \[pub\].
    pub field_side: f64,
}

impl Default for S1002Params {
    fn default() -> Self {
        Self {
            flange_back: SECTION_BOUNDS_MM[0] * MM,
            field_side: SECTION_BOUNDS_MM[8] * MM,
        }
    }
}

/// S1002 section formula in mm: z(y) for section index 0 = H … 7 = A \[pub\].
fn section_mm(index: usize) -> Segment {
    let arc = |yc: f64, zc: f64, r: f64, upper: bool| Segment::Arc {
        yc: yc * MM,
        zc: zc * MM,
        r: r * MM,
        upper,
    };
    // Polynomial in mm, z_mm = Σ cᵢ y_mmⁱ, turned into metres: cᵢ·1000^(i−1).
    let poly = |c: &[f64]| Segment::Polynomial {
        coeffs: c
            .iter()
            .enumerate()
            .map(|(i, &ci)| ci * 1e3f64.powi(i as i32 - 1))
            .collect(),
    };
    let line = |z0: f64, slope: f64| Segment::Line {
        y0: 0.0,
        z0: z0 * MM,
        slope,
    };
    match index {
        0 => arc(-49.5, 9.519259302, 20.5, true),
        1 => arc(-55.0, 16.0, 12.0, true),
        2 => arc(-58.558326413, 8.834924130, 20.0, true),
        3 => line(-93.576667419, -2.747477419),
        4 => arc(-26.210665, 16.446, 13.0, false),
        5 => poly(&C_MM),
        6 => poly(&B_MM),
        _ => line(1.364323640, -0.066666667),
    }
}

/// Generates the S1002 wheel profile over `params`' range (Profile with exact sections).
pub fn wheel(params: &S1002Params) -> Result<Profile, ProfileError> {
    let lo = SECTION_BOUNDS_MM[0] * MM;
    let hi = SECTION_BOUNDS_MM[8] * MM;
    let (a, b) = (params.flange_back, params.field_side);
    if !(a.is_finite() && b.is_finite() && lo <= a && a < b && b <= hi && b - a >= 0.005) {
        return Err(ProfileError::Points {
            index: 0,
            problem: Problem::Parameter(format!(
                "S1002 range [{a}, {b}] m must lie within [{lo}, {hi}] m and span at least 5 mm"
            )),
        });
    }
    let mut bounds = vec![a];
    let mut segments = Vec::new();
    for i in 0..8 {
        let (s0, s1) = (SECTION_BOUNDS_MM[i] * MM, SECTION_BOUNDS_MM[i + 1] * MM);
        if s1 <= a || s0 >= b {
            continue;
        }
        segments.push(section_mm(i));
        bounds.push(s1.min(b));
    }
    Ok(Profile::from_piecewise(
        ProfileKind::Wheel,
        Piecewise::new(bounds, segments),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The definition evaluated literally in mm, independent of the segment code.
    fn definition_mm(y: f64) -> f64 {
        let poly = |c: &[f64]| c.iter().rev().fold(0.0, |acc, &k| acc * y + k);
        if y >= 32.15796 {
            1.364323640 - 0.066666667 * y
        } else if y >= -26.0 {
            poly(&B_MM)
        } else if y >= -35.0 {
            poly(&C_MM)
        } else if y >= -38.426669071 {
            16.446 - (169.0 - (y + 26.210665).powi(2)).sqrt()
        } else if y >= -39.764473993 {
            -93.576667419 - 2.747477419 * y
        } else if y >= -49.662510381 {
            8.834924130 + (400.0 - (y + 58.558326413).powi(2)).sqrt()
        } else if y >= -62.764705882 {
            16.0 + (144.0 - (y + 55.0).powi(2)).sqrt()
        } else {
            9.519259302 + (20.5f64.powi(2) - (y + 49.5).powi(2)).max(0.0).sqrt()
        }
    }

    #[test]
    fn matches_the_piecewise_definition_within_10_micrometres_everywhere() {
        let w = wheel(&S1002Params::default()).unwrap();
        let mut ys: Vec<f64> = (0..=130_000).map(|i| -70.0 + i as f64 * 0.001).collect();
        for b in SECTION_BOUNDS_MM {
            ys.extend([b - 1e-7, b, b + 1e-7]);
        }
        let mut worst = 0.0f64;
        for y in ys.into_iter().filter(|y| (-70.0..=60.0).contains(y)) {
            let d = (w.value(y * MM) / MM - definition_mm(y)).abs();
            worst = worst.max(d);
        }
        // The only differences are the section joins (definition continuous to ~1e-4 mm).
        assert!(worst < 0.01, "max deviation {worst} mm");
    }

    #[test]
    fn sections_join_continuously_in_value_and_slope() {
        let w = wheel(&S1002Params::default()).unwrap();
        for (i, &b) in SECTION_BOUNDS_MM[1..8].iter().enumerate() {
            let left = section_mm(i).sample(b * MM);
            let right = section_mm(i + 1).sample(b * MM);
            assert!((left.z - right.z).abs() < 2e-4 * MM, "value jump at {b} mm");
            assert!(
                (left.slope - right.slope).abs() < 1e-4,
                "slope jump at {b} mm"
            );
            assert_eq!(w.breakpoints()[i + 1], b * MM);
        }
    }

    #[test]
    fn flange_is_28_mm_high_at_its_tip_and_tread_slopes_1_in_15() {
        let w = wheel(&S1002Params::default()).unwrap();
        let (tip, _) = (-700..-300)
            .map(|i| {
                let y = i as f64 * 0.1 * MM;
                (w.value(y), y)
            })
            .fold((f64::MIN, 0.0), |a, b| if b.0 > a.0 { b } else { a });
        assert!((tip / MM - 28.0).abs() < 0.01, "flange tip {} mm", tip / MM);
        assert!((w.slope(0.045) + 1.0 / 15.0).abs() < 1e-8);
        assert!(w.value(0.0).abs() < 1e-12);
    }

    #[test]
    fn truncated_range_keeps_the_same_curve() {
        let p = S1002Params {
            flange_back: -0.050,
            field_side: 0.040,
        };
        let w = wheel(&p).unwrap();
        let full = wheel(&S1002Params::default()).unwrap();
        assert_eq!(w.y_range(), (-0.050, 0.040));
        for y in [-0.0499, -0.03, 0.0, 0.035] {
            assert_eq!(w.value(y), full.value(y));
        }
        assert!(wheel(&S1002Params {
            flange_back: -0.08,
            field_side: 0.06
        })
        .is_err());
    }
}
