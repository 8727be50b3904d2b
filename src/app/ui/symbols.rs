//! The planner's messages and the presets' descriptions name symbols in ASCII (`lambda_pi`,
//! `phi = pi`), which suits a terminal and a shell script; the window shows them with the
//! symbols its views draw (λπ, φ = π), so that the panel and the views read alike.

/// `text` with the ASCII names of symbols as the symbols: the words `lambda_0` and
/// `lambda_pi` become λ₀ and λπ, `phi` and `pi` become φ and π, and an ASCII arrow `->`
/// becomes →. Only whole words change: `pipeline` or `graphics` stay as they are.
pub fn with_symbols(text: &str) -> String {
    let mut out = String::with_capacity(text.len() + 8);
    let mut rest = text;
    while let Some(c) = rest.chars().next() {
        if is_word_char(c) {
            let end = rest.find(|c: char| !is_word_char(c)).unwrap_or(rest.len());
            let word = &rest[..end];
            out.push_str(match word {
                "lambda_0" => "λ₀",
                "lambda_pi" => "λπ",
                "phi" => "φ",
                "pi" => "π",
                _ => word,
            });
            rest = &rest[end..];
        } else if let Some(after) = rest.strip_prefix("->") {
            out.push('→');
            rest = after;
        } else {
            out.push(c);
            rest = &rest[c.len_utf8()..];
        }
    }
    out
}

/// Letters, digits and `_`: what `lambda_pi` is made of.
fn is_word_char(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

#[cfg(test)]
mod tests {
    use super::with_symbols;

    #[test]
    fn names_of_symbols_become_the_symbols() {
        assert_eq!(
            with_symbols("a closed path around lambda_pi; the modes near phi = pi swap"),
            "a closed path around λπ; the modes near φ = π swap"
        );
        assert_eq!(
            with_symbols("(lambda_0 margin = 0.1, lambda_pi margin = -0.2)"),
            "(λ₀ margin = 0.1, λπ margin = -0.2)"
        );
        assert_eq!(with_symbols("Planned AM1 -> AM4"), "Planned AM1 → AM4");
    }

    #[test]
    fn words_that_only_contain_the_names_are_left_alone() {
        for text in [
            "pipeline",
            "graphics",
            "lambda_pi_margin",
            "phis",
            "api",
            "x -1",
            "",
        ] {
            assert_eq!(with_symbols(text), text);
        }
        // Non-ASCII text around the names survives.
        assert_eq!(with_symbols("λ — pi…"), "λ — π…");
    }
}
