"""The browser viewer: one self-contained HTML page with the instruction, the goal and its DNF,
the tree (folded sub-trees, search) and a tick-by-tick replay of a run.

:func:`view_from_runlog` / :func:`view_from_btlog` turn an execution log (or a run recorded in
memory) into the page's data, :func:`render_page` into the page, :func:`make_server` serves it
on 127.0.0.1.
"""

from .model import view_from_btlog, view_from_runlog
from .page import render_page
from .server import make_server

__all__ = ["make_server", "render_page", "view_from_btlog", "view_from_runlog"]
