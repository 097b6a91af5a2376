#!/usr/bin/env python3
"""Groups heap_peak.c's blocks by their allocating stack, largest first, with function names (addr2line)."""
import collections
import re
import subprocess
import sys

lines = open(sys.argv[1]).read().splitlines()
print(lines[0])
groups = collections.defaultdict(lambda: [0, 0])
for line in lines[1:]:
    parts = line.split()
    groups[tuple(parts[3:11])][0] += int(parts[1])  # parts[2] is the hook itself
    groups[tuple(parts[3:11])][1] += 1
names = {}


def name(frame):
    if frame not in names:
        m = re.match(r'(.+)\+0x([0-9a-f]+)$', frame)
        out = subprocess.run(['addr2line', '-f', '-C', '-e', m.group(1), hex(int(m.group(2), 16) - 1)],
                             capture_output=True, text=True).stdout.split('\n') if m else ['?']
        names[frame] = out[0] if out[0] and out[0] != '??' else frame.rsplit('/', 1)[-1]
    return names[frame]


for stack, (size, count) in sorted(groups.items(), key=lambda kv: -kv[1][0]):
    print(f"{size / 2**20:8.1f} MB in {count} blocks: " + " < ".join(re.sub(r'\(.*', '', name(f)) for f in stack[:6]))
