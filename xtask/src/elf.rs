//! Minimal ELF reader: the functions a shared library exports, from .dynsym/.dynstr.
//!
//! Enough for checking an FMU binary without `nm`/`objdump` (not on every fresh machine).

use std::collections::BTreeSet;

use crate::util::Result;

const SHT_DYNSYM: u32 = 11;
const SHN_UNDEF: u16 = 0;
const STB_GLOBAL: u8 = 1;
const STB_WEAK: u8 = 2;
const STB_GNU_UNIQUE: u8 = 10;
const STT_FUNC: u8 = 2;
const STT_GNU_IFUNC: u8 = 10;
const STV_DEFAULT: u8 = 0;
const STV_PROTECTED: u8 = 3;
pub const EM_X86_64: u16 = 62;

pub struct DynamicSymbols {
    pub is_64: bool,
    pub machine: u16,
    /// Defined, globally visible function symbols.
    pub functions: BTreeSet<String>,
    /// Defined, globally visible symbols that are not functions (data, ...).
    pub others: BTreeSet<String>,
}

struct Bytes<'a> {
    data: &'a [u8],
    little: bool,
}

impl Bytes<'_> {
    fn slice(&self, offset: u64, len: u64) -> Result<&[u8]> {
        let start = usize::try_from(offset).map_err(|_| "offset out of range".to_string())?;
        let len = usize::try_from(len).map_err(|_| "length out of range".to_string())?;
        start
            .checked_add(len)
            .and_then(|end| self.data.get(start..end))
            .ok_or_else(|| format!("truncated ELF file (wanted {len} bytes at {start})"))
    }
    fn u8(&self, offset: u64) -> Result<u8> {
        Ok(self.slice(offset, 1)?[0])
    }
    fn u16(&self, offset: u64) -> Result<u16> {
        let b: [u8; 2] = self
            .slice(offset, 2)?
            .try_into()
            .map_err(|_| "short read")?;
        Ok(if self.little {
            u16::from_le_bytes(b)
        } else {
            u16::from_be_bytes(b)
        })
    }
    fn u32(&self, offset: u64) -> Result<u32> {
        let b: [u8; 4] = self
            .slice(offset, 4)?
            .try_into()
            .map_err(|_| "short read")?;
        Ok(if self.little {
            u32::from_le_bytes(b)
        } else {
            u32::from_be_bytes(b)
        })
    }
    fn u64(&self, offset: u64) -> Result<u64> {
        let b: [u8; 8] = self
            .slice(offset, 8)?
            .try_into()
            .map_err(|_| "short read")?;
        Ok(if self.little {
            u64::from_le_bytes(b)
        } else {
            u64::from_be_bytes(b)
        })
    }
    fn c_str(&self, table: &[u8], offset: u32) -> Result<String> {
        let rest = table
            .get(offset as usize..)
            .ok_or_else(|| format!("symbol name offset {offset} outside .dynstr"))?;
        let end = rest
            .iter()
            .position(|&b| b == 0)
            .ok_or("unterminated symbol name in .dynstr")?;
        Ok(String::from_utf8_lossy(&rest[..end]).into_owned())
    }
}

struct Section {
    kind: u32,
    offset: u64,
    size: u64,
    link: u32,
    entsize: u64,
}

/// Reads the dynamic symbol table of an ELF file (32 or 64 bit, either byte order).
pub fn dynamic_symbols(data: &[u8]) -> Result<DynamicSymbols> {
    if data.len() < 16 || &data[..4] != b"\x7fELF" {
        return Err("not an ELF file".into());
    }
    let is_64 = match data[4] {
        1 => false,
        2 => true,
        other => return Err(format!("unknown ELF class {other}")),
    };
    let little = match data[5] {
        1 => true,
        2 => false,
        other => return Err(format!("unknown ELF byte order {other}")),
    };
    let b = Bytes { data, little };

    let machine = b.u16(0x12)?;
    let (shoff, shentsize, shnum) = if is_64 {
        (b.u64(0x28)?, b.u16(0x3A)?, b.u16(0x3C)?)
    } else {
        (u64::from(b.u32(0x20)?), b.u16(0x2E)?, b.u16(0x30)?)
    };
    if shoff == 0 || shnum == 0 {
        return Err("the ELF file has no section headers (stripped with sstrip?)".into());
    }

    let mut sections = Vec::with_capacity(usize::from(shnum));
    for i in 0..u64::from(shnum) {
        let at = shoff + i * u64::from(shentsize);
        sections.push(if is_64 {
            Section {
                kind: b.u32(at + 4)?,
                offset: b.u64(at + 24)?,
                size: b.u64(at + 32)?,
                link: b.u32(at + 40)?,
                entsize: b.u64(at + 56)?,
            }
        } else {
            Section {
                kind: b.u32(at + 4)?,
                offset: u64::from(b.u32(at + 16)?),
                size: u64::from(b.u32(at + 20)?),
                link: b.u32(at + 24)?,
                entsize: u64::from(b.u32(at + 36)?),
            }
        });
    }

    let dynsym = sections
        .iter()
        .find(|s| s.kind == SHT_DYNSYM)
        .ok_or("no .dynsym section: the file exports no dynamic symbols")?;
    let strtab = sections
        .get(dynsym.link as usize)
        .ok_or("the .dynsym section links to a missing string table")?;
    let strings = b.slice(strtab.offset, strtab.size)?;

    let entsize = match dynsym.entsize {
        0 if is_64 => 24,
        0 => 16,
        n => n,
    };
    let mut functions = BTreeSet::new();
    let mut others = BTreeSet::new();
    for i in 0..dynsym.size / entsize {
        let at = dynsym.offset + i * entsize;
        let (name, info, other, shndx) = if is_64 {
            (b.u32(at)?, b.u8(at + 4)?, b.u8(at + 5)?, b.u16(at + 6)?)
        } else {
            (b.u32(at)?, b.u8(at + 12)?, b.u8(at + 13)?, b.u16(at + 14)?)
        };
        let binding = info >> 4;
        let kind = info & 0xf;
        let visibility = other & 0x3;
        let exported = shndx != SHN_UNDEF
            && matches!(binding, STB_GLOBAL | STB_WEAK | STB_GNU_UNIQUE)
            && matches!(visibility, STV_DEFAULT | STV_PROTECTED);
        if !exported || name == 0 {
            continue;
        }
        let name = b.c_str(strings, name)?;
        if matches!(kind, STT_FUNC | STT_GNU_IFUNC) {
            functions.insert(name);
        } else {
            others.insert(name);
        }
    }
    Ok(DynamicSymbols {
        is_64,
        machine,
        functions,
        others,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_non_elf() {
        assert!(dynamic_symbols(b"PK\x03\x04 not an elf file").is_err());
    }

    #[test]
    fn reads_own_executable() {
        // The test binary is a dynamically linked ELF (on Linux): it has a .dynsym, whose
        // imports (e.g. from libc) must not count as exports.
        let exe = std::env::current_exe().expect("current exe");
        let data = std::fs::read(exe).expect("read exe");
        let syms = dynamic_symbols(&data).expect("parses");
        assert!(!syms.functions.contains("malloc"));
        assert!(!syms.functions.contains("fmi2DoStep"));
    }
}
