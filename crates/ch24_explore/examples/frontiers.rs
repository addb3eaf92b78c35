//! Frontier regions of an occupancy image.
//!
//! ```text
//! cargo run --release -p ch24_explore --example frontiers -- --map FILE.pgm --json [--resolution 0.05] [--min-size 1]
//! ```
//!
//! The image is read as the robot's current belief in ROS map_server's trinary
//! convention (0 occupied, 254 free, 205 unknown; P2 or P5). A frontier cell is
//! a free pixel with an unknown 4-neighbour; regions are 8-connected.
//!
//! Axis convention of the output: every `[x, y]` is a grid index with `x` the
//! pixel column (0 at the left) and `y` the pixel row counted from the *top* of
//! the image (row 0 is the first row in the file). Nothing is flipped, unlike
//! ROS's world frame, which puts the origin at the bottom-left. `centroid` is
//! the mean `[x, y]` of the region's cells in the same units; `representative`
//! is the member cell nearest that centroid.

use ch24_explore::explore::belief_from_pgm;
use ch24_explore::explore::detect_frontiers;
use ch24_explore::explore::ClassThresholds;

fn main() {
    if let Err(e) = run() {
        eprintln!("frontiers: {e}");
        std::process::exit(2);
    }
}

fn run() -> Result<(), String> {
    let mut map = None;
    let mut json = false;
    let mut resolution = 0.05;
    let mut min_size = 1usize;
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        match flag.as_str() {
            "--map" => map = Some(it.next().ok_or("--map needs a file")?),
            "--json" => json = true,
            "--resolution" => {
                let v = it.next().ok_or("--resolution needs metres")?;
                resolution = v
                    .parse()
                    .map_err(|_| format!("--resolution {v:?} is not a number"))?;
            }
            "--min-size" => {
                let v = it.next().ok_or("--min-size needs a count")?;
                min_size = v
                    .parse()
                    .map_err(|_| format!("--min-size {v:?} is not a whole number"))?;
            }
            other => {
                return Err(format!(
                "unknown flag {other:?} (use --map FILE.pgm, --json, --resolution M, --min-size N)"
            ))
            }
        }
    }
    let path = map.ok_or("--map FILE.pgm is required")?;
    let bytes = std::fs::read(&path).map_err(|e| format!("{path}: {e}"))?;
    let grid = belief_from_pgm(&bytes, resolution).map_err(|e| format!("{path}: {e}"))?;
    let frontiers = detect_frontiers(&grid, &ClassThresholds::default(), min_size);
    if json {
        let out = serde_json::json!({
            "map": path,
            "width": grid.width(),
            "height": grid.height(),
            "resolution": resolution,
            "axes": "[x, y] = [column, row from the top of the image]",
            "frontiers": frontiers,
        });
        println!("{out}");
    } else {
        println!(
            "{path}: {} × {} cells, {} frontier regions",
            grid.width(),
            grid.height(),
            frontiers.len()
        );
        for (k, f) in frontiers.iter().enumerate() {
            println!(
                "  #{k}: {} cells, centroid ({:.2}, {:.2}), representative {:?}",
                f.size, f.centroid[0], f.centroid[1], f.representative
            );
        }
    }
    Ok(())
}
