// End-to-end tests of the served chapter page in Debian's Chromium.
// `scripts/test.sh` builds dist/ first; this config only serves it.
import { defineConfig } from '@playwright/test';

// CH24_E2E_PORT lets two checkouts run their e2e tests at once.
const PORT = Number(process.env.CH24_E2E_PORT) || 8124;

export default defineConfig({
  testDir: 'tests/e2e',
  outputDir: 'test-results',
  timeout: 60_000,
  // One test at a time in CI: several tests measure that the page stays responsive, and two
  // browsers sharing two cores with their Web Workers would starve each other's main thread.
  workers: process.env.CI ? 1 : 2,
  reporter: [['list']],
  use: {
    baseURL: `http://127.0.0.1:${PORT}`,
    browserName: 'chromium',
    launchOptions: {
      executablePath: '/usr/bin/chromium',
      args: [
        '--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage',
        '--disable-background-networking', '--disable-component-update', '--disable-sync',
        '--no-first-run', '--disable-quic',
      ],
    },
  },
  webServer: {
    command: `node scripts/static-server.mjs dist ${PORT}`,
    url: `http://127.0.0.1:${PORT}/`,
    reuseExistingServer: false,
    stdout: 'ignore',
  },
});
