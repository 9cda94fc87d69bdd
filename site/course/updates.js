// Course updates: tell a student whose saved copy of a notebook predates a newer published
// version, and let them choose what to do.
//
// Why this is needed: JupyterLite keeps a student's saved notebook in the browser's storage,
// and that copy shadows the site's file for good, so an instructor's fix never reaches a student
// who saved. (JupyterLite's tracker: issues 407, 638, 694, 1067, 1706, demo 11.)
//
// What the build records (site/coursesite/versions.py): static/course/versions.json with, per
// published notebook, its sha256, publication time and cell fingerprints; the same under the key
// `course_version` in the notebook's contents-index entry, which JupyterLite copies into the
// stored record on the first save. So a saved copy knows the version it started from.
//
// What a student sees:
//   - opening an outdated saved notebook: a notice with three choices:
//       "Open the new version"  their copy is renamed to "<name> (my copy, <date>).ipynb" in the
//                               same folder (nothing is overwritten), then the published one opens;
//       "Keep mine"             remembered for this path and this published version: asked again
//                               only when a still newer version is published;
//       "See what changed"      a cell-by-cell comparison of their copy with the new version;
//   - at start, a notice listing outdated saved notebooks that are not open, and a mark on each in
//     the file browser.
// A notebook the student never saved needs nothing: it always shows the published file. To make
// sure that is the newest one, the page asks the server to revalidate the course's files and
// contents index instead of trusting the HTTP cache (GitHub Pages sends max-age=600).
(function () {
  'use strict';
  const site = window.courseSite;
  const updates = (site.updates = {});
  const INDEX_KEY = 'course_version';           // site/coursesite/versions.py INDEX_KEY
  const KEPT_KEY = 'course-updates-kept';       // localStorage: {path: published sha256 kept}

  // ------------------------------------------------------------------ fresh course files

  // JupyterLite reads files/<path> and api/contents/**/all.json with a plain fetch(), which the
  // HTTP cache may answer with a copy up to max-age old. 'no-cache' makes the browser ask the
  // server every time (a cheap 304 when nothing changed). Installed before JupyterLite's bundle
  // loads; the drive looks `fetch` up at call time, so it gets this wrapper.
  const freshPrefixes = [site.siteUrl('files/'), site.siteUrl('api/contents/')];
  const pageFetch = window.fetch;
  window.fetch = function (input, init) {
    try {
      const url = typeof input === 'string' || input instanceof URL ? String(input) : input.url;
      const absolute = new URL(url, window.location.href).href;
      const method = ((init && init.method) || (input instanceof Request && input.method) || 'GET').toUpperCase();
      if (method === 'GET' && !(init && init.cache) && freshPrefixes.some((p) => absolute.startsWith(p))) {
        init = { ...(init || {}), cache: 'no-cache' };
      }
    } catch (e) {
      // never break a request because of this wrapper
    }
    return pageFetch.call(this, input, init);
  };

  // ------------------------------------------------------------------ small helpers

  // FNV-1a (32 bit) of cell_type + "\n" + source in UTF-8: the same as versions.py
  // cell_fingerprint. Only used to match cells for the comparison.
  const encoder = new TextEncoder();
  function fingerprint(cell) {
    let source = cell.source || '';
    if (Array.isArray(source)) source = source.join('');
    const bytes = encoder.encode(`${cell.cell_type || ''}\n${source}`.replace(/\r\n/g, '\n'));
    let h = 0x811c9dc5;
    for (const b of bytes) h = Math.imul(h ^ b, 0x01000193) >>> 0;
    return h.toString(16).padStart(8, '0');
  }
  updates.fingerprint = fingerprint;

  const cellText = (cell) => (Array.isArray(cell.source) ? cell.source.join('') : cell.source || '');
  const sameList = (a, b) => Array.isArray(a) && Array.isArray(b) && a.length === b.length && a.every((x, i) => x === b[i]);
  const baseName = site.baseName;
  const dirName = (path) => path.split('/').slice(0, -1).join('/');
  const joinPath = (dir, name) => (dir ? `${dir}/${name}` : name);

  function day(iso) {
    const d = new Date(iso);
    return isNaN(d) ? '' : d.toLocaleDateString(undefined, { year: 'numeric', month: 'short', day: 'numeric' });
  }
  function dayTime(iso) {
    const d = new Date(iso);
    return isNaN(d) ? '' : d.toLocaleString(undefined, { year: 'numeric', month: 'short', day: 'numeric', hour: '2-digit', minute: '2-digit' });
  }
  const isoDay = (iso) => { const d = new Date(iso); return isNaN(d) ? new Date().toISOString().slice(0, 10) : d.toISOString().slice(0, 10); };

  function keptChoices() {
    try { return JSON.parse(localStorage.getItem(KEPT_KEY) || '{}'); } catch (e) { return {}; }
  }
  function keep(path, sha256) {
    const kept = keptChoices();
    kept[path] = sha256;
    try { localStorage.setItem(KEPT_KEY, JSON.stringify(kept)); } catch (e) { /* then it asks again next time */ }
  }

  const openDocuments = site.openDocuments;

  function currentPath() {
    const w = site.currentDocument(app);
    return w ? w.context.path : null;
  }

  function fetchVersions() {
    return fetch(site.siteUrl('static/course/versions.json'), { cache: 'no-cache' })
      .then((r) => (r.ok ? r.json() : null))
      .catch(() => null);
  }

  function fetchPublished(path) {
    const url = site.siteUrl('files/' + path.split('/').map(encodeURIComponent).join('/'));
    return fetch(url, { cache: 'no-cache' }).then((r) => {
      if (!r.ok) throw new Error(`${path}: HTTP ${r.status}`);
      return r.json();
    });
  }

  // ------------------------------------------------------------------ which copies are outdated

  // The state of one published notebook in this browser:
  //   'fresh'    never saved here: the site's file shows (always the newest)
  //   'current'  saved, and the published cells have not changed since the version it started from
  //              (or the copy already has the published cells)
  //   'kept'     outdated, but the student chose "Keep mine" for this published version
  //   'outdated' saved from an older version (base known), or saved before the course recorded
  //              versions and different from the published one (base null)
  async function stateOf(storage, path, published) {
    let record = null;
    try { record = await storage.getItem(path); } catch (e) { return { state: 'unknown' }; }
    if (!record || record.type !== 'notebook' || !record.content || !Array.isArray(record.content.cells)) {
      return { state: 'fresh' };
    }
    const mine = record.content.cells.map(fingerprint);
    const base = record[INDEX_KEY] || null;
    if (sameList(mine, published.cells)) return { state: 'current' };
    if (base && (base.sha256 === published.sha256 || sameList(base.cells, published.cells))) {
      return { state: 'current' };
    }
    const state = keptChoices()[path] === published.sha256 ? 'kept' : 'outdated';
    return { state, record, base, published, path };
  }

  async function allStates(app, versions) {
    const storage = await app.serviceManager.contents.defaultDrive.storage;
    const states = {};
    for (const [path, published] of Object.entries(versions.notebooks || {})) {
      states[path] = await stateOf(storage, path, published);
    }
    return states;
  }

  // ------------------------------------------------------------------ the checks

  let app = null;
  let startVersions = null;        // versions.json as this page started with it
  let states = {};
  const shownThisPage = new Set(); // notices the student closed with "Later" stay closed
  let checking = null;

  updates.states = () => states;

  // Recompute every state (a few IndexedDB reads), then refresh the marks and notices.
  async function check() {
    const versions = await fetchVersions();
    if (!versions || !versions.notebooks) return;
    if (!startVersions) startVersions = versions;
    if (versions.id !== startVersions.id) {
      newBuildWhileOpen();
      return;
    }
    states = await allStates(app, versions);
    markFileBrowser();
    // The notebook in front gets the question; the others are listed in one notice.
    const current = currentPath();
    for (const path of Object.keys(states)) {
      if (path === current) noticeForOpen(path);
      else if (document.querySelector(`[data-course-notice="${CSS.escape(`course-update:${path}`)}"][data-course-state="outdated"]`)) {
        site.clearNotice(`course-update:${path}`);   // not in front: the list and the file browser say it
      }
    }
    listOthers(current);
  }

  // One check at a time; a request that comes while one runs (say, another notebook came to
  // the front) gets a new check after it, so no change is missed.
  let again = false;
  function recheck() {
    if (checking) {
      again = true;
      return checking;
    }
    checking = check().catch((e) => console.warn('course updates: check failed', e))
      .finally(() => {
        checking = null;
        if (again) { again = false; recheck(); }
      });
    return checking;
  }
  // A check that starts now (after any under way, which may have read the state before the
  // latest change); resolves once its marks and notices are shown.
  updates.check = async () => {
    while (checking) await checking;
    return recheck();
  };

  // The page's contents index is read once per page life: a build published while the page is
  // open is only seen after a reload.
  function newBuildWhileOpen() {
    site.notice('course-updates-reload', {
      level: 'info',
      title: 'A new version of the course was published',
      body: '<p>Save your work (Ctrl+S), then reload the page to see the new version. '
        + 'Notebooks you saved stay as they are; you will be asked about each one.</p>',
      actions: [{ label: 'Reload now', primary: true, run: () => window.location.reload() },
                { label: 'Later', run: () => site.clearNotice('course-updates-reload') }],
    });
  }

  // A notice for an open notebook whose saved copy is outdated.
  function noticeForOpen(path) {
    const info = states[path];
    const id = `course-update:${path}`;
    if (!info || info.state !== 'outdated') {
      if (document.querySelector(`[data-course-notice="${CSS.escape(id)}"][data-course-state="outdated"]`)) site.clearNotice(id);
      return;
    }
    if (shownThisPage.has(id)) return;
    if (document.querySelector(`[data-course-notice="${CSS.escape(id)}"][data-course-state="outdated"]`)) return;
    const name = baseName(path);
    const copy = copyName(path, info.record);
    // dates, with the time when both versions are of the same day
    const sameDay = info.base && day(info.base.published) === day(info.published.published);
    const when = (iso) => site.escape(sameDay ? dayTime(iso) : day(iso));
    const since = info.base
      ? `<p>This tab shows your saved copy (last saved ${site.escape(dayTime(info.record.last_modified))}), `
        + `which you started from the version of ${when(info.base.published)}. `
        + `The course published a newer version on ${when(info.published.published)}.</p>`
      : `<p>This tab shows your saved copy (last saved ${site.escape(dayTime(info.record.last_modified))}). `
        + `It was saved before the course recorded versions, and it differs from the version `
        + `published on ${site.escape(day(info.published.published))}.</p>`;
    const el = site.notice(id, {
      level: 'warning',
      title: `A newer version of ${name} is available`,
      body: since
        + `<p><b>Open the new version</b>: your copy stays, renamed to “${site.escape(baseName(copy))}”.<br>`
        + `<b>Keep mine</b>: keep working on your copy; you will be asked again only if the course publishes another version.</p>`,
      actions: [
        { label: 'Open the new version', primary: true, run: () => openNewVersion(path) },
        { label: 'Keep mine', run: () => keepMine(path) },
        { label: 'See what changed', run: () => showChanges(path) },
      ],
    });
    el.dataset.courseState = 'outdated';
    el.dataset.coursePath = path;
  }

  // One notice for the outdated saved notebooks other than the one in front.
  function listOthers(current) {
    const paths = Object.keys(states).filter((p) => states[p].state === 'outdated' && p !== current);
    const id = 'course-updates';
    if (!paths.length || shownThisPage.has(id)) {
      if (!paths.length) site.clearNotice(id);
      return;
    }
    const body = document.createElement('div');
    const p = document.createElement('p');
    const other = current ? 'other ' : '';
    p.textContent = paths.length === 1
      ? `The course published a newer version of ${current ? 'another' : 'a'} notebook you saved. Open it to choose what to do:`
      : `The course published newer versions of ${paths.length} ${other}notebooks you saved. Open one to choose what to do:`;
    const list = document.createElement('ul');
    list.style.margin = '4px 0';
    for (const path of paths) {
      const li = document.createElement('li');
      const a = document.createElement('a');
      a.href = '#';
      a.textContent = path;
      a.dataset.coursePath = path;
      a.addEventListener('click', (e) => { e.preventDefault(); app.commands.execute('docmanager:open', { path }); });
      li.append(a, ` (new version of ${day(states[path].published.published)})`);
      list.appendChild(li);
    }
    const hint = document.createElement('p');
    hint.textContent = 'They are marked “new version” in the file browser. Nothing changes until you choose.';
    body.append(p, list, hint);
    site.notice(id, {
      level: 'info',
      title: 'Course updates',
      body,
      actions: [{ label: 'Later', run: () => { shownThisPage.add(id); site.clearNotice(id); } }],
    });
  }

  // ------------------------------------------------------------------ the file browser

  const BADGE_STYLE = `
    .jp-DirListing-item[data-course-update] .jp-DirListing-itemText::after {
      content: 'new version'; margin-left: 6px; padding: 0 5px; border-radius: 3px;
      font-size: 10px; background: #d08a00; color: #fff; vertical-align: 1px; }
  `;

  // The folder the default file browser shows ('' = the site's root). Through the plugin
  // registry (Lumino 2), as no token is at hand; the root if that ever fails.
  function fileBrowserFolder() {
    try {
      const plugin = app.pluginRegistry._plugins.get('@jupyterlab/filebrowser-extension:default-file-browser');
      return (plugin && plugin.service && plugin.service.model.path) || '';
    } catch (e) {
      return '';
    }
  }

  // Idempotent, so that the MutationObserver it runs under settles after one more pass.
  function markFileBrowser() {
    const folder = fileBrowserFolder();
    for (const item of document.querySelectorAll('.jp-DirListing-item')) {
      const text = item.querySelector('.jp-DirListing-itemText');
      if (!text) continue;
      const path = joinPath(folder, text.textContent.trim());
      const info = states[path];
      const outdated = !!info && info.state === 'outdated';
      const tip = outdated ? `A newer version of this notebook was published on ${day(info.published.published)}. Open it to choose.\n` : '';
      if (outdated) {
        if (item.dataset.courseUpdate !== path) item.dataset.courseUpdate = path;
        if (!item.title.startsWith(tip)) item.title = tip + item.title.replace(/^A newer version[^\n]*\n/, '');
      } else if (item.dataset.courseUpdate !== undefined) {
        delete item.dataset.courseUpdate;
        item.title = item.title.replace(/^A newer version[^\n]*\n/, '');
      }
    }
  }

  function watchFileBrowser() {
    const style = document.createElement('style');
    style.textContent = BADGE_STYLE;
    document.head.appendChild(style);
    let queued = false;
    new MutationObserver(() => {
      if (queued) return;
      queued = true;
      requestAnimationFrame(() => { queued = false; markFileBrowser(); });
    }).observe(document.body, { childList: true, subtree: true, characterData: true });
  }

  // ------------------------------------------------------------------ the three choices

  // "<name> (my copy, <day of the last save>).ipynb", or with ", 2", ", 3" if that name is taken.
  function copyName(path, record, n = 1) {
    const name = baseName(path);
    const dot = name.lastIndexOf('.');
    const stem = dot > 0 ? name.slice(0, dot) : name;
    const ext = dot > 0 ? name.slice(dot) : '';
    const suffix = n > 1 ? `, ${n}` : '';
    return joinPath(dirName(path), `${stem} (my copy, ${isoDay(record && record.last_modified)}${suffix})${ext}`);
  }

  async function exists(path) {
    try { await app.serviceManager.contents.get(path, { content: false }); return true; } catch (e) { return false; }
  }

  async function freeCopyName(path, record) {
    for (let n = 1; n < 100; n++) {
      const candidate = copyName(path, record, n);
      if (!(await exists(candidate))) return candidate;
    }
    throw new Error('no free name for the copy');
  }

  // Close a document widget; resolves once it is gone.
  function closeWidget(w) {
    return new Promise((resolve) => {
      if (w.isDisposed) return resolve();
      w.disposed.connect(() => resolve());
      w.close();
    });
  }

  async function openNewVersion(path) {
    const id = `course-update:${path}`;
    shownThisPage.add(id);
    site.notice(id, { level: 'info', title: `Getting the new version of ${baseName(path)}…`, body: '' });
    const info = states[path];
    let copy;
    try {
      // Unsaved edits go into the student's copy first: nothing of theirs is dropped.
      for (const w of openDocuments(app, path)) {
        if (w.context.model.dirty) await w.context.save();
      }
      for (const w of openDocuments(app, path)) await closeWidget(w);
      copy = await freeCopyName(path, info.record);
      // rename moves the stored record (with its course_version) to the new name; the
      // published file then shows at the old path again
      await app.serviceManager.contents.rename(path, copy);
    } catch (e) {
      site.notice(id, {
        level: 'error',
        title: `Could not switch ${baseName(path)} to the new version`,
        body: `<p>${site.escape(e && e.message ? e.message : e)}</p><p>Your copy is unchanged. `
          + 'Download it (File → Download) to be safe, then try again after a reload.</p>',
        actions: [{ label: 'Close', run: () => site.clearNotice(id) }],
      });
      return;
    }
    await app.commands.execute('docmanager:open', { path });
    const el = site.notice(id, {
      level: 'info',
      title: `You now have the new version of ${baseName(path)}`,
      body: `<p>Your own copy is kept as “${site.escape(baseName(copy))}” in the same folder.</p>`,
      actions: [
        { label: 'Open my copy', run: () => { site.clearNotice(id); app.commands.execute('docmanager:open', { path: copy }); } },
        { label: 'OK', primary: true, run: () => site.clearNotice(id) },
      ],
    });
    el.dataset.courseState = 'switched';
    el.dataset.courseCopy = copy;
    await recheck();
  }

  function keepMine(path) {
    const info = states[path];
    keep(path, info.published.sha256);
    info.state = 'kept';
    const id = `course-update:${path}`;
    site.clearNotice(id);
    closeChanges();
    markFileBrowser();
    listOthers(currentPath());
  }

  // ------------------------------------------------------------------ "See what changed"

  // Longest common subsequence alignment of two lists by equality: a list of
  // ['same', i, j] | ['a', i] | ['b', j], in order.
  function align(a, b) {
    const n = a.length, m = b.length;
    const L = Array.from({ length: n + 1 }, () => new Uint32Array(m + 1));
    for (let i = n - 1; i >= 0; i--) {
      for (let j = m - 1; j >= 0; j--) {
        L[i][j] = a[i] === b[j] ? L[i + 1][j + 1] + 1 : Math.max(L[i + 1][j], L[i][j + 1]);
      }
    }
    const ops = [];
    let i = 0, j = 0;
    while (i < n && j < m) {
      if (a[i] === b[j]) { ops.push(['same', i++, j++]); } else if (L[i + 1][j] >= L[i][j + 1]) { ops.push(['a', i++]); } else { ops.push(['b', j++]); }
    }
    while (i < n) ops.push(['a', i++]);
    while (j < m) ops.push(['b', j++]);
    return ops;
  }

  // The rows of the comparison, each {kind, mine?, theirs?}:
  //   same     unchanged (runs of them are folded)
  //   changed  a course cell the new version changed (the old text is in your copy)
  //   new      a cell the new version added
  //   removed  a course cell the new version removed (it is still in your copy)
  //   yours    a cell you added or edited: only in your copy
  //   edited   a course cell of the version you started from that your copy no longer has as is
  //            (you edited or deleted it); the new version has it
  // Without the version the copy started from (saved before versions were recorded), the
  // differences are only 'mine' (only in your copy) and 'theirs' (only in the new version).
  function compare(mineCells, newCells, baseCells) {
    const a = mineCells.map(fingerprint), b = newCells.map(fingerprint);
    const base = baseCells ? new Set(baseCells) : null;
    const rows = [];
    let gapA = [], gapB = [];
    const flush = () => {
      if (!base) {
        for (const i of gapA) rows.push({ kind: 'mine', mine: mineCells[i] });
        for (const j of gapB) rows.push({ kind: 'theirs', theirs: newCells[j] });
      } else {
        const oldCourse = gapA.filter((i) => base.has(a[i]));
        const newCourse = gapB.filter((j) => !base.has(b[j]));
        const paired = Math.min(oldCourse.length, newCourse.length);
        const pairOf = new Map(oldCourse.slice(0, paired).map((i, k) => [i, newCourse[k]]));
        const pairedB = new Set(newCourse.slice(0, paired));
        for (const i of gapA) {
          if (pairOf.has(i)) rows.push({ kind: 'changed', mine: mineCells[i], theirs: newCells[pairOf.get(i)] });
          else if (base.has(a[i])) rows.push({ kind: 'removed', mine: mineCells[i] });
          else rows.push({ kind: 'yours', mine: mineCells[i] });
        }
        for (const j of gapB) {
          if (pairedB.has(j)) continue;
          rows.push({ kind: base.has(b[j]) ? 'edited' : 'new', theirs: newCells[j] });
        }
      }
      gapA = []; gapB = [];
    };
    for (const op of align(a, b)) {
      if (op[0] === 'same') { flush(); rows.push({ kind: 'same', mine: mineCells[op[1]], theirs: newCells[op[2]] }); } else if (op[0] === 'a') gapA.push(op[1]); else gapB.push(op[1]);
    }
    flush();
    return rows;
  }
  updates.compare = compare;

  const KIND_LABELS = {
    changed: 'Changed by the course',
    new: 'New in this version',
    removed: 'Removed in this version (still in your copy)',
    yours: 'Yours: only in your copy',
    edited: 'A course cell you edited or deleted (the new version has the course’s text)',
    mine: 'Only in your copy',
    theirs: 'Only in the new version',
  };

  const DIFF_STYLE = `
    #course-diff { position: fixed; inset: 5vh 8vw; z-index: 100001; background: #fff; color: #222;
      border-radius: 8px; box-shadow: 0 4px 30px rgba(0,0,0,.4); display: flex; flex-direction: column;
      font-family: -apple-system, BlinkMacSystemFont, 'Segoe UI', Helvetica, Arial, sans-serif; font-size: 14px; }
    #course-diff header { padding: 12px 16px; border-bottom: 1px solid #ddd; }
    #course-diff header h2 { margin: 0 0 4px; font-size: 17px; }
    #course-diff .course-diff-rows { overflow: auto; padding: 8px 16px; flex: 1; }
    #course-diff footer { padding: 10px 16px; border-top: 1px solid #ddd; display: flex; gap: 8px; flex-wrap: wrap; }
    #course-diff footer button { font: inherit; padding: 4px 12px; border-radius: 4px; border: 1px solid #888; background: #f4f4f4; cursor: pointer; }
    #course-diff footer button.primary { background: #2f6fb3; border-color: #2f6fb3; color: #fff; }
    .course-diff-row { margin: 8px 0; border-left: 5px solid #bbb; padding: 2px 0 2px 10px; }
    .course-diff-row[data-kind=same] { color: #777; border-left-color: #e3e3e3; font-style: italic; }
    .course-diff-row[data-kind=changed], .course-diff-row[data-kind=theirs] { border-left-color: #d08a00; }
    .course-diff-row[data-kind=new] { border-left-color: #2e7d32; }
    .course-diff-row[data-kind=removed] { border-left-color: #c62828; }
    .course-diff-row[data-kind=yours], .course-diff-row[data-kind=mine], .course-diff-row[data-kind=edited] { border-left-color: #2f6fb3; }
    .course-diff-label { font-weight: 600; font-size: 12px; text-transform: uppercase; letter-spacing: .03em; }
    .course-diff-row pre { margin: 4px 0; padding: 6px 8px; background: #f7f7f7; border-radius: 4px;
      white-space: pre-wrap; word-break: break-word; font-size: 12.5px; max-height: 24em; overflow: auto; }
    .course-diff-row pre .del { background: #fde2e2; text-decoration: line-through; }
    .course-diff-row pre .ins { background: #dff3e0; }
  `;

  // A cell's text as a <pre>; with `old`, a line diff against that older text (its lines that
  // are gone struck out, the new ones highlighted).
  function cellPre(cell, old) {
    const pre = document.createElement('pre');
    const lines = cellText(cell).split('\n');
    const oldLines = old ? cellText(old).split('\n') : null;
    if (!oldLines || lines.length * oldLines.length > 250000) {
      pre.textContent = cellText(cell);
      return pre;
    }
    for (const op of align(oldLines, lines)) {
      const line = document.createElement('span');
      line.style.display = 'block';
      if (op[0] === 'same') line.textContent = lines[op[2]] || ' ';
      else if (op[0] === 'a') { line.className = 'del'; line.textContent = oldLines[op[1]] || ' '; }
      else { line.className = 'ins'; line.textContent = lines[op[1]] || ' '; }
      pre.appendChild(line);
    }
    return pre;
  }

  function rowElement(row, count) {
    const el = document.createElement('div');
    el.className = 'course-diff-row';
    el.dataset.kind = row.kind;
    const label = document.createElement('div');
    label.className = 'course-diff-label';
    if (row.kind === 'same') {
      label.textContent = count === 1 ? '1 unchanged cell' : `${count} unchanged cells`;
      el.appendChild(label);
      return el;
    }
    label.textContent = KIND_LABELS[row.kind];
    el.appendChild(label);
    if (row.kind === 'changed') {
      el.appendChild(cellPre(row.theirs, row.mine));   // the new text, lines of the old one struck out
    } else {
      el.appendChild(cellPre(row.mine || row.theirs));
    }
    const type = (row.mine || row.theirs).cell_type;
    if (type && type !== 'code') el.firstChild.textContent += ` · ${type}`;
    return el;
  }

  function summaryText(rows) {
    const n = (k) => rows.filter((r) => r.kind === k).length;
    const parts = [];
    const add = (k, one, many) => { const c = n(k); if (c) parts.push(c === 1 ? one : many.replace('#', c)); };
    add('changed', '1 cell changed by the course', '# cells changed by the course');
    add('new', '1 new cell', '# new cells');
    add('removed', '1 cell removed', '# cells removed');
    add('yours', '1 cell of yours', '# cells of yours');
    add('edited', '1 course cell you edited or deleted', '# course cells you edited or deleted');
    add('mine', '1 cell only in your copy', '# cells only in your copy');
    add('theirs', '1 cell only in the new version', '# cells only in the new version');
    return parts.length ? parts.join(', ') + '.' : 'The cells are the same.';
  }

  function closeChanges() {
    const el = document.getElementById('course-diff');
    if (el) el.remove();
  }

  async function showChanges(path) {
    const info = states[path];
    closeChanges();
    let published;
    try { published = await fetchPublished(path); } catch (e) {
      site.notice(`course-update-diff:${path}`, { level: 'error', title: 'Could not load the new version', body: site.escape(e.message), actions: [{ label: 'Close', run: () => site.clearNotice(`course-update-diff:${path}`) }] });
      return;
    }
    // The copy as the student has it now: the open tab's content (with unsaved edits) if open.
    const open = openDocuments(app, path)[0];
    const mineCells = open ? open.context.model.toJSON().cells : info.record.content.cells;
    const rows = compare(mineCells, published.cells || [], info.base ? info.base.cells : null);

    if (!document.getElementById('course-diff-style')) {
      const style = document.createElement('style');
      style.id = 'course-diff-style';
      style.textContent = DIFF_STYLE;
      document.head.appendChild(style);
    }
    const panel = document.createElement('div');
    panel.id = 'course-diff';
    panel.dataset.coursePath = path;
    panel.setAttribute('role', 'dialog');
    panel.setAttribute('aria-label', `What changed in ${path}`);
    const header = document.createElement('header');
    const h = document.createElement('h2');
    h.textContent = `What changed in ${baseName(path)}`;
    const sub = document.createElement('div');
    sub.className = 'course-diff-summary';
    sub.textContent = `Your copy compared with the version published on ${day(info.published.published)}: ${summaryText(rows)}`
      + (info.base ? '' : ' (Your copy was saved before the course recorded versions, so it cannot tell your own cells from older course cells.)');
    header.append(h, sub);
    const body = document.createElement('div');
    body.className = 'course-diff-rows';
    for (let k = 0; k < rows.length; k++) {
      if (rows[k].kind === 'same') {
        let end = k;
        while (end + 1 < rows.length && rows[end + 1].kind === 'same') end++;
        body.appendChild(rowElement(rows[k], end - k + 1));
        k = end;
      } else {
        body.appendChild(rowElement(rows[k]));
      }
    }
    const footer = document.createElement('footer');
    const button = (label, run, primary) => {
      const b = document.createElement('button');
      b.type = 'button';
      b.textContent = label;
      if (primary) b.className = 'primary';
      b.addEventListener('click', run);
      footer.appendChild(b);
    };
    button('Open the new version (keep my copy under another name)', () => { closeChanges(); openNewVersion(path); }, true);
    button('Keep mine', () => keepMine(path));
    button('Close', closeChanges);
    panel.append(header, body, footer);
    panel.addEventListener('keydown', (e) => { if (e.key === 'Escape') closeChanges(); });
    document.body.appendChild(panel);
    panel.tabIndex = -1;
    panel.focus();
  }

  // ------------------------------------------------------------------ start

  async function start() {
    app = await site.app();
    await app.restored;
    watchFileBrowser();
    // a notebook opened later, and the student's own saves, renames and deletes; connected before
    // the first check, since a restored notebook may come to the front while that check runs
    let queued = null;
    const soon = () => { clearTimeout(queued); queued = setTimeout(recheck, 300); };
    for (const signal of [app.shell.currentChanged, app.shell.layoutModified]) {
      if (signal && signal.connect) signal.connect(soon);
    }
    app.serviceManager.contents.fileChanged.connect(soon);
    await recheck();
  }
  updates.ready = start().catch((e) => console.warn('course updates: not started', e));
})();
