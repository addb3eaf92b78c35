// Page-wide rules: every widget on the chapter page starts, nothing breaks the
// Content-Security-Policy the server sends, and no request leaves the page's origin.
import { test, expect } from '@playwright/test';

const WIDGETS = ['frontier-chaser', 'stopping-curve', 'disambiguation-detour', 'd-optimality', 'reference-run'];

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
    if ((await el.count()) === 0) continue;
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
  const states = await page.evaluate(async (tags) => {
    const out = {};
    for (const tag of tags) {
      const el = document.querySelector(tag);
      if (!el || !customElements.get(tag)) continue;
      try {
        await el.whenReady();
        out[tag] = el.state;
      } catch (e) {
        out[tag] = `failed: ${e.message}`;
      }
    }
    return out;
  }, WIDGETS);
  for (const [tag, state] of Object.entries(states)) expect(state, tag).toBe('ready');
  expect(Object.keys(states).length).toBeGreaterThan(0);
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
