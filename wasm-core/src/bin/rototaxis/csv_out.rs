//! `--format csv`: the rows of the page's CSV exports, byte for byte, so that a figure
//! bundle's README can name the command line that regenerates each of its files. Numbers are
//! written as JavaScript's `String(x)` writes them (ECMAScript Number::toString: the shortest
//! digits that read back as the same double, decimal from 1e-7 to 1e21, else an exponent with
//! its sign), and fields are quoted as d3-dsv's `csvFormatRows` quotes them.

/// `String(x)` of JavaScript for a double.
pub fn js_number(x: f64) -> String {
    if x.is_nan() {
        return "NaN".into();
    }
    if x.is_infinite() {
        return if x > 0.0 { "Infinity".into() } else { "-Infinity".into() };
    }
    if x == 0.0 {
        return "0".into(); // -0 too
    }
    // Rust's `{:e}` without a precision gives the shortest round-trip digits: d.ddde±x
    let e = format!("{:e}", x.abs());
    let (mantissa, exp) = e.split_once('e').expect("{:e} has an exponent");
    let digits: String = mantissa.chars().filter(|c| *c != '.').collect();
    let k = digits.len() as i32;
    // the value is 0.d1d2…dk × 10^n
    let n = exp.parse::<i32>().expect("{:e} exponent is an integer") + 1;
    let sign = if x < 0.0 { "-" } else { "" };
    let body = if k <= n && n <= 21 {
        format!("{digits}{}", "0".repeat((n - k) as usize))
    } else if 0 < n && n <= 21 {
        format!("{}.{}", &digits[..n as usize], &digits[n as usize..])
    } else if -6 < n && n <= 0 {
        format!("0.{}{digits}", "0".repeat((-n) as usize))
    } else {
        let e = n - 1;
        let e = if e < 0 { format!("-{}", -e) } else { format!("+{e}") };
        if k == 1 {
            format!("{digits}e{e}")
        } else {
            format!("{}.{}e{e}", &digits[..1], &digits[1..])
        }
    };
    format!("{sign}{body}")
}

/// One field as d3-dsv writes it: quoted (with doubled quotes) when it holds a quote, a comma
/// or a line break.
pub fn field(s: &str) -> String {
    if s.contains(['"', ',', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// A header row and data rows, one line each, ending with a line break (as the page's files do).
pub fn table(header: &[&str], rows: impl IntoIterator<Item = Vec<String>>) -> String {
    let mut out = header.iter().map(|h| field(h)).collect::<Vec<_>>().join(",");
    for row in rows {
        out.push('\n');
        out += &row.iter().map(|f| field(f)).collect::<Vec<_>>().join(",");
    }
    out.push('\n');
    out
}

#[cfg(test)]
mod tests {
    use super::js_number;

    /// What V8 prints for each (node -p 'String(x)').
    #[test]
    fn numbers_as_javascript_writes_them() {
        let cases: &[(f64, &str)] = &[
            (0.0, "0"),
            (-0.0, "0"),
            (1.0, "1"),
            (-2.5, "-2.5"),
            (0.1, "0.1"),
            (1.0 / 3.0, "0.3333333333333333"),
            (123456789.0, "123456789"),
            (1e21, "1e+21"),
            (1.5e21, "1.5e+21"),
            (123456789012345680000.0, "123456789012345680000"),
            (1e-6, "0.000001"),
            (1.2345e-6, "0.0000012345"),
            (1e-7, "1e-7"),
            (-1.5e-7, "-1.5e-7"),
            (5e-324, "5e-324"),
            (1.7976931348623157e308, "1.7976931348623157e+308"),
            (2.5820000000000003, "2.5820000000000003"),
            (100.0, "100"),
            (f64::NAN, "NaN"),
            (f64::INFINITY, "Infinity"),
            (f64::NEG_INFINITY, "-Infinity"),
        ];
        for &(x, js) in cases {
            assert_eq!(js_number(x), js, "String({x:e})");
        }
    }
}
