//! Folded areas whose content is built the first time they are opened.
//!
//! A closed `<details>` shows nothing, yet its content, built with the page, costs the page's
//! start (the first chart would wait for every folded area's markup and code) and, for
//! content that follows the rocket, work on every slider tick. Built on the first opening
//! instead, and kept from then on (its settings, results and running work stay when it is
//! closed again).

use leptos::prelude::*;
use leptos::reactive::owner::Owner;
use leptos::tachys::view::{Mountable, Render};
use web_sys::HtmlDetailsElement;

/// Whether a folded area's content has been built yet, and the owner it is built under (the
/// component's, so that it is cleaned up with it).
#[derive(Clone)]
pub struct Unfolded {
    built: StoredValue<bool>,
    owner: Option<Owner>,
}

impl Unfolded {
    /// A folded area not opened yet, in the current component.
    pub fn new() -> Unfolded {
        Unfolded { built: StoredValue::new(false), owner: Owner::current() }
    }

    /// Notes a `toggle` event of the area's `<details>`: on the first opening, builds the
    /// content with `build` and appends it to the element (after its `<summary>`). Returns
    /// whether the area is open now.
    ///
    /// Mounted once, directly, rather than through a reactive `Option` or `<Show>`: those
    /// generate code to rebuild the whole content, which cost the bundle about 20 KB gzipped
    /// for five areas. Built untracked, so that nothing it reads while built rebuilds it.
    pub fn toggled<V: IntoView>(&self, ev: &web_sys::Event, build: impl FnOnce() -> V) -> bool {
        let details = event_target::<HtmlDetailsElement>(ev);
        let open = details.open();
        if open && !self.built.get_value() {
            self.built.set_value(true);
            let mount = || {
                let mut content = untrack(build).into_view().build();
                content.mount(&details, None);
                // The content lives as long as the page: its state is never unmounted.
                std::mem::forget(content);
            };
            match &self.owner {
                Some(owner) => owner.with(mount),
                None => mount(),
            }
        }
        open
    }
}
