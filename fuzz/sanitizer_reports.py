#!/usr/bin/env python3
"""Sorts the AddressSanitizer / UBSan / LeakSanitizer reports in logs into the
ones that fail a run and the ones that are contained.

  sanitizer_reports.py SOURCE_DIR FILE...

Contained: a deadly signal (SEGV, BUS, FPE, ILL, stack overflow) whose first
frame outside libc / libstdc++ / the sanitizer runtime is in Debian's glslang or
SPIRV-Tools (their static libraries are built without debug info, so their
frames name an object file `X.cpp.o` or the binary plus an offset, never one of
our sources), with `WorkerLoop` on the stack: it happened in an isolated compile
worker, which the parent replaces and reports as `crashed`. Under ASan the worker
prints the report (and exits 1) instead of dying silently by the signal.

Every other report fails: any report naming one of tierlint's sources in its
first frame, any heap / stack / use-after-free error, any UBSan runtime error,
any leak, and any report in the parent process.

Prints one line per report and exits 1 when one fails, 0 otherwise.
"""
import os
import re
import sys

START = re.compile(r"==\d+==ERROR: (AddressSanitizer|LeakSanitizer)|: runtime error: ")
FRAME = re.compile(r"^\s*#(\d+) 0x[0-9a-f]+ in (.*?) (\S+)(?: \(BuildId: [0-9a-f]+\))?$")
DEADLY = re.compile(r"AddressSanitizer: (SEGV|BUS|FPE|ILL|stack-overflow)\b")
RUNTIME = ("libc.so", "libstdc++", "/usr/include/c++/", "sanitizer_common", "/asan/", "/ubsan/",
           "nptl", "sysdeps", "string/", "libc_start")
THEIRS = re.compile(r"\bglslang::|\bspv::|\bspvtools::|TGlslangToSpvTraverser|TPpContext|"
                    r"TParseContext|HlslParseContext|TScanContext|yyparse|TIntermediate")


def split_reports(text):
    """Yields (first_line, lines) for each report: from its error line to its SUMMARY."""
    lines = text.splitlines()
    i = 0
    while i < len(lines):
        if START.search(lines[i]):
            start = i
            while i < len(lines) and not lines[i].startswith("SUMMARY: "):
                i += 1
            yield lines[start], lines[start:i + 1]
        i += 1


def first_frames(lines):
    """The frames of the first stack of a report (the faulting thread's)."""
    frames = []
    for line in lines:
        m = FRAME.match(line)
        if m:
            if frames and int(m.group(1)) == 0:
                break  # the next stack (allocation, thread creation)
            frames.append((m.group(2), m.group(3)))
        elif frames and not line.strip():
            break
    return frames


def classify(source_dir, first_line, lines):
    ours = re.compile(re.escape(os.path.abspath(source_dir)) + r"/[^ ]+\.(cpp|h|cc):\d+")
    frames = first_frames(lines)
    if not DEADLY.search(first_line):
        return "fail", frames
    if not any("WorkerLoop" in function for function, _ in frames):
        return "fail", frames
    for function, location in frames:
        if any(part in location for part in RUNTIME):
            continue
        if ours.search(location):
            return "fail", frames  # the signal is in our code, even in a worker
        if location.endswith(".cpp.o") or THEIRS.search(function):
            return "contained", frames
        break
    return "fail", frames


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        return 2
    source_dir = sys.argv[1]
    failed = contained = 0
    for path in sys.argv[2:]:
        try:
            with open(path, errors="replace") as f:
                text = f.read()
        except OSError as e:
            print(f"{path}: cannot read: {e}")
            failed += 1
            continue
        for first_line, lines in split_reports(text):
            verdict, frames = classify(source_dir, first_line, lines)
            where = frames[0][0][:120] if frames else "(no stack)"
            summary = next((l for l in lines if l.startswith("SUMMARY: ")), first_line)
            if verdict == "contained":
                contained += 1
                print(f"contained (glslang/SPIRV-Tools in a compile worker): {path}: {where}")
            else:
                failed += 1
                print(f"FAIL: {path}: {summary[:300]}")
                for line in lines[:40]:
                    print("    " + line)
    print(f"sanitizer reports: {failed} failing, {contained} contained")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
