//! Minimal XML well-formedness check for the plot tests: balanced and properly nested tags, one
//! root element, quoted attributes without duplicates, and only the five predefined or numeric
//! entity references. Not a full XML parser (no DTDs, no CDATA): the SVG writer emits neither.

fn valid_name(name: &str) -> bool {
    let mut chars = name.chars();
    match chars.next() {
        Some(c) if c.is_ascii_alphabetic() || c == '_' || c == ':' => {}
        _ => return false,
    }
    chars.all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | ':' | '.' | '-'))
}

/// Check character data or an attribute value: no `<`, every `&` starts a valid reference.
fn check_text(text: &str) -> Result<(), String> {
    if text.contains('<') {
        return Err(format!("raw '<' in text {text:?}"));
    }
    let mut rest = text;
    while let Some(pos) = rest.find('&') {
        let after = &rest[pos + 1..];
        let end = after
            .find(';')
            .ok_or_else(|| format!("unterminated entity in {text:?}"))?;
        let entity = &after[..end];
        let ok = matches!(entity, "amp" | "lt" | "gt" | "quot" | "apos")
            || entity
                .strip_prefix("#x")
                .is_some_and(|h| !h.is_empty() && h.chars().all(|c| c.is_ascii_hexdigit()))
            || entity
                .strip_prefix('#')
                .is_some_and(|d| !d.is_empty() && d.chars().all(|c| c.is_ascii_digit()));
        if !ok {
            return Err(format!("bad entity &{entity}; in {text:?}"));
        }
        rest = &after[end + 1..];
    }
    Ok(())
}

/// Parse the attributes of a start tag (the part after the name).
fn check_attributes(mut s: &str) -> Result<(), String> {
    let mut seen: Vec<String> = Vec::new();
    loop {
        s = s.trim_start();
        if s.is_empty() {
            return Ok(());
        }
        let eq = s
            .find('=')
            .ok_or_else(|| format!("attribute without value: {s:?}"))?;
        let name = s[..eq].trim();
        if !valid_name(name) {
            return Err(format!("bad attribute name {name:?}"));
        }
        if seen.iter().any(|n| n == name) {
            return Err(format!("duplicate attribute {name:?}"));
        }
        seen.push(name.to_string());
        let value_part = s[eq + 1..].trim_start();
        let quote = value_part.chars().next().ok_or("missing attribute value")?;
        if quote != '"' && quote != '\'' {
            return Err(format!("unquoted value of {name:?}"));
        }
        let close = value_part[1..]
            .find(quote)
            .ok_or_else(|| format!("unterminated value of {name:?}"))?;
        check_text(&value_part[1..1 + close])?;
        let after = &value_part[close + 2..];
        if !after.is_empty() && !after.starts_with(char::is_whitespace) {
            return Err(format!("no space after attribute {name:?}"));
        }
        s = after;
    }
}

/// Ok(number of elements) if `doc` is well-formed.
pub fn check_well_formed(doc: &str) -> Result<usize, String> {
    let mut stack: Vec<String> = Vec::new();
    let mut elements = 0usize;
    let mut roots = 0usize;
    let mut rest = doc;
    while !rest.is_empty() {
        let Some(lt) = rest.find('<') else {
            if !stack.is_empty() {
                return Err(format!("unclosed elements {stack:?}"));
            }
            if !rest.trim().is_empty() {
                return Err("text after the root element".into());
            }
            break;
        };
        let text = &rest[..lt];
        if stack.is_empty() && !text.trim().is_empty() {
            return Err(format!("text outside the root element: {text:?}"));
        }
        check_text(text)?;
        rest = &rest[lt..];
        if let Some(body) = rest.strip_prefix("<!--") {
            let end = body.find("-->").ok_or("unterminated comment")?;
            rest = &body[end + 3..];
            continue;
        }
        if let Some(body) = rest.strip_prefix("<?") {
            let end = body
                .find("?>")
                .ok_or("unterminated processing instruction")?;
            rest = &body[end + 2..];
            continue;
        }
        // Find the tag end outside quoted attribute values.
        let mut quote: Option<char> = None;
        let mut end = None;
        for (i, c) in rest.char_indices().skip(1) {
            match (quote, c) {
                (None, '"') | (None, '\'') => quote = Some(c),
                (Some(q), c) if c == q => quote = None,
                (None, '>') => {
                    end = Some(i);
                    break;
                }
                (None, '<') => return Err("'<' inside a tag".into()),
                _ => {}
            }
        }
        let end = end.ok_or("unterminated tag")?;
        let tag = &rest[1..end];
        rest = &rest[end + 1..];
        if let Some(name) = tag.strip_prefix('/') {
            let name = name.trim_end();
            match stack.pop() {
                Some(open) if open == name => {}
                other => return Err(format!("end tag </{name}> does not match {other:?}")),
            }
            continue;
        }
        let self_closing = tag.ends_with('/');
        let inner = if self_closing {
            &tag[..tag.len() - 1]
        } else {
            tag
        };
        let name_end = inner.find(char::is_whitespace).unwrap_or(inner.len());
        let name = &inner[..name_end];
        if !valid_name(name) {
            return Err(format!("bad element name {name:?}"));
        }
        check_attributes(&inner[name_end..])?;
        if stack.is_empty() {
            roots += 1;
            if roots > 1 {
                return Err("more than one root element".into());
            }
        }
        elements += 1;
        if !self_closing {
            stack.push(name.to_string());
        }
    }
    if !stack.is_empty() {
        return Err(format!("unclosed elements {stack:?}"));
    }
    if roots != 1 {
        return Err("no root element".into());
    }
    Ok(elements)
}

#[test]
fn checker_accepts_good_and_rejects_bad_documents() {
    assert_eq!(
        check_well_formed(
            r#"<?xml version="1.0"?><a x="1"><b/>t &amp; u<!-- c --><c y='&lt;'>v</c></a>"#
        ),
        Ok(3)
    );
    for bad in [
        "<a><b></a></b>",
        "<a>",
        "<a></a><b/>",
        "<a>x < y</a>",
        "<a>R&D</a>",
        r#"<a x="1" x="2"/>"#,
        "<a x=1/>",
        r#"<a x="<"/>"#,
        "text<a/>",
        "<1a/>",
    ] {
        assert!(check_well_formed(bad).is_err(), "accepted {bad:?}");
    }
}
