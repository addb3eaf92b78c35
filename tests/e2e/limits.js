// The core's widget limits as the unit tests read them (tests/unit/generated/limits.json, written
// by `cargo test -p ch24_explore` from `limits::widget_limits()`; page.spec.js checks that the
// built module's widgetLimits() is the same), for expectations that name a range or default.
import { readFileSync } from 'node:fs';

export const LIMITS = JSON.parse(readFileSync(new URL('../unit/generated/limits.json', import.meta.url), 'utf8'));
