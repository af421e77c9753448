"""A small load generator for the API: many JSON requests, a bounded number at once
(the load test of the test suite and ``benchmarks/bench_serve.py``). Standard library
only: one ``http.client`` connection per request."""

from __future__ import annotations

import http.client
import json
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from urllib.parse import urlsplit

__all__ = ["Reply", "post_all"]


@dataclass(frozen=True)
class Reply:
    """One answer: HTTP ``status``, the decoded JSON ``body``, and the request's
    wall-clock ``seconds`` (connect to last byte)."""

    status: int
    body: object
    seconds: float


def _post(url: str, path: str, body: dict, timeout: float) -> Reply:
    parts = urlsplit(url)
    t0 = time.perf_counter()
    conn = http.client.HTTPConnection(parts.hostname, parts.port, timeout=timeout)
    try:
        conn.request("POST", path, json.dumps(body), {"content-type": "application/json"})
        response = conn.getresponse()
        data = response.read()
    finally:
        conn.close()
    return Reply(response.status, json.loads(data), time.perf_counter() - t0)


def post_all(
    url: str, path: str, bodies: list[dict], concurrency: int, timeout: float = 120.0
) -> list[Reply]:
    """POST every body to ``url + path``, ``concurrency`` at a time.

    Parameters
    ----------
    url : str
        The server's root, e.g. ``http://127.0.0.1:8000/``.
    path : str
        E.g. ``/api/plan``.
    bodies : list of dict
        JSON bodies.
    concurrency : int
        Requests in flight at once.
    timeout : float
        Socket timeout of each request in seconds.

    Returns
    -------
    list of Reply
        In the order of ``bodies``.
    """
    with ThreadPoolExecutor(max_workers=concurrency) as pool:
        return list(pool.map(lambda b: _post(url, path, b, timeout), bodies))
