//! SSP 1.0 text: `SystemStructure.ssd` from a [`Package`] and `.ssv` parameter sets.

use std::fmt::Write;

use contactline_engine::fmi::Value;

use super::model::{Package, RunSettings, TypeKind};
use super::xml::attr;
use super::{NS_OSP, NS_SSC, NS_SSD, NS_SSV, OSP_ANNOTATION, PARAMETER_SET, RUN_ANNOTATION};

/// A real as XML text: the shortest decimal that reads back to the same f64.
fn real(v: f64) -> String {
    format!("{v:?}")
}

fn run_annotation(run: &RunSettings, step: f64) -> String {
    format!(
        "      <cl:Run xmlns:cl=\"urn:contactline:ssp\" title=\"{}\" speedKmh=\"{}\" \
         stepSize=\"{}\" master=\"{}\" hold=\"{}\" analysisStart=\"{}\" analysisEnd=\"{}\" \
         filter=\"{}\"/>\n",
        attr(&run.title),
        real(run.speed_kmh),
        real(step),
        attr(&run.master),
        attr(&run.hold),
        real(run.analysis_start_m),
        real(run.analysis_end_m),
        attr(&run.filter),
    )
}

/// The `.ssd` text of `package` (components bind their `parameter_sources`).
pub fn ssd(package: &Package) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>");
    let _ = writeln!(
        s,
        "<ssd:SystemStructureDescription xmlns:ssd=\"{NS_SSD}\" xmlns:ssc=\"{NS_SSC}\" \
         xmlns:ssv=\"{NS_SSV}\" xmlns:osp=\"{NS_OSP}\" version=\"1.0\" name=\"{}\" \
         generationTool=\"contactline {}\">",
        attr(&package.name),
        env!("CARGO_PKG_VERSION")
    );
    let _ = writeln!(s, "  <ssd:System name=\"{}\">", attr(&package.system));
    let _ = writeln!(s, "    <ssd:Elements>");
    for c in &package.components {
        let _ = writeln!(
            s,
            "      <ssd:Component name=\"{}\" type=\"{}\" source=\"{}\" implementation=\"CoSimulation\">",
            attr(&c.name),
            super::FMU_TYPE,
            attr(&c.source)
        );
        if !c.connectors.is_empty() {
            let _ = writeln!(s, "        <ssd:Connectors>");
            for k in &c.connectors {
                let _ = write!(
                    s,
                    "          <ssd:Connector name=\"{}\" kind=\"{}\">",
                    attr(&k.name),
                    k.kind.as_str()
                );
                if let Some(t) = k.value_type {
                    match &k.unit {
                        Some(unit) => {
                            let _ = write!(s, "<ssc:{} unit=\"{}\"/>", t.as_str(), attr(unit));
                        }
                        None => {
                            let _ = write!(s, "<ssc:{}/>", t.as_str());
                        }
                    }
                }
                let _ = writeln!(s, "</ssd:Connector>");
            }
            let _ = writeln!(s, "        </ssd:Connectors>");
        }
        if !c.parameter_sources.is_empty() {
            let _ = writeln!(s, "        <ssd:ParameterBindings>");
            for source in &c.parameter_sources {
                let _ = writeln!(
                    s,
                    "          <ssd:ParameterBinding type=\"{}\" source=\"{}\"/>",
                    super::SSV_TYPE,
                    attr(source)
                );
            }
            let _ = writeln!(s, "        </ssd:ParameterBindings>");
        }
        let _ = writeln!(s, "      </ssd:Component>");
    }
    let _ = writeln!(s, "    </ssd:Elements>");
    let _ = writeln!(s, "    <ssd:Connections>");
    for c in &package.connections {
        let element = |name: &str, value: &Option<String>| match value {
            Some(v) => format!(" {name}=\"{}\"", attr(v)),
            None => String::new(),
        };
        let _ = writeln!(
            s,
            "      <ssd:Connection{} startConnector=\"{}\"{} endConnector=\"{}\"/>",
            element("startElement", &c.start_element),
            attr(&c.start_connector),
            element("endElement", &c.end_element),
            attr(&c.end_connector)
        );
    }
    let _ = writeln!(s, "    </ssd:Connections>");
    let _ = writeln!(s, "  </ssd:System>");
    let mut experiment = String::from("  <ssd:DefaultExperiment");
    if let Some(start) = package.start_time {
        let _ = write!(experiment, " startTime=\"{}\"", real(start));
    }
    if let Some(stop) = package.stop_time {
        let _ = write!(experiment, " stopTime=\"{}\"", real(stop));
    }
    match package.step_size {
        // SSP 1.0 has no step attribute: the step goes into the OSP annotation that libcosim
        // reads (our own annotation below repeats it).
        Some(step) => {
            let _ = writeln!(s, "{experiment}>");
            let _ = writeln!(s, "    <ssd:Annotations>");
            let _ = writeln!(s, "      <ssc:Annotation type=\"{OSP_ANNOTATION}\">");
            let _ = writeln!(
                s,
                "        <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize=\"{}\"/></osp:Algorithm>",
                real(step)
            );
            let _ = writeln!(s, "      </ssc:Annotation>");
            let _ = writeln!(s, "    </ssd:Annotations>");
            let _ = writeln!(s, "  </ssd:DefaultExperiment>");
        }
        None => {
            let _ = writeln!(s, "{experiment}/>");
        }
    }
    if let (Some(run), Some(step)) = (&package.run, package.step_size) {
        let _ = writeln!(s, "  <ssd:Annotations>");
        let _ = writeln!(s, "    <ssc:Annotation type=\"{RUN_ANNOTATION}\">");
        s.push_str(&run_annotation(run, step));
        let _ = writeln!(s, "    </ssc:Annotation>");
        let _ = writeln!(s, "  </ssd:Annotations>");
    }
    let _ = writeln!(s, "</ssd:SystemStructureDescription>");
    s
}

/// The `.ssv` text of one parameter set (named [`PARAMETER_SET`], the name Ecos selects sets
/// by; libcosim applies the first set of each component).
pub fn ssv(parameters: &[(String, Value)]) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>");
    let _ = writeln!(
        s,
        "<ssv:ParameterSet xmlns:ssv=\"{NS_SSV}\" version=\"1.0\" name=\"{PARAMETER_SET}\">"
    );
    let _ = writeln!(s, "  <ssv:Parameters>");
    for (name, value) in parameters {
        let text = match value {
            Value::Real(v) => real(*v),
            Value::Integer(v) => v.to_string(),
            Value::Bool(v) => v.to_string(),
            Value::Text(v) => attr(v),
        };
        let _ = writeln!(
            s,
            "    <ssv:Parameter name=\"{}\"><ssv:{} value=\"{text}\"/></ssv:Parameter>",
            attr(name),
            TypeKind::of(value).as_str()
        );
    }
    let _ = writeln!(s, "  </ssv:Parameters>");
    let _ = writeln!(s, "</ssv:ParameterSet>");
    s
}
