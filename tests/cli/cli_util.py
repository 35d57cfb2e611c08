"""Shared helpers for the end-to-end CLI tests (run by ctest: python3 test_x.py TIERLINT SOURCE_DIR)."""
import json
import os
import subprocess
import sys
import tempfile

TIERLINT = os.path.abspath(sys.argv[1])
SOURCE = os.path.abspath(sys.argv[2])
SHARED = os.path.join(os.path.dirname(SOURCE), "shared")
SKIP = 77


def run(*args, cwd=None, env=None, check_rc=None):
    """Runs tierlint; returns (returncode, stdout, stderr)."""
    full_env = dict(os.environ)
    full_env.pop("NO_COLOR", None)
    if env:
        full_env.update(env)
    proc = subprocess.run([TIERLINT, *args], cwd=cwd or SOURCE, env=full_env,
                          capture_output=True, text=True, timeout=600)
    if check_rc is not None and proc.returncode != check_rc:
        fail(f"tierlint {' '.join(args)}: exit {proc.returncode}, wanted {check_rc}\n"
             f"stdout:\n{proc.stdout[-3000:]}\nstderr:\n{proc.stderr[-3000:]}")
    return proc.returncode, proc.stdout, proc.stderr


def run_json(*args, **kwargs):
    rc, out, err = run(*args, **kwargs)
    try:
        return rc, json.loads(out), err
    except json.JSONDecodeError as e:
        fail(f"tierlint {' '.join(args)} printed no JSON ({e}):\n{out[:2000]}\n{err[:2000]}")


_failures = []


def fail(message):
    print("FAIL:", message)
    sys.exit(1)


def check(condition, message):
    if not condition:
        _failures.append(message)
        print("FAIL:", message)


def finish(passed_label):
    if _failures:
        print(f"{len(_failures)} failed")
        sys.exit(1)
    print(f"ok: {passed_label}")
    sys.exit(0)


def temp_dir():
    return tempfile.mkdtemp(prefix="tierlint_test_")


def validator(schema_path, also=()):
    """A validator for the schema; `also`: the schema files its $refs name by $id."""
    import jsonschema
    with open(schema_path) as f:
        schema = json.load(f)
    cls = jsonschema.validators.validator_for(schema)
    if not also:
        return cls(schema)
    others = []
    for path in also:
        with open(path) as f:
            others.append(json.load(f))
    try:  # jsonschema >= 4.18
        from referencing import Registry, Resource
        registry = Registry().with_resources(
            (s["$id"], Resource.from_contents(s)) for s in [schema, *others])
        return cls(schema, registry=registry)
    except ImportError:  # Debian 12's 4.10
        store = {s["$id"]: s for s in [schema, *others]}
        return cls(schema, resolver=jsonschema.RefResolver.from_schema(schema, store=store))
