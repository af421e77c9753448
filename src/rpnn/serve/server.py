"""Running the app with uvicorn: in the foreground (``rpnn serve``) or in a thread (tests,
benchmarks)."""

from __future__ import annotations

import contextlib
import socket
import threading
import time
from collections.abc import Callable, Iterator

import uvicorn

from rpnn.errors import ConfigError
from rpnn.serve.app import asgi_app
from rpnn.serve.config import ServeConfig

__all__ = ["background_server", "run_server"]


def _bind(config: ServeConfig) -> socket.socket:
    family = socket.AF_INET6 if ":" in config.host else socket.AF_INET
    sock = socket.socket(family, socket.SOCK_STREAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    try:
        sock.bind((config.host, config.port))
        sock.listen(128)  # connections queue from now on, before uvicorn accepts them
    except OSError as err:
        sock.close()
        raise ConfigError(
            f"cannot listen on {config.host}:{config.port} ({err.strerror or err}); "
            "choose another --port or --host"
        ) from None
    return sock


def _url(sock: socket.socket) -> str:
    host, port = sock.getsockname()[:2]
    return f"http://[{host}]:{port}/" if ":" in host else f"http://{host}:{port}/"


def _server(config: ServeConfig) -> uvicorn.Server:
    return uvicorn.Server(
        uvicorn.Config(asgi_app(config), log_level="warning", access_log=False, lifespan="off")
    )


def run_server(config: ServeConfig, on_ready: Callable[[str], None] | None = None) -> None:
    """Serve until interrupted.

    Parameters
    ----------
    config : ServeConfig
    on_ready : callable, optional
        Called with the page's URL once the socket listens (``rpnn serve`` prints it).

    Raises
    ------
    ConfigError
        If the address cannot be bound.
    """
    sock = _bind(config)
    if on_ready is not None:
        on_ready(_url(sock))
    _server(config).run(sockets=[sock])


@contextlib.contextmanager
def background_server(config: ServeConfig | None = None) -> Iterator[str]:
    """A server in a daemon thread for the ``with`` block; yields its URL.

    ``config.port`` 0 (the default here) binds any free port.
    """
    config = config or ServeConfig(port=0)
    sock = _bind(config)
    server = _server(config)
    thread = threading.Thread(target=server.run, kwargs={"sockets": [sock]}, daemon=True)
    thread.start()
    deadline = time.monotonic() + 30.0
    while not server.started and thread.is_alive() and time.monotonic() < deadline:
        time.sleep(0.01)
    if not server.started:
        raise RuntimeError("the background server did not start")
    try:
        yield _url(sock)
    finally:
        server.should_exit = True
        thread.join(timeout=10.0)
        sock.close()
