"""Words for students: the one-line reason and the longer messages of a case."""

from __future__ import annotations

from harness.compare import Comparison, Look
from harness.contract import BindingPlan
from harness.results import Diagnosis, Status, TermResult

# the roles a vertex shader can place the object with: matrices, or a framework's parameters
MATRIX_ROLES = {"modelMatrix", "viewMatrix", "projMatrix", "modelViewMatrix", "mvpMatrix", "theta", "trans", "scale",
                "cLookAt", "cUp", "left", "right", "top", "bottom", "near", "far", "translationMatrix",
                "rotationXMatrix", "rotationYMatrix", "rotationZMatrix", "scaleMatrix"}


def pct(x: float) -> str:
    return f"{100 * x:.1f} %"


def with_diagnosis(reason: str, messages: tuple[str, ...], d: Diagnosis) -> tuple[str, tuple[str, ...]]:
    """The case's reason and messages, told which known mistake it looks like."""
    title = f"{d.title[0].lower()}{d.title[1:]}"
    return (reason if title in reason else f"{reason}; looks like: {title}",
            (f"your render matches the known mistake '{d.title}' on {pct(d.match_fraction)} of the pixels (it "
             f"explains {pct(d.confidence)} of the difference from the reference): {d.hint}", *messages))


def case_reason(full: Comparison, terms: tuple[TermResult, ...], status: Status, *,
                bound_roles: set[str], tolerance: float) -> tuple[str, tuple[str, ...]]:
    """(one-line reason, further messages) for a graded case."""
    messages: list[str] = []
    if full.nonfinite:
        messages.append(
            f"{full.nonfinite} pixels are NaN or infinite. The usual cause is pow() of a negative number "
            "(clamp R.V with max(dot(R, V), 0.0) before pow) or normalize() of a zero vector.")
    if full.coverage_errors > max(20, 0.02 * full.pixels):
        if not bound_roles & MATRIX_ROLES:
            messages.append(
                f"the object covers different pixels than the reference ({full.coverage_errors} pixels). "
                "Your vertex shader uses none of the matrix uniforms (modelMatrix, viewMatrix, projMatrix); "
                "this scene places its camera and object with them.")
        else:
            messages.append(
                f"the object covers different pixels than the reference ({full.coverage_errors} pixels): "
                f"{full.student_only} only in yours, {full.reference_only} only in the reference. Check "
                "gl_Position = projMatrix * viewMatrix * modelMatrix * vPosition.")
    wrong = [t for t in terms if t.exercised and t.status is not Status.PASS]
    for t in wrong:
        messages.append(
            f"the {t.term} term alone matches {pct(t.match_fraction)} of the pixels it lights "
            f"(rendered with the other terms switched off).")
    if full.worst is not None and full.max_abs_error > tolerance:
        w = full.worst
        messages.append(
            f"largest difference at pixel ({w.x}, {w.y}) from the top left: expected RGB {w.expected}, "
            f"got {w.actual} (8-bit).")

    if status is Status.PASS:
        return f"matches the reference ({pct(full.match_fraction)} of pixels)", tuple(messages)
    if full.nonfinite > 0.01 * max(full.pixels, 1):
        return f"{full.nonfinite} pixels are NaN/Inf (pow of a negative base?)", tuple(messages)
    if full.coverage_errors > max(20, 0.05 * full.pixels):
        return f"object in the wrong place: {full.coverage_errors} pixels differ in coverage", tuple(messages)
    if wrong:
        names = " and ".join(t.term for t in wrong)
        missing = [t for t in wrong if not t.present]
        word = "missing" if len(missing) == len(wrong) else "wrong"
        return (f"{names} term{'s' if len(wrong) > 1 else ''} {word}; {pct(full.match_fraction)} of pixels match",
                tuple(messages))
    return f"{pct(full.match_fraction)} of pixels match (within {tolerance:g}/255)", tuple(messages)


def _names(names: list[str]) -> str:
    quoted = [f"`{n}`" for n in names]
    return quoted[0] if len(quoted) == 1 else ", ".join(quoted[:-1]) + " and " + quoted[-1]


def unlit_causes(plan: BindingPlan, *, empty: bool, places_with_matrices: bool) -> list[str]:
    """What most likely keeps a render from showing any lighting, most likely first."""
    causes = []
    unset = [u for u in plan.unbound if not u.is_attribute and u.why in ("unknown", "type")]
    modes = [u.name for u in unset if u.glsl_type in ("int", "bool", "uint")]
    values = [u.name for u in unset if u.name not in modes]
    if values:
        causes.append(f"nothing sets {_names(values)} ({'it stays' if len(values) == 1 else 'they stay'} 0)")
    if modes:
        causes.append(f"nothing sets the flag{'s' if len(modes) > 1 else ''} {_names(modes)} (0): if one picks a "
                      "shading mode, 0 must be the lit one, or the assignment sets it (`uniforms:`)")
    attrs = [u.name for u in plan.unbound if u.is_attribute]
    if attrs:
        one = len(attrs) == 1
        causes.append(f"the attribute{'' if one else 's'} {_names(attrs)} get{'s' if one else ''} no data (every "
                      "vertex reads (0, 0, 0, 1))")
    samplers = [s.name for s in plan.samplers if not s.textured]
    if samplers:
        causes.append(f"the sampler{'s' if len(samplers) > 1 else ''} {_names(samplers)} "
                      f"{'gets' if len(samplers) == 1 else 'get'} only a plain white texture")
    if plan.dropped:
        causes.append(f"{_names(list(plan.dropped))} {'is' if len(plan.dropped) == 1 else 'are'} declared but never "
                      "reach the output")
    if "vNormal" not in {b.role for b in plan.attributes}:
        causes.append("the shader does not use the normal `vNormal`")
    if empty:
        if not plan.roles() & MATRIX_ROLES and places_with_matrices:
            causes.insert(0, "your vertex shader uses none of the matrix uniforms, and this scene places its camera "
                             "and object with them")
        else:  # after the unset values, which often are what puts it there
            causes.insert(1 if values else 0, "gl_Position puts the whole object outside the view (or behind the "
                                              "camera)")
    return causes or ["the output does not depend on the lighting: check that the computed colour reaches "
                      "gl_FragColor (or the fragment shader's out vec4)"]


def unlit_reason(look: Look | None, causes: list[str]) -> tuple[str, tuple[str, ...]]:
    """(reason, messages) for a render that shows no lighting: what is likely, not a known mistake."""
    if look is not None and look.kind == "empty":
        what = "nothing is drawn"
    elif look is not None and max(look.colour) == 0:
        what = "your render is all black"
    elif look is not None:
        what = f"your render is one flat colour (RGB {look.colour[0]}, {look.colour[1]}, {look.colour[2]})"
    else:
        what = "no lighting term shows in your render"
    return f"{what}: {causes[0]}", (f"{what}, while the reference shows the lit object. Likely causes: "
                                    + "; ".join(causes) + ". The names the harness sets are in docs/contract.md.",)


def no_value_reason(names: list[str]) -> str:
    """A shader that builds its matrices from a framework's parameters, on a scene that gives none."""
    return (f"contract error: this scene gives its matrices directly (`matrices:` or `camera: identity`), so "
            f"nothing can set {_names(names)}, which your shader builds them from; such a shader is graded on "
            "scenes with `transform:` and `camera:`")
