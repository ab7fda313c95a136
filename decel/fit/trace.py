"""Measured drops: a :class:`Trace` (arrays in SI units) and :func:`read_trace` (a CSV file).

A trace is what an instrumented drop gives: sample times [s] and the acceleration of the
container and/or of the payload [m/s^2], optionally a camera track of the container's height
[m]. Every check names the column and the row it failed on; the file is only read.

CSV layout: one header line, then one sample per line. The time column is ``t`` or ``time``
(in s, or ``ms`` if its header says so, e.g. ``t [ms]``); the acceleration columns are
``container`` and/or ``payload``, their unit given in the header (``container [g]``,
``payload (m/s^2)``, ``ft/s^2``) or by the ``unit`` argument; ``height`` is optional (m, or
``mm`` / ``cm`` if its header says so). :func:`read_trace` takes the sensor's convention
(``"accelerometer"``: +1 g at rest, 0 in free fall; or ``"kinematic"``) and refuses to guess;
a trace must start before the impact, which :meth:`Trace.impact` finds from the pre-impact
free fall (and says how).

Examples
--------
>>> import numpy as np
>>> t = np.linspace(0.0, 0.05, 501)
>>> tr = Trace(t, container=-9.81 + 500.0 * np.exp(-((t - 0.02) / 0.004) ** 2))
>>> tr.channels, round(tr.duration, 3)
(('container',), 0.05)
"""

from __future__ import annotations

import csv
import math
import re
import stat
from dataclasses import dataclass
from pathlib import Path
from typing import NamedTuple

import numpy as np

from decel.constants import G

__all__ = ["Trace", "Impact", "read_trace", "onset", "CHANNELS", "UNIT_FACTORS",
           "HEIGHT_FACTORS", "CONVENTIONS", "MIN_SAMPLES", "CLIP_RUN", "ONSET_SHARE"]

#: the acceleration channels a trace can carry
CHANNELS = ("container", "payload")
#: accepted acceleration units -> factor to m/s^2
UNIT_FACTORS = {"g": G, "G": G, "m/s^2": 1.0, "m/s2": 1.0, "m/s\u00b2": 1.0, "m s^-2": 1.0,
                "ft/s^2": 0.3048, "ft/s2": 0.3048, "ft/s\u00b2": 0.3048}
#: accepted height units -> factor to m (a height column without a unit is in m)
HEIGHT_FACTORS = {"m": 1.0, "cm": 1e-2, "mm": 1e-3}
#: how a file's acceleration columns read: "accelerometer" (proper acceleration, the specific
#: force: +1 g at rest, about 0 in free fall) or "kinematic" (the body's acceleration: 0 at
#: rest, -1 g in free fall, what decel's model and Trace use)
CONVENTIONS = ("accelerometer", "kinematic")
_TIME_FACTORS = {"s": 1.0, "ms": 1e-3}
_UNEVEN = 0.01  # sample steps that differ from their median by more than this are uneven [-]
_FREE_FALL_SAMPLES = 10  # pre-impact samples needed to find the impact from the free fall [-]
_ONSET_SIGMAS = 8.0  # the impact: the first departure from free fall above this many sigma [-]
_FREE_FALL_TOL = 0.3 * G  # a pre-impact level this far from -g is not free fall [m/s^2]
_ONSET_FLOOR = 0.01  # ... and above this share of its largest departure (noise-free traces) [-]
MIN_SAMPLES = 20  # fewest samples of a usable trace [-]
CLIP_RUN = 3  # this many equal samples at a channel's largest |value| mean a clipped sensor [-]
_MIN_PEAK = 2.0 * G  # an impact lifts |a| at least this far above free fall [m/s^2]
ONSET_SHARE = 0.1  # share of its largest departure from free fall that marks the impact [-]


def onset(t, a) -> float:
    """The first time [s] at which the acceleration ``a`` [m/s^2] departs from free fall
    (``-g``) by more than :data:`ONSET_SHARE` of its largest departure.

    Parameters
    ----------
    t : array_like
        Sample times [s].
    a : array_like
        Accelerations at ``t`` [m/s^2].

    Returns
    -------
    float
        One of the sample times [s].
    """
    dev = np.abs(np.asarray(a, dtype=float) + G)
    return float(np.asarray(t)[int(np.argmax(dev > ONSET_SHARE * dev.max()))])


class Impact(NamedTuple):
    """How :meth:`Trace.impact` found the impact instant.

    Attributes
    ----------
    time : float
        The impact instant [s]: the first sample of the departure from free fall that leads
        to the impact's peak.
    level : float
        The pre-impact free-fall level [m/s^2] (about ``-g`` for a kinematic trace).
    noise : float
        The pre-impact noise, 1.4826 times the median absolute deviation [m/s^2].
    samples : int
        Pre-impact samples the level and the noise come from [-].
    how : str
        The rule, in words, with its numbers.
    """

    time: float
    level: float
    noise: float
    samples: int
    how: str


def _array(name: str, x, unit: str) -> np.ndarray:
    try:
        a = np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} [{unit}]: must be an array of numbers") from None
    if a.ndim != 1:
        raise ValueError(f"{name} [{unit}]: must be 1-d, got shape {a.shape}")
    bad = np.flatnonzero(~np.isfinite(a))
    if bad.size:
        raise ValueError(f"{name} [{unit}] = {float(a[bad[0]])!r} at sample {int(bad[0])}: "
                         "not finite")
    return a


def _check_clipped(name: str, a: np.ndarray, rows: np.ndarray | None = None) -> None:
    top = np.max(np.abs(a))
    if top == 0.0:
        return
    at_top = np.abs(a) == top
    run = 0
    for i, hit in enumerate(at_top):
        run = run + 1 if hit else 0
        if run >= CLIP_RUN:
            where = int(rows[i - run + 1]) if rows is not None else i - run + 1
            label = "row" if rows is not None else "sample"
            raise ValueError(f"{name}: clipped at {top:.6g} m/s^2 ({run} equal samples from "
                             f"{label} {where}); a clipped peak cannot be fitted")


@dataclass(frozen=True, init=False)
class Trace:
    """A measured (or synthetic) drop.

    Parameters
    ----------
    t : array_like
        Sample times [s], strictly increasing, at least :data:`MIN_SAMPLES` of them.
    container, payload : array_like, optional
        Accelerations of the container and of the payload [m/s^2], one per sample; at least
        one. Upward positive; at rest on the ground a body reads 0, in free fall ``-g``.
    height : array_like, optional
        Height of the container's centre above the ground [m] (a camera track).

    Raises
    ------
    ValueError
        Naming the array and the sample: not 1-d, lengths differ, not finite, time not
        increasing, no acceleration channel, a clipped channel, or a trace with no impact
        (no sample at least 2 g from free fall) or too short.

    Attributes
    ----------
    t : numpy.ndarray
        Sample times [s].
    container, payload, height : numpy.ndarray or None
        The channels given [m/s^2, m/s^2, m].
    """

    t: np.ndarray
    container: np.ndarray | None
    payload: np.ndarray | None
    height: np.ndarray | None

    def __init__(self, t, *, container=None, payload=None, height=None):
        t = _array("t", t, "s")
        if t.size < MIN_SAMPLES:
            raise ValueError(f"t [s]: {t.size} samples; a trace needs at least {MIN_SAMPLES}")
        steps = np.diff(t)
        bad = np.flatnonzero(steps <= 0.0)
        if bad.size:
            i = int(bad[0]) + 1
            raise ValueError(f"t [s] = {float(t[i])!r} at sample {i}: not after the previous "
                             f"{float(t[i - 1])!r}; time must increase")
        chans = {}
        for name, x, unit in (("container", container, "m/s^2"), ("payload", payload, "m/s^2"),
                              ("height", height, "m")):
            if x is None:
                chans[name] = None
                continue
            a = _array(name, x, unit)
            if a.shape != t.shape:
                raise ValueError(f"{name} [{unit}]: {a.size} samples, t has {t.size}")
            a.setflags(write=False)
            chans[name] = a
        if chans["container"] is None and chans["payload"] is None:
            raise ValueError("container, payload: a trace needs at least one acceleration "
                             "channel [m/s^2]")
        for name in CHANNELS:
            a = chans[name]
            if a is not None:
                if np.max(np.abs(a + G)) < _MIN_PEAK:
                    raise ValueError(f"{name} [m/s^2]: never departs from free fall by 2 g "
                                     f"(largest |a + g| = {np.max(np.abs(a + G)):.3g}): the "
                                     "trace holds no impact")
                _check_clipped(name, a)
        t.setflags(write=False)
        object.__setattr__(self, "t", t)
        for name, a in chans.items():
            object.__setattr__(self, name, a)

    @property
    def channels(self) -> tuple[str, ...]:
        """The acceleration channels present, in the order of :data:`CHANNELS`."""
        return tuple(c for c in CHANNELS if getattr(self, c) is not None)

    @property
    def duration(self) -> float:
        """Time from the first to the last sample [s]."""
        return float(self.t[-1] - self.t[0])

    @property
    def rate(self) -> float:
        """Mean sampling rate [Hz]."""
        return (self.t.size - 1) / self.duration

    @property
    def uneven(self) -> float:
        """Largest relative deviation of a sample step from the median step [-]."""
        dt = np.diff(self.t)
        med = float(np.median(dt))
        return float(np.max(np.abs(dt - med)) / med)

    def sampling(self) -> str:
        """The sampling in words: samples, mean rate [Hz], and whether the steps are even
        (steps more than 1 % from the median are flagged)."""
        flag = (f"uneven steps (up to {100 * self.uneven:.1f} % from the median)"
                if self.uneven > _UNEVEN else "even steps")
        return f"{self.t.size} samples over {self.duration:.4g} s at {self.rate:.6g} Hz, {flag}"

    def impact(self, channel: str | None = None) -> Impact:
        """Find the impact instant from the pre-impact free fall, and say how.

        The samples before the coarse onset (:func:`onset`, of whichever channel departs
        first) are the free fall; their first half gives its level (median) and noise
        (1.4826 MAD), and the impact is the first sample of the departure from that level by
        more than 8 noise units (and 1 % of the largest departure) that leads to the peak.

        Parameters
        ----------
        channel : str or None, optional
            ``"container"`` or ``"payload"``; default the container's if present, else the
            payload's.

        Returns
        -------
        Impact
            The instant [s], the free-fall level and noise [m/s^2], and the rule.

        Raises
        ------
        ValueError
            If the trace holds fewer than 20 pre-impact samples (it must start before the
            impact), or its pre-impact level is not free fall (``-g`` within 0.3 g: is the
            trace an accelerometer's reading, +1 g at rest and 0 in free fall?).
        """
        name = channel or self.channels[0]
        a = getattr(self, name) if name in CHANNELS else None
        if a is None:
            raise ValueError(f"channel = {channel!r}: not in this trace ({self.channels})")
        # the free fall ends where the first channel departs from it (the container's
        # onset precedes the payload's, which the springs delay)
        i1 = min(int(np.searchsorted(self.t, onset(self.t, getattr(self, c))))
                 for c in self.channels)
        quiet = a[: i1 // 2]
        if quiet.size < _FREE_FALL_SAMPLES:
            raise ValueError(f"{name}: {i1} samples before the impact (at "
                             f"{float(self.t[i1]):.6g} s); at least "
                             f"{2 * _FREE_FALL_SAMPLES} of free fall are needed to find the "
                             "impact: the trace must start before the impact")
        level = float(np.median(quiet))
        noise = 1.4826 * float(np.median(np.abs(quiet - level)))
        if abs(level + G) > _FREE_FALL_TOL:
            raise ValueError(f"{name}: the pre-impact samples read {level / G:+.3f} g, not the "
                             "-1 g of free fall; an accelerometer reads about 0 g in free "
                             "fall and +1 g at rest (read_trace(..., convention="
                             "'accelerometer') converts it)")
        threshold = max(_ONSET_SIGMAS * noise, _ONSET_FLOOR * float(np.max(np.abs(a - level))))
        i = i1
        while i > 0 and abs(a[i - 1] - level) > threshold:
            i -= 1
        how = (f"first sample of the departure from the pre-impact free fall (level "
               f"{level / G:+.4f} g, noise {noise / G:.2g} g over {quiet.size} samples) by "
               f"more than {_ONSET_SIGMAS:g} noise units, on the {name} channel")
        return Impact(time=float(self.t[i]), level=level, noise=noise, samples=quiet.size,
                      how=how)

    def impact_time(self, channel: str | None = None) -> float:
        """The impact instant [s] of :meth:`impact`.

        Parameters
        ----------
        channel : str or None, optional
            ``"container"`` or ``"payload"``.

        Returns
        -------
        float
            A sample time [s].
        """
        return self.impact(channel).time


def _header_unit(header: str) -> tuple[str, str | None]:
    """``"container [g]"`` -> ``("container", "g")``; no unit -> ``(name, None)``."""
    m = re.fullmatch(r"\s*([A-Za-z_]+)\s*(?:[\[(]\s*([^\])]+?)\s*[\])])?\s*", header)
    if not m:
        return header.strip().lower(), None
    return m.group(1).lower(), (m.group(2).strip() if m.group(2) else None)


def _decode(path: Path, raw: bytes) -> tuple[str, str]:
    """The file's text and the encoding it was read in: a byte-order mark decides (UTF-8,
    UTF-16), else UTF-8, else Latin-1 (which reads any byte)."""
    for bom, enc in ((b"\xef\xbb\xbf", "utf-8-sig"), (b"\xff\xfe", "utf-16"),
                     (b"\xfe\xff", "utf-16")):
        if raw.startswith(bom):
            try:
                return raw.decode(enc), enc
            except UnicodeDecodeError as err:
                raise ValueError(f"{path.name}: not valid {enc} after its byte-order mark "
                                 f"(byte {err.start})") from None
    try:
        return raw.decode("utf-8"), "utf-8"
    except UnicodeDecodeError:
        return raw.decode("latin-1"), "latin-1"


def read_trace(path, *, convention: str | None = None, unit: str | None = None) -> Trace:
    """Read a measured drop from a CSV file (layout in the module docstring).

    Parameters
    ----------
    path : str or os.PathLike
        The CSV file (a regular file; it is only read). UTF-8 with or without a byte-order
        mark, UTF-16 with one, or Latin-1.
    convention : str
        How the acceleration columns read (:data:`CONVENTIONS`), required: ``"accelerometer"``
        (the sensor's proper acceleration: +1 g at rest, about 0 g in free fall; ``g`` is
        subtracted) or ``"kinematic"`` (the body's acceleration, -1 g in free fall).
    unit : str or None, optional
        Unit of the acceleration columns (:data:`UNIT_FACTORS`: ``"g"``, ``"m/s^2"``,
        ``"ft/s^2"`` ...) when the header does not state it; a unit in the header wins over
        no unit, a different one is an error.

    Returns
    -------
    Trace
        The samples in SI units (kinematic accelerations in m/s^2, time in s, height in m).

    Raises
    ------
    ValueError
        Naming the file, column and row: no convention, a file that is not a regular file or
        cannot be read, no time column, no acceleration column, a column twice, an unknown or
        conflicting unit, a cell that is not a number or too long, NaN, time not increasing,
        clipped samples, a trace too short or without an impact.

    Examples
    --------
    >>> import tempfile, os
    >>> import numpy as np
    >>> pulse = [-1 + 40 * np.exp(-((i - 110) / 8) ** 2) for i in range(400)]
    >>> rows = ["t [ms],container [g]"] + [f"{i * 0.1:.1f},{a:.4f}" for i, a in enumerate(pulse)]
    >>> with tempfile.TemporaryDirectory() as d:
    ...     p = os.path.join(d, "drop.csv")
    ...     _ = open(p, "w").write("\\n".join(rows))
    ...     tr = read_trace(p, convention="kinematic")
    >>> round(tr.duration, 4), round(float(tr.container.max()) / 9.81, 1)
    (0.0399, 39.0)
    """
    path = Path(path)
    if convention is None:
        raise ValueError(f"convention: how do the acceleration columns of {path.name} read? "
                         "Pass convention='accelerometer' (a sensor's reading: +1 g at rest, "
                         "about 0 g in free fall) or 'kinematic' (-1 g in free fall); decel "
                         "does not guess")
    if convention not in CONVENTIONS:
        raise ValueError(f"convention = {convention!r}: unknown; known: "
                         f"{', '.join(CONVENTIONS)}")
    if unit is not None and unit not in UNIT_FACTORS:
        raise ValueError(f"unit = {unit!r}: unknown; known: {', '.join(UNIT_FACTORS)}")
    try:
        mode = path.stat().st_mode
    except OSError as err:
        raise ValueError(f"path = {str(path)!r}: cannot be read ({err.strerror})") from None
    if not stat.S_ISREG(mode):
        raise ValueError(f"path = {str(path)!r}: not a regular file (a directory, a pipe or a "
                         "device); a trace is read from a file")
    try:
        raw = path.read_bytes()
    except OSError as err:
        raise ValueError(f"path = {str(path)!r}: cannot be read ({err.strerror})") from None
    text, _ = _decode(path, raw)
    try:
        rows = list(csv.reader(text.splitlines()))
    except csv.Error as err:
        raise ValueError(f"{path.name}: not a readable CSV file ({err})") from None
    rows = [r for r in rows if r]
    if len(rows) < 2:
        raise ValueError(f"{path.name}: no data rows below the header")
    header = [_header_unit(h) for h in rows[0]]
    names = [h[0] for h in header]
    for i, n in enumerate(names):
        if n in names[:i]:
            raise ValueError(f"{path.name}: column {n!r} appears twice in the header "
                             f"{rows[0]} (columns {names.index(n) + 1} and {i + 1})")
    time_col = next((i for i, n in enumerate(names) if n in ("t", "time")), None)
    if time_col is None:
        raise ValueError(f"{path.name}: no time column ('t' or 'time') in the header {rows[0]}")
    t_unit = header[time_col][1] or "s"
    if t_unit not in _TIME_FACTORS:
        raise ValueError(f"{path.name}, column {rows[0][time_col]!r}: time unit {t_unit!r} "
                         f"unknown; known: {', '.join(_TIME_FACTORS)}")
    present = [c for c in (*CHANNELS, "height") if c in names]
    if not any(c in present for c in CHANNELS):
        raise ValueError(f"{path.name}: no acceleration column ('container' or 'payload') in "
                         f"the header {rows[0]}")
    data = {}
    row_numbers = np.arange(2, len(rows) + 1)  # 1-based file lines, the header is line 1
    for col, name in [(time_col, "t")] + [(names.index(c), c) for c in present]:
        label = rows[0][col]
        values = []
        for line, row in zip(row_numbers, rows[1:]):
            cell = row[col].strip() if col < len(row) else ""
            try:
                x = float(cell)
            except ValueError:
                raise ValueError(f"{path.name}, row {line}, column {label!r}: {cell!r} is not "
                                 "a number") from None
            if not math.isfinite(x):
                raise ValueError(f"{path.name}, row {line}, column {label!r}: {cell!r} is not "
                                 "finite")
            values.append(x)
        data[name] = np.array(values)
    data["t"] = data["t"] * _TIME_FACTORS[t_unit]
    steps = np.diff(data["t"])
    bad = np.flatnonzero(steps <= 0.0)
    if bad.size:
        raise ValueError(f"{path.name}, row {int(row_numbers[bad[0] + 1])}, column "
                         f"{rows[0][time_col]!r}: time does not increase")
    for name in CHANNELS:
        if name not in data:
            continue
        stated = header[names.index(name)][1]
        if stated is not None and stated not in UNIT_FACTORS:
            raise ValueError(f"{path.name}, column {rows[0][names.index(name)]!r}: unit "
                             f"{stated!r} unknown; known: {', '.join(UNIT_FACTORS)}")
        if stated is not None and unit is not None and UNIT_FACTORS[stated] != UNIT_FACTORS[unit]:
            raise ValueError(f"{path.name}, column {rows[0][names.index(name)]!r}: the header "
                             f"says {stated!r}, unit = {unit!r}")
        chosen = stated or unit
        if chosen is None:
            raise ValueError(f"{path.name}, column {rows[0][names.index(name)]!r}: no unit; "
                             "state it in the header ('container [g]') or pass unit=")
        data[name] = data[name] * UNIT_FACTORS[chosen]
        if convention == "accelerometer":
            data[name] = data[name] - G  # specific force -> the body's acceleration
        _check_clipped(f"{path.name}, column {rows[0][names.index(name)]!r}", data[name],
                       rows=row_numbers)
    if "height" in data:
        h_unit = header[names.index("height")][1] or "m"
        if h_unit not in HEIGHT_FACTORS:
            raise ValueError(f"{path.name}, column {rows[0][names.index('height')]!r}: unit "
                             f"{h_unit!r} unknown; known: {', '.join(HEIGHT_FACTORS)}")
        data["height"] = data["height"] * HEIGHT_FACTORS[h_unit]
    try:
        return Trace(data["t"], container=data.get("container"), payload=data.get("payload"),
                     height=data.get("height"))
    except ValueError as err:
        raise ValueError(f"{path.name}: {err}") from None
