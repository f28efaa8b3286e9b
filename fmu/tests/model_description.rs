//! The committed modelDescription.xml is what the variable table generates, and it follows
//! the schema's rules that validators check (FMI-CHECKLIST items 5–13).

use std::collections::{BTreeMap, BTreeSet};

use cablecut::fmi2::variables::{Causality, table};
use quick_xml::Reader;
use quick_xml::events::Event;

fn committed() -> String {
    std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../modelDescription/modelDescription.xml"))
        .expect("modelDescription/modelDescription.xml is committed")
}

#[test]
fn committed_copy_is_current() {
    let generated = fmu::model_description();
    assert!(
        committed() == generated,
        "modelDescription/modelDescription.xml differs from the variable table: run `cargo run -p fmu -- --bless`"
    );
}

/// docs/variables.md, which the README links to, is generated from every FMU's table like the
/// XML, so it cannot drift from it; each FMU's table passes the layer's own checks.
#[test]
fn variable_docs_are_current_and_tables_valid() {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/..");
    for f in fmu::fmus() {
        (f.check_table)().unwrap_or_else(|e| panic!("{e}"));
        let path = format!("{root}/{}", f.variables_doc);
        let committed = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
        assert!(
            committed == (f.variables_markdown)(),
            "{} differs from {}'s variable table: run `cargo run -p fmu -- --bless`",
            f.variables_doc,
            f.identifier
        );
        // Every variable of the FMU's XML is listed, with its value reference.
        let xml = (f.model_description)();
        let vars: Vec<_> =
            walk(&xml).into_iter().filter(|(p, _)| p.ends_with("ModelVariables/ScalarVariable")).collect();
        assert!(!vars.is_empty());
        for (_, a) in vars {
            let (name, vr) = (&a["name"], &a["valueReference"]);
            assert!(committed.contains(&format!("| `{name}` | {vr} |")), "{name} is not listed in {}", f.variables_doc);
        }
    }
}

/// Every FMU's committed modelDescription.xml is what its table generates, and the GUID
/// compiled into its model crate is the XML's content GUID.
#[test]
fn every_committed_model_description_is_current() {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/..");
    let ids: Vec<&str> = fmu::fmus().iter().map(|f| f.identifier).collect();
    assert_eq!(ids, ["CableCut", "WinchDrive", "PlatformVibration"]);
    for f in fmu::fmus() {
        let path = format!("{root}/{}", f.committed_xml);
        let committed = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
        assert!(
            committed == (f.model_description)(),
            "{} differs from {}'s variable table: run `cargo run -p fmu -- --bless`",
            f.committed_xml,
            f.identifier
        );
        assert_eq!(f.compiled_guid, (f.content_guid)(), "{}: rebuild after --bless", f.identifier);
    }
}

/// WinchDrive's outputs are functions of the drives' state: no output depends on an input,
/// so CableCut ↔ WinchDrive has no algebraic loop; its default experiment is 0 … 10 s by 1 ms.
#[test]
fn winch_drive_outputs_have_no_direct_feedthrough() {
    let f = fmu::fmus().into_iter().find(|f| f.identifier == "WinchDrive").unwrap();
    let els = walk(&(f.model_description)());
    let unknowns: Vec<&BTreeMap<String, String>> =
        els.iter().filter(|(p, _)| p.ends_with("ModelStructure/Outputs/Unknown")).map(|(_, a)| a).collect();
    let outputs =
        els.iter().filter(|(p, a)| p.ends_with("ModelVariables/ScalarVariable") && a["causality"] == "output").count();
    assert_eq!(unknowns.len(), outputs);
    assert_eq!(outputs, 4 * 9);
    for a in unknowns {
        assert_eq!(a["dependencies"], "", "output {} depends on inputs", a["index"]);
    }
    let de = &els.iter().find(|(p, _)| p.ends_with("/DefaultExperiment")).unwrap().1;
    assert_eq!((de["startTime"].as_str(), de["stopTime"].as_str(), de["stepSize"].as_str()), ("0", "10", "0.001"));
    for name in ["drive[1].torqueDemand", "drive[4].speed", "motor.torqueConstant", "drive[2].saturated"] {
        assert!(els.iter().any(|(_, a)| a.get("name").is_some_and(|n| n == name)), "{name}");
    }
}

#[test]
fn guid_is_derived_from_content_and_compiled_in() {
    let guid = fmu::content_guid();
    assert_eq!(fmu::compiled_guid(), guid, "rebuild after --bless so build.rs compiles the new GUID in");
    assert!(committed().contains(&format!("guid=\"{guid}\"")));
    assert_eq!(guid.len(), 38);
    // Any change to the content changes the GUID: the placeholder text itself is hashed.
    assert_ne!(guid, "{00000000-0000-0000-0000-000000000000}");
}

/// (element path, attributes) of every element, in document order.
fn walk(xml: &str) -> Vec<(String, BTreeMap<String, String>)> {
    let mut r = Reader::from_str(xml);
    let mut path: Vec<String> = Vec::new();
    let mut out = Vec::new();
    loop {
        let ev = r.read_event().expect("well-formed XML");
        let (e, closes) = match &ev {
            Event::Start(e) => (Some(e.clone()), false),
            Event::Empty(e) => (Some(e.clone()), true),
            Event::End(_) => {
                path.pop();
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let e = e.unwrap();
        let name = String::from_utf8(e.name().as_ref().to_vec()).unwrap();
        let attrs = e
            .attributes()
            .map(|a| {
                let a = a.unwrap();
                (String::from_utf8(a.key.as_ref().to_vec()).unwrap(), a.unescape_value().unwrap().into_owned())
            })
            .collect();
        path.push(name);
        out.push((path.join("/"), attrs));
        if closes {
            path.pop();
        }
    }
    out
}

#[test]
fn schema_order_units_and_structure() {
    let xml = committed();
    let els = walk(&xml);
    let root = &els[0];
    assert_eq!(root.0, "fmiModelDescription");
    assert_eq!(root.1["fmiVersion"], "2.0");
    assert_eq!(root.1["variableNamingConvention"], "structured");

    // Top-level children in the xs:sequence order, none empty.
    let order =
        ["CoSimulation", "UnitDefinitions", "LogCategories", "DefaultExperiment", "ModelVariables", "ModelStructure"];
    let top: Vec<&str> =
        els.iter().filter_map(|(p, _)| p.strip_prefix("fmiModelDescription/")).filter(|p| !p.contains('/')).collect();
    assert_eq!(top, order);
    let cs = &els.iter().find(|(p, _)| p.ends_with("/CoSimulation")).unwrap().1;
    for (k, v) in [
        ("modelIdentifier", "CableCut"),
        ("canHandleVariableCommunicationStepSize", "true"),
        ("canNotUseMemoryManagementFunctions", "true"),
        ("canGetAndSetFMUstate", "true"),
        ("canSerializeFMUstate", "true"),
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ("canInterpolateInputs", "false"),
        ("providesDirectionalDerivative", "false"),
        ("needsExecutionTool", "false"),
    ] {
        assert_eq!(cs[k], v, "CoSimulation {k}");
    }
    let de = &els.iter().find(|(p, _)| p.ends_with("/DefaultExperiment")).unwrap().1;
    assert_eq!((de["startTime"].as_str(), de["stopTime"].as_str(), de["stepSize"].as_str()), ("0", "10", "0.01"));

    // Every unit and display unit used is defined.
    let mut units = BTreeSet::new();
    let mut displays = BTreeSet::new();
    let mut current = String::new();
    for (p, a) in &els {
        if p.ends_with("UnitDefinitions/Unit") {
            current = a["name"].clone();
            units.insert(current.clone());
        }
        if p.ends_with("UnitDefinitions/Unit/DisplayUnit") {
            displays.insert((current.clone(), a["name"].clone()));
        }
    }
    assert!(units.contains("s"), "even s is defined");
    let vars: Vec<&(String, BTreeMap<String, String>)> =
        els.iter().filter(|(p, _)| p.ends_with("ModelVariables/ScalarVariable")).collect();
    let types: Vec<&(String, BTreeMap<String, String>)> =
        els.iter().filter(|(p, _)| p.contains("ModelVariables/ScalarVariable/")).collect();
    assert_eq!(vars.len(), types.len());
    let t = table();
    assert_eq!(vars.len(), t.len());
    let mut names = BTreeSet::new();
    let mut vrs = BTreeSet::new();
    for ((_, sv), (tp, ty)) in vars.iter().zip(&types) {
        assert!(names.insert(sv["name"].clone()), "duplicate name {}", sv["name"]);
        let base = tp.rsplit('/').next().unwrap().to_owned();
        assert!(vrs.insert((base.clone(), sv["valueReference"].clone())), "duplicate VR");
        if let Some(u) = ty.get("unit") {
            assert!(units.contains(u), "{}: unit {u} undefined", sv["name"]);
            if let Some(d) = ty.get("displayUnit") {
                assert!(
                    displays.contains(&(u.clone(), d.clone())),
                    "{}: display unit {d} undefined for {u}",
                    sv["name"]
                );
            }
        }
        match sv["causality"].as_str() {
            "input" => {
                assert!(!sv.contains_key("initial"), "inputs carry no initial attribute");
                assert!(ty.contains_key("start"), "inputs need a start value");
                assert_eq!(base, "Real");
                assert_eq!(sv["variability"], "continuous");
            }
            "parameter" => {
                assert!(ty.contains_key("start"));
                assert!(["fixed", "tunable"].contains(&sv["variability"].as_str()));
            }
            "output" => {
                assert_eq!(sv["initial"], "calculated");
                assert!(!ty.contains_key("start"), "calculated forbids start");
                if base != "Real" {
                    assert_eq!(sv["variability"], "discrete", "only Real may be continuous");
                }
            }
            c => panic!("unexpected causality {c}"),
        }
    }
    // ModelStructure lists exactly the outputs, in index order, with input dependencies.
    let outputs: Vec<String> = t
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, _)| (i + 1).to_string())
        .collect();
    let inputs: BTreeSet<String> = t
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Input)
        .map(|(i, _)| (i + 1).to_string())
        .collect();
    for list in ["Outputs", "InitialUnknowns"] {
        let unknowns: Vec<&BTreeMap<String, String>> = els
            .iter()
            .filter(|(p, _)| p.ends_with(&format!("ModelStructure/{list}/Unknown")))
            .map(|(_, a)| a)
            .collect();
        let idx: Vec<String> = unknowns.iter().map(|a| a["index"].clone()).collect();
        assert_eq!(idx, outputs, "{list}");
        if list == "Outputs" {
            for a in unknowns {
                let deps = &a["dependencies"];
                assert!(!deps.is_empty());
                assert!(deps.split(' ').all(|d| inputs.contains(d)), "dependencies are inputs");
            }
        }
    }
    // The tensions are direct feedthrough of every input (tool path, specific energy, external
    // wrench, depth deviation) but the delivered drive torques, which the demand never
    // depends on (a master couples the drives without an algebraic loop).
    let tension = t.iter().position(|v| v.name == "wire[1].tension").unwrap() + 1;
    let deps = &els
        .iter()
        .find(|(p, a)| p.ends_with("Outputs/Unknown") && a["index"] == tension.to_string())
        .unwrap()
        .1["dependencies"];
    let drive: BTreeSet<String> = t
        .iter()
        .enumerate()
        .filter(|(_, v)| v.name.ends_with(".driveTorque"))
        .map(|(i, _)| (i + 1).to_string())
        .collect();
    assert_eq!(drive.len(), 4);
    let deps: BTreeSet<String> = deps.split(' ').map(str::to_string).collect();
    assert_eq!(deps, inputs.difference(&drive).cloned().collect::<BTreeSet<_>>());
}

/// PlatformVibration's committed XML is what its table generates, its GUID is compiled in, and
/// its ModelStructure says what the model does: the deviation and its rate are states (no
/// direct feedthrough), the tool tip outputs depend on the geometry inputs only, and no
/// output on the stiffness or the excitation (no algebraic loop with CableCut).
#[test]
fn platform_vibration_description_is_current_with_its_dependencies() {
    use fmi2_export::Model;
    use fmi2_export::description as d;
    use platform_vibration::PlatformVibration;
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/..");
    let f = fmu::fmus().into_iter().find(|f| f.identifier == "PlatformVibration").expect("packaged");
    assert_eq!((f.package, f.library), ("platform-vibration-fmi2", "platform_vibration_fmi2"));
    let committed = std::fs::read_to_string(format!("{root}/{}", f.committed_xml)).unwrap();
    assert!(
        committed == d::model_description::<PlatformVibration>(),
        "{} differs from PlatformVibration's table: run `cargo run -p fmu -- --bless`",
        f.committed_xml
    );
    assert_eq!(PlatformVibration::info().guid, d::content_guid::<PlatformVibration>(), "rebuild after --bless");
    let els = walk(&committed);
    let cs = &els.iter().find(|(p, _)| p.ends_with("/CoSimulation")).unwrap().1;
    assert_eq!(cs["modelIdentifier"], "PlatformVibration");
    let de = &els.iter().find(|(p, _)| p.ends_with("/DefaultExperiment")).unwrap().1;
    assert_eq!((de["startTime"].as_str(), de["stopTime"].as_str(), de["stepSize"].as_str()), ("0", "10", "0.001"));
    let names: Vec<String> = els
        .iter()
        .filter(|(p, _)| p.ends_with("ModelVariables/ScalarVariable"))
        .map(|(_, a)| a["name"].clone())
        .collect();
    let index = |n: &str| (names.iter().position(|x| x == n).unwrap_or_else(|| panic!("no {n}")) + 1).to_string();
    let deps_of = |n: &str| -> Option<String> {
        els.iter()
            .find(|(p, a)| p.ends_with("Outputs/Unknown") && a["index"] == index(n))
            .map(|(_, a)| a["dependencies"].clone())
    };
    for n in ["deviation.x", "deviation.y", "deviation.phi", "deviation.vx", "deviation.vy", "deviation.omega"] {
        assert_eq!(deps_of(n).as_deref(), Some(""), "{n} is a state");
    }
    let geometry = ["platform.x", "platform.y", "tool.x", "tool.y"].map(index).join(" ");
    for n in ["deviation.tip.x", "deviation.tip.y", "deviation.normal", "deviation.depth"] {
        assert_eq!(deps_of(n), Some(geometry.clone()), "{n} depends on the tool geometry only");
    }
    let outputs = els.iter().filter(|(p, _)| p.ends_with("Outputs/Unknown")).count();
    assert_eq!(outputs, 10);
    // Inputs without initial, with start values; the start K is the paper's at t = 0.
    for (p, a) in &els {
        if p.ends_with("ModelVariables/ScalarVariable") && a["causality"] == "input" {
            assert!(!a.contains_key("initial"));
        }
    }
    assert!(committed.contains("name=\"excitation.Fx\""));
    assert!(committed.contains("unit=\"N.m/rad\""));
}

/// The committed FMI 3.0 modelDescription.xml is what CableCut's table generates, its
/// per-wire variables are arrays of 4 and the rest as in FMI 2.0, with unique value
/// references, units that are defined and outputs that depend on inputs.
#[test]
fn fmi3_model_description_is_current_with_arrays() {
    let f = &fmu::fmi3s()[0];
    let committed = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../",
        "modelDescription/fmi3/modelDescription.xml"
    ))
    .expect("modelDescription/fmi3/modelDescription.xml is committed");
    assert!(
        committed == fmu::fmi3_model_description(),
        "{} is stale: run `cargo run -p fmu -- --bless`",
        f.committed_xml
    );
    assert!(committed.contains(&format!("instantiationToken=\"{}\"", (f.content_token)())));
    let els = walk(&committed);
    let vars: Vec<&BTreeMap<String, String>> = els
        .iter()
        .filter(|(p, _)| p.split('/').count() == 3 && p.starts_with("fmiModelDescription/ModelVariables/"))
        .map(|(_, a)| a)
        .collect();
    let dims: Vec<&BTreeMap<String, String>> =
        els.iter().filter(|(p, _)| p.ends_with("/Dimension")).map(|(_, a)| a).collect();
    let vrs: BTreeSet<&str> = vars.iter().map(|a| a["valueReference"].as_str()).collect();
    assert_eq!(vrs.len(), vars.len(), "value references are unique");
    let names: BTreeSet<&str> = vars.iter().map(|a| a["name"].as_str()).collect();
    for array in [
        "wire.tension",
        "wire.motorTorque",
        "wire.length",
        "wire.driveTorque",
        "spool.radius",
        "anchor.x",
        "attachment.angle",
        "wire.tensionMax",
        "wire.motorLimited",
    ] {
        assert!(names.contains(array), "{array} is an array variable");
    }
    assert!(names.iter().all(|n| !n.contains('[')), "no element rows are left: {names:?}");
    assert_eq!(dims.iter().filter(|d| d["start"] == "4").count(), 17, "17 per-wire arrays");
    assert_eq!(dims.iter().filter(|d| d["start"] == "3").count(), 1, "mode.frequency");
    // Every FMI 2.0 scalar outside the families keeps its name.
    for (name, _) in (fmu::fmus()[0].variables)().into_iter().filter(|(n, _)| !n.contains('[')) {
        assert!(names.contains(name.as_str()), "{name} is in the FMI 3.0 XML");
    }
    let units: BTreeSet<&str> =
        els.iter().filter(|(p, _)| p.ends_with("UnitDefinitions/Unit")).map(|(_, a)| a["name"].as_str()).collect();
    assert!(vars.iter().filter_map(|a| a.get("unit")).all(|u| units.contains(u.as_str())));
    assert_eq!(vars.iter().filter(|a| a["causality"] == "independent").count(), 1);
    let outputs: BTreeSet<&str> =
        vars.iter().filter(|a| a["causality"] == "output").map(|a| a["valueReference"].as_str()).collect();
    let listed: BTreeSet<&str> = els
        .iter()
        .filter(|(p, _)| p.ends_with("ModelStructure/Output"))
        .map(|(_, a)| a["valueReference"].as_str())
        .collect();
    assert_eq!(outputs, listed, "ModelStructure lists every output");
    let inputs: BTreeSet<&str> =
        vars.iter().filter(|a| a["causality"] == "input").map(|a| a["valueReference"].as_str()).collect();
    for (_, a) in els.iter().filter(|(p, _)| p.ends_with("ModelStructure/Output")) {
        assert!(a["dependencies"].split_whitespace().all(|d| inputs.contains(d)), "{a:?}");
    }
}

/// Every FMI 3.0 FMU's committed XML (the partners' too) is what its table generates, with its
/// content token; WinchDrive's per-drive variables are arrays of 4 (two inputs, nine
/// outputs), PlatformVibration, without per-channel rows, has none.
#[test]
fn every_fmi3_model_description_is_current() {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../");
    let fmi3s = fmu::fmi3s();
    let ids: Vec<&str> = fmi3s.iter().map(|f| f.identifier).collect();
    assert_eq!(ids, ["CableCut", "WinchDrive", "PlatformVibration"]);
    for f in &fmi3s {
        let committed = std::fs::read_to_string(format!("{root}{}", f.committed_xml))
            .unwrap_or_else(|e| panic!("{} is committed: {e}", f.committed_xml));
        assert!(
            committed == (f.model_description)(),
            "{} is stale: run `cargo run -p fmu -- --bless`",
            f.committed_xml
        );
        assert!(committed.contains(&format!("instantiationToken=\"{}\"", (f.content_token)())));
        assert!(committed.contains(&format!("modelIdentifier=\"{}\"", f.identifier)));
        let els = walk(&committed);
        let dims: Vec<&str> =
            els.iter().filter(|(p, _)| p.ends_with("/Dimension")).map(|(_, a)| a["start"].as_str()).collect();
        let names: BTreeSet<&str> = els
            .iter()
            .filter(|(p, _)| p.split('/').count() == 3 && p.starts_with("fmiModelDescription/ModelVariables/"))
            .map(|(_, a)| a["name"].as_str())
            .collect();
        match f.identifier {
            "WinchDrive" => {
                assert_eq!(dims, ["4"; 11]);
                for n in ["drive.torqueDemand", "drive.speed", "drive.torque", "drive.saturated", "gear.ratio"] {
                    assert!(names.contains(n), "{n}");
                }
                assert!(names.iter().all(|n| !n.contains('[')), "{names:?}");
            }
            "PlatformVibration" => {
                assert!(dims.is_empty());
                assert!(names.contains("excitation.Fx") && names.contains("deviation.normal"));
            }
            _ => {}
        }
    }
}
