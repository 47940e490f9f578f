"""The moduli a mechanical test measures on the mean-field cell: stress-response moduli of
the pre-stressed state.

Definitions (nothing else assumed):

* the state: the cell of ground-state size ell under the isotropic pre-strain 1 + eps, at
  the tilt theta* that minimises its energy (theta* = 0 for eps >= eps*, the rigid branch;
  p(eps, theta*) = s0 below, the floppy branch): F0 = (1 + eps) F_theta*, area a = ell^2
  (1 + eps)^2 (the shear keeps the area). Its Cauchy stress sigma = (1/A) dE/dF F^T is
  hydrostatic on both branches, sigma = (a - 1) + r D dP1_xx (D the perimeter tension per
  size, zero on the floppy branch; dP1_xx = s0*/2): positive under tension;
* an incremental deformation F = (I + H) F0 of that state; the moduli are the response of
  the Cauchy stress to it, B_ab = d sigma_a/d e_b at H = 0 (e = (e_xx, e_yy, g_xy) the
  symmetric part of H, Voigt order for sigma too): the stress-strain coefficients of a
  pre-stressed solid (Wallace's, Birch's). They are the energy Hessian in the linear strain,
  C^H_ab = d^2 W/de_a de_b of W = E/a per current area, plus T(sigma), derived once for any
  pre-stress (stress_response_correction): for sigma I, B12 = C^H12 - sigma and B33 = C^H33
  + sigma/2. C^H alone is no modulus: the linear pure shear H = g diag(1, -1) changes the
  area by -g^2, and C^H counts the pre-stress times that change as stiffness;
* with a hydrostatic pre-stress B is symmetric, its positive-definiteness is the state's
  stability, and for a six-fold (or five-fold) state it is isotropic: one bulk modulus K =
  (B11 + B22 + 2 B12)/4 = A d^2E/dA^2 and one shear modulus mu = (B11 + B22 - 2 B12)/4 = B33,
  which equals the simple-shear modulus d^2E/dgamma^2 /A of F = [[1, gamma], [0, 1]] (exact,
  area-preserving; what a rheometer or a Lees-Edwards simulation measures) and d^2E/dg^2
  /(4A) of F = diag(e^g, e^-g) along any axis. For the tilted, anisotropic state: the pure
  shear along the axes, along the diagonals (B33), the principal pair over the axis, and
  Young's modulus and Poisson's ratio of uniaxial stress along x (1/S11 and -S12/S11, S =
  B^-1);
* which internal variables relax: the affine moduli hold the tilt at theta* (the cell
  follows the tissue); the tilt-relaxed bulk modulus minimises over the tilt as the paper's
  K does (with the tilt relaxed, simple shear along the shear axis is absorbed exactly,
  (I + g e_x e_y^T) F_theta = F_theta' with tan theta' = tan theta + g: that shear costs
  nothing on either branch); the non-affine moduli (the honeycomb, n = 6) relax the
  sublattice shift at fixed tilt.

Non-affine (the honeycomb, n = 6): the tiling of the mean-field hexagon has two vertices per
primitive cell, and its one internal mode is the shift u of one sublattice against the other
(every other vertex of each hexagon moves by u). The shift keeps every cell's area exactly
(the shoelace sum is linear in u and its terms cancel in pairs) and, at the regular state,
the perimeter's first derivative (the edges' unit vectors cancel in alternating sums): the
regular honeycomb is an equilibrium for every u-direction, and the non-affine Hessian is the
Schur complement C^H - E_eu E_uu^-1 E_ue / a. With E_uu = r (p - s0) K and E_eu = r (p - s0) G
(K, G the perimeter's second derivatives in u and in (e, u), of unit size), it is
C^H - r D M with M = G K^-1 G^T and D = (p - s0)/(ell lambda); M = m0 [[1, -1, 0], [-1, 1, 0],
[0, 0, 1]] has no isotropic part (the bulk modulus does not change) and is independent of the
orientation. More: d^2P1 = M exactly (derived: relaxed_perimeter_hessian), so with the shift
relaxed the tension stiffens nothing to second order: the Hessian is a dA dA + (a - 1) d^2A +
r dP dP, and with the stress response the shear modulus is r D s0*/4, the tension's alone
(the area terms cancel), positive wherever the tissue is under tension. Below eps* the
mean-field state is the tilted cell, with p = s0: no tension, the perimeter's Hessian r dP
dP^T (strain and shift together), and the shift, which changes P to first order once the cell
is tilted, relaxes that term away entirely: the bulk modulus is a and the shear modulus 0
(_nonaffine). reference/tiling.py relaxes every vertex of a periodic supercell, about the
regular and about the tilted state, and checks both.

Conversions. The paper's K = (1/2 ell^2) d^2 E/d eps^2 (tilt minimised first) is 2 K + sigma
with K the tilt-relaxed bulk modulus here (d/d(delta) = (1 + eps) d/d eps under H = delta I
gives the Hessian's isotropic stiffness K^H = K_paper/2, and K = K^H - sigma/2); at rest
(eps = 0: sigma = 0 at the ground state) K_paper = 2 K. The thermodynamic A d^2E/dA^2 at
fixed tilt is the bulk modulus of B itself. For an isotropic tensor E = 4 K mu/(K + mu) and
nu = (K - mu)/(K + mu).
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from ..core.ir import Requires, argument
from ..core.registry import Form, Orientation, Sides, quantity
from ..core.symbols import STRETCH, ell, eps, phi, r, s0
from . import geometry
from .transition import EPS_STAR, on_rigid_branch, sstar

_T = sp.Symbol("t", real=True)  # tan(theta) of the state
_D = sp.Symbol("Dp", real=True)  # (p - s0)/(ell lambda) of the state (tension per size)
_P = sp.Symbol("Pt", real=True)  # p - s0 of the state (the perimeter tension)
_E = sp.symbols("e_xx e_yy g_xy", real=True)
_G = sp.Symbol("g", real=True)
_DEFICIT = sp.Symbol("delta_ell", real=True)  # 1 - ell of the ground state
#: a - 1 = (ell lambda - 1)(ell lambda + 1) with ell lambda - 1 = eps - lambda (1 - ell): from
#: the ground state's deficit, exact where the current size is near 1 (formed from ell it
#: cancelled: 444 double-epsilons at r = 34, condition number 6)
_AREA_DEFICIT = (eps - STRETCH * _DEFICIT) * (2 + eps - STRETCH * _DEFICIT)

#: moduli are derived for these polygons (more n: add them here; each costs ~1 s of emission)
MODULI_SIDES = (4, 5, 6)  # the square (anisotropic), the pentagon and the hexagon
MODULI_VARIANTS = (Sides(MODULI_SIDES), Orientation())


_W = sp.symbols("w1 w2", real=True)  # a generic edge vector of the state
_LEN = sp.Symbol("L", positive=True)  # its length


@cache
def edge_length_derivatives() -> dict[str, object]:
    """First and second derivatives of |(I + H) w| at H = 0 for a generic edge w, in w and
    L = |w|: along the symmetric strain e = (e_xx, e_yy, g_xy) and along the simple shears
    H = g e_x e_y^T and g e_y e_x^T; and the mixed ones of |(I + H)(I + g e_x e_y^T) w| in e
    and g ("tilt"): a change of the tilt by g is the simple shear (I + g e_x e_y^T) applied
    before the increment, F_(t + g) = (I + g e_x e_y^T) F_t exactly."""
    w = sp.Matrix(_W)
    exx, eyy, gxy = _E
    h = sp.Matrix([[exx, gxy / 2], [gxy / 2, eyy]])
    moved = (sp.eye(2) + h) * w
    length = sp.sqrt(moved.dot(moved))
    zero = dict.fromkeys(_E, 0)

    def at_rest(expr):
        return sp.factor(expr.subs(zero).subs(sp.sqrt(_W[0] ** 2 + _W[1] ** 2), _LEN))

    grad = [at_rest(sp.diff(length, v)) for v in _E]
    hess = sp.Matrix(3, 3, lambda i, j: at_rest(sp.diff(length, _E[i], _E[j])))
    simple = []
    for hg in (sp.Matrix([[0, _G], [0, 0]]), sp.Matrix([[0, 0], [_G, 0]])):
        moved_g = (sp.eye(2) + hg) * w
        len_g = sp.sqrt(moved_g.dot(moved_g))
        simple.append(tuple(sp.factor(sp.diff(len_g, _G, k).subs(_G, 0).subs(
            sp.sqrt(_W[0] ** 2 + _W[1] ** 2), _LEN)) for k in (1, 2)))
    tilted = (sp.eye(2) + h) * sp.Matrix([[1, _G], [0, 1]]) * w
    len_t = sp.sqrt(tilted.dot(tilted))
    tilt = [at_rest(sp.diff(len_t, v, _G).subs(_G, 0)) for v in _E]
    # the area: det(I + H) along the same directions (the simple shears keep it)
    det = (sp.eye(2) + h).det()
    area_grad = [sp.diff(det, v).subs(zero) for v in _E]
    area_hess = sp.Matrix(3, 3, lambda i, j: sp.diff(det, _E[i], _E[j]).subs(zero))
    return {"grad": grad, "hess": hess, "simple": simple, "area_grad": area_grad,
            "area_hess": area_hess, "tilt": tilt}


def _edges(sides: int, orientation: sp.Expr, tilted: bool
           ) -> list[tuple[sp.Expr, sp.Expr, sp.Expr]]:
    """(w1, w2, |w|) of each edge of the state divided by its size ell lambda: F0 = lambda
    F_t on the regular polygon of area ell^2 (t = 0 unless ``tilted``); |w| in the
    cancellation-free form of geometry.sheared_edge_length. The derivatives of an edge's
    length are of degree one in w, so the state's are ell lambda times these."""
    scale = geometry._edge_scale(sp.Integer(sides))
    t = _T if tilted else sp.Integer(0)
    out = []
    for alpha in range(sides):
        psi = geometry.edge_angle(alpha, sides, orientation)
        w = scale * geometry.shear(t) * geometry.edge_direction(psi)
        out.append((w[0], w[1], scale * geometry.sheared_edge_length(psi, t)
                    if tilted else scale))
    return out


def _edge_sum(expr: sp.Expr, edges: list) -> sp.Expr:
    """An edge's derivative (in _W, _LEN) summed over the state's edges."""
    return sp.Add(*[expr.subs({_W[0]: w1, _W[1]: w2, _LEN: length})
                    for w1, w2, length in edges])


@cache
def perimeter_hessian(sides: int, orientation: sp.Expr, tilted: bool) -> sp.Matrix:
    """d^2P1: the perimeter's second derivatives in the strain, unit size."""
    hess = edge_length_derivatives()["hess"]
    edges = _edges(sides, orientation, tilted)
    return sp.Matrix(3, 3, lambda i, j: _edge_sum(hess[i, j], edges))


@cache
def stress_response_correction() -> sp.Matrix:
    """T(sigma): the stress-response (Birch) coefficients of a pre-stressed state less the
    energy Hessian in the linear strain, B = C^H + T, derived for a generic state: an energy
    per current area W(eta) = sigma:eta + eta:C:eta/2 of the Green strain eta = (F^T F - I)/2
    of the increment F = I + H (H symmetric, Voigt e = (e_xx, e_yy, g_xy)). C^H = d^2
    W(eta(H))/de de; B = d sigma'/de with sigma' = F S F^T/det F the Cauchy stress after the
    increment, S = dW/deta. T depends on the stress alone (checked), linearly, in the
    symbols of STRESS; for a hydrostatic stress sigma I it is sigma [[0, -1, 0], [-1, 0, 0],
    [0, 0, 1/2]]: the linear pure shear H = g diag(1, -1) changes the area by -g^2, and the
    pre-stress times that change is in C^H but is no stiffness."""
    cs = sp.symbols("c0:6", real=True)
    c = sp.Matrix([[cs[0], cs[1], cs[2]], [cs[1], cs[3], cs[4]], [cs[2], cs[4], cs[5]]])
    exx, eyy, gxy = _E
    f = sp.eye(2) + sp.Matrix([[exx, gxy / 2], [gxy / 2, eyy]])
    green = (f.T * f - sp.eye(2)) / 2
    eta = sp.Matrix([green[0, 0], green[1, 1], 2 * green[0, 1]])
    stress = sp.Matrix(STRESS)
    w = (stress.T * eta)[0] + (eta.T * c * eta)[0] / 2
    second = stress + c * eta  # S in Voigt order (xx, yy, xy)
    cauchy = f * sp.Matrix([[second[0], second[2]], [second[2], second[1]]]) * f.T / f.det()
    zero = dict.fromkeys(_E, 0)
    hessian = sp.Matrix(3, 3, lambda i, j: sp.diff(w, _E[i], _E[j]).subs(zero))
    response = sp.Matrix(3, 3, lambda i, j: sp.diff(
        (cauchy[0, 0], cauchy[1, 1], cauchy[0, 1])[i], _E[j]).subs(zero))
    out = (response - hessian).applyfunc(sp.expand)
    if out.free_symbols - set(STRESS):
        raise ArithmeticError("the stress-response correction depends on the tensor")
    return out


#: the Cauchy stress of the state in Voigt order, as the symbols stress_response_correction
#: is written in
STRESS = sp.symbols("sigma_xx sigma_yy sigma_xy", real=True)


def stress_correction(stress: sp.Matrix) -> sp.Matrix:
    """T(sigma) for the state's Cauchy stress (Voigt): what turns an energy Hessian in the
    linear strain (per current area) into the stress-response tensor, B = C^H + T(sigma)."""
    return stress_response_correction().xreplace(dict(zip(STRESS, stress, strict=True)))


def _hydrostatic_correction(sigma: sp.Expr) -> sp.Matrix:
    """T(sigma I)."""
    return stress_correction(sp.Matrix([sigma, sigma, 0]))


def hydrostatic(stress: sp.Matrix) -> sp.Expr:
    """sigma of a stress sigma I (Voigt); refused for any other (every state of the mean-field
    cell is hydrostatic: the regular polygon's edges have an isotropic second moment for n >=
    3, and the tilted cell has no perimeter tension)."""
    sxx, syy, sxy = (_canonical_trig(sp.expand(x)) for x in stress)
    if sp.simplify(sxx - syy) != 0 or sp.simplify(sxy) != 0:
        raise ArithmeticError("the state's stress is not hydrostatic")
    return (stress[0] + stress[1]) / 2


@cache
def voigt_tensor(sides: int, orientation: sp.Expr, tilted: bool = True,
                 relaxed: bool = False) -> tuple:
    """(B, simple-shear x, simple-shear y, B - r v v^T, v, sigma) per unit current area: B the
    stress-response tensor of the state (measured moduli), v = dP1 the perimeter's gradient
    (the two for the uniaxial moduli: see _uniaxial) and sigma the state's Cauchy stress
    (Voigt); in t = tan(theta*), the tension per unit size _D = (p - s0)/(ell lambda), lambda
    and ell (symbols).

    The energy Hessian in the linear strain first: d^2 E = dA dA + (A - 1) d^2A + r dP dP + r
    (P - s0) d^2P, with dA, d^2A of det(I + H) times the area a = ell^2 lambda^2 and dP, d^2P
    the sums of the edges' derivatives (edge_length_derivatives), ell lambda times those of
    the unit-size edges. Divided by a term by term, so that no entry divides by the size
    (which underflows for a vanishing cell: s0 = 1e-323 gives ell = 5e-324 and a = 0):
    C^H = a dA1 dA1 + (a - 1) d^2A1 + r dP1 dP1 + r _D d^2P1 (1: per unit area and size). The
    stress is the first derivative, sigma = (a - 1) dA1 + r _D dP1, and B = C^H + T(sigma)
    (stress_response_correction). The simple-shear moduli d^2 W/dg^2 of H = g e_x e_y^T and
    g e_y e_x^T are exact simple shears (det = 1): the measured ones as they are."""
    parts = edge_length_derivatives()
    edges = _edges(sides, orientation, tilted)

    def total(expr):
        return _edge_sum(expr, edges)

    area = ell**2 * STRETCH**2
    dp = [total(g) for g in parts["grad"]]
    # the honeycomb's sublattice shift relaxed: r D (d^2P1 - M), exactly 0
    d2p = (relaxed_perimeter_hessian(orientation) if relaxed
           else perimeter_hessian(sides, orientation, tilted))
    da = parts["area_grad"]
    # a - 1 as (ell lambda - 1)(ell lambda + 1): a product, which SymPy does not distribute a
    # number over, so that a sum r D + (1 - a)/2 keeps its parts (as -a/2 + 1/2 + r D it lost
    # r D = 3e-30 at a = 1 and gave 0/0 for Young's modulus at r = 1e-30)
    deficit = (ell * STRETCH - 1) * (ell * STRETCH + 1)
    if relaxed:
        deficit = _AREA_DEFICIT
    # untilted, the gradient is (s0*/2, s0*/2, 0) at every orientation: brought to those
    # constants, so that r dP dP has no shear part to cancel (in a free phi its trigonometric
    # sums left r (dP_x - dP_y)^2/4, rounding of order r, beside a shear modulus of order r D)
    dp = sp.Matrix(dp).applyfunc(_constant if not tilted else (lambda x: x))
    stress = sp.Matrix([deficit * da[i] + r * _D * dp[i] for i in range(3)])
    correction = stress_correction(stress)
    rest = sp.Matrix(3, 3, lambda i, j: area * da[i] * da[j] + deficit
                     * parts["area_hess"][i, j] + r * _D * d2p[i, j] + correction[i, j])
    c = rest + r * dp * dp.T
    simple = []
    for first, second in parts["simple"]:
        simple.append(r * total(first) ** 2 + r * _D * total(second))
    return c, simple[0], simple[1], rest, dp, stress


@cache
def relaxed_isotropic_stiffness(sides: int, orientation: sp.Expr) -> tuple[sp.Expr, ...]:
    """(E_dd, E_dt, E_tt, a, E_d) for H = delta I with the tilt's tangent t2 as a second
    variable, at delta = 0, t2 = t: the perimeter of the dilated, re-tilted cell is (1 +
    delta) p(t2), written as (1 + delta)(p(t2) - p(t)) + delta p(t) + (p(t) - s0), the last
    the symbol _P."""
    delta, t2 = sp.symbols("delta t2", real=True)
    scale = geometry._edge_scale(sp.Integer(sides)) * ell

    def p_of(tt):
        return sp.Add(*[scale * STRETCH * geometry.sheared_edge_length(
            geometry.edge_angle(a, sides, orientation), tt) for a in range(sides)])

    tension = (1 + delta) * (p_of(t2) - p_of(_T)) + delta * p_of(_T) + _P
    area = (1 + delta) ** 2 * ell**2 * STRETCH**2
    energy = sp.Rational(1, 2) * (area - 1) ** 2 + r / 2 * tension**2
    at = {delta: 0, t2: _T}
    e_dd = sp.diff(energy, delta, 2).subs(at)
    e_dt = sp.diff(energy, delta, t2).subs(at)
    e_tt = sp.diff(energy, t2, 2).subs(at)
    return e_dd, e_dt, e_tt, ell**2 * STRETCH**2, sp.diff(energy, delta).subs(at)


@cache
def tilt_coupling(sides: int, orientation: sp.Expr, tilted: bool) -> tuple:
    """(c_e, c_tt, dP_t, d^2P_et, d^2P_tt): the energy Hessian's coupling of the strain e to
    a change g of the tilt, per current area and unit size, c_e = r dP1_e dP_t + r _D
    d^2P_et and c_tt = r dP_t^2 + r _D d^2P_tt (the area does not depend on the tilt:
    det F_t = 1), with the perimeter's parts beside them."""
    parts = edge_length_derivatives()
    edges = _edges(sides, orientation, tilted)
    first, second = (_edge_sum(x, edges) for x in parts["simple"][0])
    mixed = sp.Matrix([_edge_sum(x, edges) for x in parts["tilt"]])
    dp = sp.Matrix([_edge_sum(g, edges) for g in parts["grad"]])
    return (r * dp * first + r * _D * mixed, r * first**2 + r * _D * second, first, mixed,
            second)


@cache
def rigid_tensor(sides: int, orientation: sp.Expr, relaxed: bool = False) -> tuple:
    """The tensor on the rigid branch (t = 0), p - s0 = s0* ell (eps - eps*) (the tension
    form), so _D = s0* (eps - eps*)/lambda. The sums over the edges stay sums (of numbers, or
    of trigonometric terms in a free phi): the printer folds the numbers, and simplifying
    them costs more than it saves."""
    tension = {_D: sstar(sides) * (eps - EPS_STAR) / STRETCH}
    return tuple(part.xreplace(tension) for part in voigt_tensor(sides, orientation,
                                                                 tilted=False, relaxed=relaxed))


class State:
    """The state the moduli are taken at, as the values of other quantities, each read
    through the builder's ``need`` when a form first asks for it (a builder reads what its
    form contains): eps*, the ground-state size and its deficit, and the minimising tilt."""

    def __init__(self, need, n: int, phi_):
        self.need, self.n, self.phi = need, n, phi_

    def critical_strain(self) -> sp.Expr:
        return self.need("critical_strain", n=self.n).expr

    def size(self) -> sp.Expr:
        return self.need("ground_state_size", n=self.n).expr

    def deficit(self) -> sp.Expr:
        return self.need("ground_state_deficit", n=self.n).expr

    def tilt(self) -> sp.Expr:
        """tan theta* (the value of minimising_tilt)."""
        return sp.tan(self.need("minimising_tilt", n=self.n, phi=self.phi).expr)


def _ground(pre: sp.Expr, state: State) -> sp.Expr:
    """at_ground_state by xreplace (the same substitutions; subs is slow on large trees)."""
    out = pre.xreplace({EPS_STAR: state.critical_strain()}) if pre.has(EPS_STAR) else pre
    out = out.xreplace({STRETCH: 1 + eps})
    return _at_size(out, state.size() if out.has(ell) else None)


def _at_size(out: sp.Expr, size: sp.Expr | None) -> sp.Expr:
    return out if size is None else out.xreplace({ell: size})


def _at_tilt(out: sp.Expr, state: State) -> sp.Expr:
    return out.xreplace({_T: state.tilt()}) if out.has(_T) else out


def _branches(make, sides: int, phi_, need) -> sp.Expr:
    """``make(tensor)`` on the rigid branch (t = 0, p - s0 = s0* ell (eps - eps*)) for
    eps >= eps*, and on the floppy one (t = tan theta*, p - s0 = 0) below, at the ground
    state."""
    orientation, state = _orientation(sides, phi_), State(need, sides, phi_)
    rigid = make(rigid_tensor(sides, orientation))
    floppy = make(voigt_tensor(sides, orientation)).xreplace({_D: 0})
    pre = sp.Piecewise((rigid, on_rigid_branch()), (floppy, True))
    return _at_tilt(_ground(pre, state), state)


_SHOWN_SIGMA = sp.Symbol(r"\sigma", real=True)
_SHOWN_REL = sp.Matrix(3, 3, lambda i, j: sp.Symbol(
    rf"C^{{\mathrm{{rel}}}}_{{{min(i, j) + 1}{max(i, j) + 1}}}", real=True))
_SHOWN_A = sp.Symbol("a", positive=True)
_SHOWN_P = sp.Symbol("p", positive=True)

def _tilt_relaxed(make, sides: int, phi_, need) -> sp.Expr:
    """``make(tensor)`` with the tilt relaxed at each increment (the Schur complement of the
    tilt in the energy Hessian, B - c_e c_e^T/c_tt; the stress is unchanged, the state being
    stationary in the tilt), on both branches at the ground state. Rigid: the regular
    polygon is stationary in the tilt (dP_t = 0, checked), so c_e c_e^T/c_tt = r D d^2P_et
    d^2P_et^T/d^2P_tt. Floppy (D = 0): c_e c_e^T/c_tt = r dP1 dP1^T exactly, the perimeter's
    whole term: the tilt keeps p = s0 under every increment."""
    orientation, state = _orientation(sides, phi_), State(need, sides, phi_)
    rigid = rigid_tensor(sides, orientation)
    # numbers (trigonometric sums in a free orientation): brought to their constants, so that
    # the shear they do not couple to gets exactly nothing from them
    first, mixed, second = tilt_coupling(sides, orientation, False)[2:]
    first, mixed, second = _constant(first), mixed.applyfunc(_constant), _constant(second)
    if first != 0:
        raise ArithmeticError("the regular polygon is not stationary in the tilt")
    tension = r * sstar(sides) * (eps - EPS_STAR) / STRETCH
    rigid_b = rigid[0] - tension * mixed * mixed.T / second
    floppy = tuple(x.xreplace({_D: 0}) for x in voigt_tensor(sides, orientation))
    c_e, c_tt = (x.xreplace({_D: 0}) for x in tilt_coupling(sides, orientation, True)[:2])
    floppy_b = floppy[0] - c_e * c_e.T / c_tt
    pre = sp.Piecewise((make((rigid_b,)), on_rigid_branch()), (make((floppy_b,)), True))
    return _at_tilt(_ground(pre, state), state)


#: the tensor's entries as they are shown (the closed forms are long: sums over the edges
#: at the state's tilt and size); displays state each modulus in terms of them
_SHOWN_C = sp.Matrix(3, 3, lambda i, j: sp.Symbol(f"C_{{{min(i, j) + 1}{max(i, j) + 1}}}",
                                                  real=True))
_SHOWN_SIMPLE = (sp.Symbol(r"\partial_{\gamma}^{2} W_{xy}", real=True),
                 sp.Symbol(r"\partial_{\gamma}^{2} W_{yx}", real=True))


# how each modulus is formed from (C, simple-shear x, simple-shear y)


def _isotropic(t):
    return (t[0][0, 0] + t[0][1, 1] + 2 * t[0][0, 1]) / 4


def _pure_shear(t):
    return (t[0][0, 0] + t[0][1, 1] - 2 * t[0][0, 1]) / 4


def _diagonal_shear(t):
    return t[0][2, 2]


def _simple_x(t):
    return t[1]


def _simple_y(t):
    return t[2]


def _young(t):
    return _uniaxial(t[3], t[4])[0] if len(t) > 3 else _uniaxial_shown(t[0])[0]


def _poisson(t):
    return _uniaxial(t[3], t[4])[1] if len(t) > 3 else _uniaxial_shown(t[0])[1]


def _stress(t):
    return (t[5][0] + t[5][1]) / 2


def _shown(make) -> sp.Expr:
    return make((_SHOWN_C, *_SHOWN_SIMPLE))


def _orientation(n, phi_):
    return phi if phi_ is None else phi_


def moduli_args() -> tuple:
    return (argument("eps"), argument("s0"), argument("r"), argument("n", 6),
            argument("phi", geometry.MAIN_TEXT_PHI, "main-text orientation"))


#: what every affine modulus of the mean-field cell declares alike (its dependencies are
#: the state's values its form contains: eps* always, the size and the tilt where they stay)
AFFINE = {"topic": "moduli", "args": moduli_args(), "variants": MODULI_VARIANTS}
_EVERY = ("minimising_tilt", "ground_state_size", "critical_strain")
_UNTILTED = ("ground_state_size", "critical_strain")  # the tilt cancels from the form
_SIZE_FREE = ("minimising_tilt", "critical_strain")  # the size cancels from the form

#: the principal shear moduli also read the ground state's deficit
PRINCIPAL = {**AFFINE, "depends": (*_EVERY, "ground_state_deficit")}

NOTES = ("A stress-response modulus (the Cauchy stress's response to an incremental strain of "
         "the pre-stressed state, as a mechanical test measures it), per unit current area. "
         "The cell follows the tissue (affine: the tilt stays at the state's theta*); the "
         "state is the ground-state cell under the isotropic pre-strain at its minimising "
         "tilt. See derive/physics/moduli.py for the definitions.")


@quantity("isotropic_stress", notation=(r"\sigma", "vmstress"),
          **AFFINE, depends=_UNTILTED,
          description="Cauchy stress of the state, hydrostatic", units="stress",
          defined_as="sigma = (a - 1) + r D s0*/2 on the rigid branch, a - 1 below eps* "
                     "(positive: tension; the 2D pressure is -sigma)",
          paper_ref="section III (perimeter tension r (p - s0))",
          notes="sigma = (1/A) dE/dF F^T of the state, per unit current area: the first "
          "derivative of the energy in the strain. The pre-stress the measured moduli "
          "differ from the energy Hessian by.")
def isotropic_stress(n, phi, need):
    _check_hydrostatic(n, _orientation(n, phi))
    return Form(_branches(_stress, n, phi, need),
                _SHOWN_A - 1 + r * (_SHOWN_P - s0) * _SHOWN_P / (2 * _SHOWN_A))


@quantity("tensor_bulk_modulus", notation=("B", "vmtensorbulk"),
          **AFFINE, depends=_EVERY,
          description="Bulk modulus with the tilt held", units="stress",
          defined_as="K = (C11 + C22 + 2 C12)/4 of the stress-response tensor (= A d^2E/dA^2 at"
                     " fixed tilt)",
          paper_ref="abstract, section III (finite elasticity); the paper's K is 2 K + "
          "sigma of the tilt-relaxed K",
          notes=NOTES + " With the tilt held, it differs from the tilt-relaxed bulk modulus "
          "on the floppy branch (there the tilt follows the strain); see "
          "relaxed_bulk_modulus.")
def tensor_bulk_modulus(n, phi, need):
    return Form(_branches(_isotropic, n, phi, need), _shown(_isotropic))


@quantity("relaxed_bulk_modulus", notation=(r"B_{\mathrm{rel}}", "vmrelaxedbulk"),
          **AFFINE, depends=_UNTILTED,
          description="Bulk modulus with the tilt relaxed", units="stress",
          defined_as="(E_dd - E_dt^2/E_tt)/(4 a) - sigma/2: the stress response to dilation as "
                     "the tilt follows it",
          paper_ref="eq. (7) (the paper's K = 2 K + sigma; at rest K_paper = 2 K)",
          notes="The Schur complement of the tilt in the energy Hessian, then the stress "
          "response: on the rigid branch the tilt does not couple to dilation (the affine "
          "bulk modulus); on the floppy branch only the area term is left, K = a. "
          "tests/physics/test_moduli.py checks 2 K + sigma = bulk_modulus on both branches.")
def relaxed_bulk_modulus(n, phi, need):
    e_dd, e_dt, e_tt, area, e_d = relaxed_isotropic_stiffness(n, _orientation(n, phi))
    rigid_state = {_T: 0, _P: sstar(n) * ell * (eps - EPS_STAR)}
    # the Hessian's isotropic stiffness, then the stress response: + iso T(sigma), sigma =
    # E_d/(2 a) the state's isotropic stress (W = E/a, dW/d delta = tr sigma)
    rigid = sp.simplify(e_dd.subs(rigid_state) / (4 * area)
                         + _isotropic_correction(e_d.subs(rigid_state) / (2 * area)))
    # the floppy branch: p = s0, where E_dt^2/E_tt = r p^2 exactly (E_dt = r p p', E_tt =
    # r p'^2): only the area term is left
    floppy = (e_dd - e_dt**2 / e_tt).xreplace({_P: 0})
    floppy = sp.simplify(sp.cancel(floppy.xreplace({sp.Symbol("p_t"): 0})) / (4 * area)
                         + _isotropic_correction(e_d.xreplace({_P: 0}) / (2 * area)))
    pre = sp.Piecewise((rigid, on_rigid_branch()), (floppy, True))
    e_dd, e_dt, e_tt = (sp.Symbol(rf"E_{{{k}}}", real=True)
                        for k in (r"\delta\delta", r"\delta\theta", r"\theta\theta"))
    shown = ((e_dd - e_dt**2 / e_tt) / (4 * sp.Symbol("a", positive=True))
             + _isotropic_correction(_SHOWN_SIGMA))
    state = State(need, n, phi)
    return Form(_at_tilt(_ground(pre, state), state), shown)


def _isotropic_correction(sigma: sp.Expr) -> sp.Expr:
    """The isotropic part of T(sigma I): what the stress response adds to the Hessian's
    isotropic stiffness (-sigma/2)."""
    return _isotropic((_hydrostatic_correction(sigma),))


@quantity("shear_modulus", notation=(r"\mu", "vmshear"),
          **AFFINE, depends=_SIZE_FREE,
          description="Pure-shear modulus along the axes, tilt held", units="stress",
          defined_as="(C11 + C22 - 2 C12)/4 of the stress-response tensor (= d^2E/dg^2/(4A) of "
                     "F = diag(e^g, e^-g))",
          paper_ref="abstract (shear modulus under finite strain)", notes=NOTES)
def shear_modulus(n, phi, need):
    return Form(_branches(_pure_shear, n, phi, need), _shown(_pure_shear))


@quantity("relaxed_shear_modulus", notation=(r"\mu_{\mathrm{rel}}", "vmrelaxedshear"),
          **AFFINE, depends=("critical_strain",),
          description="Tilt-relaxed pure-shear modulus along the axes", units="stress",
          defined_as="(C11 + C22 - 2 C12)/4 of the stress-response tensor with the tilt's Schur"
                     " complement taken",
          paper_ref="abstract (shear modulus under finite strain)",
          notes="The tilt re-minimises at each increment, as it does in the paper's bulk "
          "modulus. Below eps* it keeps p = s0 under every increment and no shear costs "
          "anything (0); above, it couples only to the shear along its own axis, so the pure "
          "shear along the axes keeps its affine modulus for n != 4. The shear along the "
          "tilt's axis (the diagonal pure shear, and the simple shear, which is a change of "
          "the tilt itself) relaxes to 0 on both branches.")
def relaxed_shear_modulus(n, phi, need):
    return Form(_tilt_relaxed(_pure_shear, n, phi, need),
                _pure_shear((_SHOWN_REL, None, None)))


@quantity("diagonal_shear_modulus", notation=(r"\mu_{\mathrm{d}}", "vmdiagonalshear"),
          **AFFINE, depends=_SIZE_FREE,
          description="Pure-shear modulus along the diagonals", units="stress",
          defined_as="C33 of the stress-response tensor (d sigma_xy/d g_xy)",
          paper_ref="abstract (shear modulus under finite strain)",
          notes=NOTES + " Equal to shear_modulus where the tensor is isotropic (n != 4 on the "
          "rigid branch); the square's two shear moduli differ.")
def diagonal_shear_modulus(n, phi, need):
    return Form(_branches(_diagonal_shear, n, phi, need), _shown(_diagonal_shear))


@quantity("simple_shear_modulus", notation=(r"\mu_{xy}", "vmsimpleshear"),
          **AFFINE, depends=_SIZE_FREE,
          description="Simple-shear modulus along the shear axis x", units="stress",
          defined_as="d^2 W/dg^2 for H = g e_x e_y^T (displacement along the shear axis x)",
          paper_ref="abstract (shear modulus under finite strain)",
          notes=NOTES + " An exact simple shear (area-preserving): d^2E/dgamma^2/A = d "
          "sigma_xy/d gamma. It is the diagonal pure shear plus a rotation, which costs "
          "nothing under the state's hydrostatic stress: equal to diagonal_shear_modulus.")
def simple_shear_modulus(n, phi, need):
    return Form(_branches(_simple_x, n, phi, need), _shown(_simple_x))


@quantity("transverse_simple_shear_modulus", notation=(r"\mu_{yx}", "vmtransverseshear"),
          **AFFINE, depends=_SIZE_FREE,
          description="Simple-shear modulus across the shear axis", units="stress",
          defined_as="d^2 W/dg^2 for H = g e_y e_x^T (displacement along y, across the shear "
                     "axis)",
          paper_ref="abstract (shear modulus under finite strain)", notes=NOTES)
def transverse_simple_shear_modulus(n, phi, need):
    return Form(_branches(_simple_y, n, phi, need), _shown(_simple_y))


def _uniaxial_shown(c: sp.Matrix) -> tuple[sp.Expr, sp.Expr]:
    """Young's modulus 1/S11 = det C/M and Poisson's ratio -S12/S11 = X/M of uniaxial stress
    along x (S = C^-1), M = C22 C33 - C23^2 and X = C12 C33 - C13 C23: the displayed form."""
    minor = c[1, 1] * c[2, 2] - c[1, 2] ** 2
    cross = c[0, 1] * c[2, 2] - c[0, 2] * c[1, 2]
    # det C by its first row (no symbolic elimination: the entries are large)
    det = c[0, 0] * minor - c[0, 1] * cross + c[0, 2] * (c[0, 1] * c[1, 2] - c[1, 1] * c[0, 2])
    return det / minor, cross / minor


#: strain in the (dilation, pure shear, diagonal shear) basis: e = P w, w = (u, v, g), e_xx = u
#: + v, e_yy = u - v
_ROTATE = sp.Matrix([[1, 1, 0], [1, -1, 0], [0, 0, 1]])


def _adjugate_rank_one(a: sp.Matrix, v: sp.Matrix) -> tuple[sp.Matrix, sp.Expr]:
    """(adj(C), det C) of C = A + r v v^T (A symmetric 3 x 3) as polynomials in r whose r^2 and
    r^3 terms vanish identically and are left out: each cofactor is a 2 x 2 determinant of a
    rank-one update, det(A_s) + r v_J^T adj(A_s) v_I, and det C = det A + r v^T adj(A) v (the
    determinant lemma)."""
    def cofactor(i, j, update):
        rows, cols = [k for k in range(3) if k != j], [k for k in range(3) if k != i]
        sub = a.extract(rows, cols)
        minor = sub[0, 0] * sub[1, 1] - sub[0, 1] * sub[1, 0]
        if update:
            adj2 = sp.Matrix([[sub[1, 1], -sub[0, 1]], [-sub[1, 0], sub[0, 0]]])
            minor += r * (v.extract(cols, [0]).T * adj2 * v.extract(rows, [0]))[0, 0]
        return (-1) ** (i + j) * minor

    adj_a = sp.Matrix(3, 3, lambda i, j: cofactor(i, j, False))
    adj_c = sp.Matrix(3, 3, lambda i, j: cofactor(i, j, True))
    det = (a[0, :] * adj_a[:, 0])[0, 0] + r * (v.T * adj_a * v)[0, 0]
    return adj_c, det


def _uniaxial(rest: sp.Matrix, v: sp.Matrix) -> tuple[sp.Expr, sp.Expr]:
    """The same for C = A + r v v^T (A = rest, v the perimeter's gradient). In the basis of
    dilation, pure shear and diagonal shear (C' = P^T C P, S = P C'^-1 P^T): 1/S11 = det C'/(q1^T
    adj(C') q1) and -S12/S11 = -q1^T adj(C') q2/(q1^T adj(C') q1), q1 = (1, 1, 0), q2 = (1, -1,
    0). There the area's stiffness a dA dA sits in one entry, and no minor subtracts two of
    its products (in the x, y basis the minors cancel terms of order a^2: at eps = 1e6 every
    digit went). The adjugate and the determinant are polynomials in r (_adjugate_rank_one):
    assembled from C they would cancel terms of order r^2 |v|^4 and r^3 |v|^6 (at r = 1e6 on
    the floppy branch Young's modulus lost three digits so)."""
    rotated = _ROTATE.T * rest * _ROTATE
    adj, det = _adjugate_rank_one(rotated, _ROTATE.T * v)
    q1, q2 = sp.Matrix([1, 1, 0]), sp.Matrix([1, -1, 0])
    minor = (q1.T * adj * q1)[0, 0]
    return det / minor, -(q1.T * adj * q2)[0, 0] / minor


#: uniaxial stress needs a shear stiffness: at r = 0 the cell is a fluid (C33 = C23 = 0 at
#: its ground state), the compliance does not exist and 1/S11 is 0/0
_SHEAR_STIFF = Requires(r, sp.Integer(0), "r", "at r = 0 the cell has no shear stiffness: "
                        "Young's modulus vanishes and Poisson's ratio has no value")
#: the compliance's minors are products of three entries of order r: beyond 1e100 they leave
#: the double range (the moduli themselves are of order r)
_R_BOUND = sp.Integer(10) ** 100
_COMPLIANCE_RANGE = Requires(_R_BOUND - r, sp.Integer(0), "1e100 - r",
                             "r must be at most 1e100: the compliance's minors, of order r^3, "
                             "overflow beyond")


@quantity("youngs_modulus", notation=(r"E_{\mathrm{Y}}", "vmyoung"),
          **AFFINE, depends=_UNTILTED,
          requires=(_SHEAR_STIFF, _COMPLIANCE_RANGE),
          description="Young's modulus of uniaxial stress along x", units="stress",
          defined_as="1/S11 with S = C^-1 the compliance of the stress-response tensor",
          paper_ref="section II (Young's modulus, StaddonHernandez)",
          notes=NOTES + " For an isotropic tensor 4 K mu/(K + mu). Below eps* the tilted "
          "cell has a pure shear of zero cost, which uniaxial stress along x excites: 0.")
def youngs_modulus(n, phi, need):
    return Form(_branches(_young, n, phi, need), _shown(_young))


@quantity("poissons_ratio", notation=(r"\nu", "vmpoisson"),
          **AFFINE, depends=_UNTILTED,
          requires=(_SHEAR_STIFF, _COMPLIANCE_RANGE),
          description="Poisson's ratio of uniaxial stress along x",
          defined_as="-S12/S11 with S = C^-1 the compliance of the stress-response tensor",
          paper_ref="section II (finite elasticity)",
          notes=NOTES + " For an isotropic tensor (K - mu)/(K + mu): negative where the "
          "shear modulus exceeds the bulk modulus (strongly dilated cells with a stiff "
          "perimeter). Below eps* the tilted cell's zero-cost shear makes it 1.")
def poissons_ratio(n, phi, need):
    return Form(_branches(_poisson, n, phi, need), _shown(_poisson))


# --- principal shear moduli: the pure shear along every axis ------------------------------

def _shear_block(k: sp.Matrix) -> sp.Matrix:
    """The pure-shear block of a Voigt tensor k. For the pure shear with its stretch axis at
    the angle alpha from x, H = g R(alpha) diag(1, -1) R(alpha)^T, W = 2 g^2 (c, s) S (c, s)^T
    with (c, s) = (cos 2 alpha, sin 2 alpha) and S = [[(k11 + k22 - 2 k12)/4, (k13 - k23)/2],
    [(k13 - k23)/2, k33]]: its eigenvalues are the largest and the smallest pure-shear
    moduli, its eigenvectors their axes (shear_modulus is S11, diagonal_shear_modulus S22)."""
    off = (k[0, 2] - k[1, 2]) / 2
    return sp.Matrix([[(k[0, 0] + k[1, 1] - 2 * k[0, 1]) / 4, off], [off, k[2, 2]]])


@cache
def tilted_shear_gradient(sides: int, orientation: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    """q/t, with q = ((v1 - v2)/2, v3) the pure-shear part of the perimeter's gradient v =
    dP1 in the state of tilt t (unit size). q vanishes at t = 0 (a regular polygon's edges
    have an isotropic second moment) and is formed here divided by t, without the sums that
    cancel: with u the untilted edge (|u| = L0), w = F_t u and L^2 - L0^2 = t h, h = 2 u1 u2 +
    t u2^2, 1/L = 1/L0 - t h/(L L0 (L + L0)), and the t-free sums of (u1^2 - u2^2)/L0 and
    u1 u2/L0 are 0. Checked against q as the tensor forms it."""
    scale = geometry._edge_scale(sp.Integer(sides))
    q1 = q3 = sp.Integer(0)
    for alpha in range(sides):
        psi = geometry.edge_angle(alpha, sides, orientation)
        u1, u2 = scale * sp.cos(psi), scale * sp.sin(psi)
        w1 = u1 + _T * u2
        length = scale * geometry.sheared_edge_length(psi, _T)
        h = 2 * u1 * u2 + _T * u2**2
        denom = length * scale * (length + scale)
        q1 += h * (1 / scale - (w1**2 - u2**2) / denom) / 2
        q3 += u2**2 / length - u1 * u2 * h / denom
    v = voigt_tensor(sides, orientation)[4]
    # an identity check, so doubles suffice (a wrong form is off by O(1)); sp.N at 30
    # digits of these trees took 5 s
    check = sp.lambdify((_T, phi), (_T * q1 - (v[0] - v[1]) / 2, _T * q3 - v[2]), "math")
    for t_, phi_ in ((0.37, 0.2), (-1.5, 2.0)):
        if max(abs(x) for x in check(t_, phi_)) > 1e-12:
            raise ArithmeticError("q/t does not match the perimeter's gradient")
    return q1, q3


@cache
def _untilted_shear_block(sides: int, orientation: sp.Expr) -> tuple[sp.Matrix, sp.Expr,
                                                                     sp.Expr]:
    """(S(d^2P1), its mean eigenvalue, half the gap) of the untilted polygon: canonical
    trigonometric polynomials in a free orientation, brought there once and evaluated at an
    explicit one (the canonical form of the numeric sums themselves cost seconds)."""
    if orientation != phi:
        block, mean, gap = _untilted_shear_block(sides, phi)
        at = {phi: orientation}
        return (block.xreplace(at).applyfunc(sp.nsimplify), sp.nsimplify(mean.xreplace(at)),
                sp.nsimplify(gap.xreplace(at)))
    block = _shear_block(perimeter_hessian(sides, phi, False)).applyfunc(_canonical_trig)
    mean = _canonical_trig((block[0, 0] + block[1, 1]) / 2)
    gap = sp.sqrt(sp.nsimplify(_canonical_trig(((block[0, 0] - block[1, 1]) / 2) ** 2
                                               + block[0, 1] ** 2)))
    return block, mean, gap


def principal_shear(sides: int, phi_, need) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """:func:`_principal_shear` at the state's values (three quantities share it)."""
    state = State(need, sides, phi_)
    return _principal_shear(sides, _orientation(sides, phi_), state.deficit(),
                            state.critical_strain(),
                            state.size(), state.tilt())


@cache
def _principal_shear(sides: int, orientation: sp.Expr, ground_deficit: sp.Expr,
                     critical_strain: sp.Expr, size: sp.Expr, tilt: sp.Expr
                     ) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """(largest, smallest pure-shear modulus, axis of the largest) at the ground state, both
    branches. The shear block of the Hessian C^H = a dA dA + (a - 1) d^2A + r D d^2P1 + r v
    v^T is (1 - a)/2 I + r D S(d^2P1) + r q q^T (dA is a dilation: no shear part; d^2A's is
    -I/2), and the stress response adds S(T(sigma I)) = sigma/2 I, sigma = (a - 1) + r D
    dP1_xx the state's stress (stress_response_correction): the area terms cancel.
    Floppy branch (D = 0): the eigenvalues are 0, whatever the tilt (the pure shear that keeps
    the area and the perimeter: a zero mode), and r |q|^2, the stiffest axis along q. Rigid
    branch (q = 0): r D times dP1_xx/2 plus the eigenvalues of S(d^2P1), numbers
    (trigonometric sums in a free orientation, brought to their constants); equal for n !=
    4, where the shear response is isotropic and no axis is principal (NaN). Each is formed
    from its parts: no difference of the two eigenvalues' large terms is taken."""
    deficit = _AREA_DEFICIT.xreplace({_DEFICIT: ground_deficit})
    soft = -deficit / 2
    q1, q3 = tilted_shear_gradient(sides, orientation)
    floppy_shift = _shear_shift(deficit)  # sigma = a - 1: no perimeter tension
    floppy = (soft + floppy_shift + r * _T**2 * (q1**2 + q3**2), soft + floppy_shift,
              sp.atan2(2 * q1 * q3, (q1 - q3) * (q1 + q3)) / 4)
    block, mean, gap = _untilted_shear_block(sides, orientation)
    tension = r * sstar(sides) * (eps - EPS_STAR) / STRETCH
    axis = (sp.nan if gap == 0 else
            sp.atan2(2 * block[0, 1], block[0, 0] - block[1, 1]) / 4)
    # sigma = (a - 1) + r D dP1_xx: its area part cancels soft, its tension part adds to the
    # perimeter's eigenvalues
    own = soft + _shear_shift(deficit)
    mean = mean + _shear_shift(_untilted_tension_stress(sides, orientation))
    rigid = (own + tension * (mean + gap), own + tension * (mean - gap), axis)
    # the three at once: one substitution pass over their shared subtrees
    pre = sp.Tuple(*(sp.Piecewise((stiff, on_rigid_branch()), (flop, True))
                     for stiff, flop in zip(rigid, floppy, strict=True)))
    out = pre.xreplace({EPS_STAR: critical_strain}).xreplace({STRETCH: 1 + eps})
    return tuple(out.xreplace({ell: size}).xreplace({_T: tilt}))


@cache
def _check_hydrostatic(sides: int, orientation: sp.Expr) -> None:
    """The state's stress is sigma I on both branches (raises otherwise): the measured tensor
    is then symmetric and its moduli are the ones the declarations form."""
    hydrostatic(rigid_tensor(sides, orientation)[5])
    hydrostatic(voigt_tensor(sides, orientation)[5].xreplace({_D: 0}))


def _shear_shift(sigma: sp.Expr) -> sp.Expr:
    """What the stress response adds to every pure-shear modulus of a state under the
    hydrostatic stress sigma: the pure-shear block of T(sigma I), a multiple of the identity
    (checked)."""
    block = _shear_block(_hydrostatic_correction(sigma))
    if block[0, 1] != 0 or sp.expand(block[0, 0] - block[1, 1]) != 0:
        raise ArithmeticError("the stress response of sigma I is not isotropic in shear")
    return block[0, 0]


@cache
def _untilted_tension_stress(sides: int, orientation: sp.Expr) -> sp.Expr:
    """dP1_xx = dP1_yy of the regular polygon of unit area (a number: s0*/2): the stress of
    its perimeter tension per r D, hydrostatic (checked)."""
    return _constant(hydrostatic(voigt_tensor(sides, orientation, tilted=False)[4]))


_SHOWN_S = _shear_block(_SHOWN_C)
_SHOWN_MEAN = (_SHOWN_S[0, 0] + _SHOWN_S[1, 1]) / 2
_SHOWN_GAP = sp.sqrt(((_SHOWN_S[0, 0] - _SHOWN_S[1, 1]) / 2) ** 2 + _SHOWN_S[0, 1] ** 2)

PRINCIPAL_NOTES = (NOTES + " The pure-shear modulus along the stretch axis alpha is mu(alpha)"
                   " = mean + half-gap cos(4 (alpha - alpha_mu)): the extremes are 45 degrees "
                   "apart. On the floppy branch the smallest is 0 exactly: the pure shear that "
                   "keeps both the area and the perimeter to first order is a zero mode of "
                   "the tilted cell.")

_AXIS_STIFF = Requires(r, sp.Integer(0), "r", "at r = 0 the shear response is isotropic "
                       "(0 along every axis): no axis is principal")


@quantity("stiffest_shear_modulus", notation=(r"\mu_{\max}", "vmshearmax"),
          **PRINCIPAL,
          description="Stiffest pure-shear modulus over the axes", units="stress",
          defined_as="The larger eigenvalue of the tensor's pure-shear block",
          paper_ref="abstract (shear modulus under finite strain)",
          notes=PRINCIPAL_NOTES + " Its axis: stiffest_shear_axis.")
def stiffest_shear_modulus(n, phi, need):
    return Form(principal_shear(n, phi, need)[0], _SHOWN_MEAN + _SHOWN_GAP)


@quantity("softest_shear_modulus", notation=(r"\mu_{\min}", "vmshearmin"),
          **PRINCIPAL,
          description="Softest pure-shear modulus over the axes", units="stress",
          defined_as="The smaller eigenvalue of the tensor's pure-shear block, 45 degrees from "
                     "the stiffest",
          paper_ref="abstract (shear modulus under finite strain)", notes=PRINCIPAL_NOTES)
def softest_shear_modulus(n, phi, need):
    return Form(principal_shear(n, phi, need)[1], _SHOWN_MEAN - _SHOWN_GAP)


@quantity("stiffest_shear_axis", notation=(r"\alpha_{\mu}", "vmshearaxis"),
          **PRINCIPAL,
          requires=(_AXIS_STIFF,),
          description="Angle of the stretch axis of the stiffest pure shear", units="angle",
          defined_as="alpha_mu in (-pi/4, pi/4] from x (the tilt's shear axis); NaN where every"
                     " axis is principal",
          paper_ref="abstract (shear modulus under finite strain)",
          notes=PRINCIPAL_NOTES + " NaN on the rigid branch for n != 4, where the tensor is "
          "isotropic; for the square there it is the axis of its cubic symmetry that is "
          "stiffer in shear.")
def stiffest_shear_axis(n, phi, need):
    return Form(principal_shear(n, phi, need)[2],
                sp.atan2(2 * _SHOWN_S[0, 1], _SHOWN_S[0, 0] - _SHOWN_S[1, 1]) / 4)


# --- non-affine: the honeycomb's sublattice shift -----------------------------------------

#: the tiling of the hexagon (the two-vertex honeycomb) is the one with a derived internal mode
HONEYCOMB_VARIANTS = (Sides((6,)), Orientation())


@cache
def sublattice_response(orientation: sp.Expr) -> tuple[sp.Matrix, sp.Matrix, sp.Matrix]:
    """(M, K, G) of the honeycomb's sublattice shift u at the regular state, unit size: K =
    d^2 p/du du = sum_alpha (I - w^ w^T)/|w|, G = d^2 p/de du = sum_alpha s_alpha (I - w^ w^T)
    dH/de w/|w| (s_alpha = +-1 alternately: the edge from a moved vertex or to one) and
    M = G K^-1 G^T. The perimeter's first derivative in u, sum_alpha s_alpha w^, vanishes."""
    strains = (sp.Matrix([[1, 0], [0, 0]]), sp.Matrix([[0, 0], [0, 1]]),
               sp.Matrix([[0, sp.Rational(1, 2)], [sp.Rational(1, 2), 0]]))
    k = sp.zeros(2, 2)
    g = sp.zeros(3, 2)
    first = sp.zeros(2, 1)
    for alpha, (w1, w2, length) in enumerate(_edges(6, orientation, tilted=False)):
        sign = (-1) ** alpha
        w = sp.Matrix([w1, w2])
        unit = w / length
        projector = (sp.eye(2) - unit * unit.T) / length
        first += sign * unit
        k += projector
        for a, strain in enumerate(strains):
            g[a, :] += (sign * projector * strain * w).T
    # trigonometric sums in the orientation: brought to their canonical forms through
    # exponentials, then tidied (numbers, or few terms: simplify is cheap on them; on the raw
    # sums it took most of the non-affine families' time)
    def canonical(x):
        return sp.simplify(_canonical_trig(x))

    if any(canonical(c) != 0 for c in first):
        raise ArithmeticError("the regular honeycomb is not an equilibrium of the shift")
    k = k.applyfunc(canonical)
    g = g.applyfunc(canonical)
    return (g * k.inv() * g.T).applyfunc(canonical), k, g


@cache
def relaxed_perimeter_hessian(orientation: sp.Expr) -> sp.Matrix:
    """d^2P1 - M: the honeycomb's perimeter Hessian in the strain (unit size) with the
    sublattice shift relaxed. Each entry is a trigonometric sum in the orientation, brought
    to its canonical form through exponentials (exact, and fast where simplify is not). It
    is the zero matrix: relaxed, the tension stiffens nothing to second order, and the
    non-affine tensor is the area's terms and the perimeter's first-order one alone."""
    d2p = perimeter_hessian(6, orientation, False)
    return (d2p - sublattice_response(orientation)[0]).applyfunc(_canonical_trig)


def _constant(x: sp.Expr) -> sp.Expr:
    """A sum over the untilted polygon's edges that is a constant (numbers, or trigonometric
    terms in a free orientation that add up to one), as that constant, exactly."""
    return sp.nsimplify(sp.simplify(_canonical_trig(x)))


def _canonical_trig(x: sp.Expr) -> sp.Expr:
    """A trigonometric sum over the edges in its canonical form, through exponentials: an
    orientation-independent sum becomes its constant, so that equal sums are one number
    (the shear part of r dP dP is then exactly 0 instead of r (x - y)^2 with x = y)."""
    return sp.expand(sp.expand_complex(sp.expand(x.rewrite(sp.exp))))


def _nonaffine(make, phi_, need) -> sp.Expr:
    """``make(tensor)`` of the honeycomb with the shift relaxed, at the ground state: the
    rigid-branch tensor less r D M above eps*, the tension-free area terms below.

    Relaxed, d^2P1 - M = 0, so the tensor's ``rest`` (C - r v v^T) is the area terms a dA1 dA1
    + (a - 1) d^2A1 alone, which depend on no tilt. Below eps* (p = s0, no tension) the
    perimeter term's Hessian is r dP dP^T in the strain and the shift together; the shift
    changes P to first order in the tilted state (its gradient, 2 (w0^ - w1^ + w2^) over
    opposite edge pairs, vanishes only untilted) and keeps every area exactly, so relaxing it
    cancels r dP dP entirely: the non-affine Hessian there is the area terms, isotropic, and
    with the stress response (sigma = a - 1) the measured tensor has the bulk modulus a and
    no shear stiffness at all."""
    orientation, state = _orientation(6, phi_), State(need, 6, phi_)
    # r D M subtracted inside r D d^2P1: each entry keeps one product r D (d^2P1 - M)
    # instead of two that cancel in part (700 double-epsilons at r = 100 so)
    c, _, _, rest, dp, stress = rigid_tensor(6, orientation, relaxed=True)
    relaxed = make((c, None, None, rest, dp, stress))
    # below eps*: no tension (D = 0), the area terms and their stress alone
    area_terms = voigt_tensor(6, orientation, tilted=False, relaxed=True)
    floppy = make((area_terms[3].xreplace({_D: 0}), None, None, None, None,
                   area_terms[5].xreplace({_D: 0})))
    pre = sp.Piecewise((relaxed, on_rigid_branch()), (floppy, True))
    if pre.has(_DEFICIT):
        pre = pre.xreplace({_DEFICIT: state.deficit()})
    return _ground(pre, state)


def _young_isotropic(t):
    """4 K mu/(K + mu) as 4 mu/(1 + mu/K): Young's modulus of an isotropic tensor (no 0/0
    where mu = 0, and no overflow of K mu, both of order r, beyond r = 1e154)."""
    b, mu = _isotropic(t), _pure_shear(t)
    return 4 * mu / (1 + mu / b)


def _poisson_isotropic(t):
    b, mu = _isotropic(t), _pure_shear(t)
    return (b - mu) / (b + mu)


_SHOWN_B = sp.Symbol(r"K^{\mathrm{na}}", real=True)
_SHOWN_MU_NA = sp.Symbol(r"\mu^{\mathrm{na}}", real=True)

_SHOWN_NA = sp.Matrix(3, 3, lambda i, j: sp.Symbol(
    rf"C^{{\mathrm{{na}}}}_{{{min(i, j) + 1}{max(i, j) + 1}}}", real=True))

NONAFFINE_NOTES = ("A stress-response modulus of the honeycomb tiling of the hexagon with its "
                   "sublattice shift relaxed (the Schur complement of the internal mode), "
                   "about the mean-field state: the regular cell on the rigid branch, the "
                   "tilted one below eps*, where no tension is left and only the area terms "
                   "remain (K = a, mu = 0). See derive/physics/moduli.py for the "
                   "definitions.")


#: what every non-affine modulus of the honeycomb declares alike
NONAFFINE = {"topic": "moduli", "args": moduli_args(), "variants": HONEYCOMB_VARIANTS,
             "depends": ("ground_state_size", "critical_strain")}

#: K + mu = a below eps*
_VANISHING = (" Below eps* the shear modulus is 0 and the bulk modulus a: Young's modulus "
              "is 0 and Poisson's ratio 1 there.")


@quantity("nonaffine_shear_modulus", notation=(r"\mu^{\mathrm{na}}", "vmshearna"),
          **{**NONAFFINE, "depends": ("critical_strain",)},
          description="Non-affine shear modulus of the honeycomb", units="stress",
          defined_as="(C11 + C22 - 2 C12)/4 of the stress-response tensor with the Hessian C - "
                     "r D M, or of the area terms below eps* (isotropic: equal to C33); the "
                     "sublattice shift relaxed",
          paper_ref="section II (non-affine responses, StaddonHernandez)",
          notes=NONAFFINE_NOTES + " Above eps* the relaxed shift cancels the tension's "
          "second-order stiffness exactly (d^2P - M = 0) and the shear modulus is r D s0*/4, "
          "the tension's alone (D = s0* (eps - eps*)/(1 + eps)): positive under tension, 2/3 "
          "of the affine shear_modulus at rest in the incompatible regime, and 0 at and "
          "below eps*.")
def nonaffine_shear_modulus(n, phi, need):
    return Form(_nonaffine(_pure_shear, phi, need),
                _pure_shear((_SHOWN_NA, None, None)))


@quantity("nonaffine_bulk_modulus", notation=(r"B^{\mathrm{na}}", "vmbulkna"),
          **NONAFFINE,
          description="Non-affine bulk modulus of the honeycomb", units="stress",
          defined_as="(C11 + C22 + 2 C12)/4 of its stress-response tensor with the sublattice "
                     "shift relaxed",
          paper_ref="section II (non-affine responses, StaddonHernandez)",
          notes=NONAFFINE_NOTES + " Above eps* dilation moves no vertex off its affine "
          "place: the affine bulk modulus (tensor_bulk_modulus); below, the area term's a.")
def nonaffine_bulk_modulus(n, phi, need):
    return Form(_nonaffine(_isotropic, phi, need),
                _isotropic((_SHOWN_NA, None, None)))
@quantity("nonaffine_youngs_modulus", notation=(r"E_{\mathrm{Y}}^{\mathrm{na}}", "vmyoungna"),
          **NONAFFINE,
          description="Non-affine Young's modulus of the honeycomb", units="stress",
          defined_as="4 K mu/(K + mu) of the isotropic non-affine tensor (K: "
                     "nonaffine_bulk_modulus), the sublattice shift relaxed",
          paper_ref="section II (non-affine responses yield softer Young's moduli)",
          notes=NONAFFINE_NOTES + _VANISHING)
def nonaffine_youngs_modulus(n, phi, need):
    return Form(_nonaffine(_young_isotropic, phi, need),
                4 * _SHOWN_B * _SHOWN_MU_NA / (_SHOWN_B + _SHOWN_MU_NA))


@quantity("nonaffine_poissons_ratio", notation=(r"\nu^{\mathrm{na}}", "vmpoissonna"),
          **NONAFFINE,
          description="Non-affine Poisson's ratio of the honeycomb",
          defined_as="(K - mu)/(K + mu) of the isotropic non-affine tensor, the sublattice "
                     "shift relaxed",
          paper_ref="section II (finite elasticity, non-affine)",
          notes=NONAFFINE_NOTES + _VANISHING)
def nonaffine_poissons_ratio(n, phi, need):
    return Form(_nonaffine(_poisson_isotropic, phi, need),
                (_SHOWN_B - _SHOWN_MU_NA) / (_SHOWN_B + _SHOWN_MU_NA))
