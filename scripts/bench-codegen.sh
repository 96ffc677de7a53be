#!/usr/bin/env bash
# The generated-code benchmark (issue 6): nanoseconds per control cycle of the exploration
# robot's Movement as `robochart generate` writes it, by hand as an enum/switch and with
# Boost.Statechart (bench/codegen/, same input, same platform calls), with the binary size and
# compile time of each variant, as one table.
#   binary size: `size` of three small programs that each link one variant and the shared
#                input generator (bench_codegen_size_*), and of the variant's object file alone;
#   compile time: CPU seconds (user+sys, best of 2) of compiling the variant's source with the
#                build's own command line (compile_commands.json), so with the same flags.
set -euo pipefail
build=${1:-build}
cd "$(dirname "$0")/.."
if [ ! -x "$build/bench/bench_codegen" ]; then
  echo "bench-codegen: $build/bench/bench_codegen is not built (it needs Boost and Google Benchmark)" >&2
  exit 1
fi
out=$(mktemp)
agreement=$(mktemp)
trap 'rm -f "$out" "$agreement"' EXIT
# bench_codegen first checks that the three variants did the same work (stderr says what it
# compared) and stops with status 1 when they did not.
# Five runs of each variant, interleaved in random order so that a burst of load on a shared
# machine falls on all of them alike; the median of each is what the table shows.
if ! "$build/bench/bench_codegen" --benchmark_format=json --benchmark_min_time=0.2 --benchmark_repetitions=5 \
    --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true >"$out" 2>"$agreement"; then
  cat "$agreement" >&2
  exit 1
fi
python3 - "$out" "$build" "$agreement" <<'PY'
import json, os, re, resource, shlex, shutil, subprocess, sys, tempfile

data = json.load(open(sys.argv[1]))
build = sys.argv[2]
variants = ["generated", "switch", "statechart"]

ns, cycles, operations = {}, 0, 0
for b in data["benchmarks"]:
    if b.get("aggregate_name") != "median":
        continue
    name = b["run_name"].split("/")[-1]
    if name in variants or name == "platform":
        ns[name] = b["ns_per_cycle"] * 1e9  # the counter is seconds of CPU time per cycle
    if name in variants:
        cycles, operations = int(b["cycles"]), int(b["operations"])

def size_of(path):
    # Berkeley format: text data bss dec hex filename
    fields = subprocess.run(["size", path], capture_output=True, text=True, check=True).stdout.splitlines()[1].split()
    return int(fields[0]), int(fields[1])

commands = json.load(open(os.path.join(build, "compile_commands.json")))
def compile_entry(variant):
    suffix = f"bench/codegen/{variant}_movement.cpp"
    return next(c for c in commands if c["file"].endswith(suffix))

def compile_seconds(entry):
    args = shlex.split(entry["command"]) if "command" in entry else list(entry["arguments"])
    kept, skip = [], False
    for a in args:  # no dependency files, and the object elsewhere: the build stays untouched
        if skip:
            skip = False
            continue
        if a in ("-o", "-MT", "-MF"):
            skip = True
            continue
        if a == "-MD":
            continue
        kept.append(a)
    best = None
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(2):
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            subprocess.run(kept + ["-o", os.path.join(tmp, "variant.o")], cwd=entry["directory"], check=True)
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
            best = cpu if best is None else min(best, cpu)
    return best

def object_path(entry):
    args = shlex.split(entry["command"]) if "command" in entry else list(entry["arguments"])
    return os.path.join(entry["directory"], args[args.index("-o") + 1])

checksums = set()
rows = []
for v in variants:
    program = os.path.join(build, "bench", f"bench_codegen_size_{v}")
    checksums.add(subprocess.run([program], capture_output=True, text=True, check=True).stdout.strip())
    exe_text, exe_data = size_of(program)
    entry = compile_entry(v)
    obj_text, obj_data = size_of(object_path(entry))
    rows.append((v, ns[v], ns[v] / ns["switch"], exe_text + exe_data, obj_text + obj_data, compile_seconds(entry)))

print(f"generated code: the exploration robot's Movement, {cycles} control cycles over 16 missions, "
      f"{operations} platform operations in each variant (ns: median of 5 interleaved runs)")
agreed = [line.strip() for line in open(sys.argv[3]) if line.startswith("all agree:")]
print(f"  same work in all three: {agreed[0].split(':', 1)[1].split(' (polls')[0].strip()}")
print(f"  {'variant':<11} {'ns/cycle':>9} {'vs switch':>10} {'program text+data':>18} {'object text+data':>17} {'compile CPU s':>14}")
for v, t, r, exe, obj, secs in rows:
    print(f"  {v:<11} {t:9.1f} {r:9.2f}x {exe:16d} B {obj:15d} B {secs:14.2f}")
gen_switch = ns["generated"] / ns["switch"]
boost_gen = ns["statechart"] / ns["generated"]
print(f"  generated/switch = {gen_switch:.2f}   (aim <= 1.5: {'met' if gen_switch <= 1.5 else 'not met'})")
print(f"  statechart/generated = {boost_gen:.2f}   (aim >= 10: {'met' if boost_gen >= 10 else 'not met'})")
# The platform's share (Sense, five polls, Actuate through the virtual interface, every cycle)
# is the same in all three; without it, what each machine costs on its own.
floor = ns.get("platform")
if floor is not None:
    own = {v: ns[v] - floor for v in variants}
    print(f"  platform calls alone: {floor:.1f} ns/cycle; without them: " +
          ", ".join(f"{v} {own[v]:.1f}" for v in variants) +
          f"; generated/switch = {own['generated'] / own['switch']:.2f}, "
          f"statechart/generated = {own['statechart'] / own['generated']:.2f}, "
          f"statechart/switch = {own['statechart'] / own['switch']:.2f}")
# Instructions per cycle, independent of the machine's load: callgrind counts only inside the
# variant's run function of its size program (when valgrind is installed).
if shutil.which("valgrind"):
    counts = {}
    for v in variants + ["platform"]:
        program = os.path.join(build, "bench", f"bench_codegen_size_{v}")
        run = "run" + v[0].upper() + v[1:]
        with tempfile.TemporaryDirectory() as tmp:
            done = subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={tmp}/out",
                                   f"--toggle-collect=rc::bench::{run}*", program], capture_output=True, text=True)
        found = re.search(r"refs:\s+([\d,]+)", done.stderr)
        if found:
            # (the platform run goes through every cycle of every mission: its own count)
            n = int(re.search(r"(\d+) cycles", done.stdout).group(1)) if v == "platform" else cycles
            counts[v] = int(found.group(1).replace(",", "")) / n
    if all(v in counts for v in variants):
        print("  instructions per cycle (callgrind): " +
              ", ".join(f"{v} {counts[v]:.0f}" for v in variants) +
              f"; generated/switch = {counts['generated'] / counts['switch']:.2f}")
    if "platform" in counts and all(v in counts for v in variants):
        p = counts["platform"]
        print(f"  instructions per cycle without the platform calls ({p:.0f}): " +
              ", ".join(f"{v} {counts[v] - p:.0f}" for v in variants))
else:
    print("  (instructions per cycle: install valgrind for the callgrind count)")
if len(checksums) != 1:
    print(f"  the size programs disagree: {sorted(checksums)}")
    sys.exit(1)
PY
