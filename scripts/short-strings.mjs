// Part of Trunk's post-build hook (scripts/post-build, before the service worker): gives
// wasm-bindgen's JS glue a fast path for the short ASCII texts the page hands from wasm to JS
// on every slider move, and writes the glue's new digest into index.html's integrity attribute.
//
// Why: a move at the default step passes about 200 texts (colours, alignments, a chart's tick
// labels, the summary's numbers), nearly all a few ASCII bytes. wasm-bindgen 0.2.130 decodes
// each with TextDecoder on a fresh Uint8Array view of the memory; for such texts the call and
// the view cost more than the text, and their garbage showed in the redraw's p95 (six runs of
// 200 moves each way, interleaved, on the development machine; the README's performance
// section has the numbers). Reading the bytes one by one gives the same string (an ASCII
// byte is the UTF-8 code unit it encodes), and any other byte hands the text to the decoder.
//
// The glue is replaced only where it is exactly the function below, so that a new wasm-bindgen
// whose glue differs fails the build here (update FROM, or drop this hook) rather than ship
// unpatched or half-patched. The fast path is checked against TextDecoder first, every build.
//
// The file keeps Trunk's name: the name's hash is of wasm-bindgen's output, which is the same
// for the same input, and the patched glue behaves the same as the one it replaces.
import { readFileSync, readdirSync, writeFileSync } from "node:fs";
import { createHash } from "node:crypto";
import { join } from "node:path";

const FROM = `function getStringFromWasm0(ptr, len) {
    ptr = ptr >>> 0;
    return decodeText(getUint8ArrayMemory0().subarray(ptr, ptr + len));
}`;

/** Longest text read byte by byte; a longer one goes to TextDecoder, which is then faster. */
const SHORT_TEXT_BYTES = 32;

const TO = `function getStringFromWasm0(ptr, len) {
    ptr = ptr >>> 0;
    const memory = getUint8ArrayMemory0();
    // Short ASCII text byte by byte (scripts/short-strings.mjs says why); anything else decoded.
    if (len <= ${SHORT_TEXT_BYTES}) {
        let text = "";
        for (let i = ptr, end = ptr + len; i < end; i++) {
            const byte = memory[i];
            if (byte > 0x7f) return decodeText(memory.subarray(ptr, ptr + len));
            text += String.fromCharCode(byte);
        }
        return text;
    }
    return decodeText(memory.subarray(ptr, ptr + len));
}`;

/** Checks `TO` against TextDecoder on every single byte and on texts of up to 40 bytes. */
function selfTest() {
  const decoder = new TextDecoder("utf-8", { ignoreBOM: true });
  const memory = new Uint8Array(256);
  const getStringFromWasm0 = new Function(
    "getUint8ArrayMemory0",
    "decodeText",
    `${TO}\nreturn getStringFromWasm0;`,
  )(() => memory, (bytes) => decoder.decode(bytes));
  const samples = ["", "0", "rgba(71,85,105,1)", "normal 13px sans-serif", " Burnout", "m/s²", "–", "≈ 40 km", "a€b", "\u0000x"];
  for (let byte = 0; byte < 256; byte++) samples.push(String.fromCharCode(byte));
  let seed = 12345;
  const random = () => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
  for (let i = 0; i < 2000; i++) {
    const length = Math.floor(random() * 40);
    const ascii = random() < 0.8;
    samples.push(Array.from({ length }, () => String.fromCharCode(ascii ? Math.floor(random() * 128) : 32 + Math.floor(random() * 0x2fff))).join(""));
  }
  const encoder = new TextEncoder();
  for (const text of samples) {
    const bytes = encoder.encode(text);
    for (const at of [0, 7]) {
      memory.fill(0xff);
      memory.set(bytes, at);
      const fast = getStringFromWasm0(at, bytes.length);
      const decoded = decoder.decode(memory.subarray(at, at + bytes.length));
      if (fast !== decoded) throw new Error(`short-strings: ${JSON.stringify(fast)} != ${JSON.stringify(decoded)}`);
    }
  }
  // Invalid UTF-8 goes to the decoder too, so it is replaced as before.
  memory.set([0x41, 0xc3], 0);
  if (getStringFromWasm0(0, 2) !== decoder.decode(memory.subarray(0, 2))) throw new Error("short-strings: invalid UTF-8");
}

function integrity(bytes) {
  return `sha384-${createHash("sha384").update(bytes).digest("base64")}`;
}

selfTest();
const staging = process.env.TRUNK_STAGING_DIR;
if (!staging) throw new Error("short-strings: run by Trunk (TRUNK_STAGING_DIR is not set)");
const glue = readdirSync(staging).filter((name) => name.endsWith(".js") && name !== "sw.js");
if (glue.length !== 1) throw new Error(`short-strings: expected one glue file in ${staging}, found ${glue.join(", ") || "none"}`);
const path = join(staging, glue[0]);
const before = readFileSync(path, "utf8");
const count = before.split(FROM).length - 1;
if (count !== 1) {
  throw new Error(`short-strings: ${glue[0]} has ${count} copies of wasm-bindgen 0.2.130's getStringFromWasm0; update FROM in scripts/short-strings.mjs for this wasm-bindgen`);
}
const after = before.replace(FROM, TO);
writeFileSync(path, after);
const indexPath = join(staging, "index.html");
const index = readFileSync(indexPath, "utf8");
const old = integrity(Buffer.from(before));
if (index.includes(old)) {
  writeFileSync(indexPath, index.split(old).join(integrity(Buffer.from(after))));
} else if (index.includes("integrity=")) {
  // Trunk gives every file an integrity attribute or none: one that is not the glue's digest
  // would make the page refuse the patched file.
  throw new Error(`short-strings: index.html has no integrity attribute with ${glue[0]}'s sha384`);
}
console.log(`short-strings: ${glue[0]} reads short ASCII texts byte by byte`);
