//! The paper parametrisation's degree fallback: plan with `parametrisation.degrees`, and when
//! that gives no plan, with each layout of `parametrisation.fallback_degrees` in turn, each
//! from its own first seed, until one plans (`degree_choice = "first_plan"`), or plan every
//! layout and keep the plan with the shortest T (`"shortest"`).
//!
//! Why: raised degrees shorten T 1.5-2.2 x on the paper's six cases, but no single layout
//! plans all six (degrees 7/5 give no plan on cases 5 and 6, 8/5 none on 4 and 5; plan README,
//! "Fallback degrees"), and neither whether a layout plans nor the T it gives is known before
//! stage 5 has run.

use serde::{Deserialize, Serialize};

use crate::parametrisation::{DEGREES, DOF};
use crate::scenario::DegreeChoice;
use crate::{PlanError, PlanOutcome, Scenario};

/// One layout tried.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct DegreeAttempt {
    pub degrees: [usize; DOF],
    pub succeeded: bool,
    /// T of the layout's last stage result (also when it did not plan).
    pub duration_s: Option<f64>,
    pub solve_time_s: f64,
}

impl DegreeAttempt {
    pub fn of(degrees: [usize; DOF], outcome: &PlanOutcome) -> Self {
        Self {
            degrees,
            succeeded: outcome.succeeded,
            duration_s: outcome.trajectory.as_ref().map(|t| t.timing.duration_s),
            solve_time_s: outcome.solve_time_s,
        }
    }
}

/// The layouts in the order they are tried: `degrees` (the shipped ones when absent), then
/// `fallback_degrees`.
pub fn layouts(scenario: &Scenario) -> Vec<[usize; DOF]> {
    let spec = &scenario.parametrisation;
    std::iter::once(spec.degrees.unwrap_or(DEGREES))
        .chain(spec.fallback_degrees.iter().copied())
        .collect()
}

/// Plans `scenario` with its [`layouts`] in turn through `plan_one` (given the scenario with
/// that layout as its `degrees` and no fallback of its own), as its `degree_choice` says:
/// until one plans, or all of them. `attempt` judges each result ([`DegreeAttempt::of`] for a
/// [`PlanOutcome`]). Returns the chosen plan (the shortest T among those that planned with
/// `shortest`, the earlier layout on a tie), or the last layout's result when none planned,
/// with every attempt; an error (bad input, an infeasible scenario: neither depends on the
/// degrees) ends the fallback at once.
pub fn plan_with_fallback_degrees<T>(
    scenario: &Scenario,
    mut plan_one: impl FnMut(Scenario) -> Result<T, PlanError>,
    attempt: impl Fn([usize; DOF], &T) -> DegreeAttempt,
) -> Result<(T, Vec<DegreeAttempt>), PlanError> {
    let first_plan = scenario.parametrisation.degree_choice == DegreeChoice::FirstPlan;
    let mut attempts = Vec::new();
    let mut best: Option<(f64, T)> = None;
    let mut last = None;
    for degrees in layouts(scenario) {
        let mut one = scenario.clone();
        one.parametrisation.degrees = Some(degrees);
        one.parametrisation.fallback_degrees.clear();
        let result = plan_one(one)?;
        let judged = attempt(degrees, &result);
        tracing::info!(?degrees, succeeded = judged.succeeded, t = ?judged.duration_s, "degree layout tried");
        let planned = judged
            .succeeded
            .then(|| judged.duration_s.unwrap_or(f64::INFINITY));
        attempts.push(judged);
        match planned {
            Some(t) if best.as_ref().is_none_or(|(b, _)| t < *b) => best = Some((t, result)),
            Some(_) => {}
            None => last = Some(result),
        }
        if first_plan && best.is_some() {
            break;
        }
    }
    let chosen = match (best, last) {
        (Some((_, plan)), _) => plan,
        (None, Some(failed)) => failed,
        (None, None) => unreachable!("layouts() always holds the first layout"),
    };
    Ok((chosen, attempts))
}

#[cfg(test)]
mod tests {
    use super::*;

    const D7: [usize; DOF] = [7, 7, 7, 7, 7, 7, 5, 5, 5];
    const D8: [usize; DOF] = [8, 8, 8, 8, 8, 8, 5, 5, 5];

    fn scenario(degrees: Option<[usize; DOF]>, fallback: Vec<[usize; DOF]>) -> Scenario {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../assets/scenarios/case1.toml"
        );
        let mut s = Scenario::from_file(std::path::Path::new(path)).expect("case 1 loads");
        s.parametrisation.degrees = degrees;
        s.parametrisation.fallback_degrees = fallback;
        s
    }

    /// What the fallback returned over a stand-in planner, and the scenarios it was given.
    type Run = (
        Result<([usize; DOF], Vec<DegreeAttempt>), PlanError>,
        Vec<Scenario>,
    );

    /// A stand-in planner: plans exactly the layouts in `plans`, recording each call.
    fn run(s: &Scenario, plans: &[[usize; DOF]]) -> Run {
        let mut calls = Vec::new();
        let result = plan_with_fallback_degrees(
            s,
            |one| {
                calls.push(one.clone());
                Ok(one
                    .parametrisation
                    .degrees
                    .expect("every layout is explicit"))
            },
            |degrees, &planned| DegreeAttempt {
                degrees,
                succeeded: plans.contains(&planned),
                duration_s: Some(degrees[0] as f64),
                solve_time_s: 1.0,
            },
        );
        (result, calls)
    }

    #[test]
    fn layouts_are_tried_in_order_until_one_plans() {
        let s = scenario(Some(D7), vec![D8, DEGREES]);
        let (result, calls) = run(&s, &[D8, DEGREES]);
        let (last, attempts) = result.expect("no error");
        assert_eq!(last, D8, "the first layout that plans gives the result");
        assert_eq!(calls.len(), 2, "the layout after it is not tried");
        assert!(calls
            .iter()
            .all(|c| c.parametrisation.fallback_degrees.is_empty()));
        assert_eq!(
            attempts
                .iter()
                .map(|a| (a.degrees, a.succeeded))
                .collect::<Vec<_>>(),
            vec![(D7, false), (D8, true)]
        );
        // Every other field of the scenario is the caller's.
        let mut expected = s.clone();
        expected.parametrisation.degrees = Some(D8);
        expected.parametrisation.fallback_degrees.clear();
        assert_eq!(calls[1], expected);
    }

    #[test]
    fn with_no_plan_the_last_layout_is_returned_with_every_attempt() {
        let s = scenario(None, vec![D7, D8]);
        let (result, calls) = run(&s, &[]);
        let (last, attempts) = result.expect("no error");
        assert_eq!(last, D8);
        assert_eq!(calls.len(), 3);
        assert_eq!(
            attempts.iter().map(|a| a.degrees).collect::<Vec<_>>(),
            vec![DEGREES, D7, D8],
            "absent degrees are the shipped ones, tried first"
        );
        assert!(attempts.iter().all(|a| !a.succeeded));
        // The first plans: nothing else runs.
        let (result, calls) = run(&s, &[DEGREES]);
        assert_eq!(result.expect("no error").1.len(), 1);
        assert_eq!(calls.len(), 1);
    }

    /// With `shortest` every layout is planned and the plan with the lowest T is kept (here T is
    /// the layout's first degree), the earlier layout on a tie; with none planned, the last.
    #[test]
    fn shortest_plans_every_layout_and_keeps_the_lowest_t() {
        let mut s = scenario(Some(D8), vec![D7, [8, 8, 8, 8, 8, 8, 5, 5, 4], DEGREES]);
        s.parametrisation.degree_choice = DegreeChoice::Shortest;
        let d84 = [8, 8, 8, 8, 8, 8, 5, 5, 4];
        let (result, calls) = run(&s, &[D8, D7, d84]);
        let (chosen, attempts) = result.expect("no error");
        assert_eq!(calls.len(), 4, "every layout planned");
        assert_eq!(chosen, D7, "T 7 < 8");
        assert_eq!(
            attempts.iter().filter(|a| a.succeeded).count(),
            3,
            "{attempts:?}"
        );
        // A tie (D8 and d84 both T 8): the earlier layout.
        let (result, _) = run(&s, &[D8, d84]);
        assert_eq!(result.expect("no error").0, D8);
        // None plans: the last layout's result.
        let (result, _) = run(&s, &[]);
        assert_eq!(result.expect("no error").0, DEGREES);
    }

    #[test]
    fn an_error_ends_the_fallback_at_once() {
        let s = scenario(Some(D7), vec![D8]);
        let mut calls = 0;
        let result = plan_with_fallback_degrees(
            &s,
            |_| -> Result<(), PlanError> {
                calls += 1;
                Err(PlanError::Infeasible("gamma above the model's best".into()))
            },
            |degrees, _| DegreeAttempt {
                degrees,
                succeeded: false,
                duration_s: None,
                solve_time_s: 0.0,
            },
        );
        assert!(matches!(result, Err(PlanError::Infeasible(_))));
        assert_eq!(calls, 1);
    }
}
