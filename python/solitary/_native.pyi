"""Type stubs for the compiled extension (its docstrings are in the module itself)."""

from decimal import Decimal
from fractions import Fraction
from typing import Any, Callable, Literal, Optional, Sequence, TypedDict, Union, overload

import numpy as np
import numpy.typing as npt

Param = Literal["paper", "linear", "exp"]
ArrayLike = npt.ArrayLike
FloatArray = npt.NDArray[np.float64]
Progress = Callable[[str, int, int], object]

ORDER_LIMIT: int
MAX_FORCED_ORDER: int

def coefficients(
    order: int,
    param: Param = "paper",
    *,
    force: bool = False,
    progress: Optional[Progress] = None,
) -> list[list[Fraction]]: ...

Sum = Literal["truncate", "optimal", "borel-pade"]

class Evaluation(TypedDict, total=False):
    """``evaluate(..., full=True)``: the fields of ``solitary eval --format json``."""

    n: float
    e: float
    param: str
    order: int
    delay: float
    sum: str
    t: Union[FloatArray, float]
    v: Union[FloatArray, float]
    # sum="truncate"
    turning_point: Optional[float]
    compression: Union[FloatArray, float]
    force: Union[FloatArray, float]
    # sum="optimal" and "borel-pade"
    error_estimate: Union[FloatArray, float]
    # sum="optimal": K per time (int64)
    orders: Union[npt.NDArray[np.int64], int]
    # sum="borel-pade": [L, M] per time, shape t.shape + (2,) (int64)
    pade: npt.NDArray[np.int64]

@overload
def evaluate(
    n: float,
    t: float,
    order: Optional[int] = None,
    sum: Sum = "truncate",
    *,
    param: Param = "paper",
    delay: Optional[float] = None,
    peak: Optional[float] = None,
    full: Literal[False] = False,
    allow_divergent: bool = False,
    force: bool = False,
    progress: Optional[Progress] = None,
) -> float: ...
@overload
def evaluate(
    n: float,
    t: ArrayLike,
    order: Optional[int] = None,
    sum: Sum = "truncate",
    *,
    param: Param = "paper",
    delay: Optional[float] = None,
    peak: Optional[float] = None,
    full: Literal[False] = False,
    allow_divergent: bool = False,
    force: bool = False,
    progress: Optional[Progress] = None,
) -> FloatArray: ...
@overload
def evaluate(
    n: float,
    t: ArrayLike,
    order: Optional[int] = None,
    sum: Sum = "truncate",
    *,
    param: Param = "paper",
    delay: Optional[float] = None,
    peak: Optional[float] = None,
    full: Literal[True],
    allow_divergent: bool = False,
    force: bool = False,
    progress: Optional[Progress] = None,
) -> Evaluation: ...
@overload
def nesterenko(n: float, t: float) -> float: ...
@overload
def nesterenko(n: float, t: ArrayLike) -> FloatArray: ...

class Sample:
    """The wave at given times (floats for a scalar time)."""

    @property
    def t(self) -> Union[FloatArray, float]: ...
    @property
    def v(self) -> Union[FloatArray, float]: ...
    @property
    def compression(self) -> Union[FloatArray, float]: ...
    @property
    def force(self) -> Union[FloatArray, float]: ...

class Residuals(TypedDict):
    fixed_point: float
    equation: float

class Virial(TypedDict):
    potential_over_kinetic: float
    expected: float
    relative_error: float

class Grid(TypedDict):
    points: int
    spacing: float
    length: float

class Wave:
    """The exact solitary wave for one force exponent (see :func:`wave`)."""

    @property
    def n(self) -> float: ...
    @property
    def delay(self) -> float: ...
    @property
    def peak_velocity(self) -> float: ...
    @property
    def peak_compression(self) -> float: ...
    @property
    def momentum(self) -> float: ...
    @property
    def kinetic_energy(self) -> float: ...
    @property
    def potential_energy(self) -> float: ...
    @property
    def residual(self) -> float: ...
    @property
    def residuals(self) -> Residuals: ...
    @property
    def virial(self) -> Virial: ...
    @property
    def iterations(self) -> int: ...
    @property
    def grid(self) -> Grid: ...
    @property
    def t(self) -> FloatArray: ...
    @property
    def v(self) -> FloatArray: ...
    @property
    def compression(self) -> FloatArray: ...
    @property
    def force(self) -> FloatArray: ...
    def at(self, t: ArrayLike) -> Sample: ...

Exact = Union[float, int, str, Decimal, Fraction]

class PreciseSample:
    """The multiprecision wave at given times (single Decimals for a single time)."""

    @property
    def t(self) -> Union[list[Decimal], Decimal]: ...
    @property
    def v(self) -> Union[list[Decimal], Decimal]: ...
    @property
    def compression(self) -> Union[list[Decimal], Decimal]: ...
    @property
    def force(self) -> Union[list[Decimal], Decimal]: ...
    @property
    def ln_v(self) -> Union[list[Decimal], Decimal]: ...

class Accuracy(TypedDict):
    fixed_point: float
    equation: float
    grid_agreement: float
    newton_steps: int
    edge_agreement: Optional[float]
    overlap: Optional[float]

class PreciseGrid(TypedDict):
    points: int
    per_half_delay: int
    spacing: float
    length: float

class PreciseWave:
    """The solitary wave to ``digits`` significant digits (see :func:`wave`)."""

    @property
    def n(self) -> float: ...
    @property
    def digits(self) -> int: ...
    @property
    def bits(self) -> int: ...
    @property
    def domain(self) -> float: ...
    @property
    def delay(self) -> float: ...
    @property
    def peak_velocity(self) -> Decimal: ...
    @property
    def peak_compression(self) -> Decimal: ...
    @property
    def momentum(self) -> Decimal: ...
    @property
    def kinetic_energy(self) -> Decimal: ...
    @property
    def potential_energy(self) -> Decimal: ...
    @property
    def residual(self) -> float: ...
    @property
    def accuracy(self) -> Accuracy: ...
    @property
    def grids(self) -> list[PreciseGrid]: ...
    def at(self, t: Union[Exact, Sequence[Exact]]) -> PreciseSample: ...

@overload
def wave(
    n: float,
    *,
    delay: Optional[float] = None,
    peak: Optional[float] = None,
    digits: None = None,
    reach: float = 0.0,
    force: bool = False,
) -> Wave: ...
@overload
def wave(
    n: Exact,
    *,
    delay: None = None,
    peak: None = None,
    digits: int,
    reach: float = 0.0,
    force: bool = False,
) -> PreciseWave: ...
def simulate(
    balls: int = 100,
    n: float = 1.5,
    *,
    striker: float = 1.0,
    tol: Optional[float] = None,
    striker_mass: Optional[float] = None,
    masses: Optional[Sequence[float]] = None,
    wall: Optional[Literal["left", "right", "both"]] = None,
    precompression: Optional[float] = None,
    init: Literal["striker", "wave"] = "striker",
    velocities: Optional[Sequence[float]] = None,
    until: Optional[float] = None,
    force: bool = False,
    snapshot: Optional[float] = None,
    profile_ball: Optional[int] = None,
    series: Optional[Sequence[int]] = None,
    series_times: Optional[ArrayLike] = None,
    series_step: Optional[float] = None,
    progress: Optional[Progress] = None,
) -> dict[str, Any]: ...

Quantity = Union[float, str]

def physical(
    *,
    material: Optional[str] = None,
    youngs: Optional[Quantity] = None,
    poisson: Optional[float] = None,
    density: Optional[Quantity] = None,
    diameter: Optional[Quantity] = None,
    radius: Optional[Quantity] = None,
    stiffness: Optional[Quantity] = None,
    exponent: Optional[float] = None,
    peak_force: Optional[Quantity] = None,
    peak_velocity: Optional[Quantity] = None,
    peak_overlap: Optional[Quantity] = None,
    wave_speed: Optional[Quantity] = None,
    striker_velocity: Optional[Quantity] = None,
    digits: int = 6,
    force: bool = False,
) -> dict[str, Any]: ...

class Row(TypedDict):
    item: str
    paper: str
    computed: str
    matches: bool

class Table(TypedDict):
    title: str
    where: str
    rows: list[Row]

class PaperCheck(TypedDict):
    passed: bool
    source: str
    tables: list[Table]

def check_paper() -> PaperCheck: ...
def _rust_seconds_coefficients(order: int) -> float: ...
def _rust_seconds_wave(n: float) -> float: ...
