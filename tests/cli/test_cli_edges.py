"""The command line's own mistakes, said in tierlint's words: a misspelled
subcommand, an unknown option (with a did-you-mean), --timeout 0, a negative
-j; and no colour for TERM=dumb."""
import os
import pty
import subprocess

from cli_util import SOURCE, TIERLINT, check, finish, run, temp_dir

SHADER = "shaders/brdf/standard.vert"

# A misspelled subcommand is not taken for a path.
rc, _, err = run("lnt", "x.frag")
check(rc == 2 and err.strip() == "tierlint: error: unknown command 'lnt' (did you mean lint?)",
      f"`tierlint lnt x.frag` names the command and suggests lint: {rc} {err!r}")
rc, _, err = run("analyse", "shaders")
check(rc == 2 and "unknown command 'analyse' (did you mean analyze?)" in err,
      f"`tierlint analyse shaders` suggests analyze: {rc} {err!r}")
# ... but a word that is a path, has a shader extension or a '/', or is near
# no command, is still a path for the default lint.
tmp = temp_dir()
with open(os.path.join(tmp, "lnt"), "w") as f:
    f.write("#version 100\nprecision mediump float;\nvoid main() { gl_FragColor = vec4(1.0); }\n")
rc, _, err = run("lnt", "--stage", "frag", "--no-cache", cwd=tmp)
check(rc == 0 and "unknown command" not in err, f"an existing file named lnt is linted: {err!r}")
for word in ("lnt.frag", "lnt/", "no_such_shader_folder"):
    rc, _, err = run(word)
    check(rc == 2 and "unknown command" not in err and "no such file" in err,
          f"`tierlint {word}` is a missing path, not a command: {err!r}")

# CLI11's errors: the tierlint: prefix, where --help is, a did-you-mean for an
# unknown option near a known one.
rc, _, err = run("lint", SHADER, "--gpuu", "mali-400-mp")
check(rc == 2 and err.startswith("tierlint: error: ") and "--gpuu (did you mean --gpu?)" in err,
      f"--gpuu suggests --gpu: {rc} {err!r}")
check("`tierlint lint --help`" in err, f"the error says where the options are listed: {err!r}")
rc, _, err = run(SHADER, "--no-cach")
check(rc == 2 and "(did you mean --no-cache?)" in err,
      f"the default lint suggests its options too: {err!r}")
rc, _, err = run("models", "--formt", "json")
check(rc == 2 and "(did you mean --format?)" in err and "`tierlint models --help`" in err,
      f"models --formt suggests --format: {err!r}")
rc, _, err = run("lint", SHADER, "--xyzzy")
check(rc == 2 and err.startswith("tierlint: error: ") and "did you mean" not in err,
      f"an option near none gets no suggestion: {err!r}")
rc, _, err = run("lint", SHADER, "--format", "yaml")
check(rc == 2 and err.startswith("tierlint: error: --format: yaml not in"),
      f"a bad value keeps CLI11's words behind the prefix: {err!r}")
rc, _, err = run()
check(rc == 2 and err.startswith("tierlint: error: a subcommand is required"),
      f"no arguments: prefixed: {err!r}")
rc, out, _ = run("--help")
check(rc == 0 and "lint" in out, "--help still prints the help and exits 0")

# --timeout: a positive number of seconds, said without DBL_MAX spelled out.
for value in ("0", "-1"):
    rc, _, err = run("lint", SHADER, "--timeout", value)
    check(rc == 2 and "tierlint: error: --timeout wants a positive number of seconds" in err and
          "179769" not in err, f"--timeout {value} is refused in words: {err!r}")
rc, _, err = run("lint", SHADER, "--timeout", "30", "--no-cache")
check(rc == 0, f"--timeout 30 still runs: {err!r}")

# -j: a negative count is refused (it used to wrap around to 2^64-3 threads).
rc, _, err = run("lint", SHADER, "-j", "-3")
check(rc == 2 and "tierlint: error: -j/--jobs wants a number of worker threads" in err,
      f"-j -3 is refused: {rc} {err!r}")
rc, _, err = run("lint", SHADER, "-j", "0", "--no-cache")
check(rc == 0, f"-j 0 (the machine's cores) still runs: {err!r}")

# The unsigned limits: a negative or non-numeric value is refused, naming the
# option, not wrapped around to 2^64 - N (no limit at all).
for option in ("--max-variants", "--max-file-size", "--max-macro-expansion"):
    for value in ("-3", "many"):
        rc, _, err = run("lint", SHADER, option, value)
        check(rc == 2 and f"tierlint: error: {option}: wants a whole number, 0 or more, not '{value}'"
              in err and "179769" not in err, f"{option} {value} is refused in words: {err!r}")
rc, _, err = run("lint", SHADER, "--max-variants", "16", "--max-file-size", "100000", "--no-cache")
check(rc == 0, f"whole-number limits still run: {err!r}")


def lint_on_terminal(term):
    """The text lint writes when stdout is a terminal with TERM=term."""
    env = dict(os.environ, TERM=term)
    env.pop("NO_COLOR", None)
    leader, follower = pty.openpty()
    proc = subprocess.Popen([TIERLINT, "lint", SHADER, "--no-cache"], cwd=SOURCE, env=env,
                            stdout=follower, stderr=subprocess.DEVNULL)
    os.close(follower)
    chunks = []
    while True:
        try:
            chunk = os.read(leader, 65536)
        except OSError:  # EIO: the terminal's other end is closed
            break
        if not chunk:
            break
        chunks.append(chunk)
    os.close(leader)
    proc.wait(timeout=600)
    return b"".join(chunks).decode(errors="replace")


# Colour on a terminal, except TERM=dumb (NO_COLOR and pipes were already honoured).
check("\x1b[" in lint_on_terminal("xterm"), "a terminal with TERM=xterm gets colour")
check("\x1b[" not in lint_on_terminal("dumb"), "TERM=dumb gets no colour")
rc, out, _ = run("lint", SHADER, "--color", "always", "--no-cache", env={"TERM": "dumb"})
check("\x1b[" in out, "--color always still colours with TERM=dumb")

finish("misspelled commands and options, --timeout, -j and TERM=dumb are handled")
