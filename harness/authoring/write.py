"""An assignment folder written from a fitted set-up: commented YAML, its scenes and meshes.

The folder stands alone (an instructor moves it, commits it, edits it): the set-up's scene files
are copied as they are, with the meshes they name; a scene the fit changed (a value the solution
hard-codes) is written again with a comment saying what changed. Each value `init` decided
carries a comment with how it was found and how sure it is, and what it could not decide is a
QUESTION comment at the top.
"""

from __future__ import annotations

import re
import shutil
from pathlib import Path
from typing import Any

import yaml

from ..assignment import Assignment
from ..dataio import to_data
from ..errors import OutputError
from ..scene import AssignmentSpec, LightSpec
from .fit import Finding, Fitted

# the order an instructor reads them in; light_slots is the loader's own
_ORDER = ("id", "title", "model", "diffuse_only", "specular_model", "light_space", "lighting_space", "normal_w",
          "attenuate_ambient", "files", "variants", "scenes", "tolerance", "credit", "passing_score", "term_checks",
          "aliases", "uniforms", "textures", "maps", "cull", "front_face", "rotation_order", "case_timeout_s",
          "silhouette_allowance", "mistakes", "fixed", "same")
_ALWAYS = {"id", "title", "model", "specular_model", "light_space", "lighting_space", "files", "variants", "scenes"}


def flow(value: Any) -> str:
    """A YAML value on one line."""
    text = yaml.safe_dump(value, default_flow_style=True, width=10**6, sort_keys=False, allow_unicode=True)
    return text.removesuffix("\n").removesuffix("\n...").strip()


def scene_files(a: Assignment) -> list[Path]:
    """The scene files the assignment was read from, in its order (as the loader globs them)."""
    patterns = [a.spec.scenes] if isinstance(a.spec.scenes, str) else list(a.spec.scenes)
    out: list[Path] = []
    for pattern in patterns:
        for f in sorted(f for f in a.folder.glob(pattern) if f.suffix in (".yaml", ".yml")):
            if f not in out:
                out.append(f)
    return out


def write_folder(fitted: Fitted, base: Assignment, out: Path, *, id: str, title: str, header: list[str]) -> Path:
    """Write the assignment folder; returns its assignment.yaml."""
    if (out / "assignment.yaml").exists():
        raise OutputError(f"{out} already holds an assignment.yaml",
                          hint="give --out a new folder (init never overwrites an assignment)")
    out.mkdir(parents=True, exist_ok=True)
    a = fitted.assignment
    files = scene_files(base)
    own = a.scenes[:len(a.scenes) - len(fitted.added)]  # the set-up's, then those init made
    if [s.id for s in base.scenes] != [s.id for s in own] or len(files) != len(own):
        raise RuntimeError("the fitted scenes do not follow the set-up's files")  # a bug of ours
    names = _scene_names(files)
    (out / "scenes").mkdir(exist_ok=True)
    changed = {f.key: f for f in fitted.findings if f.key in fitted.constants}
    for path, name, scene in zip(files, names, own, strict=True):
        text = path.read_text(encoding="utf-8")
        data = yaml.safe_load(text) or {}
        if name != path.name and "id" not in data:
            text = f"id: {scene.id}\n" + text
        if changed:
            text = _with_constants(text, data, changed, scene.id if name != path.name else None)
        (out / "scenes" / name).write_text(text, encoding="utf-8")
        mesh = data.get("mesh", {}).get("file") if isinstance(data.get("mesh"), dict) else None
        if mesh:
            dest = (out / "scenes" / mesh).resolve()
            if not dest.is_relative_to(out.resolve()):
                raise OutputError(f"{path}: its mesh {mesh} lies outside the folder init writes",
                                  hint="give the scene a mesh path inside its assignment's folder")
            dest.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(path.parent / mesh, dest)
    for k, (source, scene) in enumerate(fitted.added):
        i = next(i for i, s in enumerate(base.scenes) if s.id == source)
        data = yaml.safe_load(files[i].read_text(encoding="utf-8")) or {}
        data.pop("light", None)
        data.update(id=scene.id, title=scene.title, notes=scene.notes,
                    lights=[_light_data(x) for x in scene.all_lights])
        said = f"# written by `shadergrade init`: {names[i]} with the {len(scene.all_lights)} lights the solution reads"
        body = yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=110, allow_unicode=True)
        (out / "scenes" / f"99-{k + 1}-{scene.id}.yaml").write_text(f"{said}\n{body}", encoding="utf-8")
    spec = _relative_textures(a.spec, out)
    spec_data = to_data(spec)
    spec_data.update(id=id, title=title, scenes="scenes/*.yaml")
    spec_data.pop("light_slots", None)
    if base.spec.mistakes is None and _same_model(base.spec, spec):  # the set-up's mistakes, by their ids
        spec_data["mistakes"] = [m.id for m in (*base.mistakes, *(b.mistake for b in base.blind_spots))]
    notes = _notes(fitted, base)
    lines = [*(f"# {w}" for h in header for w in (_wrap(h) or [""])), ""]
    defaults = to_data(AssignmentSpec(id="x", title="x", model="phong", files=spec.files))
    for key in _ORDER:
        value = spec_data.get(key)
        if key not in _ALWAYS and (value == defaults.get(key) or value in ({}, [], None)):
            continue
        lines += _entry(key, value, notes)
    target = out / "assignment.yaml"
    target.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return target


def _same_model(a: AssignmentSpec, b: AssignmentSpec) -> bool:
    keys = ("model", "diffuse_only", "specular_model", "light_space", "lighting_space")
    return all(getattr(a, k) == getattr(b, k) for k in keys)


def _scene_names(files: list[Path]) -> list[str]:
    """Each scene's file name in the new folder: its own, unless two share one or the order would
    change (the loader reads them sorted)."""
    names = [f.name for f in files]
    if len(set(names)) == len(names) and names == sorted(names):
        return names
    return [f"{i + 1:02d}-{n}" for i, n in enumerate(names)]


def _with_constants(text: str, data: dict[str, Any], changed: dict[str, Finding], new_id: str | None) -> str:
    """The scene written again with the solution's constants in place (comments kept above)."""
    comments = [line for line in text.splitlines() if line.startswith("#")]
    for key, finding in changed.items():
        part, attr = key.split(".")
        if part == "light" and isinstance(data.get("lights"), list) and data["lights"]:
            data["lights"][0][attr] = _plain(finding.value)
        else:
            section = data.setdefault(part, {})
            section[attr] = _plain(finding.value)
    if new_id is not None:
        data.setdefault("id", new_id)
    said = [f"# {k}: {flow(_plain(f.value))} by `shadergrade init`: {f.how}" for k, f in changed.items()]
    body = yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=110, allow_unicode=True)
    return "\n".join([*comments, *said, body.rstrip("\n")]) + "\n"


def _light_data(light: LightSpec) -> dict[str, Any]:
    """A light as a scene file gives it: the fields that are not the defaults."""
    default = to_data(LightSpec())
    return {k: v for k, v in to_data(light).items() if v is not None and v != default[k]}


def _plain(value: Any) -> Any:
    return list(value) if isinstance(value, tuple) else value


def _relative_textures(spec: AssignmentSpec, out: Path) -> AssignmentSpec:
    """The set-up's texture files copied into the folder, named relative to it."""
    from dataclasses import replace

    textures: dict[str, Any] = {}
    for sampler, value in spec.textures.items():
        if isinstance(value, str):
            src = Path(value)
            (out / "textures").mkdir(exist_ok=True)
            shutil.copyfile(src, out / "textures" / src.name)
            value = f"textures/{src.name}"
        textures[sampler] = value
    return replace(spec, textures=textures)


_MODEL_KEYS = ("model", "diffuse_only", "specular_model", "light_space", "lighting_space", "normal_w",
               "attenuate_ambient", "variants")


def _notes(fitted: Fitted, base: Assignment) -> dict[str, str]:
    """Per key, the comment above it."""
    notes: dict[str, str] = {}
    for f in fitted.findings:
        top = f.key.split(".")[0]
        if top in ("material", "light", "aliases", "uniforms"):
            continue
        notes[top] = (notes[top] + "; " if top in notes else "") + f"found ({f.sure}): {f.how}"
    if not any(k in notes for k in _MODEL_KEYS):
        notes["model"] = (f"the lighting model and the accepted variants: the set-up `{base.id}`'s, whose reference "
                          "the solution's renders match")
    if any(i.role is not None for i in fitted.inferred):
        notes["aliases"] = "names the set-up does not set, bound by the solution's renders (see the QUESTION lines)"
    if any(i.role is None for i in fitted.inferred):
        notes["uniforms"] = "flags and modes found by the solution's renders (see the QUESTION lines)"
    if fitted.constants:
        notes["fixed"] = ("the values the solution hard-codes (" + ", ".join(
            f"{k} = {flow(_plain(c.value))}" for k, c in fitted.constants.items()) +
            "): every scene uses them, and validate --mutants keeps them")
    return notes


def _entry(key: str, value: Any, notes: dict[str, str]) -> list[str]:
    note = notes.get(key)
    comment = [f"# {line}" for line in _wrap(note)] if note else []
    if isinstance(value, dict) and value and key != "tolerance" and key != "credit":
        return [*comment, f"{key}:", *(f"  {_key(k)}: {flow(v)}" for k, v in value.items() if v is not None)]
    return [*comment, f"{key}: {flow(value)}"]


def _key(k: str) -> str:
    return k if re.fullmatch(r"[A-Za-z_][\w.]*", k) else flow(k)


def _wrap(text: str, width: int = 98) -> list[str]:
    words, lines, line = text.split(), [], ""
    for w in words:
        if line and len(line) + 1 + len(w) > width:
            lines.append(line)
            line = w
        else:
            line = f"{line} {w}" if line else w
    return [*lines, line] if line else lines
