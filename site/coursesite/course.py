"""The course's own page code: ``site/course/*.js``, copied to ``static/course/`` of the built
site and loaded by every app page (lab, tree, notebooks) before JupyterLite's bundle.

Plain scripts (no compiled JupyterLab extension, no Node.js): they reach the application through
``window.jupyterapp``, which JupyterLite sets when the site's configuration says
``exposeAppInBrowser`` (the build does). What
each script does is said at its top; docs/instructors.md, "The course's page code", has the list.
"""

import hashlib
import re
import shutil

from .common import APPS, SITE, BuildError

COURSE_SOURCES = SITE / "course"
COURSE_DIR = "static/course"  # in the output
FIRST = "common.js"  # what the other scripts share; loaded first
MARK = "<!-- course page code -->"


def course_scripts(sources=COURSE_SOURCES):
    """The scripts, common.js first, then the others by name."""
    scripts = sorted(sources.glob("*.js"), key=lambda p: (p.name != FIRST, p.name))
    if not scripts or scripts[0].name != FIRST:
        raise BuildError(f"{sources}/{FIRST} is missing: the course page code cannot load")
    return scripts


def add_course_pages(output, sources=COURSE_SOURCES):
    """Copy the scripts into the output and add them to every app page's <head>; returns the
    list of script names. Each URL carries the file's hash, so a new build is never served
    from an old cache."""
    scripts = course_scripts(sources)
    dest = output / COURSE_DIR
    dest.mkdir(parents=True, exist_ok=True)
    tags = []
    for script in scripts:
        shutil.copy2(script, dest / script.name)
        digest = hashlib.sha256(script.read_bytes()).hexdigest()[:12]
        tags.append(f'<script src="../{COURSE_DIR}/{script.name}?v={digest}"></script>')
    block = f"{MARK}\n    " + "\n    ".join(tags) + "\n"
    for app in APPS:
        page = output / app / "index.html"
        if not page.exists():
            continue
        text = page.read_text()
        if MARK in text:
            raise BuildError(f"{page} already holds the course page code")
        # before JupyterLite's own loader script: ours run first and see the whole start
        found = re.search(r"\n\s*<script>\s*\n\s*\(async function", text)
        if not found:
            raise BuildError(f"{page}: JupyterLite's loader script not found; jupyterlite-core changed?")
        page.write_text(text[: found.start()] + "\n    " + block + text[found.start() :])
    return [s.name for s in scripts]
