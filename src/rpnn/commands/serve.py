"""``rpnn serve``: the interactive planning page and its JSON API."""

from __future__ import annotations

import argparse

from rpnn.commands import summary
from rpnn.commands._args import positive_float, positive_int


def add_parser(sub: argparse._SubParsersAction) -> None:
    from rpnn.serve.config import ServeConfig  # a plain dataclass: needs no web framework

    d = ServeConfig()
    p = sub.add_parser(
        "serve",
        help=summary("serve"),
        description=(
            "Serve a page to draw, generate or upload a map, place a start and a goal, and "
            "run one or two planners side by side (region, tree, path, optimal path). The "
            "JSON API is documented at /api. Binds to this machine only by default."
        ),
    )
    p.add_argument("--host", default=d.host, help=f"interface to bind ({d.host})")
    p.add_argument("--port", type=int, default=d.port, help=f"TCP port ({d.port}; 0 = any)")
    p.add_argument(
        "--max-body-bytes",
        type=positive_int,
        default=d.max_body_bytes,
        help=f"largest request body, uploads included ({d.max_body_bytes})",
    )
    p.add_argument(
        "--max-side",
        type=positive_int,
        default=d.max_side,
        help=f"largest map side in cells ({d.max_side})",
    )
    p.add_argument(
        "--max-samples",
        type=positive_int,
        default=d.max_samples,
        help=f"largest sample budget of a run ({d.max_samples})",
    )
    p.add_argument(
        "--max-time",
        type=positive_float,
        default=d.max_time_s,
        help=f"planning time limit of a run in seconds ({d.max_time_s:g})",
    )
    p.add_argument(
        "--timeout",
        type=positive_float,
        default=d.request_timeout_s,
        help=f"answer 503 after this many seconds ({d.request_timeout_s:g})",
    )
    p.add_argument(
        "--workers",
        type=positive_int,
        default=d.workers,
        help=f"requests computed at once ({d.workers})",
    )
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from rpnn.errors import ConfigError

    try:
        from rpnn.serve.config import ServeConfig
        from rpnn.serve.server import run_server
    except ImportError as err:  # the web framework is the optional extra `serve`
        raise ConfigError(
            f"rpnn serve needs {err.name or 'its web framework'}: pip install 'rpnn[serve]'"
        ) from None

    config = ServeConfig(
        host=args.host,
        port=args.port,
        max_body_bytes=args.max_body_bytes,
        max_side=args.max_side,
        max_samples=args.max_samples,
        max_time_s=args.max_time,
        request_timeout_s=args.timeout,
        workers=args.workers,
    )

    def ready(url: str) -> None:
        print(f"rpnn serve: open {url} (API docs: {url}api); Ctrl+C stops", flush=True)

    try:
        run_server(config, on_ready=ready)
    except KeyboardInterrupt:
        pass
    return 0
