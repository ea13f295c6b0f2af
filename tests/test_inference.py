"""The inference server: one model answering three job processes, with requests batched, gives
each process the answers the model gives it alone (CPU); a client killed mid-request leaves the
others and its replacement served."""

from __future__ import annotations

import multiprocessing
import os
import signal

import numpy as np
import pytest

from ctxdrive_sumo.inference import InferenceServer, connect

REQUESTS = 12


class SmallNet:
    """A seeded conv net over a camera-like image and a speed, in inference mode on the CPU."""

    def __init__(self):
        import torch
        torch.manual_seed(0)
        torch.set_num_threads(1)
        self.torch = torch
        self.net = torch.nn.Sequential(torch.nn.Conv2d(3, 8, 5, stride=2), torch.nn.ReLU(),
                                       torch.nn.AdaptiveAvgPool2d(4), torch.nn.Flatten()).eval()
        self.head = torch.nn.Linear(8 * 16 + 1, 4).eval()

    def __call__(self, inputs):
        torch = self.torch
        with torch.inference_mode():
            image, speed = torch.from_numpy(inputs["image"]), torch.from_numpy(inputs["speed"])
            out = self.head(torch.cat([self.net(image), speed[:, None]], dim=1))
        return {"waypoints": out.numpy(), "speed": inputs["speed"] * 2}


def requests(seed: int) -> list[dict]:
    rng = np.random.default_rng(seed)
    return [{"image": rng.random((1, 3, 32, 64), dtype=np.float32), "speed": rng.random(1, dtype=np.float32)}
            for _ in range(REQUESTS)]


def client(address, seed: int, out) -> None:
    """A job process: its requests one after another, each answer with the batch it rode in."""
    remote = connect(address)
    answers = []
    for request in requests(seed):
        answers.append((remote(request), remote.last_batch_size))
    remote.close()
    out.send(answers)
    out.close()


def test_batched_answers_equal_per_process_answers():
    pytest.importorskip("torch")
    server = InferenceServer(SmallNet, max_wait_ms=20.0)
    ctx = multiprocessing.get_context("spawn")
    pipes = [ctx.Pipe() for _ in range(3)]
    procs = [ctx.Process(target=client, args=(server.address, seed, there)) for seed, (_, there) in enumerate(pipes)]
    for p in procs:
        p.start()
    results = [here.recv() for here, _ in pipes]
    for p in procs:
        p.join(30)
    assert server.close() == 0
    assert server.requests == 3 * REQUESTS and server.forwards < server.requests
    model = SmallNet()
    batch_sizes = []
    for seed, answers in enumerate(results):
        assert len(answers) == REQUESTS
        for request, (answer, batch_size) in zip(requests(seed), answers):
            alone = model(request)
            np.testing.assert_allclose(answer["waypoints"], alone["waypoints"], rtol=1e-5, atol=1e-6)
            np.testing.assert_array_equal(answer["speed"], alone["speed"])  # rows go back to their sender
            batch_sizes.append(batch_size)
    assert max(batch_sizes) > 1  # requests of different processes did share a forward


def sends_forever(address) -> None:
    """A job process that asks and asks, until it is killed."""
    remote = connect(address)
    request = requests(7)[0]
    while True:
        remote(request)


def test_a_client_killed_mid_request_leaves_the_server_answering():
    pytest.importorskip("torch")
    server = InferenceServer(SmallNet, max_wait_ms=5.0)
    ctx = multiprocessing.get_context("spawn")
    doomed = ctx.Process(target=sends_forever, args=(server.address,))
    doomed.start()
    first = connect(server.address)
    for request in requests(1)[:3]:  # served beside the doomed client
        first(request)
    os.kill(doomed.pid, signal.SIGKILL)
    doomed.join()
    here, there = ctx.Pipe()
    replacement = ctx.Process(target=client, args=(server.address, 2, there))
    replacement.start()
    answers = here.recv()
    replacement.join(30)
    first.close()
    assert server.close() == 0
    model = SmallNet()
    for request, (answer, _) in zip(requests(2), answers):
        np.testing.assert_allclose(answer["waypoints"], model(request)["waypoints"], rtol=1e-5, atol=1e-6)
