#!/usr/bin/python3
"""Builds the main-gear strut tables of the flywheel airplane (report eq 3a.3, Figures 13-14,
which our copy cannot show) from oleo-pneumatic strut physics at F-111 scale, and prints them
as the JSON "x"/"y" objects of diagrams/airplane_flywheel.json's lookup blocks.

Air spring (Figure 14's role), polytropic compression of the strut's air volume:
    FVMS(s) = AA * (PA0 * (VA0 / (VA0 - AA*s))**N - PATM)
Orifice damping coefficient (Figure 13's role), velocity-squared law through a metering pin:
    AVM(s) = RHO * AH**3 / (2 * CD**2 * AN(s)**2),   AN(s) = AN0 + (AN1 - AN0) * s / SMAX

Sizing (every value an estimate; see the diagram's parameter sources):
- static load per main gear WGEAR = 26,500 lbf (60,000 lb landing weight, 88.5 % on two mains);
- air piston area AA = 20 in^2; static stroke 75 % of SMAX = 15 in; extended (precharge)
  force 30 % of the static force, i.e. a static compression ratio VA0/(VA0 - AA*s_static) = 3.3:
  VA0 = AA*s_static/(1 - 1/3.3), PA0 = (WGEAR/AA + PATM)/3.3;
- N = 1.1, between isothermal and adiabatic for a landing stroke;
- hydraulic area AH = 30 in^2, metering orifice 1.2 in^2 extended to 0.9 in^2 at full stroke,
  CD = 0.7, oil 0.0307 lbm/in^3.
"""
import json

G = 386.08858
WGEAR, AA, SMAX, PATM, N = 26500.0, 20.0, 15.0, 14.7, 1.1
S_STATIC = 0.75 * SMAX
CR_STATIC = 3.3
VA0 = AA * S_STATIC / (1 - 1 / CR_STATIC)
PA0 = (WGEAR / AA + PATM) / CR_STATIC
RHO, AH, CD, AN0, AN1 = 0.0307 / G, 30.0, 0.7, 1.2, 0.9

strokes = [i * 1.0 for i in range(0, 15)] + [14.5, 15.0]
strokes = sorted(set(strokes))
force = [AA * (PA0 * (VA0 / (VA0 - AA * s)) ** N - PATM) for s in strokes]
damping = [RHO * AH ** 3 / (2 * CD ** 2 * (AN0 + (AN1 - AN0) * s / SMAX) ** 2) for s in strokes]

print(f"# VA0 = {VA0:.2f} in^3, PA0 = {PA0:.2f} psia")
print('"x": ' + json.dumps({"unit": "in", "values": strokes}) + ",")
print('"y": ' + json.dumps({"unit": "lbf", "values": [round(f, 1) for f in force]}))
print('"y": ' + json.dumps({"unit": "lbf*s^2/in^2", "values": [round(d, 5) for d in damping]}))
