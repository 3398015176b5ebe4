"""The multiprecision wave: against `solitary wave --digits 30 --t ... --format json`, digit for
digit, and its Decimals carry more than a float can."""

import decimal
from decimal import Decimal
from fractions import Fraction

import pytest

import solitary
from conftest import run_cli

D = 30


@pytest.fixture(scope="module")
def w():
    return solitary.wave(1.5, digits=D)


@pytest.fixture(scope="module")
def cli():
    return run_cli("wave", "--n", "1.5", "--digits", str(D), "--t", "0,0.1,1", "--format", "json")


def test_the_summary_matches_the_command_line(w, cli):
    assert isinstance(w, solitary.PreciseWave)
    assert (w.digits, w.bits, w.n) == (cli["digits"], cli["bits"], cli["n"])
    for key in ("peak_velocity", "peak_compression", "momentum", "kinetic_energy",
                "potential_energy"):
        value = getattr(w, key)
        assert isinstance(value, Decimal), key
        # The library's decimal string, digit for digit: D significant digits.
        assert value == Decimal(cli[key]) and len(value.as_tuple().digits) == D, key
        assert Decimal(float(value)) != value, key  # more than a float holds
    assert w.accuracy == cli["accuracy"]
    assert w.grids == cli["grids"]
    assert w.domain == cli["domain"]
    assert w.residual == max(cli["accuracy"]["fixed_point"], cli["accuracy"]["equation"])


def test_values_match_the_command_line(w, cli):
    s = w.at([0, "0.1", 1])
    for key in ("v", "compression", "force", "ln_v"):
        got = getattr(s, key)
        assert all(isinstance(x, Decimal) for x in got), key
        assert [str(x) for x in got] == [str(Decimal(x)) for x in cli["at"][key]], key
        assert all(len(x.as_tuple().digits) == D for x in got[1:]), key
    assert s.t == [Decimal(x) for x in cli["at"]["t"]]
    # The decimal time is exact; the float 0.1 is not 1/10, and at 30 digits it shows.
    assert s.t[1] == Decimal("0.1")
    binary = w.at(0.1)
    assert binary.t == decimal.Context(prec=D).plus(Decimal(0.1)) and binary.v != s.v[1]
    assert w.at(Decimal("0.1")).v == w.at(Fraction(1, 10)).v == s.v[1]
    assert s.v[0] == w.peak_velocity


def test_against_the_double_precision_wave(w):
    # The double-precision solver is good to a few 1e-15 of the peak here (measured: 4e-15).
    double = solitary.wave(1.5)
    for t in (0.0, 0.5, 1.0, 2.0):
        assert float(w.at(t).v) == pytest.approx(double.at(t).v, abs=1e-14)
        assert float(w.at(t).compression) == pytest.approx(double.at(t).compression, abs=1e-14)


def test_identities_at_30_digits(w):
    ctx = decimal.Context(prec=D + 5)
    # v is even, R(t) = R(-1 - t), force = R^n at n = 3/2.
    a, b = w.at(["0.7", "-0.7"]).v
    assert abs(a - b) <= a * Decimal(10) ** (2 - D)
    r = w.at(["0.3", "-1.3"]).compression
    assert abs(r[0] - r[1]) <= r[0] * Decimal(10) ** (2 - D)
    s = w.at("0.3")
    cube = ctx.multiply(ctx.multiply(s.compression, s.compression), s.compression)
    assert abs(ctx.sqrt(cube) - s.force) <= s.force * Decimal(10) ** (2 - D)
    # The virial identity: potential / kinetic = 2 / (n + 1) = 4/5 to 30 digits.
    ratio = ctx.divide(w.potential_energy, w.kinetic_energy)
    assert abs(ratio - Decimal("0.8")) < Decimal(10) ** (1 - D)


def test_the_exponent_is_taken_exactly():
    # "1.25" and Fraction(5, 4) are the same exponent (the float 1.25 too: it is exact).
    a = solitary.wave("1.25", digits=12)
    b = solitary.wave(Fraction(5, 4), digits=12)
    assert a.peak_velocity == b.peak_velocity == solitary.wave(1.25, digits=12).peak_velocity


@pytest.mark.parametrize("call, message", [
    (lambda: solitary.wave(1.5, digits=51), "limit without force=True is 50"),
    (lambda: solitary.wave(1.5, digits=0), "digits must be from 1 to 1000"),
    (lambda: solitary.wave(1.5, digits=1001, force=True), "digits must be from 1 to 1000"),
    (lambda: solitary.wave(1.5, digits=-3), "non-negative"),
    (lambda: solitary.wave(1.5, digits=10, reach=-1.0), "reach must be a finite number from 0 up"),
    (lambda: solitary.wave(1.5, digits=10, delay=2.0), "no delay or peak"),
    (lambda: solitary.wave(1.005, digits=10), "1.01"),
    (lambda: solitary.wave("1e999999999", digits=10), "power of ten"),
    (lambda: solitary.wave("1." + "5" * 2000, digits=10), "more than 1100 characters"),
    (lambda: solitary.wave(Fraction(3 * 2**5000 + 1, 2**5001), digits=10), "more than 4000 bits"),
])
def test_limits_refuse_before_work(call, message):
    with pytest.raises(ValueError, match=message):
        call()


def test_near_one_the_core_serves_beyond_six():
    w = solitary.wave(1.1, digits=12, reach=8.0)
    assert w.domain >= 8.0
    v8 = w.at(8.0).v
    assert 0 < v8 < Decimal("1e-4")
    with pytest.raises(ValueError, match="beyond the wave's domain"):
        solitary.wave(1.1, digits=12, reach=50.0)


def test_times_are_bounded(w):
    with pytest.raises(ValueError, match="at most 10000 times"):
        w.at([0.0] * 10001)
    with pytest.raises(ValueError, match="power of ten"):
        w.at("1e-99999")
    with pytest.raises(ValueError, match="outside|domain"):
        w.at(w.domain + 1.0)
    with pytest.raises(ValueError, match="finite"):
        w.at(float("nan"))
