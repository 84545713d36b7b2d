# The same map as tiny.yaml, drawn as an ASCII PGM (P2) in scale mode with a maximum value of 100.
image: tiny_ascii.pgm
mode: scale
resolution: 0.5
origin: [-1.0, 2.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.25
