"""The performance targets (issue 13) from the benchmarks' JSON output.

    python3 bench/summary.py build/bench [paper_seconds]

Reads <dir>/{render,rollout,bullet,process}.json (whichever exist), takes
each benchmark's fastest repetition when it was repeated (on a shared
machine interference only adds time, and it comes and goes: the loop's
repetitions fall into two modes ~1.4x apart, so a median of five can land
in either), and prints one Markdown row per
target: what was measured, its floor from the same run, the ratio, and the
target. A missing benchmark file leaves its rows out.
"""

import json
import sys
from pathlib import Path

_UNIT_MS = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}


def load(path, errors=None):
    """name -> benchmark entry; of a repeated benchmark, its fastest run.

    A benchmark that ended with an error is left out, its message appended to
    `errors`."""
    if not path.exists():
        return {}
    entries = {}
    for b in json.loads(path.read_text())["benchmarks"]:
        if b.get("error_occurred"):
            if errors is not None:
                errors.append(f"{path.name}: {b['run_name']}: {b.get('error_message', 'failed')}")
            continue
        if b.get("run_type") == "aggregate":
            continue
        kept = entries.get(b["run_name"])
        if kept is None or b["real_time"] < kept["real_time"]:
            entries[b["run_name"]] = b
    return entries


def ms(entry):
    return entry["real_time"] * _UNIT_MS[entry.get("time_unit", "ns")]


def step_ns(entry):
    return entry["ns_per_step"] * 1e9  # an inverted rate: seconds per step


def rows(directory, paper_seconds, errors):
    out = []
    render = load(directory / "render.json", errors)
    for size in ("640/480", "1280/720"):
        e = render.get(f"RenderOnly/{size}/4/real_time")
        if e:
            out.append((f"render only {size.replace('/', 'x')} (fps; CPU ms/frame)",
                        f"{e['fps']:.1f}; {e['cpu_ms_per_frame']:.1f}", "-", "-", "report"))
    for kind, target in (("PngExport", 0.3), ("VideoExport", 0.4)):
        for size in ("640/480", "1280/720"):
            e = render.get(f"{kind}/{size}/iterations:1/manual_time")
            if e and (kind == "PngExport" or size == "1280/720"):
                label = "PNG export" if kind == "PngExport" else "video export 60 fps"
                out.append((f"{label} {size.replace('/', 'x')} (fps)", f"{e['fps']:.1f}",
                            f"ffmpeg {e['floor_fps']:.1f}", f"{e['ratio_vs_ffmpeg']:.2f}", f">= {target}"))

    rollout = load(directory / "rollout.json", errors)
    for plant, target in (("paper", 1.2), ("bullet", 1.1)):
        loop, bare = rollout.get(f"BM_Rollout/{plant}"), rollout.get(f"BM_Bare/{plant}")
        if loop and bare:
            a, b = step_ns(loop), step_ns(bare)
            out.append((f"run_rollout vs bare loop, {plant} (ns per period)", f"{a:.0f}",
                        f"bare {b:.0f}", f"{a / b:.2f}", f"<= {target}"))
    disturbed = rollout.get("BM_BareDisturbed/paper")
    if disturbed and rollout.get("BM_Rollout/paper"):
        a, b = step_ns(rollout["BM_Rollout/paper"]), step_ns(disturbed)
        out.append(("run_rollout vs bare_disturbed, paper (ns per period)", f"{a:.0f}",
                    f"bare_disturbed {b:.0f}", f"{a / b:.2f}", "-"))
    csv = rollout.get("BM_Csv")
    if csv:
        out.append(("CSV formatting (ns per row)", f"{csv['ns_per_row'] * 1e9:.0f}", "-", "-", "<= 300"))

    bullet = load(directory / "bullet.json", errors)
    plant, raw = bullet.get("BM_BulletPlant/rk4:1"), bullet.get("BM_RawBullet/rk4:1")
    if plant and raw:
        out.append(("BulletPlant step vs raw Bullet step, RK4 (us)", f"{ms(plant) * 1e3:.2f}",
                    f"raw {ms(raw) * 1e3:.2f}", f"{ms(plant) / ms(raw):.2f}", "<= 1.1"))

    process = load(directory / "process.json", errors)
    run, help_, true = (process.get(f"BM_{n}/manual_time") for n in ("Run10s", "Help", "True"))
    if run and help_ and true:
        out.append(("10 s paper run, start to exit (ms)", f"{ms(run):.1f}",
                    f"--help {ms(help_):.1f}, /bin/true {ms(true):.1f}",
                    f"{ms(run) / 15.0:.2f} of target", "< 15"))
    if paper_seconds is not None:
        out.append(("scripts/paper.sh after the build (s)", f"{paper_seconds:.1f}", "-",
                    f"{paper_seconds / 40.0:.2f} of target", "< 40"))
    return out


def main(argv):
    directory = Path(argv[1])
    paper_seconds = float(argv[2]) if len(argv) > 2 else None
    errors = []
    print("| target | measured | floor (same run) | ratio | target |")
    print("|---|---|---|---|---|")
    for row in rows(directory, paper_seconds, errors):
        print("| " + " | ".join(row) + " |")
    for error in errors:
        print(f"\nnot measured: {error}")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
