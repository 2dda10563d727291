//! "Copy link": the address, which always holds the current scenario, to the clipboard.

use super::persistence::current_link;
use super::state::AppState;
use leptos::prelude::*;
use wasm_bindgen::JsCast;
use wasm_bindgen_futures::JsFuture;

/// The clipboard, where the browser offers it: only to pages served over HTTPS or from this
/// computer (`navigator.clipboard` is undefined elsewhere, and calling it would throw).
fn clipboard() -> Option<web_sys::Clipboard> {
    let navigator = web_sys::window()?.navigator();
    let value = js_sys::Reflect::get(&navigator, &"clipboard".into()).ok()?;
    (!value.is_undefined() && !value.is_null()).then(|| value.unchecked_into())
}

/// A "Copy link" button with a status line, and the link itself to select by hand where the
/// browser refuses the clipboard (pages not served over HTTPS or from this computer).
#[component]
pub fn ShareControls() -> impl IntoView {
    let state = expect_context::<AppState>();
    let status = RwSignal::new(String::new());
    let shown_link = RwSignal::new(None::<String>);
    let copy = move |_| {
        let clipboard = clipboard();
        leptos::task::spawn_local(async move {
            let link = current_link(state).await;
            let copied = match clipboard {
                Some(clipboard) => JsFuture::from(clipboard.write_text(&link)).await.is_ok(),
                None => false,
            };
            if copied {
                shown_link.set(None);
                status.set(format!(
                    "Link copied ({} characters): paste it to share this rocket.",
                    link.chars().count()
                ));
            } else {
                status.set(
                    "This browser did not allow copying: select the link below and copy it.".into(),
                );
                shown_link.set(Some(link));
            }
        });
    };
    let select_all = move |ev: leptos::ev::FocusEvent| {
        let input: web_sys::HtmlInputElement = event_target(&ev);
        input.select();
    };
    view! {
        <div class="share">
            <button type="button" data-testid="copy-link" on:click=copy>"Copy link to this rocket"</button>
            <p class="status" data-testid="share-status" aria-live="polite">{status}</p>
            <Show when=move || shown_link.get().is_some()>
                <input
                    type="text"
                    readonly=true
                    class="link"
                    aria-label="Link to this rocket"
                    data-testid="share-link"
                    prop:value=move || shown_link.get().unwrap_or_default()
                    on:focus=select_all
                />
            </Show>
        </div>
    }
}
