//! FMU state: in-memory snapshots (fmi2GetFMUstate / fmi3GetFMUState and the setters) and
//! their serialized form (fmi2SerializeFMUstate / fmi3SerializeFMUState and back).
//!
//! A snapshot is a clone of everything an instance evolves: the state machine state, time,
//! all variable values and the model. Restoring it continues the simulation bit-identically.
//! The serialized form carries a header (magic, format version, model GUID (FMI 2.0) or instantiation token (FMI 3.0), library version, a
//! fingerprint of the state's struct layout) and a checksum, so that a state of another model,
//! another build, or a damaged buffer is rejected. Serialized bytes are untrusted: decoding
//! reads at most the payload's length (no allocation is sized from a count in the bytes), and
//! the instance then validates the content against a model built from the state's parameters
//! (`Instance::validate_snapshot`).

use super::state_machine::FmiState;
use crate::state_audit::audit;
use crate::variables::Values;
use bincode::Options;
use serde::{Deserialize, Serialize};

#[derive(Clone, Serialize, Deserialize)]
pub struct Snapshot<M> {
    pub state: FmiState,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub last_successful_time: f64,
    pub values: Values,
    pub model: Option<M>,
}

/// What an `fmi2FMUstate` pointer points to. `header` comes first (repr(C)) so that a pointer
/// can be checked before it is taken for a snapshot of a particular model.
#[repr(C)]
pub struct StateBox<M> {
    pub header: StateHeader,
    pub snapshot: Snapshot<M>,
}

#[repr(C)]
#[derive(Clone, Copy, PartialEq, Eq)]
pub struct StateHeader {
    pub magic: u64,
    /// Address of the model's static `ModelInfo` in this copy of the library: unique per model
    /// and per loaded library, so a state from another model or another loaded copy is refused.
    pub model_tag: usize,
    /// The C API (1: FMI 2.0, 2: FMI 3.0) of the instance that made it.
    pub interface: u64,
}

pub const STATE_MAGIC: u64 = 0x5054_464d_5553_5431; // "PTFMUST1"
const SERIAL_MAGIC: &[u8; 8] = b"PTFMUser";
/// Version 2: layout fingerprint in the identity, content validated on reading.
const FORMAT_VERSION: u32 = 2;

/// FNV-1a, 64 bit: detects a damaged buffer (not an adversary).
fn checksum(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in bytes {
        h ^= u64::from(*b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

fn identity(guid: &str, version: &str, layout: u64) -> String {
    format!(
        "{guid} {version} powertrain-fmu {} layout {layout:016x}",
        env!("CARGO_PKG_VERSION")
    )
}

/// Fingerprint of the struct layout of a snapshot (see `state_audit`): the same for every
/// state of one build, different when a struct of the state gains, loses or renames a field.
fn layout<M: Serialize>(snapshot: &Snapshot<M>) -> u64 {
    let outer = audit(snapshot).layout;
    let model = snapshot.model.as_ref().map_or(0, |m| audit(m).layout);
    outer ^ model.rotate_left(1)
}

/// The bincode settings of the payload: fixed-size integers; on reading, no more bytes than
/// the payload has and none left over.
fn codec(limit: u64) -> impl Options {
    bincode::options()
        .with_fixint_encoding()
        .with_little_endian()
        .with_limit(limit)
        .reject_trailing_bytes()
}

/// Serialized layout: magic (8) | format version (u32 LE) | identity length (u32 LE) | identity
/// | payload length (u64 LE) | payload (bincode) | checksum of payload (u64 LE). The identity
/// is text: "<GUID> <model version> powertrain-fmu <library version> layout <fingerprint>".
pub fn serialize<M: Serialize>(
    snapshot: &Snapshot<M>,
    guid: &str,
    version: &str,
) -> Result<Vec<u8>, String> {
    let payload = codec(u64::MAX)
        .serialize(snapshot)
        .map_err(|e| format!("cannot encode state: {e}"))?;
    let id = identity(guid, version, layout(snapshot));
    let mut out = Vec::with_capacity(payload.len() + id.len() + 40);
    out.extend_from_slice(SERIAL_MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&(id.len() as u32).to_le_bytes());
    out.extend_from_slice(id.as_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&payload);
    out.extend_from_slice(&checksum(&payload).to_le_bytes());
    Ok(out)
}

struct Cursor<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Cursor<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self
            .at
            .checked_add(n)
            .filter(|&e| e <= self.bytes.len())
            .ok_or_else(|| format!("serialized state is truncated ({} bytes)", self.bytes.len()))?;
        let s = &self.bytes[self.at..end];
        self.at = end;
        Ok(s)
    }
    fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.take(4)?.try_into().unwrap()))
    }
    fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.take(8)?.try_into().unwrap()))
    }
}

pub fn deserialize<M: for<'de> Deserialize<'de> + Serialize>(
    bytes: &[u8],
    guid: &str,
    version: &str,
) -> Result<Snapshot<M>, String> {
    let mut c = Cursor { bytes, at: 0 };
    if c.take(8)? != SERIAL_MAGIC {
        return Err("not a serialized state of a powertrain-fmu model".into());
    }
    let format = c.u32()?;
    if format != FORMAT_VERSION {
        return Err(format!(
            "serialized state has format {format}, this FMU reads format {FORMAT_VERSION}"
        ));
    }
    let id_len = c.u32()? as usize;
    let id = String::from_utf8_lossy(c.take(id_len)?).into_owned();
    // The layout fingerprint is checked after decoding (it needs the decoded model); the rest
    // of the identity now, so that another model's state gets the plain message.
    let expected = identity(guid, version, 0);
    let prefix = |s: &str| {
        s.rsplit_once(' ')
            .map(|(p, _)| p.to_string())
            .unwrap_or_default()
    };
    if prefix(&id) != prefix(&expected) {
        return Err(format!(
            "serialized state belongs to \"{}\", this FMU is \"{}\" (another model or version)",
            prefix(&id).chars().take(200).collect::<String>(),
            prefix(&expected)
        ));
    }
    let len = c.u64()? as usize;
    let payload = c.take(len)?;
    let sum = c.u64()?;
    if sum != checksum(payload) {
        return Err("serialized state is damaged (checksum mismatch)".into());
    }
    if c.at != bytes.len() {
        return Err(format!(
            "serialized state has {} unexpected trailing bytes",
            bytes.len() - c.at
        ));
    }
    let snapshot: Snapshot<M> = codec(payload.len() as u64)
        .deserialize(payload)
        .map_err(|e| format!("cannot decode serialized state: {e}"))?;
    let found = identity(guid, version, layout(&snapshot));
    if id != found {
        return Err(format!(
            "serialized state was written by a build of the library with another state layout (\"{}\", this build reads \"{found}\")",
            id.chars().take(200).collect::<String>()
        ));
    }
    Ok(snapshot)
}
