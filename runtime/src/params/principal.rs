//! Moore & Hubbard's (2019) principal parameterisation of the Whipple bicycle with a rigid
//! rider, BicycleParameters' `Moore2019` parameter set: each body given by its mass, mass
//! centre, principal radii of gyration and the angle of its principal axes, the rider
//! separate from the rear frame. [`PrincipalSet::to_benchmark`] merges the rider into the
//! rear frame by the parallel-axis theorem, as BicycleParameters'
//! `_convert_principal_to_benchmark` does; [`PrincipalSet::from_benchmark`] is its inverse
//! for a given rider.

use generated::whipple;

use super::ParamError;
use super::rider::{MeasuredBody, PlanarBody, combine};

/// A body symmetric about the x–z plane in benchmark axes (x forward, z down, from the rear
/// contact point), by its principal inertia.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PrincipalBody {
    /// Mass (kg).
    pub mass: f64,
    /// Forward coordinate of the mass centre (m).
    pub x: f64,
    /// Downward coordinate of the mass centre (m); negative above the ground.
    pub z: f64,
    /// Radius of gyration about the principal axis `a` in the x–z plane (m).
    pub kaa: f64,
    /// Radius of gyration about the principal axis `b` in the x–z plane, perpendicular to
    /// `a` (m).
    pub kbb: f64,
    /// Radius of gyration about the y axis (m).
    pub kyy: f64,
    /// Angle about y from the x axis to the principal axis `a` (rad); BicycleParameters'
    /// `alpha`.
    pub alpha: f64,
}

/// An axisymmetric wheel by its radii of gyration.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PrincipalWheel {
    /// Mass (kg).
    pub mass: f64,
    /// Radius (m).
    pub radius: f64,
    /// Radius of gyration about a diameter (m).
    pub kaa: f64,
    /// Radius of gyration about the axle (m).
    pub kyy: f64,
}

/// A `Moore2019` parameter set: geometry, gravity and five bodies.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PrincipalSet {
    /// Wheelbase (m).
    pub w: f64,
    /// Trail (m).
    pub c: f64,
    /// Steer axis tilt from vertical (rad).
    pub lam: f64,
    /// Gravitational acceleration (m/s²).
    pub g: f64,
    /// The rear frame without the rider (BicycleParameters' body D).
    pub rear_frame: PrincipalBody,
    /// The rigid rider (body P).
    pub rider: PrincipalBody,
    /// The fork and handlebar (body H).
    pub front_frame: PrincipalBody,
    /// The rear wheel (body R).
    pub rear_wheel: PrincipalWheel,
    /// The front wheel (body F).
    pub front_wheel: PrincipalWheel,
}

impl PrincipalBody {
    /// The inertia tensor in benchmark axes: diag(m kaa², m kyy², m kbb²) in principal axes
    /// rotated by `alpha` about y, the x–z entry being the tensor's −∫ x z dm.
    pub fn planar(&self) -> PlanarBody {
        let (sin, cos) = self.alpha.sin_cos();
        let (iaa, ibb) = (self.mass * self.kaa * self.kaa, self.mass * self.kbb * self.kbb);
        PlanarBody {
            mass: self.mass,
            x: self.x,
            z: self.z,
            ixx: cos * cos * iaa + sin * sin * ibb,
            iyy: self.mass * self.kyy * self.kyy,
            izz: sin * sin * iaa + cos * cos * ibb,
            ixz: sin * cos * (ibb - iaa),
        }
    }

    /// The principal form of `body`: `a` the axis of the larger in-plane moment, `alpha`
    /// in (−π/2, π/2]. Fails, naming `what`, when the mass is not positive or a principal
    /// moment is negative.
    pub fn from_planar(body: &PlanarBody, what: &str, source: &str) -> Result<Self, ParamError> {
        let invalid = |parameter: &str, value: f64, expected: &str| ParamError::Invalid {
            source: source.to_string(),
            parameter: format!("the {parameter} of the {what}"),
            value,
            expected: expected.to_string(),
        };
        if body.mass.is_nan() || body.mass <= 0.0 {
            return Err(invalid("mass", body.mass, "must be > 0 kg"));
        }
        let mean = (body.ixx + body.izz) / 2.0;
        let half_difference = ((body.ixx - body.izz) / 2.0).hypot(body.ixz);
        let (iaa, ibb) = (mean + half_difference, mean - half_difference);
        for (name, moment) in [("smaller principal moment in the x–z plane", ibb), ("moment about y", body.iyy)] {
            if moment.is_nan() || moment < 0.0 {
                return Err(invalid(name, moment, "must be ≥ 0 kg m² (a tensor a rigid body can have)"));
            }
        }
        // Iaa − Ibb = 2·half_difference ≥ 0 with (Ixx − Izz) = (Iaa − Ibb) cos 2α and
        // 2 Ixz = (Ibb − Iaa) sin 2α.
        let alpha = (-2.0 * body.ixz).atan2(body.ixx - body.izz) / 2.0;
        let radius = |moment: f64| (moment / body.mass).sqrt();
        Ok(PrincipalBody {
            mass: body.mass,
            x: body.x,
            z: body.z,
            kaa: radius(iaa),
            kbb: radius(ibb),
            kyy: radius(body.iyy),
            alpha,
        })
    }
}

impl PrincipalSet {
    /// The benchmark parameters: the rider and rear frame joined into one rigid body at
    /// their common mass centre; wheels axisymmetric.
    pub fn to_benchmark(&self) -> whipple::Parameters {
        let exact = |body: &PrincipalBody| MeasuredBody { value: body.planar(), sigma: None };
        let rear = combine(&exact(&self.rear_frame), &exact(&self.rider)).value;
        let front = self.front_frame.planar();
        let (rear_wheel, front_wheel) = (self.rear_wheel, self.front_wheel);
        whipple::Parameters {
            w: self.w,
            c: self.c,
            lam: self.lam,
            g: self.g,
            rR: rear_wheel.radius,
            mR: rear_wheel.mass,
            IRxx: rear_wheel.mass * rear_wheel.kaa * rear_wheel.kaa,
            IRyy: rear_wheel.mass * rear_wheel.kyy * rear_wheel.kyy,
            xB: rear.x,
            zB: rear.z,
            mB: rear.mass,
            IBxx: rear.ixx,
            IByy: rear.iyy,
            IBzz: rear.izz,
            IBxz: rear.ixz,
            xH: front.x,
            zH: front.z,
            mH: front.mass,
            IHxx: front.ixx,
            IHyy: front.iyy,
            IHzz: front.izz,
            IHxz: front.ixz,
            rF: front_wheel.radius,
            mF: front_wheel.mass,
            IFxx: front_wheel.mass * front_wheel.kaa * front_wheel.kaa,
            IFyy: front_wheel.mass * front_wheel.kyy * front_wheel.kyy,
        }
    }

    /// The principal set whose rider is `rider` and whose benchmark parameters are
    /// `benchmark`: the rear frame is what remains of the benchmark's rear frame when the
    /// rider is taken out. Fails when that remainder is not a rigid body (no mass left, or a
    /// negative principal moment) or a body's mass is not positive.
    pub fn from_benchmark(
        benchmark: &whipple::Parameters,
        rider: &PrincipalBody,
        source: &str,
    ) -> Result<Self, ParamError> {
        let b = benchmark;
        let rear = PlanarBody { mass: b.mB, x: b.xB, z: b.zB, ixx: b.IBxx, iyy: b.IByy, izz: b.IBzz, ixz: b.IBxz };
        let front = PlanarBody { mass: b.mH, x: b.xH, z: b.zH, ixx: b.IHxx, iyy: b.IHyy, izz: b.IHzz, ixz: b.IHxz };
        let wheel = |mass: f64, radius: f64, diametral: f64, axial: f64| PrincipalWheel {
            mass,
            radius,
            kaa: (diametral / mass).sqrt(),
            kyy: (axial / mass).sqrt(),
        };
        Ok(PrincipalSet {
            w: b.w,
            c: b.c,
            lam: b.lam,
            g: b.g,
            rear_frame: PrincipalBody::from_planar(
                &without(&rear, &rider.planar()),
                "rear frame without the rider",
                source,
            )?,
            rider: *rider,
            front_frame: PrincipalBody::from_planar(&front, "front frame", source)?,
            rear_wheel: wheel(b.mR, b.rR, b.IRxx, b.IRyy),
            front_wheel: wheel(b.mF, b.rF, b.IFxx, b.IFyy),
        })
    }
}

/// The body that joined with `part` makes `whole` (the inverse of [`combine`]): mass, first
/// moment and inertia about the origin are additive.
fn without(whole: &PlanarBody, part: &PlanarBody) -> PlanarBody {
    let mass = whole.mass - part.mass;
    let x = (whole.mass * whole.x - part.mass * part.x) / mass;
    let z = (whole.mass * whole.z - part.mass * part.z) / mass;
    // The parallel-axis terms m·(z², x² + z², x², −x z) of a body at (x, z).
    let shift = |m: f64, x: f64, z: f64| [m * z * z, m * (x * x + z * z), m * x * x, -m * x * z];
    let about_origin = |body: &PlanarBody| {
        let terms = shift(body.mass, body.x, body.z);
        [body.ixx + terms[0], body.iyy + terms[1], body.izz + terms[2], body.ixz + terms[3]]
    };
    let (whole_origin, part_origin, own) = (about_origin(whole), about_origin(part), shift(mass, x, z));
    let entry = |k: usize| whole_origin[k] - part_origin[k] - own[k];
    PlanarBody { mass, x, z, ixx: entry(0), iyy: entry(1), izz: entry(2), ixz: entry(3) }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// BicycleParameters' `parameter_dicts.moore2019_browser_jason` (Jason on the Browser),
    /// digits as it writes them.
    #[allow(clippy::excessive_precision)]
    const BROWSER_JASON: PrincipalSet = PrincipalSet {
        w: 1.121,
        c: 0.0685808540382,
        lam: 0.399680398707,
        g: 9.81,
        rear_frame: PrincipalBody {
            mass: 9.86,
            x: 0.275951285677,
            z: -0.537842424305,
            kaa: 0.28586689,
            kbb: 0.22079007,
            kyy: 0.36538846,
            alpha: 1.1722101094171953,
        },
        rider: PrincipalBody {
            mass: 83.50000000000001,
            x: 0.3157679154070924,
            z: -1.0989885659819278,
            kaa: 0.36717241,
            kbb: 0.15276369,
            kyy: 0.36796654,
            alpha: 0.18617531745505142,
        },
        front_frame: PrincipalBody {
            mass: 3.22,
            x: 0.866949640247,
            z: -0.748236400835,
            kaa: 0.29556015,
            kbb: 0.14493343,
            kyy: 0.27630431,
            alpha: 0.3699481738478786,
        },
        rear_wheel: PrincipalWheel {
            mass: 3.11,
            radius: 0.340958858855,
            kaa: 0.17050278555427911,
            kyy: 0.22136034463264698,
        },
        front_wheel: PrincipalWheel {
            mass: 2.02,
            radius: 0.34352982332,
            kaa: 0.20917410328468122,
            kyy: 0.27179382778091554,
        },
    };

    #[test]
    fn principal_form_round_trips() {
        for body in [BROWSER_JASON.rear_frame, BROWSER_JASON.rider, BROWSER_JASON.front_frame] {
            let back = PrincipalBody::from_planar(&body.planar(), "body", "test").unwrap();
            for (got, want) in
                [(back.kaa, body.kaa), (back.kbb, body.kbb), (back.kyy, body.kyy), (back.alpha, body.alpha)]
            {
                assert_relative_eq!(got, want, max_relative = 1e-13);
            }
        }
    }

    #[test]
    fn the_rider_taken_out_leaves_the_rear_frame() {
        let set = &BROWSER_JASON;
        let rear = combine(
            &MeasuredBody { value: set.rear_frame.planar(), sigma: None },
            &MeasuredBody { value: set.rider.planar(), sigma: None },
        )
        .value;
        let frame = without(&rear, &set.rider.planar());
        let want = set.rear_frame.planar();
        for (got, want) in [
            (frame.mass, want.mass),
            (frame.x, want.x),
            (frame.z, want.z),
            (frame.ixx, want.ixx),
            (frame.iyy, want.iyy),
            (frame.izz, want.izz),
            (frame.ixz, want.ixz),
        ] {
            assert_relative_eq!(got, want, max_relative = 1e-12, epsilon = 1e-13);
        }
    }

    #[test]
    fn a_rider_heavier_than_the_rear_frame_is_refused() {
        let benchmark = BROWSER_JASON.to_benchmark();
        let heavy = PrincipalBody { mass: 100.0, ..BROWSER_JASON.rider };
        let message = PrincipalSet::from_benchmark(&benchmark, &heavy, "set.yml").unwrap_err().to_string();
        assert!(message.starts_with("set.yml: the mass of the rear frame without the rider = "), "{message}");
    }
}
