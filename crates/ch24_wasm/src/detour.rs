//! Bindings for the Disambiguation Detour (`ch24_explore::detour`).
//!
//! A [`DetourSession`] owns one seeded [`Detour`] episode that the widget steps;
//! the free functions expose the seeded trial batch, the flip point of
//! exercise 4 and the start candidates. Everything here converts types: the
//! scoring, the choice and the filter all live in the core.

use ch24_explore::detour::{
    argmax_utility, flip_noise, run_trials, start_candidates, trials_csv, Detour, DetourConfig,
    Policy, TrialSummary,
};
use ch24_explore::detour::{CorridorLayout, Feature, LayoutName};
use ch24_explore::digest::to_hex;
use serde::Serialize;
use wasm_bindgen::prelude::*;

use crate::convert::{seed_from_js, to_js, to_js_error};

/// Policies cross as the core's serialised names ("entropy_greedy", "goal_greedy", "pomcp").
fn policy_from_js(name: &str) -> Result<Policy, JsError> {
    Policy::parse(name).map_err(to_js_error)
}

/// Layouts cross as the core's names ("chapter", "two_away"); absent means the chapter's.
fn config_from_js(noise: f64, layout: Option<String>) -> Result<DetourConfig, JsError> {
    Ok(DetourConfig::with_layout(layout_from_js(layout)?, noise))
}

/// A layout's name (absent: the chapter's corridor).
fn layout_from_js(layout: Option<String>) -> Result<LayoutName, JsError> {
    match layout {
        Some(name) => LayoutName::parse(&name).map_err(to_js_error),
        None => Ok(LayoutName::Chapter),
    }
}

/// Trial counts cross as numbers; a fraction or a negative count is refused
/// here, and zero is left for the core to refuse with its own message.
fn count_from_js(n: f64) -> Result<usize, JsError> {
    if (0.0..=u32::MAX as f64).contains(&n) && n.fract() == 0.0 {
        Ok(n as usize)
    } else {
        Err(JsError::new(&format!(
            "the number of trials must be a whole number, got {n}"
        )))
    }
}

/// What the widget needs to draw the corridor: the layout in metres and the
/// rasterised feature of every cell (doors and the alcove are runs of cells).
#[derive(Serialize)]
struct CorridorView<'a> {
    cells: usize,
    layout: &'a CorridorLayout,
    features: &'a [Feature],
    door_spacing_cells: usize,
    alcove_cell: usize,
    goal_cell: usize,
    start_cells: &'a [usize],
}

/// One seeded episode of the Disambiguation Detour, stepped by the widget.
#[wasm_bindgen]
pub struct DetourSession {
    detour: Detour,
    policy: Policy,
}

#[wasm_bindgen]
impl DetourSession {
    /// A fresh episode: the true start is drawn among the hypotheses from `seed`.
    /// `layout` is "chapter" (when omitted) or "two_away".
    #[wasm_bindgen(constructor)]
    pub fn new(
        noise: f64,
        seed: f64,
        policy: &str,
        layout: Option<String>,
    ) -> Result<DetourSession, JsError> {
        let policy = policy_from_js(policy)?;
        let seed = seed_from_js(seed)?;
        let config = config_from_js(noise, layout)?;
        let detour = Detour::new(config, seed).map_err(to_js_error)?;
        Ok(Self { detour, policy })
    }

    /// Every candidate scored at the current belief, as plain objects.
    pub fn candidates(&self) -> Result<JsValue, JsError> {
        to_js(&self.detour.candidates())
    }

    /// Index into `candidates()` of the largest utility (the entropy-greedy choice).
    #[wasm_bindgen(js_name = argmaxIndex)]
    pub fn argmax_index(&self) -> usize {
        argmax_utility(&self.detour.candidates())
    }

    /// Index into `candidates()` of what the session's policy would choose.
    #[wasm_bindgen(js_name = choiceIndex)]
    pub fn choice_index(&self) -> usize {
        self.detour.choice_index(self.policy)
    }

    /// The POMCP search the next lookahead step would run, run now with the
    /// same seed: `{ action, command, values: [{ action, candidate, value,
    /// visits }], simulations, depth, nodes }`.
    pub fn lookahead(&self) -> Result<JsValue, JsError> {
        to_js(&self.detour.lookahead())
    }

    /// The search behind the last step, or `undefined` if it made none.
    #[wasm_bindgen(js_name = lastSearch)]
    pub fn last_search(&self) -> Result<JsValue, JsError> {
        match self.detour.last_search() {
            Some(d) => to_js(d),
            None => Ok(JsValue::UNDEFINED),
        }
    }

    /// One decision with the session's policy: the step record, or `undefined`
    /// once the episode is over.
    pub fn step(&mut self) -> Result<JsValue, JsError> {
        match self.detour.step(self.policy) {
            Some(record) => to_js(&record),
            None => Ok(JsValue::UNDEFINED),
        }
    }

    /// A copy of the belief over cells (a `Float64Array`).
    pub fn belief(&self) -> Vec<f64> {
        self.detour.belief().to_vec()
    }

    #[wasm_bindgen(getter = truePositionM)]
    pub fn true_position_m(&self) -> f64 {
        self.detour.true_position_m()
    }

    #[wasm_bindgen(getter = mapPositionM)]
    pub fn map_position_m(&self) -> f64 {
        self.detour.map_position_m()
    }

    #[wasm_bindgen(getter = entropyBits)]
    pub fn entropy_bits(&self) -> f64 {
        self.detour.entropy_bits()
    }

    #[wasm_bindgen(getter)]
    pub fn done(&self) -> bool {
        self.detour.done()
    }

    #[wasm_bindgen(getter)]
    pub fn steps(&self) -> usize {
        self.detour.steps()
    }

    #[wasm_bindgen(getter = startIndex)]
    pub fn start_index(&self) -> usize {
        self.detour.start_index()
    }

    #[wasm_bindgen(getter)]
    pub fn noise(&self) -> f64 {
        self.detour.config().noise
    }

    /// "chapter" or "two_away".
    #[wasm_bindgen(getter)]
    pub fn layout(&self) -> String {
        let layout = &self.detour.config().layout;
        LayoutName::ALL
            .into_iter()
            .find(|l| &l.layout() == layout)
            .map_or("custom", LayoutName::name)
            .to_string()
    }

    #[wasm_bindgen(getter)]
    pub fn policy(&self) -> String {
        self.policy.name().to_string()
    }

    /// The outcome so far (final once `done`): seed, steps, arrived, success, positions.
    pub fn outcome(&self) -> Result<JsValue, JsError> {
        to_js(&self.detour.outcome())
    }

    /// Every step record so far.
    pub fn history(&self) -> Result<JsValue, JsError> {
        to_js(&self.detour.history())
    }

    /// The corridor's layout for drawing (see `CorridorView`).
    pub fn corridor(&self) -> Result<JsValue, JsError> {
        let corridor = self.detour.corridor();
        to_js(&CorridorView {
            cells: corridor.len(),
            layout: &self.detour.config().layout,
            features: &corridor.features,
            door_spacing_cells: corridor.door_spacing_cells,
            alcove_cell: corridor.alcove_cell,
            goal_cell: corridor.goal_cell,
            start_cells: &corridor.start_cells,
        })
    }

    /// The noise slider: later scores and readings use the new detector noise.
    #[wasm_bindgen(js_name = setNoise)]
    pub fn set_noise(&mut self, noise: f64) -> Result<(), JsError> {
        self.detour.set_noise(noise).map_err(to_js_error)
    }

    /// The policy selector: later steps choose with the new policy.
    #[wasm_bindgen(js_name = setPolicy)]
    pub fn set_policy(&mut self, policy: &str) -> Result<(), JsError> {
        self.policy = policy_from_js(policy)?;
        Ok(())
    }

    /// The episode's digest so far, 16 hex digits.
    pub fn digest(&self) -> Result<String, JsError> {
        self.detour.digest().map(to_hex).map_err(to_js_error)
    }
}

/// `n` seeded episodes with seeds `baseSeed, baseSeed + 1, …`, summarised
/// (policy, noise, trials, successes, success_rate, mean_steps, digest), on
/// `layout` ("chapter" when omitted, or "two_away").
#[wasm_bindgen(js_name = detourTrials)]
pub fn detour_trials(
    noise: f64,
    n: f64,
    policy: &str,
    base_seed: f64,
    layout: Option<String>,
) -> Result<JsValue, JsError> {
    let policy = policy_from_js(policy)?;
    let n = count_from_js(n)?;
    let base_seed = seed_from_js(base_seed)?;
    let config = config_from_js(noise, layout)?;
    let summary = run_trials(&config, n, policy, base_seed).map_err(to_js_error)?;
    to_js(&summary)
}

/// Batches of `detourTrials` (each policy's, say) as CSV, the bytes
/// `disambiguation_detour --csv` prints for the same setting.
#[wasm_bindgen(js_name = detourTrialsCsv)]
pub fn detour_trials_csv(
    batches: JsValue,
    base_seed: f64,
    layout: Option<String>,
) -> Result<String, JsError> {
    let batches: Vec<TrialSummary> = serde_wasm_bindgen::from_value(batches)
        .map_err(|e| JsError::new(&format!("not a list of trial batches: {e}")))?;
    let base_seed = seed_from_js(base_seed)?;
    Ok(trials_csv(layout_from_js(layout)?, base_seed, &batches))
}

/// The detector noise at which the start's argmax moves from the alcove detour
/// to the direct route (exercise 4); `undefined` if it does not flip in 0–0.5.
#[wasm_bindgen(js_name = detourFlipNoise)]
pub fn detour_flip_noise() -> Result<Option<f64>, JsError> {
    flip_noise(&DetourConfig::default()).map_err(to_js_error)
}

/// The candidates scored at the start belief for a given detector noise and
/// layout ("chapter" when omitted, or "two_away").
#[wasm_bindgen(js_name = detourStartCandidates)]
pub fn detour_start_candidates(noise: f64, layout: Option<String>) -> Result<JsValue, JsError> {
    let candidates = start_candidates(&config_from_js(noise, layout)?).map_err(to_js_error)?;
    to_js(&candidates)
}
