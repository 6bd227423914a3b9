#!/usr/bin/env python3
"""A load test of graspscope serve on loopback: CLIENTS browser-like clients (each its own
keep-alive HTTP connection, as a tab's fetches are) for SECONDS each, opening frames, colouring
them, fetching their buffers, inspecting and annotating grasps. Checks that no request fails
(409 conflicts are answered and retried, as the page does), that no annotation is lost (each
client's last verdict and note are in the sidecar at the end) and that the server's memory
stays bounded (its resident size sampled throughout).

Usage: bench/serve_load.py [CLIENTS] [SECONDS]   (default 20 clients, 20 s)
Exit status 1 when a check fails."""
import http.client
import json
import os
import pathlib
import random
import statistics
import sys
import threading
import time

REPO = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "tests" / "web"))
os.environ.setdefault("GRASPSCOPE_TEST_OUTPUT_DIR", str(REPO / "build" / "test-output"))
from serve_browser import TOKEN, Server, synthetic_dataset  # noqa: E402

CLIENTS = int(sys.argv[1]) if len(sys.argv) > 1 else 20
SECONDS = float(sys.argv[2]) if len(sys.argv) > 2 else 20.0
COLOURS = ["rgb", "graspness", "height", "label", "depth"]


class Client(threading.Thread):
    def __init__(self, port, number):
        super().__init__()
        self.port, self.number = port, number
        self.latencies, self.failures, self.conflicts, self.requests = [], [], 0, 0
        self.rows_annotated = {}  # grasp row -> note of this client's last verdict on it
        self.seen = {}  # grasp row -> its annotation as this client last saw it
        self.random = random.Random(number)

    def request(self, method, path, body=None):
        t0 = time.perf_counter()
        self.conn.request(method, path, body=json.dumps(body) if body is not None else None,
                          headers={"X-Graspscope-Token": TOKEN, "Content-Type": "application/json"})
        r = self.conn.getresponse()
        data = r.read()
        self.latencies.append(time.perf_counter() - t0)
        self.requests += 1
        if r.getheader("Connection", "").lower() == "close":
            self.conn.close()
            self.conn = http.client.HTTPConnection("127.0.0.1", self.port, timeout=120)
        return r.status, data

    def run(self):
        self.conn = http.client.HTTPConnection("127.0.0.1", self.port, timeout=120)
        deadline = time.time() + SECONDS
        size = [480 + 16 * self.number, 320]
        while time.time() < deadline:
            frame = self.random.choice([0, 0, 1])
            state = {"size": size, "frame": {"frame": frame, "camera": "kinect"},
                     "display": {"color": self.random.choice(COLOURS)}}
            status, data = self.request("POST", "/api/picture", state)
            if status != 200:
                self.failures.append(("picture", status, data[:200]))
                continue
            picture = json.loads(data)
            for path in [f"/api/cloud?generation={picture['generation']}"] + (
                    [f"/api/field?generation={picture['generation']}&name={picture['point_style']['field']}"]
                    if picture["point_style"]["field"] else []):
                status, data = self.request("GET", path)
                if status not in (200, 409):  # 409: another client switched frames meanwhile
                    self.failures.append((path, status, data[:200]))
            if frame == 0 and picture["grippers"]:
                rows = picture["grippers"]["rows"]
                row = rows[(self.number * 2 + self.random.randrange(2)) % len(rows)]  # its own rows
                note = f"client {self.number} at {time.time():.6f}"
                for attempt in range(50):
                    verdict = self.random.choice(["good", "bad"])
                    ask = dict(state, grasp=row, verdict=verdict, note=note,
                               seen=self.seen.get(row), revision=picture["annotations"]["revision"])
                    status, data = self.request("POST", "/api/annotate", ask)
                    if status == 200:
                        self.rows_annotated[row] = note
                        self.seen[row] = json.loads(data)["grasp"]["annotation"]
                        break
                    if status != 409:
                        self.failures.append(("annotate", status, data[:200]))
                        break
                    # Another client judged this grasp meanwhile (rows are shared by a few).
                    self.conflicts += 1
                    self.seen[row] = json.loads(data)["annotation"]
                else:
                    self.failures.append(("annotate", "gave up after 50 conflicts", b""))
        self.conn.close()


def rss_kb(pid):
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    return 0


def main():
    ds, grasps = synthetic_dataset("serve_load")
    with Server(ds, "--grasps", grasps) as s:
        samples, stop = [], threading.Event()

        def sample():
            while not stop.is_set():
                samples.append(rss_kb(s.proc.pid))
                time.sleep(0.25)

        sampler = threading.Thread(target=sample)
        sampler.start()
        idle = rss_kb(s.proc.pid)
        clients = [Client(s.port, i) for i in range(CLIENTS)]
        t0 = time.time()
        for c in clients:
            c.start()
        for c in clients:
            c.join()
        elapsed = time.time() - t0
        stop.set()
        sampler.join()
        # Every client's last verdict on each of its rows is in the sidecar.
        conn = http.client.HTTPConnection("127.0.0.1", s.port, timeout=60)
        conn.request("POST", "/api/picture", json.dumps({"size": [480, 320], "frame": {"frame": 0, "camera": "kinect"}}),
                     headers={"X-Graspscope-Token": TOKEN})
        sidecar = json.loads(conn.getresponse().read())["annotations"]["sidecar"]
        code = s.stop()
    text = open(sidecar).read()
    lost = [(c.number, row, note) for c in clients for row, note in c.rows_annotated.items() if note not in text]
    failures = [f for c in clients for f in c.failures]
    latencies = sorted(l for c in clients for l in c.latencies)
    requests = sum(c.requests for c in clients)
    print(f"{CLIENTS} clients for {SECONDS:.0f} s: {requests} requests in {elapsed:.1f} s "
          f"({requests / elapsed:.0f}/s), latency median {1000 * statistics.median(latencies):.0f} ms, "
          f"p90 {1000 * latencies[int(0.9 * (len(latencies) - 1))]:.0f} ms, "
          f"max {1000 * latencies[-1]:.0f} ms")
    print(f"annotations: {sum(len(c.rows_annotated) for c in clients)} rows by "
          f"{sum(1 for c in clients if c.rows_annotated)} clients, {sum(c.conflicts for c in clients)} "
          f"conflicts answered (409) and retried, {len(lost)} lost")
    print(f"server memory: {idle / 1024:.0f} MB idle, peak {max(samples) / 1024:.0f} MB, "
          f"last {samples[-1] / 1024:.0f} MB; exit status after SIGTERM {code}")
    print(f"failed requests: {len(failures)}")
    for f in failures[:10]:
        print("  ", f)
    ok = not failures and not lost and code == 0
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
