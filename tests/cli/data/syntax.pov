// syntax.pov — a syntax error: the block is never closed
sphere { <0,0,0>, 1
