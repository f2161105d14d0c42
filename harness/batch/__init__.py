"""Grading a whole class: intake, parallel grading to JSONL, reports from the JSONL."""
