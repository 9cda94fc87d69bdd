// The course site's page code, part 1 of n: what the other files share.
//
// Plain scripts, no build step: site/coursesite/course.py copies site/course/*.js to
// static/course/ of the built site and adds them, common.js first, to the <head> of every app
// page (lab/, tree/, notebooks/). They run before JupyterLite's own bundle.
//
//   courseSite.app()              the JupyterLab application, once JupyterLite has made it
//   courseSite.siteUrl(path)      a URL relative to the site's root (where jupyter-lite.json is)
//   courseSite.notice(id, opts)   show (or replace) a message in the page; returns its element
//   courseSite.clearNotice(id)    remove it
//   courseSite.baseName(path)     a file's name without its folders; courseSite.escape(text) for HTML
//
// A notice is an element [data-course-notice=<id>] in the box #course-notices at the bottom right of
// the page: a title, a text, and buttons ({label, run, primary}); level "info", "warning" or
// "error" (role=alert). The tests find them by these attributes.
(function () {
  'use strict';
  const site = (window.courseSite = window.courseSite || {});
  site.openedAt = performance.timeOrigin;

  const configElement = document.getElementById('jupyter-config-data');
  const root = (configElement && configElement.dataset.jupyterLiteRoot) || '.';
  site.rootUrl = new URL(root.replace(/\/?$/, '/'), window.location.href);
  site.siteUrl = (path) => new URL(path, site.rootUrl).href;

  site.app = function () {
    return new Promise((resolve) => {
      const poll = () => (window.jupyterapp ? resolve(window.jupyterapp) : setTimeout(poll, 50));
      poll();
    });
  };

  const STYLE = `
    #course-notices { position: fixed; bottom: 34px; right: 16px;
      z-index: 100000; display: flex; flex-direction: column; gap: 6px; width: min(480px, 94vw);
      font-family: -apple-system, BlinkMacSystemFont, 'Segoe UI', Helvetica, Arial, sans-serif;
      font-size: 14px; pointer-events: none; }
    #course-notices:empty { display: none; }
    .course-notice { pointer-events: auto; background: #fff; color: #222; border-radius: 6px;
      border-left: 6px solid #2f6fb3; box-shadow: 0 2px 10px rgba(0,0,0,.25); padding: 10px 14px; }
    .course-notice[data-level=warning] { border-left-color: #d08a00; }
    .course-notice[data-level=error] { border-left-color: #c62828; }
    .course-notice-title { font-weight: 600; margin-bottom: 2px; }
    .course-notice-body { line-height: 1.4; }
    .course-notice-body p { margin: 4px 0; }
    .course-notice-actions { margin-top: 8px; display: flex; flex-wrap: wrap; gap: 6px; }
    .course-notice-actions button { font: inherit; padding: 3px 10px; border-radius: 4px;
      border: 1px solid #888; background: #f4f4f4; cursor: pointer; }
    .course-notice-actions button.primary { background: #2f6fb3; border-color: #2f6fb3; color: #fff; }
    .course-progress { height: 4px; background: #e3e3e3; border-radius: 2px; margin-top: 6px; overflow: hidden; }
    .course-progress > div { height: 100%; background: #2f6fb3; width: 0; transition: width .2s; }
  `;

  function box() {
    let el = document.getElementById('course-notices');
    if (!el) {
      const style = document.createElement('style');
      style.textContent = STYLE;
      document.head.appendChild(style);
      el = document.createElement('div');
      el.id = 'course-notices';
      (document.body || document.documentElement).appendChild(el);
    }
    return el;
  }

  function whenBody(fn) {
    if (document.body) fn();
    else document.addEventListener('DOMContentLoaded', fn, { once: true });
  }

  site.notice = function (id, { level = 'info', title = '', body = '', actions = [], progress } = {}) {
    let el = document.querySelector(`[data-course-notice="${id}"]`);
    if (!el) {
      el = document.createElement('div');
      el.className = 'course-notice';
      el.dataset.courseNotice = id;
      whenBody(() => box().appendChild(el));
    }
    el.dataset.level = level;
    el.setAttribute('role', level === 'error' ? 'alert' : 'status');
    el.setAttribute('aria-live', level === 'error' ? 'assertive' : 'polite');
    el.replaceChildren();
    const t = document.createElement('div');
    t.className = 'course-notice-title';
    t.textContent = title;
    const b = document.createElement('div');
    b.className = 'course-notice-body';
    if (body instanceof Node) b.appendChild(body);
    else b.innerHTML = body;            // our own fixed texts only, never a file's content
    el.append(t, b);
    if (typeof progress === 'number') {
      const bar = document.createElement('div');
      bar.className = 'course-progress';
      const fill = document.createElement('div');
      fill.style.width = `${Math.round(Math.max(0, Math.min(1, progress)) * 100)}%`;
      bar.appendChild(fill);
      el.appendChild(bar);
    }
    if (actions.length) {
      const row = document.createElement('div');
      row.className = 'course-notice-actions';
      for (const a of actions) {
        const button = document.createElement('button');
        button.type = 'button';
        button.textContent = a.label;
        if (a.primary) button.className = 'primary';
        button.addEventListener('click', () => a.run(el));
        row.appendChild(button);
      }
      el.appendChild(row);
    }
    return el;
  };

  site.clearNotice = function (id) {
    const el = document.querySelector(`[data-course-notice="${id}"]`);
    if (el) el.remove();
  };

  // A file's name without its folders.
  site.baseName = (path) => String(path).split('/').pop();

  // The document widgets open in this page (JupyterLab's main area, or the notebook app's), of
  // ``path`` only if given.
  site.openDocuments = (app, path) => [...app.shell.widgets('main')]
    .filter((w) => w.context && w.context.path && (path === undefined || w.context.path === path));

  // The document in front, or null: the focused one. A page load restores the documents of the
  // last visit without focusing any, so none is focused until the student clicks: then it is the
  // one document shown in the main area.
  site.currentDocument = (app) => {
    const w = app.shell.currentWidget;
    if (w && w.context) return w;
    const shown = site.openDocuments(app).filter((d) => d.isVisible);
    return shown.length === 1 ? shown[0] : null;
  };

  // Text put into a notice's HTML body from data (file names): escaped.
  site.escape = (s) => String(s).replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`);
})();
