// The advanced models: curve motors and what they set, .eng files, scenario files, stages.
import { readFile } from "node:fs/promises";
import { resolve } from "node:path";
import { check, assert, text, apogeeIs } from "./checks.mjs";

async function downloaded(page, buttonId) {
  const [download] = await Promise.all([page.waitForEvent("download"), page.getByTestId(buttonId).click()]);
  return JSON.parse(await readFile(await download.path(), "utf8"));
}

/** Runs `change` and returns the core's time of the flight the altitude chart then draws. */
async function flightMsAfter(page, change) {
  const canvas = "canvas[data-testid=chart-altitude]";
  const before = await page.locator(canvas).getAttribute("data-render-count");
  await change();
  await page.waitForFunction(([selector, count]) => document.querySelector(selector).dataset.renderCount !== count, [canvas, before]);
  return Number(await page.locator(canvas).getAttribute("data-simulate-ms"));
}

/**
 * The core's time in the page for the report's example at dt = 0.001 s (291 761 RK4 steps),
 * median of three flights at neighbouring thrusts: this machine's speed now. Leaves the
 * example as it was.
 */
async function referenceFlightMs(page) {
  await page.getByTestId("reset").click();
  await apogeeIs(page, "40 070 m");
  const type = (id, value) => async () => {
    await page.getByTestId(id).fill(value);
    await page.getByTestId(id).blur();
  };
  // Slider positions, not typed thrusts: the same flights whatever units are shown. The first
  // flight (a dt 0.1 s one may still be on the canvas) only warms the code up.
  const slide = (position) => () =>
    page.getByTestId("thrust-slider").evaluate((slider, value) => {
      slider.value = value;
      slider.dispatchEvent(new Event("input", { bubbles: true }));
    }, String(position));
  await flightMsAfter(page, type("time-step-number", "0.001"));
  const times = [];
  for (const position of [149, 151, 152]) times.push(await flightMsAfter(page, slide(position)));
  await page.getByTestId("reset").click();
  await apogeeIs(page, "40 070 m");
  return times.sort((a, b) => a - b)[1];
}

export async function advanced(page) {
  await check("advanced: a motor that cannot lift the rocket says what it can lift and offers its rocket", async () => {
    await page.locator("details.advanced > summary").click();
    await page.locator("details.more-results > summary").click();
    await page.getByTestId("motor").selectOption("C6");
    await page.waitForFunction(() => !document.querySelector('[data-testid="motor-advice"]').hidden);
    const advice = await text(page, "motor-advice");
    assert(/An Estes C6’s peak thrust of 14\.09 N lifts at most 1\.436 kg/.test(advice), advice);
    for (const id of ["fuel-mass", "thrust", "burn-rate"]) {
      const figure = await text(page, `${id}-figure`);
      assert(/set by the motor/.test(figure), `${id}: ${figure}`);
    }
    assert(/peak 14\.09 N/.test(await text(page, "thrust-figure")), await text(page, "thrust-figure"));
    await page.getByTestId("motor-use-example").click();
    await page.waitForFunction(() => document.querySelector('[data-testid="examples"]').value === "estes-c6-parachute");
    assert((await text(page, "outcome")) === "Flew and landed", await text(page, "outcome"));
  });

  await check("advanced: built-in C6 motor, US 1976 air and a parachute", async () => {
    await page.getByTestId("reset").click();
    await page.getByTestId("motor").selectOption("C6");
    await page.getByTestId("initial-mass-number").fill("0.06");
    await page.getByTestId("drag-coefficient-number").fill("0.45");
    await page.getByTestId("cross-sectional-area-number").fill("0.00048");
    await page.getByTestId("time-step-number").fill("0.01");
    await page.getByTestId("atmosphere").selectOption("us1976");
    await page.getByTestId("parachute").check();
    await page.waitForFunction(() => /Deployment/.test(document.querySelector('[data-testid="events"]').innerText));
    const apogee = Number((await text(page, "summary-apogee")).replace(/[^0-9.]/g, ""));
    assert(apogee > 250 && apogee < 600, `C6 apogee ${apogee} m`);
    const descentText = await text(page, "summary-descent-rate");
    const descent = Number(descentText.match(/^[0-9.]+/)[0]);
    assert(descent > 2 && descent < 8, `descent rate ${descent} m/s`);
    assert(/: (within|faster than|slower than) the usual 3\.5\u20134\.5 m\/s/.test(descentText), descentText);
    assert((await page.getByTestId("thrust-slider").count()) === 0, "no thrust slider with a curve motor");
    assert((await text(page, "outcome")) === "Flew and landed", await text(page, "outcome"));
  });

  await check("advanced: own .eng file by the file picker; a malformed one is explained with its line", async () => {
    const eng = "; test motor\r\nT10 18 70 0 0.01 0.02 Test\r\n 0.1 10\r\n 0.5 10\r\n 1.0 0\r\n";
    await page.getByTestId("motor-file").setInputFiles({ name: "t10.eng", mimeType: "text/plain", buffer: Buffer.from(eng) });
    await page.waitForFunction(() => document.querySelector('[data-testid="motor"]').value === "file");
    await page.waitForFunction(() => document.querySelector('[data-testid="summary-burnout-time"]').innerText === "1 s");
    assert(/Test T10/.test(await text(page, "motor-figures")), await text(page, "motor-figures"));
    const bad = "T10 18 70 0 0.01 0.02 Test\n 0.1 10\n 0.5 ten\n";
    await page.getByTestId("motor-file").setInputFiles({ name: "bad.eng", mimeType: "text/plain", buffer: Buffer.from(bad) });
    await page.waitForFunction(() => /line 3/.test(document.querySelector('[data-testid="motor-error"]').innerText));
    await page.getByTestId("motor").selectOption("C6");
  });

  await check("advanced: a huge .eng file is refused at once, the page stays responsive", async () => {
    const lines = (n) => "X9 98 700 P 3.1 5.2 Test\n" + Array.from({ length: n }, (_, i) => `${((i + 1) * 2 / n).toFixed(9)} ${i + 1 === n ? 0 : 1500}`).join("\n");
    const started = Date.now();
    await page.getByTestId("motor-file").setInputFiles({ name: "long.eng", mimeType: "text/plain", buffer: Buffer.from(lines(20000)) });
    await page.waitForFunction(() => /more than 10 000 time-thrust points/.test(document.querySelector('[data-testid="motor-error"]').innerText));
    await page.getByTestId("motor-file").setInputFiles({ name: "huge.eng", mimeType: "text/plain", buffer: Buffer.alloc(3 * 1024 * 1024, "1 2\n") });
    await page.waitForFunction(() => /huge\.eng is 3 MB: the page reads .* up to 1 MB/.test(document.querySelector('[data-testid="motor-error"]').innerText));
    assert(Date.now() - started < 5000, `took ${Date.now() - started} ms`);
    await page.getByTestId("motor").selectOption("C6");
  });

  await check("advanced: save the scenario and load it back", async () => {
    const saved = await downloaded(page, "save-scenario");
    assert(saved.version === 1 && saved.stages[0].motor.name === "C6" && saved.atmosphere === "us1976", JSON.stringify(saved).slice(0, 200));
    assert(saved.stages[0].dry_mass_kg === 0.0369, `dry mass ${saved.stages[0].dry_mass_kg}`);
    await page.getByTestId("reset").click();
    await apogeeIs(page, "40 070 m");
    await page.getByTestId("load-scenario").setInputFiles({ name: "c6.json", mimeType: "application/json", buffer: Buffer.from(JSON.stringify(saved)) });
    await page.waitForFunction(() => /Deployment/.test(document.querySelector('[data-testid="events"]').innerText));
    assert(/Loaded c6\.json/.test(await text(page, "scenario-status")), await text(page, "scenario-status"));
    assert((await page.getByTestId("initial-mass-number").inputValue()) === "0.06", "initial mass after loading");
    await page.getByTestId("load-scenario").setInputFiles({ name: "broken.json", mimeType: "application/json", buffer: Buffer.from("{\"version\": 1,") });
    await page.waitForFunction(() => /broken\.json/.test(document.querySelector('[data-testid="scenario-status"]').innerText));
    // Another kind of file: what it is not, and what a scenario file looks like.
    const csv = "time_s,altitude_m\n0,0\n0.1,1.2\n";
    await page.getByTestId("load-scenario").setInputFiles({ name: "altimeter.csv", mimeType: "text/csv", buffer: Buffer.from(csv) });
    await page.waitForFunction(() => /altimeter\.csv/.test(document.querySelector('[data-testid="scenario-status"]').innerText));
    const status = await text(page, "scenario-status");
    assert(status.startsWith("altimeter.csv is not a scenario file: ") && status.includes('{"version": 1') && /Save scenario/.test(status), status);
    await page.getByTestId("reset").click();
    await apogeeIs(page, "40 070 m");
  });

  await check("advanced: a motor swap keeps the airframe and changes the liftoff mass; the example's description goes once the rocket is no longer it", async () => {
    await page.getByTestId("examples").selectOption("estes-c6-parachute");
    await page.waitForFunction(() => /C6-5/.test(document.querySelector('[data-testid="examples-description"]').innerText));
    assert((await page.getByTestId("initial-mass-number").inputValue()) === "0.0581", await page.getByTestId("initial-mass-number").inputValue());
    await page.getByTestId("motor").selectOption("B6-0");
    await page.waitForFunction(() => /B6-0/.test(document.querySelector('[data-testid="motor-figures"]').innerText));
    const loaded = Number(/([\d.]+) g loaded/.exec(await text(page, "motor-figures"))[1]);
    const initial = Number(await page.getByTestId("initial-mass-number").inputValue());
    // The airframe of 35 g with the B6-0 in it.
    assert(Math.abs(initial - (0.035 + loaded / 1000)) < 2e-4, `initial mass ${initial} kg with a ${loaded} g motor in the 35 g airframe`);
    const description = await text(page, "examples-description");
    assert(!/C6-5/.test(description), `still described as the example: ${description}`);
    await page.getByTestId("reset").click();
    await apogeeIs(page, "40 070 m");
  });

  await check("one input event's work is bounded: the costliest flights the budget allows are refused within a second, the last valid flight stays", async () => {
    // The flights that use the whole step budget, each model at its dearest (tests/scenarios);
    // the page leaves a refused flight's core time on <html data-simulate-ms>.
    const directory = resolve(new URL("../..", import.meta.url).pathname, "tests/scenarios");
    // The second is meant at the machine speed of the performance budgets
    // (docs/performance.md). Shared machines have spells several times slower, so the limit
    // is the second or a hundred fine-stepped report flights, measured here and now, whichever
    // is longer. It still fails for a budget that no longer
    // bounds the work, or lets through well over a hundred fine-stepped flights' worth.
    const reference = await referenceFlightMs(page);
    const limitMs = Math.max(1000, 100 * reference);
    const measured = [];
    const budgets = ["budget-fixed-step", "budget-adaptive", "budget-adaptive-us1976"];
    for (const file of budgets.flatMap((name) => [`${name}.json`, `${name}-windy.json`])) {
      await page.evaluate(() => delete document.documentElement.dataset.simulateMs);
      await page.getByTestId("load-scenario").setInputFiles(resolve(directory, file));
      await page.waitForFunction((f) => document.querySelector('[data-testid="scenario-status"]').innerText.includes(f), file);
      await page.waitForFunction(() => document.documentElement.dataset.simulateMs !== undefined);
      const ms = Number(await page.evaluate(() => document.documentElement.dataset.simulateMs));
      measured.push(`${file}: ${ms.toFixed(0)} ms`);
      assert(ms < limitMs, `${file} took ${ms} ms in the page (limit ${limitMs.toFixed(0)} ms)`);
      await page.getByTestId("stale-note").waitFor();
      const note = await text(page, "stale-note");
      assert(/time step|tolerance/i.test(note), `${file}: ${note}`);
      await apogeeIs(page, "40 070 m");
    }
    console.log(`    worst cases in the page: ${measured.join(", ")} (limit ${limitMs.toFixed(0)} ms: the report's example at dt 0.001 s took ${reference.toFixed(1)} ms)`);
    await page.getByTestId("reset").click();
    await apogeeIs(page, "40 070 m");
  });

  await check("the charts mark every event of the two-stage example with a parachute, and the table lists them", async () => {
    await page.getByTestId("examples").selectOption("two-stage");
    await page.waitForFunction(() => /Ignition 2/.test(document.querySelector('canvas[data-testid="chart-altitude"]').dataset.markers));
    const expected = "Liftoff,Burnout 1,Separation 1,Ignition 2,Max Q,Burnout 2,Apogee,Deployment,Landing";
    for (const id of ["altitude", "velocity", "acceleration"]) {
      const markers = await page.locator(`canvas[data-testid="chart-${id}"]`).getAttribute("data-markers");
      assert(markers === expected, `${id}: ${markers}`);
    }
    const table = await text(page, "events");
    for (const row of ["Separation (stage 1)", "Ignition (stage 2)", "Burnout (stage 2)", "Deployment", "Max Q", "Landing"]) {
      assert(table.includes(row), `no ${row} in the events table`);
    }
    await page.getByTestId("reset").click();
    await apogeeIs(page, "40 070 m");
  });

  await check("advanced: a second stage ignites after the first burns out", async () => {
    await page.getByTestId("motor").selectOption("C6");
    await page.getByTestId("initial-mass-number").fill("0.12");
    await page.getByTestId("drag-coefficient-number").fill("0.45");
    await page.getByTestId("cross-sectional-area-number").fill("0.00048");
    await page.getByTestId("time-step-number").fill("0.01");
    await page.getByTestId("add-stage").click();
    await page.waitForFunction(() => /Ignition \(stage 2\)/.test(document.querySelector('[data-testid="events"]').innerText));
    const events = await text(page, "events");
    assert(/Separation \(stage 1\)/.test(events) && /Burnout \(stage 2\)/.test(events), events);
    assert(/Stage 2 burnout/.test(await text(page, "summary")), "summary lacks the stage 2 burnout");
    const saved = await downloaded(page, "save-scenario");
    assert(saved.stages.length === 2 && saved.stages[1].ignition_delay_s === 0.2, JSON.stringify(saved.stages));
    await page.getByTestId("initial-mass-number").fill("0.05");
    await page.waitForFunction(() => /upper stages/.test(document.querySelector('[data-testid="initial-mass-error"]').innerText));
    await page.getByTestId("reset").click();
    await apogeeIs(page, "40 070 m");
  });

  await check("advanced: the launch rail and the wind tilt the flight, name their bearings, and refuse an impossible tilt beside its box", async () => {
    await page.getByTestId("reset").click();
    await apogeeIs(page, "40 070 m");
    if (!(await page.locator("details.advanced").evaluate((d) => d.open))) await page.locator("details.advanced > summary").click();
    assert((await page.getByTestId("summary-landing-east").count()) === 0, "a vertical flight in still air has no landing point");
    const type = async (id, value) => {
      await page.getByTestId(id).fill(value);
      await page.getByTestId(id).blur();
    };
    await type("launch-rail-length", "2");
    await type("rail-tilt-from-vertical", "10");
    await type("tilted-towards", "90");
    await page.waitForFunction(() => document.querySelector('[data-testid="summary-landing-east"]') !== null);
    const landingEast = async () => Number(await page.getByTestId("summary-landing-east").getAttribute("data-value"));
    const still = await landingEast();
    assert(still > 1000, `tilted east in still air it lands east: ${still} m`);
    await type("wind-speed", "5");
    await type("wind-from", "270");
    await page.waitForFunction((before) => Number(document.querySelector('[data-testid="summary-landing-east"]').dataset.value) !== before, still);
    assert((await text(page, "rail-compass")) === "(E)" && (await text(page, "wind-compass")) === "(W)", "compass points");
    // A bearing may be typed as a compass point: "sw" is 225°, shown as degrees once left.
    await type("wind-from", "sw");
    await page.waitForFunction(() => document.querySelector('[data-testid="wind-compass"]').innerText === "(SW)");
    assert((await page.getByTestId("wind-from").inputValue()) === "225", await page.getByTestId("wind-from").inputValue());
    await type("wind-from", "270");
    await page.waitForFunction(() => document.querySelector('[data-testid="wind-compass"]').innerText === "(W)");
    const windy = await landingEast();
    // A rocket without a parachute turns into the wind (weathercocks): it lands upwind of
    // where it would in still air.
    assert(windy < still, `into a west wind it lands west of ${still} m: ${windy} m`);
    for (const view of ["side-view", "top-view"]) {
      await page.getByTestId(view).waitFor();
      const label = await page.getByTestId(view).getAttribute("aria-label");
      assert(/view/.test(label), `${view}: ${label}`);
    }
    assert(/m\/s at/.test(await text(page, "summary-rail-exit-speed")), await text(page, "summary-rail-exit-speed"));
    await type("rail-tilt-from-vertical", "86");
    await page.waitForFunction(() => /85/.test(document.querySelector('[data-testid="rail-tilt-from-vertical-error"]').innerText));
    const message = await text(page, "rail-tilt-from-vertical-error");
    assert(/Rail tilt from vertical: must be between 0 and 85°, not 86°/.test(message), message);
    await page.getByTestId("reset").click();
    await apogeeIs(page, "40 070 m");
  });

  await check("advanced: a parachute opened fast is warned of; the delay that opens it nearest apogee is offered and chosen in one click", async () => {
    await page.getByTestId("examples").selectOption("estes-c6-parachute");
    await page.waitForFunction(() => document.querySelector("#parachute-opening")?.value === "5");
    await page.locator("#parachute-opening").fill("3");
    await page.locator("#parachute-opening").press("Enter");
    await page.waitForFunction(() => /faster than the 20 m\/s a parachute takes/.test(document.querySelector('[data-testid="summary-deployment-speed"]').innerText));
    assert(/The parachute opens at 3\d\.\d m\/s, faster than 20 m\/s/.test(await text(page, "summary-warnings")), await text(page, "summary-warnings"));
    const opens = await text(page, "parachute-opens");
    assert(/^The parachute opens 3\.\d\s+s before apogee, at 3\d\.\d+ m\/s\.$/.test(opens), opens);
    const offer = await text(page, "delay-suggestion");
    assert(/^C6-7 opens 0\.5\d\s+s after apogee, at 5\.\d+ m\/s\. Choose C6-7$/.test(offer), offer);
    await page.getByTestId("choose-delay").click();
    await page.waitForFunction(() => document.querySelector("#parachute-opening").value === "7");
    await page.waitForFunction(() => document.querySelector('[data-testid="delay-suggestion"]').hidden);
    assert(/after apogee, at 5\.\d+ m\/s/.test(await text(page, "parachute-opens")), await text(page, "parachute-opens"));
    await page.waitForFunction(() => /^[0-9.]+ m\/s$/.test(document.querySelector('[data-testid="summary-deployment-speed"]').innerText));
    assert(!/The parachute opens/.test(await text(page, "summary-warnings")), await text(page, "summary-warnings"));
    await page.getByTestId("reset").click();
  });
}
