// The files an author's editor reads (scripts/manifest.mjs writes them at build time) say what
// the elements on the page do: the manifest's attributes are each element's observed
// attributes, each with the type, default and range of the schema the widget validates
// against; its members and events are the elements' own; VS Code's data offers the same
// attributes and every value an enum allows.
import { test, expect } from '@playwright/test';

test('custom-elements.json and html-data.json describe the elements the page defines', async ({ page }) => {
  await page.goto('/');
  const found = await page.evaluate(async () => {
    const problems = [];
    const cem = await (await fetch('widgets/custom-elements.json')).json();
    const data = await (await fetch('widgets/html-data.json')).json();
    const elements = cem.modules.flatMap((m) => m.declarations).filter((d) => d.customElement);
    const tags = elements.map((d) => d.tagName).sort();
    const onPage = ['ablation-table', 'd-optimality', 'disambiguation-detour', 'frontier-chaser', 'reference-run', 'stopping-curve'];
    if (tags.join() !== onPage.join()) problems.push(`the manifest's tags: ${tags.join()}`);
    for (const d of elements) {
      const el = document.querySelector(d.tagName);
      await el.whenSettled(); // the ablation table's fields arrive with its first table
      const cls = customElements.get(d.tagName);
      if (cls.name !== d.name) problems.push(`<${d.tagName}> is ${cls.name}, the manifest says ${d.name}`);
      const names = d.attributes.map((a) => a.name);
      if (names.join() !== cls.observedAttributes.join()) {
        problems.push(`<${d.tagName}> observes ${cls.observedAttributes.join()}, the manifest lists ${names.join()}`);
      }
      for (const a of d.attributes) {
        const spec = el.schema[a.name];
        if (!spec) {
          if (a.type.text !== 'string') problems.push(`<${d.tagName} ${a.name}> has no schema but a type ${a.type.text}`);
          continue;
        }
        const type = { int: 'number', number: 'number', bool: 'boolean' }[spec.type]
          ?? spec.values.map((v) => `'${v}'`).join(' | ');
        if (a.type.text !== type) problems.push(`<${d.tagName} ${a.name}> is ${a.type.text}, the widget reads ${type}`);
        const def = spec.type === 'enum' ? `'${spec.default}'` : String(spec.default);
        if (a.default !== def) problems.push(`<${d.tagName} ${a.name}> defaults to ${a.default}, the widget to ${def}`);
        if ('min' in spec) {
          const bound = (x) => (x === 2 ** 53 - 1 ? '2^53 − 1' : String(x));
          if (!a.description.includes(`${bound(spec.min)} – ${bound(spec.max)}`)) {
            problems.push(`<${d.tagName} ${a.name}> does not give the range ${spec.min} – ${spec.max}: ${a.description}`);
          }
        }
      }
      for (const m of d.members) {
        if (!(m.name in el)) problems.push(`<${d.tagName}> has no ${m.name}`);
        else if (m.kind === 'method' && typeof el[m.name] !== 'function') problems.push(`<${d.tagName}>.${m.name} is not a method`);
      }
      const tag = data.tags.find((t) => t.name === d.tagName);
      if (!tag) { problems.push(`html-data.json has no <${d.tagName}>`); continue; }
      if (tag.attributes.map((a) => a.name).join() !== names.join()) problems.push(`html-data.json's <${d.tagName}> attributes differ`);
      for (const a of tag.attributes) {
        const spec = el.schema[a.name];
        if (spec?.type === 'enum' && a.values?.map((v) => v.name).join() !== spec.values.join()) {
          problems.push(`html-data.json's <${d.tagName} ${a.name}> offers ${a.values?.map((v) => v.name)}`);
        }
        if (spec?.type === 'bool' && a.valueSet !== 'v') problems.push(`html-data.json's <${d.tagName} ${a.name}> is not boolean`);
      }
    }
    return { problems, elements: elements.length, attributes: elements.reduce((n, d) => n + d.attributes.length, 0) };
  });
  expect(found.problems).toEqual([]);
  expect(found.elements).toBe(6);
  expect(found.attributes).toBeGreaterThan(40);
});

test('the packed package names the manifest, marks the widgets as having side effects, and opens its README with the quickstart', async () => {
  const { readFileSync } = await import('node:fs');
  const pkg = JSON.parse(readFileSync(new URL('../../target/npm/package/package.json', import.meta.url), 'utf8'));
  expect(pkg.customElements).toBe('./widgets/custom-elements.json');
  const cem = JSON.parse(readFileSync(new URL(`../../target/npm/package/${pkg.customElements}`, import.meta.url), 'utf8'));
  expect(cem.schemaVersion).toBe('2.1.0');
  // Every module path the manifest names is a file the package ships.
  for (const m of cem.modules) expect(() => readFileSync(new URL(`../../target/npm/package/${m.path}`, import.meta.url))).not.toThrow();
  expect(pkg.sideEffects).toEqual(['./widgets/*.js']);
  // Its README opens with the three lines an author needs; its CHANGELOG is the repository's.
  const readme = readFileSync(new URL('../../target/npm/package/README.md', import.meta.url), 'utf8');
  expect(readme.split('\n').slice(3, 6)).toEqual([
    `npm install ${pkg.name}`, `import '${pkg.name}';  // once, in any module of the page`,
    '<frontier-chaser seed="1" policy="utility" w-c="0.35"></frontier-chaser>',
  ]);
  expect(readFileSync(new URL('../../target/npm/package/CHANGELOG.md', import.meta.url), 'utf8'))
    .toBe(readFileSync(new URL('../../CHANGELOG.md', import.meta.url), 'utf8'));
});
