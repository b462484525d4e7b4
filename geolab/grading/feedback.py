"""Feedback that teaches: the hints of an exercise, and one feedback file per submission.

The hints of ``solutions/lessonNN/NN_name.ipynb`` live beside it in ``NN_name.hints.toml``
(never copied to the student copies; the format is in ``solutions/README.md``):

* ``[[hint]]`` entries: ``question`` (a test cell's grade_id), optional ``when`` (a regular
  expression searched in the failure reason) and ``text``; the first that matches a failed
  question is shown;
* ``[[mistake]]`` entries: a typical mistake as the code of one answer cell, which the test
  suite grades to make sure the hidden tests catch it.

:func:`write_feedback` writes a Markdown file per submission: for each question its points
and, for a failed one, what went wrong (the assertion's expected / got / input), the last call
of the student's code before the failure, and the hint.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import os
    from collections.abc import Mapping, Sequence

    from .grade import Mark

try:
    import tomllib
except ModuleNotFoundError:  # Python 3.10
    import tomli as tomllib

__all__ = ["Hints", "load_hints", "hints_path", "write_feedback", "feedback_markdown"]


@dataclass
class Hints:
    """The hints and typical mistakes of one exercise."""

    hints: list = field(default_factory=list)
    mistakes: list = field(default_factory=list)

    def for_failure(self, question: str | None, reason: str | None) -> str:
        """The text of the first hint of `question` whose `when` matches `reason`, or "".

        A question that timed out or lost its kernel gets only a hint whose `when` names that
        (the question's general hints are about wrong results).
        """
        stopped = bool(re.match(r"timed out|the kernel", reason or ""))
        for hint in self.hints:
            if hint.get("question") not in (question, None, "*"):
                continue
            when = hint.get("when")
            if when is None and stopped:
                continue
            if when is None or re.search(when, reason or ""):
                return " ".join(str(hint.get("text", "")).split())
        return ""


def hints_path(notebook: str | os.PathLike[str]) -> Path:
    notebook = Path(notebook)
    return notebook.with_name(notebook.stem + ".hints.toml")


def load_hints(notebook: str | os.PathLike[str]) -> Hints:
    """The :class:`Hints` beside a solution notebook (empty if it has no hints file)."""
    path = hints_path(notebook)
    if not path.is_file():
        return Hints()
    with open(path, "rb") as fh:
        data = tomllib.load(fh)
    hints = list(data.get("hint", []))
    for hint in hints:
        if "text" not in hint:
            raise ValueError(f"{path}: every [[hint]] needs a text")
        if hint.get("when") is not None:
            re.compile(hint["when"])
    return Hints(hints, list(data.get("mistake", [])))


def feedback_markdown(notebook: str | os.PathLike[str], marks: Sequence[Mark],
                      details: Mapping[str | None, tuple[str, str, str]]) -> str:
    """The feedback of one submission as Markdown.

    ``marks``: its :class:`~.grade.Mark` list; ``details``: {question: (what went wrong,
    last call of the student's code, hint)} of the failed questions.
    """
    total = sum(m.score for m in marks)
    most = sum(m.max_score for m in marks)
    lines = [f"# Feedback on `{Path(notebook).name}`", "",
             f"**{total:g} of {most:g} points.**", ""]
    for m in marks:
        what, last_call, hint = details.get(m.question, (m.reason, "", ""))
        mark = "passed" if m.score == m.max_score and m.max_score else "to work on"
        lines.append(f"## {m.question or 'the notebook'}: {m.score:g} / {m.max_score:g} ({mark})")
        lines.append("")
        if m.reason != "passed":
            lines.append(f"- **What happened:** {what}")
            if last_call:
                lines.append(f"- **Last call of your code:** `{last_call}`")
            if hint:
                lines.append(f"- **Hint:** {hint}")
            lines.append("")
    return "\n".join(lines).rstrip() + "\n"


def write_feedback(folder: str | os.PathLike[str], relative: str | os.PathLike[str],
                   notebook: str | os.PathLike[str], marks: Sequence[Mark],
                   details: Mapping[str | None, tuple[str, str, str]]) -> Path:
    """Write ``folder/relative`` (``.md``) for one submission; return its path."""
    path = Path(folder) / Path(relative).with_suffix(".md")
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(feedback_markdown(notebook, marks, details), encoding="utf-8")
    return path
