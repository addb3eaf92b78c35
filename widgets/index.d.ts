// Type declarations for the chapter's widgets, as an author or a page script sees them.
// Import `widgets/index.js` once; every element below is then defined.

/** What every widget shares (widgets/base.js). */
export declare class ChapterWidget extends HTMLElement {
  /** idle → loading → ready, or failed (the reason is shown inside the widget). */
  readonly state: 'idle' | 'loading' | 'ready' | 'failed';
  /** Starts the widget now (it otherwise starts when scrolled near) and resolves when ready. */
  whenReady(): Promise<this>;
  /** Whether the animation wants to run (it still pauses offscreen and in hidden tabs). */
  playing: boolean;
  addEventListener(type: 'ready', listener: (e: CustomEvent<void>) => void): void;
  addEventListener(type: 'failed', listener: (e: CustomEvent<string>) => void): void;
  addEventListener(type: string, listener: EventListenerOrEventListenerObject): void;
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
  best_rate: number;
  stop: StopReason | null;
  number: number;
}

/** `<frontier-chaser seed policy w-c speed autoplay>` */
export declare class FrontierChaser extends ChapterWidget {
  runToEnd(): Promise<ExplorationSummary>;
  decision(): FrontierDecision | null;
  step(n?: number): Promise<number>;
  startRun(): void;
  addEventListener(type: 'decision', listener: (e: CustomEvent<{ candidates: FrontierCandidate[]; chosen: number | null }>) => void): void;
  addEventListener(type: 'done', listener: (e: CustomEvent<{ summary: ExplorationSummary }>) => void): void;
  addEventListener(type: string, listener: EventListenerOrEventListenerObject): void;
}

export interface StopPoint {
  distance_m: number;
  bits: number;
  share: number;
  remaining_m: number;
  remaining_share: number;
  reason: StopReason;
}

/** `<stopping-curve seed policy w-c epsilon>` */
export declare class StoppingCurve extends ChapterWidget {
  /** Where the gain-per-cost floor at the current ε stops the run. */
  readonly stop: StopPoint | null;
  addEventListener(type: 'stop', listener: (e: CustomEvent<{ epsilon: number; stop: StopPoint }>) => void): void;
  addEventListener(type: string, listener: EventListenerOrEventListenerObject): void;
}

/** `<ablation-table for="ID">`: the three policies over seeds 1–10 at the followed element's w-c. */
export declare class AblationTable extends ChapterWidget {
  /** Resolves with the next table to be computed. */
  nextTable(): Promise<{ w_c: number; ms: number; wallMs: number; table: unknown }>;
  addEventListener(type: 'computing', listener: (e: CustomEvent<{ w_c: number }>) => void): void;
  addEventListener(type: 'computed', listener: (e: CustomEvent<{ w_c: number; ms: number; wallMs: number; table: unknown }>) => void): void;
  addEventListener(type: string, listener: EventListenerOrEventListenerObject): void;
}

export type DetourPolicy = 'entropy_greedy' | 'goal_greedy';

export interface DetourCandidate {
  name: string;
  displacement_m: number;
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

/** `<disambiguation-detour noise policy seed trials>` */
export declare class DisambiguationDetour extends ChapterWidget {
  /** Both policies over `n` seeded trials in a Web Worker; the native example's figures and digests. */
  runTrials(n?: number): Promise<DetourTrials>;
  candidates(): DetourCandidate[];
  addEventListener(type: 'step', listener: (e: CustomEvent<Record<string, unknown>>) => void): void;
  addEventListener(type: 'done', listener: (e: CustomEvent<{ success: boolean; distance_to_goal_m: number }>) => void): void;
  addEventListener(type: string, listener: EventListenerOrEventListenerObject): void;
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
    'reference-run': ReferenceRun;
  }
}
