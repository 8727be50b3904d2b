//! Controls that plan a change of assembly mode from the shown one: a goal mode and two
//! buttons, with the planner's message or its reason for refusing. The planning runs in the
//! background ([`AppState::plan_request`], then [`AppState::apply_planned`], through
//! [`crate::platform::spawn_job`]: natively a thread of its own, in the page a web worker), so
//! the window never freezes while a crossing is searched for (up to a second).

use super::state::AppState;
use crate::plan::Via;
use crate::platform::Task;
use egui::RichText;
use std::sync::{Arc, Mutex};

/// The plan being made (kept in egui's memory, which wants a value it can clone).
type Slot = Arc<Mutex<Option<Task<String>>>>;

/// What the controls remember between frames (kept in egui's memory).
#[derive(Debug, Clone)]
struct PlanUi {
    to: usize,
    message: Option<(bool, String)>,
    /// The message is new: scroll the controls until it shows (on a short panel it lies
    /// below the buttons, out of sight, and the click would seem to do nothing).
    reveal: bool,
    /// The plan being computed, if any.
    pending: Option<Slot>,
}

impl Default for PlanUi {
    fn default() -> Self {
        PlanUi {
            to: 2,
            message: None,
            reveal: false,
            pending: None,
        }
    }
}

/// Where the controls keep their memory.
fn memory_id() -> egui::Id {
    egui::Id::unique("rprpr-plan-controls")
}

/// Starts a plan that has finished on its thread; while one is still being computed, looks
/// again ten times a second. Called every frame, whichever tab is shown.
pub fn poll_pending(ctx: &egui::Context, state: &mut AppState) {
    let id = memory_id();
    let Some(mut memo) = ctx.data(|d| d.get_temp::<PlanUi>(id)) else {
        return;
    };
    let Some(slot) = memo.pending.clone() else {
        return;
    };
    let done = slot.lock().ok().and_then(|mut pending| {
        let task = pending.take()?;
        match task.try_take() {
            Ok(result) => Some(result),
            Err(task) => {
                *pending = Some(task);
                None
            }
        }
    });
    match done {
        // The planner panicked: the plan is lost, and the controls say so.
        Some(None) => {
            memo.pending = None;
            memo.message = Some((
                false,
                "the planner failed (a bug); nothing was changed".into(),
            ));
            memo.reveal = true;
            ctx.data_mut(|d| d.insert_temp(id, memo));
        }
        Some(Some(result)) => {
            memo.pending = None;
            memo.message = Some(
                match state.apply_planned(super::jobs::plan_outcome(&result)) {
                    Ok(m) => (true, m),
                    Err(e) => (false, e),
                },
            );
            memo.reveal = true;
            ctx.data_mut(|d| d.insert_temp(id, memo));
        }
        // Look again in a tenth of a second: soon enough that the plan seems to start at once,
        // and the window does not draw flat out (on the page, beside the worker) meanwhile.
        None => ctx.request_repaint_after(std::time::Duration::from_millis(100)),
    }
}

/// `goal` (1..=4), or the mode after it (cyclically) if it is the `shown` one.
fn goal_other_than(goal: usize, shown: Option<usize>) -> usize {
    if Some(goal) == shown {
        goal % 4 + 1
    } else {
        goal
    }
}

/// "From AMk (shown) to" a goal mode, "Encircle" and "Cross the singularity", and the outcome.
pub fn plan_controls(ui: &mut egui::Ui, state: &mut AppState) {
    let id = memory_id();
    let mut memo: PlanUi = ui.data_mut(|d| d.get_temp_mut_or_default::<PlanUi>(id).clone());
    ui.add_space(6.0);
    ui.label(RichText::new("Plan a mode change").strong());
    let shown_mode = state.shown_mode();
    // The shown mode is never its own target: the goal moves off it (to the next mode) when
    // the shown mode becomes the goal (a click on that solution), and the list leaves it out.
    memo.to = goal_other_than(memo.to, shown_mode);
    ui.horizontal_wrapped(|ui| {
        match shown_mode {
            Some(m) => ui.label(format!("From AM{m} (shown) to")),
            None => ui.label("From the shown mode to"),
        };
        egui::ComboBox::from_id_salt("rprpr-plan-to")
            .selected_text(format!("AM{}", memo.to))
            .show_ui(ui, |ui| {
                for m in (1..=4).filter(|m| Some(*m) != shown_mode) {
                    ui.selectable_value(&mut memo.to, m, format!("AM{m}"));
                }
            });
    });
    let real = state.selected_is_real() && memo.pending.is_none();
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
        match state.plan_request(memo.to, via) {
            Ok(request) => {
                let input = super::jobs::plan_input(&request);
                let task = crate::platform::spawn_job(super::jobs::PLAN, input, super::jobs::run);
                memo.pending = Some(Arc::new(Mutex::new(Some(task))));
                memo.message = Some((true, "planning ...".into()));
                ui.ctx().request_repaint();
            }
            Err(e) => memo.message = Some((false, e)),
        }
        memo.reveal = true;
    }
    let shown = match &memo.message {
        Some((true, m)) => Some(ui.label(super::ui::with_symbols(m))),
        Some((false, e)) => {
            Some(ui.colored_label(ui.visuals().warn_fg_color, super::ui::with_symbols(e)))
        }
        None if !real => {
            ui.label("Show a real assembly mode to plan from it.");
            None
        }
        None => None,
    };
    if let Some(response) = shown
        && std::mem::take(&mut memo.reveal)
    {
        response.scroll_to_me(Some(egui::Align::Max));
    }
    ui.data_mut(|d| d.insert_temp(id, memo));
}

#[cfg(test)]
mod tests {
    use super::goal_other_than;

    #[test]
    fn the_goal_is_never_the_shown_mode() {
        for shown in 1..=4 {
            for goal in 1..=4 {
                let g = goal_other_than(goal, Some(shown));
                assert_ne!(g, shown);
                assert!((1..=4).contains(&g));
                if goal != shown {
                    assert_eq!(g, goal, "a goal other than the shown mode stays");
                }
            }
            assert_eq!(goal_other_than(shown, None), shown);
        }
    }
}
