//! `cargo run --release -p fmu`: for every FMU of the workspace, builds its cdylib in release
//! mode (stripped), writes target/fmu/<modelIdentifier>.fmu, then loads the library as a host
//! does and runs it through its fmi2 functions (for CableCut: the paper's Section 3 scenario; for WinchDrive: a current-loop step).
//! `--bless` rewrites each committed modelDescription.xml and docs/variables.md from the
//! variable tables (then rebuild, so the new GUIDs are compiled in).
//!
//! The FMI 3.0 FMUs (`fmu::fmi3s`) are built in the same cargo invocation per platform and
//! written to target/fmu/fmi3/<modelIdentifier>.fmu with FMI 3.0's platform folders
//! (x86_64-linux, x86_64-windows, x86_64-darwin and aarch64-darwin), then self-checked
//! through their fmi3 functions.
//!
//! `--platforms linux64,win64,darwin64` names the platforms to build, and fails, naming what
//! to install, when a toolchain is missing. Without it, every platform whose toolchain is
//! present is built and the others are skipped with a warning (linux64 always: without zig,
//! against the build machine's glibc). See docs/platforms.md.

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

use fmu::platform::{GLIBC_MINIMUM, Platform, Toolchain};

/// A path for the console: relative to the workspace root where it lies inside it.
fn shown(root: &Path, p: &Path) -> String {
    p.strip_prefix(root).unwrap_or(p).display().to_string()
}

fn main() -> ExitCode {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).parent().expect("fmu/ sits in the workspace").to_path_buf();
    let fmus = fmu::fmus();
    let fmi3s = fmu::fmi3s();
    for f in &fmus {
        if let Err(e) = (f.check_table)() {
            eprintln!("error: the variable table is not valid: {e}");
            return ExitCode::FAILURE;
        }
    }
    if std::env::args().any(|a| a == "--bless") {
        for f in &fmus {
            for (path, text) in
                [(f.committed_xml, (f.model_description)()), (f.variables_doc, (f.variables_markdown)())]
            {
                let p = root.join(path);
                std::fs::create_dir_all(p.parent().expect("a file in a folder")).expect("create the folder");
                std::fs::write(&p, text).expect("write the generated file");
                println!("wrote {path}");
            }
        }
        for f in &fmi3s {
            let p = root.join(f.committed_xml);
            std::fs::create_dir_all(p.parent().expect("a file in a folder")).expect("create the folder");
            std::fs::write(&p, (f.model_description)()).expect("write the generated file");
            println!("wrote {}", f.committed_xml);
        }
        return ExitCode::SUCCESS;
    }
    for f in &fmus {
        let on_disk = std::fs::read_to_string(root.join(f.committed_xml)).unwrap_or_default();
        let doc = std::fs::read_to_string(root.join(f.variables_doc)).unwrap_or_default();
        if on_disk != (f.model_description)()
            || f.compiled_guid != (f.content_guid)()
            || doc != (f.variables_markdown)()
        {
            eprintln!(
                "error: {} or {} is out of date with {}'s variable table; run `cargo run -p fmu -- --bless`, then package again",
                f.committed_xml, f.variables_doc, f.identifier
            );
            return ExitCode::FAILURE;
        }
    }
    for f in &fmi3s {
        if std::fs::read_to_string(root.join(f.committed_xml)).unwrap_or_default() != (f.model_description)() {
            eprintln!(
                "error: {} is out of date with {}'s variable table; run `cargo run -p fmu -- --bless`, then package again",
                f.committed_xml, f.identifier
            );
            return ExitCode::FAILURE;
        }
    }
    let tc = Toolchain::detect();
    let platforms = match choose_platforms(&tc) {
        Ok(p) => p,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::FAILURE;
        }
    };
    let target = std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|| root.join("target"));
    let target = if target.is_absolute() { target } else { root.join(target) };
    // libraries[f]: (path in the archive, file) per platform.
    let mut libraries: Vec<Vec<(String, PathBuf)>> = fmus.iter().map(|_| Vec::new()).collect();
    let mut fmi3_libraries: Vec<Vec<(String, PathBuf)>> = fmi3s.iter().map(|_| Vec::new()).collect();
    let libs: Vec<_> = fmus.iter().map(|f| f.lib()).chain(fmi3s.iter().map(|f| f.lib())).collect();
    let mut costs = Vec::new();
    for &p in &platforms {
        let t0 = Instant::now();
        println!("==== building {} ({})", p.name(), describe(p, &tc));
        match p.build(&tc, &root, &target, &libs) {
            Ok(files) => {
                let (fmi2_files, fmi3_files) = files.split_at(fmus.len());
                for ((f, lib), file) in fmus.iter().zip(&mut libraries).zip(fmi2_files) {
                    lib.push((p.archive_path(f.identifier), file.clone()));
                }
                for ((f, lib), file) in fmi3s.iter().zip(&mut fmi3_libraries).zip(fmi3_files) {
                    lib.extend(p.fmi3_files(file, &target, &f.lib()));
                }
            }
            Err(e) => {
                eprintln!("error: building the {} libraries failed: {e}", p.name());
                return ExitCode::FAILURE;
            }
        }
        costs.push(format!("{} {:.0} s", p.name(), t0.elapsed().as_secs_f64()));
    }
    let out_dir = target.join("fmu");
    std::fs::create_dir_all(&out_dir).expect("create target/fmu");
    for (f, libs) in fmus.iter().zip(&libraries) {
        let contents = match read_libraries(libs) {
            Ok(c) => c,
            Err(e) => {
                eprintln!("error: {e}");
                return ExitCode::FAILURE;
            }
        };
        let doc = fmu::with_platforms(&(f.documentation)(), &platforms);
        let fmu_bytes = fmu::package(&(f.model_description)(), &doc, &contents);
        let out = out_dir.join(format!("{}.fmu", f.identifier));
        std::fs::write(&out, &fmu_bytes).expect("write the .fmu");
        let sizes: Vec<String> = contents.iter().map(|(n, b)| format!("{n} {} bytes", b.len())).collect();
        println!(
            "wrote {} ({} bytes: {}; GUID {})",
            shown(&root, &out),
            fmu_bytes.len(),
            sizes.join(", "),
            f.compiled_guid
        );
        // The self-check runs the linux64 library, the one this machine can load.
        let Some((_, so)) = libs.iter().zip(&platforms).find(|(_, p)| **p == Platform::Linux64).map(|(l, _)| l) else {
            println!("(no linux64 library: the self-check is skipped)");
            continue;
        };
        match (f.self_check)(so, f.compiled_guid) {
            Ok(report) => println!("{report}"),
            Err(e) => {
                eprintln!("error: running the packaged {} library failed: {e}", f.identifier);
                return ExitCode::FAILURE;
            }
        }
    }
    let out_dir = out_dir.join("fmi3");
    std::fs::create_dir_all(&out_dir).expect("create target/fmu/fmi3");
    for (f, libs) in fmi3s.iter().zip(&fmi3_libraries) {
        let contents = match read_libraries(libs) {
            Ok(c) => c,
            Err(e) => {
                eprintln!("error: {e}");
                return ExitCode::FAILURE;
            }
        };
        let folders: Vec<String> =
            libs.iter().map(|(n, _)| n.rsplit_once('/').map_or(n.clone(), |(d, _)| d.to_owned())).collect();
        let doc = fmu::with_folders(&(f.documentation)(), &folders);
        let fmu_bytes = fmu::package(&(f.model_description)(), &doc, &contents);
        let out = out_dir.join(format!("{}.fmu", f.identifier));
        std::fs::write(&out, &fmu_bytes).expect("write the .fmu");
        let sizes: Vec<String> = contents.iter().map(|(n, b)| format!("{n} {} bytes", b.len())).collect();
        let token = (f.content_token)();
        println!("wrote {} ({} bytes: {}; token {token})", shown(&root, &out), fmu_bytes.len(), sizes.join(", "));
        let Some((_, so)) = libs.iter().find(|(n, _)| n.starts_with("binaries/x86_64-linux/")) else {
            println!("(no x86_64-linux library: the self-check is skipped)");
            continue;
        };
        match (f.self_check)(so, &token) {
            Ok(report) => println!("{report}"),
            Err(e) => {
                eprintln!("error: running the packaged FMI 3.0 {} library failed: {e}", f.identifier);
                return ExitCode::FAILURE;
            }
        }
    }
    println!("platforms built: {}", costs.join(", "));
    ExitCode::SUCCESS
}

/// The bytes of each library, with its path in the archive.
fn read_libraries(libs: &[(String, PathBuf)]) -> Result<Vec<(String, Vec<u8>)>, String> {
    libs.iter()
        .map(|(name, file)| {
            std::fs::read(file).map(|b| (name.clone(), b)).map_err(|e| format!("cannot read {}: {e}", file.display()))
        })
        .collect()
}

/// How platform `p` is built here, for the console.
fn describe(p: Platform, tc: &Toolchain) -> String {
    match p {
        Platform::Linux64 if tc.linux_native() => "cargo build: the build machine's glibc".into(),
        Platform::Linux64 => format!("cargo zigbuild, glibc {GLIBC_MINIMUM}"),
        Platform::Win64 => "Debian's rustc, -Zbuild-std, x86_64-pc-windows-gnu, mingw-w64".into(),
        Platform::Darwin64 => "Debian's rustc, -Zbuild-std, cargo zigbuild, x86_64 + arm64, llvm-lipo".into(),
    }
}

/// The platforms of `--platforms a,b` (or `--platforms=a,b`), each with its toolchain; or,
/// without the option, those whose toolchain is here, with a warning for the others.
fn choose_platforms(tc: &Toolchain) -> Result<Vec<Platform>, String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut requested = None;
    let mut i = 0;
    while i < args.len() {
        let a = &args[i];
        if let Some(v) = a.strip_prefix("--platforms=") {
            requested = Some(v.to_owned());
        } else if a == "--platforms" {
            requested = Some(args.get(i + 1).ok_or("--platforms needs a list, e.g. linux64,win64,darwin64")?.clone());
            i += 1;
        } else {
            return Err(format!(
                "unknown argument {a}; usage: cargo run --release -p fmu [-- --platforms linux64,win64,darwin64 | --bless]"
            ));
        }
        i += 1;
    }
    let Some(list) = requested else {
        let mut chosen = Vec::new();
        for p in Platform::ALL {
            let missing = p.missing(tc);
            if missing.is_empty() {
                chosen.push(p);
            } else {
                eprintln!(
                    "warning: skipping {}: the FMUs will have no binaries/{} library. Missing:",
                    p.name(),
                    p.name()
                );
                for m in missing {
                    eprintln!("warning:   {m}");
                }
            }
        }
        if tc.linux_native() {
            eprintln!(
                "warning: no zig or cargo-zigbuild: the linux64 library needs the build machine's glibc, not {GLIBC_MINIMUM} \
                 (pip install ziglang; cargo install cargo-zigbuild)"
            );
        }
        if chosen.len() < Platform::ALL.len() {
            eprintln!(
                "warning: see docs/platforms.md; `--platforms linux64,win64,darwin64` makes a missing toolchain an error"
            );
        }
        return Ok(chosen);
    };
    let mut chosen = Vec::new();
    let mut problems = Vec::new();
    for name in list.split(',').map(str::trim).filter(|n| !n.is_empty()) {
        let p = Platform::parse(name).ok_or_else(|| format!("unknown platform {name} (linux64, win64, darwin64)"))?;
        if chosen.contains(&p) {
            continue;
        }
        let mut missing = p.missing(tc);
        if p == Platform::Linux64 && tc.linux_native() {
            missing.push("zig and cargo-zigbuild, for glibc 2.17: pip install ziglang; cargo install cargo-zigbuild");
        }
        problems.extend(missing.into_iter().map(|m| format!("  {}: {m}", p.name())));
        chosen.push(p);
    }
    if chosen.is_empty() {
        return Err("--platforms names no platform".into());
    }
    if !problems.is_empty() {
        return Err(format!("cannot build the requested platforms; install:\n{}", problems.join("\n")));
    }
    chosen.sort_by_key(|p| Platform::ALL.iter().position(|q| q == p));
    Ok(chosen)
}
