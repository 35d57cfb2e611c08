"""A real client: Debian's Neovim (0.7+), headless, with its built-in LSP client
(tests/lsp/neovim_client.lua) attached to `tierlint lsp` on shaders/brdf/proposed.frag.
What it got (diagnostics, hover, code lenses, inlay hints) must agree with the CLI on
the same shader and GPUs. Skipped, with the reason, when nvim is not installed
(scripts/install-deps.sh --test installs it). The results are printed, as an editor
user would read them.
"""
import json
import os
import shutil
import subprocess
import sys

from lsp_client import SKIP, SOURCE, TIERLINT, check, fail, finish, temp_dir

nvim = shutil.which("nvim")
if not nvim:
    print("skip: nvim is not installed (apt-get install neovim; scripts/install-deps.sh --test)")
    sys.exit(SKIP)

SHADER = os.path.join(SOURCE, "shaders", "brdf", "proposed.frag")
GPUS = ["mali-400-mp", "g6x30"]
HOVER = "float specTerm = r4 /"
out = os.path.join(temp_dir(), "nvim.json")
env = dict(os.environ, TIERLINT=TIERLINT, SHADER=SHADER, OUT=out, GPUS=",".join(GPUS),
           HOVER_PATTERN=HOVER, XDG_STATE_HOME=temp_dir(), XDG_DATA_HOME=temp_dir())
proc = subprocess.run([nvim, "--headless", "--clean", "-n", "-u", "NONE", "-c",
                       "luafile " + os.path.join(SOURCE, "tests", "lsp", "neovim_client.lua")],
                      env=env, capture_output=True, text=True, timeout=600)
if not os.path.exists(out):
    fail(f"nvim wrote no results (exit {proc.returncode}):\n{proc.stdout[-2000:]}\n"
         f"{proc.stderr[-2000:]}")
with open(out) as f:
    got = json.load(f)
check(not got.get("errors"), f"the client's errors: {got.get('errors')}")

lint = subprocess.run([TIERLINT, "lint", "--format", "json", "--gpu", ",".join(GPUS), SHADER],
                      capture_output=True, text=True, timeout=600, cwd=SOURCE)
findings = [f for f in json.loads(lint.stdout)["findings"]
            if os.path.join(SOURCE, f["file"]) == SHADER]
lines = open(SHADER, encoding="utf-8").read().split("\n")

diagnostics = got.get("diagnostics") or []
# Neovim's own view of them (vim.diagnostic.get): what the user sees.
nvim_view = sorted((d["lnum"], d.get("code") or "") for d in got.get("nvim_diagnostics") or [])
check(sorted((f["line"] - 1, f["rule"]) for f in findings) == nvim_view,
      f"Neovim shows the CLI's findings: {nvim_view} vs "
      f"{[(f['line'] - 1, f['rule']) for f in findings]}")
check(all(d.get("codeDescription", {}).get("href", "").endswith(f"/docs/rules/{d['code']}.md")
          for d in diagnostics if d.get("code")), "every finding links its rule's docs")

hover = (got.get("hover") or {}).get("contents", {}).get("value", "")
check(lines[got.get("hover_line", 0)].lstrip().startswith(HOVER), "hovered the division's line")
check(all(g in hover for g in GPUS) and "simple op" in hover and "complex op" in hover,
      f"hover: every chosen GPU and what the line issues:\n{hover}")
lenses = [l["command"]["title"] for l in got.get("code_lens") or []]
check(any("mali-400-mp" in t for t in lenses) and any("g6x30" in t for t in lenses),
      f"code lenses name the GPUs: {lenses}")
check(all(lines[l["range"]["start"]["line"]].startswith("void main(")
          for l in got.get("code_lens") or []), "code lenses on main()")
hints = got.get("inlay_hints") or []
check(hints, "inlay hints on costly lines")
for h in hints:
    line = lines[h["position"]["line"]]
    check(h["label"].startswith("≈") and "mali-400-mp" in h["label"] and "g6x30" in h["label"],
          f"hint {h['label']!r}")
    check(line.strip() and not line.strip().startswith("//"), f"a hint on code: {line!r}")

print("== diagnostics (Neovim's vim.diagnostic.get) ==")
for d in got.get("nvim_diagnostics") or []:
    print(f"{d['lnum'] + 1}:{d['col'] + 1}: [{d.get('code')}] {d['message']}")
print("== inlay hints ==")
for h in hints:
    print(f"{h['position']['line'] + 1}: {lines[h['position']['line']].strip()}    {h['label']}")
print("== code lenses ==")
for t in lenses:
    print(t)
print(f"== hover on line {got.get('hover_line', 0) + 1} ==")
print(hover)
finish("Neovim's LSP client on shaders/brdf/proposed.frag")
