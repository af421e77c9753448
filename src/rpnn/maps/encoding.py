"""The model-input contract: how a planning problem becomes a network input and a label.

Everything a model sees goes through this module (numpy only): the dataset
(:mod:`rpnn.data.torch_dataset`), inference (:mod:`rpnn.inference`) and the RGB problem
PNG codec (:mod:`rpnn.maps.io.problem_png`) all use it, so training, prediction and the
files a user draws agree pixel for pixel.

(Over 400 lines on purpose: this is the one home of the contract's rules — resolution,
label resampling, marker radius, disk rasteriser, encodings — which depend on each other;
split across modules, the marker rule and the target shape would again have two homes.)

Resolution
----------
:func:`target_shape`: ``None`` keeps the map shape ``(H, W)``. An int ``R`` is the length
of the longer side: a square map gives ``(R, R)`` and an ``(H, W)`` map gives
``(round(H R / max(H, W)), round(W R / max(H, W)))`` (at least 1). A pair ``(H', W')`` is
used as given. ``R`` may be smaller or larger than the map. The networks take
:func:`net_input_shape`: that shape with each side rounded to a multiple of
:data:`NET_MULTIPLE`.

Output pixel ``(i, j)`` of an ``(H', W')`` image covers the map area
``x in [j W / W', (j + 1) W / W')``, ``y in [i H / H', (i + 1) H / H')`` (cell units);
a map point ``(x, y)`` lands in pixel ``(floor(y H' / H), floor(x W' / W))``.

Start and goal marks
--------------------
A mark is a disk of radius :func:`default_mark_radius` (:data:`MARK_RADIUS_FRACTION`,
1.5 %, of the longer side of the image it is drawn in, at least 1 pixel) around the
point: the pixels :func:`disk_mask` gives, i.e. every pixel whose centre lies within the
radius, or the pixel holding the point if no centre does. The encodings take another
radius in pixels of the encoded image (``mark_radius``; a training run's
``mark_radius_px``, recorded in its ``config.json`` and used again by inference), e.g. a
disk that stays visible after the network's down-sampling; ``None`` is the default rule.

Input encodings (:data:`ENCODINGS`)
-----------------------------------
``"rgb"`` (:func:`rgb_encoding`)
    The paper's image: white free space, black obstacles, a red disk at the start and a
    blue disk at the goal (the goal is drawn last). Obstacles are area-averaged to the
    target resolution (:func:`area_resample`; partly occupied pixels are grey); the disks
    are drawn at the target resolution.
``"channels"`` (:func:`channel_encoding`)
    Three separate channels: ``[0]`` obstacle occupancy, area-averaged (equal to ``1 -``
    the rgb image away from the disks), ``[1]`` the start disk and ``[2]`` the goal disk
    (1 inside, 0 outside; same disks as ``"rgb"``, but they never hide each other or the
    obstacles).
``"car"`` (:func:`car_encoding`, issue #28)
    A car problem: poses ``(x, y, theta)`` and the robot's turning radius and steering.
    Nine channels (:data:`CAR_CHANNELS`): ``[0..2]`` as ``"channels"`` (the disks at the
    poses' reference points), ``[3]``/``[4]`` ``cos``/``sin`` of the start heading and
    ``[5]``/``[6]`` of the goal heading inside their disks (0 outside; in ``[-1, 1]``),
    ``[7]`` the turning radius in pixels of the encoded image over
    :data:`RADIUS_UNIT_PX`, constant over the image, ``[8]`` 1 where reverse is allowed
    (Reeds–Shepp), 0 otherwise (Dubins). The footprint is not an input: a car model is
    trained for one footprint (recorded in its dataset's manifest).

Label resampling
----------------
Two rules (:data:`LABEL_RULES`, chosen by a training run's ``label`` field; see
:func:`label_at`):

``"soft"`` (the default of new runs, issue #15)
    :func:`area_resample`: label pixel ``(i, j)`` is the share of its area that region
    cells cover, in ``[0, 1]``. It does not fatten the band: a pixel half over an
    obstacle, or half outside the band, is taught 0.5, not 1. A network that predicts it
    exactly, upsampled bilinearly, masked by free space and thresholded at 0.5, scores
    about 99 % Dice against the map-resolution label (the *ceiling* that
    :mod:`rpnn.evaluation.regions` reports beside every score).
``"max"`` (runs trained before issue #15; what the bundled NEED and MPT learned)
    :func:`resample_label`, below: "any region cell in the pixel".

:func:`resample_label`: label pixel ``(i, j)`` is 1 exactly when a region cell overlaps its
area with positive area: the maximum over map rows ``floor(i H / H') .. ceil((i + 1) H / H')
- 1`` and columns ``floor(j W / W') .. ceil((j + 1) W / W') - 1``, the windows of
:func:`torch.nn.functional.adaptive_max_pool2d` (whose result it equals). Consequences:

* at the map resolution the label is the stored region, unchanged;
* down-sampling by an integer factor ``k`` is ``k x k`` max-pooling ("any region cell in
  the block"); other factors use the overlapping (possibly shared) blocks above;
* up-sampling by an integer factor is nearest-neighbour (each cell repeated ``k x k``);
  for a non-integer factor an output pixel straddling two cells is 1 if either is —
  plain nearest-neighbour would drop it and could leave the path uncovered.

Because the stored region holds every free cell the optimal path touches (its radius
is at least ``sqrt(1/2)`` cells), the resampled label covers the resampled path at any
resolution: every pixel containing a path point that lies in a free cell's closed square
is 1 (for a point on a pixel edge, at least one of the pixels sharing that edge).
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

__all__ = [
    "CAR_CHANNELS",
    "CAR_ENCODINGS",
    "ENCODINGS",
    "ENCODING_CHANNELS",
    "RADIUS_UNIT_PX",
    "GOAL_RGB",
    "MARK_RADIUS_FRACTION",
    "NET_MULTIPLE",
    "START_RGB",
    "LABEL_RULES",
    "area_resample",
    "channel_encoding",
    "check_encoding",
    "car_encoding",
    "check_label_rule",
    "default_mark_radius",
    "disk_mask",
    "encode_input",
    "encode_problem",
    "label_at",
    "net_input_shape",
    "resample_label",
    "resolve_mark_radius",
    "rgb_encoding",
    "target_shape",
]

#: Network input sides are rounded to a multiple of this (every model's down-sampling).
NET_MULTIPLE = 16

#: Start/goal disk radius as a fraction of the longer image side (the paper gives no size).
MARK_RADIUS_FRACTION = 0.015

START_RGB = (1.0, 0.0, 0.0)
"""Colour of the start disk (red)."""
GOAL_RGB = (0.0, 0.0, 1.0)
"""Colour of the goal disk (blue)."""


# ------------------------------------------------------------------------- shapes


def target_shape(shape: tuple[int, int], resolution=None) -> tuple[int, int]:
    """The model-side shape ``(H', W')`` for a map of ``shape`` at ``resolution``.

    Parameters
    ----------
    shape : (int, int)
        Map shape ``(H, W)``.
    resolution : None, int or (int, int)
        ``None`` keeps ``(H, W)``; an int is the length of the longer side (the other
        keeps the aspect ratio, rounded, at least 1); a pair is ``(H', W')``.

    Returns
    -------
    (int, int)

    Raises
    ------
    ValueError
        If ``resolution`` is not positive or not an int / pair of ints.

    Examples
    --------
    >>> target_shape((64, 64), 32), target_shape((64, 128), 32), target_shape((64, 64), (8, 16))
    ((32, 32), (16, 32), (8, 16))
    """
    h, w = (int(v) for v in shape)
    if resolution is None:
        return h, w
    if isinstance(resolution, (bool, np.bool_)):
        raise ValueError(f"resolution must be None, an int or (H', W'), got {resolution!r}")
    if np.ndim(resolution) == 0:
        if int(resolution) != resolution or int(resolution) < 1:
            raise ValueError(f"resolution must be a positive integer, got {resolution!r}")
        side = int(resolution)
        scale = side / max(h, w)
        return max(1, round(h * scale)), max(1, round(w * scale))
    pair = tuple(resolution)
    if len(pair) != 2 or any(int(v) != v or int(v) < 1 for v in pair):
        raise ValueError(f"resolution must be two positive integers (H', W'), got {resolution!r}")
    return int(pair[0]), int(pair[1])


def net_input_shape(map_shape: tuple[int, int], resolution=None) -> tuple[int, int]:
    """Network input shape for a map: :func:`target_shape`, each side rounded to the
    nearest multiple of :data:`NET_MULTIPLE` (at least one).

    Examples
    --------
    >>> net_input_shape((256, 256), 128), net_input_shape((40, 72), 128)
    ((128, 128), (64, 128))
    """
    h, w = target_shape(map_shape, resolution)
    m = NET_MULTIPLE
    return max(m, m * round(h / m)), max(m, m * round(w / m))


# --------------------------------------------------------------------- resampling


def _resample_rows(v: np.ndarray, n_out: int) -> np.ndarray:
    """Area-average the rows of ``v (n_in, m)`` onto ``n_out`` rows (exact, via prefix sums)."""
    n_in = v.shape[0]
    edges = np.arange(n_out + 1) * (n_in / n_out)
    k = np.minimum(edges.astype(np.int64), n_in - 1)
    frac = (edges - k)[:, None]
    prefix = np.zeros((n_in + 1, v.shape[1]), dtype=np.float64)
    np.cumsum(v, axis=0, out=prefix[1:])
    integral = prefix[k] + frac * v[k]
    return ((integral[1:] - integral[:-1]) * (n_out / n_in)).astype(np.float32)


def area_resample(values: np.ndarray, out_shape: tuple[int, int]) -> np.ndarray:
    """Resample a 2-D array to ``out_shape`` by area averaging.

    Each output pixel is the mean of the input over the area it covers (input cells
    partly covered count in proportion), so down-sampling gives grey values and
    up-sampling by an integer factor repeats cells.

    Parameters
    ----------
    values : ndarray of shape (H, W)
        Bool or numeric.
    out_shape : (int, int)
        ``(H', W')``, both >= 1.

    Returns
    -------
    ndarray of shape (H', W'), float32

    Examples
    --------
    >>> area_resample(np.array([[True, False], [False, False]]), (1, 1)).tolist()
    [[0.25]]
    """
    v = np.asarray(values)
    h, w = v.shape
    ho, wo = int(out_shape[0]), int(out_shape[1])
    if (ho, wo) == (h, w):
        return v.astype(np.float32)
    if h % ho == 0 and w % wo == 0:  # integer down-sampling: block means
        fy, fx = h // ho, w // wo
        if v.dtype == np.bool_ and fy * fx <= 64:
            # Count in uint8 (exact), one strided add per cell of the block: for the 2 x 2
            # blocks of a 256-cell map at 128 px, ~15x faster than a reshaped sum, and
            # inference runs this on every prediction.
            u = v.view(np.uint8)
            counts = u[::fy, ::fx].copy()
            for i, j in ((i, j) for i in range(fy) for j in range(fx) if i or j):
                counts += u[i::fy, j::fx]
            return counts * np.float32(1.0 / (fy * fx))
        if v.dtype == np.bool_ and fy * fx < 256:  # count in uint8: exact
            counts = v.view(np.uint8).reshape(ho, fy, wo, fx).sum(axis=3, dtype=np.uint8)
            return counts.sum(axis=1, dtype=np.uint8) * np.float32(1.0 / (fy * fx))
        return v.reshape(ho, fy, wo, fx).mean(axis=(1, 3), dtype=np.float32)
    if ho % h == 0 and wo % w == 0:  # integer up-sampling: repeat
        return np.repeat(np.repeat(v.astype(np.float32), ho // h, axis=0), wo // w, axis=1)
    v = v.astype(np.float64)
    rows = _resample_rows(v, ho) if ho != h else v
    return (
        np.ascontiguousarray(_resample_rows(rows.T, wo).T) if wo != w else rows.astype(np.float32)
    )


def _max_pool_rows(v: np.ndarray, n_out: int) -> np.ndarray:
    """Maximum of ``v (n_in, m)`` over the adaptive-pooling row windows of ``n_out`` rows.

    Window ``i`` is rows ``floor(i n_in / n_out) .. ceil((i + 1) n_in / n_out) - 1``, in
    exact integer arithmetic as in torch's adaptive pooling. Indices past a window's end
    repeat its last row, which leaves the maximum unchanged.
    """
    n_in = v.shape[0]
    i = np.arange(n_out, dtype=np.int64)
    start = (i * n_in) // n_out
    end = -((-(i + 1) * n_in) // n_out)
    span = int((end - start).max())
    rows = np.minimum(start[:, None] + np.arange(span)[None, :], end[:, None] - 1)
    return v[rows].max(axis=1)


def resample_label(region: np.ndarray, shape: tuple[int, int]) -> np.ndarray:
    """Resample a region mask so that it still covers everything it covered.

    Output pixel ``(i, j)`` is 1 when any ``True`` cell of ``region`` overlaps its area
    (see the module docstring): max-pooling when down-sampling, nearest-neighbour for
    integer up-sampling factors.

    Parameters
    ----------
    region : ndarray of shape (H, W), bool
    shape : (int, int)
        ``(H', W')``.

    Returns
    -------
    ndarray of shape (H', W'), float32
        Values 0 and 1.

    Examples
    --------
    >>> m = np.zeros((4, 4), dtype=bool); m[3, 0] = True
    >>> resample_label(m, (2, 2)).tolist()
    [[0.0, 0.0], [1.0, 0.0]]
    """
    reg = np.asarray(region)
    if reg.ndim != 2:
        raise ValueError(f"region must be 2-D (H, W), got shape {reg.shape}")
    ho, wo = int(shape[0]), int(shape[1])
    values = np.ascontiguousarray(reg, dtype=np.float32)
    if (ho, wo) == reg.shape:
        return values
    rows = _max_pool_rows(values, ho)
    return np.ascontiguousarray(_max_pool_rows(rows.T, wo).T)


def _soft_label(region: np.ndarray, shape: tuple[int, int]) -> np.ndarray:
    reg = np.asarray(region)
    if reg.ndim != 2:
        raise ValueError(f"region must be 2-D (H, W), got shape {reg.shape}")
    return area_resample(reg.astype(bool, copy=False), shape)


LABEL_RULES: dict[str, Callable[[np.ndarray, tuple[int, int]], np.ndarray]] = {
    "soft": _soft_label,
    "max": resample_label,
}
"""Label resampling rules: name -> ``rule(region (H, W) bool, (H', W')) -> (H', W') float32``."""


def label_at(region: np.ndarray, shape: tuple[int, int], rule: str = "soft") -> np.ndarray:
    """The region label at the network's resolution under a named rule.

    Parameters
    ----------
    region : ndarray of shape (H, W), bool
        The map-resolution region.
    shape : (int, int)
        ``(H', W')``.
    rule : {"soft", "max"}
        :data:`LABEL_RULES` (module docstring).

    Returns
    -------
    ndarray of shape (H', W'), float32
        In ``[0, 1]`` (``"soft"``) or ``{0, 1}`` (``"max"``).

    Raises
    ------
    ValueError
        An unknown rule or a region that is not 2-D.

    Examples
    --------
    >>> m = np.zeros((4, 4), dtype=bool); m[3, 0] = True
    >>> label_at(m, (2, 2)).tolist()
    [[0.0, 0.0], [0.25, 0.0]]
    >>> label_at(m, (2, 2), "max").tolist()
    [[0.0, 0.0], [1.0, 0.0]]
    """
    return LABEL_RULES[check_label_rule(rule)](region, shape)


def check_label_rule(rule: str) -> str:
    """Return ``rule`` if it names a :data:`LABEL_RULES` entry.

    Raises
    ------
    ValueError
        With the valid names.
    """
    if rule not in LABEL_RULES:
        raise ValueError(f"unknown label rule {rule!r}; valid: {', '.join(LABEL_RULES)}")
    return rule


# -------------------------------------------------------------- start/goal marks


def default_mark_radius(shape: tuple[int, int]) -> float:
    """Start/goal disk radius in pixels: 1.5 % of ``max(H, W)``, at least 1.

    Parameters
    ----------
    shape : tuple of int
        ``(H, W)`` of the image the disk is drawn in (the map, or the model input).

    Examples
    --------
    >>> default_mark_radius((256, 256))
    3.84
    >>> default_mark_radius((5, 7))
    1.0
    """
    h, w = shape
    return max(1.0, MARK_RADIUS_FRACTION * max(h, w))


def disk_mask(shape: tuple[int, int], center_xy, radius: float) -> np.ndarray:
    """Pixels of an ``(H, W)`` image whose centre is within ``radius`` of ``center_xy``.

    If no pixel centre is that close (a radius below ``sqrt(1/2)``), the pixel holding the
    point, clipped to the disk's bounding box, so a disk never vanishes.

    Parameters
    ----------
    shape : (int, int)
        ``(H, W)``.
    center_xy : array_like of shape (2,), float
        Centre ``(x, y)`` in pixel units (pixel ``(r, c)`` has its centre at
        ``(c + 0.5, r + 0.5)``).
    radius : float
        In pixels.

    Returns
    -------
    mask : ndarray of shape (H, W), bool

    Examples
    --------
    >>> disk_mask((3, 4), (1.5, 1.5), 1.0).astype(int).tolist()
    [[0, 1, 0, 0], [1, 1, 1, 0], [0, 1, 0, 0]]
    """
    h, w = shape
    cx, cy = (float(v) for v in center_xy)
    out = np.zeros((h, w), dtype=bool)
    r0 = max(0, int(np.floor(cy - radius - 0.5)))
    r1 = min(h, int(np.ceil(cy + radius + 0.5)))
    c0 = max(0, int(np.floor(cx - radius - 0.5)))
    c1 = min(w, int(np.ceil(cx + radius + 0.5)))
    if r1 <= r0 or c1 <= c0:
        return out
    yy = np.arange(r0, r1)[:, None] + 0.5 - cy
    xx = np.arange(c0, c1)[None, :] + 0.5 - cx
    inside = yy * yy + xx * xx <= radius * radius
    if not inside.any():
        out[min(max(int(np.floor(cy)), r0), r1 - 1), min(max(int(np.floor(cx)), c0), c1 - 1)] = True
        return out
    out[r0:r1, c0:c1] = inside
    return out


def resolve_mark_radius(shape: tuple[int, int], radius: float | None = None) -> float:
    """The start/goal disk radius in pixels of an ``(H, W)`` image.

    Parameters
    ----------
    shape : (int, int)
        ``(H, W)`` of the image the disks are drawn in.
    radius : float or None
        ``None``: :func:`default_mark_radius` of ``shape``; else this radius in pixels.

    Returns
    -------
    float

    Raises
    ------
    ValueError
        A radius that is not a positive finite number.

    Examples
    --------
    >>> resolve_mark_radius((128, 128)), resolve_mark_radius((128, 128), 4)
    (1.92, 4.0)
    """
    if radius is None:
        return default_mark_radius(shape)
    if isinstance(radius, (bool, np.bool_)) or not np.isfinite(radius) or not radius > 0:
        raise ValueError(f"the mark radius must be a positive number of pixels, got {radius!r}")
    return float(radius)


def _mark_disks(
    map_shape, shape, start_xy, goal_xy, radius: float | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Start and goal disks, ``(H', W')`` bool each, of map points drawn at ``shape``."""
    (h, w), (ho, wo) = map_shape, shape
    radius = resolve_mark_radius(shape, radius)
    sx, sy = wo / w, ho / h
    disks = []
    for xy in (start_xy, goal_xy):
        x, y = (float(v) for v in np.asarray(xy, dtype=np.float64).reshape(2))
        disks.append(disk_mask(shape, (x * sx, y * sy), radius))
    return disks[0], disks[1]


# ---------------------------------------------------------------------- encodings


def _occupancy(occupancy) -> np.ndarray:
    occ = np.asarray(occupancy)
    if occ.ndim != 2:
        raise ValueError(f"occupancy must be 2-D (H, W), got shape {occ.shape}")
    return occ


def rgb_encoding(occupancy, start_xy, goal_xy, size=None, mark_radius=None) -> np.ndarray:
    """Encode a planning problem as the paper's RGB image (see the module docstring).

    White is free, black is obstacle, a red disk marks the start and a blue disk the
    goal. Obstacles are resampled to the target resolution by area averaging (partly
    occupied pixels are grey) before the disks are drawn at that resolution.

    Parameters
    ----------
    occupancy : ndarray of shape (H, W), bool
        ``True`` = obstacle.
    start_xy, goal_xy : array_like of shape (2,), float
        Points ``(x, y)`` in map cell units.
    size : None, int or (int, int)
        Target resolution, as ``resolution`` of :func:`target_shape`.
    mark_radius : float or None
        Disk radius in pixels of the encoded image; ``None`` = :func:`default_mark_radius`.

    Returns
    -------
    ndarray of shape (3, H', W'), float32
        Channels R, G, B in ``[0, 1]``.

    Examples
    --------
    >>> occ = np.zeros((64, 64), dtype=bool)
    >>> img = rgb_encoding(occ, (10.5, 10.5), (50.5, 50.5), size=32)
    >>> img.shape, img.dtype
    ((3, 32, 32), dtype('float32'))
    >>> img[:, 5, 5].tolist(), img[:, 25, 25].tolist()
    ([1.0, 0.0, 0.0], [0.0, 0.0, 1.0])
    """
    occ = _occupancy(occupancy)
    shape = target_shape(occ.shape, size)
    img = np.empty((3, *shape), dtype=np.float32)
    img[:] = 1.0 - area_resample(occ, shape)
    disks = _mark_disks(occ.shape, shape, start_xy, goal_xy, mark_radius)
    for disk, rgb in zip(disks, (START_RGB, GOAL_RGB)):
        for ch in range(3):
            img[ch][disk] = rgb[ch]
    return img


def channel_encoding(occupancy, start_xy, goal_xy, size=None, mark_radius=None) -> np.ndarray:
    """Encode a planning problem as obstacle, start and goal channels (module docstring).

    Parameters
    ----------
    occupancy : ndarray of shape (H, W), bool
        ``True`` = obstacle.
    start_xy, goal_xy : array_like of shape (2,), float
        Points ``(x, y)`` in map cell units.
    size : None, int or (int, int)
        Target resolution, as ``resolution`` of :func:`target_shape`.
    mark_radius : float or None
        Disk radius in pixels of the encoded image; ``None`` = :func:`default_mark_radius`.

    Returns
    -------
    ndarray of shape (3, H', W'), float32
        ``[0]`` area-averaged occupancy in ``[0, 1]``, ``[1]`` start disk and ``[2]`` goal
        disk in ``{0, 1}``.
    """
    occ = _occupancy(occupancy)
    shape = target_shape(occ.shape, size)
    out = np.empty((3, *shape), dtype=np.float32)
    out[0] = area_resample(occ, shape)
    out[1], out[2] = _mark_disks(occ.shape, shape, start_xy, goal_xy, mark_radius)
    return out


#: Channels of the ``"car"`` encoding (:func:`car_encoding`).
CAR_CHANNELS = 9
#: The ``"car"`` encoding's radius channel is the turning radius in pixels over this.
RADIUS_UNIT_PX = 8.0


def car_encoding(
    occupancy,
    start_pose,
    goal_pose,
    size=None,
    mark_radius=None,
    *,
    turning_radius: float,
    reverse: bool,
) -> np.ndarray:
    """Encode a car problem: obstacles, pose marks with headings, radius and steering.

    Parameters
    ----------
    occupancy : ndarray of shape (H, W), bool
        ``True`` = obstacle.
    start_pose, goal_pose : array_like of shape (3,), float
        Poses ``(x, y, theta)``: cell units, radians counter-clockwise in ``(x, y)``
        (:mod:`rpnn.maps.poses`).
    size : None, int or (int, int)
        Target resolution, as ``resolution`` of :func:`target_shape`.
    mark_radius : float or None
        Disk radius in pixels of the encoded image; ``None`` = :func:`default_mark_radius`.
    turning_radius : float
        Cells (of the map).
    reverse : bool
        Whether the car may reverse (Reeds–Shepp) or not (Dubins).

    Returns
    -------
    ndarray of shape (9, H', W'), float32
        The channels of the module docstring (:data:`CAR_CHANNELS`).

    Raises
    ------
    ValueError
        A pose that is not three finite numbers, or a turning radius that is not positive.

    Examples
    --------
    >>> occ = np.zeros((64, 64), dtype=bool)
    >>> x = car_encoding(occ, (10.5, 10.5, 0.0), (50.5, 50.5, np.pi / 2), size=32,
    ...                  turning_radius=4.0, reverse=True)
    >>> x.shape, x[3:7, 5, 5].round(3).tolist(), x[3:7, 25, 25].round(3).tolist()
    ((9, 32, 32), [1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0])
    >>> float(x[7, 0, 0]), float(x[8, 0, 0])  # 4 cells = 2 pixels, over 8
    (0.25, 1.0)
    """
    occ = _occupancy(occupancy)
    shape = target_shape(occ.shape, size)
    poses = [_pose(start_pose, "start"), _pose(goal_pose, "goal")]
    r = float(turning_radius)
    if not np.isfinite(r) or r <= 0:
        raise ValueError(f"the turning radius must be a positive number of cells, got {r!r}")
    out = np.zeros((CAR_CHANNELS, *shape), dtype=np.float32)
    out[0] = area_resample(occ, shape)
    disks = _mark_disks(occ.shape, shape, poses[0][:2], poses[1][:2], mark_radius)
    for k, (disk, pose) in enumerate(zip(disks, poses)):
        out[1 + k] = disk
        out[3 + 2 * k][disk] = math.cos(pose[2])
        out[4 + 2 * k][disk] = math.sin(pose[2])
    out[7] = r * (max(shape) / max(occ.shape)) / RADIUS_UNIT_PX
    out[8] = 1.0 if reverse else 0.0
    return out


def _pose(pose, name: str) -> np.ndarray:
    p = np.asarray(pose, dtype=np.float64).reshape(-1)
    if p.shape != (3,) or not np.all(np.isfinite(p)):
        raise ValueError(
            f"the {name} pose must be three finite numbers (x, y, theta), got {pose!r}"
        )
    return p


#: Input encodings by name: ``f(occupancy (H, W), start, goal, (H', W'), mark_radius=None,
#: **robot) -> (C, H', W')`` (:data:`ENCODING_CHANNELS`; ``"car"`` takes poses and the
#: keywords ``turning_radius`` and ``reverse``).
ENCODINGS: dict[str, Callable[..., np.ndarray]] = {
    "rgb": rgb_encoding,
    "channels": channel_encoding,
    "car": car_encoding,
}
#: Input channels of each encoding (a model's ``in_channels``).
ENCODING_CHANNELS: dict[str, int] = {"rgb": 3, "channels": 3, "car": CAR_CHANNELS}
#: Encodings of car problems (they take poses and the robot).
CAR_ENCODINGS: tuple[str, ...] = ("car",)


def check_encoding(encoding: str) -> str:
    """``encoding`` itself if it is a key of :data:`ENCODINGS`.

    Raises
    ------
    ValueError
        If it is not; the message lists the valid names.
    """
    if encoding not in ENCODINGS:
        raise ValueError(f"unknown encoding {encoding!r}; valid: {', '.join(ENCODINGS)}")
    return encoding


def encode_input(
    occupancy: np.ndarray,
    start_xy,
    goal_xy,
    shape: tuple[int, int],
    encoding: str = "rgb",
    mark_radius: float | None = None,
    *,
    turning_radius: float | None = None,
    reverse: bool | None = None,
) -> np.ndarray:
    """Encode a planning problem as a model input.

    Parameters
    ----------
    occupancy : ndarray of shape (H, W), bool
        ``True`` = obstacle.
    start_xy, goal_xy : array_like of shape (2,), float
        Points ``(x, y)`` in map cell units; poses ``(x, y, theta)`` (3,) for a car
        encoding (:data:`CAR_ENCODINGS`).
    shape : (int, int)
        Target ``(H', W')`` (see :func:`target_shape`).
    encoding : str
        A key of :data:`ENCODINGS` (``"rgb"``, ``"channels"`` or ``"car"``, see the module
        docstring).
    mark_radius : float or None
        Start/goal disk radius in pixels of the input (a run's ``mark_radius_px``);
        ``None`` = :func:`default_mark_radius` of ``shape``.
    turning_radius, reverse : float, bool
        The car's (car encodings only; required there, refused elsewhere).

    Returns
    -------
    ndarray of shape (C, H', W'), float32
        ``C = ENCODING_CHANNELS[encoding]``; values in ``[0, 1]`` (``[-1, 1]`` for a car's
        heading channels).

    Raises
    ------
    ValueError
        If ``encoding`` is unknown, ``mark_radius`` is not a positive number, or the robot
        arguments do not fit the encoding.
    """
    fn = ENCODINGS[check_encoding(encoding)]
    size = (int(shape[0]), int(shape[1]))
    car = (turning_radius, reverse)
    if encoding in CAR_ENCODINGS:
        if None in car:
            raise ValueError(
                f"encoding {encoding!r} is for car problems: give turning_radius and reverse "
                "(a model trained on car problems cannot plan for a point robot)"
            )
        return fn(occupancy, start_xy, goal_xy, size, mark_radius,
                  turning_radius=turning_radius, reverse=bool(reverse))  # fmt: skip
    if car != (None, None):
        raise ValueError(
            f"encoding {encoding!r} is for point problems; a car problem needs a model "
            f"trained with a car encoding ({', '.join(CAR_ENCODINGS)})"
        )
    return fn(occupancy, start_xy, goal_xy, size, mark_radius)


def encode_problem(problem, shape: tuple[int, int], encoding: str = "rgb",
                   mark_radius: float | None = None) -> np.ndarray:  # fmt: skip
    """:func:`encode_input` of a problem object: a point ``PlanningProblem`` (``start``,
    ``goal`` points) or a car ``CarProblem`` (``start``, ``goal`` poses and a ``robot``
    with ``turning_radius`` and ``reverse``).

    Returns
    -------
    ndarray of shape (C, H', W'), float32
    """
    robot = getattr(problem, "robot", None)
    car = {} if robot is None else {"turning_radius": robot.turning_radius,
                                    "reverse": robot.reverse}  # fmt: skip
    return encode_input(problem.map.occupancy, problem.start, problem.goal, shape, encoding,
                        mark_radius, **car)  # fmt: skip
