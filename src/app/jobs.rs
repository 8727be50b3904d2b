//! Heavy work the window hands off, by name, with its input and its answer as text
//! ([`crate::platform::spawn_job`]): natively on a thread, in the page in a web worker that
//! runs a second instance of the module (and reaches [`run`] through `src/web.rs`'s
//! `run_job`). Today that is the planner, which takes up to a second.

use super::state::PlanRequest;
use crate::plan::{Method, Plan, PlanError, point_name};
use serde::{Deserialize, Serialize};

/// The planner's job: a [`PlanRequest`] as JSON in, a [`PlanOutcome`] as JSON out.
pub const PLAN: &str = "plan";

/// What a finished plan hands back to the window: enough to open and start it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlannedChange {
    /// The scene that shows the change, as a scene file's TOML (exact: floats are written so
    /// that they read back to the same value).
    pub scene: String,
    /// Start mode, 1..=4.
    pub from: usize,
    /// Goal mode, 1..=4.
    pub to: usize,
    /// The quadruple point a loop encircles ("λ0" or "λπ"); `None` for a crossing.
    pub encircled: Option<String>,
}

/// A plan, or why there is none (the planner's refusal, in words).
pub type PlanOutcome = Result<PlannedChange, String>;

impl PlannedChange {
    /// The planner's answer in the form the window applies.
    pub fn from_plan(planned: Result<Plan, PlanError>) -> PlanOutcome {
        let plan = planned.map_err(|e| e.to_string())?;
        Ok(PlannedChange {
            scene: crate::scene::to_toml(&plan.scene),
            from: plan.from,
            to: plan.to,
            encircled: match &plan.method {
                Method::Loop(l) => Some(point_name(l.point.kind).to_string()),
                Method::Cross(_) => None,
            },
        })
    }
}

/// Runs `job` on `input`, giving its answer as text. An unknown job or an input that does not
/// parse (neither can come from a person: the window writes both) answers with an error
/// outcome that says so.
pub fn run(job: &str, input: &str) -> String {
    let outcome: PlanOutcome = match job {
        PLAN => match serde_json::from_str::<PlanRequest>(input) {
            Ok(request) => PlannedChange::from_plan(request.plan()),
            Err(e) => Err(format!(
                "the planner's request did not parse ({e}); this is a bug"
            )),
        },
        other => Err(format!(
            "no background job is called {other:?}; this is a bug"
        )),
    };
    serde_json::to_string(&outcome).unwrap_or_else(|e| {
        format!(r#"{{"Err":"the planner's answer could not be written ({e}); this is a bug"}}"#)
    })
}

/// Reads [`run`]'s answer to a [`PLAN`] job.
pub fn plan_outcome(answer: &str) -> PlanOutcome {
    serde_json::from_str(answer).unwrap_or_else(|e| {
        Err(format!(
            "the planner's answer did not parse ({e}); this is a bug"
        ))
    })
}

/// The [`PLAN`] job's input for `request`.
pub fn plan_input(request: &PlanRequest) -> String {
    serde_json::to_string(request).expect("a plan request is plain numbers and names")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Design;
    use crate::plan::Via;

    fn request(to: usize, via: Via) -> PlanRequest {
        PlanRequest {
            design: Design::default(),
            start: [0.9, 0.9],
            from: 1,
            to,
            via,
        }
    }

    /// The answer through text is the plan itself: its scene reads back to the plan's scene
    /// exactly, modes and method as planned.
    #[test]
    fn a_plan_crosses_as_text_unchanged() {
        for (to, via) in [(4, Via::Encircle), (2, Via::Cross)] {
            let request = request(to, via);
            let direct = request.plan().expect("the paper's design plans this");
            let answer = run(PLAN, &plan_input(&request));
            let planned = plan_outcome(&answer).expect("planned through text");
            assert_eq!((planned.from, planned.to), (1, to));
            assert_eq!(planned.encircled.is_some(), via == Via::Encircle);
            let scene = crate::scene::parse(&planned.scene, "plan").unwrap();
            assert_eq!(
                crate::scene::to_toml(&scene),
                crate::scene::to_toml(&direct.scene)
            );
            assert_eq!(scene.start, direct.scene.start);
        }
    }

    #[test]
    fn a_refusal_crosses_as_its_reason() {
        // λπ swaps AM1 and AM4 here: a loop cannot reach AM2.
        let request = request(2, Via::Encircle);
        let reason = request.plan().unwrap_err().to_string();
        assert_eq!(plan_outcome(&run(PLAN, &plan_input(&request))), Err(reason));
    }

    #[test]
    fn bad_jobs_answer_with_a_reason() {
        let e = plan_outcome(&run("nonsense", "{}")).unwrap_err();
        assert!(
            e.contains("no background job is called \"nonsense\""),
            "{e}"
        );
        let e = plan_outcome(&run(PLAN, "not json")).unwrap_err();
        assert!(e.contains("request did not parse"), "{e}");
        let e = plan_outcome("garbage").unwrap_err();
        assert!(e.contains("answer did not parse"), "{e}");
    }
}
