// The shared base of the chapter's widgets.
//
// It owns what every widget needs and none should re-invent:
//  * lazy start: the wasm core loads when the widget comes within a screen or two
//    of the viewport, and animation pauses while the widget is offscreen;
//  * attributes parsed against a schema built from the core's limits (so they are read
//    once the core has loaded), with clamps and errors shown in the widget;
//  * failures, including a panic inside the wasm core, shown in the widget and logged;
//  * prefers-reduced-motion, and the chapter's theme through CSS custom properties;
//  * a polite live region for readouts that does not chatter.
// Subclasses implement `setup(core, values)` and may implement `tick(dt)`,
// `attributesChanged(values)`, `pause()` and `resume()`.

import { loadCore } from './core.js';
import { parseAttributes, schemaFrom } from './attributes.js';
import { restoreFromLink, saveToLink, linkTo } from './permalink.js';
import { pngFile, svgFile } from './figure-file.js';

const STYLESHEET = new URL('./widgets.css', import.meta.url).href;
const REDUCED_MOTION = matchMedia('(prefers-reduced-motion: reduce)');
const SYSTEM_DARK = matchMedia('(prefers-color-scheme: dark)');
const PRINT = matchMedia('print');
const connected = new Set();
let printing = false; // between beforeprint and afterprint

/**
 * The scheme a widget draws in: the CSS `color-scheme` it inherits, where that names one
 * scheme (a host page's `html.coal { color-scheme: dark }`, for a book whose themes switch by
 * a class, or the property on any ancestor or on the element), else the reader's system preference.
 */
function schemeOf(el) {
  if (printing || PRINT.matches) return 'light'; // a figure on paper: dark ink on white
  const named = (getComputedStyle(el).colorScheme ?? '').split(/\s+/).filter((s) => s === 'light' || s === 'dark');
  if (named.length === 1) return named[0];
  return SYSTEM_DARK.matches ? 'dark' : 'light';
}

function updateSchemes() {
  for (const widget of connected) widget.updateScheme();
}
SYSTEM_DARK.addEventListener('change', updateSchemes);
PRINT.addEventListener('change', updateSchemes);
// Printing starts every widget (the wasm core is usually loaded by then, so those further
// down the page draw in time) and redraws canvases in the light palette; widgets.css hides
// the controls, so each prints as a static figure of its current state.
addEventListener('beforeprint', () => {
  printing = true;
  for (const widget of connected) widget.boot();
  updateSchemes();
});
addEventListener('afterprint', () => {
  printing = false;
  updateSchemes();
});
// A page that prints itself once loaded (mdBook's print page calls window.print() 100 ms
// after the load event) would print before the wasm core has arrived: window.print() waits
// until the page's widgets have settled, then prints; never longer than PRINT_WAIT_MS, so a
// core that cannot load, or a table whose workers cannot start, delays the dialog but never
// swallows it.
const PRINT_WAIT_MS = 15000;
const browserPrint = window.print;
window.print = function print() {
  // Settled already (the usual case): print at once, as the browser's own print would.
  if ([...connected].every((w) => w.isSettled())) return browserPrint.call(window);
  const settled = Promise.all([...connected].map((w) => w.whenSettled().catch(() => {})));
  const late = new Promise((resolve) => setTimeout(resolve, PRINT_WAIT_MS));
  Promise.race([settled, late]).then(() => browserPrint.call(window));
};
// Themes switch by a class or an attribute on <html> or <body>. A theme may also change the
// --ch24-* colours without changing the scheme (coal to navy), so canvases redraw either way.
const themeObserver = new MutationObserver(() => {
  for (const widget of connected) widget.updateScheme(true);
});
themeObserver.observe(document.documentElement, { attributes: true });
if (document.body) themeObserver.observe(document.body, { attributes: true });
else addEventListener('DOMContentLoaded', () => themeObserver.observe(document.body, { attributes: true }), { once: true });

const SVG_NS = 'http://www.w3.org/2000/svg';

/**
 * Fills `el` with attributes and children: `on…` listens, `text` sets the text, `style`
 * (an object) sets CSSOM properties, which the page's CSP allows where a style attribute
 * is refused.
 */
function build(el, attrs, children) {
  for (const [k, v] of Object.entries(attrs)) {
    if (v === false || v === null || v === undefined) continue;
    if (k.startsWith('on')) el.addEventListener(k.slice(2), v);
    else if (k === 'text') el.textContent = v;
    else if (k === 'style') Object.assign(el.style, v);
    else el.setAttribute(k, v === true ? '' : v);
  }
  el.append(...children.flat().filter((c) => c !== null && c !== undefined));
  return el;
}

/** The core's data as JSON, an absent value (`undefined` from the bindings) written `null` as serde_json writes it. */
export const asJson = (data) => JSON.stringify(data, (k, v) => (v === undefined ? null : v));

/** An HTML element with attributes and children. */
export const h = (tag, attrs = {}, ...children) => build(document.createElement(tag), attrs, children);

/** An SVG element, the same way; presentation attributes are allowed under the page's CSP. */
export const svg = (tag, attrs = {}, ...children) => build(document.createElementNS(SVG_NS, tag), attrs, children);

/**
 * Calls `fn(width)` after `target`'s content width changes, in the next animation frame
 * rather than inside the observer's delivery: a redraw that changes the layout there would
 * loop the observer, which Firefox and WebKit report as an error on the page.
 */
export function onResize(target, fn) {
  let frame = 0;
  let width = 0;
  const observer = new ResizeObserver(([entry]) => {
    width = entry.contentRect.width;
    if (!frame) {
      frame = requestAnimationFrame(() => {
        frame = 0;
        fn(width);
      });
    }
  });
  observer.observe(target);
  return observer;
}

export class ChapterWidget extends HTMLElement {
  /** Shown before the widget starts and if it cannot: what the widget would teach. */
  static fallbackText = '';
  /** Attributes that a shared link carries (see permalink.js). */
  static permalink = [];

  /** The widget's attributes: its entry in attributes.js's ATTRIBUTES; subclasses set it. */
  static attributeSpecs = {};

  static get observedAttributes() {
    return Object.keys(this.attributeSpecs);
  }

  constructor() {
    super();
    this.state = 'idle'; // idle → loading → ready | failed
    this.visible = false;
    this.core = null;
    this.values = {};
    const root = this.attachShadow({ mode: 'open' });
    this.frame = h('div', { class: 'frame', part: 'frame' });
    this.messages = h('div', { class: 'messages' });
    this.body = h('div', { class: 'body' }, h('p', { class: 'fallback', text: this.constructor.fallbackText }));
    this.live = h('div', { class: 'visually-hidden', 'aria-live': 'polite', role: 'status' });
    this.frame.append(this.messages, this.body, this.live);
    root.append(h('link', { rel: 'stylesheet', href: STYLESHEET }), this.frame);
    this.lastAnnounce = 0;
    this.frameRequest = 0;
  }

  connectedCallback() {
    connected.add(this);
    this.updateScheme();
    this.reflecting = true;
    restoreFromLink(this, this.constructor.permalink);
    this.reflecting = false;
    // One observer a couple of screens ahead gets the widget ready before the reader
    // arrives; a second one tracks whether it is on screen at all.
    this.nearObserver = new IntersectionObserver(
      (entries) => entries.some((e) => e.isIntersecting) && this.boot(),
      { rootMargin: '200% 0px' },
    );
    this.screenObserver = new IntersectionObserver((entries) => {
      const visible = entries[entries.length - 1].isIntersecting;
      if (visible !== this.visible) {
        this.visible = visible;
        this.updateRunning();
      }
    });
    this.nearObserver.observe(this);
    this.screenObserver.observe(this);
  }

  /**
   * Reflects the scheme (see schemeOf) as `data-ch24-scheme`, which widgets.css keys its
   * palettes on; a widget that draws with the palette redraws in `schemeChanged()`, when
   * the scheme changes or (`redraw`) the page's theme may have changed its colours.
   */
  updateScheme(redraw = false) {
    const scheme = schemeOf(this);
    if (this.dataset.ch24Scheme === scheme && !redraw) return;
    this.dataset.ch24Scheme = scheme;
    if (this.state === 'ready') this.guard(() => this.schemeChanged?.());
  }

  disconnectedCallback() {
    connected.delete(this);
    this.nearObserver?.disconnect();
    this.screenObserver?.disconnect();
    this.visible = false;
    this.updateRunning();
  }

  attributeChangedCallback() {
    if (!this.isConnected || this.reflecting || !this.schema) return;
    this.readAttributes();
    if (this.state === 'ready') this.guard(() => this.attributesChanged(this.values));
  }

  readAttributes() {
    const { values, notes, errors } = parseAttributes(this.schema, (n) => this.getAttribute(n));
    this.values = values;
    this.attributeNotes = notes;
    this.attributeErrors = errors;
    this.showMessages();
  }

  showMessages() {
    const lines = [
      ...(this.attributeErrors ?? []).map((text) => h('p', { class: 'error', role: 'alert', text })),
      ...(this.attributeNotes ?? []).map((text) => h('p', { class: 'note', text })),
      ...(this.failure ? [h('p', { class: 'error fatal', role: 'alert', text: this.failure })] : []),
    ];
    this.messages.replaceChildren(...lines);
  }

  async boot() {
    if (this.state !== 'idle') return;
    this.state = 'loading';
    this.nearObserver.disconnect();
    try {
      this.core = await loadCore();
      this.schema = schemaFrom(this.constructor.attributeSpecs, this.core.widgetLimits());
      this.readAttributes();
      this.body.replaceChildren();
      this.setup(this.core, this.values);
      this.state = 'ready';
      this.dispatchEvent(new CustomEvent('ready'));
      this.updateRunning();
    } catch (err) {
      this.fail(err);
    }
  }

  /** Resolves once the widget shows its figure: started, and whatever it computes at start done. */
  whenSettled() {
    return this.whenReady();
  }

  /** Whether `whenSettled()` has resolved or rejected: the widget shows its figure or its failure. */
  isSettled() {
    return this.state === 'ready' || this.state === 'failed';
  }

  /** Resolves once the widget has started (it starts early when asked for its API). */
  whenReady() {
    if (this.state === 'ready') return Promise.resolve(this);
    if (this.state === 'failed') return Promise.reject(new Error(this.failure));
    const ready = new Promise((resolve, reject) => {
      this.addEventListener('ready', () => resolve(this), { once: true });
      this.addEventListener('failed', (e) => reject(new Error(e.detail)), { once: true });
    });
    this.boot();
    return ready;
  }

  /** Runs `fn`; an exception or a wasm panic stops the widget with a visible message. */
  guard(fn) {
    if (this.state === 'failed') return undefined;
    try {
      return fn();
    } catch (err) {
      this.fail(err);
      return undefined;
    }
  }

  fail(err) {
    const panic = this.core?.takePanicMessage?.();
    const detail = panic ? `the simulation panicked: ${panic}` : (err?.message ?? String(err));
    this.failure = `This figure stopped: ${detail}`;
    this.state = 'failed';
    this.updateRunning();
    console.error(`<${this.localName}>`, this.failure, err);
    this.showMessages();
    this.dispatchEvent(new CustomEvent('failed', { detail: this.failure }));
  }

  get reducedMotion() {
    return REDUCED_MOTION.matches;
  }

  /** Whether the widget wants its animation loop running; subclasses set it. */
  set playing(on) {
    this._playing = on;
    this.updateRunning();
  }

  get playing() {
    return Boolean(this._playing);
  }

  updateRunning() {
    const run = this.state === 'ready' && this.visible && this.playing && !document.hidden;
    if (run && !this.frameRequest) {
      let last = performance.now();
      const loop = (now) => {
        this.frameRequest = requestAnimationFrame(loop);
        this.guard(() => this.tick(Math.min(now - last, 100)));
        last = now;
      };
      this.frameRequest = requestAnimationFrame(loop);
      this.resume?.();
    } else if (!run && this.frameRequest) {
      cancelAnimationFrame(this.frameRequest);
      this.frameRequest = 0;
      this.pause?.();
    }
  }

  /**
   * Records a control's new value as the attribute and in the page's link, without
   * re-entering `attributesChanged` (the control already applied it).
   */
  remember(name, value) {
    this.reflecting = true;
    this.setAttribute(name, String(value));
    this.reflecting = false;
    this.values[name] = value;
    if (this.constructor.permalink.includes(name)) saveToLink(this, name, value);
  }

  /** A "copy link" button for the current settings of this widget. */
  copyLinkButton() {
    const button = h('button', { type: 'button', class: 'copy-link', text: 'Copy link' });
    button.addEventListener('click', async () => {
      const url = linkTo(this);
      try {
        await navigator.clipboard.writeText(url);
        this.announce('Link copied.', true);
        button.textContent = 'Link copied';
      } catch {
        // No clipboard (insecure context, denied): show the link to copy by hand.
        window.prompt('Copy this link', url);
      }
      setTimeout(() => (button.textContent = 'Copy link'), 1500);
    });
    return button;
  }

  /** This widget's name and permalinked settings, for the files it saves: `frontier-chaser_seed=1_policy=utility`. */
  fileStem() {
    const set = this.constructor.permalink.filter((n) => this.hasAttribute(n)).map((n) => `_${n}=${this.getAttribute(n)}`);
    return `${this.localName}${set.join('')}`.replace(/[^\w.=-]+/g, '-');
  }

  /**
   * Buttons that save this widget's data and charts. `files` maps a format ('csv', 'json',
   * 'svg', 'png'), or a part and a format ('map.png'), to a function called at the click that
   * gives the file: its text (the core writes the CSV; see `asJson`), or the `<svg>` or
   * `<canvas>` to save as drawn (see figure-file.js); nothing is saved while it gives null.
   */
  saveButtons(files, what = 'data') {
    const types = { csv: 'text/csv', json: 'application/json', svg: 'image/svg+xml', png: 'image/png' };
    return h('span', { class: 'save', role: 'group', 'aria-label': `Save the ${what}` }, 'Save', ...Object.entries(files).map(([key, give]) => {
      const [part, ext] = key.includes('.') ? key.split('.') : [null, key];
      const format = ext.toUpperCase();
      return h('button', {
        type: 'button', class: `save-${key.replace('.', '-')}`, text: part ? `${part} ${format}` : format,
        'aria-label': `Save the ${part ?? what} as ${format}`,
        onclick: () => this.guard(() => {
          const body = give();
          if (body == null) return;
          const file = body instanceof HTMLCanvasElement ? pngFile(body)
            : body instanceof SVGSVGElement ? svgFile(body, getComputedStyle(this.frame).backgroundColor)
              : body;
          const a = h('a', {
            download: `${this.fileStem()}${part ? `.${part}` : ''}.${ext}`,
            href: URL.createObjectURL(file instanceof Blob ? file : new Blob([file], { type: types[ext] })),
          });
          a.click();
          setTimeout(() => URL.revokeObjectURL(a.href), 0);
        }),
      });
    }));
  }

  setup() {}
  tick() {}
  attributesChanged() {}

  /** A readout for screen readers, at most every two seconds unless `urgent`. */
  announce(text, urgent = false) {
    const now = performance.now();
    if (!urgent && now - this.lastAnnounce < 2000) return;
    this.lastAnnounce = now;
    this.live.textContent = text;
  }
}

document.addEventListener('visibilitychange', () => {
  for (const widget of connected) widget.updateRunning();
});
