"""Kill probe: SIGKILL of cartpole commands writing over their earlier outputs.

Each trial makes a finished output (run, compare, audit, sweep, merge or render --frames),
starts the same command over it with other arguments, SIGKILLs it after a random
delay (or, with --kill-at first-write, as soon as it has written its first file:
the moment a folder replaced in place is mixed for certain), and then checks:
  mixed    the output folder holds files of the old and of the new command at once
           (files older than the killed command's start beside files newer than it);
  orphan   a process of the killed command (gnuplot, ffmpeg) still runs a second after
           it died (found by the folder's path in its command line or working folder);
  debris   after the next command on the folder has finished, a staging folder,
           temporary, gnuplot picture temporary, ffmpeg log or a sweep's pending
           folder is left under the root.
The next command is the killed one again; for a sweep that left an interrupted
sweep in its pending folder, with --resume (as scripts/slurm/sweep.sbatch does).

    /usr/bin/python3 tests/kill_probe.py --kills 40 [--kinds run,compare] [--seed 1] [--kill-at first-write]

prints one line per trial and a table of counts per kind; exit 1 when any trial
found something. tests/python/test_kill_probe.py runs a few trials in the suite.
"""

import argparse
import os
import random
import re
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PAPER = str(ROOT / "assets" / "scenarios" / "paper.toml")
KINDS = ("run", "compare", "audit", "sweep", "merge", "render")
DEBRIS = re.compile(r"(\.staging\.\d+\.\d+$|\.tmp\.\d+\.\d+(\.log)?$|\.(png|svg|pdf)\.tmp$|^\..+\.pending$)")


def commands(kind, cli, root, new):
    """(setup commands, the command to kill, the folder it writes) for one kind.
    `new` picks the killed command's arguments, different from the earlier output's."""
    out = str(root / "out")
    duration = lambda old: f"sim.duration={'1.5' if not old else '0.5'}"
    if kind == "run":
        make = lambda old: [cli, "run", PAPER, "--plant", "exact", "--set", duration(old), "--out", out]
        return [make(True)], make(False), out
    if kind == "compare":
        make = lambda old: [cli, "compare", PAPER, "--plants", "paper,exact", "--set", duration(old), "--out", out]
        return [make(True)], make(False), out
    if kind == "audit":
        make = lambda old: [cli, "audit", PAPER, "--plants", "exact", "--set", duration(old), "--jobs", "2", "--out", out]
        return [make(True)], make(False), out
    if kind == "sweep":
        make = lambda old: [cli, "sweep", PAPER, "--plant", "exact", "--controllers", "aftsmc-do", "--grid",
                            f"initial.theta=-0.3:0.3:{4 if old else 12}", "--set", duration(old), "--jobs", "2",
                            "--out", out]
        return [make(True)], make(False), out
    if kind == "merge":
        shards = []
        setup = []
        for k in (1, 2):
            shard = str(root / f"shard{k}")
            shards.append(shard)
            setup.append([cli, "sweep", PAPER, "--plant", "exact", "--controllers", "aftsmc-do", "--grid",
                          "initial.theta=-0.3:0.3:8", "--set", "sim.duration=0.5", "--shard", f"{k}/2",
                          "--no-plots", "--out", shard])
        make = lambda old: [cli, "merge", *shards, "--out", out] + (["--no-plots"] if old else [])
        return setup + [make(True)], make(False), out
    if kind == "render":
        run = str(root / "run")
        make = lambda old: [cli, "render", run, "--frames", "--width", "64" if old else "96", "--height", "48",
                            "--fps", "30", "--out", out]
        return [[cli, "run", PAPER, "--set", "sim.duration=2", "--out", run], make(True)], make(False), out
    raise ValueError(kind)


def next_command(kind, command, out):
    """The command run after the kill: the same, resuming an interrupted sweep."""
    pending = Path(out).parent / f".{Path(out).name}.pending" / "sweep.pending.json"
    return command + ["--resume"] if kind == "sweep" and pending.exists() else command


def files_under(folder):
    """The published files under `folder`: none that is, or is inside, a staging folder or temporary."""
    return [p for p in Path(folder).rglob("*")
            if p.is_file() and not any(DEBRIS.search(part) for part in p.relative_to(folder).parts)]


def mixed(folder, started_ns):
    """Old and new files side by side in the published folder."""
    old = new = 0
    for p in files_under(folder):
        if p.name == ".cartpole-output":
            continue
        if p.stat().st_mtime_ns < started_ns:
            old += 1
        else:
            new += 1
    return old > 0 and new > 0


def orphans(root):
    """Processes still running that name a path under `root` (argv or working folder)."""
    found = []
    key = str(root)
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            cmdline = Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ").decode(errors="replace")
            cwd = os.readlink(f"/proc/{pid}/cwd")
        except OSError:
            continue
        if int(pid) != os.getpid() and (key in cmdline or cwd.startswith(key)):
            found.append(f"{pid}:{cmdline.split(' ')[0]}")
    return found


def debris(root):
    return [str(p.relative_to(root)) for p in Path(root).rglob("*") if DEBRIS.search(p.name)]


def new_files(root, started_ns):
    """Files the killed command wrote under `root`, staged or published (not its lock, marker or temporaries)."""
    return [p for p in Path(root).rglob("*")
            if p.is_file() and not DEBRIS.search(p.name) and p.name != ".cartpole-output"
            and not p.name.endswith(".lock") and p.stat().st_mtime_ns >= started_ns]


def wait_for_first_write(proc, root, started_ns, bound=30.0):
    """Until the command has written a file or ended; polls up to `bound` seconds."""
    deadline = time.monotonic() + bound
    while proc.poll() is None and time.monotonic() < deadline:
        try:
            if new_files(root, started_ns):
                return
        except OSError:  # a file renamed or removed while listed
            pass
        time.sleep(0.005)


def trial(kind, cli, rng, max_delay, kill_at="random"):
    """One kill; returns the list of findings (empty: clean)."""
    with tempfile.TemporaryDirectory(prefix=f"kill_probe_{kind}_") as tmp:
        root = Path(tmp)
        setup, command, out = commands(kind, cli, root, True)
        for c in setup:
            done = subprocess.run(c, capture_output=True, text=True)
            if done.returncode not in (0, 3):
                return [f"setup failed ({done.returncode}): {' '.join(c)}: {done.stderr.strip()}"]
        time.sleep(0.01)  # the earlier files' mtimes before the start
        started = time.time_ns()
        proc = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        if kill_at == "first-write":
            wait_for_first_write(proc, root, started)
        else:
            time.sleep(rng.uniform(0.0, max_delay))
        finished = proc.poll() is not None
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        findings = []
        time.sleep(1.0)
        if left := orphans(root):
            findings.append("orphan " + ",".join(left))
        if Path(out).is_dir() and mixed(out, started):
            findings.append("mixed")
        # The next command on the folder: it must clear what the killed one left.
        done = subprocess.run(next_command(kind, command, out), capture_output=True, text=True)
        if done.returncode not in (0, 3):
            findings.append(f"next command failed ({done.returncode}): {done.stderr.strip()[:200]}")
        if left := debris(root):
            findings.append("debris " + ",".join(left[:5]))
        return findings + (["(finished before the kill)"] if finished and not findings else [])


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--kills", type=int, default=10, help="trials per kind")
    parser.add_argument("--kinds", default=",".join(KINDS))
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--max-delay", type=float, default=1.5, help="longest wait before the kill [s]")
    parser.add_argument("--kill-at", choices=("random", "first-write"), default="random",
                        help="kill after a random delay, or once the command has written its first file")
    parser.add_argument("--cli", default=str(ROOT / "build" / "cartpole"))
    args = parser.parse_args(argv)
    rng = random.Random(args.seed)
    table = {}
    for kind in args.kinds.split(","):
        counts = table.setdefault(kind, {"trials": 0, "mixed": 0, "orphan": 0, "debris": 0, "other": 0})
        for i in range(args.kills):
            findings = [f for f in trial(kind, args.cli, rng, args.max_delay, args.kill_at) if not f.startswith("(")]
            counts["trials"] += 1
            for f in findings:
                counts[f.split(" ")[0] if f.split(" ")[0] in counts else "other"] += 1
            print(f"{kind} #{i + 1}: {'; '.join(findings) or 'clean'}", flush=True)
    print("kind      trials  mixed  orphan  debris  other")
    for kind, c in table.items():
        print(f"{kind:<9} {c['trials']:>6} {c['mixed']:>6} {c['orphan']:>7} {c['debris']:>7} {c['other']:>6}")
    return 1 if any(c["mixed"] or c["orphan"] or c["debris"] or c["other"] for c in table.values()) else 0


if __name__ == "__main__":
    sys.exit(main())
