//! The `bikedyn` command line.

// First, so that its `outln!` is in scope in the commands.
#[macro_use]
pub mod output;

mod batch;
mod bode;
mod control;
mod design;
mod eig;
mod eom;
mod estimate;
mod listing;
mod matrices;
mod motion;
mod plot;
mod serve;
mod simulate;
mod source;
mod speed;
mod stability;
mod sweep;
mod turn;
pub mod warnings;

use clap::{Parser, Subcommand};

use output::print_json;

/// Self-stability of bicycles from the linearised Whipple model (Meijaard et al. 2007).
///
/// Without a command, prints the benchmark bicycle's self-stable speed range and its
/// eigenvalues from 0 to 10 m/s. Units: SI (m, kg, s, rad); speeds in m/s unless a unit is
/// given; eigenvalues in 1/s.
#[derive(Debug, Parser)]
#[command(name = "bikedyn", version, about, long_about)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
    /// Lay JSON out indented even when standard output is not a terminal (it is compact
    /// there, for scripts)
    #[arg(long, global = true)]
    pub pretty: bool,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Canonical matrices M, C1, K0, K2 of M q̈ + v C1 q̇ + (g K0 + v² K2) q = T (and C0, Ks
    /// of models with joint springs)
    Matrices(matrices::Args),
    /// Eigenvalues of the linearised equations against forward speed
    Eig(eig::Args),
    /// Weave and capsize speeds, the self-stable range; is a given speed self-stable?
    Stability(stability::Args),
    /// The generated models
    Models(listing::ModelsArgs),
    /// The embedded library of bicycles (benchmark and measured bicycles, with riders)
    Bicycles(listing::BicyclesArgs),
    /// The geometry nearest a given one that is self-stable over a wanted speed range
    Design(design::Args),
    /// The designer web page on a local server: reshape a bicycle and watch its stable range
    Serve(serve::Args),
    /// Benchmark parameters and the four bodies generated from frame and rider dimensions
    Estimate(estimate::Args),
    /// Weave and capsize speeds as one geometry input or parameter varies
    ///
    /// A point whose design is invalid (a geometry with no knee or elbow position, a parameter
    /// set that is not a physical bicycle) does not stop the sweep: its row carries an `error`
    /// and no speeds. Geometry warnings at a point are listed with its row.
    Sweep(sweep::Args),
    /// The nonlinear equations of motion at one state: accelerations, dependent speeds, pitch
    ///
    /// The pitch follows from the front wheel's contact with the ground; the yaw, pitch and
    /// front wheel rates from rolling without slip. Angles in rad, rates in rad/s.
    Eom(eom::Args),
    /// Simulate the nonlinear motion: a time series sampled every --step seconds
    ///
    /// From steady running at --speed with the given lean, steer and rates, under constant
    /// torques and an optional steer torque pulse, up to --duration (the last sample). Stops,
    /// and says so, when |lean| reaches --fall-lean or |steer| --steer-limit; that fall is
    /// the last sample. Angles in rad, rates in rad/s, torques in N·m, times in s.
    Simulate(simulate::Args),
    /// The feedback gains of one path (INPUT = −K·STATE) that balance the bicycle at a speed,
    /// and the least of them
    ///
    /// The stabilising gains are open intervals bounded by roots of Routh–Hurwitz conditions
    /// (an eigenvalue on the imaginary axis), refined to full precision; the least gain is 0
    /// where the bicycle balances itself.
    Control(control::Args),
    /// The transfer function from an input to a canonical coordinate (exact polynomials,
    /// zeros and poles) and its frequency response
    Bode(bode::Args),
    /// A steady turn of the nonlinear equations (speed, steer torque, yaw rate, radius) and
    /// the eigenvalues of the equations linearised about it; or every hands-free turn at a lean
    ///
    /// The linearisation takes the forward speed as a state, so one eigenvalue is 0: the
    /// direction along the family of turns at other speeds. Its derivatives are exact (dual
    /// numbers through the generated equations).
    Turn(turn::Args),
}

/// Runs the command line; `Err` carries the message for stderr.
pub fn run(cli: Cli) -> Result<(), String> {
    output::force_pretty(cli.pretty);
    match cli.command {
        None => stability::summary(),
        Some(Command::Matrices(args)) => matrices::run(&args),
        Some(Command::Eig(args)) => eig::run(&args),
        Some(Command::Stability(args)) => stability::run(&args),
        Some(Command::Models(args)) => listing::models(&args),
        Some(Command::Bicycles(args)) => listing::bicycles(&args),
        Some(Command::Design(args)) => design::run(&args),
        Some(Command::Serve(args)) => serve::run(&args),
        Some(Command::Estimate(args)) => estimate::run(&args),
        Some(Command::Sweep(args)) => sweep::run(&args),
        Some(Command::Eom(args)) => eom::run(&args),
        Some(Command::Simulate(args)) => simulate::run(&args),
        Some(Command::Control(args)) => control::run(&args),
        Some(Command::Bode(args)) => bode::run(&args),
        Some(Command::Turn(args)) => turn::run(&args),
    }
}
