#!/usr/bin/python3
"""Clicks through review.html in a real browser (Debian's chromium, headless, driven through
its DevTools protocol with python3-websocket) and checks what the page shows against the
results file, read here with Python's json and not through the page (docs/TESTING.md,
"The review page in a browser").

    review_click.py --chromium /usr/bin/chromium --cli build/springopt --problem P.json \
        --results r.json --page rep/review.html [--vendor-page vrep/review.html --vendor-results v.json]
        [--fault]

It fails (exit 1, the failed assertion on stderr) when the page requests anything (any URL
but the page itself), when a script throws or logs an error, or when a click shows another
design than the one clicked: the title, the objectives' values, the reasons and the
workspace map of the clicked design are compared with the results file and with
`springopt map` of that design. --fault loads a copy of the page whose click handler shows
the next design instead of the clicked one and exits 0 only if the check catches exactly
that (the deliberate fault of the test).
"""
import argparse
import base64
import csv
import json
import os
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request

import websocket  # python3-websocket (Debian)


class Failure(Exception):
    pass


def check(cond, what):
    if not cond:
        raise Failure(what)


class Browser:
    """One headless chromium and one page, spoken to over the DevTools protocol."""

    def __init__(self, chromium):
        self.profile = tempfile.mkdtemp(prefix="springopt-chromium-")
        self.proc = subprocess.Popen(
            [chromium, "--headless=new", "--no-sandbox", "--disable-gpu", "--no-first-run", "--no-default-browser-check",
             "--disable-extensions", "--disable-background-networking", "--disable-component-update",
             "--disable-sync", "--metrics-recording-only", "--remote-debugging-port=0", "--user-data-dir=" + self.profile,
             "--window-size=1300,1000", "about:blank"],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        port_file = os.path.join(self.profile, "DevToolsActivePort")
        for _ in range(600):  # up to 60 s for the browser to start
            if os.path.exists(port_file) and open(port_file).read().count("\n") >= 1:
                break
            time.sleep(0.1)
        else:
            raise Failure("chromium did not start (no DevToolsActivePort)")
        port = int(open(port_file).read().split("\n")[0])
        targets = json.load(urllib.request.urlopen("http://127.0.0.1:%d/json/list" % port, timeout=60))
        page = next(t for t in targets if t["type"] == "page")
        self.ws = websocket.create_connection(page["webSocketDebuggerUrl"], timeout=60, suppress_origin=True)
        self.next_id = 0
        self.events = []
        for domain in ("Page", "Runtime", "Network", "Log"):
            self.call(domain + ".enable")

    def call(self, method, **params):
        self.next_id += 1
        me = self.next_id
        self.ws.send(json.dumps({"id": me, "method": method, "params": params}))
        while True:
            msg = json.loads(self.ws.recv())
            if msg.get("id") == me:
                if "error" in msg:
                    raise Failure("%s: %s" % (method, msg["error"]))
                return msg.get("result", {})
            if "method" in msg:
                self.events.append(msg)

    def wait_event(self, method, timeout=60):
        end = time.time() + timeout
        while time.time() < end:
            for i, e in enumerate(self.events):
                if e["method"] == method:
                    return self.events.pop(i)
            self.ws.settimeout(max(0.1, end - time.time()))
            msg = json.loads(self.ws.recv())
            if "method" in msg:
                self.events.append(msg)
        raise Failure("no %s within %d s" % (method, timeout))

    def eval(self, expr):
        r = self.call("Runtime.evaluate", expression=expr, returnByValue=True)
        if "exceptionDetails" in r:
            raise Failure("evaluating %s: %s" % (expr, r["exceptionDetails"]))
        return r["result"].get("value")

    def load(self, path):
        url = "file://" + os.path.abspath(path)
        self.events = []
        self.call("Page.navigate", url=url)
        self.wait_event("Page.loadEventFired")
        return url

    def click(self, selector):
        """A real mouse click (pressed and released) at the centre of the element."""
        box = self.eval("(() => { const e = document.querySelector(%s); if (!e) return null; e.scrollIntoView({block: 'center'});"
                        " const b = e.getBoundingClientRect(); return [b.left + b.width / 2, b.top + b.height / 2]; })()"
                        % json.dumps(selector))
        check(box is not None, "no element %s on the page" % selector)
        for kind in ("mouseMoved", "mousePressed", "mouseReleased"):
            self.call("Input.dispatchMouseEvent", type=kind, x=box[0], y=box[1], button="left", clickCount=1)

    def problems(self, page_url):
        """What must not happen: a request for anything but the page, a script error."""
        out = []
        for e in self.events:
            m, p = e["method"], e["params"]
            if m == "Network.requestWillBeSent" and p["request"]["url"] != page_url:
                out.append("the page fetched " + p["request"]["url"])
            elif m == "Runtime.exceptionThrown":
                out.append("a script threw: " + json.dumps(p["exceptionDetails"])[:400])
            elif m == "Runtime.consoleAPICalled" and p["type"] in ("error", "assert"):
                out.append("console error: " + json.dumps(p["args"])[:400])
            elif m == "Log.entryAdded" and p["entry"]["level"] == "error":
                out.append("browser error: " + p["entry"]["text"][:400])
        return out

    def close(self):
        try:
            self.ws.close()
        finally:
            self.proc.terminate()
            try:
                self.proc.wait(timeout=30)
            except subprocess.TimeoutExpired:
                self.proc.kill()
            shutil.rmtree(self.profile, ignore_errors=True)


def same_number(shown, value, what):
    """The page prints 7 significant digits: equal to the file's value within 1e-6 relative."""
    try:
        x = float(shown)
    except ValueError:
        raise Failure("%s: shown %r, expected %r" % (what, shown, value))
    check(abs(x - value) <= 1e-6 * abs(value), "%s: shown %s, the results file has %r" % (what, shown, value))


def design_arg(d):
    s = "n=%r,material=%r,R=%r,r=%r" % (d["n"], d["material"], d["R"], d["r"])
    return s + (",H0=%r" % d["H0"] if "H0" in d else "")


def check_design_shown(b, results, i, args, what):
    """The detail panel shows design i of the results file: its id and parameters in the title,
    its objectives' values, every reason the file gives it, its map's feasible nodes."""
    d = results["designs"][i]
    shown = b.eval("document.getElementById('detail').getAttribute('data-id')")
    check(shown == str(i), "%s: clicked design #%d, the page shows #%s (wrong design)" % (what, i, shown))
    title = b.eval("document.getElementById('detail-title').textContent")
    check(title.startswith("Design #%d:" % i), "%s: title %r is not design #%d's (wrong design)" % (what, title, i))
    for k in ("n", "R", "r"):
        check(("%s=%s" % (k, ("%.6g" % d["design"][k]))) in title.replace(" m", ""),
              "%s: title %r lacks %s = %r (wrong design)" % (what, title, k, d["design"][k]))
    cells = b.eval("[...document.querySelectorAll('#detail-objectives tr')].slice(1).map(r => [...r.cells].map(c => c.textContent))")
    check(len(cells) == len(results["objectives"]), "%s: %d objective rows, the study has %d" % (what, len(cells), len(results["objectives"])))
    for row, o in zip(cells, results["objectives"]):
        fig = o["figure"]
        check(row[0].startswith(fig), "%s: objective row %r is not %s" % (what, row, fig))
        same_number(row[1], d["figures"][fig] if fig in d["figures"] else d[fig], "%s: %s of design #%d (wrong design?)" % (what, fig, i))
    reasons = b.eval("[...document.querySelectorAll('#detail-reasons tr')].slice(1).map(r => [...r.cells].map(c => c.textContent))")
    out = sorted(r[1] for r in reasons if r[8] == "puts it out")
    expected = sorted(x["name"] for x in d["reasons"])
    check(out == expected, "%s: reasons shown %s, the results file gives %s (wrong design?)" % (what, out, expected))
    for r in reasons:  # each margin is value − limit or limit − value, as the relation says
        if r[2] != "—" and r[4] != "—" and r[6] != "—":
            v, lim, m = float(r[2]), float(r[4]), float(r[6])
            want = v - lim if r[3] in (">=", ">") else lim - v
            check(abs(m - want) <= 1e-3 * max(abs(v), abs(lim)), "%s: margin of %s shown %s, value %s %s limit %s" % (what, r[1], r[6], r[2], r[3], r[4]))
    # The map: its feasible nodes against `springopt map` of the same design on the same grid.
    grid = b.eval("JSON.parse(document.getElementById('review-data').textContent).grid")
    legend = b.eval("(() => { const e = document.querySelector('#map-legend li[data-code=\"0\"]'); return e ? e.textContent : ''; })()")
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run([args.cli, "map", args.problem, "--design", design_arg(d["design"]), "--ny", str(grid["ny"]),
                        "--ntheta", str(grid["ntheta"]), "--out", tmp + "/m.csv"], check=True, stdout=subprocess.DEVNULL)
        rows = list(csv.DictReader(open(tmp + "/m.csv")))
    feasible = sum(1 for r in rows if r["reason"] == "feasible")
    want = "feasible: %d of %d nodes" % (feasible, len(rows)) if feasible else ""
    check(legend.endswith(want) if want else legend == "", "%s: map legend %r, springopt map of design #%d gives %r" % (what, legend, i, want))
    return title


def paper_page(b, args, results, page):
    url = b.load(page)
    # Before any click the page shows the selected design.
    sel = results["selected"]["id"]
    check_design_shown(b, results, sel, args, "on load")
    # Click a front point that is not the selected design: the one with the largest min_fJ.
    front = [i for i in results["pareto_front"] if i != sel]
    check(front, "the paper's front has only the selected design")
    # (the one with the largest min_fJ among those a mouse can hit: not under another point)
    hit = b.eval("[...document.querySelectorAll('#views svg.pair')[0].querySelectorAll('circle')].filter(c => {"
                 " const r = c.getBoundingClientRect(); return document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2) === c;"
                 " }).map(c => +c.getAttribute('data-id'))")
    front = [i for i in front if i in hit]
    check(front, "no front point other than the selected design can be clicked")
    k = max(front, key=lambda i: results["designs"][i]["min_fJ"])
    b.click('#views svg.pair circle[data-id="%d"]' % k)  # the first pair: the element checked above
    t1 = check_design_shown(b, results, k, args, "click on front point #%d" % k)
    # Compare it (A) with a design that is out, picked from the design table (B).
    b.click("#cmp-a")
    out = next(i for i, d in enumerate(results["designs"]) if d["reasons"] and i not in results["pareto_front"])
    b.click('#design-table tr[data-id="%d"]' % out)
    t2 = check_design_shown(b, results, out, args, "click on table row #%d" % out)
    b.click("#cmp-b")
    cmp = b.eval("[...document.querySelectorAll('#compare-table tr')].map(r => [...r.cells].map(c => c.textContent))")
    check(cmp[1][1].startswith("#%d:" % k) and cmp[1][2].startswith("#%d:" % out), "comparison heads %r, expected #%d and #%d" % (cmp[1], k, out))
    aw = next(r for r in cmp if r[0].startswith("A_w"))
    same_number(aw[3], results["designs"][k]["A_w"] - results["designs"][out]["A_w"], "comparison A − B of A_w")
    # Filter: admissible only leaves exactly the admissible designs in the first plot.
    b.click("#f-admissible")
    n = b.eval("document.querySelectorAll('#views svg.pair')[0].querySelectorAll('circle').length")
    adm = sum(1 for d in results["designs"] if d["admissible"] and d["A_w"] is not None and d["min_fJ"] is not None)
    check(n == adm, "admissible only: %d points drawn, the results file has %d admissible designs" % (n, adm))
    shot = b.call("Page.captureScreenshot", format="png")["data"]
    check(len(base64.b64decode(shot)) > 10000, "the screenshot is empty")
    return url, ["on load: #%d (selected)" % sel, "front point: " + t1, "table row: " + t2,
                 "comparison #%d vs #%d, A_w difference %s" % (k, out, aw[3]), "admissible only: %d points" % n]


def vendor_page(b, args, results, page):
    url = b.load(page)
    check_design_shown(b, results, results["selected"]["id"], args, "vendor page on load")
    has = b.eval("!!document.getElementById('f-price') && !!document.getElementById('f-stock')")
    check(has, "the vendor page has no price and stock filters")
    # A stock filter above every part's stock leaves no point; the price filter below the
    # cheapest part's price, likewise.
    stocks = [d["figures"]["stock"] for d in results["designs"] if d["figures"].get("stock") is not None]
    b.eval("(() => { const e = document.getElementById('f-stock'); e.value = '%r'; e.dispatchEvent(new Event('input')); })()" % (max(stocks) + 1))
    n = b.eval("document.querySelectorAll('#views svg.pair circle').length")
    check(n == 0, "stock >= max + 1 still draws %d points" % n)
    b.eval("(() => { const e = document.getElementById('f-stock'); e.value = ''; e.dispatchEvent(new Event('input')); })()")
    prices = sorted(d["figures"]["price"] for d in results["designs"] if d["figures"].get("price") is not None)
    b.eval("(() => { const e = document.getElementById('f-price'); e.value = '%r'; e.dispatchEvent(new Event('input')); })()" % prices[0])
    n = b.eval("document.querySelectorAll('#design-table tr.pick').length")
    check(n == prices.count(prices[0]), "price <= %r lists %d designs, %d have that price" % (prices[0], n, prices.count(prices[0])))
    return url


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--chromium", required=True)
    ap.add_argument("--cli", required=True)
    ap.add_argument("--problem", required=True)
    ap.add_argument("--results", required=True)
    ap.add_argument("--page", required=True)
    ap.add_argument("--vendor-page")
    ap.add_argument("--vendor-problem")
    ap.add_argument("--vendor-results")
    ap.add_argument("--fault", action="store_true")
    args = ap.parse_args()
    results = json.load(open(args.results))
    page = args.page
    tmp = None
    if args.fault:  # the deliberate fault: the click handler shows the next design
        text = open(page, encoding="utf-8").read()
        good = "function pick(id) { showDesign(id); }"
        check(text.count(good) == 1, "--fault: the click handler %r is not in the page once" % good)
        tmp = tempfile.mkdtemp(prefix="springopt-fault-")
        page = os.path.join(tmp, "review.html")
        open(page, "w", encoding="utf-8").write(text.replace(good, "function pick(id) { showDesign((id + 1) % D.designs.length); }"))
    b = Browser(args.chromium)
    try:
        url, states = paper_page(b, args, results, page)
        bad = b.problems(url)
        check(not bad, "; ".join(bad))
        if args.vendor_page and not args.fault:
            vargs = argparse.Namespace(**vars(args))
            vargs.problem = args.vendor_problem
            vurl = vendor_page(b, vargs, json.load(open(args.vendor_results)), args.vendor_page)
            bad = b.problems(vurl)
            check(not bad, "; ".join(bad))
            states.append("vendor page: filters on price and stock")
    except Failure as f:
        if args.fault and "(wrong design)" in str(f):
            print("the deliberate fault was caught: " + str(f))
            return 0
        print("FAILED: " + str(f), file=sys.stderr)
        return 1
    finally:
        b.close()
        if tmp:
            shutil.rmtree(tmp, ignore_errors=True)
    if args.fault:
        print("FAILED: the page with the wrong click handler passed the checks", file=sys.stderr)
        return 1
    for s in states:
        print("ok: " + s)
    return 0


if __name__ == "__main__":
    sys.exit(main())
