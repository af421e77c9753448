"""Hostile input never crashes ``rpnn serve``: Hypothesis drives the upload parsers (PNG,
``.map``, ``.scen``), the map codec and the endpoints with random, truncated and mutated
bodies. Every answer is a JSON 4xx with a message (or a 200), never a 500 or a traceback."""

from __future__ import annotations

import io
import json

import numpy as np
import pytest
from fastapi.testclient import TestClient
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from PIL import Image

from rpnn.errors import RpnnError
from rpnn.maps import GridMap, PlanningProblem
from rpnn.serve import ServeConfig, asgi_app
from rpnn.serve.codec import decode_map, encode_map, read_upload

CONFIG = ServeConfig(max_side=64, max_samples=200, max_body_bytes=64 * 1024)
FUZZ = settings(
    max_examples=60,
    deadline=None,
    database=None,
    suppress_health_check=[HealthCheck.function_scoped_fixture],
)

OCC = np.zeros((16, 16), dtype=bool)
OCC[2:12, 8] = True
PROBLEM = PlanningProblem(GridMap(OCC), (2.5, 2.5), (13.5, 2.5))
GOOD_BODY = {
    "problem": {"map": encode_map(PROBLEM.map), "start": [2.5, 2.5], "goal": [13.5, 2.5]},
    "planner": "rrt-star",
    "max_samples": 50,
}


def _png(arr: np.ndarray) -> bytes:
    out = io.BytesIO()
    Image.fromarray(arr).save(out, format="PNG")
    return out.getvalue()


VALID_PNG = _png(np.where(OCC, 0, 255).astype(np.uint8))
VALID_MAP = b"type octile\nheight 4\nwidth 4\nmap\n....\n.@@.\n....\n....\n"
VALID_SCEN = b"version 1\n0\tm.map\t4\t4\t0\t0\t3\t3\t4.24\n"


@pytest.fixture(scope="module")
def client() -> TestClient:
    return TestClient(asgi_app(CONFIG), raise_server_exceptions=False)


def mutated(data: bytes):
    """``data`` truncated, with bytes overwritten, or with bytes inserted."""
    n = len(data)
    return st.one_of(
        st.integers(0, n).map(lambda k: data[:k]),
        st.lists(st.tuples(st.integers(0, n - 1), st.integers(0, 255)), min_size=1, max_size=8).map(
            lambda edits: _edit(data, edits)
        ),
        st.tuples(st.integers(0, n), st.binary(min_size=1, max_size=16)).map(
            lambda t: data[: t[0]] + t[1] + data[t[0] :]
        ),
    )


def _edit(data: bytes, edits) -> bytes:
    out = bytearray(data)
    for i, value in edits:
        out[i] = value
    return bytes(out)


def assert_answer(response) -> None:
    assert response.status_code in (200, 400, 413, 422), response.text
    assert "Traceback" not in response.text
    if response.status_code != 200:
        body = response.json()
        assert body["detail"] and body["error"]


# ----------------------------------------------------------------------- the parsers


@FUZZ
@given(data=st.one_of(st.binary(max_size=512), mutated(VALID_PNG)))
def test_png_upload_parser(data):
    try:
        gridmap, _ = read_upload("fuzz.png", data, max_side=64)
    except RpnnError as err:
        assert str(err)
    else:
        assert max(gridmap.shape) <= 64


@FUZZ
@given(data=st.one_of(st.binary(max_size=256), mutated(VALID_MAP)))
def test_movingai_map_parser(data):
    try:
        read_upload("fuzz.map", data, max_side=64)
    except RpnnError as err:
        assert str(err)


@FUZZ
@given(scen=st.one_of(st.binary(max_size=256), mutated(VALID_SCEN)), index=st.integers(-2, 3))
def test_movingai_scen_parser(scen, index):
    try:
        _, problem = read_upload(
            "m.map", VALID_MAP, max_side=64, scen_name="m.scen", scen_data=scen, index=index
        )
    except RpnnError as err:
        assert str(err)
    else:
        assert problem is not None and problem.map.shape == (4, 4)


@FUZZ
@given(height=st.integers(-3, 70), width=st.integers(-3, 70), bits=st.text(max_size=64))
def test_map_codec(height, width, bits):
    try:
        gridmap = decode_map(height, width, bits, max_side=64)
    except RpnnError as err:
        assert str(err)
    else:
        assert gridmap.shape == (height, width)


# --------------------------------------------------------------------- the endpoints

JSON_VALUES = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats(allow_nan=False) | st.text(max_size=8),
    lambda inner: (
        st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=8), inner, max_size=4)
    ),
    max_leaves=12,
)
ENDPOINTS = ["/api/plan", "/api/oracle", "/api/predict", "/api/maps/generate", "/api/problem.png"]
CAR_BODY = {
    "problem": {
        "map": GOOD_BODY["problem"]["map"],
        "start": [2.5, 13.5, 0.0],
        "goal": [13.5, 13.5, 3.0],
        "robot": {
            "kind": "car",
            "turning_radius": 2.0,
            "reverse": True,
            "footprint": "1.5,0.8,0.3",
        },
    },
    "planner": "car-rrt-star",
    "max_samples": 50,
}


@FUZZ
@given(path=st.sampled_from(ENDPOINTS), body=JSON_VALUES)
def test_endpoints_take_any_json(client, path, body):
    assert_answer(client.post(path, content=json.dumps(body).encode()))


@FUZZ
@given(
    path=st.sampled_from(ENDPOINTS),
    body=st.one_of(mutated(json.dumps(GOOD_BODY).encode()), mutated(json.dumps(CAR_BODY).encode())),
)
def test_endpoints_take_truncated_and_mutated_bodies(client, path, body):
    assert_answer(client.post(path, content=body, headers={"content-type": "application/json"}))


@FUZZ
@given(
    field=st.sampled_from(
        [
            "planner",
            "seed",
            "bias",
            "max_samples",
            "epsilon",
            "time_limit",
            "c_star",
            "tree",
            "start",
            "goal",
            "height",
            "width",
            "bits",
            "robot",
            "kind",
            "turning_radius",
            "reverse",
            "footprint",
        ]
    ),
    value=JSON_VALUES,
    car=st.booleans(),
)
def test_plan_takes_any_field_value(client, field, value, car):
    body = json.loads(json.dumps(CAR_BODY if car else GOOD_BODY))
    if field in ("start", "goal", "robot"):
        body["problem"][field] = value
    elif field in ("height", "width", "bits"):
        body["problem"]["map"][field] = value
    elif field in ("kind", "turning_radius", "reverse", "footprint"):
        body["problem"].setdefault("robot", {"kind": "car"})[field] = value
    else:
        body[field] = value
    assert_answer(client.post("/api/plan", content=json.dumps(body).encode()))  # inf as Infinity


FOOTPRINT_VALUES = st.one_of(
    st.text(max_size=20),
    st.fixed_dictionaries(
        {"kind": st.sampled_from(["rectangle", "disc"])},
        optional={
            k: st.one_of(st.floats(), st.integers(-10, 10), st.none())
            for k in ("length", "width", "radius", "offset")
        },
    ),
)


@FUZZ
@given(
    footprint=FOOTPRINT_VALUES,
    radius=st.one_of(st.floats(), st.integers(-3, 100)),
    pose=st.lists(st.floats(-1e3, 1e3), min_size=2, max_size=4),
)
def test_car_plan_takes_any_robot_and_pose(client, footprint, radius, pose):
    body = json.loads(json.dumps(CAR_BODY))
    body["problem"]["robot"].update(footprint=footprint, turning_radius=radius)
    body["problem"]["start"] = pose
    assert_answer(client.post("/api/plan", content=json.dumps(body).encode()))


@FUZZ
@given(
    name=st.text(max_size=40),
    data=st.one_of(st.binary(max_size=256), mutated(VALID_PNG), mutated(VALID_MAP)),
    index=st.one_of(st.none(), st.text(max_size=6)),
)
def test_upload_endpoint_takes_any_file(client, name, data, index):
    files = {"map": (name or "x", data)}
    if index is not None:
        files["scen"] = ("s.scen", VALID_SCEN)
    response = client.post(
        "/api/maps/upload", files=files, data={} if index is None else {"index": index}
    )
    assert_answer(response)


def test_oversize_bodies_are_refused(client):
    assert_answer(client.post("/api/plan", content=b"[" * (CONFIG.max_body_bytes + 1)))
    files = {"map": ("big.png", b"\0" * (CONFIG.max_body_bytes + 1))}
    response = client.post("/api/maps/upload", files=files)
    assert response.status_code == 413
    deep = b"[" * 5000 + b"]" * 5000  # deeply nested JSON: a 422, not a crash
    assert_answer(client.post("/api/plan", content=deep))
