"""Reporters: each turns a GradeResult into one output. None of them touches GL."""


def points(x: float) -> str:
    """Points as a person writes them: 7.06, 10, 47.86."""
    return f"{x:.2f}".rstrip("0").rstrip(".")


def hundredths(x: float) -> float:
    """Points as a number a platform shows as it is: to the hundredth, the same as `points` says
    (47.9997 is 48, never 47.9997 or 29.860100000000003)."""
    return round(float(x), 2) + 0.0  # + 0.0: no -0.0


_MD_PUNCTUATION = set("\\`*_[]()!|~:@{}$")  # what opens a link, image, code, emphasis, math or autolink inline


def markdown_text(text: str) -> str:
    """Text that Markdown shows as it is, on one line: the marks that could open a link, an image,
    code, emphasis, math or an autolink (`https:`, `a@b`, `www.`) backslash-escaped (a
    CommonMark/GFM escape renders as the character itself), `<` and `&` as HTML entities. Text is
    only ever put inside a line, so line-start marks (`#`, `-`, `1.`) stay as they are."""
    import html
    import re

    one_line = text.replace("\r", " ").replace("\n", " ")
    escaped = "".join(f"\\{c}" if c in _MD_PUNCTUATION else c for c in one_line)
    escaped = re.sub(r"(?i)\b(www)\.", r"\1\\.", escaped)  # GFM's www. autolink
    return html.escape(escaped, quote=False)
