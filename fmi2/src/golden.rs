//! Checks that the generated modelDescription.xml and documentation page of a model equal
//! the checked-in files under `modelDescription/` (golden files), and that every parameter
//! names its source. Each FMU crate calls these from a test; with `FMI_REGENERATE` set they
//! rewrite the files instead (`scripts/regen-model-description`).

use crate::model::Model;
use crate::variables::Causality;
use crate::xml::all_variables;
use std::path::Path;

fn check(path: &Path, generated: &str) -> Result<(), String> {
    if std::env::var_os("FMI_REGENERATE").is_some() {
        std::fs::write(path, generated)
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    let on_disk = std::fs::read_to_string(path).unwrap_or_default();
    if on_disk == generated {
        Ok(())
    } else {
        Err(format!(
            "{} is out of date with the variable table: run scripts/regen-model-description",
            path.display()
        ))
    }
}

/// `<dir>/<modelIdentifier>.xml` and `.html` against the generated ones.
pub fn check_model_files<M: Model>(dir: &Path, equations_html: &str) -> Result<(), String> {
    let id = M::INFO.model_identifier;
    check(
        &dir.join(format!("{id}.xml")),
        &crate::xml::model_description::<M>()?,
    )?;
    check(
        &dir.join(format!("{id}.html")),
        &crate::doc::documentation_html::<M>(equations_html),
    )
}

/// Every parameter's description carries a source tag (\[P\], \[S\], \[M\] or \[E\]).
pub fn check_parameter_sources<M: Model>() -> Result<(), String> {
    for (_, v) in all_variables::<M>() {
        if v.causality == Causality::Parameter
            && !["[P]", "[S]", "[M]", "[E]"]
                .iter()
                .any(|t| v.description.contains(t))
        {
            return Err(format!("parameter {} has no source tag", v.name));
        }
    }
    Ok(())
}
