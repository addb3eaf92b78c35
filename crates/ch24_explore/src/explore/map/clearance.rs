//! Each cell's distance to the nearest wall (or the map's edge), in cells.

/// [`World::clearance`] for every cell: the two passes of a chamfer transform
/// with unit steps to all eight neighbours, which is exact for the Chebyshev
/// distance, on a copy padded with one ring of wall (the outside), so that
/// every cell of the map has all eight neighbours.
pub(super) fn clearance(width: usize, height: usize, wall: &[bool]) -> Vec<u8> {
    let pw = width + 2;
    let mut d = vec![0u8; pw * (height + 2)];
    for (row, walls) in d[pw..].chunks_exact_mut(pw).zip(wall.chunks_exact(width)) {
        for (c, &w) in row[1..=width].iter_mut().zip(walls) {
            *c = if w { 0 } else { u8::MAX };
        }
    }
    // The neighbours a pass has already visited: in the forward pass these
    // offsets back (left, up-right, up, up-left), in the backward pass the
    // same offsets on (right, down-left, down, down-right).
    let before = [1, pw - 1, pw, pw + 1];
    for i in (1..=height).flat_map(|y| (1..=width).map(move |x| y * pw + x)) {
        for o in before {
            d[i] = d[i].min(d[i - o].saturating_add(1));
        }
    }
    for i in (1..=height)
        .rev()
        .flat_map(|y| (1..=width).rev().map(move |x| y * pw + x))
    {
        for o in before {
            d[i] = d[i].min(d[i + o].saturating_add(1));
        }
    }
    d[pw..]
        .chunks_exact(pw)
        .take(height)
        .flat_map(|row| &row[1..=width])
        .copied()
        .collect()
}
