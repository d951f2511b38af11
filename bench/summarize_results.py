#!/usr/bin/env python3
"""Prints one line per benchmark report in a results archive (bench/run_gpu_bench.sh, bench/ab_gpu_bench.sh):
the configuration, the device, the median and p95 GPU frame ms, the lighting pass, the CPU frame and every
other pass's median. Standard library only, so it runs on the GPU machine:
    summarize_results.py OUT_DIR/results.tgz"""
import json
import pathlib
import sys
import tarfile

archive = tarfile.open(sys.argv[1])
for member in sorted(archive.getmembers(), key=lambda m: m.name):
    if not member.name.endswith(".json") or member.name.endswith(".benchmark.json"):
        continue
    path = pathlib.Path(member.name)
    try:
        data = json.loads(archive.extractfile(member).read())
    except Exception as error:  # a report cut short by a crash: say so and go on with the others
        print(f"{path.name}: {error}")
        continue
    passes = {p["name"]: p for p in data["gpuPassesMs"]}
    lighting = passes.get("lighting", {}).get("median", float("nan"))
    print(f"{path.stem:<40} {data['device'][:22]:<22} frame med {data['gpuFrameMs']['median']:8.3f} "
          f"p95 {data['gpuFrameMs']['p95']:8.3f}  lighting {lighting:8.3f}  cpu {data['cpuFrameMs']['median']:7.3f}  "
          + " ".join(f"{n}={p['median']:.3f}" for n, p in passes.items() if n != "lighting"))
