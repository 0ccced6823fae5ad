"""``--timeout`` holds against servers that answer slowly on purpose: one that sends its
body a byte at a time, and one that sends the headers and then nothing."""

from __future__ import annotations

import socket
import threading
import time

import pytest

from obtea.cli.main import main
from obtea.errors import BackendError
from obtea.intent.backends import make_backend

MESSAGES = [{"role": "user", "content": "Instruction: bring coffee to table 1"}]
BODY = (b'{"id":"1","object":"chat.completion","created":0,"model":"m","choices":[{"index":0,'
        b'"finish_reason":"stop","message":{"role":"assistant","content":"On_Coffee_Table1"}}]}')


class StallingServer:
    """Reads a request, sends the headers, then the body one byte per ``drip`` seconds (or
    nothing at all for ``drip=None``), for at most ``patience`` seconds."""

    def __init__(self, drip: float | None, patience: float = 30.0):
        self.drip, self.patience = drip, patience
        self.listener = socket.create_server(("127.0.0.1", 0))
        self.url = f"http://127.0.0.1:{self.listener.getsockname()[1]}/v1"
        self.stopped = threading.Event()
        threading.Thread(target=self._serve, daemon=True).start()

    def _serve(self) -> None:
        self.listener.settimeout(0.2)
        while not self.stopped.is_set():
            try:
                client, _ = self.listener.accept()
            except OSError:
                continue
            threading.Thread(target=self._answer, args=(client,), daemon=True).start()

    def _answer(self, client: socket.socket) -> None:
        with client:
            client.recv(65536)
            client.sendall(b"HTTP/1.1 200 OK\r\nContent-Type: application/json\r\n"
                           b"Content-Length: %d\r\n\r\n" % len(BODY))
            until = time.monotonic() + self.patience
            for byte in BODY:
                if self.stopped.is_set() or time.monotonic() > until:
                    return
                if self.drip is None:
                    self.stopped.wait(0.1)
                    continue
                self.stopped.wait(self.drip)
                try:
                    client.sendall(bytes([byte]))
                except OSError:
                    return

    def close(self) -> None:
        self.stopped.set()
        self.listener.close()


@pytest.fixture(params=[0.5, None], ids=["drip", "stall"])
def stalling(request):
    server = StallingServer(request.param)
    yield server
    server.close()


def test_a_slow_server_ends_in_the_timeout_error(stalling) -> None:
    backend = make_backend("openai", base_url=stalling.url, model="m", timeout=1, backoff=0)
    with pytest.raises(BackendError, match=r"no answer from the server at .* within 1 s"):
        backend.complete(MESSAGES)


@pytest.mark.slow
def test_the_cli_reports_a_slow_server_in_one_line(stalling, capsys) -> None:
    code = main(["interpret", "Bring me a coffee at table one", "--backend", "openai", "--base-url", stalling.url,
                 "--model", "m", "--timeout", "2", "--pipeline", "llm"])
    err = capsys.readouterr().err
    assert code == 1 and len(err.splitlines()) == 1 and "within 2 s" in err and "Traceback" not in err
