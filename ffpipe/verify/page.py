"""The verify report as one self-contained HTML page (`index.html`): the images side by side, a zoomable
error mask, the histogram as a plot, and a pixel inspector (hover, or `#px=X,Y` in the address) showing the
GPU's and the interpreter's values and the pixel's bound. Everything is inline (no network): PNGs as data
URIs, per-pixel values as deflated bytes that the page inflates with the browser's DecompressionStream.
"""

from __future__ import annotations

import base64
import html
import io
import json
import math
import zlib

import numpy as np

from .compare import Comparison


def _png_uri(rgb: np.ndarray) -> str:
    from PIL import Image

    buf = io.BytesIO()
    Image.fromarray(np.ascontiguousarray(rgb)).save(buf, format="PNG")
    return "data:image/png;base64," + base64.b64encode(buf.getvalue()).decode("ascii")


def _packed(a: np.ndarray) -> str:
    """Bytes of an (H, W, 4) uint8 array, deflated (zlib stream) and base64-encoded."""
    return base64.b64encode(zlib.compress(np.ascontiguousarray(a, dtype=np.uint8).tobytes(), 6)).decode("ascii")


def _histogram_svg(histogram: list[int], width: int = 560, height: int = 160) -> str:
    """Bars of log10(1 + pixels) per LSB of largest channel |diff|."""
    n = max(len(histogram), 2)
    top = math.log10(1 + max(histogram)) or 1.0
    bar = width / n
    rects = []
    for k, count in enumerate(histogram):
        if count:
            h = height * math.log10(1 + count) / top
            rects.append(f'<rect x="{k * bar:.2f}" y="{height - h:.2f}" width="{max(bar - 0.5, 0.5):.2f}" '
                         f'height="{h:.2f}"><title>{k} LSB: {count} pixels</title></rect>')
    return (f'<svg id="histogram" width="{width}" height="{height + 20}" viewBox="0 0 {width} {height + 20}" '
            f'role="img" aria-label="histogram"><g fill="#357">{"".join(rects)}</g>'
            f'<text x="0" y="{height + 15}" font-size="11">0 LSB</text>'
            f'<text x="{width - 60}" y="{height + 15}" font-size="11">{len(histogram) - 1} LSB</text></svg>')


_SCRIPT = """
const W = %(w)d, H = %(h)d, bounds = %(has_bound)s;
async function inflate(b64) {
  const bytes = Uint8Array.from(atob(b64), c => c.charCodeAt(0));
  const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('deflate'));
  return new Uint8Array(await new Response(stream).arrayBuffer());
}
let data = null;
function show(x, y) {
  if (!data || x < 0 || y < 0 || x >= W || y >= H) return;
  const i = 4 * (y * W + x);
  const fmt = a => Array.from(a.slice(i, i + 4)).join(', ');
  document.getElementById('px').textContent = x + ', ' + y;
  document.getElementById('gpu-value').textContent = fmt(data.gpu);
  document.getElementById('interp-value').textContent = fmt(data.interp);
  document.getElementById('bound-value').textContent = bounds ? fmt(data.bound) : 'flat threshold %(threshold)d';
  const d = [0, 1, 2, 3].map(c => Math.abs(data.gpu[i + c] - data.interp[i + c]));
  document.getElementById('diff-value').textContent = d.join(', ');
}
function hook(img) {
  img.addEventListener('mousemove', ev => {
    const r = img.getBoundingClientRect();
    show(Math.floor((ev.clientX - r.left) * W / r.width), Math.floor((ev.clientY - r.top) * H / r.height));
  });
}
document.querySelectorAll('img.pixels').forEach(hook);
document.getElementById('zoom').addEventListener('input', ev => {
  document.getElementById('mask').style.width = (W * ev.target.value) + 'px';
});
(async () => {
  data = {gpu: await inflate(PACKED.gpu), interp: await inflate(PACKED.interp),
          bound: bounds ? await inflate(PACKED.bound) : null};
  const m = /px=(\\d+),(\\d+)/.exec(location.hash);
  show(m ? +m[1] : 0, m ? +m[2] : 0);
  document.body.dataset.ready = 'yes';
})();
"""


def report_page(comparison: Comparison, gpu_img: np.ndarray, interp_img: np.ndarray, data: dict) -> str:
    """The page's HTML text; `data` is the report.json content (shown as a table of its summary fields)."""
    from .report import MASK_LEGEND, error_mask

    c = comparison
    h, w = gpu_img.shape[:2]
    scale = max(1, math.ceil(256 / max(h, w)))
    packed = {"gpu": _packed(gpu_img), "interp": _packed(interp_img)}
    if c.bound is not None:
        packed["bound"] = _packed(np.minimum(c.bound, 255))
    verdict = c.verdict.upper().replace("_", " ")
    panels = "".join(
        f'<figure><img class="pixels" src="{_png_uri(img)}" width="{w * scale}" alt="{html.escape(name)}">'
        f'<figcaption>{html.escape(name)}</figcaption></figure>'
        for name, img in (("GPU", gpu_img[..., :3]), ("interpreter", interp_img[..., :3])))
    summary_keys = ("effect", "technique", "renderer", "size", "max_abs_diff", "bounds", "threshold",
                    "threshold_reason", "pixels_over_threshold", "ambiguous_pixels", "ambiguous_accepted",
                    "coverage_mismatch", "mean_abs_diff", "psnr")
    rows = "".join(f"<tr><th>{html.escape(k)}</th><td>{html.escape(json.dumps(data[k]))}</td></tr>"
                   for k in summary_keys if k in data)
    reasons = "".join(f"<li>{html.escape(r)}</li>" for r in c.reasons)
    script = _SCRIPT % {"w": w, "h": h, "has_bound": "true" if c.bound is not None else "false",
                        "threshold": c.threshold}
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>ffpipe verify: {verdict}</title>
<style>
body {{ font: 14px sans-serif; margin: 1em; }} figure {{ display: inline-block; margin: 0 1em 1em 0; }}
img {{ image-rendering: pixelated; border: 1px solid #ccc; }} #verdict.pass {{ color: #080; }}
#verdict.fail {{ color: #b00; }} #verdict.quality_warning {{ color: #a60; }}
table {{ border-collapse: collapse; }} th, td {{ text-align: left; padding: 2px 8px; border-bottom: 1px solid #eee; }}
#inspector td {{ font-family: monospace; }} #maskbox {{ overflow: auto; max-width: 100%; max-height: 80vh; }}
</style></head><body>
<h1>ffpipe verify: <span id="verdict" class="{c.verdict}">{verdict}</span></h1>
<ul id="reasons">{reasons}</ul>
<div>{panels}</div>
<h2>Pixel</h2>
<table id="inspector"><tr><th>pixel (x, y)</th><td id="px"></td></tr>
<tr><th>GPU RGBA</th><td id="gpu-value"></td></tr><tr><th>interpreter RGBA</th><td id="interp-value"></td></tr>
<tr><th>|diff|</th><td id="diff-value"></td></tr><tr><th>bound (LSB)</th><td id="bound-value"></td></tr></table>
<h2>Error mask</h2>
<p>{html.escape(MASK_LEGEND)}</p>
<label>zoom <input id="zoom" type="range" min="1" max="16" value="{scale}"></label>
<div id="maskbox"><img id="mask" class="pixels" src="{_png_uri(error_mask(c))}" style="width:{w * scale}px"
alt="error mask"></div>
<h2>Histogram of the largest channel |diff| (log scale)</h2>
{_histogram_svg(c.histogram)}
<h2>Summary</h2><table id="summary">{rows}</table>
<script>const PACKED = {json.dumps(packed)};</script>
<script>{script}</script>
</body></html>
"""
