# The Dask runner on loopback: a LocalCluster of worker processes gives
# batch's bytes, survives a worker killed mid-run, and reports a job that
# fails without stopping the rest.
import json
import os
import signal
import subprocess
import sys
import threading
import time
import xml.etree.ElementTree as ET

import pytest

import silimp
from conftest import SOURCE

distributed = pytest.importorskip("distributed")

INPUTS = ["scenes/dinner/dinner.step", "scenes/wineglass/wineglass.json", "scenes/teapot/teapot.json",
          "scenes/mask/mask.json"]
VIEWS = ["-1,-1,-1", "0,-1,-0.3", "1,0.5,-1", "-1,0.2,-0.5", "0.3,-1,-1", "1,1,-1", "-0.2,-1,0.4", "0.1,0.2,-1",
         "1,-0.3,-0.2", "-1,-1,0.5"]


def manifest(folder, size=200, views=VIEWS, extra=()):
    jobs = [{"input": str(SOURCE / i), "output": f"{os.path.basename(i).split('.')[0]}-{k}.svg", "args": ["--dir", d]}
            for i in INPUTS for k, d in enumerate(views)]
    jobs.extend(extra)
    path = folder / "manifest.json"
    path.write_text(json.dumps({"defaults": {"output": {"width": size, "height": size * 3 // 4}}, "jobs": jobs}))
    return path, jobs


def runner(*args):
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    return subprocess.run([sys.executable, "-m", "silimp.dask", *map(str, args)], capture_output=True, text=True,
                          env=env, timeout=600)


def outputs(folder):
    return sorted(p for p in os.listdir(folder) if p.endswith(".svg") or ".tmp-" in p)


def test_a_local_cluster_writes_what_batch_writes(tmp_path):
    path, jobs = manifest(tmp_path)
    assert len(jobs) == 40
    batch = subprocess.run([silimp.program(), "batch", str(path), "--out-dir", str(tmp_path / "batch"), "--quiet"])
    assert batch.returncode == 0
    done = runner(path, "--out-dir", tmp_path / "dask", "--workers", 2)
    assert done.returncode == 0, done.stderr
    assert "40 written, 0 failed" in done.stderr
    names = outputs(tmp_path / "batch")
    assert len(names) == 40 and outputs(tmp_path / "dask") == names
    for n in names:
        assert (tmp_path / "dask" / n).read_bytes() == (tmp_path / "batch" / n).read_bytes(), n
    # The journal is batch's: a rerun by either finds everything done.
    times = {n: os.stat(tmp_path / "dask" / n).st_mtime_ns for n in names}
    again = runner(path, "--out-dir", tmp_path / "dask", "--workers", 2)
    assert again.returncode == 0 and "0 written, 0 failed, 40 already complete" in again.stderr, again.stderr
    rerun = subprocess.run([silimp.program(), "batch", str(path), "--out-dir", str(tmp_path / "dask")],
                           capture_output=True, text=True)
    assert "0 written, 0 failed, 40 already complete" in rerun.stderr
    assert {n: os.stat(tmp_path / "dask" / n).st_mtime_ns for n in names} == times


def test_a_worker_killed_mid_run_leaves_every_output_once(tmp_path):
    from silimp import dask as runner_module

    path, jobs = manifest(tmp_path, size=700)
    out = tmp_path / "out"
    journal = out / "silimp-batch.journal"
    result = {}
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as client:
        pids = client.run(os.getpid)
        work = threading.Thread(target=lambda: result.update(r=runner_module.run(str(path), str(out), client)))
        work.start()
        deadline = time.monotonic() + 300
        while not (journal.exists() and journal.read_text().count("\n") >= 3) and time.monotonic() < deadline:
            time.sleep(0.01)
        assert journal.exists(), "no job finished"
        busy = [address for address, keys in client.processing().items() if keys]
        assert busy, "no worker was running a task"
        os.kill(pids[busy[0]], signal.SIGKILL)
        work.join(600)
        assert not work.is_alive()
        assert pids[busy[0]] not in client.run(os.getpid).values()  # the nanny started another
    written, failed, already, errors = result["r"]
    assert failed == 0 and not errors, errors
    assert written + already == 40
    names = outputs(out)
    assert len(names) == 40 and not [n for n in names if ".tmp-" in n], names
    for n in names:
        ET.parse(out / n)  # whole files only
    done = [json.loads(l)["output"] for l in journal.read_text().splitlines() if '"done"' in l]
    assert sorted(done) == sorted(set(done)) and len(done) == 40, "a job was written twice"


def test_a_failing_job_is_reported_and_the_rest_are_written(tmp_path):
    broken = tmp_path / "broken.step"
    broken.write_text("ISO-10303-21;\nnot a STEP file at all\n")
    path, jobs = manifest(tmp_path, views=VIEWS[:2], extra=[{"input": str(broken), "output": "broken.svg"}])
    done = runner(path, "--out-dir", tmp_path / "out", "--workers", 2)
    assert done.returncode == 1, done.stderr
    assert "broken.step" in done.stderr and f"{len(jobs) - 1} written, 1 failed" in done.stderr
    assert len(outputs(tmp_path / "out")) == len(jobs) - 1


def test_a_bad_manifest_is_status_two_before_any_work(tmp_path):
    path = tmp_path / "bad.json"
    path.write_text(json.dumps({"jobs": [{"input": "a.step"}]}))
    done = runner(path, "--out-dir", tmp_path / "out", "--workers", 1)
    assert done.returncode == 2 and "bad.json" in done.stderr and "\n" not in done.stderr.strip()
    assert not (tmp_path / "out").exists()
