"""GL: the seam grading talks to (seam.py), this process's EGL context (context.py), the render
server that runs student code in a child process (server.py, protocol.py), and a numpy fake."""
