laser:
  noise_stddev_m: 0.02
  beams: 360
