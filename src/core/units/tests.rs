use super::*;

#[test]
fn inches_are_exact() {
    assert_eq!(parse_si("5 in", Dimension::Length).unwrap(), 5.0 * 0.0254);
    assert_eq!(parse_si("127 mm", Dimension::Length).unwrap(), 0.127);
    assert_eq!(parse_si("0.6in", Dimension::Length).unwrap(), 0.6 * 0.0254);
}

#[test]
fn degrees_and_signs() {
    let v = parse_si("-90 deg", Dimension::Angle).unwrap();
    assert!((v + std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    assert_eq!(parse_si("2.5e-3 m", Dimension::Length).unwrap(), 2.5e-3);
}

#[test]
fn torque_units_agree_with_hand_conversion() {
    // 361 lbf*in = 40.79 N*m (brief section 5 quotes 40.8 N*m for 361 lbf*in).
    let t = parse_si("361 lbf*in", Dimension::Torque).unwrap();
    assert!((t - 40.787).abs() < 1e-3, "{t}");
    // 68.56 oz*in = 0.484 N*m (brief section 5: 0.48 N*m).
    let t = parse_si("68.56 oz*in", Dimension::Torque).unwrap();
    assert!((t - 0.48414).abs() < 1e-4, "{t}");
    assert_eq!(
        from_si(t, "oz*in", Dimension::Torque).map(|v| (v * 100.0).round()),
        Some(6856.0)
    );
}

#[test]
fn missing_unit_is_named() {
    let e = parse_si("5", Dimension::Length).unwrap_err();
    assert!(e.to_string().contains("has no unit"), "{e}");
    assert!(e.to_string().contains("5 in"), "{e}");
}

#[test]
fn wrong_dimension_is_named() {
    let e = parse_si("5 N", Dimension::Length).unwrap_err();
    let msg = e.to_string();
    assert!(msg.contains("is a force, expected a length"), "{msg}");
}

#[test]
fn unknown_unit_lists_known_ones() {
    let e = parse_si("5 furlong", Dimension::Length).unwrap_err();
    assert!(e.to_string().contains("unknown unit \"furlong\""), "{e}");
    assert!(e.to_string().contains("mm"), "{e}");
}

#[test]
fn nan_and_infinity_are_rejected() {
    for text in ["NaN in", "inf mm", "-inf m", "nan"] {
        let e = parse_si(text, Dimension::Length).unwrap_err();
        assert!(matches!(e, UnitError::NotFinite { .. }), "{text}: {e}");
    }
    assert!(matches!(
        parse_si("1e999 m", Dimension::Length),
        Err(UnitError::NotFinite { .. })
    ));
}

#[test]
fn garbage_is_not_a_number() {
    let e = parse_si("five in", Dimension::Length).unwrap_err();
    assert!(matches!(e, UnitError::NotANumber { .. }), "{e}");
}

/// Issue 11 item 13: messages quote at most a short excerpt of a value, counting characters, not bytes.
#[test]
fn excerpt_cuts_long_values_and_says_how_long() {
    assert_eq!(excerpt("5 in"), "5 in");
    let long = "é".repeat(100);
    let e = excerpt(&long);
    assert!(e.starts_with(&"é".repeat(EXCERPT_CHARS)));
    assert!(e.ends_with("... (100 characters)"), "{e}");
}

/// Issue 25 item 12: a number echoed in a message has a handful of significant digits, never 300.
#[test]
fn an_echoed_number_has_six_significant_digits_at_most() {
    assert_eq!(echo_number(2.54e298), "2.54e298");
    assert_eq!(echo_number(1e300), "1e300");
    assert_eq!(echo_number(-1.234_567_89e-7), "-1.23457e-7");
    assert_eq!(echo_number(0.0254), "0.0254");
    assert_eq!(echo_number(0.1 + 0.2), "0.3");
    assert_eq!(echo_number(123_456.7), "123457");
    assert_eq!(echo_number(999_999.7), "1e6");
    assert_eq!(echo_number(-0.0), "0");
    assert_eq!(echo_number(7245.0), "7245");
    assert_eq!(echo_number(f64::NAN), "NaN");
    assert_eq!(format!("{}", Si(2.54e298, Dimension::Length)), "2.54e298 m");
}

#[test]
fn a_number_of_300_digits_in_a_message_is_shortened() {
    let long = format!(
        "must be in (0, 1), got {} (from --set x={})",
        1e300,
        -1e300 / 3.0
    );
    assert_eq!(
        shorten_long_numbers(&long),
        "must be in (0, 1), got 1e300 (from --set x=-3.33333e299)"
    );
    let tiny = format!("got {} m", 1.5e-30);
    assert_eq!(shorten_long_numbers(&tiny), "got 1.5e-30 m");
    let plain = "hash 98a3db57803f4cdf, 0.1 + 0.2 = 0.30000000000000004, 123456789012345678901x";
    assert_eq!(shorten_long_numbers(plain), plain);
    assert!(matches!(
        shorten_long_numbers("r1 46.2 mm"),
        std::borrow::Cow::Borrowed(_)
    ));
}
