// A small W3C WebDriver client for the page tests in Firefox (geckodriver), WebKit
// (WebKitWebDriver) and, for the bundled app, Chromium (ChromeDriver). Playwright drives Chromium; the stock Firefox ESR and WebKitGTK on this
// machine are driven through the plain protocol: new session, navigate, execute, screenshot.
import { spawn } from 'node:child_process';
import { existsSync } from 'node:fs';
import { createServer } from 'node:net';

/** A port the system has just handed out. */
export function freePort() {
  return new Promise((resolve, reject) => {
    const probe = createServer().listen(0, '127.0.0.1', () => {
      const { port } = probe.address();
      probe.close(() => resolve(port));
    });
    probe.on('error', reject);
  });
}

const WEBKIT_LIBEXEC = [
  '/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser',
  '/usr/lib/aarch64-linux-gnu/webkit2gtk-4.1/MiniBrowser',
  '/usr/libexec/webkit2gtk-4.1/MiniBrowser',
];

/** How each engine's driver is started and which capabilities its session needs. */
export const ENGINES = {
  firefox: {
    driver: 'geckodriver',
    args: (port) => ['--port', String(port), '--host', '127.0.0.1'],
    capabilities: () => {
      const binary = ['/usr/bin/firefox-esr', '/usr/bin/firefox'].find((p) => existsSync(p));
      return {
        browserName: 'firefox',
        'moz:firefoxOptions': { ...(binary && { binary }), args: ['-headless'] },
      };
    },
  },
  // Chromium through ChromeDriver: for pages Playwright does not serve (the bundled app).
  chromium: {
    driver: 'chromedriver',
    args: (port) => [`--port=${port}`, '--allowed-ips=127.0.0.1'],
    capabilities: () => ({
      browserName: 'chrome',
      'goog:chromeOptions': {
        binary: '/usr/bin/chromium',
        args: ['--headless=new', '--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage',
          '--disable-background-networking', '--disable-component-update', '--disable-sync',
          '--no-first-run', '--disable-quic'],
      },
    }),
  },
  webkit: {
    driver: 'WebKitWebDriver',
    args: (port) => [`--port=${port}`, '--host=127.0.0.1'],
    capabilities: () => {
      const binary = WEBKIT_LIBEXEC.find((p) => existsSync(p));
      if (!binary) throw new Error(`no MiniBrowser in ${WEBKIT_LIBEXEC.join(', ')}`);
      return {
        browserName: 'MiniBrowser',
        'webkitgtk:browserOptions': { binary, args: ['--automation'] },
      };
    },
  },
};

async function call(base, method, path, body) {
  const res = await fetch(`${base}${path}`, {
    method,
    headers: { 'content-type': 'application/json' },
    body: body === undefined ? undefined : JSON.stringify(body),
  });
  const json = await res.json();
  if (!res.ok || json.value?.error) {
    const v = json.value ?? {};
    throw new Error(`WebDriver ${method} ${path}: ${v.error ?? res.status}: ${v.message ?? ''}`);
  }
  return json.value;
}

/** Starts the engine's driver and one browser session. */
export async function launch(engine) {
  const spec = ENGINES[engine];
  if (!spec) throw new Error(`unknown engine ${engine}; one of ${Object.keys(ENGINES).join(', ')}`);
  const port = await freePort();
  const proc = spawn(spec.driver, spec.args(port), { stdio: ['ignore', 'ignore', 'pipe'] });
  let stderr = '';
  proc.stderr.on('data', (d) => { stderr += d; });
  const base = `http://127.0.0.1:${port}`;
  for (let i = 0; ; i++) {
    try {
      const status = await call(base, 'GET', '/status');
      if (status.ready !== false) break;
    } catch (e) {
      if (i > 100 || proc.exitCode !== null) {
        proc.kill();
        throw new Error(`${spec.driver} did not start: ${e.message}\n${stderr}`);
      }
    }
    await new Promise((r) => setTimeout(r, 100));
  }
  let session;
  try {
    session = await call(base, 'POST', '/session', {
      capabilities: { alwaysMatch: spec.capabilities() },
    });
  } catch (e) {
    proc.kill();
    throw new Error(`${e.message}\n${stderr}`);
  }
  return new Browser(base, session.sessionId, session.capabilities, proc);
}

export class Browser {
  constructor(base, id, capabilities, proc) {
    this.base = base;
    this.id = id;
    this.capabilities = capabilities;
    this.proc = proc;
  }

  get version() {
    return `${this.capabilities.browserName} ${this.capabilities.browserVersion}`;
  }

  #call(method, path, body) {
    return call(this.base, method, `/session/${this.id}${path}`, body);
  }

  async timeouts(script) {
    await this.#call('POST', '/timeouts', { script, pageLoad: 60_000 });
  }

  goto(url) {
    return this.#call('POST', '/url', { url });
  }

  url() {
    return this.#call('GET', '/url');
  }

  /**
   * Runs `fn(...args)` in the page and returns what its promise resolves to. A rejection comes
   * back as an Error carrying the page's message. The value crosses as a JSON string made by the
   * page: a driver that re-encodes numbers itself (geckodriver's JSON parser is not correctly
   * rounded) could otherwise move a double by one unit in the last place.
   */
  async run(fn, ...args) {
    const script = `const done = arguments[arguments.length - 1];
      Promise.resolve().then(() => (${fn}).apply(null, ${JSON.stringify(args)}))
        .then((value) => done(JSON.stringify({ value: value === undefined ? null : value })),
          (e) => done(JSON.stringify({ error: String(e && e.message || e) })));`;
    const out = JSON.parse(await this.#call('POST', '/execute/async', { script, args: [] }));
    if (out.error !== undefined) throw new Error(`in the page: ${out.error}`);
    return out.value;
  }

  /** The viewport as PNG bytes. */
  async screenshot() {
    return Buffer.from(await this.#call('GET', '/screenshot'), 'base64');
  }

  async close() {
    try {
      await this.#call('DELETE', '');
    } finally {
      this.proc.kill();
    }
  }
}
