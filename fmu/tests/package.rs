//! The .fmu archive: entries, ZIP features validators accept (FMI-CHECKLIST item 1), and
//! byte-for-byte reproducibility.

use fmu::platform::Platform;

/// (name, method, version needed, flags, extra length) of each local file header.
fn local_headers(zip: &[u8]) -> Vec<(String, u16, u16, u16, u16)> {
    let mut out = Vec::new();
    let mut at = 0;
    let u16_at = |i: usize| u16::from_le_bytes([zip[i], zip[i + 1]]);
    let u32_at = |i: usize| u32::from_le_bytes([zip[i], zip[i + 1], zip[i + 2], zip[i + 3]]);
    while at + 30 <= zip.len() && u32_at(at) == 0x0403_4b50 {
        let (version, flags, method) = (u16_at(at + 4), u16_at(at + 6), u16_at(at + 8));
        let compressed = u32_at(at + 18) as usize;
        let (name_len, extra_len) = (u16_at(at + 26) as usize, u16_at(at + 28));
        let name = String::from_utf8(zip[at + 30..at + 30 + name_len].to_vec()).unwrap();
        out.push((name, method, version, flags, extra_len));
        at += 30 + name_len + extra_len as usize + compressed;
    }
    out
}

fn fake_library(seed: u32) -> Vec<u8> {
    (0..200_000u32).map(|i| (i.wrapping_mul(2_654_435_761).wrapping_add(seed) >> 13) as u8).collect()
}

/// A library per platform, as the packager passes them.
fn libraries() -> Vec<(String, Vec<u8>)> {
    Platform::ALL.iter().zip(1..).map(|(p, seed)| (p.archive_path("CableCut"), fake_library(seed))).collect()
}

fn documentation() -> String {
    fmu::with_platforms(&fmu::documentation(), &Platform::ALL)
}

#[test]
fn entries_use_deflate_without_zip64_or_descriptors() {
    let fmu = fmu::package(&fmu::model_description(), &documentation(), &libraries());
    let headers = local_headers(&fmu);
    let names: Vec<&str> = headers.iter().map(|h| h.0.as_str()).collect();
    assert_eq!(
        names,
        [
            "modelDescription.xml",
            "documentation/index.html",
            "binaries/linux64/CableCut.so",
            "binaries/win64/CableCut.dll",
            "binaries/darwin64/CableCut.dylib"
        ]
    );
    for (name, method, version, flags, extra) in &headers {
        assert_eq!(*method, 8, "{name}: deflate");
        assert!(*version <= 20, "{name}: version needed {version} > 2.0 (zip64?)");
        assert_eq!(flags & 0x0001, 0, "{name}: encrypted");
        assert_eq!(flags & 0x0008, 0, "{name}: data descriptor");
        assert_eq!(*extra, 0, "{name}: extra fields (zip64, timestamps) make archives differ");
        assert!(!name.starts_with('/') && !name.starts_with('.') && !name.contains('\\'));
    }
    // No zip64 end-of-central-directory record.
    assert!(!fmu.windows(4).any(|w| w == [0x50, 0x4b, 0x06, 0x06]));
}

#[test]
fn archive_is_reproducible_and_round_trips() {
    let libs = libraries();
    let xml = fmu::model_description();
    let a = fmu::package(&xml, &documentation(), &libs);
    let b = fmu::package(&xml, &documentation(), &libs);
    assert_eq!(a, b, "same inputs, same bytes");
    let mut zip = zip::ZipArchive::new(std::io::Cursor::new(a)).unwrap();
    let mut read = |name: &str| {
        let mut f = zip.by_name(name).unwrap();
        let mut v = Vec::new();
        std::io::Read::read_to_end(&mut f, &mut v).unwrap();
        v
    };
    for (name, lib) in &libs {
        assert_eq!(&read(name), lib, "{name}");
    }
    assert_eq!(read("modelDescription.xml"), xml.as_bytes());
    let doc = String::from_utf8(read("documentation/index.html")).unwrap();
    let platforms = "<h2>Platforms</h2>\n<ul><li><code>binaries/linux64</code></li><li><code>binaries/win64</code></li><li><code>binaries/darwin64</code></li></ul>\n</body>";
    for needle in ["wire[1].tension", "path.source", "toolPath.vx", "J/mm3", "fmpy simulate", platforms] {
        assert!(doc.contains(needle), "documentation mentions {needle}");
    }
}

#[test]
fn platform_names_and_paths() {
    assert_eq!(Platform::ALL.map(Platform::name), ["linux64", "win64", "darwin64"]);
    for p in Platform::ALL {
        assert_eq!(Platform::parse(p.name()), Some(p));
    }
    assert_eq!(Platform::parse("win32"), None);
    assert_eq!(Platform::Win64.archive_path("WinchDrive"), "binaries/win64/WinchDrive.dll");
    assert_eq!(Platform::Darwin64.archive_path("CableCut"), "binaries/darwin64/CableCut.dylib");
}
