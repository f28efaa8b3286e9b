//! Compiles the instantiationToken of the committed FMI 3.0 modelDescription.xml into the
//! library (see fmi3/build.rs); the packager derives it from the XML's content.

fn main() {
    fmi3_export::build_token("../modelDescription/fmi3/modelDescription.xml", "WINCH_DRIVE_FMI3_TOKEN");
}
