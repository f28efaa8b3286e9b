//! Nothing here: the host tests are tests/*.rs (see Cargo.toml).
