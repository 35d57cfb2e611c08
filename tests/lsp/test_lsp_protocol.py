"""`tierlint lsp` over its stdio, as an editor drives it: initialize, diagnostics on open
and change, stale versions never published, cancellation, broken frames and messages
answered with errors while the server keeps serving, a glslang crash survived, the
editor features (hover, inlay hints, code lenses, code actions) and shutdown/exit.

Expectations come from the CLI on the same shader (`tierlint lint --format json`), not
from numbers written here: the server must say what the CLI says, where the editor
puts it (0-based lines, UTF-16 columns).
"""
import json
import os
import subprocess
import time

from lsp_client import (SOURCE, TIERLINT, WAIT, Server, check, fail, finish, frame,
                        temp_dir, uri_of)

tmp = temp_dir()
# The fixture's hazard with non-ASCII text before the finding on its line: the
# column the editor gets is in UTF-16 code units, not bytes.
DIVISOR_LINE = "  float bad /* ½ 😀 */ = NoL / max(4.0 * NoL * NoV, 0.00001);"
SHADER = f"""#version 100
precision mediump float;
varying vec3 vNormal;
varying vec3 vView;
varying vec3 vLight;
void main() {{
  vec3 N = normalize(vNormal);
  float NoV = clamp(dot(N, normalize(vView)), 0.0, 1.0);
  float NoL = clamp(dot(N, normalize(vLight)), 0.0, 1.0);
{DIVISOR_LINE}
  gl_FragColor = vec4(bad);
}}
"""
DIVISOR_LINE_INDEX = SHADER.split("\n").index(DIVISOR_LINE)
RULE = "fp16-divisor-underflow"
GPUS = ["mali-400-mp"]
path = os.path.join(tmp, "brdf.frag")
with open(path, "w") as f:
    f.write(SHADER)
uri = uri_of(path)


def cli_findings(file, gpus):
    proc = subprocess.run([TIERLINT, "lint", "--format", "json", "--gpu", ",".join(gpus), file],
                          capture_output=True, text=True, timeout=600)
    return json.loads(proc.stdout)["findings"]


def utf16(text):
    return len(text.encode("utf-16-le")) // 2


def with_rule(diagnostics, rule):
    return [d for d in diagnostics if d.get("code") == rule]


# --- initialize, diagnostics on open --------------------------------------------------
server = Server()
init = server.initialize({"gpus": GPUS, "debounceMs": 50})
caps = init["result"]["capabilities"]
check(caps.get("textDocumentSync", {}).get("change") == 1, f"full sync: {caps}")
for cap in ("hoverProvider", "inlayHintProvider", "codeLensProvider", "codeActionProvider"):
    check(bool(caps.get(cap)), f"{cap} advertised: {caps}")
check(init["result"]["serverInfo"]["name"] == "tierlint", f"serverInfo: {init['result']}")

server.open(path, SHADER)
published = server.diagnostics(path, version=1)
expected = [f for f in cli_findings(path, GPUS) if f["rule"] == RULE]
check(len(expected) == 1, f"the CLI finds one {RULE} on {path}: {expected}")
found = with_rule(published["diagnostics"], RULE)
check(len(found) == 1, f"one {RULE} diagnostic on open: {published}")
if expected and found:
    d, f = found[0], expected[0]
    line_text = SHADER.split("\n")[f["line"] - 1]
    want = {"line": f["line"] - 1,
            "character": utf16(line_text.encode()[:f["column"] - 1].decode())}
    check(d["range"]["start"] == want, f"range start {d['range']['start']}, wanted {want}")
    check(d["message"] == f"{f['message']} (on {', '.join(f['models'])})",
          f"message {d['message']!r} vs the CLI's {f['message']!r} on {f['models']}")
    check(d["severity"] == {"error": 1, "warning": 2, "note": 3}[f["severity"]],
          f"severity {d['severity']} for {f['severity']}")
    check(d["codeDescription"]["href"].endswith(f"/docs/rules/{RULE}.md"),
          f"href {d['codeDescription']}")
    related = [r["message"] for r in d.get("relatedInformation", [])]
    check(related == f["notes"], f"related information {related} vs notes {f['notes']}")
    check(all(r["location"]["uri"] == uri for r in d.get("relatedInformation", [])),
          "related information points into the document")

# --- hover, inlay hints, code lens -------------------------------------------------------
hover = server.request("textDocument/hover", {"textDocument": {"uri": uri},
                                              "position": {"line": DIVISOR_LINE_INDEX,
                                                           "character": 3}})
value = (hover.get("result") or {}).get("contents", {}).get("value", "")
check("mali-400-mp" in value and "simple op" in value and "ALU cyc" in value,
      f"hover names the GPU and the line's ops: {hover}")
blank = server.request("textDocument/hover", {"textDocument": {"uri": uri},
                                              "position": {"line": 1, "character": 0}})
check(blank.get("result", "missing") is None, f"no hover on a line that issues nothing: {blank}")
hints = server.request("textDocument/inlayHint", {
    "textDocument": {"uri": uri},
    "range": {"start": {"line": 0, "character": 0}, "end": {"line": 100, "character": 0}}})
hint_lines = {h["position"]["line"]: h for h in hints.get("result") or []}
check(DIVISOR_LINE_INDEX in hint_lines, f"an inlay hint on the divisor's line: {hints}")
if DIVISOR_LINE_INDEX in hint_lines:
    h = hint_lines[DIVISOR_LINE_INDEX]
    check(h["label"].startswith("≈") and h["label"].endswith("cyc mali-400-mp"),
          f"hint label {h['label']!r}")
    check(h["position"]["character"] == utf16(DIVISOR_LINE), f"hint at the line's end: {h}")
check(1 not in hint_lines, f"no hint on the precision line: {hints}")
lenses = server.request("textDocument/codeLens", {"textDocument": {"uri": uri}})
titles = [l["command"]["title"] for l in lenses.get("result") or []]
main_line = SHADER.split("\n").index("void main() {")
check(len(titles) == 1 and titles[0].startswith("mid: mali-400-mp ") and "% of budget" in titles[0],
      f"one lens for mali-400-mp's tier: {lenses}")
check(all(l["range"]["start"]["line"] == main_line for l in lenses.get("result") or []),
      f"lenses on main(): {lenses}")

# --- code actions: the suppression and the floor, applied, make the finding go ----------
if found:
    actions = server.request("textDocument/codeAction", {
        "textDocument": {"uri": uri}, "range": found[0]["range"],
        "context": {"diagnostics": found}})["result"]
    by_title = {a["title"]: a for a in actions}
    suppress = [a for t, a in by_title.items() if t.startswith("Suppress")]
    floor = [a for t, a in by_title.items() if "1e-4" in t]
    check(len(suppress) == 1 and len(floor) == 1, f"a suppression and a floor: {list(by_title)}")

    def applied(action, text):
        lines = text.split("\n")
        for edit in action["edit"]["changes"][uri]:
            s, e = edit["range"]["start"], edit["range"]["end"]
            check(s["line"] == e["line"], f"one-line edit {edit}")
            line = lines[s["line"]]
            units = line.encode("utf-16-le")
            before = units[:2 * s["character"]].decode("utf-16-le")
            after = units[2 * e["character"]:].decode("utf-16-le")
            lines[s["line"]] = before + edit["newText"] + after
        return "\n".join(lines)

    version = 1
    for action in suppress + floor:
        version += 1
        server.change(path, applied(action, SHADER), version)
        after = server.diagnostics(path, version=version)
        check(not with_rule(after["diagnostics"], RULE),
              f"{action['title']!r} removes the finding: {after}")
    check("0.00001" not in applied(floor[0], SHADER) and "1e-4" in applied(floor[0], SHADER),
          "the floor raises the guard to 1e-4")
    # Back to the hazard for what follows.
    version += 1
    server.change(path, SHADER, version)
    check(with_rule(server.diagnostics(path, version=version)["diagnostics"], RULE),
          "the finding is back with the original text")

# --- didChangeConfiguration switches the GPUs -------------------------------------------
server.notify("workspace/didChangeConfiguration", {"settings": {"tierlint": {"gpus": ["tegra-3"]}}})
switched = server.diagnostics(path)
check(not with_rule(switched["diagnostics"], RULE) and not with_rule(
    [{"code": f["rule"]} for f in cli_findings(path, ["tegra-3"])], RULE),
      f"on tegra-3 (FP32) neither the CLI nor the server reports {RULE}: {switched}")
hover = server.request("textDocument/hover", {"textDocument": {"uri": uri},
                                              "position": {"line": DIVISOR_LINE_INDEX,
                                                           "character": 0}})
value = (hover.get("result") or {}).get("contents", {}).get("value", "")
check("tegra-3" in value and "mali-400-mp" not in value, f"hover on the new GPUs: {value}")
server.notify("workspace/didChangeConfiguration", {"settings": {"tierlint": {"gpus": ["no-such-gpu"]}}})
unknown = server.diagnostics(path)
check(any("no-such-gpu" in d["message"] and d["severity"] == 1 for d in unknown["diagnostics"]),
      f"an unknown GPU id is an error naming it: {unknown}")
server.notify("workspace/didChangeConfiguration", {"settings": {"tierlint": {"gpus": 3}}})
message = server.notification("window/showMessage")
check("gpus" in message["message"], f"a setting of the wrong type is named: {message}")

# --- framing: split reads, several messages in one read, bad frames ---------------------
data = frame({"jsonrpc": "2.0", "id": 900, "method": "no/such"})
for i in range(0, len(data), 7):  # a message arriving in pieces
    server.write(data[i:i + 7])
    time.sleep(0.002)
check(server.response(900)["error"]["code"] == -32601, "split message answered (method not found)")
server.write(frame({"jsonrpc": "2.0", "id": 901, "method": "no/such"}) +
             frame({"jsonrpc": "2.0", "id": 902, "method": "no/such"}))
check(server.response(901).get("error") and server.response(902).get("error"),
      "two messages in one write both answered")
server.write(b"X-Junk: " + b"a" * 20000 + b"\r\n\r\n")
err = server.next_message("the error for a huge header")
check(err.get("error", {}).get("code") == -32700 and "header" in err["error"]["message"],
      f"huge header: parse error: {err}")
server.write(b"Content-Length: twelve\r\n\r\n{\"jsonrpc\":1}")
err = server.next_message("the error for a bad Content-Length")
check(err.get("error", {}).get("code") == -32700 and err.get("id", "missing") is None,
      f"bad Content-Length: parse error with id null: {err}")
body = b"{not json"
server.write(b"Content-Length: %d\r\n\r\n" % len(body) + body)
err = server.next_message("the error for a body that is not JSON")
check(err.get("error", {}).get("code") == -32700, f"not JSON: parse error: {err}")
server.send({"jsonrpc": "2.0", "id": 9007})
err = server.response(9007)
check(err.get("error", {}).get("code") == -32600, f"no method: invalid request: {err}")
server.send([1, 2])
err = server.next_message("the error for an array")
check(err.get("error", {}).get("code") == -32600, f"an array: invalid request: {err}")
bad = server.request("textDocument/hover", {"textDocument": {"uri": uri},
                                            "position": {"line": "ten", "character": 0}})
check(bad.get("error", {}).get("code") == -32602, f"a field of the wrong type: invalid params: {bad}")
server.notify("textDocument/didOpen", {"textDocument": {"uri": uri, "version": "one", "text": 5}})
alive = server.request("textDocument/hover", {"textDocument": {"uri": uri},
                                              "position": {"line": DIVISOR_LINE_INDEX,
                                                           "character": 0}})
check("result" in alive, f"still serving after broken messages: {alive}")
check(server.stop() == 0, "exit after shutdown: status 0")

# --- stale versions are never published -------------------------------------------------
server = Server()
server.initialize({"gpus": GPUS, "debounceMs": 300})
fixed = SHADER.replace("0.00001", "0.0001")
open_msg = {"jsonrpc": "2.0", "method": "textDocument/didOpen", "params": {"textDocument": {
    "uri": uri, "languageId": "glsl", "version": 1, "text": SHADER}}}
changes = [{"jsonrpc": "2.0", "method": "textDocument/didChange", "params": {
    "textDocument": {"uri": uri, "version": v}, "contentChanges": [{"text": t}]}}
    for v, t in ((2, SHADER + "\n"), (3, fixed))]
server.write(frame(open_msg) + b"".join(frame(c) for c in changes))
last = server.diagnostics(path, version=3)
check(not with_rule(last["diagnostics"], RULE), f"version 3's text is what was analyzed: {last}")
time.sleep(1)
hover = server.request("textDocument/hover", {"textDocument": {"uri": uri},
                                              "position": {"line": 0, "character": 0}})
versions = [m["params"].get("version") for m in server.seen
            if m.get("method") == "textDocument/publishDiagnostics"]
check(versions == [3], f"only the newest version published: {versions}")

# --- $/cancelRequest answers a waiting request with RequestCancelled --------------------
server.send({"jsonrpc": "2.0", "method": "workspace/didChangeConfiguration",
             "params": {"settings": {"tierlint": {"debounceMs": 3000}}}})
server.diagnostics(path, version=3)
server.change(path, SHADER, 4)
rid = server.request("textDocument/hover", {"textDocument": {"uri": uri},
                                            "position": {"line": 0, "character": 0}}, wait=False)
server.notify("$/cancelRequest", {"id": rid})
reply = server.response(rid, timeout=2)
check(reply.get("error", {}).get("code") == -32800, f"cancelled: RequestCancelled: {reply}")
# A request of the wrong shape while its document's analysis is pending (the
# 3 s debounce): its own error at once, and the server goes on serving.
bad = server.request("textDocument/hover", {"textDocument": {"uri": uri},
                                            "position": {"line": "ten", "character": 0}})
check(bad.get("error", {}).get("code") == -32602, f"pending, wrong type: invalid params: {bad}")
# Requests after shutdown are refused; exit without shutdown is status 1.
server.request("shutdown", None)
late = server.request("textDocument/hover", {"textDocument": {"uri": uri},
                                             "position": {"line": 0, "character": 0}})
check(late.get("error", {}).get("code") == -32600, f"a request after shutdown: {late}")
server.notify("exit", None)
check(server.proc.wait(timeout=WAIT) == 0, "exit after shutdown: 0")

server = Server()
early = server.request("textDocument/hover", {"textDocument": {"uri": uri},
                                              "position": {"line": 0, "character": 0}})
check(early.get("error", {}).get("code") == -32002, f"before initialize: {early}")
server.initialize()
server.notify("exit", None)
check(server.proc.wait(timeout=WAIT) == 1, "exit without shutdown: status 1")
server = Server()
server.initialize()
server.proc.stdin.close()
check(server.proc.wait(timeout=WAIT) == 1, "end of input without shutdown: status 1")

# --- a glslang crash costs one analysis, not the server ----------------------------------
crash_path = os.path.join(tmp, "crash_me.frag")
with open(crash_path, "w") as f:
    f.write(SHADER)
server = Server(env={"TIERLINT_FAULT_INJECT": "crash:crash_me"})
server.initialize({"gpus": GPUS})
server.open(crash_path, SHADER)
crashed = server.diagnostics(crash_path, version=1)
errors = [d for d in crashed["diagnostics"] if d["severity"] == 1]
check(errors and any("crash" in d["message"] for d in errors),
      f"the crash is an error diagnostic: {crashed}")
check(server.proc.poll() is None, "the server survived the crash")
server.open(path, SHADER)
after_crash = server.diagnostics(path, version=1)
check(with_rule(after_crash["diagnostics"], RULE), f"the next document is analyzed: {after_crash}")
check(server.stop() == 0, "clean exit after a crash")

# --- the .tierlint.json found upward chooses the GPUs when the settings do not ----------
project = os.path.join(tmp, "project")
os.makedirs(os.path.join(project, "shaders"))
with open(os.path.join(project, ".tierlint.json"), "w") as f:
    json.dump({"models": ["g6x30"], "rules": {RULE: "error"}}, f)
configured = os.path.join(project, "shaders", "brdf.frag")
with open(configured, "w") as f:
    f.write("// not what the editor has\n")
server = Server()
server.initialize()
server.open(configured, SHADER)  # the buffer, not the file on disk, is analyzed
published = server.diagnostics(configured, version=1)
on_disk = [f for f in cli_findings(configured, ["g6x30"]) if f["rule"] == RULE]
check(not on_disk, f"the file on disk has no {RULE}: the finding is the buffer's")
hover = server.request("textDocument/hover", {"textDocument": {"uri": uri_of(configured)},
                                              "position": {"line": DIVISOR_LINE_INDEX,
                                                           "character": 0}})
value = (hover.get("result") or {}).get("contents", {}).get("value", "")
check("| g6x30 |" in value and value.count("| high |") == 1, f"the config's one GPU: {value}")
found = with_rule(published["diagnostics"], RULE)
check(found and all(d["severity"] == 1 for d in found),
      f"the config's severity for {RULE} (error): {published}")
check(server.stop() == 0, "clean exit")

finish("tierlint lsp protocol")
