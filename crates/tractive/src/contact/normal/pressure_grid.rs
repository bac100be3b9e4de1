//! The normal pressure of a patch sampled element by element, in the contact plane (x rolling
//! direction, y lateral): strip-wise p(x, y_j) = p_j√(1 − x²/a_j²) on the strips of a
//! semi-Hertzian patch ([`super::semi_hertz`]) or of Hertz's ellipse cut into strips
//! ([`ellipse_strips`]), where it is p = p₀√(1 − x²/a² − y²/b²).

use super::semi_hertz::PatchStrip;

/// One element of a pressure grid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PressureElement {
    /// x of the element centre (m).
    pub x: f64,
    /// y of the element centre, that of its strip (m).
    pub y: f64,
    /// Length along x (m).
    pub length: f64,
    /// Width along y (m).
    pub width: f64,
    /// Pressure at the centre (Pa).
    pub pressure: f64,
}

/// Hertz's ellipse of semi-axes `a` (along x), `b` (m) and peak `p0` (Pa) cut into `count`
/// strips of width 2b/count at y_j = b v_j, v_j = −1 + (j + ½)·2/count: half-length
/// a_j = a√(1 − v_j²) and centre pressure p_j = p₀√(1 − v_j²), so that p_j√(1 − x²/a_j²) =
/// p₀√(1 − x²/a² − y_j²/b²) (m, m, Pa).
pub fn ellipse_strips(a: f64, b: f64, p0: f64, count: usize) -> Vec<PatchStrip> {
    let count = count.max(1);
    let dv = 2.0 / count as f64;
    (0..count)
        .map(|j| {
            let v = -1.0 + (j as f64 + 0.5) * dv;
            let root = ((1.0 - v) * (1.0 + v)).sqrt();
            PatchStrip {
                lateral: b * v,
                width: b * dv,
                half_length: a * root,
                peak_pressure: p0 * root,
                source: j,
            }
        })
        .collect()
}

/// The pressure p = p_j√(1 − x_i²/a_j²) (Pa) at the centres x_i = a_j(1 − (i + ½)·2/n) of
/// `elements` (n) equal elements along each strip; Σ p·length·width approximates the normal
/// force N = Σ_j w_j p_j πa_j/2 (N). With odd counts on an ellipse the centre element is at
/// (0, 0) and carries p₀.
pub fn pressure_grid(strips: &[PatchStrip], elements: usize) -> Vec<PressureElement> {
    let n = elements.max(1);
    let du = 2.0 / n as f64;
    strips
        .iter()
        .flat_map(|s| {
            (0..n).map(move |i| {
                let u = 1.0 - (i as f64 + 0.5) * du;
                PressureElement {
                    x: s.half_length * u,
                    y: s.lateral,
                    length: s.half_length * du,
                    width: s.width,
                    pressure: s.peak_pressure * ((1.0 - u) * (1.0 + u)).sqrt(),
                }
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::normal::{HertzEllipse, Material};

    #[test]
    fn a_hertz_pressure_grid_integrates_to_the_normal_force_and_peaks_at_p0() {
        let material = Material::steel();
        for (curv_a, curv_b) in [(1.087, 1.0 / 0.6), (1.087, 40.0), (2.0, 0.4)] {
            let n = 80e3;
            let e = HertzEllipse::from_curvatures(curv_a, curv_b, n, &material).unwrap();
            let grid = pressure_grid(&ellipse_strips(e.a, e.b, e.max_pressure, 201), 201);
            let force: f64 = grid.iter().map(|g| g.pressure * g.length * g.width).sum();
            assert!((force / n - 1.0).abs() < 0.01, "{curv_a} {curv_b}: {force}");
            let max = grid.iter().map(|g| g.pressure).fold(0.0, f64::max);
            assert!((max / e.max_pressure - 1.0).abs() < 1e-12, "{max}");
            let centre = grid
                .iter()
                .find(|g| g.pressure == max)
                .map(|g| (g.x, g.y))
                .unwrap();
            assert!(
                centre.0.abs() < 1e-15 && centre.1.abs() < 1e-15,
                "{centre:?}"
            );
            // Every element lies inside the ellipse.
            assert!(grid
                .iter()
                .all(|g| (g.x / e.a).powi(2) + (g.y / e.b).powi(2) < 1.0));
        }
    }
}
