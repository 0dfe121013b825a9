//! Malformed specs are refused with the file, the line and the item named.

use std::path::Path;

use model_spec::{SpecError, models_dir, parse};

fn whipple() -> String {
    std::fs::read_to_string(models_dir().join("whipple.toml")).expect("the Whipple spec is readable")
}

/// Parses the Whipple spec with `from` replaced by `to` (which must occur once).
fn edited(from: &str, to: &str) -> SpecError {
    let text = whipple();
    assert_eq!(text.matches(from).count(), 1, "`{from}` must occur once in whipple.toml");
    let changed = text.replacen(from, to, 1);
    parse(&changed, Path::new("edited.toml")).expect_err("the edited spec must be refused")
}

fn line_of(text: &str, needle: &str) -> usize {
    let at = text.find(needle).expect("needle present");
    text[..at].matches('\n').count() + 1
}

fn assert_names(e: &SpecError, line: usize, words: &[&str]) {
    let shown = e.to_string();
    assert!(shown.starts_with(&format!("edited.toml:{line}:")), "wrong place: {shown}");
    for w in words {
        assert!(shown.contains(w), "`{shown}` should mention `{w}`");
    }
}

#[test]
fn unknown_parent_frame() {
    let e = edited("parent = \"rolled\"", "parent = \"nowhere\"");
    assert_names(&e, line_of(&whipple(), "parent = \"rolled\""), &["rear_frame", "nowhere", "unknown parent frame"]);
}

#[test]
fn cycle_of_frames() {
    let e = edited("name = \"heading\"\nparent = \"ground\"", "name = \"heading\"\nparent = \"front_frame\"");
    assert!(e.to_string().contains("cycle"), "{e}");
    assert!(e.line.is_some());
}

#[test]
fn parameter_used_but_not_declared() {
    let e = edited("offset = [\"xB\", \"0\", \"zB + rR\"]", "offset = [\"xB\", \"0\", \"zB + rRR\"]");
    assert_names(
        &e,
        line_of(&whipple(), "offset = [\"xB\""),
        &["rRR", "not a declared parameter", "rear_frame_mass_centre"],
    );
}

#[test]
fn coordinate_neither_independent_nor_dependent() {
    let e = edited("speed = \"pitch_rate\"", "speed = \"pitch_speed\"");
    assert_names(
        &e,
        line_of(&whipple(), "speed = \"pitch_rate\""),
        &["pitch", "pitch_speed", "neither independent nor dependent"],
    );
}

#[test]
fn unknown_key_and_bad_syntax() {
    let e = edited("down = \"z\"", "down = \"z\"\nup = \"z\"");
    assert!(e.to_string().contains("unknown field `up`"), "{e}");
    assert_eq!(e.line, Some(line_of(&whipple(), "down = \"z\"") + 1));
    let e = edited("name = \"lam\"", "name = lam");
    assert_eq!(e.line, Some(line_of(&whipple(), "name = \"lam\"")), "{e}");
}

#[test]
fn bad_axis_and_bad_expression() {
    let e = edited("axis = \"x\"", "axis = \"w\"");
    assert!(e.to_string().contains("axis `w` must be `x`, `y` or `z`"), "{e}");
    let e = edited("[\"w + c\", \"0\", \"rR\"]", "[\"w + * c\", \"0\", \"rR\"]");
    assert!(e.to_string().contains("w + * c"), "{e}");
}

#[test]
fn unused_parameter_and_missing_root_wheel() {
    let e = edited(
        "[[parameters]]\nname = \"w\"",
        "[[parameters]]\nname = \"spare\"\nunit = \"m\"\nmeaning = \"unused\"\n[[parameters]]\nname = \"w\"",
    );
    assert!(e.to_string().contains("`spare` is declared but never used"), "{e}");
    let e = edited("contact = \"root\"", "contact = \"constrained\"");
    assert!(e.to_string().contains("exactly one wheel must have contact = \"root\""), "{e}");
}

#[test]
fn roles_must_name_distinct_canonical_coordinates() {
    let e = edited("[roles]\nlean = \"lean\"", "[roles]\nlean = \"pitch\"");
    assert_names(&e, line_of(&whipple(), "[roles]") + 1, &["roles.lean", "pitch", "canonical coordinates"]);
    let e = edited("[roles]\nlean = \"lean\"", "[roles]\nlean = \"roll\"");
    assert!(e.to_string().contains("`roll` is not a declared coordinate"), "{e}");
    let e = edited("steer = \"steer\"\n", "steer = \"lean\"\n");
    assert!(e.to_string().contains("lean and steer must be different coordinates"), "{e}");
}

#[test]
fn parameter_bounds_must_be_ordered() {
    let e = edited("below = 1.5707963267948966", "below = -2.0");
    assert_names(&e, line_of(&whipple(), "below = 1.5707963267948966"), &["lam", "must exceed `above`"]);
    let e = edited("above = 0.0", "above = \"zero\"");
    assert!(e.line.is_some(), "{e}");
}

#[test]
fn roles_and_meanings_reach_the_ir() {
    let model = parse(&whipple(), Path::new("whipple.toml")).expect("valid");
    let name = |k: Option<usize>| k.map(|k| model.coordinates[k].name.as_str());
    assert_eq!((name(model.roles.lean), name(model.roles.steer)), (Some("lean"), Some("steer")));
    let w = model.parameters.iter().find(|p| p.name == "w").expect("w");
    assert_eq!((w.above, w.below), (Some(0.0), None));
    assert_eq!(model.bodies[0].meaning, "rear frame");
    // Without [roles], nothing is guessed.
    let text = whipple();
    let at = text.find("[roles]").expect("roles");
    let bare = parse(&text[..at], Path::new("bare.toml")).expect("valid without roles");
    assert_eq!(bare.roles, model_spec::ir::Roles::default());
}

#[test]
fn plausible_range_must_be_two_increasing_finite_numbers() {
    let at = "meaning = \"trail\"\nplausible = [-2.0, 2.0]";
    for range in ["[1.0]", "[2.0, -2.0]", "[0.0, 1.0, 2.0]", "[0.0, inf]", "[nan, 1.0]"] {
        let e = edited(at, &format!("meaning = \"trail\"\nplausible = {range}"));
        assert_names(
            &e,
            line_of(&whipple(), "meaning = \"trail\"") + 1,
            &["parameter `c`", "`plausible` must be [lo, hi]"],
        );
    }
}

/// A name the generated code could not bind, or that would shadow one of its own, is refused
/// where it is declared: `v` would have shadowed the forward speed of `steady_speeds` and
/// given wrong numbers without a compile error.
#[test]
fn names_must_be_free_identifiers_of_the_generated_code() {
    let text = whipple();
    let cases = [
        ("name = \"c\"", "name = \"v\"", &["parameter `v`", "taken by the generated evaluators"][..]),
        ("name = \"lean\"", "name = \"t3\"", &["coordinate `t3`", "taken by the generated evaluators"][..]),
        ("name = \"lean\"", "name = \"sin_lean\"", &["coordinate `sin_lean`", "taken"][..]),
        ("name = \"lean_torque\"", "name = \"match\"", &["input `match`", "Rust keyword"][..]),
        ("independent = [\"lean_rate\"", "independent = [\"lean-rate\"", &["speed `lean-rate`", "a letter, then"][..]),
        ("independent = [\"lean_rate\"", "independent = [\"2lean\"", &["speed `2lean`", "a letter, then"][..]),
    ];
    for (from, to, words) in cases {
        assert_names(&edited(from, to), line_of(&text, from), words);
    }
}
