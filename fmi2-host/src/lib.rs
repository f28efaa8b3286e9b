//! An FMI 2.0 Co-Simulation host in process, for the tests, benches, fuzz targets and the
//! packager of an FMU built on `fmi2_export`. It knows nothing about any one model.
//!
//! - [`Api`]: the 34 fmi2 functions as typed pointers, from a shared library
//!   ([`Library::open`], [`Api::load`]) or from Rust functions of the same names
//!   ([`in_process!`], e.g. over the module `fmi2_export::export_fmi2!` fills);
//! - [`Log`]: the sink of the one logger callback, passed as componentEnvironment; it counts
//!   messages by status without allocating, keeps what its [`Keep`] says, and records every
//!   breach of the logger contract instead of panicking in the callback;
//! - [`Instance`]: an instance with its `Api` and `Log`, whole-array Get/Set into
//!   caller-owned arrays (no allocation) and allocating conveniences, FMU state helpers,
//!   status queries; dropped by fmi2FreeInstance;
//! - [`Rng`]: the seeded xorshift64* of the test inputs and benchmark problem sets;
//! - [`calls`]: a host that makes arbitrary call sequences (fuzz targets, property tests)
//!   and checks the FMI invariants after every call, for any [`fmi2_export::Model`], with
//!   [`slots`], its instance bookkeeping, which fmi3-host's call-sequence host shares;
//! - [`conformance`]: the FMI 2.0 conformance suite, generic over the model, with
//!   [`conformance_tests!`] making one `#[test]` per check in a model's test binary;
//! - [`vr`], [`vrs`], [`find_vr`]: value references by name, from a model's variable table.

pub mod api;
pub mod calls;
pub mod conformance;
pub mod instance;
pub mod log;
pub mod rng;
pub mod slots;

pub use api::{Api, Library};
pub use instance::Instance;
pub use log::{Keep, Log, Message};
pub use rng::Rng;

use fmi2_export::Variable;

/// The value reference of the variable `name` of `table`.
pub fn find_vr<K>(table: &[Variable<K>], name: &str) -> Option<u32> {
    table.iter().find(|v| v.name == name).map(|v| v.vr)
}

/// The value reference of the variable `name`; panics if `table` has none.
pub fn vr<K>(table: &[Variable<K>], name: &str) -> u32 {
    find_vr(table, name).unwrap_or_else(|| panic!("no variable {name}"))
}

/// The value references of `names`, in order; panics at a name `table` does not have.
pub fn vrs<K, const N: usize>(table: &[Variable<K>], names: [&str; N]) -> [u32; N] {
    names.map(|n| vr(table, n))
}
