//! Kalker's creep coefficients and the linear (unsaturated) creep-force law (Kalker 1967/1990).
//!
//! # Interpolation
//! The coefficients come from Kalker 1990, Table E.3 \[pub\], columns ν = 0.25 and ν = 0.28 (the
//! latter interpolated in 1/C, as quoted in the contact reference), at the axis ratios
//! g = a/b ∈ {0.1 … 1, 1.25, 2, 3.33, 5, 10}; the rows above 1 are the table's b/a continuation
//! (b/a = 0.8, 0.5, 0.3, 0.2, 0.1, so the 3.33 row is taken at exactly 1/0.3).
//!
//! - In a/b: monotone piecewise-cubic Hermite interpolation (Fritsch–Carlson, harmonic-mean
//!   slopes) in ln(a/b). It passes through every node, is C¹, and never overshoots: between two
//!   nodes the value stays between theirs, so the monotone table stays monotone. Outside
//!   [0.1, 10] the end rows are held constant (no extrapolation).
//! - In ν: linear in 1/C through the two columns, the rule by which the ν = 0.28 column was made.
//!   At a/b = 1 this reproduces Kalker's ν = 0 and ν = 0.5 values within 0.5 % (checked in the
//!   tests), so ν is accepted over [0, 0.5]; other ν are clamped to that range. Away from
//!   a/b = 1 the ν extrapolation is unverified.
//!
//! # Spin coefficient C33 \[der\]
//! C33 could not be verified from the table, so it is derived from FASTSIM's spin flexibility
//! L3 = πa√(a/b)/(4 C23 G) [pub: Kalker 1982]. In the adhesion limit the strip theory with the
//! rigid slip (ξ − φy, η + φx) gives the spin traction p_x = −(φy/L3)(x − a(y)), whose moment is
//! M_z = −8a²b³φ/(15 L3). Equating this to Kalker's M_z = −G(ab)²C33 φ gives
//! C33 = (32/(15π)) (b/a)^(3/2) C23.
//! This makes the linear law and FASTSIM agree for small spin in all three components and keeps
//! the frictional power positive. It is the simplified-theory value, not Kalker's exact elastic
//! one; the exact values are believed to be smaller (by roughly a factor 2–3 near a/b = 1, from
//! memory of the table, unverified), so spin moments are upper estimates.

use super::{ContactPatch, CreepForceLaw, CreepForces, Creepage};
use crate::contact::normal::Material;
use std::f64::consts::{LN_10, LN_2};

/// Number of a/b rows in the table.
const ROWS: usize = 15;

/// ln(a/b) of the table rows a/b = 0.1, 0.2, …, 1.0, 1.25, 2, 1/0.3, 5, 10.
const LN_AXIS_RATIO: [f64; ROWS] = [
    -LN_10,
    -1.609_437_912_434_100_3,
    -1.203_972_804_325_936,
    -0.916_290_731_874_155,
    -LN_2,
    -0.510_825_623_765_990_7,
    -0.356_674_943_938_732_45,
    -0.223_143_551_314_209_7,
    -0.105_360_515_657_826_28,
    0.0,
    0.223_143_551_314_209_76,
    LN_2,
    1.203_972_804_325_936,
    1.609_437_912_434_100_3,
    LN_10,
];

/// Poisson ratios of the two table columns.
const NU_LOW: f64 = 0.25;
const NU_HIGH: f64 = 0.28;

/// Range of ν accepted (checked against Kalker's ν = 0 and 0.5 values at a/b = 1).
const NU_MIN: f64 = 0.0;
const NU_MAX: f64 = 0.5;

/// C11, C22, C23 at ν = 0.25 [pub: Kalker 1990, Table E.3].
// The table value C22(0.6) = 3.14 is data, not an approximation of π.
#[allow(clippy::approx_constant)]
const TABLE_NU_LOW: [[f64; ROWS]; 3] = [
    [
        3.31, 3.37, 3.44, 3.53, 3.62, 3.72, 3.81, 3.91, 4.01, 4.12, 4.36, 5.10, 6.34, 7.78, 11.7,
    ],
    [
        2.52, 2.63, 2.75, 2.88, 3.01, 3.14, 3.28, 3.41, 3.54, 3.67, 3.99, 4.90, 6.40, 8.14, 12.8,
    ],
    [
        0.473, 0.603, 0.715, 0.823, 0.929, 1.03, 1.14, 1.25, 1.36, 1.47, 1.75, 2.62, 4.32, 6.63,
        14.6,
    ],
];

/// C11, C22, C23 at ν = 0.28 [pub: Kalker 1990, Table E.3, interpolated in 1/C].
const TABLE_NU_HIGH: [[f64; ROWS]; 3] = [
    [
        3.441, 3.496, 3.561, 3.648, 3.734, 3.833, 3.920, 4.019, 4.118, 4.226, 4.465, 5.204, 6.446,
        7.892, 11.83,
    ],
    [
        2.521, 2.634, 2.758, 2.892, 3.026, 3.160, 3.303, 3.438, 3.572, 3.705, 4.035, 4.971, 6.516,
        8.308, 13.11,
    ],
    [
        0.496, 0.622, 0.731, 0.838, 0.943, 1.045, 1.156, 1.266, 1.377, 1.488, 1.772, 2.657, 4.393,
        6.759, 14.95,
    ],
];

/// Kalker's dimensionless creep coefficients for one contact ellipse.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KalkerCoefficients {
    /// Longitudinal coefficient C11 (-).
    pub c11: f64,
    /// Lateral coefficient C22 (-).
    pub c22: f64,
    /// Lateral–spin coupling C23 = C32 (-).
    pub c23: f64,
    /// Spin coefficient C33, derived from FASTSIM's L3 (see module docs) (-).
    pub c33: f64,
}

/// Shape-preserving Hermite slope at row `k` (Fritsch–Carlson with weighted harmonic mean).
fn monotone_slope(values: &[f64; ROWS], k: usize) -> f64 {
    let secant = |i: usize| (values[i + 1] - values[i]) / (LN_AXIS_RATIO[i + 1] - LN_AXIS_RATIO[i]);
    if k == 0 {
        return secant(0);
    }
    if k == ROWS - 1 {
        return secant(ROWS - 2);
    }
    let (left, right) = (secant(k - 1), secant(k));
    if left * right <= 0.0 {
        return 0.0;
    }
    let h_left = LN_AXIS_RATIO[k] - LN_AXIS_RATIO[k - 1];
    let h_right = LN_AXIS_RATIO[k + 1] - LN_AXIS_RATIO[k];
    let w_left = 2.0 * h_right + h_left;
    let w_right = h_right + 2.0 * h_left;
    (w_left + w_right) / (w_left / left + w_right / right)
}

/// Interval index and position in ln(a/b), clamped to the table range.
#[derive(Debug, Clone, Copy)]
struct TablePosition {
    row: usize,
    ln_ratio: f64,
}

impl TablePosition {
    fn new(a_over_b: f64) -> Self {
        let ln_ratio = if a_over_b > 0.0 {
            a_over_b
                .ln()
                .clamp(LN_AXIS_RATIO[0], LN_AXIS_RATIO[ROWS - 1])
        } else {
            LN_AXIS_RATIO[0]
        };
        let row = LN_AXIS_RATIO[1..ROWS - 1]
            .iter()
            .take_while(|&&node| node <= ln_ratio)
            .count();
        Self { row, ln_ratio }
    }

    /// Cubic Hermite value of one table column at this position.
    fn interpolate(&self, values: &[f64; ROWS]) -> f64 {
        let k = self.row;
        let h = LN_AXIS_RATIO[k + 1] - LN_AXIS_RATIO[k];
        let t = (self.ln_ratio - LN_AXIS_RATIO[k]) / h;
        let t2 = t * t;
        let t3 = t2 * t;
        let h00 = 2.0 * t3 - 3.0 * t2 + 1.0;
        let h10 = t3 - 2.0 * t2 + t;
        let h01 = -2.0 * t3 + 3.0 * t2;
        let h11 = t3 - t2;
        h00 * values[k]
            + h10 * h * monotone_slope(values, k)
            + h01 * values[k + 1]
            + h11 * h * monotone_slope(values, k + 1)
    }
}

/// Coefficient at Poisson ratio `nu` from the two columns, linear in 1/C (-).
fn blend_in_poisson_ratio(low: f64, high: f64, nu: f64) -> f64 {
    let w = (nu - NU_LOW) / (NU_HIGH - NU_LOW);
    1.0 / ((1.0 - w) / low + w / high)
}

impl KalkerCoefficients {
    /// Coefficients at axis ratio a/b (a along rolling) and Poisson ratio ν (Kalker 1990, Table E.3).
    pub fn at(a_over_b: f64, poisson_ratio: f64) -> KalkerCoefficients {
        let position = TablePosition::new(a_over_b);
        let nu = if poisson_ratio.is_nan() {
            NU_HIGH
        } else {
            poisson_ratio.clamp(NU_MIN, NU_MAX)
        };
        let coefficient = |column: usize| {
            blend_in_poisson_ratio(
                position.interpolate(&TABLE_NU_LOW[column]),
                position.interpolate(&TABLE_NU_HIGH[column]),
                nu,
            )
        };
        let c23 = coefficient(2);
        // C33 = (32/(15π)) (b/a)^(3/2) C23 [der, FASTSIM-consistent], with a/b as clamped above.
        let b_over_a = (-position.ln_ratio).exp();
        let c33 = 32.0 / (15.0 * std::f64::consts::PI) * b_over_a * b_over_a.sqrt() * c23;
        KalkerCoefficients {
            c11: coefficient(0),
            c22: coefficient(1),
            c23,
            c33,
        }
    }
}

/// Kalker's linear creep-force law without saturation, valid for small creepage (Kalker 1967).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KalkerLinear {
    /// Material of wheel and rail.
    pub material: Material,
}

impl CreepForceLaw for KalkerLinear {
    /// F_x = −G ab C11 ξ, F_y = −G ab (C22 η + √(ab) C23 φ), M_z = G (ab)^(3/2) (C23 η − √(ab) C33 φ)
    /// (Kalker 1967) (N, N, N·m); `reference_speed` is not used.
    fn forces(
        &self,
        patch: &ContactPatch,
        creepage: &Creepage,
        _reference_speed: f64,
    ) -> CreepForces {
        if !(patch.a > 0.0 && patch.b > 0.0) {
            return CreepForces::default();
        }
        let c = KalkerCoefficients::at(patch.a / patch.b, self.material.poisson_ratio);
        let g = self.material.shear_modulus;
        let ab = patch.a * patch.b;
        let root_ab = ab.sqrt();
        let (xi, eta, phi) = (creepage.longitudinal, creepage.lateral, creepage.spin);
        CreepForces {
            fx: -g * ab * c.c11 * xi,
            fy: -g * ab * (c.c22 * eta + root_ab * c.c23 * phi),
            mz: g * ab * root_ab * (c.c23 * eta - root_ab * c.c33 * phi),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::tangential::friction_power;

    const NODES: [f64; ROWS] = [
        0.1,
        0.2,
        0.3,
        0.4,
        0.5,
        0.6,
        0.7,
        0.8,
        0.9,
        1.0,
        1.25,
        2.0,
        1.0 / 0.3,
        5.0,
        10.0,
    ];

    fn column(c: &KalkerCoefficients, k: usize) -> f64 {
        [c.c11, c.c22, c.c23][k]
    }

    #[test]
    fn log_nodes_match_table_rows() {
        for (ln, g) in LN_AXIS_RATIO.iter().zip(NODES) {
            assert!((ln - g.ln()).abs() < 1e-15);
        }
    }

    #[test]
    fn reproduces_table_at_nodes_for_both_columns() {
        for (row, g) in NODES.iter().enumerate() {
            let low = KalkerCoefficients::at(*g, NU_LOW);
            let high = KalkerCoefficients::at(*g, NU_HIGH);
            for k in 0..3 {
                assert!((column(&low, k) / TABLE_NU_LOW[k][row] - 1.0).abs() < 1e-12);
                assert!((column(&high, k) / TABLE_NU_HIGH[k][row] - 1.0).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn poisson_extrapolation_matches_kalker_at_round_contact() {
        // Kalker at a/b = 1: ν = 0 → 3.40, 3.40, 1.33; ν = 0.5 → 5.20, 3.98, 1.63 [pub].
        let c0 = KalkerCoefficients::at(1.0, 0.0);
        let c5 = KalkerCoefficients::at(1.0, 0.5);
        for (got, want) in [
            (c0.c11, 3.40),
            (c0.c22, 3.40),
            (c0.c23, 1.33),
            (c5.c11, 5.20),
            (c5.c22, 3.98),
            (c5.c23, 1.63),
        ] {
            assert!((got / want - 1.0).abs() < 0.005, "{got} vs {want}");
        }
        // ν outside [0, 0.5] is clamped.
        assert_eq!(KalkerCoefficients::at(1.0, 0.7), c5);
    }

    #[test]
    fn smooth_and_without_overshoot_between_nodes() {
        for nu in [NU_LOW, NU_HIGH] {
            let mut previous = KalkerCoefficients::at(NODES[0], nu);
            for row in 0..ROWS - 1 {
                let lo = KalkerCoefficients::at(NODES[row], nu);
                let hi = KalkerCoefficients::at(NODES[row + 1], nu);
                for step in 1..=50 {
                    let t = f64::from(step) / 50.0;
                    let g = (LN_AXIS_RATIO[row]
                        + t * (LN_AXIS_RATIO[row + 1] - LN_AXIS_RATIO[row]))
                        .exp();
                    let c = KalkerCoefficients::at(g, nu);
                    for k in 0..3 {
                        let v = column(&c, k);
                        // Bounded by the neighbouring nodes and monotone like the table.
                        assert!(v >= column(&lo, k) - 1e-12 && v <= column(&hi, k) + 1e-12);
                        assert!(v >= column(&previous, k) - 1e-12);
                        // No jumps: a step of 1/50 of an interval changes little.
                        assert!(
                            v - column(&previous, k)
                                < 0.1 * (column(&hi, k) - column(&lo, k)) + 1e-12
                        );
                    }
                    previous = c;
                }
            }
        }
    }

    #[test]
    fn held_constant_outside_table() {
        for (outside, end) in [(20.0, 10.0), (1e3, 10.0), (0.01, 0.1), (0.0, 0.1)] {
            let c = KalkerCoefficients::at(outside, 0.28);
            let e = KalkerCoefficients::at(end, 0.28);
            for (x, y) in [
                (c.c11, e.c11),
                (c.c22, e.c22),
                (c.c23, e.c23),
                (c.c33, e.c33),
            ] {
                assert!((x / y - 1.0).abs() < 1e-12, "a/b = {outside}");
            }
        }
    }

    #[test]
    fn spin_coefficient_follows_fastsim_relation() {
        let c = KalkerCoefficients::at(2.0, 0.28);
        let want = 32.0 / (15.0 * std::f64::consts::PI) * 0.5_f64.powf(1.5) * 2.657;
        assert!((c.c33 / want - 1.0).abs() < 1e-12);
    }

    #[test]
    fn linear_law_signs_and_power() {
        let law = KalkerLinear {
            material: Material::steel(),
        };
        let patch = ContactPatch {
            a: 6e-3,
            b: 4e-3,
            normal_force: 1e5,
        };
        // Braking wheel (ξ > 0): rail pushes it backwards.
        let f = law.forces(
            &patch,
            &Creepage {
                longitudinal: 1e-3,
                lateral: 0.0,
                spin: 0.0,
            },
            20.0,
        );
        let c = KalkerCoefficients::at(1.5, 0.28);
        assert!((f.fx / (-82e9 * 24e-6 * c.c11 * 1e-3) - 1.0).abs() < 1e-12);
        assert_eq!((f.fy, f.mz), (0.0, 0.0));
        for xi in [-1e-3, 0.0, 2e-4] {
            for eta in [-1e-3, 0.0, 5e-4] {
                for phi in [-0.5, 0.0, 0.3] {
                    let cr = Creepage {
                        longitudinal: xi,
                        lateral: eta,
                        spin: phi,
                    };
                    let f = law.forces(&patch, &cr, 20.0);
                    assert!(friction_power(&f, &cr, 20.0) >= 0.0);
                }
            }
        }
    }
}
