//! Canonical forms for the tests and benchmarks: the published benchmark bicycle of
//! Meijaard et al. (2007) from `tests/data/meijaard2007.json`, and a three-coordinate variant.
//! (Also compiled into `benches/analysis.rs`, whose crate root imports `CanonicalForm`.)

use nalgebra::DMatrix;
use serde_json::Value;

use crate::CanonicalForm;

/// The published reference data.
pub fn published() -> Value {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/data/meijaard2007.json");
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// The published canonical matrices (14 decimals) with g = 9.81 m/s² and C0 = Ks = 0.
pub fn benchmark_form() -> CanonicalForm {
    let data = published();
    let matrix = |name: &str| {
        let rows = data["canonical_matrices"][name].as_array().unwrap_or_else(|| panic!("matrix {name}"));
        let values: Vec<f64> = rows
            .iter()
            .flat_map(|row| row.as_array().unwrap_or_else(|| panic!("{name} row")))
            .filter_map(Value::as_f64)
            .collect();
        DMatrix::from_row_slice(rows.len(), rows.len(), &values)
    };
    CanonicalForm {
        coordinates: vec!["phi", "delta"],
        mode_coordinates: vec![0, 1],
        m: matrix("M"),
        c0: DMatrix::zeros(2, 2),
        c1: matrix("C1"),
        k0: matrix("K0"),
        k2: matrix("K2"),
        ks: DMatrix::zeros(2, 2),
        g: 9.81,
    }
}

/// `form` with a third coordinate: a stiff, damped oscillator (m = 2 kg·m², c = 30 N·m·s,
/// k = 2000 N·m, so s = -7.5 ± 30.7i alone) coupled to the first coordinate through
/// `M[0][2] = coupling` and `Ks[0][2] = 10 · coupling` (symmetric). `coupling = 0` leaves
/// it decoupled.
pub fn with_extra_coordinate(form: CanonicalForm, coupling: f64) -> CanonicalForm {
    let grow = |matrix: &DMatrix<f64>, corner: f64, off_diagonal: f64| {
        let mut grown = matrix.clone().resize(3, 3, 0.0);
        grown[(2, 2)] = corner;
        grown[(0, 2)] = off_diagonal;
        grown[(2, 0)] = off_diagonal;
        grown
    };
    CanonicalForm {
        coordinates: vec![form.coordinates[0], form.coordinates[1], "extra"],
        mode_coordinates: form.mode_coordinates.clone(),
        m: grow(&form.m, 2.0, coupling),
        c0: grow(&form.c0, 30.0, 0.0),
        c1: grow(&form.c1, 0.0, 0.0),
        k0: grow(&form.k0, 0.0, 0.0),
        k2: grow(&form.k2, 0.0, 0.0),
        ks: grow(&form.ks, 2000.0, 10.0 * coupling),
        g: form.g,
    }
}
