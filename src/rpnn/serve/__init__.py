"""``rpnn serve``: an interactive planning page in the browser, over a JSON API.

The page (``static/``: plain HTML, JavaScript and CSS, no build step) draws a map — a
generated one of any family, an uploaded ``.png`` or Moving AI ``.map`` (with a ``.scen``),
or one drawn with a brush — takes a start and a goal by click, and runs one or two
planners side by side, showing the predicted region, the tree, the path and the exact
optimal path. The API (:mod:`rpnn.serve.app`, documented at ``/docs``) calls the library:
:func:`rpnn.api.plan`, the oracle, the map families and readers, the neural planners'
predictions (the model loads once, through :func:`rpnn.inference.load_predictor`).
Limits are a :class:`ServeConfig`.

Examples
--------
>>> from fastapi.testclient import TestClient
>>> client = TestClient(create_app())
>>> "rrt-star" in [p["name"] for p in client.get("/api/planners").json()]
True
"""

from __future__ import annotations

from rpnn.serve.app import STATIC, asgi_app, create_app
from rpnn.serve.config import ServeConfig
from rpnn.serve.server import background_server, run_server

__all__ = ["STATIC", "ServeConfig", "asgi_app", "background_server", "create_app", "run_server"]
