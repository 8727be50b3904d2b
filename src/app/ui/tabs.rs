//! The Kinematics, Geometry and Control tabs (paper p3): joint lengths, the design, the
//! dynamics parameters and the reference.

use crate::app::state::{AppState, Tab};
use crate::model::limits::{self, Range};
use crate::model::{Design, singular};
use egui::RichText;

pub(super) fn tabs(ui: &mut egui::Ui, state: &mut AppState) {
    ui.horizontal_wrapped(|ui| {
        for (tab, label) in [
            (Tab::Kinematics, "Kinematics"),
            (Tab::Geometry, "Geometry"),
            (Tab::Control, "Control"),
        ] {
            if ui
                .selectable_label(state.tab == tab, RichText::new(label).strong())
                .clicked()
                && state.tab != tab
            {
                state.tab = tab;
                state.mark_changed();
            }
        }
    });
}

/// A slider with a number box for a length in metres; returns the new value when it changed.
pub(super) fn length_row(
    ui: &mut egui::Ui,
    label: &str,
    value: f64,
    range: std::ops::RangeInclusive<f64>,
) -> Option<f64> {
    let mut v = value;
    let changed = ui
        .horizontal(|ui| {
            ui.label(RichText::new(label).strong());
            // Only the user's edits are clamped: a value beyond the slider's range (the joint
            // point dragged far out) stays as it is, so the number box reads the same as the
            // views.
            let slider = ui.add(
                egui::Slider::new(&mut v, range)
                    .clamping(egui::SliderClamping::Edits)
                    .show_value(false),
            );
            let number = ui.add(
                egui::DragValue::new(&mut v)
                    .speed(0.002)
                    .max_decimals(4)
                    .suffix(" m"),
            );
            slider.changed() || number.changed()
        })
        .inner;
    (changed && v.is_finite()).then_some(v)
}

pub(super) fn kinematics_tab(ui: &mut egui::Ui, state: &mut AppState) {
    let [l1, l2] = state.joints();
    let top = 3.0 * state.design().scale() + 1.0;
    if let Some(v) = length_row(ui, "l1", l1, 0.0..=top) {
        state.set_joints(v, l2);
    }
    if let Some(v) = length_row(ui, "l2", l2, 0.0..=top) {
        state.set_joints(l1, v);
    }
    ui.add_space(6.0);
    let real = state.real_count();
    if real == 0 {
        ui.colored_label(
            ui.visuals().warn_fg_color,
            RichText::new(
                "No real solution: outside R4 the robot cannot be assembled with these lengths.",
            )
            .strong(),
        );
    } else {
        ui.label(format!("{real} real assembly modes; 2 complex solutions."));
    }
    let k = state.selected();
    let s = state.solutions()[k];
    ui.label(format!(
        // No-break spaces keep each value with its unit on one line when the label wraps.
        "Shown: solution {} ({}), y\u{a0}=\u{a0}{:.4}\u{a0}m, φ\u{a0}=\u{a0}{:.4}\u{a0}rad",
        k + 1,
        if s.real { "real" } else { "complex" },
        s.y.re,
        s.phi.re
    ));
    ui.horizontal_wrapped(|ui| {
        ui.label("Show:");
        for i in 0..6 {
            let label = RichText::new(format!("{}", i + 1)).strong();
            if ui.selectable_label(k == i, label).clicked() {
                state.select(i);
            }
        }
    });
    if let Some(name) = state.scene_name.clone() {
        ui.add_space(6.0);
        ui.horizontal_wrapped(|ui| {
            ui.label(format!("Scene: {name}"));
            let label = if state.is_playing() {
                "Stop"
            } else {
                "Play path"
            };
            if ui.button(label).on_hover_text("Space").clicked() {
                if state.is_playing() {
                    state.reset();
                } else {
                    state.play_path();
                }
            }
        });
    }
    crate::app::plan_panel::plan_controls(ui, state);
}

pub(super) fn geometry_tab(ui: &mut egui::Ui, state: &mut AppState) {
    let d = state.design();
    let mut next = d;
    let rows: [(&str, &mut f64, std::ops::RangeInclusive<f64>); 4] = [
        ("a1", &mut next.a1, -2.0..=2.0),
        ("a2", &mut next.a2, -2.0..=2.0),
        ("b1", &mut next.b1, 0.02..=2.0),
        ("b2", &mut next.b2, 0.02..=2.0),
    ];
    let mut changed = false;
    for (label, slot, range) in rows {
        if let Some(v) = length_row(ui, label, *slot, range) {
            *slot = v;
            changed = true;
        }
    }
    if changed {
        match Design::new(next.a1, next.a2, next.b1, next.b2) {
            Ok(valid) => {
                state.checkpoint();
                state.set_design(valid);
            }
            Err(e) => {
                ui.colored_label(ui.visuals().error_fg_color, e.to_string());
            }
        }
    }
    ui.add_space(6.0);
    for (name, q) in [
        ("λ₀", singular::lambda_0(&state.design())),
        ("λπ", singular::lambda_pi(&state.design())),
    ] {
        let verdict = if q.enclosable {
            "inside R4: can be encircled"
        } else {
            "on the curve: cannot be encircled"
        };
        ui.label(format!("{name} = ({:.3}, {:.3}) m, {verdict}", q.l1, q.l2));
    }
}

pub(super) fn control_tab(ui: &mut egui::Ui, state: &mut AppState) {
    ui.label(RichText::new("Click in joint space to set the PD reference.").weak());
    // Run, Step, Reset and the running time with the assembly mode first: on a small window
    // (or a large UI scale) the parameters below scroll, and these must stay in view.
    run_controls(ui, state);
    ui.separator();
    let mut p = state.params;
    let mut gravity_on = p.gravity > 0.0;
    let mut changed = false;
    egui::Grid::new("control-grid")
        .num_columns(2)
        .spacing([12.0, 6.0])
        .show(ui, |ui| {
            // Each box edits within the valid range of its input (the same ranges as the
            // scene files', docs/ranges.md), and says it on hover.
            let mut row =
                |ui: &mut egui::Ui, label: &str, value: &mut f64, speed: f64, r: Range| {
                    ui.label(label);
                    changed |= ui
                        .add(
                            egui::DragValue::new(value)
                                .speed(speed)
                                .range(r.min..=r.max)
                                .clamp_existing_to_range(false)
                                .suffix(format!(" {}", r.unit)),
                        )
                        .on_hover_text(format!(
                            "{} to {} {}",
                            limits::show(r.min),
                            limits::show(r.max),
                            r.unit
                        ))
                        .changed();
                    ui.end_row();
                };
            row(ui, "mass", &mut p.mass, 0.01, limits::MASS);
            row(
                ui,
                "slider mass",
                &mut p.slider_mass,
                0.01,
                limits::SLIDER_MASS,
            );
            row(ui, "friction", &mut p.friction, 0.05, limits::FRICTION);
            row(ui, "kp", &mut p.kp, 5.0, limits::KP);
            row(ui, "kd", &mut p.kd, 0.5, limits::KD);
            ui.label("gravity");
            changed |= ui.checkbox(&mut gravity_on, "9.81 m/s²").changed();
            ui.end_row();
        });
    if changed {
        p.gravity = if gravity_on { 9.81 } else { 0.0 };
        if let Ok(valid) = p.validated() {
            state.checkpoint();
            state.params = valid;
            state.mark_changed();
        }
    }
    let [r1, r2] = state.reference();
    let lengths = limits::lengths(state.design().scale());
    ui.horizontal(|ui| {
        ui.label("reference");
        let (mut a, mut b) = (r1, r2);
        let ca = ui
            .add(
                egui::DragValue::new(&mut a)
                    .speed(0.002)
                    .range(lengths.min..=lengths.max)
                    .clamp_existing_to_range(false)
                    .suffix(" m"),
            )
            .changed();
        let cb = ui
            .add(
                egui::DragValue::new(&mut b)
                    .speed(0.002)
                    .range(lengths.min..=lengths.max)
                    .clamp_existing_to_range(false)
                    .suffix(" m"),
            )
            .changed();
        if ca || cb {
            state.set_reference(a, b);
        }
    });
}

/// The Run (Pause), Step and Reset buttons and the simulation's status line: its time and
/// whether the assembly mode has changed.
fn run_controls(ui: &mut egui::Ui, state: &mut AppState) {
    ui.horizontal(|ui| {
        let run_label = if state.is_running() { "Pause" } else { "Run" };
        if ui
            .button(RichText::new(run_label).strong())
            .on_hover_text("Space")
            .clicked()
        {
            if state.is_running() {
                state.pause();
            } else {
                state.run();
            }
        }
        if ui.button("Step").on_hover_text("→").clicked() {
            state.step();
        }
        if ui.button("Reset").on_hover_text("Home").clicked() {
            state.reset();
        }
    });
    match (state.time(), state.mode_changed()) {
        (Some(t), Some(changed)) => {
            let status = format!(
                "t = {t:.2} s   assembly mode {}",
                if changed { "CHANGED" } else { "unchanged" }
            );
            // The moment the demonstration is about: made to stand out from the back row.
            ui.label(if changed {
                RichText::new(status).strong()
            } else {
                RichText::new(status)
            });
        }
        _ if !state.selected_is_real() => {
            ui.colored_label(
                ui.visuals().warn_fg_color,
                "Select a real assembly mode to simulate.",
            );
        }
        _ => {
            ui.label("Not started.");
        }
    }
}
