// Type declarations for the chapter's widgets, as an author or a page script sees them.
// Import `widgets/index.js` once; every element below is then defined.
// The shapes of the core's results, and of those the bindings (ch24_wasm) assemble from
// them, are generated from their Rust types (widgets/generated/, written by `cargo test`);
// this file declares the elements around them and the run handle.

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
import type { Listed } from './generated/Listed';
import type { TracePoint } from './generated/TracePoint';
import type { Comparison } from './generated/Comparison';
import type { GreedWin } from './generated/GreedWin';
import type { DecisionRow } from './generated/DecisionRow';
import type { Pose } from './generated/Pose';
import type { StoppingChart } from './generated/StoppingChart';
import type { Ablation } from './generated/Ablation';
import type { AblationRow } from './generated/AblationRow';
import type { AblationRun } from './generated/AblationRun';
import type { StepRecord } from './generated/StepRecord';
import type { Sigmas } from './generated/Sigmas';
import type { Criteria } from './generated/Criteria';
import type { Pose2 } from './generated/Pose2';
import type { EdgeView } from './generated/EdgeView';
import type { CovarianceEllipse } from './generated/CovarianceEllipse';
import type { LoopClosure } from './generated/LoopClosure';
import type { FrontierCandidate } from './generated/FrontierCandidate';
import type { FrontierDecision } from './generated/FrontierDecision';
import type { ChaserGraph } from './generated/ChaserGraph';
import type { DOptNode } from './generated/DOptNode';
import type { DOptGraph } from './generated/DOptGraph';
import type { DOptBranchView } from './generated/DOptBranchView';
import type { DOptScenarioSummary } from './generated/DOptScenarioSummary';
import type { G2oCriteria } from './generated/G2oCriteria';

export type {
  Summary, Robustness, Policy, StopReason, Candidate, Decision, StopPoint, DetourPolicy, CandidateScore, TrialSummary,
  BranchSummary, Branch, SlamSummary, Localization, Listed, TracePoint, Pose, StoppingChart, Ablation, AblationRow, AblationRun,
  StepRecord, Sigmas, Criteria, Pose2, EdgeView, CovarianceEllipse, LoopClosure, FrontierCandidate, FrontierDecision,
  ChaserGraph, DOptNode, DOptGraph, DOptBranchView, DOptScenarioSummary, G2oCriteria,
};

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

/**
 * The wasm handle of one exploration run (ch24_wasm's `ExplorationRun`): what a page
 * script may read from it. Stepping it directly bypasses the widget's drawing.
 */
export interface ExplorationRun {
  readonly width: number;
  readonly height: number;
  /** Cell edge, metres. */
  readonly resolution: number;
  readonly seed: number;
  readonly policy: Policy;
  readonly wC: number;
  step(): boolean;
  stepMany(n: number): number;
  decide(): FrontierDecision | null;
  lastDecision(): FrontierDecision | null;
  runToEnd(): ExplorationSummary;
  summary(): ExplorationSummary;
  digest(): string;
  slamReadouts(): SlamSummary | null;
  graph(): ChaserGraph | null;
  blacklisted(): Listed[];
  /** Address of the log odds (f64, row-major `y * width + x`) in the module's memory. */
  logOddsPtr(): number;
  cellCount(): number;
  /** The classification thresholds `[free_below, occupied_above]` on p. */
  thresholds(): number[];
  /** Metres and radians. */
  pose(): Pose;
  robotCell(): Uint32Array;
  /** The remaining path, next cell first, flat `[x0, y0, x1, y1, …]`. */
  path(): Uint32Array;
  frontierCells(): Uint32Array;
  frontierRegions(): Uint32Array;
  traceFrom(start: number): TracePoint[];
  traceLength(): number;
  /** Undefined while running. */
  stopReason(): StopReason | undefined;
  isDone(): boolean;
  distanceM(): number;
  steps(): number;
  decisions(): number;
  stallSteps(): number;
  initialEntropyBits(): number;
}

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
  readonly run: ExplorationRun;
  /** The blacklisted targets of the current run, as drawn (empty when the blacklist is off). */
  readonly listed: Listed[];
  /** Compare mode: the policies ticked in its panel on the current seed and w_C, drawn; also returned. */
  compare(): Comparison;
  /** Exercise 5's finder over seeds 1…`seeds` (10) at every w_C, in Web Workers; the list `--exercise-5` prints. */
  findGreed(seeds?: number): Promise<GreedWin[]>;
}

/** What the run's decision log holds (`el.run.decisionLog()`, saved as CSV or JSON). */
export type { DecisionRow };

/** Events of `StoppingCurve`: name → event (listen with addEventListener). */
export interface StoppingCurveEvents {
  stop: CustomEvent<{ epsilon: number; stop: StopPoint }>;
}

/** `<stopping-curve seed policy w-c epsilon>` */
export declare class StoppingCurve extends ChapterWidget {
  /** Where the gain-per-cost floor at the current ε stops the run. */
  readonly stop: StopPoint | null;
  /** The core's stoppingCurve result: points, decisions, bands; null before it arrives. */
  readonly chart: StoppingChart | null;
}

/** A table as the widget shows it: the core's, with the robustness settings it was computed at. */
export type LiveAblation = Ablation & { options: Robustness };

/** One computed table and its timings (the `computed` event's detail, what `nextTable` resolves). */
export interface ComputedTable {
  w_c: number;
  options: Robustness;
  /** The longest time one share of its runs took in its worker, in milliseconds. */
  ms: number;
  /** From the request to the table, in milliseconds. */
  wallMs: number;
  table: LiveAblation;
}

/** Events of `AblationTable`: name → event (listen with addEventListener). */
export interface AblationTableEvents {
  computing: CustomEvent<{ w_c: number }>;
  computed: CustomEvent<ComputedTable>;
}

/**
 * `<ablation-table for="ID">`: the three policies over seeds 1–10 at the followed element's
 * w-c and robustness attributes (without `for`, its own `w-c`, `seeds` and robustness attributes).
 */
export declare class AblationTable extends ChapterWidget {
  /** The next table computed; with `w_c` (and `options`), the next one computed for those settings. */
  nextTable(w_c?: number, options?: Partial<Robustness>): Promise<ComputedTable>;
  /** The last table: rows per policy and runs (each a run's summary and step counts). */
  readonly table: LiveAblation | null;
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
  step: CustomEvent<StepRecord>;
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
  /** `view` is null back at the decision point. */
  branch: CustomEvent<{ branch: Branch | 'none'; view: DOptBranchView | null }>;
}

/** `<d-optimality seed odometry-sigma odometry-sigma-theta loop-sigma loop-sigma-theta branch>` */
export declare class DOptimality extends ChapterWidget {
  preview(branch: Branch): DOptBranchView;
  take(branch: Branch | 'none'): DOptBranchView | null;
  /** The native `d_optimality --json` scenario object. */
  scenario(): DOptScenarioSummary;
  /**
   * Draws a g2o pose graph and computes its criteria in a worker (the fields of
   * `d_optimality --g2o FILE --json`); null when the file is refused (the widget shows
   * the line) or a newer one was loaded meanwhile.
   */
  loadG2o(text: string, name?: string): Promise<G2oCriteria | null>;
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
