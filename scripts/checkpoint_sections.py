#!/usr/bin/env python3
"""List, extract or replace the sections of a wcmps checkpoint (any python3).

The container (docs/robustness.md, "Checkpoints"): b"WCMPSCKP", u32 format version, u32 section
count, per section u32 name length, name, u64 byte count, bytes; then the u64 FNV-1a checksum of
every byte before it, all little-endian. Writing recomputes the checksum, so an edited file reads
as whole: the tool to look inside a checkpoint, and to make the hostile ones that
scripts/hostile_run_table.sh hands the driver.

  checkpoint_sections.py FILE                      the sections, their sizes
  checkpoint_sections.py FILE --get NAME           a section's bytes to stdout
  checkpoint_sections.py FILE --set NAME SOURCE -o OUT   a copy with NAME's bytes from SOURCE (a file, - for stdin)
  checkpoint_sections.py FILE --patch NAME OFFSET HEX -o OUT   a copy with bytes at OFFSET of NAME replaced
"""
import argparse
import struct
import sys

MAGIC = b"WCMPSCKP"


def fnv1a(data):
    h = 0xCBF29CE484222325
    for b in data:
        h = ((h ^ b) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


def read(path):
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != MAGIC:
        sys.exit(f"{path}: not a wcmps checkpoint")
    body, (stored,) = data[:-8], struct.unpack("<Q", data[-8:])
    if fnv1a(body) != stored:
        sys.exit(f"{path}: the checksum does not match")
    version, count = struct.unpack_from("<II", body, 8)
    pos, sections = 16, []
    for _ in range(count):
        (n,) = struct.unpack_from("<I", body, pos)
        name = body[pos + 4:pos + 4 + n].decode("utf-8", "replace")
        pos += 4 + n
        (size,) = struct.unpack_from("<Q", body, pos)
        sections.append([name, body[pos + 8:pos + 8 + size]])
        pos += 8 + size
    return version, sections


def write(path, version, sections):
    out = bytearray(MAGIC + struct.pack("<II", version, len(sections)))
    for name, data in sections:
        raw = name.encode("utf-8")
        out += struct.pack("<I", len(raw)) + raw + struct.pack("<Q", len(data)) + data
    out += struct.pack("<Q", fnv1a(bytes(out)))
    with open(path, "wb") as f:
        f.write(out)


def section(sections, name):
    for s in sections:
        if s[0] == name:
            return s
    sys.exit(f"no section '{name}'; sections: {', '.join(s[0] for s in sections)}")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("file")
    p.add_argument("--get", metavar="NAME")
    p.add_argument("--set", nargs=2, metavar=("NAME", "SOURCE"))
    p.add_argument("--patch", nargs=3, metavar=("NAME", "OFFSET", "HEX"))
    p.add_argument("-o", "--output")
    a = p.parse_args()
    version, sections = read(a.file)
    if a.get:
        sys.stdout.buffer.write(section(sections, a.get)[1])
    elif a.set or a.patch:
        if not a.output:
            sys.exit("--set and --patch write a copy: name it with -o OUT")
        if a.set:
            name, source = a.set
            data = sys.stdin.buffer.read() if source == "-" else open(source, "rb").read()
            section(sections, name)[1] = data
        else:
            name, offset, hexbytes = a.patch
            s = section(sections, name)
            b, at = bytearray(s[1]), int(offset)
            new = bytes.fromhex(hexbytes)
            b[at:at + len(new)] = new
            s[1] = bytes(b)
        write(a.output, version, sections)
    else:
        for name, data in sections:
            print(f"{name}\t{len(data)} bytes")


if __name__ == "__main__":
    main()
