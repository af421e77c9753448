"""The ASGI app of ``rpnn serve``: the page (static files of this package) and the JSON
API, documented at ``/docs`` (OpenAPI).

Every computation runs in a worker thread (at most ``config.workers`` at once), so the
event loop keeps answering; a request body is read whole before the app sees it and
refused with 413 beyond ``config.max_body_bytes``. Bad input is answered 400 with the
:class:`rpnn.errors.RpnnError`'s message (``{"error": type, "detail": message}``), a
body that does not fit the schema 422; any other failure 500 with no traceback (it is
logged here).
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from functools import partial
from importlib.resources import files
from typing import Annotated

import anyio
from fastapi import FastAPI, File, Form, Request, UploadFile
from fastapi.exceptions import RequestValidationError
from fastapi.responses import FileResponse, JSONResponse, Response
from fastapi.staticfiles import StaticFiles
from starlette.exceptions import HTTPException

from rpnn.errors import RpnnError
from rpnn.serve import handlers
from rpnn.serve.config import ServeConfig
from rpnn.serve.limits import BodyLimit
from rpnn.serve.schemas import GenerateIn, OracleIn, PlanIn, PredictIn, ProblemIn
from rpnn.version import __version__

logger = logging.getLogger(__name__)

__all__ = ["STATIC", "asgi_app", "create_app"]

#: The page's files, inside the installed package.
STATIC = files("rpnn.serve") / "static"


class _Busy(Exception):
    """A request still computing after the config's timeout."""


def create_app(config: ServeConfig | None = None) -> FastAPI:
    """The app: ``GET /`` (the page), ``/static/*``, and the API under ``/api``.

    Parameters
    ----------
    config : ServeConfig, optional
        Limits (defaults: :class:`ServeConfig`).

    Returns
    -------
    fastapi.FastAPI
        Without the body limit: :func:`asgi_app` adds it, and is what
        :func:`rpnn.serve.run_server` runs.
    """
    config = config or ServeConfig()
    app = FastAPI(title="rpnn", version=__version__, description="Plan paths in the browser.")
    limiter = anyio.CapacityLimiter(config.workers)

    async def offload(fn: Callable, *args):
        with anyio.move_on_after(config.request_timeout_s):
            return await anyio.to_thread.run_sync(
                partial(fn, *args), limiter=limiter, abandon_on_cancel=True
            )
        raise _Busy

    _add_error_handlers(app, config)
    _add_api(app, config, offload)
    static = str(STATIC)
    app.mount("/static", StaticFiles(directory=static, follow_symlink=False), name="static")

    @app.get("/", include_in_schema=False)
    async def index() -> FileResponse:
        return FileResponse(str(STATIC / "index.html"), media_type="text/html")

    return app


def asgi_app(config: ServeConfig | None = None) -> BodyLimit:
    """:func:`create_app` behind :class:`~rpnn.serve.limits.BodyLimit` (413 beyond
    ``config.max_body_bytes``): what the server runs, with any ASGI server."""
    config = config or ServeConfig()
    return BodyLimit(create_app(config), config.max_body_bytes)


def _add_api(app: FastAPI, config: ServeConfig, offload) -> None:
    @app.get("/api/planners", summary="every planner of the registry")
    async def planners() -> list[dict]:
        return handlers.planners()

    @app.get("/api/families", summary="every map family of the registry")
    async def families() -> list[str]:
        return handlers.families()

    @app.get("/api/limits", summary="this server's limits")
    async def limits() -> dict:
        return config.limits()

    @app.post("/api/maps/generate", summary="a generated map with a sampled start and goal")
    async def generate(body: GenerateIn) -> dict:
        return await offload(handlers.generate, body, config)

    @app.post("/api/maps/upload", summary="read a .png or Moving AI .map (+ .scen, index)")
    async def upload(
        map: Annotated[UploadFile, File(description=".png or .map")],
        scen: Annotated[UploadFile | None, File(description="Moving AI .scen")] = None,
        index: Annotated[int | None, Form(ge=0, le=10**9)] = None,
    ) -> dict:
        map_data = await map.read()
        scen_data = None if scen is None else await scen.read()
        scen_name = None if scen is None else scen.filename
        return await offload(handlers.upload, map.filename, map_data, scen_name, scen_data,
                             index, config)  # fmt: skip

    @app.post("/api/oracle", summary="the exact optimal path (c*)")
    async def oracle(body: OracleIn) -> dict:
        return await offload(handlers.oracle, body, config)

    @app.post("/api/plan", summary="run one planner on one problem")
    async def plan(body: PlanIn) -> dict:
        return await offload(handlers.plan_run, body, config)

    @app.post("/api/predict", summary="region probabilities of a neural planner's model")
    async def predict(body: PredictIn) -> dict:
        return await offload(handlers.predict, body, config)

    @app.post(
        "/api/problem.png",
        summary="the problem as an RGB problem PNG (readable by the upload and rpnn plan)",
        response_class=Response,
    )
    async def problem_png(body: ProblemIn) -> Response:
        data = await offload(handlers.problem_png, body, config)
        return Response(data, media_type="image/png")


def _error(status: int, kind: str, detail: str) -> JSONResponse:
    return JSONResponse({"error": kind, "detail": detail}, status_code=status)


def _add_error_handlers(app: FastAPI, config: ServeConfig) -> None:
    @app.exception_handler(RpnnError)
    async def bad_input(request: Request, exc: RpnnError) -> JSONResponse:
        return _error(400, type(exc).__name__, str(exc))

    @app.exception_handler(RequestValidationError)
    async def bad_body(request: Request, exc: RequestValidationError) -> JSONResponse:
        parts = []
        for err in exc.errors()[:5]:  # never echo the (possibly huge) input back
            where = ".".join(str(p) for p in err.get("loc", ()) if p != "body") or "body"
            parts.append(f"{where}: {err.get('msg', 'invalid')}")
        return _error(422, "ValidationError", "; ".join(parts))

    @app.exception_handler(HTTPException)
    async def http_error(request: Request, exc: HTTPException) -> JSONResponse:
        return _error(exc.status_code, "HTTPError", str(exc.detail))

    @app.exception_handler(_Busy)
    async def busy(request: Request, exc: _Busy) -> JSONResponse:
        return _error(
            503, "Timeout",
            f"the request took longer than {config.request_timeout_s:g} s; use a smaller "
            "map or budget",
        )  # fmt: skip

    @app.exception_handler(Exception)
    async def failure(request: Request, exc: Exception) -> JSONResponse:
        logger.exception("%s %s failed", request.method, request.url.path)
        return _error(500, "InternalError", "the server failed on this request (see its log)")
