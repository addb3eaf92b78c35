//! The fidelity table's rows for the Disambiguation Detour widget (`examples/fidelity.rs`):
//! every one holds, and docs/fidelity.md prints each as the core computes it.

use crate::common::{check_fidelity, NO_GROUPS};
use ch24_explore::fidelity::Groups;

#[test]
fn every_figure_holds_and_the_fidelity_document_prints_it() {
    let groups = Groups {
        detour: true,
        ..NO_GROUPS
    };
    check_fidelity(groups, &[], include_str!("../../../../docs/fidelity.md"));
}
