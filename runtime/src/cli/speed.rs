//! Speeds with units on the command line: `10km/h`, `2.78m/s`, `6mph`, or a bare number in m/s.

use bikedyn::analysis::{DEFAULT_MAX_SPEED, MAX_SPEED, SpeedGrid};

/// The speeds a command analyses, from 0 to `--max-speed`.
#[derive(Debug, Clone, Copy, clap::Args)]
pub struct SpeedRange {
    /// Highest speed considered, e.g. 72km/h (bare numbers are m/s)
    #[arg(
        long,
        value_name = "SPEED",
        default_value_t = DEFAULT_MAX_SPEED,
        value_parser = parse_max_speed,
        allow_negative_numbers = true
    )]
    pub max_speed: f64,
}

/// The speed in m/s: 0, or from the smallest normal double to [`MAX_SPEED`], the highest the
/// analysis covers (a subnormal speed has too few digits to compute with).
pub fn parse_speed(text: &str) -> Result<f64, String> {
    let t = text.trim().to_ascii_lowercase();
    let units: [(&str, f64); 4] = [("km/h", 1.0 / 3.6), ("kmh", 1.0 / 3.6), ("mph", 0.44704), ("m/s", 1.0)];
    let (number, factor) =
        units.iter().find_map(|(unit, factor)| t.strip_suffix(unit).map(|n| (n.trim(), *factor))).unwrap_or((&t, 1.0));
    match number.parse::<f64>().map(|v| v * factor) {
        Ok(v) if (0.0..=MAX_SPEED).contains(&v) && !v.is_subnormal() => Ok(v),
        _ => Err(format!(
            "`{text}` is not a speed: expected a number from 0 to {MAX_SPEED} m/s, 0 or at least {:e}, with a unit \
             km/h, m/s or mph (e.g. 10km/h; a bare number is m/s)",
            f64::MIN_POSITIVE
        )),
    }
}

/// The highest speed to analyse, in m/s: a speed as for [`parse_speed`], above 0.
pub fn parse_max_speed(text: &str) -> Result<f64, String> {
    let speed = parse_speed(text)?;
    if speed > 0.0 { Ok(speed) } else { Err("the highest speed analysed must be above 0 m/s".to_string()) }
}

/// `START:STOP:STEP`, each a speed as for [`parse_speed`] (e.g. `0:30km/h:1km/h`), as the
/// speeds of that grid.
pub fn parse_speed_grid(text: &str) -> Result<Vec<f64>, String> {
    let parts: Vec<&str> = text.split(':').collect();
    let [start, stop, step] = parts.as_slice() else {
        return Err(format!("--speeds `{text}`: expected START:STOP:STEP, e.g. 1:10:0.5 or 5km/h:30km/h:1km/h"));
    };
    let speed = |part: &str| parse_speed(part).map_err(|e| format!("--speeds `{text}`: {e}"));
    let grid =
        SpeedGrid::new(speed(start)?, speed(stop)?, speed(step)?).map_err(|e| format!("--speeds `{text}`: {e}"))?;
    Ok(grid.speeds())
}

#[cfg(test)]
mod tests {
    use proptest::strategy::Strategy;

    use super::*;

    #[test]
    fn units_convert_to_metres_per_second() {
        assert_eq!(parse_speed("10km/h").unwrap(), 10.0 / 3.6);
        assert_eq!(parse_speed("5 m/s").unwrap(), 5.0);
        assert_eq!(parse_speed("4.2").unwrap(), 4.2);
        assert_eq!(parse_speed(" 36 KM/H ").unwrap(), 10.0);
        assert!((parse_speed("10mph").unwrap() - 4.4704).abs() < 1e-12);
        assert_eq!(parse_max_speed("72km/h").unwrap(), 20.0);
    }

    #[test]
    fn bad_speeds_are_refused() {
        for bad in ["", "fast", "-3m/s", "NaNkm/h", "inf", "10 furlongs", "1e5", "40000km/h"] {
            let message = parse_speed(bad).unwrap_err();
            assert!(message.starts_with(&format!("`{bad}` is not a speed")), "{bad}: {message}");
        }
        assert!(parse_speed("0").is_ok());
        for bad in ["1e-320", "1e-310km/h", "10000.001", "-1e-320"] {
            assert!(parse_speed(bad).unwrap_err().starts_with(&format!("`{bad}` is not a speed")), "{bad}");
        }
        assert_eq!(parse_speed("2.2250738585072014e-308").unwrap(), f64::MIN_POSITIVE);
        assert!(parse_max_speed("0km/h").unwrap_err().contains("above 0 m/s"));
        assert!(parse_max_speed("-1").unwrap_err().contains("`-1` is not a speed"));
    }

    #[test]
    fn speed_grids_take_units() {
        assert_eq!(parse_speed_grid("0:36km/h:5").unwrap(), vec![0.0, 5.0, 10.0]);
        assert!(parse_speed_grid("1:2").unwrap_err().contains("START:STOP:STEP"));
        assert!(parse_speed_grid("1:fast:1").unwrap_err().contains("`fast` is not a speed"));
    }

    proptest::proptest! {
        #![proptest_config(proptest::test_runner::Config { cases: 2_000, failure_persistence: None, ..Default::default() })]

        /// Random numbers with and without units, and random text: a speed in range, or an
        /// error that quotes the text.
        #[test]
        fn any_text_is_a_speed_in_range_or_refused_by_quoting_it(
            text in proptest::prop_oneof![
                (proptest::num::f64::ANY, "(| ?km/h| ?m/s| ?mph| ?kmh)").prop_map(|(v, unit)| format!("{v:e}{unit}")),
                "[-+0-9.e kmhps/A-Z]{0,12}",
            ]
        ) {
            match parse_speed(&text) {
                Ok(v) => proptest::prop_assert!((0.0..=MAX_SPEED).contains(&v) && !v.is_subnormal(), "{text}: {v}"),
                Err(message) => proptest::prop_assert!(message.starts_with(&format!("`{text}` is not a speed")), "{message}"),
            }
        }
    }
}
