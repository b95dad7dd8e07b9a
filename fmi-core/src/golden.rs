//! Checks that a generated file (a layer's modelDescription.xml, the documentation page)
//! equals the checked-in one under `modelDescription/` (golden files), and that every
//! parameter names its source. Each FMU crate calls these from a test; with `FMI_REGENERATE`
//! set they rewrite the files instead (`scripts/regen-model-description`).

use crate::model::{Model, all_variables};
use crate::variables::Causality;
use std::path::Path;

/// `path` against `generated`, or rewritten with it under `FMI_REGENERATE`.
pub fn check(path: &Path, generated: &str) -> Result<(), String> {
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

/// `<dir>/<modelIdentifier>.xml` against a layer's `model_description` and `.html` against
/// the documentation page with that layer's value references.
pub fn check_model_files<M: Model, V: crate::instance::Version>(
    dir: &Path,
    equations_html: &str,
    model_description: &str,
) -> Result<(), String> {
    let id = M::INFO.model_identifier;
    check(&dir.join(format!("{id}.xml")), model_description)?;
    check(
        &dir.join(format!("{id}.html")),
        &crate::doc::documentation_html::<M, V>(equations_html),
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
