// What breaks a widget's layout in the room a page gives it, read from the rendered shadow
// tree: `layoutProblems(el)` runs in the page (pass it to page.evaluate) and lists, in words,
//   - a number, or a number and its unit ("0.029 m", "42 %"), set on more than one line;
//   - two parts of one label (its text, its slider, its value) drawn over each other;
//   - anything drawn outside the widget's frame, unless it sits in a box that scrolls.
// Text inside SVG is left out (it never wraps; the drawing scales as a whole), and so is
// anything not rendered (display: none, a closed <details>).

/* eslint-disable no-undef -- runs in the page */
export function layoutProblems(el) {
  const problems = [];
  const root = el.shadowRoot;
  const frame = root.querySelector('.frame');
  const fr = frame.getBoundingClientRect();
  const where = (node) => {
    const e = node.nodeType === Node.TEXT_NODE ? node.parentElement : node;
    return e.className && typeof e.className === 'string' ? `.${e.className.split(' ')[0]}` : e.localName;
  };
  const rendered = (e) => e.getClientRects().length > 0 && getComputedStyle(e).visibility !== 'hidden';
  const hiddenText = (e) => e.closest('.visually-hidden, svg, [hidden]') !== null;
  // Whether `e` sits in a box (inside the frame) that scrolls or clips sideways.
  const inScroller = (e) => {
    for (let p = e.parentElement; p && p !== frame; p = p.parentElement) {
      if (/auto|scroll|hidden|clip/.test(getComputedStyle(p).overflowX)) return true;
    }
    return false;
  };
  const lines = (rects) => {
    const tops = [];
    for (const r of rects) {
      if (r.width < 0.5) continue;
      if (!tops.some((t) => Math.abs(t - r.top) < r.height / 2)) tops.push(r.top);
    }
    return tops.length;
  };

  if (frame.scrollWidth > frame.clientWidth + 1) {
    problems.push(`the frame scrolls sideways (${frame.scrollWidth} px of content in ${frame.clientWidth})`);
  }

  // Numbers and their units, one text node at a time.
  const UNIT = '(?:b\\/m|bits|nats\\/dof|nats|rad|m²|ms|m|b|s|%|°)(?![\\p{L}\\d])';
  const NUMBER = new RegExp(`[−+-]?(?:\\d[\\d,]*(?:\\.\\d+)?|\\.\\d+)(?:[eE][−+-]?\\d+)?(?:[ \\u00a0]?${UNIT})?`, 'gu');
  const LEADING_UNIT = new RegExp(`^[ \\u00a0]?${UNIT}`, 'u');
  const walker = document.createTreeWalker(root, NodeFilter.SHOW_TEXT);
  for (let t = walker.nextNode(); t; t = walker.nextNode()) {
    const parent = t.parentElement;
    if (!parent || hiddenText(parent) || !rendered(parent)) continue;
    for (const m of t.data.matchAll(NUMBER)) {
      const range = document.createRange();
      range.setStart(t, m.index);
      range.setEnd(t, m.index + m[0].length);
      if (lines(range.getClientRects()) > 1) problems.push(`"${m[0]}" breaks across lines (in ${where(t)})`);
    }
    // A unit in a text node of its own after the element that holds its number (an <output>).
    const prev = t.previousSibling;
    const unit = t.data.match(LEADING_UNIT);
    if (unit && prev?.nodeType === Node.ELEMENT_NODE && /^[−+-]?[\d.,]+$/.test(prev.textContent.trim()) && rendered(prev)) {
      const range = document.createRange();
      range.setStart(prev, 0);
      range.setEnd(t, unit[0].length);
      if (lines(range.getClientRects()) > 1) problems.push(`"${prev.textContent}${unit[0]}" breaks across lines (in ${where(t)})`);
    }
  }

  // The parts of each label: element children and text runs, pairwise apart.
  for (const label of root.querySelectorAll('label')) {
    if (!rendered(label) || hiddenText(label)) continue;
    const parts = [];
    for (const c of label.childNodes) {
      if (c.nodeType === Node.ELEMENT_NODE && rendered(c) && !c.classList.contains('visually-hidden')) {
        parts.push([c, c.getBoundingClientRect()]);
      } else if (c.nodeType === Node.TEXT_NODE && c.data.trim()) {
        const range = document.createRange();
        range.selectNodeContents(c);
        for (const r of range.getClientRects()) if (r.width > 0.5) parts.push([c, r]);
      }
    }
    for (let i = 0; i < parts.length; i++) {
      for (let j = i + 1; j < parts.length; j++) {
        const [a, ra] = parts[i];
        const [b, rb] = parts[j];
        if (a === b) continue;
        const w = Math.min(ra.right, rb.right) - Math.max(ra.left, rb.left);
        const h = Math.min(ra.bottom, rb.bottom) - Math.max(ra.top, rb.top);
        if (w > 1 && h > 1) problems.push(`in the label "${label.textContent.trim().slice(0, 30)}", ${where(a)} overlaps ${where(b)}`);
      }
    }
  }

  // Boxes outside the frame.
  for (const e of frame.querySelectorAll('*')) {
    if (e.closest('svg') && e.localName !== 'svg') continue;
    if (!rendered(e) || e.classList.contains('visually-hidden') || inScroller(e)) continue;
    if (getComputedStyle(e).position === 'absolute' && e.closest('.tooltip')) continue;
    const r = e.getBoundingClientRect();
    if (r.right > fr.right + 1 || r.left < fr.left - 1) {
      problems.push(`${where(e)} reaches ${Math.round(Math.max(r.right - fr.right, fr.left - r.left))} px outside the frame`);
    }
  }
  return [...new Set(problems)];
}
