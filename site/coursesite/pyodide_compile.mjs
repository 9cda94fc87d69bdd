// node pyodide_compile.mjs JOB.json: boot the site's Pyodide under Node, install the wheels the
// kernel loads at start, and run pyodide_compile.py's main() on the job (site/coursesite/bytecode.py
// writes the job and reads the report).
import fs from "node:fs";
import path from "node:path";
import { pathToFileURL } from "node:url";

const job = JSON.parse(fs.readFileSync(process.argv[2], "utf8"));
const { loadPyodide } = await import(pathToFileURL(path.join(job.core, "pyodide.mjs")).href);
const pyodide = await loadPyodide({
  indexURL: job.core + path.sep,
  stdLibURL: job.stdlib_in,
  packages: [],
  // no column ranges in the bytecode: a fifth smaller; tracebacks keep their lines, not their ^^^
  env: { PYTHONNODEBUGRANGES: "1" },
  stdout: (line) => console.log(line),
  stderr: (line) => console.error(line),
});
pyodide.FS.mkdirTree("/host");
pyodide.FS.mount(pyodide.FS.filesystems.NODEFS, { root: "/" }, "/host");
await pyodide.loadPackage(job.wheels.map((w) => w.src), {
  messageCallback: () => {},
  errorCallback: (message) => console.error(message),
});
pyodide.runPython(fs.readFileSync(new URL("./pyodide_compile.py", import.meta.url), "utf8"));
const report = pyodide.globals.get("main")(JSON.stringify(job));
fs.writeFileSync(job.report, report);
