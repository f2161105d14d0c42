"""Grading a whole class (design §9): intake, parallel grading to JSONL, reports from the JSONL."""
