// <reference-run>: the determinism harness made visible. It runs the core's seeded
// reference walk in wasm and prints its digest, which the determinism check in docs/determinism.md
// compares with the native `reference_walk` example and tests/golden/foundation.txt.
import { ChapterWidget, h } from './base.js';
import { ATTRIBUTES } from './attributes.js';

export class ReferenceRun extends ChapterWidget {
  static attributeSpecs = ATTRIBUTES['reference-run'];
  static fallbackText = 'A seeded reference run whose digest matches the native build bit for bit.';

  setup(core, { seed, steps }) {
    this.output = h('output', { class: 'digest', 'data-digest': '' });
    this.body.append(
      h('p', {}, `reference_walk seed=${seed} steps=${steps}: `, this.output),
    );
    this.attributesChanged({ seed, steps });
  }

  attributesChanged({ seed, steps }) {
    this.digest = this.core.referenceDigest(seed, steps);
    this.output.textContent = this.digest;
    this.output.dataset.digest = this.digest;
  }
}

customElements.define('reference-run', ReferenceRun);
