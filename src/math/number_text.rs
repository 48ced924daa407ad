//! Numbers as messages print them: a limit as a user writes it, and a value printed
//! back with at most six significant digits (so that `1e300` is not echoed as 301
//! digits).

/// A limit as a user writes it: `0`, `400`, `0.5`, `1e11` (exponent form below 1e-3 and
/// from 1e6 on).
///
/// # Example
/// ```
/// use facegear::math::plain_number;
/// assert_eq!(plain_number(400.0), "400");
/// assert_eq!(plain_number(1e11), "1e11");
/// assert_eq!(plain_number(2.5e-4), "2.5e-4");
/// ```
pub fn plain_number(x: f64) -> String {
    if x == 0.0 || (1e-3..1e6).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// A value printed back: as [`plain_number`], with at most six significant digits.
///
/// # Example
/// ```
/// use facegear::math::short_number;
/// assert_eq!(short_number(1e300), "1e300");
/// assert_eq!(short_number(268.97264321987), "2.68973e2");
/// assert_eq!(short_number(-0.5), "-0.5");
/// assert_eq!(short_number(f64::NAN), "NaN");
/// ```
pub fn short_number(x: f64) -> String {
    let s = plain_number(x);
    if s.len() <= 12 || !x.is_finite() {
        return s;
    }
    let e = format!("{x:.5e}");
    let (mantissa, exponent) = e.split_once('e').unwrap_or((&e, "0"));
    let mantissa = mantissa.trim_end_matches('0').trim_end_matches('.');
    format!("{mantissa}e{exponent}")
}
