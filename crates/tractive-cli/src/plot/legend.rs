//! Legend placement: the corner (or edge middle) of the plot where the legend box hides the
//! fewest drawn curve pixels.

/// Gap between the legend box and the plot border in pixels.
const INSET: i32 = 6;
/// Step along curve segments when testing them against a legend box, in pixels.
const PROBE_STEP: f64 = 3.0;

/// Maps data coordinates onto the pixels of a plot area.
#[derive(Debug, Clone, Copy)]
pub struct PixelMap {
    /// Data x range.
    pub x_range: (f64, f64),
    /// Data y range.
    pub y_range: (f64, f64),
    /// Plot area width and height in pixels.
    pub size: (i32, i32),
}

impl PixelMap {
    /// Pixel position of a data point, relative to the plot area's top-left corner.
    pub fn to_pixel(self, (x, y): (f64, f64)) -> (f64, f64) {
        let (w, h) = (f64::from(self.size.0), f64::from(self.size.1));
        let fx = (x - self.x_range.0) / (self.x_range.1 - self.x_range.0);
        let fy = (self.y_range.1 - y) / (self.y_range.1 - self.y_range.0);
        (fx * w, fy * h)
    }
}

/// Top-left corner, in plot-area pixels, for a legend box of `box_size` pixels that covers the
/// fewest sampled points of `curves` (polylines in data coordinates). Candidates in order of
/// preference: upper right, upper left, lower right, lower left, upper middle, lower middle.
pub fn place_legend(map: PixelMap, box_size: (i32, i32), curves: &[Vec<(f64, f64)>]) -> (i32, i32) {
    let (w, h) = map.size;
    let (bw, bh) = box_size;
    let right = (w - bw - INSET).max(0);
    let middle = ((w - bw) / 2).max(0);
    let lower = (h - bh - INSET).max(0);
    let candidates = [
        (right, INSET),
        (INSET, INSET),
        (right, lower),
        (INSET, lower),
        (middle, INSET),
        (middle, lower),
    ];
    let mut hidden = [0usize; 6];
    for curve in curves {
        let pixels: Vec<(f64, f64)> = curve.iter().map(|&p| map.to_pixel(p)).collect();
        for_each_probe(&pixels, |(px, py)| {
            for (count, &(cx, cy)) in hidden.iter_mut().zip(&candidates) {
                let inside_x = px >= f64::from(cx) && px <= f64::from(cx + bw);
                let inside_y = py >= f64::from(cy) && py <= f64::from(cy + bh);
                if inside_x && inside_y {
                    *count += 1;
                }
            }
        });
    }
    let mut best = 0;
    for (index, &count) in hidden.iter().enumerate() {
        if count < hidden[best] {
            best = index;
        }
    }
    candidates[best]
}

/// Calls `probe` at every vertex of a pixel polyline and at points spaced about `PROBE_STEP`
/// apart along its segments, so that segments crossing a box without a vertex in it count too.
fn for_each_probe<F: FnMut((f64, f64))>(pixels: &[(f64, f64)], mut probe: F) {
    if let Some(&first) = pixels.first() {
        probe(first);
    }
    for pair in pixels.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        let length = (b.0 - a.0).hypot(b.1 - a.1);
        // Bounded by the plot diagonal for on-screen segments; clamp for far-off points.
        let steps = (length / PROBE_STEP).ceil().clamp(1.0, 10_000.0) as usize;
        for step in 1..=steps {
            let f = step as f64 / steps as f64;
            probe((a.0 + f * (b.0 - a.0), a.1 + f * (b.1 - a.1)));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MAP: PixelMap = PixelMap {
        x_range: (0.0, 100.0),
        y_range: (0.0, 100.0),
        size: (1000, 500),
    };

    #[test]
    fn rising_line_leaves_upper_left_free() {
        let line = vec![(0.0, 0.0), (100.0, 100.0)];
        assert_eq!(place_legend(MAP, (200, 80), &[line]), (INSET, INSET));
    }

    #[test]
    fn falling_line_leaves_upper_right_free() {
        let line = vec![(0.0, 100.0), (100.0, 0.0)];
        assert_eq!(
            place_legend(MAP, (200, 80), &[line]),
            (1000 - 200 - INSET, INSET)
        );
    }

    #[test]
    fn segment_crossing_a_box_without_vertices_inside_counts() {
        // A high horizontal line with vertices only at the ends crosses both upper corners.
        let line = vec![(0.0, 95.0), (100.0, 95.0)];
        assert_eq!(
            place_legend(MAP, (200, 80), &[line]),
            (1000 - 200 - INSET, 500 - 80 - INSET)
        );
    }
}
