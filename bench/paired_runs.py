#!/usr/bin/env python3
"""Whole-process timings of two commands run in turn, A B A B ..., with Python's standard library.

    bench/paired_runs.py -n 21 --vs "B command" -- A command

Each run's wall time is a monotonic clock read just before the process starts and just
after it is reaped, start-up and exit included; user and system seconds are the
operating system's accounting of the finished child. The ratio A/B is taken pair by
pair, so that a machine whose speed drifts during the call still gives a meaningful
ratio. Quote medians: one slow or one lucky run must not move them. In each pair A runs
first; each time includes Python's launch of the process (about a millisecond on a VM,
the same for both), which draws a ratio far from 1 a little toward it.
"""
import argparse
import os
import shlex
import statistics
import subprocess
import sys
import time


def run_once(command):
    start = time.perf_counter()
    child = subprocess.Popen(command, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(child.pid, 0)
    wall = time.perf_counter() - start
    child.returncode = os.waitstatus_to_exitcode(status)
    if child.returncode != 0:
        sys.exit(f"paired_runs: {shlex.join(command)} exited {child.returncode}")
    return wall, usage.ru_utime + usage.ru_stime


def spread(values):
    return f"{min(values):10.4f} {statistics.median(values):10.4f} {max(values):10.4f}"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-n", type=int, default=11, help="runs of each command (default 11)")
    parser.add_argument("--warmup", type=int, default=1, help="uncounted runs of each first (default 1)")
    parser.add_argument("--vs", required=True, help="command B, one string split as a shell splits words")
    parser.add_argument("command", nargs=argparse.REMAINDER, help="-- command A and its arguments")
    args = parser.parse_args()
    a = args.command[1:] if args.command[:1] == ["--"] else args.command
    b = shlex.split(args.vs)
    if not a or not b or args.n < 1:
        parser.error("give -n >= 1, --vs 'B', and -- A")
    for _ in range(args.warmup):
        run_once(a)
        run_once(b)
    runs = {"A": [], "B": []}
    for _ in range(args.n):
        runs["A"].append(run_once(a))
        runs["B"].append(run_once(b))
    print(f"{'':14s} {'min':>10s} {'median':>10s} {'max':>10s}")
    for name in ("A", "B"):
        print(f"{name} wall s      {spread([w for w, _ in runs[name]])}")
        print(f"{name} cpu s       {spread([c for _, c in runs[name]])}")
    print(f"A/B wall       {spread([wa / wb for (wa, _), (wb, _) in zip(runs['A'], runs['B'])])}")
    print(f"A/B cpu        {spread([ca / cb for (_, ca), (_, cb) in zip(runs['A'], runs['B'])])}")


if __name__ == "__main__":
    main()
