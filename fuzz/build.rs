//! `cfg(cablecut_fuzz)`: set for this crate only. src/host.rs and src/scenario.rs derive
//! `arbitrary::Arbitrary` under it; the root crate's property tests include the same files
//! (by `#[path]`) without it, so they need no `arbitrary` dependency.

fn main() {
    println!("cargo::rustc-check-cfg=cfg(cablecut_fuzz)");
    println!("cargo::rustc-cfg=cablecut_fuzz");
}
