# paper: the paper's robot in Gazebo: a 10 m, 270 degree laser (the defaults) with the Gaussian
# range noise Gazebo's ray sensors are usually given (stddev 0.01 m; the paper does not state its
# noise), and a SLAM pose (gmapping) good to about a centimetre.
laser:
  noise_stddev_m: 0.01
localization:
  jitter_m: 0.01
  jitter_deg: 0.2
