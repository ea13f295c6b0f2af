"""SUMO in a worker process: the C++ program ``worker.cpp`` beside this file, and its client.

Why: after each SUMO step, Python in SUMO's process runs on caches that the step has just
evicted, and SUMO's next step finds its own evicted by Python; with SUMO in a process of its
own, on a second core, both run warm (README, "Design: SUMO in a worker process").  The
worker is C++ on libsumo's C++ library because Python in the worker, between steps, would
bring the problem back with it.

:func:`worker_executable` compiles the worker on first use (about 2 s) into the user's cache
folder, against the headers and ``libsumocpp`` of the installed eclipse-sumo wheel, and
reuses it while the source, the SUMO build and the compiler stay the same.  :class:`SumoWorker`
starts it and exposes the same primitive calls as the session's in-process engine, so the
session's logic is written once and both engines give the same simulation.
"""

from __future__ import annotations

import functools
import hashlib
import mmap
import os
import select
import shutil
import subprocess
import sys
import tempfile
import weakref
from pathlib import Path

from ctxdrive_sumo.errors import SimulationError

SOURCE = Path(__file__).with_name("worker.cpp")
US, RS = "\x1f", "\x1e"  # the protocol's field and section separators (see worker.cpp)
#: flag reads before the client blocks in read() for a reply (about 5 ms): a SUMO step is
#: usually shorter, and spinning saves the wake-up after it
_SPIN_READS = 100_000


class WorkerUnavailable(Exception):
    """The worker cannot run here; the message says why (one line)."""


def _sumo_paths() -> tuple[Path, Path]:
    import sumo  # noqa: PLC0415 - the eclipse-sumo wheel, only needed here

    home = Path(sumo.SUMO_HOME)
    include = home / "include"
    if not (include / "libsumo" / "libsumo.h").exists():
        raise WorkerUnavailable(f"no libsumo C++ headers in {include}")
    for lib in (home / "lib64", home / "lib"):
        if (lib / "libsumocpp.so").exists():
            return include, lib
    raise WorkerUnavailable(f"no libsumocpp.so in {home}")


def _compiler() -> str:
    for name in (os.environ.get("CXX"), "g++", "c++", "clang++"):
        if name and shutil.which(name):
            return shutil.which(name)
    raise WorkerUnavailable("no C++ compiler (g++, c++ or clang++; or set CXX)")


def _cache_dir() -> Path:
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "ctxdrive-sumo"


def worker_executable() -> Path:
    """The compiled worker, built on first use; raises :class:`WorkerUnavailable` with the reason
    it cannot be (not Linux, one core, no compiler, no libsumo C++ library, a failed build, a
    cache folder it cannot write or run from).  The outcome is remembered for the process, a
    failure too, but an executable deleted meanwhile is built again."""
    found = _find_or_build()
    if isinstance(found, Path) and not found.exists():
        _find_or_build.cache_clear()
        found = _find_or_build()
    if isinstance(found, str):
        raise WorkerUnavailable(found)
    return found


@functools.lru_cache(maxsize=None)
def _find_or_build() -> Path | str:
    """The worker's executable, or why there is none."""
    try:
        return _executable()
    except WorkerUnavailable as exc:
        return str(exc)


def _executable() -> Path:
    if not sys.platform.startswith("linux") or not hasattr(os, "memfd_create"):
        raise WorkerUnavailable("the worker needs Linux")
    if len(os.sched_getaffinity(0)) < 2:
        raise WorkerUnavailable("one CPU core: the worker needs a second one for SUMO")
    include, lib = _sumo_paths()
    cxx = _compiler()
    so = lib / "libsumocpp.so"
    key = hashlib.sha256(b"\0".join([SOURCE.read_bytes(), str(so.resolve()).encode(),
                                     str(so.stat().st_mtime_ns).encode(), cxx.encode()])).hexdigest()[:16]
    exe = _cache_dir() / f"sumo-worker-{key}"
    try:
        if not exe.exists():
            _build(cxx, include, lib, exe)
        check = subprocess.run([str(exe)], capture_output=True, text=True, timeout=60)
    except (OSError, subprocess.TimeoutExpired) as exc:  # e.g. a read-only or noexec cache folder
        raise WorkerUnavailable(f"{exe}: {exc}") from None
    if check.returncode != 2 or "usage" not in check.stderr:  # e.g. the loader cannot find libsumocpp
        raise WorkerUnavailable(f"{exe} does not run: {check.stderr.strip()[-200:] or check.returncode}")
    return exe


def _build(cxx: str, include: Path, lib: Path, exe: Path) -> None:
    exe.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=exe.parent, prefix=exe.name + ".")
    os.close(fd)
    try:
        proc = subprocess.run([cxx, "-O2", "-std=c++17", str(SOURCE), f"-I{include}", f"-L{lib}", "-lsumocpp",
                               f"-Wl,-rpath,{lib}", "-o", tmp], capture_output=True, text=True, timeout=600)
        if proc.returncode != 0:
            last = (proc.stderr.strip().splitlines() or ["no message"])[-1]
            raise WorkerUnavailable(f"compiling {SOURCE.name} failed: {last}")
        os.chmod(tmp, 0o755)
        os.replace(tmp, exe)  # atomic: a concurrent run sees no file or the whole one
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def resolve_process(requested: str, gui: bool) -> tuple[str, str]:
    """Where SUMO runs for ``requested`` ('auto', 'worker' or 'in-process'): 'worker' or
    'in-process', and why 'auto' fell back to in-process ('' otherwise).  ``gui`` always runs
    in-process (traci).  Raises :class:`WorkerUnavailable` for 'worker' where it cannot run."""
    if requested not in ("auto", "worker", "in-process"):
        raise ValueError(f"unknown SUMO process {requested!r}")
    if gui or requested == "in-process":
        return "in-process", ""
    try:
        worker_executable()
    except WorkerUnavailable as exc:
        if requested == "worker":
            raise
        return "in-process", str(exc)
    return "worker", ""


def _records(text: str) -> list[list[str]]:
    """The fields of each line of a reply's section (see worker.cpp)."""
    return [line.split(US) for line in text.split("\n") if line]


def _number(v: float) -> str:
    return repr(float(v))  # the shortest string that reads back as the same double


class SumoWorker:
    """The client of one worker process: one SUMO simulation, one request at a time.

    ``move`` is held and sent with the step: ``start_step`` sends the request and returns at
    once, and ``finish_step`` waits for the reply, which brings the step's results, so a tick
    costs one round trip and this process can work while SUMO steps.  Every method raises
    :class:`SimulationError` when SUMO fails or the worker is gone.
    """

    def __init__(self, exe: Path):
        self._proc = None
        memfd = os.memfd_create("ctxdrive-sumo-worker")
        req_r, req_w = os.pipe()
        rep_r, rep_w = os.pipe()
        try:
            os.ftruncate(memfd, mmap.PAGESIZE)
            self._flags = mmap.mmap(memfd, mmap.PAGESIZE)
            self._proc = subprocess.Popen([str(exe), str(req_r), str(rep_w), str(memfd)],
                                          pass_fds=(req_r, rep_w, memfd), stdin=subprocess.DEVNULL)
        except BaseException as exc:
            os.close(req_w)
            os.close(rep_r)
            if isinstance(exc, OSError):  # e.g. the cached executable was deleted meanwhile
                raise SimulationError(f"the SUMO worker did not start: {exc}") from None
            raise
        finally:
            for fd in (memfd, req_r, rep_w):  # the worker's ends
                os.close(fd)
        self._w, self._r = req_w, rep_r
        # kills the worker should this client be dropped unclosed (close() does it in order)
        self._finalizer = weakref.finalize(self, _kill, self._proc, (req_w, rep_r), self._flags)
        self._broken = ""  # why the protocol is out of step, if it is
        self._requests = self._replies = 0
        self._subscribed = False
        self._pending = ""  # the command of the step started and not yet finished
        self._move: tuple[str, ...] = ("", "", "", "")  # none: the worker leaves the ego where it is
        self._last = ""  # the last step's results, decoded by results()
        self._types: dict[str, tuple[str, float, float, float]] = {}

    # -- the protocol -------------------------------------------------------------------
    def _call(self, cmd: str, *fields: str) -> str:
        if self._pending:
            raise SimulationError(f"SUMO worker: '{cmd}' sent while a step is in flight")
        self._send(cmd, fields)
        return self._receive()

    def _send(self, cmd: str, fields) -> None:
        body = (cmd + US.join(fields)).encode()
        self._exchange(self._write, len(body).to_bytes(4, sys.byteorder) + body)
        self._requests = (self._requests + 1) & 0xFF
        self._flags[0] = self._requests

    def _receive(self, timeout_s: float | None = None) -> str:
        reply = self._exchange(self._read_reply, timeout_s)
        if reply[0] == "E":
            raise SimulationError(reply[1:])
        return reply[1:]

    def _exchange(self, io, arg):
        """``io(arg)``; an exception there (the worker gone, or KeyboardInterrupt half-way through
        a message) leaves the protocol out of step, so the worker is broken from then on."""
        if self._broken:
            raise SimulationError(self._broken)
        try:
            return io(arg)
        except BaseException as exc:
            self._broken = str(exc) if isinstance(exc, SimulationError) else "the SUMO worker was interrupted"
            raise

    def _write(self, data: bytes) -> None:
        view = memoryview(data)
        try:
            while view:
                view = view[os.write(self._w, view):]
        except BrokenPipeError:
            raise SimulationError(self._gone()) from None

    def _read_reply(self, timeout_s: float | None) -> str:
        flags, want = self._flags, (self._replies + 1) & 0xFF
        spins = _SPIN_READS if timeout_s is None else 0
        while flags[1] != want and spins:
            spins -= 1
        data, size = b"", 4
        while len(data) < size:
            if timeout_s is not None and not select.select([self._r], [], [], timeout_s)[0]:
                raise SimulationError(f"the SUMO worker did not answer within {timeout_s:g} s")
            more = os.read(self._r, max(size - len(data), 1 << 16))
            if not more:
                raise SimulationError(self._gone())
            data += more
            if len(data) >= 4:
                size = 4 + int.from_bytes(data[:4], sys.byteorder)
        self._replies = want
        return data[4:size].decode()

    def _gone(self) -> str:
        try:
            code = self._proc.wait(timeout=5)
        except subprocess.TimeoutExpired:
            code = None
        how = f"was killed by signal {-code}" if code is not None and code < 0 else f"exited ({code})"
        return f"the SUMO worker {how}"

    # -- the engine's calls (see sim/session.py, _InProcess) -----------------------------
    def start(self, cmd: list[str]) -> None:
        self._call("S", *cmd)

    def add_ego_type(self, type_id: str, length: float, width: float, height: float,
                     color: tuple[int, int, int, int], shape: str) -> None:
        self._call("Y", type_id, *map(_number, (length, width, height)), *map(str, color), shape)

    def add_route(self, route_id: str, edges) -> None:
        self._call("R", route_id, *edges)

    def light_stops(self) -> list[tuple[str, list[tuple[float, float]]]]:
        out = []
        for tls, *xy in _records(self._call("L")):
            values = list(map(float, xy))
            out.append((tls, list(zip(values[::2], values[1::2]))))
        return out

    def vehicle_positions(self) -> list[tuple[str, float, float]]:
        return [(vid, float(x), float(y)) for vid, x, y in _records(self._call("P"))]

    def remove_vehicles(self, vids) -> None:
        if vids:
            self._call("D", *vids)

    def add_ego(self, vid: str, route_id: str, type_id: str, depart_lane: str) -> None:
        self._call("A", vid, route_id, type_id, depart_lane)

    def subscribe_context(self, radius: float) -> None:
        self._call("C", _number(radius))
        self._subscribed = True

    def move(self, front_x: float, front_y: float, angle: float, match_threshold: float, speed: float) -> None:
        self._move = (_number(front_x), _number(front_y), _number(angle), _number(match_threshold))

    def set_lights(self, drop: list[str], add: list[str]) -> None:
        if drop or add:  # every 30 m of the ego's way or so: a round trip of its own
            self._call("U", str(len(drop)), *drop, *add)

    def start_step(self) -> None:
        if not self._subscribed:  # no ego yet: a plain step
            self._send("B", ("1",))
            self._pending = "B"
            return
        self._send("T", self._move)
        self._move = ("", "", "", "")
        self._pending = "T"

    def finish_step(self) -> None:
        pending, self._pending = self._pending, ""
        reply = self._receive()
        if pending == "T":
            self._last, _, types = reply.rpartition(RS)
            for type_id, vclass, length, width, height in _records(types):  # types first seen this step; each is sent once
                self._types[type_id] = (vclass, float(length), float(width), float(height))

    def run_bare(self, steps: int) -> None:
        self._call("B", str(steps))

    def results(self):
        """(own, rows, lights) of the last step, as ``_InProcess.results`` gives them."""
        own, actors, lights = self._last.split(RS)
        if own:
            z, lane, lane_pos = own.split(US)
            own = (float(z), lane, float(lane_pos))
        rows = [(aid, type_id, lane, float(x), float(y), float(z), float(angle), float(speed), float(lane_pos),
                 int(signals) if signals else None)
                for aid, type_id, lane, x, y, z, angle, speed, lane_pos, signals in _records(actors)]
        return own or None, rows, dict(_records(lights))

    def type_info(self, type_id: str) -> tuple[str, float, float, float]:
        return self._types[type_id]

    def close(self) -> None:
        """Close SUMO and end the worker, killed if it does not answer within 10 s; idempotent."""
        proc = self._proc
        if proc is None:
            return
        try:
            if not self._broken and proc.poll() is None:
                if self._pending:  # a step still in flight (the route ended meanwhile): its reply first
                    self._pending = ""
                    self._exchange(self._read_reply, 10.0)
                self._send("Q", ())
                self._receive(10.0)
            proc.wait(timeout=10)
        except BaseException as exc:
            proc.kill()
            proc.wait()
            if not isinstance(exc, Exception):  # KeyboardInterrupt: the worker is gone, go on with it
                raise
        finally:
            self._proc = None
            self._finalizer()


def _kill(proc: subprocess.Popen, fds, flags: mmap.mmap) -> None:
    if proc.poll() is None:
        proc.kill()
        proc.wait()
    for fd in fds:
        os.close(fd)
    flags.close()
