"""The viewer page: the HTML template with its CSS, JavaScript and the view's data inlined.

The result is one self-contained file: no script, style, font or image is fetched, and its
Content-Security-Policy forbids the browser to fetch anything at all.
"""

from __future__ import annotations

import html
import json
from importlib.resources import files
from typing import Any


def _template(name: str) -> str:
    return files(__package__).joinpath("template", name).read_text(encoding="utf-8")


def render_page(view: dict[str, Any]) -> str:
    """The HTML page showing ``view`` (see :mod:`obtea.viewer.model`)."""
    # "<" escaped keeps "</script>" inside a label from ending the data block
    data = json.dumps(view, ensure_ascii=False, separators=(",", ":")).replace("<", "\\u003c")
    page = _template("viewer.html")
    for key, value in (("__TITLE__", html.escape(str(view.get("title", "obtea")))),
                       ("__CSS__", _template("viewer.css")), ("__JS__", _template("viewer.js")),
                       ("__DATA__", data)):
        page = page.replace(key, value, 1)
    return page
