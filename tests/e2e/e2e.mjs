// End-to-end test of the release build in dist/: load it in headless Chromium and use it as a
// person would. Run by scripts/check after `trunk build --release`.
// Prints "N passed, N failed" and exits non-zero on any failure.
import { mkdir } from "node:fs/promises";
import { resolve } from "node:path";
import { serve, launch, waitForRenders, chartPixels, REPORT_CHARTS } from "./harness.mjs";

const root = resolve(new URL("../..", import.meta.url).pathname);
const screenshots = resolve(root, "target/screenshots");
const results = [];

async function check(name, body) {
  try {
    await body();
    results.push({ name, ok: true });
    console.log(`ok   ${name}`);
  } catch (error) {
    results.push({ name, ok: false });
    console.log(`FAIL ${name}\n     ${String(error?.stack ?? error).split("\n").join("\n     ")}`);
  }
}

function assert(condition, message) {
  if (!condition) throw new Error(message);
}

const text = (page, id) => page.locator(`[data-testid="${id}"]`).innerText();

const server = await serve(resolve(root, "dist"));
const browser = await launch();
await mkdir(screenshots, { recursive: true });
const consoleErrors = [];
const page = await browser.newPage({ viewport: { width: 1366, height: 768 } });
page.on("console", (msg) => msg.type() === "error" && consoleErrors.push(msg.text()));
page.on("pageerror", (error) => consoleErrors.push(String(error)));

try {
  await check("page loads and draws three charts", async () => {
    await page.goto(server.url);
    await waitForRenders(page, 1);
    const charts = await chartPixels(page);
    assert(charts.length === 3, `expected 3 charts, found ${charts.length}`);
    for (const chart of charts) {
      assert(chart.inked > chart.size * 0.01, `${chart.id} looks blank (${chart.inked} inked pixels)`);
    }
    assert(await page.locator("#fatal-error").isHidden(), "error banner is showing");
  });

  await check("summary shows the report's example", async () => {
    assert((await text(page, "summary-apogee")) === "40 070 m", `apogee ${await text(page, "summary-apogee")}`);
    assert((await text(page, "summary-burnout-time")) === "100 s", "burnout time");
    assert((await text(page, "summary-impact-speed")) === "283 m/s", `impact ${await text(page, "summary-impact-speed")}`);
    assert((await text(page, "summary-flight-time")) === "291.8 s", `flight time ${await text(page, "summary-flight-time")}`);
    assert((await text(page, "outcome")) === "Flew and landed", "outcome");
  });

  await check("every input has a labelled slider and number box with its unit", async () => {
    for (const [name, unit] of [
      ["Initial mass", "kg"], ["Fuel mass", "kg"], ["Thrust", "N"], ["Burn rate", "kg/s"],
      ["Drag coefficient", "dimensionless"], ["Cross-sectional area", "m²"], ["Time step", "s"],
    ]) {
      const slider = page.getByRole("slider", { name: `${name} (${unit})` });
      const box = page.getByRole("textbox", { name: `${name} (${unit})` });
      assert((await slider.count()) === 1, `slider for ${name}`);
      assert((await box.count()) === 1, `number box for ${name}`);
    }
  });

  await check("dragging a slider repaints the charts while dragging", async () => {
    const before = await chartPixels(page);
    const slider = page.getByTestId("thrust-slider");
    const box = await slider.boundingBox();
    const y = box.y + box.height / 2;
    await page.mouse.move(box.x + box.width * 0.5, y);
    await page.mouse.down();
    const during = [];
    for (let i = 1; i <= 10; i++) {
      await page.mouse.move(box.x + box.width * (0.5 + i * 0.02), y);
      await page.waitForTimeout(30);
      during.push((await chartPixels(page))[0].renders);
    }
    const mid = await chartPixels(page);
    await page.mouse.up();
    assert(mid.every((c, i) => c.renders > before[i].renders), "charts were not redrawn before the mouse was released");
    assert(new Set(during).size > 3, `redraws during drag: ${during.join(",")}`);
    assert(mid.every((c, i) => c.hash !== before[i].hash), "chart pixels did not change");
    assert((await text(page, "summary-apogee")) !== "40 070 m", "summary did not change");
  });

  await check("keyboard: arrows, PageUp/PageDown, Home/End move the slider", async () => {
    const slider = page.getByTestId("drag-coefficient-slider");
    const box = page.getByTestId("drag-coefficient-number");
    await slider.focus();
    await page.keyboard.press("Home");
    assert((await box.inputValue()) === "0", `Home gave ${await box.inputValue()}`);
    await page.keyboard.press("ArrowRight");
    assert((await box.inputValue()) === "0.01", `ArrowRight gave ${await box.inputValue()}`);
    await page.keyboard.press("PageUp");
    assert((await box.inputValue()) === "0.21", `PageUp gave ${await box.inputValue()}`);
    await page.keyboard.press("PageDown");
    assert((await box.inputValue()) === "0.01", `PageDown gave ${await box.inputValue()}`);
    await page.keyboard.press("End");
    assert((await box.inputValue()) === "2", `End gave ${await box.inputValue()}`);
  });

  await check("reset restores the report's example", async () => {
    await page.getByTestId("reset").click();
    await page.waitForFunction(() => document.querySelector('[data-testid="summary-apogee"]').innerText === "40 070 m");
  });

  await check("fuel heavier than the rocket: message beside the field, charts kept", async () => {
    const before = await chartPixels(page);
    await page.getByTestId("fuel-mass-number").fill("1500");
    await page.waitForTimeout(200);
    const message = await text(page, "fuel-mass-error");
    assert(/less than the initial mass/.test(message), `message: ${message}`);
    assert(await page.getByTestId("stale-note").isVisible(), "stale note hidden");
    const after = await chartPixels(page);
    assert(after.every((c, i) => c.hash === before[i].hash), "charts changed for invalid input");
    assert((await text(page, "summary-apogee")) === "40 070 m", "summary changed for invalid input");
  });

  await check("empty and non-numeric input get a message", async () => {
    await page.getByTestId("fuel-mass-number").fill("500");
    await page.getByTestId("thrust-number").fill("");
    await page.waitForTimeout(100);
    assert(/Enter a value/.test(await text(page, "thrust-error")), "empty thrust");
    await page.getByTestId("thrust-number").fill("lots");
    await page.waitForTimeout(100);
    assert(/must be a number/.test(await text(page, "thrust-error")), "non-numeric thrust");
    await page.getByTestId("thrust-number").fill("20000");
    await page.waitForTimeout(100);
    assert((await text(page, "thrust-error")) === "", "error not cleared");
  });

  await check("a rocket too heavy to lift off gets a clear outcome", async () => {
    await page.getByTestId("thrust-number").fill("4000");
    await page.waitForFunction(() => /Does not lift off/.test(document.querySelector('[data-testid="outcome"]').innerText));
    assert(/thrust 4 000 N is less than its weight 4 905 N/.test(await text(page, "outcome")), await text(page, "outcome"));
    await page.getByTestId("thrust-number").fill("20000");
  });

  await check("advanced: built-in C6 motor, US 1976 air and a parachute", async () => {
    await page.locator("details.advanced > summary").click();
    await page.locator("details.more-results > summary").click();
    await page.getByTestId("initial-mass-number").fill("0.06");
    await page.getByTestId("drag-coefficient-number").fill("0.45");
    await page.getByTestId("cross-sectional-area-number").fill("0.00048");
    await page.getByTestId("time-step-number").fill("0.01");
    await page.getByTestId("motor").selectOption("C6");
    await page.getByTestId("atmosphere").selectOption("us1976");
    await page.getByTestId("parachute").check();
    await page.waitForFunction(() => /Deployment/.test(document.querySelector('[data-testid="events"]').innerText));
    const apogee = Number((await text(page, "summary-apogee")).replace(/[^0-9.]/g, ""));
    assert(apogee > 250 && apogee < 600, `C6 apogee ${apogee} m`);
    const descent = Number((await text(page, "summary-descent-rate")).replace(/[^0-9.]/g, ""));
    assert(descent > 2 && descent < 8, `descent rate ${descent} m/s`);
    assert(await page.getByTestId("thrust-slider").isDisabled(), "thrust slider should be disabled with a curve motor");
    assert((await text(page, "outcome")) === "Flew and landed", await text(page, "outcome"));
  });

  await check("advanced: own .eng file by the file picker; a malformed one is explained with its line", async () => {
    const eng = "; test motor\r\nT10 18 70 0 0.01 0.02 Test\r\n 0.1 10\r\n 0.5 10\r\n 1.0 0\r\n";
    await page.getByTestId("motor-file").setInputFiles({ name: "t10.eng", mimeType: "text/plain", buffer: Buffer.from(eng) });
    await page.waitForFunction(() => /t10\.eng/.test(document.querySelector('[data-testid="motor"]').selectedOptions[0].innerText));
    await page.waitForFunction(() => document.querySelector('[data-testid="summary-burnout-time"]').innerText === "1 s");
    const bad = "T10 18 70 0 0.01 0.02 Test\n 0.1 10\n 0.5 ten\n";
    await page.getByTestId("motor-file").setInputFiles({ name: "bad.eng", mimeType: "text/plain", buffer: Buffer.from(bad) });
    await page.waitForFunction(() => /line 3/.test(document.querySelector('[data-testid="motor-error"]').innerText));
    await page.getByTestId("motor").selectOption("C6");
  });

  await check("advanced: save the scenario and load it back", async () => {
    const [download] = await Promise.all([page.waitForEvent("download"), page.getByTestId("save-scenario").click()]);
    const saved = JSON.parse(await (await import("node:fs/promises")).readFile(await download.path(), "utf8"));
    assert(saved.version === 1 && saved.stages[0].motor.name === "C6" && saved.atmosphere === "us1976", JSON.stringify(saved).slice(0, 200));
    await page.getByTestId("reset").click();
    await page.waitForFunction(() => document.querySelector('[data-testid="summary-apogee"]').innerText === "40 070 m");
    await page.getByTestId("load-scenario").setInputFiles({ name: "c6.json", mimeType: "application/json", buffer: Buffer.from(JSON.stringify(saved)) });
    await page.waitForFunction(() => /Deployment/.test(document.querySelector('[data-testid="events"]').innerText));
    assert(/Loaded c6\.json/.test(await text(page, "scenario-status")), await text(page, "scenario-status"));
    await page.getByTestId("load-scenario").setInputFiles({ name: "broken.json", mimeType: "application/json", buffer: Buffer.from("{\"version\": 1,") });
    await page.waitForFunction(() => /broken\.json/.test(document.querySelector('[data-testid="scenario-status"]').innerText));
    await page.getByTestId("reset").click();
    await page.waitForFunction(() => document.querySelector('[data-testid="summary-apogee"]').innerText === "40 070 m");
  });

  await check("advanced: a second stage ignites after the first burns out", async () => {
    await page.getByTestId("initial-mass-number").fill("0.12");
    await page.getByTestId("drag-coefficient-number").fill("0.45");
    await page.getByTestId("cross-sectional-area-number").fill("0.00048");
    await page.getByTestId("time-step-number").fill("0.01");
    await page.getByTestId("motor").selectOption("C6");
    await page.getByTestId("add-stage").click();
    await page.waitForFunction(() => /Ignition \(stage 2\)/.test(document.querySelector('[data-testid="events"]').innerText));
    const events = await text(page, "events");
    assert(/Separation \(stage 1\)/.test(events) && /Burnout \(stage 2\)/.test(events), events);
    assert(/Stage 2 burnout/.test(await text(page, "summary")), "summary lacks the stage 2 burnout");
    const [download] = await Promise.all([page.waitForEvent("download"), page.getByTestId("save-scenario").click()]);
    const saved = JSON.parse(await (await import("node:fs/promises")).readFile(await download.path(), "utf8"));
    assert(saved.stages.length === 2 && saved.stages[1].ignition_delay_s === 0.2, JSON.stringify(saved.stages));
    await page.getByTestId("initial-mass-number").fill("0.05");
    await page.waitForFunction(() => /upper stages/.test(document.querySelector('[data-testid="initial-mass-error"]').innerText));
    await page.getByTestId("reset").click();
    await page.waitForFunction(() => document.querySelector('[data-testid="summary-apogee"]').innerText === "40 070 m");
  });

  await check("no horizontal scroll at 1366×768 and 390×844; charts follow the window; screenshots", async () => {
    for (const [width, height] of [[1366, 768], [390, 844]]) {
      await page.setViewportSize({ width, height });
      await page.waitForTimeout(300);
      const overflow = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
      assert(overflow <= 0, `${width}×${height}: ${overflow} px of horizontal scroll`);
      const sizes = await page.evaluate((selector) =>
        [...document.querySelectorAll(selector)].map((c) => [c.width, c.clientWidth]), REPORT_CHARTS);
      assert(sizes.every(([w, css]) => w === css), `canvas not resized with the window: ${JSON.stringify(sizes)}`);
      await page.screenshot({ path: `${screenshots}/app-${width}x${height}.png`, fullPage: true });
    }
  });

  await check("sharp on HiDPI: canvas pixels = CSS pixels × devicePixelRatio", async () => {
    const hidpi = await browser.newPage({ viewport: { width: 1366, height: 768 }, deviceScaleFactor: 2 });
    hidpi.on("pageerror", (error) => consoleErrors.push(String(error)));
    await hidpi.goto(server.url);
    await waitForRenders(hidpi, 1);
    const sizes = await hidpi.evaluate((selector) =>
      [...document.querySelectorAll(selector)].map((c) => [c.width, c.clientWidth, c.height, c.clientHeight]), REPORT_CHARTS);
    assert(sizes.every(([w, cw, h, ch]) => w === 2 * cw && h === 2 * ch), `not scaled: ${JSON.stringify(sizes)}`);
    await hidpi.screenshot({ path: `${screenshots}/app-1366x768@2x.png` });
    await hidpi.close();
  });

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
