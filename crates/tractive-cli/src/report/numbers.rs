//! Numbers written for a person: four significant digits, whole numbers whole, very large or
//! small ones in exponent form; the exact value stays in the cell's tooltip.

use super::page::escape;

/// `value` rounded for reading: whole numbers as they are, otherwise four significant digits
/// (trailing zeros dropped) between 0.001 and a million and exponent form beyond.
pub fn number(value: f64) -> String {
    if value == 0.0 {
        return "0".into();
    }
    if !value.is_finite() || (value == value.trunc() && value.abs() < 1e15) {
        return value.to_string();
    }
    let magnitude = value.abs().log10().floor() as i32;
    if (-3..6).contains(&magnitude) {
        let decimals = (3 - magnitude).max(0) as usize;
        trim_zeros(format!("{value:.decimals$}"))
    } else {
        let text = format!("{value:.3e}");
        match text.split_once('e') {
            Some((mantissa, exponent)) => {
                format!("{}e{exponent}", trim_zeros(mantissa.to_string()))
            }
            None => text,
        }
    }
}

/// `text` without the zeros ending its fraction (and without a point left bare).
fn trim_zeros(text: String) -> String {
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        text
    }
}

/// A table cell of `text` from a file: a number rounded by [`number`], right-aligned, with the
/// exact text as its tooltip; anything else as escaped text.
pub fn cell(text: &str) -> String {
    match text.trim().parse::<f64>() {
        Ok(value) => format!(
            "<td class=\"number\" title=\"{}\">{}</td>",
            escape(text),
            escape(&number(value))
        ),
        Err(_) => format!("<td>{}</td>", escape(text)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn four_significant_digits_and_whole_numbers_whole() {
        let cases = [
            (445.14739153392435, "445.1"),
            (27.348971870167674, "27.35"),
            (2151.288390509087, "2151"),
            (0.0023735274636849106, "0.002374"),
            (0.4999999999999982, "0.5"),
            (-12.345678, "-12.35"),
            (999.96, "1000"),
            (123456.7, "123457"),
            (120.0, "120"),
            (-0.0, "0"),
            (2671.0, "2671"),
            (3.740679143982615e-6, "3.741e-6"),
            (1.5e7 + 0.5, "1.5e7"),
            (f64::NAN, "NaN"),
        ];
        for (value, text) in cases {
            assert_eq!(number(value), text, "{value}");
        }
    }

    #[test]
    fn a_numeric_cell_is_rounded_with_its_exact_text_kept_and_other_text_escaped() {
        assert_eq!(
            cell("115.25087512533132"),
            "<td class=\"number\" title=\"115.25087512533132\">115.3</td>"
        );
        assert_eq!(cell("a<b"), "<td>a&lt;b</td>");
        assert_eq!(cell(""), "<td></td>");
    }
}
