//! The scenario's system as an SSP 1.0 file (`.ssp`: a zip with SystemStructure.ssd and the
//! FMUs under `resources/`), so that SSP-capable tools can load the same coupling. Parameter
//! overrides, phases and recording are the scenario's own and not part of the SSD.

use crate::error::{Error, Result};
use crate::md::ModelDescription;
use crate::scenario::{Scenario, split_ref};
use quick_xml::Writer;
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use std::collections::BTreeMap;
use std::io::Write;
use std::path::Path;

fn io(e: impl std::fmt::Display) -> Error {
    Error::Io(format!("ssp: {e}"))
}

/// Writes `out` for the scenario; `mds` maps the scenario's FMU keys to model descriptions.
pub fn write(
    scenario: &Scenario,
    mds: &BTreeMap<String, ModelDescription>,
    out: &Path,
) -> Result<()> {
    let mut connectors: BTreeMap<String, Vec<(String, &'static str)>> = BTreeMap::new();
    let mut connections = Vec::new();
    for c in &scenario.connections {
        let (l, r) = c
            .split_once("->")
            .ok_or_else(|| io(format!("connection '{c}'")))?;
        let (a, b) = (
            split_ref(l).ok_or_else(|| io(l))?,
            split_ref(r).ok_or_else(|| io(r))?,
        );
        connectors
            .entry(a.0.to_string())
            .or_default()
            .push((a.1.to_string(), "output"));
        connectors
            .entry(b.0.to_string())
            .or_default()
            .push((b.1.to_string(), "input"));
        connections.push((a, b));
    }
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    let ev = |w: &mut Writer<Vec<u8>>, e: Event| w.write_event(e).map_err(io);
    ev(
        &mut w,
        Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)),
    )?;
    let mut root = BytesStart::new("ssd:SystemStructureDescription");
    root.push_attribute((
        "xmlns:ssd",
        "http://ssp-standard.org/SSP1/SystemStructureDescription",
    ));
    root.push_attribute((
        "xmlns:ssc",
        "http://ssp-standard.org/SSP1/SystemStructureCommon",
    ));
    root.push_attribute(("version", "1.0"));
    root.push_attribute(("name", "cosim"));
    ev(&mut w, Event::Start(root))?;
    let mut sys = BytesStart::new("ssd:System");
    sys.push_attribute(("name", "root"));
    ev(&mut w, Event::Start(sys))?;
    ev(&mut w, Event::Start(BytesStart::new("ssd:Elements")))?;
    for inst in &scenario.instances {
        let md = mds
            .get(&inst.fmu)
            .ok_or_else(|| io(format!("unknown fmu '{}'", inst.fmu)))?;
        let mut comp = BytesStart::new("ssd:Component");
        comp.push_attribute(("name", inst.name.as_str()));
        comp.push_attribute(("type", "application/x-fmu-sharedlibrary"));
        let source = format!("resources/{}.fmu", inst.fmu);
        comp.push_attribute(("source", source.as_str()));
        ev(&mut w, Event::Start(comp))?;
        ev(&mut w, Event::Start(BytesStart::new("ssd:Connectors")))?;
        let mut seen = Vec::new();
        for (name, kind) in connectors.get(&inst.name).into_iter().flatten() {
            if seen.contains(name) {
                continue;
            }
            seen.push(name.clone());
            if md.variable(name).is_none() {
                return Err(io(format!("'{}' has no variable '{name}'", inst.name)));
            }
            let mut c = BytesStart::new("ssd:Connector");
            c.push_attribute(("name", name.as_str()));
            c.push_attribute(("kind", *kind));
            ev(&mut w, Event::Start(c))?;
            ev(&mut w, Event::Empty(BytesStart::new("ssc:Real")))?;
            ev(&mut w, Event::End(BytesEnd::new("ssd:Connector")))?;
        }
        ev(&mut w, Event::End(BytesEnd::new("ssd:Connectors")))?;
        ev(&mut w, Event::End(BytesEnd::new("ssd:Component")))?;
    }
    ev(&mut w, Event::End(BytesEnd::new("ssd:Elements")))?;
    ev(&mut w, Event::Start(BytesStart::new("ssd:Connections")))?;
    for ((ai, av), (bi, bv)) in &connections {
        let mut c = BytesStart::new("ssd:Connection");
        c.push_attribute(("startElement", *ai));
        c.push_attribute(("startConnector", *av));
        c.push_attribute(("endElement", *bi));
        c.push_attribute(("endConnector", *bv));
        ev(&mut w, Event::Empty(c))?;
    }
    ev(&mut w, Event::End(BytesEnd::new("ssd:Connections")))?;
    ev(&mut w, Event::End(BytesEnd::new("ssd:System")))?;
    ev(
        &mut w,
        Event::End(BytesEnd::new("ssd:SystemStructureDescription")),
    )?;
    let ssd = w.into_inner();

    let file = std::fs::File::create(out)
        .map_err(|e| io(format!("cannot create {}: {e}", out.display())))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    zip.start_file("SystemStructure.ssd", opts).map_err(io)?;
    zip.write_all(&ssd).map_err(io)?;
    for (key, path) in &scenario.fmus {
        let bytes =
            std::fs::read(path).map_err(|e| io(format!("cannot read {}: {e}", path.display())))?;
        zip.start_file(format!("resources/{key}.fmu"), opts)
            .map_err(io)?;
        zip.write_all(&bytes).map_err(io)?;
    }
    zip.finish().map_err(io)?;
    Ok(())
}
