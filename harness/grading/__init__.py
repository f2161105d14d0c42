"""Grading: the Session a process keeps (meshes, reference programs, plans, the reference store),
the pure steps that judge a case's frames, and the run of one submission."""
