//! A minimal ZIP writer: stored (uncompressed) entries, UTF-8 names with forward slashes,
//! fixed timestamps (1980-01-01) so that the archive depends only on its contents. FMI 2.0
//! §2.3 allows "store" and "deflate"; a stored archive needs no dependency.

/// CRC-32 (IEEE 802.3, as ZIP uses it).
pub fn crc32(data: &[u8]) -> u32 {
    static TABLE: std::sync::OnceLock<[u32; 256]> = std::sync::OnceLock::new();
    let table = TABLE.get_or_init(|| {
        let mut t = [0u32; 256];
        for (i, e) in t.iter_mut().enumerate() {
            let mut c = i as u32;
            for _ in 0..8 {
                c = if c & 1 != 0 {
                    0xEDB8_8320 ^ (c >> 1)
                } else {
                    c >> 1
                };
            }
            *e = c;
        }
        t
    });
    let mut c = 0xFFFF_FFFFu32;
    for &b in data {
        c = table[((c ^ b as u32) & 0xFF) as usize] ^ (c >> 8);
    }
    c ^ 0xFFFF_FFFF
}

struct Entry {
    name: String,
    crc: u32,
    size: u32,
    offset: u32,
    mode: u32,
}

/// Builds an archive in memory.
#[derive(Default)]
pub struct ZipWriter {
    buf: Vec<u8>,
    entries: Vec<Entry>,
}

const DOS_DATE_1980_01_01: u16 = (1 << 5) | 1;

impl ZipWriter {
    /// Adds a directory entry (`name` ends with '/').
    pub fn dir(&mut self, name: &str) {
        assert!(name.ends_with('/'));
        self.add(name, &[], 0o040755);
    }

    /// Adds a file; `executable` sets the Unix mode 0755 (else 0644).
    pub fn file(&mut self, name: &str, data: &[u8], executable: bool) {
        self.add(name, data, if executable { 0o100755 } else { 0o100644 });
    }

    fn add(&mut self, name: &str, data: &[u8], mode: u32) {
        assert!(
            !name.contains('\\') && !name.starts_with('/'),
            "bad zip name {name}"
        );
        let size = u32::try_from(data.len()).expect("entries below 4 GiB (no ZIP64)");
        let offset = u32::try_from(self.buf.len()).expect("archive below 4 GiB");
        let crc = crc32(data);
        let b = &mut self.buf;
        b.extend_from_slice(&0x0403_4b50u32.to_le_bytes());
        b.extend_from_slice(&20u16.to_le_bytes()); // version needed
        b.extend_from_slice(&0x0800u16.to_le_bytes()); // UTF-8 names
        b.extend_from_slice(&0u16.to_le_bytes()); // stored
        b.extend_from_slice(&0u16.to_le_bytes()); // time
        b.extend_from_slice(&DOS_DATE_1980_01_01.to_le_bytes());
        b.extend_from_slice(&crc.to_le_bytes());
        b.extend_from_slice(&size.to_le_bytes());
        b.extend_from_slice(&size.to_le_bytes());
        b.extend_from_slice(&(name.len() as u16).to_le_bytes());
        b.extend_from_slice(&0u16.to_le_bytes());
        b.extend_from_slice(name.as_bytes());
        b.extend_from_slice(data);
        self.entries.push(Entry {
            name: name.to_string(),
            crc,
            size,
            offset,
            mode,
        });
    }

    /// The finished archive.
    pub fn finish(mut self) -> Vec<u8> {
        let cd_start = self.buf.len() as u32;
        for e in &self.entries {
            let b = &mut self.buf;
            b.extend_from_slice(&0x0201_4b50u32.to_le_bytes());
            b.extend_from_slice(&((3u16 << 8) | 20).to_le_bytes()); // made by: Unix
            b.extend_from_slice(&20u16.to_le_bytes());
            b.extend_from_slice(&0x0800u16.to_le_bytes());
            b.extend_from_slice(&0u16.to_le_bytes());
            b.extend_from_slice(&0u16.to_le_bytes());
            b.extend_from_slice(&DOS_DATE_1980_01_01.to_le_bytes());
            b.extend_from_slice(&e.crc.to_le_bytes());
            b.extend_from_slice(&e.size.to_le_bytes());
            b.extend_from_slice(&e.size.to_le_bytes());
            b.extend_from_slice(&(e.name.len() as u16).to_le_bytes());
            b.extend_from_slice(&0u16.to_le_bytes()); // extra
            b.extend_from_slice(&0u16.to_le_bytes()); // comment
            b.extend_from_slice(&0u16.to_le_bytes()); // disk
            b.extend_from_slice(&0u16.to_le_bytes()); // internal attributes
            let dos_dir = if e.name.ends_with('/') { 0x10 } else { 0 };
            b.extend_from_slice(&((e.mode << 16) | dos_dir).to_le_bytes());
            b.extend_from_slice(&e.offset.to_le_bytes());
            b.extend_from_slice(e.name.as_bytes());
        }
        let cd_size = self.buf.len() as u32 - cd_start;
        let n = self.entries.len() as u16;
        let b = &mut self.buf;
        b.extend_from_slice(&0x0605_4b50u32.to_le_bytes());
        b.extend_from_slice(&0u16.to_le_bytes());
        b.extend_from_slice(&0u16.to_le_bytes());
        b.extend_from_slice(&n.to_le_bytes());
        b.extend_from_slice(&n.to_le_bytes());
        b.extend_from_slice(&cd_size.to_le_bytes());
        b.extend_from_slice(&cd_start.to_le_bytes());
        b.extend_from_slice(&0u16.to_le_bytes());
        self.buf
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn crc32_of_the_check_string_is_the_standard_value() {
        assert_eq!(super::crc32(b"123456789"), 0xCBF4_3926);
    }
}
