//! TFRecord framing: each record is `u64 LE length`, `u32 masked CRC32C(length bytes)`, the
//! payload, `u32 masked CRC32C(payload)`. Records are yielded one at a time so a large file never
//! has to be held in memory, and a bad payload does not hide the records after it.

use std::io::{self, Read};

use anyhow::{anyhow, Result};

/// TensorFlow masks stored CRCs so that a CRC of data that itself contains CRCs stays useful.
pub fn masked_crc(bytes: &[u8]) -> u32 {
    let crc = crc32c::crc32c(bytes);
    crc.rotate_right(15).wrapping_add(0xa282_ead8)
}

/// Appends one framed record to `out` (used to write test fixtures and exports).
pub fn write_record(out: &mut Vec<u8>, payload: &[u8]) {
    let len = (payload.len() as u64).to_le_bytes();
    out.extend_from_slice(&len);
    out.extend_from_slice(&masked_crc(&len).to_le_bytes());
    out.extend_from_slice(payload);
    out.extend_from_slice(&masked_crc(payload).to_le_bytes());
}

/// Streams the payloads of a TFRecord file. Errors name the record (0-based index).
///
/// After a truncation, a bad length CRC or an I/O error the iterator ends, since the framing of
/// what follows is unknown; after a payload CRC mismatch the next record is still read.
pub struct Records<R: Read> {
    reader: R,
    index: usize,
    done: bool,
}

impl<R: Read> Records<R> {
    pub fn new(reader: R) -> Self {
        Self {
            reader,
            index: 0,
            done: false,
        }
    }

    fn next_record(&mut self) -> Result<Option<Vec<u8>>> {
        let k = self.index;
        let mut header = [0u8; 12];
        let got = read_full(&mut self.reader, &mut header)
            .map_err(|e| anyhow!("record {k}: read error: {e}"))?;
        if got == 0 {
            return Ok(None);
        }
        if got < header.len() {
            return Err(truncated(k, header.len() as u128, got as u128));
        }
        let len_bytes: [u8; 8] = header[..8].try_into().unwrap();
        let stored = u32::from_le_bytes(header[8..12].try_into().unwrap());
        let computed = masked_crc(&len_bytes);
        if stored != computed {
            return Err(anyhow!(
                "record {k}: CRC mismatch in the length (stored 0x{stored:08x}, computed 0x{computed:08x}); \
                 the file is corrupt or not a TFRecord file"
            ));
        }
        let len = u64::from_le_bytes(len_bytes);
        // u128: a corrupt length near 2^64 must not wrap in this sum.
        let expected = 12 + len as u128 + 4;
        // `take` + `read_to_end` grows the buffer as bytes arrive, so a huge length in a short
        // file fails as a truncation instead of a huge allocation.
        let mut payload = Vec::new();
        let got = (&mut self.reader)
            .take(len)
            .read_to_end(&mut payload)
            .map_err(|e| anyhow!("record {k}: read error: {e}"))? as u64;
        if got < len {
            return Err(truncated(k, expected, 12 + got as u128));
        }
        let mut footer = [0u8; 4];
        let got = read_full(&mut self.reader, &mut footer)
            .map_err(|e| anyhow!("record {k}: read error: {e}"))?;
        if got < footer.len() {
            return Err(truncated(k, expected, 12 + len as u128 + got as u128));
        }
        let stored = u32::from_le_bytes(footer);
        let computed = masked_crc(&payload);
        if stored != computed {
            // Framing is intact, so the caller may go on to the next record.
            self.index += 1;
            return Err(anyhow!(
                "record {k}: CRC mismatch in the payload (stored 0x{stored:08x}, computed 0x{computed:08x})"
            ));
        }
        self.index += 1;
        Ok(Some(payload))
    }
}

impl<R: Read> Iterator for Records<R> {
    type Item = Result<Vec<u8>>;

    fn next(&mut self) -> Option<Self::Item> {
        if self.done {
            return None;
        }
        let start = self.index;
        match self.next_record() {
            Ok(Some(p)) => Some(Ok(p)),
            Ok(None) => {
                self.done = true;
                None
            }
            Err(e) => {
                // Only a payload CRC mismatch advances the index; anything else ends the stream.
                if self.index == start {
                    self.done = true;
                }
                Some(Err(e))
            }
        }
    }
}

/// Sizes count from the start of the record.
fn truncated(k: usize, expected: u128, got: u128) -> anyhow::Error {
    anyhow!("record {k}: truncated (expected {expected} bytes, file ends after {got})")
}

/// Like `read_exact`, but reports how much was there instead of failing at end of file.
fn read_full<R: Read>(r: &mut R, buf: &mut [u8]) -> io::Result<usize> {
    let mut n = 0;
    while n < buf.len() {
        match r.read(&mut buf[n..]) {
            Ok(0) => break,
            Ok(m) => n += m,
            Err(e) if e.kind() == io::ErrorKind::Interrupted => {}
            Err(e) => return Err(e),
        }
    }
    Ok(n)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn framed(payloads: &[&[u8]]) -> Vec<u8> {
        let mut out = Vec::new();
        for p in payloads {
            write_record(&mut out, p);
        }
        out
    }

    fn collect(bytes: &[u8]) -> Vec<std::result::Result<Vec<u8>, String>> {
        Records::new(bytes)
            .map(|r| r.map_err(|e| e.to_string()))
            .collect()
    }

    #[test]
    fn masked_crc_matches_tensorflow() {
        // CRC32C check value, then TensorFlow's mask of it worked out by hand.
        assert_eq!(crc32c::crc32c(b"123456789"), 0xe306_9283);
        assert_eq!(masked_crc(b"123456789"), 0xc78a_b0e5);
        // The length header of the real WOMD file in ../shared/data (0x0e8a73 bytes).
        assert_eq!(masked_crc(&0x000e_8a73u64.to_le_bytes()), 0x1144_3719);
    }

    #[test]
    fn reads_records_in_order() {
        let bytes = framed(&[b"abc", b"", b"hello world"]);
        let got = collect(&bytes);
        assert_eq!(
            got,
            vec![Ok(b"abc".to_vec()), Ok(vec![]), Ok(b"hello world".to_vec())]
        );
        assert!(collect(&[]).is_empty());
    }

    #[test]
    fn truncation_in_each_part_is_reported_and_ends_the_stream() {
        let bytes = framed(&[b"first", b"second!"]);
        let first = 12 + 5 + 4;
        // Cut inside the header, the payload and the footer of record 1.
        for (cut, expected, after) in [
            (first + 5, 12, 5),
            (first + 12 + 3, 23, 15),
            (first + 12 + 7 + 2, 23, 21),
        ] {
            let got = collect(&bytes[..cut]);
            assert_eq!(got.len(), 2, "cut at {cut}");
            assert_eq!(got[0], Ok(b"first".to_vec()));
            assert_eq!(
                got[1],
                Err(format!(
                    "record 1: truncated (expected {expected} bytes, file ends after {after})"
                ))
            );
        }
    }

    #[test]
    fn payload_crc_mismatch_skips_only_that_record() {
        let mut bytes = framed(&[b"first", b"second", b"third"]);
        bytes[12 + 2] ^= 0x40;
        let got = collect(&bytes);
        assert_eq!(got.len(), 3);
        let err = got[0].clone().unwrap_err();
        assert!(
            err.starts_with("record 0: CRC mismatch in the payload (stored 0x"),
            "{err}"
        );
        assert_eq!(got[1], Ok(b"second".to_vec()));
        assert_eq!(got[2], Ok(b"third".to_vec()));
    }

    #[test]
    fn length_crc_mismatch_ends_the_stream() {
        let mut bytes = framed(&[b"first", b"second"]);
        bytes[0] ^= 0x01;
        let got = collect(&bytes);
        assert_eq!(got.len(), 1);
        assert!(got[0]
            .clone()
            .unwrap_err()
            .starts_with("record 0: CRC mismatch in the length"));
    }
}
