"""The built pages: the root page that opens the index notebook, the apps' extension paths,
no source maps."""

import html
import json
import re
import urllib.parse
from pathlib import Path

from .common import APPS, BuildError


def index_notebook(contents):
    notebooks = sorted(p.name for p in Path(contents).glob("*.ipynb"))
    if not notebooks:
        return None
    index = [n for n in notebooks if n.startswith("00")]
    return (index or notebooks)[0]


ROOT_INDEX = """<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>{title}</title>
<meta name="viewport" content="width=device-width, initial-scale=1">
<link rel="icon" type="image/x-icon" href="./lab/favicon.ico">
<!-- The apps' config-utils.js read this root configuration: keep it. -->
<script id="jupyter-config-data" type="application/json" data-jupyter-lite-root=".">
{config}
</script>
<noscript><meta http-equiv="refresh" content="0; url={lab_url}"></noscript>
<script>window.location.replace({lab_url_js});</script>
</head>
<body>
<p>Opening the course in JupyterLab&hellip;</p>
<ul>
<li><a href="{lab_url}">JupyterLab</a></li>
<li><a href="{tree_url}">Jupyter Notebook</a></li>
</ul>
</body>
</html>
"""


def write_root_index(output, notebook, title):
    """Root page: opens the index notebook in JupyterLab (JupyterLite's own page opens the
    bare appUrl). The root ``#jupyter-config-data`` script, which the apps read, is kept."""
    index = output / "index.html"
    original = index.read_text()
    found = re.search(r'<script id="jupyter-config-data"[^>]*>(.*?)</script>', original, re.S)
    if not found:
        raise BuildError(f"{index} has no #jupyter-config-data script; jupyterlite-core changed?")
    config = json.dumps(json.loads(found.group(1)))
    if notebook:
        lab_url = "./lab/index.html?path=" + urllib.parse.quote(notebook)
    else:
        lab_url = "./lab/index.html"
    index.write_text(
        ROOT_INDEX.format(
            title=html.escape(title),
            config=config,
            lab_url=html.escape(lab_url),
            lab_url_js=json.dumps(lab_url),
            tree_url="./tree/index.html",
        )
    )


def fix_extension_paths(output):
    """pythreejs' package.json was written on Windows: 'static\\\\remoteEntry...'; use '/'."""
    for cfg in [output / "jupyter-lite.json", *(output / a / "jupyter-lite.json" for a in APPS)]:
        if not cfg.exists():
            continue
        data = json.loads(cfg.read_text())
        exts = data.get("jupyter-config-data", {}).get("federated_extensions", [])
        changed = False
        for ext in exts:
            for key in ("load", "extension", "style"):
                if isinstance(ext.get(key), str) and "\\" in ext[key]:
                    ext[key] = ext[key].replace("\\", "/")
                    changed = True
        if changed:
            cfg.write_text(json.dumps(data, indent=2, sort_keys=True))


def remove_source_maps(output):
    maps = list(output.rglob("*.map"))
    for m in maps:
        m.unlink()
    return len(maps)
