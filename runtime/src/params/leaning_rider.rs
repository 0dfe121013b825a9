//! Moore's (2012) Whipple bicycle with a leaning rider, BicycleParameters'
//! `MooreRiderLean2012` parameter set, mapped onto the `rider_lean` model's parameters.
//!
//! Moore's rear frame C and front frame E have axes aligned with the steer axis (axis 3
//! along it, pointing down; axis 1 forward, perpendicular to it). The wheel centres sit
//! `d1` and `d3` from the steer axis and `d2` apart along it, so the rear frame's nominal
//! pitch, which is the benchmark's steer axis tilt λ, is the one that puts both wheels on
//! the ground: d2 cos λ − (d1 + d3) sin λ = rr − rf. Then
//!
//! - trail c = (rf sin λ − d3) / cos λ and wheelbase w = (d1 + rr sin λ) / cos λ − c
//!   (BicycleParameters' `benchmark_to_moore`, inverted);
//! - the rear frame's mass centre (l1, l2) from the rear wheel centre and the front frame's
//!   (l3, l4) from the front wheel centre, and both inertia tensors, rotate by −λ about y
//!   into benchmark axes;
//! - the hip roll axis is horizontal, `d4` below the rear wheel centre (negative: above), so
//!   the hinge height is zP = d4 − rr; the upper body G's mass centre is (l5, l6) from the
//!   point of that axis above the rear wheel centre, and its inertia is given in those
//!   horizontal axes, the benchmark's;
//! - k9 and c9 are the hip joint's stiffness and damping.

use generated::rider_lean;

use super::ParamError;

/// A `MooreRiderLean2012` parameter set, in Moore's symbols (SI units). Inertias are about
/// each body's mass centre; `i31` is the tensor's entry between axes 3 and 1.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LeaningRiderSet {
    /// Rear wheel radius (m).
    pub rr: f64,
    /// Front wheel radius (m).
    pub rf: f64,
    /// Distance of the rear wheel centre from the steer axis (m).
    pub d1: f64,
    /// Distance along the steer axis between the feet of the perpendiculars from the wheel
    /// centres (m).
    pub d2: f64,
    /// Distance of the front wheel centre from the steer axis (m).
    pub d3: f64,
    /// Height of the hip roll axis below the rear wheel centre (m; negative: above).
    pub d4: f64,
    /// Gravitational acceleration (m/s²).
    pub g: f64,
    /// The rear frame with the rider's legs (body C), in rear frame axes.
    pub rear_frame: MooreBody,
    /// The fork and handlebar (body E), mass centre from the front wheel centre.
    pub front_frame: MooreBody,
    /// The rider's upper body (body G), mass centre from the hip axis above the rear wheel
    /// centre, in horizontal axes.
    pub upper_body: MooreBody,
    /// The rear wheel (body D).
    pub rear_wheel: MooreWheel,
    /// The front wheel (body F).
    pub front_wheel: MooreWheel,
    /// Hip roll stiffness (N m/rad).
    pub k9: f64,
    /// Hip roll damping (N m s/rad).
    pub c9: f64,
}

/// A body symmetric about its 1–3 plane: mass, mass centre offset (along axes 1 and 3 of
/// its frame) and inertia about the mass centre.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MooreBody {
    /// Mass (kg).
    pub mass: f64,
    /// Mass centre offset along axis 1 (m).
    pub offset1: f64,
    /// Mass centre offset along axis 3 (m).
    pub offset3: f64,
    /// Moment of inertia about axis 1 (kg m²).
    pub i11: f64,
    /// Moment of inertia about axis 2 (kg m²).
    pub i22: f64,
    /// Moment of inertia about axis 3 (kg m²).
    pub i33: f64,
    /// Inertia tensor entry 31 (kg m²).
    pub i31: f64,
}

/// An axisymmetric wheel.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MooreWheel {
    /// Mass (kg).
    pub mass: f64,
    /// Moment of inertia about a diameter (kg m²).
    pub i11: f64,
    /// Moment of inertia about the axle (kg m²).
    pub i22: f64,
}

/// A vector (along 1, along 3) and a tensor (11, 33, 31) in axes rotated by λ about y,
/// expressed in the unrotated axes.
struct Unrotate {
    sin: f64,
    cos: f64,
}

impl Unrotate {
    fn vector(&self, a1: f64, a3: f64) -> (f64, f64) {
        (self.cos * a1 + self.sin * a3, -self.sin * a1 + self.cos * a3)
    }

    /// Rᵀ I R with R = [[cos, −sin], [sin, cos]] the rotation into the tilted axes.
    fn tensor(&self, i11: f64, i33: f64, i31: f64) -> (f64, f64, f64) {
        let (s, c) = (self.sin, self.cos);
        let xx = c * c * i11 + 2.0 * s * c * i31 + s * s * i33;
        let zz = s * s * i11 - 2.0 * s * c * i31 + c * c * i33;
        let xz = s * c * (i33 - i11) + (c * c - s * s) * i31;
        (xx, zz, xz)
    }
}

impl LeaningRiderSet {
    /// The nominal pitch of the rear frame, the steer axis tilt λ: the root of
    /// d2 cos λ − (d1 + d3) sin λ = rr − rf nearest the equal-radii root
    /// atan(d2 / (d1 + d3)), as BicycleParameters' Newton iteration from there finds it.
    pub fn steer_axis_tilt(&self, source: &str) -> Result<f64, ParamError> {
        let along = self.d1 + self.d3;
        let reach = self.d2.hypot(along);
        let ratio = (self.rr - self.rf) / reach;
        if ratio.is_nan() || ratio.abs() > 1.0 {
            return Err(ParamError::Invalid {
                source: source.to_string(),
                parameter: "the wheel offsets".to_string(),
                value: reach,
                expected: format!(
                    "no pitch of the rear frame puts both wheels on the ground: the wheel centres' distance \
                     √(d2² + (d1 + d3)²) must be at least |rr − rf| = {}",
                    (self.rr - self.rf).abs()
                ),
            });
        }
        Ok(ratio.acos() - along.atan2(self.d2))
    }

    /// The `rider_lean` model's parameters.
    pub fn to_rider_lean(&self, source: &str) -> Result<rider_lean::Parameters, ParamError> {
        let lam = self.steer_axis_tilt(source)?;
        let (sin, cos) = lam.sin_cos();
        let unrotate = Unrotate { sin, cos };
        let trail = (self.rf * sin - self.d3) / cos;
        let wheelbase = (self.d1 + self.rr * sin) / cos - trail;

        let (rear, front, upper) = (self.rear_frame, self.front_frame, self.upper_body);
        let (rear_dx, rear_dz) = unrotate.vector(rear.offset1, rear.offset3);
        let (front_dx, front_dz) = unrotate.vector(front.offset1, front.offset3);
        let (ib_xx, ib_zz, ib_xz) = unrotate.tensor(rear.i11, rear.i33, rear.i31);
        let (ih_xx, ih_zz, ih_xz) = unrotate.tensor(front.i11, front.i33, front.i31);
        let hip = self.d4 - self.rr;
        Ok(rider_lean::Parameters {
            w: wheelbase,
            c: trail,
            lam,
            g: self.g,
            rR: self.rr,
            mR: self.rear_wheel.mass,
            IRxx: self.rear_wheel.i11,
            IRyy: self.rear_wheel.i22,
            xB: rear_dx,
            zB: rear_dz - self.rr,
            mB: rear.mass,
            IBxx: ib_xx,
            IByy: rear.i22,
            IBzz: ib_zz,
            IBxz: ib_xz,
            xH: wheelbase + front_dx,
            zH: front_dz - self.rf,
            mH: front.mass,
            IHxx: ih_xx,
            IHyy: front.i22,
            IHzz: ih_zz,
            IHxz: ih_xz,
            rF: self.rf,
            mF: self.front_wheel.mass,
            IFxx: self.front_wheel.i11,
            IFyy: self.front_wheel.i22,
            mU: upper.mass,
            xU: upper.offset1,
            zU: hip + upper.offset3,
            IUxx: upper.i11,
            IUyy: upper.i22,
            IUzz: upper.i33,
            IUxz: upper.i31,
            zP: hip,
            kP: self.k9,
            cP: self.c9,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// BicycleParameters' `parameter_dicts.mooreriderlean2012_browser_jason`.
    fn browser_jason() -> LeaningRiderSet {
        let rr = 0.340958858855;
        let d4 = -1.011421527346159 + rr;
        LeaningRiderSet {
            rr,
            rf: 0.34352982332,
            d1: 0.9631492634872098,
            d2: 0.4338396131640938,
            d3: 0.0705000000001252,
            d4,
            g: 9.81,
            rear_frame: MooreBody {
                mass: 33.044,
                offset1: 0.47759794513190806,
                offset3: -0.1680324796714025,
                i11: 2.296859222953584,
                i22: 2.9922715238,
                i33: 1.5101858377464155,
                i31: 0.01594448114273473,
            },
            front_frame: MooreBody {
                mass: 3.22,
                offset1: -0.07654646159268344,
                offset3: -0.47166687226492093,
                i11: 0.2811355367159554,
                i22: 0.246138810935,
                i33: 0.06782113764394461,
                i31: 0.0063377219110826045,
            },
            upper_body: MooreBody {
                mass: 48.816,
                offset1: 0.231223496809401,
                offset3: -1.283035074598082 + rr - d4,
                i11: 2.038073562525466,
                i22: 1.692108544034995,
                i33: 1.100753962972129,
                i31: 0.002113501449812,
            },
            rear_wheel: MooreWheel { mass: 3.11, i11: 0.0904106601579, i22: 0.152467620286 },
            front_wheel: MooreWheel { mass: 2.02, i11: 0.0883819364527, i22: 0.149389340425 },
            k9: 0.0,
            c9: 0.0,
        }
    }

    /// The bicycle with the rider's legs is BicycleParameters'
    /// `parameter_dicts.meijaard2007_browser_jasonlegs`, given to 12 significant digits;
    /// the upper body and hip are where the set's comments put them.
    #[test]
    fn the_bicycle_is_meijaard2007_browser_jasonlegs() {
        let p = browser_jason().to_rider_lean("test").unwrap();
        let want = [
            (p.w, 1.121),
            (p.c, 0.0685808540382),
            (p.lam, 0.399680398707),
            (p.xB, 0.374570794542),
            (p.zB, -0.681592725778),
            (p.IBxx, 2.18917391377),
            (p.IByy, 2.9922715238),
            (p.IBzz, 1.61787114693),
            (p.IBxz, -0.27087131147),
            (p.xH, 0.866949640247),
            (p.zH, -0.748236400835),
            (p.IHxx, 0.253379594731),
            (p.IHyy, 0.246138810935),
            (p.IHzz, 0.0955770796289),
            (p.IHxz, -0.0720452391817),
            (p.zP, -1.011421527346159),
            (p.zU, -1.283035074598082),
            (p.xU, 0.231223496809401),
        ];
        for (got, want) in want {
            assert_relative_eq!(got, want, max_relative = 1e-10);
        }
    }

    #[test]
    fn the_tilt_solves_the_contact_condition() {
        let set = browser_jason();
        let lam = set.steer_axis_tilt("test").unwrap();
        let residual = set.d2 * lam.cos() - (set.d1 + set.d3) * lam.sin() - (set.rr - set.rf);
        assert!(residual.abs() < 1e-15, "{residual}");
    }

    #[test]
    fn wheels_too_close_for_the_radii_are_refused() {
        let set = LeaningRiderSet { d1: 0.01, d2: 0.0, d3: 0.0, rr: 0.5, rf: 0.3, ..browser_jason() };
        let message = set.to_rider_lean("set.yml").unwrap_err().to_string();
        assert!(message.starts_with("set.yml: the wheel offsets = ") && message.contains("rr − rf"), "{message}");
    }
}
