// Type declarations for the chapter's widgets, as an author or a page script sees them.
// Import `widgets/index.js` once; every element below is then defined.

/** Events of `ChapterWidget`: name → event (listen with addEventListener). */
export interface ChapterWidgetEvents {
  ready: CustomEvent<void>;
  failed: CustomEvent<string>;
}

/** What every widget shares (widgets/base.js). */
export declare class ChapterWidget extends HTMLElement {
  /** idle → loading → ready, or failed (the reason is shown inside the widget). */
  readonly state: 'idle' | 'loading' | 'ready' | 'failed';
  /** Starts the widget now (it otherwise starts when scrolled near) and resolves when ready. */
  whenReady(): Promise<this>;
  /** Whether the animation wants to run (it still pauses offscreen and in hidden tabs). */
  playing: boolean;
}

export type Policy = 'lawnmower' | 'nearest' | 'utility';
export type StopReason = 'no_frontiers' | 'gain_rate' | 'budget' | 'step_cap' | 'stalled' | 'sweep_done';

/** One exploration run; the same fields and digest as a line of `autonomous_explore --json`. */
export interface ExplorationSummary {
  policy: Policy;
  seed: number;
  w_c: number;
  reached_target: boolean;
  distance_to_target_m: number | null;
  total_distance_m: number;
  final_entropy_bits: number;
  cells_resolved: number;
  bits_per_metre: number;
  stop_reason: StopReason;
  /** FNV-1a 64 of the run's state, 16 hex digits. */
  digest: string;
  distance_to_90_m: number | null;
  distance_to_99_m: number | null;
}

export interface FrontierCandidate {
  frontier: number;
  /** Grid cell [x, y]; x to the right, y down, 0.15 m per cell. */
  target: [number, number];
  heading: number;
  info_bits: number;
  cost_m: number;
  graph_gain: number;
  utility: number;
  chosen: boolean;
}

export interface FrontierDecision {
  candidates: FrontierCandidate[];
  chosen: number | null;
  target: [number, number] | null;
  path: [number, number][];
  best_rate: number | null;
  stop: StopReason | null;
  number: number;
}

/** Events of `FrontierChaser`: name → event (listen with addEventListener). */
export interface FrontierChaserEvents {
  decision: CustomEvent<{ candidates: FrontierCandidate[]; chosen: number | null }>;
  done: CustomEvent<{ summary: ExplorationSummary }>;
}

/** `<frontier-chaser seed policy w-c speed autoplay>` */
export declare class FrontierChaser extends ChapterWidget {
  runToEnd(): Promise<ExplorationSummary>;
  decision(): FrontierDecision | null;
  step(n?: number): Promise<number>;
  startRun(): void;
  /** The underlying wasm handle (read from it; stepping it directly bypasses the drawing). */
  readonly run: unknown;
}

export interface StopPoint {
  /** Index of the trace point where the run stops. */
  point: number;
  distance_m: number;
  cleared_bits: number;
  share: number;
  remaining_m: number;
  remaining_share: number;
  reason: StopReason;
  /** The best I/C of the decision that fired the floor (null if the run ended otherwise). */
  decision_rate: number | null;
}

/** Events of `StoppingCurve`: name → event (listen with addEventListener). */
export interface StoppingCurveEvents {
  stop: CustomEvent<{ epsilon: number; stop: StopPoint }>;
}

/** `<stopping-curve seed policy w-c epsilon>` */
export declare class StoppingCurve extends ChapterWidget {
  /** Where the gain-per-cost floor at the current ε stops the run. */
  readonly stop: StopPoint | null;
  /** The core's stoppingCurve result: points, decisions, bands. */
  readonly chart: unknown;
}

/** Events of `AblationTable`: name → event (listen with addEventListener). */
export interface AblationTableEvents {
  computing: CustomEvent<{ w_c: number }>;
  computed: CustomEvent<{ w_c: number; ms: number; wallMs: number; table: unknown }>;
}

/** `<ablation-table for="ID">`: the three policies over seeds 1–10 at the followed element's w-c. */
export declare class AblationTable extends ChapterWidget {
  /** Resolves with the next table to be computed. */
  /** The next table computed; with `w_c`, the next one computed for that w_C. */
  nextTable(w_c?: number): Promise<{ w_c: number; ms: number; wallMs: number; table: unknown }>;
  /** The last table: rows per policy and runs (each an ExplorationSummary with more fields). */
  readonly table: { rows: unknown[]; runs: unknown[] } | null;
  /** Time the last table took in the workers, in milliseconds. */
  readonly ms: number | null;
}

export type DetourPolicy = 'entropy_greedy' | 'goal_greedy';

export interface DetourCandidate {
  name: string;
  displacement_m: number;
  whole_spacings: boolean;
  info_bits: number;
  net_bits: number;
  cost_m: number;
  task_cost_m: number;
  utility: number;
}

export interface DetourTrials {
  noise: number;
  base_seed: number;
  policies: { policy: DetourPolicy; noise: number; trials: number; successes: number; success_rate: number; mean_steps: number; digest: string }[];
}

/** Events of `DisambiguationDetour`: name → event (listen with addEventListener). */
export interface DisambiguationDetourEvents {
  step: CustomEvent<Record<string, unknown>>;
  done: CustomEvent<{ success: boolean; distance_to_goal_m: number }>;
}

/** `<disambiguation-detour noise policy seed trials>` */
export declare class DisambiguationDetour extends ChapterWidget {
  /** Both policies over `n` seeded trials in a Web Worker; the native example's figures and digests. */
  runTrials(n?: number): Promise<DetourTrials>;
  candidates(): DetourCandidate[];
}

export type Branch = 'push_on' | 'close_loop';

/** One branch at the decision point; the fields of `d_optimality --json`'s scenario entries. */
export interface BranchSummary {
  delta_log_det: number;
  d_opt_before: number;
  d_opt_after: number;
  a_opt_after: number;
  e_opt_after: number;
  error_before_m: number;
  error_after_m: number;
  digest: string;
  [more: string]: unknown;
}

/** Events of `DOptimality`: name → event (listen with addEventListener). */
export interface DOptimalityEvents {
  branch: CustomEvent<{ branch: Branch | 'none'; view: unknown }>;
}

/** `<d-optimality seed odometry-sigma odometry-sigma-theta loop-sigma loop-sigma-theta branch>` */
export declare class DOptimality extends ChapterWidget {
  preview(branch: Branch): BranchSummary;
  take(branch: Branch | 'none'): BranchSummary | null;
  /** The native `d_optimality --json` scenario object. */
  scenario(): { seed: number; odometry_sigma: unknown; loop_closure_sigma: unknown; push_on: BranchSummary; close_loop: BranchSummary };
  /**
   * Draws a g2o pose graph and computes its criteria in a worker (the fields of
   * `d_optimality --g2o FILE --json`); null when the file is refused (the widget shows
   * the line) or a newer one was loaded meanwhile.
   */
  loadG2o(text: string, name?: string): Promise<G2oCriteria | null>;
}

/** The criteria of a g2o graph, gauge = its first vertex. */
export interface G2oCriteria {
  nodes: number;
  edges: number;
  log_det: number;
  d_opt: number;
  a_opt: number;
  e_opt: number;
}

/** `<reference-run seed steps>`: the determinism harness's seeded run and its digest. */
export declare class ReferenceRun extends ChapterWidget {
  readonly digest: string;
}

declare global {
  interface HTMLElementTagNameMap {
    'frontier-chaser': FrontierChaser;
    'stopping-curve': StoppingCurve;
    'ablation-table': AblationTable;
    'disambiguation-detour': DisambiguationDetour;
    'd-optimality': DOptimality;
    'reference-run': ReferenceRun;
  }
}
