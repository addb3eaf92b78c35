//! The true world the simulated robot drives in, and the map files it reads.
//!
//! Floorplans are data. The chapter's apartment ships as an ASCII drawing
//! (`assets/apartment.txt`, 80 columns × 60 rows at 0.15 m): `#` is a wall,
//! `.` free floor, `g` a window (glass: it stops the robot but returns no echo,
//! see [`World::is_glass`]) and `R` the free cell the robot starts on. Seven rooms open
//! off one corridor through 6-cell (0.9 m) doorways, and the robot starts at
//! the corridor's midpoint.
//!
//! Axis convention (the same as [`crate::explore`]): line `y` of an ASCII file,
//! or row `y` of an image counted from its top, is grid row `y`; character or
//! pixel `x` within it is grid column `x`. Nothing is flipped (unlike ROS,
//! whose map origin is the image's bottom-left corner).
//!
//! Readers never panic: malformed input comes back as a [`MapError`] that
//! names the line and column (ASCII) or the header field (PGM) at fault.

use super::{check_resolution, clearance};
use crate::explore::{parse_pgm, trinary, MapError, OccGrid, Trinary, RESOLUTION};

/// The chapter's apartment floorplan.
pub const APARTMENT: &str = include_str!("../../../assets/apartment.txt");

/// The windows of [`World::apartment_with_windows`]: two panes of 1.2 m in
/// outside walls, `(x, y, length)` along the wall's row.
pub const APARTMENT_WINDOWS: [(usize, usize, usize); 2] = [(6, 0, 8), (34, 59, 8)];

/// Largest side a map may have, so that a corrupt header cannot ask for
/// gigabytes.
pub const MAX_SIDE: usize = 4096;

/// Ground truth: which cells are walls, and where the robot starts.
#[derive(Clone, Debug, PartialEq)]
pub struct World {
    width: usize,
    height: usize,
    resolution: f64,
    wall: Vec<bool>,
    /// Walls that are glass: every one is also in `wall`.
    glass: Vec<bool>,
    /// Per cell, its Chebyshev distance to the nearest wall or to the outside
    /// (0 on a wall, at most 255): the cells nearer than that are all floor.
    clearance: Vec<u8>,
    start: (usize, usize),
}

impl World {
    /// The chapter's apartment (80 × 60 cells at 0.15 m).
    pub fn apartment() -> Self {
        Self::from_ascii(APARTMENT, RESOLUTION).expect("the shipped apartment parses")
    }

    /// The apartment with two windows in its outside walls
    /// ([`APARTMENT_WINDOWS`]): the chapter's first way completeness fails.
    pub fn apartment_with_windows() -> Self {
        let mut w = Self::apartment();
        for (x0, y, len) in APARTMENT_WINDOWS {
            for x in x0..x0 + len {
                w.glass[y * w.width + x] = true;
            }
        }
        w
    }

    /// Builds a world directly (used by tests and generators). Errors if the
    /// sizes disagree or the start is outside the map or inside a wall.
    pub fn from_cells(
        width: usize,
        height: usize,
        resolution: f64,
        wall: Vec<bool>,
        start: (usize, usize),
    ) -> Result<Self, MapError> {
        check_resolution(resolution)?;
        if width == 0 || height == 0 || width > MAX_SIDE || height > MAX_SIDE {
            return Err(MapError::new(format!(
                "map size {width} × {height} is outside 1..={MAX_SIDE}"
            )));
        }
        if wall.len() != width * height {
            return Err(MapError::new(format!(
                "{} cells given for a {width} × {height} map",
                wall.len()
            )));
        }
        let mut w = Self {
            width,
            height,
            resolution,
            glass: vec![false; wall.len()],
            clearance: clearance(width, height, &wall),
            wall,
            start: (0, 0),
        };
        w.set_start(start.0, start.1)?;
        Ok(w)
    }

    /// Parses an ASCII floorplan: `#` wall, `.` free, `g` glass (a wall that
    /// returns no echo), exactly one `R` (free, the start). Every line must have the same length; a trailing `\r` and
    /// trailing blank lines are ignored.
    pub fn from_ascii(text: &str, resolution: f64) -> Result<Self, MapError> {
        check_resolution(resolution)?;
        let mut lines: Vec<&str> = text.lines().map(|l| l.trim_end_matches('\r')).collect();
        while lines.last().is_some_and(|l| l.trim().is_empty()) {
            lines.pop();
        }
        if lines.is_empty() {
            return Err(MapError::new("the floorplan is empty"));
        }
        let width = lines[0].chars().count();
        if width == 0 {
            return Err(MapError::at(1, None, "the first line is empty"));
        }
        if width > MAX_SIDE || lines.len() > MAX_SIDE {
            return Err(MapError::new(format!(
                "floorplan {width} × {} exceeds {MAX_SIDE} cells a side",
                lines.len()
            )));
        }
        let mut wall = Vec::with_capacity(width * lines.len());
        let mut glass = Vec::new();
        let mut start = None;
        for (y, line) in lines.iter().enumerate() {
            let n = line.chars().count();
            if n != width {
                return Err(MapError::at(
                    y + 1,
                    None,
                    format!("has {n} characters where line 1 has {width}"),
                ));
            }
            for (x, c) in line.chars().enumerate() {
                match c {
                    '#' => wall.push(true),
                    'g' => {
                        glass.push(y * width + x);
                        wall.push(true);
                    }
                    '.' => wall.push(false),
                    'R' => {
                        if let Some((sx, sy)) = start {
                            return Err(MapError::at(
                                y + 1,
                                Some(x + 1),
                                format!(
                                    "a second start marker 'R' (the first is at line {}, column {})",
                                    sy + 1,
                                    sx + 1
                                ),
                            ));
                        }
                        start = Some((x, y));
                        wall.push(false);
                    }
                    other => {
                        return Err(MapError::at(
                            y + 1,
                            Some(x + 1),
                            format!("unexpected character {other:?} (use '#', '.', 'g' or 'R')"),
                        ))
                    }
                }
            }
        }
        let Some(start) = start else {
            return Err(MapError::new("no start marker 'R' in the floorplan"));
        };
        let mut w = Self::from_cells(width, lines.len(), resolution, wall, start)?;
        for i in glass {
            w.glass[i] = true;
        }
        Ok(w)
    }

    /// Reads a trinary PGM as ground truth: occupied pixels are walls and so
    /// are unknown ones (the robot cannot drive or see through them).
    pub fn from_pgm(
        bytes: &[u8],
        resolution: f64,
        start: (usize, usize),
    ) -> Result<Self, MapError> {
        let img = parse_pgm(bytes)?;
        let wall = img
            .pixels
            .iter()
            .map(|&v| trinary(v) != Trinary::Free)
            .collect();
        Self::from_cells(img.width, img.height, resolution, wall, start)
    }

    /// Moves the start; refuses cells outside the map or inside a wall.
    pub fn set_start(&mut self, x: usize, y: usize) -> Result<(), MapError> {
        if x >= self.width || y >= self.height {
            return Err(MapError::new(format!(
                "start ({x}, {y}) is outside the {} × {} map",
                self.width, self.height
            )));
        }
        if self.wall[y * self.width + x] {
            return Err(MapError::at(
                y + 1,
                Some(x + 1),
                format!("the start ({x}, {y}) is inside a wall"),
            ));
        }
        self.start = (x, y);
        Ok(())
    }

    pub fn width(&self) -> usize {
        self.width
    }
    pub fn height(&self) -> usize {
        self.height
    }
    pub fn resolution(&self) -> f64 {
        self.resolution
    }
    pub fn start(&self) -> (usize, usize) {
        self.start
    }
    /// Row-major wall flags.
    pub fn walls(&self) -> &[bool] {
        &self.wall
    }

    /// True for walls and for everything outside the map.
    pub fn is_wall(&self, x: i64, y: i64) -> bool {
        self.index(x, y).is_none_or(|i| self.wall[i])
    }

    /// The flat index of cell `(x, y)`, `None` off the map.
    fn index(&self, x: i64, y: i64) -> Option<usize> {
        let inside = x >= 0 && y >= 0 && (x as usize) < self.width && (y as usize) < self.height;
        inside.then(|| y as usize * self.width + x as usize)
    }

    /// The Chebyshev distance from cell `(x, y)` to the nearest wall, counting
    /// everything outside the map as wall: 0 on a wall or off the map, and at
    /// most 255. Every cell fewer than that many cells away on each axis is
    /// floor, so a beam that moves at most one cell per axis a step may skip
    /// that many steps less one.
    pub fn clearance(&self, x: i64, y: i64) -> u8 {
        self.index(x, y).map_or(0, |i| self.clearance[i])
    }

    /// True for glass: the robot cannot pass it, and a beam that meets it
    /// returns no echo at all. The scanner reports nothing for that beam (a
    /// real driver reports an invalid range, which mappers drop), so nothing
    /// is learnt along it: the pane stays unknown, a frontier no scan resolves.
    pub fn is_glass(&self, x: i64, y: i64) -> bool {
        self.index(x, y).is_some_and(|i| self.glass[i])
    }

    /// Row-major glass flags (each also a wall).
    pub fn glass(&self) -> &[bool] {
        &self.glass
    }

    /// A virgin belief of the same shape.
    pub fn blank_grid(&self) -> OccGrid {
        OccGrid::new(self.width, self.height, self.resolution)
    }

    /// Cells 4-connected to the start through free floor (the set the
    /// completeness argument promises to classify).
    pub fn reachable_from_start(&self) -> Vec<bool> {
        let n = self.width * self.height;
        let mut seen = vec![false; n];
        let s = self.start.1 * self.width + self.start.0;
        let mut queue = std::collections::VecDeque::from([s]);
        seen[s] = true;
        while let Some(i) = queue.pop_front() {
            let (x, y) = ((i % self.width) as i64, (i / self.width) as i64);
            for (dx, dy) in [(1, 0), (-1, 0), (0, 1), (0, -1)] {
                let (nx, ny) = (x + dx, y + dy);
                if !self.is_wall(nx, ny) {
                    let j = ny as usize * self.width + nx as usize;
                    if !seen[j] {
                        seen[j] = true;
                        queue.push_back(j);
                    }
                }
            }
        }
        seen
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::explore::belief_from_pgm;

    #[test]
    fn clearance_is_the_chebyshev_distance_to_the_nearest_wall_or_the_outside() {
        let mut rng = crate::rng::SeededRng::new(24);
        let mut worlds = vec![World::apartment()];
        for _ in 0..200 {
            let (w, h) = (1 + rng.below(40) as usize, 1 + rng.below(40) as usize);
            // From no walls at all (distances set by the border alone) to dense.
            let density = rng.uniform() * 0.5;
            let mut wall: Vec<bool> = (0..w * h).map(|_| rng.uniform() < density).collect();
            wall[0] = false;
            worlds.push(World::from_cells(w, h, 0.15, wall, (0, 0)).unwrap());
        }
        // A room wider than 2 × 255 cells, whose middle is as far as a u8 holds.
        worlds.push(World::from_cells(600, 3, 0.15, vec![false; 1800], (0, 0)).unwrap());
        worlds.push(World::from_cells(520, 520, 0.15, vec![false; 520 * 520], (0, 0)).unwrap());
        for world in &worlds {
            let (w, h) = (world.width() as i64, world.height() as i64);
            let walls: Vec<(i64, i64)> = (0..h)
                .flat_map(|y| (0..w).map(move |x| (x, y)))
                .filter(|&(x, y)| world.is_wall(x, y))
                .collect();
            // Too big to check every cell against every wall: a sample.
            let step = if w * h > 10_000 { 37 } else { 1 };
            for i in (0..w * h).step_by(step) {
                let (x, y) = (i % w, i / w);
                let outside = (x + 1).min(y + 1).min(w - x).min(h - y);
                let nearest = walls
                    .iter()
                    .map(|&(wx, wy)| (wx - x).abs().max((wy - y).abs()))
                    .fold(outside, i64::min);
                assert_eq!(
                    i64::from(world.clearance(x, y)),
                    nearest.min(255),
                    "({x}, {y}) of {w} × {h}"
                );
            }
            for (x, y) in [(-1, 0), (0, -1), (w, 0), (0, h), (i64::MIN, i64::MAX)] {
                assert_eq!(world.clearance(x, y), 0);
            }
        }
    }

    #[test]
    fn apartment_is_80_by_60_and_starts_in_the_corridor() {
        let w = World::apartment();
        assert_eq!((w.width(), w.height()), (80, 60));
        assert_eq!(w.start(), (39, 29));
        assert!(!w.is_wall(39, 29));
        // The corridor runs along rows 26–33, walled at rows 25 and 34.
        assert!(!w.is_wall(39, 26) && !w.is_wall(39, 33));
        assert!(w.is_wall(44, 25) && w.is_wall(44, 34));
    }

    #[test]
    fn apartment_doorways_are_six_cells_wide() {
        let w = World::apartment();
        let row = 25i64;
        let mut runs = Vec::new();
        let mut run = 0;
        for x in 0..80 {
            if w.is_wall(x, row) {
                if run > 0 {
                    runs.push(run);
                }
                run = 0;
            } else {
                run += 1;
            }
        }
        assert_eq!(runs, vec![6, 6, 6, 6]);
    }

    #[test]
    fn ascii_errors_name_line_and_column() {
        let e = World::from_ascii("", RESOLUTION).unwrap_err();
        assert!(e.to_string().contains("empty"), "{e}");
        let e = World::from_ascii("###\n#R#\n##", RESOLUTION).unwrap_err();
        assert_eq!(e.line, Some(3), "{e}");
        let e = World::from_ascii("###\n#Rx\n###", RESOLUTION).unwrap_err();
        assert_eq!((e.line, e.column), (Some(2), Some(3)), "{e}");
        assert!(e.to_string().starts_with("line 2, column 3"), "{e}");
        let e = World::from_ascii("###\n#.#\n###", RESOLUTION).unwrap_err();
        assert!(e.to_string().contains("no start"), "{e}");
        let e = World::from_ascii("####\n#RR#\n####", RESOLUTION).unwrap_err();
        assert!(e.to_string().contains("second start"), "{e}");
        let e = World::from_ascii("#R#", -1.0).unwrap_err();
        assert!(e.to_string().contains("resolution"), "{e}");
    }

    #[test]
    fn start_inside_a_wall_is_refused() {
        let mut w = World::from_ascii("####\n#R.#\n####", RESOLUTION).unwrap();
        let e = w.set_start(0, 0).unwrap_err();
        assert!(e.to_string().contains("inside a wall"), "{e}");
        assert!(w.set_start(9, 9).is_err());
        assert!(w.set_start(2, 1).is_ok());
        let e = World::from_pgm(b"P2 2 1 255 0 254", 0.05, (0, 0)).unwrap_err();
        assert!(e.to_string().contains("inside a wall"), "{e}");
    }

    #[test]
    fn pgm_plain_and_binary_agree() {
        let p2 = b"P2\n# a comment\n3 2\n255\n0 254 205\n254 254 0\n";
        let mut p5 = b"P5 3 2 255\n".to_vec();
        p5.extend_from_slice(&[0, 254, 205, 254, 254, 0]);
        let a = parse_pgm(p2).unwrap();
        let b = parse_pgm(&p5).unwrap();
        assert_eq!(a, b);
        assert_eq!(trinary(0), Trinary::Occupied);
        assert_eq!(trinary(254), Trinary::Free);
        assert_eq!(trinary(205), Trinary::Unknown);
        let g = belief_from_pgm(p2, 0.05).unwrap();
        assert!(g.log_odds()[0] > 0.0 && g.log_odds()[1] < 0.0 && g.log_odds()[2] == 0.0);
    }

    #[test]
    fn malformed_pgms_are_errors_not_panics() {
        for bad in [
            &b""[..],
            b"P6 1 1 255 x",
            b"P2",
            b"P2 3",
            b"P2 3 x 255",
            b"P2 0 0 255",
            b"P2 2 2 255 0 1 2",
            b"P2 1 1 255 300",
            b"P2 1 1 0 0",
            b"P5 4 4 255\n\x00\x01",
            b"P2 99999 99999 255",
        ] {
            assert!(
                parse_pgm(bad).is_err(),
                "{:?}",
                String::from_utf8_lossy(bad)
            );
        }
    }
}
