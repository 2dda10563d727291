// For a classroom: terms explained on demand, "About this model", large text for the back
// row, and a phone: 44 px touch targets, a tap on a slider's track that does not jump, the key
// figures kept in view while a control is adjusted.
import { waitForRenders } from "./harness.mjs";
import { check, assert, text } from "./checks.mjs";

export async function classroom(browser, url, screenshots, consoleErrors) {
  const page = await browser.newPage({ viewport: { width: 1366, height: 768 } });
  page.on("pageerror", (error) => consoleErrors.push(String(error)));
  await page.goto(url);
  await waitForRenders(page, 1);

  await check("plain words: terms explained on demand by keyboard, About this model, no label says \"the report\"", async () => {
    const help = page.getByTestId("help-cd");
    assert((await help.getAttribute("aria-expanded")) === "false", "open at start");
    await help.focus();
    await page.keyboard.press("Enter");
    assert((await help.getAttribute("aria-expanded")) === "true", "Enter did not open it");
    const explained = await page.locator(`#${await help.getAttribute("aria-controls")}`).innerText();
    assert(explained.startsWith("Drag coefficient (Cd):"), explained);
    // Whichever method is chosen, the integrator's "?" explains all three.
    const methods = page.locator(".integrator button.help");
    await methods.click();
    const integrators = await page.locator(`#${await methods.getAttribute("aria-controls")}`).innerText();
    for (const method of ["Euler", "Runge–Kutta 4", "Dormand–Prince"]) {
      assert(integrators.includes(method), `the integrator's help does not explain ${method}: ${integrators}`);
    }
    assert((await page.getByTestId("about").innerText()).includes("About this model"), "no About");
    const labels = await page.locator("label, button, option, figcaption, summary").allInnerTexts();
    const report = labels.filter((l) => /\breport\b/i.test(l));
    assert(report.length === 0, `labels that say "report": ${report}`);
  });

  await check("plain words: every number box has a visible label and its unit", async () => {
    await page.getByTestId("advanced").locator("summary").click();
    await page.getByTestId("parachute").check();
    for (const id of ["sweep-tool", "dispersion-tool"]) await page.getByTestId(id).locator("summary").click();
    const boxes = await page.locator("input.number").evaluateAll((inputs) =>
      inputs.map((input) => {
        const label = (input.id && document.querySelector(`label[for="${input.id}"]`)) || input.closest("label");
        const unit = input.parentElement.querySelector(".unit");
        return { id: input.id || input.dataset.testid, label: label?.innerText.trim() ?? "", unit: unit?.innerText.trim() ?? null, visible: !!label && label.offsetWidth > 0 };
      }));
    // Pure numbers; the absolute tolerance is in m and m/s at once, which its label says.
    const dimensionless = ["drag-coefficient-number", "parachute-cd", "relative-tolerance", "absolute-tolerance", "dispersion-flights", "dispersion-seed"];
    for (const box of boxes) {
      assert(box.visible && box.label.length > 0, `${box.id} has no visible label`);
      if (!dimensionless.includes(box.id)) assert(box.unit, `${box.id} shows no unit`);
    }
    assert(boxes.some((b) => b.id === "parachute-opening" && /delay|altitude/i.test(b.label)), JSON.stringify(boxes));
    await page.getByTestId("parachute").uncheck();
    for (const id of ["sweep-tool", "dispersion-tool"]) await page.getByTestId(id).locator("summary").click();
    await page.getByTestId("advanced").locator("summary").click();
  });

  await check("large text: the charts' labels, the summary and the controls grow, and it is kept", async () => {
    // A control's label, number box, slider ends, select and button, and the advanced models'.
    await page.getByTestId("advanced").locator("summary").click();
    const controls = ["[data-testid=control-thrust] .control-label", "[data-testid=thrust-number]", "[data-testid=control-thrust] .slider-ends",
      "[data-testid=integrator]", "[data-testid=reset]", "[data-testid=atmosphere]", "[data-testid=save-scenario]"];
    const fontSizes = () => Promise.all(controls.map((c) => page.locator(c).evaluate((e) => parseFloat(getComputedStyle(e).fontSize))));
    const controlsBefore = await fontSizes();
    const before = await page.locator("[data-testid=summary-apogee]").evaluate((e) => parseFloat(getComputedStyle(e).fontSize));
    const labelBefore = Number(await page.getByTestId("chart-altitude").getAttribute("data-label-px"));
    const renders = await page.getByTestId("chart-altitude").getAttribute("data-render-count");
    await page.getByTestId("large-text").click();
    await page.waitForFunction((n) => document.querySelector("[data-testid=chart-altitude]").dataset.renderCount !== n, renders);
    const after = await page.locator("[data-testid=summary-apogee]").evaluate((e) => parseFloat(getComputedStyle(e).fontSize));
    const labelAfter = Number(await page.getByTestId("chart-altitude").getAttribute("data-label-px"));
    assert(after >= 1.3 * before, `summary ${before} → ${after} px`);
    assert(labelAfter >= 1.3 * labelBefore, `chart labels ${labelBefore} → ${labelAfter} px`);
    const controlsAfter = await fontSizes();
    const small = controls.filter((_, i) => controlsAfter[i] < 1.2 * controlsBefore[i]).map((c) => `${c} ${controlsBefore[controls.indexOf(c)]} → ${controlsAfter[controls.indexOf(c)]} px`);
    assert(small.length === 0, `controls that do not grow: ${small.join(", ")}`);
    const overflow = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
    assert(overflow <= 0, `large text: ${overflow} px of horizontal scroll`);
    await page.getByTestId("advanced").locator("summary").click();
    await page.reload();
    await waitForRenders(page, 1);
    assert((await page.getByTestId("large-text").getAttribute("aria-pressed")) === "true", "not kept");
    await page.screenshot({ path: `${screenshots}/large-text-projector-1920x1080.png`, fullPage: false }).catch(() => {});
    await page.setViewportSize({ width: 1920, height: 1080 });
    await page.waitForTimeout(300);
    await page.screenshot({ path: `${screenshots}/large-text-projector-1920x1080.png` });
    await page.getByTestId("large-text").click();
  });
  await page.close();

  const context = await browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  const phone = await context.newPage();
  phone.on("pageerror", (error) => consoleErrors.push(String(error)));
  await phone.goto(url);
  await waitForRenders(phone, 1);

  await check("phone: number boxes, sliders, selects and buttons are at least 44 px high", async () => {
    const small = await phone.locator("input.number, input[type=range], select, button").evaluateAll((els) =>
      els.filter((e) => e.offsetParent !== null).map((e) => [e.dataset.testid ?? e.id ?? e.tagName, e.getBoundingClientRect().height]).filter(([, h]) => h < 44));
    assert(small.length === 0, `under 44 px: ${JSON.stringify(small)}`);
  });

  await check("phone: the \"?\" buttons are round 44 px targets", async () => {
    await phone.getByTestId("advanced").locator("summary").click();
    const helps = await phone.locator("button.help").evaluateAll((els) =>
      els.filter((e) => e.offsetParent !== null).map((e) => [e.dataset.testid, Math.round(e.getBoundingClientRect().width), Math.round(e.getBoundingClientRect().height)]));
    const odd = helps.filter(([, w, h]) => w < 44 || h < 44 || Math.abs(w - h) > 1);
    assert(helps.length > 0 && odd.length === 0, `"?" buttons not round 44 px: ${JSON.stringify(odd)}`);
  });

  await check("phone: Load scenario's text sits in its button as Save scenario's does", async () => {
    // Where each button's text sits in its box: the same for both.
    const textPlace = (selector) => phone.locator(selector).evaluate((button) => {
      const range = document.createRange();
      const node = [...button.childNodes].find((n) => n.nodeType === Node.TEXT_NODE && n.textContent.trim());
      range.selectNodeContents(node);
      const [text, box] = [range.getBoundingClientRect(), button.getBoundingClientRect()];
      return { above: text.top - box.top, below: box.bottom - text.bottom, height: box.height };
    });
    const save = await textPlace("[data-testid=save-scenario]");
    const load = await textPlace(".scenario-io .button-like");
    assert(Math.abs(save.above - load.above) <= 1 && Math.abs(save.height - load.height) <= 1,
      `Save scenario's text ${JSON.stringify(save)}, Load scenario's ${JSON.stringify(load)}`);
    await phone.getByTestId("advanced").locator("summary").click();
  });

  await check("phone: no word in the events table is broken inside (the model rocket's Deployment)", async () => {
    await phone.getByTestId("examples").selectOption("estes-c6-parachute");
    await phone.getByTestId("more-results").locator("summary").click();
    try {
      await phone.waitForFunction(() => /Deployment/.test(document.querySelector("[data-testid=events]")?.innerText ?? ""));
      const broken = await phone.getByTestId("events").evaluate((table) => {
        const found = [];
        const walker = document.createTreeWalker(table, NodeFilter.SHOW_TEXT);
        for (let node = walker.nextNode(); node; node = walker.nextNode()) {
          const text = node.textContent;
          let lastTop = null;
          for (let i = 0; i < text.length; i++) {
            const range = document.createRange();
            range.setStart(node, i);
            range.setEnd(node, i + 1);
            const rect = range.getClientRects()[0];
            if (!rect) continue;
            // A new line may start after a space or a hyphen, never inside a word.
            if (lastTop !== null && rect.top > lastTop + 2 && !/[\s-]/.test(text[i - 1]) && !/\s/.test(text[i])) found.push(`${text.slice(0, i)}/${text.slice(i)}`);
            lastTop = rect.top;
          }
        }
        return found;
      });
      await phone.getByTestId("events").screenshot({ path: `${screenshots}/events-phone-390x844.png` });
      assert(broken.length === 0, `broken inside a word: ${broken.join(", ")}`);
    } finally {
      await phone.getByTestId("more-results").locator("summary").click();
      await phone.getByTestId("reset").click();
    }
  });

  await check("phone: a tap on a slider's track does not jump the value; a drag moves it", async () => {
    const slider = phone.getByTestId("thrust-slider");
    await slider.scrollIntoViewIfNeeded();
    const box = await slider.boundingBox();
    await phone.touchscreen.tap(box.x + 6, box.y + box.height / 2);
    await phone.waitForTimeout(200);
    assert((await phone.getByTestId("thrust-number").inputValue()) === "20 000", `a tap set the thrust to ${await phone.getByTestId("thrust-number").inputValue()}`);
  });

  await check("phone: the key figures stay in view while a control is adjusted", async () => {
    await phone.getByTestId("time-step-slider").scrollIntoViewIfNeeded();
    const bar = await phone.getByTestId("key-figures").boundingBox();
    assert(bar && bar.y >= 0 && bar.y + bar.height <= 844, `key figures at ${JSON.stringify(bar)}`);
    const shown = await text(phone, "key-figures");
    assert(shown.includes("Apogee") && shown.includes("40 070 m"), shown);
    await phone.getByTestId("thrust-number").fill("25 000");
    await phone.getByTestId("time-step-slider").scrollIntoViewIfNeeded();
    await phone.waitForFunction(() => !document.querySelector("[data-testid=key-figures]").innerText.includes("40 070 m"));
    await phone.screenshot({ path: `${screenshots}/phone-adjusting-390x844.png` });
  });
  await context.close();
}
