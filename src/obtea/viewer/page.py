"""The viewer page: the HTML template with its CSS, JavaScript and the view's data inlined.

The result is one self-contained file: no script, style, font or image is fetched, and its
Content-Security-Policy forbids the browser to fetch anything at all.
"""

from __future__ import annotations

import html
import json
import re
from importlib.resources import files
from typing import Any


def _template(name: str) -> str:
    return files(__package__).joinpath("template", name).read_text(encoding="utf-8")


def render_page(view: dict[str, Any]) -> str:
    """The HTML page showing ``view`` (see :mod:`obtea.viewer.model`)."""
    # "<" escaped keeps "</script>" inside a label from ending the data block
    data = json.dumps(view, ensure_ascii=False, separators=(",", ":")).replace("<", "\\u003c")
    values = {"TITLE": html.escape(str(view.get("title", "obtea"))), "CSS": _template("viewer.css"),
              "JS": _template("viewer.js"), "DATA": data}
    # one pass over the template: a value is never searched for the other placeholders (a
    # problem named "__DATA__" stays a name)
    return _PLACEHOLDER.sub(lambda match: values[match.group(1)], _template("viewer.html"))


_PLACEHOLDER = re.compile(r"__(TITLE|CSS|JS|DATA)__")
