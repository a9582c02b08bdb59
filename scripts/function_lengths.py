#!/usr/bin/env python3
"""Lines per function definition (signature line to closing brace) in C++ files whose functions
start in column 0 (this project's style). usage: python3 scripts/function_lengths.py FILE... [--top N]  (docs/architecture.md)"""
import sys, re
args = sys.argv[1:]; top = 10
if '--top' in args: i = args.index('--top'); top = int(args[i+1]); del args[i:i+2]
rows = []
for path in args:
    lines = open(path).read().split('\n')
    i = 0
    while i < len(lines):
        l = lines[i]
        if l and not l[0].isspace() and l[0] not in '}#/' and not re.match(r'(namespace|using|struct|class|enum|template|constexpr|inline constexpr|static_assert|extern)\b', l) and '(' in l:
            # find the line where the body opens: a line ending with '{' at depth 0 before any ';'
            j = i; sig = l
            while j < len(lines) and not lines[j].rstrip().endswith('{') and not lines[j].rstrip().endswith(';'):
                j += 1
            if j < len(lines) and lines[j].rstrip().endswith('{'):
                depth = 0; k = j
                for k in range(j, len(lines)):
                    s = re.sub(r'"(\\.|[^"\\])*"', '""', lines[k]); s = re.sub(r"'(\\.|[^'\\])*'", "''", s); s = s.split('//')[0]
                    depth += s.count('{') - s.count('}')
                    if depth == 0: break
                name = re.search(r'([A-Za-z_:~][A-Za-z_0-9:~<>]*)\s*\(', sig)
                rows.append((k - i + 1, f"{path}:{i+1}", name.group(1) if name else sig[:40]))
                i = k + 1; continue
        i += 1
rows.sort(reverse=True)
for n, where, name in rows[:top]: print(f"{n:5d}  {name:40s} {where}")
