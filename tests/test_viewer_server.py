"""``obtea view``: the server answers this machine's names only (DNS rebinding), a client that
hangs up is no error, and a problem's name never breaks the page."""

from __future__ import annotations

import http.client
import json
import re
import socket
import threading
from pathlib import Path

import pytest

from obtea.cli.main import main
from obtea.viewer import make_server, render_page

ROOT = Path(__file__).resolve().parent.parent
COFFEE = ROOT / "examples" / "coffee.json"


@pytest.fixture
def served():
    server = make_server("<p>hello</p>" * 100_000, port=0)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    yield server.server_address[1]
    server.shutdown()
    server.server_close()


def get(port: int, host: str) -> int:
    connection = http.client.HTTPConnection("127.0.0.1", port, timeout=10)
    connection.putrequest("GET", "/", skip_host=True)
    connection.putheader("Host", host)
    connection.endheaders()
    status = connection.getresponse().status
    connection.close()
    return status


def test_a_foreign_host_header_is_refused(served) -> None:
    assert get(served, f"evil.example:{served}") == 421
    assert get(served, "evil.example") == 421
    assert get(served, f"127.0.0.1.evil.example:{served}") == 421


def test_the_local_names_are_answered(served) -> None:
    assert get(served, f"127.0.0.1:{served}") == 200
    assert get(served, f"localhost:{served}") == 200
    assert get(served, "LOCALHOST") == 200


def test_a_client_that_hangs_up_leaves_no_traceback(served, capfd) -> None:
    for _ in range(3):
        with socket.create_connection(("127.0.0.1", served)) as client:
            client.sendall(f"GET / HTTP/1.1\r\nHost: 127.0.0.1:{served}\r\n\r\n".encode())
            client.recv(10)  # the answer has started; hang up in the middle of 1.2 MB
            client.setsockopt(socket.SOL_SOCKET, socket.SO_LINGER, b"\x01\x00\x00\x00\x00\x00\x00\x00")
    assert get(served, f"127.0.0.1:{served}") == 200  # still serving
    err = capfd.readouterr().err
    assert "Traceback" not in err and "BrokenPipeError" not in err and "ConnectionResetError" not in err


def _data(page: str) -> dict:
    block = re.search(r'<script type="application/json" id="obtea-data">(.*?)</script>', page, re.S)
    assert block is not None
    return json.loads(block.group(1))


@pytest.mark.parametrize("name", ["__DATA__", "__JS__", "__CSS__", "__TITLE__"])
def test_a_problem_named_like_a_placeholder_keeps_the_page_whole(name) -> None:
    view = {"title": name, "nodes": [], "note": name}
    page = render_page(view)
    assert _data(page) == view
    assert f"<title>{name}</title>" in page


def test_the_view_command_with_a_placeholder_name(tmp_path, capsys) -> None:
    problem = json.loads(COFFEE.read_text())
    problem["name"] = "__DATA__"
    path = tmp_path / "p.json"
    path.write_text(json.dumps(problem))
    page = tmp_path / "p.html"
    assert main(["view", "--problem", str(path), "--out", str(page)]) == 0
    data = _data(page.read_text())
    assert data["title"] == "__DATA__" or "__DATA__" in json.dumps(data)
