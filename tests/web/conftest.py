"""Shared by the browser tests: `page` is a fresh headless Chromium on the module's `served`
server, its first picture drawn."""
import pytest

from serve_browser import browser, open_page


@pytest.fixture
def page(served):
    d = browser()
    open_page(d, served)
    yield d
    d.quit()
