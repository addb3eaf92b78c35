// Stand-ins for the browser in the render tests: a 2D context that records what is
// drawn, and an element builder (in place of base.js's `h` and `svg`) that makes a tree
// of plain objects.

/** A canvas 2D context that records calls (`calls`) and property writes (`sets`), in order. */
export function fakeContext(width = 400, height = 300) {
  const calls = [];
  const state = { canvas: { width, height } };
  const ctx = new Proxy(state, {
    get(target, key) {
      if (key in target) return target[key];
      return (...args) => calls.push([key, ...args]);
    },
    set(target, key, value) {
      target[key] = value;
      calls.push([`${String(key)}=`, value]);
      return true;
    },
  });
  return { ctx, calls };
}

/** `h`/`svg` for node: `{ tag, attrs, children }`; event handlers stay in attrs. */
export const el = (tag, attrs = {}, ...children) => ({
  tag,
  attrs,
  children: children.flat().filter((c) => c !== null && c !== undefined),
});

/** Every node of a tree (or a list of trees) that satisfies `pred`, depth first. */
export function findAll(nodes, pred) {
  const out = [];
  const walk = (n) => {
    if (!n || typeof n !== 'object') return;
    if (pred(n)) out.push(n);
    n.children.forEach(walk);
  };
  [nodes].flat().forEach(walk);
  return out;
}

/** A node's class list. */
export const classes = (n) => String(n.attrs.class ?? '').split(/\s+/).filter(Boolean);

/** The text of a node and its descendants. */
export const text = (n) =>
  typeof n === 'object' ? (n.attrs.text ?? '') + n.children.map(text).join('') : String(n);
