// Browser benchmark: time from a slider `input` event to the three charts (and an open What
// if…'s chart) redrawn, on the
// release build in dist/, in headless Chromium. Run by scripts/bench.
//
// Each move sets the thrust slider to a new position and dispatches `input` (as a drag does);
// the time is from just before the dispatch to the latest `data-rendered-at` of the three
// canvases (performance.now() after each chart's last drawing call). The charts draw in the
// reactive effects that the event schedules, before the browser's next frame. Each measured
// set follows WARMUP moves that are not measured; the first WARMUP moves after a fresh load
// are measured apart (the last row), since V8 optimises the hot code only once it has run.
import { appendFileSync } from "node:fs";
import { resolve } from "node:path";
import { serve, launch, waitForRenders, REPORT_CHARTS } from "./harness.mjs";

const MOVES = Number(process.env.MOVES ?? 150);
// Moves before each measured set (and the size of the first-moves set): enough for V8 to have
// optimised the hot code (after a load, the 40 first moves' p95 was 20-24 ms against 4-5 ms).
const WARMUP = Number(process.env.WARMUP ?? 40);
const LOADS = Number(process.env.LOADS ?? 10);
const root = resolve(new URL("../..", import.meta.url).pathname);
/** Appends `key=value` to the file named by BENCH_SUMMARY, if any (scripts/bench's table). */
const note = (key, value) => {
  if (process.env.BENCH_SUMMARY) appendFileSync(process.env.BENCH_SUMMARY, `${key}=${value}\n`);
};
/** The `q` quantile of `sorted` (ascending): its element at ⌊q·n⌋, the last for q = 1. */
const quantile = (sorted, q) => sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))];
// DIST=dir measures another build (an A/B of two builds in one run).
const server = await serve(resolve(root, process.env.DIST ?? "dist"));
const browser = await launch();

/**
 * Loads the page `LOADS` times, each in a fresh browser context (an empty cache: a first
 * visit), and prints the time from navigation start to the last drawing call of the three
 * charts' first drawing (the canvases' `data-rendered-at` at their first `data-render-count`,
 * caught by a MutationObserver installed before the page's scripts run).
 */
async function firstChart() {
  const allDrawn = [];
  const firstDrawn = [];
  for (let i = 0; i < LOADS; i++) {
    const context = await browser.newContext({ viewport: { width: 1366, height: 768 } });
    const page = await context.newPage();
    await page.addInitScript(() => {
      window.__firstDrawn = {};
      new MutationObserver((records) => {
        for (const { target } of records) {
          const id = target.dataset.testid;
          if (id?.startsWith("chart-") && !(id in window.__firstDrawn)) {
            window.__firstDrawn[id] = Number(target.dataset.renderedAt);
          }
        }
      }).observe(document, { subtree: true, attributes: true, attributeFilter: ["data-render-count"] });
    });
    await page.goto(server.url);
    await waitForRenders(page, 1);
    const times = await page.evaluate(() =>
      ["altitude", "velocity", "acceleration"].map((id) => window.__firstDrawn[`chart-${id}`]),
    );
    allDrawn.push(Math.max(...times));
    firstDrawn.push(Math.min(...times));
    await context.close();
  }
  const median = (xs) => quantile([...xs].sort((a, b) => a - b), 0.5);
  const range = (xs) => `${Math.min(...xs).toFixed(0)}–${Math.max(...xs).toFixed(0)} ms`;
  console.log("| first chart (fresh context, loopback) | loads | median | range |");
  console.log("|---|---|---|---|");
  console.log(`| three charts drawn | ${LOADS} | ${median(allDrawn).toFixed(0)} ms | ${range(allDrawn)} |`);
  console.log(`| first of them drawn | ${LOADS} | ${median(firstDrawn).toFixed(0)} ms | ${range(firstDrawn)} |`);
  console.log();
  note("first_chart_ms", median(allDrawn).toFixed(0));
  note("first_chart_loads", LOADS);
}
if (LOADS > 0) await firstChart();

/**
 * Drags the thrust slider `warmup + moves` positions on `page` and returns the last `moves`'
 * input → redraw latencies and core times, ms. The warm-up moves are not measured: V8 runs a
 * wasm function first in its baseline tier and compiles the hot ones again, optimised, on the
 * side, so the first moves after a load (or into a new setup) are slower (reported apart, in
 * `firstMoves`).
 */
async function moveLatencies(page, moves, warmup, shaped = false) {
  return page.evaluate(async ([moves, warmup, selector, shaped]) => {
    const slider = document.querySelector(shaped ? '[data-testid="rocket.fins.span_m-slider"]' : '[data-testid="thrust-slider"]');
    // Everything that redraws on a move: the three charts, the sweep's chart when open, and
    // the side and top views when the flight is off the vertical.
    const others = "[data-testid=sweep-chart], [data-testid=side-view], [data-testid=top-view]";
    const canvases = [...document.querySelectorAll(`${selector}, ${others}`)];
    const counts = () => canvases.map((c) => Number(c.dataset.renderCount));
    const yieldToTasks = () => new Promise((r) => setTimeout(r, 0));
    const result = [];
    const simulate = [];
    for (let i = 0; i < warmup + moves; i++) {
      // A drag back and forth across the thrust slider's positions 142 to 156: 12 to 32 kN
      // around the report's 20 kN (position 150), every one of them flies, one position a
      // move (a move to the same position changes nothing and redraws nothing). (The slider's
      // earlier scale of 100 positions a decade moved through 12.6 to 31.6 kN.)
      const step = i % 28 < 14 ? i % 28 : 28 - (i % 28);
      // The shaped rocket's fins from 0.10 to 0.17 m high (its own are 0.15 m): stable all along.
      const position = shaped ? (0.1 + 0.005 * step).toFixed(3) : 142 + step;
      const before = counts();
      const t0 = performance.now();
      slider.value = String(position);
      slider.dispatchEvent(new Event("input", { bubbles: true }));
      while (counts().some((n, k) => n <= before[k])) {
        if (performance.now() - t0 > 10000) throw new Error(`move ${i} to position ${position} redrew nothing`);
        await yieldToTasks();
      }
      if (i < warmup) continue;
      result.push(Math.max(...canvases.map((c) => Number(c.dataset.renderedAt))) - t0);
      simulate.push(Number(document.querySelector(selector).dataset.simulateMs));
    }
    return { latencies: result, simulate };
  }, [moves, warmup, REPORT_CHARTS, shaped]);
}

/** Prints a table row of `latencies` and `simulate` and notes them under `key`. */
function report(shown, dt, key, { latencies, simulate }) {
  latencies.sort((a, b) => a - b);
  simulate.sort((a, b) => a - b);
  const at = (q) => quantile(latencies, q);
  const core = (q) => quantile(simulate, q);
  note(`${key}_median_ms`, at(0.5));
  note(`${key}_p95_ms`, at(0.95));
  note(`${key}_max_ms`, latencies.at(-1));
  note(`${key}_moves`, latencies.length);
  console.log(`| ${shown} | ${dt} | ${latencies.length} | ${at(0.5).toFixed(1)} ms | ${at(0.95).toFixed(1)} ms | ${latencies.at(-1).toFixed(1)} ms | ${core(0.5).toFixed(1)} ms | ${core(0.95).toFixed(1)} ms |`);
  return core(0.5);
}

/** The first moves after a fresh load, at the default step, with V8's optimising tier still to come. */
async function firstMoves() {
  const context = await browser.newContext({ viewport: { width: 1366, height: 768 } });
  const fresh = await context.newPage();
  await fresh.goto(server.url);
  await waitForRenders(fresh, 1);
  report(`charts only, the first ${WARMUP} moves after a load`, "0.1", "redraw_first_0.1", await moveLatencies(fresh, WARMUP, 0));
  await context.close();
}

const page = await browser.newPage({ viewport: { width: 1366, height: 768 } });
await page.goto(server.url);
await waitForRenders(page, 1);

/** Pins `count` flights of other thrusts (12 to 30 kN) beside the report's 20 kN, or none. */
async function pinFlights(count) {
  await page.getByTestId("time-step-number").fill("0.1");
  if (await page.getByTestId("clear-pins").isVisible()) await page.getByTestId("clear-pins").click();
  for (let i = 0; i < count; i++) {
    await page.getByTestId("thrust-number").fill(String(12000 + 4500 * i));
    await page.getByTestId("pin").click();
  }
  await page.getByTestId("thrust-number").fill("20000");
  await page.getByTestId("thrust-number").blur();
}

/** Tilts a 20 m rail 5° into a 5 m/s west wind (the report's rocket leaves it at 20 m/s), or
 * puts the rocket back upright in still air: the side and top views are shown for the former. */
async function launchField(windy) {
  const advanced = page.locator("details.advanced");
  if (!(await advanced.evaluate((d) => d.open))) await advanced.locator("> summary").click();
  const values = windy ? ["20", "5", "270", "5", "270"] : ["0", "0", "0", "0", "0"];
  const ids = ["launch-rail-length", "rail-tilt-from-vertical", "tilted-towards", "wind-speed", "wind-from"];
  for (const [i, id] of ids.entries()) {
    await page.getByTestId(id).fill(values[i]);
    await page.getByTestId(id).blur();
  }
  if (windy) await page.getByTestId("top-view").waitFor();
}

/** Chooses the shaped high-power rocket in its crosswind (a turning body, physics.md §7, with
 * both views), or goes back to the report's rocket. */
async function shaped(on) {
  await page.getByTestId("examples").selectOption(on ? "hpr-crosswind" : "report-example");
  if (on) await page.getByTestId("top-view").waitFor();
}

/** Opens or closes the What if… area (its sweep of 101 flights then follows every move). */
async function sweepOpen(open) {
  const details = page.getByTestId("sweep-tool");
  if ((await details.evaluate((d) => d.open)) !== open) await details.locator("summary").click();
}

console.log(`| what is open (after ${WARMUP} moves not measured) | time step (s) | moves | median | p95 | max | core median | core p95 |`);
console.log("|---|---|---|---|---|---|---|---|");
// DTS=0.1 measures the default step only; SETUPS=plain,pins5,sweep,windy,shaped picks what is
// open.
for (const setup of (process.env.SETUPS ?? "plain,pins5,sweep,windy,shaped").split(","))
for (const dt of (process.env.DTS ?? "0.1,0.001").split(",")) {
  const pins = setup === "pins5" ? 5 : 0;
  await pinFlights(pins);
  await sweepOpen(setup === "sweep");
  if (setup === "windy") await launchField(true);
  if (setup === "shaped") await shaped(true);
  await page.getByTestId("time-step-number").fill(dt);
  await page.waitForTimeout(500);
  const shown = {
    plain: "charts only",
    pins5: "5 pinned flights",
    sweep: "What if… (101 flights)",
    windy: "tilted 5°, 5 m/s wind, both views",
    shaped: "a shaped rocket in a 10 m/s crosswind, both views, its fins' slider",
  }[setup];
  const latencies = await moveLatencies(page, MOVES, WARMUP, setup === "shaped");
  const coreMedian = report(shown, dt, `redraw_${setup}_${dt}`, latencies);
  note(`page_core_${setup}_${dt}_median_ms`, coreMedian);
  if (setup === "shaped") await shaped(false);
  if (setup === "windy") await launchField(false);
}
if (WARMUP > 0) await firstMoves();
await browser.close();
server.close();
