//! Both wheels of a wheelset on their rails: contact geometry from a rigid-contact table, the
//! elastic normal force of each wheel and its creep forces, and their wrench on the wheelset.
//!
//! The table gives, at the wheelset's lateral position y relative to the rails, the pose
//! (z_r, φ_r) at which both wheels just touch and each contact point's radius r, angle γ,
//! position and curvatures. The wheelset's own height z and roll φ differ from that pose by
//! (Δz, Δφ); the wheel's contact point then moves by Δr = (0, −Δφ a_z, Δz + Δφ a_y) (a its arm
//! from the axle centre) and presses into the rail by the penetration δ = −n·Δr along the rail
//! normal n = (0, ∓sin γ, cos γ) (left/right). The normal force is Hertz's N = K_H δ^(3/2)
//! (Hertz 1882), the creep forces those of the chosen law at the creepages of the moving
//! wheelset (`contact::kinematics`), and the wrench about the wheelset centre
//! F = Σ F_k, M = Σ (P_k − C) × F_k + M_z,k n_k.
//!
//! With a table over yaw too ([`WheelRail::with_yaw_table`]) the sample is interpolated
//! bilinearly in the wheelset's lateral position and yaw relative to the rails (a yaw beyond
//! the table's range takes its outermost slice), so that the yaw moves the contact points
//! forward and back and changes their angles and radii as the rigid contact at that yaw does.
//!
//! One table point per wheel describes a wheel that touches its rail in one place. Moved
//! towards its flange, the S1002 on the UIC60 1:40 touches on its tread and its flange root at
//! once, the two spans soon merging into one wide conformal overlap; past the table's fold the
//! rigid pose is lifted onto the flange and its points mean nothing. With flange patches
//! ([`WheelRail::with_semi_hertzian_flanges`]) such a wheel is carried by the semi-Hertzian
//! patches of an online search instead (below), blended linearly from its table point short of
//! the first lateral position at which its rigid contact has a second point close to touching
//! (or the fold); every other wheel keeps its table point.
//!
//! With the online search ([`WheelRail::with_online_search`]) the table only bounds the
//! lateral range: every local minimum of the wheel–rail distance at the wheelset's own pose
//! (lateral, vertical, roll and yaw) is a contact point with the penetration δ the search
//! measures along its common normal, so a wheel touching on tread and flange at once carries
//! two patches, each with its own Hertz force and creep forces. With the semi-Hertzian
//! normal contact ([`WheelRail::with_semi_hertzian_patches`]) each rigid-overlap span of the
//! search is one non-elliptic patch ([`crate::contact::non_elliptic`]) instead: its normal
//! force strip by strip, each strip's along its own normal at its own point, so a conformal
//! tread carries its load over its whole width with the contact angle turning across it; its
//! creep forces from the law's strip forces at the reference point.

use std::cell::{Cell, RefCell};
use std::rc::Rc;

use nalgebra::Vector3;

use crate::contact::geometry::{
    ContactGeometry, ContactPoint, ContactTable, PatchKind, Side, TableSample, WheelContacts,
    WheelsetPose, YawContactTable, FLANGE_CONTACT_ANGLE,
};
use crate::contact::kinematics::{axle_direction, wheelset_centre, WheelsetVelocity};
use crate::contact::non_elliptic::wheel_patches;
use crate::contact::normal::hertz::HertzShapeMemo;
use crate::contact::normal::Material;
use crate::contact::patch::{PatchLoad, WheelsetContactModel};
use crate::contact::tangential::choice::{CreepLawChoice, CreepLawError};
use crate::contact::tangential::{friction_power, CreepForceLaw, Creepage};

/// The contact of one wheelset type with its rails.
#[derive(Clone)]
pub struct WheelRail {
    table: ContactTable,
    /// Tables at several yaw angles, interpolated in yaw, when the contact points follow it.
    yaw_table: Option<Rc<YawContactTable>>,
    /// The profiles placed for a search at every evaluation, when the contact is searched online.
    online: Option<Rc<ContactGeometry<'static>>>,
    /// With the online search: semi-Hertzian patches of this many strips per span, not Hertz.
    semi_hertz_strips: Option<usize>,
    /// With the table: semi-Hertzian patches for a wheel pressed towards its flange.
    flanges: Option<FlangePatches>,
    nominal_radius: f64,
    material: Material,
    choice: CreepLawChoice,
    law: Rc<dyn CreepForceLaw>,
    /// Nadal's limit Y/Q at [`NADAL_FLANGE_ANGLE`] with the law's static friction coefficient,
    /// where it has one and the limit is positive (-).
    nadal_limit: Option<f64>,

    regularisation_speed: f64,
    /// The Hertz shapes of the latest contact points, for points whose curvatures repeat.
    hertz_shapes: Cell<HertzShapeMemo>,
    /// The latest wrenches, each with the pose and velocity it was evaluated at.
    recent: RefCell<RecentWrenches>,
}

/// Wrenches kept for poses and velocities that repeat: a finite-difference column of the
/// Jacobian moves at most one of a vehicle's wheelsets and leaves the others' inputs unchanged
/// to the bit, so with two entries per wheelset the others' wrenches are found again.
const RECENT_WRENCHES: usize = 8;

/// One wheelset's wrench and the inputs it came from.
#[derive(Debug, Clone, Copy)]
struct Evaluated {
    pose: WheelsetPose,
    velocity: WheelsetVelocity,
    wrench: WheelsetWrench,
}

/// The latest [`RECENT_WRENCHES`] evaluations, each with the count of the call that last used
/// it; a new one replaces the least recently used.
#[derive(Debug, Clone, Default)]
struct RecentWrenches {
    kept: [Option<(Evaluated, u64)>; RECENT_WRENCHES],
    calls: u64,
}

impl RecentWrenches {
    /// The kept wrench of `pose` and `velocity`, if there is one.
    fn find(&mut self, pose: &WheelsetPose, velocity: &WheelsetVelocity) -> Option<WheelsetWrench> {
        self.calls += 1;
        let calls = self.calls;
        self.kept.iter_mut().flatten().find_map(|(e, used)| {
            e.of(pose, velocity).then(|| {
                *used = calls;
                e.wrench
            })
        })
    }

    /// Keeps `evaluated` in an empty slot or in that of the least recently used one.
    fn keep(&mut self, evaluated: Evaluated) {
        let calls = self.calls;
        if let Some(slot) = self
            .kept
            .iter_mut()
            .min_by_key(|k| k.map_or(0, |(_, used)| used))
        {
            *slot = Some((evaluated, calls));
        }
    }
}

impl Evaluated {
    /// Whether `pose` and `velocity` are this evaluation's to the bit.
    fn of(&self, pose: &WheelsetPose, velocity: &WheelsetVelocity) -> bool {
        let (p, v) = (&self.pose, &self.velocity);
        let inputs = [
            (p.lateral, pose.lateral),
            (p.vertical, pose.vertical),
            (p.roll, pose.roll),
            (p.yaw, pose.yaw),
            (v.forward, velocity.forward),
            (v.lateral, velocity.lateral),
            (v.rolling, velocity.rolling),
            (v.yaw_rate, velocity.yaw_rate),
            (v.vertical, velocity.vertical),
            (v.roll_rate, velocity.roll_rate),
        ];
        inputs.iter().all(|(a, b)| a.to_bits() == b.to_bits())
    }
}

impl std::fmt::Debug for WheelRail {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("WheelRail")
            .field("range", &self.table.range())
            .field("nominal_radius", &self.nominal_radius)
            .field("online", &self.online.is_some())
            .field("law", &self.choice)
            .finish()
    }
}

/// Semi-Hertzian patches searched online for a wheel of a table contact pressed towards its
/// flange, from where it touches on tread and root at once or, sooner, where the table's points
/// fold ([`WheelRail::with_semi_hertzian_flanges`]).
#[derive(Debug, Clone)]
struct FlangePatches {
    geometry: Rc<ContactGeometry<'static>>,
    strips: usize,
    /// Per wheel (left, right): its lateral position towards its own rail, ±y (m), from which
    /// the table's contact blends into the patches and at which the patches alone carry it.
    blend: [(f64, f64); 2],
}

/// How far short of its onset (a second contact point within [`SECOND_CONTACT_GAP`], or the
/// rigid contact's fold, whichever is nearer the centre) a wheel's table contact begins to
/// blend into its semi-Hertzian patches, and how far short of it the patches alone carry it
/// (m) \[est\]: one table point holds while the wheel touches in one place, and both agree
/// there (within 0.5 % of the normal force over the blend on the S1002 and UIC60 1:40: test
/// `a_table_contact_blends_into_semi_hertzian_patches_without_a_jump`).
pub const PATCH_BLEND_BEFORE_ONSET: (f64, f64) = (0.5e-3, 0.2e-3);

/// A second contact point of a wheel's rigid contact within this gap of touching makes the
/// wheel a two-point contact (m) \[est\]: a loaded wheel presses some 0.1 mm into its rail
/// (Hertz at 100 kN on the S1002 tread), so a point this close bears under a wheel load
/// several times the static one.
pub const SECOND_CONTACT_GAP: f64 = 0.3e-3;

/// A second contact point counts as the flange root's when its contact angle is steeper than
/// the deepest point's by more than this, 5° (rad) \[est\]: points leaning alike share one
/// patch of a conformal tread (the S1002's two tread points on the UIC60 1:40 near the centre
/// differ by 2°), the tread and the root differ by 9° on the S1002 where the root first
/// touches.
pub const SECOND_CONTACT_ANGLE_STEP: f64 = 5.0 * std::f64::consts::PI / 180.0;

/// Flange angle of Nadal's flange-climb limit, 70° (rad) \[est: the S1002's flange flank
/// angle as commonly quoted; its steepest contact angle on UIC60 1:40, where the flange
/// climbs, is of that size\].
pub const NADAL_FLANGE_ANGLE: f64 = 70.0 * std::f64::consts::PI / 180.0;

/// One wheel's contact at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelForce {
    /// Normal force N, summed over the wheel's patches (N, ≥ 0).
    pub normal_force: f64,
    /// The part of `normal_force` on flange patches (N, ≥ 0).
    pub flange_normal_force: f64,
    /// Loaded patches on the wheel (one from the table; one or more from an online search).
    pub patches: usize,
    /// Force of the rail on the wheel, summed over its patches, track axes (N).
    pub force: Vector3<f64>,
    /// Penetration δ (m; < 0 a gap); this and the quantities below are those of the most
    /// loaded patch (of the deepest point when none is loaded).
    pub penetration: f64,
    /// Contact angle γ (rad).
    pub contact_angle: f64,
    /// Rolling radius r (m).
    pub rolling_radius: f64,
    /// Contact point on the wheel profile, its own y (m).
    pub wheel_y: f64,
    /// Contact point on the rail profile, its own y (m).
    pub rail_y: f64,
    /// Semi-axes (a, b) of the contact ellipse (m; zero when unloaded).
    pub semi_axes: [f64; 2],
    /// Creepages (ξ, η, φ).
    pub creepage: Creepage,
    /// Frictional power T·γ dissipated in the wheel's patches (W, ≥ 0).
    pub friction_power: f64,
}

/// The wrench of the rails on a wheelset, about its centre, track axes.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelsetWrench {
    /// Σ F (N).
    pub force: Vector3<f64>,
    /// Σ (P − C) × F + M_z n (N·m).
    pub moment: Vector3<f64>,
    /// Left and right wheel.
    pub wheels: [WheelForce; 2],
}

/// Why a wheelset's contact cannot be evaluated.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum ContactLoss {
    /// The wheelset moved beyond the lateral range of the contact table.
    #[error("the wheelset's lateral position {lateral_mm:.1} mm relative to the rails is beyond the contact table (±{range_mm:.1} mm): flange climbing or derailment")]
    BeyondTable {
        /// Lateral position (mm).
        lateral_mm: f64,
        /// Half-range of the table (mm).
        range_mm: f64,
    },
    /// A semi-Hertzian patch could not be computed at the wheelset's pose.
    #[error("the semi-Hertzian patch of a wheel could not be computed at the wheelset's pose")]
    Patch,
}

impl WheelRail {
    /// The contact from its table, nominal rolling radius r₀ (m), material, creep law and
    /// regularisation speed of the creepages (m/s).
    pub fn new(
        table: ContactTable,
        nominal_radius: f64,
        material: Material,
        choice: CreepLawChoice,
        regularisation_speed: f64,
    ) -> Result<Self, CreepLawError> {
        let (law, friction_coefficient) = choice.validate(material)?;
        let tan = NADAL_FLANGE_ANGLE.tan();
        let nadal_limit = friction_coefficient
            .map(|mu| (tan - mu) / (1.0 + mu * tan))
            .filter(|&limit| limit > 0.0);
        Ok(Self {
            table,
            yaw_table: None,
            online: None,
            semi_hertz_strips: None,
            flanges: None,
            nominal_radius,
            material,
            choice,
            law: Rc::from(law),
            nadal_limit,
            regularisation_speed,
            hertz_shapes: Cell::default(),
            recent: RefCell::default(),
        })
    }

    /// The same contact, its points from `tables` at the wheelset's yaw (built from the same
    /// profiles over the same lateral range as the zero-yaw table).
    pub fn with_yaw_table(self, tables: YawContactTable) -> Self {
        Self {
            yaw_table: Some(Rc::new(tables)),
            ..self
        }
    }

    /// The lateral displacements at which the rigid contact folds nearest the centre, below
    /// and above (m), over every yaw of the table ([`ContactTable::folds`]).
    fn folds(&self) -> (Option<f64>, Option<f64>) {
        match &self.yaw_table {
            Some(tables) => tables.folds(),
            None => self.table.folds(),
        }
    }

    /// The lateral displacements nearest the centre, below and above (m), from which the wheel
    /// towards whose flange the wheelset has moved has a second contact point on its flange
    /// root within [`SECOND_CONTACT_GAP`] of touching, over every yaw of the table
    /// ([`ContactTable::second_contacts`]).
    pub fn second_contacts(&self) -> (Option<f64>, Option<f64>) {
        let (gap, step) = (SECOND_CONTACT_GAP, SECOND_CONTACT_ANGLE_STEP);
        match &self.yaw_table {
            Some(tables) => tables.second_contacts(gap, step),
            None => self.table.second_contacts(gap, step),
        }
    }

    /// The table's sample at `pose`: at its lateral position and, with a yaw table, its yaw.
    fn sample(&self, pose: &WheelsetPose) -> Option<TableSample> {
        match &self.yaw_table {
            None => {
                let mut sample = self.table.at(pose.lateral)?;
                // The zero-yaw table's points lie in the axle plane; a yawed wheel touches
                // where its surface normal has no x part, as the rail's has none: ahead of
                // that plane by the lead x_c = a_x r n_y / n_z (a_x = −sin ψ cos φ the
                // axle's x part, n_y, n_z the rail normal's), so that the wheel's material
                // velocity there has no normal part and the normal force does no work.
                let a_x = -pose.yaw.sin() * pose.roll.cos();
                for (k, side) in [Side::Left, Side::Right].into_iter().enumerate() {
                    let lean = -side.sign() * sample.contact_angle[k].sin();
                    sample.contact_x[k] =
                        a_x * sample.rolling_radius[k] * lean / sample.contact_angle[k].cos();
                }
                Some(sample)
            }
            Some(tables) => {
                let yaws = tables.yaws();
                let yaw = pose.yaw.clamp(yaws[0], yaws[yaws.len() - 1]);
                let mut sample = tables.at(pose.lateral, yaw)?;
                // The table holds each point's track x; the wheel takes its lead ahead of the
                // axle plane, which its own yaw turns (x = −sin ψ cos φ · along the axle).
                let (s_roll, c_roll) = sample.roll.sin_cos();
                for k in 0..2 {
                    let reach = sample.contact_y[k] - pose.lateral;
                    let along = (reach - sample.rolling_radius[k] * s_roll) / c_roll;
                    sample.contact_x[k] += yaw.sin() * c_roll * along;
                }
                Some(sample)
            }
        }
    }

    /// The same contact, its points searched online at every evaluation in `geometry` (the
    /// profiles the table was built from); the table then only bounds the lateral range.
    pub fn with_online_search(self, geometry: ContactGeometry<'static>) -> Self {
        Self {
            online: Some(Rc::new(geometry)),
            ..self
        }
    }

    /// The same table contact with semi-Hertzian patches of `strips` strips per rigid-overlap
    /// span, searched online in `geometry` (the profiles the table was built from), for a wheel
    /// pressed towards its flange: from [`PATCH_BLEND_BEFORE_ONSET`] short of the onset on that
    /// wheel's side (a second contact point within [`SECOND_CONTACT_GAP`] or the fold of the
    /// rigid contact) the wheel's table point blends linearly into them,
    /// which carry it alone from the second distance on. A side with neither keeps the table.
    pub fn with_semi_hertzian_flanges(
        self,
        geometry: ContactGeometry<'static>,
        strips: usize,
    ) -> Self {
        let folds = self.folds();
        let seconds = self.second_contacts();
        let (start, full) = PATCH_BLEND_BEFORE_ONSET;
        // The distance from the centre at which a wheel leaves its one table point behind.
        let onset = |fold: Option<f64>, second: Option<f64>| {
            [fold, second]
                .into_iter()
                .flatten()
                .map(f64::abs)
                .reduce(f64::min)
        };
        let blend = |onset: Option<f64>| {
            onset.map_or((f64::INFINITY, f64::INFINITY), |f| (f - start, f - full))
        };
        Self {
            flanges: Some(FlangePatches {
                geometry: Rc::new(geometry),
                strips,
                blend: [
                    blend(onset(folds.1, seconds.1)),
                    blend(onset(folds.0, seconds.0)),
                ],
            }),
            ..self
        }
    }

    /// The lateral range relative to the rails that the contact carries, below and above (m):
    /// the table's, narrowed to the folds of the rigid contact where the table's points alone
    /// carry the wheels (no online search and no semi-Hertzian patches to carry them past).
    pub fn carried_range(&self) -> (f64, f64) {
        let (lo, hi) = self.table.range();
        if self.online.is_some() || self.flanges.is_some() {
            return (lo, hi);
        }
        let (below, above) = self.folds();
        (below.unwrap_or(lo), above.unwrap_or(hi))
    }

    /// The same contact with semi-Hertzian patches of `strips` strips per rigid-overlap span
    /// instead of a Hertz ellipse per point (the points searched online: call after
    /// [`WheelRail::with_online_search`]; without it the table's points stay Hertzian).
    pub fn with_semi_hertzian_patches(self, strips: usize) -> Self {
        Self {
            semi_hertz_strips: Some(strips),
            ..self
        }
    }

    /// Y/Q of wheel `k` (0 left, 1 right) over Nadal's flange-climb limit
    /// (tan γ_f − μ)/(1 + μ tan γ_f) at the flange angle γ_f = [`NADAL_FLANGE_ANGLE`] (Nadal
    /// 1908), Y the lateral force on the rail towards the field side,
    /// while the wheel touches on its flange (contact angle at least [`FLANGE_CONTACT_ANGLE`]);
    /// zero otherwise, unloaded, or with a law without a friction coefficient (-).
    pub fn flange_climb_ratio(&self, wheel: &WheelForce, k: usize) -> f64 {
        let (Some(limit), true) = (
            self.nadal_limit,
            wheel.contact_angle >= FLANGE_CONTACT_ANGLE && wheel.force.z > 0.0,
        ) else {
            return 0.0;
        };
        let towards_field = if k == 0 {
            -wheel.force.y
        } else {
            wheel.force.y
        };
        towards_field / wheel.force.z / limit
    }

    /// Nominal rolling radius r₀ (m).
    pub fn nominal_radius(&self) -> f64 {
        self.nominal_radius
    }

    /// Mean rolling radius of the two wheels in the centred position (m); the nominal radius
    /// if the table does not reach the centre.
    pub fn centred_rolling_radius(&self) -> f64 {
        self.table.at(0.0).map_or(self.nominal_radius, |s| {
            0.5 * (s.rolling_radius[0] + s.rolling_radius[1])
        })
    }

    /// The rigid-contact table.
    pub fn table(&self) -> &ContactTable {
        &self.table
    }

    /// Hertz's K_H (N/m^1.5) of each wheel's contact in the centred position.
    pub fn centred_hertz_constants(&self) -> [f64; 2] {
        let Some(sample) = self.table.at(0.0) else {
            return [0.0; 2];
        };
        [0, 1].map(|k| {
            let (a, b) = sample.curvatures[k].relative();
            crate::contact::normal::hertz::hertz_constant(a, b, &self.material).unwrap_or(0.0)
        })
    }

    /// The wrench of the rails on a wheelset in `pose` moving at `velocity`, both relative to
    /// the rails (see the module docs for the equations); the kept one for inputs that repeat.
    pub fn wrench(
        &self,
        pose: &WheelsetPose,
        velocity: &WheelsetVelocity,
    ) -> Result<WheelsetWrench, ContactLoss> {
        let mut recent = self.recent.borrow_mut();
        if let Some(kept) = recent.find(pose, velocity) {
            return Ok(kept);
        }
        let wrench = self.evaluate(pose, velocity)?;
        recent.keep(Evaluated {
            pose: *pose,
            velocity: *velocity,
            wrench,
        });
        Ok(wrench)
    }

    /// The wrench of the rails on a wheelset, evaluated (see [`WheelRail::wrench`]).
    fn evaluate(
        &self,
        pose: &WheelsetPose,
        velocity: &WheelsetVelocity,
    ) -> Result<WheelsetWrench, ContactLoss> {
        let sample = self.sample(pose).ok_or_else(|| {
            let (lo, hi) = self.table.range();
            ContactLoss::BeyondTable {
                lateral_mm: pose.lateral * 1e3,
                range_mm: lo.abs().min(hi) * 1e3,
            }
        })?;
        let model = WheelsetContactModel {
            pose: *pose,
            nominal_radius: self.nominal_radius,
            velocity: *velocity,
            regularisation_speed: self.regularisation_speed,
            material: self.material,
            law: self.law.as_ref(),
        };
        let centre = wheelset_centre(pose, self.nominal_radius);
        let mut wrench = WheelsetWrench::default();
        let found = self.online.as_ref().map(|g| (g, g.search(pose)));
        for (k, side) in [Side::Left, Side::Right].into_iter().enumerate() {
            let (wheel, moment) = match &found {
                None => {
                    let table = || {
                        let point = self.contact_point(&sample, k, side, pose);
                        self.wheel_force(&model, std::iter::once(&point), centre)
                    };
                    match self.flange_share(k, side, pose) {
                        None => table(),
                        Some((flanges, share)) => {
                            let points = flanges.geometry.search_wheel(pose, side);
                            let geometry = flanges.geometry.as_ref();
                            let strips = flanges.strips;
                            let patches = self.semi_hertzian_wheel(
                                &model, geometry, side, &points, strips, centre,
                            )?;
                            match share < 1.0 {
                                true => blend_wheels(table(), patches, share),
                                false => patches,
                            }
                        }
                    }
                }
                Some((geometry, contacts)) => {
                    let points = if k == 0 {
                        &contacts.left
                    } else {
                        &contacts.right
                    };
                    match self.semi_hertz_strips {
                        Some(strips) => self
                            .semi_hertzian_wheel(&model, geometry, side, points, strips, centre)?,
                        None => {
                            let spans = deepest_per_span(geometry, pose, side, points);
                            let on_wheel: Vec<_> = spans.iter().map(on_the_wheel).collect();
                            self.wheel_force(&model, on_wheel.iter(), centre)
                        }
                    }
                }
            };
            wrench.force += wheel.force;
            wrench.moment += moment;
            wrench.wheels[k] = wheel;
        }
        Ok(wrench)
    }

    /// The flange patches and their share w of wheel `k`'s contact in `pose`: zero up to the
    /// start of its blend, rising linearly to one at its end (`None` while w is zero).
    fn flange_share(
        &self,
        k: usize,
        side: Side,
        pose: &WheelsetPose,
    ) -> Option<(&FlangePatches, f64)> {
        let flanges = self.flanges.as_ref()?;
        let (start, full) = flanges.blend[k];
        let share = ((side.sign() * pose.lateral - start) / (full - start)).clamp(0.0, 1.0);
        (share > 0.0).then_some((flanges, share))
    }

    /// One wheel's contact from its `points`: the patches' forces summed, the moment
    /// Σ (P_k − C) × F_k + M_z,k n_k about the wheelset centre C, and the most loaded patch's
    /// geometry, ellipse and creepages (the deepest point's when none carries load).
    fn wheel_force<'p>(
        &self,
        model: &WheelsetContactModel<'_>,
        points: impl Iterator<Item = &'p ContactPoint>,
        centre: Vector3<f64>,
    ) -> (WheelForce, Vector3<f64>) {
        let mut wheel = WheelForce::default();
        let mut moment = Vector3::zeros();
        let mut lead = (f64::NEG_INFINITY, f64::NEG_INFINITY);
        let mut shapes = self.hertz_shapes.take();
        for point in points {
            let evaluation = model.evaluate_memoised(point, &mut shapes);
            let creepage = evaluation.kinematics.creepage;
            let mut semi_axes = [0.0; 2];
            let mut normal_force = 0.0;
            if let PatchLoad::Loaded(patch) = evaluation.load {
                normal_force = patch.normal_force;
                semi_axes = [patch.ellipse.a, patch.ellipse.b];
                wheel.patches += 1;
                wheel.normal_force += normal_force;
                if point.kind == PatchKind::Flange {
                    wheel.flange_normal_force += normal_force;
                }
                wheel.force += patch.wrench.force;
                wheel.friction_power += friction_power(
                    &patch.creep_forces,
                    &creepage,
                    evaluation.kinematics.reference_speed,
                );
                let arm = Vector3::from(point.position) - centre;
                moment += arm.cross(&patch.wrench.force) + patch.wrench.moment;
            }
            let rank = (normal_force, point.penetration);
            if rank > lead {
                lead = rank;
                wheel.penetration = point.penetration;
                wheel.contact_angle = point.contact_angle;
                wheel.rolling_radius = point.rolling_radius;
                wheel.wheel_y = point.wheel_y;
                wheel.rail_y = point.rail_y;
                wheel.semi_axes = semi_axes;
                wheel.creepage = creepage;
            }
        }
        self.hertz_shapes.set(shapes);
        (wheel, moment)
    }

    /// One wheel's contact from the semi-Hertzian patches over the spans of its search
    /// `points`: each patch's strip-wise normal force ([`crate::contact::non_elliptic::WheelPatch::normal_wrench`]) and its
    /// creep forces at its reference point; the most loaded patch's contact angle and
    /// penetration at its deepest strip, its load-weighted rolling radius, equivalent ellipse
    /// and reference creepages. A patch is a flange patch when its deepest strip's contact
    /// angle is a flange's.
    fn semi_hertzian_wheel(
        &self,
        model: &WheelsetContactModel<'_>,
        geometry: &ContactGeometry<'_>,
        side: Side,
        points: &WheelContacts,
        strips: usize,
        centre: Vector3<f64>,
    ) -> Result<(WheelForce, Vector3<f64>), ContactLoss> {
        let patches = wheel_patches(geometry, &model.pose, side, points, strips, &self.material)
            .map_err(|_| ContactLoss::Patch)?;
        let mut wheel = WheelForce::default();
        let mut moment = Vector3::zeros();
        let mut lead = f64::NEG_INFINITY;
        for patch in &patches {
            let evaluation = model.evaluate_non_elliptic(patch);
            let normal_force = evaluation.normal_force;
            if normal_force.is_nan() || normal_force <= 0.0 {
                continue;
            }
            let (normal, normal_moment) = patch.normal_wrench(&centre);
            let creep = evaluation.wrench.creep_force;
            let arm = Vector3::from(patch.reference.position) - centre;
            // Of a blend of two lobe combinations, the patches of the heavier one count.
            if patch.patch.share >= 0.5 {
                wheel.patches += 1;
            }
            wheel.normal_force += normal_force;
            // A flange patch is one whose deepest strip leans as steeply as a flange contact.
            let deepest = patch.deepest_sample();
            let deepest_angle = deepest.map_or(patch.reference.contact_angle, |s| s.contact_angle);
            if deepest_angle.abs() >= FLANGE_CONTACT_ANGLE {
                wheel.flange_normal_force += normal_force;
            }
            wheel.force += normal + creep;
            moment += normal_moment + arm.cross(&creep) + evaluation.wrench.moment;
            wheel.friction_power += friction_power(
                &evaluation.creep_forces,
                &evaluation.kinematics.creepage,
                evaluation.kinematics.reference_speed,
            );
            if normal_force > lead {
                lead = normal_force;
                let point = &patch.reference;
                wheel.penetration = deepest.map_or(point.penetration, |s| -s.separation);
                wheel.contact_angle = deepest_angle;
                wheel.rolling_radius = patch.rolling_radius();
                wheel.wheel_y = patch.deepest_wheel_y();
                wheel.rail_y = point.rail_y;
                wheel.semi_axes = [evaluation.equivalent.0, evaluation.equivalent.1];
                wheel.creepage = evaluation.kinematics.creepage;
            }
        }
        Ok((wheel, moment))
    }

    /// The contact point of wheel `k` at the table's sample, on the wheel in `pose`, with its
    /// penetration δ = −n·Δr from the pose's departure from the rigid one.
    fn contact_point(
        &self,
        sample: &TableSample,
        k: usize,
        side: Side,
        pose: &WheelsetPose,
    ) -> ContactPoint {
        let (r, gamma) = (sample.rolling_radius[k], sample.contact_angle[k]);
        let (s_rigid, c_rigid) = sample.roll.sin_cos();
        let reach = sample.contact_y[k] - pose.lateral;
        let along = (reach - r * s_rigid) / c_rigid;
        let arm_z = along * s_rigid - r * c_rigid;
        let (dz, droll) = (pose.vertical - sample.vertical, pose.roll - sample.roll);
        let (sg, cg) = gamma.sin_cos();
        let lean = -side.sign() * sg;
        let penetration = -(lean * (-droll * arm_z) + cg * (dz + droll * reach));
        let (s, c) = pose.roll.sin_cos();
        let centre = wheelset_centre(pose, self.nominal_radius);
        let position = centre
            + axle_direction(pose) * along
            + Vector3::new(sample.contact_x[k], s * r, -c * r);
        ContactPoint {
            side,
            kind: if gamma.abs() >= FLANGE_CONTACT_ANGLE {
                PatchKind::Flange
            } else {
                PatchKind::Tread
            },
            wheel_y: sample.wheel_y[k],
            rail_y: sample.rail_y[k],
            position: position.into(),
            contact_angle: gamma,
            rolling_radius: r,
            curvatures: sample.curvatures[k],
            penetration,
        }
    }
}

/// Two evaluations of one wheel's contact, (1 − w) a + w b in its forces, moments and powers;
/// its geometry, ellipse and creepages those of the one with the larger share.
fn blend_wheels(
    a: (WheelForce, Vector3<f64>),
    b: (WheelForce, Vector3<f64>),
    w: f64,
) -> (WheelForce, Vector3<f64>) {
    let ((p, pm), (q, qm)) = (a, b);
    let mix = |x: f64, y: f64| (1.0 - w) * x + w * y;
    let lead = if w < 0.5 { p } else { q };
    let wheel = WheelForce {
        normal_force: mix(p.normal_force, q.normal_force),
        flange_normal_force: mix(p.flange_normal_force, q.flange_normal_force),
        force: p.force * (1.0 - w) + q.force * w,
        friction_power: mix(p.friction_power, q.friction_power),
        ..lead
    };
    (wheel, pm * (1.0 - w) + qm * w)
}

/// Stations sampled between two neighbouring contact points to tell whether the wheel and rail
/// overlap all the way between them.
const SPAN_SAMPLES: usize = 8;

/// The deepest of `points` in each rigid-overlap span: neighbours between which the wheel
/// overlaps the rail at every sampled station are one patch, not two. A conformal tread (the
/// S1002 on UIC60 1:40 near the centre overlaps over some 20 mm at 0.1 mm of approach) has
/// several shallow distance minima in one overlap; one Hertz patch each would count the
/// region twice, and a minimum appearing inside it would make the force jump.
fn deepest_per_span(
    geometry: &ContactGeometry<'_>,
    pose: &WheelsetPose,
    side: Side,
    points: &WheelContacts,
) -> Vec<ContactPoint> {
    let mut kept: Vec<ContactPoint> = Vec::with_capacity(points.len());
    for point in points.iter() {
        let joined = kept.last().is_some_and(|last| {
            last.penetration > 0.0
                && point.penetration > 0.0
                && geometry
                    .separation(pose, side, last.wheel_y, point.wheel_y, SPAN_SAMPLES)
                    .iter()
                    .all(|s| s.separation < 0.0)
        });
        match kept.last_mut() {
            Some(last) if joined => {
                if point.penetration > last.penetration {
                    *last = *point;
                }
            }
            _ => kept.push(*point),
        }
    }
    kept
}

/// The search's point moved from the rail's surface to the wheel's, P − δ n with the rail
/// normal n = (0, ∓sin γ, cos γ): the point at which the table takes the creepages, so that
/// both give one rolling radius (m).
fn on_the_wheel(point: &ContactPoint) -> ContactPoint {
    let (sin, cos) = point.contact_angle.sin_cos();
    let depth = point.penetration;
    let [x, y, z] = point.position;
    ContactPoint {
        position: [x, y + point.side.sign() * sin * depth, z - cos * depth],
        ..*point
    }
}
