#!/usr/bin/env python3
"""No committed file names a path of a machine: a checkout, a home or a temporary folder.

Usage: check_machine_paths.py SOURCE_DIR

Reads every file git tracks in SOURCE_DIR (text files, and the text chunks of PNG figures) and
fails, naming file, line and match, when one holds an absolute path under /work, /home, /root,
/tmp, /Users, /mnt or /var/folders, or the checkout's own absolute path. Results, figures and
docs must name files as the programs now write them: relative to the project's shared folder
(runtime/support/shared_files.hpp) or as the user gave them.
"""
import re
import subprocess
import sys
import zlib
from pathlib import Path

MACHINE_ROOTS = ["work", "home", "root", "tmp", "Users", "mnt", "var/folders"]


def tracked_files(source):
    out = subprocess.run(["git", "-C", str(source), "ls-files", "-z"], check=True, capture_output=True).stdout
    return [source / name for name in out.decode().split("\0") if name]


def png_text(data):
    """The text of a PNG's tEXt, zTXt and iTXt chunks (where figure tools put metadata)."""
    text, pos = [], 8
    while pos + 8 <= len(data):
        length = int.from_bytes(data[pos:pos + 4], "big")
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        if kind == b"tEXt":
            text.append(body.decode("latin-1"))
        elif kind == b"zTXt":
            key, _, rest = body.partition(b"\0")
            text.append(key.decode("latin-1") + " " + zlib.decompress(rest[1:]).decode("latin-1", "replace"))
        elif kind == b"iTXt":
            text.append(body.decode("utf-8", "replace"))
        pos += 12 + length
    return "\n".join(text)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    source = Path(sys.argv[1]).resolve()
    roots = "|".join(re.escape(r) for r in MACHINE_ROOTS)
    pattern = re.compile(r"(?<![\w.~-])/(?:" + roots + r")/[\w.-]+|" + re.escape(str(source)) + r"(?=/|\b)")
    found = []
    for path in tracked_files(source):
        if not path.is_file():
            continue
        data = path.read_bytes()
        if path.suffix == ".png":
            text = png_text(data)
        elif b"\0" in data[:8192]:
            continue  # another binary file
        else:
            text = data.decode("utf-8", "replace")
        for number, line in enumerate(text.splitlines(), 1):
            for match in pattern.finditer(line):
                found.append(f"{path.relative_to(source)}:{number}: {match.group(0)}")
    if found:
        print(f"{len(found)} machine path(s) in committed files:", *found[:50], sep="\n  ")
        sys.exit(1)
    print("no machine path in the committed files")


if __name__ == "__main__":
    main()
