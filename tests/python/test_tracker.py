"""agrimot.Tracker from numpy.

Checked against values worked out independently: the constant-position Kalman filter written
out in numpy, the chi-square quantiles of scipy, the lifecycle rules of docs/tracking.md counted
by hand, and agrimot-track run as a separate process on the same numbers.
"""

import copy
import json
import os
import pickle
import re
import subprocess
import sys
import threading
import time

import numpy as np
import pytest
import scipy.stats

import agrimot

Tracker = agrimot.Tracker


def iso(variance, n=1):
    """n copies of variance * I (3 x 3)."""
    return np.tile(np.eye(3) * variance, (n, 1, 1))


def random_spd(rng, scale):
    """A random symmetric positive definite 3 x 3 matrix of eigenvalues about scale."""
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    c = q @ np.diag(scale * rng.uniform(0.5, 2.0, size=3)) @ q.T
    return 0.5 * (c + c.T)


def tracks_equal(a, b):
    """Whether two TrackArrays hold the same tracks, to the last bit."""
    fields = ("ids", "status", "means", "covs", "labels", "boxes", "scores", "hits",
              "consecutive_hits", "misses", "age", "last_frame")
    return a.frame == b.frame and all(
        getattr(a, f).dtype == getattr(b, f).dtype
        and getattr(a, f).tobytes() == getattr(b, f).tobytes() for f in fields)


def results_equal(a, b):
    """Whether two FrameResults are the same."""
    return (a.frame == b.frame and all(
        np.array_equal(getattr(a, f), getattr(b, f))
        for f in ("detection_track_ids", "matched", "confirmed", "births", "removals")))


def scene(seed, frames=20, fruit=12):
    """A seeded sequence: a dozen fruit of two classes seen with 3 mm noise and full covariances,
    each missed one frame in five, plus up to three clutter detections per frame, in random
    order. Each frame is a dict of plain Python numbers, as agrimot-track reads them."""
    rng = np.random.default_rng(seed)
    centres = rng.uniform([-0.3, 0.4, 0.8], [0.3, 0.8, 1.4], size=(fruit, 3))
    classes = rng.integers(0, 2, size=fruit)
    out = []
    stamp = 0.0
    for f in range(frames):
        detections = []
        for i in range(fruit):
            if rng.random() < 0.2:
                continue
            cov = random_spd(rng, 9e-6)
            mean = rng.multivariate_normal(centres[i], cov)
            detections.append((mean, cov, int(classes[i])))
        for _ in range(rng.integers(0, 4)):
            mean = rng.uniform([-0.3, 0.4, 0.8], [0.3, 0.8, 1.4])
            detections.append((mean, random_spd(rng, 4e-5), int(rng.integers(0, 2))))
        order = rng.permutation(len(detections))
        frame = {"frame": f + 1, "stamp": stamp, "detections": []}
        for j in order:
            mean, cov, label = detections[j]
            box = [float(v) for v in rng.uniform([0, 0, 10, 10], [600, 400, 80, 80])]
            frame["detections"].append({
                "mean": [float(v) for v in mean],
                "cov": [float(v) for v in cov.reshape(9)],
                "label": label,
                "box": box,
                "score": float(rng.uniform(0.3, 1.0)),
            })
        out.append(frame)
        stamp += float(rng.choice([0.0, 0.25, 0.5]))
    return out


def frame_arrays(frame):
    """The arrays Tracker.step takes, from a frame of scene()."""
    d = frame["detections"]
    return dict(
        means=np.array([x["mean"] for x in d], dtype=float).reshape(-1, 3),
        covs=np.array([x["cov"] for x in d], dtype=float).reshape(-1, 3, 3),
        stamp=frame["stamp"],
        boxes=np.array([x["box"] for x in d], dtype=float).reshape(-1, 4),
        labels=np.array([x["label"] for x in d], dtype=np.int64),
        scores=np.array([x["score"] for x in d], dtype=float),
    )


def run(tracker, frames):
    """Steps `tracker` through `frames`; the list of FrameResults."""
    return [tracker.step(**frame_arrays(f)) for f in frames]


# --- settings --------------------------------------------------------------------------------

def test_presets_are_the_documented_settings():
    assert Tracker.presets() == ("paper", "recommended")
    paper = Tracker("paper").config
    assert paper["cost"] == "paper" and paper["gate_policy"] == "forbid"
    assert paper["gate"] == pytest.approx(scipy.stats.chi2.ppf(0.95, 3), rel=1e-12)
    assert paper["n_init"] == 1 and paper["max_misses"] is None
    assert paper["process_noise"] == 1e-3 and paper["covariance_floor"] == 0
    assert paper["recovery_gate"] == 0 and paper["spatial_index"] is True
    rec = Tracker("recommended").config
    assert rec["cost"] == "innovation" and rec["gate_policy"] == "forbid"
    assert rec["gate"] == pytest.approx(scipy.stats.chi2.ppf(0.99, 3), rel=1e-12)
    assert rec["recovery_gate"] == pytest.approx(scipy.stats.chi2.ppf(0.9999, 3), rel=1e-12)
    assert rec["process_noise"] == 1e-7 and rec["covariance_floor"] == 1e-6
    assert rec["n_init"] == 1 and rec["max_misses"] is None
    assert Tracker().config == rec
    assert set(paper) == {"cost", "gate_policy", "gate", "n_init", "max_misses", "process_noise",
                          "covariance_floor", "recovery_gate", "spatial_index", "index_cell",
                          "max_pairs_per_frame"}


def test_overrides_replace_single_fields_and_round_trip():
    overrides = dict(cost="innovation", gate_policy="unassigned_cost", gate=12.5, n_init=3,
                     max_misses=4, process_noise=2e-6, covariance_floor=1e-8,
                     recovery_gate=30.0, spatial_index=False, index_cell=0.02,
                     max_pairs_per_frame=1000)
    t = Tracker("paper", **overrides)
    assert t.config == overrides
    assert Tracker(**t.config).config == overrides
    # numpy scalars are numbers too.
    t = Tracker("paper", gate=np.float32(9.0), n_init=np.int64(2), max_misses=np.int8(1),
                spatial_index=np.bool_(False))
    assert t.config["gate"] == 9.0 and t.config["n_init"] == 2 and t.config["max_misses"] == 1
    assert t.config["spatial_index"] is False
    assert Tracker("recommended", max_misses=None).config["max_misses"] is None


def test_an_unknown_setting_is_a_type_error_naming_it():
    with pytest.raises(TypeError, match="'gait'"):
        Tracker(gait=3.0)


@pytest.mark.parametrize("name, value", [
    ("n_init", 1.5), ("n_init", 2.0), ("n_init", True), ("n_init", "2"), ("gate", "7"),
    ("gate", None), ("gate", True), ("cost", 1), ("spatial_index", 1), ("max_misses", 1.0),
    ("max_pairs_per_frame", 10.0), ("index_cell", [0.05]),
])
def test_a_value_of_the_wrong_type_is_a_type_error(name, value):
    with pytest.raises(TypeError, match=name):
        Tracker(**{name: value})


@pytest.mark.parametrize("overrides", [
    dict(gate=-1.0), dict(gate=0.0), dict(gate=float("nan")), dict(gate=float("inf")),
    dict(gate=10**400), dict(n_init=-1), dict(n_init=2**40), dict(max_misses=-1),
    dict(process_noise=-1e-3), dict(process_noise=float("inf")), dict(covariance_floor=-1.0),
    dict(recovery_gate=1.0), dict(recovery_gate=float("nan")), dict(index_cell=0.0),
    dict(max_pairs_per_frame=0), dict(max_pairs_per_frame=-5), dict(max_pairs_per_frame=2**70),
    dict(cost="mahalanobis"), dict(gate_policy="drop"),
])
def test_a_bad_value_is_invalid_argument(overrides):
    with pytest.raises(agrimot.InvalidArgument):
        Tracker("paper", **overrides)


def test_an_unknown_preset_is_invalid_argument():
    with pytest.raises(agrimot.InvalidArgument, match="occlusion"):
        Tracker("occlusion")
    with pytest.raises(ValueError):
        Tracker(preset="Paper")


# --- the filter, by hand ----------------------------------------------------------------------

def kalman(x, P, z, R, q):
    """One constant-position step: predict P + q I, then the textbook update."""
    P = P + q * np.eye(3)
    K = P @ np.linalg.inv(P + R)
    x = x + K @ (z - x)
    P = (np.eye(3) - K) @ P
    return x, 0.5 * (P + P.T)


def test_a_fixed_point_gives_the_kalman_posterior():
    rng = np.random.default_rng(1)
    R = random_spd(rng, 1e-4)
    z = np.array([0.1, 0.5, 1.2])
    t = Tracker("paper")
    q = t.config["process_noise"]
    x, P = z.copy(), R.copy()
    for k in range(1, 31):
        r = t.step(z[None], R[None], 0.1 * k)
        if k > 1:
            x, P = kalman(x, P, z, R, q)
        tr = t.tracks()
        assert list(r.detection_track_ids) == [1] and list(tr.ids) == [1]
        assert r.matched[0] == (k > 1)
        np.testing.assert_allclose(tr.means[0], x, rtol=0, atol=1e-15)
        np.testing.assert_allclose(tr.covs[0], P, rtol=1e-11, atol=0)
        assert tr.hits[0] == k and tr.consecutive_hits[0] == k and tr.misses[0] == 0
        assert tr.age[0] == k - 1 and tr.last_frame[0] == k and t.frame == k


def test_moving_measurements_give_the_kalman_mean_and_covariance():
    rng = np.random.default_rng(2)
    t = Tracker("paper", cost="innovation", gate=1e9, process_noise=5e-5)
    centre = np.array([-0.2, 0.6, 0.9])
    x = P = None
    for k in range(25):
        R = random_spd(rng, 4e-5)
        z = centre + rng.normal(0, 0.01, size=3)
        t.step(z[None], R[None], float(k))
        x, P = (z, R) if k == 0 else kalman(x, P, z, R, 5e-5)
        tr = t.tracks()
        assert len(tr) == 1
        np.testing.assert_allclose(tr.means[0], x, rtol=1e-12, atol=1e-14)
        np.testing.assert_allclose(tr.covs[0], P, rtol=1e-10, atol=0)


def test_the_recommended_floor_raises_small_eigenvalues():
    rng = np.random.default_rng(3)
    q_rot, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    R = q_rot @ np.diag([4e-6, 1e-6, 2.5e-7]) @ q_rot.T
    R = 0.5 * (R + R.T)
    t = Tracker("recommended")
    cfg = t.config
    floor, q = cfg["covariance_floor"], cfg["process_noise"]

    def floored(P):
        w, v = np.linalg.eigh(P)
        return v @ np.diag(np.maximum(w, floor)) @ v.T

    z = np.array([0.0, 0.7, 1.0])
    x, P = z, floored(R)
    for k in range(12):
        t.step(z[None], R[None], float(k))
        if k > 0:
            x, P = kalman(x, P, z, R, q)
            P = floored(P)
        np.testing.assert_allclose(t.tracks().covs[0], P, rtol=0, atol=1e-17)
    # After a dozen views every eigenvalue is at the floor.
    np.testing.assert_allclose(np.linalg.eigvalsh(t.tracks().covs[0]), floor, rtol=1e-9)


# --- lifecycle and gate -------------------------------------------------------------------------

@pytest.mark.parametrize("n_init", [0, 1, 2, 3])
def test_n_init_consecutive_associations_confirm_a_track(n_init):
    t = Tracker("paper", n_init=n_init)
    z = np.array([[0.0, 0.5, 1.0]])
    for k in range(1, 7):
        r = t.step(z, iso(1e-4), float(k))
        expected = k - 1 >= n_init  # confirmed after n_init associations beyond the birth
        assert bool(r.confirmed[0]) == expected
        assert t.tracks().status[0] == (Tracker.CONFIRMED if expected else Tracker.TENTATIVE)
        assert t.confirmed_count == int(expected)
        assert len(t.tracks(confirmed_only=True)) == int(expected)


def test_a_tentative_track_is_dropped_on_its_first_miss():
    t = Tracker("paper", n_init=3)
    z = np.array([[0.0, 0.5, 1.0]])
    t.step(z, iso(1e-4), 0.0)
    t.step(z, iso(1e-4), 1.0)
    r = t.step(np.empty((0, 3)), np.empty((0, 3, 3)), 2.0)
    assert list(r.removals) == [1] and len(r) == 0 and len(t) == 0 and r.frame == 3
    # The id is not reused.
    assert list(t.step(z, iso(1e-4), 3.0).births) == [2]


def test_the_paper_preset_keeps_confirmed_tracks_for_ever():
    t = Tracker("paper")
    z = np.array([[0.0, 0.5, 1.0]])
    R = iso(1e-4)
    t.step(z, R, 0.0)
    t.step(z, R, 1.0)
    P = t.tracks().covs[0].copy()
    for k in range(100):
        r = t.step([], [], 2.0 + k)  # empty lists: frames without detections
        assert len(r.removals) == 0
    tr = t.tracks()
    assert list(tr.ids) == [1] and tr.status[0] == Tracker.CONFIRMED
    assert tr.misses[0] == 100 and tr.consecutive_hits[0] == 0 and tr.hits[0] == 2
    assert tr.age[0] == 101 and tr.last_frame[0] == 2
    # Each frame adds q to each variance.
    np.testing.assert_allclose(tr.covs[0], P + 100 * 1e-3 * np.eye(3), rtol=1e-12)


@pytest.mark.parametrize("max_misses", [0, 1, 4])
def test_max_misses_removes_a_confirmed_track_on_the_next_miss(max_misses):
    t = Tracker("paper", max_misses=max_misses)
    z = np.array([[0.0, 0.5, 1.0]])
    t.step(z, iso(1e-4), 0.0)
    t.step(z, iso(1e-4), 1.0)
    for miss in range(1, max_misses + 2):
        r = t.step(np.empty((0, 3)), np.empty((0, 3, 3)), 1.0 + miss)
        if miss <= max_misses:
            assert len(r.removals) == 0 and len(t) == 1
        else:
            assert list(r.removals) == [1] and len(t) == 0 and t.confirmed_count == 0


@pytest.mark.parametrize("cost", ["paper", "innovation"])
@pytest.mark.parametrize("factor, matched", [(0.99, True), (1.01, False)])
def test_a_detection_beyond_the_gate_starts_a_new_track(cost, factor, matched):
    t = Tracker("paper", cost=cost)
    gate = scipy.stats.chi2.ppf(0.95, 3)
    r_var, q = 1e-4, t.config["process_noise"]
    z = np.array([0.0, 0.5, 1.0])
    t.step(z[None], iso(r_var), 0.0)
    # Cost of a pair: |d|^2 / (P + q) for the paper's, |d|^2 / (P + q + R) for the innovation.
    variance = r_var + q + (r_var if cost == "innovation" else 0.0)
    direction = np.array([1.0, 2.0, -2.0]) / 3.0
    d = direction * np.sqrt(factor * gate * variance)
    r = t.step((z + d)[None], iso(r_var), 1.0)
    assert bool(r.matched[0]) == matched
    if matched:
        assert list(r.detection_track_ids) == [1] and len(r.births) == 0
    else:
        # A new track; the old tentative one missed and is gone.
        assert list(r.detection_track_ids) == [2] and list(r.births) == [2]
        assert list(r.removals) == [1]


def test_detections_of_another_label_never_join_a_track():
    t = Tracker("paper", n_init=0)
    z = np.array([[0.0, 0.5, 1.0]])
    t.step(z, iso(1e-4), 0.0, labels=[1])
    r = t.step(z, iso(1e-4), 1.0, labels=np.array([2.0]))
    assert list(r.births) == [2] and not r.matched[0]
    tr = t.tracks()
    assert list(tr.labels) == [1, 2] and list(tr.misses) == [1, 0]


def test_a_track_takes_its_detections_box_score_and_label():
    t = Tracker("paper")
    z = np.array([[0.0, 0.5, 1.0], [0.3, 0.5, 1.0]])
    t.step(z, iso(1e-4, 2), 0.0, boxes=[[1, 2, 3, 4], [5, 6, 7, 8]], labels=[0, 1],
           scores=[0.5, 0.25])
    t.step(z[::-1], iso(1e-4, 2), 1.0, boxes=[[9, 8, 7, 6], [5.5, 4, 3, 2]], labels=[1, 0],
           scores=[0.75, 0.125])
    tr = t.tracks()
    assert list(tr.ids) == [1, 2]
    np.testing.assert_array_equal(tr.boxes, [[5.5, 4, 3, 2], [9, 8, 7, 6]])
    np.testing.assert_array_equal(tr.scores, [0.125, 0.75])
    np.testing.assert_array_equal(tr.labels, [0, 1])
    # The defaults: a zero box, score 1, label 0.
    t = Tracker()
    t.step(z, iso(1e-4, 2), 0.0)
    tr = t.tracks()
    np.testing.assert_array_equal(tr.boxes, np.zeros((2, 4)))
    np.testing.assert_array_equal(tr.scores, [1.0, 1.0])
    np.testing.assert_array_equal(tr.labels, [0, 0])


def test_the_arrays_have_the_documented_types_and_shapes():
    t = Tracker()
    tr = t.tracks()
    assert tr.means.shape == (0, 3) and tr.covs.shape == (0, 3, 3) and tr.boxes.shape == (0, 4)
    rng = np.random.default_rng(4)
    r = t.step(rng.normal(size=(5, 3)), iso(1e-4, 5), 0.0)
    assert r.detection_track_ids.dtype == np.int64 and r.matched.dtype == np.bool_
    assert r.confirmed.dtype == np.bool_ and r.births.dtype == np.int64
    assert r.removals.dtype == np.int64 and len(r) == 5
    tr = t.tracks()
    assert tr.ids.dtype == np.int64 and tr.status.dtype == np.uint8
    assert tr.means.shape == (5, 3) and tr.covs.shape == (5, 3, 3) and tr.boxes.shape == (5, 4)
    for name in ("labels", "hits", "consecutive_hits", "misses", "age", "last_frame"):
        assert getattr(tr, name).dtype == np.int64 and getattr(tr, name).shape == (5,)
    assert tr.scores.dtype == np.float64 and len(tr) == len(t) == 5
    # Copies: a later step leaves them as they were.
    before = tr.covs.copy()
    t.step(np.empty((0, 3)), np.empty((0, 3, 3)), 1.0)
    np.testing.assert_array_equal(tr.covs, before)


# --- bad input ----------------------------------------------------------------------------------

GOOD_MEANS = np.array([[0.0, 0.5, 1.0], [0.2, 0.5, 1.0]])
GOOD_COVS = iso(1e-4, 2)
HUGE_MEANS = np.lib.stride_tricks.as_strided(np.zeros(3), shape=(2**40, 3), strides=(0, 8))
HUGE_COVS = np.lib.stride_tricks.as_strided(np.zeros(9), shape=(2**40, 3, 3), strides=(0, 24, 8))
NOT_SYMMETRIC = np.array([[1e-4, 1e-5, 0], [0, 1e-4, 0], [0, 0, 1e-4]])
NOT_DEFINITE = np.diag([1e-4, -1e-4, 1e-4])


def bad(**kw):
    args = dict(means=GOOD_MEANS, covs=GOOD_COVS, stamp=5.0)
    args.update(kw)
    return args


@pytest.mark.parametrize("args, error", [
    (bad(means=GOOD_MEANS.astype(complex)), TypeError),
    (bad(means=np.array([["a", "b", "c"]] * 2)), TypeError),
    (bad(means=np.array([[object()] * 3] * 2)), TypeError),
    (bad(means=None), TypeError),
    (bad(covs=GOOD_COVS.astype(np.complex64)), TypeError),
    (bad(labels=np.array(["a", "b"])), TypeError),
    (bad(scores=np.array([1j, 2j])), TypeError),
    (bad(means=GOOD_MEANS[0]), agrimot.InvalidArgument),
    (bad(means=GOOD_MEANS[:, :, None]), agrimot.InvalidArgument),
    (bad(means=GOOD_MEANS[:, :2]), agrimot.InvalidArgument),
    (bad(covs=GOOD_COVS[:1]), agrimot.InvalidArgument),
    (bad(covs=GOOD_COVS[:, :, :2]), agrimot.InvalidArgument),
    (bad(covs=GOOD_COVS.reshape(2, 9)), agrimot.InvalidArgument),
    (bad(covs=np.empty((0, 3, 3))), agrimot.InvalidArgument),
    (bad(means=np.empty((0, 3))), agrimot.InvalidArgument),
    (bad(covs=[]), agrimot.InvalidArgument),
    (bad(boxes=np.zeros((2, 3))), agrimot.InvalidArgument),
    (bad(boxes=np.zeros((3, 4))), agrimot.InvalidArgument),
    (bad(labels=[0]), agrimot.InvalidArgument),
    (bad(labels=[[0, 0]]), agrimot.InvalidArgument),
    (bad(scores=np.ones((2, 1))), agrimot.InvalidArgument),
    (bad(means=HUGE_MEANS, covs=HUGE_COVS), agrimot.InvalidArgument),
    (bad(means=HUGE_MEANS), agrimot.InvalidArgument),
    (bad(means=GOOD_MEANS * [[1, 1, np.nan]]), agrimot.InvalidArgument),
    (bad(means=GOOD_MEANS * [[1, 1, np.inf]]), agrimot.InvalidArgument),
    (bad(covs=GOOD_COVS * np.nan), agrimot.InvalidArgument),
    (bad(covs=np.stack([NOT_SYMMETRIC, GOOD_COVS[0]])), agrimot.InvalidArgument),
    (bad(covs=np.stack([GOOD_COVS[0], NOT_DEFINITE])), agrimot.InvalidArgument),
    (bad(covs=np.zeros((2, 3, 3))), agrimot.InvalidArgument),
    (bad(boxes=[[0, 0, 1, 1], [0, 0, np.inf, 1]]), agrimot.InvalidArgument),
    (bad(scores=[1.0, np.nan]), agrimot.InvalidArgument),
    (bad(labels=[0, 1.5]), agrimot.InvalidArgument),
    (bad(labels=[0, np.nan]), agrimot.InvalidArgument),
    (bad(labels=np.array([0, 2**40])), agrimot.InvalidArgument),
    (bad(labels=np.array([0, 2**64 - 1], dtype=np.uint64)), agrimot.InvalidArgument),
    (bad(stamp=float("nan")), agrimot.InvalidArgument),
    (bad(stamp=float("inf")), agrimot.InvalidArgument),
    (bad(stamp=0.5), agrimot.InvalidArgument),  # earlier than the previous frame's 1.0
    (bad(stamp="5"), TypeError),
])
def test_bad_input_raises_and_leaves_the_tracker_as_it_was(args, error):
    t = Tracker("paper")
    run(t, scene(5, frames=3))  # stamps up to 1.0
    t.step(GOOD_MEANS, GOOD_COVS, 1.0)
    before = t.copy()
    state = t.state_text()
    with pytest.raises(error):
        t.step(**args)
    assert t.state_text() == state and t.frame == before.frame
    # Every later frame goes on as if the bad one had not been given.
    frame = dict(means=GOOD_MEANS + 1e-3, covs=GOOD_COVS, stamp=6.0)
    assert results_equal(t.step(**frame), before.step(**frame))
    assert tracks_equal(t.tracks(), before.tracks())


def test_a_huge_claimed_size_is_rejected_before_it_is_read():
    with pytest.raises(agrimot.InvalidArgument, match="MAX_DETECTIONS_PER_STEP"):
        Tracker().step(HUGE_MEANS, HUGE_COVS, 0.0)
    assert Tracker.MAX_DETECTIONS_PER_STEP == 2**24


def test_layouts_and_dtypes_give_the_same_frames_as_float64():
    frames = scene(6, frames=8)
    reference = Tracker("paper")
    expected = run(reference, frames)
    t = Tracker("paper")
    for f, e in zip(frames, expected):
        a = frame_arrays(f)
        n = len(a["means"])
        wide = np.zeros((n, 6))
        wide[:, ::2] = a["means"]
        a["means"] = wide[:, ::2]  # a strided view
        a["covs"] = np.asfortranarray(a["covs"])
        a["boxes"] = np.asfortranarray(a["boxes"])
        a["labels"] = a["labels"].astype(np.uint8)
        a["scores"] = a["scores"][::-1].copy()[::-1]  # a negative stride
        assert not a["means"].flags.c_contiguous and not a["covs"].flags.c_contiguous
        assert results_equal(t.step(**a), e)
    assert tracks_equal(t.tracks(), reference.tracks())
    # float32 and integer inputs: the same as their float64 values.
    t32, t64 = Tracker(), Tracker()
    means = np.array([[1, 2, 3], [4, 5, 6]], dtype=np.int32)
    covs = (np.eye(3) * np.array([[1], [2]])[:, :, None]).astype(np.float32) * np.float32(1e-4)
    assert results_equal(t32.step(means, covs, 0), t64.step(means.astype(float),
                                                            covs.astype(np.float64), 0.0))
    assert tracks_equal(t32.tracks(), t64.tracks())


def test_an_empty_frame_advances_the_tracker():
    t = Tracker("paper")
    z = np.array([[0.0, 0.5, 1.0], [0.3, 0.5, 1.0]])
    t.step(z, iso(1e-4, 2), 0.0)
    t.step(z[:1], iso(1e-4), 1.0)  # the second track misses: gone, the first is confirmed
    for empty in (dict(means=np.empty((0, 3)), covs=np.empty((0, 3, 3))),
                  dict(means=[], covs=[]), dict(means=np.empty((0, 3)), covs=[])):
        frame = t.frame
        r = t.step(stamp=2.0 + frame, boxes=None, labels=[], scores=[], **empty)
        assert r.frame == frame + 1 and len(r) == 0 and r.detection_track_ids.shape == (0,)
    tr = t.tracks()
    assert list(tr.ids) == [1] and tr.misses[0] == 3


# --- copies and pickles -------------------------------------------------------------------------

@pytest.mark.parametrize("make_copy", [copy.copy, copy.deepcopy, Tracker.copy])
def test_a_copy_is_an_independent_tracker_with_the_same_world_model(make_copy):
    frames = scene(7)
    t = Tracker()
    run(t, frames[:10])
    c = make_copy(t)
    assert isinstance(c, Tracker) and c is not t
    assert tracks_equal(c.tracks(), t.tracks()) and c.config == t.config
    state = c.state_text()
    # Stepping one leaves the other as it was.
    run(t, frames[10:12])
    assert c.state_text() == state and c.frame == 10
    # Stepped identically, both give the same results and tracks.
    for f in frames[10:]:
        a = frame_arrays(f)
        if f["frame"] > 12:
            assert results_equal(t.step(**a), c.step(**a))
        else:
            c.step(**a)
    assert tracks_equal(c.tracks(), t.tracks())


@pytest.mark.parametrize("preset", ["paper", "recommended"])
def test_a_pickled_tracker_goes_on_bit_for_bit(preset):
    frames = scene(8, frames=24)
    t = Tracker(preset, max_misses=3)
    run(t, frames[:11])
    u = pickle.loads(pickle.dumps(t))
    assert u.config == t.config and u.frame == 11 and len(u) == len(t)
    assert tracks_equal(u.tracks(), t.tracks())
    for f in frames[11:]:
        assert results_equal(u.step(**frame_arrays(f)), t.step(**frame_arrays(f)))
        assert tracks_equal(u.tracks(), t.tracks())
    assert u.state_text() == t.state_text()
    # A fresh tracker too.
    fresh = pickle.loads(pickle.dumps(Tracker("paper", n_init=2)))
    assert fresh.frame == 0 and fresh.config["n_init"] == 2


def fnv1a64(data):
    """FNV-1a, 64 bits: the checksum of the tracker state format."""
    h = 0xcbf29ce484222325
    for byte in data:
        h = ((h ^ byte) * 0x100000001b3) % 2**64
    return h


def with_checksum(text):
    """`text` with its checksum recomputed (docs/dataset-format.md, "Tracker state")."""
    key = '"checksum": "fnv1a64:'
    at = text.rindex(key)
    return text[:at] + key + "%016x" % fnv1a64(text[:at].encode()) + '"\n}\n'


def test_a_corrupted_pickle_is_a_parse_error():
    t = Tracker("paper")
    run(t, scene(9, frames=6))
    text = t.__getstate__()
    assert text == t.state_text() and with_checksum(text) == text
    data = pickle.dumps(t)
    at = data.index(b'"hits":') + len(b'"hits":')
    flipped = data[:at] + bytes([data[at] ^ 1]) + data[at + 1:]
    with pytest.raises(agrimot.ParseError, match="checksum"):
        pickle.loads(flipped)
    for broken in (text[:-10], text[: len(text) // 2], "", "{}", "not a state",
                   text.replace('"frame"', '"frame!"')):
        u = Tracker.__new__(Tracker)
        with pytest.raises(agrimot.ParseError):
            u.__setstate__(broken)
    # A well-formed file, checksum right, of a state no tracker can be in (hits < run).
    impossible = with_checksum(re.sub(r'"hits":\d+', '"hits":0', text, count=1))
    assert impossible != text
    with pytest.raises(agrimot.ParseError, match="run <= hits"):
        Tracker.from_state_text(impossible)
    # The state of a constant-velocity tracker, and ids beyond int64.
    other = with_checksum(text.replace('"constant_position"', '"constant_velocity"'))
    with pytest.raises(agrimot.ParseError, match="constant_velocity"):
        Tracker.from_state_text(other)
    far = with_checksum(re.sub(r'"next_id": \d+', '"next_id": %d' % 2**63, text))
    assert far != text
    with pytest.raises(agrimot.ParseError, match="int64"):
        Tracker.from_state_text(far)
    with pytest.raises(TypeError):
        Tracker.__new__(Tracker).__setstate__(42)


# --- agrimot-track --------------------------------------------------------------------------------

TOOL = os.environ.get("AGRIMOT_TRACK_EXE")


def write_input(path, frames):
    path.write_text("".join(json.dumps(f) + "\n" for f in frames))


def run_tool(*args):
    if not TOOL:
        pytest.skip("AGRIMOT_TRACK_EXE is not set (the examples are not built)")
    done = subprocess.run([TOOL, *map(str, args)], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr


def world_model_of(tracks):
    """TrackArrays as the records of agrimot-track's world model JSON."""
    status = {Tracker.TENTATIVE: "tentative", Tracker.CONFIRMED: "confirmed"}
    return [{"id": int(tracks.ids[i]), "status": status[int(tracks.status[i])],
             "mean": tracks.means[i].tolist(), "cov": tracks.covs[i].reshape(9).tolist(),
             "label": int(tracks.labels[i]), "box": tracks.boxes[i].tolist(),
             "hits": int(tracks.hits[i])} for i in range(len(tracks))]


def read_mot(path):
    rows = []
    for line in path.read_text().splitlines():
        v = line.split(",")
        rows.append((int(v[0]), int(v[1]), *map(float, v[2:7])))
    return rows


@pytest.mark.parametrize("preset, tool_args, overrides", [
    ("paper", [], {}),
    ("recommended", [], {}),
    ("paper", ["--n-init", "2", "--gate", "12.5", "--cost", "innovation"],
     dict(n_init=2, gate=12.5, cost="innovation")),
])
def test_the_same_world_model_as_agrimot_track(tmp_path, preset, tool_args, overrides):
    frames = scene(10 + len(tool_args), frames=20)
    write_input(tmp_path / "in.ndjson", frames)
    run_tool(tmp_path / "in.ndjson", "--preset", preset, *tool_args, "--out",
             tmp_path / "world.json", "--mot", tmp_path / "mot.txt", "--state",
             tmp_path / "state.json")

    t = Tracker(preset, **overrides)
    mot = []
    for f in frames:
        a = frame_arrays(f)
        r = t.step(**a)
        for j in np.flatnonzero(r.confirmed):
            mot.append((f["frame"], int(r.detection_track_ids[j]), *a["boxes"][j].tolist(),
                        float(a["scores"][j])))
    world = json.loads((tmp_path / "world.json").read_text())["tracks"]
    ours = world_model_of(t.tracks())
    assert len(ours) > 12  # the fruit, and clutter that lived
    assert ours == world  # ids, status, means, covariances, labels, boxes, hits: exactly
    assert read_mot(tmp_path / "mot.txt") == mot
    assert t.state_text() == (tmp_path / "state.json").read_text()


def test_state_text_goes_to_and_from_agrimot_track(tmp_path):
    frames = scene(13, frames=20)
    t = Tracker("recommended")
    run(t, frames[:9])
    (tmp_path / "python.state").write_text(t.state_text())
    write_input(tmp_path / "rest.ndjson", frames[9:])
    run_tool(tmp_path / "rest.ndjson", "--resume", tmp_path / "python.state", "--out",
             tmp_path / "world.json", "--state", tmp_path / "tool.state")
    run(t, frames[9:])
    world = json.loads((tmp_path / "world.json").read_text())["tracks"]
    assert world_model_of(t.tracks()) == world
    # And back: the tool's final state is this tracker's.
    u = Tracker.from_state_text((tmp_path / "tool.state").read_text())
    assert tracks_equal(u.tracks(), t.tracks()) and u.config == t.config


# --- threads ------------------------------------------------------------------------------------

def test_step_releases_the_gil():
    # Frames that keep the tracker busy for a while (tens of milliseconds): 20,000 far-apart
    # detections, each continuing its own track.
    rng = np.random.default_rng(14)
    means = rng.uniform(-50, 50, size=(20000, 3))
    covs = iso(1e-4, 20000)
    t = Tracker()
    t.step(means, covs, 0.0)
    ticks = []
    running = threading.Event()
    stop = threading.Event()

    def spin():
        running.set()
        while not stop.is_set():
            ticks.append(time.perf_counter())

    interval = sys.getswitchinterval()
    sys.setswitchinterval(1e-4)
    try:
        spinner = threading.Thread(target=spin)
        spinner.start()
        running.wait()
        spans = []
        for k in range(3):
            start = time.perf_counter()
            t.step(means + 1e-4 * (k + 1), covs, 1.0 + k)
            spans.append((start, time.perf_counter()))
        stop.set()
        spinner.join()
    finally:
        sys.setswitchinterval(interval)
    # With the GIL held through a step, the other thread could not run in the middle of it.
    ticks = np.array(ticks)
    inside = 0
    for start, end in spans:
        quarter = (end - start) / 4
        inside += np.count_nonzero((ticks > start + quarter) & (ticks < end - quarter))
    assert inside > 0


def test_threads_sharing_a_tracker_are_serialised():
    frames = scene(15, frames=20)
    reference = Tracker()
    expected = run(reference, frames)
    t = Tracker()
    errors = []
    done = threading.Event()

    def read():
        try:
            while not done.is_set():
                tr = t.tracks()
                assert len(tr.ids) == len(tr.means) == len(tr.covs) == len(tr.hits)
                assert len(t) >= 0 and t.frame >= 0
                copy.copy(t)
        except Exception as e:  # reported below
            errors.append(e)

    readers = [threading.Thread(target=read) for _ in range(3)]
    for r in readers:
        r.start()
    try:
        got = run(t, frames)
    finally:
        done.set()
        for r in readers:
            r.join()
    assert not errors
    assert all(results_equal(a, b) for a, b in zip(got, expected))
    assert tracks_equal(t.tracks(), reference.tracks())


# --- documentation --------------------------------------------------------------------------------

def test_the_docstrings_are_there():
    assert "Parameters" in Tracker.__doc__ and "n_init" in Tracker.__doc__
    assert "Releases the GIL" in Tracker.step.__doc__ and "Raises" in Tracker.step.__doc__
    for name in ("tracks", "copy", "state_text", "from_state_text", "presets"):
        assert getattr(Tracker, name).__doc__
    assert "x, y, w, h" in agrimot.TrackArrays.__doc__
    assert "detection_track_ids" in agrimot.FrameResult.__doc__
    assert Tracker.__module__ == "agrimot" and repr(Tracker()).startswith("agrimot.Tracker(")
