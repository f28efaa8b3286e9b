//! Compiles the GUID of the committed modelDescription.xml into the library, so that
//! fmi2Instantiate can refuse a different one. The `fmu` packager derives that GUID from the
//! XML's content and checks that the committed copy is current.

fn main() {
    let path = "modelDescription/modelDescription.xml";
    println!("cargo:rerun-if-changed={path}");
    let guid = std::fs::read_to_string(path)
        .ok()
        .and_then(|xml| {
            let start = xml.find("guid=\"")? + 6;
            let len = xml[start..].find('"')?;
            Some(xml[start..start + len].to_owned())
        })
        .unwrap_or_else(|| "{00000000-0000-0000-0000-000000000000}".to_owned());
    println!("cargo:rustc-env=CABLECUT_GUID={guid}");
}
