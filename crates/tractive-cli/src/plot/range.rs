//! Axis ranges derived from the plotted data.

/// Fraction of the data span added below and above a y range.
const MARGIN: f64 = 0.05;

/// Smallest and largest finite value, or `None` if there is none.
pub fn finite_bounds<I: IntoIterator<Item = f64>>(values: I) -> Option<(f64, f64)> {
    values
        .into_iter()
        .filter(|v| v.is_finite())
        .fold(None, |acc, v| match acc {
            None => Some((v, v)),
            Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
        })
}

/// A non-degenerate axis range covering `bounds`, widened by `margin` of its span on each side.
///
/// Without data the range is `0..1`; a constant signal gets a span of 10 % of its magnitude
/// (or ±1 around zero) so that it is drawn as a flat line in the middle of the axes.
pub fn axis_range(bounds: Option<(f64, f64)>, margin: f64) -> (f64, f64) {
    let Some((lo, hi)) = bounds else {
        return (0.0, 1.0);
    };
    let span = hi - lo;
    let magnitude = lo.abs().max(hi.abs());
    if !span.is_finite() {
        // Values near ±f64::MAX: the span overflows; show them without margin.
        return (lo, hi);
    }
    if span <= magnitude * 1e-9 {
        let centre = 0.5 * (lo + hi);
        let half = if magnitude > 0.0 {
            0.05 * magnitude
        } else {
            1.0
        };
        return (centre - half, centre + half);
    }
    let pad = span * margin;
    (lo - pad, hi + pad)
}

/// Range of a y axis: data bounds with the standard margin.
pub fn y_range(bounds: Option<(f64, f64)>) -> (f64, f64) {
    axis_range(bounds, MARGIN)
}

/// Range of an x axis: exactly the data bounds (the independent variable needs no headroom).
pub fn x_range(bounds: Option<(f64, f64)>) -> (f64, f64) {
    axis_range(bounds, 0.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounds_ignore_non_finite_values() {
        assert_eq!(
            finite_bounds([3.0, f64::NAN, -1.0, f64::INFINITY]),
            Some((-1.0, 3.0))
        );
        assert_eq!(finite_bounds([f64::NAN]), None);
    }

    #[test]
    fn margin_is_added_on_both_sides() {
        assert_eq!(y_range(Some((0.0, 100.0))), (-5.0, 105.0));
        assert_eq!(x_range(Some((0.0, 40.0))), (0.0, 40.0));
    }

    #[test]
    fn degenerate_data_gives_a_proper_range() {
        assert_eq!(y_range(None), (0.0, 1.0));
        assert_eq!(y_range(Some((0.0, 0.0))), (-1.0, 1.0));
        let (lo, hi) = y_range(Some((2000.0, 2000.0)));
        assert!(lo < 2000.0 && hi > 2000.0 && (hi - lo - 200.0).abs() < 1e-9);
        let (lo, hi) = x_range(Some((-f64::MAX, f64::MAX)));
        assert!(lo < hi);
    }
}
