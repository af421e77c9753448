"""The request-body limit, as ASGI middleware around the app."""

from __future__ import annotations

import json

__all__ = ["BodyLimit"]


class BodyLimit:
    """Read each HTTP request body whole, refusing it with 413 beyond ``max_bytes``.

    The body is counted as it arrives (a ``Content-Length`` above the limit is refused
    before reading), then replayed to ``app``, so no handler, form or JSON parser ever
    sees more than ``max_bytes``.

    Parameters
    ----------
    app : ASGI app
    max_bytes : int
    """

    def __init__(self, app, max_bytes: int) -> None:
        self.app = app
        self.max_bytes = max_bytes

    async def __call__(self, scope, receive, send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        declared = dict(scope.get("headers") or ()).get(b"content-length")
        if declared is not None and (not declared.isdigit() or int(declared) > self.max_bytes):
            await self._refuse(send)
            return
        chunks, size = [], 0
        while True:
            message = await receive()
            if message["type"] == "http.disconnect":
                return
            chunk = message.get("body", b"")
            size += len(chunk)
            if size > self.max_bytes:
                await self._refuse(send)
                return
            chunks.append(chunk)
            if not message.get("more_body", False):
                break
        body = b"".join(chunks)
        replayed = False

        async def replay():
            nonlocal replayed
            if replayed:
                return await receive()  # after the body: wait for the disconnect
            replayed = True
            return {"type": "http.request", "body": body, "more_body": False}

        await self.app(scope, replay, send)

    async def _refuse(self, send) -> None:
        detail = (
            f"the request body is larger than this server's limit of {self.max_bytes} bytes "
            "(rpnn serve --max-body-bytes)"
        )
        payload = json.dumps({"error": "TooLarge", "detail": detail}).encode()
        await send({
            "type": "http.response.start", "status": 413,
            "headers": [(b"content-type", b"application/json"),
                        (b"content-length", str(len(payload)).encode())],
        })  # fmt: skip
        await send({"type": "http.response.body", "body": payload})
