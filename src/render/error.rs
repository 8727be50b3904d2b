//! [`RenderError`]: everything that can go wrong between "create a GPU context" and "pixels",
//! with messages that tell the user what to do.

use super::vector;
use std::fmt;

/// An error of the renderer.
#[derive(Debug)]
pub enum RenderError {
    /// No adapter of any acceptable backend was found.
    NoAdapter {
        /// Backends that were tried, in order, e.g. `"Vulkan, GL"`.
        tried: String,
    },
    /// Every adapter found refused to create a device.
    RequestDevice {
        /// Each refusal, in the order tried: `DirectX 12 "NAME": REASON`, joined with `; `.
        refused: String,
    },
    /// A render target was requested with a zero width or height.
    EmptyTarget,
    /// A render target exceeds what the device allows.
    TargetTooLarge {
        /// Requested width in pixels.
        width: u32,
        /// Requested height in pixels.
        height: u32,
        /// The device's `max_texture_dimension_2d`.
        max: u32,
    },
    /// wgpu reported a validation error (shader compilation, pipeline layout, ...).
    Validation(String),
    /// The device ran out of memory.
    OutOfMemory(String),
    /// Waiting for the GPU failed.
    Poll(wgpu::PollError),
    /// Mapping the readback buffer failed.
    Map(String),
    /// The embedded font could not be parsed.
    Font(String),
    /// A vector figure was asked of a panel that has no vector form (the phi cylinder).
    NotVector {
        /// The panel's name.
        panel: &'static str,
    },
}

impl fmt::Display for RenderError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NoAdapter { tried } => write!(
                f,
                "no GPU adapter found (tried {tried}). {}",
                crate::platform::NO_ADAPTER_ADVICE
            ),
            Self::RequestDevice { refused } => write!(
                f,
                "the GPU adapter refused to create a device ({refused}). {}",
                crate::platform::NO_ADAPTER_ADVICE
            ),
            Self::EmptyTarget => write!(f, "the image must be at least 1x1 pixels"),
            Self::TargetTooLarge { width, height, max } => write!(
                f,
                "an image of {width}x{height} pixels exceeds what this device allows \
                 (at most {max} pixels a side, and the readback buffer must fit); choose a \
                 smaller --size"
            ),
            Self::Validation(msg) => write!(f, "wgpu validation error: {msg}"),
            Self::OutOfMemory(what) => write!(
                f,
                "the GPU ran out of memory for {what}; choose a smaller --size"
            ),
            Self::Poll(e) => write!(f, "waiting for the GPU failed: {e}"),
            Self::Map(msg) => write!(f, "reading the rendered image back failed: {msg}"),
            Self::Font(msg) => write!(f, "the embedded font could not be loaded: {msg}"),
            Self::NotVector { panel } => write!(
                f,
                "the {panel} panel has no vector form: SVG and PDF figures show {}",
                vector::VECTOR_PANELS.map(|p| p.name()).join(", ")
            ),
        }
    }
}

impl std::error::Error for RenderError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Self::Poll(e) => Some(e),
            _ => None,
        }
    }
}

impl From<wgpu::PollError> for RenderError {
    fn from(e: wgpu::PollError) -> Self {
        Self::Poll(e)
    }
}
