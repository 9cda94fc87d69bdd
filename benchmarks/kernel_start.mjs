// node kernel_start.mjs SITE_DIR: the kernel's start in a built site, under Node (no browser, no
// page): boot its Pyodide with its start-up stdlib, load the wheels it preloads, import what the
// kernel imports (piplite, pyodide_kernel, which imports IPython). Prints one JSON line of
// milliseconds per step. Run by bench_kernel_start.py.
import fs from "node:fs";
import path from "node:path";
import { pathToFileURL } from "node:url";

const site = path.resolve(process.argv[2]);
const config = JSON.parse(fs.readFileSync(path.join(site, "jupyter-lite.json"), "utf8"))["jupyter-config-data"];
const options = config.litePluginSettings["@jupyterlite/pyodide-kernel-extension:kernel"].loadPyodideOptions;
const lockPath = path.join(site, options.lockFileURL);
const lock = JSON.parse(fs.readFileSync(lockPath, "utf8")).packages;
const seen = [];
const stack = [...options.packages];
while (stack.length) {
  const name = stack.pop();
  if (seen.includes(name)) continue;
  seen.push(name);
  stack.push(...lock[name].depends.map((d) => d.toLowerCase().replace(/[_.]+/g, "-")));
}
const wheels = seen.map((n) => path.resolve(path.dirname(lockPath), lock[n].file_name));
const core = path.join(site, "static", "pyodide");
const { loadPyodide } = await import(pathToFileURL(path.join(core, "pyodide.mjs")).href);
const t0 = performance.now();
const pyodide = await loadPyodide({
  indexURL: core + path.sep,
  stdLibURL: options.stdLibURL ? path.join(site, options.stdLibURL) : undefined,
  env: options.env,
});
const t1 = performance.now();
await pyodide.loadPackage(wheels, { messageCallback: () => {} });
const t2 = performance.now();
const modules = pyodide.runPython("import sys, piplite, pyodide_kernel\nlen(sys.modules)");
const t3 = performance.now();
console.log(JSON.stringify({ boot: t1 - t0, packages: t2 - t1, imports: t3 - t2, total: t3 - t0, modules }));
