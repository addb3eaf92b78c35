// Page-wide rules: every widget on the chapter page starts, nothing breaks the
// Content-Security-Policy the server sends, and no request leaves the page's origin.
import { test, expect } from '@playwright/test';
import { LIMITS } from './limits.js';

// Every widget the chapter page holds (web/index.html), in page order.
const WIDGETS = ['frontier-chaser', 'ablation-table', 'stopping-curve', 'disambiguation-detour', 'd-optimality', 'reference-run'];

test.beforeEach(async ({ page }) => {
  await page.addInitScript(() => {
    window.__cspViolations = [];
    document.addEventListener('securitypolicyviolation', (e) =>
      window.__cspViolations.push(`${e.violatedDirective} ${e.blockedURI}`),
    );
  });
});

test('the page makes no request but to its own files, and breaks no CSP rule', async ({ page, baseURL }) => {
  const foreign = [];
  const errors = [];
  page.on('request', (r) => {
    if (!r.url().startsWith(baseURL) && !r.url().startsWith('data:') && !r.url().startsWith('blob:')) foreign.push(r.url());
  });
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  const response = await page.goto('/');
  expect(response.headers()['content-security-policy']).toContain("script-src 'self' 'wasm-unsafe-eval'");
  // Scroll through the whole chapter so that every widget starts.
  for (const tag of WIDGETS) {
    const el = page.locator(tag).first();
    expect(await el.count(), `<${tag}> on the page`).toBeGreaterThan(0);
    await el.scrollIntoViewIfNeeded();
    await page.waitForTimeout(300);
  }
  await page.waitForTimeout(1000);
  expect(foreign).toEqual([]);
  expect(await page.evaluate(() => window.__cspViolations)).toEqual([]);
  expect(errors).toEqual([]);
});

test('every widget on the page is defined and starts without failing', async ({ page }) => {
  await page.goto('/');
  // Every custom element in the document (a name with a hyphen), each of them, not only those
  // that happen to be defined: an undefined tag or one that does not start fails the test.
  const found = await page.evaluate(async () => {
    const elements = [...document.querySelectorAll('*')].filter((el) => el.localName.includes('-'));
    const within = (p, what) => Promise.race([p, new Promise((_, reject) => setTimeout(() => reject(new Error(`not ${what} within 10 s`)), 10_000))]);
    return Promise.all(elements.map(async (el) => {
      const tag = el.localName;
      try {
        await within(customElements.whenDefined(tag), 'defined');
        await within(el.whenReady(), 'started');
        return { tag, id: el.id, state: el.state };
      } catch (e) {
        return { tag, id: el.id, state: `failed: ${e.message}` };
      }
    }));
  });
  expect(found.map((w) => w.tag)).toEqual(WIDGETS);
  for (const w of found) expect(w.state, `<${w.tag} id="${w.id}">`).toBe('ready');
});

test("the built module's widgetLimits() is the generated limits.json the unit tests read", async ({ page }) => {
  // cargo test writes tests/unit/generated/limits.json from the core; the JS unit tests read it
  // in place of the module, so it must be what the module built from the same core returns.
  await page.goto('/');
  const fromModule = await page.evaluate(async () => {
    const { loadCore } = await import('/widgets/core.js');
    return (await loadCore()).widgetLimits();
  });
  expect(fromModule).toEqual(LIMITS);
});

test('without JavaScript every figure still says something', async ({ browser, baseURL }) => {
  const context = await browser.newContext({ javaScriptEnabled: false });
  const page = await context.newPage();
  await page.goto(baseURL);
  for (const tag of ['frontier-chaser', 'stopping-curve', 'disambiguation-detour', 'd-optimality']) {
    await expect(page.locator(`${tag} .no-js`)).toBeVisible();
  }
  await context.close();
});

test('the built package works from another static file server too', async ({ browser }) => {
  // Python's http.server: no CSP header, its own MIME table, no knowledge of the project.
  const { spawn } = await import('node:child_process');
  // A port the system has just handed out, not a random draw that might be taken.
  const net = await import('node:net');
  const port = await new Promise((resolve) => {
    const probe = net.createServer().listen(0, '127.0.0.1', () => {
      const { port: p } = probe.address();
      probe.close(() => resolve(p));
    });
  });
  const server = spawn('python3', ['-m', 'http.server', String(port), '--bind', '127.0.0.1', '--directory', 'dist'], { stdio: 'ignore' });
  try {
    const page = await browser.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    for (let i = 0; i < 50; i++) {
      try { await page.goto(`http://127.0.0.1:${port}/`); break; } catch { await page.waitForTimeout(100); }
    }
    const states = await page.evaluate(() => Promise.all(
      [...document.querySelectorAll('frontier-chaser, stopping-curve, disambiguation-detour, d-optimality, reference-run')]
        .map((el) => el.whenReady().then(() => el.state, (e) => e.message)),
    ));
    expect(states.length).toBe(5);
    expect(states.every((s) => s === 'ready'), states.join(', ')).toBe(true);
    expect(errors).toEqual([]);
    await page.close();
  } finally {
    server.kill();
  }
});
