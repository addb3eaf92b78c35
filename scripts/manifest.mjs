// What an author's editor knows of the widgets, written at build time into dist/widgets/:
//   custom-elements.json  the Custom Elements Manifest (schema 2.1.0) that IDEs, Storybook,
//                         lit-analyzer and component catalogues read; package.json's
//                         `customElements` names it;
//   html-data.json        VS Code's HTML custom data (`"html.customData": [<this file>]`):
//                         completion and hover text for every tag, attribute and value.
// Nothing in them is typed twice: each attribute's type, range, default and values come from
// the schema the widget validates against (attributes.js's ATTRIBUTES over the core's
// widgetLimits(), read from the built wasm module); members and events from the widgets'
// declarations (index.d.ts); the custom properties from widgets.css. Only the sentences that
// say what an attribute means are written here. tests/e2e/manifest.spec.js compares both files
// with the elements on the page. With --release (after the build) it also records the API of the
// version being released, which tests/unit/versioning.test.js holds the next version to.
import { readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { ATTRIBUTES, schemaFrom } from '../widgets/attributes.js';
import { crateVersion } from './version.mjs';

/** What each element is, and what each attribute means (its range and default are added). */
const ROBUSTNESS_ABOUT = {
  windows: 'The apartment with two glass panes in its outside walls: glass gives the sensor no echo, so a pane stays a frontier no scan resolves.',
  inflation: 'Cells by which walls are inflated for the planner (3 closes the doorways).',
  blacklist: 'Blacklist a target that made no progress (the remedy for targets that cannot be reached).',
  'd-min': 'Targets nearer than this many metres of path are passed over while a farther one remains (0 = off).',
  hysteresis: 'Bits a new target must beat the current one by before the robot turns to it (0 = off).',
  'split-cells': 'Frontiers longer than this many cells are split into several candidates (0 = off).',
  localization: '`ideal` knows the pose; `slam` estimates it with a pose graph and adds the graph term.',
  'w-g': 'w_G, the price of the graph term; it weighs only the utility policy under `slam`.',
  range: 'The sensor\'s range in metres, for the range finder and the planner\'s model alike.',
  fov: 'The sensor\'s field of view in degrees, centred on the heading.',
  beams: 'How many beams one scan casts (the planner\'s model keeps 12 unless there are fewer).',
};
const ABOUT = {
  'frontier-chaser': {
    summary: 'The Frontier Chaser: a robot exploring the apartment decision by decision, each candidate scored by U = I − w_C·C.',
    seed: 'The seed of the run (the sensor noise).',
    policy: 'How the next target is chosen.',
    'w-c': 'w_C: the price of a metre driven, in bits.',
    speed: 'Steps per second while playing.',
    autoplay: 'Play when on screen, unless the reader prefers reduced motion.',
    ...ROBUSTNESS_ABOUT,
  },
  'stopping-curve': {
    summary: 'Information cleared against distance driven, and where the gain-per-cost floor ε stops the run.',
    seed: 'The seed of the run.',
    policy: 'The policy whose decisions are drawn (the lawnmower makes no scored decisions).',
    'w-c': 'w_C: the price of a metre driven, in bits.',
    epsilon: 'ε, the floor on bits per metre below which the run stops.',
  },
  'ablation-table': {
    summary: 'The chapter\'s table for the current w_C: every policy over seeded runs, recomputed in Web Workers.',
    for: 'The id of the element whose w-c, robustness and localization attributes the table follows.',
    'w-c': 'w_C, used only without `for`.',
    seeds: 'How many seeds (1 to this) each policy runs.',
    ...Object.fromEntries(Object.entries(ROBUSTNESS_ABOUT).map(([k, v]) => [k, `${v} Used only without \`for\`.`])),
  },
  'reference-run': {
    summary: 'A seeded run and its digest, equal bit for bit to the native build\'s.',
    seed: 'The seed of the run.',
    steps: 'How many steps the run takes.',
  },
  'disambiguation-detour': {
    summary: 'Active Markov localization in a corridor of repeating doors: the detour that tells two hypotheses apart.',
    noise: 'The door detector\'s noise (the chance a reading flips).',
    policy: 'How the next motion is chosen (`pomcp` is exercise 7).',
    layout: 'The corridor: the chapter\'s, or `two_away` (exercise 7).',
    seed: 'The episode on screen, and the trial batch\'s base seed.',
    trials: 'The size of the "Run N trials" batch.',
  },
  'd-optimality': {
    summary: 'A pose graph at a decision point: push on, or close the loop, judged by D-optimality.',
    seed: 'The scenario\'s noise stream.',
    'odometry-sigma': 'Odometry σx = σy per step, in metres.',
    'odometry-sigma-theta': 'Odometry σθ per step, in radians.',
    'loop-sigma': 'The loop closure\'s σx = σy, in metres.',
    'loop-sigma-theta': 'The loop closure\'s σθ, in radians.',
    branch: 'The branch taken.',
  },
};
// The class that defines each tag, and its module (both as index.js exports them).
const MODULES = {
  'frontier-chaser': 'frontier-chaser.js',
  'stopping-curve': 'stopping-curve.js',
  'ablation-table': 'ablation-table.js',
  'reference-run': 'reference-run.js',
  'disambiguation-detour': 'disambiguation-detour.js',
  'd-optimality': 'd-optimality.js',
};
/** Attributes an element reads that no schema holds (they name another element). */
const EXTRA = { 'ablation-table': { for: { type: 'id' } } };
/** Every attribute `tag` reads, with the spec it is parsed by. */
const schemaOf = (tag, limits) => ({ ...schemaFrom(ATTRIBUTES[tag], limits), ...EXTRA[tag] });
/** The manifest's custom-element declarations. */
const elementsOf = (cem) => cem.modules.flatMap((m) => m.declarations).filter((d) => d.customElement);

/** The last release's API (apiSurface), written by `node scripts/manifest.mjs --release`. */
export const RELEASED = 'tests/package/released-api.json';

const integer = (x) => (Math.abs(x) === 2 ** 53 - 1 ? '2^53 − 1' : String(x));

/** A schema entry as the manifest's type text, its default as HTML writes it, and its range in words. */
export function describe(spec) {
  switch (spec.type) {
    case 'int':
      return { type: 'number', default: String(spec.default), range: `a whole number, ${integer(spec.min)} – ${integer(spec.max)}` };
    case 'number':
      return { type: 'number', default: String(spec.default), range: `${spec.min} – ${spec.max}${spec.step ? `, step ${spec.step}` : ''}` };
    case 'enum':
      return { type: spec.values.map((v) => `'${v}'`).join(' | '), default: `'${spec.default}'`, range: spec.values.map((v) => `\`${v}\``).join(', ') };
    case 'bool':
      return { type: 'boolean', default: String(spec.default), range: 'present or absent (`false` counts as absent)' };
    case 'id':
      return { type: 'string', range: 'an element id' };
    default:
      throw new Error(`no manifest type for ${spec.type}`);
  }
}

function clamping(spec) {
  if (spec.type === 'int' || spec.type === 'number') return ' A value outside the range is clamped and the widget says so; a malformed one falls back to the default.';
  if (spec.type === 'enum') return ' Any other value falls back to the default, and the widget says so.';
  return '';
}

/** Members and events of the declared classes in index.d.ts, by class name. */
export function readDeclarations(ts, text) {
  const source = ts.createSourceFile('index.d.ts', text, ts.ScriptTarget.ES2022, true);
  const doc = (node) => ts.getJSDocCommentsAndTags(node)
    .map((d) => (typeof d.comment === 'string' ? d.comment : ''))
    .join(' ').replace(/\s+/g, ' ').trim() || undefined;
  const typeText = (node) => node?.getText(source).replace(/\s+/g, ' ');
  const classes = {};
  const events = {};
  const tags = {};
  const visit = (node) => {
    if (ts.isClassDeclaration(node) && node.name) {
      const heritage = node.heritageClauses?.[0]?.types[0]?.expression.getText(source);
      const members = [];
      for (const m of node.members) {
        const name = m.name?.getText(source);
        if (!name || name === 'constructor') continue;
        if (ts.isMethodDeclaration(m)) {
          members.push({
            kind: 'method',
            name,
            description: doc(m),
            parameters: m.parameters.map((p) => ({
              name: p.name.getText(source), type: { text: typeText(p.type) }, ...(p.questionToken ? { optional: true } : {}),
            })),
            return: { type: { text: typeText(m.type) } },
          });
        } else if (ts.isPropertyDeclaration(m)) {
          const readonly = m.modifiers?.some((x) => x.kind === ts.SyntaxKind.ReadonlyKeyword);
          members.push({ kind: 'field', name, description: doc(m), type: { text: typeText(m.type) }, ...(readonly ? { readonly: true } : {}) });
        }
      }
      classes[node.name.text] = { superclass: heritage, members };
    } else if (ts.isInterfaceDeclaration(node) && node.name.text.endsWith('Events')) {
      events[node.name.text.slice(0, -'Events'.length)] = node.members.map((m) => ({
        name: m.name.getText(source).replace(/^'|'$/g, ''), description: doc(m), type: { text: typeText(m.type) },
      }));
    } else if (ts.isInterfaceDeclaration(node) && node.name.text === 'HTMLElementTagNameMap') {
      for (const m of node.members) tags[m.name.getText(source).replace(/^'|'$/g, '')] = m.type.getText(source);
    }
    ts.forEachChild(node, visit);
  };
  visit(source);
  return { classes, events, tags };
}

/** The custom properties the stylesheet sets on :host (the light palette), in order. */
export function readCustomProperties(css) {
  const host = css.match(/:host\s*\{([^}]*)\}/)?.[1] ?? '';
  return [...host.matchAll(/(--ch24-[\w-]+)\s*:\s*([^;]+);/g)].map(([, name, value]) => ({ name, default: value.trim() }));
}

const drop = (o) => JSON.parse(JSON.stringify(o)); // leaves out the fields that are undefined

/** The Custom Elements Manifest of the widgets. */
export function customElementsManifest({ limits, declarations, properties }) {
  const { classes, events, tags } = declarations;
  const base = classes.ChapterWidget;
  const cssProperties = properties.map((p) => ({
    name: p.name,
    default: p.default,
    description: 'Set on the element to retheme it (the dark palette has its own value); the term colours match the chapter\'s equations.',
  }));
  const modules = [{
    kind: 'javascript-module',
    path: 'widgets/base.js',
    declarations: [{ kind: 'class', name: 'ChapterWidget', description: 'What every widget shares.', members: base.members, events: events.ChapterWidget }],
    exports: [{ kind: 'js', name: 'ChapterWidget', declaration: { name: 'ChapterWidget', module: 'widgets/base.js' } }],
  }];
  for (const [tag, file] of Object.entries(MODULES)) {
    const name = tags[tag];
    const own = classes[name];
    if (!own) throw new Error(`index.d.ts declares no class for <${tag}>`);
    const about = ABOUT[tag];
    const schema = schemaOf(tag, limits);
    const attributes = Object.entries(schema).map(([attr, spec]) => {
      const d = describe(spec);
      if (!about[attr]) throw new Error(`no description of <${tag} ${attr}>`);
      return { name: attr, type: { text: d.type }, default: d.default, description: `${about[attr]} Values: ${d.range}.${clamping(spec)}` };
    });
    const inherited = (list) => (list ?? []).map((m) => ({ ...m, inheritedFrom: { name: 'ChapterWidget', module: 'widgets/base.js' } }));
    const path = `widgets/${file}`;
    modules.push({
      kind: 'javascript-module',
      path,
      declarations: [{
        kind: 'class',
        name,
        tagName: tag,
        customElement: true,
        description: about.summary,
        superclass: { name: own.superclass, module: 'widgets/base.js' },
        attributes,
        members: [...own.members, ...inherited(base.members)],
        events: [...(events[name] ?? []), ...inherited(events.ChapterWidget)],
        cssProperties,
        cssParts: [{ name: 'frame', description: 'The widget\'s box: its border, background and padding.' }],
      }],
      exports: [
        { kind: 'js', name, declaration: { name, module: path } },
        { kind: 'custom-element-definition', name: tag, declaration: { name, module: path } },
      ],
    });
  }
  return drop({ schemaVersion: '2.1.0', readme: 'README.md', modules });
}

/** VS Code's HTML custom data from the manifest: each tag, its attributes, their values. */
export function htmlCustomData(cem, limits) {
  const tags = elementsOf(cem).map((d) => {
    const schema = schemaOf(d.tagName, limits);
    return {
      name: d.tagName,
      description: d.description,
      attributes: d.attributes.map((a) => {
        const spec = schema[a.name];
        const values = spec.type === 'enum' ? { values: spec.values.map((v) => ({ name: v })) } : spec.type === 'bool' ? { valueSet: 'v' } : {};
        return { name: a.name, description: `${a.description} Default: ${a.default ?? 'none'}.`, ...values };
      }),
    };
  });
  return { version: 1.1, tags };
}

/**
 * What an author's page relies on, per tag: each attribute's type (and a number's range, and
 * whether it must be whole), each member's kind, the events. The version follows semver over it
 * (tests/package/released-api.json holds the last release's).
 */
export function apiSurface(cem, limits) {
  const elements = {};
  for (const d of elementsOf(cem)) {
    const schema = schemaOf(d.tagName, limits);
    elements[d.tagName] = {
      attributes: Object.fromEntries(d.attributes.map((a) => {
        const spec = schema[a.name];
        const range = 'min' in spec ? { min: spec.min, max: spec.max, whole: spec.type === 'int' } : {};
        return [a.name, { type: a.type.text, ...range }];
      })),
      members: Object.fromEntries(d.members.map((m) => [m.name, m.kind])),
      events: d.events.map((e) => e.name).sort(),
    };
  }
  return elements;
}

const enumValues = (type) => (/^'/.test(type) ? type.split(' | ').map((v) => v.slice(1, -1)) : null);

/** What an attribute `was` → `is` (apiSurface entries) breaks and adds, in words about `name`. */
function compareAttribute(name, was, is, breaking, added) {
  const [then, now] = [enumValues(was.type), enumValues(is.type)];
  if (then && now) {
    const lost = then.filter((v) => !now.includes(v));
    if (lost.length) breaking.push(`${name} no longer takes ${lost.join(', ')}`);
    const gained = now.filter((v) => !then.includes(v));
    if (gained.length) added.push(`${name} takes ${gained.join(', ')}`);
    return;
  }
  if (was.type !== is.type) {
    breaking.push(`${name} was ${was.type}, is ${is.type}`);
    return;
  }
  if (!('min' in was)) return;
  if (is.min > was.min || is.max < was.max || (is.whole && !was.whole)) {
    breaking.push(`${name} takes ${was.min}–${was.max}${was.whole ? ' (whole)' : ''}, now ${is.min}–${is.max}${is.whole ? ' (whole)' : ''}`);
  } else if (is.min < was.min || is.max > was.max || (was.whole && !is.whole)) {
    added.push(`${name} takes ${is.min}–${is.max}${is.whole ? ' (whole)' : ''}`);
  }
}

/** How `now` differs from `then` (two apiSurface results): what it breaks, and what it adds. */
export function compareSurfaces(then, now) {
  const breaking = [];
  const added = [];
  for (const [tag, old] of Object.entries(then)) {
    const cur = now[tag];
    if (!cur) { breaking.push(`<${tag}> is gone`); continue; }
    for (const [attr, was] of Object.entries(old.attributes)) {
      if (!(attr in cur.attributes)) breaking.push(`<${tag} ${attr}> is gone`);
      else compareAttribute(`<${tag} ${attr}>`, was, cur.attributes[attr], breaking, added);
    }
    for (const [name, kind] of Object.entries(old.members)) {
      if (!(name in cur.members)) breaking.push(`<${tag}>.${name} is gone`);
      else if (cur.members[name] !== kind) breaking.push(`<${tag}>.${name} was a ${kind}, is a ${cur.members[name]}`);
    }
    for (const e of old.events) if (!cur.events.includes(e)) breaking.push(`<${tag}>'s ${e} event is gone`);
    for (const attr of Object.keys(cur.attributes)) if (!(attr in old.attributes)) added.push(`<${tag} ${attr}>`);
    for (const name of Object.keys(cur.members)) if (!(name in old.members)) added.push(`<${tag}>.${name}`);
    for (const e of cur.events) if (!old.events.includes(e)) added.push(`<${tag}>'s ${e} event`);
  }
  for (const tag of Object.keys(now)) if (!then[tag]) added.push(`<${tag}>`);
  return { breaking, added };
}

const parts = (v) => v.split('.').map(Number);
/**
 * The least version after `released` that semver allows for `change` (compareSurfaces):
 * a break takes the next major (the next minor before 1.0), an addition the next minor (the next
 * patch before 1.0); no change asks for no new version.
 */
export function leastVersion(released, { breaking, added }) {
  const [x, y, z] = parts(released);
  if (breaking.length) return x === 0 ? `0.${y + 1}.0` : `${x + 1}.0.0`;
  if (added.length) return x === 0 ? `0.${y}.${z + 1}` : `${x}.${y + 1}.0`;
  return released;
}

/** Whether version `a` is at least `b`. */
export function atLeast(a, b) {
  const [p, q] = [parts(a), parts(b)];
  for (let i = 0; i < 3; i++) if (p[i] !== q[i]) return p[i] > q[i];
  return true;
}

async function main() {
  const root = fileURLToPath(new URL('..', import.meta.url));
  const ts = (await import('typescript')).default;
  const glue = await import(pathToFileURL(`${root}dist/pkg/ch24_wasm.js`).href);
  glue.initSync({ module: readFileSync(`${root}dist/pkg/ch24_wasm_bg.wasm`) });
  const limits = glue.widgetLimits();
  const cem = customElementsManifest({
    limits,
    declarations: readDeclarations(ts, readFileSync(`${root}widgets/index.d.ts`, 'utf8')),
    properties: readCustomProperties(readFileSync(`${root}widgets/widgets.css`, 'utf8')),
  });
  writeFileSync(`${root}dist/widgets/custom-elements.json`, `${JSON.stringify(cem, null, 2)}\n`);
  writeFileSync(`${root}dist/widgets/html-data.json`, `${JSON.stringify(htmlCustomData(cem, limits), null, 2)}\n`);
  console.log('[manifest] dist/widgets/custom-elements.json and html-data.json');
  if (process.argv.includes('--release')) {
    // Cutting a release: its API becomes the one the next version is compared with.
    const version = crateVersion(root);
    writeFileSync(`${root}${RELEASED}`, `${JSON.stringify({ version, elements: apiSurface(cem, limits) }, null, 2)}\n`);
    console.log(`[manifest] ${RELEASED}: the API of ${version}`);
  }
}

if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) await main();
