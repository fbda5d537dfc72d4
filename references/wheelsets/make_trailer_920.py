#!/usr/bin/env python3
"""Writes the meridian half-sections of the railvv high-speed trailer wheelsets (closed polygons,
y along the axle, r >= 0), one CSV per design in DESIGNS below:
  trailer_920_s1002.csv        the reference wheelset (the [wheelset] section default): conical web
  trailer_920_light_s1002.csv  the light-design wheel of the paper's Section 5: thinner S-shaped web
Both share the S1002 tread, rim, hub, axle and the three brake discs; the discs' mass-equivalent
ring is sized so that each wheelset weighs Table 1's 1375 kg. Run from this folder
(`python3 make_trailer_920.py`); the CSVs are the shipped data. The dimensions and their sources
are written into each CSV's '#' header."""
import math

RHO = 7850.0
TABLE1_MASS = 1375.0  # paper Table 1, wheelset mass [kg]
DISC_RING_T = 0.110  # disc width [m] (ventilated 640 x 110 mm discs)
DISC_BORE_R = 0.125  # disc hub radius [m] (250 mm hubs)
HUB_R = 0.145        # wheel hub outer radius [m] (290 mm)

def s1002(S):
    """S1002 height F(S) [mm] above the taping-line radius; S [mm] towards the field side."""
    if S >= 32.15796:
        return 1.364323640 - 0.066666667 * S
    if S >= -26.0:
        c = [0.0, -3.358537058e-02, 1.565681624e-03, -2.810427944e-05, 5.844240864e-08,
             -1.562379023e-08, 5.309217349e-15, -5.957839843e-12, 2.646656573e-13]
        return sum(ci * S**i for i, ci in enumerate(c))
    if S >= -35.0:
        c = [4.320221063e+03, 1.038384026e+03, 1.065501873e+02, 6.051367875, 2.054332446e-01,
             4.169739389e-03, 4.687195829e-05, 2.252755540e-07]
        return -sum(ci * S**i for i, ci in enumerate(c))
    if S >= -38.426669071:
        return 16.446 - math.sqrt(13.0**2 - (S + 26.210665)**2)
    if S >= -39.764473993:
        return -93.576667419 - 2.747477419 * S
    if S >= -49.662510381:
        return 8.834924130 + math.sqrt(20.0**2 - (S + 58.558326413)**2)
    if S >= -62.764705882:
        return 16.0 + math.sqrt(12.0**2 - (S + 55.0)**2)
    return 9.519259302 + math.sqrt(max(0.0, 20.5**2 - (S + 49.5)**2))

R0 = 0.460          # nominal rolling radius (920 mm wheel)
Y_TAPE = 0.750      # taping line: 1500 mm between rolling circles
RIM_IN = 0.680      # flange back: 1360 mm back-to-back (= Y_TAPE - 70 mm)
RIM_OUT = 0.815     # rim outer face: 135 mm rim width
R_RIM = 0.385       # rim inner radius (75 mm radial rim thickness under the taping line)

# The two wheel designs: the web's centre line runs from y_hub (at r = HUB_R) to y_rim (at R_RIM),
# straight ('conical') or as a smooth S (the cubic 3 x^2 - 2 x^3 of the height fraction x: the web
# leaves the hub and meets the rim radially, its offset made in the middle); its thickness along the
# axle varies linearly from t_hub to t_rim. 'segments' is the number of straight pieces per face.
DESIGNS = {
    "trailer_920_s1002.csv": dict(
        web="conical", y_hub=0.760, y_rim=0.730, t_hub=0.040, t_rim=0.026, segments=1,
        title="two 920 mm monobloc wheels with a conical web",
        web_lines="""#  - web: conical, 40 mm thick at the hub, 26 mm at the rim, the typical light monobloc web
#    thickness (EN 13979-1 wheel design range); real light webs are curved: modelled straight."""),
    "trailer_920_light_s1002.csv": dict(
        web="s", y_hub=0.790, y_rim=0.715, t_hub=0.028, t_rim=0.018, segments=12,
        title="two 920 mm monobloc light-design\n# wheels with a thin S-shaped web",
        web_lines="""#  - web: the paper's 'monobloc, light design wheels' (Section 5; it gives no drawing): S-shaped, its
#    centre line from y = {y_hub:.3f} m at the hub (towards the hub's field-side face) to y = {y_rim:.3f} m at
#    the rim (towards the flange back), offset {off:.0f} mm along the axle as the cubic 3x^2 - 2x^3 of the
#    height fraction x, so that it leaves the hub and meets the rim radially (the S-web of light
#    wheels, whose curvature gives the radial flexibility that a thin straight web lacks); thickness
#    along the axle {t_hub_mm:.0f} mm at the hub to {t_rim_mm:.0f} mm at the rim ({t_mid_mm:.1f} mm normal to the web at
#    mid-height), 12-8 mm thinner than the reference section's conical web (an assumption: the paper
#    gives no thickness); {segments} straight pieces per face. Its free-free modes below 4.3 kHz and
#    their sensitivity to the web's thickness: docs/deck-reference.md#wheelset."""),
}


def web_faces(d):
    """The web's field-side face from the hub up to the rim and its flange-side face from the rim down."""
    def centre(x):
        s = x if d["web"] == "conical" else 3 * x * x - 2 * x ** 3
        return d["y_hub"] + (d["y_rim"] - d["y_hub"]) * s
    xs = [k / d["segments"] for k in range(d["segments"] + 1)]
    pts = [(centre(x), HUB_R + (R_RIM - HUB_R) * x, d["t_hub"] + (d["t_rim"] - d["t_hub"]) * x) for x in xs]
    field = [(y + t / 2, r) for (y, r, t) in pts]
    flange = [(y - t / 2, r) for (y, r, t) in reversed(pts)]
    return field, flange


def tread():
    """Tread + flange from the field-side face (S = +65) to the flange back (S = -70)."""
    S_values = [65.0, 60.0] + [float(s) for s in range(55, -26, -5)] + \
               [-26.0 - 2.0 * k for k in range(1, 22)] + [-70.0]
    out = []
    for S in S_values:
        F = s1002(min(S, 60.0)) - (0.066666667 * (S - 60.0) if S > 60.0 else 0.0)
        out.append((Y_TAPE + S / 1000.0, R0 + F / 1000.0))
    return out

def right_half(d, disc_ring_r):
    """Top outline of the right half (y > 0), from the journal end towards y = 0."""
    field, flange = web_faces(d)
    pts = [(1.095, 0.065), (0.905, 0.065), (0.905, 0.0825), (0.850, 0.0825), (0.850, 0.099),
           (0.840, 0.099), (0.840, HUB_R)]
    pts += field + [(RIM_OUT, R_RIM)]
    pts += tread()
    pts += [(RIM_IN, R_RIM)] + flange
    pts += [(0.665, HUB_R), (0.665, 0.099), (0.655, 0.099), (0.655, 0.0875)]
    h = DISC_RING_T / 2
    pts += [(0.420, 0.0875), (0.420, DISC_BORE_R), (0.360 + h, DISC_BORE_R), (0.360 + h, disc_ring_r),
            (0.360 - h, disc_ring_r), (0.360 - h, DISC_BORE_R), (0.300, DISC_BORE_R), (0.300, 0.0875),
            (0.060, 0.0875), (0.060, DISC_BORE_R), (h, DISC_BORE_R), (h, disc_ring_r)]
    return pts


def polygon(d, disc_ring_r):
    right = right_half(d, disc_ring_r)
    left = [(-y, r) for (y, r) in reversed(right)]
    return [(-1.095, 0.0), (1.095, 0.0)] + right + left + [(-1.095, 0.0)]


def integrals(pts):
    """Exact integrals over the polygon (Green): A, int r, int r y, int r^3, int r y^2."""
    I = dict(r=0.0, ry=0.0, r3=0.0, ry2=0.0)
    for (y0, r0), (y1, r1) in zip(pts[:-1], pts[1:]):
        # int f dA = oint F dy' style; use Gauss-Legendre on each edge of d(G)/dr = f with G = int f dr
        g = [(-math.sqrt(3/5), 5/9), (0.0, 8/9), (math.sqrt(3/5), 5/9)]
        for xi, w in g:
            t = 0.5 * (1 + xi); y = y0 + t * (y1 - y0); r = r0 + t * (r1 - r0); dy = (y1 - y0) * 0.5 * w
            # int over the area of f = -oint G(y, r) dy with G = int_0^r f dr (interior on the left)
            I['r'] += -(r**2 / 2) * dy
            I['ry'] += -(r**2 / 2 * y) * dy
            I['r3'] += -(r**4 / 4) * dy
            I['ry2'] += -(r**2 / 2 * y * y) * dy
    return I

def mass(pts):
    return 2 * math.pi * RHO * integrals(pts)['r']


def disc_ring_radius(d):
    """Outer radius of the discs' solid ring [m] that makes the wheelset Table 1's mass, to 10 um."""
    lo, hi = DISC_BORE_R, 0.320
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if mass(polygon(d, mid)) < TABLE1_MASS else (lo, mid)
    return round(0.5 * (lo + hi), 5)


def wheel_mass(d):
    """One wheel (hub, web, rim, tread) between y = 0.665 m and the rim's field side, r >= 0.0875 m."""
    field, flange = web_faces(d)
    pts = [(0.665, 0.0875), (0.840, 0.0875), (0.840, HUB_R)] + field + [(RIM_OUT, R_RIM)] + tread() + \
          [(RIM_IN, R_RIM)] + flange + [(0.665, HUB_R), (0.665, 0.0875)]
    return mass(pts)


HEADER = """# railvv wheelset: high-speed trailer wheelset, solid axle, {title},
# S1002 treads, three axle-mounted brake discs. Meridian half-section (y along the axle,
# r radial, metres), closed polygon (last row = first row), counter-clockwise, axis part r = 0
# included (first row to second row). Generated by make_trailer_920.py in this folder.
# Total mass with steel 7850 kg/m3: {m:.2f} kg (paper Table 1: 1375 kg, wheelset mass); one wheel
# (hub, web, rim) {mw:.1f} kg, one disc ring {md:.1f} kg.
# Dimensions and sources:
#  - wheel tread diameter 920 mm, R0 = 0.46 m: docs/modelling.md#wheelset-geometry (the paper gives none).
#  - S1002 profile (UIC 510-2 / EN 13715), coefficients from reference-data/s1002_coefficients.md;
#    taping line 70 mm from the flange back; flange height 28 mm; sampled every 5 mm on the tread and
#    2 mm on the flange; field side extended 5 mm beyond S = +60 with the section-A slope.
#  - 1500 mm between rolling circles, 1360 mm back-to-back (flange backs at y = +-0.680 m): the
#    standard-gauge wheelset dimensions (EN 13715 taping line, EN 13260 back-to-back).
#  - rim width 135 mm (EN 13262 / UIC 812-3 standard rim for S1002), radial rim thickness 75 mm
#    under the taping line (new wheel; 920 mm new, 840-860 mm wear limit).
{web_lines}
#  - hub: 290 mm outer diameter, 175 mm long, bore = wheel seat 198 mm.
#  - axle (solid, EN 13103 high-speed trailer proportions): journals 130 mm dia., 190 mm long,
#    centres at +-1.000 m (2000 mm journal spacing, axle-box seats); dust-guard seats 165 mm;
#    wheel seats 198 mm; body 175 mm; total length 2190 mm.
#  - brake discs: three axle-mounted ventilated discs of 640 mm outer diameter (usual for trailers of
#    >= 200 km/h), 110 mm wide, at y = 0 and +-0.360 m, hubs 250 mm dia. x 120 mm. A ventilated
#    disc (two friction plates joined by fins) is far stiffer than a solid plate of its mass, so each
#    disc is modelled as a SOLID ring of the disc's width and mass: outer diameter {d:.1f} mm (not the
#    640 mm envelope), tuned so that the wheelset mass equals the 1375 kg of Table 1. This keeps the
#    discs' mass and inertia without spurious low-frequency plate modes. The discs are part of the
#    solid of revolution (rigidly joined to the axle).
# Exact polygon integrals (steel 7850): mass {m:.3f} kg, I_axle {iyy:.3f} kg m2, I_diam {ixx:.3f} kg m2.
y_m,r_m"""

def write(file, d):
    ring = disc_ring_radius(d)
    pts = polygon(d, ring)
    I = integrals(pts)
    m = 2 * math.pi * RHO * I['r']
    iyy, ixx = 2 * math.pi * RHO * I['r3'], 2 * math.pi * RHO * (I['ry2'] + I['r3'] / 2)
    md = math.pi * RHO * DISC_RING_T * (ring ** 2 - DISC_BORE_R ** 2)
    mw = wheel_mass(d)
    # the centre line's slope dy/dr at mid-height (the cubic's steepest, 1.5 times the cone's)
    slope = 1.5 * (d["y_rim"] - d["y_hub"]) / (R_RIM - HUB_R) if d["web"] != "conical" else \
        (d["y_rim"] - d["y_hub"]) / (R_RIM - HUB_R)
    t_mid = 0.5 * (d["t_hub"] + d["t_rim"]) / math.sqrt(1 + slope ** 2)
    web_lines = d["web_lines"].format(y_hub=d["y_hub"], y_rim=d["y_rim"], off=1000 * abs(d["y_hub"] - d["y_rim"]),
                                      t_hub_mm=1000 * d["t_hub"], t_rim_mm=1000 * d["t_rim"], t_mid_mm=1000 * t_mid,
                                      segments=d["segments"])
    print(f"{file}: mass {m:.3f} kg (wheel {mw:.1f} kg, disc ring {md:.1f} kg, ring diameter {2000 * ring:.2f} mm),"
          f" y_c {I['ry'] / I['r']:.2e} m, I_yy {iyy:.3f} kg m2, I_xx {ixx:.3f} kg m2, {len(pts)} rows")
    with open(file, "w") as f:
        f.write(HEADER.format(title=d["title"], web_lines=web_lines, m=m, mw=mw, md=md, d=ring * 2000, iyy=iyy,
                              ixx=ixx) + "\n")
        for y, r in pts:
            f.write(f"{y:.6f},{r:.6f}\n")


if __name__ == "__main__":
    for file, d in DESIGNS.items():
        write(file, d)
