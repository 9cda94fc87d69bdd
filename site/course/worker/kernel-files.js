// The course's shim in the Pyodide kernel's worker: the kernel's files, reported and kept.
//
// site/coursesite/progress.py copies this file to static/course/worker/ and writes
// kernel-worker.js, which imports it first and then JupyterLite's own worker (comlink.worker.*.js),
// unchanged. site/course/startup.js starts that module instead of JupyterLite's, and sends it the
// start-up plan (static/course/startup.json with absolute URLs) as its first message, queued
// before JupyterLite's 'initialize'.
//
// Pyodide fetches its wasm, its standard library, its lock file and every package file with the
// worker's fetch(). For the files of the plan, this shim
//   1. tells the page what happens: postMessage({_courseStartup: {event, url, ...}}) with event
//      'start', 'response' (headers in: the size), 'done' (the body is in) or 'error'.
//      JupyterLite's kernel and comlink ignore messages without their own fields.
//   2. keeps the file in Cache Storage, under its URL plus a key that changes when its content
//      does (the lock's sha256, or Pyodide's version for Pyodide's own files, which never change
//      within a version): a second start reads the ~15-40 MB from the disk, not the network,
//      whatever the host's HTTP caching (GitHub Pages: 10 minutes). A new build of the site with
//      a changed wheel has a new sha256, so a new key: nothing stale is ever served.
// Nothing else is touched. Without a plan, or without Cache Storage, fetch() works as before.
(function () {
  'use strict';
  const nativeFetch = self.fetch.bind(self);
  let plan = null;          // {cache: name, files: {absolute URL: {key}}}

  self.addEventListener('message', (event) => {
    if (event.data && event.data._coursePlan) {
      plan = event.data._coursePlan;
      event.stopImmediatePropagation();       // ours: comlink need not see it
    }
  });

  const post = (message) => self.postMessage({ _courseStartup: message });

  function urlOf(input) {
    return input instanceof Request ? input.url : new URL(String(input), self.location.href).href;
  }

  function methodOf(input, init) {
    return ((init && init.method) || (input instanceof Request ? input.method : 'GET')).toUpperCase();
  }

  // The cache, or null where the browser has none (some private windows, insecure origins).
  async function openCache() {
    try {
      return self.caches ? await self.caches.open(plan.cache) : null;
    } catch (err) {
      return null;
    }
  }

  function cacheKey(url, key) {
    const u = new URL(url);
    u.searchParams.set('course-key', key);
    return u.href;
  }

  const sizeOf = (response) => Number(response.headers.get('content-length')) || null;

  async function fromCache(cache, key) {
    try {
      return (await cache.match(key)) || null;
    } catch (err) {
      return null;
    }
  }

  // A miss on the site's own files asks the server (revalidation, a 304 when unchanged): the
  // browser's HTTP cache may still hold the previous build's copy, whose sha256 Pyodide rejects.
  function networkInit(url, init) {
    return new URL(url).origin === self.location.origin ? { ...init, cache: 'no-cache' } : init;
  }

  async function planned(input, init, url, file) {
    post({ event: 'start', url });
    const cache = await openCache();
    const key = cacheKey(url, file.key);
    const hit = cache && (await fromCache(cache, key));
    if (hit) {
      post({ event: 'done', url, bytes: sizeOf(hit), cached: true });
      return hit;
    }
    let response;
    try {
      response = await nativeFetch(input, networkInit(url, init));
    } catch (err) {
      post({ event: 'error', url, message: String((err && err.message) || err) });
      throw err;
    }
    if (!response.ok) {
      post({ event: 'error', url, status: response.status });
      return response;
    }
    const bytes = sizeOf(response);
    post({ event: 'response', url, bytes });
    const done = (stored) => post({ event: 'done', url, bytes, cached: false, stored });
    if (cache) {
      // put() reads a copy of the body as Pyodide reads the original: it ends when the file is in
      cache.put(key, response.clone()).then(() => done(true), (err) => done(String(err)));
    } else {
      done();
    }
    return response;
  }

  self.fetch = function (input, init) {
    try {
      const url = plan && urlOf(input);
      const file = url && plan.files[url];
      if (file && methodOf(input, init) === 'GET') return planned(input, init, url, file);
    } catch (err) {
      // a URL we cannot read: not one of ours
    }
    return nativeFetch(input, init);
  };
})();
