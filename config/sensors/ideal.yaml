# ideal: the default laser with no errors at all (exact ranges, every return, the true pose).
# The paper's 10 m, 270 degree scanner as the built-in defaults give it (a SICK TiM561's 811 beams
# at 15 Hz). Use: gvdx explore --sensor ideal (the same as no --sensor).
laser:
  noise_stddev_m: 0.0
