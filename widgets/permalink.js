// Shareable settings. A widget's permalinked attributes live in the URL fragment as
//   #v1&<widget-key>.<attribute>=<value>&...
// where the key is the element's id (or its tag name when it has none). The fragment
// keeps links working on any static host (no server routing) and never reloads the page.
// "v1" versions the format: a link with another version is ignored, not misread.

const VERSION = 'v1';

function widgetKey(el) {
  return el.id || el.localName;
}

function readParams() {
  const raw = location.hash.replace(/^#/, '');
  const params = new URLSearchParams(raw);
  return params.has(VERSION) ? params : new URLSearchParams();
}

function writeParams(params) {
  params.delete(VERSION);
  const rest = params.toString();
  const hash = rest ? `#${VERSION}&${rest}` : '';
  history.replaceState(history.state, '', `${location.pathname}${location.search}${hash}`);
}

/** Copies this widget's settings from the link into its attributes (they then get validated). */
export function restoreFromLink(el, names) {
  const params = readParams();
  for (const name of names) {
    const value = params.get(`${widgetKey(el)}.${name}`);
    if (value !== null) el.setAttribute(name, value);
  }
}

export function saveToLink(el, name, value) {
  const params = readParams();
  params.set(`${widgetKey(el)}.${name}`, String(value));
  writeParams(params);
}

/** The page's URL with this widget's current permalinked settings. */
export function linkTo(el) {
  const params = readParams();
  for (const name of el.constructor.permalink) {
    const value = el.getAttribute(name);
    if (value !== null) params.set(`${widgetKey(el)}.${name}`, value);
  }
  params.delete(VERSION);
  const url = new URL(location.href);
  url.hash = `${VERSION}&${params.toString()}`;
  return url.href;
}
