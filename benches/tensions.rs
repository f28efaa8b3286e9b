//! Tension solve, three ways on the same problems (issue 4, benchmarks 1 and 2).
//!
//! For n = 4 (the paper's path + random feasible), 6 and 8 wires (a ring, r = 3, 5): ours,
//! Clarabel (a new solver per problem, and one reused solver with `update_A`/`update_b`) and
//! the dynamic-matrix transcription of eqs. (27)–(29); see `common/tension_problems.rs`.
//! Before any timing, every problem is solved by all of them and the bench panics if they
//! disagree beyond the stated tolerances. Each iteration is ONE solve, cycling through the
//! 256 problems of the set, so criterion's time per iteration is the time per solve.
//!
//! `cargo bench --bench tensions -- --measurement-time 3 --warm-up-time 1`

#[path = "common/tension_problems.rs"]
mod tension_problems;

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use tension_problems::*;

fn set<const N: usize>(c: &mut Criterion, problems: &[Problem<N>]) {
    let stats = check_agreement(problems).unwrap_or_else(|e| panic!("the solvers disagree, no timing: {e}"));
    eprintln!("agreement n = {N}: {stats}");
    let mut g = c.benchmark_group(format!("tensions/n{N}"));
    g.bench_function("ours", |b| {
        let mut k = 0usize;
        b.iter(|| {
            let t = ours(black_box(&problems[k]));
            k = (k + 1) % problems.len();
            t
        })
    });
    g.bench_function("transcription_dmatrix", |b| {
        let mut k = 0usize;
        b.iter(|| {
            let t = transcription(black_box(&problems[k]));
            k = (k + 1) % problems.len();
            t
        })
    });
    g.bench_function("clarabel_reused", |b| {
        let mut solver = ClarabelReuse::new(&problems[0]);
        let mut k = 0usize;
        b.iter(|| {
            let t = solver.solve(black_box(&problems[k]));
            k = (k + 1) % problems.len();
            t
        })
    });
    g.bench_function("clarabel_new", |b| {
        let mut k = 0usize;
        b.iter(|| {
            let t = clarabel_new(black_box(&problems[k]));
            k = (k + 1) % problems.len();
            t
        })
    });
    g.finish();
}

fn tensions(c: &mut Criterion) {
    set(c, &paper_problems());
    set(c, &ring_problems::<6>(6));
    set(c, &ring_problems::<8>(8));
}

criterion_group!(benches, tensions);
criterion_main!(benches);
