//! What the page offers for each input, as pure logic tested natively: the report's fields as
//! views over the scenario ([`field`]), every control and the members it owns ([`control`]),
//! slider scales ([`slider`]) and typed numbers ([`number`]). The components only wire these
//! to the DOM.

pub mod control;
pub mod drafts;
pub mod field;
pub mod number;
pub mod shape;
pub mod slider;

pub use control::{
    error_message, in_shown_units, member_owner, message_at, owner, shown_problem, ControlId,
};
pub use drafts::Drafts;
pub use field::{same_value, Field, Reading};
pub use number::{format_for_box, parse_number, NumberError};
pub use slider::Slider;
