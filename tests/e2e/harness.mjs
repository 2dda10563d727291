// Shared by the end-to-end test and the browser benchmark: serve dist/ on loopback and drive
// Debian's Chromium with playwright-core (no browser download).
import { createServer } from "node:http";
import { readFile } from "node:fs/promises";
import { extname, join, normalize } from "node:path";
import { chromium } from "playwright-core";

const TYPES = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".wasm": "application/wasm",
  ".css": "text/css; charset=utf-8",
  ".json": "application/json",
  ".webmanifest": "application/manifest+json",
  ".svg": "image/svg+xml",
};

/**
 * Serves `dir` on 127.0.0.1 at a free port, as any static file server would. The returned
 * server can be taken offline (every request then fails, as on a dropped network) and can
 * switch to serving another directory at the same address (a new build deployed).
 */
export async function serve(dir) {
  const state = { dir, offline: false };
  const server = createServer(async (req, res) => {
    if (state.offline) {
      req.socket.destroy();
      return;
    }
    const path = normalize(decodeURIComponent(new URL(req.url, "http://x").pathname));
    const file = join(state.dir, path.endsWith("/") ? join(path, "index.html") : path);
    if (!file.startsWith(state.dir)) {
      res.writeHead(403).end();
      return;
    }
    try {
      const body = await readFile(file);
      res.writeHead(200, { "content-type": TYPES[extname(file)] ?? "application/octet-stream" });
      res.end(body);
    } catch {
      res.writeHead(404).end("not found");
    }
  });
  await new Promise((resolve) => server.listen(0, "127.0.0.1", resolve));
  return {
    url: `http://127.0.0.1:${server.address().port}/`,
    close: () => server.close(),
    /** Every request fails (`true`) or is served again (`false`). */
    setOffline(offline) {
      state.offline = offline;
      if (offline) server.closeAllConnections();
    },
    /** Serves `other` from now on. */
    setDir(other) {
      state.dir = other;
    },
  };
}

/** The flags this closed network needs. */
const CHROMIUM_OPTIONS = {
  executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
  headless: true,
  args: [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
  ],
};

/** Headless Chromium with the flags this closed network needs. */
export async function launch() {
  return chromium.launch(CHROMIUM_OPTIONS);
}

/**
 * A browser context with a profile in `userDataDir`, as a person's browser has: unlike the
 * contexts of `launch()`, which are incognito ones, it can install web apps.
 */
export async function launchWithProfile(userDataDir, options = {}) {
  return chromium.launchPersistentContext(userDataDir, { ...CHROMIUM_OPTIONS, ...options });
}

/** CSS selector of the report's three charts (altitude, velocity, acceleration). */
export const REPORT_CHARTS = ["altitude", "velocity", "acceleration"].map((id) => `canvas[data-testid=chart-${id}]`).join(",");

/** Resolves when all three charts have been drawn at least `count` times. */
export async function waitForRenders(page, count) {
  await page.waitForFunction(
    ([n, selector]) => {
      const canvases = [...document.querySelectorAll(selector)];
      return canvases.length === 3 && canvases.every((c) => Number(c.dataset.renderCount ?? 0) >= n);
    },
    [count, REPORT_CHARTS],
    { timeout: 30000 },
  );
}

/** Per chart: render count, a hash of its pixels and how many pixels are not white. */
export async function chartPixels(page) {
  return page.evaluate((selector) =>
    [...document.querySelectorAll(selector)].map((canvas) => {
      const { data } = canvas.getContext("2d").getImageData(0, 0, canvas.width, canvas.height);
      let hash = 2166136261;
      let inked = 0;
      for (let i = 0; i < data.length; i += 4) {
        if (data[i] < 250 || data[i + 1] < 250 || data[i + 2] < 250) inked++;
        hash = Math.imul(hash ^ (data[i] ^ (data[i + 1] << 8) ^ (data[i + 2] << 16)), 16777619);
      }
      return { id: canvas.dataset.testid, renders: Number(canvas.dataset.renderCount), hash, inked, size: data.length / 4 };
    }), REPORT_CHARTS,
  );
}
