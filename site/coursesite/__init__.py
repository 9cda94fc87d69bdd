"""The course site's build (``site/build.py`` runs :func:`coursesite.build.main`).

A package of its own, under ``site/``, so that tests can import it: the folder ``site`` itself
cannot be a package (it would shadow Python's ``site`` module). Import it with ``site/`` on
``sys.path`` (appended, not prepended: ``site/build.py`` must not shadow PyPA's ``build``).

Modules, in the order a build uses them:

- ``common``: paths, BuildError, logging, running commands, versions.
- ``wheels``: the kernel-side wheels (download, rotlib's, metadata, slimming).
- ``lock``: the site's Pyodide lock file and the preload list.
- ``pyodide``: which Pyodide (npm package, self-hosted folder or tarball, offline test core).
- ``startup``: the kernel start-up step (stdlib zip plus sitecustomize).
- ``pages``: the root page, extension paths, no source maps.
- ``build``: :func:`~coursesite.build.build`, the steps in order, and the command line.
"""
