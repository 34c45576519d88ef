"""The two-layer hydrostatic column of examples/two-layer-fluid: geometry, Tait EOS and the
analytic profile.  One implementation, used by make_data.py (initial particles) and by
analyse.py (the reference the errors are measured against).

Continuum problem: heavy fluid on y in [0, Y_I], light fluid on [Y_I, Y_top], p(Y_top) = 0,
dp/dy = -g rho(p), Tait rho(p) = rho0 (1 + p/B)^(1/gamma), B = rho0 c0^2 / gamma.  With
F(p) = B gamma / (rho0 g (gamma - 1)) (1 + p/B)^((gamma-1)/gamma) the height in a layer is
y(p) = y_ref - (F(p) - F(p_ref)) exactly, and the layer heights follow from the masses per
width: the pressure at a point is p_top + g * (mass per width above it).
"""
import numpy as np

G = 9.81            # m/s^2 (fix gravity in the inputs)
GAMMA = 7.0         # the Tait exponent of potentials/two-layer-fluid.dsph and sph/taitwater
C0 = 31.32          # m/s, c0 = 10 sqrt(g H) (potentials/two-layer-fluid.dsph)
RHO_HEAVY = 1000.0  # kg/m^3 (potentials/two-layer-fluid.dsph, material heavy)
DX = 0.02           # m, lattice spacing
ROWS = 25           # particle rows per fluid layer: H = 2 * ROWS * DX = 1 m before compression
COLUMNS = 12        # periodic in x: width 0.24 m (3 kernel supports)
WALL_ROWS = 6       # fixed rows below (heavy material) and above (light material): the three
                    # rows that reach the fluid (cutoff 4 DX) have a full kernel support
CUTOFF = 4.0 * DX   # kernel support radius, the same for every pair style
LIGHT = {2: "light_half", 10: "light_tenth"}  # density ratio -> material name


class Tait:
    def __init__(self, rho0, c0=C0, gamma=GAMMA):
        self.rho0, self.gamma = rho0, gamma
        self.B = rho0 * c0 * c0 / gamma

    def pressure(self, rho):
        return self.B * ((np.asarray(rho) / self.rho0) ** self.gamma - 1.0)

    def density(self, p):
        return self.rho0 * (1.0 + np.asarray(p) / self.B) ** (1.0 / self.gamma)

    def F(self, p):
        e = (self.gamma - 1.0) / self.gamma
        return self.B / (self.rho0 * G * e) * (1.0 + np.asarray(p) / self.B) ** e

    def p_of_F(self, F):
        e = (self.gamma - 1.0) / self.gamma
        return self.B * ((np.asarray(F) * self.rho0 * G * e / self.B) ** (1.0 / e) - 1.0)


class Column:
    """The analytic two-layer column for one density ratio."""

    def __init__(self, ratio):
        self.ratio = ratio
        self.heavy = Tait(RHO_HEAVY)
        self.light = Tait(RHO_HEAVY / ratio)
        self.M_heavy = ROWS * self.heavy.rho0 * DX  # mass per width of each layer
        self.M_light = ROWS * self.light.rho0 * DX
        self.p_top = 0.0
        self.p_interface = self.p_top + G * self.M_light
        self.p_bottom = self.p_interface + G * self.M_heavy
        self.y_interface = self.heavy.F(self.p_bottom) - self.heavy.F(self.p_interface)
        self.y_top = self.y_interface + self.light.F(self.p_interface) - self.light.F(self.p_top)

    def y_heavy(self, p):
        return self.y_interface - (self.heavy.F(p) - self.heavy.F(self.p_interface))

    def y_light(self, p):
        return self.y_top - (self.light.F(p) - self.light.F(self.p_top))

    def pressure(self, y):
        """Analytic hydrostatic pressure at height y (extended into the walls)."""
        y = np.asarray(y, dtype=float)
        ph = self.heavy.p_of_F(self.heavy.F(self.p_interface) + (self.y_interface - y))
        pl = self.light.p_of_F(self.light.F(self.p_top) + (self.y_top - y))
        return np.where(y < self.y_interface, ph, pl)

    def density(self, y, heavy):
        """Hydrostatic density at height y of the heavy (True) or light (False) fluid."""
        p = self.pressure(y)
        return np.where(heavy, self.heavy.density(p), self.light.density(p))

    def rows(self):
        """(type, y, rho) of every particle row, bottom wall to lid.  Types: 1 heavy,
        2 light, 3 bottom wall (heavy material), 4 lid (light material).  Each row sits at
        its hydrostatic mass coordinate, so its spacing matches its density."""
        out = []
        for k in reversed(range(WALL_ROWS)):
            p = self.p_bottom + G * (k + 0.5) * self.heavy.rho0 * DX
            out.append((3, -(self.heavy.F(p) - self.heavy.F(self.p_bottom)), self.heavy.density(p)))
        for k in range(ROWS):
            p = self.p_interface + G * (ROWS - k - 0.5) * self.heavy.rho0 * DX
            out.append((1, self.y_heavy(p), self.heavy.density(p)))
        for k in range(ROWS):
            p = self.p_top + G * (ROWS - k - 0.5) * self.light.rho0 * DX
            out.append((2, self.y_light(p), self.light.density(p)))
        for k in range(WALL_ROWS):
            p = self.p_top - G * (k + 0.5) * self.light.rho0 * DX
            out.append((4, self.y_light(p), self.light.density(p)))
        return out
