//! The `whipple` model's evaluators, generated from `model-spec/models/whipple.toml`. Do not edit by hand.
//!
//! Regenerate with `cargo run -p bikedyn-codegen --release`.
//!
//! spec-sha256: 32d815d5d1c78aeb087cdf74ed67cd27cbd9813965f75a128e6355a3e4815433
//!
//! canonical form: 97 additions, 163 multiplications, 4 divisions, 0 square roots, 2 trigonometric calls
//!
//! velocity constraints: 114 additions, 235 multiplications, 1 divisions, 1 square roots, 8 trigonometric calls
//!
//! mass matrix, forcing, constraint rate, contact velocity: 783 additions, 1374 multiplications, 2 divisions, 1 square roots, 10 trigonometric calls
//!
//! velocity constraints and motion in one pass: 800 additions, 1392 multiplications, 2 divisions, 1 square roots, 10 trigonometric calls
//!
//! velocity constraints and kinetic energy in one pass: 444 additions, 764 multiplications, 1 divisions, 1 square roots, 8 trigonometric calls
//!
//! contact heights and their Jacobian: 301 additions, 791 multiplications, 1 divisions, 1 square roots, 8 trigonometric calls
//!
//! contact heights: 38 additions, 81 multiplications, 1 divisions, 1 square roots, 8 trigonometric calls
//!
//! potential energy: 36 additions, 59 multiplications, 0 divisions, 0 square roots, 8 trigonometric calls
//!
//! positions: 78 additions, 126 multiplications, 0 divisions, 0 square roots, 8 trigonometric calls
use crate::{
    Body, Canonical, Contact, Coordinate, Dual, Dynamics, Input, JointSpring,
    MissingParameter, Nonlinear, Parameter, ParameterSource, Role, Roles, Scalar, Wheel,
    fixed_size_speeds,
};
pub const NAME: &str = "whipple";
pub const DESCRIPTION: &str = "Whipple bicycle (Meijaard et al. 2007 benchmark): rear wheel, rear frame with rigid rider, front frame, front wheel";
/// Parameters in the order the evaluators take them (`p`).
#[allow(clippy::approx_constant)]
pub const PARAMETERS: [Parameter; 26usize] = [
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
        meaning: "rear frame and rider mass",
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
];
/// The canonical coordinates q, in matrix order.
pub const CANONICAL_COORDINATES: [&str; 2usize] = ["lean", "steer"];
/// Every coordinate, in the order the nonlinear evaluators take them (`q`).
pub const COORDINATES: [Coordinate; 6usize] = [
    Coordinate {
        name: "yaw",
        meaning: "heading of the rear frame, about the downward vertical (rad)",
        role: Role::Ignorable,
        speed: 3usize,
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
        speed: 4usize,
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
        speed: 2usize,
        wheel: true,
    },
    Coordinate {
        name: "front_wheel_angle",
        meaning: "front wheel rotation relative to the front frame (rad)",
        role: Role::Ignorable,
        speed: 5usize,
        wheel: true,
    },
];
/// Every speed, independent then dependent (`u`).
pub const SPEEDS: [&str; 6usize] = [
    "lean_rate",
    "steer_rate",
    "rear_wheel_rate",
    "yaw_rate",
    "pitch_rate",
    "front_wheel_rate",
];
/// The inputs (`inputs`).
pub const INPUTS: [Input; 2usize] = [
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
];
/// The parameter holding the gravitational acceleration.
pub const GRAVITY: &str = "g";
/// The rigid bodies other than the wheels.
pub const BODIES: [Body; 2usize] = [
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
pub const JOINT_SPRINGS: [JointSpring; 0usize] = [];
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
    /// rear frame and rider mass (kg)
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
}
impl Parameters {
    /// From values in [`PARAMETERS`] order.
    pub fn from_array(p: &[f64; 26usize]) -> Self {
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
        }
    }
    /// The values in [`PARAMETERS`] order.
    pub fn to_array(&self) -> [f64; 26usize] {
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
        })
    }
    /// The canonical matrices for these parameters.
    pub fn canonical(&self) -> Canonical<2usize> {
        canonical(&self.to_array())
    }
}
/// The canonical matrices M, C0, C1, K0, K2, Ks for one parameter set, on f64 or dual
/// numbers.
#[allow(non_snake_case, clippy::all)]
pub fn canonical<S: Scalar>(p: &[S; 26usize]) -> Canonical<2usize, S> {
    let [w, c, lam, _, rR, mR, IRxx, IRyy, xB, zB, mB, IBxx, _, IBzz, IBxz, xH, zH, mH,
    IHxx, _, IHzz, IHxz, rF, mF, IFxx, IFyy] = *p;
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
    let t9 = sin_lam * (IHxx + IFxx + t3) + sin_lam * t0 * mH
        + cos_lam
            * (w * zH * mH + c * (zH * mH * t5 + t6 + t7 + t8) - xH * zH * mH + IHxz);
    let t10 = S::constant(1.0) / (w * w);
    let t11 = t10 * xH;
    let t12 = t10 * IRxx;
    let t13 = t10 * IBzz;
    let t14 = t10 * IHzz;
    let t15 = t10 * IFxx;
    let t16 = t10 * (xB * xB) * mB;
    let t17 = xH * xH;
    let t18 = t4 * rF * mF;
    let t19 = S::constant(1.0) / rR;
    let t20 = S::constant(1.0) / rF;
    let t21 = t4 * t20 * IFyy;
    let t22 = t4 * rR * mR - t4 * zB * mB - t4 * zH * mH + t18 + t4 * t19 * IRyy + t21;
    let t23 = rF * mF;
    let t24 = -t4 + t11;
    let t25 = t4 * xH;
    let t26 = -sin_lam * t4 * zH * mH;
    let t27 = zH * mH;
    let t28 = -rF * mF;
    let t29 = w + c * t5 - xH;
    let t30 = sin_lam * zH * mH - sin_lam * rF * mF
        + cos_lam * (mH * t29 - t4 * c * xB * mB);
    Canonical {
        m: [
            [IRxx + IBxx + IHxx + IFxx + (rR * rR) * mR + (zB * zB) * mB + t1 + t3, t9],
            [
                t9,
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
                                            * (S::constant(1.0) + xH * (-S::constant(2.0) * t4 + t11))
                                            + t12 + t13 + t14 + t15 + t16)
                                        + xH * mH * (-S::constant(4.0) + S::constant(2.0) * t4 * xH)
                                        + S::constant(2.0) * t4 * IHzz
                                        + S::constant(2.0) * t4 * IFxx) + mH * (t17 - t0) - IHxx
                                + IHzz - t2 * mF)
                        + c
                            * (S::constant(2.0) * sin_lam * t4 * IHxz
                                + mH
                                    * (S::constant(2.0) * sin_lam * zH
                                        - S::constant(2.0) * sin_lam * t4 * xH * zH))) + IHxx + IFxx
                    + t1 + t3,
            ],
        ],
        c0: [[S::constant(0.0), S::constant(0.0)], [S::constant(0.0), S::constant(0.0)]],
        c1: [
            [
                S::constant(0.0),
                cos_lam * (c * t22 + t23 + t6 + t7 - t4 * xH * zH * mH + t8 + t20 * IFyy),
            ],
            [
                cos_lam * (c * (-t4 * t19 * IRyy - t4 * t20 * IFyy) - t20 * IFyy),
                cos_lam
                    * (sin_lam * (t23 + t8) - sin_lam * t4 * xH * zH * mH
                        + cos_lam
                            * (c
                                * (c * (mH * t24 + t10 * xB * mB)
                                    + mH * (-S::constant(1.0) + t10 * t17) + t12 + t13 + t14
                                    + t15 + t16) + xH * mH * (-S::constant(1.0) + t25)
                                + t4 * IHzz + t4 * IFxx)
                        + c * (t26 + sin_lam * t4 * rF * mF)),
            ],
        ],
        k0: [
            [-rR * mR + zB * mB + t27 + t28, t30],
            [
                t30,
                cos_lam
                    * (sin_lam * mH * t29 - sin_lam * t4 * c * xB * mB
                        + cos_lam * (-zH * mH + t23)) + t27 + t28,
            ],
        ],
        k2: [
            [S::constant(0.0), cos_lam * t22],
            [
                S::constant(0.0),
                cos_lam
                    * (sin_lam * (t18 + t21) + t26
                        + cos_lam
                            * (mH * (-S::constant(1.0) + c * t24 + t25)
                                + t10 * c * xB * mB)),
            ],
        ],
        ks: [[S::constant(0.0), S::constant(0.0)], [S::constant(0.0), S::constant(0.0)]],
    }
}
/// The velocity constraints' matrix A(q): A u = 0, on f64 or dual numbers.
#[allow(non_snake_case, clippy::all)]
pub fn velocity_constraints<S: Scalar>(
    p: &[S; 26usize],
    q: &[S; 6usize],
) -> [[S; 6usize]; 3usize] {
    let [w, c, lam, _, rR, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, rF, _, _, _,
    ] = *p;
    let [_, lean, pitch, steer, _, _] = *q;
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
    p: &[S; 26usize],
    q: &[S; 6usize],
    u: &[S; 6usize],
    inputs: &[S; 2usize],
) -> Dynamics<6usize, 3usize, S> {
    let [w, c, lam, g, rR, mR, IRxx, IRyy, xB, zB, mB, IBxx, IByy, IBzz, IBxz, xH, zH,
    mH, IHxx, IHyy, IHzz, IHxz, rF, mF, IFxx, IFyy] = *p;
    let [yaw, lean, pitch, steer, _, _] = *q;
    let [lean_rate, steer_rate, rear_wheel_rate, yaw_rate, pitch_rate, front_wheel_rate,
    ] = *u;
    let [lean_torque, steer_torque] = *inputs;
    let (sin_lam, cos_lam) = lam.sin_cos();
    let (sin_lean, cos_lean) = lean.sin_cos();
    let (sin_pitch, cos_pitch) = pitch.sin_cos();
    let (sin_steer, cos_steer) = steer.sin_cos();
    let (sin_yaw, cos_yaw) = yaw.sin_cos();
    let t0 = sin_pitch * IBzz + cos_pitch * IBxz;
    let t1 = sin_pitch * IRxx;
    let t2 = sin_pitch * IBxz + cos_pitch * IBxx;
    let t3 = cos_pitch * IRxx;
    let t4 = cos_lean * rR;
    let t5 = sin_lean * rR;
    let t6 = sin_pitch * xB;
    let t7 = -rR;
    let t8 = t7 - zB;
    let t9 = cos_pitch * t8;
    let t10 = t6 + t9 + rR;
    let t11 = cos_lean * t10;
    let t12 = sin_lean * t10;
    let t13 = -cos_steer * zH;
    let t14 = t13 + t7;
    let t15 = t13 + zH;
    let t16 = -w;
    let t17 = -c;
    let t18 = t16 + t17 + xH;
    let t19 = -xH;
    let t20 = cos_steer * t18 + w + c + t19;
    let t21 = cos_steer * zH;
    let t22 = t21 - zH;
    let t23 = cos_lam
        * (sin_pitch * sin_lam * t15 + cos_pitch * sin_lam * t20
            + cos_lam * (sin_pitch * t20 + cos_pitch * t22));
    let t24 = sin_pitch * xH + cos_pitch * t14 + t23 + rR;
    let t25 = sin_lean * sin_lam * sin_steer * zH + cos_lean * t24
        + cos_lam
            * (sin_lean * sin_steer * w + sin_lean * sin_steer * c
                - sin_lean * sin_steer * xH);
    let t26 = -cos_lean * sin_lam * sin_steer * zH;
    let t27 = cos_lam
        * (-cos_lean * sin_steer * w - cos_lean * sin_steer * c
            + cos_lean * sin_steer * xH);
    let t28 = sin_lean * t24 + t26 + t27;
    let t29 = cos_steer * rF;
    let t30 = t29 + t7;
    let t31 = -S::constant(1.0) + cos_steer;
    let t32 = sin_pitch * sin_lam * rF * t31;
    let t33 = -cos_steer * c + c;
    let t34 = S::constant(1.0) - cos_steer;
    let t35 = cos_pitch * rF * t34;
    let t36 = sin_pitch * w + cos_pitch * t30
        + cos_lam * (t32 + cos_pitch * sin_lam * t33 + cos_lam * (sin_pitch * t33 + t35))
        + rR;
    let t37 = -sin_lean * sin_lam * sin_steer * rF + sin_lean * cos_lam * sin_steer * c
        + cos_lean * t36;
    let t38 = cos_lean * sin_lam * sin_steer * rF;
    let t39 = -cos_lean * cos_lam * sin_steer * c;
    let t40 = sin_lean * t36 + t38 + t39;
    let t41 = cos_pitch
        + cos_lam * (sin_pitch * sin_lam * t34 + cos_pitch * cos_lam * t31);
    let t42 = sin_pitch * cos_steer;
    let t43 = sin_pitch * cos_lam * t34;
    let t44 = cos_pitch * sin_lam;
    let t45 = -cos_pitch * sin_lam * cos_steer;
    let t46 = t42 + cos_lam * (t43 + t44 + t45);
    let t47 = IHxx * t41 + IHxz * t46;
    let t48 = sin_pitch * sin_lam - cos_pitch * cos_lam;
    let t49 = sin_steer * t48;
    let t50 = IHyy * t49;
    let t51 = IHzz * t46 + IHxz * t41;
    let t52 = IFyy * t49;
    let t53 = IFxx * t41;
    let t54 = IFxx * t46;
    let t55 = w + c + t19;
    let t56 = sin_pitch * t55;
    let t57 = sin_lean * cos_pitch * sin_steer * zH - cos_lean * sin_lam * cos_steer * zH
        + cos_lam
            * (sin_lean * cos_lam * sin_steer * (t56 - cos_pitch * zH)
                + sin_lean * sin_steer
                    * (sin_pitch * sin_lam * zH + cos_pitch * sin_lam * t55)
                + cos_lean * cos_steer * t18);
    let t58 = sin_pitch * t18;
    let t59 = -sin_lean * sin_lam * cos_steer * zH
        - cos_lean * cos_pitch * sin_steer * zH
        + cos_lam
            * (sin_lean * cos_steer * t18
                + cos_lean * cos_lam * sin_steer * (t58 + cos_pitch * zH)
                + cos_lean * sin_steer
                    * (-sin_pitch * sin_lam * zH + cos_pitch * sin_lam * t18));
    let t60 = mH * (t25 * t57 + t28 * t59);
    let t61 = sin_pitch * c;
    let t62 = sin_lean
        * (-cos_pitch * sin_steer * rF
            + cos_lam
                * (cos_lam * sin_steer * (t61 + cos_pitch * rF)
                    + sin_steer * (-sin_pitch * sin_lam * rF + cos_pitch * sin_lam * c)))
        + cos_lean * sin_lam * cos_steer * rF - cos_lean * cos_lam * cos_steer * c;
    let t63 = -sin_pitch * c;
    let t64 = sin_lean * sin_lam * cos_steer * rF - sin_lean * cos_lam * cos_steer * c
        + cos_lean
            * (cos_pitch * sin_steer * rF
                + cos_lam
                    * (cos_lam * sin_steer * (t63 - cos_pitch * rF)
                        + sin_steer
                            * (sin_pitch * sin_lam * rF - cos_pitch * sin_lam * c)));
    let t65 = mF * (t37 * t62 + t40 * t64);
    let t66 = sin_lam * IHxx + cos_lam * IHxz;
    let t67 = sin_lam * IHxz + cos_lam * IHzz;
    let t68 = sin_lam * IFxx;
    let t69 = cos_lam * IFxx;
    let t70 = cos_lean * cos_pitch;
    let t71 = -cos_lean * sin_pitch;
    let t72 = IBzz * t70 + IBxz * t71;
    let t73 = IRxx * t70;
    let t74 = IBxx * t71 + IBxz * t70;
    let t75 = IRxx * t71;
    let t76 = rR + zB;
    let t77 = sin_pitch * t76 + cos_pitch * xB;
    let t78 = mB * t11 * t77;
    let t79 = t21 + rR;
    let t80 = sin_lam * cos_steer * t55 + sin_lam * t18;
    let t81 = cos_lam
        * (sin_pitch * t80 + cos_pitch * (-sin_lam * cos_steer * zH + sin_lam * zH)
            + cos_lam * (sin_pitch * t15 + cos_pitch * t20));
    let t82 = sin_pitch * t79 + cos_pitch * xH + t81;
    let t83 = mH * t25 * t82;
    let t84 = -cos_steer * rF;
    let t85 = t84 + rR;
    let t86 = sin_lam * cos_steer * c - sin_lam * c;
    let t87 = t29 - rF;
    let t88 = cos_lam
        * (sin_pitch * t86 + cos_pitch * (sin_lam * cos_steer * rF - sin_lam * rF)
            + cos_lam * (sin_pitch * t87 + cos_pitch * t33));
    let t89 = sin_pitch * t85 + cos_pitch * w + t88;
    let t90 = mF * t37 * t89;
    let t91 = -sin_pitch;
    let t92 = sin_lean * cos_lam * sin_steer
        + cos_lean * (t91 + cos_lam * (t43 + cos_pitch * sin_lam * t34));
    let t93 = -sin_lean * sin_lam * sin_steer
        + cos_lean
            * (cos_pitch * cos_steer
                + cos_lam * (cos_pitch * cos_lam * t34 + sin_lam * (t91 + t42)));
    let t94 = IHxx * t92 + IHxz * t93;
    let t95 = sin_lean * cos_steer;
    let t96 = sin_pitch * cos_lam + t44;
    let t97 = t95 + cos_lean * sin_steer * t96;
    let t98 = IHyy * t97;
    let t99 = IHzz * t93 + IHxz * t92;
    let t100 = IFxx * t92;
    let t101 = IFyy * t97;
    let t102 = IFxx * t93;
    let t103 = sin_lean * t77;
    let t104 = cos_lean * (sin_pitch * t8 - cos_pitch * xB);
    let t105 = mB * (t11 * t103 + t12 * t104);
    let t106 = sin_lean * t82;
    let t107 = sin_lam * cos_steer * zH - sin_lam * zH;
    let t108 = cos_steer * t55 + t16 + t17 + xH;
    let t109 = cos_lean
        * (sin_pitch * t14 - cos_pitch * xH
            + cos_lam
                * (sin_pitch * (sin_lam * cos_steer * t18 + sin_lam * t55)
                    + cos_pitch * t107
                    + cos_lam * (sin_pitch * t22 + cos_pitch * t108)));
    let t110 = mH * (t25 * t106 + t28 * t109);
    let t111 = sin_lean * t89;
    let t112 = -sin_lam * cos_steer * rF + sin_lam * rF;
    let t113 = cos_steer * c + t17;
    let t114 = cos_lean
        * (sin_pitch * t30 - cos_pitch * w
            + cos_lam
                * (sin_pitch * (-sin_lam * cos_steer * c + sin_lam * c)
                    + cos_pitch * t112
                    + cos_lam * (sin_pitch * (t84 + rF) + cos_pitch * t113)));
    let t115 = mF * (t37 * t111 + t40 * t114);
    let t116 = cos_lam * sin_steer;
    let t117 = -sin_lam * sin_steer;
    let t118 = IHxx * t116 + IHxz * t117;
    let t119 = cos_steer * IHyy;
    let t120 = IHzz * t117 + IHxz * t116;
    let t121 = IFxx * t116;
    let t122 = cos_steer * IFyy;
    let t123 = IFxx * t117;
    let t124 = sin_steer
        * (-sin_pitch * zH
            + cos_lam
                * (sin_pitch * sin_lam * t18 + cos_pitch * sin_lam * zH
                    + cos_lam * (sin_pitch * zH + cos_pitch * t55)));
    let t125 = sin_steer
        * (sin_pitch * rF
            + cos_lam
                * (-sin_pitch * sin_lam * c - cos_pitch * sin_lam * rF
                    + cos_lam * (-sin_pitch * rF + cos_pitch * c)));
    let t126 = mH * t124 * t7 + mF * t7 * t125;
    let t127 = -sin_pitch * xH;
    let t128 = cos_pitch * t79;
    let t129 = cos_lam * (sin_pitch * t108 + cos_pitch * t15);
    let t130 = cos_lam * (sin_pitch * sin_lam * t22 + cos_pitch * sin_lam * t108 + t129);
    let t131 = sin_lean * (t127 + t128 + t130 + t7) + cos_lean * sin_lam * sin_steer * zH
        + cos_lam
            * (cos_lean * sin_steer * w + cos_lean * sin_steer * c
                - cos_lean * sin_steer * xH);
    let t132 = mH * (t124 * t131 + t57 * t82);
    let t133 = -sin_pitch * w;
    let t134 = cos_pitch * t85;
    let t135 = sin_pitch * sin_lam * rF * t34;
    let t136 = sin_pitch * t113;
    let t137 = cos_pitch * rF * t31;
    let t138 = sin_lean
        * (t133 + t134
            + cos_lam * (t135 + cos_pitch * sin_lam * t113 + cos_lam * (t136 + t137))
            + t7) - cos_lean * sin_lam * sin_steer * rF
        + cos_lean * cos_lam * sin_steer * c;
    let t139 = mF * (t138 * t125 + t89 * t62);
    let t140 = t127 + t128 + cos_lam * (sin_pitch * t107 + cos_pitch * t80 + t129) + t7;
    let t141 = mH * (t124 * t140 + t57 * t106 + t59 * t109);
    let t142 = t133 + t134
        + cos_lam
            * (sin_pitch * t112 + cos_pitch * t86 + cos_lam * (t136 + cos_pitch * t87))
        + t7;
    let t143 = mF * (t142 * t125 + t111 * t62 + t114 * t64);
    let t144 = -sin_lean * rR;
    let t145 = mR * t7 * t144;
    let t146 = -sin_pitch * xB;
    let t147 = cos_pitch * t76;
    let t148 = t146 + t147 + t7;
    let t149 = sin_lean * t148;
    let t150 = mB * t7 * t149;
    let t151 = mH * t7 * t131;
    let t152 = mF * t7 * t138;
    let t153 = sin_lean * IRyy;
    let t154 = mR * t7 * t7 + IRyy + mB * t7 * t148 + mH * t7 * t140 + mF * t7 * t142;
    let t155 = sin_lean * IByy;
    let t156 = mR * t144 * t7;
    let t157 = mB * (t149 * t148 + t77 * t103);
    let t158 = mH * (t131 * t140 + t82 * t106);
    let t159 = mF * (t138 * t142 + t89 * t111);
    let t160 = -sin_lean * yaw_rate;
    let t161 = -cos_lean * sin_pitch * yaw_rate * pitch_rate
        + cos_pitch * lean_rate * (t160 + pitch_rate);
    let t162 = sin_lean * yaw_rate;
    let t163 = -pitch_rate;
    let t164 = -cos_lean * cos_pitch * yaw_rate * pitch_rate
        + sin_pitch * lean_rate * (t162 + t163);
    let t165 = -cos_lean * sin_pitch * yaw_rate;
    let t166 = cos_pitch * lean_rate;
    let t167 = t165 + t166;
    let t168 = t162 + pitch_rate;
    let t169 = IByy * t168;
    let t170 = cos_lean * cos_pitch * yaw_rate;
    let t171 = sin_pitch * lean_rate;
    let t172 = t170 + t171;
    let t173 = IBxx * t167 + IBxz * t172;
    let t174 = IBzz * t161 + IBxz * t164 + t167 * t169 - t168 * t173;
    let t175 = IRyy * (t162 + rear_wheel_rate + pitch_rate);
    let t176 = IRxx * t167;
    let t177 = IRxx * t161 + t167 * t175 - t168 * t176;
    let t178 = IBzz * t172 + IBxz * t167;
    let t179 = IBxx * t164 + IBxz * t161 + t168 * t178 - t172 * t169;
    let t180 = IRxx * t172;
    let t181 = IRxx * t164 + t168 * t180 - t172 * t175;
    let t182 = sin_lean * (t6 + t9);
    let t183 = cos_lean * pitch_rate;
    let t184 = lean_rate * t182 - t77 * t183;
    let t185 = lean_rate * lean_rate;
    let t186 = t160 - rear_wheel_rate + t163;
    let t187 = rR * (-sin_lean * t185 + yaw_rate * t186);
    let t188 = cos_lean * lean_rate * pitch_rate;
    let t189 = cos_lean * (t146 + t147);
    let t190 = -cos_lean * yaw_rate * pitch_rate;
    let t191 = sin_lean * pitch_rate;
    let t192 = t191 + yaw_rate;
    let t193 = -t182 * t192 + t189 * t183;
    let t194 = -mB * (-lean_rate * t184 + t187 + t77 * t188 - t189 * t190 + t192 * t193);
    let t195 = -lean_rate * t189 + t77 * t192;
    let t196 = cos_lean * rR * t185;
    let t197 = -sin_lean * pitch_rate;
    let t198 = lean_rate * (t197 + yaw_rate);
    let t199 = mB
        * (g - (lean_rate * t195 + t196 - t77 * t198 + t182 * t190 - t183 * t193));
    let t200 = w + c;
    let t201 = sin_lean * (sin_pitch * t200 - cos_pitch * rR);
    let t202 = sin_pitch * rR + cos_pitch * t200;
    let t203 = lean_rate * t201 - t202 * t183;
    let t204 = cos_lean * (sin_pitch * (t16 + t17) + cos_pitch * rR);
    let t205 = -t201 * t192 + t204 * t183;
    let t206 = -lean_rate * t203 + t187 + t202 * t188 - t204 * t190 + t192 * t205;
    let t207 = sin_pitch * cos_steer * zH + cos_pitch * t18 + t81;
    let t208 = -sin_pitch * cos_lam - cos_pitch * sin_lam;
    let t209 = t188
        + steer_rate * (sin_lean * lean_rate * t48 + cos_lean * pitch_rate * t208);
    let t210 = -sin_lean * sin_lam * sin_steer * zH
        + cos_lean * (t56 + cos_pitch * cos_steer * zH + t130)
        + cos_lam
            * (-sin_lean * sin_steer * w - sin_lean * sin_steer * c
                + sin_lean * sin_steer * xH);
    let t211 = -sin_pitch * sin_lam + cos_pitch * cos_lam;
    let t212 = t190 + steer_rate * (sin_lean * yaw_rate * t211 + pitch_rate * t211);
    let t213 = lean_rate + steer_rate * t96;
    let t214 = sin_lean * steer_rate * t48 + t183;
    let t215 = sin_lean * (t58 - cos_pitch * cos_steer * zH + t23) + t26 + t27;
    let t216 = -t207 * t214 + t215 * t213;
    let t217 = t191 + cos_lean * steer_rate * t211 + yaw_rate;
    let t218 = -t215 * t217 + t210 * t214;
    let t219 = -mH * (t206 + t207 * t209 - t210 * t212 - t213 * t216 + t217 * t218);
    let t220 = -lean_rate * t204 + t202 * t192;
    let t221 = lean_rate * t220 + t196 - t202 * t198 + t201 * t190 - t183 * t205;
    let t222 = sin_pitch * cos_lam * pitch_rate + cos_pitch * sin_lam * pitch_rate;
    let t223 = sin_lean * t222;
    let t224 = t198
        + steer_rate
            * (t223 + sin_pitch * cos_lam * yaw_rate + cos_pitch * sin_lam * yaw_rate
                + lean_rate
                    * (cos_lean * sin_pitch * sin_lam - cos_lean * cos_pitch * cos_lam));
    let t225 = t207 * t217 - t210 * t213;
    let t226 = mH * (g - (t221 - t207 * t224 + t215 * t212 + t213 * t225 - t214 * t218));
    let t227 = -sin_lean + t95;
    let t228 = -sin_pitch * lean_rate * pitch_rate
        + cos_lam
            * (cos_lam
                * (lean_rate
                    * (sin_pitch * pitch_rate * t34 - cos_pitch * sin_steer * steer_rate)
                    + yaw_rate
                        * (cos_lean * sin_pitch * sin_steer * steer_rate
                            + cos_lean * cos_pitch * pitch_rate * t34
                            + sin_pitch * lean_rate * t227))
                + cos_steer * steer_rate * pitch_rate
                + lean_rate
                    * (sin_pitch * sin_lam * sin_steer * steer_rate
                        + cos_pitch * sin_lam * pitch_rate * t34)
                + yaw_rate
                    * (sin_lean * cos_steer * steer_rate
                        + cos_lean * sin_pitch * sin_lam * pitch_rate * t31
                        + cos_lean * cos_pitch * sin_lam * sin_steer * steer_rate
                        + lean_rate
                            * (cos_lean * sin_steer + cos_pitch * sin_lam * t227)))
        + yaw_rate
            * (sin_lean * sin_pitch * lean_rate - cos_lean * cos_pitch * pitch_rate);
    let t229 = -sin_lam * cos_steer * steer_rate * pitch_rate
        + cos_lam
            * (cos_lam
                * (lean_rate
                    * (sin_pitch * sin_steer * steer_rate
                        + cos_pitch * (-cos_steer * pitch_rate + pitch_rate))
                    + yaw_rate
                        * (cos_lean * sin_pitch * cos_steer * pitch_rate
                            - cos_lean * sin_pitch * pitch_rate
                            + cos_lean * cos_pitch * sin_steer * steer_rate
                            + cos_pitch * lean_rate * t227))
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
    let t230 = sin_lean * cos_steer * yaw_rate;
    let t231 = sin_steer
        * (cos_lean * yaw_rate * t96 + sin_pitch * sin_lam * lean_rate
            - cos_pitch * cos_lam * lean_rate);
    let t232 = cos_steer * pitch_rate;
    let t233 = t230 + t231 + t232;
    let t234 = sin_lam * (-sin_lean * sin_steer * yaw_rate - sin_steer * pitch_rate)
        + cos_lam
            * (sin_lam
                * (t165 + t166
                    + cos_steer
                        * (cos_lean * sin_pitch * yaw_rate - cos_pitch * lean_rate))
                + cos_lam
                    * (t170 + t171
                        + cos_steer
                            * (-cos_lean * cos_pitch * yaw_rate - sin_pitch * lean_rate))
                + steer_rate) + cos_steer * t172;
    let t235 = sin_lam * steer_rate;
    let t236 = t165 + t166 + t235
        + cos_lam
            * (sin_pitch * sin_lam * lean_rate * t34
                + cos_lam
                    * (cos_lean * sin_pitch * yaw_rate * t34
                        + cos_pitch * lean_rate * t31) + sin_steer * pitch_rate
                + yaw_rate
                    * (sin_lean * sin_steer + cos_lean * cos_pitch * sin_lam * t34));
    let t237 = IHzz * t234 + IHxz * t236;
    let t238 = IHyy * t233;
    let t239 = IHxx * t228 + IHxz * t229 + t233 * t237 - t234 * t238;
    let t240 = -sin_pitch * sin_lam * pitch_rate;
    let t241 = cos_pitch * cos_lam * pitch_rate;
    let t242 = sin_pitch * sin_lam * cos_steer - cos_pitch * cos_lam * cos_steer;
    let t243 = sin_pitch * cos_lam * cos_steer + cos_pitch * sin_lam * cos_steer;
    let t244 = sin_steer
        * (lean_rate * t222 - steer_rate * pitch_rate
            + yaw_rate
                * (-sin_lean * steer_rate + cos_lean * (t240 + t241)
                    + lean_rate
                        * (-sin_lean * sin_pitch * cos_lam
                            - sin_lean * cos_pitch * sin_lam)))
        + lean_rate * steer_rate * t242
        + yaw_rate * (cos_lean * cos_steer * lean_rate + cos_lean * steer_rate * t243);
    let t245 = IHxx * t236 + IHxz * t234;
    let t246 = IHyy * t244 - t236 * t237 + t234 * t245;
    let t247 = IHzz * t229 + IHxz * t228 + t236 * t238 - t233 * t245;
    let t248 = -sin_pitch * cos_steer * rF - cos_pitch * c + t88;
    let t249 = sin_lean * sin_lam * sin_steer * rF - sin_lean * cos_lam * sin_steer * c
        + cos_lean
            * (t61 - cos_pitch * cos_steer * rF
                + cos_lam
                    * (t135 + cos_pitch * sin_lam * c * t31
                        + cos_lam * (sin_pitch * c * t31 + t137)));
    let t250 = sin_lean
        * (t63 + cos_pitch * cos_steer * rF
            + cos_lam
                * (t32 + cos_pitch * sin_lam * c * t34
                    + cos_lam * (sin_pitch * c * t34 + t35))) + t38 + t39;
    let t251 = -t248 * t214 + t250 * t213;
    let t252 = -t250 * t217 + t249 * t214;
    let t253 = t206 + t248 * t209 - t249 * t212 - t213 * t251 + t217 * t252;
    let t254 = -mF * t253;
    let t255 = t248 * t217 - t249 * t213;
    let t256 = t221 - t248 * t224 + t250 * t212 + t213 * t255 - t214 * t252;
    let t257 = mF * (g - t256);
    let t258 = IFxx * t234;
    let t259 = IFyy * (t230 + t231 + t232 + front_wheel_rate);
    let t260 = IFxx * t228 + t233 * t258 - t234 * t259;
    let t261 = IFxx * t236;
    let t262 = IFyy * t244 - t236 * t258 + t234 * t261;
    let t263 = IFxx * t229 + t236 * t259 - t233 * t261;
    let t264 = -S::constant(2.0) * cos_lean * rR * lean_rate * yaw_rate;
    let t265 = t264 - t201 * t188 + t204 * t198 + t183 * t203 - t192 * t220;
    let t266 = -mH * (t265 - t215 * t209 + t210 * t224 + t214 * t216 - t217 * t225);
    let t267 = t265 - t250 * t209 + t249 * t224 + t214 * t251 - t217 * t255;
    let t268 = -mF * t267;
    let t269 = -mB * (t264 - t182 * t188 + t189 * t198 + t183 * t184 - t192 * t195);
    let t270 = -mR * t264;
    let t271 = cos_lean * lean_rate * yaw_rate;
    let t272 = -(IRyy * t271 - t167 * t180 + t172 * t176);
    let t273 = -(IByy * t271 - t167 * t178 + t172 * t173);
    let t274 = -t262;
    let t275 = cos_lam * cos_lam;
    let t276 = cos_pitch
        * (-S::constant(2.0) * sin_pitch * sin_lam * cos_lam
            + cos_pitch * (-S::constant(1.0) + S::constant(2.0) * t275));
    let t277 = -t275;
    let t278 = cos_steer * cos_steer;
    let t279 = cos_pitch
        * (S::constant(2.0) * sin_pitch * sin_lam * cos_lam
            + cos_pitch * (S::constant(1.0) - S::constant(2.0) * t275));
    let t280 = S::constant(1.0)
        + cos_lean
            * (cos_lean * (t276 + t277 + t278 * (S::constant(1.0) + t279 + t275))
                + cos_steer
                    * (-S::constant(2.0) * sin_lean * sin_pitch * cos_lam * sin_steer
                        - S::constant(2.0) * sin_lean * cos_pitch * sin_lam * sin_steer))
        - t278;
    let t281 = S::constant(1.0) / t280.sqrt();
    let t282 = sin_pitch * cos_lam * sin_steer + cos_pitch * sin_lam * sin_steer;
    let t283 = sin_lean * cos_steer * front_wheel_rate + t191
        + cos_lean
            * (-sin_pitch * sin_lam * steer_rate + cos_pitch * cos_lam * steer_rate
                + front_wheel_rate * t282) + yaw_rate;
    let t284 = sin_lean * sin_steer * t208 + cos_lean * cos_steer;
    let t285 = -cos_lean * pitch_rate * t49 + lean_rate * t284
        + steer_rate * (sin_lean * t49 * t211 + t284 * t96);
    let t286 = t283 * t284 * t285;
    let t287 = -sin_pitch * cos_lam * sin_steer - cos_pitch * sin_lam * sin_steer;
    let t288 = sin_lean
        * (sin_pitch * sin_lam * steer_rate - cos_pitch * cos_lam * steer_rate
            + front_wheel_rate * t287) + cos_lean * cos_steer * front_wheel_rate + t183;
    let t289 = -lean_rate * t97 + steer_rate * (cos_lean * t49 * t211 + t97 * t208)
        + t49 * t192;
    let t290 = t281 * t281;
    let t291 = rF * t281
        * (cos_lean
            * (sin_lean * (t279 + t275 + t278 * (-S::constant(1.0) + t276 + t277))
                + cos_lean * cos_steer
                    * (-S::constant(2.0) * sin_pitch * cos_lam * sin_steer
                        - S::constant(2.0) * cos_pitch * sin_lam * sin_steer))
            + cos_steer * t282);
    let t292 = sin_lean * lean_rate * steer_rate * t48
        + cos_lean
            * (lean_rate * pitch_rate
                + steer_rate
                    * (-sin_pitch * cos_lam * pitch_rate
                        - cos_pitch * sin_lam * pitch_rate)
                + front_wheel_rate
                    * (-sin_pitch * sin_lam * sin_steer * pitch_rate
                        + cos_pitch * cos_lam * sin_steer * pitch_rate
                        + cos_steer * lean_rate + steer_rate * t243))
        + front_wheel_rate
            * (-sin_lean * sin_steer * steer_rate + sin_lean * lean_rate * t287);
    let t293 = rF * t281 * t280;
    let t294 = -sin_lean * lean_rate * pitch_rate + lean_rate * yaw_rate
        + steer_rate
            * (t223 + sin_pitch * (cos_lean * sin_lam * lean_rate + cos_lam * yaw_rate)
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
                    * (sin_lean * (-sin_pitch * cos_lam * cos_steer + t45)
                        - cos_lean * sin_steer));
    let t295 = -t283 * t49 * t285;
    let t296 = sin_pitch
        * (sin_lam * sin_steer * front_wheel_rate + cos_lam * steer_rate)
        + cos_pitch * (t235 - cos_lam * sin_steer * front_wheel_rate) + lean_rate;
    let t297 = cos_lean * pitch_rate * t97
        + steer_rate * (sin_lean * t97 * t48 + cos_lean * t284 * t48)
        + t284 * (t197 - yaw_rate);
    let t298 = rF * t281
        * (-sin_lean * sin_pitch * sin_lam * sin_steer * cos_steer
            + sin_lean * cos_pitch * cos_lam * sin_steer * cos_steer
            + cos_lean
                * (cos_pitch
                    * (t91 + sin_pitch * t278
                        + cos_pitch * cos_lam
                            * (S::constant(2.0) * sin_lam
                                - S::constant(2.0) * sin_lam * t278)
                        + t275
                            * (S::constant(2.0) * sin_pitch
                                - S::constant(2.0) * sin_pitch * t278))
                    + cos_lam * (-sin_lam + sin_lam * t278)));
    let t299 = t190
        + steer_rate
            * (t240 + t241
                + yaw_rate
                    * (-sin_lean * sin_pitch * sin_lam + sin_lean * cos_pitch * cos_lam))
        + front_wheel_rate
            * (sin_pitch * cos_lam * sin_steer * pitch_rate
                + cos_pitch * sin_lam * sin_steer * pitch_rate + steer_rate * t242
                + yaw_rate
                    * (sin_lean * sin_pitch * cos_lam * sin_steer
                        + sin_lean * cos_pitch * sin_lam * sin_steer
                        - cos_lean * cos_steer));
    let t300 = -t296 * t284 + t288 * t49;
    let t301 = S::constant(1.0) / cos_lean;
    let t302 = -sin_lean * lean_rate;
    let t303 = cos_lean * lean_rate;
    let t304 = t301 * t301;
    let t305 = cos_lean * cos_lean;
    let t306 = -cos_lean * yaw_rate;
    Dynamics {
        mass_matrix: [
            [
                sin_pitch * (t0 + t1) + cos_pitch * (t2 + t3) + mR * (t4 * t4 + t5 * t5)
                    + mB * (t11 * t11 + t12 * t12) + mH * (t25 * t25 + t28 * t28)
                    + mF * (t37 * t37 + t40 * t40) + t41 * t47 + t49 * t50 + t46 * t51
                    + t49 * t52 + t53 * t41 + t54 * t46,
                t60 + t65 + t41 * t66 + t46 * t67 + t41 * t68 + t46 * t69,
                S::constant(0.0),
                sin_pitch * (t72 + t73) + cos_pitch * (t74 + t75) + t78 + t83 + t90
                    + t41 * t94 + t49 * t98 + t46 * t99 + t100 * t41 + t101 * t49
                    + t102 * t46,
                t105 + t110 + t115 + t41 * t118 + t49 * t119 + t46 * t120 + t121 * t41
                    + t122 * t49 + t123 * t46,
                t52,
            ],
            [
                sin_lam * (t47 + t53) + cos_lam * (t51 + t54) + t60 + t65,
                sin_lam * (t66 + t68) + cos_lam * (t67 + t69)
                    + mH * (t124 * t124 + t57 * t57 + t59 * t59)
                    + mF * (t125 * t125 + t62 * t62 + t64 * t64),
                t126,
                sin_lam * (t94 + t100) + cos_lam * (t99 + t102) + t132 + t139,
                sin_lam * (t118 + t121) + cos_lam * (t120 + t123) + t141 + t143,
                S::constant(0.0),
            ],
            [
                S::constant(0.0),
                t126,
                mR * (t7 * t7) + IRyy + mB * (t7 * t7) + mH * (t7 * t7) + mF * (t7 * t7),
                t145 + t150 + t151 + t152 + t153,
                t154,
                S::constant(0.0),
            ],
            [
                t78 + t83 + t90 + t2 * t71 + t0 * t70 + t47 * t92 + t50 * t97 + t51 * t93
                    + t3 * t71 + t1 * t70 + t52 * t97 + t53 * t92 + t54 * t93,
                t132 + t139 + t66 * t92 + t67 * t93 + t92 * t68 + t93 * t69,
                t153 + t145 + t150 + t151 + t152,
                sin_lean * (t155 + t153) + mR * (t144 * t144)
                    + mB * (t149 * t149 + t77 * t77) + mH * (t131 * t131 + t82 * t82)
                    + mF * (t138 * t138 + t89 * t89) + t71 * t74 + t70 * t72 + t92 * t94
                    + t97 * t98 + t93 * t99 + t71 * t75 + t70 * t73 + t92 * t100
                    + t93 * t102 + t101 * t97,
                sin_lean * (IRyy + IByy) + t156 + t157 + t158 + t159 + t92 * t118
                    + t97 * t119 + t93 * t120 + t122 * t97 + t92 * t121 + t93 * t123,
                t101,
            ],
            [
                cos_steer * (t50 + t52) + t105 + t110 + t115 + t47 * t116 + t51 * t117
                    + t53 * t116 + t54 * t117,
                t141 + t143 + t66 * t116 + t67 * t117 + t116 * t68 + t117 * t69,
                t154,
                cos_steer * (t98 + t101) + t156 + t157 + t158 + t159 + t155 + t94 * t116
                    + t99 * t117 + t153 + t100 * t116 + t102 * t117,
                cos_steer * (t119 + t122) + mR * (t7 * t7) + IRyy
                    + mB * (t148 * t148 + t103 * t103 + t104 * t104) + IByy
                    + mH * (t140 * t140 + t106 * t106 + t109 * t109)
                    + mF * (t142 * t142 + t111 * t111 + t114 * t114) + t116 * t118
                    + t117 * t120 + t116 * t121 + t117 * t123,
                t122,
            ],
            [t52, S::constant(0.0), S::constant(0.0), t101, t122, IFyy],
        ],
        forcing: [
            sin_pitch * (-t174 - t177) + cos_pitch * (-t179 - t181) + lean_torque
                + t11 * t194 + t12 * t199 + t25 * t219 + t28 * t226 - t41 * t239
                - t49 * t246 - t46 * t247 + t4 * (-mR * t187) + t5 * (mR * (g - t196))
                + t37 * t254 + t40 * t257 - t260 * t41 - t262 * t49 - t263 * t46,
            sin_lam * (-t239 - t260) + cos_lam * (-t247 - t263) + steer_torque
                + t124 * t266 + t57 * t219 + t59 * t226 + t268 * t125 + t254 * t62
                + t257 * t64,
            t7 * t269 + t7 * t266 + t7 * t270 + t272 + t7 * t268,
            sin_lean * (t273 + t272) + t149 * t269 + t77 * t194 - t71 * t179 - t70 * t174
                + t131 * t266 + t82 * t219 - t92 * t239 - t97 * t246 - t93 * t247
                + t144 * t270 - t71 * t181 - t70 * t177 + t138 * t268 + t89 * t254
                - t92 * t260 - t93 * t263 - t262 * t97,
            cos_steer * (-t246 + t274) + t148 * t269 + t103 * t194 + t104 * t199 + t273
                + t140 * t266 + t106 * t219 + t109 * t226 - t116 * t239 - t117 * t247
                + t7 * t270 + t272 + t142 * t268 + t111 * t254 + t114 * t257
                - t260 * t116 - t263 * t117,
            t274,
        ],
        constraint_bias: [
            rF * t281
                * (t286 + t97 * (-S::constant(2.0) * t288 * t285 + t283 * t289)
                    + t290 * t97 * (t288 * t285 + t97 * (-t288 * t97 * t285 + t286)))
                + t267 - t291 * t292 + t293 * t294,
            rF * t281
                * (t295 + t97 * (S::constant(2.0) * t296 * t285 - t283 * t297)
                    + t290 * t97 * (-t296 * t285 + t97 * (t296 * t97 * t285 + t295)))
                + t253 + t298 * t292 - t293 * t299,
            rF * t281
                * (t97 * (-t296 * t289 + t288 * t297) + t285 * t300
                    + t290 * (t97 * t97) * t285 * t300) + t256 - t298 * t294
                + t291 * t299,
        ],
        contact_velocity: [
            rR
                * (sin_yaw
                    * (-cos_lean * lean_rate
                        + t301
                            * (sin_lean * t302 + cos_lean * t303
                                + cos_lean * t304 * (t303 - t305 * t303)))
                    - cos_yaw * sin_lean * t306 * t301 + cos_yaw * t186),
            rR
                * (-sin_yaw * sin_lean * t306 * t301 + sin_yaw * t186
                    + cos_yaw
                        * (t303
                            + t301
                                * (-sin_lean * t302 - cos_lean * t303
                                    + cos_lean * t304 * (-t303 + t305 * t303)))),
            sin_lean * rR * (lean_rate + t303 * t301 * (-S::constant(2.0) + t305 * t304)),
        ],
    }
}
/// The velocity constraints and the unconstrained equations in one pass, sharing their
/// sines, cosines and intermediates: A(q), then the dependent speeds that
/// `dependent_speeds` gives for it (`None` ends the evaluation with `None`), then M, f,
/// b and the root contact velocity as [`dynamics`] gives them at all the speeds.
#[allow(non_snake_case, clippy::all)]
pub fn motion(
    p: &[f64; 26usize],
    q: &[f64; 6usize],
    independent_speeds: &[f64; 3usize],
    inputs: &[f64; 2usize],
    dependent_speeds: impl FnOnce(&[[f64; 6usize]; 3usize]) -> Option<[f64; 3usize]>,
) -> Option<Dynamics<6usize, 3usize>> {
    let [w, c, lam, g, rR, mR, IRxx, IRyy, xB, zB, mB, IBxx, IByy, IBzz, IBxz, xH, zH,
    mH, IHxx, IHyy, IHzz, IHxz, rF, mF, IFxx, IFyy] = *p;
    let [yaw, lean, pitch, steer, _, _] = *q;
    let [lean_rate, steer_rate, rear_wheel_rate] = *independent_speeds;
    let [lean_torque, steer_torque] = *inputs;
    let (sin_lam, cos_lam) = lam.sin_cos();
    let (sin_lean, cos_lean) = lean.sin_cos();
    let (sin_pitch, cos_pitch) = pitch.sin_cos();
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
                t15,
                -t8 + t27,
                -sin_lean * t8 + cos_lean * t11 + t32,
                -t8 * t36 + t11 * t38,
            ],
            [
                -t11 + t44,
                t46 * t10 - t11 * t35 + t48,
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
                -cos_lean * t46 + t58,
                -t46 * t38 + t8 * t52,
            ],
        ],
    )?;
    let t59 = sin_pitch * IBzz + cos_pitch * IBxz;
    let t60 = sin_pitch * IRxx;
    let t61 = sin_pitch * IBxz + cos_pitch * IBxx;
    let t62 = cos_pitch * IRxx;
    let t63 = cos_lean * rR;
    let t64 = sin_lean * rR;
    let t65 = sin_pitch * xB;
    let t66 = t15 - zB;
    let t67 = cos_pitch * t66;
    let t68 = t65 + t67 + rR;
    let t69 = cos_lean * t68;
    let t70 = sin_lean * t68;
    let t71 = -cos_steer * zH;
    let t72 = t71 + t15;
    let t73 = t71 + zH;
    let t74 = -w;
    let t75 = t74 + t22 + xH;
    let t76 = -xH;
    let t77 = cos_steer * t75 + w + c + t76;
    let t78 = cos_steer * zH;
    let t79 = t78 - zH;
    let t80 = cos_lam
        * (sin_pitch * sin_lam * t73 + cos_pitch * sin_lam * t77
            + cos_lam * (sin_pitch * t77 + cos_pitch * t79));
    let t81 = sin_pitch * xH + cos_pitch * t72 + t80 + rR;
    let t82 = sin_lean * sin_lam * sin_steer * zH + cos_lean * t81
        + cos_lam
            * (sin_lean * sin_steer * w + sin_lean * sin_steer * c
                - sin_lean * sin_steer * xH);
    let t83 = -cos_lean * sin_lam * sin_steer * zH;
    let t84 = cos_lam
        * (-cos_lean * sin_steer * w - cos_lean * sin_steer * c
            + cos_lean * sin_steer * xH);
    let t85 = sin_lean * t81 + t83 + t84;
    let t86 = cos_pitch
        + cos_lam * (sin_pitch * sin_lam * t20 + cos_pitch * cos_lam * t25);
    let t87 = sin_pitch * cos_steer;
    let t88 = sin_pitch * cos_lam * t20;
    let t89 = -cos_pitch * sin_lam * cos_steer;
    let t90 = t87 + cos_lam * (t88 + t34 + t89);
    let t91 = IHxx * t86 + IHxz * t90;
    let t92 = IHyy * t52;
    let t93 = IHzz * t90 + IHxz * t86;
    let t94 = IFyy * t52;
    let t95 = IFxx * t86;
    let t96 = IFxx * t90;
    let t97 = w + c + t76;
    let t98 = sin_pitch * t97;
    let t99 = sin_lean * cos_pitch * sin_steer * zH - cos_lean * sin_lam * cos_steer * zH
        + cos_lam
            * (sin_lean * cos_lam * sin_steer * (t98 - cos_pitch * zH)
                + sin_lean * sin_steer
                    * (sin_pitch * sin_lam * zH + cos_pitch * sin_lam * t97)
                + cos_lean * cos_steer * t75);
    let t100 = sin_pitch * t75;
    let t101 = -sin_lean * sin_lam * cos_steer * zH
        - cos_lean * cos_pitch * sin_steer * zH
        + cos_lam
            * (sin_lean * cos_steer * t75
                + cos_lean * cos_lam * sin_steer * (t100 + cos_pitch * zH)
                + cos_lean * sin_steer
                    * (-sin_pitch * sin_lam * zH + cos_pitch * sin_lam * t75));
    let t102 = mH * (t82 * t99 + t85 * t101);
    let t103 = mF * (t44 * t48 + t55 * t57);
    let t104 = sin_lam * IHxx + cos_lam * IHxz;
    let t105 = sin_lam * IHxz + cos_lam * IHzz;
    let t106 = sin_lam * IFxx;
    let t107 = cos_lam * IFxx;
    let t108 = cos_lean * cos_pitch;
    let t109 = -cos_lean * sin_pitch;
    let t110 = IBzz * t108 + IBxz * t109;
    let t111 = IRxx * t108;
    let t112 = IBxx * t109 + IBxz * t108;
    let t113 = IRxx * t109;
    let t114 = rR + zB;
    let t115 = sin_pitch * t114 + cos_pitch * xB;
    let t116 = mB * t69 * t115;
    let t117 = t78 + rR;
    let t118 = sin_lam * cos_steer * t97 + sin_lam * t75;
    let t119 = cos_lam
        * (sin_pitch * t118 + cos_pitch * (-sin_lam * cos_steer * zH + sin_lam * zH)
            + cos_lam * (sin_pitch * t73 + cos_pitch * t77));
    let t120 = sin_pitch * t117 + cos_pitch * xH + t119;
    let t121 = mH * t82 * t120;
    let t122 = mF * t44 * t50;
    let t123 = sin_lean * cos_lam * sin_steer
        + cos_lean * (t45 + cos_lam * (t88 + cos_pitch * sin_lam * t20));
    let t124 = -sin_lean * sin_lam * sin_steer
        + cos_lean
            * (cos_pitch * cos_steer
                + cos_lam * (cos_pitch * cos_lam * t20 + sin_lam * (t45 + t87)));
    let t125 = IHxx * t123 + IHxz * t124;
    let t126 = IHyy * t36;
    let t127 = IHzz * t124 + IHxz * t123;
    let t128 = IFxx * t123;
    let t129 = IFyy * t36;
    let t130 = IFxx * t124;
    let t131 = sin_lean * t115;
    let t132 = cos_lean * (sin_pitch * t66 - cos_pitch * xB);
    let t133 = mB * (t69 * t131 + t70 * t132);
    let t134 = sin_lean * t120;
    let t135 = sin_lam * cos_steer * zH - sin_lam * zH;
    let t136 = cos_steer * t97 + t74 + t22 + xH;
    let t137 = cos_lean
        * (sin_pitch * t72 - cos_pitch * xH
            + cos_lam
                * (sin_pitch * (sin_lam * cos_steer * t75 + sin_lam * t97)
                    + cos_pitch * t135
                    + cos_lam * (sin_pitch * t79 + cos_pitch * t136)));
    let t138 = mH * (t82 * t134 + t85 * t137);
    let t139 = mF * (t44 * t51 + t55 * t58);
    let t140 = cos_lam * sin_steer;
    let t141 = -sin_lam * sin_steer;
    let t142 = IHxx * t140 + IHxz * t141;
    let t143 = cos_steer * IHyy;
    let t144 = IHzz * t141 + IHxz * t140;
    let t145 = IFxx * t140;
    let t146 = cos_steer * IFyy;
    let t147 = IFxx * t141;
    let t148 = sin_steer
        * (-sin_pitch * zH
            + cos_lam
                * (sin_pitch * sin_lam * t75 + cos_pitch * sin_lam * zH
                    + cos_lam * (sin_pitch * zH + cos_pitch * t97)));
    let t149 = mH * t148 * t15 + mF * t15 * t14;
    let t150 = -sin_pitch * xH;
    let t151 = cos_pitch * t117;
    let t152 = cos_lam * (sin_pitch * t136 + cos_pitch * t73);
    let t153 = cos_lam * (sin_pitch * sin_lam * t79 + cos_pitch * sin_lam * t136 + t152);
    let t154 = sin_lean * (t150 + t151 + t153 + t15)
        + cos_lean * sin_lam * sin_steer * zH
        + cos_lam
            * (cos_lean * sin_steer * w + cos_lean * sin_steer * c
                - cos_lean * sin_steer * xH);
    let t155 = mH * (t148 * t154 + t99 * t120);
    let t156 = mF * (t27 * t14 + t50 * t48);
    let t157 = t150 + t151 + cos_lam * (sin_pitch * t135 + cos_pitch * t118 + t152)
        + t15;
    let t158 = mH * (t148 * t157 + t99 * t134 + t101 * t137);
    let t159 = mF * (t32 * t14 + t51 * t48 + t58 * t57);
    let t160 = -sin_lean * rR;
    let t161 = mR * t15 * t160;
    let t162 = -sin_pitch * xB;
    let t163 = cos_pitch * t114;
    let t164 = t162 + t163 + t15;
    let t165 = sin_lean * t164;
    let t166 = mB * t15 * t165;
    let t167 = mH * t15 * t154;
    let t168 = mF * t15 * t27;
    let t169 = sin_lean * IRyy;
    let t170 = mR * t15 * t15 + IRyy + mB * t15 * t164 + mH * t15 * t157
        + mF * t15 * t32;
    let t171 = sin_lean * IByy;
    let t172 = mR * t160 * t15;
    let t173 = mB * (t165 * t164 + t115 * t131);
    let t174 = mH * (t154 * t157 + t120 * t134);
    let t175 = mF * (t27 * t32 + t50 * t51);
    let t176 = -sin_lean * yaw_rate;
    let t177 = -cos_lean * sin_pitch * yaw_rate * pitch_rate
        + cos_pitch * lean_rate * (t176 + pitch_rate);
    let t178 = sin_lean * yaw_rate;
    let t179 = -pitch_rate;
    let t180 = -cos_lean * cos_pitch * yaw_rate * pitch_rate
        + sin_pitch * lean_rate * (t178 + t179);
    let t181 = -cos_lean * sin_pitch * yaw_rate;
    let t182 = cos_pitch * lean_rate;
    let t183 = t181 + t182;
    let t184 = t178 + pitch_rate;
    let t185 = IByy * t184;
    let t186 = cos_lean * cos_pitch * yaw_rate;
    let t187 = sin_pitch * lean_rate;
    let t188 = t186 + t187;
    let t189 = IBxx * t183 + IBxz * t188;
    let t190 = IBzz * t177 + IBxz * t180 + t183 * t185 - t184 * t189;
    let t191 = IRyy * (t178 + rear_wheel_rate + pitch_rate);
    let t192 = IRxx * t183;
    let t193 = IRxx * t177 + t183 * t191 - t184 * t192;
    let t194 = IBzz * t188 + IBxz * t183;
    let t195 = IBxx * t180 + IBxz * t177 + t184 * t194 - t188 * t185;
    let t196 = IRxx * t188;
    let t197 = IRxx * t180 + t184 * t196 - t188 * t191;
    let t198 = sin_lean * (t65 + t67);
    let t199 = cos_lean * pitch_rate;
    let t200 = lean_rate * t198 - t115 * t199;
    let t201 = lean_rate * lean_rate;
    let t202 = t176 - rear_wheel_rate + t179;
    let t203 = rR * (-sin_lean * t201 + yaw_rate * t202);
    let t204 = cos_lean * lean_rate * pitch_rate;
    let t205 = cos_lean * (t162 + t163);
    let t206 = -cos_lean * yaw_rate * pitch_rate;
    let t207 = sin_lean * pitch_rate;
    let t208 = t207 + yaw_rate;
    let t209 = -t198 * t208 + t205 * t199;
    let t210 = -mB
        * (-lean_rate * t200 + t203 + t115 * t204 - t205 * t206 + t208 * t209);
    let t211 = -lean_rate * t205 + t115 * t208;
    let t212 = cos_lean * rR * t201;
    let t213 = -sin_lean * pitch_rate;
    let t214 = lean_rate * (t213 + yaw_rate);
    let t215 = mB
        * (g - (lean_rate * t211 + t212 - t115 * t214 + t198 * t206 - t199 * t209));
    let t216 = w + c;
    let t217 = sin_lean * (sin_pitch * t216 - cos_pitch * rR);
    let t218 = sin_pitch * rR + cos_pitch * t216;
    let t219 = lean_rate * t217 - t218 * t199;
    let t220 = cos_lean * (sin_pitch * (t74 + t22) + cos_pitch * rR);
    let t221 = -t217 * t208 + t220 * t199;
    let t222 = -lean_rate * t219 + t203 + t218 * t204 - t220 * t206 + t208 * t221;
    let t223 = sin_pitch * cos_steer * zH + cos_pitch * t75 + t119;
    let t224 = t204
        + steer_rate * (sin_lean * lean_rate * t12 + cos_lean * pitch_rate * t37);
    let t225 = -sin_lean * sin_lam * sin_steer * zH
        + cos_lean * (t98 + cos_pitch * cos_steer * zH + t153)
        + cos_lam
            * (-sin_lean * sin_steer * w - sin_lean * sin_steer * c
                + sin_lean * sin_steer * xH);
    let t226 = t206 + steer_rate * (sin_lean * yaw_rate * t9 + pitch_rate * t9);
    let t227 = lean_rate + steer_rate * t35;
    let t228 = sin_lean * steer_rate * t12 + t199;
    let t229 = sin_lean * (t100 - cos_pitch * cos_steer * zH + t80) + t83 + t84;
    let t230 = -t223 * t228 + t229 * t227;
    let t231 = t207 + cos_lean * steer_rate * t9 + yaw_rate;
    let t232 = -t229 * t231 + t225 * t228;
    let t233 = -mH * (t222 + t223 * t224 - t225 * t226 - t227 * t230 + t231 * t232);
    let t234 = -lean_rate * t220 + t218 * t208;
    let t235 = lean_rate * t234 + t212 - t218 * t214 + t217 * t206 - t199 * t221;
    let t236 = sin_pitch * cos_lam * pitch_rate + cos_pitch * sin_lam * pitch_rate;
    let t237 = sin_lean * t236;
    let t238 = t214
        + steer_rate
            * (t237 + sin_pitch * cos_lam * yaw_rate + cos_pitch * sin_lam * yaw_rate
                + lean_rate
                    * (cos_lean * sin_pitch * sin_lam - cos_lean * cos_pitch * cos_lam));
    let t239 = t223 * t231 - t225 * t227;
    let t240 = mH * (g - (t235 - t223 * t238 + t229 * t226 + t227 * t239 - t228 * t232));
    let t241 = -sin_lean + t33;
    let t242 = -sin_pitch * lean_rate * pitch_rate
        + cos_lam
            * (cos_lam
                * (lean_rate
                    * (sin_pitch * pitch_rate * t20 - cos_pitch * sin_steer * steer_rate)
                    + yaw_rate
                        * (cos_lean * sin_pitch * sin_steer * steer_rate
                            + cos_lean * cos_pitch * pitch_rate * t20
                            + sin_pitch * lean_rate * t241))
                + cos_steer * steer_rate * pitch_rate
                + lean_rate
                    * (sin_pitch * sin_lam * sin_steer * steer_rate
                        + cos_pitch * sin_lam * pitch_rate * t20)
                + yaw_rate
                    * (sin_lean * cos_steer * steer_rate
                        + cos_lean * sin_pitch * sin_lam * pitch_rate * t25
                        + cos_lean * cos_pitch * sin_lam * sin_steer * steer_rate
                        + lean_rate
                            * (cos_lean * sin_steer + cos_pitch * sin_lam * t241)))
        + yaw_rate
            * (sin_lean * sin_pitch * lean_rate - cos_lean * cos_pitch * pitch_rate);
    let t243 = -sin_lam * cos_steer * steer_rate * pitch_rate
        + cos_lam
            * (cos_lam
                * (lean_rate
                    * (sin_pitch * sin_steer * steer_rate
                        + cos_pitch * (-cos_steer * pitch_rate + pitch_rate))
                    + yaw_rate
                        * (cos_lean * sin_pitch * cos_steer * pitch_rate
                            - cos_lean * sin_pitch * pitch_rate
                            + cos_lean * cos_pitch * sin_steer * steer_rate
                            + cos_pitch * lean_rate * t241))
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
    let t244 = sin_lean * cos_steer * yaw_rate;
    let t245 = sin_steer
        * (cos_lean * yaw_rate * t35 + sin_pitch * sin_lam * lean_rate
            - cos_pitch * cos_lam * lean_rate);
    let t246 = cos_steer * pitch_rate;
    let t247 = t244 + t245 + t246;
    let t248 = sin_lam * (-sin_lean * sin_steer * yaw_rate - sin_steer * pitch_rate)
        + cos_lam
            * (sin_lam
                * (t181 + t182
                    + cos_steer
                        * (cos_lean * sin_pitch * yaw_rate - cos_pitch * lean_rate))
                + cos_lam
                    * (t186 + t187
                        + cos_steer
                            * (-cos_lean * cos_pitch * yaw_rate - sin_pitch * lean_rate))
                + steer_rate) + cos_steer * t188;
    let t249 = sin_lam * steer_rate;
    let t250 = t181 + t182 + t249
        + cos_lam
            * (sin_pitch * sin_lam * lean_rate * t20
                + cos_lam
                    * (cos_lean * sin_pitch * yaw_rate * t20
                        + cos_pitch * lean_rate * t25) + sin_steer * pitch_rate
                + yaw_rate
                    * (sin_lean * sin_steer + cos_lean * cos_pitch * sin_lam * t20));
    let t251 = IHzz * t248 + IHxz * t250;
    let t252 = IHyy * t247;
    let t253 = IHxx * t242 + IHxz * t243 + t247 * t251 - t248 * t252;
    let t254 = -sin_pitch * sin_lam * pitch_rate;
    let t255 = cos_pitch * cos_lam * pitch_rate;
    let t256 = sin_pitch * sin_lam * cos_steer - cos_pitch * cos_lam * cos_steer;
    let t257 = sin_pitch * cos_lam * cos_steer + cos_pitch * sin_lam * cos_steer;
    let t258 = sin_steer
        * (lean_rate * t236 - steer_rate * pitch_rate
            + yaw_rate
                * (-sin_lean * steer_rate + cos_lean * (t254 + t255)
                    + lean_rate
                        * (-sin_lean * sin_pitch * cos_lam
                            - sin_lean * cos_pitch * sin_lam)))
        + lean_rate * steer_rate * t256
        + yaw_rate * (cos_lean * cos_steer * lean_rate + cos_lean * steer_rate * t257);
    let t259 = IHxx * t250 + IHxz * t248;
    let t260 = IHyy * t258 - t250 * t251 + t248 * t259;
    let t261 = IHzz * t243 + IHxz * t242 + t250 * t252 - t247 * t259;
    let t262 = -sin_pitch * cos_steer * rF - cos_pitch * c + t49;
    let t263 = sin_lean * sin_lam * sin_steer * rF - sin_lean * cos_lam * sin_steer * c
        + cos_lean
            * (t47 - cos_pitch * cos_steer * rF
                + cos_lam
                    * (t21 + cos_pitch * sin_lam * c * t25
                        + cos_lam * (sin_pitch * c * t25 + t26)));
    let t264 = sin_lean
        * (t56 + cos_pitch * cos_steer * rF
            + cos_lam
                * (t40 + cos_pitch * sin_lam * c * t20
                    + cos_lam * (sin_pitch * c * t20 + t42))) + t53 + t54;
    let t265 = -t262 * t228 + t264 * t227;
    let t266 = -t264 * t231 + t263 * t228;
    let t267 = t222 + t262 * t224 - t263 * t226 - t227 * t265 + t231 * t266;
    let t268 = -mF * t267;
    let t269 = t262 * t231 - t263 * t227;
    let t270 = t235 - t262 * t238 + t264 * t226 + t227 * t269 - t228 * t266;
    let t271 = mF * (g - t270);
    let t272 = IFxx * t248;
    let t273 = IFyy * (t244 + t245 + t246 + front_wheel_rate);
    let t274 = IFxx * t242 + t247 * t272 - t248 * t273;
    let t275 = IFxx * t250;
    let t276 = IFyy * t258 - t250 * t272 + t248 * t275;
    let t277 = IFxx * t243 + t250 * t273 - t247 * t275;
    let t278 = -2.0 * cos_lean * rR * lean_rate * yaw_rate;
    let t279 = t278 - t217 * t204 + t220 * t214 + t199 * t219 - t208 * t234;
    let t280 = -mH * (t279 - t229 * t224 + t225 * t238 + t228 * t230 - t231 * t239);
    let t281 = t279 - t264 * t224 + t263 * t238 + t228 * t265 - t231 * t269;
    let t282 = -mF * t281;
    let t283 = -mB * (t278 - t198 * t204 + t205 * t214 + t199 * t200 - t208 * t211);
    let t284 = -mR * t278;
    let t285 = cos_lean * lean_rate * yaw_rate;
    let t286 = -(IRyy * t285 - t183 * t196 + t188 * t192);
    let t287 = -(IByy * t285 - t183 * t194 + t188 * t189);
    let t288 = -t276;
    let t289 = sin_lean * cos_steer * front_wheel_rate + t207
        + cos_lean
            * (-sin_pitch * sin_lam * steer_rate + cos_pitch * cos_lam * steer_rate
                + front_wheel_rate * t7) + yaw_rate;
    let t290 = -cos_lean * pitch_rate * t52 + lean_rate * t38
        + steer_rate * (sin_lean * t52 * t9 + t38 * t35);
    let t291 = t289 * t38 * t290;
    let t292 = -sin_pitch * cos_lam * sin_steer - cos_pitch * sin_lam * sin_steer;
    let t293 = sin_lean
        * (sin_pitch * sin_lam * steer_rate - cos_pitch * cos_lam * steer_rate
            + front_wheel_rate * t292) + cos_lean * cos_steer * front_wheel_rate + t199;
    let t294 = -lean_rate * t36 + steer_rate * (cos_lean * t52 * t9 + t36 * t37)
        + t52 * t208;
    let t295 = t6 * t6;
    let t296 = sin_lean * lean_rate * steer_rate * t12
        + cos_lean
            * (lean_rate * pitch_rate
                + steer_rate
                    * (-sin_pitch * cos_lam * pitch_rate
                        - cos_pitch * sin_lam * pitch_rate)
                + front_wheel_rate
                    * (-sin_pitch * sin_lam * sin_steer * pitch_rate
                        + cos_pitch * cos_lam * sin_steer * pitch_rate
                        + cos_steer * lean_rate + steer_rate * t257))
        + front_wheel_rate
            * (-sin_lean * sin_steer * steer_rate + sin_lean * lean_rate * t292);
    let t297 = -sin_lean * lean_rate * pitch_rate + lean_rate * yaw_rate
        + steer_rate
            * (t237 + sin_pitch * (cos_lean * sin_lam * lean_rate + cos_lam * yaw_rate)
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
                    * (sin_lean * (-sin_pitch * cos_lam * cos_steer + t89)
                        - cos_lean * sin_steer));
    let t298 = -t289 * t52 * t290;
    let t299 = sin_pitch
        * (sin_lam * sin_steer * front_wheel_rate + cos_lam * steer_rate)
        + cos_pitch * (t249 - cos_lam * sin_steer * front_wheel_rate) + lean_rate;
    let t300 = cos_lean * pitch_rate * t36
        + steer_rate * (sin_lean * t36 * t12 + cos_lean * t38 * t12)
        + t38 * (t213 - yaw_rate);
    let t301 = t206
        + steer_rate
            * (t254 + t255
                + yaw_rate
                    * (-sin_lean * sin_pitch * sin_lam + sin_lean * cos_pitch * cos_lam))
        + front_wheel_rate
            * (sin_pitch * cos_lam * sin_steer * pitch_rate
                + cos_pitch * sin_lam * sin_steer * pitch_rate + steer_rate * t256
                + yaw_rate
                    * (sin_lean * sin_pitch * cos_lam * sin_steer
                        + sin_lean * cos_pitch * sin_lam * sin_steer
                        - cos_lean * cos_steer));
    let t302 = -t299 * t38 + t293 * t52;
    let t303 = 1.0 / cos_lean;
    let t304 = -sin_lean * lean_rate;
    let t305 = cos_lean * lean_rate;
    let t306 = t303 * t303;
    let t307 = cos_lean * cos_lean;
    let t308 = -cos_lean * yaw_rate;
    Some(Dynamics {
        mass_matrix: [
            [
                sin_pitch * (t59 + t60) + cos_pitch * (t61 + t62)
                    + mR * (t63 * t63 + t64 * t64) + mB * (t69 * t69 + t70 * t70)
                    + mH * (t82 * t82 + t85 * t85) + mF * (t44 * t44 + t55 * t55)
                    + t86 * t91 + t52 * t92 + t90 * t93 + t52 * t94 + t95 * t86
                    + t96 * t90,
                t102 + t103 + t86 * t104 + t90 * t105 + t86 * t106 + t90 * t107,
                0.0,
                sin_pitch * (t110 + t111) + cos_pitch * (t112 + t113) + t116 + t121
                    + t122 + t86 * t125 + t52 * t126 + t90 * t127 + t128 * t86
                    + t129 * t52 + t130 * t90,
                t133 + t138 + t139 + t86 * t142 + t52 * t143 + t90 * t144 + t145 * t86
                    + t146 * t52 + t147 * t90,
                t94,
            ],
            [
                sin_lam * (t91 + t95) + cos_lam * (t93 + t96) + t102 + t103,
                sin_lam * (t104 + t106) + cos_lam * (t105 + t107)
                    + mH * (t148 * t148 + t99 * t99 + t101 * t101)
                    + mF * (t14 * t14 + t48 * t48 + t57 * t57),
                t149,
                sin_lam * (t125 + t128) + cos_lam * (t127 + t130) + t155 + t156,
                sin_lam * (t142 + t145) + cos_lam * (t144 + t147) + t158 + t159,
                0.0,
            ],
            [
                0.0,
                t149,
                mR * (t15 * t15) + IRyy + mB * (t15 * t15) + mH * (t15 * t15)
                    + mF * (t15 * t15),
                t161 + t166 + t167 + t168 + t169,
                t170,
                0.0,
            ],
            [
                t116 + t121 + t122 + t61 * t109 + t59 * t108 + t91 * t123 + t92 * t36
                    + t93 * t124 + t62 * t109 + t60 * t108 + t94 * t36 + t95 * t123
                    + t96 * t124,
                t155 + t156 + t104 * t123 + t105 * t124 + t123 * t106 + t124 * t107,
                t169 + t161 + t166 + t167 + t168,
                sin_lean * (t171 + t169) + mR * (t160 * t160)
                    + mB * (t165 * t165 + t115 * t115) + mH * (t154 * t154 + t120 * t120)
                    + mF * (t27 * t27 + t50 * t50) + t109 * t112 + t108 * t110
                    + t123 * t125 + t36 * t126 + t124 * t127 + t109 * t113 + t108 * t111
                    + t123 * t128 + t124 * t130 + t129 * t36,
                sin_lean * (IRyy + IByy) + t172 + t173 + t174 + t175 + t123 * t142
                    + t36 * t143 + t124 * t144 + t146 * t36 + t123 * t145 + t124 * t147,
                t129,
            ],
            [
                cos_steer * (t92 + t94) + t133 + t138 + t139 + t91 * t140 + t93 * t141
                    + t95 * t140 + t96 * t141,
                t158 + t159 + t104 * t140 + t105 * t141 + t140 * t106 + t141 * t107,
                t170,
                cos_steer * (t126 + t129) + t172 + t173 + t174 + t175 + t171
                    + t125 * t140 + t127 * t141 + t169 + t128 * t140 + t130 * t141,
                cos_steer * (t143 + t146) + mR * (t15 * t15) + IRyy
                    + mB * (t164 * t164 + t131 * t131 + t132 * t132) + IByy
                    + mH * (t157 * t157 + t134 * t134 + t137 * t137)
                    + mF * (t32 * t32 + t51 * t51 + t58 * t58) + t140 * t142
                    + t141 * t144 + t140 * t145 + t141 * t147,
                t146,
            ],
            [t94, 0.0, 0.0, t129, t146, IFyy],
        ],
        forcing: [
            sin_pitch * (-t190 - t193) + cos_pitch * (-t195 - t197) + lean_torque
                + t69 * t210 + t70 * t215 + t82 * t233 + t85 * t240 - t86 * t253
                - t52 * t260 - t90 * t261 + t63 * (-mR * t203) + t64 * (mR * (g - t212))
                + t44 * t268 + t55 * t271 - t274 * t86 - t276 * t52 - t277 * t90,
            sin_lam * (-t253 - t274) + cos_lam * (-t261 - t277) + steer_torque
                + t148 * t280 + t99 * t233 + t101 * t240 + t282 * t14 + t268 * t48
                + t271 * t57,
            t15 * t283 + t15 * t280 + t15 * t284 + t286 + t15 * t282,
            sin_lean * (t287 + t286) + t165 * t283 + t115 * t210 - t109 * t195
                - t108 * t190 + t154 * t280 + t120 * t233 - t123 * t253 - t36 * t260
                - t124 * t261 + t160 * t284 - t109 * t197 - t108 * t193 + t27 * t282
                + t50 * t268 - t123 * t274 - t124 * t277 - t276 * t36,
            cos_steer * (-t260 + t288) + t164 * t283 + t131 * t210 + t132 * t215 + t287
                + t157 * t280 + t134 * t233 + t137 * t240 - t140 * t253 - t141 * t261
                + t15 * t284 + t286 + t32 * t282 + t51 * t268 + t58 * t271 - t274 * t140
                - t277 * t141,
            t288,
        ],
        constraint_bias: [
            rF * t6
                * (t291 + t36 * (-2.0 * t293 * t290 + t289 * t294)
                    + t295 * t36 * (t293 * t290 + t36 * (-t293 * t36 * t290 + t291)))
                + t281 - t8 * t296 + t11 * t297,
            rF * t6
                * (t298 + t36 * (2.0 * t299 * t290 - t289 * t300)
                    + t295 * t36 * (-t299 * t290 + t36 * (t299 * t36 * t290 + t298)))
                + t267 + t46 * t296 - t11 * t301,
            rF * t6
                * (t36 * (-t299 * t294 + t293 * t300) + t290 * t302
                    + t295 * (t36 * t36) * t290 * t302) + t270 - t46 * t297 + t8 * t301,
        ],
        contact_velocity: [
            rR
                * (sin_yaw
                    * (-cos_lean * lean_rate
                        + t303
                            * (sin_lean * t304 + cos_lean * t305
                                + cos_lean * t306 * (t305 - t307 * t305)))
                    - cos_yaw * sin_lean * t308 * t303 + cos_yaw * t202),
            rR
                * (-sin_yaw * sin_lean * t308 * t303 + sin_yaw * t202
                    + cos_yaw
                        * (t305
                            + t303
                                * (-sin_lean * t304 - cos_lean * t305
                                    + cos_lean * t306 * (-t305 + t307 * t305)))),
            sin_lean * rR * (lean_rate + t305 * t303 * (-2.0 + t307 * t306)),
        ],
    })
}
/// The kinetic energy ½ uᵀ M u (J) in one pass with the velocity constraints: A(q),
/// then the dependent speeds that `dependent_speeds` gives for it (`None` ends the
/// evaluation with `None`), then the energy at all the speeds.
#[allow(non_snake_case, clippy::all)]
pub fn kinetic_energy(
    p: &[f64; 26usize],
    q: &[f64; 6usize],
    independent_speeds: &[f64; 3usize],
    dependent_speeds: impl FnOnce(&[[f64; 6usize]; 3usize]) -> Option<[f64; 3usize]>,
) -> Option<f64> {
    let [w, c, lam, _, rR, mR, IRxx, IRyy, xB, zB, mB, IBxx, IByy, IBzz, IBxz, xH, zH,
    mH, IHxx, IHyy, IHzz, IHxz, rF, mF, IFxx, IFyy] = *p;
    let [_, lean, pitch, steer, _, _] = *q;
    let [lean_rate, steer_rate, rear_wheel_rate] = *independent_speeds;
    let (sin_lam, cos_lam) = lam.sin_cos();
    let (sin_lean, cos_lean) = lean.sin_cos();
    let (sin_pitch, cos_pitch) = pitch.sin_cos();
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
                t13,
                -t7 + t23,
                -sin_lean * t7 + cos_lean * t9 + t28,
                -t7 * t31 + t9 * t32,
            ],
            [
                -t9 + t36,
                t38 * t8 - t9 * t30 + t39,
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
                -cos_lean * t38 + t45,
                -t38 * t32 + t7 * t42,
            ],
        ],
    )?;
    let t46 = sin_pitch * IBzz + cos_pitch * IBxz;
    let t47 = sin_pitch * IRxx;
    let t48 = sin_pitch * IBxz + cos_pitch * IBxx;
    let t49 = cos_pitch * IRxx;
    let t50 = t13 - zB;
    let t51 = sin_pitch * xB + cos_pitch * t50 + rR;
    let t52 = cos_lean * t51;
    let t53 = sin_lean * t51;
    let t54 = -cos_steer * zH;
    let t55 = t54 + t13;
    let t56 = t54 + zH;
    let t57 = -w;
    let t58 = t57 + t19 + xH;
    let t59 = -xH;
    let t60 = cos_steer * t58 + w + c + t59;
    let t61 = cos_steer * zH;
    let t62 = t61 - zH;
    let t63 = sin_pitch * xH + cos_pitch * t55
        + cos_lam
            * (sin_pitch * sin_lam * t56 + cos_pitch * sin_lam * t60
                + cos_lam * (sin_pitch * t60 + cos_pitch * t62)) + rR;
    let t64 = sin_lean * sin_lam * sin_steer * zH + cos_lean * t63
        + cos_lam
            * (sin_lean * sin_steer * w + sin_lean * sin_steer * c
                - sin_lean * sin_steer * xH);
    let t65 = sin_lean * t63 - cos_lean * sin_lam * sin_steer * zH
        + cos_lam
            * (-cos_lean * sin_steer * w - cos_lean * sin_steer * c
                + cos_lean * sin_steer * xH);
    let t66 = cos_pitch
        + cos_lam * (sin_pitch * sin_lam * t18 + cos_pitch * cos_lam * t22);
    let t67 = sin_pitch * cos_steer;
    let t68 = sin_pitch * cos_lam * t18;
    let t69 = t67 + cos_lam * (t68 + t29 - cos_pitch * sin_lam * cos_steer);
    let t70 = IHxx * t66 + IHxz * t69;
    let t71 = IHyy * t42;
    let t72 = IHzz * t69 + IHxz * t66;
    let t73 = IFyy * t42;
    let t74 = IFxx * t66;
    let t75 = IFxx * t69;
    let t76 = w + c + t59;
    let t77 = sin_lean * cos_pitch * sin_steer * zH - cos_lean * sin_lam * cos_steer * zH
        + cos_lam
            * (sin_lean * cos_lam * sin_steer * (sin_pitch * t76 - cos_pitch * zH)
                + sin_lean * sin_steer
                    * (sin_pitch * sin_lam * zH + cos_pitch * sin_lam * t76)
                + cos_lean * cos_steer * t58);
    let t78 = mH * t64 * t77;
    let t79 = -sin_lean * sin_lam * cos_steer * zH
        - cos_lean * cos_pitch * sin_steer * zH
        + cos_lam
            * (sin_lean * cos_steer * t58
                + cos_lean * cos_lam * sin_steer * (sin_pitch * t58 + cos_pitch * zH)
                + cos_lean * sin_steer
                    * (-sin_pitch * sin_lam * zH + cos_pitch * sin_lam * t58));
    let t80 = mH * t65 * t79;
    let t81 = mF * t36 * t39;
    let t82 = mF * t43 * t44;
    let t83 = sin_lam * IHxx + cos_lam * IHxz;
    let t84 = sin_lam * IHxz + cos_lam * IHzz;
    let t85 = sin_lam * IFxx;
    let t86 = cos_lam * IFxx;
    let t87 = sin_steer
        * (-sin_pitch * zH
            + cos_lam
                * (sin_pitch * sin_lam * t58 + cos_pitch * sin_lam * zH
                    + cos_lam * (sin_pitch * zH + cos_pitch * t76)));
    let t88 = cos_lean * cos_pitch;
    let t89 = -cos_lean * sin_pitch;
    let t90 = IBzz * t88 + IBxz * t89;
    let t91 = IRxx * t88;
    let t92 = IBxx * t89 + IBxz * t88;
    let t93 = IRxx * t89;
    let t94 = rR + zB;
    let t95 = sin_pitch * t94 + cos_pitch * xB;
    let t96 = mB * t52 * t95;
    let t97 = t61 + rR;
    let t98 = sin_lam * cos_steer * t76 + sin_lam * t58;
    let t99 = sin_pitch * t97 + cos_pitch * xH
        + cos_lam
            * (sin_pitch * t98 + cos_pitch * (-sin_lam * cos_steer * zH + sin_lam * zH)
                + cos_lam * (sin_pitch * t56 + cos_pitch * t60));
    let t100 = mH * t64 * t99;
    let t101 = mF * t36 * t40;
    let t102 = sin_lean * cos_lam * sin_steer
        + cos_lean * (t37 + cos_lam * (t68 + cos_pitch * sin_lam * t18));
    let t103 = -sin_lean * sin_lam * sin_steer
        + cos_lean
            * (cos_pitch * cos_steer
                + cos_lam * (cos_pitch * cos_lam * t18 + sin_lam * (t37 + t67)));
    let t104 = IHxx * t102 + IHxz * t103;
    let t105 = IHyy * t31;
    let t106 = IHzz * t103 + IHxz * t102;
    let t107 = IFxx * t102;
    let t108 = IFyy * t31;
    let t109 = IFxx * t103;
    let t110 = -sin_pitch * xH;
    let t111 = cos_pitch * t97;
    let t112 = cos_steer * t76 + t57 + t19 + xH;
    let t113 = cos_lam * (sin_pitch * t112 + cos_pitch * t56);
    let t114 = sin_lean
        * (t110 + t111
            + cos_lam * (sin_pitch * sin_lam * t62 + cos_pitch * sin_lam * t112 + t113)
            + t13) + cos_lean * sin_lam * sin_steer * zH
        + cos_lam
            * (cos_lean * sin_steer * w + cos_lean * sin_steer * c
                - cos_lean * sin_steer * xH);
    let t115 = mH * t87 * t114;
    let t116 = mH * t77 * t99;
    let t117 = mF * t23 * t12;
    let t118 = mF * t40 * t39;
    let t119 = -sin_lean * rR;
    let t120 = mR * t13 * t119;
    let t121 = -sin_pitch * xB + cos_pitch * t94 + t13;
    let t122 = sin_lean * t121;
    let t123 = mB * t13 * t122;
    let t124 = mH * t13 * t114;
    let t125 = mF * t13 * t23;
    let t126 = sin_lean * IRyy;
    let t127 = sin_lean * IByy;
    let t128 = mR * t119 * t13;
    let t129 = mB * t122 * t121;
    let t130 = sin_lean * t95;
    let t131 = mB * t95 * t130;
    let t132 = sin_lam * cos_steer * zH - sin_lam * zH;
    let t133 = t110 + t111 + cos_lam * (sin_pitch * t132 + cos_pitch * t98 + t113) + t13;
    let t134 = mH * t114 * t133;
    let t135 = sin_lean * t99;
    let t136 = mH * t99 * t135;
    let t137 = mF * t23 * t28;
    let t138 = mF * t40 * t41;
    let t139 = cos_lam * sin_steer;
    let t140 = -sin_lam * sin_steer;
    let t141 = IHxx * t139 + IHxz * t140;
    let t142 = cos_steer * IHyy;
    let t143 = IHzz * t140 + IHxz * t139;
    let t144 = cos_steer * IFyy;
    let t145 = IFxx * t139;
    let t146 = IFxx * t140;
    let t147 = mB * t52 * t130;
    let t148 = cos_lean * (sin_pitch * t50 - cos_pitch * xB);
    let t149 = mB * t53 * t148;
    let t150 = mH * t64 * t135;
    let t151 = cos_lean
        * (sin_pitch * t55 - cos_pitch * xH
            + cos_lam
                * (sin_pitch * (sin_lam * cos_steer * t58 + sin_lam * t76)
                    + cos_pitch * t132
                    + cos_lam * (sin_pitch * t62 + cos_pitch * t112)));
    let t152 = mH * t65 * t151;
    let t153 = mF * t36 * t41;
    let t154 = mF * t43 * t45;
    let t155 = mH * t87 * t133;
    let t156 = mH * t77 * t135;
    let t157 = mH * t79 * t151;
    let t158 = mF * t28 * t12;
    let t159 = mF * t41 * t39;
    let t160 = mF * t45 * t44;
    Some(
        0.5 * IFyy * (front_wheel_rate * front_wheel_rate)
            + lean_rate
                * (0.5 * lean_rate
                    * (sin_pitch * (t46 + t47) + cos_pitch * (t48 + t49)
                        + mR * ((cos_lean * rR) * (cos_lean * rR))
                        + mR * ((sin_lean * rR) * (sin_lean * rR)) + mB * (t52 * t52)
                        + mB * (t53 * t53) + mH * (t64 * t64) + mH * (t65 * t65)
                        + mF * (t36 * t36) + mF * (t43 * t43) + t66 * t70 + t42 * t71
                        + t69 * t72 + t42 * t73 + t74 * t66 + t75 * t69)
                    + steer_rate
                        * (0.5
                            * (sin_lam * t70 + sin_lam * t74 + cos_lam * t72
                                + cos_lam * t75 + t78 + t80 + t81 + t82)
                            + 0.5
                                * (t78 + t80 + t81 + t82 + t66 * t83 + t69 * t84 + t66 * t85
                                    + t69 * t86))
                    + front_wheel_rate * (0.5 * IFyy * t42 + 0.5 * t73))
            + steer_rate
                * (0.5 * steer_rate
                    * (sin_lam * t83 + sin_lam * t85 + cos_lam * t84 + cos_lam * t86
                        + mH * (t87 * t87) + mH * (t77 * t77) + mH * (t79 * t79)
                        + mF * (t12 * t12) + mF * (t39 * t39) + mF * (t44 * t44))
                    + rear_wheel_rate * (mH * t87 * t13 + mF * t13 * t12))
            + yaw_rate
                * (lean_rate
                    * (0.5
                        * (sin_pitch * t90 + sin_pitch * t91 + cos_pitch * t92
                            + cos_pitch * t93 + t96 + t100 + t101 + t66 * t104
                            + t42 * t105 + t69 * t106 + t107 * t66 + t108 * t42
                            + t109 * t69)
                        + 0.5
                            * (t96 + t100 + t101 + t48 * t89 + t46 * t88 + t70 * t102
                                + t71 * t31 + t72 * t103 + t49 * t89 + t47 * t88 + t73 * t31
                                + t74 * t102 + t75 * t103))
                    + steer_rate
                        * (0.5
                            * (sin_lam * t104 + sin_lam * t107 + cos_lam * t106
                                + cos_lam * t109 + t115 + t116 + t117 + t118)
                            + 0.5
                                * (t115 + t116 + t117 + t118 + t83 * t102 + t84 * t103
                                    + t102 * t85 + t103 * t86))
                    + rear_wheel_rate
                        * (0.5 * (t120 + t123 + t124 + t125 + t126)
                            + 0.5 * (t126 + t120 + t123 + t124 + t125))
                    + 0.5 * yaw_rate
                        * (sin_lean * (t127 + t126) + mR * (t119 * t119)
                            + mB * (t122 * t122) + mB * (t95 * t95) + mH * (t114 * t114)
                            + mH * (t99 * t99) + mF * (t23 * t23) + mF * (t40 * t40)
                            + t89 * t92 + t88 * t90 + t102 * t104 + t31 * t105
                            + t103 * t106 + t89 * t93 + t88 * t91 + t102 * t107
                            + t103 * t109 + t108 * t31)
                    + pitch_rate
                        * (0.5
                            * (cos_steer * t105 + cos_steer * t108 + t128 + t129 + t131
                                + t134 + t136 + t137 + t138 + t127 + t104 * t139
                                + t106 * t140 + t126 + t107 * t139 + t109 * t140)
                            + 0.5
                                * (t126 + t127 + t128 + t129 + t131 + t134 + t136 + t137
                                    + t138 + t102 * t141 + t31 * t142 + t103 * t143 + t144 * t31
                                    + t102 * t145 + t103 * t146))
                    + front_wheel_rate * (0.5 * IFyy * t31 + 0.5 * t108))
            + pitch_rate
                * (0.5 * cos_steer * IFyy * front_wheel_rate
                    + lean_rate
                        * (0.5
                            * (cos_steer * t71 + cos_steer * t73 + t147 + t149 + t150
                                + t152 + t153 + t154 + t70 * t139 + t72 * t140 + t74 * t139
                                + t75 * t140)
                            + 0.5
                                * (t147 + t149 + t150 + t152 + t153 + t154 + t66 * t141
                                    + t42 * t142 + t69 * t143 + t145 * t66 + t144 * t42
                                    + t146 * t69))
                    + steer_rate
                        * (0.5
                            * (sin_lam * t141 + sin_lam * t145 + cos_lam * t143
                                + cos_lam * t146 + t155 + t156 + t157 + t158 + t159 + t160)
                            + 0.5
                                * (t155 + t156 + t157 + t158 + t159 + t160 + t83 * t139
                                    + t84 * t140 + t139 * t85 + t140 * t86))
                    + rear_wheel_rate
                        * (mR * t13 * t13 + IRyy + mB * t13 * t121 + mH * t13 * t133
                            + mF * t13 * t28)
                    + 0.5 * pitch_rate
                        * (cos_steer * (t142 + t144) + mR * (t13 * t13) + IRyy
                            + mB * (t121 * t121) + mB * (t130 * t130)
                            + mB * (t148 * t148) + IByy + mH * (t133 * t133)
                            + mH * (t135 * t135) + mH * (t151 * t151) + mF * (t28 * t28)
                            + mF * (t41 * t41) + mF * (t45 * t45) + t139 * t141
                            + t140 * t143 + t139 * t145 + t140 * t146)
                    + 0.5 * front_wheel_rate * t144)
            + 0.5 * (rear_wheel_rate * rear_wheel_rate)
                * (mR * (t13 * t13) + IRyy + mB * (t13 * t13) + mH * (t13 * t13)
                    + mF * (t13 * t13)),
    )
}
/// The constrained wheels' contact heights (m), zero in contact.
#[allow(non_snake_case, clippy::all)]
pub fn contact_heights(p: &[f64; 26usize], q: &[f64; 6usize]) -> [f64; 1usize] {
    let [w, c, lam, _, rR, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, rF, _, _, _,
    ] = *p;
    let [_, lean, pitch, steer, _, _] = *q;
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
pub fn contact(p: &[f64; 26usize], q: &[f64; 6usize]) -> Contact<1usize, 6usize> {
    let [w, c, lam, _, rR, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, rF, _, _, _,
    ] = *p;
    let [_, lean, pitch, steer, _, _] = *q;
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
            ],
        ],
    }
}
/// The potential energy of gravity and the joint springs (J).
#[allow(non_snake_case, clippy::all)]
pub fn potential_energy(p: &[f64; 26usize], q: &[f64; 6usize]) -> f64 {
    let [w, c, lam, g, rR, mR, _, _, xB, zB, mB, _, _, _, _, xH, zH, mH, _, _, _, _, rF,
    mF, _, _] = *p;
    let [_, lean, pitch, steer, _, _] = *q;
    let (sin_lam, cos_lam) = lam.sin_cos();
    let (sin_lean, cos_lean) = lean.sin_cos();
    let (sin_pitch, cos_pitch) = pitch.sin_cos();
    let (sin_steer, cos_steer) = steer.sin_cos();
    let t0 = cos_steer * rF * mF;
    let t1 = -cos_steer * c * mF + c * mF;
    let t2 = -xH;
    let t3 = cos_steer * (-w - c + xH) + w + c + t2;
    let t4 = -cos_steer * zH;
    g
        * (sin_lean * sin_lam * sin_steer * zH * mH
            - sin_lean * sin_lam * sin_steer * rF * mF
            + cos_lean
                * (sin_pitch * (w * mF + xB * mB)
                    + cos_pitch * (t0 - rR * mB - rR * mF - zB * mB)
                    + cos_lam
                        * (sin_pitch * sin_lam * (t0 - rF * mF)
                            + cos_pitch * sin_lam * t1
                            + cos_lam
                                * (sin_pitch * t1
                                    + cos_pitch * (-cos_steer * rF * mF + rF * mF)
                                    + mH * (sin_pitch * t3 + cos_pitch * (cos_steer * zH - zH)))
                            + mH
                                * (sin_pitch * sin_lam * (t4 + zH)
                                    + cos_pitch * sin_lam * t3)) + rR * mF + rR * (mR + mB)
                    + mH * (sin_pitch * xH + cos_pitch * (t4 - rR) + rR))
            + cos_lam
                * (sin_lean * sin_steer * c * mF
                    + mH * (sin_lean * sin_steer * c + sin_lean * sin_steer * (w + t2))))
}
/// The independent speeds of the steady motion at forward speed `v`.
#[allow(non_snake_case, clippy::all)]
pub fn steady_speeds(p: &[f64; 26usize], v: f64) -> [f64; 3usize] {
    let [_, _, _, _, rR, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _,
    ] = *p;
    [0.0, 0.0, -(1.0 / rR) * v]
}
/// Every body's mass centre, then every wheel's centre, relative to the root wheel's
/// contact point in heading axes (m).
#[allow(non_snake_case, clippy::all)]
pub fn positions(p: &[f64; 26usize], q: &[f64; 6usize]) -> [[f64; 3]; 4usize] {
    let [w, c, lam, _, rR, _, _, _, xB, zB, _, _, _, _, _, xH, zH, _, _, _, _, _, rF, _,
    _, _] = *p;
    let [_, lean, pitch, steer, _, _] = *q;
    let (sin_lam, cos_lam) = lam.sin_cos();
    let (sin_lean, cos_lean) = lean.sin_cos();
    let (sin_pitch, cos_pitch) = pitch.sin_cos();
    let (sin_steer, cos_steer) = steer.sin_cos();
    let t0 = rR + zB;
    let t1 = -rR;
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
            sin_pitch * t0 + cos_pitch * xB,
            sin_lean * (sin_pitch * xB + cos_pitch * (t1 - zB) + rR),
            cos_lean * (-sin_pitch * xB + cos_pitch * t0 + t1),
        ],
        [
            sin_pitch * t3 + cos_pitch * xH
                + cos_lam
                    * (sin_pitch * (sin_lam * cos_steer * t5 + sin_lam * t8)
                        + cos_pitch * (-sin_lam * cos_steer * zH + sin_lam * zH)
                        + cos_lam * (sin_pitch * t10 + cos_pitch * t11)),
            sin_lean
                * (sin_pitch * xH + cos_pitch * (t9 + t1)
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
                                + cos_lam * (sin_pitch * t13 + cos_pitch * t10)) + t1)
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
                * (sin_pitch * w + cos_pitch * (t15 + t1)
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
                                + cos_lam * (sin_pitch * t19 + cos_pitch * rF * t17)) + t1),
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
    out[..3usize * 6usize].copy_from_slice(a.as_flattened());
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
        independent_speeds: 3usize,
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
