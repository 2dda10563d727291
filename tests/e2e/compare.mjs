// Comparing flights, reading the charts and taking the results away: pin and change,
// both flights drawn and tabled, the readout on hover and by keyboard, the CSV download equal
// to the command line's, the PNG download's size, the units switch, a shared link with pins.
import { execFileSync } from "node:child_process";
import { mkdtemp, readFile, writeFile } from "node:fs/promises";
import { tmpdir } from "node:os";
import { join, resolve } from "node:path";
import { waitForRenders, REPORT_CHARTS } from "./harness.mjs";
import { check, assert, text } from "./checks.mjs";

/** The pinned flights' first colour, as the charts draw it (`line_css(LineLook::Pinned(0))`). */
const PINNED_RGB = [213, 94, 0];

/** Per report chart, how many pixels are within a small distance of `rgb`. */
async function pixelsOf(page, rgb) {
  return page.evaluate(([selector, [r, g, b]]) =>
    [...document.querySelectorAll(selector)].map((canvas) => {
      const { data } = canvas.getContext("2d").getImageData(0, 0, canvas.width, canvas.height);
      let n = 0;
      for (let i = 0; i < data.length; i += 4) {
        if (Math.abs(data[i] - r) + Math.abs(data[i + 1] - g) + Math.abs(data[i + 2] - b) < 40) n++;
      }
      return n;
    }), [REPORT_CHARTS, rgb]);
}

/** The stored scenario's JSON once the page has written it (0.3 s after the last change). */
async function storedScenario(page) {
  await page.waitForTimeout(500);
  return page.evaluate(() => sessionStorage.getItem("rocket-sim.scenario"));
}

/** Width and height of a PNG from its IHDR chunk. */
function pngSize(bytes) {
  const signature = [137, 80, 78, 71, 13, 10, 26, 10];
  assert(signature.every((b, i) => bytes[i] === b), "not a PNG");
  return { width: bytes.readUInt32BE(16), height: bytes.readUInt32BE(20) };
}

/** The mean grey level (0 black to 255 white) of a PNG, decoded by the page. */
async function meanGrey(page, png) {
  return page.evaluate(async (base64) => {
    const image = new Image();
    image.src = `data:image/png;base64,${base64}`;
    await image.decode();
    const canvas = document.createElement("canvas");
    [canvas.width, canvas.height] = [image.width, image.height];
    const context = canvas.getContext("2d");
    context.drawImage(image, 0, 0);
    const { data } = context.getImageData(0, 0, image.width, image.height);
    let sum = 0;
    for (let i = 0; i < data.length; i += 4) sum += (data[i] + data[i + 1] + data[i + 2]) / 3;
    return sum / (data.length / 4);
  }, png.toString("base64"));
}

/** Texts of `selector`'s elements that an ancestor's overflow cuts off, with how much. */
async function clipped(page, selector) {
  return page.locator(selector).evaluateAll((elements) =>
    elements.flatMap((element) => {
      const box = element.getBoundingClientRect();
      const cut = [];
      for (let a = element.parentElement; a; a = a.parentElement) {
        if (getComputedStyle(a).overflowX === "visible") continue;
        const clip = a.getBoundingClientRect();
        const beyond = Math.max(box.right - clip.right, clip.left - box.left);
        if (beyond > 0.5) cut.push(`"${element.innerText.slice(0, 40)}" by ${Math.round(beyond)} px`);
      }
      return cut;
    }));
}

export async function compare(browser, url, root, screenshots, consoleErrors) {
  const context = await browser.newContext({ viewport: { width: 1366, height: 768 }, acceptDownloads: true });
  const page = await context.newPage();
  page.on("console", (msg) => msg.type() === "error" && consoleErrors.push(msg.text()));
  page.on("pageerror", (error) => consoleErrors.push(String(error)));
  await page.goto(url);
  await waitForRenders(page, 1);

  await check("compare: pin, change, both flights drawn, named in the legend and in the table", async () => {
    assert((await pixelsOf(page, PINNED_RGB)).every((n) => n === 0), "a pinned colour before pinning");
    await page.getByRole("button", { name: /Pin/ }).click();
    await page.getByTestId("thrust-number").fill("15 000");
    await page.getByTestId("thrust-number").blur();
    await page.waitForFunction(() => document.querySelector("[data-testid=legend-pinned]")?.innerText.includes("Thrust 20 000 N"));
    const pinned = await pixelsOf(page, PINNED_RGB);
    assert(pinned.every((n) => n > 100), `pinned line not drawn on every chart: ${pinned}`);
    const rows = await page.getByTestId("compare-pinned").count();
    assert(rows === 1, `${rows} pinned rows`);
    const table = await text(page, "compare-table");
    assert(table.includes("40 070 m") && table.includes("Thrust 20 000 N"), table);
    assert(/\+\d/.test(table), `no positive difference in ${table}`);
  });

  await check("compare: hovering a chart shows a crosshair on every chart and a readout with units", async () => {
    const box = await page.getByTestId("chart-velocity").boundingBox();
    await page.mouse.move(box.x + box.width * 0.35, box.y + box.height * 0.5);
    const readout = page.getByTestId("readout-velocity");
    await readout.waitFor({ state: "visible" });
    const shown = await readout.innerText();
    assert(/At t = [\d.]+ s/.test(shown), shown);
    assert(shown.includes("Current flight") && shown.includes("Thrust 20 000 N"), shown);
    assert(/ m\b/.test(shown) && shown.includes("m/s") && shown.includes("m/s²"), shown);
    const crosshairs = await page.locator(".crosshair:not([hidden])").count();
    assert(crosshairs === 3, `${crosshairs} crosshairs`);
    await page.mouse.move(5, 5);
    await readout.waitFor({ state: "hidden" });
    // With the Mach number and dynamic pressure charts open, the readout adds them.
    await page.getByTestId("more-results").locator("summary").click();
    await page.getByTestId("chart-velocity").hover({ position: { x: box.width * 0.35, y: box.height * 0.5 } });
    await readout.waitFor({ state: "visible" });
    const more = await readout.innerText();
    assert(more.includes("Mach number") && more.includes("Dynamic pressure (Pa)"), more);
    await page.mouse.move(5, 5);
    await page.getByTestId("more-results").locator("summary").click();
  });

  await check("compare: a focused chart moves its readout with the arrow keys; it describes itself", async () => {
    const chart = page.getByTestId("chart-altitude");
    await chart.focus();
    await page.keyboard.press("Home");
    const readout = page.getByTestId("readout-altitude");
    await readout.waitFor({ state: "visible" });
    assert((await readout.innerText()).includes("At t = 0 s"), await readout.innerText());
    await page.keyboard.press("ArrowRight");
    const moved = await readout.innerText();
    assert(!moved.includes("At t = 0 s") && /At t = [\d.]+ s/.test(moved), moved);
    await page.keyboard.press("Escape");
    const label = await chart.getAttribute("aria-label");
    assert(/^Altitude against time: apogee [\d ]+ m at [\d.]+ s, beside 1 pinned flight$/.test(label), label);
  });

  await check("compare: Download CSV is the command line's CSV of the same scenario, byte for byte", async () => {
    const [download] = await Promise.all([page.waitForEvent("download"), page.getByTestId("download-csv").click()]);
    assert(download.suggestedFilename() === "rocket-flight.csv", download.suggestedFilename());
    const downloaded = await readFile(await download.path(), "utf8");
    const dir = await mkdtemp(join(tmpdir(), "rocket-csv-"));
    const file = join(dir, "scenario.json");
    await writeFile(file, await storedScenario(page));
    const cli = execFileSync(resolve(root, "target/debug/rocket-sim"), ["--csv", "-", file], { encoding: "utf8" });
    assert(downloaded === cli, `the page's CSV (${downloaded.length} bytes) differs from rocket-sim's (${cli.length} bytes)`);
    assert(downloaded.startsWith("t_s,altitude_m,velocity_m_s,"), downloaded.slice(0, 80));
  });

  await check("compare: Download PNG is one picture of the summary, legend and charts at the device's resolution", async () => {
    const [download] = await Promise.all([page.waitForEvent("download"), page.getByTestId("download-png").click()]);
    const { width, height } = pngSize(await readFile(await download.path()));
    const figures = await page.locator("[data-testid=summary] dd").count();
    // chart/report.rs: 1 000 CSS px wide; padding, title, figure rows of three, legend rows of two, three charts.
    const expected = 2 * 16 + 30 + Math.ceil(figures / 3) * 22 + Math.ceil(2 / 2) * 26 + 3 * 300;
    assert(width === 1000 && height === expected, `${width}×${height}, expected 1000×${expected}`);
  });

  await check("compare: printed, the inputs, summary and charts fit on one A4 page", async () => {
    const pdf = (await page.pdf({ format: "A4", printBackground: false })).toString("latin1");
    const pages = (pdf.match(/\/Type\s*\/Page[^s]/g) ?? []).length;
    assert(pages === 1, `${pages} pages`);
    await page.emulateMedia({ media: "print" });
    for (const id of ["summary", "chart-altitude", "chart-velocity", "chart-acceleration", "thrust-number", "models-line"]) {
      assert(await page.getByTestId(id).isVisible(), `${id} not printed`);
    }
    assert(!(await page.getByTestId("pin").isVisible()), "buttons printed");
    await page.emulateMedia({ media: "screen" });
  });

  await check("compare: printed, every input shows its whole value (Euler's long name too)", async () => {
    await page.getByTestId("integrator").selectOption("euler");
    // An A4 page's width inside 12 mm margins: 186 mm at 96 CSS px to the inch.
    await page.setViewportSize({ width: 703, height: 1000 });
    await page.emulateMedia({ media: "print" });
    const cut = await page.locator(".inputs select, .inputs input.number").evaluateAll((fields) => {
      const context = document.createElement("canvas").getContext("2d");
      return fields.filter((f) => f.getClientRects().length > 0).flatMap((field) => {
        const style = getComputedStyle(field);
        context.font = `${style.fontStyle} ${style.fontWeight} ${style.fontSize} ${style.fontFamily}`;
        const shown = field.tagName === "SELECT" ? field.options[field.selectedIndex].text : field.value;
        const room = field.clientWidth - parseFloat(style.paddingLeft) - parseFloat(style.paddingRight);
        const needed = context.measureText(shown).width;
        return needed > room + 1 ? [`${field.id || field.dataset.testid}: "${shown}" needs ${Math.ceil(needed)} px, has ${Math.floor(room)}`] : [];
      });
    });
    await page.emulateMedia({ media: "screen" });
    await page.setViewportSize({ width: 1366, height: 768 });
    await page.getByTestId("integrator").selectOption("rk4");
    assert(cut.length === 0, `printed cut: ${cut.join("; ")}`);
  });

  await check("compare: the units switch changes the summary, the typed boxes and the charts, and back", async () => {
    await page.getByTestId("units").selectOption("us");
    await page.waitForFunction(() => document.querySelector("[data-testid=summary-apogee]").innerText.endsWith(" ft"));
    assert((await page.getByTestId("thrust-number").inputValue()) === "3 372.13", await page.getByTestId("thrust-number").inputValue());
    assert((await page.locator("figcaption").first().innerText()) === "Altitude (ft)", "chart not in feet");
    assert((await text(page, "compare-table")).includes("ft/s"), "table not in US units");
    await page.getByTestId("units").selectOption("si");
    await page.waitForFunction(() => document.querySelector("[data-testid=summary-apogee]").innerText.endsWith(" m"));
    assert((await page.getByTestId("thrust-number").inputValue()) === "15 000", await page.getByTestId("thrust-number").inputValue());
  });

  await check("compare: a shared link with pinned flights shows the same comparison in a fresh browser", async () => {
    await page.getByRole("button", { name: /Pin/ }).click();
    await storedScenario(page);
    const link = page.url();
    const legend = await text(page, "legend");
    const other = await browser.newContext({ viewport: { width: 1366, height: 768 } });
    const fresh = await other.newPage();
    fresh.on("pageerror", (error) => consoleErrors.push(String(error)));
    await fresh.goto(link);
    await waitForRenders(fresh, 1);
    assert((await text(fresh, "legend")) === legend, `legend ${await text(fresh, "legend")} against ${legend}`);
    const lines = await fresh.locator(REPORT_CHARTS).evaluateAll((cs) => cs.map((c) => c.dataset.lines));
    assert(lines.every((n) => n === "3"), `lines drawn: ${lines}`);
    await other.close();
  });

  await check("compare: screenshots of a comparison at laptop, projector, small-laptop and phone sizes", async () => {
    for (const [name, width, height] of [["laptop", 1366, 768], ["projector", 1920, 1080], ["small-laptop", 1024, 768], ["phone", 390, 844]]) {
      await page.setViewportSize({ width, height });
      await page.waitForTimeout(300);
      const overflow = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
      assert(overflow <= 0, `${width}×${height}: ${overflow} px of horizontal scroll`);
      if (width >= 1366) {
        const bottom = (await page.getByTestId("chart-acceleration").boundingBox()).y + (await page.getByTestId("chart-acceleration").boundingBox()).height;
        assert(bottom <= height, `${width}×${height}: with the legend the acceleration chart ends at ${bottom} px`);
      }
      const box = await page.getByTestId("chart-altitude").boundingBox();
      await page.mouse.move(box.x + box.width * 0.3, box.y + box.height * 0.5);
      await page.waitForTimeout(100);
      await page.screenshot({ path: `${screenshots}/compare-${name}-${width}x${height}.png`, fullPage: true });
    }
    await page.mouse.move(1, 1);
  });

  /** A laptop, a small laptop and a phone: the comparison's column is narrowest there. */
  const tableSizes = [[1366, 768], [1024, 768], [390, 844]];
  await check("compare: the table's caption is never cut", async () => {
    await page.getByTestId("examples").selectOption("estes-c6-parachute");
    await page.getByRole("button", { name: /Pin/ }).click();
    await page.getByTestId("examples").selectOption("report-example");
    await page.waitForFunction(() => document.querySelectorAll("[data-testid=compare-pinned]").length === 3);
    for (const [width, height] of tableSizes) {
      await page.setViewportSize({ width, height });
      await page.waitForTimeout(300);
      const cut = await clipped(page, "[data-testid=comparison] caption, #comparison-note");
      assert(cut.length === 0, `${width}×${height}: caption cut: ${cut}`);
    }
    await page.setViewportSize({ width: 1366, height: 768 });
  });

  await check("compare: a table wider than its box shows at its right edge that it scrolls sideways", async () => {
    let scrolled = 0;
    for (const [width, height] of tableSizes) {
      await page.setViewportSize({ width, height });
      await page.waitForTimeout(300);
      const scroller = page.locator("[data-testid=comparison] .table-scroll");
      await scroller.scrollIntoViewIfNeeded();
      const wide = await scroller.evaluate((e) => e.scrollWidth > e.clientWidth + 1);
      if (!wide) continue;
      scrolled++;
      // The box's own painting at its right edge, without the table's text and rules (hidden,
      // in place) and above a scroll bar.
      const box = await scroller.boundingBox();
      const edge = { x: box.x + box.width - 10, y: box.y, width: 8, height: box.height - 20 };
      const greyAt = async (end) => {
        await scroller.evaluate((e, atEnd) => {
          e.querySelector("table").style.visibility = "hidden";
          e.scrollLeft = atEnd ? e.scrollWidth : 0;
        }, end);
        return meanGrey(page, await page.screenshot({ clip: edge }));
      };
      const [atStart, atEnd] = [await greyAt(false), await greyAt(true)];
      await scroller.evaluate((e) => {
        e.querySelector("table").style.visibility = "";
        e.scrollLeft = 0;
      });
      assert(atEnd - atStart >= 6, `${width}×${height}: the table scrolls sideways, but its right edge is no darker before the end (grey ${atStart.toFixed(1)}) than at it (${atEnd.toFixed(1)})`);
    }
    await page.getByTestId("comparison").screenshot({ path: `${screenshots}/compare-table-phone-390x844.png` });
    await page.setViewportSize({ width: 1366, height: 768 });
    // Three pinned flights do not fit a phone's width: the check above has run at least there.
    assert(scrolled > 0, "the table scrolled sideways at none of the sizes");
  });
  await context.close();
}
