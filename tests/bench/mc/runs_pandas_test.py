#!/usr/bin/env python3
"""runs.jsonl.zst of `pegaso mc`, as pandas reads it.

Runs `pegaso mc --world model --runs 2500 --jobs 2 --json` on
scenarios/express_pallet.yaml (2500 runs: three zstd frames or more, a frame
once 1000 runs wait or sooner once a second has passed), checks that the
file holds that many frames, each decoding on its own, then reads it with `pandas.read_json(FILE, lines=True)` and checks the
frame against the summary the command printed: a row per run in index
order, the goal rate's count, the tasks, the stop reasons and the first
task's history accuracy.

Usage: runs_pandas_test.py PEGASO_BINARY SOURCE_DIR
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

import pandas
import zstandard

RUNS = 2500


def frames(path):
    """The texts of the file's zstd frames, each decoded on its own."""
    with open(path, "rb") as f:
        data = f.read()
    out = []
    while data:
        d = zstandard.ZstdDecompressor().decompressobj()
        out.append(d.decompress(data))
        data = d.unused_data
    return out


def check(ok, what):
    if not ok:
        sys.exit("runs_pandas_test: " + what)


def main():
    pegaso, src = sys.argv[1], sys.argv[2]
    tmp = tempfile.mkdtemp(prefix="pegaso_runs_pandas_")
    try:
        out = os.path.join(tmp, "mc")
        done = subprocess.run(
            [pegaso, "mc", os.path.join(src, "scenarios/express_pallet.yaml"), "--world", "model",
             "--runs", str(RUNS), "--jobs", "2", "--json", "--out", out],
            capture_output=True, text=True, check=False)
        check(done.returncode == 0, "pegaso mc exited %d: %s" % (done.returncode, done.stderr))
        summary = json.loads(done.stdout)
        path = os.path.join(out, "runs.jsonl.zst")
        texts = frames(path)
        check(len(texts) >= 3, "%d frames, not 3 or more" % len(texts))
        check(all(t.endswith(b"\n") for t in texts), "a frame ends inside a line")

        runs = pandas.read_json(path, lines=True)
        check(len(runs) == RUNS == summary["runs"],
              "pandas read %d runs; the summary says %d" % (len(runs), summary["runs"]))
        check(list(runs["run"]) == list(range(RUNS)), "the runs are not 0 .. %d in order" % (RUNS - 1))
        goal = summary["goal_rate"]
        check(int(runs["goal_reached"].sum()) == round(goal["value"] * goal["n"]),
              "%d runs reached the goal; the summary's goal rate is %s" % (runs["goal_reached"].sum(), goal))
        tasks = int(runs["tasks"].map(len).sum())
        check(tasks == summary["tasks"], "%d tasks; the summary says %d" % (tasks, summary["tasks"]))
        reasons = runs["stop_reason"].value_counts().to_dict()
        check(reasons == summary["stop_reasons"],
              "stop reasons %s; the summary says %s" % (reasons, summary["stop_reasons"]))
        correct = sum(t["history_correct"] for ts in runs["tasks"] for t in ts)
        history = summary["history_accuracy"]
        check(correct == round(history["value"] * history["n"]),
              "%d histories right; the summary's history accuracy is %s" % (correct, history))
        print("runs_pandas_test: pandas read %d runs in %d frames, as the summary says" % (len(runs), len(texts)))
    finally:
        shutil.rmtree(tmp)


if __name__ == "__main__":
    main()
