//! bikedyn-codegen: from model specifications to Rust evaluators.
//!
//! The pipeline, one module a step: [`model_spec`] parses and validates the spec into its IR;
//! [`kinematics`] builds orientations, angular velocities and point velocities;
//! [`kane`] forms the generalized active and inertia forces and the contact constraints;
//! [`linearise`] takes the Jacobians about the steady motion and eliminates the constraints
//! into the canonical form; [`emit`] turns the expressions into Rust (through [`cse`]).
//!
//! symbolica does the algebra. Without a licence it allows one thread in one process, so
//! nothing here spawns threads, and only one generator may run at a time.

pub mod algebra;
pub mod calculus;
pub mod cse;
pub mod emit;
pub mod expression;
pub mod kane;
pub mod kinematics;
pub mod linearise;
pub mod nonlinear;
pub mod symbols;

use std::fmt;
use std::path::{Path, PathBuf};

use model_spec::Model;

use crate::algebra::Algebra;

/// A model the generator cannot handle, with the reason.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct GenerateError {
    pub source: PathBuf,
    pub message: String,
}

impl GenerateError {
    pub fn new(model: &Model, message: impl Into<String>) -> Self {
        Self { source: model.source.clone(), message: message.into() }
    }
}

impl fmt::Display for GenerateError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.source.display(), self.message)
    }
}

impl std::error::Error for GenerateError {}

impl From<model_spec::SpecError> for GenerateError {
    fn from(e: model_spec::SpecError) -> Self {
        let message = match e.line {
            Some(line) => format!("line {line}: {}", e.message),
            None => e.message,
        };
        Self { source: e.file, message }
    }
}

/// One derived model: its symbols, canonical form and nonlinear equations.
pub struct Derived {
    pub symbols: symbols::Symbols,
    pub canonical: linearise::CanonicalForm,
    pub nonlinear: nonlinear::NonlinearForm,
}

/// Derives a model's equations and linearises them.
pub fn derive(model: &Model) -> Result<Derived, GenerateError> {
    let symbols = symbols::Symbols::new(model);
    let algebra = Algebra::new(symbols.all_trig());
    let kin = kinematics::Kinematics::new(model, &symbols, &algebra)?;
    let calculus = calculus::Calculus::new(model, &symbols, &algebra, &kin.inverse_roots);
    let dynamics = kane::Dynamics::new(model, &symbols, &algebra, &kin, &calculus);
    let canonical = linearise::linearise(model, &symbols, &algebra, &kin, &calculus, &dynamics)?;
    let nonlinear = nonlinear::nonlinear(model, &symbols, &algebra, &kin, &calculus, &dynamics)?;
    Ok(Derived { symbols, canonical, nonlinear })
}

/// Checks the staged nonlinear equations of [`nonlinear`] against Kane's equations of
/// [`kane::Dynamics`] multiplied out, as identities in every symbol: M = −∂G/∂u̇ and
/// f = G at u̇ = 0 for the generalized forces G; A = ∂c/∂u for the contact velocities c; the
/// rate term b = ċ at u̇ = 0 up to ω_heading × c (zero where the constraints hold); the root
/// contact velocity. The inverse roots stay symbols on both sides. For the generator's tests.
pub fn verify_nonlinear(model: &Model) -> Result<(), String> {
    use std::collections::{HashMap, HashSet};

    use algebra::{add, apply, cross, int, substitute};
    use symbolica::atom::{Atom, AtomCore};

    let symbols = symbols::Symbols::new(model);
    let algebra = Algebra::new(symbols.all_trig());
    let kin = kinematics::Kinematics::new(model, &symbols, &algebra).map_err(|e| e.to_string())?;
    let calculus = calculus::Calculus::new(model, &symbols, &algebra, &kin.inverse_roots);
    let dynamics = kane::Dynamics::new(model, &symbols, &algebra, &kin, &calculus);
    let form =
        nonlinear::nonlinear(model, &symbols, &algebra, &kin, &calculus, &dynamics).map_err(|e| e.to_string())?;

    let roots: HashSet<algebra::Symbol> = kin.inverse_roots.iter().map(|r| r.symbol).collect();
    let mut values = HashMap::new();
    for (s, value) in form.definitions.iter().filter(|(s, _)| !roots.contains(s)) {
        let expanded = algebra.reduce(&substitute(value, &values));
        values.insert(*s, expanded);
    }
    let expand = |e: &Atom| algebra.reduce(&substitute(e, &values));
    let at_rest: HashMap<algebra::Symbol, Atom> = symbols.acceleration.values().map(|&a| (a, int(0))).collect();
    let identity = |what: String, difference: Atom| {
        let difference = algebra.reduce(&difference);
        if difference.is_zero() {
            Ok(())
        } else {
            Err(format!("{what}: the staged and the multiplied-out forms differ by {} terms", difference.nterms()))
        }
    };
    let speeds = &dynamics.speeds;
    for (r, force) in dynamics.generalized_forces.iter().enumerate() {
        for (s, name) in speeds.iter().enumerate() {
            let direct = -force.derivative(symbols.acceleration[name]);
            identity(format!("M[{r}][{s}]"), expand(&form.mass_matrix[r][s]) - direct)?;
        }
        identity(format!("f[{r}]"), expand(&form.forcing[r]) - substitute(force, &at_rest))?;
    }
    let working_rate = kin.angular_velocity[kin.working_frame].as_ref().expect("working frame");
    for (k, contact) in dynamics.velocity_constraints.chunks(3).enumerate() {
        let c: [Atom; 3] = [contact[0].clone(), contact[1].clone(), contact[2].clone()];
        let turning = cross(working_rate, &c);
        for j in 0..3 {
            let row = 3 * k + j;
            for (s, name) in speeds.iter().enumerate() {
                let direct = c[j].derivative(symbols.speed[name]);
                identity(format!("A[{row}][{s}]"), expand(&form.constraint_matrix[row][s]) - direct)?;
            }
            let direct = substitute(&calculus.d_dt(&c[j]), &at_rest) + &turning[j];
            identity(format!("b[{row}]"), expand(&form.constraint_bias[row]) - direct)?;
        }
    }
    let root = model.wheels.iter().position(|w| w.contact == model_spec::ir::Contact::Root).expect("validated");
    let arm = &kin.wheel_contact[root].centre_to_contact;
    let arm_rate = add(&calculus.d_dt_vector(arm), &cross(working_rate, arm));
    let direct = apply(&kin.heading, &add(&kin.velocity[model.wheels[root].centre], &arm_rate));
    for (j, (staged, direct)) in form.contact_velocity.iter().zip(&direct).enumerate() {
        identity(format!("contact velocity[{j}]"), expand(staged) - direct)?;
    }
    Ok(())
}

/// A generated file: where it goes (relative to the generated crate) and its text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct GeneratedFile {
    pub path: PathBuf,
    pub contents: String,
}

/// Generates the whole `generated/src` tree from the model files in `spec_dir`.
pub fn generate(spec_dir: &Path) -> Result<Vec<GeneratedFile>, GenerateError> {
    let files = model_spec::model_files(spec_dir)?;
    let models: Vec<Model> = model_spec::load_all(spec_dir)?;
    let mut out = Vec::new();
    for (model, file) in models.iter().zip(&files) {
        let derived = derive(model)?;
        let hash = model_spec::spec_hash(std::slice::from_ref(file))?;
        let shown = format!("model-spec/models/{}", file.file_name().map(|n| n.to_string_lossy()).unwrap_or_default());
        let contents = emit::model_module(model, &derived, &hash, &shown)?;
        out.push(GeneratedFile { path: PathBuf::from(format!("src/{}.rs", model.name)), contents });
    }
    let all_hash = model_spec::spec_hash(&files)?;
    let refs: Vec<&Model> = models.iter().collect();
    let lib =
        emit::library(&refs, &all_hash).map_err(|message| GenerateError { source: spec_dir.to_path_buf(), message })?;
    out.push(GeneratedFile { path: PathBuf::from("src/lib.rs"), contents: lib });
    Ok(out)
}

/// The files under `generated_dir` that differ from `files` (or are missing), and the
/// generated sources there that nothing generates any more.
pub fn stale(generated_dir: &Path, files: &[GeneratedFile]) -> Vec<PathBuf> {
    let mut stale: Vec<PathBuf> = files
        .iter()
        .filter(|f| std::fs::read_to_string(generated_dir.join(&f.path)).ok().as_deref() != Some(f.contents.as_str()))
        .map(|f| generated_dir.join(&f.path))
        .collect();
    if let Ok(entries) = std::fs::read_dir(generated_dir.join("src")) {
        for entry in entries.flatten() {
            let path = entry.path();
            let relative = Path::new("src").join(entry.file_name());
            if path.extension().is_some_and(|x| x == "rs") && !files.iter().any(|f| f.path == relative) {
                stale.push(path);
            }
        }
    }
    stale.sort();
    stale
}

/// Writes `files` under `generated_dir`, removing generated sources no model produces.
pub fn write(generated_dir: &Path, files: &[GeneratedFile]) -> std::io::Result<()> {
    for path in stale(generated_dir, files) {
        match files.iter().find(|f| generated_dir.join(&f.path) == path) {
            Some(f) => std::fs::write(&path, &f.contents)?,
            None => std::fs::remove_file(&path)?,
        }
    }
    Ok(())
}

/// The workspace's `model-spec/models` and `generated` directories.
pub fn workspace_dirs() -> (PathBuf, PathBuf) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    (root.join("model-spec").join("models"), root.join("generated"))
}
