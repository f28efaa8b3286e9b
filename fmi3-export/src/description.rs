//! The FMI 3.0 modelDescription.xml and documentation/index.html, generated from a model's
//! table through its FMI 3.0 [`View`], and the instantiation token derived from the XML's
//! content. The parts both versions write alike (units, log categories, default experiment,
//! start values, the XML writer and the content GUID) are the shared layer's
//! ([`fmi2_export::description`]).

use fmi2_export::description::{self as shared, empty, end, start, start_value};
use fmi2_export::variables::{Causality, Type};
use fmi2_export::{Info, Model};

use crate::instance::xml_type;
use crate::variables::{Kind, Variable, View};

/// A text of the shared table or model info as FMI 3.0 says it: `fmi2DoStep` is `fmi3DoStep`.
pub fn for_fmi3(text: &str) -> String {
    text.replace("fmi2", "fmi3").replace("FMI 2.0", "FMI 3.0")
}

/// The start value of an FMI 3.0 variable: its elements' start values, space-separated.
fn start_of<M: Model>(model: &M, v: &Variable) -> Option<String> {
    let rows = M::variables();
    let values: Option<Vec<String>> = v.rows.iter().map(|&r| start_value(model, &rows[r as usize])).collect();
    values.filter(|s| !s.is_empty()).map(|s| s.join(" "))
}

/// modelDescription.xml with `token` as the instantiation token.
fn model_description_with<M: Model>(token: &str) -> String {
    let (info, rows): (&Info, _) = (M::info(), M::variables());
    let view = View::new(rows);
    let model = M::new();
    let mut w = shared::writer();
    start(
        &mut w,
        "fmiModelDescription",
        &[
            ("fmiVersion", "3.0"),
            ("modelName", info.name),
            ("instantiationToken", token),
            ("description", &for_fmi3(info.description)),
            ("author", info.author),
            ("version", info.version),
            ("generationTool", &format!("cablecut fmu packager {}", env!("CARGO_PKG_VERSION"))),
            ("variableNamingConvention", "structured"),
        ],
    );
    // Element order follows fmi3ModelDescription.xsd.
    empty(
        &mut w,
        "CoSimulation",
        &[
            ("modelIdentifier", info.identifier),
            ("needsExecutionTool", "false"),
            ("canBeInstantiatedOnlyOncePerProcess", "false"),
            ("canGetAndSetFMUState", "true"),
            ("canSerializeFMUState", "true"),
            ("providesDirectionalDerivatives", "false"),
            ("providesAdjointDerivatives", "false"),
            ("providesPerElementDependencies", "false"),
            ("canHandleVariableCommunicationStepSize", "true"),
            ("maxOutputDerivativeOrder", "0"),
            ("providesIntermediateUpdate", "false"),
            ("mightReturnEarlyFromDoStep", "false"),
            ("canReturnEarlyAfterIntermediateUpdate", "false"),
            ("hasEventMode", "false"),
            ("providesEvaluateDiscreteStates", "false"),
        ],
    );
    shared::units_categories_experiment(&mut w, info, for_fmi3);

    start(&mut w, "ModelVariables", &[]);
    let time_unit = info.units.iter().any(|u| u.name == "s");
    for v in view.iter() {
        let vr = v.vr.to_string();
        let description = for_fmi3(&v.description);
        let mut attrs = vec![("name", v.name.as_str()), ("valueReference", vr.as_str()), ("description", &description)];
        if v.kind == Kind::Time {
            attrs.extend([("causality", "independent"), ("variability", "continuous")]);
            if time_unit {
                attrs.push(("unit", "s"));
            }
            empty(&mut w, "Float64", &attrs);
            continue;
        }
        let row = &rows[v.rows[0] as usize];
        attrs.push(("causality", row.causality.xml()));
        attrs.push(("variability", row.variability.xml()));
        if row.causality == Causality::Output {
            attrs.push(("initial", "calculated"));
        }
        let (min, max) = (row.min.map(|x| format!("{x}")), row.max.map(|x| format!("{x}")));
        if let (Some(u), Type::Real) = (&row.unit, v.ty) {
            attrs.push(("unit", u.name));
            if let Some(d) = row.display {
                attrs.push(("displayUnit", d));
            }
        }
        if matches!(v.ty, Type::Real | Type::Integer) {
            if let Some(m) = &min {
                attrs.push(("min", m));
            }
            if let Some(m) = &max {
                attrs.push(("max", m));
            }
        }
        let start_v = start_of(&model, v);
        if let (Some(s), false) = (&start_v, v.ty == Type::String) {
            attrs.push(("start", s));
        }
        let element = xml_type(v.ty);
        let string_start = start_v.as_ref().filter(|_| v.ty == Type::String);
        if v.kind == Kind::Scalar && string_start.is_none() {
            empty(&mut w, element, &attrs);
            continue;
        }
        start(&mut w, element, &attrs);
        if v.kind == Kind::Array {
            empty(&mut w, "Dimension", &[("start", &v.rows.len().to_string())]);
        }
        if let Some(s) = string_start {
            // A String's start values are elements (one per array element; one here).
            empty(&mut w, "Start", &[("value", s)]);
        }
        end(&mut w, element);
    }
    end(&mut w, "ModelVariables");

    start(&mut w, "ModelStructure", &[]);
    let outputs: Vec<&Variable> = view
        .iter()
        .filter(|v| v.rows.first().is_some_and(|&r| rows[r as usize].causality == Causality::Output))
        .collect();
    for v in &outputs {
        let mut deps: Vec<u32> = v
            .rows
            .iter()
            .flat_map(|&r| rows[r as usize].depends_on.iter().flatten())
            .filter_map(|&input| view.of_row(input).map(|(vr, _)| vr))
            .collect();
        deps.sort_unstable();
        deps.dedup();
        let deps: Vec<String> = deps.iter().map(u32::to_string).collect();
        empty(&mut w, "Output", &[("valueReference", &v.vr.to_string()), ("dependencies", &deps.join(" "))]);
    }
    for v in &outputs {
        // At initialization the outputs also depend on the parameters: all knowns.
        empty(&mut w, "InitialUnknown", &[("valueReference", &v.vr.to_string())]);
    }
    end(&mut w, "ModelStructure");
    end(&mut w, "fmiModelDescription");
    shared::finish(w)
}

/// The instantiation token derived from the XML's content: the shared layer's content GUID
/// of the XML with the placeholder.
pub fn content_token<M: Model>() -> String {
    shared::guid_of(&model_description_with::<M>(shared::GUID_PLACEHOLDER))
}

/// The FMI 3.0 modelDescription.xml as generated from the table, with its content token.
pub fn model_description<M: Model>() -> String {
    model_description_with::<M>(&content_token::<M>())
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

/// documentation/index.html of the FMI 3.0 FMU: the model's own text, then its FMI 3.0
/// variables with value references, dimensions, units and start values.
pub fn documentation<M: Model>() -> String {
    let (info, rows) = (M::info(), M::variables());
    let view = View::new(rows);
    let model = M::new();
    let id = info.identifier;
    let mut h = format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{id}.fmu (FMI 3.0)</title>\n\
         <style>body{{font-family:sans-serif;max-width:70em;margin:2em auto}}table{{border-collapse:collapse}}td,th{{border:1px solid #ccc;padding:2px 6px;text-align:left}}code{{background:#f4f4f4}}</style></head><body>\n\
         <h1>{id}.fmu (FMI 3.0 Co-Simulation)</h1>\n"
    );
    h.push_str(&for_fmi3(info.documentation));
    h.push_str(
        "<h2>Variables</h2>\n<p>Arrays have one value reference; Get and Set take their elements in order.</p>\n",
    );
    h.push_str("<table><tr><th>name</th><th>vr</th><th>causality</th><th>type</th><th>dimension</th><th>unit</th><th>start</th><th>description</th></tr>\n");
    for v in view.iter() {
        let row = v.rows.first().map(|&r| &rows[r as usize]);
        let causality = row.map_or("independent", |r| r.causality.xml());
        let unit = row.and_then(|r| r.unit).map_or(if v.kind == Kind::Time { "s" } else { "" }, |u| u.name);
        let dim = if v.kind == Kind::Array { v.rows.len().to_string() } else { String::new() };
        h.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{causality}</td><td>{}</td><td>{dim}</td><td>{unit}</td><td>{}</td><td>{}</td></tr>\n",
            esc(&v.name),
            v.vr,
            xml_type(v.ty),
            esc(&start_of(&model, v).unwrap_or_default()),
            esc(&for_fmi3(&v.description))
        ));
    }
    h.push_str("</table>\n</body></html>\n");
    h
}
