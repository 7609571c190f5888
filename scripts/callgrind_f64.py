#!/usr/bin/env python3
"""Dynamic count of the f64 operations of a callgrind profile (run with --dump-instr=yes
--compress-pos=no --compress-strings=no): executed instructions of BINARY mapped to their
mnemonics with objdump, per STEPS. The basis of the thumbv7em estimate in benches/README.md,
where each f64 operation is a soft-float library call. Usage: callgrind_f64.py OUT BINARY STEPS"""
import collections
import re
import subprocess
import sys

cg, binpath, steps = sys.argv[1], sys.argv[2], int(sys.argv[3])
counts = collections.Counter(); ob = None; skip = False; fn = None; fnfirst = {}
for line in open(cg):
    if line.startswith("ob="): ob = line[3:].strip(); continue
    if line.startswith("fn="): fn = line[3:].strip(); continue
    if line.startswith("calls="): skip = True; continue
    if line.startswith("0x"):
        if skip: skip = False; continue
        a, _, c = line.split()[:3]
        if ob == binpath:
            a = int(a, 16); counts[a] += int(c)
            if fn and fn not in fnfirst: fnfirst[fn] = a
# base offset via measured_step
nm = subprocess.run(["nm", "-C", binpath], capture_output=True, text=True).stdout
sym = [l for l in nm.splitlines() if "measured_step" in l][0]
file_addr = int(sym.split()[0], 16)
rt = [a for f, a in fnfirst.items() if "measured_step" in f][0]
off = rt - file_addr
dis = subprocess.run(["objdump", "-d", "--no-show-raw-insn", binpath], capture_output=True, text=True).stdout
mn = {}
for l in dis.splitlines():
    m = re.match(r"\s+([0-9a-f]+):\s+(\S+)\s*(.*)", l)
    if m: mn[int(m.group(1), 16)] = (m.group(2), m.group(3))
cls = collections.Counter(); total = 0; unknown = 0
for a, c in counts.items():
    total += c
    ins = mn.get(a - off)
    if not ins: unknown += c; continue
    op = ins[0]
    if re.match(r"v?(add|sub)sd", op): cls["add/sub"] += c
    elif re.match(r"v?(add|sub)pd", op): cls["add/sub"] += 2 * c
    elif re.match(r"v?mulsd", op): cls["mul"] += c
    elif re.match(r"v?mulpd", op): cls["mul"] += 2 * c
    elif re.match(r"vfn?m(add|sub)\d+sd", op): cls["fma(mul+add)"] += c
    elif re.match(r"vfn?m(add|sub)\d+pd", op): cls["fma(mul+add)"] += 2 * c
    elif re.match(r"v?divsd", op): cls["div"] += c
    elif re.match(r"v?divpd", op): cls["div"] += 2 * c
    elif re.match(r"v?sqrtsd", op): cls["sqrt"] += c
    elif re.match(r"v?u?comisd|v?cmp\w*sd", op): cls["compare"] += c
    elif re.match(r"v?(min|max)[sp]d", op): cls["min/max"] += c
    elif re.match(r"v?cvt", op): cls["convert"] += c
print(f"executed instructions per step: {total/steps:.0f} (unmapped {unknown/steps:.0f})")
for k, v in sorted(cls.items()): print(f"  f64 {k:14s} {v/steps:8.0f} per step")
