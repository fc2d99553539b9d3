"""Distributed rendering on Dask: `python3 -m silimp.dask MANIFEST.json [--out-dir DIR]
[--scheduler tcp://HOST:8786] [--workers N]` (docs/distributed.md).

The manifest is `silimp batch`'s. `silimp batch --plan` checks it and groups its jobs still to do
by input; the groups are dealt, each whole, into a few Dask tasks per worker thread, and each task
runs `silimp batch` on its jobs on a worker. So each scene is loaded and prepared once per task,
every output is written atomically, and the journal beside the outputs is batch's own: a killed
run, or a worker lost mid-task (Dask runs its task again), resumes where it stopped, with no job
written twice.
"""
import argparse
import ctypes
import json
import os
import signal
import subprocess
import sys
import tempfile
import time

PR_SET_PDEATHSIG = 1


def _die_with_parent():
    # The batch dies with the worker that started it, so that a lost worker leaves no renderer behind.
    ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, signal.SIGKILL)


def _program_environment():
    """The worker's environment without what Dask's nanny set for Python workers (its
    pre-spawn-environ: MALLOC_TRIM_THRESHOLD_ makes glibc hand memory back so often that a render
    slows by a tenth; the thread counts are for numpy's libraries). A value set otherwise stays."""
    import dask.config

    env = dict(os.environ)
    for key, value in (dask.config.get("distributed.nanny.pre-spawn-environ", default={}) or {}).items():
        if env.get(key) == str(value):
            del env[key]
    return env


def render_groups(manifest_text, out_dir, threads, strict, threads_on_host=None):
    """One task: `silimp batch` over some inputs' jobs, on the worker's own silimp, with `threads`
    threads (0: the host's cores shared among the worker threads the cluster has on it, from
    `threads_on_host`). Returns its status and stderr."""
    from silimp import program

    if threads == 0:
        from distributed import get_worker

        host = get_worker().address.rsplit(":", 1)[0]
        threads = max(1, (os.cpu_count() or 1) // max(1, (threads_on_host or {}).get(host, 1)))
    with tempfile.TemporaryDirectory(prefix="silimp-dask-") as tmp:
        manifest = os.path.join(tmp, "group.json")
        with open(manifest, "w") as f:
            f.write(manifest_text)
        cmd = [program(), "batch", manifest, "--out-dir", out_dir, "--threads", str(threads), "--quiet"]
        if strict:
            cmd.append("--strict")
        done = subprocess.run(cmd, capture_output=True, text=True, preexec_fn=_die_with_parent,
                              env=_program_environment())
    if done.returncode not in (0, 1):
        raise RuntimeError(f"silimp batch exited with status {done.returncode}: {done.stderr.strip()}")
    return {"status": done.returncode, "stderr": done.stderr}


class BadManifest(Exception):
    pass


def plan(manifest, out_dir, strict=False):
    """`silimp batch --plan`: the jobs, their journal entries to be, and the groups still to do."""
    from silimp import program

    cmd = [program(), "batch", manifest, "--out-dir", out_dir, "--plan"] + (["--strict"] if strict else [])
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        raise BadManifest(done.stderr.strip() or f"silimp batch --plan exited with status {done.returncode}")
    return json.loads(done.stdout)


def group_manifests(manifest, work):
    """One manifest per group: the group's jobs with the input as batch resolved it (an absolute path)."""
    with open(manifest) as f:
        full = json.load(f)
    out = []
    for g in work["groups"]:
        jobs = []
        for i in g["jobs"]:
            job = dict(full["jobs"][i])
            job["input"] = g["input"]
            jobs.append(job)
        out.append((g, json.dumps({"args": full.get("args", []), "defaults": full.get("defaults", {}), "jobs": jobs})))
    return out


def journal_entries(path, offset):
    """The journal's complete lines from byte `offset` on (a line cut short by a kill is skipped)."""
    entries = []
    try:
        with open(path, "rb") as f:
            f.seek(offset)
            for line in f.read().split(b"\n"):
                try:
                    entries.append(json.loads(line))
                except ValueError:
                    pass
    except FileNotFoundError:
        pass
    return entries


def pack(groups, bins, cost):
    """The groups dealt into at most `bins` tasks, each group whole (its scene is prepared once), the
    largest onto the lightest task so far. Returns (job ids, cost, manifest text) per task."""
    loads = [[0, [], []] for _ in range(max(1, min(bins, len(groups))))]
    for g, text in sorted(groups, key=lambda item: cost(item[0]), reverse=True):
        lightest = min(loads, key=lambda b: b[0])
        lightest[0] += cost(g)
        lightest[1].extend(g["jobs"])
        lightest[2].append(json.loads(text))
    return [(ids, c, json.dumps({"args": ms[0]["args"], "defaults": ms[0]["defaults"],
                                 "jobs": [j for m in ms for j in m["jobs"]]}))
            for c, ids, ms in loads if ids]


def run(manifest, out_dir=None, client=None, threads=0, strict=False, progress=None, tasks_per_thread=3):
    """Renders the manifest on `client`'s cluster: the groups dealt into tasks_per_thread tasks per
    worker thread, each task one `silimp batch` of `threads` threads (0: the host's cores shared out).
    Returns (written, failed, already, errors) where errors are one line per failed job. Raises
    BadManifest before any work."""
    from distributed import as_completed

    manifest = os.path.abspath(manifest)
    out_dir = os.path.abspath(out_dir or os.path.dirname(manifest))
    work = plan(manifest, out_dir, strict)
    pending = {j["output"]: j["fingerprint"] for j in work["jobs"] if not j["complete"]}
    already = len(work["jobs"]) - len(pending)
    os.makedirs(out_dir, exist_ok=True)
    start = os.path.getsize(work["journal"]) if os.path.exists(work["journal"]) else 0
    # A few tasks per worker thread: each starts one silimp (its start and its CAD module's loading),
    # and several share out the load. Largest first, so that no large one is left to run alone at
    # the end: a group's cost is taken as its input's size times its job count.
    def cost(g):
        try:
            return os.path.getsize(g["input"]) * len(g["jobs"])
        except OSError:
            return 0

    workers = client.scheduler_info()["workers"]  # by address, protocol://host:port
    threads_on_host = {}
    for address, w in workers.items():
        host = address.rsplit(":", 1)[0]
        threads_on_host[host] = threads_on_host.get(host, 0) + w["nthreads"]
    # (With one worker thread in all there is nothing to share out: one task, one batch.)
    total = sum(threads_on_host.values())
    bins = 1 if total <= 1 else tasks_per_thread * total
    futures = {client.submit(render_groups, text, out_dir, threads, strict, threads_on_host, pure=False, retries=2,
                             priority=c): ids
               for ids, c, text in pack(group_manifests(manifest, work), bins, cost)}
    lost, t0, jobs_done = {}, time.monotonic(), 0
    for future in as_completed(futures):
        ids = futures[future]
        try:
            future.result()
        except Exception as e:  # the task itself failed (a worker lost too often, no silimp there...)
            lost.update({work["jobs"][i]["output"]: f"{type(e).__name__}: {e}" for i in ids})
        jobs_done += len(ids)
        if progress:
            progress(jobs_done, len(pending), time.monotonic() - t0)
    # What became of each job, from the journal (a task that failed may have written some first).
    outcome = {}
    for e in journal_entries(work["journal"], start):
        if isinstance(e, dict) and pending.get(e.get("output")) == e.get("fingerprint"):
            outcome[e["output"]] = e
    written = sum(1 for e in outcome.values() if e.get("status") == "done")
    errors = [f"{o}: {outcome[o].get('error', 'failed') if o in outcome else lost.get(o, 'not rendered')}"
              for o in pending if outcome.get(o, {}).get("status") != "done"]
    return written, len(errors), already, errors


def _bar(done, total, seconds):
    rate = done / max(seconds, 1e-9)
    left = (total - done) / rate if rate > 0 else 0
    sys.stderr.write(f"\r[dask] {done}/{total} jobs, {rate:.1f} jobs/s, "
                     f"{int(left) // 3600}:{int(left) // 60 % 60:02d}:{int(left) % 60:02d} left\033[K")
    sys.stderr.flush()


def main(argv=None):
    p = argparse.ArgumentParser(prog="python3 -m silimp.dask", description=__doc__.split("\n\n")[0])
    p.add_argument("manifest")
    p.add_argument("--out-dir", help="folder of the outputs and the journal (default: the manifest's)")
    p.add_argument("--scheduler", help="a running Dask scheduler, tcp://HOST:8786 (default: a LocalCluster)")
    p.add_argument("--workers", type=int, default=1,
                   help="LocalCluster worker processes (default 1), each running one task at a time")
    p.add_argument("--threads", type=int, default=0,
                   help="threads of each task's silimp batch (default: the host's cores shared among its workers)")
    p.add_argument("--tasks-per-thread", type=int, default=3,
                   help="tasks the jobs are dealt into, per worker thread of the cluster (default 3)")
    p.add_argument("--strict", action="store_true", help="as silimp batch --strict")
    p.add_argument("--quiet", action="store_true", help="no progress bar or summary")
    a = p.parse_args(argv)
    if a.workers < 1 or a.threads < 0 or a.tasks_per_thread < 1:
        print("silimp: dask: --workers and --tasks-per-thread must be positive, --threads not negative",
              file=sys.stderr)
        return 2

    from distributed import Client, LocalCluster

    t0 = time.monotonic()
    cluster = None
    bar = not a.quiet and sys.stderr.isatty()
    try:
        if a.scheduler:
            client = Client(a.scheduler)
        else:
            cluster = LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True, dashboard_address=None)
            client = Client(cluster)
        written, failed, already, errors = run(a.manifest, a.out_dir, client, a.threads, a.strict,
                                               _bar if bar else None, a.tasks_per_thread)
    except BadManifest as e:
        print(e, file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("\nsilimp: dask: interrupted (the journal keeps what was written; run again to resume)",
              file=sys.stderr)
        return 130
    finally:
        if cluster is not None:
            client.close()
            cluster.close()
    if bar:
        sys.stderr.write("\r\033[K")
    for e in errors:
        print(f"silimp: dask: {e}", file=sys.stderr)
    if not a.quiet:
        print(f"silimp: dask {a.manifest}: {written} written, {failed} failed, {already} already complete; "
              f"{time.monotonic() - t0:.1f} s", file=sys.stderr)
    return 0 if failed == 0 else 1


if __name__ == "__main__":
    # Through the package, so that the tasks pickle as silimp.dask's functions, which workers import.
    from silimp.dask import main as _main

    sys.exit(_main())
