"""Report files: what is written, the mask colours, JSON fields, and no half-written report on failure."""

import json

import numpy as np
import pytest
from PIL import Image

from ffpipe.verify import report
from ffpipe.verify.compare import compare_images
from ffpipe.verify.report import summary_text, write_report


def _case():
    gpu = np.zeros((12, 12, 4), dtype=np.uint8)
    gpu[..., 3] = 255
    gpu[2:10, 2:10] = (100, 100, 100, 255)
    interp = gpu.copy()
    cov_g = np.zeros((12, 12), dtype=bool)
    cov_g[2:10, 2:10] = True
    cov_i = cov_g.copy()
    interp[3, 3, 0] += 2   # within threshold: grey
    interp[5, 6, 2] += 30  # over threshold, inside the square: red
    cov_i[1, 3] = True     # interpreter only: yellow
    interp[1, 3] = (100, 100, 100, 255)
    cov_i[8, 8] = False    # GPU only: blue
    interp[8, 8] = (0, 0, 0, 255)
    comparison = compare_images(gpu, interp, coverage_gpu=cov_g, coverage_interp=cov_i)
    return comparison, gpu, interp


def test_report_files_and_json_fields(tmp_path):
    comparison, gpu, interp = _case()
    (tmp_path / "r").mkdir()
    (tmp_path / "r" / "keep.txt").write_text("mine")
    meta = {"renderer": "llvmpipe (LLVM 15.0.6, 256 bits)", "effect": "velvet.fx",
            "technique": "SteelVelvet"}
    out = write_report(tmp_path / "r", comparison, gpu, interp, meta)
    assert sorted(p.name for p in out.iterdir()) == sorted([*report.REPORT_FILES, "keep.txt"])
    data = json.loads((out / "report.json").read_text())
    for key in ("verdict", "size", "max_abs_diff", "mean_abs_diff", "histogram", "pixels_over_threshold",
                "coverage_mismatch", "threshold", "threshold_reason", "psnr", "renderer", "effect",
                "technique", "error_mask_legend"):
        assert key in data, key
    assert data["verdict"] == "fail" and data["renderer"].startswith("llvmpipe")
    assert data["max_abs_diff"] == {"r": 100, "g": 100, "b": 100, "a": 0}  # the mismatched pixels
    assert data["pixels_over_threshold"] == {"interior": 1, "edge": 2}
    np.testing.assert_array_equal(np.asarray(Image.open(out / "gpu.png")), gpu)
    np.testing.assert_array_equal(np.asarray(Image.open(out / "interp.png")), interp)
    composite = Image.open(out / "compare.png")
    assert composite.width > 3 * 12 and composite.height > 12


def test_error_mask_colours(tmp_path):
    comparison, gpu, interp = _case()
    mask = np.asarray(Image.open(write_report(tmp_path, comparison, gpu, interp, {}) / "error_mask.png"))
    assert tuple(mask[0, 0]) == report.MASK_EQUAL
    assert tuple(mask[3, 3]) == report.MASK_WITHIN
    assert tuple(mask[5, 6]) == report.MASK_OVER
    assert tuple(mask[1, 3]) == report.MASK_INTERP_ONLY
    assert tuple(mask[8, 8]) == report.MASK_GPU_ONLY


def test_failed_write_leaves_no_report(tmp_path, monkeypatch):
    comparison, gpu, interp = _case()

    def broken(*args, **kwargs):
        raise RuntimeError("disk full")

    monkeypatch.setattr(report, "composite", broken)
    with pytest.raises(RuntimeError):
        write_report(tmp_path / "r", comparison, gpu, interp, {})
    assert list((tmp_path / "r").iterdir()) == []


def test_summary_names_verdict_renderer_threshold_and_counts():
    comparison, _, _ = _case()
    text = summary_text(comparison, {"renderer": "llvmpipe (LLVM 15.0.6, 256 bits)"})
    assert "FAIL" in text and "llvmpipe" in text and "threshold 4 LSB" in text
    assert "b 100" in text and "1 interior, 2 edge" in text
    assert "GPU only 1, interpreter only 1" in text
