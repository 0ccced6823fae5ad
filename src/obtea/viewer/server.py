"""Serving one viewer page on the local machine only (127.0.0.1), until interrupted.

Only requests addressed to this machine by name (``Host: 127.0.0.1:PORT`` or
``localhost:PORT``) are answered: a web page elsewhere whose name is made to resolve to
127.0.0.1 (DNS rebinding) gets 421 and never the page. A client that goes away in the
middle of an answer is no error.
"""

from __future__ import annotations

import logging
import sys
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

from ..errors import ObteaError

log = logging.getLogger(__name__)

#: The host names the page is served under (with or without the port).
LOCAL_HOSTS = ("127.0.0.1", "localhost")


def make_server(page: str, port: int = 0) -> ThreadingHTTPServer:
    """An HTTP server on 127.0.0.1:``port`` (0: any free port) answering ``/`` with ``page``."""
    body = page.encode("utf-8")

    class Handler(BaseHTTPRequestHandler):
        def do_GET(self) -> None:  # noqa: N802 (the http.server name)
            if not self._local_host():
                self.send_error(421, "Misdirected Request", "this server answers 127.0.0.1 and localhost only")
                return
            if self.path.split("?")[0] not in ("/", "/index.html"):
                self.send_error(404)
                return
            self.send_response(200)
            self.send_header("Content-Type", "text/html; charset=utf-8")
            self.send_header("Content-Length", str(len(body)))
            self.send_header("Cache-Control", "no-store")
            self.end_headers()
            self.wfile.write(body)

        def _local_host(self) -> bool:
            host = (self.headers.get("Host") or "").strip().lower()
            port = str(self.server.server_address[1])
            return any(host in (name, f"{name}:{port}") for name in LOCAL_HOSTS)

        def log_message(self, format: str, *args) -> None:  # noqa: A002 (the http.server signature)
            log.debug("viewer: " + format, *args)

    try:
        return _PageServer(("127.0.0.1", port), Handler)
    except OSError as err:
        raise ObteaError(f"cannot serve on 127.0.0.1:{port} ({err.strerror})") from None


class _PageServer(ThreadingHTTPServer):
    """A server whose client hanging up mid-answer is a debug message, not a traceback."""

    daemon_threads = True

    def handle_error(self, request, client_address) -> None:
        error = sys.exc_info()[1]
        if isinstance(error, ConnectionError):  # BrokenPipeError, ConnectionResetError, ...
            log.debug("viewer: %s went away (%s)", client_address[0], error)
            return
        log.warning("viewer: a request from %s failed: %s", client_address[0], error)
