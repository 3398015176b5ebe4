"""Bad input raises ValueError with the library's message, computations stop on request, and no
input reaches a Rust panic."""

import math
import os
import signal
import threading
import time

import numpy as np
import pytest

import solitary


def test_the_hierarchy():
    assert issubclass(solitary.InputError, ValueError)
    assert issubclass(solitary.InputError, solitary.Error)
    assert issubclass(solitary.ComputationError, solitary.Error)
    assert not issubclass(solitary.ComputationError, ValueError)
    assert issubclass(solitary.Interrupted, KeyboardInterrupt)
    assert issubclass(solitary.Interrupted, solitary.Error)


@pytest.mark.parametrize(
    "call, message",
    [
        (lambda: solitary.coefficients(-1), "the order must be a non-negative integer, got -1"),
        (lambda: solitary.coefficients(121), "would take about"), (lambda: solitary.coefficients(121), "(the limit without force=True is 120)"),
        (lambda: solitary.coefficients(2**70, force=True), "refused even with force=True"),
        (lambda: solitary.coefficients(3, "cubic"), "unknown parameterisation 'cubic' (expected paper, linear or exp)"),
        (lambda: solitary.evaluate(1.0, [0.0]), "n must be a finite number greater than 1, got 1"),
        (lambda: solitary.evaluate(math.nan, [0.0]), "got NaN"),
        (lambda: solitary.evaluate(1.5, [0.0, math.inf]), "times must be finite, got inf"),
        (lambda: solitary.evaluate(1.5, [0.0], sum="pade"), "unknown summation 'pade'"),
        (lambda: solitary.evaluate(1.5, [0.0], delay=1.0, peak=1.0), "give delay or peak, not both"),
        (lambda: solitary.evaluate(1.5, [0.0], delay=-2.0), "the delay must be a positive finite number, got -2"),
        (lambda: solitary.wave(0.5), "the force exponent n must be from 1.0001 to 50 here, got 5e-1"),
        (lambda: solitary.wave(1.5, delay=0.0), "got 0"),
        (lambda: solitary.wave(1.5, peak=1e300), "beyond the range of floating point"),
        (lambda: solitary.wave(1.5).at([math.nan]), "times must be finite, got NaN"),
        (lambda: solitary.nesterenko(1.0, 0.0), "above 1"),
        (lambda: solitary.simulate(1), "a chain needs at least 2 balls (got 1)"),
        (lambda: solitary.simulate(-3), "the number of balls must be a non-negative integer, got -3"),
        (lambda: solitary.simulate(10**30), "at most 1000000 balls are simulated even with force=True (got 1000000000000000000000000000000"),
        (lambda: solitary.simulate(150_000), "at most 100000 balls are simulated without force=True (got 150000;"),
        (lambda: solitary.simulate(10, tol=1e-16), "the tolerance must lie in [1e-15, 1) (got 1e-16)"),
        (lambda: solitary.simulate(10, striker=0.0), "the initial velocity of ball 1 must be finite and not zero"),
        (lambda: solitary.simulate(10, snapshot=-1.0), "snapshot times must be finite and not negative"),
        (lambda: solitary.simulate(10, profile_ball=10), "the profile needs a ball between 2 and 9 (got 10)"),
        (lambda: solitary.simulate(10, wall="top"), "unknown wall 'top' (expected left, right or both)"),
        (lambda: solitary.simulate(10, init="drop"), "unknown init 'drop' (expected striker or wave)"),
        (lambda: solitary.simulate(10, series=[0]), "ball 0"),
        (lambda: solitary.simulate(10, series=[11]), "ball 11"),
        (lambda: solitary.simulate(10, series=[-1]), "a series ball must be a non-negative integer, got -1"),
        (lambda: solitary.simulate(10, series=[]), "series needs at least one ball"),
        (lambda: solitary.simulate(10, series=[1], series_step=0.0), "the series step must be positive and finite (got 0e0)"),
        (lambda: solitary.simulate(10, series=[1], series_times=[1.0], series_step=1.0), "give series_times or series_step, not both"),
        (lambda: solitary.simulate(10, series=[1], series_times=[-1.0]), "series times must be finite and not negative"),
        (lambda: solitary.simulate(10, series=[1], series_times=[math.nan]), "times must be finite, got NaN"),
        (lambda: solitary.simulate(10, series_step=1.0), "series_times and series_step need series"),
        (lambda: solitary.simulate(10, until=5.0, series=[1], series_step=1e-9), "samples requested; at most 50000000 are recorded"),
        (lambda: solitary.simulate(10, striker_mass=2.0, profile_ball=5), "profile_ball needs the paper's chain"),
        (lambda: solitary.simulate(200_000), "100000"),
        (lambda: solitary.simulate(10, wall="both", until=1e8), "at most 1e7 are simulated without force=True"),
        (lambda: solitary.simulate(10, wall="both", until=1e300, force=True), "at most 1e10 are simulated, even with force=True"),
    ],
)
def test_bad_input_raises_value_error(call, message):
    with pytest.raises(ValueError) as caught:
        call()
    assert isinstance(caught.value, solitary.InputError)
    assert message in str(caught.value)
    assert "\n" not in str(caught.value)


def test_wrong_types_raise_type_error():
    for call in (lambda: solitary.coefficients(2.5), lambda: solitary.coefficients("4"),
                 lambda: solitary.wave("1.5"), lambda: solitary.coefficients(3, progress=5)):
        with pytest.raises(TypeError):
            call()


ODD_FLOATS = [0.0, -1.0, 1.0, 1 + 2**-52, 1e-308, 5e-324, 1e308, math.inf, -math.inf, math.nan]
ODD_ORDERS = [-(2**70), -1, 0, 121, 2001, 2**64, 2**200]
ODD_TIMES = [[], [[]], 1e308, -1e308, [5e-324], np.zeros((0, 3))]


def never_panics(call):
    """`call` returns or raises ValueError, TypeError or a solitary.Error: a Rust panic arrives
    as pyo3_runtime.PanicException, a BaseException that this does not catch."""
    try:
        call()
    except (ValueError, TypeError, solitary.Error):
        pass


def test_odd_input_never_reaches_a_panic():
    for n in ODD_FLOATS:
        never_panics(lambda: solitary.evaluate(n, [0.0, 1.0]))
        never_panics(lambda: solitary.nesterenko(n, [0.0, 1.0]))
        never_panics(lambda: solitary.evaluate(1.5, [0.0], delay=n))
        never_panics(lambda: solitary.evaluate(1.5, [0.0], peak=n))
        never_panics(lambda: solitary.wave(1.5, delay=n))
        never_panics(lambda: solitary.wave(1.5, peak=n))
        never_panics(lambda: solitary.simulate(5, n))
        never_panics(lambda: solitary.simulate(5, striker=n))
        never_panics(lambda: solitary.simulate(5, tol=n))
        never_panics(lambda: solitary.simulate(5, snapshot=n))
        if not 1 < n < 1.001:  # the wave's own range (its docs: tested from 1.001 to 50)
            never_panics(lambda: solitary.wave(n))
    for k in ODD_ORDERS:
        for param in ("paper", "exp", ""):
            never_panics(lambda: solitary.coefficients(k, param))
            never_panics(lambda: solitary.evaluate(1.5, [0.0], order=k, param=param))
    for t in ODD_TIMES:
        never_panics(lambda: solitary.evaluate(1.5, t, full=True))
        never_panics(lambda: solitary.evaluate(1.5, t, order=3))
        never_panics(lambda: solitary.wave(1.5).at(t))
        never_panics(lambda: solitary.nesterenko(1.5, t))
    for masses in ([], [1.0], [0.0, 1.0], [-1.0, 1.0], [math.nan] * 3):
        never_panics(lambda: solitary.simulate(masses=masses, striker_mass=2.0))
        never_panics(lambda: solitary.simulate(velocities=masses))
        never_panics(lambda: solitary.simulate(masses=masses, wall="both", precompression=1.0))
    for balls in (-1, 0, 1, 2, 3, 2**64):
        never_panics(lambda: solitary.simulate(balls))
        never_panics(lambda: solitary.simulate(balls, force=True, until=0.0))
        never_panics(lambda: solitary.simulate(20, profile_ball=balls))


def test_a_progress_callback_hears_every_order():
    calls = []
    solitary.coefficients(6, progress=lambda label, done, total: calls.append((label, done, total)))
    assert calls == [("computing V2..V12", d, 6) for d in range(7)]


def test_an_exception_in_the_callback_stops_the_run():
    class Stop(Exception):
        pass

    seen = []

    def callback(label, done, total):
        seen.append(done)
        if done == 3:
            raise Stop("enough")

    with pytest.raises(Stop, match="enough"):
        solitary.coefficients(40, progress=callback)
    assert seen == [0, 1, 2, 3]


def test_ctrl_c_stops_a_long_computation():
    # SIGINT arrives while the computation runs with the GIL released in this (main) thread.
    # A process started in the background by a non-interactive shell inherits SIGINT ignored,
    # and Python then leaves it ignored: install the handler a terminal would have.
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    start = time.perf_counter()
    full = solitary._native._rust_seconds_coefficients(60)
    timer = threading.Timer(0.1 * full, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(solitary.Interrupted) as caught:
            solitary.coefficients(60)
    finally:
        timer.cancel()
        signal.signal(signal.SIGINT, previous)
    elapsed = time.perf_counter() - start - full
    assert isinstance(caught.value.__cause__, KeyboardInterrupt)
    assert str(caught.value) == "interrupted"
    assert elapsed < 0.6 * full


def test_the_gil_is_released_during_a_computation():
    # While another thread computes, this one keeps running Python code.
    done = threading.Event()
    worker = threading.Thread(target=lambda: (solitary.coefficients(50), done.set()))
    ticks = 0
    worker.start()
    while not done.is_set():
        ticks += 1
        time.sleep(0.001)
    worker.join()
    assert ticks > 50
