// The end-to-end test's bookkeeping: named checks that record a pass or a failure and go on.
export const results = [];

/** The check running now, to say where a console error came from. */
export const running = { name: "start" };

/** Runs `body` as the check `name`, recording and printing whether it passed. */
export async function check(name, body) {
  running.name = name;
  try {
    await body();
    results.push({ name, ok: true });
    console.log(`ok   ${name}`);
  } catch (error) {
    results.push({ name, ok: false });
    console.log(`FAIL ${name}\n     ${String(error?.stack ?? error).split("\n").join("\n     ")}`);
  }
}

/** Throws `message` unless `condition`. */
export function assert(condition, message) {
  if (!condition) throw new Error(message);
}

/** The visible text of the element with test id `id`. */
export const text = (page, id) => page.locator(`[data-testid="${id}"]`).innerText();

/** The exact number a summary figure carries (`data-value`), or null. */
export async function exact(page, id) {
  const value = await page.locator(`[data-testid="summary-${id}"]`).getAttribute("data-value");
  return value === null ? null : Number(value);
}

/** Whether `a` and `b` agree to `tolerance` relative (both null counts as agreeing). */
export function agree(a, b, tolerance) {
  if (a === null || b === null) return a === b;
  return Math.abs(a - b) <= tolerance * Math.max(Math.abs(a), Math.abs(b), 1e-300);
}

/** Resolves once the summary's apogee reads `shown`. */
export const apogeeIs = (page, shown) =>
  page.waitForFunction((s) => document.querySelector('[data-testid="summary-apogee"]').innerText === s, shown);
