//! Arbitrary UTF-8 into Scenario::from_toml; an accepted scenario builds its physics and
//! evaluates a few samples of its cut without a panic (src/scenario.rs).

#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        cablecut_fuzz::scenario::scenario_text(text);
    }
});
