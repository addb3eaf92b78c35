// A page whose widgets hold still: each started and settled (the ablation table's first table
// shown), none playing, two frames later. What a test needs before it reads a layout or takes a
// screenshot: a table filling or a run playing above a chart would move it meanwhile.
export const WIDGET_TAGS = ['frontier-chaser', 'stopping-curve', 'ablation-table', 'disambiguation-detour', 'd-optimality', 'reference-run'];

/** Holds every widget on `page` still; with `open`, every <details> inside them is opened too. */
export function holdStill(page, { open = false } = {}) {
  return page.evaluate(async ({ tags, open }) => {
    await Promise.all(tags.map((t) => customElements.whenDefined(t)));
    const all = [...document.querySelectorAll(tags.join(', '))];
    await Promise.all(all.map((el) => el.whenSettled()));
    for (const el of all) {
      el.playing = false;
      if (open) for (const d of el.shadowRoot.querySelectorAll('details')) d.open = true;
    }
    await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
  }, { tags: WIDGET_TAGS, open });
}
