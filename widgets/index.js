// The one module an author includes; it defines every widget's custom element.
//   <script type="module" src="widgets/index.js"></script>
export { ReferenceRun } from './reference-run.js';
export { FrontierChaser } from './frontier-chaser.js';
export { DisambiguationDetour } from './disambiguation-detour.js';
export { StoppingCurve } from './stopping-curve.js';
export { AblationTable } from './ablation-table.js';
export { DOptimality } from './d-optimality.js';
