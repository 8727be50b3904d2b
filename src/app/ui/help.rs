//! The help overlay (F1): every shortcut and pointer action.

use crate::app::state::AppState;
use egui::RichText;

/// The shortcuts, as shown by the help overlay (F1).
pub const SHORTCUTS: &[(&str, &str)] = &[
    ("F1", "show or hide this help"),
    ("F11", "full screen"),
    ("Ctrl +  /  Ctrl -", "larger / smaller text and lines"),
    ("Ctrl 0", "default size"),
    ("Ctrl Z", "undo the last change"),
    ("Ctrl Shift Z  or  Ctrl Y", "redo"),
    (
        "Ctrl S",
        "save the state as a scene file (File menu: where to)",
    ),
    (
        "Ctrl O",
        "open a scene file (or drop a .toml on the window)",
    ),
    ("F12  or  Ctrl Shift S", "screenshot of the window (PNG)"),
    (
        "Page Down / Page Up",
        "next / previous preset in the paper's order (a presenter's remote)",
    ),
    (
        "Space",
        "run / pause the dynamics (or play the scene's path)",
    ),
    ("→  or  .", "step one frame"),
    ("Home", "reset the simulation"),
    ("1 … 6", "show solution 1 to 6 in the robot view"),
    ("T", "dark / light theme"),
    ("P", "time plots"),
    (
        "Ctrl R",
        "start / stop recording the window (View menu: where to)",
    ),
    ("Ctrl Q", "quit"),
    (
        "drag in joint space",
        "move the joints (control tab: set the PD reference)",
    ),
    ("drag in task space", "move the pose (inverse kinematics)"),
    (
        "click a solution",
        "in the y plane or on the φ cylinder: show it",
    ),
    ("drag / scroll on the cylinder", "orbit / zoom"),
    ("drag A1 or A2", "in the robot view: move a base joint"),
];

/// Room the help window keeps free above and below its list, in points: its title bar with
/// the close button, its margins, and a gap to the window's edges.
const HELP_CHROME: f32 = 110.0;

pub(super) fn help_overlay(ctx: &egui::Context, state: &mut AppState) {
    let mut open = true;
    // On a short window (1024 x 768) the whole list is taller than the screen: it scrolls
    // inside the help window, whose title bar and close button stay in sight.
    let list_height = (ctx.content_rect().height() - HELP_CHROME).max(80.0);
    egui::Window::new(RichText::new("Shortcuts").heading().strong())
        .open(&mut open)
        .collapsible(false)
        .resizable(false)
        .anchor(egui::Align2::CENTER_CENTER, egui::vec2(0.0, 0.0))
        .show(ctx, |ui| {
            egui::ScrollArea::vertical()
                .max_height(list_height)
                .min_scrolled_height(list_height)
                .show(ui, |ui| {
                    egui::Grid::new("help-grid")
                        .num_columns(2)
                        .spacing([24.0, 8.0])
                        .show(ui, |ui| {
                            for (keys, what) in SHORTCUTS {
                                ui.label(RichText::new(*keys).strong().monospace());
                                ui.label(*what);
                                ui.end_row();
                            }
                        });
                });
        });
    if !open {
        state.show_help = false;
        state.mark_changed();
    }
}
