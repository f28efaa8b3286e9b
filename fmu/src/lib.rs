//! Packaging of the workspace's FMUs: for each, modelDescription.xml, documentation/index.html
//! and docs/variables.md generated from its variable table by the generic layer
//! (`fmi2_export::description`), a reproducible ZIP archive, and a self-check of the built
//! library through its own fmi2 functions; and the FMI 3.0 FMUs ([`fmi3s`]) likewise, from
//! the same tables through `fmi3_export::description`, into target/fmu/fmi3/.

pub mod platform;
pub mod run;

use std::io::{Cursor, Write};
use std::path::Path;

use cablecut::fmi2::CableCut;
use fmi2_export::Model;
use fmi2_export::description as d;
use platform_vibration::PlatformVibration;
use winch_drive::WinchDrive;

/// One FMU of the workspace: the model and where its files live.
pub struct Fmu {
    pub identifier: &'static str,
    /// The cargo package whose `cdylib` is the FMU's shared library.
    pub package: &'static str,
    /// The library's file stem as cargo writes it (`lib{name}.so`).
    pub library: &'static str,
    /// The committed modelDescription.xml, relative to the workspace root.
    pub committed_xml: &'static str,
    /// The generated variable list, relative to the workspace root.
    pub variables_doc: &'static str,
    pub model_description: fn() -> String,
    pub content_guid: fn() -> String,
    /// The GUID compiled into the library (from the committed XML).
    pub compiled_guid: &'static str,
    pub documentation: fn() -> String,
    pub variables_markdown: fn() -> String,
    /// (name, value reference) of every variable of the table.
    pub variables: fn() -> Vec<(String, u32)>,
    /// Checks the table for what the XML must not get wrong.
    pub check_table: fn() -> Result<(), String>,
    /// Runs the built library at the path through its fmi2 functions; what it found, for
    /// the console.
    pub self_check: fn(&Path, &str) -> Result<String, String>,
}

impl Fmu {
    /// The library the packager builds.
    pub fn lib(&self) -> platform::Lib {
        platform::Lib { package: self.package, library: self.library, identifier: self.identifier }
    }

    /// The generated views of model `M`'s table.
    fn of<M: Model>(
        package: &'static str,
        library: &'static str,
        committed_xml: &'static str,
        variables_doc: &'static str,
        self_check: fn(&Path, &str) -> Result<String, String>,
    ) -> Self {
        Fmu {
            identifier: M::info().identifier,
            package,
            library,
            committed_xml,
            variables_doc,
            model_description: d::model_description::<M>,
            content_guid: d::content_guid::<M>,
            compiled_guid: M::info().guid,
            documentation: d::documentation::<M>,
            variables_markdown: d::variables_markdown::<M>,
            variables: names::<M>,
            check_table: d::check_table::<M>,
            self_check,
        }
    }
}

/// (name, value reference) of the variables of model `M`.
fn names<M: Model>() -> Vec<(String, u32)> {
    M::variables().iter().map(|v| (v.name.clone(), v.vr)).collect()
}

/// Every FMU the packager builds. A model's package is the one whose `cdylib` holds its
/// exports; the packager links only the model crates (WinchDrive's exports live in
/// `winch-drive-fmi2`, so that they do not clash with CableCut's in this binary).
pub fn fmus() -> Vec<Fmu> {
    vec![
        Fmu::of::<CableCut>(
            "cablecut",
            "cablecut",
            "modelDescription/modelDescription.xml",
            "docs/variables.md",
            run::cablecut_check,
        ),
        Fmu::of::<WinchDrive>(
            "winch-drive-fmi2",
            "winch_drive_fmi2",
            "models/winch-drive/modelDescription/modelDescription.xml",
            "docs/winch-drive-variables.md",
            run::winch_drive_check,
        ),
        // The table comes from the rlib `platform-vibration`; the library is the cdylib of
        // `platform-vibration-fmi2`, which cargo writes as libplatform_vibration_fmi2.so.
        Fmu::of::<PlatformVibration>(
            "platform-vibration-fmi2",
            "platform_vibration_fmi2",
            "models/platform-vibration/modelDescription/modelDescription.xml",
            "docs/platform-vibration-variables.md",
            run::platform_vibration_check,
        ),
    ]
}

/// One FMI 3.0 FMU of the workspace: a model of [`fmus`] with its FMI 3.0 export crate.
pub struct Fmu3 {
    pub identifier: &'static str,
    /// The cargo package whose `cdylib` holds the model's fmi3 exports.
    pub package: &'static str,
    pub library: &'static str,
    /// The committed FMI 3.0 modelDescription.xml, relative to the workspace root.
    pub committed_xml: &'static str,
    pub model_description: fn() -> String,
    pub content_token: fn() -> String,
    pub documentation: fn() -> String,
    /// Runs the built library at the path through its fmi3 functions, with the token.
    pub self_check: fn(&Path, &str) -> Result<String, String>,
}

impl Fmu3 {
    fn of<M: Model>(
        package: &'static str,
        library: &'static str,
        committed_xml: &'static str,
        self_check: fn(&Path, &str) -> Result<String, String>,
    ) -> Self {
        use fmi3_export::description as d3;
        Fmu3 {
            identifier: M::info().identifier,
            package,
            library,
            committed_xml,
            model_description: d3::model_description::<M>,
            content_token: d3::content_token::<M>,
            documentation: d3::documentation::<M>,
            self_check,
        }
    }

    pub fn lib(&self) -> platform::Lib {
        platform::Lib { package: self.package, library: self.library, identifier: self.identifier }
    }
}

/// Every FMI 3.0 FMU the packager builds: each model of [`fmus`] through its `…-fmi3` crate
/// (`fmi3/`, `models/<name>/fmi3/`). Their export crates are never linked into the packager: the token compiled into each is the
/// committed XML's, which the packager checks is current, and the self-check instantiates with
/// the generated token.
pub fn fmi3s() -> Vec<Fmu3> {
    vec![
        Fmu3::of::<CableCut>(
            "cablecut-fmi3",
            "cablecut_fmi3",
            "modelDescription/fmi3/modelDescription.xml",
            run::cablecut_fmi3_check,
        ),
        Fmu3::of::<WinchDrive>(
            "winch-drive-fmi3",
            "winch_drive_fmi3",
            "models/winch-drive/modelDescription/fmi3/modelDescription.xml",
            run::winch_drive_fmi3_check,
        ),
        Fmu3::of::<PlatformVibration>(
            "platform-vibration-fmi3",
            "platform_vibration_fmi3",
            "models/platform-vibration/modelDescription/fmi3/modelDescription.xml",
            run::platform_vibration_fmi3_check,
        ),
    ]
}

/// CableCut's FMI 3.0 modelDescription.xml as generated from its table.
pub fn fmi3_model_description() -> String {
    fmi3_export::description::model_description::<CableCut>()
}

/// CableCut's modelDescription.xml as generated from its table.
pub fn model_description() -> String {
    d::model_description::<CableCut>()
}

/// CableCut's content-derived GUID.
pub fn content_guid() -> String {
    d::content_guid::<CableCut>()
}

/// The GUID compiled into the cablecut library (from the committed XML).
pub fn compiled_guid() -> &'static str {
    CableCut::info().guid
}

/// CableCut's documentation/index.html.
pub fn documentation() -> String {
    d::documentation::<CableCut>()
}

/// Writes the .fmu: XML, documentation and the shared libraries, `(path in the archive,
/// bytes)` in the order given, reproducibly (fixed order, 1980-01-01 timestamps, deflate, no
/// zip64, no data descriptors).
pub fn package(xml: &str, documentation: &str, libraries: &[(String, Vec<u8>)]) -> Vec<u8> {
    use zip::write::SimpleFileOptions;
    let mut zip = zip::ZipWriter::new(Cursor::new(Vec::new()));
    let opts = SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default())
        .unix_permissions(0o644);
    let entries = [("modelDescription.xml", xml.as_bytes()), ("documentation/index.html", documentation.as_bytes())];
    for (name, data) in entries.into_iter().chain(libraries.iter().map(|(n, d)| (n.as_str(), d.as_slice()))) {
        zip.start_file(name, opts).expect("zip to memory");
        zip.write_all(data).expect("zip to memory");
    }
    zip.finish().expect("zip to memory").into_inner()
}

/// `documentation/index.html` with a section naming the platforms this archive has a
/// library for, before `</body>`.
pub fn with_platforms(documentation: &str, platforms: &[platform::Platform]) -> String {
    let folders: Vec<String> = platforms.iter().map(|p| format!("binaries/{}", p.name())).collect();
    with_folders(documentation, &folders)
}

/// `documentation/index.html` with a section naming the library folders of the archive.
pub fn with_folders(documentation: &str, folders: &[String]) -> String {
    let items: String = folders.iter().map(|f| format!("<li><code>{f}</code></li>")).collect();
    let section = format!("<h2>Platforms</h2>\n<ul>{items}</ul>\n");
    match documentation.rfind("</body>") {
        Some(i) => format!("{}{section}{}", &documentation[..i], &documentation[i..]),
        None => format!("{documentation}{section}"),
    }
}
