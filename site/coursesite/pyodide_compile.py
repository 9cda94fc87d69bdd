"""Runs inside Pyodide, under Node, at build time (site/coursesite/pyodide_compile.mjs loads it).

Pyodide's standard library and the wheels the kernel loads hold source only, so every kernel
start compiles each module it imports. Here the same Python that will run them imports what the
kernel imports when it starts, notes which source files that loaded, and writes a copy of each
zip (the standard library, each wheel) with a ``.pyc`` beside each of those files.

The ``.pyc`` are hash-based and unchecked (PEP 552): an import uses them without reading the
source or its time stamp, which an unpacked wheel does not keep. The sources stay, so tracebacks
still show their lines. A ``.pyc`` of another Python is ignored by the import system, which
then compiles the source as before.
"""

import base64
import hashlib
import importlib
import importlib.util
import json
import sys
import zipfile
from importlib._bootstrap_external import _code_to_hash_pyc  # what py_compile itself uses

STDLIB = "/lib/python{}{}.zip/".format(*sys.version_info[:2])
SITE_PACKAGES = "/lib/python{}.{}/site-packages/".format(*sys.version_info[:2])
HOST = "/host"  # the build machine's root, mounted by the .mjs script


def probe(imports):
    """Import ``imports``; (the source files now loaded, {name: why an import failed})."""
    failed = {}
    for name in imports:
        try:
            importlib.import_module(name)
        except Exception as exc:  # noqa: BLE001 - a package that needs numpy, say: reported
            failed[name] = f"{type(exc).__name__}: {exc}"
    loaded = {getattr(m, "__file__", None) for m in list(sys.modules.values())}
    return {f for f in loaded if isinstance(f, str) and f.endswith(".py")}, failed


def pyc_bytes(source, filename):
    code = compile(source, filename, "exec", dont_inherit=True)
    return _code_to_hash_pyc(code, importlib.util.source_hash(source), checked=False)


def stdlib_pyc_name(name):
    return name + "c"  # beside the source, where zipimport looks for bytecode


def wheel_pyc_name(name):
    folder, _, stem = name.rpartition("/")
    return f"{folder + '/' if folder else ''}__pycache__/{stem[:-3]}.{sys.implementation.cache_tag}.pyc"


def record_row(name, data):
    digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
    return f"{name},sha256={digest},{len(data)}\n"


def rewrite(src, dst, prefix, wanted, pyc_name):
    """Copy zip ``src`` to ``dst`` with a .pyc beside every source ``wanted`` picks; a wheel's
    RECORD lists the new files. Returns how many .pyc were written."""
    count, rows = 0, []
    with zipfile.ZipFile(HOST + src) as zin, zipfile.ZipFile(HOST + dst, "w", zipfile.ZIP_DEFLATED) as zout:
        infos = zin.infolist()
        record = next((i for i in infos if i.filename.endswith(".dist-info/RECORD")), None)
        for info in infos:
            if info is record:
                continue
            data = zin.read(info)
            zout.writestr(info, data, compress_type=zipfile.ZIP_DEFLATED)
            if not (info.filename.endswith(".py") and wanted(info.filename)):
                continue
            try:
                code = pyc_bytes(data, prefix + info.filename)
            except SyntaxError:
                continue  # a file no import can load (a template, say): left as it is
            out = zipfile.ZipInfo(pyc_name(info.filename), info.date_time)
            out.external_attr = 0o644 << 16
            zout.writestr(out, code, compress_type=zipfile.ZIP_DEFLATED)
            rows.append(record_row(out.filename, code))
            count += 1
        if record is not None:
            text = zin.read(record).decode("utf-8")
            zout.writestr(record, text + "".join(rows), compress_type=zipfile.ZIP_DEFLATED)
    return count


def main(job_json):
    job = json.loads(job_json)
    loaded, failed = probe(job["imports"])
    report = {"import_failed": failed, "wheels": {}}
    stdlib_loaded = {f[len(STDLIB) :] for f in loaded if f.startswith(STDLIB)}
    report["stdlib_pyc"] = rewrite(
        job["stdlib_in"], job["stdlib_out"], STDLIB, stdlib_loaded.__contains__, stdlib_pyc_name
    )
    site_loaded = {f[len(SITE_PACKAGES) :] for f in loaded if f.startswith(SITE_PACKAGES)}
    for wheel in job["wheels"]:
        # a package that could not be imported here (it needs numpy, which only the CDN has)
        # is compiled whole: the kernel imports it in the lecture's first cell
        whole = any(name in failed for name in wheel["imports"])
        wanted = (lambda name: True) if whole else site_loaded.__contains__
        report["wheels"][wheel["src"]] = rewrite(
            wheel["src"], wheel["dst"], SITE_PACKAGES, wanted, wheel_pyc_name
        )
    return json.dumps(report)
