#!/usr/bin/env python3
"""Differential fuzzer driver: runs seeded GL call streams (fuzz/runner.c) on Mesa (the system
libOSMesa.so.8, llvmpipe) and on fixedgl (LD_LIBRARY_PATH=target/dropin) and compares them.

Comparison rule: both runs of a seed execute the same generated stream, so their lines are compared
position by position, every call, up to the shorter output (a crash or hang truncates one side).
Per call: the glGetError() after it, its return value, and the hash of the output area for calls
with output pointers. Then the glGet values of fixed pnames, the colour and depth buffers.
Streams where Mesa crashes or hangs are excluded from the parity figures and counted.
The first mismatch of each stream is its "first divergence" (later ones may be consequences).

  fuzz/run.py [--seeds N] [--first S] [--calls C] [--jobs J] [--minimize K]
  fuzz/run.py --ci        fixed seeds; exit 1 on a fixedgl crash/hang/panic or parity < fuzz/floor.txt
"""
import argparse
import collections
import os
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

FUZZ = Path(__file__).resolve().parent
ROOT = FUZZ.parent
DROPIN = ROOT / "target/dropin"
BUILD = Path(os.environ.get("FUZZ_BUILD_DIR", ROOT / "target/fuzz"))
RUNNER = BUILD / "runner"
CI_SEEDS, CI_CALLS = 700, 400


def build_runner():
    srcs = [FUZZ / n for n in ("runner.c", "harness.h", "calls.c", "calls_pools.h")]
    if RUNNER.exists() and all(RUNNER.stat().st_mtime >= s.stat().st_mtime for s in srcs):
        return
    BUILD.mkdir(parents=True, exist_ok=True)
    tmp = BUILD / f".runner.{os.getpid()}"
    cmd = ["cc", "-O1", "-Wall", "-Wno-unused-function", "-o", str(tmp), str(FUZZ / "runner.c"), "-lOSMesa", "-lm"]
    subprocess.run(cmd, check=True)
    tmp.rename(RUNNER)


def env_for(lib):
    env = {k: v for k, v in os.environ.items() if k not in ("LD_LIBRARY_PATH", "LD_PRELOAD", "GALLIUM_DRIVER")}
    if lib == "mesa":
        env.update(GALLIUM_DRIVER="llvmpipe", LP_NUM_THREADS="0")
    else:
        env["LD_LIBRARY_PATH"] = str(DROPIN)
    return env


def run_one(lib, seed, calls, timeout, keep=None):
    """Returns (status, lines, stderr); status: ok, crash:SIG, hang, panic, exit:N."""
    args = [str(RUNNER), str(seed), str(calls)] + ([keep] if keep else [])
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        try:
            p = subprocess.run(args, stdout=out, stderr=err, env=env_for(lib), timeout=timeout)
            rc = p.returncode
        except subprocess.TimeoutExpired:
            rc = None
        out.seek(0)
        err.seek(0)
        text = out.read(64 << 20).decode("utf-8", "replace")
        etext = err.read(1 << 20).decode("utf-8", "replace")
    lines = text.split("\n")
    if rc is None:
        status = "hang"
    elif rc < 0:
        status = f"crash:{-rc}"
    elif "panicked" in etext or "internal error" in etext:
        status = "panic"
    elif rc != 0 or "END" not in lines:
        status = f"exit:{rc}"
    else:
        status = "ok"
    return status, lines, etext


def parse(lines):
    calls, gets, final = [], {}, {}
    for ln in lines:
        f = ln.split("\t")
        if len(f) == 5 and (f[0].lstrip("-").isdigit() or f[0] == "X"):
            calls.append(f)
        elif len(f) == 4 and f[0] == "G":
            gets[f[1]] = (f[2], f[3])
        elif len(f) == 2 and f[0] in ("GETSUM", "IMG", "DEPTH"):
            final[f[0]] = f[1]
    return calls, gets, final


def fname(text):
    return text.split("(", 1)[0]


def compare(m_lines, f_lines):
    """Per-call comparison of two outputs of one stream."""
    mc, mg, mf = parse(m_lines)
    fc, fg, ff = parse(f_lines)
    res = dict(calls=0, err_eq=0, ret_cmp=0, ret_eq=0, out_cmp=0, out_eq=0, mism=[], first=None,
               get_cmp=0, get_eq=0, get_mism=[], img=None, depth=None)
    for a, b in zip(mc, fc):
        if a[0] != b[0] or a[1] != b[1]:
            break  # streams no longer aligned (cannot happen unless the runner differs)
        if a[2] == "skip" or b[2] == "skip":
            continue
        res["calls"] += 1
        kinds = []
        if a[3] == b[3]:
            res["err_eq"] += 1
        else:
            kinds.append(("err", a[3], b[3]))
        if a[2] != "-" or b[2] != "-":
            res["ret_cmp"] += 1
            if a[2] == b[2]:
                res["ret_eq"] += 1
            else:
                kinds.append(("ret", a[2], b[2]))
        if a[4] != "-" or b[4] != "-":
            res["out_cmp"] += 1
            if a[4] == b[4]:
                res["out_eq"] += 1
            else:
                kinds.append(("out", "", ""))
        for k in kinds:
            rec = (fname(a[1]),) + k + (a[0],)
            res["mism"].append(rec)
            if res["first"] is None:
                res["first"] = rec
    if mg and fg:
        for p, v in mg.items():
            res["get_cmp"] += 1
            if fg.get(p) == v:
                res["get_eq"] += 1
            else:
                res["get_mism"].append(p)
        res["img"] = mf.get("IMG") == ff.get("IMG")
        res["depth"] = mf.get("DEPTH") == ff.get("DEPTH")
    return res


def run_seed(seed, calls, timeout):
    m = run_one("mesa", seed, calls, timeout)
    f = run_one("fixedgl", seed, calls, timeout)
    return seed, m, f


def campaign(seeds, calls, jobs, timeout, quiet=False):
    stats = collections.Counter()
    status = {"mesa": collections.Counter(), "fixedgl": collections.Counter()}
    first = collections.Counter()
    allm = collections.Counter()
    gets = collections.Counter()
    examples = {}
    bad_fixedgl = []
    mesa_hangs = []
    t0 = time.time()
    with ThreadPoolExecutor(max_workers=jobs) as ex:
        for seed, (ms, ml, _), (fs, fl, fe) in ex.map(lambda s: run_seed(s, calls, timeout), seeds):
            stats["streams"] += 1
            status["mesa"][ms.split(":")[0]] += 1
            status["fixedgl"][fs.split(":")[0]] += 1
            if fs != "ok":
                last = [ln for ln in fl if ln.strip()][-1:] or [""]
                bad_fixedgl.append((seed, fs, last[0][:300], fe.strip().splitlines()[-3:]))
            if ms != "ok":
                if ms == "hang":
                    mesa_hangs.append(seed)
                stats["mesa_excluded"] += 1
                continue
            r = compare(ml, fl)
            for k in ("calls", "err_eq", "ret_cmp", "ret_eq", "out_cmp", "out_eq", "get_cmp", "get_eq"):
                stats[k] += r[k]
            if r["img"] is not None:
                stats["img_cmp"] += 1
                stats["img_eq"] += r["img"]
                stats["depth_eq"] += r["depth"]
            for rec in r["mism"]:
                allm[rec[:2]] += 1
            if r["first"]:
                key = r["first"][:4] if r["first"][1] == "err" else r["first"][:2]
                first[key] += 1
                examples.setdefault(key, (seed, r["first"][4]))
            for p in r["get_mism"]:
                gets[p] += 1
    stats["seconds"] = round(time.time() - t0, 1)
    if mesa_hangs:
        print(f"Mesa hung on seeds {mesa_hangs[:20]}")
    return stats, status, first, allm, gets, examples, bad_fixedgl


def pct(a, b):
    return f"{100.0 * a / b:.3f}%" if b else "n/a"


def report(stats, status, first, allm, gets, bad, top=15):
    s = stats
    print(f"streams {s['streams']} ({s['seconds']} s), compared calls {s['calls']} "
          f"(streams excluded because Mesa did not finish: {s['mesa_excluded']})")
    for lib in ("mesa", "fixedgl"):
        c = status[lib]
        print(f"  {lib:8s} ok {c['ok']}  crash {c['crash']}  hang {c['hang']}  panic {c['panic']}  "
              f"other exit {c['exit']}")
    print(f"error parity   {pct(s['err_eq'], s['calls'])} ({s['err_eq']}/{s['calls']})")
    print(f"return parity  {pct(s['ret_eq'], s['ret_cmp'])} ({s['ret_eq']}/{s['ret_cmp']})")
    print(f"output parity  {pct(s['out_eq'], s['out_cmp'])} ({s['out_eq']}/{s['out_cmp']})")
    print(f"glGet parity   {pct(s['get_eq'], s['get_cmp'])} ({s['get_eq']}/{s['get_cmp']})")
    print(f"image equal    {pct(s['img_eq'], s['img_cmp'])}, depth equal {pct(s['depth_eq'], s['img_cmp'])}")
    print("top first divergences (entry point, kind[, Mesa error, fixedgl error]): streams")
    for k, n in first.most_common(top):
        print(f"  {n:6d}  {' '.join(k)}")
    print("top mismatching entry points over all compared calls (entry point, kind): calls")
    for k, n in allm.most_common(top):
        print(f"  {n:6d}  {' '.join(k)}")
    print("top differing glGet pnames at stream end: streams")
    for k, n in gets.most_common(10):
        print(f"  {n:6d}  {k}")
    for seed, st, last, err in bad[:20]:
        print(f"fixedgl {st} seed {seed}: last line {last!r}; stderr {err}")


def reproduces(seed, calls, keep, idx, want, timeout):
    with tempfile.NamedTemporaryFile("w", suffix=".keep", delete=False) as k:
        k.write("\n".join(str(i) for i in sorted(keep)) + "\n")
    try:
        ms, ml, _ = run_one("mesa", seed, calls, timeout, k.name)
        fs, fl, _ = run_one("fixedgl", seed, calls, timeout, k.name)
    finally:
        os.unlink(k.name)
    if ms != "ok" or fs != "ok":
        return False
    r = compare(ml, fl)
    return any(rec[4] == str(idx) and rec[:4] == want[:4] for rec in r["mism"])


def minimize(seed, calls, idx, want, timeout, out_dir):
    """ddmin over the calls before `idx`; `idx` itself is always kept."""
    idx = int(idx)
    cur = list(range(idx))
    n = 2
    while len(cur) >= 1:
        chunk = max(1, len(cur) // n)
        reduced = False
        for i in range(0, len(cur), chunk):
            cand = cur[:i] + cur[i + chunk:]
            if reproduces(seed, calls, set(cand) | {idx}, idx, want, timeout):
                cur, n, reduced = cand, max(n - 1, 2), True
                break
        if not reduced:
            if chunk == 1:
                break
            n = min(len(cur), n * 2)
    keep = set(cur) | {idx}
    with tempfile.NamedTemporaryFile("w", suffix=".keep", delete=False) as k:
        k.write("\n".join(str(i) for i in sorted(keep)) + "\n")
    _, ml, _ = run_one("mesa", seed, calls, timeout, k.name)
    _, fl, _ = run_one("fixedgl", seed, calls, timeout, k.name)
    os.unlink(k.name)
    fmap = {f[0]: f for f in parse(fl)[0]}
    body = []
    for f in parse(ml)[0]:
        if f[0] == "X" or f[2] == "skip":
            continue
        g = fmap.get(f[0], f)
        body.append(f"    {f[1]}; E(\"{f[0]}\"); /* Mesa: error {f[3]} ret {f[2]}; fixedgl: error {g[3]} ret {g[2]} */")
    name = f"{want[0]}_{want[1]}_{want[2]}_{want[3]}".replace("0x", "")
    path = out_dir / f"{name}.c"
    path.write_text(
        f"/* Minimized by fuzz/run.py from seed {seed} ({calls} calls), call {idx}: {' '.join(want[:4])}\n"
        f" * (entry point, kind, Mesa, fixedgl). Build: cc -I fuzz {path.name} -lOSMesa -lm;\n"
        f" * run on Mesa and with LD_LIBRARY_PATH=target/dropin; each line prints the error after a call. */\n"
        "#include \"harness.h\"\n"
        "static void E(const char *i) { printf(\"%s 0x%x\\n\", i, glGetError()); }\n"
        "int main(void)\n{\n    fz_out = stdout;\n    fz_setup();\n" + "\n".join(body) + "\n    return 0;\n}\n")
    return path, len(keep)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--seeds", type=int, default=200)
    ap.add_argument("--first", type=int, default=1)
    ap.add_argument("--calls", type=int, default=400)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=20.0)
    ap.add_argument("--ci", action="store_true")
    ap.add_argument("--minimize", type=int, default=0, metavar="K",
                    help="write minimized reproducers of the K most frequent first divergences")
    ap.add_argument("--repro-dir", default=str(ROOT / "target/fuzz/repro"))
    a = ap.parse_args()
    if a.ci:
        a.seeds, a.first, a.calls = CI_SEEDS, 1, CI_CALLS
    if not (DROPIN / "libOSMesa.so.8").exists():
        sys.exit(f"no drop-in in {DROPIN}: run `cargo xtask dropin` first")
    subprocess.run([sys.executable, str(FUZZ / "gen_calls.py"), "--check"], check=True)
    build_runner()
    seeds = range(a.first, a.first + a.seeds)
    stats, status, first, allm, gets, examples, bad = campaign(seeds, a.calls, a.jobs, a.timeout)
    report(stats, status, first, allm, gets, bad)
    if a.minimize:
        out_dir = Path(a.repro_dir)
        out_dir.mkdir(parents=True, exist_ok=True)
        for key, _ in first.most_common(a.minimize):
            seed, idx = examples[key]
            want = tuple(key) + ("", "")[: 4 - len(key)]
            path, n = minimize(seed, a.calls, idx, want, a.timeout, out_dir)
            print(f"reproducer {path} ({n} calls) for {' '.join(key)}")
    if a.ci:
        floor = float((FUZZ / "floor.txt").read_text().split()[0])
        parity = 100.0 * stats["err_eq"] / max(1, stats["calls"])
        fails = []
        c = status["fixedgl"]
        if c["crash"] or c["hang"] or c["panic"] or c["exit"]:
            fails.append(f"fixedgl crash {c['crash']} hang {c['hang']} panic {c['panic']} exit {c['exit']}")
        if parity < floor:
            fails.append(f"error parity {parity:.3f}% below the floor {floor}%")
        if fails:
            print("FUZZ CI FAILED: " + "; ".join(fails))
            sys.exit(1)
        print(f"fuzz CI ok: error parity {parity:.3f}% >= floor {floor}%")


if __name__ == "__main__":
    main()
