#!/usr/bin/env python3
"""Fails when a test of a build skipped that may not skip there.

usage: check_skips.py <ctest JUnit file> <allowed-skips file>

The allowed-skips file lists one test name per line (ctest's name, without gtest's
"  # GetParam() = ..." suffix); '#' starts a comment. A skipped test not on the list fails the run
with its name and its skip message, so a missing dependency (MPI, Chromium, Python, MuJoCo) in the
main build cannot pass CI as a quiet "skipped". A listed test that no longer skips is reported, so
the list does not rot.
"""
import sys
import xml.etree.ElementTree as ET


def skip_reason(output):
    """gtest's message follows its 'file:line: Skipped' line; a script's is its 'skipped: ...' line."""
    lines = [l.strip() for l in output.splitlines()]
    for i, line in enumerate(lines):
        if line.endswith(": Skipped") and i + 1 < len(lines):
            return line + " " + lines[i + 1]
        if line.lower().startswith("skipped"):
            return line
    return "(no message)"


def main(junit, allowed_file):
    allowed = set()
    with open(allowed_file) as f:
        for line in f:
            name = line.split("#", 1)[0].strip()
            if name:
                allowed.add(name)
    root = ET.parse(junit).getroot()
    skipped = {}
    for case in root.iter("testcase"):
        if case.find("skipped") is None:
            continue
        name = case.get("name", "").split("  # ", 1)[0]
        out = case.findtext("system-out") or ""
        skipped[name] = skip_reason(out)
    unexpected = sorted(set(skipped) - allowed)
    for name in unexpected:
        print(f"{junit}: test '{name}' skipped, and {allowed_file} does not allow it: {skipped[name]}", file=sys.stderr)
    for name in sorted(allowed - set(skipped)):
        print(f"{allowed_file}: '{name}' is allowed to skip but ran (remove it from the list)")
    print(f"{junit}: {len(skipped)} skipped, {len(skipped) - len(unexpected)} of them allowed by {allowed_file}")
    return 1 if unexpected else 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
