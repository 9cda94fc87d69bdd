// Browser storage: say plainly when the student's work cannot be kept, and when two tabs edit
// the same notebook.
//
// JupyterLite keeps every saved notebook in the browser's IndexedDB (one database per site,
// shared by all its tabs). Three things can go wrong without a word from JupyterLite:
//
//   1. No usable storage (a private window that refuses IndexedDB, storage turned off, the
//      disk or the site's quota full): saves fail or vanish with the tab. Checked at start with
//      a small real write, the browser's quota estimate, and the storage driver JupyterLite got
//      (localforage falls back to localStorage, about 5 MB, without telling anyone).
//   2. A save fails (QuotaExceededError...): JupyterLab shows "File Save Error" and nothing
//      about what to do. We add a notice with a button that downloads the notebook as it is in
//      the tab, unsaved edits included. (JupyterLite's own File > Download saves first, so it
//      fails too while saving fails.)
//   3. Two tabs with the same notebook: both write the same stored record. JupyterLab checks
//      before each save whether the file changed since this tab last read or saved it, and if
//      so asks ("File Changed": Overwrite / Revert / Cancel). We warn earlier: when another tab
//      opens or saves a notebook this tab has open (a BroadcastChannel between the site's tabs).
(function () {
  'use strict';
  const site = window.courseSite;
  const storage = (site.storage = { findings: [] });
  const MB = 1024 * 1024;
  const LOW_SPACE = 5 * MB;            // less than this left for the site: saves may soon fail

  const baseName = site.baseName;

  const openDocuments = site.openDocuments;

  // Download a document as it is in the page (unsaved edits included), without saving.
  function downloadFromPage(widget) {
    const model = widget.context.model;
    const isNotebook = widget.context.path.endsWith('.ipynb');
    const text = isNotebook ? JSON.stringify(model.toJSON(), null, 1) : model.toString();
    const blob = new Blob([text], { type: isNotebook ? 'application/x-ipynb+json' : 'text/plain' });
    const a = document.createElement('a');
    a.href = URL.createObjectURL(blob);
    a.download = baseName(widget.context.path);
    document.body.appendChild(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(a.href), 10000);
  }
  storage.downloadFromPage = downloadFromPage;

  function downloadAction(app) {
    return {
      label: 'Download this notebook',
      primary: true,
      run: () => {
        const w = site.currentDocument(app) || openDocuments(app)[0];
        if (w) downloadFromPage(w);
      },
    };
  }

  const errorName = (e) => (e && (e.name || (e.constructor && e.constructor.name))) || 'Error';
  const isQuota = (e) => /quota/i.test(`${errorName(e)} ${e && e.message}`);

  // ------------------------------------------------------------------ 1. usable storage?

  // A small real write into a database of our own: what a save needs, without touching
  // JupyterLite's. Resolves {ok: true} | {ok: false, error} | {ok: null} (no answer in 10 s).
  function probeIndexedDB() {
    return new Promise((resolve) => {
      const done = (result) => { clearTimeout(timer); resolve(result); };
      const timer = setTimeout(() => resolve({ ok: null }), 10000);
      let request;
      try {
        if (!window.indexedDB) return done({ ok: false, error: new Error('this browser gives the page no IndexedDB') });
        request = indexedDB.open('course-storage-probe', 1);
      } catch (e) {
        return done({ ok: false, error: e });
      }
      request.onupgradeneeded = () => request.result.createObjectStore('probe');
      request.onerror = () => done({ ok: false, error: request.error });
      request.onsuccess = () => {
        const db = request.result;
        try {
          const tx = db.transaction('probe', 'readwrite');
          tx.objectStore('probe').put('x'.repeat(16 * 1024), 'probe');   // about a small notebook
          tx.oncomplete = () => { db.close(); done({ ok: true }); };
          tx.onabort = () => { db.close(); done({ ok: false, error: tx.error }); };
        } catch (e) {
          db.close();
          done({ ok: false, error: e });
        }
      };
    });
  }

  async function estimate() {
    try {
      if (navigator.storage && navigator.storage.estimate) return await navigator.storage.estimate();
    } catch (e) { /* not available: no finding */ }
    return null;
  }

  // What JupyterLite's contents storage runs on: 'asyncStorage' (IndexedDB), 'localStorageWrapper'
  // (localforage's silent fallback), 'memoryStorageDriver', or null if none works.
  async function contentsDriver(app) {
    try {
      const lf = await app.serviceManager.contents.defaultDrive.storage;
      await lf.ready();
      return lf.driver();
    } catch (e) {
      return null;
    }
  }

  // File > Download saves first in JupyterLite, so it fails where saving fails: there, only our
  // button (which downloads what the tab shows) works.
  const whatToDo = (savingWorks) => '<p><b>What to do:</b> download each notebook you change before you close the tab '
    + (savingWorks ? '(File → Download, or the button below)' : '(with the button below: File → Download fails here, it saves first)')
    + '; or open the site in a normal, not private, window; or free space on the disk (or clear other sites’ data), then reload.</p>';

  function storageNotice(app, kind, detail) {
    const texts = {
      none: ['Your work cannot be saved in this browser',
        '<p>This browser does not let the site store files: it may be a private window, site data may be '
        + 'turned off, or the disk is full. You can read and run the notebooks, but saving fails and '
        + 'your changes are lost when you close this tab.</p>'],
      full: ['Browser storage is full: saving will fail',
        '<p>The browser refused to store even a small file for this site (storage full). You can read and '
        + 'run the notebooks, but saving fails and your changes are lost when you close this tab.</p>'],
      low: ['Browser storage is almost full',
        `<p>Only ${detail} is left for this site’s files in this browser. Saving a notebook may soon fail.</p>`],
      fallback: ['Saving is limited in this browser',
        '<p>The browser gives this site no IndexedDB, so notebooks are kept in its small local storage '
        + '(about 5 MB in all). Saving larger work will fail.</p>'],
      memory: ['Your work is kept only while this tab is open',
        '<p>This browser keeps the site’s files in memory only: they are gone when you close the tab.</p>'],
    };
    const [title, body] = texts[kind];
    const el = site.notice('course-storage', {
      level: kind === 'low' || kind === 'fallback' ? 'warning' : 'error',
      title,
      body: body + whatToDo(!(kind === 'none' || kind === 'full')),
      actions: [downloadAction(app), { label: 'Close', run: () => site.clearNotice('course-storage') }],
    });
    el.dataset.courseStorage = kind;
    storage.findings.push(kind);
  }

  async function checkStorage(app) {
    const probe = await probeIndexedDB();
    const driver = await contentsDriver(app);
    storage.driver = driver;
    storage.probe = probe.ok;
    // The driver decides first: on localforage's localStorage fallback a failed IndexedDB probe
    // is expected (there is no IndexedDB) and saving works, within about 5 MB.
    if (driver === 'memoryStorageDriver') return storageNotice(app, 'memory');
    if (driver !== null && driver !== 'asyncStorage') return storageNotice(app, 'fallback');
    if (driver === null || probe.ok === false) {
      return storageNotice(app, probe.ok === false && isQuota(probe.error) ? 'full' : 'none');
    }
    const space = await estimate();
    if (space && space.quota && space.quota - space.usage < LOW_SPACE) {
      const left = Math.max(0, space.quota - space.usage);
      storageNotice(app, 'low', left >= MB ? `${(left / MB).toFixed(1)} MB` : `${Math.round(left / 1024)} kB`);
    }
  }

  // ------------------------------------------------------------------ 2. a save fails

  function saveFailed(app, path, error) {
    const id = `course-save-failed:${path}`;
    const why = isQuota(error)
      ? 'the browser’s storage for this site is full'
      : `the browser refused to store it (${site.escape(errorName(error))}: ${site.escape(error && error.message ? error.message : error)})`;
    const el = site.notice(id, {
      level: 'error',
      title: `${baseName(path)} was not saved`,
      body: `<p>Saving failed: ${why}. Your edits are still here in this tab, but nowhere else: `
        + 'they are lost if you close or reload it.</p>'
        + '<p><b>Now:</b> download the notebook with the button below (File → Download does not work '
        + 'while saving fails: it saves first). <b>Then</b> free space (delete notebooks you no longer need '
        + 'in the file browser, or clear other sites’ data), or open the site in a normal window, and '
        + 'upload the downloaded file there.</p>',
      actions: [
        {
          label: 'Download this notebook',
          primary: true,
          run: () => { const w = openDocuments(app, path)[0]; if (w) downloadFromPage(w); },
        },
        { label: 'Close', run: () => site.clearNotice(id) },
      ],
    });
    el.dataset.coursePath = path;
  }

  // Every save of the page goes through the contents manager (the docregistry context calls
  // serviceManager.contents.save): wrapping it sees each failure and each success.
  function watchSaves(app, tabs) {
    const contents = app.serviceManager.contents;
    const save = contents.save.bind(contents);
    contents.save = async function (path, options) {
      try {
        const model = await save(path, options);
        site.clearNotice(`course-save-failed:${path}`);
        tabs.saved(path, model);
        return model;
      } catch (e) {
        saveFailed(app, path, e);
        throw e;          // JupyterLab still shows its own "File Save Error"
      }
    };
  }

  // JupyterLab makes a checkpoint (a safety copy in the same storage) when it opens a file that
  // has none. With the storage full that write fails, and JupyterLab then reports "File Load
  // Error" and starts no kernel, although the notebook itself loaded: the student could not
  // even run the course's cells. A checkpoint that cannot be stored is not worth that: we
  // answer as if it had been made (only "Revert to Checkpoint" misses it) and say why saving
  // will fail.
  function tolerateCheckpointFailures(app) {
    const contents = app.serviceManager.contents;
    const createCheckpoint = contents.createCheckpoint.bind(contents);
    contents.createCheckpoint = async function (path) {
      try {
        return await createCheckpoint(path);
      } catch (e) {
        if (!isQuota(e)) throw e;
        console.warn(`course: no checkpoint for ${path}, the browser storage is full`, e);
        if (!storage.findings.includes('full')) storageNotice(app, 'full');
        return { id: 'none', last_modified: new Date().toISOString() };
      }
    };
  }

  // ------------------------------------------------------------------ 3. two tabs

  // One channel per site (its base URL): tabs of another JupyterLite site do not share storage.
  function watchTabs(app) {
    const me = Math.random().toString(36).slice(2);
    const noop = { saved() {}, opened() {} };
    if (!window.BroadcastChannel) return noop;
    const baseUrl = JSON.parse(document.getElementById('jupyter-config-data').textContent).baseUrl || '/';
    const channel = new BroadcastChannel(`course-tabs ${baseUrl}`);
    const announced = new Set();

    function alsoOpen(path) {
      const id = `course-tab-open:${path}`;
      if (document.querySelector(`[data-course-notice="${id}"]`) || document.querySelector(`[data-course-notice="course-tab-saved:${path}"]`)) return;
      site.notice(id, {
        level: 'warning',
        title: `${baseName(path)} is also open in another tab`,
        body: '<p>Both tabs save into the same browser storage. Edit it in one tab only: if both save, '
          + 'the later save replaces the other tab’s (JupyterLab asks first, with “File Changed”).</p>',
        actions: [{ label: 'OK', run: () => site.clearNotice(id) }],
      });
    }

    function savedElsewhere(path) {
      const [w] = openDocuments(app, path);
      if (!w) return;
      site.clearNotice(`course-tab-open:${path}`);
      const id = `course-tab-saved:${path}`;
      const dirty = w.context.model.dirty;
      site.notice(id, {
        level: 'warning',
        title: `${baseName(path)} was just saved in another tab`,
        body: '<p>The copy in this tab is now older than the saved one. If you save here, JupyterLab will ask '
          + 'whether to overwrite the other tab’s version (“File Changed”).</p>'
          + (dirty ? '<p>This tab has unsaved changes: loading the other version drops them.</p>' : ''),
        actions: [
          {
            label: dirty ? 'Load the other tab’s version (drop my changes here)' : 'Load the other tab’s version',
            run: async () => { site.clearNotice(id); await w.context.revert(); },
          },
          { label: 'Keep this tab’s version', run: () => site.clearNotice(id) },
        ],
      });
    }

    channel.onmessage = ({ data }) => {
      if (!data || data.tab === me || !data.path) return;
      const here = openDocuments(app, data.path).length > 0;
      if (data.kind === 'saved' && here) savedElsewhere(data.path);
      if (data.kind === 'open' && here) {
        channel.postMessage({ kind: 'here', path: data.path, tab: me });
        alsoOpen(data.path);
      }
      if (data.kind === 'here' && here) alsoOpen(data.path);
    };

    // Announce notebooks this tab opens (once each per page).
    function scan() {
      const open = new Set(openDocuments(app).map((w) => w.context.path));
      for (const path of open) {
        if (!announced.has(path)) {
          announced.add(path);
          channel.postMessage({ kind: 'open', path, tab: me });
        }
      }
      for (const path of [...announced]) if (!open.has(path)) announced.delete(path);
    }
    app.started.then(() => {
      for (const signal of [app.shell.currentChanged, app.shell.layoutModified]) {
        if (signal && signal.connect) signal.connect(() => setTimeout(scan, 100));
      }
      scan();
    });
    return {
      saved(path, model) {
        site.clearNotice(`course-tab-saved:${path}`);
        channel.postMessage({ kind: 'saved', path, tab: me, last_modified: model && model.last_modified });
      },
    };
  }

  // ------------------------------------------------------------------ start

  async function start() {
    // The service manager exists as soon as the app does: the wrappers are in place before
    // JupyterLab opens the first document.
    const app = await site.app();
    tolerateCheckpointFailures(app);
    const tabs = watchTabs(app);
    watchSaves(app, tabs);
    await app.restored;
    await checkStorage(app);
  }
  storage.ready = start().catch((e) => console.warn('course storage checks: not started', e));
})();
