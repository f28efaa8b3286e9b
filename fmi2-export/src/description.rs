//! modelDescription.xml, documentation/index.html and a Markdown variable list, all
//! generated from a model's table and [`Info`]; and the GUID derived from the XML's content.

use std::io::Cursor;

use quick_xml::Writer;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use sha2::{Digest, Sha256};

use crate::logger::CATEGORIES;
use crate::model::{Info, Model};
use crate::variables::{Causality, Type, Variable};

/// Stands in for the GUID while the GUID is computed from the rest of the XML.
pub const GUID_PLACEHOLDER: &str = "{GUID}";

/// Start value of a parameter or input as the XML writes it, read off a fresh model.
pub fn start_value<M: Model>(model: &M, v: &Variable<M::Key>) -> Option<String> {
    if v.causality == Causality::Output {
        return None;
    }
    match v.ty {
        Type::Real => model.get_real(v).map(|x| format!("{x}")),
        Type::Integer => model.get_integer(v).map(|x| x.to_string()),
        Type::Boolean => model.get_boolean(v).map(|b| b.to_string()),
        Type::String => model.get_string(v).map(|s| s.to_string_lossy().into_owned()),
    }
}

/// The XML writer of both versions' model descriptions (fmi3-export writes FMI 3.0's).
pub type W = Writer<Cursor<Vec<u8>>>;

/// A writer indenting by 2, after the XML declaration.
pub fn writer() -> W {
    let mut w = Writer::new_with_indent(Cursor::new(Vec::new()), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None))).expect("write to memory");
    w
}

/// The text written, with a final newline.
pub fn finish(w: W) -> String {
    let mut xml = String::from_utf8(w.into_inner().into_inner()).expect("UTF-8");
    xml.push('\n');
    xml
}

pub fn start(w: &mut W, name: &str, attrs: &[(&str, &str)]) {
    w.write_event(Event::Start(BytesStart::new(name).with_attributes(attrs.iter().copied()))).expect("write to memory");
}
pub fn empty(w: &mut W, name: &str, attrs: &[(&str, &str)]) {
    w.write_event(Event::Empty(BytesStart::new(name).with_attributes(attrs.iter().copied()))).expect("write to memory");
}
pub fn end(w: &mut W, name: &str) {
    w.write_event(Event::End(BytesEnd::new(name))).expect("write to memory");
}

/// Checks what the XML must not get wrong and the table could: unique names, value
/// references equal to row indices, every unit defined, outputs with dependencies on inputs.
pub fn check_table<M: Model>() -> Result<(), String> {
    let (info, vars) = (M::info(), M::variables());
    let mut names = std::collections::BTreeSet::new();
    for (i, v) in vars.iter().enumerate() {
        if !names.insert(v.name.as_str()) {
            return Err(format!("{}: the name {} is used twice", info.identifier, v.name));
        }
        if v.vr as usize != i {
            return Err(format!("{}: {} has value reference {} in row {i}", info.identifier, v.name, v.vr));
        }
        if let Some(u) = v.unit {
            if !info.units.iter().any(|d| d.name == u.name) {
                return Err(format!("{}: unit {} of {} is not in Info::units", info.identifier, u.name, v.name));
            }
            if let Some(d) = v.display {
                if !u.display.iter().any(|x| x.name == d) {
                    return Err(format!(
                        "{}: display unit {d} of {} is not one of {}'s",
                        info.identifier, v.name, u.name
                    ));
                }
            }
        } else if v.display.is_some() {
            return Err(format!("{}: {} has a display unit but no unit", info.identifier, v.name));
        }
        match (&v.depends_on, v.causality) {
            (Some(deps), Causality::Output) => {
                if let Some(d) =
                    deps.iter().find(|&&d| vars.get(d as usize).is_none_or(|x| x.causality != Causality::Input))
                {
                    return Err(format!("{}: {} depends on {d}, which is not an input", info.identifier, v.name));
                }
            }
            (None, Causality::Output) => {
                return Err(format!("{}: output {} has no dependencies", info.identifier, v.name));
            }
            (Some(_), _) => {
                return Err(format!("{}: {} is not an output but has dependencies", info.identifier, v.name));
            }
            (None, _) => {}
        }
    }
    Ok(())
}

/// modelDescription.xml with `guid` as the GUID.
fn model_description_with<M: Model>(guid: &str) -> String {
    let (info, vars): (&Info, _) = (M::info(), M::variables());
    let model = M::new();
    let mut w = writer();
    start(
        &mut w,
        "fmiModelDescription",
        &[
            ("fmiVersion", "2.0"),
            ("modelName", info.name),
            ("guid", guid),
            ("description", info.description),
            ("author", info.author),
            ("version", info.version),
            ("generationTool", &format!("cablecut fmu packager {}", env!("CARGO_PKG_VERSION"))),
            ("variableNamingConvention", "structured"),
            ("numberOfEventIndicators", "0"),
        ],
    );
    // Element order follows fmi2ModelDescription.xsd.
    empty(
        &mut w,
        "CoSimulation",
        &[
            ("modelIdentifier", info.identifier),
            ("needsExecutionTool", "false"),
            ("canHandleVariableCommunicationStepSize", "true"),
            ("canInterpolateInputs", "false"),
            ("maxOutputDerivativeOrder", "0"),
            ("canRunAsynchronuously", "false"),
            ("canBeInstantiatedOnlyOncePerProcess", "false"),
            ("canNotUseMemoryManagementFunctions", "true"),
            ("canGetAndSetFMUstate", "true"),
            ("canSerializeFMUstate", "true"),
            ("providesDirectionalDerivative", "false"),
        ],
    );

    units_categories_experiment(&mut w, info, |text| text.to_owned());

    start(&mut w, "ModelVariables", &[]);
    for v in vars {
        let vr = v.vr.to_string();
        let mut attrs =
            vec![("name", v.name.as_str()), ("valueReference", vr.as_str()), ("description", v.description.as_str())];
        attrs.push(("causality", v.causality.xml()));
        attrs.push(("variability", v.variability.xml()));
        if v.causality == Causality::Output {
            attrs.push(("initial", "calculated"));
        }
        start(&mut w, "ScalarVariable", &attrs);
        let start_v = start_value(&model, v);
        let (min, max) = (v.min.map(|x| format!("{x}")), v.max.map(|x| format!("{x}")));
        let mut inner: Vec<(&str, &str)> = Vec::new();
        if let Some(u) = &v.unit {
            inner.push(("unit", u.name));
        }
        if let Some(d) = v.display {
            inner.push(("displayUnit", d));
        }
        if let Some(m) = &min {
            inner.push(("min", m));
        }
        if let Some(m) = &max {
            inner.push(("max", m));
        }
        if let Some(s) = &start_v {
            inner.push(("start", s));
        }
        empty(&mut w, v.ty.xml(), &inner);
        end(&mut w, "ScalarVariable");
    }
    end(&mut w, "ModelVariables");

    start(&mut w, "ModelStructure", &[]);
    let outputs: Vec<(usize, &Variable<M::Key>)> =
        vars.iter().enumerate().filter(|(_, v)| v.causality == Causality::Output).collect();
    if !outputs.is_empty() {
        for list in ["Outputs", "InitialUnknowns"] {
            start(&mut w, list, &[]);
            for &(i, v) in &outputs {
                let index = (i + 1).to_string();
                if list == "Outputs" {
                    // 1-based indices of the inputs, which are their value references + 1.
                    let deps: Vec<String> =
                        v.depends_on.iter().flatten().map(|&vr| (vr as usize + 1).to_string()).collect();
                    empty(&mut w, "Unknown", &[("index", &index), ("dependencies", &deps.join(" "))]);
                } else {
                    // At initialization the outputs also depend on the parameters: all knowns.
                    empty(&mut w, "Unknown", &[("index", &index)]);
                }
            }
            end(&mut w, list);
        }
    }
    end(&mut w, "ModelStructure");
    end(&mut w, "fmiModelDescription");
    finish(w)
}

/// `<UnitDefinitions>`, `<LogCategories>` (each description through `text`) and
/// `<DefaultExperiment>`, which FMI 2.0 and 3.0 write alike, in schema order.
pub fn units_categories_experiment(w: &mut W, info: &Info, text: impl Fn(&str) -> String) {
    if !info.units.is_empty() {
        start(w, "UnitDefinitions", &[]);
        for unit in info.units {
            start(w, "Unit", &[("name", unit.name)]);
            let exps: Vec<(&str, String)> = unit.base.exponents().map(|(n, e)| (n, e.to_string())).collect();
            let attrs: Vec<(&str, &str)> = exps.iter().map(|(n, e)| (*n, e.as_str())).collect();
            empty(w, "BaseUnit", &attrs);
            for d in unit.display {
                empty(w, "DisplayUnit", &[("name", d.name), ("factor", &format!("{}", d.factor))]);
            }
            end(w, "Unit");
        }
        end(w, "UnitDefinitions");
    }

    start(w, "LogCategories", &[]);
    for (name, description) in CATEGORIES.iter().zip(info.log_categories) {
        empty(w, "Category", &[("name", name), ("description", &text(description))]);
    }
    end(w, "LogCategories");

    let e = info.experiment;
    empty(
        w,
        "DefaultExperiment",
        &[
            ("startTime", &format!("{}", e.start)),
            ("stopTime", &format!("{}", e.stop)),
            ("stepSize", &format!("{}", e.step)),
        ],
    );
}

/// The GUID derived from the XML's content: SHA-256 of the XML with the placeholder GUID.
pub fn content_guid<M: Model>() -> String {
    guid_of(&model_description_with::<M>(GUID_PLACEHOLDER))
}

/// The GUID of a text (SHA-256, its first 16 bytes in the 8-4-4-4-12 form).
pub fn guid_of(text: &str) -> String {
    let digest = Sha256::digest(text.as_bytes());
    let h: String = digest.iter().take(16).map(|b| format!("{b:02x}")).collect();
    format!("{{{}-{}-{}-{}-{}}}", &h[0..8], &h[8..12], &h[12..16], &h[16..20], &h[20..32])
}

/// modelDescription.xml as generated from the table, with its content-derived GUID.
pub fn model_description<M: Model>() -> String {
    model_description_with::<M>(&content_guid::<M>())
}

fn esc(s: &str) -> String {
    quick_xml::escape::escape(s).into_owned()
}

/// The unit column of the docs: "m (display mm)".
fn unit_text<K>(v: &Variable<K>) -> String {
    match (&v.unit, v.display) {
        (Some(u), Some(d)) => format!("{} (display {d})", u.name),
        (Some(u), None) => u.name.to_string(),
        _ => String::new(),
    }
}

/// documentation/index.html: the model's own text, then the variables with units and start
/// values.
pub fn documentation<M: Model>() -> String {
    let (info, vars) = (M::info(), M::variables());
    let model = M::new();
    let id = info.identifier;
    let mut h = String::new();
    h.push_str(&format!("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{id}.fmu</title>\n"));
    h.push_str("<style>body{font-family:sans-serif;max-width:70em;margin:2em auto}table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 6px;text-align:left}code{background:#f4f4f4}</style></head><body>\n");
    h.push_str(&format!("<h1>{id}.fmu</h1>\n"));
    h.push_str(info.documentation);
    h.push_str("<h2>Variables</h2>\n<table><tr><th>name</th><th>causality</th><th>variability</th><th>type</th><th>unit</th><th>start</th><th>description</th></tr>\n");
    for v in vars {
        let start = start_value(&model, v).unwrap_or_default();
        h.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            esc(&v.name),
            v.causality.xml(),
            v.variability.xml(),
            v.ty.xml(),
            esc(&unit_text(v)),
            esc(&start),
            esc(&v.description)
        ));
    }
    h.push_str("</table>\n</body></html>\n");
    h
}

/// The variables as a Markdown page (docs/variables.md of a repository), one table per
/// causality, generated like the XML so that it cannot drift from it.
pub fn variables_markdown<M: Model>() -> String {
    let (info, vars) = (M::info(), M::variables());
    let model = M::new();
    let cell = |s: &str| s.replace('|', "\\|");
    let mut md = format!(
        "# {id}.fmu variables\n\nGenerated from the variable table by `cargo run -p fmu -- --bless`; a test checks that this \
         file is current. Value references are the row numbers; units are SI, with the display unit the XML declares.\n",
        id = info.identifier
    );
    for (causality, title) in
        [(Causality::Parameter, "Parameters"), (Causality::Input, "Inputs"), (Causality::Output, "Outputs")]
    {
        let rows: Vec<&Variable<M::Key>> = vars.iter().filter(|v| v.causality == causality).collect();
        if rows.is_empty() {
            continue;
        }
        md.push_str(&format!("\n## {title}\n\n"));
        if causality == Causality::Output {
            md.push_str("| name | vr | type | unit | depends on | description |\n|---|---|---|---|---|---|\n");
        } else {
            md.push_str("| name | vr | type | variability | unit | start | range | description |\n|---|---|---|---|---|---|---|---|\n");
        }
        for v in rows {
            let range = match (v.min, v.max) {
                (None, None) => String::new(),
                (lo, hi) => {
                    format!("{} … {}", lo.map_or("".into(), |x| x.to_string()), hi.map_or("".into(), |x| x.to_string()))
                }
            };
            if causality == Causality::Output {
                let deps = v.depends_on.as_deref().unwrap_or_default();
                let inputs = vars.iter().filter(|x| x.causality == Causality::Input).count();
                let deps = match deps.len() {
                    0 => "none".to_string(),
                    n if n == inputs => "all inputs".to_string(),
                    _ => deps.iter().map(|&d| format!("`{}`", vars[d as usize].name)).collect::<Vec<_>>().join(", "),
                };
                md.push_str(&format!(
                    "| `{}` | {} | {} | {} | {} | {} |\n",
                    v.name,
                    v.vr,
                    v.ty.xml(),
                    unit_text(v),
                    deps,
                    cell(&v.description)
                ));
            } else {
                md.push_str(&format!(
                    "| `{}` | {} | {} | {} | {} | {} | {} | {} |\n",
                    v.name,
                    v.vr,
                    v.ty.xml(),
                    v.variability.xml(),
                    unit_text(v),
                    start_value(&model, v).unwrap_or_default(),
                    range,
                    cell(&v.description)
                ));
            }
        }
    }
    md
}
