"""Builds the replay page: ONE self-contained HTML file (no network, no other file).

The JS modules (three.js from toolchain/view/node_modules, OrbitControls, page/*.js) and
the replay data travel gzip-compressed in base64 inside <script type="application/gzip">
elements; page/boot.js (inline, classic) inflates them with the browser's
DecompressionStream, turns the modules into blob: URLs behind an import map (the bare
names 'three', 'three/core', 'three/addons/...', 'syncarm/...') and imports
'syncarm/replay.js'. The figures are <img> data: URLs. Same inputs, same bytes.
"""
import base64
import gzip
import html
import json
import os

HERE = os.path.dirname(os.path.abspath(__file__))
PAGE = os.path.join(HERE, "page")
THREE = os.path.join(HERE, "node_modules", "three")
THREE_VERSION = "0.187"  # package.json pins it; a different one is refused
# Module specifier -> file; three.module.js imports './three.core.js', which no blob: URL
# can resolve, so that import is renamed to the bare 'three/core' (and counted).
MODULES = [
    ("three/core", os.path.join(THREE, "build", "three.core.js")),
    ("three", os.path.join(THREE, "build", "three.module.js")),
    ("three/addons/controls/OrbitControls.js", os.path.join(THREE, "examples", "jsm", "controls", "OrbitControls.js")),
    ("syncarm/kinematics.js", os.path.join(PAGE, "kinematics.js")),
    ("syncarm/scene.js", os.path.join(PAGE, "scene.js")),
    ("syncarm/replay.js", os.path.join(PAGE, "replay.js")),
]


class PageError(Exception):
    pass


def _gzip_b64(data):
    return base64.b64encode(gzip.compress(data, compresslevel=9, mtime=0)).decode("ascii")


def _check_three():
    pkg = os.path.join(THREE, "package.json")
    if not os.path.exists(pkg):
        raise PageError(f"three.js is not installed ({THREE} missing): run `cd toolchain/view && npm ci` "
                        "(toolchain/bootstrap --browser does it; needs Debian's npm)")
    with open(pkg) as f:
        version = json.load(f).get("version", "")
    if not version.startswith(THREE_VERSION + "."):
        raise PageError(f"{THREE} is three {version}, the page wants {THREE_VERSION}.x: run `cd toolchain/view && npm ci`")


def _module_source(spec, path):
    try:
        with open(path, encoding="utf-8") as f:
            src = f.read()
    except OSError as e:
        raise PageError(f"cannot read {path}: {e}") from e
    if spec == "three":
        n = src.count("from './three.core.js'")
        if n != 2:
            raise PageError(f"{path}: expected 2 imports of './three.core.js', found {n} (three.js layout changed?)")
        src = src.replace("from './three.core.js'", "from 'three/core'")
    return src.encode("utf-8")


def _asset(element_id, data):
    return f'<script type="application/gzip" id="{element_id}">{_gzip_b64(data)}</script>\n'


def _figures_html(figures):
    parts = []
    for name, path in figures:
        with open(path, "rb") as f:
            b64 = base64.b64encode(f.read()).decode("ascii")
        label = html.escape(name)
        parts.append(f'<figure><img alt="{label}" src="data:image/png;base64,{b64}">'
                     f'<figcaption>{label}</figcaption></figure>\n')
    return "".join(parts) or "<p>No figures in this run folder (toolchain/syncarm plot RUN writes them).</p>\n"


def build_html(run_data, chain, figures):
    """The page as one string. run_data: run_folder.read_run(); chain: urdf_chain.read_chain()."""
    _check_three()
    with open(os.path.join(PAGE, "replay.html"), encoding="utf-8") as f:
        page = f.read()
    with open(os.path.join(PAGE, "replay.css"), encoding="utf-8") as f:
        css = f.read()
    with open(os.path.join(PAGE, "boot.js"), encoding="utf-8") as f:
        boot = f.read()
    meta = {k: v for k, v in run_data.items() if k != "csv"}
    meta["chain"] = chain
    meta["modules"] = [spec for spec, _ in MODULES]
    assets = "".join(_asset(f"module:{spec}", _module_source(spec, path)) for spec, path in MODULES)
    assets += _asset("data:meta", json.dumps(meta, separators=(",", ":")).encode("utf-8"))
    # The numbers as the file's text: smaller gzipped than float64, and the readouts
    # show the very strings of replay.csv.
    assets += _asset("data:csv", run_data["csv"].encode("utf-8"))
    title = f"syncarm replay: {os.path.basename(run_data['run'])} episode {run_data['episode']}"
    page = page.replace("<!--TITLE-->", html.escape(title))
    for marker, text in (("/*CSS*/", css),
                         ("<!--FIGURES-->", _figures_html(figures)), ("<!--ASSETS-->", assets),
                         ("/*BOOT*/", boot)):
        if marker not in page:
            raise PageError(f"page/replay.html lacks the marker {marker}")
        page = page.replace(marker, text, 1)
    return page
