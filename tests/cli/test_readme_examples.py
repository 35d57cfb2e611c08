"""The README's example outputs are real: every ```text block that starts with
`$ tierlint ...` holds what that command prints, byte for byte. TIERLINT_UPDATE_GOLDEN=1
rewrites the blocks from the current build instead."""
import os
import re
import shlex

from cli_util import SOURCE, check, finish, run

README = os.path.join(SOURCE, "README.md")
with open(README) as f:
    text = f.read()

BLOCK = re.compile(r"```text\n(\$ tierlint .*?)```", re.S)
updated, examples, last = [], 0, 0
for match in BLOCK.finditer(text):
    body = match.group(1)
    lines = body.split("\n")
    command = []
    while lines:
        line = lines.pop(0)
        command.append(line.rstrip("\\").strip())
        if not line.endswith("\\"):
            break
    args = shlex.split(" ".join(command)[len("$ tierlint"):])
    expected = "\n".join(lines)
    _, out, _ = run(*args)
    examples += 1
    if os.environ.get("TIERLINT_UPDATE_GOLDEN"):
        updated.append(text[last:match.start(1)])
        updated.append(body[:len(body) - len(expected)] + out)
        last = match.end(1)
    else:
        check(out == expected, f"README example `tierlint {' '.join(args)}` prints what the README shows")

if os.environ.get("TIERLINT_UPDATE_GOLDEN"):
    updated.append(text[last:])
    with open(README, "w") as f:
        f.write("".join(updated))
check(examples >= 2, f"the README has its example outputs ({examples} found)")
finish(f"{examples} README examples")
