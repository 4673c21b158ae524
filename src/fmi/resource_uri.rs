//! `fmuResourceLocation` -> directory path. The FMI 2.0 standard makes it a `file` URI of the
//! FMU's resources directory, "with absolute path, either including or omitting the authority".
//! Accepted: `file:///abs`, `file:/abs`, `file://localhost/abs`, with or without a trailing slash,
//! percent-encoded (`%20`, `%25`, UTF-8 sequences such as `%C3%BC`).

use std::fmt;
use std::path::PathBuf;

#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UriError {
    pub uri: String,
    pub reason: String,
}

impl fmt::Display for UriError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "fmuResourceLocation '{}' is not a usable file URI: {}",
            self.uri, self.reason
        )
    }
}
impl std::error::Error for UriError {}

/// Parse a `file` URI of a local directory into a path.
pub fn resource_dir_from_uri(uri: &str) -> Result<PathBuf, UriError> {
    let err = |reason: &str| UriError {
        uri: uri.to_string(),
        reason: reason.to_string(),
    };
    let scheme_end = uri
        .find(':')
        .ok_or_else(|| err("no scheme; expected file:///absolute/path"))?;
    if !uri[..scheme_end].eq_ignore_ascii_case("file") {
        return Err(err("only the 'file' scheme is supported"));
    }
    let rest = &uri[scheme_end + 1..];
    let path_part = if let Some(after) = rest.strip_prefix("//") {
        // Authority present: empty or localhost, then the absolute path.
        let slash = after
            .find('/')
            .ok_or_else(|| err("no path after the authority"))?;
        let authority = &after[..slash];
        if !(authority.is_empty() || authority.eq_ignore_ascii_case("localhost")) {
            return Err(err(
                "remote hosts are not supported (authority must be empty or localhost)",
            ));
        }
        &after[slash..]
    } else {
        rest
    };
    if !path_part.starts_with('/') {
        return Err(err("the path must be absolute"));
    }
    // Query and fragment are not part of a file path.
    let path_part = path_part.split(['?', '#']).next().unwrap_or(path_part);
    let bytes = percent_decode(path_part).map_err(|r| err(&r))?;
    let text =
        String::from_utf8(bytes).map_err(|_| err("percent-decoded path is not valid UTF-8"))?;
    if text.contains('\0') {
        return Err(err("decoded path contains a NUL byte"));
    }
    let trimmed = if text.len() > 1 {
        text.trim_end_matches('/')
    } else {
        text.as_str()
    };
    Ok(PathBuf::from(if trimmed.is_empty() {
        "/"
    } else {
        trimmed
    }))
}

fn hex_value(b: u8) -> Option<u8> {
    match b {
        b'0'..=b'9' => Some(b - b'0'),
        b'a'..=b'f' => Some(b - b'a' + 10),
        b'A'..=b'F' => Some(b - b'A' + 10),
        _ => None,
    }
}

fn percent_decode(s: &str) -> Result<Vec<u8>, String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hi = bytes.get(i + 1).copied().and_then(hex_value);
            let lo = bytes.get(i + 2).copied().and_then(hex_value);
            match (hi, lo) {
                (Some(h), Some(l)) => out.push(h * 16 + l),
                _ => return Err(format!("invalid percent escape at byte {i}")),
            }
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ok(uri: &str) -> String {
        resource_dir_from_uri(uri)
            .unwrap()
            .to_string_lossy()
            .into_owned()
    }

    #[test]
    fn accepts_the_three_spellings_and_trailing_slash() {
        assert_eq!(ok("file:///opt/fmu/resources"), "/opt/fmu/resources");
        assert_eq!(ok("file:/opt/fmu/resources"), "/opt/fmu/resources");
        assert_eq!(
            ok("file://localhost/opt/fmu/resources/"),
            "/opt/fmu/resources"
        );
        assert_eq!(ok("FILE:///opt/x/"), "/opt/x");
        assert_eq!(ok("file:///"), "/");
    }

    #[test]
    fn percent_decodes_spaces_percent_and_utf8() {
        assert_eq!(ok("file:///opt/a%20b/r%25s"), "/opt/a b/r%s");
        assert_eq!(ok("file:///opt/M%C3%BCller/%E6%97%A5"), "/opt/Müller/日");
        // Unencoded non-ASCII is tolerated too.
        assert_eq!(ok("file:///opt/Müller"), "/opt/Müller");
    }

    #[test]
    fn rejects_other_schemes_hosts_relative_and_bad_escapes() {
        for bad in [
            "/opt/x",
            "http://host/x",
            "file://server/share",
            "file:relative/x",
            "file:///opt/%zz",
            "file:///opt/%4",
            "file:///opt/%FF%FE",
            "file:///opt/%00x",
        ] {
            let e = resource_dir_from_uri(bad).unwrap_err();
            assert!(e.to_string().contains(bad), "{e}");
        }
    }
}
