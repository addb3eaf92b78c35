//! The tuned inner loops the widgets run: passes over class bytes eight cells
//! to a word, direct-mapped memos, a table of Bresenham's lines, the
//! navigation field's padded grid and bucket edges.
//!
//! Nothing here changes a bit of any result: each kernel computes what a plain
//! loop would, and a test ties the two.
//!
//! | kernel | what it stands for | the test that ties them |
//! | --- | --- | --- |
//! | `words_of`, `bytewise` | a byte-wise loop over cells | the frontier marks and nav states against the reference (see [`crate::reference`]) |
//! | `memo_slot`, `slot_of` | a direct-mapped cache whose hit returns what the call would | `map::grid` tests: `the_inverse_models_values_each_have_their_own_memo_slot` |
//! | `Turns` | `libm::cos`, `libm::sin` of a beam's angle | `sensing::range_sensor` tests: `remembered_directions_are_libms` |
//! | `LineTable` | [`bresenham`](crate::explore::bresenham) from one cell to another | `the_line_table_holds_bresenhams_lines_to_every_offset_in_reach` |
//! | `floor_i64` | `f64::floor(x) as i64` | `floor_i64_is_the_floor_cast_for_every_value` |
//! | `nav_grid::{states, inflated, squeezes}` | each cell's class, its nearness to a wall, its allowed moves | `the_inflated_band_is_every_cell_within_reach_of_an_occupied_one`, and the navigation field against Dijkstra (see [`crate::reference`]) |
//! | `nav_grid::lowest_in_bucket` | the bucket queue's edge, `c / res` | `a_buckets_lowest_cost_is_the_first_the_division_puts_in_it` |

mod floor;
mod line_table;
mod memo;
pub(crate) mod nav_grid;
mod turns;
mod words;

pub(crate) use self::floor::floor_i64;
pub(crate) use self::line_table::LineTable;
pub(crate) use self::memo::{memo_slot, slot_of, MEMO_EMPTY, MEMO_SIZE};
pub(crate) use self::turns::Turns;
pub(crate) use self::words::{bytewise, words_of, LOW_BITS};
