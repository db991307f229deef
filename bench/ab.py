#!/usr/bin/env python3
"""bench/ab.py — paired A/B timing of drop-in builds (or Mesa) on one bench scene.

Each round runs the scene once per side, in turn, so that a slow spell of this shared machine
falls on every side of the round; the table shows, per side, the median of the runs' median
ms/frame, the fastest frame, and the median (quartiles) over the rounds of the run's time
divided by the first side's run of the same round (< 1: faster than the first side).

Usage: python3 bench/ab.py SCENE ROUNDS FRAMES SIDE [SIDE...] [--mode MODE]
  SCENE   a program of bench/out/bin (built by bench/run.sh): spheres_8lights, fill_large,
          small_triangles, mid_spheres, teapots, redbook
  MODE    the program's mode argument (mid_spheres: immediate, arrays, lists, colors,
          readback; redbook: light, material, scene)
  SIDE    a directory holding a drop-in libOSMesa.so.8 (a copy of target/dropin), or `mesa`
          (the system's llvmpipe); `DIR:NAME=VALUE` also sets an environment variable (a
          second copy of the first side with a dummy variable is a control: its ratio shows
          the noise of the run)

Example, a change against the build before it:
  cp -r target/dropin /tmp/before; (edit, bash tools/build-dropin.sh); cp -r target/dropin /tmp/after
  python3 bench/ab.py spheres_8lights 20 20 /tmp/before /tmp/after /tmp/before:CONTROL=1
"""
import os
import re
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))


def parse(argv):
    mode = None
    if "--mode" in argv:
        i = argv.index("--mode")
        if i + 1 >= len(argv):
            sys.exit("--mode needs a value")
        mode = argv[i + 1]
        argv = argv[:i] + argv[i + 2:]
    if len(argv) < 4:
        sys.exit(__doc__)
    scene, rounds, frames, sides = argv[0], argv[1], argv[2], argv[3:]
    try:
        rounds, frames = int(rounds), int(frames)
    except ValueError:
        sys.exit(f"ROUNDS and FRAMES must be integers, not {rounds!r} and {frames!r}")
    if rounds < 1 or frames < 1:
        sys.exit("ROUNDS and FRAMES must be at least 1")
    return scene, mode, rounds, frames, sides


def side_env(side):
    path, *assignments = side.split(":")
    env = dict(os.environ)
    for a in assignments:
        if "=" not in a:
            sys.exit(f"{side}: expected DIR:NAME=VALUE")
        k, v = a.split("=", 1)
        env[k] = v
    if path != "mesa":
        lib = os.path.join(path, "libOSMesa.so.8")
        if not os.path.exists(lib):
            sys.exit(f"{side}: no {lib}")
        env["LD_LIBRARY_PATH"] = path
    return env


def main():
    scene, mode, rounds, frames, sides = parse(sys.argv[1:])
    program = os.path.join(HERE, "out", "bin", scene)
    if not os.access(program, os.X_OK):
        sys.exit(f"no {program}: run bench/run.sh once to build the scenes")
    envs = [side_env(s) for s in sides]
    runs = {s: [] for s in sides}
    with tempfile.TemporaryDirectory() as out:
        for _ in range(rounds):
            for side, env in zip(sides, envs):
                args = [program, str(frames), out] + ([mode] if mode else [])
                p = subprocess.run(args, env=env, capture_output=True, text=True)
                m = re.search(r"median_ms=([0-9.]+) min_ms=([0-9.]+)", p.stdout)
                if p.returncode != 0 or not m:
                    sys.exit(f"{side}: {scene} failed (exit {p.returncode}): {p.stderr.strip()[-400:]}")
                runs[side].append((float(m.group(1)), float(m.group(2))))
    first = runs[sides[0]]
    print(f"{scene}{' ' + mode if mode else ''}: {rounds} rounds of {frames} frames")
    print(f"| side | median ms | fastest ms | time / first side, median (quartiles) |")
    print(f"|---|---:|---:|---:|")
    for side in sides:
        r = runs[side]
        ratios = [a[0] / b[0] for a, b in zip(r, first)]
        q = statistics.quantiles(ratios, n=4) if len(ratios) > 1 else ratios * 3
        median = statistics.median(x[0] for x in r)
        fastest = min(x[1] for x in r)
        print(f"| {side} | {median:.2f} | {fastest:.2f} | {statistics.median(ratios):.3f} ({q[0]:.3f}–{q[2]:.3f}) |")


if __name__ == "__main__":
    main()
