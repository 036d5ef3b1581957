#!/usr/bin/env python3
"""Lists C++ function bodies longer than a limit (lines from the signature's first line to the
closing brace). A brace-matching scan that skips comments, string and character literals, raw
strings and preprocessor lines; a top-level `{` opens a function when the text before it ends
with `)` (optionally followed by const / noexcept / override / a trailing return type or a
member-initialiser list). Bodies of namespaces, classes, structs, enums and initialiser lists are
not functions; lambdas count toward the function that holds them.

Usage: long_functions.py [--max N] [--all] [--except FILE:NAME]... FILE_OR_DIR...
Exit 1 when a function is over --max (default 80) lines, 0 otherwise; --all lists every function.
--except names a data table (one row per line), which may be longer (default: the parameter table).
"""
import argparse
import os
import re
import sys

SOURCE_EXTENSIONS = (".cpp", ".hpp", ".h", ".cc", ".cxx")
NOT_FUNCTION = re.compile(r"\b(namespace|class|struct|enum|union)\b[^;{}()]*$")
CONTROL = re.compile(r"\b(if|for|while|switch|catch)\s*$")


def blank_out(text):
    """`text` with comments, literals and preprocessor lines replaced by spaces (newlines kept)."""
    out = []
    i, n = 0, len(text)
    line_start = True
    while i < n:
        c = text[i]
        if line_start and c == "#":
            # A preprocessor line, with its backslash continuations.
            while i < n and not (text[i] == "\n" and text[i - 1] != "\\"):
                out.append("\n" if text[i] == "\n" else " ")
                i += 1
            continue
        if c == "\n":
            line_start = True
            out.append(c)
            i += 1
            continue
        if not c.isspace():
            line_start = False
        if text.startswith("//", i):
            while i < n and text[i] != "\n":
                out.append(" ")
                i += 1
            continue
        if text.startswith("/*", i):
            end = text.find("*/", i + 2)
            end = n if end < 0 else end + 2
            out.extend("\n" if ch == "\n" else " " for ch in text[i:end])
            i = end
            continue
        raw = re.match(r'R"([^()\\\s]{0,16})\(', text[i:i + 20])
        if raw and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            closing = ")" + raw.group(1) + '"'
            end = text.find(closing, i + raw.end())
            end = n if end < 0 else end + len(closing)
            out.extend("\n" if ch == "\n" else " " for ch in text[i:end])
            i = end
            continue
        if c in "\"'":
            # A digit separator (1'000) is not a character literal.
            if c == "'" and i > 0 and text[i - 1].isalnum() and i + 1 < n and text[i + 1].isalnum():
                out.append(" ")
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            end = min(j + 1, n)
            out.extend(" " for _ in text[i:end])
            i = end
            continue
        out.append(c)
        i += 1
    return "".join(out)


def function_name(header):
    """The name before the parameter list in `header` (the text between the previous `;`/`}` and `{`)."""
    depth = 0
    for k in range(len(header) - 1, -1, -1):
        ch = header[k]
        if ch == ")":
            depth += 1
        elif ch == "(":
            depth -= 1
            if depth == 0:
                m = re.search(r"([~\w:<>=!+\-*/\[\]&|^%]+|operator\s*\(\s*\))\s*$", header[:k])
                if m:
                    return m.group(1), header[:k]
    return None, header


def looks_like_function(header):
    h = header.rstrip()
    if not h or NOT_FUNCTION.search(h) or h.endswith("=") or h.endswith(","):
        return False
    # Strip a member-initialiser list: `) : a_(x), b_(y)` ends in `)` too, so the test below holds.
    h = re.sub(r"\b(const|noexcept|override|final|mutable)\b\s*$", "", h).rstrip()
    h = re.sub(r"->\s*[\w:<>,\s*&]+$", "", h).rstrip()  # trailing return type
    if not h.endswith(")"):
        return False
    name, before = function_name(h)
    if name is None or CONTROL.search(before) or name in ("if", "for", "while", "switch", "catch", "return"):
        return False
    return True


def functions(path):
    with open(path, encoding="utf-8", errors="replace") as f:
        text = blank_out(f.read())
    results = []
    stack = []  # (kind, start_line, name) for every open brace
    header_start = 0
    line = 1
    for i, ch in enumerate(text):
        if ch == "\n":
            line += 1
        elif ch in ";}" and not any(kind == "function" for kind, _, _ in stack):
            if ch == "}" and stack:
                stack.pop()
            header_start = i + 1
        elif ch == "{":
            if any(kind == "function" for kind, _, _ in stack):
                stack.append(("inner", line, None))
                continue
            header = text[header_start:i]
            if looks_like_function(header):
                name, _ = function_name(header.rstrip())
                stripped = header.lstrip()
                first_line = line - header.count("\n") + (len(header) - len(stripped) and header[: len(header) - len(stripped)].count("\n"))
                stack.append(("function", first_line, name))
            else:
                stack.append(("scope", line, None))
                header_start = i + 1
        elif ch == "}" and stack:
            kind, start, name = stack.pop()
            if kind == "function":
                results.append((name, start, line, line - start + 1))
                header_start = i + 1
    return results


def source_files(paths):
    for p in paths:
        if os.path.isdir(p):
            for root, _, names in os.walk(p):
                for name in sorted(names):
                    if name.endswith(SOURCE_EXTENSIONS):
                        yield os.path.join(root, name)
        else:
            yield p


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max", type=int, default=80, help="the longest allowed function [lines] (default 80)")
    parser.add_argument("--all", action="store_true", help="list every function, longest first")
    parser.add_argument("--except", dest="exempt", action="append", default=None, metavar="FILE:NAME",
                        help="a data table allowed to be longer (default: core/src/params.cpp:parameterTable)")
    parser.add_argument("paths", nargs="+")
    args = parser.parse_args()
    rows = []
    for path in source_files(args.paths):
        for name, start, end, length in functions(path):
            rows.append((length, path, start, name))
    rows.sort(key=lambda r: (-r[0], r[1], r[2]))
    exempt = set(args.exempt if args.exempt is not None else ["core/src/params.cpp:parameterTable"])
    over = [r for r in rows if r[0] > args.max and f"{os.path.normpath(r[1])}:{r[3]}" not in exempt]
    for length, path, start, name in rows if args.all else over:
        print(f"{length:5d}  {path}:{start}  {name}")
    return 1 if over else 0


if __name__ == "__main__":
    sys.exit(main())
