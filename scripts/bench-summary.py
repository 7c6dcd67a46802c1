#!/usr/bin/env python3
"""Prints one table from Google Benchmark JSON files: name, real time, and the rates."""
import json
import sys


def fmt_rate(value):
    for unit, scale in (("G", 1e9), ("M", 1e6), ("k", 1e3)):
        if abs(value) >= scale:
            return f"{value / scale:.2f}{unit}/s"
    return f"{value:.2f}/s"


def main(paths):
    rows = []
    context = None
    for path in paths:
        with open(path) as f:
            data = json.load(f)
        context = context or data.get("context", {})
        for b in data.get("benchmarks", []):
            if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "mean":
                continue
            name = b["name"].replace("/real_time", "")
            if b.get("error_occurred"):
                rows.append((name, "skipped", b.get("error_message", "")))
                continue
            unit = b.get("time_unit", "ns")
            scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[unit]
            ms = b["real_time"] * scale
            extras = []
            for key in ("items_per_second", "bytes_per_second"):
                if key in b:
                    extras.append(f"{key.split('_')[0]} {fmt_rate(b[key])}")
            for key, value in b.items():
                if key in ("items_per_second", "bytes_per_second") or not isinstance(value, (int, float)):
                    continue
                if key in ("real_time", "cpu_time", "iterations", "repetitions", "repetition_index",
                           "threads", "family_index", "per_family_instance_index"):
                    continue
                extras.append(f"{key} {value:.4g}")
            rows.append((name, f"{ms:.3f} ms", ", ".join(extras)))
    if context:
        print(f"host: {context.get('host_name', '?')}, {context.get('num_cpus', '?')} CPUs, "
              f"{context.get('mhz_per_cpu', '?')} MHz")
    width = max([len(r[0]) for r in rows] + [9])
    print(f"{'benchmark':<{width}}  {'time':>12}  rates / counters")
    for name, time, extra in rows:
        print(f"{name:<{width}}  {time:>12}  {extra}")


if __name__ == "__main__":
    main(sys.argv[1:])
