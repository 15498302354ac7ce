"""What the browser tests of pegaso's pages share (report_browser_test.py,
mc_report_browser_test.py): running a program with a timeout, headless
Chromium, the DOM it dumps as a tree, and the colours of a PNG screenshot.
"""
import html.parser
import os
import signal
import struct
import subprocess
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


def run(args, timeout, cwd=None, codes=(0,)):
    """Runs args in its own process group, killed whole on a timeout; its
    stdout, or SystemExit when its exit code is not one of `codes`."""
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
    if p.returncode not in codes:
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
