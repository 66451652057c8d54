#!/usr/bin/env python3
"""The headline performance figures against their targets, as one Markdown table.

Runs, from an existing release build (cmake --preset release && cmake --build --preset release):
the demo frame at 1280x720 three ways (bench_stage), the window's frame rate under Xvfb, the first
picture (scripts/startup.sh), a 50-frame sequence to PNG, instanced against per-object draws and
levels of detail (bench_render), the bloom chain (bench_postfx), scene evaluation (bench_scene) and
the teapot's tessellation (bench_geometry). Prints the machine, the load average before and after,
then one row per figure: what, measured, target, met. Figures are only comparable on a quiet
machine: run it with nothing else running, and compare runs only at the same load.

    scripts/perf-summary.py [--build build/release] [--quick]

--quick shortens every measurement (for trying the script, not for figures). The window row needs
xvfb-run (Debian's xvfb); without it that row says it was skipped. Exit status: 0 when every
measured row meets its target, 1 when one does not, 2 when a measurement failed.
"""

import argparse
import json
import os
import pathlib
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent


def fail(message):
    print(f"perf-summary.py: {message}", file=sys.stderr)
    sys.exit(2)


def load_average():
    return " ".join(pathlib.Path("/proc/loadavg").read_text().split()[:3])


def run(cmd, **kwargs):
    done = subprocess.run(cmd, capture_output=True, text=True, **kwargs)
    if done.returncode != 0:
        fail(f"{' '.join(map(str, cmd))} failed ({done.returncode}):\n{done.stderr[-2000:]}")
    return done.stdout


def benchmark(exe, pattern, min_time):
    """The named benchmarks' JSON rows, keyed by run name."""
    out = run([exe, f"--benchmark_filter={pattern}", f"--benchmark_min_time={min_time}",
               "--benchmark_format=json"])
    rows = {b["run_name"]: b for b in json.loads(out)["benchmarks"]}
    if not rows:
        fail(f"{exe.name}: no benchmark matches {pattern!r}")
    return rows


def timed(cmd, env=None):
    start = time.perf_counter()
    run(cmd, env=env)
    return time.perf_counter() - start


def ms(row):
    """A benchmark row's time in milliseconds, whatever its unit."""
    scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[row["time_unit"]]
    return row["real_time"] * scale


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=str(ROOT / "build/release"))
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args()
    build = pathlib.Path(args.build)
    bench = build / "benchmarks"
    engine = build / "apps/engine/engine"
    scene = build / "scenes/solar_system.xml"
    for needed in (bench / "bench_stage", engine, scene):
        if not needed.exists():
            fail(f"no {needed}: build the release preset first "
                 "(cmake --preset release && cmake --build --preset release)")
    os.environ.setdefault("LP_NUM_THREADS", "2")
    long = 0.2 if args.quick else 2
    short = 0.1 if args.quick else 0.5
    rows = []  # (what, measured, target, met: True / False / None for not measured)

    def row(what, measured, target, met):
        rows.append((what, measured, target, met))

    started = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())
    load_before = load_average()

    demo = benchmark(bench / "bench_stage", "demo_plain|demo_postfx/(0|2)/", long)
    chain = ms(demo["BM_demo_postfx/2/real_time"])
    plain = ms(demo["BM_demo_plain/real_time"])
    off = ms(demo["BM_demo_postfx/0/real_time"])
    row("demo frame 1280×720, chain bloom (`BM_demo_postfx/2`)", f"{chain:.1f} ms", "≤ 33 ms",
        chain <= 33)
    row("demo frame, plain resolve / bloom off (`BM_demo_plain`, `BM_demo_postfx/0`)",
        f"{plain:.1f} / {off:.1f} ms", "≤ 25 ms", max(plain, off) <= 25)

    if shutil.which("xvfb-run"):
        xvfb = ["xvfb-run", "-a", "-s", "-screen 0 1280x800x24"]
        frames = (30, 150)
        window = [timed(xvfb + [engine, scene, "--frames", str(n), "--no-vsync", "--quiet"])
                  for n in frames]
        fps = (frames[1] - frames[0]) / (window[1] - window[0])
        row("window under Xvfb, `--no-vsync`, frames 30 → 150", f"{fps:.1f} fps", "≥ 30 fps",
            fps >= 30)
    else:
        row("window under Xvfb", "skipped: no xvfb-run (apt-get install xvfb)", "≥ 30 fps", None)

    startup_env = dict(os.environ, RUNS="3" if args.quick else "5")
    startup = run([ROOT / "scripts/startup.sh", build], env=startup_env)
    median = float(startup.strip().splitlines()[-1].split()[2])
    row("first picture, whole process (`scripts/startup.sh`, median)", f"{median:.2f} s",
        "≤ 0.8 s", median <= 0.8)

    with tempfile.TemporaryDirectory() as out:
        seq = [timed([engine, scene, "--headless", "--frames", str(n), "-o",
                      f"{out}/f{n}_%04d.png", "--size", "1280x720", "--quiet"])
               for n in (10, 50)]
    rate = 40 / (seq[1] - seq[0])
    row("sequence to PNG at 720p, frames 10 → 50", f"{rate:.1f} frames/s", "≥ 15 frames/s",
        rate >= 15)

    render = benchmark(bench / "bench_render",
                       "FrameLod/10000|FrameInstanced/10000|FramePerObject/10000", short)
    # Long enough for a dozen pairs of the 10 000-object frame: its interval needs them.
    render |= benchmark(bench / "bench_render", "InstancingRatio", 0.5 if args.quick else 8)
    lod = ms(render["BM_FrameLod/10000/real_time"])
    row("10 000 spheres, the engine's default view (`BM_FrameLod/10000`)", f"{lod:.1f} ms",
        "≤ 100 ms", lod <= 100)
    row("the same without LOD, instanced / one draw each",
        f"{ms(render['BM_FrameInstanced/10000/real_time']):.0f} / "
        f"{ms(render['BM_FramePerObject/10000/real_time']):.0f} ms", "", None)
    for small, mesh in ((0, "352-triangle"), (1, "40-triangle")):
        ratios, ok = [], True
        for n in (1, 100, 1000, 10000):
            r = render[f"BM_InstancingRatio/{n}/small:{small}/real_time"]
            ratios.append(f"{r['instanced_over_per_object']:.3f} "
                          f"[{r['ratio_ci95_low']:.3f}, {r['ratio_ci95_high']:.3f}]")
            # Met where instanced is not measurably slower: the 95 % interval reaches 1 or below.
            ok = ok and r["ratio_ci95_low"] <= 1.0
        row(f"instanced ÷ per-object, {mesh} mesh, 1 / 100 / 1 000 / 10 000 objects "
            "(`BM_InstancingRatio`, 95 % interval)", "; ".join(ratios),
            "≤ 1 (not measurably slower)", ok)

    copies, ratio = [], []
    for _ in range(1 if args.quick else 3):
        bloom = benchmark(bench / "bench_postfx", "BloomRatio/720", short)
        only = next(iter(bloom.values()))
        copies.append(only["chain_x_copy"])
        ratio.append(only["bloom_ratio"])
    row("bloom chain minus composite at 720p, in copy passes (`BM_BloomRatio/720`)",
        " / ".join(f"{c:.2f}" for c in copies), "≤ 3", max(copies) <= 3)
    row("`bloom_ratio`, chain ÷ the report's ping-pong at 720p",
        " / ".join(f"{r:.3f}" for r in ratio), "≤ 0.08", max(ratio) <= 0.08)

    scene_rows = benchmark(bench / "bench_scene",
                           "Planned(Static|AlignedCurve|AlignedCurveWithPaths)/10000", short)
    evaluation = [ms(scene_rows[f"BM_Planned{k}/10000"])
                  for k in ("Static", "AlignedCurve", "AlignedCurveWithPaths")]
    row("evaluate 10 000 nodes: static / aligned curves / with paths (`BM_Planned*`)",
        " / ".join(f"{e:.3f}" for e in evaluation) + " ms", "≤ 0.25 / 0.5 / 2 ms",
        all(e <= t for e, t in zip(evaluation, (0.25, 0.5, 2.0))))

    teapot = benchmark(bench / "bench_geometry", "BM_teapot/1000000", short)
    vertices = next(iter(teapot.values()))["items_per_second"] / 1e6
    row("teapot tessellation, 1e6 vertices (`BM_teapot/1000000`)", f"{vertices:.0f} M vertices/s",
        "≥ 150 M vertices/s", vertices >= 150)

    cpu = next((line.split(":", 1)[1].strip()
                for line in pathlib.Path("/proc/cpuinfo").read_text().splitlines()
                if line.startswith("model name")), "unknown CPU")
    print(f"Started {started}; {os.cpu_count()} × {cpu}; LP_NUM_THREADS="
          f"{os.environ['LP_NUM_THREADS']}; load average {load_before} before, "
          f"{load_average()} after{' (--quick: not figures)' if args.quick else ''}.\n")
    print("| what | measured | target | met |\n|---|---:|---:|:---:|")
    marks = {True: "✓", False: "✗", None: "–"}
    for what, measured, target, met in rows:
        print(f"| {what} | {measured} | {target} | {marks[met]} |")
    return 1 if any(met is False for *_, met in rows) else 0


if __name__ == "__main__":
    sys.exit(main())
