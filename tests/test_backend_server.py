"""Integration: the OpenAI-compatible backend talking to a real llama.cpp server.

Starts ``python -m llama_cpp.server`` with the embedded model on a free local port, sends a
grammar-constrained plain completion through :class:`OpenAIBackend`, and stops the server by
its PID, also when the test fails.
"""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request

import pytest

from obtea.domain.model import Domain, Parameter, Predicate
from obtea.intent.backends import make_backend
from obtea.intent.backends.embedded import default_model_path
from obtea.intent.grammar import goal_grammar
from obtea.logic import atoms, parse_goal
from optional import needs_llama_server

STARTUP_SECONDS = 180


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


@pytest.fixture(scope="module")
def server_url(tmp_path_factory):
    port = free_port()
    log_path = tmp_path_factory.mktemp("server") / "server.log"
    command = [
        sys.executable, "-m", "llama_cpp.server", "--model", str(default_model_path()),
        "--host", "127.0.0.1", "--port", str(port), "--n_threads", "1", "--n_threads_batch", "1",
        "--n_ctx", "2048",
    ]
    with log_path.open("wb") as log:
        process = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT)
    try:
        url = f"http://127.0.0.1:{port}"
        deadline = time.monotonic() + STARTUP_SECONDS
        while True:
            if process.poll() is not None:
                pytest.fail(f"the server exited with {process.returncode}:\n{log_path.read_text()[-2000:]}")
            try:
                with urllib.request.urlopen(f"{url}/v1/models", timeout=5) as response:
                    if response.status == 200:
                        break
            except (urllib.error.URLError, ConnectionError, TimeoutError):
                pass
            if time.monotonic() > deadline:
                pytest.fail(f"the server did not answer within {STARTUP_SECONDS} s:\n{log_path.read_text()[-2000:]}")
            time.sleep(0.5)
        yield f"{url}/v1"
    finally:
        os.kill(process.pid, signal.SIGTERM)
        try:
            process.wait(timeout=20)
        except subprocess.TimeoutExpired:
            os.kill(process.pid, signal.SIGKILL)
            process.wait()


@pytest.mark.slow
@needs_llama_server
def test_grammar_constrained_completion_through_a_llama_cpp_server(server_url):
    d = Domain(
        name="mini",
        types={"object": None, "item": "object", "place": "object"},
        objects={"Coffee": "item", "Water": "item", "Bar": "place", "Table1": "place", "Table2": "place"},
        predicates={"On": Predicate("On", (Parameter("o", "item"), Parameter("p", "place")))},
    )
    backend = make_backend("openai", base_url=server_url, model="gemma", api="completions",
                           grammar_field="grammar", timeout=120, max_retries=1)
    messages = [
        {"role": "system", "content": "Instruction: Put water on the bar.\nGoal: On_Water_Bar"},
        {"role": "user", "content": "Instruction: Bring coffee to table 2."},
    ]
    answer = backend.complete(messages, goal_grammar(d))
    goal = parse_goal(answer, d.predicate_names())
    assert atoms(goal) and all(a.predicate == "On" for a in atoms(goal)), answer
