#!/usr/bin/env python3
"""Runs every shell block of the user documents as a new user would, from the top of the repository.

    scripts/check_docs.py [FILE.md ...]      (default: README.md docs/cli.md docs/operations.md)

Every fenced block whose language is sh, bash or shell runs in order, each with `bash -e` (as a user's shell runs it: the status of a pipeline is its last command's), from
the repository's top folder (scripts/test.sh runs this first, in CI's clean clone, before anything is
built). A block fails when it exits non-zero, runs longer than its limit, or prints an error (a line with
the word "error", "command not found", "No such file or directory", or "N failed" with N > 0).

An HTML comment on the line before a block says how to treat it; nothing is passed over silently:
    <!-- doc-check: serve URL -->    the block serves until stopped: it is started, URL is polled until it
                                     answers 200 (the block may build first), and it is stopped at the end
    <!-- doc-check: skip REASON -->  not run here, for REASON (printed with the results)

The files the examples name but the repository does not hold are made from its fixtures before the run
(trials/ with the OpenSim pair and the JSON trial, walk_ik.mot and walk_id.sto), and the files the run
leaves at the top of the repository and in trials/, results/ and thesis_out/ that git does not know
(walk.json, ...) are removed after it.
"""
import os
import re
import shutil
import signal
import subprocess
import sys
import time
import urllib.request

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_FILES = ["README.md", "docs/cli.md", "docs/operations.md"]
LANGUAGES = {"sh", "bash", "shell"}
BLOCK_TIMEOUT_S = 900    # a block that builds (cmake) on two cores takes a few minutes
SERVE_TIMEOUT_S = 1500   # the serve command installs and builds before it answers
ERROR = re.compile(r"\berror\b|command not found|No such file or directory|\b[1-9][0-9]* failed\b", re.IGNORECASE)
MARK = re.compile(r"^<!--\s*doc-check:\s*(serve|skip)\s+(.+?)\s*-->$")

# Files the examples name, made from the repository's fixtures (source, destination).
FIXTURES = [
    ("tests/data/opensim/gait2392_ik.mot", "trials/gait2392_ik.mot"),
    ("tests/data/opensim/gait2392_id.sto", "trials/gait2392_id.sto"),
    ("data/trials/winter_gait.json", "trials/winter_gait.json"),
    ("tests/data/opensim/gait2392_ik.mot", "walk_ik.mot"),
    ("tests/data/opensim/gait2392_id.sto", "walk_id.sto"),
]


def blocks(path):
    """(line, mark, argument, text) of each shell block of a markdown file."""
    out = []
    lines = open(os.path.join(ROOT, path), encoding="utf-8").read().split("\n")
    i = 0
    while i < len(lines):
        fence = re.match(r"^```(\w*)\s*$", lines[i])
        if not fence:
            i += 1
            continue
        start = i
        j = i + 1
        while j < len(lines) and not lines[j].startswith("```"):
            j += 1
        if fence.group(1) in LANGUAGES:
            prev = next((lines[k].strip() for k in range(start - 1, -1, -1) if lines[k].strip()), "")
            m = MARK.match(prev)
            out.append((start + 1, m.group(1) if m else "run", m.group(2) if m else "", "\n".join(lines[start + 1 : j])))
        i = j + 1
    return out


def untracked():
    r = subprocess.run(["git", "ls-files", "--others", "--exclude-standard"], cwd=ROOT, capture_output=True, text=True, check=True)
    return set(r.stdout.split())


OUTPUT_DIRS = {"trials", "results", "thesis_out"}  # where the examples write, beside files at the top


def cleanup(before):
    # Only what the examples make: new files at the top and in their folders (never elsewhere in the tree,
    # where a developer may be writing while this runs).
    for f in sorted(untracked() - before):
        if "/" in f and f.split("/")[0] not in OUTPUT_DIRS:
            continue
        p = os.path.join(ROOT, f)
        if os.path.isfile(p) or os.path.islink(p):
            os.remove(p)
    for d in sorted(OUTPUT_DIRS):  # the folders themselves, unless git tracks something in them
        p = os.path.join(ROOT, d)
        if os.path.isdir(p) and not subprocess.run(["git", "ls-files", d], cwd=ROOT, capture_output=True, text=True).stdout:
            shutil.rmtree(p)


def answers(url):
    try:
        with urllib.request.urlopen(url, timeout=2) as r:
            return r.status == 200
    except Exception:
        return False


def main(files):
    before = untracked()
    made = []
    for src, dst in FIXTURES:
        d = os.path.join(ROOT, dst)
        if not os.path.exists(d):
            os.makedirs(os.path.dirname(d) or ".", exist_ok=True)
            shutil.copyfile(os.path.join(ROOT, src), d)
            made.append(dst)
    servers = []
    passed = failed = skipped = 0
    try:
        for path in files:
            for line, mark, arg, text in blocks(path):
                where = f"{path}:{line}"
                if mark == "skip":
                    skipped += 1
                    print(f"doc-check: SKIP {where}: {arg}", flush=True)
                    continue
                if mark == "serve":
                    log = open(os.path.join(ROOT, "build", f"doc-check-serve-{len(servers)}.log"), "w") if os.path.isdir(
                        os.path.join(ROOT, "build")) else subprocess.DEVNULL
                    proc = subprocess.Popen(["bash", "-e", "-c", text], cwd=ROOT, stdout=log, stderr=subprocess.STDOUT,
                                            start_new_session=True)
                    servers.append(proc)
                    t0 = time.time()
                    while not answers(arg) and proc.poll() is None and time.time() - t0 < SERVE_TIMEOUT_S:
                        time.sleep(1)
                    if answers(arg):
                        passed += 1
                        print(f"doc-check: ok   {where}: serving, {arg} answered 200 after {time.time() - t0:.0f} s", flush=True)
                    else:
                        failed += 1
                        why = f"exited with {proc.returncode}" if proc.poll() is not None else "no answer in time"
                        print(f"doc-check: FAIL {where}: {arg}: {why}", flush=True)
                    continue
                t0 = time.time()
                try:
                    r = subprocess.run(["bash", "-e", "-c", text], cwd=ROOT, capture_output=True, text=True,
                                       timeout=BLOCK_TIMEOUT_S)
                    output, rc = r.stdout + r.stderr, r.returncode
                except subprocess.TimeoutExpired:
                    output, rc = "", "timeout"
                bad = [l for l in output.split("\n") if ERROR.search(l)]
                if rc == 0 and not bad:
                    passed += 1
                    print(f"doc-check: ok   {where} ({time.time() - t0:.0f} s)", flush=True)
                else:
                    failed += 1
                    print(f"doc-check: FAIL {where}: exit {rc}" + (f", error lines: {bad[:3]}" if bad else ""), flush=True)
                    print("\n".join("    " + l for l in output.strip().split("\n")[-20:]), flush=True)
    finally:
        for proc in servers:
            if proc.poll() is None:
                os.killpg(proc.pid, signal.SIGTERM)
                try:
                    proc.wait(timeout=60)
                except subprocess.TimeoutExpired:
                    os.killpg(proc.pid, signal.SIGKILL)
        cleanup(before)
    print(f"doc-check: {passed} passed, {failed} failed, {skipped} skipped")
    return 1 if failed or not passed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:] or DEFAULT_FILES))
