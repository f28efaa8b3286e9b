//! The fuzz targets' shared code: [`host`], the in-process FMI host of `fmi2_host::calls` on
//! CableCut's exports, which makes arbitrary fmi2 calls and checks their invariants,
//! [`host3`], its FMI 3.0 counterpart (`fmi3_host::calls` on cablecut-fmi3's exports), and
//! [`scenario`], the TOML scenario check. The root crate's property tests run the same
//! checks (tests/proptest_ffi.rs through `fmi2_host::calls`, tests/proptest_scenario.rs by
//! compiling src/scenario.rs), so the fuzzer and proptest check the same things.

pub mod host;
pub mod host3;
pub mod scenario;
