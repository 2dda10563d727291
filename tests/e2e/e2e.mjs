// End-to-end test of the release build in dist/: load it in headless Chromium and use it as a
// person would. Run by scripts/check after `cargo test` (which builds rocket-sim and writes the
// generated scenarios) and `trunk build --release`.
// Prints "N passed, N failed" and exits non-zero on any failure.
import { mkdir } from "node:fs/promises";
import { resolve } from "node:path";
import { serve, launch } from "./harness.mjs";
import { check, assert, results, running } from "./checks.mjs";
import { basics } from "./basics.mjs";
import { advanced } from "./advanced.mjs";
import { state } from "./state.mjs";
import { layout } from "./layout.mjs";
import { compare } from "./compare.mjs";
import { classroom } from "./classroom.mjs";
import { tools } from "./tools.mjs";
import { offline } from "./offline.mjs";
import { shape } from "./shape.mjs";

const root = resolve(new URL("../..", import.meta.url).pathname);
const screenshots = resolve(root, "target/screenshots");
const server = await serve(resolve(root, "dist"));
const browser = await launch();
await mkdir(screenshots, { recursive: true });
/** Console errors of every page, each with the check during which it came. */
const consoleErrors = [];
consoleErrors.push = (message) => Array.prototype.push.call(consoleErrors, `[${running.name}] ${message}`);
const page = await browser.newPage({ viewport: { width: 1366, height: 768 } });
page.on("console", (msg) => msg.type() === "error" && consoleErrors.push(msg.text()));
page.on("pageerror", (error) => consoleErrors.push(String(error)));

try {
  await basics(page, server.url);
  await advanced(page);
  await state(browser, server.url, root, consoleErrors);
  await layout(browser, page, server.url, screenshots, consoleErrors);
  await compare(browser, server.url, root, screenshots, consoleErrors);
  await classroom(browser, server.url, screenshots, consoleErrors);
  await tools(browser, server.url, root, screenshots, consoleErrors);
  await shape(browser, server.url, screenshots, consoleErrors);
  await offline(browser, server, root, screenshots, consoleErrors);
  await check("no console errors", async () => {
    assert(consoleErrors.length === 0, consoleErrors.join("\n"));
  });
} finally {
  await browser.close();
  server.close();
}

const failed = results.filter((r) => !r.ok).length;
console.log(`e2e: ${results.length - failed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
