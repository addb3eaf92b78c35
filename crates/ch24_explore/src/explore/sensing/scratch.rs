//! The buffers one scan's simulation and painting reuse from scan to scan.

use crate::explore::kernels::{LineTable, Turns};

/// Scratch space for [`simulate_scan`](crate::explore::simulate_scan) and [`integrate_scan`](crate::explore::integrate_scan): a per-cell
/// stamp so that each cell is updated at most once per scan, without a hash
/// set, the scan's painted cells, and the beams' lines and directions, kept
/// from scan to scan.
#[derive(Clone, Debug, Default)]
pub struct ScanScratch {
    pub(super) marks: Marks,
    /// Each hit beam's walk in pass 1, before its end cell (flat).
    pub(super) walked: Vec<u32>,
    /// Per beam: whether pass 1 found its end, and its span of `walked`.
    pub(super) ends: Vec<(bool, usize, usize)>,
    /// Per column and per row of the grid, the squared offset of its cell
    /// centres from the scan's pose along that axis.
    pub(super) dx2: Vec<f64>,
    pub(super) dy2: Vec<f64>,
    pub(super) lines: LineTable,
    pub(super) turns: Turns,
}

/// The cells one scan paints, each once.
#[derive(Clone, Debug, Default)]
pub(super) struct Marks {
    pub(super) stamp: Vec<u32>,
    pub(super) current: u32,
    /// The cells the last rasterized scan paints, in order: (index, hit).
    pub(super) painted: Vec<(u32, bool)>,
}

impl Marks {
    pub(super) fn begin(&mut self, n: usize) {
        if self.stamp.len() != n {
            self.stamp = vec![0; n];
            self.current = 0;
        }
        self.current = self.current.wrapping_add(1);
        if self.current == 0 {
            self.stamp.iter_mut().for_each(|s| *s = 0);
            self.current = 1;
        }
        self.painted.clear();
    }
    /// Paints cell `i` unless this scan has painted it already.
    pub(super) fn paint(&mut self, i: usize, hit: bool) {
        if self.stamp[i] != self.current {
            self.stamp[i] = self.current;
            self.painted.push((i as u32, hit));
        }
    }
}
