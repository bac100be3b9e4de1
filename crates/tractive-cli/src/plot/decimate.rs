//! Pixel-column decimation: reduces a long curve to the few points that can differ on screen.
//!
//! Consecutive samples falling into the same pixel column form a run; each run is replaced by
//! its first, lowest, highest and last sample, in their original order. The drawn polyline then
//! covers exactly the same pixels' vertical extent as the full curve, so spikes and extremes are
//! never lost. Curves whose x is not monotonic (e.g. effort against speed) simply form more runs.

/// A sample kept by the decimation, remembered with its position in the input.
#[derive(Debug, Clone, Copy)]
struct Kept {
    index: usize,
    point: (f64, f64),
}

/// The four representatives of one run of samples in one pixel column.
#[derive(Debug, Clone, Copy)]
struct Run {
    column: i64,
    first: Kept,
    low: Kept,
    high: Kept,
    last: Kept,
}

impl Run {
    fn start(column: i64, kept: Kept) -> Run {
        Run {
            column,
            first: kept,
            low: kept,
            high: kept,
            last: kept,
        }
    }

    fn add(&mut self, kept: Kept) {
        if kept.point.1 < self.low.point.1 {
            self.low = kept;
        }
        if kept.point.1 > self.high.point.1 {
            self.high = kept;
        }
        self.last = kept;
    }

    fn emit(&self, out: &mut Vec<(f64, f64)>) {
        let (a, b) = if self.low.index <= self.high.index {
            (self.low, self.high)
        } else {
            (self.high, self.low)
        };
        let mut previous = None;
        for kept in [self.first, a, b, self.last] {
            if previous != Some(kept.index) {
                out.push(kept.point);
                previous = Some(kept.index);
            }
        }
    }
}

/// Decimates `points` for a plot whose x range `x_range` spans `columns` pixel columns.
///
/// Points with a non-finite coordinate are dropped. The result is a subsequence of the finite
/// input points, at most four per run of samples sharing a pixel column.
pub fn decimate<I>(points: I, x_range: (f64, f64), columns: usize) -> Vec<(f64, f64)>
where
    I: IntoIterator<Item = (f64, f64)>,
{
    let (x0, x1) = x_range;
    let span = x1 - x0;
    let scale = if span > 0.0 && span.is_finite() {
        columns.max(1) as f64 / span
    } else {
        0.0
    };
    let mut out = Vec::new();
    let mut run: Option<Run> = None;
    for (index, point) in points.into_iter().enumerate() {
        if !(point.0.is_finite() && point.1.is_finite()) {
            continue;
        }
        // Saturating float-to-int conversion: far-off points share the edge columns.
        let column = ((point.0 - x0) * scale).floor() as i64;
        let kept = Kept { index, point };
        match &mut run {
            Some(current) if current.column == column => current.add(kept),
            _ => {
                if let Some(done) = run.replace(Run::start(column, kept)) {
                    done.emit(&mut out);
                }
            }
        }
    }
    if let Some(done) = run {
        done.emit(&mut out);
    }
    out
}

/// Turns samples of a piecewise-constant signal into the corners of its staircase: each value
/// is held until the next sample's x.
pub fn staircase(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(points.len() * 2);
    for pair in points.windows(2) {
        out.push(pair[0]);
        out.push((pair[1].0, pair[0].1));
    }
    if let Some(&last) = points.last() {
        out.push(last);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn extremes(points: &[(f64, f64)]) -> (f64, f64) {
        points
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(p.1), hi.max(p.1))
            })
    }

    #[test]
    fn keeps_single_sample_spikes_and_end_points() {
        let n = 200_000;
        let mut points: Vec<(f64, f64)> = (0..n)
            .map(|i| {
                let t = i as f64 * 1e-3;
                (t, (t * 3.0).sin())
            })
            .collect();
        points[12_345].1 = 100.0;
        points[150_001].1 = -80.0;
        let x_range = (0.0, points[n - 1].0);
        let columns = 800;
        let out = decimate(points.iter().copied(), x_range, columns);
        assert!(out.len() <= 4 * (columns + 1), "{} points", out.len());
        assert!(out.len() < n / 50);
        assert!(out.contains(&points[12_345]));
        assert!(out.contains(&points[150_001]));
        assert_eq!(extremes(&out), extremes(&points));
        assert_eq!(out.first(), points.first());
        assert_eq!(out.last(), points.last());
        // Every pixel column keeps the vertical extent of its samples.
        let column = |x: f64| ((x - x_range.0) * columns as f64 / (x_range.1 - x_range.0)).floor();
        for c in [0.0, 99.0, 400.0, 799.0] {
            let full: Vec<_> = points
                .iter()
                .copied()
                .filter(|p| column(p.0) == c)
                .collect();
            let kept: Vec<_> = out.iter().copied().filter(|p| column(p.0) == c).collect();
            assert_eq!(extremes(&kept), extremes(&full), "column {c}");
        }
    }

    #[test]
    fn output_is_an_ordered_subsequence_for_non_monotonic_x() {
        let points: Vec<(f64, f64)> = (0..5000)
            .map(|i| {
                let s = i as f64 * 0.01;
                (s.sin() * 10.0, s.cos())
            })
            .collect();
        let out = decimate(points.iter().copied(), (-10.0, 10.0), 100);
        let mut cursor = points.iter();
        for p in &out {
            assert!(
                cursor.any(|q| q == p),
                "{p:?} out of order or not an input point"
            );
        }
        assert_eq!(extremes(&out), extremes(&points));
    }

    #[test]
    fn drops_non_finite_points_and_survives_degenerate_range() {
        let points = vec![
            (0.0, 1.0),
            (f64::NAN, 2.0),
            (0.0, f64::INFINITY),
            (0.0, 3.0),
        ];
        let out = decimate(points, (0.0, 0.0), 100);
        assert_eq!(out, vec![(0.0, 1.0), (0.0, 3.0)]);
        assert!(decimate(Vec::new(), (0.0, 1.0), 10).is_empty());
    }

    #[test]
    fn staircase_holds_each_value_until_the_next_sample() {
        let steps = staircase(&[(0.0, 1.0), (2.0, 3.0), (5.0, 4.0)]);
        assert_eq!(
            steps,
            vec![(0.0, 1.0), (2.0, 1.0), (2.0, 3.0), (5.0, 3.0), (5.0, 4.0)]
        );
        assert!(staircase(&[]).is_empty());
    }
}
