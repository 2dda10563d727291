// The teaching tools: each folded area opens, draws and follows a change of the
// inputs; a 10 000-flight dispersion shows its progress and can be cancelled, and its numbers
// are the command line's for the same seed; screenshots of each.
import { execFileSync } from "node:child_process";
import { resolve } from "node:path";
import { waitForRenders } from "./harness.mjs";
import { check, assert, text } from "./checks.mjs";

const renders = (page, id) => page.getByTestId(id).getAttribute("data-render-count").then(Number);

/** Opens the folded area `id` and brings it into view. */
async function open(page, id) {
  await page.getByTestId(id).locator("summary").click();
  await page.getByTestId(id).scrollIntoViewIfNeeded();
}

/** Moves the thrust slider one position, as a drag does. */
async function nudgeThrust(page) {
  await page.evaluate(() => {
    const slider = document.querySelector("[data-testid=thrust-slider]");
    slider.value = String(Number(slider.value) + 1);
    slider.dispatchEvent(new Event("input", { bubbles: true }));
  });
}

export async function tools(browser, url, root, screenshots, consoleErrors) {
  const page = await browser.newPage({ viewport: { width: 1366, height: 768 } });
  page.on("console", (msg) => msg.type() === "error" && consoleErrors.push(msg.text()));
  page.on("pageerror", (error) => consoleErrors.push(String(error)));
  await page.goto(url);
  await waitForRenders(page, 1);

  await check("the tilted launch example opens What if… on the rail's tilt and draws its sweep", async () => {
    const tilted = await browser.newPage({ viewport: { width: 1366, height: 768 } });
    tilted.on("pageerror", (error) => consoleErrors.push(String(error)));
    await tilted.goto(url);
    await waitForRenders(tilted, 1);
    assert(!(await tilted.getByTestId("sweep-tool").evaluate((d) => d.open)), "open before");
    await tilted.getByTestId("examples").selectOption("tilted-launch");
    await tilted.waitForFunction(() => document.querySelector("[data-testid=sweep-tool]").open);
    await tilted.getByTestId("sweep-chart").waitFor();
    assert((await tilted.getByTestId("sweep-input").inputValue()) === "rail-tilt-from-vertical", await tilted.getByTestId("sweep-input").inputValue());
    assert((await tilted.getByTestId("sweep-from").inputValue()) === "0" && (await tilted.getByTestId("sweep-to").inputValue()) === "80", "the tilt's span");
    await tilted.waitForFunction(() => Number(document.querySelector("[data-testid=sweep-chart]").dataset.renderCount ?? 0) >= 1);
    // "Which tilt goes farthest?": the landing distance is shown and its best tilt said.
    assert((await tilted.getByTestId("sweep-second").inputValue()) === "Landing distance", await tilted.getByTestId("sweep-second").inputValue());
    const verdict = await text(tilted, "sweep-best");
    assert(/Apogee is highest at rail tilt from vertical/i.test(verdict) && /It lands farthest at rail tilt from vertical [\d.]+°/.test(verdict), verdict);
    // Another input (the first, the initial mass) asks about the top speed again.
    await tilted.getByTestId("sweep-input").selectOption({ index: 0 });
    await tilted.waitForFunction(() => document.querySelector("[data-testid=sweep-second]").value === "Max speed");
    await tilted.close();
  });

  await check("What if… sweeps when the parachute opens and shows how fast it opens", async () => {
    const model = await browser.newPage({ viewport: { width: 1366, height: 768 } });
    model.on("pageerror", (error) => consoleErrors.push(String(error)));
    await model.goto(url);
    await waitForRenders(model, 1);
    await model.getByTestId("examples").selectOption("estes-c6-parachute");
    await model.getByTestId("sweep-tool").locator("summary").click();
    await model.getByTestId("sweep-input").selectOption("parachute-opening");
    await model.waitForFunction(() => document.querySelector("[data-testid=sweep-second]").value === "Speed at deployment");
    assert((await model.getByTestId("sweep-from").inputValue()) === "2.5" && (await model.getByTestId("sweep-to").inputValue()) === "7.5", "the delay's span around 5 s");
    await model.waitForFunction(() => /It opens slowest at parachute opening [\d.]+ s \([\d.]+ m\/s\)\./.test(document.querySelector("[data-testid=sweep-best]").innerText));
    await model.waitForFunction(() => Number(document.querySelector("[data-testid=sweep-chart]").dataset.renderCount ?? 0) >= 1);
    await model.close();
  });

  await check("folded areas are built when first opened, and kept when closed", async () => {
    const built = () =>
      page.evaluate(() =>
        ["sweep-input", "accuracy-verdict", "dispersion-run", "report-differences", "events", "parachute"].filter(
          (id) => document.querySelector(`[data-testid=${id}]`),
        ),
      );
    const atStart = await built();
    assert(atStart.length === 0, `built before being opened: ${atStart}`);
    await open(page, "dispersion-tool");
    await page.getByTestId("dispersion-run").waitFor();
    await page.getByTestId("dispersion-tool").locator("summary").click();
    assert((await built()).join() === "dispersion-run", `after one opening and closing: ${await built()}`);
    assert(!(await page.getByTestId("dispersion-run").isVisible()), "closed again, its content is hidden");
    await page.getByTestId("dispersion-tool").locator("summary").click();
    assert((await page.locator("[data-testid=dispersion-run]").count()) === 1, "opened twice, built once");
    await page.getByTestId("dispersion-tool").locator("summary").click();
  });

  await check("tools: What if… draws a sweep, names the best value and follows a slider", async () => {
    await open(page, "sweep-tool");
    await page.waitForFunction(() => Number(document.querySelector("[data-testid=sweep-chart]")?.dataset.renderCount) >= 1);
    const best = await text(page, "sweep-best");
    assert(/^Apogee is highest at fuel mass [\d ]+ kg \([\d ]+ m\)\.$/.test(best), best);
    assert((await text(page, "sweep-accuracy")).includes("101 points"), await text(page, "sweep-accuracy"));
    const before = await renders(page, "sweep-chart");
    await nudgeThrust(page);
    await page.waitForFunction((n) => Number(document.querySelector("[data-testid=sweep-chart]").dataset.renderCount) > n, before);
    assert((await text(page, "sweep-best")) !== best, "the best value did not follow the thrust");
    await page.getByTestId("sweep-input").selectOption("thrust");
    await page.waitForFunction(() => document.querySelector("[data-testid=sweep-best]").innerText.includes("at thrust"));
    await page.getByTestId("sweep-tool").screenshot({ path: `${screenshots}/tool-sweep.png` });
    await page.getByTestId("sweep-tool").locator("summary").click();
  });

  await check("tools: the report's own program is drawn beside the flight, its differences listed with numbers", async () => {
    await page.getByTestId("reset").click();
    await open(page, "report-tool");
    const lines = async () => page.locator("[data-testid=chart-altitude]").getAttribute("data-lines");
    const alone = await lines();
    await page.getByTestId("show-report").check();
    await page.waitForFunction((n) => document.querySelector("[data-testid=chart-altitude]").dataset.lines !== n, alone);
    const said = await text(page, "report-differences");
    assert(said.startsWith("Impact speed 30 972 m/s against 283 m/s"), said);
    // It follows the inputs: another thrust, other numbers.
    await nudgeThrust(page);
    await page.waitForFunction((s) => document.querySelector("[data-testid=report-differences]").innerText !== s, said);
    await page.screenshot({ path: `${screenshots}/tool-report.png`, fullPage: true });
    await page.getByTestId("report-tool").screenshot({ path: `${screenshots}/tool-report-area.png` });
    await page.getByTestId("show-report").uncheck();
    await page.getByTestId("report-tool").locator("summary").click();
  });

  await check("tools: Is the time step small enough? gives the error and a log–log chart of slopes 1 and 4", async () => {
    await open(page, "accuracy-tool");
    await page.waitForFunction(() => document.querySelector("[data-testid=accuracy-verdict]").innerText.includes("off by"));
    const verdict = await text(page, "accuracy-verdict");
    assert(/^Runge–Kutta 4 at a time step of 0\.1 s: apogee off by .+ m \(.+ %\) against a converged reference/.test(verdict), verdict);
    const orders = await text(page, "accuracy-orders");
    assert(/Euler 1(\.\d)?, RK4 (3\.\d|4(\.\d)?)/.test(orders), orders);
    await page.waitForFunction(() => Number(document.querySelector("[data-testid=accuracy-chart]")?.dataset.renderCount) >= 1);
    // It follows a slider once the inputs settle.
    await nudgeThrust(page);
    await page.waitForFunction((v) => document.querySelector("[data-testid=accuracy-verdict]").innerText !== v, verdict);
    await page.getByTestId("integrator").selectOption("euler");
    await page.waitForFunction(() => document.querySelector("[data-testid=accuracy-verdict]").innerText.startsWith("Euler"));
    await page.getByTestId("accuracy-tool").screenshot({ path: `${screenshots}/tool-accuracy.png` });
    await page.getByTestId("integrator").selectOption("rk4");
    await page.getByTestId("accuracy-tool").locator("summary").click();
  });

  await check("tools: a refused time step is named by its control in the accuracy panel, not by the scenario's member", async () => {
    await page.getByTestId("reset").click();
    await open(page, "accuracy-tool");
    try {
      await page.getByTestId("time-step-number").fill("20");
      await page.waitForFunction(() => document.querySelector("[data-testid=accuracy-verdict]").innerText.startsWith("Cannot measure"));
      const said = await text(page, "accuracy-verdict");
      const beside = await text(page, "time-step-error");
      assert(beside.startsWith("Time step: "), `beside the control: ${beside}`);
      assert(said === `Cannot measure: ${beside}`, `the panel: ${said}\nbeside the control: ${beside}`);
    } finally {
      await page.getByTestId("reset").click();
      await page.getByTestId("accuracy-tool").locator("summary").click();
    }
  });

  await check("tools: a dispersion setting out of range is named by its box, not by the scenario's member", async () => {
    await open(page, "dispersion-tool");
    try {
      await page.getByTestId("dispersion-cd").fill("50");
      await page.getByTestId("dispersion-cd").blur();
      await page.getByTestId("dispersion-run").click();
      await page.waitForFunction(() => !document.querySelector("[data-testid=dispersion-problem]").hidden);
      const problem = await text(page, "dispersion-problem");
      assert(problem === "Drag coefficient ±: must be between 0 and 30 %, not 50 %", problem);
    } finally {
      await page.getByTestId("dispersion-cd").fill("5");
      await page.getByTestId("dispersion-cd").blur();
      await page.getByTestId("dispersion-tool").locator("summary").click();
    }
  });

  await check("tools: a dispersion gives the command line's numbers for its seed; 10 000 flights show progress and cancel", async () => {
    await page.getByTestId("reset").click();
    await open(page, "dispersion-tool");
    await page.getByTestId("dispersion-target").fill("40000");
    await page.getByTestId("dispersion-target").blur();
    await page.getByTestId("dispersion-tolerance").fill("1000");
    await page.getByTestId("dispersion-tolerance").blur();
    await page.getByTestId("dispersion-run").click();
    await page.waitForFunction(() => document.querySelector("[data-testid=dispersion-stats]").innerText.includes("flights a second"), null, { timeout: 60000 });
    const shown = (await text(page, "dispersion-stats")).split("\n").slice(1).join("\n");
    const report = resolve(root, "scenarios/report-example.json");
    const cli = execFileSync(resolve(root, "target/debug/rocket-sim"), ["dispersion", "--flights", "1000", "--seed", "1", "--target", "40000", "--tolerance", "1000", report], { encoding: "utf8" });
    const expected = cli.trim().split("\n").slice(1).join("\n");
    assert(shown === expected, `page:\n${shown}\ncommand line:\n${expected}`);
    await page.waitForFunction(() => Number(document.querySelector("[data-testid=dispersion-apogee]")?.dataset.renderCount) >= 1);
    await page.getByTestId("dispersion-tool").screenshot({ path: `${screenshots}/tool-dispersion.png` });
    await page.getByTestId("dispersion-flights").fill("10000");
    await page.getByTestId("dispersion-flights").blur();
    await page.getByTestId("dispersion-run").click();
    await page.waitForFunction(() => /^[\d ]+ of 10 000 flights$/.test(document.querySelector("[data-testid=dispersion-count]").innerText));
    // The page stays responsive while it runs: a slider move redraws the charts.
    const before = await renders(page, "chart-altitude");
    await nudgeThrust(page);
    await page.waitForFunction((n) => Number(document.querySelector("[data-testid=chart-altitude]").dataset.renderCount) > n, before, { timeout: 2000 });
    await page.getByTestId("dispersion-cancel").click();
    const stopped = Number(await page.getByTestId("dispersion-progress").getAttribute("value"));
    await page.waitForTimeout(300);
    const later = Number(await page.getByTestId("dispersion-progress").getAttribute("value"));
    assert(stopped < 10000 && later === stopped, `progress ${stopped} then ${later} after Cancel`);
    assert(await page.getByTestId("dispersion-run").isEnabled(), "Run is not offered again");
  });

  await check("tools: a dispersion's settings and result are kept with the rocket: a reload and a link show them; a change clears the result", async () => {
    await page.getByTestId("reset").click();
    await page.getByTestId("dispersion-flights").fill("300");
    await page.getByTestId("dispersion-flights").blur();
    await page.getByTestId("dispersion-run").click();
    await page.waitForFunction(() => document.querySelector("[data-testid=dispersion-stats]").innerText.includes("300 flights"));
    const shown = (await text(page, "dispersion-stats")).split("\n").slice(1).join("\n");
    await page.waitForTimeout(500);
    const link = page.url();
    await page.reload();
    await waitForRenders(page, 1);
    await open(page, "dispersion-tool");
    const after = (await text(page, "dispersion-stats")).split("\n").slice(1).join("\n");
    assert(after === shown, `after a reload:\n${after}\nbefore:\n${shown}`);
    const other = await browser.newContext({ viewport: { width: 1366, height: 768 } });
    const fresh = await other.newPage();
    await fresh.goto(link);
    await waitForRenders(fresh, 1);
    await open(fresh, "dispersion-tool");
    const linked = (await text(fresh, "dispersion-stats")).split("\n").slice(1).join("\n");
    assert(linked === shown, `from the link:\n${linked}`);
    assert((await fresh.getByTestId("dispersion-flights").inputValue()) === "300", "settings not in the link");
    await other.close();
    await nudgeThrust(page);
    await page.waitForFunction(() => document.querySelector("[data-testid=dispersion-stats]").innerText === "");
  });
  await check("tools: a dispersion with untouched defaults runs and shows its result; a rocket that cannot lift off gets a sentence, not a chart", async () => {
    const fresh = await browser.newContext({ viewport: { width: 1366, height: 768 } });
    const other = await fresh.newPage();
    other.on("pageerror", (error) => consoleErrors.push(String(error)));
    await other.goto(url);
    await waitForRenders(other, 1);
    await open(other, "dispersion-tool");
    await other.getByTestId("dispersion-run").click();
    await other.waitForFunction(() => document.querySelector("[data-testid=dispersion-stats]").innerText.includes("1 000 flights"), null, { timeout: 60000 });
    await other.getByTestId("examples").selectOption("too-heavy");
    await open(other, "accuracy-tool");
    await other.waitForFunction(() => document.querySelector("[data-testid=accuracy-verdict]").innerText.includes("does not lift off"), null, { timeout: 10000 });
    await fresh.close();
  });
  await check("tools: a pinned tilted flight is drawn in both views, and a dispersion's landings and their ellipse on the top view", async () => {
    await page.getByTestId("reset").click();
    if (!(await page.locator("details.advanced").evaluate((d) => d.open))) await page.locator("details.advanced > summary").click();
    await page.getByTestId("load-scenario").setInputFiles(resolve(root, "target/roundtrip-scenarios/tilted-windy.json"));
    await page.waitForFunction(() => document.querySelector('[data-testid="scenario-status"]').innerText.includes("tilted-windy"));
    await page.getByTestId("top-view").waitFor();
    // Pixels of a colour (within a few levels: lines are antialiased) on a view's canvas.
    const pixels = (id, [r, g, b]) =>
      page.locator(`[data-testid=${id}]`).evaluate((canvas, [r, g, b]) => {
        const { data } = canvas.getContext("2d").getImageData(0, 0, canvas.width, canvas.height);
        let count = 0;
        for (let i = 0; i < data.length; i += 4) {
          if (Math.abs(data[i] - r) < 12 && Math.abs(data[i + 1] - g) < 12 && Math.abs(data[i + 2] - b) < 12) count++;
        }
        return count;
      }, [r, g, b]);
    const until = async (what, test) => {
      for (let i = 0; i < 100; i++) {
        if (await test()) return;
        await page.waitForTimeout(100);
      }
      throw new Error(`timed out: ${what}`);
    };
    // The first pinned look's vermillion (chart/draw.rs, PINNED_LOOKS).
    const pinnedLook = [213, 94, 0];
    assert((await pixels("top-view", pinnedLook)) === 0, "no pinned flight yet");
    await page.getByTestId("pin").click();
    await page.getByTestId("rail-tilt-from-vertical").fill("20");
    await page.getByTestId("rail-tilt-from-vertical").blur();
    for (const view of ["side-view", "top-view"]) {
      await until(`the pinned flight in the ${view}`, async () => (await pixels(view, pinnedLook)) > 20);
    }
    // The landings' outline colour (chart/ground.rs, SPREAD_COLOR).
    const spread = [100, 116, 139];
    const before = await pixels("top-view", spread);
    if (!(await page.getByTestId("dispersion-tool").evaluate((d) => d.open))) await open(page, "dispersion-tool");
    await page.getByTestId("dispersion-flights").fill("60");
    await page.getByTestId("dispersion-flights").blur();
    await page.getByTestId("dispersion-run").click();
    await page.waitForFunction(() => /60 flights/.test(document.querySelector("[data-testid=dispersion-stats]").innerText), null, { timeout: 60000 });
    const stats = await text(page, "dispersion-stats");
    assert(/Landing: mean .* 95 % ellipse/.test(stats), stats);
    await until("the landings and their ellipse on the top view", async () => (await pixels("top-view", spread)) > before + 50);
    await page.getByTestId("clear-pins").click();
    await page.getByTestId("reset").click();
  });

  await page.close();
}
