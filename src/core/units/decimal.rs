//! Numbers with a fixed count of decimals, written from a rounded integer so that no binary floating-point
//! noise reaches a file (a CMM or CAD reader sees exactly the digits the precision asks for).
//!
//! ```text
//! n = round(|x| 10^d)  (half away from zero),   text = sign, n div 10^d, ".", n mod 10^d (d digits)
//! ```
//!
//! The sign is written only when n > 0, so a value that rounds to zero is "0.0000", never "-0.0000".

/// The most decimals accepted: 10^9 times the largest coordinate of a cam (about 1 m, or 40 in) still fits
/// an i64 with room to spare, and 1e-9 mm is far below any measurement.
pub const MAX_DECIMALS: u32 = 9;

/// `value` with exactly `decimals` digits after the point (no point for 0 decimals; more than
/// [`MAX_DECIMALS`] are taken as that many). A value that is not finite, or too large for an i64 once
/// scaled, is written as Rust writes it (`NaN`, `inf`), which every reader refuses: never a wrong number.
pub fn fixed(value: f64, decimals: u32) -> String {
    let decimals = decimals.min(MAX_DECIMALS);
    let scale = 10_i64.pow(decimals);
    let scaled = (value.abs() * scale as f64).round();
    if !scaled.is_finite() || scaled >= i64::MAX as f64 {
        return format!("{value}");
    }
    let n = scaled as i64;
    let sign = if value < 0.0 && n > 0 { "-" } else { "" };
    let (whole, frac) = (n / scale, n % scale);
    if decimals == 0 {
        format!("{sign}{whole}")
    } else {
        format!("{sign}{whole}.{frac:0width$}", width = decimals as usize)
    }
}

/// A scaled constraint value with its sign and 4 decimals: "0.0000" when it rounds to zero (an active
/// constraint), never "-0.0000"; "-" when not evaluated (a linkage that does not assemble).
pub fn signed_g(g: f64) -> String {
    if !g.is_finite() {
        return "-".into();
    }
    let text = format!("{g:+.4}");
    if text[1..].chars().all(|c| c == '0' || c == '.') {
        "0.0000".into()
    } else {
        text
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn digits_come_from_the_rounded_integer() {
        assert_eq!(fixed(0.1 + 0.2, 4), "0.3000");
        assert_eq!(fixed(-12.34567, 4), "-12.3457");
        // 12.34565 is 12.3456499.. in binary: the digits are those of the binary value.
        assert_eq!(fixed(12.34565, 4), "12.3456");
        assert_eq!(fixed(-0.00004, 4), "0.0000");
        assert_eq!(fixed(2.5, 0), "3");
        assert_eq!(fixed(1.0e-9, 9), "0.000000001");
        assert_eq!(fixed(123.0, 3), "123.000");
        assert_eq!(fixed(f64::NAN, 3), "NaN");
        assert_eq!(fixed(f64::INFINITY, 3), "inf");
        assert_eq!(fixed(1.0, 12), "1.000000000");
    }

    /// Against Rust's own formatting, where both are exact: every value k / 10^4 (k < 10^6) written
    /// with 4 decimals reads back as the same integer k.
    #[test]
    fn written_values_read_back_to_their_integers() {
        for k in (-1_000_000_i64..1_000_000).step_by(7919) {
            let x = k as f64 / 1e4;
            let text = fixed(x, 4);
            let back: f64 = text.parse().unwrap();
            assert_eq!((back * 1e4).round() as i64, k, "{text}");
            assert_eq!(text.split('.').nth(1).unwrap().len(), 4);
        }
    }

    /// Issue 25 item 12: an active constraint's g of -1e-9 was shown as "-0.0000".
    #[test]
    fn a_scaled_constraint_that_rounds_to_zero_has_no_sign() {
        assert_eq!(signed_g(-1e-9), "0.0000");
        assert_eq!(signed_g(1e-9), "0.0000");
        assert_eq!(signed_g(-0.13534), "-0.1353");
        assert_eq!(signed_g(0.13934), "+0.1393");
        assert_eq!(signed_g(f64::INFINITY), "-");
    }
}
