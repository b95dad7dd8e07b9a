//! A small, explicit binary format for serialized FMU states: little-endian, floats by their
//! bit patterns, so a deserialized state continues bit-identically.

use crate::error::StateError;

#[derive(Default)]
pub struct StateWriter {
    pub bytes: Vec<u8>,
}

impl StateWriter {
    pub fn u64(&mut self, x: u64) {
        self.bytes.extend_from_slice(&x.to_le_bytes());
    }
    pub fn f64(&mut self, x: f64) {
        self.u64(x.to_bits());
    }
    pub fn i32(&mut self, x: i32) {
        self.bytes.extend_from_slice(&x.to_le_bytes());
    }
    pub fn bool(&mut self, x: bool) {
        self.bytes.push(u8::from(x));
    }
    pub fn bytes(&mut self, b: &[u8]) {
        self.u64(b.len() as u64);
        self.bytes.extend_from_slice(b);
    }
    pub fn f64s(&mut self, xs: &[f64]) {
        self.u64(xs.len() as u64);
        xs.iter().for_each(|&x| self.f64(x));
    }
}

pub struct StateReader<'a> {
    data: &'a [u8],
    offset: usize,
}

impl<'a> StateReader<'a> {
    pub fn new(data: &'a [u8]) -> Self {
        StateReader { data, offset: 0 }
    }

    fn take(&mut self, n: usize) -> Result<&'a [u8], StateError> {
        let end = self.offset.checked_add(n).filter(|&e| e <= self.data.len());
        let Some(end) = end else {
            return Err(StateError::Truncated {
                offset: self.offset,
                needed: n - (self.data.len() - self.offset.min(self.data.len())),
            });
        };
        let s = &self.data[self.offset..end];
        self.offset = end;
        Ok(s)
    }

    pub fn u64(&mut self) -> Result<u64, StateError> {
        let b = self.take(8)?;
        Ok(u64::from_le_bytes(b.try_into().expect("8 bytes")))
    }
    pub fn f64(&mut self) -> Result<f64, StateError> {
        Ok(f64::from_bits(self.u64()?))
    }
    pub fn i32(&mut self) -> Result<i32, StateError> {
        let b = self.take(4)?;
        Ok(i32::from_le_bytes(b.try_into().expect("4 bytes")))
    }
    pub fn bool(&mut self) -> Result<bool, StateError> {
        match self.take(1)?[0] {
            0 => Ok(false),
            1 => Ok(true),
            x => Err(StateError::Malformed(format!(
                "boolean byte {x} at offset {}",
                self.offset - 1
            ))),
        }
    }
    pub fn bytes(&mut self) -> Result<&'a [u8], StateError> {
        let n = self.len_prefix(1)?;
        self.take(n)
    }
    /// Reads `n` floats into `out`, which must already have length `n`.
    pub fn f64s_into(&mut self, out: &mut [f64]) -> Result<(), StateError> {
        let n = self.len_prefix(8)?;
        if n != out.len() {
            return Err(StateError::Malformed(format!(
                "expected {} reals, found {n}",
                out.len()
            )));
        }
        out.iter_mut().try_for_each(|x| {
            *x = self.f64()?;
            Ok(())
        })
    }
    fn len_prefix(&mut self, elem: usize) -> Result<usize, StateError> {
        let n = self.u64()?;
        let n = usize::try_from(n).map_err(|_| StateError::Malformed(format!("length {n}")))?;
        if n.saturating_mul(elem) > self.data.len() - self.offset {
            return Err(StateError::Truncated {
                offset: self.offset,
                needed: n.saturating_mul(elem) - (self.data.len() - self.offset),
            });
        }
        Ok(n)
    }
    pub fn finish(&self) -> Result<(), StateError> {
        if self.offset == self.data.len() {
            Ok(())
        } else {
            Err(StateError::Malformed(format!(
                "{} trailing bytes",
                self.data.len() - self.offset
            )))
        }
    }
}
