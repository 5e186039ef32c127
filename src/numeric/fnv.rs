//! 64-bit FNV-1a (Fowler–Noll–Vo; the parameters of the IETF draft
//! draft-eastlake-fnv): a fast, deterministic hash with no cryptographic claim, for the FMU
//! state's checksum, the shared-modes cache's key and (through `build.rs`, which includes
//! this file) the build-time GUID. Standalone: no other item of the crate is used here.

/// The 64-bit offset basis.
const OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
/// The 64-bit FNV prime.
const PRIME: u64 = 0x0000_0100_0000_01b3;

/// FNV-1a of `bytes`, from the offset basis XOR `seed` (0: the standard hash).
pub fn fnv1a(bytes: &[u8], seed: u64) -> u64 {
    fnv1a_extend(OFFSET ^ seed, bytes)
}

/// The hash `h` continued over `bytes` (`fnv1a(a ++ b, s) = fnv1a_extend(fnv1a(a, s), b)`).
pub fn fnv1a_extend(mut h: u64, bytes: &[u8]) -> u64 {
    for b in bytes {
        h ^= u64::from(*b);
        h = h.wrapping_mul(PRIME);
    }
    h
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The published test vectors of 64-bit FNV-1a (draft-eastlake-fnv, and the FNV
    /// reference page): "" → cbf29ce484222325, "a" → af63dc4c8601ec8c, "foobar" →
    /// 85944171f73967e8; and the extension is the hash of the concatenation.
    #[test]
    fn published_vectors() {
        assert_eq!(fnv1a(b"", 0), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a(b"a", 0), 0xaf63_dc4c_8601_ec8c);
        assert_eq!(fnv1a(b"foobar", 0), 0x8594_4171_f739_67e8);
        assert_eq!(fnv1a_extend(fnv1a(b"foo", 7), b"bar"), fnv1a(b"foobar", 7));
    }
}
