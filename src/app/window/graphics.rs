//! What exists only while the window does: the surface, the GPU, the renderer and egui's
//! state (`Graphics`), how it is created, and how a frame's surface texture is acquired.
//!
//! Creating it is two steps: the window (or, in a page, its canvas) at once, then the GPU,
//! which a browser hands out only through futures ([`Graphics::connect`]; natively the
//! window waits for it).

use super::WindowApp;
use super::WindowError;
use crate::app::capture::FrameCapture;
use crate::app::egui_layer::EguiLayer;
#[cfg(doc)]
use crate::app::frame;
use crate::render::{BackendPreference, GpuContext, Layout, Renderer};
use std::sync::Arc;
use winit::event_loop::{ActiveEventLoop, OwnedDisplayHandle};
use winit::window::Window;

/// The window's title, in plain ASCII: winit writes it to X11's legacy `WM_NAME` too, a
/// Latin-1 property, where the UTF-8 bytes of an em dash showed as mojibake in older window
/// managers and tools (`_NET_WM_NAME` held it right).
pub const WINDOW_TITLE: &str = "rprpr - the 2RPR-PR parallel robot";

/// Everything that exists only while the window does.
pub(super) struct Graphics {
    pub(super) window: Arc<Window>,
    pub(super) surface: wgpu::Surface<'static>,
    pub(super) config: wgpu::SurfaceConfiguration,
    pub(super) gpu: GpuContext,
    pub(super) renderer: Renderer,
    pub(super) egui_layer: EguiLayer,
    pub(super) egui_ctx: egui::Context,
    pub(super) egui_state: egui_winit::State,
    pub(super) layout: Layout,
    /// Whether the surface can be copied from (needed to record the window).
    pub(super) can_capture: bool,
    pub(super) capture: Option<FrameCapture>,
    /// The surface must be configured again before the next frame is acquired (it was
    /// suboptimal: reconfiguring while that frame was held is not allowed).
    pub(super) needs_configure: bool,
    /// The format the frame is drawn in: the surface's own, or, where the surface offers no
    /// sRGB format (a browser's WebGPU canvas: `bgra8unorm`), its sRGB view, so that the
    /// colours are those of the native window.
    pub(super) view_format: wgpu::TextureFormat,
}

impl WindowApp {
    /// The window: natively a window of its own, in a page its canvas.
    pub(super) fn create_window(
        &self,
        event_loop: &ActiveEventLoop,
    ) -> Result<Arc<Window>, WindowError> {
        let attributes = crate::platform::window_attributes(
            Window::default_attributes().with_title(WINDOW_TITLE),
            self.size,
        );
        let window = event_loop
            .create_window(attributes)
            .map_err(|e| WindowError::Graphics(e.to_string()))?;
        Ok(Arc::new(window))
    }
}

impl Graphics {
    /// The GPU, the surface on `window`, the renderer and egui for it. Laid out for an empty
    /// state: the window lays it out for its own ([`frame::layout_scaled`]) once it is here.
    pub(super) async fn connect(
        window: Arc<Window>,
        display: OwnedDisplayHandle,
        preference: BackendPreference,
        verbose: bool,
    ) -> Result<Graphics, WindowError> {
        let mut desc = wgpu::InstanceDescriptor::new_with_display_handle(Box::new(display));
        desc.backends = preference.instance_backends();
        let instance = crate::platform::instance(desc).await;
        let surface = instance
            .create_surface(window.clone())
            .map_err(|e| WindowError::Graphics(e.to_string()))?;
        let gpu = GpuContext::with_instance(instance, preference, Some(&surface))
            .await
            .map_err(|e| WindowError::Graphics(e.to_string()))?;
        if verbose {
            crate::platform::log(&format!("adapter {}", gpu.describe()));
        }
        let caps = surface.get_capabilities(&gpu.adapter);
        let format = caps
            .formats
            .iter()
            .copied()
            .find(|f| f.is_srgb())
            .or(caps.formats.first().copied())
            .ok_or_else(|| {
                WindowError::Graphics("the adapter cannot present to this window".into())
            })?;
        let view_format = format.add_srgb_suffix();
        let mut usage = wgpu::TextureUsages::RENDER_ATTACHMENT;
        if caps.usages.contains(wgpu::TextureUsages::COPY_DST) {
            usage |= wgpu::TextureUsages::COPY_DST;
        }
        let can_capture = crate::platform::READS_FRAMES_BACK
            && caps.usages.contains(wgpu::TextureUsages::COPY_SRC)
            && FrameCapture::supports(format);
        if can_capture {
            usage |= wgpu::TextureUsages::COPY_SRC;
        }
        let size = surface_size(window.inner_size(), gpu.max_texture_side());
        let config = wgpu::SurfaceConfiguration {
            usage,
            format,
            color_space: Default::default(),
            width: size[0].max(1),
            height: size[1].max(1),
            present_mode: wgpu::PresentMode::AutoVsync,
            desired_maximum_frame_latency: 2,
            alpha_mode: caps
                .alpha_modes
                .first()
                .copied()
                .unwrap_or(wgpu::CompositeAlphaMode::Auto),
            view_formats: if view_format == format {
                vec![]
            } else {
                vec![view_format]
            },
        };
        let configured = size[0] > 0 && size[1] > 0;
        if configured {
            surface.configure(&gpu.device, &config);
        }
        let mut renderer =
            Renderer::new(&gpu, view_format).map_err(|e| WindowError::Graphics(e.to_string()))?;
        // Drafts only where shading costs CPU time: a GPU draws the fields in full in a
        // fraction of a frame. Without them every frame of a dragged design slider draws the
        // fields in full: slower, the same pictures; not a reason to give up the window.
        if gpu.rasterises_on_the_cpu()
            && let Err(e) = renderer.set_drafts(&gpu, true)
        {
            crate::platform::log(&format!("fields are drawn in full while they change ({e})"));
        }
        let egui_layer = EguiLayer::new(&gpu, view_format);
        let egui_ctx = egui::Context::default();
        crate::app::ui::install_fonts(&egui_ctx);
        let egui_state = egui_winit::State::new(
            egui_ctx.clone(),
            egui::ViewportId::ROOT,
            &window,
            Some(window.scale_factor() as f32),
            None,
            Some(gpu.max_texture_side() as usize),
        );
        let layout = Layout::full(config.width, config.height, false);
        Ok(Graphics {
            window,
            surface,
            config,
            gpu,
            renderer,
            egui_layer,
            egui_ctx,
            egui_state,
            layout,
            can_capture,
            capture: None,
            needs_configure: !configured,
            view_format,
        })
    }

    /// A view of `texture` (the surface's) in [`Graphics::view_format`].
    pub(super) fn frame_view(&self, texture: &wgpu::Texture) -> wgpu::TextureView {
        texture.create_view(&wgpu::TextureViewDescriptor {
            format: Some(self.view_format),
            ..Default::default()
        })
    }
}

/// Whether the pointer at `pos` (target pixels) is egui's: over the controls' area, over one
/// of egui's popups or windows, or held by an egui widget (a slider being dragged).
pub(super) fn over_controls(g: &Graphics, pos: [f32; 2]) -> bool {
    let ppp = g.layout.pixels_per_point.max(0.01);
    let at = egui::pos2(pos[0] / ppp, pos[1] / ppp);
    g.egui_ctx.egui_is_using_pointer()
        || g.egui_ctx
            .layer_id_at(at)
            .is_some_and(|layer| layer.order != egui::Order::Background)
}

/// The surface size for a window of `size`: at most the largest texture the device accepts
/// (a window larger than that shows the frame scaled by the presentation engine).
pub(super) fn surface_size(size: winit::dpi::PhysicalSize<u32>, max_side: u32) -> [u32; 2] {
    [size.width.min(max_side), size.height.min(max_side)]
}

/// Lets wgpu destroy what was dropped (textures of a size no longer shown) and gives the
/// freed heap back to the system, so that memory returns to its level after a large window.
pub(super) fn release_freed_memory(gpu: &crate::render::GpuContext) {
    let _ = gpu.device.poll(wgpu::PollType::Poll);
    // glibc keeps freed blocks in its arenas until asked; Windows' heap and macOS's malloc
    // return large blocks (a frame's staging buffers) to the system when they are freed.
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: malloc_trim only returns free heap pages to the kernel; it has no preconditions.
    unsafe {
        libc::malloc_trim(0);
    }
}

/// The next surface texture, or `None` when this frame must be skipped (the surface is
/// reconfigured or recreated as needed, and the caller asks for another redraw).
pub(super) fn acquire(g: &mut Graphics) -> Option<wgpu::SurfaceTexture> {
    match g.surface.get_current_texture() {
        wgpu::CurrentSurfaceTexture::Success(t) => Some(t),
        wgpu::CurrentSurfaceTexture::Suboptimal(t) => {
            // Usable; reconfigure before the next frame, once this one is presented.
            g.needs_configure = true;
            Some(t)
        }
        wgpu::CurrentSurfaceTexture::Timeout | wgpu::CurrentSurfaceTexture::Occluded => None,
        wgpu::CurrentSurfaceTexture::Outdated | wgpu::CurrentSurfaceTexture::Validation => {
            g.surface.configure(&g.gpu.device, &g.config);
            None
        }
        wgpu::CurrentSurfaceTexture::Lost => {
            match g.gpu.instance.create_surface(g.window.clone()) {
                Ok(surface) => {
                    g.surface = surface;
                    g.surface.configure(&g.gpu.device, &g.config);
                }
                Err(e) => {
                    eprintln!("rprpr: the window's surface was lost and cannot be recreated: {e}")
                }
            }
            None
        }
    }
}
