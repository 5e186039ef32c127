//! The one reader of every input file the model opens (blade property files, the section file
//! a `.bmi` names, airfoil tables): a regular file of bounded size, read without blocking.
//!
//! A file parameter is a path the host (or a crafted FMU state) chooses, so the reader must
//! not trust what it names:
//! - only a **regular file** is read (after following symlinks): a character device such as
//!   `/dev/zero` never ends, a FIFO or a socket blocks until a writer comes, a directory is no
//!   table. The type is checked before opening and again on the open file (`fstat`), so a
//!   path swapped between the two is still caught;
//! - the file is opened with `O_NONBLOCK` on Unix (POSIX `open(2)`: opening a FIFO for
//!   reading with it returns at once instead of waiting for a writer; regular files ignore
//!   it), so even a FIFO swapped in after the first check cannot block the caller;
//! - at most `cap` bytes are accepted: a larger file is refused from its size, and the read
//!   goes through `take(cap + 1)`, so a file that grows between the check and the read (or
//!   one whose size the file system misreports) is still bounded.
//!
//! Pure I/O: no FMI, no C, no physics.

use std::fs::{File, Metadata, OpenOptions};
use std::io::{self, Read};
use std::path::Path;

/// The largest input file read: 16 MiB (a blade table or an airfoil table is a few kB to a
/// few hundred kB; the cap only stops a runaway read).
pub const MAX_FILE_BYTES: u64 = 16 << 20;

/// What `meta` is, when it is not a regular file, in words for an error message.
fn not_regular(meta: &Metadata) -> Option<&'static str> {
    let t = meta.file_type();
    if t.is_file() {
        return None;
    }
    if t.is_dir() {
        return Some("a directory");
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_fifo() {
            return Some("a FIFO (named pipe)");
        }
        if t.is_char_device() {
            return Some("a character device");
        }
        if t.is_block_device() {
            return Some("a block device");
        }
        if t.is_socket() {
            return Some("a socket");
        }
    }
    Some("not a regular file")
}

fn refuse(meta: &Metadata) -> io::Result<()> {
    match not_regular(meta) {
        None => Ok(()),
        Some(what) => Err(io::Error::other(format!(
            "{what}, not a regular file: only regular files are read"
        ))),
    }
}

fn too_large(size: u64, cap: u64) -> io::Error {
    io::Error::other(format!(
        "{size} bytes, more than the {cap} an input file may have"
    ))
}

fn open(path: &Path) -> io::Result<File> {
    let mut options = OpenOptions::new();
    options.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        options.custom_flags(libc::O_NONBLOCK);
    }
    options.open(path)
}

/// Reads the regular file at `path` (symlinks followed) of at most `cap` bytes.
///
/// # Errors
/// The file cannot be opened or read; it is not a regular file (a directory, FIFO, device or
/// socket: named in the message); it has more than `cap` bytes (the size in the message).
pub fn read_bounded(path: &Path, cap: u64) -> io::Result<Vec<u8>> {
    let meta = std::fs::metadata(path)?;
    refuse(&meta)?;
    if meta.len() > cap {
        return Err(too_large(meta.len(), cap));
    }
    let file = open(path)?;
    // The path may have been replaced between the check and the open.
    let meta = file.metadata()?;
    refuse(&meta)?;
    if meta.len() > cap {
        return Err(too_large(meta.len(), cap));
    }
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    file.take(cap.saturating_add(1)).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > cap {
        return Err(io::Error::other(format!(
            "more than the {cap} bytes an input file may have (it grew while being read)"
        )));
    }
    Ok(bytes)
}

/// [`read_bounded`] with the cap [`MAX_FILE_BYTES`].
pub fn read(path: &Path) -> io::Result<Vec<u8>> {
    read_bounded(path, MAX_FILE_BYTES)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dir(tag: &str) -> std::path::PathBuf {
        let d = std::env::temp_dir().join(format!("rb_files_{tag}_{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn reads_a_regular_file_up_to_the_cap() {
        let d = dir("regular");
        let p = d.join("t.txt");
        std::fs::write(&p, b"12345").unwrap();
        assert_eq!(read_bounded(&p, 5).unwrap(), b"12345");
        let e = read_bounded(&p, 4).unwrap_err().to_string();
        assert!(e.contains("5 bytes") && e.contains("4"), "{e}");
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn refuses_devices_directories_and_fifos() {
        let e = read(Path::new("/dev/zero")).unwrap_err().to_string();
        assert!(e.contains("character device"), "{e}");
        let d = dir("kinds");
        let e = read(&d).unwrap_err().to_string();
        assert!(e.contains("directory"), "{e}");
        let fifo = d.join("fifo");
        let made = std::process::Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .map(|s| s.success())
            .unwrap_or(false);
        if made {
            // No writer: a blocking open would wait forever.
            let e = read(&fifo).unwrap_err().to_string();
            assert!(e.contains("FIFO"), "{e}");
        }
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn a_sparse_file_past_the_cap_is_refused_from_its_size() {
        let d = dir("sparse");
        let p = d.join("big");
        File::create(&p)
            .unwrap()
            .set_len(MAX_FILE_BYTES + 1)
            .unwrap();
        let e = read(&p).unwrap_err().to_string();
        assert!(e.contains(&format!("{} bytes", MAX_FILE_BYTES + 1)), "{e}");
        std::fs::remove_dir_all(&d).unwrap();
    }
}
