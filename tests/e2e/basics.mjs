// The report's seven inputs: loading, the summary, sliders and boxes, typed values, errors.
import { waitForRenders, chartPixels } from "./harness.mjs";
import { check, assert, text, apogeeIs } from "./checks.mjs";

export async function basics(page, url) {
  await check("page loads and draws three charts", async () => {
    await page.goto(url);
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
    assert((await page.getByTestId("examples").inputValue()) === "report-example", "the example select names the report's rocket");
  });

  await check("every input has a labelled slider and number box with its unit and slider ends", async () => {
    for (const [name, unit] of [
      ["Initial mass", "kg"], ["Fuel mass", "kg"], ["Thrust", "N"], ["Burn rate", "kg/s"],
      ["Drag coefficient", "dimensionless"], ["Cross-sectional area", "m²"], ["Time step", "s"],
    ]) {
      const slider = page.getByRole("slider", { name: `${name} (${unit})` });
      const box = page.getByRole("textbox", { name: `${name} (${unit})` });
      assert((await slider.count()) === 1, `slider for ${name}`);
      assert((await box.count()) === 1, `number box for ${name}`);
    }
    const ends = await page.locator('[data-testid="control-thrust"] .slider-ends').innerText();
    assert(/1 N/.test(ends) && /100 000 000 N/.test(ends), `thrust slider ends: ${ends}`);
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

  await check("keyboard: arrows step through round values, PageUp/PageDown, Home/End", async () => {
    const slider = page.getByTestId("drag-coefficient-slider");
    const box = page.getByTestId("drag-coefficient-number");
    await slider.focus();
    for (const [key, shown] of [["Home", "0"], ["ArrowRight", "0.01"], ["PageUp", "0.21"], ["PageDown", "0.01"], ["End", "2"]]) {
      await page.keyboard.press(key);
      assert((await box.inputValue()) === shown, `${key} gave ${await box.inputValue()}, not ${shown}`);
    }
    await page.getByTestId("reset").click();
    const mass = page.getByTestId("initial-mass-number");
    await page.getByTestId("initial-mass-slider").focus();
    const steps = [];
    for (const key of ["ArrowLeft", "ArrowLeft", "ArrowRight", "ArrowRight", "ArrowRight"]) {
      await page.keyboard.press(key);
      steps.push(await mass.inputValue());
    }
    assert(steps.join(",") === "950,900,950,1 000,1 100", `initial mass steps ${steps}`);
  });

  await check("reset restores the report's example", async () => {
    await page.getByTestId("reset").click();
    await apogeeIs(page, "40 070 m");
  });

  await check("typed values as people type them: groups, decimal comma, exponent", async () => {
    await page.getByTestId("thrust-number").fill("20 000");
    await page.getByTestId("drag-coefficient-number").fill("0,2");
    await page.getByTestId("cross-sectional-area-number").fill("5e-1");
    await page.waitForTimeout(100);
    for (const id of ["thrust", "drag-coefficient", "cross-sectional-area"]) {
      assert((await text(page, `${id}-error`)) === "", `${id}: ${await text(page, `${id}-error`)}`);
    }
    assert((await text(page, "summary-apogee")) === "40 070 m", "the same rocket");
    await page.getByTestId("initial-mass-number").fill("2 900 000");
    await page.getByTestId("thrust-number").fill("35 000 000");
    await page.waitForTimeout(100);
    assert((await text(page, "initial-mass-error")) === "", `a Saturn V's mass: ${await text(page, "initial-mass-error")}`);
    assert((await text(page, "outcome")) === "Flew and landed", await text(page, "outcome"));
    await page.getByTestId("reset").click();
  });

  await check("fuel heavier than the rocket: message beside the field, charts kept and dimmed", async () => {
    const before = await chartPixels(page);
    await page.getByTestId("fuel-mass-number").fill("1500");
    await page.waitForTimeout(200);
    const message = await text(page, "fuel-mass-error");
    assert(/more than the 1 500 kg of fuel it includes/.test(message), `message: ${message}`);
    assert(await page.getByTestId("stale-note").isVisible(), "stale note hidden");
    assert(/Fuel mass/.test(await text(page, "stale-note")), await text(page, "stale-note"));
    const dimmed = await page.evaluate(() => getComputedStyle(document.querySelector("canvas")).opacity);
    assert(Number(dimmed) < 1, `charts not dimmed (opacity ${dimmed})`);
    const after = await chartPixels(page);
    assert(after.every((c, i) => c.hash === before[i].hash), "charts changed for invalid input");
    assert((await text(page, "summary-apogee")) === "40 070 m", "summary changed for invalid input");
  });

  await check("empty, non-numeric and out-of-range input get messages that say what is accepted", async () => {
    await page.getByTestId("fuel-mass-number").fill("500");
    await page.getByTestId("thrust-number").fill("");
    await page.waitForTimeout(100);
    assert(/enter a number/.test(await text(page, "thrust-error")), "empty thrust");
    await page.getByTestId("thrust-number").fill("lots");
    await page.waitForTimeout(100);
    assert(/is not a number/.test(await text(page, "thrust-error")), "non-numeric thrust");
    await page.getByTestId("time-step-number").fill("20");
    await page.waitForTimeout(100);
    const limits = await text(page, "time-step-error");
    assert(/between 0.000 001 and 10 s, not 20 s/.test(limits), `time step: ${limits}`);
    await page.getByTestId("time-step-number").fill("0.1");
    await page.getByTestId("thrust-number").fill("20000");
    await page.waitForTimeout(100);
    assert((await text(page, "thrust-error")) === "", "error not cleared");
  });

  await check("a rocket too heavy to lift off gets a clear outcome", async () => {
    await page.getByTestId("thrust-number").fill("4000");
    await page.waitForFunction(() => /Does not lift off/.test(document.querySelector('[data-testid="outcome"]').innerText));
    assert(/thrust 4 000 N is less than its weight 4 905 N/.test(await text(page, "outcome")), await text(page, "outcome"));
    await page.getByTestId("reset").click();
    await apogeeIs(page, "40 070 m");
  });
}
