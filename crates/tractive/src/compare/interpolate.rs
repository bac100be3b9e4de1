//! Linear interpolation of sampled signals.

/// The value of the signal sampled as `(t, y)` at time `at`, by linear interpolation
/// `y = y_i + (y_{i+1} − y_i)·(at − t_i)/(t_{i+1} − t_i)`; `None` outside `[t_0, t_last]`.
///
/// `t` increases; where two samples share a time the later one is taken.
pub fn interpolate(t: &[f64], y: &[f64], at: f64) -> Option<f64> {
    let n = t.len().min(y.len());
    let (first, last) = (*t[..n].first()?, t[n - 1]);
    if !(first..=last).contains(&at) {
        return None;
    }
    // The first sample later than `at`; at or after `last` the last sample is the value.
    let upper = t[..n].partition_point(|&ti| ti <= at);
    if upper >= n {
        return Some(y[n - 1]);
    }
    let lower = upper - 1;
    let span = t[upper] - t[lower];
    if span <= 0.0 {
        return Some(y[upper]);
    }
    Some(y[lower] + (y[upper] - y[lower]) * (at - t[lower]) / span)
}

/// The signal `(t, y)` at the grid times `t_k = start + k·step`, `k = 0 … count − 1`; `None`
/// where a grid time is outside the samples.
pub fn resample(t: &[f64], y: &[f64], start: f64, step: f64, count: usize) -> Vec<Option<f64>> {
    (0..count)
        .map(|k| interpolate(t, y, start + k as f64 * step))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_between_samples_and_refuses_outside() {
        let t = [0.0, 1.0, 3.0];
        let y = [0.0, 10.0, 30.0];
        assert_eq!(interpolate(&t, &y, 0.5), Some(5.0));
        assert_eq!(interpolate(&t, &y, 2.0), Some(20.0));
        assert_eq!(interpolate(&t, &y, 0.0), Some(0.0));
        assert_eq!(interpolate(&t, &y, 3.0), Some(30.0));
        assert_eq!(interpolate(&t, &y, -0.1), None);
        assert_eq!(interpolate(&t, &y, 3.1), None);
        assert_eq!(interpolate(&[], &[], 0.0), None);
        assert_eq!(interpolate(&[0.0, 1.0], &[], 0.5), None);
    }

    #[test]
    fn resampling_covers_the_grid_and_marks_what_is_outside() {
        let t = [1.0, 2.0];
        let y = [4.0, 6.0];
        assert_eq!(
            resample(&t, &y, 0.5, 0.5, 4),
            [None, Some(4.0), Some(5.0), Some(6.0)]
        );
    }
}
