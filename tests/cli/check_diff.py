#!/usr/bin/python3
"""check_diff.py DIFF_OUTPUT MIN_LINEAR_PSNR MIN_SRGB_PSNR: checks what
`ptvk diff` printed (saved in DIFF_OUTPUT): both rows (linear RGBA, sRGB over
the background) are there, every figure is finite and non-negative, and each
PSNR reaches its floor. Prints the rows and the margins."""
import math
import re
import sys

text = open(sys.argv[1]).read()
floors = {"linear RGBA": float(sys.argv[2]), "sRGB over bg": float(sys.argv[3])}
row = re.compile(r"^(linear RGBA|sRGB over bg) +rmse (\S+) +psnr (\S+) dB +max (\S+) +mean (\S+) +>1/255 (\S+)%$", re.M)
rows = {m.group(1): [float(v) for v in m.groups()[1:]] for m in row.finditer(text)}
print(text, end="")
for name, floor in floors.items():
    assert name in rows, f"no '{name}' row in the diff output"
    rmse, psnr, max_abs, mean_abs, above = rows[name]
    for label, v in (("rmse", rmse), ("max", max_abs), ("mean", mean_abs), (">1/255", above)):
        assert math.isfinite(v) and v >= 0, f"{name}: {label} is {v}"
    assert psnr >= floor, f"{name}: PSNR {psnr} dB is below the floor of {floor} dB"
    print(f"{name}: PSNR {psnr} dB, {psnr - floor:.2f} dB above the floor of {floor} dB")
