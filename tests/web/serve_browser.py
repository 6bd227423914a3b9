"""graspscope serve in a real browser: Debian's Chromium (headless, SwiftShader's WebGL2) driven
by its WebDriver. Shared by the browser tests (test_serve_browser.py) and the benchmark
(bench/serve_browser_bench.py)."""
import json
import os
import pathlib
import re
import subprocess
import tempfile
import time

import numpy as np

REPO = pathlib.Path(__file__).resolve().parents[2]
CLI = os.environ.get("GRASPSCOPE_CLI", str(REPO / "build" / "bin" / "graspscope"))
OUT = pathlib.Path(os.environ.get("GRASPSCOPE_TEST_OUTPUT_DIR", REPO / "build" / "test-output"))
SHARED = pathlib.Path(os.environ.get("GRASPSCOPE_SHARED_DIR", REPO.parent / "shared"))
TOKEN = "0123456789abcdef0123456789abcdef"


def run(*args):
    r = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"graspscope {' '.join(map(str, args))}: {r.stdout}{r.stderr}")
    return r


def synthetic_dataset(name):
    """A private small dataset (1 scene, 2 Kinect frames, 5 objects) with its GT grasps."""
    base = OUT / name
    ds, grasps = base / "ds", base / "grasps.npy"
    if not (ds / "splits.json").exists():
        subprocess.run(["rm", "-rf", str(base)], check=True)
        base.mkdir(parents=True)
        run("-q", "synth", "--out", ds, "--frames", 2, "--camera", "kinect", "--objects", "5:5",
            "--models", 9, "--label-spacing", 0.02, "--seed", 5)
    if not grasps.exists():
        run("-q", "labels-to-grasps", ds, "-o", grasps)
    return ds, grasps


class Server:
    """`graspscope serve` in a child process on a free port."""

    def __init__(self, *args):
        self.proc = subprocess.Popen([CLI, "serve", *map(str, args), "--port", "0", "--token", TOKEN],
                                     stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        self.lines = []
        deadline = time.time() + 120
        while time.time() < deadline:
            line = self.proc.stdout.readline()
            if not line:
                break
            self.lines.append(line)
            m = re.search(r"(http://\S+)", line)
            if m:
                self.url = m.group(1)
                self.port = int(re.search(r":(\d+)/", self.url).group(1))
                return
        self.proc.kill()
        raise RuntimeError("serve did not print its URL:\n" + "".join(self.lines))

    def stop(self):
        self.proc.terminate()
        try:
            out, _ = self.proc.communicate(timeout=30)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            out, _ = self.proc.communicate()
        self.lines.append(out or "")
        return self.proc.returncode

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.stop()


def browser(width=1600, height=900, uncapped=False):
    """Headless Chromium with SwiftShader's WebGL2. `uncapped` lifts the 60 Hz frame pacing, so a
    benchmark measures how many frames the page can draw rather than the display's rate."""
    from selenium import webdriver
    o = webdriver.ChromeOptions()
    flags = ["--headless=new", "--no-sandbox", "--use-angle=swiftshader",
             "--enable-unsafe-swiftshader", "--disable-dev-shm-usage",
             f"--window-size={width},{height}", "--force-device-scale-factor=1"]
    if uncapped:
        flags += ["--disable-gpu-vsync", "--disable-frame-rate-limit"]
    for a in flags:
        o.add_argument(a)
    o.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    return webdriver.Chrome(options=o)


def wait(driver, script, timeout=60, what=None):
    deadline = time.time() + timeout
    while time.time() < deadline:
        value = driver.execute_script(script)
        if value:
            return value
        time.sleep(0.05)
    status = driver.execute_script("return document.getElementById('status').textContent")
    raise AssertionError(f"timed out waiting for {what or script} (page status: {status!r})")


def open_page(driver, server):
    driver.get(server.url)
    wait(driver, "return window.graspscope && window.graspscope.ready", what="the first picture")


def wait_rest(driver):
    """Until the exact picture (not the moving subset) is on the canvas."""
    time.sleep(0.3)
    wait(driver, "const t = window.graspscope; return t.drawnExact && !t.dirty && t.busy === 0",
         what="the exact picture")


def page_view(driver):
    """The page's Save view: the view JSON text of what it shows."""
    return driver.execute_async_script("""
        const done = arguments[arguments.length - 1], t = window.graspscope;
        fetch('/api/view', {method: 'POST', body: JSON.stringify({display: t.display, frame: t.frame, view: t.view})})
          .then(r => r.text()).then(done);""")


def read_png(path):
    """RGB array of a PNG (ImageMagick converts; numpy reads the binary PPM)."""
    ppm = subprocess.run(["convert", str(path), "-alpha", "off", "ppm:-"], capture_output=True,
                         check=True).stdout
    header, rest = ppm.split(b"\n", 1)
    dims, rest = rest.split(b"\n", 1)
    _, rest = rest.split(b"\n", 1)
    w, h = map(int, dims.split())
    return np.frombuffer(rest, np.uint8).reshape(h, w, 3).astype(np.int16)


def stage_screenshot(driver, path):
    """The picture as the user sees it: the canvas with the legend images laid over it."""
    driver.find_element("id", "stage").screenshot(str(path))
    return read_png(path)


def render_of(view_text, inputs, path):
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        f.write(view_text)
    run("-q", "render", *inputs, "--view", f.name, "-o", path)
    os.unlink(f.name)
    return read_png(path)


def within_golden(a, b, per_channel=2):
    """Fraction of pixels whose channels all differ by at most the golden tolerance (2/255)."""
    assert a.shape == b.shape, (a.shape, b.shape)
    return float((np.abs(a - b).max(axis=2) <= per_channel).mean())
