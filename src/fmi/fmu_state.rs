//! Saved FMU states: the heap object behind an `fmi2FMUstate` handle and its serialized form.
//!
//! Serialized layout (little endian), position-independent:
//! `magic[8] = "TRFMUST\0" | format version u32 | FNV-1a-64 of the GUID u64 |
//!  payload length u64 | FNV-1a-64 of the payload u64 | payload`, where the payload is the
//! `InstanceState` as JSON (serde_json with float_roundtrip: every f64 restores bit-exactly, and the
//! text stays readable when a state file has to be inspected).

use super::error::FmuError;
use super::instance::InstanceState;
use super::model_description::fnv1a64;

const MAGIC: [u8; 8] = *b"TRFMUST\0";
const FORMAT_VERSION: u32 = 1;
const HEADER_LEN: usize = 8 + 4 + 8 + 8 + 8;
/// Tag of a live `SavedState` allocation (guards against foreign or freed handles).
const HANDLE_TAG: u64 = 0x5452_5f53_5441_5445;

/// What an `fmi2FMUstate` handle points to.
pub struct SavedState {
    tag: u64,
    pub state: InstanceState,
}

impl SavedState {
    pub fn new(state: InstanceState) -> Self {
        SavedState {
            tag: HANDLE_TAG,
            state,
        }
    }

    pub fn is_valid(&self) -> bool {
        self.tag == HANDLE_TAG
    }

    /// Invalidate before freeing, so a dangling handle used again is likely detected.
    pub fn invalidate(&mut self) {
        self.tag = 0;
    }
}

pub fn serialize(state: &InstanceState, guid: &str) -> Result<Vec<u8>, FmuError> {
    let payload =
        serde_json::to_vec(state).map_err(|e| FmuError::State(format!("cannot serialize: {e}")))?;
    let mut out = Vec::with_capacity(HEADER_LEN + payload.len());
    out.extend_from_slice(&MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&fnv1a64(guid.as_bytes()).to_le_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&fnv1a64(&payload).to_le_bytes());
    out.extend_from_slice(&payload);
    Ok(out)
}

// Header fields; callers check the header length first, and a short slice reads as 0 (which no
// check accepts) rather than panicking inside an FMI call.
fn u32_at(bytes: &[u8], at: usize) -> u32 {
    bytes
        .get(at..at + 4)
        .and_then(|b| b.try_into().ok())
        .map_or(0, u32::from_le_bytes)
}

fn u64_at(bytes: &[u8], at: usize) -> u64 {
    bytes
        .get(at..at + 8)
        .and_then(|b| b.try_into().ok())
        .map_or(0, u64::from_le_bytes)
}

pub fn deserialize(bytes: &[u8], guid: &str) -> Result<InstanceState, FmuError> {
    let bad = |m: String| Err(FmuError::State(m));
    if bytes.len() < HEADER_LEN {
        return bad(format!(
            "serialized state has {} bytes, fewer than the {HEADER_LEN}-byte header",
            bytes.len()
        ));
    }
    if bytes[..8] != MAGIC {
        return bad("serialized state does not start with the TurboRotor magic bytes".into());
    }
    let version = u32_at(bytes, 8);
    if version != FORMAT_VERSION {
        return bad(format!("serialized state has format version {version}; this FMU reads version {FORMAT_VERSION}"));
    }
    if u64_at(bytes, 12) != fnv1a64(guid.as_bytes()) {
        return bad("serialized state was written by an FMU with a different GUID".into());
    }
    let length = u64_at(bytes, 20);
    let available = (bytes.len() - HEADER_LEN) as u64;
    if length != available {
        return bad(format!("serialized state announces {length} payload bytes but {available} were given (truncated or padded)"));
    }
    let payload = &bytes[HEADER_LEN..];
    if u64_at(bytes, 28) != fnv1a64(payload) {
        return bad("serialized state payload checksum mismatch (corrupted)".into());
    }
    serde_json::from_slice(payload)
        .map_err(|e| FmuError::State(format!("serialized state payload is unreadable: {e}")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_is_exact() {
        let mut s = InstanceState::default();
        s.time = 0.1 + 0.2;
        s.shaft_speed = std::f64::consts::PI * 1e3;
        s.parameters.gravity = 9.80665e-3 / 3.0;
        let bytes = serialize(&s, "guid").unwrap();
        assert_eq!(deserialize(&bytes, "guid").unwrap(), s);
    }

    #[test]
    fn rejects_truncated_corrupt_and_foreign_states() {
        let bytes = serialize(&InstanceState::default(), "guid").unwrap();
        assert!(deserialize(&bytes[..bytes.len() - 1], "guid").is_err());
        assert!(deserialize(&bytes[..10], "guid").is_err());
        assert!(deserialize(&[], "guid").is_err());
        let mut corrupt = bytes.clone();
        let last = corrupt.len() - 2;
        corrupt[last] ^= 0x01;
        assert!(deserialize(&corrupt, "guid")
            .unwrap_err()
            .to_string()
            .contains("checksum"));
        assert!(deserialize(&bytes, "other")
            .unwrap_err()
            .to_string()
            .contains("GUID"));
        let mut magic = bytes.clone();
        magic[0] = b'X';
        assert!(deserialize(&magic, "guid").is_err());
    }
}
