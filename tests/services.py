"""Throw-away PostgreSQL and Redis servers on loopback, for the tests (standard library only: dev.py imports this
before the virtual environment exists).

Each server lives in a temporary folder of its own, listens on 127.0.0.1 on a free port and is removed when
stopped, so that it never disturbs a server the machine runs. PostgreSQL refuses to run as root: as root
(CI) the cluster belongs to the ``postgres`` user that Debian's package creates, and its programs run as that
user through ``runuser``.
"""

from __future__ import annotations

import contextlib
import os
import pwd
import re
import shutil
import socket
import subprocess
import tempfile
import time
from pathlib import Path

#: Where Debian puts each PostgreSQL version's programs (postgresql-NN: /usr/lib/postgresql/NN/bin).
DEBIAN_POSTGRES = Path("/usr/lib/postgresql")
LOOPBACK = "127.0.0.1"


def free_port() -> int:
    with socket.socket() as s:
        s.bind((LOOPBACK, 0))
        return int(s.getsockname()[1])


def port_open(port: int, host: str = LOOPBACK, timeout_s: float = 0.5) -> bool:
    try:
        with socket.create_connection((host, port), timeout=timeout_s):
            return True
    except OSError:
        return False


def postgres_bin_dir() -> Path | None:
    """The newest Debian PostgreSQL's programs folder (the one holding initdb and pg_ctl), or None."""
    found: list[tuple[int, Path]] = []
    if DEBIAN_POSTGRES.is_dir():
        for entry in DEBIAN_POSTGRES.iterdir():
            if re.fullmatch(r"\d+", entry.name) and (entry / "bin" / "initdb").is_file():
                found.append((int(entry.name), entry / "bin"))
    if found:
        return max(found)[1]
    initdb = shutil.which("initdb")  # another distribution: on PATH
    return Path(initdb).parent if initdb else None


def redis_server_program() -> Path | None:
    found = shutil.which("redis-server")
    if found is None and Path("/usr/bin/redis-server").is_file():  # /usr/bin may be missing from a CI PATH
        found = "/usr/bin/redis-server"
    return Path(found) if found else None


def apt_install(*packages: str) -> tuple[bool, str]:
    """``apt-get install`` the Debian packages (root only); (done, why not)."""
    if os.geteuid() != 0 or shutil.which("apt-get") is None:
        return False, f"needs root and apt-get: apt-get install {' '.join(packages)}"
    env = {**os.environ, "DEBIAN_FRONTEND": "noninteractive"}
    for cmd in (["apt-get", "update", "-qq"], ["apt-get", "install", "-y", "-qq", *packages]):
        done = subprocess.run(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if done.returncode != 0:
            return False, f"{' '.join(cmd)} failed: {done.stderr.strip()[-500:]}"
    return True, ""


def redis_ping(port: int, host: str = LOOPBACK, timeout_s: float = 1.0) -> bool:
    """Does a Redis server answer PING on ``host:port`` (the protocol's inline form, no client library)?"""
    try:
        with socket.create_connection((host, port), timeout=timeout_s) as s:
            s.sendall(b"PING\r\n")
            return s.recv(64).startswith(b"+PONG")
    except OSError:
        return False


# ---------------------------------------------------------------------------------------------- PostgreSQL
class LocalPostgres:
    """A PostgreSQL cluster of its own in a temporary folder: :meth:`create`, then :meth:`start`, :meth:`stop`
    (and start again: the data stays), :meth:`destroy`. Trust authentication, user ``postgres``, loopback only."""

    def __init__(self, bin_dir: Path, root: Path, port: int) -> None:
        self.bin_dir = bin_dir
        self.root = root
        self.data = root / "data"
        self.log = root / "server.log"
        self.port = port
        self._as_user: list[str] = []
        if os.geteuid() == 0:  # postgres will not run as root
            self._as_user = ["runuser", "-u", "postgres", "--"]

    @property
    def dsn(self) -> str:
        return f"postgresql://postgres@{LOOPBACK}:{self.port}/postgres"

    def url(self, database: str) -> str:
        return f"postgresql://postgres@{LOOPBACK}:{self.port}/{database}"

    @classmethod
    def create(cls, bin_dir: Path, *, port: int | None = None) -> LocalPostgres:
        root = Path(tempfile.mkdtemp(prefix="sketchbot-pg-"))
        server = cls(bin_dir, root, port or free_port())
        if server._as_user:
            try:
                user = pwd.getpwnam("postgres")
            except KeyError:
                shutil.rmtree(root, ignore_errors=True)
                raise RuntimeError(
                    "running as root needs the 'postgres' user (Debian's postgresql package makes it)"
                ) from None
            os.chown(root, user.pw_uid, user.pw_gid)
        server._run(
            "initdb", "-D", str(server.data), "-U", "postgres", "-A", "trust", "-E", "UTF8", "--locale=C", "--no-sync"
        )
        return server

    def _run(self, program: str, *args: str) -> None:
        cmd = [*self._as_user, str(self.bin_dir / program), *args]
        done = subprocess.run(cmd, capture_output=True, text=True, cwd=self.root)
        if done.returncode != 0:
            log = self.log.read_text(errors="replace")[-2000:] if self.log.is_file() else ""
            raise RuntimeError(f"{' '.join(cmd)} failed ({done.returncode}): {done.stderr.strip()}\n{log}")

    def start(self) -> None:
        options = f"-p {self.port} -c listen_addresses={LOOPBACK} -k {self.root}"
        self._run("pg_ctl", "-D", str(self.data), "-l", str(self.log), "-o", options, "-w", "-t", "60", "start")

    def stop(self, mode: str = "fast") -> None:
        """``fast``: clients are disconnected, a clean shutdown; ``immediate``: like a crash (recovery at start)."""
        self._run("pg_ctl", "-D", str(self.data), "-m", mode, "-w", "-t", "60", "stop")

    def running(self) -> bool:
        return (self.data / "postmaster.pid").is_file() and port_open(self.port)

    def destroy(self) -> None:
        with contextlib.suppress(RuntimeError):
            if (self.data / "postmaster.pid").is_file():
                self.stop("immediate")
        shutil.rmtree(self.root, ignore_errors=True)


# ---------------------------------------------------------------------------------------------- Redis
class LocalRedis:
    """A redis-server of its own on a free loopback port, no persistence, in a temporary folder."""

    def __init__(self, program: Path, *, port: int | None = None) -> None:
        self.program = program
        self.port = port or free_port()
        self.root = Path(tempfile.mkdtemp(prefix="sketchbot-redis-"))
        self._process: subprocess.Popen[bytes] | None = None

    @property
    def url(self) -> str:
        return f"redis://{LOOPBACK}:{self.port}/0"

    def start(self, wait_s: float = 20.0) -> None:
        log = open(self.root / "server.log", "wb")  # noqa: SIM115 - the server writes it until stopped
        self._process = subprocess.Popen(  # noqa: S603 - our own command
            [str(self.program), "--port", str(self.port), "--bind", LOOPBACK, "--dir", str(self.root),
             "--save", "", "--appendonly", "no", "--daemonize", "no"],
            stdout=log, stderr=subprocess.STDOUT,
        )
        log.close()
        deadline = time.monotonic() + wait_s
        while time.monotonic() < deadline:
            if self._process.poll() is not None:
                raise RuntimeError(f"redis-server exited: {(self.root / 'server.log').read_text(errors='replace')}")
            if redis_ping(self.port):
                return
            time.sleep(0.05)
        self.stop()
        raise RuntimeError(f"redis-server did not answer on port {self.port} within {wait_s:g} s")

    def stop(self) -> None:
        if self._process is not None and self._process.poll() is None:
            self._process.terminate()
            try:
                self._process.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self._process.kill()
                self._process.wait()
        self._process = None
        shutil.rmtree(self.root, ignore_errors=True)
