//! Compiles the instantiationToken of the committed FMI 3.0 modelDescription.xml into the
//! library, so that fmi3InstantiateCoSimulation can refuse another. The `fmu` packager derives
//! that token from the XML's content and checks that the committed copy is current.

fn main() {
    fmi3_export::build_token("../modelDescription/fmi3/modelDescription.xml", "CABLECUT_FMI3_TOKEN");
}
