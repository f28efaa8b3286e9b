//! The platforms an FMU ships binaries for: where each library goes in the archive, which
//! toolchain builds it, and what to install when that toolchain is missing.
//!
//! | platform | file in the archive | built by |
//! |---|---|---|
//! | linux64 | `binaries/linux64/<id>.so` | `cargo zigbuild --target x86_64-unknown-linux-gnu.2.17` (glibc ≥ 2.17); without zig, plain `cargo build` (the build machine's glibc) |
//! | win64 | `binaries/win64/<id>.dll` | Debian's rustc-web with `-Zbuild-std=std,panic_unwind --target x86_64-pc-windows-gnu`, linked by mingw-w64 |
//! | darwin64 | `binaries/darwin64/<id>.dylib` | the same rustc and build-std through cargo-zigbuild for x86_64- and aarch64-apple-darwin (macOS 11), merged by llvm-lipo |
//!
//! Each platform builds in its own target directory, `<target>/platforms/<name>`, so that its
//! flags never invalidate the host build's fingerprints.

use std::path::{Path, PathBuf};
use std::process::Command;

/// A shared library the packager builds: its cargo package, its file stem as cargo writes it
/// (`lib{library}.so`) and the model identifier it is renamed to.
#[derive(Clone, Copy, Debug)]
pub struct Lib {
    pub package: &'static str,
    pub library: &'static str,
    pub identifier: &'static str,
}

/// A platform of FMI 2.0's `binaries/` directory.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Platform {
    Linux64,
    Win64,
    Darwin64,
}

/// The minimum macOS of the darwin64 libraries.
pub const MACOS_MINIMUM: &str = "11.0";
/// The glibc the linux64 libraries are linked against when zig is present.
pub const GLIBC_MINIMUM: &str = "2.17";
const DARWIN_TARGETS: [&str; 2] = ["x86_64-apple-darwin", "aarch64-apple-darwin"];

impl Platform {
    /// Every platform, in the order of the archive.
    pub const ALL: [Platform; 3] = [Platform::Linux64, Platform::Win64, Platform::Darwin64];

    /// The folder name under `binaries/`.
    pub fn name(self) -> &'static str {
        match self {
            Platform::Linux64 => "linux64",
            Platform::Win64 => "win64",
            Platform::Darwin64 => "darwin64",
        }
    }

    pub fn parse(name: &str) -> Option<Platform> {
        Platform::ALL.into_iter().find(|p| p.name() == name)
    }

    /// The library's path inside the archive.
    pub fn archive_path(self, identifier: &str) -> String {
        let ext = match self {
            Platform::Linux64 => "so",
            Platform::Win64 => "dll",
            Platform::Darwin64 => "dylib",
        };
        format!("binaries/{}/{identifier}.{ext}", self.name())
    }

    /// FMI 3.0's platform folders for this platform's library `built` of `lib`: (path in the
    /// archive, file). darwin64's universal library is FMI 3.0's two thin ones, which the build
    /// leaves in its target folder.
    pub fn fmi3_files(self, built: &Path, target: &Path, lib: &Lib) -> Vec<(String, PathBuf)> {
        let id = lib.identifier;
        match self {
            Platform::Linux64 => vec![(format!("binaries/x86_64-linux/{id}.so"), built.to_path_buf())],
            Platform::Win64 => vec![(format!("binaries/x86_64-windows/{id}.dll"), built.to_path_buf())],
            Platform::Darwin64 => DARWIN_TARGETS
                .iter()
                .zip(["x86_64-darwin", "aarch64-darwin"])
                .map(|(triple, folder)| {
                    let thin = target.join("platforms").join(self.name()).join(triple).join("release");
                    (format!("binaries/{folder}/{id}.dylib"), thin.join(format!("lib{}.dylib", lib.library)))
                })
                .collect(),
        }
    }

    /// What the platform's build needs and is missing, as install hints; empty when its
    /// toolchain is complete. linux64 never misses anything: without zig it falls back to
    /// the host build ([`Toolchain::linux_native`]).
    pub fn missing(self, tc: &Toolchain) -> Vec<&'static str> {
        let mut missing = Vec::new();
        let cross = |missing: &mut Vec<&'static str>| {
            if !tc.cross_rustc_ok {
                missing.push("Debian's Rust with its std source: apt-get install rustc-web cargo-web rust-web-src");
            }
        };
        match self {
            Platform::Linux64 => {}
            Platform::Win64 => {
                cross(&mut missing);
                if !tc.mingw {
                    missing.push("the mingw-w64 linker: apt-get install gcc-mingw-w64-x86-64");
                }
            }
            Platform::Darwin64 => {
                cross(&mut missing);
                if tc.zig.is_none() {
                    missing.push("zig: pip install ziglang (or zig on PATH, or CARGO_ZIGBUILD_ZIG_PATH)");
                }
                if !tc.zigbuild {
                    missing.push("cargo-zigbuild: cargo install cargo-zigbuild");
                }
                if tc.llvm_bin.is_none() {
                    missing.push("llvm-lipo and llvm-objcopy: apt-get install llvm");
                }
            }
        }
        missing
    }

    /// Builds every FMU's library for this platform; the library files, in `fmus`' order.
    pub fn build(self, tc: &Toolchain, root: &Path, target: &Path, fmus: &[Lib]) -> Result<Vec<PathBuf>, String> {
        let dir = target.join("platforms").join(self.name());
        match self {
            Platform::Linux64 if tc.linux_native() => {
                let mut c = Command::new(&tc.cargo);
                c.args(["build", "--release", "--lib"]).current_dir(root).env("CARGO_TARGET_DIR", target);
                for f in fmus {
                    c.args(["-p", f.package]);
                }
                run(&mut c, "cargo build --release --lib")?;
                Ok(fmus.iter().map(|f| target.join(format!("release/lib{}.so", f.library))).collect())
            }
            Platform::Linux64 => {
                let triple = format!("x86_64-unknown-linux-gnu.{GLIBC_MINIMUM}");
                let mut c = tc.zigbuild_command(&tc.cargo);
                c.args(["zigbuild", "--release", "--lib", "--target", &triple]).current_dir(root);
                c.env("CARGO_TARGET_DIR", &dir);
                for f in fmus {
                    c.args(["-p", f.package]);
                }
                run(&mut c, "cargo zigbuild")?;
                let out = dir.join("x86_64-unknown-linux-gnu/release");
                Ok(fmus.iter().map(|f| out.join(format!("lib{}.so", f.library))).collect())
            }
            Platform::Win64 => {
                let mut c = tc.cross_cargo();
                c.args(["build", "--release", "--lib", "--target", "x86_64-pc-windows-gnu"]);
                c.args(["-Zbuild-std=std,panic_unwind"]).current_dir(root).env("CARGO_TARGET_DIR", &dir);
                for f in fmus {
                    c.args(["-p", f.package]);
                }
                run(&mut c, "cargo build -Zbuild-std --target x86_64-pc-windows-gnu")?;
                let out = dir.join("x86_64-pc-windows-gnu/release");
                Ok(fmus.iter().map(|f| out.join(format!("{}.dll", f.library))).collect())
            }
            Platform::Darwin64 => {
                let llvm = tc.llvm_bin.as_ref().expect("checked by missing()");
                // rustc strips Mach-O through `rust-objcopy`, which Debian's rustc does not
                // ship: it is llvm-objcopy under another name.
                let shim = dir.join("bin");
                std::fs::create_dir_all(&shim).map_err(|e| format!("{}: {e}", shim.display()))?;
                let objcopy = shim.join("rust-objcopy");
                let _ = std::fs::remove_file(&objcopy);
                std::os::unix::fs::symlink(llvm.join("llvm-objcopy"), &objcopy)
                    .map_err(|e| format!("{}: {e}", objcopy.display()))?;
                let path = std::env::join_paths(
                    std::iter::once(shim.clone())
                        .chain(std::env::split_paths(&std::env::var_os("PATH").unwrap_or_default())),
                )
                .map_err(|e| e.to_string())?;
                let mut libs = Vec::new();
                for f in fmus {
                    let mut thin = Vec::new();
                    for triple in DARWIN_TARGETS {
                        // One package at a time: `cargo rustc` gives the install name to the
                        // final link only (an @rpath name, not the build folder's path).
                        let mut c = tc.zigbuild_command(&tc.cross_cargo);
                        c.args(["rustc", "--release", "--lib", "-p", f.package, "--target", triple]);
                        c.args(["-Zbuild-std=std,panic_unwind", "--"]);
                        c.arg(format!("-Clink-arg=-Wl,-install_name,@rpath/{}.dylib", f.identifier));
                        c.current_dir(root).env("CARGO_TARGET_DIR", &dir).env("PATH", &path);
                        c.env("RUSTC", &tc.cross_rustc).env("RUSTC_BOOTSTRAP", "1");
                        c.env("MACOSX_DEPLOYMENT_TARGET", MACOS_MINIMUM);
                        run(&mut c, &format!("cargo zigbuild rustc --target {triple} -p {}", f.package))?;
                        thin.push(dir.join(triple).join("release").join(format!("lib{}.dylib", f.library)));
                    }
                    // Named by the library: a model's FMI 2.0 and FMI 3.0 libraries share
                    // the identifier, and the second lipo overwrote the first's universal file.
                    let universal = dir.join(format!("lib{}.universal.dylib", f.library));
                    let mut c = Command::new(llvm.join("llvm-lipo"));
                    c.arg("-create").arg("-output").arg(&universal).args(&thin);
                    run(&mut c, "llvm-lipo -create")?;
                    libs.push(universal);
                }
                Ok(libs)
            }
        }
    }
}

/// What this machine has for building the platforms.
pub struct Toolchain {
    /// The cargo that runs the packager (rustup's, usually).
    pub cargo: PathBuf,
    /// Debian's cargo and rustc (rustc-web, cargo-web), whose std source (rust-web-src)
    /// matches the compiler, as `-Zbuild-std` needs.
    pub cross_cargo: PathBuf,
    pub cross_rustc: PathBuf,
    pub cross_rustc_ok: bool,
    pub mingw: bool,
    pub zigbuild: bool,
    /// The zig binary cargo-zigbuild will use.
    pub zig: Option<PathBuf>,
    /// The folder with llvm-lipo and llvm-objcopy.
    pub llvm_bin: Option<PathBuf>,
}

impl Toolchain {
    /// Looks around: `CABLECUT_CROSS_CARGO` and `CABLECUT_CROSS_RUSTC` (default /usr/bin/cargo
    /// and /usr/bin/rustc), `x86_64-w64-mingw32-gcc` and `cargo-zigbuild` on PATH, zig from
    /// `CARGO_ZIGBUILD_ZIG_PATH`, PATH or `python3 -m ziglang`, llvm-lipo from `CABLECUT_LLVM_BIN`,
    /// PATH or /usr/lib/llvm-*/bin.
    pub fn detect() -> Toolchain {
        let env_path =
            |var: &str, default: &str| PathBuf::from(std::env::var_os(var).unwrap_or_else(|| default.into()));
        let cargo = env_path("CARGO", "cargo");
        let cross_cargo = env_path("CABLECUT_CROSS_CARGO", "/usr/bin/cargo");
        let cross_rustc = env_path("CABLECUT_CROSS_RUSTC", "/usr/bin/rustc");
        let cross_rustc_ok = cross_cargo.is_file() && has_std_source(&cross_rustc);
        let zig = std::env::var_os("CARGO_ZIGBUILD_ZIG_PATH")
            .map(PathBuf::from)
            .filter(|p| succeeds(Command::new(p).arg("version")))
            .or_else(|| which("zig"))
            .or_else(|| {
                let mut c = Command::new("python3");
                c.args(["-c", "import ziglang, os; print(os.path.join(os.path.dirname(ziglang.__file__), 'zig'))"]);
                let out = c.output().ok().filter(|o| o.status.success())?;
                let p = PathBuf::from(String::from_utf8_lossy(&out.stdout).trim());
                p.is_file().then_some(p)
            });
        let llvm_bin = std::env::var_os("CABLECUT_LLVM_BIN")
            .map(PathBuf::from)
            .into_iter()
            .chain(which("llvm-lipo").and_then(|p| p.canonicalize().ok()?.parent().map(Path::to_path_buf)))
            .chain(llvm_dirs())
            .find(|d| d.join("llvm-lipo").is_file() && d.join("llvm-objcopy").is_file());
        Toolchain {
            cargo,
            cross_cargo,
            cross_rustc,
            cross_rustc_ok,
            mingw: which("x86_64-w64-mingw32-gcc").is_some(),
            zigbuild: which("cargo-zigbuild").is_some(),
            zig,
            llvm_bin,
        }
    }

    /// linux64 falls back to the host build (the build machine's glibc) without zig.
    pub fn linux_native(&self) -> bool {
        self.zig.is_none() || !self.zigbuild
    }

    /// `cargo-zigbuild` run with `cargo` and the detected zig.
    fn zigbuild_command(&self, cargo: &Path) -> Command {
        let mut c = Command::new("cargo-zigbuild");
        c.env("CARGO", cargo);
        if let Some(zig) = &self.zig {
            c.env("CARGO_ZIGBUILD_ZIG_PATH", zig);
        }
        c
    }

    /// Debian's cargo with its rustc, -Z flags allowed.
    fn cross_cargo(&self) -> Command {
        let mut c = Command::new(&self.cross_cargo);
        c.env("RUSTC", &self.cross_rustc).env("RUSTC_BOOTSTRAP", "1");
        c
    }
}

/// Whether `rustc`'s sysroot holds the std source that `-Zbuild-std` compiles.
fn has_std_source(rustc: &Path) -> bool {
    let Ok(out) = Command::new(rustc).args(["--print", "sysroot"]).output() else { return false };
    let sysroot = PathBuf::from(String::from_utf8_lossy(&out.stdout).trim());
    out.status.success() && sysroot.join("lib/rustlib/src/rust/library/std/Cargo.toml").is_file()
}

fn succeeds(c: &mut Command) -> bool {
    c.output().is_ok_and(|o| o.status.success())
}

/// `name` on PATH.
fn which(name: &str) -> Option<PathBuf> {
    std::env::split_paths(&std::env::var_os("PATH")?).map(|d| d.join(name)).find(|p| p.is_file())
}

/// /usr/lib/llvm-*/bin, newest first.
fn llvm_dirs() -> Vec<PathBuf> {
    let mut dirs: Vec<PathBuf> = std::fs::read_dir("/usr/lib")
        .into_iter()
        .flatten()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.file_name().is_some_and(|n| n.to_string_lossy().starts_with("llvm-")))
        .map(|p| p.join("bin"))
        .collect();
    dirs.sort();
    dirs.reverse();
    dirs
}

/// Runs `c`, its output going to the console; an error names `what`.
fn run(c: &mut Command, what: &str) -> Result<(), String> {
    match c.status() {
        Ok(s) if s.success() => Ok(()),
        Ok(s) => Err(format!("{what} failed ({s})")),
        Err(e) => Err(format!("{what}: cannot start {:?}: {e}", c.get_program())),
    }
}
