#!/usr/bin/env python3
# Generates catalogs/vendor-example-stock.csv (run from the repository root) (and the ';' decimal-comma twin). INVENTED data.
import math
G = {"EN 10270-1 SH": 81.5e9, "EN 10270-1 DH": 81.5e9, "EN 10270-3 1.4310": 73e9, "CuSn6": 40e9, "CuBe2": 42e9}
rows = [
  # material, d, D, n, L0, ends, finish, price, stock
  ("EN 10270-1 SH", 1.5, 30, 10, 105, "closed and ground", "zinc plated", 2.95, 420),
  ("EN 10270-1 SH", 1.5, 30, 10.5, 105, "closed and ground", "zinc plated", 2.95, 380),
  ("EN 10270-1 SH", 2.0, 30, 10, 105, "closed and ground", "zinc plated", 3.10, 260),
  ("EN 10270-1 SH", 2.0, 35, 8, 105, "closed and ground", "zinc plated", 3.25, 190),
  ("EN 10270-1 SH", 2.0, 35, 12.5, 105, "closed and ground", "zinc plated", 3.40, 150),
  ("EN 10270-1 SH", 2.5, 35, 10, 105, "closed and ground", "zinc plated", 3.60, 210),
  ("EN 10270-1 SH", 2.5, 40, 10.5, 105, "closed and ground", "oiled", 3.80, 95),
  ("EN 10270-1 SH", 2.5, 45, 13, 105, "closed and ground", "oiled", 4.10, 60),
  ("EN 10270-1 SH", 3.0, 30, 10, 105, "closed and ground", "zinc plated", 3.95, 130),
  ("EN 10270-1 SH", 3.0, 40, 8, 105, "closed and ground", "zinc plated", 4.40, 75),
  ("EN 10270-1 SH", 3.0, 50, 13.5, 105, "closed and ground", "oiled", 5.20, 40),
  ("EN 10270-1 SH", 3.5, 45, 10, 110, "closed and ground", "oiled", 5.60, 35),
  ("EN 10270-1 DH", 1.5, 32, 10, 105, "closed & ground", "shot peened", 3.90, 120),
  ("EN 10270-1 DH", 2.0, 30, 16, 105, "closed & ground", "shot peened", 4.20, 80),
  ("EN 10270-1 DH", 2.5, 35, 10.5, 105, "closed & ground", "shot peened", 4.60, 0),
  ("EN 10270-1 DH", 3.0, 45, 20, 110, "closed & ground", "shot peened", 6.30, 22),
  ("EN 10270-3 1.4310", 1.5, 30, 10, 105, "closed and ground", "passivated", 5.80, 140),
  ("EN 10270-3 1.4310", 2.0, 35, 10, 105, "closed and ground", "passivated", 6.40, 110),
  ("EN 10270-3 1.4310", 2.5, 40, 8.5, 105, "closed and ground", "passivated", 7.10, 45),
  ("EN 10270-3 1.4310", 3.0, 45, 13, 105, "closed", "passivated", 7.90, 30),
  ("EN 10270-3 1.4310", 3.5, 55, 16, 110, "Closed, not ground", "passivated", 9.80, 12),
  ("CuSn6", 2.0, 30, 10, 105, "closed and ground", "bright", 6.90, 60),
  ("CuSn6", 2.5, 35, 10, 105, "closed and ground", "bright", 7.60, 48),
  ("CuSn6", 3.0, 30, 10, 105, "closed and ground", "bright", 8.20, 55),
  ("CuSn6", 3.0, 40, 12.5, 105, "closed and ground", "bright", 8.90, 20),
  ("CuSn6", 4.0, 60, 8, 110, "closed", "bright", 11.50, 8),
  ("CuBe2", 2.0, 35, 16, 105, "closed and ground", "age hardened", 14.80, 15),
  ("CuBe2", 2.5, 40, 10, 105, "closed and ground", "age hardened", 16.20, 10),
  ("CuBe2", 3.0, 50, 25, 110, "closed and ground", "age hardened", 19.40, 4),
  ("EN 10270-1 SH", 2.0, 40, 10, 105, "closed and ground", "zinc plated", 3.30, 170),
  # Thin wire and few coils, the kind that stays clear of solid over the paper's joint
  # workspace (docs/CATALOGUES.md): added after the default constraints landed, when every
  # part above turned out to go solid in it. Invented like the rest.
  ("EN 10270-1 SH", 0.8, 15, 6, 105, "closed and ground", "zinc plated", 1.45, 800),
  ("EN 10270-1 SH", 1.0, 15, 5, 105, "closed and ground", "zinc plated", 1.60, 650),
  ("EN 10270-1 SH", 1.0, 20, 8, 105, "closed and ground", "zinc plated", 1.75, 540),
  ("EN 10270-1 DH", 1.0, 25, 6, 105, "closed & ground", "shot peened", 2.40, 300),
  ("EN 10270-1 DH", 1.2, 20, 5, 105, "closed & ground", "shot peened", 2.55, 220),
  ("EN 10270-3 1.4310", 1.0, 20, 6, 105, "closed and ground", "passivated", 3.90, 260),
]
WRONG = 29  # 0-based index of the row whose published rate is deliberately wrong (a decimal slip, x10)
def sig3(x):
    return float("%.3g" % x)
def fmt(x):
    s = ("%.2f" % x).rstrip("0").rstrip(".") if isinstance(x, float) else str(x)
    return s
out = []
for i, (mat, d, D, n, L0, ends, finish, price, stock) in enumerate(rows):
    prefix = {"EN 10270-1 SH": "SH", "EN 10270-1 DH": "DH", "EN 10270-3 1.4310": "ST", "CuSn6": "CS", "CuBe2": "CB"}[mat]
    part = "VX-%s-%03d-%03d-%s" % (prefix, round(d * 100), round(D * 10), ("%g" % n).replace(".", "p"))
    k = G[mat] * (d * 1e-3) ** 4 / (8 * (D * 1e-3) ** 3 * n) / 1e3  # N/mm
    rate = sig3(k * (10 if i == WRONG else 1))
    nt = n + 2
    Lc = nt * d if "ground" in ends and "not" not in ends.lower() else (nt + 1.5) * d
    maxload = sig3(k * (L0 - Lc) * 0.8)
    out.append([part, mat, fmt(D + d), fmt(D - d), fmt(d), fmt(L0), ("%g" % nt), ("%g" % n), ("%g" % rate),
                ("%g" % maxload), fmt(round(Lc, 2)), ends, finish, "%.2f" % price, str(stock)])
header = ["Part Number", "Material", "Outside Diameter (mm)", "Inside Diameter (mm)", "Wire Diameter (mm)",
          "Free Length (mm)", "Total Coils", "Active Coils", "Rate (N/mm)", "Max Load (N)", "Solid Length (mm)",
          "Ends", "Finish", "Price EUR", "Stock"]
note = ("# INVENTED EXAMPLE in a vendor's layout (Lee Spring / Gutekunst style metric columns) for docs/CATALOGUES.md - "
        "NOT any vendor's real data: part numbers, prices, stock and published figures are made up. Rates are G d^4/(8 D^3 n) "
        "with the G of catalogs/materials.json (EN 10270-1 81.5 GPa, 1.4310 73 GPa, CuSn6 40 GPa, CuBe2 42 GPa), rounded to "
        "3 digits; row %d (part %s) has its published rate ten times too high ON PURPOSE, to show the cross-check.")
def q(s, sep):
    return '"%s"' % s if (sep in s or '"' in s) else s
with open("catalogs/vendor-example-stock.csv", "w") as f:
    f.write(note % (WRONG + 3, out[WRONG][0]) + "\n")
    f.write(",".join(header) + "\n")
    for r in out:
        f.write(",".join(q(c, ",") for c in r) + "\n")
with open("catalogs/vendor-example-stock-semicolon.csv", "w", newline="") as f:
    f.write("\ufeff" + (note % (WRONG + 3, out[WRONG][0])).replace(" in a vendor's", " (semicolons, decimal commas, BOM, CRLF) in a vendor's") + "\r\n")
    f.write(";".join(header) + "\r\n")
    for r in out:
        f.write(";".join(q(c.replace(".", ",") if c.replace(".", "").replace("-", "").isdigit() else c, ";") for c in r) + "\r\n")
