//! `cargo run --release -p fmu`: for every FMU of the workspace, builds its cdylib in release
//! mode (stripped), writes target/fmu/<modelIdentifier>.fmu, then loads the library as a host
//! does and runs it through its fmi2 functions (for CableCut: the paper's Section 3 scenario; for WinchDrive: a current-loop step).
//! `--bless` rewrites each committed modelDescription.xml and docs/variables.md from the
//! variable tables (then rebuild, so the new GUIDs are compiled in).

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

/// A path for the console: relative to the workspace root where it lies inside it.
fn shown(root: &Path, p: &Path) -> String {
    p.strip_prefix(root).unwrap_or(p).display().to_string()
}

fn main() -> ExitCode {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).parent().expect("fmu/ sits in the workspace").to_path_buf();
    let fmus = fmu::fmus();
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
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut build = Command::new(cargo);
    build.args(["build", "--release", "--lib"]).current_dir(&root);
    for f in &fmus {
        build.args(["-p", f.package]);
    }
    if !build.status().is_ok_and(|s| s.success()) {
        eprintln!("error: building the FMU libraries failed");
        return ExitCode::FAILURE;
    }
    let target = std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|| root.join("target"));
    let out_dir = target.join("fmu");
    std::fs::create_dir_all(&out_dir).expect("create target/fmu");
    for f in &fmus {
        let so = target.join(format!("release/lib{}.so", f.library));
        let library = match std::fs::read(&so) {
            Ok(b) => b,
            Err(e) => {
                eprintln!("error: cannot read {}: {e}", so.display());
                return ExitCode::FAILURE;
            }
        };
        let fmu_bytes = fmu::package(f.identifier, &library, &(f.model_description)(), &(f.documentation)());
        let out = out_dir.join(format!("{}.fmu", f.identifier));
        std::fs::write(&out, &fmu_bytes).expect("write the .fmu");
        println!(
            "wrote {} ({} bytes, library {} bytes, GUID {})",
            shown(&root, &out),
            fmu_bytes.len(),
            library.len(),
            f.compiled_guid
        );
        match (f.self_check)(&so, f.compiled_guid) {
            Ok(report) => println!("{report}"),
            Err(e) => {
                eprintln!("error: running the packaged {} library failed: {e}", f.identifier);
                return ExitCode::FAILURE;
            }
        }
    }
    ExitCode::SUCCESS
}
