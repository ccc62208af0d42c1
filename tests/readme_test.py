#!/usr/bin/env python3
"""The newcomer test: what a new user meets first must hold.

- README.md is at most 300 lines (it is for a user; measurements and decisions live in docs/);
- every relative link and image in README.md, CHANGELOG.md and docs/*.md points to a file that
  exists (anchors aside);
- every command of the README's ```sh blocks runs: each line is run with bash from a scratch
  folder in which build/ is the build tree, and must exit 0, or N where the line's comment says
  "exit N". Blocks marked ```text (placeholders such as my_scene.glb, ./run itself) are not run.

usage: readme_test.py SOURCE_DIR BUILD_DIR        exit 0 when all holds, 1 otherwise
"""
import os
import re
import subprocess
import sys
import tempfile

MAX_README_LINES = 300
LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")


def markdown_files(source):
    files = [os.path.join(source, "README.md"), os.path.join(source, "CHANGELOG.md")]
    docs = os.path.join(source, "docs")
    files += sorted(os.path.join(docs, f) for f in os.listdir(docs) if f.endswith(".md"))
    return files


def broken_links(path):
    broken = []
    text = open(path, encoding="utf-8").read()
    # Links inside code are not links.
    text = re.sub(r"```.*?```", "", text, flags=re.S)
    text = re.sub(r"`[^`\n]*`", "", text)
    for target in LINK.findall(text):
        if re.match(r"^[a-z]+:", target) or target.startswith("#"):
            continue
        file_part = target.split("#", 1)[0]
        resolved = os.path.normpath(os.path.join(os.path.dirname(path), file_part))
        if not os.path.exists(resolved):
            broken.append(f"{os.path.relpath(path)}: link to {target}: no such file")
    return broken


def sh_commands(readme):
    commands, block = [], None
    for number, line in enumerate(open(readme, encoding="utf-8"), 1):
        stripped = line.strip()
        if stripped.startswith("```"):
            block = None if block is not None else stripped[3:].strip()
            continue
        if block == "sh" and stripped and not stripped.startswith("#"):
            commands.append((number, stripped))
    return commands


def expected_exit(command):
    m = re.search(r"#.*\bexit (\d+)\b", command)
    return int(m.group(1)) if m else 0


def main(source, build):
    problems = []
    readme = os.path.join(source, "README.md")
    lines = sum(1 for _ in open(readme, encoding="utf-8"))
    print(f"README.md: {lines} lines (at most {MAX_README_LINES})")
    if lines > MAX_README_LINES:
        problems.append(f"README.md has {lines} lines, more than {MAX_README_LINES}")
    files = markdown_files(source)
    for path in files:
        problems += broken_links(path)
    print(f"links checked in {len(files)} files")
    commands = sh_commands(readme)
    if not commands:
        problems.append("README.md shows no ```sh command")
    with tempfile.TemporaryDirectory(prefix="pcphong-readme-") as scratch:
        os.symlink(os.path.abspath(build), os.path.join(scratch, "build"))
        for number, command in commands:
            want = expected_exit(command)
            run = subprocess.run(["bash", "-c", command], cwd=scratch, capture_output=True, text=True, timeout=600)
            status = "ok" if run.returncode == want else "FAILED"
            print(f"README.md:{number}: exit {run.returncode} (want {want}) {status}: {command}")
            if run.returncode != want:
                problems.append(f"README.md:{number}: `{command}` exited {run.returncode}, not {want}:\n"
                                f"{run.stdout[-1500:]}{run.stderr[-1500:]}")
    for p in problems:
        print("FAIL:", p)
    print("PASS" if not problems else f"{len(problems)} problem(s)")
    return 0 if not problems else 1


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
