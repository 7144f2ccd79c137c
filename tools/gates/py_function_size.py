#!/usr/bin/env python3
"""Gate: no Python function in tools/ over LIMIT lines (default 80), the rule the C++ tools are held to by
tools/.clang-tidy. A function's length runs from its `def` line to its last line (decorators excluded).
Prints file, line, name and length of each one over the limit and exits 1; exit 2 on a file that does not parse.
Usage: py_function_size.py SOURCE_DIR [LIMIT]   (checks SOURCE_DIR/tools/**/*.py)
"""
import ast
import pathlib
import sys


def long_functions(path, limit):
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            length = node.end_lineno - node.lineno + 1
            if length > limit:
                yield node.lineno, node.name, length


def main(argv):
    if len(argv) not in (2, 3):
        print("usage: py_function_size.py SOURCE_DIR [LIMIT]", file=sys.stderr)
        return 2
    root = pathlib.Path(argv[1])
    limit = int(argv[2]) if len(argv) == 3 else 80
    files = sorted((root / "tools").rglob("*.py"))
    if not files:
        print(f"py_function_size: no Python file under {root / 'tools'}", file=sys.stderr)
        return 2
    over = 0
    for path in files:
        try:
            found = list(long_functions(path, limit))
        except SyntaxError as e:
            print(f"{path}:{e.lineno}: does not parse: {e.msg}", file=sys.stderr)
            return 2
        for line, name, length in found:
            print(f"{path.relative_to(root)}:{line}: {name}() is {length} lines (limit {limit})")
            over += 1
    if over:
        print(f"tools Python function size: FAIL, {over} over {limit} lines")
        return 1
    print(f"tools Python function size: {len(files)} files, no function over {limit} lines")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
