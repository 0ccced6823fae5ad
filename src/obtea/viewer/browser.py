"""Opening viewer pages in headless Chromium through selenium, for the tests and benchmarks.

Needs Debian's ``chromium`` and ``chromium-driver`` (``install.sh`` installs them) and the
``selenium`` package (a development dependency); :func:`find_chromium` says whether they are
there, so callers can skip cleanly.
"""

from __future__ import annotations

import os
import shutil
from typing import Any

_BROWSERS = ("chromium", "chromium-browser", "google-chrome")


def find_chromium() -> tuple[str, str] | None:
    """``(browser, driver)`` executables, or ``None`` when either (or selenium) is missing.

    ``OBTEA_CHROMIUM`` / ``OBTEA_CHROMEDRIVER`` override the search on ``PATH``.
    """
    try:
        import selenium  # noqa: F401 (only its presence matters here)
    except ImportError:
        return None
    browser = os.environ.get("OBTEA_CHROMIUM") or next(filter(None, map(shutil.which, _BROWSERS)), None)
    driver = os.environ.get("OBTEA_CHROMEDRIVER") or shutil.which("chromedriver")
    return (browser, driver) if browser and driver else None


def open_chromium(width: int = 1400, height: int = 900) -> Any:
    """A headless Chromium selenium driver that keeps the page's console messages."""
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    found = find_chromium()
    if found is None:
        raise RuntimeError("chromium, chromedriver or selenium is missing (see install.sh)")
    browser, driver = found
    options = webdriver.ChromeOptions()
    options.binary_location = browser
    for argument in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                     f"--window-size={width},{height}", "--disable-extensions", "--no-first-run"):
        options.add_argument(argument)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    return webdriver.Chrome(options=options, service=Service(driver))
