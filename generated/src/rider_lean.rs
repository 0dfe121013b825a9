//! The `rider_lean` model's evaluators, generated from `model-spec/models/rider_lean.toml`. Do not edit by hand.
//!
//! Regenerate with `cargo run -p bikedyn-codegen --release`.
//!
//! spec-sha256: 78e8ceb59457072e8b6184ffc04e4cdccc79e27708928f33f658b30f0f56cd49
//!
//! canonical form: 120 additions, 192 multiplications, 4 divisions, 0 square roots, 2 trigonometric calls
//!
//! velocity constraints: 114 additions, 235 multiplications, 1 divisions, 1 square roots, 8 trigonometric calls
//!
//! mass matrix, forcing, constraint rate, contact velocity: 974 additions, 1650 multiplications, 2 divisions, 1 square roots, 12 trigonometric calls
//!
//! velocity constraints and motion in one pass: 991 additions, 1668 multiplications, 2 divisions, 1 square roots, 12 trigonometric calls
//!
//! velocity constraints and kinetic energy in one pass: 550 additions, 917 multiplications, 1 divisions, 1 square roots, 10 trigonometric calls
//!
//! contact heights and their Jacobian: 301 additions, 791 multiplications, 1 divisions, 1 square roots, 8 trigonometric calls
//!
//! contact heights: 38 additions, 81 multiplications, 1 divisions, 1 square roots, 8 trigonometric calls
//!
//! potential energy: 45 additions, 70 multiplications, 0 divisions, 0 square roots, 10 trigonometric calls
//!
//! positions: 96 additions, 147 multiplications, 0 divisions, 0 square roots, 10 trigonometric calls
use crate::{
    Body, Canonical, Contact, Coordinate, Dual, Dynamics, Input, JointSpring,
    MissingParameter, Nonlinear, Parameter, ParameterSource, Role, Roles, Scalar, Wheel,
    fixed_size_speeds,
};
pub const NAME: &str = "rider_lean";
pub const DESCRIPTION: &str = "Whipple bicycle whose rider's upper body leans about a hip roll axis, held by a torsional spring and damper";
/// Parameters in the order the evaluators take them (`p`).
#[allow(clippy::approx_constant)]
pub const PARAMETERS: [Parameter; 36usize] = [
    Parameter {
        name: "w",
        unit: "m",
        meaning: "wheelbase",
        above: Some(0f64),
        below: None,
        plausible: Some((0.1f64, 10f64)),
    },
    Parameter {
        name: "c",
        unit: "m",
        meaning: "trail",
        above: None,
        below: None,
        plausible: Some((-2f64, 2f64)),
    },
    Parameter {
        name: "lam",
        unit: "rad",
        meaning: "steer axis tilt from vertical",
        above: Some(-1.5707963267948966f64),
        below: Some(1.5707963267948966f64),
        plausible: None,
    },
    Parameter {
        name: "g",
        unit: "m/s^2",
        meaning: "gravitational acceleration",
        above: None,
        below: None,
        plausible: Some((0.1f64, 100f64)),
    },
    Parameter {
        name: "rR",
        unit: "m",
        meaning: "rear wheel radius",
        above: None,
        below: None,
        plausible: Some((0.01f64, 5f64)),
    },
    Parameter {
        name: "mR",
        unit: "kg",
        meaning: "rear wheel mass",
        above: None,
        below: None,
        plausible: Some((0f64, 1000f64)),
    },
    Parameter {
        name: "IRxx",
        unit: "kg m^2",
        meaning: "rear wheel diametral moment of inertia",
        above: None,
        below: None,
        plausible: Some((0f64, 10000f64)),
    },
    Parameter {
        name: "IRyy",
        unit: "kg m^2",
        meaning: "rear wheel axial moment of inertia",
        above: None,
        below: None,
        plausible: Some((0f64, 10000f64)),
    },
    Parameter {
        name: "xB",
        unit: "m",
        meaning: "rear frame mass centre, forward of the rear contact",
        above: None,
        below: None,
        plausible: Some((-10f64, 10f64)),
    },
    Parameter {
        name: "zB",
        unit: "m",
        meaning: "rear frame mass centre, below the ground (negative: above)",
        above: None,
        below: None,
        plausible: Some((-10f64, 0f64)),
    },
    Parameter {
        name: "mB",
        unit: "kg",
        meaning: "rear frame and rider lower body mass",
        above: None,
        below: None,
        plausible: Some((0f64, 10000f64)),
    },
    Parameter {
        name: "IBxx",
        unit: "kg m^2",
        meaning: "rear frame moment of inertia about x at its mass centre",
        above: None,
        below: None,
        plausible: Some((0f64, 10000f64)),
    },
    Parameter {
        name: "IByy",
        unit: "kg m^2",
        meaning: "rear frame moment of inertia about y at its mass centre",
        above: None,
        below: None,
        plausible: Some((0f64, 10000f64)),
    },
    Parameter {
        name: "IBzz",
        unit: "kg m^2",
        meaning: "rear frame moment of inertia about z at its mass centre",
        above: None,
        below: None,
        plausible: Some((0f64, 10000f64)),
    },
    Parameter {
        name: "IBxz",
        unit: "kg m^2",
        meaning: "rear frame inertia tensor entry xz at its mass centre",
        above: None,
        below: None,
        plausible: Some((-10000f64, 10000f64)),
    },
    Parameter {
        name: "xH",
        unit: "m",
        meaning: "front frame mass centre, forward of the rear contact",
        above: None,
        below: None,
        plausible: Some((-10f64, 10f64)),
    },
    Parameter {
        name: "zH",
        unit: "m",
        meaning: "front frame mass centre, below the ground (negative: above)",
        above: None,
        below: None,
        plausible: Some((-10f64, 0f64)),
    },
    Parameter {
        name: "mH",
        unit: "kg",
        meaning: "front frame (fork and handlebar) mass",
        above: None,
        below: None,
        plausible: Some((0f64, 1000f64)),
    },
    Parameter {
        name: "IHxx",
        unit: "kg m^2",
        meaning: "front frame moment of inertia about x at its mass centre",
        above: None,
        below: None,
        plausible: Some((0f64, 10000f64)),
    },
    Parameter {
        name: "IHyy",
        unit: "kg m^2",
        meaning: "front frame moment of inertia about y at its mass centre",
        above: None,
        below: None,
        plausible: Some((0f64, 10000f64)),
    },
    Parameter {
        name: "IHzz",
        unit: "kg m^2",
        meaning: "front frame moment of inertia about z at its mass centre",
        above: None,
        below: None,
        plausible: Some((0f64, 10000f64)),
    },
    Parameter {
        name: "IHxz",
        unit: "kg m^2",
        meaning: "front frame inertia tensor entry xz at its mass centre",
        above: None,
        below: None,
        plausible: Some((-10000f64, 10000f64)),
    },
    Parameter {
        name: "rF",
        unit: "m",
        meaning: "front wheel radius",
        above: None,
        below: None,
        plausible: Some((0.01f64, 5f64)),
    },
    Parameter {
        name: "mF",
        unit: "kg",
        meaning: "front wheel mass",
        above: None,
        below: None,
        plausible: Some((0f64, 1000f64)),
    },
    Parameter {
        name: "IFxx",
        unit: "kg m^2",
        meaning: "front wheel diametral moment of inertia",
        above: None,
        below: None,
        plausible: Some((0f64, 10000f64)),
    },
    Parameter {
        name: "IFyy",
        unit: "kg m^2",
        meaning: "front wheel axial moment of inertia",
        above: None,
        below: None,
        plausible: Some((0f64, 10000f64)),
    },
    Parameter {
        name: "mU",
        unit: "kg",
        meaning: "rider upper body mass",
        above: None,
        below: None,
        plausible: Some((0f64, 1000f64)),
    },
    Parameter {
        name: "xU",
        unit: "m",
        meaning: "upper body mass centre, forward of the rear contact",
        above: None,
        below: None,
        plausible: Some((-10f64, 10f64)),
    },
    Parameter {
        name: "zU",
        unit: "m",
        meaning: "upper body mass centre, below the ground (negative: above)",
        above: None,
        below: None,
        plausible: Some((-10f64, 0f64)),
    },
    Parameter {
        name: "IUxx",
        unit: "kg m^2",
        meaning: "upper body moment of inertia about x at its mass centre",
        above: None,
        below: None,
        plausible: Some((0f64, 10000f64)),
    },
    Parameter {
        name: "IUyy",
        unit: "kg m^2",
        meaning: "upper body moment of inertia about y at its mass centre",
        above: None,
        below: None,
        plausible: Some((0f64, 10000f64)),
    },
    Parameter {
        name: "IUzz",
        unit: "kg m^2",
        meaning: "upper body moment of inertia about z at its mass centre",
        above: None,
        below: None,
        plausible: Some((0f64, 10000f64)),
    },
    Parameter {
        name: "IUxz",
        unit: "kg m^2",
        meaning: "upper body inertia tensor entry xz at its mass centre",
        above: None,
        below: None,
        plausible: Some((-10000f64, 10000f64)),
    },
    Parameter {
        name: "zP",
        unit: "m",
        meaning: "hip roll axis height, below the ground (negative: above)",
        above: None,
        below: None,
        plausible: Some((-10f64, 0f64)),
    },
    Parameter {
        name: "kP",
        unit: "N m/rad",
        meaning: "hip roll stiffness",
        above: None,
        below: None,
        plausible: Some((0f64, 1000000000f64)),
    },
    Parameter {
        name: "cP",
        unit: "N m s/rad",
        meaning: "hip roll damping",
        above: None,
        below: None,
        plausible: Some((0f64, 10000000f64)),
    },
];
/// The canonical coordinates q, in matrix order.
pub const CANONICAL_COORDINATES: [&str; 3usize] = ["lean", "steer", "rider_lean"];
/// Every coordinate, in the order the nonlinear evaluators take them (`q`).
pub const COORDINATES: [Coordinate; 7usize] = [
    Coordinate {
        name: "yaw",
        meaning: "heading of the rear frame, about the downward vertical (rad)",
        role: Role::Ignorable,
        speed: 4usize,
        wheel: false,
    },
    Coordinate {
        name: "lean",
        meaning: "roll of the rear frame, positive to the right (rad)",
        role: Role::Independent,
        speed: 0usize,
        wheel: false,
    },
    Coordinate {
        name: "pitch",
        meaning: "pitch of the rear frame, positive nose up (rad); fixed by the front contact",
        role: Role::Dependent,
        speed: 5usize,
        wheel: false,
    },
    Coordinate {
        name: "steer",
        meaning: "steer angle about the steer axis, positive to the right (rad)",
        role: Role::Independent,
        speed: 1usize,
        wheel: false,
    },
    Coordinate {
        name: "rear_wheel_angle",
        meaning: "rear wheel rotation relative to the rear frame (rad)",
        role: Role::Ignorable,
        speed: 3usize,
        wheel: true,
    },
    Coordinate {
        name: "front_wheel_angle",
        meaning: "front wheel rotation relative to the front frame (rad)",
        role: Role::Ignorable,
        speed: 6usize,
        wheel: true,
    },
    Coordinate {
        name: "rider_lean",
        meaning: "roll of the rider's upper body relative to the rear frame, positive to the right (rad)",
        role: Role::Independent,
        speed: 2usize,
        wheel: false,
    },
];
/// Every speed, independent then dependent (`u`).
pub const SPEEDS: [&str; 7usize] = [
    "lean_rate",
    "steer_rate",
    "rider_lean_rate",
    "rear_wheel_rate",
    "yaw_rate",
    "pitch_rate",
    "front_wheel_rate",
];
/// The inputs (`inputs`).
pub const INPUTS: [Input; 3usize] = [
    Input {
        name: "lean_torque",
        unit: "N m",
        meaning: "torque acting on the lean coordinate",
        coordinate: "lean",
    },
    Input {
        name: "steer_torque",
        unit: "N m",
        meaning: "torque between the rear and front frames about the steer axis",
        coordinate: "steer",
    },
    Input {
        name: "hip_torque",
        unit: "N m",
        meaning: "torque between the rear frame and the upper body about the hip roll axis",
        coordinate: "rider_lean",
    },
];
/// The parameter holding the gravitational acceleration.
pub const GRAVITY: &str = "g";
/// The rigid bodies other than the wheels.
pub const BODIES: [Body; 3usize] = [
    Body {
        name: "upper_body",
        meaning: "rider upper body",
        mass: "mU",
        mass_centre: "upper_body_mass_centre",
        mass_centre_parameters: &["zU", "zP"],
        inertia: crate::Inertia {
            xx: "IUxx",
            yy: "IUyy",
            zz: "IUzz",
            xy: None,
            xz: Some("IUxz"),
            yz: None,
        },
    },
    Body {
        name: "rear_frame",
        meaning: "rear frame",
        mass: "mB",
        mass_centre: "rear_frame_mass_centre",
        mass_centre_parameters: &["xB", "zB", "rR"],
        inertia: crate::Inertia {
            xx: "IBxx",
            yy: "IByy",
            zz: "IBzz",
            xy: None,
            xz: Some("IBxz"),
            yz: None,
        },
    },
    Body {
        name: "front_frame",
        meaning: "front frame",
        mass: "mH",
        mass_centre: "front_frame_mass_centre",
        mass_centre_parameters: &["xH", "w", "c", "zH"],
        inertia: crate::Inertia {
            xx: "IHxx",
            yy: "IHyy",
            zz: "IHzz",
            xy: None,
            xz: Some("IHxz"),
            yz: None,
        },
    },
];
/// The rolling wheels.
pub const WHEELS: [Wheel; 2usize] = [
    Wheel {
        name: "rear_wheel",
        meaning: "rear wheel",
        radius: "rR",
        mass: "mR",
        axial_inertia: "IRyy",
        diametral_inertia: "IRxx",
        contact: crate::WheelContact::Root,
    },
    Wheel {
        name: "front_wheel",
        meaning: "front wheel",
        radius: "rF",
        mass: "mF",
        axial_inertia: "IFyy",
        diametral_inertia: "IFxx",
        contact: crate::WheelContact::Constrained,
    },
];
/// The torsional springs and dampers on joints.
pub const JOINT_SPRINGS: [JointSpring; 1usize] = [
    JointSpring {
        coordinate: "rider_lean",
        stiffness: "kP",
        damping: "cP",
    },
];
/// The canonical coordinates the analyses give a meaning.
pub const ROLES: Roles = Roles {
    lean: Some("lean"),
    steer: Some("steer"),
};
/// The parameters by name, in SI units; [`Parameters::to_array`] gives the `p` the
/// evaluators take.
#[derive(Debug, Clone, Copy, PartialEq)]
#[allow(non_snake_case)]
pub struct Parameters {
    /// wheelbase (m)
    pub w: f64,
    /// trail (m)
    pub c: f64,
    /// steer axis tilt from vertical (rad)
    pub lam: f64,
    /// gravitational acceleration (m/s^2)
    pub g: f64,
    /// rear wheel radius (m)
    pub rR: f64,
    /// rear wheel mass (kg)
    pub mR: f64,
    /// rear wheel diametral moment of inertia (kg m^2)
    pub IRxx: f64,
    /// rear wheel axial moment of inertia (kg m^2)
    pub IRyy: f64,
    /// rear frame mass centre, forward of the rear contact (m)
    pub xB: f64,
    /// rear frame mass centre, below the ground (negative: above) (m)
    pub zB: f64,
    /// rear frame and rider lower body mass (kg)
    pub mB: f64,
    /// rear frame moment of inertia about x at its mass centre (kg m^2)
    pub IBxx: f64,
    /// rear frame moment of inertia about y at its mass centre (kg m^2)
    pub IByy: f64,
    /// rear frame moment of inertia about z at its mass centre (kg m^2)
    pub IBzz: f64,
    /// rear frame inertia tensor entry xz at its mass centre (kg m^2)
    pub IBxz: f64,
    /// front frame mass centre, forward of the rear contact (m)
    pub xH: f64,
    /// front frame mass centre, below the ground (negative: above) (m)
    pub zH: f64,
    /// front frame (fork and handlebar) mass (kg)
    pub mH: f64,
    /// front frame moment of inertia about x at its mass centre (kg m^2)
    pub IHxx: f64,
    /// front frame moment of inertia about y at its mass centre (kg m^2)
    pub IHyy: f64,
    /// front frame moment of inertia about z at its mass centre (kg m^2)
    pub IHzz: f64,
    /// front frame inertia tensor entry xz at its mass centre (kg m^2)
    pub IHxz: f64,
    /// front wheel radius (m)
    pub rF: f64,
    /// front wheel mass (kg)
    pub mF: f64,
    /// front wheel diametral moment of inertia (kg m^2)
    pub IFxx: f64,
    /// front wheel axial moment of inertia (kg m^2)
    pub IFyy: f64,
    /// rider upper body mass (kg)
    pub mU: f64,
    /// upper body mass centre, forward of the rear contact (m)
    pub xU: f64,
    /// upper body mass centre, below the ground (negative: above) (m)
    pub zU: f64,
    /// upper body moment of inertia about x at its mass centre (kg m^2)
    pub IUxx: f64,
    /// upper body moment of inertia about y at its mass centre (kg m^2)
    pub IUyy: f64,
    /// upper body moment of inertia about z at its mass centre (kg m^2)
    pub IUzz: f64,
    /// upper body inertia tensor entry xz at its mass centre (kg m^2)
    pub IUxz: f64,
    /// hip roll axis height, below the ground (negative: above) (m)
    pub zP: f64,
    /// hip roll stiffness (N m/rad)
    pub kP: f64,
    /// hip roll damping (N m s/rad)
    pub cP: f64,
}
impl Parameters {
    /// From values in [`PARAMETERS`] order.
    pub fn from_array(p: &[f64; 36usize]) -> Self {
        Parameters {
            w: p[0usize],
            c: p[1usize],
            lam: p[2usize],
            g: p[3usize],
            rR: p[4usize],
            mR: p[5usize],
            IRxx: p[6usize],
            IRyy: p[7usize],
            xB: p[8usize],
            zB: p[9usize],
            mB: p[10usize],
            IBxx: p[11usize],
            IByy: p[12usize],
            IBzz: p[13usize],
            IBxz: p[14usize],
            xH: p[15usize],
            zH: p[16usize],
            mH: p[17usize],
            IHxx: p[18usize],
            IHyy: p[19usize],
            IHzz: p[20usize],
            IHxz: p[21usize],
            rF: p[22usize],
            mF: p[23usize],
            IFxx: p[24usize],
            IFyy: p[25usize],
            mU: p[26usize],
            xU: p[27usize],
            zU: p[28usize],
            IUxx: p[29usize],
            IUyy: p[30usize],
            IUzz: p[31usize],
            IUxz: p[32usize],
            zP: p[33usize],
            kP: p[34usize],
            cP: p[35usize],
        }
    }
    /// The values in [`PARAMETERS`] order.
    pub fn to_array(&self) -> [f64; 36usize] {
        [
            self.w,
            self.c,
            self.lam,
            self.g,
            self.rR,
            self.mR,
            self.IRxx,
            self.IRyy,
            self.xB,
            self.zB,
            self.mB,
            self.IBxx,
            self.IByy,
            self.IBzz,
            self.IBxz,
            self.xH,
            self.zH,
            self.mH,
            self.IHxx,
            self.IHyy,
            self.IHzz,
            self.IHxz,
            self.rF,
            self.mF,
            self.IFxx,
            self.IFyy,
            self.mU,
            self.xU,
            self.zU,
            self.IUxx,
            self.IUyy,
            self.IUzz,
            self.IUxz,
            self.zP,
            self.kP,
            self.cP,
        ]
    }
    /// From any source of named values; the first parameter it lacks is the error.
    pub fn from_set(set: &impl ParameterSource) -> Result<Self, MissingParameter> {
        let get = |name: &'static str| {
            set
                .parameter(name)
                .ok_or(MissingParameter {
                    model: NAME,
                    name,
                })
        };
        Ok(Parameters {
            w: get("w")?,
            c: get("c")?,
            lam: get("lam")?,
            g: get("g")?,
            rR: get("rR")?,
            mR: get("mR")?,
            IRxx: get("IRxx")?,
            IRyy: get("IRyy")?,
            xB: get("xB")?,
            zB: get("zB")?,
            mB: get("mB")?,
            IBxx: get("IBxx")?,
            IByy: get("IByy")?,
            IBzz: get("IBzz")?,
            IBxz: get("IBxz")?,
            xH: get("xH")?,
            zH: get("zH")?,
            mH: get("mH")?,
            IHxx: get("IHxx")?,
            IHyy: get("IHyy")?,
            IHzz: get("IHzz")?,
            IHxz: get("IHxz")?,
            rF: get("rF")?,
            mF: get("mF")?,
            IFxx: get("IFxx")?,
            IFyy: get("IFyy")?,
            mU: get("mU")?,
            xU: get("xU")?,
            zU: get("zU")?,
            IUxx: get("IUxx")?,
            IUyy: get("IUyy")?,
            IUzz: get("IUzz")?,
            IUxz: get("IUxz")?,
            zP: get("zP")?,
            kP: get("kP")?,
            cP: get("cP")?,
        })
    }
    /// The canonical matrices for these parameters.
    pub fn canonical(&self) -> Canonical<3usize> {
        canonical(&self.to_array())
    }
}
/// The canonical matrices M, C0, C1, K0, K2, Ks for one parameter set, on f64 or dual
/// numbers.
#[allow(non_snake_case, clippy::all)]
pub fn canonical<S: Scalar>(p: &[S; 36usize]) -> Canonical<3usize, S> {
    let [w, c, lam, _, rR, mR, IRxx, IRyy, xB, zB, mB, IBxx, _, IBzz, IBxz, xH, zH, mH,
    IHxx, _, IHzz, IHxz, rF, mF, IFxx, IFyy, mU, xU, zU, IUxx, _, IUzz, IUxz, zP, kP, cP,
    ] = *p;
    let (sin_lam, cos_lam) = lam.sin_cos();
    let t0 = zH * zH;
    let t1 = t0 * mH;
    let t2 = rF * rF;
    let t3 = t2 * mF;
    let t4 = S::constant(1.0) / w;
    let t5 = S::constant(1.0) - t4 * xH;
    let t6 = -t4 * xB * zB * mB;
    let t7 = t4 * IBxz;
    let t8 = t4 * IHxz;
    let t9 = -t4 * mU * xU * zU;
    let t10 = t4 * IUxz;
    let t11 = sin_lam * (IHxx + IFxx + t3) + sin_lam * t0 * mH
        + cos_lam
            * (w * zH * mH + c * (zH * mH * t5 + t6 + t7 + t8 + t9 + t10) - xH * zH * mH
                + IHxz);
    let t12 = zU - zP;
    let t13 = mU * zU * t12 + IUxx;
    let t14 = S::constant(1.0) / (w * w);
    let t15 = t14 * xH;
    let t16 = t14 * IRxx;
    let t17 = t14 * IBzz;
    let t18 = t14 * IHzz;
    let t19 = t14 * IFxx;
    let t20 = t14 * mU * (xU * xU);
    let t21 = t14 * IUzz;
    let t22 = t14 * (xB * xB) * mB;
    let t23 = xH * xH;
    let t24 = -t4 * zU + t4 * zP;
    let t25 = cos_lam * c * (mU * xU * t24 + t10);
    let t26 = t4 * rF * mF;
    let t27 = S::constant(1.0) / rR;
    let t28 = S::constant(1.0) / rF;
    let t29 = t4 * t28 * IFyy;
    let t30 = t4 * rR * mR - t4 * zB * mB - t4 * zH * mH + t26 - t4 * mU * zU
        + t4 * t27 * IRyy + t29;
    let t31 = rF * mF;
    let t32 = -t4 + t15;
    let t33 = t14 * xB * mB;
    let t34 = t14 * mU * xU;
    let t35 = t4 * xH;
    let t36 = -sin_lam * t4 * zH * mH;
    let t37 = zH * mH;
    let t38 = -rF * mF;
    let t39 = c * (-t4 * xB * mB - t4 * mU * xU) + mH * (w + c * t5 - xH);
    let t40 = sin_lam * zH * mH - sin_lam * rF * mF + cos_lam * t39;
    let t41 = mU * t12;
    Canonical {
        m: [
            [
                IRxx + IBxx + IHxx + IFxx + mU * (zU * zU) + IUxx + (rR * rR) * mR
                    + (zB * zB) * mB + t1 + t3,
                t11,
                t13,
            ],
            [
                t11,
                cos_lam
                    * (S::constant(2.0) * sin_lam * w * zH * mH
                        - S::constant(2.0) * sin_lam * xH * zH * mH
                        + S::constant(2.0) * sin_lam * IHxz
                        + cos_lam
                            * (w
                                * (w * mH + S::constant(2.0) * c * mH
                                    - S::constant(2.0) * xH * mH)
                                + c
                                    * (c
                                        * (mH
                                            * (S::constant(1.0) + xH * (-S::constant(2.0) * t4 + t15))
                                            + t16 + t17 + t18 + t19 + t20 + t21 + t22)
                                        + xH * mH * (-S::constant(4.0) + S::constant(2.0) * t4 * xH)
                                        + S::constant(2.0) * t4 * IHzz
                                        + S::constant(2.0) * t4 * IFxx) + mH * (t23 - t0) - IHxx
                                + IHzz - t2 * mF)
                        + c
                            * (S::constant(2.0) * sin_lam * t4 * IHxz
                                + mH
                                    * (S::constant(2.0) * sin_lam * zH
                                        - S::constant(2.0) * sin_lam * t4 * xH * zH))) + IHxx + IFxx
                    + t1 + t3,
                t25,
            ],
            [t13, t25, mU * (zU * (zU - S::constant(2.0) * zP) + zP * zP) + IUxx],
        ],
        c0: [
            [S::constant(0.0), S::constant(0.0), S::constant(0.0)],
            [S::constant(0.0), S::constant(0.0), S::constant(0.0)],
            [S::constant(0.0), S::constant(0.0), cP],
        ],
        c1: [
            [
                S::constant(0.0),
                cos_lam
                    * (c * t30 + t31 + t6 + t7 - t4 * xH * zH * mH + t8 + t9 + t10
                        + t28 * IFyy),
                S::constant(0.0),
            ],
            [
                cos_lam * (c * (-t4 * t27 * IRyy - t4 * t28 * IFyy) - t28 * IFyy),
                cos_lam
                    * (sin_lam * (t31 + t8) - sin_lam * t4 * xH * zH * mH
                        + cos_lam
                            * (c
                                * (c * (mH * t32 + t33 + t34)
                                    + mH * (-S::constant(1.0) + t14 * t23) + t16 + t17 + t18
                                    + t19 + t20 + t21 + t22)
                                + xH * mH * (-S::constant(1.0) + t35) + t4 * IHzz
                                + t4 * IFxx) + c * (t36 + sin_lam * t4 * rF * mF)),
                S::constant(0.0),
            ],
            [
                S::constant(0.0),
                cos_lam * (mU * (c * t24 + xU * t24) + t10),
                S::constant(0.0),
            ],
        ],
        k0: [
            [-rR * mR + zB * mB + t37 + t38 + mU * zU, t40, t41],
            [
                t40,
                cos_lam * (sin_lam * t39 + cos_lam * (-zH * mH + t31)) + t37 + t38,
                S::constant(0.0),
            ],
            [t41, S::constant(0.0), t41],
        ],
        k2: [
            [S::constant(0.0), cos_lam * t30, S::constant(0.0)],
            [
                S::constant(0.0),
                cos_lam
                    * (sin_lam * (t26 + t29) + t36
                        + cos_lam
                            * (c * (t33 + t34)
                                + mH * (-S::constant(1.0) + c * t32 + t35))),
                S::constant(0.0),
            ],
            [S::constant(0.0), cos_lam * mU * t24, S::constant(0.0)],
        ],
        ks: [
            [S::constant(0.0), S::constant(0.0), S::constant(0.0)],
            [S::constant(0.0), S::constant(0.0), S::constant(0.0)],
            [S::constant(0.0), S::constant(0.0), kP],
        ],
    }
}
/// The velocity constraints' matrix A(q): A u = 0, on f64 or dual numbers.
#[allow(non_snake_case, clippy::all)]
pub fn velocity_constraints<S: Scalar>(
    p: &[S; 36usize],
    q: &[S; 7usize],
) -> [[S; 7usize]; 3usize] {
    let [w, c, lam, _, rR, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, rF, _, _,
    _, _, _, _, _, _, _, _, _, _, _] = *p;
    let [_, lean, pitch, steer, _, _, _] = *q;
    let (sin_lam, cos_lam) = lam.sin_cos();
    let (sin_lean, cos_lean) = lean.sin_cos();
    let (sin_pitch, cos_pitch) = pitch.sin_cos();
    let (sin_steer, cos_steer) = steer.sin_cos();
    let t0 = cos_lam * cos_lam;
    let t1 = cos_pitch
        * (-S::constant(2.0) * sin_pitch * sin_lam * cos_lam
            + cos_pitch * (-S::constant(1.0) + S::constant(2.0) * t0));
    let t2 = -t0;
    let t3 = cos_steer * cos_steer;
    let t4 = cos_pitch
        * (S::constant(2.0) * sin_pitch * sin_lam * cos_lam
            + cos_pitch * (S::constant(1.0) - S::constant(2.0) * t0));
    let t5 = S::constant(1.0)
        + cos_lean
            * (cos_lean * (t1 + t2 + t3 * (S::constant(1.0) + t4 + t0))
                + cos_steer
                    * (-S::constant(2.0) * sin_lean * sin_pitch * cos_lam * sin_steer
                        - S::constant(2.0) * sin_lean * cos_pitch * sin_lam * sin_steer))
        - t3;
    let t6 = S::constant(1.0) / t5.sqrt();
    let t7 = rF * t6
        * (cos_lean
            * (sin_lean * (t4 + t0 + t3 * (-S::constant(1.0) + t1 + t2))
                + cos_lean * cos_steer
                    * (-S::constant(2.0) * sin_pitch * cos_lam * sin_steer
                        - S::constant(2.0) * cos_pitch * sin_lam * sin_steer))
            + cos_steer
                * (sin_pitch * cos_lam * sin_steer + cos_pitch * sin_lam * sin_steer));
    let t8 = cos_lean * (-sin_pitch * sin_lam + cos_pitch * cos_lam);
    let t9 = rF * t6 * t5;
    let t10 = sin_pitch * sin_lam - cos_pitch * cos_lam;
    let t11 = sin_lean * t10;
    let t12 = -rR;
    let t13 = -sin_pitch * w;
    let t14 = -cos_steer * rF;
    let t15 = t14 + rR;
    let t16 = cos_pitch * t15;
    let t17 = S::constant(1.0) - cos_steer;
    let t18 = cos_steer * c - c;
    let t19 = sin_pitch * t18;
    let t20 = -S::constant(1.0) + cos_steer;
    let t21 = -sin_lam * cos_steer * rF + sin_lam * rF;
    let t22 = sin_lam * cos_steer * c - sin_lam * c;
    let t23 = cos_steer * rF;
    let t24 = t23 - rF;
    let t25 = sin_pitch * cos_lam + cos_pitch * sin_lam;
    let t26 = sin_lean * cos_steer + cos_lean * sin_steer * t25;
    let t27 = sin_lean * sin_steer * (-sin_pitch * cos_lam - cos_pitch * sin_lam)
        + cos_lean * cos_steer;
    let t28 = t23 + t12;
    let t29 = -cos_steer * c + c;
    let t30 = sin_pitch * w + cos_pitch * t28
        + cos_lam
            * (sin_pitch * sin_lam * rF * t20 + cos_pitch * sin_lam * t29
                + cos_lam * (sin_pitch * t29 + cos_pitch * rF * t17)) + rR;
    let t31 = rF * t6
        * (-sin_lean * sin_pitch * sin_lam * sin_steer * cos_steer
            + sin_lean * cos_pitch * cos_lam * sin_steer * cos_steer
            + cos_lean
                * (cos_pitch
                    * (-sin_pitch + sin_pitch * t3
                        + cos_pitch * cos_lam
                            * (S::constant(2.0) * sin_lam
                                - S::constant(2.0) * sin_lam * t3)
                        + t0
                            * (S::constant(2.0) * sin_pitch
                                - S::constant(2.0) * sin_pitch * t3))
                    + cos_lam * (-sin_lam + sin_lam * t3)));
    let t32 = sin_pitch * t15 + cos_pitch * w
        + cos_lam
            * (sin_pitch * t22 + cos_pitch * (sin_lam * cos_steer * rF - sin_lam * rF)
                + cos_lam * (sin_pitch * t24 + cos_pitch * t29));
    let t33 = sin_steer * t10;
    [
        [
            S::constant(0.0),
            -t7 * t8 + t9 * t11
                + sin_steer
                    * (sin_pitch * rF
                        + cos_lam
                            * (-sin_pitch * sin_lam * c - cos_pitch * sin_lam * rF
                                + cos_lam * (-sin_pitch * rF + cos_pitch * c))),
            S::constant(0.0),
            t12,
            -t7
                + sin_lean
                    * (t13 + t16
                        + cos_lam
                            * (sin_pitch * sin_lam * rF * t17 + cos_pitch * sin_lam * t18
                                + cos_lam * (t19 + cos_pitch * rF * t20)) + t12)
                - cos_lean * sin_lam * sin_steer * rF
                + cos_lean * cos_lam * sin_steer * c,
            -sin_lean * t7 + cos_lean * t9 + t13 + t16
                + cos_lam
                    * (sin_pitch * t21 + cos_pitch * t22
                        + cos_lam * (t19 + cos_pitch * t24)) + t12,
            -t7 * t26 + t9 * t27,
        ],
        [
            -t9 + -sin_lean * sin_lam * sin_steer * rF
                + sin_lean * cos_lam * sin_steer * c + cos_lean * t30,
            t31 * t8 - t9 * t25
                + sin_lean
                    * (-cos_pitch * sin_steer * rF
                        + cos_lam
                            * (cos_lam * sin_steer * (sin_pitch * c + cos_pitch * rF)
                                + sin_steer
                                    * (-sin_pitch * sin_lam * rF + cos_pitch * sin_lam * c)))
                + cos_lean * sin_lam * cos_steer * rF
                - cos_lean * cos_lam * cos_steer * c,
            S::constant(0.0),
            S::constant(0.0),
            t31 + t32,
            sin_lean * t31 + sin_lean * t32,
            t31 * t26 - t9 * t33,
        ],
        [
            t7 + sin_lean * t30 + cos_lean * sin_lam * sin_steer * rF
                - cos_lean * cos_lam * sin_steer * c,
            -t31 * t11 + t7 * t25 + sin_lean * sin_lam * cos_steer * rF
                - sin_lean * cos_lam * cos_steer * c
                + cos_lean
                    * (cos_pitch * sin_steer * rF
                        + cos_lam
                            * (cos_lam * sin_steer * (-sin_pitch * c - cos_pitch * rF)
                                + sin_steer
                                    * (sin_pitch * sin_lam * rF - cos_pitch * sin_lam * c))),
            S::constant(0.0),
            S::constant(0.0),
            S::constant(0.0),
            -cos_lean * t31
                + cos_lean
                    * (sin_pitch * t28 - cos_pitch * w
                        + cos_lam
                            * (sin_pitch * (-sin_lam * cos_steer * c + sin_lam * c)
                                + cos_pitch * t21
                                + cos_lam * (sin_pitch * (t14 + rF) + cos_pitch * t18))),
            -t31 * t27 + t7 * t33,
        ],
    ]
}
/// The unconstrained equations M u̇ = f, the constraints' rate term and the root contact
/// velocity, on f64 or dual numbers.
#[allow(non_snake_case, clippy::all)]
pub fn dynamics<S: Scalar>(
    p: &[S; 36usize],
    q: &[S; 7usize],
    u: &[S; 7usize],
    inputs: &[S; 3usize],
) -> Dynamics<7usize, 3usize, S> {
    let [w, c, lam, g, rR, mR, IRxx, IRyy, xB, zB, mB, IBxx, IByy, IBzz, IBxz, xH, zH,
    mH, IHxx, IHyy, IHzz, IHxz, rF, mF, IFxx, IFyy, mU, xU, zU, IUxx, IUyy, IUzz, IUxz,
    zP, kP, cP] = *p;
    let [yaw, lean, pitch, steer, _, _, rider_lean] = *q;
    let [lean_rate, steer_rate, rider_lean_rate, rear_wheel_rate, yaw_rate, pitch_rate,
    front_wheel_rate] = *u;
    let [lean_torque, steer_torque, hip_torque] = *inputs;
    let (sin_lam, cos_lam) = lam.sin_cos();
    let (sin_lean, cos_lean) = lean.sin_cos();
    let (sin_pitch, cos_pitch) = pitch.sin_cos();
    let (sin_rider_lean, cos_rider_lean) = rider_lean.sin_cos();
    let (sin_steer, cos_steer) = steer.sin_cos();
    let (sin_yaw, cos_yaw) = yaw.sin_cos();
    let t0 = sin_pitch * IBzz + cos_pitch * IBxz;
    let t1 = sin_pitch * IRxx;
    let t2 = cos_pitch * IUxx;
    let t3 = sin_pitch * cos_rider_lean;
    let t4 = IUxz * t3;
    let t5 = t2 + t4;
    let t6 = sin_pitch * IBxz + cos_pitch * IBxx;
    let t7 = cos_pitch * IRxx;
    let t8 = cos_lean * rR;
    let t9 = sin_lean * rR;
    let t10 = sin_pitch * xB;
    let t11 = -rR;
    let t12 = t11 - zB;
    let t13 = cos_pitch * t12;
    let t14 = t10 + t13 + rR;
    let t15 = cos_lean * t14;
    let t16 = sin_lean * t14;
    let t17 = -cos_steer * zH;
    let t18 = t17 + t11;
    let t19 = t17 + zH;
    let t20 = -w;
    let t21 = -c;
    let t22 = t20 + t21 + xH;
    let t23 = -xH;
    let t24 = cos_steer * t22 + w + c + t23;
    let t25 = cos_steer * zH;
    let t26 = t25 - zH;
    let t27 = cos_lam
        * (sin_pitch * sin_lam * t19 + cos_pitch * sin_lam * t24
            + cos_lam * (sin_pitch * t24 + cos_pitch * t26));
    let t28 = sin_pitch * xH + cos_pitch * t18 + t27 + rR;
    let t29 = sin_lean * sin_lam * sin_steer * zH + cos_lean * t28
        + cos_lam
            * (sin_lean * sin_steer * w + sin_lean * sin_steer * c
                - sin_lean * sin_steer * xH);
    let t30 = -cos_lean * sin_lam * sin_steer * zH;
    let t31 = cos_lam
        * (-cos_lean * sin_steer * w - cos_lean * sin_steer * c
            + cos_lean * sin_steer * xH);
    let t32 = sin_lean * t28 + t30 + t31;
    let t33 = cos_steer * rF;
    let t34 = t33 + t11;
    let t35 = -S::constant(1.0) + cos_steer;
    let t36 = sin_pitch * sin_lam * rF * t35;
    let t37 = -cos_steer * c + c;
    let t38 = S::constant(1.0) - cos_steer;
    let t39 = cos_pitch * rF * t38;
    let t40 = sin_pitch * w + cos_pitch * t34
        + cos_lam * (t36 + cos_pitch * sin_lam * t37 + cos_lam * (sin_pitch * t37 + t39))
        + rR;
    let t41 = -sin_lean * sin_lam * sin_steer * rF + sin_lean * cos_lam * sin_steer * c
        + cos_lean * t40;
    let t42 = cos_lean * sin_lam * sin_steer * rF;
    let t43 = -cos_lean * cos_lam * sin_steer * c;
    let t44 = sin_lean * t40 + t42 + t43;
    let t45 = cos_pitch * IUxz + IUzz * t3;
    let t46 = sin_pitch * sin_lam - cos_pitch * cos_lam;
    let t47 = sin_steer * t46;
    let t48 = IFyy * t47;
    let t49 = cos_pitch
        + cos_lam * (sin_pitch * sin_lam * t38 + cos_pitch * cos_lam * t35);
    let t50 = sin_pitch * cos_steer;
    let t51 = sin_pitch * cos_lam * t38;
    let t52 = cos_pitch * sin_lam;
    let t53 = -cos_pitch * sin_lam * cos_steer;
    let t54 = t50 + cos_lam * (t51 + t52 + t53);
    let t55 = IHxx * t49 + IHxz * t54;
    let t56 = IHyy * t47;
    let t57 = IHzz * t54 + IHxz * t49;
    let t58 = IFxx * t49;
    let t59 = IFxx * t54;
    let t60 = sin_pitch * xU;
    let t61 = t60
        + cos_pitch
            * (t11 - cos_rider_lean * zU + zP * (-S::constant(1.0) + cos_rider_lean))
        + rR;
    let t62 = sin_lean * sin_rider_lean * zU - sin_lean * sin_rider_lean * zP
        + cos_lean * t61;
    let t63 = sin_lean * t61 - cos_lean * sin_rider_lean * zU
        + cos_lean * sin_rider_lean * zP;
    let t64 = sin_pitch * sin_rider_lean;
    let t65 = IUyy * t64;
    let t66 = w + c + t23;
    let t67 = sin_pitch * t66;
    let t68 = sin_lean * cos_pitch * sin_steer * zH - cos_lean * sin_lam * cos_steer * zH
        + cos_lam
            * (sin_lean * cos_lam * sin_steer * (t67 - cos_pitch * zH)
                + sin_lean * sin_steer
                    * (sin_pitch * sin_lam * zH + cos_pitch * sin_lam * t66)
                + cos_lean * cos_steer * t22);
    let t69 = sin_pitch * t22;
    let t70 = -sin_lean * sin_lam * cos_steer * zH
        - cos_lean * cos_pitch * sin_steer * zH
        + cos_lam
            * (sin_lean * cos_steer * t22
                + cos_lean * cos_lam * sin_steer * (t69 + cos_pitch * zH)
                + cos_lean * sin_steer
                    * (-sin_pitch * sin_lam * zH + cos_pitch * sin_lam * t22));
    let t71 = mH * (t29 * t68 + t32 * t70);
    let t72 = sin_pitch * c;
    let t73 = sin_lean
        * (-cos_pitch * sin_steer * rF
            + cos_lam
                * (cos_lam * sin_steer * (t72 + cos_pitch * rF)
                    + sin_steer * (-sin_pitch * sin_lam * rF + cos_pitch * sin_lam * c)))
        + cos_lean * sin_lam * cos_steer * rF - cos_lean * cos_lam * cos_steer * c;
    let t74 = -sin_pitch * c;
    let t75 = sin_lean * sin_lam * cos_steer * rF - sin_lean * cos_lam * cos_steer * c
        + cos_lean
            * (cos_pitch * sin_steer * rF
                + cos_lam
                    * (cos_lam * sin_steer * (t74 - cos_pitch * rF)
                        + sin_steer
                            * (sin_pitch * sin_lam * rF - cos_pitch * sin_lam * c)));
    let t76 = mF * (t41 * t73 + t44 * t75);
    let t77 = sin_lam * IFxx;
    let t78 = cos_lam * IFxx;
    let t79 = sin_lam * IHxx + cos_lam * IHxz;
    let t80 = sin_lam * IHxz + cos_lam * IHzz;
    let t81 = -zP;
    let t82 = zU + t81;
    let t83 = -zU + zP;
    let t84 = sin_lean * cos_pitch * sin_rider_lean * t82
        + cos_lean * cos_rider_lean * t83;
    let t85 = sin_lean * cos_rider_lean * t83
        + cos_lean * cos_pitch * sin_rider_lean * t83;
    let t86 = mU * (t62 * t84 + t63 * t85);
    let t87 = cos_lean * cos_pitch;
    let t88 = -cos_lean * sin_pitch;
    let t89 = IBzz * t87 + IBxz * t88;
    let t90 = IRxx * t87;
    let t91 = IUxx * t88;
    let t92 = -sin_lean * sin_rider_lean + cos_lean * cos_pitch * cos_rider_lean;
    let t93 = IUxz * t92;
    let t94 = t91 + t93;
    let t95 = IBxx * t88 + IBxz * t87;
    let t96 = IRxx * t88;
    let t97 = rR + zB;
    let t98 = sin_pitch * t97 + cos_pitch * xB;
    let t99 = mB * t15 * t98;
    let t100 = t25 + rR;
    let t101 = sin_lam * cos_steer * t66 + sin_lam * t22;
    let t102 = cos_lam
        * (sin_pitch * t101 + cos_pitch * (-sin_lam * cos_steer * zH + sin_lam * zH)
            + cos_lam * (sin_pitch * t19 + cos_pitch * t24));
    let t103 = sin_pitch * t100 + cos_pitch * xH + t102;
    let t104 = mH * t29 * t103;
    let t105 = -cos_steer * rF;
    let t106 = t105 + rR;
    let t107 = sin_lam * cos_steer * c - sin_lam * c;
    let t108 = t33 - rF;
    let t109 = cos_lam
        * (sin_pitch * t107 + cos_pitch * (sin_lam * cos_steer * rF - sin_lam * rF)
            + cos_lam * (sin_pitch * t108 + cos_pitch * t37));
    let t110 = sin_pitch * t106 + cos_pitch * w + t109;
    let t111 = mF * t41 * t110;
    let t112 = rR + cos_rider_lean * t82 + zP;
    let t113 = cos_pitch * xU;
    let t114 = sin_pitch * t112 + t113;
    let t115 = t62 * t114 * mU;
    let t116 = -sin_pitch;
    let t117 = sin_lean * cos_lam * sin_steer
        + cos_lean * (t116 + cos_lam * (t51 + cos_pitch * sin_lam * t38));
    let t118 = IFxx * t117;
    let t119 = sin_lean * cos_steer;
    let t120 = sin_pitch * cos_lam + t52;
    let t121 = t119 + cos_lean * sin_steer * t120;
    let t122 = IFyy * t121;
    let t123 = -sin_lean * sin_lam * sin_steer
        + cos_lean
            * (cos_pitch * cos_steer
                + cos_lam * (cos_pitch * cos_lam * t38 + sin_lam * (t116 + t50)));
    let t124 = IFxx * t123;
    let t125 = IHxx * t117 + IHxz * t123;
    let t126 = IHyy * t121;
    let t127 = IHzz * t123 + IHxz * t117;
    let t128 = sin_lean * cos_rider_lean + cos_lean * cos_pitch * sin_rider_lean;
    let t129 = IUyy * t128;
    let t130 = IUzz * t92 + IUxz * t88;
    let t131 = -sin_rider_lean;
    let t132 = IUxz * t131;
    let t133 = sin_lean * t98;
    let t134 = cos_lean * (sin_pitch * t12 - cos_pitch * xB);
    let t135 = mB * (t15 * t133 + t16 * t134);
    let t136 = sin_lean * t103;
    let t137 = sin_lam * cos_steer * zH - sin_lam * zH;
    let t138 = cos_steer * t66 + t20 + t21 + xH;
    let t139 = cos_lean
        * (sin_pitch * t18 - cos_pitch * xH
            + cos_lam
                * (sin_pitch * (sin_lam * cos_steer * t22 + sin_lam * t66)
                    + cos_pitch * t137
                    + cos_lam * (sin_pitch * t26 + cos_pitch * t138)));
    let t140 = mH * (t29 * t136 + t32 * t139);
    let t141 = sin_lean * t110;
    let t142 = -sin_lam * cos_steer * rF + sin_lam * rF;
    let t143 = cos_steer * c + t21;
    let t144 = cos_lean
        * (sin_pitch * t34 - cos_pitch * w
            + cos_lam
                * (sin_pitch * (-sin_lam * cos_steer * c + sin_lam * c)
                    + cos_pitch * t142
                    + cos_lam * (sin_pitch * (t105 + rF) + cos_pitch * t143)));
    let t145 = mF * (t41 * t141 + t44 * t144);
    let t146 = cos_lam * sin_steer;
    let t147 = IFxx * t146;
    let t148 = cos_steer * IFyy;
    let t149 = -sin_lam * sin_steer;
    let t150 = IFxx * t149;
    let t151 = IHxx * t146 + IHxz * t149;
    let t152 = cos_steer * IHyy;
    let t153 = IHzz * t149 + IHxz * t146;
    let t154 = sin_lean * t114;
    let t155 = cos_lean
        * (sin_pitch * (t11 + cos_rider_lean * t83 + t81) - cos_pitch * xU);
    let t156 = mU * (t62 * t154 + t63 * t155);
    let t157 = cos_rider_lean * IUyy;
    let t158 = IUzz * t131;
    let t159 = sin_steer
        * (-sin_pitch * zH
            + cos_lam
                * (sin_pitch * sin_lam * t22 + cos_pitch * sin_lam * zH
                    + cos_lam * (sin_pitch * zH + cos_pitch * t66)));
    let t160 = sin_steer
        * (sin_pitch * rF
            + cos_lam
                * (-sin_pitch * sin_lam * c - cos_pitch * sin_lam * rF
                    + cos_lam * (-sin_pitch * rF + cos_pitch * c)));
    let t161 = mH * t159 * t11 + mF * t11 * t160;
    let t162 = -sin_pitch * xH;
    let t163 = cos_pitch * t100;
    let t164 = cos_lam * (sin_pitch * t138 + cos_pitch * t19);
    let t165 = cos_lam * (sin_pitch * sin_lam * t26 + cos_pitch * sin_lam * t138 + t164);
    let t166 = sin_lean * (t162 + t163 + t165 + t11)
        + cos_lean * sin_lam * sin_steer * zH
        + cos_lam
            * (cos_lean * sin_steer * w + cos_lean * sin_steer * c
                - cos_lean * sin_steer * xH);
    let t167 = mH * (t159 * t166 + t68 * t103);
    let t168 = -sin_pitch * w;
    let t169 = cos_pitch * t106;
    let t170 = sin_pitch * sin_lam * rF * t38;
    let t171 = sin_pitch * t143;
    let t172 = cos_pitch * rF * t35;
    let t173 = sin_lean
        * (t168 + t169
            + cos_lam * (t170 + cos_pitch * sin_lam * t143 + cos_lam * (t171 + t172))
            + t11) - cos_lean * sin_lam * sin_steer * rF
        + cos_lean * cos_lam * sin_steer * c;
    let t174 = mF * (t73 * t110 + t173 * t160);
    let t175 = t162 + t163 + cos_lam * (sin_pitch * t137 + cos_pitch * t101 + t164)
        + t11;
    let t176 = mH * (t159 * t175 + t68 * t136 + t70 * t139);
    let t177 = t168 + t169
        + cos_lam
            * (sin_pitch * t142 + cos_pitch * t107 + cos_lam * (t171 + cos_pitch * t108))
        + t11;
    let t178 = mF * (t160 * t177 + t73 * t141 + t75 * t144);
    let t179 = sin_pitch * sin_rider_lean * t83;
    let t180 = t179 * t11 * mU;
    let t181 = -sin_pitch * xU;
    let t182 = sin_lean
        * (t181
            + cos_pitch
                * (rR + cos_rider_lean * zU + zP * (S::constant(1.0) - cos_rider_lean))
            + t11) + cos_lean * sin_rider_lean * zU - cos_lean * sin_rider_lean * zP;
    let t183 = mU * (t179 * t182 + t114 * t84);
    let t184 = t181 + cos_pitch * t112 + t11;
    let t185 = mU * (t179 * t184 + t84 * t154 + t85 * t155);
    let t186 = -sin_lean * rR;
    let t187 = mR * t11 * t186;
    let t188 = -sin_pitch * xB;
    let t189 = cos_pitch * t97;
    let t190 = t188 + t189 + t11;
    let t191 = sin_lean * t190;
    let t192 = mB * t11 * t191;
    let t193 = mH * t11 * t166;
    let t194 = mF * t11 * t173;
    let t195 = t11 * t182 * mU;
    let t196 = sin_lean * IRyy;
    let t197 = mR * t11 * t11 + IRyy + mB * t11 * t190 + mH * t11 * t175
        + mF * t11 * t177 + t11 * mU * t184;
    let t198 = sin_lean * IByy;
    let t199 = mR * t186 * t11;
    let t200 = mB * (t191 * t190 + t98 * t133);
    let t201 = mH * (t166 * t175 + t103 * t136);
    let t202 = mF * (t110 * t141 + t173 * t177);
    let t203 = mU * (t182 * t184 + t114 * t154);
    let t204 = -sin_lean * yaw_rate;
    let t205 = -cos_lean * sin_pitch * yaw_rate * pitch_rate
        + cos_pitch * lean_rate * (t204 + pitch_rate);
    let t206 = sin_lean * yaw_rate;
    let t207 = -pitch_rate;
    let t208 = -cos_lean * cos_pitch * yaw_rate * pitch_rate
        + sin_pitch * lean_rate * (t206 + t207);
    let t209 = -cos_lean * sin_pitch * yaw_rate;
    let t210 = cos_pitch * lean_rate;
    let t211 = t209 + t210;
    let t212 = t206 + pitch_rate;
    let t213 = IByy * t212;
    let t214 = cos_lean * cos_pitch * yaw_rate;
    let t215 = sin_pitch * lean_rate;
    let t216 = t214 + t215;
    let t217 = IBxx * t211 + IBxz * t216;
    let t218 = IBzz * t205 + IBxz * t208 + t211 * t213 - t212 * t217;
    let t219 = IRyy * (t206 + rear_wheel_rate + pitch_rate);
    let t220 = IRxx * t211;
    let t221 = IRxx * t205 + t211 * t219 - t212 * t220;
    let t222 = -cos_lean * sin_pitch * pitch_rate;
    let t223 = -sin_lean * cos_pitch * lean_rate - sin_lean * rider_lean_rate + t222;
    let t224 = -pitch_rate * rider_lean_rate;
    let t225 = cos_pitch * lean_rate * pitch_rate + t224;
    let t226 = -sin_pitch * lean_rate * sin_rider_lean * rider_lean_rate
        + yaw_rate
            * (-cos_lean * cos_pitch * sin_rider_lean * rider_lean_rate
                - cos_lean * lean_rate * sin_rider_lean + cos_rider_lean * t223)
        + cos_rider_lean * t225;
    let t227 = sin_pitch * lean_rate * sin_rider_lean + yaw_rate * t128
        + pitch_rate * cos_rider_lean;
    let t228 = t209 + t210 + rider_lean_rate;
    let t229 = sin_pitch * lean_rate * cos_rider_lean + yaw_rate * t92
        - pitch_rate * sin_rider_lean;
    let t230 = t228 * IUxz + t229 * IUzz;
    let t231 = t227 * IUyy;
    let t232 = t208 * IUxx + t226 * IUxz + t227 * t230 - t229 * t231;
    let t233 = -t232;
    let t234 = IBzz * t216 + IBxz * t211;
    let t235 = IBxx * t208 + IBxz * t205 + t212 * t234 - t216 * t213;
    let t236 = IRxx * t216;
    let t237 = IRxx * t208 + t212 * t236 - t216 * t219;
    let t238 = sin_lean * (t60 + cos_pitch * (t11 + t81));
    let t239 = rR + zP;
    let t240 = sin_pitch * t239 + t113;
    let t241 = cos_lean * pitch_rate;
    let t242 = lean_rate * t238 - t240 * t241;
    let t243 = lean_rate * lean_rate;
    let t244 = t204 - rear_wheel_rate + t207;
    let t245 = rR * (-sin_lean * t243 + yaw_rate * t244);
    let t246 = cos_lean * lean_rate * pitch_rate;
    let t247 = cos_lean * (t181 + cos_pitch * t239);
    let t248 = -cos_lean * yaw_rate * pitch_rate;
    let t249 = sin_lean * pitch_rate;
    let t250 = t249 + yaw_rate;
    let t251 = -t238 * t250 + t247 * t241;
    let t252 = sin_pitch * cos_rider_lean * t82;
    let t253 = lean_rate * pitch_rate;
    let t254 = sin_lean * sin_pitch * lean_rate * rider_lean_rate
        + cos_lean * (-cos_pitch * pitch_rate * rider_lean_rate + t253);
    let t255 = sin_lean * sin_rider_lean * t83
        + cos_lean * cos_pitch * cos_rider_lean * t82;
    let t256 = t248 + sin_pitch * (-sin_lean * yaw_rate * rider_lean_rate + t224);
    let t257 = t249 - cos_lean * sin_pitch * rider_lean_rate + yaw_rate;
    let t258 = sin_lean * cos_pitch * cos_rider_lean * t83
        + cos_lean * sin_rider_lean * t83;
    let t259 = sin_lean * sin_pitch * rider_lean_rate + t241;
    let t260 = -t258 * t257 + t255 * t259;
    let t261 = cos_pitch * rider_lean_rate + lean_rate;
    let t262 = -t252 * t259 + t258 * t261;
    let t263 = -(-lean_rate * t242 + t245 + t240 * t246 - t247 * t248 + t250 * t251
        + t252 * t254 - t255 * t256 + t257 * t260 - t262 * t261) * mU;
    let t264 = -lean_rate * t247 + t240 * t250;
    let t265 = cos_lean * rR * t243;
    let t266 = -sin_lean * pitch_rate;
    let t267 = lean_rate * (t266 + yaw_rate);
    let t268 = lean_rate * (t266 + cos_lean * sin_pitch * rider_lean_rate + yaw_rate)
        + rider_lean_rate * (sin_lean * cos_pitch * pitch_rate + cos_pitch * yaw_rate);
    let t269 = t252 * t257 - t255 * t261;
    let t270 = mU
        * (g
            - (lean_rate * t264 + t265 - t240 * t267 + t238 * t248 - t241 * t251
                - t252 * t268 + t258 * t256 - t259 * t260 + t269 * t261));
    let t271 = t228 * IUxx + t229 * IUxz;
    let t272 = (sin_pitch * lean_rate * cos_rider_lean * rider_lean_rate
        + yaw_rate
            * (cos_lean * cos_pitch * cos_rider_lean * rider_lean_rate
                + cos_lean * lean_rate * cos_rider_lean + sin_rider_lean * t223)
        + sin_rider_lean * t225) * IUyy - t228 * t230 + t229 * t271;
    let t273 = t208 * IUxz + t226 * IUzz + t228 * t231 - t227 * t271;
    let t274 = sin_lean * (t10 + t13);
    let t275 = lean_rate * t274 - t98 * t241;
    let t276 = cos_lean * (t188 + t189);
    let t277 = -t274 * t250 + t276 * t241;
    let t278 = -mB * (-lean_rate * t275 + t245 + t98 * t246 - t276 * t248 + t250 * t277);
    let t279 = -lean_rate * t276 + t98 * t250;
    let t280 = mB
        * (g - (lean_rate * t279 + t265 - t98 * t267 + t274 * t248 - t241 * t277));
    let t281 = w + c;
    let t282 = sin_lean * (sin_pitch * t281 - cos_pitch * rR);
    let t283 = sin_pitch * rR + cos_pitch * t281;
    let t284 = lean_rate * t282 - t283 * t241;
    let t285 = cos_lean * (sin_pitch * (t20 + t21) + cos_pitch * rR);
    let t286 = -t282 * t250 + t285 * t241;
    let t287 = -lean_rate * t284 + t245 + t283 * t246 - t285 * t248 + t250 * t286;
    let t288 = sin_pitch * cos_steer * zH + cos_pitch * t22 + t102;
    let t289 = -sin_pitch * cos_lam - cos_pitch * sin_lam;
    let t290 = t246
        + steer_rate * (sin_lean * lean_rate * t46 + cos_lean * pitch_rate * t289);
    let t291 = -sin_lean * sin_lam * sin_steer * zH
        + cos_lean * (t67 + cos_pitch * cos_steer * zH + t165)
        + cos_lam
            * (-sin_lean * sin_steer * w - sin_lean * sin_steer * c
                + sin_lean * sin_steer * xH);
    let t292 = -sin_pitch * sin_lam + cos_pitch * cos_lam;
    let t293 = t248 + steer_rate * (sin_lean * yaw_rate * t292 + pitch_rate * t292);
    let t294 = lean_rate + steer_rate * t120;
    let t295 = sin_lean * steer_rate * t46 + t241;
    let t296 = sin_lean * (t69 - cos_pitch * cos_steer * zH + t27) + t30 + t31;
    let t297 = -t288 * t295 + t296 * t294;
    let t298 = t249 + cos_lean * steer_rate * t292 + yaw_rate;
    let t299 = -t296 * t298 + t291 * t295;
    let t300 = -mH * (t287 + t288 * t290 - t291 * t293 - t294 * t297 + t298 * t299);
    let t301 = -lean_rate * t285 + t283 * t250;
    let t302 = lean_rate * t301 + t265 - t283 * t267 + t282 * t248 - t241 * t286;
    let t303 = sin_pitch * cos_lam * pitch_rate + cos_pitch * sin_lam * pitch_rate;
    let t304 = sin_lean * t303;
    let t305 = t267
        + steer_rate
            * (t304 + sin_pitch * cos_lam * yaw_rate + cos_pitch * sin_lam * yaw_rate
                + lean_rate
                    * (cos_lean * sin_pitch * sin_lam - cos_lean * cos_pitch * cos_lam));
    let t306 = t288 * t298 - t291 * t294;
    let t307 = mH * (g - (t302 - t288 * t305 + t296 * t293 + t294 * t306 - t295 * t299));
    let t308 = -sin_lean + t119;
    let t309 = -sin_pitch * lean_rate * pitch_rate
        + cos_lam
            * (cos_lam
                * (lean_rate
                    * (sin_pitch * pitch_rate * t38 - cos_pitch * sin_steer * steer_rate)
                    + yaw_rate
                        * (cos_lean * sin_pitch * sin_steer * steer_rate
                            + cos_lean * cos_pitch * pitch_rate * t38
                            + sin_pitch * lean_rate * t308))
                + cos_steer * steer_rate * pitch_rate
                + lean_rate
                    * (sin_pitch * sin_lam * sin_steer * steer_rate
                        + cos_pitch * sin_lam * pitch_rate * t38)
                + yaw_rate
                    * (sin_lean * cos_steer * steer_rate
                        + cos_lean * sin_pitch * sin_lam * pitch_rate * t35
                        + cos_lean * cos_pitch * sin_lam * sin_steer * steer_rate
                        + lean_rate
                            * (cos_lean * sin_steer + cos_pitch * sin_lam * t308)))
        + yaw_rate
            * (sin_lean * sin_pitch * lean_rate - cos_lean * cos_pitch * pitch_rate);
    let t310 = -sin_lam * cos_steer * steer_rate * pitch_rate
        + cos_lam
            * (cos_lam
                * (lean_rate
                    * (sin_pitch * sin_steer * steer_rate
                        + cos_pitch * (-cos_steer * pitch_rate + pitch_rate))
                    + yaw_rate
                        * (cos_lean * sin_pitch * cos_steer * pitch_rate + t222
                            + cos_lean * cos_pitch * sin_steer * steer_rate
                            + cos_pitch * lean_rate * t308))
                + lean_rate
                    * (cos_pitch * sin_lam * sin_steer * steer_rate
                        + sin_lam
                            * (sin_pitch * cos_steer * pitch_rate
                                - sin_pitch * pitch_rate))
                + yaw_rate
                    * (-cos_lean * sin_pitch * sin_lam * sin_steer * steer_rate
                        + cos_pitch * sin_lam
                            * (cos_lean * cos_steer * pitch_rate - cos_lean * pitch_rate)
                        + sin_lam * lean_rate
                            * (sin_lean * sin_pitch - sin_lean * sin_pitch * cos_steer)))
        + lean_rate
            * (-sin_pitch * sin_steer * steer_rate + cos_pitch * cos_steer * pitch_rate)
        + yaw_rate
            * (-sin_lean * sin_lam * cos_steer * steer_rate
                - cos_lean * sin_pitch * cos_steer * pitch_rate
                - cos_lean * cos_pitch * sin_steer * steer_rate
                + lean_rate
                    * (-sin_lean * cos_pitch * cos_steer
                        - cos_lean * sin_lam * sin_steer));
    let t311 = sin_lean * cos_steer * yaw_rate;
    let t312 = sin_steer
        * (cos_lean * yaw_rate * t120 + sin_pitch * sin_lam * lean_rate
            - cos_pitch * cos_lam * lean_rate);
    let t313 = cos_steer * pitch_rate;
    let t314 = t311 + t312 + t313;
    let t315 = sin_lam * (-sin_lean * sin_steer * yaw_rate - sin_steer * pitch_rate)
        + cos_lam
            * (sin_lam
                * (t209 + t210
                    + cos_steer
                        * (cos_lean * sin_pitch * yaw_rate - cos_pitch * lean_rate))
                + cos_lam
                    * (t214 + t215
                        + cos_steer
                            * (-cos_lean * cos_pitch * yaw_rate - sin_pitch * lean_rate))
                + steer_rate) + cos_steer * t216;
    let t316 = sin_lam * steer_rate;
    let t317 = t209 + t210 + t316
        + cos_lam
            * (sin_pitch * sin_lam * lean_rate * t38
                + cos_lam
                    * (cos_lean * sin_pitch * yaw_rate * t38
                        + cos_pitch * lean_rate * t35) + sin_steer * pitch_rate
                + yaw_rate
                    * (sin_lean * sin_steer + cos_lean * cos_pitch * sin_lam * t38));
    let t318 = IHzz * t315 + IHxz * t317;
    let t319 = IHyy * t314;
    let t320 = IHxx * t309 + IHxz * t310 + t314 * t318 - t315 * t319;
    let t321 = -sin_pitch * sin_lam * pitch_rate;
    let t322 = cos_pitch * cos_lam * pitch_rate;
    let t323 = sin_pitch * sin_lam * cos_steer - cos_pitch * cos_lam * cos_steer;
    let t324 = sin_pitch * cos_lam * cos_steer + cos_pitch * sin_lam * cos_steer;
    let t325 = sin_steer
        * (lean_rate * t303 - steer_rate * pitch_rate
            + yaw_rate
                * (-sin_lean * steer_rate + cos_lean * (t321 + t322)
                    + lean_rate
                        * (-sin_lean * sin_pitch * cos_lam
                            - sin_lean * cos_pitch * sin_lam)))
        + lean_rate * steer_rate * t323
        + yaw_rate * (cos_lean * cos_steer * lean_rate + cos_lean * steer_rate * t324);
    let t326 = IHxx * t317 + IHxz * t315;
    let t327 = IHyy * t325 - t317 * t318 + t315 * t326;
    let t328 = IHzz * t310 + IHxz * t309 + t317 * t319 - t314 * t326;
    let t329 = -sin_pitch * cos_steer * rF - cos_pitch * c + t109;
    let t330 = sin_lean * sin_lam * sin_steer * rF - sin_lean * cos_lam * sin_steer * c
        + cos_lean
            * (t72 - cos_pitch * cos_steer * rF
                + cos_lam
                    * (t170 + cos_pitch * sin_lam * c * t35
                        + cos_lam * (sin_pitch * c * t35 + t172)));
    let t331 = sin_lean
        * (t74 + cos_pitch * cos_steer * rF
            + cos_lam
                * (t36 + cos_pitch * sin_lam * c * t38
                    + cos_lam * (sin_pitch * c * t38 + t39))) + t42 + t43;
    let t332 = -t329 * t295 + t331 * t294;
    let t333 = -t331 * t298 + t330 * t295;
    let t334 = t287 + t329 * t290 - t330 * t293 - t294 * t332 + t298 * t333;
    let t335 = -mF * t334;
    let t336 = t329 * t298 - t330 * t294;
    let t337 = t302 - t329 * t305 + t331 * t293 + t294 * t336 - t295 * t333;
    let t338 = mF * (g - t337);
    let t339 = IFxx * t315;
    let t340 = IFyy * (t311 + t312 + t313 + front_wheel_rate);
    let t341 = IFxx * t309 + t314 * t339 - t315 * t340;
    let t342 = IFxx * t317;
    let t343 = IFyy * t325 - t317 * t339 + t315 * t342;
    let t344 = IFxx * t310 + t317 * t340 - t314 * t342;
    let t345 = -S::constant(2.0) * cos_lean * rR * lean_rate * yaw_rate;
    let t346 = t345 - t282 * t246 + t285 * t267 + t241 * t284 - t250 * t301;
    let t347 = -mH * (t346 - t296 * t290 + t291 * t305 + t295 * t297 - t298 * t306);
    let t348 = t346 - t331 * t290 + t330 * t305 + t295 * t332 - t298 * t336;
    let t349 = -mF * t348;
    let t350 = -(t345 - t238 * t246 + t247 * t267 + t241 * t242 - t250 * t264
        - t258 * t254 + t255 * t268 + t259 * t262 - t257 * t269) * mU;
    let t351 = -mB * (t345 - t274 * t246 + t276 * t267 + t241 * t275 - t250 * t279);
    let t352 = -mR * t345;
    let t353 = cos_lean * lean_rate * yaw_rate;
    let t354 = -(IRyy * t353 - t211 * t236 + t216 * t220);
    let t355 = -(IByy * t353 - t211 * t234 + t216 * t217);
    let t356 = -t343;
    let t357 = cos_lam * cos_lam;
    let t358 = cos_pitch
        * (-S::constant(2.0) * sin_pitch * sin_lam * cos_lam
            + cos_pitch * (-S::constant(1.0) + S::constant(2.0) * t357));
    let t359 = -t357;
    let t360 = cos_steer * cos_steer;
    let t361 = cos_pitch
        * (S::constant(2.0) * sin_pitch * sin_lam * cos_lam
            + cos_pitch * (S::constant(1.0) - S::constant(2.0) * t357));
    let t362 = S::constant(1.0)
        + cos_lean
            * (cos_lean * (t358 + t359 + t360 * (S::constant(1.0) + t361 + t357))
                + cos_steer
                    * (-S::constant(2.0) * sin_lean * sin_pitch * cos_lam * sin_steer
                        - S::constant(2.0) * sin_lean * cos_pitch * sin_lam * sin_steer))
        - t360;
    let t363 = S::constant(1.0) / t362.sqrt();
    let t364 = sin_pitch * cos_lam * sin_steer + cos_pitch * sin_lam * sin_steer;
    let t365 = sin_lean * cos_steer * front_wheel_rate + t249
        + cos_lean
            * (-sin_pitch * sin_lam * steer_rate + cos_pitch * cos_lam * steer_rate
                + front_wheel_rate * t364) + yaw_rate;
    let t366 = sin_lean * sin_steer * t289 + cos_lean * cos_steer;
    let t367 = -cos_lean * pitch_rate * t47 + lean_rate * t366
        + steer_rate * (sin_lean * t47 * t292 + t366 * t120);
    let t368 = t365 * t366 * t367;
    let t369 = -sin_pitch * cos_lam * sin_steer - cos_pitch * sin_lam * sin_steer;
    let t370 = sin_lean
        * (sin_pitch * sin_lam * steer_rate - cos_pitch * cos_lam * steer_rate
            + front_wheel_rate * t369) + cos_lean * cos_steer * front_wheel_rate + t241;
    let t371 = -lean_rate * t121 + steer_rate * (cos_lean * t47 * t292 + t121 * t289)
        + t47 * t250;
    let t372 = t363 * t363;
    let t373 = rF * t363
        * (cos_lean
            * (sin_lean * (t361 + t357 + t360 * (-S::constant(1.0) + t358 + t359))
                + cos_lean * cos_steer
                    * (-S::constant(2.0) * sin_pitch * cos_lam * sin_steer
                        - S::constant(2.0) * cos_pitch * sin_lam * sin_steer))
            + cos_steer * t364);
    let t374 = sin_lean * lean_rate * steer_rate * t46
        + cos_lean
            * (t253
                + steer_rate
                    * (-sin_pitch * cos_lam * pitch_rate
                        - cos_pitch * sin_lam * pitch_rate)
                + front_wheel_rate
                    * (-sin_pitch * sin_lam * sin_steer * pitch_rate
                        + cos_pitch * cos_lam * sin_steer * pitch_rate
                        + cos_steer * lean_rate + steer_rate * t324))
        + front_wheel_rate
            * (-sin_lean * sin_steer * steer_rate + sin_lean * lean_rate * t369);
    let t375 = rF * t363 * t362;
    let t376 = -sin_lean * lean_rate * pitch_rate + lean_rate * yaw_rate
        + steer_rate
            * (t304 + sin_pitch * (cos_lean * sin_lam * lean_rate + cos_lam * yaw_rate)
                + cos_pitch * (-cos_lean * cos_lam * lean_rate + sin_lam * yaw_rate))
        + front_wheel_rate
            * (sin_lean
                * (sin_pitch * sin_lam * sin_steer * pitch_rate
                    - cos_pitch * cos_lam * sin_steer * pitch_rate
                    - cos_steer * lean_rate)
                + sin_pitch
                    * (-cos_lean * cos_lam * sin_steer * lean_rate
                        + sin_lam * sin_steer * yaw_rate)
                + cos_pitch
                    * (-cos_lean * sin_lam * sin_steer * lean_rate
                        - cos_lam * sin_steer * yaw_rate)
                + steer_rate
                    * (sin_lean * (-sin_pitch * cos_lam * cos_steer + t53)
                        - cos_lean * sin_steer));
    let t377 = -t365 * t47 * t367;
    let t378 = sin_pitch
        * (sin_lam * sin_steer * front_wheel_rate + cos_lam * steer_rate)
        + cos_pitch * (t316 - cos_lam * sin_steer * front_wheel_rate) + lean_rate;
    let t379 = cos_lean * pitch_rate * t121
        + steer_rate * (sin_lean * t121 * t46 + cos_lean * t366 * t46)
        + t366 * (t266 - yaw_rate);
    let t380 = rF * t363
        * (-sin_lean * sin_pitch * sin_lam * sin_steer * cos_steer
            + sin_lean * cos_pitch * cos_lam * sin_steer * cos_steer
            + cos_lean
                * (cos_pitch
                    * (t116 + sin_pitch * t360
                        + cos_pitch * cos_lam
                            * (S::constant(2.0) * sin_lam
                                - S::constant(2.0) * sin_lam * t360)
                        + t357
                            * (S::constant(2.0) * sin_pitch
                                - S::constant(2.0) * sin_pitch * t360))
                    + cos_lam * (-sin_lam + sin_lam * t360)));
    let t381 = t248
        + steer_rate
            * (t321 + t322
                + yaw_rate
                    * (-sin_lean * sin_pitch * sin_lam + sin_lean * cos_pitch * cos_lam))
        + front_wheel_rate
            * (sin_pitch * cos_lam * sin_steer * pitch_rate
                + cos_pitch * sin_lam * sin_steer * pitch_rate + steer_rate * t323
                + yaw_rate
                    * (sin_lean * sin_pitch * cos_lam * sin_steer
                        + sin_lean * cos_pitch * sin_lam * sin_steer
                        - cos_lean * cos_steer));
    let t382 = -t378 * t366 + t370 * t47;
    let t383 = S::constant(1.0) / cos_lean;
    let t384 = -sin_lean * lean_rate;
    let t385 = cos_lean * lean_rate;
    let t386 = t383 * t383;
    let t387 = cos_lean * cos_lean;
    let t388 = -cos_lean * yaw_rate;
    Dynamics {
        mass_matrix: [
            [
                sin_pitch * (t0 + t1) + cos_pitch * (t5 + t6 + t7)
                    + mR * (t8 * t8 + t9 * t9) + mB * (t15 * t15 + t16 * t16)
                    + mH * (t29 * t29 + t32 * t32) + mF * (t41 * t41 + t44 * t44)
                    + t45 * t3 + t47 * t48 + t49 * t55 + t47 * t56 + t54 * t57
                    + t58 * t49 + t59 * t54 + mU * (t62 * t62 + t63 * t63) + t64 * t65,
                t71 + t76 + t49 * t77 + t54 * t78 + t49 * t79 + t54 * t80,
                t2 + t86 + t4,
                S::constant(0.0),
                sin_pitch * (t89 + t90) + cos_pitch * (t94 + t95 + t96) + t99 + t104
                    + t111 + t115 + t49 * t118 + t47 * t122 + t54 * t124 + t49 * t125
                    + t47 * t126 + t54 * t127 + t64 * t129 + t3 * t130,
                cos_pitch * t132 + t135 + t140 + t145 + t49 * t147 + t47 * t148
                    + t54 * t150 + t49 * t151 + t47 * t152 + t54 * t153 + t156
                    + t64 * t157 + t3 * t158,
                t48,
            ],
            [
                sin_lam * (t55 + t58) + cos_lam * (t57 + t59) + t71 + t76,
                sin_lam * (t77 + t79) + cos_lam * (t78 + t80)
                    + mH * (t159 * t159 + t68 * t68 + t70 * t70)
                    + mF * (t160 * t160 + t73 * t73 + t75 * t75),
                S::constant(0.0),
                t161,
                sin_lam * (t118 + t125) + cos_lam * (t124 + t127) + t167 + t174,
                sin_lam * (t151 + t147) + cos_lam * (t153 + t150) + t176 + t178,
                S::constant(0.0),
            ],
            [
                t5 + t86,
                S::constant(0.0),
                mU * (t179 * t179 + t84 * t84 + t85 * t85) + IUxx,
                t180,
                t94 + t183,
                t132 + t185,
                S::constant(0.0),
            ],
            [
                S::constant(0.0),
                t161,
                t180,
                mR * (t11 * t11) + IRyy + mB * (t11 * t11) + mH * (t11 * t11)
                    + mF * (t11 * t11) + (t11 * t11) * mU,
                t187 + t192 + t193 + t194 + t195 + t196,
                t197,
                S::constant(0.0),
            ],
            [
                t99 + t104 + t111 + t115 + t5 * t88 + t45 * t92 + t6 * t88 + t0 * t87
                    + t48 * t121 + t55 * t117 + t56 * t121 + t57 * t123 + t7 * t88
                    + t1 * t87 + t58 * t117 + t59 * t123 + t65 * t128,
                t167 + t174 + t77 * t117 + t78 * t123 + t79 * t117 + t80 * t123,
                t183 + t91 + t93,
                t196 + t187 + t192 + t193 + t194 + t195,
                sin_lean * (t198 + t196) + mR * (t186 * t186)
                    + mB * (t191 * t191 + t98 * t98) + mH * (t166 * t166 + t103 * t103)
                    + mF * (t110 * t110 + t173 * t173) + t88 * t94 + t128 * t129
                    + t92 * t130 + t88 * t95 + t87 * t89 + t88 * t96 + t87 * t90
                    + t117 * t118 + t121 * t122 + t123 * t124 + t117 * t125 + t123 * t127
                    + t126 * t121 + mU * (t182 * t182 + t114 * t114),
                sin_lean * (IRyy + IByy) + t199 + t200 + t201 + t202 + t88 * t132
                    + t128 * t157 + t92 * t158 + t121 * t152 + t117 * t147 + t121 * t148
                    + t123 * t150 + t117 * t151 + t123 * t153 + t203,
                t122,
            ],
            [
                cos_steer * (t48 + t56) + t135 + t140 + t145 + t45 * t131 + t55 * t146
                    + t57 * t149 + t58 * t146 + t59 * t149 + cos_rider_lean * t65 + t156,
                t176 + t178 + t77 * t146 + t78 * t149 + t79 * t146 + t80 * t149,
                t185 + t132,
                t197,
                cos_steer * (t122 + t126) + t199 + t200 + t201 + t202 + t130 * t131
                    + t198 + t196 + t118 * t146 + t124 * t149 + t125 * t146 + t127 * t149
                    + cos_rider_lean * t129 + t203,
                cos_steer * (t152 + t148) + mR * (t11 * t11) + IRyy
                    + mB * (t190 * t190 + t133 * t133 + t134 * t134) + IByy
                    + mH * (t175 * t175 + t136 * t136 + t139 * t139)
                    + mF * (t177 * t177 + t141 * t141 + t144 * t144) + t131 * t158
                    + t146 * t151 + t149 * t153 + t146 * t147 + t149 * t150
                    + cos_rider_lean * t157
                    + mU * (t184 * t184 + t154 * t154 + t155 * t155),
                t148,
            ],
            [t48, S::constant(0.0), S::constant(0.0), S::constant(0.0), t122, t148, IFyy],
        ],
        forcing: [
            sin_pitch * (-t218 - t221) + cos_pitch * (t233 - t235 - t237) + lean_torque
                + t62 * t263 + t63 * t270 - t272 * t64 - t273 * t3 + t15 * t278
                + t16 * t280 + t29 * t300 + t32 * t307 - t49 * t320 - t47 * t327
                - t54 * t328 + t8 * (-mR * t245) + t9 * (mR * (g - t265)) + t41 * t335
                + t44 * t338 - t341 * t49 - t343 * t47 - t344 * t54,
            sin_lam * (-t320 - t341) + cos_lam * (-t328 - t344) + steer_torque
                + t159 * t347 + t68 * t300 + t70 * t307 + t349 * t160 + t335 * t73
                + t338 * t75,
            t179 * t350 + t263 * t84 + t270 * t85 + t233 - kP * rider_lean
                - cP * rider_lean_rate + hip_torque,
            t11 * t350 + t11 * t351 + t11 * t347 + t11 * t352 + t354 + t11 * t349,
            sin_lean * (t355 + t354) + t182 * t350 + t114 * t263 - t232 * t88
                - t272 * t128 - t273 * t92 + t191 * t351 + t98 * t278 - t88 * t235
                - t87 * t218 + t166 * t347 + t103 * t300 - t117 * t320 - t123 * t328
                - t327 * t121 + t186 * t352 - t237 * t88 - t221 * t87 + t173 * t349
                + t335 * t110 - t341 * t117 - t343 * t121 - t344 * t123,
            cos_steer * (-t327 + t356) + t350 * t184 + t263 * t154 + t270 * t155
                - t272 * cos_rider_lean - t273 * t131 + t351 * t190 + t278 * t133
                + t280 * t134 + t355 + t347 * t175 + t300 * t136 + t307 * t139
                - t320 * t146 - t328 * t149 + t352 * t11 + t354 + t349 * t177
                + t335 * t141 + t338 * t144 - t341 * t146 - t344 * t149,
            t356,
        ],
        constraint_bias: [
            rF * t363
                * (t368 + t121 * (-S::constant(2.0) * t370 * t367 + t365 * t371)
                    + t372 * t121 * (t370 * t367 + t121 * (-t370 * t121 * t367 + t368)))
                + t348 - t373 * t374 + t375 * t376,
            rF * t363
                * (t377 + t121 * (S::constant(2.0) * t378 * t367 - t365 * t379)
                    + t372 * t121 * (-t378 * t367 + t121 * (t378 * t121 * t367 + t377)))
                + t334 + t380 * t374 - t375 * t381,
            rF * t363
                * (t121 * (-t378 * t371 + t370 * t379) + t367 * t382
                    + t372 * (t121 * t121) * t367 * t382) + t337 - t380 * t376
                + t373 * t381,
        ],
        contact_velocity: [
            rR
                * (sin_yaw
                    * (-cos_lean * lean_rate
                        + t383
                            * (sin_lean * t384 + cos_lean * t385
                                + cos_lean * t386 * (t385 - t387 * t385)))
                    - cos_yaw * sin_lean * t388 * t383 + cos_yaw * t244),
            rR
                * (-sin_yaw * sin_lean * t388 * t383 + sin_yaw * t244
                    + cos_yaw
                        * (t385
                            + t383
                                * (-sin_lean * t384 - cos_lean * t385
                                    + cos_lean * t386 * (-t385 + t387 * t385)))),
            sin_lean * rR * (lean_rate + t385 * t383 * (-S::constant(2.0) + t387 * t386)),
        ],
    }
}
/// The velocity constraints and the unconstrained equations in one pass, sharing their
/// sines, cosines and intermediates: A(q), then the dependent speeds that
/// `dependent_speeds` gives for it (`None` ends the evaluation with `None`), then M, f,
/// b and the root contact velocity as [`dynamics`] gives them at all the speeds.
#[allow(non_snake_case, clippy::all)]
pub fn motion(
    p: &[f64; 36usize],
    q: &[f64; 7usize],
    independent_speeds: &[f64; 4usize],
    inputs: &[f64; 3usize],
    dependent_speeds: impl FnOnce(&[[f64; 7usize]; 3usize]) -> Option<[f64; 3usize]>,
) -> Option<Dynamics<7usize, 3usize>> {
    let [w, c, lam, g, rR, mR, IRxx, IRyy, xB, zB, mB, IBxx, IByy, IBzz, IBxz, xH, zH,
    mH, IHxx, IHyy, IHzz, IHxz, rF, mF, IFxx, IFyy, mU, xU, zU, IUxx, IUyy, IUzz, IUxz,
    zP, kP, cP] = *p;
    let [yaw, lean, pitch, steer, _, _, rider_lean] = *q;
    let [lean_rate, steer_rate, rider_lean_rate, rear_wheel_rate] = *independent_speeds;
    let [lean_torque, steer_torque, hip_torque] = *inputs;
    let (sin_lam, cos_lam) = lam.sin_cos();
    let (sin_lean, cos_lean) = lean.sin_cos();
    let (sin_pitch, cos_pitch) = pitch.sin_cos();
    let (sin_rider_lean, cos_rider_lean) = rider_lean.sin_cos();
    let (sin_steer, cos_steer) = steer.sin_cos();
    let (sin_yaw, cos_yaw) = yaw.sin_cos();
    let t0 = cos_lam * cos_lam;
    let t1 = cos_pitch
        * (-2.0 * sin_pitch * sin_lam * cos_lam + cos_pitch * (-1.0 + 2.0 * t0));
    let t2 = -t0;
    let t3 = cos_steer * cos_steer;
    let t4 = cos_pitch
        * (2.0 * sin_pitch * sin_lam * cos_lam + cos_pitch * (1.0 - 2.0 * t0));
    let t5 = 1.0
        + cos_lean
            * (cos_lean * (t1 + t2 + t3 * (1.0 + t4 + t0))
                + cos_steer
                    * (-2.0 * sin_lean * sin_pitch * cos_lam * sin_steer
                        - 2.0 * sin_lean * cos_pitch * sin_lam * sin_steer)) - t3;
    let t6 = 1.0 / t5.sqrt();
    let t7 = sin_pitch * cos_lam * sin_steer + cos_pitch * sin_lam * sin_steer;
    let t8 = rF * t6
        * (cos_lean
            * (sin_lean * (t4 + t0 + t3 * (-1.0 + t1 + t2))
                + cos_lean * cos_steer
                    * (-2.0 * sin_pitch * cos_lam * sin_steer
                        - 2.0 * cos_pitch * sin_lam * sin_steer)) + cos_steer * t7);
    let t9 = -sin_pitch * sin_lam + cos_pitch * cos_lam;
    let t10 = cos_lean * t9;
    let t11 = rF * t6 * t5;
    let t12 = sin_pitch * sin_lam - cos_pitch * cos_lam;
    let t13 = sin_lean * t12;
    let t14 = sin_steer
        * (sin_pitch * rF
            + cos_lam
                * (-sin_pitch * sin_lam * c - cos_pitch * sin_lam * rF
                    + cos_lam * (-sin_pitch * rF + cos_pitch * c)));
    let t15 = -rR;
    let t16 = -sin_pitch * w;
    let t17 = -cos_steer * rF;
    let t18 = t17 + rR;
    let t19 = cos_pitch * t18;
    let t20 = 1.0 - cos_steer;
    let t21 = sin_pitch * sin_lam * rF * t20;
    let t22 = -c;
    let t23 = cos_steer * c + t22;
    let t24 = sin_pitch * t23;
    let t25 = -1.0 + cos_steer;
    let t26 = cos_pitch * rF * t25;
    let t27 = sin_lean
        * (t16 + t19
            + cos_lam * (t21 + cos_pitch * sin_lam * t23 + cos_lam * (t24 + t26)) + t15)
        - cos_lean * sin_lam * sin_steer * rF + cos_lean * cos_lam * sin_steer * c;
    let t28 = -sin_lam * cos_steer * rF + sin_lam * rF;
    let t29 = sin_lam * cos_steer * c - sin_lam * c;
    let t30 = cos_steer * rF;
    let t31 = t30 - rF;
    let t32 = t16 + t19
        + cos_lam
            * (sin_pitch * t28 + cos_pitch * t29 + cos_lam * (t24 + cos_pitch * t31))
        + t15;
    let t33 = sin_lean * cos_steer;
    let t34 = cos_pitch * sin_lam;
    let t35 = sin_pitch * cos_lam + t34;
    let t36 = t33 + cos_lean * sin_steer * t35;
    let t37 = -sin_pitch * cos_lam - cos_pitch * sin_lam;
    let t38 = sin_lean * sin_steer * t37 + cos_lean * cos_steer;
    let t39 = t30 + t15;
    let t40 = sin_pitch * sin_lam * rF * t25;
    let t41 = -cos_steer * c + c;
    let t42 = cos_pitch * rF * t20;
    let t43 = sin_pitch * w + cos_pitch * t39
        + cos_lam * (t40 + cos_pitch * sin_lam * t41 + cos_lam * (sin_pitch * t41 + t42))
        + rR;
    let t44 = -sin_lean * sin_lam * sin_steer * rF + sin_lean * cos_lam * sin_steer * c
        + cos_lean * t43;
    let t45 = -sin_pitch;
    let t46 = rF * t6
        * (-sin_lean * sin_pitch * sin_lam * sin_steer * cos_steer
            + sin_lean * cos_pitch * cos_lam * sin_steer * cos_steer
            + cos_lean
                * (cos_pitch
                    * (t45 + sin_pitch * t3
                        + cos_pitch * cos_lam * (2.0 * sin_lam - 2.0 * sin_lam * t3)
                        + t0 * (2.0 * sin_pitch - 2.0 * sin_pitch * t3))
                    + cos_lam * (-sin_lam + sin_lam * t3)));
    let t47 = sin_pitch * c;
    let t48 = sin_lean
        * (-cos_pitch * sin_steer * rF
            + cos_lam
                * (cos_lam * sin_steer * (t47 + cos_pitch * rF)
                    + sin_steer * (-sin_pitch * sin_lam * rF + cos_pitch * sin_lam * c)))
        + cos_lean * sin_lam * cos_steer * rF - cos_lean * cos_lam * cos_steer * c;
    let t49 = cos_lam
        * (sin_pitch * t29 + cos_pitch * (sin_lam * cos_steer * rF - sin_lam * rF)
            + cos_lam * (sin_pitch * t31 + cos_pitch * t41));
    let t50 = sin_pitch * t18 + cos_pitch * w + t49;
    let t51 = sin_lean * t50;
    let t52 = sin_steer * t12;
    let t53 = cos_lean * sin_lam * sin_steer * rF;
    let t54 = -cos_lean * cos_lam * sin_steer * c;
    let t55 = sin_lean * t43 + t53 + t54;
    let t56 = -sin_pitch * c;
    let t57 = sin_lean * sin_lam * cos_steer * rF - sin_lean * cos_lam * cos_steer * c
        + cos_lean
            * (cos_pitch * sin_steer * rF
                + cos_lam
                    * (cos_lam * sin_steer * (t56 - cos_pitch * rF)
                        + sin_steer
                            * (sin_pitch * sin_lam * rF - cos_pitch * sin_lam * c)));
    let t58 = cos_lean
        * (sin_pitch * t39 - cos_pitch * w
            + cos_lam
                * (sin_pitch * (-sin_lam * cos_steer * c + sin_lam * c) + cos_pitch * t28
                    + cos_lam * (sin_pitch * (t17 + rF) + cos_pitch * t23)));
    let [yaw_rate, pitch_rate, front_wheel_rate] = dependent_speeds(
        &[
            [
                0.0,
                -t8 * t10 + t11 * t13 + t14,
                0.0,
                t15,
                -t8 + t27,
                -sin_lean * t8 + cos_lean * t11 + t32,
                -t8 * t36 + t11 * t38,
            ],
            [
                -t11 + t44,
                t46 * t10 - t11 * t35 + t48,
                0.0,
                0.0,
                t46 + t50,
                sin_lean * t46 + t51,
                t46 * t36 - t11 * t52,
            ],
            [
                t8 + t55,
                -t46 * t13 + t8 * t35 + t57,
                0.0,
                0.0,
                0.0,
                -cos_lean * t46 + t58,
                -t46 * t38 + t8 * t52,
            ],
        ],
    )?;
    let t59 = sin_pitch * IBzz + cos_pitch * IBxz;
    let t60 = sin_pitch * IRxx;
    let t61 = cos_pitch * IUxx;
    let t62 = sin_pitch * cos_rider_lean;
    let t63 = IUxz * t62;
    let t64 = t61 + t63;
    let t65 = sin_pitch * IBxz + cos_pitch * IBxx;
    let t66 = cos_pitch * IRxx;
    let t67 = cos_lean * rR;
    let t68 = sin_lean * rR;
    let t69 = sin_pitch * xB;
    let t70 = t15 - zB;
    let t71 = cos_pitch * t70;
    let t72 = t69 + t71 + rR;
    let t73 = cos_lean * t72;
    let t74 = sin_lean * t72;
    let t75 = -cos_steer * zH;
    let t76 = t75 + t15;
    let t77 = t75 + zH;
    let t78 = -w;
    let t79 = t78 + t22 + xH;
    let t80 = -xH;
    let t81 = cos_steer * t79 + w + c + t80;
    let t82 = cos_steer * zH;
    let t83 = t82 - zH;
    let t84 = cos_lam
        * (sin_pitch * sin_lam * t77 + cos_pitch * sin_lam * t81
            + cos_lam * (sin_pitch * t81 + cos_pitch * t83));
    let t85 = sin_pitch * xH + cos_pitch * t76 + t84 + rR;
    let t86 = sin_lean * sin_lam * sin_steer * zH + cos_lean * t85
        + cos_lam
            * (sin_lean * sin_steer * w + sin_lean * sin_steer * c
                - sin_lean * sin_steer * xH);
    let t87 = -cos_lean * sin_lam * sin_steer * zH;
    let t88 = cos_lam
        * (-cos_lean * sin_steer * w - cos_lean * sin_steer * c
            + cos_lean * sin_steer * xH);
    let t89 = sin_lean * t85 + t87 + t88;
    let t90 = cos_pitch * IUxz + IUzz * t62;
    let t91 = IFyy * t52;
    let t92 = cos_pitch
        + cos_lam * (sin_pitch * sin_lam * t20 + cos_pitch * cos_lam * t25);
    let t93 = sin_pitch * cos_steer;
    let t94 = sin_pitch * cos_lam * t20;
    let t95 = -cos_pitch * sin_lam * cos_steer;
    let t96 = t93 + cos_lam * (t94 + t34 + t95);
    let t97 = IHxx * t92 + IHxz * t96;
    let t98 = IHyy * t52;
    let t99 = IHzz * t96 + IHxz * t92;
    let t100 = IFxx * t92;
    let t101 = IFxx * t96;
    let t102 = sin_pitch * xU;
    let t103 = t102
        + cos_pitch * (t15 - cos_rider_lean * zU + zP * (-1.0 + cos_rider_lean)) + rR;
    let t104 = sin_lean * sin_rider_lean * zU - sin_lean * sin_rider_lean * zP
        + cos_lean * t103;
    let t105 = sin_lean * t103 - cos_lean * sin_rider_lean * zU
        + cos_lean * sin_rider_lean * zP;
    let t106 = sin_pitch * sin_rider_lean;
    let t107 = IUyy * t106;
    let t108 = w + c + t80;
    let t109 = sin_pitch * t108;
    let t110 = sin_lean * cos_pitch * sin_steer * zH
        - cos_lean * sin_lam * cos_steer * zH
        + cos_lam
            * (sin_lean * cos_lam * sin_steer * (t109 - cos_pitch * zH)
                + sin_lean * sin_steer
                    * (sin_pitch * sin_lam * zH + cos_pitch * sin_lam * t108)
                + cos_lean * cos_steer * t79);
    let t111 = sin_pitch * t79;
    let t112 = -sin_lean * sin_lam * cos_steer * zH
        - cos_lean * cos_pitch * sin_steer * zH
        + cos_lam
            * (sin_lean * cos_steer * t79
                + cos_lean * cos_lam * sin_steer * (t111 + cos_pitch * zH)
                + cos_lean * sin_steer
                    * (-sin_pitch * sin_lam * zH + cos_pitch * sin_lam * t79));
    let t113 = mH * (t86 * t110 + t89 * t112);
    let t114 = mF * (t44 * t48 + t55 * t57);
    let t115 = sin_lam * IFxx;
    let t116 = cos_lam * IFxx;
    let t117 = sin_lam * IHxx + cos_lam * IHxz;
    let t118 = sin_lam * IHxz + cos_lam * IHzz;
    let t119 = -zP;
    let t120 = zU + t119;
    let t121 = -zU + zP;
    let t122 = sin_lean * cos_pitch * sin_rider_lean * t120
        + cos_lean * cos_rider_lean * t121;
    let t123 = sin_lean * cos_rider_lean * t121
        + cos_lean * cos_pitch * sin_rider_lean * t121;
    let t124 = mU * (t104 * t122 + t105 * t123);
    let t125 = cos_lean * cos_pitch;
    let t126 = -cos_lean * sin_pitch;
    let t127 = IBzz * t125 + IBxz * t126;
    let t128 = IRxx * t125;
    let t129 = IUxx * t126;
    let t130 = -sin_lean * sin_rider_lean + cos_lean * cos_pitch * cos_rider_lean;
    let t131 = IUxz * t130;
    let t132 = t129 + t131;
    let t133 = IBxx * t126 + IBxz * t125;
    let t134 = IRxx * t126;
    let t135 = rR + zB;
    let t136 = sin_pitch * t135 + cos_pitch * xB;
    let t137 = mB * t73 * t136;
    let t138 = t82 + rR;
    let t139 = sin_lam * cos_steer * t108 + sin_lam * t79;
    let t140 = cos_lam
        * (sin_pitch * t139 + cos_pitch * (-sin_lam * cos_steer * zH + sin_lam * zH)
            + cos_lam * (sin_pitch * t77 + cos_pitch * t81));
    let t141 = sin_pitch * t138 + cos_pitch * xH + t140;
    let t142 = mH * t86 * t141;
    let t143 = mF * t44 * t50;
    let t144 = rR + cos_rider_lean * t120 + zP;
    let t145 = cos_pitch * xU;
    let t146 = sin_pitch * t144 + t145;
    let t147 = t104 * t146 * mU;
    let t148 = sin_lean * cos_lam * sin_steer
        + cos_lean * (t45 + cos_lam * (t94 + cos_pitch * sin_lam * t20));
    let t149 = IFxx * t148;
    let t150 = IFyy * t36;
    let t151 = -sin_lean * sin_lam * sin_steer
        + cos_lean
            * (cos_pitch * cos_steer
                + cos_lam * (cos_pitch * cos_lam * t20 + sin_lam * (t45 + t93)));
    let t152 = IFxx * t151;
    let t153 = IHxx * t148 + IHxz * t151;
    let t154 = IHyy * t36;
    let t155 = IHzz * t151 + IHxz * t148;
    let t156 = sin_lean * cos_rider_lean + cos_lean * cos_pitch * sin_rider_lean;
    let t157 = IUyy * t156;
    let t158 = IUzz * t130 + IUxz * t126;
    let t159 = -sin_rider_lean;
    let t160 = IUxz * t159;
    let t161 = sin_lean * t136;
    let t162 = cos_lean * (sin_pitch * t70 - cos_pitch * xB);
    let t163 = mB * (t73 * t161 + t74 * t162);
    let t164 = sin_lean * t141;
    let t165 = sin_lam * cos_steer * zH - sin_lam * zH;
    let t166 = cos_steer * t108 + t78 + t22 + xH;
    let t167 = cos_lean
        * (sin_pitch * t76 - cos_pitch * xH
            + cos_lam
                * (sin_pitch * (sin_lam * cos_steer * t79 + sin_lam * t108)
                    + cos_pitch * t165
                    + cos_lam * (sin_pitch * t83 + cos_pitch * t166)));
    let t168 = mH * (t86 * t164 + t89 * t167);
    let t169 = mF * (t44 * t51 + t55 * t58);
    let t170 = cos_lam * sin_steer;
    let t171 = IFxx * t170;
    let t172 = cos_steer * IFyy;
    let t173 = -sin_lam * sin_steer;
    let t174 = IFxx * t173;
    let t175 = IHxx * t170 + IHxz * t173;
    let t176 = cos_steer * IHyy;
    let t177 = IHzz * t173 + IHxz * t170;
    let t178 = sin_lean * t146;
    let t179 = cos_lean
        * (sin_pitch * (t15 + cos_rider_lean * t121 + t119) - cos_pitch * xU);
    let t180 = mU * (t104 * t178 + t105 * t179);
    let t181 = cos_rider_lean * IUyy;
    let t182 = IUzz * t159;
    let t183 = sin_steer
        * (-sin_pitch * zH
            + cos_lam
                * (sin_pitch * sin_lam * t79 + cos_pitch * sin_lam * zH
                    + cos_lam * (sin_pitch * zH + cos_pitch * t108)));
    let t184 = mH * t183 * t15 + mF * t15 * t14;
    let t185 = -sin_pitch * xH;
    let t186 = cos_pitch * t138;
    let t187 = cos_lam * (sin_pitch * t166 + cos_pitch * t77);
    let t188 = cos_lam * (sin_pitch * sin_lam * t83 + cos_pitch * sin_lam * t166 + t187);
    let t189 = sin_lean * (t185 + t186 + t188 + t15)
        + cos_lean * sin_lam * sin_steer * zH
        + cos_lam
            * (cos_lean * sin_steer * w + cos_lean * sin_steer * c
                - cos_lean * sin_steer * xH);
    let t190 = mH * (t183 * t189 + t110 * t141);
    let t191 = mF * (t48 * t50 + t27 * t14);
    let t192 = t185 + t186 + cos_lam * (sin_pitch * t165 + cos_pitch * t139 + t187)
        + t15;
    let t193 = mH * (t183 * t192 + t110 * t164 + t112 * t167);
    let t194 = mF * (t14 * t32 + t48 * t51 + t57 * t58);
    let t195 = sin_pitch * sin_rider_lean * t121;
    let t196 = t195 * t15 * mU;
    let t197 = -sin_pitch * xU;
    let t198 = sin_lean
        * (t197 + cos_pitch * (rR + cos_rider_lean * zU + zP * (1.0 - cos_rider_lean))
            + t15) + cos_lean * sin_rider_lean * zU - cos_lean * sin_rider_lean * zP;
    let t199 = mU * (t195 * t198 + t146 * t122);
    let t200 = t197 + cos_pitch * t144 + t15;
    let t201 = mU * (t195 * t200 + t122 * t178 + t123 * t179);
    let t202 = -sin_lean * rR;
    let t203 = mR * t15 * t202;
    let t204 = -sin_pitch * xB;
    let t205 = cos_pitch * t135;
    let t206 = t204 + t205 + t15;
    let t207 = sin_lean * t206;
    let t208 = mB * t15 * t207;
    let t209 = mH * t15 * t189;
    let t210 = mF * t15 * t27;
    let t211 = t15 * t198 * mU;
    let t212 = sin_lean * IRyy;
    let t213 = mR * t15 * t15 + IRyy + mB * t15 * t206 + mH * t15 * t192 + mF * t15 * t32
        + t15 * mU * t200;
    let t214 = sin_lean * IByy;
    let t215 = mR * t202 * t15;
    let t216 = mB * (t207 * t206 + t136 * t161);
    let t217 = mH * (t189 * t192 + t141 * t164);
    let t218 = mF * (t50 * t51 + t27 * t32);
    let t219 = mU * (t198 * t200 + t146 * t178);
    let t220 = -sin_lean * yaw_rate;
    let t221 = -cos_lean * sin_pitch * yaw_rate * pitch_rate
        + cos_pitch * lean_rate * (t220 + pitch_rate);
    let t222 = sin_lean * yaw_rate;
    let t223 = -pitch_rate;
    let t224 = -cos_lean * cos_pitch * yaw_rate * pitch_rate
        + sin_pitch * lean_rate * (t222 + t223);
    let t225 = -cos_lean * sin_pitch * yaw_rate;
    let t226 = cos_pitch * lean_rate;
    let t227 = t225 + t226;
    let t228 = t222 + pitch_rate;
    let t229 = IByy * t228;
    let t230 = cos_lean * cos_pitch * yaw_rate;
    let t231 = sin_pitch * lean_rate;
    let t232 = t230 + t231;
    let t233 = IBxx * t227 + IBxz * t232;
    let t234 = IBzz * t221 + IBxz * t224 + t227 * t229 - t228 * t233;
    let t235 = IRyy * (t222 + rear_wheel_rate + pitch_rate);
    let t236 = IRxx * t227;
    let t237 = IRxx * t221 + t227 * t235 - t228 * t236;
    let t238 = -cos_lean * sin_pitch * pitch_rate;
    let t239 = -sin_lean * cos_pitch * lean_rate - sin_lean * rider_lean_rate + t238;
    let t240 = -pitch_rate * rider_lean_rate;
    let t241 = cos_pitch * lean_rate * pitch_rate + t240;
    let t242 = -sin_pitch * lean_rate * sin_rider_lean * rider_lean_rate
        + yaw_rate
            * (-cos_lean * cos_pitch * sin_rider_lean * rider_lean_rate
                - cos_lean * lean_rate * sin_rider_lean + cos_rider_lean * t239)
        + cos_rider_lean * t241;
    let t243 = sin_pitch * lean_rate * sin_rider_lean + yaw_rate * t156
        + pitch_rate * cos_rider_lean;
    let t244 = t225 + t226 + rider_lean_rate;
    let t245 = sin_pitch * lean_rate * cos_rider_lean + yaw_rate * t130
        - pitch_rate * sin_rider_lean;
    let t246 = t244 * IUxz + t245 * IUzz;
    let t247 = t243 * IUyy;
    let t248 = t224 * IUxx + t242 * IUxz + t243 * t246 - t245 * t247;
    let t249 = -t248;
    let t250 = IBzz * t232 + IBxz * t227;
    let t251 = IBxx * t224 + IBxz * t221 + t228 * t250 - t232 * t229;
    let t252 = IRxx * t232;
    let t253 = IRxx * t224 + t228 * t252 - t232 * t235;
    let t254 = sin_lean * (t102 + cos_pitch * (t15 + t119));
    let t255 = rR + zP;
    let t256 = sin_pitch * t255 + t145;
    let t257 = cos_lean * pitch_rate;
    let t258 = lean_rate * t254 - t256 * t257;
    let t259 = lean_rate * lean_rate;
    let t260 = t220 - rear_wheel_rate + t223;
    let t261 = rR * (-sin_lean * t259 + yaw_rate * t260);
    let t262 = cos_lean * lean_rate * pitch_rate;
    let t263 = cos_lean * (t197 + cos_pitch * t255);
    let t264 = -cos_lean * yaw_rate * pitch_rate;
    let t265 = sin_lean * pitch_rate;
    let t266 = t265 + yaw_rate;
    let t267 = -t254 * t266 + t263 * t257;
    let t268 = sin_pitch * cos_rider_lean * t120;
    let t269 = lean_rate * pitch_rate;
    let t270 = sin_lean * sin_pitch * lean_rate * rider_lean_rate
        + cos_lean * (-cos_pitch * pitch_rate * rider_lean_rate + t269);
    let t271 = sin_lean * sin_rider_lean * t121
        + cos_lean * cos_pitch * cos_rider_lean * t120;
    let t272 = t264 + sin_pitch * (-sin_lean * yaw_rate * rider_lean_rate + t240);
    let t273 = t265 - cos_lean * sin_pitch * rider_lean_rate + yaw_rate;
    let t274 = sin_lean * cos_pitch * cos_rider_lean * t121
        + cos_lean * sin_rider_lean * t121;
    let t275 = sin_lean * sin_pitch * rider_lean_rate + t257;
    let t276 = -t274 * t273 + t271 * t275;
    let t277 = cos_pitch * rider_lean_rate + lean_rate;
    let t278 = -t268 * t275 + t274 * t277;
    let t279 = -(-lean_rate * t258 + t261 + t256 * t262 - t263 * t264 + t266 * t267
        + t268 * t270 - t271 * t272 + t273 * t276 - t278 * t277) * mU;
    let t280 = -lean_rate * t263 + t256 * t266;
    let t281 = cos_lean * rR * t259;
    let t282 = -sin_lean * pitch_rate;
    let t283 = lean_rate * (t282 + yaw_rate);
    let t284 = lean_rate * (t282 + cos_lean * sin_pitch * rider_lean_rate + yaw_rate)
        + rider_lean_rate * (sin_lean * cos_pitch * pitch_rate + cos_pitch * yaw_rate);
    let t285 = t268 * t273 - t271 * t277;
    let t286 = mU
        * (g
            - (lean_rate * t280 + t281 - t256 * t283 + t254 * t264 - t257 * t267
                - t268 * t284 + t274 * t272 - t275 * t276 + t285 * t277));
    let t287 = t244 * IUxx + t245 * IUxz;
    let t288 = (sin_pitch * lean_rate * cos_rider_lean * rider_lean_rate
        + yaw_rate
            * (cos_lean * cos_pitch * cos_rider_lean * rider_lean_rate
                + cos_lean * lean_rate * cos_rider_lean + sin_rider_lean * t239)
        + sin_rider_lean * t241) * IUyy - t244 * t246 + t245 * t287;
    let t289 = t224 * IUxz + t242 * IUzz + t244 * t247 - t243 * t287;
    let t290 = sin_lean * (t69 + t71);
    let t291 = lean_rate * t290 - t136 * t257;
    let t292 = cos_lean * (t204 + t205);
    let t293 = -t290 * t266 + t292 * t257;
    let t294 = -mB
        * (-lean_rate * t291 + t261 + t136 * t262 - t292 * t264 + t266 * t293);
    let t295 = -lean_rate * t292 + t136 * t266;
    let t296 = mB
        * (g - (lean_rate * t295 + t281 - t136 * t283 + t290 * t264 - t257 * t293));
    let t297 = w + c;
    let t298 = sin_lean * (sin_pitch * t297 - cos_pitch * rR);
    let t299 = sin_pitch * rR + cos_pitch * t297;
    let t300 = lean_rate * t298 - t299 * t257;
    let t301 = cos_lean * (sin_pitch * (t78 + t22) + cos_pitch * rR);
    let t302 = -t298 * t266 + t301 * t257;
    let t303 = -lean_rate * t300 + t261 + t299 * t262 - t301 * t264 + t266 * t302;
    let t304 = sin_pitch * cos_steer * zH + cos_pitch * t79 + t140;
    let t305 = t262
        + steer_rate * (sin_lean * lean_rate * t12 + cos_lean * pitch_rate * t37);
    let t306 = -sin_lean * sin_lam * sin_steer * zH
        + cos_lean * (t109 + cos_pitch * cos_steer * zH + t188)
        + cos_lam
            * (-sin_lean * sin_steer * w - sin_lean * sin_steer * c
                + sin_lean * sin_steer * xH);
    let t307 = t264 + steer_rate * (sin_lean * yaw_rate * t9 + pitch_rate * t9);
    let t308 = lean_rate + steer_rate * t35;
    let t309 = sin_lean * steer_rate * t12 + t257;
    let t310 = sin_lean * (t111 - cos_pitch * cos_steer * zH + t84) + t87 + t88;
    let t311 = -t304 * t309 + t310 * t308;
    let t312 = t265 + cos_lean * steer_rate * t9 + yaw_rate;
    let t313 = -t310 * t312 + t306 * t309;
    let t314 = -mH * (t303 + t304 * t305 - t306 * t307 - t308 * t311 + t312 * t313);
    let t315 = -lean_rate * t301 + t299 * t266;
    let t316 = lean_rate * t315 + t281 - t299 * t283 + t298 * t264 - t257 * t302;
    let t317 = sin_pitch * cos_lam * pitch_rate + cos_pitch * sin_lam * pitch_rate;
    let t318 = sin_lean * t317;
    let t319 = t283
        + steer_rate
            * (t318 + sin_pitch * cos_lam * yaw_rate + cos_pitch * sin_lam * yaw_rate
                + lean_rate
                    * (cos_lean * sin_pitch * sin_lam - cos_lean * cos_pitch * cos_lam));
    let t320 = t304 * t312 - t306 * t308;
    let t321 = mH * (g - (t316 - t304 * t319 + t310 * t307 + t308 * t320 - t309 * t313));
    let t322 = -sin_lean + t33;
    let t323 = -sin_pitch * lean_rate * pitch_rate
        + cos_lam
            * (cos_lam
                * (lean_rate
                    * (sin_pitch * pitch_rate * t20 - cos_pitch * sin_steer * steer_rate)
                    + yaw_rate
                        * (cos_lean * sin_pitch * sin_steer * steer_rate
                            + cos_lean * cos_pitch * pitch_rate * t20
                            + sin_pitch * lean_rate * t322))
                + cos_steer * steer_rate * pitch_rate
                + lean_rate
                    * (sin_pitch * sin_lam * sin_steer * steer_rate
                        + cos_pitch * sin_lam * pitch_rate * t20)
                + yaw_rate
                    * (sin_lean * cos_steer * steer_rate
                        + cos_lean * sin_pitch * sin_lam * pitch_rate * t25
                        + cos_lean * cos_pitch * sin_lam * sin_steer * steer_rate
                        + lean_rate
                            * (cos_lean * sin_steer + cos_pitch * sin_lam * t322)))
        + yaw_rate
            * (sin_lean * sin_pitch * lean_rate - cos_lean * cos_pitch * pitch_rate);
    let t324 = -sin_lam * cos_steer * steer_rate * pitch_rate
        + cos_lam
            * (cos_lam
                * (lean_rate
                    * (sin_pitch * sin_steer * steer_rate
                        + cos_pitch * (-cos_steer * pitch_rate + pitch_rate))
                    + yaw_rate
                        * (cos_lean * sin_pitch * cos_steer * pitch_rate + t238
                            + cos_lean * cos_pitch * sin_steer * steer_rate
                            + cos_pitch * lean_rate * t322))
                + lean_rate
                    * (cos_pitch * sin_lam * sin_steer * steer_rate
                        + sin_lam
                            * (sin_pitch * cos_steer * pitch_rate
                                - sin_pitch * pitch_rate))
                + yaw_rate
                    * (-cos_lean * sin_pitch * sin_lam * sin_steer * steer_rate
                        + cos_pitch * sin_lam
                            * (cos_lean * cos_steer * pitch_rate - cos_lean * pitch_rate)
                        + sin_lam * lean_rate
                            * (sin_lean * sin_pitch - sin_lean * sin_pitch * cos_steer)))
        + lean_rate
            * (-sin_pitch * sin_steer * steer_rate + cos_pitch * cos_steer * pitch_rate)
        + yaw_rate
            * (-sin_lean * sin_lam * cos_steer * steer_rate
                - cos_lean * sin_pitch * cos_steer * pitch_rate
                - cos_lean * cos_pitch * sin_steer * steer_rate
                + lean_rate
                    * (-sin_lean * cos_pitch * cos_steer
                        - cos_lean * sin_lam * sin_steer));
    let t325 = sin_lean * cos_steer * yaw_rate;
    let t326 = sin_steer
        * (cos_lean * yaw_rate * t35 + sin_pitch * sin_lam * lean_rate
            - cos_pitch * cos_lam * lean_rate);
    let t327 = cos_steer * pitch_rate;
    let t328 = t325 + t326 + t327;
    let t329 = sin_lam * (-sin_lean * sin_steer * yaw_rate - sin_steer * pitch_rate)
        + cos_lam
            * (sin_lam
                * (t225 + t226
                    + cos_steer
                        * (cos_lean * sin_pitch * yaw_rate - cos_pitch * lean_rate))
                + cos_lam
                    * (t230 + t231
                        + cos_steer
                            * (-cos_lean * cos_pitch * yaw_rate - sin_pitch * lean_rate))
                + steer_rate) + cos_steer * t232;
    let t330 = sin_lam * steer_rate;
    let t331 = t225 + t226 + t330
        + cos_lam
            * (sin_pitch * sin_lam * lean_rate * t20
                + cos_lam
                    * (cos_lean * sin_pitch * yaw_rate * t20
                        + cos_pitch * lean_rate * t25) + sin_steer * pitch_rate
                + yaw_rate
                    * (sin_lean * sin_steer + cos_lean * cos_pitch * sin_lam * t20));
    let t332 = IHzz * t329 + IHxz * t331;
    let t333 = IHyy * t328;
    let t334 = IHxx * t323 + IHxz * t324 + t328 * t332 - t329 * t333;
    let t335 = -sin_pitch * sin_lam * pitch_rate;
    let t336 = cos_pitch * cos_lam * pitch_rate;
    let t337 = sin_pitch * sin_lam * cos_steer - cos_pitch * cos_lam * cos_steer;
    let t338 = sin_pitch * cos_lam * cos_steer + cos_pitch * sin_lam * cos_steer;
    let t339 = sin_steer
        * (lean_rate * t317 - steer_rate * pitch_rate
            + yaw_rate
                * (-sin_lean * steer_rate + cos_lean * (t335 + t336)
                    + lean_rate
                        * (-sin_lean * sin_pitch * cos_lam
                            - sin_lean * cos_pitch * sin_lam)))
        + lean_rate * steer_rate * t337
        + yaw_rate * (cos_lean * cos_steer * lean_rate + cos_lean * steer_rate * t338);
    let t340 = IHxx * t331 + IHxz * t329;
    let t341 = IHyy * t339 - t331 * t332 + t329 * t340;
    let t342 = IHzz * t324 + IHxz * t323 + t331 * t333 - t328 * t340;
    let t343 = -sin_pitch * cos_steer * rF - cos_pitch * c + t49;
    let t344 = sin_lean * sin_lam * sin_steer * rF - sin_lean * cos_lam * sin_steer * c
        + cos_lean
            * (t47 - cos_pitch * cos_steer * rF
                + cos_lam
                    * (t21 + cos_pitch * sin_lam * c * t25
                        + cos_lam * (sin_pitch * c * t25 + t26)));
    let t345 = sin_lean
        * (t56 + cos_pitch * cos_steer * rF
            + cos_lam
                * (t40 + cos_pitch * sin_lam * c * t20
                    + cos_lam * (sin_pitch * c * t20 + t42))) + t53 + t54;
    let t346 = -t343 * t309 + t345 * t308;
    let t347 = -t345 * t312 + t344 * t309;
    let t348 = t303 + t343 * t305 - t344 * t307 - t308 * t346 + t312 * t347;
    let t349 = -mF * t348;
    let t350 = t343 * t312 - t344 * t308;
    let t351 = t316 - t343 * t319 + t345 * t307 + t308 * t350 - t309 * t347;
    let t352 = mF * (g - t351);
    let t353 = IFxx * t329;
    let t354 = IFyy * (t325 + t326 + t327 + front_wheel_rate);
    let t355 = IFxx * t323 + t328 * t353 - t329 * t354;
    let t356 = IFxx * t331;
    let t357 = IFyy * t339 - t331 * t353 + t329 * t356;
    let t358 = IFxx * t324 + t331 * t354 - t328 * t356;
    let t359 = -2.0 * cos_lean * rR * lean_rate * yaw_rate;
    let t360 = t359 - t298 * t262 + t301 * t283 + t257 * t300 - t266 * t315;
    let t361 = -mH * (t360 - t310 * t305 + t306 * t319 + t309 * t311 - t312 * t320);
    let t362 = t360 - t345 * t305 + t344 * t319 + t309 * t346 - t312 * t350;
    let t363 = -mF * t362;
    let t364 = -(t359 - t254 * t262 + t263 * t283 + t257 * t258 - t266 * t280
        - t274 * t270 + t271 * t284 + t275 * t278 - t273 * t285) * mU;
    let t365 = -mB * (t359 - t290 * t262 + t292 * t283 + t257 * t291 - t266 * t295);
    let t366 = -mR * t359;
    let t367 = cos_lean * lean_rate * yaw_rate;
    let t368 = -(IRyy * t367 - t227 * t252 + t232 * t236);
    let t369 = -(IByy * t367 - t227 * t250 + t232 * t233);
    let t370 = -t357;
    let t371 = sin_lean * cos_steer * front_wheel_rate + t265
        + cos_lean
            * (-sin_pitch * sin_lam * steer_rate + cos_pitch * cos_lam * steer_rate
                + front_wheel_rate * t7) + yaw_rate;
    let t372 = -cos_lean * pitch_rate * t52 + lean_rate * t38
        + steer_rate * (sin_lean * t52 * t9 + t38 * t35);
    let t373 = t371 * t38 * t372;
    let t374 = -sin_pitch * cos_lam * sin_steer - cos_pitch * sin_lam * sin_steer;
    let t375 = sin_lean
        * (sin_pitch * sin_lam * steer_rate - cos_pitch * cos_lam * steer_rate
            + front_wheel_rate * t374) + cos_lean * cos_steer * front_wheel_rate + t257;
    let t376 = -lean_rate * t36 + steer_rate * (cos_lean * t52 * t9 + t36 * t37)
        + t52 * t266;
    let t377 = t6 * t6;
    let t378 = sin_lean * lean_rate * steer_rate * t12
        + cos_lean
            * (t269
                + steer_rate
                    * (-sin_pitch * cos_lam * pitch_rate
                        - cos_pitch * sin_lam * pitch_rate)
                + front_wheel_rate
                    * (-sin_pitch * sin_lam * sin_steer * pitch_rate
                        + cos_pitch * cos_lam * sin_steer * pitch_rate
                        + cos_steer * lean_rate + steer_rate * t338))
        + front_wheel_rate
            * (-sin_lean * sin_steer * steer_rate + sin_lean * lean_rate * t374);
    let t379 = -sin_lean * lean_rate * pitch_rate + lean_rate * yaw_rate
        + steer_rate
            * (t318 + sin_pitch * (cos_lean * sin_lam * lean_rate + cos_lam * yaw_rate)
                + cos_pitch * (-cos_lean * cos_lam * lean_rate + sin_lam * yaw_rate))
        + front_wheel_rate
            * (sin_lean
                * (sin_pitch * sin_lam * sin_steer * pitch_rate
                    - cos_pitch * cos_lam * sin_steer * pitch_rate
                    - cos_steer * lean_rate)
                + sin_pitch
                    * (-cos_lean * cos_lam * sin_steer * lean_rate
                        + sin_lam * sin_steer * yaw_rate)
                + cos_pitch
                    * (-cos_lean * sin_lam * sin_steer * lean_rate
                        - cos_lam * sin_steer * yaw_rate)
                + steer_rate
                    * (sin_lean * (-sin_pitch * cos_lam * cos_steer + t95)
                        - cos_lean * sin_steer));
    let t380 = -t371 * t52 * t372;
    let t381 = sin_pitch
        * (sin_lam * sin_steer * front_wheel_rate + cos_lam * steer_rate)
        + cos_pitch * (t330 - cos_lam * sin_steer * front_wheel_rate) + lean_rate;
    let t382 = cos_lean * pitch_rate * t36
        + steer_rate * (sin_lean * t36 * t12 + cos_lean * t38 * t12)
        + t38 * (t282 - yaw_rate);
    let t383 = t264
        + steer_rate
            * (t335 + t336
                + yaw_rate
                    * (-sin_lean * sin_pitch * sin_lam + sin_lean * cos_pitch * cos_lam))
        + front_wheel_rate
            * (sin_pitch * cos_lam * sin_steer * pitch_rate
                + cos_pitch * sin_lam * sin_steer * pitch_rate + steer_rate * t337
                + yaw_rate
                    * (sin_lean * sin_pitch * cos_lam * sin_steer
                        + sin_lean * cos_pitch * sin_lam * sin_steer
                        - cos_lean * cos_steer));
    let t384 = -t381 * t38 + t375 * t52;
    let t385 = 1.0 / cos_lean;
    let t386 = -sin_lean * lean_rate;
    let t387 = cos_lean * lean_rate;
    let t388 = t385 * t385;
    let t389 = cos_lean * cos_lean;
    let t390 = -cos_lean * yaw_rate;
    Some(Dynamics {
        mass_matrix: [
            [
                sin_pitch * (t59 + t60) + cos_pitch * (t64 + t65 + t66)
                    + mR * (t67 * t67 + t68 * t68) + mB * (t73 * t73 + t74 * t74)
                    + mH * (t86 * t86 + t89 * t89) + mF * (t44 * t44 + t55 * t55)
                    + t90 * t62 + t52 * t91 + t92 * t97 + t52 * t98 + t96 * t99
                    + t100 * t92 + t101 * t96 + mU * (t104 * t104 + t105 * t105)
                    + t106 * t107,
                t113 + t114 + t92 * t115 + t96 * t116 + t92 * t117 + t96 * t118,
                t61 + t124 + t63,
                0.0,
                sin_pitch * (t127 + t128) + cos_pitch * (t132 + t133 + t134) + t137
                    + t142 + t143 + t147 + t92 * t149 + t52 * t150 + t96 * t152
                    + t92 * t153 + t52 * t154 + t96 * t155 + t106 * t157 + t62 * t158,
                cos_pitch * t160 + t163 + t168 + t169 + t92 * t171 + t52 * t172
                    + t96 * t174 + t92 * t175 + t52 * t176 + t96 * t177 + t180
                    + t106 * t181 + t62 * t182,
                t91,
            ],
            [
                sin_lam * (t97 + t100) + cos_lam * (t99 + t101) + t113 + t114,
                sin_lam * (t115 + t117) + cos_lam * (t116 + t118)
                    + mH * (t183 * t183 + t110 * t110 + t112 * t112)
                    + mF * (t14 * t14 + t48 * t48 + t57 * t57),
                0.0,
                t184,
                sin_lam * (t149 + t153) + cos_lam * (t152 + t155) + t190 + t191,
                sin_lam * (t175 + t171) + cos_lam * (t177 + t174) + t193 + t194,
                0.0,
            ],
            [
                t64 + t124,
                0.0,
                mU * (t195 * t195 + t122 * t122 + t123 * t123) + IUxx,
                t196,
                t132 + t199,
                t160 + t201,
                0.0,
            ],
            [
                0.0,
                t184,
                t196,
                mR * (t15 * t15) + IRyy + mB * (t15 * t15) + mH * (t15 * t15)
                    + mF * (t15 * t15) + (t15 * t15) * mU,
                t203 + t208 + t209 + t210 + t211 + t212,
                t213,
                0.0,
            ],
            [
                t137 + t142 + t143 + t147 + t64 * t126 + t90 * t130 + t65 * t126
                    + t59 * t125 + t91 * t36 + t97 * t148 + t98 * t36 + t99 * t151
                    + t66 * t126 + t60 * t125 + t100 * t148 + t101 * t151 + t107 * t156,
                t190 + t191 + t115 * t148 + t116 * t151 + t117 * t148 + t118 * t151,
                t199 + t129 + t131,
                t212 + t203 + t208 + t209 + t210 + t211,
                sin_lean * (t214 + t212) + mR * (t202 * t202)
                    + mB * (t207 * t207 + t136 * t136) + mH * (t189 * t189 + t141 * t141)
                    + mF * (t50 * t50 + t27 * t27) + t126 * t132 + t156 * t157
                    + t130 * t158 + t126 * t133 + t125 * t127 + t126 * t134 + t125 * t128
                    + t148 * t149 + t36 * t150 + t151 * t152 + t148 * t153 + t151 * t155
                    + t154 * t36 + mU * (t198 * t198 + t146 * t146),
                sin_lean * (IRyy + IByy) + t215 + t216 + t217 + t218 + t126 * t160
                    + t156 * t181 + t130 * t182 + t36 * t176 + t148 * t171 + t36 * t172
                    + t151 * t174 + t148 * t175 + t151 * t177 + t219,
                t150,
            ],
            [
                cos_steer * (t91 + t98) + t163 + t168 + t169 + t90 * t159 + t97 * t170
                    + t99 * t173 + t100 * t170 + t101 * t173 + cos_rider_lean * t107
                    + t180,
                t193 + t194 + t115 * t170 + t116 * t173 + t117 * t170 + t118 * t173,
                t201 + t160,
                t213,
                cos_steer * (t150 + t154) + t215 + t216 + t217 + t218 + t158 * t159
                    + t214 + t212 + t149 * t170 + t152 * t173 + t153 * t170 + t155 * t173
                    + cos_rider_lean * t157 + t219,
                cos_steer * (t176 + t172) + mR * (t15 * t15) + IRyy
                    + mB * (t206 * t206 + t161 * t161 + t162 * t162) + IByy
                    + mH * (t192 * t192 + t164 * t164 + t167 * t167)
                    + mF * (t32 * t32 + t51 * t51 + t58 * t58) + t159 * t182
                    + t170 * t175 + t173 * t177 + t170 * t171 + t173 * t174
                    + cos_rider_lean * t181
                    + mU * (t200 * t200 + t178 * t178 + t179 * t179),
                t172,
            ],
            [t91, 0.0, 0.0, 0.0, t150, t172, IFyy],
        ],
        forcing: [
            sin_pitch * (-t234 - t237) + cos_pitch * (t249 - t251 - t253) + lean_torque
                + t104 * t279 + t105 * t286 - t288 * t106 - t289 * t62 + t73 * t294
                + t74 * t296 + t86 * t314 + t89 * t321 - t92 * t334 - t52 * t341
                - t96 * t342 + t67 * (-mR * t261) + t68 * (mR * (g - t281)) + t44 * t349
                + t55 * t352 - t355 * t92 - t357 * t52 - t358 * t96,
            sin_lam * (-t334 - t355) + cos_lam * (-t342 - t358) + steer_torque
                + t183 * t361 + t110 * t314 + t112 * t321 + t363 * t14 + t349 * t48
                + t352 * t57,
            t195 * t364 + t279 * t122 + t286 * t123 + t249 - kP * rider_lean
                - cP * rider_lean_rate + hip_torque,
            t15 * t364 + t15 * t365 + t15 * t361 + t15 * t366 + t368 + t15 * t363,
            sin_lean * (t369 + t368) + t198 * t364 + t146 * t279 - t248 * t126
                - t288 * t156 - t289 * t130 + t207 * t365 + t136 * t294 - t126 * t251
                - t125 * t234 + t189 * t361 + t141 * t314 - t148 * t334 - t151 * t342
                - t341 * t36 + t202 * t366 - t253 * t126 - t237 * t125 + t27 * t363
                + t349 * t50 - t355 * t148 - t357 * t36 - t358 * t151,
            cos_steer * (-t341 + t370) + t364 * t200 + t279 * t178 + t286 * t179
                - t288 * cos_rider_lean - t289 * t159 + t365 * t206 + t294 * t161
                + t296 * t162 + t369 + t361 * t192 + t314 * t164 + t321 * t167
                - t334 * t170 - t342 * t173 + t366 * t15 + t368 + t363 * t32 + t349 * t51
                + t352 * t58 - t355 * t170 - t358 * t173,
            t370,
        ],
        constraint_bias: [
            rF * t6
                * (t373 + t36 * (-2.0 * t375 * t372 + t371 * t376)
                    + t377 * t36 * (t375 * t372 + t36 * (-t375 * t36 * t372 + t373)))
                + t362 - t8 * t378 + t11 * t379,
            rF * t6
                * (t380 + t36 * (2.0 * t381 * t372 - t371 * t382)
                    + t377 * t36 * (-t381 * t372 + t36 * (t381 * t36 * t372 + t380)))
                + t348 + t46 * t378 - t11 * t383,
            rF * t6
                * (t36 * (-t381 * t376 + t375 * t382) + t372 * t384
                    + t377 * (t36 * t36) * t372 * t384) + t351 - t46 * t379 + t8 * t383,
        ],
        contact_velocity: [
            rR
                * (sin_yaw
                    * (-cos_lean * lean_rate
                        + t385
                            * (sin_lean * t386 + cos_lean * t387
                                + cos_lean * t388 * (t387 - t389 * t387)))
                    - cos_yaw * sin_lean * t390 * t385 + cos_yaw * t260),
            rR
                * (-sin_yaw * sin_lean * t390 * t385 + sin_yaw * t260
                    + cos_yaw
                        * (t387
                            + t385
                                * (-sin_lean * t386 - cos_lean * t387
                                    + cos_lean * t388 * (-t387 + t389 * t387)))),
            sin_lean * rR * (lean_rate + t387 * t385 * (-2.0 + t389 * t388)),
        ],
    })
}
/// The kinetic energy ½ uᵀ M u (J) in one pass with the velocity constraints: A(q),
/// then the dependent speeds that `dependent_speeds` gives for it (`None` ends the
/// evaluation with `None`), then the energy at all the speeds.
#[allow(non_snake_case, clippy::all)]
pub fn kinetic_energy(
    p: &[f64; 36usize],
    q: &[f64; 7usize],
    independent_speeds: &[f64; 4usize],
    dependent_speeds: impl FnOnce(&[[f64; 7usize]; 3usize]) -> Option<[f64; 3usize]>,
) -> Option<f64> {
    let [w, c, lam, _, rR, mR, IRxx, IRyy, xB, zB, mB, IBxx, IByy, IBzz, IBxz, xH, zH,
    mH, IHxx, IHyy, IHzz, IHxz, rF, mF, IFxx, IFyy, mU, xU, zU, IUxx, IUyy, IUzz, IUxz,
    zP, _, _] = *p;
    let [_, lean, pitch, steer, _, _, rider_lean] = *q;
    let [lean_rate, steer_rate, rider_lean_rate, rear_wheel_rate] = *independent_speeds;
    let (sin_lam, cos_lam) = lam.sin_cos();
    let (sin_lean, cos_lean) = lean.sin_cos();
    let (sin_pitch, cos_pitch) = pitch.sin_cos();
    let (sin_rider_lean, cos_rider_lean) = rider_lean.sin_cos();
    let (sin_steer, cos_steer) = steer.sin_cos();
    let t0 = cos_lam * cos_lam;
    let t1 = cos_pitch
        * (-2.0 * sin_pitch * sin_lam * cos_lam + cos_pitch * (-1.0 + 2.0 * t0));
    let t2 = -t0;
    let t3 = cos_steer * cos_steer;
    let t4 = cos_pitch
        * (2.0 * sin_pitch * sin_lam * cos_lam + cos_pitch * (1.0 - 2.0 * t0));
    let t5 = 1.0
        + cos_lean
            * (cos_lean * (t1 + t2 + t3 * (1.0 + t4 + t0))
                + cos_steer
                    * (-2.0 * sin_lean * sin_pitch * cos_lam * sin_steer
                        - 2.0 * sin_lean * cos_pitch * sin_lam * sin_steer)) - t3;
    let t6 = 1.0 / t5.sqrt();
    let t7 = rF * t6
        * (cos_lean
            * (sin_lean * (t4 + t0 + t3 * (-1.0 + t1 + t2))
                + cos_lean * cos_steer
                    * (-2.0 * sin_pitch * cos_lam * sin_steer
                        - 2.0 * cos_pitch * sin_lam * sin_steer))
            + cos_steer
                * (sin_pitch * cos_lam * sin_steer + cos_pitch * sin_lam * sin_steer));
    let t8 = cos_lean * (-sin_pitch * sin_lam + cos_pitch * cos_lam);
    let t9 = rF * t6 * t5;
    let t10 = sin_pitch * sin_lam - cos_pitch * cos_lam;
    let t11 = sin_lean * t10;
    let t12 = sin_steer
        * (sin_pitch * rF
            + cos_lam
                * (-sin_pitch * sin_lam * c - cos_pitch * sin_lam * rF
                    + cos_lam * (-sin_pitch * rF + cos_pitch * c)));
    let t13 = -rR;
    let t14 = -sin_pitch * w;
    let t15 = -cos_steer * rF;
    let t16 = t15 + rR;
    let t17 = cos_pitch * t16;
    let t18 = 1.0 - cos_steer;
    let t19 = -c;
    let t20 = cos_steer * c + t19;
    let t21 = sin_pitch * t20;
    let t22 = -1.0 + cos_steer;
    let t23 = sin_lean
        * (t14 + t17
            + cos_lam
                * (sin_pitch * sin_lam * rF * t18 + cos_pitch * sin_lam * t20
                    + cos_lam * (t21 + cos_pitch * rF * t22)) + t13)
        - cos_lean * sin_lam * sin_steer * rF + cos_lean * cos_lam * sin_steer * c;
    let t24 = -sin_lam * cos_steer * rF + sin_lam * rF;
    let t25 = sin_lam * cos_steer * c - sin_lam * c;
    let t26 = cos_steer * rF;
    let t27 = t26 - rF;
    let t28 = t14 + t17
        + cos_lam
            * (sin_pitch * t24 + cos_pitch * t25 + cos_lam * (t21 + cos_pitch * t27))
        + t13;
    let t29 = cos_pitch * sin_lam;
    let t30 = sin_pitch * cos_lam + t29;
    let t31 = sin_lean * cos_steer + cos_lean * sin_steer * t30;
    let t32 = sin_lean * sin_steer * (-sin_pitch * cos_lam - cos_pitch * sin_lam)
        + cos_lean * cos_steer;
    let t33 = t26 + t13;
    let t34 = -cos_steer * c + c;
    let t35 = sin_pitch * w + cos_pitch * t33
        + cos_lam
            * (sin_pitch * sin_lam * rF * t22 + cos_pitch * sin_lam * t34
                + cos_lam * (sin_pitch * t34 + cos_pitch * rF * t18)) + rR;
    let t36 = -sin_lean * sin_lam * sin_steer * rF + sin_lean * cos_lam * sin_steer * c
        + cos_lean * t35;
    let t37 = -sin_pitch;
    let t38 = rF * t6
        * (-sin_lean * sin_pitch * sin_lam * sin_steer * cos_steer
            + sin_lean * cos_pitch * cos_lam * sin_steer * cos_steer
            + cos_lean
                * (cos_pitch
                    * (t37 + sin_pitch * t3
                        + cos_pitch * cos_lam * (2.0 * sin_lam - 2.0 * sin_lam * t3)
                        + t0 * (2.0 * sin_pitch - 2.0 * sin_pitch * t3))
                    + cos_lam * (-sin_lam + sin_lam * t3)));
    let t39 = sin_lean
        * (-cos_pitch * sin_steer * rF
            + cos_lam
                * (cos_lam * sin_steer * (sin_pitch * c + cos_pitch * rF)
                    + sin_steer * (-sin_pitch * sin_lam * rF + cos_pitch * sin_lam * c)))
        + cos_lean * sin_lam * cos_steer * rF - cos_lean * cos_lam * cos_steer * c;
    let t40 = sin_pitch * t16 + cos_pitch * w
        + cos_lam
            * (sin_pitch * t25 + cos_pitch * (sin_lam * cos_steer * rF - sin_lam * rF)
                + cos_lam * (sin_pitch * t27 + cos_pitch * t34));
    let t41 = sin_lean * t40;
    let t42 = sin_steer * t10;
    let t43 = sin_lean * t35 + cos_lean * sin_lam * sin_steer * rF
        - cos_lean * cos_lam * sin_steer * c;
    let t44 = sin_lean * sin_lam * cos_steer * rF - sin_lean * cos_lam * cos_steer * c
        + cos_lean
            * (cos_pitch * sin_steer * rF
                + cos_lam
                    * (cos_lam * sin_steer * (-sin_pitch * c - cos_pitch * rF)
                        + sin_steer
                            * (sin_pitch * sin_lam * rF - cos_pitch * sin_lam * c)));
    let t45 = cos_lean
        * (sin_pitch * t33 - cos_pitch * w
            + cos_lam
                * (sin_pitch * (-sin_lam * cos_steer * c + sin_lam * c) + cos_pitch * t24
                    + cos_lam * (sin_pitch * (t15 + rF) + cos_pitch * t20)));
    let [yaw_rate, pitch_rate, front_wheel_rate] = dependent_speeds(
        &[
            [
                0.0,
                -t7 * t8 + t9 * t11 + t12,
                0.0,
                t13,
                -t7 + t23,
                -sin_lean * t7 + cos_lean * t9 + t28,
                -t7 * t31 + t9 * t32,
            ],
            [
                -t9 + t36,
                t38 * t8 - t9 * t30 + t39,
                0.0,
                0.0,
                t38 + t40,
                sin_lean * t38 + t41,
                t38 * t31 - t9 * t42,
            ],
            [
                t7 + t43,
                -t38 * t11 + t7 * t30 + t44,
                0.0,
                0.0,
                0.0,
                -cos_lean * t38 + t45,
                -t38 * t32 + t7 * t42,
            ],
        ],
    )?;
    let t46 = sin_pitch * IBzz + cos_pitch * IBxz;
    let t47 = sin_pitch * IRxx;
    let t48 = cos_pitch * IUxx;
    let t49 = sin_pitch * cos_rider_lean;
    let t50 = IUxz * t49;
    let t51 = t48 + t50;
    let t52 = sin_pitch * IBxz + cos_pitch * IBxx;
    let t53 = cos_pitch * IRxx;
    let t54 = t13 - zB;
    let t55 = sin_pitch * xB + cos_pitch * t54 + rR;
    let t56 = cos_lean * t55;
    let t57 = sin_lean * t55;
    let t58 = -cos_steer * zH;
    let t59 = t58 + t13;
    let t60 = t58 + zH;
    let t61 = -w;
    let t62 = t61 + t19 + xH;
    let t63 = -xH;
    let t64 = cos_steer * t62 + w + c + t63;
    let t65 = cos_steer * zH;
    let t66 = t65 - zH;
    let t67 = sin_pitch * xH + cos_pitch * t59
        + cos_lam
            * (sin_pitch * sin_lam * t60 + cos_pitch * sin_lam * t64
                + cos_lam * (sin_pitch * t64 + cos_pitch * t66)) + rR;
    let t68 = sin_lean * sin_lam * sin_steer * zH + cos_lean * t67
        + cos_lam
            * (sin_lean * sin_steer * w + sin_lean * sin_steer * c
                - sin_lean * sin_steer * xH);
    let t69 = sin_lean * t67 - cos_lean * sin_lam * sin_steer * zH
        + cos_lam
            * (-cos_lean * sin_steer * w - cos_lean * sin_steer * c
                + cos_lean * sin_steer * xH);
    let t70 = cos_pitch * IUxz + IUzz * t49;
    let t71 = IFyy * t42;
    let t72 = cos_pitch
        + cos_lam * (sin_pitch * sin_lam * t18 + cos_pitch * cos_lam * t22);
    let t73 = sin_pitch * cos_steer;
    let t74 = sin_pitch * cos_lam * t18;
    let t75 = t73 + cos_lam * (t74 + t29 - cos_pitch * sin_lam * cos_steer);
    let t76 = IHxx * t72 + IHxz * t75;
    let t77 = IHyy * t42;
    let t78 = IHzz * t75 + IHxz * t72;
    let t79 = IFxx * t72;
    let t80 = IFxx * t75;
    let t81 = sin_pitch * sin_rider_lean;
    let t82 = IUyy * t81;
    let t83 = sin_pitch * xU
        + cos_pitch * (t13 - cos_rider_lean * zU + zP * (-1.0 + cos_rider_lean)) + rR;
    let t84 = sin_lean * sin_rider_lean * zU - sin_lean * sin_rider_lean * zP
        + cos_lean * t83;
    let t85 = sin_lean * t83 - cos_lean * sin_rider_lean * zU
        + cos_lean * sin_rider_lean * zP;
    let t86 = w + c + t63;
    let t87 = sin_lean * cos_pitch * sin_steer * zH - cos_lean * sin_lam * cos_steer * zH
        + cos_lam
            * (sin_lean * cos_lam * sin_steer * (sin_pitch * t86 - cos_pitch * zH)
                + sin_lean * sin_steer
                    * (sin_pitch * sin_lam * zH + cos_pitch * sin_lam * t86)
                + cos_lean * cos_steer * t62);
    let t88 = mH * t68 * t87;
    let t89 = -sin_lean * sin_lam * cos_steer * zH
        - cos_lean * cos_pitch * sin_steer * zH
        + cos_lam
            * (sin_lean * cos_steer * t62
                + cos_lean * cos_lam * sin_steer * (sin_pitch * t62 + cos_pitch * zH)
                + cos_lean * sin_steer
                    * (-sin_pitch * sin_lam * zH + cos_pitch * sin_lam * t62));
    let t90 = mH * t69 * t89;
    let t91 = mF * t36 * t39;
    let t92 = mF * t43 * t44;
    let t93 = sin_lam * IFxx;
    let t94 = cos_lam * IFxx;
    let t95 = sin_lam * IHxx + cos_lam * IHxz;
    let t96 = sin_lam * IHxz + cos_lam * IHzz;
    let t97 = -zP;
    let t98 = zU + t97;
    let t99 = -zU + zP;
    let t100 = sin_lean * cos_pitch * sin_rider_lean * t98
        + cos_lean * cos_rider_lean * t99;
    let t101 = t84 * mU * t100;
    let t102 = sin_lean * cos_rider_lean * t99
        + cos_lean * cos_pitch * sin_rider_lean * t99;
    let t103 = t85 * mU * t102;
    let t104 = sin_steer
        * (-sin_pitch * zH
            + cos_lam
                * (sin_pitch * sin_lam * t62 + cos_pitch * sin_lam * zH
                    + cos_lam * (sin_pitch * zH + cos_pitch * t86)));
    let t105 = sin_pitch * sin_rider_lean * t99;
    let t106 = cos_lean * cos_pitch;
    let t107 = -cos_lean * sin_pitch;
    let t108 = IBzz * t106 + IBxz * t107;
    let t109 = IRxx * t106;
    let t110 = IUxx * t107;
    let t111 = -sin_lean * sin_rider_lean + cos_lean * cos_pitch * cos_rider_lean;
    let t112 = IUxz * t111;
    let t113 = t110 + t112;
    let t114 = IBxx * t107 + IBxz * t106;
    let t115 = IRxx * t107;
    let t116 = rR + zB;
    let t117 = sin_pitch * t116 + cos_pitch * xB;
    let t118 = mB * t56 * t117;
    let t119 = t65 + rR;
    let t120 = sin_lam * cos_steer * t86 + sin_lam * t62;
    let t121 = sin_pitch * t119 + cos_pitch * xH
        + cos_lam
            * (sin_pitch * t120 + cos_pitch * (-sin_lam * cos_steer * zH + sin_lam * zH)
                + cos_lam * (sin_pitch * t60 + cos_pitch * t64));
    let t122 = mH * t68 * t121;
    let t123 = mF * t36 * t40;
    let t124 = rR + cos_rider_lean * t98 + zP;
    let t125 = sin_pitch * t124 + cos_pitch * xU;
    let t126 = t84 * t125 * mU;
    let t127 = sin_lean * cos_lam * sin_steer
        + cos_lean * (t37 + cos_lam * (t74 + cos_pitch * sin_lam * t18));
    let t128 = IFxx * t127;
    let t129 = IFyy * t31;
    let t130 = -sin_lean * sin_lam * sin_steer
        + cos_lean
            * (cos_pitch * cos_steer
                + cos_lam * (cos_pitch * cos_lam * t18 + sin_lam * (t37 + t73)));
    let t131 = IFxx * t130;
    let t132 = IHxx * t127 + IHxz * t130;
    let t133 = IHyy * t31;
    let t134 = IHzz * t130 + IHxz * t127;
    let t135 = sin_lean * cos_rider_lean + cos_lean * cos_pitch * sin_rider_lean;
    let t136 = IUyy * t135;
    let t137 = IUzz * t111 + IUxz * t107;
    let t138 = -sin_pitch * xH;
    let t139 = cos_pitch * t119;
    let t140 = cos_steer * t86 + t61 + t19 + xH;
    let t141 = cos_lam * (sin_pitch * t140 + cos_pitch * t60);
    let t142 = sin_lean
        * (t138 + t139
            + cos_lam * (sin_pitch * sin_lam * t66 + cos_pitch * sin_lam * t140 + t141)
            + t13) + cos_lean * sin_lam * sin_steer * zH
        + cos_lam
            * (cos_lean * sin_steer * w + cos_lean * sin_steer * c
                - cos_lean * sin_steer * xH);
    let t143 = mH * t104 * t142;
    let t144 = mH * t87 * t121;
    let t145 = mF * t39 * t40;
    let t146 = mF * t23 * t12;
    let t147 = -sin_lean * rR;
    let t148 = mR * t13 * t147;
    let t149 = -sin_pitch * xB + cos_pitch * t116 + t13;
    let t150 = sin_lean * t149;
    let t151 = mB * t13 * t150;
    let t152 = mH * t13 * t142;
    let t153 = mF * t13 * t23;
    let t154 = -sin_pitch * xU;
    let t155 = sin_lean
        * (t154 + cos_pitch * (rR + cos_rider_lean * zU + zP * (1.0 - cos_rider_lean))
            + t13) + cos_lean * sin_rider_lean * zU - cos_lean * sin_rider_lean * zP;
    let t156 = t13 * t155 * mU;
    let t157 = sin_lean * IRyy;
    let t158 = sin_lean * IByy;
    let t159 = mR * t147 * t13;
    let t160 = mB * t150 * t149;
    let t161 = sin_lean * t117;
    let t162 = mB * t117 * t161;
    let t163 = sin_lam * cos_steer * zH - sin_lam * zH;
    let t164 = t138 + t139 + cos_lam * (sin_pitch * t163 + cos_pitch * t120 + t141)
        + t13;
    let t165 = mH * t142 * t164;
    let t166 = sin_lean * t121;
    let t167 = mH * t121 * t166;
    let t168 = mF * t40 * t41;
    let t169 = mF * t23 * t28;
    let t170 = t154 + cos_pitch * t124 + t13;
    let t171 = t155 * mU * t170;
    let t172 = sin_lean * t125;
    let t173 = t125 * mU * t172;
    let t174 = -sin_rider_lean;
    let t175 = cos_lam * sin_steer;
    let t176 = -sin_lam * sin_steer;
    let t177 = IUxz * t174;
    let t178 = cos_rider_lean * IUyy;
    let t179 = IUzz * t174;
    let t180 = cos_steer * IHyy;
    let t181 = IFxx * t175;
    let t182 = cos_steer * IFyy;
    let t183 = IFxx * t176;
    let t184 = IHxx * t175 + IHxz * t176;
    let t185 = IHzz * t176 + IHxz * t175;
    let t186 = t105 * t155 * mU;
    let t187 = t125 * mU * t100;
    let t188 = mB * t56 * t161;
    let t189 = cos_lean * (sin_pitch * t54 - cos_pitch * xB);
    let t190 = mB * t57 * t189;
    let t191 = mH * t68 * t166;
    let t192 = cos_lean
        * (sin_pitch * t59 - cos_pitch * xH
            + cos_lam
                * (sin_pitch * (sin_lam * cos_steer * t62 + sin_lam * t86)
                    + cos_pitch * t163
                    + cos_lam * (sin_pitch * t66 + cos_pitch * t140)));
    let t193 = mH * t69 * t192;
    let t194 = mF * t36 * t41;
    let t195 = mF * t43 * t45;
    let t196 = t84 * mU * t172;
    let t197 = cos_lean
        * (sin_pitch * (t13 + cos_rider_lean * t99 + t97) - cos_pitch * xU);
    let t198 = t85 * mU * t197;
    let t199 = mH * t104 * t164;
    let t200 = mH * t87 * t166;
    let t201 = mH * t89 * t192;
    let t202 = mF * t12 * t28;
    let t203 = mF * t39 * t41;
    let t204 = mF * t44 * t45;
    let t205 = t105 * mU * t170;
    let t206 = mU * t100 * t172;
    let t207 = mU * t102 * t197;
    Some(
        0.5 * IFyy * (front_wheel_rate * front_wheel_rate)
            + lean_rate
                * (0.5 * lean_rate
                    * (sin_pitch * (t46 + t47) + cos_pitch * (t51 + t52 + t53)
                        + mR
                            * ((cos_lean * rR) * (cos_lean * rR)
                                + (sin_lean * rR) * (sin_lean * rR)) + mB * (t56 * t56)
                        + mB * (t57 * t57) + mH * (t68 * t68) + mH * (t69 * t69)
                        + mF * (t36 * t36) + mF * (t43 * t43) + t70 * t49 + t42 * t71
                        + t72 * t76 + t42 * t77 + t75 * t78 + t79 * t72 + t80 * t75
                        + t81 * t82 + (t84 * t84) * mU + (t85 * t85) * mU)
                    + steer_rate
                        * (0.5
                            * (sin_lam * t76 + sin_lam * t79 + cos_lam * t78
                                + cos_lam * t80 + t88 + t90 + t91 + t92)
                            + 0.5
                                * (t88 + t90 + t91 + t92 + t72 * t93 + t75 * t94 + t72 * t95
                                    + t75 * t96))
                    + front_wheel_rate * (0.5 * IFyy * t42 + 0.5 * t71)
                    + rider_lean_rate
                        * (0.5 * (t101 + t103 + t51) + 0.5 * (t48 + t101 + t103 + t50)))
            + steer_rate
                * (0.5 * steer_rate
                    * (sin_lam * t93 + sin_lam * t95 + cos_lam * t94 + cos_lam * t96
                        + mH * (t104 * t104) + mH * (t87 * t87) + mH * (t89 * t89)
                        + mF * (t12 * t12) + mF * (t39 * t39) + mF * (t44 * t44))
                    + rear_wheel_rate * (mH * t104 * t13 + mF * t13 * t12))
            + rear_wheel_rate * t105 * t13 * mU * rider_lean_rate
            + yaw_rate
                * (lean_rate
                    * (0.5
                        * (sin_pitch * t108 + sin_pitch * t109 + cos_pitch * t113
                            + cos_pitch * t114 + cos_pitch * t115 + t118 + t122 + t123
                            + t126 + t72 * t128 + t42 * t129 + t75 * t131 + t72 * t132
                            + t42 * t133 + t75 * t134 + t81 * t136 + t49 * t137)
                        + 0.5
                            * (t118 + t122 + t123 + t126 + t51 * t107 + t70 * t111
                                + t52 * t107 + t46 * t106 + t71 * t31 + t76 * t127
                                + t77 * t31 + t78 * t130 + t53 * t107 + t47 * t106
                                + t79 * t127 + t80 * t130 + t82 * t135))
                    + steer_rate
                        * (0.5
                            * (sin_lam * t128 + sin_lam * t132 + cos_lam * t131
                                + cos_lam * t134 + t143 + t144 + t145 + t146)
                            + 0.5
                                * (t143 + t144 + t145 + t146 + t93 * t127 + t94 * t130
                                    + t95 * t127 + t96 * t130))
                    + rear_wheel_rate
                        * (0.5 * (t148 + t151 + t152 + t153 + t156 + t157)
                            + 0.5 * (t157 + t148 + t151 + t152 + t153 + t156))
                    + 0.5 * yaw_rate
                        * (sin_lean * (t158 + t157) + mR * (t147 * t147)
                            + mB * (t150 * t150) + mB * (t117 * t117)
                            + mH * (t142 * t142) + mH * (t121 * t121) + mF * (t40 * t40)
                            + mF * (t23 * t23) + t107 * t113 + t135 * t136 + t111 * t137
                            + t107 * t114 + t106 * t108 + t107 * t115 + t106 * t109
                            + t127 * t128 + t31 * t129 + t130 * t131 + t127 * t132
                            + t130 * t134 + t133 * t31 + (t155 * t155) * mU
                            + (t125 * t125) * mU)
                    + pitch_rate
                        * (0.5
                            * (cos_steer * t129 + cos_steer * t133 + t159 + t160 + t162
                                + t165 + t167 + t168 + t169 + t171 + t173 + t137 * t174
                                + t158 + t157 + t128 * t175 + t131 * t176 + t132 * t175
                                + t134 * t176 + cos_rider_lean * t136)
                            + 0.5
                                * (t157 + t158 + t159 + t160 + t162 + t165 + t167 + t168
                                    + t169 + t171 + t173 + t107 * t177 + t135 * t178
                                    + t111 * t179 + t31 * t180 + t127 * t181 + t31 * t182
                                    + t130 * t183 + t127 * t184 + t130 * t185))
                    + front_wheel_rate * (0.5 * IFyy * t31 + 0.5 * t129)
                    + rider_lean_rate
                        * (0.5 * (t186 + t187 + t113)
                            + 0.5 * (t186 + t187 + t110 + t112)))
            + pitch_rate
                * (0.5 * cos_steer * IFyy * front_wheel_rate
                    + lean_rate
                        * (0.5
                            * (cos_steer * t71 + cos_steer * t77 + t188 + t190 + t191
                                + t193 + t194 + t195 + t196 + t198 + t70 * t174 + t76 * t175
                                + t78 * t176 + t79 * t175 + t80 * t176
                                + cos_rider_lean * t82)
                            + 0.5
                                * (cos_pitch * t177 + t188 + t190 + t191 + t193 + t194
                                    + t195 + t196 + t198 + t72 * t181 + t42 * t182 + t75 * t183
                                    + t72 * t184 + t42 * t180 + t75 * t185 + t81 * t178
                                    + t49 * t179))
                    + steer_rate
                        * (0.5
                            * (sin_lam * t184 + sin_lam * t181 + cos_lam * t185
                                + cos_lam * t183 + t199 + t200 + t201 + t202 + t203 + t204)
                            + 0.5
                                * (t199 + t200 + t201 + t202 + t203 + t204 + t93 * t175
                                    + t94 * t176 + t95 * t175 + t96 * t176))
                    + rear_wheel_rate
                        * (mR * t13 * t13 + IRyy + mB * t13 * t149 + mH * t13 * t164
                            + mF * t13 * t28 + t13 * mU * t170)
                    + 0.5 * pitch_rate
                        * (cos_steer * (t180 + t182) + mR * (t13 * t13) + IRyy
                            + mB * (t149 * t149) + mB * (t161 * t161)
                            + mB * (t189 * t189) + IByy + mH * (t164 * t164)
                            + mH * (t166 * t166) + mH * (t192 * t192) + mF * (t28 * t28)
                            + mF * (t41 * t41) + mF * (t45 * t45) + t174 * t179
                            + t175 * t184 + t176 * t185 + t175 * t181 + t176 * t183
                            + cos_rider_lean * t178 + mU * (t170 * t170)
                            + mU * (t172 * t172) + mU * (t197 * t197))
                    + 0.5 * front_wheel_rate * t182
                    + rider_lean_rate
                        * (0.5 * (t205 + t177 + t206 + t207)
                            + 0.5 * (t205 + t206 + t207 + t177)))
            + 0.5 * (rear_wheel_rate * rear_wheel_rate)
                * (mR * (t13 * t13) + IRyy + mB * (t13 * t13) + mH * (t13 * t13)
                    + mF * (t13 * t13) + (t13 * t13) * mU)
            + 0.5 * (rider_lean_rate * rider_lean_rate)
                * (mU * (t100 * t100) + mU * (t102 * t102) + IUxx + (t105 * t105) * mU),
    )
}
/// The constrained wheels' contact heights (m), zero in contact.
#[allow(non_snake_case, clippy::all)]
pub fn contact_heights(p: &[f64; 36usize], q: &[f64; 7usize]) -> [f64; 1usize] {
    let [w, c, lam, _, rR, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, rF, _, _,
    _, _, _, _, _, _, _, _, _, _, _] = *p;
    let [_, lean, pitch, steer, _, _, _] = *q;
    let (sin_lam, cos_lam) = lam.sin_cos();
    let (sin_lean, cos_lean) = lean.sin_cos();
    let (sin_pitch, cos_pitch) = pitch.sin_cos();
    let (sin_steer, cos_steer) = steer.sin_cos();
    let t0 = cos_lam * cos_lam;
    let t1 = cos_steer * cos_steer;
    let t2 = 1.0
        / (1.0
            + cos_lean
                * (cos_lean
                    * (cos_pitch
                        * (-2.0 * sin_pitch * sin_lam * cos_lam
                            + cos_pitch * (-1.0 + 2.0 * t0)) - t0
                        + t1
                            * (1.0
                                + cos_pitch
                                    * (2.0 * sin_pitch * sin_lam * cos_lam
                                        + cos_pitch * (1.0 - 2.0 * t0)) + t0))
                    + cos_steer
                        * (-2.0 * sin_lean * sin_pitch * cos_lam * sin_steer
                            - 2.0 * sin_lean * cos_pitch * sin_lam * sin_steer)) - t1)
            .sqrt();
    let t3 = -t2;
    let t4 = cos_pitch * cos_pitch;
    let t5 = t1 * t2;
    [
        -sin_lean * cos_lam * sin_steer * c
            + cos_lean
                * (cos_lean * rF
                    * (cos_lam
                        * (cos_pitch
                            * (-2.0 * sin_pitch * sin_lam * t2
                                + 2.0 * sin_pitch * sin_lam * t1 * t2)
                            + cos_lam * (t3 + t4 * (2.0 * t2 - 2.0 * t1 * t2) + t5))
                        + t4 * (t3 + t5) + t5) - sin_pitch * w + cos_pitch * rR
                    + cos_lam
                        * (cos_pitch * (sin_lam * cos_steer * c - sin_lam * c)
                            + cos_lam * (sin_pitch * cos_steer * c - sin_pitch * c)) - rR
                    + rF
                        * (cos_pitch * cos_steer
                            * (-1.0 - 2.0 * sin_lean * sin_lam * sin_steer * t2)
                            + cos_lam
                                * (sin_pitch * sin_lam
                                    + cos_pitch * cos_lam * (-1.0 + cos_steer)
                                    + cos_steer
                                        * (-2.0 * sin_lean * sin_pitch * sin_steer * t2
                                            - sin_pitch * sin_lam))))
            + rF * (sin_lean * sin_lam * sin_steer + t2 - t1 * t2),
    ]
}
/// The constrained wheels' contact heights and their Jacobian in q.
#[allow(non_snake_case, clippy::all)]
pub fn contact(p: &[f64; 36usize], q: &[f64; 7usize]) -> Contact<1usize, 7usize> {
    let [w, c, lam, _, rR, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, rF, _, _,
    _, _, _, _, _, _, _, _, _, _, _] = *p;
    let [_, lean, pitch, steer, _, _, _] = *q;
    let (sin_lam, cos_lam) = lam.sin_cos();
    let (sin_lean, cos_lean) = lean.sin_cos();
    let (sin_pitch, cos_pitch) = pitch.sin_cos();
    let (sin_steer, cos_steer) = steer.sin_cos();
    let t0 = cos_lam * cos_lam;
    let t1 = cos_steer * cos_steer;
    let t2 = 1.0
        / (1.0
            + cos_lean
                * (cos_lean
                    * (cos_pitch
                        * (-2.0 * sin_pitch * sin_lam * cos_lam
                            + cos_pitch * (-1.0 + 2.0 * t0)) - t0
                        + t1
                            * (1.0
                                + cos_pitch
                                    * (2.0 * sin_pitch * sin_lam * cos_lam
                                        + cos_pitch * (1.0 - 2.0 * t0)) + t0))
                    + cos_steer
                        * (-2.0 * sin_lean * sin_pitch * cos_lam * sin_steer
                            - 2.0 * sin_lean * cos_pitch * sin_lam * sin_steer)) - t1)
            .sqrt();
    let t3 = -t2;
    let t4 = cos_pitch * cos_pitch;
    let t5 = t1 * t2;
    let t6 = 2.0 * sin_lean * t4;
    let t7 = -2.0 * sin_lean;
    let t8 = -2.0 * sin_lean * t4;
    let t9 = 4.0 * sin_lean * t4;
    let t10 = t2 * t2;
    let t11 = cos_pitch * cos_pitch * cos_pitch * cos_pitch;
    let t12 = -12.0 * sin_pitch * t4 * sin_steer;
    let t13 = cos_pitch * cos_pitch * cos_pitch;
    let t14 = 4.0 * sin_pitch * sin_steer;
    let t15 = 12.0 * sin_pitch * t4 * sin_steer;
    let t16 = -8.0 * sin_lean * sin_pitch * t4 * sin_lam;
    let t17 = cos_lam
        * (cos_pitch * (4.0 * sin_lean * sin_pitch * sin_lam + t16)
            + cos_lam * (sin_lean + t4 * (-8.0 * sin_lean + 8.0 * sin_lean * t4)));
    let t18 = 6.0 * sin_lean;
    let t19 = -8.0 * sin_lean * t4;
    let t20 = -6.0 * sin_lean;
    let t21 = -sin_lean;
    let t22 = t2 * t2 * t2;
    let t23 = cos_steer * cos_steer * cos_steer * cos_steer;
    let t24 = -8.0 * sin_pitch;
    let t25 = -4.0 * sin_pitch;
    let t26 = 8.0 * sin_pitch;
    let t27 = -8.0 * sin_lam;
    let t28 = 8.0 * sin_lam;
    let t29 = -4.0 * sin_lam;
    let t30 = -9.0 * sin_lean * sin_steer + 9.0 * sin_lean * sin_steer * t1;
    let t31 = 3.0 * sin_lean * sin_pitch * sin_lam * sin_steer
        - 3.0 * sin_lean * sin_pitch * sin_lam * sin_steer * t1;
    let t32 = 2.0 * sin_pitch;
    let t33 = 2.0 * sin_lam;
    let t34 = -sin_steer;
    let t35 = -8.0 * t4 * sin_steer;
    let t36 = -3.0 * sin_steer;
    let t37 = 6.0 * sin_steer;
    let t38 = -6.0 * sin_steer;
    let t39 = 4.0 * sin_lean * sin_pitch;
    let t40 = -2.0 * sin_steer;
    let t41 = 4.0 * t4 * sin_steer;
    let t42 = t1
        * (-4.0 * sin_lean * sin_pitch * cos_lam - 4.0 * sin_lean * cos_pitch * sin_lam);
    Contact {
        residual: [
            -sin_lean * cos_lam * sin_steer * c
                + cos_lean
                    * (cos_lean * rF
                        * (cos_lam
                            * (cos_pitch
                                * (-2.0 * sin_pitch * sin_lam * t2
                                    + 2.0 * sin_pitch * sin_lam * t1 * t2)
                                + cos_lam * (t3 + t4 * (2.0 * t2 - 2.0 * t1 * t2) + t5))
                            + t4 * (t3 + t5) + t5) - sin_pitch * w + cos_pitch * rR
                        + cos_lam
                            * (cos_pitch * (sin_lam * cos_steer * c - sin_lam * c)
                                + cos_lam * (sin_pitch * cos_steer * c - sin_pitch * c))
                        - rR
                        + rF
                            * (cos_pitch * cos_steer
                                * (-1.0 - 2.0 * sin_lean * sin_lam * sin_steer * t2)
                                + cos_lam
                                    * (sin_pitch * sin_lam
                                        + cos_pitch * cos_lam * (-1.0 + cos_steer)
                                        + cos_steer
                                            * (-2.0 * sin_lean * sin_pitch * sin_steer * t2
                                                - sin_pitch * sin_lam))))
                + rF * (sin_lean * sin_lam * sin_steer + t2 - t1 * t2),
        ],
        jacobian: [
            [
                0.0,
                -sin_lean * cos_pitch * rR + sin_lean * (sin_pitch * w + rR)
                    - cos_lean * cos_lam * sin_steer * c
                    + cos_lam * cos_steer
                        * (-sin_lean * sin_pitch * cos_lam * c
                            - sin_lean * cos_pitch * sin_lam * c)
                    + cos_lam
                        * (sin_lean * sin_pitch * cos_lam * c
                            + sin_lean * cos_pitch * sin_lam * c)
                    + rF
                        * (cos_lean * sin_lam * sin_steer
                            + cos_lam
                                * (-sin_lean * sin_pitch * sin_lam
                                    + sin_lean * cos_pitch * cos_lam)
                            + cos_steer
                                * (sin_lean * cos_pitch
                                    + cos_lam
                                        * (sin_lean * sin_pitch * sin_lam
                                            - sin_lean * cos_pitch * cos_lam))
                            + t2
                                * (cos_lean
                                    * (t6
                                        + cos_lean * cos_steer
                                            * (-4.0 * sin_pitch * cos_lam * sin_steer
                                                - 4.0 * cos_pitch * sin_lam * sin_steer)
                                        + cos_lam
                                            * (4.0 * sin_lean * sin_pitch * cos_pitch * sin_lam
                                                + cos_lam * (2.0 * sin_lean - 4.0 * sin_lean * t4))
                                        + t1
                                            * (t7 + t8
                                                + cos_lam
                                                    * (-4.0 * sin_lean * sin_pitch * cos_pitch * sin_lam
                                                        + cos_lam * (t7 + t9))))
                                    + cos_steer
                                        * (2.0 * sin_pitch * cos_lam * sin_steer
                                            + 2.0 * cos_pitch * sin_lam * sin_steer)
                                    + t10
                                        * (cos_lean
                                            * (-sin_lean * t4
                                                + cos_lean
                                                    * (cos_lean
                                                        * (sin_lean * t11
                                                            + cos_lean * cos_steer
                                                                * (cos_lam
                                                                    * (t12
                                                                        + cos_lam
                                                                            * (cos_pitch
                                                                                * (-12.0 * sin_lam * sin_steer
                                                                                    + 16.0 * t4 * sin_lam * sin_steer)
                                                                                + cos_lam
                                                                                    * (-4.0 * sin_pitch * sin_steer
                                                                                        + 16.0 * sin_pitch * t4 * sin_steer)))
                                                                    - 4.0 * t13 * sin_lam * sin_steer
                                                                    + t1
                                                                        * (cos_pitch
                                                                            * (4.0 * sin_lam * sin_steer
                                                                                + 4.0 * t4 * sin_lam * sin_steer)
                                                                            + cos_lam
                                                                                * (t14 + t15
                                                                                    + cos_lam
                                                                                        * (cos_pitch
                                                                                            * (12.0 * sin_lam * sin_steer
                                                                                                - 16.0 * t4 * sin_lam * sin_steer)
                                                                                            + cos_lam * (t14 - 16.0 * sin_pitch * t4 * sin_steer)))))
                                                            + cos_lam
                                                                * (4.0 * sin_lean * sin_pitch * t13 * sin_lam
                                                                    + cos_lam * (t17 + t4 * (t18 + t19)))
                                                            + t1
                                                                * (cos_lam
                                                                    * (cos_pitch
                                                                        * (-12.0 * sin_lean * sin_pitch * sin_lam + t16)
                                                                        + cos_lam
                                                                            * (t20 + 16.0 * sin_lean * t11
                                                                                + cos_lam
                                                                                    * (cos_pitch
                                                                                        * (-8.0 * sin_lean * sin_pitch * sin_lam
                                                                                            + 16.0 * sin_lean * sin_pitch * t4 * sin_lam)
                                                                                        + cos_lam
                                                                                            * (t7 + t4 * (16.0 * sin_lean - 16.0 * sin_lean * t4)))))
                                                                    + t4 * (t20 + t8)
                                                                    + t1
                                                                        * (sin_lean
                                                                            + cos_lam
                                                                                * (cos_pitch
                                                                                    * (12.0 * sin_lean * sin_pitch * sin_lam
                                                                                        + 4.0 * sin_lean * sin_pitch * t4 * sin_lam)
                                                                                    + cos_lam * (t18 + t17 + t4 * (t20 + t19)))
                                                                            + t4 * (t18 + sin_lean * t4))))
                                                        + cos_steer
                                                            * (cos_pitch
                                                                * (2.0 * sin_lam * sin_steer
                                                                    + 3.0 * t4 * sin_lam * sin_steer)
                                                                + cos_lam
                                                                    * (2.0 * sin_pitch * sin_steer
                                                                        + 9.0 * sin_pitch * t4 * sin_steer
                                                                        + cos_lam
                                                                            * (cos_pitch
                                                                                * (9.0 * sin_lam * sin_steer
                                                                                    - 12.0 * t4 * sin_lam * sin_steer)
                                                                                + cos_lam * (3.0 * sin_pitch * sin_steer + t12)))
                                                                + t1
                                                                    * (cos_pitch
                                                                        * (-5.0 * sin_lam * sin_steer
                                                                            - 3.0 * t4 * sin_lam * sin_steer)
                                                                        + cos_lam
                                                                            * (-5.0 * sin_pitch * sin_steer
                                                                                - 9.0 * sin_pitch * t4 * sin_steer
                                                                                + cos_lam
                                                                                    * (cos_pitch
                                                                                        * (-9.0 * sin_lam * sin_steer
                                                                                            + 12.0 * t4 * sin_lam * sin_steer)
                                                                                        + cos_lam * (-3.0 * sin_pitch * sin_steer + t15))))))
                                                + cos_lam
                                                    * (-2.0 * sin_lean * sin_pitch * cos_pitch * sin_lam
                                                        + cos_lam * (t21 + t6))
                                                + t1
                                                    * (sin_lean + t9
                                                        + cos_lam
                                                            * (8.0 * sin_lean * sin_pitch * cos_pitch * sin_lam
                                                                + cos_lam * (4.0 * sin_lean + t19))
                                                        + t1
                                                            * (t21 - 3.0 * sin_lean * t4
                                                                + cos_lam
                                                                    * (-6.0 * sin_lean * sin_pitch * cos_pitch * sin_lam
                                                                        + cos_lam * (-3.0 * sin_lean + 6.0 * sin_lean * t4)))))
                                            + cos_steer
                                                * (-sin_pitch * cos_lam * sin_steer
                                                    - cos_pitch * sin_lam * sin_steer
                                                    + t1
                                                        * (sin_pitch * cos_lam * sin_steer
                                                            + cos_pitch * sin_lam * sin_steer))))),
                cos_lean
                    * (cos_lean
                        * (cos_lean
                            * (cos_lean * rF * t22
                                * (cos_pitch
                                    * (t4
                                        * (sin_pitch + t1 * (-2.0 * sin_pitch + sin_pitch * t1))
                                        + t1 * (-3.0 * sin_pitch + 3.0 * sin_pitch * t1))
                                    + cos_lam
                                        * (cos_lam
                                            * (cos_pitch
                                                * (3.0 * sin_pitch - 3.0 * sin_pitch * t23
                                                    + t4
                                                        * (t24 + t1 * (16.0 * sin_pitch - 8.0 * sin_pitch * t1)))
                                                + cos_lam
                                                    * (cos_pitch * cos_lam
                                                        * (t25
                                                            + t4
                                                                * (t26 + t1 * (-16.0 * sin_pitch + 8.0 * sin_pitch * t1))
                                                            + t1 * (t26 - 4.0 * sin_pitch * t1)) + sin_lam
                                                        + t4
                                                            * (t27
                                                                + t4 * (t28 + t1 * (-16.0 * sin_lam + 8.0 * sin_lam * t1))
                                                                + t1 * (16.0 * sin_lam - 8.0 * sin_lam * t1))
                                                        + t1 * (-2.0 * sin_lam + sin_lam * t1)))
                                            + t4
                                                * (3.0 * sin_lam - 3.0 * sin_lam * t23
                                                    + t4 * (t29 + t1 * (t28 - 4.0 * sin_lam * t1)))
                                            + t1 * (-3.0 * sin_lam + 3.0 * sin_lam * t1)))
                                + rF * t22
                                    * (-sin_lean * sin_pitch * sin_lam * sin_steer
                                        * (cos_steer * cos_steer * cos_steer)
                                        + cos_lam
                                            * (cos_pitch
                                                * (cos_steer
                                                    * (6.0 * sin_lean * sin_steer
                                                        - 5.0 * sin_lean * sin_steer * t1) + t4 * cos_steer * t30)
                                                + cos_lam
                                                    * (cos_pitch * cos_lam
                                                        * (cos_steer * t30
                                                            + t4 * cos_steer
                                                                * (12.0 * sin_lean * sin_steer
                                                                    - 12.0 * sin_lean * sin_steer * t1)) + cos_steer * t31
                                                        + t4 * cos_steer
                                                            * (-12.0 * sin_lean * sin_pitch * sin_lam * sin_steer
                                                                + 12.0 * sin_lean * sin_pitch * sin_lam * sin_steer * t1)))
                                        + t4 * cos_steer * t31))
                            + rF * t2
                                * (cos_pitch * (t32 - 2.0 * sin_pitch * t1)
                                    + cos_lam
                                        * (cos_pitch * cos_lam * (t25 + 4.0 * sin_pitch * t1) + t33
                                            - 2.0 * sin_lam * t1 + t4 * (t29 + 4.0 * sin_lam * t1))
                                    + t10
                                        * (cos_pitch
                                            * (-sin_pitch
                                                + t1 * (4.0 * sin_pitch - 3.0 * sin_pitch * t1))
                                            + cos_lam
                                                * (cos_pitch * cos_lam
                                                    * (t32 + t1 * (t24 + 6.0 * sin_pitch * t1)) - sin_lam
                                                    + t4 * (t33 + t1 * (t27 + 6.0 * sin_lam * t1))
                                                    + t1 * (4.0 * sin_lam - 3.0 * sin_lam * t1)))))
                        - sin_pitch * rR - cos_pitch * w
                        + cos_lam
                            * (-sin_pitch * sin_lam * cos_steer * c
                                + sin_pitch * sin_lam * c
                                + cos_pitch * cos_lam * (cos_steer * c - c))
                        + rF
                            * (sin_pitch * cos_steer
                                + cos_lam
                                    * (cos_pitch * (sin_lam - sin_lam * cos_steer)
                                        + cos_lam * (sin_pitch - sin_pitch * cos_steer))
                                + t2
                                    * (2.0 * sin_lean * sin_pitch * sin_lam * sin_steer
                                        * cos_steer
                                        - 2.0 * sin_lean * cos_pitch * cos_lam * sin_steer
                                            * cos_steer
                                        + t10
                                            * (cos_pitch * cos_lam * cos_steer
                                                * (sin_lean * sin_steer - sin_lean * sin_steer * t1)
                                                + cos_steer
                                                    * (-sin_lean * sin_pitch * sin_lam * sin_steer
                                                        + sin_lean * sin_pitch * sin_lam * sin_steer * t1))))),
                -sin_lean * cos_lam * cos_steer * c
                    + cos_lean * cos_lam
                        * (-sin_pitch * cos_lam * sin_steer * c
                            - cos_pitch * sin_lam * sin_steer * c)
                    + rF
                        * (sin_lean * sin_lam * cos_steer
                            + cos_lean
                                * (cos_lean
                                    * (cos_lean
                                        * (cos_lean * cos_steer * t22
                                            * (cos_lam
                                                * (cos_pitch
                                                    * (-6.0 * sin_pitch * sin_lam * sin_steer
                                                        - 4.0 * sin_pitch * t4 * sin_lam * sin_steer)
                                                    + cos_lam
                                                        * (cos_lam
                                                            * (cos_pitch
                                                                * (-4.0 * sin_pitch * sin_lam * sin_steer
                                                                    + 8.0 * sin_pitch * t4 * sin_lam * sin_steer)
                                                                + cos_lam * (t34 + t4 * (8.0 * sin_steer + t35))) + t36
                                                            + 8.0 * t11 * sin_steer)) + t4 * (t36 - t4 * sin_steer)
                                                + t1
                                                    * (cos_lam
                                                        * (cos_pitch
                                                            * (12.0 * sin_pitch * sin_lam * sin_steer
                                                                + 4.0 * sin_pitch * t4 * sin_lam * sin_steer)
                                                            + cos_lam
                                                                * (cos_lam
                                                                    * (cos_pitch
                                                                        * (4.0 * sin_pitch * sin_lam * sin_steer
                                                                            - 8.0 * sin_pitch * t4 * sin_lam * sin_steer)
                                                                        + cos_lam
                                                                            * (sin_steer
                                                                                + t4 * (-8.0 * sin_steer + 8.0 * t4 * sin_steer))) + t37
                                                                    + t4 * (t38 + t35))) + sin_steer
                                                        + t4 * (t37 + t4 * sin_steer)))
                                            + t22
                                                * (sin_lean * t13 * sin_lam
                                                    + cos_lam
                                                        * (3.0 * sin_lean * sin_pitch * t4
                                                            + cos_lam
                                                                * (cos_pitch
                                                                    * (3.0 * sin_lean * sin_lam - 4.0 * sin_lean * t4 * sin_lam)
                                                                    + cos_lam
                                                                        * (sin_lean * sin_pitch - 4.0 * sin_lean * sin_pitch * t4)))
                                                    + t1
                                                        * (cos_pitch
                                                            * (-3.0 * sin_lean * sin_lam
                                                                - 5.0 * sin_lean * t4 * sin_lam)
                                                            + cos_lam
                                                                * (-3.0 * sin_lean * sin_pitch
                                                                    - 15.0 * sin_lean * sin_pitch * t4
                                                                    + cos_lam
                                                                        * (cos_pitch
                                                                            * (-15.0 * sin_lean * sin_lam
                                                                                + 20.0 * sin_lean * t4 * sin_lam)
                                                                            + cos_lam
                                                                                * (-5.0 * sin_lean * sin_pitch
                                                                                    + 20.0 * sin_lean * sin_pitch * t4)))
                                                            + t1
                                                                * (cos_pitch
                                                                    * (4.0 * sin_lean * sin_lam + 4.0 * sin_lean * t4 * sin_lam)
                                                                    + cos_lam
                                                                        * (t39 + 12.0 * sin_lean * sin_pitch * t4
                                                                            + cos_lam
                                                                                * (cos_pitch
                                                                                    * (12.0 * sin_lean * sin_lam
                                                                                        - 16.0 * sin_lean * t4 * sin_lam)
                                                                                    + cos_lam * (t39 - 16.0 * sin_lean * sin_pitch * t4)))))))
                                        + t2
                                            * (cos_steer
                                                * (cos_lam
                                                    * (-4.0 * sin_pitch * cos_pitch * sin_lam * sin_steer
                                                        + cos_lam * (t40 + t41)) + t40 - 2.0 * t4 * sin_steer)
                                                + cos_steer * t10
                                                    * (cos_lam
                                                        * (8.0 * sin_pitch * cos_pitch * sin_lam * sin_steer
                                                            + cos_lam * (4.0 * sin_steer + t35)) + sin_steer + t41
                                                        + t1
                                                            * (cos_lam
                                                                * (-12.0 * sin_pitch * cos_pitch * sin_lam * sin_steer
                                                                    + cos_lam * (t38 + 12.0 * t4 * sin_steer)) + t40
                                                                - 6.0 * t4 * sin_steer)))) + cos_pitch * sin_steer
                                    + cos_lam
                                        * (sin_pitch * sin_lam * sin_steer
                                            - cos_pitch * cos_lam * sin_steer)
                                    + t2
                                        * (2.0 * sin_lean * sin_pitch * cos_lam
                                            + 2.0 * sin_lean * cos_pitch * sin_lam + t42
                                            + t10
                                                * (-sin_lean * sin_pitch * cos_lam
                                                    - sin_lean * cos_pitch * sin_lam
                                                    + t1
                                                        * (5.0 * sin_lean * sin_pitch * cos_lam
                                                            + 5.0 * sin_lean * cos_pitch * sin_lam + t42))))
                            + t2
                                * (2.0 * sin_steer * cos_steer
                                    + cos_steer * t10 * (t34 + sin_steer * t1))),
                0.0,
                0.0,
                0.0,
            ],
        ],
    }
}
/// The potential energy of gravity and the joint springs (J).
#[allow(non_snake_case, clippy::all)]
pub fn potential_energy(p: &[f64; 36usize], q: &[f64; 7usize]) -> f64 {
    let [w, c, lam, g, rR, mR, _, _, xB, zB, mB, _, _, _, _, xH, zH, mH, _, _, _, _, rF,
    mF, _, _, mU, xU, zU, _, _, _, _, zP, kP, _] = *p;
    let [_, lean, pitch, steer, _, _, rider_lean] = *q;
    let (sin_lam, cos_lam) = lam.sin_cos();
    let (sin_lean, cos_lean) = lean.sin_cos();
    let (sin_pitch, cos_pitch) = pitch.sin_cos();
    let (sin_rider_lean, cos_rider_lean) = rider_lean.sin_cos();
    let (sin_steer, cos_steer) = steer.sin_cos();
    let t0 = cos_steer * rF * mF;
    let t1 = -cos_steer * c * mF + c * mF;
    let t2 = -xH;
    let t3 = cos_steer * (-w - c + xH) + w + c + t2;
    let t4 = -cos_steer * zH;
    g
        * (sin_lean * sin_lam * sin_steer * zH * mH
            - sin_lean * sin_lam * sin_steer * rF * mF
            + sin_lean * mU * (sin_rider_lean * zU - sin_rider_lean * zP)
            + cos_lean
                * (sin_pitch * (w * mF + xB * mB + mU * xU)
                    + cos_pitch
                        * (t0 - rR * mF + rR * (-mB - mU) - zB * mB
                            + mU * (-cos_rider_lean * zU + zP * (-1.0 + cos_rider_lean)))
                    + cos_lam
                        * (sin_pitch * sin_lam * (t0 - rF * mF)
                            + cos_pitch * sin_lam * t1
                            + cos_lam
                                * (sin_pitch * t1
                                    + cos_pitch * (-cos_steer * rF * mF + rF * mF)
                                    + mH * (sin_pitch * t3 + cos_pitch * (cos_steer * zH - zH)))
                            + mH
                                * (sin_pitch * sin_lam * (t4 + zH)
                                    + cos_pitch * sin_lam * t3)) + rR * mF + rR * (mR + mB + mU)
                    + mH * (sin_pitch * xH + cos_pitch * (t4 - rR) + rR))
            + cos_lam
                * (sin_lean * sin_steer * c * mF
                    + mH * (sin_lean * sin_steer * c + sin_lean * sin_steer * (w + t2))))
        + 0.5 * kP * (rider_lean * rider_lean)
}
/// The independent speeds of the steady motion at forward speed `v`.
#[allow(non_snake_case, clippy::all)]
pub fn steady_speeds(p: &[f64; 36usize], v: f64) -> [f64; 4usize] {
    let [_, _, _, _, rR, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _,
    _, _, _, _, _, _, _, _, _, _] = *p;
    [0.0, 0.0, 0.0, -(1.0 / rR) * v]
}
/// Every body's mass centre, then every wheel's centre, relative to the root wheel's
/// contact point in heading axes (m).
#[allow(non_snake_case, clippy::all)]
pub fn positions(p: &[f64; 36usize], q: &[f64; 7usize]) -> [[f64; 3]; 5usize] {
    let [w, c, lam, _, rR, _, _, _, xB, zB, _, _, _, _, _, xH, zH, _, _, _, _, _, rF, _,
    _, _, _, xU, zU, _, _, _, _, zP, _, _] = *p;
    let [_, lean, pitch, steer, _, _, rider_lean] = *q;
    let (sin_lam, cos_lam) = lam.sin_cos();
    let (sin_lean, cos_lean) = lean.sin_cos();
    let (sin_pitch, cos_pitch) = pitch.sin_cos();
    let (sin_rider_lean, cos_rider_lean) = rider_lean.sin_cos();
    let (sin_steer, cos_steer) = steer.sin_cos();
    let t0 = -rR;
    let t1 = rR + zB;
    let t2 = cos_steer * zH;
    let t3 = t2 + rR;
    let t4 = -xH;
    let t5 = w + c + t4;
    let t6 = -w;
    let t7 = -c;
    let t8 = t6 + t7 + xH;
    let t9 = -cos_steer * zH;
    let t10 = t9 + zH;
    let t11 = cos_steer * t8 + w + c + t4;
    let t12 = t2 - zH;
    let t13 = cos_steer * t5 + t6 + t7 + xH;
    let t14 = -cos_steer * rF + rR;
    let t15 = cos_steer * rF;
    let t16 = -cos_steer * c + c;
    let t17 = -1.0 + cos_steer;
    let t18 = 1.0 - cos_steer;
    let t19 = cos_steer * c + t7;
    [
        [
            sin_pitch * (rR + cos_rider_lean * (zU - zP) + zP) + cos_pitch * xU,
            sin_lean
                * (sin_pitch * xU
                    + cos_pitch
                        * (t0 - cos_rider_lean * zU + zP * (-1.0 + cos_rider_lean)) + rR)
                - cos_lean * sin_rider_lean * zU + cos_lean * sin_rider_lean * zP,
            -sin_lean * sin_rider_lean * zU + sin_lean * sin_rider_lean * zP
                + cos_lean
                    * (-sin_pitch * xU
                        + cos_pitch
                            * (rR + cos_rider_lean * zU + zP * (1.0 - cos_rider_lean))
                        + t0),
        ],
        [
            sin_pitch * t1 + cos_pitch * xB,
            sin_lean * (sin_pitch * xB + cos_pitch * (t0 - zB) + rR),
            cos_lean * (-sin_pitch * xB + cos_pitch * t1 + t0),
        ],
        [
            sin_pitch * t3 + cos_pitch * xH
                + cos_lam
                    * (sin_pitch * (sin_lam * cos_steer * t5 + sin_lam * t8)
                        + cos_pitch * (-sin_lam * cos_steer * zH + sin_lam * zH)
                        + cos_lam * (sin_pitch * t10 + cos_pitch * t11)),
            sin_lean
                * (sin_pitch * xH + cos_pitch * (t9 + t0)
                    + cos_lam
                        * (sin_pitch * sin_lam * t10 + cos_pitch * sin_lam * t11
                            + cos_lam * (sin_pitch * t11 + cos_pitch * t12)) + rR)
                - cos_lean * sin_lam * sin_steer * zH
                + cos_lam
                    * (-cos_lean * sin_steer * w - cos_lean * sin_steer * c
                        + cos_lean * sin_steer * xH),
            -sin_lean * sin_lam * sin_steer * zH
                + cos_lean
                    * (-sin_pitch * xH + cos_pitch * t3
                        + cos_lam
                            * (sin_pitch * sin_lam * t12 + cos_pitch * sin_lam * t13
                                + cos_lam * (sin_pitch * t13 + cos_pitch * t10)) + t0)
                + cos_lam
                    * (-sin_lean * sin_steer * w - sin_lean * sin_steer * c
                        + sin_lean * sin_steer * xH),
        ],
        [0.0, sin_lean * rR, -cos_lean * rR],
        [
            sin_pitch * t14 + cos_pitch * w
                + cos_lam
                    * (sin_pitch * (sin_lam * cos_steer * c - sin_lam * c)
                        + cos_pitch * (sin_lam * cos_steer * rF - sin_lam * rF)
                        + cos_lam * (sin_pitch * (t15 - rF) + cos_pitch * t16)),
            sin_lean
                * (sin_pitch * w + cos_pitch * (t15 + t0)
                    + cos_lam
                        * (sin_pitch * sin_lam * rF * t17 + cos_pitch * sin_lam * t16
                            + cos_lam * (sin_pitch * t16 + cos_pitch * rF * t18)) + rR)
                + cos_lean * sin_lam * sin_steer * rF
                - cos_lean * cos_lam * sin_steer * c,
            sin_lean * sin_lam * sin_steer * rF - sin_lean * cos_lam * sin_steer * c
                + cos_lean
                    * (-sin_pitch * w + cos_pitch * t14
                        + cos_lam
                            * (sin_pitch * sin_lam * rF * t18 + cos_pitch * sin_lam * t19
                                + cos_lam * (sin_pitch * t19 + cos_pitch * rF * t17)) + t0),
        ],
    ]
}
fn canonical_into<S: Scalar>(p: &[S], out: &mut [S]) {
    canonical::<S>(p.try_into().expect("one value per parameter")).write_row_major(out);
}
fn velocity_constraints_into<S: Scalar>(p: &[S], q: &[S], out: &mut [S]) {
    let a = velocity_constraints::<
        S,
    >(
        p.try_into().expect("one value per parameter"),
        q.try_into().expect("one value per coordinate"),
    );
    out[..3usize * 7usize].copy_from_slice(a.as_flattened());
}
fn dynamics_into<S: Scalar>(p: &[S], q: &[S], u: &[S], inputs: &[S], out: &mut [S]) {
    dynamics::<
        S,
    >(
            p.try_into().expect("one value per parameter"),
            q.try_into().expect("one value per coordinate"),
            u.try_into().expect("one value per speed"),
            inputs.try_into().expect("one value per input"),
        )
        .write_into(out);
}
fn motion_into(
    p: &[f64],
    q: &[f64],
    independent_speeds: &[f64],
    inputs: &[f64],
    dependent_speeds: &mut dyn FnMut(&[f64], &mut [f64]) -> bool,
    out: &mut [f64],
) -> bool {
    let solved = motion(
        p.try_into().expect("one value per parameter"),
        q.try_into().expect("one value per coordinate"),
        independent_speeds.try_into().expect("one value per independent speed"),
        inputs.try_into().expect("one value per input"),
        fixed_size_speeds(dependent_speeds),
    );
    solved.map(|d| d.write_into(out)).is_some()
}
fn kinetic_energy_of(
    p: &[f64],
    q: &[f64],
    independent_speeds: &[f64],
    dependent_speeds: &mut dyn FnMut(&[f64], &mut [f64]) -> bool,
) -> Option<f64> {
    kinetic_energy(
        p.try_into().expect("one value per parameter"),
        q.try_into().expect("one value per coordinate"),
        independent_speeds.try_into().expect("one value per independent speed"),
        fixed_size_speeds(dependent_speeds),
    )
}
fn contact_heights_into(p: &[f64], q: &[f64], out: &mut [f64]) {
    let heights = contact_heights(
        p.try_into().expect("one value per parameter"),
        q.try_into().expect("one value per coordinate"),
    );
    out[..1usize].copy_from_slice(&heights);
}
fn contact_into(p: &[f64], q: &[f64], out: &mut [f64]) {
    contact(
            p.try_into().expect("one value per parameter"),
            q.try_into().expect("one value per coordinate"),
        )
        .write_into(out);
}
fn potential_energy_of(p: &[f64], q: &[f64]) -> f64 {
    potential_energy(
        p.try_into().expect("one value per parameter"),
        q.try_into().expect("one value per coordinate"),
    )
}
fn positions_into(p: &[f64], q: &[f64], out: &mut [f64]) {
    let x = positions(
        p.try_into().expect("one value per parameter"),
        q.try_into().expect("one value per coordinate"),
    );
    for (slot, value) in out.iter_mut().zip(x.iter().flatten()) {
        *slot = *value;
    }
}
fn steady_speeds_into(p: &[f64], v: f64, out: &mut [f64]) {
    for (slot, value) in out
        .iter_mut()
        .zip(steady_speeds(p.try_into().expect("one value per parameter"), v))
    {
        *slot = value;
    }
}
/// This model's entry in [`crate::MODELS`].
pub const MODEL: crate::Model = crate::Model {
    name: NAME,
    description: DESCRIPTION,
    parameters: &PARAMETERS,
    gravity: GRAVITY,
    bodies: &BODIES,
    wheels: &WHEELS,
    joint_springs: &JOINT_SPRINGS,
    roles: ROLES,
    coordinates: &CANONICAL_COORDINATES,
    canonical_into: canonical_into::<f64>,
    canonical_dual_into: canonical_into::<Dual>,
    nonlinear: Nonlinear {
        coordinates: &COORDINATES,
        speeds: &SPEEDS,
        independent_speeds: 4usize,
        inputs: &INPUTS,
        constraints: 3usize,
        holonomic: 1usize,
        velocity_constraints_into: velocity_constraints_into::<f64>,
        dynamics_into: dynamics_into::<f64>,
        velocity_constraints_dual_into: velocity_constraints_into::<Dual>,
        dynamics_dual_into: dynamics_into::<Dual>,
        motion_into,
        kinetic_energy: kinetic_energy_of,
        contact_heights_into,
        contact_into,
        potential_energy: potential_energy_of,
        steady_speeds_into,
        positions_into,
        down: 2usize,
    },
};
