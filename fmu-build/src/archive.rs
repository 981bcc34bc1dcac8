//! Writing a `.fmu` or `.ssp` (a zip archive) with reproducible contents, and reading one.

use std::io::{Read, Write};
use std::path::Path;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipArchive, ZipWriter};

/// A file of an archive.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Entry {
    name: String,
    bytes: Vec<u8>,
}

impl Entry {
    /// A file at `name` (forward slashes) with `bytes`.
    pub fn new(name: &str, bytes: Vec<u8>) -> Self {
        Self {
            name: name.to_string(),
            bytes,
        }
    }

    /// The file's path in the archive.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The file's contents.
    pub fn bytes(&self) -> &[u8] {
        &self.bytes
    }
}

/// Whether `name` is a relative path inside the archive: forward slashes, no `..`, not
/// absolute (what a `.fmu` may hold, and safe to extract).
fn is_enclosed(name: &str) -> bool {
    !name.is_empty()
        && !name.starts_with('/')
        && !name.contains('\\')
        && !name.contains(':')
        && name.split('/').all(|part| part != "..")
}

/// Every file of the archive at `path`, in archive order (folders are left out); an entry
/// whose name leaves the archive's folder is refused.
pub fn read(path: &Path) -> Result<Vec<Entry>, String> {
    let shown = path.display();
    let file = std::fs::File::open(path).map_err(|e| format!("cannot open {shown}: {e}"))?;
    let mut zip =
        ZipArchive::new(file).map_err(|e| format!("{shown} is not a zip archive: {e}"))?;
    let mut entries = Vec::with_capacity(zip.len());
    for i in 0..zip.len() {
        let mut file = zip
            .by_index(i)
            .map_err(|e| format!("cannot read entry {i} of {shown}: {e}"))?;
        if file.is_dir() {
            continue;
        }
        let name = file
            .name()
            .map_err(|e| format!("entry {i} of {shown} has no usable name: {e}"))?
            .to_string();
        if !is_enclosed(&name) {
            return Err(format!(
                "{shown} holds an entry named {name:?}: archive paths must be relative, with \
                 forward slashes and no '..'"
            ));
        }
        let mut bytes = Vec::new();
        file.read_to_end(&mut bytes)
            .map_err(|e| format!("cannot read {name} in {shown}: {e}"))?;
        entries.push(Entry::new(&name, bytes));
    }
    Ok(entries)
}

/// Write `entries` to `path`, replacing it; timestamps are fixed so that the same
/// inputs give the same archive.
pub fn write(path: &Path, entries: &[Entry]) -> zip::result::ZipResult<()> {
    let mut temporary = path.as_os_str().to_owned();
    temporary.push(".partial");
    let temporary = std::path::PathBuf::from(temporary);
    let mut zip = ZipWriter::new(std::fs::File::create(&temporary)?);
    let options = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(DateTime::default())
        .unix_permissions(0o644);
    for entry in entries {
        zip.start_file(entry.name.as_str(), options)?;
        zip.write_all(&entry.bytes)?;
    }
    zip.finish()?;
    std::fs::rename(&temporary, path)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_relative_forward_slash_names_are_enclosed() {
        assert!(is_enclosed("binaries/win64/M.dll"));
        for bad in [
            "",
            "/etc/passwd",
            "../x",
            "binaries/../../x",
            "binaries\\win64\\M.dll",
            "C:/x",
        ] {
            assert!(!is_enclosed(bad), "{bad}");
        }
    }

    #[test]
    fn an_archive_written_reads_back_entry_for_entry() {
        let dir = std::env::temp_dir().join(format!("fmu-build-archive-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("a.zip");
        let entries = [
            Entry::new("a.txt", b"one".to_vec()),
            Entry::new("b/c.bin", vec![0, 1, 2]),
        ];
        write(&path, &entries).unwrap();
        assert_eq!(read(&path).unwrap(), entries);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
