//! Bytes in a link: compressed (deflate) and written in base64url, and read back with a limit
//! on what they may inflate to (a compression bomb stops there).

use base64::Engine as _;
use base64::engine::general_purpose::URL_SAFE_NO_PAD;

/// Longest fragment read; a longer one is refused before it is parsed.
pub const MAX_FRAGMENT_LEN: usize = 64 * 1024;

/// `bytes` compressed (deflate) and written in base64url, for a link.
pub fn pack(bytes: &[u8]) -> String {
    URL_SAFE_NO_PAD.encode(miniz_oxide::deflate::compress_to_vec(bytes, 9))
}

/// What [`pack`] wrote, at most `limit` bytes of it.
pub fn unpack(text: &str, limit: usize) -> Result<Vec<u8>, String> {
    let deflated = URL_SAFE_NO_PAD
        .decode(text)
        .map_err(|e| format!("not base64url ({e})"))?;
    miniz_oxide::inflate::decompress_to_vec_with_limit(&deflated, limit).map_err(|e| {
        format!(
            "not compressed data of at most {limit} bytes ({})",
            e.status as i32
        )
    })
}
