//! Planning a change of assembly mode from the current state, and applying the plan as a scene.

use super::*;

impl AppState {
    /// The shown solution's assembly-mode number, 1 to 4 among the real solutions in canonical
    /// order at the current joints (as a scene's `[start] mode` counts); `None` when it is
    /// complex.
    pub fn shown_mode(&self) -> Option<usize> {
        let s = self.solutions()[self.selected];
        if !s.real {
            return None;
        }
        let [l1, l2] = self.joints();
        let canonical = crate::model::fk::solve(&self.design, l1, l2).solutions;
        let k = assembly::nearest(&canonical, s.y.re, s.phi.re);
        crate::plan::real_indices(&canonical)
            .iter()
            .position(|&i| i == k)
            .map(|m| m + 1)
    }

    /// What planning from the shown assembly mode to real mode `to_mode` (1..=4) at the
    /// current joints needs, or why it cannot start (the shown solution is complex). The
    /// planning itself ([`PlanRequest::plan`]) may run on another thread.
    pub fn plan_request(
        &self,
        to_mode: usize,
        via: crate::plan::Via,
    ) -> Result<PlanRequest, String> {
        if !self.selected_is_real() {
            return Err(
                "the shown solution is complex: show a real assembly mode (1 to 4) to plan from"
                    .into(),
            );
        }
        let from = self
            .shown_mode()
            .ok_or("the shown solution is not one of the real assembly modes here")?;
        Ok(PlanRequest {
            design: self.design,
            start: self.joints(),
            from,
            to: to_mode,
            via,
        })
    }

    /// Opens a verified plan's scene and starts it: a loop plays as a path, a crossing runs
    /// the dynamics. Returns what was planned, or why nothing could be.
    pub fn apply_plan(
        &mut self,
        planned: Result<crate::plan::Plan, crate::plan::PlanError>,
    ) -> Result<String, String> {
        self.apply_planned(crate::app::jobs::PlannedChange::from_plan(planned))
    }

    /// [`AppState::apply_plan`] for a plan that came back as text from the background job
    /// ([`crate::app::jobs::PLAN`]).
    pub fn apply_planned(
        &mut self,
        planned: crate::app::jobs::PlanOutcome,
    ) -> Result<String, String> {
        use crate::plan;
        let planned = planned?;
        let scene = crate::scene::parse(&planned.scene, "plan")
            .map_err(|e| format!("the plan's scene did not read back ({e}); this is a bug"))?;
        self.open_scene(&scene).map_err(|e| e.to_string())?;
        let (a, b) = (plan::mode_name(planned.from), plan::mode_name(planned.to));
        Ok(match &planned.encircled {
            Some(point) => {
                self.play_path();
                format!("{a} → {b}: encircling {point} (loop verified by the tracker)")
            }
            None => {
                self.run();
                format!("{a} → {b}: crossing the singularity (verified by simulation)")
            }
        })
    }

    /// Plans a change from the shown assembly mode to real mode `to_mode` (1..=4) at the
    /// current joints (see [`crate::plan`]) and starts it, all at once:
    /// [`AppState::plan_request`], [`PlanRequest::plan`], [`AppState::apply_plan`].
    pub fn plan_to(&mut self, to_mode: usize, via: crate::plan::Via) -> Result<String, String> {
        let request = self.plan_request(to_mode, via)?;
        self.apply_plan(request.plan())
    }
}
