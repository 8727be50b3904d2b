//! Links that open a state (`index.html#scene=...`, `rprpr::scene::link`): the round trip of
//! any scene, the bounds on what a link may hold (a decompression bomb refused with bounded
//! memory, an over-long link), damaged links refused with what to do, and `rprpr link` run as
//! a process.

use crate::common;

use common::{fails_with, rprpr, temp_dir};
use proptest::prelude::*;
use rprpr::model::dynamics::{Keyframe, Reference, State};
use rprpr::scene::link::{self, INFLATE_LIMIT, LINK_LIMIT, LinkError};
use rprpr::scene::{Scene, SceneError, Start, presets, view::TAB_NAMES};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

/// Counts this thread's bytes in use and their peak, so that a test can bound what one call
/// allocated (the other tests run on threads of their own).
struct Counting;

thread_local! {
    static IN_USE: Cell<usize> = const { Cell::new(0) };
    static PEAK: Cell<usize> = const { Cell::new(0) };
}

fn grew(n: usize) {
    let _ = IN_USE.try_with(|u| {
        let now = u.get() + n;
        u.set(now);
        let _ = PEAK.try_with(|p| p.set(p.get().max(now)));
    });
}

fn shrank(n: usize) {
    let _ = IN_USE.try_with(|u| u.set(u.get().saturating_sub(n)));
}

// SAFETY: every call goes to the system allocator unchanged; only counters are updated.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        grew(layout.size());
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        shrank(layout.size());
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // Old and new block both live during the copy.
        grew(new_size);
        shrank(layout.size());
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// The most this thread had allocated at once while `f` ran, beyond what it held before.
fn peak_during<T>(f: impl FnOnce() -> T) -> (T, usize) {
    let before = IN_USE.with(Cell::get);
    PEAK.with(|p| p.set(before));
    let out = f();
    (out, PEAK.with(Cell::get) - before)
}

/// `bytes` compressed as a link's code is: raw DEFLATE, then base64url without padding.
fn code_of(bytes: &[u8]) -> String {
    use base64::Engine;
    base64::engine::general_purpose::URL_SAFE_NO_PAD.encode(stored_deflate(bytes))
}

/// `bytes` as raw DEFLATE of stored (uncompressed) blocks, made here rather than by the
/// library's encoder, so that the decoder is tested against the format itself.
fn stored_deflate(bytes: &[u8]) -> Vec<u8> {
    // Stored blocks (RFC 1951 section 3.2.4): BFINAL/BTYPE=00, LEN, NLEN, the bytes.
    let mut out = Vec::new();
    let chunks: Vec<&[u8]> = if bytes.is_empty() {
        vec![&[]]
    } else {
        bytes.chunks(65_535).collect()
    };
    for (i, chunk) in chunks.iter().enumerate() {
        out.push(u8::from(i + 1 == chunks.len()));
        let len = chunk.len() as u16;
        out.extend_from_slice(&len.to_le_bytes());
        out.extend_from_slice(&(!len).to_le_bytes());
        out.extend_from_slice(chunk);
    }
    out
}

/// The code of `n` zero bytes, compressed as tightly as DEFLATE allows (about 1,000 bytes of
/// output per byte): the shape of a decompression bomb.
fn zeros_code(n: usize) -> String {
    zeros_like(&vec![0; n])
}

/// The code of `bytes` compressed as tightly as DEFLATE allows (for long repetitive inputs).
fn zeros_like(bytes: &[u8]) -> String {
    use base64::Engine;
    let packed = miniz_oxide::deflate::compress_to_vec(bytes, 10);
    base64::engine::general_purpose::URL_SAFE_NO_PAD.encode(packed)
}

#[test]
fn every_preset_round_trips_through_a_link_of_modest_length() {
    for (name, _) in presets::PRESETS {
        let scene = presets::preset(name).unwrap();
        let code = link::encode(&scene).unwrap();
        assert!(
            code.bytes()
                .all(|b| b.is_ascii_alphanumeric() || b == b'-' || b == b'_'),
            "{name}: base64url without padding: {code}"
        );
        assert!(code.len() < 1000, "{name}: {} characters", code.len());
        let back = link::decode(&code, "other").unwrap();
        common::assert_same_scene(&back, &scene);
        let url = link::url("https://example.org/rprpr/index.html", &scene).unwrap();
        assert_eq!(
            link::code_in_fragment(url.split_once('#').unwrap().1),
            Some(code.as_str())
        );
    }
}

#[test]
fn the_fragment_s_scene_is_found_among_other_parts() {
    assert_eq!(link::code_in_fragment("#scene=abc"), Some("abc"));
    assert_eq!(link::code_in_fragment("scene=abc"), Some("abc"));
    assert_eq!(link::code_in_fragment("#x=1&scene=abc&y=2"), Some("abc"));
    assert_eq!(link::code_in_fragment("#scene="), Some(""));
    assert_eq!(link::code_in_fragment("#scenes=abc"), None);
    assert_eq!(link::code_in_fragment(""), None);
    assert_eq!(link::decode("", "x").unwrap_err(), LinkError::Empty);
}

/// A link that inflates past the limit is refused, with memory bounded by the limit: a code of
/// about 54,000 characters (under the link limit) that would unpack to 40 MiB of zeros.
#[test]
fn a_decompression_bomb_is_refused_with_bounded_memory() {
    let bomb = zeros_code(40 << 20);
    assert!(bomb.len() < LINK_LIMIT, "{} characters", bomb.len());
    let (outcome, peak) = peak_during(|| link::decode(&bomb, "bomb"));
    let e = outcome.unwrap_err();
    assert_eq!(
        e,
        LinkError::TooLarge {
            limit: INFLATE_LIMIT
        }
    );
    assert!(
        e.to_string()
            .contains("open the scene file (.toml) instead"),
        "{e}"
    );
    // The inflater's buffer grows to the limit and no further (plus the decoded code and the
    // inflater's own state).
    assert!(
        peak < 2 * INFLATE_LIMIT + bomb.len(),
        "decoding the bomb allocated {peak} bytes at once, over twice the {INFLATE_LIMIT}-byte limit"
    );
    // Zeros up to the limit unpack (and are no scene, so they are refused after that).
    let small = zeros_code(INFLATE_LIMIT);
    assert!(
        matches!(link::decode(&small, "x"), Err(LinkError::Scene(_))),
        "{:?}",
        link::decode(&small, "x")
    );
}

#[test]
fn an_over_long_link_is_refused_before_decoding() {
    let long = "A".repeat(LINK_LIMIT + 1);
    let (outcome, peak) = peak_during(|| link::decode(&long, "x"));
    let e = outcome.unwrap_err();
    assert_eq!(
        e,
        LinkError::TooLong {
            length: LINK_LIMIT + 1,
            limit: LINK_LIMIT
        }
    );
    assert!(e.to_string().contains("65537 characters"), "{e}");
    assert!(peak < 1024, "{peak} bytes allocated to refuse it");
    // Exactly at the limit it is decoded (and is no DEFLATE data).
    let at = "A".repeat(LINK_LIMIT);
    assert!(matches!(
        link::decode(&at, "x"),
        Err(LinkError::NotDeflate { .. })
    ));
}

#[test]
fn damaged_links_say_what_is_wrong_and_what_to_do() {
    let good = link::encode(&presets::preset("crossing").unwrap()).unwrap();
    // Not base64url: a character outside the alphabet, standard base64's + and /, a space.
    for bad in [
        format!("{good}!"),
        good.replacen('A', "+", 1),
        format!("{} {}", &good[..10], &good[10..]),
    ] {
        let e = link::decode(&bad, "x").unwrap_err();
        assert!(matches!(e, LinkError::NotBase64 { .. }), "{bad}: {e:?}");
        let text = e.to_string();
        assert!(
            text.contains("not valid base64url") && text.contains("copy the whole link again"),
            "{text}"
        );
    }
    // Cut short: the DEFLATE stream ends early.
    let cut = &good[..(good.len() / 2) & !3];
    let e = link::decode(cut, "x").unwrap_err();
    assert!(matches!(e, LinkError::NotDeflate { .. }), "{e:?}");
    assert!(e.to_string().contains("copy the whole link again"), "{e}");
    // Valid base64url, but not DEFLATE data (BTYPE 11 is reserved).
    let e = link::decode("_____w", "x").unwrap_err();
    assert!(matches!(e, LinkError::NotDeflate { .. }), "{e:?}");
    // DEFLATE, but not text.
    let e = link::decode(&code_of(&[0xff, 0xfe, 0x00]), "x").unwrap_err();
    assert_eq!(e, LinkError::NotText);
    // Text, but not TOML; TOML, but not a scene.
    let e = link::decode(&code_of(b"hello, students"), "x").unwrap_err();
    assert!(
        matches!(e, LinkError::Scene(SceneError::Syntax(_))),
        "{e:?}"
    );
    assert!(
        e.to_string()
            .starts_with("the link's scene is not a valid scene file")
    );
    let e = link::decode(&code_of(b"[design]\na1 = 0.4\n"), "x").unwrap_err();
    assert!(matches!(e, LinkError::Scene(_)), "{e:?}");
    let e = link::decode(&code_of(b"[start]\nl1 = 9.0\nl2 = 0.1\n"), "x").unwrap_err();
    assert!(
        e.to_string().contains("[start]"),
        "names the key that is wrong: {e}"
    );
    // A scene of one long line: the parser quotes the line, the link's error only its start.
    let line = format!("name = \"{}", "x".repeat(INFLATE_LIMIT - 100));
    let e = link::decode(&zeros_like(line.as_bytes()), "x").unwrap_err();
    assert!(
        matches!(e, LinkError::Scene(SceneError::Syntax(_))),
        "{e:?}"
    );
    let text = e.to_string();
    assert!(
        text.len() < 2000 && text.contains("(cut short)"),
        "{} characters: {}",
        text.len(),
        &text[..200]
    );
    // Padding added by some program is accepted.
    let padded = format!("{good}{}", "=".repeat((4 - good.len() % 4) % 4));
    assert!(link::decode(&padded, "x").is_ok(), "{padded}");
}

/// A scene too large for a link is refused when the link is made, so that every link made
/// opens again.
#[test]
fn a_scene_too_large_for_a_link_is_refused_when_the_link_is_made() {
    let mut scene = presets::preset("crossing").unwrap();
    // Keyframes of varied lengths, which compress poorly.
    let keyframes: Vec<Keyframe> = (0..40_000)
        .map(|i| {
            let x = i as f64;
            Keyframe {
                t: x * 0.01,
                l1: 0.8 + 0.3 * (x * 0.7).sin(),
                l2: 0.5 + 0.2 * (x * 1.3).cos(),
            }
        })
        .collect();
    scene.reference = Reference::new(keyframes).unwrap();
    scene.duration = 400.0;
    let e = link::encode(&scene).unwrap_err();
    assert!(matches!(e, LinkError::SceneTooLarge { .. }), "{e:?}");
    assert!(e.to_string().contains("share the scene file"), "{e}");
}

/// A scene of random values: a preset with another name and description (quotes, newlines,
/// non-ASCII), another start, keyframes and saved view.
fn scene_strategy() -> impl Strategy<Value = Scene> {
    let text = "[a-zA-Z0-9 _\\-#=&?/\"'\\\\\n\té→λπ∞]{0,40}";
    let keyframes = prop::collection::vec((0.001f64..2.0, 0.3f64..1.5, 0.3f64..1.5), 2..30);
    let range = || (-5.0f64..5.0, 0.01f64..4.0, -5.0f64..5.0, 0.01f64..4.0);
    (
        (0..presets::PRESETS.len(), text, text),
        (-0.4f64..0.4, -3.0f64..3.0, -1.0f64..1.0, -1.0f64..1.0),
        keyframes,
        (
            1usize..=6,
            Just([1usize, 2, 3, 4, 5, 6]).prop_shuffle(),
            0..TAB_NAMES.len(),
            any::<(bool, bool)>(),
        ),
        (range(), range(), range()),
    )
        .prop_map(
            |((which, name, description), (y, phi, y_dot, phi_dot), keys, view, ranges)| {
                let mut scene = presets::preset(presets::PRESETS[which].0).unwrap();
                scene.name = name;
                scene.description = description;
                scene.start = Start::Pose(State {
                    y,
                    phi,
                    y_dot,
                    phi_dot,
                });
                let mut t = 0.0;
                let keyframes = keys
                    .into_iter()
                    .map(|(dt, l1, l2)| {
                        t += dt;
                        Keyframe { t, l1, l2 }
                    })
                    .collect();
                scene.reference = Reference::new(keyframes).unwrap();
                scene.duration = t;
                let (shown, numbering, tab, (plots, design_map)) = view;
                let corners = |(a, w, c, h): (f64, f64, f64, f64)| Some([a, a + w, c, c + h]);
                let v = &mut scene.animation.view;
                v.shown = Some(shown);
                v.numbering = Some(numbering);
                v.tab = Some(TAB_NAMES[tab].to_string());
                v.plots = Some(plots);
                v.design_map = Some(design_map);
                v.joint_range = corners(ranges.0);
                v.y_range = corners(ranges.1);
                v.robot_range = corners(ranges.2);
                scene
            },
        )
}

proptest! {
    #![proptest_config(common::cases(64))]

    /// Encoding then decoding gives the same scene, every value exactly.
    #[test]
    fn any_scene_round_trips_through_its_link(scene in scene_strategy()) {
        let code = link::encode(&scene).unwrap();
        prop_assert!(code.len() <= LINK_LIMIT);
        let back = link::decode(&code, "unused").unwrap();
        common::assert_same_scene(&back, &scene);
    }

    /// Whatever is pasted after `#scene=` is answered with a scene or a refusal, never a panic.
    #[test]
    fn any_text_after_scene_is_a_scene_or_a_refusal(code in "[A-Za-z0-9_\\-=+/ ]{0,200}") {
        let _ = link::decode(&code, "x");
    }
}

/// `rprpr link`, run as a process: the link of a scene file opens the same scene, `--base`
/// and `--preset` as documented, bad input refused with what to do.
#[test]
fn rprpr_link_prints_a_link_that_opens_the_scene() {
    let dir = temp_dir("links-cli");
    let path = dir.join("saved.toml");
    let toml = common::succeeds(&["presets", "encircle-lambda-pi", "--toml"]);
    std::fs::write(&path, &toml).unwrap();
    let file = path.to_str().unwrap();
    let printed = String::from_utf8(common::succeeds(&["link", file])).unwrap();
    assert_eq!(printed.lines().count(), 1, "{printed}");
    let line = printed.trim_end();
    let (base, fragment) = line.split_once('#').unwrap();
    assert_eq!(base, link::DEFAULT_BASE);
    let code = link::code_in_fragment(fragment).expect("#scene=");
    let back = link::decode(code, "x").unwrap();
    common::assert_same_scene(&back, &rprpr::scene::read(&path).unwrap());

    let other = String::from_utf8(common::succeeds(&[
        "link",
        "--scene",
        file,
        "--base",
        "https://example.org/rprpr/",
    ]))
    .unwrap();
    assert_eq!(
        other.trim_end(),
        format!("https://example.org/rprpr/#scene={code}")
    );
    let preset = String::from_utf8(common::succeeds(&["link", "--preset", "crossing"])).unwrap();
    let code = link::code_in_fragment(preset.trim_end().split_once('#').unwrap().1).unwrap();
    common::assert_same_scene(
        &link::decode(code, "x").unwrap(),
        &presets::preset("crossing").unwrap(),
    );
    // The global --design applies, as to every command that takes a scene.
    let designed = String::from_utf8(common::succeeds(&[
        "--design",
        "0.45,-0.25,0.6,0.5",
        "link",
        "--preset",
        "crossing",
    ]))
    .unwrap();
    let code = link::code_in_fragment(designed.trim_end().split_once('#').unwrap().1).unwrap();
    let scene = link::decode(code, "x").unwrap();
    assert_eq!(
        [
            scene.design.a1,
            scene.design.a2,
            scene.design.b1,
            scene.design.b2
        ],
        [0.45, -0.25, 0.6, 0.5]
    );

    fails_with(
        &["link", file, "--base", "example.org"],
        "http:// or https://",
    );
    fails_with(&["link", file, "--base", "http://x/#here"], "fragment");
    fails_with(&["link", file, "--base", "http://x/a b"], "%20");
    fails_with(&["link"], "--preset NAME");
    fails_with(&["link", "missing.toml"], "missing.toml");
    let out = rprpr(&["link", file, "--preset", "crossing"]);
    assert_eq!(out.status.code(), Some(2), "both a file and a preset");
    assert!(out.stdout.is_empty());
}
