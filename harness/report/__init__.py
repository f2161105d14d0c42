"""Reporters: each turns a GradeResult into one output. None of them touches GL."""


def points(x: float) -> str:
    """Points as a person writes them: 7.06, 10, 47.86."""
    return f"{x:.2f}".rstrip("0").rstrip(".")
