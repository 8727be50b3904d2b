//! Links that open a state: `index.html#scene=CODE`, where `CODE` is the scene file (the TOML
//! that Ctrl S saves, [`super::to_toml`]) compressed with DEFLATE (raw, no zlib header) and
//! written in base64url without padding (RFC 4648 section 5), so that the link needs no
//! percent-encoding and nothing of it reaches a server (a fragment stays in the browser).
//!
//! Decoding is bounded: a code longer than [`LINK_LIMIT`] characters is refused before it is
//! decoded, and inflating stops at [`INFLATE_LIMIT`] bytes, so a short link cannot expand into
//! gigabytes (DEFLATE packs up to about 1,000 bytes of output into one byte of input). The
//! limits come from real scenes: the presets' scene files are 1.0 to 1.6 KB (links of 620 to
//! 790 characters), a scene planned by `rprpr plan` about 6 KB (1,800 characters).

use super::{Scene, SceneError};
use base64::Engine;
use base64::engine::{DecodePaddingMode, GeneralPurpose, GeneralPurposeConfig};

/// The most characters the code after `#scene=` may have: 64 Ki, about 35 times a planned
/// scene's link (chat programs and mail keep links of this length whole; browsers take 2 MB).
pub const LINK_LIMIT: usize = 64 << 10;

/// The most bytes a link's scene may unpack to: 1 MiB, about 180 times a planned scene's file,
/// room for the longest scene a link of [`LINK_LIMIT`] characters carries (scene files
/// compress about three to four times). Larger scenes are shared as files.
pub const INFLATE_LIMIT: usize = 1 << 20;

/// The part of the page's fragment that holds a scene: `#scene=CODE`.
pub const FRAGMENT_KEY: &str = "scene";

/// The address `rprpr link` and the native window's Copy link point at when given no other:
/// the page that `scripts/web --serve` serves.
pub const DEFAULT_BASE: &str = "http://127.0.0.1:8000/index.html";

/// DEFLATE's best compression (miniz_oxide's levels go from 0 to 10; 10 is much slower).
const LEVEL: u8 = 9;

/// base64url; padding is not written, and accepted where a program added it.
const BASE64URL: GeneralPurpose = GeneralPurpose::new(
    &base64::alphabet::URL_SAFE,
    GeneralPurposeConfig::new()
        .with_encode_padding(false)
        .with_decode_padding_mode(DecodePaddingMode::Indifferent),
);

/// Why a link's scene could not be opened, or a scene could not become a link.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LinkError {
    /// `#scene=` with nothing after it.
    #[error(
        "the link has #scene= with nothing after it: it was cut short; copy the whole link again"
    )]
    Empty,
    /// The code is longer than [`LINK_LIMIT`].
    #[error(
        "the link's scene is {length} characters long, more than the {limit} a link may carry; open the scene file (.toml) instead"
    )]
    TooLong {
        /// The code's length in characters.
        length: usize,
        /// [`LINK_LIMIT`].
        limit: usize,
    },
    /// The code is not base64url.
    #[error(
        "the link's scene is not valid base64url ({detail}): the link was changed or cut short; copy the whole link again"
    )]
    NotBase64 {
        /// What the decoder found.
        detail: String,
    },
    /// The decoded bytes are not DEFLATE data, or they end too early.
    #[error(
        "the link's scene is not compressed as rprpr writes it ({detail}): the link was changed or cut short; copy the whole link again"
    )]
    NotDeflate {
        /// What the inflater found.
        detail: String,
    },
    /// The scene unpacks to more than [`INFLATE_LIMIT`] bytes.
    #[error(
        "the link's scene unpacks to more than {limit} bytes, more than a link's scene may hold; open the scene file (.toml) instead"
    )]
    TooLarge {
        /// [`INFLATE_LIMIT`].
        limit: usize,
    },
    /// The unpacked scene is not UTF-8 text.
    #[error(
        "the link's scene is not text (not UTF-8): it was not made by rprpr; make the link again with Copy link or `rprpr link`"
    )]
    NotText,
    /// The unpacked text is not a valid scene.
    #[error("the link's scene is not a valid scene file: {0}")]
    Scene(SceneError),
    /// A scene too large for a link (the encoding side).
    #[error(
        "this scene makes a link of {length} characters, more than the {limit} a link may carry; share the scene file (.toml) instead"
    )]
    SceneTooLarge {
        /// The code's length in characters, or the scene file's length in bytes where that is
        /// over [`INFLATE_LIMIT`].
        length: usize,
        /// The limit passed.
        limit: usize,
    },
}

/// The code for `scene` (what follows `#scene=`): its scene file, compressed, in base64url.
/// Refused where the scene is too large for a link to be opened again ([`LINK_LIMIT`],
/// [`INFLATE_LIMIT`]).
pub fn encode(scene: &Scene) -> Result<String, LinkError> {
    let text = super::to_toml(scene);
    if text.len() > INFLATE_LIMIT {
        return Err(LinkError::SceneTooLarge {
            length: text.len(),
            limit: INFLATE_LIMIT,
        });
    }
    let packed = miniz_oxide::deflate::compress_to_vec(text.as_bytes(), LEVEL);
    let code = BASE64URL.encode(packed);
    if code.len() > LINK_LIMIT {
        return Err(LinkError::SceneTooLarge {
            length: code.len(),
            limit: LINK_LIMIT,
        });
    }
    Ok(code)
}

/// The whole link: `base` (the page's address, without a fragment) then `#scene=` and the code.
pub fn url(base: &str, scene: &Scene) -> Result<String, LinkError> {
    Ok(format!("{base}#{FRAGMENT_KEY}={}", encode(scene)?))
}

/// The scene in `code` (what follows `#scene=`), checked as a scene file is; `name` is its name
/// where the scene gives none. Refused, with what to do, where the code is too long, not
/// base64url, not DEFLATE, unpacks past [`INFLATE_LIMIT`], or is no valid scene.
pub fn decode(code: &str, name: &str) -> Result<Scene, LinkError> {
    if code.is_empty() {
        return Err(LinkError::Empty);
    }
    if code.len() > LINK_LIMIT {
        return Err(LinkError::TooLong {
            length: code.chars().count(),
            limit: LINK_LIMIT,
        });
    }
    let packed = BASE64URL.decode(code).map_err(|e| LinkError::NotBase64 {
        detail: e.to_string(),
    })?;
    let text = miniz_oxide::inflate::decompress_to_vec_with_limit(&packed, INFLATE_LIMIT).map_err(
        |e| match e.status {
            miniz_oxide::inflate::TINFLStatus::HasMoreOutput => LinkError::TooLarge {
                limit: INFLATE_LIMIT,
            },
            miniz_oxide::inflate::TINFLStatus::FailedCannotMakeProgress => LinkError::NotDeflate {
                detail: "the compressed data ends too early".into(),
            },
            _ => LinkError::NotDeflate {
                detail: "the compressed data is damaged".into(),
            },
        },
    )?;
    let text = String::from_utf8(text).map_err(|_| LinkError::NotText)?;
    // The parser's message quotes at most the start of a long line (see `file::briefly`).
    super::parse(&text, name).map_err(LinkError::Scene)
}

/// The code of the scene in a page's fragment (`location.hash`: `#scene=CODE`, or `scene=CODE`
/// among `&`-separated parts), if it holds one.
pub fn code_in_fragment(fragment: &str) -> Option<&str> {
    let fragment = fragment.strip_prefix('#').unwrap_or(fragment);
    fragment
        .split('&')
        .find_map(|part| part.strip_prefix(FRAGMENT_KEY)?.strip_prefix('='))
}
