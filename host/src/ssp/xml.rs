//! A small element tree for the SSP files: elements named by (namespace URI, local name), so
//! the prefixes a tool chose do not matter, with their unqualified attributes. Text content is
//! not kept (SSP 1.0 puts everything this host reads into attributes).

use quick_xml::events::{BytesStart, Event};
use quick_xml::name::ResolveResult;
use quick_xml::reader::NsReader;
use quick_xml::{XmlVersion, escape};

/// Deepest nesting accepted (SSP files are a handful of levels deep).
const MAX_DEPTH: usize = 64;

/// One element.
#[derive(Debug, Clone, PartialEq)]
pub struct Element {
    /// Namespace URI ("" when unbound).
    pub namespace: String,
    /// Local name.
    pub name: String,
    /// Unqualified attributes in document order (namespace declarations left out).
    pub attributes: Vec<(String, String)>,
    /// Child elements in document order.
    pub children: Vec<Element>,
}

impl Element {
    /// The attribute `name`, if present.
    pub fn attribute(&self, name: &str) -> Option<&str> {
        self.attributes
            .iter()
            .find(|(k, _)| k == name)
            .map(|(_, v)| v.as_str())
    }

    /// Whether this element is `name` in `namespace`.
    pub fn is(&self, namespace: &str, name: &str) -> bool {
        self.namespace == namespace && self.name == name
    }

    /// The children named `name` in `namespace`.
    pub fn children_named<'a>(
        &'a self,
        namespace: &'a str,
        name: &'a str,
    ) -> impl Iterator<Item = &'a Element> + 'a {
        self.children.iter().filter(move |c| c.is(namespace, name))
    }

    /// The first child named `name` in `namespace`.
    pub fn child(&self, namespace: &str, name: &str) -> Option<&Element> {
        self.children.iter().find(|c| c.is(namespace, name))
    }
}

fn namespace_of(resolved: &ResolveResult<'_>, qualified: &str) -> Result<String, String> {
    match resolved {
        ResolveResult::Bound(ns) => Ok(AsRef::<str>::as_ref(ns).to_string()),
        ResolveResult::Unbound => Ok(String::new()),
        ResolveResult::Unknown(prefix) => Err(format!(
            "element <{qualified}> uses the undeclared namespace prefix '{prefix}'"
        )),
    }
}

fn element(resolved: &ResolveResult<'_>, start: &BytesStart<'_>) -> Result<Element, String> {
    let qualified = AsRef::<str>::as_ref(&start.name()).to_string();
    let namespace = namespace_of(resolved, &qualified)?;
    let name = AsRef::<str>::as_ref(&start.local_name()).to_string();
    let mut attributes = Vec::new();
    for attribute in start.attributes() {
        let attribute = attribute.map_err(|e| format!("element <{qualified}>: {e}"))?;
        let key = AsRef::<str>::as_ref(&attribute.key).to_string();
        if key == "xmlns" || key.starts_with("xmlns:") || key.contains(':') {
            // Namespace declarations and qualified attributes (xsi:schemaLocation) are not
            // SSP content.
            continue;
        }
        let value = attribute
            .normalized_value(XmlVersion::Implicit1_0)
            .map_err(|e| format!("element <{qualified}> attribute '{key}': {e}"))?
            .into_owned();
        if attributes.iter().any(|(k, _)| *k == key) {
            return Err(format!("element <{qualified}> repeats attribute '{key}'"));
        }
        attributes.push((key, value));
    }
    Ok(Element {
        namespace,
        name,
        attributes,
        children: Vec::new(),
    })
}

/// Parses `text` into its root element.
///
/// # Errors
/// A message naming the malformed part.
pub fn parse(text: &str) -> Result<Element, String> {
    let mut reader = NsReader::from_str(text);
    reader.config_mut().trim_text(true);
    let mut stack: Vec<Element> = Vec::new();
    let mut root = None;
    loop {
        let position = reader.buffer_position();
        let (resolved, event) = reader
            .read_resolved_event()
            .map_err(|e| format!("malformed XML at byte {position}: {e}"))?;
        match event {
            Event::Start(start) => {
                if root.is_some() {
                    return Err("content after the root element".into());
                }
                if stack.len() >= MAX_DEPTH {
                    return Err(format!("elements nested deeper than {MAX_DEPTH} levels"));
                }
                stack.push(element(&resolved, &start)?);
            }
            Event::Empty(start) => {
                let e = element(&resolved, &start)?;
                match stack.last_mut() {
                    Some(parent) => parent.children.push(e),
                    None if root.is_none() => root = Some(e),
                    None => return Err("content after the root element".into()),
                }
            }
            Event::End(_) => {
                let done = stack.pop().ok_or("unbalanced end tag")?;
                match stack.last_mut() {
                    Some(parent) => parent.children.push(done),
                    None => root = Some(done),
                }
            }
            Event::Eof => break,
            _ => {}
        }
    }
    if !stack.is_empty() {
        return Err("the document ends inside an element".into());
    }
    root.ok_or_else(|| "no root element".to_string())
}

/// `text` escaped for an attribute value in double quotes.
pub fn attr(text: &str) -> String {
    escape::escape(text).into_owned()
}
