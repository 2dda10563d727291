// The scenario as the page's state: kept across reloads, shared by link, started from example
// rockets; every flight the same as the command line's for the same file.
import { execFileSync } from "node:child_process";
import { readdir, readFile } from "node:fs/promises";
import { resolve } from "node:path";
import { waitForRenders } from "./harness.mjs";
import { check, assert, text, exact, agree } from "./checks.mjs";

/** How closely the page's apogee and flight time must match the command line's: both run the
 * same Rust code with the same libm (the `libm` crate), so they agree to the last bit today;
 * the tolerance leaves room for a compiler that orders floating-point operations otherwise. */
const SAME_FLIGHT = 1e-9;

/** `rocket-sim --json FILE`, parsed. */
function cli(root, file) {
  return JSON.parse(execFileSync(resolve(root, "target/debug/rocket-sim"), ["--json", file], { encoding: "utf8" }));
}

/** Asserts that the page shows the command line's flight of `file`. */
async function assertSameFlight(page, root, file, what) {
  const expected = cli(root, file);
  const shown = { apogee: await exact(page, "apogee"), flight: await exact(page, "flight-time") };
  assert(agree(shown.apogee, expected.apogee_m, SAME_FLIGHT), `${what}: apogee ${shown.apogee} against ${expected.apogee_m}`);
  assert(agree(shown.flight, expected.flight_time_s, SAME_FLIGHT), `${what}: flight time ${shown.flight} against ${expected.flight_time_s}`);
  // Off the vertical, the landing point too.
  if (expected.max_horizontal_distance_m > 0) {
    for (const [id, member] of [["landing-east", "landing_east_m"], ["landing-north", "landing_north_m"], ["landing-distance", "landing_distance_m"]]) {
      const value = await exact(page, id);
      assert(agree(value, expected[member], SAME_FLIGHT), `${what}: ${member} ${value} against ${expected[member]}`);
    }
  } else {
    assert((await page.getByTestId("summary-landing-east").count()) === 0, `${what}: a landing point for a vertical flight`);
  }
}

/** A fresh browser context (nothing stored) with its own page, console errors collected. */
async function freshPage(browser, consoleErrors) {
  const context = await browser.newContext({ viewport: { width: 1366, height: 768 } });
  await context.grantPermissions(["clipboard-read", "clipboard-write"]);
  const page = await context.newPage();
  page.on("console", (msg) => msg.type() === "error" && consoleErrors.push(msg.text()));
  page.on("pageerror", (error) => consoleErrors.push(String(error)));
  return { context, page };
}

export async function state(browser, url, root, consoleErrors) {
  cli(root, resolve(root, "scenarios/report-example.json"));
  const { context, page } = await freshPage(browser, consoleErrors);
  await page.goto(url);
  await waitForRenders(page, 1);

  await check("state: a change survives a reload, even at once", async () => {
    await page.getByTestId("thrust-number").fill("25 000");
    await page.getByTestId("thrust-number").blur();
    const apogee = await exact(page, "apogee");
    await page.reload();
    await waitForRenders(page, 1);
    assert((await page.getByTestId("thrust-number").inputValue()) === "25 000", await page.getByTestId("thrust-number").inputValue());
    assert((await exact(page, "apogee")) === apogee, `apogee ${await exact(page, "apogee")} after reload, ${apogee} before`);
  });

  await check("state: two tabs keep their own rockets across reloads", async () => {
    const other = await context.newPage();
    other.on("pageerror", (error) => consoleErrors.push(String(error)));
    await other.goto(url);
    await waitForRenders(other, 1);
    await other.getByTestId("thrust-number").fill("30 000");
    await other.getByTestId("thrust-number").blur();
    await page.reload();
    await waitForRenders(page, 1);
    assert((await page.getByTestId("thrust-number").inputValue()) === "25 000", `this tab now shows ${await page.getByTestId("thrust-number").inputValue()}`);
    await other.reload();
    await waitForRenders(other, 1);
    assert((await other.getByTestId("thrust-number").inputValue()) === "30 000", "the other tab lost its rocket");
    await other.close();
  });

  await check("state: the address holds the scenario, short for the report's example", async () => {
    await page.getByTestId("reset").click();
    await page.waitForFunction(() => /#s=/.test(location.hash) && location.hash.length > 10);
    await page.waitForTimeout(600);
    const link = page.url();
    assert(link.length < 200, `the report's example link has ${link.length} characters: ${link}`);
    const history = await page.evaluate(() => history.length);
    for (const value of ["21 000", "22 000", "23 000"]) await page.getByTestId("thrust-number").fill(value);
    await page.waitForTimeout(600);
    assert((await page.evaluate(() => history.length)) === history, "changes added history entries");
  });

  await check("state: Copy link, and the link opened in a fresh browser reproduces the flight", async () => {
    await page.getByTestId("examples").selectOption("transonic-h242");
    await page.getByTestId("time-step-number").fill("0.02");
    await page.getByTestId("copy-link").click();
    await page.waitForFunction(() => /Link copied/.test(document.querySelector('[data-testid="share-status"]').innerText));
    const link = await page.evaluate(() => navigator.clipboard.readText());
    const apogee = await exact(page, "apogee");
    const other = await freshPage(browser, consoleErrors);
    // This browser has its own stored rocket; a link opened wins over it.
    await other.page.goto(url);
    await waitForRenders(other.page, 1);
    await other.page.getByTestId("thrust-number").fill("30 000");
    // Pasted into the open page (a change of the address's fragment only), then opened anew.
    for (const how of ["pasted into the open page", "opened anew"]) {
      if (how === "opened anew") await other.page.goto("about:blank");
      await other.page.goto(link);
      await waitForRenders(other.page, 1);
      await other.page.waitForFunction(() => document.querySelector('[data-testid="time-step-number"]').value === "0.02");
      const shown = await exact(other.page, "apogee");
      assert(shown === apogee, `${how}: apogee ${shown} from the link, ${apogee} where it was copied`);
    }
    await other.context.close();
  });

  await check("state: without a clipboard (a page served over plain HTTP) the link is shown to copy", async () => {
    const other = await freshPage(browser, consoleErrors);
    await other.context.addInitScript(() => Object.defineProperty(Navigator.prototype, "clipboard", { get: () => undefined }));
    await other.page.goto(url);
    await waitForRenders(other.page, 1);
    await other.page.getByTestId("copy-link").click();
    await other.page.waitForFunction(() => /select the link below/.test(document.querySelector('[data-testid="share-status"]').innerText));
    const shown = await other.page.getByTestId("share-link").inputValue();
    assert(shown === other.page.url() && /#s=/.test(shown), `shown link ${shown}`);
    assert(await other.page.locator("#fatal-error").isHidden(), "the page stopped");
    await other.context.close();
  });

  await check("state: a cut link gives its message and the report's example", async () => {
    const link = page.url();
    const cut = link.slice(0, link.length - 25);
    const other = await freshPage(browser, consoleErrors);
    await other.page.goto(cut);
    await waitForRenders(other.page, 1);
    const notice = await text(other.page, "notice");
    assert(/link could not be opened: it was cut short or edited/.test(notice), notice);
    assert((await text(other.page, "summary-apogee")) === "40 070 m", "not the report's example");
    await other.context.close();
    // The cut link must not overwrite the rocket this browser stored.
    await page.goto(cut);
    await waitForRenders(page, 1);
    await page.goto("about:blank");
    await page.goto(url);
    await waitForRenders(page, 1);
    assert((await page.getByTestId("time-step-number").inputValue()) === "0.02", "the stored rocket was overwritten");
  });

  await check("state: a corrupt stored entry gives its message and the report's example", async () => {
    const other = await freshPage(browser, consoleErrors);
    await other.page.goto(url);
    await waitForRenders(other.page, 1);
    await other.page.evaluate(() => localStorage.setItem("rocket-sim.scenario", "{\"version\": 7, \"stages\""));
    await other.page.goto(url);
    await waitForRenders(other.page, 1);
    const notice = await text(other.page, "notice");
    assert(/saved in this browser could not be restored/.test(notice), notice);
    assert((await text(other.page, "summary-apogee")) === "40 070 m", "not the report's example");
    await other.context.close();
  });

  await check("state: every example rocket loads, with its description, and flies as rocket-sim does", async () => {
    const ids = await page.getByTestId("examples").locator("option").evaluateAll((options) => options.map((o) => o.value).filter((v) => v !== "own"));
    const files = (await readdir(resolve(root, "scenarios"))).filter((f) => f.endsWith(".json"));
    assert(ids.length === files.length && ids.length >= 6, `examples ${ids} against files ${files}`);
    for (const id of ids) {
      await page.getByTestId("examples").selectOption(id);
      await page.waitForTimeout(50);
      const description = await text(page, "examples-description");
      assert(description.length > 40, `${id}: description ${description}`);
      await assertSameFlight(page, root, resolve(root, `scenarios/${id}.json`), id);
    }
  });

  await check("state: every generated scenario file loads, saves back the same and flies as rocket-sim does", async () => {
    const directory = resolve(root, "target/roundtrip-scenarios");
    const files = (await readdir(directory)).filter((f) => f.endsWith(".json"));
    assert(files.length >= 9, `only ${files.length} generated scenarios in ${directory}: run cargo test first`);
    if (!(await page.locator("details.advanced").evaluate((d) => d.open))) await page.locator("details.advanced > summary").click();
    for (const file of files) {
      await page.getByTestId("load-scenario").setInputFiles(resolve(directory, file));
      await page.waitForFunction((name) => document.querySelector('[data-testid="scenario-status"]').innerText === `Loaded ${name}.`, file);
      await page.waitForTimeout(50);
      await assertSameFlight(page, root, resolve(directory, file), file);
      const [download] = await Promise.all([page.waitForEvent("download"), page.getByTestId("save-scenario").click()]);
      const saved = await readFile(await download.path(), "utf8");
      assert(saved === (await readFile(resolve(directory, file), "utf8")), `${file}: saved differently:\n${saved}`);
      // Loading clears the input only when another file is picked: start over for the next.
      await page.getByTestId("reset").click();
    }
  });

  await context.close();
}
