// WCAG AA text contrast of every piece of text the widgets draw (HTML text and SVG <text>)
// against the background it sits on, on whatever page is open: the chapter page, the book.

/** The widgets' text that falls short of AA, as `host <tag> "text" ratio < need` lines. */
export function contrastFailures(page) {
return page.evaluate(() => {
    const parse = (c) => {
      const m = c.match(/rgba?\(([^)]+)\)/);
      if (!m) return null;
      const [r, g, b, a = 1] = m[1].split(/[ ,/]+/).filter(Boolean).map(Number);
      return { r, g, b, a };
    };
    const lum = ({ r, g, b }) => {
      const f = (v) => { v /= 255; return v <= 0.03928 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4; };
      return 0.2126 * f(r) + 0.7152 * f(g) + 0.0722 * f(b);
    };
    const parentOf = (el) => el.parentElement ?? el.getRootNode()?.host ?? null;
    const background = (el) => {
      for (let e = el; e; e = parentOf(e)) {
        const c = parse(getComputedStyle(e).backgroundColor);
        if (c && c.a > 0.5) return c;
      }
      return parse(getComputedStyle(document.body).backgroundColor) ?? { r: 255, g: 255, b: 255 };
    };
    const out = [];
    const visit = (root, host) => {
      for (const el of root.querySelectorAll('*')) {
        if (el.shadowRoot) visit(el.shadowRoot, el.localName);
        const own = [...el.childNodes].some((n) => n.nodeType === 3 && n.textContent.trim());
        if (!own || !host) continue;
        const style = getComputedStyle(el);
        if (style.visibility === 'hidden' || style.display === 'none' || el.closest('[hidden]')) continue;
        const rect = el.getBoundingClientRect();
        if (rect.width === 0 || rect.height === 0) continue;
        const isSvg = el instanceof SVGElement;
        const fg = parse(isSvg ? style.fill : style.color);
        if (!fg || fg.a === 0) continue;
        const bg = background(isSvg ? el.ownerSVGElement ?? el : el);
        const [l1, l2] = [lum(fg), lum(bg)].sort((a, b) => b - a);
        const ratio = (l1 + 0.05) / (l2 + 0.05);
        const size = parseFloat(style.fontSize);
        const large = size >= 24 || (size >= 18.66 && Number(style.fontWeight) >= 700);
        const need = large ? 3 : 4.5;
        if (ratio < need - 0.05) out.push(`${host} <${el.localName}> "${el.textContent.trim().slice(0, 24)}" ${ratio.toFixed(2)} < ${need}`);
      }
    };
    visit(document, null);
    return [...new Set(out)];
  });
}
