//! Arbitrary bytes as FMU state: snapshot::deserialize directly, and fmi2DeSerializeFMUstate
//! on a live instance; when accepted, SetFMUstate, DoStep and every Get must not crash. Each
//! input is tried as it is, as the payload of a well-formed envelope (so that mutations reach
//! the semantic checks), and, when it starts with the magic, resealed. See src/host.rs.

#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    cablecut_fuzz::host::state_bytes(data);
});
