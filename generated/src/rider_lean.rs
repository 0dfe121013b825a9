//! The `rider_lean` model's evaluators, generated from `model-spec/models/rider_lean.toml`. Do not edit by hand.
//!
//! Regenerate with `cargo run -p bikedyn-codegen --release`.
//!
//! spec-sha256: 9bdf4ac4a64d96df4805f07d6ffb483a65b5c692264d482f3dba2777131dd3fc
//!
//! canonical form: 120 additions, 192 multiplications, 4 divisions, 0 square roots, 2 trigonometric calls
//!
//! velocity constraints: 114 additions, 235 multiplications, 1 divisions, 1 square roots, 8 trigonometric calls
//!
//! mass matrix, forcing, constraint rate, contact velocity: 971 additions, 1644 multiplications, 2 divisions, 1 square roots, 12 trigonometric calls
//!
//! contact heights and their Jacobian: 301 additions, 791 multiplications, 1 divisions, 1 square roots, 8 trigonometric calls
//!
//! potential energy: 45 additions, 70 multiplications, 0 divisions, 0 square roots, 10 trigonometric calls
use crate::{Canonical, Contact, Coordinate, Dynamics, Input, Nonlinear, Parameter, Role};
pub const NAME: &str = "rider_lean";
pub const DESCRIPTION: &str = "Whipple bicycle whose rider's upper body leans about a hip roll axis, held by a torsional spring and damper";
/// Parameters in the order the evaluators take them (`p`).
pub const PARAMETERS: [Parameter; 36usize] = [
    Parameter {
        name: "w",
        unit: "m",
        meaning: "wheelbase",
    },
    Parameter {
        name: "c",
        unit: "m",
        meaning: "trail",
    },
    Parameter {
        name: "lam",
        unit: "rad",
        meaning: "steer axis tilt from vertical",
    },
    Parameter {
        name: "g",
        unit: "m/s^2",
        meaning: "gravitational acceleration",
    },
    Parameter {
        name: "rR",
        unit: "m",
        meaning: "rear wheel radius",
    },
    Parameter {
        name: "mR",
        unit: "kg",
        meaning: "rear wheel mass",
    },
    Parameter {
        name: "IRxx",
        unit: "kg m^2",
        meaning: "rear wheel diametral moment of inertia",
    },
    Parameter {
        name: "IRyy",
        unit: "kg m^2",
        meaning: "rear wheel axial moment of inertia",
    },
    Parameter {
        name: "xB",
        unit: "m",
        meaning: "rear frame mass centre, forward of the rear contact",
    },
    Parameter {
        name: "zB",
        unit: "m",
        meaning: "rear frame mass centre, below the ground (negative: above)",
    },
    Parameter {
        name: "mB",
        unit: "kg",
        meaning: "rear frame and rider lower body mass",
    },
    Parameter {
        name: "IBxx",
        unit: "kg m^2",
        meaning: "rear frame moment of inertia about x at its mass centre",
    },
    Parameter {
        name: "IByy",
        unit: "kg m^2",
        meaning: "rear frame moment of inertia about y at its mass centre",
    },
    Parameter {
        name: "IBzz",
        unit: "kg m^2",
        meaning: "rear frame moment of inertia about z at its mass centre",
    },
    Parameter {
        name: "IBxz",
        unit: "kg m^2",
        meaning: "rear frame inertia tensor entry xz at its mass centre",
    },
    Parameter {
        name: "xH",
        unit: "m",
        meaning: "front frame mass centre, forward of the rear contact",
    },
    Parameter {
        name: "zH",
        unit: "m",
        meaning: "front frame mass centre, below the ground (negative: above)",
    },
    Parameter {
        name: "mH",
        unit: "kg",
        meaning: "front frame (fork and handlebar) mass",
    },
    Parameter {
        name: "IHxx",
        unit: "kg m^2",
        meaning: "front frame moment of inertia about x at its mass centre",
    },
    Parameter {
        name: "IHyy",
        unit: "kg m^2",
        meaning: "front frame moment of inertia about y at its mass centre",
    },
    Parameter {
        name: "IHzz",
        unit: "kg m^2",
        meaning: "front frame moment of inertia about z at its mass centre",
    },
    Parameter {
        name: "IHxz",
        unit: "kg m^2",
        meaning: "front frame inertia tensor entry xz at its mass centre",
    },
    Parameter {
        name: "rF",
        unit: "m",
        meaning: "front wheel radius",
    },
    Parameter {
        name: "mF",
        unit: "kg",
        meaning: "front wheel mass",
    },
    Parameter {
        name: "IFxx",
        unit: "kg m^2",
        meaning: "front wheel diametral moment of inertia",
    },
    Parameter {
        name: "IFyy",
        unit: "kg m^2",
        meaning: "front wheel axial moment of inertia",
    },
    Parameter {
        name: "mU",
        unit: "kg",
        meaning: "rider upper body mass",
    },
    Parameter {
        name: "xU",
        unit: "m",
        meaning: "upper body mass centre, forward of the rear contact",
    },
    Parameter {
        name: "zU",
        unit: "m",
        meaning: "upper body mass centre, below the ground (negative: above)",
    },
    Parameter {
        name: "IUxx",
        unit: "kg m^2",
        meaning: "upper body moment of inertia about x at its mass centre",
    },
    Parameter {
        name: "IUyy",
        unit: "kg m^2",
        meaning: "upper body moment of inertia about y at its mass centre",
    },
    Parameter {
        name: "IUzz",
        unit: "kg m^2",
        meaning: "upper body moment of inertia about z at its mass centre",
    },
    Parameter {
        name: "IUxz",
        unit: "kg m^2",
        meaning: "upper body inertia tensor entry xz at its mass centre",
    },
    Parameter {
        name: "zP",
        unit: "m",
        meaning: "hip roll axis height, below the ground (negative: above)",
    },
    Parameter {
        name: "kP",
        unit: "N m/rad",
        meaning: "hip roll stiffness",
    },
    Parameter {
        name: "cP",
        unit: "N m s/rad",
        meaning: "hip roll damping",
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
/// The canonical matrices M, C0, C1, K0, K2, Ks for one parameter set.
#[allow(non_snake_case, clippy::all)]
pub fn canonical(p: &[f64; 36usize]) -> Canonical<3usize> {
    let [w, c, lam, _, rR, mR, IRxx, IRyy, xB, zB, mB, IBxx, _, IBzz, IBxz, xH, zH, mH,
    IHxx, _, IHzz, IHxz, rF, mF, IFxx, IFyy, mU, xU, zU, IUxx, _, IUzz, IUxz, zP, kP, cP,
    ] = *p;
    let (sin_lam, cos_lam) = lam.sin_cos();
    let t0 = zH * zH;
    let t1 = t0 * mH;
    let t2 = rF * rF;
    let t3 = t2 * mF;
    let t4 = 1.0 / w;
    let t5 = 1.0 - t4 * xH;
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
    let t14 = 1.0 / (w * w);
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
    let t27 = 1.0 / rR;
    let t28 = 1.0 / rF;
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
                    * (2.0 * sin_lam * w * zH * mH - 2.0 * sin_lam * xH * zH * mH
                        + 2.0 * sin_lam * IHxz
                        + cos_lam
                            * (w * (w * mH + 2.0 * c * mH - 2.0 * xH * mH)
                                + c
                                    * (c
                                        * (mH * (1.0 + xH * (-2.0 * t4 + t15)) + t16 + t17 + t18
                                            + t19 + t20 + t21 + t22) + xH * mH * (-4.0 + 2.0 * t4 * xH)
                                        + 2.0 * t4 * IHzz + 2.0 * t4 * IFxx) + mH * (t23 - t0)
                                - IHxx + IHzz - t2 * mF)
                        + c
                            * (2.0 * sin_lam * t4 * IHxz
                                + mH * (2.0 * sin_lam * zH - 2.0 * sin_lam * t4 * xH * zH)))
                    + IHxx + IFxx + t1 + t3,
                t25,
            ],
            [t13, t25, mU * (zU * (zU - 2.0 * zP) + zP * zP) + IUxx],
        ],
        c0: [[0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, cP]],
        c1: [
            [
                0.0,
                cos_lam
                    * (c * t30 + t31 + t6 + t7 - t4 * xH * zH * mH + t8 + t9 + t10
                        + t28 * IFyy),
                0.0,
            ],
            [
                cos_lam * (c * (-t4 * t27 * IRyy - t4 * t28 * IFyy) - t28 * IFyy),
                cos_lam
                    * (sin_lam * (t31 + t8) - sin_lam * t4 * xH * zH * mH
                        + cos_lam
                            * (c
                                * (c * (mH * t32 + t33 + t34) + mH * (-1.0 + t14 * t23)
                                    + t16 + t17 + t18 + t19 + t20 + t21 + t22)
                                + xH * mH * (-1.0 + t35) + t4 * IHzz + t4 * IFxx)
                        + c * (t36 + sin_lam * t4 * rF * mF)),
                0.0,
            ],
            [0.0, cos_lam * (mU * (c * t24 + xU * t24) + t10), 0.0],
        ],
        k0: [
            [-rR * mR + zB * mB + t37 + t38 + mU * zU, t40, t41],
            [
                t40,
                cos_lam * (sin_lam * t39 + cos_lam * (-zH * mH + t31)) + t37 + t38,
                0.0,
            ],
            [t41, 0.0, t41],
        ],
        k2: [
            [0.0, cos_lam * t30, 0.0],
            [
                0.0,
                cos_lam
                    * (sin_lam * (t26 + t29) + t36
                        + cos_lam * (c * (t33 + t34) + mH * (-1.0 + c * t32 + t35))),
                0.0,
            ],
            [0.0, cos_lam * mU * t24, 0.0],
        ],
        ks: [[0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, kP]],
    }
}
/// The velocity constraints' matrix A(q): A u = 0.
#[allow(non_snake_case, clippy::all)]
pub fn velocity_constraints(
    p: &[f64; 36usize],
    q: &[f64; 7usize],
) -> [[f64; 7usize]; 3usize] {
    let [w, c, lam, _, rR, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, _, rF, _, _,
    _, _, _, _, _, _, _, _, _, _, _] = *p;
    let [_, lean, pitch, steer, _, _, _] = *q;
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
    let t12 = -rR;
    let t13 = -sin_pitch * w;
    let t14 = -cos_steer * rF;
    let t15 = t14 + rR;
    let t16 = cos_pitch * t15;
    let t17 = 1.0 - cos_steer;
    let t18 = cos_steer * c - c;
    let t19 = sin_pitch * t18;
    let t20 = -1.0 + cos_steer;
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
                        + cos_pitch * cos_lam * (2.0 * sin_lam - 2.0 * sin_lam * t3)
                        + t0 * (2.0 * sin_pitch - 2.0 * sin_pitch * t3))
                    + cos_lam * (-sin_lam + sin_lam * t3)));
    let t32 = sin_pitch * t15 + cos_pitch * w
        + cos_lam
            * (sin_pitch * t22 + cos_pitch * (sin_lam * cos_steer * rF - sin_lam * rF)
                + cos_lam * (sin_pitch * t24 + cos_pitch * t29));
    let t33 = sin_steer * t10;
    [
        [
            0.0,
            -t7 * t8 + t9 * t11
                + sin_steer
                    * (sin_pitch * rF
                        + cos_lam
                            * (-sin_pitch * sin_lam * c - cos_pitch * sin_lam * rF
                                + cos_lam * (-sin_pitch * rF + cos_pitch * c))),
            0.0,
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
            0.0,
            0.0,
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
            0.0,
            0.0,
            0.0,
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
/// The unconstrained equations M u̇ = f, the constraints' rate term and the root contact velocity.
#[allow(non_snake_case, clippy::all)]
pub fn dynamics(
    p: &[f64; 36usize],
    q: &[f64; 7usize],
    u: &[f64; 7usize],
    inputs: &[f64; 3usize],
) -> Dynamics<7usize, 3usize> {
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
    let t35 = -1.0 + cos_steer;
    let t36 = sin_pitch * sin_lam * rF * t35;
    let t37 = -cos_steer * c + c;
    let t38 = 1.0 - cos_steer;
    let t39 = cos_pitch * rF * t38;
    let t40 = sin_pitch * w + cos_pitch * t34
        + cos_lam * (t36 + cos_pitch * sin_lam * t37 + cos_lam * (sin_pitch * t37 + t39))
        + rR;
    let t41 = -sin_lean * sin_lam * sin_steer * rF + sin_lean * cos_lam * sin_steer * c
        + cos_lean * t40;
    let t42 = cos_lean * sin_lam * sin_steer * rF;
    let t43 = -cos_lean * cos_lam * sin_steer * c;
    let t44 = sin_lean * t40 + t42 + t43;
    let t45 = sin_pitch * xU;
    let t46 = t45
        + cos_pitch * (-cos_rider_lean * zU + t11 + zP * (-1.0 + cos_rider_lean)) + rR;
    let t47 = sin_lean * sin_rider_lean * zU - sin_lean * sin_rider_lean * zP
        + cos_lean * t46;
    let t48 = sin_lean * t46 - cos_lean * sin_rider_lean * zU
        + cos_lean * sin_rider_lean * zP;
    let t49 = sin_pitch * sin_rider_lean;
    let t50 = IUyy * t49;
    let t51 = cos_pitch * IUxz + IUzz * t3;
    let t52 = cos_pitch
        + cos_lam * (sin_pitch * sin_lam * t38 + cos_pitch * cos_lam * t35);
    let t53 = sin_pitch * cos_steer;
    let t54 = sin_pitch * cos_lam * t38;
    let t55 = cos_pitch * sin_lam;
    let t56 = -cos_pitch * sin_lam * cos_steer;
    let t57 = t53 + cos_lam * (t54 + t55 + t56);
    let t58 = IHxx * t52 + IHxz * t57;
    let t59 = sin_pitch * sin_lam - cos_pitch * cos_lam;
    let t60 = sin_steer * t59;
    let t61 = IHyy * t60;
    let t62 = IHzz * t57 + IHxz * t52;
    let t63 = IFxx * t52;
    let t64 = IFyy * t60;
    let t65 = IFxx * t57;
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
    let t77 = sin_lam * IHxx + cos_lam * IHxz;
    let t78 = sin_lam * IHxz + cos_lam * IHzz;
    let t79 = sin_lam * IFxx;
    let t80 = cos_lam * IFxx;
    let t81 = -zP;
    let t82 = zU + t81;
    let t83 = -zU + zP;
    let t84 = sin_lean * cos_pitch * sin_rider_lean * t82
        + cos_lean * cos_rider_lean * t83;
    let t85 = sin_lean * cos_rider_lean * t83
        + cos_lean * cos_pitch * sin_rider_lean * t83;
    let t86 = mU * (t47 * t84 + t48 * t85);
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
    let t112 = cos_rider_lean * t82 + rR + zP;
    let t113 = cos_pitch * xU;
    let t114 = sin_pitch * t112 + t113;
    let t115 = mU * t47 * t114;
    let t116 = sin_lean * cos_rider_lean + cos_lean * cos_pitch * sin_rider_lean;
    let t117 = IUyy * t116;
    let t118 = IUzz * t92 + IUxz * t88;
    let t119 = -sin_pitch;
    let t120 = sin_lean * cos_lam * sin_steer
        + cos_lean * (t119 + cos_lam * (t54 + cos_pitch * sin_lam * t38));
    let t121 = -sin_lean * sin_lam * sin_steer
        + cos_lean
            * (cos_pitch * cos_steer
                + cos_lam * (cos_pitch * cos_lam * t38 + sin_lam * (t119 + t53)));
    let t122 = IHxx * t120 + IHxz * t121;
    let t123 = sin_lean * cos_steer;
    let t124 = sin_pitch * cos_lam + t55;
    let t125 = t123 + cos_lean * sin_steer * t124;
    let t126 = IHyy * t125;
    let t127 = IHzz * t121 + IHxz * t120;
    let t128 = IFxx * t120;
    let t129 = IFyy * t125;
    let t130 = IFxx * t121;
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
    let t146 = sin_lean * t114;
    let t147 = cos_lean
        * (sin_pitch * (cos_rider_lean * t83 + t11 + t81) - cos_pitch * xU);
    let t148 = mU * (t47 * t146 + t48 * t147);
    let t149 = cos_rider_lean * IUyy;
    let t150 = IUzz * t131;
    let t151 = cos_lam * sin_steer;
    let t152 = -sin_lam * sin_steer;
    let t153 = IHxx * t151 + IHxz * t152;
    let t154 = cos_steer * IHyy;
    let t155 = IHzz * t152 + IHxz * t151;
    let t156 = IFxx * t151;
    let t157 = cos_steer * IFyy;
    let t158 = IFxx * t152;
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
    let t161 = mH * t159 * t11 + mF * t160 * t11;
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
    let t174 = mF * (t160 * t173 + t73 * t110);
    let t175 = t162 + t163 + cos_lam * (sin_pitch * t137 + cos_pitch * t101 + t164)
        + t11;
    let t176 = mH * (t159 * t175 + t68 * t136 + t70 * t139);
    let t177 = t168 + t169
        + cos_lam
            * (sin_pitch * t142 + cos_pitch * t107 + cos_lam * (t171 + cos_pitch * t108))
        + t11;
    let t178 = mF * (t160 * t177 + t73 * t141 + t75 * t144);
    let t179 = sin_pitch * sin_rider_lean * t83;
    let t180 = mU * t179 * t11;
    let t181 = -sin_pitch * xU;
    let t182 = sin_lean
        * (t181 + cos_pitch * (cos_rider_lean * zU + rR + zP * (1.0 - cos_rider_lean))
            + t11) + cos_lean * sin_rider_lean * zU - cos_lean * sin_rider_lean * zP;
    let t183 = mU * (t179 * t182 + t84 * t114);
    let t184 = t181 + cos_pitch * t112 + t11;
    let t185 = mU * (t179 * t184 + t84 * t146 + t85 * t147);
    let t186 = -sin_lean * rR;
    let t187 = mR * t11 * t186;
    let t188 = -sin_pitch * xB;
    let t189 = cos_pitch * t97;
    let t190 = t188 + t189 + t11;
    let t191 = sin_lean * t190;
    let t192 = mB * t11 * t191;
    let t193 = mH * t11 * t166;
    let t194 = mF * t11 * t173;
    let t195 = mU * t11 * t182;
    let t196 = sin_lean * IRyy;
    let t197 = mR * t11 * t11 + IRyy + mB * t11 * t190 + mH * t11 * t175
        + mF * t11 * t177 + mU * t11 * t184;
    let t198 = sin_lean * IByy;
    let t199 = mR * t186 * t11;
    let t200 = mB * (t191 * t190 + t98 * t133);
    let t201 = mH * (t166 * t175 + t103 * t136);
    let t202 = mF * (t173 * t177 + t110 * t141);
    let t203 = mU * (t182 * t184 + t114 * t146);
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
    let t223 = cos_pitch * lean_rate * pitch_rate - rider_lean_rate * pitch_rate
        + yaw_rate
            * (-sin_lean * cos_pitch * lean_rate - sin_lean * rider_lean_rate + t222);
    let t224 = -sin_pitch * sin_rider_lean * lean_rate * rider_lean_rate
        + cos_rider_lean * t223
        + yaw_rate
            * (-cos_lean * cos_pitch * sin_rider_lean * rider_lean_rate
                - cos_lean * sin_rider_lean * lean_rate);
    let t225 = sin_rider_lean * t216 + cos_rider_lean * t212;
    let t226 = t204 + t207;
    let t227 = sin_rider_lean * t226 + cos_rider_lean * t216;
    let t228 = t209 + t210 + rider_lean_rate;
    let t229 = IUzz * t227 + IUxz * t228;
    let t230 = IUyy * t225;
    let t231 = IUxx * t208 + IUxz * t224 + t225 * t229 - t227 * t230;
    let t232 = -t231;
    let t233 = IBzz * t216 + IBxz * t211;
    let t234 = IBxx * t208 + IBxz * t205 + t212 * t233 - t216 * t213;
    let t235 = IRxx * t216;
    let t236 = IRxx * t208 + t212 * t235 - t216 * t219;
    let t237 = sin_lean * (t45 + cos_pitch * (t11 + t81));
    let t238 = rR + zP;
    let t239 = sin_pitch * t238 + t113;
    let t240 = cos_lean * pitch_rate;
    let t241 = lean_rate * t237 - t239 * t240;
    let t242 = lean_rate * lean_rate;
    let t243 = t204 - rear_wheel_rate + t207;
    let t244 = rR * (-sin_lean * t242 + yaw_rate * t243);
    let t245 = cos_lean * lean_rate * pitch_rate;
    let t246 = cos_lean * (t181 + cos_pitch * t238);
    let t247 = -cos_lean * yaw_rate * pitch_rate;
    let t248 = sin_lean * pitch_rate;
    let t249 = t248 + yaw_rate;
    let t250 = -t237 * t249 + t246 * t240;
    let t251 = sin_pitch * cos_rider_lean * t82;
    let t252 = lean_rate * pitch_rate;
    let t253 = sin_lean * sin_pitch * lean_rate * rider_lean_rate
        + cos_lean * (-cos_pitch * rider_lean_rate * pitch_rate + t252);
    let t254 = sin_lean * sin_rider_lean * t83
        + cos_lean * cos_pitch * cos_rider_lean * t82;
    let t255 = t247 + sin_pitch * rider_lean_rate * t226;
    let t256 = cos_pitch * rider_lean_rate + lean_rate;
    let t257 = sin_lean * sin_pitch * rider_lean_rate + t240;
    let t258 = sin_lean * cos_pitch * cos_rider_lean * t83
        + cos_lean * sin_rider_lean * t83;
    let t259 = -t251 * t257 + t258 * t256;
    let t260 = t248 - cos_lean * sin_pitch * rider_lean_rate + yaw_rate;
    let t261 = -t258 * t260 + t254 * t257;
    let t262 = -mU
        * (-lean_rate * t241 + t244 + t239 * t245 - t246 * t247 + t249 * t250
            + t251 * t253 - t254 * t255 - t256 * t259 + t260 * t261);
    let t263 = -lean_rate * t246 + t239 * t249;
    let t264 = cos_lean * rR * t242;
    let t265 = -sin_lean * pitch_rate;
    let t266 = lean_rate * (t265 + yaw_rate);
    let t267 = lean_rate * (t265 + cos_lean * sin_pitch * rider_lean_rate + yaw_rate)
        + rider_lean_rate * (sin_lean * cos_pitch * pitch_rate + cos_pitch * yaw_rate);
    let t268 = t251 * t260 - t254 * t256;
    let t269 = mU
        * (g
            - (lean_rate * t263 + t264 - t239 * t266 + t237 * t247 - t240 * t250
                - t251 * t267 + t258 * t255 + t256 * t268 - t257 * t261));
    let t270 = IUxx * t228 + IUxz * t227;
    let t271 = IUyy
        * (sin_pitch * cos_rider_lean * lean_rate * rider_lean_rate
            + sin_rider_lean * t223
            + yaw_rate
                * (cos_lean * cos_pitch * cos_rider_lean * rider_lean_rate
                    + cos_lean * cos_rider_lean * lean_rate)) - t228 * t229
        + t227 * t270;
    let t272 = IUzz * t224 + IUxz * t208 + t228 * t230 - t225 * t270;
    let t273 = sin_lean * (t10 + t13);
    let t274 = lean_rate * t273 - t98 * t240;
    let t275 = cos_lean * (t188 + t189);
    let t276 = -t273 * t249 + t275 * t240;
    let t277 = -mB * (-lean_rate * t274 + t244 + t98 * t245 - t275 * t247 + t249 * t276);
    let t278 = -lean_rate * t275 + t98 * t249;
    let t279 = mB
        * (g - (lean_rate * t278 + t264 - t98 * t266 + t273 * t247 - t240 * t276));
    let t280 = w + c;
    let t281 = sin_lean * (sin_pitch * t280 - cos_pitch * rR);
    let t282 = sin_pitch * rR + cos_pitch * t280;
    let t283 = lean_rate * t281 - t282 * t240;
    let t284 = cos_lean * (sin_pitch * (t20 + t21) + cos_pitch * rR);
    let t285 = -t281 * t249 + t284 * t240;
    let t286 = -lean_rate * t283 + t244 + t282 * t245 - t284 * t247 + t249 * t285;
    let t287 = sin_pitch * cos_steer * zH + cos_pitch * t22 + t102;
    let t288 = -sin_pitch * cos_lam - cos_pitch * sin_lam;
    let t289 = t245
        + steer_rate * (sin_lean * lean_rate * t59 + cos_lean * pitch_rate * t288);
    let t290 = -sin_lean * sin_lam * sin_steer * zH
        + cos_lean * (t67 + cos_pitch * cos_steer * zH + t165)
        + cos_lam
            * (-sin_lean * sin_steer * w - sin_lean * sin_steer * c
                + sin_lean * sin_steer * xH);
    let t291 = -sin_pitch * sin_lam + cos_pitch * cos_lam;
    let t292 = t247 + steer_rate * (sin_lean * yaw_rate * t291 + pitch_rate * t291);
    let t293 = lean_rate + steer_rate * t124;
    let t294 = sin_lean * steer_rate * t59 + t240;
    let t295 = sin_lean * (t69 - cos_pitch * cos_steer * zH + t27) + t30 + t31;
    let t296 = -t287 * t294 + t295 * t293;
    let t297 = t248 + cos_lean * steer_rate * t291 + yaw_rate;
    let t298 = -t295 * t297 + t290 * t294;
    let t299 = -mH * (t286 + t287 * t289 - t290 * t292 - t293 * t296 + t297 * t298);
    let t300 = -lean_rate * t284 + t282 * t249;
    let t301 = lean_rate * t300 + t264 - t282 * t266 + t281 * t247 - t240 * t285;
    let t302 = sin_pitch * cos_lam * pitch_rate + cos_pitch * sin_lam * pitch_rate;
    let t303 = sin_lean * t302;
    let t304 = t266
        + steer_rate
            * (t303 + sin_pitch * cos_lam * yaw_rate + cos_pitch * sin_lam * yaw_rate
                + lean_rate
                    * (cos_lean * sin_pitch * sin_lam - cos_lean * cos_pitch * cos_lam));
    let t305 = t287 * t297 - t290 * t293;
    let t306 = mH * (g - (t301 - t287 * t304 + t295 * t292 + t293 * t305 - t294 * t298));
    let t307 = -sin_lean + t123;
    let t308 = -sin_pitch * lean_rate * pitch_rate
        + cos_lam
            * (cos_lam
                * (lean_rate
                    * (sin_pitch * pitch_rate * t38 - cos_pitch * sin_steer * steer_rate)
                    + yaw_rate
                        * (cos_lean * sin_pitch * sin_steer * steer_rate
                            + cos_lean * cos_pitch * pitch_rate * t38
                            + sin_pitch * lean_rate * t307))
                + cos_steer * steer_rate * pitch_rate
                + lean_rate
                    * (sin_pitch * sin_lam * sin_steer * steer_rate
                        + cos_pitch * sin_lam * pitch_rate * t38)
                + yaw_rate
                    * (sin_lean * cos_steer * steer_rate
                        + cos_lean * sin_pitch * sin_lam * pitch_rate * t35
                        + cos_lean * cos_pitch * sin_lam * sin_steer * steer_rate
                        + lean_rate
                            * (cos_lean * sin_steer + cos_pitch * sin_lam * t307)))
        + yaw_rate
            * (sin_lean * sin_pitch * lean_rate - cos_lean * cos_pitch * pitch_rate);
    let t309 = -sin_lam * cos_steer * steer_rate * pitch_rate
        + cos_lam
            * (cos_lam
                * (lean_rate
                    * (sin_pitch * sin_steer * steer_rate
                        + cos_pitch * (-cos_steer * pitch_rate + pitch_rate))
                    + yaw_rate
                        * (cos_lean * sin_pitch * cos_steer * pitch_rate + t222
                            + cos_lean * cos_pitch * sin_steer * steer_rate
                            + cos_pitch * lean_rate * t307))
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
    let t310 = sin_lean * cos_steer * yaw_rate;
    let t311 = sin_steer
        * (cos_lean * yaw_rate * t124 + sin_pitch * sin_lam * lean_rate
            - cos_pitch * cos_lam * lean_rate);
    let t312 = cos_steer * pitch_rate;
    let t313 = t310 + t311 + t312;
    let t314 = sin_lam * (-sin_lean * sin_steer * yaw_rate - sin_steer * pitch_rate)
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
    let t315 = sin_lam * steer_rate;
    let t316 = t209 + t210 + t315
        + cos_lam
            * (sin_pitch * sin_lam * lean_rate * t38
                + cos_lam
                    * (cos_lean * sin_pitch * yaw_rate * t38
                        + cos_pitch * lean_rate * t35) + sin_steer * pitch_rate
                + yaw_rate
                    * (sin_lean * sin_steer + cos_lean * cos_pitch * sin_lam * t38));
    let t317 = IHzz * t314 + IHxz * t316;
    let t318 = IHyy * t313;
    let t319 = IHxx * t308 + IHxz * t309 + t313 * t317 - t314 * t318;
    let t320 = -sin_pitch * sin_lam * pitch_rate;
    let t321 = cos_pitch * cos_lam * pitch_rate;
    let t322 = sin_pitch * sin_lam * cos_steer - cos_pitch * cos_lam * cos_steer;
    let t323 = sin_pitch * cos_lam * cos_steer + cos_pitch * sin_lam * cos_steer;
    let t324 = sin_steer
        * (lean_rate * t302 - steer_rate * pitch_rate
            + yaw_rate
                * (-sin_lean * steer_rate + cos_lean * (t320 + t321)
                    + lean_rate
                        * (-sin_lean * sin_pitch * cos_lam
                            - sin_lean * cos_pitch * sin_lam)))
        + lean_rate * steer_rate * t322
        + yaw_rate * (cos_lean * cos_steer * lean_rate + cos_lean * steer_rate * t323);
    let t325 = IHxx * t316 + IHxz * t314;
    let t326 = IHyy * t324 - t316 * t317 + t314 * t325;
    let t327 = IHzz * t309 + IHxz * t308 + t316 * t318 - t313 * t325;
    let t328 = -sin_pitch * cos_steer * rF - cos_pitch * c + t109;
    let t329 = sin_lean * sin_lam * sin_steer * rF - sin_lean * cos_lam * sin_steer * c
        + cos_lean
            * (t72 - cos_pitch * cos_steer * rF
                + cos_lam
                    * (t170 + cos_pitch * sin_lam * c * t35
                        + cos_lam * (sin_pitch * c * t35 + t172)));
    let t330 = sin_lean
        * (t74 + cos_pitch * cos_steer * rF
            + cos_lam
                * (t36 + cos_pitch * sin_lam * c * t38
                    + cos_lam * (sin_pitch * c * t38 + t39))) + t42 + t43;
    let t331 = -t328 * t294 + t330 * t293;
    let t332 = -t330 * t297 + t329 * t294;
    let t333 = t286 + t328 * t289 - t329 * t292 - t293 * t331 + t297 * t332;
    let t334 = -mF * t333;
    let t335 = t328 * t297 - t329 * t293;
    let t336 = t301 - t328 * t304 + t330 * t292 + t293 * t335 - t294 * t332;
    let t337 = mF * (g - t336);
    let t338 = IFxx * t314;
    let t339 = IFyy * (t310 + t311 + t312 + front_wheel_rate);
    let t340 = IFxx * t308 + t313 * t338 - t314 * t339;
    let t341 = IFxx * t316;
    let t342 = IFyy * t324 - t316 * t338 + t314 * t341;
    let t343 = IFxx * t309 + t316 * t339 - t313 * t341;
    let t344 = -2.0 * cos_lean * rR * lean_rate * yaw_rate;
    let t345 = t344 - t281 * t245 + t284 * t266 + t240 * t283 - t249 * t300;
    let t346 = -mH * (t345 - t295 * t289 + t290 * t304 + t294 * t296 - t297 * t305);
    let t347 = t345 - t330 * t289 + t329 * t304 + t294 * t331 - t297 * t335;
    let t348 = -mF * t347;
    let t349 = -mU
        * (t344 - t237 * t245 + t246 * t266 + t240 * t241 - t249 * t263 - t258 * t253
            + t254 * t267 + t257 * t259 - t260 * t268);
    let t350 = -mB * (t344 - t273 * t245 + t275 * t266 + t240 * t274 - t249 * t278);
    let t351 = -mR * t344;
    let t352 = cos_lean * lean_rate * yaw_rate;
    let t353 = -(IRyy * t352 - t211 * t235 + t216 * t220);
    let t354 = -(IByy * t352 - t211 * t233 + t216 * t217);
    let t355 = -t342;
    let t356 = cos_lam * cos_lam;
    let t357 = cos_pitch
        * (-2.0 * sin_pitch * sin_lam * cos_lam + cos_pitch * (-1.0 + 2.0 * t356));
    let t358 = -t356;
    let t359 = cos_steer * cos_steer;
    let t360 = cos_pitch
        * (2.0 * sin_pitch * sin_lam * cos_lam + cos_pitch * (1.0 - 2.0 * t356));
    let t361 = 1.0
        + cos_lean
            * (cos_lean * (t357 + t358 + t359 * (1.0 + t360 + t356))
                + cos_steer
                    * (-2.0 * sin_lean * sin_pitch * cos_lam * sin_steer
                        - 2.0 * sin_lean * cos_pitch * sin_lam * sin_steer)) - t359;
    let t362 = 1.0 / t361.sqrt();
    let t363 = sin_pitch * cos_lam * sin_steer + cos_pitch * sin_lam * sin_steer;
    let t364 = sin_lean * cos_steer * front_wheel_rate + t248
        + cos_lean
            * (-sin_pitch * sin_lam * steer_rate + cos_pitch * cos_lam * steer_rate
                + front_wheel_rate * t363) + yaw_rate;
    let t365 = sin_lean * sin_steer * t288 + cos_lean * cos_steer;
    let t366 = -cos_lean * pitch_rate * t60 + lean_rate * t365
        + steer_rate * (sin_lean * t60 * t291 + t365 * t124);
    let t367 = t364 * t365 * t366;
    let t368 = -sin_pitch * cos_lam * sin_steer - cos_pitch * sin_lam * sin_steer;
    let t369 = sin_lean
        * (sin_pitch * sin_lam * steer_rate - cos_pitch * cos_lam * steer_rate
            + front_wheel_rate * t368) + cos_lean * cos_steer * front_wheel_rate + t240;
    let t370 = -lean_rate * t125 + steer_rate * (cos_lean * t60 * t291 + t125 * t288)
        + t60 * t249;
    let t371 = t362 * t362;
    let t372 = rF * t362
        * (cos_lean
            * (sin_lean * (t360 + t356 + t359 * (-1.0 + t357 + t358))
                + cos_lean * cos_steer
                    * (-2.0 * sin_pitch * cos_lam * sin_steer
                        - 2.0 * cos_pitch * sin_lam * sin_steer)) + cos_steer * t363);
    let t373 = sin_lean * lean_rate * steer_rate * t59
        + cos_lean
            * (t252
                + steer_rate
                    * (-sin_pitch * cos_lam * pitch_rate
                        - cos_pitch * sin_lam * pitch_rate)
                + front_wheel_rate
                    * (-sin_pitch * sin_lam * sin_steer * pitch_rate
                        + cos_pitch * cos_lam * sin_steer * pitch_rate
                        + cos_steer * lean_rate + steer_rate * t323))
        + front_wheel_rate
            * (-sin_lean * sin_steer * steer_rate + sin_lean * lean_rate * t368);
    let t374 = rF * t362 * t361;
    let t375 = -sin_lean * lean_rate * pitch_rate + lean_rate * yaw_rate
        + steer_rate
            * (t303 + sin_pitch * (cos_lean * sin_lam * lean_rate + cos_lam * yaw_rate)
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
                    * (sin_lean * (-sin_pitch * cos_lam * cos_steer + t56)
                        - cos_lean * sin_steer));
    let t376 = -t364 * t60 * t366;
    let t377 = sin_pitch
        * (sin_lam * sin_steer * front_wheel_rate + cos_lam * steer_rate)
        + cos_pitch * (t315 - cos_lam * sin_steer * front_wheel_rate) + lean_rate;
    let t378 = cos_lean * pitch_rate * t125
        + steer_rate * (sin_lean * t125 * t59 + cos_lean * t365 * t59)
        + t365 * (t265 - yaw_rate);
    let t379 = rF * t362
        * (-sin_lean * sin_pitch * sin_lam * sin_steer * cos_steer
            + sin_lean * cos_pitch * cos_lam * sin_steer * cos_steer
            + cos_lean
                * (cos_pitch
                    * (t119 + sin_pitch * t359
                        + cos_pitch * cos_lam * (2.0 * sin_lam - 2.0 * sin_lam * t359)
                        + t356 * (2.0 * sin_pitch - 2.0 * sin_pitch * t359))
                    + cos_lam * (-sin_lam + sin_lam * t359)));
    let t380 = t247
        + steer_rate
            * (t320 + t321
                + yaw_rate
                    * (-sin_lean * sin_pitch * sin_lam + sin_lean * cos_pitch * cos_lam))
        + front_wheel_rate
            * (sin_pitch * cos_lam * sin_steer * pitch_rate
                + cos_pitch * sin_lam * sin_steer * pitch_rate + steer_rate * t322
                + yaw_rate
                    * (sin_lean * sin_pitch * cos_lam * sin_steer
                        + sin_lean * cos_pitch * sin_lam * sin_steer
                        - cos_lean * cos_steer));
    let t381 = -t377 * t365 + t369 * t60;
    let t382 = 1.0 / cos_lean;
    let t383 = -sin_lean * lean_rate;
    let t384 = cos_lean * lean_rate;
    let t385 = t382 * t382;
    let t386 = cos_lean * cos_lean;
    let t387 = -cos_lean * yaw_rate;
    Dynamics {
        mass_matrix: [
            [
                sin_pitch * (t0 + t1) + cos_pitch * (t5 + t6 + t7)
                    + mR * (t8 * t8 + t9 * t9) + mB * (t15 * t15 + t16 * t16)
                    + mH * (t29 * t29 + t32 * t32) + mF * (t41 * t41 + t44 * t44)
                    + mU * (t47 * t47 + t48 * t48) + t49 * t50 + t3 * t51 + t52 * t58
                    + t60 * t61 + t57 * t62 + t52 * t63 + t60 * t64 + t57 * t65,
                t71 + t76 + t52 * t77 + t57 * t78 + t52 * t79 + t57 * t80,
                t2 + t86 + t4,
                0.0,
                sin_pitch * (t89 + t90) + cos_pitch * (t94 + t95 + t96) + t99 + t104
                    + t111 + t115 + t49 * t117 + t3 * t118 + t52 * t122 + t60 * t126
                    + t57 * t127 + t52 * t128 + t60 * t129 + t57 * t130,
                cos_pitch * t132 + t135 + t140 + t145 + t148 + t49 * t149 + t3 * t150
                    + t52 * t153 + t60 * t154 + t57 * t155 + t52 * t156 + t60 * t157
                    + t57 * t158,
                t64,
            ],
            [
                sin_lam * (t58 + t63) + cos_lam * (t62 + t65) + t71 + t76,
                sin_lam * (t77 + t79) + cos_lam * (t78 + t80)
                    + mH * (t159 * t159 + t68 * t68 + t70 * t70)
                    + mF * (t160 * t160 + t73 * t73 + t75 * t75),
                0.0,
                t161,
                sin_lam * (t122 + t128) + cos_lam * (t127 + t130) + t167 + t174,
                sin_lam * (t153 + t156) + cos_lam * (t155 + t158) + t176 + t178,
                0.0,
            ],
            [
                t86 + t5,
                0.0,
                mU * (t179 * t179 + t84 * t84 + t85 * t85) + IUxx,
                t180,
                t183 + t94,
                t185 + t132,
                0.0,
            ],
            [
                0.0,
                t161,
                t180,
                mR * (t11 * t11) + IRyy + mB * (t11 * t11) + mH * (t11 * t11)
                    + mF * (t11 * t11) + mU * (t11 * t11),
                t187 + t192 + t193 + t194 + t195 + t196,
                t197,
                0.0,
            ],
            [
                t99 + t104 + t111 + t115 + t5 * t88 + t50 * t116 + t51 * t92 + t6 * t88
                    + t0 * t87 + t58 * t120 + t61 * t125 + t62 * t121 + t7 * t88
                    + t1 * t87 + t63 * t120 + t64 * t125 + t65 * t121,
                t167 + t174 + t77 * t120 + t78 * t121 + t79 * t120 + t80 * t121,
                t183 + t91 + t93,
                t196 + t187 + t192 + t193 + t194 + t195,
                sin_lean * (t198 + t196) + mR * (t186 * t186)
                    + mB * (t191 * t191 + t98 * t98) + mH * (t166 * t166 + t103 * t103)
                    + mF * (t173 * t173 + t110 * t110) + mU * (t182 * t182 + t114 * t114)
                    + t88 * t94 + t116 * t117 + t92 * t118 + t88 * t95 + t87 * t89
                    + t120 * t122 + t125 * t126 + t121 * t127 + t88 * t96 + t87 * t90
                    + t120 * t128 + t125 * t129 + t121 * t130,
                sin_lean * (IRyy + IByy) + t199 + t200 + t201 + t202 + t203 + t88 * t132
                    + t116 * t149 + t92 * t150 + t120 * t153 + t125 * t154 + t121 * t155
                    + t120 * t156 + t125 * t157 + t121 * t158,
                t129,
            ],
            [
                cos_steer * (t61 + t64) + cos_rider_lean * t50 + t135 + t140 + t145
                    + t148 + t51 * t131 + t58 * t151 + t62 * t152 + t63 * t151
                    + t65 * t152,
                t176 + t178 + t77 * t151 + t78 * t152 + t79 * t151 + t80 * t152,
                t185 + t132,
                t197,
                cos_steer * (t126 + t129) + cos_rider_lean * t117 + t199 + t200 + t201
                    + t202 + t203 + t118 * t131 + t198 + t122 * t151 + t127 * t152 + t196
                    + t128 * t151 + t130 * t152,
                cos_steer * (t154 + t157) + cos_rider_lean * t149 + mR * (t11 * t11)
                    + IRyy + mB * (t190 * t190 + t133 * t133 + t134 * t134) + IByy
                    + mH * (t175 * t175 + t136 * t136 + t139 * t139)
                    + mF * (t177 * t177 + t141 * t141 + t144 * t144)
                    + mU * (t184 * t184 + t146 * t146 + t147 * t147) + t131 * t150
                    + t151 * t153 + t152 * t155 + t151 * t156 + t152 * t158,
                t157,
            ],
            [t64, 0.0, 0.0, 0.0, t129, t157, IFyy],
        ],
        forcing: [
            sin_pitch * (-t218 - t221) + cos_pitch * (t232 - t234 - t236) + lean_torque
                + t47 * t262 + t48 * t269 - t49 * t271 - t3 * t272 + t15 * t277
                + t16 * t279 + t29 * t299 + t32 * t306 - t52 * t319 - t60 * t326
                - t57 * t327 + t8 * (-mR * t244) + t9 * (mR * (g - t264)) + t41 * t334
                + t44 * t337 - t52 * t340 - t60 * t342 - t57 * t343,
            sin_lam * (-t319 - t340) + cos_lam * (-t327 - t343) + steer_torque
                + t159 * t346 + t68 * t299 + t70 * t306 + t160 * t348 + t73 * t334
                + t75 * t337,
            -kP * rider_lean - cP * rider_lean_rate + hip_torque + t179 * t349
                + t84 * t262 + t85 * t269 + t232,
            t11 * t349 + t11 * t350 + t11 * t346 + t11 * t351 + t353 + t11 * t348,
            sin_lean * (t354 + t353) + t182 * t349 + t114 * t262 - t88 * t231
                - t116 * t271 - t92 * t272 + t191 * t350 + t98 * t277 - t88 * t234
                - t87 * t218 + t166 * t346 + t103 * t299 - t120 * t319 - t125 * t326
                - t121 * t327 + t186 * t351 - t88 * t236 - t87 * t221 + t173 * t348
                + t110 * t334 - t120 * t340 - t125 * t342 - t121 * t343,
            cos_steer * (-t326 + t355) - cos_rider_lean * t271 + t184 * t349
                + t146 * t262 + t147 * t269 - t131 * t272 + t190 * t350 + t133 * t277
                + t134 * t279 + t354 + t175 * t346 + t136 * t299 + t139 * t306
                - t151 * t319 - t152 * t327 + t11 * t351 + t353 + t177 * t348
                + t141 * t334 + t144 * t337 - t151 * t340 - t152 * t343,
            t355,
        ],
        constraint_bias: [
            rF * t362
                * (t367 + t125 * (-2.0 * t369 * t366 + t364 * t370)
                    + t371 * t125 * (t369 * t366 + t125 * (-t369 * t125 * t366 + t367)))
                + t347 - t372 * t373 + t374 * t375,
            rF * t362
                * (t376 + t125 * (2.0 * t377 * t366 - t364 * t378)
                    + t371 * t125 * (-t377 * t366 + t125 * (t377 * t125 * t366 + t376)))
                + t333 + t379 * t373 - t374 * t380,
            rF * t362
                * (t125 * (-t377 * t370 + t369 * t378) + t366 * t381
                    + t371 * (t125 * t125) * t366 * t381) + t336 - t379 * t375
                + t372 * t380,
        ],
        contact_velocity: [
            rR
                * (sin_yaw
                    * (-cos_lean * lean_rate
                        + t382
                            * (sin_lean * t383 + cos_lean * t384
                                + cos_lean * t385 * (t384 - t386 * t384)))
                    - cos_yaw * sin_lean * t387 * t382 + cos_yaw * t243),
            rR
                * (-sin_yaw * sin_lean * t387 * t382 + sin_yaw * t243
                    + cos_yaw
                        * (t384
                            + t382
                                * (-sin_lean * t383 - cos_lean * t384
                                    + cos_lean * t385 * (-t384 + t386 * t384)))),
            sin_lean * rR * (lean_rate + t384 * t382 * (-2.0 + t386 * t385)),
        ],
    }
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
fn canonical_into(p: &[f64], out: &mut [f64]) {
    canonical(p.try_into().expect("one value per parameter")).write_row_major(out);
}
fn velocity_constraints_into(p: &[f64], q: &[f64], out: &mut [f64]) {
    let a = velocity_constraints(
        p.try_into().expect("one value per parameter"),
        q.try_into().expect("one value per coordinate"),
    );
    for (slot, value) in out.iter_mut().zip(a.iter().flatten()) {
        *slot = *value;
    }
}
fn dynamics_into(p: &[f64], q: &[f64], u: &[f64], inputs: &[f64], out: &mut [f64]) {
    dynamics(
            p.try_into().expect("one value per parameter"),
            q.try_into().expect("one value per coordinate"),
            u.try_into().expect("one value per speed"),
            inputs.try_into().expect("one value per input"),
        )
        .write_into(out);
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
    coordinates: &CANONICAL_COORDINATES,
    canonical_into,
    nonlinear: Nonlinear {
        coordinates: &COORDINATES,
        speeds: &SPEEDS,
        independent_speeds: 4usize,
        inputs: &INPUTS,
        constraints: 3usize,
        holonomic: 1usize,
        velocity_constraints_into,
        dynamics_into,
        contact_into,
        potential_energy: potential_energy_of,
        steady_speeds_into,
    },
};
