// Part of Trunk's post-build hook (scripts/post-build, before the service worker): gives
// wasm-bindgen's JS glue a fast path for the short ASCII texts the page hands from wasm to JS
// on every slider move, and writes the glue's new digest into index.html's integrity attribute.
//
// Why: a move at the default step passes about 200 texts (colours, alignments, a chart's tick
// labels, the summary's numbers), nearly all a few ASCII bytes. wasm-bindgen 0.2.130 decodes
// each with TextDecoder on a fresh Uint8Array view of the memory; for such texts the call and
// the view cost more than the text, and their garbage showed in the redraw's p95 (nine rounds
// of 200 moves each way, interleaved, on the development machine; docs/performance.md has
// the numbers). Reading the bytes one by one gives the same string (an ASCII
// byte is the UTF-8 code unit it encodes), and any other byte hands the text to the decoder.
//
// The glue is replaced only where it is exactly the function below, so that a wasm-bindgen
// whose function differs fails the build here (update FROM, or drop this hook) rather than
// ship unpatched or half-patched. The fast path is checked against TextDecoder first, every
// build.
//
// The glue ships without its comments (wasm-bindgen's JSDoc and line comments, 0.7 KB of the
// gzipped bundle): they are for readers of the generated file, not for the browser. Only whole
// comment lines go, and the result must still parse (node --check), or the build fails here.
//
// The patched file gets a name of its own: Trunk's hash in the name is of cargo's wasm, not of
// the glue, so a change here alone would otherwise ship other bytes under a name a browser or
// proxy may have cached, whose integrity check would then fail and stop the page.
import { readFileSync, readdirSync, unlinkSync, writeFileSync, mkdtempSync, rmSync } from "node:fs";
import { execFileSync } from "node:child_process";
import { createHash } from "node:crypto";
import { tmpdir } from "node:os";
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

/** Checks `TO` against TextDecoder: every byte alone, texts up to 40 characters (ASCII and
 * not), invalid UTF-8, each at two offsets in a memory filled with an ASCII and a non-ASCII
 * byte, so that reading a byte too many or too few changes the result. */
function selfTest() {
  const decoder = new TextDecoder("utf-8", { ignoreBOM: true });
  const memory = new Uint8Array(256);
  const getStringFromWasm0 = new Function(
    "getUint8ArrayMemory0",
    "decodeText",
    `${TO}\nreturn getStringFromWasm0;`,
  )(() => memory, (bytes) => decoder.decode(bytes));
  const encoder = new TextEncoder();
  const texts = ["", "0", "rgba(71,85,105,1)", "normal 13px sans-serif", " Burnout", "m/s²", "–", "≈ 40 km", "a€b", "\u0000x"];
  const samples = texts.map((text) => encoder.encode(text));
  for (let byte = 0; byte < 256; byte++) samples.push(Uint8Array.of(byte));
  samples.push(Uint8Array.of(0x41, 0xc3), Uint8Array.of(0xef, 0xbb, 0xbf, 0x41));
  let seed = 12345;
  const random = () => (seed = (seed * 16807) % 2147483647) / 2147483647;
  for (let i = 0; i < 2000; i++) {
    const length = Math.floor(random() * 41);
    const ascii = random() < 0.8;
    const code = () => (ascii ? Math.floor(random() * 128) : 32 + Math.floor(random() * 0x2fff));
    samples.push(encoder.encode(Array.from({ length }, () => String.fromCharCode(code())).join("")));
  }
  for (const bytes of samples) {
    for (const fill of [0x41, 0xff]) {
      for (const at of [0, 7]) {
        memory.fill(fill);
        memory.set(bytes, at);
        const fast = getStringFromWasm0(at, bytes.length);
        const decoded = decoder.decode(memory.subarray(at, at + bytes.length));
        if (fast !== decoded) throw new Error(`short-strings: ${JSON.stringify(fast)} != ${JSON.stringify(decoded)}`);
      }
    }
  }
}

// `text` without its whole-line comments: lines that start with a line comment, and block
// comments that start a line and end one.
function withoutComments(text) {
  const kept = [];
  let inBlock = false;
  for (const line of text.split("\n")) {
    const code = line.trim();
    if (inBlock) {
      inBlock = !code.endsWith("*/");
    } else if (code.startsWith("/**")) {
      inBlock = !code.endsWith("*/");
    } else if (!code.startsWith("//")) {
      kept.push(line);
    }
  }
  return kept.join("\n");
}

/** Throws unless `text` parses as a JavaScript module. */
function checkSyntax(text) {
  const dir = mkdtempSync(join(tmpdir(), "short-strings-"));
  try {
    const file = join(dir, "glue.mjs");
    writeFileSync(file, text);
    execFileSync(process.execPath, ["--check", file], { stdio: "inherit" });
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

/** The integrity attribute's value for `bytes`: their SHA-384, base64. */
function integrity(bytes) {
  return `sha384-${createHash("sha384").update(bytes).digest("base64")}`;
}

selfTest();
const staging = process.env.TRUNK_STAGING_DIR;
if (!staging) throw new Error("short-strings: run by Trunk (TRUNK_STAGING_DIR is not set)");
const glue = readdirSync(staging).filter((name) => name.endsWith(".js") && name !== "sw.js");
if (glue.length !== 1) throw new Error(`short-strings: expected one glue file in ${staging}, found ${glue.join(", ") || "none"}`);
const path = join(staging, glue[0]);
const original = readFileSync(path);
const before = original.toString("utf8");
const parts = before.split(FROM);
if (parts.length !== 2) {
  throw new Error(`short-strings: ${glue[0]} has ${parts.length - 1} copies of wasm-bindgen 0.2.130's getStringFromWasm0; update FROM in scripts/short-strings.mjs for this wasm-bindgen`);
}
const shipped = withoutComments(parts.join(TO));
checkSyntax(shipped);
const patched = Buffer.from(shipped);
// Trunk's name with its hash (16 hex digits or fewer) replaced by the patched file's.
const digest = createHash("sha256").update(patched).digest("hex").slice(0, 16);
const name = glue[0].replace(/-[0-9a-f]{1,16}\.js$/, `-${digest}.js`);
if (name === glue[0]) throw new Error(`short-strings: ${glue[0]} has no hash in its name to replace`);
const indexPath = join(staging, "index.html");
const index = readFileSync(indexPath, "utf8");
const oldIntegrity = integrity(original);
if (index.includes("integrity=") && !index.includes(oldIntegrity)) {
  // Trunk gives every file an integrity attribute or none: one that is not the glue's digest
  // would make the page refuse the patched file.
  throw new Error(`short-strings: index.html has no integrity attribute with ${glue[0]}'s sha384`);
}
writeFileSync(join(staging, name), patched);
unlinkSync(path);
writeFileSync(indexPath, index.split(oldIntegrity).join(integrity(patched)).split(glue[0]).join(name));
console.log(`short-strings: ${name} (from ${glue[0]}) reads short ASCII texts byte by byte`);
