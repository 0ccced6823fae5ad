"""The OpenAI-compatible backend does not trust what a server sends back: bodies that are not
the API's JSON are "malformed response" errors, long answers are cut, and ``--timeout`` bounds
one answer, retries included (issue: hardening, item 10)."""

from __future__ import annotations

import json
import threading
import time
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

import pytest

from obtea.cli.main import main
from obtea.errors import BackendError
from obtea.intent.backends import make_backend
from obtea.intent.backends.base import MAX_ANSWER_CHARS

MESSAGES = [{"role": "user", "content": "Instruction: bring coffee to table 1"}]


class RawServer:
    """Answers every POST with the queued (status, content type, body bytes, delay) reply."""

    def __init__(self):
        self.replies: list[tuple[int, str, bytes, float]] = []
        self.requests = 0
        server = self

        class Handler(BaseHTTPRequestHandler):
            def do_POST(self):  # noqa: N802 (http.server's naming)
                self.rfile.read(int(self.headers["Content-Length"]))
                server.requests += 1
                status, kind, body, delay = server.replies.pop(0) if server.replies else server.default
                time.sleep(delay)
                try:
                    self.send_response(status)
                    self.send_header("Content-Type", kind)
                    self.send_header("Content-Length", str(len(body)))
                    self.end_headers()
                    self.wfile.write(body)
                except (BrokenPipeError, ConnectionResetError):
                    pass  # the client gave up first

            def log_message(self, *args):
                pass

        self.default = (200, "application/json", chat("On_Coffee_Table1"), 0.0)
        self.httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.httpd.daemon_threads = True
        self.url = f"http://127.0.0.1:{self.httpd.server_address[1]}/v1"
        threading.Thread(target=self.httpd.serve_forever, args=(0.05,), daemon=True).start()

    def reply(self, body: bytes | str | dict, status: int = 200, kind: str = "application/json",
              delay: float = 0.0) -> None:
        if isinstance(body, dict):
            body = json.dumps(body)
        self.replies.append((status, kind, body.encode() if isinstance(body, str) else body, delay))

    def close(self):
        self.httpd.shutdown()
        self.httpd.server_close()


def chat(content) -> bytes:
    return json.dumps({"id": "1", "object": "chat.completion", "created": 0, "model": "m",
                       "choices": [{"index": 0, "finish_reason": "stop",
                                    "message": {"role": "assistant", "content": content}}]}).encode()


@pytest.fixture
def server():
    fake = RawServer()
    yield fake
    fake.close()


def backend(server, **options):
    return make_backend("openai", base_url=server.url, model="local", backoff=0, **options)


@pytest.mark.parametrize("body, kind, found", [
    ("this is not json", "text/plain", "not JSON ('this is not json')"),
    ("<!DOCTYPE html><html><body>Bad gateway</body></html>", "text/html", "an HTML page"),
    ("", "application/json", "not JSON ('empty body')"),
    ({"foo": 1}, "application/json", "no 'choices' list with an answer (found foo)"),
    ({"choices": []}, "application/json", "no 'choices' list"),
    ({"choices": [{"index": 0}]}, "application/json", "'choices[0]' has no 'message' object"),
    ({"choices": [{"message": {"content": 42}}]}, "application/json", "content' is a int, not a string"),
    ({"choices": [{"message": {"content": ["On_Coffee_Table1"]}}]}, "application/json", "is a list"),
    ({"choices": ["On_Coffee_Table1"]}, "application/json", "'choices[0]' is not an object"),
    ("[1, 2]", "application/json", "found list"),
])
def test_malformed_bodies_are_one_clear_error_and_not_retried(server, body, kind, found) -> None:
    server.reply(body, kind=kind)
    with pytest.raises(BackendError, match="malformed response from the server") as caught:
        backend(server, max_retries=3).complete(MESSAGES)
    assert found in str(caught.value) and len(str(caught.value)) < 300
    assert server.requests == 1


def test_the_completions_api_needs_a_string_text(server) -> None:
    server.reply({"choices": [{"index": 0}]})
    with pytest.raises(BackendError, match=r"'choices\[0\].text' is missing, not a string"):
        backend(server, api="completions").complete(MESSAGES)


def test_a_null_content_is_a_malformed_response(server) -> None:
    server.reply(chat(None))
    with pytest.raises(BackendError, match=r"malformed response .*'choices\[0\]\.message\.content' is null"):
        backend(server).complete(MESSAGES)
    assert server.requests == 1  # not retried


def test_a_null_content_ends_the_cli_without_feedback_rounds(server, capsys) -> None:
    server.default = (200, "application/json", chat(None), 0.0)
    code = main(["interpret", "Bring me a coffee at table one", "--backend", "openai", "--base-url", server.url,
                 "--model", "m", "--pipeline", "llm"])
    err = capsys.readouterr().err
    assert code == 1 and err.count("error: ") == 1 and "malformed response" in err and server.requests == 1


def test_a_10_mb_answer_is_refused_before_it_is_read_whole(server) -> None:
    server.reply(chat("On_Coffee_Table1 & " * 550_000))
    with pytest.raises(BackendError, match="the body is larger than 1,000,000 bytes"):
        backend(server).complete(MESSAGES)


def test_a_long_answer_is_cut_at_the_cap(server, caplog) -> None:
    server.reply(chat("On_Coffee_Table1 & " * 2_000))
    answer = backend(server).complete(MESSAGES)
    assert len(answer) == MAX_ANSWER_CHARS and answer.startswith("On_Coffee_Table1 & ")
    assert "only the first 1000 are kept" in caplog.text


def test_a_silent_server_fails_within_the_timeout(server) -> None:
    server.default = (200, "application/json", chat("late"), 5.0)
    started = time.monotonic()
    with pytest.raises(BackendError, match=r"no answer from the server at .* within 0.5 s \(1 attempt\(s\)\)"):
        backend(server, timeout=0.5, max_retries=3).complete(MESSAGES)
    assert server.requests == 1 and time.monotonic() - started < 5


def test_the_timeout_bounds_the_retries_too(server) -> None:
    for _ in range(10):
        server.reply({"error": {"message": "busy"}}, status=503, delay=0.3)
    with pytest.raises(BackendError, match="within 1 s|no answer from the server"):
        backend(server, timeout=1, max_retries=10).complete(MESSAGES)
    assert server.requests < 10


def test_timeout_must_be_positive(server) -> None:
    with pytest.raises(BackendError, match="more than 0 seconds"):
        backend(server, timeout=0)


def test_the_cli_reports_a_malformed_response_once(server, capsys) -> None:
    server.default = (200, "application/json", b'{"foo":1}', 0.0)
    code = main(["interpret", "Bring me a coffee at table one", "--backend", "openai", "--base-url", server.url,
                 "--model", "m", "--timeout", "5", "--pipeline", "llm"])
    err = capsys.readouterr().err
    assert code == 1 and err.count("error: ") == 1 and "malformed response" in err
    assert "the goal is empty" not in err and server.requests == 1


def test_the_cli_refuses_timeout_without_a_server(capsys, tmp_path) -> None:
    transcript = tmp_path / "t.jsonl"
    transcript.write_text("")
    code = main(["interpret", "Bring me a coffee", "--backend", "replay", "--transcript", str(transcript),
                 "--timeout", "5"])
    assert code == 1 and "--timeout applies to --backend openai" in capsys.readouterr().err
