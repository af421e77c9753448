"""Limits of ``rpnn serve``: one frozen config, set from the command line."""

from __future__ import annotations

from dataclasses import dataclass

from rpnn.errors import ConfigError

__all__ = ["ServeConfig"]


@dataclass(frozen=True)
class ServeConfig:
    """Where the server listens and what one request may ask for.

    Parameters
    ----------
    host : str
        Interface to bind (``127.0.0.1``: this machine only).
    port : int
        TCP port (0 = any free port).
    max_body_bytes : int
        Largest request body (an upload, a JSON map); larger ones get 413.
    max_side : int
        Largest map side in cells, for generated, uploaded and drawn maps.
    max_samples : int
        Largest sample budget of one run.
    max_time_s : float
        Planning time limit of one run (a request's own limit may only be lower).
    request_timeout_s : float
        A request still computing after this long is answered 503 (its thread runs on to
        its end); above ``max_time_s``, since the oracle and the set-up come on top.
    workers : int
        Requests computed at once, off the event loop; more wait their turn.
    """

    host: str = "127.0.0.1"
    port: int = 8000
    max_body_bytes: int = 8 * 1024 * 1024
    max_side: int = 2048
    max_samples: int = 50_000
    max_time_s: float = 30.0
    request_timeout_s: float = 70.0
    workers: int = 4

    def __post_init__(self) -> None:
        if not 0 <= self.port <= 65535:
            raise ConfigError(f"--port must be in 0..65535, got {self.port}")
        for name in ("max_body_bytes", "max_side", "max_samples", "workers"):
            if getattr(self, name) < 1:
                flag = "--" + name.replace("_", "-")
                raise ConfigError(f"{flag} must be a positive integer, got {getattr(self, name)}")
        if self.max_side < 32:
            raise ConfigError(f"--max-side must be at least 32 cells, got {self.max_side}")
        for name, flag in (("max_time_s", "--max-time"), ("request_timeout_s", "--timeout")):
            if not getattr(self, name) > 0:
                raise ConfigError(f"{flag} must be a positive number, got {getattr(self, name)}")

    def limits(self) -> dict:
        """The limits as the page reads them (``GET /api/limits``)."""
        return {
            "max_body_bytes": self.max_body_bytes,
            "max_side": self.max_side,
            "max_samples": self.max_samples,
            "max_time_s": self.max_time_s,
            "request_timeout_s": self.request_timeout_s,
        }
