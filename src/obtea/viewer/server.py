"""Serving one viewer page on the local machine only (127.0.0.1), until interrupted."""

from __future__ import annotations

import logging
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

from ..errors import ObteaError

log = logging.getLogger(__name__)


def make_server(page: str, port: int = 0) -> ThreadingHTTPServer:
    """An HTTP server on 127.0.0.1:``port`` (0: any free port) answering ``/`` with ``page``."""
    body = page.encode("utf-8")

    class Handler(BaseHTTPRequestHandler):
        def do_GET(self) -> None:  # noqa: N802 (the http.server name)
            if self.path.split("?")[0] not in ("/", "/index.html"):
                self.send_error(404)
                return
            self.send_response(200)
            self.send_header("Content-Type", "text/html; charset=utf-8")
            self.send_header("Content-Length", str(len(body)))
            self.send_header("Cache-Control", "no-store")
            self.end_headers()
            self.wfile.write(body)

        def log_message(self, format: str, *args) -> None:  # noqa: A002 (the http.server signature)
            log.debug("viewer: " + format, *args)

    try:
        return ThreadingHTTPServer(("127.0.0.1", port), Handler)
    except OSError as err:
        raise ObteaError(f"cannot serve on 127.0.0.1:{port} ({err.strerror})") from None
