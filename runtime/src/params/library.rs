//! The embedded library: the Meijaard et al. (2007) benchmark bicycle and the measured
//! bicycles and riders of BicycleParameters (see `runtime/data/README.md`), compiled into
//! the program so that no data files are needed at run time. Bicycles with stored benchmark
//! parameters use them; those with only raw measurements are computed from them
//! ([`measured`](super::measured)).

use super::measured::Measurements;
use super::{ParamError, ParameterSet, Strictness, Warning, rider, text_format, toml_format, validate};
use crate::models;

/// The 25 parameters of the Meijaard et al. (2007) benchmark bicycle, and `g`: the
/// format of the embedded library. Lengths in m, angles in rad, masses in kg, moments
/// and products of inertia in kg m² (about the body's centre of mass, benchmark axes:
/// x forward, y right, z down), g in m/s².
pub const BENCHMARK_PARAMETERS: [&str; 26] = [
    "w", "c", "lam", "rR", "rF", "mR", "IRxx", "IRyy", "xB", "zB", "mB", "IBxx", "IByy", "IBzz", "IBxz", "xH", "zH",
    "mH", "IHxx", "IHyy", "IHzz", "IHxz", "mF", "IFxx", "IFyy", "g",
];

/// The model the library's benchmark parameter sets are for.
fn library_model() -> &'static models::Model {
    models::find(models::DEFAULT_MODEL).expect("the default model is generated")
}

/// Validates a library set for the library's model.
fn checked(set: &ParameterSet) -> Result<Vec<Warning>, ParamError> {
    validate(library_model(), set, Strictness::Lenient)
}

const BENCHMARK_TOML: &str = include_str!("../../data/benchmark.toml");

/// A bicycle in the library, as listed by [`entries`].
#[derive(Debug, Clone, PartialEq)]
pub struct LibraryEntry {
    /// The name [`bicycle`] selects it by, e.g. `Browser` or `Browser+Jason`.
    pub name: &'static str,
    /// A one-line description of the bicycle (and rider), e.g. `Batavus Browser city bicycle`.
    pub description: &'static str,
    /// `Err` says why the entry is not a usable bicycle ([`bicycle`] refuses it).
    pub valid: Result<(), String>,
    /// What reading the entry's data ignored (e.g. bodies the Whipple model has not), and
    /// what validation found implausible.
    pub warnings: Vec<String>,
}

/// The benchmark bicycle of Meijaard et al. (2007), from `data/benchmark.toml`.
pub fn benchmark() -> ParameterSet {
    let mut set = toml_format::parse(BENCHMARK_TOML, "data/benchmark.toml", &BENCHMARK_PARAMETERS)
        .expect("the embedded data/benchmark.toml is a complete parameter file, as its tests check");
    set.source = "benchmark".to_string();
    set
}

/// Every library entry, usable or not, with its validation result.
pub fn entries() -> Vec<LibraryEntry> {
    all()
        .map(|entry| {
            let loaded = entry.load();
            let validated = loaded
                .as_ref()
                .map_err(ToString::to_string)
                .and_then(|(set, _)| checked(set).map_err(|error| error.to_string()));
            let mut warnings = loaded.map(|(_, warnings)| warnings).unwrap_or_default();
            warnings.extend(validated.iter().flatten().map(ToString::to_string));
            LibraryEntry {
                name: entry.name(),
                description: entry.description(),
                valid: validated.map(|_| ()),
                warnings,
            }
        })
        .collect()
}

/// The usable library entry called `name` (any letter case), with the 26 benchmark
/// parameters. `benchmark` selects BicycleParameters' copy of the benchmark bicycle, whose
/// values are those of [`benchmark`].
pub fn bicycle(name: &str) -> Result<ParameterSet, ParamError> {
    let Some(entry) = all().find(|entry| entry.name().eq_ignore_ascii_case(name)) else {
        return Err(ParamError::UnknownBicycle {
            name: name.to_string(),
            known: entries()
                .into_iter()
                .filter(|entry| entry.valid.is_ok())
                .map(|entry| entry.name.to_string())
                .collect(),
        });
    };
    entry
        .load()
        .and_then(|(set, _)| checked(&set).map(|_| set))
        .map_err(|error| ParamError::UnusableBicycle { name: entry.name().to_string(), reason: error.to_string() })
}

/// A bicycle file of BicycleParameters: its stored benchmark parameters
/// (`Parameters/NAMEBenchmark.txt`) or, for [`RAW_BICYCLES`], its raw measurements
/// (`RawData/NAMEMeasured.txt`).
struct Bicycle {
    name: &'static str,
    description: &'static str,
    file: &'static str,
    text: &'static str,
}

/// A BicycleParameters rider file: a rider on one of the bicycles.
struct RiderOn {
    entry: &'static str,
    bicycle: &'static str,
    description: &'static str,
    file: &'static str,
    text: &'static str,
}

macro_rules! bicycle_file {
    ($name:literal) => {
        concat!("bicycles/", $name, "/Parameters/", $name, "Benchmark.txt")
    };
}

macro_rules! bicycle {
    ($name:literal, $description:literal) => {
        Bicycle {
            name: $name,
            description: $description,
            file: bicycle_file!($name),
            text: include_str!(concat!("../../data/bicycleparameters/", bicycle_file!($name))),
        }
    };
}

macro_rules! raw_file {
    ($name:literal) => {
        concat!("bicycles/", $name, "/RawData/", $name, "Measured.txt")
    };
}

macro_rules! raw_bicycle {
    ($name:literal, $description:literal) => {
        Bicycle {
            name: $name,
            description: $description,
            file: raw_file!($name),
            text: include_str!(concat!("../../data/bicycleparameters/", raw_file!($name))),
        }
    };
}

macro_rules! jason_file {
    ($bicycle:literal) => {
        concat!("riders/Jason/Parameters/Jason", $bicycle, "Benchmark.txt")
    };
}

macro_rules! jason_on {
    ($bicycle:literal, $description:literal) => {
        RiderOn {
            entry: concat!($bicycle, "+Jason"),
            bicycle: $bicycle,
            description: $description,
            file: jason_file!($bicycle),
            text: include_str!(concat!("../../data/bicycleparameters/", jason_file!($bicycle))),
        }
    };
}

const BICYCLES: [Bicycle; 12] = [
    bicycle!("Balanceassistv1", "Balance-assist bicycle, first prototype"),
    bicycle!("Benchmark", "The benchmark bicycle of Meijaard et al. (2007), BicycleParameters' copy"),
    bicycle!("Browser", "Batavus Browser city bicycle"),
    bicycle!("Browserins", "Batavus Browser with a rear rack load and additional instrumentation"),
    bicycle!("Crescendo", "Batavus Crescendo"),
    bicycle!("Fisher", "Gary Fisher mountain bike"),
    bicycle!("Pista", "Bianchi Pista track bicycle"),
    bicycle!("Rigid", "Heavily instrumented Surly 1x1"),
    bicycle!("Silver", "Bicycle `Silver` of BicycleParameters"),
    bicycle!(
        "Tms",
        "Two-mass skate of Kooijman et al. (2011): two point masses on skates (zero wheel radii), not a bicycle"
    ),
    bicycle!("Yellow", "Light road bicycle"),
    bicycle!("Yellowrev", "The Yellow road bicycle with its fork reversed"),
];

/// The bicycles with only raw measurements, computed from them.
const RAW_BICYCLES: [Bicycle; 3] = [
    raw_bicycle!(
        "Gyro",
        "Small bicycle with a flywheel in its front wheel (the flywheel is ignored), from raw measurements"
    ),
    raw_bicycle!(
        "Rigidcl",
        "The instrumented Surly 1x1 (Rigid) as set up for its rider experiments, with a split fork, from raw measurements"
    ),
    raw_bicycle!("Stratos", "Batavus Stratos, from raw measurements"),
];

const RIDERS: [RiderOn; 3] = [
    jason_on!("Balanceassistv1", "Balance-assist bicycle with rider Jason as one rigid body"),
    jason_on!("Browser", "Batavus Browser with rider Jason as one rigid body"),
    jason_on!("Rigid", "Instrumented Surly 1x1 with rider Jason as one rigid body"),
];

enum Entry {
    Bicycle(&'static Bicycle),
    Raw(&'static Bicycle),
    WithRider(&'static RiderOn),
}

fn all() -> impl Iterator<Item = Entry> {
    BICYCLES
        .iter()
        .map(Entry::Bicycle)
        .chain(RAW_BICYCLES.iter().map(Entry::Raw))
        .chain(RIDERS.iter().map(Entry::WithRider))
}

/// How messages name an embedded file.
fn embedded(file: &str) -> String {
    format!("bicycleparameters/{file}")
}

impl Entry {
    fn name(&self) -> &'static str {
        match self {
            Entry::Bicycle(bicycle) | Entry::Raw(bicycle) => bicycle.name,
            Entry::WithRider(rider) => rider.entry,
        }
    }

    fn description(&self) -> &'static str {
        match self {
            Entry::Bicycle(bicycle) | Entry::Raw(bicycle) => bicycle.description,
            Entry::WithRider(rider) => rider.description,
        }
    }

    /// The entry's parameter set (its source the entry name) and the warnings of reading it.
    fn load(&self) -> Result<(ParameterSet, Vec<String>), ParamError> {
        let (mut set, warnings) = match self {
            Entry::Bicycle(bicycle) => {
                text_format::parse(bicycle.text, &embedded(bicycle.file), &BENCHMARK_PARAMETERS)?
            }
            Entry::Raw(bicycle) => {
                let estimate = Measurements::parse(bicycle.text, &embedded(bicycle.file))?.estimate()?;
                let ignored = estimate.extra.iter().map(|(name, _, _)| name.as_str()).collect::<Vec<_>>();
                let warnings = (!ignored.is_empty()).then(|| {
                    format!(
                        "{}: ignored: {} (parts that are not bodies of the model)",
                        embedded(bicycle.file),
                        ignored.join(", ")
                    )
                });
                (estimate.parameters, warnings.into_iter().collect())
            }
            Entry::WithRider(on) => {
                let bicycle = BICYCLES.iter().find(|bicycle| bicycle.name == on.bicycle).ok_or_else(|| {
                    ParamError::UnknownBicycle {
                        name: on.bicycle.to_string(),
                        known: BICYCLES.iter().map(|bicycle| bicycle.name.to_string()).collect(),
                    }
                })?;
                let (bicycle, mut warnings) = Entry::Bicycle(bicycle).load()?;
                let (rider, rider_warnings) =
                    text_format::parse(on.text, &embedded(on.file), &rider::RIDER_PARAMETERS)?;
                warnings.extend(rider_warnings);
                (rider::add_rider(&bicycle, &rider)?, warnings)
            }
        };
        set.source = self.name().to_string();
        Ok((set, warnings))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn entry(name: &str) -> LibraryEntry {
        entries().into_iter().find(|entry| entry.name == name).unwrap()
    }

    /// The entry called `name`, read but not validated.
    fn load(name: &str) -> ParameterSet {
        all().find(|entry| entry.name() == name).unwrap().load().unwrap().0
    }

    #[test]
    fn every_entry_is_read_and_validated() {
        let entries = entries();
        let names: Vec<&str> = entries.iter().map(|entry| entry.name).collect();
        assert_eq!(
            names,
            [
                "Balanceassistv1",
                "Benchmark",
                "Browser",
                "Browserins",
                "Crescendo",
                "Fisher",
                "Pista",
                "Rigid",
                "Silver",
                "Tms",
                "Yellow",
                "Yellowrev",
                "Gyro",
                "Rigidcl",
                "Stratos",
                "Balanceassistv1+Jason",
                "Browser+Jason",
                "Rigid+Jason",
            ]
        );
        // Only the two-mass skate is refused. Three measured frames have principal moments
        // that no rigid body has, within their measurement uncertainty: Browser's IByy
        // exceeds IBxx + IBzz by 0.030 kg m² (5 standard uncertainties), Yellow's and
        // Yellowrev's IHyy falls short of the in-plane spread by 0.0023 and 0.0035 kg m².
        // Their tensors are positive definite, so they are usable, with a warning.
        let warned = [("Browser", "IByy = "), ("Yellow", "IHyy = "), ("Yellowrev", "IHyy = ")];
        for entry in &entries {
            if entry.name == "Tms" {
                let reason = entry.valid.as_ref().unwrap_err();
                assert!(reason.starts_with("Tms: rR = 0.0"), "{reason}");
                continue;
            }
            assert_eq!(entry.valid, Ok(()), "{}", entry.name);
            let triangle: Vec<&String> = entry.warnings.iter().filter(|w| w.contains("triangle inequality")).collect();
            match warned.iter().find(|(name, _)| *name == entry.name) {
                Some((_, blamed)) => {
                    let [warning] = triangle[..] else { panic!("{}: {:?}", entry.name, entry.warnings) };
                    assert!(warning.starts_with(&format!("{}: {blamed}", entry.name)), "{warning}");
                }
                None => assert!(triangle.is_empty(), "{}: {triangle:?}", entry.name),
            }
        }
    }

    #[test]
    fn two_mass_skate_is_refused_for_its_wheel_radii() {
        let reason = entry("Tms").valid.unwrap_err();
        assert!(reason.contains("rR = 0.0") && reason.contains("wheel radius"), "{reason}");
        let error = bicycle("tms").unwrap_err();
        assert!(matches!(error, ParamError::UnusableBicycle { .. }), "{error}");
    }

    #[test]
    fn silver_with_its_planar_wheels_is_valid() {
        let silver = bicycle("Silver").unwrap();
        assert_eq!(silver.get("IRyy"), silver.get("IRxx").map(|ixx| 2.0 * ixx));
        assert_eq!(entry("Silver").warnings, Vec::<String>::new());
    }

    #[test]
    fn rigid_reports_its_extra_bodies() {
        let [warning] = entry("Rigid").warnings.try_into().unwrap();
        assert!(warning.contains("ignored: bodies G, S (IGxx, IGxz, IGyy, IGzz, mG, xG, zG; "), "{warning}");
        assert_eq!(entry("Rigid+Jason").warnings.len(), 1);
    }

    #[test]
    fn raw_only_bicycles_are_computed_from_their_measurements() {
        for name in ["Gyro", "Rigidcl", "Stratos"] {
            let set = bicycle(name).unwrap();
            let file = format!("data/bicycleparameters/bicycles/{name}/RawData/{name}Measured.txt");
            let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(file);
            let estimate = Measurements::from_file(&path).unwrap().estimate().unwrap();
            assert_eq!(set.iter().collect::<Vec<_>>(), estimate.parameters.iter().collect::<Vec<_>>(), "{name}");
            assert_eq!(set.uncertainty("lam"), estimate.parameters.uncertainty("lam"), "{name}");
            assert_eq!(set.source, name);
        }
        let [warning] = entry("Gyro").warnings.try_into().unwrap();
        assert!(warning.ends_with("ignored: mD, IDxx, IDyy (parts that are not bodies of the model)"), "{warning}");
    }

    #[test]
    fn names_match_in_any_case() {
        assert_eq!(bicycle("browser+JASON").unwrap().source, "Browser+Jason");
    }

    #[test]
    fn unknown_name_lists_the_usable_bicycles() {
        let error = bicycle("Tandem").unwrap_err();
        let ParamError::UnknownBicycle { ref known, .. } = error else { panic!("{error}") };
        let usable: Vec<&str> =
            entries().into_iter().filter(|entry| entry.valid.is_ok()).map(|entry| entry.name).collect();
        assert_eq!(*known, usable);
        assert!(known.iter().any(|name| name == "Browser") && !known.iter().any(|name| name == "Tms"));
        assert!(error.to_string().contains("Tandem"), "{error}");
    }

    #[test]
    fn browser_with_jason_adds_the_rider_to_the_rear_frame() {
        let browser = load("Browser");
        let with_jason = bicycle("Browser+Jason").unwrap();
        // JasonBrowserBenchmark.txt: mB = 72.0+/-2.0.
        assert_eq!(with_jason.get("mB"), browser.get("mB").map(|mass| mass + 72.0));
        assert_eq!(with_jason.uncertainty("mB"), browser.uncertainty("mB").map(|sigma| sigma.hypot(2.0)));
        for unchanged in BENCHMARK_PARAMETERS.iter().filter(|name| !name.ends_with('B') && !name.starts_with("IB")) {
            assert_eq!(with_jason.get(unchanged), browser.get(unchanged), "{unchanged}");
        }
        assert!(with_jason.get("zB") < browser.get("zB"), "the rider raises the centre of mass");
    }

    #[test]
    fn bicycle_parameters_benchmark_has_the_benchmark_values() {
        let ours = benchmark();
        let theirs = bicycle("benchmark").unwrap();
        assert_eq!(theirs.iter().collect::<Vec<_>>(), ours.iter().collect::<Vec<_>>());
    }
}
