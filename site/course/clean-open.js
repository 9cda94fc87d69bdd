// The course site's page code: opening a notebook does not make it "changed".
//
// When a notebook opens, JupyterLab writes the kernel's name (metadata.kernelspec: the course's
// files name the CPython kernel they are tested with, the site runs "Python (Pyodide)") and,
// once the kernel answers, its language_info into the notebook. That marks the notebook dirty,
// and two minutes later autosave stores it in the browser: a notebook the student only read
// becomes a saved copy, which shadows the course's file (course updates then have to ask). A
// change of those two metadata keys on a notebook that had no changes leaves it without
// changes; the first real edit marks it dirty as before, and its save carries the new metadata.
(function () {
  'use strict';
  const site = window.courseSite;
  const KERNEL_KEYS = new Set(['kernelspec', 'language_info']);
  const watched = new WeakSet();

  const text = (source) => (Array.isArray(source) ? source.join('') : String(source || ''));
  const sameCells = (a, b) => a.length === b.length
    && a.every((cell, i) => cell.cell_type === b[i].cell_type && text(cell.source) === text(b[i].source));

  function watch(app, panel) {
    const model = panel.model;
    if (!model || !model.metadataChanged || watched.has(model)) return;
    watched.add(model);
    // the model sets dirty right after it emits metadataChanged: note the state before, undo after
    model.metadataChanged.connect((_, change) => {
      if (!KERNEL_KEYS.has(change.key)) return;
      const wasClean = !model.dirty;
      queueMicrotask(() => { if (wasClean) model.dirty = false; });
    });
    // written before we saw the panel (the kernelspec is set while it opens): dirty, but its
    // cells are the stored file's, so nothing but that metadata changed
    panel.context.ready.then(async () => {
      if (!model.dirty) return;
      const stored = await app.serviceManager.contents.get(panel.context.path, { content: true });
      if (model.dirty && stored.content && sameCells(model.toJSON().cells, stored.content.cells || [])) {
        model.dirty = false;
      }
    }).catch(() => {});
  }

  function scan(app) {
    for (const widget of app.shell.widgets('main')) {
      if (widget.model && widget.content && widget.sessionContext && widget.context) watch(app, widget);
    }
  }

  site.app().then((app) => {
    scan(app);
    app.shell.layoutModified.connect(() => scan(app));
    app.shell.currentChanged && app.shell.currentChanged.connect(() => scan(app));
  });
})();
