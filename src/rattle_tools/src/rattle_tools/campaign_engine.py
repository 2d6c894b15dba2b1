"""Campaign runs as tasks on a dask.distributed cluster: a LocalCluster of `jobs` single-threaded workers by
default, or an existing scheduler whose workers have the workspace built and sourced.

A task is self-contained, so a worker on another machine needs no shared file system: it gets the scenario
file's text, runs `rattle run` (its own ROS master) in a temporary folder, and returns the run folder as a
gzipped tar with the summary and the log; the client unpacks it into the campaign folder. A task whose
worker died (or that raised) is submitted once more; a second failure is recorded as a failed run. A
LocalCluster's worker shares the client's file system: it moves the run folder next to its place in the
campaign instead (packing and unpacking a 30 MB bag took about a second a run)."""
import io
import json
import logging
import os
import shutil
import socket
import subprocess
import sys
import tarfile
import tempfile
import time

from rattle_tools import launcher

RETRIES = 1  # extra submissions of a run whose worker crashed


class RunSpec:
    """What one campaign run needs, all of it plain data (pickled to the worker)."""

    def __init__(
        self, key, scenario_name, scenario_text, mode, seed, rtf, draw_prior=False, deterministic=True, figures=False
    ):
        self.key = key  # "informative/seed_3": the run's folder in the campaign
        self.scenario_name = scenario_name  # the scenario file's name (the run's copy keeps it)
        self.scenario_text = scenario_text
        self.mode = mode
        self.seed = seed
        self.rtf = rtf  # the real-time factor
        self.draw_prior = draw_prior
        self.deterministic = deterministic  # rattle run --deterministic --one-process
        self.figures = figures  # the run's own figures too
        self.pin = False  # the run's processes on one core, the worker's (a LocalCluster's)
        self.folder = None  # a LocalCluster's: the run's folder in the campaign (moved there)


def _worker_cpu():
    """The core of this LocalCluster worker (its name is its index), or None outside such a worker."""
    try:
        from distributed import get_worker

        name = get_worker().name
    except (ImportError, ValueError):
        return None
    cpus = sorted(os.sched_getaffinity(0))
    return cpus[name % len(cpus)] if isinstance(name, int) else None


def execute(spec):
    """Runs one campaign run on this machine (the task function); returns a dict: exit_code, summary (or
    None), archive (gzipped tar of the run folder, or None), delivered (with spec.folder: where the run
    folder was moved, FOLDER.delivered, or None), log, host, wall_s."""
    start = time.monotonic()
    work = tempfile.mkdtemp(prefix="rattle_run_")
    try:
        scenario = os.path.join(work, spec.scenario_name)
        with open(scenario, "w") as f:
            f.write(spec.scenario_text)
        folder = os.path.join(work, "run")
        cmd = (
            [
                sys.executable,
                "-m",
                "rattle_tools.cli",
                "run",
                scenario,
                "--out",
                folder,
                "--seed",
                str(spec.seed),
                "--rtf",
                str(spec.rtf),
            ]
            + (["--no-info"] if spec.mode == "non-informative" else [])
            + (["--draw-prior"] if spec.draw_prior else [])
            + (["--deterministic", "--one-process"] if spec.deterministic else [])
            + ([] if spec.figures else ["--no-figures"])
        )
        log_path = os.path.join(work, "run.log")
        cpu = _worker_cpu() if spec.pin else None
        die = launcher.die_with_parent()

        def preexec():
            die()
            if cpu is not None:
                # A deterministic run is a chain of hand-offs between its threads (the simulator waits for each
                # answer): on one core a hand-off is a context switch, across cores a cross-CPU wake-up.
                os.sched_setaffinity(0, {cpu})
            # A campaign's run is batch work: under SCHED_BATCH a woken thread does not preempt the running one,
            # so each thread of the chain runs until it blocks instead of being switched out at every message
            # it publishes (one run on one core: loop 32x -> 40x, involuntary context switches 130k -> 900).
            # The run is the same (its bag too): nothing it decides depends on the order threads run in.
            try:
                os.sched_setscheduler(0, os.SCHED_BATCH, os.sched_param(0))
            except (AttributeError, OSError):
                pass

        with open(log_path, "w") as log:
            code = subprocess.call(cmd, stdout=log, stderr=subprocess.STDOUT, preexec_fn=preexec)
        with open(log_path, errors="replace") as f:
            log_text = f.read()
        summary, archive, delivered = None, None, None
        if os.path.isfile(os.path.join(folder, "summary.json")):
            with open(os.path.join(folder, "summary.json")) as f:
                summary = json.load(f)
            if spec.folder:
                delivered = spec.folder + ".delivered"
                shutil.rmtree(delivered, ignore_errors=True)
                shutil.move(folder, delivered)
            else:
                buf = io.BytesIO()
                with tarfile.open(fileobj=buf, mode="w:gz", compresslevel=1) as tar:
                    tar.add(folder, arcname=".")
                archive = buf.getvalue()
        return {
            "exit_code": code,
            "summary": summary,
            "archive": archive,
            "delivered": delivered,
            "log": log_text,
            "host": socket.gethostname(),
            "wall_s": time.monotonic() - start,
        }
    finally:
        shutil.rmtree(work, ignore_errors=True)


def unpack(result, folder):
    """Writes a task's run folder (if it completed) into `folder`, through a staging folder so that `folder`
    holds either a complete run or nothing."""
    if result.get("delivered"):
        shutil.rmtree(folder, ignore_errors=True)
        os.rename(result["delivered"], folder)
        return True
    if result.get("archive") is None:
        return False
    staging = folder + ".partial"
    shutil.rmtree(staging, ignore_errors=True)
    os.makedirs(staging)
    with tarfile.open(fileobj=io.BytesIO(result["archive"]), mode="r:gz") as tar:
        for member in tar.getmembers():
            if member.name.startswith("/") or ".." in member.name.split("/"):
                raise ValueError("run archive member outside its folder: %s" % member.name)
        tar.extractall(staging)
    shutil.rmtree(folder, ignore_errors=True)
    os.rename(staging, folder)
    return True


class Cluster:
    """with Cluster(jobs, scheduler) as c: c.run(specs, on_done) -- a LocalCluster of `jobs` workers, or a
    client of the scheduler at `scheduler` (then `jobs` is the workers' business)."""

    def __init__(self, jobs, scheduler=None):
        self.jobs = jobs
        self.scheduler = scheduler
        self._cluster = None
        self.client = None

    def __enter__(self):
        import dask
        from distributed import Client, LocalCluster

        logging.getLogger("distributed").setLevel(logging.WARNING)  # not its INFO lines among the runs'
        if self.scheduler:
            try:
                self.client = Client(self.scheduler, timeout=30)
            except (OSError, TimeoutError) as e:
                from rattle_tools.workspace import InputError

                raise InputError("no dask scheduler at %s: %s" % (self.scheduler, e))
        else:
            # A worker's nanny must not restart a worker for the memory of the ROS stack it started, and a run
            # is one task: one thread per worker.
            dask.config.set({"distributed.worker.daemon": False, "distributed.scheduler.allowed-failures": 0})
            self._cluster = LocalCluster(
                n_workers=self.jobs,
                threads_per_worker=1,
                processes=True,
                dashboard_address=None,
                memory_limit=0,
                silence_logs=logging.ERROR,
            )
            self.client = Client(self._cluster)
        return self

    def __exit__(self, *exc):
        if self.client is not None:
            self.client.close()
        if self._cluster is not None:
            self._cluster.close()
        return False

    def workers(self):
        return len(self.client.scheduler_info().get("workers", {}))

    def _submit(self, spec, attempt):
        key = "rattle-%s-%d-%s" % (spec.key.replace("/", "-"), attempt, os.urandom(4).hex())
        return self.client.submit(execute, spec, key=key, pure=False)

    def run(self, specs, on_done):
        """Submits every spec; calls on_done(spec, result, attempt, error, final) as each run ends: result is
        execute()'s dict, or None with `error` when the task failed (final=False: submitted again)."""
        from distributed import as_completed

        if self._cluster is not None:
            for spec in specs:
                spec.pin = self.jobs <= len(os.sched_getaffinity(0))
        else:
            for spec in specs:
                spec.folder = None  # a remote worker: the folder comes back packed
        attempts = {}
        pending = as_completed()
        for spec in specs:
            future = self._submit(spec, 1)
            attempts[future.key] = (spec, 1)
            pending.add(future)
        for future in pending:
            spec, attempt = attempts.pop(future.key)
            try:
                result = future.result()
            except Exception as e:  # noqa: BLE001  (a worker crash arrives as KilledWorker)
                error = "%s: %s" % (type(e).__name__, e)
                if attempt <= RETRIES:
                    retry = self._submit(spec, attempt + 1)
                    attempts[retry.key] = (spec, attempt + 1)
                    pending.add(retry)
                    on_done(spec, None, attempt, error, False)
                else:
                    on_done(spec, None, attempt, error, True)
                continue
            future.release()
            on_done(spec, result, attempt, None, True)
