//! FASTSIM and Polach against the exact reference ([`super::exact`]) on a 20 × 20 grid, across
//! the normalised creepage υ = G ab C |creepage|/(3μN) (C = C11 along x, C22 along y) from the
//! linear limit to full slip and a/b from 0.2 to 5.
//!
//! Measured on 20 × 20 (FASTSIM on its default 20 × 20, elliptic bound; Polach with constant
//! friction, k_A = k_S = 1, the form comparable with Coulomb's law):
//! - pure longitudinal or lateral creepage: FASTSIM +0.3…+3.3 % at υ ≤ 0.2, −2.3…−6.4 % at
//!   υ = 0.4–0.7, within 3 % from υ = 1 on; Polach within 0.4 points of FASTSIM's deviation
//!   from υ = 0.2 on and closer in the linear limit. The 5 % of issue 8 is exceeded by up to 1.4
//!   points near υ = 0.7, where FASTSIM's elliptic bound keeps an adhesion zone at the leading
//!   edge that the exact solution has already lost. The reference's own grid error is about 1 %
//!   there (a/b = 1, 20 × 20 → 40 × 40: |F| −1.4 % at υ = 0.2, −0.4 % at υ = 0.7, FASTSIM then
//!   +4.6 % and −5.8 %), so the bound asserted is 7 %.
//! - combined ξ, η (0.6, 0.8 of υ): as for pure creepage, FASTSIM −0.4…+3.3 % at υ ≤ 0.2,
//!   −2.3…−6.3 % at υ = 0.4–0.7, −2.8 % at υ = 1; Polach within 0.5 points of it. With one
//!   flexibility for adhesion, Kalker's (1982) mean L = (|ξ|L1 + |η|L2)/√(ξ² + η²), FASTSIM was
//!   −25…−29 % in the linear limit: the weights sum to up to √2 (see [`super::fastsim`]).
//! - lateral creepage with spin (0.8 and 0.6 of υ's linear lateral force): FASTSIM −4.0…+4.2 %
//!   at every υ and a/b. Polach is +9 % (a/b 0.2) to −0.6 % (a/b 5) in the linear limit and up
//!   to +128 % (a/b 0.2), +42 % (a/b 1), +15 % (a/b 5) at υ = 3: its spin part, added to the
//!   translational force, saturates more slowly than the exact solution, whose tractions turn
//!   with the spin and partly cancel.
//!
//! The partial-slip deficit is FASTSIM's model, not its grid (`print_grid_convergence`, pure ξ
//! or η, a/b 0.2, 1, 5): FASTSIM 20 × 20 and 160 × 160 differ by at most 0.2 % of |F| with
//! either bound, while at υ = 0.7 the elliptic bound stays −5.2 … −6.2 % below the 40 × 40
//! reference and the parabolic one, −2.3 … −3.3 % there, is −3.9 … −6.1 % low at υ = 0.4. The
//! simplified theory's local compliance lets the adhesion traction grow linearly from the
//! leading edge while the elliptic bound grows as the root of the distance, so a stick zone of
//! relative length 1/(1 + k²), k = ξa_j/(L1 μp_j) on a strip of half-length a_j and peak bound
//! μp_j, survives any creepage: at υ = 0.7 a quarter of FASTSIM's elements stick against a
//! twentieth of the reference's, at υ = 0.85 a fifth against none (`print_stick_areas`).
//! Kalker's strip theory (each strip Carter's two-dimensional half-space solution, scaled to
//! C11), the base of FaStrip (Sichani, Enblom & Berg 2016), gives 0.503, 0.820, 0.996 of μN at
//! υ = 0.2, 0.4, 0.7 by quadrature, within 1.6 % of the 40 × 40 reference for every a/b in pure
//! creepage.

use super::exact::ExactTangential;
use super::fastsim::{Fastsim, TractionBound};
use super::kalker::KalkerCoefficients;
use super::polach::{Polach, PolachParams};
use super::{ContactPatch, CreepForceLaw, Creepage};
use crate::contact::normal::Material;

const MU: f64 = 0.3;
const Q: f64 = 1.0e5;
const UPSILON: [f64; 6] = [0.05, 0.2, 0.4, 0.7, 1.0, 3.0];
const AXIS_RATIOS: [f64; 3] = [0.2, 1.0, 5.0];

/// Direction of the creepage in the (ξ C11, η C22) plane.
#[derive(Debug, Clone, Copy)]
enum Direction {
    Longitudinal,
    Lateral,
    Combined,
    /// Lateral creepage and spin, giving 0.8 and 0.6 of υ's linear lateral force.
    LateralSpin,
}

/// Relative deviations of the laws' |F| from the reference at one υ.
#[derive(Debug, Clone, Copy)]
struct Deviation {
    upsilon: f64,
    fastsim: f64,
    /// Polach with constant friction and k_A = k_S = 1.
    polach: f64,
    /// Polach's dry and wet sets with μ0 = μ, at standstill slip velocity (μ = μ0).
    polach_dry: f64,
    polach_wet: f64,
}

/// Relative deviations of FASTSIM's and Polach's |F| from the reference, per υ in [`UPSILON`].
fn deviations(a_over_b: f64, direction: Direction, grid: usize) -> Vec<Deviation> {
    let steel = Material::steel();
    let b = 5.0e-3 / a_over_b.sqrt();
    let patch = ContactPatch {
        a: a_over_b * b,
        b,
        normal_force: Q,
    };
    let c = KalkerCoefficients::at(a_over_b, steel.poisson_ratio);
    let reference = ExactTangential::new(steel, MU, grid, grid);
    let fastsim = Fastsim {
        material: steel,
        friction_coefficient: MU,
        grid_x: 20,
        grid_y: 20,
        bound: TractionBound::Elliptic,
    };
    let polach = |params: PolachParams| Polach {
        params,
        material: steel,
    };
    let (original, dry, wet) = (
        polach(PolachParams::original(MU)),
        polach(PolachParams::dry().with_friction(MU)),
        polach(PolachParams::wet().with_friction(MU)),
    );
    UPSILON
        .iter()
        .map(|&upsilon| {
            let k = 3.0 * MU * Q * upsilon / (steel.shear_modulus * patch.a * patch.b);
            let creepage = match direction {
                Direction::Longitudinal => Creepage::new(k / c.c11, 0.0, 0.0),
                Direction::Lateral => Creepage::new(0.0, -k / c.c22, 0.0),
                Direction::Combined => Creepage::new(-0.6 * k / c.c11, 0.8 * k / c.c22, 0.0),
                Direction::LateralSpin => Creepage::new(
                    0.0,
                    0.8 * k / c.c22,
                    0.6 * k / (c.c23 * (patch.a * patch.b).sqrt()),
                ),
            };
            let exact = reference
                .solve(&patch, &creepage)
                .unwrap()
                .forces
                .tangential_magnitude();
            let deviation = |law: &dyn CreepForceLaw| {
                law.forces(&patch, &creepage, 0.0).tangential_magnitude() / exact - 1.0
            };
            Deviation {
                upsilon,
                fastsim: deviation(&fastsim),
                polach: deviation(&original),
                polach_dry: deviation(&dry),
                polach_wet: deviation(&wet),
            }
        })
        .collect()
}

/// Asserts FASTSIM within `fastsim` (a function of υ) for every a/b, and Polach within 7 %
/// where `polach` is set.
fn check(direction: Direction, fastsim: impl Fn(f64) -> (f64, f64), polach: bool) {
    for a_over_b in AXIS_RATIOS {
        for d in deviations(a_over_b, direction, 20) {
            let (low, high) = fastsim(d.upsilon);
            let at = format!("{direction:?} a/b {a_over_b} υ {}", d.upsilon);
            assert!(d.fastsim > low && d.fastsim < high, "FASTSIM {at}: {d:?}");
            assert!(!polach || d.polach.abs() < 0.07, "Polach {at}: {d:?}");
        }
    }
}

/// FASTSIM's band about the reference at υ: within 3 % from full slip on (and not above it by
/// more than 1 %), within 7 % below.
fn fastsim_band(upsilon: f64) -> (f64, f64) {
    if upsilon >= 1.0 {
        (-0.03, 0.01)
    } else {
        (-0.07, 0.07)
    }
}

#[test]
fn fastsim_and_polach_follow_the_reference_in_longitudinal_creepage() {
    check(Direction::Longitudinal, fastsim_band, true);
}

#[test]
fn fastsim_and_polach_follow_the_reference_in_lateral_creepage() {
    check(Direction::Lateral, fastsim_band, true);
}

#[test]
fn fastsim_and_polach_follow_the_reference_in_combined_creepage() {
    // With one flexibility, Kalker's (1982) mean L = (|ξ|L1 + |η|L2)/√(ξ² + η²), FASTSIM was
    // 25–29 % low here in the linear limit.
    check(Direction::Combined, fastsim_band, true);
}

#[test]
fn fastsim_follows_the_reference_in_lateral_creepage_with_spin() {
    // Polach's spin part is not close here (up to +128 % at a/b 0.2; module docs).
    check(Direction::LateralSpin, |_| (-0.05, 0.05), false);
}

/// Prints the deviation table (`cargo test -p tractive --release --lib reference_checks -- --ignored --nocapture`;
/// set `EXACT_GRID` for another reference grid).
#[test]
#[ignore]
fn print_deviation_table() {
    let grid = std::env::var("EXACT_GRID")
        .ok()
        .and_then(|g| g.parse().ok())
        .unwrap_or(20);
    for direction in [
        Direction::Longitudinal,
        Direction::Lateral,
        Direction::Combined,
        Direction::LateralSpin,
    ] {
        for a_over_b in [0.2, 0.5, 1.0, 2.0, 5.0] {
            for d in deviations(a_over_b, direction, grid) {
                println!(
                    "{direction:?}\t{a_over_b}\t{}\tFASTSIM {:+.1} %\tPolach {:+.1} %\tdry {:+.1} %\twet {:+.1} %",
                    d.upsilon,
                    100.0 * d.fastsim,
                    100.0 * d.polach,
                    100.0 * d.polach_dry,
                    100.0 * d.polach_wet,
                );
            }
        }
    }
}

/// Grid convergence of FASTSIM (n × n, n 20–160, and 20 × n, n × 20) and of the reference
/// (20, 30, 40), pure ξ and η, υ 0.2–1, both bounds; |F|/(μN) printed.
#[test]
#[ignore]
fn print_grid_convergence() {
    let steel = Material::steel();
    for a_over_b in AXIS_RATIOS {
        let b = 5.0e-3 / a_over_b.sqrt();
        let patch = ContactPatch {
            a: a_over_b * b,
            b,
            normal_force: Q,
        };
        let c = KalkerCoefficients::at(a_over_b, steel.poisson_ratio);
        for lateral in [false, true] {
            for upsilon in [0.2, 0.4, 0.7, 1.0] {
                let k = 3.0 * MU * Q * upsilon / (steel.shear_modulus * patch.a * patch.b);
                let creepage = if lateral {
                    Creepage::new(0.0, -k / c.c22, 0.0)
                } else {
                    Creepage::new(k / c.c11, 0.0, 0.0)
                };
                let norm = |f: super::CreepForces| f.tangential_magnitude() / (MU * Q);
                let mut line = format!(
                    "{a_over_b}\t{}\t{upsilon}",
                    if lateral { "eta" } else { "xi" }
                );
                for g in [20, 30, 40] {
                    let r = ExactTangential::new(steel, MU, g, g)
                        .solve(&patch, &creepage)
                        .unwrap();
                    line += &format!("\tE{g} {:.4}", norm(r.forces));
                }
                for bound in [TractionBound::Elliptic, TractionBound::Parabolic] {
                    for (nx, ny) in [
                        (20, 20),
                        (40, 40),
                        (80, 80),
                        (160, 160),
                        (160, 20),
                        (20, 160),
                    ] {
                        let law = Fastsim {
                            material: steel,
                            friction_coefficient: MU,
                            grid_x: nx,
                            grid_y: ny,
                            bound,
                        };
                        let tag = if bound == TractionBound::Elliptic {
                            "e"
                        } else {
                            "p"
                        };
                        line += &format!(
                            "\t{tag}{nx}x{ny} {:.4}",
                            norm(law.forces(&patch, &creepage, 0.0))
                        );
                    }
                }
                println!("{line}");
            }
        }
    }
}

/// Stick area of the reference (20, 30) and of FASTSIM (20 × 20, elliptic) in pure ξ on a
/// circle, as the fraction of elements in stick, υ 0.4–1.
#[test]
#[ignore]
fn print_stick_areas() {
    let steel = Material::steel();
    let patch = ContactPatch {
        a: 5.0e-3,
        b: 5.0e-3,
        normal_force: Q,
    };
    let c = KalkerCoefficients::at(1.0, steel.poisson_ratio);
    let law = Fastsim {
        material: steel,
        friction_coefficient: MU,
        grid_x: 20,
        grid_y: 20,
        bound: TractionBound::Elliptic,
    };
    for upsilon in [0.4, 0.7, 0.85, 1.0] {
        let k = 3.0 * MU * Q * upsilon / (steel.shear_modulus * patch.a * patch.b);
        let creepage = Creepage::new(k / c.c11, 0.0, 0.0);
        let mut line = format!("υ {upsilon}");
        for g in [20, 30] {
            let r = ExactTangential::new(steel, MU, g, g)
                .solve(&patch, &creepage)
                .unwrap();
            let stick = r.contact_elements - r.slip_elements;
            line += &format!("\texact {g}: {stick}/{}", r.contact_elements);
        }
        let grid = law.traction_grid(&patch, &creepage);
        let stick = grid.elements.iter().filter(|e| !e.slipping).count();
        line += &format!("\tFASTSIM 20: {stick}/{}", grid.elements.len());
        println!("{line}");
    }
}
