"""``rpnn serve``: an interactive planning page in the browser, over a JSON API.

The page (``static/``: plain HTML, JavaScript and CSS, no build step) draws a map — a
generated one of any family, an uploaded ``.png`` or Moving AI ``.map`` (with a ``.scen``),
or one drawn with a brush — takes a start and a goal by click (for a car-like robot,
poses: press at the position, drag towards the heading), and runs one or two planners
side by side, showing the predicted region, the tree, the path (a car's with its
footprint along it) and the exact optimal path. The API (:mod:`rpnn.serve.app`,
documented at ``/api``) calls the library: :func:`rpnn.api.plan`, the oracle, the map
families and readers, the neural planners' predictions (the model loads once, through
:func:`rpnn.inference.load_predictor`). Limits are a :class:`ServeConfig`.

Examples
--------
>>> from fastapi.testclient import TestClient
>>> from rpnn.serve import create_app
>>> client = TestClient(create_app())
>>> "rrt-star" in [p["name"] for p in client.get("/api/planners").json()]
True
"""

from __future__ import annotations

import importlib

__all__ = ["STATIC", "ServeConfig", "asgi_app", "background_server", "create_app", "run_server"]

# name -> module. Loaded on first use: the package itself imports nothing, so
# `rpnn serve --help` (which reads ServeConfig's defaults) works without the `serve` extra.
_LAZY = {
    "STATIC": "rpnn.serve.app",
    "asgi_app": "rpnn.serve.app",
    "create_app": "rpnn.serve.app",
    "ServeConfig": "rpnn.serve.config",
    "background_server": "rpnn.serve.server",
    "run_server": "rpnn.serve.server",
}


def __getattr__(name: str):
    if name not in _LAZY:
        raise AttributeError(f"module 'rpnn.serve' has no attribute {name!r}")
    return getattr(importlib.import_module(_LAZY[name]), name)


def __dir__() -> list[str]:
    return sorted([*globals(), *__all__])
