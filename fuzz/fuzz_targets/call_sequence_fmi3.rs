//! Random sequences of fmi3 calls with random arguments on up to two instances of CableCut's
//! FMI 3.0 exports; every status, Boolean, String, DoStep out-argument and log message is
//! checked as it comes (fmi3_host::calls, through src/host3.rs). Set CABLECUT_FUZZ_FINITE=1
//! to also require finite outputs after every successful step.

#![no_main]

use std::sync::OnceLock;

use cablecut_fuzz::host::strict_from_env;
use cablecut_fuzz::host3::{Sequence, Strict, call_sequence};
use libfuzzer_sys::fuzz_target;

static STRICT: OnceLock<Strict> = OnceLock::new();

fuzz_target!(|seq: Sequence| {
    call_sequence(&seq, *STRICT.get_or_init(strict_from_env));
});
