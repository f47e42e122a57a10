"""The report page in a real headless browser: what it shows, and that the pixel inspector fills in a pixel's
two values and its bound (the page reads `#px=X,Y` as a hover would)."""

import re
import subprocess

import numpy as np

from ffpipe.verify.compare import compare_images
from ffpipe.verify.report import write_report
from tests.environment import require_chromium


def _dom(chromium: str, url: str) -> str:
    out = subprocess.run([chromium, "--headless", "--no-sandbox", "--disable-gpu", "--virtual-time-budget=10000",
                          "--dump-dom", url], capture_output=True, text=True, timeout=120)
    return out.stdout


def _cell(dom: str, ident: str) -> str:
    m = re.search(rf'id="{ident}"[^>]*>([^<]*)<', dom)
    assert m, f"no element {ident} in the page"
    return m.group(1)


def test_page_shows_verdict_and_inspects_a_pixel(tmp_path):
    chromium = require_chromium()
    gpu = np.zeros((8, 10, 4), dtype=np.uint8)
    gpu[..., 3] = 255
    interp = gpu.copy()
    gpu[3, 7] = (10, 20, 30, 255)
    interp[3, 7] = (12, 20, 27, 255)  # |diff| (2, 0, 3, 0), within the bound (3, 3, 3, 3) given below
    bound = np.zeros_like(gpu, dtype=np.int32)
    bound[3, 7] = 3
    cov = np.ones((8, 10), dtype=bool)
    c = compare_images(gpu, interp, coverage_gpu=cov, coverage_interp=cov, bound=bound)
    assert c.verdict == "pass"
    out = write_report(tmp_path, c, gpu, interp, {"renderer": "test"})
    page = (out / "index.html").read_text()
    assert "http://" not in page and "https://" not in page  # nothing to fetch: usable offline
    dom = _dom(chromium, (out / "index.html").as_uri() + "#px=7,3")
    assert _cell(dom, "verdict") == "PASS"
    assert 'data-ready="yes"' in dom  # the inspector's script ran to its end
    assert _cell(dom, "px") == "7, 3"
    assert _cell(dom, "gpu-value") == "10, 20, 30, 255"
    assert _cell(dom, "interp-value") == "12, 20, 27, 255"
    assert _cell(dom, "diff-value") == "2, 0, 3, 0"
    assert _cell(dom, "bound-value") == "3, 3, 3, 3"
    assert "<rect" in dom  # the histogram has bars


def test_page_of_a_failing_comparison_says_fail(tmp_path):
    chromium = require_chromium()
    gpu = np.zeros((4, 4, 4), dtype=np.uint8)
    interp = gpu.copy()
    interp[1, 1, 0] = 9  # 9 LSB over a bound of 0
    cov = np.ones((4, 4), dtype=bool)
    c = compare_images(gpu, interp, coverage_gpu=cov, coverage_interp=cov, bound=np.zeros((4, 4, 4), np.int32))
    out = write_report(tmp_path, c, gpu, interp, {})
    dom = _dom(chromium, (out / "index.html").as_uri() + "#px=1,1")
    assert _cell(dom, "verdict") == "FAIL"
    assert _cell(dom, "diff-value") == "9, 0, 0, 0"
