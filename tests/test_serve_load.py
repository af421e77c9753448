"""``rpnn serve`` over a real socket on 127.0.0.1: concurrent plan requests all answered
correctly (none lost, each equal to the library's result for its seed), and the event
loop answers while every worker computes."""

from __future__ import annotations

import http.client
import json
import re
import socket
import subprocess
import sys
import threading
from urllib.parse import urlsplit

import numpy as np
import pytest

import rpnn
from rpnn.api import PlanSettings
from rpnn.guided import Guidance
from rpnn.maps import GridMap, PlanningProblem
from rpnn.maps.families import FAMILIES
from rpnn.oracle import shortest_path
from rpnn.serve import ServeConfig, background_server
from rpnn.serve import handlers as serve_handlers
from rpnn.serve.codec import encode_map
from rpnn.serve.load import post_all

CONCURRENT = 16


def wall_problem() -> PlanningProblem:
    occ = np.zeros((64, 64), dtype=bool)
    occ[:56, 32] = True
    return PlanningProblem(GridMap(occ), (10.5, 5.5), (53.5, 5.5))


def _get(url: str, path: str) -> tuple[int, object]:
    parts = urlsplit(url)
    conn = http.client.HTTPConnection(parts.hostname, parts.port, timeout=30)
    try:
        conn.request("GET", path)
        response = conn.getresponse()
        return response.status, json.loads(response.read())
    finally:
        conn.close()


def test_concurrent_plans_are_all_answered_correctly():
    problem = wall_problem()
    c_star = shortest_path(problem).cost
    shared = {
        "map": encode_map(problem.map),
        "start": list(problem.start_xy),
        "goal": list(problem.goal_xy),
    }
    runs = [("rrt-star" if i % 4 else "rpnn-rrt-star", i % 5) for i in range(CONCURRENT)]
    bodies = [
        {
            "problem": shared,
            "planner": name,
            "seed": seed,
            "max_samples": 1500,
            "c_star": c_star,
            "tree": False,
            "guidance": "sync",  # a seed's run is the same run only synchronously
        }
        for name, seed in runs
    ]
    sync = PlanSettings(c_star=c_star, guidance=Guidance(mode="sync"))
    expected = {
        run: rpnn.plan(problem, run[0], seed=run[1], max_samples=1500, settings=sync)
        for run in set(runs)
    }
    with background_server(ServeConfig(port=0, workers=4)) as url:
        replies = post_all(url, "/api/plan", bodies, concurrency=CONCURRENT)
    assert [r.status for r in replies] == [200] * CONCURRENT, [r.body for r in replies]
    for (name, seed), reply in zip(runs, replies):
        want = expected[name, seed]
        assert (reply.body["planner"], reply.body["seed"]) == (name, seed)
        assert reply.body["cost"] == want.cost and reply.body["samples"] == want.samples
        assert reply.body["path"] == want.path_xy.tolist()


def test_the_event_loop_answers_while_every_worker_computes(monkeypatch):
    release, entered = threading.Event(), threading.Event()

    def blocked(body, config):
        entered.set()
        assert release.wait(30)
        return {"cost": 1.0}

    monkeypatch.setattr(serve_handlers, "oracle", blocked)
    problem = wall_problem()
    body = {"problem": {"map": encode_map(problem.map), "start": [10.5, 5.5], "goal": [53.5, 5.5]}}
    with background_server(ServeConfig(port=0, workers=1)) as url:
        replies: list = []
        worker = threading.Thread(
            target=lambda: replies.extend(post_all(url, "/api/oracle", [body], 1))
        )
        worker.start()
        assert entered.wait(30)
        status, families = _get(url, "/api/families")  # the only worker is busy
        release.set()
        worker.join(30)
    assert status == 200 and families
    assert replies[0].status == 200 and replies[0].body == {"cost": 1.0}


def test_rpnn_serve_prints_its_url_and_serves():
    proc = subprocess.Popen(
        [sys.executable, "-m", "rpnn.cli", "serve", "--port", "0"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )  # fmt: skip
    try:
        line = proc.stdout.readline()
        match = re.search(r"open (http://127\.0\.0\.1:\d+/)", line)
        assert match, line + proc.stderr.read()
        status, families = _get(match.group(1), "/api/families")
        assert status == 200 and families == list(FAMILIES)
    finally:
        proc.terminate()
        proc.wait(timeout=30)


def test_a_busy_port_is_a_config_error():
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen(1)
        config = ServeConfig(port=taken.getsockname()[1])
        with pytest.raises(rpnn.RpnnError, match="choose another --port"):
            with background_server(config):
                pass
