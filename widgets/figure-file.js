// A chart as a file a reader can put in a slide or a report: an SVG chart with the styles the
// widgets' stylesheets give it written into the file, or a canvas as a PNG.
//
// The stylesheets live in the widget's shadow root, so a chart copied out of the page would
// lose its colours, line widths and fonts. The copy carries each computed value as an SVG
// presentation attribute instead (allowed under the page's CSP, where a style attribute is
// refused): an inherited property where it differs from the parent's, any other where it
// differs from its initial value, so the file stays small and draws alone as it did in the page.

const SVG_NS = 'http://www.w3.org/2000/svg';

/** Inherited properties the widgets style; an element carries one where its parent's differs. */
const INHERITED = [
  'fill', 'fill-opacity', 'stroke', 'stroke-width', 'stroke-opacity', 'stroke-dasharray',
  'stroke-linecap', 'stroke-linejoin', 'visibility', 'font-family', 'font-size', 'font-weight',
  'font-style', 'text-anchor', 'dominant-baseline', 'paint-order',
];
/** Properties that do not inherit, with their initial values; an element carries one that differs. */
const OWN = { opacity: '1', display: 'inline', 'vector-effect': 'none' };

/**
 * The text of a standalone SVG file drawing `root` (an `<svg>` in the page) as the page shows it,
 * on its own background colour where the stylesheet gives it one, else on `background` (a CSS
 * colour: what shows behind it), and at its on-screen size.
 */
export function svgFile(root, background) {
  const copy = root.cloneNode(true);
  const from = [root, ...root.querySelectorAll('*')];
  const to = [copy, ...copy.querySelectorAll('*')];
  const computed = new Map(from.map((el) => [el, getComputedStyle(el)]));
  from.forEach((el, k) => {
    const style = computed.get(el);
    const parent = el === root ? null : computed.get(el.parentElement);
    for (const p of INHERITED) {
      const value = style.getPropertyValue(p);
      to[k].removeAttribute(p);
      if (!parent || parent.getPropertyValue(p) !== value) to[k].setAttribute(p, value);
    }
    for (const [p, initial] of Object.entries(OWN)) {
      const value = style.getPropertyValue(p);
      to[k].removeAttribute(p);
      if (value !== initial) to[k].setAttribute(p, value);
    }
  });
  const box = root.getBoundingClientRect();
  copy.setAttribute('width', String(Math.round(box.width)));
  copy.setAttribute('height', String(Math.round(box.height)));
  const [x, y, w, h] = root.viewBox?.baseVal?.width
    ? ['x', 'y', 'width', 'height'].map((k) => root.viewBox.baseVal[k])
    : [0, 0, Math.round(box.width), Math.round(box.height)];
  const own = computed.get(root).backgroundColor;
  const fill = own && !/^(transparent|rgba\(.*, 0\))$/.test(own) ? own : background;
  const ground = document.createElementNS(SVG_NS, 'rect');
  for (const [k, v] of Object.entries({ x, y, width: w, height: h, fill })) ground.setAttribute(k, String(v));
  copy.prepend(ground);
  return `<?xml version="1.0" encoding="UTF-8"?>\n${new XMLSerializer().serializeToString(copy)}\n`;
}

/** The pixels of `canvas` as a PNG file (a Blob), lossless. */
export function pngFile(canvas) {
  const bytes = atob(canvas.toDataURL('image/png').split(',')[1]);
  return new Blob([Uint8Array.from(bytes, (c) => c.charCodeAt(0))], { type: 'image/png' });
}
