// What the page looks like at laptop, projector and phone sizes, and on HiDPI screens.
import { waitForRenders, REPORT_CHARTS } from "./harness.mjs";
import { check, assert } from "./checks.mjs";

export const SIZES = [["laptop", 1366, 768], ["projector", 1920, 1080], ["phone", 390, 844]];

export async function layout(browser, page, url, screenshots, consoleErrors) {
  await check("no horizontal scroll at laptop, projector and phone sizes; charts follow the window; screenshots", async () => {
    await page.goto(url);
    await waitForRenders(page, 1);
    for (const [name, width, height] of SIZES) {
      await page.setViewportSize({ width, height });
      await page.waitForTimeout(300);
      const overflow = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
      assert(overflow <= 0, `${width}×${height}: ${overflow} px of horizontal scroll`);
      const sizes = await page.evaluate((selector) =>
        [...document.querySelectorAll(selector)].map((c) => [c.width, c.clientWidth]), REPORT_CHARTS);
      assert(sizes.every(([w, css]) => w === css), `canvas not resized with the window: ${JSON.stringify(sizes)}`);
      await page.screenshot({ path: `${screenshots}/app-${name}-${width}x${height}.png`, fullPage: true });
    }
    await page.setViewportSize({ width: 1366, height: 768 });
  });

  await check("sharp on HiDPI: canvas pixels = CSS pixels × devicePixelRatio", async () => {
    const hidpi = await browser.newPage({ viewport: { width: 1366, height: 768 }, deviceScaleFactor: 2 });
    hidpi.on("pageerror", (error) => consoleErrors.push(String(error)));
    await hidpi.goto(url);
    await waitForRenders(hidpi, 1);
    const sizes = await hidpi.evaluate((selector) =>
      [...document.querySelectorAll(selector)].map((c) => [c.width, c.clientWidth, c.height, c.clientHeight]), REPORT_CHARTS);
    assert(sizes.every(([w, cw, h, ch]) => w === 2 * cw && h === 2 * ch), `not scaled: ${JSON.stringify(sizes)}`);
    await hidpi.screenshot({ path: `${screenshots}/app-laptop-1366x768@2x.png` });
    await hidpi.close();
  });
}
