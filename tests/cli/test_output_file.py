"""`-o PATH` never destroys what it writes to: a regular file or a new path is
replaced atomically (a temporary file renamed into place); a device, a FIFO or
a symlink is written through (a symlink stays a link, its target gets the
report)."""
import json
import os
import stat
import threading

from cli_util import check, finish, run, temp_dir

SHADER = "shaders/brdf/standard.vert"
tmp = temp_dir()


def lint_to(path, **kwargs):
    return run("lint", SHADER, "--format", "json", "--no-cache", "-o", path, **kwargs)


def is_report(text, what):
    try:
        report = json.loads(text)
    except json.JSONDecodeError as e:
        check(False, f"{what}: not a JSON report ({e}): {text[:200]!r}")
        return False
    ok = isinstance(report, dict) and [i["file"] for i in report.get("inputs", [])] == [SHADER]
    check(ok, f"{what}: the report of {SHADER}")
    return ok


def no_temp_files(what):
    left = [name for name in os.listdir(tmp) if name.endswith(".tmp")]
    check(not left, f"{what}: no .tmp file left behind: {left}")


# A regular file: replaced atomically (a new inode), its mode kept, no .tmp left.
regular = os.path.join(tmp, "report.json")
with open(regular, "w") as f:
    f.write("old contents\n")
os.chmod(regular, 0o640)
old_inode = os.stat(regular).st_ino
rc, _, err = lint_to(regular)
check(rc == 0, f"-o a regular file exits 0 (got {rc}): {err!r}")
with open(regular) as f:
    is_report(f.read(), "-o a regular file")
check(os.stat(regular).st_ino != old_inode, "a regular file is replaced by a rename (new inode)")
check(stat.S_IMODE(os.stat(regular).st_mode) == 0o640, "the replaced file keeps its mode")
no_temp_files("-o a regular file")

# A new path in an existing folder: created; in a missing folder: said in words.
new_path = os.path.join(tmp, "new.json")
rc, _, err = lint_to(new_path)
check(rc == 0 and os.path.isfile(new_path), f"-o a new path creates it: {err!r}")
rc, _, err = lint_to(os.path.join(tmp, "missing", "r.json"))
check(rc == 2 and "the folder" in err and "does not exist" in err,
      f"-o into a missing folder says so: {rc} {err!r}")

# A symlink to a regular file: the link stays a link, the target gets the report
# (atomically: no .tmp next to the target or the link).
target = os.path.join(tmp, "target.json")
with open(target, "w") as f:
    f.write("old target\n")
link = os.path.join(tmp, "link.json")
os.symlink("target.json", link)  # relative, as `ln -s` usually makes them
rc, _, err = lint_to(link)
check(rc == 0, f"-o a symlink exits 0 (got {rc}): {err!r}")
check(os.path.islink(link) and os.readlink(link) == "target.json",
      "-o a symlink leaves the link a link to the same target")
with open(target) as f:
    is_report(f.read(), "-o a symlink: its target")
no_temp_files("-o a symlink")

# A dangling symlink: the target is created through it; the link stays.
dangling = os.path.join(tmp, "dangling.json")
os.symlink("created_through_link.json", dangling)
rc, _, err = lint_to(dangling)
check(rc == 0 and os.path.islink(dangling), f"-o a dangling symlink keeps the link: {err!r}")
created = os.path.join(tmp, "created_through_link.json")
check(os.path.isfile(created), "-o a dangling symlink creates its target")
if os.path.isfile(created):
    with open(created) as f:
        is_report(f.read(), "-o a dangling symlink: the created target")

# A symlink to /dev/stdout (itself a link into /proc): the report reaches the
# pipe that is stdout, the link stays.
to_stdout = os.path.join(tmp, "to_stdout")
os.symlink("/dev/stdout", to_stdout)
rc, out, err = lint_to(to_stdout)
check(rc == 0 and os.path.islink(to_stdout), f"-o a link to /dev/stdout keeps the link: {err!r}")
is_report(out, "-o a link to /dev/stdout: stdout")
rc, out, err = lint_to("/dev/stdout")
check(rc == 0 and os.path.islink("/dev/stdout"), f"-o /dev/stdout keeps /dev/stdout: {err!r}")
is_report(out, "-o /dev/stdout: stdout")

# A FIFO: written through (read from a thread while tierlint writes), still a FIFO.
fifo = os.path.join(tmp, "report.fifo")
os.mkfifo(fifo)
received = []


def read_fifo():
    with open(fifo) as f:
        received.append(f.read())


reader = threading.Thread(target=read_fifo)
reader.start()
rc, _, err = lint_to(fifo)
reader.join(timeout=60)
check(not reader.is_alive(), "the FIFO's reader got end of file")
check(rc == 0, f"-o a FIFO exits 0 (got {rc}): {err!r}")
check(stat.S_ISFIFO(os.lstat(fifo).st_mode), "-o a FIFO leaves it a FIFO")
if received:
    is_report(received[0], "-o a FIFO: what its reader read")
no_temp_files("-o a FIFO")

# A character device (a /dev/null made in the temp folder): written through,
# still the device. Making one needs root.
if os.geteuid() == 0:
    device = os.path.join(tmp, "null")
    os.mknod(device, stat.S_IFCHR | 0o666, os.makedev(1, 3))
    rc, _, err = lint_to(device)
    check(rc == 0, f"-o a character device exits 0 (got {rc}): {err!r}")
    mode = os.lstat(device).st_mode
    check(stat.S_ISCHR(mode) and os.lstat(device).st_rdev == os.makedev(1, 3),
          "-o a character device leaves it the same device, not a regular file")
    no_temp_files("-o a character device")
    link_to_device = os.path.join(tmp, "null_link")
    os.symlink("null", link_to_device)
    rc, _, err = lint_to(link_to_device)
    check(rc == 0 and os.path.islink(link_to_device) and stat.S_ISCHR(os.lstat(device).st_mode),
          f"-o a symlink to a device keeps both: {err!r}")
else:
    print("skipped: the character-device case needs root (os.mknod)")

# A folder: refused in words, left alone.
folder = os.path.join(tmp, "a_folder")
os.mkdir(folder)
rc, _, err = lint_to(folder)
check(rc == 2 and "cannot write" in err and os.path.isdir(folder),
      f"-o a folder is refused and the folder stays: {rc} {err!r}")

finish("-o writes through devices, FIFOs and symlinks; replaces regular files atomically")
