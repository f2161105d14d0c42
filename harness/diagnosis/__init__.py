"""Diagnosis: the catalogue of known mistakes, the rules that name one from renders, and fitting
(an input the student ignores, with the value their render behaves as if it had)."""
