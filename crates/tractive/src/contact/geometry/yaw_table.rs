//! Contact tables over lateral displacement and yaw: one rigid-contact table per yaw angle,
//! interpolated bilinearly, for running in curves where the yaw moves the contact points.

use super::layout::GeometryError;
use super::search::ContactGeometry;
use super::table::{ContactTable, TableSample};

/// Rigid-contact tables at increasing yaw angles over one lateral grid.
#[derive(Debug, Clone)]
pub struct YawContactTable {
    yaws: Vec<f64>,
    slices: Vec<ContactTable>,
}

impl YawContactTable {
    /// One table per yaw angle (rad, strictly increasing, at least two) over `y_min..y_max` every `step` (m).
    pub fn from_geometry(
        geometry: &ContactGeometry<'_>,
        yaws: &[f64],
        y_min: f64,
        y_max: f64,
        step: f64,
    ) -> Result<Self, GeometryError> {
        let increasing = yaws.windows(2).all(|w| w[1] > w[0]);
        if yaws.len() < 2 || !increasing || yaws.iter().any(|y| !y.is_finite()) {
            return Err(GeometryError::Dimension {
                name: "yaw angles of the table (at least two, increasing)",
                value: yaws.len() as f64,
            });
        }
        let slices = yaws
            .iter()
            .map(|&yaw| ContactTable::from_geometry_at_yaw(geometry, yaw, y_min, y_max, step))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self {
            yaws: yaws.to_vec(),
            slices,
        })
    }

    /// Yaw angles of the slices (rad).
    pub fn yaws(&self) -> &[f64] {
        &self.yaws
    }

    /// The tables, one per yaw angle of [`YawContactTable::yaws`].
    pub fn slices(&self) -> &[ContactTable] {
        &self.slices
    }

    /// The folds of the rigid contact nearest the centre on each side over every slice (see
    /// [`ContactTable::folds`]): the innermost below and above (m).
    pub fn folds(&self) -> (Option<f64>, Option<f64>) {
        innermost(self.slices.iter().map(ContactTable::folds))
    }

    /// The second contacts nearest the centre on each side over every slice (see
    /// [`ContactTable::second_contacts`]): the innermost below and above (m).
    pub fn second_contacts(&self, gap: f64, angle_step: f64) -> (Option<f64>, Option<f64>) {
        innermost(
            self.slices
                .iter()
                .map(|s| s.second_contacts(gap, angle_step)),
        )
    }

    /// The sample at lateral displacement y (m) and yaw ψ (rad), bilinear between the grid
    /// points; `None` outside the lateral range or the yaw range.
    pub fn at(&self, y: f64, yaw: f64) -> Option<TableSample> {
        let (first, last) = (self.yaws[0], self.yaws[self.yaws.len() - 1]);
        if !(first..=last).contains(&yaw) {
            return None;
        }
        let k = self
            .yaws
            .partition_point(|&w| w <= yaw)
            .clamp(1, self.yaws.len() - 1);
        let (w0, w1) = (self.yaws[k - 1], self.yaws[k]);
        let below = self.slices[k - 1].at(y)?;
        let above = self.slices[k].at(y)?;
        Some(TableSample::lerp(&below, &above, (yaw - w0) / (w1 - w0)))
    }
}

/// Of lateral positions (below, above) found per slice, the innermost on each side (m).
fn innermost(
    found: impl Iterator<Item = (Option<f64>, Option<f64>)>,
) -> (Option<f64>, Option<f64>) {
    let (below, above): (Vec<_>, Vec<_>) = found.unzip();
    (
        below.into_iter().flatten().reduce(f64::max),
        above.into_iter().flatten().reduce(f64::min),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::profile::{s1002, uic60, S1002Params, TrackGauge, WheelsetDims};

    fn table(geometry: &ContactGeometry<'_>) -> YawContactTable {
        let yaws = [-0.01, -0.005, 0.0, 0.005, 0.01];
        YawContactTable::from_geometry(geometry, &yaws, -0.005, 0.005, 5e-4).unwrap()
    }

    #[test]
    fn slices_reproduce_their_yaw_and_yaw_moves_the_contact_points_antisymmetrically() {
        let wheel = s1002::wheel(&S1002Params::default()).unwrap();
        let rail = uic60::rail();
        let (track, dims) = (TrackGauge::default(), WheelsetDims::default());
        let geometry = ContactGeometry::new(&wheel, &rail, &track, &dims).unwrap();
        let t = table(&geometry);
        let y = 0.002;
        let at_slice = t.at(y, 0.005).unwrap();
        let direct = ContactTable::from_geometry_at_yaw(&geometry, 0.005, -0.005, 0.005, 5e-4)
            .unwrap()
            .at(y)
            .unwrap();
        assert_eq!(at_slice, direct);
        // Yaw moves one contact forward and the other back; reversing the yaw mirrors them.
        let plus = t.at(y, 0.01).unwrap();
        let minus = t.at(y, -0.01).unwrap();
        for side in 0..2 {
            assert!(plus.contact_x[side].abs() > 1e-5, "{plus:?}");
            let asymmetry = (plus.contact_x[side] + minus.contact_x[side]).abs();
            assert!(asymmetry < 1e-12, "{plus:?} {minus:?}");
        }
        // Zero yaw: the contact points stay in the wheelset plane.
        assert!(t
            .at(y, 0.0)
            .unwrap()
            .contact_x
            .iter()
            .all(|x| x.abs() < 1e-12));
        // Between slices the table follows a direct solve closely.
        let between = t.at(y, 0.0075).unwrap();
        let (pose, _) = geometry.rigid_contact(y, 0.0075, None).unwrap();
        assert!(
            (between.roll - pose.roll).abs() < 1e-5,
            "{} vs {}",
            between.roll,
            pose.roll
        );
        assert!(t.at(y, 0.02).is_none() && t.at(0.01, 0.0).is_none());
    }

    #[test]
    fn yaw_angles_must_increase() {
        let wheel = s1002::wheel(&S1002Params::default()).unwrap();
        let rail = uic60::rail();
        let (track, dims) = (TrackGauge::default(), WheelsetDims::default());
        let geometry = ContactGeometry::new(&wheel, &rail, &track, &dims).unwrap();
        let e = YawContactTable::from_geometry(&geometry, &[0.0, 0.0], -0.001, 0.001, 5e-4);
        assert!(matches!(e, Err(GeometryError::Dimension { .. })));
    }
}
