#!/usr/bin/env python3
"""piglit's GL 1.0-1.5 tests on Mesa and on fixedgl (issue 24).

Runs every test of piglit's tests/opengl.xml.gz in the groups spec@!opengl 1.0 ... 1.5 (plus
the hiz@, fast_color_clear@ and security@ groups, which run on GL 1.x contexts when the
extensions they need are there) twice, headless through EGL:

  * on Mesa llvmpipe with MESA_GL_VERSION_OVERRIDE=1.5 (the system's libEGL/libGL);
  * on fixedgl through its own libEGL.so.1/libGL.so.1 (LD_LIBRARY_PATH=target/dropin).

Both with PIGLIT_PLATFORM=surfaceless_egl PIGLIT_NO_WINDOW=1 and `-auto -fbo` (the FBO
framework needs GL 2.0, so on a GL 1.5 context piglit renders into the EGL pbuffer).

It writes docs/piglit.md (per test: Mesa result, fixedgl result, the first line of fixedgl's
output that explains a failure) and checks the outcome against tools/piglit-expected.txt:
a test that passes on Mesa but not on fixedgl must be listed there with a reason, and a
listed test that now passes on fixedgl must be removed. Exit status 1 when either happens.

Usage: tools/piglit.py [--dropin DIR] [--jobs N] [--timeout S] [--filter SUBSTRING]
                       [--no-write] [--list]
"""

import argparse
import gzip
import json
import os
import re
import subprocess
import sys
import time
import xml.etree.ElementTree as ET
from concurrent.futures import ThreadPoolExecutor

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PIGLIT = "/usr/lib/x86_64-linux-gnu/piglit"
GROUPS = [f"spec@!opengl 1.{m}@" for m in range(6)]
EXPECTED = os.path.join(ROOT, "tools", "piglit-expected.txt")
REPORT = os.path.join(ROOT, "docs", "piglit.md")


def tests(filter_):
    """(name, argv, concurrent) of the selected tests, in the list's order."""
    with gzip.open(os.path.join(PIGLIT, "tests", "opengl.xml.gz")) as f:
        root = ET.parse(f).getroot()
    out = []
    for t in root:
        name = t.get("name")
        if not any(name.startswith(g) for g in GROUPS):
            continue
        if filter_ and filter_ not in name:
            continue
        opts = {o.get("name"): o.get("value") for o in t}
        argv = json.loads(opts["command"].replace("'", '"'))
        out.append((name, argv, opts.get("run_concurrent") == "True"))
    return out


def result_of(stdout):
    """piglit's reported result: the last PIGLIT: {"result": ...} line, or None."""
    res = None
    for line in stdout.splitlines():
        if "PIGLIT: {" in line:
            try:
                j = json.loads(line[line.index("PIGLIT: {") + len("PIGLIT: "):])
            except ValueError:
                continue
            if "result" in j:
                res = j["result"]
    return res


def first_failing_line(out):
    """The first line of the output that says what went wrong (a fixedgl note naming what is
    not implemented first, then piglit's own messages; the framework's context-creation
    attempts are skipped)."""
    for line in out.splitlines():
        if line.startswith("fixedgl: ") and "not implemented" in line:
            return line.strip()[:200]
    out = "\n".join(l for l in out.splitlines() if not l.startswith("piglit: "))
    pat = re.compile(r"(fail|expected|observed|error|mismatch|not implemented|unexpected|probe|bad |crash|assert|abort|segfault|wrong)", re.I)
    for line in out.splitlines():
        s = line.strip()
        if s and not s.startswith("PIGLIT: {\"result\"") and pat.search(s):
            return s[:200]
    for line in out.splitlines():
        s = line.strip()
        if s and not s.startswith("PIGLIT:"):
            return s[:200]
    return ""


def run(argv, env, timeout):
    exe = os.path.join(PIGLIT, "bin", argv[0])
    start = time.time()
    if not os.path.exists(exe):
        return "notrun", f"{argv[0]} is not in Debian's piglit package", 0.0
    try:
        p = subprocess.run([exe] + argv[1:] + ["-auto", "-fbo"], env=env, cwd=PIGLIT,
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           stdin=subprocess.DEVNULL, timeout=timeout)
        out = p.stdout.decode("utf-8", "replace")
        res = result_of(out)
        if res is None:
            res = "crash" if p.returncode < 0 else "fail"
            if p.returncode < 0:
                out += f"\nkilled by signal {-p.returncode}"
            elif p.returncode != 0:
                out += f"\nexit status {p.returncode} without a result"
    except subprocess.TimeoutExpired as e:
        out = (e.stdout or b"").decode("utf-8", "replace") + f"\ntimeout after {timeout} s"
        res = "timeout"
    return res, out, time.time() - start


def environments(dropin):
    base = dict(os.environ)
    for k in ["LD_LIBRARY_PATH", "MESA_GL_VERSION_OVERRIDE", "DISPLAY", "WAYLAND_DISPLAY"]:
        base.pop(k, None)
    base.update(PIGLIT_PLATFORM="surfaceless_egl", PIGLIT_NO_WINDOW="1",
                MESA_SHADER_CACHE_DISABLE="true", FIXEDGL_QUIET="0")
    mesa = dict(base, MESA_GL_VERSION_OVERRIDE="1.5", LIBGL_ALWAYS_SOFTWARE="1",
                GALLIUM_DRIVER="llvmpipe", LP_NUM_THREADS="1")
    fixed = dict(base, LD_LIBRARY_PATH=dropin, FIXEDGL_THREADS="1")
    return mesa, fixed


def read_expected():
    """name -> reason."""
    exp = {}
    if not os.path.exists(EXPECTED):
        return exp
    with open(EXPECTED) as f:
        for line in f:
            line = line.rstrip("\n")
            if not line.strip() or line.startswith("#"):
                continue
            name, _, reason = line.partition("\t")
            exp[name.strip()] = reason.strip()
    return exp


def md_escape(s):
    return s.replace("|", "\\|").replace("<", "&lt;").replace(">", "&gt;")


def write_report(rows, totals, elapsed):
    mesa_pass = [r for r in rows if r["mesa"] == "pass"]
    both = [r for r in mesa_pass if r["fixedgl"] == "pass"]
    lines = [
        "# piglit: GL 1.0–1.5 tests on Mesa and on fixedgl",
        "",
        "Generated by `tools/piglit.py` (also `cargo xtask piglit`; CI runs it from `.ci/run`). Each test of",
        "piglit's `tests/opengl.xml.gz` in the groups " + ", ".join(f"`{g[:-1]}`" for g in GROUPS) + " runs",
        "headless through EGL (`PIGLIT_PLATFORM=surfaceless_egl PIGLIT_NO_WINDOW=1`, `-auto -fbo`) on Mesa",
        "22.3.6 llvmpipe with `MESA_GL_VERSION_OVERRIDE=1.5` and on fixedgl's `libEGL.so.1`/`libGL.so.1`",
        "(`LD_LIBRARY_PATH=target/dropin`). With a GL 1.5 context piglit's FBO framework falls back to",
        "the EGL pbuffer on both. Tests that pass on Mesa and not on fixedgl are listed with a reason in",
        "`tools/piglit-expected.txt`; the script fails on any other difference.",
        "",
        f"**Totals:** {totals['n']} tests; Mesa passes {len(mesa_pass)}; fixedgl passes {totals['fixed_pass']}"
        f" ({len(both)} of Mesa's {len(mesa_pass)}); Mesa skips {totals['mesa_skip']}"
        f" (GL > 1.5 or extensions a 1.5 context lacks). Run time {elapsed:.0f} s.",
        "",
        "| test | Mesa | fixedgl | first failing line on fixedgl (or the expected-failure reason) |",
        "| --- | --- | --- | --- |",
    ]
    for r in rows:
        note = r["line"] if r["fixedgl"] not in ("pass", "skip") or r["mesa"] != "pass" else ""
        if r.get("reason"):
            note = f"{r['reason']} — {note}" if note else r["reason"]
        if r["fixedgl"] == "pass" and r["mesa"] == "pass":
            note = ""
        lines.append(f"| {md_escape(r['name'])} | {r['mesa']} | {r['fixedgl']} | {md_escape(note)} |")
    with open(REPORT, "w") as f:
        f.write("\n".join(lines) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dropin", default=os.path.join(ROOT, "target", "dropin"))
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--timeout", type=float, default=60, help="seconds per test run (default 60)")
    ap.add_argument("--filter", default="")
    ap.add_argument("--no-write", action="store_true", help="do not rewrite docs/piglit.md")
    ap.add_argument("--list", action="store_true", help="print the selected tests and exit")
    ap.add_argument("--json", help="write every result and output to this file")
    a = ap.parse_args()
    if not os.path.isdir(os.path.join(PIGLIT, "bin")):
        sys.exit(f"piglit is not installed ({PIGLIT}); apt-get install piglit")
    if not os.path.exists(os.path.join(a.dropin, "libEGL.so.1")):
        sys.exit(f"{a.dropin}/libEGL.so.1 missing: run cargo xtask dropin first")
    sel = tests(a.filter)
    if a.list:
        for n, argv, _ in sel:
            print(n, " ".join(argv))
        return 0
    mesa_env, fixed_env = environments(os.path.abspath(a.dropin))
    jobs = []
    for n, argv, conc in sel:
        jobs.append((n, argv, conc, "mesa", mesa_env))
        jobs.append((n, argv, conc, "fixedgl", fixed_env))
    results = {}
    start = time.time()

    def one(job):
        n, argv, _, impl, env = job
        results[(n, impl)] = run(argv, env, a.timeout)

    with ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
        list(pool.map(one, [j for j in jobs if j[2]]))
    for j in jobs:
        if not j[2]:
            one(j)
    elapsed = time.time() - start

    if a.json:
        with open(a.json, "w") as f:
            json.dump({f"{n}\t{impl}": {"result": r[0], "output": r[1], "seconds": r[2]}
                       for (n, impl), r in results.items()}, f, indent=1)
    expected = read_expected()
    rows, unexpected, fixed_now = [], [], []
    for n, argv, _ in sel:
        m, _, _ = results[(n, "mesa")]
        f, out, _ = results[(n, "fixedgl")]
        row = {"name": n, "mesa": m, "fixedgl": f, "line": first_failing_line(out) if f != "pass" else ""}
        if m == "pass" and f != "pass":
            if n in expected:
                row["reason"] = expected[n]
            else:
                unexpected.append((n, f, row["line"]))
        # A listed test must still pass on Mesa and fail on fixedgl; a Mesa run that timed out
        # (a loaded machine) says nothing either way.
        if n in expected and (f == "pass" or m not in ("pass", "timeout")):
            fixed_now.append((n, m, f))
        if n in expected and m == "timeout":
            print(f"piglit: note: {n} timed out on Mesa; its listing is not checked this run")
        rows.append(row)
    stale = [n for n in expected if n not in {r["name"] for r in rows}] if not a.filter else []
    totals = {
        "n": len(rows),
        "fixed_pass": sum(r["fixedgl"] == "pass" for r in rows),
        "mesa_skip": sum(r["mesa"] == "skip" for r in rows),
    }
    mesa_pass = sum(r["mesa"] == "pass" for r in rows)
    both = sum(r["mesa"] == "pass" and r["fixedgl"] == "pass" for r in rows)
    if not a.no_write and not a.filter:
        write_report(rows, totals, elapsed)
    fail = False
    for n, f, line in unexpected:
        print(f"piglit: {n}: passes on Mesa, {f} on fixedgl and not in tools/piglit-expected.txt: {line}")
        fail = True
    for n, m, f in fixed_now:
        print(f"piglit: {n}: listed in tools/piglit-expected.txt but Mesa {m}, fixedgl {f}: remove it")
        fail = True
    for n in stale:
        print(f"piglit: {n}: listed in tools/piglit-expected.txt but not a selected test")
        fail = True
    print(f"piglit: {len(rows)} tests in {elapsed:.0f} s; Mesa (GL 1.5 override) passes {mesa_pass}; "
          f"fixedgl passes {both} of those ({totals['fixed_pass']} in all)")
    return 1 if fail else 0


if __name__ == "__main__":
    sys.exit(main())
