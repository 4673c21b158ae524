//! Every `$ turborotor ...` example of the README and the CLI guide is what the program prints:
//! each command is run, and each line the document shows must appear in its output, in order
//! (a document may leave lines out, never change them). Numbers agree to one unit in their last
//! printed digit (or 1e-9 relative for full-precision JSON), words exactly; the wall-time line and
//! the Newton residual (rounding) are not compared.

#[path = "support/cli.rs"]
mod cli_support;

use cli_support::turborotor;

const DOCUMENTS: [&str; 2] = ["README.md", "docs/cli.md"];

/// A token of a line: a number with the unit of its last printed digit, or other text.
#[derive(Debug)]
enum Token {
    Number(f64, f64),
    Text(String),
}

/// The unit of the last printed digit of a number as printed ("7.450" -> 1e-3, "6.6e-13" ->
/// 1e-14, "16652" -> 1).
fn last_digit_unit(text: &str) -> f64 {
    let (mantissa, exponent) = match text.find(['e', 'E']) {
        Some(i) => (&text[..i], text[i + 1..].parse::<i32>().unwrap_or(0)),
        None => (text, 0),
    };
    let decimals = mantissa.split_once('.').map_or(0, |(_, d)| d.len()) as i32;
    10f64.powi(exponent - decimals)
}

fn tokens(line: &str) -> Vec<Token> {
    let mut out = vec![];
    let mut rest = line;
    while !rest.is_empty() {
        let start = rest
            .char_indices()
            .find(|&(i, c)| {
                c.is_ascii_digit()
                    || (c == '-' && rest[i + 1..].starts_with(|d: char| d.is_ascii_digit()))
            })
            .map_or(rest.len(), |(i, _)| i);
        if start > 0 {
            out.push(Token::Text(rest[..start].to_string()));
            rest = &rest[start..];
            continue;
        }
        // The longest prefix that parses as a number.
        let end = (1..=rest.len())
            .rev()
            .filter(|&e| rest.is_char_boundary(e))
            .find(|&e| rest[..e].parse::<f64>().is_ok() && !rest[..e].ends_with(['e', 'E', '.']))
            .unwrap_or(1);
        let text = &rest[..end];
        match text.parse::<f64>() {
            Ok(v) => out.push(Token::Number(v, last_digit_unit(text))),
            Err(_) => out.push(Token::Text(text.to_string())),
        }
        rest = &rest[end..];
    }
    out
}

/// The residual of a Newton solve depends on rounding: not compared.
fn without_residual(line: &str) -> String {
    match line.find("scaled residual ") {
        Some(i) => {
            let tail = &line[i + "scaled residual ".len()..];
            let end = tail.find(')').unwrap_or(tail.len());
            format!("{}scaled residual *{}", &line[..i], &tail[end..])
        }
        None => line.to_string(),
    }
}

/// Whether the output line `out` is the document's line `doc`.
fn same_line(doc: &str, out: &str) -> bool {
    let (doc, out) = (without_residual(doc), without_residual(out));
    if doc == out {
        return true;
    }
    let (a, b) = (tokens(&doc), tokens(&out));
    a.len() == b.len()
        && a.iter().zip(&b).all(|pair| match pair {
            (Token::Text(x), Token::Text(y)) => {
                x.trim_end() == y.trim_end() || x.trim() == y.trim()
            }
            (Token::Number(x, unit), Token::Number(y, _)) => {
                (x - y).abs() <= unit * (1.0 + 1e-9) || (x - y).abs() <= 1e-9 * x.abs()
            }
            _ => false,
        })
}

/// Lines a document may show that are not output: abridgement marks and the wall-time line.
fn is_compared(line: &str) -> bool {
    let t = line.trim();
    !(t.is_empty()
        || t.starts_with("\"...")
        || t.starts_with("...")
        || t.starts_with("Computed in"))
}

/// One `$ turborotor` command of a document and the lines shown under it.
struct Example {
    place: String,
    args: Vec<String>,
    shown: Vec<String>,
    /// The exit code shown by a following `$ echo $?`.
    exit_code: Option<i32>,
}

fn examples(path: &str) -> Vec<Example> {
    let text = std::fs::read_to_string(format!("{}/{path}", env!("CARGO_MANIFEST_DIR"))).unwrap();
    let mut out: Vec<Example> = vec![];
    // The example the lines belong to: set by a command, cleared at every fence.
    let mut current: Option<usize> = None;
    let mut in_block = false;
    let mut echo = false;
    for (i, line) in text.lines().enumerate() {
        if line.starts_with("```") {
            in_block = !in_block;
            current = None;
            continue;
        }
        if !in_block {
            continue;
        }
        if let Some(command) = line.strip_prefix("$ turborotor ") {
            let mut args: Vec<String> = command.split_whitespace().map(String::from).collect();
            // A plot changes no printed line; keep the test from writing files.
            if let Some(k) = args.iter().position(|a| a == "--plot") {
                args.drain(k..k + 2);
            }
            out.push(Example {
                place: format!("{path}:{}", i + 1),
                args,
                shown: vec![],
                exit_code: None,
            });
            current = Some(out.len() - 1);
            echo = false;
        } else if line == "$ echo $?" {
            echo = true;
        } else if let Some(k) = current {
            if echo {
                out[k].exit_code = Some(line.trim().parse().expect("an exit code"));
                echo = false;
            } else {
                out[k].shown.push(line.to_string());
            }
        }
    }
    out
}

#[test]
fn every_cli_example_in_the_documents_is_what_the_cli_prints() {
    let mut failures = vec![];
    let mut count = 0;
    for path in DOCUMENTS {
        for ex in examples(path) {
            count += 1;
            let args: Vec<&str> = ex.args.iter().map(String::as_str).collect();
            let (code, stdout, stderr) = turborotor(&args);
            if let Some(expected) = ex.exit_code {
                if code != expected {
                    failures.push(format!(
                        "{}: exit code {code}, the document shows {expected}",
                        ex.place
                    ));
                }
            }
            let output: Vec<&str> = stdout.lines().chain(stderr.lines()).collect();
            let mut next = 0;
            for line in ex.shown.iter().filter(|l| is_compared(l)) {
                match output[next..].iter().position(|o| same_line(line, o)) {
                    Some(k) => next += k + 1,
                    None => {
                        failures.push(format!("{}: the output has no line\n    {line}", ex.place));
                        break;
                    }
                }
            }
        }
    }
    assert!(count >= 15, "only {count} examples found");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn the_comparison_sees_a_changed_figure() {
    assert!(same_line(
        "   1       1751      29.2  16.8447",
        "   1       1751      29.2  16.8447"
    ));
    assert!(same_line("pp 7.450 mil", "pp 7.449 mil"));
    assert!(!same_line("pp 7.450 mil", "pp 7.452 mil"));
    assert!(!same_line("16652 cpm, forward", "16654 cpm, forward"));
    assert!(!same_line("16652 cpm, forward", "16652 cpm, backward"));
    assert!(same_line("residual 7.4e-13)", "residual 7.4e-13)"));
    assert!(same_line(
        "(scaled residual 7.4e-13)",
        "(scaled residual 6.6e-13)"
    ));
    assert!(same_line(
        "\"k\": 4378170.881161909,",
        "\"k\": 4378170.881161911,"
    ));
    assert!(!same_line(
        "\"k\": 4378170.881161909,",
        "\"k\": 4378171.881161909,"
    ));
    assert!(same_line("  -1.0332  x", "  -1.0332  x"));
    assert!(!same_line("-1.0332", "1.0332"));
}
