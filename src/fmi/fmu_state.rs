//! FMU state: in-memory snapshots (fmi2GetFMUstate / fmi2SetFMUstate) and their serialized
//! form (fmi2SerializeFMUstate / fmi2DeSerializeFMUstate).
//!
//! A snapshot is a clone of everything an instance evolves: the state machine state, time,
//! all variable values and the model. Restoring it continues the simulation bit-identically.
//! The serialized form carries a header (magic, model GUID, library version) and a checksum,
//! so that a state of another model, another version, or a damaged buffer is rejected.

use super::state_machine::FmiState;
use crate::variables::Values;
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
}

pub const STATE_MAGIC: u64 = 0x5054_464d_5553_5431; // "PTFMUST1"
const SERIAL_MAGIC: &[u8; 8] = b"PTFMUser";
const FORMAT_VERSION: u32 = 1;

/// FNV-1a, 64 bit: detects a damaged buffer (not an adversary).
fn checksum(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in bytes {
        h ^= u64::from(*b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

fn identity(guid: &str, version: &str) -> String {
    format!(
        "{guid} {version} powertrain-fmu {}",
        env!("CARGO_PKG_VERSION")
    )
}

/// Serialized layout: magic (8) | format version (u32 LE) | identity length (u32 LE) | identity
/// | payload length (u64 LE) | payload (bincode) | checksum of payload (u64 LE).
pub fn serialize<M: Serialize>(
    snapshot: &Snapshot<M>,
    guid: &str,
    version: &str,
) -> Result<Vec<u8>, String> {
    let payload = bincode::serialize(snapshot).map_err(|e| format!("cannot encode state: {e}"))?;
    let id = identity(guid, version);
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

pub fn deserialize<M: for<'de> Deserialize<'de>>(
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
    let expected = identity(guid, version);
    if id != expected {
        return Err(format!(
            "serialized state belongs to \"{id}\", this FMU is \"{expected}\" (another model or version)"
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
    bincode::deserialize(payload).map_err(|e| format!("cannot decode serialized state: {e}"))
}
