#!/usr/bin/env python3
"""report.html of `pegaso mc`, as a browser shows it.

Runs `pegaso mc --world model --runs 2000` on scenarios/express_pallet.yaml
(with a gate that passes) and on scenarios/express_pallet_mismatch.yaml
(grasps failing twice as often as the model believes, with a gate that
fails), opens each report.html in headless Chromium and checks, from the
DOM Chromium rendered, that the summary's figures are summary.json's, each
gate is shown passed or failed as its lower bound says, and every plot is
an inline SVG drawn from the data: the calibration plot has a point and a
label "n N" per bin of summary.json, the accuracy plot names every task,
the injected plot every kind with its z, the time plot every stage, and
no two elements of the page (its plots' included) share an id. Where
the model is wrong the page shows what it costs: the largest EP bin off
the diagonal, and the history accuracy below the injection model's optimum
(the optimum then drawn beside the believed one). A screenshot is not
blank: many colours, and the plots' own colours drawn.

Usage: mc_report_browser_test.py PEGASO_BINARY SOURCE_DIR
"""
import json
import os
import shutil
import sys
import tempfile

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from browser import check, chromium, colours, failures, run, Tree  # noqa: E402

HALO = {"#ffffff", "white"}  # gnuplot blanks a disc behind each point of an error bar plot
# Colours only the plots use (the optimum under the believed model, the
# expected counts' bars).
PLOT_COLOURS = [(0xc7, 0x7d, 0x1a), (0x9f, 0xb3, 0xc8)]


def interval(i):
    return "%.4f [%.4f, %.4f]" % (i["value"], i["lo"], i["hi"])


def texts(svg):
    return [t.content().strip() for t in svg.all("text")]


def points(svg):
    """The point symbols gnuplot drew (not their shapes' definitions, which
    have ids, nor their halos)."""
    return [u for u in svg.all("use") if "Pt" in (u.attrs.get("xlink:href") or "")
            and "id" not in u.attrs and (u.attrs.get("color") or "").lower() not in HALO]


def summary_cells(root):
    table = next(root.all("table", "summary"))
    return {r.attrs["data-key"]: next(r.all("td")) for r in table.all("tr")
            if "data-key" in r.attrs}


def check_summary(name, root, s, gate):
    cells = summary_cells(root)
    text = {k: " ".join(c.content().split()) for k, c in cells.items()}
    check(text.get("runs") == str(s["runs"]), "%s: runs %r" % (name, text.get("runs")))
    check(text.get("tasks") == str(s["tasks"]), "%s: tasks %r" % (name, text.get("tasks")))
    for key in ("goal_rate", "goal_true_rate", "state_accuracy", "history_accuracy",
                "optimal_history_accuracy", "optimal_history_accuracy_true_model"):
        check(text.get(key, "").startswith(interval(s[key])),
              "%s: %s %r is %s" % (name, key, text.get(key), interval(s[key])))
    check(text.get("unexplained", "").startswith("%d tasks, rate %s" % (
        s["unexplained"]["tasks"], interval(s["unexplained"]["rate"]))), "%s: unexplained" % name)
    check(text.get("mismatches") == "%d in %d runs" % (s["mismatches"]["count"],
                                                        s["mismatches"]["runs"]),
          "%s: mismatches %r" % (name, text.get("mismatches")))
    check(text.get("sim_faults") == "%d runs" % s["sim_faults"]["runs"], "%s: sim faults" % name)
    check(text.get("runs_per_second", "").startswith(
        "%.1f runs/s" % s["timing"]["runs_per_second"]), "%s: runs per second" % name)
    key, minimum = gate
    passed = s[key]["lo"] >= minimum
    shown = [g for g in cells["gates"].all("span", "gate") if g.attrs.get("data-gate") == key]
    check(len(shown) == 1 and ("%.4f" % s[key]["lo"]) in shown[0].content()
          and ("passed" if passed else "failed") in shown[0].content(),
          "%s: gate %s shown %s" % (name, key, "passed" if passed else "failed"))


def plot(root, section_id):
    section = next(s for s in root.all("section") if s.attrs.get("id") == section_id)
    svgs = list(section.all("svg"))
    check(len(svgs) == 1 and list(svgs[0].all("path")), "%s: one SVG with paths" % section_id)
    return section, svgs[0] if svgs else Tree().root


def check_calibration(name, root, s):
    section, svg = plot(root, "calibration")
    bins = s["calibration"]
    check(len(points(svg)) == len(bins),
          "%s: calibration has %d points for %d bins" % (name, len(points(svg)), len(bins)))
    labels = sorted(t for t in texts(svg) if t.startswith("n "))
    check(labels == sorted("n %d" % b["n"] for b in bins),
          "%s: calibration labels %r" % (name, labels))
    rows = [r for r in next(section.all("table", "bins")).all("tr") if r.attrs.get("class")]
    off = [not (b["observed"]["lo"] <= b["mean_ep"] <= b["observed"]["hi"]) for b in bins]
    check([r.attrs["class"] == "off" for r in rows] == off, "%s: bins off the diagonal" % name)


def check_accuracy(name, root, s, mismatch):
    _, svg = plot(root, "accuracy")
    shown = texts(svg)
    for task in ["all tasks"] + list(s["by_task"]):
        check(task in shown, "%s: accuracy plot names %s" % (name, task))
    groups = 1 + len(s["by_task"])
    check(len(points(svg)) >= 2 * groups, "%s: state and history points" % name)
    true_optimum = any("injection (true) model" in t for t in shown)
    check(true_optimum == mismatch, "%s: the injection model's optimum drawn: %s"
          % (name, true_optimum))


def check_injected_and_time(name, root, s):
    _, svg = plot(root, "injected")
    shown = texts(svg)
    for kind, e in s["injected"].items():
        check(kind.replace("_", " ") in shown, "%s: injected plot names %s" % (name, kind))
        if e["z"] is not None:
            check("z %+.2f" % e["z"] in shown, "%s: %s's z" % (name, kind))
    _, svg = plot(root, "time")
    for stage in ("physics", "planning", "render", "vision", "reasoning", "other"):
        check(stage in texts(svg), "%s: time plot names %s" % (name, stage))


def check_cost(name, s, mismatch):
    """What a wrong model costs, from summary.json: EP above the frequency in
    the largest bin, and history accuracy under the true model's optimum."""
    largest = max(s["calibration"], key=lambda b: b["n"])
    history, optimum = s["history_accuracy"], s["optimal_history_accuracy_true_model"]
    if mismatch:
        check(largest["observed"]["hi"] < largest["mean_ep"], "%s: EP too high" % name)
        check(history["hi"] < optimum["value"], "%s: history accuracy under the optimum" % name)
        check(s["optimal_history_accuracy"] != optimum, "%s: two optima" % name)
    else:
        check(history["lo"] < optimum["hi"] and optimum["lo"] < history["hi"],
              "%s: history accuracy at the optimum" % name)
        check(s["optimal_history_accuracy"] == optimum, "%s: one optimum" % name)


def check_screenshot(name, tmp, page):
    shot = os.path.join(tmp, name + ".png")
    chromium(tmp, page, "--screenshot=" + shot, "--window-size=1280,4200")
    seen = colours(shot)
    check(len(seen) > 200, "%s: the screenshot has %d colours" % (name, len(seen)))
    background = seen.most_common(1)[0][1]
    check(sum(seen.values()) - background > 0.2 * sum(seen.values()),
          "%s: a fifth of the screenshot or more is not its background" % name)
    for colour in PLOT_COLOURS:
        near = sum(n for c, n in seen.items() if max(abs(a - b) for a, b in zip(c, colour)) <= 8)
        check(near > 100, "%s: the plots' colour %r is drawn (%d pixels)" % (name, colour, near))


def main():
    pegaso, source = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    tmp = tempfile.mkdtemp(prefix="pegaso_mc_report_browser_")
    cases = [("express_pallet", False, ("state_accuracy", 0.99), 0),
             ("express_pallet_mismatch", True, ("history_accuracy", 0.9), 3)]
    for name, mismatch, gate, code in cases:
        out = os.path.join(tmp, name)
        run([pegaso, "mc", os.path.join(source, "scenarios", name + ".yaml"), "--world", "model",
             "--runs", "2000", "--jobs", "2", "--out", out, "--min-" + gate[0].replace("_", "-"),
             str(gate[1])], timeout=600, codes=(code,))
        s = json.load(open(os.path.join(out, "summary.json")))
        page = os.path.join(out, "report.html")
        tree = Tree()
        tree.feed(chromium(tmp, page, "--dump-dom"))
        ids = [n.attrs["id"] for n in tree.root.all() if "id" in n.attrs]
        check(len(ids) == len(set(ids)), "%s: every id of the page is its own" % name)
        check_summary(name, tree.root, s, gate)
        check_calibration(name, tree.root, s)
        check_accuracy(name, tree.root, s, mismatch)
        check_injected_and_time(name, tree.root, s)
        check_cost(name, s, mismatch)
        check_screenshot(name, tmp, page)
        print("%s: history accuracy %s, optimal %s (believed model), %s (injection model)"
              % (name, interval(s["history_accuracy"]), interval(s["optimal_history_accuracy"]),
                 interval(s["optimal_history_accuracy_true_model"])))
    if failures:
        print("%d check(s) failed; output kept in %s" % (len(failures), tmp))
        return 1
    shutil.rmtree(tmp)
    print("mc report.html: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
