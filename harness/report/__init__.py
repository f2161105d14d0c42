"""Reporters: each turns a GradeResult into one output. None of them touches GL."""
