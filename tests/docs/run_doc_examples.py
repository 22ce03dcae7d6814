#!/usr/bin/env python3
"""The docs' examples, run (docs/tests.md "The docs' examples").

Every fenced block of README.md and docs/*.md whose info string is `console` is run, each in a
temporary folder of its own that holds links to the repository's assets/ and docs/ (so that
paths such as assets/trajectories/circle.csv work and nothing is written into the source tree),
with `hexaglide` on PATH the built program. In such a block a line `$ COMMAND` is a command,
run by bash; the lines after it, up to the next command, are its output as the page shows it:
each must appear in what the command printed (standard output and error), in that order, a
line `...` standing for any number of lines. A command ends with status 0, or with the status
its line names in a trailing comment `# exit status N`. Fenced `python` blocks of the pages are
run by Python with the built module on PYTHONPATH (when --python-path is given) and must end
with status 0 (their checks are `assert`s). Indented blocks are not run: they are
illustrations (a command that needs a robot, a long run, a file of one's own).

Also checked: README.md has at most 400 lines and links every docs/*.md page, and every
relative link of the pages names a file that exists and, after `#`, one of its headings.
"""
import argparse
import os
import pathlib
import re
import subprocess
import sys
import tempfile

README_MAX_LINES = 400
STATUS = re.compile(r"#\s*exit status (\d+)\s*$")


def fenced_blocks(text):
    """(info string, first line number, lines) of every fenced block."""
    blocks, info, start, lines = [], None, 0, []
    for number, line in enumerate(text.split("\n"), 1):
        if info is None:
            m = re.match(r"^```\s*(\S*)", line)
            if m:
                info, start, lines = m.group(1), number + 1, []
        elif line.startswith("```"):
            blocks.append((info, start, lines))
            info = None
        else:
            lines.append(line)
    return blocks


def commands(lines, start):
    """(line number, command, expected output lines) of a console block."""
    out = []
    for offset, line in enumerate(lines):
        if line.startswith("$ "):
            out.append((start + offset, line[2:], []))
        elif out:
            out[-1][2].append(line.rstrip())
        elif line.strip():
            raise ValueError(f"line {start + offset}: output before any '$ ' command")
    return out


def shown_in(expected, printed):
    """The first expected line not found in order in printed, or None."""
    printed = [line.rstrip() for line in printed.split("\n")]
    at = 0
    for line in expected:
        if line == "..." or not line.strip():
            continue
        while at < len(printed) and printed[at] != line:
            at += 1
        if at == len(printed):
            return line
        at += 1
    return None


def workdir(source):
    folder = tempfile.TemporaryDirectory(prefix="hexaglide_docs_")
    for name in ("assets", "docs"):
        os.symlink(source / name, pathlib.Path(folder.name) / name)
    return folder


def run_console(page, start, lines, env, source, failures):
    with workdir(source) as cwd:
        for number, command, expected in commands(lines, start):
            m = STATUS.search(command)
            want = int(m.group(1)) if m else 0
            r = subprocess.run(["bash", "-c", command], cwd=cwd, env=env, capture_output=True,
                               text=True, timeout=120)
            where = f"{page}:{number}: {command}"
            if r.returncode != want:
                failures.append(f"{where}\n  exit status {r.returncode}, the page says {want}\n"
                                f"{r.stderr[-2000:]}")
                return  # the block's next commands may need this one's files
            missing = shown_in(expected, r.stdout + r.stderr)
            if missing is not None:
                failures.append(f"{where}\n  the page shows a line it did not print: {missing!r}\n"
                                f"  it printed:\n{r.stdout[-3000:]}{r.stderr[-1000:]}")


def run_python(page, start, lines, env, source, failures):
    with workdir(source) as cwd:
        r = subprocess.run([sys.executable, "-c", "\n".join(lines)], cwd=cwd, env=env,
                           capture_output=True, text=True, timeout=120)
        if r.returncode != 0:
            failures.append(f"{page}:{start}: python block, exit status {r.returncode}\n{r.stderr[-2000:]}")


def check_readme(source, failures):
    readme = (source / "README.md").read_text()
    lines = readme.count("\n")
    if lines > README_MAX_LINES:
        failures.append(f"README.md has {lines} lines, more than {README_MAX_LINES}")
    linked = set(re.findall(r"\]\((docs/[A-Za-z0-9_]+\.md)(?:#[^)]*)?\)", readme))
    for page in sorted((source / "docs").glob("*.md")):
        if f"docs/{page.name}" not in linked:
            failures.append(f"README.md does not link docs/{page.name}")


def slugs(text):
    """The anchors of a page's headings, as GitHub makes them."""
    out, fence = set(), False
    for line in text.split("\n"):
        if line.startswith("```"):
            fence = not fence
        m = None if fence else re.match(r"^#+ (.*)$", line)
        if m:
            slug = re.sub(r"[^\w\- ]", "", m.group(1).strip().lower()).replace(" ", "-")
            n, candidate = 0, slug
            while candidate in out:
                n += 1
                candidate = f"{slug}-{n}"
            out.add(candidate)
    return out


def check_links(path, source, failures):
    text = path.read_text()
    for target in re.findall(r"\]\(([^)\s]+)\)", text):
        if re.match(r"^[a-z]+:", target):
            continue
        file, _, anchor = target.partition("#")
        linked = (path.parent / file).resolve() if file else path
        where = f"{path.relative_to(source)}: link {target}"
        if not linked.exists():
            failures.append(f"{where}: no such file")
        elif anchor and linked.suffix == ".md" and anchor not in slugs(linked.read_text()):
            failures.append(f"{where}: no such heading in {linked.name}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--program", required=True, help="the built hexaglide")
    parser.add_argument("--source", required=True, help="the repository")
    parser.add_argument("--python-path", help="the folder of the built Python module")
    args = parser.parse_args()
    source = pathlib.Path(args.source).resolve()
    bindir = tempfile.TemporaryDirectory(prefix="hexaglide_docs_bin_")
    os.symlink(pathlib.Path(args.program).resolve(), pathlib.Path(bindir.name) / "hexaglide")
    env = dict(os.environ, PATH=bindir.name + os.pathsep + os.environ.get("PATH", ""),
               PYTHONDONTWRITEBYTECODE="1")
    env.pop("XDG_STATE_HOME", None)
    if args.python_path:
        env["PYTHONPATH"] = str(pathlib.Path(args.python_path).resolve())
    failures, counted = [], {"console": 0, "python": 0}
    check_readme(source, failures)
    pages = [source / "README.md"] + sorted((source / "docs").glob("*.md"))
    for path in pages:
        page = str(path.relative_to(source))
        check_links(path, source, failures)
        for info, start, lines in fenced_blocks(path.read_text()):
            if info == "console":
                counted["console"] += len(commands(lines, start))
                run_console(page, start, lines, env, source, failures)
            elif info == "python" and args.python_path:
                counted["python"] += 1
                run_python(page, start, lines, env, source, failures)
    print(f"{counted['console']} commands and {counted['python']} Python blocks of {len(pages)} pages")
    for failure in failures:
        print("FAILED: " + failure, file=sys.stderr)
    if counted["console"] == 0:
        print("FAILED: no console block found", file=sys.stderr)
        return 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
