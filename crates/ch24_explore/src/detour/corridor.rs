//! The Disambiguation Detour's world: a straight corridor whose doors repeat.
//!
//! Coordinates are one-dimensional, in metres along the corridor, from the
//! rear end wall (x = 0) forward. The corridor is a row of cells of
//! [`CorridorLayout::cell_m`] metres (0.25 m by default); cell `i` stands for the
//! position `x = i · cell_m`, so every coordinate the chapter quotes (2.5, 3.75,
//! 7.5, 17.5 m) is a whole cell and no move is ever rounded.
//!
//! The default layout (`CorridorLayout::default`), 25 m long, 100 cells:
//! * doors centred every 2.5 m, at x = 2.5, 5.0, …, 22.5, each 1.25 m wide
//!   (five cells: centre ± 0.5 m);
//! * the alcove centred at x = 3.75 m, 0.75 m wide (three cells), halfway between
//!   two doors: it is 3.75 m behind the rear start hypothesis, a distance that is
//!   not a whole number of door spacings, which is what breaks the symmetry;
//! * two start hypotheses at x = 7.5 m and x = 10.0 m, one door spacing apart:
//!   the robot knows it stands in front of a door but not which one;
//! * the goal at x = 17.5 m, four spacings ahead of the rear hypothesis.
//!
//! Everything else is plain wall. The door detector (in
//! [`crate::detour`]) answers with a [`Feature`].
//!
//! The two-away layout ([`CorridorLayout::two_away`], exercise 7) is the same
//! corridor driven in legs of at most one door spacing (2.5 m) between scans.
//! The alcove, 3.75 m behind the rear hypothesis, is then two macro-actions
//! away: the first leg toward it is a whole door spacing, lands both hypotheses
//! in front of doors and is worth exactly 0 bits, like every other first move;
//! only the second leg (1.25 m) puts one hypothesis at the alcove and the other
//! at plain wall.

use crate::detour::errors::DetourError;
use serde::Serialize;

/// What the door detector can report about the patch of wall beside the robot.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[cfg_attr(test, derive(ts_rs::TS), ts(export))]
#[serde(rename_all = "snake_case")]
pub enum Feature {
    Wall,
    Door,
    Alcove,
}

impl Feature {
    /// Every answer, in the fixed order outcome enumeration uses.
    pub const ALL: [Feature; 3] = [Feature::Wall, Feature::Door, Feature::Alcove];

    pub fn index(self) -> usize {
        match self {
            Feature::Wall => 0,
            Feature::Door => 1,
            Feature::Alcove => 2,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Feature::Wall => "wall",
            Feature::Door => "door",
            Feature::Alcove => "alcove",
        }
    }
}

/// The corridor's geometry in metres; [`Corridor::from_layout`] rasterises it.
/// Kept separate so that exercise 4 ("what would have to change about the
/// corridor to move the flip point") can edit a number and rebuild.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CorridorLayout {
    pub cell_m: f64,
    pub length_m: f64,
    pub door_spacing_m: f64,
    /// Centre of the first door; later doors follow every `door_spacing_m`.
    pub first_door_m: f64,
    pub door_width_m: f64,
    pub alcove_m: f64,
    pub alcove_width_m: f64,
    pub start_hypotheses_m: Vec<f64>,
    pub goal_m: f64,
    /// The longest move one decision may command (a whole number of cells);
    /// `None`: any move inside the corridor. A longer move toward the alcove or
    /// the goal is cut to this leg, and door-spacing moves longer than it are
    /// not offered.
    pub max_leg_m: Option<f64>,
}

impl Default for CorridorLayout {
    fn default() -> Self {
        Self {
            cell_m: 0.25,
            length_m: 25.0,
            door_spacing_m: 2.5,
            first_door_m: 2.5,
            door_width_m: 1.25,
            alcove_m: 3.75,
            alcove_width_m: 0.75,
            start_hypotheses_m: vec![7.5, 10.0],
            goal_m: 17.5,
            max_leg_m: None,
        }
    }
}

impl CorridorLayout {
    /// The chapter's corridor (the default).
    pub fn chapter() -> Self {
        Self::default()
    }

    /// The chapter's corridor driven in legs of one door spacing, which puts the
    /// alcove two macro-actions from the start (see the module notes).
    pub fn two_away() -> Self {
        Self {
            max_leg_m: Some(2.5),
            ..Self::default()
        }
    }
}

/// The layouts a reader can pick by name (`--layout`, the widget's `layout`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum LayoutName {
    Chapter,
    TwoAway,
}

impl LayoutName {
    pub const ALL: [LayoutName; 2] = [LayoutName::Chapter, LayoutName::TwoAway];

    pub fn name(self) -> &'static str {
        match self {
            Self::Chapter => "chapter",
            Self::TwoAway => "two_away",
        }
    }

    pub fn layout(self) -> CorridorLayout {
        match self {
            Self::Chapter => CorridorLayout::chapter(),
            Self::TwoAway => CorridorLayout::two_away(),
        }
    }

    /// The layout with this name, or an error listing the names.
    pub fn parse(name: &str) -> Result<Self, DetourError> {
        Self::ALL
            .into_iter()
            .find(|l| l.name() == name)
            .ok_or_else(|| DetourError::UnknownLayout(name.to_string()))
    }
}

/// The rasterised corridor: one [`Feature`] per cell, and the landmarks as cells.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Corridor {
    pub cell_m: f64,
    pub features: Vec<Feature>,
    pub door_spacing_cells: usize,
    pub alcove_cell: usize,
    pub goal_cell: usize,
    pub start_cells: Vec<usize>,
    /// [`CorridorLayout::max_leg_m`] in cells.
    pub max_leg_cells: Option<usize>,
}

impl Default for Corridor {
    fn default() -> Self {
        Self::from_layout(&CorridorLayout::default()).expect("the chapter's layout is valid")
    }
}

impl Corridor {
    /// Rasterises a layout. Every landmark must sit on a whole cell inside the
    /// corridor, so that moves between them are exact cell shifts.
    pub fn from_layout(layout: &CorridorLayout) -> Result<Self, String> {
        let cell_m = layout.cell_m;
        if !(cell_m.is_finite() && cell_m > 0.0) {
            return Err(format!("cell size must be positive, got {cell_m}"));
        }
        let n = whole_cells(layout.length_m, cell_m, "length")?;
        if n < 2 {
            return Err("the corridor needs at least two cells".into());
        }
        let in_range = |x: f64, what: &str| -> Result<usize, String> {
            let c = whole_cells(x, cell_m, what)?;
            if c < n {
                Ok(c)
            } else {
                Err(format!(
                    "{what} at {x} m lies outside the {} m corridor",
                    layout.length_m
                ))
            }
        };
        let spacing = whole_cells(layout.door_spacing_m, cell_m, "door spacing")?;
        if spacing == 0 {
            return Err("door spacing must be at least one cell".into());
        }
        let first_door = in_range(layout.first_door_m, "first door")?;
        let door_half = half_width_cells(layout.door_width_m, cell_m);
        let alcove_cell = in_range(layout.alcove_m, "alcove")?;
        let alcove_half = half_width_cells(layout.alcove_width_m, cell_m);
        let goal_cell = in_range(layout.goal_m, "goal")?;
        let start_cells = layout
            .start_hypotheses_m
            .iter()
            .map(|&x| in_range(x, "start hypothesis"))
            .collect::<Result<Vec<_>, _>>()?;
        if start_cells.is_empty() {
            return Err("at least one start hypothesis is needed".into());
        }
        let max_leg_cells = match layout.max_leg_m {
            None => None,
            Some(leg) => match whole_cells(leg, cell_m, "longest leg")? {
                0 => return Err("the longest leg must be at least one cell".into()),
                c => Some(c),
            },
        };

        let mut features = vec![Feature::Wall; n];
        let mut centre = first_door;
        while centre < n {
            paint(&mut features, centre, door_half, Feature::Door);
            centre += spacing;
        }
        // Painted last: where the alcove and a door would overlap, the alcove wins.
        paint(&mut features, alcove_cell, alcove_half, Feature::Alcove);
        Ok(Self {
            cell_m,
            features,
            door_spacing_cells: spacing,
            alcove_cell,
            goal_cell,
            start_cells,
            max_leg_cells,
        })
    }

    pub fn len(&self) -> usize {
        self.features.len()
    }

    pub fn is_empty(&self) -> bool {
        self.features.is_empty()
    }

    pub fn feature(&self, cell: usize) -> Feature {
        self.features[cell]
    }

    pub fn position_m(&self, cell: usize) -> f64 {
        cell as f64 * self.cell_m
    }

    pub fn cells_to_m(&self, cells: i64) -> f64 {
        cells as f64 * self.cell_m
    }

    /// Where a move of `shift` cells from `cell` ends. The end walls stop the
    /// robot, so the result is clamped into the corridor (the belief's
    /// prediction clamps the same way, which keeps the filter consistent).
    pub fn shifted(&self, cell: usize, shift: i64) -> usize {
        let last = self.len() as i64 - 1;
        (cell as i64 + shift).clamp(0, last) as usize
    }

    /// True when `cell + shift` stays inside the corridor without clamping.
    pub fn reachable(&self, cell: usize, shift: i64) -> bool {
        let target = cell as i64 + shift;
        target >= 0 && target < self.len() as i64
    }

    /// True when one decision may command `shift` (no longer than the leg).
    pub fn within_leg(&self, shift: i64) -> bool {
        self.max_leg_cells
            .is_none_or(|leg| shift.unsigned_abs() <= leg as u64)
    }

    /// `shift` cut to the longest leg, keeping its direction.
    pub fn clip_to_leg(&self, shift: i64) -> i64 {
        match self.max_leg_cells {
            Some(leg) => shift.clamp(-(leg as i64), leg as i64),
            None => shift,
        }
    }
}

fn whole_cells(x: f64, cell_m: f64, what: &str) -> Result<usize, String> {
    let cells = x / cell_m;
    let rounded = f64::round(cells);
    if !(x.is_finite() && x >= 0.0) || (cells - rounded).abs() > 1e-9 {
        return Err(format!(
            "{what} ({x} m) must be a non-negative whole number of {cell_m} m cells"
        ));
    }
    Ok(rounded as usize)
}

/// Cells on each side of a feature's centre cell, for a feature `width_m` wide.
fn half_width_cells(width_m: f64, cell_m: f64) -> usize {
    let cells = f64::round(width_m.max(cell_m) / cell_m) as usize;
    cells.saturating_sub(1) / 2
}

fn paint(features: &mut [Feature], centre: usize, half: usize, what: Feature) {
    let lo = centre.saturating_sub(half);
    let hi = (centre + half).min(features.len() - 1);
    for f in &mut features[lo..=hi] {
        *f = what;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_layout_has_the_chapter_landmarks() {
        let c = Corridor::default();
        assert_eq!(c.len(), 100);
        assert_eq!(c.door_spacing_cells, 10);
        assert_eq!(c.position_m(c.alcove_cell), 3.75);
        assert_eq!(c.position_m(c.goal_cell), 17.5);
        assert_eq!(c.start_cells, vec![30, 40]);
        assert_eq!(c.feature(30), Feature::Door);
        assert_eq!(c.feature(15), Feature::Alcove);
        assert_eq!(c.feature(35), Feature::Wall);
    }

    #[test]
    fn alcove_is_not_a_whole_spacing_from_the_start() {
        let c = Corridor::default();
        let gap = c.start_cells[0] - c.alcove_cell;
        assert_ne!(gap % c.door_spacing_cells, 0);
    }

    #[test]
    fn two_away_puts_the_alcove_beyond_one_leg_but_within_two() {
        let c = Corridor::from_layout(&CorridorLayout::two_away()).unwrap();
        let leg = c.max_leg_cells.unwrap();
        assert_eq!(leg, c.door_spacing_cells);
        let gap = c.start_cells[0] - c.alcove_cell;
        assert!(gap > leg && gap <= 2 * leg);
    }

    #[test]
    fn layouts_are_found_by_name_and_unknown_names_refused() {
        assert_eq!(LayoutName::parse("two_away"), Ok(LayoutName::TwoAway));
        let e = LayoutName::parse("maze").unwrap_err().to_string();
        assert!(e.contains("chapter") && e.contains("two_away"), "{e}");
    }

    #[test]
    fn zero_or_off_grid_leg_is_refused() {
        for leg in [0.0, 0.3, -2.5, f64::NAN] {
            let layout = CorridorLayout {
                max_leg_m: Some(leg),
                ..CorridorLayout::default()
            };
            assert!(Corridor::from_layout(&layout).is_err(), "{leg}");
        }
    }

    #[test]
    fn off_grid_landmark_is_refused() {
        let layout = CorridorLayout {
            goal_m: 17.6,
            ..CorridorLayout::default()
        };
        assert!(Corridor::from_layout(&layout).is_err());
    }
}
