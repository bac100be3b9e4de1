//! Turning a curve into the strokes actually drawn: one polyline, or the dashes of a dashed
//! line, optionally split into single segments.
//!
//! Why split: plotters' raster backend turns a thick polyline into one polygon whose inner
//! corner at a sharp fold (the up-down zig-zag that min/max decimation of a noisy signal
//! produces) is the intersection of two nearly parallel edges and shoots far outside the plot.
//! Drawn segment by segment, each thick line is a small quadrilateral and stays put.

use super::legend::PixelMap;

/// Pixel lengths closer than this count as equal, so rounding never leaves a sliver dash.
const LENGTH_TOLERANCE: f64 = 1e-9;

/// How strokes are handed to the backend.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Joins {
    /// Whole polylines (vector output renders their joins properly).
    Joined,
    /// Two-point segments (raster output, see the module documentation).
    Separate,
}

/// Splits the polyline `points` (data coordinates) into dashes `dash` pixels long with `gap`
/// pixels between them, measured along the line as it appears on screen.
pub fn dashes(points: &[(f64, f64)], map: PixelMap, dash: f64, gap: f64) -> Vec<Vec<(f64, f64)>> {
    let mut strokes = Vec::new();
    let Some(&first) = points.first() else {
        return strokes;
    };
    let mut current = vec![first];
    let mut drawing = true;
    // Pixel length still to go in the current dash or gap.
    let mut left = dash;
    for pair in points.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        let (pa, pb) = (map.to_pixel(a), map.to_pixel(b));
        let length = (pb.0 - pa.0).hypot(pb.1 - pa.1);
        if !length.is_finite() {
            continue;
        }
        // Pixels already walked along this segment.
        let mut at = 0.0;
        while length - at > left + LENGTH_TOLERANCE {
            at += left;
            let f = at / length;
            current.push((a.0 + f * (b.0 - a.0), a.1 + f * (b.1 - a.1)));
            if drawing {
                strokes.push(std::mem::take(&mut current));
                left = gap;
            } else {
                left = dash;
            }
            drawing = !drawing;
        }
        left -= length - at;
        if drawing {
            current.push(b);
        }
    }
    if drawing && current.len() > 1 {
        strokes.push(current);
    }
    strokes
}

/// The point lists to draw for `strokes` under `joins`.
pub fn pieces(strokes: Vec<Vec<(f64, f64)>>, joins: Joins) -> Vec<Vec<(f64, f64)>> {
    match joins {
        Joins::Joined => strokes,
        Joins::Separate => strokes
            .iter()
            .flat_map(|stroke| stroke.windows(2).map(<[(f64, f64)]>::to_vec))
            .collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One data unit per pixel.
    const MAP: PixelMap = PixelMap {
        x_range: (0.0, 100.0),
        y_range: (0.0, 100.0),
        size: (100, 100),
    };

    fn assert_strokes(strokes: &[Vec<(f64, f64)>], expected: &[&[(f64, f64)]]) {
        assert_eq!(strokes.len(), expected.len(), "{strokes:?}");
        for (stroke, want) in strokes.iter().zip(expected) {
            assert_eq!(stroke.len(), want.len(), "{strokes:?}");
            for (p, q) in stroke.iter().zip(*want) {
                assert!(
                    (p.0 - q.0).abs() < 1e-9 && (p.1 - q.1).abs() < 1e-9,
                    "{strokes:?}"
                );
            }
        }
    }

    #[test]
    fn dashes_alternate_along_the_screen_length() {
        // 30 px: dash 0–10, gap 10–15, dash 15–25, gap 25–30 ending exactly at the line's end.
        let strokes = dashes(&[(0.0, 50.0), (30.0, 50.0)], MAP, 10.0, 5.0);
        assert_strokes(
            &strokes,
            &[&[(0.0, 50.0), (10.0, 50.0)], &[(15.0, 50.0), (25.0, 50.0)]],
        );
    }

    #[test]
    fn dashes_follow_corners() {
        // 6 px right then 6 px down the screen: the first 10 px dash turns the corner.
        let strokes = dashes(&[(0.0, 50.0), (6.0, 50.0), (6.0, 44.0)], MAP, 10.0, 100.0);
        assert_strokes(&strokes, &[&[(0.0, 50.0), (6.0, 50.0), (6.0, 46.0)]]);
    }

    #[test]
    fn dashes_measure_pixels_not_data_units() {
        // x is stretched tenfold on screen: 3 data units are 30 px.
        let stretched = PixelMap {
            x_range: (0.0, 10.0),
            ..MAP
        };
        let strokes = dashes(&[(0.0, 50.0), (3.0, 50.0)], stretched, 10.0, 5.0);
        assert_strokes(
            &strokes,
            &[&[(0.0, 50.0), (1.0, 50.0)], &[(1.5, 50.0), (2.5, 50.0)]],
        );
    }

    #[test]
    fn separate_pieces_are_single_segments_covering_the_stroke() {
        let stroke = vec![(0.0, 0.0), (1.0, 5.0), (2.0, -5.0), (3.0, 0.0)];
        let pieces = pieces(vec![stroke.clone()], Joins::Separate);
        assert_eq!(pieces.len(), 3);
        assert!(pieces.iter().all(|p| p.len() == 2));
        assert_eq!(pieces[1], vec![stroke[1], stroke[2]]);
        assert_eq!(
            super::pieces(vec![stroke.clone()], Joins::Joined),
            vec![stroke]
        );
    }
}
