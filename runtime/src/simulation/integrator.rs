//! Explicit adaptive integration of `y' = f(t, y)`: Dormand–Prince 8(5,3) with dense output
//! and terminal event location.
//!
//! The method and its constants follow Hairer, Nørsett & Wanner, *Solving Ordinary
//! Differential Equations I* (2nd ed.), II.4–II.6, and their code DOP853: the eighth-order
//! solution is propagated, and embedded fifth- and third-order ones estimate the error; the
//! derivative at a step's end, evaluated once the step is accepted, is the first stage of the
//! next (FSAL), so an attempted step costs eleven evaluations and an accepted one a twelfth.
//! At the tight tolerances of a simulation the eighth order takes about a third of the
//! evaluations of a fifth-order pair. Output times are served by the seventh-order continuous
//! extension instead of by shortening steps, so a fine output grid does not limit the step
//! size; it costs three evaluations more in each step with an output time inside it.

use std::fmt;

use serde::Serialize;

/// Error tolerances: a component's local error must stay below absolute + relative·|y|.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Tolerances {
    /// The error allowed per unit of |y| (dimensionless).
    pub relative: f64,
    /// The error allowed at y = 0 (in the unit of each component of y).
    pub absolute: f64,
}

/// How accurately, and with how much work at most, to integrate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Control {
    /// The error tolerances of each step.
    pub tolerances: Tolerances,
    /// Most evaluations of the right-hand side: more end the integration with
    /// [`IntegrationError::TooMuchWork`], so that its run time stays bounded.
    pub max_evaluations: usize,
}

/// Work done by one integration.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct Statistics {
    /// Steps whose error estimate met the tolerances.
    pub accepted_steps: usize,
    /// Steps attempted and retried with a smaller size because their error estimate did not.
    pub rejected_steps: usize,
    /// Calls of the right-hand side: one at t0 and one more to choose the first step, then
    /// eleven per attempted step, one more per accepted step, and three more per step whose
    /// continuous extension gave an output or located an event.
    pub evaluations: usize,
}

/// Why an integration ended early.
#[derive(Debug, Clone, PartialEq)]
pub enum IntegrationError<E> {
    /// The right-hand side failed (its own error), at time t.
    System {
        /// The time of the failing evaluation (s).
        t: f64,
        /// The right-hand side's error.
        error: E,
    },
    /// The right-hand side, the solution (at any stage of a step, even one that would have
    /// been rejected) or the event function became non-finite at time t.
    NonFinite {
        /// The time at which a value became non-finite (s).
        t: f64,
    },
    /// The step size fell below the resolution of t (stiff or singular problem).
    StepTooSmall {
        /// The time reached (s).
        t: f64,
        /// The step size that fell below the resolution of `t` (s).
        step: f64,
    },
    /// The right-hand side was evaluated [`Control::max_evaluations`] times before the last
    /// output time.
    TooMuchWork {
        /// The time reached (s).
        t: f64,
        /// The evaluations done, the cap.
        evaluations: usize,
    },
    /// Invalid arguments (non-finite or non-positive tolerances, output times not increasing
    /// or before t0, y0 non-finite, ...), with a message saying what is expected.
    Invalid(String),
}

impl<E: fmt::Display> fmt::Display for IntegrationError<E> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            IntegrationError::System { t, error } => write!(f, "the right-hand side failed at t = {t}: {error}"),
            IntegrationError::NonFinite { t } => {
                write!(f, "the solution or its derivative became infinite or NaN at t = {t}")
            }
            IntegrationError::StepTooSmall { t, step } => write!(
                f,
                "the step size {step:e} fell below the resolution of t = {t}: the problem is stiff or singular there"
            ),
            IntegrationError::TooMuchWork { t, evaluations } => write!(
                f,
                "stopped at t = {t} after {evaluations} evaluations of the equations, the cap: the motion is too fast \
                 or too stiff to integrate for this long"
            ),
            IntegrationError::Invalid(message) => write!(f, "invalid integration arguments: {message}"),
        }
    }
}

impl<E: std::error::Error + 'static> std::error::Error for IntegrationError<E> {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            IntegrationError::System { error, .. } => Some(error),
            _ => None,
        }
    }
}

/// How the integration ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Outcome {
    /// Every output time was reached.
    Completed,
    /// The event function changed sign at time `t` (located on the dense output to ~1e-12
    /// relative in t, on the side where the sign has already changed); integration stopped there.
    Event {
        /// The time of the event (s).
        t: f64,
    },
}

/// How an integration ended and what it cost.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Solution {
    /// Whether every output time was reached or an event stopped the integration.
    pub outcome: Outcome,
    /// The steps and evaluations the integration took.
    pub statistics: Statistics,
}

/// The right-hand side f(t, y), writing y' into its third argument.
pub type RightHandSide<'f, E> = dyn FnMut(f64, &[f64], &mut [f64]) -> Result<(), E> + 'f;

/// A function of (t, y) whose change of sign ends the integration.
pub type EventFunction<'g> = dyn FnMut(f64, &[f64]) -> f64 + 'g;

/// Integrates y' = f(t, y) from (t0, y0) within `control`, calling `output(t, y)` at each of `output_times`
/// (ascending, ≥ t0; an output time equal to t0 gets y0) with the dense-output state, and —
/// if `event` is Some — stopping at the first sign change of event(t, y) from its value at t0
/// (from the first non-zero value if it is zero at t0). The sign is checked after every
/// accepted step on the step's endpoints, so two sign changes within one step go unseen;
/// the change is then located by the Illinois method on the interpolant.
/// At an event the `output` callback is called once more with the event time and state, after
/// all the output times before it. Integration ends at the last output time: the last step is
/// shortened to end on it, so nothing after it is evaluated and no event after it is reported.
pub fn integrate<E>(
    f: &mut RightHandSide<'_, E>,
    t0: f64,
    y0: &[f64],
    output_times: &[f64],
    control: Control,
    event: Option<&mut EventFunction<'_>>,
    output: &mut dyn FnMut(f64, &[f64]),
) -> Result<Solution, IntegrationError<E>> {
    validate(t0, y0, output_times, control.tolerances).map_err(IntegrationError::Invalid)?;
    let t_end = output_times[output_times.len() - 1];
    let mut next_output = 0;
    if output_times[0] == t0 {
        output(t0, y0);
        next_output = 1;
    }
    if t_end == t0 {
        return Ok(Solution { outcome: Outcome::Completed, statistics: Statistics::default() });
    }

    let mut watch = event.map(|function| EventWatch::new(function, t0, y0)).transpose()?;
    let mut stepper = Stepper::new(f, t0, y0, t_end, control)?;
    let mut interpolated = vec![0.0; y0.len()];
    loop {
        stepper.step()?;
        if let Some(watch) = &mut watch
            && let Some(t_event) = watch.crossing(&mut stepper, &mut interpolated)?
        {
            for &t in output_times[next_output..].iter().take_while(|&&t| t < t_event) {
                output(t, stepper.state_at(t, &mut interpolated));
            }
            output(t_event, stepper.state_at(t_event, &mut interpolated));
            return Ok(Solution { outcome: Outcome::Event { t: t_event }, statistics: stepper.statistics });
        }
        while let Some(&t) = output_times.get(next_output)
            && t <= stepper.t_new
        {
            if t < stepper.t_new {
                stepper.prepare_dense_output()?;
            }
            output(t, stepper.state_at(t, &mut interpolated));
            next_output += 1;
        }
        if stepper.t_new == t_end {
            return Ok(Solution { outcome: Outcome::Completed, statistics: stepper.statistics });
        }
        stepper.advance();
    }
}

/// Says what is wrong with the arguments, so that the step loop can rely on finite data and
/// positive error scales.
fn validate(t0: f64, y0: &[f64], output_times: &[f64], tolerances: Tolerances) -> Result<(), String> {
    let Tolerances { relative, absolute } = tolerances;
    if !(relative.is_finite() && relative > 0.0 && absolute.is_finite() && absolute > 0.0) {
        return Err(format!(
            "the tolerances must be finite and positive, got relative = {relative}, absolute = {absolute}"
        ));
    }
    if !t0.is_finite() {
        return Err(format!("t0 must be finite, got {t0}"));
    }
    if let Some(index) = y0.iter().position(|value| !value.is_finite()) {
        return Err(format!("y0 must be finite, component {index} is {}", y0[index]));
    }
    let Some(&first) = output_times.first() else {
        return Err("at least one output time is needed: the last one is where integration ends".into());
    };
    if let Some(index) = output_times.iter().position(|t| !t.is_finite()) {
        return Err(format!("output times must be finite, output time {index} is {}", output_times[index]));
    }
    if first < t0 {
        return Err(format!("output times must not precede t0 = {t0}, the first is {first}"));
    }
    if let Some(index) = output_times.windows(2).position(|pair| pair[1] <= pair[0]) {
        return Err(format!(
            "output times must be strictly increasing, output time {} is {} after {}",
            index + 1,
            output_times[index + 1],
            output_times[index]
        ));
    }
    Ok(())
}

/// Stages of a step: the twelve of the method and the thirteenth at the new solution, which
/// is the next step's first (FSAL).
const STAGES: usize = 13;
/// Stages of the continuous extension: three more, evaluated only for a step whose interior
/// is asked for.
const DENSE_STAGES: usize = 16;

// The coefficients of Dormand & Prince's 8(5,3) pair with its seventh-order continuous
// extension, to the digits published with Hairer's code DOP853 (Hairer, Nørsett & Wanner,
// Solving ODEs I, II.5 and II.6). The tests check their order conditions.

/// Nodes c₂…c₁₆: stage s is evaluated at t + c_s·h (c₁ = 0).
#[allow(clippy::excessive_precision)]
const NODES: [f64; DENSE_STAGES - 1] = [
    0.526001519587677318785587544488e-01,
    0.789002279381515978178381316732e-01,
    0.118350341907227396726757197510,
    0.281649658092772603273242802490,
    0.333333333333333333333333333333,
    0.25,
    0.307692307692307692307692307692,
    0.651282051282051282051282051282,
    0.6,
    0.857142857142857142857142857142,
    1.0,
    1.0,
    0.1,
    0.2,
    0.777777777777777777777777777778,
];

/// Coupling coefficients a_sj of stages 2…16 (row s − 2, column j − 1); the row of stage 13
/// is the eighth-order weights, so that stage is the derivative at the new solution.
#[allow(clippy::excessive_precision)]
const COUPLING: [[f64; DENSE_STAGES - 1]; DENSE_STAGES - 1] = {
    let mut a = [[0.0; DENSE_STAGES - 1]; DENSE_STAGES - 1];
    a[0][0] = 5.26001519587677318785587544488e-2;
    a[1][0] = 1.97250569845378994544595329183e-2;
    a[1][1] = 5.91751709536136983633785987549e-2;
    a[2][0] = 2.95875854768068491816892993775e-2;
    a[2][2] = 8.87627564304205475450678981324e-2;
    a[3][0] = 2.41365134159266685502369798665e-1;
    a[3][2] = -8.84549479328286085344864962717e-1;
    a[3][3] = 9.24834003261792003115737966543e-1;
    a[4][0] = 3.7037037037037037037037037037e-2;
    a[4][3] = 1.70828608729473871279604482173e-1;
    a[4][4] = 1.25467687566822425016691814123e-1;
    a[5][0] = 3.7109375e-2;
    a[5][3] = 1.70252211019544039314978060272e-1;
    a[5][4] = 6.02165389804559606850219397283e-2;
    a[5][5] = -1.7578125e-2;
    a[6][0] = 3.70920001185047927108779319836e-2;
    a[6][3] = 1.70383925712239993810214054705e-1;
    a[6][4] = 1.07262030446373284651809199168e-1;
    a[6][5] = -1.53194377486244017527936158236e-2;
    a[6][6] = 8.27378916381402288758473766002e-3;
    a[7][0] = 6.24110958716075717114429577812e-1;
    a[7][3] = -3.36089262944694129406857109825;
    a[7][4] = -8.68219346841726006818189891453e-1;
    a[7][5] = 2.75920996994467083049415600797e1;
    a[7][6] = 2.01540675504778934086186788979e1;
    a[7][7] = -4.34898841810699588477366255144e1;
    a[8][0] = 4.77662536438264365890433908527e-1;
    a[8][3] = -2.48811461997166764192642586468;
    a[8][4] = -5.90290826836842996371446475743e-1;
    a[8][5] = 2.12300514481811942347288949897e1;
    a[8][6] = 1.52792336328824235832596922938e1;
    a[8][7] = -3.32882109689848629194453265587e1;
    a[8][8] = -2.03312017085086261358222928593e-2;
    a[9][0] = -9.3714243008598732571704021658e-1;
    a[9][3] = 5.18637242884406370830023853209;
    a[9][4] = 1.09143734899672957818500254654;
    a[9][5] = -8.14978701074692612513997267357;
    a[9][6] = -1.85200656599969598641566180701e1;
    a[9][7] = 2.27394870993505042818970056734e1;
    a[9][8] = 2.49360555267965238987089396762;
    a[9][9] = -3.0467644718982195003823669022;
    a[10][0] = 2.27331014751653820792359768449;
    a[10][3] = -1.05344954667372501984066689879e1;
    a[10][4] = -2.00087205822486249909675718444;
    a[10][5] = -1.79589318631187989172765950534e1;
    a[10][6] = 2.79488845294199600508499808837e1;
    a[10][7] = -2.85899827713502369474065508674;
    a[10][8] = -8.87285693353062954433549289258;
    a[10][9] = 1.23605671757943030647266201528e1;
    a[10][10] = 6.43392746015763530355970484046e-1;
    a[11][0] = 5.42937341165687622380535766363e-2;
    a[11][5] = 4.45031289275240888144113950566;
    a[11][6] = 1.89151789931450038304281599044;
    a[11][7] = -5.8012039600105847814672114227;
    a[11][8] = 3.1116436695781989440891606237e-1;
    a[11][9] = -1.52160949662516078556178806805e-1;
    a[11][10] = 2.01365400804030348374776537501e-1;
    a[11][11] = 4.47106157277725905176885569043e-2;
    a[12][0] = 5.61675022830479523392909219681e-2;
    a[12][6] = 2.53500210216624811088794765333e-1;
    a[12][7] = -2.46239037470802489917441475441e-1;
    a[12][8] = -1.24191423263816360469010140626e-1;
    a[12][9] = 1.5329179827876569731206322685e-1;
    a[12][10] = 8.20105229563468988491666602057e-3;
    a[12][11] = 7.56789766054569976138603589584e-3;
    a[12][12] = -8.298e-3;
    a[13][0] = 3.18346481635021405060768473261e-2;
    a[13][5] = 2.83009096723667755288322961402e-2;
    a[13][6] = 5.35419883074385676223797384372e-2;
    a[13][7] = -5.49237485713909884646569340306e-2;
    a[13][10] = -1.08347328697249322858509316994e-4;
    a[13][11] = 3.82571090835658412954920192323e-4;
    a[13][12] = -3.40465008687404560802977114492e-4;
    a[13][13] = 1.41312443674632500278074618366e-1;
    a[14][0] = -4.28896301583791923408573538692e-1;
    a[14][5] = -4.69762141536116384314449447206;
    a[14][6] = 7.68342119606259904184240953878;
    a[14][7] = 4.06898981839711007970213554331;
    a[14][8] = 3.56727187455281109270669543021e-1;
    a[14][12] = -1.39902416515901462129418009734e-3;
    a[14][13] = 2.9475147891527723389556272149;
    a[14][14] = -9.15095847217987001081870187138;
    a
};

/// The eighth-order weights b₁…b₁₂ (the coupling row of stage 13).
const WEIGHTS: [f64; STAGES - 1] = {
    let mut b = [0.0; STAGES - 1];
    let mut j = 0;
    while j < STAGES - 1 {
        b[j] = COUPLING[STAGES - 2][j];
        j += 1;
    }
    b
};

/// Eighth- minus fifth-order weights: h·Σ e_s k_s estimates the local error of the embedded
/// fifth-order solution.
#[allow(clippy::excessive_precision)]
const FIFTH_ORDER_ERROR: [f64; STAGES - 1] = [
    0.1312004499419488073250102996e-1,
    0.0,
    0.0,
    0.0,
    0.0,
    -0.1225156446376204440720569753e1,
    -0.4957589496572501915214079952,
    0.1664377182454986536961530415e1,
    -0.3503288487499736816886487290,
    0.3341791187130174790297318841,
    0.8192320648511571246570742613e-1,
    -0.2235530786388629525884427845e-1,
];

/// Eighth- minus third-order weights, the second estimate that DOP853 blends into its error
/// norm so that it does not underestimate the error of large steps.
#[allow(clippy::excessive_precision)]
const THIRD_ORDER_ERROR: [f64; STAGES - 1] = {
    let mut e = WEIGHTS;
    e[0] -= 0.244094488188976377952755905512;
    e[8] -= 0.733846688281611857341361741547;
    e[11] -= 0.220588235294117647058823529412e-1;
    e
};

/// Weights of the four highest terms of the continuous extension over the sixteen stages.
#[allow(clippy::excessive_precision)]
const DENSE_WEIGHTS: [[f64; DENSE_STAGES]; 4] = {
    let mut d = [[0.0; DENSE_STAGES]; 4];
    d[0][0] = -0.84289382761090128651353491142e1;
    d[0][5] = 0.56671495351937776962531783590;
    d[0][6] = -0.30689499459498916912797304727e1;
    d[0][7] = 0.23846676565120698287728149680e1;
    d[0][8] = 0.21170345824450282767155149946e1;
    d[0][9] = -0.87139158377797299206789907490;
    d[0][10] = 0.22404374302607882758541771650e1;
    d[0][11] = 0.63157877876946881815570249290;
    d[0][12] = -0.88990336451333310820698117400e-1;
    d[0][13] = 0.18148505520854727256656404962e2;
    d[0][14] = -0.91946323924783554000451984436e1;
    d[0][15] = -0.44360363875948939664310572000e1;
    d[1][0] = 0.10427508642579134603413151009e2;
    d[1][5] = 0.24228349177525818288430175319e3;
    d[1][6] = 0.16520045171727028198505394887e3;
    d[1][7] = -0.37454675472269020279518312152e3;
    d[1][8] = -0.22113666853125306036270938578e2;
    d[1][9] = 0.77334326684722638389603898808e1;
    d[1][10] = -0.30674084731089398182061213626e2;
    d[1][11] = -0.93321305264302278729567221706e1;
    d[1][12] = 0.15697238121770843886131091075e2;
    d[1][13] = -0.31139403219565177677282850411e2;
    d[1][14] = -0.93529243588444783865713862664e1;
    d[1][15] = 0.35816841486394083752465898540e2;
    d[2][0] = 0.19985053242002433820987653617e2;
    d[2][5] = -0.38703730874935176555105901742e3;
    d[2][6] = -0.18917813819516756882830838328e3;
    d[2][7] = 0.52780815920542364900561016686e3;
    d[2][8] = -0.11573902539959630126141871134e2;
    d[2][9] = 0.68812326946963000169666922661e1;
    d[2][10] = -0.10006050966910838403183860980e1;
    d[2][11] = 0.77771377980534432092869265740;
    d[2][12] = -0.27782057523535084065932004339e1;
    d[2][13] = -0.60196695231264120758267380846e2;
    d[2][14] = 0.84320405506677161018159903784e2;
    d[2][15] = 0.11992291136182789328035130030e2;
    d[3][0] = -0.25693933462703749003312586129e2;
    d[3][5] = -0.15418974869023643374053993627e3;
    d[3][6] = -0.23152937917604549567536039109e3;
    d[3][7] = 0.35763911791061412378285349910e3;
    d[3][8] = 0.93405324183624310003907691704e2;
    d[3][9] = -0.37458323136451633156875139351e2;
    d[3][10] = 0.10409964950896230045147246184e3;
    d[3][11] = 0.29840293426660503123344363579e2;
    d[3][12] = -0.43533456590011143754432175058e2;
    d[3][13] = 0.96324553959188282948394950600e2;
    d[3][14] = -0.39177261675615439165231486172e2;
    d[3][15] = -0.14972683625798562581422125276e3;
    d
};

/// Step-size controller of DOP853: the proposed step is h·SAFETY·err^(−1/8), within
/// [MIN_STEP_FACTOR, MAX_STEP_FACTOR]·h.
const SAFETY: f64 = 0.9;
const MIN_STEP_FACTOR: f64 = 0.333;
const MAX_STEP_FACTOR: f64 = 6.0;
const ERROR_EXPONENT: f64 = 1.0 / 8.0;

/// A step no larger than this many ulps of |t| cannot move t reliably (DOPRI5's test).
const STEP_RESOLUTION: f64 = 10.0 * f64::EPSILON;

/// Relative width in t to which an event's sign change is bracketed.
const EVENT_TIME_TOLERANCE: f64 = 1e-12;
/// Bound on the root finder's work; the Illinois method needs far fewer iterations to reach
/// [`EVENT_TIME_TOLERANCE`] from a bracket of one step.
const MAX_EVENT_ITERATIONS: usize = 100;

/// The integration state and the buffers of a step, allocated once per integration.
///
/// Between [`Stepper::step`] and [`Stepper::advance`], `t`/`y` is the start of the last
/// accepted step, `t_new`/`y_new` its end, and — once [`Stepper::prepare_dense_output`] has
/// run for it — `interpolant` its continuous extension.
struct Stepper<'f, E> {
    rhs: &'f mut RightHandSide<'f, E>,
    tolerances: Tolerances,
    max_evaluations: usize,
    t_end: f64,
    max_step: f64,
    t: f64,
    y: Vec<f64>,
    /// Size to try for the next step.
    proposed_step: f64,
    /// Size of the last accepted step.
    accepted_step: f64,
    /// Stage derivatives k₁…k₁₆ of the last attempted step; k₁ = f(t, y), k₁₃ = f(t_new,
    /// y_new) once the step is accepted, k₁₄…k₁₆ only for its continuous extension.
    stages: [Vec<f64>; DENSE_STAGES],
    stage_state: Vec<f64>,
    t_new: f64,
    y_new: Vec<f64>,
    /// y(t + θh) = y + θ(r₁ + (1−θ)(r₂ + θ(r₃ + (1−θ)(r₄ + θ(r₅ + (1−θ)(r₆ + θ r₇)))))) with
    /// these r₁…r₇.
    interpolant: [Vec<f64>; 7],
    /// Whether `interpolant` is that of the last accepted step.
    dense_output_ready: bool,
    /// The step after a rejection may not grow, or it would likely be rejected again.
    after_rejection: bool,
    statistics: Statistics,
}

impl<'f, E> Stepper<'f, E> {
    fn new(
        rhs: &'f mut RightHandSide<'f, E>,
        t0: f64,
        y0: &[f64],
        t_end: f64,
        control: Control,
    ) -> Result<Self, IntegrationError<E>> {
        let n = y0.len();
        let mut stepper = Stepper {
            rhs,
            tolerances: control.tolerances,
            max_evaluations: control.max_evaluations,
            t_end,
            max_step: t_end - t0,
            t: t0,
            y: y0.to_vec(),
            proposed_step: 0.0,
            accepted_step: 0.0,
            stages: std::array::from_fn(|_| vec![0.0; n]),
            stage_state: vec![0.0; n],
            t_new: t0,
            y_new: vec![0.0; n],
            interpolant: std::array::from_fn(|_| vec![0.0; n]),
            dense_output_ready: false,
            after_rejection: false,
            statistics: Statistics::default(),
        };
        evaluate(
            stepper.rhs,
            &mut stepper.statistics,
            stepper.max_evaluations,
            t0,
            &stepper.y,
            &mut stepper.stages[0],
        )?;
        stepper.proposed_step = stepper.initial_step()?;
        Ok(stepper)
    }

    /// Hairer's starting step (Solving ODEs I, II.4): a guess that moves y by 1 % of its size
    /// (in the error norm), refined so that h⁸ times the size of f or of f' (estimated by an
    /// Euler step of the guess) is 1 % of the tolerance.
    fn initial_step(&mut self) -> Result<f64, IntegrationError<E>> {
        let Tolerances { relative, absolute } = self.tolerances;
        let y = &self.y;
        let scale = |i: usize| absolute + relative * y[i].abs();
        let state_size = scaled_rms(y.len(), |i| y[i] / scale(i));
        let slope_size = scaled_rms(y.len(), |i| self.stages[0][i] / scale(i));
        let euler_step = if state_size < 1e-5 || slope_size < 1e-5 { 1e-6 } else { 0.01 * state_size / slope_size }
            .min(self.max_step);

        for ((state, &y), &slope) in self.stage_state.iter_mut().zip(y).zip(&self.stages[0]) {
            *state = y + euler_step * slope;
        }
        let (initial_slope, rest) = self.stages.split_at_mut(1);
        evaluate(
            self.rhs,
            &mut self.statistics,
            self.max_evaluations,
            self.t + euler_step,
            &self.stage_state,
            &mut rest[0],
        )?;
        let slope_change = scaled_rms(y.len(), |i| (rest[0][i] - initial_slope[0][i]) / scale(i)) / euler_step;

        let derivative_size = slope_size.max(slope_change);
        let from_derivatives = if derivative_size <= 1e-15 {
            (euler_step * 1e-3).max(1e-6)
        } else {
            // The propagated solution's local error is O(h⁹), its estimate's order eight.
            (0.01 / derivative_size).powf(1.0 / 8.0)
        };
        Ok((100.0 * euler_step).min(from_derivatives).min(self.max_step))
    }

    /// Attempts steps until one is accepted, leaving its end in `t_new`/`y_new` and k₁₃ =
    /// f(t_new, y_new).
    fn step(&mut self) -> Result<(), IntegrationError<E>> {
        loop {
            if self.proposed_step <= STEP_RESOLUTION * self.t.abs() {
                return Err(IntegrationError::StepTooSmall { t: self.t, step: self.proposed_step });
            }
            // Stretch a step that would end just short of t_end rather than leave a sliver.
            let reaches_end = self.t + 1.01 * self.proposed_step >= self.t_end;
            let h = if reaches_end { self.t_end - self.t } else { self.proposed_step };
            let error = self.attempt(h)?;
            let error_factor = SAFETY * error.powf(-ERROR_EXPONENT);
            if error <= 1.0 {
                let mut next = (h * error_factor.clamp(MIN_STEP_FACTOR, MAX_STEP_FACTOR)).min(self.max_step);
                if self.after_rejection {
                    next = next.min(h);
                }
                self.proposed_step = next;
                self.after_rejection = false;
                self.accepted_step = h;
                self.t_new = if reaches_end { self.t_end } else { self.t + h };
                self.statistics.accepted_steps += 1;
                self.dense_output_ready = false;
                return evaluate(
                    self.rhs,
                    &mut self.statistics,
                    self.max_evaluations,
                    self.t_new,
                    &self.y_new,
                    &mut self.stages[STAGES - 1],
                );
            }
            self.proposed_step = h * error_factor.max(MIN_STEP_FACTOR);
            self.after_rejection = true;
            self.statistics.rejected_steps += 1;
        }
    }

    /// k_s = f(t + c_s·h, y + h·Σ_j a_sj k_j) over the stages before `stage` (0-based).
    fn evaluate_stage(&mut self, stage: usize, h: f64) -> Result<(), IntegrationError<E>> {
        let (known, unknown) = self.stages.split_at_mut(stage);
        let coupling = &COUPLING[stage - 1][..stage];
        for (i, (value, &y)) in self.stage_state.iter_mut().zip(&self.y).enumerate() {
            let slope: f64 = known.iter().zip(coupling).map(|(k, a)| a * k[i]).sum();
            *value = y + h * slope;
        }
        let t = self.t + NODES[stage - 1] * h;
        evaluate(self.rhs, &mut self.statistics, self.max_evaluations, t, &self.stage_state, &mut unknown[0])
    }

    /// Computes stages 2…12 of a step of size h and its eighth-order solution `y_new`, and
    /// returns DOP853's error norm: the step is acceptable when it is ≤ 1.
    fn attempt(&mut self, h: f64) -> Result<f64, IntegrationError<E>> {
        for stage in 1..STAGES - 1 {
            self.evaluate_stage(stage, h)?;
        }
        let Tolerances { relative, absolute } = self.tolerances;
        let stages = &self.stages[..STAGES - 1];
        let combine =
            |weights: &[f64; STAGES - 1], i: usize| -> f64 { weights.iter().zip(stages).map(|(w, k)| w * k[i]).sum() };
        let (mut fifth, mut third) = (0.0, 0.0);
        for (i, value) in self.y_new.iter_mut().enumerate() {
            *value = self.y[i] + h * combine(&WEIGHTS, i);
            let scale = absolute + relative * self.y[i].abs().max(value.abs());
            fifth += (combine(&FIFTH_ORDER_ERROR, i) / scale).powi(2);
            third += (combine(&THIRD_ORDER_ERROR, i) / scale).powi(2);
        }
        if fifth == 0.0 && third == 0.0 {
            return Ok(0.0);
        }
        // Hairer's blend: for small steps the fifth-order estimate (O(h⁶)) squared over the
        // third-order one (O(h⁴)), which behaves like the eighth-order solution's error.
        Ok(h.abs() * fifth / ((fifth + 0.01 * third) * self.y.len() as f64).sqrt())
    }

    /// Evaluates stages 14…16 of the last accepted step, once, and its continuous extension
    /// (Hairer's DOP853 `CONTD8`), which matches y and f at both ends and has O(h⁸) local
    /// error in between.
    fn prepare_dense_output(&mut self) -> Result<(), IntegrationError<E>> {
        if self.dense_output_ready {
            return Ok(());
        }
        let h = self.accepted_step;
        for stage in STAGES..DENSE_STAGES {
            self.evaluate_stage(stage, h)?;
        }
        let (start, end) = (&self.stages[0], &self.stages[STAGES - 1]);
        let [change, start_bend, end_bend, highest @ ..] = &mut self.interpolant;
        for i in 0..self.y.len() {
            change[i] = self.y_new[i] - self.y[i];
            start_bend[i] = h * start[i] - change[i];
            end_bend[i] = 2.0 * change[i] - h * (start[i] + end[i]);
            for (r, weights) in highest.iter_mut().zip(&DENSE_WEIGHTS) {
                r[i] = h * weights.iter().zip(&self.stages).map(|(d, k)| d * k[i]).sum::<f64>();
            }
        }
        self.dense_output_ready = true;
        Ok(())
    }

    /// The interpolated state at t in [self.t, self.t_new], after [`Self::prepare_dense_output`].
    fn interpolate(&self, t: f64, state: &mut [f64]) {
        debug_assert!(self.dense_output_ready, "the continuous extension is prepared before use");
        let theta = (t - self.t) / self.accepted_step;
        let rest = 1.0 - theta;
        let [r1, r2, r3, r4, r5, r6, r7] = &self.interpolant;
        for (i, value) in state.iter_mut().enumerate() {
            let inner = r4[i] + theta * (r5[i] + rest * (r6[i] + theta * r7[i]));
            *value = self.y[i] + theta * (r1[i] + rest * (r2[i] + theta * (r3[i] + rest * inner)));
        }
    }

    /// The state at t in the last accepted step: exactly `y_new` at its end, else interpolated
    /// into `scratch`.
    fn state_at<'a>(&'a self, t: f64, scratch: &'a mut [f64]) -> &'a [f64] {
        if t == self.t_new {
            &self.y_new
        } else {
            self.interpolate(t, scratch);
            scratch
        }
    }

    /// Moves to the end of the accepted step; its last stage is the next step's first.
    fn advance(&mut self) {
        self.t = self.t_new;
        std::mem::swap(&mut self.y, &mut self.y_new);
        self.stages.swap(0, STAGES - 1);
        self.dense_output_ready = false;
    }
}

/// Calls the right-hand side, turning its failure, or a non-finite state or derivative, into
/// an error at t instead of letting NaN spread through the solution.
fn evaluate<E>(
    rhs: &mut RightHandSide<'_, E>,
    statistics: &mut Statistics,
    max_evaluations: usize,
    t: f64,
    y: &[f64],
    derivative: &mut [f64],
) -> Result<(), IntegrationError<E>> {
    if y.iter().any(|value| !value.is_finite()) {
        return Err(IntegrationError::NonFinite { t });
    }
    if statistics.evaluations >= max_evaluations {
        return Err(IntegrationError::TooMuchWork { t, evaluations: statistics.evaluations });
    }
    statistics.evaluations += 1;
    rhs(t, y, derivative).map_err(|error| IntegrationError::System { t, error })?;
    if derivative.iter().any(|value| !value.is_finite()) {
        return Err(IntegrationError::NonFinite { t });
    }
    Ok(())
}

/// √(mean of component(i)²) over n components (0 for none): the norm of the error control.
fn scaled_rms(n: usize, component: impl Fn(usize) -> f64) -> f64 {
    ((0..n).map(|i| component(i).powi(2)).sum::<f64>() / n.max(1) as f64).sqrt()
}

/// The sign of the event function across accepted steps.
struct EventWatch<'g> {
    function: &'g mut EventFunction<'g>,
    /// Sign at t0, or the first non-zero sign if the function was zero there (0 until then).
    initial_sign: f64,
    /// Value at the start of the current step.
    start_value: f64,
}

impl<'g> EventWatch<'g> {
    fn new<E>(function: &'g mut EventFunction<'g>, t0: f64, y0: &[f64]) -> Result<Self, IntegrationError<E>> {
        let start_value = finite_event_value(function(t0, y0), t0)?;
        Ok(EventWatch { function, initial_sign: sign(start_value), start_value })
    }

    /// The time at which the function first changes sign in the last accepted step, if it does
    /// so between the step's ends.
    fn crossing<E>(
        &mut self,
        stepper: &mut Stepper<'_, E>,
        scratch: &mut [f64],
    ) -> Result<Option<f64>, IntegrationError<E>> {
        let end_value = finite_event_value((self.function)(stepper.t_new, &stepper.y_new), stepper.t_new)?;
        if self.initial_sign == 0.0 {
            self.initial_sign = sign(end_value);
        } else if sign(end_value) != self.initial_sign {
            stepper.prepare_dense_output()?;
            let stepper = &*stepper;
            let function = &mut *self.function;
            let t = locate_sign_change((stepper.t, self.start_value), (stepper.t_new, end_value), |t| {
                stepper.interpolate(t, scratch);
                finite_event_value(function(t, scratch), t)
            })?;
            return Ok(Some(t));
        }
        self.start_value = end_value;
        Ok(None)
    }
}

fn finite_event_value<E>(value: f64, t: f64) -> Result<f64, IntegrationError<E>> {
    if value.is_finite() { Ok(value) } else { Err(IntegrationError::NonFinite { t }) }
}

/// −1, 0 or 1 (`f64::signum` gives 1 for +0).
fn sign(value: f64) -> f64 {
    if value == 0.0 { 0.0 } else { value.signum() }
}

#[derive(Clone, Copy, PartialEq)]
enum BracketEnd {
    Lower,
    Upper,
}

/// Narrows [t_lower, t_upper], where g is non-zero at the lower end and of the other sign or
/// zero at the upper one, by the Illinois method: regula falsi, which keeps the bracket, with
/// the value at an end kept twice in a row halved, which makes it converge superlinearly.
/// Returns the upper end: a time at which the sign has already changed.
fn locate_sign_change<X>(
    (mut t_lower, mut g_lower): (f64, f64),
    (mut t_upper, mut g_upper): (f64, f64),
    mut g: impl FnMut(f64) -> Result<f64, X>,
) -> Result<f64, X> {
    let mut last_moved = None;
    for _ in 0..MAX_EVENT_ITERATIONS {
        if g_upper == 0.0 || t_upper - t_lower <= EVENT_TIME_TOLERANCE * t_lower.abs().max(t_upper.abs()) {
            break;
        }
        let secant = t_upper - g_upper * (t_upper - t_lower) / (g_upper - g_lower);
        let t = if t_lower < secant && secant < t_upper { secant } else { 0.5 * (t_lower + t_upper) };
        if t <= t_lower || t >= t_upper {
            break; // The bracket is as narrow as f64 allows.
        }
        let value = g(t)?;
        if sign(value) == sign(g_lower) {
            if last_moved == Some(BracketEnd::Lower) {
                g_upper *= 0.5;
            }
            (t_lower, g_lower) = (t, value);
            last_moved = Some(BracketEnd::Lower);
        } else {
            if last_moved == Some(BracketEnd::Upper) {
                g_lower *= 0.5;
            }
            (t_upper, g_upper) = (t, value);
            last_moved = Some(BracketEnd::Upper);
        }
    }
    Ok(t_upper)
}

#[cfg(test)]
mod tests {
    use std::convert::Infallible;

    use super::*;

    /// The tolerances, with no cap on the work.
    fn tolerances(relative: f64, absolute: f64) -> Control {
        Control { tolerances: Tolerances { relative, absolute }, max_evaluations: usize::MAX }
    }

    /// `count` + 1 equally spaced times from `start` to `end`.
    fn grid(start: f64, end: f64, count: usize) -> Vec<f64> {
        (0..=count).map(|i| start + (end - start) * i as f64 / count as f64).collect()
    }

    /// Integrates an infallible system, with an event or without, returning every output.
    fn solve_with(
        mut rhs: impl FnMut(f64, &[f64], &mut [f64]),
        y0: &[f64],
        output_times: &[f64],
        tolerances: Control,
        event: Option<&mut EventFunction<'_>>,
    ) -> (Vec<(f64, Vec<f64>)>, Solution) {
        let mut outputs = Vec::new();
        let solution = integrate::<Infallible>(
            &mut |t, y, dy| {
                rhs(t, y, dy);
                Ok(())
            },
            0.0,
            y0,
            output_times,
            tolerances,
            event,
            &mut |t, y| outputs.push((t, y.to_vec())),
        )
        .unwrap_or_else(|error| panic!("integration failed: {error}"));
        (outputs, solution)
    }

    /// Integrates an infallible system without events.
    fn solve(
        rhs: impl FnMut(f64, &[f64], &mut [f64]),
        y0: &[f64],
        output_times: &[f64],
        tolerances: Control,
    ) -> (Vec<(f64, Vec<f64>)>, Solution) {
        solve_with(rhs, y0, output_times, tolerances, None)
    }

    fn decay(_: f64, y: &[f64], dy: &mut [f64]) {
        dy[0] = -y[0];
    }

    fn oscillator(_: f64, y: &[f64], dy: &mut [f64]) {
        dy[0] = y[1];
        dy[1] = -y[0];
    }

    /// y' = cos(t)·y, whose solution from y(0) = 1 is exp(sin t).
    fn modulated_growth(t: f64, y: &[f64], dy: &mut [f64]) {
        dy[0] = t.cos() * y[0];
    }

    /// Largest |y(t) − exp(−t)| over the outputs of y' = −y at t = 1…10.
    fn decay_error(tolerances: Control) -> f64 {
        let (outputs, _) = solve(decay, &[1.0], &grid(1.0, 10.0, 9), tolerances);
        assert_eq!(outputs.len(), 10, "one output per output time");
        outputs.iter().map(|(t, y)| (y[0] - (-t).exp()).abs()).fold(0.0, f64::max)
    }

    #[test]
    fn exponential_decay_is_within_the_tolerance_and_tracks_it() {
        let tight = tolerances(1e-10, 1e-12);
        let (outputs, _) = solve(decay, &[1.0], &grid(1.0, 10.0, 9), tight);
        for (t, y) in &outputs {
            let exact = (-t).exp();
            let bound = 10.0 * (tight.tolerances.absolute + tight.tolerances.relative * exact);
            let error = (y[0] - exact).abs();
            assert!(error <= bound, "y({t}) = {} is off by {error:e}, more than {bound:e}", y[0]);
        }

        // A local-error-per-step controller with h ∝ tol^(1/5) gives a global error ∝ tol^(4/5):
        // 1000× tighter tolerances should gain about 250×, certainly between 1000^0.6 and 1000^1.2.
        let loose_error = decay_error(tolerances(1e-6, 1e-8));
        let tight_error = decay_error(tolerances(1e-9, 1e-11));
        let gain = loose_error / tight_error;
        assert!(
            (63.0..4000.0).contains(&gain),
            "1000× tighter tolerances cut the error from {loose_error:e} to {tight_error:e}, {gain:.0}×"
        );
    }

    #[test]
    fn harmonic_oscillator_dense_output_follows_cos_and_sin_and_keeps_energy() {
        let times = grid(0.0, 20.0, 2000);
        let (outputs, solution) = solve(oscillator, &[1.0, 0.0], &times, tolerances(1e-12, 1e-12));
        assert_eq!(outputs.len(), times.len(), "an output at each of the {} times", times.len());
        let (_, final_only) = solve(oscillator, &[1.0, 0.0], &[20.0], tolerances(1e-12, 1e-12));
        assert_same_steps(solution.statistics, final_only.statistics);
        let mut worst_error: f64 = 0.0;
        let mut worst_drift: f64 = 0.0;
        for ((t, y), &expected_t) in outputs.iter().zip(&times) {
            assert_eq!(*t, expected_t, "outputs in the order of the output times");
            worst_error = worst_error.max((y[0] - t.cos()).abs()).max((y[1] + t.sin()).abs());
            worst_drift = worst_drift.max((y[0].powi(2) + y[1].powi(2) - 1.0).abs());
        }
        assert!(worst_error < 1e-10, "the state differs from (cos t, −sin t) by up to {worst_error:e}");
        assert!(worst_drift < 1e-10, "the energy x² + v² drifts from 1 by up to {worst_drift:e}");
    }

    /// Outputs are interpolated, not stepped onto: the output grid changes no step, and costs
    /// only the continuous extension's three evaluations in a step with outputs inside.
    fn assert_same_steps(with_outputs: Statistics, end_only: Statistics) {
        let (steps, end_steps) = (
            (with_outputs.accepted_steps, with_outputs.rejected_steps),
            (end_only.accepted_steps, end_only.rejected_steps),
        );
        assert_eq!(steps, end_steps, "the output grid must not change the steps");
        let extra = with_outputs.evaluations - end_only.evaluations;
        assert!(
            extra.is_multiple_of(3) && extra <= 3 * with_outputs.accepted_steps,
            "{extra} more evaluations for the outputs: {with_outputs:?} against {end_only:?}"
        );
    }

    #[test]
    fn step_count_scales_as_the_eighth_root_of_the_tolerance() {
        let steps = |tolerance: f64| {
            let (_, solution) = solve(oscillator, &[1.0, 0.0], &[20.0], tolerances(tolerance, tolerance));
            solution.statistics.accepted_steps
        };
        let (loose, tight) = (steps(1e-6), steps(1e-11));
        // Eighth order: (1e5)^(1/8) = 4.2; a fifth-order method would need 10× more.
        let ratio = tight as f64 / loose as f64;
        assert!((3.0..6.0).contains(&ratio), "{loose} steps at 1e-6 but {tight} at 1e-11, {ratio:.1}×");
    }

    #[test]
    fn dense_output_between_steps_is_as_accurate_as_the_steps() {
        let tolerance = tolerances(1e-8, 1e-10);
        let times = grid(0.0, 10.0, 10_000);
        let (outputs, solution) = solve(modulated_growth, &[1.0], &times, tolerance);
        assert!(solution.statistics.accepted_steps < 500, "few steps for {} outputs", times.len());
        let (_, at_step_end) = solve(modulated_growth, &[1.0], &[10.0], tolerance);
        assert_same_steps(solution.statistics, at_step_end.statistics);
        for (t, y) in &outputs {
            let exact = t.sin().exp();
            let bound = 10.0 * (tolerance.tolerances.absolute + tolerance.tolerances.relative * exact);
            let error = (y[0] - exact).abs();
            assert!(error <= bound, "dense y({t}) is off by {error:e}, more than {bound:e}");
        }
    }

    #[test]
    fn continuous_extension_has_eighth_order_local_error() {
        // One step of size h from the exact y(0) = 1 of y' = cos(t)·y: the seventh-order
        // interpolant's error at mid-step is O(h⁸), so halving h divides it by 2⁸ = 256 or
        // more (here 390 and 335, the next order still showing), against 128 for one order less.
        let midstep_error = |h: f64| {
            let mut rhs = |t: f64, y: &[f64], dy: &mut [f64]| {
                modulated_growth(t, y, dy);
                Ok::<(), Infallible>(())
            };
            let mut stepper = Stepper::new(&mut rhs, 0.0, &[1.0], h, tolerances(1.0, 1.0)).unwrap();
            stepper.step().unwrap();
            assert_eq!((stepper.t_new, stepper.statistics.rejected_steps), (h, 0), "one accepted step of {h}");
            let mut state = [0.0];
            stepper.prepare_dense_output().unwrap();
            stepper.interpolate(0.5 * h, &mut state);
            (state[0] - (0.5 * h).sin().exp()).abs()
        };
        let errors: Vec<f64> = [0.4, 0.2, 0.1].into_iter().map(midstep_error).collect();
        for pair in errors.windows(2) {
            let ratio = pair[0] / pair[1];
            assert!((200.0..600.0).contains(&ratio), "halving h cut the mid-step error {ratio:.1}× ({errors:?})");
        }
    }

    /// Integrates with an event, returning the solution and the outputs.
    fn solve_until_event(
        rhs: impl FnMut(f64, &[f64], &mut [f64]),
        y0: &[f64],
        output_times: &[f64],
        mut event: impl FnMut(f64, &[f64]) -> f64,
    ) -> (Vec<(f64, Vec<f64>)>, Solution) {
        solve_with(rhs, y0, output_times, tolerances(1e-10, 1e-12), Some(&mut event))
    }

    #[test]
    fn event_on_a_ramp_stops_at_its_crossing_after_the_earlier_outputs() {
        let ramp = |_: f64, _: &[f64], dy: &mut [f64]| dy[0] = 1.0;
        let (outputs, solution) = solve_until_event(ramp, &[0.0], &[0.0, 0.25, 0.75, 1.0], |_, y| y[0] - 0.5);
        let Outcome::Event { t } = solution.outcome else { panic!("no event: {solution:?}") };
        assert!((t - 0.5).abs() <= 1e-12, "event at {t}, not 0.5");
        let times: Vec<f64> = outputs.iter().map(|(t, _)| *t).collect();
        assert_eq!(times, [0.0, 0.25, t], "outputs before the event, then the event");
        let (_, event_state) = &outputs[2];
        assert!((event_state[0] - 0.5).abs() <= 1e-12, "event state {event_state:?}");
    }

    #[test]
    fn ballistic_fall_hits_the_ground_at_the_analytic_time() {
        let fall = |_: f64, y: &[f64], dy: &mut [f64]| {
            dy[0] = y[1];
            dy[1] = -9.81;
        };
        let (outputs, solution) = solve_until_event(fall, &[1.0, 0.0], &[2.0], |_, y| y[0]);
        let exact = (2.0 / 9.81_f64).sqrt();
        let Outcome::Event { t } = solution.outcome else { panic!("no event: {solution:?}") };
        assert!((t - exact).abs() <= 1e-10, "ground hit at {t}, not {exact}");
        assert_eq!(outputs.len(), 1, "only the event state is output: {outputs:?}");
        assert!(outputs[0].1[0].abs() <= 1e-10, "height at the event {:?}", outputs[0].1);
    }

    #[test]
    fn event_after_the_last_output_time_is_not_reported() {
        let ramp = |_: f64, _: &[f64], dy: &mut [f64]| dy[0] = 1.0;
        let (outputs, solution) = solve_until_event(ramp, &[0.0], &[1.0], |_, y| y[0] - 1.5);
        assert_eq!(solution.outcome, Outcome::Completed);
        assert_eq!(outputs.len(), 1, "only the last output time is output: {outputs:?}");
        let (t, y) = &outputs[0];
        assert!(*t == 1.0 && (y[0] - 1.0).abs() <= 1e-14, "the state at the last output time is y({t}) = {y:?}");
    }

    #[test]
    fn failing_right_hand_side_is_reported_with_its_time() {
        let result = integrate(
            &mut |t, y, dy| {
                if t > 0.5 {
                    return Err("beyond the table");
                }
                decay(t, y, dy);
                Ok(())
            },
            0.0,
            &[1.0],
            &[1.0],
            tolerances(1e-8, 1e-10),
            None,
            &mut |_, _| {},
        );
        let Err(IntegrationError::System { t, error }) = result else { panic!("not a System error: {result:?}") };
        assert!(t > 0.5 && t <= 1.0, "failure reported at t = {t}");
        assert_eq!(error, "beyond the table");
    }

    #[test]
    fn nan_derivative_is_reported_as_non_finite() {
        let result = integrate::<Infallible>(
            &mut |t, y, dy| {
                dy[0] = if t > 0.3 { f64::NAN } else { -y[0] };
                Ok(())
            },
            0.0,
            &[1.0],
            &[1.0],
            tolerances(1e-8, 1e-10),
            None,
            &mut |_, _| {},
        );
        let Err(IntegrationError::NonFinite { t }) = result else { panic!("not NonFinite: {result:?}") };
        assert!(t > 0.3 && t <= 1.0, "NaN reported at t = {t}");
    }

    #[test]
    fn the_work_cap_ends_the_integration_where_it_is_reached() {
        let capped = Control { max_evaluations: 100, ..tolerances(1e-12, 1e-12) };
        let result = integrate::<Infallible>(
            &mut |_, y, dy| {
                oscillator(0.0, y, dy);
                Ok(())
            },
            0.0,
            &[1.0, 0.0],
            &[1000.0],
            capped,
            None,
            &mut |_, _| {},
        );
        let Err(IntegrationError::TooMuchWork { t, evaluations: 100 }) = result else { panic!("{result:?}") };
        assert!(t > 0.0 && t < 1000.0, "{t}");
    }

    #[test]
    fn invalid_arguments_are_refused_with_what_is_expected() {
        let attempt = |y0: &[f64], output_times: &[f64], tolerances: Control| {
            let result = integrate::<Infallible>(
                &mut |_, _, _| panic!("the right-hand side must not be called"),
                0.0,
                y0,
                output_times,
                tolerances,
                None,
                &mut |_, _| panic!("nothing must be output"),
            );
            match result {
                Err(IntegrationError::Invalid(message)) => message,
                other => panic!("not Invalid: {other:?}"),
            }
        };
        let good = tolerances(1e-8, 1e-10);
        let cases = [
            (attempt(&[1.0], &[1.0, 0.5], good), "strictly increasing"),
            (attempt(&[1.0], &[0.5, 0.5], good), "strictly increasing"),
            (attempt(&[1.0], &[-1.0, 1.0], good), "must not precede t0"),
            (attempt(&[1.0], &[], good), "at least one output time"),
            (attempt(&[1.0], &[f64::NAN], good), "output times must be finite"),
            (attempt(&[f64::INFINITY], &[1.0], good), "y0 must be finite"),
            (attempt(&[1.0], &[1.0], tolerances(0.0, 1e-10)), "finite and positive"),
            (attempt(&[1.0], &[1.0], tolerances(1e-8, -1.0)), "finite and positive"),
            (attempt(&[1.0], &[1.0], tolerances(f64::NAN, 1e-10)), "finite and positive"),
        ];
        for (message, expected) in cases {
            assert!(message.contains(expected), "message {message:?} does not say {expected:?}");
        }
    }

    #[test]
    fn blow_up_ends_with_an_error_near_the_singularity() {
        // y' = y², y(0) = 1 has the solution 1/(1 − t), infinite at t = 1.
        let result = integrate::<Infallible>(
            &mut |_, y, dy| {
                dy[0] = y[0] * y[0];
                Ok(())
            },
            0.0,
            &[1.0],
            &[2.0],
            tolerances(1e-8, 1e-10),
            None,
            &mut |_, _| {},
        );
        match result {
            Err(IntegrationError::StepTooSmall { t, .. } | IntegrationError::NonFinite { t }) => {
                assert!((t - 1.0).abs() < 1e-6, "stopped at t = {t}, not near the singularity at 1")
            }
            other => panic!("not StepTooSmall or NonFinite: {other:?}"),
        }
    }

    /// The coefficients as transcribed: each stage's couplings sum to its node, the weights
    /// satisfy the quadrature conditions Σ b_j c_j^k = 1/(k + 1) of order eight, the error
    /// estimates vanish on constants, and the continuous extension's top terms vanish at both
    /// ends on constants (a missing digit in any of them breaks one of these).
    #[test]
    fn the_coefficients_meet_their_order_conditions() {
        let node = |stage: usize| if stage == 0 { 0.0 } else { NODES[stage - 1] };
        for (row, coupling) in COUPLING.iter().enumerate() {
            let sum: f64 = coupling.iter().sum();
            assert!((sum - NODES[row]).abs() <= 1e-14, "stage {}: couplings sum to {sum}, not {}", row + 2, NODES[row]);
        }
        for k in 0..8 {
            let quadrature: f64 = WEIGHTS.iter().enumerate().map(|(j, b)| b * node(j).powi(k)).sum();
            let exact = 1.0 / (k as f64 + 1.0);
            assert!((quadrature - exact).abs() <= 1e-14, "Σ b c^{k} = {quadrature}, not {exact}");
        }
        for (what, weights) in [("fifth", FIFTH_ORDER_ERROR), ("third", THIRD_ORDER_ERROR)] {
            let sum: f64 = weights.iter().sum();
            assert!(sum.abs() <= 1e-14, "the {what}-order error weights sum to {sum}");
        }
        for (k, weights) in DENSE_WEIGHTS.iter().enumerate() {
            let sum: f64 = weights.iter().sum();
            assert!(sum.abs() <= 1e-12, "dense weights {k} sum to {sum}");
        }
    }

    #[test]
    fn an_attempt_costs_eleven_evaluations_and_an_acceptance_one_more() {
        // A pulse in the forcing makes the controller reject steps that run into it.
        let mut calls = 0;
        let (_, solution) = solve(
            |t, y, dy| {
                calls += 1;
                dy[0] = -y[0] + 100.0 * (-((t - 5.0) / 0.05).powi(2)).exp();
            },
            &[1.0],
            &[10.0],
            tolerances(1e-8, 1e-10),
        );
        let Statistics { accepted_steps, rejected_steps, evaluations } = solution.statistics;
        assert!(rejected_steps > 0, "the test needs rejected steps: {:?}", solution.statistics);
        assert_eq!(evaluations, calls, "evaluations must count the calls");
        assert_eq!(
            evaluations,
            11 * (accepted_steps + rejected_steps) + accepted_steps + 2,
            "eleven evaluations per attempt, one per acceptance, two for the starting step and none for \
             the continuous extension (the only output is the end): {:?}",
            solution.statistics
        );
    }
}
