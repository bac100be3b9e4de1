//! The time shift between a measured and a simulated signal, by cross-correlation.

use super::interpolate::resample;

/// The shift is searched over `±SEARCH_FRACTION` of the time the two signals share unshifted.
pub const SEARCH_FRACTION: f64 = 0.25;

/// The common grid has at most this many points, so a long record stays quick to align.
const MAX_GRID_POINTS: f64 = 20_000.0;

/// Fewer pairs of samples than this at a trial shift give no correlation there.
const MIN_PAIRS: usize = 3;

/// The shift found between a measured signal and a simulated one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Alignment {
    /// Shift `s` in s with `measured(t) ≈ simulated(t − s)`.
    pub shift_s: f64,
    /// Correlation coefficient of the two signals at the best shift on the grid, −1 … 1.
    pub correlation: f64,
    /// Step of the common grid, s.
    pub step_s: f64,
    /// Half-width of the range searched, s: the shift was sought in `[−search_s, search_s]`.
    pub search_s: f64,
    /// Whether the best shift lies at the edge of the range searched (the true one may be
    /// beyond it).
    pub at_limit: bool,
}

/// Why two signals cannot be aligned.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum AlignmentError {
    /// Their time ranges, unshifted, do not overlap.
    #[error("the measured and the simulated times do not overlap")]
    NoOverlap,
    /// No trial shift pairs enough samples with a varying value in both signals.
    #[error("no shift pairs at least {MIN_PAIRS} samples over which both signals vary")]
    Flat,
}

/// The shift `s` maximising the correlation of `measured(t)` with `simulated(t − s)`.
///
/// Both signals are resampled by linear interpolation on one uniform grid whose step is the
/// finer of their mean sample steps (coarsened to at most 20 000 points over the two records).
/// At each trial shift `s = k·Δ`, `|s| ≤ SEARCH_FRACTION · overlap` (the overlap of the two
/// time ranges unshifted), the Pearson coefficient
/// `r(k) = Σ(x_i − x̄)(y_{i+k} − ȳ) / √(Σ(x_i − x̄)² · Σ(y_{i+k} − ȳ)²)` is taken over the grid
/// points both cover. The best `k` is refined by the vertex of the parabola through its
/// neighbours, `s = (k + δ)·Δ` with `δ = (r₋ − r₊) / (2(r₋ − 2r₀ + r₊))`.
pub fn align(
    simulated_t: &[f64],
    simulated_y: &[f64],
    measured_t: &[f64],
    measured_y: &[f64],
) -> Result<Alignment, AlignmentError> {
    let (Some((sim_start, sim_end)), Some((meas_start, meas_end))) =
        (span(simulated_t), span(measured_t))
    else {
        return Err(AlignmentError::NoOverlap);
    };
    let overlap = sim_end.min(meas_end) - sim_start.max(meas_start);
    if overlap.is_nan() || overlap <= 0.0 {
        return Err(AlignmentError::NoOverlap);
    }
    let start = sim_start.min(meas_start);
    let whole = sim_end.max(meas_end) - start;
    let step = mean_step(simulated_t)
        .min(mean_step(measured_t))
        .max(whole / MAX_GRID_POINTS);
    // The tolerance keeps the last sample on the grid despite rounding in `whole / step`.
    let count = (whole / step + 1e-9).floor() as usize + 1;
    let sim = resample(simulated_t, simulated_y, start, step, count);
    let meas = resample(measured_t, measured_y, start, step, count);
    let search_s = SEARCH_FRACTION * overlap;
    let reach = (search_s / step).floor() as isize;
    let lags: Vec<(isize, Option<f64>)> = (-reach..=reach)
        .map(|lag| (lag, correlation_at(&sim, &meas, lag)))
        .collect();
    let (best, peak) = lags
        .iter()
        .enumerate()
        .filter_map(|(index, (_, r))| r.map(|r| (index, r)))
        .fold(None, |best: Option<(usize, f64)>, (index, r)| match best {
            Some((_, top)) if top >= r => best,
            _ => Some((index, r)),
        })
        .ok_or(AlignmentError::Flat)?;
    let neighbour = |offset: isize| {
        best.checked_add_signed(offset)
            .and_then(|index| lags.get(index))
            .and_then(|(_, r)| *r)
    };
    let refinement = match (neighbour(-1), neighbour(1)) {
        (Some(before), Some(after)) => parabola_vertex(before, peak, after),
        _ => 0.0,
    };
    let lag = lags[best].0;
    Ok(Alignment {
        shift_s: (lag as f64 + refinement) * step,
        correlation: peak,
        step_s: step,
        search_s,
        at_limit: lag.abs() == reach,
    })
}

/// First and last time of `t`; `None` for fewer than two samples.
fn span(t: &[f64]) -> Option<(f64, f64)> {
    match t {
        [first, .., last] => Some((*first, *last)),
        _ => None,
    }
}

/// Mean sample step `(t_last − t_0) / (n − 1)`.
fn mean_step(t: &[f64]) -> f64 {
    span(t).map_or(f64::INFINITY, |(first, last)| {
        (last - first) / (t.len() - 1) as f64
    })
}

/// Pearson coefficient of `x_i` with `y_{i+lag}` over the indices where both are present;
/// `None` for fewer than [`MIN_PAIRS`] pairs or a signal constant over them.
fn correlation_at(x: &[Option<f64>], y: &[Option<f64>], lag: isize) -> Option<f64> {
    let pairs: Vec<(f64, f64)> = x
        .iter()
        .enumerate()
        .filter_map(|(i, xi)| {
            let yi = i.checked_add_signed(lag).and_then(|j| y.get(j))?;
            Some(((*xi)?, (*yi)?))
        })
        .collect();
    let varies = |value: fn(&(f64, f64)) -> f64| {
        pairs
            .first()
            .is_some_and(|first| pairs.iter().any(|p| value(p) != value(first)))
    };
    if pairs.len() < MIN_PAIRS || !varies(|p| p.0) || !varies(|p| p.1) {
        return None;
    }
    let n = pairs.len() as f64;
    let (sum_x, sum_y) = pairs
        .iter()
        .fold((0.0, 0.0), |(sx, sy), (x, y)| (sx + x, sy + y));
    let (mean_x, mean_y) = (sum_x / n, sum_y / n);
    let (sxy, sxx, syy) = pairs
        .iter()
        .fold((0.0, 0.0, 0.0), |(sxy, sxx, syy), (x, y)| {
            let (dx, dy) = (x - mean_x, y - mean_y);
            (sxy + dx * dy, sxx + dx * dx, syy + dy * dy)
        });
    let norm = (sxx * syy).sqrt();
    (norm > 0.0).then(|| sxy / norm)
}

/// Abscissa of the vertex of the parabola through `(−1, before)`, `(0, peak)`, `(1, after)`:
/// `δ = (before − after) / (2(before − 2·peak + after))`, kept within ±½; 0 if not a maximum.
fn parabola_vertex(before: f64, peak: f64, after: f64) -> f64 {
    let curvature = before - 2.0 * peak + after;
    if curvature < 0.0 {
        ((before - after) / (2.0 * curvature)).clamp(-0.5, 0.5)
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A smooth start-up-like trace: a rise, a bump and a slow wave.
    fn signal(t: f64) -> f64 {
        (t / 4.0).tanh() + 0.5 * (-((t - 15.0) / 3.0).powi(2)).exp() + 0.2 * (0.4 * t).sin()
    }

    /// `count` samples of [`signal`] delayed by `shift`, every `step` from `start`.
    fn sampled(start: f64, step: f64, count: usize, shift: f64) -> (Vec<f64>, Vec<f64>) {
        let t: Vec<f64> = (0..count).map(|k| start + k as f64 * step).collect();
        let y = t.iter().map(|&t| signal(t - shift)).collect();
        (t, y)
    }

    #[test]
    fn a_known_shift_is_recovered_within_a_tenth_of_the_sample_step() {
        let step = 0.1;
        let (sim_t, sim_y) = sampled(0.0, step, 401, 0.0);
        for shift in [1.234, -0.87, 0.05, 2.0] {
            let (meas_t, meas_y) = sampled(0.3, step, 380, shift);
            let found = align(&sim_t, &sim_y, &meas_t, &meas_y).unwrap();
            assert!((found.step_s - step).abs() < 1e-12);
            assert!(
                (found.shift_s - shift).abs() < 0.1 * step,
                "shift {shift}: found {found:?}"
            );
            assert!(found.correlation > 0.999, "{found:?}");
            assert!(!found.at_limit);
        }
    }

    #[test]
    fn a_coarser_measurement_is_aligned_on_the_finer_grid() {
        let (sim_t, sim_y) = sampled(0.0, 0.05, 801, 0.0);
        let (meas_t, meas_y) = sampled(0.0, 0.2, 200, 0.7);
        let found = align(&sim_t, &sim_y, &meas_t, &meas_y).unwrap();
        assert!((found.step_s - 0.05).abs() < 1e-12);
        assert!((found.shift_s - 0.7).abs() < 0.005, "{found:?}");
    }

    #[test]
    fn the_search_is_bounded_by_a_quarter_of_the_overlap() {
        let (sim_t, sim_y) = sampled(0.0, 0.1, 401, 0.0);
        let (meas_t, meas_y) = sampled(0.0, 0.1, 401, 15.0);
        let found = align(&sim_t, &sim_y, &meas_t, &meas_y).unwrap();
        assert!((found.search_s - 10.0).abs() < 1e-9, "{found:?}");
        assert!(found.shift_s.abs() <= found.search_s + 1e-9);
        assert!(found.at_limit, "{found:?}");
    }

    #[test]
    fn disjoint_or_flat_signals_are_refused() {
        let (sim_t, sim_y) = sampled(0.0, 0.1, 101, 0.0);
        let (meas_t, meas_y) = sampled(20.0, 0.1, 101, 0.0);
        assert_eq!(
            align(&sim_t, &sim_y, &meas_t, &meas_y),
            Err(AlignmentError::NoOverlap)
        );
        let flat = vec![1.0; sim_t.len()];
        assert_eq!(
            align(&sim_t, &flat, &sim_t, &sim_y),
            Err(AlignmentError::Flat)
        );
    }

    #[test]
    fn the_parabola_vertex_lies_towards_the_larger_neighbour() {
        let f = |x: f64| 1.0 - (x - 0.25).powi(2);
        assert!((parabola_vertex(f(-1.0), f(0.0), f(1.0)) - 0.25).abs() < 1e-12);
        assert_eq!(parabola_vertex(1.0, 0.0, 1.0), 0.0);
    }
}
