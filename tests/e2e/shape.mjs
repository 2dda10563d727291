// The rocket's shape (issue 24): the folded area opens with a shaped example, its drawing and
// margin follow the fins' slider, a rocket without a shape can be given one, the unstable
// example tumbles and says so, and What if... sweeps the fins' height with the margin.
import { check, assert, text } from "./checks.mjs";

const renders = (page, id) => page.getByTestId(id).getAttribute("data-render-count").then(Number);

/** Moves the slider `id` to `value`, as a drag does. */
async function slide(page, id, value) {
  await page.evaluate(([id, value]) => {
    const slider = document.querySelector(`[data-testid="${id}"]`);
    slider.value = String(value);
    slider.dispatchEvent(new Event("input", { bubbles: true }));
  }, [id, value]);
}

export async function shape(browser, url, screenshots, consoleErrors) {
  const page = await browser.newPage({ viewport: { width: 1366, height: 768 } });
  page.on("console", (msg) => msg.type() === "error" && consoleErrors.push(msg.text()));
  page.on("pageerror", (error) => consoleErrors.push(String(error)));
  await page.goto(url);
  await page.waitForSelector("[data-testid=examples]");

  await check("shape: a shaped example opens the area, draws the rocket with CG and CP, and says its margin", async () => {
    await page.getByTestId("examples").selectOption("estes-c6-parachute");
    await page.waitForFunction(() => document.querySelector("[data-testid=shape]").open);
    await page.waitForFunction(() => /stable: 1\.7 calibers/.test(document.querySelector("[data-testid=margin]")?.innerText ?? ""));
    await page.waitForFunction(() => Number(document.querySelector("[data-testid=rocket-drawing]").getAttribute("data-render-count")) > 0);
    const label = await page.getByTestId("rocket-drawing").getAttribute("aria-label");
    assert(/centre of gravity 0\.179 m and centre of pressure 0\.222 m/.test(label), label);
    assert((await page.getByTestId("summary-static-margin").innerText()).includes("stable: 1.7 calibers"));
    await page.getByTestId("shape").screenshot({ path: `${screenshots}/shape-alpha.png` });
  });

  await check("shape: smaller fins move the CP forward, redraw the rocket and make it unstable", async () => {
    const before = await renders(page, "rocket-drawing");
    await slide(page, "rocket.fins.span_m-slider", 0.01);
    await page.waitForFunction(() => /unstable: it will tumble/.test(document.querySelector("[data-testid=margin]").innerText));
    await page.waitForFunction((n) => Number(document.querySelector("[data-testid=rocket-drawing]").getAttribute("data-render-count")) > n, before);
    assert(await page.getByTestId("margin").evaluate((e) => e.classList.contains("unstable")), "not shown as unstable");
    const warnings = await text(page, "summary-warnings");
    assert(/It is unstable/.test(warnings), warnings);
    const box = await page.locator("#fin-height").inputValue();
    assert(box === "0.01", `the box shows ${box}`);
    await page.getByTestId("reset").click();
  });

  await check("shape: a point-mass rocket can be given a shape, stable at its size, and have it taken away", async () => {
    await page.getByTestId("examples").selectOption("report-example");
    await page.getByTestId("shape").locator("summary").click();
    await page.getByTestId("give-shape").click();
    await page.waitForFunction(() => /stable: 1\.\d calibers/.test(document.querySelector("[data-testid=margin]").innerText));
    await page.getByTestId("take-shape").click();
    await page.waitForFunction(() => !document.querySelector("[data-testid=give-shape]").hidden);
    assert((await page.getByTestId("summary-static-margin").count()) === 0, "a margin without a shape");
  });

  await check("shape: the unstable example tumbles, shows its angle of attack and opens What if... on the fins' height", async () => {
    await page.getByTestId("examples").selectOption("unstable-small-fins");
    await page.waitForFunction(() => /unstable: it will tumble/.test(document.querySelector("[data-testid=margin]")?.innerText ?? ""));
    await page.waitForFunction(() => /Largest angle of attack on the way up: 1[0-9]{2}/.test(document.querySelector("[data-testid=angle-of-attack]").innerText));
    await page.waitForFunction(() => Number(document.querySelector("[data-testid=angle-of-attack-chart]").getAttribute("data-render-count")) > 0);
    await page.waitForFunction(() => document.querySelector("[data-testid=sweep-tool]").open);
    await page.waitForFunction(() => /margin is 1 caliber or more for fin height/.test(document.querySelector("[data-testid=sweep-best]").innerText));
    const best = await text(page, "sweep-best");
    assert(/Apogee is highest at fin height/.test(best), best);
    await page.getByTestId("shape").screenshot({ path: `${screenshots}/shape-unstable.png` });
  });

  await check("shape: a typed nonsense span is refused beside its box, naming it", async () => {
    await page.getByTestId("examples").selectOption("estes-c6-parachute");
    await page.waitForFunction(() => document.querySelector("[data-testid=shape]").open);
    await page.locator("#fin-height").fill("-1");
    await page.locator("#fin-height").press("Enter");
    await page.waitForFunction(() => /Fin height: must be more than 0/.test(document.querySelector("[data-testid=fin-height-error]").innerText));
    await page.getByTestId("reset").click();
  });

  await check("shape: a changed shape survives a reload and travels in the link to a fresh browser", async () => {
    await page.getByTestId("examples").selectOption("estes-c6-parachute");
    await page.waitForFunction(() => document.querySelector("[data-testid=shape]").open);
    await slide(page, "rocket.fins.span_m-slider", 0.03);
    await page.getByTestId("nose").selectOption("cone");
    await page.waitForFunction(() => /#s=/.test(location.hash));
    await page.waitForTimeout(600);
    const margin = await text(page, "margin");
    const apogee = await text(page, "summary-apogee");
    await page.reload();
    await page.waitForFunction((m) => document.querySelector("[data-testid=margin]")?.innerText === m, margin);
    assert((await page.locator("#fin-height").inputValue()) === "0.03", "the fins' height after a reload");
    const link = page.url();
    const fresh = await browser.newContext();
    const other = await fresh.newPage({ viewport: { width: 1366, height: 768 } });
    await other.goto(link);
    await other.waitForFunction((m) => document.querySelector("[data-testid=margin]")?.innerText === m, margin);
    assert((await other.getByTestId("nose").inputValue()) === "cone", "the nose in the fresh browser");
    assert((await text(other, "summary-apogee")) === apogee, "the apogee in the fresh browser");
    await fresh.close();
    await page.getByTestId("reset").click();
  });
  await page.close();
}
