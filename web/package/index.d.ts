// Types of the npm package fieldstar-view: the <fieldstar-view> element (fieldstar-view.js, the
// ES-module entry; fieldstar-embed.js is the same element as a classic script), its `ready` API
// over postMessage, the same-origin API of the demo page (window.fieldstarReady) and the JSON the
// API answers with: a run as fieldstar::io::planJson writes it (core/io/src/run_json.cpp, the
// CLI's `fieldstar plan --format json`) and the demo's state() (web/app/app_api.cpp).
// docs/embedding.md is the reference; tests/browser/package.test.cjs checks these names against
// the real API.

/** [x, y] in cells (x = column, y = row); sub-cell for path points and event positions. */
export type Point = [number, number];
/** [x0, y0, x1, y1] in CSS pixels of the demo's page. */
export type ScreenRect = [number, number, number, number];

/** fieldstar::algorithmName (core/src/common.cpp). */
export type Algorithm = 'astar' | 'apf' | 'modified-apf' | 'modified-astar' | 'hybrid' | 'theta' | 'jps';
/** fieldstar::statusName (core/src/common.cpp). */
export type Status =
  | 'running' | 'reached' | 'local_minimum' | 'no_path' | 'invalid_start' | 'invalid_goal' | 'iteration_limit'
  | 'cancelled' | 'timeout';
/** fieldstar::eventName of the events a run lists (the high-volume ones are not in the JSON). */
export type EventType =
  | 'oscillation' | 'local_minimum' | 'handoff' | 'border' | 'border_rejected' | 'repulsion' | 'segment'
  | 'hedge' | 'descent' | 'shortened' | 'replan' | 'finished';

/** One low-volume event of a run (`result.events`; io::eventJson). */
export interface PlanEvent {
  type: EventType;
  at: Point;
  iteration: number;
  value: number;
  /** The planner that emitted it. */
  algo: Algorithm;
  /** = algo; kept in version 2 of the run JSON, dropped in the next. */
  planner: Algorithm;
  /** handoff: to_astar or to_apf. */
  direction?: 'to_astar' | 'to_apf';
  /** finished: the run's status. */
  status?: Status;
  /** handoff, border, border_rejected: the other end. */
  to?: Point;
  from?: 'apf' | 'astar';
  handoff_to?: 'apf' | 'astar';
  all_the_way?: boolean;
  /** local_minimum: the force cancellation ratio = value, rounded; kept in version 2, dropped in the next. */
  ratio?: number;
  /** oscillation: the angle [deg] = value, rounded; kept in version 2, dropped in the next. */
  angle?: number;
  /** repulsion: the repulsive gain = value, rounded; kept in version 2, dropped in the next. */
  gain?: number;
  route_index?: number;
  /** border: the local minimum it leaves. */
  minimum?: Point;
  /** border_rejected: where the probe ended. */
  probe_end?: Point;
  /** replan (simulation): blocked, local_minimum, goal_moved, retry. */
  reason?: string;
  segment?: string;
  first?: number;
  /** simulation events: simulated time [s]. */
  time?: number;
}

/** A stretch of the path and the planner that made it (io::segmentJson). */
export interface Segment {
  /** fieldstar::segmentName: the planner family that made it. */
  algo: 'apf' | 'astar' | 'theta' | 'jps' | 'hybrid';
  first: number;
  last: number;
  planner: Algorithm;
}

/** A run as `fieldstar plan --format json` prints it (io::planJson), plus the page's `map`. */
export interface PlanResult {
  algo: Algorithm;
  status: Status;
  /** [cells] */
  length: number;
  /** The hybrid's length before shortening [cells]. */
  raw_length: number;
  /** The line integral of the planning costs along the path [cost x cells]; = length without costs. */
  cost: number;
  /** The path's smallest distance to an obstacle or the map's edge [cells]; null without a path. */
  clearance: number | null;
  /** Planning time [ms]. */
  time_ms: number;
  /** The distance field's build time [ms]. */
  field_ms: number;
  expansions: number;
  /** Absent when plan({path: false}). */
  path?: Point[];
  segments: Segment[];
  /** Absent when plan({events: false}). */
  events?: PlanEvent[];
  /** APF steps. */
  iterations: number;
  local_minima: number;
  message: string;
  scenario?: string;
  size: [number, number];
  start: [number, number];
  goal: [number, number];
  mode: 'robust' | 'paper';
  connectivity: 4 | 8;
  heuristic: 'manhattan' | 'octile' | 'euclidean';
  /** The robot's radius [cells]. */
  radius: number;
  /** The run JSON's format version (io::kRunJsonVersion): 2. */
  version: number;
  /** The page's map size. */
  map: { width: number; height: number };
}

/** `fieldstar simulate --format json` without the per-tick trajectory (io::simulationJson). */
export interface SimulationResult {
  algo: Algorithm;
  status: SimulationStatus;
  time: number;
  replans: number;
  plans: number;
  min_clearance: number;
  length: number;
  events?: PlanEvent[];
  message: string;
  robot: { radius: number; speed: number };
  dt: number;
  max_time: number;
  moving: number;
  scenario?: string;
  size: [number, number];
  start: [number, number];
  goal: [number, number];
  mode: 'robust' | 'paper';
  connectivity: 4 | 8;
  heuristic: 'manhattan' | 'octile' | 'euclidean';
  /** The run JSON's format version (io::kRunJsonVersion): 2. */
  version: number;
}

/** fieldstar::simulationStatusName. */
export type SimulationStatus = 'running' | 'reached' | 'collision' | 'timeout' | 'no_path';

export interface MovingDisc { radius: number; speed: number; path: Point[] }

/** state().simulation */
export interface SimulationState {
  active: boolean;
  moving: MovingDisc[];
  status?: SimulationStatus;
  finished?: boolean;
  time?: number;
  ticks?: number;
  replans?: number;
  plans?: number;
  min_clearance?: number;
  length?: number;
  robot?: Point;
  /** [x, y, radius] of each disc now. */
  discs?: [number, number, number][];
  plan_points?: number;
  message?: string;
  result?: SimulationResult;
}

/** A compare row: io::resultJson without path and events, plus the row's id and label. */
export interface CompareRow {
  algo: Algorithm;
  status: Status;
  length: number;
  raw_length: number;
  cost: number;
  time_ms: number;
  expansions: number;
  segments: Segment[];
  iterations: number;
  local_minima: number;
  message: string;
  id: string;
  label: string;
  finished: boolean;
}

/** The page's load figures [ms from its navigation start] (web/shell/index.html). */
export interface Timing {
  script_start_ms: number;
  wasm_bytes: number;
  wasm_download_ms: number | null;
  wasm_streaming: boolean | null;
  /** The wasm came compiled from the <fieldstar-view> of a page of this origin (one compile for all its views). */
  wasm_shared: boolean;
  wasm_ready_ms: number | null;
  runtime_ready_ms: number | null;
  first_frame_ms: number | null;
  main_start_ms?: number;
  host_ready_ms?: number;
  app_ready_ms?: number;
}

/** state().layout: where the demo's parts are [CSS px]. */
export interface Layout {
  /** wide: panel left, timeline under the map; compact: a bar and a bottom sheet (narrow screens); minimal: the map alone. */
  mode: 'wide' | 'compact' | 'minimal';
  sheet: 'none' | 'controls' | 'timeline';
  display: ScreenRect;
  map: ScreenRect;
  panel: ScreenRect;
  timeline: ScreenRect;
  bar: ScreenRect;
  /** The boxes over the map (status, legend, notices) drawn in the last frame. */
  overlays: { [name: string]: ScreenRect };
  /** What the boxes keep clear: the start and the goal with their labels, the robot. */
  keep_clear: ScreenRect[];
  /** How many of those the boxes cover (0 unless there is no room anywhere). */
  covered: number;
}

/** The demo's state (state(), load(), replay()). */
export interface State {
  /** The build's version (the CMake project version; the package's). */
  version: string;
  finished: boolean;
  playing: boolean;
  scenario: string;
  description: string;
  algo: Algorithm;
  /** The picker's id: hybrid-paper for the hybrid in paper mode. */
  algo_id: string;
  mode: 'robust' | 'paper';
  status: Status;
  reached: boolean;
  local_minima: number;
  length: number;
  cost: number;
  /** The hybrid's phase: apf, astar, stretch, hedge, certify, done. */
  phase?: string;
  known_minima?: number;
  first_astar_ends_at: 'border' | 'goal' | '';
  result: PlanResult;
  speed: number | 'max';
  ui: 'full' | 'minimal';
  layers: string;
  notices: string[];
  map: { width: number; height: number; blocked: number; edits: number; costed: number; field_ms: number };
  start: [number, number];
  goal: [number, number];
  /** Every planner parameter as the URL writes it. */
  parameters: { [name: string]: string };
  searched_cells: number;
  /** screen = origin + (cell + 0.5) x scale [CSS px]. */
  view: { scale: number; origin: [number, number]; map_area: ScreenRect };
  frames: number;
  /** The page stopped drawing: it is far out of view. */
  paused: boolean;
  layout: Layout;
  perf: {
    frame_ms: number; frame_avg_ms: number; frame_max_ms: number; cpu_ms: number; cpu_avg_ms: number;
    texture_ms: number; texture_ui_avg_ms: number; upload_ms: number; field_image_ms: number;
    planner_ms: number; ui_ms: number; render_ms: number; startup_ms: number; fps: number; bench: boolean;
  };
  compare: { active: boolean; finished: boolean; rows: CompareRow[] };
  simulation: SimulationState;
  last_copy: { kind: '' | 'link' | 'embed'; text: string };
  /** The site's guide (explained/) the control panel links to ("" where there is none), and the last link opened. */
  guide: { url: string; opened: string };
  last_export: { kind: '' | 'png' | 'svg' | 'json'; count: number };
  replay: {
    active: boolean; iteration: number; iterations: number; reached: number; event: number;
    path_points: number; status: Status; path_end?: Point;
  };
  /** The `steps` layer: the run's APF steps, those with a proved-free disc, the circles drawn, the largest radius [cells]. */
  steps: { shown: boolean; steps: number; discs: number; drawn_discs: number; max_radius: number };
  touch: { fingers: number; gesture: 'none' | 'pan' | 'start' | 'goal' | 'pinch'; pinches: number };
  /** The controls as drawn in the last frame (copy-link, play, tool:paint, window:panel, ...). */
  items: { [name: string]: ScreenRect };
  timing: Timing;
  /** The page's memory figures, where the browser gives them (docs/embedding.md). */
  memory?: { [name: string]: unknown };
  /** The WebGL context: lost now, and how many times it was lost and restored. */
  graphics: { context_lost: boolean; losses: number; restores: number };
}

/** A map given to plan() / load(): Moving AI text, a bundled map name or a scenario-style object. */
export type MapInput =
  | string
  | { width: number; height: number; obstacles?: ({ rect: [number, number, number, number] } | { circle: [number, number, number] })[] }
  | { rows: string[] }
  | { generator: string; [key: string]: unknown };

/** Terrain cost regions, the scenario's "costs" syntax. */
export type CostRegions = { rect: [number, number, number, number]; cost: number }[] | { regions: unknown[] } | { file: string };

/** Options of plan() and load() (docs/embedding.md, "JavaScript API"). */
export interface QueryOptions {
  scenario?: string;
  map?: MapInput;
  start?: [number, number] | string;
  goal?: [number, number] | string;
  algo?: Algorithm | 'hybrid-paper';
  mode?: 'robust' | 'paper';
  /** By the names of fieldstar::parameterTable() (repulsive-gain, influence, connectivity, ...). */
  parameters?: { [name: string]: number | string | boolean };
  costs?: CostRegions;
  /** The parameters also work as top-level keys, as in the URL. */
  [parameter: string]: unknown;
}
export interface PlanOptions extends QueryOptions {
  /** false: no path in the answer. */
  path?: boolean;
  /** false: no events in the answer. */
  events?: boolean;
  /** Default 5000, at most 600000. */
  time_limit_ms?: number;
}
export interface LoadOptions extends QueryOptions {
  speed?: number | 'max';
  layers?: string;
  autoplay?: boolean;
  play?: boolean;
  compare?: boolean;
  ui?: 'full' | 'minimal';
  bench?: boolean;
  simulate?: boolean;
}

/** element.ready: the API over postMessage; every method answers with a Promise. */
export interface FieldstarViewApi {
  plan(options?: PlanOptions): Promise<PlanResult>;
  state(): Promise<State>;
  load(options?: LoadOptions): Promise<State>;
  permalink(): Promise<string>;
  replay(iteration?: number | { iteration: number } | null): Promise<State>;
  /** The element's iframe. */
  iframe: HTMLIFrameElement;
}

/** window.fieldstarReady of the demo page itself (same origin): the same methods, synchronous. */
export interface FieldstarPageApi {
  plan(options?: PlanOptions): PlanResult;
  state(): State;
  load(options?: LoadOptions): State;
  permalink(): string;
  replay(iteration?: number | { iteration: number } | null): State;
  timing: Timing;
}

/**
 * The element's attributes. Each one but src and loading becomes a URL parameter of the demo page
 * (docs/embedding.md, "URL parameters"), and so does every planner parameter by its CLI flag name.
 */
export interface FieldstarViewAttributes {
  /** The URL of the demo's index.html (its hash, a permalink #s=..., is kept). Required. */
  src: string;
  /** lazy: the iframe is made when the element comes near the viewport. */
  loading?: 'lazy' | 'eager';
  scenario?: string;
  algo?: Algorithm | 'hybrid-paper';
  mode?: 'robust' | 'paper';
  start?: string;
  goal?: string;
  autoplay?: '1' | '0';
  speed?: string;
  ui?: 'full' | 'minimal';
  layers?: string;
  costs?: string;
  compare?: '1' | '0';
  bench?: '1' | '0';
  simulate?: '1' | '0';
  radius?: string;
  'inflation-radius'?: string;
  'cost-scaling'?: string;
  'max-cost'?: string;
  connectivity?: '4' | '8';
  heuristic?: 'manhattan' | 'octile' | 'euclidean';
  'heuristic-weight'?: string;
  'max-expansions'?: string;
  'attractive-gain'?: string;
  'attractive-distance'?: string;
  'repulsive-gain'?: string;
  influence?: string;
  'minimum-distance'?: string;
  'border-is-obstacle'?: 'true' | 'false';
  'cost-gain'?: string;
  step?: string;
  'max-iterations'?: string;
  'goal-tolerance'?: string;
  'stall-iterations'?: string;
  'force-epsilon'?: string;
  'max-step-halvings'?: string;
  'oscillation-angle'?: string;
  'local-minimum-radius'?: string;
  'local-minimum-ratio'?: string;
  'discrete-minimum-test'?: 'true' | 'false';
  'modified-stall-iterations'?: string;
  'border-score'?: '2' | '3';
  'border-min-distance'?: string;
  'repulsive-gain-factor'?: string;
  'replan-stretch'?: 'true' | 'false';
  'max-handoffs'?: string;
  'max-border-probes'?: string;
  'border-probe-skip'?: string;
  'minimum-merge-radius'?: string;
  'minimum-progress'?: string;
  'escape-weight'?: string;
  'hedge-ratio'?: string;
  'length-bound'?: string;
  search?: 'astar' | 'jps';
  'max-step'?: string;
  shorten?: 'false' | 'true' | 'auto' | 'taut';
  'shortcut-clearance'?: string;
  predict?: 'velocity' | 'none' | 'exact';
  'prediction-horizon'?: string;
  'safety-margin'?: string;
  'incremental-replan'?: 'true' | 'false';
}

/** <fieldstar-view>: the fieldstar demo in an iframe, from any origin. */
export declare class FieldstarView extends HTMLElement {
  /** The build's version (the CMake project version; the package's). */
  static readonly version: string;
  readonly version: string;
  /** Resolves once the demo runs; rejects with the page's message (no WebGL 2) or after 120 s. */
  readonly ready: Promise<FieldstarViewApi>;
}

/** The build's version. */
export declare const version: string;
export default FieldstarView;

declare global {
  interface HTMLElementTagNameMap {
    'fieldstar-view': FieldstarView;
  }
  interface Window {
    /** On the demo page itself: resolves after the first frame, once the URL and the permalink are applied. */
    fieldstarReady?: Promise<FieldstarPageApi>;
  }
}
