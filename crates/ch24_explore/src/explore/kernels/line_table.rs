//! Bresenham's lines kept by offset, so that a scan's beams read their cells
//! instead of walking them: every line is the one [`bresenham`] walks.

use crate::explore::map::{bresenham, OccGrid};

/// Bresenham's lines from the origin to every offset within [`LineTable::REACH`]
/// cells on each axis, each walked on first use and kept. The line from `a` to
/// `b` is the line from the origin to `b − a`, moved by `a` (the algorithm sees
/// only the differences), so a table of offsets replaces the walk's
/// data-dependent branches with a read. Longer lines are not kept.
#[derive(Debug, Default)]
pub(crate) struct LineTable {
    /// Per offset, `(start, len)` in `cells`; `len == 0`: not walked yet.
    spans: Vec<(u32, u32)>,
    cells: Vec<(i16, i16)>,
}

impl Clone for LineTable {
    /// A copy keeps the original's spare room for lines: a copy cut to its
    /// length (what a derived clone gives) copies every line again at the
    /// first one it adds, and the copies a replay or a timing takes of an
    /// explorer go on adding lines.
    fn clone(&self) -> Self {
        let mut cells = Vec::with_capacity(self.cells.capacity());
        cells.extend_from_slice(&self.cells);
        Self {
            spans: self.spans.clone(),
            cells,
        }
    }
}

impl LineTable {
    /// The largest offset per axis kept: beyond the default sensor's 30 cells.
    pub(crate) const REACH: i64 = 40;
    const SIDE: i64 = 2 * Self::REACH + 1;

    /// The cells of `bresenham((0, 0), d)` as offsets, both ends included;
    /// `None` if `d` is beyond the reach.
    #[inline(always)]
    pub(crate) fn line(&mut self, d: (i64, i64)) -> Option<&[(i16, i16)]> {
        let r = Self::REACH;
        if d.0.abs() > r || d.1.abs() > r {
            return None;
        }
        if self.spans.is_empty() {
            self.spans = vec![(0, 0); (Self::SIDE * Self::SIDE) as usize];
        }
        let k = ((d.1 + r) * Self::SIDE + d.0 + r) as usize;
        if self.spans[k].1 == 0 {
            let start = self.cells.len();
            // Within the reach every offset fits an i16.
            self.cells
                .extend(bresenham((0, 0), d).map(|(x, y)| (x as i16, y as i16)));
            self.spans[k] = (start as u32, (self.cells.len() - start) as u32);
        }
        let (start, len) = self.spans[k];
        Some(&self.cells[start as usize..(start + len) as usize])
    }

    /// Visits the cells of Bresenham's line from `from` to `to`, from its
    /// `skip`-th on, with their grid indices, until the first cell off the grid
    /// or until `visit` returns `false`. A line in reach is read from the table;
    /// one whose ends are both on the grid lies on it throughout (the line stays
    /// in its ends' bounding box), so its cells go unchecked.
    #[inline(always)]
    pub(crate) fn walk(
        &mut self,
        grid: &OccGrid,
        from: (i64, i64),
        to: (i64, i64),
        skip: usize,
        mut visit: impl FnMut((i64, i64), usize) -> bool,
    ) {
        // Cells of the grid in line order, up to the first one off it.
        let on_grid = |c: (i64, i64)| grid.index_checked(c.0, c.1).map(|i| (c, i));
        let Some(line) = self.line((to.0 - from.0, to.1 - from.1)) else {
            for (c, i) in bresenham(from, to).skip(skip).map_while(on_grid) {
                if !visit(c, i) {
                    return;
                }
            }
            return;
        };
        let cells = line
            .get(skip..)
            .unwrap_or_default()
            .iter()
            .map(|&(dx, dy)| (from.0 + i64::from(dx), from.1 + i64::from(dy)));
        if on_grid(from).is_some() && on_grid(to).is_some() {
            let w = grid.width() as i64;
            for c in cells {
                if !visit(c, (c.1 * w + c.0) as usize) {
                    return;
                }
            }
        } else {
            for (c, i) in cells.map_while(on_grid) {
                if !visit(c, i) {
                    return;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_line_table_holds_bresenhams_lines_to_every_offset_in_reach() {
        let mut table = LineTable::default();
        let r = LineTable::REACH;
        for dy in -r..=r {
            for dx in -r..=r {
                let walked: Vec<_> = bresenham((3, -7), (3 + dx, -7 + dy)).collect();
                let kept: Vec<_> = table
                    .line((dx, dy))
                    .expect("within reach")
                    .iter()
                    .map(|&(x, y)| (3 + x as i64, -7 + y as i64))
                    .collect();
                assert_eq!(kept, walked, "offset ({dx}, {dy})");
            }
        }
        // Asked again, the same lines (now read, not walked).
        assert_eq!(table.line((r, -1)).map(<[_]>::len), Some(r as usize + 1));
        assert!(table.line((r + 1, 0)).is_none());
        assert!(table.line((0, -r - 1)).is_none());
    }
}
