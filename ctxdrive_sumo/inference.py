"""One model answering many job processes: requests batched within a few milliseconds.

An :class:`InferenceServer` is one spawned process holding the model (built there by a picklable
``factory``; on the GPU when the factory puts it there), listening on a local socket.  A job
process connects with :func:`connect` (its :class:`ServerAddress` travels in the job setup) and
gets a :class:`RemoteModel`, called like the model: a dict of arrays with a leading batch axis
in, a dict of arrays out.  The server blocks for the first request, then takes every further
request that arrives within ``max_wait_ms`` (or until ``max_batch`` requests are in hand),
concatenates them along the batch axis, runs the model once, and sends each client its own rows.
Clients may come and go: a job process that dies takes only its connection with it, and the
process that replaces it connects anew.  :meth:`InferenceServer.close` ends the server and
returns how many requests it answered in how many forwards.

A job process reaches its handle through :func:`process_model` (set before its agent is built,
:func:`set_process_model`).  The design, and what is not measured, is in docs/parallel.md
("GPU inference for many workers").
"""

from __future__ import annotations

import multiprocessing
import queue
import secrets
import signal
import tempfile
import threading
import time
from dataclasses import dataclass
from multiprocessing.connection import Client, Listener, wait
from pathlib import Path
from typing import Callable, Mapping

import numpy as np

Arrays = Mapping[str, np.ndarray]


@dataclass(frozen=True)
class ServerAddress:
    """Where a server listens (a Unix socket path) and the key its clients prove they hold."""

    path: str
    authkey: bytes


class RemoteModel:
    """A client's connection to the server's model."""

    def __init__(self, conn):
        self.conn = conn
        self.last_batch_size = 0  # how many rows the server's forward held, this request's included

    def __call__(self, inputs: Arrays) -> dict[str, np.ndarray]:
        self.conn.send({k: np.asarray(v) for k, v in inputs.items()})
        outputs, self.last_batch_size = self.conn.recv()
        return outputs

    def close(self) -> None:
        self.conn.close()


def connect(address: ServerAddress) -> RemoteModel:
    """A new client of the server at ``address``."""
    return RemoteModel(Client(address.path, family="AF_UNIX", authkey=address.authkey))


_PROCESS_MODEL: RemoteModel | None = None


def set_process_model(remote: RemoteModel | None) -> None:
    """Make ``remote`` this job process's shared model (called before the agent is built)."""
    global _PROCESS_MODEL
    _PROCESS_MODEL = remote


def process_model() -> RemoteModel | None:
    """The shared model of this job process, or None (the agent builds its own)."""
    return _PROCESS_MODEL


def _take(conn, requests: list, clients: list) -> None:
    try:
        requests.append((conn, conn.recv()))
    except Exception:  # the client closed its end, or died mid-message: drop the connection
        clients.remove(conn)
        conn.close()


def _answer(model: Callable[[Arrays], Arrays], requests: list) -> None:
    sizes = [len(next(iter(r.values()))) for _, r in requests]
    batch = {k: np.concatenate([r[k] for _, r in requests]) for k in requests[0][1]}
    outputs = {k: np.asarray(v) for k, v in model(batch).items()}
    start = 0
    for (conn, _), n in zip(requests, sizes):
        try:
            conn.send(({k: v[start:start + n] for k, v in outputs.items()}, sum(sizes)))
        except OSError:  # a client gone since it asked: its answer is dropped
            pass
        start += n


def _gather(control, wake, arrived: queue.SimpleQueue, clients: list, max_wait_ms: float,
            max_batch: int) -> tuple[list, bool]:
    """One batch of requests (possibly empty), taking in new clients meanwhile; True once told to stop."""
    requests: list = []
    deadline = None
    while len(requests) < max_batch:
        waiting = [c for c in clients if all(c is not r for r, _ in requests)]
        timeout = None if deadline is None else deadline - time.perf_counter()
        if timeout is not None and timeout <= 0:
            break
        ready = wait([control, wake, *waiting], timeout=timeout)
        if not ready:
            break
        for obj in ready:
            if obj is control:
                return requests, True
            if obj is wake:
                wake.recv()
                clients.append(arrived.get())
            else:
                _take(obj, requests, clients)
        if requests and deadline is None:
            deadline = time.perf_counter() + max_wait_ms / 1e3
    return requests, False


def _accept_forever(listener: Listener, arrived: queue.SimpleQueue, wake) -> None:
    """The server's accepting thread: each new client goes into ``arrived``, with a note on ``wake``."""
    while True:
        try:
            conn = listener.accept()
        except OSError:  # the listener closed
            return
        except Exception:  # a client that failed the handshake
            continue
        arrived.put(conn)
        wake.send(None)


def serve(factory: Callable[[], Callable[[Arrays], Arrays]], address: ServerAddress, control, ready,
          max_wait_ms: float, max_batch: int) -> None:
    """The server process: build the model, listen, answer batches until ``control`` says stop;
    then send (requests, forwards) on ``control``.  A factory that raises is reported on ``ready``
    (its one-line text instead of True), and the process ends."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the driver ends it
    try:
        model = factory()
    except Exception as exc:
        ready.send(f"{type(exc).__name__}: {exc}")
        return
    clients: list = []
    arrived: queue.SimpleQueue = queue.SimpleQueue()
    wake, wake_end = multiprocessing.Pipe(duplex=False)
    answered = forwards = 0
    listener = Listener(address.path, family="AF_UNIX", authkey=address.authkey)
    threading.Thread(target=_accept_forever, args=(listener, arrived, wake_end), daemon=True).start()
    ready.send(True)
    ready.close()
    stop = False
    while not stop:
        requests, stop = _gather(control, wake, arrived, clients, max_wait_ms, max_batch)
        if requests:
            _answer(model, requests)
            answered, forwards = answered + len(requests), forwards + 1
    for conn in clients:
        conn.close()
    try:
        control.send((answered, forwards))
    except OSError:
        pass


class InferenceServer:
    """Start the server process; job processes reach it at ``address``.

    ``max_batch``: the most requests in one forward (default: no limit but the window)."""

    def __init__(self, factory: Callable[[], Callable[[Arrays], Arrays]], max_wait_ms: float = 3.0,
                 max_batch: int = 1 << 30, start_timeout_s: float = 300.0):
        ctx = multiprocessing.get_context("spawn")
        self._dir = tempfile.TemporaryDirectory(prefix="ctxdrive_inference_")
        self.address = ServerAddress(str(Path(self._dir.name) / "socket"), secrets.token_bytes(16))
        self._control, server_control = ctx.Pipe()
        ready, server_ready = ctx.Pipe(duplex=False)
        self.process = ctx.Process(target=serve, daemon=True,
                                   args=(factory, self.address, server_control, server_ready, max_wait_ms, max_batch))
        self.process.start()
        server_control.close()
        server_ready.close()
        self.requests = self.forwards = 0  # what it answered, known once it has ended
        started = _recv_or_none(ready) if ready.poll(start_timeout_s) else None
        if started is not True:
            code = self.close()
            raise RuntimeError(f"the shared model did not start: {started or f'exit code {code}'}")

    def close(self, timeout_s: float = 60.0) -> int | None:
        """Stop the server and wait for it (then terminate it); returns its exit code and fills in
        ``requests`` and ``forwards``."""
        try:
            self._control.send("stop")
            if self._control.poll(timeout_s):
                self.requests, self.forwards = self._control.recv()
        except (OSError, EOFError):  # it had died
            pass
        self.process.join(timeout_s)
        if self.process.is_alive():
            self.process.terminate()
            self.process.join()
        self._dir.cleanup()
        return self.process.exitcode


def _recv_or_none(conn):
    try:
        return conn.recv()
    except (EOFError, OSError):
        return None
