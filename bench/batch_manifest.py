#!/usr/bin/env python3
"""Writes the throughput manifest of docs/cli.md and docs/distributed.md: the first 20 shared
STEP/IGES files (sorted), 10 views each, 600 px.
    bench/batch_manifest.py ../shared/data OUT.json"""
import json
import pathlib
import sys

VIEWS = ["-1,-1,-1", "1,-1,-1", "-1,1,-1", "1,1,-1", "0,-1,-0.4", "-1,0,-0.4", "-1,-1,1", "1,-1,1", "0.3,-1,-0.1",
         "-0.5,-0.2,-1"]

data, out = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
files = sorted(p for p in (data / "cad").glob("*/*") if p.suffix.lower() in (".step", ".stp", ".igs", ".iges"))[:20]
jobs = [{"input": str(f.resolve()), "output": f"{f.stem}-{f.suffix[1:]}-{k}.svg", "args": ["--dir", d]}
        for f in files for k, d in enumerate(VIEWS)]
out.write_text(json.dumps({"args": ["--width", "600", "--height", "600"], "jobs": jobs}, indent=1))
print(f"{out}: {len(jobs)} jobs over {len(files)} files")
