#!/usr/bin/env bash
# The model checker against SPIN (issue 17), in one run on the same machine:
#   - SPIN 6.5.2 on the Promela twin `../shared/perf/counters.pml.sh N K` (`spin -a`,
#     `gcc -O2 -DSAFETY -DNOCLAIM`, `./pan -m10000000`): an OPTIONAL dependency, the row is
#     skipped with a message when spin (or gcc) is missing;
#   - `robochart verify` on the RoboChart twin `../shared/perf/counters.rct.sh N K` with
#     `counters.assertions` ("Counters is deadlock-free") and `--set core_nat={0..K}`, with
#     --threads 1 and 2 when the binary has that option, once with --no-persistent-sets (every
#     interleaving: the engine's own speed on the same question), once with --no-reduction and
#     once with --no-move-cache (the interpreter on every state);
#   - raw exploration: `robochart explore` of the same family (every reachable state, no
#     check), with `--no-reduction` when the binary has that option, at 1 and 2 threads.
# Per row: states, seconds (SPIN: pan's "elapsed time"; robochart: the search time it reports),
# states per second per core (threads used), bytes per state = peak RSS of the process / states
# (wait4's ru_maxrss, the whole process: code, model, visited set, stacks), and the ratios to
# SPIN. Sizes: COUNTERS_N, COUNTERS_K (default 7 8, the issue's question); RAW_N, RAW_K for the
# raw family (default the same).
#   scripts/bench-checker.sh [BUILD]
set -euo pipefail
build=${1:-build}
cd "$(dirname "$0")/.."
bin="$build/src/cli/robochart"
perf=../shared/perf
if [ ! -x "$bin" ]; then
  echo "bench-checker: $bin is not built" >&2
  exit 1
fi
if [ ! -d "$perf" ]; then
  echo "bench-checker: $perf (the counters twins) is missing: skipped"
  exit 0
fi
python3 - "$bin" "$perf" "${COUNTERS_N:-7}" "${COUNTERS_K:-8}" "${RAW_N:-${COUNTERS_N:-7}}" "${RAW_K:-${COUNTERS_K:-8}}" <<'PY'
import json, os, re, shutil, subprocess, sys, tempfile

bin, perf, n, k, raw_n, raw_k = sys.argv[1], sys.argv[2], *map(int, sys.argv[3:7])
bin = os.path.abspath(bin)
work = tempfile.mkdtemp(prefix="bench-checker-")
cores = os.cpu_count() or 1


def run(cmd, cwd=None):
    """Runs cmd; returns (exit status, stdout, stderr, peak RSS in bytes) of that process alone."""
    out = tempfile.TemporaryFile()
    err = tempfile.TemporaryFile()
    p = subprocess.Popen(cmd, cwd=cwd, stdout=out, stderr=err)
    _, status, usage = os.wait4(p.pid, 0)
    p.returncode = os.waitstatus_to_exitcode(status)
    out.seek(0)
    err.seek(0)
    return p.returncode, out.read().decode(), err.read().decode(), usage.ru_maxrss * 1024


def help_has(command, option):
    return option in subprocess.run([bin, command, "--help"], capture_output=True, text=True).stdout


def twin(script, args, path):
    with open(path, "w") as f:
        subprocess.run(["bash", os.path.join(perf, script), *map(str, args)], stdout=f, check=True)


rows = []  # dicts: name, states, seconds, threads, rss


def spin_row():
    if shutil.which("spin") is None or shutil.which("gcc") is None:
        print("SPIN: `spin` (or gcc) is not installed: its row is skipped (optional; Debian package `spin`)")
        return None
    d = os.path.join(work, "spin")
    os.makedirs(d)
    twin("counters.pml.sh", [n, k], os.path.join(d, "counters.pml"))
    subprocess.run(["spin", "-a", "counters.pml"], cwd=d, check=True, capture_output=True)
    subprocess.run(["gcc", "-O2", "-DSAFETY", "-DNOCLAIM", "-o", "pan", "pan.c"], cwd=d, check=True)
    status, out, err, rss = run(["./pan", "-m10000000"], cwd=d)
    states = re.search(r"(\d+) states, stored", out)
    seconds = re.search(r"pan: elapsed time ([0-9.e+-]+) seconds", out)
    own = re.search(r"([0-9.]+)\s+actual memory usage for states", out)
    if status != 0 or not states or not seconds:
        print(f"SPIN: pan failed (status {status}):\n{out[-2000:]}{err[-2000:]}")
        return None
    row = dict(name=f"SPIN counters {n} {k} (safety)", states=int(states.group(1)), seconds=float(seconds.group(1)),
               threads=1, rss=rss)
    if own:
        row["note"] = f"SPIN's own count for its state storage: {float(own.group(1)) * 2**20 / row['states']:.0f} B/state"
    return row


def verify_rows():
    d = os.path.join(work, "rct")
    os.makedirs(d)
    twin("counters.rct.sh", [n, k], os.path.join(d, "counters.rct"))
    shutil.copy(os.path.join(perf, "counters.assertions"), d)
    thread_counts = [1, 2] if help_has("verify", "--threads") else [None]
    # The same question without the chase of local internal steps, where the binary has it.
    # And without the memoised machine moves (the interpreter on every state), where it has that.
    variants = [(t, False, False) for t in thread_counts]
    if help_has("verify", "--no-persistent-sets"):
        variants.append((thread_counts[0], "interleavings", False))
    if help_has("verify", "--no-reduction"):
        variants.append((thread_counts[0], True, False))
    if help_has("verify", "--no-move-cache"):
        variants.append((thread_counts[0], False, True))
    out_rows = []
    for t, unreduced, uncached in variants:
        cmd = [bin, "verify", d, "--set", f"core_nat={{0..{k}}}", "--format", "json"]
        if unreduced == "interleavings":
            cmd += ["--no-persistent-sets"]
        elif unreduced:
            cmd += ["--no-reduction"]
        if uncached:
            cmd += ["--no-move-cache"]
        if t is not None:
            cmd += ["--threads", str(t)]
        status, out, err, rss = run(cmd)
        try:
            report = json.loads(out)
            a = report["assertions"][0]
        except (ValueError, KeyError, IndexError):
            print(f"robochart verify failed (status {status}): {err[-2000:]}")
            continue
        label = f"robochart verify counters {n} {k} (deadlock-free: {a['verdict']})"
        if t is not None:
            label += f", --threads {t}"
        if unreduced == "interleavings":
            label += ", --no-persistent-sets"
        elif unreduced:
            label += ", --no-reduction"
        if uncached:
            label += ", --no-move-cache"
        # The report rounds to milliseconds: a question decided in less counts as 1 ms.
        out_rows.append(dict(name=label, states=a["states"], seconds=max(a["seconds"], 0.001), threads=t or 1, rss=rss,
                             plain=not unreduced and not uncached))
    return out_rows


def raw_rows():
    d = os.path.join(work, "raw")
    os.makedirs(d)
    twin("counters.rct.sh", [raw_n, raw_k], os.path.join(d, "counters.rct"))
    extra = ["--no-reduction"] if help_has("explore", "--no-reduction") else []
    thread_counts = [1, 2] if help_has("explore", "--threads") else [None]
    out_rows = []
    for t in thread_counts:
        cmd = [bin, "explore", d, "--target", "Counters", "--set", f"core_nat={{0..{raw_k}}}", "--no-warnings", *extra]
        if t is not None:
            cmd += ["--threads", str(t)]
        status, out, err, rss = run(cmd)
        m = re.search(r": (\d+) states, (\d+) transitions.*\(([0-9.]+) s\)", out)
        if status != 0 or not m:
            print(f"robochart explore failed (status {status}): {out[-1000:]}{err[-1000:]}")
            continue
        label = f"robochart explore counters {raw_n} {raw_k} (raw{', reductions off' if extra else ''})"
        if t is not None:
            label += f", --threads {t}"
        out_rows.append(dict(name=label, states=int(m.group(1)), seconds=float(m.group(3)), threads=t or 1, rss=rss))
    if thread_counts[0] is not None and out_rows:
        # What the machine gives two threads right now: two independent one-thread runs at once.
        # On a shared VM this is often well below 2, and it bounds what --threads 2 can show.
        cmd = [bin, "explore", d, "--target", "Counters", "--set", f"core_nat={{0..{raw_k}}}", "--no-warnings", *extra,
               "--threads", "1"]
        outs = [tempfile.TemporaryFile() for _ in range(2)]
        procs = [subprocess.Popen(cmd, stdout=o, stderr=subprocess.DEVNULL) for o in outs]
        times = []
        for p, o in zip(procs, outs):
            p.wait()
            o.seek(0)
            m = re.search(r"\(([0-9.]+) s\)", o.read().decode())
            if m:
                times.append(float(m.group(1)))
        if len(times) == 2:
            global machine_parallelism
            machine_parallelism = 2 * out_rows[0]["seconds"] / max(times)
    return out_rows


machine_parallelism = None


def side_by_side():
    """Two copies of the question in one assertions file, every interleaving explored: --threads 1
    checks them one after the other, --threads 2 side by side (verify.md "Threads"). Returns the
    two wall times (the report's total seconds), or None."""
    if not help_has("verify", "--no-persistent-sets"):
        return None
    d = os.path.join(work, "two")
    os.makedirs(d)
    twin("counters.rct.sh", [n, k], os.path.join(d, "counters.rct"))
    with open(os.path.join(perf, "counters.assertions")) as f:
        text = f.read()
    with open(os.path.join(d, "one.assertions"), "w") as f:
        f.write(text)
    with open(os.path.join(d, "two.assertions"), "w") as f:
        f.write(re.sub(r"assertion (\w+)", r"assertion \1_again", text))
    times = []
    for t in (1, 2):
        status, out, err, rss = run([bin, "verify", d, "--set", f"core_nat={{0..{k}}}", "--format", "json",
                                     "--no-persistent-sets", "--threads", str(t)])
        try:
            report = json.loads(out)
            times.append(float(report["summary"]["seconds"]))
        except (ValueError, KeyError):
            print(f"robochart verify of two assertions failed (status {status}): {err[-1000:]}")
            return None
    return times


spin = spin_row()
if spin:
    rows.append(spin)
verify = verify_rows()
rows += verify
raw = raw_rows()
rows += raw

print(f"model checker vs SPIN on {cores} core(s): N counters modulo K "
      f"(SPIN: K^N states; robochart without the chase reduction: (K+1)^N, the state before each machine's initial transition counts)")
width = max(len(r["name"]) for r in rows) if rows else 10
print(f"  {'':{width}}  {'states':>10} {'seconds':>8} {'states/s/core':>14} {'B/state':>8}  vs SPIN")
for r in rows:
    rate = r["states"] / r["seconds"] / r["threads"] if r["seconds"] > 0 else float("inf")
    bps = r["rss"] / r["states"] if r["states"] else float("nan")
    r["rate"], r["bps"] = rate, bps
    versus = ""
    if spin and r is not spin:
        speed = spin["seconds"] / r["seconds"] if r["seconds"] > 0 else float("inf")
        versus = (f"{speed:.2f}x SPIN's speed ({'faster' if speed >= 1 else 'slower'}), "
                  f"{r['states'] / spin['states']:.2f}x its states, {bps / spin['bps']:.2f}x its bytes/state")
    print(f"  {r['name']:{width}}  {r['states']:>10} {r['seconds']:>8.2f} {rate:>14,.0f} {bps:>8.1f}  {versus}")
    if "note" in r:
        print(f"  {'':{width}}  ({r['note']}; its peak RSS includes the -m10000000 DFS stack)")


def speedup(pair, what):
    if len(pair) == 2 and pair[1]["seconds"] > 0:
        s = pair[0]["seconds"] / pair[1]["seconds"]
        print(f"  {what}: 2 threads {s:.2f}x faster than 1 (aim >= 1.7x: {s / 1.7:.2f}x the aim)")


print("aims (issue 17, this 2-core machine):")
if spin and verify:
    best = min(verify, key=lambda r: r["seconds"])
    s = spin["seconds"] / best["seconds"]
    print(f"  counters {n} {k} deadlock freedom: robochart {s:.2f}x SPIN's speed (aim >= 5x: {s / 5:.2f}x the aim)")
    full = [r for r in verify if "--no-persistent-sets" in r["name"]]
    if full:
        s = spin["seconds"] / full[0]["seconds"]
        print(f"    (persistent sets decide it from {best['states']} states; exploring every interleaving as SPIN "
              f"does here, robochart is {s:.2f}x SPIN's speed: {s / 5:.2f}x the aim)")
speedup([r for r in verify if r.get("plain")], "verify")
pair = side_by_side() if cores >= 2 else None
if pair and pair[1] > 0:
    s = pair[0] / pair[1]
    print(f"  two assertions (every interleaving): {pair[0]:.2f} s one after the other, {pair[1]:.2f} s side by side "
          f"with --threads 2: {s:.2f}x (aim >= 1.7x: {s / 1.7:.2f}x the aim)")
# The same states both ways: the cached row without persistent sets when there is one.
cached = [r for r in verify if "--no-persistent-sets" in r["name"]] or [r for r in verify if r.get("plain") and r["threads"] == 1]
uncached = [r for r in verify if "--no-move-cache" in r["name"]]
if cached and uncached and cached[0]["seconds"] > 0:
    print(f"  memoised machine moves: {uncached[0]['seconds'] / cached[0]['seconds']:.2f}x faster than the interpreter "
          f"on every state")
if raw:
    one = raw[0]
    print(f"  raw exploration: {one['rate'] / 1e6:.2f} M states/s per core (aim >= 4 M: {one['rate'] / 4e6:.2f}x the aim), "
          f"{one['bps']:.1f} B/state (aim <= 20: {20 / one['bps']:.2f}x the aim)")
speedup(raw, "raw exploration")
if machine_parallelism is not None:
    print(f"  (the machine right now: two independent one-thread runs at once go {machine_parallelism:.2f}x as fast as one "
          f"after the other: the ceiling for 2 threads)")
shutil.rmtree(work, ignore_errors=True)
PY
