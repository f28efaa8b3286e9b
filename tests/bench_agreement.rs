//! The agreement check of `benches/tensions.rs`, run by `cargo test`: on the bench's exact
//! problem sets (4 wires: the paper's path + random; 6 and 8 wires: a ring of anchors), our
//! tension solve, Clarabel (new solver per problem and one reused solver) and the dynamic-
//! matrix transcription of eqs. (27)–(29) agree within the stated tolerances.

#[path = "../benches/common/tension_problems.rs"]
mod tension_problems;

use tension_problems::*;

#[test]
fn four_wires_paper_path_and_random() {
    let st = check_agreement(&paper_problems()).unwrap_or_else(|e| panic!("{e}"));
    eprintln!("n = 4: {st}");
    assert_eq!(st.problems, PROBLEMS);
    assert!(st.any_active > PROBLEMS / 2, "too few problems with an active bound: {st}");
}

#[test]
fn six_wires_ring() {
    let st = check_agreement(&ring_problems::<6>(6)).unwrap_or_else(|e| panic!("{e}"));
    eprintln!("n = 6: {st}");
    assert!(st.any_active > PROBLEMS / 2, "too few problems with an active bound: {st}");
}

#[test]
fn eight_wires_ring() {
    let st = check_agreement(&ring_problems::<8>(8)).unwrap_or_else(|e| panic!("{e}"));
    eprintln!("n = 8: {st}");
    assert!(st.any_active > PROBLEMS / 2, "too few problems with an active bound: {st}");
}
