"""The perimeter's expansion in the tilt theta, for the Landau theory (paper: section IV).

The perimeter is a sum over edges of g(psi) = |F_theta nu(psi)| = sqrt(1 + t sin 2psi +
t^2 sin^2 psi), t = tan theta. Expanding g in t, each coefficient is a trigonometric
polynomial in psi, i.e. a finite Fourier series sum_k a_k exp(i k psi) with even k up to twice
the order. Summed over the n edges psi_alpha = 2 pi alpha/n + phi,

    sum_alpha exp(i k psi_alpha) = n exp(i k phi) if n divides k, else 0,

so every coefficient of the edge sum is n a_0 plus orientation-dependent harmonics exp(i k phi)
for the k that n divides. That one rule gives, by derivation rather than inspection:

* closed forms in symbolic n, valid for every n that divides none of the frequencies present;
* the exceptional n (which do divide one) and their dependence on the orientation phi;
* the odd orders, which have no k = 0 harmonic: they vanish for generic n, and for the
  exceptional n exactly where the sin(k phi) harmonics vanish.

The energy E = 1/2 (a - 1)^2 + r/2 (p - s0)^2 then expands (derive.physics.landau) as
E = E0 + alpha/2 theta^2 + beta/4 theta^4 + gamma/6 theta^6 + odd terms.
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from ..core.symbols import STRETCH, ell, n, phi, theta
from . import geometry

ORDER = 6  # through theta^6 (gamma), so the truncation error of the quartic can be judged

_t, _X, _Y, _z = sp.symbols("t X Y z")


@cache
def edge_fourier(order: int = ORDER) -> list[dict[int, sp.Expr]]:
    """Fourier coefficients {k: a_k} of the t^m coefficient of g(psi, t), m = 0..order."""
    g = sp.series(sp.sqrt(1 + _X * _t + _Y * _t**2), _t, 0, order + 1).removeO()
    sin = (_z - 1 / _z) / (2 * sp.I)
    cos = (_z + 1 / _z) / 2
    out = []
    for m in range(order + 1):
        cm = sp.expand(g.coeff(_t, m).subs({_X: 2 * sin * cos, _Y: sin**2}))
        poly = sp.Poly(sp.expand(cm * _z ** (2 * m)), _z)
        pairs = zip(poly.monoms(), poly.coeffs(), strict=True)
        out.append({mon[0] - 2 * m: co for mon, co in pairs
                    if co != 0})
    return out


def exceptional_sides(order: int = ORDER) -> dict[int, list[int]]:
    """For each t-order m, the n >= 3 whose edge sums pick up orientation harmonics."""
    out = {}
    for m, coeffs in enumerate(edge_fourier(order)):
        freqs = [k for k in coeffs if k > 0]
        out[m] = sorted({d for k in freqs for d in range(3, k + 1) if k % d == 0})
    return out


def edge_sum_coefficient(m: int, sides: int | None, orientation: sp.Expr = phi) -> sp.Expr:
    """Coefficient of t^m in sum_alpha g(psi_alpha, t) (unit edges).

    ``sides=None``: the symbolic-n form, valid for n not in exceptional_sides()[m].
    """
    coeffs = edge_fourier()[m]
    if sides is None:
        return n * coeffs.get(0, sp.Integer(0))
    total = coeffs.get(0, sp.Integer(0))
    for k, a in coeffs.items():
        if k != 0 and k % sides == 0:
            total += a * sp.exp(sp.I * k * orientation)
    # a real trigonometric polynomial in the orientation: expanded, not simplified (exact,
    # and simplify cost most of the Landau families' time)
    out = sp.expand(sp.expand_complex(sides * total))
    if sp.im(out) != 0:
        raise ArithmeticError(f"the edge sum of order {m} is not real")
    return out


@cache
def perimeter_series(sides: int | None, orientation: sp.Expr | None = None,
                     order: int = ORDER) -> dict[int, sp.Expr]:
    """p = sum_m P_m theta^m to the given order (coefficients in eps, ell, n, phi)."""
    orient = phi if orientation is None else orientation
    scale = geometry._edge_scale(n if sides is None else sp.Integer(sides))
    # t = tan(theta) as its series, composed into the polynomial in t and truncated: the
    # series of a polynomial is its truncation (no sp.series, no simplify of the result)
    tan_series = sp.Poly(sp.series(sp.tan(theta), theta, 0, order + 1).removeO(), theta)
    in_theta = sp.Poly(0, theta, domain="EX")
    power = sp.Poly(1, theta, domain="EX")
    for m in range(order + 1):
        term = sp.Poly(edge_sum_coefficient(m, sides, orient), theta, domain="EX")
        in_theta += term * power
        power = _truncate(power * tan_series, order)
    pref = ell * STRETCH * scale
    return {m: pref * sp.expand(in_theta.coeff_monomial(theta**m)) for m in range(order + 1)}


def _truncate(poly: sp.Poly, order: int) -> sp.Poly:
    """The terms of degree at most ``order``."""
    gen = poly.gens[0]
    return sp.Poly(sum(c * gen**k for (k,), c in poly.terms() if k <= order), gen, domain="EX")


#: Every n >= 3 for which some coefficient through theta^ORDER depends on the orientation.
EXCEPTIONAL = tuple(sorted({k for ks in exceptional_sides().values() for k in ks}))
