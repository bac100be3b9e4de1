//! The tangential traction of a patch element by element, as FASTSIM computes it
//! ([`super::fastsim::Fastsim::traction_grid`]): where each element lies, its traction bound μp,
//! its traction q = (q_x, q_y) and whether it slips. The elements' forces summed are the law's
//! creep forces.

use super::CreepForces;

/// One element of a patch in the contact frame (x rolling direction, y lateral).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TractionElement {
    /// x of the element centre (m).
    pub x: f64,
    /// y of the element centre, that of its strip (m).
    pub y: f64,
    /// Length along x (m).
    pub length: f64,
    /// Width along y, that of its strip (m).
    pub width: f64,
    /// Traction bound μp at the centre (Pa).
    pub bound: f64,
    /// Traction (q_x, q_y) of the rail on the wheel at the centre (Pa).
    pub traction: (f64, f64),
    /// True where |q| reached the bound (slip), false in adhesion (stick).
    pub slipping: bool,
}

impl TractionElement {
    /// The element's share of the creep forces by the midpoint rule: F = q·ΔA,
    /// M_z = (x q_y − y q_x)·ΔA with ΔA = length·width (N, N, N·m).
    pub fn force(&self) -> CreepForces {
        let area = self.length * self.width;
        let (qx, qy) = self.traction;
        CreepForces {
            fx: qx * area,
            fy: qy * area,
            mz: (self.x * qy - self.y * qx) * area,
        }
    }

    /// Magnitude of the traction |q| = √(q_x² + q_y²) (Pa).
    pub fn magnitude(&self) -> f64 {
        self.traction.0.hypot(self.traction.1)
    }
}

/// The elements of one patch, strip after strip, each from its leading edge.
#[derive(Debug, Clone, PartialEq)]
pub struct TractionGrid {
    /// Coulomb friction coefficient μ of the bound (-).
    pub friction_coefficient: f64,
    /// The elements.
    pub elements: Vec<TractionElement>,
}

impl TractionGrid {
    /// A grid without elements (a patch that carries nothing), friction coefficient `mu` (-).
    pub fn empty(mu: f64) -> Self {
        Self {
            friction_coefficient: mu,
            elements: Vec::new(),
        }
    }
}
