//! What the program prints about itself on stderr: a logger for the libraries' warnings
//! (`RUST_LOG` honoured, warnings shown by default) and no false alarms from adapter probing.

/// Sets up logging and the environment of the GPU probe; call first thing in `main`, before any
/// thread starts.
pub fn init() {
    quiet_device_select();
    // Warnings by default, but not those every X server without a desktop (Xvfb) and every
    // sRGB surface produce, which are not faults: winit's missing XSETTINGS and 0 mm screen
    // size, egui-wgpu's note that the framebuffer is sRGB (rprpr draws in linear light and
    // lets the sRGB surface encode, as it intends). RUST_LOG replaces the whole filter.
    let env = env_logger::Env::default()
        .default_filter_or("warn,winit::platform_impl::linux::x11=error,egui_wgpu::renderer=error");
    // Failing only if a logger is already set (a test binary): nothing to do then.
    let _ = env_logger::Builder::from_env(env)
        .format_timestamp(None)
        .format_target(true)
        .try_init();
}

/// Mesa's Vulkan device-selection layer, loaded into every Vulkan instance, asks Wayland for
/// the display's devices and, with no `XDG_RUNTIME_DIR` (every headless machine, CI), prints
/// "error: XDG_RUNTIME_DIR is invalid or not set in the environment." for each instance,
/// although nothing is wrong. With no runtime directory there is no Wayland compositor for it
/// to ask, so the layer has nothing to add: it is turned off (`NODEVICE_SELECT=1`), unless the
/// user chose a device through it (`MESA_VK_DEVICE_SELECT`) or set the variable themselves.
fn quiet_device_select() {
    let runtime_dir_ok = std::env::var_os("XDG_RUNTIME_DIR")
        .is_some_and(|d| !d.is_empty() && std::path::Path::new(&d).is_dir());
    let user_chose = std::env::var_os("MESA_VK_DEVICE_SELECT").is_some()
        || std::env::var_os("NODEVICE_SELECT").is_some();
    if !runtime_dir_ok && !user_chose {
        // SAFETY: called from `main` before any other thread exists (see `init`), so nothing
        // reads the environment concurrently.
        unsafe { std::env::set_var("NODEVICE_SELECT", "1") };
    }
}
