"""The viewer's server and a headless Chromium on it, for the viewer's test
and benchmark (tests/integration/test_viewer.py, tools/bench/bench_viewer.py).
Needs Debian's chromium and chromium-driver, and selenium (build/venv)."""
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def start_viewer(args):
    """viewer.py with args on a free port: (process, its URL)."""
    p = subprocess.Popen([sys.executable, os.path.join(HERE, "viewer.py"), "--port", "0"] + args,
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    line = p.stdout.readline()
    m = re.search(r"http://127\.0\.0\.1:(\d+)/", line)
    if not m:
        p.kill()
        raise SystemExit("viewer did not start: %s%s" % (line, p.stdout.read()))
    return p, "http://127.0.0.1:%s/" % m.group(1)


def page_token(url):
    """The run's token, as the viewer's page carries it (what its own page sends controls with)."""
    import urllib.request
    with urllib.request.urlopen(url) as r:
        m = re.search(rb'<meta name="ftb-token" content="([0-9a-f]+)">', r.read())
    return m.group(1).decode() if m else ""


def post_control(url, body, token=None, headers=None, raw=None):
    """POST a control to the viewer at url as its page does (JSON, the page's token), or with
    other headers / a raw body; (HTTP status, the JSON answer)."""
    import json
    import urllib.error
    import urllib.request
    h = {"Content-Type": "application/json", "X-FTB-Token": page_token(url) if token is None else token}
    h.update(headers or {})
    data = raw if raw is not None else json.dumps(body).encode()
    req = urllib.request.Request(url + "control", data=data, method="POST", headers=h)
    try:
        with urllib.request.urlopen(req) as r:
            return r.status, json.load(r)
    except urllib.error.HTTPError as e:
        return e.code, json.load(e)


def browser(width=1280, height=900):
    """A headless Chromium driven by selenium."""
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    o = webdriver.ChromeOptions()
    o.binary_location = "/usr/bin/chromium"
    for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--window-size=%d,%d" % (width, height)):
        o.add_argument(a)
    return webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=o)


if __name__ == "__main__":
    print("usage: a module, not a program: from browser import browser, start_viewer, post_control\n" + __doc__)
