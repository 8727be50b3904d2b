//! [`GpuContext`]: instance, adapter, device and queue; one context serves offscreen targets and
//! (later) a window surface.
//!
//! The instance is created first and kept, so a window surface can be created from it and passed
//! to [`GpuContext::with_instance`] as the surface the adapter must be able to present to.
//! Offscreen use passes `None`. Adapters are tried backend by backend, the platform's own first
//! (`platform::AUTO_BACKENDS`: Vulkan on Linux, DirectX 12 then Vulkan on Windows, Metal on
//! macOS), then GL; so on a Linux machine with no GPU Mesa's lavapipe (Vulkan) wins over
//! llvmpipe (GL).

use super::error::RenderError;

/// Which backends to try, and in which order.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum BackendPreference {
    /// The platform's own backend first, then GL (`platform::AUTO_BACKENDS`; in a browser:
    /// WebGPU, then WebGL2).
    #[default]
    Auto,
    /// Vulkan only.
    Vulkan,
    /// GL (EGL on Linux, WGL on Windows) only.
    Gl,
    /// Metal only (macOS).
    Metal,
    /// DirectX 12 only (Windows).
    Dx12,
}

impl BackendPreference {
    /// Parses `auto`, `vulkan`/`vk`, `gl`/`gles`/`opengl`, `metal`/`mtl` or
    /// `dx12`/`d3d12` (case-insensitive).
    pub fn from_name(name: &str) -> Option<Self> {
        match name.to_ascii_lowercase().as_str() {
            "auto" => Some(Self::Auto),
            "vulkan" | "vk" => Some(Self::Vulkan),
            "gl" | "gles" | "opengl" => Some(Self::Gl),
            "metal" | "mtl" => Some(Self::Metal),
            "dx12" | "d3d12" => Some(Self::Dx12),
            _ => None,
        }
    }

    /// Reads the standard `WGPU_BACKEND` variable (`vulkan`, `gl`, `metal`, `dx12`, as wgpu
    /// names them); a list of several, or one this program does not name, means the automatic
    /// order.
    pub fn from_env() -> Option<Self> {
        Some(Self::for_backends(wgpu::Backends::from_env()?))
    }

    /// The preference for exactly `backends`.
    fn for_backends(backends: wgpu::Backends) -> Self {
        [
            (wgpu::Backends::VULKAN, Self::Vulkan),
            (wgpu::Backends::GL, Self::Gl),
            (wgpu::Backends::METAL, Self::Metal),
            (wgpu::Backends::DX12, Self::Dx12),
        ]
        .into_iter()
        .find(|(b, _)| *b == backends)
        .map_or(Self::Auto, |(_, p)| p)
    }

    /// Backends in the order they are tried.
    fn order(self) -> &'static [wgpu::Backends] {
        match self {
            Self::Auto => crate::platform::AUTO_BACKENDS,
            Self::Vulkan => &[wgpu::Backends::VULKAN],
            Self::Gl => &[wgpu::Backends::GL],
            Self::Metal => &[wgpu::Backends::METAL],
            Self::Dx12 => &[wgpu::Backends::DX12],
        }
    }

    /// All backends the instance must enable.
    pub fn instance_backends(self) -> wgpu::Backends {
        self.order()
            .iter()
            .fold(wgpu::Backends::empty(), |acc, b| acc | *b)
    }
}

/// A device and queue plus what they were created from.
pub struct GpuContext {
    /// Kept so window surfaces can be created later from the same instance.
    pub instance: wgpu::Instance,
    /// The chosen adapter.
    pub adapter: wgpu::Adapter,
    /// The logical device.
    pub device: wgpu::Device,
    /// The device's queue.
    pub queue: wgpu::Queue,
    /// Name, backend, device type of the adapter.
    pub adapter_info: wgpu::AdapterInfo,
}

impl GpuContext {
    /// Creates an instance with the backends `preference` may use and no display handle.
    ///
    /// For a window on GL (Wayland in particular) the instance also needs the display handle:
    /// use `InstanceDescriptor::new_with_display_handle` there instead.
    pub fn create_instance(preference: BackendPreference) -> wgpu::Instance {
        let mut desc = wgpu::InstanceDescriptor::new_without_display_handle();
        desc.backends = preference.instance_backends();
        wgpu::Instance::new(desc)
    }

    /// Headless context: creates an instance, picks an adapter, creates the device.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn new_headless(preference: BackendPreference) -> Result<Self, RenderError> {
        let instance = Self::create_instance(preference);
        crate::platform::block_on(Self::with_instance(instance, preference, None))
    }

    /// Picks an adapter from `instance` (backend by backend, in `preference` order; within one
    /// backend the most capable device type) that can present to `compatible_surface` if one is
    /// given, and creates a device with the adapter's own limits. An adapter that refuses to
    /// create a device (a broken driver; Wine's DirectX 12, which cannot compile shaders) gives
    /// way to the next backend's, and the error names every refusal.
    pub async fn with_instance(
        instance: wgpu::Instance,
        preference: BackendPreference,
        compatible_surface: Option<&wgpu::Surface<'_>>,
    ) -> Result<Self, RenderError> {
        let adapters = candidate_adapters(&instance, preference, compatible_surface).await;
        if adapters.is_empty() {
            return Err(RenderError::NoAdapter {
                tried: preference
                    .order()
                    .iter()
                    .map(|b| backend_name(*b))
                    .collect::<Vec<_>>()
                    .join(", "),
            });
        }
        let mut refused = Vec::new();
        let mut opened = None;
        for adapter in adapters {
            match request_device(&adapter).await {
                Ok(pair) => {
                    opened = Some((adapter, pair));
                    break;
                }
                Err(e) => {
                    let info = adapter.get_info();
                    let backend = backend_name(wgpu::Backends::from(info.backend));
                    crate::platform::log(&format!(
                        "the {backend} adapter \"{}\" refused to create a device ({e})",
                        info.name
                    ));
                    refused.push(format!("{backend} \"{}\": {e}", info.name));
                }
            }
        }
        let Some((adapter, (device, queue))) = opened else {
            return Err(RenderError::RequestDevice {
                refused: refused.join("; "),
            });
        };
        let adapter_info = adapter.get_info();
        // wgpu's default for an error outside any error scope is to panic. The renderer scopes
        // everything it can fail at (pipelines, frames, targets) and reports those as
        // `RenderError`s; anything else is printed rather than taking the program down.
        device.on_uncaptured_error(std::sync::Arc::new(|error: wgpu::Error| {
            crate::platform::log(&format!("wgpu error outside an error scope: {error}"));
        }));
        Ok(Self {
            instance,
            adapter,
            device,
            queue,
            adapter_info,
        })
    }

    /// The largest texture side this device accepts, in pixels.
    pub fn max_texture_side(&self) -> u32 {
        self.device.limits().max_texture_dimension_2d
    }

    /// Whether the adapter is a CPU rasteriser (llvmpipe, lavapipe, SwiftShader), where every
    /// pixel shaded costs CPU time: the case for drawing changing fields as drafts
    /// ([`super::Renderer::set_drafts`]).
    pub fn rasterises_on_the_cpu(&self) -> bool {
        rasterises_on_the_cpu(self.adapter_info.device_type)
    }

    /// One line for logs: `"llvmpipe (LLVM 15.0.6, 256 bits)" (Vulkan, Cpu, driver ...)`.
    pub fn describe(&self) -> String {
        let i = &self.adapter_info;
        format!(
            "\"{}\" ({:?}, {:?}, driver \"{}\" {})",
            i.name, i.backend, i.device_type, i.driver, i.driver_info
        )
    }
}

/// Whether an adapter of type `device_type` is a CPU rasteriser: the one decision behind
/// [`GpuContext::rasterises_on_the_cpu`] (and so behind the window's drafts and `render
/// --state`'s), a function of the type alone so that a test can put every type to it on a
/// machine that has only one.
pub fn rasterises_on_the_cpu(device_type: wgpu::DeviceType) -> bool {
    device_type == wgpu::DeviceType::Cpu
}

/// A device and its queue on `adapter`, with the adapter's own limits.
async fn request_device(
    adapter: &wgpu::Adapter,
) -> Result<(wgpu::Device, wgpu::Queue), wgpu::RequestDeviceError> {
    adapter
        .request_device(&wgpu::DeviceDescriptor {
            label: Some("rprpr device"),
            required_features: wgpu::Features::empty(),
            // The adapter's own limits: on lavapipe/llvmpipe these are what the CPU driver
            // offers (e.g. the largest texture), and GL would fail wgpu's default limits.
            required_limits: adapter.limits(),
            experimental_features: wgpu::ExperimentalFeatures::disabled(),
            // Few, large resources (the views' field caches, sized by the window): with
            // wgpu's "performance" hint the allocator keeps blocks of 128 MB and more for
            // good, so one frame of a huge window left ~70-110 MB resident for the rest of
            // the session. With this hint large textures get memory of their own, given
            // back when they are dropped.
            memory_hints: wgpu::MemoryHints::MemoryUsage,
            trace: wgpu::Trace::Off,
        })
        .await
}

/// The adapters to try, in order: for each backend of the preference that has a usable one,
/// its best device type.
async fn candidate_adapters(
    instance: &wgpu::Instance,
    preference: BackendPreference,
    compatible_surface: Option<&wgpu::Surface<'_>>,
) -> Vec<wgpu::Adapter> {
    let mut found = Vec::new();
    for &backends in preference.order() {
        let adapters = instance.enumerate_adapters(backends).await;
        let best = adapters
            .into_iter()
            .filter(|a| compatible_surface.is_none_or(|s| a.is_surface_supported(s)))
            .min_by_key(|a| device_type_rank(a.get_info().device_type));
        found.extend(best);
    }
    if !found.is_empty() {
        return found;
    }
    // A browser's WebGL2 adapter exists only for a canvas, and is not listed: ask for the one
    // that can present to the surface. (Natively the lists above hold every adapter already,
    // so this finds nothing new there.)
    let Some(surface) = compatible_surface else {
        return found;
    };
    found.extend(
        instance
            .request_adapter(&wgpu::RequestAdapterOptions {
                power_preference: wgpu::PowerPreference::HighPerformance,
                compatible_surface: Some(surface),
                ..Default::default()
            })
            .await
            .ok(),
    );
    found
}

/// Lower is better.
fn device_type_rank(t: wgpu::DeviceType) -> u8 {
    match t {
        wgpu::DeviceType::DiscreteGpu => 0,
        wgpu::DeviceType::IntegratedGpu => 1,
        wgpu::DeviceType::VirtualGpu => 2,
        wgpu::DeviceType::Cpu => 3,
        wgpu::DeviceType::Other => 4,
    }
}

fn backend_name(b: wgpu::Backends) -> &'static str {
    if b == wgpu::Backends::VULKAN {
        "Vulkan"
    } else if b == wgpu::Backends::GL {
        "GL"
    } else if b == wgpu::Backends::BROWSER_WEBGPU {
        "WebGPU"
    } else if b == wgpu::Backends::METAL {
        "Metal"
    } else if b == wgpu::Backends::DX12 {
        "DirectX 12"
    } else {
        "other"
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Drafts are for CPU rasterisers only: every GPU type (the branch a machine without a GPU
    /// never takes) draws changing fields in full.
    /// `WGPU_BACKEND` names every backend wgpu has; ours each stand for themselves.
    #[test]
    fn every_backend_wgpu_names_is_a_preference() {
        use wgpu::Backends as B;
        for (name, backends, preference) in [
            ("vulkan", B::VULKAN, BackendPreference::Vulkan),
            ("gl", B::GL, BackendPreference::Gl),
            ("metal", B::METAL, BackendPreference::Metal),
            ("dx12", B::DX12, BackendPreference::Dx12),
        ] {
            assert_eq!(B::from_comma_list(name), backends, "{name}");
            assert_eq!(BackendPreference::for_backends(backends), preference);
            assert_eq!(BackendPreference::from_name(name), Some(preference));
            assert_eq!(preference.order(), &[backends]);
            assert_ne!(backend_name(backends), "other");
        }
        assert_eq!(
            BackendPreference::for_backends(B::VULKAN | B::GL),
            BackendPreference::Auto
        );
    }

    #[test]
    fn only_a_cpu_rasteriser_is_one() {
        use wgpu::DeviceType::*;
        assert!(rasterises_on_the_cpu(Cpu));
        for gpu in [DiscreteGpu, IntegratedGpu, VirtualGpu, Other] {
            assert!(!rasterises_on_the_cpu(gpu), "{gpu:?}");
        }
    }
}
