//! What one of the page's edits does to the scenario besides the change itself: the
//! dispersion's result it clears, the Cd–Mach table's shape the drag coefficient scales, the
//! typed text it makes stale, and what replacing the rocket keeps.

use crate::controls::field::with_low_speed_cd;
use crate::controls::{ControlId, Field};
use crate::sim::drag::DragModel;
use crate::sim::{DispersionRecord, Scenario};

/// The scenario an edit of `current` into `next` leaves, or `None` when it changes nothing
/// (the page then does not simulate again). A change clears the dispersion's result, which
/// was of the rocket before.
pub fn edited(current: &Scenario, mut next: Scenario) -> Option<Scenario> {
    if next == *current {
        return None;
    }
    if let Some(dispersion) = next.dispersion.as_mut() {
        dispersion.result = None;
    }
    Some(next)
}

/// The scenario with `rocket` in place of `current`'s rocket: `current`'s units, pinned
/// flights and dispersion settings stay (choosing another rocket to compare with the pinned
/// ones must not lose them), the dispersion's result goes (it was of the rocket replaced).
pub fn with_rocket(current: &Scenario, rocket: &Scenario) -> Scenario {
    let dispersion =
        current.dispersion.as_ref().map(|d| DispersionRecord { result: None, ..d.clone() });
    Scenario { units: current.units, pinned: current.pinned.clone(), dispersion, ..rocket.to_pin() }
}

/// Whether the typed text of `draft` is stale once `changed` has made the scenario `next`:
/// `next` no longer has its value (a field now set by the motor, a parachute turned off), or
/// the stages changed and it is one of a stage's boxes, whose index may now be another
/// stage's.
pub fn stale_draft(changed: ControlId, draft: ControlId, next: &Scenario) -> bool {
    draft.read(next).is_none() || (changed == ControlId::Stages && draft.stage_index().is_some())
}

/// The last Cd–Mach table set other than by the drag coefficient. The drag coefficient scales
/// it rather than the table on show, so that the shape survives a Cd of 0 and repeated
/// scaling does not drift.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct DragShape(Option<DragModel>);

impl DragShape {
    /// The shape of `scenario`'s drag: its Cd–Mach table, if it has one whose low-speed Cd is
    /// more than 0 (a table of zeros has no shape to scale).
    pub fn of(scenario: &Scenario) -> DragShape {
        let table =
            matches!(scenario.drag, DragModel::MachTable { .. }) && scenario.drag.cd_at(0.0) > 0.0;
        DragShape(table.then(|| scenario.drag.clone()))
    }

    /// Notes that `changed` made the scenario `next`: a table it set becomes the shape (the
    /// drag coefficient's own changes only scale it).
    pub fn note(&mut self, changed: ControlId, next: &Scenario) {
        if changed != ControlId::Field(Field::DragCoefficient) {
            if let DragShape(Some(table)) = DragShape::of(next) {
                self.0 = Some(table);
            }
        }
    }

    /// Sets number control `control` of `scenario` to `value`: the drag coefficient of a
    /// Cd–Mach table scales the shape; any other control writes its value.
    pub fn write(&self, control: ControlId, scenario: &mut Scenario, value: f64) {
        match (control, &self.0, &scenario.drag) {
            (
                ControlId::Field(Field::DragCoefficient),
                Some(shape),
                DragModel::MachTable { .. },
            ) => scenario.drag = with_low_speed_cd(shape, value),
            _ => control.write(scenario, value),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::dispersion::{record_of, DispersionSpec};
    use crate::edits::{add_stage, set_motor, set_parachute, set_transonic_drag};
    use crate::sim::{DispersionOutcome, MotorSpec, Spread, Units};

    const CD: ControlId = ControlId::Field(Field::DragCoefficient);

    /// `scenario` changed by `edit`, as the page's edits make it.
    fn with(scenario: &Scenario, edit: impl FnOnce(&mut Scenario)) -> Scenario {
        let mut next = scenario.clone();
        edit(&mut next);
        next
    }

    fn with_result() -> Scenario {
        let spread = Spread {
            count: 1,
            mean: 1.0,
            std_dev: 0.0,
            p5: 1.0,
            p95: 1.0,
            min: 1.0,
            max: 1.0,
            histogram: vec![1],
        };
        let outcome = DispersionOutcome {
            refused: 0,
            elapsed_s: 1.0,
            apogee_m: spread,
            flight_time_s: None,
            share_within_target: None,
            landing: None,
        };
        let record = record_of(&DispersionSpec::default(), 0.0, 10.0);
        let dispersion = Some(DispersionRecord { result: Some(outcome), ..record });
        Scenario { dispersion, ..Scenario::default() }
    }

    #[test]
    fn an_edit_clears_the_dispersions_result_and_keeps_its_settings() {
        let before = with_result();
        let after = edited(&before, with(&before, |s| Field::Thrust.write(s, 15_000.0))).unwrap();
        let (was, now) = (before.dispersion.unwrap(), after.dispersion.unwrap());
        assert_eq!(now.result, None);
        assert_eq!(now, DispersionRecord { result: None, ..was });
    }

    #[test]
    fn an_edit_that_changes_nothing_is_none_and_keeps_the_result() {
        let before = with_result();
        assert_eq!(edited(&before, with(&before, |s| Field::Thrust.write(s, 20_000.0))), None);
        assert_eq!(edited(&before, before.clone()), None);
    }

    #[test]
    fn replacing_the_rocket_keeps_units_pins_and_dispersion_settings_only() {
        let mut current = with_result();
        current.units = Units::UsCustomary;
        current.pinned = vec![Scenario::default().to_pin()];
        let c6 = crate::presets::preset("estes-c6-parachute").unwrap().scenario.clone();
        let next = with_rocket(&current, &c6);
        assert_eq!(next.units, Units::UsCustomary);
        assert_eq!(next.pinned, current.pinned);
        let settings = current.dispersion.clone().map(|d| DispersionRecord { result: None, ..d });
        assert_eq!(next.dispersion, settings, "the settings stay, the result goes");
        assert_eq!(next.to_pin(), c6.to_pin(), "the rocket is the one chosen");
        assert_eq!(next.stages, c6.stages);
        // A rocket that brings pins or a dispersion of its own does not impose them.
        let plain = with_rocket(&Scenario::default(), &current);
        assert_eq!((plain.pinned.len(), plain.dispersion, plain.units), (0, None, Units::Si));
    }

    #[test]
    fn drafts_go_stale_with_their_value_or_their_stage() {
        let mut next = Scenario::default();
        set_motor(&mut next, 0, MotorSpec::Builtin { name: "C6".into() });
        let thrust = ControlId::Field(Field::Thrust);
        assert!(stale_draft(ControlId::Motor(0), thrust, &next), "now set by the motor");
        assert!(!stale_draft(ControlId::Motor(0), ControlId::Field(Field::Area), &next));
        assert!(stale_draft(ControlId::ChuteCd, ControlId::ChuteCd, &next), "no parachute");
        set_parachute(&mut next, true);
        assert!(!stale_draft(ControlId::ChuteCd, ControlId::ChuteCd, &next));
        add_stage(&mut next);
        let dry = ControlId::StageDryMass(1);
        assert!(stale_draft(ControlId::Stages, dry, &next), "stage boxes go when stages change");
        assert!(!stale_draft(ControlId::StageDelay(1), dry, &next));
    }

    #[test]
    fn the_drag_coefficient_scales_the_tables_shape_through_zero_and_back() {
        let mut scenario = Scenario::default();
        set_transonic_drag(&mut scenario, true);
        let table = scenario.drag.clone();
        let mut shape = DragShape::default();
        shape.note(ControlId::Drag, &scenario);
        assert_eq!(shape, DragShape::of(&scenario));
        for cd in [0.0, 0.37, 0.0001, 0.29, 0.2] {
            shape.write(CD, &mut scenario, cd);
            shape.note(CD, &scenario);
            assert_eq!(scenario.drag.cd_at(0.0), cd);
        }
        assert_eq!(scenario.drag, table, "the shape came back after a Cd of 0");
        // Without the shape, a Cd of 0 would have flattened the table for good.
        let flat = DragShape::default();
        flat.write(CD, &mut scenario, 0.0);
        flat.write(CD, &mut scenario, 0.2);
        assert_ne!(scenario.drag, table);
    }

    #[test]
    fn only_a_table_set_by_another_control_becomes_the_shape() {
        let mut scenario = Scenario::default();
        set_transonic_drag(&mut scenario, true);
        let mut shape = DragShape::of(&scenario);
        let mut scaled = scenario.clone();
        shape.write(CD, &mut scaled, 0.4);
        shape.note(CD, &scaled);
        assert_eq!(shape, DragShape::of(&scenario), "scaling by the Cd keeps the shape");
        shape.note(ControlId::Field(Field::Thrust), &scaled);
        assert_eq!(shape, DragShape::of(&scaled), "another control's table is the shape");
        assert_eq!(DragShape::of(&Scenario::default()), DragShape::default());
        let mut zeros = scenario.clone();
        Field::DragCoefficient.write(&mut zeros, 0.0);
        assert_eq!(DragShape::of(&zeros), DragShape::default(), "a table of zeros has no shape");
        // A constant Cd is written as the control writes it.
        let mut constant = Scenario::default();
        shape.write(CD, &mut constant, 0.3);
        assert_eq!(constant.drag.cd_at(0.0), 0.3);
        shape.write(ControlId::Field(Field::Area), &mut constant, 0.25);
        assert_eq!(constant.area_m2, 0.25);
    }
}
