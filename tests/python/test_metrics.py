"""agrimot.evaluate_mot and the counting errors, against TrackEval's values, agrimot-eval's output
and hand calculations."""

import json
import math
import os
import pathlib
import subprocess

import numpy as np
import pytest
from numpy.lib.stride_tricks import as_strided

import agrimot

DATA = pathlib.Path(
    os.environ.get("AGRIMOT_TEST_DATA_DIR", pathlib.Path(__file__).parents[1] / "data")
)
MOT = DATA / "mot-real"
SEQUENCES = ("TUD-Campus", "TUD-Stadtmitte")


def files(seq):
    return MOT / seq / "gt.txt", MOT / seq / "tracker.txt"


# TrackEval on the MOT15 sequences of tests/data/mot-real (no preprocessing), as in
# tests/eval/mot_real_test.cpp: the TUD-Campus values of the first block are those published with
# the task, to 9 digits; the others were produced by TrackEval's metric code on the same files.
TUD_CAMPUS_PUBLISHED = {
    "HOTA": 0.391397438,
    "DetA": 0.418047030,
    "AssA": 0.369120681,
    "LocA": 0.770052227,
    "MOTA": 0.526462396,
    "MOTP": 0.722798915,
    "IDF1": 0.557659208,
}
TUD_CAMPUS = {
    "DetRe": 0.4415774813077262,
    "DetPr": 0.7140825035561879,
    "AssRe": 0.38322491394349667,
    "AssPr": 0.754049776587294,
    "HOTA(0)": 0.549351167667314,
    "LocA(0)": 0.7028031039882366,
    "OWTA": 0.4033946608922166,
    "MODA": 0.5459610027855153,
    "IDSW": 7,
    "FP": 13,
    "FN": 150,
    "MT": 1,
    "PT": 6,
    "ML": 1,
    "Frag": 7,
    "IDTP": 162,
    "IDFP": 60,
    "IDFN": 197,
}
TUD_STADTMITTE = {
    "HOTA": 0.3978490169927877,
    "DetA": 0.3922675723693166,
    "AssA": 0.4088407518112996,
    "LocA": 0.737521177178062,
    "OWTA": 0.40971145901913486,
    "MOTA": 0.5640138408304498,
    "MOTP": 0.6540957044559912,
    "IDF1": 0.6446194225721785,
    "FP": 45,
    "FN": 452,
    "IDSW": 7,
    "MT": 5,
    "PT": 4,
    "ML": 1,
    "Frag": 6,
    "IDTP": 614,
    "IDFP": 135,
    "IDFN": 542,
}
TUD_COMBINED = {
    "HOTA": 0.3999570912884786,
    "LocA": 0.7324802580659768,
    "MOTP": 0.6698229455064297,
    "IDSW": 14,
}

KEYS = [
    "HOTA", "DetA", "AssA", "LocA", "DetRe", "DetPr", "AssRe", "AssPr", "HOTA(0)", "LocA(0)",
    "OWTA", "MOTA", "MOTP", "MODA", "IDSW", "FP", "FN", "MT", "PT", "ML", "Frag", "IDF1", "IDP",
    "IDR", "IDTP", "IDFP", "IDFN", "HOTA_alpha", "DetA_alpha", "AssA_alpha",
]


def check(metrics, expected, margin):
    for key, value in expected.items():
        if isinstance(value, int):
            assert metrics[key] == value, key
            assert isinstance(metrics[key], int), key
        else:
            assert metrics[key] == pytest.approx(value, abs=margin), key


def test_tud_campus_agrees_with_trackeval():
    m = agrimot.evaluate_mot(*files("TUD-Campus"))
    assert list(m) == KEYS
    check(m, TUD_CAMPUS_PUBLISHED, 5e-10)
    check(m, TUD_CAMPUS, 1e-12)
    assert len(m["HOTA_alpha"]) == 19
    assert m["HOTA"] == pytest.approx(np.mean(m["HOTA_alpha"]), abs=1e-15)


def test_tud_stadtmitte_agrees_with_trackeval():
    check(agrimot.evaluate_mot(*files("TUD-Stadtmitte")), TUD_STADTMITTE, 1e-12)


def test_the_combined_tud_sequences_agree_with_trackeval():
    out = agrimot.evaluate_mot_sequences({s: files(s) for s in SEQUENCES})
    assert list(out["sequences"]) == list(SEQUENCES)
    both = out["combined"]
    check(both, TUD_COMBINED, 1e-12)
    # CLEAR and identity from the summed integer counts (TP = 209 and 704).
    assert both["MOTA"] == pytest.approx((209 + 704 - 13 - 45 - 7 - 7) / (209 + 704 + 150 + 452),
                                         abs=1e-15)
    assert both["IDF1"] == pytest.approx(776 / (776 + 0.5 * (60 + 135) + 0.5 * (197 + 542)),
                                         abs=1e-15)
    # ... and not the mean of the two sequences' HOTA.
    mean = (out["sequences"]["TUD-Campus"]["HOTA"] + out["sequences"]["TUD-Stadtmitte"]["HOTA"]) / 2
    assert abs(both["HOTA"] - mean) > 1e-4
    as_list = agrimot.evaluate_mot_sequences([files(s) for s in SEQUENCES])
    assert list(as_list["sequences"]) == ["0", "1"]
    assert as_list["combined"] == both


def test_files_paths_and_arrays_give_the_same_metrics():
    gt, tracker = files("TUD-Stadtmitte")
    ref = agrimot.evaluate_mot(gt, tracker)
    assert agrimot.evaluate_mot(str(gt), str(tracker)) == ref
    assert agrimot.evaluate_mot(os.fsencode(gt), os.fsencode(tracker)) == ref
    g = np.loadtxt(gt, delimiter=",")
    t = np.loadtxt(tracker, delimiter=",")
    assert g.shape[1] == 10
    assert agrimot.evaluate_mot(g, t) == ref
    assert agrimot.evaluate_mot(g[:, :6], t[:, :7]) == ref
    assert agrimot.evaluate_mot(np.asfortranarray(g), t.astype(np.float64)) == ref
    wide = np.zeros((len(t), 20))
    wide[:, ::2] = t
    assert agrimot.evaluate_mot(g, wide[:, ::2]) == ref
    assert agrimot.evaluate_mot(g.tolist(), t) == ref
    # Row order does not matter within a file.
    assert agrimot.evaluate_mot(g[::-1], t[::-1]) == ref
    # A file against an array.
    assert agrimot.evaluate_mot(gt, t) == ref


def eval_exe():
    exe = os.environ.get("AGRIMOT_EVAL_EXE")
    if not exe:
        pytest.skip("AGRIMOT_EVAL_EXE is not set (the examples are not built)")
    return exe


def test_evaluate_mot_equals_agrimot_eval_on_the_same_files():
    exe = eval_exe()
    for seq in SEQUENCES:
        gt, tracker = files(seq)
        out = subprocess.run([exe, "--gt", str(gt), "--tracker", str(tracker)], check=True,
                             capture_output=True, text=True).stdout
        tool = json.loads(out)
        assert tool["sequences"][seq] == agrimot.evaluate_mot(gt, tracker)
    out = subprocess.run([exe, "--gt-dir", str(MOT), "--tracker-dir", str(MOT)], check=True,
                         capture_output=True, text=True).stdout
    tool = json.loads(out)
    ours = agrimot.evaluate_mot_sequences({s: files(s) for s in SEQUENCES})
    assert tool == ours


def rows(*boxes):
    """MOT rows from (frame, id, x, y, w, h) tuples."""
    return np.array(boxes, float).reshape(-1, 6)


def test_a_hand_worked_id_switch():
    # One object over three frames; the tracker follows it exactly but changes its id once.
    gt = rows((1, 1, 0, 0, 10, 10), (2, 1, 5, 0, 10, 10), (3, 1, 10, 0, 10, 10))
    tr = rows((1, 5, 0, 0, 10, 10), (2, 5, 5, 0, 10, 10), (3, 6, 10, 0, 10, 10))
    m = agrimot.evaluate_mot(gt, tr)
    assert (m["IDSW"], m["FP"], m["FN"]) == (1, 0, 0)
    assert m["MOTA"] == pytest.approx(1 - 1 / 3, abs=1e-15)
    assert m["MOTP"] == pytest.approx(1, abs=1e-15)
    # Identity: gt 1 is best matched to track 5 for 2 frames.
    assert (m["IDTP"], m["IDFP"], m["IDFN"]) == (2, 1, 1)
    assert m["IDF1"] == pytest.approx(4 / 6, abs=1e-15)
    # HOTA: every box a TP at every alpha (IoU 1): DetA = 1; AssA averages A = TPA / (TPA + FNA
    # + FPA) over the TPs: 2/3 for the two (1, 5) matches, 1/3 for the (1, 6) one.
    assert m["DetA"] == pytest.approx(1, abs=1e-15)
    assert m["AssA"] == pytest.approx((2 * 2 / 3 + 1 / 3) / 3, abs=1e-15)
    assert m["HOTA"] == pytest.approx(math.sqrt(5 / 9), abs=1e-15)
    assert m["LocA"] == pytest.approx(1, abs=1e-15)
    assert (m["MT"], m["PT"], m["ML"]) == (1, 0, 0)


def test_empty_output_and_ignored_ground_truth():
    gt = rows((1, 1, 0, 0, 10, 10), (2, 1, 0, 0, 10, 10), (2, 2, 50, 50, 10, 10))
    m = agrimot.evaluate_mot(gt, np.zeros((0, 6)))
    assert (m["FN"], m["FP"], m["IDSW"]) == (3, 0, 0)
    assert m["MOTA"] == 0 and m["DetA"] == 0 and m["IDF1"] == 0
    # A gt row with conf 0 is not evaluated: the tracker box on it is a false positive.
    marked = np.column_stack([gt, [1, 1, 0]])
    tr = rows((2, 7, 50, 50, 10, 10))
    m = agrimot.evaluate_mot(marked, tr)
    assert (m["FN"], m["FP"]) == (2, 1)
    # Frames neither side uses change nothing (agrimot-eval renumbers them away).
    far = gt.copy()
    far[:, 0] *= 1000
    tr_far = tr.copy()
    tr_far[:, 0] *= 1000
    assert agrimot.evaluate_mot(far, tr_far) == agrimot.evaluate_mot(gt, tr)
    both_empty = agrimot.evaluate_mot(np.zeros((0, 6)), np.zeros((0, 10)))
    assert both_empty["FP"] == 0 and both_empty["FN"] == 0


def test_bad_mot_input_raises():
    gt = rows((1, 1, 0, 0, 10, 10))
    for bad in (np.zeros((3, 5)), np.zeros((3, 11)), np.zeros(6), rows((0, 1, 0, 0, 1, 1)),
                rows((1.5, 1, 0, 0, 1, 1)), rows((1, 1.5, 0, 0, 1, 1)),
                rows((1, 1, 0, 0, -1, 1)), rows((1, 1, np.nan, 0, 1, 1)),
                rows((1, 1, 0, np.inf, 1, 1)), rows((1, 1, 0, 0, 1, 1), (1, 1, 5, 5, 1, 1)),
                rows((2.0**60, 1, 0, 0, 1, 1))):
        with pytest.raises(agrimot.InvalidArgument):
            agrimot.evaluate_mot(gt, bad)
        with pytest.raises(agrimot.InvalidArgument):
            agrimot.evaluate_mot(bad, gt)
    twice = rows((1, 1, 0, 0, 1, 1), (1, 2, 0, 0, 1, 1), (1, 1, 5, 5, 1, 1))
    with pytest.raises(agrimot.InvalidArgument,
                       match=r"tracker row 2: id 1 appears twice in frame 1 \(first in row 0\)"):
        agrimot.evaluate_mot(gt, twice)
    with pytest.raises(TypeError):
        agrimot.evaluate_mot(gt, gt.astype(complex))
    with pytest.raises(TypeError):
        agrimot.evaluate_mot(gt, None)
    huge = as_strided(np.ones(1), shape=(2**40, 6), strides=(0, 0))
    with pytest.raises(agrimot.InvalidArgument, match="limit"):
        agrimot.evaluate_mot(gt, huge)
    # Frames beyond FrameBoxes' 2^24 are fine after renumbering, but not for per-frame counts.
    late = rows((2**30, 1, 0, 0, 10, 10))
    assert agrimot.evaluate_mot(late, late)["MOTA"] == 1
    with pytest.raises(agrimot.InvalidArgument):
        agrimot.seen_object_counts(late)


def test_bad_files_raise_parse_errors_naming_them(tmp_path):
    missing = tmp_path / "missing.txt"
    with pytest.raises(agrimot.ParseError, match="missing.txt"):
        agrimot.evaluate_mot(missing, missing)
    bad = tmp_path / "bad.txt"
    bad.write_text("1,1,0,0,10,10\n2,1,0,0,ten,10\n")
    with pytest.raises(agrimot.ParseError, match=r"bad.txt:2"):
        agrimot.evaluate_mot(bad, files("TUD-Campus")[1])
    twice = tmp_path / "twice.txt"
    twice.write_text("1,1,0,0,10,10\n1,1,5,5,10,10\n")
    with pytest.raises(agrimot.ParseError, match="twice"):
        agrimot.evaluate_mot(twice, twice)
    for sequences, error in (({}, agrimot.InvalidArgument), ([files("TUD-Campus")[0]], TypeError),
                             ("TUD", TypeError), ({"a": (1, 2, 3)}, TypeError)):
        with pytest.raises(error):
            agrimot.evaluate_mot_sequences(sequences)


def test_count_errors_by_hand():
    # A = 10, 20, 0, 5 and P = 8, 25, 3, 5: relative errors 0.2, -0.25, (none: A = 0), 0.
    e = agrimot.count_errors([10, 20, 0, 5], np.array([8, 25, 3, 5], np.int32))
    assert e["frames"] == 3
    assert e["MPE"] == pytest.approx(100 * (0.2 - 0.25 + 0) / 3, abs=1e-12)
    assert e["MAPE"] == pytest.approx(100 * (0.2 + 0.25 + 0) / 3, abs=1e-12)
    assert e["MPE"] > -2 and e["MAPE"] == pytest.approx(15.0)
    under = agrimot.count_errors([4], [3])
    assert under["MPE"] == pytest.approx(25.0) and under["MAPE"] == pytest.approx(25.0)
    none = agrimot.count_errors([0, 0], [1, 2])
    assert none["frames"] == 0 and math.isnan(none["MPE"]) and math.isnan(none["MAPE"])
    assert agrimot.count_errors([], [])["frames"] == 0
    assert agrimot.count_errors(np.array([3], np.uint64), [True])["MAPE"] == pytest.approx(
        200 / 3)


def test_count_errors_rejects_bad_counts():
    for actual, predicted in (([1, 2], [1]), ([-1], [1]), ([1], [-1]), ([[1]], [[1]]),
                              ([2**40], [1]), (np.array([2**63], np.uint64), [1]),
                              ([1.5], [1]), ([np.nan], [1]), ([1e300], [1])):
        with pytest.raises(agrimot.InvalidArgument):
            agrimot.count_errors(actual, predicted)
    with pytest.raises(TypeError):
        agrimot.count_errors(["a"], [1])
    with pytest.raises(TypeError):
        agrimot.count_errors([1j], [1])
    # Counts kept as floats are read as the integers they are.
    as_floats = agrimot.count_errors([4.0], np.array([3.0], np.float32))
    assert as_floats == agrimot.count_errors([4], [3])


def test_seen_object_counts_by_hand():
    gt = rows((1, 1, 0, 0, 1, 1), (2, 1, 0, 0, 1, 1), (2, 2, 5, 5, 1, 1), (4, 3, 0, 0, 1, 1),
              (5, 2, 0, 0, 1, 1))
    counts = agrimot.seen_object_counts(gt)
    np.testing.assert_array_equal(counts, [1, 2, 2, 3, 3])
    assert counts.dtype == np.int64
    marked = np.column_stack([gt, [1, 1, 1, 0, 1]])  # id 3 is not evaluated
    np.testing.assert_array_equal(agrimot.seen_object_counts(marked), [1, 2, 2, 2, 2])
    campus = agrimot.seen_object_counts(files("TUD-Campus")[0])
    g = np.loadtxt(files("TUD-Campus")[0], delimiter=",")
    expected = [len(np.unique(g[g[:, 0] <= t, 1])) for t in range(1, int(g[:, 0].max()) + 1)]
    np.testing.assert_array_equal(campus, expected)
    # Used as the paper uses it: the confirmed count per frame against the seen count.
    e = agrimot.count_errors(counts, [1, 1, 2, 3, 3])
    assert e["MPE"] == pytest.approx(100 * (0 + 0.5 + 0 + 0 + 0) / 5)


def test_metrics_are_documented():
    for f in (agrimot.evaluate_mot, agrimot.evaluate_mot_sequences, agrimot.count_errors,
              agrimot.seen_object_counts):
        assert "Parameters" in f.__doc__ and "Returns" in f.__doc__ and "Raises" in f.__doc__
    assert "Releases the GIL" in agrimot.evaluate_mot.__doc__
