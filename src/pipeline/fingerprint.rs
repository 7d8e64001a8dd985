//! A stable 64-bit content hash (FNV-1a) for scene texts, cache keys and
//! the source hash of the code version. Stable means the same bytes give the
//! same hash on every machine, build and Rust version (unlike std's
//! `DefaultHasher`), so a hash written to a file today compares with one
//! computed tomorrow. It detects changes, not attacks: FNV-1a changes its
//! value for any single-byte substitution (each step is a bijection of the
//! state), and a chance collision has probability about 2^-64.
//!
//! The build script includes this file too (`#[path]`), so the source hash
//! and the run-time hashes come from one piece of code.

/// FNV-1a, 64 bits, fed in pieces.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Fingerprint(u64);

impl Default for Fingerprint {
    fn default() -> Self {
        Self::new()
    }
}

impl Fingerprint {
    const OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
    const PRIME: u64 = 0x0000_0100_0000_01b3;

    /// The empty hash.
    pub(crate) const fn new() -> Self {
        Self(Self::OFFSET)
    }

    /// Feeds `bytes`.
    pub(crate) fn bytes(mut self, bytes: &[u8]) -> Self {
        for &b in bytes {
            self.0 ^= u64::from(b);
            self.0 = self.0.wrapping_mul(Self::PRIME);
        }
        self
    }

    /// Feeds one field: its length, then its bytes, so that a sequence of
    /// fields has one encoding (`"ab", "c"` differs from `"a", "bc"`).
    pub(crate) fn field(self, bytes: &[u8]) -> Self {
        self.bytes(&(bytes.len() as u64).to_le_bytes()).bytes(bytes)
    }

    /// The hash as 16 lower-case hex digits.
    pub(crate) fn hex(self) -> String {
        format!("{:016x}", self.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_the_published_fnv1a_vectors() {
        // Test vectors of the FNV reference (isthe.com/chongo/tech/comp/fnv).
        assert_eq!(Fingerprint::new().hex(), "cbf29ce484222325");
        assert_eq!(Fingerprint::new().bytes(b"a").hex(), "af63dc4c8601ec8c");
        assert_eq!(
            Fingerprint::new().bytes(b"foobar").hex(),
            "85944171f73967e8"
        );
    }

    #[test]
    fn fields_do_not_run_together() {
        let ab_c = Fingerprint::new().field(b"ab").field(b"c");
        let a_bc = Fingerprint::new().field(b"a").field(b"bc");
        assert_ne!(ab_c.hex(), a_bc.hex());
    }
}
