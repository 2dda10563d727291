// Offline after the first visit: the service worker (static/sw.js, written into
// dist/ with the build's files by scripts/service-worker) caches the build on the first visit;
// with the network gone a reload draws the charts; a new build deployed is announced and taken
// on request; the manifest makes the page installable.
import { cp, mkdtemp, readdir, readFile, rm, writeFile } from "node:fs/promises";
import { tmpdir } from "node:os";
import { join, resolve } from "node:path";
import { check, assert } from "./checks.mjs";
import { chartPixels, launchWithProfile, waitForRenders } from "./harness.mjs";

/** The cache's entries as paths, once the worker controls the page. */
async function cachedPaths(page) {
  await page.waitForFunction(() => navigator.serviceWorker.controller !== null, null, { timeout: 30000 });
  return page.evaluate(async () => {
    const names = (await caches.keys()).filter((name) => name.startsWith("rocket-sim-"));
    const paths = [];
    for (const name of names) {
      for (const request of await (await caches.open(name)).keys()) paths.push(new URL(request.url).pathname);
    }
    return { names, paths };
  });
}

/** Every chart drawn, with ink on it. */
async function chartsDrawn(page) {
  await waitForRenders(page, 1);
  const charts = await chartPixels(page);
  assert(charts.every((c) => c.inked > 1000), `charts not drawn: ${JSON.stringify(charts)}`);
  assert(await page.locator("#fatal-error").isHidden(), "the fatal-error banner shows");
}

export async function offline(browser, server, root, screenshots, consoleErrors) {
  const dist = resolve(root, "dist");
  const context = await browser.newContext({ viewport: { width: 1366, height: 768 } });
  const page = await context.newPage();
  // Failed requests while offline are the browser's own console messages; errors of the page
  // are not expected.
  page.on("pageerror", (error) => consoleErrors.push(String(error)));
  const next = await mkdtemp(join(tmpdir(), "rocket-sim-next-"));
  try {
    await check("the first visit keeps an offline copy of every file of the build", async () => {
      await page.goto(server.url);
      await chartsDrawn(page);
      const { names, paths } = await cachedPaths(page);
      assert(names.length === 1, `caches: ${names}`);
      const files = (await readdir(dist)).filter((f) => f !== "sw.js" && f !== "index.html");
      const missing = ["/", ...files.map((f) => `/${f}`)].filter((p) => !paths.includes(p));
      assert(missing.length === 0, `not cached: ${missing} (cached: ${paths})`);
      assert(files.some((f) => f.endsWith(".wasm")) && files.includes("manifest.webmanifest"), `files: ${files}`);
    });

    await check("offline, a reload draws the charts from the offline copy", async () => {
      server.setOffline(true);
      await context.setOffline(true);
      const failed = await page.evaluate(() => fetch("./missing-file").then(() => false, () => true));
      assert(failed, "the network still answers");
      await page.reload();
      await chartsDrawn(page);
    });

    await check("a new build deployed is announced and taken on request", async () => {
      // The next build: another version of the worker and a marked page.
      await cp(dist, next, { recursive: true });
      const sw = await readFile(join(next, "sw.js"), "utf8");
      const version = /const VERSION = "([^"]+)"/.exec(sw)[1];
      await writeFile(join(next, "sw.js"), sw.replace(version, `${version}-next`));
      const html = await readFile(join(next, "index.html"), "utf8");
      await writeFile(join(next, "index.html"), html.replace("<head>", '<head><meta name="build" content="next">'));
      server.setDir(next);
      server.setOffline(false);
      await context.setOffline(false);
      await page.reload();
      await chartsDrawn(page);
      const banner = page.locator("#update-ready");
      await banner.waitFor({ state: "visible", timeout: 30000 });
      assert((await banner.innerText()).includes("newer version"), await banner.innerText());
      await page.screenshot({ path: join(screenshots, "update-ready.png") });
      assert((await page.locator('meta[name="build"]').count()) === 0, "the new page showed before it was asked for");
      await page.getByRole("button", { name: "Reload to update" }).click();
      await page.waitForFunction(() => document.querySelector('meta[name="build"]')?.content === "next", null, { timeout: 30000 });
      await chartsDrawn(page);
      const { names } = await cachedPaths(page);
      assert(names.length === 1 && names[0].endsWith("-next"), `caches after the update: ${names}`);
      assert(await banner.isHidden(), "the banner still shows after the update");
    });

    await check("the page is installable (Chromium's own criteria: manifest, icon, worker)", async () => {
      // In a browser with a profile: the test's other contexts are incognito, where Chromium
      // reports only that.
      const profile = await mkdtemp(join(tmpdir(), "rocket-sim-profile-"));
      const installed = await launchWithProfile(profile, { viewport: { width: 1366, height: 768 } });
      try {
        const app = await installed.newPage();
        await app.goto(server.url);
        await chartsDrawn(app);
        await cachedPaths(app);
        const cdp = await installed.newCDPSession(app);
        const { installabilityErrors } = await cdp.send("Page.getInstallabilityErrors");
        assert(installabilityErrors.length === 0, `installability errors: ${JSON.stringify(installabilityErrors)}`);
        const manifest = await cdp.send("Page.getAppManifest");
        assert(manifest.errors.length === 0, `manifest errors: ${JSON.stringify(manifest.errors)}`);
        assert(JSON.parse(manifest.data).name === "Rocket flight simulator", manifest.data);
      } finally {
        await installed.close();
        await rm(profile, { recursive: true, force: true });
      }
    });
  } finally {
    server.setDir(dist);
    server.setOffline(false);
    await context.close();
    await rm(next, { recursive: true, force: true });
  }
}
