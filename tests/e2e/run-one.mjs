// Runs one group of end-to-end checks against dist/, for working on it:
//   node tests/e2e/run-one.mjs shape
import { mkdir } from "node:fs/promises";
import { resolve } from "node:path";
import { serve, launch } from "./harness.mjs";
import { results } from "./checks.mjs";

const group = process.argv[2] ?? "shape";
const root = resolve(new URL("../..", import.meta.url).pathname);
const screenshots = resolve(root, "target/screenshots");
await mkdir(screenshots, { recursive: true });
const server = await serve(resolve(root, "dist"));
const browser = await launch();
const consoleErrors = [];
try {
  const module = await import(`./${group}.mjs`);
  await module[group](browser, server.url, screenshots, consoleErrors);
} finally {
  await browser.close();
  server.close();
}
if (consoleErrors.length) console.log(consoleErrors.join("\n"));
const failed = results.filter((r) => !r.ok).length;
console.log(`${group}: ${results.length - failed} passed, ${failed} failed`);
process.exit(failed === 0 && consoleErrors.length === 0 ? 0 : 1);
