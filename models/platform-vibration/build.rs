//! Compiles the GUID of the committed modelDescription.xml into the model, so that
//! fmi2Instantiate can refuse a different one (the packager checks that the XML is current).

fn main() {
    fmi2_export::build_guid("modelDescription/modelDescription.xml", "PLATFORM_VIBRATION_GUID");
}
