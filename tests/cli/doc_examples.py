"""Runs the examples of a Markdown document against the built program.

Usage: /usr/bin/python3 doc_examples.py QUAKERAIL SOURCE_DIR WORK_DIR END_S DOC.md [DOC.md ...]

In WORK_DIR (emptied; `cases` a copy of SOURCE_DIR/cases, `quakerail` is on PATH):
  ```yaml blocks starting with `# NAME.yaml`  are written to NAME.yaml;
  other ```yaml blocks (fragments such as `outputs:`) replace those top-level keys of
                                               cases/two_body_stopper_damper.yaml and are checked;
  ```bash blocks                               every line (after `\\` joins, without comments) is
                                               run with sh; each must start with `quakerail` (or
                                               `build/quakerail`), and
                                               `quakerail run` gets `--set time.end_s=END_S` unless
                                               it sets time.end_s itself.
Fails (exit 1) on the first command that exits nonzero, naming the document and its line, and
if a file an example wrote under cases/ differs from the bundled one.
"""
import os
import re
import shutil
import subprocess
import sys

import yaml

exe, source, work, end_s, docs = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5:]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(os.path.join(work, "bin"))
shutil.copytree(os.path.join(source, "cases"), os.path.join(work, "cases"), symlinks=True)  # examples may write there
os.symlink(os.path.abspath(exe), os.path.join(work, "bin", "quakerail"))
env = dict(os.environ, PATH=os.path.join(work, "bin") + os.pathsep + os.environ.get("PATH", ""))


def blocks(path):
    """(language, first line number, text) of every fenced block of a Markdown file."""
    out, lang, start, lines = [], None, 0, []
    for no, line in enumerate(open(path, encoding="utf-8"), 1):
        fence = re.match(r"^```(\w*)\s*$", line)
        if fence and lang is None:
            lang, start, lines = fence.group(1) or "text", no + 1, []
        elif fence:
            out.append((lang, start, "".join(lines)))
            lang = None
        elif lang is not None:
            lines.append(line)
    return out


def run(cmd, where):
    r = subprocess.run(cmd, shell=True, cwd=work, env=env, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"{where}: `{cmd}` exited {r.returncode}\n{r.stdout[-2000:]}\n{r.stderr[-2000:]}")
    print(f"{where}: ok: {cmd}")


ran = 0
for doc in docs:
    for lang, line, text in blocks(doc):
        where = f"{doc}:{line}"
        if lang == "yaml":
            first = text.splitlines()[0] if text.strip() else ""
            named = re.match(r"^#\s*([\w.-]+\.yaml)\s*$", first)
            if named:
                with open(os.path.join(work, named.group(1)), "w") as f:
                    f.write(text)
                continue
            base = yaml.safe_load(open(os.path.join(source, "cases", "two_body_stopper_damper.yaml")))
            base.update(yaml.safe_load(text))
            fragment = os.path.join(work, f"fragment_{line}.yaml")
            with open(fragment, "w") as f:
                yaml.safe_dump(base, f)
            run(f"quakerail check {fragment}", where)
            ran += 1
        elif lang == "bash":
            joined = re.sub(r"\\\n\s*", " ", text)
            for k, cmd in enumerate(joined.splitlines()):
                cmd = re.sub(r"\s+#.*$", "", cmd).strip()
                if not cmd or cmd.startswith("#"):
                    continue
                cmd = re.sub(r"^build/quakerail ", "quakerail ", cmd)
                if not cmd.startswith("quakerail "):
                    sys.exit(f"{where}: not a quakerail command: {cmd}")
                if re.match(r"quakerail run\b", cmd) and "time.end_s" not in cmd:
                    cmd += f" --set time.end_s={end_s}"
                run(cmd, f"{doc}:{line + k}")
                ran += 1
if ran == 0:
    sys.exit(f"no example found in {' '.join(docs)}")
# An example that writes into cases/ (e.g. the command that made the bundled synthetic records)
# must reproduce the bundled files byte for byte.
for root, _, files in os.walk(os.path.join(work, "cases")):
    for name in files:
        mine = os.path.join(root, name)
        bundled = os.path.join(source, os.path.relpath(mine, work))
        if os.path.islink(mine):
            continue
        if not os.path.exists(bundled) or open(mine, "rb").read() != open(bundled, "rb").read():
            sys.exit(f"{os.path.relpath(mine, work)}: an example wrote it and it differs from the bundled file")
print(f"{ran} examples ran")
