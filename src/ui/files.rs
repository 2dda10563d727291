//! Reading dropped or picked files and offering downloads: the browser plumbing the advanced
//! controls need, kept out of the components.

use wasm_bindgen::JsCast;
use wasm_bindgen_futures::JsFuture;

/// Largest file the page reads, bytes: a scenario or a `.eng` file of the largest accepted
/// curve (10 000 points) is a few hundred kilobytes; a larger file is refused before it is
/// read, so that a wrong file dropped on the page cannot freeze it.
const MAX_FILE_BYTES: f64 = 1024.0 * 1024.0;

/// Reads `file` as text and passes `(name, text)` to `done` (or an error message).
pub fn read_text(
    file: web_sys::File,
    done: impl FnOnce(Result<(String, String), String>) + 'static,
) {
    let name = file.name();
    if file.size() > MAX_FILE_BYTES {
        let megabytes = crate::sim::format_number(file.size() / (1024.0 * 1024.0));
        return done(Err(format!(
            "{name} is {megabytes} MB: the page reads scenario and .eng files of up to 1 MB"
        )));
    }
    leptos::task::spawn_local(async move {
        let result = JsFuture::from(file.text()).await;
        let text = result.ok().and_then(|value| value.as_string());
        done(
            text.map(|text| (name.clone(), text))
                .ok_or_else(|| format!("{name} could not be read as text")),
        );
    });
}

/// The first file of an `<input type=file>` change event.
pub fn picked_file(event: &web_sys::Event) -> Option<web_sys::File> {
    let input = event.target()?.dyn_into::<web_sys::HtmlInputElement>().ok()?;
    input.files()?.get(0)
}

/// The first file of a drop event.
pub fn dropped_file(event: &web_sys::DragEvent) -> Option<web_sys::File> {
    event.data_transfer()?.files()?.get(0)
}

/// Offers `text` for download as `file_name`, of media type `mime` ("application/json").
pub fn download(file_name: &str, text: &str, mime: &str) -> Result<(), String> {
    let parts = js_sys::Array::of1(&wasm_bindgen::JsValue::from_str(text));
    let options = web_sys::BlobPropertyBag::new();
    options.set_type(mime);
    let blob = web_sys::Blob::new_with_str_sequence_and_options(&parts, &options)
        .map_err(|_| "no Blob")?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(|_| "no object URL")?;
    let clicked = click_link(&url, file_name);
    let _ = web_sys::Url::revoke_object_url(&url);
    clicked
}

/// Offers the address `url` (an object or data URL) for download as `file_name`.
pub fn click_link(url: &str, file_name: &str) -> Result<(), String> {
    let document = web_sys::window().and_then(|w| w.document()).ok_or("no document")?;
    let anchor: web_sys::HtmlAnchorElement = document
        .create_element("a")
        .map_err(|_| "no anchor")?
        .dyn_into()
        .map_err(|_| "no anchor")?;
    anchor.set_href(url);
    anchor.set_download(file_name);
    anchor.click();
    Ok(())
}
