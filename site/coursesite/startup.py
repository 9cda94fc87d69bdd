"""The kernel start-up step: Pyodide's standard library plus a ``sitecustomize`` that keeps the
browser's drive off ``sys.path`` while the kernel starts (docs/instructors.md, "Kernel start")."""

import zipfile

from .common import BuildError

#: Where the build puts Pyodide's standard library with our ``sitecustomize`` (``stdLibURL``).
STDLIB_DIR = "static/pyodide-stdlib"
#: Environment of the kernel's Python (``loadPyodideOptions.env``): with PYTHONSAFEPATH, IPython's
#: shell does not add the working directory to sys.path a second time (STARTUP_SITECUSTOMIZE puts
#: Pyodide's own entry back once the kernel exists).
STARTUP_ENV = {"PYTHONSAFEPATH": "1"}
#: Run by Python's ``site`` when Pyodide starts, before the kernel mounts the drive.
STARTUP_SITECUSTOMIZE = '''\
"""Course site, written by site/build.py (see docs/instructors.md, "Kernel start").

JupyterLite's Pyodide kernel mounts the browser's files at /drive and chdir()s there before it
imports piplite, IPython and pyodide_kernel. Pyodide puts '' (the working directory) first on
sys.path, and on that file system every stat and directory listing is a synchronous request to
the page (/api/drive): about 100 of them while the kernel starts (one per top-level import, one
per importlib.metadata look-up, a listing of the folder). So, from the first import in /drive
until pyodide_kernel has made its kernel, sys.path holds a stand-in for '' that finds nothing;
at the first import after that, '' is back in its place and searched as before: a student's own
.py next to the notebook imports as in any Python.
"""

import os
import sys

_DRIVE = "/drive"                                  # where the kernel mounts the browser's files
_STAND_IN = "/.cwd-while-the-kernel-starts"        # in sys.path instead of '' meanwhile


def _kernel_ready():
    kernel = sys.modules.get("pyodide_kernel")
    return kernel is not None and hasattr(kernel, "kernel_instance")


def _cwd_finder():
    """What Python's PathFinder uses for '': the finder of the working directory."""
    path = os.getcwd()
    if path not in sys.path_importer_cache:
        finder = None
        for hook in sys.path_hooks:
            try:
                finder = hook(path)
                break
            except ImportError:
                continue
        sys.path_importer_cache[path] = finder
    return sys.path_importer_cache[path]


_PIP_OFFLINE = """%pip: {error}.
This course site works offline: %pip installs only what the site ships, and the lecture's
packages (rotlib, numpy, ipywidgets, pythreejs) are installed already. Nothing else can be
installed here; check the name, or run the notebook in a Jupyter of your own for other packages."""


def _explain_offline_pip():
    """Once the kernel exists: a %pip of a package the site does not ship says so plainly,
    instead of a traceback through piplite and micropip."""
    global _explain_offline_pip
    _explain_offline_pip = lambda: None  # noqa: E731 - once
    try:
        from IPython import get_ipython
        from piplite.piplite import PiplitePyPIDisabled
    except ImportError:
        return
    shell = get_ipython()
    if shell is None:
        return

    def explain(shell, etype, value, tb, tb_offset=None):
        print(_PIP_OFFLINE.format(error=value), file=sys.stderr)

    shell.set_custom_exc((PiplitePyPIDisabled,), explain)


class _WhileTheKernelStarts:
    """Finder of /drive and of the stand-in: finds nothing until the kernel is ready."""

    @staticmethod
    def _settle():
        """The cwd finder once the kernel is ready ('' back in sys.path), else None."""
        if sys.path_importer_cache.get(_DRIVE) is _WhileTheKernelStarts:
            del sys.path_importer_cache[_DRIVE]
            if "" in sys.path and os.getcwd() == _DRIVE:
                # the first import in the drive: '' makes way for the stand-in (same length,
                # so PathFinder's loop over sys.path, at this entry now, is not disturbed)
                sys.path[sys.path.index("")] = _STAND_IN
                sys.path_importer_cache[_STAND_IN] = _WhileTheKernelStarts
        if not _kernel_ready():
            return None
        _explain_offline_pip()
        if _STAND_IN in sys.path:
            sys.path[sys.path.index(_STAND_IN)] = ""
        sys.path_importer_cache.pop(_STAND_IN, None)
        return _cwd_finder()

    @classmethod
    def find_spec(cls, fullname, target=None):
        finder = cls._settle()
        return finder.find_spec(fullname, target) if finder is not None else None

    @classmethod
    def iter_modules(cls, prefix=""):  # pkgutil, e.g. IPython's completion of `import `
        finder = cls._settle()
        if finder is not None:
            import pkgutil

            yield from pkgutil.iter_importer_modules(finder, prefix)

    @staticmethod
    def invalidate_caches():
        pass


sys.path_importer_cache[_DRIVE] = _WhileTheKernelStarts
'''


def write_startup_stdlib(stdlib, dest):
    """Pyodide's standard library zip plus our ``sitecustomize.py`` (STARTUP_SITECUSTOMIZE)."""
    dest.parent.mkdir(parents=True, exist_ok=True)
    dest.write_bytes(stdlib)
    with zipfile.ZipFile(dest, "a", compression=zipfile.ZIP_DEFLATED) as z:
        if "sitecustomize.py" in z.namelist():
            raise BuildError(
                "Pyodide's python_stdlib.zip has a sitecustomize.py of its own; "
                "site/build.py's start-up step would replace it: merge them first"
            )
        info = zipfile.ZipInfo("sitecustomize.py", date_time=(2020, 1, 1, 0, 0, 0))
        info.external_attr = 0o644 << 16
        z.writestr(info, STARTUP_SITECUSTOMIZE, compress_type=zipfile.ZIP_DEFLATED)
    return dest
