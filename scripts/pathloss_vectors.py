#!/usr/bin/env python3
"""Independent reference values for src/radio/pathloss.rs tests.

Typed from TR 36.777 Annex B (Tables B-1, B-2) and TR 38.901 (Tables 7.4.1-1, 7.4.2-1) with
the corrections of shared/design/channel-model.md; only the standard library is used. Run it
and paste the printed values into the tests when a formula's reference changes.
"""
from math import log10, exp, sqrt, pi

C = 299792458.0
FC = 2.1

def d3(d2, h, hbs):
    return max(sqrt(d2 * d2 + (hbs - h) ** 2), 1.0)

def fspl(d3d, fc):
    return 32.44 + 20 * log10(fc) + 20 * log10(d3d)

def umi_av(d2, h, hbs=10.0, fc=FC):
    p1 = 233.98 * log10(h) - 0.95
    d1 = max(294.05 * log10(h) - 432.94, 18.0)
    plos = 1.0 if d2 <= d1 else d1 / d2 + exp(-d2 / p1) * (1 - d1 / d2)
    dd = d3(d2, h, hbs)
    los = max(fspl(dd, fc), 30.9 + (22.25 - 0.5 * log10(h)) * log10(dd) + 20 * log10(fc))
    nlos = max(los, 32.4 + (43.2 - 7.6 * log10(h)) * log10(dd) + 20 * log10(fc))
    return plos, los, nlos, max(5 * exp(-0.01 * h), 2)

def umi_sc(d2, h, hbs=10.0, fc=FC):
    plos = 1.0 if d2 <= 18 else 18 / d2 + exp(-d2 / 36) * (1 - 18 / d2)
    dbp = 4 * (hbs - 1) * (h - 1) * fc * 1e9 / C
    dd = d3(d2, h, hbs)
    if d2 <= dbp:
        los = 32.4 + 21 * log10(dd) + 20 * log10(fc)
    else:
        los = 32.4 + 40 * log10(dd) + 20 * log10(fc) - 9.5 * log10(dbp ** 2 + (hbs - h) ** 2)
    nlos = max(los, 35.3 * log10(dd) + 22.4 + 21.3 * log10(fc) - 0.3 * (h - 1.5))
    return plos, los, nlos, dbp

def uma_av(d2, h, hbs=25.0, fc=FC):
    p1 = 4300 * log10(h) - 3800
    d1 = max(460 * log10(h) - 700, 18.0)
    plos = 1.0 if d2 <= d1 else d1 / d2 + exp(-d2 / p1) * (1 - d1 / d2)
    dd = d3(d2, h, hbs)
    los = 28.0 + 22 * log10(dd) + 20 * log10(fc)
    nlos = max(los, -17.5 + (46 - 7 * log10(h)) * log10(dd) + 20 * log10(40 * pi * fc / 3))
    return plos, los, nlos, 4.64 * exp(-0.0066 * h)

print("umi_av(500,25)", umi_av(500, 25), "d3d", d3(500, 25, 10))
print("umi_av(100,30)", umi_av(100, 30))
print("umi_sc(500,20)", umi_sc(500, 20))
print("umi_sc(300,1.5)", umi_sc(300, 1.5))
print("uma_av(500,30)", uma_av(500, 30))
