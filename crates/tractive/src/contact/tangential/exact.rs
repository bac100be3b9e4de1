//! Exact reference for tangential contact: Kalker's complete theory of steady rolling on a
//! discretised patch, a Hertz ellipse or a non-elliptic (semi-Hertzian) patch (Kalker 1990,
//! "Three-dimensional elastic bodies in rolling contact"; the principle of Kalker's and
//! Vollebregt's program CONTACT, as its documentation describes it).
//!
//! # Problem
//! Two quasi-identical elastic half-spaces (shear modulus G, Poisson ratio ν from [`Material`])
//! touch where the normal pressure p(x, y) is positive (Hertz's ellipse x²/a² + y²/b² ≤ 1, or a
//! semi-Hertzian patch). Because the bodies are quasi-identical, the tangential problem does
//! not disturb the normal one. With τ the traction of
//! the rail on the wheel and u = u_wheel − u_rail the displacement difference, material passes
//! through the patch from the leading edge x = a towards −x at speed V, so in the contact frame the
//! relative slip velocity over V is (Kalker 1990, in the conventions of [`super`]):
//!
//! s = w − ∂u/∂x,   w = (ξ − φy, η + φx),
//!
//! with one creepage (ξ, η, φ) on an ellipse; on a wide patch whose rolling radius varies
//! across y each point has its own, w_I = (ξ_I − φ_I y_I, η_I + φ_I x_I).
//!
//! subject to Coulomb's law with the bound g = μp:
//! |τ| < g ⇒ s = 0 (stick), |τ| = g ⇒ τ = −g s/|s| (slip).
//!
//! # Discretisation
//! The patch lies on a rectangular grid of equal δx × δy elements ([`GridPatch`]), each with its
//! own pressure (0 out of contact) and creepage; tractions are constant per element. Two grids
//! are built here. [`GridPatch::ellipse`]: [−a, a] × [−b, b] cut into `grid_x` × `grid_y`
//! elements, an element whose centre lies inside the ellipse in contact with the Hertz pressure
//! at its centre. [`GridPatch::strips`]: a semi-Hertzian patch (strips of width w_k at y_k with
//! p = p_k√(1 − x²/a_k²) on |x| < a_k and creepage (ξ_k, η_k, φ_k), as
//! [`crate::contact::normal::semi_hertz`] and FASTSIM's strip march describe them) over
//! [−a_max, a_max] × its lateral extent, each grid column taking the strip nearest its centre;
//! with one column per strip the grid columns are FASTSIM's strips, and the neck (strips of
//! small a_k) is resolved where δx/2 < a_k. Both scale the pressures so that the discrete
//! pressures carry exactly N.
//!
//! The displacement at the centre x_I of element I is u_I = Σ_J A_IJ τ_J, with A the surface
//! displacement of both half-spaces under a uniformly loaded rectangle (Cerruti's point-force
//! solution, Johnson 1985 ch. 3, integrated; doubled for two bodies loaded oppositely):
//!
//! A_xx = (1/(πG)) ∬ [(1 − ν)/ρ + ν ξ²/ρ³], A_yy = (1/(πG)) ∬ [(1 − ν)/ρ + ν η²/ρ³],
//! A_xy = (1/(πG)) ∬ ν ξη/ρ³,
//!
//! integrated in closed form over the element with the primitives
//! ∬ 1/ρ = ξ ln(η + ρ) + η ln(ξ + ρ), ∬ ξ²/ρ³ = η ln(ξ + ρ), ∬ ξη/ρ³ = −ρ \[der\].
//! The convective derivative is the backward difference along the flow, −∂u/∂x ≈ (u_I − u_I')/δx,
//! u_I' the displacement at the point δx upstream (x_I + δx, evaluated with the same influence
//! coefficients, inside or outside the patch), as in CONTACT's steady-state scheme (Kalker
//! 1990). So s_I = w_I + Σ_J B_IJ τ_J with B_IJ = (A(x_I − x_J) − A(x_I + δx − x_J))/δx.
//!
//! # Solver
//! The steady state is reached as the limit of the transient problem (Kalker 1990): roll the bodies on by δx per step, the previous step's tractions τ' giving
//! u' = Σ_J A(x_I + δx − x_J) τ'_J. Within a step u' is known and the slip
//! s_I = w_I + (u_I − u'_I)/δx involves the symmetric, positive definite A only, so the step is
//! Kalker's variational problem: minimise ½τᵀAτ/δx + Σ_I (w_I − u'_I/δx)·τ_I over |τ_I| ≤ μp_I,
//! convex, solved by projected Gauss–Seidel element by element (Kalker's KOMBI likewise updates
//! each element's stick/slip state as an active set during the iteration). For element I with
//! the others held, s_I = r + D τ_I with D = A_II/δx diagonal (its cross term vanishes by
//! symmetry). Stick: τ_I = −D⁻¹r if |τ_I| ≤ g_I = μp_I. Otherwise slip:
//! τ_I = −g_I (r_x/(g_I D_xx + λ), r_y/(g_I D_yy + λ)) with λ > 0 the root of
//! (r_x/(g_I D_xx + λ))² + (r_y/(g_I D_yy + λ))² = 1, found by Newton's method (monotone from
//! λ = 0, the function being convex and decreasing); then s_I = −λτ_I/g_I opposes τ_I as Coulomb
//! requires \[der\]. The steps stop when no traction changes by more than
//! [`ExactTangential::tolerance`] times μ p_max from one step to the next (the sweeps within a
//! step go to a tenth of that): the tractions then satisfy the steady equations above. (Tried
//! and measured to diverge: Gauss–Seidel on the steady equations directly, whose matrix B is
//! neither symmetric nor diagonally dominant, and steps cut short at one to four sweeps.)

use super::{ContactPatch, CreepForces, Creepage, StripPatch};
use crate::contact::normal::Material;
use std::f64::consts::PI;

/// Largest number of elements along x or y (a 200 × 200 grid takes hours; 20 × 20 a second).
pub const MAX_GRID: usize = 200;

/// Reasons the exact solver gives no answer.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ExactError {
    /// The grid has no element, or more than [`MAX_GRID`], along one direction.
    #[error("the grid needs 1 to {MAX_GRID} elements in each direction, got {grid_x} × {grid_y}")]
    GridSize {
        /// Elements along x.
        grid_x: usize,
        /// Elements along y.
        grid_y: usize,
    },
    /// An input is not finite or out of its range.
    #[error("{name} = {value}: {rule}")]
    Input {
        /// The input at fault.
        name: &'static str,
        /// Its value.
        value: f64,
        /// The rule it breaks.
        rule: &'static str,
    },
    /// The iteration did not reach the tolerance within the sweep limit.
    #[error(
        "no convergence after {sweeps} sweeps (largest traction change {change:e} of μ p_max)"
    )]
    NotConverged {
        /// Sweeps done.
        sweeps: usize,
        /// Largest relative traction change in the last sweep.
        change: f64,
    },
}

/// Kalker's exact steady-rolling solver on a discretised patch (see module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExactTangential {
    /// Material of wheel and rail (quasi-identical bodies).
    pub material: Material,
    /// Coulomb friction coefficient μ (-).
    pub friction_coefficient: f64,
    /// Elements along the rolling direction x over the patch length ([−a, a], [−a_max, a_max]).
    pub grid_x: usize,
    /// Elements across y over the patch width ([−b, b], the strips' extent).
    pub grid_y: usize,
    /// Convergence tolerance on the traction change from one rolling step to the next, relative to μ p_max (-).
    pub tolerance: f64,
    /// Largest number of Gauss–Seidel sweeps, over all steps.
    pub max_sweeps: usize,
}

/// Solution of the exact problem: forces and the stick/slip state.
#[derive(Debug, Clone, PartialEq)]
pub struct ExactSolution {
    /// Total forces of the rail on the wheel (N, N, N·m).
    pub forces: CreepForces,
    /// Elements in contact.
    pub contact_elements: usize,
    /// Elements in slip (|τ| = μp).
    pub slip_elements: usize,
    /// Gauss–Seidel sweeps used.
    pub sweeps: usize,
}

/// Displacement-difference influence of one uniformly loaded element, per unit traction (m/Pa).
#[derive(Debug, Clone, Copy, Default)]
struct Influence {
    xx: f64,
    yy: f64,
    xy: f64,
}

/// x·ln(y + √(x² + y²)), continuous with value 0 at x = 0, without cancellation for y < 0 (m·ln m).
fn x_log(x: f64, y: f64) -> f64 {
    if x == 0.0 {
        return 0.0;
    }
    let rho = x.hypot(y);
    if y >= 0.0 {
        x * (y + rho).ln()
    } else {
        // y + ρ = x²/(ρ − y) for y < 0.
        x * (2.0 * x.abs().ln() - (rho - y).ln())
    }
}

impl Influence {
    /// Primitives of the Cerruti kernels at corner (ξ, η), without the factor 1/(πG) (m).
    fn primitive(xi: f64, eta: f64, nu: f64) -> Influence {
        let along_x = x_log(xi, eta);
        let along_y = x_log(eta, xi);
        Influence {
            xx: (1.0 - nu) * along_x + along_y,
            yy: along_x + (1.0 - nu) * along_y,
            xy: -nu * xi.hypot(eta),
        }
    }

    /// Influence at offset (ξ, η) from the centre of a δx × δy element, ∬ kernel/(πG) (m/Pa).
    fn of_element(xi: f64, eta: f64, dx: f64, dy: f64, material: &Material) -> Influence {
        let nu = material.poisson_ratio;
        let (hx, hy) = (0.5 * dx, 0.5 * dy);
        let corners = [
            (xi + hx, eta + hy, 1.0),
            (xi - hx, eta + hy, -1.0),
            (xi + hx, eta - hy, -1.0),
            (xi - hx, eta - hy, 1.0),
        ];
        let scale = 1.0 / (PI * material.shear_modulus);
        corners
            .iter()
            .fold(Influence::default(), |acc, &(x, y, sign)| {
                let p = Influence::primitive(x, y, nu);
                Influence {
                    xx: acc.xx + sign * scale * p.xx,
                    yy: acc.yy + sign * scale * p.yy,
                    xy: acc.xy + sign * scale * p.xy,
                }
            })
    }
}

/// Influence coefficients A on the grid, tabulated by element offset (Toeplitz) (m/Pa).
struct InfluenceTable {
    /// A at x-offset x_I − x_J = m δx, m ∈ [−(nx − 1), nx], and y-offset y_I − y_J = k δy,
    /// k ∈ [−(ny − 1), ny − 1].
    table: Vec<Influence>,
    nx: usize,
    ny: usize,
}

impl InfluenceTable {
    /// A of every offset on an `nx` × `ny` grid of δx × δy elements (m/Pa).
    fn new(nx: usize, ny: usize, dx: f64, dy: f64, material: &Material) -> Self {
        let mut table = Vec::with_capacity(2 * nx * (2 * ny - 1));
        for m in 0..2 * nx {
            let xi = (m as f64 - (nx as f64 - 1.0)) * dx;
            for k in 0..2 * ny - 1 {
                let eta = (k as f64 - (ny as f64 - 1.0)) * dy;
                table.push(Influence::of_element(xi, eta, dx, dy, material));
            }
        }
        Self { table, nx, ny }
    }

    /// A between the point `shift` elements upstream of element I = (i, j) and element J (m/Pa).
    fn between(&self, (i, j): (usize, usize), (ip, jp): (usize, usize), shift: usize) -> Influence {
        // x_I − x_J = (i' − i) δx and y_I − y_J = (j − j') δy on this grid.
        let m = ip + self.nx - 1 + shift - i;
        let k = j + self.ny - 1 - jp;
        self.table[m * (2 * self.ny - 1) + k]
    }
}

/// An element in contact: grid indices, centre, traction bound μp and rigid slip w.
struct Element {
    index: (usize, usize),
    x: f64,
    y: f64,
    bound: f64,
    rigid_slip: (f64, f64),
}

/// A patch on a rectangular grid of equal δx × δy elements, each with its own normal pressure
/// and creepage: the general input of [`ExactTangential::solve_grid`].
#[derive(Debug, Clone, PartialEq)]
pub struct GridPatch {
    /// x of the grid's leading edge; row i has its centre at x_i = x_lead − (i + ½)δx (m).
    pub leading_x: f64,
    /// y of the grid's lower edge; column j has its centre at y_j = y_low + (j + ½)δy (m).
    pub lower_y: f64,
    /// Element length δx along the rolling direction (m).
    pub element_length: f64,
    /// Element width δy across it (m).
    pub element_width: f64,
    /// Rows along x.
    pub grid_x: usize,
    /// Columns along y.
    pub grid_y: usize,
    /// Normal pressure of element (i, j) at index i·grid_y + j, 0 out of contact (Pa).
    pub pressure: Vec<f64>,
    /// Creepage (ξ_I, η_I, φ_I) of each element, indexed as `pressure`; its rigid slip is
    /// w_I = (ξ_I − φ_I y_I, η_I + φ_I x_I) (-, -, 1/m).
    pub creepage: Vec<Creepage>,
}

/// Rejects a grid with no element, or more than [`MAX_GRID`], along one direction.
fn check_grid_size(grid_x: usize, grid_y: usize) -> Result<(), ExactError> {
    let allowed = 1..=MAX_GRID;
    if allowed.contains(&grid_x) && allowed.contains(&grid_y) {
        Ok(())
    } else {
        Err(ExactError::GridSize { grid_x, grid_y })
    }
}

/// The first failed check of `(name, value, passes, rule)`, as an input error.
fn first_failure(checks: &[(&'static str, f64, bool, &'static str)]) -> Result<(), ExactError> {
    match checks.iter().find(|c| !c.2) {
        Some(&(name, value, _, rule)) => Err(ExactError::Input { name, value, rule }),
        None => Ok(()),
    }
}

/// The rule a positive, finite input breaks.
const POSITIVE: &str = "must be positive and finite";

impl GridPatch {
    /// Centre (x_i, y_j) = (x_lead − (i + ½)δx, y_low + (j + ½)δy) of element (i, j) (m).
    pub fn centre(&self, i: usize, j: usize) -> (f64, f64) {
        (
            self.leading_x - (i as f64 + 0.5) * self.element_length,
            self.lower_y + (j as f64 + 0.5) * self.element_width,
        )
    }

    /// Normal force carried by the grid, N = Σ p_I δx δy (N).
    pub fn normal_force(&self) -> f64 {
        self.pressure.iter().sum::<f64>() * self.element_length * self.element_width
    }

    /// Scales the pressures, p_I ← p_I N/(Σ p_J δxδy), so the grid carries N = `normal_force`
    /// exactly (Pa); an unloaded grid stays unloaded.
    fn carry(&mut self, normal_force: f64) {
        let carried = self.normal_force();
        if carried > 0.0 {
            let scale = normal_force / carried;
            self.pressure.iter_mut().for_each(|p| *p *= scale);
        }
    }

    /// Hertz's pressure p ∝ √(1 − x²/a² − y²/b²) at the element centres of a `grid_x` × `grid_y`
    /// grid over [−a, a] × [−b, b], scaled to carry N exactly, one creepage everywhere (Pa).
    pub fn ellipse(
        patch: &ContactPatch,
        creepage: &Creepage,
        grid_x: usize,
        grid_y: usize,
    ) -> Self {
        let (a, b) = (patch.a, patch.b);
        let mut grid = Self {
            leading_x: a,
            lower_y: -b,
            element_length: 2.0 * a / grid_x as f64,
            element_width: 2.0 * b / grid_y as f64,
            grid_x,
            grid_y,
            pressure: Vec::with_capacity(grid_x * grid_y),
            creepage: vec![*creepage; grid_x * grid_y],
        };
        for i in 0..grid_x {
            for j in 0..grid_y {
                let (x, y) = grid.centre(i, j);
                let r = 1.0 - (x / a).powi(2) - (y / b).powi(2);
                grid.pressure.push(r.max(0.0).sqrt());
            }
        }
        grid.carry(patch.normal_force);
        grid
    }

    /// A semi-Hertzian patch on a `grid_x` × `grid_y` grid over [−a_max, a_max] × the strips'
    /// lateral extent: element (i, j) takes strip k nearest y_j, pressure
    /// p_k√(1 − x_i²/a_k²) on |x_i| < a_k scaled to carry N exactly, creepage
    /// (ξ_k + φ_k y_k, η_k, φ_k) so that its rigid slip is (ξ_k − φ_k(y_j − y_k), η_k + φ_k x_i)
    /// (Pa, -, -, 1/m); `None` without a loaded strip.
    pub fn strips(patch: &StripPatch, grid_x: usize, grid_y: usize) -> Option<Self> {
        let loaded = || {
            patch
                .strips
                .iter()
                .zip(patch.creepages)
                .filter(|(s, _)| s.half_length > 0.0 && s.peak_pressure > 0.0 && s.width > 0.0)
        };
        let a_max = loaded().map(|(s, _)| s.half_length).fold(0.0, f64::max);
        let (low, high) = loaded().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), (s, _)| {
            (
                lo.min(s.lateral - 0.5 * s.width),
                hi.max(s.lateral + 0.5 * s.width),
            )
        });
        if !(a_max > 0.0 && high > low) {
            return None;
        }
        let mut grid = Self {
            leading_x: a_max,
            lower_y: low,
            element_length: 2.0 * a_max / grid_x as f64,
            element_width: (high - low) / grid_y as f64,
            grid_x,
            grid_y,
            pressure: vec![0.0; grid_x * grid_y],
            creepage: vec![Creepage::default(); grid_x * grid_y],
        };
        for j in 0..grid_y {
            let y = grid.centre(0, j).1;
            let nearest = loaded()
                .min_by(|(s, _), (t, _)| (s.lateral - y).abs().total_cmp(&(t.lateral - y).abs()));
            let Some((strip, c)) = nearest else {
                continue;
            };
            let creepage =
                Creepage::new(c.longitudinal + c.spin * strip.lateral, c.lateral, c.spin);
            for i in 0..grid_x {
                let u = grid.centre(i, j).0 / strip.half_length;
                let k = i * grid_y + j;
                grid.pressure[k] = strip.peak_pressure * ((1.0 - u) * (1.0 + u)).max(0.0).sqrt();
                grid.creepage[k] = creepage;
            }
        }
        grid.carry(patch.equivalent.normal_force);
        Some(grid)
    }
}

/// Traction of one element with the others held: stick if −D⁻¹r fits the bound, else Coulomb slip (Pa).
fn local_traction(r: (f64, f64), d: (f64, f64), bound: f64) -> (f64, f64) {
    let stick = (-r.0 / d.0, -r.1 / d.1);
    if stick.0.hypot(stick.1) <= bound {
        return stick;
    }
    // Newton on f(λ) = Σ (r_k/(g D_k + λ))² − 1, convex and decreasing for λ ≥ 0, f(0) > 0.
    let (gx, gy) = (bound * d.0, bound * d.1);
    let mut lambda = 0.0_f64;
    for _ in 0..100 {
        let (ex, ey) = (r.0 / (gx + lambda), r.1 / (gy + lambda));
        let f = ex * ex + ey * ey - 1.0;
        let slope = -2.0 * (ex * ex / (gx + lambda) + ey * ey / (gy + lambda));
        let step = f / slope;
        lambda -= step;
        if step.abs() <= 1e-15 * (lambda + gx.min(gy)) {
            break;
        }
    }
    let (ex, ey) = (r.0 / (gx + lambda), r.1 / (gy + lambda));
    let norm = ex.hypot(ey);
    (-bound * ex / norm, -bound * ey / norm)
}

impl ExactTangential {
    /// Solver for `material` at friction μ on a `grid_x` × `grid_y` grid, tolerance 1e-5, 100 000 sweeps.
    pub fn new(
        material: Material,
        friction_coefficient: f64,
        grid_x: usize,
        grid_y: usize,
    ) -> Self {
        Self {
            material,
            friction_coefficient,
            grid_x,
            grid_y,
            tolerance: 1e-5,
            max_sweeps: 100_000,
        }
    }

    /// Checks the solver's own settings: friction, material and tolerance.
    fn check_settings(&self) -> Result<(), ExactError> {
        first_failure(&[
            (
                "friction_coefficient",
                self.friction_coefficient,
                self.friction_coefficient > 0.0 && self.friction_coefficient.is_finite(),
                POSITIVE,
            ),
            (
                "shear_modulus",
                self.material.shear_modulus,
                self.material.shear_modulus > 0.0 && self.material.shear_modulus.is_finite(),
                POSITIVE,
            ),
            (
                "poisson_ratio",
                self.material.poisson_ratio,
                (0.0..=0.5).contains(&self.material.poisson_ratio),
                "must be in [0, 0.5]",
            ),
            (
                "tolerance",
                self.tolerance,
                self.tolerance > 0.0 && self.tolerance.is_finite(),
                POSITIVE,
            ),
        ])
    }

    /// Checks a grid patch: its size, element dimensions, pressures (≥ 0, some > 0) and creepages.
    fn check_grid(&self, grid: &GridPatch) -> Result<(), ExactError> {
        check_grid_size(grid.grid_x, grid.grid_y)?;
        let (dx, dy) = (grid.element_length, grid.element_width);
        let count = (grid.grid_x * grid.grid_y) as f64;
        let bad_pressure = grid
            .pressure
            .iter()
            .copied()
            .find(|p| !(p.is_finite() && *p >= 0.0));
        let bad_creepage = grid
            .creepage
            .iter()
            .flat_map(|c| [c.longitudinal, c.lateral, c.spin])
            .find(|v| !v.is_finite());
        first_failure(&[
            ("element_length", dx, dx > 0.0 && dx.is_finite(), POSITIVE),
            ("element_width", dy, dy > 0.0 && dy.is_finite(), POSITIVE),
            (
                "leading_x",
                grid.leading_x,
                grid.leading_x.is_finite(),
                "must be finite",
            ),
            (
                "lower_y",
                grid.lower_y,
                grid.lower_y.is_finite(),
                "must be finite",
            ),
            (
                "pressure count",
                grid.pressure.len() as f64,
                grid.pressure.len() as f64 == count,
                "must equal grid_x · grid_y",
            ),
            (
                "creepage count",
                grid.creepage.len() as f64,
                grid.creepage.len() as f64 == count,
                "must equal grid_x · grid_y",
            ),
            (
                "pressure",
                bad_pressure.unwrap_or(0.0),
                bad_pressure.is_none(),
                "must be finite and non-negative",
            ),
            (
                "creepage",
                bad_creepage.unwrap_or(0.0),
                bad_creepage.is_none(),
                "must be finite",
            ),
            (
                "normal_force",
                grid.normal_force(),
                grid.normal_force() > 0.0,
                "some element must be in contact",
            ),
        ])
    }

    /// Steady rolling forces on the Hertz ellipse `patch` at one `creepage`: the solver's
    /// `grid_x` × `grid_y` [`GridPatch::ellipse`] through [`Self::solve_grid`] (N, N, N·m).
    pub fn solve(
        &self,
        patch: &ContactPatch,
        creepage: &Creepage,
    ) -> Result<ExactSolution, ExactError> {
        check_grid_size(self.grid_x, self.grid_y)?;
        first_failure(&[
            ("a", patch.a, patch.a > 0.0 && patch.a.is_finite(), POSITIVE),
            ("b", patch.b, patch.b > 0.0 && patch.b.is_finite(), POSITIVE),
            (
                "normal_force",
                patch.normal_force,
                patch.normal_force > 0.0 && patch.normal_force.is_finite(),
                POSITIVE,
            ),
        ])?;
        self.check_settings()?;
        // Never empty: the element nearest the centre lies within half an element of it.
        self.solve_grid(&GridPatch::ellipse(
            patch,
            creepage,
            self.grid_x,
            self.grid_y,
        ))
    }

    /// Steady rolling forces on a semi-Hertzian patch given strip by strip: the solver's
    /// `grid_x` × `grid_y` [`GridPatch::strips`] through [`Self::solve_grid`] (N, N, N·m).
    pub fn solve_strips(&self, patch: &StripPatch) -> Result<ExactSolution, ExactError> {
        check_grid_size(self.grid_x, self.grid_y)?;
        let n = patch.equivalent.normal_force;
        first_failure(&[("normal_force", n, n > 0.0 && n.is_finite(), POSITIVE)])?;
        let grid = GridPatch::strips(patch, self.grid_x, self.grid_y).ok_or(ExactError::Input {
            name: "strips",
            value: patch.strips.len() as f64,
            rule: "some strip must carry pressure over a positive length and width",
        })?;
        self.solve_grid(&grid)
    }

    /// Steady rolling forces of the rail on the wheel by Kalker's exact theory on any grid
    /// patch (module docs), F = Σ τ_I δxδy, M_z = Σ (x_I τ_y − y_I τ_x) δxδy (N, N, N·m).
    pub fn solve_grid(&self, grid: &GridPatch) -> Result<ExactSolution, ExactError> {
        self.check_settings()?;
        self.check_grid(grid)?;
        let (nx, ny) = (grid.grid_x, grid.grid_y);
        let (dx, dy) = (grid.element_length, grid.element_width);
        let mu = self.friction_coefficient;
        let mut elements = Vec::new();
        for i in 0..nx {
            for j in 0..ny {
                let k = i * ny + j;
                if grid.pressure[k] > 0.0 {
                    let (x, y) = grid.centre(i, j);
                    let c = &grid.creepage[k];
                    elements.push(Element {
                        index: (i, j),
                        x,
                        y,
                        bound: mu * grid.pressure[k],
                        rigid_slip: (c.longitudinal - c.spin * y, c.lateral + c.spin * x),
                    });
                }
            }
        }
        let influence = InfluenceTable::new(nx, ny, dx, dy, &self.material);
        let own = influence.between((0, 0), (0, 0), 0);
        let d = (own.xx / dx, own.yy / dx);
        let peak_bound = elements.iter().map(|e| e.bound).fold(0.0, f64::max);

        let n = elements.len();
        let mut traction = vec![(0.0_f64, 0.0_f64); n];
        // u = Aτ at the element centres, and u' = A_upstream τ of the previous step.
        let mut displacement = vec![(0.0_f64, 0.0_f64); n];
        let mut sweeps = 0;
        loop {
            let previous = traction.clone();
            let upstream: Vec<(f64, f64)> = elements
                .iter()
                .map(|e| {
                    elements
                        .iter()
                        .zip(&previous)
                        .fold((0.0, 0.0), |acc, (f, t)| {
                            let c = influence.between(e.index, f.index, 1);
                            (
                                acc.0 + c.xx * t.0 + c.xy * t.1,
                                acc.1 + c.xy * t.0 + c.yy * t.1,
                            )
                        })
                })
                .collect();
            // Projected Gauss–Seidel on the step's convex problem.
            loop {
                sweeps += 1;
                let mut change = 0.0_f64;
                for (i, element) in elements.iter().enumerate() {
                    let old = traction[i];
                    let s = (
                        element.rigid_slip.0 + (displacement[i].0 - upstream[i].0) / dx,
                        element.rigid_slip.1 + (displacement[i].1 - upstream[i].1) / dx,
                    );
                    let r = (s.0 - d.0 * old.0, s.1 - d.1 * old.1);
                    let new = local_traction(r, d, element.bound);
                    let delta = (new.0 - old.0, new.1 - old.1);
                    if delta == (0.0, 0.0) {
                        continue;
                    }
                    change = change.max(delta.0.hypot(delta.1));
                    traction[i] = new;
                    for (k, other) in elements.iter().enumerate() {
                        let c = influence.between(other.index, element.index, 0);
                        displacement[k].0 += c.xx * delta.0 + c.xy * delta.1;
                        displacement[k].1 += c.xy * delta.0 + c.yy * delta.1;
                    }
                }
                if change / peak_bound <= 0.1 * self.tolerance {
                    break;
                }
                if sweeps >= self.max_sweeps || !change.is_finite() {
                    return Err(ExactError::NotConverged {
                        sweeps,
                        change: change / peak_bound,
                    });
                }
            }
            let step_change = traction
                .iter()
                .zip(&previous)
                .map(|(t, p)| (t.0 - p.0).hypot(t.1 - p.1))
                .fold(0.0, f64::max)
                / peak_bound;
            if step_change <= self.tolerance {
                break;
            }
            if sweeps >= self.max_sweeps {
                return Err(ExactError::NotConverged {
                    sweeps,
                    change: step_change,
                });
            }
        }

        let area = dx * dy;
        let mut forces = CreepForces::default();
        let mut slip_elements = 0;
        for (e, t) in elements.iter().zip(&traction) {
            forces.fx += t.0 * area;
            forces.fy += t.1 * area;
            forces.mz += (e.x * t.1 - e.y * t.0) * area;
            if t.0.hypot(t.1) >= e.bound * (1.0 - 1e-9) {
                slip_elements += 1;
            }
        }
        Ok(ExactSolution {
            forces,
            contact_elements: n,
            slip_elements,
            sweeps,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::normal::semi_hertz::PatchStrip;
    use crate::contact::tangential::kalker::KalkerCoefficients;

    const MU: f64 = 0.3;
    const Q: f64 = 1.0e5;

    fn patch(a_over_b: f64) -> ContactPatch {
        // Same area for every shape: ab = 25 mm².
        let b = 5.0e-3 / a_over_b.sqrt();
        ContactPatch {
            a: a_over_b * b,
            b,
            normal_force: Q,
        }
    }

    fn solver(grid: usize) -> ExactTangential {
        ExactTangential::new(Material::steel(), MU, grid, grid)
    }

    /// Creepage of normalised magnitude υ = G ab C |creepage| / (3μN) along `direction`.
    fn normalised(p: &ContactPatch, c: f64, upsilon: f64) -> f64 {
        3.0 * MU * Q * upsilon / (Material::steel().shear_modulus * p.a * p.b * c)
    }

    /// Linear coefficients −F/(G ab creepage) of the reference at υ = 0.001 (no slip): C11, C22, C23.
    fn reference_coefficients(a_over_b: f64, grid: usize) -> [f64; 3] {
        let p = patch(a_over_b);
        let c = KalkerCoefficients::at(a_over_b, 0.28);
        let g = Material::steel().shear_modulus;
        let s = solver(grid);
        let xi = normalised(&p, c.c11, 1e-3);
        let eta = normalised(&p, c.c22, 1e-3);
        let phi = normalised(&p, c.c23 * (p.a * p.b).sqrt(), 1e-3);
        let fx = s.solve(&p, &Creepage::new(xi, 0.0, 0.0)).unwrap();
        let fy = s.solve(&p, &Creepage::new(0.0, eta, 0.0)).unwrap();
        let fs = s.solve(&p, &Creepage::new(0.0, 0.0, phi)).unwrap();
        assert_eq!(fx.slip_elements + fy.slip_elements + fs.slip_elements, 0);
        let gab = g * p.a * p.b;
        [
            -fx.forces.fx / (gab * xi),
            -fy.forces.fy / (gab * eta),
            -fs.forces.fy / (gab * (p.a * p.b).sqrt() * phi),
        ]
    }

    #[test]
    fn linear_limit_converges_to_kalkers_coefficients() {
        // Kalker 1990, Table E.3 (ν = 0.28 column) [pub]. Measured: 10 × 10 within 7.5 %,
        // 20 × 20 within 4 % (C11, C22 from above, C23 from below), every error smaller on 20.
        for a_over_b in [0.2, 1.0, 5.0] {
            let c = KalkerCoefficients::at(a_over_b, 0.28);
            let table = [c.c11, c.c22, c.c23];
            let coarse = reference_coefficients(a_over_b, 10);
            let fine = reference_coefficients(a_over_b, 20);
            for k in 0..3 {
                let (e10, e20) = (coarse[k] / table[k] - 1.0, fine[k] / table[k] - 1.0);
                assert!(e20.abs() < 0.04, "a/b {a_over_b} C{k}: {e20:+.4}");
                assert!(e10.abs() < 0.075, "a/b {a_over_b} C{k}: {e10:+.4}");
                assert!(
                    e20.abs() < e10.abs(),
                    "a/b {a_over_b} C{k}: {e10:+.4} → {e20:+.4}"
                );
            }
        }
    }

    #[test]
    fn large_creepage_saturates_at_mu_n_against_the_creepage() {
        for a_over_b in [0.2, 1.0, 5.0] {
            let p = patch(a_over_b);
            let c = KalkerCoefficients::at(a_over_b, 0.28);
            let along = |upsilon: f64| {
                (
                    normalised(&p, c.c11, upsilon),
                    normalised(&p, c.c22, upsilon),
                )
            };
            let ((xi, eta), (xi30, eta30)) = (along(3.0), along(30.0));
            // Pure creepage: the force lies along it by symmetry (up to the sweep order, within
            // the tolerance). Combined: the elastic part of
            // the slip, anisotropic (C11 ≠ C22), tilts the tractions away from −w by an angle
            // that falls like 1/υ (5 % at υ = 3), so the direction is checked at υ = 30.
            for (creepage, direction_tolerance) in [
                (Creepage::new(xi, 0.0, 0.0), 1e-4),
                (Creepage::new(0.0, -eta, 0.0), 1e-4),
                (Creepage::new(-0.6 * xi30, 0.8 * eta30, 0.0), 1e-2),
            ] {
                let r = solver(20).solve(&p, &creepage).unwrap();
                assert_eq!(r.slip_elements, r.contact_elements);
                let f = r.forces;
                let s = creepage.translational_magnitude();
                assert!(
                    (f.tangential_magnitude() / (MU * Q) - 1.0).abs() < 1e-4,
                    "{f:?}"
                );
                let (dx, dy) = (
                    f.fx / (MU * Q) + creepage.longitudinal / s,
                    f.fy / (MU * Q) + creepage.lateral / s,
                );
                assert!(
                    dx.abs() < direction_tolerance && dy.abs() < direction_tolerance,
                    "a/b {a_over_b}: {dx:e} {dy:e}"
                );
            }
        }
    }

    #[test]
    fn reversed_creepage_reverses_the_forces() {
        let p = patch(0.5);
        let s = solver(12);
        for (c, reversed) in [
            (
                Creepage::new(4e-4, 0.0, 0.0),
                Creepage::new(-4e-4, 0.0, 0.0),
            ),
            (
                Creepage::new(0.0, 6e-4, 0.0),
                Creepage::new(0.0, -6e-4, 0.0),
            ),
            (
                Creepage::new(3e-4, -2e-4, 0.5),
                Creepage::new(-3e-4, 2e-4, -0.5),
            ),
        ] {
            let f = s.solve(&p, &c).unwrap().forces;
            let g = s.solve(&p, &reversed).unwrap().forces;
            assert!(f.tangential_magnitude() > 0.1 * MU * Q);
            assert!((f.fx + g.fx).abs() < 1e-9 * Q, "{f:?} {g:?}");
            assert!((f.fy + g.fy).abs() < 1e-9 * Q, "{f:?} {g:?}");
            assert!((f.mz + g.mz).abs() < 1e-9 * Q * p.a, "{f:?} {g:?}");
        }
        // Pure longitudinal creepage gives no lateral force (the sweep order breaks the y
        // symmetry only within the tolerance).
        let f = s.solve(&p, &Creepage::new(4e-4, 0.0, 0.0)).unwrap().forces;
        assert!(
            f.fy.abs() < 1e-4 * MU * Q && f.mz.abs() < 1e-4 * MU * Q * p.a,
            "{f:?}"
        );
    }

    #[test]
    fn own_influence_has_no_cross_term() {
        let m = Material::steel();
        for (dx, dy) in [(1e-3, 1e-3), (2e-4, 1e-3), (1e-3, 3e-4)] {
            for offset in [0.0, dx] {
                let c = Influence::of_element(offset, 0.0, dx, dy, &m);
                assert!(c.xy.abs() < 1e-12 * c.xx, "{c:?}");
                assert!(c.xx > 0.0 && c.yy > 0.0);
            }
        }
        // Far away, the element acts as a point force (Cerruti): u_x = F((1 − ν)/ρ + νx²/ρ³)/(πG).
        let (x, y, d) = (7e-2, 3e-2, 1e-4);
        let c = Influence::of_element(x, y, d, d, &m);
        let rho = f64::hypot(x, y);
        let point = d * d / (PI * m.shear_modulus) * (0.72 / rho + 0.28 * x * x / rho.powi(3));
        assert!((c.xx / point - 1.0).abs() < 1e-5, "{} {point}", c.xx);
    }

    /// The Hertz ellipse of `p` cut into `columns` strips of width 2b/columns, strip j with
    /// half-length a√(1 − v²), peak pressure ∝ √(1 − v²) and the creepage of its centre y_j,
    /// (ξ − φy_j, η, φ), as a semi-Hertzian patch gives them.
    fn ellipse_strips(
        p: &ContactPatch,
        c: &Creepage,
        columns: usize,
    ) -> (Vec<PatchStrip>, Vec<Creepage>) {
        let dy = 2.0 * p.b / columns as f64;
        (0..columns)
            .map(|j| {
                let y = -p.b + (j as f64 + 0.5) * dy;
                let root = (1.0 - (y / p.b).powi(2)).sqrt();
                let strip = PatchStrip {
                    lateral: y,
                    width: dy,
                    half_length: p.a * root,
                    peak_pressure: 1e9 * root,
                    source: j,
                };
                let creepage = Creepage::new(c.longitudinal - c.spin * y, c.lateral, c.spin);
                (strip, creepage)
            })
            .unzip()
    }

    #[test]
    fn strips_of_a_hertz_ellipse_reproduce_the_elliptic_solve() {
        // One grid column per strip (odd, so the centre strip has the full length 2a): the
        // strip path builds the same elements, pressures and rigid slips as the ellipse, so
        // the forces agree to rounding, in partial slip with spin as in the linear limit.
        for (a_over_b, creepage) in [
            (0.5, Creepage::new(4e-4, -3e-4, 0.8)),
            (2.0, Creepage::new(-2e-5, 1e-5, -0.1)),
        ] {
            let p = patch(a_over_b);
            let (strips, creepages) = ellipse_strips(&p, &creepage, 13);
            let strip_patch = StripPatch {
                strips: &strips,
                creepages: &creepages,
                equivalent: p,
            };
            let s = ExactTangential::new(Material::steel(), MU, 16, 13);
            let ellipse = s.solve(&p, &creepage).unwrap();
            let general = s.solve_strips(&strip_patch).unwrap();
            let grid = GridPatch::strips(&strip_patch, 16, 13).unwrap();
            assert!((grid.normal_force() / Q - 1.0).abs() < 1e-12);
            assert_eq!(ellipse.contact_elements, general.contact_elements);
            assert_eq!(ellipse.slip_elements, general.slip_elements);
            let (f, g) = (ellipse.forces, general.forces);
            assert!(f.tangential_magnitude() > 0.05 * MU * Q, "{f:?}");
            for (got, want, scale) in [(g.fx, f.fx, Q), (g.fy, f.fy, Q), (g.mz, f.mz, Q * p.a)] {
                assert!(
                    (got - want).abs() < 1e-9 * MU * scale,
                    "a/b {a_over_b}: {g:?} against {f:?}"
                );
            }
        }
    }

    #[test]
    fn a_strip_patch_without_load_is_a_named_error() {
        let p = patch(1.0);
        let c = Creepage::new(1e-4, 0.0, 0.0);
        let (mut strips, creepages) = ellipse_strips(&p, &c, 5);
        strips.iter_mut().for_each(|s| s.peak_pressure = 0.0);
        let e = solver(5)
            .solve_strips(&StripPatch {
                strips: &strips,
                creepages: &creepages,
                equivalent: p,
            })
            .unwrap_err();
        assert!(matches!(e, ExactError::Input { name: "strips", .. }), "{e}");
    }

    #[test]
    fn zero_creepage_gives_zero_force() {
        let r = solver(8).solve(&patch(1.0), &Creepage::default()).unwrap();
        assert_eq!(r.forces, CreepForces::default());
        assert_eq!(r.slip_elements, 0);
    }

    #[test]
    fn bad_input_is_a_named_error() {
        let c = Creepage::new(1e-3, 0.0, 0.0);
        let e = ExactTangential::new(Material::steel(), MU, 0, 5)
            .solve(&patch(1.0), &c)
            .unwrap_err();
        assert!(matches!(e, ExactError::GridSize { grid_x: 0, .. }));
        let e = ExactTangential::new(Material::steel(), MU, 5, MAX_GRID + 1)
            .solve(&patch(1.0), &c)
            .unwrap_err();
        assert!(matches!(e, ExactError::GridSize { grid_y: 201, .. }), "{e}");
        let flat = ContactPatch {
            a: 0.0,
            ..patch(1.0)
        };
        let e = solver(5).solve(&flat, &c).unwrap_err();
        assert!(matches!(e, ExactError::Input { name: "a", .. }), "{e}");
        let e = solver(5)
            .solve(&patch(1.0), &Creepage::new(f64::NAN, 0.0, 0.0))
            .unwrap_err();
        assert!(matches!(e, ExactError::Input { .. }), "{e}");
        let e = ExactTangential::new(Material::steel(), f64::INFINITY, 5, 5)
            .solve(&patch(1.0), &c)
            .unwrap_err();
        assert!(
            e.to_string().starts_with("friction_coefficient = inf"),
            "{e}"
        );
        let hurried = ExactTangential {
            max_sweeps: 2,
            ..solver(10)
        };
        let e = hurried.solve(&patch(1.0), &c).unwrap_err();
        assert!(
            matches!(e, ExactError::NotConverged { sweeps: 2, .. }),
            "{e}"
        );
    }

    /// Grid study in partial slip (a/b = 1, longitudinal): measured |F|/(μN) at υ = 0.2, 0.4, 0.7
    /// on 10, 20, 40: 0.5299, 0.8430, 0.9990; 0.5116, 0.8237, 0.9960; 0.5045, 0.8145, 0.9924.
    /// About a minute in release; `cargo test -p tractive --release --lib exact -- --ignored`.
    #[test]
    #[ignore]
    fn partial_slip_converges_with_the_grid() {
        let p = patch(1.0);
        let c = KalkerCoefficients::at(1.0, 0.28);
        let force = |grid: usize, upsilon: f64| {
            let xi = normalised(&p, c.c11, upsilon);
            let r = solver(grid)
                .solve(&p, &Creepage::new(xi, 0.0, 0.0))
                .unwrap();
            -r.forces.fx / (MU * Q)
        };
        for upsilon in [0.2, 0.4, 0.7] {
            let (f10, f20, f40) = (force(10, upsilon), force(20, upsilon), force(40, upsilon));
            // Falling monotonically with refinement, by little from 20 × 20 on.
            assert!(f10 > f20 && f20 > f40, "υ {upsilon}: {f10} {f20} {f40}");
            assert!((f40 / f20 - 1.0).abs() < 0.015, "υ {upsilon}: {f20} {f40}");
        }
    }
}
