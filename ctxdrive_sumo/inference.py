"""One model answering many job processes: requests batched within a few milliseconds.

An :class:`InferenceServer` is one spawned process holding the model (built there by a picklable
``factory``; on the GPU when the factory puts it there).  Each client (a job process) holds a
:class:`RemoteModel`, called like the model: a dict of arrays with a leading batch axis in, a
dict of arrays out.  The server blocks for the first request, then takes every further request
that arrives within ``max_wait_ms`` (or until ``max_batch`` requests are in hand), concatenates
them along the batch axis, runs the model once, and sends each client its own rows.  It ends
when every client has closed its end.  The design, and what is not measured, is in
docs/parallel.md ("GPU inference for many workers").
"""

from __future__ import annotations

import multiprocessing
import signal
import time
from multiprocessing.connection import wait
from typing import Any, Callable, Mapping

import numpy as np

Arrays = Mapping[str, np.ndarray]


class RemoteModel:
    """A client's handle on the server's model (picklable: hand it to a job process)."""

    def __init__(self, conn):
        self.conn = conn
        self.last_batch_size = 0  # how many rows the server's forward held, this request's included

    def __call__(self, inputs: Arrays) -> dict[str, np.ndarray]:
        self.conn.send({k: np.asarray(v) for k, v in inputs.items()})
        outputs, self.last_batch_size = self.conn.recv()
        return outputs

    def close(self) -> None:
        self.conn.close()


def _take(conn, requests: list, open_conns: list) -> None:
    try:
        requests.append((conn, conn.recv()))
    except (EOFError, OSError):  # the client closed its end
        open_conns.remove(conn)


def _answer(model: Callable[[Arrays], Arrays], requests: list) -> None:
    sizes = [len(next(iter(r.values()))) for _, r in requests]
    batch = {k: np.concatenate([r[k] for _, r in requests]) for k in requests[0][1]}
    outputs = {k: np.asarray(v) for k, v in model(batch).items()}
    start = 0
    for (conn, _), n in zip(requests, sizes):
        try:
            conn.send(({k: v[start:start + n] for k, v in outputs.items()}, sum(sizes)))
        except (BrokenPipeError, OSError):  # a client gone since it asked: its answer is dropped
            pass
        start += n


def serve(factory: Callable[[], Callable[[Arrays], Arrays]], conns: list, max_wait_ms: float,
          max_batch: int) -> None:
    """The server process: build the model, then answer batches until every client is gone."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the driver ends it
    model = factory()
    open_conns = list(conns)
    while open_conns:
        requests: list = []
        for conn in wait(open_conns):
            _take(conn, requests, open_conns)
        deadline = time.perf_counter() + max_wait_ms / 1e3
        while len(requests) < max_batch and open_conns:
            waiting = [c for c in open_conns if all(c is not r for r, _ in requests)]
            remaining = deadline - time.perf_counter()
            if not waiting or remaining <= 0:
                break
            for conn in wait(waiting, timeout=remaining):
                _take(conn, requests, open_conns)
        if requests:
            _answer(model, requests)


class InferenceServer:
    """Start the server process for ``clients`` clients; ``remotes`` are their handles."""

    def __init__(self, factory: Callable[[], Callable[[Arrays], Arrays]], clients: int,
                 max_wait_ms: float = 3.0, max_batch: int | None = None):
        ctx = multiprocessing.get_context("spawn")
        pairs = [ctx.Pipe() for _ in range(clients)]
        self.process = ctx.Process(target=serve, daemon=True,
                                   args=(factory, [s for _, s in pairs], max_wait_ms, max_batch or clients))
        self.process.start()
        for _, server_end in pairs:
            server_end.close()
        self.remotes = [RemoteModel(client_end) for client_end, _ in pairs]

    def close(self, timeout_s: float = 60.0) -> Any:
        """Close this process's client ends and wait for the server to end (then terminate it)."""
        for remote in self.remotes:
            remote.close()
        self.process.join(timeout_s)
        if self.process.is_alive():
            self.process.terminate()
            self.process.join()
        return self.process.exitcode
