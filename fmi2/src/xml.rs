//! modelDescription.xml, written with quick-xml in the order of the FMI 2.0 schema, from the
//! model's variable tables.

use crate::guid::guid;
use crate::logger::LOG_CATEGORIES;
use crate::model::Model;
use crate::units::{UNITS, unit};
use crate::variables::{Causality, Start, Variable};
use quick_xml::Writer;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};

type W = Writer<Vec<u8>>;

/// `generationTool`: this layer and its version.
pub const GENERATION_TOOL: &str = concat!(
    "traction-drive-fmu fmi2 export layer ",
    env!("CARGO_PKG_VERSION"),
    " (Rust)"
);

fn num(x: f64) -> String {
    format!("{x:?}")
}

fn empty(w: &mut W, name: &str, attrs: &[(&str, String)]) {
    let mut e = BytesStart::new(name);
    for (k, v) in attrs {
        e.push_attribute((*k, v.as_str()));
    }
    w.write_event(Event::Empty(e))
        .expect("writing to a Vec cannot fail");
}

fn start(w: &mut W, name: &str, attrs: &[(&str, String)]) {
    let mut e = BytesStart::new(name);
    for (k, v) in attrs {
        e.push_attribute((*k, v.as_str()));
    }
    w.write_event(Event::Start(e))
        .expect("writing to a Vec cannot fail");
}

fn end(w: &mut W, name: &str) {
    w.write_event(Event::End(BytesEnd::new(name)))
        .expect("writing to a Vec cannot fail");
}

/// All variables in ModelVariables order (Reals, then Integers, then Booleans) with their
/// value references.
pub fn all_variables<M: Model>() -> Vec<(u32, &'static Variable)> {
    [M::reals(), M::integers(), M::booleans()]
        .into_iter()
        .flat_map(|t| t.iter().enumerate().map(|(i, v)| (i as u32, v)))
        .collect()
}

/// Checks the declarations: known units and display units, unique names, start values
/// where the standard needs them.
pub fn check<M: Model>() -> Result<(), String> {
    let vars = all_variables::<M>();
    let mut names = std::collections::HashSet::new();
    for (_, v) in &vars {
        if !names.insert(v.name) {
            return Err(format!("variable '{}' is declared twice", v.name));
        }
        if v.description.trim().is_empty() {
            return Err(format!("variable '{}' has no description", v.name));
        }
        if let Some(u) = v.unit {
            let Some(def) = unit(u) else {
                return Err(format!("variable '{}' uses undeclared unit '{u}'", v.name));
            };
            if let Some(d) = v.display_unit {
                if !def.display.iter().any(|x| x.name == d) {
                    return Err(format!(
                        "variable '{}': '{d}' is not a display unit of '{u}'",
                        v.name
                    ));
                }
            }
        }
        let needs_start = matches!(v.causality, Causality::Parameter | Causality::Input);
        if needs_start == matches!(v.start, Start::None) {
            return Err(format!(
                "variable '{}': start value {}",
                v.name,
                if needs_start {
                    "missing"
                } else {
                    "not allowed"
                }
            ));
        }
    }
    Ok(())
}

/// The complete modelDescription.xml.
pub fn model_description<M: Model>() -> Result<String, String> {
    check::<M>()?;
    let info = &M::INFO;
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))
        .expect("writing to a Vec cannot fail");
    start(
        &mut w,
        "fmiModelDescription",
        &[
            ("fmiVersion", "2.0".into()),
            ("modelName", info.model_name.into()),
            ("guid", guid::<M>()),
            ("description", info.description.into()),
            ("author", info.author.into()),
            ("version", info.version.into()),
            ("copyright", info.copyright.into()),
            ("license", info.license.into()),
            ("generationTool", GENERATION_TOOL.into()),
            ("variableNamingConvention", "flat".into()),
            ("numberOfEventIndicators", "0".into()),
        ],
    );
    let t = |b: bool| if b { "true" } else { "false" }.to_string();
    empty(
        &mut w,
        "CoSimulation",
        &[
            ("modelIdentifier", info.model_identifier.into()),
            ("needsExecutionTool", t(false)),
            ("canHandleVariableCommunicationStepSize", t(true)),
            ("canInterpolateInputs", t(false)),
            ("maxOutputDerivativeOrder", "0".into()),
            ("canRunAsynchronuously", t(false)),
            ("canBeInstantiatedOnlyOncePerProcess", t(false)),
            ("canNotUseMemoryManagementFunctions", t(true)),
            ("canGetAndSetFMUstate", t(true)),
            ("canSerializeFMUstate", t(true)),
            ("providesDirectionalDerivative", t(false)),
        ],
    );

    let vars = all_variables::<M>();
    let used: Vec<&str> = UNITS
        .iter()
        .map(|u| u.name)
        .filter(|n| vars.iter().any(|(_, v)| v.unit == Some(*n)))
        .collect();
    start(&mut w, "UnitDefinitions", &[]);
    for name in used {
        let u = unit(name).expect("checked");
        start(&mut w, "Unit", &[("name", u.name.into())]);
        let labels = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];
        let mut attrs: Vec<(&str, String)> = labels
            .iter()
            .zip(u.base)
            .filter(|(_, e)| *e != 0)
            .map(|(l, e)| (*l, e.to_string()))
            .collect();
        if u.factor != 1.0 {
            attrs.push(("factor", num(u.factor)));
        }
        empty(&mut w, "BaseUnit", &attrs);
        for d in u.display {
            empty(
                &mut w,
                "DisplayUnit",
                &[
                    ("name", d.name.into()),
                    ("factor", num(d.factor)),
                    ("offset", num(d.offset)),
                ],
            );
        }
        end(&mut w, "Unit");
    }
    end(&mut w, "UnitDefinitions");

    start(&mut w, "LogCategories", &[]);
    for (name, description) in LOG_CATEGORIES {
        empty(
            &mut w,
            "Category",
            &[
                ("name", (*name).into()),
                ("description", (*description).into()),
            ],
        );
    }
    end(&mut w, "LogCategories");

    let de = &info.default_experiment;
    empty(
        &mut w,
        "DefaultExperiment",
        &[
            ("startTime", num(de.start_time)),
            ("stopTime", num(de.stop_time)),
            ("stepSize", num(de.step_size)),
        ],
    );

    start(&mut w, "ModelVariables", &[]);
    for (vr, v) in &vars {
        let mut attrs = vec![
            ("name", v.name.to_string()),
            ("valueReference", vr.to_string()),
            ("description", v.description.to_string()),
            ("causality", v.causality.as_str().into()),
            ("variability", v.variability.as_str().into()),
        ];
        if let Some(i) = v.initial {
            attrs.push(("initial", i.as_str().into()));
        }
        start(&mut w, "ScalarVariable", &attrs);
        let mut ta = Vec::new();
        if let Some(u) = v.unit {
            ta.push(("unit", u.to_string()));
        }
        if let Some(d) = v.display_unit {
            ta.push(("displayUnit", d.to_string()));
        }
        let bound = |x: f64| match v.kind {
            crate::Kind::Integer => format!("{}", x as i64),
            _ => num(x),
        };
        if let Some(m) = v.min {
            ta.push(("min", bound(m)));
        }
        if let Some(m) = v.max {
            ta.push(("max", bound(m)));
        }
        match v.start {
            Start::Real(x) => ta.push(("start", num(x))),
            Start::Integer(x) => ta.push(("start", x.to_string())),
            Start::Boolean(x) => ta.push(("start", x.to_string())),
            Start::None => {}
        }
        empty(&mut w, v.kind.as_str(), &ta);
        end(&mut w, "ScalarVariable");
    }
    end(&mut w, "ModelVariables");

    let structure = crate::structure::derive::<M>()?;
    start(&mut w, "ModelStructure", &[]);
    for (element, unknowns) in [
        ("Outputs", &structure.outputs),
        ("InitialUnknowns", &structure.initial_unknowns),
    ] {
        start(&mut w, element, &[]);
        for u in unknowns {
            let list = |f: &dyn Fn(usize) -> String| {
                u.dependencies
                    .iter()
                    .map(|&d| f(d))
                    .collect::<Vec<_>>()
                    .join(" ")
            };
            empty(
                &mut w,
                "Unknown",
                &[
                    ("index", u.index.to_string()),
                    ("dependencies", list(&|d| d.to_string())),
                    ("dependenciesKind", list(&|_| "dependent".into())),
                ],
            );
        }
        end(&mut w, element);
    }
    end(&mut w, "ModelStructure");
    end(&mut w, "fmiModelDescription");
    let mut s = String::from_utf8(w.into_inner()).expect("UTF-8");
    s.push('\n');
    Ok(s)
}
