// broken.pov — a scene with an error: the REPL must not load it.
sphere { <0, 1, 0>, }
