//! The `cargo_bike` model's evaluators, generated from `model-spec/models/cargo_bike.toml`. Do not edit by hand.
//!
//! Regenerate with `cargo run -p bikedyn-codegen --release`.
//!
//! spec-sha256: 22c447b1a6b9a17bed8b3a95e3272aeff98fc93b587aca69ac239ebf8b6de675
//!
//! canonical form: 162 additions, 222 multiplications, 4 divisions, 0 square roots, 2 trigonometric calls
//!
//! velocity constraints: 114 additions, 235 multiplications, 1 divisions, 1 square roots, 8 trigonometric calls
//!
//! mass matrix, forcing, constraint rate, contact velocity: 1083 additions, 1761 multiplications, 2 divisions, 1 square roots, 10 trigonometric calls
//!
//! velocity constraints and motion in one pass: 1100 additions, 1779 multiplications, 2 divisions, 1 square roots, 10 trigonometric calls
//!
//! velocity constraints and kinetic energy in one pass: 650 additions, 1064 multiplications, 1 divisions, 1 square roots, 8 trigonometric calls
//!
//! contact heights and their Jacobian: 301 additions, 791 multiplications, 1 divisions, 1 square roots, 8 trigonometric calls
//!
//! contact heights: 38 additions, 81 multiplications, 1 divisions, 1 square roots, 8 trigonometric calls
//!
//! potential energy: 60 additions, 80 multiplications, 0 divisions, 0 square roots, 8 trigonometric calls
//!
//! positions: 126 additions, 186 multiplications, 0 divisions, 0 square roots, 8 trigonometric calls
use crate::{
    Body, Canonical, Contact, Coordinate, Dual, Dynamics, Input, JointSpring,
    MissingParameter, Nonlinear, Parameter, ParameterSource, Role, Roles, Scalar, Wheel,
    fixed_size_speeds,
};
pub const NAME: &str = "cargo_bike";
pub const DESCRIPTION: &str = "Cargo bicycle: the Whipple bicycle with a load box fixed to the front frame and a child seat with a child fixed to the rear frame";
/// Parameters in the order the evaluators take them (`p`).
#[allow(clippy::approx_constant)]
pub const PARAMETERS: [Parameter; 40usize] = [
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
    Parameter {
        name: "mL",
        unit: "kg",
        meaning: "load box mass",
        above: None,
        below: None,
        plausible: Some((0f64, 1000f64)),
    },
    Parameter {
        name: "xL",
        unit: "m",
        meaning: "load box mass centre, forward of the rear contact",
        above: None,
        below: None,
        plausible: Some((-10f64, 10f64)),
    },
    Parameter {
        name: "zL",
        unit: "m",
        meaning: "load box mass centre, below the ground (negative: above)",
        above: None,
        below: None,
        plausible: Some((-10f64, 0f64)),
    },
    Parameter {
        name: "ILxx",
        unit: "kg m^2",
        meaning: "load box moment of inertia about x at its mass centre",
        above: None,
        below: None,
        plausible: Some((0f64, 10000f64)),
    },
    Parameter {
        name: "ILyy",
        unit: "kg m^2",
        meaning: "load box moment of inertia about y at its mass centre",
        above: None,
        below: None,
        plausible: Some((0f64, 10000f64)),
    },
    Parameter {
        name: "ILzz",
        unit: "kg m^2",
        meaning: "load box moment of inertia about z at its mass centre",
        above: None,
        below: None,
        plausible: Some((0f64, 10000f64)),
    },
    Parameter {
        name: "ILxz",
        unit: "kg m^2",
        meaning: "load box inertia tensor entry xz at its mass centre",
        above: None,
        below: None,
        plausible: Some((-10000f64, 10000f64)),
    },
    Parameter {
        name: "mC",
        unit: "kg",
        meaning: "child and child seat mass",
        above: None,
        below: None,
        plausible: Some((0f64, 1000f64)),
    },
    Parameter {
        name: "xC",
        unit: "m",
        meaning: "child and child seat mass centre, forward of the rear contact",
        above: None,
        below: None,
        plausible: Some((-10f64, 10f64)),
    },
    Parameter {
        name: "zC",
        unit: "m",
        meaning: "child and child seat mass centre, below the ground (negative: above)",
        above: None,
        below: None,
        plausible: Some((-10f64, 0f64)),
    },
    Parameter {
        name: "ICxx",
        unit: "kg m^2",
        meaning: "child and child seat moment of inertia about x at its mass centre",
        above: None,
        below: None,
        plausible: Some((0f64, 10000f64)),
    },
    Parameter {
        name: "ICyy",
        unit: "kg m^2",
        meaning: "child and child seat moment of inertia about y at its mass centre",
        above: None,
        below: None,
        plausible: Some((0f64, 10000f64)),
    },
    Parameter {
        name: "ICzz",
        unit: "kg m^2",
        meaning: "child and child seat moment of inertia about z at its mass centre",
        above: None,
        below: None,
        plausible: Some((0f64, 10000f64)),
    },
    Parameter {
        name: "ICxz",
        unit: "kg m^2",
        meaning: "child and child seat inertia tensor entry xz at its mass centre",
        above: None,
        below: None,
        plausible: Some((-10000f64, 10000f64)),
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
pub const BODIES: [Body; 4usize] = [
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
    Body {
        name: "load_box",
        meaning: "load box",
        mass: "mL",
        mass_centre: "load_mass_centre",
        mass_centre_parameters: &["xL", "w", "c", "zL"],
        inertia: crate::Inertia {
            xx: "ILxx",
            yy: "ILyy",
            zz: "ILzz",
            xy: None,
            xz: Some("ILxz"),
            yz: None,
        },
    },
    Body {
        name: "child_seat",
        meaning: "child and child seat",
        mass: "mC",
        mass_centre: "child_mass_centre",
        mass_centre_parameters: &["xC", "zC", "rR"],
        inertia: crate::Inertia {
            xx: "ICxx",
            yy: "ICyy",
            zz: "ICzz",
            xy: None,
            xz: Some("ICxz"),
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
    /// load box mass (kg)
    pub mL: f64,
    /// load box mass centre, forward of the rear contact (m)
    pub xL: f64,
    /// load box mass centre, below the ground (negative: above) (m)
    pub zL: f64,
    /// load box moment of inertia about x at its mass centre (kg m^2)
    pub ILxx: f64,
    /// load box moment of inertia about y at its mass centre (kg m^2)
    pub ILyy: f64,
    /// load box moment of inertia about z at its mass centre (kg m^2)
    pub ILzz: f64,
    /// load box inertia tensor entry xz at its mass centre (kg m^2)
    pub ILxz: f64,
    /// child and child seat mass (kg)
    pub mC: f64,
    /// child and child seat mass centre, forward of the rear contact (m)
    pub xC: f64,
    /// child and child seat mass centre, below the ground (negative: above) (m)
    pub zC: f64,
    /// child and child seat moment of inertia about x at its mass centre (kg m^2)
    pub ICxx: f64,
    /// child and child seat moment of inertia about y at its mass centre (kg m^2)
    pub ICyy: f64,
    /// child and child seat moment of inertia about z at its mass centre (kg m^2)
    pub ICzz: f64,
    /// child and child seat inertia tensor entry xz at its mass centre (kg m^2)
    pub ICxz: f64,
}
impl Parameters {
    /// From values in [`PARAMETERS`] order.
    pub fn from_array(p: &[f64; 40usize]) -> Self {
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
            mL: p[26usize],
            xL: p[27usize],
            zL: p[28usize],
            ILxx: p[29usize],
            ILyy: p[30usize],
            ILzz: p[31usize],
            ILxz: p[32usize],
            mC: p[33usize],
            xC: p[34usize],
            zC: p[35usize],
            ICxx: p[36usize],
            ICyy: p[37usize],
            ICzz: p[38usize],
            ICxz: p[39usize],
        }
    }
    /// The values in [`PARAMETERS`] order.
    pub fn to_array(&self) -> [f64; 40usize] {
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
            self.mL,
            self.xL,
            self.zL,
            self.ILxx,
            self.ILyy,
            self.ILzz,
            self.ILxz,
            self.mC,
            self.xC,
            self.zC,
            self.ICxx,
            self.ICyy,
            self.ICzz,
            self.ICxz,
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
            mL: get("mL")?,
            xL: get("xL")?,
            zL: get("zL")?,
            ILxx: get("ILxx")?,
            ILyy: get("ILyy")?,
            ILzz: get("ILzz")?,
            ILxz: get("ILxz")?,
            mC: get("mC")?,
            xC: get("xC")?,
            zC: get("zC")?,
            ICxx: get("ICxx")?,
            ICyy: get("ICyy")?,
            ICzz: get("ICzz")?,
            ICxz: get("ICxz")?,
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
pub fn canonical<S: Scalar>(p: &[S; 40usize]) -> Canonical<2usize, S> {
    let [w, c, lam, _, rR, mR, IRxx, IRyy, xB, zB, mB, IBxx, _, IBzz, IBxz, xH, zH, mH,
    IHxx, _, IHzz, IHxz, rF, mF, IFxx, IFyy, mL, xL, zL, ILxx, _, ILzz, ILxz, mC, xC, zC,
    ICxx, _, ICzz, ICxz] = *p;
    let (sin_lam, cos_lam) = lam.sin_cos();
    let t0 = zL * zL;
    let t1 = mL * t0;
    let t2 = zH * zH;
    let t3 = t2 * mH;
    let t4 = rF * rF;
    let t5 = t4 * mF;
    let t6 = zH * mH;
    let t7 = mL * zL;
    let t8 = S::constant(1.0) / w;
    let t9 = S::constant(1.0) - t8 * xH;
    let t10 = S::constant(1.0) - t8 * xL;
    let t11 = -t8 * xB * zB * mB;
    let t12 = t8 * IBxz;
    let t13 = t8 * IHxz;
    let t14 = t8 * ILxz;
    let t15 = -t8 * mC * xC * zC;
    let t16 = t8 * ICxz;
    let t17 = sin_lam * (IHxx + IFxx + t1 + ILxx + t3 + t5)
        + cos_lam
            * (w * (t6 + t7)
                + c * (zH * mH * t9 + mL * zL * t10 + t11 + t12 + t13 + t14 + t15 + t16)
                - xH * zH * mH + IHxz - mL * xL * zL + ILxz);
    let t18 = w * (mH + mL);
    let t19 = -S::constant(2.0) * t8;
    let t20 = S::constant(1.0) / (w * w);
    let t21 = t20 * xH;
    let t22 = t20 * xL;
    let t23 = t20 * IRxx;
    let t24 = t20 * IBzz;
    let t25 = t20 * IHzz;
    let t26 = t20 * IFxx;
    let t27 = t20 * ILzz;
    let t28 = t20 * mC * (xC * xC);
    let t29 = t20 * ICzz;
    let t30 = t20 * (xB * xB) * mB;
    let t31 = xH * xH;
    let t32 = xL * xL;
    let t33 = -t8 * zH * mH;
    let t34 = t8 * rF * mF;
    let t35 = -t8 * mL * zL;
    let t36 = S::constant(1.0) / rR;
    let t37 = S::constant(1.0) / rF;
    let t38 = t8 * t37 * IFyy;
    let t39 = t8 * rR * mR - t8 * zB * mB + t33 + t34 + t35 - t8 * mC * zC
        + t8 * t36 * IRyy + t38;
    let t40 = rF * mF;
    let t41 = -t8 * xH * zH * mH;
    let t42 = -t8 * mL * xL * zL;
    let t43 = -t8;
    let t44 = c * (mH * (t43 + t21) + mL * (t43 + t22) + t20 * xB * mB + t20 * mC * xC);
    let t45 = -S::constant(1.0) + t8 * xH;
    let t46 = -S::constant(1.0) + t8 * xL;
    let t47 = -rF * mF;
    let t48 = t18 + c * (mH * t9 + mL * t10 - t8 * xB * mB - t8 * mC * xC) - xH * mH
        - mL * xL;
    let t49 = sin_lam * zH * mH - sin_lam * rF * mF + sin_lam * mL * zL + cos_lam * t48;
    Canonical {
        m: [
            [
                IRxx + IBxx + IHxx + IFxx + t1 + ILxx + mC * (zC * zC) + ICxx
                    + (rR * rR) * mR + (zB * zB) * mB + t3 + t5,
                t17,
            ],
            [
                t17,
                cos_lam
                    * (-S::constant(2.0) * sin_lam * xH * zH * mH
                        - S::constant(2.0) * sin_lam * mL * xL * zL
                        + sin_lam * (S::constant(2.0) * IHxz + S::constant(2.0) * ILxz)
                        + cos_lam
                            * (w
                                * (t18 + c * (S::constant(2.0) * mH + S::constant(2.0) * mL)
                                    - S::constant(2.0) * xH * mH - S::constant(2.0) * mL * xL)
                                + c
                                    * (c
                                        * (mH * (S::constant(1.0) + xH * (t19 + t21))
                                            + mL * (S::constant(1.0) + xL * (t19 + t22)) + t23 + t24
                                            + t25 + t26 + t27 + t28 + t29 + t30)
                                        + xH * mH * (-S::constant(4.0) + S::constant(2.0) * t8 * xH)
                                        + mL * xL * (-S::constant(4.0) + S::constant(2.0) * t8 * xL)
                                        + S::constant(2.0) * t8 * IHzz
                                        + S::constant(2.0) * t8 * IFxx
                                        + S::constant(2.0) * t8 * ILzz) + mH * (t31 - t2) - IHxx
                                + IHzz + mL * (t32 - t0) - ILxx + ILzz - t4 * mF)
                        + w
                            * (S::constant(2.0) * sin_lam * zH * mH
                                + S::constant(2.0) * sin_lam * mL * zL)
                        + c
                            * (sin_lam * mH
                                * (S::constant(2.0) * zH - S::constant(2.0) * t8 * xH * zH)
                                + sin_lam * mL
                                    * (S::constant(2.0) * zL - S::constant(2.0) * t8 * xL * zL)
                                + sin_lam
                                    * (S::constant(2.0) * t8 * IHxz
                                        + S::constant(2.0) * t8 * ILxz))) + IHxx + IFxx + t1 + ILxx
                    + t3 + t5,
            ],
        ],
        c0: [[S::constant(0.0), S::constant(0.0)], [S::constant(0.0), S::constant(0.0)]],
        c1: [
            [
                S::constant(0.0),
                cos_lam
                    * (c * t39 + t40 + t11 + t12 + t41 + t13 + t42 + t14 + t15 + t16
                        + t37 * IFyy),
            ],
            [
                cos_lam * (c * (-t8 * t36 * IRyy - t8 * t37 * IFyy) - t37 * IFyy),
                cos_lam
                    * (sin_lam * c * (t33 + t34 + t35)
                        + sin_lam * (t40 + t41 + t13 + t42 + t14)
                        + cos_lam
                            * (c
                                * (t44 + mH * (-S::constant(1.0) + t20 * t31)
                                    + mL * (-S::constant(1.0) + t20 * t32) + t23 + t24 + t25
                                    + t26 + t27 + t28 + t29 + t30) + xH * mH * t45
                                + mL * xL * t46 + t8 * IHzz + t8 * IFxx + t8 * ILzz)),
            ],
        ],
        k0: [
            [-rR * mR + zB * mB + t6 + t47 + t7 + mC * zC, t49],
            [
                t49,
                cos_lam * (sin_lam * t48 + cos_lam * (-zH * mH + t40 - mL * zL)) + t6
                    + t47 + t7,
            ],
        ],
        k2: [
            [S::constant(0.0), cos_lam * t39],
            [
                S::constant(0.0),
                cos_lam
                    * (sin_lam * (t34 + t38) - sin_lam * t8 * zH * mH
                        - sin_lam * t8 * mL * zL + cos_lam * (t44 + mH * t45 + mL * t46)),
            ],
        ],
        ks: [[S::constant(0.0), S::constant(0.0)], [S::constant(0.0), S::constant(0.0)]],
    }
}
/// The velocity constraints' matrix A(q): A u = 0, on f64 or dual numbers.
#[allow(non_snake_case, clippy::all)]
pub fn velocity_constraints<S: Scalar>(
    p: &[S; 40usize],
    q: &[S; 6usize],
) -> [[S; 6usize]; 3usize] {
    let [w, c, lam, _, rR, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, rF, _, _,
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _] = *p;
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
    p: &[S; 40usize],
    q: &[S; 6usize],
    u: &[S; 6usize],
    inputs: &[S; 2usize],
) -> Dynamics<6usize, 3usize, S> {
    let [w, c, lam, g, rR, mR, IRxx, IRyy, xB, zB, mB, IBxx, IByy, IBzz, IBxz, xH, zH,
    mH, IHxx, IHyy, IHzz, IHxz, rF, mF, IFxx, IFyy, mL, xL, zL, ILxx, ILyy, ILzz, ILxz,
    mC, xC, zC, ICxx, ICyy, ICzz, ICxz] = *p;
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
    let t1 = sin_pitch * ICzz + cos_pitch * ICxz;
    let t2 = sin_pitch * IRxx;
    let t3 = sin_pitch * IBxz + cos_pitch * IBxx;
    let t4 = sin_pitch * ICxz + cos_pitch * ICxx;
    let t5 = cos_pitch * IRxx;
    let t6 = cos_lean * rR;
    let t7 = sin_lean * rR;
    let t8 = sin_pitch * xB;
    let t9 = -rR;
    let t10 = t9 - zB;
    let t11 = cos_pitch * t10;
    let t12 = t8 + t11 + rR;
    let t13 = cos_lean * t12;
    let t14 = sin_lean * t12;
    let t15 = -cos_steer * zH;
    let t16 = t15 + t9;
    let t17 = t15 + zH;
    let t18 = -w;
    let t19 = -c;
    let t20 = t18 + t19 + xH;
    let t21 = -xH;
    let t22 = cos_steer * t20 + w + c + t21;
    let t23 = cos_steer * zH;
    let t24 = t23 - zH;
    let t25 = cos_lam
        * (sin_pitch * sin_lam * t17 + cos_pitch * sin_lam * t22
            + cos_lam * (sin_pitch * t22 + cos_pitch * t24));
    let t26 = sin_pitch * xH + cos_pitch * t16 + t25 + rR;
    let t27 = sin_lean * sin_steer * w;
    let t28 = sin_lean * sin_steer * c;
    let t29 = sin_lean * sin_lam * sin_steer * zH + cos_lean * t26
        + cos_lam * (t27 + t28 - sin_lean * sin_steer * xH);
    let t30 = -cos_lean * sin_lam * sin_steer * zH;
    let t31 = -cos_lean * sin_steer * w;
    let t32 = -cos_lean * sin_steer * c;
    let t33 = cos_lam * (t31 + t32 + cos_lean * sin_steer * xH);
    let t34 = sin_lean * t26 + t30 + t33;
    let t35 = cos_steer * rF;
    let t36 = t35 + t9;
    let t37 = -S::constant(1.0) + cos_steer;
    let t38 = sin_pitch * sin_lam * rF * t37;
    let t39 = -cos_steer * c + c;
    let t40 = S::constant(1.0) - cos_steer;
    let t41 = cos_pitch * rF * t40;
    let t42 = sin_pitch * w + cos_pitch * t36
        + cos_lam * (t38 + cos_pitch * sin_lam * t39 + cos_lam * (sin_pitch * t39 + t41))
        + rR;
    let t43 = -sin_lean * sin_lam * sin_steer * rF + sin_lean * cos_lam * sin_steer * c
        + cos_lean * t42;
    let t44 = cos_lean * sin_lam * sin_steer * rF;
    let t45 = -cos_lean * cos_lam * sin_steer * c;
    let t46 = sin_lean * t42 + t44 + t45;
    let t47 = -cos_steer * zL;
    let t48 = t47 + t9;
    let t49 = t47 + zL;
    let t50 = t18 + t19 + xL;
    let t51 = -xL;
    let t52 = cos_steer * t50 + w + c + t51;
    let t53 = cos_steer * zL;
    let t54 = t53 - zL;
    let t55 = cos_lam
        * (sin_pitch * sin_lam * t49 + cos_pitch * sin_lam * t52
            + cos_lam * (sin_pitch * t52 + cos_pitch * t54));
    let t56 = sin_pitch * xL + cos_pitch * t48 + t55 + rR;
    let t57 = sin_lean * sin_lam * sin_steer * zL + cos_lean * t56
        + cos_lam * (t27 + t28 - sin_lean * sin_steer * xL);
    let t58 = -cos_lean * sin_lam * sin_steer * zL;
    let t59 = cos_lam * (t31 + t32 + cos_lean * sin_steer * xL);
    let t60 = sin_lean * t56 + t58 + t59;
    let t61 = sin_pitch * xC;
    let t62 = t9 - zC;
    let t63 = cos_pitch * t62;
    let t64 = t61 + t63 + rR;
    let t65 = cos_lean * t64;
    let t66 = sin_lean * t64;
    let t67 = cos_pitch
        + cos_lam * (sin_pitch * sin_lam * t40 + cos_pitch * cos_lam * t37);
    let t68 = sin_pitch * cos_steer;
    let t69 = sin_pitch * cos_lam * t40;
    let t70 = cos_pitch * sin_lam;
    let t71 = -cos_pitch * sin_lam * cos_steer;
    let t72 = t68 + cos_lam * (t69 + t70 + t71);
    let t73 = IHxx * t67 + IHxz * t72;
    let t74 = sin_pitch * sin_lam - cos_pitch * cos_lam;
    let t75 = sin_steer * t74;
    let t76 = IHyy * t75;
    let t77 = IHzz * t72 + IHxz * t67;
    let t78 = ILxx * t67 + ILxz * t72;
    let t79 = ILyy * t75;
    let t80 = ILzz * t72 + ILxz * t67;
    let t81 = IFxx * t67;
    let t82 = IFyy * t75;
    let t83 = IFxx * t72;
    let t84 = w + c + t21;
    let t85 = sin_pitch * t84;
    let t86 = sin_lean * cos_pitch * sin_steer * zH - cos_lean * sin_lam * cos_steer * zH
        + cos_lam
            * (sin_lean * cos_lam * sin_steer * (t85 - cos_pitch * zH)
                + sin_lean * sin_steer
                    * (sin_pitch * sin_lam * zH + cos_pitch * sin_lam * t84)
                + cos_lean * cos_steer * t20);
    let t87 = sin_pitch * t20;
    let t88 = -sin_lean * sin_lam * cos_steer * zH
        - cos_lean * cos_pitch * sin_steer * zH
        + cos_lam
            * (sin_lean * cos_steer * t20
                + cos_lean * cos_lam * sin_steer * (t87 + cos_pitch * zH)
                + cos_lean * sin_steer
                    * (-sin_pitch * sin_lam * zH + cos_pitch * sin_lam * t20));
    let t89 = mH * (t29 * t86 + t34 * t88);
    let t90 = sin_pitch * c;
    let t91 = sin_lean
        * (-cos_pitch * sin_steer * rF
            + cos_lam
                * (cos_lam * sin_steer * (t90 + cos_pitch * rF)
                    + sin_steer * (-sin_pitch * sin_lam * rF + cos_pitch * sin_lam * c)))
        + cos_lean * sin_lam * cos_steer * rF - cos_lean * cos_lam * cos_steer * c;
    let t92 = -sin_pitch * c;
    let t93 = sin_lean * sin_lam * cos_steer * rF - sin_lean * cos_lam * cos_steer * c
        + cos_lean
            * (cos_pitch * sin_steer * rF
                + cos_lam
                    * (cos_lam * sin_steer * (t92 - cos_pitch * rF)
                        + sin_steer
                            * (sin_pitch * sin_lam * rF - cos_pitch * sin_lam * c)));
    let t94 = mF * (t43 * t91 + t46 * t93);
    let t95 = w + c + t51;
    let t96 = sin_pitch * t95;
    let t97 = sin_lean * cos_pitch * sin_steer * zL - cos_lean * sin_lam * cos_steer * zL
        + cos_lam
            * (sin_lean * cos_lam * sin_steer * (t96 - cos_pitch * zL)
                + sin_lean * sin_steer
                    * (sin_pitch * sin_lam * zL + cos_pitch * sin_lam * t95)
                + cos_lean * cos_steer * t50);
    let t98 = sin_pitch * t50;
    let t99 = -sin_lean * sin_lam * cos_steer * zL
        - cos_lean * cos_pitch * sin_steer * zL
        + cos_lam
            * (sin_lean * cos_steer * t50
                + cos_lean * cos_lam * sin_steer * (t98 + cos_pitch * zL)
                + cos_lean * sin_steer
                    * (-sin_pitch * sin_lam * zL + cos_pitch * sin_lam * t50));
    let t100 = mL * (t57 * t97 + t60 * t99);
    let t101 = sin_lam * IHxx + cos_lam * IHxz;
    let t102 = sin_lam * IHxz + cos_lam * IHzz;
    let t103 = sin_lam * ILxx + cos_lam * ILxz;
    let t104 = sin_lam * ILxz + cos_lam * ILzz;
    let t105 = sin_lam * IFxx;
    let t106 = cos_lam * IFxx;
    let t107 = cos_lean * cos_pitch;
    let t108 = -cos_lean * sin_pitch;
    let t109 = IBzz * t107 + IBxz * t108;
    let t110 = ICzz * t107 + ICxz * t108;
    let t111 = IRxx * t107;
    let t112 = IBxx * t108 + IBxz * t107;
    let t113 = ICxx * t108 + ICxz * t107;
    let t114 = IRxx * t108;
    let t115 = rR + zB;
    let t116 = sin_pitch * t115 + cos_pitch * xB;
    let t117 = mB * t13 * t116;
    let t118 = t23 + rR;
    let t119 = sin_lam * cos_steer * t84 + sin_lam * t20;
    let t120 = cos_lam
        * (sin_pitch * t119 + cos_pitch * (-sin_lam * cos_steer * zH + sin_lam * zH)
            + cos_lam * (sin_pitch * t17 + cos_pitch * t22));
    let t121 = sin_pitch * t118 + cos_pitch * xH + t120;
    let t122 = mH * t29 * t121;
    let t123 = -cos_steer * rF;
    let t124 = t123 + rR;
    let t125 = sin_lam * cos_steer * c - sin_lam * c;
    let t126 = t35 - rF;
    let t127 = cos_lam
        * (sin_pitch * t125 + cos_pitch * (sin_lam * cos_steer * rF - sin_lam * rF)
            + cos_lam * (sin_pitch * t126 + cos_pitch * t39));
    let t128 = sin_pitch * t124 + cos_pitch * w + t127;
    let t129 = mF * t43 * t128;
    let t130 = t53 + rR;
    let t131 = sin_lam * cos_steer * t95 + sin_lam * t50;
    let t132 = cos_lam
        * (sin_pitch * t131 + cos_pitch * (-sin_lam * cos_steer * zL + sin_lam * zL)
            + cos_lam * (sin_pitch * t49 + cos_pitch * t52));
    let t133 = sin_pitch * t130 + cos_pitch * xL + t132;
    let t134 = mL * t57 * t133;
    let t135 = rR + zC;
    let t136 = sin_pitch * t135 + cos_pitch * xC;
    let t137 = mC * t65 * t136;
    let t138 = -sin_pitch;
    let t139 = sin_lean * cos_lam * sin_steer
        + cos_lean * (t138 + cos_lam * (t69 + cos_pitch * sin_lam * t40));
    let t140 = -sin_lean * sin_lam * sin_steer
        + cos_lean
            * (cos_pitch * cos_steer
                + cos_lam * (cos_pitch * cos_lam * t40 + sin_lam * (t138 + t68)));
    let t141 = IHxx * t139 + IHxz * t140;
    let t142 = sin_lean * cos_steer;
    let t143 = sin_pitch * cos_lam + t70;
    let t144 = t142 + cos_lean * sin_steer * t143;
    let t145 = IHyy * t144;
    let t146 = IHzz * t140 + IHxz * t139;
    let t147 = ILxx * t139 + ILxz * t140;
    let t148 = ILyy * t144;
    let t149 = ILzz * t140 + ILxz * t139;
    let t150 = IFxx * t139;
    let t151 = IFyy * t144;
    let t152 = IFxx * t140;
    let t153 = sin_lean * t116;
    let t154 = cos_lean * (sin_pitch * t10 - cos_pitch * xB);
    let t155 = mB * (t13 * t153 + t14 * t154);
    let t156 = sin_lean * t121;
    let t157 = sin_lam * cos_steer * zH - sin_lam * zH;
    let t158 = cos_steer * t84 + t18 + t19 + xH;
    let t159 = cos_lean
        * (sin_pitch * t16 - cos_pitch * xH
            + cos_lam
                * (sin_pitch * (sin_lam * cos_steer * t20 + sin_lam * t84)
                    + cos_pitch * t157
                    + cos_lam * (sin_pitch * t24 + cos_pitch * t158)));
    let t160 = mH * (t29 * t156 + t34 * t159);
    let t161 = sin_lean * t128;
    let t162 = -sin_lam * cos_steer * rF + sin_lam * rF;
    let t163 = cos_steer * c + t19;
    let t164 = cos_lean
        * (sin_pitch * t36 - cos_pitch * w
            + cos_lam
                * (sin_pitch * (-sin_lam * cos_steer * c + sin_lam * c)
                    + cos_pitch * t162
                    + cos_lam * (sin_pitch * (t123 + rF) + cos_pitch * t163)));
    let t165 = mF * (t43 * t161 + t46 * t164);
    let t166 = sin_lean * t133;
    let t167 = sin_lam * cos_steer * zL - sin_lam * zL;
    let t168 = cos_steer * t95 + t18 + t19 + xL;
    let t169 = cos_lean
        * (sin_pitch * t48 - cos_pitch * xL
            + cos_lam
                * (sin_pitch * (sin_lam * cos_steer * t50 + sin_lam * t95)
                    + cos_pitch * t167
                    + cos_lam * (sin_pitch * t54 + cos_pitch * t168)));
    let t170 = mL * (t57 * t166 + t60 * t169);
    let t171 = sin_lean * t136;
    let t172 = cos_lean * (sin_pitch * t62 - cos_pitch * xC);
    let t173 = mC * (t65 * t171 + t66 * t172);
    let t174 = cos_lam * sin_steer;
    let t175 = -sin_lam * sin_steer;
    let t176 = IHxx * t174 + IHxz * t175;
    let t177 = cos_steer * IHyy;
    let t178 = IHzz * t175 + IHxz * t174;
    let t179 = ILxx * t174 + ILxz * t175;
    let t180 = cos_steer * ILyy;
    let t181 = ILzz * t175 + ILxz * t174;
    let t182 = IFxx * t174;
    let t183 = cos_steer * IFyy;
    let t184 = IFxx * t175;
    let t185 = sin_steer
        * (-sin_pitch * zH
            + cos_lam
                * (sin_pitch * sin_lam * t20 + cos_pitch * sin_lam * zH
                    + cos_lam * (sin_pitch * zH + cos_pitch * t84)));
    let t186 = sin_steer
        * (sin_pitch * rF
            + cos_lam
                * (-sin_pitch * sin_lam * c - cos_pitch * sin_lam * rF
                    + cos_lam * (-sin_pitch * rF + cos_pitch * c)));
    let t187 = sin_steer
        * (-sin_pitch * zL
            + cos_lam
                * (sin_pitch * sin_lam * t50 + cos_pitch * sin_lam * zL
                    + cos_lam * (sin_pitch * zL + cos_pitch * t95)));
    let t188 = mH * t185 * t9 + mF * t186 * t9 + mL * t187 * t9;
    let t189 = -sin_pitch * xH;
    let t190 = cos_pitch * t118;
    let t191 = cos_lam * (sin_pitch * t158 + cos_pitch * t17);
    let t192 = cos_lam * (sin_pitch * sin_lam * t24 + cos_pitch * sin_lam * t158 + t191);
    let t193 = cos_lean * sin_steer * w;
    let t194 = cos_lean * sin_steer * c;
    let t195 = sin_lean * (t189 + t190 + t192 + t9) + cos_lean * sin_lam * sin_steer * zH
        + cos_lam * (t193 + t194 - cos_lean * sin_steer * xH);
    let t196 = mH * (t185 * t195 + t86 * t121);
    let t197 = -sin_pitch * w;
    let t198 = cos_pitch * t124;
    let t199 = sin_pitch * sin_lam * rF * t40;
    let t200 = sin_pitch * t163;
    let t201 = cos_pitch * rF * t37;
    let t202 = sin_lean
        * (t197 + t198
            + cos_lam * (t199 + cos_pitch * sin_lam * t163 + cos_lam * (t200 + t201))
            + t9) - cos_lean * sin_lam * sin_steer * rF
        + cos_lean * cos_lam * sin_steer * c;
    let t203 = mF * (t186 * t202 + t91 * t128);
    let t204 = -sin_pitch * xL;
    let t205 = cos_pitch * t130;
    let t206 = cos_lam * (sin_pitch * t168 + cos_pitch * t49);
    let t207 = cos_lam * (sin_pitch * sin_lam * t54 + cos_pitch * sin_lam * t168 + t206);
    let t208 = sin_lean * (t204 + t205 + t207 + t9) + cos_lean * sin_lam * sin_steer * zL
        + cos_lam * (t193 + t194 - cos_lean * sin_steer * xL);
    let t209 = mL * (t187 * t208 + t97 * t133);
    let t210 = t189 + t190 + cos_lam * (sin_pitch * t157 + cos_pitch * t119 + t191) + t9;
    let t211 = mH * (t185 * t210 + t86 * t156 + t88 * t159);
    let t212 = t197 + t198
        + cos_lam
            * (sin_pitch * t162 + cos_pitch * t125 + cos_lam * (t200 + cos_pitch * t126))
        + t9;
    let t213 = mF * (t186 * t212 + t91 * t161 + t93 * t164);
    let t214 = t204 + t205 + cos_lam * (sin_pitch * t167 + cos_pitch * t131 + t206) + t9;
    let t215 = mL * (t187 * t214 + t97 * t166 + t99 * t169);
    let t216 = -sin_lean * rR;
    let t217 = mR * t9 * t216;
    let t218 = -sin_pitch * xB;
    let t219 = cos_pitch * t115;
    let t220 = t218 + t219 + t9;
    let t221 = sin_lean * t220;
    let t222 = mB * t9 * t221;
    let t223 = mH * t9 * t195;
    let t224 = mF * t9 * t202;
    let t225 = mL * t9 * t208;
    let t226 = -sin_pitch * xC;
    let t227 = cos_pitch * t135;
    let t228 = t226 + t227 + t9;
    let t229 = sin_lean * t228;
    let t230 = mC * t9 * t229;
    let t231 = sin_lean * IRyy;
    let t232 = mR * t9 * t9 + IRyy + mB * t9 * t220 + mH * t9 * t210 + mF * t9 * t212
        + mL * t9 * t214 + mC * t9 * t228;
    let t233 = sin_lean * IByy;
    let t234 = sin_lean * ICyy;
    let t235 = mR * t216 * t9;
    let t236 = mB * (t221 * t220 + t116 * t153);
    let t237 = mH * (t195 * t210 + t121 * t156);
    let t238 = mF * (t202 * t212 + t128 * t161);
    let t239 = mL * (t208 * t214 + t133 * t166);
    let t240 = mC * (t229 * t228 + t136 * t171);
    let t241 = -sin_lean * yaw_rate;
    let t242 = -cos_lean * sin_pitch * yaw_rate * pitch_rate
        + cos_pitch * lean_rate * (t241 + pitch_rate);
    let t243 = sin_lean * yaw_rate;
    let t244 = -pitch_rate;
    let t245 = -cos_lean * cos_pitch * yaw_rate * pitch_rate
        + sin_pitch * lean_rate * (t243 + t244);
    let t246 = -cos_lean * sin_pitch * yaw_rate;
    let t247 = cos_pitch * lean_rate;
    let t248 = t246 + t247;
    let t249 = t243 + pitch_rate;
    let t250 = IByy * t249;
    let t251 = cos_lean * cos_pitch * yaw_rate;
    let t252 = sin_pitch * lean_rate;
    let t253 = t251 + t252;
    let t254 = IBxx * t248 + IBxz * t253;
    let t255 = IBzz * t242 + IBxz * t245 + t248 * t250 - t249 * t254;
    let t256 = ICyy * t249;
    let t257 = ICxx * t248 + ICxz * t253;
    let t258 = ICzz * t242 + ICxz * t245 + t248 * t256 - t249 * t257;
    let t259 = IRyy * (t243 + rear_wheel_rate + pitch_rate);
    let t260 = IRxx * t248;
    let t261 = IRxx * t242 + t248 * t259 - t249 * t260;
    let t262 = IBzz * t253 + IBxz * t248;
    let t263 = IBxx * t245 + IBxz * t242 + t249 * t262 - t253 * t250;
    let t264 = ICzz * t253 + ICxz * t248;
    let t265 = ICxx * t245 + ICxz * t242 + t249 * t264 - t253 * t256;
    let t266 = IRxx * t253;
    let t267 = IRxx * t245 + t249 * t266 - t253 * t259;
    let t268 = sin_lean * (t8 + t11);
    let t269 = cos_lean * pitch_rate;
    let t270 = lean_rate * t268 - t116 * t269;
    let t271 = lean_rate * lean_rate;
    let t272 = t241 - rear_wheel_rate + t244;
    let t273 = rR * (-sin_lean * t271 + yaw_rate * t272);
    let t274 = cos_lean * lean_rate * pitch_rate;
    let t275 = cos_lean * (t218 + t219);
    let t276 = -cos_lean * yaw_rate * pitch_rate;
    let t277 = sin_lean * pitch_rate;
    let t278 = t277 + yaw_rate;
    let t279 = -t268 * t278 + t275 * t269;
    let t280 = -mB
        * (-lean_rate * t270 + t273 + t116 * t274 - t275 * t276 + t278 * t279);
    let t281 = -lean_rate * t275 + t116 * t278;
    let t282 = cos_lean * rR * t271;
    let t283 = -sin_lean * pitch_rate;
    let t284 = lean_rate * (t283 + yaw_rate);
    let t285 = mB
        * (g - (lean_rate * t281 + t282 - t116 * t284 + t268 * t276 - t269 * t279));
    let t286 = w + c;
    let t287 = sin_lean * (sin_pitch * t286 - cos_pitch * rR);
    let t288 = sin_pitch * rR + cos_pitch * t286;
    let t289 = lean_rate * t287 - t288 * t269;
    let t290 = cos_lean * (sin_pitch * (t18 + t19) + cos_pitch * rR);
    let t291 = -t287 * t278 + t290 * t269;
    let t292 = -lean_rate * t289 + t273 + t288 * t274 - t290 * t276 + t278 * t291;
    let t293 = sin_pitch * cos_steer * zH + cos_pitch * t20 + t120;
    let t294 = -sin_pitch * cos_lam - cos_pitch * sin_lam;
    let t295 = t274
        + steer_rate * (sin_lean * lean_rate * t74 + cos_lean * pitch_rate * t294);
    let t296 = -sin_lean * sin_steer * w;
    let t297 = -sin_lean * sin_steer * c;
    let t298 = -sin_lean * sin_lam * sin_steer * zH
        + cos_lean * (t85 + cos_pitch * cos_steer * zH + t192)
        + cos_lam * (t296 + t297 + sin_lean * sin_steer * xH);
    let t299 = -sin_pitch * sin_lam + cos_pitch * cos_lam;
    let t300 = t276 + steer_rate * (sin_lean * yaw_rate * t299 + pitch_rate * t299);
    let t301 = lean_rate + steer_rate * t143;
    let t302 = sin_lean * steer_rate * t74 + t269;
    let t303 = sin_lean * (t87 - cos_pitch * cos_steer * zH + t25) + t30 + t33;
    let t304 = -t293 * t302 + t303 * t301;
    let t305 = t277 + cos_lean * steer_rate * t299 + yaw_rate;
    let t306 = -t303 * t305 + t298 * t302;
    let t307 = -mH * (t292 + t293 * t295 - t298 * t300 - t301 * t304 + t305 * t306);
    let t308 = -lean_rate * t290 + t288 * t278;
    let t309 = lean_rate * t308 + t282 - t288 * t284 + t287 * t276 - t269 * t291;
    let t310 = sin_pitch * cos_lam * pitch_rate + cos_pitch * sin_lam * pitch_rate;
    let t311 = sin_lean * t310;
    let t312 = t284
        + steer_rate
            * (t311 + sin_pitch * cos_lam * yaw_rate + cos_pitch * sin_lam * yaw_rate
                + lean_rate
                    * (cos_lean * sin_pitch * sin_lam - cos_lean * cos_pitch * cos_lam));
    let t313 = t293 * t305 - t298 * t301;
    let t314 = mH * (g - (t309 - t293 * t312 + t303 * t300 + t301 * t313 - t302 * t306));
    let t315 = -sin_lean + t142;
    let t316 = -sin_pitch * lean_rate * pitch_rate
        + cos_lam
            * (cos_lam
                * (lean_rate
                    * (sin_pitch * pitch_rate * t40 - cos_pitch * sin_steer * steer_rate)
                    + yaw_rate
                        * (cos_lean * sin_pitch * sin_steer * steer_rate
                            + cos_lean * cos_pitch * pitch_rate * t40
                            + sin_pitch * lean_rate * t315))
                + cos_steer * steer_rate * pitch_rate
                + lean_rate
                    * (sin_pitch * sin_lam * sin_steer * steer_rate
                        + cos_pitch * sin_lam * pitch_rate * t40)
                + yaw_rate
                    * (sin_lean * cos_steer * steer_rate
                        + cos_lean * sin_pitch * sin_lam * pitch_rate * t37
                        + cos_lean * cos_pitch * sin_lam * sin_steer * steer_rate
                        + lean_rate
                            * (cos_lean * sin_steer + cos_pitch * sin_lam * t315)))
        + yaw_rate
            * (sin_lean * sin_pitch * lean_rate - cos_lean * cos_pitch * pitch_rate);
    let t317 = -sin_lam * cos_steer * steer_rate * pitch_rate
        + cos_lam
            * (cos_lam
                * (lean_rate
                    * (sin_pitch * sin_steer * steer_rate
                        + cos_pitch * (-cos_steer * pitch_rate + pitch_rate))
                    + yaw_rate
                        * (cos_lean * sin_pitch * cos_steer * pitch_rate
                            - cos_lean * sin_pitch * pitch_rate
                            + cos_lean * cos_pitch * sin_steer * steer_rate
                            + cos_pitch * lean_rate * t315))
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
    let t318 = sin_lean * cos_steer * yaw_rate;
    let t319 = sin_steer
        * (cos_lean * yaw_rate * t143 + sin_pitch * sin_lam * lean_rate
            - cos_pitch * cos_lam * lean_rate);
    let t320 = cos_steer * pitch_rate;
    let t321 = t318 + t319 + t320;
    let t322 = sin_lam * (-sin_lean * sin_steer * yaw_rate - sin_steer * pitch_rate)
        + cos_lam
            * (sin_lam
                * (t246 + t247
                    + cos_steer
                        * (cos_lean * sin_pitch * yaw_rate - cos_pitch * lean_rate))
                + cos_lam
                    * (t251 + t252
                        + cos_steer
                            * (-cos_lean * cos_pitch * yaw_rate - sin_pitch * lean_rate))
                + steer_rate) + cos_steer * t253;
    let t323 = sin_lam * steer_rate;
    let t324 = t246 + t247 + t323
        + cos_lam
            * (sin_pitch * sin_lam * lean_rate * t40
                + cos_lam
                    * (cos_lean * sin_pitch * yaw_rate * t40
                        + cos_pitch * lean_rate * t37) + sin_steer * pitch_rate
                + yaw_rate
                    * (sin_lean * sin_steer + cos_lean * cos_pitch * sin_lam * t40));
    let t325 = IHzz * t322 + IHxz * t324;
    let t326 = IHyy * t321;
    let t327 = IHxx * t316 + IHxz * t317 + t321 * t325 - t322 * t326;
    let t328 = -sin_pitch * sin_lam * pitch_rate;
    let t329 = cos_pitch * cos_lam * pitch_rate;
    let t330 = sin_pitch * sin_lam * cos_steer - cos_pitch * cos_lam * cos_steer;
    let t331 = sin_pitch * cos_lam * cos_steer + cos_pitch * sin_lam * cos_steer;
    let t332 = sin_steer
        * (lean_rate * t310 - steer_rate * pitch_rate
            + yaw_rate
                * (-sin_lean * steer_rate + cos_lean * (t328 + t329)
                    + lean_rate
                        * (-sin_lean * sin_pitch * cos_lam
                            - sin_lean * cos_pitch * sin_lam)))
        + lean_rate * steer_rate * t330
        + yaw_rate * (cos_lean * cos_steer * lean_rate + cos_lean * steer_rate * t331);
    let t333 = IHxx * t324 + IHxz * t322;
    let t334 = IHyy * t332 - t324 * t325 + t322 * t333;
    let t335 = IHzz * t317 + IHxz * t316 + t324 * t326 - t321 * t333;
    let t336 = sin_pitch * cos_steer * zL + cos_pitch * t50 + t132;
    let t337 = -sin_lean * sin_lam * sin_steer * zL
        + cos_lean * (t96 + cos_pitch * cos_steer * zL + t207)
        + cos_lam * (t296 + t297 + sin_lean * sin_steer * xL);
    let t338 = sin_lean * (t98 - cos_pitch * cos_steer * zL + t55) + t58 + t59;
    let t339 = -t336 * t302 + t338 * t301;
    let t340 = -t338 * t305 + t337 * t302;
    let t341 = -mL * (t292 + t336 * t295 - t337 * t300 - t301 * t339 + t305 * t340);
    let t342 = t336 * t305 - t337 * t301;
    let t343 = mL * (g - (t309 - t336 * t312 + t338 * t300 + t301 * t342 - t302 * t340));
    let t344 = ILzz * t322 + ILxz * t324;
    let t345 = ILyy * t321;
    let t346 = ILxx * t316 + ILxz * t317 + t321 * t344 - t322 * t345;
    let t347 = ILxx * t324 + ILxz * t322;
    let t348 = ILyy * t332 - t324 * t344 + t322 * t347;
    let t349 = ILzz * t317 + ILxz * t316 + t324 * t345 - t321 * t347;
    let t350 = sin_lean * (t61 + t63);
    let t351 = lean_rate * t350 - t136 * t269;
    let t352 = cos_lean * (t226 + t227);
    let t353 = -t350 * t278 + t352 * t269;
    let t354 = -mC
        * (-lean_rate * t351 + t273 + t136 * t274 - t352 * t276 + t278 * t353);
    let t355 = -lean_rate * t352 + t136 * t278;
    let t356 = mC
        * (g - (lean_rate * t355 + t282 - t136 * t284 + t350 * t276 - t269 * t353));
    let t357 = -sin_pitch * cos_steer * rF - cos_pitch * c + t127;
    let t358 = sin_lean * sin_lam * sin_steer * rF - sin_lean * cos_lam * sin_steer * c
        + cos_lean
            * (t90 - cos_pitch * cos_steer * rF
                + cos_lam
                    * (t199 + cos_pitch * sin_lam * c * t37
                        + cos_lam * (sin_pitch * c * t37 + t201)));
    let t359 = sin_lean
        * (t92 + cos_pitch * cos_steer * rF
            + cos_lam
                * (t38 + cos_pitch * sin_lam * c * t40
                    + cos_lam * (sin_pitch * c * t40 + t41))) + t44 + t45;
    let t360 = -t357 * t302 + t359 * t301;
    let t361 = -t359 * t305 + t358 * t302;
    let t362 = t292 + t357 * t295 - t358 * t300 - t301 * t360 + t305 * t361;
    let t363 = -mF * t362;
    let t364 = t357 * t305 - t358 * t301;
    let t365 = t309 - t357 * t312 + t359 * t300 + t301 * t364 - t302 * t361;
    let t366 = mF * (g - t365);
    let t367 = IFxx * t322;
    let t368 = IFyy * (t318 + t319 + t320 + front_wheel_rate);
    let t369 = IFxx * t316 + t321 * t367 - t322 * t368;
    let t370 = IFxx * t324;
    let t371 = IFyy * t332 - t324 * t367 + t322 * t370;
    let t372 = IFxx * t317 + t324 * t368 - t321 * t370;
    let t373 = -S::constant(2.0) * cos_lean * rR * lean_rate * yaw_rate;
    let t374 = t373 - t287 * t274 + t290 * t284 + t269 * t289 - t278 * t308;
    let t375 = -mH * (t374 - t303 * t295 + t298 * t312 + t302 * t304 - t305 * t313);
    let t376 = -mL * (t374 - t338 * t295 + t337 * t312 + t302 * t339 - t305 * t342);
    let t377 = t374 - t359 * t295 + t358 * t312 + t302 * t360 - t305 * t364;
    let t378 = -mF * t377;
    let t379 = -mB * (t373 - t268 * t274 + t275 * t284 + t269 * t270 - t278 * t281);
    let t380 = -mC * (t373 - t350 * t274 + t352 * t284 + t269 * t351 - t278 * t355);
    let t381 = -mR * t373;
    let t382 = cos_lean * lean_rate * yaw_rate;
    let t383 = -(IRyy * t382 - t248 * t266 + t253 * t260);
    let t384 = -(IByy * t382 - t248 * t262 + t253 * t254);
    let t385 = -(ICyy * t382 - t248 * t264 + t253 * t257);
    let t386 = -t371;
    let t387 = cos_lam * cos_lam;
    let t388 = cos_pitch
        * (-S::constant(2.0) * sin_pitch * sin_lam * cos_lam
            + cos_pitch * (-S::constant(1.0) + S::constant(2.0) * t387));
    let t389 = -t387;
    let t390 = cos_steer * cos_steer;
    let t391 = cos_pitch
        * (S::constant(2.0) * sin_pitch * sin_lam * cos_lam
            + cos_pitch * (S::constant(1.0) - S::constant(2.0) * t387));
    let t392 = S::constant(1.0)
        + cos_lean
            * (cos_lean * (t388 + t389 + t390 * (S::constant(1.0) + t391 + t387))
                + cos_steer
                    * (-S::constant(2.0) * sin_lean * sin_pitch * cos_lam * sin_steer
                        - S::constant(2.0) * sin_lean * cos_pitch * sin_lam * sin_steer))
        - t390;
    let t393 = S::constant(1.0) / t392.sqrt();
    let t394 = sin_pitch * cos_lam * sin_steer + cos_pitch * sin_lam * sin_steer;
    let t395 = sin_lean * cos_steer * front_wheel_rate + t277
        + cos_lean
            * (-sin_pitch * sin_lam * steer_rate + cos_pitch * cos_lam * steer_rate
                + front_wheel_rate * t394) + yaw_rate;
    let t396 = sin_lean * sin_steer * t294 + cos_lean * cos_steer;
    let t397 = -cos_lean * pitch_rate * t75 + lean_rate * t396
        + steer_rate * (sin_lean * t75 * t299 + t396 * t143);
    let t398 = t395 * t396 * t397;
    let t399 = -sin_pitch * cos_lam * sin_steer - cos_pitch * sin_lam * sin_steer;
    let t400 = sin_lean
        * (sin_pitch * sin_lam * steer_rate - cos_pitch * cos_lam * steer_rate
            + front_wheel_rate * t399) + cos_lean * cos_steer * front_wheel_rate + t269;
    let t401 = -lean_rate * t144 + steer_rate * (cos_lean * t75 * t299 + t144 * t294)
        + t75 * t278;
    let t402 = t393 * t393;
    let t403 = rF * t393
        * (cos_lean
            * (sin_lean * (t391 + t387 + t390 * (-S::constant(1.0) + t388 + t389))
                + cos_lean * cos_steer
                    * (-S::constant(2.0) * sin_pitch * cos_lam * sin_steer
                        - S::constant(2.0) * cos_pitch * sin_lam * sin_steer))
            + cos_steer * t394);
    let t404 = sin_lean * lean_rate * steer_rate * t74
        + cos_lean
            * (lean_rate * pitch_rate
                + steer_rate
                    * (-sin_pitch * cos_lam * pitch_rate
                        - cos_pitch * sin_lam * pitch_rate)
                + front_wheel_rate
                    * (-sin_pitch * sin_lam * sin_steer * pitch_rate
                        + cos_pitch * cos_lam * sin_steer * pitch_rate
                        + cos_steer * lean_rate + steer_rate * t331))
        + front_wheel_rate
            * (-sin_lean * sin_steer * steer_rate + sin_lean * lean_rate * t399);
    let t405 = rF * t393 * t392;
    let t406 = -sin_lean * lean_rate * pitch_rate + lean_rate * yaw_rate
        + steer_rate
            * (t311 + sin_pitch * (cos_lean * sin_lam * lean_rate + cos_lam * yaw_rate)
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
                    * (sin_lean * (-sin_pitch * cos_lam * cos_steer + t71)
                        - cos_lean * sin_steer));
    let t407 = -t395 * t75 * t397;
    let t408 = sin_pitch
        * (sin_lam * sin_steer * front_wheel_rate + cos_lam * steer_rate)
        + cos_pitch * (t323 - cos_lam * sin_steer * front_wheel_rate) + lean_rate;
    let t409 = cos_lean * pitch_rate * t144
        + steer_rate * (sin_lean * t144 * t74 + cos_lean * t396 * t74)
        + t396 * (t283 - yaw_rate);
    let t410 = rF * t393
        * (-sin_lean * sin_pitch * sin_lam * sin_steer * cos_steer
            + sin_lean * cos_pitch * cos_lam * sin_steer * cos_steer
            + cos_lean
                * (cos_pitch
                    * (t138 + sin_pitch * t390
                        + cos_pitch * cos_lam
                            * (S::constant(2.0) * sin_lam
                                - S::constant(2.0) * sin_lam * t390)
                        + t387
                            * (S::constant(2.0) * sin_pitch
                                - S::constant(2.0) * sin_pitch * t390))
                    + cos_lam * (-sin_lam + sin_lam * t390)));
    let t411 = t276
        + steer_rate
            * (t328 + t329
                + yaw_rate
                    * (-sin_lean * sin_pitch * sin_lam + sin_lean * cos_pitch * cos_lam))
        + front_wheel_rate
            * (sin_pitch * cos_lam * sin_steer * pitch_rate
                + cos_pitch * sin_lam * sin_steer * pitch_rate + steer_rate * t330
                + yaw_rate
                    * (sin_lean * sin_pitch * cos_lam * sin_steer
                        + sin_lean * cos_pitch * sin_lam * sin_steer
                        - cos_lean * cos_steer));
    let t412 = -t408 * t396 + t400 * t75;
    let t413 = S::constant(1.0) / cos_lean;
    let t414 = -sin_lean * lean_rate;
    let t415 = cos_lean * lean_rate;
    let t416 = t413 * t413;
    let t417 = cos_lean * cos_lean;
    let t418 = -cos_lean * yaw_rate;
    Dynamics {
        mass_matrix: [
            [
                sin_pitch * (t0 + t1 + t2) + cos_pitch * (t3 + t4 + t5)
                    + mR * (t6 * t6 + t7 * t7) + mB * (t13 * t13 + t14 * t14)
                    + mH * (t29 * t29 + t34 * t34) + mF * (t43 * t43 + t46 * t46)
                    + mL * (t57 * t57 + t60 * t60) + mC * (t65 * t65 + t66 * t66)
                    + t67 * t73 + t75 * t76 + t72 * t77 + t67 * t78 + t75 * t79
                    + t72 * t80 + t67 * t81 + t75 * t82 + t72 * t83,
                t89 + t94 + t100 + t67 * t101 + t72 * t102 + t67 * t103 + t72 * t104
                    + t67 * t105 + t72 * t106,
                S::constant(0.0),
                sin_pitch * (t109 + t110 + t111) + cos_pitch * (t112 + t113 + t114)
                    + t117 + t122 + t129 + t134 + t137 + t67 * t141 + t75 * t145
                    + t72 * t146 + t67 * t147 + t75 * t148 + t72 * t149 + t67 * t150
                    + t75 * t151 + t72 * t152,
                t155 + t160 + t165 + t170 + t173 + t67 * t176 + t75 * t177 + t72 * t178
                    + t67 * t179 + t75 * t180 + t72 * t181 + t67 * t182 + t75 * t183
                    + t72 * t184,
                t82,
            ],
            [
                sin_lam * (t73 + t78 + t81) + cos_lam * (t77 + t80 + t83) + t89 + t94
                    + t100,
                sin_lam * (t101 + t103 + t105) + cos_lam * (t102 + t104 + t106)
                    + mH * (t185 * t185 + t86 * t86 + t88 * t88)
                    + mF * (t186 * t186 + t91 * t91 + t93 * t93)
                    + mL * (t187 * t187 + t97 * t97 + t99 * t99),
                t188,
                sin_lam * (t141 + t147 + t150) + cos_lam * (t146 + t149 + t152) + t196
                    + t203 + t209,
                sin_lam * (t176 + t179 + t182) + cos_lam * (t178 + t181 + t184) + t211
                    + t213 + t215,
                S::constant(0.0),
            ],
            [
                S::constant(0.0),
                t188,
                mR * (t9 * t9) + IRyy + mB * (t9 * t9) + mH * (t9 * t9) + mF * (t9 * t9)
                    + mL * (t9 * t9) + mC * (t9 * t9),
                t217 + t222 + t223 + t224 + t225 + t230 + t231,
                t232,
                S::constant(0.0),
            ],
            [
                t117 + t122 + t129 + t134 + t137 + t3 * t108 + t0 * t107 + t73 * t139
                    + t76 * t144 + t77 * t140 + t78 * t139 + t79 * t144 + t80 * t140
                    + t4 * t108 + t1 * t107 + t5 * t108 + t2 * t107 + t81 * t139
                    + t82 * t144 + t83 * t140,
                t196 + t203 + t209 + t101 * t139 + t102 * t140 + t103 * t139
                    + t104 * t140 + t105 * t139 + t106 * t140,
                t231 + t217 + t222 + t223 + t224 + t225 + t230,
                sin_lean * (t233 + t234 + t231) + mR * (t216 * t216)
                    + mB * (t221 * t221 + t116 * t116) + mH * (t195 * t195 + t121 * t121)
                    + mF * (t202 * t202 + t128 * t128) + mL * (t208 * t208 + t133 * t133)
                    + mC * (t229 * t229 + t136 * t136) + t108 * t112 + t107 * t109
                    + t139 * t141 + t144 * t145 + t140 * t146 + t139 * t147 + t144 * t148
                    + t140 * t149 + t108 * t113 + t107 * t110 + t108 * t114 + t107 * t111
                    + t139 * t150 + t144 * t151 + t140 * t152,
                sin_lean * (IRyy + IByy + ICyy) + t235 + t236 + t237 + t238 + t239 + t240
                    + t139 * t176 + t144 * t177 + t140 * t178 + t139 * t179 + t144 * t180
                    + t140 * t181 + t139 * t182 + t144 * t183 + t140 * t184,
                t151,
            ],
            [
                cos_steer * (t76 + t79 + t82) + t155 + t160 + t165 + t170 + t173
                    + t73 * t174 + t77 * t175 + t78 * t174 + t80 * t175 + t81 * t174
                    + t83 * t175,
                t211 + t213 + t215 + t101 * t174 + t102 * t175 + t103 * t174
                    + t104 * t175 + t105 * t174 + t106 * t175,
                t232,
                cos_steer * (t145 + t148 + t151) + t235 + t236 + t237 + t238 + t239
                    + t240 + t233 + t141 * t174 + t146 * t175 + t147 * t174 + t149 * t175
                    + t234 + t231 + t150 * t174 + t152 * t175,
                cos_steer * (t177 + t180 + t183) + mR * (t9 * t9) + IRyy
                    + mB * (t220 * t220 + t153 * t153 + t154 * t154) + IByy
                    + mH * (t210 * t210 + t156 * t156 + t159 * t159)
                    + mF * (t212 * t212 + t161 * t161 + t164 * t164)
                    + mL * (t214 * t214 + t166 * t166 + t169 * t169)
                    + mC * (t228 * t228 + t171 * t171 + t172 * t172) + ICyy + t174 * t176
                    + t175 * t178 + t174 * t179 + t175 * t181 + t174 * t182
                    + t175 * t184,
                t183,
            ],
            [t82, S::constant(0.0), S::constant(0.0), t151, t183, IFyy],
        ],
        forcing: [
            sin_pitch * (-t255 - t258 - t261) + cos_pitch * (-t263 - t265 - t267)
                + lean_torque + t13 * t280 + t14 * t285 + t29 * t307 + t34 * t314
                - t67 * t327 - t75 * t334 - t72 * t335 + t57 * t341 + t60 * t343
                - t67 * t346 - t75 * t348 - t72 * t349 + t65 * t354 + t66 * t356
                + t6 * (-mR * t273) + t7 * (mR * (g - t282)) + t43 * t363 + t46 * t366
                - t67 * t369 - t75 * t371 - t72 * t372,
            sin_lam * (-t327 - t346 - t369) + cos_lam * (-t335 - t349 - t372)
                + steer_torque + t185 * t375 + t86 * t307 + t88 * t314 + t187 * t376
                + t97 * t341 + t99 * t343 + t186 * t378 + t91 * t363 + t93 * t366,
            t9 * t379 + t9 * t375 + t9 * t376 + t9 * t380 + t9 * t381 + t383 + t9 * t378,
            sin_lean * (t384 + t385 + t383) + t221 * t379 + t116 * t280 - t108 * t263
                - t107 * t255 + t195 * t375 + t121 * t307 - t139 * t327 - t144 * t334
                - t140 * t335 + t208 * t376 + t133 * t341 - t139 * t346 - t144 * t348
                - t140 * t349 + t229 * t380 + t136 * t354 - t108 * t265 - t107 * t258
                + t216 * t381 - t108 * t267 - t107 * t261 + t202 * t378 + t128 * t363
                - t139 * t369 - t144 * t371 - t140 * t372,
            cos_steer * (-t334 - t348 + t386) + t220 * t379 + t153 * t280 + t154 * t285
                + t384 + t210 * t375 + t156 * t307 + t159 * t314 - t174 * t327
                - t175 * t335 + t214 * t376 + t166 * t341 + t169 * t343 - t174 * t346
                - t175 * t349 + t228 * t380 + t171 * t354 + t172 * t356 + t385
                + t9 * t381 + t383 + t212 * t378 + t161 * t363 + t164 * t366
                - t174 * t369 - t175 * t372,
            t386,
        ],
        constraint_bias: [
            rF * t393
                * (t398 + t144 * (-S::constant(2.0) * t400 * t397 + t395 * t401)
                    + t402 * t144 * (t400 * t397 + t144 * (-t400 * t144 * t397 + t398)))
                + t377 - t403 * t404 + t405 * t406,
            rF * t393
                * (t407 + t144 * (S::constant(2.0) * t408 * t397 - t395 * t409)
                    + t402 * t144 * (-t408 * t397 + t144 * (t408 * t144 * t397 + t407)))
                + t362 + t410 * t404 - t405 * t411,
            rF * t393
                * (t144 * (-t408 * t401 + t400 * t409) + t397 * t412
                    + t402 * (t144 * t144) * t397 * t412) + t365 - t410 * t406
                + t403 * t411,
        ],
        contact_velocity: [
            rR
                * (sin_yaw
                    * (-cos_lean * lean_rate
                        + t413
                            * (sin_lean * t414 + cos_lean * t415
                                + cos_lean * t416 * (t415 - t417 * t415)))
                    - cos_yaw * sin_lean * t418 * t413 + cos_yaw * t272),
            rR
                * (-sin_yaw * sin_lean * t418 * t413 + sin_yaw * t272
                    + cos_yaw
                        * (t415
                            + t413
                                * (-sin_lean * t414 - cos_lean * t415
                                    + cos_lean * t416 * (-t415 + t417 * t415)))),
            sin_lean * rR * (lean_rate + t415 * t413 * (-S::constant(2.0) + t417 * t416)),
        ],
    }
}
/// The velocity constraints and the unconstrained equations in one pass, sharing their
/// sines, cosines and intermediates: A(q), then the dependent speeds that
/// `dependent_speeds` gives for it (`None` ends the evaluation with `None`), then M, f,
/// b and the root contact velocity as [`dynamics`] gives them at all the speeds.
#[allow(non_snake_case, clippy::all)]
pub fn motion(
    p: &[f64; 40usize],
    q: &[f64; 6usize],
    independent_speeds: &[f64; 3usize],
    inputs: &[f64; 2usize],
    dependent_speeds: impl FnOnce(&[[f64; 6usize]; 3usize]) -> Option<[f64; 3usize]>,
) -> Option<Dynamics<6usize, 3usize>> {
    let [w, c, lam, g, rR, mR, IRxx, IRyy, xB, zB, mB, IBxx, IByy, IBzz, IBxz, xH, zH,
    mH, IHxx, IHyy, IHzz, IHxz, rF, mF, IFxx, IFyy, mL, xL, zL, ILxx, ILyy, ILzz, ILxz,
    mC, xC, zC, ICxx, ICyy, ICzz, ICxz] = *p;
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
    let t60 = sin_pitch * ICzz + cos_pitch * ICxz;
    let t61 = sin_pitch * IRxx;
    let t62 = sin_pitch * IBxz + cos_pitch * IBxx;
    let t63 = sin_pitch * ICxz + cos_pitch * ICxx;
    let t64 = cos_pitch * IRxx;
    let t65 = cos_lean * rR;
    let t66 = sin_lean * rR;
    let t67 = sin_pitch * xB;
    let t68 = t15 - zB;
    let t69 = cos_pitch * t68;
    let t70 = t67 + t69 + rR;
    let t71 = cos_lean * t70;
    let t72 = sin_lean * t70;
    let t73 = -cos_steer * zH;
    let t74 = t73 + t15;
    let t75 = t73 + zH;
    let t76 = -w;
    let t77 = t76 + t22 + xH;
    let t78 = -xH;
    let t79 = cos_steer * t77 + w + c + t78;
    let t80 = cos_steer * zH;
    let t81 = t80 - zH;
    let t82 = cos_lam
        * (sin_pitch * sin_lam * t75 + cos_pitch * sin_lam * t79
            + cos_lam * (sin_pitch * t79 + cos_pitch * t81));
    let t83 = sin_pitch * xH + cos_pitch * t74 + t82 + rR;
    let t84 = sin_lean * sin_steer * w;
    let t85 = sin_lean * sin_steer * c;
    let t86 = sin_lean * sin_lam * sin_steer * zH + cos_lean * t83
        + cos_lam * (t84 + t85 - sin_lean * sin_steer * xH);
    let t87 = -cos_lean * sin_lam * sin_steer * zH;
    let t88 = -cos_lean * sin_steer * w;
    let t89 = -cos_lean * sin_steer * c;
    let t90 = cos_lam * (t88 + t89 + cos_lean * sin_steer * xH);
    let t91 = sin_lean * t83 + t87 + t90;
    let t92 = -cos_steer * zL;
    let t93 = t92 + t15;
    let t94 = t92 + zL;
    let t95 = t76 + t22 + xL;
    let t96 = -xL;
    let t97 = cos_steer * t95 + w + c + t96;
    let t98 = cos_steer * zL;
    let t99 = t98 - zL;
    let t100 = cos_lam
        * (sin_pitch * sin_lam * t94 + cos_pitch * sin_lam * t97
            + cos_lam * (sin_pitch * t97 + cos_pitch * t99));
    let t101 = sin_pitch * xL + cos_pitch * t93 + t100 + rR;
    let t102 = sin_lean * sin_lam * sin_steer * zL + cos_lean * t101
        + cos_lam * (t84 + t85 - sin_lean * sin_steer * xL);
    let t103 = -cos_lean * sin_lam * sin_steer * zL;
    let t104 = cos_lam * (t88 + t89 + cos_lean * sin_steer * xL);
    let t105 = sin_lean * t101 + t103 + t104;
    let t106 = sin_pitch * xC;
    let t107 = t15 - zC;
    let t108 = cos_pitch * t107;
    let t109 = t106 + t108 + rR;
    let t110 = cos_lean * t109;
    let t111 = sin_lean * t109;
    let t112 = cos_pitch
        + cos_lam * (sin_pitch * sin_lam * t20 + cos_pitch * cos_lam * t25);
    let t113 = sin_pitch * cos_steer;
    let t114 = sin_pitch * cos_lam * t20;
    let t115 = -cos_pitch * sin_lam * cos_steer;
    let t116 = t113 + cos_lam * (t114 + t34 + t115);
    let t117 = IHxx * t112 + IHxz * t116;
    let t118 = IHyy * t52;
    let t119 = IHzz * t116 + IHxz * t112;
    let t120 = ILxx * t112 + ILxz * t116;
    let t121 = ILyy * t52;
    let t122 = ILzz * t116 + ILxz * t112;
    let t123 = IFxx * t112;
    let t124 = IFyy * t52;
    let t125 = IFxx * t116;
    let t126 = w + c + t78;
    let t127 = sin_pitch * t126;
    let t128 = sin_lean * cos_pitch * sin_steer * zH
        - cos_lean * sin_lam * cos_steer * zH
        + cos_lam
            * (sin_lean * cos_lam * sin_steer * (t127 - cos_pitch * zH)
                + sin_lean * sin_steer
                    * (sin_pitch * sin_lam * zH + cos_pitch * sin_lam * t126)
                + cos_lean * cos_steer * t77);
    let t129 = sin_pitch * t77;
    let t130 = -sin_lean * sin_lam * cos_steer * zH
        - cos_lean * cos_pitch * sin_steer * zH
        + cos_lam
            * (sin_lean * cos_steer * t77
                + cos_lean * cos_lam * sin_steer * (t129 + cos_pitch * zH)
                + cos_lean * sin_steer
                    * (-sin_pitch * sin_lam * zH + cos_pitch * sin_lam * t77));
    let t131 = mH * (t86 * t128 + t91 * t130);
    let t132 = mF * (t44 * t48 + t55 * t57);
    let t133 = w + c + t96;
    let t134 = sin_pitch * t133;
    let t135 = sin_lean * cos_pitch * sin_steer * zL
        - cos_lean * sin_lam * cos_steer * zL
        + cos_lam
            * (sin_lean * cos_lam * sin_steer * (t134 - cos_pitch * zL)
                + sin_lean * sin_steer
                    * (sin_pitch * sin_lam * zL + cos_pitch * sin_lam * t133)
                + cos_lean * cos_steer * t95);
    let t136 = sin_pitch * t95;
    let t137 = -sin_lean * sin_lam * cos_steer * zL
        - cos_lean * cos_pitch * sin_steer * zL
        + cos_lam
            * (sin_lean * cos_steer * t95
                + cos_lean * cos_lam * sin_steer * (t136 + cos_pitch * zL)
                + cos_lean * sin_steer
                    * (-sin_pitch * sin_lam * zL + cos_pitch * sin_lam * t95));
    let t138 = mL * (t102 * t135 + t105 * t137);
    let t139 = sin_lam * IHxx + cos_lam * IHxz;
    let t140 = sin_lam * IHxz + cos_lam * IHzz;
    let t141 = sin_lam * ILxx + cos_lam * ILxz;
    let t142 = sin_lam * ILxz + cos_lam * ILzz;
    let t143 = sin_lam * IFxx;
    let t144 = cos_lam * IFxx;
    let t145 = cos_lean * cos_pitch;
    let t146 = -cos_lean * sin_pitch;
    let t147 = IBzz * t145 + IBxz * t146;
    let t148 = ICzz * t145 + ICxz * t146;
    let t149 = IRxx * t145;
    let t150 = IBxx * t146 + IBxz * t145;
    let t151 = ICxx * t146 + ICxz * t145;
    let t152 = IRxx * t146;
    let t153 = rR + zB;
    let t154 = sin_pitch * t153 + cos_pitch * xB;
    let t155 = mB * t71 * t154;
    let t156 = t80 + rR;
    let t157 = sin_lam * cos_steer * t126 + sin_lam * t77;
    let t158 = cos_lam
        * (sin_pitch * t157 + cos_pitch * (-sin_lam * cos_steer * zH + sin_lam * zH)
            + cos_lam * (sin_pitch * t75 + cos_pitch * t79));
    let t159 = sin_pitch * t156 + cos_pitch * xH + t158;
    let t160 = mH * t86 * t159;
    let t161 = mF * t44 * t50;
    let t162 = t98 + rR;
    let t163 = sin_lam * cos_steer * t133 + sin_lam * t95;
    let t164 = cos_lam
        * (sin_pitch * t163 + cos_pitch * (-sin_lam * cos_steer * zL + sin_lam * zL)
            + cos_lam * (sin_pitch * t94 + cos_pitch * t97));
    let t165 = sin_pitch * t162 + cos_pitch * xL + t164;
    let t166 = mL * t102 * t165;
    let t167 = rR + zC;
    let t168 = sin_pitch * t167 + cos_pitch * xC;
    let t169 = mC * t110 * t168;
    let t170 = sin_lean * cos_lam * sin_steer
        + cos_lean * (t45 + cos_lam * (t114 + cos_pitch * sin_lam * t20));
    let t171 = -sin_lean * sin_lam * sin_steer
        + cos_lean
            * (cos_pitch * cos_steer
                + cos_lam * (cos_pitch * cos_lam * t20 + sin_lam * (t45 + t113)));
    let t172 = IHxx * t170 + IHxz * t171;
    let t173 = IHyy * t36;
    let t174 = IHzz * t171 + IHxz * t170;
    let t175 = ILxx * t170 + ILxz * t171;
    let t176 = ILyy * t36;
    let t177 = ILzz * t171 + ILxz * t170;
    let t178 = IFxx * t170;
    let t179 = IFyy * t36;
    let t180 = IFxx * t171;
    let t181 = sin_lean * t154;
    let t182 = cos_lean * (sin_pitch * t68 - cos_pitch * xB);
    let t183 = mB * (t71 * t181 + t72 * t182);
    let t184 = sin_lean * t159;
    let t185 = sin_lam * cos_steer * zH - sin_lam * zH;
    let t186 = cos_steer * t126 + t76 + t22 + xH;
    let t187 = cos_lean
        * (sin_pitch * t74 - cos_pitch * xH
            + cos_lam
                * (sin_pitch * (sin_lam * cos_steer * t77 + sin_lam * t126)
                    + cos_pitch * t185
                    + cos_lam * (sin_pitch * t81 + cos_pitch * t186)));
    let t188 = mH * (t86 * t184 + t91 * t187);
    let t189 = mF * (t44 * t51 + t55 * t58);
    let t190 = sin_lean * t165;
    let t191 = sin_lam * cos_steer * zL - sin_lam * zL;
    let t192 = cos_steer * t133 + t76 + t22 + xL;
    let t193 = cos_lean
        * (sin_pitch * t93 - cos_pitch * xL
            + cos_lam
                * (sin_pitch * (sin_lam * cos_steer * t95 + sin_lam * t133)
                    + cos_pitch * t191
                    + cos_lam * (sin_pitch * t99 + cos_pitch * t192)));
    let t194 = mL * (t102 * t190 + t105 * t193);
    let t195 = sin_lean * t168;
    let t196 = cos_lean * (sin_pitch * t107 - cos_pitch * xC);
    let t197 = mC * (t110 * t195 + t111 * t196);
    let t198 = cos_lam * sin_steer;
    let t199 = -sin_lam * sin_steer;
    let t200 = IHxx * t198 + IHxz * t199;
    let t201 = cos_steer * IHyy;
    let t202 = IHzz * t199 + IHxz * t198;
    let t203 = ILxx * t198 + ILxz * t199;
    let t204 = cos_steer * ILyy;
    let t205 = ILzz * t199 + ILxz * t198;
    let t206 = IFxx * t198;
    let t207 = cos_steer * IFyy;
    let t208 = IFxx * t199;
    let t209 = sin_steer
        * (-sin_pitch * zH
            + cos_lam
                * (sin_pitch * sin_lam * t77 + cos_pitch * sin_lam * zH
                    + cos_lam * (sin_pitch * zH + cos_pitch * t126)));
    let t210 = sin_steer
        * (-sin_pitch * zL
            + cos_lam
                * (sin_pitch * sin_lam * t95 + cos_pitch * sin_lam * zL
                    + cos_lam * (sin_pitch * zL + cos_pitch * t133)));
    let t211 = mH * t209 * t15 + mF * t14 * t15 + mL * t210 * t15;
    let t212 = -sin_pitch * xH;
    let t213 = cos_pitch * t156;
    let t214 = cos_lam * (sin_pitch * t186 + cos_pitch * t75);
    let t215 = cos_lam * (sin_pitch * sin_lam * t81 + cos_pitch * sin_lam * t186 + t214);
    let t216 = cos_lean * sin_steer * w;
    let t217 = cos_lean * sin_steer * c;
    let t218 = sin_lean * (t212 + t213 + t215 + t15)
        + cos_lean * sin_lam * sin_steer * zH
        + cos_lam * (t216 + t217 - cos_lean * sin_steer * xH);
    let t219 = mH * (t209 * t218 + t128 * t159);
    let t220 = mF * (t14 * t27 + t48 * t50);
    let t221 = -sin_pitch * xL;
    let t222 = cos_pitch * t162;
    let t223 = cos_lam * (sin_pitch * t192 + cos_pitch * t94);
    let t224 = cos_lam * (sin_pitch * sin_lam * t99 + cos_pitch * sin_lam * t192 + t223);
    let t225 = sin_lean * (t221 + t222 + t224 + t15)
        + cos_lean * sin_lam * sin_steer * zL
        + cos_lam * (t216 + t217 - cos_lean * sin_steer * xL);
    let t226 = mL * (t210 * t225 + t135 * t165);
    let t227 = t212 + t213 + cos_lam * (sin_pitch * t185 + cos_pitch * t157 + t214)
        + t15;
    let t228 = mH * (t209 * t227 + t128 * t184 + t130 * t187);
    let t229 = mF * (t14 * t32 + t48 * t51 + t57 * t58);
    let t230 = t221 + t222 + cos_lam * (sin_pitch * t191 + cos_pitch * t163 + t223)
        + t15;
    let t231 = mL * (t210 * t230 + t135 * t190 + t137 * t193);
    let t232 = -sin_lean * rR;
    let t233 = mR * t15 * t232;
    let t234 = -sin_pitch * xB;
    let t235 = cos_pitch * t153;
    let t236 = t234 + t235 + t15;
    let t237 = sin_lean * t236;
    let t238 = mB * t15 * t237;
    let t239 = mH * t15 * t218;
    let t240 = mF * t15 * t27;
    let t241 = mL * t15 * t225;
    let t242 = -sin_pitch * xC;
    let t243 = cos_pitch * t167;
    let t244 = t242 + t243 + t15;
    let t245 = sin_lean * t244;
    let t246 = mC * t15 * t245;
    let t247 = sin_lean * IRyy;
    let t248 = mR * t15 * t15 + IRyy + mB * t15 * t236 + mH * t15 * t227 + mF * t15 * t32
        + mL * t15 * t230 + mC * t15 * t244;
    let t249 = sin_lean * IByy;
    let t250 = sin_lean * ICyy;
    let t251 = mR * t232 * t15;
    let t252 = mB * (t237 * t236 + t154 * t181);
    let t253 = mH * (t218 * t227 + t159 * t184);
    let t254 = mF * (t27 * t32 + t50 * t51);
    let t255 = mL * (t225 * t230 + t165 * t190);
    let t256 = mC * (t245 * t244 + t168 * t195);
    let t257 = -sin_lean * yaw_rate;
    let t258 = -cos_lean * sin_pitch * yaw_rate * pitch_rate
        + cos_pitch * lean_rate * (t257 + pitch_rate);
    let t259 = sin_lean * yaw_rate;
    let t260 = -pitch_rate;
    let t261 = -cos_lean * cos_pitch * yaw_rate * pitch_rate
        + sin_pitch * lean_rate * (t259 + t260);
    let t262 = -cos_lean * sin_pitch * yaw_rate;
    let t263 = cos_pitch * lean_rate;
    let t264 = t262 + t263;
    let t265 = t259 + pitch_rate;
    let t266 = IByy * t265;
    let t267 = cos_lean * cos_pitch * yaw_rate;
    let t268 = sin_pitch * lean_rate;
    let t269 = t267 + t268;
    let t270 = IBxx * t264 + IBxz * t269;
    let t271 = IBzz * t258 + IBxz * t261 + t264 * t266 - t265 * t270;
    let t272 = ICyy * t265;
    let t273 = ICxx * t264 + ICxz * t269;
    let t274 = ICzz * t258 + ICxz * t261 + t264 * t272 - t265 * t273;
    let t275 = IRyy * (t259 + rear_wheel_rate + pitch_rate);
    let t276 = IRxx * t264;
    let t277 = IRxx * t258 + t264 * t275 - t265 * t276;
    let t278 = IBzz * t269 + IBxz * t264;
    let t279 = IBxx * t261 + IBxz * t258 + t265 * t278 - t269 * t266;
    let t280 = ICzz * t269 + ICxz * t264;
    let t281 = ICxx * t261 + ICxz * t258 + t265 * t280 - t269 * t272;
    let t282 = IRxx * t269;
    let t283 = IRxx * t261 + t265 * t282 - t269 * t275;
    let t284 = sin_lean * (t67 + t69);
    let t285 = cos_lean * pitch_rate;
    let t286 = lean_rate * t284 - t154 * t285;
    let t287 = lean_rate * lean_rate;
    let t288 = t257 - rear_wheel_rate + t260;
    let t289 = rR * (-sin_lean * t287 + yaw_rate * t288);
    let t290 = cos_lean * lean_rate * pitch_rate;
    let t291 = cos_lean * (t234 + t235);
    let t292 = -cos_lean * yaw_rate * pitch_rate;
    let t293 = sin_lean * pitch_rate;
    let t294 = t293 + yaw_rate;
    let t295 = -t284 * t294 + t291 * t285;
    let t296 = -mB
        * (-lean_rate * t286 + t289 + t154 * t290 - t291 * t292 + t294 * t295);
    let t297 = -lean_rate * t291 + t154 * t294;
    let t298 = cos_lean * rR * t287;
    let t299 = -sin_lean * pitch_rate;
    let t300 = lean_rate * (t299 + yaw_rate);
    let t301 = mB
        * (g - (lean_rate * t297 + t298 - t154 * t300 + t284 * t292 - t285 * t295));
    let t302 = w + c;
    let t303 = sin_lean * (sin_pitch * t302 - cos_pitch * rR);
    let t304 = sin_pitch * rR + cos_pitch * t302;
    let t305 = lean_rate * t303 - t304 * t285;
    let t306 = cos_lean * (sin_pitch * (t76 + t22) + cos_pitch * rR);
    let t307 = -t303 * t294 + t306 * t285;
    let t308 = -lean_rate * t305 + t289 + t304 * t290 - t306 * t292 + t294 * t307;
    let t309 = sin_pitch * cos_steer * zH + cos_pitch * t77 + t158;
    let t310 = t290
        + steer_rate * (sin_lean * lean_rate * t12 + cos_lean * pitch_rate * t37);
    let t311 = -sin_lean * sin_steer * w;
    let t312 = -sin_lean * sin_steer * c;
    let t313 = -sin_lean * sin_lam * sin_steer * zH
        + cos_lean * (t127 + cos_pitch * cos_steer * zH + t215)
        + cos_lam * (t311 + t312 + sin_lean * sin_steer * xH);
    let t314 = t292 + steer_rate * (sin_lean * yaw_rate * t9 + pitch_rate * t9);
    let t315 = lean_rate + steer_rate * t35;
    let t316 = sin_lean * steer_rate * t12 + t285;
    let t317 = sin_lean * (t129 - cos_pitch * cos_steer * zH + t82) + t87 + t90;
    let t318 = -t309 * t316 + t317 * t315;
    let t319 = t293 + cos_lean * steer_rate * t9 + yaw_rate;
    let t320 = -t317 * t319 + t313 * t316;
    let t321 = -mH * (t308 + t309 * t310 - t313 * t314 - t315 * t318 + t319 * t320);
    let t322 = -lean_rate * t306 + t304 * t294;
    let t323 = lean_rate * t322 + t298 - t304 * t300 + t303 * t292 - t285 * t307;
    let t324 = sin_pitch * cos_lam * pitch_rate + cos_pitch * sin_lam * pitch_rate;
    let t325 = sin_lean * t324;
    let t326 = t300
        + steer_rate
            * (t325 + sin_pitch * cos_lam * yaw_rate + cos_pitch * sin_lam * yaw_rate
                + lean_rate
                    * (cos_lean * sin_pitch * sin_lam - cos_lean * cos_pitch * cos_lam));
    let t327 = t309 * t319 - t313 * t315;
    let t328 = mH * (g - (t323 - t309 * t326 + t317 * t314 + t315 * t327 - t316 * t320));
    let t329 = -sin_lean + t33;
    let t330 = -sin_pitch * lean_rate * pitch_rate
        + cos_lam
            * (cos_lam
                * (lean_rate
                    * (sin_pitch * pitch_rate * t20 - cos_pitch * sin_steer * steer_rate)
                    + yaw_rate
                        * (cos_lean * sin_pitch * sin_steer * steer_rate
                            + cos_lean * cos_pitch * pitch_rate * t20
                            + sin_pitch * lean_rate * t329))
                + cos_steer * steer_rate * pitch_rate
                + lean_rate
                    * (sin_pitch * sin_lam * sin_steer * steer_rate
                        + cos_pitch * sin_lam * pitch_rate * t20)
                + yaw_rate
                    * (sin_lean * cos_steer * steer_rate
                        + cos_lean * sin_pitch * sin_lam * pitch_rate * t25
                        + cos_lean * cos_pitch * sin_lam * sin_steer * steer_rate
                        + lean_rate
                            * (cos_lean * sin_steer + cos_pitch * sin_lam * t329)))
        + yaw_rate
            * (sin_lean * sin_pitch * lean_rate - cos_lean * cos_pitch * pitch_rate);
    let t331 = -sin_lam * cos_steer * steer_rate * pitch_rate
        + cos_lam
            * (cos_lam
                * (lean_rate
                    * (sin_pitch * sin_steer * steer_rate
                        + cos_pitch * (-cos_steer * pitch_rate + pitch_rate))
                    + yaw_rate
                        * (cos_lean * sin_pitch * cos_steer * pitch_rate
                            - cos_lean * sin_pitch * pitch_rate
                            + cos_lean * cos_pitch * sin_steer * steer_rate
                            + cos_pitch * lean_rate * t329))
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
    let t332 = sin_lean * cos_steer * yaw_rate;
    let t333 = sin_steer
        * (cos_lean * yaw_rate * t35 + sin_pitch * sin_lam * lean_rate
            - cos_pitch * cos_lam * lean_rate);
    let t334 = cos_steer * pitch_rate;
    let t335 = t332 + t333 + t334;
    let t336 = sin_lam * (-sin_lean * sin_steer * yaw_rate - sin_steer * pitch_rate)
        + cos_lam
            * (sin_lam
                * (t262 + t263
                    + cos_steer
                        * (cos_lean * sin_pitch * yaw_rate - cos_pitch * lean_rate))
                + cos_lam
                    * (t267 + t268
                        + cos_steer
                            * (-cos_lean * cos_pitch * yaw_rate - sin_pitch * lean_rate))
                + steer_rate) + cos_steer * t269;
    let t337 = sin_lam * steer_rate;
    let t338 = t262 + t263 + t337
        + cos_lam
            * (sin_pitch * sin_lam * lean_rate * t20
                + cos_lam
                    * (cos_lean * sin_pitch * yaw_rate * t20
                        + cos_pitch * lean_rate * t25) + sin_steer * pitch_rate
                + yaw_rate
                    * (sin_lean * sin_steer + cos_lean * cos_pitch * sin_lam * t20));
    let t339 = IHzz * t336 + IHxz * t338;
    let t340 = IHyy * t335;
    let t341 = IHxx * t330 + IHxz * t331 + t335 * t339 - t336 * t340;
    let t342 = -sin_pitch * sin_lam * pitch_rate;
    let t343 = cos_pitch * cos_lam * pitch_rate;
    let t344 = sin_pitch * sin_lam * cos_steer - cos_pitch * cos_lam * cos_steer;
    let t345 = sin_pitch * cos_lam * cos_steer + cos_pitch * sin_lam * cos_steer;
    let t346 = sin_steer
        * (lean_rate * t324 - steer_rate * pitch_rate
            + yaw_rate
                * (-sin_lean * steer_rate + cos_lean * (t342 + t343)
                    + lean_rate
                        * (-sin_lean * sin_pitch * cos_lam
                            - sin_lean * cos_pitch * sin_lam)))
        + lean_rate * steer_rate * t344
        + yaw_rate * (cos_lean * cos_steer * lean_rate + cos_lean * steer_rate * t345);
    let t347 = IHxx * t338 + IHxz * t336;
    let t348 = IHyy * t346 - t338 * t339 + t336 * t347;
    let t349 = IHzz * t331 + IHxz * t330 + t338 * t340 - t335 * t347;
    let t350 = sin_pitch * cos_steer * zL + cos_pitch * t95 + t164;
    let t351 = -sin_lean * sin_lam * sin_steer * zL
        + cos_lean * (t134 + cos_pitch * cos_steer * zL + t224)
        + cos_lam * (t311 + t312 + sin_lean * sin_steer * xL);
    let t352 = sin_lean * (t136 - cos_pitch * cos_steer * zL + t100) + t103 + t104;
    let t353 = -t350 * t316 + t352 * t315;
    let t354 = -t352 * t319 + t351 * t316;
    let t355 = -mL * (t308 + t350 * t310 - t351 * t314 - t315 * t353 + t319 * t354);
    let t356 = t350 * t319 - t351 * t315;
    let t357 = mL * (g - (t323 - t350 * t326 + t352 * t314 + t315 * t356 - t316 * t354));
    let t358 = ILzz * t336 + ILxz * t338;
    let t359 = ILyy * t335;
    let t360 = ILxx * t330 + ILxz * t331 + t335 * t358 - t336 * t359;
    let t361 = ILxx * t338 + ILxz * t336;
    let t362 = ILyy * t346 - t338 * t358 + t336 * t361;
    let t363 = ILzz * t331 + ILxz * t330 + t338 * t359 - t335 * t361;
    let t364 = sin_lean * (t106 + t108);
    let t365 = lean_rate * t364 - t168 * t285;
    let t366 = cos_lean * (t242 + t243);
    let t367 = -t364 * t294 + t366 * t285;
    let t368 = -mC
        * (-lean_rate * t365 + t289 + t168 * t290 - t366 * t292 + t294 * t367);
    let t369 = -lean_rate * t366 + t168 * t294;
    let t370 = mC
        * (g - (lean_rate * t369 + t298 - t168 * t300 + t364 * t292 - t285 * t367));
    let t371 = -sin_pitch * cos_steer * rF - cos_pitch * c + t49;
    let t372 = sin_lean * sin_lam * sin_steer * rF - sin_lean * cos_lam * sin_steer * c
        + cos_lean
            * (t47 - cos_pitch * cos_steer * rF
                + cos_lam
                    * (t21 + cos_pitch * sin_lam * c * t25
                        + cos_lam * (sin_pitch * c * t25 + t26)));
    let t373 = sin_lean
        * (t56 + cos_pitch * cos_steer * rF
            + cos_lam
                * (t40 + cos_pitch * sin_lam * c * t20
                    + cos_lam * (sin_pitch * c * t20 + t42))) + t53 + t54;
    let t374 = -t371 * t316 + t373 * t315;
    let t375 = -t373 * t319 + t372 * t316;
    let t376 = t308 + t371 * t310 - t372 * t314 - t315 * t374 + t319 * t375;
    let t377 = -mF * t376;
    let t378 = t371 * t319 - t372 * t315;
    let t379 = t323 - t371 * t326 + t373 * t314 + t315 * t378 - t316 * t375;
    let t380 = mF * (g - t379);
    let t381 = IFxx * t336;
    let t382 = IFyy * (t332 + t333 + t334 + front_wheel_rate);
    let t383 = IFxx * t330 + t335 * t381 - t336 * t382;
    let t384 = IFxx * t338;
    let t385 = IFyy * t346 - t338 * t381 + t336 * t384;
    let t386 = IFxx * t331 + t338 * t382 - t335 * t384;
    let t387 = -2.0 * cos_lean * rR * lean_rate * yaw_rate;
    let t388 = t387 - t303 * t290 + t306 * t300 + t285 * t305 - t294 * t322;
    let t389 = -mH * (t388 - t317 * t310 + t313 * t326 + t316 * t318 - t319 * t327);
    let t390 = -mL * (t388 - t352 * t310 + t351 * t326 + t316 * t353 - t319 * t356);
    let t391 = t388 - t373 * t310 + t372 * t326 + t316 * t374 - t319 * t378;
    let t392 = -mF * t391;
    let t393 = -mB * (t387 - t284 * t290 + t291 * t300 + t285 * t286 - t294 * t297);
    let t394 = -mC * (t387 - t364 * t290 + t366 * t300 + t285 * t365 - t294 * t369);
    let t395 = -mR * t387;
    let t396 = cos_lean * lean_rate * yaw_rate;
    let t397 = -(IRyy * t396 - t264 * t282 + t269 * t276);
    let t398 = -(IByy * t396 - t264 * t278 + t269 * t270);
    let t399 = -(ICyy * t396 - t264 * t280 + t269 * t273);
    let t400 = -t385;
    let t401 = sin_lean * cos_steer * front_wheel_rate + t293
        + cos_lean
            * (-sin_pitch * sin_lam * steer_rate + cos_pitch * cos_lam * steer_rate
                + front_wheel_rate * t7) + yaw_rate;
    let t402 = -cos_lean * pitch_rate * t52 + lean_rate * t38
        + steer_rate * (sin_lean * t52 * t9 + t38 * t35);
    let t403 = t401 * t38 * t402;
    let t404 = -sin_pitch * cos_lam * sin_steer - cos_pitch * sin_lam * sin_steer;
    let t405 = sin_lean
        * (sin_pitch * sin_lam * steer_rate - cos_pitch * cos_lam * steer_rate
            + front_wheel_rate * t404) + cos_lean * cos_steer * front_wheel_rate + t285;
    let t406 = -lean_rate * t36 + steer_rate * (cos_lean * t52 * t9 + t36 * t37)
        + t52 * t294;
    let t407 = t6 * t6;
    let t408 = sin_lean * lean_rate * steer_rate * t12
        + cos_lean
            * (lean_rate * pitch_rate
                + steer_rate
                    * (-sin_pitch * cos_lam * pitch_rate
                        - cos_pitch * sin_lam * pitch_rate)
                + front_wheel_rate
                    * (-sin_pitch * sin_lam * sin_steer * pitch_rate
                        + cos_pitch * cos_lam * sin_steer * pitch_rate
                        + cos_steer * lean_rate + steer_rate * t345))
        + front_wheel_rate
            * (-sin_lean * sin_steer * steer_rate + sin_lean * lean_rate * t404);
    let t409 = -sin_lean * lean_rate * pitch_rate + lean_rate * yaw_rate
        + steer_rate
            * (t325 + sin_pitch * (cos_lean * sin_lam * lean_rate + cos_lam * yaw_rate)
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
                    * (sin_lean * (-sin_pitch * cos_lam * cos_steer + t115)
                        - cos_lean * sin_steer));
    let t410 = -t401 * t52 * t402;
    let t411 = sin_pitch
        * (sin_lam * sin_steer * front_wheel_rate + cos_lam * steer_rate)
        + cos_pitch * (t337 - cos_lam * sin_steer * front_wheel_rate) + lean_rate;
    let t412 = cos_lean * pitch_rate * t36
        + steer_rate * (sin_lean * t36 * t12 + cos_lean * t38 * t12)
        + t38 * (t299 - yaw_rate);
    let t413 = t292
        + steer_rate
            * (t342 + t343
                + yaw_rate
                    * (-sin_lean * sin_pitch * sin_lam + sin_lean * cos_pitch * cos_lam))
        + front_wheel_rate
            * (sin_pitch * cos_lam * sin_steer * pitch_rate
                + cos_pitch * sin_lam * sin_steer * pitch_rate + steer_rate * t344
                + yaw_rate
                    * (sin_lean * sin_pitch * cos_lam * sin_steer
                        + sin_lean * cos_pitch * sin_lam * sin_steer
                        - cos_lean * cos_steer));
    let t414 = -t411 * t38 + t405 * t52;
    let t415 = 1.0 / cos_lean;
    let t416 = -sin_lean * lean_rate;
    let t417 = cos_lean * lean_rate;
    let t418 = t415 * t415;
    let t419 = cos_lean * cos_lean;
    let t420 = -cos_lean * yaw_rate;
    Some(Dynamics {
        mass_matrix: [
            [
                sin_pitch * (t59 + t60 + t61) + cos_pitch * (t62 + t63 + t64)
                    + mR * (t65 * t65 + t66 * t66) + mB * (t71 * t71 + t72 * t72)
                    + mH * (t86 * t86 + t91 * t91) + mF * (t44 * t44 + t55 * t55)
                    + mL * (t102 * t102 + t105 * t105) + mC * (t110 * t110 + t111 * t111)
                    + t112 * t117 + t52 * t118 + t116 * t119 + t112 * t120 + t52 * t121
                    + t116 * t122 + t112 * t123 + t52 * t124 + t116 * t125,
                t131 + t132 + t138 + t112 * t139 + t116 * t140 + t112 * t141
                    + t116 * t142 + t112 * t143 + t116 * t144,
                0.0,
                sin_pitch * (t147 + t148 + t149) + cos_pitch * (t150 + t151 + t152)
                    + t155 + t160 + t161 + t166 + t169 + t112 * t172 + t52 * t173
                    + t116 * t174 + t112 * t175 + t52 * t176 + t116 * t177 + t112 * t178
                    + t52 * t179 + t116 * t180,
                t183 + t188 + t189 + t194 + t197 + t112 * t200 + t52 * t201 + t116 * t202
                    + t112 * t203 + t52 * t204 + t116 * t205 + t112 * t206 + t52 * t207
                    + t116 * t208,
                t124,
            ],
            [
                sin_lam * (t117 + t120 + t123) + cos_lam * (t119 + t122 + t125) + t131
                    + t132 + t138,
                sin_lam * (t139 + t141 + t143) + cos_lam * (t140 + t142 + t144)
                    + mH * (t209 * t209 + t128 * t128 + t130 * t130)
                    + mF * (t14 * t14 + t48 * t48 + t57 * t57)
                    + mL * (t210 * t210 + t135 * t135 + t137 * t137),
                t211,
                sin_lam * (t172 + t175 + t178) + cos_lam * (t174 + t177 + t180) + t219
                    + t220 + t226,
                sin_lam * (t200 + t203 + t206) + cos_lam * (t202 + t205 + t208) + t228
                    + t229 + t231,
                0.0,
            ],
            [
                0.0,
                t211,
                mR * (t15 * t15) + IRyy + mB * (t15 * t15) + mH * (t15 * t15)
                    + mF * (t15 * t15) + mL * (t15 * t15) + mC * (t15 * t15),
                t233 + t238 + t239 + t240 + t241 + t246 + t247,
                t248,
                0.0,
            ],
            [
                t155 + t160 + t161 + t166 + t169 + t62 * t146 + t59 * t145 + t117 * t170
                    + t118 * t36 + t119 * t171 + t120 * t170 + t121 * t36 + t122 * t171
                    + t63 * t146 + t60 * t145 + t64 * t146 + t61 * t145 + t123 * t170
                    + t124 * t36 + t125 * t171,
                t219 + t220 + t226 + t139 * t170 + t140 * t171 + t141 * t170
                    + t142 * t171 + t143 * t170 + t144 * t171,
                t247 + t233 + t238 + t239 + t240 + t241 + t246,
                sin_lean * (t249 + t250 + t247) + mR * (t232 * t232)
                    + mB * (t237 * t237 + t154 * t154) + mH * (t218 * t218 + t159 * t159)
                    + mF * (t27 * t27 + t50 * t50) + mL * (t225 * t225 + t165 * t165)
                    + mC * (t245 * t245 + t168 * t168) + t146 * t150 + t145 * t147
                    + t170 * t172 + t36 * t173 + t171 * t174 + t170 * t175 + t36 * t176
                    + t171 * t177 + t146 * t151 + t145 * t148 + t146 * t152 + t145 * t149
                    + t170 * t178 + t36 * t179 + t171 * t180,
                sin_lean * (IRyy + IByy + ICyy) + t251 + t252 + t253 + t254 + t255 + t256
                    + t170 * t200 + t36 * t201 + t171 * t202 + t170 * t203 + t36 * t204
                    + t171 * t205 + t170 * t206 + t36 * t207 + t171 * t208,
                t179,
            ],
            [
                cos_steer * (t118 + t121 + t124) + t183 + t188 + t189 + t194 + t197
                    + t117 * t198 + t119 * t199 + t120 * t198 + t122 * t199 + t123 * t198
                    + t125 * t199,
                t228 + t229 + t231 + t139 * t198 + t140 * t199 + t141 * t198
                    + t142 * t199 + t143 * t198 + t144 * t199,
                t248,
                cos_steer * (t173 + t176 + t179) + t251 + t252 + t253 + t254 + t255
                    + t256 + t249 + t172 * t198 + t174 * t199 + t175 * t198 + t177 * t199
                    + t250 + t247 + t178 * t198 + t180 * t199,
                cos_steer * (t201 + t204 + t207) + mR * (t15 * t15) + IRyy
                    + mB * (t236 * t236 + t181 * t181 + t182 * t182) + IByy
                    + mH * (t227 * t227 + t184 * t184 + t187 * t187)
                    + mF * (t32 * t32 + t51 * t51 + t58 * t58)
                    + mL * (t230 * t230 + t190 * t190 + t193 * t193)
                    + mC * (t244 * t244 + t195 * t195 + t196 * t196) + ICyy + t198 * t200
                    + t199 * t202 + t198 * t203 + t199 * t205 + t198 * t206
                    + t199 * t208,
                t207,
            ],
            [t124, 0.0, 0.0, t179, t207, IFyy],
        ],
        forcing: [
            sin_pitch * (-t271 - t274 - t277) + cos_pitch * (-t279 - t281 - t283)
                + lean_torque + t71 * t296 + t72 * t301 + t86 * t321 + t91 * t328
                - t112 * t341 - t52 * t348 - t116 * t349 + t102 * t355 + t105 * t357
                - t112 * t360 - t52 * t362 - t116 * t363 + t110 * t368 + t111 * t370
                + t65 * (-mR * t289) + t66 * (mR * (g - t298)) + t44 * t377 + t55 * t380
                - t112 * t383 - t52 * t385 - t116 * t386,
            sin_lam * (-t341 - t360 - t383) + cos_lam * (-t349 - t363 - t386)
                + steer_torque + t209 * t389 + t128 * t321 + t130 * t328 + t210 * t390
                + t135 * t355 + t137 * t357 + t14 * t392 + t48 * t377 + t57 * t380,
            t15 * t393 + t15 * t389 + t15 * t390 + t15 * t394 + t15 * t395 + t397
                + t15 * t392,
            sin_lean * (t398 + t399 + t397) + t237 * t393 + t154 * t296 - t146 * t279
                - t145 * t271 + t218 * t389 + t159 * t321 - t170 * t341 - t36 * t348
                - t171 * t349 + t225 * t390 + t165 * t355 - t170 * t360 - t36 * t362
                - t171 * t363 + t245 * t394 + t168 * t368 - t146 * t281 - t145 * t274
                + t232 * t395 - t146 * t283 - t145 * t277 + t27 * t392 + t50 * t377
                - t170 * t383 - t36 * t385 - t171 * t386,
            cos_steer * (-t348 - t362 + t400) + t236 * t393 + t181 * t296 + t182 * t301
                + t398 + t227 * t389 + t184 * t321 + t187 * t328 - t198 * t341
                - t199 * t349 + t230 * t390 + t190 * t355 + t193 * t357 - t198 * t360
                - t199 * t363 + t244 * t394 + t195 * t368 + t196 * t370 + t399
                + t15 * t395 + t397 + t32 * t392 + t51 * t377 + t58 * t380 - t198 * t383
                - t199 * t386,
            t400,
        ],
        constraint_bias: [
            rF * t6
                * (t403 + t36 * (-2.0 * t405 * t402 + t401 * t406)
                    + t407 * t36 * (t405 * t402 + t36 * (-t405 * t36 * t402 + t403)))
                + t391 - t8 * t408 + t11 * t409,
            rF * t6
                * (t410 + t36 * (2.0 * t411 * t402 - t401 * t412)
                    + t407 * t36 * (-t411 * t402 + t36 * (t411 * t36 * t402 + t410)))
                + t376 + t46 * t408 - t11 * t413,
            rF * t6
                * (t36 * (-t411 * t406 + t405 * t412) + t402 * t414
                    + t407 * (t36 * t36) * t402 * t414) + t379 - t46 * t409 + t8 * t413,
        ],
        contact_velocity: [
            rR
                * (sin_yaw
                    * (-cos_lean * lean_rate
                        + t415
                            * (sin_lean * t416 + cos_lean * t417
                                + cos_lean * t418 * (t417 - t419 * t417)))
                    - cos_yaw * sin_lean * t420 * t415 + cos_yaw * t288),
            rR
                * (-sin_yaw * sin_lean * t420 * t415 + sin_yaw * t288
                    + cos_yaw
                        * (t417
                            + t415
                                * (-sin_lean * t416 - cos_lean * t417
                                    + cos_lean * t418 * (-t417 + t419 * t417)))),
            sin_lean * rR * (lean_rate + t417 * t415 * (-2.0 + t419 * t418)),
        ],
    })
}
/// The kinetic energy ½ uᵀ M u (J) in one pass with the velocity constraints: A(q),
/// then the dependent speeds that `dependent_speeds` gives for it (`None` ends the
/// evaluation with `None`), then the energy at all the speeds.
#[allow(non_snake_case, clippy::all)]
pub fn kinetic_energy(
    p: &[f64; 40usize],
    q: &[f64; 6usize],
    independent_speeds: &[f64; 3usize],
    dependent_speeds: impl FnOnce(&[[f64; 6usize]; 3usize]) -> Option<[f64; 3usize]>,
) -> Option<f64> {
    let [w, c, lam, _, rR, mR, IRxx, IRyy, xB, zB, mB, IBxx, IByy, IBzz, IBxz, xH, zH,
    mH, IHxx, IHyy, IHzz, IHxz, rF, mF, IFxx, IFyy, mL, xL, zL, ILxx, ILyy, ILzz, ILxz,
    mC, xC, zC, ICxx, ICyy, ICzz, ICxz] = *p;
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
    let t47 = sin_pitch * ICzz + cos_pitch * ICxz;
    let t48 = sin_pitch * IRxx;
    let t49 = sin_pitch * IBxz + cos_pitch * IBxx;
    let t50 = sin_pitch * ICxz + cos_pitch * ICxx;
    let t51 = cos_pitch * IRxx;
    let t52 = t13 - zB;
    let t53 = sin_pitch * xB + cos_pitch * t52 + rR;
    let t54 = cos_lean * t53;
    let t55 = sin_lean * t53;
    let t56 = -cos_steer * zH;
    let t57 = t56 + t13;
    let t58 = t56 + zH;
    let t59 = -w;
    let t60 = t59 + t19 + xH;
    let t61 = -xH;
    let t62 = cos_steer * t60 + w + c + t61;
    let t63 = cos_steer * zH;
    let t64 = t63 - zH;
    let t65 = sin_pitch * xH + cos_pitch * t57
        + cos_lam
            * (sin_pitch * sin_lam * t58 + cos_pitch * sin_lam * t62
                + cos_lam * (sin_pitch * t62 + cos_pitch * t64)) + rR;
    let t66 = sin_lean * sin_steer * w;
    let t67 = sin_lean * sin_steer * c;
    let t68 = sin_lean * sin_lam * sin_steer * zH + cos_lean * t65
        + cos_lam * (t66 + t67 - sin_lean * sin_steer * xH);
    let t69 = -cos_lean * sin_steer * w;
    let t70 = -cos_lean * sin_steer * c;
    let t71 = sin_lean * t65 - cos_lean * sin_lam * sin_steer * zH
        + cos_lam * (t69 + t70 + cos_lean * sin_steer * xH);
    let t72 = -cos_steer * zL;
    let t73 = t72 + t13;
    let t74 = t72 + zL;
    let t75 = t59 + t19 + xL;
    let t76 = -xL;
    let t77 = cos_steer * t75 + w + c + t76;
    let t78 = cos_steer * zL;
    let t79 = t78 - zL;
    let t80 = sin_pitch * xL + cos_pitch * t73
        + cos_lam
            * (sin_pitch * sin_lam * t74 + cos_pitch * sin_lam * t77
                + cos_lam * (sin_pitch * t77 + cos_pitch * t79)) + rR;
    let t81 = sin_lean * sin_lam * sin_steer * zL + cos_lean * t80
        + cos_lam * (t66 + t67 - sin_lean * sin_steer * xL);
    let t82 = sin_lean * t80 - cos_lean * sin_lam * sin_steer * zL
        + cos_lam * (t69 + t70 + cos_lean * sin_steer * xL);
    let t83 = t13 - zC;
    let t84 = sin_pitch * xC + cos_pitch * t83 + rR;
    let t85 = cos_lean * t84;
    let t86 = sin_lean * t84;
    let t87 = cos_pitch
        + cos_lam * (sin_pitch * sin_lam * t18 + cos_pitch * cos_lam * t22);
    let t88 = sin_pitch * cos_steer;
    let t89 = sin_pitch * cos_lam * t18;
    let t90 = t88 + cos_lam * (t89 + t29 - cos_pitch * sin_lam * cos_steer);
    let t91 = IHxx * t87 + IHxz * t90;
    let t92 = IHyy * t42;
    let t93 = IHzz * t90 + IHxz * t87;
    let t94 = ILxx * t87 + ILxz * t90;
    let t95 = ILyy * t42;
    let t96 = ILzz * t90 + ILxz * t87;
    let t97 = IFxx * t87;
    let t98 = IFyy * t42;
    let t99 = IFxx * t90;
    let t100 = w + c + t61;
    let t101 = sin_lean * cos_pitch * sin_steer * zH
        - cos_lean * sin_lam * cos_steer * zH
        + cos_lam
            * (sin_lean * cos_lam * sin_steer * (sin_pitch * t100 - cos_pitch * zH)
                + sin_lean * sin_steer
                    * (sin_pitch * sin_lam * zH + cos_pitch * sin_lam * t100)
                + cos_lean * cos_steer * t60);
    let t102 = mH * t68 * t101;
    let t103 = -sin_lean * sin_lam * cos_steer * zH
        - cos_lean * cos_pitch * sin_steer * zH
        + cos_lam
            * (sin_lean * cos_steer * t60
                + cos_lean * cos_lam * sin_steer * (sin_pitch * t60 + cos_pitch * zH)
                + cos_lean * sin_steer
                    * (-sin_pitch * sin_lam * zH + cos_pitch * sin_lam * t60));
    let t104 = mH * t71 * t103;
    let t105 = mF * t36 * t39;
    let t106 = mF * t43 * t44;
    let t107 = w + c + t76;
    let t108 = sin_lean * cos_pitch * sin_steer * zL
        - cos_lean * sin_lam * cos_steer * zL
        + cos_lam
            * (sin_lean * cos_lam * sin_steer * (sin_pitch * t107 - cos_pitch * zL)
                + sin_lean * sin_steer
                    * (sin_pitch * sin_lam * zL + cos_pitch * sin_lam * t107)
                + cos_lean * cos_steer * t75);
    let t109 = mL * t81 * t108;
    let t110 = -sin_lean * sin_lam * cos_steer * zL
        - cos_lean * cos_pitch * sin_steer * zL
        + cos_lam
            * (sin_lean * cos_steer * t75
                + cos_lean * cos_lam * sin_steer * (sin_pitch * t75 + cos_pitch * zL)
                + cos_lean * sin_steer
                    * (-sin_pitch * sin_lam * zL + cos_pitch * sin_lam * t75));
    let t111 = mL * t82 * t110;
    let t112 = sin_lam * IHxx + cos_lam * IHxz;
    let t113 = sin_lam * IHxz + cos_lam * IHzz;
    let t114 = sin_lam * ILxx + cos_lam * ILxz;
    let t115 = sin_lam * ILxz + cos_lam * ILzz;
    let t116 = sin_lam * IFxx;
    let t117 = cos_lam * IFxx;
    let t118 = sin_steer
        * (-sin_pitch * zH
            + cos_lam
                * (sin_pitch * sin_lam * t60 + cos_pitch * sin_lam * zH
                    + cos_lam * (sin_pitch * zH + cos_pitch * t100)));
    let t119 = sin_steer
        * (-sin_pitch * zL
            + cos_lam
                * (sin_pitch * sin_lam * t75 + cos_pitch * sin_lam * zL
                    + cos_lam * (sin_pitch * zL + cos_pitch * t107)));
    let t120 = cos_lean * cos_pitch;
    let t121 = -cos_lean * sin_pitch;
    let t122 = IBzz * t120 + IBxz * t121;
    let t123 = ICzz * t120 + ICxz * t121;
    let t124 = IRxx * t120;
    let t125 = IBxx * t121 + IBxz * t120;
    let t126 = ICxx * t121 + ICxz * t120;
    let t127 = IRxx * t121;
    let t128 = rR + zB;
    let t129 = sin_pitch * t128 + cos_pitch * xB;
    let t130 = mB * t54 * t129;
    let t131 = t63 + rR;
    let t132 = sin_lam * cos_steer * t100 + sin_lam * t60;
    let t133 = sin_pitch * t131 + cos_pitch * xH
        + cos_lam
            * (sin_pitch * t132 + cos_pitch * (-sin_lam * cos_steer * zH + sin_lam * zH)
                + cos_lam * (sin_pitch * t58 + cos_pitch * t62));
    let t134 = mH * t68 * t133;
    let t135 = mF * t36 * t40;
    let t136 = t78 + rR;
    let t137 = sin_lam * cos_steer * t107 + sin_lam * t75;
    let t138 = sin_pitch * t136 + cos_pitch * xL
        + cos_lam
            * (sin_pitch * t137 + cos_pitch * (-sin_lam * cos_steer * zL + sin_lam * zL)
                + cos_lam * (sin_pitch * t74 + cos_pitch * t77));
    let t139 = mL * t81 * t138;
    let t140 = rR + zC;
    let t141 = sin_pitch * t140 + cos_pitch * xC;
    let t142 = mC * t85 * t141;
    let t143 = sin_lean * cos_lam * sin_steer
        + cos_lean * (t37 + cos_lam * (t89 + cos_pitch * sin_lam * t18));
    let t144 = -sin_lean * sin_lam * sin_steer
        + cos_lean
            * (cos_pitch * cos_steer
                + cos_lam * (cos_pitch * cos_lam * t18 + sin_lam * (t37 + t88)));
    let t145 = IHxx * t143 + IHxz * t144;
    let t146 = IHyy * t31;
    let t147 = IHzz * t144 + IHxz * t143;
    let t148 = ILxx * t143 + ILxz * t144;
    let t149 = ILyy * t31;
    let t150 = ILzz * t144 + ILxz * t143;
    let t151 = IFxx * t143;
    let t152 = IFyy * t31;
    let t153 = IFxx * t144;
    let t154 = -sin_pitch * xH;
    let t155 = cos_pitch * t131;
    let t156 = cos_steer * t100 + t59 + t19 + xH;
    let t157 = cos_lam * (sin_pitch * t156 + cos_pitch * t58);
    let t158 = cos_lean * sin_steer * w;
    let t159 = cos_lean * sin_steer * c;
    let t160 = sin_lean
        * (t154 + t155
            + cos_lam * (sin_pitch * sin_lam * t64 + cos_pitch * sin_lam * t156 + t157)
            + t13) + cos_lean * sin_lam * sin_steer * zH
        + cos_lam * (t158 + t159 - cos_lean * sin_steer * xH);
    let t161 = mH * t118 * t160;
    let t162 = mH * t101 * t133;
    let t163 = mF * t12 * t23;
    let t164 = mF * t39 * t40;
    let t165 = -sin_pitch * xL;
    let t166 = cos_pitch * t136;
    let t167 = cos_steer * t107 + t59 + t19 + xL;
    let t168 = cos_lam * (sin_pitch * t167 + cos_pitch * t74);
    let t169 = sin_lean
        * (t165 + t166
            + cos_lam * (sin_pitch * sin_lam * t79 + cos_pitch * sin_lam * t167 + t168)
            + t13) + cos_lean * sin_lam * sin_steer * zL
        + cos_lam * (t158 + t159 - cos_lean * sin_steer * xL);
    let t170 = mL * t119 * t169;
    let t171 = mL * t108 * t138;
    let t172 = -sin_lean * rR;
    let t173 = mR * t13 * t172;
    let t174 = -sin_pitch * xB + cos_pitch * t128 + t13;
    let t175 = sin_lean * t174;
    let t176 = mB * t13 * t175;
    let t177 = mH * t13 * t160;
    let t178 = mF * t13 * t23;
    let t179 = mL * t13 * t169;
    let t180 = -sin_pitch * xC + cos_pitch * t140 + t13;
    let t181 = sin_lean * t180;
    let t182 = mC * t13 * t181;
    let t183 = sin_lean * IRyy;
    let t184 = sin_lean * IByy;
    let t185 = sin_lean * ICyy;
    let t186 = mR * t172 * t13;
    let t187 = mB * t175 * t174;
    let t188 = sin_lean * t129;
    let t189 = mB * t129 * t188;
    let t190 = sin_lam * cos_steer * zH - sin_lam * zH;
    let t191 = t154 + t155 + cos_lam * (sin_pitch * t190 + cos_pitch * t132 + t157)
        + t13;
    let t192 = mH * t160 * t191;
    let t193 = sin_lean * t133;
    let t194 = mH * t133 * t193;
    let t195 = mF * t23 * t28;
    let t196 = mF * t40 * t41;
    let t197 = sin_lam * cos_steer * zL - sin_lam * zL;
    let t198 = t165 + t166 + cos_lam * (sin_pitch * t197 + cos_pitch * t137 + t168)
        + t13;
    let t199 = mL * t169 * t198;
    let t200 = sin_lean * t138;
    let t201 = mL * t138 * t200;
    let t202 = mC * t181 * t180;
    let t203 = sin_lean * t141;
    let t204 = mC * t141 * t203;
    let t205 = cos_lam * sin_steer;
    let t206 = -sin_lam * sin_steer;
    let t207 = IHxx * t205 + IHxz * t206;
    let t208 = cos_steer * IHyy;
    let t209 = IHzz * t206 + IHxz * t205;
    let t210 = ILxx * t205 + ILxz * t206;
    let t211 = cos_steer * ILyy;
    let t212 = ILzz * t206 + ILxz * t205;
    let t213 = IFxx * t205;
    let t214 = cos_steer * IFyy;
    let t215 = IFxx * t206;
    let t216 = mB * t54 * t188;
    let t217 = cos_lean * (sin_pitch * t52 - cos_pitch * xB);
    let t218 = mB * t55 * t217;
    let t219 = mH * t68 * t193;
    let t220 = cos_lean
        * (sin_pitch * t57 - cos_pitch * xH
            + cos_lam
                * (sin_pitch * (sin_lam * cos_steer * t60 + sin_lam * t100)
                    + cos_pitch * t190
                    + cos_lam * (sin_pitch * t64 + cos_pitch * t156)));
    let t221 = mH * t71 * t220;
    let t222 = mF * t36 * t41;
    let t223 = mF * t43 * t45;
    let t224 = mL * t81 * t200;
    let t225 = cos_lean
        * (sin_pitch * t73 - cos_pitch * xL
            + cos_lam
                * (sin_pitch * (sin_lam * cos_steer * t75 + sin_lam * t107)
                    + cos_pitch * t197
                    + cos_lam * (sin_pitch * t79 + cos_pitch * t167)));
    let t226 = mL * t82 * t225;
    let t227 = mC * t85 * t203;
    let t228 = cos_lean * (sin_pitch * t83 - cos_pitch * xC);
    let t229 = mC * t86 * t228;
    let t230 = mH * t118 * t191;
    let t231 = mH * t101 * t193;
    let t232 = mH * t103 * t220;
    let t233 = mF * t12 * t28;
    let t234 = mF * t39 * t41;
    let t235 = mF * t44 * t45;
    let t236 = mL * t119 * t198;
    let t237 = mL * t108 * t200;
    let t238 = mL * t110 * t225;
    Some(
        0.5 * cos_steer * IFyy * pitch_rate * front_wheel_rate
            + 0.5 * IFyy * (front_wheel_rate * front_wheel_rate)
            + lean_rate
                * (0.5 * lean_rate
                    * (sin_pitch * (t46 + t47 + t48) + cos_pitch * (t49 + t50 + t51)
                        + mR * ((cos_lean * rR) * (cos_lean * rR))
                        + mR * ((sin_lean * rR) * (sin_lean * rR)) + mB * (t54 * t54)
                        + mB * (t55 * t55) + mH * (t68 * t68) + mH * (t71 * t71)
                        + mF * (t36 * t36) + mF * (t43 * t43) + mL * (t81 * t81)
                        + mL * (t82 * t82) + mC * (t85 * t85) + mC * (t86 * t86)
                        + t87 * t91 + t42 * t92 + t90 * t93 + t87 * t94 + t42 * t95
                        + t90 * t96 + t87 * t97 + t42 * t98 + t90 * t99)
                    + steer_rate
                        * (0.5
                            * (sin_lam * t91 + sin_lam * t94 + sin_lam * t97
                                + cos_lam * t93 + cos_lam * t96 + cos_lam * t99 + t102
                                + t104 + t105 + t106 + t109 + t111)
                            + 0.5
                                * (t102 + t104 + t105 + t106 + t109 + t111 + t87 * t112
                                    + t90 * t113 + t87 * t114 + t90 * t115 + t87 * t116
                                    + t90 * t117))
                    + front_wheel_rate * (0.5 * IFyy * t42 + 0.5 * t98))
            + steer_rate
                * (0.5 * steer_rate
                    * (sin_lam * t112 + sin_lam * t114 + sin_lam * t116 + cos_lam * t113
                        + cos_lam * t115 + cos_lam * t117 + mH * (t118 * t118)
                        + mH * (t101 * t101) + mH * (t103 * t103) + mF * (t12 * t12)
                        + mF * (t39 * t39) + mF * (t44 * t44) + mL * (t119 * t119)
                        + mL * (t108 * t108) + mL * (t110 * t110))
                    + rear_wheel_rate
                        * (mH * t118 * t13 + mF * t12 * t13 + mL * t119 * t13))
            + yaw_rate
                * (lean_rate
                    * (0.5
                        * (sin_pitch * t122 + sin_pitch * t123 + sin_pitch * t124
                            + cos_pitch * t125 + cos_pitch * t126 + cos_pitch * t127
                            + t130 + t134 + t135 + t139 + t142 + t87 * t145 + t42 * t146
                            + t90 * t147 + t87 * t148 + t42 * t149 + t90 * t150
                            + t87 * t151 + t42 * t152 + t90 * t153)
                        + 0.5
                            * (t130 + t134 + t135 + t139 + t142 + t49 * t121 + t46 * t120
                                + t91 * t143 + t92 * t31 + t93 * t144 + t94 * t143
                                + t95 * t31 + t96 * t144 + t50 * t121 + t47 * t120
                                + t51 * t121 + t48 * t120 + t97 * t143 + t98 * t31
                                + t99 * t144))
                    + steer_rate
                        * (0.5
                            * (sin_lam * t145 + sin_lam * t148 + sin_lam * t151
                                + cos_lam * t147 + cos_lam * t150 + cos_lam * t153 + t161
                                + t162 + t163 + t164 + t170 + t171)
                            + 0.5
                                * (t161 + t162 + t163 + t164 + t170 + t171 + t112 * t143
                                    + t113 * t144 + t114 * t143 + t115 * t144 + t116 * t143
                                    + t117 * t144))
                    + rear_wheel_rate
                        * (0.5 * (t173 + t176 + t177 + t178 + t179 + t182 + t183)
                            + 0.5 * (t183 + t173 + t176 + t177 + t178 + t179 + t182))
                    + 0.5 * yaw_rate
                        * (sin_lean * (t184 + t185 + t183) + mR * (t172 * t172)
                            + mB * (t175 * t175) + mB * (t129 * t129)
                            + mH * (t160 * t160) + mH * (t133 * t133) + mF * (t23 * t23)
                            + mF * (t40 * t40) + mL * (t169 * t169) + mL * (t138 * t138)
                            + mC * (t181 * t181) + mC * (t141 * t141) + t121 * t125
                            + t120 * t122 + t143 * t145 + t31 * t146 + t144 * t147
                            + t143 * t148 + t31 * t149 + t144 * t150 + t121 * t126
                            + t120 * t123 + t121 * t127 + t120 * t124 + t143 * t151
                            + t31 * t152 + t144 * t153)
                    + pitch_rate
                        * (0.5
                            * (cos_steer * t146 + cos_steer * t149 + cos_steer * t152
                                + t186 + t187 + t189 + t192 + t194 + t195 + t196 + t199
                                + t201 + t202 + t204 + t184 + t145 * t205 + t147 * t206
                                + t148 * t205 + t150 * t206 + t185 + t183 + t151 * t205
                                + t153 * t206)
                            + 0.5
                                * (t183 + t184 + t185 + t186 + t187 + t189 + t192 + t194
                                    + t195 + t196 + t199 + t201 + t202 + t204 + t143 * t207
                                    + t31 * t208 + t144 * t209 + t143 * t210 + t31 * t211
                                    + t144 * t212 + t143 * t213 + t31 * t214 + t144 * t215))
                    + front_wheel_rate * (0.5 * IFyy * t31 + 0.5 * t152))
            + pitch_rate
                * (lean_rate
                    * (0.5
                        * (cos_steer * t92 + cos_steer * t95 + cos_steer * t98 + t216
                            + t218 + t219 + t221 + t222 + t223 + t224 + t226 + t227
                            + t229 + t91 * t205 + t93 * t206 + t94 * t205 + t96 * t206
                            + t97 * t205 + t99 * t206)
                        + 0.5
                            * (t216 + t218 + t219 + t221 + t222 + t223 + t224 + t226
                                + t227 + t229 + t87 * t207 + t42 * t208 + t90 * t209
                                + t87 * t210 + t42 * t211 + t90 * t212 + t87 * t213
                                + t42 * t214 + t90 * t215))
                    + steer_rate
                        * (0.5
                            * (sin_lam * t207 + sin_lam * t210 + sin_lam * t213
                                + cos_lam * t209 + cos_lam * t212 + cos_lam * t215 + t230
                                + t231 + t232 + t233 + t234 + t235 + t236 + t237 + t238)
                            + 0.5
                                * (t230 + t231 + t232 + t233 + t234 + t235 + t236 + t237
                                    + t238 + t112 * t205 + t113 * t206 + t114 * t205
                                    + t115 * t206 + t116 * t205 + t117 * t206))
                    + rear_wheel_rate
                        * (mR * t13 * t13 + IRyy + mB * t13 * t174 + mH * t13 * t191
                            + mF * t13 * t28 + mL * t13 * t198 + mC * t13 * t180)
                    + 0.5 * pitch_rate
                        * (cos_steer * t208 + cos_steer * t211 + cos_steer * t214
                            + mR * (t13 * t13) + IRyy + mB * (t174 * t174)
                            + mB * (t188 * t188) + mB * (t217 * t217) + IByy
                            + mH * (t191 * t191) + mH * (t193 * t193)
                            + mH * (t220 * t220) + mF * (t28 * t28) + mF * (t41 * t41)
                            + mF * (t45 * t45) + mL * (t198 * t198) + mL * (t200 * t200)
                            + mL * (t225 * t225) + mC * (t180 * t180)
                            + mC * (t203 * t203) + mC * (t228 * t228) + ICyy
                            + t205 * t207 + t206 * t209 + t205 * t210 + t206 * t212
                            + t205 * t213 + t206 * t215) + 0.5 * front_wheel_rate * t214)
            + 0.5 * (rear_wheel_rate * rear_wheel_rate)
                * (mR * (t13 * t13) + IRyy + mB * (t13 * t13) + mH * (t13 * t13)
                    + mF * (t13 * t13) + mL * (t13 * t13) + mC * (t13 * t13)),
    )
}
/// The constrained wheels' contact heights (m), zero in contact.
#[allow(non_snake_case, clippy::all)]
pub fn contact_heights(p: &[f64; 40usize], q: &[f64; 6usize]) -> [f64; 1usize] {
    let [w, c, lam, _, rR, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, rF, _, _,
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _] = *p;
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
pub fn contact(p: &[f64; 40usize], q: &[f64; 6usize]) -> Contact<1usize, 6usize> {
    let [w, c, lam, _, rR, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, rF, _, _,
    _, _, _, _, _, _, _, _, _, _, _, _, _, _, _] = *p;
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
pub fn potential_energy(p: &[f64; 40usize], q: &[f64; 6usize]) -> f64 {
    let [w, c, lam, g, rR, mR, _, _, xB, zB, mB, _, _, _, _, xH, zH, mH, _, _, _, _, rF,
    mF, _, _, mL, xL, zL, _, _, _, _, mC, xC, zC, _, _, _, _] = *p;
    let [_, lean, pitch, steer, _, _] = *q;
    let (sin_lam, cos_lam) = lam.sin_cos();
    let (sin_lean, cos_lean) = lean.sin_cos();
    let (sin_pitch, cos_pitch) = pitch.sin_cos();
    let (sin_steer, cos_steer) = steer.sin_cos();
    let t0 = cos_steer * rF * mF;
    let t1 = -cos_steer * zH;
    let t2 = -rR;
    let t3 = -cos_steer * zL;
    let t4 = -w;
    let t5 = -c;
    let t6 = cos_steer * (t4 + t5 + xH) + w + c - xH;
    let t7 = cos_steer * (t4 + t5 + xL) + w + c - xL;
    let t8 = -cos_steer * c * mF;
    let t9 = c * mF;
    let t10 = sin_lean * sin_steer * w;
    let t11 = sin_lean * sin_steer * c;
    g
        * (sin_lean * sin_lam * sin_steer * zH * mH
            - sin_lean * sin_lam * sin_steer * rF * mF
            + sin_lean * sin_lam * sin_steer * mL * zL
            + cos_lean
                * (sin_pitch * (w * mF + xB * mB + xH * mH + mL * xL + mC * xC)
                    + cos_pitch
                        * (t0 - rR * mF + rR * (-mB - mC) - zB * mB + mH * (t1 + t2)
                            + mL * (t3 + t2) - mC * zC)
                    + cos_lam
                        * (sin_pitch
                            * (sin_lam * mH * (t1 + zH) + sin_lam * mL * (t3 + zL)
                                + sin_lam * (t0 - rF * mF))
                            + cos_pitch
                                * (sin_lam * mH * t6 + sin_lam * mL * t7
                                    + sin_lam * (t8 + t9))
                            + cos_lam
                                * (sin_pitch * (t8 + t9 + mH * t6 + mL * t7)
                                    + cos_pitch
                                        * (-cos_steer * rF * mF + mH * (cos_steer * zH - zH)
                                            + rF * mF + mL * (cos_steer * zL - zL)))) + rR * mH
                    + rR * mF + rR * mL + rR * (mR + mB + mC))
            + cos_lam
                * (sin_lean * sin_steer * c * mF
                    + mH * (t10 + t11 - sin_lean * sin_steer * xH)
                    + mL * (t10 + t11 - sin_lean * sin_steer * xL)))
}
/// The independent speeds of the steady motion at forward speed `v`.
#[allow(non_snake_case, clippy::all)]
pub fn steady_speeds(p: &[f64; 40usize], v: f64) -> [f64; 3usize] {
    let [_, _, _, _, rR, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _,
    _, _, _, _, _, _, _, _, _, _, _, _, _, _] = *p;
    [0.0, 0.0, -(1.0 / rR) * v]
}
/// Every body's mass centre, then every wheel's centre, relative to the root wheel's
/// contact point in heading axes (m).
#[allow(non_snake_case, clippy::all)]
pub fn positions(p: &[f64; 40usize], q: &[f64; 6usize]) -> [[f64; 3]; 6usize] {
    let [w, c, lam, _, rR, _, _, _, xB, zB, _, _, _, _, _, xH, zH, _, _, _, _, _, rF, _,
    _, _, _, xL, zL, _, _, _, _, _, xC, zC, _, _, _, _] = *p;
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
    let t13 = -cos_lean * sin_steer * w;
    let t14 = -cos_lean * sin_steer * c;
    let t15 = cos_steer * t5 + t6 + t7 + xH;
    let t16 = -sin_lean * sin_steer * w;
    let t17 = -sin_lean * sin_steer * c;
    let t18 = cos_steer * zL;
    let t19 = t18 + rR;
    let t20 = -xL;
    let t21 = w + c + t20;
    let t22 = t6 + t7 + xL;
    let t23 = -cos_steer * zL;
    let t24 = t23 + zL;
    let t25 = cos_steer * t22 + w + c + t20;
    let t26 = t18 - zL;
    let t27 = cos_steer * t21 + t6 + t7 + xL;
    let t28 = rR + zC;
    let t29 = -cos_steer * rF + rR;
    let t30 = cos_steer * rF;
    let t31 = -cos_steer * c + c;
    let t32 = -1.0 + cos_steer;
    let t33 = 1.0 - cos_steer;
    let t34 = cos_steer * c + t7;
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
                + cos_lam * (t13 + t14 + cos_lean * sin_steer * xH),
            -sin_lean * sin_lam * sin_steer * zH
                + cos_lean
                    * (-sin_pitch * xH + cos_pitch * t3
                        + cos_lam
                            * (sin_pitch * sin_lam * t12 + cos_pitch * sin_lam * t15
                                + cos_lam * (sin_pitch * t15 + cos_pitch * t10)) + t1)
                + cos_lam * (t16 + t17 + sin_lean * sin_steer * xH),
        ],
        [
            sin_pitch * t19 + cos_pitch * xL
                + cos_lam
                    * (sin_pitch * (sin_lam * cos_steer * t21 + sin_lam * t22)
                        + cos_pitch * (-sin_lam * cos_steer * zL + sin_lam * zL)
                        + cos_lam * (sin_pitch * t24 + cos_pitch * t25)),
            sin_lean
                * (sin_pitch * xL + cos_pitch * (t23 + t1)
                    + cos_lam
                        * (sin_pitch * sin_lam * t24 + cos_pitch * sin_lam * t25
                            + cos_lam * (sin_pitch * t25 + cos_pitch * t26)) + rR)
                - cos_lean * sin_lam * sin_steer * zL
                + cos_lam * (t13 + t14 + cos_lean * sin_steer * xL),
            -sin_lean * sin_lam * sin_steer * zL
                + cos_lean
                    * (-sin_pitch * xL + cos_pitch * t19
                        + cos_lam
                            * (sin_pitch * sin_lam * t26 + cos_pitch * sin_lam * t27
                                + cos_lam * (sin_pitch * t27 + cos_pitch * t24)) + t1)
                + cos_lam * (t16 + t17 + sin_lean * sin_steer * xL),
        ],
        [
            sin_pitch * t28 + cos_pitch * xC,
            sin_lean * (sin_pitch * xC + cos_pitch * (t1 - zC) + rR),
            cos_lean * (-sin_pitch * xC + cos_pitch * t28 + t1),
        ],
        [0.0, sin_lean * rR, -cos_lean * rR],
        [
            sin_pitch * t29 + cos_pitch * w
                + cos_lam
                    * (sin_pitch * (sin_lam * cos_steer * c - sin_lam * c)
                        + cos_pitch * (sin_lam * cos_steer * rF - sin_lam * rF)
                        + cos_lam * (sin_pitch * (t30 - rF) + cos_pitch * t31)),
            sin_lean
                * (sin_pitch * w + cos_pitch * (t30 + t1)
                    + cos_lam
                        * (sin_pitch * sin_lam * rF * t32 + cos_pitch * sin_lam * t31
                            + cos_lam * (sin_pitch * t31 + cos_pitch * rF * t33)) + rR)
                + cos_lean * sin_lam * sin_steer * rF
                - cos_lean * cos_lam * sin_steer * c,
            sin_lean * sin_lam * sin_steer * rF - sin_lean * cos_lam * sin_steer * c
                + cos_lean
                    * (-sin_pitch * w + cos_pitch * t29
                        + cos_lam
                            * (sin_pitch * sin_lam * rF * t33 + cos_pitch * sin_lam * t34
                                + cos_lam * (sin_pitch * t34 + cos_pitch * rF * t32)) + t1),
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
