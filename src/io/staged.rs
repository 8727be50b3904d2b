//! Outputs written to a temporary file (or folder) beside the target and renamed into place
//! only when complete and flushed to disk: an interrupted, failed or concurrent run never
//! leaves a file under the real name that looks complete but is not. Two runs writing the same
//! target each write their own temporary file; the last rename wins, whole.

use std::fs::File;
use std::io;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

static COUNTER: AtomicUsize = AtomicUsize::new(0);

/// A temporary path beside a target, removed on drop unless committed.
#[derive(Debug)]
pub struct Staged {
    temp: PathBuf,
    target: PathBuf,
    committed: bool,
    /// While staged, SIGINT and SIGTERM let the run clean up (see `interrupt`).
    _cooperative: super::interrupt::Cooperative,
}

impl Staged {
    /// A fresh temporary name beside `target`: `.NAME.rprpr-PID-N.EXT`, hidden, and keeping
    /// the extension (ffmpeg chooses its format by it). Nothing is created.
    pub fn beside(target: &Path) -> Staged {
        let name = target
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_else(|| "output".into());
        let extension = target
            .extension()
            .map(|e| format!(".{}", e.to_string_lossy()))
            .unwrap_or_default();
        let n = COUNTER.fetch_add(1, Ordering::Relaxed);
        let temp_name = format!(".{name}.rprpr-{}-{n}.tmp{extension}", std::process::id());
        let temp = match target.parent() {
            Some(parent) if !parent.as_os_str().is_empty() => parent.join(temp_name),
            _ => PathBuf::from(temp_name),
        };
        Staged {
            temp,
            target: target.to_path_buf(),
            committed: false,
            _cooperative: super::interrupt::cooperate(),
        }
    }

    /// Creates the temporary file beside `target`, failing if the folder is not writable or
    /// the target exists and is not a regular file (a device or pipe is never replaced).
    pub fn file(target: &Path) -> io::Result<(Staged, File)> {
        if is_special(target) {
            return Err(io::Error::other(
                "it exists and is not a regular file; give the path of a file",
            ));
        }
        let staged = Staged::beside(target);
        let file = File::options()
            .write(true)
            .create_new(true)
            .open(&staged.temp)?;
        Ok((staged, file))
    }

    /// Creates the temporary folder beside `target`.
    pub fn folder(target: &Path) -> io::Result<Staged> {
        let staged = Staged::beside(target);
        std::fs::create_dir(&staged.temp)?;
        Ok(staged)
    }

    /// The temporary path, where the output is written.
    pub fn path(&self) -> &Path {
        &self.temp
    }

    /// The final path.
    pub fn target(&self) -> &Path {
        &self.target
    }

    /// Flushes the temporary file to disk and renames it onto the target; returns its size in
    /// bytes. An empty file is refused (no writer of rprpr's produces one on success), and so
    /// is any commit after SIGINT or SIGTERM: an interrupted run leaves nothing behind.
    pub fn commit(mut self) -> io::Result<u64> {
        if super::interrupt::requested() {
            return Err(io::Error::new(io::ErrorKind::Interrupted, "interrupted"));
        }
        // Opened for writing: Windows flushes a file only through a handle that may write
        // (FlushFileBuffers wants GENERIC_WRITE; a read-only handle gets "Access denied").
        let file = File::options().write(true).open(&self.temp)?;
        file.sync_all()?;
        let bytes = file.metadata()?.len();
        if bytes == 0 {
            return Err(io::Error::other("the output is empty (0 bytes)"));
        }
        drop(file);
        std::fs::rename(&self.temp, &self.target)?;
        self.committed = true;
        sync_parent(&self.target);
        Ok(bytes)
    }

    /// Marks the temporary path as used up (its contents were moved elsewhere), so that drop
    /// removes only what is left of it.
    pub fn into_path(mut self) -> PathBuf {
        self.committed = true;
        self.temp.clone()
    }
}

/// Makes a rename durable (best effort: not every file system can sync a folder).
fn sync_parent(path: &Path) {
    let parent = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    if let Ok(dir) = File::open(parent) {
        let _ = dir.sync_all();
    }
}

impl Drop for Staged {
    fn drop(&mut self) {
        if !self.committed {
            if self.temp.is_dir() {
                let _ = std::fs::remove_dir_all(&self.temp);
            } else {
                let _ = std::fs::remove_file(&self.temp);
            }
        }
    }
}

/// Whether `path` exists and is neither a regular file nor a folder (a device, a pipe).
fn is_special(path: &Path) -> bool {
    std::fs::metadata(path).is_ok_and(|m| !m.is_file() && !m.is_dir())
}

/// Writes `bytes` to `target` through a staged file: all of it or nothing. A target that is a
/// device or a pipe (`/dev/stdout`, `/dev/full`) is written directly, every write checked.
pub fn write(target: &Path, bytes: &[u8]) -> io::Result<u64> {
    use std::io::Write;
    if is_special(target) {
        let mut file = File::options().write(true).open(target)?;
        file.write_all(bytes)?;
        file.flush()?;
        return Ok(bytes.len() as u64);
    }
    let (staged, mut file) = Staged::file(target)?;
    file.write_all(bytes)?;
    file.flush()?;
    drop(file);
    staged.commit()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nothing_is_left_behind_unless_committed() {
        let dir = std::env::temp_dir().join(format!("rprpr-staged-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let target = dir.join("a.gif");
        {
            let (staged, _file) = Staged::file(&target).unwrap();
            assert!(staged.path().exists());
            assert!(staged.path().to_string_lossy().ends_with(".gif"));
        }
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 0);
        assert_eq!(write(&target, b"data").unwrap(), 4);
        assert_eq!(std::fs::read(&target).unwrap(), b"data");
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
