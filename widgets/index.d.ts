// Type declarations for the chapter's widgets, as an author or a page script sees them.
// Import `widgets/index.js` once; every element below is then defined.
// The shapes of the core's results are generated from its Rust types (widgets/generated/,
// written by `cargo test`); this file declares the elements around them.

import type { Summary } from './generated/Summary';
import type { Robustness } from './generated/Robustness';
import type { Policy } from './generated/Policy';
import type { StopReason } from './generated/StopReason';
import type { Candidate } from './generated/Candidate';
import type { Decision } from './generated/Decision';
import type { StopPoint } from './generated/StopPoint';
import type { DetourPolicy } from './generated/DetourPolicy';
import type { CandidateScore } from './generated/CandidateScore';
import type { TrialSummary } from './generated/TrialSummary';
import type { BranchSummary } from './generated/BranchSummary';
import type { Branch } from './generated/Branch';
import type { SlamSummary } from './generated/SlamSummary';
import type { Localization } from './generated/Localization';

export type { Summary, Robustness, Policy, StopReason, Candidate, Decision, StopPoint, DetourPolicy, CandidateScore, TrialSummary, BranchSummary, Branch, SlamSummary, Localization };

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
  /** Resolves once the figure is complete: started, and (the ablation table) its first table shown. What window.print() waits for. */
  whenSettled(): Promise<void | this>;
  /** Whether whenSettled() has resolved or rejected. */
  isSettled(): boolean;
  /** Whether the animation wants to run (it still pauses offscreen and in hidden tabs). */
  playing: boolean;
}


/**
 * One exploration run; the same fields and digest as a line of `autonomous_explore --json`.
 * A run with SLAM localization also carries the SLAM readouts.
 */
export type ExplorationSummary = Summary & Partial<SlamSummary>;

/** A candidate as the widget hands it out: the core's, and whether it was chosen. */
export type FrontierCandidate = Candidate & { chosen: boolean };

/** The current decision: the core's, with its candidates marked and its ordinal. */
export type FrontierDecision = Omit<Decision, 'candidates'> & { candidates: FrontierCandidate[]; number: number };

/** Events of `FrontierChaser`: name → event (listen with addEventListener). */
export interface FrontierChaserEvents {
  decision: CustomEvent<{ candidates: FrontierCandidate[]; chosen: number | null }>;
  done: CustomEvent<{ summary: ExplorationSummary }>;
}

/**
 * `<frontier-chaser seed policy w-c speed autoplay windows inflation blacklist d-min
 * hysteresis split-cells localization w-g>`; the last eight are the core's `Robustness`
 * (the robustness panel's six, then the active-SLAM panel's: `ideal` or `slam`, and w_G).
 */
export declare class FrontierChaser extends ChapterWidget {
  runToEnd(): Promise<ExplorationSummary>;
  decision(): FrontierDecision | null;
  /** Trajectory error, map error, ln Dopt, loop closures now; null with ideal localization. */
  slamReadouts(): SlamSummary | null;
  step(n?: number): Promise<number>;
  startRun(): void;
  /** The underlying wasm handle (read from it; stepping it directly bypasses the drawing). */
  readonly run: unknown;
  /** The blacklisted targets of the current run, as drawn (empty when the blacklist is off). */
  readonly listed: Listed[];
}

/** A target the blacklist gave up, and why (the core's `Listed`). */
export interface Listed {
  target: [number, number];
  /** The decision, counted from 1, that listed it. */
  decision: number;
  /** Decisions in a row it was chosen. */
  choices: number;
  /** Cells the known map grew by meanwhile (negative if it shrank). */
  grew_cells: number;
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
  computed: CustomEvent<{ w_c: number; options: Robustness; ms: number; wallMs: number; table: unknown }>;
}

/**
 * `<ablation-table for="ID">`: the three policies over seeds 1–10 at the followed element's
 * w-c and robustness attributes (without `for`, its own `w-c`, `seeds` and robustness attributes).
 */
export declare class AblationTable extends ChapterWidget {
  /** Resolves with the next table to be computed. */
  /** The next table computed; with `w_c` (and `options`), the next one computed for those settings. */
  nextTable(w_c?: number, options?: Partial<Robustness>): Promise<{ w_c: number; options: Robustness; ms: number; wallMs: number; table: unknown }>;
  /** The last table: rows per policy and runs (each an ExplorationSummary with more fields). */
  readonly table: { rows: unknown[]; runs: unknown[] } | null;
  /** The longest time one share of the last table's runs took in its worker, in milliseconds. */
  readonly ms: number | null;
}


export type DetourCandidate = CandidateScore;

export interface DetourTrials {
  noise: number;
  base_seed: number;
  layout: 'chapter' | 'two_away';
  /** Each batch, with the worker's wall-clock milliseconds per decision. */
  policies: (TrialSummary & { ms_per_decision: number })[];
}

/** Events of `DisambiguationDetour`: name → event (listen with addEventListener). */
export interface DisambiguationDetourEvents {
  step: CustomEvent<Record<string, unknown>>;
  done: CustomEvent<{ success: boolean; distance_to_goal_m: number }>;
}

/** `<disambiguation-detour noise policy layout seed trials>` */
export declare class DisambiguationDetour extends ChapterWidget {
  /** Every policy over `n` seeded trials on the current layout in a Web Worker; the native example's figures and digests. */
  runTrials(n?: number): Promise<DetourTrials>;
  candidates(): DetourCandidate[];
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
