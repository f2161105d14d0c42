"""The class report's likeness flags: the prefix-filtered search finds exactly the pairs that
comparing every pair finds (no GL: the fingerprints of the fixtures, and sets made to sit on the
thresholds)."""

from __future__ import annotations

import itertools
import random

import pytest

from conftest import SUBMISSIONS
from shadergrade.batch import similarity as sim


def every_pair(runs, threshold):
    """The definition: each pair's Jaccard index, as the report first computed it."""
    out = []
    for (a, ra), (b, rb) in itertools.combinations(sorted(runs.items()), 2):
        j = len(ra & rb) / len(ra | rb)
        if j >= threshold:
            out.append((a, b, j))
    return sorted(out, key=lambda p: (-p[2], p[0], p[1]))


def perturbed(rng: random.Random, base: list[str], edits: int) -> list[str]:
    t = list(base)
    for _ in range(edits):
        k = rng.randrange(len(t))
        op = rng.random()
        if op < 0.4:
            t.insert(k, rng.choice(["0.5", "+", "$9", "*", "max", ";", "1.0"]))
        elif op < 0.7 and len(t) > 1:
            del t[k]
        else:
            t[k] = rng.choice(["$3", "dot", "-", "2.0", "normalize"])
    return t


@pytest.fixture(scope="module")
def fixture_prints():
    from shadergrade.assignment import load_assignment
    from shadergrade.submission import load_submission

    files = load_assignment("phong").spec.files
    out = []
    for folder in sorted(SUBMISSIONS.iterdir()):
        try:
            sub = load_submission(folder, files)
        except Exception:  # a fixture of a broken hand-in
            continue
        fp = sim.fingerprint(sub.vertex, sub.fragment)
        if fp.strip(" |"):
            out.append(fp)
    assert len(out) > 30
    return out


@pytest.mark.parametrize("seed", range(3))
def test_a_class_of_near_copies_is_flagged_as_comparing_every_pair_flags_it(fixture_prints, seed):
    rng = random.Random(seed)
    bases = rng.sample(fixture_prints, 10)  # a dozen students each, so there are near copies whatever the fixtures
    prints = {f"s{i:03d}": " ".join(perturbed(rng, rng.choice(bases).split(), rng.randint(0, 14)))
              for i in range(120)}
    runs = {s: sim._runs(fp) for s, fp in prints.items()}
    for threshold in (sim.SAME, sim.LIKE_TEMPLATE, 0.6):
        found = sim._alike(runs, threshold)
        assert found == every_pair(runs, threshold)
    assert len(sim._alike(runs, sim.SAME)) >= 5  # near copies: the search has pairs to find
    flagged = [f for f in sim.flags(prints) if f.what == "alike"]
    expected = sorted(((a, b), round(j, 3)) for a, b, j in every_pair(runs, sim.SAME))
    assert [(f.students, f.likeness) for f in flagged] == sorted(expected, key=lambda e: (-e[1], e[0]))


def test_pairs_on_the_threshold_are_found_and_those_a_hair_below_are_not():
    # 9 of 10 shared: J = 0.9 exactly (flagged); 18 of 20 plus one more of its own: 18/21 (not)
    ten = frozenset((str(i),) for i in range(10))
    twenty = frozenset(("t", str(i)) for i in range(20))
    runs = {
        "a": ten, "b": ten - {("0",)},  # J = 9/10
        "c": twenty, "d": twenty - {("t", "0"), ("t", "1")} | {("own",)},  # J = 18/21
        "e": frozenset({("lone",)}), "f": frozenset({("lone",)}),  # one run each, the same: J = 1
        "g": frozenset({("x",), ("y",)}), "h": frozenset({("y",), ("z",)}),  # J = 1/3
    }
    assert sim._alike(runs, sim.SAME) == every_pair(runs, sim.SAME) == [("e", "f", 1.0), ("a", "b", 0.9)]
    for threshold in (0.3, 1 / 3, 0.5, 18 / 21, 0.95, 1.0):
        assert sim._alike(runs, threshold) == every_pair(runs, threshold)


def test_random_sets_of_every_size_agree_with_every_pair():
    rng = random.Random(7)
    universe = [(str(i),) for i in range(60)]
    bases = [frozenset(rng.sample(universe, rng.randint(1, 40))) for _ in range(12)]
    runs = {}
    for i in range(240):  # each a base with a few runs taken away and added
        s = set(rng.choice(bases))
        for _ in range(rng.randint(0, 3)):
            if s and rng.random() < 0.5:
                s.discard(rng.choice(sorted(s)))
            else:
                s.add(rng.choice(universe))
        if s:
            runs[f"r{i:03d}"] = frozenset(s)
    for threshold in (0.9, 0.75, 0.5, 0.2):
        assert sim._alike(runs, threshold) == every_pair(runs, threshold)


def test_the_likeness_search_holds_each_students_runs_as_numbers():
    """Memory that grows with the class: each student's runs are held as 8-byte numbers, never as
    the tuples of tokens they are (those took 182 kB a student of these at the search's peak; 20 kB
    now). Students of 400 tokens each, none alike: every run is theirs alone, as in a real class."""
    import tracemalloc

    rng = random.Random(7)
    words = [f"${i}" for i in range(40)] + ["+", "*", "dot", "max", "(", ")", ";", "=", "1.0", "normalize", "vec3"]

    def peak(n: int) -> int:
        prints = {f"s{i:04d}": " ".join(rng.choice(words) for _ in range(400)) for i in range(n)}
        tracemalloc.start()
        try:
            assert len(sim.flags(prints)) == 0
            return tracemalloc.get_traced_memory()[1]
        finally:
            tracemalloc.stop()

    peak(5)
    per_student = (peak(220) - peak(20)) / 200
    assert per_student < 40_000, per_student


def test_the_flags_are_the_definitions_pairs_and_copies_most_alike_first(fixture_prints):
    """sim.flags against its definition worked out set by set: every pair at least SAME alike, every
    student at least LIKE_REFERENCE alike to a reference fingerprint or LIKE_TEMPLATE to the
    template's; 3 digits; the most alike first, then by the students (a student alone before a
    pair it begins), a student's reference flag before its template flag."""
    rng = random.Random(3)
    bases = rng.sample(fixture_prints, 4)
    prints = {f"s{i:03d}": " ".join(perturbed(rng, rng.choice(bases).split(), rng.choice([0, 0, 1, 3, 9])))
              for i in range(80)}
    reference, template = [bases[0], bases[1]], bases[0]  # the template and a reference alike: both flags
    runs = {s: sim._runs(fp) for s, fp in prints.items()}
    expected = [((a, b), "alike", round(j, 3)) for a, b, j in every_pair(runs, sim.SAME)]
    for s, rs in sorted(runs.items()):
        best = max(len(rs & sim._runs(r)) / len(rs | sim._runs(r)) for r in reference)
        if best >= sim.LIKE_REFERENCE:
            expected.append(((s,), "reference", round(best, 3)))
        t = sim._runs(template)
        if len(rs & t) / len(rs | t) >= sim.LIKE_TEMPLATE:
            expected.append(((s,), "template", round(len(rs & t) / len(rs | t), 3)))
    expected.sort(key=lambda f: (-f[2], f[0]))
    got = sim.flags(prints, reference=reference, template=template)
    assert [(f.students, f.what, f.likeness) for f in got] == expected
    assert {"alike", "reference", "template"} <= {f[1] for f in expected}  # every kind is there to be ordered
    assert len(got) == len(expected) and got[-1] == got[len(got) - 1] and got[:2] == [got[0], got[1]]
