#!/usr/bin/env python3
"""Every project include is within the including target's declared links.

    scripts/check-links.py BUILD/lintel-targets.json

The JSON is CMake's own view of the targets (cmake/LintelTargetGraph.cmake writes it at
configure time): each target's sources, what it links (LINK_LIBRARIES) and what it passes on
(INTERFACE_LINK_LIBRARIES; a private dependency of a static library shows there as
$<LINK_ONLY:...> and is not passed on). A header belongs to the library whose sources sit in
its folder (the one with a source of the same name where a folder holds several). A target
may include its own headers, those of what it links, and those that what it links passes on.
Every include of a project header outside that set is printed as
    FILE:LINE: TARGET includes HEADER (of OWNER), which it does not link
and the exit status is 1; 0 when there is none.
"""
import json
import os
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')
SOURCE_EXT = ('.cpp', '.cc', '.h')


def load(path):
    """The root and targets; a relative root is taken from the JSON's folder, a relative
    target folder from the root (as the test's fixture has them)."""
    with open(path, encoding='utf-8') as f:
        graph = json.load(f)
    root = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(path)), graph['root']))
    for t in graph['targets'].values():
        t['dir'] = os.path.normpath(os.path.join(root, t['dir']))
    return root, graph['targets']


def source_files(root, name, t):
    out = []
    for s in t['sources']:
        p = s if os.path.isabs(s) else os.path.join(t['dir'], s)
        p = os.path.normpath(p)
        if p.endswith(SOURCE_EXT) and p.startswith(root + os.sep) and '_autogen' not in p:
            out.append(p)
    return out


def owners(root, targets):
    """folder -> [(target, set of source stems)], library targets only."""
    by_dir = {}
    for name, t in targets.items():
        if not t['type'].endswith('_LIBRARY') or t['type'] == 'INTERFACE_LIBRARY':
            continue
        for p in source_files(root, name, t):
            entry = by_dir.setdefault(os.path.dirname(p), {})
            entry.setdefault(name, set()).add(os.path.splitext(os.path.basename(p))[0])
    return by_dir


def owner_of(header, by_dir):
    candidates = by_dir.get(os.path.dirname(header))
    if not candidates:
        return None
    stem = os.path.splitext(os.path.basename(header))[0]
    for name, stems in sorted(candidates.items()):
        if stem in stems:
            return name
    return sorted(candidates)[0]


def passed_on(name, targets, memo):
    """What linking `name` makes usable: itself and, recursively, what it passes on."""
    if name in memo:
        return memo[name]
    memo[name] = {name}
    t = targets.get(name)
    if t:
        for dep in t['public']:
            if dep.startswith('$<'):
                continue
            memo[name] |= passed_on(dep, targets, memo)
    return memo[name]


def check(root, targets):
    by_dir = owners(root, targets)
    memo = {}
    problems = []
    headers_of = {}
    for folder, entry in by_dir.items():
        for name in entry:
            headers_of.setdefault(name, [])
        for f in sorted(os.listdir(folder)):
            p = os.path.join(folder, f)
            if f.endswith('.h') and owner_of(p, by_dir) in entry:
                headers_of[owner_of(p, by_dir)].append(p)
    for name, t in sorted(targets.items()):
        if t['type'] == 'INTERFACE_LIBRARY':
            continue
        usable = {name}
        for dep in t['links']:
            if not dep.startswith('$<'):
                usable |= passed_on(dep, targets, memo)
        files = set(source_files(root, name, t)) | set(headers_of.get(name, []))
        for path in sorted(files):
            with open(path, encoding='utf-8') as f:
                for number, line in enumerate(f, 1):
                    m = INCLUDE.match(line)
                    if not m:
                        continue
                    inc = m.group(1)
                    header = os.path.normpath(os.path.join(root, inc))
                    if not os.path.exists(header):
                        local = os.path.normpath(os.path.join(os.path.dirname(path), inc))
                        if not os.path.exists(local):
                            continue  # generated (moc, ui) or outside the project
                        header = local
                    owner = owner_of(header, by_dir)
                    if owner is None or owner in usable:
                        continue
                    problems.append('%s:%d: %s includes %s (of %s), which it does not link' %
                                    (os.path.relpath(path, root), number, name,
                                     os.path.relpath(header, root), owner))
    return problems


def main(argv):
    if len(argv) != 2:
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        return 2
    root, targets = load(argv[1])
    problems = check(root, targets)
    for p in problems:
        print(p)
    if problems:
        print('check-links: %d include(s) outside the including target\'s links' % len(problems),
              file=sys.stderr)
        return 1
    print('check-links: %d targets, every project include within its target\'s links' %
          len(targets), file=sys.stderr)
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
