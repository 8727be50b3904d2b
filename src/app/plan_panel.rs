//! Controls that plan a change of assembly mode from the shown one ([`AppState::plan_to`]):
//! a goal mode and two buttons, with the planner's message or its reason for refusing.

use super::state::AppState;
use crate::plan::Via;
use egui::RichText;

/// What the controls remember between frames (kept in egui's memory).
#[derive(Debug, Clone)]
struct PlanUi {
    to: usize,
    message: Option<(bool, String)>,
}

impl Default for PlanUi {
    fn default() -> Self {
        PlanUi {
            to: 2,
            message: None,
        }
    }
}

/// "To mode" 1..4, "Encircle" and "Cross the singularity", and the outcome.
pub fn plan_controls(ui: &mut egui::Ui, state: &mut AppState) {
    let id = egui::Id::unique("rprpr-plan-controls");
    let mut memo: PlanUi = ui.data_mut(|d| d.get_temp_mut_or_default::<PlanUi>(id).clone());
    ui.add_space(6.0);
    ui.label(RichText::new("Plan a mode change").strong());
    ui.horizontal_wrapped(|ui| {
        match state.shown_mode() {
            Some(m) => ui.label(format!("From AM{m} (shown) to")),
            None => ui.label("From the shown mode to"),
        };
        egui::ComboBox::from_id_salt("rprpr-plan-to")
            .selected_text(format!("AM{}", memo.to))
            .show_ui(ui, |ui| {
                for m in 1..=4 {
                    ui.selectable_value(&mut memo.to, m, format!("AM{m}"));
                }
            });
    });
    let real = state.selected_is_real();
    let mut via = None;
    ui.horizontal_wrapped(|ui| {
        if ui
            .add_enabled(real, egui::Button::new("Encircle"))
            .on_hover_text("A loop inside R4 around the quadruple point that swaps the modes")
            .clicked()
        {
            via = Some(Via::Encircle);
        }
        if ui
            .add_enabled(real, egui::Button::new("Cross the singularity"))
            .on_hover_text("A PD reference reflected at the singularity curve (paper Fig. 8)")
            .clicked()
        {
            via = Some(Via::Cross);
        }
    });
    if let Some(via) = via {
        memo.message = Some(match state.plan_to(memo.to, via) {
            Ok(m) => (true, m),
            Err(e) => (false, e),
        });
    }
    match &memo.message {
        Some((true, m)) => {
            ui.label(m);
        }
        Some((false, e)) => {
            ui.colored_label(ui.visuals().warn_fg_color, e);
        }
        None if !real => {
            ui.label("Show a real assembly mode to plan from it.");
        }
        None => {}
    }
    ui.data_mut(|d| d.insert_temp(id, memo));
}
