// The course site's page code: what the page says while Python starts, and when it cannot.
//
// From page open until the open notebook's kernel is idle, a notice (courseSite.notice 'startup')
// names the current step, with the elapsed seconds and a progress bar:
//   1 loading the interface   until JupyterLab has restored its layout
//   2 loading Python          Pyodide's wasm, standard library and lock file
//   3 loading packages n of m the files of the packages the kernel preloads (m: startup.json)
//   4 starting the kernel     Pyodide installs them, IPython starts
// then "Python is ready" for a moment, and it goes. Each later kernel start (a new notebook)
// shows steps 2-4 again. Pages without a kernel (the tree/ file list) show step 1 only.
//
// Where the steps come from:
// - The kernel's worker: JupyterLite creates it with `new Worker(<...>/comlink.worker.<hash>.js)`.
//   This file replaces window.Worker by a subclass that starts static/course/worker/kernel-worker.js
//   instead (written by site/coursesite/progress.py: the course's shim kernel-files.js, then
//   JupyterLite's worker unchanged) and sends it the plan. The shim reports each planned fetch
//   ({_courseStartup: {event, url}}) and keeps the files in Cache Storage for a warm start.
// - The notebooks' kernels (sessionContext status): the kernel is ready when it is idle.
//   Without the hook (no startup.json, JupyterLite changed), the steps are coarse: "loading Python
//   and its packages" until idle.
//
// When Python cannot be loaded (a network blocking the CDN, no connection, files missing) the
// notice turns into an error that says so and what to do. The signs, any of which is enough:
// the shim's fetch of a planned file fails; a check of pyodide.mjs from the page fails (a real
// fetch, when the kernel starts); the kernel's start is rejected (JupyterLite leaves it at status
// 'unknown' and raises an unhandled rejection with the message, a string); the worker script
// does not load. A merely slow start is not an error: the notice says "still loading" instead.
(function () {
  'use strict';
  const site = window.courseSite;
  if (!site) return;
  const ID = 'startup';
  const KERNEL_PLUGIN = '@jupyterlite/pyodide-kernel-extension:kernel';
  const STEPS = ['interface', 'python', 'packages', 'kernel'];
  const TITLES = {
    interface: 'Loading the interface',
    python: 'Loading Python',
    packages: 'Loading packages',
    kernel: 'Starting the kernel',
  };
  // No new file for this long: "still loading"; for the longer: a warning with what to check
  // (never an error). The plan's numbers (site/coursesite/progress.py), these without a plan.
  const quietS = () => (plan && plan.quiet_s) || 20;
  const stalledS = () => (plan && plan.stalled_s) || 90;
  const READY_SHOWN_MS = 2000;
  const KERNEL_WORKER = /pyodide-kernel-extension\/static\/(comlink|coincident)\.worker\.[0-9a-f]+\.js$/;
  const LOAD_FAILURE = /pyodide|dynamically imported module|module script failed|failed to fetch|networkerror|load failed/i;

  const now = () => performance.now();     // ms since the page opened
  // Read before JupyterLab rewrites the URL: the page opens a notebook (root page, notebooks/).
  const opensNotebook = /\.ipynb$/i.test(new URLSearchParams(window.location.search).get('path') || '');
  const history = [];                      // {step, at (s since page open), n, m}: tests, benchmark
  const state = {
    step: 'interface',     // one of STEPS, 'ready', 'failed', or null (nothing to show)
    since: 0,              // when this start began (ms); the page's open for the first
    hooked: false,         // the worker shim reports files
    files: null,           // the resolved plan of the current start (resolvePlan)
    coreDone: new Set(),
    coreBytes: {},         // url -> size of Pyodide's own files, as they come
    packagesDone: new Set(),
    fromCache: 0,
    fromNetwork: 0,
    current: null,         // {name, bytes} of the file being fetched
    lastEvent: 0,
    failure: null,         // {title, detail, host}
  };
  site.startup = { state, history };

  // ------------------------------------------------------------------ the plan (startup.json)

  let plan = null;
  fetch(site.siteUrl('static/course/startup.json'), { cache: 'no-cache' })
    .then((r) => (r.ok ? r.json() : null))
    .then((p) => { plan = p; })
    .catch(() => { plan = null; });

  function kernelSettings() {
    try {
      const config = JSON.parse(document.getElementById('jupyter-config-data').textContent);
      return (config.litePluginSettings || {})[KERNEL_PLUGIN] || {};
    } catch (err) {
      return {};
    }
  }

  // The pyodide.mjs the kernel imports: the site's setting, else the kernel's default (the CDN).
  function pyodideUrl() {
    const url = kernelSettings().pyodideUrl || (plan && plan.pyodide_url);
    return url ? new URL(url, window.location.href).href : null;
  }

  const cacheName = () => `${plan.cache} ${site.rootUrl.pathname}`;   // one per site of an origin

  function cacheKey(url, key) {
    const u = new URL(url);
    u.searchParams.set('course-key', key);
    return u.href;
  }

  // The plan with absolute URLs ("pyodide:x" is x beside pyodide.mjs).
  function resolvePlan() {
    const pyodide = pyodideUrl();
    const abs = (u) => (u.startsWith('pyodide:') ? new URL(u.slice(8), pyodide).href : site.siteUrl(u));
    const files = {};
    const core = new Set();
    const packages = new Map();          // url -> package name
    for (const f of plan.core) {
      files[abs(f.url)] = { key: f.key };
      core.add(abs(f.url));
    }
    for (const f of plan.packages) {
      files[abs(f.url)] = { key: f.key };
      packages.set(abs(f.url), f.name);
    }
    return { cache: cacheName(), files, core, packages };
  }

  // ------------------------------------------------------------------ the kernel's worker

  const NativeWorker = window.Worker;
  if (NativeWorker) {
    class CourseWorker extends NativeWorker {
      constructor(url, options) {
        const kernel = KERNEL_WORKER.test(String(url).split(/[?#]/)[0]);
        const hook = kernel && plan && plan.worker && options && options.type === 'module'
          && String(url).split(/[?#]/)[0].endsWith('/' + plan.worker.replaces);
        let files = null;
        try {
          files = hook ? resolvePlan() : null;
        } catch (err) {
          files = null;              // a plan we cannot read: JupyterLite's worker, no detail
        }
        super(files ? site.siteUrl(plan.worker.url) : url, options);
        if (files) this.postMessage({ _coursePlan: { cache: files.cache, files: files.files } });
        if (kernel) kernelWorkerStarted(this, files);
      }
    }
    window.Worker = CourseWorker;
  }

  function kernelWorkerStarted(worker, files) {
    if (state.failure) {                 // a new try (the kernel restarted): show it afresh
      state.failure = null;
      state.step = null;
    }
    // the first start counts from the page's open; a later one (a new notebook) from now
    if (state.step === null || state.step === 'ready') newStart();
    state.hooked = !!files;
    state.files = files;
    setStep('python');
    worker.addEventListener('message', (event) => {
      const message = event.data && event.data._courseStartup;
      if (message && files) fileEvent(message, files);
    });
    // A worker script that does not load (our module or JupyterLite's) fires 'error' on the
    // Worker before anything else; later errors are the kernel's own business.
    worker.addEventListener('error', (event) => {
      if (state.step === 'python' && !state.lastEvent) {
        fail('The Python kernel could not start', event.message || 'its worker script did not load');
      }
    });
    preflight();
  }

  const nameOf = (url) => decodeURIComponent(new URL(url).pathname.split('/').pop());

  function fileEvent(message, files) {
    const { event, url } = message;
    const isCore = files.core.has(url);
    if (!isCore && !files.packages.has(url)) return;
    if (!['python', 'packages', 'kernel'].includes(state.step)) return;   // e.g. a cache write ending late
    state.lastEvent = now();
    if (event === 'error') {
      const why = message.status ? `HTTP ${message.status}` : message.message || 'no answer';
      fail('Python could not be loaded', `${nameOf(url)}: ${why}`, url);
      return;
    }
    // Pyodide asks for the packages while its own files load, but the worker reports only when
    // it is free: while Python boots (compiles its wasm, starts) it is not. So the first package
    // reported means Python is up: the step is 'packages'; all m reported: 'kernel'.
    if (event === 'response' && isCore) {
      state.coreBytes[url] = message.bytes || 0;
    } else if (event === 'start' && !isCore && state.step === 'packages') {
      state.current = { name: files.packages.get(url), bytes: null };
    } else if (event === 'done') {
      (isCore ? state.coreDone : state.packagesDone).add(url);
      if (message.cached) state.fromCache += 1;
      else state.fromNetwork += 1;
      if (isCore) state.coreBytes[url] = message.bytes || state.coreBytes[url] || 0;
      if (!isCore) {
        state.current = { name: files.packages.get(url), bytes: message.bytes || null };
        setStep('packages');
        if (state.packagesDone.size >= files.packages.size) setStep('kernel');
      }
    }
    render();
  }

  // ------------------------------------------------------------------ failures

  function hostOf(url) {
    try {
      return new URL(url).host;
    } catch (err) {
      return null;
    }
  }

  // One real request for pyodide.mjs, as the kernel's import will make it (HTTP cache allowed,
  // as for the import: a copy the browser holds is a working Python). A refused connection, a
  // blocked host or an HTTP error means the import fails too; no answer yet is not a failure.
  function preflight() {
    const url = pyodideUrl();
    if (!url) return;
    // The body is read to its end, not cancelled: a cancelled body is a request the browser reports
    // as aborted (net::ERR_ABORTED), and the file is small (~20 kB) and imported next anyway.
    fetch(url, { mode: 'cors', credentials: 'same-origin' })
      .then(async (response) => {
        if (!response.ok) fail('Python could not be loaded', `pyodide.mjs: HTTP ${response.status}`, url);
        await response.arrayBuffer();
      })
      .catch((err) => fail('Python could not be loaded', `pyodide.mjs: ${err.message || err}`, url));
  }

  window.addEventListener('unhandledrejection', (event) => {
    const reason = event.reason;
    if (!starting() || typeof reason !== 'string' || / was disposed$/.test(reason)) return;
    // JupyterLite's kernel rejects its start with the error's message, a string
    const title = LOAD_FAILURE.test(reason) ? 'Python could not be loaded' : 'The Python kernel could not start';
    fail(title, reason, pyodideUrl());
  });

  function fail(title, detail, url) {
    if (state.failure || state.step === 'ready' || state.step === null) return;
    state.failure = { title, detail, host: hostOf(url || pyodideUrl()) };
    mark('failed');
    state.step = 'failed';
    render();
  }

  function failureBody({ detail, host }) {
    const e = site.escape;
    const own = host === window.location.host;
    const where = host ? ` from <b>${e(host)}</b>` : '';
    const advice = [
      own
        ? 'Reload the page. If this message comes back, tell your instructor: this site\'s copy of Python did not load.'
        : `Check your connection and reload the page. A school or company network may block
           ${host ? `<b>${e(host)}</b>` : 'the site Python comes from'}: ask for it to be allowed.`,
      own ? null : 'Use the course\'s self-hosted site if your instructor gives one: it serves Python from its own address.',
      'Download the notebook (<b>File → Download</b>) and run it in Jupyter on your computer.',
    ].filter(Boolean);
    return `<p>The page could not load Python (Pyodide)${where} (${e(detail)}).
      You can read the notebooks, but their code cells will not run.</p>
      <p>What you can do:</p><ul style="margin: 4px 0; padding-left: 20px">${advice.map((a) => `<li>${a}</li>`).join('')}</ul>`;
  }

  function failureActions() {
    const actions = [{ label: 'Reload the page', primary: true, run: () => window.location.reload() }];
    if (window.jupyterapp) {
      actions.push({
        label: 'Download this notebook',
        run: () => window.jupyterapp.commands.execute('docmanager:download').catch(() => {}),
      });
    }
    actions.push({ label: 'Dismiss', run: () => { state.step = null; site.clearNotice(ID); } });
    return actions;
  }

  // ------------------------------------------------------------------ the notebooks' kernels

  const panels = new Set();        // widgets of the shell with a sessionContext

  function watchShell(app) {
    const scan = () => {
      for (const widget of app.shell.widgets('main')) {
        if (widget.sessionContext && !panels.has(widget)) {
          panels.add(widget);
          widget.sessionContext.statusChanged.connect(update);
          widget.sessionContext.kernelChanged.connect(update);
          widget.disposed.connect(() => { panels.delete(widget); update(); });
        }
      }
      update();
    };
    if (app.shell.layoutModified) app.shell.layoutModified.connect(scan);
    if (app.shell.currentChanged) app.shell.currentChanged.connect(scan);
    scan();
    setInterval(scan, 1000);       // a widget added without a layout signal
  }

  // A kernel on its way up: a session that wants a kernel whose kernel is not idle/busy yet.
  function kernelStarting(context) {
    if (context.isDisposed || context.hasNoKernel) return false;
    const kernel = context.session && context.session.kernel;
    if (!kernel) return !context.isReady;      // the session is still being made
    return !['idle', 'busy', 'dead'].includes(kernel.status);
  }

  // Ready means idle: the kernel answers 'busy' for its first request (kernel_info), then 'idle'.
  const kernelIdle = (context) => {
    const kernel = !context.isDisposed && context.session && context.session.kernel;
    return !!kernel && kernel.status === 'idle';
  };

  function starting() {
    return ['python', 'packages', 'kernel'].includes(state.step) || [...panels].some((p) => kernelStarting(p.sessionContext));
  }

  let restored = false;
  let noKernelSince = null;

  function update() {
    if (!restored || state.failure) return;     // a failure stays until dismissed or a new start
    const list = [...panels];
    const up = list.filter((p) => kernelStarting(p.sessionContext));
    if (up.length) {
      noKernelSince = null;
      if (state.step === null || state.step === 'ready' || state.step === 'interface') {
        if (state.step !== 'interface') newStart();
        setStep('python');
      }
    } else if (['python', 'packages', 'kernel'].includes(state.step) && list.some((p) => kernelIdle(p.sessionContext))) {
      ready();
    } else if (state.step === 'interface') {
      // restored without a notebook: the root page's ?path= notebook may still be opening
      noKernelSince = noKernelSince || now();
      if (now() - noKernelSince > (opensNotebook ? 15000 : 1500)) {
        state.step = null;
        site.clearNotice(ID);
      }
    }
    render();
  }

  function ready() {
    setStep('ready');
    render();
    pruneCache();
    setTimeout(() => {
      if (state.step === 'ready') {
        state.step = null;
        site.clearNotice(ID);
      }
    }, READY_SHOWN_MS);
  }

  // Remove what an earlier build of the site left in the cache (files whose key changed).
  async function pruneCache() {
    const files = state.files;
    if (!files || !window.caches) return;
    try {
      const keep = new Set(Object.entries(files.files).map(([url, f]) => cacheKey(url, f.key)));
      const cache = await caches.open(files.cache);
      for (const request of await cache.keys()) {
        if (!keep.has(request.url)) await cache.delete(request);
      }
    } catch (err) {
      // no Cache Storage here: nothing to prune
    }
  }

  // ------------------------------------------------------------------ steps and the notice

  function newStart() {
    Object.assign(state, {
      since: now(), coreDone: new Set(), coreBytes: {}, packagesDone: new Set(), fromCache: 0, fromNetwork: 0,
      current: null, lastEvent: 0,
    });
  }

  function counts() {
    const files = state.hooked && state.files;
    return files ? { n: state.packagesDone.size, m: files.packages.size, core: files.core.size } : { n: 0, m: 0, core: 0 };
  }

  function mark(step) {
    const { n, m } = counts();
    history.push({ step, at: now() / 1000, n, m, fromCache: state.fromCache, fromNetwork: state.fromNetwork });
  }

  // Steps only move forward within a start; a new start begins with 'python'.
  function setStep(step) {
    if (state.step === 'failed') return;
    const from = STEPS.indexOf(state.step);
    const to = STEPS.indexOf(step);
    if (step !== 'ready' && from >= 0 && to <= from) return;
    if (from < 0 && step !== 'python' && step !== 'interface') return;
    state.step = step;
    mark(step);
  }

  const seconds = () => Math.max(0, Math.round((now() - state.since) / 1000));
  const mb = (bytes) => (bytes ? ` (${(bytes / 1e6).toFixed(1)} MB)` : '');
  const coreSize = () => mb(Object.values(state.coreBytes).reduce((a, b) => a + b, 0));

  function progress() {
    const { n, m, core } = counts();
    switch (state.step) {
      case 'interface': return 0.05;
      case 'python': return 0.1 + (core ? (0.2 * Object.keys(state.coreBytes).length) / core : 0);
      case 'packages': return 0.4 + (m ? (0.45 * n) / m : 0);
      case 'kernel': return 0.9;
      default: return 1;
    }
  }

  function detail() {
    const e = site.escape;
    const host = hostOf(pyodideUrl());
    const { n, m } = counts();
    const file = state.current ? `${e(state.current.name)}${mb(state.current.bytes)}` : '';
    switch (state.step) {
      case 'interface':
        return 'JupyterLab is loading.';
      case 'python':
        if (!state.hooked && !(plan && plan.worker)) {
          return 'Python (Pyodide) and the packages the notebooks use are loading in this page.';
        }
        return `Pyodide, Python for the browser${host && host !== window.location.host ? `, from ${e(host)}` : ''}: `
          + (Object.keys(state.coreBytes).length ? `its files${coreSize()}, then Python starts up.` : 'its files, then Python starts up.');
      case 'packages':
        return `Packages: <span class="course-startup-count">${n} of ${m}</span>.` + (file ? ` Last: ${file}.` : '');
      case 'kernel':
        return 'Installing the packages and starting IPython.';
      default:
        return '';
    }
  }

  function slowNote() {
    if (!['python', 'packages', 'kernel'].includes(state.step)) return { level: 'info', text: '' };
    const quiet = (now() - Math.max(state.lastEvent, state.since)) / 1000;
    if (quiet > stalledS()) {
      return {
        level: 'warning',
        text: `Still not ready after ${seconds()} s. A very slow or interrupted connection? Keep this tab
          open; if nothing changes, check the connection and reload the page.`,
      };
    }
    if (quiet > quietS()) {
      const text = state.step === 'kernel'
        ? 'Still starting: on a busy or slow computer this step takes longer.'
        : 'Still loading: a slow connection takes longer, the first start especially.';
      return { level: 'info', text };
    }
    return { level: 'info', text: '' };
  }

  function render() {
    const step = state.step;
    if (step === null) return;
    if (step === 'failed') {
      const el = site.notice(ID, {
        level: 'error', title: state.failure.title, body: failureBody(state.failure), actions: failureActions(),
      });
      el.dataset.step = 'failed';
      return;
    }
    let el;
    if (step === 'ready') {
      const warm = state.hooked && state.fromCache && !state.fromNetwork ? ' (its files from this browser\'s cache)' : '';
      el = site.notice(ID, { title: 'Python is ready', body: `Ready in ${seconds()} s${warm}.`, progress: 1 });
    } else {
      const index = STEPS.indexOf(step) + 1;
      const slow = slowNote();
      const first = state.fromNetwork && !state.fromCache
        ? '<p>The first start downloads Python; later starts use the copy this browser keeps.</p>' : '';
      el = site.notice(ID, {
        level: slow.level,
        title: `${TITLES[step]}…`,
        body: `<p>Step ${index} of ${STEPS.length} · <span class="course-startup-seconds">${seconds()} s</span></p>`
          + `<p>${detail()}</p>${slow.text ? `<p>${slow.text}</p>` : ''}${step === 'python' ? '' : first}`,
        progress: progress(),
      });
    }
    const { n, m } = counts();
    Object.assign(el.dataset, { step, n: String(n), m: String(m) });
  }

  // ------------------------------------------------------------------ start

  mark('interface');
  render();
  const ticker = setInterval(() => {
    if (state.step === null) return;
    if (['interface', 'python', 'packages', 'kernel'].includes(state.step)) render();
  }, 1000);
  site.app().then((app) => app.restored.catch(() => {}).then(() => {
    restored = true;
    watchShell(app);
  }));
  window.addEventListener('pagehide', () => clearInterval(ticker));
})();
