#!/usr/bin/env python3
"""report.html of `pegaso run`, as a browser shows it.

Runs the closed loop on scenarios/express_pallet.yaml in the physics world,
opens report.html in headless Chromium and checks, from the DOM Chromium
rendered, that every task of report.json has its section with its name, EP,
true and diagnosed history, differences marked where report.json says the
diagnosis or the belief was wrong, and that every image the page shows is
a PNG file of the output folder; every frame report.json names is shown.
A screenshot must not be blank: many colours, and the flat colours of the
first frame (the frames were drawn, not only the text).

Usage: report_browser_test.py PEGASO_BINARY SOURCE_DIR
"""
import html.parser
import json
import os
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import zlib
from collections import Counter

CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                  "--no-first-run", "--disable-background-networking",
                  "--disable-component-update", "--disable-sync"]
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL: " + what)


def run(args, timeout, cwd=None):
    """Runs args in its own process group, killed whole on a timeout."""
    try:
        p = subprocess.Popen(args, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             start_new_session=True)
    except FileNotFoundError:
        raise SystemExit("%s not found (bench/quickstart.sh test installs it)" % args[0])
    try:
        out, err = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        p.communicate()
        raise SystemExit("timed out after %d s: %s" % (timeout, " ".join(args)))
    if p.returncode != 0:
        raise SystemExit("exit %d: %s\n%s" % (p.returncode, " ".join(args), err.decode()))
    return out.decode()


def chromium(tmp, page, *extra):
    profile = tempfile.mkdtemp(dir=tmp, prefix="profile")  # a fresh profile each time
    return run(["chromium"] + CHROMIUM_FLAGS + ["--user-data-dir=" + profile] + list(extra)
               + ["file://" + page], timeout=120)


class Node:
    def __init__(self, tag, attrs, parent):
        self.tag, self.attrs, self.parent = tag, dict(attrs), parent
        self.children, self.text = [], ""

    def classes(self):
        return (self.attrs.get("class") or "").split()

    def all(self, tag=None, cls=None):
        for c in self.children:
            if (tag is None or c.tag == tag) and (cls is None or cls in c.classes()):
                yield c
            yield from c.all(tag, cls)

    def content(self):
        return self.text + "".join(c.content() for c in self.children)


class Tree(html.parser.HTMLParser):
    VOID = {"img", "meta", "br", "hr", "link", "input", "source", "col", "wbr"}

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.root = self.node = Node("#root", [], None)

    def handle_starttag(self, tag, attrs):
        n = Node(tag, attrs, self.node)
        self.node.children.append(n)
        if tag not in self.VOID:
            self.node = n

    def handle_endtag(self, tag):
        n = self.node
        while n is not None and n.tag != tag:
            n = n.parent
        if n is not None and n.parent is not None:
            self.node = n.parent

    def handle_data(self, data):
        # Text goes to a child of its own, so content() keeps document order.
        t = Node("#text", [], self.node)
        t.text = data
        self.node.children.append(t)


def decode_png(path):
    """(width, height, bytes a pixel, rows) of an 8-bit RGB or RGBA PNG."""
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(path + " is not a PNG")
    pos, idat, ihdr = 8, [], None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            ihdr = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat.append(body)
        pos += 12 + n
    w, h, depth, ctype, _, _, interlace = ihdr
    if depth != 8 or interlace or ctype not in (2, 6):
        raise ValueError(path + ": not 8-bit RGB(A), non-interlaced")
    bpp = 3 if ctype == 2 else 4
    raw, stride = zlib.decompress(b"".join(idat)), w * bpp
    prev, rows, i = bytearray(stride), [], 0
    for _ in range(h):
        f, line = raw[i], bytearray(raw[i + 1:i + 1 + stride])
        i += 1 + stride
        unfilter(f, line, prev, bpp)
        rows.append(bytes(line))
        prev = line
    return w, h, bpp, rows


def unfilter(f, line, prev, bpp):
    """Undoes a PNG row filter in place (0 none, 1 sub, 2 up, 3 average, 4 Paeth)."""
    if f == 1:
        for x in range(bpp, len(line)):
            line[x] = (line[x] + line[x - bpp]) & 255
    elif f == 2:
        line[:] = bytes((a + b) & 255 for a, b in zip(line, prev))
    elif f == 3:
        for x in range(len(line)):
            left = line[x - bpp] if x >= bpp else 0
            line[x] = (line[x] + ((left + prev[x]) >> 1)) & 255
    elif f == 4:
        for x in range(len(line)):
            a = line[x - bpp] if x >= bpp else 0
            b, c = prev[x], (prev[x - bpp] if x >= bpp else 0)
            p = a + b - c
            pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255


def colours(path):
    _, _, bpp, rows = decode_png(path)
    counts = Counter()
    for r in rows:
        counts.update(r[x:x + 3] for x in range(0, len(r), bpp))
    return counts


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
    print("report.html: %d tasks, %d images, %d screenshot colours: ok"
          % (len(sections), len(shown), len(seen)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
