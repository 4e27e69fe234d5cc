#!/usr/bin/env python3
"""Checks the citations of the project's docs: usage `check_citations.py REPO_ROOT`.

Every `docs/<name>.md §N` or `docs/<name>.md §N.M` in include/, src/, tests/, bench/, README.md
and docs/*.md must name an existing file and a numbered heading in it (`## N. Title`,
`### N.M Title`). Ranges (`§4-§6`, `§4–§6`) and lists (`§3, §4`) after one file mention are
checked number by number; a mention that ends a line may have its sections open the next.
Mentions of notes kept outside the repository (FORBIDDEN below) are errors too. Prints one line
per problem (path:line: ...) and exits 1, or a one-line summary and exits 0. Skips itself and
binary files.
"""
import os
import re
import sys

SCAN_DIRS = ("include", "src", "tests", "bench")
SECTION = r"§\s?(\d+(?:\.\d+)*)"
CITATION = re.compile(r"\bdocs/([\w.-]+?\.md)\s+" + SECTION +
                      r"((?:\s*(?:[-–]|,|and)\s*§\s?\d+(?:\.\d+)*)*)")
MORE = re.compile(SECTION)
FORBIDDEN = re.compile(r"\bMODEL\.md|\bEQUATIONS\.md|(?i:model\s+notes)|\.\./shared")
HEADING = re.compile(r"^#{1,6}\s+(\d+(?:\.\d+)*)\.?\s")
# a file mention ending a line, its sections at the start of the next (after a comment marker)
LINE_END = re.compile(r"\bdocs/[\w.-]+?\.md\s*$")
LINE_START = re.compile(r"^\s*(?://[/!<]?|\*|#+)?\s*(?=§)")


def files_to_scan(root):
    for d in SCAN_DIRS:
        for top, dirs, names in os.walk(os.path.join(root, d)):
            dirs[:] = sorted(n for n in dirs if not n.startswith(".") and not n.startswith("build"))
            for n in sorted(names):
                yield os.path.join(top, n)
    yield os.path.join(root, "README.md")
    docs = os.path.join(root, "docs")
    if os.path.isdir(docs):
        for n in sorted(os.listdir(docs)):
            if n.endswith(".md"):
                yield os.path.join(docs, n)


def read_text(path):
    """The file's lines, or None for a binary or unreadable file."""
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError:
        return None
    if b"\0" in data[:8192]:
        return None
    try:
        return data.decode("utf-8").splitlines()
    except UnicodeDecodeError:
        return None


def headings(path, cache):
    if path not in cache:
        lines = read_text(path) if os.path.isfile(path) else None
        cache[path] = None if lines is None else {
            m.group(1) for m in map(HEADING.match, lines) if m}
    return cache[path]


def main(argv):
    if len(argv) != 2 or not os.path.isdir(argv[1]):
        print("usage: check_citations.py REPO_ROOT", file=sys.stderr)
        return 2
    root = os.path.abspath(argv[1])
    me = os.path.abspath(__file__)
    cache, problems, cited, count = {}, [], set(), 0
    for path in files_to_scan(root):
        if os.path.abspath(path) == me or not os.path.isfile(path):
            continue
        lines = read_text(path)
        if lines is None:
            continue
        rel = os.path.relpath(path, root)
        for no, line in enumerate(lines, 1):
            for m in FORBIDDEN.finditer(line):
                problems.append(f"{rel}:{no}: mentions '{m.group(0)}', which is not in the "
                                "repository; cite docs/ instead")
            if LINE_END.search(line) and no < len(lines) and LINE_START.match(lines[no]):
                line += " " + LINE_START.sub("", lines[no])
            for m in CITATION.finditer(line):
                doc = m.group(1)
                target = os.path.join(root, "docs", doc)
                numbers = [m.group(2)] + MORE.findall(m.group(3))
                known = headings(target, cache)
                cited.add(doc)
                count += len(numbers)
                if known is None:
                    problems.append(f"{rel}:{no}: cites docs/{doc}, which does not exist")
                    continue
                for n in numbers:
                    if n not in known:
                        problems.append(f"{rel}:{no}: cites docs/{doc} §{n}, which is not a "
                                        "section heading there")
    for p in problems:
        print(p)
    if problems:
        return 1
    print(f"{count} citations of {len(cited)} documents checked")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
