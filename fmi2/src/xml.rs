//! modelDescription.xml, written with quick-xml in the order of the FMI 2.0 schema, from the
//! model's variable tables (the parts FMI 3.0 shares are in [`fmi_core::xml`]).

use fmi_core::guid::guid;
use fmi_core::model::{Model, all_variables};
use fmi_core::xml::*;

/// `generationTool`: this layer and its version.
pub const GENERATION_TOOL: &str = concat!(
    "traction-drive-fmu fmi2 export layer ",
    env!("CARGO_PKG_VERSION"),
    " (Rust)"
);

/// The complete modelDescription.xml.
pub fn model_description<M: Model>() -> Result<String, String> {
    let info = &M::INFO;
    let mut w = begin::<M>(
        "2.0",
        "guid",
        guid::<M>(),
        GENERATION_TOOL,
        &[("numberOfEventIndicators", "0")],
    )?;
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

    units_categories_experiment::<M>(&mut w);

    let vars = all_variables::<M>();
    start(&mut w, "ModelVariables", &[]);
    for &(vr, v) in &vars {
        start(&mut w, "ScalarVariable", &variable_attributes(v, vr));
        let ta = value_attributes(v);
        empty(&mut w, v.kind.as_str(), &ta);
        end(&mut w, "ScalarVariable");
    }
    end(&mut w, "ModelVariables");

    let structure = fmi_core::structure::derive::<M>()?;
    start(&mut w, "ModelStructure", &[]);
    for (element, unknowns) in [
        ("Outputs", &structure.outputs),
        ("InitialUnknowns", &structure.initial_unknowns),
    ] {
        start(&mut w, element, &[]);
        for u in unknowns {
            let mut attrs = vec![("index", u.index.to_string())];
            attrs.extend(dependency_attributes(u, |d| d.to_string()));
            empty(&mut w, "Unknown", &attrs);
        }
        end(&mut w, element);
    }
    end(&mut w, "ModelStructure");
    end(&mut w, "fmiModelDescription");
    Ok(finish(w))
}
