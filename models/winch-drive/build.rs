//! Compiles the GUID of the committed modelDescription.xml into the library (see the
//! cablecut crate's build.rs); the packager derives it from the XML's content.

fn main() {
    fmi2_export::build_guid("modelDescription/modelDescription.xml", "WINCH_DRIVE_GUID");
}
