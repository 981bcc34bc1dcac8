//! The `documentation/index.html` of an FMU, generated from its interface.

use antisway::fmi::{Causality, Interface, Kind};

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

fn start(kind: &Kind) -> String {
    match kind {
        Kind::Real { start, .. } => start.map(|v| v.to_string()),
        Kind::Integer { start, .. } => start.map(|v| v.to_string()),
        Kind::Boolean { start } => start.map(|v| v.to_string()),
        Kind::Enumeration {
            declared_type,
            start,
        } => start.map(|v| {
            let name = declared_type
                .items
                .get((v - 1) as usize)
                .map_or("?", |i| i.name);
            format!("{v} ({name})")
        }),
    }
    .unwrap_or_default()
}

fn unit(kind: &Kind) -> &'static str {
    match kind {
        Kind::Real { unit: Some(u), .. } => u.name,
        _ => "",
    }
}

/// Where the list of the archive's binaries starts and ends in the page.
const PLATFORMS_START: &str = "<ul id=\"platforms\">\n";
const PLATFORMS_END: &str = "</ul>\n";

/// The `<li>` lines of the binaries (archive paths such as `binaries/win64/X.dll`).
fn platform_items(binaries: &[String]) -> String {
    binaries
        .iter()
        .map(|b| {
            let platform = crate::platform::folder_of(b).unwrap_or("?");
            format!(
                "<li>{}: <code>{}</code></li>\n",
                escape(platform),
                escape(b)
            )
        })
        .collect()
}

/// `page` with its list of binaries replaced by `binaries`; `None` if the page has no
/// such list (it was not written by fmu-build).
pub fn with_binaries(page: &str, binaries: &[String]) -> Option<String> {
    let start = page.find(PLATFORMS_START)? + PLATFORMS_START.len();
    let end = start + page[start..].find(PLATFORMS_END)?;
    Some(format!(
        "{}{}{}",
        &page[..start],
        platform_items(binaries),
        &page[end..]
    ))
}

/// An HTML page of the `fmi_version` archive listing the model's platforms (the
/// `binaries` in the archive), variables and enumeration types.
pub fn html(interface: &Interface, fmi_version: &str, binaries: &[String]) -> String {
    let mut rows = String::new();
    for v in interface.variables {
        let causality = match v.causality {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculated parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        };
        rows.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{causality}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            escape(v.name),
            escape(&start(&v.kind)),
            escape(unit(&v.kind)),
            escape(v.description)
        ));
    }
    let mut types = String::new();
    for e in interface.enumerations {
        types.push_str(&format!("<h2>{}</h2>\n<ol>\n", escape(e.name)));
        for item in e.items {
            types.push_str(&format!(
                "<li><code>{}</code>: {}</li>\n",
                escape(item.name),
                escape(item.description)
            ));
        }
        types.push_str("</ol>\n");
    }
    format!(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{id}</title></head><body>\n\
         <h1>{id}</h1>\n<p>{description}</p>\n<p>{fmi_version} co-simulation FMU.</p>\n\
         <h2>Platforms</h2>\n<p>This archive carries a library for each of these platforms:</p>\n\
         {PLATFORMS_START}{platforms}{PLATFORMS_END}\
         <p>A platform not listed here, such as darwin64 (macOS), is added by building the FMU there \
         (on a Mac: <code>cargo run -p fmu-build --release -- --platforms darwin64</code>) \
         and joining the archives with <code>fmu-build merge {id}.fmu mac/{id}.fmu -o {id}.fmu</code>.</p>\n\
         <h2>Variables</h2>\n\
         <table border=\"1\"><tr><th>name</th><th>causality</th><th>start</th><th>unit</th><th>description</th></tr>\n{rows}</table>\n{types}</body></html>\n",
        id = escape(interface.model_identifier),
        description = escape(interface.description),
        platforms = platform_items(binaries),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use antisway::fmi::Model;
    use antisway::fmus::motion_profile::MotionProfile;

    #[test]
    fn the_list_of_binaries_is_written_and_can_be_replaced() {
        let one = ["binaries/linux64/MotionProfile.so".to_string()];
        let page = html(MotionProfile::INTERFACE, "FMI 2.0", &one);
        assert!(page.contains("<li>linux64: <code>binaries/linux64/MotionProfile.so</code></li>"));
        let two = [
            one[0].clone(),
            "binaries/win64/MotionProfile.dll".to_string(),
        ];
        let merged = with_binaries(&page, &two).unwrap();
        assert_eq!(merged, html(MotionProfile::INTERFACE, "FMI 2.0", &two));
        assert_eq!(with_binaries("<html></html>", &two), None);
    }
}
