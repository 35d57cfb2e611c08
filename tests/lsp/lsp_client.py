"""A small LSP client for the protocol tests (run by ctest: python3 test_x.py TIERLINT SOURCE_DIR).

It frames messages itself (so a test can also send broken frames), reads the
server's messages on a thread, and waits for a response or a notification with
a deadline, so a server that stops answering fails the test instead of hanging it.
"""
import json
import os
import queue
import subprocess
import sys
import tempfile
import threading
import time

TIERLINT = os.path.abspath(sys.argv[1])
SOURCE = os.path.abspath(sys.argv[2])
SKIP = 77
WAIT = 60  # seconds: an analysis on a loaded 2-core machine

_failures = []


def check(condition, message):
    if not condition:
        _failures.append(message)
        print("FAIL:", message)


def fail(message):
    print("FAIL:", message)
    sys.exit(1)


def finish(label):
    if _failures:
        print(f"{len(_failures)} failed")
        sys.exit(1)
    print(f"ok: {label}")
    sys.exit(0)


def temp_dir():
    return tempfile.mkdtemp(prefix="tierlint_lsp_test_")


def uri_of(path):
    return "file://" + os.path.abspath(path)


def frame(message):
    body = json.dumps(message).encode()
    return b"Content-Length: %d\r\n\r\n" % len(body) + body


class Server:
    def __init__(self, env=None, args=()):
        full_env = dict(os.environ)
        if env:
            full_env.update(env)
        self.proc = subprocess.Popen([TIERLINT, "lsp", *args], stdin=subprocess.PIPE,
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                     env=full_env)
        self.messages = queue.Queue()
        self.seen = []  # every message read, in order
        self.next_id = 1
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self):
        out = self.proc.stdout
        while True:
            headers = {}
            while True:
                line = out.readline()
                if not line:
                    self.messages.put(None)
                    return
                line = line.decode().rstrip("\r\n")
                if not line:
                    break
                name, _, value = line.partition(":")
                headers[name.strip().lower()] = value.strip()
            body = out.read(int(headers["content-length"]))
            message = json.loads(body)
            self.messages.put(message)

    def write(self, data):
        self.proc.stdin.write(data)
        self.proc.stdin.flush()

    def send(self, message):
        self.write(frame(message))

    def notify(self, method, params):
        self.send({"jsonrpc": "2.0", "method": method, "params": params})

    def request(self, method, params, wait=True):
        rid = self.next_id
        self.next_id += 1
        self.send({"jsonrpc": "2.0", "id": rid, "method": method, "params": params})
        return self.response(rid) if wait else rid

    def next_message(self, what, timeout=WAIT):
        deadline = time.time() + timeout
        while True:
            left = deadline - time.time()
            if left <= 0:
                fail(f"no {what} within {timeout} s")
            try:
                m = self.messages.get(timeout=left)
            except queue.Empty:
                fail(f"no {what} within {timeout} s")
            if m is None:
                fail(f"the server closed its output before {what}; stderr:\n"
                     + self.proc.stderr.read().decode()[-2000:])
            self.seen.append(m)
            return m

    def response(self, rid, timeout=WAIT):
        for m in self.seen:
            if m.get("id") == rid and "method" not in m:
                return m
        while True:
            m = self.next_message(f"response to request {rid}", timeout)
            if m.get("id") == rid and "method" not in m:
                return m

    def notification(self, method, accept=lambda params: True, timeout=WAIT):
        """The next `method` notification whose params `accept` takes (earlier ones count)."""
        for m in self.seen:
            if m.get("method") == method and not m.get("_taken") and accept(m.get("params")):
                m["_taken"] = True
                return m["params"]
        while True:
            m = self.next_message(f"{method} notification", timeout)
            if m.get("method") == method and accept(m.get("params")):
                m["_taken"] = True
                return m["params"]

    def initialize(self, options=None):
        result = self.request("initialize", {"processId": os.getpid(), "rootUri": None,
                                             "capabilities": {},
                                             "initializationOptions": options or {}})
        self.notify("initialized", {})
        return result

    def open(self, path, text, version=1):
        self.notify("textDocument/didOpen", {"textDocument": {
            "uri": uri_of(path), "languageId": "glsl", "version": version, "text": text}})

    def change(self, path, text, version):
        self.notify("textDocument/didChange", {
            "textDocument": {"uri": uri_of(path), "version": version},
            "contentChanges": [{"text": text}]})

    def diagnostics(self, path, version=None):
        uri = uri_of(path)
        return self.notification(
            "textDocument/publishDiagnostics",
            lambda p: p["uri"] == uri and (version is None or p.get("version") == version))

    def stop(self):
        """shutdown + exit; the exit status."""
        reply = self.request("shutdown", None)
        check(reply.get("result", "missing") is None, f"shutdown answered {reply}")
        self.notify("exit", None)
        try:
            return self.proc.wait(timeout=WAIT)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            fail("the server did not exit after shutdown/exit")
