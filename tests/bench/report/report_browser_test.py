#!/usr/bin/env python3
"""report.html of `pegaso run`, as a browser shows it.

Runs the closed loop on scenarios/express_pallet.yaml in the physics world,
opens report.html in headless Chromium and checks, from the DOM Chromium
rendered, that every task of report.json has its section with its name, EP,
true and diagnosed history, differences marked where report.json says the
diagnosis or the belief was wrong, and that every image the page shows is
a PNG file of the output folder; every frame report.json names is shown;
every clip is a video of the task's section that Chromium loads and decodes
at report.json's duration and size (video_probe.js), and a clip whose file
is gone is found.
A screenshot must not be blank: many colours, and the flat colours of the
first frame (the frames were drawn, not only the text).

Usage: report_browser_test.py PEGASO_BINARY SOURCE_DIR
"""
import json
import os
import shutil
import sys
import tempfile

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from browser import check, chromium, colours, failures, run, Tree  # noqa: E402


def steps(cell):
    return [s.content() for s in cell.all("span", "step")] if cell else []


def check_task(section, t):
    i = t["index"]
    check(section.attrs.get("data-task") == t["task"], "task %d: data-task" % i)
    heading = next(section.all("h2")).content()
    check(t["task"] in heading and "EP %.4f" % t["ep"] in heading,
          "task %d: heading %r names the task and its EP" % (i, heading))
    table = next(section.all("table", "histories"))
    true_steps, diagnosed = [], []
    for row in table.all("tr"):
        for cell in row.all("td", "true-history"):
            true_steps += steps(cell)
        for cell in row.all("td", "diagnosed-history"):
            diagnosed += steps(cell)
    check(true_steps == t["true_history"], "task %d: true history %r" % (i, true_steps))
    check(diagnosed == (t["diagnosis"]["history"] or []),
          "task %d: diagnosed history %r" % (i, diagnosed))
    diff = [r for r in table.all("tr", "diff")]
    check(bool(diff) == (not t["history_correct"]), "task %d: history differences marked" % i)
    states = next(section.all("table", "states"))
    check(bool(list(states.all("tr", "diff"))) == (not t["state_correct"]),
          "task %d: state differences marked" % i)


def clips_of(report):
    """(path, duration, width, height) of every clip report.json names."""
    return sorted((c["path"], c["duration"], c["width"], c["height"])
                  for t in report["tasks"] if t["clips"]
                  for c in t["clips"]["cameras"].values())


def video_problems(tmp, out, page, report):
    """What is wrong with the page's videos as Chromium plays them: each must
    load with its first frame decoded, at report.json's duration and size.
    The probe (video_probe.js) is added to a copy of the page beside it."""
    probe = open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "video_probe.js")).read()
    probed = os.path.join(out, "probe.html")
    with open(probed, "w") as f:
        f.write(open(page).read().replace("</body>", "<script>" + probe + "</script></body>"))
    tree = Tree()
    tree.feed(chromium(tmp, probed, "--virtual-time-budget=30000", "--dump-dom"))
    os.remove(probed)
    pre = [p for p in tree.root.all("pre") if p.attrs.get("id") == "probe"]
    if not pre or not pre[0].content().strip():
        return ["the videos never all answered"]
    answers = json.loads(pre[0].content())
    problems = []
    expected = {c[0]: c[1:] for c in clips_of(report)}
    if sorted(a["src"] for a in answers) != sorted(expected):
        problems.append("the page's videos are not the clips report.json names")
    for a in answers:
        if "error" in a:
            problems.append("%s does not play (media error %s)" % (a["src"], a["error"]))
        elif a["src"] in expected:
            duration, width, height = expected[a["src"]]
            if abs(a["duration"] - duration) > 0.005 or (a["width"], a["height"]) != (width, height):
                problems.append("%s: %.3f s %dx%d, report.json says %.3f s %dx%d" % (
                    a["src"], a["duration"], a["width"], a["height"], duration, width, height))
    return problems


def check_clips(tmp, out, page, report, root):
    for section, t in zip(root.all("section", "task"), report["tasks"]):
        i = t["index"]
        videos = [v.attrs.get("src") for v in section.all("video")]
        check(sorted(videos) == sorted(c["path"] for c in t["clips"]["cameras"].values()),
              "task %d: a video a camera" % i)
        for bar in section.all("div", "marks"):
            check(len(list(bar.all("span", "mark"))) == len(t["true_history"]),
                  "task %d: a mark a step of the true history" % i)
    problems = video_problems(tmp, out, page, report)
    for p in problems:
        check(False, p)
    # The probe sees a broken clip: with one file gone, that clip alone fails.
    gone = clips_of(report)[0][0]
    os.rename(os.path.join(out, gone), os.path.join(tmp, "gone.webm"))
    broken = video_problems(tmp, out, page, report)
    os.rename(os.path.join(tmp, "gone.webm"), os.path.join(out, gone))
    check(len(broken) == 1 and gone in broken[0],
          "a missing clip is the one problem found: %r" % broken)
    return len(clips_of(report))


def main():
    pegaso, source = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    tmp = tempfile.mkdtemp(prefix="pegaso_report_browser_")
    out = os.path.join(tmp, "out")
    run([pegaso, "run", os.path.join(source, "scenarios/express_pallet.yaml"), "--out", out],
        timeout=600)
    report = json.load(open(os.path.join(out, "report.json")))
    page = os.path.join(out, "report.html")
    tree = Tree()
    tree.feed(chromium(tmp, page, "--dump-dom"))
    root = tree.root

    sections = list(root.all("section", "task"))
    check(len(report["tasks"]) > 0, "the run has tasks")
    check([s.attrs.get("data-index") for s in sections]
          == [str(t["index"]) for t in report["tasks"]], "one section a task, in order")
    for section, t in zip(sections, report["tasks"]):
        check_task(section, t)
    summary = next(root.all("table", "summary")).content()
    check(report["stop_reason"] in summary and str(report["seed"]) in summary,
          "the summary names the stop reason and the seed")

    shown = [img.attrs.get("src") for img in root.all("img")]
    for src in shown:
        path = os.path.join(out, src)
        check(os.path.isfile(path) and open(path, "rb").read(8) == b"\x89PNG\r\n\x1a\n",
              "image %s is a PNG of the output folder" % src)
    named = [f[kind] for t in report["tasks"] for f in t["frames"].values()
             for kind in ("raw", "annotated")]
    check(sorted(shown) == sorted(named), "the page shows every frame report.json names")

    videos = check_clips(tmp, out, page, report, root)

    shot = os.path.join(tmp, "shot.png")
    chromium(tmp, page, "--screenshot=" + shot, "--window-size=1280,2000")
    seen = colours(shot)
    check(len(seen) > 200, "the screenshot has %d colours" % len(seen))
    background = seen.most_common(1)[0][1]
    check(sum(seen.values()) - background > 0.2 * sum(seen.values()),
          "a fifth of the screenshot or more is not its background")
    # The frames' flat colours (the scene's background, the pallet), give or
    # take the sensor noise and the scaling, cover a good part of the shot.
    frame = colours(os.path.join(out, named[0]))
    for colour, _ in frame.most_common(2):
        near = sum(n for c, n in seen.items() if max(abs(a - b) for a, b in zip(c, colour)) <= 6)
        check(near > 5000, "the first frame's colour %r is drawn (%d pixels)"
              % (tuple(colour), near))

    if failures:
        print("%d check(s) failed; output kept in %s" % (len(failures), tmp))
        return 1
    shutil.rmtree(tmp)
    print("report.html: %d tasks, %d images, %d clips played, %d screenshot colours: ok"
          % (len(sections), len(shown), videos, len(seen)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
