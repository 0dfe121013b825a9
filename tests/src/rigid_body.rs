//! Laterally symmetric rigid bodies in the benchmark's x–z plane, combined by the
//! parallel-axis theorem: what merging an added body into a Whipple body means.

/// A body as (m, x, z, Ixx, Iyy, Izz, Ixz): mass (kg), mass centre (m, benchmark axes, z
/// down) and the inertia tensor's entries about the mass centre (kg m², Ixz the tensor entry,
/// −∫xz dm).
pub type Body = [f64; 7];

/// `a` plus `sign` times `b` (sign −1 takes `b` out of `a`), about the new mass centre.
pub fn combine(a: Body, b: Body, sign: f64) -> Body {
    let m = a[0] + sign * b[0];
    let x = (a[0] * a[1] + sign * b[0] * b[1]) / m;
    let z = (a[0] * a[2] + sign * b[0] * b[2]) / m;
    // Inertia about the origin of each body, then back to the new centre.
    let about_origin = |p: Body| {
        [
            p[3] + p[0] * p[2] * p[2],
            p[4] + p[0] * (p[1] * p[1] + p[2] * p[2]),
            p[5] + p[0] * p[1] * p[1],
            p[6] - p[0] * p[1] * p[2],
        ]
    };
    let (ia, ib) = (about_origin(a), about_origin(b));
    let i: Vec<f64> = (0..4).map(|k| ia[k] + sign * ib[k]).collect();
    [m, x, z, i[0] - m * z * z, i[1] - m * (x * x + z * z), i[2] - m * x * x, i[3] + m * x * z]
}

/// A solid box of mass `m` and sides `a` (along x), `b` (y), `c` (z) at (x, z), turned by
/// `pitch` (rad) about y: a body any rigid body's inertia could be.
pub fn tilted_box(m: f64, [a, b, c]: [f64; 3], (x, z): (f64, f64), pitch: f64) -> Body {
    let (ixx, iyy, izz) = (m * (b * b + c * c) / 12.0, m * (a * a + c * c) / 12.0, m * (a * a + b * b) / 12.0);
    let (s, co) = pitch.sin_cos();
    // R diag(ixx, ·, izz) Rᵀ for the rotation about y in the x–z plane.
    let xx = co * co * ixx + s * s * izz;
    let zz = s * s * ixx + co * co * izz;
    let xz = co * s * (izz - ixx);
    [m, x, z, xx, iyy, zz, xz]
}
