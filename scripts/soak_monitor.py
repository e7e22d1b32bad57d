#!/usr/bin/env python3
"""The soak's monitor (scripts/soak.sh starts it beside launch/soak.launch): counts the
raw stereo frames the bag player publishes and each node's outputs for them, measures
each node's latency, samples each node's memory, CPU time and page faults from /proc,
asks the calibrator for a solve every --calibrate-period-s, and writes the table.

Definitions (docs/benchmarks.md, "Soak"):
- A frame is a stamp of the raw images. A node's latency for a frame is the time from
  the bag player publishing the frame to the monitor holding every output of the node
  for it. The publish time is estimated from the player's schedule: within one pass
  through the bag it publishes each frame at the bag's offset from the pass's start,
  so receipt time minus stamp is the same for every raw image of a pass but for the
  monitor's own delay in receiving it; the smallest over the pass's raw images is
  taken (a pass lasts the bag's length, 3 s for three scenes, so passes are told
  apart by offsets more than 1 s apart).
- A frame is dropped by a node when an output is missing by the time the same stamp
  comes round again (the next loop of the bag) or 1 s before the end.
- The calibrator has no per-frame output: its frames in are the frames both detectors
  answered, its outputs are solves, its latency the time from the ~calibrate call to
  the new left/camera_info.
- Counting starts after --warmup-s; resources are sampled then, every --sample-period-s
  and at the end. RSS slope: least squares over those samples. Page faults per frame:
  minor faults between the first and the last sample over the node's frames out (the
  calibrator: its frames in).
Usage: /usr/bin/python3 scripts/soak_monitor.py --duration-s S --warmup-s S --out DIR
Exit: 0 measured, 3 a node died or was replaced during the run, 2 a node never came up."""
import argparse
import collections
import csv
import math
import os
import struct
import sys
import threading
import time
import xmlrpc.client

import rosgraph
import rosnode
import rospy
from std_srvs.srv import Trigger

LEFT_RAW = "/kitti/camera_gray_left/image_raw"
RIGHT_RAW = "/kitti/camera_gray_right/image_raw"
# The per-frame nodes of launch/soak.launch: the raw images each reads and its outputs.
STREAM_NODES = {
    "left_board_detector": ([LEFT_RAW], ["/left/boards"]),
    "right_board_detector": ([RIGHT_RAW], ["/right/boards"]),
    "stereo_rectifier": ([LEFT_RAW, RIGHT_RAW], ["/left/rect/image", "/right/rect/image"]),
}
CALIBRATOR = "stereo_calibrator"
OTHER_PROCESSES = ["bag_player"]  # sampled for the load, no frames (and the monitor itself)
END_GRACE_S = 1.0
CLOCK_TICKS = os.sysconf("SC_CLK_TCK")
SAME_PASS_S = 1.0  # receipt-minus-stamp offsets closer than this: the same pass through the bag
OFFSETS_KEPT = 128  # raw images whose offsets are kept: more than two passes of both cameras


def stamp_of(buff):
    """The header stamp of a serialized message that starts with a std_msgs/Header."""
    _, secs, nsecs = struct.unpack_from("<III", buff, 0)
    return secs, nsecs


def percentile(values, p):
    if not values:
        return float("nan")
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(round(p / 100.0 * (len(ordered) - 1))))]


def slope_per_min(samples):
    """Least-squares slope of (t [s], value) pairs, per minute."""
    if len(samples) < 2:
        return float("nan")
    n = len(samples)
    mt = sum(t for t, _ in samples) / n
    mv = sum(v for _, v in samples) / n
    var = sum((t - mt) ** 2 for t, _ in samples)
    return 60.0 * sum((t - mt) * (v - mv) for t, v in samples) / var if var > 0 else float("nan")


def proc_sample(pid):
    """(VmRSS [kB], utime + stime [ticks], minor faults) of a process, None if gone."""
    try:
        with open(f"/proc/{pid}/status") as f:
            rss_kb = next(int(line.split()[1]) for line in f if line.startswith("VmRSS:"))
        with open(f"/proc/{pid}/stat") as f:
            fields = f.read().rsplit(")", 1)[1].split()
        # After the command: state is field 3 of stat(5); minflt 10, utime 14, stime 15.
        return rss_kb, int(fields[11]) + int(fields[12]), int(fields[7])
    except (OSError, StopIteration):
        return None


def node_pid(name):
    try:
        uri = rosnode.get_api_uri(rosgraph.Master("/soak_monitor"), "/" + name, skip_cache=True)
        if not uri:
            return None
        code, _, pid = xmlrpc.client.ServerProxy(uri).getPid("/soak_monitor")
        return pid if code == 1 else None
    except (OSError, rosnode.ROSNodeIOException, xmlrpc.client.Error):
        return None


class Frame:
    def __init__(self, stamp_s, counted):
        self.stamp_s = stamp_s
        self.counted = counted  # came in after the warm-up
        self.inputs = {}  # raw topic -> receipt time
        self.outputs = {}  # output topic -> receipt time


class Monitor:
    def __init__(self, warmup_end, end):
        self.lock = threading.Lock()
        self.warmup_end, self.end = warmup_end, end
        self.frames = {}  # stamp -> Frame
        self.offsets = collections.deque(maxlen=OFFSETS_KEPT)  # raw image receipt time minus stamp [s]
        self.frames_in = 0
        self.out = {name: 0 for name in STREAM_NODES}
        self.latency_ms = {name: [] for name in STREAM_NODES}
        self.both_detectors = 0  # frames both detectors answered: the calibrator's input
        self.solve_calls, self.solve_latency_ms, self.solve_skipped = 0, [], 0
        self.pending_call = None

    def on_message(self, topic, msg):
        """Records a raw image or an output. A topic that the frame of its stamp holds
        already starts the next loop's frame of that stamp (an output can reach the
        monitor before the raw image it was made from: both orders are counted)."""
        now = time.monotonic()
        stamp = stamp_of(msg._buff)
        with self.lock:
            frame = self.frames.get(stamp)
            if frame is not None and (topic in frame.inputs or topic in frame.outputs):
                self.finish(frame)
                frame = None
            if frame is None:
                frame = self.frames[stamp] = Frame(stamp[0] + 1e-9 * stamp[1],
                                                   self.warmup_end <= now < self.end - END_GRACE_S)
            if topic in (LEFT_RAW, RIGHT_RAW):
                frame.inputs[topic] = now
                self.offsets.append(now - frame.stamp_s)
            else:
                frame.outputs[topic] = now

    def finish(self, frame):
        """Counts a frame whose stamp came round again or whose time is up."""
        if not frame.counted or len(frame.inputs) < 2:
            return
        self.frames_in += 1
        own = min(frame.inputs.values()) - frame.stamp_s
        published = frame.stamp_s + min(o for o in list(self.offsets) + [own] if abs(o - own) < SAME_PASS_S)
        for name, (inputs, outputs) in STREAM_NODES.items():
            if all(t in frame.outputs for t in outputs) and all(t in frame.inputs for t in inputs):
                self.out[name] += 1
                self.latency_ms[name].append(1e3 * (max(frame.outputs[t] for t in outputs) - published))
        if all(t in frame.outputs for t in ("/left/boards", "/right/boards")):
            self.both_detectors += 1

    def finish_all(self):
        with self.lock:
            for frame in self.frames.values():
                self.finish(frame)
            self.frames.clear()

    def on_camera_info(self, _msg):
        now = time.monotonic()
        with self.lock:
            if self.pending_call is not None:
                self.solve_latency_ms.append(1e3 * (now - self.pending_call))
                self.pending_call = None

    def request_solve(self, calibrate):
        with self.lock:
            if self.pending_call is not None:
                self.solve_skipped += 1  # the previous solve has not answered yet
                return
            self.pending_call = time.monotonic()
            self.solve_calls += 1
        try:
            calibrate()
        except (rospy.ServiceException, rospy.ROSException) as error:
            rospy.logwarn("soak_monitor: ~calibrate failed: %s", error)


def load_average():
    with open("/proc/loadavg") as f:
        return " ".join(f.read().split()[:3])


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--duration-s", type=float, required=True, help="whole run after the nodes are up [s]")
    parser.add_argument("--warmup-s", type=float, required=True, help="not counted at the start [s]")
    parser.add_argument("--sample-period-s", type=float, default=5.0)
    parser.add_argument("--calibrate-period-s", type=float, default=30.0)
    parser.add_argument("--out", required=True, help="folder for soak.csv, soak.md, samples.csv")
    args = parser.parse_args(rospy.myargv()[1:])
    rospy.init_node("soak_monitor", disable_signals=True)

    names = list(STREAM_NODES) + [CALIBRATOR] + OTHER_PROCESSES
    pids, deadline = {}, time.monotonic() + 60.0
    while len(pids) < len(names) and time.monotonic() < deadline:
        pids.update({n: p for n in names if n not in pids for p in [node_pid(n)] if p})
        time.sleep(0.5)
    if len(pids) < len(names):
        print(f"soak_monitor: never came up: {sorted(set(names) - set(pids))}", file=sys.stderr)
        return 2
    names.append("soak_monitor")
    pids["soak_monitor"] = os.getpid()

    start = time.monotonic()
    monitor = Monitor(start + args.warmup_s, start + args.duration_s)
    topics = [LEFT_RAW, RIGHT_RAW] + [t for _, outputs in STREAM_NODES.values() for t in outputs]
    subscribers = [rospy.Subscriber(t, rospy.AnyMsg, lambda m, t=t: monitor.on_message(t, m), queue_size=10,
                                    buff_size=1 << 21, tcp_nodelay=True) for t in topics]
    subscribers.append(rospy.Subscriber("/left/camera_info", rospy.AnyMsg, monitor.on_camera_info))
    rospy.wait_for_service(f"/{CALIBRATOR}/calibrate", timeout=30.0)
    calibrate = rospy.ServiceProxy(f"/{CALIBRATOR}/calibrate", Trigger)

    time.sleep(args.warmup_s)
    load_start = load_average()
    samples = {n: [] for n in names}  # name -> [(t, rss_kb, ticks, minflt)]
    alive = {n: True for n in names}
    next_solve = time.monotonic()
    while True:
        now = time.monotonic()
        for n in names:
            sample = proc_sample(pids[n])
            if sample is None or (n != "soak_monitor" and node_pid(n) != pids[n]):
                alive[n] = False
            elif alive[n]:
                samples[n].append((now - start,) + sample)
        if now >= monitor.end:
            break
        if now >= next_solve:
            monitor.request_solve(calibrate)
            next_solve += args.calibrate_period_s
        time.sleep(max(0.0, min(args.sample_period_s, monitor.end - time.monotonic())))
    load_end = load_average()
    monitor.finish_all()
    time.sleep(0.5)
    if monitor.pending_call is not None:
        monitor.solve_skipped += 1  # asked for, but not answered before the end

    rows = []
    for n in names:
        s = samples[n]
        first, last = (s[0], s[-1]) if s else ((0,) * 4, (0,) * 4)
        wall = last[0] - first[0]
        if n in STREAM_NODES:
            frames_in, frames_out = monitor.frames_in, monitor.out[n]
            latency = monitor.latency_ms[n]
        elif n == CALIBRATOR:
            frames_in, frames_out = monitor.both_detectors, len(monitor.solve_latency_ms)
            latency = monitor.solve_latency_ms
        else:
            frames_in, frames_out, latency = None, None, []
        per_frame = frames_out if n in STREAM_NODES else frames_in
        rows.append({
            "node": n,
            "alive": "yes" if alive[n] else "no",
            "rss_start_mb": first[1] / 1024.0,
            "rss_end_mb": last[1] / 1024.0,
            "rss_slope_mb_per_min": slope_per_min([(t, kb / 1024.0) for t, kb, _, _ in s]),
            "cpu_percent_of_one_core": 100.0 * (last[2] - first[2]) / CLOCK_TICKS / wall if wall > 0 else float("nan"),
            "minor_faults": last[3] - first[3],
            "faults_per_frame": (last[3] - first[3]) / per_frame if per_frame else float("nan"),
            "frames_in": frames_in,
            "frames_out": frames_out,
            "dropped": frames_in - frames_out if n in STREAM_NODES else None,
            "latency_p50_ms": percentile(latency, 50),
            "latency_p99_ms": percentile(latency, 99),
        })
    write_results(args, rows, samples, monitor, load_start, load_end)
    for sub in subscribers:
        sub.unregister()
    return 0 if all(alive.values()) else 3


def cell(value, digits):
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "-"
    return f"{value:.{digits}f}" if isinstance(value, float) else str(value)


def write_results(args, rows, samples, monitor, load_start, load_end):
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "samples.csv"), "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["node", "t_s", "rss_kb", "cpu_ticks", "minor_faults"])
        writer.writerows([n] + list(s) for n, node_samples in samples.items() for s in node_samples)
    with open(os.path.join(args.out, "soak.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    measured_s = args.duration_s - args.warmup_s
    rate_hz = monitor.frames_in / (measured_s - END_GRACE_S)
    lines = [
        f"Soak: {args.duration_s:.0f} s, counted after {args.warmup_s:.0f} s of warm-up; "
        f"{monitor.frames_in} stereo frames in ({rate_hz:.2f} Hz); calibrator: {monitor.solve_calls} ~calibrate "
        f"calls every {args.calibrate_period_s:.0f} s, {monitor.solve_skipped} not answered before the next; "
        f"load average (1, 5, 15 min) {load_start} at the "
        f"start, {load_end} at the end; {os.cpu_count()} cores",
        "",
        "| node | alive | RSS start [MB] | RSS end [MB] | RSS slope [MB/min] | CPU [% of one core] "
        "| page faults / frame | frames in | frames out | dropped | latency p50 [ms] | latency p99 [ms] |",
        "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
    ]
    for r in rows:
        lines.append(
            f"| {r['node']} | {r['alive']} | {cell(r['rss_start_mb'], 1)} | {cell(r['rss_end_mb'], 1)} "
            f"| {cell(r['rss_slope_mb_per_min'], 3)} | {cell(r['cpu_percent_of_one_core'], 1)} "
            f"| {cell(r['faults_per_frame'], 2)} | {cell(r['frames_in'], 0)} | {cell(r['frames_out'], 0)} "
            f"| {cell(r['dropped'], 0)} | {cell(r['latency_p50_ms'], 1)} | {cell(r['latency_p99_ms'], 1)} |")
    text = "\n".join(lines) + "\n"
    with open(os.path.join(args.out, "soak.md"), "w") as f:
        f.write(text)
    print(text, end="")


if __name__ == "__main__":
    sys.exit(main())
