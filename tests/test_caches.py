"""The caches never serve something stale, a damaged cache file is ignored, and both stay within bounds."""

from __future__ import annotations

import numpy as np
import pytest

from conftest import SUBMISSIONS, edited_phong
from shadergrade.assignment import load_assignment
from shadergrade.cache import frames as refcache
from shadergrade.frame import Frame
from shadergrade.grading.compare import match_fractions
from shadergrade.grading.session import Session
from shadergrade.grading.store import footprint
from shadergrade.grading.worker import grade_inline
from shadergrade.submission import load_submission


def test_an_edited_scene_is_validated_again(tmp_path, monkeypatch):
    monkeypatch.setenv("SHADERGRADE_CACHE", str(tmp_path / "cache"))
    folder = edited_phong(tmp_path / "phong")
    assert load_assignment(folder).scenes[0].points == 10
    assert list((tmp_path / "cache" / "assignments").glob("*.json"))
    scene = folder / "scenes" / "01-sphere-front.yaml"
    scene.write_text(scene.read_text().replace("points: 10", "points: 12.5"))
    assert load_assignment(folder).scenes[0].points == 12.5


def test_the_shader_file_names_are_told_before_the_scenes_are_validated(tmp_path, monkeypatch):
    """`files_known` (grade sends the student's program ahead with them): told once, with the
    names the assignment ends up with, before any scene is loaded; not at all when the validated
    assignment comes from the cache (Worker.grade sends it then)."""
    import shadergrade.assignment as assignment_module

    monkeypatch.setenv("SHADERGRADE_CACHE", str(tmp_path / "cache"))
    folder = edited_phong(tmp_path / "phong")
    told: list[object] = []
    load_scene = assignment_module.load_scene
    monkeypatch.setattr(assignment_module, "load_scene", lambda *a, **k: (told.append("scene"), load_scene(*a, **k))[1])
    a = load_assignment(folder, files_known=told.append)
    assert told[0] == a.spec.files and told[1:] == ["scene"] * len(a.scenes)
    told.clear()
    assert load_assignment(folder, files_known=told.append).spec.files == a.spec.files and told == []


def test_reference_frames_are_reused_and_a_damaged_file_is_rendered_again(session, tmp_path, monkeypatch):
    monkeypatch.setenv("SHADERGRADE_CACHE", str(tmp_path / "cache"))
    a = load_assignment("phong")
    sub = load_submission(SUBMISSIONS / "correct_gl120", a.spec.files)
    first, _ = grade_inline(a, sub, session=Session(session.gl))
    files = sorted((tmp_path / "cache" / "references").glob("*.frame"))
    assert len(files) == 4 * len(a.scenes)  # full render + three terms, default variant
    for f in files[:5]:
        f.write_bytes(b"garbage")
    again, _ = grade_inline(a, sub, session=Session(session.gl))
    assert first.score == again.score == 1.0
    assert refcache.load(files[0].stem) is not None  # rewritten


def test_cache_off_writes_nothing(session, tmp_path, monkeypatch):
    monkeypatch.setenv("SHADERGRADE_CACHE", "off")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    a = load_assignment("gouraud-diffuse")
    sub = load_submission(SUBMISSIONS / "lecture_gouraud_diffuse", a.spec.files)
    result, _ = grade_inline(a, sub, session=Session(session.gl))
    assert result.score == 1.0
    assert not any(tmp_path.iterdir())


def test_a_worker_renders_each_reference_once_for_all_the_students_it_grades(session, tmp_path, monkeypatch):
    # every reference, variant and mistake frame that gets rendered is stored right after: counting
    # the stores counts the renders
    from shadergrade.grading.worker import Worker

    monkeypatch.setenv("SHADERGRADE_CACHE", str(tmp_path / "cache"))
    stored: list[str] = []
    real_store = refcache.store
    monkeypatch.setattr(refcache, "store", lambda key, frame: (stored.append(key), real_store(key, frame)))
    a = load_assignment("phong")
    buggy = load_submission(SUBMISSIONS / "blinn_instead_of_phong", a.spec.files)
    correct = load_submission(SUBMISSIONS / "correct_gl120", a.spec.files)
    with Worker().start() as worker:
        first, _ = worker.grade(a, buggy)
        after_first = len(stored)
        assert after_first > 4 * len(a.scenes)  # the references, their terms, and the mistakes it was compared with
        for _ in range(3):
            again, _ = worker.grade(a, buggy)
            assert again.score == first.score
        worker.grade(a, correct)
        assert len(stored) == after_first  # nothing rendered again for later students
        assert len(set(stored)) == len(stored)
    with Worker().start() as fresh:  # a new process (another batch worker, the next run): from disk
        assert fresh.grade(a, buggy)[0].score == first.score
    assert len(stored) == after_first


def test_the_fitted_values_renders_are_stored_and_a_student_running_again_gets_them_from_disk(
        session, tmp_path, monkeypatch):
    from shadergrade.grading.worker import Worker

    monkeypatch.setenv("SHADERGRADE_CACHE", str(tmp_path / "cache"))
    stored: list[str] = []
    real_store = refcache.store
    monkeypatch.setattr(refcache, "store", lambda key, frame: (stored.append(key), real_store(key, frame)))
    a = load_assignment("phong")
    fixed = load_submission(SUBMISSIONS / "shininess_ignored", a.spec.files)  # an exponent hard-coded
    with Worker().start() as worker:
        first, _ = worker.grade(a, fixed)
    fitted = [d for c in first.cases for d in c.diagnosis if d.mistake == "shininess-ignored"]
    assert fitted and any(d.fit is not None and d.fit.kind == "fixed-value" for d in fitted)
    candidates = [k for k in stored if len(k.split("-")) == 3]  # base-pass-digest of the values replaced
    assert len(candidates) > len(a.scenes) and len(set(stored)) == len(stored)
    before = len(stored)
    with Worker().start() as again:  # the student runs the grader again: a new process
        second, _ = again.grade(a, fixed)
    assert [c.diagnosis for c in second.cases] == [c.diagnosis for c in first.cases]
    assert second.score == first.score and len(stored) == before  # nothing rendered again


def test_a_failing_student_running_again_reads_only_the_frames_their_sketches_cannot_tell_apart(
        session, tmp_path, monkeypatch):
    """The mistakes' and fitting values' frames of a failing case are asked for together; the next
    grade reads their sketches first, and only the frames that might clear diagnosis's bar. The
    result is the same as when every frame is read (the sketches deleted) and as the first grade's."""
    from shadergrade.grading.worker import Worker

    monkeypatch.setenv("SHADERGRADE_CACHE", str(tmp_path / "cache"))
    loaded: list[str] = []
    real_load = refcache.load
    monkeypatch.setattr(refcache, "load", lambda key: (loaded.append(key), real_load(key))[1])
    a = load_assignment("phong")
    fixed = load_submission(SUBMISSIONS / "shininess_ignored", a.spec.files)  # mistakes and fitting values
    runs = []
    for sketches in ("made", "read", "deleted"):
        if sketches == "deleted":
            for p in (tmp_path / "cache" / "references").glob("*.sketches"):
                p.unlink()
        loaded.clear()
        with Worker().start() as worker:  # a new process each time: nothing held in memory
            runs.append((worker.grade(a, fixed)[0], len(loaded)))
        if sketches == "made":
            assert len(list((tmp_path / "cache" / "references").glob("*.sketches"))) >= len(a.scenes)
    (first, _), (second, with_sketches), (third, without) = runs
    assert any(c.diagnosis for c in first.cases)
    for r in (second, third):
        assert [(c.points, c.why, c.details, c.diagnosis) for c in r.cases] == \
            [(c.points, c.why, c.details, c.diagnosis) for c in first.cases]
    # the exponents near the scene's light the same pixels as the student's: those are read
    assert 0 < with_sketches < 0.85 * without, (with_sketches, without)


@pytest.mark.parametrize("case", ["empty", "partly", "all", "a-column", "stray-pixel", "nan"])
def test_a_frame_comes_back_from_disk_exactly_though_stored_cropped_to_its_box(case, tmp_path, monkeypatch):
    monkeypatch.setenv("SHADERGRADE_CACHE", str(tmp_path))
    rng = np.random.default_rng(1)
    h, w = 64, 80
    covered = np.zeros((h, w), bool)
    if case == "partly":
        covered[10:30, 5:70] = rng.uniform(size=(20, 65)) > 0.3
    elif case == "all":
        covered[:] = True
    elif case != "empty":
        covered[:, 3:9] = True
    rgb = np.where(covered[..., None], rng.uniform(-0.1, 1.2, (h, w, 3)), 0.25).astype(np.float32)
    if case == "stray-pixel":  # off the box but not the clear colour: the file keeps the whole frame
        rgb[0, 70] = (0.9, 0.9, 0.9)
    if case == "nan":
        rgb[5, 4] = np.nan
    frame = Frame.from_rgb(rgb, covered)
    refcache.store("k", frame)
    back = refcache.load("k")
    assert back is not None
    assert back._known.box_known == (case != "stray-pixel")  # told by the file, or worked out when asked
    # matched against (diagnosis), it is read in its crop and never made whole; the student's box
    # starts elsewhere, so that the crop's place in it counts
    seen = np.zeros((h, w), bool)
    seen[2:h - 3, 1:w - 2] = True
    student = Frame.from_rgb(np.where(covered[..., None], rgb, 0.3).astype(np.float32), seen)
    fractions = match_fractions(student, [back], nan_matches_nan=True)
    assert fractions == match_fractions(student, [frame], nan_matches_nan=True)
    top, bottom, left, right = frame.box or (0, 0, 0, 0)
    assert (back.planes_in(top, bottom, left, right) == frame.planes[:, top:bottom, left:right]).all()
    assert back._known.planes is None and footprint(back) >= 3 * (bottom - top) * (right - left)  # the crop counts
    assert (back.planes_in(0, h, 0, w) == frame.planes).all()  # beyond the crop: made whole
    back.planes  # noqa: B018  # once whole, the crop is let go (the store counts it no more)
    assert back._known.window is None
    for a, b in ((back.planes, frame.planes), (back.covered, frame.covered), (back.nonfinite, frame.nonfinite),
                 (back.valid, frame.valid)):
        assert a.shape == b.shape and a.dtype == b.dtype and (a == b).all()
    assert back.box == frame.box
    size = (refcache.cache_dir() / "k.frame").stat().st_size
    whole = 3 * h * w + h * w // 8  # 8-bit planes and the coverage as bits
    assert size < whole if case in ("empty", "partly", "a-column", "nan") else size > whole
    if case in ("all", "stray-pixel"):  # no NaNs: no NaN mask; the header, key and signature are small
        assert size < whole + 200


def test_a_frame_read_is_marked_used_unless_that_was_done_lately(tmp_path, monkeypatch):
    # a grade reads ~200 frames: marking each (a metadata write) only when its time is old keeps
    # the least-recently-used order the pruning needs, to within refcache._TOUCH_S
    import os
    import time

    monkeypatch.setenv("SHADERGRADE_CACHE", str(tmp_path))
    refcache.store("k", Frame.from_planes(np.zeros((3, 8, 8), np.uint8), np.ones((8, 8), bool)))
    path = refcache.cache_dir() / "k.frame"
    for age, touched in ((60, False), (refcache._TOUCH_S + 60, True)):
        then = time.time() - age
        os.utime(path, (then, then))
        assert refcache.load("k") is not None
        assert (path.stat().st_mtime > then + 1) == touched


def test_the_disk_cache_is_pruned_least_recently_used_first(tmp_path, monkeypatch):
    import os

    monkeypatch.setenv("SHADERGRADE_CACHE", str(tmp_path))
    folder = refcache.cache_dir()
    frame = Frame.from_planes(np.zeros((3, 64, 64), np.uint8), np.ones((64, 64), bool), np.zeros((64, 64), bool))
    for i in range(10):
        refcache.store(f"k{i}", frame)
        os.utime(folder / f"k{i}.frame", (1000 + i, 1000 + i))  # stored one after another, long ago
    (folder / "left-over.tmp").write_bytes(b"x")
    os.utime(folder / "left-over.tmp", (1000, 1000))  # an interrupted write
    assert refcache.load("k0") is not None  # a hit: now the most recently used
    size = (folder / "k0.frame").stat().st_size
    refcache.prune(folder, 6 * size, ".frame")
    assert sorted(p.name for p in folder.iterdir()) == ["k0.frame", "k7.frame", "k8.frame", "k9.frame"]
    refcache.prune(folder, 6 * size, ".frame")  # below the limit: nothing more goes
    assert len(list(folder.iterdir())) == 4
    refcache.store_sketches("s", [None] * 3)  # the sketches files count, and go, as frames do
    os.utime(folder / "s.sketches", (900, 900))
    refcache.prune(folder, 4 * size, (".frame", ".sketches"))
    assert sorted(p.name for p in folder.iterdir()) == ["k0.frame", "k8.frame", "k9.frame"]


def _sketched_frames() -> list[Frame]:
    rng = np.random.default_rng(2)
    covered = np.zeros((70, 90), bool)
    covered[12:61, 7:83] = rng.uniform(size=(49, 76)) > 0.1
    rgb = rng.uniform(0, 1, (70, 90, 3)).astype(np.float32)
    nan = rgb.copy()
    nan[20, 20] = np.nan
    return [Frame.from_rgb(rgb, covered), Frame.from_rgb(nan, covered), Frame.from_rgb(rgb, np.zeros((70, 90), bool))]


def test_sketches_come_back_from_disk_and_a_damaged_or_foreign_file_is_never_read(tmp_path, monkeypatch):
    """The sketches of a request, in its order: a frame with NaN has none, one covering nothing an
    empty one. A file for another number of frames, a flipped byte, a cut file, or a signed body
    that is no set of sketches (its counts do not add up, a box beyond the frame's side) reads as
    none: the frames are then read whole, as before there were sketches."""
    from shadergrade.cache.store import MAGIC, seal
    from shadergrade.frame import Sketch

    monkeypatch.setenv("SHADERGRADE_CACHE", str(tmp_path))
    sketches = [Sketch.of(f) for f in _sketched_frames()]
    assert sketches[1] is None and sketches[2] is not None and sketches[2].box is None
    refcache.store_sketches("s", sketches)
    back = refcache.load_sketches("s", 3)
    assert back is not None and back[1] is None and back[2].box is None and back[2].covered_count == 0
    a, b = sketches[0], back[0]
    assert (a.box, a.covered_count, a.origin) == (b.box, b.covered_count, b.origin)
    assert all(np.array_equal(x, y) for x, y in ((a.counts, b.counts), (a.lo, b.lo), (a.hi, b.hi)))
    assert refcache.load_sketches("s", 2) is None and refcache.load_sketches("other", 3) is None
    path = refcache.cache_dir() / "s.sketches"
    good = path.read_bytes()
    for bad in (good[:-40] + bytes([good[-40] ^ 1]) + good[-39:], good[: len(good) // 2], b""):
        path.write_bytes(bad)
        assert refcache.load_sketches("s", 3) is None
    body = good[len(MAGIC) + 64:-32]
    head = np.frombuffer(body, "<u4", 11).copy()
    for field, value in ((6, head[6] + 1), (3, 5000), (2, head[2] + 16)):  # count, bottom, top
        forged = head.copy()
        forged[field] = value
        path.write_bytes(seal("s", forged.tobytes() + body[44:]))
        assert refcache.load_sketches("s", 3) is None, field
    path.write_bytes(seal("s", body))
    assert refcache.load_sketches("s", 3) is not None  # signed by this user's key and whole: read


@pytest.mark.parametrize("disk", ["cache", "off"])
def test_a_renderer_keeps_at_most_its_budget_of_frames_and_grades_the_same(session, tmp_path, monkeypatch, disk):
    from shadergrade.grading.store import ReferenceStore, footprint

    monkeypatch.setenv("SHADERGRADE_CACHE", str(tmp_path / "cache") if disk == "cache" else "off")
    a = load_assignment("phong")
    subs = [load_submission(SUBMISSIONS / name, a.spec.files) for name in ("blinn_instead_of_phong", "correct_gl120")]
    big = Session(session.gl)
    unbounded = [grade_inline(a, s, session=big)[0] for s in subs]
    w, h = a.scenes[0].size  # every phong scene is 256 x 256
    frame_bytes = footprint(Frame.from_planes(np.zeros((3, h, w), np.uint8), *np.zeros((2, h, w), bool)))
    assert frame_bytes == 5 * h * w  # planes, coverage, its own NaN mask
    assert footprint(Frame.from_planes(np.zeros((3, h, w), np.uint8), np.zeros((h, w), bool))) == 4 * h * w  # shared
    small = Session(session.gl, store=ReferenceStore(max_bytes=6 * frame_bytes))
    bounded = [grade_inline(a, s, session=small)[0] for s in subs]
    # a frame holds 1 byte a pixel at least (its coverage; one read from disk, only its crop besides)
    assert small.store.nbytes <= 6 * frame_bytes and len(small.store.frames) <= 6 * 5
    assert len(big.store.frames) > 3 * len(small.store.frames)
    for x, y in zip(unbounded, bounded, strict=True):
        assert [(c.points, c.match_fraction, c.why, c.details, c.diagnosis) for c in x.cases] == \
            [(c.points, c.match_fraction, c.why, c.details, c.diagnosis) for c in y.cases]
