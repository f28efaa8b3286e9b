//! The call_sequence_fmi3 check of [`fmi3_host::calls`] on CableCut's FMI 3.0 exports (crate
//! `cablecut-fmi3`): the host that makes arbitrary fmi3 calls and checks the FMI invariants
//! after each, with the argument types of `fmi3_host::calls` (`arbitrary::Arbitrary` with
//! fmi3-host's `arbitrary` feature).

use cablecut::fmi2::CableCut;
use fmi3_host::Api;
use fmi3_host::calls;
pub use fmi3_host::calls::*;

static API: Api = fmi3_host::in_process!(cablecut_fmi3::ffi);

/// The FMI 3.0 call-sequence host on CableCut's exports.
pub type Host = calls::Host<'static, CableCut>;

/// Runs one FMI 3.0 call sequence on a fresh host; returns the host (its counts).
pub fn call_sequence(seq: &Sequence, strict: Strict) -> Host {
    calls::call_sequence(&API, cablecut_fmi3::TOKEN, seq, strict)
}
