"""Symbol versions of an ELF64 little-endian shared library, read from its section headers.

`.gnu.version_r` (SHT_GNU_verneed) lists the versions the library needs from each shared object
(GLIBC_2.14 from libc.so.6, ...), `.gnu.version_d` (SHT_GNU_verdef) the versions it defines, and
`.gnu.version` (SHT_GNU_versym) maps each dynamic symbol to one of them. The loader refuses a
library that needs a version the system's libc does not define, so the highest GLIBC_ version
needed is the oldest glibc the library loads on. No binutils needed.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass, field

SHT_DYNSYM = 11
SHT_GNU_VERDEF = 0x6FFFFFFD
SHT_GNU_VERNEED = 0x6FFFFFFE
SHT_GNU_VERSYM = 0x6FFFFFFF

SECTION_HEADER = struct.Struct("<IIQQQQIIQQ")
VERNEED = struct.Struct("<HHIII")
VERNAUX = struct.Struct("<IHHII")
VERDEF = struct.Struct("<HHHHIII")
VERDAUX = struct.Struct("<II")
DYNSYM = struct.Struct("<IBBHQQ")


@dataclass(frozen=True)
class Section:
    kind: int
    offset: int
    size: int
    link: int
    info: int


@dataclass
class SymbolVersions:
    """needed: (shared object, version name) pairs; defined: version names; symbols: name -> version;
    strong_unversioned: undefined, non-weak dynamic symbols that carry no version (the loader would
    bind them to whatever the system has, so the version check says nothing about them)."""

    needed: set[tuple[str, str]] = field(default_factory=set)
    defined: set[str] = field(default_factory=set)
    symbols: dict[str, str] = field(default_factory=dict)
    strong_unversioned: set[str] = field(default_factory=set)

    def glibc_needed(self) -> dict[tuple[int, ...], list[str]]:
        """GLIBC_x.y versions needed, each with the dynamic symbols that need it."""
        versions: dict[tuple[int, ...], list[str]] = {}
        for _, name in self.needed:
            if name.startswith("GLIBC_") and name[6:].replace(".", "").isdigit():
                key = glibc_key(name)
                versions[key] = sorted(s for s, v in self.symbols.items() if v == name)
        return versions


def glibc_key(version: str) -> tuple[int, ...]:
    """GLIBC_2.17 -> (2, 17)."""
    return tuple(int(part) for part in version.removeprefix("GLIBC_").split("."))


def _string(data: bytes, table: Section, offset: int) -> str:
    start = table.offset + offset
    return data[start : data.index(b"\0", start)].decode("ascii", "replace")


def _sections(data: bytes) -> list[Section]:
    if data[:4] != b"\x7fELF" or data[4] != 2 or data[5] != 1:
        raise ValueError("not an ELF64 little-endian file")
    (shoff,) = struct.unpack_from("<Q", data, 0x28)
    shentsize, shnum = struct.unpack_from("<HH", data, 0x3A)
    sections = []
    for i in range(shnum):
        _, kind, _, _, offset, size, link, info, _, _ = SECTION_HEADER.unpack_from(data, shoff + i * shentsize)
        sections.append(Section(kind, offset, size, link, info))
    return sections


def _needed(data: bytes, sections: list[Section], verneed: Section, out: SymbolVersions) -> dict[int, str]:
    strings = sections[verneed.link]
    by_index = {}
    at = verneed.offset
    for _ in range(verneed.info):
        _, count, file_name, aux, next_entry = VERNEED.unpack_from(data, at)
        library = _string(data, strings, file_name)
        aux_at = at + aux
        for _ in range(count):
            _, _, index, name, next_aux = VERNAUX.unpack_from(data, aux_at)
            version = _string(data, strings, name)
            out.needed.add((library, version))
            by_index[index & 0x7FFF] = version
            aux_at += next_aux
        at += next_entry
    return by_index


def _defined(data: bytes, sections: list[Section], verdef: Section, out: SymbolVersions) -> dict[int, str]:
    strings = sections[verdef.link]
    by_index = {}
    at = verdef.offset
    for _ in range(verdef.info):
        _, _, index, count, _, aux, next_entry = VERDEF.unpack_from(data, at)
        if count:
            (name, _) = VERDAUX.unpack_from(data, at + aux)
            version = _string(data, strings, name)
            out.defined.add(version)
            by_index[index & 0x7FFF] = version
        at += next_entry
    return by_index


STB_WEAK = 2
SHN_UNDEF = 0


def _symbols(data: bytes, sections: list[Section], versym: Section, names: dict[int, str], out: SymbolVersions) -> None:
    dynsym = next(s for s in sections if s.kind == SHT_DYNSYM)
    strings = sections[dynsym.link]
    for i in range(1, dynsym.size // DYNSYM.size):
        name_offset, info, _, section_index, _, _ = DYNSYM.unpack_from(data, dynsym.offset + i * DYNSYM.size)
        (index,) = struct.unpack_from("<H", data, versym.offset + 2 * i)
        version = names.get(index & 0x7FFF)
        name = _string(data, strings, name_offset)
        if version is not None:
            out.symbols[name] = version
        elif section_index == SHN_UNDEF and info >> 4 != STB_WEAK:
            out.strong_unversioned.add(name)


def read_symbol_versions(data: bytes) -> SymbolVersions:
    """Needed and defined symbol versions of an ELF64 little-endian shared object or executable."""
    sections = _sections(data)
    out = SymbolVersions()
    names: dict[int, str] = {}
    for section in sections:
        if section.kind == SHT_GNU_VERNEED:
            names.update(_needed(data, sections, section, out))
        elif section.kind == SHT_GNU_VERDEF:
            names.update(_defined(data, sections, section, out))
    versym = next((s for s in sections if s.kind == SHT_GNU_VERSYM), None)
    if versym is not None:
        _symbols(data, sections, versym, names, out)
    return out
