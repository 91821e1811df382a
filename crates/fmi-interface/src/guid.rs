//! The GUID of a model description, derived from its content.
//!
//! `modelDescription/<Model>.xml` is written without a `guid` attribute. Both the library's
//! `build.rs` (which compiles the GUID into the binary that `fmi2Instantiate` checks) and
//! `cargo xtask dist` (which writes the XML into the `.fmu`) call [`stamp`], so the two can
//! never disagree, and nobody has to remember to change a GUID by hand: it changes exactly
//! when the description changes.
//!
//! What is hashed is a canonical form of the document, not its bytes: element names with
//! their attributes sorted by name, and non-blank text, in document order. Comments,
//! indentation, attribute order and the XML declaration do not change the GUID; any change
//! to a variable, a unit, a default or a description does.

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;
use sha2::{Digest, Sha256};

/// The root element that carries the GUID.
const ROOT: &str = "fmiModelDescription";

/// Derives the GUID of `xml` and returns it with the document that carries it: `xml` with
/// ` guid="{...}"` inserted as the root element's first attribute, every other byte as it was.
///
/// Fails if the document does not parse, has no `<fmiModelDescription>` root, or already
/// has a `guid` attribute (a hand-written GUID would defeat the derivation).
pub fn stamp(xml: &str) -> Result<(String, String), String> {
    let digest = canonical_digest(xml)?;
    let guid = format_guid(&digest);
    let insert_at = root_name_end(xml)?;
    let mut stamped = String::with_capacity(xml.len() + 48);
    stamped.push_str(&xml[..insert_at]);
    stamped.push_str(&format!(" guid=\"{guid}\""));
    stamped.push_str(&xml[insert_at..]);
    Ok((guid, stamped))
}

/// The FMI 3.0 `instantiationToken` of the FMU generated from source description `xml`:
/// derived like the GUID, from the same canonical form, with a domain tag so that the two
/// differ (an FMI 2.0 instance and an FMI 3.0 instance of one model have different
/// identities, and their FMU states cannot be mistaken for each other).
pub fn instantiation_token(xml: &str) -> Result<String, String> {
    let digest = canonical_digest(xml)?;
    let mut hasher = Sha256::new();
    field(&mut hasher, b"fmi3", &digest);
    Ok(format_guid(&hasher.finalize().into()))
}

/// SHA-256 of the canonical form (see the module documentation).
fn canonical_digest(xml: &str) -> Result<[u8; 32], String> {
    let mut reader = Reader::from_str(xml);
    reader.config_mut().trim_text(true);
    let mut hasher = Sha256::new();
    let mut saw_root = false;
    loop {
        let event = reader
            .read_event()
            .map_err(|e| format!("XML error at byte {}: {e}", reader.buffer_position()))?;
        match event {
            Event::Start(ref e) | Event::Empty(ref e) => {
                let name = String::from_utf8_lossy(e.name().as_ref()).into_owned();
                if !saw_root {
                    if name != ROOT {
                        return Err(format!("the root element is <{name}>, expected <{ROOT}>"));
                    }
                    saw_root = true;
                }
                let attributes = sorted_attributes(e)?;
                if name == ROOT && attributes.iter().any(|(key, _)| key == "guid") {
                    return Err(
                        "<fmiModelDescription> has a guid attribute; remove it: the GUID is \
                         derived from the content when the library and the FMUs are built"
                            .into(),
                    );
                }
                // Length-prefixed fields: no two different documents share a byte stream.
                field(&mut hasher, b"<", name.as_bytes());
                for (key, value) in &attributes {
                    field(&mut hasher, b"@", key.as_bytes());
                    field(&mut hasher, b"=", value.as_bytes());
                }
                // `<a/>` and `<a></a>` hash alike: an empty element has no End event.
                if matches!(event, Event::Empty(_)) {
                    field(&mut hasher, b">", name.as_bytes());
                }
            }
            Event::End(e) => field(&mut hasher, b">", e.name().as_ref()),
            Event::Text(t) => {
                let text = t
                    .unescape()
                    .map_err(|e| format!("XML text error: {e}"))?
                    .into_owned();
                if !text.trim().is_empty() {
                    field(&mut hasher, b"#", text.trim().as_bytes());
                }
            }
            Event::CData(c) => field(&mut hasher, b"#", c.as_ref()),
            Event::Eof => break,
            // Declaration, comments, processing instructions, doctype: not content.
            _ => {}
        }
    }
    if !saw_root {
        return Err(format!("no <{ROOT}> element"));
    }
    Ok(hasher.finalize().into())
}

fn field(hasher: &mut Sha256, tag: &[u8], bytes: &[u8]) {
    hasher.update(tag);
    hasher.update((bytes.len() as u64).to_le_bytes());
    hasher.update(bytes);
}

fn sorted_attributes(e: &BytesStart) -> Result<Vec<(String, String)>, String> {
    let mut out = Vec::new();
    for attribute in e.attributes() {
        let attribute = attribute.map_err(|err| format!("attribute error: {err}"))?;
        let key = String::from_utf8_lossy(attribute.key.as_ref()).into_owned();
        let value = attribute
            .unescape_value()
            .map_err(|err| format!("attribute {key}: {err}"))?
            .into_owned();
        out.push((key, value));
    }
    out.sort();
    Ok(out)
}

/// A braced RFC 9562 UUID from the first 16 bytes of the digest, marked as version 8
/// (custom: derived by this crate) with the RFC variant bits.
fn format_guid(digest: &[u8; 32]) -> String {
    let mut b = [0u8; 16];
    b.copy_from_slice(&digest[..16]);
    b[6] = (b[6] & 0x0f) | 0x80;
    b[8] = (b[8] & 0x3f) | 0x80;
    let hex: String = b.iter().map(|byte| format!("{byte:02x}")).collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

/// Byte offset just after `<fmiModelDescription` in the text.
fn root_name_end(xml: &str) -> Result<usize, String> {
    let needle = format!("<{ROOT}");
    let mut from = 0;
    while let Some(pos) = xml[from..].find(&needle) {
        let start = from + pos;
        let end = start + needle.len();
        // Not inside a comment, and followed by whitespace, '>' or '/'.
        let in_comment = xml[..start]
            .rfind("<!--")
            .is_some_and(|open| xml[open..start].find("-->").is_none());
        let boundary = xml[end..]
            .chars()
            .next()
            .is_some_and(|c| c.is_whitespace() || c == '>' || c == '/');
        if !in_comment && boundary {
            return Ok(end);
        }
        from = end;
    }
    Err(format!("no <{ROOT}> start tag"))
}

#[cfg(test)]
mod tests {
    use super::*;

    const DOC: &str = r#"<?xml version="1.0"?>
<!-- <fmiModelDescription in a comment> -->
<fmiModelDescription fmiVersion="2.0" modelName="M">
  <CoSimulation modelIdentifier="M"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="1" causality="output"><Real/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>
"#;

    #[test]
    fn inserts_the_guid_into_the_root_tag_only() {
        let (guid, stamped) = stamp(DOC).expect("stamps");
        assert_eq!(guid.len(), 38, "{guid}");
        assert!(guid.starts_with('{') && guid.ends_with('}'));
        assert_eq!(&guid[15..16], "8", "version nibble: {guid}");
        assert!(stamped.contains(&format!("<fmiModelDescription guid=\"{guid}\" fmiVersion")));
        assert!(stamped.contains("<!-- <fmiModelDescription in a comment> -->"));
        assert_eq!(stamped.len(), DOC.len() + guid.len() + 8);
    }

    #[test]
    fn layout_does_not_change_the_guid_content_does() {
        let (guid, _) = stamp(DOC).unwrap();
        let relaid = DOC
            .replace("<Real/>", "<Real></Real>")
            .replace(
                "fmiVersion=\"2.0\" modelName=\"M\"",
                "modelName=\"M\"\n   fmiVersion=\"2.0\"",
            )
            .replace("<!-- <fmiModelDescription in a comment> -->", "");
        assert_eq!(stamp(&relaid).unwrap().0, guid);
        let changed = DOC.replace("causality=\"output\"", "causality=\"input\"");
        assert_ne!(stamp(&changed).unwrap().0, guid);
        let renamed = DOC.replace("name=\"x\"", "name=\"y\"");
        assert_ne!(stamp(&renamed).unwrap().0, guid);
    }

    #[test]
    fn refuses_a_hand_written_guid() {
        let doc = DOC.replace("modelName=\"M\"", "modelName=\"M\" guid=\"{1}\"");
        let err = stamp(&doc).unwrap_err();
        assert!(err.contains("remove it"), "{err}");
    }

    #[test]
    fn refuses_other_roots() {
        assert!(stamp("<fmiModelDescriptionX/>").is_err());
        assert!(stamp("<other/>").is_err());
    }
}
