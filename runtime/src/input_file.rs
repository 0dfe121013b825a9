//! Reading a parameter or geometry file with a size cap: such a file is a few kilobytes, so
//! anything far larger (a device such as `/dev/zero`, a wrong path) is refused after reading
//! at most one byte past the cap, instead of growing until memory runs out.

use std::io::Read;
use std::path::Path;

/// The largest parameter or geometry file read (bytes): 1 MiB.
pub const MAX_INPUT_FILE_BYTES: u64 = 1 << 20;

/// The file's text, or an error saying why not (unreadable, not UTF-8, or larger than
/// [`MAX_INPUT_FILE_BYTES`], stating the cap).
pub fn read_to_string(path: &Path) -> std::io::Result<String> {
    let mut bytes = Vec::new();
    std::fs::File::open(path)?.take(MAX_INPUT_FILE_BYTES + 1).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > MAX_INPUT_FILE_BYTES {
        return Err(std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            format!("larger than {MAX_INPUT_FILE_BYTES} bytes (1 MiB), the cap for an input file"),
        ));
    }
    String::from_utf8(bytes)
        .map_err(|_| std::io::Error::new(std::io::ErrorKind::InvalidData, "stream did not contain valid UTF-8"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_file_past_the_cap_is_refused_after_reading_one_byte_more() {
        let error = read_to_string(Path::new("/dev/zero")).unwrap_err();
        assert!(error.to_string().contains("larger than 1048576 bytes (1 MiB)"), "{error}");
        let path = std::env::temp_dir().join(format!("bikedyn-input-cap-{}", std::process::id()));
        std::fs::write(&path, vec![b'#'; MAX_INPUT_FILE_BYTES as usize]).unwrap();
        assert_eq!(read_to_string(&path).unwrap().len(), MAX_INPUT_FILE_BYTES as usize);
        std::fs::write(&path, vec![b'#'; MAX_INPUT_FILE_BYTES as usize + 1]).unwrap();
        let refused = read_to_string(&path);
        std::fs::remove_file(&path).unwrap();
        assert!(refused.is_err());
    }
}
