// What the page looks like at laptop, projector and phone sizes, and on HiDPI screens.
import { waitForRenders, REPORT_CHARTS } from "./harness.mjs";
import { check, assert } from "./checks.mjs";

export const SIZES = [["laptop", 1366, 768], ["projector", 1920, 1080], ["small-laptop", 1024, 768], ["phone", 390, 844]];

/** Sizes at which the report's three charts must be wholly in view without scrolling. */
const CHARTS_IN_VIEW = ["laptop", "projector"];

export async function layout(browser, page, url, screenshots, consoleErrors) {
  await check("no horizontal scroll at laptop, projector, small-laptop and phone sizes; all three charts in view on a laptop and a projector; screenshots", async () => {
    await page.goto(url);
    await waitForRenders(page, 1);
    for (const [name, width, height] of SIZES) {
      await page.setViewportSize({ width, height });
      await page.waitForTimeout(300);
      const overflow = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
      assert(overflow <= 0, `${width}×${height}: ${overflow} px of horizontal scroll`);
      const sizes = await page.evaluate((selector) =>
        [...document.querySelectorAll(selector)].map((c) => [c.width, c.clientWidth]), REPORT_CHARTS);
      assert(sizes.every(([w, css]) => Math.abs(w - css) <= 1), `canvas not resized with the window: ${JSON.stringify(sizes)}`);
      if (CHARTS_IN_VIEW.includes(name)) {
        const bottoms = await page.evaluate((selector) =>
          [...document.querySelectorAll(selector)].map((c) => Math.ceil(c.getBoundingClientRect().bottom)), REPORT_CHARTS);
        assert(bottoms.every((b) => b <= height), `${width}×${height}: charts end at ${bottoms} px`);
      }
      if (name === "projector") {
        // Wide charts draw larger text: 11 px labels are too small on a projector.
        const label = Number(await page.getByTestId("chart-altitude").getAttribute("data-label-px"));
        assert(label >= 16, `labels of ${label} px on a projector`);
      }
      await page.screenshot({ path: `${screenshots}/app-${name}-${width}x${height}.png`, fullPage: true });
    }
    await page.setViewportSize({ width: 1366, height: 768 });
  });

  await check("the inputs panel holds its controls: with the advanced models, a parachute and a second stage open, nothing sticks out past its border at laptop, projector, small-laptop and phone sizes", async () => {
    const inputs = await browser.newPage({ viewport: { width: 1366, height: 768 } });
    inputs.on("pageerror", (error) => consoleErrors.push(String(error)));
    await inputs.goto(url);
    await waitForRenders(inputs, 1);
    await inputs.locator("details.advanced > summary").click();
    await inputs.getByTestId("examples").selectOption("estes-c6-parachute");
    await inputs.getByTestId("add-stage").click();
    await inputs.getByTestId("stage-2").waitFor();
    for (const [, width, height] of SIZES) {
      await inputs.setViewportSize({ width, height });
      await inputs.waitForTimeout(200);
      const outside = await inputs.evaluate(() => {
        const panel = document.querySelector(".inputs");
        const style = getComputedStyle(panel);
        const box = panel.getBoundingClientRect();
        const inner = { left: box.left + parseFloat(style.borderLeftWidth), right: box.right - parseFloat(style.borderRightWidth) };
        return [...panel.querySelectorAll("*")]
          .filter((e) => e.getClientRects().length > 0)
          .map((e) => [e.dataset.testid || e.id || `${e.tagName.toLowerCase()}.${e.className}`, e.getBoundingClientRect()])
          .filter(([, r]) => r.width > 0 && (r.right > inner.right + 0.5 || r.left < inner.left - 0.5))
          .map(([name, r]) => `${name} ${Math.round(r.left - inner.left)}..${Math.round(r.right - inner.right)} px`);
      });
      assert(outside.length === 0, `${width}×${height}: past the panel's border: ${outside.slice(0, 8).join(", ")}`);
    }
    await inputs.close();
  });

  await check("sharp on HiDPI: canvas pixels = CSS pixels × devicePixelRatio", async () => {
    const hidpi = await browser.newPage({ viewport: { width: 1366, height: 768 }, deviceScaleFactor: 2 });
    hidpi.on("pageerror", (error) => consoleErrors.push(String(error)));
    await hidpi.goto(url);
    await waitForRenders(hidpi, 1);
    const sizes = await hidpi.evaluate((selector) =>
      [...document.querySelectorAll(selector)].map((c) => [c.width, c.clientWidth, c.height, c.clientHeight]), REPORT_CHARTS);
    // clientWidth/Height are CSS sizes rounded to whole pixels; the canvas is the exact CSS size
    // times two, rounded: within a device pixel of twice the rounded size.
    const near = (device, css) => Math.abs(device - 2 * css) <= 1;
    assert(sizes.every(([w, cw, h, ch]) => near(w, cw) && near(h, ch)), `not scaled: ${JSON.stringify(sizes)}`);
    await hidpi.screenshot({ path: `${screenshots}/app-laptop-1366x768@2x.png` });
    await hidpi.close();
  });

  await check("a flight off the vertical at 1366×768: the model rocket in a breeze draws its side and top views wholly in the first screen beside the three charts, its velocity chart with the speed along the path named in the caption; 1920×1080 too", async () => {
    const windy = await browser.newPage({ viewport: { width: 1366, height: 768 } });
    windy.on("pageerror", (error) => consoleErrors.push(String(error)));
    await windy.goto(url);
    await waitForRenders(windy, 1);
    await windy.getByTestId("examples").selectOption("model-rocket-breeze");
    await windy.waitForFunction(() => document.querySelector("[data-testid=chart-velocity]")?.dataset.lines === "2");
    for (const [width, height] of [[1366, 768], [1920, 1080]]) {
      await windy.setViewportSize({ width, height });
      await windy.evaluate(() => window.scrollTo(0, 0));
      await windy.waitForTimeout(300);
      for (const view of ["side-view", "top-view"]) {
        await windy.waitForFunction((id) => Number(document.querySelector(`[data-testid=${id}]`)?.dataset.renderCount ?? 0) >= 1, view);
        const box = await windy.getByTestId(view).boundingBox();
        assert(box && box.height >= 120 && box.y >= 0 && box.y + box.height <= height, `${width}×${height}: ${view} at ${JSON.stringify(box)}`);
      }
      const bottoms = await windy.evaluate((selector) =>
        [...document.querySelectorAll(selector)].map((c) => Math.ceil(c.getBoundingClientRect().bottom)), REPORT_CHARTS);
      assert(bottoms.every((b) => b <= height), `${width}×${height}: charts end at ${bottoms} px`);
      const overflow = await windy.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
      assert(overflow <= 0, `${width}×${height}: ${overflow} px of horizontal scroll`);
    }
    await windy.setViewportSize({ width: 1366, height: 768 });
    const legend = await windy.getByTestId("velocity-legend").innerText();
    assert(/Vertical velocity and\s+speed along the path \(m\/s\)/.test(legend), legend);
    const label = await windy.getByTestId("chart-velocity").getAttribute("aria-label");
    assert(/^Vertical velocity and speed along the path against time/.test(label), label);
    // The summary's figures scroll in their box: the last of them is reachable there.
    const scrolls = await windy.locator(".summary .figures").evaluate((box) => box.scrollHeight > box.clientHeight);
    assert(scrolls, "the figures do not scroll in their box");
    await windy.screenshot({ path: `${screenshots}/app-windy-laptop-1366x768.png` });
    await windy.close();
  });
}
