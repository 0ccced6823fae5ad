"""The OpenAI-compatible backend against a local fake server speaking the OpenAI HTTP API."""

from __future__ import annotations

import json
import socket
import threading
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

import pytest

from obtea.errors import BackendError
from obtea.intent.backends import OpenAIBackend, completion_prompt, make_backend

MESSAGES = [
    {"role": "system", "content": "Translate instructions into goals."},
    {"role": "user", "content": "Instruction: bring coffee to table 1"},
]
GRAMMAR = 'root ::= "On_Coffee_Table1"'


class FakeServer:
    """Answers queued (status, text) replies in OpenAI's JSON shapes and records the requests."""

    def __init__(self):
        self.requests: list[tuple[str, dict]] = []
        self.replies: list[tuple[int, str]] = []
        server = self

        class Handler(BaseHTTPRequestHandler):
            def do_POST(self):  # noqa: N802 (http.server's naming)
                body = json.loads(self.rfile.read(int(self.headers["Content-Length"])))
                server.requests.append((self.path, body))
                status, text = server.replies.pop(0) if server.replies else (200, "On_Coffee_Table1")
                if status != 200:
                    payload = {"error": {"message": text, "type": "server_error"}}
                elif self.path.endswith("/chat/completions"):
                    payload = {"id": "1", "object": "chat.completion", "created": 0, "model": body["model"],
                               "choices": [{"index": 0, "finish_reason": "stop",
                                            "message": {"role": "assistant", "content": text}}]}
                else:
                    payload = {"id": "1", "object": "text_completion", "created": 0, "model": body["model"],
                               "choices": [{"index": 0, "finish_reason": "stop", "text": text, "logprobs": None}]}
                data = json.dumps(payload).encode()
                self.send_response(status)
                self.send_header("Content-Type", "application/json")
                self.send_header("Content-Length", str(len(data)))
                self.end_headers()
                self.wfile.write(data)

            def log_message(self, *args):
                pass

        self.httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.url = f"http://127.0.0.1:{self.httpd.server_address[1]}/v1"
        self.thread = threading.Thread(target=self.httpd.serve_forever, args=(0.05,), daemon=True)
        self.thread.start()

    def close(self):
        self.httpd.shutdown()
        self.httpd.server_close()


@pytest.fixture
def server():
    fake = FakeServer()
    yield fake
    fake.close()


def backend(server, **options) -> OpenAIBackend:
    return make_backend("openai", base_url=server.url, model="local", backoff=0, **options)


def test_chat_request_carries_messages_temperature_zero_stop_and_the_grammar(server):
    answer = backend(server).complete(MESSAGES, GRAMMAR)
    assert answer == "On_Coffee_Table1"
    ((path, body),) = server.requests
    assert path == "/v1/chat/completions"
    assert body["messages"] == MESSAGES
    assert body["temperature"] == 0 and body["stop"] == ["\n"] and body["model"] == "local"
    assert body["grammar"] == GRAMMAR


def test_completions_api_sends_the_rendered_prompt(server):
    backend(server, api="completions").complete(MESSAGES, GRAMMAR)
    ((path, body),) = server.requests
    assert path == "/v1/completions"
    assert body["prompt"] == completion_prompt(MESSAGES)
    assert body["grammar"] == GRAMMAR


@pytest.mark.parametrize(
    "field, expected",
    [
        ("structured_outputs", {"structured_outputs": {"grammar": GRAMMAR}}),
        ("guided_grammar", {"guided_grammar": GRAMMAR}),
        ("none", {}),
    ],
)
def test_the_grammar_field_is_selectable(server, field, expected):
    backend(server, grammar_field=field).complete(MESSAGES, GRAMMAR)
    body = server.requests[0][1]
    for key in ("grammar", "structured_outputs", "guided_grammar"):
        assert body.get(key) == expected.get(key)


def test_no_grammar_sends_no_grammar_field(server):
    backend(server).complete(MESSAGES)
    assert "grammar" not in server.requests[0][1]


def test_answers_are_one_stripped_line(server):
    server.replies.append((200, "  On_Coffee_Table1 \nExplanation: ..."))
    assert backend(server).complete(MESSAGES) == "On_Coffee_Table1"


def test_server_errors_are_retried_with_backoff(server):
    server.replies += [(500, "busy"), (503, "still busy")]
    assert backend(server, max_retries=2).complete(MESSAGES) == "On_Coffee_Table1"
    assert len(server.requests) == 3


def test_persistent_server_errors_end_in_a_backend_error(server):
    server.replies += [(500, "busy")] * 3
    with pytest.raises(BackendError, match=r"no answer from the server at .* after 2 attempt\(s\): .*busy"):
        backend(server, max_retries=1).complete(MESSAGES)


def test_a_refused_request_is_not_retried(server):
    server.replies.append((400, "grammar parse error"))
    with pytest.raises(BackendError, match=r"refused the request \(400\).*grammar parse error"):
        backend(server, max_retries=3).complete(MESSAGES, GRAMMAR)
    assert len(server.requests) == 1


def test_an_unreachable_server_is_named_in_the_error():
    with socket.socket() as probe:  # a port nobody listens on
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    url = f"http://127.0.0.1:{port}/v1"
    with pytest.raises(BackendError, match=rf"cannot reach the server at {url} after 2 attempt"):
        make_backend("openai", base_url=url, max_retries=1, backoff=0, timeout=5).complete(MESSAGES)


def test_openai_proper_needs_a_key(monkeypatch):
    monkeypatch.delenv("OBTEA_TEST_KEY", raising=False)
    with pytest.raises(BackendError, match="OBTEA_TEST_KEY"):
        make_backend("openai", api_key_env="OBTEA_TEST_KEY")


def test_key_is_read_from_the_named_variable_and_openai_gets_no_grammar(monkeypatch):
    monkeypatch.setenv("OBTEA_TEST_KEY", "sk-test")
    chosen = make_backend("openai", api_key_env="OBTEA_TEST_KEY", model="gpt-4o-mini")
    assert chosen.name == "openai:gpt-4o-mini"
    assert chosen.grammar_field == "none"


@pytest.mark.parametrize("option, value", [("api", "responses"), ("grammar_field", "regex")])
def test_bad_choices_are_clear_errors(server, option, value):
    with pytest.raises(BackendError, match=f"unknown {option}"):
        backend(server, **{option: value})


def test_options_left_out_come_from_the_environment(server, monkeypatch):
    monkeypatch.setenv("OPENAI_BASE_URL", server.url)
    monkeypatch.setenv("OBTEA_OPENAI_MODEL", "env-model")
    monkeypatch.setenv("OBTEA_OPENAI_API", "completions")
    monkeypatch.setenv("OBTEA_GRAMMAR_FIELD", "structured_outputs")
    chosen = make_backend("openai", backoff=0)
    assert chosen.name == "openai:env-model"
    chosen.complete(MESSAGES, GRAMMAR)
    path, body = server.requests[0]
    assert path == "/v1/completions"
    assert body["structured_outputs"] == {"grammar": GRAMMAR}
    assert make_backend("openai", api="chat").api == "chat"  # an explicit option wins
