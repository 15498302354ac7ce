#!/usr/bin/python3
"""Two physics MCs of the same runs, compared run by run.

Usage: paired.py A B [--position-mm 1] [--angle-deg 0.5] [--json]

A and B are MC folders (runs.jsonl.zst or runs.jsonl inside) or runs files
of `pegaso mc --world physics`, of the same seed: the same scenario with a
setting changed, e.g. `sim: {sleep: false}` against `{sleep: true}`. Runs
are paired by index (their world seeds must agree).

- Tasks: a task of A agrees when B's run has the same task at that place,
  with the same true history, and every earlier task of the run agrees.
  Each first disagreement of a run is listed.
- Poses: in runs whose tasks all agree, each payload's final pose in A
  against B's (`final_poses`): the distance of the positions (mm) and the
  angle of the rotation between them (degrees). Those beyond the bounds
  are listed.
- Injected events per kind and realisation mismatches, summed over runs.

Prints a summary (--json: one JSON object); exits 1 when a pose is beyond
its bounds, 2 on bad input.
"""
import argparse
import json
import math
import os
import sys

KINDS = ("goTo_failure", "grasp_failure", "moveTo_failure", "slip", "fall", "shift")


def fail(message):
    print(f"paired.py: {message}", file=sys.stderr)
    sys.exit(2)


def runs_file(path):
    if os.path.isdir(path):
        found = [os.path.join(path, f) for f in ("runs.jsonl.zst", "runs.jsonl")
                 if os.path.exists(os.path.join(path, f))]
        if len(found) != 1:
            fail(f"{path}: holds {'no' if not found else 'two'} runs files")
        return found[0]
    if not os.path.exists(path):
        fail(f"{path}: no such file or folder")
    return path


def read_runs(path):
    path = runs_file(path)
    with open(path, "rb") as f:
        data = f.read()
    if path.endswith(".zst"):
        import zstandard
        text = b""
        while data:
            d = zstandard.ZstdDecompressor().decompressobj()
            text += d.decompress(data)
            data = d.unused_data
        data = text
    runs = {}
    for n, line in enumerate(data.decode().splitlines(), 1):
        try:
            r = json.loads(line)
            runs[r["run"]] = r
        except (ValueError, KeyError) as e:
            fail(f"{path}:{n}: not a run record ({e})")
    return path, runs


def angle_deg(p, q):
    """The rotation angle between two poses' quaternions, from the chord
    between them (well conditioned near 0, where acos of their dot is not)."""
    p = [v / math.hypot(*p[3:]) for v in p[3:]]
    q = [v / math.hypot(*q[3:]) for v in q[3:]]
    s = 1 if sum(a * b for a, b in zip(p, q)) >= 0 else -1
    chord = math.dist(p, [s * v for v in q])
    return math.degrees(4 * math.asin(min(1.0, chord / 2)))


def compare(a, b, position_mm, angle_bound):
    out = {"runs": 0, "tasks": 0, "tasks_agreeing": 0, "runs_agreeing": 0,
           "divergences": [], "poses_compared": 0, "max_position_mm": 0.0,
           "max_angle_deg": 0.0, "poses_beyond": [],
           "injected": {k: [0, 0] for k in KINDS}, "mismatches": [0, 0]}
    for i in sorted(set(a) & set(b)):
        ra, rb = a[i], b[i]
        if ra["seed"] != rb["seed"]:
            fail(f"run {i}: seeds {ra['seed']} and {rb['seed']}: not runs of one MC seed")
        out["runs"] += 1
        ta, tb = ra["tasks"], rb["tasks"]
        out["tasks"] += len(ta)
        agree = 0
        while (agree < min(len(ta), len(tb)) and ta[agree]["task"] == tb[agree]["task"]
               and ta[agree]["true_history"] == tb[agree]["true_history"]):
            agree += 1
        out["tasks_agreeing"] += agree
        whole = agree == len(ta) == len(tb)
        if not whole:
            def at(tasks):
                return ({"task": tasks[agree]["task"], "true_history": tasks[agree]["true_history"]}
                        if agree < len(tasks) else None)
            out["divergences"].append({"run": i, "task": agree, "a": at(ta), "b": at(tb)})
        for k in KINDS:
            out["injected"][k][0] += ra["injected"][k]["observed"]
            out["injected"][k][1] += rb["injected"][k]["observed"]
        out["mismatches"][0] += ra["mismatches"]
        out["mismatches"][1] += rb["mismatches"]
        if not whole:
            continue
        out["runs_agreeing"] += 1
        pa, pb = ra.get("final_poses"), rb.get("final_poses")
        if pa is None or pb is None:
            continue  # a sim fault, or not a physics run
        for name in sorted(set(pa) & set(pb)):
            d = 1000 * math.dist(pa[name][:3], pb[name][:3])
            t = angle_deg(pa[name], pb[name])
            out["poses_compared"] += 1
            out["max_position_mm"] = max(out["max_position_mm"], d)
            out["max_angle_deg"] = max(out["max_angle_deg"], t)
            if d > position_mm or t > angle_bound:
                out["poses_beyond"].append({"run": i, "payload": name,
                                            "position_mm": d, "angle_deg": t})
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("--position-mm", type=float, default=1.0)
    ap.add_argument("--angle-deg", type=float, default=0.5)
    ap.add_argument("--json", action="store_true")
    o = ap.parse_args()
    fa, a = read_runs(o.a)
    fb, b = read_runs(o.b)
    if set(a) != set(b):
        fail(f"{fa} and {fb} hold different runs")
    out = compare(a, b, o.position_mm, o.angle_deg)
    if o.json:
        print(json.dumps(out))
    else:
        print(f"runs {out['runs']}, whole runs agreeing {out['runs_agreeing']}")
        print(f"tasks of A agreeing {out['tasks_agreeing']} of {out['tasks']}")
        for d in out["divergences"]:
            print(f"  run {d['run']} task {d['task']}: A {d['a']}, B {d['b']}")
        print(f"final poses compared {out['poses_compared']}: at most "
              f"{out['max_position_mm']:.4f} mm and {out['max_angle_deg']:.4f} deg apart")
        for p in out["poses_beyond"]:
            print(f"  beyond: run {p['run']} {p['payload']}: {p['position_mm']:.3f} mm, "
                  f"{p['angle_deg']:.3f} deg")
        print("injected (A, B): " + ", ".join(f"{k} {v[0]}/{v[1]}"
                                              for k, v in out["injected"].items()))
        print(f"mismatches (A, B): {out['mismatches'][0]}/{out['mismatches'][1]}")
    sys.exit(1 if out["poses_beyond"] else 0)


if __name__ == "__main__":
    main()
