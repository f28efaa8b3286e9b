//! target/fmu/fmi3/CableCut.fmu through rust-fmi's FMI 3.0 importer (`fmi` 0.8, feature
//! fmi3): the paper's run (0 … 10 s, h = 0.01 s) with the per-wire outputs read as arrays of
//! 4, against the FMI 2.0 FMU's run through rust-fmi's FMI 2.0 importer, bit for bit at every
//! sample (the same model and arithmetic; both hosts call DoStep(k·h, h)).

mod common;

use std::path::PathBuf;

use common::*;
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::{CoSimulation as _, Common, Fmi3Model as _, GetSet as _};
use fmi::traits::FmiImport;

/// The FMI 3.0 .fmu beside the FMI 2.0 one under test: <dir of fmu_path()>/fmi3/CableCut.fmu.
fn fmi3_path() -> PathBuf {
    fmu_path().parent().expect("a file in a folder").join("fmi3/CableCut.fmu")
}

/// Imports the FMI 3.0 .fmu as `fmi::import::from_path` does (extracted into a temporary
/// directory), except that the XML handed to rust-fmi lacks the `unit`, `displayUnit` and
/// `quantity` attributes of `<Float64>`: fmi-schema 0.8 parses Float64 strictly and lacks them
/// ("unknown field \"unit\" in element \"FmiFloat64\""), though FMI 3.0 defines them. The
/// archive and its library are unchanged.
fn import_fmi3(path: &std::path::Path) -> Fmi3Import {
    let file = std::fs::File::open(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let dir = tempfile::Builder::new().prefix("fmi3-host").tempdir().expect("a temporary directory");
    zip::ZipArchive::new(file).and_then(|mut z| z.extract(&dir)).expect("the .fmu extracts");
    let xml = std::fs::read_to_string(dir.path().join("modelDescription.xml")).expect("modelDescription.xml");
    let attribute = |line: &str, name: &str| -> String {
        let needle = format!(" {name}=\"");
        match line.find(&needle) {
            Some(i) => {
                let end = i + needle.len() + line[i + needle.len()..].find('"').expect("a closed attribute") + 1;
                format!("{}{}", &line[..i], &line[end..])
            }
            None => line.to_owned(),
        }
    };
    let stripped: Vec<String> = xml
        .lines()
        .map(|l| {
            if l.trim_start().starts_with("<Float64 ") {
                ["unit", "displayUnit", "quantity"].iter().fold(l.to_owned(), |l, a| attribute(&l, a))
            } else {
                l.to_owned()
            }
        })
        .collect();
    Fmi3Import::new(dir, &stripped.join("\n")).unwrap_or_else(|e| panic!("rust-fmi imports {}: {e}", path.display()))
}

/// The FMI 3.0 value reference of `name`.
fn vr3(import: &Fmi3Import, name: &str) -> u32 {
    import
        .model_description()
        .model_variables
        .find_by_name(name)
        .unwrap_or_else(|| panic!("no FMI 3.0 variable {name}"))
        .value_reference()
}

const ARRAYS: [&str; 4] = ["wire.tension", "wire.motorTorque", "wire.length", "wire.spoolSpeed"];

#[test]
fn fmi3_paper_run_equals_the_fmi2_run_bit_for_bit() {
    capture_log();
    let path = fmi3_path();
    assert!(path.is_file(), "{} does not exist: run `cargo run --release -p fmu` first", path.display());
    let import3 = import_fmi3(&path);
    let md = import3.model_description();
    assert_eq!(md.fmi_version, "3.0");
    let mut inst =
        import3.instantiate_cs("paper3", false, true, false, false, &[]).expect("fmi3InstantiateCoSimulation");
    Common::enter_initialization_mode(&mut inst, None, 0.0, Some(STEPS as f64 * H))
        .expect("fmi3EnterInitializationMode");
    Common::exit_initialization_mode(&mut inst).expect("fmi3ExitInitializationMode");
    let vrs: Vec<u32> = ARRAYS.iter().map(|n| vr3(&import3, n)).collect();
    let sample = |inst: &mut fmi::fmi3::instance::InstanceCS, k: usize| {
        let mut v = vec![f64::NAN; 4 * ARRAYS.len()];
        inst.get_float64(&vrs, &mut v).unwrap_or_else(|e| panic!("fmi3GetFloat64 after step {k}: {e:?}"));
        v
    };
    let mut fmi3 = vec![sample(&mut inst, 0)];
    for k in 0..STEPS {
        let (mut event, mut terminate, mut early, mut last) = (true, true, true, f64::NAN);
        inst.do_step(k as f64 * H, H, true, &mut event, &mut terminate, &mut early, &mut last)
            .unwrap_or_else(|e| panic!("fmi3DoStep {k}: {e:?}"));
        assert!(!event && !terminate && !early, "fmi3DoStep {k}: out-arguments {event} {terminate} {early}");
        assert_eq!(last, k as f64 * H + H);
        fmi3.push(sample(&mut inst, k + 1));
    }
    Common::terminate(&mut inst).expect("fmi3Terminate");
    // Too few values for an array: refused with fmi3Error, nothing written past them.
    let mut short = [f64::NAN; 3];
    assert!(inst.get_float64(&vrs[..1], &mut short).is_err(), "nValues 3 for an array of 4");

    // The FMI 2.0 FMU through rust-fmi's FMI 2.0 importer, element by scalar.
    let names: Vec<String> = ARRAYS
        .iter()
        .flat_map(|a| {
            let (base, field) = a.split_once('.').expect("name.field");
            (1..=4).map(move |i| format!("{base}[{i}].{field}"))
        })
        .collect();
    let fmi2_import = import();
    let mut run = Run::start(&fmi2_import, "paper2", &Setting::default(), &names);
    for _ in 0..STEPS {
        run.step();
    }
    let fmi2 = run.finish();
    assert_eq!(fmi2.len(), fmi3.len());
    let bits =
        |rows: &[Vec<f64>]| -> Vec<Vec<u64>> { rows.iter().map(|r| r.iter().map(|x| x.to_bits()).collect()).collect() };
    assert_eq!(bits(&fmi3), bits(&fmi2), "FMI 3.0 arrays against FMI 2.0 scalars, {}", STALE);
    let peak = fmi3.iter().flat_map(|r| r[..4].iter().copied()).fold(0.0, f64::max);
    assert!((1.8e4..2.3e4).contains(&peak), "peak tension {peak} N (paper: about 2e4 N)");
    eprintln!(
        "fmi3 (rust-fmi): {} samples x {} values equal to the FMI 2.0 run bit for bit; peak tension {peak:.1} N",
        fmi3.len(),
        4 * ARRAYS.len()
    );
}
