// What the core's widgetLimits() returns, for tests that run without the wasm module.
// `cargo test -p ch24_explore` writes generated/limits.json from the core's
// `limits::widget_limits()` (scripts/test.sh fails when the committed file differs, and the
// page tests compare it with the built module's widgetLimits()); nothing here is typed by hand.
import { readFileSync } from 'node:fs';

const text = readFileSync(new URL('./generated/limits.json', import.meta.url), 'utf8');

/** A fresh copy each call, so that a test may edit what it gets. */
export const limits = () => JSON.parse(text);
