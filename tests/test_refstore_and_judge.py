"""The reference store (one key for memory and disk) and the pure steps that judge a case's
frames (judge.py), on hand-made frames: no GL, no renders."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from shadergrade.assignment import load_assignment
from shadergrade.cache import frames as refcache
from shadergrade.cache import store as refcache_store
from shadergrade.contract import BindingPlan
from shadergrade.frame import Frame
from shadergrade.grading import judge
from shadergrade.grading import store as store_module
from shadergrade.grading.store import LIVE, MAX_ASIDE, ReferenceStore, RefKey, footprint
from shadergrade.reference import Variant, variants
from shadergrade.report.words import reason_words
from shadergrade.results import Status
from shadergrade.scene import CreditSpec

SIZE = 16
RULES = judge.Rules(tolerance=4.0, silhouette=True, credit=CreditSpec())


def disc(colour: tuple[int, int, int], *, radius: float = 6.0, noise: int = 0, seed: int = 0) -> Frame:
    """A disc of `colour` (give or take `noise`) on black."""
    y, x = np.mgrid[:SIZE, :SIZE]
    covered = (x - SIZE / 2 + 0.5) ** 2 + (y - SIZE / 2 + 0.5) ** 2 <= radius ** 2
    planes = np.zeros((3, SIZE, SIZE), np.int16)
    jitter = np.random.default_rng(seed).integers(-noise, noise + 1, (3, SIZE, SIZE)) if noise else 0
    planes[:] = (np.array(colour, np.int16)[:, None, None] + jitter) * covered
    return Frame.from_planes(np.clip(planes, 0, 255).astype(np.uint8), covered, np.zeros_like(covered))


class Ticket:
    """A render on its way: what the GL side's `submit_passes` returns."""

    def __init__(self, frames: list[Frame], generation: int = 0) -> None:
        self.frames, self.generation, self.waited = frames, generation, 0

    def result(self) -> list[Frame]:
        self.waited += 1
        return self.frames


@pytest.fixture()
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("SHADERGRADE_CACHE", str(tmp_path / "cache"))
    return tmp_path / "cache" / "references"


# -- the key ---------------------------------------------------------------------------------------

def test_one_key_says_what_renders_and_nothing_else():
    a = load_assignment("phong")
    scene = a.scenes[0]
    v = variants(a.spec)[0]
    retitled = dataclasses.replace(scene, title="another title", points=99, hidden=True)
    moved = dataclasses.replace(scene, size=(64, 64))
    key = RefKey.of(a, v, None, scene, "diffuse")
    assert RefKey.of(a, v, None, retitled, "diffuse") == key  # the words and points render nothing
    assert RefKey.of(a, v, None, moved, "diffuse") != key
    assert RefKey.of(a, v, None, scene, None) != key
    assert RefKey.of(a, v, a.mistakes[0], scene, "diffuse") != key
    assert key.render == RefKey.of(a, v, None, scene, None)  # a render's passes share one disk description
    assert key.program == RefKey.of(a, v) == RefKey.of(a, v, None, moved, "specular").program


# -- the store -------------------------------------------------------------------------------------

def keys(n: int) -> list[RefKey]:
    return [RefKey("phong", False, Variant(True, True, "inverse_transpose"), None, f"scene{i}") for i in range(n)]


def test_a_frame_is_rendered_once_kept_in_memory_and_read_from_disk_by_the_next_store(cache):
    described = []
    store = ReferenceStore()
    full, term = keys(1)[0], dataclasses.replace(keys(1)[0], term="diffuse")
    todo = store.missing([full, term], generation=0, disk_base=lambda: described.append(1) or "base")
    assert todo == [full, term] and described == [1]  # one description for the render's passes
    ticket = Ticket([disc((200, 10, 10)), disc((90, 0, 0))])
    store.expect(todo, ticket)
    assert store.missing([full, term], generation=0, disk_base=lambda: "base") == []  # on its way
    got = store.get(term)
    assert got is not None and got.planes[0].max() == 90
    assert store.get(term) is got and ticket.waited == 1  # from memory now
    assert sorted(p.name for p in cache.iterdir()) == ["base-diffuse.frame"]  # stored as it arrived
    assert store.get(full) is not None and len(list(cache.iterdir())) == 2

    fresh = ReferenceStore()  # another worker, the next run
    assert fresh.missing([full, term], generation=0, disk_base=lambda: "base") == []
    again = fresh.get(term)
    assert again is not None and np.array_equal(again.planes, got.planes)
    assert fresh.get(dataclasses.replace(full, term="specular")) is None  # nothing asked, nothing held


def test_memory_holds_at_most_its_budget_the_least_recently_used_dropped_once_unused_for_long(cache):
    frame = disc((100, 100, 100))
    store = ReferenceStore(max_bytes=3 * footprint(frame))
    k = keys(80)
    for key in k[:3]:
        store.keep(key, frame)
    assert store.get(k[0]) is frame  # used again: now the most recent
    store.keep(k[3], frame)  # all three used lately: k[3] is only held aside, for the gets that follow
    assert list(store.frames) == [k[1], k[2], k[0]] and store.get(k[3]) is frame and k[3] not in store.frames
    assert store.missing([k[3]], generation=0, disk_base=lambda: "b") == []  # nor read from disk again
    for _ in range(LIVE * 3):
        store.get(k[0])  # k[1] and k[2]: unused for long
    store.keep(k[4], frame)
    store.keep(k[5], frame)
    assert list(store.frames) == [k[0], k[4], k[5]] and store.nbytes == 3 * footprint(frame)
    assert store.get(k[1]) is None  # dropped: the Session asks `missing` again, which reads the disk
    for key in k[6:6 + MAX_ASIDE + 1]:
        for held in (k[0], k[4], k[5]):
            store.get(held)  # still used
        store.keep(key, frame)  # aside, each in its turn: only the last MAX_ASIDE stay there
    assert list(store.frames) == [k[0], k[4], k[5]]
    assert store.get(k[6]) is None and store.get(k[7]) is frame and store.get(k[6 + MAX_ASIDE]) is frame


def test_a_grade_that_reads_more_frames_than_memory_holds_reads_only_the_rest_from_disk_again(cache, monkeypatch):
    # a failing student's mistake and fitting frames, more than the budget holds, read in the same
    # order by each failing student: dropping the least recently used for each frame read would
    # drop the one the next student reads first, so that every frame came from disk each time
    held = 40
    n = held + MAX_ASIDE + 26  # more than memory holds and the frames held aside besides
    frames = [disc((100, 100, 100), seed=i) for i in range(n)]
    k = keys(n)
    writer = ReferenceStore()
    for key, frame in zip(k, frames, strict=True):
        writer.expect(writer.missing([key], generation=0, disk_base=lambda: "b"), Ticket([frame]))
        writer.get(key)  # and on disk
    reads = []
    real = store_module.refcache.load
    monkeypatch.setattr(store_module.refcache, "load", lambda key: reads.append(key) or real(key))
    loaded = store_module.refcache.load(writer.disk_key(k[0]))
    store = ReferenceStore(max_bytes=held * footprint(loaded))  # frames as loaded: the crop they were stored as
    per_student = []
    for _ in range(4):  # four failing students
        before = len(reads)
        for key in k:
            assert store.missing([key], generation=0, disk_base=lambda: "b") == []  # from disk or memory
            got = store.get(key)  # (its planes are not asked for: made whole, they would count more)
            assert got is not None and got.box == frames[k.index(key)].box
        per_student.append(len(reads) - before)
    assert store.nbytes <= store.max_bytes and list(store.frames) == k[:held]  # the first ones stay held
    assert per_student == [n, n - held, n - held, n - held]  # the old store's: n each time


def test_memory_counts_the_masks_a_frame_works_out_after_it_was_kept(cache):
    frames = [disc((100, 100, 100), seed=i) for i in range(4)]
    base = footprint(frames[0])
    assert base == 5 * SIZE * SIZE  # planes, coverage, NaN mask
    store = ReferenceStore(max_bytes=3 * base + base // 2)
    k = keys(4)
    for key, frame in zip(k[:3], frames, strict=False):
        store.keep(key, frame)
    assert len(store.frames) == 3 and store.nbytes == 3 * base
    for frame in frames[:3]:  # compare works these out later, once for every student
        assert frame.edge.any() and frame.brightest.any() and frame.valid.any()
    store.keep(k[3], frames[3])
    assert store.nbytes == sum(footprint(f) for f in store.frames.values()) <= store.max_bytes
    # the least recently used made room for the masks; the others, used lately, stay, and the new
    # frame is held aside for its use
    assert list(store.frames) == k[1:3] and store.get(k[3]) is frames[3]


def test_a_render_asked_of_a_replaced_server_is_asked_again(cache):
    store = ReferenceStore()
    [key] = keys(1)
    store.expect([key], Ticket([disc((1, 2, 3))], generation=1))
    assert store.missing([key], generation=1, disk_base=lambda: "b") == []
    assert store.missing([key], generation=2, disk_base=lambda: "b") == [key]  # the server was restarted
    assert key not in store.pending


def test_a_damaged_disk_frame_is_rendered_again(cache):
    [key] = keys(1)
    store = ReferenceStore()
    store.expect(store.missing([key], generation=0, disk_base=lambda: "b"), Ticket([disc((5, 5, 5))]))
    assert store.get(key) is not None
    (cache / "b-full.frame").write_bytes(b"not a frame")
    assert ReferenceStore().missing([key], generation=0, disk_base=lambda: "b") == [key]


def _colour_around_by_definition(frame: Frame) -> tuple[tuple[int, int, int, int], np.ndarray]:
    """What cache/frames.store keeps of a frame, as its docstring defines it: the covered box, or
    the whole frame when the pixels outside the box are not all one colour; and the colour of the
    first pixel outside the box, row by row (0 when there is none)."""
    h, w = frame.covered.shape
    top, bottom, left, right = frame.box or (0, 0, 0, 0)
    outside = np.ones((h, w), bool)
    outside[top:bottom, left:right] = False
    fill = np.zeros(3, np.uint8)
    if outside.any():
        fill = frame.planes[:, outside][:, 0]
        if not (frame.planes[:, outside] == fill[:, None]).all():
            return (0, h, 0, w), fill
    return (top, bottom, left, right), fill


@pytest.mark.parametrize("seed", range(48))
def test_a_stored_frame_keeps_its_box_and_the_colour_around_it_as_defined(cache, seed):
    # boxes at every border, the whole frame, nothing covered, a stray colour outside the box
    rng = np.random.default_rng(seed)
    h, w = int(rng.integers(4, 24)), int(rng.integers(4, 24))
    covered = np.zeros((h, w), bool)
    kind = seed % 8
    if kind == 1:
        covered[:] = True
    elif kind in (2, 3, 4):
        top, left = int(rng.integers(0, h)), int(rng.integers(0, w))
        covered[top:int(rng.integers(top + 1, h + 1)), left:int(rng.integers(left + 1, w + 1))] = True
    else:  # the box at the top: full width, at the top left corner, or down the right side
        covered[{5: np.s_[:h // 2], 6: np.s_[:h // 2, :w // 2], 7: np.s_[:, w // 2:]}.get(kind, np.s_[:0])] = True
    planes = rng.integers(0, 256, (3, h, w)).astype(np.uint8)
    planes[:, ~covered] = rng.integers(0, 256, (3, 1))
    if kind == 4 and (~covered).sum() > 1:
        ys, xs = np.nonzero(~covered)
        planes[:, ys[-1], xs[-1]] ^= 1  # one pixel of another colour
    frame = Frame.from_planes(planes, covered, np.zeros_like(covered))
    refcache.store("k", frame)
    body = np.frombuffer((cache / "k.frame").read_bytes(), np.uint8)
    header = np.frombuffer(body[len(refcache_store.MAGIC) + 64:][:28].tobytes(), "<u4")
    box, fill = _colour_around_by_definition(frame)
    assert tuple(int(x) for x in header[2:6]) == box
    assert bytes(body[len(refcache_store.MAGIC) + 64 + 28:][:3]) == fill.tobytes()
    back = refcache.load("k")
    assert back is not None and np.array_equal(back.planes, planes) and np.array_equal(back.covered, covered)


# -- the pure steps --------------------------------------------------------------------------------

def test_the_best_variant_wins_only_when_it_matches_more_and_ties_go_to_the_default():
    student = disc((180, 40, 40))
    default, other = disc((140, 40, 40)), disc((180, 40, 40))
    first = judge.compare_full(student, default, RULES)
    assert first.matched < first.pixels
    k, best = judge.best_variant(student, first, [default, other], RULES)
    assert k == 1 and best.matched == best.pixels
    k, best = judge.best_variant(student, first, [default, disc((140, 40, 40))], RULES)
    assert k == 0 and best is first


def test_terms_a_scene_does_not_light_are_not_held_against_the_student():
    dark = disc((0, 0, 0))
    lit, wrong = disc((120, 120, 120)), disc((60, 60, 60))
    terms = judge.term_results(("diffuse", "specular"), [wrong, wrong], [lit, dark], RULES)
    assert [(t.term, t.exercised, t.present, t.status) for t in terms] == \
        [("diffuse", True, True, Status.FAIL), ("specular", False, True, Status.PASS)]
    assert terms[1].credit == 1.0


def test_a_flat_render_with_something_unset_shows_no_lighting_and_no_mistake_is_suspected():
    a = load_assignment("phong")
    plan = BindingPlan(attributes=(), uniforms=())  # nothing bound, no vNormal
    flat, shaded = disc((50, 50, 50)), disc((120, 60, 60), noise=30)
    full = judge.compare_full(flat, shaded, RULES)
    terms = judge.term_results(("diffuse",), [flat], [shaded], RULES)
    credit, status = judge.verdict(full, terms, RULES)
    assert status is Status.FAIL and credit == 0.0
    unlit = judge.no_lighting(flat, shaded, status, terms, plan, RULES)
    assert unlit is not None and unlit.look is not None and unlit.look.kind == "flat"
    assert judge.suspects(a.mistakes, status, terms, unlit) == ()
    why, details = judge.explanation(full, terms, status, plan, RULES, unlit, places_with_matrices=True)
    assert why.kind == "unlit" and why.get("what").kind == "flat-colour"
    assert details[0].kind == "unlit-causes"
    assert judge.no_lighting(shaded, shaded, Status.PASS, terms, plan, RULES) is None


def test_a_render_that_is_a_known_mistakes_is_diagnosed_as_it():
    a = load_assignment("phong")
    ref, mistake = disc((150, 90, 30), noise=20, seed=1), disc((150, 90, 30), noise=20, seed=2)
    student = mistake
    full = judge.compare_full(student, ref, RULES)
    terms = judge.term_results(("diffuse",), [student], [ref], RULES)
    _, status = judge.verdict(full, terms, RULES)
    assert status is not Status.PASS
    suspected = judge.suspects(a.mistakes, status, terms, None)
    assert suspected
    found = judge.diagnosis(student, ref, suspected[:1], [mistake], terms, RULES)
    assert [(d.mistake, d.match_fraction) for d in found] == [(suspected[0].id, 1.0)]
    assert judge.diagnosis(student, ref, (), [], terms, RULES) == ()


def test_the_result_holds_what_its_json_holds():
    a = load_assignment("phong")
    scene = a.scenes[0]
    student, ref = disc((100, 100, 100), radius=6.0), disc((100, 100, 100), radius=6.3)
    full = judge.compare_full(student, ref, dataclasses.replace(RULES, silhouette=False))
    assert full.match_fraction == 112 / 120 != round(full.match_fraction, 6)
    why, _ = judge.explanation(full, (), Status.PARTIAL, BindingPlan((), ()), RULES, None, places_with_matrices=True)
    result = judge.case_result(scene, credit=1 / 3, status=Status.PARTIAL, full=full, variant=variants(a.spec)[0],
                               terms=(), why=why, details=(), found=(), elapsed_s=0.1234567891)
    assert result.match_fraction == round(full.match_fraction, 6)
    assert result.points == round(scene.points / 3, 4) and result.elapsed_s == 0.123457
    assert reason_words(result) == "93.3 % of pixels match (within 4/255)"


def test_a_nan_counts_against_every_term_render_it_shows_in():
    """0 x NaN is NaN, so one term's NaN shows in every term render: it is held against each of
    them. Leaving such pixels out would let a NaN earn what a wrong colour there does not, and a
    term check emptied by NaN earns nothing."""
    lit = disc((120, 120, 120))
    dark = disc((0, 0, 0))

    def poisoned(frame: Frame, rows: slice) -> Frame:
        nan = np.zeros_like(frame.nonfinite)
        nan[rows] = frame.covered[rows]
        return Frame.from_planes(np.where(nan, 0, frame.planes).astype(np.uint8), frame.covered, nan)

    terms3 = ("ambient", "diffuse", "specular")
    refs = [lit, lit, dark]  # ambient and diffuse light the disc; the specular term is dark there
    everywhere = [poisoned(lit, slice(0, 8)), poisoned(lit, slice(0, 8)), poisoned(dark, slice(0, 8))]
    terms = judge.term_results(terms3, everywhere, refs, RULES)
    assert [t.status for t in terms[:2]] == [Status.FAIL, Status.FAIL]
    assert terms[0].match_fraction == terms[1].match_fraction < 0.6
    assert terms[2].match_fraction == 0.0  # only the NaN pixels are in the dark term's set: none matches
    whole = [poisoned(f, slice(0, SIZE)) for f in (lit, lit, dark)]  # NaN everywhere: nothing left to match
    emptied = judge.term_results(terms3, whole, refs, RULES)
    assert [(t.exercised, t.credit) for t in emptied] == [(True, 0), (True, 0), (False, 1)]  # unlit: not counted
    black_top = Frame.from_planes(np.where(np.arange(SIZE)[:, None] < 8, 0, lit.planes).astype(np.uint8),
                                  lit.covered, lit.nonfinite)
    honest = judge.term_results(terms3, [black_top, lit, dark], refs, RULES)
    nan_instead = judge.term_results(terms3, [poisoned(lit, slice(0, 8)), lit, dark], refs, RULES)
    assert [t.credit for t in nan_instead] == [t.credit for t in honest]  # NaN earns no more than black


def test_term_renders_unlike_the_full_render_cap_the_case_at_the_full_renders_credit():
    lit, dim = disc((120, 120, 120)), disc((40, 40, 40))
    refs = [dim, dim, disc((0, 0, 0))]
    reference = disc((80, 80, 80))
    assert judge.unlike_terms(reference, refs, reference, refs, RULES) is None  # 40 + 40 + 0 = 80

    nan = np.zeros_like(dim.nonfinite)
    nan[:8] = dim.covered[:8]
    nan_terms = [Frame.from_planes(dim.planes.copy(), dim.covered, nan), dim, refs[2]]
    assert judge.unlike_terms(reference, nan_terms, reference, refs, RULES).kind == "nonfinite"
    holed = dim.covered.copy()
    holed[::2] = False
    cut = [Frame.from_planes(dim.planes.copy(), holed, np.zeros_like(holed)), dim, refs[2]]
    assert judge.unlike_terms(reference, cut, reference, refs, RULES).kind == "coverage"
    brighter = judge.unlike_terms(lit, refs, reference, refs, RULES)  # 120 where the terms add up to 80
    assert brighter is not None and brighter.kind == "brighter" and brighter.pixels == lit.covered_count
    assert judge.unlike_terms(lit, refs, lit, refs, RULES) is None  # the reference's own renders do the same
    assert judge.unlike_terms(disc((20, 20, 20)), refs, reference, refs, RULES) is None  # darker: a negative term

    full = judge.compare_full(reference, reference, RULES)
    wrong = judge.compare_full(lit, reference, RULES)  # 0 % of the full render matches
    good_terms = judge.term_results(("ambient", "diffuse", "specular"), refs, refs, RULES)
    assert judge.verdict(wrong, good_terms, RULES)[0] == 0.5  # trusted terms: half the credit
    credit, status = judge.verdict(wrong, good_terms, RULES, brighter)
    assert (credit, status) == (0.0, Status.FAIL)  # untrusted: only what the full render earns
    assert judge.verdict(full, good_terms, RULES, brighter) == (1.0, Status.PASS)
    why, details = judge.explanation(wrong, good_terms, Status.FAIL, BindingPlan((), ()), RULES, None, brighter,
                                     places_with_matrices=True)
    assert why.kind == "terms-unlike-reason" and details[0].kind == "terms-unlike"


class DictReferences:
    """judge.References from a dict of frames, counting what the judge asks for."""

    def __init__(self, full: dict, terms: dict, mistakes: dict) -> None:
        self._full, self._terms, self._mistakes = full, terms, mistakes
        self.asked: list[str] = []

    def full(self, variant):
        self.asked.append(f"full:{variant.name}")
        return self._full[variant]

    def terms(self, variant):
        self.asked.append(f"terms:{variant.name}")
        return self._terms[variant]

    def mistakes(self, variant, mistakes):
        self.asked.append(f"mistakes:{','.join(m.id for m in mistakes)}")
        return [self._mistakes[m.id] for m in mistakes]


def test_one_case_is_judged_from_its_inputs_alone_and_asks_only_for_what_it_needs():
    """judge_case on hand-made frames, no session: a passing case asks for the default's renders
    only; a failing one for the variants, the best one's terms and the suspected mistakes' renders,
    and is named as the mistake whose render it is."""
    a = load_assignment("phong")
    scene = a.scenes[0]
    default, other = variants(a.spec)[:2]
    ref, lit_other = disc((150, 90, 30)), disc((150, 90, 30), radius=5.0)
    plan = BindingPlan(attributes=(), uniforms=())
    mistake = a.mistakes[0]
    wrong = disc((60, 160, 200), noise=20, seed=3)

    def inputs(student: Frame, refs: DictReferences) -> judge.CaseInputs:
        return judge.CaseInputs(scene, student, (student,), (default, other), ("diffuse",), plan, a.mistakes, refs)

    refs = DictReferences({default: ref, other: lit_other}, {default: [ref], other: [lit_other]},
                          {m.id: (wrong if m is mistake else disc((0, 0, 200))) for m in a.mistakes})
    passing = judge.judge_case(inputs(ref, refs), RULES)
    assert passing.result.status is Status.PASS and passing.result.points == scene.points
    assert refs.asked == [f"full:{default.name}", f"terms:{default.name}"] and not passing.suspected

    refs.asked.clear()
    failing = judge.judge_case(inputs(wrong, refs), RULES)
    assert failing.result.status is Status.FAIL and failing.suspected
    assert refs.asked[:3] == [f"full:{default.name}", f"full:{other.name}", f"terms:{default.name}"]
    assert refs.asked[3].startswith("mistakes:") and mistake.id in refs.asked[3]
    assert [d.mistake for d in failing.result.diagnosis] == [mistake.id]
    assert failing.result.elapsed_s == 0.0  # timing is the caller's
