//! Magnetisation characteristic k(I) = c_E f(I) φ_n = e/ω of one DC series motor (paper eq. 2.3, 2.5).
//!
//! The curve is a table of (current, k) points joined by a monotone piecewise-cubic Hermite
//! interpolant (Fritsch & Carlson 1980, with the node slopes of Fritsch & Butland 1984, the
//! "PCHIP" rule). Conventions, chosen here and relied upon by the circuit model:
//!
//! - The table starts at the origin (0 A, 0 V·s/rad) and covers non-negative currents only; the
//!   curve is extended to negative currents by odd symmetry, k(−I) = −k(I) (a reversed field
//!   current reverses the flux). The slope at the origin is the first secant k₁/I₁, which is what
//!   the PCHIP rule gives on the odd-extended table, so the curve is C¹ through zero.
//! - Beyond the last point the curve continues as a straight line with the interpolant's slope
//!   at the last node (C¹ continuation). For a saturating table that slope is small but never
//!   negative, so k stays non-decreasing everywhere.

use thiserror::Error;

/// Why a magnetisation table was rejected: which rule broke, at which index, with which value.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum MagnetisationError {
    /// Fewer than two points.
    #[error("magnetisation table needs at least 2 points, got {len}")]
    TooFewPoints {
        /// Number of points given.
        len: usize,
    },
    /// The two columns differ in length.
    #[error(
        "magnetisation table columns differ in length: {currents} currents but {values} k values"
    )]
    LengthMismatch {
        /// Length of the current column.
        currents: usize,
        /// Length of the k column.
        values: usize,
    },
    /// A NaN or infinite entry.
    #[error("magnetisation table {column}[{index}] must be finite, got {value}")]
    NotFinite {
        /// `"current"` or `"k"`.
        column: &'static str,
        /// Index of the offending point.
        index: usize,
        /// The offending value.
        value: f64,
    },
    /// The first point is not (0, 0).
    #[error("magnetisation table must start at (0 A, 0 V·s/rad), got ({current} A, {k} V·s/rad)")]
    NotThroughOrigin {
        /// First current, A.
        current: f64,
        /// First k, V·s/rad.
        k: f64,
    },
    /// Currents are not strictly increasing.
    #[error("magnetisation table currents must increase strictly: current[{index}] = {value} A follows {previous} A")]
    CurrentNotIncreasing {
        /// Index of the offending point.
        index: usize,
        /// Current of the point before it, A.
        previous: f64,
        /// The offending current, A.
        value: f64,
    },
    /// k decreases somewhere (a magnetisation curve is monotone).
    #[error("magnetisation table k must not decrease: k[{index}] = {value} V·s/rad follows {previous} V·s/rad")]
    KDecreasing {
        /// Index of the offending point.
        index: usize,
        /// k of the point before it, V·s/rad.
        previous: f64,
        /// The offending k, V·s/rad.
        value: f64,
    },
}

/// A validated magnetisation curve k(I) in V·s/rad per motor, current in A.
#[derive(Debug, Clone, PartialEq)]
pub struct Magnetisation {
    current: Vec<f64>,
    k: Vec<f64>,
    /// dk/dI at each node, V·s/(rad·A).
    slope: Vec<f64>,
}

impl Magnetisation {
    /// Builds the curve from a table (current in A, k in V·s/rad), validating it (see module doc).
    pub fn from_table(current: &[f64], k: &[f64]) -> Result<Self, MagnetisationError> {
        if current.len() != k.len() {
            return Err(MagnetisationError::LengthMismatch {
                currents: current.len(),
                values: k.len(),
            });
        }
        if current.len() < 2 {
            return Err(MagnetisationError::TooFewPoints { len: current.len() });
        }
        for (index, (&c, &v)) in current.iter().zip(k).enumerate() {
            if !c.is_finite() {
                return Err(MagnetisationError::NotFinite {
                    column: "current",
                    index,
                    value: c,
                });
            }
            if !v.is_finite() {
                return Err(MagnetisationError::NotFinite {
                    column: "k",
                    index,
                    value: v,
                });
            }
        }
        if current[0] != 0.0 || k[0] != 0.0 {
            return Err(MagnetisationError::NotThroughOrigin {
                current: current[0],
                k: k[0],
            });
        }
        for index in 1..current.len() {
            if current[index] <= current[index - 1] {
                return Err(MagnetisationError::CurrentNotIncreasing {
                    index,
                    previous: current[index - 1],
                    value: current[index],
                });
            }
            if k[index] < k[index - 1] {
                return Err(MagnetisationError::KDecreasing {
                    index,
                    previous: k[index - 1],
                    value: k[index],
                });
            }
        }
        Ok(Self::from_valid_table(current.to_vec(), k.to_vec()))
    }

    /// The table the curve was built from: (currents in A, k in V·s/rad).
    pub fn table(&self) -> (&[f64], &[f64]) {
        (&self.current, &self.k)
    }

    /// k(I) = e/ω per motor in V·s/rad at field current `i` in A (paper eq. 2.3/2.5; odd in I).
    pub fn k(&self, i: f64) -> f64 {
        self.value(i.abs()).copysign(i)
    }

    /// dk/dI in V·s/(rad·A) at field current `i` in A (derivative of eq. 2.3/2.5; even in I).
    pub fn dk_di(&self, i: f64) -> f64 {
        self.slope(i.abs())
    }

    /// The cubic piece holding a non-negative current `x` (A), or `None` from the last node on
    /// (where the curve goes on straight).
    fn segment(&self, x: f64) -> Option<Segment> {
        let last = self.current.len() - 1;
        if x >= self.current[last] {
            return None;
        }
        // current[0] = 0 <= x < current[last], so the segment index is in 0..last.
        let j = self.current.partition_point(|&c| c <= x) - 1;
        let h = self.current[j + 1] - self.current[j];
        Some(Segment {
            h,
            t: (x - self.current[j]) / h,
            y: [self.k[j], self.k[j + 1]],
            d: [self.slope[j], self.slope[j + 1]],
        })
    }

    /// Value of the interpolant at a non-negative current `x` (A).
    fn value(&self, x: f64) -> f64 {
        if x.is_nan() {
            return f64::NAN;
        }
        match self.segment(x) {
            Some(Segment { h, t, y, d }) => {
                let u = 1.0 - t;
                y[0] * (1.0 + 2.0 * t) * u * u
                    + h * d[0] * t * u * u
                    + y[1] * t * t * (3.0 - 2.0 * t)
                    - h * d[1] * t * t * u
            }
            None => {
                let last = self.current.len() - 1;
                self.k[last] + self.slope[last] * (x - self.current[last])
            }
        }
    }

    /// Slope of the interpolant at a non-negative current `x` (A).
    fn slope(&self, x: f64) -> f64 {
        if x.is_nan() {
            return f64::NAN;
        }
        match self.segment(x) {
            Some(Segment { h, t, y, d }) => {
                let u = 1.0 - t;
                6.0 * t * u * (y[1] - y[0]) / h
                    + d[0] * u * (1.0 - 3.0 * t)
                    + d[1] * t * (3.0 * t - 2.0)
            }
            None => self.slope[self.current.len() - 1],
        }
    }

    /// Computes the node slopes of a table already known to satisfy the rules of `from_table`.
    fn from_valid_table(current: Vec<f64>, k: Vec<f64>) -> Self {
        let slope = pchip_slopes(&current, &k);
        Self { current, k, slope }
    }
}

/// One cubic piece of the interpolant around a current (see `Magnetisation::segment`).
struct Segment {
    /// Width x₁ − x₀, A.
    h: f64,
    /// Position (x − x₀)/h in [0, 1).
    t: f64,
    /// k at the nodes, V·s/rad.
    y: [f64; 2],
    /// Node slopes, V·s/(rad·A).
    d: [f64; 2],
}

/// Node slopes of the monotone cubic interpolant (Fritsch & Carlson 1980; Fritsch & Butland 1984
/// weighted harmonic mean inside, the shape-preserving three-point formula at the last node, the
/// odd-symmetric value δ₀ at the origin). Input: ≥ 2 nodes, x strictly increasing, y non-decreasing.
fn pchip_slopes(x: &[f64], y: &[f64]) -> Vec<f64> {
    let n = x.len();
    let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
    let delta: Vec<f64> = (0..n - 1).map(|j| (y[j + 1] - y[j]) / h[j]).collect();
    let mut slope = vec![0.0; n];
    slope[0] = delta[0];
    for j in 1..n - 1 {
        if delta[j - 1] > 0.0 && delta[j] > 0.0 {
            let w1 = 2.0 * h[j] + h[j - 1];
            let w2 = h[j] + 2.0 * h[j - 1];
            slope[j] = (w1 + w2) / (w1 / delta[j - 1] + w2 / delta[j]);
        }
    }
    slope[n - 1] = if n == 2 {
        delta[0]
    } else {
        let (ha, hb) = (h[n - 3], h[n - 2]);
        let end = ((2.0 * hb + ha) * delta[n - 2] - hb * delta[n - 3]) / (ha + hb);
        // With non-decreasing data, end <= 2·δ, so only the sign rule can bind.
        if end > 0.0 && delta[n - 2] > 0.0 {
            end
        } else {
            0.0
        }
    };
    slope
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The EU07 curve of the default scenario.
    fn eu07() -> Magnetisation {
        crate::electric::circuit::test_support::eu07().magnetisation
    }

    fn eu07_dense_grid() -> impl Iterator<Item = f64> {
        (0..=15_000).map(|j| -1500.0 + 0.2 * j as f64)
    }

    #[test]
    fn passes_through_the_nodes() {
        let m = eu07();
        let (current, k) = m.table();
        for (&i, &k) in current.iter().zip(k) {
            assert!(
                (m.k(i) - k).abs() <= 1e-12 * k.max(1.0),
                "k({i}) = {}",
                m.k(i)
            );
        }
    }

    #[test]
    fn monotone_between_nodes_and_slope_non_negative() {
        let m = eu07();
        let mut previous = f64::NEG_INFINITY;
        for i in eu07_dense_grid() {
            let k = m.k(i);
            assert!(k >= previous, "k decreases at {i} A: {k} < {previous}");
            assert!(m.dk_di(i) >= 0.0, "negative slope at {i} A");
            previous = k;
        }
    }

    #[test]
    fn odd_symmetry() {
        let m = eu07();
        for i in [0.0, 3.0, 25.0, 333.3, 1200.0, 2000.0] {
            assert_eq!(m.k(-i), -m.k(i));
            assert_eq!(m.dk_di(-i), m.dk_di(i));
        }
        assert_eq!(m.k(0.0), 0.0);
    }

    #[test]
    fn slope_is_the_derivative_of_the_value() {
        let m = eu07();
        let step = 1e-4;
        for i in eu07_dense_grid().step_by(37) {
            let numeric = (m.k(i + step) - m.k(i - step)) / (2.0 * step);
            assert!(
                (numeric - m.dk_di(i)).abs() <= 1e-6,
                "at {i} A: analytic {} vs numeric {numeric}",
                m.dk_di(i)
            );
        }
    }

    #[test]
    fn slope_continuous_at_nodes_and_through_zero() {
        let m = eu07();
        let (current, k) = m.table();
        for &i in current {
            let below = m.dk_di(i - 1e-9);
            let above = m.dk_di(i + 1e-9);
            assert!(
                (below - above).abs() <= 1e-9,
                "slope jumps at {i} A: {below} vs {above}"
            );
        }
        // The first secant, 2.38/25 on the EU07 table.
        assert!((m.dk_di(0.0) - k[1] / current[1]).abs() <= 1e-15);
    }

    #[test]
    fn extrapolates_linearly_with_the_last_slope() {
        let m = eu07();
        // The last node, (1200 A, 18.154 V·s/rad) on the EU07 table.
        let (current, k) = m.table();
        let (last_current, last_k) = (current[current.len() - 1], k[k.len() - 1]);
        let last_slope = m.dk_di(last_current);
        assert!(last_slope >= 0.0);
        for extra in [1.0, 100.0, 800.0] {
            let expected = last_k + last_slope * extra;
            assert!((m.k(last_current + extra) - expected).abs() <= 1e-12);
            assert_eq!(m.dk_di(last_current + extra), last_slope);
        }
    }

    #[test]
    fn linear_data_is_reproduced_exactly() {
        // PCHIP reproduces a straight line: all secants equal, so every node slope equals them.
        let current = [0.0, 10.0, 30.0, 35.0, 100.0];
        let k: Vec<f64> = current.iter().map(|c| 0.25 * c).collect();
        let m = Magnetisation::from_table(&current, &k).unwrap();
        for i in [-150.0, -3.0, 0.0, 7.0, 31.0, 99.0, 140.0] {
            assert!((m.k(i) - 0.25 * i).abs() <= 1e-12, "k({i}) = {}", m.k(i));
            assert!((m.dk_di(i) - 0.25).abs() <= 1e-12);
        }
    }

    #[test]
    fn flat_segment_stays_flat() {
        let m = Magnetisation::from_table(&[0.0, 1.0, 2.0, 3.0], &[0.0, 1.0, 1.0, 2.0]).unwrap();
        for j in 0..=100 {
            let i = 1.0 + 0.01 * j as f64;
            assert!((m.k(i) - 1.0).abs() <= 1e-15, "k({i}) = {}", m.k(i));
        }
    }

    #[test]
    fn nan_current_gives_nan() {
        let m = eu07();
        assert!(m.k(f64::NAN).is_nan());
        assert!(m.dk_di(f64::NAN).is_nan());
    }

    #[test]
    fn rejects_bad_tables_naming_index_and_value() {
        use MagnetisationError as E;
        assert_eq!(
            Magnetisation::from_table(&[0.0], &[0.0]),
            Err(E::TooFewPoints { len: 1 })
        );
        assert_eq!(
            Magnetisation::from_table(&[0.0, 1.0], &[0.0]),
            Err(E::LengthMismatch {
                currents: 2,
                values: 1
            })
        );
        let nan = Magnetisation::from_table(&[0.0, 1.0, 2.0], &[0.0, f64::NAN, 2.0]);
        assert!(matches!(
            nan,
            Err(E::NotFinite {
                column: "k",
                index: 1,
                ..
            })
        ));
        assert_eq!(
            Magnetisation::from_table(&[0.0, f64::INFINITY], &[0.0, 1.0]),
            Err(E::NotFinite {
                column: "current",
                index: 1,
                value: f64::INFINITY
            })
        );
        assert_eq!(
            Magnetisation::from_table(&[0.0, 1.0, 2.0, 3.0], &[0.0, 1.0, 3.0, 2.5]),
            Err(E::KDecreasing {
                index: 3,
                previous: 3.0,
                value: 2.5
            })
        );
        assert_eq!(
            Magnetisation::from_table(&[0.0, 2.0, 2.0], &[0.0, 1.0, 2.0]),
            Err(E::CurrentNotIncreasing {
                index: 2,
                previous: 2.0,
                value: 2.0
            })
        );
        assert_eq!(
            Magnetisation::from_table(&[5.0, 10.0], &[1.0, 2.0]),
            Err(E::NotThroughOrigin {
                current: 5.0,
                k: 1.0
            })
        );
        let message = Magnetisation::from_table(&[0.0, 1.0, 2.0], &[0.0, 2.0, 1.0])
            .unwrap_err()
            .to_string();
        assert!(message.contains("k[2] = 1"), "{message}");
    }
}
