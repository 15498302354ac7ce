#!/usr/bin/env python3
"""bench/mc/paired.py on the runs of real MCs.

Runs `pegaso mc scenarios/express_pallet.yaml --world physics --runs 3` and
checks that every run records each payload's final pose (a unit quaternion,
above the floor), that a model-world MC records none, that paired.py finds
the MC equal to itself, and that it finds what was changed in a copy: a
payload moved 2 mm, one turned 1 degree (both beyond its default bounds of
1 mm and 0.5 degrees), a true history changed (the run's poses then not
compared), and a pose moved 0.5 mm, within the bounds.

Usage: paired_test.py PEGASO_BINARY SOURCE_DIR
"""
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile


def check(ok, what):
    if not ok:
        sys.exit("paired_test: " + what)


def mc(pegaso, src, out, world):
    done = subprocess.run(
        [pegaso, "mc", os.path.join(src, "scenarios/express_pallet.yaml"), "--world", world,
         "--runs", "3", "--jobs", "1", "--seed", "4", "--runs-format", "jsonl", "--out", out],
        capture_output=True, text=True, check=False)
    check(done.returncode == 0, "pegaso mc exited %d: %s" % (done.returncode, done.stderr))
    with open(os.path.join(out, "runs.jsonl")) as f:
        return [json.loads(line) for line in f]


def paired(src, a, b):
    done = subprocess.run([sys.executable, os.path.join(src, "bench/mc/paired.py"), a, b, "--json"],
                          capture_output=True, text=True, check=False)
    check(done.returncode in (0, 1), "paired.py exited %d: %s" % (done.returncode, done.stderr))
    return done.returncode, json.loads(done.stdout)


def write(path, runs):
    with open(path, "w") as f:
        for r in runs:
            f.write(json.dumps(r) + "\n")


def turned_about_z(q, degrees):
    """q followed by a turn about the world's z axis."""
    h = math.radians(degrees) / 2
    c, s = math.cos(h), math.sin(h)
    w, x, y, z = q
    return [c * w - s * z, c * x - s * y, c * y + s * x, c * z + s * w]


def main():
    pegaso, src = sys.argv[1], sys.argv[2]
    tmp = tempfile.mkdtemp(prefix="pegaso_paired_")
    try:
        a = os.path.join(tmp, "a")
        runs = mc(pegaso, src, a, "physics")
        payloads = {"p1", "p2", "p3", "p4", "p5", "p6"}
        for r in runs:
            poses = r.get("final_poses")
            check(poses is not None and set(poses) == payloads,
                  "run %d's final poses: %s" % (r["run"], poses))
            for name, p in poses.items():
                check(len(p) == 7 and p[2] > 0, "run %d %s: pose %s" % (r["run"], name, p))
                check(abs(math.hypot(*p[3:]) - 1) < 1e-5, "run %d %s: not a unit quaternion" % (r["run"], name))
        model = mc(pegaso, src, os.path.join(tmp, "model"), "model")
        check(all("final_poses" not in r for r in model), "a model-world run records poses")

        tasks = sum(len(r["tasks"]) for r in runs)
        rc, same = paired(src, a, a)
        check(rc == 0 and same["runs"] == 3 and same["tasks_agreeing"] == tasks == same["tasks"],
              "the MC against itself: %s" % same)
        check(same["poses_compared"] == 18 and same["max_position_mm"] == 0 and same["max_angle_deg"] == 0,
              "the MC against itself: %s" % same)

        changed = json.loads(json.dumps(runs))
        changed[0]["final_poses"]["p2"][0] += 0.002
        q = changed[2]["final_poses"]["p5"]
        q[3:] = turned_about_z(q[3:], 1.0)
        changed[1]["tasks"][0]["true_history"] = ["not_what_happened"]
        b = os.path.join(tmp, "b.jsonl")
        write(b, changed)
        rc, diff = paired(src, a, b)
        check(rc == 1, "paired.py exited %d with poses beyond its bounds" % rc)
        beyond = {(p["run"], p["payload"]): p for p in diff["poses_beyond"]}
        check(set(beyond) == {(0, "p2"), (2, "p5")}, "poses beyond: %s" % diff["poses_beyond"])
        check(abs(beyond[(0, "p2")]["position_mm"] - 2) < 1e-6 and beyond[(0, "p2")]["angle_deg"] == 0,
              "the moved pose: %s" % beyond[(0, "p2")])
        check(abs(beyond[(2, "p5")]["angle_deg"] - 1) < 1e-3 and beyond[(2, "p5")]["position_mm"] == 0,
              "the turned pose: %s" % beyond[(2, "p5")])
        check([d["run"] for d in diff["divergences"]] == [1] and diff["divergences"][0]["task"] == 0,
              "divergences: %s" % diff["divergences"])
        check(diff["tasks_agreeing"] == tasks - len(runs[1]["tasks"]) and diff["poses_compared"] == 12,
              "with run 1 diverging: %s" % diff)

        within = json.loads(json.dumps(runs))
        within[0]["final_poses"]["p1"][1] -= 0.0005
        write(b, within)
        rc, near = paired(src, a, b)
        check(rc == 0 and not near["poses_beyond"] and abs(near["max_position_mm"] - 0.5) < 1e-6,
              "a pose 0.5 mm away: %s" % near)
        print("paired_test: %d tasks, 18 poses; the changes found, and only those" % tasks)
    finally:
        shutil.rmtree(tmp)


if __name__ == "__main__":
    main()
