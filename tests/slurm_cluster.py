# Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
"""A one-node SLURM cluster on localhost for tests: its own munged (own key
and socket), slurmctld and slurmd, on free ports, with every file in one
temporary folder, so that it touches no system configuration and another
test's cluster can run beside it. Needs root (slurmd launches the jobs).

    with LocalCluster(cpus=2) as cluster:
        subprocess.run(["sbatch", ...], env=cluster.env)
        cluster.wait_idle(timeout=300)
"""
import os
import shutil
import socket
import subprocess
import tempfile
import time
from pathlib import Path

DAEMONS = ("munged", "slurmctld", "slurmd", "sbatch", "squeue", "sinfo")
PACKAGES = ("slurm-wlm", "munge")


class Unavailable(Exception):
    """SLURM cannot be installed or started here (the reason)."""


def ensure_installed():
    """Installs Debian's slurm-wlm and munge when missing (as root, with apt)."""
    missing = [d for d in DAEMONS if shutil.which(d) is None]
    if not missing:
        return
    if os.geteuid() != 0 or shutil.which("apt-get") is None:
        raise Unavailable(f"{', '.join(missing)} missing, and apt-get as root is not available "
                          f"to install {' '.join(PACKAGES)}")
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    p = subprocess.run(["apt-get", "install", "-y", "-q", "--no-install-recommends",
                        "-o", "DPkg::Lock::Timeout=300", *PACKAGES], env=env,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    missing = [d for d in DAEMONS if shutil.which(d) is None]
    if missing:
        last = (p.stdout.strip().splitlines() or [""])[-1]
        raise Unavailable(f"apt-get install {' '.join(PACKAGES)} failed (rc {p.returncode}): "
                          f"{last}")


def free_ports(n):
    sockets = [socket.socket() for _ in range(n)]
    for s in sockets:
        s.bind(("127.0.0.1", 0))
    ports = [s.getsockname()[1] for s in sockets]
    for s in sockets:
        s.close()
    return ports


class LocalCluster:
    def __init__(self, cpus=2):
        self.cpus = cpus
        self.procs = []

    def __enter__(self):
        if os.geteuid() != 0:
            raise Unavailable("slurmd must run as root to launch jobs, and this is not root")
        ensure_installed()
        # Short: the munge socket's path must fit a sockaddr_un.
        self.dir = Path(tempfile.mkdtemp(prefix="dvp_slurm_", dir="/tmp"))
        try:
            self._start()
        except BaseException:
            self.stop()
            raise
        return self

    def __exit__(self, *exc):
        self.stop()

    def _start(self):
        d = self.dir
        for sub in ("munge", "state", "spool", "log"):
            (d / sub).mkdir(mode=0o700)
        key = d / "munge" / "munge.key"
        key.write_bytes(os.urandom(1024))
        key.chmod(0o400)
        self.socket = d / "munge" / "munge.socket"
        self._spawn(["munged", "--foreground", "--force", f"--key-file={key}",
                     f"--socket={self.socket}", f"--pid-file={d / 'munge' / 'munged.pid'}",
                     f"--seed-file={d / 'munge' / 'munged.seed'}",
                     f"--log-file={d / 'log' / 'munged.log'}"], "munged")
        self._wait(lambda: self.socket.exists(), 20, "munged did not create its socket")
        ctld_port, d_port = free_ports(2)
        conf = d / "slurm.conf"
        conf.write_text("\n".join([
            "ClusterName=dvptest", "SlurmctldHost=localhost", f"SlurmctldPort={ctld_port}",
            f"SlurmdPort={d_port}", "SlurmUser=root", "SlurmdUser=root",
            "AuthType=auth/munge", "CredType=cred/munge", f"AuthInfo=socket={self.socket}",
            f"StateSaveLocation={d / 'state'}", f"SlurmdSpoolDir={d / 'spool'}",
            f"SlurmctldPidFile={d / 'slurmctld.pid'}", f"SlurmdPidFile={d / 'slurmd.pid'}",
            f"SlurmctldLogFile={d / 'log' / 'slurmctld.log'}",
            f"SlurmdLogFile={d / 'log' / 'slurmd.log'}",
            "ProctrackType=proctrack/linuxproc", "TaskPlugin=task/none",
            "JobAcctGatherType=jobacct_gather/none", "AccountingStorageType=accounting_storage/none",
            "SelectType=select/cons_tres", "SelectTypeParameters=CR_CPU",
            "MpiDefault=none", "ReturnToService=2", "SchedulerType=sched/backfill",
            # Dependent jobs start as soon as the jobs they wait for end.
            "SchedulerParameters=batch_sched_delay=0,sched_min_interval=0,sched_interval=1",
            "MinJobAge=3600",
            f"NodeName=localhost NodeHostname=localhost CPUs={self.cpus} State=UNKNOWN",
            "PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP", ""]))
        self.env = dict(os.environ, SLURM_CONF=str(conf))
        self._spawn(["slurmctld", "-D", "-f", str(conf)], "slurmctld")
        self._spawn(["slurmd", "-D", "-f", str(conf), "-N", "localhost"], "slurmd")
        self._wait(self._node_idle, 60, "the node did not come up idle")

    def _spawn(self, cmd, name):
        log = open(self.dir / "log" / f"{name}.out", "w")
        self.procs.append((name, subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT,
                                                  env=getattr(self, "env", None))))

    def _node_idle(self):
        for name, p in self.procs:
            if p.poll() is not None:
                raise Unavailable(f"{name} exited with {p.returncode}: {self.log_tail(name)}")
        p = subprocess.run(["sinfo", "-h", "-o", "%T"], env=self.env, stdout=subprocess.PIPE,
                           stderr=subprocess.DEVNULL, text=True)
        return p.returncode == 0 and p.stdout.strip() == "idle"

    def _wait(self, ready, timeout, what):
        end = time.time() + timeout
        while time.time() < end:
            if ready():
                return
            time.sleep(0.2)
        raise Unavailable(f"{what} in {timeout} s: {self.log_tail('slurmctld')}")

    def log_tail(self, name, lines=5):
        for path in (self.dir / "log" / f"{name}.log", self.dir / "log" / f"{name}.out"):
            if path.is_file() and path.stat().st_size:
                return " | ".join(path.read_text(errors="replace").splitlines()[-lines:])
        return "(no log)"

    def queue(self):
        """{job id: state} of the jobs in the queue (array tasks as <job>_<task>)."""
        p = subprocess.run(["squeue", "-h", "-o", "%i %T"], env=self.env, check=True,
                           stdout=subprocess.PIPE, text=True)
        return dict(line.split() for line in p.stdout.splitlines() if line.strip())

    def wait_idle(self, timeout):
        """Waits until no job is queued or running; False on timeout."""
        end = time.time() + timeout
        while time.time() < end:
            if not self.queue():
                return True
            time.sleep(0.2)
        return False

    def stop(self):
        if getattr(self, "env", None) is not None:
            subprocess.run(["scancel", "--full", "-u", "root"], env=self.env,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        for name, p in reversed(self.procs):
            if p.poll() is None:
                p.terminate()
                try:
                    p.wait(timeout=15)
                except subprocess.TimeoutExpired:
                    p.kill()
                    p.wait()
        self.procs = []
        if getattr(self, "dir", None) is not None and not os.environ.get("DVP_KEEP_CLUSTER"):
            shutil.rmtree(self.dir, ignore_errors=True)
