//! The fuzz targets' shared code: [`host`], an in-process FMI host that makes arbitrary
//! fmi2 calls and checks their invariants, and [`scenario`], the TOML scenario check. Both
//! files are also compiled into the root crate's property tests (tests/proptest_ffi.rs,
//! tests/proptest_scenario.rs), so the fuzzer and proptest check the same things.

#[path = "host.rs"]
pub mod host;
#[path = "scenario.rs"]
pub mod scenario;
