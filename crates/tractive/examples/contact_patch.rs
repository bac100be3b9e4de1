//! Contact patches of a loaded S1002/UIC60 wheelset: `cargo run --release -p tractive --example contact_patch`

use tractive::contact::geometry::{ContactGeometry, ContactPoint, Side, WheelLoads};
use tractive::contact::kinematics::WheelsetVelocity;
use tractive::contact::normal::Material;
use tractive::contact::patch::{LoadedPatch, PatchLoad, WheelsetContactModel};
use tractive::contact::profile::{s1002, uic60, S1002Params, TrackGauge, WheelsetDims};
use tractive::contact::tangential::polach::{Polach, PolachParams};

/// Lateral displacement of the wheelset, to the left (m).
pub const LATERAL: f64 = 3e-3;
/// Vertical load on each wheel (N).
pub const WHEEL_LOAD: f64 = 98e3;
/// Forward speed, 50 km/h (m/s).
pub const SPEED: f64 = 50.0 / 3.6;

/// A loaded contact patch: the contact point and what it carries.
pub struct Patch {
    /// Where the patch lies: contact angle, rolling radius, curvatures.
    pub point: ContactPoint,
    /// Hertz ellipse, normal force and creep forces.
    pub loaded: LoadedPatch,
}

/// One wheel's loaded patches, in order of increasing wheel profile y.
pub struct Wheel {
    /// Left or right wheel.
    pub side: Side,
    /// Its loaded patches.
    pub patches: Vec<Patch>,
}

/// The wheelset `lateral` (m) to the left, carrying [`WHEEL_LOAD`] on each wheel and rolling at
/// [`SPEED`] with ω = V/r₀ on 1:40 inclined rails, evaluated with Polach's dry-rail law.
pub fn evaluate(lateral: f64) -> Result<Vec<Wheel>, Box<dyn std::error::Error>> {
    let wheel = s1002::wheel(&S1002Params::default())?;
    let rail = uic60::rail();
    let dims = WheelsetDims::default();
    let geometry = ContactGeometry::new(&wheel, &rail, &TrackGauge::default(), &dims)?;
    let material = Material::steel();
    let loads = WheelLoads {
        left: WHEEL_LOAD,
        right: WHEEL_LOAD,
    };
    let eq = geometry.vertical_equilibrium(lateral, 0.0, loads, &material)?;
    let law = Polach {
        params: PolachParams::dry(),
        material,
    };
    let model = WheelsetContactModel {
        pose: eq.pose,
        nominal_radius: dims.nominal_rolling_radius,
        velocity: WheelsetVelocity {
            forward: SPEED,
            rolling: SPEED / dims.nominal_rolling_radius,
            ..WheelsetVelocity::default()
        },
        regularisation_speed: 0.1,
        material,
        law: &law,
    };
    let sides = [
        (Side::Left, &eq.contacts.left),
        (Side::Right, &eq.contacts.right),
    ];
    let mut wheels = Vec::new();
    for (index, (side, contacts)) in sides.into_iter().enumerate() {
        let mut patches = Vec::new();
        for (point, force) in contacts.iter().zip(eq.normal_forces[index]) {
            match model.evaluate(point, Some(force)).load {
                PatchLoad::Loaded(loaded) => patches.push(Patch {
                    point: *point,
                    loaded,
                }),
                PatchLoad::Unloaded => {}
                PatchLoad::NonHertzian(e) => return Err(e.into()),
            }
        }
        wheels.push(Wheel { side, patches });
    }
    Ok(wheels)
}

pub fn main() -> Result<(), Box<dyn std::error::Error>> {
    println!(
        "wheelset {:.1} mm to the left, {:.0} kN per wheel, {:.0} km/h, Polach dry",
        LATERAL * 1e3,
        WHEEL_LOAD * 1e-3,
        SPEED * 3.6
    );
    println!("wheel  δ [mrad]  r [mm]    a [mm]  b [mm]  p_max [MPa]  N [kN]  Fx [kN]  Fy [kN]  Mz [N·m]");
    for wheel in evaluate(LATERAL)? {
        for Patch { point, loaded } in &wheel.patches {
            let (e, f) = (&loaded.ellipse, &loaded.creep_forces);
            println!(
                "{:5}  {:8.2}  {:8.3}  {:6.3}  {:6.3}  {:11.0}  {:6.2}  {:7.3}  {:7.3}  {:8.2}",
                format!("{:?}", wheel.side),
                point.contact_angle * 1e3,
                point.rolling_radius * 1e3,
                e.a * 1e3,
                e.b * 1e3,
                e.max_pressure * 1e-6,
                loaded.normal_force * 1e-3,
                f.fx * 1e-3,
                f.fy * 1e-3,
                f.mz
            );
        }
    }
    Ok(())
}
