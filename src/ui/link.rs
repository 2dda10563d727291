//! A scenario in a link, deflated and inflated by the browser (the Compression Streams
//! standard's `deflate-raw`, RFC 1951: the format `miniz_oxide` writes and reads natively), so
//! that the page carries no compressor of its own. The link's text is [`crate::share`]'s.

use crate::share::{
    deflated_of_fragment, fragment_of_deflated, link_json, scenario_of_inflated, stored_deflate,
    ShareError, MAX_INFLATED_BYTES,
};
use crate::sim::Scenario;
use js_sys::{Array, Uint8Array};
use wasm_bindgen::prelude::*;
use wasm_bindgen_futures::JsFuture;
use web_sys::{
    Blob, ReadableStream, ReadableStreamDefaultReader, ReadableStreamReadResult,
    ReadableWritablePair,
};

/// The format of both streams: deflate without zlib's header and checksum.
const FORMAT: &str = "deflate-raw";

#[wasm_bindgen]
extern "C" {
    /// The browser's compressor: a transform stream (its `readable` and `writable`).
    #[wasm_bindgen(extends = js_sys::Object)]
    type CompressionStream;
    #[wasm_bindgen(constructor, catch)]
    fn new(format: &str) -> Result<CompressionStream, JsValue>;

    /// The browser's decompressor: a transform stream (its `readable` and `writable`).
    #[wasm_bindgen(extends = js_sys::Object)]
    type DecompressionStream;
    #[wasm_bindgen(constructor, catch)]
    fn new(format: &str) -> Result<DecompressionStream, JsValue>;
}

/// The link fragment (without `#`) holding `scenario`.
pub async fn to_fragment(scenario: &Scenario) -> String {
    let json = link_json(scenario);
    let deflated = match CompressionStream::new(FORMAT) {
        Ok(transform) => transformed(&json, transform.unchecked_ref(), usize::MAX).await.ok(),
        Err(_) => None,
    };
    // A browser without the standard (before 2023) writes the JSON as stored blocks: a longer
    // link that every browser with the standard opens.
    fragment_of_deflated(&deflated.unwrap_or_else(|| stored_deflate(&json)))
}

/// The scenario in a link fragment (with or without its `#`).
pub async fn from_fragment(fragment: &str) -> Result<Scenario, ShareError> {
    let deflated = deflated_of_fragment(fragment)?;
    let transform = DecompressionStream::new(FORMAT).map_err(|_| ShareError::Unsupported)?;
    let json = transformed(&deflated, transform.unchecked_ref(), MAX_INFLATED_BYTES)
        .await
        .map_err(|_| ShareError::Damaged)?;
    scenario_of_inflated(json)
}

/// `bytes` through `transform`, refused (and the stream cancelled) past `limit` bytes out, so
/// that an edited link cannot make the page inflate a bomb.
async fn transformed(
    bytes: &[u8],
    transform: &ReadableWritablePair,
    limit: usize,
) -> Result<Vec<u8>, JsValue> {
    let parts = Array::of1(&Uint8Array::from(bytes));
    let source: ReadableStream = Blob::new_with_u8_array_sequence(&parts)?.stream();
    let reader: ReadableStreamDefaultReader =
        source.pipe_through(transform).get_reader().unchecked_into();
    let mut out = Vec::new();
    loop {
        let result: ReadableStreamReadResult =
            JsFuture::from(reader.read()).await?.unchecked_into();
        if result.get_done().unwrap_or(true) {
            return Ok(out);
        }
        let chunk: Uint8Array = result.get_value().unchecked_into();
        let start = out.len();
        if chunk.length() as usize > limit.saturating_sub(start) {
            let _ = reader.cancel();
            return Err(JsValue::NULL);
        }
        out.resize(start + chunk.length() as usize, 0);
        chunk.copy_to(&mut out[start..]);
    }
}
