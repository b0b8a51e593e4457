"""Sphinx configuration of the irb140-env documentation site.

Build (warnings are errors, as in .ci/run):

    python -m sphinx -W --keep-going -b html docs docs/_build/html

Sources are MyST Markdown. The env, CLI and API pages are generated from the code when the
build starts (`_ext/irb140_docs.py`); the results pages are generated from the shipped
JSON files by `scripts/render_results.py` and committed (a test checks they are current).
"""

from __future__ import annotations

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE / "_ext"))
sys.path.insert(0, str(HERE.parent))  # the checkout's packages win over an installed copy

import irb140_env  # noqa: E402

project = "irb140-env"
author = "the irb140-env authors"
copyright = "the irb140-env authors, MIT licence"
release = irb140_env.__version__
version = release

extensions = ["myst_parser", "irb140_docs"]
source_suffix = {".md": "markdown"}
root_doc = "index"
exclude_patterns = ["_build", "_generated/envs.md", "_generated/cli.md"]
myst_enable_extensions = ["colon_fence", "dollarmath", "attrs_inline"]
myst_heading_anchors = 4
suppress_warnings: list[str] = []

html_theme = "furo"
html_title = f"irb140-env {release}"
html_static_path: list[str] = []
html_show_sourcelink = False
html_last_updated_fmt = None
