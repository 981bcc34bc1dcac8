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

/// Every file of the archive at `path`, in archive order (folders are left out).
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
