//! `fmu-build merge`: one FMU with the binaries of several builds of the same FMU (for
//! example a darwin64 build made on a Mac joined to the linux64 + win64 build made here).

use crate::archive::{self, Entry};
use crate::documentation;
use crate::platform::folder_of;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

const MODEL_DESCRIPTION: &str = "modelDescription.xml";
const DOCUMENTATION: &str = "documentation/index.html";

/// One input archive, read whole.
pub struct Input {
    /// How the input is named in messages (its path).
    pub label: String,
    /// Its files.
    pub entries: Vec<Entry>,
}

impl Input {
    /// Read the archive at `path`.
    pub fn read(path: &Path) -> Result<Self, String> {
        Ok(Self {
            label: path.display().to_string(),
            entries: archive::read(path)?,
        })
    }

    /// The model description, or why the input is no FMU.
    fn description(&self) -> Result<&Entry, String> {
        self.entries
            .iter()
            .find(|e| e.name() == MODEL_DESCRIPTION)
            .ok_or_else(|| {
                format!(
                    "{} has no {MODEL_DESCRIPTION}: it is not an FMU",
                    self.label
                )
            })
    }
}

/// Where two byte strings first differ, for a message.
fn first_difference(a: &[u8], b: &[u8]) -> usize {
    a.iter().zip(b).take_while(|(x, y)| x == y).count()
}

/// The GUID attribute of a model description, for a message.
fn guid(description: &[u8]) -> &str {
    let text = std::str::from_utf8(description).unwrap_or("");
    text.split_once("guid=\"")
        .and_then(|(_, rest)| rest.split_once('"'))
        .map_or("(none)", |(g, _)| g)
}

/// The files of one FMU holding every input's binaries.
///
/// Refused, with a message naming the inputs: fewer than two inputs, an input without a
/// model description, model descriptions that differ in any byte, a platform carried by
/// two inputs, and any other file present in two inputs with different contents (the
/// documentation is compared without its list of binaries, which the result rewrites).
pub fn merge(inputs: &[Input]) -> Result<Vec<Entry>, String> {
    let [first, rest @ ..] = inputs else {
        return Err(format!("merge needs at least two FMUs\n{USAGE}"));
    };
    if rest.is_empty() {
        return Err(format!("merge needs at least two FMUs\n{USAGE}"));
    }
    let reference = first.description()?;
    for input in rest {
        let other = input.description()?;
        if other.bytes() != reference.bytes() {
            return Err(format!(
                "{} and {} are not builds of the same FMU: their {MODEL_DESCRIPTION} differ \
                 from byte {} on (GUID {} and {}); merge joins binaries of one model description only",
                first.label,
                input.label,
                first_difference(reference.bytes(), other.bytes()),
                guid(reference.bytes()),
                guid(other.bytes()),
            ));
        }
    }

    let mut binaries: BTreeMap<String, (&str, &Entry)> = BTreeMap::new();
    let mut platform_source: BTreeMap<&str, usize> = BTreeMap::new();
    let mut others: BTreeMap<&str, (&str, &Entry)> = BTreeMap::new();
    for (index, input) in inputs.iter().enumerate() {
        let mut platforms_here = Vec::new();
        let mut names = std::collections::BTreeSet::new();
        for entry in &input.entries {
            if !names.insert(entry.name()) {
                return Err(format!(
                    "{} holds {} twice: it is not a well-formed FMU",
                    input.label,
                    entry.name()
                ));
            }
            if entry.name() == MODEL_DESCRIPTION {
                continue;
            }
            if let Some(platform) = folder_of(entry.name()) {
                if let Some(&earlier) = platform_source.get(platform) {
                    return Err(format!(
                        "platform {platform} is in both {} and {}: merge takes each platform \
                         from one input only",
                        inputs[earlier].label, input.label
                    ));
                }
                platforms_here.push(platform);
                binaries.insert(entry.name().to_string(), (&input.label, entry));
                continue;
            }
            match others.get(entry.name()) {
                Some((earlier, kept)) if !same_other_file(kept, entry) => {
                    return Err(format!(
                        "{} differs between {earlier} and {}: merge joins builds of the same FMU only",
                        entry.name(),
                        input.label
                    ));
                }
                Some(_) => {}
                None => {
                    others.insert(entry.name(), (&input.label, entry));
                }
            }
        }
        for platform in platforms_here {
            platform_source.insert(platform, index);
        }
    }

    let binary_names: Vec<String> = binaries.keys().cloned().collect();
    let mut merged = vec![reference.clone()];
    merged.extend(binaries.values().map(|(_, e)| (*e).clone()));
    for (name, (_, entry)) in others {
        if name == DOCUMENTATION {
            let page = String::from_utf8_lossy(entry.bytes());
            if let Some(page) = documentation::with_binaries(&page, &binary_names) {
                merged.push(Entry::new(name, page.into_bytes()));
                continue;
            }
        }
        merged.push(entry.clone());
    }
    Ok(merged)
}

/// Whether two files of the same name agree (documentation pages up to their list of
/// binaries).
fn same_other_file(a: &Entry, b: &Entry) -> bool {
    if a.name() == DOCUMENTATION {
        let without = |e: &Entry| {
            let page = String::from_utf8_lossy(e.bytes()).into_owned();
            documentation::with_binaries(&page, &[]).unwrap_or(page)
        };
        return without(a) == without(b);
    }
    a.bytes() == b.bytes()
}

/// `fmu-build merge A.fmu B.fmu ... -o OUT.fmu`.
pub fn run(args: &[&str]) -> Result<(), String> {
    let mut inputs = Vec::new();
    let mut output = None;
    let mut args = args.iter();
    while let Some(arg) = args.next() {
        match *arg {
            "-o" | "--output" => {
                output = Some(PathBuf::from(
                    args.next().ok_or("-o needs the path of the merged FMU")?,
                ));
            }
            other if other.starts_with('-') => {
                return Err(format!("merge: unknown option '{other}'\n{USAGE}"));
            }
            path => inputs.push(PathBuf::from(path)),
        }
    }
    let output =
        output.ok_or_else(|| format!("merge: say where to write the result with -o\n{USAGE}"))?;
    let inputs: Vec<Input> = inputs
        .iter()
        .map(|p| Input::read(p))
        .collect::<Result<_, _>>()?;
    let merged = merge(&inputs)?;
    archive::write(&output, &merged)
        .map_err(|e| format!("cannot write {}: {e}", output.display()))?;
    let platforms: Vec<_> = merged.iter().filter_map(|e| folder_of(e.name())).collect();
    println!(
        "Merged {} FMUs into {}: platforms {}",
        inputs.len(),
        output.display(),
        platforms.join(", ")
    );
    Ok(())
}

/// How to call merge.
pub const USAGE: &str = "usage: fmu-build merge A.fmu B.fmu ... -o OUT.fmu";

#[cfg(test)]
mod tests {
    use super::*;

    fn fmu(label: &str, description: &str, files: &[(&str, &str)]) -> Input {
        let mut entries = vec![Entry::new(
            MODEL_DESCRIPTION,
            description.as_bytes().to_vec(),
        )];
        entries.extend(
            files
                .iter()
                .map(|(n, b)| Entry::new(n, b.as_bytes().to_vec())),
        );
        Input {
            label: label.into(),
            entries,
        }
    }

    const MD: &str = r#"<fmiModelDescription guid="{1}"/>"#;

    #[test]
    fn binaries_of_every_input_end_up_in_one_archive() {
        let linux = fmu(
            "a.fmu",
            MD,
            &[
                ("binaries/linux64/M.so", "elf"),
                ("binaries/win64/M.dll", "pe"),
            ],
        );
        let mac = fmu("b.fmu", MD, &[("binaries/darwin64/M.dylib", "macho")]);
        let merged = merge(&[linux, mac]).unwrap();
        let names: Vec<_> = merged.iter().map(Entry::name).collect();
        assert_eq!(
            names,
            [
                MODEL_DESCRIPTION,
                "binaries/darwin64/M.dylib",
                "binaries/linux64/M.so",
                "binaries/win64/M.dll"
            ]
        );
        assert_eq!(merged[1].bytes(), b"macho");
    }

    #[test]
    fn descriptions_that_differ_are_refused_with_both_guids() {
        let a = fmu("a.fmu", MD, &[("binaries/linux64/M.so", "elf")]);
        let b = fmu(
            "b.fmu",
            r#"<fmiModelDescription guid="{2}"/>"#,
            &[("binaries/win64/M.dll", "pe")],
        );
        let message = merge(&[a, b]).unwrap_err();
        assert!(
            message.contains("a.fmu and b.fmu") && message.contains("{1} and {2}"),
            "{message}"
        );
        // A difference in any byte, not only in the GUID.
        let a = fmu("a.fmu", MD, &[]);
        let b = fmu("b.fmu", &format!("{MD} "), &[]);
        assert!(merge(&[a, b]).unwrap_err().contains("from byte 33"));
    }

    #[test]
    fn a_platform_in_two_inputs_is_refused() {
        let a = fmu("a.fmu", MD, &[("binaries/linux64/M.so", "elf")]);
        let b = fmu(
            "b.fmu",
            MD,
            &[
                ("binaries/linux64/M.so", "elf2"),
                ("binaries/win64/M.dll", "pe"),
            ],
        );
        let message = merge(&[a, b]).unwrap_err();
        assert!(
            message.contains("platform linux64 is in both a.fmu and b.fmu"),
            "{message}"
        );
    }

    #[test]
    fn other_files_must_agree_and_the_documentation_lists_all_binaries() {
        let page = |b: &[&str]| {
            let binaries: Vec<String> = b.iter().map(|s| s.to_string()).collect();
            documentation::with_binaries("<p>x</p>\n<ul id=\"platforms\">\n</ul>\n", &binaries)
                .unwrap()
        };
        let a_page = page(&["binaries/linux64/M.so"]);
        let b_page = page(&["binaries/win64/M.dll"]);
        let a = fmu(
            "a.fmu",
            MD,
            &[("binaries/linux64/M.so", "elf"), (DOCUMENTATION, &a_page)],
        );
        let b = fmu(
            "b.fmu",
            MD,
            &[("binaries/win64/M.dll", "pe"), (DOCUMENTATION, &b_page)],
        );
        let merged = merge(&[a, b]).unwrap();
        let doc = merged.iter().find(|e| e.name() == DOCUMENTATION).unwrap();
        assert_eq!(
            doc.bytes(),
            page(&["binaries/linux64/M.so", "binaries/win64/M.dll"]).as_bytes()
        );

        let a = fmu("a.fmu", MD, &[("resources/table.csv", "1,2")]);
        let b = fmu("b.fmu", MD, &[("resources/table.csv", "1,3")]);
        let message = merge(&[a, b]).unwrap_err();
        assert!(
            message.contains("resources/table.csv differs between a.fmu and b.fmu"),
            "{message}"
        );
    }

    #[test]
    fn a_name_twice_in_one_input_is_refused() {
        let a = fmu(
            "a.fmu",
            MD,
            &[
                ("binaries/linux64/M.so", "elf"),
                ("binaries/linux64/M.so", "elf2"),
            ],
        );
        let b = fmu("b.fmu", MD, &[("binaries/win64/M.dll", "pe")]);
        let message = merge(&[a, b]).unwrap_err();
        assert!(
            message.contains("a.fmu holds binaries/linux64/M.so twice"),
            "{message}"
        );
    }

    #[test]
    fn one_input_or_one_without_a_description_is_refused() {
        assert!(merge(&[fmu("a.fmu", MD, &[])])
            .unwrap_err()
            .contains("at least two"));
        let not_an_fmu = Input {
            label: "b.zip".into(),
            entries: vec![Entry::new("readme.txt", b"hi".to_vec())],
        };
        let message = merge(&[fmu("a.fmu", MD, &[]), not_an_fmu]).unwrap_err();
        assert!(
            message.contains("b.zip has no modelDescription.xml"),
            "{message}"
        );
    }
}
