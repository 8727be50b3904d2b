//! The interactive window: winit events in, the views and egui's controls out, drawn only when
//! something changed or a simulation runs. Survives resizing to zero, minimising, moving
//! between screens of different scale, and lost or outdated surfaces.

use super::egui_layer::EguiLayer;
use super::frame;
use super::input::Pointer;
use super::state::AppState;
use super::ui::WindowRequest;
use crate::render::{BackendPreference, GpuContext, Layout, Renderer};
use std::sync::Arc;
use std::time::Instant;
use winit::application::ApplicationHandler;
use winit::event::{ElementState, MouseButton, MouseScrollDelta, WindowEvent};
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop, OwnedDisplayHandle};
use winit::window::{Fullscreen, Window, WindowId};

/// Why the window could not run.
#[derive(Debug, thiserror::Error)]
pub enum WindowError {
    /// No display server to open a window on.
    #[error(
        "no display found ({0}); the interactive window needs one. Without a display, `rprpr render --out FILE.png` draws the same pictures (see `rprpr render --help`)"
    )]
    NoDisplay(String),
    /// The GPU could not be set up for the window.
    #[error("cannot draw into the window: {0}")]
    Graphics(String),
}

/// Everything that exists only while the window does.
struct Graphics {
    window: Arc<Window>,
    surface: wgpu::Surface<'static>,
    config: wgpu::SurfaceConfiguration,
    gpu: GpuContext,
    renderer: Renderer,
    egui_layer: EguiLayer,
    egui_ctx: egui::Context,
    egui_state: egui_winit::State,
    layout: Layout,
}

struct WindowApp {
    state: AppState,
    pointer: Pointer,
    graphics: Option<Graphics>,
    display: OwnedDisplayHandle,
    preference: BackendPreference,
    last_tick: Instant,
    drawn_revision: Option<u64>,
    error: Option<WindowError>,
    fullscreen: bool,
    verbose: bool,
    last_cursor: Option<[f32; 2]>,
    size: Option<[u32; 2]>,
}

/// Opens the window on `state` and runs until it is closed.
/// `size` is the initial drawing area in physical pixels (default 1600x900 logical).
pub fn run(
    state: AppState,
    preference: BackendPreference,
    size: Option<[u32; 2]>,
    verbose: bool,
) -> Result<(), WindowError> {
    let has_display = ["DISPLAY", "WAYLAND_DISPLAY"]
        .iter()
        .any(|v| std::env::var_os(v).is_some_and(|s| !s.is_empty()));
    if !has_display && cfg!(all(unix, not(target_os = "macos"))) {
        return Err(WindowError::NoDisplay(
            "DISPLAY and WAYLAND_DISPLAY are not set".into(),
        ));
    }
    let event_loop = EventLoop::new().map_err(|e| WindowError::NoDisplay(e.to_string()))?;
    let mut app = WindowApp {
        state,
        pointer: Pointer::default(),
        graphics: None,
        display: event_loop.owned_display_handle(),
        preference,
        last_tick: Instant::now(),
        drawn_revision: None,
        error: None,
        fullscreen: false,
        verbose,
        last_cursor: None,
        size,
    };
    event_loop
        .run_app(&mut app)
        .map_err(|e| WindowError::Graphics(e.to_string()))?;
    match app.error {
        Some(e) => Err(e),
        None => Ok(()),
    }
}

impl WindowApp {
    fn create_graphics(&self, event_loop: &ActiveEventLoop) -> Result<Graphics, WindowError> {
        let mut attributes = Window::default_attributes()
            .with_title("rprpr — the 2RPR-PR parallel robot")
            .with_inner_size(winit::dpi::LogicalSize::new(1600.0, 900.0))
            .with_min_inner_size(winit::dpi::LogicalSize::new(320.0, 200.0));
        if let Some([w, h]) = self.size {
            attributes = attributes.with_inner_size(winit::dpi::PhysicalSize::new(w, h));
        }
        let window = Arc::new(
            event_loop
                .create_window(attributes)
                .map_err(|e| WindowError::Graphics(e.to_string()))?,
        );
        let mut desc =
            wgpu::InstanceDescriptor::new_with_display_handle(Box::new(self.display.clone()));
        desc.backends = self.preference.instance_backends();
        let instance = wgpu::Instance::new(desc);
        let surface = instance
            .create_surface(window.clone())
            .map_err(|e| WindowError::Graphics(e.to_string()))?;
        let gpu = pollster::block_on(GpuContext::with_instance(
            instance,
            self.preference,
            Some(&surface),
        ))
        .map_err(|e| WindowError::Graphics(e.to_string()))?;
        if self.verbose {
            eprintln!("rprpr: adapter {}", gpu.describe());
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
        let mut usage = wgpu::TextureUsages::RENDER_ATTACHMENT;
        if caps.usages.contains(wgpu::TextureUsages::COPY_DST) {
            usage |= wgpu::TextureUsages::COPY_DST;
        }
        let size = window.inner_size();
        let config = wgpu::SurfaceConfiguration {
            usage,
            format,
            color_space: Default::default(),
            width: size.width.max(1),
            height: size.height.max(1),
            present_mode: wgpu::PresentMode::AutoVsync,
            desired_maximum_frame_latency: 2,
            alpha_mode: caps
                .alpha_modes
                .first()
                .copied()
                .unwrap_or(wgpu::CompositeAlphaMode::Auto),
            view_formats: vec![],
        };
        if size.width > 0 && size.height > 0 {
            surface.configure(&gpu.device, &config);
        }
        let renderer =
            Renderer::new(&gpu, format).map_err(|e| WindowError::Graphics(e.to_string()))?;
        let egui_layer = EguiLayer::new(&gpu, format);
        let egui_ctx = egui::Context::default();
        let egui_state = egui_winit::State::new(
            egui_ctx.clone(),
            egui::ViewportId::ROOT,
            &window,
            Some(window.scale_factor() as f32),
            None,
            Some(gpu.max_texture_side() as usize),
        );
        let layout = frame::layout(&self.state, config.width, config.height);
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
        })
    }

    fn redraw(&mut self, event_loop: &ActiveEventLoop) {
        let now = Instant::now();
        let dt = (now - self.last_tick).as_secs_f64();
        self.last_tick = now;
        self.state.tick(dt);
        let Some(g) = &mut self.graphics else {
            return;
        };
        let size = g.window.inner_size();
        if size.width == 0 || size.height == 0 {
            return; // minimised: nothing to draw into
        }
        if (g.config.width, g.config.height) != (size.width, size.height) {
            g.config.width = size.width;
            g.config.height = size.height;
            g.surface.configure(&g.gpu.device, &g.config);
        }
        g.layout = frame::layout(&self.state, size.width, size.height);
        let input = g.egui_state.take_egui_input(&g.window);
        let (output, requests) = frame::run_ui(&g.egui_ctx, &mut self.state, &g.layout, input);
        g.egui_layer.update_textures(&g.gpu, &output.textures_delta);
        let textures_delta = output.textures_delta.clone();
        let platform = output.platform_output.clone();
        g.egui_state.handle_platform_output(&g.window, platform);
        let repaint_soon = output
            .viewport_output
            .get(&egui::ViewportId::ROOT)
            .is_some_and(|v| v.repaint_delay.is_zero());
        for request in requests {
            match request {
                WindowRequest::ToggleFullscreen => {
                    self.fullscreen = !self.fullscreen;
                    g.window
                        .set_fullscreen(self.fullscreen.then_some(Fullscreen::Borderless(None)));
                }
                WindowRequest::Quit => event_loop.exit(),
            }
        }
        // The UI may have changed the layout (time plots, UI scale).
        g.layout = frame::layout(&self.state, size.width, size.height);
        let renderer = &g.renderer;
        g.layout
            .panels
            .retain(|(p, _)| *p == crate::render::Panel::Controls || renderer.has_view(*p));
        let Some(texture) = acquire(g) else {
            g.egui_layer.free_textures(&textures_delta);
            g.window.request_redraw();
            return;
        };
        let view = texture
            .texture
            .create_view(&wgpu::TextureViewDescriptor::default());
        let frame = self.state.frame();
        match g
            .renderer
            .render(&g.gpu, &texture.texture, &view, &frame, &g.layout)
        {
            Ok(mut encoder) => {
                let background = g.renderer.clear_colour();
                match g.layout.rect_of(crate::render::Panel::Controls) {
                    Some(rect) => g.egui_layer.paint_region(
                        &g.gpu,
                        &g.egui_ctx,
                        &mut encoder,
                        &texture.texture,
                        &view,
                        output,
                        rect,
                        background,
                    ),
                    None => g.egui_layer.paint(
                        &g.gpu,
                        &g.egui_ctx,
                        &mut encoder,
                        &view,
                        [size.width, size.height],
                        output,
                    ),
                }
                g.gpu.queue.submit([encoder.finish()]);
                g.window.pre_present_notify();
                g.gpu.queue.present(texture);
            }
            Err(e) => eprintln!("rprpr: cannot draw the frame: {e}"),
        }
        g.egui_layer.free_textures(&textures_delta);
        self.drawn_revision = Some(self.state.revision());
        if repaint_soon || self.state.is_animating() {
            g.window.request_redraw();
        }
    }

    fn pointer_position(_g: &Graphics, position: winit::dpi::PhysicalPosition<f64>) -> [f32; 2] {
        [position.x as f32, position.y as f32].map(|v| v.clamp(-1e6, 1e6))
    }
}

impl ApplicationHandler for WindowApp {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.graphics.is_some() {
            return;
        }
        match self.create_graphics(event_loop) {
            Ok(g) => {
                g.window.request_redraw();
                self.graphics = Some(g);
            }
            Err(e) => {
                self.error = Some(e);
                event_loop.exit();
            }
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _id: WindowId, event: WindowEvent) {
        let Some(g) = &mut self.graphics else {
            return;
        };
        let response = g.egui_state.on_window_event(&g.window, &event);
        let over_controls =
            g.egui_ctx.is_pointer_over_egui() || g.egui_ctx.egui_wants_pointer_input();
        let before = self.state.revision();
        match event {
            WindowEvent::CloseRequested => event_loop.exit(),
            WindowEvent::RedrawRequested => {
                self.redraw(event_loop);
                return;
            }
            WindowEvent::Resized(_) | WindowEvent::ScaleFactorChanged { .. } => {
                g.window.request_redraw()
            }
            WindowEvent::CursorMoved { position, .. } => {
                let pos = Self::pointer_position(g, position);
                self.pointer.moved(&mut self.state, &g.layout, pos);
                self.last_cursor = Some(pos);
            }
            WindowEvent::MouseInput {
                state: ElementState::Pressed,
                button: MouseButton::Left,
                ..
            } => {
                if !over_controls && let Some(pos) = self.last_cursor {
                    self.pointer.press(&mut self.state, &g.layout, pos);
                }
            }
            WindowEvent::MouseInput {
                state: ElementState::Released,
                button: MouseButton::Left,
                ..
            } => {
                self.pointer.release();
            }
            WindowEvent::MouseWheel { delta, .. } => {
                if !over_controls && let Some(pos) = self.last_cursor {
                    let lines = match delta {
                        MouseScrollDelta::LineDelta(_, y) => y,
                        MouseScrollDelta::PixelDelta(p) => (p.y / 40.0) as f32,
                    };
                    self.pointer.scroll(&mut self.state, &g.layout, pos, lines);
                }
            }
            _ => {}
        }
        if response.repaint || self.state.revision() != before {
            g.window.request_redraw();
        }
    }

    fn about_to_wait(&mut self, event_loop: &ActiveEventLoop) {
        // Idle costs nothing: wait for events unless something animates.
        let animating = self.state.is_animating();
        event_loop.set_control_flow(ControlFlow::Wait);
        if let Some(g) = &self.graphics
            && (animating || self.drawn_revision != Some(self.state.revision()))
        {
            g.window.request_redraw();
        }
    }
}

/// The next surface texture, or `None` when this frame must be skipped (the surface is
/// reconfigured or recreated as needed, and the caller asks for another redraw).
fn acquire(g: &mut Graphics) -> Option<wgpu::SurfaceTexture> {
    match g.surface.get_current_texture() {
        wgpu::CurrentSurfaceTexture::Success(t) => Some(t),
        wgpu::CurrentSurfaceTexture::Suboptimal(t) => {
            g.surface.configure(&g.gpu.device, &g.config);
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
