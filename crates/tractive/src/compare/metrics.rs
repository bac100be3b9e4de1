//! How far a simulated signal is from a measured one.

use super::interpolate::interpolate;

/// Errors `e_j = simulated(t_j − s) − measured_j` over the measured samples whose shifted time
/// the simulation covers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ErrorMetrics {
    /// Number of measured samples compared.
    pub samples: usize,
    /// Simulation time of the first sample compared, s.
    pub start_s: f64,
    /// Simulation time of the last sample compared, s.
    pub end_s: f64,
    /// Root mean square error `√(Σ e_j² / n)`.
    pub rms: f64,
    /// Largest `|e_j|`.
    pub max_abs: f64,
    /// Simulation time of the largest `|e_j|` (the first, if several are equal), s.
    pub max_abs_at_s: f64,
    /// `rms / (max_j measured_j − min_j measured_j)` over the samples compared; `None` if the
    /// measured signal is constant there.
    pub nrms: Option<f64>,
}

/// The errors of `simulated` against `measured` after the shift `s` (`measured(t)` is compared
/// with `simulated(t − s)`), by linear interpolation of the simulated signal at each measured
/// sample; `None` if no measured sample falls within the simulated time.
pub fn error_metrics(
    simulated_t: &[f64],
    simulated_y: &[f64],
    measured_t: &[f64],
    measured_y: &[f64],
    shift_s: f64,
) -> Option<ErrorMetrics> {
    let compared: Vec<(f64, f64, f64)> = measured_t
        .iter()
        .zip(measured_y)
        .filter_map(|(&t, &m)| {
            let at = t - shift_s;
            interpolate(simulated_t, simulated_y, at).map(|v| (at, v - m, m))
        })
        .collect();
    let (&(start_s, ..), &(end_s, ..)) = (compared.first()?, compared.last()?);
    let n = compared.len() as f64;
    let rms = (compared.iter().map(|(_, e, _)| e * e).sum::<f64>() / n).sqrt();
    let (max_abs_at_s, max_abs) = compared
        .iter()
        .fold((start_s, 0.0), |(at, top), &(t, e, _)| {
            if e.abs() > top {
                (t, e.abs())
            } else {
                (at, top)
            }
        });
    let (low, high) = compared.iter().fold(
        (f64::INFINITY, f64::NEG_INFINITY),
        |(lo, hi), &(_, _, m)| (lo.min(m), hi.max(m)),
    );
    let range = high - low;
    Some(ErrorMetrics {
        samples: compared.len(),
        start_s,
        end_s,
        rms,
        max_abs,
        max_abs_at_s,
        nrms: (range > 0.0).then(|| rms / range),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_hand_computed_case() {
        // Simulated y = 2t; measured at 0.5 … 3.5 s and once beyond, compared 0.5 s earlier:
        // the simulation gives 0, 2, 4, 6 against 1, 2, 6, 6, so e = −1, 0, −2, 0.
        let sim_t = [0.0, 1.0, 2.0, 3.0, 4.0];
        let sim_y = [0.0, 2.0, 4.0, 6.0, 8.0];
        let meas_t = [0.5, 1.5, 2.5, 3.5, 10.0];
        let meas_y = [1.0, 2.0, 6.0, 6.0, 100.0];
        let m = error_metrics(&sim_t, &sim_y, &meas_t, &meas_y, 0.5).unwrap();
        assert_eq!(m.samples, 4);
        assert_eq!((m.start_s, m.end_s), (0.0, 3.0));
        // RMS = √((1 + 0 + 4 + 0)/4) = √1.25; the measured range over them is 6 − 1 = 5.
        assert!((m.rms - 1.25f64.sqrt()).abs() < 1e-12, "{m:?}");
        assert_eq!((m.max_abs, m.max_abs_at_s), (2.0, 2.0));
        assert!(
            (m.nrms.unwrap() - 1.25f64.sqrt() / 5.0).abs() < 1e-12,
            "{m:?}"
        );
    }

    #[test]
    fn interpolates_the_simulation_between_its_samples() {
        let m = error_metrics(&[0.0, 1.0], &[0.0, 1.0], &[0.25, 0.75], &[0.25, 1.0], 0.0).unwrap();
        assert_eq!((m.max_abs, m.max_abs_at_s), (0.25, 0.75));
        assert!((m.rms - (0.25f64 * 0.25 / 2.0).sqrt()).abs() < 1e-12);
    }

    #[test]
    fn a_constant_measurement_has_no_normalised_rms_and_no_overlap_gives_none() {
        let m = error_metrics(&[0.0, 1.0], &[0.0, 0.0], &[0.0, 1.0], &[1.0, 1.0], 0.0).unwrap();
        assert_eq!(m.rms, 1.0);
        assert_eq!(m.nrms, None);
        assert_eq!(
            error_metrics(&[0.0, 1.0], &[0.0, 0.0], &[5.0, 6.0], &[1.0, 1.0], 0.0),
            None
        );
    }
}
