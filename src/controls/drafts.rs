//! The text typed into number boxes that is not (or not yet) the scenario's value: one entry per
//! control, kept while the box's text differs from what the value would show.
//!
//! A handful at most are ever held (one per box being edited or refused), so a vector searched
//! from the start does what a map would, and the page's bundle then needs no B-tree's code
//! (with its stable sorts made unstable, 5.3 KB of gzipped wasm in Trunk's build).

use super::control::ControlId;

/// The typed texts, by control.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Drafts {
    entries: Vec<(ControlId, String)>,
}

impl Drafts {
    /// No drafts.
    pub fn new() -> Drafts {
        Drafts::default()
    }

    /// The text typed into `control`'s box, if any.
    pub fn get(&self, control: ControlId) -> Option<&str> {
        self.entries.iter().find(|(c, _)| *c == control).map(|(_, text)| text.as_str())
    }

    /// Whether `control` has a draft.
    pub fn contains(&self, control: ControlId) -> bool {
        self.get(control).is_some()
    }

    /// Sets `control`'s draft to `text`.
    pub fn insert(&mut self, control: ControlId, text: String) {
        match self.entries.iter_mut().find(|(c, _)| *c == control) {
            Some((_, draft)) => *draft = text,
            None => self.entries.push((control, text)),
        }
    }

    /// Drops `control`'s draft.
    pub fn remove(&mut self, control: ControlId) {
        self.entries.retain(|(c, _)| *c != control);
    }

    /// Keeps only the drafts of the controls for which `keep` holds.
    pub fn retain(&mut self, mut keep: impl FnMut(ControlId) -> bool) {
        self.entries.retain(|(c, _)| keep(*c));
    }

    /// Whether `test` holds for the control of some draft.
    pub fn any(&self, mut test: impl FnMut(ControlId) -> bool) -> bool {
        self.entries.iter().any(|(c, _)| test(*c))
    }

    /// The first control, in the controls' order, whose draft `test` picks: the same control
    /// whatever order the drafts were typed in.
    pub fn first_where(&self, mut test: impl FnMut(ControlId, &str) -> bool) -> Option<ControlId> {
        self.entries.iter().filter(|(c, text)| test(*c, text)).map(|(c, _)| *c).min()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::controls::Field;

    const THRUST: ControlId = ControlId::Field(Field::Thrust);
    const DT: ControlId = ControlId::Field(Field::TimeStep);

    #[test]
    fn a_draft_is_replaced_found_and_removed_by_its_control() {
        let mut drafts = Drafts::new();
        drafts.insert(THRUST, "2".into());
        drafts.insert(DT, "x".into());
        drafts.insert(THRUST, "20".into());
        assert_eq!((drafts.get(THRUST), drafts.get(DT)), (Some("20"), Some("x")));
        drafts.remove(THRUST);
        assert!(!drafts.contains(THRUST) && drafts.contains(DT));
        drafts.retain(|c| c != DT);
        assert_eq!(drafts, Drafts::new());
    }

    #[test]
    fn the_first_draft_picked_is_in_the_controls_order_not_the_typing_order() {
        let mut typed_dt_first = Drafts::new();
        typed_dt_first.insert(DT, "a".into());
        typed_dt_first.insert(THRUST, "b".into());
        let mut typed_thrust_first = Drafts::new();
        typed_thrust_first.insert(THRUST, "b".into());
        typed_thrust_first.insert(DT, "a".into());
        let first = THRUST.min(DT);
        assert_eq!(typed_dt_first.first_where(|_, _| true), Some(first));
        assert_eq!(typed_thrust_first.first_where(|_, _| true), Some(first));
        assert_eq!(typed_dt_first.first_where(|_, text| text == "a"), Some(DT));
        assert!(typed_dt_first.any(|c| c == THRUST) && !typed_dt_first.any(|_| false));
    }
}
