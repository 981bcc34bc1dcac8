//! The byte format of a serialized FMU state: a checked envelope around a payload that
//! the layer and the model write field by field.
//!
//! Envelope: magic `b"AntiSway"`, format version (u32), the model's GUID (u32 length +
//! UTF-8), payload length (u64), payload, FNV-1a-64 checksum of everything before it.
//! All integers little-endian.

use super::hash::fnv1a_64;
use std::fmt;

const MAGIC: &[u8; 8] = b"AntiSway";
const FORMAT_VERSION: u32 = 1;

/// Why bytes could not be read as a state of this model.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum SnapshotError {
    /// Fewer bytes than the format needs.
    Truncated {
        /// Bytes needed at least.
        needed: usize,
        /// Bytes available.
        available: usize,
    },
    /// The bytes do not start with this format's magic number.
    NotAState,
    /// A format version this FMU does not read.
    Version(u32),
    /// A state of another model or another version of this one.
    WrongModel {
        /// The GUID found in the bytes.
        found: String,
    },
    /// The size given by the master differs from the size recorded in the state.
    Size {
        /// Size recorded in the state.
        recorded: usize,
        /// Size passed by the master.
        given: usize,
    },
    /// The checksum does not match: the bytes were changed.
    Checksum,
    /// A field holds a value this model cannot hold.
    Invalid(String),
}

impl fmt::Display for SnapshotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SnapshotError::Truncated { needed, available } => write!(
                f,
                "the serialized state is truncated: {needed} bytes needed, {available} given"
            ),
            SnapshotError::NotAState => {
                f.write_str("the bytes are not a serialized FMU state of this FMU")
            }
            SnapshotError::Version(v) => write!(
                f,
                "serialized state format version {v} is not supported (expected {FORMAT_VERSION})"
            ),
            SnapshotError::WrongModel { found } => write!(
                f,
                "the serialized state belongs to another model (GUID {found})"
            ),
            SnapshotError::Size { recorded, given } => write!(
                f,
                "the serialized state has {recorded} bytes but size = {given} was given"
            ),
            SnapshotError::Checksum => {
                f.write_str("the serialized state is corrupted (checksum mismatch)")
            }
            SnapshotError::Invalid(what) => write!(f, "the serialized state is invalid: {what}"),
        }
    }
}

impl std::error::Error for SnapshotError {}

/// Appends fields to a payload.
#[derive(Debug, Default)]
pub struct StateWriter {
    bytes: Vec<u8>,
}

impl StateWriter {
    /// An empty payload.
    pub fn new() -> Self {
        Self::default()
    }

    /// Append a byte.
    pub fn u8(&mut self, v: u8) {
        self.bytes.push(v);
    }

    /// Append a u64.
    pub fn u64(&mut self, v: u64) {
        self.bytes.extend_from_slice(&v.to_le_bytes());
    }

    /// Append an i32.
    pub fn i32(&mut self, v: i32) {
        self.bytes.extend_from_slice(&v.to_le_bytes());
    }

    /// Append an f64 (bit-exact).
    pub fn f64(&mut self, v: f64) {
        self.u64(v.to_bits());
    }

    /// Append a length-prefixed slice of f64.
    pub fn f64s(&mut self, values: &[f64]) {
        self.u64(values.len() as u64);
        values.iter().for_each(|&v| self.f64(v));
    }

    /// The payload written so far.
    pub fn into_bytes(self) -> Vec<u8> {
        self.bytes
    }
}

/// Reads fields from a payload, refusing to read past its end.
#[derive(Debug)]
pub struct StateReader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> StateReader<'a> {
    /// Read from `bytes`.
    pub fn new(bytes: &'a [u8]) -> Self {
        Self { bytes, pos: 0 }
    }

    fn take(&mut self, n: usize) -> Result<&'a [u8], SnapshotError> {
        let available = self.bytes.len() - self.pos;
        if n > available {
            return Err(SnapshotError::Truncated {
                needed: self.pos + n,
                available: self.bytes.len(),
            });
        }
        let out = &self.bytes[self.pos..self.pos + n];
        self.pos += n;
        Ok(out)
    }

    fn array<const N: usize>(&mut self) -> Result<[u8; N], SnapshotError> {
        let mut out = [0; N];
        out.copy_from_slice(self.take(N)?);
        Ok(out)
    }

    /// Read a byte.
    pub fn u8(&mut self) -> Result<u8, SnapshotError> {
        Ok(self.take(1)?[0])
    }

    /// Read a u64.
    pub fn u64(&mut self) -> Result<u64, SnapshotError> {
        self.array().map(u64::from_le_bytes)
    }

    /// Read an i32.
    pub fn i32(&mut self) -> Result<i32, SnapshotError> {
        self.array().map(i32::from_le_bytes)
    }

    /// Read an f64.
    pub fn f64(&mut self) -> Result<f64, SnapshotError> {
        self.u64().map(f64::from_bits)
    }

    /// Read a length-prefixed slice of f64, refusing lengths beyond the payload.
    pub fn f64s(&mut self) -> Result<Vec<f64>, SnapshotError> {
        let n = self.length(8)?;
        (0..n).map(|_| self.f64()).collect()
    }

    /// Read a count of items of `item_size` bytes each, refusing counts that the rest of
    /// the payload cannot hold.
    pub fn length(&mut self, item_size: usize) -> Result<usize, SnapshotError> {
        let n = self.u64()?;
        let remaining = (self.bytes.len() - self.pos) as u64;
        if n.saturating_mul(item_size as u64) > remaining {
            return Err(SnapshotError::Invalid(format!(
                "a count of {n} items exceeds the {remaining} bytes left"
            )));
        }
        Ok(n as usize)
    }

    /// Fail unless every byte was read.
    pub fn finish(self) -> Result<(), SnapshotError> {
        let left = self.bytes.len() - self.pos;
        if left == 0 {
            Ok(())
        } else {
            Err(SnapshotError::Invalid(format!("{left} bytes left over")))
        }
    }
}

/// Wrap `payload` in the envelope for the model with `guid`.
pub fn seal(guid: &str, payload: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(payload.len() + guid.len() + 40);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&(guid.len() as u32).to_le_bytes());
    out.extend_from_slice(guid.as_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(payload);
    let checksum = fnv1a_64(&out);
    out.extend_from_slice(&checksum.to_le_bytes());
    out
}

/// Check the envelope of `bytes` (size, magic, version, GUID, checksum) and return the
/// payload.
pub fn open<'a>(bytes: &'a [u8], guid: &str) -> Result<&'a [u8], SnapshotError> {
    let mut r = StateReader::new(bytes);
    if r.take(MAGIC.len()).map_err(|_| SnapshotError::NotAState)? != MAGIC {
        return Err(SnapshotError::NotAState);
    }
    let version = u32::from_le_bytes(r.array()?);
    if version != FORMAT_VERSION {
        return Err(SnapshotError::Version(version));
    }
    let guid_len = u32::from_le_bytes(r.array()?) as usize;
    let found = r.take(guid_len)?;
    if found != guid.as_bytes() {
        return Err(SnapshotError::WrongModel {
            found: String::from_utf8_lossy(found).into_owned(),
        });
    }
    let payload_len = r.u64()?;
    let recorded = (r.pos as u64).saturating_add(payload_len).saturating_add(8);
    if recorded != bytes.len() as u64 {
        return Err(SnapshotError::Size {
            recorded: usize::try_from(recorded).unwrap_or(usize::MAX),
            given: bytes.len(),
        });
    }
    let payload = r.take(payload_len as usize)?;
    let body_len = bytes.len() - 8;
    let checksum = u64::from_le_bytes(r.array()?);
    if checksum != fnv1a_64(&bytes[..body_len]) {
        return Err(SnapshotError::Checksum);
    }
    Ok(payload)
}

#[cfg(test)]
mod tests {
    use super::*;

    const GUID: &str = "{test}";

    fn sample() -> Vec<u8> {
        let mut w = StateWriter::new();
        w.f64(1.5);
        w.f64s(&[2.0, -3.0]);
        w.i32(-7);
        seal(GUID, &w.into_bytes())
    }

    #[test]
    fn round_trip_reads_back_every_field() {
        let bytes = sample();
        let mut r = StateReader::new(open(&bytes, GUID).unwrap());
        assert_eq!(r.f64().unwrap(), 1.5);
        assert_eq!(r.f64s().unwrap(), vec![2.0, -3.0]);
        assert_eq!(r.i32().unwrap(), -7);
        r.finish().unwrap();
    }

    #[test]
    fn every_truncation_is_refused() {
        let bytes = sample();
        for n in 0..bytes.len() {
            assert!(
                open(&bytes[..n], GUID).is_err(),
                "prefix of {n} bytes accepted"
            );
        }
    }

    #[test]
    fn every_single_bit_flip_is_refused() {
        let bytes = sample();
        for k in 0..bytes.len() * 8 {
            let mut b = bytes.clone();
            b[k / 8] ^= 1 << (k % 8);
            assert!(open(&b, GUID).is_err(), "bit {k} flipped and accepted");
        }
    }

    #[test]
    fn another_models_state_is_refused() {
        let bytes = sample();
        assert_eq!(
            open(&bytes, "{other}"),
            Err(SnapshotError::WrongModel {
                found: GUID.to_string()
            })
        );
    }

    #[test]
    fn huge_counts_are_refused_without_allocating() {
        let mut w = StateWriter::new();
        w.u64(u64::MAX);
        let payload = w.into_bytes();
        assert!(StateReader::new(&payload).f64s().is_err());
    }
}
